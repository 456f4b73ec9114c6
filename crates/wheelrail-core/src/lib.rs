//! # wheelrail-core
//!
//! The pieces every other wheelrail crate stands on.
//!
//! | module | holds |
//! |---|---|
//! | [`fmt`] | numbers in messages: [`fmt::Sig`], at most 6 significant digits |
//! | [`units`] | physical dimensions, unit names and the parsing of `"value unit"` strings into SI |
//! | [`material`] | elastic materials and the combined constants of two bodies in contact |
//! | [`numeric`] | scalar root finding: Illinois regula falsi with typed failures ([`numeric::illinois`], [`numeric::find_root`]), bisection, golden-section minimum |
//!
//! Everything inside wheelrail is SI and `f64`: metres, newtons, pascals,
//! radians, seconds, kilograms. Conversion happens only where a number enters
//! from a case file ([`units::parse_quantity`]).
#![warn(missing_docs)]

pub mod fmt;
pub mod material;
pub mod numeric;
pub mod units;

pub use material::{Material, MaterialPair};
pub use units::{parse_quantity, Dimension, RawQuantity, UnitError};
