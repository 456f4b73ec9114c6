//! Property test (issue #14, item 6): curving solutions at random operating
//! points satisfy the equilibrium equations to tolerance.
//!
//! Source: equilibrium of the free wheelset (docs/curving.md §4), checked
//! by `common::check::verify` independently of the solver: the geometry
//! from the contact search at the solution's shift, the creepages and
//! Hertz ellipses derived again, the creep forces recomputed with the
//! model, all five residuals recomputed. The tolerances are those of
//! `equilibrium_sweep.rs` (the refinement's guarantee on the solver's
//! interpolated geometry, and what follows from it).
//! Parameters: S1002/UIC60, W = 100 kN, μ = 0.3, the heuristic model;
//! random operating points ([`operating`]), a cold start at every point.
//! Over 5 runs (120 cases) the points landed in single-point contact (38)
//! and on the two-point tread states at the pair's jumps (82);
//! `--nocapture` shows each point's regime.
use crate::common;

use proptest::prelude::*;
use wheelrail_contact::creep::Heuristic;
use wheelrail_curving::*;

const TOL: common::check::Tolerances = common::check::Tolerances {
    angle: 2e-4,
    length: 2.5e-6,
    creepage: 5e-4,
    semi_axis: 3e-3,
    residual: 2e-4,
};

/// A random operating point: radius 150 m … 5 km, cant 0 … 0.1 rad,
/// either direction, and the speed of a cant deficiency of −0.05 … +0.1
/// rad (the range of real operation; far beyond it the solver refuses the
/// point as outside its small-yaw validity, `CurvingError::OutOfValidity`,
/// which is a refusal, not a solution to check), at least 2 m/s.
fn operating() -> impl Strategy<Value = Operating> {
    (
        (150f64.ln()..5000f64.ln()).prop_map(f64::exp),
        0.0..0.1f64,
        -0.05..0.1f64,
        any::<bool>(),
    )
        .prop_filter_map("speed of at least 2 m/s", |(radius, superelevation, phi_d, right)| {
            let speed = Operating::speed_for_cant_deficiency(radius, superelevation, phi_d, 9.81)?;
            (speed >= 2.0).then_some(Operating {
                speed,
                radius,
                direction: if right {
                    CurveDirection::Right
                } else {
                    CurveDirection::Left
                },
                superelevation,
            })
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn solutions_at_random_operating_points_satisfy_the_equations(
        op in operating(),
    ) {
        let (_, geometry) = common::mbench();
        let model = Heuristic;
        let problem = common::problem(geometry, &model);
        let s = solve(&problem, &op, None).map_err(|e| TestCaseError::fail(format!("{op:?}: {e}")))?;
        prop_assert!(s.converged, "{op:?} did not converge");
        eprintln!("{op:?}: {:?}", s.regime);
        common::check::verify(
            &s,
            common::mbench_solver_cached(),
            problem.model,
            &common::steel(),
            &problem.load,
            problem.friction,
            &TOL,
        );
    }
}
