//! # curving_any_creep_model_and_errors
//!
//! Sources: the independent check of `common::check` (contact search,
//! Hertz, creepages, residuals) for every creep model behind the interface
//! (FASTSIM gives Mz; Polach gives none: the η part is used; the heuristic
//! law gives Mz where C33 is known), and the error contract (typed errors
//! with the last iterate, never a NaN; solutions outside the small-angle
//! model rejected).
//! Parameters: S1002/UIC60, W = 100 kN, μ = 0.3, V = 20 m/s, R = 300 m
//! (two-point at the tread jump) and 100 m (flange).
use crate::common;

use common::{op, problem};
use wheelrail_contact::creep::{CreepModel, Fastsim, FastsimGrid, Heuristic, Polach};
use wheelrail_curving::*;

#[test]
fn fastsim_and_polach_points_are_in_equilibrium() {
    let (_, geometry) = common::mbench();
    let fastsim = Fastsim::new(FastsimGrid::new(10, 10).unwrap()).unwrap();
    let polach = Polach::default();
    // FASTSIM gives Mz; Polach does not (the fallback); the heuristic and
    // linear models give Mz once C33 is computed (either is accepted, but
    // `mz_source` must say which)
    for (model, source) in [
        (&fastsim as &dyn CreepModel, Some(SpinMomentSource::Model)),
        (&polach, Some(SpinMomentSource::LinearEtaPart)),
        (&Heuristic, None),
    ] {
        let p = problem(geometry, model);
        let out = sweep(&p, &[op(300.0), op(100.0)], &mut |_| {});
        for r in out {
            let s = r.unwrap();
            // FASTSIM on a 10 × 10 grid: the recomputed forces agree to
            // rounding; geometry tolerances as in equilibrium_sweep.rs
            let tol = common::check::Tolerances {
                angle: 2e-4,
                length: 2.5e-6,
                creepage: 5e-4,
                semi_axis: 3e-3,
                residual: 2e-4,
            };
            let got = common::check::verify(
                &s,
                common::mbench_solver_cached(),
                model,
                &common::steel(),
                &p.load,
                p.friction,
                &tol,
            );
            eprintln!("{}: R {} {:?}: {got:?}", model.name(), s.operating.radius, s.regime);
            assert!(s.two_point, "{}: {:?}", model.name(), s.regime);
            for c in s.contacts.iter().filter(|c| c.n > 0.0) {
                if let Some(source) = source {
                    assert_eq!(c.mz_source, source, "{}", model.name());
                }
                assert_eq!(c.mz.is_some(), c.mz_source == SpinMomentSource::Model);
                assert!(c.wear_number >= (c.fx * c.creepage.xi).abs());
            }
        }
    }
}

#[test]
fn non_convergence_reports_last_iterate_and_worst_equation() {
    let (_, geometry) = common::mbench();
    let mut p = problem(geometry, &Heuristic);
    p.newton.max_iterations = 1;
    match solve(&p, &op(300.0), None) {
        Err(CurvingError::NotConverged {
            iterate,
            residuals,
            worst_equation,
            ..
        }) => {
            assert!(iterate.iter().chain(&residuals).all(|v| v.is_finite()));
            assert!(EQUATION_NAMES.contains(&worst_equation));
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn bad_inputs_are_errors() {
    let (_, geometry) = common::mbench();
    let p = problem(geometry, &Heuristic);
    for bad in [
        Operating {
            speed: 0.0,
            ..op(300.0)
        },
        Operating {
            speed: f64::NAN,
            ..op(300.0)
        },
        Operating {
            radius: -5.0,
            ..op(300.0)
        },
        Operating {
            radius: f64::NAN,
            ..op(300.0)
        },
        Operating {
            superelevation: 1.0,
            ..op(300.0)
        },
    ] {
        assert!(
            matches!(solve(&p, &bad, None), Err(CurvingError::InvalidInput { .. })),
            "{bad:?}"
        );
    }
    let mut q = problem(geometry, &Heuristic);
    q.friction = f64::NAN;
    assert!(matches!(
        solve(&q, &op(300.0), None),
        Err(CurvingError::InvalidInput { .. })
    ));
    // a NaN in the unknowns is an error, not a NaN residual
    let r = residuals(
        &p,
        &op(300.0),
        Equations::SinglePoint { branch: 0 },
        &[f64::NAN, 0.0, 5e4, 5e4, 0.0],
    );
    assert!(matches!(r, Err(CurvingError::NonFinite { .. })));
    // outside the table
    let r = residuals(
        &p,
        &op(300.0),
        Equations::SinglePoint { branch: 0 },
        &[0.05, 0.0, 5e4, 5e4, 0.0],
    );
    assert!(matches!(r, Err(CurvingError::OutOfTable { .. })));
}

/// Saturated creep gives roots at any yaw (the review's case: V = 10 m/s,
/// R = 30 m, no cant converged to a flange solution at θ = 5.195 rad with a
/// residual of 2e-17). Such a point must fail with `OutOfValidity`, whose
/// value exceeds its limit (`Validity::default()`: |θ| ≤ 0.05 rad, |ξ|, |η|
/// ≤ 0.05), and with the limit raised out of the way the same point is no
/// longer rejected for that quantity (so the check, not Newton, rejects it).
#[test]
fn solutions_outside_the_small_angle_model_are_rejected() {
    let (_, geometry) = common::mbench();
    let p = problem(geometry, &Heuristic);
    let at = Operating {
        speed: 10.0,
        radius: 30.0,
        ..op(300.0)
    };
    match solve(&p, &at, None) {
        Err(CurvingError::OutOfValidity {
            iterate,
            which,
            value,
            limit,
        }) => {
            assert!(value.abs() > limit, "{which}: {value} vs {limit}");
            assert!(iterate.iter().all(|v| v.is_finite()));
            let mut q = problem(geometry, &Heuristic);
            q.validity = Validity {
                max_yaw: 10.0,
                max_creepage: 10.0,
            };
            if let Ok(s) = solve(&q, &at, None) {
                let beyond = s.yaw.abs() > p.validity.max_yaw
                    || s.contacts.iter().filter(|c| c.n > 0.0).any(|c| {
                        c.creepage.xi.abs() > p.validity.max_creepage || c.creepage.eta.abs() > p.validity.max_creepage
                    });
                assert!(beyond, "accepted without the limits: θ {}", s.yaw);
            }
        }
        other => panic!("{other:?}"),
    }
}
