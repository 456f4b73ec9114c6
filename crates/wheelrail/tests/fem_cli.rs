//! End-to-end tests of `wheelrail fem`: the Example #1 numbers against
//! exact Hertz (mpmath quadrature, Moas 1987 §4.4 bodies), the reactions
//! against the load (thesis eq. 4.1), the files written, and bad input
//! refused naming its key with nothing written.

mod common;

use common::{bin, fails_with, json};
use std::path::Path;

/// Exact Hertz for the thesis' Example #1 by an mpmath quadrature of the
/// Hertz integrals (data/reference/hertz_mpmath.out), kept with its
/// citation in the library's literature module.
use wheelrail_contact::literature::{
    MOAS_EX1_MPMATH_A as HERTZ_A_M, MOAS_EX1_MPMATH_B as HERTZ_B_M, MOAS_EX1_MPMATH_P0 as HERTZ_P0_PA,
};

/// Example #1 on a small grid: a case in `dir` with `fem` extra lines.
fn ex1_case(dir: &Path, grid: usize, fem: &str) -> std::path::PathBuf {
    let text = format!(
        r#"title = "Example #1, small FE"
[materials]
wheel = {{ youngs_modulus = "30e6 psi", poisson_ratio = 0.30 }}
rail = {{ youngs_modulus = "30e6 psi", poisson_ratio = 0.30 }}
[hertz]
normal_load = "3500 lbf"
body1 = {{ radius_rolling = "16.5 in", radius_lateral = "inf" }}
body2 = {{ radius_rolling = "inf", radius_lateral = "10 in" }}
[contact]
gap = "hertz"
problem = "normal"
[contact.grid]
nx = {grid}
ny = {grid}
margin = 0.15
[fem]
{fem}
"#
    );
    let p = dir.join("ex1_fem.toml");
    std::fs::write(&p, text).unwrap();
    p
}

/// Source: exact Hertz (closed form, evaluated by an independent mpmath
/// quadrature) and the equilibrium of the FE bodies (thesis eq. 4.1:
/// Σ R at WTOP = −P). The issue's bounds: p0 within 3 %, a and b within
/// 5 %, reactions to 1e-8. A 10 × 10 grid is enough to test them: the
/// piecewise-constant pressure's error at 10² cells is ~1–2 % in p_max.
#[test]
fn example1_against_hertz_and_the_reactions_against_the_load() {
    let d = common::tmp("fem", "ex1");
    let case = ex1_case(&d, 10, "");
    let out = d.join("out");
    let o = bin()
        .args(["fem", case.to_str().unwrap(), "--json", "--out", out.to_str().unwrap()])
        .output()
        .unwrap();
    let v = json(&o);
    let f = |k: &str| v[k].as_f64().unwrap_or_else(|| panic!("{k} missing: {v}"));
    let p = f("p_max");
    assert!((p / HERTZ_P0_PA - 1.0).abs() < 0.03, "p_max {p}");
    assert!((f("a") / HERTZ_A_M - 1.0).abs() < 0.05, "a {}", f("a"));
    assert!((f("b") / HERTZ_B_M - 1.0).abs() < 0.05, "b {}", f("b"));
    let n = f("fn");
    // the half-space solution's load, which is the case's 3500 lbf
    assert!((n / (3500.0 * 4.448_221_615_260_5) - 1.0).abs() < 1e-8, "fn {n}");
    assert!(
        (f("reaction_sum") + n).abs() < 1e-8 * n,
        "WTOP {} vs {n}",
        f("reaction_sum")
    );
    assert!(
        (f("reaction_sum_rail") - n).abs() < 1e-8 * n,
        "RBOT {}",
        f("reaction_sum_rail")
    );
    assert!(f("n_dof") > 0.0 && f("n_elements") > 0.0);
    for k in [
        "mesh",
        "assembly",
        "ordering",
        "factorisation",
        "condensation",
        "contact",
        "recovery",
    ] {
        assert!(v["time_s"][k].as_f64().unwrap() >= 0.0, "{k}");
    }
    // the files, and the VTK files carry the fields ParaView shows
    for name in [
        "wheel.vtu",
        "rail.vtu",
        "surface.csv",
        "pressure_axes.svg",
        "pressure_fe.svg",
    ] {
        assert!(out.join(name).is_file(), "{name} missing");
    }
    let vtu = std::fs::read_to_string(out.join("wheel.vtu")).unwrap();
    for field in ["displacement", "von_mises", "principal_stress", "contact_pressure"] {
        assert!(vtu.contains(&format!("Name=\"{field}\"")), "{field} not in wheel.vtu");
    }
    // the surface CSV's pressures carry the load: Σ p ΔA = fn (ΔA from its own cell spacing)
    let csv = std::fs::read_to_string(out.join("surface.csv")).unwrap();
    let rows: Vec<Vec<f64>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 100);
    let dx = rows[1][0] - rows[0][0];
    let dy = rows[10][1] - rows[0][1];
    let total: f64 = rows.iter().map(|r| r[3]).sum::<f64>() * dx * dy;
    assert!((total / n - 1.0).abs() < 1e-9, "Σ p ΔA {total} vs {n}");
    let _ = std::fs::remove_dir_all(&d);
}

/// Source: the bad-input contract (README: exit 1, the file and key named,
/// nothing written). Each case is one wrong key.
#[test]
fn bad_fem_input_is_refused_naming_the_key() {
    let d = common::tmp("fem", "bad");
    let out = d.join("out");
    let cases: [(&str, &str, &[&str]); 4] = [
        (
            "element = \"hex27\"",
            "hex27",
            &["[fem] element", "\"hex20\", \"hex8\""],
        ),
        ("half_length = \"1 mm\"", "short", &["half_length"]),
        (
            "half_length = \"10 mm\"\nhalf_length_in_a = 3",
            "both",
            &["half_length / half_length_in_a", "not both"],
        ),
        (
            "condensation = \"fast\"",
            "cond",
            &["[fem] condensation", "\"translated\""],
        ),
    ];
    for (extra, name, needles) in cases {
        let sub = d.join(name);
        std::fs::create_dir_all(&sub).unwrap();
        let case = ex1_case(&sub, 10, extra);
        fails_with(
            &["fem", case.to_str().unwrap(), "--out", out.to_str().unwrap()],
            &sub,
            needles,
        );
        assert!(!out.exists(), "{name}: output written on failure");
    }
    // the transient shift is not a problem of `fem`; [fem.rolling] needs a rolling problem
    let rolling = |dir: &Path, fem: &str, contact: &str| {
        let case = ex1_case(dir, 10, fem);
        let text = std::fs::read_to_string(&case)
            .unwrap()
            .replace("problem = \"normal\"", contact);
        std::fs::write(&case, text).unwrap();
        case
    };
    let bad: [(&str, &str, &[&str]); 6] = [
        (
            "",
            "problem = \"shift\"\nfriction = 0.3\nshift_x = 1e-6",
            &["[contact] problem", "\"shift\""],
        ),
        (
            "[fem.rolling]\nxi = [0.001]",
            "problem = \"normal\"",
            &["[contact] problem", "[fem.rolling] needs"],
        ),
        (
            "[fem.rolling]\nstiffness_in_stick = [\"1e7 psi\"]",
            "problem = \"rolling\"\nfriction = 0.3\nxi = 0.001",
            &["[fem.rolling] stiffness_in_stick", "stiffness per unit area"],
        ),
        (
            "[fem.rolling]\nxi = [0.001, 2e6]",
            "problem = \"rolling\"\nfriction = 0.3\nxi = 0.001",
            &["[fem.rolling] xi", "beyond"],
        ),
        (
            "[fem.rolling]\ncells_per_increment = 0",
            "problem = \"rolling\"\nfriction = 0.3\nxi = 0.001",
            &["[fem.rolling] cells_per_increment"],
        ),
        (
            "[fem.rolling]\nsteady_tolerance = 0",
            "problem = \"rolling\"\nfriction = 0.3\nxi = 0.001",
            &["[fem.rolling] steady_tolerance"],
        ),
    ];
    for (k, (fem, contact, needles)) in bad.into_iter().enumerate() {
        let sub = d.join(format!("rolling{k}"));
        std::fs::create_dir_all(&sub).unwrap();
        let case = rolling(&sub, fem, contact);
        fails_with(
            &["fem", case.to_str().unwrap(), "--out", out.to_str().unwrap()],
            &sub,
            needles,
        );
        assert!(!out.exists(), "rolling case {k}: output written on failure");
    }
    // a rail that is not straight along x cannot be extruded
    let case = ex1_case(&d, 10, "");
    let text = std::fs::read_to_string(&case).unwrap().replace(
        "body2 = { radius_rolling = \"inf\"",
        "body2 = { radius_rolling = \"5 m\"",
    );
    std::fs::write(&case, text).unwrap();
    fails_with(
        &["fem", case.to_str().unwrap(), "--out", out.to_str().unwrap()],
        &d,
        &["[hertz] body2.radius_rolling", "extrusion"],
    );
    assert!(!out.exists(), "output written on failure");
    let _ = std::fs::remove_dir_all(&d);
}

/// The three shipped FE examples, each with the claim its comment makes
/// (issue #11's tests). Sources: exact Hertz by mpmath (Example #1); the
/// half-space exact solution of the same gap on the same grid, by the
/// boundary-element solver, a second method (Example #2, S1002/UIC60); the
/// bodies' equilibrium (thesis eq. 4.1) for all three. Bounds from the
/// issue: p0 within 3 % and a, b within 5 % of Hertz; p_max and the
/// contact area within 5 % of the half-space; reactions to 1e-8.
#[test]
fn shipped_fem_examples_meet_their_claims() {
    for (name, hertz) in [
        ("thesis_ex1_fem", true),
        ("thesis_ex2_fem", false),
        ("mbench_fem", false),
    ] {
        let d = common::tmp("fem", name);
        let out = d.join("out");
        let case = common::repo().join("examples").join(format!("{name}.toml"));
        let o = bin()
            .args(["fem", case.to_str().unwrap(), "--json", "--out", out.to_str().unwrap()])
            .output()
            .unwrap();
        let v = json(&o);
        let f = |k: &str| v[k].as_f64().unwrap_or_else(|| panic!("{name}: {k} missing"));
        let hs = |k: &str| v["halfspace"][k].as_f64().unwrap();
        let n = f("fn");
        assert!((f("reaction_sum") + n).abs() < 1e-8 * n, "{name}: WTOP");
        assert!((f("reaction_sum_rail") - n).abs() < 1e-8 * n, "{name}: RBOT");
        if hertz {
            assert!(
                (f("p_max") / HERTZ_P0_PA - 1.0).abs() < 0.03,
                "{name}: p_max {}",
                f("p_max")
            );
            assert!((f("a") / HERTZ_A_M - 1.0).abs() < 0.05, "{name}: a");
            assert!((f("b") / HERTZ_B_M - 1.0).abs() < 0.05, "{name}: b");
        }
        assert!(
            (f("p_max") / hs("p_max") - 1.0).abs() < 0.05,
            "{name}: p_max vs half-space"
        );
        assert!(
            (f("contact_area") / hs("contact_area") - 1.0).abs() < 0.05,
            "{name}: area {} vs half-space {}",
            f("contact_area"),
            hs("contact_area")
        );
        let _ = std::fs::remove_dir_all(&d);
    }
}

/// Example #3 (`examples/thesis_ex3_fem_rolling.toml`) meets the claims of
/// its comment (issue #13 item 4). Sources: Coulomb's law (saturation at
/// μN, up to the traction's small share turned out of x by the elastic
/// x–y coupling); the half-space exact theory on the same grid and
/// pressure (a second method, printed beside the FE value); the
/// transient history's end against the steady solve (two methods, to the
/// case's steady tolerance 1e-6 μN per increment, whose geometric tail
/// stays within 1e-4 μN); the reactions (thesis eq. 4.3, 4.1); the
/// penalty's ordering (a spring in series lowers the force). The JSON
/// holds the keys the issue names, one object per creepage.
#[test]
fn example3_rolling_meets_its_claims() {
    let d = common::tmp("fem", "ex3");
    let out = d.join("out");
    let case = common::repo().join("examples/thesis_ex3_fem_rolling.toml");
    let o = bin()
        .args(["fem", case.to_str().unwrap(), "--json", "--out", out.to_str().unwrap()])
        .output()
        .unwrap();
    let v = json(&o);
    let runs = v.as_array().expect("two creepages: an array");
    assert_eq!(runs.len(), 2);
    for r in runs {
        for key in [
            "creepage",
            "fx_steady",
            "fy_steady",
            "mz_steady",
            "mu_n",
            "n_dof",
            "increments",
            "time_s",
            "history",
        ] {
            assert!(r.get(key).is_some(), "{key} missing: {r}");
        }
        let f = |k: &str| r[k].as_f64().unwrap();
        let (mu_n, n) = (f("mu_n"), f("normal_load"));
        assert!((mu_n / n - 0.65).abs() < 1e-12, "μ = 0.65");
        let xi = r["creepage"]["xi"].as_f64().unwrap();
        let fx = f("fx_steady");
        let hs = r["halfspace"]["fx"].as_f64().unwrap();
        if xi == 0.01 {
            assert!((fx.abs() / mu_n - 1.0).abs() < 1e-3, "saturated: {}", fx / mu_n);
            assert!(
                r["increments"].as_u64().unwrap() <= 20,
                "steady within a few increments"
            );
        } else {
            assert_eq!(xi, 0.001);
            assert!((fx / hs - 1.0).abs() < 0.05, "FE {fx} vs half-space {hs}");
            let pen: Vec<f64> = r["penalty"]
                .as_array()
                .unwrap()
                .iter()
                .map(|p| p["fx_steady"].as_f64().unwrap().abs())
                .collect();
            assert_eq!(pen.len(), 3);
            assert!(
                pen[0] < pen[1] && pen[1] < pen[2] && pen[2] < fx.abs(),
                "{pen:?} < {fx}"
            );
        }
        let h = r["history"].as_array().unwrap();
        assert_eq!(
            h.len(),
            r["increments"].as_u64().unwrap() as usize + 1,
            "the start and each increment"
        );
        let end = h.last().unwrap()[1].as_f64().unwrap();
        assert!((end - fx).abs() < 1e-4 * mu_n, "transient end {end} vs steady {fx}");
        assert_eq!(r["transient_steady"], serde_json::Value::Bool(true));
        let rs = &r["reaction_sum"];
        assert!((rs[0].as_f64().unwrap() + fx).abs() < 1e-8 * n, "eq. 4.3");
        assert!((rs[2].as_f64().unwrap() + n).abs() < 1e-8 * n, "eq. 4.1");
    }
    for name in [
        "history.svg",
        "penalty.svg",
        "rolling.csv",
        "surface_2.pvd",
        "history_2.csv",
        "traction_1.svg",
        "wheel.vtu",
    ] {
        assert!(out.join(name).is_file(), "{name} written");
    }
    let pvd = std::fs::read_to_string(out.join("surface_2.pvd")).unwrap();
    let steps = pvd.matches("<DataSet").count();
    assert_eq!(steps, runs[1]["increments"].as_u64().unwrap() as usize + 1);
    for line in pvd.lines().filter(|l| l.contains("file=")) {
        let file = line.split("file=\"").nth(1).unwrap().split('"').next().unwrap();
        assert!(out.join(file).is_file(), "{file} of the .pvd written");
    }
    let _ = std::fs::remove_dir_all(&d);
}
