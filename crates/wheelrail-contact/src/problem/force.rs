//! The tangential problem on a solved normal patch: steady rolling at given
//! creepages, or the transient shift by a rigid shift or by a force target.
//!
//! # Force target (Cattaneo–Mindlin)
//!
//! A shift along `x` (or `y`) giving the tangential force `F` on the wheel:
//! on a circular Hertz contact, Cattaneo–Mindlin's partial slip gives the
//! shift proportional to
//!
//! ```text
//!   q(F) = 1 − (1 − |F|/(μN))^(2/3)                (Johnson 1985 eq 7.44)
//!   s    = q · 3 μ N (2 − ν) / (8 G a)             (identical bodies, G, ν)
//! ```
//!
//! nearly so on any patch; the shift is found by Illinois regula falsi
//! ([`wheelrail_core::numeric::illinois`]) on `q(F(s)) − q(F_target)` to
//! `|F − F_target| ≤ 1e-6 μN`, from a bracket `[0, s_hi]` with `s_hi`
//! starting at `μ δ / 2` (full slip is near `μ δ (2 − ν)/(2 (1 − ν))` on a
//! circle) and doubled until `q(F(s_hi))` passes the target. The force
//! opposes the shift.
//!
//! # References
//! * K.L. Johnson, *Contact Mechanics*, Cambridge University Press (1985),
//!   §7.1, eqs 7.43–7.44.

use super::error::ProblemError;
use super::extent::NormalPatch;
use crate::creep::Creepage;
use crate::exact::tangential::{solve_rolling, solve_shift, RigidShift, TangentialOptions, TangentialSolution};
use std::cell::{Cell, RefCell};
use wheelrail_core::numeric::{illinois, Bracket, RootError};

/// What drives a transient shift.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ShiftTarget {
    /// a rigid shift and rotation of the wheel relative to the rail
    Rigid(RigidShift),
    /// the tangential force on the wheel along x \[N\] (shift along x only)
    ForceX(f64),
    /// the tangential force on the wheel along y \[N\] (shift along y only)
    ForceY(f64),
}

/// The tangential problem on a normal patch.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TangentialProblem {
    /// steady rolling at the creepages, Coulomb friction μ
    Rolling {
        /// μ [-]
        friction: f64,
        /// ξ, η [-], φ \[1/m\]
        creepage: Creepage,
    },
    /// transient shift of bodies at rest, Coulomb friction μ
    Shift {
        /// μ [-]
        friction: f64,
        /// the rigid shift or the force it must give
        target: ShiftTarget,
    },
}

/// A solved tangential problem.
#[derive(Clone, Debug, PartialEq)]
pub struct TangentialPatch {
    /// tractions, slip, element states and totals
    pub solution: TangentialSolution,
    /// the rigid shift used (transient shift; found for a force target)
    pub shift: Option<RigidShift>,
}

/// Largest doublings of the shift bracket.
const BRACKET_DOUBLINGS: usize = 40;
/// Largest regula falsi iterations on the shift.
const SHIFT_ITERATIONS: usize = 80;
/// Tolerance on the force, a fraction of μN.
pub const FORCE_TOLERANCE: f64 = 1e-6;

/// The tangential problem `problem` on the pressure of `patch`.
pub fn solve_tangential(
    patch: &NormalPatch,
    problem: &TangentialProblem,
    options: &TangentialOptions,
) -> Result<TangentialPatch, ProblemError> {
    match *problem {
        TangentialProblem::Rolling { friction, creepage } => Ok(TangentialPatch {
            solution: solve_rolling(&patch.influence, &patch.normal.pressure, friction, creepage, options).map_err(
                |source| ProblemError::Tangential {
                    problem: "steady rolling",
                    source,
                },
            )?,
            shift: None,
        }),
        TangentialProblem::Shift { friction, target } => {
            let (along_x, force) = match target {
                ShiftTarget::Rigid(s) => {
                    return Ok(TangentialPatch {
                        solution: shift(patch, friction, s, options)?,
                        shift: Some(s),
                    })
                }
                ShiftTarget::ForceX(f) => (true, f),
                ShiftTarget::ForceY(f) => (false, f),
            };
            let (solution, s) = shift_for_force(patch, friction, along_x, force, options)?;
            Ok(TangentialPatch {
                solution,
                shift: Some(s),
            })
        }
    }
}

fn shift(
    patch: &NormalPatch,
    friction: f64,
    s: RigidShift,
    options: &TangentialOptions,
) -> Result<TangentialSolution, ProblemError> {
    solve_shift(&patch.influence, &patch.normal.pressure, friction, s, options).map_err(|source| {
        ProblemError::Tangential {
            problem: "transient shift",
            source,
        }
    })
}

/// The rigid shift along x (`along_x`) or y that gives the tangential force
/// `force` \[N\] on the wheel (module docs), and the solution there.
pub fn shift_for_force(
    patch: &NormalPatch,
    friction: f64,
    along_x: bool,
    force: f64,
    options: &TangentialOptions,
) -> Result<(TangentialSolution, RigidShift), ProblemError> {
    let mu_n = friction * patch.normal.load;
    if force.abs() >= mu_n {
        return Err(ProblemError::Sliding {
            force: force.abs(),
            limit: mu_n,
        });
    }
    let q_of = |f: f64| 1.0 - (1.0 - (f.abs() / mu_n).min(1.0)).powf(2.0 / 3.0);
    let q_target = q_of(force);
    let direction = -force.signum();
    let rigid = |s: f64| {
        if along_x {
            RigidShift {
                sx: direction * s,
                ..RigidShift::default()
            }
        } else {
            RigidShift {
                sy: direction * s,
                ..RigidShift::default()
            }
        }
    };
    let component = |t: &TangentialSolution| if along_x { t.fx } else { t.fy };
    let mut hi_s = 0.5 * friction * patch.normal.approach.abs().max(1e-9);
    let mut sol = shift(patch, friction, rigid(hi_s), options)?;
    let mut hi_q = q_of(component(&sol));
    let mut grow = 0;
    while hi_q < q_target {
        hi_s *= 2.0;
        sol = shift(patch, friction, rigid(hi_s), options)?;
        hi_q = q_of(component(&sol));
        grow += 1;
        if grow > BRACKET_DOUBLINGS {
            return Err(ProblemError::ForceNotReached { force, shift: hi_s });
        }
    }
    let last = RefCell::new((hi_s, sol));
    let last_force = Cell::new(f64::NAN);
    let bracket = Bracket::new(0.0, -q_target, hi_s, hi_q - q_target);
    let root = bracket.and_then(|bracket| {
        illinois(
            |s| {
                let t = shift(patch, friction, rigid(s), options)?;
                let f = component(&t);
                last_force.set(f);
                *last.borrow_mut() = (s, t);
                Ok(q_of(f) - q_target)
            },
            bracket,
            SHIFT_ITERATIONS,
            |_, _| (last_force.get() - force).abs() <= FORCE_TOLERANCE * mu_n,
        )
    });
    match root {
        Ok(r) => {
            let (s, t) = last.into_inner();
            if s == r.x {
                Ok((t, rigid(s)))
            } else {
                // the bracket's end was the root: solved there already
                Ok((shift(patch, friction, rigid(r.x), options)?, rigid(r.x)))
            }
        }
        Err(RootError::Function(e)) => Err(e),
        Err(RootError::NotConverged { iterations, .. }) => Err(ProblemError::ForceNotFound {
            force,
            iterations,
            last_force: last_force.get(),
        }),
        Err(RootError::NotBracketed { .. }) => Err(ProblemError::ForceNotReached { force, shift: hi_s }),
    }
}
