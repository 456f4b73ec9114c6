//! The raw `[table]` and `[table.fem]` sections of a case file (the
//! `wheelrail table build` command's; the build is the binary's), and
//! reading a table file.

use crate::models::{RawExact, RawFastsim, RawPolach};
use anyhow::{anyhow, Context, Result};
use serde::Deserialize;
use std::path::Path;
use wheelrail_contact::creep::table::{format, CreepTable};

/// `[table]`: what to tabulate and how finely.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawTable {
    /// the model to tabulate (default "exact")
    pub model: Option<String>,
    /// Poisson's ratios (default 0.28, 0.30)
    pub poisson: Option<Vec<f64>>,
    /// smallest and largest a/b (default 0.05, 20)
    pub ratio_min: Option<f64>,
    pub ratio_max: Option<f64>,
    /// first grid: nodes of ln(a/b), s, θ, ψ (default 9 each)
    pub initial_nodes: Option<[usize; 4]>,
    /// the most nodes per axis (default 33)
    pub max_nodes: Option<usize>,
    /// target interpolation error, a fraction of μN (default 0.004)
    pub tolerance: Option<f64>,
    pub max_passes: Option<usize>,
    pub refine_per_pass: Option<usize>,
    pub max_evaluations: Option<usize>,
    pub samples: Option<usize>,
    pub validation: Option<usize>,
    pub seed: Option<u64>,
    /// the model sections
    pub exact: Option<RawExact>,
    pub fastsim: Option<RawFastsim>,
    pub polach: Option<RawPolach>,
    /// `[table.fem]`: the finite-element model (`model = "fem"`)
    pub fem: Option<RawTableFem>,
}

/// `[table.fem]`: the crossed finite-element bodies of each tabulated
/// ellipse (`wheelrail_fem::creep`).
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawTableFem {
    /// cells per side of the contact grid (default 12)
    pub cells: Option<usize>,
    /// block half-length in multiples of a (default 3.5)
    pub half_length_in_a: Option<f64>,
    /// block half-width in multiples of b (default 4)
    pub half_width_in_b: Option<f64>,
    /// block depth in multiples of max(a, b) (default 5)
    pub depth_in_semi_axes: Option<f64>,
}

/// Reads a table file, naming it in every error.
pub fn read_table(path: &Path) -> Result<CreepTable> {
    let bytes = std::fs::read(path).with_context(|| format!("cannot read creep table {}", path.display()))?;
    format::from_bytes(&bytes).map_err(|e| anyhow!("{}: {e}", path.display()))
}
