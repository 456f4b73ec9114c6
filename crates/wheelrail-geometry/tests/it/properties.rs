//! Property test (issue #14, item 6) of the rigid contact geometry: on a
//! symmetric wheelset on a symmetric track (S1002 on UIC60, the Manchester
//! benchmark pair), the contact state at a random shift −y is the mirror
//! image of the state at +y with left and right swapped.
//!
//! Source: mirror symmetry in the track's x–z plane (docs/conventions.md):
//! the roll, the rolling-radius difference and the track-frame lateral
//! positions change sign; the axle height and every quantity in a wheel's
//! or rail's own profile frame (position, height, contact angle, rolling
//! radius, curvatures, gap, flange flag) are those of the other side. The
//! expected values are the symmetry, not our outputs.
use crate::common;

use proptest::prelude::*;
use wheelrail_geometry::{ContactPoint, ContactSolver, Side};

fn same_point(l: &ContactPoint, r: &ContactPoint, what: &str) -> Result<(), TestCaseError> {
    // lengths in m, angles in rad, curvatures in 1/m: round-off of the
    // solver's iterations, far below a micrometre
    let close = |a: f64, b: f64, tol: f64, name: &str| -> Result<(), TestCaseError> {
        prop_assert!((a - b).abs() <= tol, "{what} {name}: {a} vs {b}");
        Ok(())
    };
    close(l.y_wheel, r.y_wheel, 1e-9, "y_wheel")?;
    close(l.z_wheel, r.z_wheel, 1e-9, "z_wheel")?;
    close(l.y_rail, r.y_rail, 1e-9, "y_rail")?;
    close(l.z_rail, r.z_rail, 1e-9, "z_rail")?;
    close(l.y_track, -r.y_track, 1e-9, "y_track")?;
    close(l.z_track, r.z_track, 1e-9, "z_track")?;
    close(l.delta, r.delta, 1e-7, "delta")?;
    close(l.r, r.r, 1e-9, "r")?;
    close(l.k_wheel, r.k_wheel, 1e-6 * l.k_wheel.abs().max(1.0), "k_wheel")?;
    close(l.k_rail, r.k_rail, 1e-6 * l.k_rail.abs().max(1.0), "k_rail")?;
    prop_assert_eq!(l.flange, r.flange, "{} flange", what);
    Ok(())
}

/// The benchmark pair's solver, built once (its profile fits take most of
/// the time).
fn solver() -> &'static ContactSolver {
    static S: std::sync::OnceLock<ContactSolver> = std::sync::OnceLock::new();
    S.get_or_init(common::mbench_solver)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn the_state_at_minus_y_mirrors_the_state_at_plus_y(y in -10e-3..10e-3f64) {
        let solver = solver();
        let plus = solver.solve(y).unwrap();
        let minus = solver.solve(-y).unwrap();
        prop_assert!((plus.roll + minus.roll).abs() < 1e-10, "roll {} vs {}", plus.roll, minus.roll);
        prop_assert!((plus.dz - minus.dz).abs() < 1e-10, "dz {} vs {}", plus.dz, minus.dz);
        prop_assert!((plus.delta_r + minus.delta_r).abs() < 1e-10, "Δr {} vs {}", plus.delta_r, minus.delta_r);
        prop_assert_eq!(plus.left.len(), minus.right.len(), "contacts on the left at +y, right at −y");
        prop_assert_eq!(plus.right.len(), minus.left.len());
        for (side, other) in [(Side::Left, Side::Right), (Side::Right, Side::Left)] {
            for (k, (a, b)) in plus.contacts(side).iter().zip(minus.contacts(other)).enumerate() {
                same_point(a, b, &format!("{side:?} contact {k} at y = {y}"))?;
            }
        }
    }
}
