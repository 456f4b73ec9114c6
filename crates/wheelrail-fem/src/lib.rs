//! Finite-element wheel and rail bodies (the thesis' chapter 4: FEMG, RBC,
//! RFPP around ABAQUS), condensed onto the potential-contact surface so that
//! the exact contact solver of `wheelrail-contact` takes them as a compliance
//! in place of the half-space influence coefficients.
//!
//! Frames: every body is meshed in the contact frame of the exact solver,
//! x along the rolling direction, y lateral, z the contact normal pointing
//! from the rail into the wheel (see docs/fem.md).
//!
//! # Map
//!
//! | module | what |
//! | --- | --- |
//! | [`mesh`] | hexahedral meshes: the structured block; the wheel (surface of revolution) and rail (extrusion) blocks around a contact with the thesis' node sets, their potential-contact faces on the exact solver's grid; analytic and real-profile bodies |
//! | [`element`] | Gauss rules, Hex8/Hex20 shape functions, Jacobian, K_e, strain energy |
//! | [`material`] | isotropic elasticity, D in Voigt order xx yy zz yz xz xy |
//! | [`constraint`] | fixed and tied DOFs, the map to the reduced unknowns |
//! | [`assembly`] | the sparsity pattern once, values per material in parallel |
//! | [`solve`] | sparse Cholesky (AMD or METIS), static solves, reactions |
//! | [`stress`] | Gauss-point and nodal stresses, von Mises, principal stresses |
//! | [`condense`] | the bodies' flexibility on the contact grid: the FE compliance of the exact solver |
//! | [`creep`] | `fem` as a creep-force model of a Hertz ellipse (the crossed bodies of its curvatures), for tables and curving |
//! | [`cache`] | built FE contact models kept per mesh and contact location |
//! | [`model`] | the FE contact model: both bodies meshed, factorised and condensed (by translation along x) into the exact solver's compliance; recovery of the fields |
//! | [`rolling`] | steady and transient rolling with creepage on the FE compliance (exact stick, or the thesis' penalty), the reaction check |
//! | [`statics`] | the thesis' supports, factorised bodies, displacements, stresses and reactions from the contact tractions |
//! | [`load`] | consistent nodal forces of surface tractions on element faces |
//! | [`vtk`] | `.vtu` files of a mesh and its results for ParaView |

// Index loops mirror the sums of the formulas (Σₐ, Σᵢⱼ) in this crate.
#![allow(clippy::needless_range_loop)]

pub mod assembly;
pub mod cache;
pub mod condense;
pub mod constraint;
pub mod creep;
pub mod element;
pub mod error;
pub mod load;
pub mod material;
pub mod mesh;
pub mod model;
pub mod rolling;
pub mod solve;
pub mod statics;
pub mod stress;
pub mod vtk;

pub use constraint::{Constraints, DofMap};
pub use error::FemError;
pub use material::Isotropic;
pub use solve::{Ordering, SolverOptions, SolverStats, StaticSolver};
