//! Kalker's linear theory of rolling contact for a Hertz ellipse
//! (Moas 1987, section 2.3, eqs 2.11–2.12).
//!
//! [`coefficients`] gives the dimensionless C11, C22, C23 (Kalker's Table
//! E.3) and C33 for any axis ratio and Poisson's ratio; [`c33`] holds the
//! C33 table, computed by this crate's exact half-space solver (it is not
//! Kalker's published column); [`matrix`] scales them into the creep-force
//! matrix and states its sign convention.
//!
//! # References
//!
//! - J.J. Kalker, *Three-Dimensional Elastic Bodies in Rolling Contact*,
//!   Kluwer 1990, Appendix E.
//! - D.J. Moas, thesis 1987, section 2.3.

pub mod c33;
pub mod coefficients;
pub mod matrix;

pub use coefficients::KalkerCoefficients;
pub use matrix::{CreepMatrix, LinearCreepForces};
