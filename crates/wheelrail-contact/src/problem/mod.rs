//! The wheel/rail contact problem on Kalker's exact half-space theory
//! ([`crate::exact`]): from the undeformed gap of one or several patches to
//! their pressures and tractions, with the potential contact area found
//! automatically and the load shared between the patches of one wheel.
//!
//! # Steps
//!
//! 1. **Gap** ([`shape`]): per patch a [`GapShape`] — a Hertz quadratic,
//!    the thesis' Example #2 bodies, or one contact region's
//!    [`wheelrail_geometry::GapSurface`] on its own reference plane.
//! 2. **Potential contact area** ([`extent`]): given, or found from the gap
//!    (the interpenetration box at a trial approach, refitted to the
//!    contact found and enlarged by a margin).
//! 3. **Normal problem, load sharing** ([`sharing`]): one patch under its
//!    load or approach ([`solve_patch`]); several patches of a wheel under
//!    one common vertical approach carrying the wheel load ([`share_load`],
//!    [`solve_wheel`]).
//! 4. **Regions and cuts** ([`regions`]): contact that reaches the cut
//!    between two regions is refused unless allowed ([`CutContact`]).
//! 5. **Tangential problem** ([`force`]): steady rolling, or the transient
//!    shift by a rigid shift or a force target (Cattaneo–Mindlin). The
//!    [`NormalPatch`] keeps its grid, gap and influence coefficients, so the
//!    tangential problem can be re-solved for other creepages without the
//!    normal one.
//!
//! # Assumptions
//!
//! One planar elastic half-space per contact region (its reference plane,
//! `wheelrail_geometry::gap`); the regions of a wheel are independent
//! half-spaces (no elastic coupling between them) pressed by one common
//! vertical approach of the wheel, each along its own normal by
//! `dz cos θ_i`; the tangential forces' vertical parts do not enter the
//! load balance. No contact at a given approach is a value (`None`), not
//! an error.
//!
//! ```
//! use wheelrail_contact::exact::NormalTarget;
//! use wheelrail_contact::problem::{solve_patch, GapShape, ProblemOptions};
//! use wheelrail_core::{Material, MaterialPair};
//!
//! // a ball of radius 0.1 m on a flat, 10 kN, 24 × 24 elements
//! let shape = GapShape::Hertz { a_coef: 5.0, b_coef: 5.0 };
//! let steel = MaterialPair::same(Material::steel());
//! let options = ProblemOptions { nx: 24, ny: 24, ..ProblemOptions::default() };
//! let patch = solve_patch(&shape, NormalTarget::Load(10e3), &steel, &options).unwrap().unwrap();
//! assert!((patch.normal.load - 10e3).abs() < 1e-6 * 10e3);
//! // pulled apart: no contact, as a value
//! assert!(solve_patch(&shape, NormalTarget::Approach(-1e-6), &steel, &options).unwrap().is_none());
//! ```

pub mod error;
pub mod extent;
pub mod force;
pub mod onset;
pub mod regions;
pub mod shape;
pub mod sharing;

pub use error::ProblemError;
pub use extent::{solve_patch, NormalPatch};
pub use force::{shift_for_force, solve_tangential, ShiftTarget, TangentialPatch, TangentialProblem};
pub use onset::flange_onset_before;
pub use regions::{cut_contact, plane_inclination, region_cuts, solve_wheel, surface_region, CutContact, WheelPatch};
pub use shape::GapShape;
pub use sharing::{share_load, Region, VerticalLoad};

use crate::exact::tangential::TangentialOptions;
use crate::exact::NormalOptions;

/// The potential contact area.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Extent {
    /// found from the gap ([`extent`]) and enlarged by this fraction of the
    /// contact's half-size
    Auto {
        /// the enlargement [-] (0.15 by default)
        margin: f64,
    },
    /// given: `[x_min, x_max, y_min, y_max]` \[m\] in the patch frame
    Given([f64; 4]),
}

/// Default elements along x and y.
pub const DEFAULT_GRID: usize = 64;
/// Default enlargement of the automatic extent (fraction of the half-size).
pub const DEFAULT_MARGIN: f64 = 0.15;

/// Options of the contact problem.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProblemOptions {
    /// elements along x (rolling) per patch
    pub nx: usize,
    /// elements along y (lateral) per patch
    pub ny: usize,
    /// the potential contact area
    pub extent: Extent,
    /// the normal solver (its `allow_edge_contact` is set per solve by the extent rule)
    pub normal: NormalOptions,
    /// the tangential solver
    pub tangential: TangentialOptions,
    /// accept contact that reaches the cut between two regions
    /// ([`CutContact`] on the patch instead of [`ProblemError::RegionsJoin`])
    pub allow_joined_regions: bool,
}

impl Default for ProblemOptions {
    /// 64 × 64 elements, automatic extent with margin 0.15, the solvers'
    /// defaults, joined regions refused.
    fn default() -> Self {
        ProblemOptions {
            nx: DEFAULT_GRID,
            ny: DEFAULT_GRID,
            extent: Extent::Auto { margin: DEFAULT_MARGIN },
            normal: NormalOptions::default(),
            tangential: TangentialOptions::default(),
            allow_joined_regions: false,
        }
    }
}
