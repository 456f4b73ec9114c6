//! The creep-model sections of a case file: the library's (`wheelrail_case::models`).

pub use wheelrail_case::models::*;
