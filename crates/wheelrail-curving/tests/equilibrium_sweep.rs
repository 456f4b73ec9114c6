//! # mbench_s1002_uic60_equilibrium
//!
//! Source: equilibrium of the free body (docs/curving.md §4), recomputed in
//! `common::check` from the reported contacts in the track frame, not by
//! the solver's bookkeeping; the creepages recomputed from eq 5.11 as
//! re-derived (docs/curving.md §3); the creep forces recomputed with the
//! model on a Hertz patch of the reported semi-axes.
//! Goal: at every converged point of a speed sweep and of a radius sweep
//! into flanging, all five residuals are below tolerance.
//! Parameters: S1002/UIC60 (Manchester benchmark), W = 100 kN, μ = 0.3,
//! heuristic creep model, right-hand curves without cant.
mod common;

use wheelrail_contact::creep::{CreepInput, CreepModel, EllipticPatch, Heuristic};
use wheelrail_curving::*;

fn check_point(problem: &CurvingProblem, s: &CurvingSolution) {
    let w = problem.load.axle_load;
    let r0 = problem.geometry.nominal_radius();
    let a = problem.geometry.semi_gauge();
    let r = common::check::residuals(s, &problem.load, r0);
    let worst = common::check::scaled_max(&r, w, a);
    assert!(s.converged);
    assert!(
        worst < 1e-8,
        "R {} V {}: independent residuals {r:?} (scaled {worst:e})",
        s.operating.radius,
        s.operating.speed
    );
    let rho = 1.0 / r0 + s.spin_change / s.operating.speed;
    let steel = common::steel();
    for c in &s.contacts {
        let sigma = if c.wheel == Wheel::Left { 1.0 } else { -1.0 };
        let e = s.roll + sigma * c.delta;
        let xi = 1.0 + c.y_track / s.operating.radius - c.r * rho;
        let eta = -c.r * rho * s.yaw / e.cos();
        let phi = -sigma * rho * c.delta.sin() - e.cos() / s.operating.radius;
        assert!((c.creepage.xi - xi).abs() < 1e-12, "ξ {} vs {xi}", c.creepage.xi);
        assert!((c.creepage.eta - eta).abs() < 1e-12, "η {} vs {eta}", c.creepage.eta);
        assert!((c.creepage.phi - phi).abs() < 1e-9, "φ {} vs {phi}", c.creepage.phi);
        assert!(c.n >= 0.0);
        if c.n > 0.0 {
            let patch = EllipticPatch::new(
                c.a,
                c.b,
                c.n,
                steel.combined_shear_modulus(),
                steel.combined_poisson_ratio(),
            )
            .unwrap();
            let f = Heuristic
                .forces(&CreepInput::ellipse(patch, problem.friction, c.creepage))
                .unwrap();
            assert!((f.fx - c.fx).abs() < 1e-9 * w && (f.fy - c.fy).abs() < 1e-9 * w);
            // a, b ∝ N^(1/3): a³/N is the same for every load of a contact
            assert!(c.a > 0.0 && c.b > 0.0);
        }
    }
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
    };
    let points: Vec<Operating> = [3000.0, 1000.0, 600.0, 400.0, 300.0, 200.0, 150.0, 100.0]
        .iter()
        .map(|&radius| Operating {
            speed: 20.0,
            radius,
            direction: CurveDirection::Right,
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
    // the sweep ends in flange contact (R = 100 m)
    assert!(matches!(regimes.last(), Some(Regime::Flange { .. })), "{regimes:?}");
}
