//! # boocock1969_pure_rolling_line
//!
//! Source: the classical steady-curving result for a free wheelset with
//! linear creep (D. Boocock, J. Mech. Eng. Sci. 11 (1969) 556–566;
//! D.E. Newland, J. Eng. Ind. 91 (1969) 908–918): neglecting spin creep and
//! the gravitational stiffness, a free wheelset at balanced speed settles
//! on its pure-rolling line with zero yaw.
//!
//! Derivation in our equations (docs/curving.md §6): with φ = 0 and no
//! lateral normal-force resultant, the lateral equation is
//! `Σ Fy cos ε = 0`; `Fy = −c²G C22 η` with `η = −r ρ θ / cos ε` gives
//! θ = 0, then η = 0 and Mz = c³G C23 η = 0. The yaw equation
//! `a (Fx_R − Fx_L) = 0` and the spin equation `r_L Fx_L + r_R Fx_R = 0`
//! then give `Fx_L = Fx_R = 0`, i.e. `ξ_L = ξ_R = 0`:
//!
//! ```text
//! r_L ρ = 1 + y_L / R,  r_R ρ = 1 + y_R / R
//!   ⇒  (r_L − r_R) / (r_L + r_R) = (y_L − y_R) / (2R + y_L + y_R)
//! ```
//!
//! and with `r_L − r_R = 2 γ_e x`, `r_L + r_R ≈ 2 r0`, `y_L − y_R = 2a`:
//! `x = a r0 / (γ_e R)` (Boocock's `y = r0 l / (λ R)`), ρ = 1/r0 to first
//! order (β̇ ≈ 0).
//!
//! Mesh/parameters: synthetic cone (γ = 0.05) on 0.3 m circular rails
//! (`common::cone`), table ±4 mm at 0.1 mm; `Linear` creep, W = 100 kN,
//! μ = 0.3, V = 10 m/s, R = 3000 m and 5000 m, balanced superelevation
//! φ_SE = V²/(R g). γ_e = Δr/(2x) is measured on the geometry table (the
//! rolling-radius conicity of the cone with the wheelset's roll, 0.0526;
//! the bare cone's 0.05 differs by the roll correction `1/(1 − γ r0/u)`,
//! see the geometry crate's `cone_on_knife_edge`).
use crate::common;

use wheelrail_contact::creep::Linear;
use wheelrail_curving::*;

#[test]
fn linear_cone_balanced_pure_rolling_line() {
    let (table, geometry) = common::cone();
    assert!(table.jumps.is_empty(), "the cone geometry has no jump");
    let model = Linear;
    let load = WheelsetLoad::new(100e3);
    let problem = CurvingProblem {
        geometry,
        load,
        friction: 0.3,
        model: &model,
        newton: NewtonOptions::default(),
        terms: Terms {
            spin_creepage: false,
            gravitational_stiffness: false,
        },
        validity: Validity::default(),
        patches: wheelrail_curving::PatchSource::Hertz,
    };
    let r0 = geometry.nominal_radius();
    // rolling-radius conicity from the geometry rows at 1…3 mm
    let gamma_e = table
        .rows
        .iter()
        .filter(|r| r.y > 0.5e-3 && r.y < 3.5e-3)
        .map(|r| r.conicity.unwrap())
        .sum::<f64>()
        / table.rows.iter().filter(|r| r.y > 0.5e-3 && r.y < 3.5e-3).count() as f64;
    assert!((gamma_e - 0.0526).abs() < 1e-3, "γ_e = {gamma_e}");
    for radius in [3000.0, 5000.0] {
        let v: f64 = 10.0;
        let op = Operating {
            speed: v,
            radius,
            direction: CurveDirection::Right,
            superelevation: v * v / (radius * load.gravity),
        };
        assert!(op.cant_deficiency(load.gravity).abs() < 1e-15);
        let s = solve(&problem, &op, None).unwrap();
        let (l, r) = (&s.contacts[0], &s.contacts[1]);
        let a = 0.5 * (l.y_track - r.y_track);
        let x_boocock = a * r0 / (gamma_e * radius);
        // exact pure-rolling condition of our equations
        let lhs = (l.r - r.r) / (l.r + r.r);
        let rhs = (l.y_track - r.y_track) / (2.0 * radius + l.y_track + r.y_track);
        eprintln!(
            "R {radius}: x {:.6} mm (Boocock {:.6} mm), yaw {:e}, β̇ {:e}, pure rolling {lhs:e} vs {rhs:e}",
            s.x * 1e3,
            x_boocock * 1e3,
            s.yaw,
            s.spin_change
        );
        assert!((lhs - rhs).abs() < 1e-6 * rhs, "pure rolling: {lhs} vs {rhs}");
        assert!((s.x - x_boocock).abs() < 0.01 * x_boocock, "x {} vs {x_boocock}", s.x);
        assert!(s.yaw.abs() < 1e-9, "yaw {}", s.yaw);
        // ρ = 2/(r_L + r_R) · (1 + (y_L + y_R)/(2R)): β̇ = V (ρ − 1/r0)
        let rho = (1.0 + l.y_track / radius) / l.r;
        assert!((s.spin_change - v * (rho - 1.0 / r0)).abs() < 1e-6 * v / r0);
        assert!(l.fx.abs() < 1e-3 && r.fx.abs() < 1e-3, "Fx {} {}", l.fx, r.fx);
    }
}
