//! `[curving]` of a case file: the raw sections as written, validated into
//! [`CurvingInputs`] (SI, the creep model as a [`ModelSpec`]) and, with the
//! geometry sections, into a [`CurveCase`].

use crate::case::CaseFile;
use crate::geometry::{self, GeometryCase};
use crate::models::{RawExact, RawFastsim, RawModels, RawPolach, RawTableModel, Use};
use anyhow::{bail, Result};
use serde::Deserialize;
use wheelrail_contact::creep::{ModelKind, ModelSpec};
use wheelrail_core::fmt::Sig;
use wheelrail_core::{Dimension, MaterialPair, RawQuantity};
use wheelrail_curving::{
    CurveDirection, Operating, OperatingBase, OperatingRange, OutOfRange, Sweep as CurveSweep, SweepVariable,
    STANDARD_GRAVITY,
};
use wheelrail_geometry::Side;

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
    /// `"hertz"` (default) or `"profiles"`: the patch of each contact
    pub contact_patch: Option<String>,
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
    pub fastsim: Option<RawFastsim>,
    /// `[curving.polach]`
    pub polach: Option<RawPolach>,
    /// `[curving.exact]`
    pub exact: Option<RawExact>,
    /// `[curving.table]`
    pub table: Option<RawTableModel>,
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

/// The validated `[curving]` section, SI.
#[derive(Clone, Debug)]
pub struct CurvingInputs {
    /// W \[N\]
    pub axle_load: f64,
    /// μ
    pub friction: f64,
    /// the creep model with its options (`[curving] model`, `[curving.<model>]`)
    pub model: ModelSpec,
    /// each contact's patch from the real profiles (`contact_patch = "profiles"`)
    /// instead of the Hertz ellipse
    pub profile_patches: bool,
    /// +1 right-hand curve, −1 left-hand
    pub right_hand: bool,
    /// φ_SE \[rad\]
    pub superelevation: f64,
    /// the fixed V \[m/s\], if given
    pub speed: Option<f64>,
    /// the fixed R \[m\], if given
    pub radius: Option<f64>,
    pub sweep: Option<CurveSweep>,
    pub tolerance: Option<f64>,
    pub max_iterations: Option<usize>,
    pub jacobian_step: Option<f64>,
}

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
        (None, Some(m)) => case.positive(SECTION, "wheelset_mass", m, Dimension::Mass)? * STANDARD_GRAVITY,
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
            case.at(SECTION, "friction"),
            friction = Sig(friction)
        );
    }
    let kinds: Vec<(&str, ModelKind)> = ModelKind::ALL.iter().map(|k| (k.name(), *k)).collect();
    let kind = match &c.model {
        Some(m) => name_choice(case, SECTION, "model", m, &kinds)?,
        None => ModelKind::Heuristic,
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
                    case.at(SECTION, "cant"),
                    h = Sig(h),
                    base = Sig(base)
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
            case.at(SECTION, "superelevation"),
            superelevation = Sig(superelevation)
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
                    case.at(SECTION, "radius"),
                    v = Sig(v)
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
    for (given, wanted) in [
        (c.fastsim.is_some(), ModelKind::Fastsim),
        (c.polach.is_some(), ModelKind::Polach),
        (c.exact.is_some(), ModelKind::Exact),
    ] {
        if given && kind != wanted {
            bail!(
                "{}: [curving.{wanted}] is given but [curving] model is not \"{wanted}\", so it would be ignored",
                case.path.display(),
            );
        }
    }
    let model = RawModels {
        fastsim: c.fastsim.as_ref(),
        polach: c.polach.as_ref(),
        exact: c.exact.as_ref(),
        table: c.table.as_ref(),
    }
    .spec(case, Use::Curving, kind)?;
    let profile_patches = match &c.contact_patch {
        None => false,
        Some(p) => name_choice(
            case,
            SECTION,
            "contact_patch",
            p,
            &[("hertz", false), ("profiles", true)],
        )?,
    };
    if profile_patches && kind != ModelKind::Exact {
        bail!(
            "{}: \"profiles\" patches are non-Hertzian: only model = \"exact\" (Kalker's exact theory) solves them; \"{kind}\" takes the Hertz ellipse (contact_patch = \"hertz\")",
            case.at(SECTION, "contact_patch")
        );
    }
    let so = c.solver.as_ref();
    let tolerance = so.and_then(|s| s.tolerance);
    if let Some(t) = tolerance {
        if !(t > 0.0 && t < 1e-2) {
            bail!(
                "{}: expected 0 < tolerance < 1e-2 (the ∞-norm of the Newton step of the scaled unknowns), got {t}",
                case.at("curving.solver", "tolerance"),
                t = Sig(t)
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
                case.at("curving.solver", "jacobian_step"),
                h = Sig(h)
            );
        }
    }
    let inputs = CurvingInputs {
        axle_load,
        friction,
        model,
        profile_patches,
        right_hand,
        superelevation,
        speed,
        radius,
        sweep,
        tolerance,
        max_iterations,
        jacobian_step,
    };
    check_operating_range(case, &inputs, gauge)?;
    Ok(inputs)
}

/// Refuses operating points outside the range the model admits
/// ([`OperatingRange`]: speed, radius, cant deficiency; docs/curving.md §7)
/// before anything is solved, naming the key that sets the offending
/// quantity: the fixed `speed` or `radius`, or the sweep end that gives it.
/// Along a sweep V, R and φ_D are monotonic, so its two ends bound every point.
fn check_operating_range(case: &CaseFile, c: &CurvingInputs, gauge: f64) -> Result<()> {
    let range = OperatingRange::default();
    let points = c.points();
    let ends: Vec<(&str, &Operating)> = match (c.sweep, points.first(), points.last()) {
        (None, Some(p), _) => vec![("", p)],
        (Some(_), Some(first), Some(last)) => vec![("from", first), ("to", last)],
        _ => Vec::new(),
    };
    for (end, op) in ends {
        let Err(e) = op.check_range(&range, gauge, STANDARD_GRAVITY) else {
            continue;
        };
        let key = match (c.sweep.is_some(), &e) {
            (_, OutOfRange::Speed { .. }) if c.speed.is_some() => case.at(SECTION, "speed"),
            (_, OutOfRange::Radius { .. }) if c.radius.is_some() => case.at(SECTION, "radius"),
            (false, _) => case.at(SECTION, "speed / radius"),
            (true, _) => case.at("curving.sweep", end),
        };
        bail!("{key}: {e}");
    }
    Ok(())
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
            case.at(sec, "from / to"),
            from = Sig(from),
            to = Sig(to)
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
                        case.at(sec, key),
                        v = Sig(v)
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
                                case.at(sec, key), v = Sig(v), superelevation = Sig(superelevation)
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
                                Sig(-superelevation), v = Sig(v)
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
    /// The fixed part of the operating points.
    pub fn base(&self) -> OperatingBase {
        OperatingBase {
            speed: self.speed,
            radius: self.radius,
            direction: if self.right_hand {
                CurveDirection::Right
            } else {
                CurveDirection::Left
            },
            superelevation: self.superelevation,
        }
    }

    /// The operating points in order ([`OperatingBase::sweep`]): a speed or
    /// cant-deficiency sweep equally spaced in its variable, a radius sweep
    /// equally in curvature 1/R.
    pub fn points(&self) -> Vec<Operating> {
        match &self.sweep {
            None => vec![self.base().point()],
            Some(s) => self.base().sweep(s, STANDARD_GRAVITY),
        }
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

impl CurveCase {
    /// The operating points of the case.
    pub fn operating_points(&self) -> Vec<Operating> {
        self.curving.points()
    }

    /// The outer (flanging) side of the curve.
    pub fn outer_side(&self) -> Side {
        self.curving.base().direction.outer_side()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;
    use wheelrail_curving::STANDARD_GRAVITY as GRAVITY;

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
