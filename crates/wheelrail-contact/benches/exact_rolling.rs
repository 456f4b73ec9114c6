//! Benchmarks of the exact theory's steady rolling (`exact::tangential`):
//! CONTACT's Hertzian example (a = 8 mm, b = 4 mm, N = 82 kN, G = 82 GPa,
//! ν = 0.28, μ = 0.3, η = −0.000625, φ = 0.625 1/m; partial slip, about
//! 70 % of the contact area slipping) on n × n grids over 1.1 × the ellipse's
//! box, per solve:
//!
//! * `exact_rolling/tangential/n`: the tangential problem alone (influence
//!   and normal solution built once);
//! * `exact_rolling/with_normal/n`: influence matrices, normal problem and
//!   rolling, i.e. one `Exact::solve_patch` (what the creep model costs).
//!
//! Tolerance: the solver's default, max |F_k|/τ_scale ≤ 1e-8 (module docs
//! of `exact::tangential`). The Newton and GMRES iteration counts are
//! printed once per grid. Goal: 64 × 64 under 100 ms, 128 × 128 under 1 s.
//!
//! * `exact_rolling/mbench_s1002_uic60/n`: a non-Hertzian patch, the
//!   Manchester benchmark pair S1002/UIC60 centred (lateral shift 0, left
//!   wheel: a nearly conformal contact, lateral curvature sum 0.75 1/m, that
//!   merges with the second tread point into one patch about 16 mm wide),
//!   N = 100 kN, steel, μ = 0.3, ξ = 0.001, η = 0.0005, φ = 0.2 1/m; the gap
//!   from `wheelrail_geometry::gap_surfaces` sampled on the grid; normal and
//!   rolling solve per iteration.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use std::hint::black_box;
use std::time::Duration;
use wheelrail_contact::creep::{ContactPatch, Creepage, EllipticPatch};
use wheelrail_contact::exact::model::Exact;
use wheelrail_contact::exact::model::GapPatch;
use wheelrail_contact::exact::normal::{solve_normal, NormalTarget};
use wheelrail_contact::exact::tangential::solve_rolling;
use wheelrail_contact::exact::{ExactError, Grid, HalfSpace, Influence};
use wheelrail_core::{Material, MaterialPair};
use wheelrail_geometry::{gap_surfaces, ContactSolver, GapOptions, SearchOptions, Side, Track, Wheelset};
use wheelrail_profile::{builtin, Profile};

const CREEPAGE: Creepage = Creepage {
    xi: 0.0,
    eta: -0.000625,
    phi: 0.625,
};

fn bench_rolling(c: &mut Criterion) {
    let e = EllipticPatch::new(8e-3, 4e-3, 82000.0, 82e9, 0.28).unwrap();
    let mut group = c.benchmark_group("exact_rolling");
    group.sample_size(10).measurement_time(Duration::from_secs(8));
    for n in [32usize, 64, 128] {
        let model = Exact::new(n, n).unwrap();
        let (grid, h) = model.ellipse_gap(&e).unwrap();
        let infl = Influence::new(&grid, &HalfSpace::new(e.shear_modulus, e.poisson_ratio).unwrap());
        let normal = solve_normal(&infl, &h, NormalTarget::Load(e.normal_load), &model.normal).unwrap();
        let s = solve_rolling(&infl, &normal.pressure, 0.3, CREEPAGE, &model.tangential).unwrap();
        eprintln!(
            "exact_rolling {n}x{n}: {} contact elements ({} stick, {} slip), Newton {}, GMRES {}, residual {:.1e}, \
             normal CG {}, Fy/μN {:.4}, Mz {:.3} N m",
            normal.n_contact,
            s.n_stick(),
            s.n_slip(),
            s.iterations,
            s.linear_iterations,
            s.residual,
            normal.iterations,
            s.fy / (0.3 * e.normal_load),
            s.mz
        );
        group.bench_with_input(BenchmarkId::new("tangential", n), &n, |b, _| {
            b.iter(|| solve_rolling(&infl, black_box(&normal.pressure), 0.3, CREEPAGE, &model.tangential).unwrap())
        });
        let patch = ContactPatch::Ellipse(e);
        group.bench_with_input(BenchmarkId::new("with_normal", n), &n, |b, _| {
            b.iter(|| model.solve_patch(black_box(&patch), 0.3, CREEPAGE).unwrap())
        });
    }
    group.finish();
}

/// The S1002/UIC60 gap on an n × n grid: the potential area holds every
/// point with h < h_max, h_max grown until the contact stays off the edge.
fn mbench_patch(n: usize, load: f64, steel: &MaterialPair) -> GapPatch {
    let wheel = Profile::from_points(builtin("S1002").unwrap(), 0.0).unwrap();
    let rail = Profile::from_points(builtin("UIC60").unwrap(), 0.0).unwrap();
    let solver = ContactSolver::new(
        &Wheelset::symmetric(wheel),
        &Track::symmetric(rail, 0.0),
        SearchOptions::default(),
    )
    .unwrap();
    let surface = gap_surfaces(&solver, 0.0, Side::Left, &GapOptions::default())
        .unwrap()
        .remove(0);
    let k0 = surface.at(1.0, 0.0) - surface.at(0.0, 0.0); // k/2 at x = 1 m
    let (g, nu) = (steel.combined_shear_modulus(), steel.combined_poisson_ratio());
    let mut h_max = 50e-6;
    loop {
        let inside: Vec<f64> = surface
            .s
            .iter()
            .zip(&surface.h0)
            .filter(|(_, h)| **h < h_max)
            .map(|(s, _)| *s)
            .collect();
        let (s_min, s_max) = (inside[0], inside[inside.len() - 1]);
        let x_max = (h_max / k0).sqrt();
        let grid = Grid::new(n, n, -x_max, x_max, s_min, s_max).unwrap();
        let gap: Vec<f64> = (0..grid.len())
            .map(|k| surface.at(grid.x(k % n), grid.y(k / n)))
            .collect();
        let infl = Influence::new(&grid, &HalfSpace::new(g, nu).unwrap());
        match solve_normal(&infl, &gap, NormalTarget::Load(load), &Default::default()) {
            Err(ExactError::ContactAtGridEdge { .. }) => h_max *= 1.5,
            Err(e) => panic!("{e}"),
            Ok(_) => {
                return GapPatch {
                    grid,
                    gap,
                    normal_load: load,
                    shear_modulus: g,
                    poisson_ratio: nu,
                }
            }
        }
    }
}

fn bench_mbench(c: &mut Criterion) {
    let steel = MaterialPair::same(Material::steel());
    let creepage = Creepage {
        xi: 0.001,
        eta: 0.0005,
        phi: 0.2,
    };
    let mut group = c.benchmark_group("exact_rolling");
    group.sample_size(10).measurement_time(Duration::from_secs(8));
    for n in [32usize, 64] {
        let patch = ContactPatch::Gap(mbench_patch(n, 100e3, &steel));
        let model = Exact::new(n, n).unwrap();
        let s = model.solve_patch(&patch, 0.3, creepage).unwrap();
        eprintln!(
            "exact_rolling mbench {n}x{n}: grid {:.2} x {:.2} mm, {} contact elements ({} stick, {} slip), \
             Newton {}, GMRES {}, residual {:.1e}, normal CG {}, p_max {:.0} MPa, Fx/μN {:.4}, Fy/μN {:.4}",
            s.grid.dx * n as f64 * 1e3,
            s.grid.dy * n as f64 * 1e3,
            s.normal.n_contact,
            s.tangential.n_stick(),
            s.tangential.n_slip(),
            s.tangential.iterations,
            s.tangential.linear_iterations,
            s.tangential.residual,
            s.normal.iterations,
            s.normal.p_max / 1e6,
            s.tangential.fx / 30e3,
            s.tangential.fy / 30e3,
        );
        group.bench_with_input(BenchmarkId::new("mbench_s1002_uic60", n), &n, |b, _| {
            b.iter(|| model.solve_patch(black_box(&patch), 0.3, creepage).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, bench_rolling, bench_mbench);
criterion_main!(benches);
