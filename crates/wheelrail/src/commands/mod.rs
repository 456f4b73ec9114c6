//! One module per subcommand.

pub mod batch;
pub mod contact;
pub mod creep;
pub mod curve;
pub mod fem;
pub mod fem_rolling;
pub mod geometry;
pub mod hertz;
pub mod profile;
pub mod reproduce;
pub mod reproduce_curving;
pub mod reproduce_exact;
pub mod reproduce_fem;
pub mod reproduce_fleet;
pub mod reproduce_patches;
pub mod reproduce_table;
pub mod table;
