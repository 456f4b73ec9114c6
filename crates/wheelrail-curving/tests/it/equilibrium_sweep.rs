//! # mbench_s1002_uic60_equilibrium
//!
//! Source: equilibrium of the free body (docs/curving.md §4), recomputed in
//! `common::check` with the contact search's geometry at the solution's
//! shift (not the solver's interpolated table), contact frames from that
//! geometry, the creepages derived again (docs/curving.md §3), the Hertz
//! ellipse solved again at each reported N, the creep forces recomputed
//! with the model, and body forces exact in the cant.
//! Goal: at every converged point of a speed sweep and of radius sweeps
//! into flanging in right- and left-hand curves, the geometry matches the
//! contact search, the creepages and Hertz axes match their independent
//! derivation, and all five residuals are below tolerance.
//! Parameters: S1002/UIC60 (Manchester benchmark), W = 100 kN, μ = 0.3,
//! heuristic creep model, right-hand curves without cant.
use crate::common;

use wheelrail_contact::creep::Heuristic;
use wheelrail_curving::*;

/// The comparison with the contact search: the solver interpolates its
/// samples (the table's rows, refined adaptively until every segment
/// midpoint matches a fresh search to 2.2e-4 rad and 0.25 µm) by C¹
/// cubics, so its geometry differs from the search's by the interpolation
/// error: measured 3.5e-7 rad in δ on the S1002 tread, 3.1e-6 rad and
/// 0.03 µm on the flange-root branch at x = 5.95 mm (R = 150 m), where δ
/// turns fast (docs/curving.md §9), and below 1e-12 at the jumps, where the
/// geometry is the search's own two-point state. The angle tolerance is the
/// refinement's guarantee; the creepage (φ: ρ δ-error), Hertz-axis and
/// residual tolerances follow from it (the residuals: N · δ-error).
const TOL: common::check::Tolerances = common::check::Tolerances {
    angle: 2e-4,
    length: 2.5e-6,
    creepage: 5e-4,
    semi_axis: 3e-3,
    residual: 2e-4,
};

fn check_point(problem: &CurvingProblem, s: &CurvingSolution) -> common::check::Measured {
    assert!(s.converged);
    let got = common::check::verify(
        s,
        common::mbench_solver_cached(),
        problem.model,
        &common::steel(),
        &problem.load,
        problem.friction,
        &TOL,
    );
    eprintln!(
        "R {} V {} {:?} x {:.4} mm: {got:?}",
        s.operating.radius,
        s.operating.speed,
        s.regime,
        s.x * 1e3
    );
    got
}

#[test]
fn speed_sweep_residuals_independent() {
    let (_, geometry) = common::mbench();
    let model = Heuristic;
    let problem = CurvingProblem {
        geometry,
        load: WheelsetLoad::new(100e3),
        friction: 0.3,
        model: &model,
        newton: NewtonOptions::default(),
        terms: Terms::default(),
        validity: Validity::default(),
        patches: wheelrail_curving::PatchSource::Hertz,
    };
    let points: Vec<Operating> = (0..12)
        .map(|k| Operating {
            speed: 5.0 + 3.0 * k as f64,
            radius: 500.0,
            direction: CurveDirection::Right,
            superelevation: 0.08,
        })
        .collect();
    let mut calls = 0;
    let out = sweep(&problem, &points, &mut |_| calls += 1);
    assert_eq!(calls, points.len());
    for r in &out {
        let s = r.as_ref().unwrap();
        check_point(&problem, s);
    }
}

#[test]
fn radius_sweep_into_flanging_residuals_independent() {
    let (_, geometry) = common::mbench();
    let model = Heuristic;
    let problem = CurvingProblem {
        geometry,
        load: WheelsetLoad::new(100e3),
        friction: 0.3,
        model: &model,
        newton: NewtonOptions::default(),
        terms: Terms::default(),
        validity: Validity::default(),
        patches: wheelrail_curving::PatchSource::Hertz,
    };
    for direction in [CurveDirection::Right, CurveDirection::Left] {
        let points: Vec<Operating> = [3000.0, 1000.0, 600.0, 400.0, 300.0, 200.0, 150.0, 100.0, 90.0]
            .iter()
            .map(|&radius| Operating {
                speed: 20.0,
                radius,
                direction,
                superelevation: 0.0,
            })
            .collect();
        let out = sweep(&problem, &points, &mut |_| {});
        let mut regimes = Vec::new();
        for r in &out {
            let s = r.as_ref().unwrap();
            check_point(&problem, s);
            regimes.push(s.regime);
        }
        // the sweep ends in flange contact (R = 90 m; R = 100 m is the
        // two-point contact at the flange-root jump 0.53 µm before x_f)
        assert!(matches!(regimes.last(), Some(Regime::Flange { .. })), "{regimes:?}");
    }
}
