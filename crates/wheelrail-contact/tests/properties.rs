//! Property tests (issue #14, item 6) of the Hertz solution and the creep
//! models, on random valid inputs. The expected values are identities and
//! symmetries, not our own earlier outputs:
//!
//! * Hertz: the load is the integral of the semi-ellipsoidal pressure,
//!   N = (2/3) π a b p0 (Johnson 1985 eq. 3.58); a (along x, the direction
//!   of the curvature A) is the long semi-axis when A ≤ B (the ellipse is
//!   longest across the larger curvature's direction, Johnson §4.2); the
//!   axes swap with A and B (the problem turned by 90°).
//! * Creep models: |F| ≤ μN (Coulomb's law holds pointwise, so the total
//!   tangential force cannot exceed μ times the normal load) for every
//!   saturating model (heuristic, FASTSIM, Polach, exact; not `linear`,
//!   which is unbounded by definition: Kalker's linear theory, see
//!   `creep/linear.rs`); and every model is odd in the creepage vector:
//!   F(−ξ, −η, −φ) = −F(ξ, η, φ) for Fx, Fy and Mz (reversing every slip
//!   reverses every traction; Fx alone is not odd in ξ when η or φ ≠ 0).
//!
//! Case counts are capped so the file runs in a few seconds (the exact
//! theory on a 10 × 10 grid, 48 cases). The oddness holds to 1e-12 of μN for
//! every model, the exact theory's iterative solver included: its
//! iterations are sign-symmetric.
use proptest::prelude::*;
use wheelrail_contact::creep::registry::{ExactSpec, ModelKind, ModelSpec};
use wheelrail_contact::creep::{CreepForces, CreepInput, Creepage, EllipticPatch};
use wheelrail_contact::exact::model::ExactGrid;
use wheelrail_contact::hertz::{hertz_ellipse, HertzGeometry};

/// log-uniform in [lo, hi]
fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.ln()..hi.ln()).prop_map(f64::exp)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// N = (2/3) π a b p0; a ≥ b when A ≤ B; swapping A and B swaps a and b.
    #[test]
    fn hertz_load_is_the_pressure_integral_and_the_long_axis_lies_along_the_smaller_curvature(
        a_curv in log_uniform(1e-2, 1e2),
        ratio in log_uniform(1.0, 1e3),
        load in log_uniform(1.0, 1e6),
        e_star in log_uniform(1e9, 3e11),
    ) {
        let b_curv = a_curv * ratio; // A ≤ B
        let h = hertz_ellipse(&HertzGeometry::new(a_curv, b_curv), load, e_star).unwrap();
        let p = 2.0 / 3.0 * std::f64::consts::PI * h.a * h.b * h.p0;
        prop_assert!((p / load - 1.0).abs() < 1e-12, "P {p} vs N {load}");
        prop_assert!(h.a >= h.b, "a {} < b {} with A {a_curv} <= B {b_curv}", h.a, h.b);
        let t = hertz_ellipse(&HertzGeometry::new(b_curv, a_curv), load, e_star).unwrap();
        prop_assert!((t.a / h.b - 1.0).abs() < 1e-12 && (t.b / h.a - 1.0).abs() < 1e-12,
            "turned: ({}, {}) vs ({}, {})", t.a, t.b, h.b, h.a);
        prop_assert!((t.p0 / h.p0 - 1.0).abs() < 1e-12);
    }
}

/// A random valid elliptic patch: c = √(ab) 2 … 10 mm, a/b 0.2 … 5, N
/// 1 … 100 kN, steel-like G, ν 0 … 0.5.
fn patch() -> impl Strategy<Value = EllipticPatch> {
    (
        log_uniform(2e-3, 1e-2),
        log_uniform(0.2, 5.0),
        log_uniform(1e3, 1e5),
        0.0..0.5f64,
    )
        .prop_map(|(c, g, n, nu)| EllipticPatch::new(c * g.sqrt(), c / g.sqrt(), n, 8e10, nu).unwrap())
}

/// Creepages around and beyond saturation: |ξ|, |η| ≤ 0.01, |φ| ≤ 5 1/m
/// (c φ up to 0.05).
fn creepage() -> impl Strategy<Value = Creepage> {
    (-0.01..0.01f64, -0.01..0.01f64, -5.0..5.0f64).prop_map(|(x, e, p)| Creepage::new(x, e, p))
}

fn spec(kind: ModelKind) -> ModelSpec {
    match kind {
        // a small grid: the exact theory is the expensive one
        ModelKind::Exact => ModelSpec::Exact(ExactSpec {
            grid: ExactGrid { nx: 10, ny: 10 },
            ..ExactSpec::default()
        }),
        k => ModelSpec::default_for(k),
    }
}

/// `kind` within μN (unless linear) and odd in the creepage vector, with
/// `tol` a fraction of μN (the model's own discretisation of the bound and
/// its solver tolerance).
fn check(kind: ModelKind, patch: EllipticPatch, mu: f64, c: Creepage, tol: f64) -> Result<(), TestCaseError> {
    let model = spec(kind).build().unwrap();
    let input = CreepInput::ellipse(patch, mu, c);
    let mu_n = input.mu_n();
    let f: CreepForces = model.forces(&input).unwrap();
    let minus = model
        .forces(&CreepInput::ellipse(patch, mu, Creepage::new(-c.xi, -c.eta, -c.phi)))
        .unwrap();
    if kind != ModelKind::Linear {
        let t = f.fx.hypot(f.fy);
        prop_assert!(
            t <= mu_n * (1.0 + 1e-9),
            "{}: |F| {t} > μN {mu_n} at {c:?}",
            model.name()
        );
    }
    // scale: μN for the forces, μN c for the moment
    let scale = if kind == ModelKind::Linear {
        f.fx.hypot(f.fy).max(mu_n)
    } else {
        mu_n
    };
    prop_assert!(
        (f.fx + minus.fx).abs() <= tol * scale,
        "{}: Fx {} vs {} at {c:?}",
        model.name(),
        f.fx,
        minus.fx
    );
    prop_assert!(
        (f.fy + minus.fy).abs() <= tol * scale,
        "{}: Fy {} vs {} at {c:?}",
        model.name(),
        f.fy,
        minus.fy
    );
    match (f.mz, minus.mz) {
        (Some(m), Some(n)) => {
            let mscale = scale * patch.c().max(m.abs().max(n.abs()) / scale);
            prop_assert!(
                (m + n).abs() <= tol * mscale,
                "{}: Mz {m} vs {n} at {c:?}",
                model.name()
            );
        }
        (None, None) => {}
        (m, n) => prop_assert!(false, "{}: Mz {m:?} but {n:?} at the opposite creepage", model.name()),
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn closed_form_and_fastsim_models_are_bounded_by_mu_n_and_odd(
        patch in patch(),
        mu in 0.05..0.8f64,
        c in creepage(),
    ) {
        for kind in [ModelKind::Linear, ModelKind::Heuristic, ModelKind::Fastsim, ModelKind::Polach] {
            check(kind, patch, mu, c, 1e-12)?;
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn exact_theory_is_bounded_by_mu_n_and_odd(
        patch in patch(),
        mu in 0.05..0.8f64,
        c in creepage(),
    ) {
        check(ModelKind::Exact, patch, mu, c, 1e-12)?;
    }
}
