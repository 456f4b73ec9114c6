//! `wheelrail table build / check / show` end to end, and the `table` model
//! in `creep`: a tiny table of the exact theory (8 × 8 elements) so the
//! test is fast.
//!
//! Checks independent of the table's numbers: the output set, the resumed
//! build gives the same table as a fresh one (resumability), the journal
//! is removed, the model's range error names what is out of range, and
//! `creep` with `table` agrees with `exact` within the table's own
//! measured error.
mod common;

use common::{bin, fails_with, json, repo, tmp};

const CASE: &str = common::TINY_TABLE_CASE;

#[test]
fn build_resumes_from_its_journal_and_matches_a_fresh_build() {
    let d = tmp("table", "resume");
    std::fs::write(d.join("t.toml"), CASE).unwrap();
    // a fresh build
    let fresh = json(
        &bin()
            .current_dir(&d)
            .args(["table", "build", "t.toml", "--out", "fresh", "--json"])
            .output()
            .unwrap(),
    );
    for f in [
        "creep_table.wrct",
        "table_report.json",
        "error_map.csv",
        "error_map.svg",
    ] {
        assert!(d.join("fresh").join(f).is_file(), "{f}");
    }
    assert!(!d.join("fresh.journal").exists(), "the journal is removed on success");
    // a build whose output fails (a full disk): exit 1, the journal stays
    let o = bin()
        .current_dir(&d)
        .env("WHEELRAIL_FAIL_WRITE_AFTER", "0")
        .args(["table", "build", "t.toml", "--out", "second"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(d.join("second.journal").is_file());
    assert!(!d.join("second").exists());
    // the rerun reads the journal and evaluates nothing new
    let o = bin()
        .current_dir(&d)
        .args(["table", "build", "t.toml", "--out", "second", "--json"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr).to_string();
    assert!(err.contains("resuming"), "{err}");
    let resumed = json(&o);
    assert!(!d.join("second.journal").exists());
    for key in ["nodes", "poisson", "ratio_range"] {
        assert_eq!(fresh[key], resumed[key], "{key}");
    }
    assert_eq!(
        fresh["provenance"]["report"]["validation"], resumed["provenance"]["report"]["validation"],
        "the same points give the same validation"
    );
    // show reads the file back
    let shown = json(
        &bin()
            .current_dir(&d)
            .args(["table", "show", "second/creep_table.wrct", "--json"])
            .output()
            .unwrap(),
    );
    assert_eq!(shown["nodes"], fresh["nodes"]);
    // check against the same model: the same kind of report
    let checked = json(
        &bin()
            .current_dir(&d)
            .args([
                "table",
                "check",
                "t.toml",
                "second/creep_table.wrct",
                "--out",
                "chk",
                "--json",
            ])
            .output()
            .unwrap(),
    );
    assert_eq!(checked["validation"]["points"], 20);
    assert!(d.join("chk/error_map.svg").is_file());

    // the table as a creep model: inside its range it agrees with exact on
    // its grid within its measured error plus a margin for this coarse test table
    let creep = "[patch]\na = \"5 mm\"\nb = \"4 mm\"\nnormal_load = \"50 kN\"\n[materials]\nwheel = { youngs_modulus = \"210 GPa\", poisson_ratio = 0.30 }\nrail = { youngs_modulus = \"210 GPa\", poisson_ratio = 0.30 }\n[creep]\nmodels = [\"exact\", \"table\"]\nfriction = 0.3\nxi = 1e-3\neta = -5e-4\nphi = 0.5\n[creep.exact]\nnx = 8\nny = 8\n[creep.table]\nfile = \"second/creep_table.wrct\"\n";
    std::fs::write(d.join("c.toml"), creep).unwrap();
    let v = json(
        &bin()
            .current_dir(&d)
            .args(["creep", "c.toml", "--json"])
            .output()
            .unwrap(),
    );
    let rows = v.as_array().unwrap();
    let (e, t) = (&rows[0], &rows[1]);
    assert_eq!(
        (e["model"].as_str(), t["model"].as_str()),
        (Some("exact"), Some("table"))
    );
    let mu_n = e["mu_n"].as_f64().unwrap();
    let worst = fresh["provenance"]["report"]["validation"]["max"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .fold(0.0, f64::max);
    for k in ["fx", "fy"] {
        let d = (e[k].as_f64().unwrap() - t[k].as_f64().unwrap()).abs() / mu_n;
        assert!(d <= worst + 0.02, "{k}: {d} (table's measured worst {worst})");
    }
    // outside its range: an error naming the ratio and the range
    let out = std::fs::read_to_string(d.join("c.toml"))
        .unwrap()
        .replace("a = \"5 mm\"", "a = \"15 mm\"");
    std::fs::write(d.join("c2.toml"), out).unwrap();
    fails_with(
        &["creep", "c2.toml"],
        &d,
        &["axis ratio a/b", "outside the creep table"],
    );
}

#[test]
fn bad_table_cases_name_their_key() {
    let d = tmp("table", "bad");
    for (text, needles) in [
        (
            "[table]\nmodel = \"linear\"\n",
            vec!["[table] model", "does not saturate"],
        ),
        ("[table]\nmodel = \"polach\"\n", vec!["[table] model", "no spin moment"]),
        (
            "[table]\nmodel = \"hueristic\"\n",
            vec!["[table] model", "unknown model"],
        ),
        ("[table]\ntolerance = 2\n", vec!["[table] tolerance"]),
        ("[table]\ninitial_nodes = [3, 9, 9, 9]\n", vec!["[table] initial_nodes"]),
        ("[table]\nratio_min = 5\nratio_max = 2\n", vec!["[table] ratio_max"]),
    ] {
        std::fs::write(d.join("b.toml"), text).unwrap();
        fails_with(&["table", "build", "b.toml", "--out", "o"], &d, &needles);
        assert!(!d.join("o").exists());
    }
    std::fs::write(d.join("junk.wrct"), b"not a table").unwrap();
    fails_with(
        &["table", "show", "junk.wrct"],
        &d,
        &["junk.wrct", "not a wheelrail creep table"],
    );
    let _ = repo();
}
