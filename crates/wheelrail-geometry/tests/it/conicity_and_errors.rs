//! Equivalent conicity of a cone, and the typed errors.

use crate::common;

use wheelrail_geometry::{
    equivalent_conicity, ContactSolver, GeometryError, Misfit, SearchOptions, Side, Track, Wheelset,
};
use wheelrail_profile::synthetic::{cone_wheel, knife_edge, ConeWheelOptions};
use wheelrail_profile::Profile;

fn cone_solver(gamma: f64) -> ContactSolver {
    let wheel = Profile::from_points(cone_wheel(gamma, &ConeWheelOptions::default()), 0.0).unwrap();
    let rail = Profile::from_points(knife_edge(1e-3), 0.0).unwrap();
    let mut track = Track::symmetric(rail, 0.0);
    // The knife edge (arc ±75°) is only 0.74 mm deep: the gauge is measured
    // 0.5 mm below its top, at s = −ρ sin 60°; the circle centres are then
    // under the tape circles, 0.750 m from the centre.
    let a60 = 60f64.to_radians();
    track.gauge_height = 1e-3 * (1.0 - a60.cos());
    track.gauge = 2.0 * (0.750 - 1e-3 * a60.sin());
    ContactSolver::new(&Wheelset::symmetric(wheel), &track, SearchOptions::default()).unwrap()
}

/// # equivalent_conicity_of_a_cone
///
/// Source: hand derivation (the tangency of `tests/analytic.rs`,
/// `cone_on_knife_edge`, solved for Δr). A cone `z = γ s` (tape circle at
/// `U` = B/2 − s_fb from the centre) on circular knife edges of radius ρ
/// centred under the tape circles. In the wheelset frame the tread is the
/// line `z_w = γ (u_w − U) − r0`; the rail circle's centre must lie ρ below
/// it on both sides. With `Q = ρ + z_c`, subtracting the two sides' tangency
/// conditions and adding them gives
///
/// ```text
///   tan φ = γ y / (U − γ Q),      Q cos φ = ρ √(1+γ²) + r0 + γ U (1 − cos φ) + y sin φ
/// ```
///
/// and the feet of the perpendiculars give `s*_L − s*_R`, so
///
/// ```text
///   Δr = 2γ [ y cos φ + (Q + γ U) sin φ ] / (1 + γ²)
///      = 2γ y U / (U − γ Q0) + O(y³),       Q0 = r0 + ρ √(1+γ²)
/// ```
///
/// (for ρ → 0 the textbook roll correction `γ / (1 − γ r0/U)`). Here the
/// cubic term changes γ_e by ~1e-7 relative; the test integrates the exact
/// Δr(y) of the two equations (fixed point) with the harmonic-linearisation
/// integral (composite Simpson, 2000 intervals) and also checks the closed
/// form `γ U / (U − γ Q0)`.
#[test]
fn equivalent_conicity_of_a_cone() {
    let (gamma, rho, r0, u) = (0.05f64, 1e-3f64, 0.460f64, 0.750f64);
    let solver = cone_solver(gamma);
    let delta_r = |y: f64| {
        let mut q = r0 + rho * (1.0 + gamma * gamma).sqrt();
        let mut phi = 0.0f64;
        for _ in 0..50 {
            phi = (gamma * y / (u - gamma * q)).atan();
            q = (rho * (1.0 + gamma * gamma).sqrt() + r0 + gamma * u * (1.0 - phi.cos()) + y * phi.sin()) / phi.cos();
        }
        2.0 * gamma * (y * phi.cos() + (q + gamma * u) * phi.sin()) / (1.0 + gamma * gamma)
    };
    let amp = 3e-3;
    let n = 2000;
    let h = std::f64::consts::PI / n as f64;
    let f = |k: usize| {
        let psi = -std::f64::consts::FRAC_PI_2 + k as f64 * h;
        delta_r(amp * psi.sin()) * psi.sin()
    };
    let simpson = (f(0) + f(n) + (1..n).map(|k| if k % 2 == 1 { 4.0 } else { 2.0 } * f(k)).sum::<f64>()) * h / 3.0;
    let exact = simpson / (std::f64::consts::PI * amp);
    let q0 = r0 + rho * (1.0 + gamma * gamma).sqrt();
    let closed = gamma * u / (u - gamma * q0);
    assert!((exact - closed).abs() < 1e-6 * closed, "{exact} vs {closed}");
    let ge = equivalent_conicity(&solver, amp, &[], 16).unwrap();
    assert!((ge - exact).abs() < 1e-5 * exact, "γe {ge} vs hand derivation {exact}");
}

/// Gauge 3 m: the wheels hang in the air between the rails. The solver's
/// fit check reports the centred search's `NoContact` inside `DoesNotFit`.
#[test]
fn wheels_off_the_rails_is_no_contact() {
    let (ws, mut tr) = common::mbench();
    tr.gauge = 3.0;
    match ContactSolver::new(&ws, &tr, SearchOptions::default()) {
        Err(GeometryError::DoesNotFit {
            problem: Misfit::CentredSearchFailed(e),
            ..
        }) => match *e {
            GeometryError::NoContact { shift, side } => {
                assert_eq!(shift, 0.0);
                assert_eq!(side, Side::Left);
            }
            other => panic!("{other:?}"),
        },
        other => panic!("{other:?}"),
    }
}

#[test]
fn yaw_is_not_supported_yet() {
    let (ws, tr) = common::mbench();
    let options = SearchOptions {
        yaw: 1e-3,
        ..SearchOptions::default()
    };
    assert!(matches!(
        ContactSolver::new(&ws, &tr, options),
        Err(GeometryError::YawNotSupported { .. })
    ));
}

#[test]
fn wheel_for_rail_is_rejected() {
    let (ws, _) = common::mbench();
    let tr = Track::symmetric(ws.left.clone(), 0.0);
    assert!(matches!(
        ContactSolver::new(&ws, &tr, SearchOptions::default()),
        Err(GeometryError::WrongProfileKind { .. })
    ));
}
