//! The records of a run: one [`PointOut`] per operating point (what
//! `--json` prints) and `curve.csv`.

use crate::numbers::format_number;
use anyhow::{anyhow, Result};
use serde::Serialize;
use wheelrail_curving::{ContactKind, CurvingError, CurvingSolution, Operating, STANDARD_GRAVITY};
use wheelrail_geometry::Side;

/// One contact of a point, as `--json` prints it (SI; forces on the wheel).
#[derive(Clone, Debug, Serialize)]
pub struct ContactOut {
    /// "left" / "right"
    pub wheel: Side,
    /// "tread" / "flange" (contact angle above 45°)
    pub kind: ContactKind,
    /// N \[N\]
    pub n: f64,
    /// Fx \[N\]
    pub fx: f64,
    /// Fy \[N\]
    pub fy: f64,
    /// the spin moment used in the equations \[N·m\]
    pub mz: f64,
    /// the creep model's own Mz \[N·m\] (null when the model gives none)
    pub mz_model: Option<f64>,
    /// δ \[rad\]
    pub delta: f64,
    /// r \[m\]
    pub r: f64,
    /// lateral position in the track frame \[m\]
    pub y_track: f64,
    /// ξ, η [-], φ \[1/m\]
    pub xi: f64,
    pub eta: f64,
    pub phi: f64,
    /// Hertz semi-axes \[m\] (0 on a profile patch)
    pub a: f64,
    pub b: f64,
    /// the patch of the creep forces: `"hertz"` or `"profiles"`
    pub patch: &'static str,
    /// contact area \[m²\] (π a b for a Hertz ellipse)
    pub area: f64,
    /// largest contact pressure \[Pa\]
    pub p_max: f64,
    /// a profile patch reaches the cut toward the next contact region
    pub cut_contact: bool,
    /// Tγ \[N\]: wear number `|Fx ξ| + |Fy η| + |Mz φ|` (Mz the one used
    /// in the equations)
    pub wear_number: f64,
}

/// Per-wheel L/V and Nadal.
#[derive(Clone, Debug, Serialize)]
pub struct WheelOut {
    pub wheel: Side,
    /// L/V [-]: lateral force of the rail toward the track centre over the vertical force
    pub l_over_v: f64,
    /// Nadal's limit [-] at the track-frame angle of the wheel's loaded
    /// flange contact (δ > 45°, δ plus the roll toward this wheel); null
    /// when the wheel has no flange contact
    pub nadal_limit: Option<f64>,
    /// the largest contact angle of the wheel \[rad\]
    pub max_delta: f64,
    /// Tγ summed over the wheel's contacts \[N\]
    pub wear_number: f64,
}

/// One operating point as `--json` prints it: the keys, SI, and
/// extras. A point that failed has `converged = false`, `reason`, and null
/// where there is no value (never NaN).
#[derive(Clone, Debug, Serialize)]
pub struct PointOut {
    /// V \[m/s\]
    pub speed: f64,
    /// R \[m\] (null for tangent track)
    pub radius: Option<f64>,
    /// φ_D \[rad\]
    pub cant_deficiency: f64,
    /// lateral shift \[m\], positive toward the left rail
    pub x: Option<f64>,
    /// yaw θ about +z \[rad\]
    pub yaw: Option<f64>,
    /// β̇ \[rad/s\]
    pub spin_change: Option<f64>,
    pub contacts: Vec<ContactOut>,
    /// the largest equation residual relative to the axle load (moments: W·a)
    pub residual_max: Option<f64>,
    pub converged: bool,
    pub two_point: bool,
    /// "single_point", "two_point_tread", "flange", "flange_only"; null when failed
    pub regime: Option<String>,
    /// the shift of a two-point regime \[m\]
    pub regime_shift: Option<f64>,
    /// angle of attack \[rad\]: `s_c θ`, positive when the wheelset's
    /// front is turned toward the outer rail (s_c = +1 right-hand curve)
    pub angle_of_attack: Option<f64>,
    /// roll \[rad\]
    pub roll: Option<f64>,
    /// the five residuals \[N, N, N·m, N·m, N·m\] (lateral, vertical, yaw, roll, spin)
    pub residuals: Option<[f64; 5]>,
    pub iterations: Option<usize>,
    pub wheels: Vec<WheelOut>,
    /// why the point did not converge
    pub reason: Option<String>,
}

fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

/// The record of one point: a solution with a number that is not finite
/// (found by the output boundary's check, [`crate::finite::non_finite`]) is
/// a failed point whose reason names the quantity, never a row of NaN.
pub fn point_out(op: &Operating, result: &Result<CurvingSolution, CurvingError>) -> PointOut {
    let p = record(op, result);
    let Some((path, v)) = crate::finite::non_finite(&p) else {
        return p;
    };
    let reason = format!(
        "the solution has {path} = {}, not a finite number",
        wheelrail_core::fmt::Sig(v)
    );
    PointOut {
        residual_max: p.residual_max.filter(|r| r.is_finite()),
        iterations: p.iterations,
        ..failed(p.speed, p.radius, p.cant_deficiency, reason)
    }
}

/// A point without a solution: its operating point and why.
fn failed(speed: f64, radius: Option<f64>, cant_deficiency: f64, reason: String) -> PointOut {
    PointOut {
        speed,
        radius,
        cant_deficiency,
        x: None,
        yaw: None,
        spin_change: None,
        contacts: Vec::new(),
        residual_max: None,
        converged: false,
        two_point: false,
        regime: None,
        regime_shift: None,
        angle_of_attack: None,
        roll: None,
        residuals: None,
        iterations: None,
        wheels: Vec::new(),
        reason: Some(reason),
    }
}

/// The record of one point as solved.
fn record(op: &Operating, result: &Result<CurvingSolution, CurvingError>) -> PointOut {
    let cant_deficiency = op.cant_deficiency(STANDARD_GRAVITY);
    match result {
        Ok(s) => {
            let (regime_shift, regime) = match s.regime {
                wheelrail_curving::Regime::TwoPointTread { shift } | wheelrail_curving::Regime::Flange { shift } => {
                    (Some(shift), s.regime.name())
                }
                _ => (None, s.regime.name()),
            };
            PointOut {
                speed: op.speed,
                radius: finite(op.radius),
                cant_deficiency,
                // + 0.0 turns an exact −0 (the centred wheelset) into 0
                x: Some(s.x + 0.0),
                yaw: Some(s.yaw + 0.0),
                spin_change: Some(s.spin_change + 0.0),
                contacts: s
                    .contacts
                    .iter()
                    .map(|c| ContactOut {
                        wheel: c.wheel,
                        kind: c.kind,
                        n: c.n,
                        fx: c.fx,
                        fy: c.fy,
                        mz: c.mz_used,
                        mz_model: c.mz,
                        delta: c.delta,
                        r: c.r,
                        y_track: c.y_track,
                        xi: c.creepage.xi,
                        eta: c.creepage.eta,
                        phi: c.creepage.phi,
                        a: c.a,
                        b: c.b,
                        patch: c.patch,
                        area: c.area,
                        p_max: c.p_max,
                        cut_contact: c.cut_contact,
                        wear_number: c.wear_number,
                    })
                    .collect(),
                residual_max: Some(s.residual_max),
                converged: s.converged,
                two_point: s.two_point,
                regime: Some(regime.to_string()),
                regime_shift,
                angle_of_attack: Some(s.angle_of_attack),
                roll: Some(s.roll),
                residuals: Some(s.residuals),
                iterations: Some(s.iterations),
                wheels: s
                    .wheels
                    .iter()
                    .map(|w| WheelOut {
                        wheel: w.wheel,
                        l_over_v: w.l_over_v,
                        nadal_limit: w.nadal_limit,
                        max_delta: w.max_delta,
                        wear_number: s
                            .contacts
                            .iter()
                            .filter(|c| c.wheel == w.wheel)
                            .map(|c| c.wear_number)
                            .sum(),
                    })
                    .collect(),
                reason: (!s.converged).then(|| {
                    format!(
                        "Newton stopped after {} iterations with the largest scaled residual {:e}",
                        s.iterations, s.residual_max
                    )
                }),
            }
        }
        Err(e) => PointOut {
            residual_max: match e {
                CurvingError::NotConverged { worst_residual, .. } => finite(*worst_residual),
                _ => None,
            },
            residuals: match e {
                CurvingError::NotConverged { residuals, .. } if residuals.iter().all(|r| r.is_finite()) => {
                    Some(*residuals)
                }
                _ => None,
            },
            iterations: match e {
                CurvingError::NotConverged { iterations, .. } => Some(*iterations),
                _ => None,
            },
            ..failed(op.speed, finite(op.radius), cant_deficiency, e.to_string())
        },
    }
}

/// The contacts of a wheel, in the solver's order (inner point first on a
/// two-point wheel).
pub fn wheel_contacts(p: &PointOut, wheel: Side) -> Vec<&ContactOut> {
    p.contacts.iter().filter(|c| c.wheel == wheel).collect()
}

pub fn kind_name(k: ContactKind) -> &'static str {
    match k {
        ContactKind::Tread => "tread",
        ContactKind::Flange => "flange",
    }
}

/// The type of a column of `curve.csv` (and of `wheelrail batch`'s
/// tables): how its text cells read back and what Parquet stores.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ColumnKind {
    /// a number (an empty cell: no value); `inf` for tangent track's radius
    Float,
    /// a whole number ≥ 0 (an empty cell: no value)
    Int,
    /// `true` / `false`
    Bool,
    /// text (an empty cell: none)
    Text,
}

/// The columns of `curve.csv`: per wheel two contact slots (the second
/// empty in single-point contact).
pub fn point_columns() -> Vec<(String, ColumnKind)> {
    use ColumnKind::{Bool, Float, Int, Text};
    let mut columns: Vec<(String, ColumnKind)> = [
        ("speed_m_s", Float),
        ("radius_m", Float),
        ("cant_deficiency_rad", Float),
        ("x_m", Float),
        ("yaw_rad", Float),
        ("spin_change_rad_s", Float),
        ("angle_of_attack_rad", Float),
        ("roll_rad", Float),
        ("regime", Text),
        ("two_point", Bool),
        ("converged", Bool),
        ("iterations", Int),
        ("residual_max", Float),
    ]
    .iter()
    .map(|(s, k)| (s.to_string(), *k))
    .collect();
    for wheel in ["left", "right"] {
        for slot in 1..=2 {
            columns.push((format!("{wheel}{slot}_kind"), Text));
            for q in [
                "n_n",
                "fx_n",
                "fy_n",
                "mz_nm",
                "delta_rad",
                "r_m",
                "xi",
                "eta",
                "phi_1_m",
                "area_m2",
                "p_max_pa",
                "wear_n",
            ] {
                columns.push((format!("{wheel}{slot}_{q}"), Float));
            }
        }
        for q in ["l_over_v", "nadal_limit", "wear_n"] {
            columns.push((format!("{wheel}_{q}"), Float));
        }
    }
    columns.push(("reason".into(), Text));
    columns
}

/// One point as the text cells of [`point_columns`]: numbers in their
/// shortest round-trip form ([`format_number`]), empty where there is no value.
pub fn point_cells(p: &PointOut) -> Vec<String> {
    let opt = |v: Option<f64>| v.map(format_number).unwrap_or_default();
    let mut row: Vec<String> = vec![
        format_number(p.speed),
        p.radius.map(format_number).unwrap_or_else(|| "inf".into()),
        format_number(p.cant_deficiency),
        opt(p.x),
        opt(p.yaw),
        opt(p.spin_change),
        opt(p.angle_of_attack),
        opt(p.roll),
        p.regime.clone().unwrap_or_default(),
        p.two_point.to_string(),
        p.converged.to_string(),
        p.iterations.map(|n| n.to_string()).unwrap_or_default(),
        opt(p.residual_max),
    ];
    for wheel in [Side::Left, Side::Right] {
        let cs = wheel_contacts(p, wheel);
        for slot in 0..2 {
            match cs.get(slot) {
                Some(c) => {
                    row.push(kind_name(c.kind).into());
                    for v in [
                        c.n,
                        c.fx,
                        c.fy,
                        c.mz,
                        c.delta,
                        c.r,
                        c.xi,
                        c.eta,
                        c.phi,
                        c.area,
                        c.p_max,
                        c.wear_number,
                    ] {
                        row.push(format_number(v));
                    }
                }
                None => row.extend(std::iter::repeat_n(String::new(), 13)),
            }
        }
        match p.wheels.iter().find(|w| w.wheel == wheel) {
            Some(wo) => {
                row.push(format_number(wo.l_over_v));
                row.push(wo.nadal_limit.map(format_number).unwrap_or_default());
                row.push(format_number(wo.wear_number));
            }
            None => row.extend(std::iter::repeat_n(String::new(), 3)),
        }
    }
    row.push(p.reason.clone().unwrap_or_default());
    row
}

/// `curve.csv`: one row per point ([`point_columns`], [`point_cells`]).
pub fn points_csv(points: &[PointOut]) -> Result<String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(point_columns().iter().map(|c| c.0.as_str()))?;
    for p in points {
        w.write_record(point_cells(p))?;
    }
    Ok(String::from_utf8(w.into_inner().map_err(|e| anyhow!("{e}"))?)?)
}
