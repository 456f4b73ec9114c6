//! `wheelrail table build CASE.toml`: tabulate a creep model (default the
//! exact theory) for the `table` creep model; `wheelrail table show FILE`:
//! what a table holds and how accurate it was measured to be.
//!
//! The build is resumable: every evaluated point is appended to a journal
//! beside the output folder (`<out>.journal`) as it is finished; a rerun of
//! the same case reads it and evaluates only what is missing (a journal of
//! another case or model is refused by its fingerprint and started
//! afresh). The journal is removed when the table is written.

use crate::case::CaseFile;
use crate::models::{RawModels, Use};
use crate::output::{csv_string, say, Outputs};
use crate::plot::{heat_map_svg, HeatMap};
use anyhow::{anyhow, bail, Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use std::collections::HashMap;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
pub use wheelrail_case::table::{read_table, RawTable, RawTableFem};
use wheelrail_contact::creep::table::build::{
    build, error_map, validate, BuildError, BuildOptions, ErrorMap, ModelSource, OnPoint, PointSource, Progress, Query,
};

/// The error map's cells in a/b and s, and directions per cell.
const MAP_RATIO: usize = 16;
const MAP_S: usize = 12;
const MAP_DIRECTIONS: usize = 6;
use wheelrail_contact::creep::table::{format, CreepTable};
use wheelrail_contact::creep::{ModelKind, ModelSpec};
use wheelrail_core::fmt::Sig;
use wheelrail_fem::creep::{FeCreep, FeSource};
use wheelrail_fem::mesh::Size;

/// The tabulated model: one of the registry's, or the finite elements.
enum Source {
    Spec(ModelSpec),
    Fem(FeCreep),
}

impl Source {
    fn name(&self) -> &'static str {
        match self {
            Source::Spec(s) => s.name(),
            Source::Fem(_) => "fem",
        }
    }

    /// The builder's point source of the model.
    fn points(&self) -> Box<dyn PointSource + '_> {
        match self {
            Source::Spec(spec) => Box::new(ModelSource { spec: spec.clone() }),
            Source::Fem(model) => Box::new(FeSource { model: model.clone() }),
        }
    }
}

/// `[table.fem]` as the FE creep model.
fn fem_model(case: &CaseFile, raw: Option<&RawTableFem>) -> Result<FeCreep> {
    let d = RawTableFem::default();
    let r = raw.unwrap_or(&d);
    let cells = r.cells.unwrap_or(12);
    if !(6..=40).contains(&cells) {
        bail!(
            "{}: 6 … 40 cells are expected (12: 100 k DOF, 8 s per ellipse), got {cells}",
            case.at("table.fem", "cells")
        );
    }
    let mut m = FeCreep::new(cells);
    for (key, value, target) in [
        ("half_length_in_a", r.half_length_in_a, &mut m.mesh.half_length),
        ("half_width_in_b", r.half_width_in_b, &mut m.mesh.half_width),
        ("depth_in_semi_axes", r.depth_in_semi_axes, &mut m.mesh.depth),
    ] {
        if let Some(v) = value {
            if !(v.is_finite() && v >= 1.0) {
                bail!(
                    "{}: a multiple ≥ 1 is expected, got {}",
                    case.at("table.fem", key),
                    Sig(v)
                );
            }
            *target = Size::TimesSemiAxis(v);
        }
    }
    Ok(m)
}

/// The build's options and the model, validated.
pub struct TableCase {
    source: Source,
    options: BuildOptions,
    /// the model's options in words, for the provenance
    describe: String,
}

/// The builder's options of `[table]`.
fn options(case: &CaseFile, t: &RawTable) -> Result<BuildOptions> {
    let d = BuildOptions::default();
    let max = t.max_nodes.unwrap_or(d.max_nodes[0]);
    let options = BuildOptions {
        poisson: t.poisson.clone().unwrap_or(d.poisson),
        ratio_min: t.ratio_min.unwrap_or(d.ratio_min),
        ratio_max: t.ratio_max.unwrap_or(d.ratio_max),
        initial: t.initial_nodes.unwrap_or(d.initial),
        max_nodes: [max; 4],
        tolerance: t.tolerance.unwrap_or(d.tolerance),
        max_passes: t.max_passes.unwrap_or(d.max_passes),
        refine_per_pass: t.refine_per_pass.unwrap_or(d.refine_per_pass),
        max_evaluations: t.max_evaluations.unwrap_or(d.max_evaluations),
        samples: t.samples.unwrap_or(d.samples),
        validation: t.validation.unwrap_or(d.validation),
        seed: t.seed.unwrap_or(d.seed),
    };
    options.validate().map_err(|e| match e {
        BuildError::Option { name, .. } => {
            let key = match name {
                "initial" => "initial_nodes",
                other => other,
            };
            anyhow!("{}: {e}", case.at("table", key))
        }
        other => anyhow!("{}: {other}", case.at("table", "")),
    })?;
    Ok(options)
}

pub fn load_case(case: &CaseFile) -> Result<TableCase> {
    let Some(t) = case.raw.table.as_ref() else {
        bail!("{}: no [table] section (see docs/case-files.md)", case.path.display());
    };
    let name = t.model.as_deref().unwrap_or("exact");
    if t.fem.is_some() && name != "fem" {
        bail!("{}: [table.fem] is for model = \"fem\"", case.at("table", "model"));
    }
    if name == "fem" {
        let model = fem_model(case, t.fem.as_ref())?;
        let options = options(case, t)?;
        let size = |s: Size| match s {
            Size::TimesSemiAxis(v) => format!("{v}"),
            Size::Metres(v) => format!("{v} m"),
        };
        let describe = format!(
            "fem: the crossed finite-element bodies of each ellipse (wheel of revolution, R1 = 1/(2A) = {} m; rail extruded; both crowned R' = 1/B), {} x {} cells, margin {}, block {} a x {} b x {} max(a, b), {:?} elements, translated condensation, exact stick",
            wheelrail_fem::creep::TABLE_WHEEL_RADIUS,
            model.cells,
            model.cells,
            model.margin,
            size(model.mesh.half_length),
            size(model.mesh.half_width),
            size(model.mesh.depth),
            model.mesh.kind
        );
        return Ok(TableCase {
            source: Source::Fem(model),
            options,
            describe,
        });
    }
    let kind = ModelKind::from_name(name).ok_or_else(|| {
        anyhow!(
            "{}: unknown model {name:?}; expected one of {}, fem",
            case.at("table", "model"),
            ModelKind::names()
        )
    })?;
    match kind {
        ModelKind::Linear => bail!(
            "{}: the linear theory does not saturate, a table of it is the linear theory itself; tabulate exact, fastsim or heuristic",
            case.at("table", "model")
        ),
        ModelKind::Polach => bail!(
            "{}: Polach's method gives no spin moment Mz, which the table holds; tabulate exact, fastsim or heuristic",
            case.at("table", "model")
        ),
        ModelKind::Table => bail!("{}: a table of a table is the table itself", case.at("table", "model")),
        _ => {}
    }
    let raw = RawModels {
        fastsim: t.fastsim.as_ref(),
        polach: t.polach.as_ref(),
        exact: t.exact.as_ref(),
        table: None,
    };
    let mut spec = raw.spec(case, Use::Table, kind)?;
    if let ModelSpec::Exact(e) = &mut spec {
        // neighbouring points of a task are neighbours in s: start each
        // rolling solve from the last (the converged result is the same to
        // the solver's tolerance, wheelrail_contact::exact::model)
        e.warm_start = true;
    }
    let options = options(case, t)?;
    let describe = match &spec {
        ModelSpec::Exact(e) => format!(
            "exact: {} x {} elements, margin {}, normal tolerance {:e}, tangential tolerance {:e}, spin offset {}, warm start {}",
            e.grid.nx, e.grid.ny, e.margin, e.normal.tolerance, e.tangential.tolerance, e.tangential.spin_offset, e.warm_start
        ),
        ModelSpec::Fastsim(f) => format!("fastsim: {} x {} cells, {:?} bound, {:?} weighting", f.grid.nx, f.grid.ny, f.bound, f.weighting),
        other => other.name().to_string(),
    };
    Ok(TableCase {
        source: Source::Spec(spec),
        options,
        describe,
    })
}

/// The journal of a resumable build (module docs): magic, fingerprint,
/// then 8 f64 per point (ν, a/b, υx, υy, υφ, fx, fy, mz).
struct Journal {
    path: PathBuf,
    known: HashMap<[u64; 5], [f64; 3]>,
    file: Mutex<std::fs::File>,
}

const JOURNAL_MAGIC: &[u8; 8] = b"WRJRNL01";

fn fingerprint(case: &TableCase) -> u64 {
    // FNV-1a of the model and the options that change the values (not the
    // refinement settings: a point is a point)
    crate::output::fnv1a(&format!("{} | {:?}", case.describe, case.options.poisson))
}

impl Journal {
    fn open(path: PathBuf, print: u64) -> Result<Journal> {
        let mut known = HashMap::new();
        if let Ok(mut f) = std::fs::File::open(&path) {
            let mut bytes = Vec::new();
            f.read_to_end(&mut bytes)
                .with_context(|| format!("cannot read the journal {}", path.display()))?;
            let ok = bytes.len() >= 16 && &bytes[..8] == JOURNAL_MAGIC && bytes[8..16] == print.to_le_bytes();
            if ok {
                for rec in bytes[16..].chunks_exact(64) {
                    let v: Vec<f64> = rec
                        .chunks_exact(8)
                        .map(|b| f64::from_le_bytes(b.try_into().expect("8 bytes")))
                        .collect();
                    let key = [v[0], v[1], v[2], v[3], v[4]].map(f64::to_bits);
                    if v[5..].iter().all(|x| x.is_finite()) {
                        known.insert(key, [v[5], v[6], v[7]]);
                    }
                }
                if !known.is_empty() {
                    eprintln!("resuming: {} points read from {}", known.len(), path.display());
                }
            } else {
                eprintln!(
                    "warning: {} belongs to another table case or model; starting afresh",
                    path.display()
                );
            }
            if !ok {
                std::fs::remove_file(&path).with_context(|| format!("cannot replace {}", path.display()))?;
            }
        }
        if let Some(dir) = path.parent().filter(|p| !p.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).with_context(|| format!("cannot create folder {}", dir.display()))?;
        }
        let fresh = !path.exists();
        let mut file = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(&path)
            .with_context(|| format!("cannot write the journal {}", path.display()))?;
        if fresh {
            file.write_all(JOURNAL_MAGIC)?;
            file.write_all(&print.to_le_bytes())?;
        }
        Ok(Journal {
            path,
            known,
            file: Mutex::new(file),
        })
    }

    fn append(&self, q: &Query, v: &[f64; 3]) -> std::io::Result<()> {
        let mut rec = Vec::with_capacity(64);
        for x in [q.nu, q.ratio, q.u.ux, q.u.uy, q.u.uf, v[0], v[1], v[2]] {
            rec.extend_from_slice(&x.to_le_bytes());
        }
        self.file.lock().unwrap_or_else(|p| p.into_inner()).write_all(&rec)
    }
}

/// The model through the journal.
struct Resumable<'a> {
    inner: &'a dyn PointSource,
    journal: &'a Journal,
    failed: Mutex<Option<String>>,
}

impl PointSource for Resumable<'_> {
    fn evaluate(&self, queries: &[Query], done: &OnPoint) -> Result<Vec<[f64; 3]>, BuildError> {
        let mut values = vec![[f64::NAN; 3]; queries.len()];
        let mut missing = Vec::new();
        let mut at = Vec::new();
        for (k, q) in queries.iter().enumerate() {
            match self.journal.known.get(&q.key()) {
                Some(v) => {
                    values[k] = *v;
                    done(q, v);
                }
                None => {
                    missing.push(*q);
                    at.push(k);
                }
            }
        }
        let found = self.inner.evaluate(&missing, &|q, v| {
            if let Err(e) = self.journal.append(q, v) {
                *self.failed.lock().unwrap_or_else(|p| p.into_inner()) = Some(e.to_string());
            }
            done(q, v)
        })?;
        if let Some(e) = self.failed.lock().unwrap_or_else(|p| p.into_inner()).take() {
            return Err(BuildError::Source(format!(
                "cannot write the journal {}: {e}",
                self.journal.path.display()
            )));
        }
        for (k, v) in at.into_iter().zip(found) {
            values[k] = v;
        }
        Ok(values)
    }
}

/// A progress bar per phase on a terminal (indicatif draws nothing when
/// stderr is not a terminal).
struct Bar(Mutex<ProgressBar>);

impl Progress for Bar {
    fn phase(&self, name: &str, total: usize) {
        let bar = ProgressBar::new(total as u64).with_style(
            ProgressStyle::with_template("{msg:>13} {bar:40} {pos}/{len} points, {eta} left").expect("static template"),
        );
        bar.set_message(name.to_string());
        let mut old = self.0.lock().unwrap_or_else(|p| p.into_inner());
        old.finish_and_clear();
        *old = bar;
    }
    fn advance(&self, n: usize) {
        self.0.lock().unwrap_or_else(|p| p.into_inner()).inc(n as u64);
    }
}

/// `wheelrail table build`.
pub fn run_build(path: &Path, out: Option<PathBuf>, json: bool) -> Result<()> {
    let file = CaseFile::load(path)?;
    let case = load_case(&file)?;
    let dir = out.unwrap_or_else(|| {
        let stem = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "table".into());
        PathBuf::from("out").join(stem)
    });
    let journal_path = crate::output::journal_path(&dir);
    let journal = Journal::open(journal_path.clone(), fingerprint(&case))?;
    let source = case.source.points();
    let resumable = Resumable {
        inner: source.as_ref(),
        journal: &journal,
        failed: Mutex::new(None),
    };
    let bar = Bar(Mutex::new(ProgressBar::hidden()));
    let start = std::time::Instant::now();
    let mut table = build(&resumable, &case.options, &bar).map_err(|e| anyhow!("{}: {e}", file.path.display()))?;
    bar.0.lock().unwrap_or_else(|p| p.into_inner()).finish_and_clear();
    table.provenance.model = case.source.name().to_string();
    table.provenance.options = case.describe.clone();
    table.provenance.program = format!("wheelrail {}", env!("CARGO_PKG_VERSION"));
    let map = error_map(
        &table,
        &resumable,
        MAP_RATIO,
        MAP_S,
        MAP_DIRECTIONS,
        case.options.seed + 1,
        &bar,
    )
    .map_err(|e| anyhow!("{}: {e}", file.path.display()))?;
    bar.0.lock().unwrap_or_else(|p| p.into_inner()).finish_and_clear();
    table.provenance.report.seconds = start.elapsed().as_secs_f64();
    let mut outputs = Outputs::default();
    outputs.add("creep_table.wrct", format::to_bytes(&table));
    add_map(&mut outputs, &map, &table, case.source.name())?;
    let mut summary = summary(&table);
    summary.error_map = Some(&map);
    crate::output::check_finite(&format!("{}: the table", file.path.display()), &summary)?;
    outputs.add("table_report.json", serde_json::to_string_pretty(&summary)? + "\n");
    let written = outputs.write(&dir)?;
    drop(journal);
    let _ = std::fs::remove_file(&journal_path);
    if json {
        say(serde_json::to_string_pretty(&summary)?);
    } else {
        print_summary(&table);
    }
    written.tell(json);
    Ok(())
}

/// `error_map.csv` and `error_map.svg` of `map`.
fn add_map(outputs: &mut Outputs, map: &ErrorMap, table: &CreepTable, model: &str) -> Result<()> {
    let rows: Vec<Vec<f64>> = map
        .s
        .iter()
        .enumerate()
        .flat_map(|(is, &s)| {
            let map = &map;
            map.ln_ratio
                .iter()
                .enumerate()
                .map(move |(iq, &q)| vec![q.exp(), s, 100.0 * map.max[is * map.ln_ratio.len() + iq]])
        })
        .collect();
    outputs.add(
        "error_map.csv",
        csv_string(&["a_over_b", "s", "max_error_percent"], &rows)?,
    );
    let worst = map.max.iter().cloned().fold(0.0, f64::max);
    let mut sorted = map.max.clone();
    sorted.sort_by(f64::total_cmp);
    let median = sorted[sorted.len() / 2];
    outputs.add(
        "error_map.svg",
        heat_map_svg(&HeatMap {
            title: format!("Creep table of {model}: largest error against the model"),
            subtitle: format!(
                "per cell: max over {MAP_DIRECTIONS} creepage directions and ν = {:?} of |ΔFx|, |ΔFy| (% of μN), |ΔMz| (% of the full-slip spin moment); worst {:.2} %, median cell {:.2} %",
                table.poisson,
                100.0 * worst,
                100.0 * median
            ),
            x_desc: "log10(a/b)".into(),
            y_desc: "s = |v| / (|v| + 3)   (0: no creep, 0.5: knee, 1: full slip)".into(),
            xs: map.ln_ratio.iter().map(|q| q / std::f64::consts::LN_10).collect(),
            ys: map.s.clone(),
            values: map.max.iter().map(|e| 100.0 * e).collect(),
            unit: "error [%]".into(),
        })?,
    );
    Ok(())
}

/// What `--json` prints and `table_report.json` holds.
#[derive(serde::Serialize)]
struct Summary<'a> {
    provenance: &'a wheelrail_contact::creep::table::Provenance,
    poisson: &'a [f64],
    ratio_range: (f64, f64),
    nodes: [usize; 4],
    bytes: usize,
    /// the error map of the build (not stored in the table file)
    #[serde(skip_serializing_if = "Option::is_none")]
    error_map: Option<&'a wheelrail_contact::creep::table::build::ErrorMap>,
}

fn summary(t: &CreepTable) -> Summary<'_> {
    Summary {
        provenance: &t.provenance,
        poisson: &t.poisson,
        ratio_range: t.ratio_range(),
        nodes: [t.ratio.len(), t.s.len(), t.theta.len(), t.psi.len()],
        bytes: format::to_bytes(t).len(),
        error_map: None,
    }
}

fn print_summary(t: &CreepTable) {
    let p = &t.provenance;
    let r = &p.report;
    let (lo, hi) = t.ratio_range();
    say(format!(
        "creep table of {} ({}), built by {}",
        p.model, p.options, p.program
    ));
    say(format!(
        "  ν = {:?}, a/b = {lo:.4} … {hi:.4}; nodes ln(a/b) {}, s {}, θ {}, ψ {}",
        t.poisson,
        t.ratio.len(),
        t.s.len(),
        t.theta.len(),
        t.psi.len()
    ));
    say(format!(
        "  {} model evaluations in {:.1} s, {} refinement passes to a midpoint tolerance of {:.2} % (stopped: {})",
        r.evaluations,
        r.seconds,
        r.passes.len(),
        100.0 * r.tolerance,
        r.stopped
    ));
    let v = &r.validation;
    if v.points > 0 {
        say(format!("  error against the model: {}", validation_text(v)));
    }
}

/// The errors of a validation in words: "at N random points max |Δfx| …".
pub fn validation_text(v: &wheelrail_contact::creep::table::build::Validation) -> String {
    format!(
        "at {} random points max |Δfx| {:.3} %, |Δfy| {:.3} % (of μN), |Δmz| {:.3} % (of the pure-spin full-slip moment); 95 % of the points within {:.3} %, {:.3} %, {:.3} %",
        v.points,
        100.0 * v.max[0],
        100.0 * v.max[1],
        100.0 * v.max[2],
        100.0 * v.p95[0],
        100.0 * v.p95[1],
        100.0 * v.p95[2]
    )
}

/// `wheelrail table show`.
pub fn run_show(path: &Path, json: bool) -> Result<()> {
    let t = read_table(path)?;
    crate::output::check_finite(&path.display().to_string(), &summary(&t))?;
    if json {
        say(serde_json::to_string_pretty(&summary(&t))?);
    } else {
        print_summary(&t);
    }
    Ok(())
}

/// `wheelrail table check`: a table against the model of a case's
/// `[table]` section (the model it was built from, or a finer one): the
/// random off-grid validation and the error map, without building.
pub fn run_check(path: &Path, table_path: &Path, out: Option<PathBuf>, json: bool) -> Result<()> {
    let file = CaseFile::load(path)?;
    let case = load_case(&file)?;
    let table = read_table(table_path)?;
    let dir = out.unwrap_or_else(|| {
        let stem = table_path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "table".into());
        PathBuf::from("out").join(format!("{stem}_check"))
    });
    let source = case.source.points();
    let source = source.as_ref();
    let bar = Bar(Mutex::new(ProgressBar::hidden()));
    let fail = |e: BuildError| anyhow!("{} against {}: {e}", table_path.display(), file.path.display());
    let validation = validate(&table, source, case.options.validation, case.options.seed, &bar).map_err(fail)?;
    let map = error_map(
        &table,
        source,
        MAP_RATIO,
        MAP_S,
        MAP_DIRECTIONS,
        case.options.seed + 1,
        &bar,
    )
    .map_err(fail)?;
    bar.0.lock().unwrap_or_else(|p| p.into_inner()).finish_and_clear();
    let mut outputs = Outputs::default();
    add_map(&mut outputs, &map, &table, case.source.name())?;
    #[derive(serde::Serialize)]
    struct Check<'a> {
        table: String,
        against: &'a str,
        validation: &'a wheelrail_contact::creep::table::build::Validation,
        error_map: &'a ErrorMap,
    }
    let check = Check {
        table: table_path.display().to_string(),
        against: &case.describe,
        validation: &validation,
        error_map: &map,
    };
    crate::output::check_finite(&format!("{}: the check", table_path.display()), &check)?;
    let text = serde_json::to_string_pretty(&check)?;
    outputs.add("table_check.json", text.clone() + "\n");
    let written = outputs.write(&dir)?;
    if json {
        say(text);
    } else {
        let v = &validation;
        say(format!(
            "{} against {}: {}; worst at ν = {}, a/b = {:.4}, s = {:.4}, θ = {:.4}, ψ = {:.4}",
            table_path.display(),
            case.describe,
            validation_text(v),
            v.worst_at[0],
            v.worst_at[1],
            v.worst_at[2],
            v.worst_at[3],
            v.worst_at[4]
        ));
    }
    written.tell(json);
    Ok(())
}
