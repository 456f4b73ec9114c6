//! `wheelrail creep CASE.toml`: creep forces of one contact patch from one or
//! several creep-force models, at one creepage or along a sweep of ξ, η or φ.
//!
//! Outputs (docs/case-files.md, `[creep]`): `creep.csv` (one row per model
//! and point), `creep.svg` (normalised force against normalised creepage:
//! the thesis' Figure 7 for our models), `creep_components.svg` (Fx, Fy, Mz)
//! and, when FASTSIM is among the
//! models, `traction_map.svg` / `traction_map.csv` (its traction field with
//! the adhesion region outlined). `--json` prints an array with one object
//! per evaluation. `exact` (Kalker's exact theory, boundary elements) is
//! evaluated only when listed: [`MAX_WORK`] counts an element as some 500
//! FASTSIM cells ([`exact_work`]). The study is the library's
//! (`wheelrail_case::creep`); this file writes its files and text.

pub use wheelrail_case::creep::*;

use crate::case::CaseFile;
use crate::output::{format_number, say, Outputs};
use crate::plot::{panel_svg, stacked_svg, traction_map_svg, Panel, Series};
use crate::CommonArgs;
use anyhow::{anyhow, Result};
use indicatif::{ProgressBar, ProgressStyle};
use std::path::Path;
use wheelrail_contact::creep::{Creepage, TractionField};

/// The CSV of the evaluations (empty cells where Mz is unavailable).
pub fn evaluations_csv(evals: &[Evaluation], case: &CreepCase) -> Result<String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record([
        "model",
        "xi",
        "eta",
        "phi_per_m",
        "fx_n",
        "fy_n",
        "mz_nm",
        "mu_n_n",
        "f_over_mu_n",
        "normalised_creepage",
    ])?;
    for e in evals {
        let nc = case.normalised_creepage(Creepage::new(e.xi, e.eta, e.phi));
        w.write_record([
            e.model.clone(),
            format_number(e.xi),
            format_number(e.eta),
            format_number(e.phi),
            format_number(e.fx),
            format_number(e.fy),
            e.mz.map(format_number).unwrap_or_default(),
            format_number(e.mu_n),
            format_number(e.fx.hypot(e.fy) / e.mu_n),
            format_number(nc),
        ])?;
    }
    Ok(String::from_utf8(w.into_inner().map_err(|e| anyhow!("{e}"))?)?)
}

/// The force component that opposes the swept creepage: Fx for ξ, Fy for η and φ.
fn opposing(e: &Evaluation, swept: Swept) -> f64 {
    match swept {
        Swept::Xi => -e.fx,
        Swept::Eta | Swept::Phi => -e.fy,
    }
}

/// The saturation plot: −F/(μN) of the component the swept creepage drives,
/// against the normalised creepage, one line per model (Moas 1987 Figure 7).
pub fn saturation_panel(evals: &[Evaluation], case: &CreepCase, title: &str) -> Panel {
    let swept = case.sweep.map(|s| s.swept).unwrap_or(Swept::Xi);
    let component = match swept {
        Swept::Xi => "−Fx/(μN)",
        Swept::Eta | Swept::Phi => "−Fy/(μN)",
    };
    let series = case
        .models
        .iter()
        .map(|m| {
            let pts = evals
                .iter()
                .filter(|e| e.model == m.name())
                .map(|e| {
                    (
                        case.normalised_creepage(Creepage::new(e.xi, e.eta, e.phi)),
                        opposing(e, swept) / e.mu_n,
                    )
                })
                .collect();
            Series::line(m.name(), pts)
        })
        .collect();
    Panel {
        title: title.to_string(),
        x_label: match swept {
            Swept::Xi => "normalised creepage c²G·C11·ξ/(μN)".into(),
            Swept::Eta => "normalised creepage c²G·C22·η/(μN)".into(),
            Swept::Phi => "normalised spin creepage c³G·C23·φ/(μN)".into(),
        },
        y_label: component.into(),
        series,
    }
}

/// All three results against the normalised creepage, one panel each:
/// Fx/(μN), Fy/(μN) and Mz/(μN c) on the wheel, c = √(ab); models without
/// Mz are left out of its panel.
pub fn components_panels(evals: &[Evaluation], case: &CreepCase) -> Vec<Panel> {
    let c = case.patch.c();
    let x_label = saturation_panel(&[], case, "").x_label;
    let panel = |title: &str, y_label: &str, value: &dyn Fn(&Evaluation) -> Option<f64>| Panel {
        title: title.into(),
        x_label: x_label.clone(),
        y_label: y_label.into(),
        series: case
            .models
            .iter()
            // every model keeps its series (and so its colour); one without
            // values draws nothing and has no legend entry
            .map(|m| {
                let mut pts: Vec<(f64, f64)> = evals
                    .iter()
                    .filter(|e| e.model == m.name())
                    .map(|e| {
                        // normalised values below 1e-12 are rounding noise of a zero
                        let v = value(e).map(|v| if v.abs() < 1e-12 { 0.0 } else { v });
                        (
                            case.normalised_creepage(Creepage::new(e.xi, e.eta, e.phi)),
                            v.unwrap_or(f64::NAN),
                        )
                    })
                    .collect();
                // a lone value (linear Mz at φ = 0 only) is no curve: no line, no legend entry
                if pts.iter().filter(|p| p.1.is_finite()).count() < 2 {
                    pts.iter_mut().for_each(|p| p.1 = f64::NAN);
                }
                Series::line(m.name(), pts)
            })
            .collect(),
    };
    vec![
        panel("longitudinal force on the wheel", "Fx/(μN)", &|e| Some(e.fx / e.mu_n)),
        panel("lateral force on the wheel", "Fy/(μN)", &|e| Some(e.fy / e.mu_n)),
        panel("spin moment on the wheel (models that give one)", "Mz/(μN·c)", &|e| {
            e.mz.map(|m| m / (e.mu_n * c))
        }),
    ]
}

/// The traction field as CSV, one row per cell.
pub fn traction_csv(field: &TractionField) -> Result<String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(["x_m", "y_m", "dx_m", "dy_m", "pressure_pa", "tx_pa", "ty_pa", "state"])?;
    for s in &field.strips {
        for c in &s.cells {
            w.write_record([
                format_number(c.x),
                format_number(s.y),
                format_number(s.dx),
                format_number(s.dy),
                format_number(c.pressure),
                format_number(c.tx),
                format_number(c.ty),
                format!("{:?}", c.state).to_lowercase(),
            ])?;
        }
    }
    Ok(String::from_utf8(w.into_inner().map_err(|e| anyhow!("{e}"))?)?)
}

/// All output files of a case, computed before anything is written.
pub fn outputs(case: &CreepCase, evals: &[Evaluation]) -> Result<Outputs> {
    let mut files = Outputs::default();
    files.add("creep.csv", evaluations_csv(evals, case)?);
    if case.sweep.is_some() {
        let title = format!(
            "{}: N = {:.4} kN, a = {:.3} mm, b = {:.3} mm",
            case.title
                .as_deref()
                .unwrap_or(&format!("creep forces, μ = {}", case.friction)),
            case.patch.normal_load / 1e3,
            case.patch.a * 1e3,
            case.patch.b * 1e3
        );
        files.add(
            "creep.svg",
            panel_svg(&saturation_panel(evals, case, &title), 900, 600)?,
        );
        files.add(
            "creep_components.svg",
            stacked_svg(&title, &components_panels(evals, case), 900, 360)?,
        );
    }
    if let Some(field) = case.traction_map()? {
        let c = case.map_creepage;
        let title = format!(
            "FASTSIM {}×{}: ξ = {}, η = {}, φ = {} 1/m, μ = {}",
            case.fastsim.grid.nx, case.fastsim.grid.ny, c.xi, c.eta, c.phi, case.friction
        );
        files.add(
            "traction_map.svg",
            traction_map_svg(&field, case.patch.a, case.patch.b, &title)?,
        );
        files.add("traction_map.csv", traction_csv(&field)?);
    }
    Ok(files)
}

pub fn run(path: &Path, common: &CommonArgs) -> Result<()> {
    let file = CaseFile::load(path)?;
    let case = load_case(&file)?;
    // a progress bar (on a terminal only) when the run takes more than about a second
    let n_evals = (case.models.len() * case.creepages().len()) as u64;
    let bar = if case.work() > 20_000_000 {
        ProgressBar::new(n_evals).with_style(
            ProgressStyle::with_template("{bar:40} {pos}/{len} evaluations, {eta} left").expect("static template"),
        )
    } else {
        ProgressBar::hidden()
    };
    let evals = evaluate_checked(&file, &case, || bar.inc(1))?;
    bar.finish_and_clear();
    let files = outputs(&case, &evals)?;
    let dir = common.out_dir(&path.to_string_lossy());
    let written = files.write(&dir)?;
    if common.json {
        say(serde_json::to_string_pretty(&evals)?);
        written.tell(true);
        return Ok(());
    }
    let p = &case.patch;
    if let Some(t) = &case.title {
        say(t);
    }
    say(format!(
        "patch ({}): a = {:.4} mm, b = {:.4} mm, N = {:.1} N, G = {:.4e} Pa, ν = {}; μ = {}, μN = {:.1} N",
        case.patch_source,
        p.a * 1e3,
        p.b * 1e3,
        p.normal_load,
        p.shear_modulus,
        p.poisson_ratio,
        case.friction,
        case.friction * p.normal_load
    ));
    say(format!(
        "Kalker: C11 = {:.4}, C22 = {:.4}, C23 = {:.4}, C33 = {}",
        p.kalker.c11,
        p.kalker.c22,
        p.kalker.c23,
        p.kalker
            .c33
            .map(|v| format!("{v:.4}"))
            .unwrap_or_else(|| "unknown".into())
    ));
    let n = case.creepages().len();
    let shown: Vec<usize> = if n <= 3 {
        (0..n).collect()
    } else {
        vec![0, n / 2, n - 1]
    };
    say(format!(
        "{:<10} {:>12} {:>12} {:>12} {:>14} {:>14} {:>14} {:>8}",
        "model", "xi", "eta", "phi [1/m]", "Fx [N]", "Fy [N]", "Mz [N m]", "|F|/μN"
    ));
    for (k, m) in case.models.iter().enumerate() {
        for &i in &shown {
            let e = &evals[k * n + i];
            say(format!(
                "{:<10} {:>12.5e} {:>12.5e} {:>12.5e} {:>14.6e} {:>14.6e} {:>14} {:>8.4}",
                m.name(),
                e.xi,
                e.eta,
                e.phi,
                e.fx,
                e.fy,
                e.mz.map(|v| format!("{v:.6e}")).unwrap_or_else(|| "—".into()),
                e.fx.hypot(e.fy) / e.mu_n
            ));
        }
    }
    if n > 3 {
        say(format!(
            "({n} points per model; first, middle and last shown; all in creep.csv)"
        ));
    }
    written.tell(false);
    Ok(())
}
