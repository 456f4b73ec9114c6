//! Transient rolling from rest: the bodies pressed together, then rolled
//! in increments of a whole number of elements with given creepages, the
//! traction and displacement state carried from increment to increment
//! (Kalker 1990 §5.2, the "transient rolling" of CONTACT; the thesis'
//! rolling analysis, Moas 1987 §4.2.2 and §4.6, where the wheel's rigid
//! motion was prescribed in small increments with y ≠ Rθ, eq. 4.2).
//!
//! # The slip of one increment
//!
//! In the contact-fixed frame the material flows toward −x. Over an
//! increment the bodies roll a distance `dq = m·dx` (m ≥ 1 whole elements,
//! so that a particle at element (i, j) now was at element (i + m, j)
//! before), and the wheel's material moves rigidly by `dq·w` relative to
//! the rail's, `w = (ξ − φ y, η + φ x)` (docs/conventions.md). With
//! `u = A_tt t + A_tn p` the tangential displacement difference, the slip
//! distance of the increment n is
//!
//! ```text
//! s_(i,j) = dq w_(i,j) + u_(i,j)(n) − u_(i+m,j)(n − 1)                         (R1)
//! ```
//!
//! (Kalker 1990 ch. 5: the time-stepping form of the slip, here with the
//! step VΔt = dq),
//! with Coulomb's law (T1 of [`super::tangential`]) on the distance `s`.
//! This is the shift problem (T4) of [`super::tangential`] with the
//! previous, convected displacement `−u(n − 1)` shifted m columns as an
//! extra displacement, so the same Newton solver solves it, coupled to the
//! normal problem by the outer iteration of [`super::coupled`] when the
//! compliance is coupled. Elements whose upstream element i + m lies
//! beyond the grid (the last m columns) must be out of contact
//! ([`ExactError::ContactAtGridEdge`]).
//!
//! # The steady limit
//!
//! When the state stops changing, `u(n) = u(n − 1)` and (R1) with m = 1 is
//! `dx (w + (u_(i,j) − u_(i+1,j))/dx)`: dx times the steady-rolling slip
//! (T3) of [`super::tangential::solve_rolling`]. So the transient history
//! at m = 1 ends on the steady solution of the same grid (a second method
//! for it; `tests/exact_transient.rs`). With m > 1 the difference
//! `(u_i − u_(i+m))/(m dx)` is a coarser difference quotient and the end
//! value differs from the steady one by a discretisation error of order
//! m·dx.
//!
//! # The start
//!
//! The history starts from the bodies pressed together with friction from
//! the unloaded state ([`start`]: the shift problem with no shift, coupled;
//! for an uncoupled compliance the traction is zero).

use super::compliance::Compliance;
use super::coupled::{solve_coupled_with, Carried, CoupledOptions, CoupledSolution};
use super::error::ExactError;
use super::normal::{NormalOptions, NormalTarget};
use super::tangential::{RigidShift, TangentialOptions, TangentialProblem, TractionStart};
use crate::creep::Creepage;

/// The state carried from one increment to the next.
#[derive(Clone, Debug, PartialEq)]
pub struct RollingState {
    /// the solution of this increment (normal and tangential)
    pub solution: CoupledSolution,
    /// u_x = (A_tt t + A_tn p)_x on every element of the grid \[m\]
    pub ux: Vec<f64>,
    /// u_y on every element \[m\]
    pub uy: Vec<f64>,
    /// distance rolled since the start \[m\]
    pub distance: f64,
}

/// The options of every increment's solves.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TransientOptions {
    /// the normal solver's
    pub normal: NormalOptions,
    /// the tangential solver's
    pub tangential: TangentialOptions,
    /// the outer (coupling) iteration's
    pub coupled: CoupledOptions,
}

/// The displacement difference of a solution on every element.
fn displacement<C: Compliance + ?Sized>(op: &C, solution: &CoupledSolution) -> (Vec<f64>, Vec<f64>) {
    let n = op.grid().len();
    let (mut ux, mut uy) = (vec![0.0; n], vec![0.0; n]);
    op.tangential(&solution.tangential.tx, &solution.tangential.ty, &mut ux, &mut uy);
    if op.coupled() {
        let (mut cx, mut cy) = (vec![0.0; n], vec![0.0; n]);
        op.tangential_from_normal(&solution.normal.pressure, &mut cx, &mut cy);
        ux.iter_mut().zip(&cx).for_each(|(u, c)| *u += c);
        uy.iter_mut().zip(&cy).for_each(|(u, c)| *u += c);
    }
    (ux, uy)
}

/// The bodies pressed together (gap `gap` \[m\], `target`) with friction μ
/// from the unloaded state, before rolling (module docs, "The start").
///
/// # Errors
/// Those of [`super::solve_coupled`].
pub fn start<C: Compliance + ?Sized>(
    op: &C,
    gap: &[f64],
    target: NormalTarget,
    friction: f64,
    options: &TransientOptions,
) -> Result<RollingState, ExactError> {
    let solution = solve_coupled_with(
        op,
        gap,
        target,
        friction,
        TangentialProblem::Shift(RigidShift::default()),
        Carried::default(),
        &options.normal,
        &options.tangential,
        &options.coupled,
    )?;
    let (ux, uy) = displacement(op, &solution);
    Ok(RollingState {
        solution,
        ux,
        uy,
        distance: 0.0,
    })
}

/// One increment of transient rolling (module docs, R1): the bodies roll
/// `cells` elements (dq = cells·dx) with the creepages `creepage` from the
/// state `previous`, under the same gap and normal target.
///
/// # Errors
/// [`ExactError::InvalidOption`] for `cells` = 0 or ≥ nx;
/// [`ExactError::LengthMismatch`] for a state of another grid;
/// [`ExactError::NonFiniteInput`] for a non-finite creepage;
/// [`ExactError::ContactAtGridEdge`] for pressure in the last `cells`
/// columns (their material came from outside the grid); the solvers'
/// errors.
#[allow(clippy::too_many_arguments)]
pub fn step<C: Compliance + ?Sized>(
    op: &C,
    gap: &[f64],
    target: NormalTarget,
    friction: f64,
    creepage: Creepage,
    cells: usize,
    previous: &RollingState,
    options: &TransientOptions,
) -> Result<RollingState, ExactError> {
    let grid = *op.grid();
    let (nx, n) = (grid.nx, grid.len());
    if cells == 0 || cells >= nx {
        return Err(ExactError::InvalidOption {
            name: "cells per increment",
            value: cells as f64,
            expected: "1 ≤ cells < nx",
        });
    }
    if previous.ux.len() != n || previous.uy.len() != n {
        return Err(ExactError::LengthMismatch {
            expected: n,
            got: previous.ux.len(),
        });
    }
    if let Some(value) = [creepage.xi, creepage.eta, creepage.phi]
        .into_iter()
        .find(|v| !v.is_finite())
    {
        return Err(ExactError::NonFiniteInput {
            index: usize::MAX,
            value,
        });
    }
    // −u(n − 1) of the upstream element i + m (0 where it lies beyond the grid)
    let (mut ox, mut oy) = (vec![0.0; n], vec![0.0; n]);
    for j in 0..grid.ny {
        for i in 0..nx - cells {
            let (k, up) = (grid.index(i, j), grid.index(i + cells, j));
            ox[k] = -previous.ux[up];
            oy[k] = -previous.uy[up];
        }
    }
    let dq = cells as f64 * grid.dx;
    let shift = RigidShift {
        sx: dq * creepage.xi,
        sy: dq * creepage.eta,
        rotation: dq * creepage.phi,
    };
    let prev_t = &previous.solution.tangential;
    let solution = solve_coupled_with(
        op,
        gap,
        target,
        friction,
        TangentialProblem::Shift(shift),
        Carried {
            offset: Some((&ox, &oy)),
            start: Some(TractionStart {
                tx: &prev_t.tx,
                ty: &prev_t.ty,
            }),
        },
        &options.normal,
        &options.tangential,
        &options.coupled,
    )?;
    let p = &solution.normal.pressure;
    let edge: Vec<f64> = (0..grid.ny)
        .flat_map(|j| (nx - cells..nx).map(move |i| grid.index(i, j)))
        .map(|k| p[k])
        .filter(|&v| v > 0.0)
        .collect();
    if !edge.is_empty() {
        return Err(ExactError::ContactAtGridEdge {
            n_edge: edge.len(),
            p_edge_max: edge.iter().fold(0.0_f64, |m, &v| m.max(v)),
            p_max: solution.normal.p_max,
        });
    }
    let (ux, uy) = displacement(op, &solution);
    Ok(RollingState {
        solution,
        ux,
        uy,
        distance: previous.distance + dq,
    })
}
