//! # input_checks
//!
//! Typed errors instead of silent fallbacks (second review, items 1, 2, 4, 6,
//! 7). Sources: the definitions of the gauge point (EN 13848-1: the most
//! gauge-side point no lower than 14 mm below the top; `docs/geometry.md`),
//! measured independently from the profile points; hand-built profiles
//! whose answer is known by construction (a flat "rail", a ramp, a rail
//! head whose crest is 0.58 mm from the profile's end, a wheel 0.3 m tall);
//! and the definition of the flangeway clearance (`crate::fit`).

use crate::common;

use wheelrail_geometry::{ContactSolver, GeometryError, Misfit, SearchOptions, Side, Track, Wheelset};
use wheelrail_profile::{builtin, Profile, ProfileKind, ProfilePoints};

fn rail(name: &str, s: Vec<f64>, z: Vec<f64>) -> Profile {
    Profile::from_points(ProfilePoints::synthetic(name, Some(ProfileKind::Rail), s, z), 0.0).unwrap()
}

/// UIC60 (benchmark file, already canted) points, filtered.
fn uic60_where(keep: impl Fn(f64, f64) -> bool) -> Profile {
    let p = builtin("UIC60").unwrap();
    let (s, z): (Vec<f64>, Vec<f64>) = p.s.iter().zip(&p.z).filter(|(s, z)| keep(**s, **z)).unzip();
    rail("UIC60 cut", s, z)
}

fn uic60_top() -> (f64, f64) {
    let p = builtin("UIC60").unwrap();
    let i = (0..p.s.len()).max_by(|&a, &b| p.z[a].total_cmp(&p.z[b])).unwrap();
    (p.s[i], p.z[i])
}

fn solve_with_rail(r: Profile, gauge_height: f64) -> Result<ContactSolver, GeometryError> {
    let (ws, _) = common::mbench();
    let mut tr = Track::symmetric(r, 0.0);
    tr.gauge_height = gauge_height;
    ContactSolver::new(&ws, &tr, SearchOptions::default())
}

/// The lowest point of the gauge side (before the highest point) of the
/// points that are kept: how deep the gauge side reaches, by hand.
fn depth_by_hand(keep: impl Fn(f64, f64) -> bool) -> f64 {
    let p = builtin("UIC60").unwrap();
    let pts: Vec<(f64, f64)> =
        p.s.iter()
            .zip(&p.z)
            .map(|(s, z)| (*s, *z))
            .filter(|q| keep(q.0, q.1))
            .collect();
    let i_top = (0..pts.len()).max_by(|&a, &b| pts[a].1.total_cmp(&pts[b].1)).unwrap();
    pts[i_top].1 - pts[..=i_top].iter().map(|q| q.1).fold(f64::INFINITY, f64::min)
}

fn expect_no_gauge_point(result: Result<ContactSolver, GeometryError>, gauge_height: f64, depth: f64, tol: f64) {
    match result {
        Err(e @ GeometryError::NoGaugePoint { .. }) => {
            let msg = e.to_string();
            let GeometryError::NoGaugePoint {
                gauge_height: h,
                depth_reached,
                side,
                ..
            } = e
            else {
                unreachable!()
            };
            assert_eq!((h, side), (gauge_height, Side::Left));
            assert!((depth_reached - depth).abs() < tol, "depth {depth_reached} vs {depth}");
            assert!(
                msg.contains("mm below its top on the gauge side") && msg.contains("track.gauge_height"),
                "{msg}"
            );
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn measured_head_cut_short_has_no_gauge_point() {
    // A measured rail cut to s = −20 … +10 mm around its top: the gauge side
    // reaches only ~5 mm below the top (the old code took s = −20 mm as the
    // gauge point).
    let (s_top, _) = uic60_top();
    let keep = |s: f64, _z: f64| s >= s_top - 0.020 && s <= s_top + 0.010;
    let depth = depth_by_hand(keep);
    assert!(depth < 0.014, "{depth}");
    // Spline vs points: a few µm.
    expect_no_gauge_point(solve_with_rail(uic60_where(keep), 0.014), 0.014, depth, 20e-6);
}

#[test]
fn uic60_head_only_10_mm_deep_has_no_gauge_point() {
    let (_, z_top) = uic60_top();
    let keep = |_s: f64, z: f64| z >= z_top - 0.010;
    let depth = depth_by_hand(keep);
    assert!(depth < 0.010 && depth > 0.009, "{depth}");
    expect_no_gauge_point(solve_with_rail(uic60_where(keep), 0.014), 0.014, depth, 20e-6);
}

#[test]
fn flat_rail_has_no_gauge_point() {
    // 60 mm wide, level: it never goes below its top.
    let s: Vec<f64> = (0..=60).map(|k| -0.030 + k as f64 * 1e-3).collect();
    let z = vec![0.0; s.len()];
    expect_no_gauge_point(solve_with_rail(rail("flat", s, z), 0.014), 0.014, 0.0, 1e-9);
}

#[test]
fn gauge_height_is_validated() {
    // 60 mm: deeper than the 38.5 mm UIC60 file, and than any gauge face.
    for h in [0.060, 0.0, -0.014, f64::NAN] {
        let (_, mut tr) = common::mbench();
        tr.gauge_height = h;
        let (ws, _) = common::mbench();
        match ContactSolver::new(&ws, &tr, SearchOptions::default()) {
            Err(GeometryError::InvalidInput { field, .. }) => assert_eq!(field, "track.gauge_height"),
            other => panic!("{h}: {other:?}"),
        }
    }
    // 30 mm is accepted on UIC60 (38.5 mm deep).
    let (_, mut tr) = common::mbench();
    tr.gauge_height = Track::MAX_GAUGE_HEIGHT;
    let (ws, _) = common::mbench();
    let placed = ContactSolver::new(&ws, &tr, SearchOptions::default())
        .map(|s| s.placement(Side::Left))
        .unwrap();
    // Independent gauge point from the points, 30 mm below the top.
    let p = builtin("UIC60").unwrap();
    let pts: Vec<(f64, f64)> = p.s.iter().zip(&p.z).map(|(s, z)| (*s, *z)).collect();
    let (_, s_gauge) = common::top_and_gauge_point(&pts, 0.030);
    assert!(
        (placed.rail_s_gauge - s_gauge).abs() < 20e-6,
        "{} vs {s_gauge}",
        placed.rail_s_gauge
    );
}

fn expect_misfit(result: Result<ContactSolver, GeometryError>) -> Misfit {
    match result {
        Err(GeometryError::DoesNotFit { problem, .. }) => problem,
        Err(e) => panic!("{e:?}"),
        Ok(solver) => panic!("fits: centred {:?}", solver.solve(0.0).map(|r| r.left)),
    }
}

#[test]
fn upside_down_uic60_does_not_fit() {
    // z → −z: the highest points are the profile's ends (the old code put
    // every contact at the end point y_rail = −43.7 mm).
    let p = builtin("UIC60").unwrap();
    let z: Vec<f64> = p.z.iter().map(|z| -z).collect();
    let flipped = rail("UIC60 upside down", p.s.clone(), z);
    match expect_misfit(solve_with_rail(flipped, 0.014)) {
        Misfit::RailTopAtEnd { side, s_top, .. } => {
            assert_eq!(side, Side::Left);
            let (s_min, s_max) = (p.s[0].min(p.s[p.s.len() - 1]), p.s[0].max(p.s[p.s.len() - 1]));
            assert!((s_top - s_min).abs() < 1e-4 || (s_top - s_max).abs() < 1e-4, "{s_top}");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn ramp_rail_does_not_fit() {
    // A straight ramp from (−40, −20) mm to (+30, 0) mm: its top is its end.
    let s: Vec<f64> = (0..=70).map(|k| -0.040 + k as f64 * 1e-3).collect();
    let z: Vec<f64> = s.iter().map(|s| -0.020 + (s + 0.040) * 0.020 / 0.070).collect();
    match expect_misfit(solve_with_rail(rail("ramp", s, z), 0.014)) {
        Misfit::RailTopAtEnd { s_top, z_top, .. } => {
            assert!((s_top - 0.030).abs() < 1e-6 && z_top.abs() < 1e-6, "{s_top} {z_top}");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn contact_on_the_rail_profile_end_does_not_fit() {
    // A gauge face down to −20 mm at s ≈ −35 mm, a head rising with slope 0.2
    // (steeper than the S1002 tread near the contact, so the centred wheel
    // cannot touch the ramp) tangentially into a crest arc of radius 2 mm
    // (centre (30, 7) mm, top (30, 9) mm) that ends 15° past the top. Every
    // point of that arc, from its start at −atan 0.2 to its end, is less
    // than 2R sin(13.2°) = 0.91 mm from the profile's end, and the wheel
    // must touch the arc.
    let (rc, cs, cz) = (2e-3, 0.030, 0.007);
    let a0 = -(0.2f64.atan());
    let (p0s, p0z) = (cs + rc * a0.sin(), cz + rc * a0.cos());
    let mut s = vec![-0.0360, -0.0358, -0.0355, -0.0352];
    let mut z = vec![-0.020, -0.015, -0.010, -0.006];
    let mut sk = -0.035;
    while sk < p0s - 1e-5 {
        s.push(sk);
        z.push(p0z + 0.2 * (sk - p0s));
        sk += if p0s - sk > 2e-3 { 1e-3 } else { 1e-4 };
    }
    let (a_start, a_end) = (a0.to_degrees(), 15.0);
    let n_arc = 27;
    for k in 0..=n_arc {
        let a = (a_start + (a_end - a_start) * k as f64 / n_arc as f64).to_radians();
        s.push(cs + rc * a.sin());
        z.push(cz + rc * a.cos());
    }
    let arc_s = (p0s, cs + rc * 15f64.to_radians().sin());
    match expect_misfit(solve_with_rail(rail("crest at the end", s, z), 0.014)) {
        Misfit::RailEdgeContactCentred {
            side,
            y_rail,
            z_rail,
            end_distance,
        } => {
            assert_eq!(side, Side::Left);
            assert!(y_rail > arc_s.0 - 1e-5 && y_rail < arc_s.1 + 1e-5, "{y_rail} {z_rail}");
            let end = (arc_s.1, cz + rc * 15f64.to_radians().cos());
            assert!((end_distance - (y_rail - end.0).hypot(z_rail - end.1)).abs() < 1e-6);
            assert!(end_distance < 0.92e-3, "{end_distance}");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn nominal_radius_out_of_range_is_rejected() {
    // 460 (millimetres taken as metres) and 1 mm.
    for r0 in [460.0, 0.001, 0.1, 1.5] {
        let (mut ws, tr) = common::mbench();
        ws.nominal_radius = r0;
        match ContactSolver::new(&ws, &tr, SearchOptions::default()) {
            Err(e @ GeometryError::InvalidInput { .. }) => {
                assert!(e.to_string().contains("wheelset.nominal_radius"), "{e}");
            }
            other => panic!("{r0}: {other:?}"),
        }
    }
    // The bounds themselves are accepted (S1002/UIC60 fits at either).
    for r0 in [Wheelset::MIN_NOMINAL_RADIUS, Wheelset::MAX_NOMINAL_RADIUS] {
        let (mut ws, tr) = common::mbench();
        ws.nominal_radius = r0;
        ContactSolver::new(&ws, &tr, SearchOptions::default()).unwrap();
    }
}

#[test]
fn wheel_surface_near_the_axle_is_rejected() {
    // A wheel whose field side rises 0.30 m above its tape circle: with
    // r0 = 0.46 m the radius there would be 0.16 m < r0/2.
    let s: Vec<f64> = (0..=80).map(|k| -0.050 + k as f64 * 5e-3).collect();
    let z: Vec<f64> = s.iter().map(|&s| (s - 0.050).max(0.0)).collect();
    let wheel = Profile::from_points(ProfilePoints::synthetic("tall", Some(ProfileKind::Wheel), s, z), 0.0).unwrap();
    let (_, tr) = common::mbench();
    let ws = Wheelset::symmetric(wheel);
    match ContactSolver::new(&ws, &tr, SearchOptions::default()) {
        Err(e @ GeometryError::RadiusTooSmall { .. }) => {
            let msg = e.to_string();
            let GeometryError::RadiusTooSmall {
                nominal_radius,
                height_above_tape,
                ..
            } = e
            else {
                unreachable!()
            };
            assert_eq!(nominal_radius, 0.46);
            assert!((height_above_tape - 0.30).abs() < 1e-3, "{height_above_tape}");
            assert!(msg.contains("wheelset.nominal_radius"), "{msg}");
        }
        other => panic!("{other:?}"),
    }
    // With r0 = 0.62 m (> 2 × 0.30 m) that check passes (whatever else fails).
    let mut ws = ws;
    ws.nominal_radius = 0.62;
    assert!(!matches!(
        ContactSolver::new(&ws, &tr, SearchOptions::default()),
        Err(GeometryError::RadiusTooSmall { .. })
    ));
}

#[test]
fn not_converged_message_suggests_smoothing() {
    let e = GeometryError::NotConverged {
        shift: 5.775e-3,
        iterations: 100,
        residual: 3e-9,
        roll: 1e-3,
    };
    let msg = e.to_string();
    assert!(
        // numbers in messages have at most 6 significant digits (wheelrail_core::fmt::Sig): 3e-9, not 0.000000003
        msg.contains("y = 0.005775 m") && msg.contains("3e-9 m") && msg.contains("100 iterations"),
        "{msg}"
    );
    assert!(msg.contains("try a smoothing length (0.1–1 mm)"), "{msg}");
}

#[test]
fn fit_serialises_with_its_definition() {
    let solver = common::mbench_solver();
    let fit = solver.fit();
    let v = serde_json::to_value(fit).unwrap();
    for key in [
        "depth",
        "gauge",
        "flange_back_distance",
        "flange_thickness_left",
        "flange_thickness_right",
        "flange_face_distance",
        "clearance",
    ] {
        assert!(v.get(key).is_some_and(|x| x.is_number()), "{key}: {v}");
    }
    // crate::fit: clearance = G − (B + t_left + t_right).
    let f = |k: &str| v[k].as_f64().unwrap();
    let clearance = f("gauge") - (f("flange_back_distance") + f("flange_thickness_left") + f("flange_thickness_right"));
    assert!((f("clearance") - clearance).abs() < 1e-12);
    assert_eq!(
        (f("gauge"), f("flange_back_distance"), f("depth")),
        (1.435, 1.360, 0.014)
    );
}
