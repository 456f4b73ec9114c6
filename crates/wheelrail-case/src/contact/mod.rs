//! The `contact` study (`wheelrail contact CASE.toml`): one contact problem solved by Kalker's
//! exact half-space theory (boundary elements, `wheelrail_contact::exact`).
//!
//! The undeformed gap comes from `[hertz]` (the quadratic A x² + B y²), the
//! thesis' Example #2 bodies (`[contact.moas_example2]`) or two real
//! profiles at a lateral shift (`[wheelset]`, `[track]`, `[geometry]` and
//! `[contact.profiles]`, one reference plane per contact region of the
//! wheel). The normal problem is solved for the load (or the approach);
//! then, for `problem = "rolling"` or `"shift"`, the tangential problem on
//! that pressure. Outputs (docs/case-files.md, `[contact]`): `grid.csv`,
//! `pressure.svg`, `traction.svg` (tangential problems), and with `--json`
//! the totals: one object, or for the `profiles` gap an array with one
//! object per contact region.
//!
//! For the `profiles` gap, contact that reaches the cut between two contact
//! regions (their planes meet at the wheel arc-length midpoint between the
//! contact groups) is refused unless `[contact.profiles]
//! allow_joined_regions = true` (`wheelrail_contact::problem::regions`); shifts
//! outside `[geometry] shift_min … shift_max` are refused and shifts beyond
//! the flange-contact shift warned about; p_max/G above
//! [`PLAUSIBLE_PRESSURE_RATIO`] is warned about; files of this command's
//! output names left in the output folder are deleted before writing.
//!
//! The contact problem itself (the gap of each patch, the potential contact
//! area, the load sharing, the region cuts, the force target, the flange
//! onset) is the library's `wheelrail_contact::problem`; this command
//! validates the case into its options, calls it, names the case-file key
//! of each library error and prints the warnings.
//!
//! | module | holds |
//! |---|---|
//! | this file | the case file: raw `[contact]` → validated [`ContactCase`]; [`study`] |
//! | `patch` | the patches of a case (labels, where they sit), the library calls, its errors named by key |
//! | `totals` | totals for `--json` ([`PatchTotals`]) |

mod patch;
mod totals;

pub use patch::{solve, NormalPatch, PatchResult, SurfaceInfo};
pub use totals::{totals, PatchTotals};

use crate::case::CaseFile;
use crate::{geometry, hertz};
use anyhow::{bail, Context, Result};
use serde::{Deserialize, Serialize};
use wheelrail_contact::creep::{Creepage, MAX_CREEPAGE, MAX_SPIN_CREEPAGE};
use wheelrail_contact::exact::tangential::{RigidShift, TangentialOptions};
use wheelrail_contact::exact::{HalfSpace, NormalOptions};
use wheelrail_contact::problem::{flange_onset_before, GapShape, ProblemOptions, TangentialProblem};
use wheelrail_contact::{HertzGeometry, HertzSolution};
use wheelrail_core::fmt::Sig;
use wheelrail_core::{Dimension, MaterialPair, RawQuantity};
use wheelrail_geometry::{gap_surfaces_for_row, ContactSolver, GapOptions, GapSurface, Side, SurfaceEnd};

/// `[contact]`: the gap, the load, the grid and the problem of one exact solve.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawContact {
    /// `"hertz"` (from `[hertz]`), `"moas_example2"` or `"profiles"`
    pub gap: Option<String>,
    /// `"normal"`, `"rolling"` or `"shift"`
    pub problem: Option<String>,
    /// N: total normal load (not with the `hertz` gap, whose load is `[hertz] normal_load`)
    pub normal_load: Option<RawQuantity>,
    /// δ: approach of the two bodies instead of the load
    pub approach: Option<RawQuantity>,
    /// μ: Coulomb friction (tangential problems)
    pub friction: Option<RawQuantity>,
    /// ξ (rolling)
    pub xi: Option<RawQuantity>,
    /// η (rolling)
    pub eta: Option<RawQuantity>,
    /// φ (rolling)
    pub phi: Option<RawQuantity>,
    /// Fx target of the transient shift
    pub force_x: Option<RawQuantity>,
    /// Fy target of the transient shift
    pub force_y: Option<RawQuantity>,
    /// rigid shift of the wheel over the rail along x (transient shift)
    pub shift_x: Option<RawQuantity>,
    /// rigid shift along y (transient shift)
    pub shift_y: Option<RawQuantity>,
    /// rigid rotation about the normal (transient shift)
    pub rotation: Option<RawQuantity>,
    /// `[contact.grid]`
    pub grid: Option<RawContactGrid>,
    /// `[contact.moas_example2]`
    pub moas_example2: Option<RawExample2>,
    /// `[contact.profiles]`
    pub profiles: Option<RawProfileGap>,
    /// `[contact.solver]`
    pub solver: Option<RawContactSolver>,
}

/// `[contact.grid]`: the elements and the potential contact area.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawContactGrid {
    pub nx: Option<usize>,
    pub ny: Option<usize>,
    /// automatic extent: the estimated patch's box enlarged by this fraction
    pub margin: Option<RawQuantity>,
    pub x_min: Option<RawQuantity>,
    pub x_max: Option<RawQuantity>,
    pub y_min: Option<RawQuantity>,
    pub y_max: Option<RawQuantity>,
}

/// `[contact.moas_example2]`: the radii of the thesis' Example #2 bodies.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawExample2 {
    /// R1: body 1 in the rolling direction
    pub r1: RawQuantity,
    /// R'1 for y < 0 (the thesis' z < 0)
    pub r1p_negative_y: RawQuantity,
    /// R'1 for y > 0
    pub r1p_positive_y: RawQuantity,
    /// R'2: body 2 laterally
    pub r2p: RawQuantity,
}

/// `[contact.profiles]`: how the undeformed gap is sampled from the profiles.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawProfileGap {
    /// lateral shift of the wheelset (positive toward the left rail)
    pub shift: RawQuantity,
    /// `"left"` or `"right"` wheel
    pub side: String,
    pub half_width: Option<RawQuantity>,
    pub samples: Option<usize>,
    pub max_gap: Option<RawQuantity>,
    /// accept contact that reaches the cut between two contact regions
    /// (a warning and `"cut_contact": true` instead of an error)
    pub allow_joined_regions: Option<bool>,
}

/// `[contact.solver]`: tolerances of the iterative solvers.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawContactSolver {
    pub tolerance: Option<f64>,
    pub max_iterations: Option<usize>,
}

pub use wheelrail_contact::problem::{Extent, ShiftTarget, DEFAULT_GRID, DEFAULT_MARGIN};
/// The largest grid a case may ask for (nx · ny elements): 512 × 512.
pub const MAX_ELEMENTS: usize = 512 * 512;
/// Grids from this many elements (summed over the patches) show a progress spinner.
pub const PROGRESS_ELEMENTS: usize = 128 * 128;

/// Where the undeformed gap comes from.
pub enum GapKind {
    /// `h = A x² + B y²` with the Hertz solution of `[hertz]` (its load is N).
    Hertz {
        geometry: HertzGeometry,
        solution: HertzSolution,
    },
    /// The thesis' Example #2 bodies (Moas 1987 §4.5), radii \[m\].
    Example2 {
        r1: f64,
        r1p_negative_y: f64,
        r1p_positive_y: f64,
        r2p: f64,
    },
    /// One wheel of a wheelset on its rail at a lateral shift.
    Profiles {
        surfaces: Vec<GapSurface>,
        shift: f64,
        side: Side,
        /// `[contact.profiles] allow_joined_regions`
        allow_joined: bool,
        /// `[contact.profiles] max_gap` \[m\]: where the sampled gap stops
        max_gap: f64,
    },
}

/// What fixes the normal problem.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LoadSpec {
    /// total normal load \[N\] (for `profiles`: the wheel's vertical load)
    Load(f64),
    /// approach \[m\] (for `profiles`: the vertical approach of the wheel)
    Approach(f64),
}

/// The problem solved after the normal one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Problem {
    Normal,
    Rolling { friction: f64, creepage: Creepage },
    Shift { friction: f64, target: ShiftTarget },
}

impl Problem {
    /// The library's tangential problem, `None` for the normal one.
    pub fn tangential(&self) -> Option<TangentialProblem> {
        match *self {
            Problem::Normal => None,
            Problem::Rolling { friction, creepage } => Some(TangentialProblem::Rolling { friction, creepage }),
            Problem::Shift { friction, target } => Some(TangentialProblem::Shift { friction, target }),
        }
    }

    pub fn name(&self) -> &'static str {
        match self {
            Problem::Normal => "normal",
            Problem::Rolling { .. } => "rolling",
            Problem::Shift { .. } => "shift",
        }
    }
}

/// A validated `[contact]` case in SI.
pub struct ContactCase {
    pub title: Option<String>,
    pub gap: GapKind,
    pub load: LoadSpec,
    pub materials: MaterialPair,
    pub body: HalfSpace,
    pub nx: usize,
    pub ny: usize,
    pub extent: Extent,
    pub problem: Problem,
    pub normal_options: NormalOptions,
    pub tangential_options: TangentialOptions,
}

impl ContactCase {
    /// The library's options of this case.
    pub fn options(&self) -> ProblemOptions {
        ProblemOptions {
            nx: self.nx,
            ny: self.ny,
            extent: self.extent,
            normal: self.normal_options,
            tangential: self.tangential_options,
            allow_joined_regions: matches!(self.gap, GapKind::Profiles { allow_joined: true, .. }),
        }
    }
}

/// One of a few named options of `[section] key` (ignoring case), or an
/// error naming the key and listing the names (`crate::case::choice` when
/// each option needs its meaning told).
pub fn one_of<T: Copy>(case: &CaseFile, (section, key): (&str, &str), value: &str, options: &[(&str, T)]) -> Result<T> {
    let v = value.trim().to_ascii_lowercase();
    match options.iter().find(|o| o.0 == v) {
        Some(o) => Ok(o.1),
        None => bail!(
            "{}: \"{v}\" is not one of {}",
            case.at(section, key),
            options
                .iter()
                .map(|o| format!("\"{}\"", o.0))
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// Reads and validates `[contact]` with the sections its gap needs.
pub fn load_case(case: &CaseFile) -> Result<ContactCase> {
    let Some(c) = case.raw.contact.as_ref() else {
        bail!("{}: no [contact] section (see docs/case-files.md)", case.path.display());
    };
    if case.raw.creep.is_some() || case.raw.patch.is_some() {
        bail!(
            "{}: [creep] and [patch] are not used by `wheelrail contact`; remove them (or run `wheelrail creep`)",
            case.path.display()
        );
    }
    #[derive(Clone, Copy, PartialEq)]
    enum Kind {
        Hertz,
        Example2,
        Profiles,
    }
    let kind = match &c.gap {
        Some(g) => one_of(
            case,
            ("contact", "gap"),
            g,
            &[
                ("hertz", Kind::Hertz),
                ("moas_example2", Kind::Example2),
                ("profiles", Kind::Profiles),
            ],
        )?,
        None if case.raw.hertz.is_some() => Kind::Hertz,
        None => bail!(
            "{}: give the gap: \"hertz\" (with [hertz]), \"moas_example2\" (with [contact.moas_example2]) or \"profiles\" (with [wheelset], [track], [contact.profiles])",
            case.at("contact", "gap")
        ),
    };
    // sections that the chosen gap would ignore are errors
    for (section, given, needs) in [
        ("hertz", case.raw.hertz.is_some(), Kind::Hertz),
        ("contact.moas_example2", c.moas_example2.is_some(), Kind::Example2),
        ("contact.profiles", c.profiles.is_some(), Kind::Profiles),
        ("wheelset", case.raw.wheelset.is_some(), Kind::Profiles),
        ("track", case.raw.track.is_some(), Kind::Profiles),
        ("geometry", case.raw.geometry.is_some(), Kind::Profiles),
    ] {
        if given && kind != needs {
            bail!(
                "{}: [{section}] is given but not used by this gap; remove it or set the gap that uses it",
                case.at("contact", "gap")
            );
        }
    }
    let materials = case.materials()?;
    let body = HalfSpace::from_materials(&materials);
    let load_from_contact = || -> Result<LoadSpec> {
        match (&c.normal_load, &c.approach) {
            (Some(n), None) => Ok(LoadSpec::Load(case.positive(
                "contact",
                "normal_load",
                n,
                Dimension::Force,
            )?)),
            (None, Some(d)) => Ok(LoadSpec::Approach(case.positive(
                "contact",
                "approach",
                d,
                Dimension::Length,
            )?)),
            (Some(_), Some(_)) => bail!(
                "{}: give normal_load or approach, not both",
                case.at("contact", "normal_load / approach")
            ),
            (None, None) => bail!("{}: give normal_load (or approach)", case.at("contact", "normal_load")),
        }
    };
    let (gap, load) = match kind {
        Kind::Hertz => {
            if case.raw.hertz.is_none() {
                bail!(
                    "{}: the \"hertz\" gap needs a [hertz] section",
                    case.at("contact", "gap")
                );
            }
            for (key, given) in [
                ("normal_load", c.normal_load.is_some()),
                ("approach", c.approach.is_some()),
            ] {
                if given {
                    bail!(
                        "{}: the \"hertz\" gap takes its load from [hertz] normal_load; remove this key",
                        case.at("contact", key)
                    );
                }
            }
            let hc = hertz::load_case(case)?;
            let solution = HertzSolution::solve(&hc.geometry, hc.normal_load, &hc.materials)
                .with_context(|| case.at("hertz", hc.geometry_keys))?;
            (
                GapKind::Hertz {
                    geometry: hc.geometry,
                    solution,
                },
                LoadSpec::Load(hc.normal_load),
            )
        }
        Kind::Example2 => {
            let Some(e) = c.moas_example2.as_ref() else {
                bail!(
                    "{}: the \"moas_example2\" gap needs [contact.moas_example2] (r1, r1p_negative_y, r1p_positive_y, r2p)",
                    case.at("contact", "gap")
                );
            };
            let radius = |key: &str, raw: &RawQuantity| -> Result<f64> {
                let v = case.quantity("contact.moas_example2", key, raw, Dimension::Length)?;
                if v.is_nan() || v <= 0.0 {
                    bail!(
                        "{}: a convex radius > 0 is expected (inf for flat), got {v} m",
                        case.at("contact.moas_example2", key),
                        v = Sig(v)
                    );
                }
                Ok(v)
            };
            let gap = GapKind::Example2 {
                r1: radius("r1", &e.r1)?,
                r1p_negative_y: radius("r1p_negative_y", &e.r1p_negative_y)?,
                r1p_positive_y: radius("r1p_positive_y", &e.r1p_positive_y)?,
                r2p: radius("r2p", &e.r2p)?,
            };
            if let GapKind::Example2 {
                r1,
                r1p_negative_y,
                r1p_positive_y,
                r2p,
            } = gap
            {
                if r1.is_infinite()
                    || (r2p.is_infinite() && (r1p_negative_y.is_infinite() || r1p_positive_y.is_infinite()))
                {
                    bail!(
                        "{}: with these radii one direction is flat on one side: the contact is unbounded",
                        case.at("contact.moas_example2", "r1 / r1p_negative_y / r1p_positive_y / r2p")
                    );
                }
            }
            (gap, load_from_contact()?)
        }
        Kind::Profiles => {
            let Some(p) = c.profiles.as_ref() else {
                bail!(
                    "{}: the \"profiles\" gap needs [contact.profiles] (shift, side)",
                    case.at("contact", "gap")
                );
            };
            let g = geometry::load_case(case)?;
            let solver =
                ContactSolver::new(&g.wheelset, &g.track, g.search.clone()).context("setting up the contact search")?;
            let shift = case.quantity("contact.profiles", "shift", &p.shift, Dimension::Length)?;
            if !(shift.is_finite() && shift.abs() < 0.1) {
                bail!(
                    "{}: a lateral shift within ±100 mm is expected, got {shift} m",
                    case.at("contact.profiles", "shift"),
                    shift = Sig(shift)
                );
            }
            let side = match p.side.trim().to_ascii_lowercase().as_str() {
                "left" => Side::Left,
                "right" => Side::Right,
                other => bail!(
                    "{}: \"{other}\" is not \"left\" or \"right\"",
                    case.at("contact.profiles", "side")
                ),
            };
            let mut options = GapOptions::default();
            if let Some(w) = &p.half_width {
                options.half_width = case.positive("contact.profiles", "half_width", w, Dimension::Length)?;
            }
            if let Some(n) = p.samples {
                if !(3..=100_001).contains(&n) {
                    bail!(
                        "{}: expected 3 … 100001 samples, got {n}",
                        case.at("contact.profiles", "samples")
                    );
                }
                options.samples = n;
            }
            if let Some(m) = &p.max_gap {
                options.max_gap = case.positive("contact.profiles", "max_gap", m, Dimension::Length)?;
            }
            // the geometry table's range ([geometry] shift_min … shift_max) bounds the shift
            if !(g.table.y_min..=g.table.y_max).contains(&shift) {
                bail!(
                    "{}: {:.3} mm lies outside the contact-geometry range {:.3} … {:.3} mm ([geometry] shift_min … shift_max); widen that range if the shift is meant",
                    case.at("contact.profiles", "shift"),
                    shift * 1e3,
                    g.table.y_min * 1e3,
                    g.table.y_max * 1e3
                );
            }
            let row = solver
                .solve(shift)
                .with_context(|| case.at("contact.profiles", "shift"))?;
            if let Some(onset) = flange_onset_before(&solver, shift, side, g.table.y_step)
                .with_context(|| case.at("contact.profiles", "shift"))?
            {
                crate::warn::emit(format!(
                    "{}: {:.3} mm is beyond the flange-contact shift x_f ≈ {:.3} mm of the {} wheel (its primary contact is on the flange from there on; the wheel climbs its rail, and beyond the flange tip it derails)",
                    case.at("contact.profiles", "shift"),
                    shift * 1e3,
                    onset * 1e3,
                    geometry::side_name(side)
                ));
            }
            let surfaces = gap_surfaces_for_row(&solver, &row, side, &options)
                .with_context(|| case.at("contact.profiles", "shift / side"))?;
            (
                GapKind::Profiles {
                    surfaces,
                    shift,
                    side,
                    allow_joined: p.allow_joined_regions.unwrap_or(false),
                    max_gap: options.max_gap,
                },
                load_from_contact()?,
            )
        }
    };
    // the grid
    let raw_grid = c.grid.as_ref();
    let count = |key: &str, v: Option<usize>| -> Result<usize> {
        let n = v.unwrap_or(DEFAULT_GRID);
        if !(4..=1024).contains(&n) {
            bail!("{}: expected 4 … 1024 elements, got {n}", case.at("contact.grid", key));
        }
        Ok(n)
    };
    let nx = count("nx", raw_grid.and_then(|g| g.nx))?;
    let ny = count("ny", raw_grid.and_then(|g| g.ny))?;
    if nx * ny > MAX_ELEMENTS {
        bail!(
            "{}: {nx} × {ny} = {} elements is more than the {MAX_ELEMENTS} (512 × 512) accepted",
            case.at("contact.grid", "nx / ny"),
            nx * ny
        );
    }
    let extent = match raw_grid {
        Some(g) if g.x_min.is_some() || g.x_max.is_some() || g.y_min.is_some() || g.y_max.is_some() => {
            if g.margin.is_some() {
                bail!(
                    "{}: margin sizes the automatic extent; with x_min … y_max given it would be ignored",
                    case.at("contact.grid", "margin")
                );
            }
            let mut v = [0.0; 4];
            for (k, (key, raw)) in [
                ("x_min", &g.x_min),
                ("x_max", &g.x_max),
                ("y_min", &g.y_min),
                ("y_max", &g.y_max),
            ]
            .into_iter()
            .enumerate()
            {
                let Some(raw) = raw else {
                    bail!(
                        "{}: give all four of x_min, x_max, y_min, y_max (or none, for the automatic extent)",
                        case.at("contact.grid", key)
                    );
                };
                v[k] = case.quantity("contact.grid", key, raw, Dimension::Length)?;
                if !v[k].is_finite() {
                    bail!("{}: must be finite", case.at("contact.grid", key));
                }
            }
            if v[1] <= v[0] || v[3] <= v[2] {
                bail!(
                    "{}: need x_min < x_max and y_min < y_max, got [{}, {}] × [{}, {}] m",
                    case.at("contact.grid", "x_min / x_max / y_min / y_max"),
                    v[0],
                    v[1],
                    v[2],
                    v[3]
                );
            }
            Extent::Given(v)
        }
        _ => {
            let margin = case.optional(
                "contact.grid",
                "margin",
                &raw_grid.and_then(|g| g.margin.clone()),
                Dimension::Dimensionless,
                DEFAULT_MARGIN,
            )?;
            if !(0.02..=3.0).contains(&margin) {
                bail!(
                    "{}: expected 0.02 … 3 (a fraction of the patch's half-size), got {margin}",
                    case.at("contact.grid", "margin"),
                    margin = Sig(margin)
                );
            }
            Extent::Auto { margin }
        }
    };
    // the problem
    let problem_name = c.problem.as_deref().unwrap_or("normal");
    let problem = one_of(
        case,
        ("contact", "problem"),
        problem_name,
        &[("normal", 0u8), ("rolling", 1), ("shift", 2)],
    )?;
    let unused = |keys: &[(&str, bool)], why: &str| -> Result<()> {
        for (key, given) in keys {
            if *given {
                bail!("{}: {why}; remove it", case.at("contact", key));
            }
        }
        Ok(())
    };
    let creep_keys = [
        ("xi", c.xi.is_some()),
        ("eta", c.eta.is_some()),
        ("phi", c.phi.is_some()),
    ];
    let shift_keys = [
        ("shift_x", c.shift_x.is_some()),
        ("shift_y", c.shift_y.is_some()),
        ("rotation", c.rotation.is_some()),
        ("force_x", c.force_x.is_some()),
        ("force_y", c.force_y.is_some()),
    ];
    let friction = || -> Result<f64> {
        let Some(raw) = &c.friction else {
            bail!(
                "{}: the {problem_name} problem needs the friction coefficient",
                case.at("contact", "friction")
            );
        };
        let mu = case.positive("contact", "friction", raw, Dimension::Dimensionless)?;
        if mu > 5.0 {
            bail!(
                "{}: μ = {mu} is not a friction coefficient of metals (expected 0 < μ ≤ 5)",
                case.at("contact", "friction"),
                mu = Sig(mu)
            );
        }
        Ok(mu)
    };
    let problem = match problem {
        0 => {
            unused(&creep_keys, "the normal problem has no creepage")?;
            unused(&shift_keys, "the normal problem has no tangential shift")?;
            unused(
                &[("friction", c.friction.is_some())],
                "the normal problem has no friction",
            )?;
            Problem::Normal
        }
        1 => {
            unused(&shift_keys, "steady rolling is driven by the creepages xi, eta, phi")?;
            let d = |key: &str, raw: &Option<RawQuantity>, dim: Dimension, limit: f64| -> Result<f64> {
                let v = case.optional("contact", key, raw, dim, 0.0)?;
                if !(v.is_finite() && v.abs() <= limit) {
                    bail!(
                        "{}: {v} is beyond the accepted ±{limit}",
                        case.at("contact", key),
                        v = Sig(v),
                        limit = Sig(limit)
                    );
                }
                Ok(v)
            };
            Problem::Rolling {
                friction: friction()?,
                creepage: Creepage::new(
                    d("xi", &c.xi, Dimension::Dimensionless, MAX_CREEPAGE)?,
                    d("eta", &c.eta, Dimension::Dimensionless, MAX_CREEPAGE)?,
                    d("phi", &c.phi, Dimension::InverseLength, MAX_SPIN_CREEPAGE)?,
                ),
            }
        }
        _ => {
            unused(
                &creep_keys,
                "the transient shift is driven by shift_x/shift_y/rotation or force_x/force_y",
            )?;
            let mu = friction()?;
            let rigid_given = c.shift_x.is_some() || c.shift_y.is_some() || c.rotation.is_some();
            let target = match (rigid_given, &c.force_x, &c.force_y) {
                (true, None, None) => {
                    let q = |key: &str, raw: &Option<RawQuantity>, dim| -> Result<f64> {
                        let v = case.optional("contact", key, raw, dim, 0.0)?;
                        if !(v.is_finite() && v.abs() < 1.0) {
                            bail!(
                                "{}: expected a small finite value, got {v}",
                                case.at("contact", key),
                                v = Sig(v)
                            );
                        }
                        Ok(v)
                    };
                    ShiftTarget::Rigid(RigidShift {
                        sx: q("shift_x", &c.shift_x, Dimension::Length)?,
                        sy: q("shift_y", &c.shift_y, Dimension::Length)?,
                        rotation: q("rotation", &c.rotation, Dimension::Angle)?,
                    })
                }
                (false, Some(f), None) => {
                    ShiftTarget::ForceX(case.quantity("contact", "force_x", f, Dimension::Force)?)
                }
                (false, None, Some(f)) => {
                    ShiftTarget::ForceY(case.quantity("contact", "force_y", f, Dimension::Force)?)
                }
                (false, None, None) => bail!(
                    "{}: the shift problem needs shift_x / shift_y / rotation, or one of force_x, force_y",
                    case.at("contact", "shift_x")
                ),
                _ => bail!(
                    "{}: give either the rigid shift (shift_x, shift_y, rotation) or one force (force_x or force_y)",
                    case.at("contact", "shift_x / force_x / force_y")
                ),
            };
            if let ShiftTarget::ForceX(f) | ShiftTarget::ForceY(f) = target {
                let key = if matches!(target, ShiftTarget::ForceX(_)) {
                    "force_x"
                } else {
                    "force_y"
                };
                if !f.is_finite() || f == 0.0 {
                    bail!(
                        "{}: a non-zero finite force is expected, got {f} N",
                        case.at("contact", key),
                        f = Sig(f)
                    );
                }
                if let LoadSpec::Load(n) = load {
                    if f.abs() >= mu * n {
                        bail!(
                            "{}: the magnitude {:.4e} N is not below μN = {:.4e} N: the bodies would slide",
                            case.at("contact", key),
                            f.abs(),
                            mu * n
                        );
                    }
                }
            }
            Problem::Shift { friction: mu, target }
        }
    };
    let mut normal_options = NormalOptions::default();
    let mut tangential_options = TangentialOptions::default();
    if let Some(s) = &c.solver {
        if let Some(t) = s.tolerance {
            if !(t > 0.0 && t < 0.1) {
                bail!(
                    "{}: expected 0 < tolerance < 0.1, got {t}",
                    case.at("contact.solver", "tolerance"),
                    t = Sig(t)
                );
            }
            normal_options.tolerance = t;
            tangential_options.tolerance = t;
        }
        if let Some(m) = s.max_iterations {
            if !(1..=100_000).contains(&m) {
                bail!(
                    "{}: expected 1 … 100000, got {m}",
                    case.at("contact.solver", "max_iterations")
                );
            }
            normal_options.max_iterations = m;
            tangential_options.max_newton = m;
        }
    }
    Ok(ContactCase {
        title: case.raw.title.clone(),
        gap,
        load,
        materials,
        body,
        nx,
        ny,
        extent,
        problem,
        normal_options,
        tangential_options,
    })
}

/// The ratio p_max/G above which a result is flagged: the half-space
/// theory is linear elasticity under small strains, and p_max/G = 0.1 is
/// already some 10 × the yield pressure of rail steel (p_max ≈ 1–2 GPa for
/// G ≈ 80 GPa in service).
pub const PLAUSIBLE_PRESSURE_RATIO: f64 = 0.1;

/// Warnings on stderr for results the theory does not cover: contact
/// accepted across an inter-region cut, and p_max/G above
/// [`PLAUSIBLE_PRESSURE_RATIO`], naming the key that sets the load.
pub fn warn_plausibility(file: &CaseFile, case: &ContactCase, results: &[PatchResult], all: &[PatchTotals]) {
    for r in results {
        if let Some(c) = &r.cut {
            crate::warn::emit(format!(
                "{}: the contact of {} reaches the cut toward the region at contact angle {:.2}° (gap at the cut {:.4e} m, approach {:.4e} m): the regions join into one contact that a planar half-space cannot represent; accepted by allow_joined_regions, marked \"cut_contact\": true",
                file.at("contact.profiles", "allow_joined_regions"),
                r.spec.label,
                c.other_angle.to_degrees(),
                c.gap_at_cut,
                c.approach
            ));
        }
    }
    let mut sampling = false;
    let max_gap = match case.gap {
        GapKind::Profiles { max_gap, .. } => max_gap,
        _ => f64::INFINITY,
    };
    for r in results {
        if let (GapShape::Surface(surface), Some(np)) = (&r.spec.region.shape, &r.normal) {
            sampling |= warn_sampling(file, &r.spec.label, surface, np, max_gap);
        }
    }
    let g = case.body.shear_modulus;
    let p_max = all.iter().map(|t| t.p_max).fold(0.0, f64::max);
    // a pressure raised by a coarse or truncated gap is blamed on that, above
    if p_max > PLAUSIBLE_PRESSURE_RATIO * g && !sampling {
        let at = match (&case.gap, case.load) {
            (GapKind::Hertz { .. }, _) => file.at("hertz", "normal_load"),
            (_, LoadSpec::Approach(_)) => file.at("contact", "approach"),
            (_, LoadSpec::Load(_)) => file.at("contact", "normal_load"),
        };
        crate::warn::emit(format!(
            "{at}: p_max = {p_max:.4e} Pa is {:.3} G (G = {g:.4e} Pa), above the {PLAUSIBLE_PRESSURE_RATIO} G of small-strain elastic contact: the load or approach is implausible",
            p_max / g
        ));
    }
}

/// Fewer gap samples than this across the contact's width get a warning.
const MIN_SAMPLES_ACROSS: f64 = 10.0;

/// Warnings for a `profiles` patch whose gap is sampled too coarsely for its
/// contact (fewer than [`MIN_SAMPLES_ACROSS`] samples across it:
/// `[contact.profiles] samples`), or truncated (the contact reaches a
/// lateral end of the gap that is only the end of the sampling,
/// `[contact.profiles] half_width`, or its gap cut below the approach,
/// `[contact.profiles] max_gap`): each changes the result without an error.
/// Returns whether it warned.
fn warn_sampling(file: &CaseFile, label: &str, s: &GapSurface, np: &NormalPatch, max_gap: f64) -> bool {
    let g = &np.grid;
    let rows: Vec<usize> = (0..g.ny)
        .filter(|&j| (0..g.nx).any(|i| np.normal.pressure[g.index(i, j)] > 0.0))
        .collect();
    let (Some(&j_lo), Some(&j_hi)) = (rows.first(), rows.last()) else {
        return false;
    };
    let mut warned = false;
    let n = s.s.len();
    let ds = if n > 1 {
        (s.s[n - 1] - s.s[0]) / (n - 1) as f64
    } else {
        f64::INFINITY
    };
    let width = (j_hi - j_lo + 1) as f64 * g.dy;
    if width / ds < MIN_SAMPLES_ACROSS {
        crate::warn::emit(format!(
            "{}: the gap of {label} is sampled every {:.4} mm, only {:.1} samples across its {:.3} mm wide contact (at least {MIN_SAMPLES_ACROSS} needed for the pressure; the default is 401 samples over ±20 mm, 0.1 mm)",
            file.at("contact.profiles", "samples"),
            ds * 1e3,
            width / ds,
            width * 1e3
        ));
        warned = true;
    }
    // the grid's lateral edges in patch y, and the surface's ends there
    let (y_lo, y_hi) = (g.y_min, g.y_min + g.ny as f64 * g.dy);
    let (s_lo, s_hi) = (s.patch_y(s.s[0]), s.patch_y(s.s[n - 1]));
    let (end_at_lo, end_at_hi) = if s_lo <= s_hi {
        ((s_lo, s.ends[0]), (s_hi, s.ends[1]))
    } else {
        ((s_hi, s.ends[1]), (s_lo, s.ends[0]))
    };
    let tol = 1e-9 * (y_hi - y_lo);
    let reaches = |end: SurfaceEnd| {
        let at_lo = j_lo == 0 && (y_lo - end_at_lo.0).abs() <= tol && end_at_lo.1 == end;
        let at_hi = j_hi + 1 == g.ny && (y_hi - end_at_hi.0).abs() <= tol && end_at_hi.1 == end;
        (at_lo || at_hi).then_some(if at_lo { end_at_lo.0 } else { end_at_hi.0 })
    };
    if let Some(reach) = reaches(SurfaceEnd::HalfWidth) {
        crate::warn::emit(format!(
            "{}: the contact of {label} reaches the end of the sampled gap ({:.3} mm from the contact point): the gap is cut off there and the pressure is too high; widen half_width (default 20 mm)",
            file.at("contact.profiles", "half_width"),
            reach.abs() * 1e3
        ));
        warned = true;
    }
    // the contact closes gaps up to its approach: a cut below it truncates the patch
    if let Some(reach) = reaches(SurfaceEnd::MaxGap) {
        crate::warn::emit(format!(
            "{}: the contact of {label} reaches where the sampled gap stops ({:.3} mm from the contact point, its gap above max_gap = {} m): the gap is cut off there and the pressure is too high; raise max_gap above the approach {} m (default 1 mm)",
            file.at("contact.profiles", "max_gap"),
            reach.abs() * 1e3,
            Sig(max_gap),
            Sig(np.normal.approach)
        ));
        warned = true;
    }
    warned
}

/// The whole study of a case file: validation, the solve, the totals, the
/// finiteness check of the totals and of every field, and the plausibility
/// warnings; [`ContactJson`] of the totals is what `wheelrail contact --json`
/// prints.
pub fn study(file: &CaseFile) -> Result<(ContactCase, Vec<PatchResult>, Vec<PatchTotals>)> {
    let case = load_case(file)?;
    let (results, all) = solve_checked(file, &case)?;
    Ok((case, results, all))
}

/// [`solve`] with its error named by the file, the totals, and the checks
/// and warnings of [`study`], on a case already validated.
pub fn solve_checked(file: &CaseFile, case: &ContactCase) -> Result<(Vec<PatchResult>, Vec<PatchTotals>)> {
    let results = solve(case).with_context(|| file.path.display().to_string())?;
    let all: Vec<PatchTotals> = results.iter().map(|r| totals(case, r)).collect();
    // the totals (`--json`, the summary) and the fields of grid.csv
    let path = file.path.display();
    crate::finite::check_finite(&format!("{path}: the contact totals"), &all)?;
    for (n, r) in results.iter().enumerate() {
        let what = |field: &str| format!("{path}: patch {}: the {field} field", n + 1);
        if let Some(p) = &r.normal {
            crate::finite::check_finite(&what("pressure"), &p.normal.pressure)?;
            crate::finite::check_finite(&what("gap"), &p.gap)?;
        }
        if let Some(t) = &r.tangential {
            crate::finite::check_finite(&what("traction tx"), &t.tx)?;
            crate::finite::check_finite(&what("traction ty"), &t.ty)?;
        }
    }
    warn_plausibility(file, case, &results, &all);
    Ok((results, all))
}

/// What `--json` prints: one object, or for the `profiles` gap an array
/// with one object per contact region.
#[derive(Serialize)]
#[serde(untagged)]
pub enum ContactJson<'a> {
    One(&'a PatchTotals),
    All(&'a [PatchTotals]),
}

impl<'a> ContactJson<'a> {
    /// The form of a case's totals.
    pub fn of(case: &ContactCase, all: &'a [PatchTotals]) -> ContactJson<'a> {
        match (&case.gap, all) {
            (GapKind::Profiles { .. }, _) | (_, []) => ContactJson::All(all),
            (_, [one, ..]) => ContactJson::One(one),
        }
    }
}
