//! `wheelrail-case`: the case-file schema as a library.
//!
//! A case file is read as raw TOML (serde, unknown keys refused), validated
//! into SI inputs (units converted, ranges checked, every message naming the
//! file and the `[section] key`), and run as a study into a serialisable
//! result. The command-line program `wheelrail` and the Python package
//! `wheelrail` both call it, so the same case gives the same numbers and the
//! same messages through either. The binary keeps the argument parsing, the
//! files it writes, the plots and the report; nothing here writes files
//! (profile and table files are read).
//!
//! | module | holds |
//! |---|---|
//! | [`case`] | the raw case file ([`CaseFile`]) and the validation helpers |
//! | [`models`] | the creep-model sections (`[creep.exact]`, `[curving.table]`, …) → the registry's specs |
//! | [`profiles`] | profiles by built-in name or path |
//! | [`hertz`], [`geometry`], [`creep`], [`contact`], [`curve`] | one study each: raw section → validated case → result |
//! | [`fem`], [`table`] | the raw sections of `wheelrail fem` and `wheelrail table build` |
//! | [`batch`] | a study file's product of profiles and keys → jobs → rows (`wheelrail batch`) |
//! | [`study`] | the studies by name: [`Study::run`] → [`Outcome`] (JSON value and warnings) |
//! | [`error`] | [`CaseError`]: its [`ErrorKind`] and the message |
//! | [`warn`] | warnings, printed or collected |
//! | [`finite`], [`numbers`] | the finiteness check of every result; numbers as CSV writes them |
//!
//! Inside, the study functions return `anyhow` errors with the context
//! chain the binary prints; [`Study::run`] turns them into [`CaseError`].

pub mod batch;
pub mod case;
pub mod contact;
pub mod creep;
pub mod curve;
pub mod error;
pub mod fem;
pub mod finite;
pub mod geometry;
pub mod hertz;
pub mod models;
pub mod numbers;
pub mod profiles;
pub mod study;
pub mod table;
pub mod warn;

pub use case::CaseFile;
pub use error::{CaseError, ErrorKind};
pub use study::{parse_case, read_case, Outcome, Study};
