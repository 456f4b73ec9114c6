//! The patches of a contact case and the library calls that solve them
//! (`wheelrail_contact::problem`): each library error is told again naming
//! the case-file key it comes from.

use super::{ContactCase, GapKind, LoadSpec, Problem, ShiftTarget};
use crate::geometry;
use anyhow::{anyhow, bail, Result};
use serde::Serialize;
use wheelrail_contact::exact::tangential::{RigidShift, TangentialSolution};
use wheelrail_contact::exact::ExactError;
use wheelrail_contact::problem::{
    share_load, solve_tangential, solve_wheel, surface_region, CutContact, GapShape, ProblemError, Region, VerticalLoad,
};
use wheelrail_core::fmt::Sig;
use wheelrail_geometry::GapOptions;

pub use wheelrail_contact::problem::NormalPatch;

/// One patch to solve: its gap and the vertical part of its normal.
pub struct PatchSpec {
    pub label: String,
    pub region: Region,
    /// the gap surface's contact angle and reference point, for the outputs
    pub surface: Option<SurfaceInfo>,
}

/// Where a profiles patch sits.
#[derive(Clone, Debug, Serialize)]
pub struct SurfaceInfo {
    /// "left" or "right"
    pub side: String,
    /// wheelset lateral shift \[m\]
    pub shift: f64,
    /// contact angle of the reference point (wheelset frame) \[rad\]
    pub contact_angle: f64,
    /// inclination of the reference plane in the track frame, angle + σ·roll \[rad\]
    pub plane_inclination: f64,
    /// reference point (y, z) in the track frame \[m\]
    pub origin_track: (f64, f64),
    /// lateral positions s of the row's contact points on this plane \[m\]
    pub contact_s: Vec<f64>,
}

/// The patches of a case.
pub fn patches(case: &ContactCase) -> Vec<PatchSpec> {
    match &case.gap {
        GapKind::Hertz { geometry, .. } => vec![PatchSpec {
            label: "Hertz gap A x² + B y²".into(),
            region: Region {
                shape: GapShape::hertz(geometry),
                vertical: 1.0,
            },
            surface: None,
        }],
        GapKind::Example2 {
            r1,
            r1p_negative_y,
            r1p_positive_y,
            r2p,
        } => vec![PatchSpec {
            label: "Moas (1987) Example #2 bodies".into(),
            region: Region {
                shape: GapShape::Example2 {
                    r1: *r1,
                    r1p_negative_y: *r1p_negative_y,
                    r1p_positive_y: *r1p_positive_y,
                    r2p: *r2p,
                },
                vertical: 1.0,
            },
            surface: None,
        }],
        GapKind::Profiles {
            surfaces, shift, side, ..
        } => surfaces
            .iter()
            .enumerate()
            .map(|(k, s)| {
                let region = surface_region(s);
                PatchSpec {
                    label: format!(
                        "{} wheel at shift {:.3} mm, region {} (contact angle {:.2}°)",
                        geometry::side_name(*side),
                        shift * 1e3,
                        k + 1,
                        s.angle.to_degrees()
                    ),
                    surface: Some(SurfaceInfo {
                        side: geometry::side_name(*side).into(),
                        shift: *shift,
                        contact_angle: s.angle,
                        plane_inclination: wheelrail_contact::problem::plane_inclination(s),
                        origin_track: s.origin_track,
                        contact_s: s.contact_s.clone(),
                    }),
                    region,
                }
            })
            .collect(),
    }
}

/// One patch solved.
pub struct PatchResult {
    pub spec: PatchSpec,
    /// `None` where the approach does not close this patch
    pub normal: Option<NormalPatch>,
    pub tangential: Option<TangentialSolution>,
    /// the rigid shift used (transient shift)
    pub shift: Option<RigidShift>,
    /// the contact reaches an inter-region cut of the `profiles` gap
    /// (accepted with `[contact.profiles] allow_joined_regions = true`)
    pub cut: Option<CutContact>,
}

const EDGE_HINT: &str = "the potential contact area is too small";

/// A library error told naming the case-file key that sets what failed.
fn explain(case: &ContactCase, specs: &[PatchSpec], e: ProblemError) -> anyhow::Error {
    match e {
        ProblemError::GivenAreaOutsideSurface {
            y_min,
            y_max,
            surface_y_min,
            surface_y_max,
        } => anyhow!(
            "the given [contact.grid] y_min … y_max [{y_min}, {y_max}] m lies outside the sampled gap surface [{surface_y_min}, {surface_y_max}] m", y_min = Sig(y_min), y_max = Sig(y_max), surface_y_min = Sig(surface_y_min), surface_y_max = Sig(surface_y_max)
        ),
        ProblemError::GivenAreaTooSmall { .. } => anyhow!(
            "the contact area touches the grid edge: {EDGE_HINT}; widen [contact.grid] x_min … y_max (or drop them for the automatic extent)"
        ),
        ProblemError::MarginTooSmall { margin, source } => {
            anyhow!("{source}: {EDGE_HINT}; raise [contact.grid] margin (now {margin})", margin = Sig(margin))
        }
        ProblemError::AreaNotFound { enlargements } => {
            anyhow!("{EDGE_HINT} after {enlargements} enlargements; set [contact.grid] x_min … y_max")
        }
        ProblemError::RegionsJoin {
            region,
            angle,
            other_angle,
            gap_at_cut,
            approach,
            elements_at_cut,
        } => anyhow!(
            "[contact.profiles] shift: the contact of {} reaches the cut toward the region at contact angle {:.2}° (this region {:.2}°): the undeformed gap at the cut is {:.4e} m against the approach {:.4e} m ({} elements in contact in the grid row at the cut), so the two regions join into one contact that a planar half-space per region cannot represent; choose another shift, or set [contact.profiles] allow_joined_regions = true to accept it with a warning",
            specs.get(region).map_or("a region", |s| s.label.as_str()),
            other_angle.to_degrees(),
            angle.to_degrees(),
            gap_at_cut,
            approach,
            elements_at_cut
        ),
        ProblemError::Normal(e @ ExactError::NotConverged { .. }) => not_converged(case, "normal", &e),
        ProblemError::Tangential {
            problem,
            source: e @ ExactError::NotConverged { .. },
        } => not_converged(case, problem, &e),
        e @ (ProblemError::NoContact { .. } | ProblemError::NoRegionCloses { .. }) if lowered_max_gap(case).is_some() => {
            anyhow!(
                "[contact.profiles] max_gap: {e}: the gap is sampled only where it is below max_gap = {} m, less than the approach the load needs (default {} m, several times a wheel's approach)",
                Sig(lowered_max_gap(case).unwrap_or_default()),
                Sig(GapOptions::default().max_gap)
            )
        }
        e @ (ProblemError::NoRegionCloses { .. } | ProblemError::LoadNotFound { .. }) => {
            anyhow!("{}: {e}", load_key(case))
        }
        e => anyhow!(e),
    }
}

/// `[contact.profiles] max_gap` \[m\] where it is below its default.
fn lowered_max_gap(case: &ContactCase) -> Option<f64> {
    match case.gap {
        GapKind::Profiles { max_gap, .. } if max_gap < GapOptions::default().max_gap => Some(max_gap),
        _ => None,
    }
}

/// A solver that did not converge, told naming the `[contact.solver]` keys
/// that bound it, with their values.
fn not_converged(case: &ContactCase, problem: &str, e: &ExactError) -> anyhow::Error {
    let (tolerance, iterations) = if problem == "normal" {
        (case.normal_options.tolerance, case.normal_options.max_iterations)
    } else {
        (case.tangential_options.tolerance, case.tangential_options.max_newton)
    };
    // measured: the normal solver's residual stalls at 5e-14 … 9e-14 (Example #1, S1002/UIC60)
    let rounding = if tolerance < 1e-12 {
        "; double-precision rounding stops the residual near 1e-13, so a smaller tolerance cannot be met"
    } else {
        ""
    };
    anyhow!(
        "[contact.solver] tolerance / max_iterations: the {problem} problem: {e}; raise max_iterations (now {iterations}) or loosen tolerance (now {}){rounding}",
        Sig(tolerance)
    )
}

/// The key that sets the load or approach.
fn load_key(case: &ContactCase) -> &'static str {
    match (&case.gap, case.load) {
        (GapKind::Hertz { .. }, _) => "[hertz] normal_load",
        (_, LoadSpec::Approach(_)) => "[contact] approach",
        (_, LoadSpec::Load(_)) => "[contact] normal_load",
    }
}

/// Each patch's normal solution and contact across a cut.
type Solved = Vec<(Option<NormalPatch>, Option<CutContact>)>;

/// Solves a validated case: every patch, normal then tangential.
pub fn solve(case: &ContactCase) -> Result<Vec<PatchResult>> {
    let specs = patches(case);
    let options = case.options();
    let load = match case.load {
        LoadSpec::Load(q) => VerticalLoad::Load(q),
        LoadSpec::Approach(dz) => VerticalLoad::Approach(dz),
    };
    let solved: Result<Solved, ProblemError> = match &case.gap {
        GapKind::Profiles { surfaces, .. } => solve_wheel(surfaces, load, &case.materials, &options)
            .map(|w| w.into_iter().map(|p| (p.normal, p.cut)).collect()),
        _ => {
            let regions: Vec<Region> = specs.iter().map(|s| s.region.clone()).collect();
            share_load(&regions, load, &case.materials, &options).map(|n| n.into_iter().map(|p| (p, None)).collect())
        }
    };
    let solved = solved.map_err(|e| explain(case, &specs, e))?;
    let tangential = case.problem.tangential();
    if let (
        Problem::Shift {
            target: ShiftTarget::ForceX(_) | ShiftTarget::ForceY(_),
            ..
        },
        true,
    ) = (case.problem, specs.len() > 1)
    {
        bail!("a force target of the shift needs one contact patch; give shift_x / shift_y / rotation instead");
    }
    let mut out = Vec::with_capacity(specs.len());
    for (spec, (normal, cut)) in specs.into_iter().zip(solved) {
        let (tangential, shift) = match (&normal, &tangential) {
            (Some(p), Some(t)) if p.normal.n_contact > 0 => {
                let r = solve_tangential(p, t, &case.tangential_options).map_err(|e| explain(case, &[], e))?;
                (Some(r.solution), r.shift)
            }
            _ => (None, None),
        };
        out.push(PatchResult {
            spec,
            normal,
            tangential,
            shift,
            cut,
        });
    }
    Ok(out)
}
