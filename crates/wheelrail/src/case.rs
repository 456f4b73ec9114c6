//! Case files: the library's (`wheelrail_case::case`), and the fuzzing
//! hook that runs every command's validation.

pub use wheelrail_case::case::*;

/// Every command's validation of a case (`load_case` of hertz, creep,
/// contact, geometry, curve, fem and table build), as each command runs it
/// before it solves; the errors as `main` prints them. For the case-file
/// fuzz target (`fuzz/fuzz_targets/case.rs`, docs/fuzzing.md): each must
/// return, never panic or hang. Compiled for fuzzing only (`cargo fuzz`
/// sets `--cfg fuzzing`); a case input the fuzzer finds a defect with gets
/// its test beside the others here.
#[cfg(fuzzing)]
pub fn validate_for_every_command(file: &CaseFile) -> Vec<String> {
    use crate::commands::{contact, creep, curve, fem, geometry, hertz, table};
    [
        hertz::load_case(file).map(drop),
        creep::load_case(file).map(drop),
        contact::load_case(file).map(drop),
        geometry::load_case(file).map(drop),
        curve::load_case(file).map(drop),
        fem::load_case(file).map(drop),
        table::load_case(file).map(drop),
    ]
    .into_iter()
    .filter_map(|r| r.err().map(|e| crate::output::error_text(&e)))
    .collect()
}
