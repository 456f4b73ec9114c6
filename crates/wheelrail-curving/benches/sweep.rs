//! 100-point speed sweep on the Manchester benchmark pair (S1002/UIC60,
//! W = 100 kN, μ = 0.3, R = 500 m, φ_SE = 0.08 rad, V = 5 … 44.6 m/s),
//! heuristic, FASTSIM (20×20) and the shipped exact-theory table (`table`)
//! creep. Steel ν = 0.28: inside the shipped table. The contact table (±9 mm at
//! 0.1 mm) and the curving geometry are built once outside the timed part;
//! their build time, the iteration counts and any failed point are printed.
use criterion::{criterion_group, criterion_main, Criterion};
use std::time::Instant;
use wheelrail_contact::creep::{CreepModel, Fastsim, FastsimGrid, Heuristic};
use wheelrail_core::{Material, MaterialPair};
use wheelrail_curving::*;
use wheelrail_geometry::{contact_table, ContactSolver, SearchOptions, TableOptions, Track, Wheelset};
use wheelrail_profile::{builtin, Profile};

fn geometry() -> CurvingGeometry {
    let t0 = Instant::now();
    let wheel = Profile::from_points(builtin("S1002").unwrap(), 0.0).unwrap();
    let rail = Profile::from_points(builtin("UIC60").unwrap(), 0.0).unwrap();
    let solver = ContactSolver::new(
        &Wheelset::symmetric(wheel),
        &Track::symmetric(rail, 0.0),
        SearchOptions::default(),
    )
    .unwrap();
    let options = TableOptions {
        y_min: -9e-3,
        y_max: 9e-3,
        ..TableOptions::default()
    };
    let table = contact_table(&solver, &options).unwrap();
    let t1 = Instant::now();
    let g = CurvingGeometry::new(&solver, &table, &MaterialPair::same(Material::steel())).unwrap();
    eprintln!(
        "contact table ({} rows): {:?}; curving geometry: {:?}",
        table.rows.len(),
        t1 - t0,
        t1.elapsed()
    );
    g
}

fn points() -> Vec<Operating> {
    (0..100)
        .map(|k| Operating {
            speed: 5.0 + 0.4 * k as f64,
            radius: 500.0,
            direction: CurveDirection::Right,
            superelevation: 0.08,
        })
        .collect()
}

fn report(name: &str, problem: &CurvingProblem, points: &[Operating]) {
    let t = Instant::now();
    let out = sweep(problem, points, &mut |_| {});
    let dt = t.elapsed();
    let its: usize = out.iter().filter_map(|r| r.as_ref().ok()).map(|s| s.iterations).sum();
    let max_it = out
        .iter()
        .filter_map(|r| r.as_ref().ok())
        .map(|s| s.iterations)
        .max()
        .unwrap_or(0);
    let failed: Vec<(usize, String)> = out
        .iter()
        .enumerate()
        .filter_map(|(k, r)| r.as_ref().err().map(|e| (k, e.to_string())))
        .collect();
    let regimes: std::collections::BTreeMap<&str, usize> =
        out.iter()
            .filter_map(|r| r.as_ref().ok())
            .fold(Default::default(), |mut m, s| {
                *m.entry(s.regime.name()).or_default() += 1;
                m
            });
    eprintln!(
        "{name}: one sweep {dt:?}, iterations {its} (max {max_it} per point), regimes {regimes:?}, failed {failed:?}"
    );
}

fn bench(c: &mut Criterion) {
    let geometry = geometry();
    let points = points();
    let heuristic = Heuristic;
    let fastsim = Fastsim::new(FastsimGrid::new(20, 20).unwrap()).unwrap();
    let table = wheelrail_contact::creep::Table::new(wheelrail_contact::creep::table::shipped());
    for (name, model) in [
        ("heuristic", &heuristic as &dyn CreepModel),
        ("fastsim_20x20", &fastsim),
        ("table", &table),
    ] {
        let problem = CurvingProblem {
            geometry: &geometry,
            load: WheelsetLoad::new(100e3),
            friction: 0.3,
            model,
            newton: NewtonOptions::default(),
            terms: Terms::default(),
            validity: Validity::default(),
            patches: wheelrail_curving::PatchSource::Hertz,
        };
        report(name, &problem, &points);
        let mut group = c.benchmark_group("speed_sweep_100");
        group.sample_size(10);
        group.bench_function(name, |b| b.iter(|| sweep(&problem, &points, &mut |_| {})));
        group.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
