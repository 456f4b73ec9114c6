//! A penalty "stiffness in stick": a tangential spring of stiffness `k`
//! per unit area \[Pa/m\] in series with the bodies' compliance, the model of
//! the interface elements of the thesis' ABAQUS analysis (Moas 1987 §4.1,
//! §4.6, Table 1: "SIS", the stiffness in stick).
//!
//! An element of traction t stretches the spring by t/k, so the
//! displacement difference is
//!
//! ```text
//! u_t = A_tt t + t / k                                                         (P1)
//! ```
//!
//! (the exact-constraint contact is the limit k → ∞). The stretch is part
//! of the interface's state: in rolling it is convected with the material
//! like the elastic displacement, in slip it stays at μp/k (an elastic-slip
//! friction law). A finite k adds compliance in stick, so the creep force
//! at small creepage falls below the exact theory's; with the thesis'
//! values this is what Table 1 shows.
//!
//! The penalised operator does not coarsen ([`Compliance::coarsen`] is
//! `None`): the tangential solver starts on the fine grid.

use super::compliance::{Block, Compliance};
use super::error::ExactError;
use super::grid::Grid;

/// `inner` with the tangential spring of stiffness `stiffness` per unit
/// area \[Pa/m\] in series (module docs, P1).
#[derive(Clone, Copy, Debug)]
pub struct Penalised<'a, C: Compliance + ?Sized> {
    inner: &'a C,
    /// 1/k \[m/Pa\]
    flexibility: f64,
}

impl<'a, C: Compliance + ?Sized> Penalised<'a, C> {
    /// `inner` with a spring of `stiffness` \[Pa/m\] (N/m³) in series.
    ///
    /// # Errors
    /// [`ExactError::InvalidOption`] unless 0 < stiffness < ∞.
    pub fn new(inner: &'a C, stiffness: f64) -> Result<Self, ExactError> {
        if !(stiffness > 0.0 && stiffness.is_finite()) {
            return Err(ExactError::InvalidOption {
                name: "stiffness in stick",
                value: stiffness,
                expected: "0 < k < ∞ (Pa/m)",
            });
        }
        Ok(Penalised {
            inner,
            flexibility: 1.0 / stiffness,
        })
    }

    /// The spring's stiffness per unit area k \[Pa/m\].
    pub fn stiffness(&self) -> f64 {
        1.0 / self.flexibility
    }
}

impl<C: Compliance + ?Sized> Compliance for Penalised<'_, C> {
    fn grid(&self) -> &Grid {
        self.inner.grid()
    }

    fn normal(&self, p: &[f64], un: &mut [f64]) {
        self.inner.normal(p, un)
    }

    fn tangential(&self, tx: &[f64], ty: &[f64], ux: &mut [f64], uy: &mut [f64]) {
        self.inner.tangential(tx, ty, ux, uy);
        for k in 0..tx.len() {
            ux[k] += self.flexibility * tx[k];
            uy[k] += self.flexibility * ty[k];
        }
    }

    fn block(&self, k: usize, l: usize) -> Block {
        let mut b = self.inner.block(k, l);
        if k == l {
            b[1][1] += self.flexibility;
            b[2][2] += self.flexibility;
        }
        b
    }

    fn add_normal_column(&self, l: usize, d: f64, u: &mut [f64]) {
        self.inner.add_normal_column(l, d, u)
    }

    fn coupled(&self) -> bool {
        self.inner.coupled()
    }

    fn normal_from_tangential(&self, tx: &[f64], ty: &[f64], un: &mut [f64]) {
        self.inner.normal_from_tangential(tx, ty, un)
    }

    fn tangential_from_normal(&self, p: &[f64], ux: &mut [f64], uy: &mut [f64]) {
        self.inner.tangential_from_normal(p, ux, uy)
    }
}
