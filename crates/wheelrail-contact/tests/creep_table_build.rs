//! The table builder on a cheap model (FASTSIM on 10 × 10 cells, a few
//! microseconds an evaluation): the refinement drives the measured error
//! below its tolerance, the file round-trips, and a damaged file is refused.
//!
//! Expected values are independent of the builder: the model itself,
//! evaluated directly at random off-grid points.

use wheelrail_contact::creep::table::build::{build, BuildOptions, ModelSource, PointSource, Quiet};
use wheelrail_contact::creep::table::format::{from_bytes, to_bytes, FormatError};
use wheelrail_contact::creep::table::param::Normalised;
use wheelrail_contact::creep::table::{CreepTable, Table};
use wheelrail_contact::creep::{CreepInput, CreepModel, Creepage, EllipticPatch, Fastsim, FastsimGrid, ModelSpec};

fn fastsim() -> ModelSpec {
    ModelSpec::Fastsim(Fastsim {
        grid: FastsimGrid { nx: 10, ny: 10 },
        ..Fastsim::default()
    })
}

fn cheap_table(tolerance: f64) -> CreepTable {
    let options = BuildOptions {
        poisson: vec![0.3],
        ratio_min: 0.12,
        ratio_max: 8.0,
        initial: [5, 5, 5, 5],
        tolerance,
        max_passes: 40,
        validation: 400,
        ..BuildOptions::default()
    };
    build(&ModelSource { spec: fastsim() }, &options, &Quiet).unwrap()
}

/// The refinement lowers the measured midpoint error pass by pass; off the
/// grid 95 % of the points are within twice the tolerance. The largest
/// off-grid errors (3.3 % here) sit where FASTSIM on 10 × 10 cells has
/// kinks (a cell switching between stick and slip), which a cubic cannot
/// follow; they bound what this test asserts (5 %).
#[test]
fn refinement_meets_its_tolerance_off_the_grid() {
    let tol = 0.005;
    let t = cheap_table(tol);
    let r = &t.provenance.report;
    let last = r.passes.last().unwrap();
    eprintln!("passes {:?}", r.passes);
    eprintln!("validation {:?}", r.validation);
    // refined beyond the first grid, and the largest midpoint error fell
    let first = &r.passes[0];
    let worst =
        |p: &wheelrail_contact::creep::table::build::PassReport| p.max_error.iter().cloned().fold(0.0, f64::max);
    assert!(r.passes.len() >= 2, "{:?}", r.passes);
    assert!(worst(last) < 0.5 * worst(first), "{first:?} → {last:?}");
    assert!(r.validation.p95.iter().all(|&e| e <= 2.0 * tol), "{:?}", r.validation);
    assert!(r.validation.max.iter().all(|&e| e <= 0.05), "{:?}", r.validation);
    // the report's validation against a direct evaluation here
    let model = Table::new(std::sync::Arc::new(t));
    let direct = fastsim().build().unwrap();
    let patch = EllipticPatch::new(0.004, 0.007, 8e4, 8e10, 0.3).unwrap();
    let mut worst: f64 = 0.0;
    for k in 0..200 {
        let x = (k as f64 * 0.618_034).fract() - 0.5;
        let y = (k as f64 * 0.414_214).fract() - 0.5;
        let z = (k as f64 * 0.732_051).fract() - 0.5;
        let c = Creepage::new(4e-3 * x, 4e-3 * y, 0.8 * z);
        let input = CreepInput::ellipse(patch, 0.3, c);
        let (a, b) = (model.forces(&input).unwrap(), direct.forces(&input).unwrap());
        let mu_n = input.mu_n();
        worst = worst
            .max(((a.fx - b.fx) / mu_n).abs())
            .max(((a.fy - b.fy) / mu_n).abs());
    }
    eprintln!("worst |ΔF|/μN at 200 creepages on a/b = 4/7: {worst:.2e}");
    assert!(worst <= 0.05, "{worst}");
}

/// Writing and reading give the same table to f32 precision of the
/// values; a damaged file is refused with a reason.
#[test]
fn file_round_trips_and_damage_is_refused() {
    let t = cheap_table(0.05);
    let bytes = to_bytes(&t);
    let back = from_bytes(&bytes).unwrap();
    assert_eq!(back.ratio, t.ratio);
    assert_eq!(back.provenance, t.provenance);
    for (a, b) in back.slices.iter().zip(&t.slices) {
        assert_eq!(a.linear, b.linear);
        for (x, y) in a.h.iter().flatten().zip(b.h.iter().flatten()) {
            assert!((x - y).abs() <= 1e-6 * y.abs().max(1.0));
        }
    }
    assert!(matches!(
        from_bytes(&bytes[..bytes.len() - 3]),
        Err(FormatError::Length { .. })
    ));
    assert!(matches!(from_bytes(b"not a table at all"), Err(FormatError::BadMagic)));
    let mut v2 = bytes.clone();
    v2[8] = 2;
    assert!(matches!(
        from_bytes(&v2),
        Err(FormatError::UnsupportedVersion { found: 2 })
    ));
    let mut nan = bytes.clone();
    let n = nan.len();
    nan[n - 4..].copy_from_slice(&f32::NAN.to_le_bytes());
    assert!(matches!(from_bytes(&nan), Err(FormatError::Invalid(_))));
}

/// The model source gives the model's own normalised forces: Fx/(μN) of the
/// heuristic law at a creepage computed by hand from (T1).
#[test]
fn model_source_normalises_like_t1() {
    let src = ModelSource {
        spec: ModelSpec::Heuristic,
    };
    let q = wheelrail_contact::creep::table::build::Query {
        nu: 0.3,
        ratio: 2.0,
        u: Normalised {
            ux: 0.3,
            uy: -0.1,
            uf: 0.2,
        },
    };
    let v = src.evaluate(&[q], &|_, _| {}).unwrap()[0];
    let (c, n, g, mu) = wheelrail_contact::creep::table::build::REFERENCE;
    let r = 2f64.sqrt();
    let patch = EllipticPatch::new(c * r, c / r, n, g, 0.3).unwrap();
    let k = mu * n / (g * c * c);
    let f = ModelSpec::Heuristic
        .build()
        .unwrap()
        .forces(&CreepInput::ellipse(
            patch,
            mu,
            Creepage::new(0.3 * k, -0.1 * k, 0.2 * k / c),
        ))
        .unwrap();
    assert!((v[0] - f.fx / (mu * n)).abs() < 1e-14);
    assert!((v[1] - f.fy / (mu * n)).abs() < 1e-14);
    assert!((v[2] - f.mz.unwrap() / (mu * n * c)).abs() < 1e-14);
}
