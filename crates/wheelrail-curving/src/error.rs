//! Typed errors of the curving solver, carrying the offending numbers.

use wheelrail_contact::problem::ProblemError;
use wheelrail_contact::{CreepError, HertzError};
use wheelrail_core::fmt::Sig;
use wheelrail_geometry::{GeometryError, Side};

/// The unknowns of a regime as text, 4 significant digits, SI:
/// `x, θ, N_L, N_R, β̇` (single point) or `θ, N_inner, N_outer, N_other, β̇`
/// (two point), named by the regime's order ([`crate::Equations`]).
fn unknowns(u: &[f64; 5]) -> String {
    let v: Vec<String> = u.iter().map(|x| format!("{x:.4e}")).collect();
    format!(
        "[{}] (single point: x, θ, N_L, N_R, β̇; two-point: θ, N_inner, N_outer, N_other, β̇; SI)",
        v.join(", ")
    )
}

/// The five residuals as text, 4 significant digits.
fn residual_list(r: &[f64; 5]) -> String {
    let v: Vec<String> = r.iter().map(|x| format!("{x:.4e}")).collect();
    format!("[{}]", v.join(", "))
}

/// Why a curving computation failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CurvingError {
    /// Newton's method did not meet both tolerances within the iteration
    /// limit (or stalled): the last iterate, its residuals and the equation
    /// with the largest scaled residual.
    #[error(
        "Newton did not converge after {iterations} iterations: worst equation {worst_equation} \
         (scaled residual {worst_residual:.4e}); last iterate {}, residuals {} (lateral, vertical: N; yaw, roll, spin: N·m)",
        unknowns(iterate),
        residual_list(residuals)
    )]
    NotConverged {
        /// the last iterate, in the unknowns of its regime ([`crate::Regime`]), SI
        iterate: [f64; 5],
        /// the five residuals at that iterate (N and N·m)
        residuals: [f64; 5],
        /// the largest residual scaled by the axle load (and the semi-gauge for moments) [-]
        worst_residual: f64,
        /// name of the equation with the largest scaled residual
        worst_equation: &'static str,
        /// iterations done
        iterations: usize,
    },
    /// Newton converged, but to a solution outside the range in which the
    /// small-angle equations hold ([`crate::Validity`]): with saturated
    /// creep forces the equations have roots at any yaw, and such a root
    /// is not a steady state of the model.
    #[error(
        "solution outside the model's validity: {which} = {value:.4e}, beyond ±{limit:.4e} \
         (converged unknowns {})",
        unknowns(iterate)
    )]
    OutOfValidity {
        /// the converged iterate, in the unknowns of its regime ([`crate::Regime`]), SI
        iterate: [f64; 5],
        /// the quantity out of range: `yaw`, or `xi`/`eta` of a contact
        /// (`xi_left_tread`, `eta_left_flange`, …)
        which: String,
        /// its value (rad for the yaw, – for creepages)
        value: f64,
        /// the limit it exceeds
        limit: f64,
    },
    /// The iteration produced a non-finite number.
    #[error("non-finite value in {what} at iterate {}", unknowns(iterate))]
    NonFinite {
        /// which quantity
        what: &'static str,
        /// the iterate at which it appeared (SI)
        iterate: [f64; 5],
    },
    /// The equilibrium needs a tensile contact force: the wheel lifts off
    /// (the wheelset tips over).
    #[error("the {wheel} wheel lifts: normal force {} N < 0", Sig(*.n))]
    WheelLift {
        /// the unloaded wheel
        wheel: Side,
        /// its normal force \[N\]
        n: f64,
    },
    /// The regimes bounced between branches without settling.
    #[error("no regime found after {visits} regime changes (last shift {} m)", Sig(*.shift))]
    RegimeCycle {
        /// regime changes tried
        visits: usize,
        /// the last lateral shift \[m\]
        shift: f64,
    },
    /// The lateral shift left the range of the contact table.
    #[error("lateral shift {} m outside the contact table [{}, {}] m", Sig(*.shift), Sig(*.min), Sig(*.max))]
    OutOfTable {
        /// the requested shift \[m\]
        shift: f64,
        /// smallest shift of the table \[m\]
        min: f64,
        /// largest shift of the table \[m\]
        max: f64,
    },
    /// A Hertz contact could not be solved at a table row (e.g. conformal
    /// contact with `B ≤ 0`).
    #[error("no Hertz ellipse for the {side} contact at shift {} m: {source}", Sig(*.shift))]
    Hertz {
        /// the wheel
        side: Side,
        /// the table shift \[m\]
        shift: f64,
        /// the cause
        source: HertzError,
    },
    /// The creep model failed.
    #[error("creep model: {0}")]
    Creep(#[from] CreepError),
    /// The contact geometry failed.
    #[error("contact geometry: {0}")]
    Geometry(#[from] GeometryError),
    /// An input is out of range.
    #[error("invalid input {field} = {}: {reason}", Sig(*.value))]
    InvalidInput {
        /// the field (case-file key where there is one)
        field: &'static str,
        /// its value
        value: f64,
        /// why it is rejected
        reason: &'static str,
    },
    /// No Hertz ellipse is known near this shift (the Hertz problem failed
    /// at a table row, e.g. conformal contact with `B ≤ 0`).
    #[error("no Hertz ellipse for the {side} contact near shift {} m", Sig(*.shift))]
    NoEllipse {
        /// the wheel
        side: Side,
        /// the shift \[m\]
        shift: f64,
    },
    /// No shift was found near a jump at which both contact points of the
    /// jumping wheel touch (their gaps agree to
    /// [`crate::geometry::TWO_POINT_GAP`]): the best bracket and gap.
    #[error("no two-point contact of the {side} wheel near shift {} m: \
         the gaps of its two points differ by {} m at best", Sig(*.shift), Sig(*.gap))]
    TwoPointNotFound {
        /// the jumping wheel
        side: Side,
        /// the best shift found \[m\]
        shift: f64,
        /// the gap difference of the two points there \[m\]
        gap: f64,
    },
    /// The rigid contact states fold at a shift where the wheel touches at
    /// one point on both sides: the roll jumps (the wheelset snaps to a
    /// state rolled further onto its flange) with no two-point state
    /// joining the two (docs/curving.md §8, "Folds"). The geometry beyond
    /// cannot be reached continuously; the table's shift range must stop
    /// short of it.
    #[error(
        "the rigid contact states fold at shift {} m: the {side} wheel touches at one point \
         on both sides and the roll jumps from {} to {} rad, with no two-point contact joining \
         the two states (the flange-climb branch of the rigid wheelset ends there); limit the \
         table's shift range to within ±{} m (shift_min / shift_max in [geometry])",
        Sig(*.shift), Sig(*.roll_inner), Sig(*.roll_outer), Sig(.shift.abs() * 0.999)
    )]
    RigidFold {
        /// the wheel whose contact jumps
        side: Side,
        /// the fold shift \[m\]
        shift: f64,
        /// the roll of the state reached from the centre \[rad\]
        roll_inner: f64,
        /// the roll of the state beyond \[rad\]
        roll_outer: f64,
    },
    /// The table has no contact rows to build the curving geometry from.
    #[error("the contact table has fewer than 2 rows")]
    EmptyTable,
    /// No contact region of the profiles holds the contact point of the
    /// equations (`contact_patch = "profiles"`).
    #[error(
        "no contact region of the {side} wheel's profile gap at shift {shift:.6e} m holds the contact point at \
         y_wheel = {y_wheel:.6e} m (contact_patch = \"profiles\"; \"hertz\" takes the Hertz ellipse)"
    )]
    NoPatch {
        /// the wheel
        side: Side,
        /// the shift \[m\]
        shift: f64,
        /// the contact point's wheel-profile coordinate \[m\]
        y_wheel: f64,
    },
    /// The contact reaches the edge of its potential contact area even
    /// after the area was found again (`contact_patch = "profiles"`).
    #[error(
        "the {side} contact's patch at shift {shift:.6e} m under N = {normal_force:.6e} N reaches the edge of its \
         potential contact area after a refit (contact_patch = \"profiles\": the gap surface ends at its sampling \
         half-width, 20 mm, or the grid cannot hold the patch)"
    )]
    PatchTooSmall {
        /// the wheel
        side: Side,
        /// the shift \[m\]
        shift: f64,
        /// the normal force \[N\]
        normal_force: f64,
    },
    /// The creep model gave no spin moment on a profile patch.
    #[error("the creep model \"{model}\" gives no spin moment on a profile patch (contact_patch = \"profiles\" needs model = \"exact\")")]
    NoSpinMoment {
        /// the model's name
        model: &'static str,
    },
    /// The wheel/rail contact problem on a profile patch failed.
    #[error("contact problem: {0}")]
    Problem(#[from] ProblemError),
}
