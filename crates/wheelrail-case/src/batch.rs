//! Batch studies: one case run over the product of lists (wheel profiles,
//! rail profiles and any case keys), one row per operating point.
//!
//! A study file is a case file with a `[batch]` section:
//!
//! ```toml
//! [batch]
//! study = "curve"
//! wheels = ["../data/profiles/*.whl", "S1002"]   # globs, folders, files, built-in names
//! rails = ["UIC60", { profile = "../data/profiles/avg_HR.BAN", smoothing = "0.5 mm" }]
//! [batch.vary]
//! "curving.friction" = [0.3, 0.4]                # any case key, "section.key" or "section.sub.key"
//!
//! [wheelset]   # … the rest is the base case every job starts from
//! ```
//!
//! A wheel (rail) entry is a profile spec, or a table of `[wheelset]`
//! (`[track]`) keys with its `profile`; a glob or a folder stands for every
//! profile file it matches (by extension: .prw .prr .whl .ban .csv .txt
//! .dat), sorted by path. The jobs are the product wheels × rails × each
//! `vary` list, in that order (the last list varies fastest); job k's case
//! is the base case with the job's keys set, named `STUDY.toml#k` in
//! messages (relative paths resolve against the study file's folder).
//!
//! Jobs of one profile pair whose wheelset, track, `[geometry]` and
//! `[materials]` keys agree form a group: its contact table and curving
//! geometry are computed once ([`crate::curve::SharedGeometry`]).
//!
//! Rows ([`Batch::columns`]): `job`, `point`, `wheel`, `rail`, one column
//! per `vary` key (the value as written), then the columns of `curve.csv`.
//! A job that fails as a whole (its case refused, its contact table
//! impossible) is one row with `converged = false` and the `reason`; a
//! point that does not converge is its row with its reason. Cells are text,
//! as CSV writes them (numbers in shortest round-trip form); the column
//! kinds say how they read back.

use crate::case::{plain_words, CaseFile};
use crate::curve::output::{point_cells, point_columns, ColumnKind};
use crate::curve::{self, SharedGeometry};
use crate::study::Study;
use anyhow::{bail, Context, Result};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The `[batch]` section as written.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawBatch {
    study: Option<String>,
    wheels: Option<Vec<toml::Value>>,
    rails: Option<Vec<toml::Value>>,
    vary: Option<toml::Table>,
}

/// A profile entry of `wheels` or `rails`: its label in the rows and the
/// keys it sets in `[wheelset]` or `[track]`.
#[derive(Clone, Debug)]
pub struct Entry {
    /// the profile as written (a glob's match: its path from the study's folder)
    pub label: String,
    pub keys: toml::Table,
}

/// A validated study file.
#[derive(Clone, Debug)]
pub struct Batch {
    /// the study file (messages, the folder of relative paths)
    pub path: PathBuf,
    pub title: Option<String>,
    pub study: Study,
    /// the base case: the file without `[batch]`
    pub base: toml::Table,
    pub wheels: Vec<Entry>,
    pub rails: Vec<Entry>,
    /// each varied key (dotted) and its values
    pub vary: Vec<(String, Vec<toml::Value>)>,
}

/// One job: a case of the product.
#[derive(Clone, Debug)]
pub struct Job {
    /// its place in the product (0-based)
    pub index: usize,
    pub wheel: usize,
    pub rail: usize,
    /// the value of each varied key, as written
    pub values: Vec<String>,
    /// the group whose contact table it shares
    pub group: usize,
    /// the job's case as TOML text
    pub case: String,
}

/// The rows of one finished job, as text cells of [`Batch::columns`].
#[derive(Clone, Debug, PartialEq, serde::Serialize, Deserialize)]
pub struct JobRows {
    pub job: usize,
    pub rows: Vec<Vec<String>>,
    /// the warnings the job emitted
    pub warnings: Vec<String>,
}

/// The extensions a glob or a folder entry takes as profile files.
const PROFILE_EXTENSIONS: [&str; 7] = ["prw", "prr", "whl", "ban", "csv", "txt", "dat"];

/// The sections whose keys decide a job's contact table and curving geometry.
const GEOMETRY_SECTIONS: [&str; 4] = ["wheelset", "track", "geometry", "materials"];

impl Batch {
    /// Reads a study file.
    pub fn load(path: &Path) -> Result<Batch> {
        let text =
            std::fs::read_to_string(path).with_context(|| format!("cannot read study file {}", path.display()))?;
        Batch::from_text(&text, path)
    }

    /// Parses and validates a study file's text; `path` names it and
    /// anchors its relative paths.
    pub fn from_text(text: &str, path: &Path) -> Result<Batch> {
        let at = |key: &str| format!("{}: [batch] {key}", path.display());
        let mut base: toml::Table = text.parse().map_err(|e: toml::de::Error| {
            anyhow::anyhow!("{}: {}", path.display(), plain_words(e.to_string().trim_end()))
        })?;
        let Some(raw) = base.remove("batch") else {
            bail!("{}: no [batch] section (see docs/batch.md)", path.display());
        };
        let raw: RawBatch = raw
            .try_into()
            .map_err(|e: toml::de::Error| anyhow::anyhow!("{}: {}", at(""), plain_words(e.to_string().trim_end())))?;
        let study = match raw.study.as_deref() {
            None => Study::Curve,
            Some(name) => match Study::from_name(name) {
                Some(Study::Curve) => Study::Curve,
                _ => bail!(
                    "{}: \"{name}\": a batch runs \"curve\" studies (one row per operating point); the other studies run one case at a time",
                    at("study")
                ),
            },
        };
        let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        let wheels = entries(&raw.wheels, "wheels", "wheelset", &dir, &at)?;
        let rails = entries(&raw.rails, "rails", "track", &dir, &at)?;
        let mut vary = Vec::new();
        for (key, values) in raw.vary.unwrap_or_default() {
            let toml::Value::Array(values) = values else {
                bail!("{}: expected an array of values", at(&format!("vary.\"{key}\"")));
            };
            if values.is_empty() {
                bail!("{}: give at least one value", at(&format!("vary.\"{key}\"")));
            }
            let parts: Vec<&str> = key.split('.').collect();
            if parts.len() < 2 || parts.iter().any(|p| p.is_empty()) {
                bail!(
                    "{}: expected a case key as \"section.key\" (e.g. \"curving.friction\")",
                    at(&format!("vary.\"{key}\""))
                );
            }
            if parts[0] == "batch" {
                bail!("{}: [batch] itself cannot vary", at(&format!("vary.\"{key}\"")));
            }
            vary.push((key, values));
        }
        let title = base.get("title").and_then(|t| t.as_str()).map(str::to_string);
        let batch = Batch {
            path: path.to_path_buf(),
            title,
            study,
            base,
            wheels,
            rails,
            vary,
        };
        // every job's case must read: a varied key that is no case key is
        // an error now, not a failed row per job
        if let Some(job) = batch.jobs().first() {
            CaseFile::from_text(&job.case, &batch.job_name(job))?;
        }
        Ok(batch)
    }

    /// The number of jobs: wheels × rails × each varied list.
    pub fn job_count(&self) -> usize {
        self.wheels.len() * self.rails.len() * self.vary.iter().map(|v| v.1.len()).product::<usize>()
    }

    /// Every job, in order.
    pub fn jobs(&self) -> Vec<Job> {
        let mut jobs = Vec::with_capacity(self.job_count());
        let mut groups: BTreeMap<String, usize> = BTreeMap::new();
        let sizes: Vec<usize> = self.vary.iter().map(|v| v.1.len()).collect();
        let per_pair = sizes.iter().product::<usize>();
        for w in 0..self.wheels.len() {
            for r in 0..self.rails.len() {
                for k in 0..per_pair {
                    // the mixed-radix digits of k, the last list fastest
                    let mut picks = vec![0; sizes.len()];
                    let mut rest = k;
                    for (i, &n) in sizes.iter().enumerate().rev() {
                        picks[i] = rest % n;
                        rest /= n;
                    }
                    let mut case = self.base.clone();
                    set_keys(&mut case, "wheelset", &self.wheels[w].keys);
                    set_keys(&mut case, "track", &self.rails[r].keys);
                    let mut values = Vec::new();
                    for ((key, list), &p) in self.vary.iter().zip(&picks) {
                        set_dotted(&mut case, key, list[p].clone());
                        values.push(value_text(&list[p]));
                    }
                    let geometry_keys: String = GEOMETRY_SECTIONS
                        .iter()
                        .map(|s| case.get(*s).map(|v| v.to_string()).unwrap_or_default())
                        .collect::<Vec<_>>()
                        .join("\u{1f}");
                    let next = groups.len();
                    let group = *groups.entry(geometry_keys).or_insert(next);
                    jobs.push(Job {
                        index: jobs.len(),
                        wheel: w,
                        rail: r,
                        values,
                        group,
                        case: toml::to_string(&case).expect("a TOML table serialises"),
                    });
                }
            }
        }
        jobs
    }

    /// The jobs by group, each group's jobs in order, the groups in the
    /// order of their first job (`--shard` numbers them so).
    pub fn groups<'a>(&self, jobs: &'a [Job]) -> Vec<Vec<&'a Job>> {
        let mut groups: BTreeMap<usize, Vec<&Job>> = BTreeMap::new();
        for job in jobs {
            groups.entry(job.group).or_default().push(job);
        }
        groups.into_values().collect()
    }

    /// Whether a job failed as a whole: its one row has no operating point
    /// (no speed), only the inputs and the reason.
    pub fn job_failed(&self, job: &JobRows) -> bool {
        let speed = self
            .columns()
            .iter()
            .position(|c| c.0 == "speed_m_s")
            .expect("a curve column");
        job.rows.len() == 1 && job.rows[0][speed].is_empty()
    }

    /// The name of a job's case in messages: `STUDY.toml#k`.
    pub fn job_name(&self, job: &Job) -> PathBuf {
        let mut name = self.path.clone().into_os_string();
        name.push(format!("#{}", job.index));
        PathBuf::from(name)
    }

    /// The columns of the rows: `job`, `point`, `wheel`, `rail`, the varied
    /// keys, then `curve.csv`'s.
    pub fn columns(&self) -> Vec<(String, ColumnKind)> {
        let mut c = vec![
            ("job".to_string(), ColumnKind::Int),
            ("point".to_string(), ColumnKind::Int),
            ("wheel".to_string(), ColumnKind::Text),
            ("rail".to_string(), ColumnKind::Text),
        ];
        c.extend(self.vary.iter().map(|(k, _)| (k.clone(), ColumnKind::Text)));
        c.extend(point_columns());
        c
    }

    /// Runs the jobs of one group in order, sharing the contact table of
    /// the first that builds one; `tick` after each operating point. The
    /// warnings of each job (emitted on this thread) go into its rows.
    pub fn run_group(&self, jobs: &[&Job], tick: &(dyn Fn() + Sync)) -> Vec<JobRows> {
        let mut shared: Option<SharedGeometry> = None;
        jobs.iter()
            .map(|job| {
                let (rows, warnings) = crate::warn::collect(|| self.job_rows(job, &mut shared, tick));
                JobRows {
                    job: job.index,
                    rows,
                    warnings,
                }
            })
            .collect()
    }

    /// Runs one job on its own (as [`run_group`](Self::run_group) with a
    /// group of one): the same rows.
    pub fn run_job(&self, job: &Job) -> JobRows {
        self.run_group(&[job], &|| {}).remove(0)
    }

    fn job_rows(&self, job: &Job, shared: &mut Option<SharedGeometry>, tick: &(dyn Fn() + Sync)) -> Vec<Vec<String>> {
        let result = (|| -> Result<Vec<curve::PointOut>> {
            let file = CaseFile::from_text(&job.case, &self.job_name(job))?;
            let case = curve::load_case(&file)?;
            if shared.is_none() {
                *shared = Some(
                    case.shared_geometry()
                        .with_context(|| file.path.display().to_string())?,
                );
            }
            let geometry = shared.as_ref().expect("just set");
            let prepared = case
                .prepare_with(geometry)
                .with_context(|| file.path.display().to_string())?;
            Ok(curve::solve_prepared(&file, &case, &prepared, &mut |_| tick()))
        })();
        let inputs = |point: usize| -> Vec<String> {
            let mut v = vec![
                job.index.to_string(),
                point.to_string(),
                self.wheels[job.wheel].label.clone(),
                self.rails[job.rail].label.clone(),
            ];
            v.extend(job.values.iter().cloned());
            v
        };
        match result {
            Ok(points) => points
                .iter()
                .enumerate()
                .map(|(k, p)| {
                    let mut row = inputs(k);
                    row.extend(point_cells(p));
                    row
                })
                .collect(),
            Err(e) => {
                let columns = point_columns();
                let mut row = inputs(0);
                row.extend(columns.iter().map(|(name, _)| match name.as_str() {
                    "converged" | "two_point" => "false".to_string(),
                    "reason" => crate::error::error_text(&e),
                    _ => String::new(),
                }));
                vec![row]
            }
        }
    }
}

/// The entries of `wheels` or `rails`, globs and folders expanded.
fn entries(
    raw: &Option<Vec<toml::Value>>,
    key: &str,
    section: &str,
    dir: &Path,
    at: &dyn Fn(&str) -> String,
) -> Result<Vec<Entry>> {
    let Some(raw) = raw else {
        bail!(
            "{}: list the {key} (profile files, globs, folders or built-in names; docs/batch.md)",
            at(key)
        );
    };
    if raw.is_empty() {
        bail!("{}: list at least one profile", at(key));
    }
    let mut out = Vec::new();
    for (i, v) in raw.iter().enumerate() {
        let here = at(&format!("{key}[{i}]"));
        let (spec, keys) = match v {
            toml::Value::String(s) => (s.clone(), toml::Table::new()),
            toml::Value::Table(t) => match t.get("profile") {
                Some(toml::Value::String(s)) => (s.clone(), t.clone()),
                _ => bail!("{here}: a table entry needs profile = \"…\" (and may set other [{section}] keys)"),
            },
            _ => bail!("{here}: expected a profile (a string) or a table of [{section}] keys with its profile"),
        };
        for (name, spec) in expand(&spec, dir).with_context(|| here.clone())? {
            let mut keys = keys.clone();
            keys.insert("profile".into(), toml::Value::String(spec));
            out.push(Entry { label: name, keys });
        }
    }
    Ok(out)
}

/// A profile spec as (label, spec): a built-in name or a file as it is; a
/// folder or a glob (`*`, `?`, `[`) as every profile file it matches,
/// sorted; none matching is an error.
fn expand(spec: &str, dir: &Path) -> Result<Vec<(String, String)>> {
    let is_glob = spec.contains(['*', '?', '[']);
    let full = if Path::new(spec).is_absolute() {
        PathBuf::from(spec)
    } else {
        dir.join(spec)
    };
    let is_profile = |p: &Path| {
        p.is_file()
            && p.extension()
                .and_then(|e| e.to_str())
                .is_some_and(|e| PROFILE_EXTENSIONS.contains(&e.to_ascii_lowercase().as_str()))
    };
    let found: Vec<PathBuf> = if is_glob {
        let pattern = full.to_string_lossy().to_string();
        let paths = glob::glob(&pattern).map_err(|e| anyhow::anyhow!("\"{spec}\" is not a glob pattern: {e}"))?;
        let mut v: Vec<PathBuf> = paths.filter_map(|p| p.ok()).filter(|p| is_profile(p)).collect();
        v.sort();
        v
    } else if full.is_dir() {
        let mut v: Vec<PathBuf> = std::fs::read_dir(&full)
            .with_context(|| format!("cannot list the folder {}", full.display()))?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| is_profile(p))
            .collect();
        v.sort();
        v
    } else {
        return Ok(vec![(spec.to_string(), spec.to_string())]);
    };
    if found.is_empty() {
        bail!(
            "\"{spec}\" matches no profile file (extensions {})",
            PROFILE_EXTENSIONS.join(", ")
        );
    }
    Ok(found
        .into_iter()
        .map(|p| {
            // the path from the study's folder, as a relative spec would be written
            let rel = p.strip_prefix(dir).unwrap_or(&p).to_string_lossy().to_string();
            (rel.clone(), rel)
        })
        .collect())
}

/// Sets `keys` into `[section]` of `case`.
fn set_keys(case: &mut toml::Table, section: &str, keys: &toml::Table) {
    let entry = case
        .entry(section.to_string())
        .or_insert_with(|| toml::Value::Table(toml::Table::new()));
    if let toml::Value::Table(t) = entry {
        for (k, v) in keys {
            t.insert(k.clone(), v.clone());
        }
    }
}

/// Sets a dotted key (`curving.sweep.points`) in `case`, creating tables on the way.
fn set_dotted(case: &mut toml::Table, key: &str, value: toml::Value) {
    let parts: Vec<&str> = key.split('.').collect();
    let mut t = case;
    for p in &parts[..parts.len() - 1] {
        let entry = t
            .entry(p.to_string())
            .or_insert_with(|| toml::Value::Table(toml::Table::new()));
        if !entry.is_table() {
            *entry = toml::Value::Table(toml::Table::new());
        }
        t = entry.as_table_mut().expect("a table");
    }
    t.insert(parts[parts.len() - 1].to_string(), value);
}

/// A varied value as its row cell: a string as it is, others as TOML writes them.
fn value_text(v: &toml::Value) -> String {
    match v {
        toml::Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const BASE: &str = r#"
[batch]
wheels = ["S1002", "S1002"]
rails = ["UIC60"]
[batch.vary]
"curving.friction" = [0.3, 0.4, 0.5]
"curving.speed" = ["10 m/s", "20 m/s"]
[wheelset]
flange_back_distance = "1360 mm"
nominal_radius = "460 mm"
[track]
gauge = "1435 mm"
rail_inclination = "1:40"
profile_is_canted = true
[curving]
axle_load = "160 kN"
friction = 0.4
model = "heuristic"
speed = "12 m/s"
radius = "1000 m"
"#;

    #[test]
    fn the_jobs_are_the_product_with_the_last_list_fastest() {
        let b = Batch::from_text(BASE, Path::new("s.toml")).unwrap();
        assert_eq!(b.job_count(), 2 * 3 * 2);
        let jobs = b.jobs();
        assert_eq!(jobs.len(), 12);
        assert_eq!(jobs[0].values, vec!["0.3", "10 m/s"]);
        assert_eq!(jobs[1].values, vec!["0.3", "20 m/s"]);
        assert_eq!(jobs[2].values, vec!["0.4", "10 m/s"]);
        assert_eq!(jobs[6].wheel, 1);
        assert_eq!(jobs[6].values, vec!["0.3", "10 m/s"]);
        // the varied keys change no geometry: one group per pair, and the
        // two wheels here are the same profile, so one group in all
        assert!(jobs.iter().all(|j| j.group == 0));
        let c: toml::Table = jobs[5].case.parse().unwrap();
        assert_eq!(c["curving"]["friction"].as_float(), Some(0.5));
        assert_eq!(c["curving"]["speed"].as_str(), Some("20 m/s"));
        assert_eq!(c["wheelset"]["profile"].as_str(), Some("S1002"));
        assert!(!c.contains_key("batch"));
    }

    #[test]
    fn a_geometry_key_that_varies_makes_groups() {
        let text = BASE.replace(
            "\"curving.speed\" = [\"10 m/s\", \"20 m/s\"]",
            "\"geometry.shift_step\" = [\"0.1 mm\", \"0.2 mm\"]",
        );
        let b = Batch::from_text(&text, Path::new("s.toml")).unwrap();
        let groups: std::collections::BTreeSet<usize> = b.jobs().iter().map(|j| j.group).collect();
        assert_eq!(groups.len(), 2);
    }

    #[test]
    fn bad_study_files_name_the_key() {
        let cases = [
            (BASE.replace("[batch", "[notbatch"), "no [batch] section"),
            (BASE.replace("rails = [\"UIC60\"]\n", ""), "[batch] rails"),
            (BASE.replace("rails = [\"UIC60\"]", "rails = []"), "[batch] rails"),
            (BASE.replace("rails = [\"UIC60\"]", "rails = [3]"), "[batch] rails[0]"),
            (
                BASE.replace("rails = [\"UIC60\"]", "rails = [\"nothing/*.prr\"]"),
                "matches no profile file",
            ),
            (BASE.replace("\"curving.friction\"", "\"friction\""), "\"section.key\""),
            (
                BASE.replace("\"curving.friction\" = [0.3, 0.4, 0.5]", "\"curving.friction\" = []"),
                "at least one value",
            ),
            (BASE.replace("\"curving.friction\"", "\"curving.frixion\""), "frixion"),
            (
                BASE.replace("[batch]\n", "[batch]\nstudy = \"hertz\"\n"),
                "[batch] study",
            ),
        ];
        for (text, needle) in cases {
            let e = Batch::from_text(&text, Path::new("s.toml")).map(|_| ()).unwrap_err();
            let e = crate::error::error_text(&e);
            assert!(e.contains("s.toml") && e.contains(needle), "'{needle}' not in: {e}");
        }
    }

    #[test]
    fn a_glob_and_a_folder_expand_to_the_sorted_profile_files() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data");
        let globbed = expand("profiles/*.whl", &dir).unwrap();
        let names: Vec<&str> = globbed.iter().map(|g| g.0.as_str()).collect();
        assert_eq!(names, vec!["profiles/Car7216_0001r.whl", "profiles/avg_wheel.whl"]);
        let all = expand("profiles", &dir).unwrap();
        // every profile file of the folder, the licence texts left out
        assert!(all.iter().all(|(n, _)| !n.ends_with(".md")), "{all:?}");
        // the 11 profile files of data/profiles (data/profiles/SOURCE.md's table)
        assert_eq!(all.len(), 11, "{all:?}");
        assert!(all.iter().any(|(n, _)| n == "profiles/avg_HR.BAN"), "{all:?}");
        assert_eq!(expand("S1002", &dir).unwrap(), vec![("S1002".into(), "S1002".into())]);
    }
}
