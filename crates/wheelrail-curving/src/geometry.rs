//! The contact geometry the curving solver needs, built once from the
//! geometry crate's contact table: per branch (the shifts between two jumps
//! of a contact point) the roll, the axle height and, per wheel, the contact
//! point's angle, rolling radius, position and the Hertz ellipse at a
//! reference load.
//!
//! # Branches and jumps
//!
//! The table's jumps ([`wheelrail_geometry::Jump`], either wheel) cut the
//! shift axis into branches. Within a branch every quantity is a smooth
//! function of the shift and is interpolated by a C¹ cubic Hermite
//! interpolant through the table rows (derivatives of the parabola through
//! three neighbouring rows). **Nothing is interpolated across a jump**: each
//! branch ends with a sample solved by the contact search 1 µm inside the
//! jump (the table's jumps are bisected to `jump_resolution`, 1 µm by
//! default), on the branch's own side, and the geometry is not evaluated
//! beyond a branch's ends except by at most that 1 µm, where it is
//! extrapolated linearly along the chord of the end segment.
//!
//! At a jump both contact points of the jumping wheel touch: the end sample
//! of the branch below gives the point that is left ([`TwoPoint::lower`]),
//! the first sample of the branch above the point that is taken
//! ([`TwoPoint::upper`]); the regime solved there is the two-point regime.
//!
//! # Hertz
//!
//! For every sample and wheel the Hertz problem is solved once at the
//! reference load [`REFERENCE_LOAD`] with `A = k_wheel_rolling / 2` (a
//! straight rail has no curvature along the track) and
//! `B = (k_wheel + k_rail) / 2` (Moas 1987 eq 2.2); under any other load `N`
//! the semi-axes are `a, b ∝ N^(1/3)` (Moas eq 2.6,
//! [`wheelrail_contact::creep::EllipticPatch::with_load`]). The reference
//! semi-axes are interpolated along the branch like the other quantities
//! (they are smooth functions of the curvatures).

use crate::error::CurvingError;
use serde::Serialize;
use wheelrail_contact::hertz::{HertzGeometry, HertzSolution};
use wheelrail_core::MaterialPair;
use wheelrail_geometry::{ContactPoint, ContactRow, ContactSolver, ContactTable, Side};

/// The normal load at which the reference Hertz ellipses are solved \[N\].
pub const REFERENCE_LOAD: f64 = 1e4;

/// Distance inside a jump at which the end samples of a branch are solved \[m\].
pub const JUMP_OFFSET: f64 = 1e-6;

/// Number of interpolated values per sample: roll, dz and 10 per wheel.
const NV: usize = 2 + 2 * NP;
/// Values per contact point.
const NP: usize = 10;

/// The geometry of one contact point at one shift (interpolated).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct PointGeometry {
    /// δ \[rad\]: contact angle in the wheel's profile frame (docs/conventions.md)
    pub delta: f64,
    /// r \[m\]: rolling radius
    pub r: f64,
    /// lateral position of the contact point in the track frame \[m\] (`y`, positive left)
    pub y_track: f64,
    /// height of the contact point in the track frame \[m\] (0 = rail top)
    pub z_track: f64,
    /// lateral position on the wheel profile \[m\] (`s`, 0 at the tape circle)
    pub y_wheel: f64,
    /// lateral curvature of the wheel \[1/m\], positive convex
    pub k_wheel: f64,
    /// lateral curvature of the rail \[1/m\], positive convex
    pub k_rail: f64,
    /// curvature of the wheel along the rolling direction `cos δ / r` \[1/m\]
    pub k_wheel_rolling: f64,
    /// Hertz semi-axis along the rolling direction at [`REFERENCE_LOAD`] \[m\]
    pub a_ref: f64,
    /// Hertz semi-axis across at [`REFERENCE_LOAD`] \[m\]
    pub b_ref: f64,
}

impl PointGeometry {
    /// `δ > 45°`: a flange contact (the geometry crate's default flange angle).
    pub fn is_flange(&self) -> bool {
        self.delta > std::f64::consts::FRAC_PI_4
    }

    fn to_values(self) -> [f64; NP] {
        [
            self.delta,
            self.r,
            self.y_track,
            self.z_track,
            self.y_wheel,
            self.k_wheel,
            self.k_rail,
            self.k_wheel_rolling,
            self.a_ref,
            self.b_ref,
        ]
    }

    fn from_values(v: &[f64]) -> Self {
        PointGeometry {
            delta: v[0],
            r: v[1],
            y_track: v[2],
            z_track: v[3],
            y_wheel: v[4],
            k_wheel: v[5],
            k_rail: v[6],
            k_wheel_rolling: v[7],
            a_ref: v[8],
            b_ref: v[9],
        }
    }
}

/// The single-point geometry of the wheelset at one shift.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct WheelsetGeometry {
    /// lateral shift \[m\], positive left
    pub shift: f64,
    /// roll angle \[rad\], positive lifts the left wheel
    pub roll: f64,
    /// axle-centre height above the rail-top plane minus r0 \[m\]
    pub dz: f64,
    /// the left wheel's contact
    pub left: PointGeometry,
    /// the right wheel's contact
    pub right: PointGeometry,
}

impl WheelsetGeometry {
    /// The contact of one wheel.
    pub fn point(&self, side: Side) -> &PointGeometry {
        match side {
            Side::Left => &self.left,
            Side::Right => &self.right,
        }
    }
}

/// The two-point geometry at a jump of one wheel's contact point.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct TwoPoint {
    /// the jump shift \[m\] (the wheelset's lateral shift in this regime)
    pub shift: f64,
    /// the wheel with two contacts
    pub side: Side,
    /// one of the two points is a flange contact (δ > 45°): the flange jump `x_f`
    pub flange: bool,
    /// roll \[rad\] at the jump
    pub roll: f64,
    /// axle height minus r0 \[m\] at the jump
    pub dz: f64,
    /// the jumping wheel's contact on the branch below the jump shift
    pub lower: PointGeometry,
    /// the jumping wheel's contact on the branch above the jump shift
    pub upper: PointGeometry,
    /// the other wheel's (single) contact
    pub other: PointGeometry,
}

impl TwoPoint {
    /// The point on the branch nearer the track centre (the one being left
    /// as the wheelset moves outward toward `side`), and the outer one.
    pub fn inner_outer(&self) -> (&PointGeometry, &PointGeometry) {
        match (self.side, self.shift >= 0.0) {
            (Side::Left, true) | (Side::Right, true) => (&self.lower, &self.upper),
            _ => (&self.upper, &self.lower),
        }
    }
}

/// A branch of the geometry: the shifts between two jumps.
#[derive(Clone, Debug, PartialEq)]
struct Branch {
    /// lowest shift \[m\] (a jump shift or the table's start)
    lo: f64,
    /// highest shift \[m\]
    hi: f64,
    /// sample shifts, ascending
    ys: Vec<f64>,
    /// sampled values
    values: Vec<[f64; NV]>,
    /// derivatives d(values)/dy
    slopes: Vec<[f64; NV]>,
}

/// Contact geometry for the solver (module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct CurvingGeometry {
    branches: Vec<Branch>,
    /// jumps between consecutive branches (`jumps[k]` joins branch k and k+1)
    jumps: Vec<TwoPoint>,
    nominal_radius: f64,
    materials: MaterialPair,
    x_f_left: Option<f64>,
    x_f_right: Option<f64>,
}

fn point_values(p: &ContactPoint, materials: &MaterialPair) -> [f64; NP] {
    let geometry = HertzGeometry::new(0.5 * p.k_wheel_rolling, 0.5 * (p.k_wheel + p.k_rail));
    let (a_ref, b_ref) = match HertzSolution::solve(&geometry, REFERENCE_LOAD, materials) {
        Ok(h) if h.a.is_finite() && h.b.is_finite() && h.a > 0.0 && h.b > 0.0 => (h.a, h.b),
        _ => (f64::NAN, f64::NAN),
    };
    PointGeometry {
        delta: p.delta,
        r: p.r,
        y_track: p.y_track,
        z_track: p.z_track,
        y_wheel: p.y_wheel,
        k_wheel: p.k_wheel,
        k_rail: p.k_rail,
        k_wheel_rolling: p.k_wheel_rolling,
        a_ref,
        b_ref,
    }
    .to_values()
}

fn row_values(row: &ContactRow, materials: &MaterialPair) -> [f64; NV] {
    let mut v = [0.0; NV];
    v[0] = row.roll;
    v[1] = row.dz;
    v[2..2 + NP].copy_from_slice(&point_values(row.primary(Side::Left), materials));
    v[2 + NP..].copy_from_slice(&point_values(row.primary(Side::Right), materials));
    v
}

fn wheelset_from_values(shift: f64, v: &[f64; NV]) -> WheelsetGeometry {
    WheelsetGeometry {
        shift,
        roll: v[0],
        dz: v[1],
        left: PointGeometry::from_values(&v[2..2 + NP]),
        right: PointGeometry::from_values(&v[2 + NP..]),
    }
}

/// Slopes of the C¹ Hermite interpolant: the derivative of the parabola
/// through each sample and its two neighbours (one-sided at the ends; the
/// chord when there are only two samples).
fn slopes(ys: &[f64], values: &[[f64; NV]]) -> Vec<[f64; NV]> {
    let n = ys.len();
    let mut out = vec![[0.0; NV]; n];
    if n < 2 {
        return out;
    }
    if n == 2 {
        let h = ys[1] - ys[0];
        for j in 0..NV {
            let s = (values[1][j] - values[0][j]) / h;
            out[0][j] = s;
            out[1][j] = s;
        }
        return out;
    }
    for i in 0..n {
        // the three-point stencil around i (shifted inward at the ends)
        let k = i.clamp(1, n - 2);
        let (x0, x1, x2) = (ys[k - 1], ys[k], ys[k + 1]);
        let x = ys[i];
        for j in 0..NV {
            let (f0, f1, f2) = (values[k - 1][j], values[k][j], values[k + 1][j]);
            // derivative of the Lagrange parabola at x
            let d0 = f0 * ((x - x1) + (x - x2)) / ((x0 - x1) * (x0 - x2));
            let d1 = f1 * ((x - x0) + (x - x2)) / ((x1 - x0) * (x1 - x2));
            let d2 = f2 * ((x - x0) + (x - x1)) / ((x2 - x0) * (x2 - x1));
            out[i][j] = d0 + d1 + d2;
        }
    }
    out
}

impl Branch {
    fn new(lo: f64, hi: f64, ys: Vec<f64>, values: Vec<[f64; NV]>) -> Branch {
        let slopes = slopes(&ys, &values);
        Branch {
            lo,
            hi,
            ys,
            values,
            slopes,
        }
    }

    /// The Hermite interpolant at `y`; beyond the samples (at most the
    /// 1 µm between an end sample and its jump) the chord of the end
    /// segment extended (linear extrapolation), so that the equations do
    /// not see a flat geometry there. (The chord, not the end tangent of the
    /// cubic: the parabola slope at an end sample 1 µm from a jump can be
    /// dominated by the steep last µm of the flange root, 3.7 rad/mm on
    /// S1002/UIC60, and extrapolate δ by 4 mrad in 1 µm.)
    fn eval(&self, y: f64) -> [f64; NV] {
        let n = self.ys.len();
        if n == 1 {
            return self.values[0];
        }
        for (end, next) in [(0, 1), (n - 1, n - 2)] {
            let beyond = if end == 0 { y < self.ys[0] } else { y > self.ys[n - 1] };
            if beyond {
                // the chord of the end segment
                let h = self.ys[next] - self.ys[end];
                let d = y - self.ys[end];
                return std::array::from_fn(|j| {
                    self.values[end][j] + d * (self.values[next][j] - self.values[end][j]) / h
                });
            }
        }
        let k = match self.ys.binary_search_by(|p| p.total_cmp(&y)) {
            Ok(k) => k.min(n - 2),
            Err(k) => k.saturating_sub(1).min(n - 2),
        };
        let (y0, y1) = (self.ys[k], self.ys[k + 1]);
        let h = y1 - y0;
        let t = (y - y0) / h;
        let (t2, t3) = (t * t, t * t * t);
        let h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
        let h10 = t3 - 2.0 * t2 + t;
        let h01 = -2.0 * t3 + 3.0 * t2;
        let h11 = t3 - t2;
        let mut out = [0.0; NV];
        for (j, o) in out.iter_mut().enumerate() {
            *o = h00 * self.values[k][j]
                + h10 * h * self.slopes[k][j]
                + h01 * self.values[k + 1][j]
                + h11 * h * self.slopes[k + 1][j];
        }
        out
    }
}

/// How far a wheel's primary contact moved between two rows \[m\].
fn moved(a: &ContactRow, b: &ContactRow, side: Side) -> f64 {
    let (p, q) = (a.primary(side), b.primary(side));
    (p.y_wheel - q.y_wheel).abs().max((p.y_rail - q.y_rail).abs())
}

impl CurvingGeometry {
    /// Builds the branches from a contact table (module docs). `solver` is
    /// the one the table was computed with: it solves the end samples of
    /// each branch 1 µm inside each jump.
    pub fn new(solver: &ContactSolver, table: &ContactTable, materials: &MaterialPair) -> Result<Self, CurvingError> {
        let rows = &table.rows;
        if rows.len() < 2 {
            return Err(CurvingError::EmptyTable);
        }
        // jump shifts, merged when closer than 4 offsets
        let mut cuts: Vec<(f64, Side)> = Vec::new();
        for j in &table.jumps {
            if j.shift <= rows[0].y || j.shift >= rows[rows.len() - 1].y {
                continue;
            }
            if cuts.last().is_some_and(|c| (j.shift - c.0).abs() < 4.0 * JUMP_OFFSET) {
                continue;
            }
            cuts.push((j.shift, j.side));
        }
        let mut branches = Vec::with_capacity(cuts.len() + 1);
        // the branch-end rows (below, above) at each cut
        let mut ends: Vec<(ContactRow, ContactRow)> = Vec::with_capacity(cuts.len());
        let mut lo = rows[0].y;
        let mut start: Option<ContactRow> = None;
        for k in 0..=cuts.len() {
            let last = k == cuts.len();
            let hi = if last { rows[rows.len() - 1].y } else { cuts[k].0 };
            let mut samples: Vec<ContactRow> = start.take().into_iter().collect();
            samples.extend(
                rows.iter()
                    .filter(|r| {
                        let above_lo = if k == 0 { r.y >= lo } else { r.y > lo + JUMP_OFFSET };
                        let below_hi = if last { r.y <= hi } else { r.y < hi - JUMP_OFFSET };
                        above_lo && below_hi
                    })
                    .cloned(),
            );
            if !last {
                // end sample of this branch and start sample of the next,
                // 1 µm on either side of the cut, each from its own branch
                let side = cuts[k].1;
                let inner_below = samples.last().cloned();
                let inner_above = rows.iter().find(|r| r.y > hi + JUMP_OFFSET).cloned();
                let below = end_sample(solver, hi - JUMP_OFFSET, inner_below.as_ref(), side)?;
                let above = end_sample(solver, hi + JUMP_OFFSET, inner_above.as_ref(), side)?;
                samples.push(below.clone());
                start = Some(above.clone());
                ends.push((below, above));
            }
            let ys: Vec<f64> = samples.iter().map(|r| r.y).collect();
            let values: Vec<[f64; NV]> = samples.iter().map(|r| row_values(r, materials)).collect();
            branches.push(Branch::new(lo, hi, ys, values));
            lo = hi;
        }
        let jumps = cuts
            .iter()
            .zip(&ends)
            .map(|(&(shift, side), (below, above))| {
                let vb = row_values(below, materials);
                let va = row_values(above, materials);
                let gb = wheelset_from_values(shift, &vb);
                let ga = wheelset_from_values(shift, &va);
                let lower = *gb.point(side);
                let upper = *ga.point(side);
                let other_b = gb.point(side.other());
                let other_a = ga.point(side.other());
                let mut ov = [0.0; NP];
                for (j, o) in ov.iter_mut().enumerate() {
                    *o = 0.5 * (other_b.to_values()[j] + other_a.to_values()[j]);
                }
                TwoPoint {
                    shift,
                    side,
                    flange: lower.is_flange() != upper.is_flange(),
                    roll: 0.5 * (gb.roll + ga.roll),
                    dz: 0.5 * (gb.dz + ga.dz),
                    lower,
                    upper,
                    other: PointGeometry::from_values(&ov),
                }
            })
            .collect();
        Ok(CurvingGeometry {
            branches,
            jumps,
            nominal_radius: solver.nominal_radius(),
            materials: *materials,
            x_f_left: table.x_f_left,
            x_f_right: table.x_f_right,
        })
    }

    /// r0 \[m\]: nominal rolling radius.
    pub fn nominal_radius(&self) -> f64 {
        self.nominal_radius
    }

    /// The materials of wheel and rail.
    pub fn materials(&self) -> &MaterialPair {
        &self.materials
    }

    /// `x_f` toward the left and toward the right \[m\] (positive), from the table.
    pub fn flange_shifts(&self) -> (Option<f64>, Option<f64>) {
        (self.x_f_left, self.x_f_right)
    }

    /// a \[m\]: the lateral semi-distance of the two contact points at
    /// the sample nearest the centred position, `(y_L − y_R) / 2` (the
    /// thesis' semi-gauge; used to scale the moment residuals).
    pub fn semi_gauge(&self) -> f64 {
        let mut best = (f64::INFINITY, 0.75);
        for b in &self.branches {
            for (y, v) in b.ys.iter().zip(&b.values) {
                if y.abs() < best.0 {
                    best = (y.abs(), 0.5 * (v[2 + 2] - v[2 + NP + 2]));
                }
            }
        }
        best.1
    }

    /// Number of branches.
    pub fn branch_count(&self) -> usize {
        self.branches.len()
    }

    /// The shift range `[lo, hi]` of branch `k` \[m\].
    pub fn branch_range(&self, k: usize) -> (f64, f64) {
        (self.branches[k].lo, self.branches[k].hi)
    }

    /// The jumps between branches, ascending: `jumps()[k]` joins branch `k`
    /// and `k + 1`.
    pub fn jumps(&self) -> &[TwoPoint] {
        &self.jumps
    }

    /// The shift range of the whole geometry \[m\].
    pub fn range(&self) -> (f64, f64) {
        (self.branches[0].lo, self.branches[self.branches.len() - 1].hi)
    }

    /// The branch containing `shift` (the lower one at a jump shift).
    pub fn branch_of(&self, shift: f64) -> Result<usize, CurvingError> {
        let (min, max) = self.range();
        if !(shift >= min && shift <= max) {
            return Err(CurvingError::OutOfTable { shift, min, max });
        }
        Ok(self
            .branches
            .iter()
            .position(|b| shift <= b.hi)
            .unwrap_or(self.branches.len() - 1))
    }

    /// The single-point geometry at `shift` on branch `branch` (evaluated
    /// within the branch only; beyond its end samples, i.e. within 1 µm of
    /// a jump, extrapolated linearly along the end segment's chord).
    pub fn at(&self, branch: usize, shift: f64) -> Result<WheelsetGeometry, CurvingError> {
        let b = self.branches.get(branch).ok_or(CurvingError::InvalidInput {
            field: "branch",
            value: branch as f64,
            reason: "no such branch",
        })?;
        let (min, max) = self.range();
        if !shift.is_finite() || shift < min - JUMP_OFFSET || shift > max + JUMP_OFFSET {
            return Err(CurvingError::OutOfTable { shift, min, max });
        }
        let g = wheelset_from_values(shift, &b.eval(shift));
        for side in Side::BOTH {
            let p = g.point(side);
            if !(p.a_ref.is_finite() && p.b_ref.is_finite()) {
                return Err(CurvingError::NoEllipse { side, shift });
            }
        }
        Ok(g)
    }
}

/// The contact state at `y`, solved from the roll of `inner` (the nearest
/// row of the same branch) and checked to be on that branch (its primary
/// contact on `side` near `inner`'s).
fn end_sample(
    solver: &ContactSolver,
    y: f64,
    inner: Option<&ContactRow>,
    side: Side,
) -> Result<ContactRow, CurvingError> {
    let guess = inner.map(|r| r.roll).unwrap_or(0.0);
    let row = solver.solve_from(y, guess)?;
    if let Some(inner) = inner {
        if moved(&row, inner, side) > 2e-3 {
            // the solve fell onto the other branch: the primary contact is
            // then a secondary one; pick the contact nearest the inner row's
            let target = inner.primary(side);
            let mut row = row;
            let list = match side {
                Side::Left => &mut row.left,
                Side::Right => &mut row.right,
            };
            if let Some(k) = (0..list.len()).min_by(|&i, &j| {
                let d = |p: &ContactPoint| (p.y_wheel - target.y_wheel).abs();
                d(&list[i]).total_cmp(&d(&list[j]))
            }) {
                list.swap(0, k);
            }
            return Ok(row);
        }
    }
    Ok(row)
}
