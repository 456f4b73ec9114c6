//! The integration tests of `wheelrail-curving`, one test binary (one link
//! step) for them all; each file is a module (`cargo test --release -p
//! wheelrail-curving --test it <module>::` runs one).

mod balanced;
mod common;
mod equilibrium_sweep;
mod flange_contact;
mod linear_theory_limit;
mod measured_folds;
mod mirror;
mod models_and_errors;
mod profile_patches;
mod properties;
mod table_model;
mod two_point;
