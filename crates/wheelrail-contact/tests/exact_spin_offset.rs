//! exact_spin_offset — CONTACT's `facphi` through the model registry.
//!
//! Source: the definition of the offset (exact::tangential, T2a; CONTACT's
//! `set_tang_rhs`): with offset f the spin part of the rigid slip is taken
//! at x + f·dx, w = (ξ − φ y, η + φ (x + f dx)), which is exactly the rigid
//! slip of offset 0 with the lateral creepage η + φ f dx. Kalker's linear
//! theory (Mz = c³GC23 η − c⁴GC33 φ, Fy = −c²GC22 η − c³GC23 φ) then says
//! which way the offset moves the forces of a spin: for φ > 0 and f > 0,
//! Fy falls and Mz rises.
//! Goal: a spec built by the registry with `spin_offset` = f equals the
//! model without offset at the shifted η (to 1e-6 μN, the solver's
//! tolerance is 1e-8), and moves Fy and Mz the way the linear theory says.
//! Patch: CONTACT's example ellipse a = 8 mm, b = 4 mm, N = 82 kN,
//! G = 82 GPa, ν = 0.28; 20 × 20 elements, margin 0.1 raised to 2/(n − 2)
//! = 1/9 per axis on this grid (Exact::ellipse_gap), so dx = 2a(1 + 1/9)/20.
//! Pure spin φ = 0.1 1/m (full stick at μ = 0.3).

use wheelrail_contact::creep::{CreepInput, Creepage, EllipticPatch, ExactSpec, ModelSpec};
use wheelrail_contact::exact::model::{Exact, ExactGrid};

/// Agreement to 1e-6 of `scale` (μN for forces, μN·c for Mz: a zero
/// component is solver noise, not a relative error).
fn close(a: f64, b: f64, scale: f64, what: &str) {
    assert!((a - b).abs() <= 1e-6 * scale, "{what}: {a} vs {b}");
}

#[test]
fn spin_offset_is_a_lateral_creepage_of_phi_f_dx() {
    let patch = EllipticPatch::new(8e-3, 4e-3, 82000.0, 82e9, 0.28).unwrap();
    let phi = 0.1;
    let f = 1.0 / 6.0;
    let mut spec = ExactSpec {
        grid: ExactGrid { nx: 20, ny: 20 },
        ..ExactSpec::default()
    };
    spec.tangential.spin_offset = f;
    let with_offset = ModelSpec::Exact(spec).build().unwrap();
    let plain = Exact::new(20, 20).unwrap();
    let input = |eta: f64| CreepInput::ellipse(patch, 0.3, Creepage::new(0.0, eta, phi));
    let dx = 2.0 * 8e-3 * (1.0 + 1.0 / 9.0) / 20.0;

    let got = with_offset.forces(&input(0.0)).unwrap();
    let shifted = wheelrail_contact::creep::CreepModel::forces(&plain, &input(phi * f * dx)).unwrap();
    let mu_n = 0.3 * 82000.0;
    let c = (8e-3f64 * 4e-3).sqrt();
    close(got.fx, shifted.fx, mu_n, "Fx");
    close(got.fy, shifted.fy, mu_n, "Fy");
    close(got.mz.unwrap(), shifted.mz.unwrap(), mu_n * c, "Mz");

    let none = wheelrail_contact::creep::CreepModel::forces(&plain, &input(0.0)).unwrap();
    assert!(got.fy < none.fy, "Fy {} vs {}", got.fy, none.fy);
    assert!(got.mz.unwrap() > none.mz.unwrap(), "Mz {:?} vs {:?}", got.mz, none.mz);
}
