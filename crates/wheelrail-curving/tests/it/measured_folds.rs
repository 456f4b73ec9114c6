//! # measured_wheels_fold_at_the_flange
//!
//! Sources: (1) the contact search of the geometry crate, run afresh at
//! and beside each fold (`ContactSolver::solve_from`), independent of the
//! curving geometry's bisection and interpolation; (2) the left/right
//! mirror symmetry of a symmetric wheelset on a symmetric track
//! (docs/conventions.md); (3) the free-body equilibrium recomputed in
//! `common::check` from the searched geometry (the slow sweep).
//! Goal: the measured MiniProf wheels Car7216_0001r.whl and avg_wheel.whl,
//! whose flange contact steeper than ~72° makes the rigid contact states
//! fold at the flange jump (docs/curving.md §8, "Folds"), build their
//! curving geometry: at each fold the two-point state is a state of the
//! search with both points touching to its lift tolerance, the branch on
//! the centre side ends with that state's roll and the branch beyond starts
//! with the state the search finds just beyond; the geometry mirrors; a
//! fold with no two-point state (avg_wheel.whl on avg_HR.BAN) is an error
//! naming the shift range that avoids it.
//! Parameters: wheels smoothed 1 mm, avg_HR.BAN 0.5 mm (canted 1:40 by the
//! track), the built-in UIC60 as canted; gauge 1435 mm, flange-back
//! distance 1360 mm, r0 460 mm; table ±10 mm at 0.1 mm.
use crate::common;

use wheelrail_contact::creep::Heuristic;
use wheelrail_curving::*;
use wheelrail_geometry::{
    contact_table, ContactRow, ContactSolver, ContactTable, SearchOptions, Side, TableOptions, Track, Wheelset,
};
use wheelrail_profile::{builtin, parse_profile, Profile};

fn load(file: &str, smoothing: f64) -> Profile {
    let path = format!("{}/../../data/profiles/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = String::from_utf8_lossy(&std::fs::read(&path).unwrap()).into_owned();
    Profile::from_points(parse_profile(&text, file, None).unwrap(), smoothing).unwrap()
}

/// The solver of a measured wheel on `UIC60` (built-in, already canted) or
/// on `avg_HR.BAN` (canted 1:40 here).
fn solver(wheel: &str, rail: &str) -> ContactSolver {
    let wheelset = Wheelset {
        flange_back_distance: 1.360,
        nominal_radius: 0.460,
        ..Wheelset::symmetric(load(wheel, 1e-3))
    };
    let track = match rail {
        "UIC60" => Track::symmetric(Profile::from_points(builtin("UIC60").unwrap(), 0.0).unwrap(), 0.0),
        _ => Track::symmetric(load(rail, 5e-4), (1.0f64 / 40.0).atan()),
    };
    let track = Track { gauge: 1.435, ..track };
    ContactSolver::new(&wheelset, &track, SearchOptions::default()).unwrap()
}

fn table(solver: &ContactSolver, half_range: f64) -> ContactTable {
    let options = TableOptions {
        y_min: -half_range,
        y_max: half_range,
        y_step: 0.1e-3,
        ..TableOptions::default()
    };
    contact_table(solver, &options).unwrap()
}

/// The three pairs whose flange jump is a fold with a two-point state.
const FOLDING: [(&str, &str); 3] = [
    ("Car7216_0001r.whl", "UIC60"),
    ("avg_wheel.whl", "UIC60"),
    ("Car7216_0001r.whl", "avg_HR.BAN"),
];

/// The gaps of the jumping wheel's two lowest minima in a fresh search.
fn two_lowest_gaps(row: &ContactRow, side: Side) -> Option<(f64, f64)> {
    let c = row.contacts(side);
    (c.len() >= 2).then(|| (c[0].gap, c[1].gap))
}

#[test]
fn measured_folds_build_their_curving_geometry() {
    for (wheel, rail) in FOLDING {
        let solver = solver(wheel, rail);
        let lift = solver.options().lift_tolerance;
        let table = table(&solver, 10e-3);
        let g = CurvingGeometry::new(&solver, &table, &common::steel())
            .unwrap_or_else(|e| panic!("{wheel} on {rail}: {e}"));
        let flanges: Vec<&TwoPoint> = g.jumps().iter().filter(|j| j.flange).collect();
        assert_eq!(flanges.len(), 2, "{wheel} on {rail}: one flange jump each way");
        for (k, tp) in g.jumps().iter().enumerate() {
            // the two-point state is a state of the search: both points
            // of the jumping wheel touch to its lift tolerance
            let row = solver.solve_from(tp.shift, tp.roll).unwrap();
            assert!((row.roll - tp.roll).abs() < 1e-9, "{wheel} on {rail} at {}", tp.shift);
            let (g0, g1) = two_lowest_gaps(&row, tp.side).unwrap_or_else(|| panic!("{wheel}/{rail}: one point"));
            assert!(
                g0 <= lift && g1 <= 2.0 * lift,
                "{wheel} on {rail} at {}: gaps {g0:e} {g1:e}",
                tp.shift
            );
            // the branch on the centre side ends with the two-point roll
            let inner = if tp.shift < 0.0 { k + 1 } else { k };
            let at = g.at(inner, tp.shift).unwrap();
            assert!(
                (at.roll - tp.roll).abs() < 1e-9,
                "{wheel} on {rail}: inner branch at the jump"
            );
            // and the branch beyond starts with the state the search finds
            // 10 nm beyond the jump (marching outward from the centre side),
            // to 1e-7 rad in roll: less than the smallest roll jump at a
            // fold here (1.3e-6 rad, Car7216 on avg_HR.BAN)
            let outer = if tp.shift < 0.0 { k } else { k + 1 };
            let y = tp.shift + tp.shift.signum() * 10e-9;
            let beyond = solver.solve_from(y, g.at(outer, y).unwrap().roll).unwrap();
            let got = g.at(outer, y).unwrap();
            assert!(
                (got.roll - beyond.roll).abs() < 1e-7,
                "{wheel} on {rail}: outer branch roll {} against the search's {}",
                got.roll,
                beyond.roll
            );
            for side in Side::BOTH {
                let (p, q) = (got.point(side), beyond.primary(side));
                assert!(
                    (p.delta - q.delta).abs() < 1e-3,
                    "{wheel} on {rail}: δ {} {}",
                    p.delta,
                    q.delta
                );
                assert!((p.y_wheel - q.y_wheel).abs() < 1e-6, "{wheel} on {rail}: y_wheel");
            }
        }
        // mirror symmetry: every jump at y has its mirror at −y on the
        // other wheel, with the opposite roll and the same points swapped
        let jumps = g.jumps();
        let n = jumps.len();
        for (a, b) in jumps.iter().zip(jumps.iter().rev()) {
            assert_eq!(a.side, b.side.other());
            assert!(
                (a.shift + b.shift).abs() < 1e-12,
                "{wheel}/{rail}: {} {}",
                a.shift,
                b.shift
            );
            assert!(
                (a.roll + b.roll).abs() < 1e-9 * a.roll.abs().max(1e-6),
                "{} {}",
                a.roll,
                b.roll
            );
            assert!((a.lower.delta - b.upper.delta).abs() < 1e-6 && (a.upper.delta - b.lower.delta).abs() < 1e-6);
        }
        assert!(n >= 2);
        let (xl, xr) = g.flange_shifts();
        assert!(
            (xl.unwrap() - xr.unwrap()).abs() < 1e-12,
            "{wheel}/{rail}: x_f {xl:?} {xr:?}"
        );
    }
}

/// avg_wheel.whl on avg_HR.BAN: the flange-only branch itself turns at
/// ±9.1669 mm (one contact on each wheel on both sides, the roll jumps by
/// 7 mrad): no two-point state, an error that names the shift range; a
/// table stopping short of the fold builds.
#[test]
fn a_fold_without_two_point_contact_names_the_shift_range() {
    let solver = solver("avg_wheel.whl", "avg_HR.BAN");
    let err = CurvingGeometry::new(&solver, &table(&solver, 10e-3), &common::steel()).unwrap_err();
    let CurvingError::RigidFold {
        side,
        shift,
        roll_inner,
        roll_outer,
    } = err
    else {
        panic!("{err}")
    };
    let text = err.to_string();
    assert!(text.contains("shift_min") && text.contains("shift_max"), "{text}");
    // the outer wheel of the shift
    assert!(side.sign() * shift > 0.0, "{side:?} {shift}");
    // the search confirms the fold: 10 nm inside, the state continued from
    // the inner roll has that roll; 10 nm outside, no state near it exists
    let inside = solver.solve_from(shift - shift.signum() * 10e-9, roll_inner).unwrap();
    let outside = solver.solve_from(shift + shift.signum() * 10e-9, roll_inner).unwrap();
    let jump = (roll_outer - roll_inner).abs();
    assert!(jump > 1e-3, "{roll_inner} {roll_outer}");
    assert!(
        (inside.roll - roll_inner).abs() < 0.01 * jump,
        "{} {roll_inner}",
        inside.roll
    );
    assert!(
        (outside.roll - roll_outer).abs() < 0.01 * jump,
        "{} {roll_outer}",
        outside.roll
    );
    assert_eq!(outside.contacts(side).len(), 1);
    let short = table(&solver, shift.abs() - 0.05e-3);
    CurvingGeometry::new(&solver, &short, &common::steel()).unwrap();
}

/// The radius sweep 3000 → 150 m (20 points equally spaced in 1/R,
/// 137.8 kN, μ = 0.3, heuristic, 20 m/s, right-hand) on each measured
/// pair: most points converge, and every converged point satisfies the
/// equilibrium recomputed from the searched geometry (`common::check`):
/// the geometry of every contact against a fresh search at the solution's
/// shift (0.05°, 1 µm), the two points of a two-point regime touching, and
/// the five residuals (2e-4 of W and W·a). 0.7 s in release.
#[test]
fn measured_radius_sweeps_converge_in_equilibrium() {
    let tol = common::check::Tolerances {
        angle: 0.05 * std::f64::consts::PI / 180.0,
        length: 1e-6,
        creepage: 5e-4,
        semi_axis: 3e-3,
        residual: 2e-4,
    };
    let pairs = [
        ("Car7216_0001r.whl", "UIC60", 10e-3),
        ("avg_wheel.whl", "UIC60", 10e-3),
        ("Car7216_0001r.whl", "avg_HR.BAN", 10e-3),
        ("avg_wheel.whl", "avg_HR.BAN", 9.1e-3),
    ];
    for (wheel, rail, half_range) in pairs {
        let solver = solver(wheel, rail);
        let g = CurvingGeometry::new(&solver, &table(&solver, half_range), &common::steel()).unwrap();
        let mut p = common::problem(&g, &Heuristic);
        p.load = WheelsetLoad::new(137.8e3);
        let ops: Vec<Operating> = (0..20)
            .map(|i| {
                let k = 1.0 / 3000.0 + i as f64 / 19.0 * (1.0 / 150.0 - 1.0 / 3000.0);
                common::op(1.0 / k)
            })
            .collect();
        let out = sweep(&p, &ops, &mut |_| {});
        let mut converged = 0;
        for s in out.iter().flatten() {
            common::check::verify(s, &solver, p.model, &common::steel(), &p.load, p.friction, &tol);
            converged += 1;
        }
        eprintln!("{wheel} on {rail}: {converged} of 20 converged");
        assert!(converged >= MIN_CONVERGED, "{wheel} on {rail}: {converged} of 20");
    }
}

/// Points of the 20 that must converge on every pair.
const MIN_CONVERGED: usize = 15;
