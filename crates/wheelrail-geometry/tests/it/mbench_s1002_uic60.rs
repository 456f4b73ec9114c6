//! # mbench_s1002_uic60
//!
//! Source: the Manchester contact benchmark wheelset (J.P. Shackleton,
//! S.D. Iwnicki, *Vehicle System Dynamics* 46 (2008) 91–104): S1002 wheels
//! (`MBench_S1002_v3.prw`), UIC60 rails (`MBench_UIC60_v3.prr`, already
//! canted 1:40), gauge 1435 mm, flange-back distance 1360 mm, r0 = 460 mm.
//! Goal: invariants (mirror symmetry, centred state, no penetration, `x_f`
//! bracketing) and a loose check of the contact jumps.

use crate::common;

use common::{mbench, mbench_solver};
use std::sync::OnceLock;
use wheelrail_geometry::{contact_table, ContactSolver, ContactTable, SearchOptions, Side, TableOptions, Track};
use wheelrail_profile::{Profile, ProfilePoints};

fn table() -> &'static (ContactSolver, ContactTable) {
    static T: OnceLock<(ContactSolver, ContactTable)> = OnceLock::new();
    T.get_or_init(|| {
        let solver = mbench_solver();
        let table = contact_table(&solver, &TableOptions::default()).unwrap();
        (solver, table)
    })
}

/// Mirror symmetry (docs/conventions.md): on a symmetric wheelset, +y equals
/// −y with left and right swapped; roll changes sign, radii swap.
#[test]
fn mirror_symmetry() {
    let solver = mbench_solver();
    for y in [0.3e-3, 2.3e-3, 5.1e-3, 7.7e-3, 11.0e-3] {
        let p = solver.solve(y).unwrap();
        let m = solver.solve(-y).unwrap();
        assert!((p.roll + m.roll).abs() < 1e-12, "roll {} {}", p.roll, m.roll);
        assert!((p.dz - m.dz).abs() < 1e-12);
        assert!((p.delta_r + m.delta_r).abs() < 1e-12);
        for (a, b) in [(&p.left, &m.right), (&p.right, &m.left)] {
            assert_eq!(a.len(), b.len());
            for (c, d) in a.iter().zip(b.iter()) {
                assert!((c.r - d.r).abs() < 1e-12);
                assert!((c.delta - d.delta).abs() < 1e-10);
                assert!((c.y_wheel - d.y_wheel).abs() < 1e-10);
                assert!((c.y_rail - d.y_rail).abs() < 1e-10);
                assert!((c.y_track + d.y_track).abs() < 1e-10);
            }
        }
    }
}

/// Centred, the symmetric wheelset has equal radii and contact angles and no roll.
#[test]
fn centred_is_symmetric() {
    let row = mbench_solver().solve(0.0).unwrap();
    assert!(row.roll.abs() < 1e-12);
    assert!(row.delta_r.abs() < 1e-12);
    let (l, r) = (row.primary(Side::Left), row.primary(Side::Right));
    assert!((l.delta - r.delta).abs() < 1e-10);
    assert!((l.y_wheel - r.y_wheel).abs() < 1e-10);
    assert!((l.y_track + r.y_track).abs() < 1e-10);
    // A tread contact on a canted rail: small positive angle.
    assert!(l.delta > 0.0 && l.delta < 0.1, "delta {}", l.delta);
}

/// Loose check: the rigid contact point of S1002/UIC60 on this wheelset
/// jumps at shifts of roughly 0.2, 4.8 and 6.25 mm, only the last being
/// flange contact (figures quoted in the issue; an outside source).
#[test]
fn jumps_match_the_benchmark_loosely() {
    let (_, t) = table();
    let left: Vec<_> = t
        .jumps
        .iter()
        .filter(|j| j.side == Side::Left && j.shift > 0.0)
        .collect();
    assert_eq!(left.len(), 3, "{left:?}");
    for (j, expect) in left.iter().zip([0.2e-3, 4.8e-3, 6.25e-3]) {
        assert!((j.shift - expect).abs() < 0.15e-3, "jump at {} vs ~{expect}", j.shift);
    }
    assert_eq!(left.iter().map(|j| j.flange).collect::<Vec<_>>(), [false, false, true]);
    // Mirror images on the right wheel.
    let right: Vec<_> = t.jumps.iter().filter(|j| j.side == Side::Right).collect();
    assert_eq!(right.len(), 3);
    for (a, b) in left.iter().zip(right.iter().rev()) {
        assert!((a.shift + b.shift).abs() < 2e-6);
    }
}

/// `x_f` follows Moas 1987 §5.4 ("the point where the contact position
/// function becomes discontinuous"): it is the shift of the flange jump of
/// the `jumps` list (both bisected to 1 µm: allow the two resolutions); it
/// lies between a row whose primary contact is not on the flange and one
/// whose primary is; the solver agrees at `x_f` and 2 µm before it. The
/// near-contact onset (a flange point within the 10 µm tolerance) comes
/// no later.
#[test]
fn x_f_is_the_flange_jump() {
    let (solver, t) = table();
    let o = TableOptions::default();
    for (side, x_f, near) in [
        (Side::Left, t.x_f_left.unwrap(), t.flange_near_contact_left.unwrap()),
        (Side::Right, t.x_f_right.unwrap(), t.flange_near_contact_right.unwrap()),
    ] {
        let jump = t.jumps.iter().find(|j| j.side == side && j.flange).unwrap();
        assert!(
            (jump.shift.abs() - x_f).abs() <= o.jump_resolution + o.x_f_resolution,
            "{side}: x_f {x_f} vs flange jump {}",
            jump.shift
        );
        assert!(near <= x_f && near > x_f - 20e-6, "{side}: near {near} x_f {x_f}");
        let toward = |r: &&wheelrail_geometry::ContactRow| side.sign() * r.y >= 0.0;
        let before = t.rows.iter().filter(toward).filter(|r| r.y.abs() < x_f);
        assert!(before.clone().count() > 0);
        for r in before {
            assert!(!r.primary(side).flange, "primary flange at y {}", r.y);
        }
        let after = t
            .rows
            .iter()
            .filter(toward)
            .filter(|r| r.y.abs() > x_f)
            .min_by(|a, b| a.y.abs().total_cmp(&b.y.abs()))
            .unwrap();
        assert!(after.primary(side).flange);
        // The bisection followed the branch from the centre; from roll 0 the
        // S1002/UIC60 pair has a single solution here.
        assert!(solver.solve(side.sign() * x_f).unwrap().primary(side).flange);
        assert!(!solver.solve(side.sign() * (x_f - 2e-6)).unwrap().primary(side).flange);
    }
    // Symmetric wheelset: the same on both sides.
    assert!((t.x_f_left.unwrap() - t.x_f_right.unwrap()).abs() < 2e-6);
}

/// γ_e does not depend on the table's range: a ±12 mm table and a table of
/// the single row y = 5 mm give the same γ_e(3 mm) (both split the integral
/// at the jumps of their own scan of [−A, A]).
#[test]
fn conicity_independent_of_the_table_range() {
    let (solver, t) = table();
    let one = TableOptions {
        y_min: 5e-3,
        y_max: 5e-3,
        ..TableOptions::default()
    };
    let single = contact_table(solver, &one).unwrap();
    assert_eq!(single.rows.len(), 1);
    assert!(
        (single.equivalent_conicity - t.equivalent_conicity).abs() < 1e-9,
        "{} vs {}",
        single.equivalent_conicity,
        t.equivalent_conicity
    );
}

/// # mbench_conicity_brute_force
///
/// Source: the definition `γ_e(A) = 1/(2πA) ∫₀^{2π} Δr(A sin ψ) sin ψ dψ`
/// evaluated by a second, plain method: the composite midpoint rule on
/// 20,000 equal intervals of [0, 2π], one `solve` (from roll 0) per node; no
/// jump detection, no Gauss–Legendre. With jumps of Δr inside (−A, A) the
/// midpoint rule errs by O(h) per jump: |Δ(Δr)| h / (2πA) ≲ 2e-5 here.
/// Goal: the table's γ_e(3 mm) to 1e-4.
#[test]
fn conicity_matches_brute_force() {
    let (solver, t) = table();
    let amp = t.conicity_amplitude;
    let n = 20_000;
    let h = 2.0 * std::f64::consts::PI / n as f64;
    let part = |k0: usize, k1: usize| -> f64 {
        (k0..k1)
            .map(|k| {
                let psi = (k as f64 + 0.5) * h;
                solver.solve(amp * psi.sin()).unwrap().delta_r * psi.sin()
            })
            .sum()
    };
    let sum: f64 = std::thread::scope(|s| {
        let a = s.spawn(|| part(0, n / 2));
        let b = part(n / 2, n);
        a.join().unwrap() + b
    });
    let brute = sum * h / (2.0 * std::f64::consts::PI * amp);
    assert!(
        (brute - t.equivalent_conicity).abs() < 1e-4,
        "brute force {brute} vs {}",
        t.equivalent_conicity
    );
}

/// Independent brute-force check that no table row penetrates: both bodies
/// on 10 µm arc-length grids straight from `Profile::eval`, placed with
/// independently measured gauge point, rail top and tape-circle height, the
/// rail height under each wheel point from its own segment buckets.
#[test]
fn no_penetration_anywhere() {
    let (solver, t) = table();
    let (ws, tr) = mbench();
    for side in Side::BOTH {
        let pl = solver.placement(side);
        let rail = fine(tr.profile(side));
        let wheel = fine(ws.profile(side));
        // Independent placement: top, gauge point 14 mm below, tape circle.
        // Gauge point: the most gauge-side point at or above the level,
        // interpolated where the surface crosses the level.
        let (z_top, s_gauge) = common::top_and_gauge_point(&rail, 0.014);
        assert!((z_top - pl.rail_z_top).abs() < 1e-9);
        assert!(
            (s_gauge - pl.rail_s_gauge).abs() < 1e-8,
            "{s_gauge} vs {}",
            pl.rail_s_gauge
        );
        let z_tape = common::tape_circle_height(&wheel);
        assert!((z_tape - pl.wheel_z_tape).abs() < 1e-9);
        let rail_u: Vec<(f64, f64)> = rail
            .iter()
            .map(|p| (p.0 + 0.5 * tr.gauge - s_gauge, p.1 - z_top))
            .collect();
        let bucket = 1e-4;
        let u_lo = rail_u.iter().map(|p| p.0).fold(f64::INFINITY, f64::min);
        let nb = ((rail_u.iter().map(|p| p.0).fold(f64::NEG_INFINITY, f64::max) - u_lo) / bucket) as usize + 2;
        let mut buckets: Vec<Vec<usize>> = vec![Vec::new(); nb];
        for i in 0..rail_u.len() - 1 {
            let (a, b) = (rail_u[i].0.min(rail_u[i + 1].0), rail_u[i].0.max(rail_u[i + 1].0));
            let (k0, k1) = (((a - u_lo) / bucket) as usize, ((b - u_lo) / bucket) as usize);
            for list in &mut buckets[k0..=k1] {
                list.push(i);
            }
        }
        let height = |u: f64| -> Option<f64> {
            let k = (u - u_lo) / bucket;
            if k < 0.0 || k as usize >= nb {
                return None;
            }
            let mut best: Option<f64> = None;
            for &i in &buckets[k as usize] {
                let (p, q) = (rail_u[i], rail_u[i + 1]);
                if (p.0 - u) * (q.0 - u) <= 0.0 && p.0 != q.0 {
                    let z = p.1 + (q.1 - p.1) * (u - p.0) / (q.0 - p.0);
                    best = Some(best.map_or(z, |b: f64| b.max(z)));
                }
            }
            best
        };
        for row in &t.rows {
            let (ys, phi) = (side.sign() * row.y, side.sign() * row.roll);
            let (sn, c) = phi.sin_cos();
            let z_c = row.dz + ws.nominal_radius;
            let mut min_gap = f64::INFINITY;
            for &(s, z) in &wheel {
                let u = s + 0.5 * ws.flange_back_distance - ws.flange_back_s;
                let zw = z - z_tape - ws.nominal_radius;
                let uu = ys + u * c - zw * sn;
                let zz = z_c + u * sn + zw * c;
                if let Some(h) = height(uu) {
                    min_gap = min_gap.min(zz - h);
                }
            }
            assert!(min_gap >= -1e-9, "{side} y {}: gap {min_gap}", row.y);
            // The contact is really there (the chords of a 10 µm grid sit
            // below convex arcs by at most ~1e-9 m).
            assert!(min_gap < 1e-8, "{side} y {}: gap {min_gap}", row.y);
        }
    }
}

fn fine(p: &Profile) -> Vec<(f64, f64)> {
    p.sample(10e-6).iter().map(|q| (q.s, q.z)).collect()
}

/// The benchmark UIC60 file is already canted: at the centre of its head
/// (the midpoint of the gauge and field faces 14 mm below the top) the crown
/// rises toward the field side with slope ≈ 1/40 (an uncanted UIC60 head is
/// symmetric: slope 0 there).
#[test]
fn mbench_uic60_file_is_canted_1_in_40() {
    let (_, tr) = mbench();
    let pts = tr.left.sample(10e-6);
    let top = pts.iter().map(|p| p.z).fold(f64::NEG_INFINITY, f64::max);
    let level = top - 0.014;
    let crossings: Vec<f64> = pts
        .windows(2)
        .filter(|w| (w[0].z >= level) != (w[1].z >= level))
        .map(|w| w[0].s + (w[1].s - w[0].s) * (level - w[0].z) / (w[1].z - w[0].z))
        .collect();
    assert_eq!(crossings.len(), 2, "{crossings:?}");
    let mid = 0.5 * (crossings[0] + crossings[1]);
    // Slope of the upper surface at the head centre.
    let near: Vec<_> = pts
        .iter()
        .filter(|p| p.z > level + 0.01 && (p.s - mid).abs() < 0.5e-3)
        .collect();
    let slope = near.iter().map(|p| p.angle.tan()).sum::<f64>() / near.len() as f64;
    assert!((slope - 1.0 / 40.0).abs() < 0.003, "crown slope {slope}");
}

/// Cant by rotation: the benchmark rail rotated back by −atan(1/40) and then
/// canted by the track's `rail_inclination = atan(1/40)` gives the same
/// contact geometry as the pre-canted file (the profile's chord-length
/// smoothing spline commutes with rotations).
#[test]
fn cant_by_rotation_equals_precanted_file() {
    let (ws, tr) = mbench();
    let alpha = (1.0f64 / 40.0).atan();
    let p = tr.left.points();
    let (sa, ca) = (-alpha).sin_cos();
    let rotated = ProfilePoints {
        kind: p.kind,
        name: "UIC60 un-canted".into(),
        s: p.s.iter().zip(&p.z).map(|(s, z)| s * ca - z * sa).collect(),
        z: p.s.iter().zip(&p.z).map(|(s, z)| s * sa + z * ca).collect(),
        lines: p.lines.clone(),
    };
    let flat = Profile::from_points(rotated, 0.0).unwrap();
    let canted = Track::symmetric(flat, alpha);
    let a = ContactSolver::new(&ws, &tr, SearchOptions::default()).unwrap();
    let b = ContactSolver::new(&ws, &canted, SearchOptions::default()).unwrap();
    for y in [0.0, 3e-3, 7e-3] {
        let (ra, rb) = (a.solve(y).unwrap(), b.solve(y).unwrap());
        assert!((ra.roll - rb.roll).abs() < 1e-9);
        assert!((ra.dz - rb.dz).abs() < 1e-9);
        for side in Side::BOTH {
            let (ca, cb) = (ra.primary(side), rb.primary(side));
            assert!((ca.r - cb.r).abs() < 1e-9);
            assert!((ca.delta - cb.delta).abs() < 1e-7);
            assert!((ca.y_rail - cb.y_rail).abs() < 1e-7, "canted frame = file frame");
        }
    }
}

/// The JSON of a table has the documented field names.
#[test]
fn json_field_names() {
    let (_, t) = table();
    let v: serde_json::Value = serde_json::to_value(t).unwrap();
    for k in ["x_f_left", "x_f_right", "rows", "jumps", "equivalent_conicity"] {
        assert!(v.get(k).is_some(), "{k}");
    }
    let row = &v["rows"][0];
    for k in ["y", "roll", "dz", "left", "right", "next_gap_left"] {
        assert!(row.get(k).is_some(), "{k}");
    }
    for k in [
        "y_wheel",
        "y_rail",
        "delta",
        "r",
        "k_wheel",
        "k_rail",
        "k_wheel_rolling",
        "gap",
    ] {
        assert!(row["left"][0].get(k).is_some(), "{k}");
    }
}
