//! The integration tests of `wheelrail-geometry`, one test binary (one link
//! step) for them all; each file is a module (`cargo test --release -p
//! wheelrail-geometry --test it <module>::` runs one).

mod analytic;
mod common;
mod conicity_and_errors;
mod fit;
mod fold_fallback;
mod gap;
mod gap_ends;
mod hard_cases;
mod input_checks;
mod mbench_s1002_uic60;
mod measured_fold_symmetry;
mod mirror_different_wheels;
mod perturbation;
mod properties;
mod table_range;
