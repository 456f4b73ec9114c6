//! Kalker's exact theory of the elastic half-space: a boundary-element
//! solver for the normal and tangential contact problems (Kalker 1990,
//! *Three-Dimensional Elastic Bodies in Rolling Contact*, ch. 5; the modern
//! program of the same theory is CONTACT, Vollebregt & Kalker).
//!
//! | module | holds |
//! |---|---|
//! | [`error`] | typed errors [`ExactError`] |
//! | [`grid`] | the rectangular grid of elements over the potential contact area |
//! | [`influence`] | half-space influence coefficients (Boussinesq–Cerruti / Love) and their products, FFT or direct |
//! | [`compliance`] | the seam: the [`Compliance`] operator the solvers ask (products, local blocks, coupling, coarsening); the half-space and an explicit [`DenseCompliance`] implement it |
//! | [`gap`] | undeformed gap functions: Hertz quadratic, the thesis' Example #2 body, sampled gaps |
//! | [`normal`] | the normal problem: pressure ≥ 0, no penetration, given load or approach |
//! | [`tangential`] | the tangential problem: steady rolling and transient shift with Coulomb friction |
//! | [`coupled`] | coupled normal–tangential compliance: outer iteration between the two problems |
//! | [`transient`] | transient rolling from rest: increments of whole elements, the state carried |
//! | [`penalty`] | a penalty "stiffness in stick" in series with a compliance (the thesis' interface elements) |
//! | [`model`] | `exact` as a [`crate::creep::CreepModel`] |

pub mod compliance;
pub mod coupled;
pub mod error;
pub mod gap;
pub mod grid;
pub mod influence;
pub mod model;
pub mod normal;
pub mod penalty;
pub mod tangential;
pub mod transient;

pub use compliance::{Block, Compliance, DenseCompliance};
pub use coupled::{solve_coupled, CoupledOptions, CoupledSolution};
pub use error::ExactError;
pub use grid::Grid;
pub use influence::{Component, HalfSpace, Influence, Product};
pub use normal::{solve_normal, NormalOptions, NormalSolution, NormalTarget};
pub use penalty::Penalised;
pub use transient::{RollingState, TransientOptions};
