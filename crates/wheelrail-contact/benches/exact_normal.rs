//! Benchmarks of the exact theory's normal part: influence-matrix products
//! (direct double loop vs FFT) per call, and the normal problem on a
//! Hertzian circle (Polonsky–Keer CG, `Product::Auto`) per solve, at
//! n × n elements. The product timings fix `AUTO_FFT_MIN_ELEMENTS`.
//! Goal: normal solve at 128×128 well under 1 s on 2 cores.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use std::hint::black_box;
use std::time::Duration;
use wheelrail_contact::exact::{gap, solve_normal, Grid, HalfSpace, Influence, NormalOptions, NormalTarget, Product};
use wheelrail_contact::hertz::{hertz_ellipse, HertzGeometry};
use wheelrail_core::{Material, MaterialPair};

fn body() -> HalfSpace {
    HalfSpace::from_materials(&MaterialPair::same(Material::steel()))
}

fn field(n: usize) -> Vec<f64> {
    (0..n).map(|k| ((k * 7919) % 1013) as f64 / 1013.0).collect()
}

fn bench_products(c: &mut Criterion) {
    let mut group = c.benchmark_group("exact_product_normal");
    for n in [8usize, 12, 16, 20, 24, 32, 64, 128, 256] {
        let grid = Grid::new(n, n, -1e-3, 1e-3, -1e-3, 1e-3).unwrap();
        let p = field(grid.len());
        let mut u = vec![0.0; grid.len()];
        for (name, product) in [("direct", Product::Direct), ("fft", Product::Fft)] {
            if product == Product::Direct && n > 128 {
                continue; // ~2 s per call
            }
            let inf = Influence::with_product(&grid, &body(), product);
            group.bench_with_input(BenchmarkId::new(name, n), &n, |b, _| {
                b.iter(|| inf.normal(black_box(&p), &mut u))
            });
        }
    }
    group.finish();
    let mut group = c.benchmark_group("exact_product_tangential");
    for n in [8usize, 16, 32, 64, 128] {
        let grid = Grid::new(n, n, -1e-3, 1e-3, -1e-3, 1e-3).unwrap();
        let (tx, ty) = (field(grid.len()), field(grid.len() + 3)[3..].to_vec());
        let (mut ux, mut uy) = (vec![0.0; grid.len()], vec![0.0; grid.len()]);
        for (name, product) in [("direct", Product::Direct), ("fft", Product::Fft)] {
            if product == Product::Direct && n > 64 {
                continue;
            }
            let inf = Influence::with_product(&grid, &body(), product);
            group.bench_with_input(BenchmarkId::new(name, n), &n, |b, _| {
                b.iter(|| inf.tangential(black_box(&tx), black_box(&ty), &mut ux, &mut uy))
            });
        }
    }
    group.finish();
}

fn bench_solve(c: &mut Criterion) {
    let materials = MaterialPair::same(Material::steel());
    let load = 100e3;
    let h = hertz_ellipse(&HertzGeometry::new(1.0, 1.0), load, materials.contact_modulus()).unwrap();
    let mut group = c.benchmark_group("exact_normal_hertz_circle");
    group.sample_size(10);
    for n in [32usize, 64, 128, 256] {
        let f = 1.25;
        let grid = Grid::new(n, n, -f * h.a, f * h.a, -f * h.b, f * h.b).unwrap();
        let g = gap::hertz(&grid, 1.0, 1.0);
        let opts = NormalOptions::default();
        let inf = Influence::new(&grid, &body());
        let s = solve_normal(&inf, &g, NormalTarget::Load(load), &opts).unwrap();
        println!(
            "normal solve {n}×{n}: {} iterations, residual {:.1e}, p_max/p0 − 1 = {:+.2e}",
            s.iterations,
            s.residual,
            s.p_max / h.p0 - 1.0
        );
        group.bench_with_input(BenchmarkId::new("solve", n), &n, |b, _| {
            b.iter(|| solve_normal(&inf, black_box(&g), NormalTarget::Load(load), &opts).unwrap())
        });
        group.bench_with_input(BenchmarkId::new("influence_new", n), &n, |b, _| {
            b.iter(|| Influence::new(black_box(&grid), &body()))
        });
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(Duration::from_secs(1)).measurement_time(Duration::from_secs(3));
    targets = bench_products, bench_solve
}
criterion_main!(benches);
