//! # wheelrail-contact
//!
//! Contact mechanics of wheel/rail contact patches: kernels that take
//! numbers and return numbers (no I/O). Stands on `wheelrail-core` and, for
//! the gap surfaces of real profiles, `wheelrail-geometry`.
//!
//! | module | holds |
//! |---|---|
//! | [`hertz`] | exact Hertz: [`hertz::ellipse`] (semi-axes, p0, approach; Carlson elliptic integrals), [`hertz::stresses`] (stresses under the centre, τ_max, τ_oct) |
//! | [`kalker`] | Kalker's linear theory: [`kalker::coefficients`] (C11, C22, C23 from Table E.3 and its asymptotes), [`kalker::matrix`] (creep-force matrix, sign convention) |
//! | [`creep`] | creep-force models behind one trait [`creep::CreepModel`]: [`creep::linear`], [`creep::heuristic`], [`creep::fastsim`], [`creep::polach`] (and [`exact::model`]); [`creep::registry`] names them with their options ([`creep::ModelSpec`]); sign convention |
//! | [`exact`] | Kalker's exact half-space theory by boundary elements: grid, influence, the compliance seam ([`exact::Compliance`]: half-space, dense), normal and tangential solvers, coupled outer iteration |
//! | [`problem`] | the wheel/rail contact problem on it: [`problem::shape`] (gap per patch), [`problem::extent`] (potential contact area), [`problem::sharing`] (load shared by a wheel's patches), [`problem::regions`] (region cuts), [`problem::force`] (tangential problem, force target), [`problem::onset`] (flange onset); typed [`problem::ProblemError`] |
//! | [`literature`] | every published number used here, with its citation |
//! | [`error`] | typed errors carrying the offending numbers |
//!
//! Frames and signs: `x` is the rolling direction, `y` lateral, `a` the
//! semi-axis along `x`, `b` along `y`, `g = a/b`; the gap is
//! `h = A x² + B y²` (docs/conventions.md, Moas 1987 eq 2.1). The equations
//! as implemented, the creep-matrix sign convention and the limits of
//! validity are collected in `docs/contact.md`.
//!
//! ```
//! use wheelrail_contact::hertz::{HertzGeometry, HertzSolution};
//! use wheelrail_contact::kalker::CreepMatrix;
//! use wheelrail_core::{Material, MaterialPair};
//!
//! // 0.46 m wheel on a rail head of 0.3 m crown radius, 100 kN.
//! let geometry = HertzGeometry::from_radii(0.46, f64::INFINITY, f64::INFINITY, 0.3);
//! let steel = MaterialPair::same(Material::steel());
//! let hertz = HertzSolution::solve(&geometry, 100e3, &steel).unwrap();
//! assert!(hertz.a > hertz.b && hertz.p0 > 1e9);
//! let creep = CreepMatrix::from_hertz(&hertz, &steel).unwrap();
//! let f = creep.forces(1e-3, 0.0, 0.0);
//! assert!(f.f_long < 0.0); // the force opposes the wheel's slip
//! ```
#![warn(missing_docs)]

pub mod creep;
pub mod error;
pub mod exact;
pub mod hertz;
pub mod kalker;
pub mod literature;
pub mod problem;

pub use error::{CreepError, HertzError, KalkerError};
pub use hertz::{HertzEllipse, HertzGeometry, HertzSolution};
pub use kalker::{CreepMatrix, KalkerCoefficients};
