//! The `geometry` study (`wheelrail geometry CASE.toml`): the rigid
//! contact-geometry table (WHRAIL).

use crate::case::{inclination, CaseFile};
use anyhow::{bail, Context, Result};
use wheelrail_core::fmt::Sig;
use wheelrail_core::{Dimension, RawQuantity};
use wheelrail_geometry::{
    contact_table, ContactRow, ContactSolver, ContactTable, Fit, SearchOptions, Side, TableOptions, Track, Wheelset,
};
use wheelrail_profile::ProfileKind;

/// A validated geometry case.
pub struct GeometryCase {
    pub title: Option<String>,
    /// what was computed, echoed in the outputs
    pub inputs: GeometryInputs,
    pub wheelset: Wheelset,
    pub track: Track,
    pub search: SearchOptions,
    pub table: TableOptions,
}

/// The inputs as the solver used them (SI), echoed in `--json` and the text
/// output so a result records what produced it.
#[derive(Clone, Debug, serde::Serialize)]
pub struct GeometryInputs {
    pub title: Option<String>,
    pub left_wheel: String,
    pub right_wheel: String,
    pub left_rail: String,
    pub right_rail: String,
    /// smoothing lengths of the wheel and rail splines \[m\]
    pub wheel_smoothing: f64,
    pub rail_smoothing: f64,
    pub flange_back_distance: f64,
    pub nominal_radius: f64,
    pub gauge: f64,
    pub gauge_height: f64,
    /// the track's rail inclination as given \[rad\]
    pub rail_inclination: f64,
    /// the rotation actually applied to the rail profiles \[rad\] (0 when they already hold the cant)
    pub rail_rotation_applied: f64,
    pub shift_min: f64,
    pub shift_max: f64,
    pub shift_step: f64,
    pub two_point_tolerance: f64,
}

/// The (left, right) profile specs and the key each came from.
fn side_specs<'a>(
    case: &CaseFile,
    section: &str,
    both: &'a Option<String>,
    left: &'a Option<String>,
    right: &'a Option<String>,
) -> Result<[(&'a str, &'static str); 2]> {
    if both.is_some() && left.is_some() && right.is_some() {
        bail!(
            "{}: `profile` is given together with both `left_profile` and `right_profile`, so it would be unused; remove one",
            case.at(section, "profile")
        );
    }
    let pick = |own: &'a Option<String>, own_key: &'static str| match (own, both) {
        (Some(s), _) => Some((s.as_str(), own_key)),
        (None, Some(s)) => Some((s.as_str(), "profile")),
        (None, None) => None,
    };
    match (pick(left, "left_profile"), pick(right, "right_profile")) {
        (Some(l), Some(r)) => Ok([l, r]),
        _ => bail!(
            "{}: give `profile` (both sides) or both `left_profile` and `right_profile`",
            case.at(section, "profile")
        ),
    }
}

/// Built-in rail profiles whose points already contain the 1:40 cant
/// (docs/profiles.md: the Manchester-benchmark UIC60 file is "already canted").
const BUILTIN_CANTED: &[&str] = &["UIC60"];

/// Whether a rail's points are those of a built-in profile that holds its
/// cant — by content, so the file `data/profiles/MBench_UIC60_v3.prr` given
/// by path counts as well as the name `UIC60`.
fn is_builtin_canted(p: &wheelrail_profile::ProfilePoints) -> bool {
    BUILTIN_CANTED
        .iter()
        .filter_map(|n| wheelrail_profile::builtin(n))
        .any(|b| b.s == p.s && b.z == p.z)
}

fn smoothing(case: &CaseFile, section: &str, raw: &Option<RawQuantity>) -> Result<f64> {
    let v = case.optional(section, "smoothing", raw, Dimension::Length, 0.0)?;
    if v > 2e-3 {
        // Not an error: a user may want it. But 2πℓ above ~12 mm flattens the
        // 12-20 mm flange and gauge-corner radii of standard profiles.
        crate::warn::emit(format!(
            "{}: a smoothing length of {:.3} mm flattens features of wavelength below {:.0} mm (flange and gauge-corner radii are 12-20 mm); 0.5-1 mm suits measured profiles",
            case.at(section, "smoothing"),
            v * 1e3,
            2.0 * std::f64::consts::PI * v * 1e3
        ));
    }
    if !v.is_finite() || v < 0.0 {
        bail!(
            "{}: the smoothing length must be finite and ≥ 0 (docs/profiles.md), got {v} m",
            case.at(section, "smoothing"),
            v = Sig(v)
        );
    }
    Ok(v)
}

/// Reads and validates `[wheelset]`, `[track]` and `[geometry]`.
pub fn load_case(case: &CaseFile) -> Result<GeometryCase> {
    let dir = case.dir();
    let Some(w) = case.raw.wheelset.as_ref() else {
        bail!(
            "{}: no [wheelset] section (see docs/case-files.md)",
            case.path.display()
        )
    };
    let Some(t) = case.raw.track.as_ref() else {
        bail!("{}: no [track] section (see docs/case-files.md)", case.path.display())
    };

    let ws_smooth = smoothing(case, "wheelset", &w.smoothing)?;
    let [(l, lk), (r, rk)] = side_specs(case, "wheelset", &w.profile, &w.left_profile, &w.right_profile)?;
    let (left_wheel, _) = crate::profiles::load(l, &dir, ProfileKind::Wheel, ws_smooth, &case.at("wheelset", lk))?;
    // one profile for both sides is read (and warned about) once
    let right_wheel = if (r, rk) == (l, lk) {
        left_wheel.clone()
    } else {
        crate::profiles::load(r, &dir, ProfileKind::Wheel, ws_smooth, &case.at("wheelset", rk))?.0
    };
    let wheelset = Wheelset {
        left: left_wheel,
        right: right_wheel,
        flange_back_distance: case.positive(
            "wheelset",
            "flange_back_distance",
            &w.flange_back_distance,
            Dimension::Length,
        )?,
        nominal_radius: case.positive("wheelset", "nominal_radius", &w.nominal_radius, Dimension::Length)?,
        flange_back_s: case.optional(
            "wheelset",
            "flange_back_position",
            &w.flange_back_position,
            Dimension::Length,
            Wheelset::CANONICAL_FLANGE_BACK_S,
        )?,
    };

    let tr_smooth = smoothing(case, "track", &t.smoothing)?;
    let [(l, lk), (r, rk)] = side_specs(case, "track", &t.profile, &t.left_profile, &t.right_profile)?;
    let (left_rail, left_points) = crate::profiles::load(l, &dir, ProfileKind::Rail, tr_smooth, &case.at("track", lk))?;
    let (right_rail, right_points) = if (r, rk) == (l, lk) {
        (left_rail.clone(), left_points.clone())
    } else {
        crate::profiles::load(r, &dir, ProfileKind::Rail, tr_smooth, &case.at("track", rk))?
    };
    let builtin_canted = [is_builtin_canted(&left_points), is_builtin_canted(&right_points)];
    if builtin_canted[0] != builtin_canted[1] && t.profile_is_canted.is_none() {
        bail!(
            "{}: one rail is the built-in UIC60, whose points already hold the 1:40 cant, and the other is not; a per-side cant is not supported: give two canted or two uncanted rail profiles, or set profile_is_canted to say how to treat both",
            case.at("track", "profile_is_canted")
        );
    }
    let nominal_inclination = match &t.rail_inclination {
        Some(raw) => inclination(case, "track", "rail_inclination", raw)?,
        None => 0.0,
    };
    if !(0.0..=0.2).contains(&nominal_inclination) {
        bail!(
            "{}: {nominal_inclination:.5} rad is not a rail cant toward the track centre (expected 0 … 0.2 rad; 1:40 = 0.025, 1:20 = 0.050)",
            case.at("track", "rail_inclination")
        );
    }
    let builtin_cant = (1.0f64 / 40.0).atan();
    if builtin_canted[0]
        && t.profile_is_canted.is_none()
        && t.rail_inclination.is_some()
        && (nominal_inclination - builtin_cant).abs() > 1e-9
    {
        bail!(
            "{}: the built-in UIC60 (MBench_UIC60_v3.prr) already holds a 1:40 cant, so a rail_inclination of {nominal_inclination:.5} rad cannot be honoured by default; set profile_is_canted = false to rotate the canted profile by it again, or use an uncanted rail profile such as data/profiles/uic60_true.prr",
            case.at("track", "rail_inclination")
        );
    }
    // A profile that already holds the cant is not rotated again; the built-in
    // UIC60 does, so that is the default for it.
    let applied = if t.profile_is_canted.unwrap_or(builtin_canted[0]) {
        0.0
    } else {
        nominal_inclination
    };
    let track = Track {
        left: left_rail,
        right: right_rail,
        gauge: case.positive("track", "gauge", &t.gauge, Dimension::Length)?,
        rail_inclination: applied,
        gauge_height: match &t.gauge_height {
            Some(raw) => case.positive("track", "gauge_height", raw, Dimension::Length)?,
            None => Track::EN13848_GAUGE_HEIGHT,
        },
    };

    let g = case.raw.geometry.as_ref();
    let mut table = TableOptions::default();
    let mut search = SearchOptions::default();
    if let Some(g) = g {
        table.y_min = case.optional("geometry", "shift_min", &g.shift_min, Dimension::Length, table.y_min)?;
        table.y_max = case.optional("geometry", "shift_max", &g.shift_max, Dimension::Length, table.y_max)?;
        if let Some(raw) = &g.shift_step {
            table.y_step = case.positive("geometry", "shift_step", raw, Dimension::Length)?;
        }
        if let Some(raw) = &g.two_point_tolerance {
            search.two_point_tolerance = case.positive("geometry", "two_point_tolerance", raw, Dimension::Length)?;
        }
        if let Some(raw) = &g.conicity_amplitude {
            table.conicity_amplitude = case.positive("geometry", "conicity_amplitude", raw, Dimension::Length)?;
        }
    }
    if table.y_max < table.y_min {
        bail!(
            "{}: shift_max ({} m) is below shift_min ({} m)",
            case.at("geometry", "shift_max"),
            table.y_max,
            table.y_min
        );
    }
    if table.y_step > COARSE_STEP {
        crate::warn::emit(format!(
            "{}: {:.3} mm between table rows: the contact-point jumps and the flange contact are found only where two neighbouring rows differ, and S1002/UIC60's first two jumps lie 0.21 mm from the centre and 4.6 mm apart; the default is 0.1 mm",
            case.at("geometry", "shift_step"),
            table.y_step * 1e3
        ));
    }
    if (table.y_max - table.y_min) / table.y_step > 1e6 {
        bail!(
            "{}: more than a million shifts; choose a larger step",
            case.at("geometry", "shift_step")
        );
    }
    let inputs = GeometryInputs {
        title: case.raw.title.clone(),
        left_wheel: wheelset.left.name().to_string(),
        right_wheel: wheelset.right.name().to_string(),
        left_rail: track.left.name().to_string(),
        right_rail: track.right.name().to_string(),
        wheel_smoothing: ws_smooth,
        rail_smoothing: tr_smooth,
        flange_back_distance: wheelset.flange_back_distance,
        nominal_radius: wheelset.nominal_radius,
        gauge: track.gauge,
        gauge_height: track.gauge_height,
        rail_inclination: nominal_inclination,
        rail_rotation_applied: applied,
        shift_min: table.y_min,
        shift_max: table.y_max,
        shift_step: table.y_step,
        two_point_tolerance: search.two_point_tolerance,
    };
    Ok(GeometryCase {
        title: case.raw.title.clone(),
        inputs,
        wheelset,
        track,
        search,
        table,
    })
}

/// Solves a validated case.
/// What `--json` prints: the table, and the fit of the wheelset in its track.
#[derive(serde::Serialize)]
pub struct GeometryOut {
    /// what was computed
    pub inputs: GeometryInputs,
    #[serde(flatten)]
    pub table: ContactTable,
    /// flange thicknesses and flangeway clearance at the gauge height
    pub fit: Fit,
}

/// Solves a validated case.
pub fn solve(case: &GeometryCase) -> Result<GeometryOut> {
    let solver = ContactSolver::new(&case.wheelset, &case.track, case.search.clone())
        .context("setting up the contact search")?;
    let table = contact_table(&solver, &case.table)?;
    Ok(GeometryOut {
        inputs: case.inputs.clone(),
        table,
        fit: *solver.fit(),
    })
}

/// The harmonic linearisation averages Δr over ±A; beyond x_f that takes in
/// flange contact, which is not what an equivalent conicity describes.
pub fn warn_conicity_amplitude(t: &ContactTable) {
    let xf = [t.x_f_left, t.x_f_right]
        .into_iter()
        .flatten()
        .fold(f64::INFINITY, f64::min);
    if t.conicity_amplitude >= xf {
        crate::warn::emit(format!(
            "the equivalent conicity amplitude {:.2} mm reaches flange contact (x_f = {:.3} mm): γe = {:.4} then averages over the flange",
            t.conicity_amplitude * 1e3,
            xf * 1e3,
            t.equivalent_conicity
        ));
    }
}

/// "left" / "right".
pub fn side_name(side: Side) -> &'static str {
    match side {
        Side::Left => "left",
        Side::Right => "right",
    }
}

/// The two ends of a jump as (y_wheel, y_rail, delta), inner (nearer the
/// centred position) first: a wheelset pushed outward sees the contact move
/// from the first to the second. `Jump`'s own from/to run in ascending shift.
pub fn outward(j: &wheelrail_geometry::Jump) -> ((f64, f64, f64), (f64, f64, f64)) {
    let from = (j.from_y_wheel, j.from_y_rail, j.from_delta);
    let to = (j.to_y_wheel, j.to_y_rail, j.to_delta);
    if j.shift >= 0.0 {
        (from, to)
    } else {
        (to, from)
    }
}

/// Table steps above this get a warning \[m\] (0.5 mm; the default is 0.1 mm).
pub const COARSE_STEP: f64 = 0.5e-3;

/// A flange contact whose angle has fallen to this is on the rounded top of
/// the flange, the flange tip \[rad\] (5°; S1002 on UIC60: 70° at x_f,
/// 38.5° at 12 mm, 5° at 34 mm, 0° at the tip near 49 mm where the axle has
/// risen 13.7 mm).
pub const FLANGE_TIP_ANGLE: f64 = 5.0 * std::f64::consts::PI / 180.0;

/// Warns when the table runs on to the flange tip toward either side:
/// beyond x_f the wheel climbs its flange and its contact angle falls; at
/// [`FLANGE_TIP_ANGLE`] the contact is on the flange tip, and the rows
/// beyond are the rigid geometry of a derailed wheelset, not running states.
pub fn warn_flange_tip(case: &CaseFile, t: &ContactTable) {
    for (side, x_f, key) in [
        (Side::Left, t.x_f_left, "shift_max"),
        (Side::Right, t.x_f_right, "shift_min"),
    ] {
        let Some(x_f) = x_f else { continue };
        // outward from x_f
        let mut beyond: Vec<&ContactRow> = t
            .rows
            .iter()
            .filter(|r| side.sign() * r.y >= x_f && !r.contacts(side).is_empty())
            .collect();
        beyond.sort_by(|a, b| (side.sign() * a.y).total_cmp(&(side.sign() * b.y)));
        if let Some(r) = beyond.iter().find(|r| r.primary(side).delta <= FLANGE_TIP_ANGLE) {
            crate::warn::emit(format!(
                "{}: from the shift {:.3} mm on, the {} wheel's contact is on its flange tip (contact angle {:.2}°, axle raised {:.2} mm; x_f = {:.3} mm): the wheelset derails there, and the rows from there on are the geometry of a derailed wheelset, not running states; end the table before the tip if it is meant for running",
                case.at("geometry", key),
                r.y * 1e3,
                side_name(side),
                r.primary(side).delta.to_degrees(),
                r.dz * 1e3,
                x_f * 1e3
            ));
        }
    }
}

/// The whole study of a case file: validation, the table, the finiteness
/// check and the warnings (conicity amplitude, flange tip); what
/// `wheelrail geometry --json` prints.
pub fn study(case: &CaseFile) -> Result<GeometryOut> {
    solve_checked(case, &load_case(case)?)
}

/// [`solve`] with its error named by the file, the finiteness check and the
/// warnings of [`study`], on a case already validated.
pub fn solve_checked(case: &CaseFile, geometry: &GeometryCase) -> Result<GeometryOut> {
    let out = solve(geometry).with_context(|| format!("{}: the contact-geometry table", case.path.display()))?;
    crate::finite::check_finite(&format!("{}: the contact-geometry table", case.path.display()), &out)?;
    warn_conicity_amplitude(&out.table);
    warn_flange_tip(case, &out.table);
    Ok(out)
}
