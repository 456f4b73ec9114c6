//! Profile loading: the library's (`wheelrail_case::profiles`).

pub use wheelrail_case::profiles::*;
