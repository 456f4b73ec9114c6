//! The undeformed distance between the wheel and rail surfaces near a
//! contact, on a planar contact reference surface: the gap function `h` that
//! the exact (non-Hertzian) half-space solver takes on its grid.
//!
//! # Planar contact reference
//!
//! Each contact region gets one reference plane (the "planar" contact
//! approach of CONTACT, Vollebregt & Kalker: `m_wr_undefdist`,
//! `wr_ud_planar`, where the conformal alternative is a curved reference
//! surface, Vollebregt & Segal 2014): the plane through the rail contact
//! point `O`, tangent to both surfaces there, inclined in the cross-section by the
//! contact angle. In the outward frame `(u, z)` of the side (`u = σ y`,
//! `σ = +1` left, `−1` right, `docs/conventions.md`) its tangent and normal
//! are
//!
//! ```text
//!   θ_p = δ + σ φ                       (contact angle δ in the wheelset frame, roll φ)
//!   e_s = ( cos θ_p, sin θ_p )          (s: along the plane, toward the field side, +u)
//!   e_n = (−sin θ_p, cos θ_p )          (n: normal, from the rail into the wheel)
//! ```
//!
//! # Gap at x = 0
//!
//! The line `O + s e_s + n e_n` (fixed `s`) crosses the rail at `n_r(s)` and
//! the wheel at `n_w(s)`; both are found on the solver's own placed curves
//! (the Hermite-interpolated samples that the contact search uses, placed at
//! the row's roll and height, `docs/geometry.md`), by Newton on the arc
//! length `t` of each curve,
//!
//! ```text
//!   s(t) = (P(t) − O)·e_s = s_target,      ds/dt = cos(θ(t) − θ_p)
//!   h0(s) = n_w(s) − n_r(s)                (measured normal to the plane)
//! ```
//!
//! marching outward from `s = 0` on a uniform grid. A body whose surface
//! turns through 90° relative to the plane (the flange flank seen from a
//! tread plane, the gauge face) or ends is not a graph over `s` any more:
//! the grid stops there. It also stops where `h0 > max_gap` (points that
//! far apart cannot touch under any realistic approach) and at the boundary
//! between two separate contact regions (the mid-point, in wheel arc length,
//! between their contact points).
//! Each surface says why its grid ends on either side
//! ([`GapSurface::ends`], [`SurfaceEnd`]): the cut toward region `k` of
//! the same list, `max_gap`, `half_width`, a fold, or a profile's end; the
//! two surfaces meeting at a cut name each other.
//!
//! # Contact regions
//!
//! The contacts of the row (every local minimum of the vertical gap within
//! `SearchOptions::two_point_tolerance`, 10 µm by default) are taken in
//! order along the wheel; neighbours whose contact angles differ by at most
//! [`GapOptions::split_angle`] (15°) share one plane, referred to the one
//! with the smallest gap (S1002/UIC60's tread jumps at ≈ 0.21 and 4.85 mm:
//! 2° and 9° apart, one plane with two zeros); otherwise each gets its own
//! (tread root ≈ 38° and flange ≈ 70° just before the flange jump: two
//! planes). A plane referred to a contact with vertical gap `g > 0` has
//! `h0(0)` = its normal gap `≈ g cos δ`. To see contacts that only a load
//! closes, raise `two_point_tolerance` to the expected approach.
//!
//! # Rolling direction
//!
//! The wheel is a surface of revolution about the axle, the rail straight
//! (no yaw). At a distance `x` along the rolling direction the wheel point
//! of rolling radius `r(s)` is lifted radially (along the wheelset's
//! vertical) by `r − √(r² − x²) ≈ x²/(2 r)`; seen along the plane normal,
//! with the wheel's local surface angle `δ(s)` (wheelset frame),
//!
//! ```text
//!   h(x, s) ≈ h0(s) + k(s) x²/2,      k(s) = cos δ(s) / ( r(s) cos(δ(s) − δ_ref) )
//! ```
//!
//! `k(0) = cos δ / r`, the wheel's curvature in the rolling direction
//! (`docs/conventions.md`), which with a straight rail makes Hertz's
//! `A = k/2` (Moas 1987, eq. 2.1). The factor `1/cos(δ(s) − δ_ref)` converts
//! the lift normal to the local surface into a distance along the plane
//! normal (1 at the reference, 1.015 at 10° from it). Approximations: planar
//! contact (one plane per region, no curved reference surface), rail
//! straight, `|x| ≪ r` (the neglected `x⁴/(8 r³)` is 13 nm at x = 10 mm,
//! r = 0.46 m), and the `x`-term linearised about the `x = 0` section (the
//! lateral shift of the normal line's wheel point with `x` is of order
//! `x² tan(δ(s) − δ_ref)/(2r)` and is neglected).
//!
//! # Signs and the patch frame
//!
//! `s` is positive toward the field side on both wheels, as the profile
//! frame. The contact patch's lateral `y` of `docs/conventions.md` (`x`
//! forward, `z` the normal from the rail into the wheel, right-handed, so
//! `y` points to the track's left, rotated by the contact angle) is
//! `y_patch = σ s`: `+s` on the left wheel, `−s` on the right
//! ([`GapSurface::patch_y`]). Mirror symmetry then holds: the left wheel at
//! shift `+y` and the right wheel at `−y` of a symmetric wheelset give the
//! same `h0(s)` and mirrored patches.
//!
//! # References
//! * E.A.H. Vollebregt, J.J. Kalker, CONTACT (open-source version,
//!   Apache 2.0, Vtech CMCC), module `m_wr_undefdist`, `wr_ud_planar`: the
//!   undeformed distance on a planar potential contact area. CONTACT
//!   revolves the wheel profile into a 3-D surface; here the rolling
//!   direction is the parabola above (checked against the exact surface of
//!   revolution in `tests/gap.rs`).
//! * E.A.H. Vollebregt, H.M. Segal, Solving conformal wheel–rail rolling
//!   contact problems, *Vehicle System Dynamics* 52 (sup1) (2014) 455–468
//!   (the planar approach and the curved reference surface for conformal
//!   contact).
//! * E. Moas 1987, eq. 2.1 (the Hertz gap `A x² + B y²`).

use crate::error::GeometryError;
use crate::search::{ContactPoint, ContactRow, ContactSolver};
use crate::side::Side;
use serde::Serialize;

/// Options of [`gap_surfaces`].
#[derive(Clone, Debug, PartialEq)]
pub struct GapOptions {
    /// Lateral extent of the grid on each side of the reference point,
    /// along the plane \[m\] (20 mm).
    pub half_width: f64,
    /// Grid points over `[−half_width, half_width]` (401: 0.1 mm spacing;
    /// odd, so that `s = 0` is a grid point). At least 3.
    pub samples: usize,
    /// Points where `h0` exceeds this are cut off the ends of the grid \[m\]
    /// (1 mm; a loaded wheel/rail contact approaches by tens of µm).
    pub max_gap: f64,
    /// Two contact points of one wheel whose contact angles differ by more
    /// than this get separate reference planes \[rad\] (15°: a tread and a
    /// flange point, 60° apart, cannot share a plane; the two tread points
    /// of S1002/UIC60's jumps, a few degrees apart, can).
    pub split_angle: f64,
}

impl Default for GapOptions {
    fn default() -> Self {
        GapOptions {
            half_width: 20e-3,
            samples: 401,
            max_gap: 1e-3,
            split_angle: 15f64.to_radians(),
        }
    }
}

/// The undeformed gap of one contact region on its reference plane.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GapSurface {
    /// The wheel.
    pub side: Side,
    /// The wheelset's lateral shift `y` \[m\].
    pub shift: f64,
    /// Contact angle of the reference point (wheelset frame,
    /// `docs/conventions.md`) \[rad\]; the plane's inclination in the track's
    /// outward frame is `angle + σ roll`.
    pub angle: f64,
    /// Roll angle of the wheelset \[rad\] (from the contact row).
    pub roll: f64,
    /// Reference point: the rail contact point `(y, z)` in the track frame \[m\].
    pub origin_track: (f64, f64),
    /// Lateral coordinate along the plane, positive toward the field side
    /// \[m\]; uniform, a part of the grid of [`GapOptions`].
    pub s: Vec<f64>,
    /// Gap at `x = 0`, normal to the plane \[m\] (0 at the reference contact
    /// point if it has gap 0; its normal gap otherwise; ≥ 0).
    pub h0: Vec<f64>,
    /// Coefficient `k(s)` of `x²/2` in the gap [1/m]:
    /// `cos δ(s) / (r(s) cos(δ(s) − angle))`, the wheel's rolling-direction
    /// curvature seen along the plane normal (rail straight).
    pub rolling_curvature: Vec<f64>,
    /// Wheel profile `s` of the wheel point at each grid point \[m\].
    pub y_wheel: Vec<f64>,
    /// Local wheel surface angle at each grid point (wheelset frame) \[rad\].
    pub delta: Vec<f64>,
    /// `s` of each contact point of the row that this plane holds, the
    /// reference first \[m\].
    pub contact_s: Vec<f64>,
    /// `h0` at `contact_s`, evaluated on the curves (not interpolated) \[m\].
    pub contact_h0: Vec<f64>,
    /// Why the grid ends: `[at s[0], at the last s]`.
    pub ends: [SurfaceEnd; 2],
}

/// Why a [`GapSurface`]'s grid ends on one side.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case", tag = "reason")]
pub enum SurfaceEnd {
    /// The cut toward the neighbouring contact region (the wheel arc-length
    /// midpoint between the two regions' contact points): the surface with
    /// index `region` in the same list starts at the same wheel point.
    Cut {
        /// index of the neighbour surface in the list returned
        region: usize,
    },
    /// The next grid point's gap exceeds [`GapOptions::max_gap`].
    MaxGap,
    /// The grid of [`GapOptions::half_width`] ends.
    HalfWidth,
    /// A body is no longer a graph over the plane (its surface turns by
    /// ~90° relative to it: a flange flank, the gauge face), or the gap is
    /// not finite.
    Fold,
    /// The wheel or rail profile ends.
    ProfileEnd,
}

impl SurfaceEnd {
    /// The neighbour region beyond a cut end, `None` for any other end.
    pub fn cut_region(self) -> Option<usize> {
        match self {
            SurfaceEnd::Cut { region } => Some(region),
            _ => None,
        }
    }
}

impl GapSurface {
    /// `h(x, s) ≈ h0(s) + k(s) x²/2` \[m\] at `x` along the rolling direction
    /// and `s` along the plane \[m\], with `h0` and `k` interpolated linearly
    /// between grid points and held constant beyond the ends of the grid
    /// (the caller's grid should stay inside `s`). Valid for `|x| ≪ r`.
    pub fn at(&self, x: f64, s: f64) -> f64 {
        let (h, k) = self.interpolate(s);
        h + 0.5 * k * x * x
    }

    /// The contact patch's lateral coordinate (`docs/conventions.md`) of the
    /// plane coordinate `s`: `σ s` (left `+s`, right `−s`) \[m\].
    pub fn patch_y(&self, s: f64) -> f64 {
        self.side.sign() * s
    }

    fn interpolate(&self, s: f64) -> (f64, f64) {
        let n = self.s.len();
        if n == 1 || s <= self.s[0] {
            return (self.h0[0], self.rolling_curvature[0]);
        }
        if s >= self.s[n - 1] {
            return (self.h0[n - 1], self.rolling_curvature[n - 1]);
        }
        let ds = (self.s[n - 1] - self.s[0]) / (n - 1) as f64;
        let i = (((s - self.s[0]) / ds) as usize).min(n - 2);
        let w = ((s - self.s[i]) / ds).clamp(0.0, 1.0);
        let lerp = |v: &[f64]| v[i] + w * (v[i + 1] - v[i]);
        (lerp(&self.h0), lerp(&self.rolling_curvature))
    }
}

/// The gap surfaces of one wheel at lateral shift `y` \[m\], from a cold
/// [`ContactSolver::solve`]; see [`gap_surfaces_for_row`].
pub fn gap_surfaces(
    solver: &ContactSolver,
    y: f64,
    side: Side,
    options: &GapOptions,
) -> Result<Vec<GapSurface>, GeometryError> {
    let row = solver.solve(y)?;
    gap_surfaces_for_row(solver, &row, side, options)
}

/// The gap surfaces of one wheel for a contact row already solved (e.g. a
/// table row, or a [`ContactSolver::solve_from`]): one surface per separate
/// contact region, the one holding the primary contact first. Contacts
/// (in order along the wheel) whose angles differ by less than
/// `split_angle` from their neighbour's share a plane, referred to the one
/// with the smallest gap.
pub fn gap_surfaces_for_row(
    solver: &ContactSolver,
    row: &ContactRow,
    side: Side,
    options: &GapOptions,
) -> Result<Vec<GapSurface>, GeometryError> {
    validate(options)?;
    let bodies = Bodies::new(solver, row, side);
    let contacts = row.contacts(side);
    if contacts.is_empty() {
        return Err(GeometryError::NoContact { shift: row.y, side });
    }
    // Contacts along the wheel (ascending arc length), grouped by angle.
    let mut located: Vec<(f64, &ContactPoint)> = contacts
        .iter()
        .map(|c| (bodies.wheel_t_of(c.y_wheel, c.z_wheel), c))
        .collect();
    located.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut groups: Vec<Vec<(f64, &ContactPoint)>> = Vec::new();
    for item in located {
        match groups.last_mut() {
            Some(g)
                if (g.last().expect("groups are not empty").1.delta - item.1.delta).abs() <= options.split_angle =>
            {
                g.push(item)
            }
            _ => groups.push(vec![item]),
        }
    }
    let mut surfaces = Vec::with_capacity(groups.len());
    for (k, group) in groups.iter().enumerate() {
        // Wheel arc-length window of this region: mid-points to the neighbours.
        let t_lo = if k == 0 {
            f64::NEG_INFINITY
        } else {
            0.5 * (groups[k - 1].last().expect("not empty").0 + group[0].0)
        };
        let t_hi = if k + 1 == groups.len() {
            f64::INFINITY
        } else {
            0.5 * (group.last().expect("not empty").0 + groups[k + 1][0].0)
        };
        let reference = group
            .iter()
            .min_by(|a, b| a.1.gap.total_cmp(&b.1.gap))
            .expect("groups are not empty")
            .1;
        let mut others: Vec<&ContactPoint> = group
            .iter()
            .map(|g| g.1)
            .filter(|c| !std::ptr::eq(*c, reference))
            .collect();
        others.sort_by(|a, b| a.gap.total_cmp(&b.gap));
        surfaces.push(surface(
            &bodies,
            row,
            side,
            reference,
            &others,
            (t_lo, t_hi, k),
            options,
        )?);
    }
    // The region holding the primary (smallest-gap) contact first; the cut
    // ends renumbered from groups to positions in the sorted list.
    let g = |s: &GapSurface| s.contact_h0.iter().copied().fold(f64::INFINITY, f64::min);
    let mut order: Vec<usize> = (0..surfaces.len()).collect();
    order.sort_by(|&a, &b| g(&surfaces[a]).total_cmp(&g(&surfaces[b])));
    let mut position = vec![0; order.len()];
    for (pos, &k) in order.iter().enumerate() {
        position[k] = pos;
    }
    let mut sorted: Vec<GapSurface> = order.iter().map(|&k| surfaces[k].clone()).collect();
    for s in &mut sorted {
        for end in &mut s.ends {
            if let SurfaceEnd::Cut { region } = end {
                *region = position[*region];
            }
        }
    }
    Ok(sorted)
}

fn validate(o: &GapOptions) -> Result<(), GeometryError> {
    for (field, v) in [
        ("gap.half_width", o.half_width),
        ("gap.max_gap", o.max_gap),
        ("gap.split_angle", o.split_angle),
    ] {
        crate::wheelset::positive(field, v)?;
    }
    if o.samples < 3 {
        return Err(GeometryError::InvalidInput {
            field: "gap.samples",
            value: o.samples as f64,
            reason: "must be at least 3",
        });
    }
    Ok(())
}

/// A point of a placed curve in the side's outward frame.
#[derive(Clone, Copy, Debug)]
struct Placed {
    u: f64,
    z: f64,
    /// Tangent angle in the outward frame \[rad\].
    angle: f64,
}

/// The wheel and rail of one side placed at a row's pose.
struct Bodies<'a> {
    solver: &'a ContactSolver,
    side: Side,
    /// `σ y`, `σ φ`, `z_c`.
    y_s: f64,
    phi: f64,
    z_c: f64,
}

impl<'a> Bodies<'a> {
    fn new(solver: &'a ContactSolver, row: &ContactRow, side: Side) -> Bodies<'a> {
        Bodies {
            solver,
            side,
            y_s: side.sign() * row.y,
            phi: side.sign() * row.roll,
            z_c: row.dz + solver.nominal_radius(),
        }
    }

    /// Wheel point at arc length `t` (`docs/geometry.md`, "Rolled, shifted
    /// wheelset"), with the profile point for reporting.
    fn wheel(&self, t: f64) -> (Placed, crate::curve::CurvePoint) {
        let w = self.solver.wheel(self.side);
        let p = w.curve.eval(t);
        let uw = p.s + w.u_offset;
        let zw = p.z - w.z_tape - w.r0;
        let (sn, c) = self.phi.sin_cos();
        (
            Placed {
                u: self.y_s + uw * c - zw * sn,
                z: self.z_c + uw * sn + zw * c,
                angle: p.angle + self.phi,
            },
            p,
        )
    }

    /// Rail point at arc length `t` (track placement, `docs/geometry.md`).
    fn rail(&self, t: f64) -> Placed {
        let r = self.solver.rail(self.side);
        let p = r.curve.eval(t);
        Placed {
            u: p.s + r.u_offset,
            z: p.z - r.z_top,
            angle: p.angle,
        }
    }

    fn wheel_length(&self) -> f64 {
        self.solver.wheel(self.side).curve.length
    }

    fn rail_length(&self) -> f64 {
        self.solver.rail(self.side).curve.length
    }

    /// Arc length of the wheel sample nearest the profile point `(s, z)`.
    fn wheel_t_of(&self, s: f64, z: f64) -> f64 {
        nearest(&self.solver.wheel(self.side).curve, s, z)
    }

    /// Arc length of the rail sample nearest the canted profile point `(s', z')`.
    fn rail_t_of(&self, s: f64, z: f64) -> f64 {
        nearest(&self.solver.rail(self.side).curve, s, z)
    }
}

fn nearest(c: &crate::curve::SampledCurve, s: f64, z: f64) -> f64 {
    let (i, _) =
        c.s.iter()
            .zip(&c.z)
            .map(|(a, b)| (a - s).powi(2) + (b - z).powi(2))
            .enumerate()
            .fold(
                (0, f64::INFINITY),
                |(bi, bd), (i, d)| if d < bd { (i, d) } else { (bi, bd) },
            );
    c.t_of(i)
}

/// The reference plane.
#[derive(Clone, Copy, Debug)]
struct Plane {
    o: (f64, f64),
    theta: f64,
    es: (f64, f64),
    en: (f64, f64),
}

impl Plane {
    fn new(o: (f64, f64), theta: f64) -> Plane {
        let (sn, c) = theta.sin_cos();
        Plane {
            o,
            theta,
            es: (c, sn),
            en: (-sn, c),
        }
    }

    /// `(s, n)` of a point.
    fn coords(&self, p: &Placed) -> (f64, f64) {
        let (du, dz) = (p.u - self.o.0, p.z - self.o.1);
        (du * self.es.0 + dz * self.es.1, du * self.en.0 + dz * self.en.1)
    }
}

/// Slope `ds/dt` below which a curve counts as folding away from the plane
/// (its tangent within 3° of the plane normal).
const FOLD_SLOPE: f64 = 0.05;

/// Arc length `t` near `t0` of a curve where its plane coordinate `s` is
/// `target`, by Newton with steps limited to 1 mm; the reason where the
/// curve ends ([`SurfaceEnd::ProfileEnd`]) or folds (tangent turned by ~90°
/// relative to the plane, or no convergence: [`SurfaceEnd::Fold`]).
fn locate(
    eval: &dyn Fn(f64) -> Placed,
    plane: &Plane,
    length: f64,
    t0: f64,
    target: f64,
) -> Result<(f64, f64), SurfaceEnd> {
    let mut t = t0;
    for _ in 0..50 {
        let p = eval(t);
        let (s, n) = plane.coords(&p);
        let slope = (p.angle - plane.theta).cos();
        if slope < FOLD_SLOPE {
            return Err(SurfaceEnd::Fold);
        }
        let step = ((target - s) / slope).clamp(-1e-3, 1e-3);
        if (target - s).abs() < 1e-13 {
            return Ok((t, n));
        }
        let next = t + step;
        if !(0.0..=length).contains(&next) {
            return Err(SurfaceEnd::ProfileEnd);
        }
        t = next;
    }
    Err(SurfaceEnd::Fold)
}

/// One grid point: `(t_w, t_r, h0, k, y_wheel, delta)`.
type GridPoint = (f64, f64, f64, f64, f64, f64);

fn surface(
    bodies: &Bodies,
    row: &ContactRow,
    side: Side,
    reference: &ContactPoint,
    others: &[&ContactPoint],
    (t_lo, t_hi, group): (f64, f64, usize),
    options: &GapOptions,
) -> Result<GapSurface, GeometryError> {
    let sigma = side.sign();
    let plane = Plane::new(
        (sigma * reference.y_track, reference.z_track),
        reference.delta + bodies.phi,
    );
    let wheel = |t: f64| bodies.wheel(t).0;
    let rail = |t: f64| bodies.rail(t);
    let (lw, lr) = (bodies.wheel_length(), bodies.rail_length());
    let delta_ref = reference.delta;
    // Gap at plane coordinate s, from starting arc lengths (tw, tr).
    let at = |s: f64, tw: f64, tr: f64| -> Result<GridPoint, SurfaceEnd> {
        let (tw, nw) = locate(&wheel, &plane, lw, tw, s)?;
        let (tr, nr) = locate(&rail, &plane, lr, tr, s)?;
        let (_, p) = bodies.wheel(tw);
        let r = bodies.solver.wheel(side).radius(p.z);
        let d = wrap(p.angle);
        let k = d.cos() / (r * (d - delta_ref).cos());
        Ok((tw, tr, nw - nr, k, p.s, d))
    };
    let bad = |field: &'static str, value: f64| GeometryError::InvalidInput {
        field,
        value,
        reason: "the contact point could not be located on the placed curves",
    };
    let tw0 = bodies.wheel_t_of(reference.y_wheel, reference.z_wheel);
    let tr0 = bodies.rail_t_of(reference.y_rail, reference.z_rail);
    let origin = at(0.0, tw0, tr0).map_err(|_| bad("gap.reference_point", reference.y_wheel))?;
    // Exact h0 at the contact points this plane holds.
    let mut contact_s = vec![0.0];
    let mut contact_h0 = vec![origin.2];
    for c in others {
        let (s, _) = plane.coords(&Placed {
            u: sigma * c.y_track,
            z: c.z_track,
            angle: 0.0,
        });
        let tw = bodies.wheel_t_of(c.y_wheel, c.z_wheel);
        let tr = bodies.rail_t_of(c.y_rail, c.z_rail);
        let g = at(s, tw, tr).map_err(|_| bad("gap.contact_point", c.y_wheel))?;
        contact_s.push(s);
        contact_h0.push(g.2);
    }
    // The grid, marched outward from the point nearest s = 0.
    let n = options.samples;
    let ds = 2.0 * options.half_width / (n - 1) as f64;
    let grid = |i: usize| -options.half_width + i as f64 * ds;
    let i0 = ((options.half_width / ds).round() as usize).min(n - 1);
    // A grid point kept, or why the grid ends before it (a cut as the
    // neighbouring group's index, remapped by the caller).
    let accept = |g: Result<GridPoint, SurfaceEnd>| -> Result<GridPoint, SurfaceEnd> {
        let g = g?;
        if g.0 < t_lo {
            Err(SurfaceEnd::Cut { region: group - 1 })
        } else if g.0 > t_hi {
            Err(SurfaceEnd::Cut { region: group + 1 })
        } else if !g.2.is_finite() {
            Err(SurfaceEnd::Fold)
        } else if g.2 > options.max_gap {
            Err(SurfaceEnd::MaxGap)
        } else {
            Ok(g)
        }
    };
    let mut points: Vec<Option<GridPoint>> = vec![None; n];
    let first = accept(at(grid(i0), origin.0, origin.1));
    points[i0] = first.ok();
    let mut ends = [first.err().unwrap_or(SurfaceEnd::HalfWidth); 2];
    if let Ok(first) = first {
        for (end, dir) in [(0, -1i64), (1, 1)] {
            let mut prev = first;
            let mut i = i0 as i64 + dir;
            ends[end] = SurfaceEnd::HalfWidth;
            while (0..n as i64).contains(&i) {
                match accept(at(grid(i as usize), prev.0, prev.1)) {
                    Ok(g) => {
                        points[i as usize] = Some(g);
                        prev = g;
                    }
                    Err(why) => {
                        ends[end] = why;
                        break;
                    }
                }
                i += dir;
            }
        }
    }
    let kept: Vec<(f64, GridPoint)> = points
        .iter()
        .enumerate()
        .filter_map(|(i, p)| p.map(|p| (grid(i), p)))
        .collect();
    if kept.is_empty() {
        return Err(bad("gap.reference_point", reference.y_wheel));
    }
    Ok(GapSurface {
        side,
        shift: row.y,
        angle: reference.delta,
        roll: row.roll,
        origin_track: (reference.y_track, reference.z_track),
        s: kept.iter().map(|k| k.0).collect(),
        h0: kept.iter().map(|k| k.1 .2).collect(),
        rolling_curvature: kept.iter().map(|k| k.1 .3).collect(),
        y_wheel: kept.iter().map(|k| k.1 .4).collect(),
        delta: kept.iter().map(|k| k.1 .5).collect(),
        contact_s,
        contact_h0,
        ends,
    })
}

/// An angle in `[−π, π)`.
fn wrap(a: f64) -> f64 {
    use std::f64::consts::PI;
    a - 2.0 * PI * ((a + PI) / (2.0 * PI)).floor()
}
