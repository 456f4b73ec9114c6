//! `wheelrail reproduce`, beyond the thesis: steady curving with Kalker's
//! exact theory on the Hertz ellipse of each contact against the same
//! model on the real contact patches of the profiles (the thesis' reason
//! to exist: flange and worn-profile contact is non-Hertzian, its §1.1),
//! from `examples/mbench_curving_profiles.toml` and the same case with
//! `contact_patch = "hertz"`. The numbers and the reasons for the
//! differences: docs/curving.md §11.

use crate::commands::curve::{self, PointOut};
use crate::commands::reproduce_table::{self, CurveRun};
use crate::output::Outputs;
use crate::plot::{stacked_svg, Panel, Series};
use crate::report::Report;
use anyhow::{Context, Result};
use wheelrail_geometry::Side;

const NAME: &str = reproduce_table::CURVE_NAME;

/// The two runs of the comparison (`reproduce --json`: `curving_patches`).
#[derive(serde::Serialize)]
pub struct PatchRuns {
    /// on Hertz ellipses
    pub hertz: Vec<PointOut>,
    /// on the profiles' contact patches
    pub profiles: Vec<PointOut>,
}

/// The example with its patch source.
fn case(profile_patches: bool) -> Result<curve::CurveCase> {
    let mut case = curve::load_case(&reproduce_table::curve_file()?)?;
    case.curving.profile_patches = profile_patches;
    Ok(case)
}

fn run(case: &curve::CurveCase) -> Result<Vec<PointOut>> {
    let prepared = case.prepare().with_context(|| format!("examples/{NAME}"))?;
    Ok(curve::solve_all(case, &prepared, &mut |_| {})
        .iter()
        .map(|(op, r)| curve::point_out(op, r))
        .collect())
}

/// The run on the profiles' contact patches.
pub fn profiles() -> Result<Vec<PointOut>> {
    run(&case(true)?)
}

/// Both runs. The one on Hertz ellipses is `hertz`, a run of the same case
/// file on Hertz ellipses (the creep-table section's, [`CurveRun`]), when
/// its model is the case file's (exact, 32 × 32: solved once for both
/// sections); else it is solved here.
pub fn compute(profiles: Vec<PointOut>, hertz: &CurveRun) -> Result<PatchRuns> {
    let hertz_case = case(false)?;
    let hertz = if hertz_case.curving.model == hertz.spec {
        hertz.points.clone()
    } else {
        run(&hertz_case)?
    };
    Ok(PatchRuns { hertz, profiles })
}

/// Sum of a quantity over the contacts of one wheel.
pub fn wheel_sum(p: &PointOut, wheel: Side, q: impl Fn(&curve::output::ContactOut) -> f64) -> f64 {
    p.contacts.iter().filter(|c| c.wheel == wheel).map(q).sum()
}

/// The curve of `q` against the curvature 1000/R \[1/km\] over the converged points.
pub fn curve_of(points: &[PointOut], q: &dyn Fn(&PointOut) -> f64) -> Vec<(f64, f64)> {
    points
        .iter()
        .filter(|p| p.converged)
        .filter_map(|p| p.radius.map(|r| (1e3 / r, q(p))))
        .collect()
}

/// The report section.
pub fn section(runs: &PatchRuns, report: &mut Report, files: &mut Outputs) -> Result<()> {
    report.heading("Beyond the thesis: steady curving on the real (non-Hertzian) contact patches");
    report.para("The thesis' motivation (§1.1, §1.3): in curving the contact moves toward the flange, and on worn profiles the curvatures vary across the patch, so a Hertz ellipse from the curvatures at the contact point misrepresents the patch. Here the same free wheelset (S1002 on UIC60, axle load 137.8 kN, μ = 0.3, V = 20 m/s, no cant, radius 3000 → 150 m) is solved twice with Kalker's exact theory (32 × 32 elements per patch): on the Hertz ellipse of each contact (\"hertz\") and on the undeformed gap of the two profiles at the current shift, one contact region per contact (\"profiles\"; docs/curving.md §11). Case file: examples/mbench_curving_profiles.toml.");
    let x_mm = |p: &PointOut| p.x.unwrap_or(f64::NAN) * 1e3;
    let yaw = |p: &PointOut| p.yaw.unwrap_or(f64::NAN) * 1e3;
    let fy = |w: Side| move |p: &PointOut| wheel_sum(p, w, |c| c.fy) * 1e-3;
    let mz = |w: Side| move |p: &PointOut| wheel_sum(p, w, |c| c.mz);
    let label = "curvature 1000/R [1/km]";
    let panel = |title: &str, y_label: &str, q: &dyn Fn(&PointOut) -> f64| Panel {
        title: title.into(),
        x_label: label.into(),
        y_label: y_label.into(),
        series: vec![
            Series::line("Hertz ellipse", curve_of(&runs.hertz, q)),
            Series::points("profiles", curve_of(&runs.profiles, q)),
        ],
    };
    let panels = [
        panel(
            "lateral shift x (positive toward the outer, left rail)",
            "x [mm]",
            &x_mm,
        ),
        panel("yaw θ", "θ [mrad]", &yaw),
        panel("left (outer) wheel: lateral creep force Fy", "Fy [kN]", &fy(Side::Left)),
        panel(
            "right (inner) wheel: lateral creep force Fy",
            "Fy [kN]",
            &fy(Side::Right),
        ),
        panel("left (outer) wheel: spin moment Mz", "Mz [N·m]", &mz(Side::Left)),
        panel("right (inner) wheel: spin moment Mz", "Mz [N·m]", &mz(Side::Right)),
    ];
    let file = "curving_hertz_vs_profiles.svg";
    files.add(
        file,
        stacked_svg(
            "Exact theory on Hertz ellipses and on the profiles' contact patches",
            &panels,
            900,
            260,
        )?,
    );
    report.figure(file, "Lateral shift, yaw, and the lateral creep force and spin moment of each wheel (summed over its contacts in two-point contact) against the curvature, S1002/UIC60, exact theory on 32 × 32 elements: on the Hertz ellipse of each contact (line) and on the real contact patch from the profiles (dots).");
    let mut rows = Vec::new();
    for (h, p) in runs.hertz.iter().zip(&runs.profiles) {
        let (Some(r), true, true) = (h.radius, h.converged, p.converged) else {
            continue;
        };
        let pair = |a: f64, b: f64, d: usize| format!("{a:.d$} / {b:.d$}");
        rows.push(vec![
            format!("{r:.0}"),
            format!(
                "{} / {}",
                h.regime.as_deref().unwrap_or(""),
                p.regime.as_deref().unwrap_or("")
            ),
            pair(x_mm(h), x_mm(p), 3),
            pair(yaw(h), yaw(p), 3),
            pair(fy(Side::Left)(h), fy(Side::Left)(p), 2),
            pair(mz(Side::Left)(h), mz(Side::Left)(p), 1),
            pair(fy(Side::Right)(h), fy(Side::Right)(p), 2),
            pair(mz(Side::Right)(h), mz(Side::Right)(p), 1),
            pair(
                wheel_sum(h, Side::Left, |c| c.area) * 1e6,
                wheel_sum(p, Side::Left, |c| c.area) * 1e6,
                1,
            ),
        ]);
    }
    report.table(
        &[
            "R [m]",
            "regime (hertz / profiles)",
            "x [mm]",
            "θ [mrad]",
            "left Fy [kN]",
            "left Mz [N·m]",
            "right Fy [kN]",
            "right Mz [N·m]",
            "left area [mm²]",
        ],
        &rows,
    );
    // the numbers the text quotes, from the runs
    let both: Vec<(&PointOut, &PointOut)> = runs
        .hertz
        .iter()
        .zip(&runs.profiles)
        .filter(|(h, p)| h.converged && p.converged)
        .collect();
    let dx_max = both.iter().map(|(h, p)| (x_mm(h) - x_mm(p)).abs()).fold(0.0, f64::max);
    // the sharp end: the last third of the sweep, single point on both
    let sharp: Vec<&(&PointOut, &PointOut)> = both
        .iter()
        .skip(2 * both.len() / 3)
        .filter(|(h, p)| h.regime.as_deref() == Some("single_point") && p.regime.as_deref() == Some("single_point"))
        .collect();
    let worst = |q: &dyn Fn(&PointOut) -> f64| {
        sharp
            .iter()
            .map(|(h, p)| ((q(p) - q(h)) / q(h)).abs() * 100.0)
            .fold(0.0, f64::max)
    };
    let r_sharp = sharp.first().and_then(|(h, _)| h.radius).unwrap_or(f64::NAN);
    report.para(&format!(
        "Why they differ: on the S1002/UIC60 tread the gap near the contact point is far from the quadratic of its curvatures. Within a few millimetres of lateral shift the rigid contact point jumps between tread points (at 0.21 and 4.85 mm), and near the jumps the gap has two shallow minima; the Hertz ellipse of the one touching point sees only its local curvatures, while the real patch spreads over both (one region with two pressure lobes) and is wider across the track. A wider patch carries a larger spin moment (Mz grows with the fourth power of the patch size) and shifts the balance of the yaw moment, so the wheelset leaves the two-point regime at the tread jumps at other radii than on Hertz ellipses: x differs by up to {dx_max:.2} mm. On the sharp curves (R ≤ {r_sharp:.0} m, single-point contact on both), where the contact sits on the flange root, the two agree to {:.1} % in x, {:.1} % in yaw and {:.1} % in the outer wheel's Fy.",
        worst(&x_mm),
        worst(&yaw),
        worst(&fy(Side::Left)),
    ));
    report.shows(&format!(
        "on real profiles a Hertz ellipse is not a safe simplification for curving: near the tread jumps the wheelset's lateral shift differs by up to {dx_max:.2} mm between the ellipse and the real patch, while on sharp curves with the contact on the flange root they agree to {:.1} % in yaw.",
        worst(&yaw),
    ));
    files.add("curving_hertz_points.csv", curve::points_csv(&runs.hertz)?);
    files.add("curving_profiles_points.csv", curve::points_csv(&runs.profiles)?);
    Ok(())
}
