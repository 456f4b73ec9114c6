//! Small scalar solvers used by the placement and the search: the shared
//! ones of [`wheelrail_core::numeric`], re-exported under the crate-private
//! names the modules use.

pub(crate) use wheelrail_core::numeric::{bisect, golden_min};
