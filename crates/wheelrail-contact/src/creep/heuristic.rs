//! The saturated creep law of the thesis' CURV: Kalker's linear forces
//! scaled by the modified Vermeulen–Johnson factor (Moas 1987 §5.4, after
//! Nagurka et al. 1982 and Shen, Hedrick & Elkins 1983).
//!
//! ```text
//! F = √(Fx_lin² + Fy_lin²)        β = F / (μN)
//!
//!        ⎧ (1/β) (β − β²/3 + β³/27)    β ≤ 3
//! ε(β) = ⎨
//!        ⎩ 1/β                          β > 3
//!
//! (Fx, Fy, Mz) = ε · (Fx_lin, Fy_lin, Mz_lin)
//! ```
//!
//! `F_lin` includes the spin contribution to the lateral force (−c³GC23 φ),
//! as in Shen, Hedrick & Elkins. εβ = β − β²/3 + β³/27 is the cubic of
//! Vermeulen & Johnson (1964) for |F|/(μN), with slope 1 at β = 0 and slope
//! 0 and value 1 at β = 3, so the resultant rises monotonically to μN and
//! never exceeds it. Scaling Mz by the same ε is our assumption (the
//! thesis does not say). Mz_lin = c³GC23η − c⁴GC33φ includes the spin
//! moment (C33 from the table our exact solver computed,
//! [`crate::kalker::c33`]); the saturation measure β stays that of the
//! forces alone, as in Shen, Hedrick & Elkins (the thesis gives no other):
//! the spin moment is scaled, it does not saturate the forces. Mz is `None`
//! where the linear Mz is (φ ≠ 0 with a/b or b/a < 0.1, beyond the C33
//! table).
//!
//! # References
//!
//! - P.J. Vermeulen, K.L. Johnson, Contact of nonspherical elastic bodies
//!   transmitting tangential forces, J. Appl. Mech. 31 (1964) 338–340.
//! - M.L. Nagurka, J.K. Hedrick, R.R. Wormley, Steady-state curving of
//!   rail vehicles with two-point wheel/rail contact, 1982 (as cited by Moas).
//! - Z.Y. Shen, J.K. Hedrick, J.A. Elkins, A comparison of alternative
//!   creep force models for rail vehicle dynamic analysis, Proc. 8th IAVSD
//!   Symposium, Cambridge MA, 1983, 591–605.

use super::linear::linear_forces;
use super::{CreepForces, CreepInput, CreepModel};
use crate::error::CreepError;

/// The modified Vermeulen–Johnson law (module docs).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Heuristic;

/// The saturation factor ε(β) = (β − β²/3 + β³/27)/β for β ≤ 3, 1/β above
/// (ε(0) = 1).
pub fn saturation_factor(beta: f64) -> f64 {
    if beta <= 3.0 {
        1.0 - beta / 3.0 + beta * beta / 27.0
    } else {
        1.0 / beta
    }
}

impl CreepModel for Heuristic {
    fn name(&self) -> &'static str {
        "heuristic"
    }

    fn forces(&self, input: &CreepInput) -> Result<CreepForces, CreepError> {
        input.validate()?;
        let e = input.ellipse_for(self.name())?;
        let c = input.creepage;
        let lin = linear_forces(e, c.xi, c.eta, c.phi);
        let mu_n = input.mu_n();
        let beta = lin.fx.hypot(lin.fy) / mu_n;
        let eps = saturation_factor(beta);
        let (mut fx, mut fy) = (eps * lin.fx, eps * lin.fy);
        // ε = 1/β can round |F| one ulp above μN: never above
        let r = fx.hypot(fy);
        if r > mu_n {
            let k = (mu_n / r).next_down();
            fx *= k;
            fy *= k;
        }
        Ok(CreepForces {
            fx,
            fy,
            mz: lin.mz.map(|m| eps * m),
        })
    }
}
