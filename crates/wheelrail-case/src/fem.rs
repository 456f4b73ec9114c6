//! The raw `[fem]` and `[fem.rolling]` sections of a case file (the
//! `wheelrail fem` command's; their validation and the finite-element run
//! are the binary's for now).

use serde::Deserialize;
use wheelrail_core::RawQuantity;

/// `[fem]`: the finite-element meshes and solver.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawFem {
    /// `"hex20"` (default, the thesis' element) or `"hex8"` (a cross-check)
    pub element: Option<String>,
    /// block half-length along x (arc length on the wheel), a length
    pub half_length: Option<RawQuantity>,
    /// the same as a multiple of the contact semi-axis a (default 3.5)
    pub half_length_in_a: Option<f64>,
    /// block half-width along y, a length
    pub half_width: Option<RawQuantity>,
    /// the same as a multiple of the semi-axis b (default 4)
    pub half_width_in_b: Option<f64>,
    /// block depth below the contact surface, a length
    pub depth: Option<RawQuantity>,
    /// the same as a multiple of max(a, b) (default 5)
    pub depth_in_semi_axes: Option<f64>,
    /// growth ratio of the graded elements (default 2)
    pub growth: Option<f64>,
    /// element faces per grid cell along x and y: 1 (default) or 2
    pub faces_per_cell: Option<usize>,
    /// `"translated"` (default) or `"direct"`
    pub condensation: Option<String>,
    /// `"nested_dissection"` (default) or `"amd"`
    pub ordering: Option<String>,
    /// `[fem.rolling]`: the rolling runs of a `problem = "rolling"` case
    pub rolling: Option<RawFemRolling>,
}

/// `[fem.rolling]`.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawFemRolling {
    /// longitudinal creepages, one run each (default: `[contact] xi`)
    pub xi: Option<Vec<RawQuantity>>,
    /// also roll from rest in increments (the thesis' RBC); default true
    pub transient: Option<bool>,
    /// grid cells rolled per increment (default 1)
    pub cells_per_increment: Option<usize>,
    /// at most this many increments (default 400)
    pub max_increments: Option<usize>,
    /// an increment changing Fx, Fy by at most this fraction of μN ends the history (default 1e-6)
    pub steady_tolerance: Option<f64>,
    /// penalty stiffnesses in stick per unit area, each one steady run (Table 1)
    pub stiffness_in_stick: Option<Vec<RawQuantity>>,
}
