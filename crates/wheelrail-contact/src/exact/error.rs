//! Typed errors of the exact (boundary-element) half-space theory; each
//! carries the offending numbers.

use thiserror::Error;
use wheelrail_core::fmt::Sig;

/// Why a grid, an elastic half-space or a contact problem of the exact
/// theory could not be set up or solved.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum ExactError {
    /// The grid has no elements in one direction, or its extent is not a
    /// finite interval of positive length.
    #[error("invalid grid: nx = {nx}, ny = {ny} must be ≥ 1 and x ∈ [{}, {}] m, \
         y ∈ [{}, {}] m finite intervals of positive length", Sig(*.x_min), Sig(*.x_max), Sig(*.y_min), Sig(*.y_max))]
    InvalidGrid {
        /// elements along x
        nx: usize,
        /// elements along y
        ny: usize,
        /// x_min \[m\]
        x_min: f64,
        /// x_max \[m\]
        x_max: f64,
        /// y_min \[m\]
        y_min: f64,
        /// y_max \[m\]
        y_max: f64,
    },
    /// The combined shear modulus is not positive and finite, or Poisson's
    /// ratio is outside [0, 0.5].
    #[error("invalid half-space: G = {} Pa must be positive and finite, ν = {} in [0, 0.5]", Sig(*.shear_modulus), Sig(*.poisson_ratio))]
    InvalidHalfSpace {
        /// G \[Pa\]
        shear_modulus: f64,
        /// ν [-]
        poisson_ratio: f64,
    },
    /// An input field has the wrong length for the grid.
    #[error("field of length {got} given for a grid of {expected} elements")]
    LengthMismatch {
        /// grid.len()
        expected: usize,
        /// the field's length
        got: usize,
    },
    /// An input is NaN or infinite (`index` is the first offending element
    /// of a field, or `usize::MAX` for a scalar input).
    #[error("non-finite input {} at element {index}", Sig(*.value))]
    NonFiniteInput {
        /// flat element index, `usize::MAX` for a scalar
        index: usize,
        /// the value
        value: f64,
    },
    /// The prescribed total normal load is zero or negative.
    #[error("normal load N = {} N must be positive", Sig(*.load))]
    NonPositiveLoad {
        /// N \[N\]
        load: f64,
    },
    /// A solver option is out of range.
    #[error("solver option {name} = {} is out of range ({expected})", Sig(*.value))]
    InvalidOption {
        /// the option
        name: &'static str,
        /// its value
        value: f64,
        /// what was expected
        expected: &'static str,
    },
    /// The prescribed approach is not larger than the smallest gap: the
    /// bodies do not touch.
    #[error("no contact: approach δ = {} m does not exceed the smallest gap min(h) = {} m", Sig(*.approach), Sig(*.min_gap))]
    NoContact {
        /// δ \[m\]
        approach: f64,
        /// min(h) \[m\]
        min_gap: f64,
    },
    /// The iterative solver did not reach its tolerance.
    #[error("not converged after {iterations} iterations: residual {} > tolerance {}", Sig(*.residual), Sig(*.tolerance))]
    NotConverged {
        /// iterations done
        iterations: usize,
        /// last residual [-]
        residual: f64,
        /// the tolerance asked for [-]
        tolerance: f64,
    },
    /// The outer iteration between the normal and the tangential problem of
    /// a coupled compliance ([`super::coupled`]) did not settle: the last
    /// relative change of pressure or traction is still above the tolerance.
    #[error("coupled normal–tangential iteration not converged after {iterations} iterations: \
         last relative change {} > tolerance {}", Sig(*.change), Sig(*.tolerance))]
    CouplingNotConverged {
        /// outer iterations done
        iterations: usize,
        /// max(‖Δp‖∞/‖p‖∞, ‖Δt‖∞/‖t‖∞) of the last iteration [-]
        change: f64,
        /// the tolerance asked for [-]
        tolerance: f64,
    },
    /// The converged contact area touches the edge of the grid (pressure >
    /// 0 on an edge element): the potential contact area is too small and
    /// the solution is cut off there.
    #[error("the contact area touches the grid edge: {n_edge} edge elements carry pressure, \
         up to {} Pa (p_max = {} Pa); enlarge the potential contact area", Sig(*.p_edge_max), Sig(*.p_max))]
    ContactAtGridEdge {
        /// edge elements with p > 0
        n_edge: usize,
        /// largest pressure on an edge element \[Pa\]
        p_edge_max: f64,
        /// largest pressure anywhere \[Pa\]
        p_max: f64,
    },
}
