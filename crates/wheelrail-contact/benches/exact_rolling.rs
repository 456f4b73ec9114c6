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

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use std::hint::black_box;
use std::time::Duration;
use wheelrail_contact::creep::{ContactPatch, Creepage, EllipticPatch};
use wheelrail_contact::exact::model::Exact;
use wheelrail_contact::exact::normal::{solve_normal, NormalTarget};
use wheelrail_contact::exact::tangential::solve_rolling;
use wheelrail_contact::exact::{HalfSpace, Influence};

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

criterion_group!(benches, bench_rolling);
criterion_main!(benches);
