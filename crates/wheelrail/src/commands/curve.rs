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
//! Exit status: 1 on a bad case or an operating point outside the model's
//! range (nothing is written), when no point converges (nothing is
//! written), or when more than half of the points fail ([`more_than_half_failed`];
//! the output is written); 0 otherwise. Each point that did not converge
//! gets a warning on stderr (its row carries `converged = false` and the reason).
//!
//! | file | holds |
//! |---|---|
//! | `wheelrail_case::curve` | the study: case → `Prepared` → `solve_all` → `PointOut` per point (`--json`), `curve.csv` |
//! | `curve.rs` | [`run`]: progress, exit status, files, text |
//! | [`plot`] | the SVG panels against the swept variable and against cant deficiency |

pub mod plot;

pub use plot::{outputs, panels};
pub use wheelrail_case::curve::*;

use crate::case::CaseFile;
use crate::output::say;
use crate::CommonArgs;
use anyhow::{bail, Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use std::path::Path;
use wheelrail_case::curve::output::wheel_contacts;
use wheelrail_contact::creep::ModelSpec;
use wheelrail_core::fmt::Sig;
use wheelrail_curving::CurvingError;
use wheelrail_geometry::Side;

/// A progress bar on a terminal for runs expected to take more than about a second.
fn progress_bar(case: &CurveCase, n: usize) -> ProgressBar {
    let per_point = match &case.curving.model {
        ModelSpec::Fastsim(f) => 2e-7 * (f.grid.nx * f.grid.ny) as f64 * 100.0,
        // some 100 contact evaluations per point (Newton with forward differences)
        ModelSpec::Exact(e) => 300.0 * crate::commands::creep::exact_work(e.grid.nx, e.grid.ny) as f64 * 16e-9,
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
    warn_no_flange_contact(&file, &case, &prepared);
    let n = case.operating_points().len();
    let bar = progress_bar(&case, n);
    let results = solve_all(&case, &prepared, &mut |_| bar.inc(1));
    bar.finish_and_clear();
    let points: Vec<PointOut> = results.iter().map(|(op, r)| point_out(op, r)).collect();
    let failed: Vec<&PointOut> = points.iter().filter(|p| !p.converged).collect();
    // the solver options that bound a Newton run that ran out, by key
    let newton_hint = if results
        .iter()
        .any(|(_, r)| matches!(r, Err(CurvingError::NotConverged { .. })))
    {
        format!(
            "; Newton's method is bounded by [curving.solver] max_iterations = {} per regime attempt and tolerance = {} (the step of the scaled unknowns)",
            prepared.newton.max_iterations,
            Sig(prepared.newton.step_tolerance)
        )
    } else {
        String::new()
    };
    if failed.len() == points.len() {
        for p in failed.iter().take(5) {
            eprintln!(
                "error: the point V = {:.4} m/s, R = {} m did not converge: {}",
                p.speed,
                p.radius.map(|r| format!("{r:.3}")).unwrap_or_else(|| "inf".into()),
                p.reason.as_deref().unwrap_or("")
            );
        }
        bail!(
            "{}: no operating point converged ({} tried); nothing written{newton_hint}",
            file.path.display(),
            points.len()
        );
    }
    warn_points(&file, &points);
    let files = outputs(&case, &prepared, &points)?;
    let dir = common.out_dir(&path.to_string_lossy());
    let written = files.write(&dir)?;
    if common.json {
        say(serde_json::to_string_pretty(&points)?);
    } else {
        print_text(&case, &prepared, &points);
    }
    written.tell(common.json);
    if more_than_half_failed(failed.len(), points.len()) {
        bail!(
            "{}: {} of {} operating points did not converge, more than half: the sweep mostly lies where the model finds no steady state; the converged points are written to {}{newton_hint}",
            file.path.display(),
            failed.len(),
            points.len(),
            dir.display()
        );
    }
    Ok(())
}

fn print_text(case: &CurveCase, prepared: &Prepared, points: &[PointOut]) {
    if let Some(t) = &case.title {
        say(t);
    }
    let c = &case.curving;
    let mm = |v: Option<f64>| v.map(|v| format!("{:.3} mm", v * 1e3)).unwrap_or_else(|| "none".into());
    say(format!(
        "W = {:.1} N, μ = {}, model {} on {} patches, {}-hand curve, φ_SE = {:.5} rad; semi-gauge a = {:.4} m (contact points, centred); x_f left {}, right {}",
        c.axle_load,
        c.friction,
        c.model.name(),
        if c.profile_patches { "profile" } else { "Hertz" },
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
