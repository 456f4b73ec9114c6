//! # hard_cases_full_tables
//!
//! Source: review of the contact search (three real layouts that aborted a
//! whole table with `NotConverged` at lift mismatches of 3–8e-11 m).
//! Goal: each gives a full ±12 mm table (241 rows, no error), and the
//! mirror-symmetric pairs give mirrored `x_f`.
//! Cause (docs/geometry.md, "Convergence"): near-conformal contact on a wavy
//! gap, where Newton from the scan sample reached a neighbouring stationary
//! point, the scan and the roll iteration kept different points of the same
//! basin and alternated between them.
//! Parameters: gauge 1435 mm, flange-back distance 1360 mm, r0 460 mm.

use wheelrail_geometry::{contact_table, ContactSolver, SearchOptions, TableOptions, Track, Wheelset};
use wheelrail_profile::{builtin, parse_profile, Profile};

fn load(file: &str, smoothing: f64) -> Profile {
    let path = format!("{}/../../data/profiles/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    Profile::from_points(parse_profile(&text, file, None).unwrap(), smoothing).unwrap()
}

fn full_table(wheel: Profile, rail: Profile, inclination: f64) {
    let wheelset = Wheelset {
        flange_back_distance: 1.360,
        nominal_radius: 0.460,
        ..Wheelset::symmetric(wheel)
    };
    let track = Track {
        gauge: 1.435,
        ..Track::symmetric(rail, inclination)
    };
    let solver = ContactSolver::new(&wheelset, &track, SearchOptions::default()).unwrap();
    let table = contact_table(&solver, &TableOptions::default()).unwrap();
    assert_eq!(table.rows.len(), 241);
    // Symmetric pair: mirror symmetry of x_f (two bisection resolutions).
    let (l, r) = (table.x_f_left.unwrap(), table.x_f_right.unwrap());
    assert!((l - r).abs() < 2e-6, "x_f {l} {r}");
}

/// Built-in UIC60 (canted 1:40 in the file) canted 1:40 again: 1:20.
#[test]
fn uic60_canted_twice_is_1_in_20() {
    let wheel = Profile::from_points(builtin("S1002").unwrap(), 0.0).unwrap();
    let rail = Profile::from_points(builtin("UIC60").unwrap(), 0.0).unwrap();
    full_table(wheel, rail, (1.0f64 / 40.0).atan());
}

/// S1002 on the measured MiniProf rail `avg_HR.BAN` (rail smoothing 0.5 mm).
#[test]
fn s1002_on_measured_avg_hr() {
    let wheel = Profile::from_points(builtin("S1002").unwrap(), 0.0).unwrap();
    full_table(wheel, load("avg_HR.BAN", 0.5e-3), 0.0);
}

/// The averaged measured wheel on the measured rail (both smoothed 0.5 mm).
#[test]
fn avg_wheel_on_measured_avg_hr() {
    full_table(load("avg_wheel.whl", 0.5e-3), load("avg_HR.BAN", 0.5e-3), 0.0);
}
