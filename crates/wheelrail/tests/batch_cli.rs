//! `wheelrail batch`: a batch equals its single runs, merged shards equal
//! the unsharded run file for file, a stopped batch resumes without losing
//! or repeating a job, and bad study files are refused naming the key.

mod common;

use common::{bin, fails_with, repo};
use std::path::{Path, PathBuf};
use std::process::Output;

fn tmp(name: &str) -> PathBuf {
    common::tmp("batch", name)
}

/// The base case of the tests: S1002 on a rail, a short radius sweep into
/// flange contact (the last points of avg_HR.BAN do not converge: failed
/// points in the rows), heuristic creep.
const CASE: &str = r#"
[wheelset]
profile = "S1002"
flange_back_distance = "1360 mm"
nominal_radius = "460 mm"
[track]
profile = "UIC60"
profile_is_canted = true
gauge = "1435 mm"
rail_inclination = "1:40"
[geometry]
shift_min = "-10 mm"
shift_max = "10 mm"
shift_step = "0.1 mm"
[curving]
axle_load = "137.8 kN"
friction = 0.3
model = "heuristic"
speed = "20 m/s"
direction = "right"
[curving.sweep]
variable = "radius"
from = "600 m"
to = "150 m"
points = 4
"#;

/// Two rails (one with its own keys) × two table steps: 4 jobs in 4
/// groups (the step changes the contact table).
fn study(dir: &Path) -> PathBuf {
    let text = format!(
        r#"title = "batch test"
[batch]
study = "curve"
wheels = ["S1002"]
rails = [{{ profile = "UIC60", profile_is_canted = true }}, {{ profile = "{}", smoothing = "0.5 mm", profile_is_canted = false }}]
[batch.vary]
"geometry.shift_step" = ["0.1 mm", "0.125 mm"]
{CASE}"#,
        repo().join("data/profiles/avg_HR.BAN").display()
    );
    let path = dir.join("study.toml");
    std::fs::write(&path, text).unwrap();
    path
}

fn batch(args: &[&str], env: &[(&str, &str)]) -> Output {
    let mut c = bin();
    c.current_dir(repo()).arg("batch").args(args);
    for (k, v) in env {
        c.env(k, v);
    }
    c.output().unwrap()
}

fn ok(o: &Output) -> String {
    assert!(o.status.success(), "stderr: {}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn read(dir: &Path, name: &str) -> Vec<u8> {
    std::fs::read(dir.join(name)).unwrap_or_else(|e| panic!("{}: {e}", dir.join(name).display()))
}

fn csv_rows(text: &str) -> (Vec<String>, Vec<Vec<String>>) {
    let mut r = csv::Reader::from_reader(text.as_bytes());
    let header = r.headers().unwrap().iter().map(str::to_string).collect();
    let rows = r
        .records()
        .map(|x| x.unwrap().iter().map(str::to_string).collect())
        .collect();
    (header, rows)
}

/// Each job's rows are the rows of `wheelrail curve` on the same case,
/// written by hand here (not by the batch's own expansion), cell for cell;
/// the non-converged points are kept with their reason.
#[test]
fn a_batch_of_n_jobs_equals_n_single_runs() {
    let d = tmp("single");
    let out = d.join("out");
    ok(&batch(
        &[study(&d).to_str().unwrap(), "--out", out.to_str().unwrap()],
        &[],
    ));
    let (header, rows) = csv_rows(&String::from_utf8(read(&out, "batch.csv")).unwrap());
    assert_eq!(&header[..5], ["job", "point", "wheel", "rail", "geometry.shift_step"]);
    let rail_hr = format!("\"{}\"", repo().join("data/profiles/avg_HR.BAN").display());
    let mut job = 0;
    let mut failed_points = 0;
    for rail in ["UIC60", rail_hr.as_str()] {
        for step in ["0.1 mm", "0.125 mm"] {
            let mut case = CASE.replace("shift_step = \"0.1 mm\"", &format!("shift_step = \"{step}\""));
            if rail != "UIC60" {
                case = case.replace(
                    "profile = \"UIC60\"\nprofile_is_canted = true",
                    &format!("profile = {rail}\nsmoothing = \"0.5 mm\"\nprofile_is_canted = false"),
                );
            }
            let file = d.join(format!("single{job}.toml"));
            std::fs::write(&file, &case).unwrap();
            let single_out = d.join(format!("single{job}"));
            let o = bin()
                .current_dir(repo())
                .args(["curve", file.to_str().unwrap(), "--out", single_out.to_str().unwrap()])
                .output()
                .unwrap();
            assert!(o.status.code() == Some(0), "{}", String::from_utf8_lossy(&o.stderr));
            let (single_header, single) = csv_rows(&String::from_utf8(read(&single_out, "curve.csv")).unwrap());
            assert_eq!(header[5..], single_header[..]);
            let mine: Vec<&Vec<String>> = rows.iter().filter(|r| r[0] == job.to_string()).collect();
            assert_eq!(mine.len(), single.len(), "job {job}");
            for (k, (b, s)) in mine.iter().zip(&single).enumerate() {
                assert_eq!(b[1], k.to_string());
                assert_eq!(b[4], step);
                assert_eq!(b[5..], s[..], "job {job} point {k}");
                if b[header.iter().position(|h| h == "converged").unwrap()] == "false" {
                    failed_points += 1;
                    assert!(!b.last().unwrap().is_empty(), "a failed point keeps its reason");
                }
            }
            job += 1;
        }
    }
    assert_eq!(rows.len(), 16);
    let summary: serde_json::Value = serde_json::from_slice(&read(&out, "batch.json")).unwrap();
    assert_eq!(summary["jobs"], 4);
    assert_eq!(summary["points_not_converged"], failed_points);
    let _ = std::fs::remove_dir_all(&d);
}

/// Shards 1/3, 2/3 and 3/3 merged give the three files of the unsharded
/// run, byte for byte; merging an incomplete or mixed set is refused.
#[test]
fn merged_shards_equal_the_unsharded_run() {
    let d = tmp("shards");
    let s = study(&d);
    let s = s.to_str().unwrap();
    let whole = d.join("whole");
    ok(&batch(&[s, "--out", whole.to_str().unwrap()], &[]));
    let mut parts = Vec::new();
    for k in 1..=3 {
        let p = d.join(format!("part{k}"));
        ok(&batch(
            &[s, "--shard", &format!("{k}/3"), "--out", p.to_str().unwrap()],
            &[],
        ));
        parts.push(p.to_str().unwrap().to_string());
    }
    let merged = d.join("merged");
    let mut args = vec!["merge"];
    args.extend(parts.iter().map(String::as_str));
    args.extend(["--out", merged.to_str().unwrap()]);
    ok(&batch(&args, &[]));
    for f in ["batch.csv", "batch.parquet", "batch.json"] {
        assert!(read(&whole, f) == read(&merged, f), "{f} differs");
    }
    // a shard missing, a shard twice, a folder that is no shard
    fails_with(
        &[
            "batch",
            "merge",
            &parts[0],
            &parts[1],
            "--out",
            d.join("m2").to_str().unwrap(),
        ],
        &repo(),
        &["3/3 missing"],
    );
    fails_with(
        &[
            "batch",
            "merge",
            &parts[0],
            &parts[0],
            &parts[1],
            &parts[2],
            "--out",
            d.join("m3").to_str().unwrap(),
        ],
        &repo(),
        &["both shard 1/3"],
    );
    fails_with(
        &[
            "batch",
            "merge",
            whole.to_str().unwrap(),
            "--out",
            d.join("m4").to_str().unwrap(),
        ],
        &repo(),
        &["not a shard"],
    );
    let _ = std::fs::remove_dir_all(&d);
}

/// A batch stopped after its first group (as a kill would) keeps what it
/// finished in its journal; the rerun reads those jobs, runs only the
/// others, and writes the files of an uninterrupted run.
#[test]
fn a_stopped_batch_resumes_without_losing_or_repeating_a_job() {
    let d = tmp("resume");
    let s = study(&d);
    let s = s.to_str().unwrap();
    let whole = d.join("whole");
    ok(&batch(&[s, "--out", whole.to_str().unwrap()], &[]));
    let out = d.join("out");
    let o = batch(
        &[s, "--out", out.to_str().unwrap()],
        &[("WHEELRAIL_BATCH_STOP_AFTER", "1")],
    );
    assert_eq!(o.status.code(), Some(3), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(!out.exists(), "nothing written by a stopped run");
    let journal = d.join("out.journal");
    let kept = std::fs::read_to_string(&journal).unwrap().lines().count() - 1;
    assert!((1..4).contains(&kept), "{kept} jobs journaled");
    let text = ok(&batch(&[s, "--out", out.to_str().unwrap()], &[]));
    assert!(
        text.contains(&format!("{} job(s) run, {kept} read from the journal", 4 - kept)),
        "{text}"
    );
    for f in ["batch.csv", "batch.parquet", "batch.json"] {
        assert!(read(&whole, f) == read(&out, f), "{f} differs");
    }
    assert!(!journal.exists(), "the journal goes once the outputs are written");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn bad_study_files_and_options_are_refused_naming_the_key() {
    let d = tmp("bad");
    let write = |name: &str, text: &str| {
        let p = d.join(name);
        std::fs::write(&p, text).unwrap();
        p.to_str().unwrap().to_string()
    };
    let p = write("nobatch.toml", CASE);
    fails_with(&["batch", &p], &repo(), &["nobatch.toml", "no [batch] section"]);
    let p = write("norails.toml", &format!("[batch]\nwheels = [\"S1002\"]\n{CASE}"));
    fails_with(&["batch", &p], &repo(), &["norails.toml: [batch] rails"]);
    let p = write(
        "badkey.toml",
        &format!(
            "[batch]\nwheels = [\"S1002\"]\nrails = [\"UIC60\"]\n[batch.vary]\n\"curving.frixion\" = [0.3]\n{CASE}"
        ),
    );
    fails_with(&["batch", &p], &repo(), &["badkey.toml#0", "frixion"]);
    let p = write(
        "glob.toml",
        &format!("[batch]\nwheels = [\"nowhere/*.whl\"]\nrails = [\"UIC60\"]\n{CASE}"),
    );
    fails_with(
        &["batch", &p],
        &repo(),
        &["glob.toml: [batch] wheels[0]", "matches no profile file"],
    );
    let p = write(
        "ok.toml",
        &format!("[batch]\nwheels = [\"S1002\"]\nrails = [\"UIC60\"]\n{CASE}"),
    );
    for shard in ["0/2", "3/2", "x"] {
        let o = bin()
            .current_dir(repo())
            .args(["batch", &p, "--shard", shard])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{shard}: {err}");
        assert!(err.contains("--shard") && !err.contains("panicked"), "{err}");
    }
    fails_with(&["batch"], &repo(), &["give a study file"]);
    let _ = std::fs::remove_dir_all(&d);
}
