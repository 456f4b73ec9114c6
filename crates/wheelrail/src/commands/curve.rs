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
//! | `curve.rs` | case → [`Prepared`] (contact table, curving geometry, the built creep model) → [`solve_all`] → [`run`] |
//! | [`case`] | the raw `[curving]` sections and their validation into [`CurveCase`]; the operating points come from `wheelrail_curving::operating` |
//! | [`output`] | [`PointOut`] per point (`--json`), `curve.csv` |
//! | [`plot`] | the SVG panels against the swept variable and against cant deficiency |

pub mod case;
pub mod output;
pub mod plot;

pub use case::{load_case, CurveCase, RawCurving};
pub use output::{point_out, points_csv, PointOut};
pub use plot::{outputs, panels};
pub use wheelrail_curving::{Sweep as CurveSweep, SweepVariable};

use crate::case::CaseFile;
use crate::output::say;
use crate::CommonArgs;
use anyhow::{anyhow, bail, Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use output::wheel_contacts;
use std::path::Path;
use wheelrail_contact::creep::{CreepModel, ExactSpec, ModelSpec};
use wheelrail_contact::exact::NormalOptions;
use wheelrail_contact::problem::ProblemOptions;
use wheelrail_core::fmt::Sig;
use wheelrail_curving::{
    CurvingError, CurvingGeometry, CurvingProblem, CurvingSolution, NewtonOptions, Operating, PatchSource,
    ProfilePatches, Terms, Validity, WheelsetLoad,
};
use wheelrail_geometry::{contact_table, ContactSolver, GapOptions, Side};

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
    /// each contact's patch from the profiles (`contact_patch = "profiles"`)
    pub patches: Option<ProfilePatches>,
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
        // profile patches: the exact model starts each rolling solve from the
        // last traction on the contact's kept grid, and accepts contact at the
        // grid's edges (checked by the patches, which know the surface's ends)
        let (spec, patches) = match (&c.model, c.profile_patches) {
            (ModelSpec::Exact(e), true) => {
                let e = ExactSpec {
                    warm_start: true,
                    normal: NormalOptions {
                        allow_edge_contact: true,
                        ..e.normal
                    },
                    ..*e
                };
                let options = ProblemOptions {
                    nx: e.grid.nx,
                    ny: e.grid.ny,
                    normal: e.normal,
                    tangential: e.tangential,
                    ..ProblemOptions::default()
                };
                let patches = ProfilePatches::new(solver.clone(), GapOptions::default(), options, self.materials);
                (ModelSpec::Exact(e), Some(patches))
            }
            (spec, _) => (spec.clone(), None),
        };
        // checked against its keys when read
        let model = spec.build().map_err(|e| anyhow!("[curving.{}]: {e}", c.model.name()))?;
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
            patches,
        })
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
        patches: match &prepared.patches {
            Some(p) => PatchSource::Profiles(p),
            None => PatchSource::Hertz,
        },
    };
    let ops = case.operating_points();
    let results = wheelrail_curving::sweep(&problem, &ops, tick);
    ops.into_iter().zip(results).collect()
}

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
    let cut: Vec<&PointOut> = points
        .iter()
        .filter(|p| p.converged && p.contacts.iter().any(|c| c.cut_contact))
        .collect();
    if let Some(first) = cut.first() {
        eprintln!(
            "warning: {}: at {} point(s) (the first at R = {} m) a contact patch reaches the cut toward the next contact region of its wheel: the two regions would join into one conformal patch, which one plane per region cuts off there (\"cut_contact\": true in the JSON; docs/curving.md §11)",
            file.path.display(),
            cut.len(),
            first.radius.map(|r| format!("{r:.3}")).unwrap_or_else(|| "inf".into()),
        );
    }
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

/// The exit-status rule of a run: more than half of its points failed
/// (README, docs/case-files.md). Then `curve` exits 1, its output written.
pub fn more_than_half_failed(failed: usize, points: usize) -> bool {
    2 * failed > points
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
