//! Benchmarks of the creep-force models, one `forces` evaluation each, on
//! the patch of Moas 1987 §4.4, Example #1 (crossed cylinders R1 = 16.5 in,
//! R2' = 10 in, N = 3500 lbf, E = 30e6 psi, ν = 0.3: a = 3.7962 mm,
//! b = 2.7197 mm) at μ = 0.65, ξ = 0.002, η = 0.001, φ = 0.5 1/m.
//! Goals (2 cores): FASTSIM 20 × 20 < 20 µs, 50 × 50 < 100 µs.

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use wheelrail_contact::creep::{
    CreepInput, CreepModel, Creepage, EllipticPatch, Fastsim, FastsimGrid, Heuristic, Linear, Polach,
};
use wheelrail_contact::hertz::{HertzGeometry, HertzSolution};
use wheelrail_core::{units, Material, MaterialPair};

fn example1_input() -> CreepInput {
    // Moas 1987, section 4.4, Example #1.
    let inch = units::INCH;
    let geometry = HertzGeometry::from_radii(16.5 * inch, f64::INFINITY, f64::INFINITY, 10.0 * inch);
    let materials = MaterialPair::same(Material::steel_thesis());
    let load = 3500.0 * units::LBF;
    let hertz = HertzSolution::solve(&geometry, load, &materials).expect("Example #1 has a Hertz solution");
    let patch = EllipticPatch::from_hertz(&hertz, load, &materials).expect("Example #1 patch");
    CreepInput::ellipse(patch, 0.65, Creepage::new(0.002, 0.001, 0.5))
}

fn bench_creep(c: &mut Criterion) {
    let input = example1_input();
    for n in [20, 50] {
        let model = Fastsim::new(FastsimGrid::new(n, n).expect("valid grid")).expect("valid grid");
        c.bench_function(&format!("fastsim_forces {n}x{n} (Moas Example #1)"), |b| {
            b.iter(|| model.forces(black_box(&input)))
        });
    }
    let elliptic = Fastsim::new(FastsimGrid::new(50, 50).expect("valid grid"))
        .expect("valid grid")
        .with_bound(wheelrail_contact::creep::TractionBound::Elliptic);
    c.bench_function("fastsim_forces 50x50 elliptic bound (Moas Example #1)", |b| {
        b.iter(|| elliptic.forces(black_box(&input)))
    });
    let model = Fastsim::new(FastsimGrid::new(50, 50).expect("valid grid")).expect("valid grid");
    c.bench_function("fastsim_solve_with_field 50x50 (Moas Example #1)", |b| {
        b.iter(|| model.solve(black_box(&input)))
    });
    c.bench_function("linear_forces (Moas Example #1)", |b| {
        b.iter(|| Linear.forces(black_box(&input)))
    });
    c.bench_function("heuristic_forces (Moas Example #1)", |b| {
        b.iter(|| Heuristic.forces(black_box(&input)))
    });
    // the shipped exact-theory table (ν = 0.30 of the thesis' steel is tabulated)
    let table = wheelrail_contact::creep::Table::new(wheelrail_contact::creep::table::shipped());
    c.bench_function("table_forces, shipped exact table (Moas Example #1)", |b| {
        b.iter(|| table.forces(black_box(&input)))
    });
    // a new load on the same contact (the curving solver's case): a, b
    // rescale, Kalker's coefficients are kept
    let wheelrail_contact::creep::ContactPatch::Ellipse(patch) = input.patch.clone() else {
        unreachable!("the Example #1 patch is an ellipse")
    };
    c.bench_function("heuristic_forces with a new load, with_load (Moas Example #1)", |b| {
        b.iter(|| {
            let p = patch
                .with_load(black_box(1.1 * patch.normal_load))
                .expect("positive load");
            Heuristic.forces(&CreepInput::ellipse(p, 0.65, input.creepage))
        })
    });
    // a new contact shape: the Kalker coefficients are interpolated again
    c.bench_function(
        "heuristic_forces with a new patch, EllipticPatch::new (Moas Example #1)",
        |b| {
            b.iter(|| {
                let p = EllipticPatch::new(
                    black_box(patch.a),
                    patch.b,
                    patch.normal_load,
                    patch.shear_modulus,
                    patch.poisson_ratio,
                )
                .expect("valid patch");
                Heuristic.forces(&CreepInput::ellipse(p, 0.65, input.creepage))
            })
        },
    );

    // ---- Polach: benches of the Polach model go here ----
    // (added with the defaults, k_A = k_S = 1 and constant μ; the Polach
    // helper may extend this section)
    let polach = Polach::default();
    c.bench_function("polach_forces default (Moas Example #1)", |b| {
        b.iter(|| polach.forces(black_box(&input)))
    });
    // Goal: < 200 ns. Without spin (no K_e, ε_M) and with Polach's dry-rail set (friction
    // decay at V = 30 m/s: one more exp).
    let mut no_spin = input.clone();
    no_spin.creepage.phi = 0.0;
    c.bench_function("polach_forces default, phi = 0 (Moas Example #1)", |b| {
        b.iter(|| polach.forces(black_box(&no_spin)))
    });
    let dry = Polach::dry_rail(30.0).expect("valid dry-rail set");
    c.bench_function("polach_forces dry rail, V = 30 m/s (Moas Example #1)", |b| {
        b.iter(|| dry.forces(black_box(&input)))
    });
    // ---- end of the Polach section ----
}

criterion_group!(benches, bench_creep);
criterion_main!(benches);
