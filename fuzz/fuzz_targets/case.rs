//! Case-file loading on any bytes (docs/fuzzing.md): the TOML is parsed
//! into the raw case and validated by every command's loader, as each
//! command does before it solves, and read as a batch study file. A loader must return the case or an
//! error, never panic or hang.
//!
//! The loaders live in the binary crate (`crates/wheelrail/src`), which has
//! no library target; its modules are compiled here as they are there, by
//! path, with this file as their crate root (as `main.rs` is there).
#![no_main]
#![allow(dead_code, unused_imports)]

#[path = "../../crates/wheelrail/src/args.rs"]
mod args;
#[path = "../../crates/wheelrail/src/case.rs"]
mod case;
#[path = "../../crates/wheelrail/src/columnar.rs"]
mod columnar;
#[path = "../../crates/wheelrail/src/commands/mod.rs"]
mod commands;
#[path = "../../crates/wheelrail/src/models.rs"]
mod models;
#[path = "../../crates/wheelrail/src/output.rs"]
mod output;
#[path = "../../crates/wheelrail/src/plot/mod.rs"]
mod plot;
#[path = "../../crates/wheelrail/src/profiles.rs"]
mod profiles;
#[path = "../../crates/wheelrail/src/report.rs"]
mod report;
#[path = "../../crates/wheelrail/src/thesis.rs"]
mod thesis;

use args::CommonArgs;
use libfuzzer_sys::fuzz_target;
use std::path::Path;

/// The case is read as if it were `examples/fuzz.toml` of the repository,
/// so relative profile paths find the shipped files (`../data/profiles/…`)
/// from any working directory, as in the regression test.
const CASE_PATH: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../examples/fuzz.toml");

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    // the same bytes as a batch study file (its jobs expanded, the first read)
    let _ = wheelrail_case::batch::Batch::from_text(text, Path::new(CASE_PATH)).map(|b| b.jobs().len());
    let Ok(file) = case::CaseFile::from_text(text, Path::new(CASE_PATH)) else {
        return;
    };
    let _ = case::validate_for_every_command(&file);
});
