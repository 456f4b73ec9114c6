//! Warm starts of the exact theory's rolling solver
//! (`exact::tangential::solve_rolling_from`, `Exact::warm_start`): a start
//! changes the iterations, never the converged solution beyond the solver's
//! tolerance.

use wheelrail_contact::creep::{ContactPatch, CreepInput, CreepModel, Creepage, EllipticPatch};
use wheelrail_contact::exact::model::Exact;
use wheelrail_contact::exact::tangential::{solve_rolling, solve_rolling_from, TangentialOptions, TractionStart};
use wheelrail_contact::exact::{solve_normal, Grid, HalfSpace, Influence, NormalOptions, NormalTarget};

/// CONTACT's Hertzian example ellipse (a = 8, b = 4 mm, N = 82 kN,
/// G = 82 GPa, ν = 0.28) on a 32 × 32 grid: influence and pressure.
fn patch() -> (Influence, Vec<f64>) {
    let m = Exact::new(32, 32).unwrap();
    let e = EllipticPatch::new(8e-3, 4e-3, 82000.0, 82e9, 0.28).unwrap();
    let (grid, gap): (Grid, Vec<f64>) = m.ellipse_gap(&e).unwrap();
    let influence = Influence::new(&grid, &HalfSpace::new(82e9, 0.28).unwrap());
    let normal = solve_normal(&influence, &gap, NormalTarget::Load(82000.0), &NormalOptions::default()).unwrap();
    (influence, normal.pressure)
}

/// warm_start_converges_to_the_cold_solution
///
/// Source: a second route (the cold, nested start of `solve_rolling`) on
/// the same discrete problem; the fixed point of the friction law is
/// unique, so both must agree to the tolerance (1e-8 of the traction
/// scale μ p_max here; forces to 1e-6 of μN allows for the sum over
/// ~700 elements).
/// Goal: starts from (a) the solution itself, (b) the solution of a
/// creepage 1e-4 relative away (a curving Jacobian column), (c) a
/// solution of another creepage direction, (d) a start far outside the
/// traction bound: all converge to the cold forces; (a) and (b) in fewer
/// Newton steps than the cold solve.
/// Grid: 32 × 32, partial slip with spin (ξ = 1e-3, η = −5e-4, φ = 0.4 1/m), μ = 0.3.
#[test]
fn warm_start_converges_to_the_cold_solution() {
    let (influence, pressure) = patch();
    let o = TangentialOptions::default();
    let mu = 0.3;
    let c = Creepage::new(1e-3, -5e-4, 0.4);
    let cold = solve_rolling(&influence, &pressure, mu, c, &o).unwrap();
    let mu_n = mu * 82000.0;
    let near = solve_rolling(&influence, &pressure, mu, Creepage::new(1.0001e-3, -5e-4, 0.4), &o).unwrap();
    let other = solve_rolling(&influence, &pressure, mu, Creepage::new(-2e-3, 1e-3, -0.2), &o).unwrap();
    let huge: Vec<f64> = pressure.iter().map(|p| 50.0 * p).collect();
    let starts = [
        ("itself", cold.tx.clone(), cold.ty.clone(), true),
        ("near creepage", near.tx.clone(), near.ty.clone(), true),
        ("other creepage", other.tx.clone(), other.ty.clone(), false),
        ("outside the bound", huge.clone(), huge, false),
    ];
    for (what, tx, ty, fewer) in starts {
        let warm = solve_rolling_from(
            &influence,
            &pressure,
            mu,
            c,
            &o,
            Some(TractionStart { tx: &tx, ty: &ty }),
        )
        .unwrap();
        for (name, a, b) in [("Fx", warm.fx, cold.fx), ("Fy", warm.fy, cold.fy)] {
            assert!((a - b).abs() <= 1e-6 * mu_n, "{what}: {name} {a} vs cold {b}");
        }
        assert!(
            (warm.mz - cold.mz).abs() <= 1e-6 * mu_n * 8e-3,
            "{what}: Mz {} vs {}",
            warm.mz,
            cold.mz
        );
        if fewer {
            assert!(
                warm.iterations < cold.iterations,
                "{what}: {} Newton steps warm vs {} cold",
                warm.iterations,
                cold.iterations
            );
        }
    }
    // a start of the wrong length is ignored: the cold result, bit for bit
    let short = vec![0.0; 3];
    let ignored = solve_rolling_from(
        &influence,
        &pressure,
        mu,
        c,
        &o,
        Some(TractionStart { tx: &short, ty: &short }),
    )
    .unwrap();
    assert_eq!(ignored.fx.to_bits(), cold.fx.to_bits());
}

/// model_warm_start_equals_cold_model
///
/// Source: second method — the same `Exact` model without warm start.
/// Goal: a sequence of creep-model evaluations on one patch with changing
/// creepages gives, with `warm_start = true`, the forces of the cold model
/// to 1e-6 μN.
/// Grid: 32 × 32 (CONTACT's example ellipse).
#[test]
fn model_warm_start_equals_cold_model() {
    let cold = Exact::new(32, 32).unwrap();
    let warm = Exact {
        warm_start: true,
        ..Exact::new(32, 32).unwrap()
    };
    let e = EllipticPatch::new(8e-3, 4e-3, 82000.0, 82e9, 0.28).unwrap();
    let mu_n = 0.3 * 82000.0;
    for k in 0..5 {
        let s = 1.0 + 0.25 * k as f64;
        let input = CreepInput {
            patch: ContactPatch::Ellipse(e),
            friction: 0.3,
            creepage: Creepage::new(4e-4 * s, -2e-4 * s, 0.3 - 0.1 * k as f64),
        };
        let a = warm.forces(&input).unwrap();
        let b = cold.forces(&input).unwrap();
        assert!((a.fx - b.fx).abs() <= 1e-6 * mu_n, "step {k}: Fx {} vs {}", a.fx, b.fx);
        assert!((a.fy - b.fy).abs() <= 1e-6 * mu_n, "step {k}: Fy {} vs {}", a.fy, b.fy);
    }
}

/// zero_creepage_after_a_warm_start_gives_no_force
///
/// Source: limit case — without creepage the rigid slip is zero and the
/// steady rolling traction is zero (Kalker 1990 §1.6: the traction is
/// driven by the slip). A warm start from a loaded solution used to be
/// accepted as converged (its residual scale ρ max|w| is zero) and
/// returned the previous creepage's forces; found by the table builder.
/// Grid: 32 × 32 (CONTACT's example ellipse).
#[test]
fn zero_creepage_after_a_warm_start_gives_no_force() {
    let warm = Exact {
        warm_start: true,
        ..Exact::new(32, 32).unwrap()
    };
    let e = EllipticPatch::new(8e-3, 4e-3, 82000.0, 82e9, 0.28).unwrap();
    let input = |c| CreepInput {
        patch: ContactPatch::Ellipse(e),
        friction: 0.3,
        creepage: c,
    };
    let loaded = warm.forces(&input(Creepage::new(1e-3, 0.0, 0.2))).unwrap();
    assert!(loaded.fx.abs() > 1e3);
    let zero = warm.forces(&input(Creepage::new(0.0, 0.0, 0.0))).unwrap();
    assert_eq!((zero.fx, zero.fy, zero.mz), (0.0, 0.0, Some(0.0)), "{zero:?}");
}
