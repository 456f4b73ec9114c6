//! The problem definition: geometry, load, friction, creep model, options.

use crate::geometry::CurvingGeometry;
use crate::operating::WheelsetLoad;
use crate::patches::ProfilePatches;
use serde::Serialize;
use wheelrail_contact::creep::CreepModel;

/// Options of Newton's method (Moas 1987 §5.1–5.3 and beyond).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct NewtonOptions {
    /// δ: convergence when ‖dz‖∞ of the **scaled** unknowns is below this
    /// (Moas eq 5.8; scales in [`crate::equations::Scales`]) [-] (1e-9)
    pub step_tolerance: f64,
    /// and every scaled residual (forces / W, moments / (W a)) is below this [-] (1e-9)
    pub residual_tolerance: f64,
    /// c: relative forward-difference step `ε = c |z_j|`, floored at `c`
    /// for `z_j = 0` (scaled unknowns are of order 1; Moas eqs 5.9–5.10) [-] (1e-4)
    pub jacobian_step: f64,
    /// most Newton iterations per regime attempt (50)
    pub max_iterations: usize,
    /// backtracking line search on the residual norm (halving the step up
    /// to 30 times while ‖F‖₂ does not decrease) (true)
    pub line_search: bool,
    /// largest Newton step of the lateral shift \[m\] (0.5 mm): a damped step
    /// so that an iterate does not fly across several branches
    pub max_shift_step: f64,
    /// largest Newton step of the yaw angle \[rad\] (5 mrad): with saturated
    /// creep forces the equations have roots at any yaw (the lateral creep
    /// force no longer grows with η), and an undamped step can land on one
    /// far outside the small-angle model; the whole step is scaled down
    /// so that `|Δθ|` is at most this
    pub max_yaw_step: f64,
}

impl Default for NewtonOptions {
    fn default() -> Self {
        NewtonOptions {
            step_tolerance: 1e-9,
            residual_tolerance: 1e-9,
            jacobian_step: 1e-4,
            max_iterations: 50,
            line_search: true,
            max_shift_step: 0.5e-3,
            max_yaw_step: 5e-3,
        }
    }
}

/// Switches of terms of the equations, for the closed-form tests (all on by default).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct Terms {
    /// the spin creepage φ (eq 5.11b); off: φ = 0 at every contact
    pub spin_creepage: bool,
    /// the lateral resultant of the normal forces, `−Σ N sin(φ ± δ)`, in the
    /// lateral equation (the gravitational stiffness); off: dropped there only
    pub gravitational_stiffness: bool,
}

impl Default for Terms {
    fn default() -> Self {
        Terms {
            spin_creepage: true,
            gravitational_stiffness: true,
        }
    }
}

/// The range in which the model's small-angle equations are trusted
/// (docs/curving.md §4, §9). A converged solution outside it is rejected
/// with [`crate::CurvingError::OutOfValidity`]: the equations linearise the
/// yaw (`sin θ ≈ θ`, `cos θ ≈ 1`, the contact point's longitudinal shift
/// `r θ tan ε` left out of the lever arms) and the creepages
/// (eq 5.11 is first order in θ and in the creepages).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Validity {
    /// largest |θ| \[rad\] (0.05: `1 − cos θ` ≤ 1.25e-3, `θ − sin θ` ≤ 2.1e-5)
    pub max_yaw: f64,
    /// largest |ξ| and |η| at a loaded contact [-] (0.05: beyond it the creep
    /// forces are fully saturated on any patch and the linear creepage
    /// kinematics of eq 5.11 no longer hold)
    pub max_creepage: f64,
}

impl Default for Validity {
    fn default() -> Self {
        Validity {
            max_yaw: 0.05,
            max_creepage: 0.05,
        }
    }
}

/// Everything that does not change along a sweep.
#[derive(Clone, Copy, Debug)]
pub struct CurvingProblem<'a> {
    /// the contact geometry (branches, jumps, Hertz ellipses)
    pub geometry: &'a CurvingGeometry,
    /// the wheelset load
    pub load: WheelsetLoad,
    /// μ [-]: Coulomb friction coefficient at every contact
    pub friction: f64,
    /// the creep-force model (`Heuristic` is the thesis' choice)
    pub model: &'a dyn CreepModel,
    /// Newton options
    pub newton: NewtonOptions,
    /// term switches
    pub terms: Terms,
    /// the range of validity a solution must lie in
    pub validity: Validity,
    /// where each contact's patch comes from
    pub patches: PatchSource<'a>,
}

/// Where the creep model's patch of each contact comes from
/// (docs/curving.md §11).
#[derive(Clone, Copy, Debug, Default)]
pub enum PatchSource<'a> {
    /// the Hertz ellipse of the contact point's curvatures, `a, b ∝ N^(1/3)`
    /// ([`crate::geometry`]); every model
    #[default]
    Hertz,
    /// the real gap of the profiles at the current shift, one region per
    /// contact ([`crate::patches`]); models that take a non-Hertzian patch
    /// (`exact`)
    Profiles(&'a ProfilePatches),
}

impl PatchSource<'_> {
    /// `"hertz"` or `"profiles"` (the case-file value).
    pub fn name(&self) -> &'static str {
        match self {
            PatchSource::Hertz => "hertz",
            PatchSource::Profiles(_) => "profiles",
        }
    }
}
