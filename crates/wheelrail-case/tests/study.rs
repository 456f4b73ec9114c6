//! The library's studies: the kind of each failure, the warnings kept, and
//! a result against a closed form.

use std::path::Path;
use wheelrail_case::{parse_case, read_case, ErrorKind, Study};

fn case(text: &str) -> wheelrail_case::CaseFile {
    parse_case(text, Path::new("t.toml")).unwrap()
}

#[test]
fn every_study_is_found_by_its_command_name() {
    for s in Study::ALL {
        assert_eq!(Study::from_name(s.name()), Some(s));
        assert_eq!(Study::from_name(&s.name().to_uppercase()), Some(s));
    }
    assert_eq!(Study::from_name("fem"), None);
}

/// Equal curvatures A = B: a circle of radius a = (3 N R / (4 E*))^(1/3),
/// R = 1/(2A), E* = E / (2 (1 − ν²)) for two equal bodies, and
/// p0 = 3 N / (2π a²) (Johnson 1985, eq. 4.22-4.23).
#[test]
fn hertz_of_equal_curvatures_is_the_circular_closed_form() {
    let c = case(
        "[materials]\nwheel = { youngs_modulus = 2.1e11, poisson_ratio = 0.3 }\nrail = { youngs_modulus = 2.1e11, poisson_ratio = 0.3 }\n[hertz]\nnormal_load = 1e5\ncurvature_a = 1.0\ncurvature_b = 1.0\n",
    );
    let out = Study::Hertz.run(&c).unwrap();
    let (n, r, e) = (1e5, 0.5, 2.1e11);
    let e_star = e / (2.0 * (1.0 - 0.3f64 * 0.3));
    let a = (3.0 * n * r / (4.0 * e_star)).cbrt();
    let p0 = 3.0 * n / (2.0 * std::f64::consts::PI * a * a);
    let get = |k: &str| out.json[k].as_f64().unwrap_or_else(|| panic!("{k} in {}", out.json));
    assert!((get("a") / a - 1.0).abs() < 1e-9, "a {} vs {a}", get("a"));
    assert!((get("b") / a - 1.0).abs() < 1e-9, "b {} vs {a}", get("b"));
    assert!((get("p0") / p0 - 1.0).abs() < 1e-9, "p0 {} vs {p0}", get("p0"));
    assert!(out.warnings.is_empty(), "{:?}", out.warnings);
}

#[test]
fn a_file_that_cannot_be_read_or_parsed_is_an_input_error() {
    let e = read_case(Path::new("no/such/case.toml")).unwrap_err();
    assert_eq!(e.kind, ErrorKind::Input);
    assert!(e.message.contains("no/such/case.toml"), "{e}");
    let e = parse_case("[hertz\nnormal_load = 1", Path::new("bad.toml")).unwrap_err();
    assert_eq!(e.kind, ErrorKind::Input);
    assert!(e.message.contains("bad.toml") && e.message.contains("line 1"), "{e}");
    let e = parse_case("[hertz]\nnormal_lod = 1\n", Path::new("typo.toml")).unwrap_err();
    assert_eq!(e.kind, ErrorKind::Input);
    assert!(e.message.contains("normal_lod"), "{e}");
}

#[test]
fn a_case_refused_before_solving_is_invalid_and_names_the_key() {
    let e = Study::Hertz.run(&case("title = \"x\"\n")).unwrap_err();
    assert_eq!(e.kind, ErrorKind::Invalid);
    assert!(e.message.contains("no [hertz] section"), "{e}");
    let e = Study::Hertz
        .run(&case(
            "[hertz]\nnormal_load = \"-3 kN\"\ncurvature_a = 1\ncurvature_b = 1\n",
        ))
        .unwrap_err();
    assert_eq!(e.kind, ErrorKind::Invalid);
    assert!(e.message.contains("t.toml: [hertz] normal_load"), "{e}");
    let e = Study::Curve.run(&case("[hertz]\nnormal_load = 1\n")).unwrap_err();
    assert_eq!(e.kind, ErrorKind::Invalid);
}

/// A load far beyond any wheel's overflows the Hertz solution: it fails in
/// the solve, named by the key it comes from.
#[test]
fn a_failed_solve_is_a_solve_error_naming_the_keys() {
    let e = Study::Hertz
        .run(&case(
            "[hertz]\nnormal_load = 1e300\ncurvature_a = 1\ncurvature_b = 1\n",
        ))
        .unwrap_err();
    assert_eq!(e.kind, ErrorKind::Solve, "{e}");
    assert!(e.message.contains("t.toml: [hertz] normal_load"), "{e}");
}

/// The warnings of a run are kept in the outcome, once each, in the order
/// they were emitted: an unusual modulus (at validation) and an implausible
/// pressure (after the solve).
#[test]
fn warnings_are_kept_in_the_outcome() {
    let c = case(
        "[materials]\nwheel = { youngs_modulus = \"5 GPa\" }\nrail = { youngs_modulus = \"5 GPa\" }\n[hertz]\nnormal_load = \"1 MN\"\ncurvature_a = 100\ncurvature_b = 100\n",
    );
    let out = Study::Hertz.run(&c).unwrap();
    assert_eq!(out.warnings.len(), 2, "{:?}", out.warnings);
    assert!(
        out.warnings[0].contains("[materials] youngs_modulus"),
        "{:?}",
        out.warnings
    );
    assert!(out.warnings[1].contains("[hertz] normal_load") && out.warnings[1].contains("implausible"));
    // a second run keeps its own
    assert_eq!(Study::Hertz.run(&c).unwrap().warnings, out.warnings);
}
