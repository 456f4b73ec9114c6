//! What the benchmark examples share.

use wheelrail_contact::exact::Grid;
use wheelrail_contact::literature::{MOAS_EX1_MPMATH_A, MOAS_EX1_MPMATH_B};
use wheelrail_fem::mesh::{CrossedBodies, MeshOptions, SemiAxes};
use wheelrail_fem::model::{Condensation, FeContact};
use wheelrail_fem::{Isotropic, SolverOptions};

/// The peak resident memory of this process, VmHWM \[MiB\] (NaN where
/// /proc is not there).
pub fn vm_hwm_mib() -> f64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .and_then(|l| l.split_whitespace().nth(1).and_then(|v| v.parse::<f64>().ok()))
        })
        .map_or(f64::NAN, |kib| kib / 1024.0)
}

/// The thesis' Example #1 (crossed cylinders R1 = 16.5 in, R2' = 10 in,
/// steel) on n × n cells over the Hertz box enlarged by 15 %: the FE model
/// with `options` and `condensation`, and the Hertz gap x²/(2R1) + y²/(2R'2).
#[allow(dead_code)] // fem_static_bench meshes its own block
pub fn example1(n: usize, options: &MeshOptions, condensation: Condensation) -> (FeContact, Vec<f64>) {
    let (a, b) = (MOAS_EX1_MPMATH_A, MOAS_EX1_MPMATH_B);
    let grid = Grid::new(n, n, -1.15 * a, 1.15 * a, -1.15 * b, 1.15 * b).expect("a valid grid");
    let bodies = CrossedBodies::moas_example1();
    let mesher = |g: &Grid| bodies.mesh(g, SemiAxes { a, b }, options);
    let steel = Isotropic::default();
    let fe = FeContact::build(
        &grid,
        &mesher,
        (steel, steel),
        SolverOptions::default(),
        condensation,
        &mut |_, _, _| {},
    )
    .expect("the FE model builds");
    let (r1, r2) = (bodies.rolling_radius, bodies.rail_crown.radius_positive_y);
    let gap: Vec<f64> = (0..grid.len())
        .map(|k| {
            let (x, y) = (grid.x(k % n), grid.y(k / n));
            x * x / (2.0 * r1) + y * y / (2.0 * r2)
        })
        .collect();
    (fe, gap)
}
