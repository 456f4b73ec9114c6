//! End-to-end tests of `wheelrail contact` (Kalker's exact theory): the
//! shipped examples run, the JSON keys the issue names are there, the
//! Example #1 normal solution agrees with the `hertz` command (exact
//! Hertz, an independent method), the transient shift follows Mindlin's
//! closed form, and bad cases exit 1 naming the key and write nothing.

mod common;

use common::{fails_with, json, repo};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn tmp(name: &str) -> PathBuf {
    common::tmp("contact", name)
}

/// Runs `wheelrail` in the repository with `--out` in a fresh temporary folder.
fn run_out(name: &str, args: &[&str]) -> (Output, PathBuf) {
    let d = tmp(name);
    let out = d.join("out");
    let mut all: Vec<String> = args.iter().map(|s| s.to_string()).collect();
    all.push("--out".into());
    all.push(out.to_string_lossy().into_owned());
    let o = Command::new(env!("CARGO_BIN_EXE_wheelrail"))
        .current_dir(repo())
        .args(&all)
        .output()
        .expect("run wheelrail");
    (o, d)
}

/// `wheelrail contact CASE --out DIR/out` run in `dir`.
fn contact_in(dir: &Path, case: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_wheelrail"))
        .current_dir(dir)
        .args([
            "contact",
            case.to_str().unwrap(),
            "--out",
            dir.join("out").to_str().unwrap(),
        ])
        .output()
        .expect("run wheelrail")
}

fn f(v: &Value, key: &str) -> f64 {
    v[key].as_f64().unwrap_or_else(|| panic!("{key} missing in {v}"))
}

const KEYS: [&str; 8] = ["fx", "fy", "mz", "n", "area", "p_max", "n_elements", "iterations"];

/// Every new example runs with its command and prints the issue's keys: one
/// object for the `hertz` and `moas_example2` gaps, an array (one object per
/// contact region) for `profiles`. The files named in docs/case-files.md are
/// written.
#[test]
fn exact_examples_run_with_the_specified_keys_and_files() {
    for (name, array, tangential) in [
        ("thesis_ex1_exact", false, true),
        ("thesis_ex2_exact", false, false),
        ("mbench_exact", true, true),
    ] {
        let (o, d) = run_out(name, &["contact", &format!("examples/{name}.toml"), "--json"]);
        let v = json(&o);
        let patches: Vec<Value> = if array {
            v.as_array().expect("an array for the profiles gap").clone()
        } else {
            assert!(v.is_object(), "{name}: one object");
            vec![v]
        };
        assert!(!patches.is_empty(), "{name}");
        for p in &patches {
            for k in KEYS {
                assert!(p[k].is_number(), "{name}: key {k} missing in {p}");
            }
            assert!(f(p, "n") > 0.0 && f(p, "area") > 0.0 && f(p, "p_max") > 0.0, "{name}");
        }
        let out = d.join("out");
        for file in ["grid.csv", "pressure.svg"] {
            assert!(out.join(file).metadata().unwrap().len() > 100, "{name}: {file}");
        }
        assert_eq!(out.join("traction.svg").exists(), tangential, "{name}: traction.svg");
        let csv = std::fs::read_to_string(out.join("grid.csv")).unwrap();
        let n_el = f(&patches[0], "n_elements") as usize;
        assert!(csv.starts_with("patch,i,j,x_m,y_m,h_m,p_pa,tx_pa,ty_pa,state"));
        assert!(csv.lines().count() > n_el, "{name}: one row per element");
        std::fs::remove_dir_all(&d).unwrap();
    }
}

/// Moas 1987 Example #1 by the exact theory (32×32 elements over the Hertz
/// box + 15 %) against the `hertz` command's exact Hertz solution (elliptic
/// integrals, an independent method): p_max within 1 % of p0 (measured
/// −0.11 %), the load-weighted semi-axes √(5⟨x²⟩), √(5⟨y²⟩) (exactly a, b
/// for a Hertz pressure) within 1 % (−0.02 %, −0.02 %), the contact area
/// within 3 % of πab (+1.3 %: the element-wise area overshoots by about half
/// an element along the edge), the approach within 1 % (−0.03 %), and the
/// load exactly the 3500 lbf asked for. The rolling solution at ξ = 0.001:
/// Fx opposes ξ, and Fy, Mz vanish by the x-axis symmetry of the patch
/// (the size of Fx is checked against Kalker's linear theory in
/// `example1_exact_rolling_tends_to_kalker_linear_theory`).
#[test]
fn example1_exact_matches_the_hertz_command() {
    let (o, d) = run_out("ex1", &["contact", "examples/thesis_ex1_exact.toml", "--json"]);
    let c = json(&o);
    std::fs::remove_dir_all(&d).unwrap();
    let (o, d) = run_out("ex1h", &["hertz", "examples/thesis_ex1_hertz.toml", "--json"]);
    let h = json(&o);
    std::fs::remove_dir_all(&d).unwrap();
    let rel = |a: f64, b: f64| a / b - 1.0;
    let (a, b, p0) = (f(&h, "a"), f(&h, "b"), f(&h, "p0"));
    assert!(
        rel(f(&c, "p_max"), p0).abs() < 0.01,
        "p_max {} vs p0 {p0}",
        f(&c, "p_max")
    );
    assert!(rel(f(&c, "a_moment"), a).abs() < 0.01, "a {} vs {a}", f(&c, "a_moment"));
    assert!(rel(f(&c, "b_moment"), b).abs() < 0.01, "b {} vs {b}", f(&c, "b_moment"));
    let area = std::f64::consts::PI * a * b;
    assert!(
        rel(f(&c, "area"), area).abs() < 0.03,
        "area {} vs πab {area}",
        f(&c, "area")
    );
    assert!(rel(f(&c, "approach"), f(&h, "approach")).abs() < 0.01);
    // 3500 lbf, the international pound-force (exact factor 4.4482216152605 N)
    assert!(rel(f(&c, "n"), 3500.0 * 4.448_221_615_260_5).abs() < 1e-9);
    assert_eq!(f(&c, "n_elements"), 32.0 * 32.0);
    let fx = f(&c, "fx");
    assert!(fx < 0.0, "Fx {fx} opposes xi > 0");
    assert!(f(&c, "fy").abs() < 1e-9 * fx.abs() && f(&c, "mz").abs() < 1e-9 * fx.abs() * a);
}

/// Example #1 rolling at the small creepage ξ = 1e-5 (μ = 0.65, far from
/// saturation): the exact force tends to Kalker's linear theory
/// c²GC11ξ with grid refinement (the `hertz` command's f33·ξ, C11 from
/// Kalker's table, Kalker 1990 Table E.3: the exact theory's own
/// small-creepage limit, an independent reference). The ratio −Fx/(f33 ξ)
/// must fall toward 1 from 32×32 to 64×64 and lie within 2 % of 1 at
/// 64×64 (measured 1.0221 / 1.0138 / 1.0062 at 32² / 64² / 128², with
/// f33 = 3.8471e6 N; first order in the element size).
#[test]
fn example1_exact_rolling_tends_to_kalker_linear_theory() {
    let (o, d) = run_out("ex1h3", &["hertz", "examples/thesis_ex1_hertz.toml", "--json"]);
    let h = json(&o);
    std::fs::remove_dir_all(&d).unwrap();
    let linear = f(&h["kalker"], "f33") * 1e-5;
    let base = std::fs::read_to_string(repo().join("examples/thesis_ex1_exact.toml")).unwrap();
    assert!(base.contains("xi = 0.001\n") && base.contains("nx = 32\nny = 32\n"));
    let d = tmp("ex1-refine");
    let ratio = |n: usize| {
        let text = base
            .replace("xi = 0.001\n", "xi = 1e-5\n")
            .replace("nx = 32\nny = 32\n", &format!("nx = {n}\nny = {n}\n"));
        let case = write_case(&d, &format!("ex1_{n}.toml"), &text);
        let (o, d2) = run_out(
            &format!("ex1-refine-{n}"),
            &["contact", case.to_str().unwrap(), "--json"],
        );
        let v = json(&o);
        std::fs::remove_dir_all(&d2).unwrap();
        -f(&v, "fx") / linear
    };
    let (coarse, fine) = (ratio(32), ratio(64));
    std::fs::remove_dir_all(&d).unwrap();
    assert!(
        (fine - 1.0).abs() < (coarse - 1.0).abs(),
        "refinement moves away from the linear theory: {coarse} (32²) → {fine} (64²)"
    );
    assert!((fine - 1.0).abs() < 0.02, "exact/linear at 64²: {fine} (32²: {coarse})");
}

fn write_case(d: &Path, name: &str, text: &str) -> PathBuf {
    let p = d.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

const STEEL: &str = "[materials]\nwheel = { youngs_modulus = \"210 GPa\", poisson_ratio = 0.3 }\nrail = { youngs_modulus = \"210 GPa\", poisson_ratio = 0.3 }\n";

/// Transient shift (Cattaneo 1938, Mindlin 1949; Johnson 1985 §7.1, eqs 7.36
/// and 7.44) of a sphere R = 0.1 m on a flat, N = 10 kN, steel E = 210 GPa,
/// ν = 0.3, μ = 0.3, driven by the tangential force Fx = +0.5 μN on the
/// wheel: the stick circle has radius c = a (1 − Q/μN)^(1/3) and the rigid
/// shift is δx = −3μN(2 − ν)/(8Ga) [1 − (1 − Q/μN)^(2/3)] (opposite to the
/// force on the wheel), with a = (3NR/(4E*))^(1/3) from Hertz. 40×40
/// elements: the stick area within 5 % of πc² (measured +2.0 %: the stick
/// elements' area overshoots the circle by about half an element along its
/// edge) and the shift within 1 % (measured −0.05 %).
#[test]
fn transient_shift_by_force_follows_mindlin() {
    let d = tmp("mindlin");
    let case = write_case(
        &d,
        "mindlin.toml",
        &format!("{STEEL}[hertz]\nnormal_load = \"10 kN\"\nbody1 = {{ radius_rolling = 0.1, radius_lateral = 0.1 }}\nbody2 = {{ radius_rolling = \"inf\", radius_lateral = \"inf\" }}\n[contact]\nproblem = \"shift\"\nfriction = 0.3\nforce_x = \"0.9 kN\"\n[contact.grid]\nnx = 40\nny = 40\n"),
    );
    let (o, d2) = run_out("mindlin-run", &["contact", case.to_str().unwrap(), "--json"]);
    let v = json(&o);
    std::fs::remove_dir_all(&d2).unwrap();
    std::fs::remove_dir_all(&d).unwrap();
    let (e, nu, n, r, mu): (f64, f64, f64, f64, f64) = (210e9, 0.3, 10e3, 0.1, 0.3);
    let g = e / (2.0 * (1.0 + nu));
    let e_star = e / (2.0 * (1.0 - nu * nu));
    let a = (3.0 * n * r / (4.0 * e_star)).cbrt();
    let ratio: f64 = 900.0 / (mu * n);
    let c = a * (1.0 - ratio).cbrt();
    let shift = -3.0 * mu * n * (2.0 - nu) / (8.0 * g * a) * (1.0 - (1.0 - ratio).powf(2.0 / 3.0));
    assert!(
        (f(&v, "fx") - 900.0).abs() < 1e-3,
        "the force asked for: {}",
        f(&v, "fx")
    );
    let dx = (f(&v, "x_max") - f(&v, "x_min")) / f(&v, "nx");
    let dy = (f(&v, "y_max") - f(&v, "y_min")) / f(&v, "ny");
    let stick = f(&v, "n_stick") * dx * dy;
    let circle = std::f64::consts::PI * c * c;
    assert!(
        (stick / circle - 1.0).abs() < 0.05,
        "stick area {stick} vs πc² {circle}"
    );
    let sx = v["shift"][0].as_f64().unwrap();
    assert!((sx / shift - 1.0).abs() < 0.01, "shift {sx} vs Mindlin {shift}");
}

/// A second route to the normal problem: the Example #2 gap with equal
/// lateral radii on both sides (R'1 = ∞, so h = x²/(2R1) + y²/(2R'2), the
/// Example #1 gap) pressed by the exact Hertz approach of Example #1
/// (`hertz` command) must carry the Example #1 load, 3500 lbf, within 1 %
/// (40×40, automatic extent: measured +0.03 %); and with the load given
/// instead, the Example #2 body proper carries it exactly, with p ≥ 0, its
/// patch narrower on the y > 0 side where body 1 is curved (R'1 = 14 in):
/// a curvature argument (measured: contact elements from y = −2.73 mm to
/// +2.00 mm, load centroid at y = −0.24 mm).
#[test]
fn approach_route_and_example2_shape() {
    let (o, d) = run_out("ex1h2", &["hertz", "examples/thesis_ex1_hertz.toml", "--json"]);
    let h = json(&o);
    std::fs::remove_dir_all(&d).unwrap();
    let d = tmp("approach");
    let radii = |neg: &str| {
        format!("[contact.moas_example2]\nr1 = \"16.5 in\"\nr1p_negative_y = \"{neg}\"\nr1p_positive_y = \"inf\"\nr2p = \"10 in\"\n[contact.grid]\nnx = 40\nny = 40\n")
    };
    let mat = "[materials]\nwheel = { youngs_modulus = \"30e6 psi\", poisson_ratio = 0.30 }\nrail = { youngs_modulus = \"30e6 psi\", poisson_ratio = 0.30 }\n";
    let case = write_case(
        &d,
        "approach.toml",
        &format!(
            "{mat}[contact]\ngap = \"moas_example2\"\napproach = {}\n{}",
            f(&h, "approach"),
            radii("inf")
        ),
    );
    let (o, d2) = run_out("approach-run", &["contact", case.to_str().unwrap(), "--json"]);
    let v = json(&o);
    std::fs::remove_dir_all(&d2).unwrap();
    let p = 3500.0 * 4.448_221_615_260_5;
    assert!((f(&v, "n") / p - 1.0).abs() < 0.01, "N {} vs {p}", f(&v, "n"));
    // Example #2 proper, from the shipped file: its grid.csv
    let (o, d3) = run_out("ex2", &["contact", "examples/thesis_ex2_exact.toml", "--json"]);
    let v = json(&o);
    assert!((f(&v, "n") / p - 1.0).abs() < 1e-9);
    let csv = std::fs::read_to_string(d3.join("out/grid.csv")).unwrap();
    let (mut y_lo, mut y_hi) = (0.0_f64, 0.0_f64);
    for line in csv.lines().skip(1) {
        let c: Vec<&str> = line.split(',').collect();
        let (y, p): (f64, f64) = (c[4].parse().unwrap(), c[6].parse().unwrap());
        assert!(p >= 0.0);
        if p > 0.0 {
            y_lo = y_lo.min(y);
            y_hi = y_hi.max(y);
        }
    }
    assert!(y_hi < 0.95 * -y_lo, "narrower on y > 0: {y_lo} … {y_hi}");
    assert!(f(&v, "y_centroid") < 0.0);
    std::fs::remove_dir_all(&d3).unwrap();
    std::fs::remove_dir_all(&d).unwrap();
}

/// Bad cases exit with status 1, name the file and the `[section] key`, and
/// leave the output folder unwritten.
#[test]
fn bad_contact_cases_name_the_key_and_write_nothing() {
    let d = tmp("bad");
    let out = d.join("out");
    let hertz = "[hertz]\nnormal_load = \"3500 lbf\"\nbody1 = { radius_rolling = \"16.5 in\", radius_lateral = \"inf\" }\nbody2 = { radius_rolling = \"inf\", radius_lateral = \"10 in\" }\n";
    for (name, text, needles) in [
        (
            "no_friction.toml",
            format!("{hertz}[contact]\nproblem = \"rolling\"\nxi = 0.001\n"),
            vec!["no_friction.toml", "[contact] friction"],
        ),
        (
            "grid.toml",
            format!("{hertz}[contact]\n[contact.grid]\nnx = 2\n"),
            vec!["grid.toml", "[contact.grid] nx"],
        ),
        (
            "typo.toml",
            format!("{hertz}[contact]\nfrction = 0.3\n"),
            vec!["typo.toml", "frction"],
        ),
        (
            "load_twice.toml",
            format!("{hertz}[contact]\nnormal_load = \"1 kN\"\n"),
            vec!["load_twice.toml", "[contact] normal_load"],
        ),
        (
            "xi_normal.toml",
            format!("{hertz}[contact]\nxi = 0.001\n"),
            vec!["xi_normal.toml", "[contact] xi"],
        ),
        (
            "no_radii.toml",
            "[contact]\ngap = \"moas_example2\"\nnormal_load = \"1 kN\"\n".to_string(),
            vec!["no_radii.toml", "[contact] gap", "moas_example2"],
        ),
        (
            "sliding.toml",
            format!("{hertz}[contact]\nproblem = \"shift\"\nfriction = 0.3\nforce_x = \"10 kN\"\n"),
            vec!["sliding.toml", "[contact] force_x", "μN"],
        ),
        (
            "extent.toml",
            format!("{hertz}[contact]\n[contact.grid]\nnx = 8\nny = 8\nx_min = \"-1 mm\"\nx_max = \"1 mm\"\ny_min = \"-1 mm\"\ny_max = \"1 mm\"\n"),
            vec!["extent.toml", "grid edge", "[contact.grid] x_min"],
        ),
    ] {
        let case = write_case(&d, name, &text);
        fails_with(
            &["contact", case.to_str().unwrap(), "--out", out.to_str().unwrap()],
            &d,
            &needles,
        );
        assert!(!out.exists(), "{name}: nothing may be written on error");
    }
    std::fs::remove_dir_all(&d).unwrap();
}

/// `exact` in `wheelrail creep`: at the small creepage ξ = 1e-5 on the
/// Example #1 contact the exact force tends to Kalker's linear theory
/// (c²GC11ξ, Kalker 1990 Table E.3, the exact theory's own small-creepage
/// limit): within 3 % on the model's default 64×64 grid (measured +1.2 %;
/// +3.4 % at 32×32: first-order convergence in the element size), through
/// the same creep-model interface as the other models; Fy = 0 by symmetry.
#[test]
fn creep_exact_tends_to_the_linear_theory() {
    let d = tmp("creep-exact");
    let mat = "[materials]\nwheel = { youngs_modulus = \"30e6 psi\", poisson_ratio = 0.30 }\nrail = { youngs_modulus = \"30e6 psi\", poisson_ratio = 0.30 }\n";
    let hertz = "[hertz]\nnormal_load = \"3500 lbf\"\nbody1 = { radius_rolling = \"16.5 in\", radius_lateral = \"inf\" }\nbody2 = { radius_rolling = \"inf\", radius_lateral = \"10 in\" }\n";
    let case = write_case(
        &d,
        "creep.toml",
        &format!("{mat}{hertz}[creep]\nmodels = [\"linear\", \"exact\"]\nfriction = 0.65\nxi = 1e-5\n"),
    );
    let (o, d2) = run_out("creep-exact-run", &["creep", case.to_str().unwrap(), "--json"]);
    let v = json(&o);
    std::fs::remove_dir_all(&d2).unwrap();
    let rows = v.as_array().unwrap();
    let get = |m: &str| {
        rows.iter()
            .find(|r| r["model"] == m)
            .unwrap_or_else(|| panic!("{m} in {v}"))
    };
    let (lin, ex) = (get("linear"), get("exact"));
    let ratio = f(ex, "fx") / f(lin, "fx");
    assert!((ratio - 1.0).abs() < 0.03, "exact/linear {ratio}");
    assert!(f(ex, "fy").abs() < 1e-9 * f(ex, "fx").abs() && ex["mz"].is_number());

    // [creep.exact] without "exact" among the models would be ignored: an error
    let case = write_case(
        &d,
        "unused.toml",
        &format!("{mat}{hertz}[creep]\nmodels = [\"linear\"]\nfriction = 0.65\nxi = 1e-3\n[creep.exact]\nnx = 16\n"),
    );
    fails_with(
        &["creep", case.to_str().unwrap()],
        &d,
        &["unused.toml", "[creep.exact]", "exact"],
    );
    // a budget of 100000 points on 512 × 512 elements is refused before any work
    let case = write_case(
        &d,
        "budget.toml",
        &format!("{mat}{hertz}[creep]\nmodels = [\"exact\"]\nfriction = 0.65\n[creep.sweep]\ncreepage = \"xi\"\nfrom = 0\nto = 0.01\npoints = 100000\n[creep.exact]\nnx = 512\nny = 512\n"),
    );
    let out = d.join("out");
    fails_with(
        &["creep", case.to_str().unwrap(), "--out", out.to_str().unwrap()],
        &d,
        &["budget.toml", "[creep.exact]", "points"],
    );
    assert!(!out.exists());
    std::fs::remove_dir_all(&d).unwrap();
}

fn mbench(shift: &str, side: &str, extra_contact: &str, extra: &str) -> String {
    let text = std::fs::read_to_string(repo().join("examples/mbench_exact.toml")).unwrap();
    let text = text
        .replace("shift = \"0 mm\"", &format!("shift = \"{shift}\""))
        .replace("side = \"left\"", &format!("side = \"{side}\""))
        .replace("xi = 0.001\n", &format!("xi = 0.001\n{extra_contact}"));
    assert!(text.contains(shift) && text.contains(side));
    format!("{text}{extra}")
}

/// Mirror symmetry of the real wheel/rail gap (docs/conventions.md): the
/// left wheel at shift +3 mm with (ξ, η, φ) and the right wheel at −3 mm
/// with (ξ, −η, −φ) of the symmetric S1002/UIC60 wheelset give the same N,
/// area, p_max and Fx, and opposite Fy and Mz (measured equal to 1e-13).
#[test]
fn profiles_gap_mirror_symmetry() {
    let d = tmp("mirror");
    let left = write_case(
        &d,
        "left.toml",
        &mbench("3 mm", "left", "eta = 0.0005\nphi = \"0.5 1/m\"\n", ""),
    );
    let right = write_case(
        &d,
        "right.toml",
        &mbench("-3 mm", "right", "eta = -0.0005\nphi = \"-0.5 1/m\"\n", ""),
    );
    let (o, d1) = run_out("mirror-l", &["contact", left.to_str().unwrap(), "--json"]);
    let l = json(&o)[0].clone();
    let (o, d2) = run_out("mirror-r", &["contact", right.to_str().unwrap(), "--json"]);
    let r = json(&o)[0].clone();
    for dd in [d, d1, d2] {
        std::fs::remove_dir_all(&dd).unwrap();
    }
    let close = |a: f64, b: f64, scale: f64| (a - b).abs() <= 1e-9 * scale;
    let fscale = f(&l, "n");
    for k in ["n", "area", "p_max"] {
        assert!(
            close(f(&l, k), f(&r, k), f(&l, k).abs()),
            "{k}: {} vs {}",
            f(&l, k),
            f(&r, k)
        );
    }
    assert!(close(f(&l, "fx"), f(&r, "fx"), fscale));
    assert!(close(f(&l, "fy"), -f(&r, "fy"), fscale) && f(&l, "fy").abs() > 1.0);
    assert!(close(f(&l, "mz"), -f(&r, "mz"), fscale * 0.01) && f(&l, "mz").abs() > 1e-3);
}

/// Two contact regions of one wheel (S1002/UIC60 at 6.25 mm, tread root at
/// 38.2° and flange at 69.5°; the contact search reports both with the default
/// two-point tolerance, and 10, 50 or 200 µm give the same result). Region 1
/// fills its grid up to the cut toward the flange region (its undeformed
/// gap there, 0.77 µm, is below its approach, 88.8 µm; 24 elements of the
/// 40×40 grid in contact in the cut row): the regions
/// join, and by default the case is refused (exit 1) naming
/// `[contact.profiles] shift`, both angles and the key that accepts it.
/// With `allow_joined_regions = true` it runs with a warning, that patch
/// says `"cut_contact": true`, each region is solved on its own plane with a
/// common vertical approach, and the vertical components of the normal
/// loads add up to the wheel load (vertical equilibrium, Σ N_i cos θ_i = Q,
/// to 1e-6), both regions carrying load.
#[test]
fn two_contact_regions_share_the_wheel_load() {
    let d = tmp("two");
    let refused = write_case(&d, "joined.toml", &mbench("6.25 mm", "left", "", ""));
    let out = d.join("out-refused");
    fails_with(
        &["contact", refused.to_str().unwrap(), "--out", out.to_str().unwrap()],
        &d,
        &[
            "joined.toml",
            "[contact.profiles] shift",
            "allow_joined_regions",
            "38.",
            "69.5",
            "gap at the cut",
            "approach",
            "planar half-space",
        ],
    );
    assert!(!out.exists(), "nothing may be written on error");
    let case = write_case(
        &d,
        "two.toml",
        &mbench("6.25 mm", "left", "", "")
            .replace("side = \"left\"\n", "side = \"left\"\nallow_joined_regions = true\n"),
    );
    assert!(
        case.exists()
            && std::fs::read_to_string(&case)
                .unwrap()
                .contains("allow_joined_regions = true")
    );
    let (o, d1) = run_out("two-run", &["contact", case.to_str().unwrap(), "--json"]);
    let v = json(&o);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("warning") && err.contains("allow_joined_regions") && err.contains("cut_contact"),
        "{err}"
    );
    let out = d1.join("out");
    for file in ["pressure_1.svg", "pressure_2.svg", "traction_1.svg", "traction_2.svg"] {
        assert!(out.join(file).exists(), "{file}");
    }
    std::fs::remove_dir_all(&d1).unwrap();
    std::fs::remove_dir_all(&d).unwrap();
    let patches = v.as_array().unwrap();
    assert_eq!(patches.len(), 2, "{v}");
    assert!(patches.iter().any(|p| p["cut_contact"] == true), "{v}");
    let vertical: f64 = patches
        .iter()
        .map(|p| f(p, "n") * f(&p["surface"], "plane_inclination").cos())
        .sum();
    assert!((vertical / 80e3 - 1.0).abs() < 1e-6, "Σ N cos θ = {vertical}");
    assert!(patches.iter().all(|p| f(p, "n") > 1e3));
    let angles: Vec<f64> = patches
        .iter()
        .map(|p| f(&p["surface"], "contact_angle").to_degrees())
        .collect();
    assert!((angles[0] - angles[1]).abs() > 15.0, "{angles:?}");
}

/// Runs `wheelrail` in `cwd` with `args`, expecting success; returns stderr.
fn stderr_of_success(args: &[&str], cwd: &Path) -> String {
    let o = Command::new(env!("CARGO_BIN_EXE_wheelrail"))
        .current_dir(cwd)
        .args(args)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert!(o.status.success(), "{args:?}: {err}");
    err
}

/// Implausible inputs are flagged naming the key. The wheelset shift of the
/// `profiles` gap: 50 mm, outside the contact-geometry range (±12 mm by
/// default), is refused naming `[contact.profiles] shift`; 0.25 mm beyond
/// the flange-contact shift x_f that the `geometry` command bisects for the
/// same wheelset (an independent solve: 6.2523 mm for S1002/UIC60) warns
/// on stderr, 0.25 mm below it does not. The approach: Example #2 pressed
/// by 5 mm gives p_max/G above 0.1 (a warning naming `[contact] approach`;
/// measured 0.126), the shipped 3500 lbf case (p_max ≈ 0.77 GPa, 0.01 G)
/// does not warn.
#[test]
fn implausible_shift_and_approach_are_flagged() {
    let d = tmp("implausible");
    let out = d.join("out");
    let far = write_case(&d, "far.toml", &mbench("50 mm", "left", "", ""));
    fails_with(
        &["contact", far.to_str().unwrap(), "--out", out.to_str().unwrap()],
        &d,
        &["far.toml", "[contact.profiles] shift", "shift_min"],
    );
    assert!(!out.exists());
    let (o, d1) = run_out(
        "implausible-geo",
        &["geometry", "examples/mbench_s1002_uic60.toml", "--json"],
    );
    let x_f = f(&json(&o), "x_f_left");
    std::fs::remove_dir_all(&d1).unwrap();
    for (name, shift, warns) in [("beyond", x_f + 0.25e-3, true), ("before", x_f - 0.25e-3, false)] {
        let text = mbench(&format!("{} mm", shift * 1e3), "left", "", "")
            .replace("problem = \"rolling\"", "problem = \"normal\"")
            .replace("friction = 0.3\n", "")
            .replace("xi = 0.001\n", "");
        let case = write_case(&d, &format!("{name}.toml"), &text);
        let err = stderr_of_success(
            &[
                "contact",
                case.to_str().unwrap(),
                "--json",
                "--out",
                out.to_str().unwrap(),
            ],
            &d,
        );
        let warned = err.contains("warning") && err.contains("[contact.profiles] shift") && err.contains("x_f");
        assert_eq!(warned, warns, "shift {shift} m, x_f {x_f} m: {err}");
    }
    let ex2 = std::fs::read_to_string(repo().join("examples/thesis_ex2_exact.toml")).unwrap();
    assert!(ex2.contains("normal_load = \"3500 lbf\""));
    let pressed = write_case(
        &d,
        "pressed.toml",
        &ex2.replace("normal_load = \"3500 lbf\"", "approach = \"5 mm\""),
    );
    let err = stderr_of_success(
        &["contact", pressed.to_str().unwrap(), "--out", out.to_str().unwrap()],
        &d,
    );
    assert!(
        err.contains("warning") && err.contains("[contact] approach") && err.contains("p_max"),
        "{err}"
    );
    let err = stderr_of_success(
        &[
            "contact",
            repo().join("examples/thesis_ex2_exact.toml").to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ],
        &d,
    );
    assert!(!err.contains("warning"), "{err}");
    std::fs::remove_dir_all(&d).unwrap();
}

/// A reused output folder: the names this command writes (`grid.csv`,
/// `pressure[_K].svg`, `traction[_K].svg`) left by an earlier run with
/// more patches or a tangential problem are deleted; other files stay.
/// Example #2 (normal problem, one patch) writes grid.csv and pressure.svg
/// only, so pressure_2.svg, traction.svg and traction_1.svg must go, while
/// notes.txt and pressure_old.svg (not a name of this command) remain.
#[test]
fn stale_outputs_of_a_reused_folder_are_removed() {
    let d = tmp("stale");
    let out = d.join("out");
    std::fs::create_dir_all(&out).unwrap();
    let stale = ["pressure_2.svg", "traction.svg", "traction_1.svg"];
    let kept = ["notes.txt", "pressure_old.svg"];
    for name in stale.iter().chain(&kept).chain(&["grid.csv"]) {
        std::fs::write(out.join(name), "old").unwrap();
    }
    stderr_of_success(
        &[
            "contact",
            repo().join("examples/thesis_ex2_exact.toml").to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ],
        &d,
    );
    for name in stale {
        assert!(!out.join(name).exists(), "{name} is stale");
    }
    for name in kept {
        assert!(out.join(name).exists(), "{name} is not ours");
    }
    assert_ne!(std::fs::read_to_string(out.join("grid.csv")).unwrap(), "old");
    assert!(out.join("pressure.svg").exists());
    std::fs::remove_dir_all(&d).unwrap();
}

/// Out-of-range numbers in error messages are printed in exponent form
/// with no absolute-value bars: ξ = 1e300 in `creep` and `contact` gives
/// "1e300" (not 300 digits), and a sliding force target names its magnitude.
#[test]
fn error_numbers_are_short() {
    let d = tmp("numbers");
    let hertz = "[hertz]\nnormal_load = \"3500 lbf\"\nbody1 = { radius_rolling = \"16.5 in\", radius_lateral = \"inf\" }\nbody2 = { radius_rolling = \"inf\", radius_lateral = \"10 in\" }\n";
    for (cmd, name, text, key) in [
        (
            "creep",
            "creep.toml",
            format!("{STEEL}{hertz}[creep]\nmodels = [\"linear\"]\nfriction = 0.3\nxi = 1e300\n"),
            "[creep] xi",
        ),
        (
            "contact",
            "contact.toml",
            format!("{STEEL}{hertz}[contact]\nproblem = \"rolling\"\nfriction = 0.3\nxi = 1e300\n"),
            "[contact] xi",
        ),
        (
            "contact",
            "force.toml",
            format!("{STEEL}{hertz}[contact]\nproblem = \"shift\"\nfriction = 0.3\nforce_x = \"-10230.9 N\"\n"),
            "[contact] force_x",
        ),
    ] {
        let case = write_case(&d, name, &text);
        let o = Command::new(env!("CARGO_BIN_EXE_wheelrail"))
            .current_dir(&d)
            .args([cmd, case.to_str().unwrap()])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{err}");
        assert!(
            err.contains(key) && !err.contains('|') && !err.contains("00000"),
            "{err}"
        );
        assert!(err.contains("e300") || err.contains("1.0231e4"), "{err}");
    }
    std::fs::remove_dir_all(&d).unwrap();
}

/// flange_onset_warning_agrees_with_the_geometry_table (issue #14)
///
/// Source: a second method — `wheelrail geometry` on the same pair
/// (examples/mbench_s1002_uic60.toml: S1002/UIC60) reports x_f from its
/// table's jumps bisected to 1 µm. The warning of `contact` at a shift
/// beyond x_f gave the first 0.1 mm grid shift on the flange (6.300 mm
/// against 6.252 mm); it now bisects too and must print the table's x_f to
/// the 3 decimals (mm) it shows.
#[test]
fn flange_onset_warning_agrees_with_the_geometry_table() {
    let (o, d) = run_out(
        "onset_geometry",
        &["geometry", "examples/mbench_s1002_uic60.toml", "--json"],
    );
    let x_f = json(&o)["x_f_left"].as_f64().unwrap();
    std::fs::remove_dir_all(&d).ok();
    let d = tmp("onset");
    std::fs::create_dir_all(&d).unwrap();
    let text = std::fs::read_to_string(repo().join("examples/mbench_exact.toml")).unwrap();
    assert!(text.contains("shift = \"0 mm\""));
    let profiles = repo().join("data/profiles");
    let text = text
        .replace("shift = \"0 mm\"", "shift = \"6.4 mm\"")
        .replace("../data/profiles", profiles.to_str().unwrap());
    let case = d.join("onset.toml");
    std::fs::write(&case, text).unwrap();
    let o = contact_in(&d, &case);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    let expected = format!("x_f ≈ {:.3} mm", x_f * 1e3);
    assert!(err.contains(&expected), "'{expected}' not in: {err}");
    std::fs::remove_dir_all(&d).unwrap();
}

/// coarse_or_truncated_gap_is_warned_about (issue #14)
///
/// Source: the gap sampling of docs/geometry.md (401 samples over ±20 mm,
/// 0.1 mm) against the S1002/UIC60 centred patch (about 6 mm wide,
/// `mbench_exact.toml`): with `samples = 3` the gap is known every 20 mm,
/// less than one sample across the contact (p_max 4.1 GPa against 0.9 GPa),
/// and with `half_width = "0.1 mm"` the gap ends 0.1 mm from the contact
/// point (p_max 101 GPa, blamed on `normal_load` before); with
/// `max_gap = "1e-6 m"` the gap is cut where it exceeds 1 µm, far below the
/// approach of about 0.1 mm (p_max 8.2 GPa, blamed on `normal_load` before).
/// Each now warns naming its key, and the pressure is not blamed on the
/// load; the shipped example warns about none.
#[test]
fn coarse_or_truncated_gap_is_warned_about() {
    let d = tmp("sampling");
    std::fs::create_dir_all(&d).unwrap();
    let text = std::fs::read_to_string(repo().join("examples/mbench_exact.toml")).unwrap();
    assert!(text.contains("side = \"left\"\n"));
    for (extra, key) in [
        ("samples = 3", "[contact.profiles] samples"),
        ("half_width = \"0.1 mm\"", "[contact.profiles] half_width"),
        ("max_gap = \"1e-6 m\"", "[contact.profiles] max_gap"),
        ("", ""),
    ] {
        let case = d.join("case.toml");
        std::fs::write(
            &case,
            text.replace("side = \"left\"\n", &format!("side = \"left\"\n{extra}\n")),
        )
        .unwrap();
        let o = contact_in(&d, &case);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(o.status.success(), "{extra}: {err}");
        if key.is_empty() {
            assert!(
                !err.contains("samples") && !err.contains("half_width") && !err.contains("max_gap"),
                "{err}"
            );
        } else {
            assert!(err.contains("warning") && err.contains(key), "{extra}: {err}");
            assert!(
                !err.contains("[contact] normal_load"),
                "{extra}: the load is blamed: {err}"
            );
        }
    }
    std::fs::remove_dir_all(&d).unwrap();
}
