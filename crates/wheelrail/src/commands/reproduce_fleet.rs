//! `wheelrail reproduce`, beyond the thesis: the fleet study
//! (`examples/fleet_study.toml`, docs/batch.md) through the batch library:
//! every wheel profile of `data/profiles` against both rails, a radius
//! sweep per pair; the flange-contact radius and the outer wheel's L/V per
//! profile pair.

use crate::output::Outputs;
use crate::plot::{stacked_svg, Panel, Series};
use crate::report::Report;
use anyhow::{Context, Result};
use rayon::prelude::*;
use std::path::PathBuf;
use std::time::Instant;
use wheelrail_case::batch::{Batch, JobRows};

const STUDY: &str = include_str!("../../../../examples/fleet_study.toml");
const NAME: &str = "fleet_study.toml";

/// The study's rows and how long it took.
pub struct FleetRun {
    pub batch: Batch,
    pub jobs: Vec<JobRows>,
    /// wall-clock seconds of the whole study (contact tables included)
    pub seconds: f64,
}

/// Runs the study as `wheelrail batch` does: the groups in parallel.
pub fn compute() -> Result<FleetRun> {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples")
        .join(NAME);
    let batch = Batch::from_text(STUDY, &path).with_context(|| format!("examples/{NAME}"))?;
    let started = Instant::now();
    let all = batch.jobs();
    let groups = batch.groups(&all);
    let mut jobs: Vec<JobRows> = groups.par_iter().flat_map(|g| batch.run_group(g, &|| {})).collect();
    jobs.sort_by_key(|j| j.job);
    Ok(FleetRun {
        seconds: started.elapsed().as_secs_f64(),
        batch,
        jobs,
    })
}

/// The file name of a profile label.
fn short(label: &str) -> &str {
    label.rsplit('/').next().unwrap_or(label)
}

/// The report section.
pub fn section(run: &FleetRun, report: &mut Report, files: &mut Outputs) -> Result<()> {
    let b = &run.batch;
    let columns = b.columns();
    let col = |name: &str| columns.iter().position(|c| c.0 == name).expect("a batch column");
    let (radius, converged, lv, reason) = (col("radius_m"), col("converged"), col("left_l_over_v"), col("reason"));
    let kinds = [col("left1_kind"), col("left2_kind")];
    let rows_total: usize = run.jobs.iter().map(|j| j.rows.len()).sum();
    report.heading("Beyond the thesis: a fleet study (wheelrail batch)");
    report.para(&format!(
        "The study file examples/fleet_study.toml runs one curving case over {} wheel profiles × {} rail profiles: the measured MiniProf wheels of data/profiles (the averaged wheel avg_wheel.whl, car 7216's Car7216_0001r.whl) and the design S1002, on the design UIC60 and the averaged measured high rail avg_HR.BAN; for each pair a free wheelset (axle load 137.8 kN, μ = 0.3, 20 m/s, no cant, heuristic creep law) through 20 radii from 3000 m to 150 m, right-hand curves (the left wheel is the outer one). The same rows as `wheelrail batch examples/fleet_study.toml` (docs/batch.md): {} jobs, {rows_total} rows, {:.1} s on this machine's 2 cores ({:.1} ms per row, each pair's contact table included).",
        b.wheels.len(),
        b.rails.len(),
        run.jobs.len(),
        run.seconds,
        run.seconds / rows_total.max(1) as f64 * 1e3,
    ));
    let mut series = Vec::new();
    let mut table = Vec::new();
    let all = b.jobs();
    for j in &run.jobs {
        let job = &all[j.job];
        let pair = format!(
            "{} on {}",
            short(&b.wheels[job.wheel].label),
            short(&b.rails[job.rail].label)
        );
        let ok: Vec<&Vec<String>> = j.rows.iter().filter(|r| r[converged] == "true").collect();
        let value = |r: &Vec<String>, c: usize| r[c].parse::<f64>().ok();
        let points: Vec<(f64, f64)> = ok
            .iter()
            .filter_map(|r| Some((1e3 / value(r, radius)?, value(r, lv)?)))
            .collect();
        // the largest radius at which the outer wheel has a flange contact
        let flange_radius = ok
            .iter()
            .filter(|r| kinds.iter().any(|&k| r[k] == "flange"))
            .filter_map(|r| value(r, radius))
            .fold(None, |m: Option<f64>, r| Some(m.map_or(r, |m| m.max(r))));
        let lv_max = points
            .iter()
            .map(|p| p.1)
            .fold(None, |m: Option<f64>, v| Some(m.map_or(v, |m| m.max(v))));
        let failed_job = b.job_failed(j);
        let why = if failed_job {
            // the job's name as the command line would print it for the shipped file
            let r = j.rows[0][reason].replace(&b.path.display().to_string(), &format!("examples/{NAME}"));
            let cut: String = r.chars().take(160).collect();
            format!("failed: {cut}{}", if r.chars().count() > 160 { "…" } else { "" })
        } else if ok.len() < j.rows.len() {
            format!(
                "{} point(s) outside the model's validity or not converged",
                j.rows.len() - ok.len()
            )
        } else {
            String::new()
        };
        table.push(vec![
            pair.clone(),
            if failed_job {
                "none (the job failed)".into()
            } else {
                format!("{} of {}", ok.len(), j.rows.len())
            },
            flange_radius.map_or_else(|| "—".into(), |r| format!("{r:.0}")),
            lv_max.map_or_else(|| "—".into(), |v| format!("{v:.3}")),
            why,
        ]);
        if !points.is_empty() {
            series.push(Series::line(&pair, points));
        }
    }
    report.table(
        &[
            "profile pair",
            "points converged",
            "flange contact from R [m]",
            "largest outer L/V",
            "note",
        ],
        &table,
    );
    if !series.is_empty() {
        let panel = Panel {
            title: "outer (left) wheel's L/V against curvature, per profile pair".into(),
            x_label: "curvature 1000/R [1/km]".into(),
            y_label: "L/V [-]".into(),
            series,
        };
        let file = "fleet_lv.svg";
        files.add(
            file,
            stacked_svg("Fleet study: L/V of the outer wheel", &[panel], 900, 420)?,
        );
        report.figure(file, "The outer wheel's L/V (lateral over vertical force of its contacts) against the curvature for each profile pair of the fleet study with converged points, heuristic creep law. The table's \"flange contact from R\" is the largest radius at which the outer wheel has a contact classed as flange (contact angle above 45°).");
    }
    let failed = table.iter().filter(|r| r[4].starts_with("failed")).count();
    let converged_points: usize = run
        .jobs
        .iter()
        .map(|j| j.rows.iter().filter(|r| r[converged] == "true").count())
        .sum();
    report.shows(&format!(
        "one study file runs a fleet of profile pairs through the same solver, each pair's contact table built once: {} of {} pairs run, {converged_points} of {rows_total} points converge, and the rest are kept in the output with their reason rather than dropped.",
        table.len() - failed,
        table.len(),
    ));
    let table_file = crate::columnar::Table {
        columns: &columns,
        rows: &run.jobs.iter().flat_map(|j| j.rows.iter().cloned()).collect::<Vec<_>>(),
    };
    files.add("fleet_batch.csv", table_file.csv()?);
    Ok(())
}
