//! Files as Windows tools write them (byte-order mark, CRLF, tabs, decimal
//! commas), near-duplicate points and a profile listed twice. Expectations
//! come from the shared files themselves (the same file without the change)
//! or from strings whose lines are counted by hand.

use wheelrail_profile::{builtin, parse_profile, Profile, ProfileError, ProfileKind, ProfilePoints};

fn data_file(file: &str) -> String {
    let path = format!("{}/../../data/profiles/{file}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(path).unwrap()
}

fn same_points(a: &ProfilePoints, b: &ProfilePoints, what: &str) {
    assert_eq!(a.s, b.s, "{what}");
    assert_eq!(a.z, b.z, "{what}");
    assert_eq!(a.lines, b.lines, "{what}");
    assert_eq!(a.kind, b.kind, "{what}");
}

const CSV: &str = "# kind = rail\n-10 -0.5\n-5 -0.125\n0 0\n5 -0.125\n10 -0.5\n";

/// Every format with a UTF-8 byte-order mark, with CRLF line ends, and with
/// both reads as the file without them (by extension and by contents).
#[test]
fn bom_and_crlf_in_every_format() {
    let files = [
        ("MBench_S1002_v3.prw", data_file("MBench_S1002_v3.prw")),
        ("MBench_UIC60_v3.prr", data_file("MBench_UIC60_v3.prr")),
        ("avg_wheel.whl", data_file("avg_wheel.whl")),
        ("Car7216_0001r.whl", data_file("Car7216_0001r.whl")),
        ("avg_HR.BAN", data_file("avg_HR.BAN")),
        ("crown.csv", CSV.to_string()),
    ];
    for (file, text) in &files {
        let plain = parse_profile(text, file, None).unwrap();
        let crlf = text.replace('\n', "\r\n");
        for (what, variant) in [
            ("BOM", format!("\u{feff}{text}")),
            ("CRLF", crlf.clone()),
            ("BOM + CRLF", format!("\u{feff}{crlf}")),
            ("CR only", text.replace('\n', "\r")),
        ] {
            let got = parse_profile(&variant, file, None).unwrap_or_else(|e| panic!("{file} {what}: {e}"));
            same_points(&got, &plain, &format!("{file} {what}"));
            // Without an extension the contents decide (the CSV is the fallback).
            let got = parse_profile(&variant, "noext", None).unwrap_or_else(|e| panic!("{file} {what}: {e}"));
            assert_eq!(got.s, plain.s, "{file} {what}, by contents");
            assert!(Profile::from_points(got, 0.0).is_ok(), "{file} {what}");
        }
    }
}

/// A CSV whose first line is a point: with a BOM the point is not taken for
/// a header line (it was silently dropped); all 5 points, lines 1–5.
#[test]
fn csv_bom_with_data_on_line_1_keeps_every_point() {
    let text = "\u{feff}-10 -0.5\n-5 -0.125\n0 0\n5 -0.125\n10 -0.5\n";
    let p = parse_profile(text, "bom.csv", None).unwrap();
    assert_eq!(p.lines, vec![1, 2, 3, 4, 5]);
    assert_eq!(p.s[0], -0.010);
    assert_eq!(p.z[0], -0.0005);
}

/// Tabs separate numbers and surround directives like spaces do.
#[test]
fn tabs_everywhere() {
    let tabs = "#\tkind\t=\trail\n-10\t-0.5\n\t-5\t-0.125\t\n0\t0\n5\t-0.125\n10\t-0.5\n";
    same_points(
        &parse_profile(tabs, "t.csv", None).unwrap(),
        &parse_profile(CSV, "t.csv", None).unwrap(),
        "tabs",
    );
    let whl = data_file("avg_wheel.whl");
    same_points(
        &parse_profile(&whl.replace(' ', "\t"), "a.whl", None).unwrap(),
        &parse_profile(&whl, "a.whl", None).unwrap(),
        "whl with tabs",
    );
    let ban = data_file("avg_HR.BAN");
    same_points(
        &parse_profile(&ban.replace(' ', "\t"), "a.ban", None).unwrap(),
        &parse_profile(&ban, "a.ban", None).unwrap(),
        "ban with tabs",
    );
}

/// Decimal commas: `;`-separated files are read with them (what spreadsheets
/// in decimal-comma locales write); whitespace-separated ones are an error at
/// the line; comma-separated ones (`12,5,3,25`, ambiguous) get a hint.
#[test]
fn decimal_commas() {
    let semi = "# kind = rail\n-10;-0,5\n-5;-0,125\n0;0\n5 ; -0,125\n10;-0,5;\n";
    same_points(
        &parse_profile(semi, "semi.csv", None).unwrap(),
        &parse_profile(CSV, "semi.csv", None).unwrap(),
        "semicolons",
    );
    // Whitespace-separated decimal commas, first on line 3 (line 2 has none).
    let spaced = "# kind = rail\n-10 0\n-5 -0,125\n0 0\n5 -0,125\n10 -0,5\n";
    let err = parse_profile(spaced, "spaced.csv", None).unwrap_err();
    assert!(matches!(err, ProfileError::Parse { line: 3, .. }), "{err:?}");
    // A comma after a number (`-10, 0`) is a separator.
    assert!(parse_profile("-10, 0\n-5, 0\n0, 0\n5, 0\n", "c.csv", None).is_ok());
    let spaced = "s z\n-10,0 -0,5\n-5,0 -0,125\n0 0\n5,0 -0,125\n10,0 -0,5\n";
    let err = parse_profile(spaced, "spaced.csv", None).unwrap_err();
    assert!(matches!(err, ProfileError::Parse { line: 2, .. }), "{err:?}");
    let msg = err.to_string();
    assert!(
        msg.starts_with("spaced.csv, line 2: decimal commas are not supported: use '.'"),
        "{msg}"
    );
    // MiniProf wheel and rail, SIMPACK: the first point line.
    let whl = data_file("avg_wheel.whl"); // points from line 9: "1.55 15.34 0.000"
    let msg = parse_profile(&whl.replace('.', ","), "avg_wheel.whl", None)
        .unwrap_err()
        .to_string();
    assert!(
        msg.starts_with("avg_wheel.whl, line 9: decimal commas are not supported"),
        "{msg}"
    );
    let ban = data_file("avg_HR.BAN"); // points from line 53: "-11.7300 -1.5200 0.0933 ..."
    let ban_commas: String = ban
        .split_inclusive('\n')
        .enumerate()
        .map(|(i, l)| if i >= 52 { l.replace('.', ",") } else { l.to_string() })
        .collect();
    let msg = parse_profile(&ban_commas, "avg_HR.BAN", None).unwrap_err().to_string();
    assert!(
        msg.starts_with("avg_HR.BAN, line 53: decimal commas are not supported"),
        "{msg}"
    );
    let prr = "header.begin\n type = 0\nheader.end\nspline.begin\n units.len.f = 1000.\n point.begin\n-10 1\n-5 0,25\n0 0\n5 0,25\n10 1\n point.end\nspline.end\n";
    let msg = parse_profile(prr, "c.prr", None).unwrap_err().to_string();
    assert!(msg.starts_with("c.prr, line 8: decimal commas"), "{msg}");
    // The last point line in decimal commas is not a truncation.
    let prr = prr.replace("10 1\n point.end\nspline.end\n", "10,0 1,0");
    let msg = parse_profile(&prr, "c.prr", None).unwrap_err().to_string();
    assert!(msg.starts_with("c.prr, line 8: decimal commas"), "{msg}");
    // Comma-separated with decimal commas is ambiguous (`-10,250,-1,500` are
    // also the four numbers -10 250 -1 500, s = -10 and z = 250): only when
    // that makes an implausible size does the hint mention decimal commas.
    let csv = "-10,250,-1,500\n-5,500,-0,125\n0,000,0,000\n5,500,-0,125\n10,250,-1,500\n";
    let err = parse_profile(csv, "c.csv", None).unwrap_err();
    assert!(matches!(err, ProfileError::ImplausibleSize { .. }), "{err:?}");
    assert!(err.to_string().contains("decimal commas"), "{err}");
}

/// UIC60 with every point followed by a copy 1 nm (1e-6 mm in the file)
/// further in y: the copies are merged (the first is kept), the spline is
/// the original file's, and it passes within 1 µm of every point of the file.
#[test]
fn near_duplicate_points_are_merged() {
    let file = data_file("MBench_UIC60_v3.prr");
    let mut doubled = String::new();
    let mut in_points = false;
    for line in file.split_inclusive('\n') {
        doubled.push_str(line);
        let t = line.trim();
        if t == "point.begin" || t == "point.end" {
            in_points = t == "point.begin";
            continue;
        }
        if in_points && !t.starts_with('!') {
            let v: Vec<f64> = t.split_whitespace().map(|x| x.parse().unwrap()).collect();
            doubled.push_str(&format!("{:.9e}\t{:.9e}\n", v[0] + 1e-6, v[1]));
        }
    }
    let orig_points = parse_profile(&file, "uic60.prr", None).unwrap();
    let dup_points = parse_profile(&doubled, "uic60.prr", None).unwrap();
    assert_eq!(dup_points.len(), 2 * orig_points.len());
    let orig = Profile::from_points(orig_points.clone(), 0.0).unwrap();
    let dup = Profile::from_points(dup_points, 0.0).unwrap();
    assert_eq!(dup.points().s, orig.points().s);
    assert_eq!(dup.points().z, orig.points().z);
    assert!((dup.length() - orig.length()).abs() < 1e-12);
    let samples = dup.sample(0.01e-3);
    for (a, b) in samples.iter().zip(orig.sample(0.01e-3)) {
        assert!((a.s - b.s).abs() < 1e-12 && (a.z - b.z).abs() < 1e-12, "t = {}", a.t);
        assert!(
            (a.curvature - b.curvature).abs() < 1e-9 * (1.0 + b.curvature.abs()),
            "t = {}",
            a.t
        );
    }
    // Second method: every point of the file (merged ones too) is within 1 µm
    // of the curve (distance to the polyline of the samples 0.01 mm apart,
    // whose chords stray less than 2 nm from the curve).
    let seg_dist = |ps: f64, pz: f64| {
        samples
            .windows(2)
            .map(|w| {
                let (dx, dz) = (w[1].s - w[0].s, w[1].z - w[0].z);
                let f = (((ps - w[0].s) * dx + (pz - w[0].z) * dz) / (dx * dx + dz * dz)).clamp(0.0, 1.0);
                (ps - w[0].s - f * dx).hypot(pz - w[0].z - f * dz)
            })
            .fold(f64::INFINITY, f64::min)
    };
    for k in 0..orig_points.len() {
        let d = seg_dist(orig_points.s[k], orig_points.z[k]);
        assert!(d < 1.0e-6 + 2e-9, "line {}: {d}", orig_points.lines[k]);
    }
    // The file itself has 11 points within 1 µm of the previous kept one
    // (at its ends: y = -43.704898, -43.704896, ... mm, 19–110 nm apart).
    assert_eq!(orig.points().len(), 495 - 11);
}

/// Points 1 µm and more apart are all kept; closer ones count as one for
/// the 4-point minimum.
#[test]
fn merge_distance_is_one_micrometre() {
    let s = vec![0.0, 1.0e-6, 2.0e-6, 2.5e-6, 0.010, 0.020];
    let p = ProfilePoints::synthetic("fine", None, s, vec![0.0; 6]);
    assert_eq!(
        Profile::from_points(p, 0.0).unwrap().points().s,
        vec![0.0, 1.0e-6, 2.0e-6, 0.010, 0.020]
    );
    let text = "-10 0\n-10.0005 0\n0 0\n0.0009 0\n10 0\n";
    let err = parse_profile(text, "few.txt", None).unwrap_err();
    assert!(
        matches!(err, ProfileError::TooFewPoints { count: 3, line: 5, .. }),
        "{err:?}"
    );
}

/// A file listing its points twice (all of them, then the same again): the
/// second copy lies on the first (collinear overlaps, no proper crossing).
#[test]
fn profile_listed_twice() {
    for file in ["MBench_UIC60_v3.prr", "avg_HR.BAN", "MBench_S1002_v3.prw"] {
        let text = data_file(file);
        let orig = parse_profile(&text, file, None).unwrap();
        // The point lines (all the lines of the points, in file order) repeated.
        let (first, last) = (*orig.lines.iter().min().unwrap(), *orig.lines.iter().max().unwrap());
        let lines: Vec<&str> = text.lines().collect();
        let block = lines[first - 1..last].join("\n");
        let mut twice: Vec<String> = lines[..last].iter().map(|s| s.to_string()).collect();
        twice.push(block);
        twice.extend(lines[last..].iter().map(|s| s.to_string()));
        let mut twice = twice.join("\n");
        twice.push('\n');
        let twice = twice.replace("XYPoints=147", "XYPoints=294");
        let points = parse_profile(&twice, file, None).unwrap();
        assert_eq!(points.len(), 2 * orig.len(), "{file}");
        let err = Profile::from_points(points, 0.0).unwrap_err();
        let offset = last - first + 1;
        match &err {
            // The same point of the two copies (the rails).
            ProfileError::RunsOverItself { line, other_line, .. } => {
                assert_eq!(line.abs_diff(*other_line), offset, "{file}: {err}")
            }
            // S1002 ends on the tread, so the jump back to the flange back
            // turns by 177° at its last point (line 442): a fold.
            ProfileError::FoldsBack { line: 442, .. } if file == "MBench_S1002_v3.prw" => {}
            _ => panic!("{file}: {err:?}"),
        }
        if file == "MBench_UIC60_v3.prr" {
            // Points on lines 43–537, the copy on 538–1032.
            assert!(
                matches!(
                    err,
                    ProfileError::RunsOverItself {
                        line: 538,
                        other_line: 43,
                        ..
                    }
                ),
                "{err:?}"
            );
            let msg = err.to_string();
            assert!(
                msg.starts_with("MBench_UIC60_v3.prr, line 538: profile runs back over itself"),
                "{msg}"
            );
            // The copy in reverse order folds back where it starts.
            let rev: Vec<&str> = lines[first - 1..last].iter().rev().copied().collect();
            let text = format!(
                "{}\n{}\n{}\n",
                lines[..last].join("\n"),
                rev.join("\n"),
                lines[last..].join("\n")
            );
            let err = Profile::from_points(parse_profile(&text, file, None).unwrap(), 0.0).unwrap_err();
            assert!(matches!(err, ProfileError::FoldsBack { .. }), "{err:?}");
        }
    }
}

/// A rail given in a CSV with z positive down and the `# z = down`
/// directive reads as the built-in UIC60 (written out here with z negated).
#[test]
fn csv_rail_with_z_down() {
    let rail = builtin("UIC60").unwrap();
    let mut text = String::from("# kind = rail\n# z = down\ns;z\n");
    for k in 0..rail.len() {
        text.push_str(&format!("{:e};{:e}\n", rail.s[k] * 1e3, -rail.z[k] * 1e3));
    }
    let p = parse_profile(&text, "uic60_down.csv", None).unwrap();
    assert_eq!(p.kind, Some(ProfileKind::Rail));
    assert_eq!(p.len(), rail.len());
    for k in 0..rail.len() {
        assert!(
            (p.s[k] - rail.s[k]).abs() < 1e-15 && (p.z[k] - rail.z[k]).abs() < 1e-15,
            "{k}"
        );
    }
    assert!(p.z.iter().all(|z| *z <= 1e-9), "top of rail at z = 0, the rest below");
    // Without the directive the same numbers are an upside-down rail.
    let flipped = parse_profile(&text.replace("# z = down\n", ""), "flipped.csv", None).unwrap();
    assert!((flipped.z[0] + rail.z[0]).abs() < 1e-15);
}
