//! Rolling contact of the FE bodies with creepage (Moas 1987 §4.2.2, §4.6,
//! Example #3): the exact solver's steady rolling and transient rolling
//! from rest ([`wheelrail_contact::exact::transient`]) on the condensed FE
//! compliance of an [`FeContact`], Coulomb friction with exact stick, the
//! normal–tangential coupling of the two finite bodies by the outer
//! iteration of [`wheelrail_contact::exact::solve_coupled`], and optionally
//! the thesis' penalty "stiffness in stick" in series
//! ([`wheelrail_contact::exact::Penalised`]).
//!
//! # Why a contact-fixed frame is valid here, and where it ends
//!
//! Steady rolling in the contact-fixed frame (slip T3 of
//! `exact::tangential`) needs bodies whose compliance does not change as
//! their material passes through the patch: the rail is an extrusion, the
//! wheel a surface of revolution meshed uniformly in angle, and the
//! condensation by translation ([`crate::model::Condensation::Translated`])
//! makes the FE compliance exactly invariant along x, as the bodies are.
//! What it neglects is the wheel's curvature over the meshed arc: the
//! block is a sector of the wheel (half-length ℓ of arc, 3.5 a by
//! default), and a load moved along it meets the same sector, not a
//! rotated one. The sector's ends sag ℓ²/(2R) below the tangent plane,
//! 0.22 mm or 1.6 % of ℓ for Example #3 (ℓ = 3.5 a = 13.7 mm, R = 419 mm),
//! and its end faces lean by ℓ/R = 1.9°: a body rolled through the patch
//! would meet these ends at other places, the contact-fixed model always
//! at the same. The cost is that of the block's ends, which the block-size
//! study of docs/fem.md measures (the finite-body effect).
//! The far supports (EDGE2 at ±ℓ, WTOP at the depth) are held fixed; the
//! thesis' RBC moved them rigidly with the wheel, which in the contact
//! frame is the same steady state.
//!
//! # Transient rolling (the thesis' RBC)
//!
//! The thesis prescribed the wheel's rigid motion in increments of
//! rotation θ and translation y with y ≠ Rθ (creepage ζ = (y − Rθ)/y,
//! eq. 4.2) and read the creep force off the reactions (RFPP, eq. 4.3).
//! Here an increment rolls a whole number m of grid cells, dq = m dx, with
//! the rigid slip dq (ξ, η) (+ spin); the state is carried from increment
//! to increment, and the history ends when an increment changes Fx and Fy
//! by less than [`TransientStop::tolerance`]·μN. With m = 1 its end value
//! is the steady solution (two methods, `tests/fe_rolling.rs`).

use crate::model::FeContact;
use wheelrail_contact::creep::Creepage;
use wheelrail_contact::exact::coupled::CoupledSolution;
use wheelrail_contact::exact::tangential::TangentialProblem;
use wheelrail_contact::exact::transient::{self, RollingState, TransientOptions};
use wheelrail_contact::exact::{solve_coupled, Compliance, DenseCompliance, ExactError, NormalTarget, Penalised};

/// The contact data of a rolling run: gap, load, friction, and the
/// optional penalty.
#[derive(Clone, Copy, Debug)]
pub struct RollingContact<'a> {
    /// the undeformed gap per cell of the FE model's grid \[m\]
    pub gap: &'a [f64],
    /// the normal load \[N\]
    pub load: f64,
    /// Coulomb's coefficient μ
    pub friction: f64,
    /// a penalty stiffness in stick per unit area \[Pa/m\] in series with the
    /// bodies (`None`: exact stick)
    pub penalty: Option<f64>,
}

/// When a transient history is steady.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TransientStop {
    /// an increment changing Fx and Fy by at most tolerance·μN ends the run [-]
    pub tolerance: f64,
    /// at most this many increments
    pub max_increments: usize,
}

impl Default for TransientStop {
    /// 1e-6 μN, 400 increments.
    fn default() -> Self {
        TransientStop {
            tolerance: 1e-6,
            max_increments: 400,
        }
    }
}

/// A transient history.
#[derive(Clone, Debug)]
pub struct TransientHistory {
    /// the pressed state before rolling, then one state per increment
    pub states: Vec<RollingState>,
    /// true if the last increment met [`TransientStop::tolerance`]
    pub steady: bool,
    /// the change of the last increment, max(|ΔFx|, |ΔFy|)/μN [-]
    pub last_change: f64,
}

/// Runs `f` with the compliance, penalised if `penalty` is given.
fn with_operator<R>(
    compliance: &DenseCompliance,
    penalty: Option<f64>,
    f: impl FnOnce(&dyn Compliance) -> Result<R, ExactError>,
) -> Result<R, ExactError> {
    match penalty {
        Some(k) => f(&Penalised::new(compliance, k)?),
        None => f(compliance),
    }
}

/// Steady rolling of the FE bodies with `creepage` (module docs).
///
/// # Errors
/// The exact solvers' ([`ExactError`]); a bad penalty.
pub fn steady(
    fe: &FeContact,
    contact: &RollingContact,
    creepage: Creepage,
    options: &TransientOptions,
) -> Result<CoupledSolution, ExactError> {
    steady_on(&fe.compliance, contact, creepage, options)
}

/// [`steady`] on the condensed compliance alone (the FE model's
/// factors dropped: what a creep-force model keeps per patch).
///
/// # Errors
/// As [`steady`].
pub fn steady_on(
    compliance: &DenseCompliance,
    contact: &RollingContact,
    creepage: Creepage,
    options: &TransientOptions,
) -> Result<CoupledSolution, ExactError> {
    with_operator(compliance, contact.penalty, |op| {
        solve_coupled(
            op,
            contact.gap,
            NormalTarget::Load(contact.load),
            contact.friction,
            TangentialProblem::Rolling(creepage),
            &options.normal,
            &options.tangential,
            &options.coupled,
        )
    })
}

/// Transient rolling from rest with `creepage`, `cells` grid cells per
/// increment, until steady (`stop`); `progress(increment, state)` is called
/// after each increment (module docs).
///
/// # Errors
/// The exact solvers' ([`ExactError`]), from any increment.
pub fn transient(
    fe: &FeContact,
    contact: &RollingContact,
    creepage: Creepage,
    cells: usize,
    stop: TransientStop,
    options: &TransientOptions,
    progress: &mut dyn FnMut(usize, &RollingState),
) -> Result<TransientHistory, ExactError> {
    let target = NormalTarget::Load(contact.load);
    let mu_n = contact.friction * contact.load;
    with_operator(&fe.compliance, contact.penalty, |op| {
        let mut states = vec![transient::start(op, contact.gap, target, contact.friction, options)?];
        let mut last_change = f64::INFINITY;
        for n in 1..=stop.max_increments {
            let prev = states.last().expect("the start is in");
            let next = transient::step(
                op,
                contact.gap,
                target,
                contact.friction,
                creepage,
                cells,
                prev,
                options,
            )?;
            let (a, b) = (&prev.solution.tangential, &next.solution.tangential);
            last_change = (a.fx - b.fx).abs().max((a.fy - b.fy).abs()) / mu_n;
            progress(n, &next);
            states.push(next);
            // the first increment starts from no traction: never steady
            if n > 1 && last_change <= stop.tolerance {
                return Ok(TransientHistory {
                    states,
                    steady: true,
                    last_change,
                });
            }
        }
        Ok(TransientHistory {
            states,
            steady: false,
            last_change,
        })
    })
}

/// The wheel's support reactions under a solution's tractions (the thesis'
/// RFPP, eq. 4.3): Σ over all supports of the wheel (x, y, z) \[N\], to be
/// set against −(Fx, Fy, N).
///
/// # Errors
/// The recovery's ([`crate::FemError`]).
pub fn wheel_reactions(fe: &FeContact, solution: &CoupledSolution) -> Result<[f64; 3], crate::FemError> {
    let t = &solution.tangential;
    let tractions: Vec<[f64; 3]> = solution
        .normal
        .pressure
        .iter()
        .zip(t.tx.iter().zip(&t.ty))
        .map(|(&p, (&x, &y))| [p, x, y])
        .collect();
    let (wheel, _) = fe.recover(&tractions)?;
    Ok(wheel.reaction_total)
}
