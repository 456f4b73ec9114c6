//! # mbench_s1002_uic60_flange_contact
//!
//! Sources: (1) the contact search of the geometry crate
//! (`ContactSolver`), run afresh at each solution's shift, cold
//! (`solve`) and by its fallback scan of the roll (`rigid_states`): an
//! evaluation independent of the curving geometry's interpolation and of
//! its two-point solve; (2) a fine contact table (rows 0.1 µm apart,
//! marched with the search) around the flange jump; (3) Moas 1987 §5.4 ("the
//! longitudinal creep forces that develop at the flange and tread of the
//! left wheel are in opposite directions"); (4) the free-body equilibrium
//! recomputed in `common::check` from the searched geometry.
//! Goal: the flange two-point contact pairs two points that both touch at
//! its shift; the geometry the equations use is the search's to 0.05° and
//! 1 µm at every converged point of a sweep through flange contact;
//! R = 80 m converges; the flange regime's load split and yaw behave as
//! the physics requires.
//! Parameters: S1002/UIC60 (Manchester benchmark), W = 137.8 kN, μ = 0.3,
//! heuristic creep model, V = 20 m/s, right-hand curves, no cant (the
//! report in issue #10).
use crate::common;

use common::check::{Tolerances, TOUCHING};
use std::f64::consts::FRAC_PI_4;
use wheelrail_contact::creep::Heuristic;
use wheelrail_curving::*;
use wheelrail_geometry::{ContactPoint, ContactRow};

/// The accuracy the curving geometry promises against the contact search
/// (docs/curving.md §9): 0.05° in δ and roll, 1 µm in r and the contact
/// positions; the creepage, Hertz and residual tolerances are those of
/// `equilibrium_sweep.rs`.
const TOL: Tolerances = Tolerances {
    angle: 0.05 * std::f64::consts::PI / 180.0,
    length: 1e-6,
    creepage: 5e-4,
    semi_axis: 3e-3,
    residual: 2e-4,
};

/// The report's problem: W = 137.8 kN.
fn report_problem(geometry: &CurvingGeometry) -> CurvingProblem<'_> {
    let mut p = common::problem(geometry, &Heuristic);
    p.load = WheelsetLoad::new(137.8e3);
    p
}

fn sweep_radii(p: &CurvingProblem, radii: &[f64]) -> Vec<CurvingSolution> {
    let ops: Vec<Operating> = radii.iter().map(|&r| common::op(r)).collect();
    sweep(p, &ops, &mut |_| {})
        .into_iter()
        .zip(radii)
        .map(|(r, radius)| r.unwrap_or_else(|e| panic!("R = {radius} m: {e}")))
        .collect()
}

fn left(s: &CurvingSolution) -> Vec<&ContactResult> {
    s.contacts.iter().filter(|c| c.wheel == Wheel::Left).collect()
}

/// Every converged point of a radius sweep from the tread through the
/// flange-root jump into flange contact: the geometry of every contact is
/// the fresh search's at the solution's shift (δ and roll to 0.05°; r,
/// y_track, z_track and y_wheel to 1 µm), and at a two-point regime the
/// search lists both points touching (gap ≤ 1 nm, `common::check`).
#[test]
fn sweep_through_flange_contact_geometry_is_the_search() {
    let (_, geometry) = common::mbench();
    let p = report_problem(geometry);
    let radii = [
        130.0, 120.0, 110.0, 107.0, 105.0, 102.0, 100.0, 97.0, 95.0, 94.0, 93.0, 92.0, 90.0, 85.0, 80.0,
    ];
    let out = sweep_radii(&p, &radii);
    let mut worst = common::check::Measured::default();
    for s in &out {
        let got = common::check::verify(
            s,
            common::mbench_solver_cached(),
            p.model,
            &common::steel(),
            &p.load,
            p.friction,
            &TOL,
        );
        worst.angle = worst.angle.max(got.angle);
        worst.length = worst.length.max(got.length);
        worst.residual = worst.residual.max(got.residual);
        eprintln!(
            "R {} {:?} x {:.6} mm θ {:.3} mrad: {got:?}",
            s.operating.radius,
            s.regime,
            s.x * 1e3,
            s.yaw * 1e3
        );
    }
    eprintln!("worst {worst:?}");
    // the sweep passes through both two-point contacts near x_f and ends
    // in flange contact
    let (x_f, _) = geometry.flange_shifts();
    let x_f = x_f.unwrap();
    assert!(out.iter().any(|s| matches!(s.regime,
        Regime::TwoPointTread { shift } if shift < x_f && shift > x_f - 1e-6)));
    assert!(out
        .iter()
        .any(|s| matches!(s.regime, Regime::Flange { shift } if shift == x_f)));
    assert!(matches!(out.last().unwrap().regime, Regime::Flange { .. }));
}

/// The contact of `row`'s left wheel nearest `target` along the wheel.
fn nearest<'a>(row: &'a ContactRow, target: &ContactPoint) -> &'a ContactPoint {
    row.left
        .iter()
        .min_by(|a, b| {
            (a.y_wheel - target.y_wheel)
                .abs()
                .total_cmp(&(b.y_wheel - target.y_wheel).abs())
        })
        .unwrap()
}

/// The flange jump's pair on S1002/UIC60 against a fine table (0.1 µm rows
/// from x_f − 3 µm to x_f + 2 µm, x_f from the coarse table): the last row
/// before the flange takes over has the root point the pair must use, the
/// first row after it the flange point, each to within the change of δ
/// over one row (the jump lies between them); the two-point shift is where
/// the flange point's gap, extrapolated linearly from the last two rows
/// before the jump, reaches zero (to 2 nm: its second difference over a
/// row is below 1 % of the first). And at
/// that shift both a cold search and the fallback scan of the roll list
/// both points as touching (gap ≤ 1 nm).
#[test]
fn flange_jump_pair_both_touch() {
    let (table, geometry) = common::mbench();
    let solver = common::mbench_solver_cached();
    let tp = geometry
        .jumps()
        .iter()
        .find(|j| j.flange && j.side == Wheel::Left)
        .unwrap();
    assert!(tp.lower.delta < FRAC_PI_4 && tp.upper.delta > FRAC_PI_4);

    let x_f = table.x_f_left.unwrap();
    let step = 0.1e-6;
    // the fine table: rows marched outward on the 0.1 µm grid, each solve
    // from the previous row's roll (as `contact_table` marches)
    let mut rows: Vec<ContactRow> = Vec::new();
    for j in 0..=50 {
        let y = x_f - 3e-6 + j as f64 * step;
        let guess = match rows.last() {
            Some(r) => r.roll,
            None => solver.solve(y).unwrap().roll,
        };
        rows.push(solver.solve_from(y, guess).unwrap());
    }
    let k = rows
        .windows(2)
        .position(|w| !w[0].primary(Wheel::Left).flange && w[1].primary(Wheel::Left).flange)
        .expect("the flange jump inside the fine table");
    assert!(k >= 1 && k + 2 < rows.len());
    let (root, flange) = (rows[k].primary(Wheel::Left), rows[k + 1].primary(Wheel::Left));
    let d_root = (root.delta - rows[k - 1].primary(Wheel::Left).delta).abs();
    let d_flange = (rows[k + 2].primary(Wheel::Left).delta - flange.delta).abs();
    eprintln!(
        "fine table: root δ {:.4}° (step {:.4}°), flange δ {:.4}° (step {:.4}°); pair {:.4}° / {:.4}°",
        root.delta.to_degrees(),
        d_root.to_degrees(),
        flange.delta.to_degrees(),
        d_flange.to_degrees(),
        tp.lower.delta.to_degrees(),
        tp.upper.delta.to_degrees()
    );
    assert!((tp.lower.delta - root.delta).abs() <= d_root + 1e-9);
    assert!((tp.upper.delta - flange.delta).abs() <= d_flange + 1e-9);
    // the two-point shift from the fine rows' gaps: below the jump the
    // root point is the primary and the roll a smooth function of the
    // shift, so the flange point's gap falls smoothly to zero at the jump;
    // extrapolated linearly from rows k − 1 and k (beyond the jump the
    // roll follows the flange and the gaps have a kink there)
    let g0 = nearest(&rows[k - 1], flange).gap;
    let g1 = nearest(&rows[k], flange).gap;
    assert!(g0 > g1 && g1 > 0.0, "flange gaps {g0} {g1}");
    let y_lin = rows[k].y + step * g1 / (g0 - g1);
    assert!(
        (tp.shift - y_lin).abs() < 2e-9,
        "two-point shift {} vs {y_lin} from the fine rows",
        tp.shift
    );
    // both points touch at the shift: a cold search and the roll scan
    let mut states = solver.rigid_states(tp.shift);
    assert_eq!(states.len(), 1, "one rigid state at the jump");
    states.push(solver.solve(tp.shift).unwrap());
    for row in &states {
        assert!((row.roll - tp.roll).abs() < 1e-9, "roll {} vs {}", row.roll, tp.roll);
        for p in [&tp.lower, &tp.upper] {
            let c = row
                .left
                .iter()
                .find(|c| (c.y_wheel - p.y_wheel).abs() < 1e-8)
                .unwrap_or_else(|| panic!("δ = {} not among {:?}", p.delta, row.left));
            assert!(c.gap <= TOUCHING, "gap {} m at δ = {}", c.gap, c.delta);
            // the scan solves the roll to its bracketed tolerance (1e-9 m
            // in lift, 2e-11 rad here): δ then moves by 1e-7 rad
            assert!(
                (c.delta - p.delta).abs() < 1e-6 && (c.r - p.r).abs() < 1e-8,
                "δ {} vs {}, r {} vs {}, roll {} vs {}",
                c.delta,
                p.delta,
                c.r,
                p.r,
                row.roll,
                tp.roll
            );
        }
    }
}

/// R = 80 m converges (it failed before: the flange regime paired a root
/// point that did not touch), and the flange regime from its onset to
/// 80 m behaves as the physics requires:
///
/// * the tread (flange-root) and flange contacts of the flanging wheel
///   carry longitudinal creep forces of opposite signs (Moas §5.4: their
///   rolling radii differ by far more than the wheelset's mean creep can
///   make up, so one is driven and the other braked) and both N > 0;
/// * with the shift held at x_f the extra inward lateral force a sharper
///   curve needs comes from the flange: N_F grows and N_T falls
///   monotonically as R decreases, and N_F starts from nearly zero at the
///   onset (the flange load is continuous with the single-point state);
/// * the yaw grows monotonically with the curvature (the creep forces'
///   share of the lateral force grows only through η ∝ θ);
/// * the flanging wheel's L/V stays below Nadal's limit (μ = 0.3).
#[test]
fn r80_converges_and_flange_regime_is_physical() {
    let (_, geometry) = common::mbench();
    let p = report_problem(geometry);
    let radii = [100.0, 95.0, 93.0, 92.0, 90.0, 88.0, 85.0, 82.0, 80.0];
    let out = sweep_radii(&p, &radii);
    let flange: Vec<&CurvingSolution> = out
        .iter()
        .filter(|s| matches!(s.regime, Regime::Flange { .. }))
        .collect();
    let r90 = flange
        .iter()
        .find(|s| s.operating.radius == 90.0)
        .expect("R = 90 m in flange contact");
    let r80 = out.last().unwrap();
    assert!(matches!(r80.regime, Regime::Flange { .. }) && r80.converged);
    assert!(r80.residual_max < p.newton.residual_tolerance);
    let w = p.load.axle_load;
    for s in &flange {
        let l = left(s);
        assert_eq!(l.len(), 2);
        let (tread, fl) = (l[0], l[1]);
        assert_eq!((tread.kind, fl.kind), (ContactKind::Tread, ContactKind::Flange));
        assert!(
            tread.n > 0.0 && fl.n > 0.0,
            "R {}: N_T {} N_F {}",
            s.operating.radius,
            tread.n,
            fl.n
        );
        assert!(
            tread.fx * fl.fx < 0.0,
            "R {}: Fx {} / {}",
            s.operating.radius,
            tread.fx,
            fl.fx
        );
        assert!(s.wheels[0].l_over_v < s.wheels[0].nadal_limit.unwrap());
        eprintln!(
            "R {}: θ {:.3} mrad, N_T {:.0} N_F {:.0} N_R {:.0} N, Fx_T {:.0} Fx_F {:.0} N",
            s.operating.radius,
            s.yaw * 1e3,
            tread.n,
            fl.n,
            s.contacts[2].n,
            tread.fx,
            fl.fx
        );
    }
    assert!(flange.len() >= 6, "{} flange points", flange.len());
    for pair in flange.windows(2) {
        let (a, b) = (pair[0], pair[1]); // b is the sharper curve
        let (la, lb) = (left(a), left(b));
        assert!(
            lb[1].n > la[1].n && lb[0].n < la[0].n,
            "R {} → {}",
            a.operating.radius,
            b.operating.radius
        );
        assert!(b.yaw > a.yaw, "θ {} → {}", a.yaw, b.yaw);
    }
    assert!(
        left(flange[0])[1].n < 0.1 * w,
        "N_F at the onset {}",
        left(flange[0])[1].n
    );
    assert!(left(r90)[1].n > 0.0);
}
