//! The library (`wheelrail_case::Study::run`) and the binary's `--json`
//! give the same result for the same case file, to the last bit: one code
//! path. (The Python package's tests check the same for every example.)

mod common;

use common::{json, run};
use wheelrail_case::{read_case, Study};

fn same(study: Study, example: &str) {
    let out = common::tmp("library", study.name());
    let cli = json(&run(&[study.name(), example, "--json", "--out", out.to_str().unwrap()]));
    let _ = std::fs::remove_dir_all(&out);
    let file = read_case(&common::repo().join(example)).unwrap();
    let lib = study.run(&file).unwrap();
    assert_eq!(lib.json, cli, "{example}");
}

#[test]
fn hertz_creep_and_geometry_of_the_library_equal_the_cli() {
    same(Study::Hertz, "examples/thesis_ex1_hertz.toml");
    same(Study::Creep, "examples/thesis_ex1_creep.toml");
    same(Study::Geometry, "examples/mbench_s1002_uic60.toml");
}

#[test]
fn a_curving_sweep_of_the_library_equals_the_cli() {
    same(Study::Curve, "examples/mbench_curving.toml");
}
