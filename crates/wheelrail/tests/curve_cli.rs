//! End-to-end tests of `wheelrail curve`: the shipped curving examples run,
//! `--json` has the keys issue #4 specifies, converged points meet the
//! solver's residual tolerance, bad cases exit 1 naming the file and key and
//! write nothing, and a left-hand curve mirrors a right-hand one.

mod common;

use common::{json, repo, run};
use std::path::{Path, PathBuf};

fn tmp(name: &str) -> PathBuf {
    common::tmp("curve", name)
}

/// The solver's residual tolerance on the scaled residuals (forces / W,
/// moments / (W a)): `NewtonOptions::default().residual_tolerance`, 1e-9.
const RESIDUAL_TOLERANCE: f64 = 1e-9;

/// A shipped example with its `[curving.sweep] points` replaced (fewer
/// points keep the debug-build tests fast) and optionally more text
/// substitutions; written next to a copy of nothing else: profile paths are
/// made absolute.
fn example_variant(dir: &Path, name: &str, points: usize, subs: &[(&str, &str)]) -> PathBuf {
    let text = std::fs::read_to_string(repo().join("examples").join(name)).unwrap();
    let profiles = repo().join("data/profiles");
    let mut text = text.replace("../data/profiles", profiles.to_str().unwrap());
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    let mut in_sweep = false;
    for l in lines.iter_mut() {
        if l.starts_with('[') {
            in_sweep = l.trim() == "[curving.sweep]";
        }
        if in_sweep && l.starts_with("points") {
            *l = format!("points = {points}");
        }
    }
    text = lines.join("\n") + "\n";
    for (a, b) in subs {
        assert!(text.contains(a), "{a} not in {name}");
        text = text.replacen(a, b, 1);
    }
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

/// Every key issue #4 fixes for one point, and the rules it states: SI
/// numbers, `kind` = flange exactly when the contact angle exceeds 45°,
/// `two_point` when a wheel has two contacts.
fn check_point(p: &serde_json::Value) {
    for k in ["speed", "cant_deficiency"] {
        assert!(p[k].is_number(), "missing {k}: {p}");
    }
    assert!(p["radius"].is_number() || p["radius"].is_null(), "radius: {p}");
    for k in ["converged", "two_point"] {
        assert!(p[k].is_boolean(), "missing {k}: {p}");
    }
    assert!(p["contacts"].is_array(), "contacts: {p}");
    if !p["converged"].as_bool().unwrap() {
        assert!(p["reason"].is_string(), "a failed point says why: {p}");
        return;
    }
    for k in ["x", "yaw", "spin_change", "residual_max"] {
        assert!(p[k].is_number(), "missing {k}: {p}");
    }
    assert!(p["regime"].is_string(), "regime: {p}");
    let r = p["residual_max"].as_f64().unwrap();
    assert!(r < RESIDUAL_TOLERANCE, "converged point above the tolerance: {r:e}");
    let contacts = p["contacts"].as_array().unwrap();
    assert!(contacts.len() >= 2, "one contact per wheel at least: {p}");
    let mut per_wheel = [0, 0];
    for c in contacts {
        for k in ["n", "fx", "fy", "mz", "delta"] {
            assert!(c[k].is_number(), "contact key {k}: {c}");
        }
        let wheel = c["wheel"].as_str().unwrap();
        assert!(wheel == "left" || wheel == "right", "{c}");
        per_wheel[usize::from(wheel == "right")] += 1;
        let delta = c["delta"].as_f64().unwrap();
        let expected = if delta > 45f64.to_radians() { "flange" } else { "tread" };
        assert_eq!(c["kind"], expected, "{c}");
        assert!(c["n"].as_f64().unwrap() >= 0.0, "compressive normal force: {c}");
    }
    assert_eq!(
        p["two_point"].as_bool().unwrap(),
        per_wheel.contains(&2),
        "two_point means a wheel with two contacts: {p}"
    );
}

/// The load case of an example, to recompute its force balance: W \[N\],
/// φ_SE \[rad\], the curve sign s_c (+1 right-hand).
struct Load {
    w: f64,
    superelevation: f64,
    s_c: f64,
}

/// Standard gravity, the g of the case files (docs/case-files.md).
const G: f64 = 9.80665;

/// Recomputes the lateral and vertical force balance of a converged point
/// from its printed contacts, independently of the solver's bookkeeping,
/// with the equations of docs/curving.md (Moas 1987 eqs 3.41–3.42 / 3.47–3.48
/// in our frames): each contact plane is tilted by ε = roll + σδ (σ = +1
/// left, −1 right); its force on the wheelset in the track frame is
/// F_y = Fy cos ε − N sin ε, F_z = Fy sin ε + N cos ε; then
/// Σ F_y + s_c (W/g)(V²/R cos φ_SE − g sin φ_SE) = 0 and
/// Σ F_z − (W/g)(g cos φ_SE + V²/R sin φ_SE) = 0 (exact in the cant; the
/// thesis' forms `s_c W φ_D` and `(W/g)(g + V² φ_SE / R)` are their first
/// order).
/// Returns both residuals over W.
fn force_balance(p: &serde_json::Value, load: &Load) -> [f64; 2] {
    let f = |v: &serde_json::Value, k: &str| v[k].as_f64().unwrap();
    let roll = f(p, "roll");
    let (mut fy_sum, mut fz_sum) = (0.0, 0.0);
    for c in p["contacts"].as_array().unwrap() {
        let sigma = if c["wheel"] == "left" { 1.0 } else { -1.0 };
        let eps = roll + sigma * f(c, "delta");
        fy_sum += f(c, "fy") * eps.cos() - f(c, "n") * eps.sin();
        fz_sum += f(c, "fy") * eps.sin() + f(c, "n") * eps.cos();
    }
    let (v, r) = (f(p, "speed"), p["radius"].as_f64().unwrap_or(f64::INFINITY));
    let phi_d = v * v / (r * G) - load.superelevation;
    assert!((phi_d - f(p, "cant_deficiency")).abs() < 1e-12, "φ_D = V²/(Rg) − φ_SE");
    let m = load.w / G;
    // body forces in the canted track frame, exact in the cant: centrifugal
    // V²/R along the horizontal outward, gravity down
    let (s_se, c_se) = load.superelevation.sin_cos();
    let v2r = v * v / r;
    [
        (fy_sum + load.s_c * m * (v2r * c_se - G * s_se)) / load.w,
        (fz_sum - m * (G * c_se + v2r * s_se)) / load.w,
    ]
}

/// Each shipped curving example runs (at its own points) and writes the CSV
/// and the plots; every point has the specified keys; every converged point
/// meets the residual tolerance; the CSV has one row per point.
#[test]
fn shipped_curving_examples_run_and_have_the_specified_keys() {
    let d = tmp("examples");
    // 7000 lbf = 7000 × 4.448 221 615 260 5 N (exact pound-force); 100 mm cant over 1500 mm
    let thesis = Load {
        w: 7000.0 * 4.448_221_615_260_5,
        superelevation: 0.2264,
        s_c: 1.0,
    };
    let mbench = Load {
        w: 160e3,
        superelevation: (100.0f64 / 1500.0).asin(),
        s_c: 1.0,
    };
    for (name, load) in [
        ("thesis_curving_speed.toml", &thesis),
        ("thesis_curving_radius.toml", &thesis),
        ("mbench_curving.toml", &mbench),
        ("mbench_curving_fem.toml", &mbench),
    ] {
        let out = d.join(name);
        let path = repo().join("examples").join(name);
        let v = json(&run(&[
            "curve",
            path.to_str().unwrap(),
            "--json",
            "--out",
            out.to_str().unwrap(),
        ]));
        let arr = v.as_array().expect("an array, one object per point");
        assert!(arr.len() >= 2, "{name}: a sweep");
        arr.iter().for_each(check_point);
        for p in arr.iter().filter(|p| p["converged"] == true) {
            let [lateral, vertical] = force_balance(p, load);
            assert!(
                lateral.abs() < 1e-8 && vertical.abs() < 1e-8,
                "{name}: force balance recomputed from the output: lateral {lateral:e}, vertical {vertical:e} (of W)"
            );
        }
        let converged = arr.iter().filter(|p| p["converged"] == true).count();
        assert!(converged > 0, "{name}: no point converged");
        let csv = std::fs::read_to_string(out.join("curve.csv")).unwrap();
        assert_eq!(csv.lines().count(), 1 + arr.len(), "{name}: header + one row per point");
        let header = csv.lines().next().unwrap();
        for col in [
            "speed_m_s",
            "radius_m",
            "cant_deficiency_rad",
            "x_m",
            "yaw_rad",
            "spin_change_rad_s",
            "regime",
            "converged",
            "residual_max",
            "left1_n_n",
            "left1_fx_n",
            "left1_fy_n",
            "left1_mz_nm",
            "left1_delta_rad",
            "left_l_over_v",
            "left_nadal_limit",
            "left1_wear_n",
        ] {
            assert!(header.split(',').any(|h| h == col), "{name}: CSV column {col}");
        }
        assert!(!csv.contains("NaN"), "{name}: no NaN in the CSV");
        for f in ["curve.svg", "curve_spin.svg", "curve_normal.svg", "curve_lv.svg"] {
            assert!(out.join(f).metadata().unwrap().len() > 1000, "{name}: {f}");
        }
    }
    std::fs::remove_dir_all(&d).unwrap();
}

/// Mirror symmetry (docs/conventions.md): the thesis wheelset and track are
/// the same profiles on both sides, so the left-hand curve's solution is the
/// right-hand one reflected in the x–z plane: lateral shift and yaw change
/// sign, the spin change and the cant deficiency do not, and the wheels'
/// normal loads swap. Tolerances: 1 µm / 1 µrad (the contact table's jumps
/// are bisected to 1 µm) and 1e-4 relative for forces.
#[test]
fn left_hand_curve_mirrors_the_right_hand_one() {
    let d = tmp("mirror");
    let right = example_variant(&d, "thesis_curving_radius.toml", 5, &[]);
    let text = std::fs::read_to_string(&right).unwrap();
    let left = d.join("left.toml");
    std::fs::write(&left, text.replace("direction = \"right\"", "direction = \"left\"")).unwrap();
    let out = d.join("out");
    let r = json(&run(&[
        "curve",
        right.to_str().unwrap(),
        "--json",
        "--out",
        out.to_str().unwrap(),
    ]));
    let l = json(&run(&[
        "curve",
        left.to_str().unwrap(),
        "--json",
        "--out",
        out.to_str().unwrap(),
    ]));
    let (r, l) = (r.as_array().unwrap(), l.as_array().unwrap());
    assert_eq!(r.len(), 5);
    let mut flange_points = 0;
    for (a, b) in r.iter().zip(l) {
        assert_eq!(a["converged"], true, "{a}");
        assert_eq!(b["converged"], true, "{b}");
        let f = |v: &serde_json::Value, k: &str| v[k].as_f64().unwrap();
        assert_eq!(f(a, "cant_deficiency"), f(b, "cant_deficiency"));
        assert!((f(a, "x") + f(b, "x")).abs() < 1e-6, "x {} vs {}", f(a, "x"), f(b, "x"));
        assert!(
            (f(a, "yaw") + f(b, "yaw")).abs() < 1e-6,
            "yaw {} vs {}",
            f(a, "yaw"),
            f(b, "yaw")
        );
        let spin = f(a, "spin_change");
        assert!(
            (spin - f(b, "spin_change")).abs() < 1e-4 * spin.abs().max(1e-3),
            "spin change"
        );
        assert_eq!(a["regime"], b["regime"]);
        let n_of = |v: &serde_json::Value, wheel: &str| -> f64 {
            v["contacts"]
                .as_array()
                .unwrap()
                .iter()
                .filter(|c| c["wheel"] == wheel)
                .map(|c| c["n"].as_f64().unwrap())
                .sum()
        };
        for (wa, wb) in [("left", "right"), ("right", "left")] {
            let (na, nb) = (n_of(a, wa), n_of(b, wb));
            assert!((na - nb).abs() < 1e-4 * na, "{wa} {na} vs {wb} {nb}");
        }
        if a["regime"] == "flange" {
            flange_points += 1;
            // the right-hand curve flanges on the left wheel, the left-hand one on the right
            let flange_wheel = |v: &serde_json::Value| -> String {
                v["contacts"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .find(|c| c["kind"] == "flange")
                    .map(|c| c["wheel"].as_str().unwrap().to_string())
                    .unwrap()
            };
            assert_eq!(flange_wheel(a), "left");
            assert_eq!(flange_wheel(b), "right");
        }
    }
    assert!(flange_points > 0, "the 5-point radius sweep reaches flange contact");
    std::fs::remove_dir_all(&d).unwrap();
}

fn fails_with(args: &[&str], needles: &[&str]) {
    common::fails_with(args, &repo(), needles)
}

/// Bad cases exit with status 1, name the file and the `[section] key`,
/// and write nothing.
#[test]
fn bad_curving_cases_name_the_key_and_write_nothing() {
    let d = tmp("bad");
    let out = d.join("out");
    let base = "thesis_curving_speed.toml";
    for (file, subs, needles) in [
        (
            "typo.toml",
            vec![("friction = 0.65", "friction = 0.65\nspede = \"75 ft/s\"")],
            vec!["typo.toml", "spede"],
        ),
        (
            "unit.toml",
            vec![("radius = \"2500 ft\"", "radius = \"2500 ft/s\"")],
            vec!["unit.toml", "[curving] radius", "length"],
        ),
        (
            "negative.toml",
            vec![("radius = \"2500 ft\"", "radius = \"-2500 ft\"")],
            vec!["negative.toml", "[curving] radius", "positive"],
        ),
        (
            "both_cants.toml",
            vec![(
                "superelevation = \"0.2264 rad\"",
                "superelevation = \"0.2264 rad\"\ncant = \"6 in\"",
            )],
            vec!["both_cants.toml", "[curving] superelevation / cant"],
        ),
        (
            "swept_and_fixed.toml",
            vec![("radius = \"2500 ft\"", "radius = \"2500 ft\"\nspeed = \"75 ft/s\"")],
            vec!["swept_and_fixed.toml", "[curving] speed", "swept"],
        ),
        (
            "model.toml",
            vec![("model = \"heuristic\"", "model = \"hueristic\"")],
            vec!["model.toml", "[curving] model", "hueristic", "heuristic"],
        ),
        (
            "variable.toml",
            vec![("variable = \"speed\"", "variable = \"velocity\"")],
            vec!["variable.toml", "[curving.sweep] variable", "velocity"],
        ),
        (
            "ignored_fastsim.toml",
            vec![("[curving.sweep]", "[curving.fastsim]\nnx = 10\n\n[curving.sweep]")],
            vec!["ignored_fastsim.toml", "[curving.fastsim]", "ignored"],
        ),
        (
            "load.toml",
            vec![(
                "axle_load = \"7000 lbf\"",
                "axle_load = \"7000 lbf\"\nwheelset_mass = \"3 t\"",
            )],
            vec!["load.toml", "[curving] axle_load / wheelset_mass"],
        ),
        (
            "creep_section.toml",
            vec![("[curving]", "[creep]\nfriction = 0.3\n\n[curving]")],
            vec!["creep_section.toml", "[creep]", "not used"],
        ),
    ] {
        let path = example_variant(&d, base, 3, &subs);
        let path2 = d.join(file);
        std::fs::rename(&path, &path2).unwrap();
        fails_with(
            &["curve", path2.to_str().unwrap(), "--out", out.to_str().unwrap()],
            &needles,
        );
        assert!(!out.exists(), "{file}: nothing may be written on error");
    }
    std::fs::remove_dir_all(&d).unwrap();
}

/// Exit-status policy: when no point converges (here: one Newton iteration
/// allowed, far too few from the centred start), the run exits 1 and
/// writes nothing.
#[test]
fn a_run_where_no_point_converges_exits_1_and_writes_nothing() {
    let d = tmp("none");
    let out = d.join("out");
    let path = example_variant(
        &d,
        "thesis_curving_speed.toml",
        2,
        &[(
            "[curving.sweep]",
            "[curving.solver]\nmax_iterations = 1\n\n[curving.sweep]",
        )],
    );
    fails_with(
        &["curve", path.to_str().unwrap(), "--out", out.to_str().unwrap()],
        &["no operating point converged"],
    );
    assert!(!out.exists());
    std::fs::remove_dir_all(&d).unwrap();
}

/// Exit-status policy for a partial failure: a contact table that ends at
/// 9 mm, inside the flange-contact shift (12.8 mm), cannot hold the
/// wheelset on the sharper curves of the radius sweep. With a minority of
/// failed points (the sweep 4000 … 2000 ft: a free wheelset runs near its
/// pure-rolling line, Δr = 2 a r0 / R, so x grows as R falls and passes
/// the table's 9 mm before 2000 ft) the run exits 0, warns about the
/// table and about each failed point on stderr, and keeps the failed
/// points in the output with `converged = false`, a reason and null
/// numbers. The first point (R = 4000 ft) rests near x = 5 mm (pure
/// rolling: Δr = 2 a r0 / R = 0.52 mm), inside the table.
#[test]
fn a_partial_failure_exits_0_with_warnings_and_keeps_the_failed_points() {
    let d = tmp("partial");
    let out = d.join("out");
    let path = example_variant(
        &d,
        "thesis_curving_radius.toml",
        6,
        &[
            ("shift_max = \"16 mm\"", "shift_max = \"9 mm\""),
            ("to = \"400 ft\"", "to = \"2000 ft\""),
        ],
    );
    let o = run(&[
        "curve",
        path.to_str().unwrap(),
        "--json",
        "--out",
        out.to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&o.stderr).to_string();
    let v = json(&o);
    let arr = v.as_array().unwrap();
    assert_eq!(arr.len(), 6);
    assert!(err.contains("[geometry] shift_max"), "{err}");
    assert_eq!(arr[0]["converged"], true, "{}", arr[0]);
    let failed: Vec<&serde_json::Value> = arr.iter().filter(|p| p["converged"] == false).collect();
    assert!(
        !failed.is_empty() && arr[5]["converged"] == false,
        "the sharpest curve cannot be held"
    );
    assert_eq!(err.matches(") did not converge: ").count(), failed.len(), "{err}");
    assert!(
        2 * failed.len() < arr.len(),
        "a minority of failed points: {}",
        failed.len()
    );
    for p in failed {
        check_point(p);
        assert!(p["x"].is_null() && p["yaw"].is_null(), "{p}");
    }
    let csv = std::fs::read_to_string(out.join("curve.csv")).unwrap();
    assert_eq!(csv.lines().count(), 7);
    assert!(!csv.contains("NaN"));
    std::fs::remove_dir_all(&d).unwrap();
}

/// The shipped speed example (2 points) with another creep model and its
/// section, run with `--json`.
fn run_with_model(d: &Path, name: &str, model: &str, section: &str) -> serde_json::Value {
    let path = example_variant(
        d,
        "thesis_curving_speed.toml",
        2,
        &[
            ("model = \"heuristic\"", &format!("model = \"{model}\"")),
            ("[curving.sweep]", &format!("{section}\n[curving.sweep]")),
        ],
    );
    let renamed = d.join(name);
    std::fs::rename(&path, &renamed).unwrap();
    let out = d.join(format!("{name}.out"));
    json(&run(&[
        "curve",
        renamed.to_str().unwrap(),
        "--json",
        "--out",
        out.to_str().unwrap(),
    ]))
}

/// `[curving.fastsim] bound` / `weighting` and `[curving.exact]
/// spin_offset` reach the creep model. Second method: every loaded contact
/// of a converged point is recomputed here with the model built directly
/// from the library with those options, on the patch the point reports
/// (a, b, N) and the example's steel (E = 30e6 psi = 30e6 × 4.4482216152605
/// N / (0.0254 m)², ν = 0.30, G = E/(2(1 + ν))); its Fx, Fy must be the
/// run's, and those of the model without the options must not (so the
/// options made a difference).
#[test]
fn curving_model_options_reach_the_creep_model() {
    use wheelrail_contact::creep::fastsim::{FlexibilityWeighting, TractionBound};
    use wheelrail_contact::creep::{CreepInput, CreepModel, Creepage, EllipticPatch, Fastsim, FastsimGrid};
    use wheelrail_contact::exact::model::Exact;

    let d = tmp("options");
    let e = 30e6 * 4.448_221_615_260_5 / (0.0254 * 0.0254);
    let (nu, g) = (0.30, e / (2.0 * 1.30));
    let fastsim = Fastsim::new(FastsimGrid { nx: 12, ny: 12 }).unwrap();
    let mut exact = Exact::new(10, 10).unwrap();
    let exact_plain = exact.clone();
    exact.tangential.spin_offset = 0.25;
    // (model, its section, the model with the options, the model without)
    type Case = (&'static str, &'static str, Box<dyn CreepModel>, Box<dyn CreepModel>);
    let cases: [Case; 2] = [
        (
            "fastsim",
            "[curving.fastsim]\nnx = 12\nny = 12\nbound = \"elliptic\"\nweighting = \"weighted\"\n",
            Box::new(
                fastsim
                    .with_bound(TractionBound::Elliptic)
                    .with_weighting(FlexibilityWeighting::Weighted),
            ),
            Box::new(fastsim),
        ),
        (
            "exact",
            "[curving.exact]\nnx = 10\nny = 10\nspin_offset = 0.25\n",
            Box::new(exact),
            Box::new(exact_plain),
        ),
    ];
    for (model, section, with, without) in cases {
        let v = run_with_model(&d, &format!("{model}.toml"), model, section);
        let mut checked = 0;
        let mut differs = false;
        for p in v.as_array().unwrap().iter().filter(|p| p["converged"] == true) {
            for c in p["contacts"].as_array().unwrap() {
                let f = |k: &str| c[k].as_f64().unwrap();
                if f("fx") == 0.0 && f("fy") == 0.0 {
                    continue; // unloaded
                }
                let patch = EllipticPatch::new(f("a"), f("b"), f("n"), g, nu).unwrap();
                let input = CreepInput::ellipse(patch, 0.65, Creepage::new(f("xi"), f("eta"), f("phi")));
                let ours = with.forces(&input).unwrap();
                let scale = 0.65 * f("n");
                for (got, want) in [(f("fx"), ours.fx), (f("fy"), ours.fy)] {
                    assert!((got - want).abs() <= 1e-7 * scale, "{model}: {got} vs {want} in {c}");
                }
                let other = without.forces(&input).unwrap();
                differs |= (other.fx - ours.fx).abs().max((other.fy - ours.fy).abs()) > 1e-4 * scale;
                checked += 1;
            }
        }
        assert!(checked >= 2, "{model}: {checked} contacts checked");
        assert!(differs, "{model}: the options changed nothing");
    }
    std::fs::remove_dir_all(&d).unwrap();
}

/// Polach's k_S ≤ k_A is one rule: `creep` and `curve` refuse k_s > k_a
/// with the same message after the key each names.
#[test]
fn polach_k_s_above_k_a_is_the_same_error_in_creep_and_curve() {
    let d = tmp("polach");
    let creep = d.join("creep.toml");
    std::fs::write(
        &creep,
        "[patch]\na = \"6 mm\"\nb = \"4 mm\"\nnormal_load = \"100 kN\"\n[creep]\nfriction = 0.3\nmodels = [\"polach\"]\n[creep.polach]\nk_a = 0.5\nk_s = 0.8\n",
    )
    .unwrap();
    let curve = example_variant(
        &d,
        "thesis_curving_speed.toml",
        2,
        &[
            ("model = \"heuristic\"", "model = \"polach\""),
            (
                "[curving.sweep]",
                "[curving.polach]\nk_a = 0.5\nk_s = 0.8\n\n[curving.sweep]",
            ),
        ],
    );
    let tail = |args: &[&str], key: &str| -> String {
        let o = common::bin().current_dir(&d).args(args).output().unwrap();
        assert_eq!(o.status.code(), Some(1));
        let err = String::from_utf8_lossy(&o.stderr).to_string();
        let at = err.find(key).unwrap_or_else(|| panic!("{key} not in {err}"));
        err[at + key.len()..].lines().next().unwrap().to_string()
    };
    let out = d.join("out");
    let a = tail(
        &["creep", creep.to_str().unwrap(), "--out", out.to_str().unwrap()],
        "[creep.polach] k_s",
    );
    let b = tail(
        &["curve", curve.to_str().unwrap(), "--out", out.to_str().unwrap()],
        "[curving.polach] k_s",
    );
    assert_eq!(a, b);
    assert!(a.contains("k_s <= k_a"), "{a}");
    assert!(!out.exists());
    std::fs::remove_dir_all(&d).unwrap();
}

/// curve_on_profile_patches
///
/// Source: equilibrium recomputed from the printed numbers (a second
/// method: the vertical equation of docs/curving.md §5 without cant,
/// Σ (Fy sin ε + N cos ε) = W with ε = roll + σ δ per contact, evaluated
/// here from the JSON's N, Fy, δ and roll), and the model rule of
/// docs/case-files.md (`contact_patch = "profiles"` needs `model = "exact"`).
/// Goal: `examples/mbench_curving_profiles.toml` on 2 points (R = 1000 and
/// 400 m) converges; every loaded contact reports `patch = "profiles"`, a
/// positive finite area and p_max, `a = b = 0`; the vertical equation holds
/// to 1e-6 W; `curve.csv` has the area and p_max columns; with another
/// model the case is refused naming `[curving] contact_patch`.
#[test]
fn curve_on_profile_patches() {
    let d = tmp("profile_patches");
    let case = example_variant(
        &d,
        "mbench_curving_profiles.toml",
        2,
        &[
            ("from = \"3000 m\"", "from = \"1000 m\""),
            ("to = \"150 m\"", "to = \"400 m\""),
        ],
    );
    let out = d.join("out");
    let v = json(&run(&[
        "curve",
        case.to_str().unwrap(),
        "--json",
        "--out",
        out.to_str().unwrap(),
    ]));
    let w = 137.8e3;
    let points = v.as_array().unwrap();
    assert_eq!(points.len(), 2);
    for p in points {
        assert_eq!(p["converged"], true, "{p}");
        let roll = p["roll"].as_f64().unwrap();
        let mut vertical = 0.0;
        for c in p["contacts"].as_array().unwrap() {
            let f = |k: &str| c[k].as_f64().unwrap();
            let sigma = if c["wheel"] == "left" { 1.0 } else { -1.0 };
            let eps = roll + sigma * f("delta");
            vertical += f("fy") * eps.sin() + f("n") * eps.cos();
            if f("n") > 0.0 {
                assert_eq!(c["patch"], "profiles");
                assert!(f("area") > 0.0 && f("area").is_finite(), "{c}");
                assert!(f("p_max") > 0.0 && f("p_max").is_finite(), "{c}");
                assert_eq!(f("a"), 0.0);
                assert_eq!(f("b"), 0.0);
            }
        }
        assert!((vertical - w).abs() < 1e-6 * w, "Σ F_z = {vertical} vs W = {w}");
    }
    let csv = std::fs::read_to_string(out.join("curve.csv")).unwrap();
    assert!(
        csv.lines().next().unwrap().contains("left1_area_m2"),
        "header: {}",
        csv.lines().next().unwrap()
    );
    assert!(csv.lines().next().unwrap().contains("left1_p_max_pa"));
    // another model cannot take a non-Hertzian patch
    let text = std::fs::read_to_string(&case)
        .unwrap()
        .replace("model = \"exact\"", "model = \"heuristic\"");
    let text = text.replace("[curving.exact]\nnx = 32\nny = 32\n", "");
    let bad = d.join("heuristic_profiles.toml");
    std::fs::write(&bad, text).unwrap();
    common::fails_with(
        &["curve", bad.to_str().unwrap()],
        &d,
        &["[curving] contact_patch", "only model = \"exact\""],
    );
    std::fs::remove_dir_all(&d).unwrap();
}

/// failed_points_are_reported_readably (issue #14)
///
/// Source: the message contract (README: a failure names what failed;
/// numbers with sensible precision). At R = 10 m (20 m/s, S1002/UIC60) no
/// steady state lies within the small-angle model: the run exits 1; every
/// line of stderr starts with "error:"; the out-of-range quantity is
/// printed with its sign (before: "|yaw| = -3.555e-1", a negative absolute
/// value) and no number carries more than 4 decimals of mantissa (before:
/// unlabelled 17-digit iterate vectors).
#[test]
fn failed_points_are_reported_readably() {
    let d = tmp("readable_failure");
    let case = example_variant(
        &d,
        "mbench_curving.toml",
        2,
        &[
            ("from = \"3000 m\"", "from = \"12 m\""),
            ("to = \"97 m\"", "to = \"10 m\""),
        ],
    );
    let o = run(&[
        "curve",
        case.to_str().unwrap(),
        "--out",
        d.join("out").to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    for line in err.lines().filter(|l| !l.trim().is_empty()) {
        assert!(
            line.starts_with("error:") || line.starts_with("warning:"),
            "line without prefix: {line}"
        );
    }
    assert!(!err.contains("| = -"), "a negative absolute value: {err}");
    // no mantissa with more than 6 digits after the point (4 printed, plus
    // speeds and radii printed to 4 and 3 decimals)
    let long_mantissa = err
        .split(|c: char| !(c.is_ascii_digit() || c == '.'))
        .any(|tok| tok.split_once('.').is_some_and(|(_, frac)| frac.len() > 6));
    assert!(!long_mantissa, "{err}");
    std::fs::remove_dir_all(&d).unwrap();
}

/// a_majority_of_failed_points_exits_1_and_keeps_the_output (issue #14)
///
/// Source: the exit-status rule (README, docs/case-files.md): `curve`
/// exits non-zero when more than half of a sweep's points fail, with the
/// output of the points that converged written. The table of
/// `a_partial_failure_exits_0_with_warnings_and_keeps_the_failed_points`
/// (ending at 9 mm, inside x_f = 12.8 mm) over the example's whole sweep
/// 4000 … 400 ft: a free wheelset follows its pure-rolling line
/// (Δr = 2 a r0 / R) past 9 mm on every curve sharper than about
/// 2000 ft, so only the first of 6 points can converge. Before: exit 0.
#[test]
fn a_majority_of_failed_points_exits_1_and_keeps_the_output() {
    let d = tmp("majority");
    let out = d.join("out");
    let path = example_variant(
        &d,
        "thesis_curving_radius.toml",
        6,
        &[("shift_max = \"16 mm\"", "shift_max = \"9 mm\"")],
    );
    let o = run(&[
        "curve",
        path.to_str().unwrap(),
        "--json",
        "--out",
        out.to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&o.stderr).to_string();
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    let last = err.lines().last().unwrap_or_default();
    assert!(
        last.starts_with("error:") && last.contains("more than half") && last.contains(out.to_str().unwrap()),
        "{err}"
    );
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("the points on stdout");
    let arr = v.as_array().unwrap();
    assert_eq!(arr.len(), 6);
    let failed = arr.iter().filter(|p| p["converged"] == false).count();
    assert!(2 * failed > arr.len() && failed < arr.len(), "{failed} of 6 failed");
    assert_eq!(arr[0]["converged"], true, "{}", arr[0]);
    let csv = std::fs::read_to_string(out.join("curve.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let col = header.iter().position(|h| *h == "converged").unwrap();
    let converged: Vec<&str> = csv.lines().skip(1).map(|l| l.split(',').nth(col).unwrap()).collect();
    assert_eq!(converged.len(), 6, "one row per point");
    assert_eq!(converged[0], "true", "the converged point is written");
    std::fs::remove_dir_all(&d).unwrap();
}

/// operating_points_outside_the_model_are_refused (issue #14)
///
/// Source: the operating range of docs/curving.md §7: V ≤ 200 m/s (above
/// the wheel-on-rail record of 159.7 m/s), R ≥ 2 × the gauge (below it
/// the curve asks the wheels for longitudinal creepages differing by more
/// than 0.49, beyond any rolling-radius difference within |ξ| ≤ 0.05),
/// |φ_D| < 0.5 rad (the small-angle bound). Before: a speed sweep to
/// 1e4 m/s or a radius sweep to 1 m on S1002/UIC60 (gauge 1.435 m) ran,
/// exit 0 with 1 of 20 points converged. Now each is refused before
/// solving, exit 1, naming the key that sets the offending value and the
/// allowed range, and nothing is written.
#[test]
fn operating_points_outside_the_model_are_refused() {
    let d = tmp("range");
    let out = d.join("out");
    for (file, subs, needles) in [
        (
            "speed_sweep.toml",
            vec![
                ("speed = \"12 m/s\"", "radius = \"500 m\""),
                ("variable = \"radius\"", "variable = \"speed\""),
                ("from = \"3000 m\"", "from = \"10 m/s\""),
                ("to = \"97 m\"", "to = \"1e4 m/s\""),
            ],
            vec!["[curving.sweep] to", "200 m/s"],
        ),
        (
            "radius_sweep.toml",
            vec![("to = \"97 m\"", "to = \"1 m\"")],
            vec!["[curving.sweep] to", "2.87 m", "gauge"],
        ),
        (
            "fixed_speed.toml",
            vec![("speed = \"12 m/s\"", "speed = \"300 m/s\"")],
            vec!["[curving] speed", "200 m/s"],
        ),
        (
            "cant_deficiency.toml",
            vec![("to = \"97 m\"", "to = \"20 m\"")],
            vec!["[curving.sweep] to", "φ_D", "< 0.5 rad"],
        ),
    ] {
        let path = example_variant(&d, "mbench_curving.toml", 20, &subs);
        let path2 = d.join(file);
        std::fs::rename(&path, &path2).unwrap();
        fails_with(
            &["curve", path2.to_str().unwrap(), "--out", out.to_str().unwrap()],
            &needles,
        );
        assert!(!out.exists(), "{file}: nothing may be written");
    }
    std::fs::remove_dir_all(&d).unwrap();
}

/// curving_on_fem_creep_forces_against_the_exact_theory
///
/// Source: a second creep model on the same sweep: the shipped table of
/// Kalker's exact theory (validated within 1 % of μN of the exact theory,
/// docs/contact.md §12) against the shipped table of the finite-element
/// bodies (`examples/mbench_curving_fem.toml`). The FE bodies' creep
/// forces differ from the half-space's by about a per cent (the finite
/// blocks, docs/fem.md; `wheelrail-fem/tests/fe_creep.rs`), so the curving
/// solutions may differ by a few per cent, not more.
/// Goal: every point converges with both; x and the yaw within 5 % of
/// their largest magnitude over the sweep (the yaw passes through a
/// minimum of 0.05 mrad between the tread and the flange regimes, where a
/// per-point ratio says nothing), and every contact's N within 2 % of the
/// largest N of the point.
#[test]
fn curving_on_fem_creep_forces_against_the_exact_theory() {
    let d = tmp("fem-vs-exact");
    let fem_case = repo().join("examples/mbench_curving_fem.toml");
    let text = std::fs::read_to_string(&fem_case)
        .unwrap()
        .replace("file = \"../data/tables/fem_hertz.wrct\"", "")
        .replace("[curving.table]", "");
    // built-in profiles (S1002, UIC60): the copy may live anywhere
    let exact_case = d.join("mbench_curving_exact_table.toml");
    std::fs::create_dir_all(&d).unwrap();
    std::fs::write(&exact_case, text).unwrap();
    let solve = |case: &Path, name: &str| {
        json(&run(&[
            "curve",
            case.to_str().unwrap(),
            "--json",
            "--out",
            d.join(name).to_str().unwrap(),
        ]))
    };
    let fem = solve(&fem_case, "fem");
    let exact = solve(&exact_case, "exact");
    let (fem, exact) = (fem.as_array().unwrap(), exact.as_array().unwrap());
    assert_eq!(fem.len(), exact.len());
    let g = |p: &serde_json::Value, k: &str| p[k].as_f64().unwrap();
    let largest = |k: &str| exact.iter().map(|p| g(p, k).abs()).fold(0.0, f64::max);
    let (x_max, yaw_max) = (largest("x"), largest("yaw"));
    let mut worst = [0.0f64; 3];
    for (f, e) in fem.iter().zip(exact) {
        assert_eq!(f["converged"], true, "fem: {}", f["reason"]);
        assert_eq!(e["converged"], true, "exact: {}", e["reason"]);
        worst[0] = worst[0].max((g(f, "x") - g(e, "x")).abs() / x_max);
        worst[1] = worst[1].max((g(f, "yaw") - g(e, "yaw")).abs() / yaw_max);
        let (fc, ec) = (f["contacts"].as_array().unwrap(), e["contacts"].as_array().unwrap());
        if fc.len() == ec.len() {
            let n_max = ec.iter().map(|c| c["n"].as_f64().unwrap()).fold(0.0, f64::max);
            for (a, b) in fc.iter().zip(ec) {
                worst[2] = worst[2].max((a["n"].as_f64().unwrap() - b["n"].as_f64().unwrap()).abs() / n_max);
            }
        }
    }
    eprintln!(
        "fem table vs exact table: x {:.2} %, yaw {:.2} %, N {:.2} %",
        100.0 * worst[0],
        100.0 * worst[1],
        100.0 * worst[2]
    );
    assert!(worst[0] <= 0.05 && worst[1] <= 0.05, "{worst:?}");
    assert!(worst[2] <= 0.02, "{worst:?}");
    let _ = std::fs::remove_dir_all(&d);
}
