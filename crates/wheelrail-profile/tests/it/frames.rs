//! Conversions of the file axes into the canonical profile frame.

use wheelrail_profile::{builtin, builtin_names, parse_profile, Format, ProfileKind};

/// An asymmetric wheel-like polyline in SIMPACK axes (z down): a steep part at
/// y = +20…+30 mm (the "flange") and a gentle slope toward y = −30 mm.
const POINTS: &str = "30 20\n25 25\n20 10\n10 1\n0 0\n-10 -0.5\n-30 -1.5\n";

fn simpack(mirror_y: u8, inversion: u8) -> String {
    format!(
        "header.begin\n type = 1\nheader.end\nspline.begin\n units.len.f = 1000.\n mirror.y = {mirror_y}\n inversion = {inversion}\n point.begin\n{POINTS} point.end\nspline.end\n"
    )
}

#[test]
fn simpack_mirror_y_maps_as_expected() {
    // Without mirroring, s = y / 1000, z = −z / 1000, reordered gauge → field:
    // the "flange" is then on the field side (+s).
    let plain = parse_profile(&simpack(0, 0), "plain.prw", None).unwrap();
    assert_eq!(plain.s.first().copied(), Some(-0.030));
    assert_eq!(plain.z.first().copied(), Some(0.0015));
    assert_eq!(plain.s.last().copied(), Some(0.030));
    assert_eq!(plain.z.last().copied(), Some(-0.020));
    // mirror.y = 1: s = −y / 1000; the flange comes out at negative s, hanging
    // down, and the first point (gauge side) is the file's y = 30 mm point.
    let mirrored = parse_profile(&simpack(1, 0), "mirrored.prw", None).unwrap();
    assert_eq!(mirrored.s, vec![-0.030, -0.025, -0.020, -0.010, 0.0, 0.010, 0.030]);
    assert_eq!(mirrored.z, vec![-0.020, -0.025, -0.010, -0.001, 0.0, 0.0005, 0.0015]);
    assert_eq!(mirrored.lines, vec![9, 10, 11, 12, 13, 14, 15]);
    // inversion only reverses the order, which the reader normalises anyway.
    let inverted = parse_profile(&simpack(1, 1), "inv.prw", None).unwrap();
    assert_eq!(inverted.s, mirrored.s);
    assert_eq!(inverted.lines, mirrored.lines);
    // Mirror symmetry: the mirrored profile is the plain one reflected s → −s.
    for i in 0..plain.len() {
        let j = plain.len() - 1 - i;
        assert_eq!(mirrored.s[i], -plain.s[j]);
        assert_eq!(mirrored.z[i], plain.z[j]);
    }
}

#[test]
fn simpack_shift_and_commented_points() {
    let text = "header.begin\n type = 0\nheader.end\nspline.begin\n units.len.f = 1000.\n shift.z = 2\n point.begin\n! -20 9\n -10 1 1.0\n 0 0 ! top\n 10 1\n 20 4\n point.end\nspline.end\n";
    let p = parse_profile(text, "shift.prr", None).unwrap();
    assert_eq!(p.len(), 4);
    assert_eq!(p.s[0], -0.010);
    // z_file + 2 mm, down → up.
    assert!((p.z[1] + 0.002).abs() < 1e-15);
    assert_eq!(p.lines[0], 9);
}

#[test]
fn csv_directives() {
    let text =
        "# kind = wheel\n# units = m\n# z = down\n# s = gauge\ns;z\n0.02;0.001\n0;0\n-0.02;-0.001\n-0.04;-0.002\n";
    let p = parse_profile(text, "w.dat", None).unwrap();
    assert_eq!(p.kind, Some(ProfileKind::Wheel));
    assert_eq!(p.s, vec![-0.02, 0.0, 0.02, 0.04]);
    assert_eq!(p.z, vec![-0.001, 0.0, 0.001, 0.002]);
    assert_eq!(p.lines, vec![6, 7, 8, 9]);
}

#[test]
fn format_detection() {
    assert_eq!(Format::from_name("a.PRR"), Some(Format::Simpack));
    assert_eq!(Format::from_name("a.prw"), Some(Format::Simpack));
    assert_eq!(Format::from_name("a.whl"), Some(Format::MiniProfWheel));
    assert_eq!(Format::from_name("avg_HR.BAN"), Some(Format::MiniProfRail));
    assert_eq!(Format::from_name("a.ban"), Some(Format::MiniProfRail));
    assert_eq!(Format::from_name("x.csv"), Some(Format::Csv));
    assert_eq!(Format::from_name("x.txt"), Some(Format::Csv));
    assert_eq!(Format::from_name("x"), None);
    assert_eq!(Format::from_contents("#MINIWHEELPROF\n"), Some(Format::MiniProfWheel));
    assert_eq!(
        Format::from_contents(" header.begin\n point.begin\n"),
        Some(Format::Simpack)
    );
    assert_eq!(
        Format::from_contents("XYPoints=3\nColumnDef=X,Y\n"),
        Some(Format::MiniProfRail)
    );
}

#[test]
fn builtins() {
    assert_eq!(builtin_names(), &["S1002", "UIC60"]);
    let w = builtin("s1002").unwrap();
    assert_eq!(w.kind, Some(ProfileKind::Wheel));
    assert!(w.name.contains("S1002"));
    let r = builtin("Uic60").unwrap();
    assert_eq!(r.kind, Some(ProfileKind::Rail));
    assert!(builtin("UIC54").is_none());
    // UIC60: top at z = 0, the 1:40-leaning gauge flank at negative s.
    let zmax = r.z.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    assert!(zmax.abs() < 1e-6);
    assert!(r.s[0] < -0.040 && r.s[r.len() - 1] > 0.030);
}
