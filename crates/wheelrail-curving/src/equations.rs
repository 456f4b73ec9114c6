//! The five steady-state equations of the wheelset (Moas 1987 §3.4, eqs
//! 3.41–3.45 single-point, 3.47–3.51 two-point), re-derived in our frames
//! (docs/curving.md), and the creepages (eq 5.11, Nagurka 1983).
//!
//! # Contact frame of each contact in the track frame
//!
//! With roll φ and contact angle δ of a contact on wheel σ (+1 left, −1
//! right), the contact plane is tilted by `ε = φ + σ δ` about `+x`:
//!
//! ```text
//! x_c = (1, 0, 0)     y_c = (0, cos ε, sin ε)     n = z_c = (0, −sin ε, cos ε)
//! ```
//!
//! (n from the rail into the wheel; y_c = n × x_c points toward `+y` on
//! both wheels.)
//!
//! # Creepages (wheel material relative to rail, over V)
//!
//! With `s_c = ±1` the curve direction ([`crate::CurveDirection::sign`]),
//! `ρ = 1/r0 + β̇/V`, θ the yaw, `y_c` the contact's lateral track position:
//!
//! ```text
//! ξ = 1 + s_c y_c / R − r ρ                    (5.11c)
//! η = −r ρ θ cos φ / cos δ                     (5.11a, the yaw about the rolled wheelset's vertical)
//! φ = −σ ρ sin δ − s_c cos ε / R               (5.11b, with the rolled axle)
//! ```
//!
//! # Equations (track frame, forces on the wheelset)
//!
//! With `F_y = Fy cos ε − N sin ε`, `F_z = Fy sin ε + N cos ε` per contact,
//! lever arms `p_y = y_c − x`, `p_z = z_c − (r0 + dz)` from the wheelset's
//! centre, W = m g, the body forces exact in the cant (the thesis' small-angle
//! forms `s_c m g φ_D` and `−m (g + V² φ_SE / R)` are their first order):
//!
//! ```text
//! lateral   Σ F_y + s_c m (V²/R cos φ_SE − g sin φ_SE)   = 0     (3.41, 3.47)
//! vertical  Σ F_z − m (g cos φ_SE + V²/R sin φ_SE)       = 0     (3.42, 3.48)
//! yaw       Σ (−p_y Fx + Mz cos ε)              = 0     (3.43, 3.49)
//! roll      Σ (p_y F_z − p_z F_y)               = 0     (3.44, 3.50)
//! spin      Σ (p_z Fx − Mz sin ε)               = 0     (3.45, 3.51)
//! ```

use crate::error::CurvingError;
use crate::geometry::{PointGeometry, REFERENCE_LOAD};
use crate::operating::Operating;
use crate::patches::ContactKey;
use crate::problem::{CurvingProblem, PatchSource};
use crate::solution::{ContactKind, ContactResult, SpinMomentSource};
use wheelrail_contact::creep::{CreepInput, Creepage, EllipticPatch};
use wheelrail_contact::kalker::CreepMatrix;
use wheelrail_geometry::Side;

/// The names of the five equations, in order.
pub const EQUATION_NAMES: [&str; 5] = ["lateral", "vertical", "yaw", "roll", "spin"];

/// Which set of equations, and so which unknowns.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Equations {
    /// Single-point contact on branch `branch` of the geometry; unknowns
    /// `[x (m), θ (rad), N_L (N), N_R (N), β̇ (rad/s)]`.
    SinglePoint {
        /// the geometry branch ([`crate::CurvingGeometry::branch_range`])
        branch: usize,
    },
    /// Two-point contact at jump `jump` of the geometry
    /// ([`crate::CurvingGeometry::jumps`]), x fixed at its shift; unknowns
    /// `[θ (rad), N_inner (N), N_outer (N), N_other (N), β̇ (rad/s)]` where
    /// inner/outer are the jumping wheel's point on the branch nearer the
    /// track centre and the one farther out (tread and flange at the flange
    /// jump: the thesis' N_T, N_F), N_other the other wheel's.
    TwoPoint {
        /// the jump index
        jump: usize,
    },
}

/// Scales of the unknowns and residuals used by Newton.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scales {
    /// of the lateral shift \[m\] (1 mm)
    pub shift: f64,
    /// of the yaw \[rad\] (1 mrad)
    pub yaw: f64,
    /// of the normal forces and the force residuals \[N\] (W)
    pub force: f64,
    /// of β̇ \[rad/s\] (1e-3 V/r0)
    pub spin: f64,
    /// of the moment residuals \[N·m\] (W times the semi-gauge)
    pub moment: f64,
}

impl Scales {
    /// The scales of a problem at an operating point.
    pub fn new(problem: &CurvingProblem, operating: &Operating) -> Scales {
        let w = problem.load.axle_load;
        Scales {
            shift: 1e-3,
            yaw: 1e-3,
            force: w,
            spin: 1e-3 * operating.speed / problem.geometry.nominal_radius(),
            moment: w * problem.geometry.semi_gauge(),
        }
    }

    /// The scale of each unknown of `equations`.
    pub fn unknowns(&self, equations: Equations) -> [f64; 5] {
        match equations {
            Equations::SinglePoint { .. } => [self.shift, self.yaw, self.force, self.force, self.spin],
            Equations::TwoPoint { .. } => [self.yaw, self.force, self.force, self.force, self.spin],
        }
    }

    /// The scale of each residual.
    pub fn residuals(&self) -> [f64; 5] {
        [self.force, self.force, self.moment, self.moment, self.moment]
    }
}

/// The equations evaluated at one set of unknowns.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation {
    /// residuals of the lateral, vertical, yaw, roll, spin equations \[N, N, N·m, N·m, N·m\]
    pub residuals: [f64; 5],
    /// the contacts, left wheel first, inner point first on a two-point wheel
    pub contacts: Vec<ContactResult>,
    /// lateral shift \[m\]
    pub shift: f64,
    /// roll \[rad\]
    pub roll: f64,
    /// axle-centre height minus r0 \[m\]
    pub dz: f64,
}

/// Below this fraction of the axle load a contact carries no creep forces.
const UNLOADED: f64 = 1e-9;

/// The contact of one point: creepages, patch, creep forces.
#[allow(clippy::too_many_arguments)]
fn contact(
    problem: &CurvingProblem,
    operating: &Operating,
    key: ContactKey,
    p: &PointGeometry,
    shift: f64,
    roll: f64,
    n: f64,
    yaw: f64,
    rho: f64,
) -> Result<ContactResult, CurvingError> {
    let side = key.side;
    let sigma = side.sign();
    let s_c = operating.direction.sign();
    let inv_r = 1.0 / operating.radius;
    let eps = roll + sigma * p.delta;
    let xi = 1.0 + s_c * p.y_track * inv_r - p.r * rho;
    // the track's yaw θ about ẑ is θ cos φ about the rolled wheelset's
    // vertical (and θ sin φ about its axle, a phase of the rotation): the
    // classical yawed-wheel creepage with the profile angle δ
    let eta = -p.r * rho * yaw * roll.cos() / p.delta.cos();
    let phi = if problem.terms.spin_creepage {
        -sigma * rho * p.delta.sin() - s_c * eps.cos() * inv_r
    } else {
        0.0
    };
    let creepage = Creepage::new(xi, eta, phi);
    let kind = if p.is_flange() {
        ContactKind::Flange
    } else {
        ContactKind::Tread
    };
    let mut out = ContactResult {
        wheel: side,
        kind,
        n,
        fx: 0.0,
        fy: 0.0,
        mz: Some(0.0),
        mz_used: 0.0,
        mz_source: SpinMomentSource::Unloaded,
        delta: p.delta,
        r: p.r,
        y_track: p.y_track,
        z_track: p.z_track,
        y_wheel: p.y_wheel,
        creepage,
        a: 0.0,
        b: 0.0,
        patch: problem.patches.name(),
        area: 0.0,
        p_max: 0.0,
        cut_contact: false,
        wear_number: 0.0,
    };
    if !(n.is_finite()) {
        return Err(CurvingError::NonFinite {
            what: "normal force",
            iterate: [n, yaw, rho, roll, p.delta],
        });
    }
    if n <= UNLOADED * problem.load.axle_load {
        return Ok(out);
    }
    if let PatchSource::Profiles(patches) = problem.patches {
        let f = patches.forces(key, p, shift, roll, n, problem.model, problem.friction, creepage)?;
        // a model on a non-Hertzian patch gives its own Mz (the exact theory)
        let Some(mz) = f.forces.mz else {
            return Err(CurvingError::NoSpinMoment {
                model: problem.model.name(),
            });
        };
        out.fx = f.forces.fx;
        out.fy = f.forces.fy;
        out.mz = Some(mz);
        out.mz_used = mz;
        out.mz_source = SpinMomentSource::Model;
        out.area = f.area;
        out.p_max = f.p_max;
        out.cut_contact = f.cut_contact;
        out.wear_number = (f.forces.fx * xi).abs() + (f.forces.fy * eta).abs() + (mz * phi).abs();
        return Ok(out);
    }
    let materials = problem.geometry.materials();
    let s = (n / REFERENCE_LOAD).cbrt();
    let patch = EllipticPatch::new(
        p.a_ref * s,
        p.b_ref * s,
        n,
        materials.combined_shear_modulus(),
        materials.combined_poisson_ratio(),
    )?;
    let f = problem
        .model
        .forces(&CreepInput::ellipse(patch, problem.friction, creepage))?;
    let (mz_used, source) = match f.mz {
        Some(m) => (m, SpinMomentSource::Model),
        None => {
            let m = CreepMatrix::from_coefficients(patch.a, patch.b, patch.shear_modulus, &patch.kalker);
            let lin = m.forces(xi, eta, phi);
            let f_lin = lin.f_long.hypot(lin.f_lat);
            let ratio = if f_lin > 0.0 { f.fx.hypot(f.fy) / f_lin } else { 1.0 };
            (ratio * m.f12 * eta, SpinMomentSource::LinearEtaPart)
        }
    };
    out.fx = f.fx;
    out.fy = f.fy;
    out.mz = f.mz;
    out.mz_used = mz_used;
    out.mz_source = source;
    out.a = patch.a;
    out.b = patch.b;
    out.area = std::f64::consts::PI * patch.a * patch.b;
    out.p_max = 1.5 * n / out.area;
    out.wear_number = (f.fx * xi).abs() + (f.fy * eta).abs() + (mz_used * phi).abs();
    Ok(out)
}

/// The five residuals from a list of contacts at shift `x` with roll and
/// axle height `dz` (module docs).
pub(crate) fn sum_residuals(
    problem: &CurvingProblem,
    operating: &Operating,
    contacts: &[ContactResult],
    roll: f64,
    shift: f64,
    dz: f64,
) -> [f64; 5] {
    let g = problem.load.gravity;
    let m = problem.load.mass();
    let s_c = operating.direction.sign();
    let v2_over_r = operating.speed * operating.speed / operating.radius;
    let z_centre = problem.geometry.nominal_radius() + dz;
    let mut r = [0.0; 5];
    // gravity and the centrifugal (inertial) force of the circular motion
    // resolved in the canted track frame, exact in φ_SE
    let (s_se, c_se) = operating.superelevation.sin_cos();
    r[0] = s_c * m * (v2_over_r * c_se - g * s_se);
    r[1] = -m * (g * c_se + v2_over_r * s_se);
    for c in contacts {
        let eps = roll + c.wheel.sign() * c.delta;
        let (se, ce) = eps.sin_cos();
        let fy_track = c.fy * ce - c.n * se;
        let fz_track = c.fy * se + c.n * ce;
        let p_y = c.y_track - shift;
        let p_z = c.z_track - z_centre;
        r[0] += if problem.terms.gravitational_stiffness {
            fy_track
        } else {
            c.fy * ce
        };
        r[1] += fz_track;
        r[2] += -p_y * c.fx + c.mz_used * ce;
        r[3] += p_y * fz_track - p_z * fy_track;
        r[4] += p_z * c.fx - c.mz_used * se;
    }
    r
}

/// The equations `equations` at the unknowns `unknowns` (SI, in the order
/// of [`Equations`]): residuals and contacts.
pub fn residuals(
    problem: &CurvingProblem,
    operating: &Operating,
    equations: Equations,
    unknowns: &[f64; 5],
) -> Result<Evaluation, CurvingError> {
    if unknowns.iter().any(|u| !u.is_finite()) {
        return Err(CurvingError::NonFinite {
            what: "unknowns",
            iterate: *unknowns,
        });
    }
    let rho_of = |beta_dot: f64| 1.0 / problem.geometry.nominal_radius() + beta_dot / operating.speed;
    let (contacts, shift, roll, dz) = match equations {
        Equations::SinglePoint { branch } => {
            let [x, yaw, n_l, n_r, beta_dot] = *unknowns;
            let g = problem.geometry.at(branch, x)?;
            let rho = rho_of(beta_dot);
            let key = |side| ContactKey {
                two_point: false,
                index: branch,
                side,
                point: 0,
                split: false,
            };
            let l = contact(problem, operating, key(Side::Left), &g.left, x, g.roll, n_l, yaw, rho)?;
            let r = contact(problem, operating, key(Side::Right), &g.right, x, g.roll, n_r, yaw, rho)?;
            (vec![l, r], x, g.roll, g.dz)
        }
        Equations::TwoPoint { jump } => {
            let tp = problem.geometry.jumps().get(jump).ok_or(CurvingError::InvalidInput {
                field: "jump",
                value: jump as f64,
                reason: "no such jump",
            })?;
            let [yaw, n_in, n_out, n_other, beta_dot] = *unknowns;
            let rho = rho_of(beta_dot);
            let (inner, outer) = tp.inner_outer();
            let key = |side: Side, point| ContactKey {
                two_point: true,
                index: jump,
                side,
                point,
                split: side == tp.side,
            };
            let (x, roll) = (tp.shift, tp.roll);
            let ci = contact(problem, operating, key(tp.side, 0), inner, x, roll, n_in, yaw, rho)?;
            let co = contact(problem, operating, key(tp.side, 1), outer, x, roll, n_out, yaw, rho)?;
            let cr = contact(
                problem,
                operating,
                key(tp.side.other(), 0),
                &tp.other,
                x,
                roll,
                n_other,
                yaw,
                rho,
            )?;
            let contacts = match tp.side {
                Side::Left => vec![ci, co, cr],
                Side::Right => vec![cr, ci, co],
            };
            (contacts, tp.shift, tp.roll, tp.dz)
        }
    };
    let residuals = sum_residuals(problem, operating, &contacts, roll, shift, dz);
    if residuals.iter().any(|r| !r.is_finite()) {
        return Err(CurvingError::NonFinite {
            what: "residuals",
            iterate: *unknowns,
        });
    }
    Ok(Evaluation {
        residuals,
        contacts,
        shift,
        roll,
        dz,
    })
}
