//! # mbench_s1002_uic60_two_point
//!
//! Sources: (1) Moas 1987 §5.4, conclusion on flanging: "the longitudinal
//! creep forces that develop at the flange and tread of the left wheel are
//! in opposite directions"; (2) the geometry crate's contact search
//! (`ContactSolver::solve_from`, an independent evaluation) and its jump
//! records (`Jump::from_delta`, `to_delta`).
//! Parameters: S1002/UIC60, W = 100 kN, μ = 0.3, heuristic, V = 20 m/s,
//! no cant; R = 300 m (two-point at the 4.85 mm tread jump), 100 m (flange).
mod common;

use wheelrail_contact::creep::Heuristic;
use wheelrail_curving::*;

fn problem(geometry: &CurvingGeometry) -> CurvingProblem<'_> {
    CurvingProblem {
        geometry,
        load: WheelsetLoad::new(100e3),
        friction: 0.3,
        model: &Heuristic,
        newton: NewtonOptions::default(),
        terms: Terms::default(),
    }
}

fn op(radius: f64) -> Operating {
    Operating {
        speed: 20.0,
        radius,
        direction: CurveDirection::Right,
        superelevation: 0.0,
    }
}

/// Flange contact on the outer (left) wheel of a sharp right-hand curve:
/// tread and flange Fx of opposite signs, both N > 0, x at the flange jump.
#[test]
fn flange_and_tread_longitudinal_forces_oppose() {
    let (table, geometry) = common::mbench();
    let s = solve(&problem(geometry), &op(100.0), None).unwrap();
    let Regime::Flange { shift } = s.regime else {
        panic!("regime {:?}", s.regime)
    };
    let jump = table.jumps.iter().find(|j| j.flange && j.side == Wheel::Left).unwrap();
    assert_eq!(s.x, shift);
    assert!((shift - jump.shift).abs() < 1e-9);
    let left: Vec<&ContactResult> = s.contacts.iter().filter(|c| c.wheel == Wheel::Left).collect();
    assert_eq!(left.len(), 2);
    let (tread, flange) = (left[0], left[1]);
    assert_eq!((tread.kind, flange.kind), (ContactKind::Tread, ContactKind::Flange));
    assert!(tread.n > 0.0 && flange.n > 0.0, "N_T {} N_F {}", tread.n, flange.n);
    assert!(tread.fx * flange.fx < 0.0, "Fx tread {} flange {}", tread.fx, flange.fx);
    // the contact angles are the contact search's on either side of the jump
    let solver = common::mbench_solver();
    let below = solver
        .solve_from(shift - wheelrail_curving::geometry::JUMP_OFFSET, s.roll)
        .unwrap();
    let above = solver
        .solve_from(shift + wheelrail_curving::geometry::JUMP_OFFSET, s.roll)
        .unwrap();
    assert!((tread.delta - below.primary(Wheel::Left).delta).abs() < 1e-6);
    assert!((flange.delta - above.primary(Wheel::Left).delta).abs() < 1e-6);
    assert!(tread.delta < std::f64::consts::FRAC_PI_4 && flange.delta > std::f64::consts::FRAC_PI_4);
    assert!(jump.to_delta > std::f64::consts::FRAC_PI_4);
    // L/V of the flanging wheel below Nadal's limit for μ = 0.3
    assert!(s.wheels[0].l_over_v > 0.0 && s.wheels[0].l_over_v < s.wheels[0].nadal_limit);
}

/// A two-point tread regime sits exactly at the jump shift with both N > 0,
/// and the geometry on either branch next to a jump is the contact
/// search's, never an interpolation across the jump.
#[test]
fn tread_jump_two_point_and_no_interpolation_across_jumps() {
    let (table, geometry) = common::mbench();
    let s = solve(&problem(geometry), &op(300.0), None).unwrap();
    let Regime::TwoPointTread { shift } = s.regime else {
        panic!("regime {:?}", s.regime)
    };
    assert_eq!(s.x, shift);
    assert!(table.jumps.iter().any(|j| (j.shift - shift).abs() < 1e-9 && !j.flange));
    let left: Vec<&ContactResult> = s.contacts.iter().filter(|c| c.wheel == Wheel::Left).collect();
    assert_eq!(left.len(), 2);
    assert!(left.iter().all(|c| c.n > 0.0));
    // every jump: the branch ends are the contact search's 1 µm inside the
    // jump (independent solves), and each branch evaluated at the jump
    // shift gives its own end, not a blend with the other side
    let solver = common::mbench_solver();
    let off = wheelrail_curving::geometry::JUMP_OFFSET;
    for (k, tp) in geometry.jumps().iter().enumerate() {
        for (branch, y, end) in [(k, tp.shift - off, &tp.lower), (k + 1, tp.shift + off, &tp.upper)] {
            let g = geometry.at(branch, y).unwrap();
            let row = solver.solve_from(y, g.roll).unwrap();
            let p = row.primary(tp.side);
            let q = g.point(tp.side);
            assert!(
                (p.delta - q.delta).abs() < 1e-9 && (p.y_wheel - q.y_wheel).abs() < 1e-9,
                "jump {k} at {:.6} mm, y {:.6} mm: δ {} vs search {}",
                tp.shift * 1e3,
                y * 1e3,
                q.delta,
                p.delta
            );
            let at_jump = geometry.at(branch, tp.shift).unwrap();
            assert!((at_jump.point(tp.side).delta - end.delta).abs() < 1e-3 * (1.0 + end.delta));
        }
        // and the two branch ends differ by the jump itself
        assert!((tp.lower.y_wheel - tp.upper.y_wheel).abs() > 1e-3 || (tp.lower.delta - tp.upper.delta).abs() > 0.01);
    }
}

/// Loss of tread contact: with μ = 0.7 at V = 10 m/s the tread force of the
/// flanging wheel falls as the radius shrinks (100, 60 m: flange regime),
/// and at R = 40 m the tread point has lifted: a single flange contact
/// (δ > 45°), the wheel climbing (x beyond x_f). Its L/V then is at least
/// Nadal's limit for its contact angle (Nadal 1908: with the creep force
/// saturated, μN, the flange contact's equilibrium gives exactly the limit
/// when all of it acts in the contact's lateral direction; a longitudinal
/// share raises L/V above it).
#[test]
fn tread_lift_gives_flange_only_wheel_climb() {
    let (table, geometry) = common::mbench();
    let mut p = problem(geometry);
    p.friction = 0.7;
    let ops: Vec<Operating> = [100.0, 60.0, 40.0]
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
    let w = &climb.wheels[0];
    assert!(
        w.l_over_v >= w.nadal_limit * (1.0 - 1e-3),
        "L/V {} Nadal {}",
        w.l_over_v,
        w.nadal_limit
    );
}
