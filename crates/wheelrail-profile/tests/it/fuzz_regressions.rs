//! Every input the fuzzers found a defect with (`fuzz/regressions/<target>/`,
//! docs/fuzzing.md), read again by the reader it broke, through the same
//! check as the fuzz target (`fuzz/src/profile.rs`): no panic, and the file
//! is refused with a message naming the file and the line.

#[path = "../../../../fuzz/src/profile.rs"]
mod check;

use std::path::{Path, PathBuf};
use wheelrail_profile::Format;

const TARGETS: [(&str, Format); 4] = [
    ("simpack", Format::Simpack),
    ("miniprof_wheel", Format::MiniProfWheel),
    ("miniprof_rail", Format::MiniProfRail),
    ("csv", Format::Csv),
];

fn regressions(target: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../fuzz/regressions")
        .join(target);
    let Ok(entries) = std::fs::read_dir(&dir) else {
        return Vec::new();
    };
    let mut files: Vec<PathBuf> = entries.map(|e| e.unwrap().path()).filter(|p| p.is_file()).collect();
    files.sort();
    files
}

/// The message a regression input gets from its reader.
fn message(target: &str, file: &str) -> String {
    let format = TARGETS.iter().find(|t| t.0 == target).unwrap().1;
    let data = std::fs::read(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../fuzz/regressions")
            .join(target)
            .join(file),
    )
    .unwrap();
    check::check(&data, format).unwrap_err().to_string()
}

#[test]
fn every_fuzz_regression_input_is_refused_with_its_line() {
    let mut count = 0;
    for (target, format) in TARGETS {
        for path in regressions(target) {
            let data = std::fs::read(&path).unwrap();
            let name = check::file_name(format);
            match check::check(&data, format) {
                Ok(()) => panic!("{}: accepted", path.display()),
                Err(e) => {
                    let m = e.to_string();
                    assert!(m.starts_with(&format!("{name}, line ")), "{}: {m}", path.display());
                }
            }
            count += 1;
        }
    }
    // the folder is found (a wrong path would make this test pass on nothing)
    assert!(count > 0, "no regression inputs under fuzz/regressions");
}

/// A coordinate `12.84E9609` (line 198 of the file) overflows to −∞ when
/// read; it used to be returned as a point (z = −∞, s = NaN after the
/// rotation) that the size checks could not see.
#[test]
fn an_overflowing_coordinate_is_refused_at_its_line() {
    let m = message("simpack", "overflowing_coordinate_12.84E9609");
    assert!(
        m.starts_with("fuzz.prw, line 198: '12.84E9609' is not a finite number"),
        "{m}"
    );
}
