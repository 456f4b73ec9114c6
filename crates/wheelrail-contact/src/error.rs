//! Typed errors of the contact kernels; each carries the offending numbers.

use thiserror::Error;
use wheelrail_core::fmt::Sig;

/// Why a Hertz problem could not be solved.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum HertzError {
    /// A relative curvature is zero or negative: the gap `A x² + B y²` is not
    /// positive definite, the contact is conformal or non-Hertzian.
    #[error("relative curvatures A = {} 1/m and B = {} 1/m must both be positive (conformal or non-Hertzian contact)", Sig(*.a_curv), Sig(*.b_curv))]
    NonPositiveCurvature {
        /// A [1/m], curvature sum in the rolling direction
        a_curv: f64,
        /// B [1/m], curvature sum in the lateral direction
        b_curv: f64,
    },
    /// The normal load is zero or negative: no contact.
    #[error("normal load N = {} N must be positive", Sig(*.normal_load))]
    NonPositiveLoad {
        /// N \[N\]
        normal_load: f64,
    },
    /// An input is NaN or infinite.
    #[error("non-finite input: A = {} 1/m, B = {} 1/m, N = {} N, E* = {} Pa", Sig(*.a_curv), Sig(*.b_curv), Sig(*.normal_load), Sig(*.e_star))]
    NonFiniteInput {
        /// A [1/m]
        a_curv: f64,
        /// B [1/m]
        b_curv: f64,
        /// N \[N\]
        normal_load: f64,
        /// E* \[Pa\]
        e_star: f64,
    },
    /// The contact modulus is not positive (bad material data).
    #[error("contact modulus E* = {} Pa must be positive and finite", Sig(*.e_star))]
    InvalidModulus {
        /// E* \[Pa\]
        e_star: f64,
    },
    /// Poisson's ratio used for the subsurface stresses is outside [0, 0.5].
    #[error("Poisson's ratio ν = {} must lie in [0, 0.5]", Sig(*.nu))]
    InvalidPoissonRatio {
        /// ν [-]
        nu: f64,
    },
    /// The eccentricity equation did not converge (should not happen for
    /// valid input with B/A or A/B up to ~1e297; reported rather than hidden).
    /// All numbers are finite.
    #[error("eccentricity equation not converged after {iterations} iterations \
         (last iterate b/a = exp({}), residual of ln(B/A) {})", Sig(*.ln_b_over_a), Sig(*.residual))]
    NotConverged {
        /// Newton iterations done
        iterations: usize,
        /// residual of ln(B/A) at the last iterate that could be evaluated [-]
        residual: f64,
        /// ln(b/a) of that iterate [-] (the logarithm, because b/a itself
        /// may not be representable when the solver fails)
        ln_b_over_a: f64,
    },
    /// The inputs are valid but the contact ellipse is outside the range of
    /// `f64`: a semi-axis or the approach overflows or underflows (e.g. E*
    /// of 1e-300 Pa). Carries the inputs, which are finite.
    #[error("the contact ellipse for A = {} 1/m, B = {} 1/m, N = {} N, E* = {} Pa \
         is outside the range of double-precision numbers (a semi-axis or the approach overflows or underflows)", Sig(*.a_curv), Sig(*.b_curv), Sig(*.normal_load), Sig(*.e_star))]
    OutOfRange {
        /// A [1/m]
        a_curv: f64,
        /// B [1/m]
        b_curv: f64,
        /// N \[N\]
        normal_load: f64,
        /// E* \[Pa\]
        e_star: f64,
    },
}

/// Why Kalker's creep coefficients could not be evaluated.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum KalkerError {
    /// The semi-axes are not both positive and finite.
    #[error("semi-axes a = {} m and b = {} m must be positive and finite", Sig(*.a), Sig(*.b))]
    InvalidSemiAxes {
        /// a \[m\], along the rolling direction
        a: f64,
        /// b \[m\], lateral
        b: f64,
    },
    /// Poisson's ratio outside Kalker's range [0, 0.5].
    #[error("Poisson's ratio ν = {} must lie in [0, 0.5]", Sig(*.nu))]
    InvalidPoissonRatio {
        /// ν [-]
        nu: f64,
    },
    /// The combined shear modulus is not positive and finite.
    #[error("combined shear modulus G = {} Pa must be positive and finite", Sig(*.g))]
    InvalidShearModulus {
        /// G \[Pa\]
        g: f64,
    },
}

/// Why a creep-force model could not be evaluated.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum CreepError {
    /// Kalker's coefficients could not be evaluated for the patch.
    #[error(transparent)]
    Kalker(#[from] KalkerError),
    /// The normal load is not positive and finite.
    #[error("normal load N = {} N must be positive and finite", Sig(*.n))]
    InvalidNormalLoad {
        /// N \[N\]
        n: f64,
    },
    /// The friction coefficient is not positive and finite.
    #[error("friction coefficient μ = {} must be positive and finite", Sig(*.mu))]
    InvalidFriction {
        /// μ [-]
        mu: f64,
    },
    /// A creepage is not finite or beyond the accepted range
    /// (|ξ|, |η| ≤ 1e6, |φ| ≤ 1e9 1/m).
    #[error("creepages must be finite with |ξ|, |η| ≤ 1e6 and |φ| ≤ 1e9 1/m: ξ = {}, η = {}, φ = {} 1/m", Sig(*.xi), Sig(*.eta), Sig(*.phi))]
    InvalidCreepage {
        /// ξ [-]
        xi: f64,
        /// η [-]
        eta: f64,
        /// φ \[1/m\]
        phi: f64,
    },
    /// A model parameter is out of its range.
    #[error("{model}: parameter {name} = {} is out of range ({expected})", Sig(*.value))]
    InvalidParameter {
        /// the model
        model: &'static str,
        /// the parameter
        name: &'static str,
        /// its value
        value: f64,
        /// what was expected
        expected: &'static str,
    },
    /// The model cannot work on this kind of contact patch.
    #[error("the {model} creep model needs a Hertzian (elliptic) contact patch")]
    UnsupportedPatch {
        /// the model
        model: &'static str,
    },
    /// The exact half-space solver failed (no contact, not converged,
    /// contact at the grid edge, ...), with its own numbers.
    #[error("exact theory: {0}")]
    Exact(#[from] crate::exact::ExactError),
    /// A model outside this crate (the finite-element bodies of
    /// `wheelrail-fem`) failed, with its message.
    #[error("{model}: {message}")]
    External {
        /// the model
        model: &'static str,
        /// what failed, in the model's words
        message: String,
    },
    /// The `table` model was asked for a point outside its table.
    #[error("{quantity} = {value:.5} is outside the creep table ({count} tabulated, {min:.5} … {max:.5}); build a table that covers it (wheelrail table build) or use the model it was built from")]
    TableRange {
        /// which table parameter
        quantity: &'static str,
        /// the value asked for
        value: f64,
        /// the smallest tabulated value
        min: f64,
        /// the largest tabulated value
        max: f64,
        /// how many values the table has along that parameter
        count: usize,
    },
}
