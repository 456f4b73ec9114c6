//! Analytic checks: a cone on a knife edge and two circles.

use wheelrail_geometry::{ContactSolver, SearchOptions, Side, Track, Wheelset};
use wheelrail_profile::synthetic::{circular_arc, cone_wheel, knife_edge, ConeWheelOptions};
use wheelrail_profile::{Profile, ProfileKind};

const R0: f64 = 0.460;
/// Tape circle's outward distance from the track centre: B/2 − s_fb.
const U_TAPE: f64 = 0.680 + 0.070;

fn bisect(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let fa = f(a);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if (f(m) > 0.0) == (fa > 0.0) {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

/// # cone_on_knife_edge
///
/// Source: hand derivation (plane geometry of a line touching a circle).
/// Goal: rolling radii and roll of a rigid coned wheelset on knife-edge rails.
///
/// Wheel: `synthetic::cone_wheel(γ)`, tread `z = γ s` (profile frame), i.e.
/// the wheelset-frame line `u_w = U_TAPE + s`, `z_w = γ s − r0`, angle
/// `α = atan γ`. Rail: `synthetic::knife_edge(ρ)`, a circle of radius ρ, top
/// at z = 0, arc ±75° (only ρ(1 − cos 75°) deep, so the gauge is measured
/// `gauge_height = ρ(1 − cos 60°)` below the top); its gauge point (most
/// gauge-side point no lower than that) is on the arc at `s = −ρ sin 60°`,
/// so the circle centre is at `u_c = G/2 + ρ sin 60°`, `z = −ρ`. The gauge
/// is chosen so that `u_c = U_TAPE`.
///
/// With roll φ (σ = +1 left, −1 right; `φ_σ = σφ`, `y_σ = σy`, `c = cos φ`),
/// the tread line of side σ passes through
/// `P0 = (y_σ + U_TAPE c + r0 sin φ_σ, z_c + U_TAPE sin φ_σ − r0 c)` with
/// direction `(cos β, sin β)`, `β = α + φ_σ`, and unit normal (up)
/// `n = (−sin β, cos β)`. Tangency to the circle from above:
/// `(P0 − C)·n = ρ`, i.e.
///
/// ```text
///   z_c = [ρ + (P0_u − u_c) sin β] / cos β − U_TAPE sin φ_σ + r0 c − ρ
/// ```
///
/// Both sides must give the same `z_c`: a 1-D root in φ (bisection here).
/// The contact is `T = C + ρ n`; its wheel coordinate is
/// `s* = (T − P0)·(cos β, sin β) / √(1 + γ²)` and `r = r0 − γ s*`.
///
/// To first order (ρ → 0, small φ) the contact point on the wheel moves by
/// `y + r0 φ` (rolling about the axle moves the tread under the rail), so
/// `Δr = 2γ(y + r0 φ)` with `φ ≈ Δr / (2 U_TAPE)`:
/// `Δr ≈ 2γ y / (1 − γ r0 / U_TAPE)`, the textbook `r = r0 ± γy` corrected for
/// roll.
#[test]
fn cone_on_knife_edge() {
    let gamma = 0.05;
    let rho = 1e-3;
    let wheel = Profile::from_points(cone_wheel(gamma, &ConeWheelOptions::default()), 0.0).unwrap();
    let rail = Profile::from_points(knife_edge(rho), 0.0).unwrap();
    let a60 = 60f64.to_radians();
    let u_c = U_TAPE;
    let mut track = Track::symmetric(rail, 0.0);
    track.gauge_height = rho * (1.0 - a60.cos());
    track.gauge = 2.0 * (u_c - rho * a60.sin());
    let solver = ContactSolver::new(&Wheelset::symmetric(wheel), &track, SearchOptions::default()).unwrap();
    let alpha = gamma.atan();
    let zc = |phi: f64, sigma: f64, y: f64| {
        let (sp, c) = ((sigma * phi).sin(), phi.cos());
        let beta = alpha + sigma * phi;
        let p0u = sigma * y + U_TAPE * c + R0 * sp;
        (rho + (p0u - u_c) * beta.sin()) / beta.cos() - U_TAPE * sp + R0 * c - rho
    };
    for y in [0.0, 1e-3, -2.5e-3, 4e-3, 8e-3] {
        let phi = bisect(|p| zc(p, 1.0, y) - zc(p, -1.0, y), -0.05, 0.05);
        let z_c = zc(phi, 1.0, y);
        let row = solver.solve(y).unwrap();
        assert!((row.roll - phi).abs() < 1e-9, "y {y}: roll {} vs {phi}", row.roll);
        assert!(
            (row.dz - (z_c - R0)).abs() < 1e-9,
            "y {y}: dz {} vs {}",
            row.dz,
            z_c - R0
        );
        for (side, sigma) in [(Side::Left, 1.0), (Side::Right, -1.0)] {
            let (sp, c) = ((sigma * phi).sin(), phi.cos());
            let beta = alpha + sigma * phi;
            let p0 = (sigma * y + U_TAPE * c + R0 * sp, z_c + U_TAPE * sp - R0 * c);
            let t = (u_c - rho * beta.sin(), -rho + rho * beta.cos());
            let s_star = ((t.0 - p0.0) * beta.cos() + (t.1 - p0.1) * beta.sin()) / (1.0 + gamma * gamma).sqrt();
            let r = R0 - gamma * s_star;
            let p = row.primary(side);
            assert_eq!(row.contacts(side).len(), 1);
            assert!((p.r - r).abs() < 1e-9, "y {y} {side}: r {} vs {r}", p.r);
            assert!(
                (p.y_wheel - s_star).abs() < 1e-8,
                "y {y} {side}: s {} vs {s_star}",
                p.y_wheel
            );
            assert!((p.delta - alpha).abs() < 1e-9, "cone angle: {} vs {alpha}", p.delta);
            // Knife edge: k_rail = 1/ρ (spline through 1° points: 1e-3 relative).
            assert!((p.k_rail * rho - 1.0).abs() < 1e-3, "k_rail {}", p.k_rail);
            assert!(p.k_wheel.abs() < 1e-3, "cone is straight: k_wheel {}", p.k_wheel);
        }
        // First-order check of the derivation: Δr ≈ 2γy / (1 − γ r0 / U_TAPE).
        let first_order = 2.0 * gamma * y / (1.0 - gamma * R0 / U_TAPE);
        assert!((row.delta_r - first_order).abs() < 0.02 * first_order.abs() + 1e-9);
    }
}

/// # circle_on_circle
///
/// Source: hand derivation (two circles touching externally).
/// Goal: contact angle, radii and roll of a convex circular wheel (lateral
/// radius `Rw` = 0.5 m, `synthetic::circular_arc`) on circular rails
/// (`Rr` = 0.3 m), including the roll.
///
/// The wheel arc `z = Rw − √(Rw² − s²)` has its centre at `s = 0, z = Rw`,
/// i.e. at `(U_TAPE, Rw − r0)` in the wheelset frame; rolled and shifted,
/// side σ's centre is `W = (y_σ + U_TAPE c − (Rw − r0) sin φ_σ,
/// z_c + U_TAPE sin φ_σ + (Rw − r0) c)`. The rail arc
/// `z = √(Rr² − s²) − Rr`, `|s| ≤ 50 mm`, is only 4.2 mm deep; the gauge is
/// measured `gauge_height = Rr − √(Rr² − s_g²)` below its top, so its gauge
/// point is at `s = −s_g` (`s_g` = 40 mm) and its centre is
/// `C = (G/2 + s_g, −Rr)`. Touching: `|W − C| = Rw + Rr` on both sides,
/// which gives `z_c(φ)` per side; equal `z_c` → φ (bisection). The contact
/// lies on the line of centres at angle `a = atan2(W_u − C_u, W_z − C_z)`
/// from the vertical; the common tangent's slope angle in the track
/// (outward) frame is `−a`, so `delta = −a − φ_σ`, and on the wheel
/// `s = Rw sin(delta)`, `r = r0 − Rw (1 − cos delta)`; on the rail
/// `s' = Rr sin a`.
#[test]
fn circle_on_circle() {
    let (rw, rr, hw) = (0.5, 0.3, 0.05);
    let wheel = Profile::from_points(circular_arc(rw, 0.06, ProfileKind::Wheel), 0.0).unwrap();
    let rail = Profile::from_points(circular_arc(rr, hw, ProfileKind::Rail), 0.0).unwrap();
    let sg = 0.04;
    let mut track = Track::symmetric(rail, 0.0);
    track.gauge_height = rr - (rr * rr - sg * sg).sqrt();
    let g = track.gauge;
    let solver = ContactSolver::new(&Wheelset::symmetric(wheel), &track, SearchOptions::default()).unwrap();
    let cu = 0.5 * g + sg;
    let centre = |phi: f64, sigma: f64, y: f64, z_c: f64| {
        let (sp, c) = ((sigma * phi).sin(), phi.cos());
        (
            sigma * y + U_TAPE * c - (rw - R0) * sp,
            z_c + U_TAPE * sp + (rw - R0) * c,
        )
    };
    let zc = |phi: f64, sigma: f64, y: f64| {
        let w0 = centre(phi, sigma, y, 0.0);
        -rr + ((rw + rr).powi(2) - (w0.0 - cu).powi(2)).sqrt() - w0.1
    };
    for y in [0.0, 2e-3, -5e-3, 9e-3] {
        let phi = bisect(|p| zc(p, 1.0, y) - zc(p, -1.0, y), -0.05, 0.05);
        let z_c = zc(phi, 1.0, y);
        let row = solver.solve(y).unwrap();
        assert!((row.roll - phi).abs() < 1e-9, "y {y}: roll {} vs {phi}", row.roll);
        assert!((row.dz - (z_c - R0)).abs() < 1e-9);
        for (side, sigma) in [(Side::Left, 1.0), (Side::Right, -1.0)] {
            let w = centre(phi, sigma, y, z_c);
            let a = (w.0 - cu).atan2(w.1 + rr);
            let delta = -a - sigma * phi;
            let p = row.primary(side);
            assert!(
                (p.delta - delta).abs() < 1e-8,
                "y {y} {side}: delta {} vs {delta}",
                p.delta
            );
            assert!((p.y_wheel - rw * delta.sin()).abs() < 1e-8);
            assert!((p.y_rail - rr * a.sin()).abs() < 1e-8);
            assert!((p.r - (R0 - rw * (1.0 - delta.cos()))).abs() < 1e-9);
            assert!((p.k_wheel - 1.0 / rw).abs() < 1e-3 / rw);
            assert!((p.k_rail - 1.0 / rr).abs() < 1e-3 / rr);
            assert!((p.k_wheel_rolling - delta.cos() / p.r).abs() < 1e-12);
        }
    }
}
