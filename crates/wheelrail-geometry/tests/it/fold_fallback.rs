//! # fold_fallback
//!
//! Source: the definition of the rigid problem (both wheels touch:
//! `f(φ) = L_left − L_right = 0`, `docs/geometry.md`), evaluated here
//! independently by brute force from `Profile::sample` points (the test's
//! own placement, cant and rail envelope, as in `mbench_s1002_uic60.rs`
//! `no_penetration_anywhere`); mirror symmetry (docs/conventions.md); the
//! table's definition (continuation outward from the centre).
//! Goal: a single solve at a shift where several rigid states exist (the
//! flange-climb fold of `avg_wheel.whl` on `avg_HR.BAN`, both unsmoothed,
//! canted 1:40) converges, with a cold guess or a poor one, to the state
//! the documented rule names; no rigid state has a lower `dz` than the cold
//! solve's; S1002/UIC60 cold solves equal the marched table.
//! Parameters: gauge 1435 mm, flange-back distance 1360 mm, r0 460 mm.

use crate::common;

use wheelrail_geometry::{
    contact_table, ContactRow, ContactSolver, RollSource, RootRule, SearchOptions, Side, TableOptions, Track, Wheelset,
};
use wheelrail_profile::{parse_profile, Profile};

fn load(file: &str, smoothing: f64) -> Profile {
    let path = format!("{}/../../data/profiles/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    Profile::from_points(parse_profile(&text, file, None).unwrap(), smoothing).unwrap()
}

fn fold_pair() -> (Wheelset, Track) {
    let wheelset = Wheelset {
        flange_back_distance: 1.360,
        nominal_radius: 0.460,
        ..Wheelset::symmetric(load("avg_wheel.whl", 0.0))
    };
    let track = Track {
        gauge: 1.435,
        ..Track::symmetric(load("avg_HR.BAN", 0.0), (1.0f64 / 40.0).atan())
    };
    (wheelset, track)
}

/// Brute-force lifts from profile samples (independent of the solver):
/// the left wheel in its outward frame; by symmetry of the pair the right
/// wheel at (y, φ) is the left one at (−y, −φ).
struct Brute {
    /// Wheel samples `(u_w, z_w)` in the wheelset frame.
    wheel: Vec<(f64, f64)>,
    /// Rail samples `(u, z)` in the track frame (outward, top at 0).
    rail: Vec<(f64, f64)>,
    u_lo: f64,
    buckets: Vec<Vec<usize>>,
}

const BUCKET: f64 = 1e-4;

impl Brute {
    fn new(ws: &Wheelset, tr: &Track, step: f64) -> Brute {
        // Rail canted counter-clockwise by the inclination, then the top
        // (highest point) and the gauge point 14 mm below it.
        let (sa, ca) = tr.rail_inclination.sin_cos();
        let canted: Vec<(f64, f64)> = tr
            .left
            .sample(step)
            .iter()
            .map(|q| (q.s * ca - q.z * sa, q.s * sa + q.z * ca))
            .collect();
        let (z_top, s_gauge) = common::top_and_gauge_point(&canted, tr.gauge_height);
        let rail: Vec<(f64, f64)> = canted
            .iter()
            .map(|p| (p.0 + 0.5 * tr.gauge - s_gauge, p.1 - z_top))
            .collect();
        let wp: Vec<(f64, f64)> = ws.left.sample(step).iter().map(|q| (q.s, q.z)).collect();
        let z_tape = common::tape_circle_height(&wp);
        let wheel = wp
            .iter()
            .map(|&(s, z)| {
                (
                    s + 0.5 * ws.flange_back_distance - ws.flange_back_s,
                    z - z_tape - ws.nominal_radius,
                )
            })
            .collect();
        let u_lo = rail.iter().map(|p| p.0).fold(f64::INFINITY, f64::min);
        let u_hi = rail.iter().map(|p| p.0).fold(f64::NEG_INFINITY, f64::max);
        let nb = ((u_hi - u_lo) / BUCKET) as usize + 2;
        let mut buckets: Vec<Vec<usize>> = vec![Vec::new(); nb];
        for i in 0..rail.len() - 1 {
            let (a, b) = (rail[i].0.min(rail[i + 1].0), rail[i].0.max(rail[i + 1].0));
            let (k0, k1) = (((a - u_lo) / BUCKET) as usize, ((b - u_lo) / BUCKET) as usize);
            for list in &mut buckets[k0..=k1] {
                list.push(i);
            }
        }
        Brute {
            wheel,
            rail,
            u_lo,
            buckets,
        }
    }

    /// The rail's upper envelope at `u` (highest chord of the samples).
    fn height(&self, u: f64) -> Option<f64> {
        let k = (u - self.u_lo) / BUCKET;
        if k < 0.0 || k as usize >= self.buckets.len() {
            return None;
        }
        let mut best: Option<f64> = None;
        for &i in &self.buckets[k as usize] {
            let (p, q) = (self.rail[i], self.rail[i + 1]);
            if (p.0 - u) * (q.0 - u) <= 0.0 && p.0 != q.0 {
                let z = p.1 + (q.1 - p.1) * (u - p.0) / (q.0 - p.0);
                best = Some(best.map_or(z, |b: f64| b.max(z)));
            }
        }
        best
    }

    /// Lift of the left wheel: `max (R(U) − Z_rel)` over the samples, at
    /// outward shift `ys` and roll `phi` (docs/geometry.md, kinematics).
    fn lift(&self, ys: f64, phi: f64) -> f64 {
        let (sn, c) = phi.sin_cos();
        self.wheel
            .iter()
            .filter_map(|&(u, zw)| self.height(ys + u * c - zw * sn).map(|h| h - (u * sn + zw * c)))
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// `f(φ) = L_left − L_right` and `z_c = max(L_left, L_right)`.
    fn f(&self, y: f64, phi: f64) -> (f64, f64) {
        let (l, r) = (self.lift(y, phi), self.lift(-y, -phi));
        (l - r, l.max(r))
    }
}

/// Roots of the brute-force `f` with their `dz`: sign changes on a grid of
/// 1 mrad over [−0.1, 0.1] rad (the solver's `max_roll`) and 0.05 mrad over
/// [−15, 15] mrad, each bisected to 1e-9 rad.
fn brute_roots(brute: &Brute, y: f64, r0: f64) -> Vec<(f64, f64)> {
    let mut grid: Vec<f64> = (-100..=100).map(|k| k as f64 * 1e-3).collect();
    grid.extend((-300..=300).map(|k| k as f64 * 0.05e-3));
    grid.sort_by(|a, b| a.total_cmp(b));
    grid.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
    let f: Vec<f64> = grid.iter().map(|&p| brute.f(y, p).0).collect();
    let mut roots = Vec::new();
    for k in 0..grid.len() - 1 {
        if (f[k] > 0.0) != (f[k + 1] > 0.0) {
            let (mut a, mut b, fa) = (grid[k], grid[k + 1], f[k]);
            while b - a > 1e-9 {
                let m = 0.5 * (a + b);
                if (brute.f(y, m).0 > 0.0) == (fa > 0.0) {
                    a = m;
                } else {
                    b = m;
                }
            }
            let m = 0.5 * (a + b);
            roots.push((m, brute.f(y, m).1 - r0));
        }
    }
    roots
}

fn same_state(a: &ContactRow, b: &ContactRow, tol: f64) {
    assert!(
        (a.roll - b.roll).abs() < tol,
        "y {}: roll {} vs {}",
        a.y,
        a.roll,
        b.roll
    );
    assert!((a.dz - b.dz).abs() < tol, "y {}: dz {} vs {}", a.y, a.dz, b.dz);
    for side in Side::BOTH {
        let (p, q) = (a.primary(side), b.primary(side));
        assert!(
            (p.y_wheel - q.y_wheel).abs() < tol,
            "y {} {side}: {} vs {}",
            a.y,
            p.y_wheel,
            q.y_wheel
        );
        assert!(
            (p.y_rail - q.y_rail).abs() < tol,
            "y {} {side}: {} vs {}",
            a.y,
            p.y_rail,
            q.y_rail
        );
        assert!(
            (p.delta - q.delta).abs() < tol,
            "y {} {side}: {} vs {}",
            a.y,
            p.delta,
            q.delta
        );
    }
}

/// Mirror symmetry (docs/conventions.md): −y is +y with the sides swapped.
fn mirrored(p: &ContactRow, m: &ContactRow) {
    assert!((p.roll + m.roll).abs() < 1e-12, "roll {} {}", p.roll, m.roll);
    assert!((p.dz - m.dz).abs() < 1e-12);
    for (a, b) in [
        (p.primary(Side::Left), m.primary(Side::Right)),
        (p.primary(Side::Right), m.primary(Side::Left)),
    ] {
        assert!((a.y_wheel - b.y_wheel).abs() < 1e-10 && (a.delta - b.delta).abs() < 1e-10);
    }
    assert_eq!(p.roll_source, m.roll_source);
}

/// (1) At ±9.13 mm, inside the fold, the pair has three rigid states
/// (brute force: three sign changes of f). The cold solve gives the one of
/// lowest dz, mirror-symmetric, and it is the branch the table marched
/// along from the centre (rows at multiples of 0.0913 mm, ending at ±9.13
/// mm), to 1e-9 m / 1e-9 rad.
#[test]
fn cold_solve_in_the_fold_is_the_marched_lowest_state() {
    let (ws, tr) = fold_pair();
    let solver = ContactSolver::new(&ws, &tr, SearchOptions::default()).unwrap();
    let options = TableOptions {
        y_min: -9.13e-3,
        y_max: 9.13e-3,
        y_step: 0.0913e-3,
        ..TableOptions::default()
    };
    let table = contact_table(&solver, &options).unwrap();
    let ends = [table.rows.first().unwrap(), table.rows.last().unwrap()];
    assert!((ends[0].y + 9.13e-3).abs() < 1e-15 && (ends[1].y - 9.13e-3).abs() < 1e-15);
    let cold: Vec<ContactRow> = ends.iter().map(|r| solver.solve(r.y).unwrap()).collect();
    mirrored(&cold[1], &cold[0]);
    for (c, r) in cold.iter().zip(ends) {
        same_state(c, r, 1e-9);
    }
    // The states the fallback scan finds: three, the cold one the lowest.
    let states = solver.rigid_states(9.13e-3);
    assert_eq!(
        states.len(),
        3,
        "{:?}",
        states.iter().map(|s| (s.roll, s.dz)).collect::<Vec<_>>()
    );
    let lowest = states.iter().min_by(|a, b| a.dz.total_cmp(&b.dz)).unwrap();
    same_state(lowest, &cold[1], 1e-9);
}

/// (2) Brute force: the states the solver returns (cold at ±9.13 mm, where
/// the local iteration converges, and at ±9.18125 mm, past the end of the
/// lower branch, where it fails from roll 0 and the fallback scan decides)
/// are roots of the independently computed f, and no root of that f has a
/// lower dz.
#[test]
fn no_rigid_state_lower_than_the_cold_solve() {
    let (ws, tr) = fold_pair();
    let solver = ContactSolver::new(&ws, &tr, SearchOptions::default()).unwrap();
    let brute = Brute::new(&ws, &tr, 20e-6);
    for (y, n_roots, source) in [
        (9.13e-3, 3, RollSource::Local),
        (
            9.18125e-3,
            1,
            RollSource::Scan {
                roots: 1,
                rule: RootRule::LowestDz,
            },
        ),
    ] {
        let roots = brute_roots(&brute, y, ws.nominal_radius);
        assert_eq!(roots.len(), n_roots, "y {y}: {roots:?}");
        let (p, m) = (solver.solve(y).unwrap(), solver.solve(-y).unwrap());
        mirrored(&p, &m);
        assert_eq!(p.roll_source, source, "y {y}");
        // Brute force on 20 µm chords: roll to ~1e-6 rad, dz to ~1e-7 m.
        let own = roots
            .iter()
            .min_by(|a, b| (a.0 - p.roll).abs().total_cmp(&(b.0 - p.roll).abs()))
            .unwrap();
        assert!(
            (own.0 - p.roll).abs() < 2e-6,
            "y {y}: roll {} vs brute {}",
            p.roll,
            own.0
        );
        assert!((own.1 - p.dz).abs() < 2e-7, "y {y}: dz {} vs brute {}", p.dz, own.1);
        for r in &roots {
            assert!(r.1 >= p.dz - 2e-7, "y {y}: brute root {r:?} below dz {}", p.dz);
        }
    }
}

/// The guess rule: from a poor guess the local iteration fails and the
/// fallback keeps the root nearest the guess (9.15 mm, guess 2 mrad: the
/// middle of the three states, as listed by `rigid_states`).
#[test]
fn solve_from_keeps_the_root_nearest_the_guess() {
    let (ws, tr) = fold_pair();
    let solver = ContactSolver::new(&ws, &tr, SearchOptions::default()).unwrap();
    let states = solver.rigid_states(9.15e-3);
    assert_eq!(states.len(), 3);
    let row = solver.solve_from(9.15e-3, 2e-3).unwrap();
    assert_eq!(
        row.roll_source,
        RollSource::Scan {
            roots: 3,
            rule: RootRule::NearestGuess
        }
    );
    assert_eq!(row.other_roots(), Some(2));
    same_state(&row, &states[1], 1e-9);
    mirrored(&row, &solver.solve_from(-9.15e-3, -2e-3).unwrap());
}

/// (3) S1002/UIC60 (single state everywhere): cold solves every 0.5 mm over
/// ±12 mm equal the rows of the table marched from the centre.
#[test]
fn mbench_cold_solves_equal_the_marched_table() {
    let solver = common::mbench_solver();
    let table = contact_table(&solver, &TableOptions::default()).unwrap();
    let mut n = 0;
    for (k, row) in table.rows.iter().enumerate() {
        if k % 5 == 0 {
            same_state(&solver.solve(row.y).unwrap(), row, 1e-9);
            n += 1;
        }
    }
    assert_eq!(n, 49);
}
