//! Determinism (issue #14, item 7): the same case gives bit-identical JSON
//! with 1 and 2 threads (`RAYON_NUM_THREADS`), each run twice, for every
//! command: `hertz`, `geometry`, `creep`, `contact`, `curve`, `profile`,
//! `table build` + `table show`, `fem`.
//!
//! Source: the output contract (a result is a function of the case, not of
//! the machine's core count or the scheduler). The four JSON documents are
//! compared as text after removing only the keys that are wall-clock
//! timings ([`TIMING_KEYS`]); every number else must have the same bits.
//!
//! Not here: `reproduce` (over a minute in a release build; it is made of
//! the same commands' code paths, each of which is checked here).
//!
//! The cases are small (a few seconds each in a debug build): shipped
//! examples where they are cheap, otherwise a temporary case with coarse
//! grids and few sweep points.
mod common;

use common::{bin, repo, tmp};
use serde_json::Value;
use std::path::Path;

/// Keys whose values are timings, removed at any depth before
/// comparing (they measure the machine, not the case):
/// * `time_s`: `fem`'s phase times (mesh, condensation, assembly, ...), an
///   object of seconds;
/// * `seconds`: `table build`/`table show`'s `provenance.report.seconds`,
///   the build's duration;
/// * `seconds_per_point`: `reproduce`'s curving timings, the CPU time of
///   the sweep's thread (not run here, kept for completeness).
const TIMING_KEYS: [&str; 3] = ["time_s", "seconds", "seconds_per_point"];

fn strip(v: &mut Value, extra: &[&str]) {
    match v {
        Value::Object(m) => {
            for k in TIMING_KEYS.iter().chain(extra) {
                m.remove(*k);
            }
            m.values_mut().for_each(|x| strip(x, extra));
        }
        Value::Array(a) => a.iter_mut().for_each(|x| strip(x, extra)),
        _ => {}
    }
}

/// Runs `args` (with `--json --out <fresh dir>` appended when `out` is set)
/// in `cwd` with `RAYON_NUM_THREADS` = 1, 1, 2, 2 and requires the four
/// stdout JSON documents to be bit-identical apart from [`TIMING_KEYS`].
/// `make_args` gets the run's own output folder and its thread count.
fn same_json_across_threads(name: &str, cwd: &Path, make_args: &dyn Fn(&Path, &str) -> Vec<String>) {
    same_json_except(name, cwd, &[], make_args)
}

/// [`same_json_across_threads`] with `extra` keys removed too (each
/// caller says why).
fn same_json_except(name: &str, cwd: &Path, extra: &[&str], make_args: &dyn Fn(&Path, &str) -> Vec<String>) {
    let d = tmp("determ", name);
    let mut docs: Vec<(String, String)> = Vec::new();
    for (run, threads) in ["1", "1", "2", "2"].iter().enumerate() {
        let out = d.join(format!("out{run}-t{threads}"));
        let args = make_args(&out, threads);
        let o = bin()
            .current_dir(cwd)
            .env("RAYON_NUM_THREADS", threads)
            .args(&args)
            .output()
            .unwrap();
        assert!(
            o.status.success(),
            "{name} {args:?} (threads {threads}): {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let mut v: Value = serde_json::from_slice(&o.stdout).expect("stdout is one JSON document");
        strip(&mut v, extra);
        // serde_json prints every f64 by its shortest round-trip form, so
        // equal text is equal bits
        docs.push((
            format!("run {run}, {threads} thread(s)"),
            serde_json::to_string_pretty(&v).unwrap(),
        ));
    }
    for (label, doc) in &docs[1..] {
        if doc != &docs[0].1 {
            let first = docs[0]
                .1
                .lines()
                .zip(doc.lines())
                .enumerate()
                .find(|(_, (a, b))| a != b)
                .map(|(i, (a, b))| format!("line {i}: {a:?} vs {b:?}"))
                .unwrap_or_else(|| "lengths differ".into());
            panic!("{name}: {} and {label} differ, first at {first}", docs[0].0);
        }
    }
}

/// `COMMAND CASE --json --out OUT`
fn case_args(command: &[&str], case: &Path) -> impl Fn(&Path, &str) -> Vec<String> {
    let mut pre: Vec<String> = command.iter().map(|s| s.to_string()).collect();
    pre.push(case.to_str().unwrap().to_string());
    move |out: &Path, _: &str| {
        let mut a = pre.clone();
        a.extend([
            "--json".to_string(),
            "--out".to_string(),
            out.to_str().unwrap().to_string(),
        ]);
        a
    }
}

/// The output folders of the four runs of [`same_json_except`] `name`
/// (while the test binary runs, they are kept).
fn tmp_runs(name: &str) -> Vec<std::path::PathBuf> {
    let d = std::env::temp_dir().join(format!("wheelrail-determ-{}-{name}", std::process::id()));
    ["1", "1", "2", "2"]
        .iter()
        .enumerate()
        .map(|(run, t)| d.join(format!("out{run}-t{t}")))
        .collect()
}

/// A table file (format.rs: magic, version, header length H, H bytes of
/// JSON header, the values): its header without the timing keys, and the
/// bytes after the header.
fn table_file(path: &Path) -> (Value, Vec<u8>) {
    let b = std::fs::read(path).unwrap();
    let h = u32::from_le_bytes(b[12..16].try_into().unwrap()) as usize;
    let mut header: Value = serde_json::from_slice(&b[16..16 + h]).unwrap();
    strip(&mut header, &[]);
    (header, b[16 + h..].to_vec())
}

fn write(dir: &Path, name: &str, text: &str) -> std::path::PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

const MATERIALS_HERTZ: &str = r#"
[materials]
wheel = { youngs_modulus = "30e6 psi", poisson_ratio = 0.30 }
rail = { youngs_modulus = "30e6 psi", poisson_ratio = 0.30 }
[hertz]
normal_load = "3500 lbf"
body1 = { radius_rolling = "16.5 in", radius_lateral = "inf" }
body2 = { radius_rolling = "inf", radius_lateral = "10 in" }
"#;

#[test]
fn hertz_is_deterministic() {
    let case = repo().join("examples/thesis_ex1_hertz.toml");
    same_json_across_threads("hertz", &repo(), &case_args(&["hertz"], &case));
}

#[test]
fn geometry_is_deterministic() {
    // the shipped S1002/UIC60 table, 241 shifts
    let case = repo().join("examples/mbench_s1002_uic60.toml");
    same_json_across_threads("geometry", &repo(), &case_args(&["geometry"], &case));
}

#[test]
fn creep_is_deterministic() {
    // every model of the registry but `table`, a 5-point sweep with spin
    let d = tmp("determ", "creep-case");
    let case = write(
        &d,
        "creep.toml",
        &format!(
            "{MATERIALS_HERTZ}
[creep]
models = [\"linear\", \"heuristic\", \"fastsim\", \"polach\", \"exact\"]
friction = 0.65
eta = 0.001
phi = \"0.5 1/m\"
[creep.sweep]
creepage = \"xi\"
from = -0.004
to = 0.004
points = 5
[creep.fastsim]
nx = 12
ny = 12
[creep.exact]
nx = 12
ny = 12
"
        ),
    );
    same_json_across_threads("creep", &repo(), &case_args(&["creep"], &case));
}

#[test]
fn contact_is_deterministic() {
    // Example #1 rolling with ξ and spin (partial slip), 16 × 16 elements
    let d = tmp("determ", "contact-case");
    let case = write(
        &d,
        "contact.toml",
        &format!(
            "{MATERIALS_HERTZ}
[contact]
gap = \"hertz\"
problem = \"rolling\"
friction = 0.65
xi = 0.001
phi = \"0.5 1/m\"
[contact.grid]
nx = 16
ny = 16
margin = 0.15
"
        ),
    );
    same_json_across_threads("contact", &repo(), &case_args(&["contact"], &case));
}

#[test]
fn curve_is_deterministic() {
    // the shipped speed sweep on 3 points and a coarser geometry table
    let text = std::fs::read_to_string(repo().join("examples/thesis_curving_speed.toml")).unwrap();
    let abs = repo().join("data/profiles");
    let text = text
        .replace("../data/profiles", abs.to_str().unwrap())
        .replace("shift_step = \"0.2 mm\"", "shift_step = \"0.5 mm\"")
        .replace("points = 23", "points = 3");
    let d = tmp("determ", "curve-case");
    let case = write(&d, "curve.toml", &text);
    same_json_across_threads("curve", &repo(), &case_args(&["curve"], &case));
}

#[test]
fn profile_is_deterministic() {
    // a built-in profile and a measured file with a smoothing spline
    same_json_across_threads("profile-s1002", &repo(), &|out, _| {
        ["profile", "S1002", "--json", "--out", out.to_str().unwrap()]
            .map(String::from)
            .to_vec()
    });
    same_json_across_threads("profile-whl", &repo(), &|out, _| {
        [
            "profile",
            "data/profiles/Car7216_0001r.whl",
            "--smoothing",
            "2 mm",
            "--json",
            "--out",
            out.to_str().unwrap(),
        ]
        .map(String::from)
        .to_vec()
    });
}

/// `table build` with the thread count, then `table show` of what it built
/// (the build is where the parallel work is; `show` only reads the file),
/// and `table show` of the shipped table.
#[test]
fn table_build_and_show_are_deterministic() {
    let d = tmp("determ", "table-case");
    // the tiny exact-theory table of table_cli.rs
    let case = write(&d, "t.toml", common::TINY_TABLE_CASE);
    // `bytes` (the table file's length) is excluded from the JSON: the
    // file's JSON header holds `seconds` as decimal text, whose length
    // varies with the timing. The files themselves are compared below.
    same_json_except("table-build", &d, &["bytes"], &case_args(&["table", "build"], &case));
    // the four table files: the header equal apart from `seconds`, and
    // every byte of the tabulated values after it equal
    let runs = tmp_runs("table-build");
    let files: Vec<(Value, Vec<u8>)> = runs
        .iter()
        .map(|dir| table_file(&dir.join("creep_table.wrct")))
        .collect();
    for (k, f) in files.iter().enumerate().skip(1) {
        assert_eq!(f.0, files[0].0, "table header of run {k} vs run 0");
        assert!(f.1 == files[0].1, "table values of run {k} differ from run 0's");
    }
    // show each build's file (under the same thread count that built it)
    let case2 = case.clone();
    // `bytes` again: the length of the file just built
    same_json_except("table-build-show", &d, &["bytes"], &move |out: &Path, threads: &str| {
        let o = bin()
            .current_dir(out.parent().unwrap())
            .env("RAYON_NUM_THREADS", threads)
            .args([
                "table",
                "build",
                case2.to_str().unwrap(),
                "--out",
                out.to_str().unwrap(),
            ])
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let file = out.join("creep_table.wrct");
        ["table", "show", file.to_str().unwrap(), "--json"]
            .map(String::from)
            .to_vec()
    });
    same_json_across_threads("table-show-shipped", &repo(), &|_, _| {
        ["table", "show", "data/tables/exact_hertz.wrct", "--json"]
            .map(String::from)
            .to_vec()
    });
}

#[test]
fn fem_is_deterministic() {
    // Example #1 (built like fem_cli.rs's ex1_case) on 6 × 6 cells with a
    // wide margin (0.5; at 0.15 the contact reaches the grid's edge) and
    // shallow blocks, hex20: 1.4 s a run. Small enough to be cheap, large
    // enough for faer's factorisation to split its work: with
    // Par::rayon(0) this case differed between 1 and 2 threads.
    let d = tmp("determ", "fem-case");
    let case = write(
        &d,
        "ex1_fem.toml",
        &format!(
            "{MATERIALS_HERTZ}
[contact]
gap = \"hertz\"
problem = \"normal\"
[contact.grid]
nx = 6
ny = 6
margin = 0.5
[fem]
depth_in_semi_axes = 3
"
        ),
    );
    same_json_across_threads("fem", &repo(), &case_args(&["fem"], &case));
}

#[test]
fn fem_rolling_is_deterministic() {
    // the same small Example #1 rolled (steady, from rest for up to 12
    // increments, one penalty run): the rolling solvers' warm starts and
    // the coupled iteration must not depend on the thread count
    let d = tmp("determ", "fem-rolling-case");
    let case = write(
        &d,
        "ex3_fem.toml",
        &format!(
            "{MATERIALS_HERTZ}
[contact]
gap = \"hertz\"
problem = \"rolling\"
friction = 0.65
xi = 0.001
[contact.grid]
nx = 6
ny = 6
margin = 0.5
[fem]
depth_in_semi_axes = 3
[fem.rolling]
max_increments = 12
stiffness_in_stick = [\"1e8 lbf/in^3\"]
"
        ),
    );
    same_json_across_threads("fem-rolling", &repo(), &case_args(&["fem"], &case));
}
