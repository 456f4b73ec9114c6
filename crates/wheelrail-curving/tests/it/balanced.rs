//! # balanced_running_trends
//!
//! Sources: (1) balanced running, φ_D = 0: the body forces are balanced by
//! the normal forces (Moas 1987 §5.4, "the left and right normal loads are
//! nearly equal for φ_D equal to zero"); with symmetric profiles the
//! difference N_L − N_R is of second order (the contact positions and the
//! lateral creep forces are small); (2) first-order behaviour near φ_D = 0:
//! the lateral unbalance `m g φ_D` is linear in φ_D, so θ − θ(0) and
//! N_L − N_R are proportional to φ_D for small φ_D (ratio of the responses
//! at 2φ and φ equal to 2; the unbalance taken exact in the cant,
//! `V²/R cos φ_SE − g sin φ_SE`, so that "balanced" means no lateral body
//! force at all), with N_L > N_R for φ_D > 0 in a right-hand
//! curve (the thesis' Fig. 29 trend: the overturning moment loads the
//! outer wheel).
//! Parameters: synthetic cone (γ = 0.05) on 0.3 m circular rails, heuristic
//! creep, W = 100 kN, μ = 0.3, R = 2000 m, φ_SE = 0.05, φ_D ∈ {0, 2, 4} mrad.
use crate::common;

use wheelrail_contact::creep::Heuristic;
use wheelrail_curving::*;

#[test]
fn balanced_equal_loads_and_linear_trends() {
    let (_, geometry) = common::cone();
    let load = WheelsetLoad::new(100e3);
    let problem = CurvingProblem {
        geometry,
        load,
        friction: 0.3,
        model: &Heuristic,
        newton: NewtonOptions::default(),
        terms: Terms::default(),
        validity: Validity::default(),
        patches: wheelrail_curving::PatchSource::Hertz,
    };
    let (radius, cant): (f64, f64) = (2000.0, 0.05);
    // u = (V²/R cos φ_SE − g sin φ_SE)/g: the lateral body force over W
    // in the canted track frame (exact in the cant, as the solver's
    // equations); u = 0 is balanced running. The thesis' φ_D = V²/(Rg) − φ_SE
    // differs from u by O(φ_SE³) (4.2e-5 at φ_SE = 0.05).
    let at = |u: f64| {
        let speed = (radius * load.gravity * (u + cant.sin()) / cant.cos()).sqrt();
        let op = Operating {
            speed,
            radius,
            direction: CurveDirection::Right,
            superelevation: cant,
        };
        let v2r = speed * speed / radius;
        assert!(((v2r * cant.cos() - load.gravity * cant.sin()) / load.gravity - u).abs() < 1e-12);
        assert!((op.cant_deficiency(load.gravity) - u).abs() < 1e-4);
        let s = solve(&problem, &op, None).unwrap();
        assert_eq!(s.regime, Regime::SinglePoint);
        let (l, r) = (&s.contacts[0], &s.contacts[1]);
        // rigid-lever share of the load for the shifted centre (roll and
        // vertical equations without lateral forces): N_L p_L + N_R p_R = 0
        let (p_l, p_r) = (l.y_track - s.x, r.y_track - s.x);
        let lever = load.axle_load * (p_l + p_r) / (p_r - p_l);
        (s.yaw, l.n - r.n, lever)
    };
    let (yaw0, dn0, lever0) = at(0.0);
    eprintln!("balanced: N_L − N_R = {dn0} N, lever share {lever0} N");
    assert!(
        (dn0 - lever0).abs() < 1e-4 * load.axle_load,
        "balanced: N_L − N_R = {dn0} N vs {lever0} N"
    );
    assert!(dn0.abs() < 1e-2 * load.axle_load);
    let (yaw1, dn1, _) = at(2e-3);
    let (yaw2, dn2, _) = at(4e-3);
    let ryaw = (yaw2 - yaw0) / (yaw1 - yaw0);
    let rdn = (dn2 - dn0) / (dn1 - dn0);
    eprintln!("yaw {yaw0:e} {yaw1:e} {yaw2:e} (ratio {ryaw}); ΔN {dn0} {dn1} {dn2} (ratio {rdn})");
    assert!((ryaw - 2.0).abs() < 0.05, "yaw ratio {ryaw}");
    assert!((rdn - 2.0).abs() < 0.05, "ΔN ratio {rdn}");
    assert!(dn1 > dn0, "N_L grows with φ_D");
    assert!(
        yaw1 < yaw0,
        "θ decreases with φ_D (the lateral creep force points inward)"
    );
}
