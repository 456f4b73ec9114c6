//! The `hertz` study (`wheelrail hertz CASE.toml`): exact Hertz contact and
//! Kalker's linear creep coefficients.

use crate::case::CaseFile;
use crate::contact::PLAUSIBLE_PRESSURE_RATIO;
use anyhow::{bail, Context, Result};
use serde::Serialize;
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

/// The whole study of a case file: validation, the solve (its errors named
/// by the keys they come from), the finiteness check and the plausibility
/// warning; what `wheelrail hertz --json` prints.
pub fn study(case: &CaseFile) -> Result<HertzOut> {
    solve_checked(case, &load_case(case)?)
}

/// [`solve`] with its errors named by key, the finiteness check and the
/// warning of [`study`], on a case already validated.
pub fn solve_checked(case: &CaseFile, hertz_case: &HertzCase) -> Result<HertzOut> {
    let out = solve(hertz_case).map_err(|e| {
        // an ellipse out of range comes from the load as much as from the radii
        let keys = if matches!(e.downcast_ref(), Some(HertzError::OutOfRange { .. })) {
            format!("normal_load, {}", hertz_case.geometry_keys)
        } else {
            hertz_case.geometry_keys.to_string()
        };
        e.context(case.at("hertz", &keys))
    })?;
    finite(&out).with_context(|| case.at("hertz", "normal_load"))?;
    crate::finite::check_finite(&format!("{}: the Hertz solution", case.path.display()), &out)?;
    let g = out.kalker.g_modulus;
    if out.hertz.p0 > PLAUSIBLE_PRESSURE_RATIO * g {
        crate::warn::emit(format!(
            "{}: p0 = {:.4e} Pa is {:.3e} G (G = {g:.4e} Pa), above the {PLAUSIBLE_PRESSURE_RATIO} G of small-strain elastic contact (Hertz's theory): the load is implausible for these bodies",
            case.at("hertz", "normal_load"),
            out.hertz.p0,
            out.hertz.p0 / g
        ));
    }
    Ok(out)
}
