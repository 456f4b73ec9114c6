//! `wheelrail hertz CASE.toml`: exact Hertz contact and Kalker's linear creep coefficients.

use crate::case::CaseFile;
use crate::commands::contact::PLAUSIBLE_PRESSURE_RATIO;
use crate::output::{csv_string, say, Outputs};
use crate::plot::{panel_svg, Panel, Series};
use crate::CommonArgs;
use anyhow::{bail, Context, Result};
use serde::Serialize;
use std::path::Path;
use wheelrail_contact::{CreepMatrix, HertzError, HertzGeometry, HertzSolution, KalkerCoefficients};
use wheelrail_core::fmt::Sig;
use wheelrail_core::{Dimension, MaterialPair};

/// A validated `[hertz]` case in SI.
pub struct HertzCase {
    pub title: Option<String>,
    pub geometry: HertzGeometry,
    pub normal_load: f64,
    pub materials: MaterialPair,
    /// the keys the contact geometry came from, for messages
    pub geometry_keys: &'static str,
}

/// Kalker's coefficients and the creep-force matrix, as `--json` prints them under `kalker`.
#[derive(Serialize)]
pub struct KalkerOut {
    #[serde(flatten)]
    pub coefficients: KalkerCoefficients,
    #[serde(flatten)]
    pub matrix: CreepMatrix,
    /// the combined Poisson's ratio the coefficients were taken at
    pub nu: f64,
    /// the combined shear modulus G \[Pa\]
    pub g_modulus: f64,
}

/// What `--json` prints.
#[derive(Serialize)]
pub struct HertzOut {
    pub title: Option<String>,
    /// A [1/m]
    pub curvature_a: f64,
    /// B [1/m]
    pub curvature_b: f64,
    /// N \[N\]
    pub normal_load: f64,
    #[serde(flatten)]
    pub hertz: HertzSolution,
    pub kalker: KalkerOut,
}

/// Reads and validates the `[hertz]` section.
pub fn load_case(case: &CaseFile) -> Result<HertzCase> {
    let Some(h) = case.raw.hertz.as_ref() else {
        bail!("{}: no [hertz] section (see docs/case-files.md)", case.path.display());
    };
    let normal_load = case.positive("hertz", "normal_load", &h.normal_load, Dimension::Force)?;
    let geometry = match (&h.body1, &h.body2, &h.curvature_a, &h.curvature_b) {
        (Some(b1), Some(b2), None, None) => {
            let r = |key: &str, raw| case.quantity("hertz", key, raw, Dimension::Length);
            let (r1, r1p) = (
                r("body1.radius_rolling", &b1.radius_rolling)?,
                r("body1.radius_lateral", &b1.radius_lateral)?,
            );
            let (r2, r2p) = (
                r("body2.radius_rolling", &b2.radius_rolling)?,
                r("body2.radius_lateral", &b2.radius_lateral)?,
            );
            for (key, v) in [
                ("body1.radius_rolling", r1),
                ("body1.radius_lateral", r1p),
                ("body2.radius_rolling", r2),
                ("body2.radius_lateral", r2p),
            ] {
                if v == 0.0 {
                    bail!(
                        "{}: a radius of zero is not a surface (use inf for flat)",
                        case.at("hertz", key)
                    );
                }
            }
            HertzGeometry::from_radii(r1, r1p, r2, r2p)
        }
        (None, None, Some(a), Some(b)) => HertzGeometry::new(
            case.quantity("hertz", "curvature_a", a, Dimension::InverseLength)?,
            case.quantity("hertz", "curvature_b", b, Dimension::InverseLength)?,
        ),
        _ => bail!(
            "{}: give either body1 and body2 (radii) or curvature_a and curvature_b, not a mixture",
            case.at("hertz", "body1/body2/curvature_a/curvature_b")
        ),
    };
    let geometry_keys = if h.body1.is_some() {
        "body1 / body2 radii (A = (1/R1 + 1/R2)/2, B = (1/R1' + 1/R2')/2)"
    } else {
        "curvature_a / curvature_b"
    };
    Ok(HertzCase {
        title: case.raw.title.clone(),
        geometry_keys,
        geometry,
        normal_load,
        materials: case.materials()?,
    })
}

/// Solves a validated case.
pub fn solve(case: &HertzCase) -> Result<HertzOut> {
    let hertz = HertzSolution::solve(&case.geometry, case.normal_load, &case.materials)?;
    let nu = case.materials.combined_poisson_ratio();
    let coefficients = KalkerCoefficients::from_semi_axes(hertz.a, hertz.b, nu)?;
    let matrix = CreepMatrix::from_hertz(&hertz, &case.materials)?;
    Ok(HertzOut {
        title: case.title.clone(),
        curvature_a: case.geometry.a_curv,
        curvature_b: case.geometry.b_curv,
        normal_load: case.normal_load,
        hertz,
        kalker: KalkerOut {
            coefficients,
            matrix,
            nu,
            g_modulus: case.materials.combined_shear_modulus(),
        },
    })
}

/// The elliptic pressure p0 √(1 − u²) along an axis of semi-axis `semi`
/// \[m, Pa\] as (position \[mm\], pressure \[MPa\]), at u = −cos(πk/200):
/// points crowd toward the edges ±semi, where the pressure falls with
/// infinite slope (uniform points left a vertical drop from 0.14 p0 to 0).
pub fn elliptic_profile(p0: f64, semi: f64) -> Vec<(f64, f64)> {
    let n = 200;
    (0..=n)
        .map(|k| {
            let u = -(std::f64::consts::PI * k as f64 / n as f64).cos();
            (u * semi * 1e3, p0 * (1.0 - u * u).max(0.0).sqrt() / 1e6)
        })
        .collect()
}

/// The elliptic pressure p = p0 √(1 − x²/a² − y²/b²) along both axes (Moas 1987, section 4.4).
pub fn pressure_panel(h: &HertzSolution) -> Panel {
    let along = |semi: f64| elliptic_profile(h.p0, semi);
    Panel {
        title: format!(
            "Hertz pressure: a = {:.4} mm, b = {:.4} mm, p0 = {:.1} MPa",
            h.a * 1e3,
            h.b * 1e3,
            h.p0 / 1e6
        ),
        x_label: "position along the axis [mm]".into(),
        y_label: "pressure [MPa]".into(),
        series: vec![
            Series::line("along x (rolling, y = 0)", along(h.a)),
            Series::line("along y (lateral, x = 0)", along(h.b)),
        ],
    }
}

/// Every result is finite: a load far beyond any wheel's (1e300 N)
/// overflows a, p0, the approach or the creep matrix (f22 ∝ c⁴); refused
/// rather than printed as inf.
fn finite(out: &HertzOut) -> Result<()> {
    let (hertz, matrix) = (&out.hertz, &out.kalker.matrix);
    let results = [
        ("a", hertz.a),
        ("b", hertz.b),
        ("p0", hertz.p0),
        ("approach", hertz.approach),
        ("tau_max", hertz.tau_max),
        ("tau_oct", hertz.tau_oct_max),
        ("f11", matrix.f11),
        ("f12", matrix.f12),
        ("f22", matrix.f22.unwrap_or(0.0)),
        ("f33", matrix.f33),
    ];
    if let Some((name, value)) = results.iter().find(|r| !r.1.is_finite()) {
        anyhow::bail!(
            "the normal load {} N makes {name} = {} (the Hertz solution overflows); a wheel/rail load lies between about 1e3 and 1e6 N",
            Sig(out.normal_load),
            Sig(*value)
        );
    }
    Ok(())
}

pub fn run(path: &Path, common: &CommonArgs) -> Result<()> {
    let case = CaseFile::load(path)?;
    let hertz_case = load_case(&case)?;
    let out = solve(&hertz_case).map_err(|e| {
        // an ellipse out of range comes from the load as much as from the radii
        let keys = if matches!(e.downcast_ref(), Some(HertzError::OutOfRange { .. })) {
            format!("normal_load, {}", hertz_case.geometry_keys)
        } else {
            hertz_case.geometry_keys.to_string()
        };
        e.context(case.at("hertz", &keys))
    })?;
    finite(&out).with_context(|| case.at("hertz", "normal_load"))?;
    crate::output::check_finite(&format!("{}: the Hertz solution", path.display()), &out)?;
    let g = out.kalker.g_modulus;
    if out.hertz.p0 > PLAUSIBLE_PRESSURE_RATIO * g {
        eprintln!(
            "warning: {}: p0 = {:.4e} Pa is {:.3e} G (G = {g:.4e} Pa), above the {PLAUSIBLE_PRESSURE_RATIO} G of small-strain elastic contact (Hertz's theory): the load is implausible for these bodies",
            case.at("hertz", "normal_load"),
            out.hertz.p0,
            out.hertz.p0 / g
        );
    }
    let written = {
        let dir = common.out_dir(&path.to_string_lossy());
        let h = &out.hertz;
        let k = &out.kalker;
        let mut files = Outputs::default();
        let header = [
            "a_m",
            "b_m",
            "c_m",
            "p0_pa",
            "approach_m",
            "tau_max_pa",
            "z_tau_max_m",
            "tau_oct_max_pa",
            "z_tau_oct_max_m",
            "e_star_pa",
            "g",
            "c11",
            "c22",
            "c23",
            "c33",
            "f11_n",
            "f12_nm",
            "f22_nm2",
            "f33_n",
        ];
        let row = vec![
            h.a,
            h.b,
            h.c,
            h.p0,
            h.approach,
            h.tau_max,
            h.z_tau_max,
            h.tau_oct_max,
            h.z_tau_oct_max,
            h.e_star,
            h.g,
            k.coefficients.c11,
            k.coefficients.c22,
            k.coefficients.c23,
            k.coefficients.c33.unwrap_or(f64::NAN),
            k.matrix.f11,
            k.matrix.f12,
            k.matrix.f22.unwrap_or(f64::NAN),
            k.matrix.f33,
        ];
        files.add("hertz.csv", csv_string(&header, &[row])?);
        files.add("hertz_pressure.svg", panel_svg(&pressure_panel(h), 800, 450)?);
        files.write(&dir)?
    };
    if common.json {
        say(serde_json::to_string_pretty(&out)?);
    } else {
        print_text(&out);
    }
    written.tell(common.json);
    Ok(())
}

fn print_text(o: &HertzOut) {
    let h = &o.hertz;
    let k = &o.kalker;
    if let Some(t) = &o.title {
        say(t);
    }
    say(format!(
        "A = {} 1/m, B = {} 1/m, N = {} N, E* = {} Pa",
        g(o.curvature_a),
        g(o.curvature_b),
        g(o.normal_load),
        g(h.e_star)
    ));
    say(format!("a        = {} m   (rolling direction)", g(h.a)));
    say(format!("b        = {} m   (lateral)", g(h.b)));
    say(format!("c = √ab  = {} m,  g = a/b = {:.6}", g(h.c), h.g));
    say(format!("p0       = {} Pa", g(h.p0)));
    say(format!("approach = {} m", g(h.approach)));
    say(format!(
        "tau_max  = {} Pa at depth {} m (in the wheel, body 1)",
        g(h.tau_max),
        g(h.z_tau_max)
    ));
    say(format!(
        "tau_oct  = {} Pa at depth {} m (in the wheel, body 1)",
        g(h.tau_oct_max),
        g(h.z_tau_oct_max)
    ));
    let c33 = k
        .coefficients
        .c33
        .map(|v| format!("{v:.4}"))
        .unwrap_or_else(|| "not available".into());
    say(format!(
        "Kalker (nu = {:.4}): C11 = {:.4}, C22 = {:.4}, C23 = {:.4}, C33 = {}",
        k.nu, k.coefficients.c11, k.coefficients.c22, k.coefficients.c23, c33
    ));
    let f22 = k
        .matrix
        .f22
        .map(|v| format!("{} N m²", g(v)))
        .unwrap_or_else(|| "not available".into());
    say(format!(
        "creep matrix (force on the wheel = −f·creepage): f11 = {} N, f12 = {} N m, f22 = {}, f33 = {} N",
        g(k.matrix.f11),
        g(k.matrix.f12),
        f22,
        g(k.matrix.f33)
    ));
    if k.coefficients.c33.is_none() {
        say("C33 and f22 have no source in our reference table; they will come from the exact half-space solver.");
    }
}

/// Six significant digits, with an exponent only where it helps.
fn g(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 || (0.1..1e6).contains(&a) {
        format!("{v:.6}")
    } else {
        format!("{v:.6e}")
    }
}
