//! # gap: the undeformed wheel/rail gap on a planar contact reference
//!
//! Source: closed forms (two circles touching externally; Hertz's quadratic
//! gap, Moas 1987 eq. 2.1, with the lateral curvatures that the contact
//! search reports), mirror symmetry of a symmetric wheelset
//! (`docs/conventions.md`), and the contact search's own contact points and
//! jumps (a different algorithm: parallel tangents and vertical gaps, not
//! normal lines).
//! Goal: `gap_surfaces` on the circle pair `circ_r100.prw/.prr` (CONTACT's
//! test bank, R = 100 mm both) and on the Manchester benchmark S1002/UIC60.
//! Grid: the default 401 points over ±20 mm (0.1 mm), `max_gap` 1 mm.

use crate::common;

use common::mbench_solver;
use std::sync::OnceLock;
use wheelrail_geometry::{
    contact_table, gap_surfaces, gap_surfaces_for_row, ContactPoint, ContactSolver, ContactTable, GapOptions,
    GapSurface, GeometryError, SearchOptions, Side, TableOptions, Track, Wheelset,
};
use wheelrail_profile::{parse_profile, Profile};

fn table() -> &'static (ContactSolver, ContactTable) {
    static T: OnceLock<(ContactSolver, ContactTable)> = OnceLock::new();
    T.get_or_init(|| {
        let solver = mbench_solver();
        let table = contact_table(&solver, &TableOptions::default()).unwrap();
        (solver, table)
    })
}

/// The circle pair `circ_r100.prw` on `circ_r100.prr` (both R = 100 mm),
/// smoothed with ℓ = 1 mm (see [`circ_r100_circle_on_circle`]), on the
/// benchmark wheelset dimensions; built once.
fn circles() -> &'static ContactSolver {
    static S: OnceLock<ContactSolver> = OnceLock::new();
    S.get_or_init(|| {
        let wheel = shipped("circ_r100.prw", 1e-3);
        let rail = shipped("circ_r100.prr", 1e-3);
        ContactSolver::new(
            &Wheelset::symmetric(wheel),
            &Track::symmetric(rail, 0.0),
            SearchOptions::default(),
        )
        .unwrap()
    })
}

/// A shipped profile, smoothed with `smoothing` \[m\].
fn shipped(file: &str, smoothing: f64) -> Profile {
    let path = format!("{}/../../data/profiles/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    Profile::from_points(parse_profile(&text, file, None).unwrap(), smoothing).unwrap()
}

/// Index of the grid point `s = 0`.
fn centre(g: &GapSurface) -> usize {
    g.s.iter().position(|s| s.abs() < 1e-12).expect("s = 0 is a grid point")
}

/// Least-squares `h ≈ a + b s + c s²` over `|s| ≤ w`; returns `c`
/// (normal equations, solved by Cramer's rule).
fn quadratic_coefficient(s: &[f64], h: &[f64], w: f64) -> f64 {
    // Sums of s^k (k = 0..4) and of h s^k (k = 0..2).
    let (mut p, mut q) = ([0.0f64; 5], [0.0f64; 3]);
    for (&x, &y) in s.iter().zip(h).filter(|(x, _)| x.abs() <= w) {
        let mut xk = 1.0;
        for (k, pk) in p.iter_mut().enumerate() {
            *pk += xk;
            if k < 3 {
                q[k] += y * xk;
            }
            xk *= x;
        }
    }
    let det3 = |m: [[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let m = [[p[0], p[1], p[2]], [p[1], p[2], p[3]], [p[2], p[3], p[4]]];
    let mc = [[p[0], p[1], q[0]], [p[1], p[2], q[1]], [p[2], p[3], q[2]]];
    det3(mc) / det3(m)
}

/// The normal gap, along the normal of a plane inclined by `theta_p` (outward
/// frame), of a contact pair with vertical gap `g` and common tangent angle
/// `theta` there: the two tangent lines are `g` apart vertically, so a line
/// along `(−sin θ_p, cos θ_p)` crosses them `g cos θ / cos(θ − θ_p)` apart
/// (hand derivation; exact for parallel lines, to O(g·κ·Δs) for the curves).
fn normal_gap(g: f64, theta: f64, theta_p: f64) -> f64 {
    g * theta.cos() / (theta - theta_p).cos()
}

/// Every contact point of the row appears in exactly one surface, with `h0`
/// equal to its normal gap ([`normal_gap`]): 0 (to 1e-9 m) for the primary;
/// returns the largest deviation \[m\].
fn check_contacts(row_contacts: &[ContactPoint], surfaces: &[GapSurface], sigma_roll: f64) -> f64 {
    let held: usize = surfaces.iter().map(|g| g.contact_h0.len()).sum();
    assert_eq!(held, row_contacts.len(), "every contact in one surface");
    let mut worst: f64 = 0.0;
    for c in row_contacts {
        let best = surfaces
            .iter()
            .flat_map(|g| {
                let expect = normal_gap(c.gap, c.delta + sigma_roll, g.angle + sigma_roll);
                g.contact_h0.iter().map(move |h| (h - expect).abs())
            })
            .fold(f64::INFINITY, f64::min);
        assert!(
            best <= 1e-9 + 0.02 * c.gap,
            "contact at y_wheel {}: off by {best:e}",
            c.y_wheel
        );
        worst = worst.max(best);
    }
    worst
}

/// # circ_r100_circle_on_circle
///
/// Source: two circles of radius R = 100 mm (the files' comments `R_wy`,
/// `R_ry`) touching externally; in their common tangent plane the gap is
/// `h0(s) = 2 (R − √(R² − s²))` exactly, `s²/R` (Hertz, `B = 1/R`) near the
/// contact. Profiles smoothed with ℓ = 1 mm as in `wheelrail-profile`'s
/// `circ_r100_curvature` test (the files' 1e-6 mm rounding and a 0.05 µm dip
/// at y = 0 spoil the interpolated curvature by up to 4 %; the smoothing
/// changes a 100 mm circle's curvature by < 1e-5).
/// Tolerances: 1e-9 m for |s| ≤ 1 mm against `s²/R` (the quartic term
/// there is 2.5e-10 m), 5e-9 m everywhere against the exact formula.
/// The rolling curvature at `s = 0` is `cos δ / r` of the contact point,
/// and `k(s)` follows the closed form of the circular wheel (to 1e-6 /m).
#[test]
fn circ_r100_circle_on_circle() {
    let solver = circles();
    let radius = 0.1;
    let exact = |s: f64| 2.0 * (radius - (radius * radius - s * s).sqrt());
    let options = GapOptions::default();
    for (y, side) in [(0.0, Side::Left), (3e-3, Side::Left), (3e-3, Side::Right)] {
        let row = solver.solve(y).unwrap();
        let surfaces = gap_surfaces_for_row(solver, &row, side, &options).unwrap();
        assert_eq!(surfaces.len(), 1);
        let g = &surfaces[0];
        let (mut near, mut far): (f64, f64) = (0.0, 0.0);
        for (&s, &h) in g.s.iter().zip(&g.h0) {
            if s.abs() <= 1e-3 {
                near = near.max((h - s * s / radius).abs());
            }
            far = far.max((h - exact(s)).abs());
        }
        eprintln!(
            "circle y {y} {side}: |h0 − s²/R| ≤ {near:e} (|s| ≤ 1 mm), |h0 − exact| ≤ {far:e} over {} points",
            g.s.len()
        );
        assert!(near < 1e-9, "Hertz limit: {near:e}");
        assert!(far < 5e-9, "circle formula: {far:e}");
        // The grid reaches to where the exact gap passes max_gap (|s| = 9.95 mm).
        let reach = (radius * radius - (radius - 0.5 * options.max_gap).powi(2)).sqrt();
        assert!(
            g.s[0] < -reach + 0.11e-3 && g.s[g.s.len() - 1] > reach - 0.11e-3,
            "{} .. {}",
            g.s[0],
            g.s[g.s.len() - 1]
        );
        let p = row.primary(side);
        let k0 = g.rolling_curvature[centre(g)];
        assert!(
            (k0 - p.delta.cos() / p.r).abs() < 1e-12,
            "k(0) {k0} vs {}",
            p.delta.cos() / p.r
        );
        // k(s) in closed form: the plane is the common tangent, so the wheel
        // point at plane coordinate s is at the arc angle asin(s/R) from the
        // contact on the wheel circle (centre on the normal, R above O): local
        // angle δ_w = δ + asin(s/R), rolling radius r0 − R (1 − cos δ_w)
        // (the tape circle at the circle's bottom), and the lift x²/(2r)
        // along the wheelset vertical seen along the plane normal.
        let mut k_err: f64 = 0.0;
        for (&s, &k) in g.s.iter().zip(&g.rolling_curvature) {
            let a = (s / radius).asin();
            let dw = p.delta + a;
            let r = Wheelset::MBENCH_NOMINAL_RADIUS - radius * (1.0 - dw.cos());
            k_err = k_err.max((k - dw.cos() / (r * a.cos())).abs());
        }
        eprintln!("   k(s) vs closed form: {k_err:e} 1/m");
        assert!(k_err < 1e-6, "k(s): {k_err:e}");
        // h(x, 0) = k(0) x²/2 (the contact point is a grid point).
        assert!((g.at(0.01, 0.0) - 0.5 * k0 * 1e-4).abs() < 1e-12);
    }
}

/// # mbench_hertz_limit
///
/// Source: Hertz's quadratic gap `B s²` with `B = (k_wheel + k_rail)/2` from
/// the contact point's lateral curvatures (Moas 1987 eq. 2.1,
/// `docs/conventions.md`), at y = 3 mm on S1002/UIC60, a single tread
/// contact. A least-squares quadratic over |s| ≤ 1 mm (21 grid points) must
/// give `B` to 0.5 % (the profile's curvature varies by about 0.36 /m per mm
/// there, which an odd term absorbs).
#[test]
fn mbench_hertz_limit() {
    let solver = mbench_solver();
    let row = solver.solve(3e-3).unwrap();
    assert_eq!(row.left.len(), 1, "single contact");
    let p = row.primary(Side::Left);
    let b = 0.5 * (p.k_wheel + p.k_rail);
    let g = &gap_surfaces_for_row(&solver, &row, Side::Left, &GapOptions::default()).unwrap()[0];
    let c = quadratic_coefficient(&g.s, &g.h0, 1e-3);
    eprintln!("y 3 mm: fitted {c} 1/m vs B = {b} 1/m ({:e})", c / b - 1.0);
    assert!((c / b - 1.0).abs() < 5e-3, "fitted {c} vs B {b}");
    let k0 = g.rolling_curvature[centre(g)];
    assert!((k0 - p.k_wheel_rolling).abs() < 1e-12);
}

/// # mbench_mirror
///
/// Source: mirror symmetry (`docs/conventions.md`): on the symmetric
/// S1002/UIC60 wheelset the left wheel at +y and the right wheel at −y are
/// mirror images, so `s` (toward the field side on both) sees the same
/// `h0(s)`, `k(s)` and contact angle, the reference point is mirrored in the
/// track frame, and the patch `y` flips sign. Shifts: centred, a single
/// tread contact, the tread jump near 4.8 mm and inside the flange onset.
#[test]
fn mbench_mirror() {
    let (solver, t) = table();
    let jump = t
        .jumps
        .iter()
        .find(|j| j.side == Side::Left && !j.flange && j.shift > 4e-3)
        .unwrap()
        .shift;
    let onset = 0.5 * (t.flange_near_contact_left.unwrap() + t.x_f_left.unwrap());
    let options = GapOptions::default();
    let mut worst: f64 = 0.0;
    for y in [0.0, 2e-3, jump, onset] {
        let a = gap_surfaces(solver, y, Side::Left, &options).unwrap();
        let b = gap_surfaces(solver, -y, Side::Right, &options).unwrap();
        assert_eq!(a.len(), b.len(), "y {y}");
        for (p, q) in a.iter().zip(&b) {
            assert_eq!(p.s.len(), q.s.len(), "y {y}");
            assert!((p.angle - q.angle).abs() < 1e-10);
            assert!((p.origin_track.0 + q.origin_track.0).abs() < 1e-10);
            assert!((p.origin_track.1 - q.origin_track.1).abs() < 1e-10);
            assert_eq!(p.patch_y(1e-3), -q.patch_y(1e-3));
            for k in 0..p.s.len() {
                assert!((p.s[k] - q.s[k]).abs() < 1e-15);
                worst = worst.max((p.h0[k] - q.h0[k]).abs());
                assert!((p.rolling_curvature[k] - q.rolling_curvature[k]).abs() < 1e-9);
            }
        }
    }
    eprintln!("mirror: largest |h0_left(+y) − h0_right(−y)| = {worst:e} m");
    assert!(worst < 1e-12);
}

/// # mbench_no_penetration
///
/// Source: the contact search (a different algorithm) says where the
/// surfaces touch; the rigid bodies do not overlap anywhere. Over shifts
/// −9 … +9 mm (every 0.75 mm) and both wheels: `h0 ≥ −1e-9 m` on every grid
/// point, and every contact of the row is held by one surface with `h0`
/// equal to its normal gap (0 to 1e-9 m for the primary).
#[test]
fn mbench_no_penetration() {
    let solver = mbench_solver();
    let options = GapOptions::default();
    let (mut lowest, mut worst): (f64, f64) = (f64::INFINITY, 0.0);
    let (mut elapsed, mut calls) = (0.0, 0);
    for k in -12..=12 {
        let y = k as f64 * 0.75e-3;
        let row = solver.solve(y).unwrap();
        for side in Side::BOTH {
            let clock = std::time::Instant::now();
            let surfaces = gap_surfaces_for_row(&solver, &row, side, &options).unwrap();
            elapsed += clock.elapsed().as_secs_f64();
            calls += 1;
            for g in &surfaces {
                let m = g.h0.iter().copied().fold(f64::INFINITY, f64::min);
                assert!(m >= -1e-9, "y {y} {side}: h0 min {m:e}");
                lowest = lowest.min(m);
            }
            assert!(surfaces[0].contact_h0[0].abs() <= 1e-9, "primary first");
            worst = worst.max(check_contacts(row.contacts(side), &surfaces, side.sign() * row.roll));
        }
    }
    eprintln!(
        "no penetration: lowest h0 {lowest:e} m; contacts off by ≤ {worst:e} m; {:.3} ms per wheel",
        1e3 * elapsed / calls as f64
    );
}

/// # mbench_two_tread_points_one_plane
///
/// Source: the contact table's tread jumps of S1002/UIC60 (≈ 0.21 and
/// ≈ 4.85 mm, `docs/geometry.md`): at the jump shift the wheel touches at two
/// tread points a few degrees apart in contact angle (< `split_angle`, 15°),
/// so one plane holds both: one surface, two contact points in it, both at
/// `h0 ≈ 0` (their vertical gaps are below 0.1 µm at the bisected jump), and
/// two grid minima near them.
#[test]
fn mbench_two_tread_points_one_plane() {
    let (solver, t) = table();
    let options = GapOptions::default();
    for jump in t
        .jumps
        .iter()
        .filter(|j| j.side == Side::Left && !j.flange && j.shift > 0.0)
    {
        let row = solver.solve(jump.shift).unwrap();
        assert_eq!(row.left.len(), 2, "two points at the jump {}", jump.shift);
        let surfaces = gap_surfaces_for_row(solver, &row, Side::Left, &options).unwrap();
        assert_eq!(surfaces.len(), 1, "one plane at {}", jump.shift);
        let g = &surfaces[0];
        assert_eq!(g.contact_s.len(), 2);
        check_contacts(&row.left, &surfaces, row.roll);
        for (&s, &h) in g.contact_s.iter().zip(&g.contact_h0) {
            assert!(h.abs() < 1e-7, "jump {}: h0 {h:e} at s {s}", jump.shift);
            // The grid's smallest h0 within 0.1 mm of the contact is a zero
            // of the sampled gap (within B·(0.1 mm)², B < 10 /m).
            let m =
                g.s.iter()
                    .zip(&g.h0)
                    .filter(|(x, _)| (**x - s).abs() <= 0.1e-3)
                    .map(|(_, h)| *h)
                    .fold(f64::INFINITY, f64::min);
            assert!(m < 1e-7, "jump {}: grid minimum {m:e} near s {s}", jump.shift);
        }
        eprintln!(
            "tread jump {:.4} mm: zeros at s = {:.3}, {:.3} mm, h0 {:e}, {:e}",
            jump.shift * 1e3,
            g.contact_s[0] * 1e3,
            g.contact_s[1] * 1e3,
            g.contact_h0[0],
            g.contact_h0[1]
        );
    }
}

/// # mbench_flange_two_planes
///
/// Source: the contact table's flange onset: between
/// `flange_near_contact_left` (a flange point within 10 µm) and `x_f_left`
/// (the flange jump, 6.2484 and 6.2523 mm) the left wheel touches on the
/// tread root (≈ 38°) and is within microns of the flange (≈ 70°): one plane
/// cannot hold both (> 15° apart), so two surfaces, one of them a flange
/// plane (angle > 45°), their wheel regions disjoint; each contact's `h0`
/// its normal gap. Beyond `x_f` (7 mm) only the flange touches: one surface.
#[test]
fn mbench_flange_two_planes() {
    let (solver, t) = table();
    let options = GapOptions::default();
    let y = 0.5 * (t.flange_near_contact_left.unwrap() + t.x_f_left.unwrap());
    let row = solver.solve(y).unwrap();
    assert!(row.has_flange_contact(Side::Left) && row.left.len() >= 2);
    let surfaces = gap_surfaces_for_row(solver, &row, Side::Left, &options).unwrap();
    assert_eq!(surfaces.len(), 2, "y {y}");
    assert!((surfaces[0].angle - surfaces[1].angle).abs() > options.split_angle);
    assert!(surfaces.iter().any(|g| g.angle > 45f64.to_radians()));
    let range = |g: &GapSurface| {
        let lo = g.y_wheel.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = g.y_wheel.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        (lo, hi)
    };
    let (a, b) = (range(&surfaces[0]), range(&surfaces[1]));
    assert!(a.1 <= b.0 || b.1 <= a.0, "wheel regions overlap: {a:?} {b:?}");
    let worst = check_contacts(&row.left, &surfaces, row.roll);
    eprintln!(
        "flange onset y {:.4} mm: planes at {:.2}° and {:.2}°, contacts off by ≤ {worst:e} m",
        y * 1e3,
        surfaces[0].angle.to_degrees(),
        surfaces[1].angle.to_degrees()
    );
    let beyond = gap_surfaces(solver, 7e-3, Side::Left, &options).unwrap();
    assert_eq!(beyond.len(), 1);
    assert!(beyond[0].angle > 45f64.to_radians());
}

/// # circ_r100_rolling_direction
///
/// Source: a second method for the `x` term. The circular wheel is a surface
/// of revolution about the placed axle: a point at wheelset-frame lateral
/// position `u'` and radial distance `ρ = √(X² + z'²)` from the axle is on
/// the wheel where `ρ = r(u')`, `r = r0 − (R − √(R² − s_p²))`, `s_p = u' −
/// (B/2 − s_fb)` (the circle profile, tape circle at its bottom). The exact
/// gap at `(x, s)` is the distance, along the plane normal, from the rail
/// circle to that surface, found by bisection; the rail is straight in `x`.
/// `GapSurface::at` (`h0 + k x²/2`) must agree within 0.05 % of the `x`
/// term plus 1e-9 m for |x| ≤ 10 mm, |s| ≤ 5 mm (the neglected terms are
/// `x⁴/(8 r³)` = 1.3e-8 m, 1.2e-4 of the term, at 10 mm and the lateral
/// drift of the wheel point; dropping the factor `1/cos(δ(s) − δ)` of `k`
/// would be 1.3e-3 at s = 5 mm).
#[test]
fn circ_r100_rolling_direction() {
    let solver = circles();
    let radius = 0.1;
    let r0 = Wheelset::MBENCH_NOMINAL_RADIUS;
    let u_offset = 0.5 * Wheelset::MBENCH_FLANGE_BACK_DISTANCE - Wheelset::CANONICAL_FLANGE_BACK_S;
    for side in Side::BOTH {
        let y = 3e-3;
        let row = solver.solve(y).unwrap();
        let p = row.primary(side);
        let g = &gap_surfaces_for_row(solver, &row, side, &GapOptions::default()).unwrap()[0];
        let sigma = side.sign();
        let (y_s, phi, z_c) = (sigma * y, sigma * row.roll, row.dz + r0);
        let (sn, c) = phi.sin_cos();
        let theta = p.delta + phi;
        let (es, en) = ((theta.cos(), theta.sin()), (-theta.sin(), theta.cos()));
        let o = (sigma * p.y_track, p.z_track);
        // ρ − r(u') of the point at (x, s, n): negative inside the wheel.
        let f = |x: f64, s: f64, n: f64| {
            let (u, z) = (o.0 + s * es.0 + n * en.0, o.1 + s * es.1 + n * en.1);
            let (du, dz) = (u - y_s, z - z_c);
            let (uw, zw) = (du * c + dz * sn, -du * sn + dz * c);
            let sp = uw - u_offset;
            (x * x + zw * zw).sqrt() - (r0 - (radius - (radius * radius - sp * sp).sqrt()))
        };
        let mut worst: f64 = 0.0;
        for x in [2.5e-3, 5e-3, 10e-3] {
            for (k, &s) in g.s.iter().enumerate().filter(|(_, s)| s.abs() <= 5e-3) {
                let (mut lo, mut hi) = (-1e-3, 5e-3);
                assert!(f(x, s, lo) > 0.0 && f(x, s, hi) < 0.0);
                for _ in 0..100 {
                    let m = 0.5 * (lo + hi);
                    if f(x, s, m) > 0.0 {
                        lo = m;
                    } else {
                        hi = m;
                    }
                }
                let n_rail = -(radius - (radius * radius - s * s).sqrt());
                let exact = 0.5 * (lo + hi) - n_rail;
                let x_term = 0.5 * g.rolling_curvature[k] * x * x;
                let err = (g.at(x, s) - exact).abs();
                assert!(
                    err < 5e-4 * x_term + 1e-9,
                    "{side} x {x} s {s}: at {} vs {exact}",
                    g.at(x, s)
                );
                worst = worst.max(err / x_term);
            }
        }
        eprintln!("rolling direction {side}: |at − exact| ≤ {worst:e} of the x term");
    }
}

/// Bad options are typed errors naming the field (no panic, no NaN).
#[test]
fn invalid_options_are_errors() {
    let solver = mbench_solver();
    let bad = [
        GapOptions {
            samples: 2,
            ..GapOptions::default()
        },
        GapOptions {
            half_width: 0.0,
            ..GapOptions::default()
        },
        GapOptions {
            max_gap: f64::NAN,
            ..GapOptions::default()
        },
    ];
    for (o, field) in bad.iter().zip(["gap.samples", "gap.half_width", "gap.max_gap"]) {
        match gap_surfaces(&solver, 0.0, Side::Left, o) {
            Err(GeometryError::InvalidInput { field: f, .. }) => assert_eq!(f, field),
            other => panic!("{field}: {other:?}"),
        }
    }
}
