//! Property test (issue #14, item 6): small random perturbations of the
//! profiles move the contact points continuously with the lateral shift
//! except at the jumps the contact table reports.
//!
//! Source: a wheel's primary contact point is a continuous function of the
//! shift wherever the gap's global minimum stays on one local minimum; it
//! jumps where the global minimum passes to another one (Moas 1987, §2.2;
//! docs/geometry.md). The check is independent of the table's own jump
//! search (screen 0.3 mm between rows, bisection to 1 µm, a jump when the
//! point moves by more than 20 µm across the last bracket): each step
//! between rows whose primary point moves by more than 0.15 mm is sampled
//! again by direct contact searches at 20 shifts 5 µm apart. A motion above
//! 0.1 mm across one 5 µm sub-step is bisected (keeping the half that moves
//! more) down to 10 nm: a discontinuity keeps at least half its motion, or
//! 20 µm (a bumped profile can jump in a cascade of smaller steps within a
//! micrometre), across the last bracket, while a continuous branch, however
//! steep (S1002 on UIC60 has slopes beyond 40 just after its jumps, falling
//! off as a square root), keeps a small fraction (√(10 nm / 5 µm) ≈ 4 % at
//! a square-root end, and less than 20 µm beyond 0.1 µm from it). Every
//! discontinuity found so must lie within 2 µm of a jump the table
//! reports, or in a row step where it reports one (the table reports one
//! jump per step: bumped profiles can jump twice within a few micrometres,
//! and the table lists the cascade once); conversely every reported jump of more than
//! 0.1 mm must be a discontinuity by the same test across ±2 µm of where it
//! is reported.
//!
//! Pair: S1002 on UIC60 (the Manchester benchmark, table −12 … 12 mm,
//! 0.1 mm steps), each profile's points raised by a Gaussian bump
//! `a exp(−((s − c)/w)²)`, |a| ≤ 5 µm (8 pairs; the slow tier 64 pairs
//! with |a| ≤ 10 µm), w 2 … 8 mm, c anywhere across the contact region:
//! measured-profile noise and wear of that size. Seeded, so every run draws
//! the same profiles.

use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use wheelrail_geometry::{contact_table, ContactSolver, SearchOptions, Side, TableOptions, Track, Wheelset};
use wheelrail_profile::{builtin, Profile};

/// A Gaussian bump on a profile's points.
#[derive(Clone, Copy, Debug)]
struct Bump {
    /// height \[m\]
    a: f64,
    /// centre \[m\], in the profile's own `s`
    c: f64,
    /// width \[m\]
    w: f64,
}

/// Bumps of height up to `height` \[m\].
fn bump(height: f64) -> impl Strategy<Value = Bump> {
    (-height..height, -30e-3..30e-3f64, 2e-3..8e-3f64).prop_map(|(a, c, w)| Bump { a, c, w })
}

fn bumped(name: &str, b: Bump) -> Profile {
    let mut points = builtin(name).unwrap();
    for (s, z) in points.s.iter().zip(points.z.iter_mut()) {
        *z += b.a * (-((s - b.c) / b.w).powi(2)).exp();
    }
    Profile::from_points(points, 0.0).unwrap()
}

/// Sub-steps of a resampled row step, their spacing, and the motion across
/// one that is a discontinuity.
const SUBSTEPS: usize = 20;
const SUBSTEP: f64 = 5e-6;
const STEEP: f64 = 0.1e-3;
/// The motion across the last 10 nm bracket that is a discontinuity
/// whatever the bracket's motion before (a slope of 2000; module docs).
const JUMP_AT_10_NM: f64 = 20e-6;

fn moved(a: &wheelrail_geometry::ContactPoint, b: &wheelrail_geometry::ContactPoint) -> f64 {
    (a.y_wheel - b.y_wheel).abs().max((a.y_rail - b.y_rail).abs())
}

/// The shift of a discontinuity of `side`'s primary point in `[y0, y1]`, by
/// bisection to 10 nm (module docs), or `None` where the motion is continuous.
fn discontinuity(solver: &ContactSolver, side: Side, mut y0: f64, mut y1: f64) -> Option<f64> {
    let at = |y: f64| solver.solve(y).unwrap().primary(side).clone();
    let (mut p0, mut p1) = (at(y0), at(y1));
    let motion = moved(&p0, &p1);
    while y1 - y0 > 10e-9 {
        let ym = 0.5 * (y0 + y1);
        let pm = at(ym);
        if moved(&p0, &pm) >= moved(&pm, &p1) {
            (y1, p1) = (ym, pm);
        } else {
            (y0, p0) = (ym, pm);
        }
    }
    (moved(&p0, &p1) > JUMP_AT_10_NM.min(0.5 * motion)).then_some(0.5 * (y0 + y1))
}

/// The property for one pair of bumps (module docs).
fn continuous_except_at_reported_jumps(wheel: Bump, rail: Bump) -> Result<(), TestCaseError> {
    let ws = Wheelset::symmetric(bumped("S1002", wheel));
    let tr = Track::symmetric(bumped("UIC60", rail), 0.0);
    let solver = ContactSolver::new(&ws, &tr, SearchOptions::default()).unwrap();
    let options = TableOptions::default();
    let table = contact_table(&solver, &options).unwrap();
    let reported = |side: Side, y: f64, within: f64| {
        table
            .jumps
            .iter()
            .any(|j| j.side == side && (j.shift - y).abs() <= within)
    };
    let (mut resampled, mut found) = (0, 0);
    for pair in table.rows.windows(2) {
        for side in [Side::Left, Side::Right] {
            if moved(pair[0].primary(side), pair[1].primary(side)) <= 0.15e-3 {
                continue;
            }
            resampled += 1;
            let step = (pair[1].y - pair[0].y) / SUBSTEPS as f64;
            prop_assert!((step - SUBSTEP).abs() < 1e-12);
            let mut last = pair[0].primary(side).clone();
            for k in 1..=SUBSTEPS {
                let y = pair[0].y + step * k as f64;
                let here = solver.solve(y).unwrap().primary(side).clone();
                if moved(&last, &here) > STEEP {
                    if let Some(at) = discontinuity(&solver, side, y - step, y) {
                        found += 1;
                        // the table reports one jump per row step (its
                        // bisection follows one bracket): a second jump of a
                        // cascade within the step is covered by that report
                        let in_step = table
                            .jumps
                            .iter()
                            .any(|j| j.side == side && j.shift >= pair[0].y && j.shift <= pair[1].y);
                        prop_assert!(
                            reported(side, at, 2e-6) || in_step,
                            "{side:?} primary point jumps by {:.4} mm at y = {:.5} mm, no jump reported there (jumps: {:?})",
                            1e3 * moved(&last, &here), 1e3 * at,
                            table.jumps.iter().map(|j| (j.side, 1e3 * j.shift)).collect::<Vec<_>>()
                        );
                    }
                }
                last = here;
            }
        }
    }
    for j in &table.jumps {
        let size = (j.to_y_wheel - j.from_y_wheel)
            .abs()
            .max((j.to_y_rail - j.from_y_rail).abs());
        if size <= STEEP {
            continue;
        }
        prop_assert!(
            discontinuity(&solver, j.side, j.shift - 2e-6, j.shift + 2e-6).is_some(),
            "reported jump of {:.4} mm at {:.5} mm ({:?}) is not a discontinuity",
            1e3 * size,
            1e3 * j.shift,
            j.side
        );
    }
    // the benchmark pair has its jumps (tread to flange) within ±12 mm,
    // so steps were resampled and discontinuities found: not vacuous
    prop_assert!(resampled > 0 && found > 0, "resampled {resampled}, found {found}");
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 8, rng_seed: RngSeed::Fixed(14), ..ProptestConfig::default() })]

    #[test]
    fn contact_points_move_continuously_except_at_the_reported_jumps(wheel in bump(5e-6), rail in bump(5e-6)) {
        continuous_except_at_reported_jumps(wheel, rail)?;
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, rng_seed: RngSeed::Fixed(15), ..ProptestConfig::default() })]

    /// The slow tier (`cargo test --release -- --ignored`, run by `.ci/run`):
    /// 64 pairs with bumps up to 10 µm (about a minute).
    #[test]
    #[ignore]
    fn contact_points_move_continuously_except_at_the_reported_jumps_many_and_larger_bumps(
        wheel in bump(10e-6),
        rail in bump(10e-6),
    ) {
        continuous_except_at_reported_jumps(wheel, rail)?;
    }
}
