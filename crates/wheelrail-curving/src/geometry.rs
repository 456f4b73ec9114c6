//! The contact geometry the curving solver needs, built once from the
//! geometry crate's contact table: per branch (the shifts between two jumps
//! of a contact point) the roll, the axle height and, per wheel, the contact
//! point's angle, rolling radius, position and the Hertz ellipse at a
//! reference load.
//!
//! # Branches and jumps
//!
//! The jumps of the contact points cut the shift axis into branches.
//! Within a branch every quantity is a smooth function of the shift and is
//! interpolated by a C¹ cubic Hermite interpolant through the samples
//! (derivatives of the parabola through three neighbouring samples).
//! **Nothing is interpolated across a jump.**
//!
//! A jump is located exactly (docs/curving.md §8, "Two-point contact at a
//! jump"). Every pair of neighbouring table rows holding one of the
//! table's jumps ([`wheelrail_geometry::Jump`], bisected by the table to
//! 1 µm only) is bisected recursively to 1 nm wherever the primary contact
//! moves by more than 20 µm, so that several jumps between two rows are all
//! found (S1002/UIC60: the flange root jumps 0.53 µm before the flange).
//! At each, with A the primary contact below and B above, the shift where
//! both touch is solved,
//!
//! ```text
//!   h(y) = g_B(y) − g_A(y) = 0        (vertical gaps of the two gap minima)
//! ```
//!
//! by regula falsi to `|h| ≤ TWO_POINT_GAP` (1e-12 m). The contact state
//! there is the [`TwoPoint`]: one roll and axle height, both points of the
//! jumping wheel touching ([`TwoPoint::lower`] = A, [`TwoPoint::upper`] =
//! B) and the other wheel's contact. The branch below ends with a sample at
//! exactly that shift with A, the branch above starts there with B. Jumps
//! are never merged, however close; the equations at a jump use exactly
//! the pair that touches there. Assumption: the gap difference `h` is
//! continuous across the jump (both minima exist on both sides within the
//! search's two-point tolerance, 10 µm), true at a jump of the primary
//! contact between two distinct minima.
//!
//! # Folds
//!
//! On a steep flange (contact at 72.0°–75.4° on the measured pairs below;
//! S1002/UIC60's 69.6° does not fold) the rigid wheelset's state in which
//! the flange alone touches turns back toward the centre (`f'(φ)` of the
//! contact search changes sign where `tan δ · |Z_rel|` of the flange point
//! outweighs the lever arms), so the two-point state is a *fold*: the
//! branch marched from the centre ends there, and just beyond it the
//! search finds a state with another roll (the tread lifted, the flange
//! contact elsewhere on the flange). Measured: Car7216_0001r.whl on UIC60
//! at ±5.248505 mm (roll −0.407 → −1.169 mrad, the tread 1.1 mm off),
//! avg_wheel.whl on UIC60 at ±9.113435 mm (−2.31 → −9.55 mrad),
//! Car7216_0001r.whl on avg_HR.BAN at ±5.277632 mm (−0.33736 →
//! −0.33868 mrad). The other wheel's contact moves with the roll jump
//! (0.36 mm on the wheel for Car7216/UIC60), which the table reports as a
//! jump of that wheel too; it has one gap minimum on both sides and no
//! two-point state of its own, and the fold's cut is its branch boundary.
//! `h` is not continuous across a fold (it jumps by 9e-8 m across the last
//! representable shift for Car7216/avg_HR.BAN), so when regula falsi does
//! not reach [`TWO_POINT_GAP`] the bracket is bisected by the roll
//! instead (`fold`): a row continues the inner state if its roll is
//! nearer the inner end's than the outer end's (a continuous branch's roll
//! change halves with the bracket, the fold's jump does not), down to the
//! resolution of `f64` (1e-18 m). The inner end's two lowest minima are
//! the two-point state; they must agree to the search's lift tolerance
//! (1e-11 m): measured 4.4e-12, 6.9e-12 and 8.2e-12 m for the three
//! folds above: the inner branch ends, in the search, where its second
//! minimum is within the search's own convergence (1e-11 m in lift) of the
//! first, so 1e-12 m cannot be reached there. The branch on
//! the outer side starts with the outer state, not with the two-point
//! state's roll. A fold at which the jumping wheel touches at one point on
//! both sides (avg_wheel.whl on avg_HR.BAN at ±9.166855 mm: the
//! flange-only branch itself turns, roll −1.60 → −8.62 mrad) has no
//! two-point state: [`CurvingError::RigidFold`] names the shift range that
//! stops short of it.
//!
//! Beyond a branch's end samples (only Newton's trial steps go there) the
//! geometry is extrapolated linearly along the chord of the end segment.
//!
//! # Adaptive refinement
//!
//! The samples of each branch (the table's rows and the jump samples) are
//! refined until the interpolant at every segment midpoint matches a fresh
//! contact search there to [`REFINE_ANGLE`] (0.0125°) in roll and δ and
//! [`REFINE_LENGTH`] (0.25 µm) in dz, r, y_track, z_track and y_wheel of
//! both wheels, a quarter of the promised 0.05° and 1 µm; a segment that
//! misses is split at its midpoint (the fresh search becomes the sample)
//! down to [`MIN_SEGMENT`]. Chosen over evaluating the search inside the
//! equations because the interpolant stays C¹ for the finite-difference
//! Jacobian and costs nothing per Newton step. On S1002/UIC60 (±9 mm,
//! 0.1 mm rows) it adds 158 samples (562 midpoint searches); the largest
//! midpoint deviation left is 2.1e-5 rad and 0.22 µm, and 401 fresh
//! searches 1 µm apart around x_f differ by at most 0.0014° and 0.28 µm
//! (before: 2° and 0.3 mm). [`CurvingGeometry::refinement`] reports these
//! numbers for any profile pair.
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

/// Distance from a jump at which the regime logic starts an iterate on a
/// branch next to it \[m\] (at most half the branch).
pub const JUMP_OFFSET: f64 = 1e-6;

/// The two points of a two-point contact have equal gaps to this at the
/// jump shift \[m\] (1 pm: the search's own lift tolerance is 1e-11 m; any
/// elastic approach is 1e-5 m or more, so the normal-load split does not
/// see it).
pub const TWO_POINT_GAP: f64 = 1e-12;

/// Most regula-falsi steps of the two-point shift.
const TWO_POINT_ITERATIONS: usize = 100;

/// Width of the bracket to which a jump is bisected before its two-point
/// shift is solved \[m\] (1 nm: S1002/UIC60's flange-root jump is 0.5 µm
/// before its flange jump).
const LOCATE_WIDTH: f64 = 1e-9;

/// Motion of the primary contact (on the wheel or on the rail) across a
/// bracket that makes it hold a jump \[m\] (the table's default
/// `jump_min`). A continuous branch moves by at most 0.3 mm per µm of
/// shift even on S1002's steep flange root, i.e. 0.3 µm across a
/// [`LOCATE_WIDTH`] bracket.
const JUMP_MIN: f64 = 20e-6;

/// A point is followed along the wheel from one row to a nearby one if it
/// moved by at most this \[m\].
const TRACK_RADIUS: f64 = 10e-6;

/// Table rows this close to a jump shift are left out of the branches (the
/// jump sample is there) \[m\].
const SAMPLE_CLEARANCE: f64 = 1e-9;

/// The interpolant matches a fresh contact search at every segment midpoint
/// to this in roll and δ \[rad\] (0.0125°, a quarter of the 0.05° the
/// geometry promises).
pub const REFINE_ANGLE: f64 = 0.0125 * std::f64::consts::PI / 180.0;

/// ... and to this in dz, r and the contact positions (y_track, z_track,
/// y_wheel) \[m\] (a quarter of the 1 µm promised).
pub const REFINE_LENGTH: f64 = 0.25e-6;

/// Segments are not split below this width \[m\].
pub const MIN_SEGMENT: f64 = 1e-9;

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
    refinement: Refinement,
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

/// A jump located exactly: the two-point state of the jumping wheel.
#[derive(Clone, Debug)]
struct Cut {
    /// the jumping wheel
    side: Side,
    /// the contact state at the two-point shift `row.y`
    row: ContactRow,
    /// the jumping wheel's point of the branch below (primary just below `row.y`)
    lower: ContactPoint,
    /// the jumping wheel's point of the branch above
    upper: ContactPoint,
    /// at a fold ([`fold`]): the rigid state the wheelset snaps to, which
    /// starts the branch on the outer side of the jump in place of `row`
    fold: Option<Fold>,
}

/// The far side of a jump at a fold of the rigid contact states.
#[derive(Clone, Debug)]
struct Fold {
    /// the state just beyond the fold (its own roll; the jumping wheel
    /// touches at its primary only)
    outer: ContactRow,
    /// the outer state is on the branch below the jump shift (the jump is
    /// at a negative shift)
    outer_is_below: bool,
}

impl Cut {
    /// The end sample at the jump shift of the branch below (`above =
    /// false`) or above it.
    fn end_values(&self, above: bool, materials: &MaterialPair) -> [f64; NV] {
        match &self.fold {
            Some(f) if f.outer_is_below != above => row_values(&f.outer, materials),
            _ => values_with(
                &self.row,
                self.side,
                if above { &self.upper } else { &self.lower },
                materials,
            ),
        }
    }
}

/// The contact of `row`'s wheel `side` nearest `target` along the wheel, if
/// within [`TRACK_RADIUS`] of it.
fn track<'r>(row: &'r ContactRow, side: Side, target: &ContactPoint) -> Option<(usize, &'r ContactPoint)> {
    row.contacts(side)
        .iter()
        .enumerate()
        .min_by(|a, b| {
            let d = |p: &ContactPoint| (p.y_wheel - target.y_wheel).abs();
            d(a.1).total_cmp(&d(b.1))
        })
        .filter(|(_, p)| (p.y_wheel - target.y_wheel).abs() <= TRACK_RADIUS)
}

/// The brackets of width at most [`LOCATE_WIDTH`] in `[lo.y, hi.y]` across
/// which the primary contact of `side` jumps (moves by more than
/// [`JUMP_MIN`]), by recursive bisection: a half is searched further when
/// its ends' primaries are more than `JUMP_MIN` apart, so that several
/// jumps in one bracket (S1002's flange-root jump 0.5 µm before its flange
/// jump) are all found. Each solve starts from the roll of the bracket's
/// end nearer the centre (the branch marched from the centre).
fn locate(
    solver: &ContactSolver,
    lo: ContactRow,
    hi: ContactRow,
    side: Side,
    out: &mut Vec<(ContactRow, ContactRow)>,
) -> Result<(), CurvingError> {
    if moved(&lo, &hi, side) <= JUMP_MIN {
        return Ok(());
    }
    if hi.y - lo.y <= LOCATE_WIDTH {
        out.push((lo, hi));
        return Ok(());
    }
    let guess = if lo.y.abs() <= hi.y.abs() { lo.roll } else { hi.roll };
    let mid = solver.solve_from(0.5 * (lo.y + hi.y), guess)?;
    locate(solver, lo, mid.clone(), side, out)?;
    locate(solver, mid, hi, side, out)
}

/// The two-point state in a bracket `[lo.y, hi.y]` across which the primary
/// contact of `side` jumps from point A (primary at `lo`) to point B
/// (primary at `hi`): the shift `y*` at which both touch,
///
/// ```text
///   h(y) = g_B(y) − g_A(y) = 0,        h(lo) = g_B > 0,  h(hi) = −g_A < 0
/// ```
///
/// with `g_A`, `g_B` the vertical gaps of the two local gap minima (the
/// contact search lists both while they are within its two-point
/// tolerance), each followed from the bracket's end by its position on the
/// wheel. `h` is continuous in `y` (both minima move smoothly; only which
/// one is the smaller jumps), so regula falsi (Illinois) finds `y*` to
/// `|h| ≤ TWO_POINT_GAP`. At `y*` the rigid wheelset touches its rail at
/// both points with the same roll and height. Where that fails (a point
/// not listed at an end or an iterate, or `h` not reaching
/// `TWO_POINT_GAP`), the bracket is taken for a fold ([`fold`]).
fn two_point(solver: &ContactSolver, lo: &ContactRow, hi: &ContactRow, side: Side) -> Result<Cut, CurvingError> {
    let first = match continuous_two_point(solver, lo, hi, side) {
        Err(e @ CurvingError::TwoPointNotFound { .. }) => e,
        other => return other,
    };
    match fold(solver, lo, hi, side) {
        // report the nearer miss of the two
        Err(CurvingError::TwoPointNotFound { gap, .. }) if matches!(first, CurvingError::TwoPointNotFound { gap: g, .. } if g <= gap) => {
            Err(first)
        }
        other => other,
    }
}

/// [`two_point`] where `h` is continuous across the bracket (module docs).
fn continuous_two_point(
    solver: &ContactSolver,
    lo: &ContactRow,
    hi: &ContactRow,
    side: Side,
) -> Result<Cut, CurvingError> {
    let (a0, b0) = (lo.primary(side).clone(), hi.primary(side).clone());
    // h and the two points at a row
    let eval = |row: &ContactRow| -> Option<(f64, ContactPoint, ContactPoint)> {
        let (ia, a) = track(row, side, &a0)?;
        let (ib, b) = track(row, side, &b0)?;
        (ia != ib).then(|| (b.gap - a.gap, a.clone(), b.clone()))
    };
    let fail = |shift: f64, gap: f64| CurvingError::TwoPointNotFound { side, shift, gap };
    let (mut ya, mut yb) = (lo.y, hi.y);
    let (mut ha, _, _) = eval(lo).ok_or_else(|| fail(lo.y, f64::INFINITY))?;
    let (mut hb, _, _) = eval(hi).ok_or_else(|| fail(hi.y, f64::INFINITY))?;
    let roll_at = |y: f64| lo.roll + (hi.roll - lo.roll) * (y - lo.y) / (hi.y - lo.y);
    let mut best: Option<(f64, Cut)> = None;
    let mut kept = 0i8;
    for _ in 0..TWO_POINT_ITERATIONS {
        let mut y = (ya * hb - yb * ha) / (hb - ha);
        if !(y > ya && y < yb) {
            y = 0.5 * (ya + yb);
        }
        let row = solver.solve_from(y, roll_at(y))?;
        let Some((h, a, b)) = eval(&row) else {
            return Err(fail(y, f64::INFINITY));
        };
        if best.as_ref().is_none_or(|(g, _)| h.abs() < *g) {
            let cut = Cut {
                side,
                row: row.clone(),
                lower: a,
                upper: b,
                fold: None,
            };
            best = Some((h.abs(), cut));
        }
        if h.abs() <= TWO_POINT_GAP || yb - ya <= f64::EPSILON * yb.abs().max(1e-3) {
            break;
        }
        if h > 0.0 {
            ya = y;
            ha = h;
            if kept == 1 {
                hb *= 0.5;
            }
            kept = 1;
        } else {
            yb = y;
            hb = h;
            if kept == -1 {
                ha *= 0.5;
            }
            kept = -1;
        }
    }
    match best {
        Some((g, cut)) if g <= TWO_POINT_GAP => Ok(cut),
        Some((g, cut)) => Err(fail(cut.row.y, g)),
        None => Err(fail(lo.y, f64::INFINITY)),
    }
}

/// The two-point state at a fold of the rigid contact states in a bracket
/// `[lo.y, hi.y]` (module docs, "Folds"): the state of the bracket's end
/// nearer the centre (the inner state, reached by the table's march
/// outward) is continued by bisection, each search started from its roll,
/// until the bracket has collapsed to the resolution of `f64`; the inner
/// state there is the two-point state (the followed point and the nearest
/// other gap minimum, which must touch to the search's lift tolerance),
/// the outer one the state the wheelset snaps to, which starts the outer
/// branch. [`CurvingError::RigidFold`] when the inner state has no second
/// minimum.
fn fold(solver: &ContactSolver, lo: &ContactRow, hi: &ContactRow, side: Side) -> Result<Cut, CurvingError> {
    let inner_is_hi = hi.y.abs() < lo.y.abs();
    let (mut inner, mut outer) = if inner_is_hi {
        (hi.clone(), lo.clone())
    } else {
        (lo.clone(), hi.clone())
    };
    let a0 = inner.primary(side).clone();
    for _ in 0..TWO_POINT_ITERATIONS {
        let y = 0.5 * (inner.y + outer.y);
        if y == inner.y || y == outer.y {
            break;
        }
        let row = solver.solve_from(y, inner.roll)?;
        // the inner state continued: its roll changes by at most
        // |dφ/dy| · (bracket width), which halves with the bracket, while
        // the roll jumps by a fixed amount at the fold
        if (row.roll - inner.roll).abs() < (row.roll - outer.roll).abs() {
            inner = row;
        } else {
            outer = row;
        }
    }
    let fail = |gap: f64| CurvingError::TwoPointNotFound {
        side,
        shift: inner.y,
        gap,
    };
    // A (the inner branch's point, followed) and the nearest other minimum B
    let contacts = inner.contacts(side);
    let Some((ia, a)) = track(&inner, side, &a0) else {
        return Err(fail(f64::INFINITY));
    };
    let Some(b) = contacts
        .iter()
        .enumerate()
        .filter(|(i, _)| *i != ia)
        .map(|(_, p)| p)
        .min_by(|p, q| p.gap.total_cmp(&q.gap))
    else {
        return Err(CurvingError::RigidFold {
            side,
            shift: inner.y,
            roll_inner: inner.roll,
            roll_outer: outer.roll,
        });
    };
    let gap = (b.gap - a.gap).abs();
    if gap > solver.options().lift_tolerance {
        return Err(fail(gap));
    }
    let (a, b) = (a.clone(), b.clone());
    let (lower, upper) = if inner_is_hi { (b, a) } else { (a, b) };
    Ok(Cut {
        side,
        row: inner,
        lower,
        upper,
        fold: Some(Fold {
            outer,
            outer_is_below: inner_is_hi,
        }),
    })
}

/// Every jump located exactly ([`locate`], [`two_point`]): each pair of
/// neighbouring table rows that holds one of the table's jumps (found by
/// its `jump_screen`) is searched for all the jumps in it, on that wheel.
fn cuts(solver: &ContactSolver, table: &ContactTable) -> Result<Vec<Cut>, CurvingError> {
    let rows = &table.rows;
    let mut brackets: Vec<(usize, Side)> = Vec::new();
    for j in &table.jumps {
        let Some(k) = rows.windows(2).position(|w| w[0].y < j.shift && j.shift < w[1].y) else {
            continue;
        };
        if !brackets.contains(&(k, j.side)) {
            brackets.push((k, j.side));
        }
    }
    let mut out: Vec<Cut> = Vec::new();
    let mut missed: Vec<(f64, f64, Side, CurvingError)> = Vec::new();
    for (k, side) in brackets {
        let mut tiny = Vec::new();
        locate(solver, rows[k].clone(), rows[k + 1].clone(), side, &mut tiny)?;
        for (lo, hi) in &tiny {
            match two_point(solver, lo, hi, side) {
                Ok(cut) => out.push(cut),
                Err(e @ (CurvingError::TwoPointNotFound { .. } | CurvingError::RigidFold { .. })) => {
                    missed.push((lo.y, hi.y, side, e))
                }
                Err(e) => return Err(e),
            }
        }
    }
    // A wheel whose contact moves across the bracket of the other wheel's
    // fold only because the roll jumps there has no two-point state of its
    // own: the fold's cut is the branch boundary. Any other miss is an
    // error, reported first for the outer wheel (the one toward which the
    // wheelset shifts).
    missed.sort_by_key(|(lo, _, side, _)| side.sign() * lo <= 0.0);
    for (lo, hi, side, e) in missed {
        let induced = out.iter().any(|c| {
            c.side == side.other() && c.fold.is_some() && c.row.y >= lo - LOCATE_WIDTH && c.row.y <= hi + LOCATE_WIDTH
        });
        if !induced {
            return Err(e);
        }
    }
    out.sort_by(|a, b| a.row.y.total_cmp(&b.row.y));
    out.dedup_by(|a, b| a.side == b.side && (a.row.y - b.row.y).abs() <= LOCATE_WIDTH);
    Ok(out)
}

/// The values of `row` with `point` as the contact of wheel `side`.
fn values_with(row: &ContactRow, side: Side, point: &ContactPoint, materials: &MaterialPair) -> [f64; NV] {
    let mut v = row_values(row, materials);
    let at = match side {
        Side::Left => 2,
        Side::Right => 2 + NP,
    };
    v[at..at + NP].copy_from_slice(&point_values(point, materials));
    v
}

/// The largest deviation of `a` from `b` in the angles (roll, both δ)
/// \[rad\] and in the lengths (dz, and per wheel r, y_track, z_track,
/// y_wheel) \[m\].
fn deviation(a: &[f64; NV], b: &[f64; NV]) -> (f64, f64) {
    let mut angle = (a[0] - b[0]).abs();
    let mut length = (a[1] - b[1]).abs();
    for w in [2, 2 + NP] {
        angle = angle.max((a[w] - b[w]).abs());
        for j in 1..=4 {
            length = length.max((a[w + j] - b[w + j]).abs());
        }
    }
    (angle, length)
}

/// What the adaptive refinement did and measured (module docs).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Refinement {
    /// samples added to the table's rows and the jump samples
    pub added: usize,
    /// segment midpoints checked against a fresh search, over all passes
    pub checked: usize,
    /// the largest deviation at a midpoint of the final interpolant in
    /// roll and δ \[rad\]
    pub max_angle: f64,
    /// and in dz, r and the contact positions \[m\]
    pub max_length: f64,
    /// segments left narrower than [`MIN_SEGMENT`] still above the tolerances
    pub unresolved: usize,
}

/// Refines the samples of one branch (module docs, "Adaptive refinement"):
/// every segment's midpoint is solved by the contact search (roll guess from
/// the interpolant) and compared with the Hermite interpolant; a segment
/// that misses [`REFINE_ANGLE`] or [`REFINE_LENGTH`] gets the midpoint as a
/// new sample, and the segments whose end slopes that changes are checked
/// again, until every segment passes or is narrower than [`MIN_SEGMENT`].
fn refine(
    solver: &ContactSolver,
    materials: &MaterialPair,
    ys: &mut Vec<f64>,
    values: &mut Vec<[f64; NV]>,
    stats: &mut Refinement,
) -> Result<(), CurvingError> {
    if ys.len() < 2 {
        return Ok(());
    }
    let mut done = vec![false; ys.len() - 1];
    // the deviation found at each segment's midpoint when it passed
    let mut measured = vec![(0.0f64, 0.0f64, false); ys.len() - 1];
    loop {
        let branch = Branch::new(ys[0], ys[ys.len() - 1], ys.clone(), values.clone());
        let mut inserts: Vec<(usize, f64, [f64; NV])> = Vec::new();
        for i in 0..ys.len() - 1 {
            if done[i] {
                continue;
            }
            let ym = 0.5 * (ys[i] + ys[i + 1]);
            let guess = branch.eval(ym);
            let row = solver.solve_from(ym, guess[0])?;
            let fresh = row_values(&row, materials);
            stats.checked += 1;
            let (da, dl) = deviation(&guess, &fresh);
            let fails = da > REFINE_ANGLE || dl > REFINE_LENGTH;
            if fails && ys[i + 1] - ys[i] > MIN_SEGMENT {
                inserts.push((i, ym, fresh));
            } else {
                done[i] = true;
                measured[i] = (da, dl, fails);
            }
        }
        if inserts.is_empty() {
            break;
        }
        stats.added += inserts.len();
        let mut ny = Vec::with_capacity(ys.len() + inserts.len());
        let mut nv = Vec::with_capacity(ys.len() + inserts.len());
        let mut nd = Vec::with_capacity(ys.len() + inserts.len());
        let mut nm = Vec::with_capacity(ys.len() + inserts.len());
        let mut new_samples = Vec::with_capacity(inserts.len());
        let mut next = inserts.iter().peekable();
        for i in 0..ys.len() {
            ny.push(ys[i]);
            nv.push(values[i]);
            if i + 1 < ys.len() {
                nd.push(done[i]);
                nm.push(measured[i]);
            }
            if let Some(&&(k, y, v)) = next.peek() {
                if k == i {
                    next.next();
                    new_samples.push(ny.len());
                    ny.push(y);
                    nv.push(v);
                    // the two halves of segment i
                    nd.push(false);
                    nm.push((0.0, 0.0, false));
                }
            }
        }
        // a new sample m changes the slopes at m − 1, m, m + 1 (and at the
        // end samples, whose stencils are shifted inward): the segments
        // m − 2 … m + 1 are checked again
        for &m in &new_samples {
            for seg in m.saturating_sub(2)..(m + 2).min(nd.len()) {
                nd[seg] = false;
            }
        }
        *ys = ny;
        *values = nv;
        done = nd;
        measured = nm;
    }
    for (da, dl, fails) in measured {
        stats.max_angle = stats.max_angle.max(da);
        stats.max_length = stats.max_length.max(dl);
        stats.unresolved += usize::from(fails);
    }
    Ok(())
}

impl CurvingGeometry {
    /// Builds the branches from a contact table (module docs). `solver` is
    /// the one the table was computed with: it locates the jumps exactly
    /// (the two-point shifts) and refines the samples adaptively.
    pub fn new(solver: &ContactSolver, table: &ContactTable, materials: &MaterialPair) -> Result<Self, CurvingError> {
        let rows = &table.rows;
        if rows.len() < 2 {
            return Err(CurvingError::EmptyTable);
        }
        let (first, last) = (rows[0].y, rows[rows.len() - 1].y);
        let cuts: Vec<Cut> = cuts(solver, table)?
            .into_iter()
            .filter(|c| c.row.y > first && c.row.y < last)
            .collect();
        let mut branches = Vec::with_capacity(cuts.len() + 1);
        let mut refinement = Refinement::default();
        for k in 0..=cuts.len() {
            let lo = if k == 0 { first } else { cuts[k - 1].row.y };
            let hi = if k == cuts.len() { last } else { cuts[k].row.y };
            let mut ys = Vec::new();
            let mut values = Vec::new();
            if k > 0 {
                // the jump's two-point state with the point of the branch above
                ys.push(lo);
                values.push(cuts[k - 1].end_values(true, materials));
            }
            for r in rows {
                let inside_lo = if k == 0 { r.y >= lo } else { r.y > lo + SAMPLE_CLEARANCE };
                let inside_hi = if k == cuts.len() {
                    r.y <= hi
                } else {
                    r.y < hi - SAMPLE_CLEARANCE
                };
                if inside_lo && inside_hi {
                    ys.push(r.y);
                    values.push(row_values(r, materials));
                }
            }
            if k < cuts.len() {
                ys.push(hi);
                values.push(cuts[k].end_values(false, materials));
            }
            refine(solver, materials, &mut ys, &mut values, &mut refinement)?;
            branches.push(Branch::new(lo, hi, ys, values));
        }
        let jumps: Vec<TwoPoint> = cuts
            .iter()
            .map(|c| {
                let lower = PointGeometry::from_values(&point_values(&c.lower, materials));
                let upper = PointGeometry::from_values(&point_values(&c.upper, materials));
                TwoPoint {
                    shift: c.row.y,
                    side: c.side,
                    flange: lower.is_flange() != upper.is_flange(),
                    roll: c.row.roll,
                    dz: c.row.dz,
                    lower,
                    upper,
                    other: PointGeometry::from_values(&point_values(c.row.primary(c.side.other()), materials)),
                }
            })
            .collect();
        // x_f: the flange jump nearest the centre toward each side, where
        // there is one; otherwise the table's (a continuous onset)
        let flange_jump = |side: Side| {
            jumps
                .iter()
                .filter(|j| j.flange && j.side == side && side.sign() * j.shift > 0.0)
                .map(|j| j.shift.abs())
                .min_by(f64::total_cmp)
        };
        Ok(CurvingGeometry {
            branches,
            x_f_left: flange_jump(Side::Left).or(table.x_f_left),
            x_f_right: flange_jump(Side::Right).or(table.x_f_right),
            jumps,
            nominal_radius: solver.nominal_radius(),
            materials: *materials,
            refinement,
        })
    }

    /// What the adaptive refinement added and the largest deviation from
    /// the contact search it measured at the segment midpoints.
    pub fn refinement(&self) -> &Refinement {
        &self.refinement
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
