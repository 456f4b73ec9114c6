//! # wheelrail-curving
//!
//! Steady-state curving of a railway wheelset (the thesis' CURV: Moas 1987,
//! chapters 3 and 5): the five equilibrium equations with single-point or
//! two-point contact, creep forces from any [`wheelrail_contact::creep::CreepModel`],
//! solved by Newton's method with a forward-difference Jacobian and a dense
//! LU (faer), on the branches of the contact geometry.
//!
//! | module | holds |
//! |---|---|
//! | [`operating`] | [`Operating`] (speed, radius, direction, superelevation; cant deficiency and its inversions; the [`OperatingRange`] the model admits), [`WheelsetLoad`], sweeps of operating points ([`OperatingBase`], [`Sweep`]) |
//! | [`geometry`] | [`CurvingGeometry`]: the contact table cut into branches at the jumps, Hertz ellipses; [`TwoPoint`] at each jump |
//! | [`equations`] | creepages (eq 5.11) and the five residuals (eqs 3.41–3.51), [`residuals`] |
//! | [`newton`] | Newton's method: forward differences, LU, line search, bounds |
//! | [`problem`] | [`CurvingProblem`], [`NewtonOptions`], [`Terms`], [`Validity`] (the small-angle range a solution must lie in), [`PatchSource`] |
//! | [`patches`] | [`ProfilePatches`]: each contact's non-Hertzian patch from the profiles' gap at the current shift |
//! | [`solve`](mod@solve) | the regime logic, [`solve()`](fn@solve), [`sweep`] |
//! | [`solution`] | [`CurvingSolution`], [`ContactResult`], [`WheelSummary`], [`Regime`] |
//! | [`error`] | [`CurvingError`] |
//!
//! Frames, signs and the derivation of every equation: `docs/curving.md`.
//!
//! # References
//! * D.J. Moas, *Investigation of the finite element method for computing
//!   wheel/rail contact forces in steady curving*, M.S. thesis, Virginia
//!   Tech, 1987, §3.4 and §5.1–5.4.
//! * M.L. Nagurka, *Curving performance of rail passenger vehicles*, PhD
//!   thesis, MIT, 1983 (the creepages, eq 5.11 of Moas).
//! * D. Boocock, Steady-state motion of railway vehicles on curved track,
//!   J. Mech. Eng. Sci. 11 (1969) 556–566; D.E. Newland, Steering a
//!   flexible railway truck on curved track, J. Eng. Ind. 91 (1969) 908–918.
#![warn(missing_docs)]

pub mod equations;
pub mod error;
pub mod geometry;
pub mod newton;
pub mod operating;
pub mod patches;
pub mod problem;
pub mod solution;
pub mod solve;

pub use equations::{residuals, Equations, Evaluation, Scales, EQUATION_NAMES};
pub use error::CurvingError;
pub use geometry::{CurvingGeometry, PointGeometry, TwoPoint, WheelsetGeometry};
pub use operating::{
    CurveDirection, Operating, OperatingBase, OperatingRange, OutOfRange, Sweep, SweepVariable, WheelsetLoad,
    STANDARD_GRAVITY,
};
pub use patches::{ContactKey, ProfilePatches};
pub use problem::{CurvingProblem, NewtonOptions, PatchSource, Terms, Validity};
pub use solution::{ContactKind, ContactResult, CurvingSolution, Regime, SpinMomentSource, WheelSummary};
pub use solve::{solve, sweep};
pub use wheelrail_geometry::Side as Wheel;
