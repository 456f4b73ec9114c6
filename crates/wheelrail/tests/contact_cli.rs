//! End-to-end tests of `wheelrail contact` (Kalker's exact theory): the
//! shipped examples run, the JSON keys the issue names are there, the
//! Example #1 normal solution agrees with the `hertz` command (exact
//! Hertz, an independent method), the transient shift follows Mindlin's
//! closed form, and bad cases exit 1 naming the key and write nothing.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("wheelrail-contact-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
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

fn json(o: &Output) -> Value {
    assert!(o.status.success(), "stderr: {}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).expect("stdout is one JSON document")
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
/// Fx opposes ξ and lies below Kalker's linear theory c²GC11ξ (the hertz
/// command's f33·ξ; the saturating exact force is below its tangent at 0),
/// and Fy, Mz vanish by the x-axis symmetry of the patch.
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
    let linear = f(&h["kalker"], "f33") * 0.001;
    let fx = f(&c, "fx");
    assert!(fx < 0.0 && -fx < linear, "Fx {fx} vs linear {linear}");
    assert!(f(&c, "fy").abs() < 1e-9 * fx.abs() && f(&c, "mz").abs() < 1e-9 * fx.abs() * a);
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

fn fails_with(args: &[&str], cwd: &Path, needles: &[&str]) {
    let o = Command::new(env!("CARGO_BIN_EXE_wheelrail"))
        .current_dir(cwd)
        .args(args)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "exit status for {args:?}; stderr {err}");
    assert!(!err.contains("panicked"), "{err}");
    for n in needles {
        assert!(err.contains(n), "'{n}' not in: {err}");
    }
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

/// The exact-theory sections of `reproduce`: their figures are written and
/// linked, and their numbers hold against independent values: Example #1's
/// p_max on 63×63 within 0.5 % of the mpmath Hertz p0 (719.977 MPa,
/// data/reference/hertz_mpmath.out; measured +0.004 %), Example #2 carries
/// exactly P = 3500 lbf, and the exact curve of Figure 7 rises
/// monotonically from 0 and never exceeds Coulomb's μN (measured 0.99966
/// at ξ = 0.01).
#[test]
fn reproduce_has_the_exact_theory_sections() {
    let d = tmp("reproduce");
    let report = d.join("report");
    let o = Command::new(env!("CARGO_BIN_EXE_wheelrail"))
        .current_dir(repo())
        .args(["reproduce", "--json", "--out", report.to_str().unwrap()])
        .output()
        .unwrap();
    let v = json(&o);
    let html = std::fs::read_to_string(report.join("index.html")).unwrap();
    for f in [
        "fig19_exact_pressure.svg",
        "fig19_exact_pressure_map.svg",
        "fig21_exact_pressure.svg",
        "fig21_exact_axes.svg",
        "figure7_exact.svg",
        "figure7_exact_traction.svg",
    ] {
        assert!(html.contains(f) && report.join(f).exists(), "{f}");
    }
    std::fs::remove_dir_all(&d).unwrap();
    let e = &v["exact"];
    let p0 = 719_976_984.754_866_6;
    assert!((f(&e["example1_normal"], "p_max") / p0 - 1.0).abs() < 0.005);
    assert!((f(&e["example2"], "n") / (3500.0 * 4.448_221_615_260_5) - 1.0).abs() < 1e-9);
    let curve: Vec<f64> = e["figure7_exact"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| -f(p, "fx") / f(p, "mu_n"))
        .collect();
    assert!(curve.len() >= 10 && curve[0].abs() < 1e-12, "{curve:?}");
    assert!(
        curve.windows(2).all(|w| w[1] > w[0]) && curve.iter().all(|&c| c <= 1.0 + 1e-9),
        "{curve:?}"
    );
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
/// 38° and flange at 70°, with a two-point tolerance of 50 µm so that the
/// search reports both): each region is solved on its own plane with a
/// common vertical approach, and the vertical components of the normal
/// loads add up to the wheel load (vertical equilibrium, Σ N_i cos θ_i = Q,
/// to 1e-6), both regions carrying load.
#[test]
fn two_contact_regions_share_the_wheel_load() {
    let d = tmp("two");
    let case = write_case(
        &d,
        "two.toml",
        &mbench(
            "6.25 mm",
            "left",
            "",
            "\n[geometry]\ntwo_point_tolerance = \"0.05 mm\"\n",
        ),
    );
    let (o, d1) = run_out("two-run", &["contact", case.to_str().unwrap(), "--json"]);
    let v = json(&o);
    let out = d1.join("out");
    for file in ["pressure_1.svg", "pressure_2.svg", "traction_1.svg", "traction_2.svg"] {
        assert!(out.join(file).exists(), "{file}");
    }
    std::fs::remove_dir_all(&d1).unwrap();
    std::fs::remove_dir_all(&d).unwrap();
    let patches = v.as_array().unwrap();
    assert_eq!(patches.len(), 2, "{v}");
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
