//! The output boundary (issue #14, item 1): every command passes its
//! results through `output::check_finite` before anything is printed or
//! written, so a NaN or an infinity is an error naming the quantity, with
//! nothing written, or (curving) a failed point with that reason.
//!
//! With `WHEELRAIL_INJECT_NAN` set the check takes the first number of
//! each result for a NaN: a command that printed or wrote its results
//! without the check would exit 0 here (docs/errors.md).

mod common;

use common::{bin, repo, tmp};

/// Runs `args` with the injected NaN and `--out` a fresh folder; checks
/// exit 1, no panic, the needles, and that no output folder was made.
fn refuses(name: &str, args: &[&str], out: bool, needles: &[&str]) {
    let dir = tmp("non-finite", name).join("out");
    let mut c = bin();
    c.current_dir(repo()).env("WHEELRAIL_INJECT_NAN", "1").args(args);
    if out {
        c.arg("--out").arg(&dir);
    }
    let o = c.output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{name}: {err}");
    assert!(!err.contains("panicked"), "{name}: {err}");
    assert!(
        o.stdout.is_empty() || !String::from_utf8_lossy(&o.stdout).contains("NaN"),
        "{name}"
    );
    for n in needles.iter().chain(&["error: ", "= NaN", "not a finite number"]) {
        assert!(err.contains(n), "{name}: '{n}' not in {err}");
    }
    assert!(!dir.exists(), "{name}: {} was written", dir.display());
}

#[test]
fn hertz_refuses_a_non_finite_result() {
    refuses(
        "hertz",
        &["hertz", "examples/thesis_ex1_hertz.toml", "--json"],
        true,
        &["the Hertz solution: ", "nothing written"],
    );
}

#[test]
fn creep_refuses_a_non_finite_result() {
    refuses(
        "creep",
        &["creep", "examples/thesis_ex1_creep.toml"],
        true,
        &["the creep forces: [0].", "nothing written"],
    );
}

#[test]
fn contact_refuses_a_non_finite_result() {
    refuses(
        "contact",
        &["contact", "examples/thesis_ex1_exact.toml"],
        true,
        &["the contact totals: ", "nothing written"],
    );
}

#[test]
fn geometry_refuses_a_non_finite_result() {
    refuses(
        "geometry",
        &["geometry", "examples/mbench_s1002_uic60.toml"],
        true,
        &["the contact-geometry table: inputs.", "nothing written"],
    );
}

/// A curving point with a non-finite number is a failed point with the
/// quantity as its reason; with every point failed nothing is written.
#[test]
fn curve_reports_a_non_finite_point_as_failed() {
    refuses(
        "curve",
        &["curve", "examples/thesis_curving_speed.toml"],
        true,
        &["no operating point converged", "the solution has speed = NaN"],
    );
}

#[test]
fn profile_refuses_a_non_finite_result() {
    refuses(
        "profile",
        &["profile", "UIC60"],
        true,
        &["UIC60: the summary: ", "nothing written"],
    );
}

#[test]
fn table_show_refuses_a_non_finite_result() {
    refuses(
        "table",
        &["table", "show", "data/tables/exact_hertz.wrct"],
        false,
        &["exact_hertz.wrct: "],
    );
}

#[test]
fn fem_refuses_a_non_finite_result() {
    refuses(
        "fem",
        &["fem", "examples/thesis_ex1_fem.toml"],
        true,
        &["the finite-element solution: ", "nothing written"],
    );
}
