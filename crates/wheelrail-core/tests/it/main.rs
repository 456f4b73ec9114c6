//! The integration tests of `wheelrail-core`, one test binary (one link
//! step) for them all; each file is a module (`cargo test --release -p
//! wheelrail-core --test it <module>::` runs one).

mod root_finder;
