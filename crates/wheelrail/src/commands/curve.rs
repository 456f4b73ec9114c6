//! `wheelrail curve CASE.toml`: steady-state curving of one wheelset (the
//! thesis' CURV, Moas 1987 §3.4 and §5), at one operating point or along a
//! sweep of speed, radius or cant deficiency.
//!
//! The case gives the wheelset and track as for `wheelrail geometry`
//! (`[wheelset]`, `[track]`, `[geometry]`: the contact table the solver
//! reads its contact angles, rolling radii and curvatures from),
//! `[materials]`, and `[curving]` (docs/case-files.md). Outputs:
//! `curve.csv` (one row per point), `curve.svg` (lateral shift and yaw
//! against the swept variable and against cant deficiency),
//! `curve_spin.svg`, `curve_normal.svg` (normal loads, with the flange
//! force) and `curve_lv.svg` (L/V with the Nadal limit). `--json` prints an
//! array, one object per point.
//!
//! Exit status: 1 on a bad case (nothing is written) or when no point
//! converges; 0 otherwise, with a warning on stderr naming each point that
//! did not converge (those rows carry `converged = false` and the reason).

use crate::case::CaseFile;
use crate::commands::geometry::{self, GeometryCase};
use crate::output::{format_number, say, Outputs};
use crate::plot::{stacked_svg, Panel, Series};
use crate::CommonArgs;
use anyhow::{anyhow, bail, Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use serde::{Deserialize, Serialize};
use std::path::Path;
use wheelrail_contact::creep::{CreepModel, Fastsim, FastsimGrid, Heuristic, Linear, Polach};
use wheelrail_contact::exact::model::Exact;
use wheelrail_core::{Dimension, MaterialPair, RawQuantity};
use wheelrail_curving::{
    ContactKind, CurveDirection, CurvingError, CurvingGeometry, CurvingProblem, CurvingSolution, NewtonOptions,
    Operating, Terms, Validity, WheelsetLoad,
};
use wheelrail_geometry::{contact_table, ContactSolver, Side};

/// `[curving]`: the operating point, the load, friction and creep model.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawCurving {
    /// W: the wheelset's vertical load (not with `wheelset_mass`)
    pub axle_load: Option<RawQuantity>,
    /// m: the mass the wheelset carries, W = m g (not with `axle_load`)
    pub wheelset_mass: Option<RawQuantity>,
    /// μ
    pub friction: RawQuantity,
    /// creep-force model name
    pub model: Option<String>,
    /// V (unless swept or derived from a cant-deficiency sweep)
    pub speed: Option<RawQuantity>,
    /// R (unless swept or derived)
    pub radius: Option<RawQuantity>,
    /// "right" or "left"
    pub direction: Option<String>,
    /// φ_SE as an angle (not with `cant`)
    pub superelevation: Option<RawQuantity>,
    /// cant height h: φ_SE = asin(h / cant_base) (not with `superelevation`)
    pub cant: Option<RawQuantity>,
    /// the base of `cant` (default: the track gauge)
    pub cant_base: Option<RawQuantity>,
    /// `[curving.sweep]`
    pub sweep: Option<RawCurveSweep>,
    /// `[curving.fastsim]`
    pub fastsim: Option<RawCurveFastsim>,
    /// `[curving.polach]`
    pub polach: Option<RawCurvePolach>,
    /// `[curving.exact]`
    pub exact: Option<RawCurveExact>,
    /// `[curving.solver]`
    pub solver: Option<RawCurveSolver>,
}

/// `[curving.sweep]`: one variable swept over a range.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawCurveSweep {
    /// "speed", "radius" or "cant_deficiency"
    pub variable: String,
    pub from: RawQuantity,
    pub to: RawQuantity,
    pub points: Option<usize>,
}

/// `[curving.fastsim]`: FASTSIM's grid.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawCurveFastsim {
    pub nx: Option<usize>,
    pub ny: Option<usize>,
}

/// `[curving.polach]`: Polach's reduction factors.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawCurvePolach {
    pub k_a: Option<RawQuantity>,
    pub k_s: Option<RawQuantity>,
}

/// `[curving.exact]`: the exact theory's grid.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawCurveExact {
    pub nx: Option<usize>,
    pub ny: Option<usize>,
}

/// `[curving.solver]`: Newton's method.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawCurveSolver {
    /// ∞-norm tolerance of the Newton step of the scaled unknowns
    pub tolerance: Option<f64>,
    /// iteration limit per point
    pub max_iterations: Option<usize>,
    /// relative forward-difference step c of the Jacobian (Moas eq 5.10)
    pub jacobian_step: Option<f64>,
}

/// Which variable a sweep varies.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SweepVariable {
    /// V, at fixed R
    Speed,
    /// R, at fixed V; points equally spaced in curvature 1/R
    Radius,
    /// φ_D, at fixed R (V derived) or fixed V (R derived)
    CantDeficiency,
}

impl SweepVariable {
    /// The case-file name.
    pub fn name(self) -> &'static str {
        match self {
            SweepVariable::Speed => "speed",
            SweepVariable::Radius => "radius",
            SweepVariable::CantDeficiency => "cant_deficiency",
        }
    }
}

/// A validated sweep, SI.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct CurveSweep {
    pub variable: SweepVariable,
    pub from: f64,
    pub to: f64,
    pub points: usize,
}

/// The operating points of a case, in SI: (V, R).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point {
    /// V \[m/s\]
    pub speed: f64,
    /// R \[m\]
    pub radius: f64,
}

/// The creep model named in `[curving] model`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModelName {
    Linear,
    Heuristic,
    Fastsim,
    Polach,
    Exact,
}

/// Model names as case files write them.
pub const CURVE_MODELS: [(&str, ModelName); 5] = [
    ("linear", ModelName::Linear),
    ("heuristic", ModelName::Heuristic),
    ("fastsim", ModelName::Fastsim),
    ("polach", ModelName::Polach),
    ("exact", ModelName::Exact),
];

/// The validated `[curving]` section, SI.
#[derive(Clone, Debug)]
pub struct CurvingInputs {
    /// W \[N\]
    pub axle_load: f64,
    /// μ
    pub friction: f64,
    pub model: ModelName,
    /// +1 right-hand curve, −1 left-hand
    pub right_hand: bool,
    /// φ_SE \[rad\]
    pub superelevation: f64,
    /// the fixed V \[m/s\], if given
    pub speed: Option<f64>,
    /// the fixed R \[m\], if given
    pub radius: Option<f64>,
    pub sweep: Option<CurveSweep>,
    pub fastsim_grid: (usize, usize),
    /// the exact theory's elements (nx, ny)
    pub exact_grid: (usize, usize),
    pub polach_k: (Option<f64>, Option<f64>),
    pub tolerance: Option<f64>,
    pub max_iterations: Option<usize>,
    pub jacobian_step: Option<f64>,
}

/// Standard gravity \[m/s²\], the g of W = m g and of φ_D = V²/(Rg) − φ_SE.
pub const GRAVITY: f64 = 9.80665;

/// FASTSIM's default grid in curving (per contact, per Newton evaluation).
pub const CURVE_FASTSIM_GRID: usize = 20;

/// The exact theory's default grid in curving (per contact, per Newton evaluation).
pub const CURVE_EXACT_GRID: usize = 16;

const SECTION: &str = "curving";

fn name_choice<T: Copy>(case: &CaseFile, section: &str, key: &str, value: &str, options: &[(&str, T)]) -> Result<T> {
    let v = value.trim().to_ascii_lowercase();
    match options.iter().find(|o| o.0 == v) {
        Some(o) => Ok(o.1),
        None => {
            let names: Vec<String> = options.iter().map(|o| format!("\"{}\"", o.0)).collect();
            bail!(
                "{}: \"{}\" is not one of {}",
                case.at(section, key),
                value.trim(),
                names.join(", ")
            )
        }
    }
}

/// Reads and validates `[curving]`; `gauge` \[m\] is the default base of `cant`.
pub fn load_curving(case: &CaseFile, gauge: f64) -> Result<CurvingInputs> {
    let Some(c) = case.raw.curving.as_ref() else {
        bail!("{}: no [curving] section (see docs/case-files.md)", case.path.display());
    };
    let axle_load = match (&c.axle_load, &c.wheelset_mass) {
        (Some(w), None) => case.positive(SECTION, "axle_load", w, Dimension::Force)?,
        (None, Some(m)) => case.positive(SECTION, "wheelset_mass", m, Dimension::Mass)? * GRAVITY,
        (Some(_), Some(_)) => bail!(
            "{}: give the load either as axle_load (a force) or as wheelset_mass (W = m g), not both",
            case.at(SECTION, "axle_load / wheelset_mass")
        ),
        (None, None) => bail!(
            "{}: the wheelset load is required: axle_load (e.g. \"7000 lbf\") or wheelset_mass",
            case.at(SECTION, "axle_load")
        ),
    };
    let friction = case.positive(SECTION, "friction", &c.friction, Dimension::Dimensionless)?;
    if friction > 5.0 {
        bail!(
            "{}: μ = {friction} is not a friction coefficient of metals (expected 0 < μ ≤ 5; dry wheel/rail 0.3–0.6)",
            case.at(SECTION, "friction")
        );
    }
    let model = match &c.model {
        Some(m) => name_choice(case, SECTION, "model", m, &CURVE_MODELS)?,
        None => ModelName::Heuristic,
    };
    let right_hand = match &c.direction {
        Some(d) => name_choice(case, SECTION, "direction", d, &[("right", true), ("left", false)])?,
        None => true,
    };
    let superelevation = match (&c.superelevation, &c.cant) {
        (Some(_), Some(_)) => bail!(
            "{}: give the superelevation either as an angle (superelevation) or as a cant height (cant), not both",
            case.at(SECTION, "superelevation / cant")
        ),
        (Some(s), None) => {
            if c.cant_base.is_some() {
                bail!(
                    "{}: cant_base belongs to a cant height; with superelevation given as an angle it would be ignored",
                    case.at(SECTION, "cant_base")
                );
            }
            case.quantity(SECTION, "superelevation", s, Dimension::Angle)?
        }
        (None, Some(h)) => {
            let h = case.quantity(SECTION, "cant", h, Dimension::Length)?;
            let base = match &c.cant_base {
                Some(b) => case.positive(SECTION, "cant_base", b, Dimension::Length)?,
                None => gauge,
            };
            if !h.is_finite() || h.abs() >= base {
                bail!(
                    "{}: a cant of {h} m over a base of {base} m is not possible (|h| < base)",
                    case.at(SECTION, "cant")
                );
            }
            (h / base).asin()
        }
        (None, None) => {
            if c.cant_base.is_some() {
                bail!(
                    "{}: cant_base without cant would be ignored",
                    case.at(SECTION, "cant_base")
                );
            }
            0.0
        }
    };
    if superelevation.abs() >= 0.5 {
        bail!(
            "{}: {superelevation} rad is not a small superelevation angle (|φ_SE| < 0.5 rad)",
            case.at(SECTION, "superelevation")
        );
    }
    let speed = match &c.speed {
        Some(v) => Some(case.positive(SECTION, "speed", v, Dimension::Velocity)?),
        None => None,
    };
    let radius = match &c.radius {
        // infinite is tangent track
        Some(r) => {
            let v = case.quantity(SECTION, "radius", r, Dimension::Length)?;
            if v.is_nan() || v <= 0.0 {
                bail!(
                    "{}: the curve radius must be positive (inf for tangent track), got {v} m",
                    case.at(SECTION, "radius")
                );
            }
            Some(v)
        }
        None => None,
    };
    let sweep = match &c.sweep {
        None => {
            let missing: Vec<&str> = [("speed", speed.is_none()), ("radius", radius.is_none())]
                .iter()
                .filter(|m| m.1)
                .map(|m| m.0)
                .collect();
            if !missing.is_empty() {
                bail!(
                    "{}: a single operating point needs speed and radius (or add [curving.sweep])",
                    case.at(SECTION, &missing.join(" / "))
                );
            }
            None
        }
        Some(s) => Some(load_sweep(case, s, speed, radius, superelevation)?),
    };
    let fs = c.fastsim.as_ref();
    let polach = c.polach.as_ref();
    let ex = c.exact.as_ref();
    for (given, section, wanted) in [
        (fs.is_some(), "curving.fastsim", ModelName::Fastsim),
        (polach.is_some(), "curving.polach", ModelName::Polach),
        (ex.is_some(), "curving.exact", ModelName::Exact),
    ] {
        if given && model != wanted {
            bail!(
                "{}: [{section}] is given but [curving] model is not \"{}\", so it would be ignored",
                case.path.display(),
                &section["curving.".len()..]
            );
        }
    }
    let grid = (
        fs.and_then(|f| f.nx).unwrap_or(CURVE_FASTSIM_GRID),
        fs.and_then(|f| f.ny).unwrap_or(CURVE_FASTSIM_GRID),
    );
    for (key, n) in [("nx", grid.0), ("ny", grid.1)] {
        if !(2..=400).contains(&n) {
            bail!("{}: expected 2 … 400 cells, got {n}", case.at("curving.fastsim", key));
        }
    }
    let exact_grid = (
        ex.and_then(|e| e.nx).unwrap_or(CURVE_EXACT_GRID),
        ex.and_then(|e| e.ny).unwrap_or(CURVE_EXACT_GRID),
    );
    for (key, n) in [("nx", exact_grid.0), ("ny", exact_grid.1)] {
        if !(4..=128).contains(&n) {
            bail!(
                "{}: expected 4 … 128 elements (each Newton evaluation solves every contact), got {n}",
                case.at("curving.exact", key)
            );
        }
    }
    let k = |key: &str, raw: Option<&RawQuantity>| -> Result<Option<f64>> {
        raw.map(|q| case.positive("curving.polach", key, q, Dimension::Dimensionless))
            .transpose()
    };
    let polach_k = (
        k("k_a", polach.and_then(|p| p.k_a.as_ref()))?,
        k("k_s", polach.and_then(|p| p.k_s.as_ref()))?,
    );
    let so = c.solver.as_ref();
    let tolerance = so.and_then(|s| s.tolerance);
    if let Some(t) = tolerance {
        if !(t > 0.0 && t < 1e-2) {
            bail!(
                "{}: expected 0 < tolerance < 1e-2 (the ∞-norm of the Newton step of the scaled unknowns), got {t}",
                case.at("curving.solver", "tolerance")
            );
        }
    }
    let max_iterations = so.and_then(|s| s.max_iterations);
    if let Some(n) = max_iterations {
        if !(1..=10_000).contains(&n) {
            bail!(
                "{}: expected 1 … 10000, got {n}",
                case.at("curving.solver", "max_iterations")
            );
        }
    }
    let jacobian_step = so.and_then(|s| s.jacobian_step);
    if let Some(h) = jacobian_step {
        if !(h > 0.0 && h < 0.1) {
            bail!(
                "{}: expected 0 < c < 0.1 (relative forward-difference step, Moas eq 5.10), got {h}",
                case.at("curving.solver", "jacobian_step")
            );
        }
    }
    Ok(CurvingInputs {
        axle_load,
        friction,
        model,
        right_hand,
        superelevation,
        speed,
        radius,
        sweep,
        fastsim_grid: grid,
        exact_grid,
        polach_k,
        tolerance,
        max_iterations,
        jacobian_step,
    })
}

fn load_sweep(
    case: &CaseFile,
    s: &RawCurveSweep,
    speed: Option<f64>,
    radius: Option<f64>,
    superelevation: f64,
) -> Result<CurveSweep> {
    let sec = "curving.sweep";
    let variable = name_choice(
        case,
        sec,
        "variable",
        &s.variable,
        &[
            ("speed", SweepVariable::Speed),
            ("radius", SweepVariable::Radius),
            ("cant_deficiency", SweepVariable::CantDeficiency),
        ],
    )?;
    let points = s.points.unwrap_or(21);
    if !(2..=10_000).contains(&points) {
        bail!("{}: expected 2 … 10000 points, got {points}", case.at(sec, "points"));
    }
    let (from, to) = match variable {
        SweepVariable::Speed => (
            case.positive(sec, "from", &s.from, Dimension::Velocity)?,
            case.positive(sec, "to", &s.to, Dimension::Velocity)?,
        ),
        SweepVariable::Radius => (
            case.positive(sec, "from", &s.from, Dimension::Length)?,
            case.positive(sec, "to", &s.to, Dimension::Length)?,
        ),
        SweepVariable::CantDeficiency => (
            case.quantity(sec, "from", &s.from, Dimension::Angle)?,
            case.quantity(sec, "to", &s.to, Dimension::Angle)?,
        ),
    };
    if from == to {
        bail!(
            "{}: need two different ends, got {from} and {to}",
            case.at(sec, "from / to")
        );
    }
    match variable {
        SweepVariable::Speed => {
            if speed.is_some() {
                bail!(
                    "{}: speed is swept by [curving.sweep]; remove the fixed value",
                    case.at(SECTION, "speed")
                );
            }
            if radius.is_none() {
                bail!("{}: a speed sweep needs a fixed radius", case.at(SECTION, "radius"));
            }
        }
        SweepVariable::Radius => {
            if radius.is_some() {
                bail!(
                    "{}: radius is swept by [curving.sweep]; remove the fixed value",
                    case.at(SECTION, "radius")
                );
            }
            if speed.is_none() {
                bail!("{}: a radius sweep needs a fixed speed", case.at(SECTION, "speed"));
            }
        }
        SweepVariable::CantDeficiency => {
            for (key, v) in [("from", from), ("to", to)] {
                if v.abs() >= 0.5 {
                    bail!(
                        "{}: {v} rad is not a small cant deficiency (|φ_D| < 0.5 rad)",
                        case.at(sec, key)
                    );
                }
            }
            match (speed, radius) {
                (Some(_), Some(_)) => bail!(
                    "{}: a cant-deficiency sweep fixes one of speed and radius and derives the other; give only one",
                    case.at(SECTION, "speed / radius")
                ),
                (None, None) => bail!(
                    "{}: a cant-deficiency sweep needs a fixed speed (radius derived) or a fixed radius (speed derived)",
                    case.at(SECTION, "speed / radius")
                ),
                (Some(_), None) => {
                    // R = V²/(g(φ_D + φ_SE)) must be positive and finite
                    for (key, v) in [("from", from), ("to", to)] {
                        if v + superelevation <= 0.0 {
                            bail!(
                                "{}: φ_D = {v} rad with φ_SE = {superelevation} rad needs V²/(Rg) = φ_D + φ_SE ≤ 0: no curve radius gives it at a fixed speed",
                                case.at(sec, key)
                            );
                        }
                    }
                }
                (None, Some(r)) => {
                    if !r.is_finite() {
                        bail!(
                            "{}: on tangent track φ_D = −φ_SE for every speed; a cant-deficiency sweep needs a finite radius",
                            case.at(SECTION, "radius")
                        );
                    }
                    for (key, v) in [("from", from), ("to", to)] {
                        if v + superelevation < 0.0 {
                            bail!(
                                "{}: φ_D = {v} rad is below −φ_SE = {} rad: that would need V² < 0",
                                case.at(sec, key),
                                -superelevation
                            );
                        }
                    }
                }
            }
        }
    }
    Ok(CurveSweep {
        variable,
        from,
        to,
        points,
    })
}

impl CurvingInputs {
    /// The operating points in order. A speed or cant-deficiency sweep is
    /// equally spaced in its variable; a radius sweep equally in curvature
    /// 1/R (so in φ_D at the fixed speed).
    pub fn points(&self) -> Vec<Point> {
        let Some(s) = self.sweep else {
            return vec![Point {
                speed: self.speed.unwrap_or(0.0),
                radius: self.radius.unwrap_or(f64::INFINITY),
            }];
        };
        let t = |i: usize| i as f64 / (s.points - 1) as f64;
        (0..s.points)
            .map(|i| match s.variable {
                SweepVariable::Speed => Point {
                    speed: s.from + t(i) * (s.to - s.from),
                    radius: self.radius.unwrap_or(f64::INFINITY),
                },
                SweepVariable::Radius => {
                    let k = 1.0 / s.from + t(i) * (1.0 / s.to - 1.0 / s.from);
                    Point {
                        speed: self.speed.unwrap_or(0.0),
                        radius: 1.0 / k,
                    }
                }
                SweepVariable::CantDeficiency => {
                    let phi_d = s.from + t(i) * (s.to - s.from);
                    let total = phi_d + self.superelevation;
                    match (self.speed, self.radius) {
                        (Some(v), _) => Point {
                            speed: v,
                            radius: if total > 0.0 {
                                v * v / (GRAVITY * total)
                            } else {
                                f64::INFINITY
                            },
                        },
                        (None, r) => {
                            let r = r.unwrap_or(f64::INFINITY);
                            Point {
                                speed: (r * GRAVITY * total).max(0.0).sqrt(),
                                radius: r,
                            }
                        }
                    }
                }
            })
            .collect()
    }
}

/// A validated `wheelrail curve` case.
pub struct CurveCase {
    /// `title`
    pub title: Option<String>,
    /// `[wheelset]`, `[track]`, `[geometry]`
    pub geometry: GeometryCase,
    /// `[materials]`
    pub materials: MaterialPair,
    /// `[curving]`
    pub curving: CurvingInputs,
}

/// Reads and validates a curving case: the geometry sections as for
/// `wheelrail geometry`, `[materials]` and `[curving]`.
pub fn load_case(file: &CaseFile) -> Result<CurveCase> {
    if file.raw.curving.is_none() {
        bail!("{}: no [curving] section (see docs/case-files.md)", file.path.display());
    }
    for (section, given) in [
        ("hertz", file.raw.hertz.is_some()),
        ("patch", file.raw.patch.is_some()),
        ("creep", file.raw.creep.is_some()),
    ] {
        if given {
            bail!(
                "{}: [{section}] is not used by `wheelrail curve` (contact patches come from the geometry, the creep model from [curving] model); remove it",
                file.path.display()
            );
        }
    }
    let geometry = geometry::load_case(file)?;
    let materials = file.materials()?;
    let curving = load_curving(file, geometry.track.gauge)?;
    Ok(CurveCase {
        title: file.raw.title.clone(),
        geometry,
        materials,
        curving,
    })
}

/// The solver's inputs built from a case: contact geometry and creep model.
pub struct Prepared {
    /// the branches of the contact table with their Hertz ellipses
    pub geometry: CurvingGeometry,
    /// the creep model
    pub model: Box<dyn CreepModel>,
    /// Newton's options
    pub newton: NewtonOptions,
    /// x_f toward the left and the right \[m\]
    pub x_f: (Option<f64>, Option<f64>),
}

impl CurveCase {
    /// Computes the contact table and the curving geometry and builds the model.
    pub fn prepare(&self) -> Result<Prepared> {
        let g = &self.geometry;
        let solver =
            ContactSolver::new(&g.wheelset, &g.track, g.search.clone()).context("setting up the contact search")?;
        let table = contact_table(&solver, &g.table).context("the contact-geometry table")?;
        let x_f = (table.x_f_left, table.x_f_right);
        let geometry =
            CurvingGeometry::new(&solver, &table, &self.materials).context("the curving geometry (branches, Hertz)")?;
        let c = &self.curving;
        let model: Box<dyn CreepModel> = match c.model {
            ModelName::Linear => Box::new(Linear),
            ModelName::Heuristic => Box::new(Heuristic),
            ModelName::Fastsim => Box::new(
                Fastsim::new(FastsimGrid {
                    nx: c.fastsim_grid.0,
                    ny: c.fastsim_grid.1,
                })
                .map_err(|e| anyhow!("[curving.fastsim] nx / ny: {e}"))?,
            ),
            ModelName::Polach => {
                let mut p = Polach::default();
                if let Some(k) = c.polach_k.0 {
                    p.k_a = k;
                }
                p.k_s = c.polach_k.1.unwrap_or(p.k_s.min(p.k_a));
                p.validate().map_err(|e| anyhow!("[curving.polach] k_a / k_s: {e}"))?;
                Box::new(p)
            }
            ModelName::Exact => Box::new(
                Exact::new(c.exact_grid.0, c.exact_grid.1).map_err(|e| anyhow!("[curving.exact] nx / ny: {e}"))?,
            ),
        };
        let mut newton = NewtonOptions::default();
        if let Some(t) = c.tolerance {
            newton.step_tolerance = t;
        }
        if let Some(n) = c.max_iterations {
            newton.max_iterations = n;
        }
        if let Some(h) = c.jacobian_step {
            newton.jacobian_step = h;
        }
        Ok(Prepared {
            geometry,
            model,
            newton,
            x_f,
        })
    }

    /// The operating points of the case.
    pub fn operating_points(&self) -> Vec<Operating> {
        let c = &self.curving;
        c.points()
            .into_iter()
            .map(|p| Operating {
                speed: p.speed,
                radius: p.radius,
                direction: if c.right_hand {
                    CurveDirection::Right
                } else {
                    CurveDirection::Left
                },
                superelevation: c.superelevation,
            })
            .collect()
    }

    /// The outer (flanging) side of the curve.
    pub fn outer_side(&self) -> Side {
        if self.curving.right_hand {
            Side::Left
        } else {
            Side::Right
        }
    }
}

/// Solves every operating point of a prepared case, in order, each from
/// the last converged one; `tick` after each point.
pub fn solve_all(
    case: &CurveCase,
    prepared: &Prepared,
    tick: &mut dyn FnMut(usize),
) -> Vec<(Operating, Result<CurvingSolution, CurvingError>)> {
    let problem = CurvingProblem {
        geometry: &prepared.geometry,
        load: WheelsetLoad::new(case.curving.axle_load),
        friction: case.curving.friction,
        model: prepared.model.as_ref(),
        newton: prepared.newton,
        terms: Terms::default(),
        validity: Validity::default(),
        patches: wheelrail_curving::PatchSource::Hertz,
    };
    let ops = case.operating_points();
    let results = wheelrail_curving::sweep(&problem, &ops, tick);
    ops.into_iter().zip(results).collect()
}

/// One contact of a point, as `--json` prints it (SI; forces on the wheel).
#[derive(Clone, Debug, Serialize)]
pub struct ContactOut {
    /// "left" / "right"
    pub wheel: Side,
    /// "tread" / "flange" (contact angle above 45°)
    pub kind: ContactKind,
    /// N \[N\]
    pub n: f64,
    /// Fx \[N\]
    pub fx: f64,
    /// Fy \[N\]
    pub fy: f64,
    /// the spin moment used in the equations \[N·m\]
    pub mz: f64,
    /// the creep model's own Mz \[N·m\] (null when the model gives none)
    pub mz_model: Option<f64>,
    /// δ \[rad\]
    pub delta: f64,
    /// r \[m\]
    pub r: f64,
    /// lateral position in the track frame \[m\]
    pub y_track: f64,
    /// ξ, η [-], φ \[1/m\]
    pub xi: f64,
    pub eta: f64,
    pub phi: f64,
    /// Hertz semi-axes \[m\]
    pub a: f64,
    pub b: f64,
    /// Tγ \[N\]: wear number `|Fx ξ| + |Fy η| + |Mz φ|` (Mz the one used
    /// in the equations)
    pub wear_number: f64,
}

/// Per-wheel L/V and Nadal.
#[derive(Clone, Debug, Serialize)]
pub struct WheelOut {
    pub wheel: Side,
    /// L/V [-]: lateral force of the rail toward the track centre over the vertical force
    pub l_over_v: f64,
    /// Nadal's limit [-] at the track-frame angle of the wheel's loaded
    /// flange contact (δ > 45°, δ plus the roll toward this wheel); null
    /// when the wheel has no flange contact
    pub nadal_limit: Option<f64>,
    /// the largest contact angle of the wheel \[rad\]
    pub max_delta: f64,
    /// Tγ summed over the wheel's contacts \[N\]
    pub wear_number: f64,
}

/// One operating point as `--json` prints it: the keys, SI, and
/// extras. A point that failed has `converged = false`, `reason`, and null
/// where there is no value (never NaN).
#[derive(Clone, Debug, Serialize)]
pub struct PointOut {
    /// V \[m/s\]
    pub speed: f64,
    /// R \[m\] (null for tangent track)
    pub radius: Option<f64>,
    /// φ_D \[rad\]
    pub cant_deficiency: f64,
    /// lateral shift \[m\], positive toward the left rail
    pub x: Option<f64>,
    /// yaw θ about +z \[rad\]
    pub yaw: Option<f64>,
    /// β̇ \[rad/s\]
    pub spin_change: Option<f64>,
    pub contacts: Vec<ContactOut>,
    /// the largest equation residual relative to the axle load (moments: W·a)
    pub residual_max: Option<f64>,
    pub converged: bool,
    pub two_point: bool,
    /// "single_point", "two_point_tread", "flange", "flange_only"; null when failed
    pub regime: Option<String>,
    /// the shift of a two-point regime \[m\]
    pub regime_shift: Option<f64>,
    /// angle of attack \[rad\]: `s_c θ`, positive when the wheelset's
    /// front is turned toward the outer rail (s_c = +1 right-hand curve)
    pub angle_of_attack: Option<f64>,
    /// roll \[rad\]
    pub roll: Option<f64>,
    /// the five residuals \[N, N, N·m, N·m, N·m\] (lateral, vertical, yaw, roll, spin)
    pub residuals: Option<[f64; 5]>,
    pub iterations: Option<usize>,
    pub wheels: Vec<WheelOut>,
    /// why the point did not converge
    pub reason: Option<String>,
}

fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

/// The record of one point.
pub fn point_out(op: &Operating, result: &Result<CurvingSolution, CurvingError>) -> PointOut {
    let cant_deficiency = op.cant_deficiency(GRAVITY);
    match result {
        Ok(s) => {
            let (regime_shift, regime) = match s.regime {
                wheelrail_curving::Regime::TwoPointTread { shift } | wheelrail_curving::Regime::Flange { shift } => {
                    (Some(shift), s.regime.name())
                }
                _ => (None, s.regime.name()),
            };
            PointOut {
                speed: op.speed,
                radius: finite(op.radius),
                cant_deficiency,
                // + 0.0 turns an exact −0 (the centred wheelset) into 0
                x: Some(s.x + 0.0),
                yaw: Some(s.yaw + 0.0),
                spin_change: Some(s.spin_change + 0.0),
                contacts: s
                    .contacts
                    .iter()
                    .map(|c| ContactOut {
                        wheel: c.wheel,
                        kind: c.kind,
                        n: c.n,
                        fx: c.fx,
                        fy: c.fy,
                        mz: c.mz_used,
                        mz_model: c.mz,
                        delta: c.delta,
                        r: c.r,
                        y_track: c.y_track,
                        xi: c.creepage.xi,
                        eta: c.creepage.eta,
                        phi: c.creepage.phi,
                        a: c.a,
                        b: c.b,
                        wear_number: c.wear_number,
                    })
                    .collect(),
                residual_max: Some(s.residual_max),
                converged: s.converged,
                two_point: s.two_point,
                regime: Some(regime.to_string()),
                regime_shift,
                angle_of_attack: Some(s.angle_of_attack),
                roll: Some(s.roll),
                residuals: Some(s.residuals),
                iterations: Some(s.iterations),
                wheels: s
                    .wheels
                    .iter()
                    .map(|w| WheelOut {
                        wheel: w.wheel,
                        l_over_v: w.l_over_v,
                        nadal_limit: w.nadal_limit,
                        max_delta: w.max_delta,
                        wear_number: s
                            .contacts
                            .iter()
                            .filter(|c| c.wheel == w.wheel)
                            .map(|c| c.wear_number)
                            .sum(),
                    })
                    .collect(),
                reason: (!s.converged).then(|| {
                    format!(
                        "Newton stopped after {} iterations with the largest scaled residual {:e}",
                        s.iterations, s.residual_max
                    )
                }),
            }
        }
        Err(e) => PointOut {
            speed: op.speed,
            radius: finite(op.radius),
            cant_deficiency,
            x: None,
            yaw: None,
            spin_change: None,
            contacts: Vec::new(),
            residual_max: match e {
                CurvingError::NotConverged { worst_residual, .. } => finite(*worst_residual),
                _ => None,
            },
            converged: false,
            two_point: false,
            regime: None,
            regime_shift: None,
            angle_of_attack: None,
            roll: None,
            residuals: match e {
                CurvingError::NotConverged { residuals, .. } if residuals.iter().all(|r| r.is_finite()) => {
                    Some(*residuals)
                }
                _ => None,
            },
            iterations: match e {
                CurvingError::NotConverged { iterations, .. } => Some(*iterations),
                _ => None,
            },
            wheels: Vec::new(),
            reason: Some(e.to_string()),
        },
    }
}

/// The contacts of a wheel, in the solver's order (inner point first on a
/// two-point wheel).
fn wheel_contacts(p: &PointOut, wheel: Side) -> Vec<&ContactOut> {
    p.contacts.iter().filter(|c| c.wheel == wheel).collect()
}

fn kind_name(k: ContactKind) -> &'static str {
    match k {
        ContactKind::Tread => "tread",
        ContactKind::Flange => "flange",
    }
}

/// `curve.csv`: one row per point; per wheel two contact slots (the
/// second empty in single-point contact); empty cells where there is no value.
pub fn points_csv(points: &[PointOut]) -> Result<String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let mut header: Vec<String> = [
        "speed_m_s",
        "radius_m",
        "cant_deficiency_rad",
        "x_m",
        "yaw_rad",
        "spin_change_rad_s",
        "angle_of_attack_rad",
        "roll_rad",
        "regime",
        "two_point",
        "converged",
        "iterations",
        "residual_max",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    for wheel in ["left", "right"] {
        for slot in 1..=2 {
            for q in [
                "kind",
                "n_n",
                "fx_n",
                "fy_n",
                "mz_nm",
                "delta_rad",
                "r_m",
                "xi",
                "eta",
                "phi_1_m",
                "wear_n",
            ] {
                header.push(format!("{wheel}{slot}_{q}"));
            }
        }
        for q in ["l_over_v", "nadal_limit", "wear_n"] {
            header.push(format!("{wheel}_{q}"));
        }
    }
    header.push("reason".into());
    w.write_record(&header)?;
    let opt = |v: Option<f64>| v.map(format_number).unwrap_or_default();
    for p in points {
        let mut row: Vec<String> = vec![
            format_number(p.speed),
            p.radius.map(format_number).unwrap_or_else(|| "inf".into()),
            format_number(p.cant_deficiency),
            opt(p.x),
            opt(p.yaw),
            opt(p.spin_change),
            opt(p.angle_of_attack),
            opt(p.roll),
            p.regime.clone().unwrap_or_default(),
            p.two_point.to_string(),
            p.converged.to_string(),
            p.iterations.map(|n| n.to_string()).unwrap_or_default(),
            opt(p.residual_max),
        ];
        for wheel in [Side::Left, Side::Right] {
            let cs = wheel_contacts(p, wheel);
            for slot in 0..2 {
                match cs.get(slot) {
                    Some(c) => {
                        row.push(kind_name(c.kind).into());
                        for v in [c.n, c.fx, c.fy, c.mz, c.delta, c.r, c.xi, c.eta, c.phi, c.wear_number] {
                            row.push(format_number(v));
                        }
                    }
                    None => row.extend(std::iter::repeat_n(String::new(), 11)),
                }
            }
            match p.wheels.iter().find(|w| w.wheel == wheel) {
                Some(wo) => {
                    row.push(format_number(wo.l_over_v));
                    row.push(wo.nadal_limit.map(format_number).unwrap_or_default());
                    row.push(format_number(wo.wear_number));
                }
                None => row.extend(std::iter::repeat_n(String::new(), 3)),
            }
        }
        row.push(p.reason.clone().unwrap_or_default());
        w.write_record(&row)?;
    }
    Ok(String::from_utf8(w.into_inner().map_err(|e| anyhow!("{e}"))?)?)
}

/// The abscissa of the plots against the swept variable: its value, label.
fn swept_axis(case: &CurveCase, p: &PointOut) -> f64 {
    match case.curving.sweep.map(|s| s.variable) {
        Some(SweepVariable::Speed) => p.speed,
        Some(SweepVariable::Radius) => p.radius.unwrap_or(f64::NAN),
        _ => p.cant_deficiency,
    }
}

fn swept_label(case: &CurveCase) -> &'static str {
    match case.curving.sweep.map(|s| s.variable) {
        Some(SweepVariable::Speed) => "speed V [m/s]",
        Some(SweepVariable::Radius) => "curve radius R [m]",
        _ => "cant deficiency φ_D [rad]",
    }
}

const PHI_D_LABEL: &str = "cant deficiency φ_D [rad]";

fn series(
    points: &[PointOut],
    name: &str,
    xf: &dyn Fn(&PointOut) -> f64,
    yf: &dyn Fn(&PointOut) -> Option<f64>,
) -> Series {
    Series::line(
        name,
        points
            .iter()
            .map(|p| {
                (
                    xf(p),
                    if p.converged {
                        yf(p).unwrap_or(f64::NAN)
                    } else {
                        f64::NAN
                    },
                )
            })
            .collect(),
    )
}

/// The normal force of a wheel's contact of one kind, summed (0 when the
/// point has none of that kind, NaN when failed).
fn normal(p: &PointOut, wheel: Side, kind: ContactKind) -> Option<f64> {
    if !p.converged {
        return None;
    }
    Some(
        p.contacts
            .iter()
            .filter(|c| c.wheel == wheel && c.kind == kind)
            .map(|c| c.n)
            .sum(),
    )
}

/// The panels: x and yaw, spin change, normal loads, L/V; against `x` (`x_label`).
pub fn panels(
    points: &[PointOut],
    xf: &dyn Fn(&PointOut) -> f64,
    x_label: &str,
    outer: Side,
    x_f: Option<f64>,
) -> [Vec<Panel>; 4] {
    let mm = 1e3;
    let mut shift = vec![series(points, "lateral shift x", xf, &|p| p.x.map(|v| v * mm))];
    if let Some(xf_v) = x_f {
        let s = outer.sign() * xf_v * mm;
        shift.push(Series::line(
            "flange contact x_f",
            points.iter().map(|p| (xf(p), s)).collect(),
        ));
    }
    let shift_yaw = vec![
        Panel {
            title: "lateral shift of the wheelset (+ toward the left rail)".into(),
            x_label: x_label.into(),
            y_label: "x [mm]".into(),
            series: shift,
        },
        Panel {
            title: "yaw angle (about +z)".into(),
            x_label: x_label.into(),
            y_label: "yaw θ [mrad]".into(),
            series: vec![series(points, "yaw θ", xf, &|p| p.yaw.map(|v| v * 1e3))],
        },
    ];
    let spin = vec![Panel {
        title: "steady change of the wheelset spin rate".into(),
        x_label: x_label.into(),
        y_label: "β̇ [rad/s]".into(),
        series: vec![series(points, "β̇", xf, &|p| p.spin_change)],
    }];
    let kn = 1e-3;
    let mut normal_series = Vec::new();
    for wheel in [Side::Left, Side::Right] {
        for kind in [ContactKind::Tread, ContactKind::Flange] {
            let any = points
                .iter()
                .any(|p| p.contacts.iter().any(|c| c.wheel == wheel && c.kind == kind));
            if !any {
                continue;
            }
            normal_series.push(series(points, &format!("{wheel} {}", kind_name(kind)), xf, &|p| {
                normal(p, wheel, kind).map(|v| v * kn)
            }));
        }
    }
    let normal = vec![Panel {
        title: "normal forces on the wheels (flange force once flanging)".into(),
        x_label: x_label.into(),
        y_label: "N [kN]".into(),
        series: normal_series,
    }];
    let lv_of = |wheel: Side| move |p: &PointOut| p.wheels.iter().find(|w| w.wheel == wheel).map(|w| w.l_over_v);
    let nadal_of =
        |wheel: Side| move |p: &PointOut| p.wheels.iter().find(|w| w.wheel == wheel).and_then(|w| w.nadal_limit);
    let lv = vec![Panel {
        title: "L/V per wheel with Nadal's limit at its flange contact's angle".into(),
        x_label: x_label.into(),
        y_label: "L/V [-]".into(),
        series: vec![
            series(points, "left L/V", xf, &lv_of(Side::Left)),
            series(points, "right L/V", xf, &lv_of(Side::Right)),
            series(points, &format!("Nadal limit, {outer} wheel"), xf, &nadal_of(outer)),
        ],
    }];
    [shift_yaw, spin, normal, lv]
}

/// All output files of a run, computed before anything is written.
pub fn outputs(case: &CurveCase, prepared: &Prepared, points: &[PointOut]) -> Result<Outputs> {
    let mut files = Outputs::default();
    files.add("curve.csv", points_csv(points)?);
    if points.len() > 1 {
        let outer = case.outer_side();
        let x_f = match outer {
            Side::Left => prepared.x_f.0,
            Side::Right => prepared.x_f.1,
        };
        let title = case.title.clone().unwrap_or_else(|| "steady curving".into());
        let by_swept = panels(points, &|p| swept_axis(case, p), swept_label(case), outer, x_f);
        let by_phi = panels(points, &|p| p.cant_deficiency, PHI_D_LABEL, outer, x_f);
        let mut shift_yaw = by_swept[0].clone();
        if case.curving.sweep.map(|s| s.variable) != Some(SweepVariable::CantDeficiency) {
            shift_yaw.extend(by_phi[0].iter().cloned());
        }
        files.add("curve.svg", stacked_svg(&title, &shift_yaw, 900, 300)?);
        files.add("curve_spin.svg", stacked_svg(&title, &by_phi[1], 900, 360)?);
        files.add("curve_normal.svg", stacked_svg(&title, &by_phi[2], 900, 420)?);
        files.add("curve_lv.svg", stacked_svg(&title, &by_phi[3], 900, 420)?);
    }
    Ok(files)
}

/// A progress bar on a terminal for runs expected to take more than about a second.
fn progress_bar(case: &CurveCase, n: usize) -> ProgressBar {
    let per_point = match case.curving.model {
        ModelName::Fastsim => {
            let (nx, ny) = case.curving.fastsim_grid;
            2e-7 * (nx * ny) as f64 * 100.0
        }
        // some 100 contact evaluations per point (Newton with forward differences)
        ModelName::Exact => {
            let (nx, ny) = case.curving.exact_grid;
            300.0 * crate::commands::creep::exact_work(nx, ny) as f64 * 16e-9
        }
        _ => 1e-3,
    };
    if per_point * n as f64 > 1.0 {
        ProgressBar::new(n as u64).with_style(
            ProgressStyle::with_template("{bar:40} {pos}/{len} points, {eta} left").expect("static template"),
        )
    } else {
        ProgressBar::hidden()
    }
}

pub fn run(path: &Path, common: &CommonArgs) -> Result<()> {
    let file = CaseFile::load(path)?;
    let case = load_case(&file)?;
    let prepared = case.prepare().with_context(|| file.path.display().to_string())?;
    let outer = case.outer_side();
    let outer_x_f = match outer {
        Side::Left => prepared.x_f.0,
        Side::Right => prepared.x_f.1,
    };
    if outer_x_f.is_none() {
        let (lo, hi) = prepared.geometry.range();
        eprintln!(
            "warning: {}: no flange contact of the {outer} (outer) wheel within the table's shifts {:.2} … {:.2} mm; a point that pushes the wheelset beyond them will not converge: extend [geometry] {}",
            file.path.display(),
            lo * 1e3,
            hi * 1e3,
            if outer == Side::Left { "shift_max" } else { "shift_min" }
        );
    }
    let n = case.operating_points().len();
    let bar = progress_bar(&case, n);
    let results = solve_all(&case, &prepared, &mut |_| bar.inc(1));
    bar.finish_and_clear();
    let points: Vec<PointOut> = results.iter().map(|(op, r)| point_out(op, r)).collect();
    let failed: Vec<&PointOut> = points.iter().filter(|p| !p.converged).collect();
    if failed.len() == points.len() {
        for p in failed.iter().take(5) {
            eprintln!(
                "V = {:.4} m/s, R = {} m: {}",
                p.speed,
                p.radius.map(|r| format!("{r:.3}")).unwrap_or_else(|| "inf".into()),
                p.reason.as_deref().unwrap_or("")
            );
        }
        bail!(
            "{}: no operating point converged ({} tried); nothing written",
            file.path.display(),
            points.len()
        );
    }
    for p in &failed {
        eprintln!(
            "warning: {}: the point V = {:.4} m/s, R = {} m (φ_D = {:.5} rad) did not converge: {}",
            file.path.display(),
            p.speed,
            p.radius.map(|r| format!("{r:.3}")).unwrap_or_else(|| "inf".into()),
            p.cant_deficiency,
            p.reason.as_deref().unwrap_or("")
        );
    }
    let files = outputs(&case, &prepared, &points)?;
    let dir = common.out_dir(&path.to_string_lossy());
    files.write_all(&dir)?;
    if common.json {
        say(serde_json::to_string_pretty(&points)?);
        return Ok(());
    }
    print_text(&case, &prepared, &points);
    say(format!("wrote {} files to {}", files.into_files().len(), dir.display()));
    Ok(())
}

fn print_text(case: &CurveCase, prepared: &Prepared, points: &[PointOut]) {
    if let Some(t) = &case.title {
        say(t);
    }
    let c = &case.curving;
    let mm = |v: Option<f64>| v.map(|v| format!("{:.3} mm", v * 1e3)).unwrap_or_else(|| "none".into());
    say(format!(
        "W = {:.1} N, μ = {}, model {}, {}-hand curve, φ_SE = {:.5} rad; semi-gauge a = {:.4} m (contact points, centred); x_f left {}, right {}",
        c.axle_load,
        c.friction,
        CURVE_MODELS.iter().find(|m| m.1 == c.model).map(|m| m.0).unwrap_or("?"),
        if c.right_hand { "right" } else { "left" },
        c.superelevation,
        prepared.geometry.semi_gauge(),
        mm(prepared.x_f.0),
        mm(prepared.x_f.1)
    ));
    say(format!(
        "{:>9} {:>10} {:>9} {:>9} {:>9} {:>10} {:>10} {:>10} {:>16} {:>9}",
        "V [m/s]", "R [m]", "φ_D", "x [mm]", "θ [mrad]", "β̇ [rad/s]", "N_L [kN]", "N_R [kN]", "regime", "resid."
    ));
    let n = points.len();
    let mut shown: Vec<usize> = if n <= 25 {
        (0..n).collect()
    } else {
        (0..n).step_by(n.div_ceil(20)).chain([n - 1]).collect()
    };
    shown.dedup();
    for &i in &shown {
        let p = &points[i];
        let sum_n = |w: Side| -> String {
            if p.converged {
                format!("{:.3}", wheel_contacts(p, w).iter().map(|c| c.n).sum::<f64>() / 1e3)
            } else {
                "—".into()
            }
        };
        let f = |v: Option<f64>, k: f64, d: usize| v.map(|v| format!("{:.*}", d, v * k)).unwrap_or_else(|| "—".into());
        say(format!(
            "{:>9.4} {:>10} {:>9.5} {:>9} {:>9} {:>10} {:>10} {:>10} {:>16} {:>9}",
            p.speed,
            p.radius.map(|r| format!("{r:.2}")).unwrap_or_else(|| "inf".into()),
            p.cant_deficiency,
            f(p.x, 1e3, 4),
            f(p.yaw, 1e3, 4),
            f(p.spin_change, 1.0, 5),
            sum_n(Side::Left),
            sum_n(Side::Right),
            if p.converged {
                p.regime.clone().unwrap_or_default()
            } else {
                "NOT CONVERGED".into()
            },
            p.residual_max.map(|r| format!("{r:.1e}")).unwrap_or_else(|| "—".into())
        ));
    }
    if shown.len() < n {
        let swept = c.sweep.map(|s| s.variable.name()).unwrap_or("point");
        say(format!(
            "({n} points of the {swept} sweep; {} shown; all in curve.csv)",
            shown.len()
        ));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn curving(text: &str) -> Result<CurvingInputs> {
        let file = CaseFile::from_text(text, Path::new("t.toml"))?;
        load_curving(&file, 1.435)
    }

    /// A radius sweep is equally spaced in curvature: 1/R_i = 1/R_0 + i Δ,
    /// ends included (1/3000 … 1/300 in 4 steps: Δ = 7.5e-4 1/m).
    #[test]
    fn radius_sweep_is_equally_spaced_in_curvature() {
        let c = curving(
            "[curving]\naxle_load = \"160 kN\"\nfriction = 0.4\nspeed = \"20 m/s\"\n[curving.sweep]\nvariable = \"radius\"\nfrom = \"3000 m\"\nto = \"300 m\"\npoints = 5\n",
        )
        .unwrap();
        let p = c.points();
        assert_eq!(p.len(), 5);
        for (i, q) in p.iter().enumerate() {
            let k = 1.0 / 3000.0 + i as f64 * 7.5e-4;
            assert!((1.0 / q.radius - k).abs() < 1e-15, "{i}: {q:?}");
            assert_eq!(q.speed, 20.0);
        }
        assert!((p[4].radius - 300.0).abs() < 1e-9);
    }

    /// A cant-deficiency sweep derives the free variable so that
    /// V²/(R g) − φ_SE = φ_D (Moas eq 5.12) holds at every point; the cant
    /// height gives φ_SE = asin(h / base), here 0.1/1.5.
    #[test]
    fn cant_deficiency_sweep_derives_speed_or_radius() {
        for fixed in ["radius = \"500 m\"", "speed = \"20 m/s\""] {
            let c = curving(&format!(
                "[curving]\naxle_load = \"160 kN\"\nfriction = 0.4\n{fixed}\ncant = \"100 mm\"\ncant_base = \"1500 mm\"\n[curving.sweep]\nvariable = \"cant_deficiency\"\nfrom = -0.05\nto = \"100 mrad\"\npoints = 4\n"
            ))
            .unwrap();
            let se = (0.1f64 / 1.5).asin();
            assert!((c.superelevation - se).abs() < 1e-15);
            for (i, p) in c.points().iter().enumerate() {
                let phi_d = -0.05 + 0.05 * i as f64;
                let got = p.speed * p.speed / (p.radius * GRAVITY) - se;
                assert!((got - phi_d).abs() < 1e-12, "{fixed}, point {i}: φ_D {got} vs {phi_d}");
            }
        }
    }

    /// Inputs that contradict each other or would be ignored are errors naming the keys.
    #[test]
    fn contradictions_name_their_keys() {
        let head = "[curving]\naxle_load = \"160 kN\"\nfriction = 0.4\n";
        for (body, key) in [
            ("speed = \"20 m/s\"\n", "[curving] radius"),
            ("speed = \"20 m/s\"\nradius = \"500 m\"\nsuperelevation = 0.1\ncant_base = \"1.5 m\"\n", "[curving] cant_base"),
            ("speed = \"20 m/s\"\nradius = \"500 m\"\ncant = \"2 m\"\n", "[curving] cant"),
            ("speed = \"20 m/s\"\nradius = \"500 m\"\ndirection = \"up\"\n", "[curving] direction"),
            ("speed = \"20 m/s\"\nradius = \"500 m\"\n[curving.sweep]\nvariable = \"cant_deficiency\"\nfrom = 0\nto = 0.1\n", "[curving] speed / radius"),
            ("radius = \"inf\"\n[curving.sweep]\nvariable = \"cant_deficiency\"\nfrom = 0\nto = 0.1\n", "[curving] radius"),
            ("speed = \"20 m/s\"\n[curving.sweep]\nvariable = \"radius\"\nfrom = \"300 m\"\nto = \"300 m\"\n", "[curving.sweep] from / to"),
            ("speed = \"20 m/s\"\nradius = \"500 m\"\n[curving.polach]\nk_a = 0.5\n", "[curving.polach]"),
            ("speed = \"20 m/s\"\nradius = \"500 m\"\n[curving.exact]\nnx = 8\n", "[curving.exact]"),
            ("speed = \"20 m/s\"\nradius = \"500 m\"\nmodel = \"exact\"\n[curving.exact]\nnx = 500\n", "[curving.exact] nx"),
        ] {
            let e = curving(&format!("{head}{body}")).unwrap_err().to_string();
            assert!(e.contains("t.toml") && e.contains(key), "{key}: {e}");
        }
    }
}
