//! Kalker's linear theory and the modified Vermeulen–Johnson law behind the
//! creep-model interface.
//!
//! Sources: Moas 1987 eqs 2.11–2.12 (linear theory); Vermeulen & Johnson
//! 1964 / Shen, Hedrick & Elkins 1983 (the saturation cubic
//! β − β²/3 + β³/27, evaluated here by hand as fractions). Patch: Kalker's
//! table row a/b = 1 at ν = 0.25 (C11 = 4.12, C22 = 3.67, C23 = 1.47,
//! Kalker 1990 Table E.3), so the coefficients are table values, not
//! interpolants. With spin, Mz uses C33 from the table our exact solver
//! computed (data/reference/c33-exact.md; C33 = 1.18 on this circle);
//! tests/c33.rs checks it by hand and against the exact solver.

use approx::assert_relative_eq;
use wheelrail_contact::creep::{CreepInput, CreepModel, Creepage, EllipticPatch, Heuristic, Linear};
use wheelrail_contact::CreepError;
use wheelrail_contact::CreepMatrix;

const G: f64 = 80e9;
const NU: f64 = 0.25;
const N: f64 = 100e3;
const MU: f64 = 0.4;

fn circle() -> EllipticPatch {
    EllipticPatch::new(5e-3, 5e-3, N, G, NU).unwrap()
}

fn input(patch: EllipticPatch, xi: f64, eta: f64, phi: f64) -> CreepInput {
    CreepInput::ellipse(patch, MU, Creepage::new(xi, eta, phi))
}

#[test]
fn linear_is_the_kalker_matrix_product() {
    for (a, b) in [(5e-3, 5e-3), (7e-3, 4e-3), (3e-3, 9e-3)] {
        let patch = EllipticPatch::new(a, b, N, G, 0.28).unwrap();
        let m = CreepMatrix::new(a, b, G, 0.28).unwrap();
        for (xi, eta) in [(1e-3, 0.0), (0.0, -2e-3), (3e-4, 7e-4)] {
            let f = Linear.forces(&input(patch, xi, eta, 0.0)).unwrap();
            let r = m.forces(xi, eta, 0.0);
            assert_eq!(f.fx, r.f_long);
            assert_eq!(f.fy, r.f_lat);
            // φ = 0: Mz = f12 η needs no C33
            assert_eq!(f.mz, Some(m.f12 * eta));
        }
        // with spin: Fy = −f11 η − f12 φ, Mz = f12 η − f22 φ with f22 = c⁴ G C33
        // (C33 from our computed table, data/reference/c33-exact.md)
        let f = Linear.forces(&input(patch, 0.0, 1e-3, 0.3)).unwrap();
        assert_eq!(f.fy, -m.f11 * 1e-3 - m.f12 * 0.3);
        let c33 = patch.kalker.c33.unwrap();
        let f22 = (a * b) * (a * b) * G * c33;
        approx::assert_relative_eq!(f.mz.unwrap(), m.f12 * 1e-3 - f22 * 0.3, max_relative = 1e-12);
    }
}

#[test]
fn linear_uses_the_table_values_on_a_circle() {
    // c² = a², Fx = −a² G C11 ξ with C11 = 4.12 (Kalker 1990 Table E.3, a/b = 1, ν = 0.25)
    let p = circle();
    let f = Linear.forces(&input(p, 1e-4, 0.0, 0.0)).unwrap();
    assert_relative_eq!(f.fx, -25e-6 * G * 4.12 * 1e-4, max_relative = 1e-14);
    let f = Linear.forces(&input(p, 0.0, 1e-4, 0.0)).unwrap();
    assert_relative_eq!(f.fy, -25e-6 * G * 3.67 * 1e-4, max_relative = 1e-14);
    assert_relative_eq!(f.mz.unwrap(), 125e-9 * G * 1.47 * 1e-4, max_relative = 1e-14);
}

#[test]
fn heuristic_closed_form_pure_longitudinal_circle() {
    // β = F_lin/(μN) chosen; ξ = β μN / (a² G C11); |Fx| = μN (β − β²/3 + β³/27) for β ≤ 3, μN above.
    // Hand values: β = 0.5 → 11.375/27, β = 1 → 19/27, β = 2 → 38/27 − ... = (54 − 36 + 8)/27 = 26/27,
    // β = 3 → 1, β = 4 → 1.
    let p = circle();
    let mu_n = MU * N;
    let f_per_xi = 25e-6 * G * 4.12;
    for (beta, expected) in [
        (0.5, 11.375 / 27.0),
        (1.0, 19.0 / 27.0),
        (2.0, 26.0 / 27.0),
        (3.0, 1.0),
        (4.0, 1.0),
    ] {
        let xi = beta * mu_n / f_per_xi;
        let f = Heuristic.forces(&input(p, xi, 0.0, 0.0)).unwrap();
        assert_relative_eq!(-f.fx / mu_n, expected, max_relative = 1e-12);
        assert_eq!(f.fy, 0.0);
        // braking the other way: the force flips
        let g = Heuristic.forces(&input(p, -xi, 0.0, 0.0)).unwrap();
        assert_eq!(g.fx, -f.fx);
    }
}

#[test]
fn heuristic_matches_linear_at_small_creepage() {
    let p = EllipticPatch::new(6e-3, 4e-3, N, G, 0.28).unwrap();
    for (xi, eta) in [(1e-8, 0.0), (0.0, 1e-8), (7e-9, -3e-9)] {
        let l = Linear.forces(&input(p, xi, eta, 0.0)).unwrap();
        let h = Heuristic.forces(&input(p, xi, eta, 0.0)).unwrap();
        // ε = 1 − β/3 + …, β ~ 1e-4 here
        let beta = l.fx.hypot(l.fy) / (MU * N);
        assert!(beta < 1e-3);
        assert_relative_eq!(h.fx, l.fx, max_relative = beta);
        assert_relative_eq!(h.fy, l.fy, max_relative = beta);
    }
}

#[test]
fn heuristic_saturates_from_below_and_is_monotone() {
    let p = EllipticPatch::new(6e-3, 4e-3, N, G, 0.28).unwrap();
    let mu_n = MU * N;
    let mut last = 0.0;
    for i in 1..=400 {
        let s = 1e-4 * i as f64; // up to 0.04: β ≈ 7 at the end
        let f = Heuristic.forces(&input(p, 0.6 * s, 0.8 * s, 0.0)).unwrap();
        let r = f.fx.hypot(f.fy);
        assert!(r <= mu_n, "{r} > μN at s = {s}");
        assert!(r >= last - 1e-13 * mu_n, "not monotone at s = {s}"); // rounding at the flat top β ≈ 3
                                                                      // the direction of the force is that of the linear force
        assert_relative_eq!(f.fy / f.fx, 0.8 / 0.6 * ratio_c22_c11(&p), max_relative = 1e-12);
        last = r;
    }
    assert_relative_eq!(last, mu_n, max_relative = 1e-12);
}

fn ratio_c22_c11(p: &EllipticPatch) -> f64 {
    p.kalker.c22 / p.kalker.c11
}

#[test]
fn mirror_flips_lateral_force_and_spin_moment() {
    let p = EllipticPatch::new(6e-3, 4e-3, N, G, 0.28).unwrap();
    for m in [&Linear as &dyn CreepModel, &Heuristic] {
        for (xi, eta, phi) in [(1e-3, 2e-3, 0.0), (-4e-3, 1e-3, 0.0), (2e-3, -3e-3, 0.7)] {
            let c = Creepage::new(xi, eta, phi);
            let f = m.forces(&CreepInput::ellipse(p, MU, c)).unwrap();
            let g = m.forces(&CreepInput::ellipse(p, MU, c.mirrored())).unwrap();
            assert_eq!(g.fx, f.fx, "{}", m.name());
            assert_eq!(g.fy, -f.fy, "{}", m.name());
            assert!(f.mz.is_some(), "{}: Mz with C33 known", m.name());
            assert_eq!(g.mz, f.mz.map(|v| -v), "{}", m.name());
        }
    }
}

#[test]
fn with_load_scales_semi_axes_by_the_cube_root() {
    let p = EllipticPatch::new(6e-3, 4e-3, N, G, 0.28).unwrap();
    let q = p.with_load(8.0 * N).unwrap();
    assert_relative_eq!(q.a, 12e-3, max_relative = 1e-15);
    assert_relative_eq!(q.b, 8e-3, max_relative = 1e-15);
    assert_eq!(q.kalker, p.kalker);
    assert_eq!(
        q.kalker,
        EllipticPatch::new(12e-3, 8e-3, 8.0 * N, G, 0.28).unwrap().kalker
    );
}

#[test]
fn bad_inputs_are_typed_errors() {
    let p = circle();
    let bad_mu = CreepInput::ellipse(p, 0.0, Creepage::new(1e-3, 0.0, 0.0));
    assert!(matches!(
        Heuristic.forces(&bad_mu),
        Err(CreepError::InvalidFriction { .. })
    ));
    let nan = input(p, f64::NAN, 0.0, 0.0);
    assert!(matches!(Linear.forces(&nan), Err(CreepError::InvalidCreepage { .. })));
    assert!(matches!(
        EllipticPatch::new(1e-3, 1e-3, -1.0, G, NU),
        Err(CreepError::InvalidNormalLoad { .. })
    ));
    assert!(EllipticPatch::new(0.0, 1e-3, N, G, NU).is_err());
    assert!(EllipticPatch::new(1e-3, 1e-3, N, G, 0.6).is_err());
}

#[test]
fn heuristic_never_exceeds_mu_n_even_by_rounding() {
    // β > 3: ε = 1/β, so |F| = μN up to rounding; the law clamps it to ≤ μN.
    let p = EllipticPatch::new(6e-3, 4e-3, N, G, 0.28).unwrap();
    let mu_n = MU * N;
    for i in 0..2000 {
        let s = 0.0155 * (1.0 + 0.37 * i as f64);
        for (cx, cy) in [(1.0, 0.0), (0.6, 0.8), (-0.3, 0.2), (0.0, -1.0)] {
            let f = Heuristic.forces(&input(p, cx * s, cy * s, 0.0)).unwrap();
            assert!(f.fx.hypot(f.fy) <= mu_n, "s = {s}");
            let l = Linear.forces(&input(p, cx * s, cy * s, 0.0)).unwrap();
            if l.fx.hypot(l.fy) > 3.0 * mu_n {
                assert!(f.fx.hypot(f.fy) >= mu_n * (1.0 - 1e-14), "s = {s}");
            }
        }
    }
}

#[test]
fn creepages_beyond_the_accepted_range_are_errors_not_nan() {
    let p = circle();
    for (xi, eta, phi) in [
        (1e308, 0.0, 0.0),
        (0.0, -2e6, 0.0),
        (0.0, 0.0, 1e300),
        (f64::INFINITY, 0.0, 0.0),
    ] {
        for m in [&Linear as &dyn CreepModel, &Heuristic] {
            assert!(
                matches!(
                    m.forces(&input(p, xi, eta, phi)),
                    Err(CreepError::InvalidCreepage { .. })
                ),
                "{} at ({xi}, {eta}, {phi})",
                m.name()
            );
        }
    }
    // the largest accepted creepage gives finite, saturated forces
    let f = Heuristic.forces(&input(p, 1e6, -1e6, 1e9)).unwrap();
    assert!(f.fx.is_finite() && f.fy.is_finite());
}
