//! The potential contact area of one patch and its normal problem.
//!
//! [`Extent::Given`]: the box as given (clipped laterally to a gap
//! surface's samples); contact on an edge that matters is an error.
//!
//! [`Extent::Auto`]: for a Hertz gap under a load, the Hertz ellipse's box
//! enlarged by `margin`. Otherwise, the box of the interpenetration region
//! {h < δ} at a generous trial approach (twice the Hertz-like
//! [`GapShape::approach_estimate`] under a load; the approach itself when
//! it is given), which holds the contact area since `e = h − δ + u_n = 0`
//! there and `u_n ≥ 0`; enlarged (δ × 2.5, up to 8 times) while the
//! contact touches its edge under a load. Solved once, then refitted to
//! the box of the elements in contact enlarged by `margin` and one trial
//! element, and solved again (enlarged by 30 % up to 4 times while the
//! contact touches its edge).
//!
//! A lateral edge of the grid that lies at the end of a sampled gap surface
//! does not count as an edge: the gap itself ends there (the next region's
//! plane, a fold, `max_gap`). Contact that reaches an inter-region cut is
//! caught by the caller of the whole wheel ([`super::solve_wheel`]).

use super::error::ProblemError;
use super::shape::GapShape;
use super::{Extent, ProblemOptions};
use crate::exact::{solve_normal, ExactError, Grid, HalfSpace, Influence, NormalOptions, NormalSolution, NormalTarget};
use crate::hertz::{HertzGeometry, HertzSolution};
use wheelrail_core::MaterialPair;

/// The solved normal problem of one patch on its final grid, with what the
/// tangential problem needs to be re-solved for other creepages or shifts
/// without solving the normal problem again.
#[derive(Clone)]
pub struct NormalPatch {
    /// the potential contact area's elements
    pub grid: Grid,
    /// the undeformed gap at the element centres \[m\]
    pub gap: Vec<f64>,
    /// the half-space influence coefficients on `grid`
    pub influence: Influence,
    /// pressure, approach, load, area
    pub normal: NormalSolution,
}

impl NormalPatch {
    /// The same grid and gap re-solved for a new target, edge contact
    /// accepted (the grid was sized for a larger load or approach); `None`
    /// where an approach closes no element.
    pub fn resolve(
        &self,
        target: NormalTarget,
        options: &NormalOptions,
    ) -> Result<Option<NormalSolution>, ProblemError> {
        let options = NormalOptions {
            allow_edge_contact: true,
            ..*options
        };
        match solve_normal(&self.influence, &self.gap, target, &options) {
            Ok(n) => Ok(Some(n)),
            Err(ExactError::NoContact { .. }) => Ok(None),
            Err(e) => Err(ProblemError::Normal(e)),
        }
    }
}

fn solve_on(
    shape: &GapShape,
    b: [f64; 4],
    body: &HalfSpace,
    options: &ProblemOptions,
    target: NormalTarget,
    allow_edge: bool,
) -> Result<Result<NormalPatch, ExactError>, ProblemError> {
    let grid = Grid::new(options.nx, options.ny, b[0], b[1], b[2], b[3]).map_err(ProblemError::InvalidArea)?;
    let gap = shape.sample(&grid);
    let influence = Influence::new(&grid, body);
    let normal_options = NormalOptions {
        allow_edge_contact: allow_edge,
        ..options.normal
    };
    Ok(
        solve_normal(&influence, &gap, target, &normal_options).map(|normal| NormalPatch {
            grid,
            gap,
            influence,
            normal,
        }),
    )
}

/// True if an element on an edge of the grid that matters carries
/// pressure: every edge, except a lateral one that lies at the end of the
/// sampled gap surface (`ends`).
fn touches_edge(p: &NormalPatch, ends: Option<(f64, f64)>) -> bool {
    let g = &p.grid;
    let tol = 1e-9 * (g.dy * g.ny as f64);
    let (y_lo, y_hi) = (g.y_min, g.y_min + g.ny as f64 * g.dy);
    let free_lo = ends.is_some_and(|(lo, _)| (y_lo - lo).abs() <= tol);
    let free_hi = ends.is_some_and(|(_, hi)| (y_hi - hi).abs() <= tol);
    (0..g.ny).any(|j| {
        (0..g.nx).any(|i| {
            let on_x_edge = i == 0 || i + 1 == g.nx;
            let on_y_edge = (j == 0 && !free_lo) || (j + 1 == g.ny && !free_hi);
            (on_x_edge || on_y_edge) && p.normal.pressure[g.index(i, j)] > 0.0
        })
    })
}

/// The box of the elements in contact (their outer edges) \[m\].
fn contact_box(p: &NormalPatch) -> Option<[f64; 4]> {
    let g = &p.grid;
    let mut b = [f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY];
    for j in 0..g.ny {
        for i in 0..g.nx {
            if p.normal.pressure[g.index(i, j)] > 0.0 {
                let (x, y) = (g.x(i), g.y(j));
                b[0] = b[0].min(x - 0.5 * g.dx);
                b[1] = b[1].max(x + 0.5 * g.dx);
                b[2] = b[2].min(y - 0.5 * g.dy);
                b[3] = b[3].max(y + 0.5 * g.dy);
            }
        }
    }
    (b[0] < b[1] && b[2] < b[3]).then_some(b)
}

/// `b` enlarged about its centre: half-sizes × (1 + margin) plus `pad` \[m\] per side.
fn enlarged(b: [f64; 4], margin: f64, pad: (f64, f64)) -> [f64; 4] {
    let (cx, cy) = (0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]));
    let hx = 0.5 * (b[1] - b[0]) * (1.0 + margin) + pad.0;
    let hy = 0.5 * (b[3] - b[2]) * (1.0 + margin) + pad.1;
    [cx - hx, cx + hx, cy - hy, cy + hy]
}

/// Trial areas of the automatic extent.
const TRIAL_ENLARGEMENTS: usize = 8;
/// Refitted areas of the automatic extent.
const REFIT_ENLARGEMENTS: usize = 4;

/// The normal problem of one patch: the gap `shape` under the normal load
/// or approach `target`, on a potential contact area found by the extent
/// rule of `options` (module docs). `Ok(None)` where an approach closes no
/// part of the gap (no contact is a value); under a load, always a patch.
pub fn solve_patch(
    shape: &GapShape,
    target: NormalTarget,
    materials: &MaterialPair,
    options: &ProblemOptions,
) -> Result<Option<NormalPatch>, ProblemError> {
    let body = HalfSpace::from_materials(materials);
    let by_approach = matches!(target, NormalTarget::Approach(_));
    // no contact at an approach is a value; any other solver error is one
    let closed = |r: Result<NormalPatch, ExactError>| match r {
        Ok(p) => Ok(Some(p)),
        Err(ExactError::NoContact { .. }) if by_approach => Ok(None),
        Err(e) => Err(ProblemError::Normal(e)),
    };
    let ends = shape.y_limits();
    let clip = |b: [f64; 4]| match ends {
        Some((lo, hi)) => [b[0], b[1], b[2].max(lo), b[3].min(hi)],
        None => b,
    };
    match options.extent {
        Extent::Given(b) => {
            let c = clip(b);
            if c[2] >= c[3] {
                let (surface_y_min, surface_y_max) = ends.unwrap_or((f64::NEG_INFINITY, f64::INFINITY));
                return Err(ProblemError::GivenAreaOutsideSurface {
                    y_min: b[2],
                    y_max: b[3],
                    surface_y_min,
                    surface_y_max,
                });
            }
            let Some(p) = closed(solve_on(shape, c, &body, options, target, true)?)? else {
                return Ok(None);
            };
            if touches_edge(&p, ends) {
                return Err(ProblemError::GivenAreaTooSmall {
                    n_contact: p.normal.n_contact,
                });
            }
            Ok(Some(p))
        }
        Extent::Auto { margin } => {
            if let (GapShape::Hertz { a_coef, b_coef }, NormalTarget::Load(n)) = (shape, target) {
                let h = HertzSolution::solve(&HertzGeometry::new(*a_coef, *b_coef), n, materials)?;
                let (hx, hy) = (h.a * (1.0 + margin), h.b * (1.0 + margin));
                return match solve_on(shape, [-hx, hx, -hy, hy], &body, options, target, false)? {
                    Ok(p) => Ok(Some(p)),
                    Err(source @ ExactError::ContactAtGridEdge { .. }) => {
                        Err(ProblemError::MarginTooSmall { margin, source })
                    }
                    Err(e) => Err(ProblemError::Normal(e)),
                };
            }
            // 1. a generous trial: the interpenetration box at twice the estimated approach
            let mut delta = match target {
                NormalTarget::Approach(d) => d,
                NormalTarget::Load(n) => 2.0 * shape.approach_estimate(n, materials),
            };
            let mut trial = None;
            for _ in 0..TRIAL_ENLARGEMENTS {
                let Some(b) = shape.region(delta) else {
                    if by_approach {
                        return Ok(None);
                    }
                    return Err(ProblemError::NoContact { approach: delta });
                };
                let Some(p) = closed(solve_on(shape, b, &body, options, target, true)?)? else {
                    return Ok(None);
                };
                if touches_edge(&p, ends) && !by_approach {
                    delta = (2.5 * delta).max(1.2 * p.normal.approach);
                    continue;
                }
                trial = Some(p);
                break;
            }
            let Some(trial) = trial else {
                return Err(ProblemError::TrialAreaNotFound {
                    enlargements: TRIAL_ENLARGEMENTS,
                });
            };
            // 2. refit to the contact found, enlarged by the margin and one trial element
            let Some(found) = contact_box(&trial) else {
                if by_approach {
                    return Ok(None);
                }
                return Err(ProblemError::NoContact {
                    approach: trial.normal.approach,
                });
            };
            let mut b = clip(enlarged(found, margin, (trial.grid.dx, trial.grid.dy)));
            for _ in 0..REFIT_ENLARGEMENTS {
                let Some(p) = closed(solve_on(shape, b, &body, options, target, true)?)? else {
                    return Ok(None);
                };
                if !touches_edge(&p, ends) {
                    return Ok(Some(p));
                }
                b = clip(enlarged(b, 0.3, (0.0, 0.0)));
            }
            Err(ProblemError::AreaNotFound {
                enlargements: REFIT_ENLARGEMENTS,
            })
        }
    }
}
