//! Criterion benchmarks of the static-solve phases on a small Hex20 block
//! (8 × 8 × 8 elements, 7,803 DOF, fixed on z = 0): element matrices and
//! scatter, ordering + symbolic factorisation (AMD and nested dissection),
//! numeric factorisation, one solve. The large cases (50k-360k DOF, with
//! peak memory) are the example `fem_static_bench`, run once by hand.

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use wheelrail_fem::assembly::{Pattern, Reduction};
use wheelrail_fem::mesh::structured::Block;
use wheelrail_fem::mesh::{ElementKind, Mesh};
use wheelrail_fem::solve::{node_groups, symbolic_factor};
use wheelrail_fem::{Constraints, DofMap, Isotropic, Ordering, SolverOptions, StaticSolver};

fn block() -> (Mesh, Constraints) {
    let xs: Vec<f64> = (0..=8).map(|i| i as f64 / 8.0).collect();
    let mesh = Block::new(ElementKind::Hex20, &xs, &xs, &xs).mesh;
    let mut c = Constraints::new();
    for d in 0..3 {
        c.fix_node_set(&mesh, "ZMIN", d, 0.0).unwrap();
    }
    (mesh, c)
}

fn bench_phases(c: &mut Criterion) {
    let (mesh, cons) = block();
    let mat = Isotropic::default();
    let pattern = Pattern::new(&mesh);
    let map = DofMap::new(mesh.n_dof(), &cons).unwrap();
    let reduction = Reduction::new(&pattern, &map);
    let groups = node_groups(&map);
    let mut g = c.benchmark_group("hex20_block_8x8x8");
    g.sample_size(10);
    g.bench_function("pattern", |b| b.iter(|| Pattern::new(black_box(&mesh))));
    g.bench_function("assembly", |b| {
        b.iter(|| pattern.assemble(black_box(&mesh), &mat).unwrap())
    });
    for (name, ord) in [
        ("symbolic_amd", Ordering::Amd),
        ("symbolic_nd", Ordering::NestedDissection),
    ] {
        if ord == Ordering::NestedDissection && !cfg!(feature = "metis") {
            continue;
        }
        g.bench_function(name, |b| {
            b.iter(|| symbolic_factor(black_box(&reduction.pattern), ord, Some(&groups)).unwrap())
        });
    }
    let mut solver = StaticSolver::new(&mesh, &cons, &mat, SolverOptions::default()).unwrap();
    g.bench_function("refactor (assembly + numeric)", |b| {
        b.iter(|| solver.refactor(black_box(&mesh), &mat).unwrap())
    });
    let mut f = vec![0.0; mesh.n_dof()];
    for &n in &mesh.node_sets["ZMAX"] {
        f[3 * n + 2] = -1.0;
    }
    g.bench_function("solve", |b| b.iter(|| solver.solve(black_box(&f)).unwrap()));
    g.finish();
}

criterion_group!(benches, bench_phases);
criterion_main!(benches);
