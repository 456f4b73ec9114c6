//! Shared helpers of the end-to-end tests: run the built `wheelrail`
//! binary in the repository, fresh temporary folders, JSON output, and the
//! bad-input contract (exit 1, no panic, the message names what it must).
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

pub fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_wheelrail"))
}

pub fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// `wheelrail ARGS` run in the repository.
pub fn run(args: &[&str]) -> Output {
    bin().current_dir(repo()).args(args).output().expect("run wheelrail")
}

/// A fresh, empty temporary folder for this test binary (its process id)
/// and `name`; `group` keeps the test files' folders apart.
pub fn tmp(group: &str, name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("wheelrail-{group}-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The one JSON document on stdout of a successful run.
pub fn json(o: &Output) -> serde_json::Value {
    assert!(o.status.success(), "stderr: {}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).expect("stdout is one JSON document")
}

/// `wheelrail ARGS` run in `cwd` exits with status 1, does not panic, and
/// its stderr contains every needle.
pub fn fails_with(args: &[&str], cwd: &Path, needles: &[&str]) {
    let o = bin().current_dir(cwd).args(args).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "exit status for {args:?}; stderr {err}");
    assert!(!err.contains("panicked"), "{err}");
    for n in needles {
        assert!(err.contains(n), "'{n}' not in: {err}");
    }
}

/// A tiny creep table of the exact theory (one ν, a/b 0.5 … 2, 4 × 5³
/// nodes, 8 × 8 elements): seconds to build, for the table command tests.
pub const TINY_TABLE_CASE: &str = r#"
[table]
model = "exact"
poisson = [0.30]
ratio_min = 0.5
ratio_max = 2.0
initial_nodes = [4, 5, 5, 5]
max_passes = 1
samples = 2
validation = 20
[table.exact]
nx = 8
ny = 8
"#;
