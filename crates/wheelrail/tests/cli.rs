//! End-to-end tests of the `wheelrail` binary: exit codes, error messages
//! that name the file/line/key, the JSON keys the issue specifies, and no
//! half-written output on failure.

mod common;

use common::{bin, fails_with, json, repo, run};
use std::path::{Path, PathBuf};
use std::process::Output;

fn tmp(name: &str) -> PathBuf {
    common::tmp("cli", name)
}

/// Runs with `--out` in a fresh temporary folder, so tests never write into the repo.
fn run_out(name: &str, args: &[&str]) -> Output {
    let d = tmp(name);
    let mut all: Vec<&str> = args.to_vec();
    let out = d.join("out");
    let out = out.to_str().unwrap().to_string();
    all.push("--out");
    all.push(&out);
    let o = run(&all);
    let _ = std::fs::remove_dir_all(&d);
    o
}

#[test]
fn hertz_json_has_the_specified_keys() {
    let v = json(&run_out("hz", &["hertz", "examples/thesis_ex1_hertz.toml", "--json"]));
    for k in [
        "a",
        "b",
        "c",
        "p0",
        "approach",
        "tau_max",
        "z_tau_max",
        "tau_oct_max",
        "e_star",
        "g",
    ] {
        assert!(v[k].is_number(), "missing {k}: {v}");
    }
    for k in ["c11", "c22", "c23", "f11", "f12", "f33"] {
        assert!(v["kalker"][k].is_number(), "missing kalker.{k}");
    }
    // C33 comes from our exact solver's table (data/reference/c33-exact.md); positive.
    assert!(v["kalker"]["c33"].as_f64().unwrap() > 0.0 && v["kalker"]["f22"].as_f64().unwrap() > 0.0);
    // Thesis Example #1 (Moas 1987 §4.4): a = 0.154 in, b = 0.108 in, σmax = 104 ksi, graph-read: 4 %.
    let inch = 0.0254;
    assert!((v["a"].as_f64().unwrap() / (0.154 * inch) - 1.0).abs() < 0.04);
    assert!((v["b"].as_f64().unwrap() / (0.108 * inch) - 1.0).abs() < 0.04);
    assert!((v["p0"].as_f64().unwrap() / (104e3 * 6894.757293168361) - 1.0).abs() < 0.04);
    // c = √(ab) by definition.
    let (a, b, c) = (
        v["a"].as_f64().unwrap(),
        v["b"].as_f64().unwrap(),
        v["c"].as_f64().unwrap(),
    );
    assert!((c - (a * b).sqrt()).abs() < 1e-15);
}

#[test]
fn geometry_json_has_the_specified_keys_and_both_flange_shifts() {
    let v = json(&run_out(
        "gj",
        &["geometry", "examples/mbench_s1002_uic60.toml", "--json"],
    ));
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 241, "−12 … +12 mm at 0.1 mm");
    for k in ["y", "roll", "dz"] {
        assert!(rows[0][k].is_number(), "row key {k}");
    }
    for side in ["left", "right"] {
        let c = &rows[0][side][0];
        for k in ["y_wheel", "y_rail", "delta", "r", "k_wheel", "k_rail"] {
            assert!(c[k].is_number(), "{side} contact key {k}");
        }
    }
    let (l, r) = (v["x_f_left"].as_f64().unwrap(), v["x_f_right"].as_f64().unwrap());
    assert!(l > 0.0 && r > 0.0, "x_f are positive numbers");
    // Mirror symmetry of a symmetric wheelset and track.
    assert!((l - r).abs() < 1e-6, "x_f left {l} right {r}");
}

#[test]
fn outputs_are_written_where_asked() {
    let d = tmp("out");
    let o = run(&[
        "geometry",
        "examples/mbench_s1002_uic60.toml",
        "--out",
        d.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in ["geometry_rows.csv", "geometry_contacts.csv", "geometry.svg"] {
        assert!(d.join(f).metadata().unwrap().len() > 100, "{f}");
    }
    let rows = std::fs::read_to_string(d.join("geometry_rows.csv")).unwrap();
    assert_eq!(rows.lines().count(), 242, "header + 241 shifts");
    std::fs::remove_dir_all(&d).unwrap();
}

/// One `reproduce --json` run shared by the report tests of this binary
/// (the whole report costs over a minute): its output folder, JSON and
/// index.html. The folder holds a user's file before the run
/// (`default_output_folder_and_foreign_files_are_left_alone`).
struct Report {
    dir: PathBuf,
    json: serde_json::Value,
    html: String,
}

fn report() -> &'static Report {
    static R: std::sync::OnceLock<Report> = std::sync::OnceLock::new();
    R.get_or_init(|| {
        let dir = tmp("shared-report").join("mine");
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("notes.txt"), "keep me").unwrap();
        let o = bin()
            .current_dir(repo())
            .args(["reproduce", "--json", "--out", dir.to_str().unwrap()])
            .output()
            .unwrap();
        let json = json(&o);
        let html = std::fs::read_to_string(dir.join("index.html")).unwrap();
        // .ci/run's browser test loads this report instead of computing it
        // again: a copy of the report's files (not the user's notes.txt)
        if let Some(copy) = std::env::var_os("WHEELRAIL_TEST_REPORT_COPY") {
            copy_files(&dir, &PathBuf::from(copy), &["notes.txt"]);
        }
        Report { dir, json, html }
    })
}

/// Copies the files of `from` into `to` (created), but those named in `except`.
fn copy_files(from: &Path, to: &Path, except: &[&str]) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        if !except.iter().any(|n| e.file_name() == *n) {
            std::fs::copy(e.path(), to.join(e.file_name())).unwrap();
        }
    }
}

#[test]
fn reproduce_writes_the_report() {
    let r = report();
    let (v, html, report) = (&r.json, &r.html, &r.dir);
    assert!(html.contains("Example #1") && html.contains("Figure 2"));
    for f in ["ex1_pressure.svg", "fig2_geometry.svg"] {
        assert!(html.contains(f) && report.join(f).exists(), "{f}");
    }
    // issue #15: the JSON holds the curving sections' numbers too
    let curving = &v["curving"];
    assert_eq!(curving["conclusions"].as_array().map(Vec::len), Some(5));
    for case in ["case1", "case2", "case1_at_thesis_radius"] {
        assert!(curving[case].as_array().is_some_and(|a| !a.is_empty()), "{case}");
    }
    assert!(v["curving_patches"]["profiles"]
        .as_array()
        .is_some_and(|a| !a.is_empty()));
    assert!(v["creep_table"]["curving"].as_array().is_some_and(|a| a.len() == 3));
    // issue #13: Example #3 by finite elements, two creepages
    assert_eq!(v["finite_element_rolling"].as_array().map(Vec::len), Some(2));
    for f in [
        "fem_figure23.svg",
        "fem_figure24.svg",
        "fem_table1.svg",
        "fem_curving.svg",
    ] {
        assert!(html.contains(f) && report.join(f).exists(), "{f}");
    }
    // a table of contents; every figure numbered once, in order
    assert!(html.contains("<nav class=\"toc\">"));
    let figures = html.matches("<figure id=\"fig").count();
    assert!(figures >= 19, "{figures} figures");
    for n in 1..=figures {
        assert_eq!(html.matches(&format!("<b>Figure {n}.</b>")).count(), 1, "Figure {n}");
    }
    // text for a reader, not about the project's workflow
    for workflow in ["project issue", "a later issue", "of [hertz]"] {
        assert!(!html.contains(workflow), "{workflow}");
    }
    // no temporary folder left beside it (the user's notes.txt is the one
    // file of the folder that the report did not write)
    let parent = report.parent().unwrap();
    let left: Vec<_> = std::fs::read_dir(parent)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(left.len(), 1, "{left:?}");
}

/// Whole sets or none (output_sets_are_whole_or_none) for `reproduce`:
/// with a folder where index.html, the report's last file, goes, a second
/// run into a copy of the shared report fails and leaves the copy's files
/// as they were.
#[test]
fn reproduce_into_a_blocked_folder_changes_nothing() {
    let r = report();
    let d = tmp("report-blocked");
    let copy = d.join("report");
    copy_files(&r.dir, &copy, &[]);
    let before = mark_previous_set(&copy);
    std::fs::remove_file(copy.join("index.html")).unwrap();
    std::fs::create_dir(copy.join("index.html")).unwrap();
    let before: Vec<(String, Vec<u8>)> = before
        .into_iter()
        .map(|(n, c)| if n == "index.html" { (n, Vec::new()) } else { (n, c) })
        .collect();
    fails_into(&["reproduce".to_string()], &copy, &[], &["index.html", "earlier files"]);
    assert_unchanged(&copy, &before, "reproduce, a folder in the way");
    std::fs::remove_dir_all(&d).unwrap();
}

/// `--out` naming a file is refused before the report is computed (the
/// error names the path) and the file is left as it was.
#[test]
fn reproduce_into_a_file_is_refused_and_the_file_kept() {
    let d = tmp("report-into-a-file");
    std::fs::create_dir_all(&d).unwrap();
    let file = d.join("report");
    std::fs::write(&file, "a user's file").unwrap();
    fails_into(
        &["reproduce".to_string()],
        &file,
        &[],
        &["--out", "report", "not a folder"],
    );
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "a user's file");
    assert_eq!(entries(&d), vec!["report".to_string()]);
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn default_output_folder_and_foreign_files_are_left_alone() {
    // a user's file already in the report folder survives `reproduce --out`
    // (the shared run wrote into a folder holding notes.txt)
    let r = report();
    assert_eq!(std::fs::read_to_string(r.dir.join("notes.txt")).unwrap(), "keep me");
    assert!(r.dir.join("index.html").exists());
    let d = tmp("default");
    std::fs::create_dir_all(&d).unwrap();
    let case = repo().join("examples/thesis_ex1_hertz.toml");
    // without --out, files go to out/<case stem>/ under the working directory
    let o = bin()
        .current_dir(&d)
        .args(["hertz", case.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(d.join("out/thesis_ex1_hertz/hertz.csv").exists());
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn closed_stdout_pipe_is_not_a_panic() {
    use std::process::Stdio;
    let mut child = bin()
        .current_dir(repo())
        .args(["geometry", "examples/mbench_s1002_uic60.toml", "--json"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take()); // the reader goes away at once
    let o = child.wait_with_output().unwrap();
    assert!(!String::from_utf8_lossy(&o.stderr).contains("panicked"));
}

#[test]
fn the_benchmark_rail_file_by_path_is_known_to_be_canted() {
    // The file data/profiles/MBench_UIC60_v3.prr is the built-in UIC60, whose
    // points hold the 1:40 cant (docs/profiles.md): naming it by path with
    // rail_inclination = "1:40" must not cant it twice, so the result equals
    // the built-in case's.
    let d = tmp("canted");
    let case = d.join("by_path.toml");
    let rail = repo().join("data/profiles/MBench_UIC60_v3.prr");
    std::fs::write(
        &case,
        format!(
            "[wheelset]\nprofile = \"S1002\"\nflange_back_distance = \"1360 mm\"\nnominal_radius = \"460 mm\"\n[track]\nprofile = '{}'\ngauge = \"1435 mm\"\nrail_inclination = \"1:40\"\n",
            rail.display()
        ),
    )
    .unwrap();
    let out = d.join("o");
    let by_path = json(&run(&[
        "geometry",
        case.to_str().unwrap(),
        "--json",
        "--out",
        out.to_str().unwrap(),
    ]));
    let by_name = json(&run(&[
        "geometry",
        "examples/mbench_s1002_uic60.toml",
        "--json",
        "--out",
        out.to_str().unwrap(),
    ]));
    assert_eq!(by_path["x_f_left"], by_name["x_f_left"]);
    assert_eq!(by_path["equivalent_conicity"], by_name["equivalent_conicity"]);
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn implausible_material_is_rejected_naming_the_key() {
    let d = tmp("modulus");
    let case = d.join("soft.toml");
    std::fs::write(&case, "[materials]\nwheel = { youngs_modulus = \"210 Pa\" }\n[hertz]\nnormal_load = \"10 kN\"\ncurvature_a = 1\ncurvature_b = 2\n").unwrap();
    fails_with(
        &["hertz", case.to_str().unwrap()],
        &d,
        &["soft.toml", "[materials] wheel.youngs_modulus"],
    );
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn cant_and_profile_keys_that_would_be_ignored_are_errors() {
    let d = tmp("ignored");
    let ws = "[wheelset]\nprofile = \"S1002\"\nflange_back_distance = \"1360 mm\"\nnominal_radius = \"460 mm\"\n";
    // The built-in UIC60 already holds 1:40 (docs/profiles.md): 1:20 cannot be honoured silently.
    let case = d.join("cant20.toml");
    std::fs::write(
        &case,
        format!("{ws}[track]\nprofile = \"UIC60\"\ngauge = \"1435 mm\"\nrail_inclination = \"1:20\"\n"),
    )
    .unwrap();
    fails_with(
        &["geometry", case.to_str().unwrap()],
        &d,
        &["cant20.toml", "[track] rail_inclination", "profile_is_canted"],
    );
    // A cant away from the track centre is not a rail inclination.
    let case = d.join("negative.toml");
    std::fs::write(
        &case,
        format!("{ws}[track]\nprofile = \"UIC60\"\ngauge = \"1435 mm\"\nrail_inclination = \"-25 mrad\"\n"),
    )
    .unwrap();
    fails_with(
        &["geometry", case.to_str().unwrap()],
        &d,
        &["negative.toml", "[track] rail_inclination"],
    );
    // `profile` next to both per-side profiles would be unused.
    let case = d.join("three.toml");
    std::fs::write(
        &case,
        "[wheelset]\nprofile = \"S1002\"\nleft_profile = \"S1002\"\nright_profile = \"S1002\"\nflange_back_distance = \"1360 mm\"\nnominal_radius = \"460 mm\"\n[track]\nprofile = \"UIC60\"\ngauge = \"1435 mm\"\n",
    )
    .unwrap();
    fails_with(
        &["geometry", case.to_str().unwrap()],
        &d,
        &["three.toml", "[wheelset] profile"],
    );
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn geometry_json_records_its_inputs() {
    let v = json(&run_out(
        "inputs",
        &["geometry", "examples/mbench_s1002_uic60.toml", "--json"],
    ));
    let i = &v["inputs"];
    // the example file's values, in SI
    assert_eq!(i["gauge"].as_f64().unwrap(), 1.435);
    assert_eq!(i["flange_back_distance"].as_f64().unwrap(), 1.36);
    assert!((i["rail_inclination"].as_f64().unwrap() - (1.0f64 / 40.0).atan()).abs() < 1e-15);
    // the benchmark rail already holds its cant: nothing is applied on top
    assert_eq!(i["rail_rotation_applied"].as_f64().unwrap(), 0.0);
    assert!(v["fit"]["clearance"].as_f64().unwrap() > 0.0);
}

#[test]
fn creep_json_is_one_object_per_evaluation_with_the_specified_keys() {
    let d = tmp("creep-json");
    let out = d.join("out");
    let o = run(&[
        "creep",
        "examples/thesis_ex1_creep.toml",
        "--json",
        "--out",
        out.to_str().unwrap(),
    ]);
    let v = json(&o);
    let arr = v.as_array().expect("an array");
    // four models × 101 points
    assert_eq!(arr.len(), 4 * 101);
    for e in arr {
        for k in ["xi", "eta", "phi", "fx", "fy", "mu_n"] {
            assert!(e[k].is_number(), "missing {k}: {e}");
        }
        assert!(e["model"].is_string());
        // η = φ = 0: Mz = f12 η = 0 is known for the Kalker-based models; Polach has none
        if e["model"] == "polach" {
            assert!(e["mz"].is_null(), "{e}");
        } else {
            assert!(e["mz"].is_number(), "{e}");
        }
        // never above μN for the saturating models (a small allowance for FASTSIM's grid)
        if e["model"] != "linear" {
            let f = e["fx"].as_f64().unwrap().hypot(e["fy"].as_f64().unwrap());
            assert!(f <= e["mu_n"].as_f64().unwrap() * (1.0 + 1e-12), "{e}");
        }
    }
    for f in [
        "creep.csv",
        "creep.svg",
        "creep_components.svg",
        "traction_map.svg",
        "traction_map.csv",
    ] {
        assert!(out.join(f).is_file(), "{f} not written");
    }
    let csv = std::fs::read_to_string(out.join("creep.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 4 * 101);
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn bad_creep_cases_name_the_key_and_write_nothing() {
    let d = tmp("creep-bad");
    let out = d.join("out");
    let patch = "[patch]\na = \"6 mm\"\nb = \"4 mm\"\nnormal_load = \"100 kN\"\n";
    for (name, body, needles) in [
        (
            "model.toml",
            "[creep]\nfriction = 0.3\nmodels = [\"linear\", \"fastsm\"]\n",
            vec!["model.toml", "[creep] models[1]", "fastsm", "fastsim"],
        ),
        (
            "swept_twice.toml",
            "[creep]\nfriction = 0.3\nxi = 0.001\n[creep.sweep]\ncreepage = \"xi\"\nfrom = 0\nto = 0.01\n",
            vec!["swept_twice.toml", "[creep] xi", "swept"],
        ),
        (
            "which.toml",
            "[creep]\nfriction = 0.3\n[creep.sweep]\ncreepage = \"zeta\"\nfrom = 0\nto = 0.01\n",
            vec!["which.toml", "[creep.sweep] creepage", "zeta"],
        ),
        (
            "mu.toml",
            "[creep]\nfriction = -0.3\n",
            vec!["mu.toml", "[creep] friction"],
        ),
        (
            "phi_unit.toml",
            "[creep]\nfriction = 0.3\nphi = \"2 mm\"\n",
            vec!["phi_unit.toml", "[creep] phi"],
        ),
        (
            "grid.toml",
            "[creep]\nfriction = 0.3\n[creep.fastsim]\nnx = 0\n",
            vec!["grid.toml", "[creep.fastsim]"],
        ),
        (
            "ignored_map.toml",
            "[creep]\nfriction = 0.3\nmodels = [\"linear\"]\n[creep.traction_map]\nxi = 0.001\n",
            vec!["ignored_map.toml", "[creep.traction_map]", "fastsim", "ignored"],
        ),
        (
            "ignored_polach.toml",
            "[creep]\nfriction = 0.3\nmodels = [\"heuristic\"]\n[creep.polach]\nk_a = 0.5\n",
            vec!["ignored_polach.toml", "[creep.polach]", "polach"],
        ),
        (
            "huge.toml",
            "[creep]\nfriction = 0.3\nxi = 1e308\n",
            vec!["huge.toml", "[creep] xi", "beyond"],
        ),
        (
            "work.toml",
            "[creep]\nfriction = 0.3\nmodels = [\"fastsim\"]\n[creep.sweep]\ncreepage = \"xi\"\nfrom = 0\nto = 0.01\npoints = 100000\n[creep.fastsim]\nnx = 2000\nny = 2000\n",
            vec!["work.toml", "[creep.sweep] points", "[creep.fastsim]"],
        ),
        (
            "sweep_end.toml",
            "[creep]\nfriction = 0.3\n[creep.sweep]\ncreepage = \"phi\"\nfrom = 0\nto = \"4e9 1/m\"\n",
            vec!["sweep_end.toml", "[creep.sweep] to", "beyond"],
        ),
        (
            "map_range.toml",
            "[creep]\nfriction = 0.3\n[creep.traction_map]\nxi = 1e7\n",
            vec!["map_range.toml", "[creep.traction_map] xi", "beyond"],
        ),
        (
            "geometry_section.toml",
            "[creep]\nfriction = 0.3\n[geometry]\nshift_max = \"5 mm\"\n",
            vec!["geometry_section.toml", "[geometry]", "not used"],
        ),
        (
            "bound.toml",
            "[creep]\nfriction = 0.3\nmodels = [\"fastsim\"]\n[creep.fastsim]\nbound = \"hertz\"\n",
            vec!["bound.toml", "[creep.fastsim] bound", "elliptic"],
        ),
        (
            "weighting.toml",
            "[creep]\nfriction = 0.3\nmodels = [\"fastsim\"]\n[creep.fastsim]\nweighting = \"kalker\"\n",
            vec!["weighting.toml", "[creep.fastsim] weighting", "separate"],
        ),
    ] {
        let case = d.join(name);
        std::fs::write(&case, format!("{patch}{body}")).unwrap();
        fails_with(
            &["creep", case.to_str().unwrap(), "--out", out.to_str().unwrap()],
            &d,
            &needles,
        );
        assert!(!out.exists(), "{name}: nothing may be written on error");
    }
    // no patch at all
    let case = d.join("nopatch.toml");
    std::fs::write(&case, "[creep]\nfriction = 0.3\n").unwrap();
    fails_with(&["creep", case.to_str().unwrap()], &d, &["nopatch.toml", "[patch]"]);
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn creep_single_point_from_a_given_patch_with_spin() {
    let d = tmp("creep-one");
    let case = d.join("one.toml");
    std::fs::write(
        &case,
        "[patch]\na = \"6 mm\"\nb = \"4 mm\"\nnormal_load = \"100 kN\"\n[creep]\nfriction = 0.3\nxi = 0.001\neta = -0.0005\nphi = \"0.2 1/m\"\nmodels = [\"linear\", \"fastsim\"]\n",
    )
    .unwrap();
    let o = run(&[
        "creep",
        case.to_str().unwrap(),
        "--json",
        "--out",
        d.join("out").to_str().unwrap(),
    ]);
    let v = json(&o);
    let arr = v.as_array().unwrap();
    assert_eq!(arr.len(), 2);
    // linear with spin: Mz = c³GC23η − c⁴GC33φ with C33 from our computed table (a/b = 1.5 is inside it)
    assert_eq!(arr[0]["model"], "linear");
    assert!(arr[0]["mz"].is_number());
    assert!(arr[1]["mz"].is_number());
    assert_eq!(arr[1]["phi"].as_f64().unwrap(), 0.2);
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn creep_traction_map_default_point_and_case_insensitive_options() {
    // a symmetric φ sweep: the map point must not be the zero creepage at its middle
    let d = tmp("creep-map");
    let case = d.join("spin.toml");
    std::fs::write(
        &case,
        "[patch]\na = \"6 mm\"\nb = \"4 mm\"\nnormal_load = \"100 kN\"\n[creep]\nfriction = 0.3\nmodels = [\"fastsim\"]\n[creep.sweep]\ncreepage = \"phi\"\nfrom = \"-4 1/m\"\nto = \"2 1/m\"\npoints = 5\n[creep.fastsim]\nnx = 10\nny = 10\n",
    )
    .unwrap();
    let out = d.join("out");
    let o = run(&["creep", case.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let svg = std::fs::read_to_string(out.join("traction_map.svg")).unwrap();
    assert!(svg.contains("φ = -2 1/m"), "map title should show φ = −2 (half of −4)");
    // with a [creep.traction_map] that sets only η, the swept φ still takes that default
    std::fs::write(
        &case,
        std::fs::read_to_string(&case).unwrap() + "[creep.traction_map]\neta = 0.001\n",
    )
    .unwrap();
    let o = run(&["creep", case.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let svg = std::fs::read_to_string(out.join("traction_map.svg")).unwrap();
    assert!(svg.contains("η = 0.001, φ = -2 1/m"), "map title");
    // a sweep that does not pass through zero: its middle; option names in any case
    std::fs::write(
        &case,
        "[patch]\na = \"6 mm\"\nb = \"4 mm\"\nnormal_load = \"100 kN\"\n[creep]\nfriction = 0.3\nmodels = [\"FastSim\"]\n[creep.sweep]\ncreepage = \"XI\"\nfrom = 0.006\nto = 0.01\npoints = 3\n[creep.fastsim]\nnx = 10\nny = 10\nbound = \"Elliptic\"\n",
    )
    .unwrap();
    let o = run(&["creep", case.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let svg = std::fs::read_to_string(out.join("traction_map.svg")).unwrap();
    assert!(svg.contains("ξ = 0.008"), "map at the middle of 0.006 … 0.01");
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn every_shipped_example_runs_with_its_command() {
    // the command of a case file: [contact] → contact, [creep] → creep, [curving] → curve, [wheelset] → geometry, [hertz] → hertz
    let mut n = 0;
    for entry in std::fs::read_dir(repo().join("examples")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().and_then(|e| e.to_str()) != Some("toml") {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        // the [fem] examples run in fem_cli.rs, which checks each one's
        // claims, and the [batch] study files in batch_cli.rs and reproduce
        if text.contains("\n[fem]") || text.contains("\n[batch]") {
            continue;
        }
        let command = if text.contains("[contact]") {
            "contact"
        } else if text.contains("[creep]") {
            "creep"
        } else if text.contains("[curving]") {
            "curve"
        } else if text.contains("[wheelset]") {
            "geometry"
        } else {
            "hertz"
        };
        let name = path.file_stem().unwrap().to_string_lossy().into_owned();
        let o = run_out(&format!("ex-{name}"), &[command, path.to_str().unwrap(), "--json"]);
        let v = json(&o);
        assert!(!v.is_null(), "{name}");
        n += 1;
    }
    assert!(n >= 5, "only {n} examples found");
}

/// non_finite_results_are_refused_or_finite (issue #14, first two items)
///
/// Source: the output contract (README: every number printed is finite;
/// a failure names the input). `hertz` with `normal_load = 1e300` overflowed
/// f22 = c⁴ G C33 to inf and printed it with exit 0: now exit 1 naming
/// `[hertz] normal_load`, nothing written. A load of 1e9 N on the Example #1
/// bodies gives p0 = 28.8 GPa = 0.36 G (Hertz's closed form scales p0 with
/// N^(1/3): 104 ksi at 3500 lbf × (1e9 N / 15 569 N)^(1/3)): a warning
/// naming the key. `contact` rolling with ξ = 5e-324 printed Fx = NaN
/// (null in JSON): now finite and ≤ 0 (the force opposes the slip).
#[test]
fn non_finite_results_are_refused_or_finite() {
    let d = tmp("non_finite");
    std::fs::create_dir_all(&d).unwrap();
    let base = std::fs::read_to_string(repo().join("examples/thesis_ex1_hertz.toml")).unwrap();
    assert!(base.contains("normal_load = \"3500 lbf\""));
    let huge = d.join("huge.toml");
    std::fs::write(&huge, base.replace("normal_load = \"3500 lbf\"", "normal_load = 1e300")).unwrap();
    let out = d.join("huge_out");
    fails_with(
        &["hertz", huge.to_str().unwrap(), "--out", out.to_str().unwrap()],
        &d,
        &["[hertz] normal_load", "overflows"],
    );
    assert!(!out.exists(), "nothing is written on failure");
    let large = d.join("large.toml");
    std::fs::write(
        &large,
        base.replace("normal_load = \"3500 lbf\"", "normal_load = \"1e9 N\""),
    )
    .unwrap();
    let o = run(&[
        "hertz",
        large.to_str().unwrap(),
        "--out",
        d.join("large_out").to_str().unwrap(),
    ]);
    assert!(o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("warning") && err.contains("[hertz] normal_load") && err.contains("small-strain"),
        "{err}"
    );
    // the exact theory with a subnormal creepage
    let exact = std::fs::read_to_string(repo().join("examples/thesis_ex1_exact.toml")).unwrap();
    assert!(exact.contains("\nxi = 0.001\n"));
    let tiny = d.join("tiny.toml");
    std::fs::write(&tiny, exact.replace("\nxi = 0.001\n", "\nxi = 5e-324\n")).unwrap();
    let v = json(&run(&[
        "contact",
        tiny.to_str().unwrap(),
        "--json",
        "--out",
        d.join("tiny_out").to_str().unwrap(),
    ]));
    for key in ["fx", "fy", "mz", "n", "area", "p_max"] {
        assert!(v[key].as_f64().is_some_and(f64::is_finite), "{key} = {}", v[key]);
    }
    assert!(v["fx"].as_f64().unwrap() <= 0.0);
    std::fs::remove_dir_all(&d).unwrap();
}

/// profile_outputs_and_negative_smoothing (issue #14)
///
/// Source: the command-line contract (docs/case-files.md). `profile
/// circ_r100.prr` and `profile circ_r100.prw` (a rail and a wheel of the
/// same stem) wrote into the same `out/circ_r100/`, the second replacing
/// the first: now `out/circ_r100.prr/` and `out/circ_r100.prw/`. And
/// `--smoothing "-1 mm"` was refused by the argument parser as an unknown
/// option: now the value reaches the check, which refuses a negative
/// length by name.
#[test]
fn profile_outputs_and_negative_smoothing() {
    let d = tmp("profile_folders");
    std::fs::create_dir_all(&d).unwrap();
    for f in ["circ_r100.prr", "circ_r100.prw"] {
        let path = repo().join("data/profiles").join(f);
        let o = bin()
            .current_dir(&d)
            .args(["profile", path.to_str().unwrap()])
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    for f in ["circ_r100.prr", "circ_r100.prw"] {
        let folder = d.join("out").join(f);
        assert!(folder.is_dir(), "{} missing", folder.display());
        assert!(std::fs::read_dir(&folder).unwrap().count() > 0);
    }
    let rail = repo().join("data/profiles/circ_r100.prr");
    fails_with(
        &["profile", rail.to_str().unwrap(), "--smoothing", "-1 mm"],
        &d,
        &["--smoothing", "≥ 0"],
    );
    std::fs::remove_dir_all(&d).unwrap();
}

/// geometry_warns_at_the_flange_tip (issue #14)
///
/// Source: the S1002 profile (data/profiles/MBench_S1002_v3.prw): its
/// flange flank falls from 70° at the flange root to 0° on the rounded
/// flange top, which a rigid wheelset shifted by 50 mm reaches (the table
/// ran on to dz = 13.7 mm without a word). The warning names the key that
/// extends the table on each side; the shipped ±12 mm table (contact angle
/// 38.5° at 12 mm, on the flank) gives none.
#[test]
fn geometry_warns_at_the_flange_tip() {
    let d = tmp("flange_tip");
    std::fs::create_dir_all(&d).unwrap();
    let text = std::fs::read_to_string(repo().join("examples/mbench_s1002_uic60.toml")).unwrap();
    assert!(text.contains("shift_min = \"-12 mm\"") && text.contains("shift_max = \"12 mm\""));
    let profiles = repo().join("data/profiles");
    let wide = text
        .replace("shift_min = \"-12 mm\"", "shift_min = \"-50 mm\"")
        .replace("shift_max = \"12 mm\"", "shift_max = \"50 mm\"")
        .replace("../data/profiles", profiles.to_str().unwrap());
    let case = d.join("wide.toml");
    std::fs::write(&case, wide).unwrap();
    let o = run(&[
        "geometry",
        case.to_str().unwrap(),
        "--out",
        d.join("wide_out").to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    for key in ["[geometry] shift_max", "[geometry] shift_min"] {
        assert!(
            err.lines()
                .any(|l| l.starts_with("warning:") && l.contains(key) && l.contains("flange tip")),
            "no flange-tip warning naming {key}: {err}"
        );
    }
    let o = run_out("flange_tip_default", &["geometry", "examples/mbench_s1002_uic60.toml"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!err.contains("flange tip"), "{err}");
    std::fs::remove_dir_all(&d).unwrap();
}

/// coarse_grids_are_warned_about (issue #14)
///
/// Source: measured convergence of FASTSIM against Kalker's linear theory
/// (a second method) on the thesis' Example #1 contact at ξ = 1e-5:
/// Fx(FASTSIM)/Fx(linear) = 1.5000, 1.1250, 1.0312, 1.0139, 1.0050 at
/// 1, 2, 4, 6, 10 cells per axis, i.e. 1 + 1/(2n²); a 1 × 1 grid was
/// accepted without a word. And a contact table of 50 mm steps (one row
/// per wheel flange, the S1002/UIC60 tread jumps 0.21 and 4.85 mm from the
/// centre between rows) likewise. Both now warn, naming the key.
#[test]
fn coarse_grids_are_warned_about() {
    let d = tmp("coarse");
    std::fs::create_dir_all(&d).unwrap();
    let creep = std::fs::read_to_string(repo().join("examples/thesis_ex1_creep.toml")).unwrap();
    assert!(creep.contains("[creep.fastsim]\nnx = 50\nny = 50\n"));
    let case = d.join("fastsim1.toml");
    std::fs::write(
        &case,
        creep.replace(
            "[creep.fastsim]\nnx = 50\nny = 50\n",
            "[creep.fastsim]\nnx = 1\nny = 50\n",
        ),
    )
    .unwrap();
    let o = run(&["creep", case.to_str().unwrap(), "--out", d.join("c").to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(
        err.contains("warning") && err.contains("[creep.fastsim] nx") && err.contains("+50 %"),
        "{err}"
    );
    assert!(!err.contains("[creep.fastsim] ny"), "50 cells are not coarse: {err}");
    let geometry = std::fs::read_to_string(repo().join("examples/mbench_s1002_uic60.toml")).unwrap();
    assert!(geometry.contains("shift_step = \"0.1 mm\""));
    let profiles = repo().join("data/profiles");
    let case = d.join("step50.toml");
    std::fs::write(
        &case,
        geometry
            .replace("shift_step = \"0.1 mm\"", "shift_step = \"6 mm\"")
            .replace("../data/profiles", profiles.to_str().unwrap()),
    )
    .unwrap();
    let o = run(&[
        "geometry",
        case.to_str().unwrap(),
        "--out",
        d.join("g").to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(
        err.contains("warning") && err.contains("[geometry] shift_step"),
        "{err}"
    );
    std::fs::remove_dir_all(&d).unwrap();
}

/// The names in a folder (hidden ones included), sorted.
fn entries(dir: &std::path::Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// `wheelrail ARGS --out OUT` in the repository, with extra environment variables.
fn run_into(args: &[String], out: &std::path::Path, env: &[(&str, &str)]) -> Output {
    let mut c = bin();
    c.current_dir(repo()).args(args).arg("--out").arg(out);
    for (k, v) in env {
        c.env(k, v);
    }
    c.output().unwrap()
}

/// Runs `args` into `out` expecting the exit status 1, no panic and every
/// needle in stderr.
fn fails_into(args: &[String], out: &std::path::Path, env: &[(&str, &str)], needles: &[&str]) {
    let o = run_into(args, out, env);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{args:?} {env:?}: {err}");
    assert!(!err.contains("panicked"), "{err}");
    for n in needles {
        assert!(err.contains(n), "{args:?} {env:?}: '{n}' not in {err}");
    }
}

/// An earlier output set in `out`: each file replaced by a line naming it
/// (so a file a failed run replaced is seen), a foreign file `notes.txt`.
/// Returns the names and contents to compare with.
fn mark_previous_set(out: &std::path::Path) -> Vec<(String, Vec<u8>)> {
    for name in entries(out) {
        std::fs::write(out.join(&name), format!("previous set: {name}\n")).unwrap();
    }
    std::fs::write(out.join("notes.txt"), "a user's notes, not ours\n").unwrap();
    entries(out)
        .into_iter()
        .map(|n| {
            let c = if out.join(&n).is_file() {
                std::fs::read(out.join(&n)).unwrap()
            } else {
                Vec::new()
            };
            (n, c)
        })
        .collect()
}

fn assert_unchanged(out: &std::path::Path, before: &[(String, Vec<u8>)], what: &str) {
    let names: Vec<&String> = before.iter().map(|(n, _)| n).collect();
    let now = entries(out);
    assert_eq!(
        now.iter().collect::<Vec<_>>(),
        names,
        "{what}: entries of {}",
        out.display()
    );
    for (n, c) in before {
        if out.join(n).is_file() {
            let now = std::fs::read(out.join(n)).unwrap();
            assert!(&now == c, "{what}: {n} was replaced (it holds {} bytes)", now.len());
        }
    }
}

/// output_sets_are_whole_or_none (issue #14)
///
/// Source: the output contract (README; docs/case-files.md, "Outputs"): a
/// run writes its whole set of files or none, and touches nothing else in
/// the folder. Before, a run failing on a full disk (a 100 KB tmpfs as
/// `--out`) left part of its set behind (2 of 5 files of `creep`), and
/// the files written before the failure replaced those of the earlier run.
/// Two failures are injected for every command that writes a folder
/// (`reproduce`: in `reproduce_writes_the_report`):
/// * a folder standing where the set's last file goes: every other file is
///   written before that one fails;
/// * a full disk: `WHEELRAIL_FAIL_WRITE_AFTER=1` makes the second file of
///   a set fail with "No space left on device" (docs/errors.md), into a
///   folder holding an earlier set and into a new folder.
///
/// Each time: exit 1 with a message naming the file; the earlier set (each
/// file marked with its name), a foreign file and the folder in the way
/// are as they were, and no temporary folder is left; a new folder is not
/// created.
#[test]
fn output_sets_are_whole_or_none() {
    let d = tmp("whole_sets");
    let curve = d.join("curve2.toml");
    let text = std::fs::read_to_string(repo().join("examples/mbench_curving.toml")).unwrap();
    assert!(text.contains("points = 30"));
    std::fs::write(&curve, text.replace("points = 30", "points = 2")).unwrap();
    let s = |v: &[&str]| -> Vec<String> { v.iter().map(|x| x.to_string()).collect() };
    let commands: Vec<(&str, Vec<String>, &str)> = vec![
        (
            "hertz",
            s(&["hertz", "examples/thesis_ex1_hertz.toml"]),
            "hertz_pressure.svg",
        ),
        (
            "creep",
            s(&["creep", "examples/thesis_ex1_creep.toml"]),
            "traction_map.csv",
        ),
        (
            "geometry",
            s(&["geometry", "examples/mbench_s1002_uic60.toml"]),
            "geometry.svg",
        ),
        (
            "contact",
            s(&["contact", "examples/thesis_ex1_exact.toml"]),
            "traction.svg",
        ),
        ("curve", s(&["curve", curve.to_str().unwrap()]), "curve_lv.svg"),
        ("profile", s(&["profile", "UIC60"]), "UIC60.svg"),
    ];
    for (name, args, last) in &commands {
        let out = d.join(name).join("out");
        let o = run_into(args, &out, &[]);
        assert!(o.status.success(), "{name}: {}", String::from_utf8_lossy(&o.stderr));
        assert!(out.join(last).is_file(), "{name}: {last} is written");
        let before = mark_previous_set(&out);
        // a folder where the last file goes
        std::fs::remove_file(out.join(last)).unwrap();
        std::fs::create_dir(out.join(last)).unwrap();
        std::fs::write(out.join(last).join("keep.txt"), "in the way\n").unwrap();
        let before: Vec<(String, Vec<u8>)> = before
            .into_iter()
            .map(|(n, c)| if n == *last { (n, Vec::new()) } else { (n, c) })
            .collect();
        fails_into(args, &out, &[], &[last]);
        assert_unchanged(&out, &before, &format!("{name}, a folder in the way"));
        assert!(
            out.join(last).join("keep.txt").is_file(),
            "{name}: the folder in the way is kept"
        );
        std::fs::remove_dir_all(out.join(last)).unwrap();
        let before: Vec<(String, Vec<u8>)> = before.into_iter().filter(|(n, _)| n != last).collect();
        // a full disk, over the earlier set and into a new folder
        let full = [("WHEELRAIL_FAIL_WRITE_AFTER", "1")];
        fails_into(args, &out, &full, &["No space left on device"]);
        assert_unchanged(&out, &before, &format!("{name}, full disk"));
        assert_eq!(entries(&d.join(name)), ["out"], "{name}: nothing beside the folder");
        let new = d.join(name).join("new");
        fails_into(args, &new, &full, &["No space left on device"]);
        assert!(!new.exists(), "{name}: a failed run creates no folder");
        assert_eq!(entries(&d.join(name)), ["out"], "{name}: nothing beside the folder");
    }
    std::fs::remove_dir_all(&d).unwrap();
}

/// an_unlabelled_rail_used_as_a_wheel_is_warned_about (issue #14)
///
/// Source: the shape of the profile (docs/profiles.md, "Kind"): a rail's
/// crowned head has its highest point inside, above both ends; a wheel's
/// lowest point (the flange tip) is inside, below both ends. The rail crown
/// of examples/rail_crown_r300.csv without its `# kind = rail` line was
/// accepted as a wheel without a word. Now a warning names the key and the
/// file and says how to label it; once, though both wheels use it; none
/// when the file says `# kind = wheel`, or when it is used as a rail.
#[test]
fn an_unlabelled_rail_used_as_a_wheel_is_warned_about() {
    let d = tmp("unlabelled");
    let crown = std::fs::read_to_string(repo().join("examples/rail_crown_r300.csv")).unwrap();
    assert!(crown.contains("# kind = rail\n"));
    std::fs::write(d.join("crown.csv"), crown.replace("# kind = rail\n", "")).unwrap();
    std::fs::write(
        d.join("labelled.csv"),
        crown.replace("# kind = rail\n", "# kind = wheel\n"),
    )
    .unwrap();
    let case = |wheel: &str, rail: &str| -> String {
        format!("[wheelset]\nprofile = \"{wheel}\"\nflange_back_distance = \"1360 mm\"\nnominal_radius = \"460 mm\"\n[track]\nprofile = \"{rail}\"\ngauge = \"1435 mm\"\nrail_inclination = \"1:40\"\nprofile_is_canted = true\n")
    };
    let stderr = |name: &str, text: String| -> String {
        let path = d.join(name);
        std::fs::write(&path, text).unwrap();
        let o = bin()
            .current_dir(&d)
            .args([
                "geometry",
                path.to_str().unwrap(),
                "--out",
                d.join("out").to_str().unwrap(),
            ])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr).to_string();
        assert!(!err.contains("panicked"), "{err}");
        err
    };
    let err = stderr("as_wheel.toml", case("crown.csv", "UIC60"));
    let warnings: Vec<&str> = err
        .lines()
        .filter(|l| l.starts_with("warning:") && l.contains("crown.csv"))
        .collect();
    assert_eq!(warnings.len(), 1, "one warning: {err}");
    for needle in [
        "as_wheel.toml",
        "[wheelset] profile",
        "rail",
        "# kind = wheel",
        "[track]",
    ] {
        assert!(warnings[0].contains(needle), "'{needle}' not in {}", warnings[0]);
    }
    let err = stderr("labelled.toml", case("labelled.csv", "UIC60"));
    assert!(!err.contains("declares no kind"), "{err}");
    let err = stderr("as_rail.toml", case("S1002", "crown.csv"));
    assert!(!err.contains("declares no kind"), "{err}");
    std::fs::remove_dir_all(&d).unwrap();
}

/// The contract every message of a bad input meets (docs/errors.md): exit
/// 1, no panic, the needles (the key), no number of more than 6
/// significant digits (no run of 8 or more digits: 1e300 printed whole is
/// 301), no Rust type name, no sentence twice, and no output folder.
fn check_message(name: &str, args: &[String], cwd: &std::path::Path, out: &std::path::Path, needles: &[&str]) {
    let o = bin()
        .current_dir(cwd)
        .args(args)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr).to_string();
    assert_eq!(o.status.code(), Some(1), "{name}: {err}");
    assert!(!err.contains("panicked"), "{name}: {err}");
    for n in needles {
        assert!(err.contains(n), "{name}: '{n}' not in {err}");
    }
    let longest_digits = err
        .split(|c: char| !c.is_ascii_digit())
        .map(str::len)
        .max()
        .unwrap_or(0);
    assert!(longest_digits < 8, "{name}: a number printed in full: {err}");
    for rust in [
        "usize",
        "f64",
        "enum",
        "struct",
        "RawQuantity",
        "CreepForces",
        "Some(",
        "{ fx",
        "sequence",
    ] {
        assert!(!err.contains(rust), "{name}: Rust's '{rust}' in {err}");
    }
    let error = err.lines().find(|l| l.starts_with("error:")).unwrap_or_default();
    let parts: Vec<&str> = error
        .split([':', ';'])
        .map(str::trim)
        .filter(|p| p.len() > 20)
        .collect();
    for (i, p) in parts.iter().enumerate() {
        assert!(!parts[i + 1..].contains(p), "{name}: '{p}' twice in {error}");
    }
    assert!(!out.exists(), "{name}: nothing may be written");
}

/// messages_are_short_keyed_and_plain (issue #14)
///
/// Source: the message contract (README; docs/errors.md): numbers with
/// 4–6 significant digits, the key of every failing input or solver
/// option named, no Rust type names, no sentence repeated. Each case is one
/// of issue #14's, with what it printed before:
/// * hertz `normal_load = 5e-324`: N printed with 324 digits;
/// * creep `friction = 1e300`: μ printed with 301 digits;
/// * contact `[contact.solver] tolerance = 1e-30`: "residual
///   0.0000000000000867… > tolerance 0.000…1", no key;
/// * contact `[contact.solver] max_iterations = 1`: no key;
/// * contact `[contact.profiles] max_gap = "1e-9 m"`: "no contact: the gap
///   nowhere falls below the approach 1.6898669246283307e-4 m", no key;
/// * curve `[curving.solver] max_iterations = 1`: no key;
/// * hertz `normal_load = true`: "untagged enum RawQuantity";
/// * creep `[creep.sweep] points = -1`: "expected usize";
/// * creep `[patch] a = 1e300`: "CreepForces { fx: NaN, … }", no key;
/// * creep `[patch] normal_load = 1e300` with the exact model: "residual inf";
/// * creep `[creep.exact] nx = ny = 2`: the grid-edge sentence twice, no key.
#[test]
fn messages_are_short_keyed_and_plain() {
    let d = tmp("messages");
    let example = |name: &str| std::fs::read_to_string(repo().join("examples").join(name)).unwrap();
    let replaced = |name: &str, from: &str, to: &str| -> String {
        let text = example(name);
        assert!(text.contains(from), "{from} not in {name}");
        text.replacen(from, to, 1)
    };
    let patch = |body: &str| format!("[patch]\n{body}\n[creep]\nfriction = 0.3\nxi = 0.001\n");
    let exact_only = replaced(
        "thesis_ex1_creep.toml",
        "models = [\"linear\", \"heuristic\", \"fastsim\", \"polach\"]",
        "models = [\"exact\"]",
    )
    .replace("[creep.fastsim]\nnx = 50\nny = 50\n", "")
    .replace("[creep.traction_map]\nxi = 0.002\n", "");
    let cases: Vec<(&str, &str, String, Vec<&str>)> = vec![
        (
            "hertz_tiny_load",
            "hertz",
            replaced(
                "thesis_ex1_hertz.toml",
                "normal_load = \"3500 lbf\"",
                "normal_load = 5e-324",
            ),
            vec!["[hertz]", "5e-324"],
        ),
        (
            "creep_huge_friction",
            "creep",
            replaced("thesis_ex1_creep.toml", "friction = 0.65", "friction = 1e300"),
            vec!["[creep] friction", "1e300"],
        ),
        (
            "contact_tolerance",
            "contact",
            example("thesis_ex1_exact.toml") + "[contact.solver]\ntolerance = 1e-30\n",
            vec!["[contact.solver] tolerance", "1e-30"],
        ),
        (
            "contact_max_iterations",
            "contact",
            example("thesis_ex1_exact.toml") + "[contact.solver]\nmax_iterations = 1\n",
            vec!["[contact.solver]", "max_iterations (now 1)"],
        ),
        (
            "contact_max_gap",
            "contact",
            replaced(
                "mbench_exact.toml",
                "side = \"left\"\n",
                "side = \"left\"\nmax_gap = \"1e-9 m\"\n",
            ),
            vec!["[contact.profiles] max_gap", "1e-9 m"],
        ),
        (
            "curve_max_iterations",
            "curve",
            replaced("mbench_curving.toml", "points = 30", "points = 2") + "[curving.solver]\nmax_iterations = 1\n",
            vec!["[curving.solver] max_iterations = 1"],
        ),
        (
            "quantity_type",
            "hertz",
            replaced(
                "thesis_ex1_hertz.toml",
                "normal_load = \"3500 lbf\"",
                "normal_load = true",
            ),
            vec!["line", "a number (SI) or a string \"value unit\""],
        ),
        (
            "count_type",
            "creep",
            replaced("thesis_ex1_creep.toml", "points = 101", "points = -1"),
            vec!["line", "a whole number ≥ 0"],
        ),
        (
            "huge_patch",
            "creep",
            patch("a = 1e300\nb = \"4 mm\"\nnormal_load = \"100 kN\""),
            vec!["[patch] a", "1e300"],
        ),
        (
            "huge_patch_load",
            "creep",
            patch("a = \"6 mm\"\nb = \"4 mm\"\nnormal_load = 1e300") + "models = [\"exact\"]\n",
            vec!["[patch] normal_load", "1e300"],
        ),
        (
            "exact_grid",
            "creep",
            exact_only + "[creep.exact]\nnx = 2\nny = 2\n",
            vec!["[creep.exact]", "2 × 2", "grid edge"],
        ),
    ];
    for (name, command, text, needles) in cases {
        let case = d.join(format!("{name}.toml"));
        std::fs::write(&case, text).unwrap();
        let args = [command.to_string(), case.to_str().unwrap().to_string()];
        check_message(name, &args, &d, &d.join(format!("{name}_out")), &needles);
    }
    std::fs::remove_dir_all(&d).unwrap();
}

/// every_class_of_bad_input_exits_1_naming_its_key (docs/errors.md)
///
/// Source: docs/errors.md, one case per class of bad input it lists (the
/// classes of messages_are_short_keyed_and_plain, the curving range and
/// the output failures are in their own tests): each exits 1, names the
/// file and what to change, meets the message contract of
/// `check_message` and writes no output folder. The command line itself
/// is clap's: a missing argument exits 2.
#[test]
fn every_class_of_bad_input_exits_1_naming_its_key() {
    let d = tmp("classes");
    let hertz = "[hertz]\nnormal_load = \"3500 lbf\"\nbody1 = { radius_rolling = \"16.5 in\", radius_lateral = \"inf\" }\nbody2 = { radius_rolling = \"inf\", radius_lateral = \"10 in\" }\n";
    let with_load = |load: &str| hertz.replace("normal_load = \"3500 lbf\"", &format!("normal_load = {load}"));
    let wheelset = "[wheelset]\nprofile = \"S1002\"\nflange_back_distance = \"1360 mm\"\nnominal_radius = \"460 mm\"\n";
    let track =
        "[track]\nprofile = \"UIC60\"\ngauge = \"1435 mm\"\nrail_inclination = \"1:40\"\nprofile_is_canted = true\n";
    std::fs::write(
        d.join("bad_rail.csv"),
        "# kind = rail\n-30, -2\n-10, -0.2\n0, 0\n10, -0.2x\n30, -2\n",
    )
    .unwrap();
    let cases: Vec<(&str, &str, String, Vec<&str>)> = vec![
        ("unknown_key", "hertz", "[hertz]\nnormal_lod = 1\n".into(), vec!["line 2", "normal_lod", "normal_load"]),
        ("syntax", "hertz", "[hertz]\nnormal_load = \n".into(), vec!["line 2"]),
        ("wrong_dimension", "hertz", with_load("\"3500 mm\""), vec!["[hertz] normal_load", "a force [N] was expected"]),
        ("unknown_unit", "hertz", with_load("\"3500 lbs\""), vec!["[hertz] normal_load", "'lbs'", "lbf"]),
        ("out_of_range", "hertz", with_load("-5"), vec!["[hertz] normal_load", "positive", "-5"]),
        (
            "implausible_material",
            "hertz",
            format!("[materials]\nwheel = {{ youngs_modulus = \"210 Pa\" }}\n{hertz}"),
            vec!["[materials] wheel.youngs_modulus", "check the unit"],
        ),
        (
            "unknown_name",
            "creep",
            format!("{hertz}[creep]\nfriction = 0.3\nmodels = [\"fastsm\"]\n"),
            vec!["[creep] models[0]", "fastsm", "fastsim"],
        ),
        (
            "ignored_section",
            "creep",
            format!("{hertz}[creep]\nfriction = 0.3\nmodels = [\"linear\"]\n[creep.polach]\nk_a = 0.5\n"),
            vec!["[creep.polach]", "ignored"],
        ),
        ("missing_section", "hertz", "title = \"x\"\n".into(), vec!["no [hertz] section"]),
        (
            "missing_profile",
            "geometry",
            format!("{}{track}", wheelset.replace("\"S1002\"", "\"nothere.prw\"")),
            vec!["[wheelset] profile", "nothere.prw", "built-in"],
        ),
        (
            "bad_profile_file",
            "geometry",
            format!("{wheelset}[track]\nprofile = \"bad_rail.csv\"\ngauge = \"1435 mm\"\n"),
            vec!["[track] profile", "bad_rail.csv, line 5", "-0.2x"],
        ),
        (
            "wrong_kind",
            "geometry",
            format!("{wheelset}[track]\nprofile = \"S1002\"\ngauge = \"1435 mm\"\n"),
            vec!["[track] profile", "expected a rail profile"],
        ),
        (
            "does_not_fit",
            "geometry",
            format!("{}{track}", wheelset.replace("1360 mm", "1420 mm")),
            vec!["does not fit", "wheelset.flange_back_distance", "track.gauge"],
        ),
        (
            "beyond_a_limit",
            "creep",
            format!("{hertz}[creep]\nfriction = 0.3\nxi = 1e308\n"),
            vec!["[creep] xi", "1e308", "±1e6"],
        ),
        ("result_overflow", "hertz", with_load("1e300"), vec!["[hertz] normal_load", "overflows"]),
        (
            "outside_the_table",
            "contact",
            format!("{wheelset}{track}[contact]\ngap = \"profiles\"\nnormal_load = \"80 kN\"\n[contact.profiles]\nshift = \"30 mm\"\nside = \"left\"\n"),
            vec!["[contact.profiles] shift", "[geometry] shift_min … shift_max"],
        ),
    ];
    for (name, command, text, needles) in cases {
        let case = d.join(format!("{name}.toml"));
        std::fs::write(&case, text).unwrap();
        let mut needles = needles;
        let file = format!("{name}.toml");
        needles.push(&file);
        let args = [command.to_string(), case.to_str().unwrap().to_string()];
        check_message(name, &args, &d, &d.join(format!("{name}_out")), &needles);
    }
    let o = bin().current_dir(&d).args(["hertz"]).output().unwrap();
    assert_eq!(o.status.code(), Some(2), "a malformed command line");
    assert!(String::from_utf8_lossy(&o.stderr).contains("Usage"));
    std::fs::remove_dir_all(&d).unwrap();
}

/// Issue #15: every command names the files it wrote, as its last line of
/// output (stdout; with `--json` stderr, stdout holding only the JSON),
/// each name one of the files in the output folder and every file named;
/// every command's JSON is pretty-printed (geometry's was one 250 KB line).
#[test]
fn every_command_names_its_files_last_and_pretty_prints_json() {
    let d = tmp("names_files");
    let curve = d.join("curve2.toml");
    let text = std::fs::read_to_string(repo().join("examples/mbench_curving.toml")).unwrap();
    std::fs::write(&curve, text.replace("points = 30", "points = 2")).unwrap();
    let commands: Vec<(&str, Vec<&str>)> = vec![
        ("hertz", vec!["hertz", "examples/thesis_ex1_hertz.toml"]),
        ("creep", vec!["creep", "examples/thesis_ex1_creep.toml"]),
        ("geometry", vec!["geometry", "examples/mbench_s1002_uic60.toml"]),
        ("contact", vec!["contact", "examples/thesis_ex1_exact.toml"]),
        ("curve", vec!["curve", curve.to_str().unwrap()]),
        ("profile", vec!["profile", "UIC60"]),
    ];
    for (name, args) in &commands {
        for as_json in [false, true] {
            let out = d.join(format!("{name}-{as_json}"));
            let mut all = args.clone();
            let out_s = out.to_str().unwrap().to_string();
            all.extend(["--out", out_s.as_str()]);
            if as_json {
                all.push("--json");
            }
            let o = run(&all);
            assert!(o.status.success(), "{name}: {}", String::from_utf8_lossy(&o.stderr));
            let (stdout, stderr) = (String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr));
            let last = if as_json {
                stderr.lines().last()
            } else {
                stdout.lines().last()
            }
            .unwrap_or_default();
            let prefix = format!("to {}: ", out.display());
            assert!(
                last.starts_with("wrote ") && last.contains(&prefix),
                "{name} {as_json}: {last}"
            );
            let mut named: Vec<&str> = last.split_once(&prefix).unwrap().1.split(", ").collect();
            named.sort();
            let mut on_disk: Vec<String> = std::fs::read_dir(&out)
                .unwrap()
                .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
                .collect();
            on_disk.sort();
            assert_eq!(named, on_disk, "{name}: the files named are the files written");
            if as_json {
                let v: serde_json::Value = serde_json::from_str(&stdout).expect("stdout is one JSON document");
                assert!(!v.is_null());
                assert!(stdout.lines().count() > 3, "{name}: JSON pretty-printed");
                assert!(stdout.lines().all(|l| l.len() < 2000), "{name}: no huge JSON line");
            }
        }
    }
    std::fs::remove_dir_all(&d).unwrap();
}

/// `creep --help` lists every creep model by the name the case file uses.
#[test]
fn creep_help_lists_every_model() {
    let o = run(&["creep", "--help"]);
    assert!(o.status.success());
    let help = String::from_utf8_lossy(&o.stdout);
    for model in ["linear", "heuristic", "fastsim", "polach", "exact", "table"] {
        assert!(help.contains(model), "{model}: {help}");
    }
}

/// The exact-theory sections of `reproduce`: their figures are written and
/// linked, and their numbers hold against independent values: Example #1's
/// p_max on 63×63 within 0.5 % of the mpmath Hertz p0 (719.977 MPa,
/// data/reference/hertz_mpmath.out; measured +0.004 %), Example #2 carries
/// exactly P = 3500 lbf, and the exact curve of Figure 7 rises
/// monotonically from 0 and never exceeds Coulomb's μN (measured 0.99966
/// at ξ = 0.01).
#[test]
fn reproduce_has_the_exact_theory_sections() {
    let f = |v: &serde_json::Value, k: &str| v[k].as_f64().unwrap_or_else(|| panic!("{k} missing: {v}"));
    let r = report();
    let (v, html, report) = (&r.json, &r.html, &r.dir);
    for f in [
        "fig19_exact_pressure.svg",
        "fig19_exact_pressure_map.svg",
        "fig21_exact_pressure.svg",
        "fig21_exact_axes.svg",
        "figure7_exact.svg",
        "figure7_exact_traction.svg",
    ] {
        assert!(html.contains(f) && report.join(f).exists(), "{f}");
    }
    let e = &v["exact"];
    let p0 = 719_976_984.754_866_6;
    assert!((f(&e["example1_normal"], "p_max") / p0 - 1.0).abs() < 0.005);
    assert!((f(&e["example2"], "n") / (3500.0 * 4.448_221_615_260_5) - 1.0).abs() < 1e-9);
    let curve: Vec<f64> = e["figure7_exact"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| -f(p, "fx") / f(p, "mu_n"))
        .collect();
    assert!(curve.len() >= 10 && curve[0].abs() < 1e-12, "{curve:?}");
    assert!(
        curve.windows(2).all(|w| w[1] > w[0]) && curve.iter().all(|&c| c <= 1.0 + 1e-9),
        "{curve:?}"
    );
}
