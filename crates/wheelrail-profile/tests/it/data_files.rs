//! Every shared profile file loads, with the kind it declares, the point count
//! and the lateral range read from the file itself (counted with `awk` over
//! the point lines; ranges are the files' extreme lateral coordinates in mm,
//! converted by hand to the canonical frame as documented in docs/profiles.md).

use wheelrail_profile::{parse_profile, Profile, ProfileKind, ProfilePoints};

fn load(file: &str) -> ProfilePoints {
    let path = format!("{}/../../data/profiles/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    parse_profile(&text, file, None).unwrap_or_else(|e| panic!("{e}"))
}

fn range(v: &[f64]) -> (f64, f64) {
    v.iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(*x), b.max(*x)))
}

/// (file, kind, points, s_min \[mm\], s_max \[mm\]) — counts and extremes from the files.
const FILES: &[(&str, ProfileKind, usize, f64, f64)] = &[
    // SIMPACK: y as written (mirror.y = 1 for S1002: s = −y).
    ("MBench_S1002_v3.prw", ProfileKind::Wheel, 399, -69.612628, 60.0),
    ("MBench_UIC60_v3.prr", ProfileKind::Rail, 495, -43.704898, 30.595912),
    ("uic60_true.prr", ProfileKind::Rail, 801, -40.435889, 40.435889),
    ("site_b_hr.prr", ProfileKind::Rail, 493, -36.898592, 36.767956),
    ("circ_r100.prr", ProfileKind::Rail, 1999, -99.9, 99.9),
    ("circ_r100.prw", ProfileKind::Wheel, 1001, -50.0, 50.0),
    ("flat_plane.prr", ProfileKind::Rail, 101, -50.0, 50.0),
    ("flat_plane.prw", ProfileKind::Wheel, 101, -50.0, 50.0),
    // MiniProf wheels: s = x − 70 mm; x from 1.55 to 139.70 and −0.0986 to 131.3251.
    ("avg_wheel.whl", ProfileKind::Wheel, 728, 1.55 - 70.0, 139.70 - 70.0),
    (
        "Car7216_0001r.whl",
        ProfileKind::Wheel,
        645,
        -0.1571 - 70.0,
        131.3551 - 70.0,
    ),
    // MiniProf rail: s = −X; X from −11.73 to 46.59; XYPoints=147.
    ("avg_HR.BAN", ProfileKind::Rail, 147, -46.59, 11.73),
];

#[test]
fn every_shared_file_loads_with_declared_kind_count_and_range() {
    for &(file, kind, count, s_min, s_max) in FILES {
        let p = load(file);
        assert_eq!(p.kind, Some(kind), "{file}");
        assert_eq!(p.len(), count, "{file}");
        assert_eq!(p.lines.len(), count, "{file}");
        let (lo, hi) = range(&p.s);
        assert!((lo * 1e3 - s_min).abs() < 1e-6, "{file}: s_min {} mm", lo * 1e3);
        assert!((hi * 1e3 - s_max).abs() < 1e-6, "{file}: s_max {} mm", hi * 1e3);
        assert!(p.s[0] < p.s[count - 1], "{file}: gauge side first");
        // Every file also builds a profile, interpolated and smoothed.
        for smoothing in [0.0, 0.5e-3] {
            let prof = Profile::from_points(p.clone(), smoothing).unwrap_or_else(|e| panic!("{e}"));
            assert!(prof.length() > hi - lo, "{file}");
        }
    }
}

/// Lowest point of the wheel (flange tip) and its position.
fn lowest(p: &ProfilePoints) -> (f64, f64) {
    let i = (0..p.len()).min_by(|&a, &b| p.z[a].total_cmp(&p.z[b])).unwrap();
    (p.s[i], p.z[i])
}

/// S1002: flange height 28 mm below the tape circle (EN 13715:2006+A1,
/// profile S1002 with flange height Sh = 28 mm; also UIC 510-2), tape circle
/// 70 mm from the flange back. The file's commented first point is y = 70 mm.
#[test]
fn s1002_canonical_placement() {
    let p = load("MBench_S1002_v3.prw");
    let (s_tip, z_tip) = lowest(&p);
    assert!(s_tip < 0.0 && s_tip > -0.070, "flange at negative s: {s_tip}");
    assert!((z_tip + 0.028).abs() < 0.05e-3, "flange height 28 mm: {z_tip}");
    // z(0) = 0 at the tape circle: the raw points straddling y = 0 have |z| < 3 µm.
    let prof = Profile::from_points(p.clone(), 0.0).unwrap();
    let near0 = prof
        .sample(0.05e-3)
        .into_iter()
        .min_by(|a, b| a.s.abs().total_cmp(&b.s.abs()))
        .unwrap();
    assert!(near0.z.abs() < 5e-6, "z at tape circle {}", near0.z);
    // The flange back: first (gauge-side) point at s = −69.61 mm, its commented
    // neighbour in the file is y = 70 mm: the flange back is at s = −70 mm.
    assert!((p.s[0] + 0.069612628).abs() < 1e-12);
    // Tread rises toward the field side (smaller radius): z(+60 mm) = +2.6357 mm.
    assert!((p.z[p.len() - 1] - 2.6356764e-3).abs() < 1e-9);
}

/// MiniProf wheels: origin at the flange back, shifted to the tape circle.
#[test]
fn miniprof_wheels_flange_down_tape_circle_zero() {
    for file in ["avg_wheel.whl", "Car7216_0001r.whl"] {
        let p = load(file);
        let (s_tip, z_tip) = lowest(&p);
        // Both files' flange tips are 27.9–28.0 mm below the tread at x ≈ 13.9–15.9 mm.
        assert!(s_tip > -0.0575 && s_tip < -0.0540, "{file}: {s_tip}");
        assert!(z_tip < -0.0275 && z_tip > -0.0285, "{file}: {z_tip}");
        let prof = Profile::from_points(p, 0.0).unwrap();
        let at0 = prof
            .sample(0.02e-3)
            .into_iter()
            .filter(|x| x.s.abs() < 0.5e-3)
            .min_by(|a, b| a.s.abs().total_cmp(&b.s.abs()))
            .unwrap();
        assert!(at0.z.abs() < 2e-6, "{file}: z(0) = {}", at0.z);
    }
}

/// Least-squares slope ds/dz of the points with z in [z0, z1] and s on one side.
fn flank_slope(p: &ProfilePoints, z0: f64, z1: f64, gauge: bool) -> f64 {
    let sel: Vec<(f64, f64)> = (0..p.len())
        .filter(|&i| p.z[i] >= z0 && p.z[i] <= z1 && (p.s[i] < 0.0) == gauge)
        .map(|i| (p.z[i], p.s[i]))
        .collect();
    let n = sel.len() as f64;
    let mz = sel.iter().map(|x| x.0).sum::<f64>() / n;
    let ms = sel.iter().map(|x| x.1).sum::<f64>() / n;
    let szz: f64 = sel.iter().map(|x| (x.0 - mz).powi(2)).sum();
    let szs: f64 = sel.iter().map(|x| (x.0 - mz) * (x.1 - ms)).sum();
    szs / szz
}

/// UIC60 (60E1) head flanks lean 1:20 from vertical on both sides (EN 13674-1
/// profile drawing); the Manchester benchmark inclines the rail 1:40
/// (SOURCE.md). Canted counter-clockwise by α, the gauge flank leans
/// 1/20 − 1/40 = 1/40 and the field flank 1/20 + 1/40 = 3/40: the file is
/// already canted by 1:40. Top of rail at z = 0 at the origin, field side +s.
#[test]
fn uic60_v3_is_canted_one_in_forty() {
    let p = load("MBench_UIC60_v3.prr");
    // Widening downward: ds/dz < 0 on the field side (s grows as z falls), > 0 on the gauge side.
    let gauge = flank_slope(&p, -0.027, -0.018, true);
    let field = -flank_slope(&p, -0.027, -0.018, false);
    assert!((gauge - 1.0 / 40.0).abs() < 0.003, "gauge flank lean {gauge}");
    assert!((field - 3.0 / 40.0).abs() < 0.005, "field flank lean {field}");
    let cant = (field - gauge) / 2.0;
    assert!((cant - 1.0 / 40.0).abs() < 0.002, "cant {cant}");
    let (_, zmax) = range(&p.z);
    assert!(zmax.abs() < 1e-6);
    // The highest point is at the origin.
    let i = (0..p.len()).max_by(|&a, &b| p.z[a].total_cmp(&p.z[b])).unwrap();
    assert!(p.s[i].abs() < 0.5e-3);
}

/// uic60_true.prr: uncanted, vertical sides at s = ±40.435889 mm (the first
/// 161 and the last 41 points of the file share that lateral coordinate:
/// the two sides are sampled at 0.1 and 0.4 mm, "ds1 = 0.10, ds2 = 0.40"), top at 0.
#[test]
fn uic60_true_vertical_sides() {
    let p = load("uic60_true.prr");
    let n = p.len();
    assert_eq!(p.s[0], -p.s[n - 1]);
    assert_eq!(p.z[0], p.z[n - 1]);
    let left = p.s.iter().filter(|s| **s == p.s[0]).count();
    let right = p.s.iter().filter(|s| **s == p.s[n - 1]).count();
    assert_eq!((left, right), (161, 41));
    let (_, zmax) = range(&p.z);
    assert!(zmax.abs() < 1e-9);
    assert!(Profile::from_points(p, 0.0).is_ok());
}

/// circ_r100.prr / .prw: lateral radius 100 mm (file comments R_ry = 100, R_wy = 100).
///
/// The files give z to 1e-6 mm at 0.1 mm spacing: the rounding alone makes
/// the *interpolated* curvature wrong by up to ~4 % (docs/profiles.md), and circ_r100.prw has a
/// 0.05 µm dip at y = 0 (all other points are 0.05 µm above the exact circle:
/// z(±0.1 mm) = −0.000001 mm instead of −0.000050 mm), so a light smoothing (ℓ = 1 mm, which changes the
/// curvature of a 100 mm circle by < 1e-5) is used.
#[test]
fn circ_r100_curvature() {
    for (file, sign) in [("circ_r100.prr", -1.0), ("circ_r100.prw", 1.0)] {
        let prof = Profile::from_points(load(file), 1e-3).unwrap();
        let len = prof.length();
        let mut checked = 0;
        for smp in prof.sample(0.5e-3) {
            if smp.t < 0.1 * len || smp.t > 0.9 * len {
                continue;
            }
            // Rail crown convex up: turning clockwise as s grows (κ < 0);
            // wheel convex toward the rail: counter-clockwise (κ > 0).
            assert!(
                (smp.curvature * sign - 10.0).abs() < 10.0 * 1e-3,
                "{file}: {}",
                smp.curvature
            );
            checked += 1;
        }
        assert!(checked > 100);
    }
}

/// The shape rule of `ProfilePoints::shape_kind` (a crowned head: a rail; a
/// hanging flange: a wheel) agrees with the kind every shared file
/// declares, so a shared profile saved without its kind would be read
/// right; the flat planes have neither shape.
#[test]
fn the_shape_of_every_shared_file_is_its_declared_kind() {
    for &(file, kind, ..) in FILES {
        let expected = if file.starts_with("flat_plane") {
            None
        } else {
            Some(kind)
        };
        assert_eq!(load(file).shape_kind(), expected, "{file}");
    }
}
