//! # curving_any_creep_model_and_errors
//!
//! Sources: equilibrium (the independent residuals of `common::check`) for
//! every creep model behind the interface (FASTSIM gives Mz; Polach and
//! the heuristic law with spin give none: the η part is used), and the
//! error contract (typed errors with the last iterate, never a NaN).
//! Parameters: S1002/UIC60, W = 100 kN, μ = 0.3, V = 20 m/s, R = 300 m
//! (two-point at the tread jump) and 100 m (flange).
mod common;

use wheelrail_contact::creep::{CreepModel, Fastsim, FastsimGrid, Heuristic, Polach};
use wheelrail_curving::*;

fn problem<'a>(geometry: &'a CurvingGeometry, model: &'a dyn CreepModel) -> CurvingProblem<'a> {
    CurvingProblem {
        geometry,
        load: WheelsetLoad::new(100e3),
        friction: 0.3,
        model,
        newton: NewtonOptions::default(),
        terms: Terms::default(),
    }
}

fn op(radius: f64) -> Operating {
    Operating {
        speed: 20.0,
        radius,
        direction: CurveDirection::Right,
        superelevation: 0.0,
    }
}

#[test]
fn fastsim_and_polach_points_are_in_equilibrium() {
    let (_, geometry) = common::mbench();
    let fastsim = Fastsim::new(FastsimGrid::new(10, 10).unwrap()).unwrap();
    let polach = Polach::default();
    for (model, source) in [
        (&fastsim as &dyn CreepModel, SpinMomentSource::Model),
        (&polach, SpinMomentSource::LinearEtaPart),
        (&Heuristic, SpinMomentSource::LinearEtaPart),
    ] {
        let p = problem(geometry, model);
        let out = sweep(&p, &[op(300.0), op(100.0)], &mut |_| {});
        for r in out {
            let s = r.unwrap();
            let res = common::check::residuals(&s, &p.load, geometry.nominal_radius());
            let worst = common::check::scaled_max(&res, p.load.axle_load, geometry.semi_gauge());
            assert!(
                worst < 1e-8,
                "{}: R {} residuals {res:?}",
                model.name(),
                s.operating.radius
            );
            assert!(s.two_point, "{}: {:?}", model.name(), s.regime);
            for c in s.contacts.iter().filter(|c| c.n > 0.0) {
                assert_eq!(c.mz_source, source, "{}", model.name());
                assert_eq!(c.mz.is_some(), source == SpinMomentSource::Model);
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
