//! Bad profile files, built as strings: each must fail with an error that
//! names the file and the offending line (counted by hand in the strings).

use wheelrail_profile::synthetic::knife_edge;
use wheelrail_profile::{expect_kind, parse_profile, Profile, ProfileError, ProfileKind};

/// A shared profile file's text.
fn data_file(file: &str) -> String {
    let path = format!("{}/../../data/profiles/{file}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(path).unwrap()
}

/// The first `n` lines of `text`, each with its newline (like `head -n`).
fn head(text: &str, n: usize) -> String {
    text.split_inclusive('\n').take(n).collect()
}

fn simpack(kind: u8, points: &str) -> String {
    // Header lines 1–9, `point.begin` on line 9, points from line 10.
    format!(
        "header.begin\n  version = 1\n  type = {kind}\nheader.end\nspline.begin\n  units.len.f = 1000.\n  mirror.y = 0\n  ! comment line\n  point.begin\n{points}  point.end\nspline.end\n"
    )
}

fn build(text: &str, name: &str) -> Result<Profile, ProfileError> {
    Profile::from_points(parse_profile(text, name, None)?, 0.0)
}

#[test]
fn unreadable_number_names_file_and_line() {
    let text = simpack(0, "-10 -1\n-5 -0.25\n0 0\n5 -0.2x5\n10 -1\n");
    let err = build(&text, "bad_number.prr").unwrap_err();
    assert!(
        matches!(&err, ProfileError::Parse { name, line: 13, .. } if name == "bad_number.prr"),
        "{err:?}"
    );
    let msg = err.to_string();
    assert!(
        msg.contains("bad_number.prr") && msg.contains("line 13") && msg.contains("-0.2x5"),
        "{msg}"
    );

    // CSV: header line, then a bad token on line 4.
    let err = build("s,z\n-10,0\n-5,0\n-0,abc\n5,0\n", "bad.csv").unwrap_err();
    assert!(
        matches!(&err, ProfileError::Parse { name, line: 4, .. } if name == "bad.csv"),
        "{err:?}"
    );

    // MiniProf wheel: bad number on line 4 (after the (Sd/Sh/qR) line).
    let whl = "MINIPROF 101 148 1994 3 24\n32.58 37.11 14.71  (Sd/Sh/qR)\n\n1.0 x2.0 0.000\n";
    let err = build(whl, "bad.whl").unwrap_err();
    assert!(
        matches!(&err, ProfileError::Parse { name, line: 4, .. } if name == "bad.whl"),
        "{err:?}"
    );

    // MiniProf rail: XYPoints disagrees with the data (declared on line 1).
    let ban = "XYPoints=5\nColumnDef=X,Y,A,C\n\n0 0 0 0\n1 0 0 0\n2 0 0 0\n3 0 0 0\n";
    let err = build(ban, "bad.ban").unwrap_err();
    assert!(
        matches!(&err, ProfileError::Parse { name, line: 1, .. } if name == "bad.ban"),
        "{err:?}"
    );
}

#[test]
fn too_few_points() {
    // Four lines but one exact duplicate: three distinct points.
    let text = simpack(0, "-10 -1\n0 0\n0 0\n10 -1\n");
    let err = build(&text, "few.prr").unwrap_err();
    assert_eq!(
        err,
        ProfileError::TooFewPoints {
            name: "few.prr".into(),
            line: 13,
            count: 3
        }
    );
    assert!(err.to_string().contains("few.prr, line 13"));
}

/// A number that is not finite (`NaN`, `inf`, or beyond double precision)
/// is refused by the reader at its line, naming it; a finite one that a
/// SIMPACK header value makes overflow (a tiny `units.len.f`) is refused at
/// its point's line.
#[test]
fn nan_coordinate() {
    let err = build("# kind = rail\n-10 0\n-5 0\n0 NaN\n5 0\n10 0\n", "nan.csv").unwrap_err();
    assert_eq!(
        err.to_string(),
        "nan.csv, line 4: 'NaN' is not a finite number (infinite, not a number, or beyond ±1.8e308)"
    );
    let err = build("-10 0\n-5 0\n0 inf\n5 0\n10 0\n", "inf.txt").unwrap_err();
    assert!(matches!(err, ProfileError::Parse { line: 3, .. }), "{err:?}");
    let err = build("-10 0\n-5 0\n0 1e999\n5 0\n10 0\n", "big.csv").unwrap_err();
    assert!(
        err.to_string()
            .starts_with("big.csv, line 3: '1e999' is not a finite number"),
        "{err}"
    );
    // SIMPACK: a header value that is not finite, and a point that overflows
    let text = simpack(0, "  -10 0\n  -5 0\n  0 0\n  5 0\n  10 0\n").replace("mirror.y = 0", "rotate = nan");
    let err = build(&text, "r.prr").unwrap_err();
    assert_eq!(
        err.to_string(),
        "r.prr, line 7: value of 'rotate' is not a finite number: 'nan'"
    );
    let text = simpack(0, "  -10 0\n  -5 1e300\n  0 0\n  5 0\n  10 0\n").replace("1000.", "1e-10");
    let err = build(&text, "o.prr").unwrap_err();
    assert_eq!(
        err,
        ProfileError::NotFinite {
            name: "o.prr".into(),
            line: 11
        }
    );
}

#[test]
fn profile_that_folds_back() {
    // Runs to s = 10 mm, then back to −5 mm 2 mm lower (line 6 turns by 180°).
    let text = "# kind = rail\n-10 0\n-5 0\n0 0\n5 0\n10 0\n0 -2\n-5 -2\n";
    let err = build(text, "fold.csv").unwrap_err();
    assert!(
        matches!(&err, ProfileError::FoldsBack { name, line: 6, .. } if name == "fold.csv"),
        "{err:?}"
    );
    assert!(err.to_string().contains("fold.csv, line 6"));
}

#[test]
fn profile_that_crosses_itself() {
    // A loop: (0,0) → (10,0) → (12,6) → (6,6) → (5,-4) → (20,-4): the segment
    // from line 4 crosses the one from line 1; no turn is sharper than 110°.
    let text = "0 0\n10 0\n12 6\n6 6\n5 -4\n20 -4\n";
    let err = build(text, "loop.txt").unwrap_err();
    assert!(
        matches!(
            &err,
            ProfileError::CrossesItself {
                line: 4,
                other_line: 1,
                ..
            }
        ),
        "{err:?}"
    );
}

#[test]
fn small_measurement_glitch_is_accepted() {
    // A 0.01 mm step back on a horizontal line (like avg_HR.BAN line 136).
    let text = "-10 0\n-5 0\n0 0\n-0.01 0\n5 0\n10 0\n";
    assert!(build(text, "glitch.txt").is_ok());
}

#[test]
fn wrong_kind() {
    let text = simpack(1, "-10 1\n-5 0.25\n0 0\n5 0.25\n10 1\n");
    let points = parse_profile(&text, "wheel.prw", None).unwrap();
    assert_eq!(points.kind, Some(ProfileKind::Wheel));
    let err = expect_kind(&points, ProfileKind::Rail).unwrap_err();
    assert_eq!(
        err,
        ProfileError::WrongKind {
            name: "wheel.prw".into(),
            expected: ProfileKind::Rail,
            found: ProfileKind::Wheel
        }
    );
    assert!(err.to_string().contains("wheel.prw"));
    assert!(expect_kind(&points, ProfileKind::Wheel).is_ok());
}

/// `head -n 200` of the MBench SIMPACK files stops inside the point block
/// (point.begin is on line 39, point.end on line 443 / 538 of the files).
#[test]
fn truncated_simpack_wheel_and_rail() {
    for file in ["MBench_S1002_v3.prw", "MBench_UIC60_v3.prr"] {
        let text = head(&data_file(file), 200);
        let err = parse_profile(&text, file, None).unwrap_err();
        assert!(
            matches!(&err, ProfileError::Parse { name, line: 200, .. } if name == file),
            "{err:?}"
        );
        let msg = err.to_string();
        assert!(
            msg.contains("file ends at line 200 inside the point block")
                && msg.contains("line 39")
                && msg.contains("no point.end")
                && msg.contains("truncated?"),
            "{msg}"
        );
    }
    // Cut after point.end (line 443) but before spline.end (line 444).
    let text = head(&data_file("MBench_S1002_v3.prw"), 443);
    let msg = parse_profile(&text, "cut.prw", None).unwrap_err().to_string();
    assert!(
        msg.contains("cut.prw, line 443") && msg.contains("inside the spline block") && msg.contains("no spline.end"),
        "{msg}"
    );
    // The whole file still loads.
    assert!(parse_profile(&data_file("MBench_S1002_v3.prw"), "MBench_S1002_v3.prw", None).is_ok());
}

/// A file cut in the middle of a number: at every character of a point line
/// (line 301 of MBench_S1002_v3.prw, `-7.6079030E+00<tab>-1.7747616E-01`) the
/// cut is reported as a truncation at that line, never as a fold or a bad number.
#[test]
fn simpack_cut_mid_number() {
    let full = data_file("MBench_S1002_v3.prw");
    let text = head(&full, 300);
    let line301 = full.lines().nth(300).unwrap();
    for cut in 1..line301.len() {
        let cut_text = format!("{text}{}", &line301[..cut]);
        let err = parse_profile(&cut_text, "cut.prw", None).unwrap_err();
        let msg = err.to_string();
        assert!(
            matches!(&err, ProfileError::Parse { line: 301, .. }) && msg.contains("truncated?"),
            "cut after {cut} characters: {msg}"
        );
    }
}

/// avg_HR.BAN declares `XYPoints=147` on line 7; its first 150 lines hold
/// 98 points (the points start on line 53: `sed -n 53,150p | wc -l`).
#[test]
fn ban_with_fewer_points_than_declared() {
    let full = data_file("avg_HR.BAN");
    assert_eq!(full.lines().nth(6), Some("XYPoints=147"));
    let text = head(&full, 150);
    let err = parse_profile(&text, "avg_HR.BAN", None).unwrap_err();
    assert!(
        matches!(&err, ProfileError::Parse { name, line: 7, .. } if name == "avg_HR.BAN"),
        "{err:?}"
    );
    let msg = err.to_string();
    assert!(
        msg.contains("avg_HR.BAN, line 7")
            && msg.contains("XYPoints=147 but the file holds 98 points")
            && msg.contains("truncated?"),
        "{msg}"
    );
}

/// TooFewPoints names the line where the data end (the last point, or the
/// last line of a file without points).
#[test]
fn too_few_points_names_the_line() {
    let err = build("# kind = rail\n-10 0\n0 1\n10 0\n", "three.csv").unwrap_err();
    assert_eq!(
        err,
        ProfileError::TooFewPoints {
            name: "three.csv".into(),
            line: 4,
            count: 3
        }
    );
    assert!(err.to_string().starts_with("three.csv, line 4: only 3 distinct"));
    let err = build("", "empty.csv").unwrap_err();
    assert_eq!(
        err,
        ProfileError::TooFewPoints {
            name: "empty.csv".into(),
            line: 1,
            count: 0
        }
    );
    let err = build("s z\n# nothing measured\n\n", "blank.txt").unwrap_err();
    assert!(
        matches!(err, ProfileError::TooFewPoints { line: 3, count: 0, .. }),
        "{err:?}"
    );
}

/// A profile in metres read as millimetres (0.08 mm wide), a profile in
/// millimetres read as metres (130 m wide), a vertical and a tall CSV: each
/// is rejected with a hint at the units. Narrow synthetic profiles are not
/// affected (the check is made on files only).
#[test]
fn implausible_sizes() {
    // Crown of width 80 mm given in metres, no units directive.
    let metres = "-0.04 -0.0008\n-0.02 -0.0002\n0 0\n0.02 -0.0002\n0.04 -0.0008\n";
    let err = parse_profile(metres, "metres.csv", None).unwrap_err();
    assert!(
        matches!(&err, ProfileError::ImplausibleSize { name, first_line: 1, last_line: 5, width, .. }
            if name == "metres.csv" && (width - 0.08e-3).abs() < 1e-12),
        "{err:?}"
    );
    let msg = err.to_string();
    assert!(
        msg.contains("metres.csv, lines 1-5") && msg.contains("0.080 mm wide") && msg.contains("# units = m"),
        "{msg}"
    );
    assert!(parse_profile(&format!("# units = m\n{metres}"), "metres.csv", None).is_ok());

    // SIMPACK millimetres read as metres: S1002 with units.len.f = 1.
    let text = data_file("MBench_S1002_v3.prw").replace("+1.000000000000000e+03", "+1.0");
    let err = parse_profile(&text, "S1002.prw", None).unwrap_err();
    assert!(matches!(err, ProfileError::ImplausibleSize { .. }), "{err:?}");
    assert!(err.to_string().contains("units.len.f"), "{err}");

    // Purely vertical, and 10 mm wide but 30 mm high (> 2 × the width).
    let err = parse_profile("0 0\n0 -5\n0 -10\n0 -15\n0 -20\n", "vertical.csv", None).unwrap_err();
    assert!(
        matches!(err, ProfileError::ImplausibleSize { width, .. } if width == 0.0),
        "{err:?}"
    );
    let tall = "-5 0\n-5 -10\n-5 -20\n-5 -30\n5 -30\n5 -20\n";
    assert!(matches!(
        parse_profile(tall, "tall.txt", None),
        Err(ProfileError::ImplausibleSize { .. })
    ));

    // A 1.9 mm wide knife edge is a legitimate synthetic profile.
    assert!(Profile::from_points(knife_edge(1e-3), 0.0).is_ok());
}

/// The MiniProf wheel declares its kind by its format, the CSV by `# kind`.
#[test]
fn wrong_kind_miniprof_and_csv() {
    let whl = parse_profile(&data_file("avg_wheel.whl"), "avg_wheel.whl", None).unwrap();
    let err = expect_kind(&whl, ProfileKind::Rail).unwrap_err();
    assert_eq!(
        err,
        ProfileError::WrongKind {
            name: "avg_wheel.whl".into(),
            expected: ProfileKind::Rail,
            found: ProfileKind::Wheel
        }
    );
    assert!(err.to_string().starts_with("avg_wheel.whl: expected a rail profile"));

    let ban = parse_profile(&data_file("avg_HR.BAN"), "avg_HR.BAN", None).unwrap();
    assert!(matches!(
        expect_kind(&ban, ProfileKind::Wheel),
        Err(ProfileError::WrongKind {
            found: ProfileKind::Rail,
            ..
        })
    ));

    let csv = parse_profile("# kind = wheel\n-10 1\n-5 0.25\n0 0\n5 0.25\n10 1\n", "wheel.csv", None).unwrap();
    let err = expect_kind(&csv, ProfileKind::Rail).unwrap_err();
    assert_eq!(
        err,
        ProfileError::WrongKind {
            name: "wheel.csv".into(),
            expected: ProfileKind::Rail,
            found: ProfileKind::Wheel
        }
    );
    assert!(err.to_string().contains("wheel.csv"));
    assert!(expect_kind(&csv, ProfileKind::Wheel).is_ok());
}

/// A smoothing length given in the wrong unit (1 for 1 mm) is rejected with
/// both numbers; the limit is 10 % of the chord length of the points.
#[test]
fn smoothing_too_large_for_the_profile() {
    let points = parse_profile(&data_file("MBench_S1002_v3.prw"), "MBench_S1002_v3.prw", None).unwrap();
    let chord: f64 = (1..points.len())
        .map(|i| (points.s[i] - points.s[i - 1]).hypot(points.z[i] - points.z[i - 1]))
        .sum();
    let err = Profile::from_points(points.clone(), 1.0).unwrap_err();
    match &err {
        ProfileError::InvalidSmoothing {
            name,
            value,
            max,
            length,
        } => {
            assert_eq!(name, "MBench_S1002_v3.prw");
            assert_eq!(*value, 1.0);
            assert!((length - chord).abs() < 1e-12, "{length} vs {chord}");
            assert!((max - 0.1 * chord).abs() < 1e-12);
        }
        _ => panic!("{err:?}"),
    }
    let msg = err.to_string();
    assert!(
        msg.contains("got 1 m") && msg.contains("smoothing is a length in metres"),
        "{msg}"
    );
    assert!(Profile::from_points(points.clone(), 1e-3).is_ok());
    assert!(Profile::from_points(points.clone(), 0.1 * chord).is_ok());
    assert!(Profile::from_points(points, 0.1001 * chord).is_err());
}
