//! # mbench_s1002_uic60_gap_ends
//!
//! Source: the region cut of `gap_surfaces_for_row` (module docs of `gap`):
//! two contact regions of one wheel meet at the wheel arc-length midpoint
//! between their contact points. Goal: each surface says why it ends, the
//! two surfaces at a cut name each other, and their cut ends sit at the
//! same wheel point, the midpoint measured here on the profile's own points
//! (arc length of the S1002 polyline, `data/profiles/MBench_S1002_v3.prw`).
//! Set-up: S1002 on UIC60 (Manchester benchmark), left wheel at 6.25 mm,
//! just before the flange jump: a tread root region (≈ 38°) and a flange
//! region (≈ 70°); default gap options (0.1 mm samples).

use crate::common;

use common::mbench_solver;
use wheelrail_geometry::{gap_surfaces_for_row, GapOptions, Side, SurfaceEnd};
use wheelrail_profile::{builtin, Profile};

#[test]
fn mbench_s1002_uic60_gap_ends() {
    let solver = mbench_solver();
    let options = GapOptions::default();
    let row = solver.solve(6.25e-3).unwrap();
    let surfaces = gap_surfaces_for_row(&solver, &row, Side::Left, &options).unwrap();
    assert_eq!(surfaces.len(), 2);
    // the cut ends name each other
    let cut_end = |k: usize, other: usize| {
        let ends: Vec<usize> = (0..2)
            .filter(|&e| surfaces[k].ends[e] == SurfaceEnd::Cut { region: other })
            .collect();
        assert_eq!(ends.len(), 1, "surface {k}: {:?}", surfaces[k].ends);
        ends[0]
    };
    let (e0, e1) = (cut_end(0, 1), cut_end(1, 0));
    // the other ends are not cuts
    for (k, e) in [(0, e0), (1, e1)] {
        assert!(surfaces[k].ends[1 - e].cut_region().is_none(), "{:?}", surfaces[k].ends);
    }
    let at = |k: usize, e: usize| {
        let s = &surfaces[k];
        if e == 0 {
            s.y_wheel[0]
        } else {
            s.y_wheel[s.y_wheel.len() - 1]
        }
    };
    let (y0, y1) = (at(0, e0), at(1, e1));
    // the midpoint in wheel arc length between the contacts either side of
    // the cut, on the profile's own polyline
    let wheel = Profile::from_points(builtin("S1002").unwrap(), 0.0).unwrap();
    let samples = wheel.sample(1e-5);
    let t_of = |s: f64, z: f64| {
        samples
            .iter()
            .min_by(|a, b| ((a.s - s).powi(2) + (a.z - z).powi(2)).total_cmp(&((b.s - s).powi(2) + (b.z - z).powi(2))))
            .unwrap()
            .t
    };
    let mut contacts: Vec<(f64, f64)> = row.left.iter().map(|c| (t_of(c.y_wheel, c.z_wheel), c.delta)).collect();
    contacts.sort_by(|a, b| a.0.total_cmp(&b.0));
    let split = contacts
        .windows(2)
        .find(|w| (w[0].1 - w[1].1).abs() > options.split_angle)
        .expect("two regions");
    let s_mid = wheel.eval(0.5 * (split[0].0 + split[1].0)).s;
    // one sample (0.1 mm along the plane) is at most ds / cos 60° along the
    // wheel near the cut (local angles within 30° of either plane)
    let ds = 2.0 * options.half_width / (options.samples - 1) as f64;
    let tol = ds / 60f64.to_radians().cos();
    eprintln!(
        "cut ends at wheel s {:.4} / {:.4} mm, arc-length midpoint {:.4} mm",
        y0 * 1e3,
        y1 * 1e3,
        s_mid * 1e3
    );
    assert!((y0 - s_mid).abs() <= tol && (y1 - s_mid).abs() <= tol);
    assert!((y0 - y1).abs() <= 2.0 * tol);
    eprintln!("ends: {:?} / {:?}", surfaces[0].ends, surfaces[1].ends);
}
