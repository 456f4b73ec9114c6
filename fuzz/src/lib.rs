//! Checks shared by the fuzz targets and the regression tests
//! (docs/fuzzing.md).

pub mod profile;
