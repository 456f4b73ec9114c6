//! `wheelrail reproduce`, section 5.4 of the thesis: the two steady-curving
//! cases (Figures 27–32) from `examples/thesis_curving_speed.toml` and
//! `examples/thesis_curving_radius.toml`, and a table that decides, for each
//! of the five conclusions at the end of §5.4, whether our results show it,
//! by a computed check (least-squares fits, sign tests), not by prose.
//!
//! The case files are compiled in; the profiles they name are read from the
//! source tree's `data/profiles/` (the paths are resolved against the
//! `examples/` folder of the checkout the program was built from).

use crate::case::CaseFile;
use crate::commands::curve::{self, CurveCase, PointOut, Prepared, SweepVariable};
use crate::output::Outputs;
use crate::plot::stacked_svg;
use crate::report::{Comparison, Report, Unit};
use crate::thesis;
use anyhow::{Context, Result};
use serde::Serialize;
use std::path::PathBuf;
use wheelrail_core::units::FOOT;
use wheelrail_curving::ContactKind;
use wheelrail_geometry::Side;

const SPEED_CASE: &str = include_str!("../../../../examples/thesis_curving_speed.toml");
const RADIUS_CASE: &str = include_str!("../../../../examples/thesis_curving_radius.toml");

/// R² at or above which a relation counts as "nearly linear" / "proportional".
pub const LINEAR_R2: f64 = 0.95;
/// R² of the normal loads against φ_D for "proportional" (they are smooth: a stricter bar).
pub const NORMAL_LOAD_R2: f64 = 0.99;
/// The smallest change over a sweep that counts as a response, not noise: yaw \[rad\].
pub const MIN_YAW_CHANGE: f64 = 1e-4;
/// The smallest relative change of β̇/V over a sweep that counts as a
/// response to φ_D (conclusion 5) [-].
pub const MIN_SPIN_RESPONSE: f64 = 0.01;

/// The path a compiled-in example is anchored at: the checkout's `examples/`.
fn example_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples")
        .join(name)
}

/// A figure: file name, title, caption.
type Figure = (&'static str, &'static str, &'static str);

/// One case solved.
pub struct CurvingRun {
    /// the validated case
    pub case: CurveCase,
    /// its geometry and model
    pub prepared: Prepared,
    /// the points, in sweep order
    pub points: Vec<PointOut>,
}

fn load(text: &str, name: &str) -> Result<CurveCase> {
    let file = CaseFile::from_text(text, &example_path(name))?;
    curve::load_case(&file)
}

fn run_case(text: &str, name: &str) -> Result<CurvingRun> {
    let case = load(text, name)?;
    let prepared = case.prepare().with_context(|| format!("examples/{name}"))?;
    let points = solve(&case, &prepared);
    Ok(CurvingRun { case, prepared, points })
}

fn solve(case: &CurveCase, prepared: &Prepared) -> Vec<PointOut> {
    curve::solve_all(case, prepared, &mut |_| {})
        .iter()
        .map(|(op, r)| curve::point_out(op, r))
        .collect()
}

/// A least-squares line `y = intercept + slope x` and its R².
#[derive(Clone, Copy, Debug, Serialize)]
pub struct LineFit {
    pub slope: f64,
    pub intercept: f64,
    /// coefficient of determination 1 − SS_res/SS_tot (1 for a flat exact fit)
    pub r2: f64,
    /// points fitted
    pub n: usize,
}

/// Fits a line; `None` for fewer than 3 points or no spread in x.
pub fn line_fit(pts: &[(f64, f64)]) -> Option<LineFit> {
    let n = pts.len();
    if n < 3 {
        return None;
    }
    let nf = n as f64;
    let mx = pts.iter().map(|p| p.0).sum::<f64>() / nf;
    let my = pts.iter().map(|p| p.1).sum::<f64>() / nf;
    let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
    let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let syy: f64 = pts.iter().map(|p| (p.1 - my).powi(2)).sum();
    if sxx <= 0.0 {
        return None;
    }
    let slope = sxy / sxx;
    let intercept = my - slope * mx;
    let ss_res: f64 = pts.iter().map(|p| (p.1 - intercept - slope * p.0).powi(2)).sum();
    let r2 = if syy > 0.0 { 1.0 - ss_res / syy } else { 1.0 };
    Some(LineFit {
        slope,
        intercept,
        r2,
        n,
    })
}

fn converged(points: &[PointOut]) -> impl Iterator<Item = &PointOut> {
    points.iter().filter(|p| p.converged)
}

fn single_point(points: &[PointOut]) -> Vec<&PointOut> {
    converged(points)
        .filter(|p| p.regime.as_deref() == Some("single_point"))
        .collect()
}

fn flange_points(points: &[PointOut]) -> Vec<&PointOut> {
    converged(points)
        .filter(|p| p.contacts.iter().any(|c| c.kind == ContactKind::Flange))
        .collect()
}

fn wheel_n(p: &PointOut, wheel: Side) -> f64 {
    p.contacts.iter().filter(|c| c.wheel == wheel).map(|c| c.n).sum()
}

/// One row of the conclusions table.
#[derive(Clone, Debug, Serialize)]
pub struct ConclusionCheck {
    /// 1 … 5
    pub number: usize,
    /// the thesis' words
    pub conclusion: String,
    /// what was computed
    pub check: String,
    /// the numbers
    pub measured: String,
    /// "shown", "not shown" or "not testable"
    pub verdict: String,
}

fn verdict(ok: Option<bool>) -> String {
    match ok {
        Some(true) => "shown".into(),
        Some(false) => "not shown".into(),
        None => "not testable".into(),
    }
}

fn fit_text(f: Option<LineFit>, unit: &str) -> String {
    match f {
        Some(f) => format!("slope {:.4e} {unit}/rad, R² = {:.5} ({} points)", f.slope, f.r2, f.n),
        None => "fewer than 3 single-point points".into(),
    }
}

/// The five checks (module docs); `c1` the constant-radius case, `c2` the
/// constant-speed one; `outer` the flanging side.
pub fn conclusions(c1: &[PointOut], c2: &[PointOut], outer: Side, axle_load: f64) -> Vec<ConclusionCheck> {
    let t = |i: usize| thesis::CURVE_CONCLUSIONS[i].to_string();
    let sp1 = single_point(c1);
    let by_phi =
        |f: &dyn Fn(&PointOut) -> f64| -> Vec<(f64, f64)> { sp1.iter().map(|p| (p.cant_deficiency, f(p))).collect() };
    let mut rows = Vec::new();

    // 1: yaw against φ_D, constant radius, single-point contact
    let yaw = line_fit(&by_phi(&|p| p.yaw.unwrap_or(0.0)));
    let span = |pts: &[&PointOut]| -> f64 {
        let (lo, hi) = pts.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), p| {
            (l.min(p.cant_deficiency), h.max(p.cant_deficiency))
        });
        hi - lo
    };
    let yaw_change = yaw.map(|f| (f.slope * span(&sp1)).abs());
    rows.push(ConclusionCheck {
        number: 1,
        conclusion: t(0),
        check: format!(
            "case 1 (constant R), single-point points: least-squares line of the yaw θ against φ_D; shown if R² ≥ {LINEAR_R2} and the fitted change of θ over the sweep is at least {:.1} mrad",
            MIN_YAW_CHANGE * 1e3
        ),
        measured: format!(
            "{}; fitted change of θ {:.4} mrad over Δφ_D = {:.4} rad",
            fit_text(yaw, "rad"),
            yaw_change.unwrap_or(0.0) * 1e3,
            span(&sp1)
        ),
        verdict: verdict(yaw.map(|f| f.r2 >= LINEAR_R2 && yaw_change.unwrap_or(0.0) >= MIN_YAW_CHANGE)),
    });

    // 2: lateral shift grows with curvature at constant speed until flanging
    let sp2 = single_point(c2);
    let fl2 = flange_points(c2);
    let steps: Vec<f64> = sp2
        .windows(2)
        .filter_map(|w| {
            let (k0, k1) = (1.0 / w[0].radius?, 1.0 / w[1].radius?);
            Some((w[1].x? - w[0].x?) * outer.sign() * (k1 - k0).signum())
        })
        .collect();
    let rising = steps.iter().filter(|d| **d > 0.0).count();
    rows.push(ConclusionCheck {
        number: 2,
        conclusion: t(1),
        check: "case 2 (constant V, R decreasing): sign test on the outward lateral shift between consecutive single-point points (it must grow with the curvature 1/R at every step, the longitudinal-creep yaw moment being balanced by a larger rolling-radius difference), and the sweep must end in flange contact once the shift reaches x_f".into(),
        measured: format!(
            "outward shift grows at {rising} of {} single-point steps; {} of {} points in flange contact",
            steps.len(),
            fl2.len(),
            c2.len()
        ),
        verdict: verdict((!steps.is_empty()).then_some(rising == steps.len() && !fl2.is_empty())),
    });

    // 3: opposite Fx at tread and flange of the flanging wheel
    let mut flanging: Vec<&PointOut> = flange_points(c1);
    flanging.extend(flange_points(c2));
    let opposite = flanging
        .iter()
        .filter(|p| {
            let on = |kind: ContactKind| {
                p.contacts
                    .iter()
                    .filter(|c| c.wheel == outer && c.kind == kind)
                    .map(|c| c.fx)
                    .sum::<f64>()
            };
            on(ContactKind::Tread) * on(ContactKind::Flange) < 0.0
        })
        .count();
    rows.push(ConclusionCheck {
        number: 3,
        conclusion: t(2),
        check: format!(
            "every converged point of both cases with a flange contact: sign of Fx at the tread times Fx at the flange of the {outer} (flanging) wheel; shown if negative at every such point"
        ),
        measured: format!("opposite signs at {opposite} of {} flange-contact points", flanging.len()),
        verdict: verdict((!flanging.is_empty()).then_some(opposite == flanging.len())),
    });

    // 4: normal loads proportional to φ_D, single-point contact
    let nl = line_fit(&by_phi(&|p| wheel_n(p, Side::Left)));
    let nr = line_fit(&by_phi(&|p| wheel_n(p, Side::Right)));
    let diff_at_zero = match (nl, nr) {
        (Some(l), Some(r)) => Some((l.intercept - r.intercept) / axle_load),
        _ => None,
    };
    let outer_grows = match (nl, nr) {
        (Some(l), Some(r)) => Some(outer.sign() * (l.slope - r.slope) > 0.0),
        _ => None,
    };
    rows.push(ConclusionCheck {
        number: 4,
        conclusion: t(3),
        check: format!(
            "case 1, single-point points: least-squares lines of N_L and N_R against φ_D; shown if both have R² ≥ {NORMAL_LOAD_R2} and the outer wheel's load grows with φ_D (the thesis also notes N_L ≈ N_R at φ_D = 0: the fitted (N_L − N_R)/W there is listed)"
        ),
        measured: format!(
            "N_L: {}; N_R: {}; fitted (N_L − N_R)/W at φ_D = 0: {}",
            fit_text(nl, "N"),
            fit_text(nr, "N"),
            diff_at_zero.map(|d| format!("{d:+.4}")).unwrap_or_else(|| "—".into())
        ),
        verdict: verdict(match (nl, nr, outer_grows) {
            (Some(l), Some(r), Some(g)) => Some(l.r2 >= NORMAL_LOAD_R2 && r.r2 >= NORMAL_LOAD_R2 && g),
            _ => None,
        }),
    });

    // 5: spin change proportional to φ_D. β̇ carries a purely kinematic
    // part: at a fixed shift the wheels roll on radii ≠ r0, so β̇ = V(1/r − 1/r0)
    // grows with V whatever the lateral load. Speed varies along case 1, so
    // φ_D = V²/(Rg) − φ_SE and V move together and β̇ against φ_D would show a
    // line from V alone; β̇/V removes that part. Shown when β̇/V follows φ_D
    // (R² ≥ LINEAR_R2) AND changes by at least MIN_SPIN_RESPONSE of its mean
    // over the sweep, in both cases.
    let per_speed = |pts: &mut dyn Iterator<Item = &PointOut>| -> Vec<(f64, f64)> {
        pts.filter(|p| p.speed > 0.0)
            .map(|p| (p.cant_deficiency, p.spin_change.unwrap_or(0.0) / p.speed))
            .collect()
    };
    let s1 = per_speed(&mut single_point(c1).into_iter());
    let s2 = per_speed(&mut converged(c2));
    let response = |pts: &[(f64, f64)], fit: Option<LineFit>| -> Option<(LineFit, f64)> {
        let fit = fit?;
        let mean = pts.iter().map(|p| p.1.abs()).sum::<f64>() / pts.len() as f64;
        let lo = pts.iter().map(|p| p.0).fold(f64::INFINITY, f64::min);
        let hi = pts.iter().map(|p| p.0).fold(f64::NEG_INFINITY, f64::max);
        let change = (fit.slope * (hi - lo)).abs();
        Some((fit, if mean > 0.0 { change / mean } else { f64::INFINITY }))
    };
    let r1 = response(&s1, line_fit(&s1));
    let r2 = response(&s2, line_fit(&s2));
    let text = |r: Option<(LineFit, f64)>| match r {
        Some((f, rel)) => format!(
            "β̇/V slope {:.4e} 1/(m·rad), R² = {:.5}, change over the sweep {:.2e} of its mean ({} points)",
            f.slope, f.r2, rel, f.n
        ),
        None => "fewer than 3 points".into(),
    };
    let ok = |r: Option<(LineFit, f64)>| r.map(|(f, rel)| f.r2 >= LINEAR_R2 && rel >= MIN_SPIN_RESPONSE);
    rows.push(ConclusionCheck {
        number: 5,
        conclusion: t(4),
        check: format!(
            "least-squares line of β̇/V (the spin change with its purely kinematic part ∝ V removed) against φ_D: case 1 over its single-point points, case 2 over all its converged points; shown if in both R² ≥ {LINEAR_R2} and β̇/V changes by at least {MIN_SPIN_RESPONSE} of its mean over the sweep"
        ),
        measured: format!("case 1: {}; case 2: {}", text(r1), text(r2)),
        verdict: verdict(match (ok(r1), ok(r2)) {
            (Some(a), Some(b)) => Some(a && b),
            _ => None,
        }),
    });
    rows
}

/// What the section leaves in the report folder as `curving_summary.json`.
#[derive(Serialize)]
struct Summary<'a> {
    conclusions: &'a [ConclusionCheck],
    case1: &'a [PointOut],
    case2: &'a [PointOut],
    case1_at_thesis_radius: &'a [PointOut],
}

/// The section's numbers for `reproduce --json` (SI): the inputs set
/// beside the thesis', the five conclusions and every point of the runs.
#[derive(Serialize)]
pub struct CurvingOut {
    pub comparisons: Vec<Comparison>,
    pub conclusions: Vec<ConclusionCheck>,
    /// case 1: constant radius, speed varied
    pub case1: Vec<PointOut>,
    /// case 2: constant speed, radius varied
    pub case2: Vec<PointOut>,
    /// case 1's geometry and model on the thesis' radius
    pub case1_at_thesis_radius: Vec<PointOut>,
}

fn outer_x_f(run: &CurvingRun) -> Option<f64> {
    match run.case.outer_side() {
        Side::Left => run.prepared.x_f.0,
        Side::Right => run.prepared.x_f.1,
    }
}

/// Adds the §5.4 section to the report: figures, tables, the conclusions;
/// returns its numbers.
pub fn section(report: &mut Report, files: &mut Outputs) -> Result<CurvingOut> {
    let c1 = run_case(SPEED_CASE, "thesis_curving_speed.toml")?;
    let c2 = run_case(RADIUS_CASE, "thesis_curving_radius.toml")?;
    // the first case on the thesis' own radius, same geometry and model
    let mut at_thesis = load(SPEED_CASE, "thesis_curving_speed.toml")?;
    at_thesis.curving.radius = Some(thesis::CURVE_RADIUS_FT * FOOT);
    at_thesis.curving.sweep = Some(curve::CurveSweep {
        variable: SweepVariable::Speed,
        from: 60.0 * FOOT,
        to: 115.0 * FOOT,
        points: 12,
    });
    let p1145 = solve(&at_thesis, &c1.prepared);
    let outer = c1.case.outer_side();
    let w = c1.case.curving.axle_load;

    report.heading("Steady curving of a free wheelset (thesis §5.4, Figures 27–32)");
    let cv = &c1.case.curving;
    report.para(&format!(
        "The thesis' CURV example: a free wheelset (no suspension) on a curve, the heuristic creep model (Kalker's linear theory saturated by the modified Vermeulen–Johnson law), single- and two-point contact, Newton's method. Its CNA 33-inch wheel on AREA 132-lb rail is not available; we use the North American pair we have, the measured wheel Car7216_0001r.whl on the measured worn heavy-haul high rail site_b_hr.prr canted 1:40, with wheels of 838.2 mm (33 in) diameter, flange-back distance 1346.2 mm (53 in) and gauge 1435.1 mm (56.5 in). Assumed where the thesis is silent: axle load W = {:.1} N (2 × 3500 lbf, the wheel load of its contact examples), μ = {} (its finite-element value), steel E = 206.84 GPa (30e6 psi), ν = 0.30, and φ_SE = {} rad as printed (13°, about twice the largest North American cant). Right-hand curve: the left wheel is the outer, flanging one; x is positive toward it. The case files are examples/thesis_curving_speed.toml and examples/thesis_curving_radius.toml; docs/curving.md, \"Thesis example\", lists every assumption.",
        w, cv.friction, thesis::CURVE_SUPERELEVATION_RAD
    ));
    let xf_ours = outer_x_f(&c1).unwrap_or(f64::NAN);
    let inputs = vec![
        Comparison::new(
            "semi-gauge a (ours: half the lateral distance of the centred contact points; another profile pair)",
            Unit::MM_FT,
            c1.prepared.geometry.semi_gauge(),
        )
        .thesis(thesis::CURVE_SEMI_GAUGE_FT * FOOT),
        Comparison::new(
            "flange-contact shift x_f (from the contact geometry; another profile pair)",
            Unit::MM_FT,
            xf_ours,
        )
        .thesis(thesis::XF_FT * FOOT),
        Comparison::new("superelevation φ_SE", Unit::RAD, cv.superelevation).thesis(thesis::CURVE_SUPERELEVATION_RAD),
        Comparison::new(
            "case 1 curve radius R (below: why)",
            Unit::M_FT,
            cv.radius.unwrap_or(f64::NAN),
        )
        .thesis(thesis::CURVE_RADIUS_FT * FOOT)
        .changed_input(),
        Comparison::new(
            "case 2 speed V",
            Unit::M_S_FT_S,
            c2.case.curving.speed.unwrap_or(f64::NAN),
        )
        .thesis(thesis::CURVE_SPEED_FT_S * FOOT),
    ];
    report.comparisons(&inputs);
    let flanged_1145 = p1145
        .iter()
        .filter(|p| p.converged && p.contacts.iter().any(|c| c.kind == ContactKind::Flange))
        .count();
    let conv_1145 = p1145.iter().filter(|p| p.converged).count();
    report.para(&format!(
        "Case 1 runs on R = {:.0} m ({:.0} ft) instead of the thesis' {:.0} m ({:.0} ft), an input changed on purpose. On {:.0} m, at V = {:.1} … {:.1} m/s (60 … 115 ft/s), our wheelset is in flange contact at {flanged_1145} of {conv_1145} converged points ({} tried): a free wheelset runs near its pure-rolling line, r_L − r_R = 2 a r0/R, which on that radius needs {:.2} mm, more than the {:.2} mm our tread gives before the flange touches. The thesis' pair must have had a rolling-radius difference of at least {:.2} mm at its x_f. On the larger radius the wheelset stays in single-point contact, the regime of the thesis' Figures 27–29.",
        cv.radius.unwrap_or(f64::NAN),
        cv.radius.unwrap_or(f64::NAN) / FOOT,
        thesis::CURVE_RADIUS_FT * FOOT,
        thesis::CURVE_RADIUS_FT,
        thesis::CURVE_RADIUS_FT * FOOT,
        60.0 * FOOT,
        115.0 * FOOT,
        p1145.len(),
        2.0 * c1.prepared.geometry.semi_gauge() * c1.prepared.geometry.nominal_radius() / (thesis::CURVE_RADIUS_FT * FOOT) * 1e3,
        tread_delta_r_at_flange(&c1) * 1e3,
        2.0 * thesis::CURVE_SEMI_GAUGE_FT * FOOT * c1.prepared.geometry.nominal_radius() / (thesis::CURVE_RADIUS_FT * FOOT) * 1e3,
    ));

    report.shows(&format!(
        "the thesis' curving behaviour is reproduced in its trends with another profile pair: on a large radius the free wheelset runs in single-point contact with a lateral shift and yaw that grow with the cant deficiency (case 1); as the radius falls it moves out until it flanges at x_f = {:.2} mm (case 2), after which the yaw, the spin change and the two-point forces take up the curving moment. The numbers differ from the thesis' because the profiles do.",
        xf_ours * 1e3
    ));
    let label = "cant deficiency φ_D [rad]";
    let figs: [(&CurvingRun, [Figure; 3]); 2] = [
        (
            &c1,
            [
                ("fig27_curving_shift_yaw.svg", "Lateral shift and yaw (case 1, constant R; thesis Figure 27)", "Analogue of the thesis' Figure 27, case 1 (constant radius, speed varied, single-point contact): lateral shift x and yaw θ against the cant deficiency φ_D. The yaw makes the lateral creepage whose force balances the unbalance m g φ_D."),
                ("fig28_curving_spin.svg", "Change of the spin rate (case 1; thesis Figure 28)", "Analogue of the thesis' Figure 28, case 1: the steady change of the spin rate β̇ against φ_D."),
                ("fig29_curving_normal.svg", "Normal loads (case 1; thesis Figure 29)", "Analogue of the thesis' Figure 29, case 1: normal loads of the two wheels against φ_D."),
            ],
        ),
        (
            &c2,
            [
                ("fig30_curving_shift_yaw.svg", "Lateral shift and yaw (case 2, constant V; thesis Figure 30)", "Analogue of the thesis' Figure 30, case 2 (constant speed, radius decreasing): lateral shift x (with the flange-contact shift x_f as a dashed level line) and yaw θ against φ_D. The wheelset moves outward as the radius decreases until it flanges at x = x_f; from then on the yaw, the spin change and the two-point forces take up the curving moment."),
                ("fig31_curving_spin.svg", "Change of the spin rate (case 2; thesis Figure 31)", "Analogue of the thesis' Figure 31, case 2: β̇ against φ_D through the single-point and flange regimes."),
                ("fig32_curving_normal.svg", "Normal loads and flange force (case 2; thesis Figure 32)", "Analogue of the thesis' Figure 32, case 2: normal forces on the treads and, from flanging on, on the left flange (zero before)."),
            ],
        ),
    ];
    for (run, list) in figs {
        let panels = curve::panels(&run.points, &|p| p.cant_deficiency, label, outer, outer_x_f(run));
        for (k, (file, title, caption)) in list.iter().enumerate() {
            files.add(
                *file,
                stacked_svg(title, &panels[k], 900, if k == 0 { 300 } else { 420 })?,
            );
            report.figure(file, caption);
        }
    }
    let panels = curve::panels(&c2.points, &|p| p.cant_deficiency, label, outer, outer_x_f(&c2));
    files.add(
        "curving_case2_lv.svg",
        stacked_svg("Case 2: L/V per wheel and Nadal's limit", &panels[3], 900, 420)?,
    );
    report.figure("curving_case2_lv.svg", "Beyond the thesis, case 2: L/V of each wheel and Nadal's limit (tan γ − μ)/(1 + μ tan γ) at the track-frame angle γ = δ + σφ of the flanging wheel's flange contact (none without flange contact).");
    files.add("curving_case1.csv", curve::points_csv(&c1.points)?);
    files.add("curving_case2.csv", curve::points_csv(&c2.points)?);

    // regime summary and the conclusions
    let mut regime_rows = Vec::new();
    for (name, run) in [
        ("case 1", &c1.points),
        ("case 2", &c2.points),
        ("case 1 on the thesis' R = 349 m (1145 ft)", &p1145),
    ] {
        let count = |r: &str| {
            run.iter()
                .filter(|p| p.converged && p.regime.as_deref() == Some(r))
                .count()
        };
        let worst = converged(run).filter_map(|p| p.residual_max).fold(0.0_f64, f64::max);
        regime_rows.push(vec![
            name.to_string(),
            run.len().to_string(),
            run.iter().filter(|p| p.converged).count().to_string(),
            count("single_point").to_string(),
            count("two_point_tread").to_string(),
            count("flange").to_string(),
            count("flange_only").to_string(),
            format!("{worst:.1e}"),
        ]);
    }
    report.table(
        &[
            "run",
            "points",
            "converged",
            "single point",
            "two-point (tread)",
            "flange",
            "flange only (climb)",
            "largest residual / W",
        ],
        &regime_rows,
    );
    if let Some(peak) = tread_peak(&c2.points, outer) {
        report.para(&peak);
    }
    let checks = conclusions(&c1.points, &c2.points, outer, w);
    report.para("The five conclusions at the end of section 5.4, each decided by the computed check beside it:");
    let rows: Vec<Vec<String>> = checks
        .iter()
        .map(|c| {
            vec![
                c.number.to_string(),
                c.conclusion.clone(),
                c.check.clone(),
                c.measured.clone(),
                c.verdict.clone(),
            ]
        })
        .collect();
    report.table(&["#", "thesis (§5.4)", "check", "measured", "verdict"], &rows);
    let summary = Summary {
        conclusions: &checks,
        case1: &c1.points,
        case2: &c2.points,
        case1_at_thesis_radius: &p1145,
    };
    files.add("curving_summary.json", serde_json::to_string_pretty(&summary)?);
    Ok(CurvingOut {
        comparisons: inputs,
        conclusions: checks,
        case1: c1.points,
        case2: c2.points,
        case1_at_thesis_radius: p1145,
    })
}

/// The text about the flanging wheel's tread load in case 2 (the thesis: it
/// peaks after flange contact and then falls), from the numbers.
fn tread_peak(points: &[PointOut], outer: Side) -> Option<String> {
    let fl = flange_points(points);
    let tread: Vec<(f64, f64)> = fl
        .iter()
        .map(|p| {
            (
                p.cant_deficiency,
                p.contacts
                    .iter()
                    .filter(|c| c.wheel == outer && c.kind == ContactKind::Tread)
                    .map(|c| c.n)
                    .sum::<f64>(),
            )
        })
        .collect();
    if tread.len() < 3 {
        return None;
    }
    let (k, max) = tread
        .iter()
        .enumerate()
        .fold((0, f64::NEG_INFINITY), |b, (i, t)| if t.1 > b.1 { (i, t.1) } else { b });
    let last = tread[tread.len() - 1];
    Some(if k > 0 && k + 1 < tread.len() {
        format!(
            "Case 2, flanging: the {outer} tread load peaks at {:.3} kN at φ_D = {:.4} rad after flange contact and falls to {:.3} kN at φ_D = {:.4} rad, as the thesis describes (Figure 32).",
            max / 1e3,
            tread[k].0,
            last.1 / 1e3,
            last.0
        )
    } else {
        format!(
            "Case 2, flanging: the {outer} tread load does not pass a peak inside the sweep (largest {:.3} kN at φ_D = {:.4} rad, the {} end); the thesis' Figure 32 shows a peak after flange contact.",
            max / 1e3,
            tread[k].0,
            if k == 0 { "first" } else { "last" }
        )
    })
}

/// The largest rolling-radius difference of the tread before flange contact
/// on the outer side \[m\], from the curving geometry just inside x_f.
fn tread_delta_r_at_flange(run: &CurvingRun) -> f64 {
    let Some(xf) = outer_x_f(run) else { return f64::NAN };
    let s = run.case.outer_side().sign();
    let g = &run.prepared.geometry;
    let shift = s * (xf - 2.0 * wheelrail_curving::geometry::JUMP_OFFSET);
    match g.branch_of(shift).and_then(|b| g.at(b, shift)) {
        Ok(w) => (w.left.r - w.right.r).abs(),
        Err(_) => f64::NAN,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::commands::curve::output::ContactOut;

    fn contact(wheel: Side, kind: ContactKind, n: f64, fx: f64) -> ContactOut {
        ContactOut {
            wheel,
            kind,
            n,
            fx,
            fy: 0.0,
            mz: 0.0,
            mz_model: None,
            delta: if kind == ContactKind::Flange { 1.2 } else { 0.05 },
            r: 0.42,
            y_track: 0.75,
            xi: 0.0,
            eta: 0.0,
            phi: 0.0,
            a: 0.005,
            b: 0.005,
            patch: "hertz",
            area: std::f64::consts::PI * 0.005 * 0.005,
            p_max: 1.5 * n / (std::f64::consts::PI * 0.005 * 0.005),
            cut_contact: false,
            wear_number: 0.0,
        }
    }

    /// A synthetic point: single-point contact, or flange contact on the left
    /// wheel with the given tread and flange Fx.
    #[allow(clippy::too_many_arguments)]
    fn point(
        phi_d: f64,
        radius: f64,
        x: f64,
        yaw: f64,
        spin: f64,
        n_l: f64,
        n_r: f64,
        flange: Option<(f64, f64)>,
    ) -> PointOut {
        let mut contacts = vec![contact(
            Side::Left,
            ContactKind::Tread,
            n_l,
            flange.map_or(0.0, |f| f.0),
        )];
        if let Some((_, fx_f)) = flange {
            contacts.push(contact(Side::Left, ContactKind::Flange, 0.2 * n_l, fx_f));
        }
        contacts.push(contact(Side::Right, ContactKind::Tread, n_r, 0.0));
        PointOut {
            speed: 20.0,
            radius: Some(radius),
            cant_deficiency: phi_d,
            x: Some(x),
            yaw: Some(yaw),
            spin_change: Some(spin),
            contacts,
            residual_max: Some(1e-12),
            converged: true,
            two_point: flange.is_some(),
            regime: Some(if flange.is_some() { "flange" } else { "single_point" }.into()),
            regime_shift: None,
            angle_of_attack: Some(yaw),
            roll: Some(0.0),
            residuals: Some([0.0; 5]),
            iterations: Some(3),
            wheels: Vec::new(),
            reason: None,
        }
    }

    /// Points built to show each conclusion (linear in φ_D, outward shift
    /// growing with curvature, opposite Fx at flange and tread) give
    /// "shown" five times; the same points with the trends broken (yaw and
    /// spin alternating, the shift falling once, equal signs of Fx) give
    /// "not shown" for exactly the broken ones.
    #[test]
    fn conclusions_are_decided_by_the_numbers() {
        let w = 30e3;
        let c1: Vec<PointOut> = (0..9)
            .map(|i| {
                let d = -0.1 + 0.025 * i as f64;
                point(
                    d,
                    700.0,
                    0.008,
                    -5e-3 * d,
                    0.2 + 0.5 * d,
                    0.5 * w + 1e4 * d,
                    0.5 * w - 5e3 * d,
                    None,
                )
            })
            .collect();
        let c2: Vec<PointOut> = (0..8)
            .map(|i| {
                let k = (1.0 + i as f64) / 1000.0; // curvature 1/R
                let flange = (i >= 5).then_some((-300.0 * i as f64, 300.0 * i as f64));
                point(
                    -0.2 + 100.0 * k,
                    1.0 / k,
                    (0.002 * i as f64).min(0.0128),
                    1e-3,
                    0.1 - 0.7 * k,
                    0.5 * w,
                    0.5 * w,
                    flange,
                )
            })
            .collect();
        let v: Vec<String> = conclusions(&c1, &c2, Side::Left, w)
            .into_iter()
            .map(|c| c.verdict)
            .collect();
        assert_eq!(v, ["shown"; 5], "{v:?}");

        let mut b1 = c1;
        for (i, p) in b1.iter_mut().enumerate() {
            let s = if i % 2 == 0 { 1.0 } else { -1.0 };
            p.yaw = Some(1e-3 * s);
            p.spin_change = Some(0.1 * s);
        }
        let mut b2 = c2;
        b2[2].x = Some(0.0); // the outward shift falls once
        for p in b2.iter_mut().filter(|p| p.two_point) {
            p.contacts[1].fx = p.contacts[0].fx; // same sign at flange and tread
        }
        let v: Vec<String> = conclusions(&b1, &b2, Side::Left, w)
            .into_iter()
            .map(|c| c.verdict)
            .collect();
        assert_eq!(
            v,
            ["not shown", "not shown", "not shown", "shown", "not shown"],
            "{v:?}"
        );
        // β̇ ∝ V with β̇/V constant (the kinematic part only): not shown,
        // although β̇ against φ_D alone would be a near-perfect line
        let mut k1: Vec<PointOut> = conclusions_fixture_speeds();
        for p in k1.iter_mut() {
            p.spin_change = Some(5.25e-3 * p.speed);
        }
        let c2k: Vec<PointOut> = b2.clone();
        let v = conclusions(&k1, &c2k, Side::Left, w);
        assert_eq!(v[4].verdict, "not shown", "{:?}", v[4]);
        // no flange contact at all: conclusion 3 cannot be tested
        let v = conclusions(&b1[..3], &b2[..4], Side::Left, w);
        assert_eq!(v[2].verdict, "not testable");
    }

    /// Case-1-like points: V from 30 to 50 m/s on R = 700 m, φ_D from
    /// V²/(Rg) − 0.2.
    fn conclusions_fixture_speeds() -> Vec<PointOut> {
        (0..9)
            .map(|i| {
                let v = 30.0 + 2.5 * i as f64;
                let d = v * v / (700.0 * 9.81) - 0.2;
                let mut p = point(d, 700.0, 0.008, -5e-3 * d, 0.0, 15e3 + 1e4 * d, 15e3 - 5e3 * d, None);
                p.speed = v;
                p
            })
            .collect()
    }

    /// A line through exact points has R² = 1 and the slope of its
    /// definition; noise lowers R² (closed form for these values).
    #[test]
    fn line_fit_recovers_a_line_and_scores_scatter() {
        let pts: Vec<(f64, f64)> = (0..5).map(|i| (i as f64, 2.0 + 3.0 * i as f64)).collect();
        let f = line_fit(&pts).unwrap();
        assert!((f.slope - 3.0).abs() < 1e-12 && (f.intercept - 2.0).abs() < 1e-12);
        assert!((f.r2 - 1.0).abs() < 1e-12);
        // y = 0, 1, 0, 1 at x = 0..3: slope 0.2, SS_tot = 1, SS_res = 0.8, R² = 0.2
        let f = line_fit(&[(0.0, 0.0), (1.0, 1.0), (2.0, 0.0), (3.0, 1.0)]).unwrap();
        assert!((f.slope - 0.2).abs() < 1e-12 && (f.r2 - 0.2).abs() < 1e-12, "{f:?}");
        assert!(line_fit(&[(1.0, 1.0), (1.0, 2.0), (1.0, 3.0)]).is_none());
    }
}
