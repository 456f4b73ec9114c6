//! The normal contact problem of the elastic half-space: given the
//! undeformed gap h and either the total load N or the approach δ, find
//! the pressure p ≥ 0 and the contact area without penetration.
//!
//! # Problem (Kalker 1990, §5.3)
//!
//! With `u_n = A_nn p` ([`Compliance::normal`]) the deformed distance is
//! `e = h − δ + u_n` and
//!
//! ```text
//! e_k = 0 where p_k > 0,   e_k ≥ 0 and p_k = 0 elsewhere,   ΔA Σ p_k = N.
//! ```
//!
//! Equivalently p minimises `½ pᵀ A p + (h − δ)ᵀ p` over p ≥ 0, a convex
//! bound-constrained quadratic programme (A is symmetric positive definite).
//!
//! # Method
//!
//! Polonsky & Keer's constrained conjugate gradients (1999, §3, steps 1–8):
//! conjugate-gradient steps on the current contact set `I_c = {p > 0}`,
//! projection `p ← max(p, 0)`, and re-entry of overlapping points
//! (`p = 0`, `e < 0`) by a steepest-descent step, which also restarts the
//! conjugacy. Under [`NormalTarget::Load`] the gap is measured from its mean
//! over `I_c` (that mean is the approach δ) and p is rescaled to the load
//! after every step, as in the paper; under [`NormalTarget::Approach`] δ is
//! fixed and the steps are those of a projected CG on the quadratic
//! programme (Vollebregt 2014, NormCG, without preconditioner). Each
//! iteration costs one influence product `A t` (FFT for large grids): the
//! displacement `u = A p` is updated as `u − τ A t` plus the columns of A of
//! the few elements that the projection or re-entry changed (when more
//! than 2 log₂ n change, or every 16 steps, `A p` is recomputed), and it is
//! recomputed by a full product before convergence is accepted.
//!
//! # Convergence criterion
//!
//! At the start of iteration k, for the pressure of iteration k − 1,
//!
//! ```text
//! residual = max( max_{p>0} |e|, max_{p=0} max(−e, 0) ) / max(u_n)
//! ```
//!
//! the largest gap error on the contact set or penetration outside it,
//! relative to the largest elastic displacement; p ≥ 0 and p = 0 where
//! e > 0 hold by construction, so this is the complementarity residual.
//! Converged when `residual ≤ tolerance` ([`NormalOptions::default`]:
//! 1e-10).
//!
//! # Limits
//!
//! * The normal ↔ tangential coupling is neglected (exact for
//!   quasi-identical materials, see [`super::influence`]); for a coupled
//!   operator the outer iteration of [`super::coupled`] adds it to the gap.
//! * A contact area that reaches the edge of the grid is an error
//!   ([`ExactError::ContactAtGridEdge`]) unless
//!   [`NormalOptions::allow_edge_contact`] is set: the potential contact area
//!   was too small and the pressure is cut off there.
//! * Piecewise-constant pressure with collocation at the element centres:
//!   the contact edge is resolved to about one element; errors in p0 and the
//!   semi-axes fall like the element size (docs/contact.md §8).
//!
//! # References
//! * I.A. Polonsky, L.M. Keer, A numerical method for solving rough contact
//!   problems based on the multi-level multi-summation and conjugate
//!   gradient techniques, Wear 231 (1999) 206–219.
//! * E.A.H. Vollebregt, A new solver for the elastic normal contact problem
//!   using conjugate gradients, deflation, and an FFT-based preconditioner,
//!   J. Comput. Phys. 257 (2014) 333–351.
//! * J.J. Kalker, *Three-Dimensional Elastic Bodies in Rolling Contact*,
//!   Kluwer 1990, §5.3.

use super::compliance::Compliance;
use super::error::ExactError;

/// What fixes the normal problem.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum NormalTarget {
    /// total normal load N \[N\], > 0; the approach is an output
    Load(f64),
    /// approach δ \[m\] (mutual approach of distant points, positive when the
    /// bodies close), > min(h); the load is an output
    Approach(f64),
}

/// Options of [`solve_normal`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NormalOptions {
    /// convergence tolerance on the relative complementarity residual (module docs) [-]
    pub tolerance: f64,
    /// largest number of CG iterations
    pub max_iterations: usize,
    /// accept a contact area that touches the grid edge (default: false, an error)
    pub allow_edge_contact: bool,
}

impl Default for NormalOptions {
    /// tolerance 1e-10, at most 1000 iterations, edge contact an error.
    fn default() -> Self {
        NormalOptions {
            tolerance: 1e-10,
            max_iterations: 1000,
            allow_edge_contact: false,
        }
    }
}

impl NormalOptions {
    /// Checks a positive finite tolerance and at least one iteration
    /// ([`ExactError::InvalidOption`]).
    pub fn validate(&self) -> Result<(), ExactError> {
        if !(self.tolerance > 0.0 && self.tolerance.is_finite()) {
            return Err(ExactError::InvalidOption {
                name: "tolerance",
                value: self.tolerance,
                expected: "positive and finite",
            });
        }
        if self.max_iterations == 0 {
            return Err(ExactError::InvalidOption {
                name: "max_iterations",
                value: 0.0,
                expected: "≥ 1",
            });
        }
        Ok(())
    }
}

/// The solution of the normal problem.
#[derive(Clone, Debug, PartialEq)]
pub struct NormalSolution {
    /// pressure p \[Pa\] per element (flat index of the grid), ≥ 0, positive in compression
    pub pressure: Vec<f64>,
    /// approach δ \[m\], positive when the bodies close
    pub approach: f64,
    /// total normal load N = ΔA Σ p \[N\]
    pub load: f64,
    /// contact area: elements with p > 0 times the element area \[m²\]
    pub area: f64,
    /// largest element pressure \[Pa\]
    pub p_max: f64,
    /// CG iterations done
    pub iterations: usize,
    /// final relative complementarity residual (module docs) [-]
    pub residual: f64,
    /// elements in contact (p > 0)
    pub n_contact: usize,
}

fn check_finite(v: &[f64]) -> Result<(), ExactError> {
    match v.iter().position(|x| !x.is_finite()) {
        Some(index) => Err(ExactError::NonFiniteInput { index, value: v[index] }),
        None => Ok(()),
    }
}

fn dot_on(a: &[f64], b: &[f64], mask: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .zip(mask)
        .filter(|(_, &m)| m > 0.0)
        .map(|((x, y), _)| x * y)
        .sum()
}

/// Solve the normal problem on the grid of the compliance operator
/// `influence` (the half-space [`super::Influence`], a
/// [`super::DenseCompliance`] or any [`Compliance`]; the normal ↔
/// tangential coupling of a coupled operator is ignored here, see
/// [`super::coupled`]) for the undeformed gap
/// `gap` \[m\] (one value per element) and the target load or approach
/// (method and convergence criterion in the module docs).
///
/// # Errors
/// * [`ExactError::LengthMismatch`]: `gap.len() != grid.len()`;
/// * [`ExactError::NonFiniteInput`]: a gap value or the target is NaN/∞;
/// * [`ExactError::NonPositiveLoad`]: `Load(N)` with N ≤ 0;
/// * [`ExactError::NoContact`]: `Approach(δ)` with δ ≤ min(h);
/// * [`ExactError::InvalidOption`]: tolerance not positive, or 0 iterations;
/// * [`ExactError::NotConverged`]: the tolerance was not reached;
/// * [`ExactError::ContactAtGridEdge`]: pressure on an edge element (unless
///   allowed by the options).
pub fn solve_normal<C: Compliance + ?Sized>(
    influence: &C,
    gap: &[f64],
    target: NormalTarget,
    options: &NormalOptions,
) -> Result<NormalSolution, ExactError> {
    let grid = *influence.grid();
    let n = grid.len();
    if gap.len() != n {
        return Err(ExactError::LengthMismatch {
            expected: n,
            got: gap.len(),
        });
    }
    check_finite(gap)?;
    options.validate()?;
    let value = match target {
        NormalTarget::Load(v) | NormalTarget::Approach(v) => v,
    };
    if !value.is_finite() {
        return Err(ExactError::NonFiniteInput {
            index: usize::MAX,
            value,
        });
    }
    let min_gap = gap.iter().cloned().fold(f64::INFINITY, f64::min);
    let d_area = grid.element_area();
    let mut p = vec![0.0; n];
    let mut u = vec![0.0; n];
    match target {
        NormalTarget::Load(load) => {
            if load <= 0.0 {
                return Err(ExactError::NonPositiveLoad { load });
            }
            p.iter_mut().for_each(|v| *v = load / (d_area * n as f64));
        }
        NormalTarget::Approach(delta) => {
            if delta <= min_gap {
                return Err(ExactError::NoContact {
                    approach: delta,
                    min_gap,
                });
            }
            // initial guess: the interpenetration, scaled to fit A p ≈ δ − h in least squares
            for (pk, hk) in p.iter_mut().zip(gap) {
                *pk = (delta - hk).max(0.0);
            }
            influence.normal(&p, &mut u);
            let num: f64 = p.iter().zip(gap).map(|(pk, hk)| pk * (delta - hk)).sum();
            let den: f64 = p.iter().zip(&u).map(|(pk, uk)| pk * uk).sum();
            let s = num / den;
            p.iter_mut().for_each(|v| *v *= s);
        }
    }
    let mut g = vec![0.0; n];
    let mut t = vec![0.0; n];
    let mut r = vec![0.0; n];
    let mut changed: Vec<(usize, f64)> = Vec::new();
    let max_changed = 2 * (usize::BITS - n.leading_zeros()) as usize;
    let mut g_old = 1.0;
    let mut conjugate = false;
    let mut iteration = 0;
    let mut since_full = 0;
    influence.normal(&p, &mut u);
    let mut u_exact = true;
    loop {
        let n_c = p.iter().filter(|&&v| v > 0.0).count();
        if n_c == 0 {
            // cannot happen for valid data (the load scaling keeps p ≠ 0); report, never divide by 0
            return Err(ExactError::NotConverged {
                iterations: iteration,
                residual: f64::INFINITY,
                tolerance: options.tolerance,
            });
        }
        let approach = match target {
            NormalTarget::Load(_) => {
                p.iter()
                    .zip(&u)
                    .zip(gap)
                    .filter(|((pk, _), _)| **pk > 0.0)
                    .map(|((_, uk), hk)| uk + hk)
                    .sum::<f64>()
                    / n_c as f64
            }
            NormalTarget::Approach(delta) => delta,
        };
        for k in 0..n {
            g[k] = gap[k] + u[k] - approach;
        }
        let u_max = u.iter().cloned().fold(0.0, f64::max);
        let err = p
            .iter()
            .zip(&g)
            .map(|(pk, gk)| if *pk > 0.0 { gk.abs() } else { (-gk).max(0.0) })
            .fold(0.0, f64::max);
        let residual = err / u_max;
        if residual <= options.tolerance {
            if u_exact {
                return finish(influence, p, approach, iteration, residual, options);
            }
            // verify with a full product before accepting an updated u
            influence.normal(&p, &mut u);
            (u_exact, since_full) = (true, 0);
            continue;
        }
        if !residual.is_finite() || iteration == options.max_iterations {
            return Err(ExactError::NotConverged {
                iterations: iteration,
                residual,
                tolerance: options.tolerance,
            });
        }
        iteration += 1;
        // conjugate direction on the contact set
        let gg = dot_on(&g, &g, &p);
        let beta = if conjugate { gg / g_old } else { 0.0 };
        for k in 0..n {
            t[k] = if p[k] > 0.0 { g[k] + beta * t[k] } else { 0.0 };
        }
        g_old = gg;
        influence.normal(&t, &mut r);
        let r_mean = match target {
            NormalTarget::Load(_) => {
                r.iter()
                    .zip(&p)
                    .filter(|(_, &pk)| pk > 0.0)
                    .map(|(rk, _)| rk)
                    .sum::<f64>()
                    / n_c as f64
            }
            NormalTarget::Approach(_) => 0.0,
        };
        let rt = dot_on(&r, &t, &p) - r_mean * t.iter().sum::<f64>();
        let tau = if rt > 0.0 { dot_on(&g, &t, &p) / rt } else { 0.0 };
        // step, projection, re-entry of overlapping points; `changed` holds
        // the deviations of p from the linear step p − τ t
        changed.clear();
        let mut any_overlap = false;
        for k in 0..n {
            if p[k] > 0.0 {
                let v = p[k] - tau * t[k];
                if v < 0.0 {
                    changed.push((k, -v));
                }
                p[k] = v.max(0.0);
            } else if g[k] < 0.0 {
                p[k] = -tau * g[k];
                changed.push((k, p[k]));
                any_overlap = true;
            }
        }
        conjugate = !any_overlap;
        let scale = match target {
            NormalTarget::Load(load) => {
                let total = d_area * p.iter().sum::<f64>();
                if total > 0.0 {
                    load / total
                } else {
                    1.0
                }
            }
            NormalTarget::Approach(_) => 1.0,
        };
        p.iter_mut().for_each(|v| *v *= scale);
        // u = A p: updated from A t and a few columns while the contact set
        // barely changes, recomputed otherwise and every REFRESH steps
        since_full += 1;
        if changed.len() <= max_changed && since_full < REFRESH {
            for (uk, rk) in u.iter_mut().zip(&r) {
                *uk -= tau * rk;
            }
            for &(k, d) in &changed {
                influence.add_normal_column(k, d, &mut u);
            }
            u.iter_mut().for_each(|v| *v *= scale);
            u_exact = false;
        } else {
            influence.normal(&p, &mut u);
            (u_exact, since_full) = (true, 0);
        }
    }
}

/// Steps between full products A p when u is updated incrementally.
const REFRESH: usize = 16;

fn finish<C: Compliance + ?Sized>(
    influence: &C,
    pressure: Vec<f64>,
    approach: f64,
    iterations: usize,
    residual: f64,
    options: &NormalOptions,
) -> Result<NormalSolution, ExactError> {
    let grid = influence.grid();
    let p_max = pressure.iter().cloned().fold(0.0, f64::max);
    if !options.allow_edge_contact {
        let (mut n_edge, mut p_edge_max) = (0, 0.0f64);
        for j in 0..grid.ny {
            for i in 0..grid.nx {
                let pk = pressure[grid.index(i, j)];
                if grid.is_edge(i, j) && pk > 0.0 {
                    n_edge += 1;
                    p_edge_max = p_edge_max.max(pk);
                }
            }
        }
        if n_edge > 0 {
            return Err(ExactError::ContactAtGridEdge {
                n_edge,
                p_edge_max,
                p_max,
            });
        }
    }
    let n_contact = pressure.iter().filter(|&&v| v > 0.0).count();
    let d_area = grid.element_area();
    Ok(NormalSolution {
        load: d_area * pressure.iter().sum::<f64>(),
        area: d_area * n_contact as f64,
        p_max,
        approach,
        iterations,
        residual,
        n_contact,
        pressure,
    })
}
