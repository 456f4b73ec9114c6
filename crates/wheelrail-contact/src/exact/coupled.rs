//! Coupled normal–tangential compliance: the normal and the tangential
//! problem of a [`Compliance`] with `A_nt ≠ 0` (finite bodies of different
//! shape, or dissimilar materials), solved by an outer iteration between
//! the two problems, as CONTACT does for dissimilar materials (Kalker 1990
//! §5.3, "Panagiotopoulos' process").
//!
//! # Problem
//!
//! With the coupled displacements
//!
//! ```text
//! u_n = A_nn p + A_nt t,        u_t = A_tn p + A_tt t
//! ```
//!
//! the normal problem ([`super::normal`]) holds for the deformed distance
//! `e = (h + A_nt t) − δ + A_nn p`, and the tangential problem
//! ([`super::tangential`]) for the slip with `u_t` in place of `A_tt t`:
//! rolling `s = w − ∂(A_tt t + A_tn p)/∂x` (T3), shift
//! `s = w + A_tt t + A_tn p` (T4; both the pressure and the shift applied
//! in one step from the unloaded state, `u_previous = 0`).
//!
//! # Method
//!
//! Fixed-point (block Gauss–Seidel) iteration, starting from `t⁰ = 0`:
//!
//! ```text
//! pᵏ = normal problem with the gap h + A_nt tᵏ⁻¹
//! tᵏ = tangential problem on pᵏ with the extra displacement A_tn pᵏ,
//!      Newton warm-started from tᵏ⁻¹
//! changeᵏ = max( ‖pᵏ − pᵏ⁻¹‖∞ / ‖pᵏ‖∞,  max_k |tᵏ_k − tᵏ⁻¹_k| / max_k |tᵏ_k| )
//! ```
//!
//! (`|t_k|` the length of the traction vector of element k; a traction
//! that is zero before and after changes by 0). Converged when
//! `changeᵏ ≤ tolerance` ([`CoupledOptions`]); the first iteration
//! (`k = 1`, no predecessor) never is. After [`CoupledOptions::max_iterations`]
//! the solve ends in [`ExactError::CouplingNotConverged`] with the last
//! change. If an iteration gives the same pressure and coupling
//! displacement bit for bit as the one before, the tangential problem is
//! unchanged and its solution is reused (so that a zero coupling block
//! reproduces the uncoupled solvers exactly). An operator that is not
//! coupled ([`Compliance::coupled`] false) is solved in one pass: the
//! uncoupled normal problem, then the tangential one.
//!
//! The iteration converges linearly, at a rate set by the strength of the
//! coupling (for the half-space of dissimilar materials, by Kalker's
//! difference parameter K); each iteration costs one normal and one
//! warm-started tangential solve.
//!
//! # References
//! * J.J. Kalker, *Three-Dimensional Elastic Bodies in Rolling Contact*,
//!   Kluwer 1990, §5.3 (the coupled problem and its iterative solution).
//! * E.A.H. Vollebregt, *User guide for CONTACT* (Vtech CMCC report 20-01):
//!   the outer iteration between normal and tangential problems for
//!   dissimilar materials.

use super::compliance::Compliance;
use super::error::ExactError;
use super::normal::{solve_normal, NormalOptions, NormalSolution, NormalTarget};
use super::tangential::{solve_kind, TangentialOptions, TangentialProblem, TangentialSolution, TractionStart};

/// Options of the outer iteration of [`solve_coupled`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CoupledOptions {
    /// tolerance on the relative change of pressure and traction between
    /// two outer iterations (module docs) [-]
    pub tolerance: f64,
    /// largest number of outer iterations
    pub max_iterations: usize,
}

impl Default for CoupledOptions {
    /// tolerance 1e-8, at most 50 outer iterations.
    fn default() -> Self {
        CoupledOptions {
            tolerance: 1e-8,
            max_iterations: 50,
        }
    }
}

impl CoupledOptions {
    /// Checks a positive finite tolerance and at least two iterations (the
    /// first has no predecessor to measure a change against;
    /// [`ExactError::InvalidOption`]).
    pub fn validate(&self) -> Result<(), ExactError> {
        if !(self.tolerance > 0.0 && self.tolerance.is_finite()) {
            return Err(ExactError::InvalidOption {
                name: "coupled.tolerance",
                value: self.tolerance,
                expected: "positive and finite",
            });
        }
        if self.max_iterations < 2 {
            return Err(ExactError::InvalidOption {
                name: "coupled.max_iterations",
                value: self.max_iterations as f64,
                expected: "≥ 2",
            });
        }
        Ok(())
    }
}

/// The solution of the coupled problem.
#[derive(Clone, Debug, PartialEq)]
pub struct CoupledSolution {
    /// the normal solution of the last outer iteration (its gap includes
    /// the coupling displacement A_nt t of the iteration before)
    pub normal: NormalSolution,
    /// the tangential solution on that pressure
    pub tangential: TangentialSolution,
    /// outer iterations done (1 for an uncoupled operator)
    pub iterations: usize,
    /// relative change of the last iteration (module docs; 0 for an
    /// uncoupled operator) [-]
    pub change: f64,
}

/// max_k |a_k − b_k| / max_k |a_k| over vectors of `dim` components per
/// element (0 if both are zero).
fn relative_change(new: &[&[f64]], old: &[&[f64]]) -> f64 {
    let n = new[0].len();
    let (mut d, mut m) = (0.0_f64, 0.0_f64);
    for k in 0..n {
        let (mut dk, mut mk) = (0.0, 0.0);
        for (a, b) in new.iter().zip(old) {
            dk += (a[k] - b[k]).powi(2);
            mk += a[k] * a[k];
        }
        d = d.max(dk.sqrt());
        m = m.max(mk.sqrt());
    }
    if d == 0.0 {
        0.0
    } else {
        d / m
    }
}

/// The normal problem (gap `gap` \[m\], `target`) and the tangential
/// problem `problem` (friction μ = `friction`) of a possibly coupled
/// compliance `op`, by the outer iteration of the module docs.
///
/// # Errors
/// Those of [`solve_normal`] and of the tangential solvers, from any outer
/// iteration; [`ExactError::InvalidOption`] for bad [`CoupledOptions`];
/// [`ExactError::CouplingNotConverged`] with the last change after
/// `max_iterations` outer iterations.
#[allow(clippy::too_many_arguments)]
pub fn solve_coupled<C: Compliance + ?Sized>(
    op: &C,
    gap: &[f64],
    target: NormalTarget,
    friction: f64,
    problem: TangentialProblem,
    normal_options: &NormalOptions,
    tangential_options: &TangentialOptions,
    options: &CoupledOptions,
) -> Result<CoupledSolution, ExactError> {
    solve_coupled_with(
        op,
        gap,
        target,
        friction,
        problem,
        Carried::default(),
        normal_options,
        tangential_options,
        options,
    )
}

/// What a step of a history carries into [`solve_coupled_with`]: a
/// tangential displacement offset added to the slip (for transient rolling
/// ([`super::transient`]): minus the previous step's displacement
/// difference, convected), and a traction to start Newton from.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Carried<'a> {
    /// (u_x, u_y) \[m\] per element, added to the slip as `A_tn p` is
    pub offset: Option<(&'a [f64], &'a [f64])>,
    /// the first tangential solve's warm start
    pub start: Option<TractionStart<'a>>,
}

/// [`solve_coupled`] with a carried displacement offset and warm start
/// ([`Carried`]).
#[allow(clippy::too_many_arguments)]
pub(crate) fn solve_coupled_with<C: Compliance + ?Sized>(
    op: &C,
    gap: &[f64],
    target: NormalTarget,
    friction: f64,
    problem: TangentialProblem,
    carried: Carried,
    normal_options: &NormalOptions,
    tangential_options: &TangentialOptions,
    options: &CoupledOptions,
) -> Result<CoupledSolution, ExactError> {
    options.validate()?;
    if !op.coupled() {
        let normal = solve_normal(op, gap, target, normal_options)?;
        let tangential = solve_kind(
            op,
            &normal.pressure,
            friction,
            problem,
            carried.offset,
            tangential_options,
            carried.start,
        )?;
        return Ok(CoupledSolution {
            normal,
            tangential,
            iterations: 1,
            change: 0.0,
        });
    }
    let n = op.grid().len();
    if gap.len() != n {
        return Err(ExactError::LengthMismatch {
            expected: n,
            got: gap.len(),
        });
    }
    let mut h = vec![0.0; n];
    let mut un = vec![0.0; n];
    let (mut ux, mut uy) = (vec![0.0; n], vec![0.0; n]);
    // the previous iterate: normal and tangential solution, coupling displacement
    let mut prev: Option<(NormalSolution, TangentialSolution, Vec<f64>, Vec<f64>)> = None;
    let mut change = f64::INFINITY;
    for iteration in 1..=options.max_iterations {
        match &prev {
            Some((_, t, _, _)) => op.normal_from_tangential(&t.tx, &t.ty, &mut un),
            None => un.iter_mut().for_each(|v| *v = 0.0),
        }
        for ((hk, gk), uk) in h.iter_mut().zip(gap).zip(&un) {
            *hk = gk + uk;
        }
        let normal = solve_normal(op, &h, target, normal_options)?;
        op.tangential_from_normal(&normal.pressure, &mut ux, &mut uy);
        if let Some((ox, oy)) = carried.offset {
            if ox.len() != n || oy.len() != n {
                return Err(ExactError::LengthMismatch {
                    expected: n,
                    got: if ox.len() != n { ox.len() } else { oy.len() },
                });
            }
            ux.iter_mut().zip(ox).for_each(|(u, o)| *u += o);
            uy.iter_mut().zip(oy).for_each(|(u, o)| *u += o);
        }
        let tangential = match &prev {
            Some((pn, pt, pux, puy)) if pn.pressure == normal.pressure && *pux == ux && *puy == uy => pt.clone(),
            _ => {
                let start = match &prev {
                    Some((_, t, _, _)) => Some(TractionStart { tx: &t.tx, ty: &t.ty }),
                    None => carried.start,
                };
                solve_kind(
                    op,
                    &normal.pressure,
                    friction,
                    problem,
                    Some((&ux, &uy)),
                    tangential_options,
                    start,
                )?
            }
        };
        if let Some((pn, pt, _, _)) = &prev {
            let dp = relative_change(&[&normal.pressure], &[&pn.pressure]);
            let dt = relative_change(&[&tangential.tx, &tangential.ty], &[&pt.tx, &pt.ty]);
            change = dp.max(dt);
            if change <= options.tolerance {
                return Ok(CoupledSolution {
                    normal,
                    tangential,
                    iterations: iteration,
                    change,
                });
            }
        }
        prev = Some((normal, tangential, ux.clone(), uy.clone()));
    }
    Err(ExactError::CouplingNotConverged {
        iterations: options.max_iterations,
        change,
        tolerance: options.tolerance,
    })
}
