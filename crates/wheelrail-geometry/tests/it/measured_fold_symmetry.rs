//! # measured_avg_wheel_on_uic60_true_fold
//!
//! Source: mirror symmetry (docs/conventions.md) and the definition of the
//! table (continuation outward from the centred wheelset).
//! Goal: on a symmetric pair whose rigid constraint folds (the flange-climb
//! jump of the averaged measured wheel `avg_wheel.whl` on the vertical-sided
//! `uic60_true.prr`, canted 1:40, near |y| = 9.2 mm), the jumps found toward
//! the left and toward the right must mirror each other. Between the two
//! ends of a fold the wheelset has two rigid solutions; refining a jump from
//! the outer row's solution picks the other branch on one side only, which
//! this test catches (it did, before the refinement followed the inner row).
//! Mesh: profile splines with smoothing 1 mm (wheel) and 0.5 mm (rail).
//! Parameters: gauge 1435 mm, flange-back distance 1360 mm, r0 460 mm.

use wheelrail_geometry::{contact_table, ContactSolver, SearchOptions, Side, TableOptions, Track, Wheelset};
use wheelrail_profile::{parse_profile, Profile};

fn load(file: &str, smoothing: f64) -> Profile {
    let path = format!("{}/../../data/profiles/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    Profile::from_points(parse_profile(&text, file, None).unwrap(), smoothing).unwrap()
}

#[test]
fn jumps_mirror_each_other_through_a_fold() {
    let wheelset = Wheelset {
        flange_back_distance: 1.360,
        nominal_radius: 0.460,
        ..Wheelset::symmetric(load("avg_wheel.whl", 1e-3))
    };
    let track = Track {
        gauge: 1.435,
        ..Track::symmetric(load("uic60_true.prr", 5e-4), (1.0f64 / 40.0).atan())
    };
    let solver = ContactSolver::new(&wheelset, &track, SearchOptions::default()).unwrap();
    let table = contact_table(&solver, &TableOptions::default()).unwrap();
    let left: Vec<_> = table
        .jumps
        .iter()
        .filter(|j| j.shift > 0.0 && j.side == Side::Left)
        .collect();
    let right: Vec<_> = table
        .jumps
        .iter()
        .filter(|j| j.shift < 0.0 && j.side == Side::Right)
        .collect();
    assert!(!left.is_empty(), "this pair has contact jumps");
    assert_eq!(left.len(), right.len(), "{:?}", table.jumps);
    for (l, r) in left.iter().zip(right.iter().rev()) {
        // refined to TableOptions::jump_resolution (1 µm): allow two of them
        assert!((l.shift + r.shift).abs() < 2e-6, "left {} right {}", l.shift, r.shift);
        assert!((l.to_delta - r.from_delta).abs() < 1e-3 && (l.from_delta - r.to_delta).abs() < 1e-3);
        assert_eq!(l.flange, r.flange);
    }
    let (xl, xr) = (table.x_f_left.unwrap(), table.x_f_right.unwrap());
    assert!((xl - xr).abs() < 2e-6, "x_f left {xl} right {xr}");
}
