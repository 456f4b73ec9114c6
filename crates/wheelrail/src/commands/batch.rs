//! `wheelrail batch STUDY.toml`: a curving study over the product of wheel
//! profiles, rail profiles and case keys (`wheelrail_case::batch`), in
//! parallel, resumable, shardable; `wheelrail batch merge DIR... --out DIR`
//! joins shards.
//!
//! Outputs (docs/batch.md): `batch.csv` and `batch.parquet`, one row per
//! operating point with the inputs that made it (failed points and failed
//! jobs kept, with their reason), and `batch.json` (the study, the
//! columns and their kinds, the counts, the warnings by job, the shard).
//!
//! The groups of jobs (one per profile pair and geometry) run in parallel
//! (rayon); each group's jobs in order on one thread, sharing its contact
//! table. Each finished group is appended to the journal `<DIR>.journal`
//! (one JSON line per job after a header with the study's fingerprint); a
//! rerun of the same study and shard reads it and runs only the jobs it
//! lacks; the journal is removed once the outputs are written.
//! `--shard K/N` runs the groups g with g mod N = K − 1 (so a pair's table
//! is still built once); merging all N shards gives the files an unsharded
//! run writes, byte for byte (their rows are ordered by job and point, and
//! the JSON holds no timing).

use crate::columnar::{read_csv, Table};
use crate::output::{say, Outputs};
use anyhow::{anyhow, bail, Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, BTreeSet};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::Instant;
use wheelrail_case::batch::{Batch, Job, JobRows};
use wheelrail_case::curve::output::ColumnKind;

/// The environment variable that stops a batch after this many groups are
/// journaled, as a kill would (exit status 3; for the resume tests,
/// docs/errors.md).
pub const STOP_AFTER_GROUPS: &str = "WHEELRAIL_BATCH_STOP_AFTER";

/// One shard of N: `K/N`, 1 ≤ K ≤ N.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    pub k: usize,
    pub n: usize,
}

/// Parses `--shard K/N`.
pub fn parse_shard(s: &str) -> Result<Shard, String> {
    let (k, n) = s
        .split_once('/')
        .ok_or_else(|| format!("expected K/N (e.g. 2/8), got \"{s}\""))?;
    let k: usize = k
        .trim()
        .parse()
        .map_err(|_| format!("K in \"{s}\" is not a whole number"))?;
    let n: usize = n
        .trim()
        .parse()
        .map_err(|_| format!("N in \"{s}\" is not a whole number"))?;
    if n == 0 || k == 0 || k > n {
        return Err(format!("expected 1 ≤ K ≤ N, got {k}/{n}"));
    }
    Ok(Shard { k, n })
}

/// A column as `batch.json` lists it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ColumnOut {
    pub name: String,
    pub kind: ColumnKind,
}

/// A warning of a job.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WarningOut {
    pub job: usize,
    pub message: String,
}

/// `batch.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    pub title: Option<String>,
    pub study: String,
    /// FNV-1a of the study file's text: shards of one study carry the same
    pub fingerprint: String,
    /// jobs of the whole study, and the labels of its profiles
    pub jobs: usize,
    pub wheels: Vec<String>,
    pub rails: Vec<String>,
    pub varied: Vec<String>,
    /// rows in this output, points that did not converge, jobs that failed as a whole
    pub rows: usize,
    pub points_not_converged: usize,
    pub jobs_failed: usize,
    pub columns: Vec<ColumnOut>,
    pub warnings: Vec<WarningOut>,
    /// this output's shard; null for a whole study (or a merge of all shards)
    pub shard: Option<Shard>,
    /// the jobs in this output
    pub jobs_here: usize,
}

fn fingerprint(text: &str) -> String {
    format!("{:016x}", crate::output::fnv1a(text))
}

/// The header line of a journal.
fn journal_header(print: &str, shard: Option<Shard>) -> String {
    let shard = shard.map_or_else(|| "all".to_string(), |s| format!("{}/{}", s.k, s.n));
    format!("wheelrail-batch-journal 1 {print} {shard}")
}

/// The jobs a journal holds (a line cut off by a kill is dropped and its
/// job runs again); none when it belongs to another study or shard.
fn read_journal(path: &Path, header: &str) -> Result<BTreeMap<usize, JobRows>> {
    let Ok(text) = std::fs::read_to_string(path) else {
        return Ok(BTreeMap::new());
    };
    let mut lines = text.lines();
    if lines.next() != Some(header) {
        eprintln!(
            "warning: {} belongs to another study or shard; starting afresh",
            path.display()
        );
        std::fs::remove_file(path).with_context(|| format!("cannot replace {}", path.display()))?;
        return Ok(BTreeMap::new());
    }
    Ok(lines
        .filter_map(|l| serde_json::from_str::<JobRows>(l).ok())
        .map(|j| (j.job, j))
        .collect())
}

/// The bar of the points (a terminal only; indicatif draws nothing when
/// stderr is not one).
fn progress_bar(points: u64) -> ProgressBar {
    ProgressBar::new(points)
        .with_style(ProgressStyle::with_template("{bar:40} {pos}/{len} points, {eta} left").expect("static template"))
}

/// The points of a job's sweep, for the bar (1 for a single point; the
/// validation's warnings are the job's own, told when it runs).
fn job_points(batch: &Batch, job: &Job) -> u64 {
    wheelrail_case::warn::collect(|| {
        wheelrail_case::case::CaseFile::from_text(&job.case, &batch.job_name(job))
            .ok()
            .and_then(|f| wheelrail_case::curve::load_case(&f).ok())
            .map_or(1, |c| c.operating_points().len() as u64)
    })
    .0
}

/// `wheelrail batch STUDY.toml [--shard K/N] [--out DIR] [--json]`.
pub fn run(path: &Path, shard: Option<Shard>, out: Option<PathBuf>, json: bool) -> Result<()> {
    let started = Instant::now();
    let text = std::fs::read_to_string(path).with_context(|| format!("cannot read study file {}", path.display()))?;
    let batch = Batch::from_text(&text, path)?;
    let print = fingerprint(&text);
    let dir = crate::args::CommonArgs { json, out }.out_dir(&path.to_string_lossy());
    let journal_path = crate::output::journal_path(&dir);
    let header = journal_header(&print, shard);
    let all_jobs = batch.jobs();
    // the groups of this shard, each its jobs in order
    let groups: Vec<Vec<&Job>> = batch
        .groups(&all_jobs)
        .into_iter()
        .enumerate()
        .filter(|(g, _)| shard.is_none_or(|s| g % s.n == s.k - 1))
        .map(|(_, jobs)| jobs)
        .collect();
    let mut done = read_journal(&journal_path, &header)?;
    let todo: Vec<&Vec<&Job>> = groups
        .iter()
        .filter(|g| g.iter().any(|j| !done.contains_key(&j.index)))
        .collect();
    let resumed = done.len();
    if resumed > 0 {
        eprintln!("resuming: {resumed} job(s) read from {}", journal_path.display());
    }
    if let Some(parent) = journal_path.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent).with_context(|| format!("cannot create folder {}", parent.display()))?;
    }
    let fresh = !journal_path.exists();
    let mut file = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(&journal_path)
        .with_context(|| format!("cannot write the journal {}", journal_path.display()))?;
    if fresh {
        writeln!(file, "{header}").with_context(|| format!("cannot write the journal {}", journal_path.display()))?;
    }
    let journal = Mutex::new(file);
    let stop_after: Option<usize> = std::env::var(STOP_AFTER_GROUPS).ok().and_then(|v| v.parse().ok());
    let finished_groups = Mutex::new(0usize);
    let points: u64 = todo.iter().flat_map(|g| g.iter()).map(|j| job_points(&batch, j)).sum();
    let bar = progress_bar(points);
    let tick = || bar.inc(1);
    let ran: Vec<Result<Vec<JobRows>>> = todo
        .par_iter()
        .map(|group| {
            let jobs: Vec<&Job> = group.iter().copied().filter(|j| !done.contains_key(&j.index)).collect();
            let rows = batch.run_group(&jobs, &tick);
            let mut lines = String::new();
            for r in &rows {
                lines.push_str(&serde_json::to_string(r)?);
                lines.push('\n');
            }
            {
                let mut f = journal.lock().unwrap_or_else(|p| p.into_inner());
                f.write_all(lines.as_bytes())
                    .and_then(|()| f.flush())
                    .with_context(|| format!("cannot write the journal {}", journal_path.display()))?;
            }
            let mut n = finished_groups.lock().unwrap_or_else(|p| p.into_inner());
            *n += 1;
            if stop_after.is_some_and(|s| *n >= s) {
                bar.finish_and_clear();
                eprintln!("stopped after {} group(s) ({STOP_AFTER_GROUPS})", *n);
                std::process::exit(3);
            }
            Ok(rows)
        })
        .collect();
    bar.finish_and_clear();
    let ran_jobs: usize = ran.iter().map(|r| r.as_ref().map_or(0, Vec::len)).sum();
    for r in ran {
        for j in r? {
            done.insert(j.job, j);
        }
    }
    let here: BTreeSet<usize> = groups.iter().flatten().map(|j| j.index).collect();
    let jobs: Vec<&JobRows> = done.values().filter(|j| here.contains(&j.job)).collect();
    let summary = summarise(&batch, &print, shard, &jobs);
    let rows: Vec<Vec<String>> = jobs.iter().flat_map(|j| j.rows.iter().cloned()).collect();
    let files = outputs(&batch.columns(), &rows, &summary)?;
    let written = files.write(&dir)?;
    let _ = std::fs::remove_file(&journal_path);
    let elapsed = started.elapsed().as_secs_f64();
    report(&summary, json, elapsed, ran_jobs, resumed)?;
    written.tell(json);
    Ok(())
}

fn summarise(batch: &Batch, print: &str, shard: Option<Shard>, jobs: &[&JobRows]) -> Summary {
    let columns = batch.columns();
    let col = |name: &str| columns.iter().position(|c| c.0 == name).expect("a curve column");
    let converged = col("converged");
    let mut summary = Summary {
        title: batch.title.clone(),
        study: batch.study.name().to_string(),
        fingerprint: print.to_string(),
        jobs: batch.job_count(),
        wheels: batch.wheels.iter().map(|e| e.label.clone()).collect(),
        rails: batch.rails.iter().map(|e| e.label.clone()).collect(),
        varied: batch.vary.iter().map(|v| v.0.clone()).collect(),
        rows: jobs.iter().map(|j| j.rows.len()).sum(),
        points_not_converged: 0,
        jobs_failed: 0,
        columns: columns
            .iter()
            .map(|(name, kind)| ColumnOut {
                name: name.clone(),
                kind: *kind,
            })
            .collect(),
        warnings: Vec::new(),
        shard,
        jobs_here: jobs.len(),
    };
    for j in jobs {
        if batch.job_failed(j) {
            summary.jobs_failed += 1;
        } else {
            summary.points_not_converged += j.rows.iter().filter(|r| r[converged] != "true").count();
        }
        summary.warnings.extend(j.warnings.iter().map(|m| WarningOut {
            job: j.job,
            message: m.clone(),
        }));
    }
    summary
}

/// The three files of a batch output.
fn outputs(columns: &[(String, ColumnKind)], rows: &[Vec<String>], summary: &Summary) -> Result<Outputs> {
    let table = Table { columns, rows };
    crate::output::check_finite("the batch summary", summary)?;
    let mut files = Outputs::default();
    files.add("batch.csv", table.csv()?);
    files.add("batch.parquet", table.parquet()?);
    files.add("batch.json", serde_json::to_string_pretty(summary)? + "\n");
    Ok(files)
}

fn report(s: &Summary, json: bool, elapsed: f64, ran: usize, resumed: usize) -> Result<()> {
    if json {
        say(serde_json::to_string_pretty(s)?);
        return Ok(());
    }
    if let Some(t) = &s.title {
        say(t);
    }
    let shard = s
        .shard
        .map_or_else(String::new, |sh| format!(" (shard {}/{})", sh.k, sh.n));
    say(format!(
        "{} job(s) of {}{shard}: {} wheel(s) × {} rail(s){}; {} row(s), {} point(s) not converged, {} job(s) failed",
        s.jobs_here,
        s.jobs,
        s.wheels.len(),
        s.rails.len(),
        if s.varied.is_empty() {
            String::new()
        } else {
            format!(" × {}", s.varied.join(" × "))
        },
        s.rows,
        s.points_not_converged,
        s.jobs_failed
    ));
    let per_point = if s.rows > 0 { elapsed / s.rows as f64 } else { 0.0 };
    say(format!(
        "{ran} job(s) run, {resumed} read from the journal, in {elapsed:.2} s ({:.2} ms per row)",
        per_point * 1e3
    ));
    if !s.warnings.is_empty() {
        say(format!("{} warning(s), listed in batch.json", s.warnings.len()));
    }
    Ok(())
}

/// `wheelrail batch merge DIR... --out DIR`: the shards of one study joined
/// into the files an unsharded run writes.
pub fn merge(dirs: &[PathBuf], out: &Path, json: bool) -> Result<()> {
    if dirs.is_empty() {
        bail!("name the shards' output folders to merge");
    }
    let mut parts: Vec<(PathBuf, Summary, Vec<Vec<String>>)> = Vec::new();
    for d in dirs {
        let name = d.join("batch.json");
        let text = std::fs::read_to_string(&name).with_context(|| format!("cannot read {}", name.display()))?;
        let s: Summary = serde_json::from_str(&text).map_err(|e| anyhow!("{}: {e}", name.display()))?;
        let csv_name = d.join("batch.csv");
        let csv = std::fs::read_to_string(&csv_name).with_context(|| format!("cannot read {}", csv_name.display()))?;
        let columns: Vec<(String, ColumnKind)> = s.columns.iter().map(|c| (c.name.clone(), c.kind)).collect();
        let rows = read_csv(&csv, &columns, &csv_name.display().to_string())?;
        parts.push((d.clone(), s, rows));
    }
    let first = &parts[0].1;
    let Some(n) = first.shard.map(|s| s.n) else {
        bail!("{}: not a shard (batch.json has no shard)", parts[0].0.display());
    };
    let mut seen = BTreeMap::new();
    for (d, s, _) in &parts {
        if s.fingerprint != first.fingerprint || s.columns != first.columns {
            bail!(
                "{}: a shard of another study (fingerprint {} against {} of {})",
                d.display(),
                s.fingerprint,
                first.fingerprint,
                parts[0].0.display()
            );
        }
        match s.shard {
            Some(sh) if sh.n == n => {
                if let Some(other) = seen.insert(sh.k, d.clone()) {
                    bail!("{} and {} are both shard {}/{n}", other.display(), d.display(), sh.k);
                }
            }
            _ => bail!("{}: not one of the {n} shards of {}", d.display(), parts[0].0.display()),
        }
    }
    let missing: Vec<String> = (1..=n)
        .filter(|k| !seen.contains_key(k))
        .map(|k| format!("{k}/{n}"))
        .collect();
    if !missing.is_empty() {
        bail!("shard(s) {} missing: give all {n} shards' folders", missing.join(", "));
    }
    let columns: Vec<(String, ColumnKind)> = first.columns.iter().map(|c| (c.name.clone(), c.kind)).collect();
    // every row, by job and point
    let key = |r: &Vec<String>| -> (usize, usize) { (r[0].parse().unwrap_or(usize::MAX), r[1].parse().unwrap_or(0)) };
    let mut rows: Vec<Vec<String>> = parts.iter().flat_map(|p| p.2.iter().cloned()).collect();
    rows.sort_by_key(|r| key(r));
    let mut summary = first.clone();
    summary.shard = None;
    summary.rows = rows.len();
    summary.jobs_here = parts.iter().map(|p| p.1.jobs_here).sum();
    summary.points_not_converged = parts.iter().map(|p| p.1.points_not_converged).sum();
    summary.jobs_failed = parts.iter().map(|p| p.1.jobs_failed).sum();
    summary.warnings = parts.iter().flat_map(|p| p.1.warnings.iter().cloned()).collect();
    summary.warnings.sort_by_key(|w| w.job);
    if summary.jobs_here != summary.jobs {
        bail!(
            "the shards hold {} of the study's {} jobs: a shard is incomplete (rerun it)",
            summary.jobs_here,
            summary.jobs
        );
    }
    let written = outputs(&columns, &rows, &summary)?.write(out)?;
    if json {
        say(serde_json::to_string_pretty(&summary)?);
    } else {
        say(format!(
            "merged {n} shards: {} jobs, {} rows",
            summary.jobs, summary.rows
        ));
    }
    written.tell(json);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_parse_and_bad_ones_say_why() {
        assert_eq!(parse_shard("2/8"), Ok(Shard { k: 2, n: 8 }));
        assert_eq!(parse_shard(" 1 / 1 "), Ok(Shard { k: 1, n: 1 }));
        for bad in ["0/3", "4/3", "3", "a/3", "1/0", "1/b"] {
            assert!(parse_shard(bad).is_err(), "{bad}");
        }
    }
}
