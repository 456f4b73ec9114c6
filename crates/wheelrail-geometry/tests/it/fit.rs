//! # wheelset_fits_track
//!
//! Source: the definition of the flangeway clearance (`crate::fit`,
//! docs/geometry.md "Fit") computed by hand from the profile samples, and the
//! S1002 design flange thickness Sd = 32.5 mm at 10 mm below the tape circle
//! (EN 13715, the S1002 profile; 1360 + 2·32.5 = 1425 mm is the nominal
//! wheelset gauge-face dimension of the Manchester benchmark wheelset).
//! Goal: the clearance of the benchmark wheelset; typed errors for a
//! wheelset that does not fit (flange backs at the gauge; gauge 1600 mm).

use crate::common;

use wheelrail_geometry::{ContactSolver, GeometryError, Misfit, SearchOptions, Wheelset};
use wheelrail_profile::Profile;

/// Flange thickness by hand: straight-line interpolation between 10 µm
/// samples of `Profile::sample`, the flange tip the lowest sample at s < 0,
/// the active face where the profile, followed from the tip toward the
/// tread, rises through `z(0) − depth`; measured from the flange back at
/// s = −70 mm.
fn thickness_by_hand(p: &Profile, depth: f64) -> f64 {
    let pts = p.sample(10e-6);
    let z_tape = pts
        .windows(2)
        .filter(|w| (w[0].s <= 0.0) != (w[1].s <= 0.0))
        .map(|w| w[0].z + (w[1].z - w[0].z) * (0.0 - w[0].s) / (w[1].s - w[0].s))
        .fold(f64::INFINITY, f64::min);
    let level = z_tape - depth;
    let tip = (0..pts.len())
        .filter(|&i| pts[i].s < 0.0)
        .min_by(|&a, &b| pts[a].z.total_cmp(&pts[b].z))
        .unwrap();
    let i = (tip..pts.len() - 1)
        .find(|&i| pts[i].z <= level && pts[i + 1].z > level)
        .unwrap();
    let (a, b) = (&pts[i], &pts[i + 1]);
    a.s + (b.s - a.s) * (level - a.z) / (b.z - a.z) - Wheelset::CANONICAL_FLANGE_BACK_S
}

#[test]
fn mbench_clearance_by_hand() {
    let (ws, tr) = common::mbench();
    // The hand routine reproduces the S1002 design value (EN 13715).
    let sd10 = thickness_by_hand(&ws.left, 0.010);
    assert!((sd10 - 0.0325).abs() < 0.05e-3, "Sd(10 mm) = {sd10}");
    let solver = ContactSolver::new(&ws, &tr, SearchOptions::default()).unwrap();
    let fit = solver.fit();
    let t14 = thickness_by_hand(&ws.left, 0.014);
    assert!((fit.flange_thickness_left.unwrap() - t14).abs() < 1e-7);
    assert!((fit.flange_thickness_right.unwrap() - t14).abs() < 1e-7);
    let clearance = tr.gauge - (ws.flange_back_distance + 2.0 * t14);
    assert!(
        (fit.clearance.unwrap() - clearance).abs() < 2e-7,
        "{:?} vs {clearance}",
        fit
    );
    // Between the EN 15313 figure at 10 mm (1435 − 1425 = 10 mm) and 15 mm.
    assert!(clearance > 0.010 && clearance < 0.015, "{clearance}");
}

#[test]
fn flange_backs_at_the_gauge_do_not_fit() {
    let (mut ws, tr) = common::mbench();
    ws.flange_back_distance = 1.435;
    match ContactSolver::new(&ws, &tr, SearchOptions::default()) {
        Err(e @ GeometryError::DoesNotFit { .. }) => {
            let GeometryError::DoesNotFit {
                problem,
                clearance,
                gauge,
                flange_back_distance,
                ..
            } = &e
            else {
                unreachable!()
            };
            assert_eq!(*problem, Misfit::NoClearance);
            assert!(clearance.unwrap() < -0.05);
            assert_eq!((*gauge, *flange_back_distance), (1.435, 1.435));
            let msg = e.to_string();
            assert!(
                msg.contains("flange_back_distance") && msg.contains("track.gauge"),
                "{msg}"
            );
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn gauge_1600_does_not_fit() {
    let (ws, mut tr) = common::mbench();
    tr.gauge = 1.600;
    match ContactSolver::new(&ws, &tr, SearchOptions::default()) {
        Err(GeometryError::DoesNotFit { problem, clearance, .. }) => {
            // The flanges pass, but the rails are under the wheels' outer edges.
            assert!(clearance.unwrap() > 0.1);
            assert!(
                matches!(
                    problem,
                    Misfit::EdgeContactCentred { .. } | Misfit::CentredSearchFailed(_)
                ),
                "{problem:?}"
            );
        }
        other => panic!("{other:?}"),
    }
}
