//! Benchmarks of the Hertz kernels: the full solve (ellipse + subsurface
//! stress maxima), the ellipse alone and the stress maxima alone. Goal:
//! < 2 µs for the full solve.

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use wheelrail_contact::hertz::{hertz_ellipse, subsurface_maxima, HertzGeometry, HertzSolution};
use wheelrail_contact::kalker::KalkerCoefficients;
use wheelrail_core::{units, Material, MaterialPair};

fn example1() -> (HertzGeometry, f64, MaterialPair) {
    // Moas 1987, section 4.4, Example #1.
    let inch = units::INCH;
    let geometry = HertzGeometry::from_radii(16.5 * inch, f64::INFINITY, f64::INFINITY, 10.0 * inch);
    (
        geometry,
        3500.0 * units::LBF,
        MaterialPair::same(Material::steel_thesis()),
    )
}

fn bench_hertz(c: &mut Criterion) {
    let (geometry, load, materials) = example1();
    let e_star = materials.contact_modulus();
    c.bench_function("hertz_solve_with_stresses (Moas Example #1)", |b| {
        b.iter(|| HertzSolution::solve(black_box(&geometry), black_box(load), black_box(&materials)))
    });
    c.bench_function("hertz_ellipse_only (Moas Example #1)", |b| {
        b.iter(|| hertz_ellipse(black_box(&geometry), black_box(load), black_box(e_star)))
    });
    let h = hertz_ellipse(&geometry, load, e_star).unwrap();
    c.bench_function("subsurface_maxima (Moas Example #1, nu = 0.3)", |b| {
        b.iter(|| subsurface_maxima(black_box(h.a), black_box(h.b), black_box(h.p0), black_box(0.3)))
    });
    // small ν, b = 10a: τ1 on the long-axis branch near the surface, τ_oct at the surface
    c.bench_function("subsurface_maxima (b/a = 10, nu = 0.1)", |b| {
        b.iter(|| subsurface_maxima(black_box(1.0), black_box(10.0), black_box(1.0), black_box(0.1)))
    });
    let elongated = HertzGeometry::new(1.0, 1e4);
    c.bench_function("hertz_ellipse_only (B/A = 1e4)", |b| {
        b.iter(|| hertz_ellipse(black_box(&elongated), black_box(load), black_box(e_star)))
    });
    c.bench_function("kalker_coefficients (a/b = 0.37, nu = 0.28)", |b| {
        b.iter(|| KalkerCoefficients::from_ratio(black_box(0.37), black_box(0.28)))
    });
}

criterion_group!(benches, bench_hertz);
criterion_main!(benches);
