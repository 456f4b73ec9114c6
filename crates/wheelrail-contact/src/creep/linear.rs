//! Kalker's linear theory of rolling contact, unbounded (Moas 1987
//! eqs 2.11–2.12; Kalker 1967, 1990 §1.6).
//!
//! ```text
//! Fx = −c² G C11 ξ
//! Fy = −c² G C22 η − c³ G C23 φ                                  (2.11, 2.12)
//! Mz =  c³ G C23 η − c⁴ G C33 φ
//! ```
//!
//! The product is [`crate::kalker::CreepMatrix::forces`] exactly; this model
//! only wraps it in the [`CreepModel`] interface. Valid for vanishing
//! creepage (full adhesion); it does not saturate, so |F| exceeds μN at
//! large creepage. C33 is the table our exact half-space solver computed
//! ([`crate::kalker::c33`], not Kalker's published column), so Mz includes
//! the spin moment −c⁴GC33φ; Mz is `None` only when φ ≠ 0 and the axis
//! ratio is beyond that table (a/b or b/a < 0.1: `c33` is `None`, module
//! docs of [`crate::kalker::coefficients`]).

use super::{CreepForces, CreepInput, CreepModel, EllipticPatch};
use crate::error::CreepError;
use crate::kalker::CreepMatrix;

/// Kalker's linear theory.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Linear;

/// The creep-force matrix of an elliptic patch (positive magnitudes).
pub(crate) fn matrix(e: &EllipticPatch) -> CreepMatrix {
    CreepMatrix::from_coefficients(e.a, e.b, e.shear_modulus, &e.kalker)
}

/// The linear forces of an elliptic patch, with Mz where it is known.
pub(crate) fn linear_forces(e: &EllipticPatch, xi: f64, eta: f64, phi: f64) -> CreepForces {
    let m = matrix(e);
    let f = m.forces(xi, eta, phi);
    // without C33 (beyond its table) the spin moment is still exact when there is no spin
    let mz = f.m_spin.or(if phi == 0.0 { Some(m.f12 * eta) } else { None });
    CreepForces {
        fx: f.f_long,
        fy: f.f_lat,
        mz,
    }
}

impl CreepModel for Linear {
    fn name(&self) -> &'static str {
        "linear"
    }

    fn forces(&self, input: &CreepInput) -> Result<CreepForces, CreepError> {
        input.validate()?;
        let e = input.ellipse_for(self.name())?;
        let c = input.creepage;
        Ok(linear_forces(e, c.xi, c.eta, c.phi))
    }
}
