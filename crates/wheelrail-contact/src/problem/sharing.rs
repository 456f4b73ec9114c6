//! The load shared by several patches of one wheel.
//!
//! One vertical approach `dz` of the wheel toward its rail is common to all
//! its contact regions; region `i`, whose plane is inclined by `θ_i` in the
//! track's cross-section, is pressed along its normal by `dz cos θ_i` and
//! carries `N_i(dz cos θ_i)`. The wheel's vertical load `Q` fixes `dz`:
//!
//! ```text
//!   Σ_i N_i(dz cos θ_i) cos θ_i = Q
//! ```
//!
//! solved by Illinois regula falsi ([`wheelrail_core::numeric::illinois`])
//! on `F(dz)^(2/3) − Q^(2/3)`, nearly linear in `dz` (Hertz: `N ∝ δ^(3/2)`),
//! to `|F − Q| ≤ 1e-7 Q`. The bracket's upper end is twice the Hertz-like
//! estimate of the first region alone carrying `Q`, doubled (up to 12
//! times) until the regions carry `Q`; the grids found there hold the
//! contact of every smaller approach and are kept for the iteration (a
//! lateral edge may then be the end of a gap surface: edge contact is
//! accepted on them). The tangential forces' vertical parts are neglected
//! (the normal load alone balances `Q`).

use super::error::ProblemError;
use super::extent::{solve_patch, NormalPatch};
use super::shape::GapShape;
use super::ProblemOptions;
use crate::exact::NormalTarget;
use std::cell::Cell;
use wheelrail_core::numeric::{illinois, Bracket, RootError};
use wheelrail_core::MaterialPair;

/// One patch of a wheel: its gap and the cosine of its plane's inclination
/// in the track's cross-section (the vertical part of its normal; 1 for a
/// single horizontal patch).
#[derive(Clone, Debug, PartialEq)]
pub struct Region {
    /// the undeformed gap
    pub shape: GapShape,
    /// cos θ: the vertical part of the plane's normal [-]
    pub vertical: f64,
}

/// What fixes the normal problem of a wheel's patches.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum VerticalLoad {
    /// the wheel's vertical load Q \[N\] (one patch: its normal load Q / cos θ)
    Load(f64),
    /// the wheel's vertical approach dz \[m\] (each patch: dz cos θ_i)
    Approach(f64),
}

/// Largest doublings of the bracket's upper approach.
const BRACKET_DOUBLINGS: usize = 12;
/// Largest regula falsi iterations on the common approach.
const LOAD_ITERATIONS: usize = 60;
/// Relative tolerance on Σ N_i cos θ_i = Q.
pub const LOAD_TOLERANCE: f64 = 1e-7;

/// The normal problems of all `regions` under one vertical load or
/// approach (module docs). One entry per region: `None` where the approach
/// does not close it; under a load, a region the final approach does not
/// close keeps its grid with a zero pressure.
pub fn share_load(
    regions: &[Region],
    load: VerticalLoad,
    materials: &MaterialPair,
    options: &ProblemOptions,
) -> Result<Vec<Option<NormalPatch>>, ProblemError> {
    match (load, regions.len() > 1) {
        (VerticalLoad::Load(q), false) => {
            let r = &regions[0];
            Ok(vec![solve_patch(
                &r.shape,
                NormalTarget::Load(q / r.vertical),
                materials,
                options,
            )?])
        }
        (VerticalLoad::Approach(dz), _) => regions
            .iter()
            .map(|r| solve_patch(&r.shape, NormalTarget::Approach(dz * r.vertical), materials, options))
            .collect(),
        (VerticalLoad::Load(q), true) => {
            let mut dz_hi =
                2.0 * regions[0].shape.approach_estimate(q / regions[0].vertical, materials) / regions[0].vertical;
            let mut grids: Vec<Option<NormalPatch>> = Vec::new();
            for _ in 0..BRACKET_DOUBLINGS {
                // grids that hold the contact of every dz ≤ dz_hi
                grids = regions
                    .iter()
                    .map(|r| solve_patch(&r.shape, NormalTarget::Approach(dz_hi * r.vertical), materials, options))
                    .collect::<Result<_, _>>()?;
                let carried: f64 = grids
                    .iter()
                    .zip(regions)
                    .map(|(p, r)| p.as_ref().map_or(0.0, |p| p.normal.load * r.vertical))
                    .sum();
                if carried >= q {
                    break;
                }
                dz_hi *= 2.0;
            }
            if grids.iter().all(Option::is_none) {
                return Err(ProblemError::NoRegionCloses {
                    load: q,
                    approach: dz_hi,
                });
            }
            let carried = Cell::new(0.0);
            let mut total = |dz: f64| -> Result<f64, ProblemError> {
                let mut f = 0.0;
                for (p, r) in grids.iter_mut().zip(regions) {
                    let Some(p) = p else { continue };
                    let approach = dz * r.vertical;
                    match p.resolve(NormalTarget::Approach(approach), &options.normal)? {
                        Some(n) => {
                            f += n.load * r.vertical;
                            p.normal = n;
                        }
                        None => {
                            p.normal.pressure.iter_mut().for_each(|v| *v = 0.0);
                            p.normal.load = 0.0;
                            p.normal.area = 0.0;
                            p.normal.p_max = 0.0;
                            p.normal.n_contact = 0;
                            p.normal.approach = approach;
                        }
                    }
                }
                carried.set(f);
                Ok(f)
            };
            let g = |f: f64| f.cbrt().powi(2) - q.cbrt().powi(2);
            let f_hi = total(dz_hi)?;
            let root = Bracket::new(0.0, g(0.0), dz_hi, g(f_hi)).and_then(|bracket| {
                illinois(
                    |dz| total(dz).map(g),
                    bracket,
                    LOAD_ITERATIONS,
                    |_, _| (carried.get() - q).abs() <= LOAD_TOLERANCE * q,
                )
            });
            match root {
                Ok(_) => Ok(grids),
                Err(RootError::Function(e)) => Err(e),
                Err(RootError::NotBracketed { .. }) => Err(ProblemError::LoadNotFound {
                    load: q,
                    iterations: 0,
                    approach: dz_hi,
                    carried: f_hi,
                }),
                Err(RootError::NotConverged { iterations, last, .. }) => Err(ProblemError::LoadNotFound {
                    load: q,
                    iterations,
                    approach: last,
                    carried: carried.get(),
                }),
            }
        }
    }
}
