//! The integration tests of `wheelrail-profile`, one test binary (one link
//! step) for them all; each file is a module (`cargo test --release -p
//! wheelrail-profile --test it <module>::` runs one).

mod bad_files;
mod data_files;
mod frames;
mod fuzz_regressions;
mod synthetic;
mod text_forms;
