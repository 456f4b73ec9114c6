//! # mbench_s1002_uic60_two_point
//!
//! Sources: (1) Moas 1987 §5.4, conclusion on flanging: "the longitudinal
//! creep forces that develop at the flange and tread of the left wheel are
//! in opposite directions"; (2) the geometry crate's contact search
//! (`ContactSolver::solve_from`, an independent evaluation) and its jump
//! records (`Jump::from_delta`, `to_delta`).
//! Parameters: S1002/UIC60, W = 100 kN, μ = 0.3, heuristic, V = 20 m/s,
//! no cant; R = 300 m (two-point at the 4.85 mm tread jump), 90 m (flange).
use crate::common;

use common::{op, problem};
use wheelrail_contact::creep::Heuristic;
use wheelrail_curving::*;

/// Flange contact on the outer (left) wheel of a sharp right-hand curve:
/// tread and flange Fx of opposite signs, both N > 0, x at the flange jump.
#[test]
fn flange_and_tread_longitudinal_forces_oppose() {
    let (table, geometry) = common::mbench();
    let s = solve(&problem(geometry, &Heuristic), &op(90.0), None).unwrap();
    let Regime::Flange { shift } = s.regime else {
        panic!("regime {:?}", s.regime)
    };
    let jump = table.jumps.iter().find(|j| j.flange && j.side == Wheel::Left).unwrap();
    assert_eq!(s.x, shift);
    // the table bisects its jumps to 1 µm (TableOptions::jump_resolution)
    assert!((shift - jump.shift).abs() <= 1e-6, "{shift} vs table {}", jump.shift);
    let left: Vec<&ContactResult> = s.contacts.iter().filter(|c| c.wheel == Wheel::Left).collect();
    assert_eq!(left.len(), 2);
    let (tread, flange) = (left[0], left[1]);
    assert_eq!((tread.kind, flange.kind), (ContactKind::Tread, ContactKind::Flange));
    assert!(tread.n > 0.0 && flange.n > 0.0, "N_T {} N_F {}", tread.n, flange.n);
    assert!(tread.fx * flange.fx < 0.0, "Fx tread {} flange {}", tread.fx, flange.fx);
    // the contact angles are those of the two points that the contact
    // search finds touching (gap ≤ 1 nm) at the jump shift
    let solver = common::mbench_solver();
    let row = solver.solve_from(shift, s.roll).unwrap();
    let touching: Vec<_> = row.left.iter().filter(|c| c.gap <= common::check::TOUCHING).collect();
    assert_eq!(touching.len(), 2, "{:?}", row.left);
    let near = |d: f64| touching.iter().any(|c| (c.delta - d).abs() < 1e-9);
    assert!(
        near(tread.delta) && near(flange.delta),
        "{} {} vs {:?}",
        tread.delta,
        flange.delta,
        touching
    );
    assert!(tread.delta < std::f64::consts::FRAC_PI_4 && flange.delta > std::f64::consts::FRAC_PI_4);
    assert!(jump.to_delta > std::f64::consts::FRAC_PI_4);
    // L/V of the flanging wheel below Nadal's limit for μ = 0.3
    assert!(s.wheels[0].l_over_v > 0.0 && s.wheels[0].l_over_v < s.wheels[0].nadal_limit.unwrap());
}

/// A two-point tread regime sits exactly at the jump shift with both N > 0,
/// and the geometry on either branch next to a jump is the contact
/// search's, never an interpolation across the jump.
#[test]
fn tread_jump_two_point_and_no_interpolation_across_jumps() {
    let (table, geometry) = common::mbench();
    let s = solve(&problem(geometry, &Heuristic), &op(300.0), None).unwrap();
    let Regime::TwoPointTread { shift } = s.regime else {
        panic!("regime {:?}", s.regime)
    };
    assert_eq!(s.x, shift);
    assert!(table.jumps.iter().any(|j| (j.shift - shift).abs() <= 1e-6 && !j.flange));
    let left: Vec<&ContactResult> = s.contacts.iter().filter(|c| c.wheel == Wheel::Left).collect();
    assert_eq!(left.len(), 2);
    assert!(left.iter().all(|c| c.n > 0.0));
    // every jump: at the jump shift the contact search lists both points of
    // the pair as touching (gap ≤ 1 nm), each branch evaluated at the jump
    // shift gives its own point of the pair (not a blend across the jump),
    // and 1 µm inside the jump on either side each branch is the search's
    let solver = common::mbench_solver();
    let off = wheelrail_curving::geometry::JUMP_OFFSET;
    for (k, tp) in geometry.jumps().iter().enumerate() {
        let row = solver.solve_from(tp.shift, tp.roll).unwrap();
        for (branch, y, end) in [(k, tp.shift - off, &tp.lower), (k + 1, tp.shift + off, &tp.upper)] {
            let searched = row
                .contacts(tp.side)
                .iter()
                .find(|c| (c.y_wheel - end.y_wheel).abs() < 1e-9)
                .unwrap_or_else(|| panic!("jump {k}: {end:?} not among {:?}", row.contacts(tp.side)));
            assert!(
                searched.gap <= common::check::TOUCHING,
                "jump {k}: gap {}",
                searched.gap
            );
            assert!((searched.delta - end.delta).abs() < 1e-9);
            let at_jump = geometry.at(branch, tp.shift).unwrap();
            assert!((at_jump.point(tp.side).delta - end.delta).abs() < 1e-12);
            // (its midpoint on a branch narrower than that: 0.53 µm between
            // S1002's two jumps near x_f)
            let (lo, hi) = geometry.branch_range(branch);
            let y = if hi - lo < 2.0 * off { 0.5 * (lo + hi) } else { y };
            let g = geometry.at(branch, y).unwrap();
            let fresh = solver.solve_from(y, g.roll).unwrap();
            let p = fresh.primary(tp.side);
            let q = g.point(tp.side);
            assert!(
                (p.delta - q.delta).abs() < 0.05f64.to_radians() && (p.y_wheel - q.y_wheel).abs() < 1e-6,
                "jump {k} at {:.6} mm, y {:.6} mm: δ {} vs search {}",
                tp.shift * 1e3,
                y * 1e3,
                q.delta,
                p.delta
            );
        }
        // and the two points of the pair differ by the jump itself
        assert!((tp.lower.y_wheel - tp.upper.y_wheel).abs() > 20e-6);
    }
}

/// Loss of tread contact: with μ = 0.7 at V = 10 m/s the tread force of the
/// flanging wheel falls as the radius shrinks (90, 60 m: flange regime),
/// and at R = 40 m the tread point has lifted: a single flange contact
/// (δ > 45°), the wheel climbing (x beyond x_f). There the flange contact
/// must slide up the flange: |F|/μN = 1 within 1e-3 and Fy up the flange
/// (a claim about the creep state the solver did not impose, so it can
/// fail, e.g. for an unsaturated or a wrong root).
#[test]
fn tread_lift_gives_flange_only_wheel_climb() {
    let (table, geometry) = common::mbench();
    let mut p = problem(geometry, &Heuristic);
    p.friction = 0.7;
    let ops: Vec<Operating> = [90.0, 60.0, 40.0]
        .iter()
        .map(|&radius| Operating {
            speed: 10.0,
            ..op(radius)
        })
        .collect();
    let out: Vec<CurvingSolution> = sweep(&p, &ops, &mut |_| {}).into_iter().map(|r| r.unwrap()).collect();
    let n_tread: Vec<f64> = out[..2].iter().map(|s| s.contacts[0].n).collect();
    assert!(matches!(out[0].regime, Regime::Flange { .. }) && matches!(out[1].regime, Regime::Flange { .. }));
    assert!(n_tread[1] < n_tread[0], "N_T {n_tread:?}");
    let climb = &out[2];
    assert_eq!(climb.regime, Regime::FlangeOnly);
    assert!(climb.x > table.x_f_left.unwrap());
    let left: Vec<&ContactResult> = climb.contacts.iter().filter(|c| c.wheel == Wheel::Left).collect();
    assert_eq!(left.len(), 1);
    assert_eq!(left[0].kind, ContactKind::Flange);
    // at wheel climb the flange contact slides up the flange: its creep
    // force is saturated, |F| = μN (the heuristic law's limit; the
    // tolerance 1e-3 allows for its asymptotic approach), and points up
    // the flange (σ Fy > 0: y_c = (0, cos ε, sin ε) has a +z part on the
    // left wheel), driven by η < 0 from a positive angle of attack (front
    // toward the outer rail) — the situation of Nadal's limit
    let f = left[0];
    let ratio = f.fx.hypot(f.fy) / (p.friction * f.n);
    assert!((ratio - 1.0).abs() < 1e-3, "|F|/μN = {ratio}");
    assert!(f.fy > 0.0, "Fy {} N should point up the flange", f.fy);
    assert!(f.creepage.eta < 0.0 && climb.angle_of_attack > 0.0);
    // and with Fx ≪ Fy the wheel's L/V is then Nadal's limit at the flange
    // contact's track-frame angle (Nadal 1908: equilibrium of a saturated
    // flange contact whose friction force acts all along the flange)
    assert!(f.fx.abs() < 0.01 * f.fy.abs(), "Fx {} Fy {}", f.fx, f.fy);
    let w = &climb.wheels[0];
    let nadal = w.nadal_limit.unwrap();
    assert!(
        (w.l_over_v - nadal).abs() < 1e-3 * nadal,
        "L/V {} Nadal {nadal}",
        w.l_over_v
    );
    eprintln!(
        "climb: |F|/μN {ratio}, Fx {} Fy {} N, L/V {} Nadal {nadal}, AoA {} rad",
        f.fx, f.fy, w.l_over_v, climb.angle_of_attack
    );
}
