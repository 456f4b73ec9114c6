//! The crate's typed errors: each carries the numbers that locate the cause.

use thiserror::Error;

/// Errors of element evaluation, constraints, assembly and the solve.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum FemError {
    /// The Jacobian determinant det(∂x/∂ξ) is not positive at a point of an
    /// element: the element is inverted or degenerate (a node order that is
    /// not VTK's, or a mapping that folds the mesh).
    #[error("element {element}: Jacobian determinant {det:e} ≤ 0 at parent point ({:.4}, {:.4}, {:.4})", point[0], point[1], point[2])]
    NonPositiveJacobian {
        /// element index in the mesh
        element: usize,
        /// the determinant \[m³ per unit parent volume\]
        det: f64,
        /// parent coordinates (r, s, t) where it was found
        point: [f64; 3],
    },
    /// Young's modulus or Poisson's ratio out of range.
    #[error(
        "invalid isotropic material: E = {youngs_modulus:e} Pa (need > 0), ν = {poisson_ratio} (need −1 < ν < 0.5)"
    )]
    InvalidMaterial {
        /// the given Young's modulus \[Pa\]
        youngs_modulus: f64,
        /// the given Poisson's ratio \[-\]
        poisson_ratio: f64,
    },
    /// A DOF index beyond the mesh's 3 × (number of nodes).
    #[error("DOF {dof} out of range (the mesh has {n_dof} DOFs)")]
    DofOutOfRange {
        /// the offending DOF index
        dof: usize,
        /// number of DOFs of the mesh
        n_dof: usize,
    },
    /// Two different enforced values meet on one DOF or one tied group.
    #[error("DOF {dof}: conflicting enforced displacements {first:e} m and {second:e} m")]
    ConflictingConstraint {
        /// a DOF of the group where the conflict was found
        dof: usize,
        /// the first value \[m\]
        first: f64,
        /// the second value \[m\]
        second: f64,
    },
    /// A node set name the mesh does not have.
    #[error("the mesh has no node set named {name:?}")]
    UnknownNodeSet {
        /// the requested name
        name: String,
    },
    /// Every DOF is constrained: there is nothing to solve for.
    #[error("every DOF is constrained: no unknown left")]
    NoFreeDof,
    /// The reduced stiffness is not positive definite: the constraints leave
    /// a rigid-body motion free, or the mesh has a detached part.
    #[error("stiffness not positive definite (Cholesky pivot failed in column {pivot} of the permuted reduced system): constraints leave a rigid-body mode free?")]
    NotPositiveDefinite {
        /// the column of the permuted reduced matrix whose pivot failed
        pivot: usize,
    },
    /// Contact tractions given for another number of cells than the grid's
    #[error("contact tractions for {got} cells given, the contact grid has {cells}")]
    TractionLength {
        /// cells of the contact grid
        cells: usize,
        /// entries given
        got: usize,
    },
    /// A right-hand side of the wrong length.
    #[error("right-hand side has {got} rows, the mesh has {n_dof} DOFs")]
    RhsLength {
        /// rows given
        got: usize,
        /// DOFs of the mesh
        n_dof: usize,
    },
    /// faer or METIS failed outside the numerics (out of memory, index overflow).
    #[error("sparse factorisation: {what}")]
    Sparse {
        /// the failure reported by the library
        what: String,
    },
}
