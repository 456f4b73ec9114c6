//! # mirror_symmetry_different_wheels
//!
//! Source: mirror symmetry of the track frame (docs/conventions.md): the
//! reflection y → −y maps the left side onto the right. A wheelset with
//! left wheel A and right wheel B shifted by +y is the mirror image of the
//! wheelset with left B and right A shifted by −y: roll changes sign, dz is
//! the same, left and right contacts swap (y_track changes sign), Δr changes
//! sign.
//! Goal: the solver respects it when the two wheels differ.
//! Parameters: S1002 and the averaged measured wheel `avg_wheel.whl`
//! (smoothing 1 mm) on the benchmark UIC60 (already canted 1:40), gauge
//! 1435 mm, flange-back distance 1360 mm, r0 = 460 mm.

use crate::common;

use wheelrail_geometry::{ContactSolver, SearchOptions, Track, Wheelset};
use wheelrail_profile::{builtin, parse_profile, Profile};

fn avg_wheel() -> Profile {
    let path = format!("{}/../../data/profiles/avg_wheel.whl", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    Profile::from_points(parse_profile(&text, "avg_wheel.whl", None).unwrap(), 1e-3).unwrap()
}

#[test]
fn a_left_b_right_plus_y_mirrors_b_left_a_right_minus_y() {
    let (_, track): (_, Track) = common::mbench();
    let a = Profile::from_points(builtin("S1002").unwrap(), 0.0).unwrap();
    let b = avg_wheel();
    let ab = Wheelset {
        left: a.clone(),
        right: b.clone(),
        ..Wheelset::symmetric(a.clone())
    };
    let ba = Wheelset {
        left: b,
        right: a,
        ..ab.clone()
    };
    let s_ab = ContactSolver::new(&ab, &track, SearchOptions::default()).unwrap();
    let s_ba = ContactSolver::new(&ba, &track, SearchOptions::default()).unwrap();
    for y in [0.0, 1.3e-3, -2.7e-3, 4.4e-3, -6.1e-3, 8.0e-3, -9.5e-3] {
        let p = s_ab.solve(y).unwrap();
        let m = s_ba.solve(-y).unwrap();
        assert!((p.roll + m.roll).abs() < 1e-11, "y {y}: roll {} {}", p.roll, m.roll);
        assert!((p.dz - m.dz).abs() < 1e-11, "y {y}: dz {} {}", p.dz, m.dz);
        assert!((p.delta_r + m.delta_r).abs() < 1e-11, "y {y}");
        for (c, d) in [(&p.left, &m.right), (&p.right, &m.left)] {
            assert_eq!(c.len(), d.len(), "y {y}: {c:?} {d:?}");
            for (c, d) in c.iter().zip(d) {
                assert!((c.r - d.r).abs() < 1e-11);
                assert!((c.delta - d.delta).abs() < 1e-9);
                assert!((c.y_wheel - d.y_wheel).abs() < 1e-9);
                assert!((c.y_rail - d.y_rail).abs() < 1e-9);
                assert!((c.y_track + d.y_track).abs() < 1e-9);
                assert!((c.gap - d.gap).abs() < 1e-11);
            }
        }
    }
}
