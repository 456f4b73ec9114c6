//! Shared set-up of the integration tests.
#![allow(dead_code)]

use wheelrail_geometry::{ContactSolver, SearchOptions, Track, Wheelset};
use wheelrail_profile::{builtin, Profile};

/// The Manchester contact benchmark wheelset on its track (Shackleton &
/// Iwnicki 2008, VSD 46): S1002 on UIC60, gauge 1435 mm, flange-back
/// distance 1360 mm, r0 = 460 mm; the benchmark UIC60 file is already canted
/// 1:40 (test `mbench_uic60_file_is_canted_1_in_40`), so no further cant.
pub fn mbench() -> (Wheelset, Track) {
    let wheel = Profile::from_points(builtin("S1002").unwrap(), 0.0).unwrap();
    let rail = Profile::from_points(builtin("UIC60").unwrap(), 0.0).unwrap();
    (Wheelset::symmetric(wheel), Track::symmetric(rail, 0.0))
}

pub fn mbench_solver() -> ContactSolver {
    let (w, t) = mbench();
    ContactSolver::new(&w, &t, SearchOptions::default()).unwrap()
}

/// Independent measurement of a rail's top and gauge point from its points
/// `(s, z)` (any frame): the highest `z`, and the most gauge-side `s` at or
/// above `gauge_height` below it, interpolated where the surface crosses
/// that level (EN 13848-1's gauge point). Returns `(z_top, s_gauge)`.
pub fn top_and_gauge_point(rail: &[(f64, f64)], gauge_height: f64) -> (f64, f64) {
    let z_top = rail.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
    let level = z_top - gauge_height;
    let crossings = rail
        .windows(2)
        .filter(|w| (w[0].1 >= level) != (w[1].1 >= level))
        .map(|w| w[0].0 + (w[1].0 - w[0].0) * (level - w[0].1) / (w[1].1 - w[0].1));
    let s_gauge = rail
        .iter()
        .filter(|p| p.1 >= level)
        .map(|p| p.0)
        .chain(crossings)
        .fold(f64::INFINITY, f64::min);
    (z_top, s_gauge)
}

/// Independent measurement of a wheel's tape-circle height `z(0)` from its
/// points `(s, z)`: the lowest crossing of `s = 0`.
pub fn tape_circle_height(wheel: &[(f64, f64)]) -> f64 {
    wheel
        .windows(2)
        .filter(|w| (w[0].0 <= 0.0) != (w[1].0 <= 0.0))
        .map(|w| w[0].1 + (w[1].1 - w[0].1) * (0.0 - w[0].0) / (w[1].0 - w[0].0))
        .fold(f64::INFINITY, f64::min)
}
