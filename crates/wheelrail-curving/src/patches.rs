//! Contact patches from the real profiles: each contact of the curving
//! equations gets the undeformed gap of its own contact region at the
//! current shift (`wheelrail_geometry::gap`), for a non-Hertzian creep
//! model (Kalker's exact theory, `wheelrail_contact::exact`), instead of a
//! Hertz ellipse (docs/curving.md §11).
//!
//! # What one contact's patch is
//!
//! At shift `x` the contact search is solved afresh
//! ([`ContactSolver::solve_from`], from the geometry's roll), and the
//! wheel's contact regions are cut into gap surfaces, one reference plane
//! per region (`wheelrail_geometry::gap_surfaces_for_row`). The contact of
//! the equations takes the surface whose reference point lies nearest on
//! the wheel profile to its own contact point (`y_wheel`). In the
//! single-point equations a region may hold a second zero of the gap
//! within the split angle (S1002/UIC60's tread jumps, 2° and 9° apart):
//! the plane is shared and the exact solver spreads the load over both
//! lobes. In the two-point equations each of the two touching points (gap
//! ≤ [`TOUCHING_GAP`] at the jump shift) gets its own region, cut at the
//! arc-length mid-point between them (`split_angle` → 0), since each
//! carries its own normal force; further minima of the gap within the
//! search's two-point tolerance fall into the nearer region. A region ends
//! at the cut toward its neighbour: contact that would reach across it is
//! cut off there (the two regions would join into one conformal patch that
//! one plane per region cannot represent, docs/contact.md).
//!
//! The normal force `N` of the equations acts along the plane's normal
//! (the plane is the tangent plane at the contact point, inclined by
//! `δ + σ φ`, the same angle the equations use) and the creepages apply
//! at the reference point, the spin pole and the moment centre of Mz.
//! Left out: the offset of the pressure centre from the rigid contact
//! point in the lever arms of the equations (of the order of a patch
//! half-width, 1–10 mm, against the 750 mm semi-gauge).
//!
//! # The grid of a contact
//!
//! The potential contact area is found once per contact of a regime (the
//! extent rule of `wheelrail_contact::problem::solve_patch` at the load of
//! the first evaluation), then **kept** in the patch frame while Newton
//! iterates and along a sweep: with a fixed grid the forces are
//! continuous in the shift and the loads (an element entering contact
//! starts at zero pressure), so the forward-difference Jacobian sees the
//! derivative, not the jumps of a re-meshed discretisation. The area is
//! found again when the contact reaches an edge of the grid that is not
//! the end of the gap surface, or fills less than [`MIN_FILL`] of the grid
//! in x (or in y, where no end of the surface bounds it): too coarse a
//! discretisation. The model must accept contact at the grid's edges
//! (`NormalOptions::allow_edge_contact`): the edges are checked here,
//! where the surface's ends are known.
//!
//! # Cost
//!
//! A Jacobian column that changes only the yaw or β̇ changes only the
//! creepages: the exact model's cache reuses the normal solution; with
//! the model's warm start every rolling solve starts from the last
//! traction on the same grid. Measured costs: docs/curving.md §11.

use crate::error::CurvingError;
use crate::geometry::PointGeometry;
use std::sync::{Arc, Mutex};
use wheelrail_contact::creep::{ContactPatch, CreepForces, CreepInput, CreepModel, Creepage, TractionField};
use wheelrail_contact::exact::model::GapPatch;
use wheelrail_contact::exact::{ExactError, Grid, NormalTarget};
use wheelrail_contact::problem::{solve_patch, GapShape, ProblemOptions};
use wheelrail_contact::CreepError;
use wheelrail_core::MaterialPair;
use wheelrail_geometry::{gap_surfaces_for_row, ContactSolver, GapOptions, GapSurface, Side, SurfaceEnd};

/// The smallest fraction of the grid, in x and in y, that the contact may
/// fill before the grid is refitted [-].
pub const MIN_FILL: f64 = 0.35;

/// The split angle that gives every contact point of a row its own region
/// \[rad\] (the geometry crate takes only positive angles; two distinct
/// contact points never have contact angles this close).
const SPLIT_ALL: f64 = 1e-9;

/// In the two-point equations, the contact points of the row with a gap
/// below this are the ones that touch \[m\] (1 nm; the jump's two points
/// have equal gaps to 1e-12 m, `geometry::TWO_POINT_GAP`; a loaded contact
/// approaches by 1e-5 m or more).
pub const TOUCHING_GAP: f64 = 1e-9;

/// The contact angle of the equations' point and of the region's reference
/// point agree to this \[rad\] (0.5°; the curving geometry matches the
/// contact search to 0.0125°, docs/curving.md §8).
pub const MATCH_ANGLE: f64 = 0.5 * std::f64::consts::PI / 180.0;

/// Remembered gap-surface sets (shift, wheel, split): a Newton iteration
/// evaluates at two shifts (the iterate and its x column), both wheels.
const SURFACE_SETS: usize = 8;

/// Which contact of which regime a patch belongs to: its grid is kept
/// for that contact ([module docs](self)).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ContactKey {
    /// single-point branch `k` (`false`) or two-point jump `k` (`true`)
    pub two_point: bool,
    /// the branch or jump index
    pub index: usize,
    /// the wheel
    pub side: Side,
    /// 0: the only (or inner) contact of the wheel, 1: the outer one
    pub point: u8,
    /// the wheel has two contacts in this regime: each gets its own
    /// region ([module docs](self))
    pub split: bool,
}

/// A contact's patch on the profiles.
#[derive(Clone, Debug, PartialEq)]
pub struct ProfilePatch {
    /// the gap on the contact's grid, carrying the contact's normal force
    pub patch: GapPatch,
    /// contact angle of the surface's reference point (wheelset frame) \[rad\]
    pub angle: f64,
    /// the grid's low and high lateral edges lie at ends of the gap surface
    /// where contact may reach them (the gap itself ends there: a fold, the
    /// profile's end, `max_gap`, or the cut toward the next region)
    pub free_y: (bool, bool),
    /// ... and those edges are the cut toward the next contact region
    pub cut_y: (bool, bool),
}

/// The profiles and options from which every contact's patch is built
/// ([module docs](self)).
pub struct ProfilePatches {
    solver: ContactSolver,
    gap: GapOptions,
    options: ProblemOptions,
    materials: MaterialPair,
    state: Mutex<State>,
}

/// A gap-surface set: (shift bits, wheel, split).
type SurfaceKey = (u64, Side, bool);

#[derive(Default)]
struct State {
    /// the kept grid extent of each contact, `[x_min, x_max, y_min, y_max]` \[m\]
    extents: Vec<(ContactKey, [f64; 4])>,
    /// the last gap-surface sets: (shift bits, side, split) → surfaces
    surfaces: Vec<(SurfaceKey, Arc<Vec<GapSurface>>)>,
    /// grids found by the extent rule (a count, for the benchmarks)
    refits: usize,
}

impl std::fmt::Debug for ProfilePatches {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "ProfilePatches {{ nx: {}, ny: {}, refits: {} }}",
            self.options.nx,
            self.options.ny,
            self.refits()
        )
    }
}

impl ProfilePatches {
    /// The patches of the wheelset/track pair of `solver` (the solver the
    /// curving geometry was built with), sampled with `gap`, on grids of
    /// `options.nx × options.ny` elements found by `options.extent`.
    pub fn new(solver: ContactSolver, gap: GapOptions, options: ProblemOptions, materials: MaterialPair) -> Self {
        ProfilePatches {
            solver,
            gap,
            options,
            materials,
            state: Mutex::new(State::default()),
        }
    }

    /// The grid's element counts (nx, ny).
    pub fn elements(&self) -> (usize, usize) {
        (self.options.nx, self.options.ny)
    }

    /// How many grids the extent rule has found so far.
    pub fn refits(&self) -> usize {
        self.lock().refits
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, State> {
        self.state.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
    }

    /// Forgets the kept grid of `key`: the next patch finds it again
    /// (after the contact reached its edge).
    pub fn forget(&self, key: ContactKey) {
        self.lock().extents.retain(|(k, _)| *k != key);
    }

    /// The gap surfaces of one wheel at `shift`, from the contact search
    /// started at `roll`; `split`: every contact point its own region.
    fn surfaces(&self, shift: f64, roll: f64, side: Side, split: bool) -> Result<Arc<Vec<GapSurface>>, CurvingError> {
        let key = (shift.to_bits(), side, split);
        if let Some((_, s)) = self.lock().surfaces.iter().find(|(k, _)| *k == key) {
            return Ok(Arc::clone(s));
        }
        let mut row = self.solver.solve_from(shift, roll)?;
        if split {
            // the two touching points only: a further local minimum within
            // the search's two-point tolerance joins the nearer region
            let list = match side {
                Side::Left => &mut row.left,
                Side::Right => &mut row.right,
            };
            list.retain(|c| c.gap <= TOUCHING_GAP);
        }
        let options = if split {
            GapOptions {
                split_angle: SPLIT_ALL,
                ..self.gap.clone()
            }
        } else {
            self.gap.clone()
        };
        let surfaces = Arc::new(gap_surfaces_for_row(&self.solver, &row, side, &options)?);
        let mut state = self.lock();
        state.surfaces.push((key, Arc::clone(&surfaces)));
        while state.surfaces.len() > SURFACE_SETS {
            state.surfaces.remove(0);
        }
        Ok(surfaces)
    }

    /// The patch of contact `key` with geometry `point` at `shift` (roll
    /// `roll`), carrying the normal force `n` \[N\] ([module docs](self)).
    pub fn patch(
        &self,
        key: ContactKey,
        point: &PointGeometry,
        shift: f64,
        roll: f64,
        n: f64,
    ) -> Result<ProfilePatch, CurvingError> {
        let surfaces = self.surfaces(shift, roll, key.side, key.split)?;
        let surface = surfaces
            .iter()
            .min_by(|a, b| {
                let d = |s: &GapSurface| (reference_y_wheel(s) - point.y_wheel).abs();
                d(a).total_cmp(&d(b))
            })
            .ok_or(CurvingError::NoPatch {
                side: key.side,
                shift,
                y_wheel: point.y_wheel,
            })?;
        // the region found must be the contact point's: its reference point
        // within 2 mm on the wheel and at the same contact angle (the
        // geometry matches the search to 0.0125°; distinct contact points of
        // a wheel differ by more than MATCH_ANGLE)
        if (reference_y_wheel(surface) - point.y_wheel).abs() > 2e-3
            || (surface.angle - point.delta).abs() > MATCH_ANGLE
        {
            return Err(CurvingError::NoPatch {
                side: key.side,
                shift,
                y_wheel: point.y_wheel,
            });
        }
        let shape = GapShape::Surface(Box::new(surface.clone()));
        let (y_lo, y_hi) = shape.y_limits().expect("a gap surface has lateral limits");
        // the surface's ends at the low and high patch y
        let (end_lo, end_hi) = if key.side.sign() > 0.0 {
            (surface.ends[0], surface.ends[1])
        } else {
            (surface.ends[1], surface.ends[0])
        };
        let kept = self.lock().extents.iter().find(|(k, _)| *k == key).map(|e| e.1);
        let grid = match kept {
            Some(e) => {
                // the kept box, clipped to the surface's samples
                let b = [e[0], e[1], e[2].max(y_lo), e[3].min(y_hi)];
                (b[2] < b[3])
                    .then(|| Grid::new(self.options.nx, self.options.ny, b[0], b[1], b[2], b[3]).ok())
                    .flatten()
            }
            None => None,
        };
        let grid = match grid {
            Some(g) => g,
            None => {
                let found = solve_patch(&shape, NormalTarget::Load(n), &self.materials, &self.options)?.ok_or(
                    CurvingError::NoPatch {
                        side: key.side,
                        shift,
                        y_wheel: point.y_wheel,
                    },
                )?;
                let g = found.grid;
                let mut state = self.lock();
                state.refits += 1;
                state.extents.retain(|(k, _)| *k != key);
                state.extents.push((
                    key,
                    [
                        g.x_min,
                        g.x_min + g.nx as f64 * g.dx,
                        g.y_min,
                        g.y_min + g.ny as f64 * g.dy,
                    ],
                ));
                g
            }
        };
        let gap = shape.sample(&grid);
        let tol = 1e-9 * (grid.dy * grid.ny as f64);
        let at = (
            (grid.y_min - y_lo).abs() <= tol,
            (grid.y_min + grid.ny as f64 * grid.dy - y_hi).abs() <= tol,
        );
        // the half-width of the sampling is no end of the gap
        let free = |e: SurfaceEnd| !matches!(e, SurfaceEnd::HalfWidth);
        let cut = |e: SurfaceEnd| matches!(e, SurfaceEnd::Cut { .. });
        let free_y = (at.0 && free(end_lo), at.1 && free(end_hi));
        let cut_y = (at.0 && cut(end_lo), at.1 && cut(end_hi));
        Ok(ProfilePatch {
            patch: GapPatch {
                grid,
                gap,
                normal_load: n,
                shear_modulus: self.materials.combined_shear_modulus(),
                poisson_ratio: self.materials.combined_poisson_ratio(),
            },
            angle: surface.angle,
            free_y,
            cut_y,
        })
    }
}

/// The wheel-profile coordinate of a surface's reference point (`s = 0`,
/// or the sample nearest it) \[m\].
fn reference_y_wheel(s: &GapSurface) -> f64 {
    let k = (0..s.s.len())
        .min_by(|&i, &j| s.s[i].abs().total_cmp(&s.s[j].abs()))
        .unwrap_or(0);
    s.y_wheel[k]
}

/// The creep forces of one contact on its profile patch, with the
/// patch's size.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PatchForces {
    /// the model's forces on the wheel
    pub forces: CreepForces,
    /// contact area \[m²\]
    pub area: f64,
    /// largest pressure \[Pa\]
    pub p_max: f64,
    /// the contact reaches the cut toward the next contact region of the
    /// wheel: the two regions would join into one conformal patch, which
    /// one plane per region cuts off there (docs/contact.md §10)
    pub cut_contact: bool,
}

impl ProfilePatches {
    /// The creep forces of contact `key` ([`ProfilePatches::patch`]) from
    /// `model` with friction μ and the creepages; the grid is found again
    /// (once) when the contact reaches an edge of it that is not the end of
    /// the gap surface, or fills less than [`MIN_FILL`] of it.
    #[allow(clippy::too_many_arguments)]
    pub fn forces(
        &self,
        key: ContactKey,
        point: &PointGeometry,
        shift: f64,
        roll: f64,
        n: f64,
        model: &dyn CreepModel,
        friction: f64,
        creepage: Creepage,
    ) -> Result<PatchForces, CurvingError> {
        let mut refitted = false;
        loop {
            let p = self.patch(key, point, shift, roll, n)?;
            let input = CreepInput {
                patch: ContactPatch::Gap(p.patch.clone()),
                friction,
                creepage,
            };
            let solution = match model.solve(&input) {
                Err(CreepError::Exact(ExactError::ContactAtGridEdge { .. })) if !refitted => None,
                other => Some(other?),
            };
            let outcome = solution.and_then(|s| {
                let field = s.traction.as_ref()?;
                let fit = fit(&p.patch.grid, field, p.free_y, p.cut_y);
                Some((s.forces, fit))
            });
            match outcome {
                Some((forces, f)) if f.kind == FitKind::Good || (refitted && f.kind == FitKind::Underfilled) => {
                    return Ok(PatchForces {
                        forces,
                        area: f.area,
                        p_max: f.p_max,
                        cut_contact: f.at_cut,
                    })
                }
                // after a refit, still on an edge (or refused there by the model)
                _ if refitted => {
                    return Err(CurvingError::PatchTooSmall {
                        side: key.side,
                        shift,
                        normal_force: n,
                    })
                }
                _ => {}
            }
            self.forget(key);
            refitted = true;
        }
    }
}

/// How the contact sits on its grid.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum FitKind {
    /// inside, filling at least [`MIN_FILL`] in x and y
    Good,
    /// filling less than [`MIN_FILL`] in x or y
    Underfilled,
    /// on an edge that is not an end of the gap surface
    Edge,
}

/// The fit, area \[m²\] and largest pressure \[Pa\] of the contact on its grid.
struct Fit {
    kind: FitKind,
    area: f64,
    p_max: f64,
    /// the contact reaches a lateral edge that is the cut toward the next region
    at_cut: bool,
}

/// The fit of the contact (the cells of `field`) on `grid`; `free_y`:
/// the low and high lateral edges lie at ends of the gap surface that
/// contact may reach; `cut_y`: they are cuts toward the next region.
fn fit(grid: &Grid, field: &TractionField, free_y: (bool, bool), cut_y: (bool, bool)) -> Fit {
    let (mut i_lo, mut i_hi, mut j_lo, mut j_hi) = (usize::MAX, 0, usize::MAX, 0);
    let (mut area, mut p_max) = (0.0, 0.0_f64);
    let index = |v: f64, min: f64, d: f64, n: usize| (((v - min) / d).floor().max(0.0) as usize).min(n - 1);
    for strip in &field.strips {
        let j = index(strip.y, grid.y_min, grid.dy, grid.ny);
        for c in &strip.cells {
            if c.pressure <= 0.0 {
                continue;
            }
            let i = index(c.x, grid.x_min, grid.dx, grid.nx);
            i_lo = i_lo.min(i);
            i_hi = i_hi.max(i);
            j_lo = j_lo.min(j);
            j_hi = j_hi.max(j);
            area += strip.dx * strip.dy;
            p_max = p_max.max(c.pressure);
        }
    }
    let fit = |kind, at_cut| Fit {
        kind,
        area,
        p_max,
        at_cut,
    };
    if i_lo == usize::MAX {
        return fit(FitKind::Underfilled, false);
    }
    let (at_lo, at_hi) = (j_lo == 0, j_hi + 1 == grid.ny);
    let at_cut = (at_lo && cut_y.0) || (at_hi && cut_y.1);
    if i_lo == 0 || i_hi + 1 == grid.nx || (at_lo && !free_y.0) || (at_hi && !free_y.1) {
        return fit(FitKind::Edge, at_cut);
    }
    let fx = (i_hi - i_lo + 1) as f64 / grid.nx as f64;
    // an end of the surface bounds the contact laterally: no refit for y there
    let fy = (j_hi - j_lo + 1) as f64 / grid.ny as f64;
    if fx < MIN_FILL || (fy < MIN_FILL && !(free_y.0 || free_y.1)) {
        fit(FitKind::Underfilled, at_cut)
    } else {
        fit(FitKind::Good, at_cut)
    }
}
