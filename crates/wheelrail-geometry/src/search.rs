//! Contact search for one lateral shift: the roll angle, the vertical
//! position and every contact point of a rigid wheelset on rigid rails in
//! the vertical plane (the thesis' WHRAIL, Moas 1987 §2.1, after Cooperrider
//! et al. 1975).
//!
//! # Kinematics
//!
//! Work on each side in its outward coordinate `u = σ y` (`σ = +1` left,
//! `−1` right), so that both sides are the same problem. A wheelset shifted
//! by `y`, rolled by `φ` (right-hand about `+x`, positive lifts the left
//! wheel) and with its axle centre at height `z_c` puts the wheel point
//! `(u_w, z_w)` of side `σ` (see [`crate::wheelset`]) at
//!
//! ```text
//!   U    = y_σ + u_w cos φ_σ − z_w sin φ_σ          y_σ = σ y,  φ_σ = σ φ
//!   Z    = z_c + Z_rel,   Z_rel = u_w sin φ_σ + z_w cos φ_σ
//! ```
//!
//! and its tangent angle (in the `(u, z)` plane) at `θ_w + φ_σ`.
//!
//! # Lift and roll
//!
//! With `R(u)` the rail's upper envelope ([`crate::track`]), the wheel of
//! side `σ` just touches its rail when
//!
//! ```text
//!   z_c = L_σ(φ) = max over the wheel of ( R(U) − Z_rel )       (its "lift")
//! ```
//!
//! and both wheels touch when `f(φ) = L_left(φ) − L_right(φ) = 0`. The
//! vertical gap of any wheel point is `g = z_c + Z_rel − R(U) ≥ 0`; its
//! local minima along the wheel are the candidate contacts.
//!
//! # Algorithm
//!
//! 1. *Scan* (per side, `O(n)`): for every wheel sample compute `R(U) − Z_rel`
//!    from the precomputed envelope; keep its local maxima (gap minima),
//!    merging maxima separated by dips shallower than 1e-8 m (interpolation
//!    ripple).
//! 2. *Refine* each candidate on the exact (Hermite-interpolated) curves:
//!    Newton on the wheel and rail arc lengths `(t_w, t_r)` for
//!
//!    ```text
//!      U_w(t_w) − u_r(t_r) = 0,      θ_w(t_w) + φ_σ − θ_r(t_r) = 0
//!    ```
//!
//!    (same lateral position, parallel tangents: a stationary point of the
//!    vertical gap). Its Jacobian has determinant `cos θ (k_w + k_r)`; where
//!    Newton fails (conformal or edge contact) the sample minimum is refined
//!    by a parabola instead.
//! 3. *Roll*: Newton on `f(φ)`, with the derivative from the envelope theorem
//!    at each side's primary contact (rail tangent angle `θ`):
//!
//!    ```text
//!      dL_σ/dφ_σ = −tan θ · Z_rel − (U − y_σ),      f'(φ) = dL_left/dφ_l + dL_right/dφ_r
//!    ```
//!
//!    safeguarded by bisection once `f` changes sign. Then scan again at the
//!    new roll; stop when the fresh candidates give `|f| ≤ lift_tolerance`.
//! 4. *Fallback* when that fails (several rigid states near a fold and a
//!    poor guess): `f(φ)` by full scans on a 1 mrad grid over
//!    `[−max_roll, max_roll]`, every root bracketed and solved, and one kept:
//!    the lowest `dz` for [`ContactSolver::solve`], the nearest to the guess
//!    for [`ContactSolver::solve_from`] ([`RollSource`], [`RootRule`]).
//!
//! # Definitions of the results
//!
//! * `dz = z_c − r0`: height of the axle centre above the plane through the
//!   two rail tops, minus the nominal radius (0 if the wheels rested at their
//!   tape circles on the rail tops).
//! * every local minimum of the gap with `g ≤ two_point_tolerance` is a
//!   contact; the primary one has `g = 0` (to `lift_tolerance`).
//! * `delta`: tangent angle of the wheel profile at the contact, in the wheel
//!   (axle) frame (`docs/conventions.md`); `flange` when `delta > flange_angle`.

use crate::error::{GeometryError, Misfit};
use crate::fit::{flange_thickness, Fit};
use crate::numeric::golden_min;
use crate::side::Side;
use crate::track::{PlacedRail, Track};
use crate::wheelset::{PlacedWheel, Wheelset, BLOCK};
use serde::Serialize;
use std::f64::consts::PI;

/// Options of the contact search.
#[derive(Clone, Debug, PartialEq)]
pub struct SearchOptions {
    /// A local minimum of the vertical gap no larger than this counts as a
    /// contact \[m\] (default 10 µm; see `docs/geometry.md`).
    pub two_point_tolerance: f64,
    /// A contact with `delta` above this is a flange contact \[rad\] (45°).
    pub flange_angle: f64,
    /// Arc-length step of the wheel samples scanned at each roll \[m\]
    /// (100 µm; rounded to a multiple of `curve_step`).
    pub wheel_step: f64,
    /// Arc-length step of the samples that the exact refinement interpolates
    /// (Hermite), wheel and rail \[m\] (25 µm: position error below 1e-11 m).
    pub curve_step: f64,
    /// Node spacing of the rail's upper-envelope grid \[m\] (10 µm).
    pub rail_grid_step: f64,
    /// Largest roll angle searched \[rad\] (0.1).
    pub max_roll: f64,
    /// Convergence: left and right lifts agree to this \[m\] (1e-11).
    pub lift_tolerance: f64,
    /// Convergence when the sign-change bracket of the lift mismatch has
    /// collapsed to [`ROLL_BRACKET`] in roll: the lifts agree to this \[m\]
    /// (1e-9: sub-nanometre, far below any elastic approach). A mismatch
    /// that stays above `lift_tolerance` across a bracket that narrow is a
    /// step of the sampled `f(φ)`, not a root still to be found.
    pub bracketed_lift_tolerance: f64,
    /// Most Newton/bisection iterations on the roll angle (100).
    pub max_iterations: usize,
    /// Yaw angle of the wheelset about `+z` \[rad\]: room for later issues;
    /// must be 0 (only the vertical-plane problem is implemented).
    pub yaw: f64,
}

impl Default for SearchOptions {
    fn default() -> Self {
        SearchOptions {
            two_point_tolerance: 1e-5,
            flange_angle: 45f64.to_radians(),
            wheel_step: 100e-6,
            curve_step: 25e-6,
            rail_grid_step: 10e-6,
            max_roll: 0.1,
            lift_tolerance: 1e-11,
            bracketed_lift_tolerance: 1e-9,
            max_iterations: 100,
            yaw: 0.0,
        }
    }
}

/// One contact point (or near-contact within the two-point tolerance).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ContactPoint {
    /// Lateral position on the wheel profile: `s` in the wheel's profile
    /// frame \[m\] (0 at the tape circle, positive toward the field side).
    pub y_wheel: f64,
    /// Height of the contact point in the wheel's profile frame \[m\].
    pub z_wheel: f64,
    /// Lateral position on the rail profile: `s'` in the canted rail profile
    /// frame \[m\] (the file frame rotated by `rail_inclination`).
    pub y_rail: f64,
    /// Height of the contact point in the canted rail profile frame \[m\].
    pub z_rail: f64,
    /// Lateral position of the rail contact point in the track frame \[m\]
    /// (`y` positive to the left).
    pub y_track: f64,
    /// Height of the rail contact point in the track frame \[m\] (0 = rail top).
    pub z_track: f64,
    /// Contact angle \[rad\]: slope angle of the common tangent in the wheel's
    /// profile frame, positive rising toward the field side.
    pub delta: f64,
    /// Rolling radius \[m\]: distance of the wheel contact point from the axle.
    pub r: f64,
    /// Lateral curvature of the wheel at the contact [1/m], positive convex.
    pub k_wheel: f64,
    /// Lateral curvature of the rail at the contact [1/m], positive convex.
    pub k_rail: f64,
    /// Curvature of the wheel in the rolling direction `cos(delta) / r` [1/m].
    pub k_wheel_rolling: f64,
    /// Vertical gap \[m\]: 0 for the primary contact, up to the tolerance for
    /// the others.
    pub gap: f64,
    /// `delta > flange_angle`.
    pub flange: bool,
}

/// The contact state of the wheelset at one lateral shift.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ContactRow {
    /// Lateral shift of the wheelset \[m\], positive to the left.
    pub y: f64,
    /// Roll angle \[rad\], positive lifts the left wheel.
    pub roll: f64,
    /// Axle-centre height above the rail-top plane minus `r0` \[m\].
    pub dz: f64,
    /// Rolling-radius difference `r_left − r_right` of the primary contacts \[m\].
    pub delta_r: f64,
    /// `delta_r / (2 y)` (`None` at `y = 0`) [-].
    pub conicity: Option<f64>,
    /// Contacts of the left wheel, primary (smallest gap) first.
    pub left: Vec<ContactPoint>,
    /// Contacts of the right wheel, primary first.
    pub right: Vec<ContactPoint>,
    /// Gap at the next-nearest local minimum on the left wheel \[m\], `None` if
    /// there is none.
    pub next_gap_left: Option<f64>,
    /// Same for the right wheel \[m\].
    pub next_gap_right: Option<f64>,
    /// More than one contact on the left wheel.
    pub two_point_left: bool,
    /// More than one contact on the right wheel.
    pub two_point_right: bool,
    /// How the roll was found: the local iteration from the guess, or the
    /// fallback scan of `f(φ)` with the number of roots it found and the
    /// rule that chose this one (`docs/geometry.md`, "Two rigid solutions").
    pub roll_source: RollSource,
}

/// How the roll angle of a [`ContactRow`] was found.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum RollSource {
    /// The local Newton/bisection from the roll guess converged (the fast
    /// path). Other roots of `f(φ)`, if any, were not searched for.
    Local,
    /// The local iteration failed; the scan of `f(φ)` over
    /// `[−max_roll, max_roll]` found `roots` roots (rigid states touching
    /// both rails) and `rule` chose this one.
    Scan {
        /// Roots of `f(φ)` found by the scan (≥ 1).
        roots: usize,
        /// The rule that chose among them.
        rule: RootRule,
    },
}

/// Which root of `f(φ)` the fallback scan keeps when there are several.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum RootRule {
    /// The lowest axle height `dz` (a cold [`ContactSolver::solve`]: the
    /// state of lowest potential energy among those touching both rails).
    LowestDz,
    /// The roll nearest the guess ([`ContactSolver::solve_from`]: the branch
    /// continued from a neighbouring state); ties by the lower `dz`.
    NearestGuess,
}

impl ContactRow {
    /// Contacts of one wheel, primary first.
    pub fn contacts(&self, side: Side) -> &[ContactPoint] {
        match side {
            Side::Left => &self.left,
            Side::Right => &self.right,
        }
    }

    /// The primary (gap 0) contact of one wheel.
    pub fn primary(&self, side: Side) -> &ContactPoint {
        &self.contacts(side)[0]
    }

    /// Whether one wheel has a flange contact (within the tolerance).
    pub fn has_flange_contact(&self, side: Side) -> bool {
        self.contacts(side).iter().any(|c| c.flange)
    }

    /// The number of other roots of `f(φ)` found by the fallback scan
    /// (`Some(0)`: the scan found this one only; `None`: the local iteration
    /// converged and no other root was searched for).
    pub fn other_roots(&self) -> Option<usize> {
        match self.roll_source {
            RollSource::Local => None,
            RollSource::Scan { roots, .. } => Some(roots.saturating_sub(1)),
        }
    }
}

/// Where the solver placed the bodies of one side (`docs/geometry.md`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Placement {
    /// Outward distance from the track centre of the wheel profile's `s = 0`
    /// in the wheelset frame \[m\]: `u_w = s + wheel_u_offset`.
    pub wheel_u_offset: f64,
    /// Height `z(0)` of the wheel profile at the tape circle \[m\].
    pub wheel_z_tape: f64,
    /// Outward distance of the canted rail profile's `s' = 0` from the track
    /// centre \[m\]: `u_r = s' + rail_u_offset`.
    pub rail_u_offset: f64,
    /// `s'` of the rail's gauge point \[m\] (canted profile frame).
    pub rail_s_gauge: f64,
    /// `s'` of the rail top \[m\].
    pub rail_s_top: f64,
    /// `z'` of the rail top \[m\]; track height is `z' − rail_z_top`.
    pub rail_z_top: f64,
}

/// The precomputed wheelset/track pair: everything that does not depend on
/// the lateral shift.
#[derive(Clone, Debug)]
pub struct ContactSolver {
    wheels: [PlacedWheel; 2],
    rails: [PlacedRail; 2],
    options: SearchOptions,
    fit: Fit,
}

/// Pose of one side's wheel in its outward frame.
#[derive(Clone, Copy, Debug)]
struct Pose {
    y: f64,
    phi: f64,
    c: f64,
    sn: f64,
}

impl Pose {
    fn new(side: Side, y: f64, roll: f64) -> Pose {
        let phi = side.sign() * roll;
        let (sn, c) = phi.sin_cos();
        Pose {
            y: side.sign() * y,
            phi,
            c,
            sn,
        }
    }
}

/// A candidate contact refined on the curves.
#[derive(Clone, Copy, Debug)]
struct Refined {
    t_w: f64,
    t_r: f64,
    /// `R(U) − Z_rel` \[m\]: the lift this point alone would need.
    d: f64,
    u: f64,
    z_rel: f64,
    /// Rail tangent angle at the point (outward frame) \[rad\].
    theta_r: f64,
    /// True when Newton converged to a gap minimum.
    exact: bool,
}

impl Refined {
    /// `dL/dφ_σ` by the envelope theorem.
    fn dlift(&self, pose: &Pose) -> f64 {
        -self.theta_r.tan() * self.z_rel - (self.u - pose.y)
    }
}

/// Candidates whose lift is within this of the largest \[m\] are followed
/// while the roll is iterated.
const ROLL_MARGIN: f64 = 1e-3;

/// Width in roll \[rad\] below which a sign-change bracket of `f(φ)` counts as
/// collapsed: across it a smooth `f` (slope ≈ 1 m/rad, the wheel's lever
/// arm) changes by ~1e-14 m, a thousand times less than `lift_tolerance`.
pub const ROLL_BRACKET: f64 = 1e-14;

/// Newton's result in [`ContactSolver::refine_from`] is compared with its
/// starting point when it moved farther than this along the wheel \[m\].
const NEWTON_DRIFT_CHECK: f64 = 1e-6;

/// Centred, a wheel contact closer than this to an end of the wheel profile
/// \[m\] (in `s`) is on the wheel's edge, not on its tread
/// ([`Misfit::EdgeContactCentred`]); a rail contact closer than this to an
/// end point of the rail profile (distance in the profile plane) is not on
/// the rail head ([`Misfit::RailEdgeContactCentred`]).
const EDGE_MARGIN: f64 = 1e-3;

/// Most scan → roll-iteration passes per shift.
const MAX_PASSES: usize = 64;

/// Spacing of the fallback scan of `f(φ)` over `[−max_roll, max_roll]`
/// \[rad\] (rounded down so that `max_roll` is a whole number of steps).
/// At 1 mrad two roots closer than a step can hide in one cell; local
/// minima of `|f|` on the grid are therefore refined (see `solve_scan`).
pub const FALLBACK_ROLL_STEP: f64 = 1e-3;

/// The fallback refines a grid minimum of `|f|` without a sign change when
/// `|f|` there is below this slope times the grid step [m/rad]: the lever
/// arm of a wheel (≈ 0.75 m) on both sides, with margin. Above it the dip
/// cannot reach zero within a cell unless `f` is steeper than that.
const FALLBACK_DIP_SLOPE: f64 = 3.0;

/// Most function evaluations (scans) of the bracketed root solve of the
/// fallback.
const FALLBACK_ITERATIONS: usize = 200;

fn wrap(a: f64) -> f64 {
    a - 2.0 * PI * ((a + PI) / (2.0 * PI)).floor()
}

impl ContactSolver {
    /// Places and samples the wheels and rails.
    pub fn new(wheelset: &Wheelset, track: &Track, options: SearchOptions) -> Result<ContactSolver, GeometryError> {
        wheelset.validate()?;
        track.validate()?;
        for (field, v) in [
            ("options.two_point_tolerance", options.two_point_tolerance),
            ("options.wheel_step", options.wheel_step),
            ("options.curve_step", options.curve_step),
            ("options.rail_grid_step", options.rail_grid_step),
            ("options.max_roll", options.max_roll),
            ("options.lift_tolerance", options.lift_tolerance),
            ("options.bracketed_lift_tolerance", options.bracketed_lift_tolerance),
        ] {
            crate::wheelset::positive(field, v)?;
        }
        if options.yaw != 0.0 {
            return Err(GeometryError::YawNotSupported { yaw: options.yaw });
        }
        // Identical profiles on both sides are sampled once.
        let left_wheel = PlacedWheel::new(wheelset, Side::Left, options.curve_step, options.wheel_step)?;
        let right_wheel = if same_points(&wheelset.left, &wheelset.right) {
            left_wheel.clone()
        } else {
            PlacedWheel::new(wheelset, Side::Right, options.curve_step, options.wheel_step)?
        };
        let depth = track.gauge_height;
        let thickness = |w: &PlacedWheel| flange_thickness(&w.curve, w.z_tape, wheelset.flange_back_s, depth);
        let (tl, tr) = (thickness(&left_wheel), thickness(&right_wheel));
        let face = tl.zip(tr).map(|(a, b)| wheelset.flange_back_distance + a + b);
        let fit = Fit {
            depth,
            gauge: track.gauge,
            flange_back_distance: wheelset.flange_back_distance,
            flange_thickness_left: tl,
            flange_thickness_right: tr,
            flange_face_distance: face,
            clearance: face.map(|f| track.gauge - f),
        };
        let misfit = |problem| GeometryError::DoesNotFit {
            problem,
            clearance: fit.clearance,
            gauge: track.gauge,
            flange_back_distance: wheelset.flange_back_distance,
            flange_face_distance: fit.flange_face_distance,
            depth,
        };
        let left_rail = PlacedRail::new(track, Side::Left, options.curve_step, options.rail_grid_step, &misfit)?;
        let right_rail = if same_points(&track.left, &track.right) {
            left_rail.clone()
        } else {
            PlacedRail::new(track, Side::Right, options.curve_step, options.rail_grid_step, &misfit)?
        };
        let solver = ContactSolver {
            wheels: [left_wheel, right_wheel],
            rails: [left_rail, right_rail],
            options,
            fit,
        };
        if fit.clearance.is_some_and(|c| c <= 0.0) {
            return Err(misfit(Misfit::NoClearance));
        }
        // Centred, both wheels must rest on their treads.
        let row = solver
            .solve(0.0)
            .map_err(|e| misfit(Misfit::CentredSearchFailed(Box::new(e))))?;
        for side in Side::BOTH {
            let p = row.primary(side);
            if p.flange {
                return Err(misfit(Misfit::FlangeContactCentred {
                    side,
                    delta: p.delta,
                    y_wheel: p.y_wheel,
                }));
            }
            let (s_min, s_max) = wheelset.profile(side).s_range();
            if p.y_wheel < s_min + EDGE_MARGIN || p.y_wheel > s_max - EDGE_MARGIN {
                return Err(misfit(Misfit::EdgeContactCentred {
                    side,
                    y_wheel: p.y_wheel,
                    s_min,
                    s_max,
                }));
            }
            // ... and on their rails' heads, not on a cut end of a rail profile.
            let end_distance = solver.rail(side).end_distance(p.y_rail, p.z_rail);
            if end_distance < EDGE_MARGIN {
                return Err(misfit(Misfit::RailEdgeContactCentred {
                    side,
                    y_rail: p.y_rail,
                    z_rail: p.z_rail,
                    end_distance,
                }));
            }
        }
        Ok(solver)
    }

    /// How the wheelset fits the track: flange thicknesses and the flangeway
    /// clearance ([`crate::fit`]).
    pub fn fit(&self) -> &Fit {
        &self.fit
    }

    /// The options the solver was built with.
    pub fn options(&self) -> &SearchOptions {
        &self.options
    }

    /// Where the bodies of one side were placed.
    pub fn placement(&self, side: Side) -> Placement {
        let (w, r) = (self.wheel(side), self.rail(side));
        Placement {
            wheel_u_offset: w.u_offset,
            wheel_z_tape: w.z_tape,
            rail_u_offset: r.u_offset,
            rail_s_gauge: r.s_gauge,
            rail_s_top: r.s_top,
            rail_z_top: r.z_top,
        }
    }

    /// Nominal rolling radius `r0` \[m\].
    pub fn nominal_radius(&self) -> f64 {
        self.wheels[0].r0
    }

    /// Scratch vector for one scan (allocated per call; small).
    fn buffer(&self, n: usize) -> Vec<f64> {
        vec![0.0; n]
    }

    /// The placed wheel of one side (also read by [`crate::gap`]).
    pub(crate) fn wheel(&self, side: Side) -> &PlacedWheel {
        &self.wheels[side as usize]
    }

    /// The placed rail of one side (also read by [`crate::gap`]).
    pub(crate) fn rail(&self, side: Side) -> &PlacedRail {
        &self.rails[side as usize]
    }

    /// The contact state at lateral shift `y` \[m\] without history (a cold
    /// solve): the roll search starts from 0; if it fails, the fallback scan
    /// of `f(φ)` over `[−max_roll, max_roll]` ([`RollSource::Scan`]) picks,
    /// of several roots, the one with the lowest `dz`
    /// ([`RootRule::LowestDz`]).
    pub fn solve(&self, y: f64) -> Result<ContactRow, GeometryError> {
        self.solve_with(y, 0.0, RootRule::LowestDz)
    }

    /// The contact state at lateral shift `y` \[m\], starting the roll search
    /// from `roll_guess` \[rad\] (e.g. the neighbouring shift's roll); if it
    /// fails, the fallback scan of `f(φ)` picks, of several roots, the one
    /// nearest `roll_guess` ([`RootRule::NearestGuess`]).
    pub fn solve_from(&self, y: f64, roll_guess: f64) -> Result<ContactRow, GeometryError> {
        self.solve_with(y, roll_guess, RootRule::NearestGuess)
    }

    /// The local iteration from `roll_guess` (the fast path), then, if it
    /// fails, the fallback scan choosing by `rule`.
    fn solve_with(&self, y: f64, roll_guess: f64, rule: RootRule) -> Result<ContactRow, GeometryError> {
        if !y.is_finite() {
            return Err(GeometryError::InvalidInput {
                field: "shift",
                value: y,
                reason: "must be finite",
            });
        }
        let guess = if roll_guess.is_finite() { roll_guess } else { 0.0 };
        match self.solve_local(y, guess) {
            Ok(row) => Ok(row),
            Err(local) => self.solve_scan(y, guess, rule).map_err(|_| local),
        }
    }

    /// Scan → roll iteration → re-scan from `roll_guess` (steps 1–4 of the
    /// algorithm): finds the root of `f(φ)` reached from the guess, or fails.
    fn solve_local(&self, y: f64, roll_guess: f64) -> Result<ContactRow, GeometryError> {
        let opts = &self.options;
        let mut roll = roll_guess;
        let mut cands: [Vec<Refined>; 2] = [Vec::new(), Vec::new()];
        let mut prev: [Vec<Refined>; 2] = [Vec::new(), Vec::new()];
        let mut total_iterations = 0;
        let mut residual = f64::INFINITY;
        // Sign-change bracket of the mismatch from the full scans only, and
        // the best full-scan state inside the looser bound.
        let (mut pos, mut neg): (Option<f64>, Option<f64>) = (None, None);
        let mut best: Option<(f64, ContactRow)> = None;
        for _pass in 0..MAX_PASSES {
            for side in Side::BOTH {
                let pose = Pose::new(side, y, roll);
                let k = side as usize;
                std::mem::swap(&mut prev[k], &mut cands[k]);
                self.scan(side, &pose, &prev[k], &mut cands[k]);
                if cands[k].is_empty() {
                    return Err(GeometryError::NoContact { shift: y, side });
                }
            }
            let (f, _) = self.mismatch(y, roll, &cands);
            residual = f;
            if f.abs() <= opts.lift_tolerance {
                return Ok(self.row(y, roll, &cands));
            }
            if f > 0.0 {
                pos = Some(roll);
            } else {
                neg = Some(roll);
            }
            if f.abs() <= opts.bracketed_lift_tolerance && best.as_ref().is_none_or(|b| f.abs() < b.0) {
                best = Some((f.abs(), self.row(y, roll, &cands)));
            }
            if let (Some(a), Some(b)) = (pos, neg) {
                if (a - b).abs() <= ROLL_BRACKET {
                    if let Some((_, row)) = best {
                        return Ok(row);
                    }
                    break;
                }
            }
            if total_iterations >= opts.max_iterations {
                break;
            }
            let next = self.solve_roll(y, roll, &mut cands, &mut total_iterations)?;
            // The roll iteration works on this scan's candidates; if it comes
            // back to a roll the full scans have already bracketed against,
            // halve the full-scan bracket instead (so it always shrinks).
            roll = match (pos, neg) {
                (Some(a), Some(b)) if !(next > a.min(b) && next < a.max(b)) || next == roll => 0.5 * (a + b),
                _ => next,
            };
        }
        Err(GeometryError::NotConverged {
            shift: y,
            iterations: total_iterations,
            residual,
            roll,
        })
    }

    /// Fresh scans of both wheels at `roll`, starting from the candidates in
    /// `cands` of a nearby roll (moved to `prev`); `f = L_left − L_right`,
    /// `None` if a wheel has no sample above its rail.
    fn scan_mismatch(
        &self,
        y: f64,
        roll: f64,
        cands: &mut [Vec<Refined>; 2],
        prev: &mut [Vec<Refined>; 2],
        keep_previous: bool,
    ) -> Option<f64> {
        for side in Side::BOTH {
            let k = side as usize;
            std::mem::swap(&mut prev[k], &mut cands[k]);
            if !keep_previous {
                prev[k].clear();
            }
            self.scan(side, &Pose::new(side, y, roll), &prev[k], &mut cands[k]);
            if cands[k].is_empty() {
                return None;
            }
        }
        Some(primary(&cands[0]).d - primary(&cands[1]).d)
    }

    /// The fallback when the local iteration fails (`docs/geometry.md`,
    /// "Two rigid solutions"): `f(φ)` from full scans on a grid of
    /// [`FALLBACK_ROLL_STEP`] over `[−max_roll, max_roll]`, every sign change
    /// (and every grid minimum of `|f|` that dips through zero between its
    /// neighbours) solved in its bracket, and one root chosen by `rule`.
    fn solve_scan(&self, y: f64, guess: f64, rule: RootRule) -> Result<ContactRow, GeometryError> {
        let roots = self.roots_scan(y);
        let count = roots.len();
        let key = |r: &ContactRow| match rule {
            RootRule::LowestDz => (r.dz, (r.roll - guess).abs()),
            RootRule::NearestGuess => ((r.roll - guess).abs(), r.dz),
        };
        let mut chosen = roots
            .into_iter()
            .min_by(|p, q| {
                let (a, b) = (key(p), key(q));
                a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1))
            })
            .ok_or(GeometryError::NotConverged {
                shift: y,
                iterations: 0,
                residual: f64::NAN,
                roll: guess,
            })?;
        chosen.roll_source = RollSource::Scan { roots: count, rule };
        Ok(chosen)
    }

    /// Every rigid state at shift `y` \[m\] (both wheels touching their rails)
    /// that the fallback scan of `f(φ)` over `[−max_roll, max_roll]` finds
    /// (`docs/geometry.md`, "Two rigid solutions"), ascending in roll, each
    /// with `roll_source` [`RollSource::Local`]. Empty if `y` is not finite
    /// or no root was found. Costs about 400 scans (≈ 10 ms in release).
    pub fn rigid_states(&self, y: f64) -> Vec<ContactRow> {
        if !y.is_finite() {
            return Vec::new();
        }
        let mut roots = self.roots_scan(y);
        roots.sort_by(|a, b| a.roll.total_cmp(&b.roll));
        roots
    }

    /// The roots of the fallback scan (see [`Self::solve_scan`]).
    fn roots_scan(&self, y: f64) -> Vec<ContactRow> {
        let opts = &self.options;
        let n = ((opts.max_roll / FALLBACK_ROLL_STEP).floor() as i64).max(1);
        let h = opts.max_roll / n as f64;
        // Grid symmetric about 0 (k·h and −k·h exactly), so that mirrored
        // shifts see mirrored values.
        let grid = |k: i64| (k - n) as f64 * h;
        let mut cands: [Vec<Refined>; 2] = [Vec::new(), Vec::new()];
        let mut prev: [Vec<Refined>; 2] = [Vec::new(), Vec::new()];
        let mut f: Vec<f64> = Vec::with_capacity(2 * n as usize + 1);
        for k in 0..=2 * n {
            let v = self.scan_mismatch(y, grid(k), &mut cands, &mut prev, false);
            f.push(v.unwrap_or(f64::NAN));
        }
        // Brackets (a, f(a), b, f(b)) with f(a)·f(b) < 0, ascending.
        let mut brackets: Vec<(f64, f64, f64, f64)> = Vec::new();
        let mut exact: Vec<f64> = Vec::new();
        let opposite = |a: f64, b: f64| (a > 0.0 && b < 0.0) || (a < 0.0 && b > 0.0);
        for k in 0..f.len() {
            if f[k].abs() <= opts.lift_tolerance {
                exact.push(grid(k as i64));
                continue;
            }
            if k + 1 < f.len() && f[k + 1].abs() > opts.lift_tolerance && opposite(f[k], f[k + 1]) {
                brackets.push((grid(k as i64), f[k], grid(k as i64 + 1), f[k + 1]));
                continue;
            }
            // A grid minimum of |f| with the same sign on both sides: two
            // roots may lie within the cells around it (near a fold).
            if k >= 1 && k + 1 < f.len() {
                let (a, b, c) = (f[k - 1], f[k], f[k + 1]);
                let same = !opposite(a, b) && !opposite(b, c);
                if same && b.abs() < a.abs() && b.abs() <= c.abs() && b.abs() < FALLBACK_DIP_SLOPE * h {
                    let s = b.signum();
                    let (lo, hi) = (grid(k as i64 - 1), grid(k as i64 + 1));
                    let mut eval = |t: f64| {
                        self.scan_mismatch(y, t, &mut cands, &mut prev, false)
                            .map_or(f64::INFINITY, |v| s * v)
                    };
                    let t = golden_min(&mut eval, lo, hi, 1e-7);
                    let ft = s * eval(t);
                    if ft.abs() <= opts.lift_tolerance {
                        exact.push(t);
                    } else if opposite(ft, b) {
                        brackets.push((lo, a, t, ft));
                        brackets.push((t, ft, hi, c));
                    }
                }
            }
        }
        let mut roots: Vec<ContactRow> = Vec::new();
        for t in exact {
            if self.scan_mismatch(y, t, &mut cands, &mut prev, false).is_some() {
                roots.push(self.row(y, t, &cands));
            }
        }
        for (a, fa, b, fb) in brackets {
            // None: the bracket collapsed on a step of the scanned f (a
            // basin the scan misses on one side), not on a root to 1e-9 m.
            if let Some(row) = self.solve_bracket(y, (a, fa), (b, fb), &mut cands, &mut prev) {
                roots.push(row);
            }
        }
        roots
    }

    /// The root of `f(φ)` inside a sign-change bracket, by regula falsi with
    /// the Illinois modification on full scans (each started from the
    /// previous one's candidates), to `|f| ≤ lift_tolerance` or, once the
    /// bracket has collapsed to [`ROLL_BRACKET`], `|f| ≤
    /// bracketed_lift_tolerance` (the stopping rules of the local solve).
    fn solve_bracket(
        &self,
        y: f64,
        (mut a, mut fa): (f64, f64),
        (mut b, mut fb): (f64, f64),
        cands: &mut [Vec<Refined>; 2],
        prev: &mut [Vec<Refined>; 2],
    ) -> Option<ContactRow> {
        let opts = &self.options;
        let mut best: Option<(f64, ContactRow)> = None;
        // Which end was kept last (Illinois: halve its value when kept twice).
        let mut kept = 0i8;
        let mut first = true;
        for _ in 0..FALLBACK_ITERATIONS {
            let (lo, hi) = (a.min(b), a.max(b));
            if hi - lo <= ROLL_BRACKET {
                return best.map(|(_, r)| r);
            }
            let mut x = (a * fb - b * fa) / (fb - fa);
            if !(x > lo && x < hi) {
                x = 0.5 * (a + b);
            }
            let fx = self.scan_mismatch(y, x, cands, prev, !first)?;
            first = false;
            if fx.abs() <= opts.lift_tolerance {
                return Some(self.row(y, x, cands));
            }
            if fx.abs() <= opts.bracketed_lift_tolerance && best.as_ref().is_none_or(|p| fx.abs() < p.0) {
                best = Some((fx.abs(), self.row(y, x, cands)));
            }
            if (fx > 0.0) == (fb > 0.0) {
                b = x;
                fb = fx;
                if kept == -1 {
                    fa *= 0.5;
                }
                kept = -1;
            } else {
                a = x;
                fa = fx;
                if kept == 1 {
                    fb *= 0.5;
                }
                kept = 1;
            }
        }
        best.map(|(_, r)| r)
    }

    /// `f = L_left − L_right` and `f'` for the given candidates (refined in place
    /// at this roll).
    fn mismatch(&self, y: f64, roll: f64, cands: &[Vec<Refined>; 2]) -> (f64, f64) {
        let mut lift = [0.0; 2];
        let mut dlift = [0.0; 2];
        for side in Side::BOTH {
            let pose = Pose::new(side, y, roll);
            let best = primary(&cands[side as usize]);
            lift[side as usize] = best.d;
            dlift[side as usize] = best.dlift(&pose);
        }
        (lift[0] - lift[1], dlift[0] + dlift[1])
    }

    /// Newton with bisection safeguard on `f(φ)` with a fixed candidate set.
    fn solve_roll(
        &self,
        y: f64,
        roll0: f64,
        cands: &mut [Vec<Refined>; 2],
        total: &mut usize,
    ) -> Result<f64, GeometryError> {
        let opts = &self.options;
        let mut roll = roll0;
        let mut pos: Option<f64> = None; // roll with f > 0
        let mut neg: Option<f64> = None; // roll with f < 0
        let mut f = f64::INFINITY;
        for _ in 0..opts.max_iterations {
            *total += 1;
            for side in Side::BOTH {
                let pose = Pose::new(side, y, roll);
                let list = &mut cands[side as usize];
                // Only candidates that may become the primary matter here;
                // the final scan re-checks all of them.
                let top = primary(list).d;
                for c in list.iter_mut() {
                    if c.d >= top - ROLL_MARGIN {
                        *c = self.refine_from(side, &pose, c.t_w, c.t_r);
                    } else {
                        c.d = f64::NEG_INFINITY;
                    }
                }
            }
            let (fv, df) = self.mismatch(y, roll, cands);
            f = fv;
            if f.abs() <= opts.lift_tolerance {
                return Ok(roll);
            }
            if f > 0.0 {
                pos = Some(roll);
            } else {
                neg = Some(roll);
            }
            let mut next = if df != 0.0 && df.is_finite() {
                roll - f / df
            } else {
                f64::NAN
            };
            let max_step = 0.02;
            if next.is_finite() && (next - roll).abs() > max_step {
                next = roll + max_step * (next - roll).signum();
            }
            match (pos, neg) {
                (Some(a), Some(b)) => {
                    let (lo, hi) = (a.min(b), a.max(b));
                    if !(next > lo && next < hi) {
                        next = 0.5 * (lo + hi);
                    }
                    if hi - lo < 1e-15 {
                        return Ok(0.5 * (lo + hi));
                    }
                }
                _ => {
                    if !next.is_finite() || (df >= 0.0) {
                        // Not monotone here: step toward lifting the wheel
                        // that needs more lift (positive roll lifts the left).
                        next = roll + 1e-3 * f.signum();
                    }
                }
            }
            if next.abs() > opts.max_roll {
                break;
            }
            roll = next;
        }
        Err(GeometryError::NotConverged {
            shift: y,
            iterations: *total,
            residual: f,
            roll,
        })
    }

    /// Scans the wheel samples of one side and fills `out` with the refined
    /// candidate contacts. `prev` are the candidates of the previous pass
    /// (refined at a nearby roll): each is re-refined at this pose and
    /// replaces the scan's candidate of its basin when it needs more lift.
    ///
    /// Every candidate is a real point of the wheel, so its `d` is a lower
    /// bound of the local maximum of `d` in its basin: of several attempts
    /// the highest is kept. This makes the lifts seen by the roll iteration
    /// and by the next scan agree (without it, near-conformal contacts made
    /// the two alternate between two points 3–8e-11 m apart in lift).
    fn scan(&self, side: Side, pose: &Pose, previous: &[Refined], out: &mut Vec<Refined>) {
        let wheel = self.wheel(side);
        let env = &self.rail(side).envelope;
        out.clear();
        const RIPPLE: f64 = 1e-8;
        // Local maxima of d = R(U) − Z_rel along the samples.
        let n = wheel.u.len();
        let mut prev = f64::NEG_INFINITY;
        let mut prev2 = f64::NEG_INFINITY;
        // Kept maxima (index, d) and the lowest d since the last kept maximum.
        let mut kept: Vec<(usize, f64)> = Vec::new();
        let mut dip = f64::INFINITY;
        // Blocks of samples that cannot be above the rail are skipped.
        let (lo, hi) = (env.u0, env.u1);
        let d = &mut self.buffer(n);
        for (b, block) in wheel.blocks.iter().enumerate() {
            let range = b * BLOCK..((b + 1) * BLOCK).min(n);
            let (uc0, uc1) = (block.u_min * pose.c, block.u_max * pose.c);
            let (zs0, zs1) = if pose.sn >= 0.0 {
                (-block.zw_max * pose.sn, -block.zw_min * pose.sn)
            } else {
                (-block.zw_min * pose.sn, -block.zw_max * pose.sn)
            };
            if pose.y + uc1 + zs1 < lo || pose.y + uc0 + zs0 > hi {
                d[range].fill(f64::NEG_INFINITY);
                continue;
            }
            for i in range {
                let (u, zw) = (wheel.u[i], wheel.zw[i]);
                let uu = pose.y + u * pose.c - zw * pose.sn;
                let z_rel = u * pose.sn + zw * pose.c;
                d[i] = env.height(uu) - z_rel;
            }
        }
        for (i, di) in d.iter().copied().chain([f64::NEG_INFINITY]).enumerate() {
            // Is sample i-1 a local maximum?
            if i >= 1 && prev > f64::NEG_INFINITY && prev >= prev2 && prev > di {
                let j = i - 1;
                match kept.last_mut() {
                    // Same basin: the dip since the kept maximum is ripple.
                    Some(last) if dip >= last.1.min(prev) - RIPPLE => {
                        if prev > last.1 {
                            *last = (j, prev);
                            dip = f64::INFINITY;
                        }
                    }
                    _ => {
                        kept.push((j, prev));
                        dip = f64::INFINITY;
                    }
                }
            }
            if di < dip {
                dip = di;
            }
            if di == f64::NEG_INFINITY {
                dip = f64::NEG_INFINITY;
            }
            prev2 = prev;
            prev = di;
        }
        for (j, _) in kept {
            let t_w = wheel.t_scan(j);
            let u = pose.y + wheel.u[j] * pose.c - wheel.zw[j] * pose.sn;
            let t_r = env.t_hint(u);
            let mut r = self.refine_from(side, pose, t_w, t_r);
            if !r.exact {
                // Near-conformal contact (k_wheel + k_rail ≈ 0, a wavy gap)
                // or an edge: Newton from the sample may have landed on a
                // neighbouring stationary point that is a gap *maximum* or a
                // lower minimum. Maximise the exact vertical `d` between the
                // neighbouring samples, start Newton again from there, and
                // keep the best.
                let p = self.refine_golden(side, pose, j);
                let q = self.refine_from(side, pose, p.t_w, p.t_r);
                for c in [p, q] {
                    if better(&c, &r) {
                        r = c;
                    }
                }
            }
            if !out
                .iter()
                .any(|o| (o.t_w - r.t_w).abs() < 1e-7 && (o.t_r - r.t_r).abs() < 1e-7)
            {
                out.push(r);
            }
        }
        let basin = 1.5 * wheel.scan_h();
        for o in previous.iter().filter(|o| o.d > f64::NEG_INFINITY) {
            let Some(n) = out
                .iter_mut()
                .filter(|n| (n.t_w - o.t_w).abs() <= basin)
                .min_by(|a, b| (a.t_w - o.t_w).abs().total_cmp(&(b.t_w - o.t_w).abs()))
            else {
                continue;
            };
            let c = self.refine_from(side, pose, o.t_w, o.t_r);
            if better(&c, n) {
                *n = c;
            }
        }
        // Two candidates may have converged to the same point.
        let mut k = 1;
        while k < out.len() {
            if out[..k]
                .iter()
                .any(|o| (o.t_w - out[k].t_w).abs() < 1e-7 && (o.t_r - out[k].t_r).abs() < 1e-7)
            {
                out.remove(k);
            } else {
                k += 1;
            }
        }
    }

    /// Wheel point of side at arc length `t` in the outward frame:
    /// `(U, Z_rel, θ_w + φ, κ_w)`.
    fn wheel_point(&self, side: Side, pose: &Pose, t: f64) -> (f64, f64, f64, f64) {
        let w = self.wheel(side);
        let p = w.curve.eval(t);
        let u = p.s + w.u_offset;
        let zw = p.z - w.z_tape - w.r0;
        (
            pose.y + u * pose.c - zw * pose.sn,
            u * pose.sn + zw * pose.c,
            p.angle + pose.phi,
            p.curvature,
        )
    }

    /// Newton on `(t_w, t_r)` from a starting guess; falls back to the
    /// vertical gap at `t_w` when it does not converge to a minimum.
    fn refine_from(&self, side: Side, pose: &Pose, t_w0: f64, t_r0: f64) -> Refined {
        let rail = self.rail(side);
        let wheel = self.wheel(side);
        let (lw, lr) = (wheel.curve.length, rail.curve.length);
        let (mut tw, mut tr) = (t_w0, t_r0);
        let max_drift = 2e-3;
        let mut exact = false;
        for _ in 0..30 {
            let (uw, _, th_w, k_w) = self.wheel_point(side, pose, tw);
            let pr = rail.curve.eval(tr);
            let ur = pr.s + rail.u_offset;
            let f1 = uw - ur;
            let f2 = wrap(th_w - pr.angle);
            let (j11, j12, j21, j22) = (th_w.cos(), -pr.angle.cos(), k_w, -pr.curvature);
            let det = j11 * j22 - j12 * j21;
            if det == 0.0 || !det.is_finite() {
                break;
            }
            let mut dtw = (-f1 * j22 + f2 * j12) / det;
            let mut dtr = (-f2 * j11 + f1 * j21) / det;
            let lim = 0.5e-3;
            let big = dtw.abs().max(dtr.abs());
            if big > lim {
                dtw *= lim / big;
                dtr *= lim / big;
            }
            tw += dtw;
            tr += dtr;
            if tw < 0.0 || tw > lw || tr < 0.0 || tr > lr {
                break;
            }
            if (tw - t_w0).abs() > max_drift || (tr - t_r0).abs() > max_drift {
                break;
            }
            if dtw.abs() < 1e-13 && dtr.abs() < 1e-13 {
                // A minimum of the gap needs k_w + k_r > 0, i.e. κ_w − κ_r > 0.
                exact = k_w - pr.curvature > 0.0;
                break;
            }
        }
        let start = || self.vertical_at(side, pose, t_w0);
        if exact {
            let (u, z_rel, _, _) = self.wheel_point(side, pose, tw);
            let pr = rail.curve.eval(tr);
            let found = Refined {
                t_w: tw,
                t_r: tr,
                d: pr.z - rail.z_top - z_rel,
                u,
                z_rel,
                theta_r: pr.angle,
                exact: true,
            };
            // Far from the start, Newton may have crossed a ridge of a wavy
            // (near-conformal) gap into a lower minimum: then the start
            // itself needs more lift and the minimum found is not its own.
            if (tw - t_w0).abs() <= NEWTON_DRIFT_CHECK {
                return found;
            }
            let s = start();
            return if s.d > found.d { s } else { found };
        }
        start()
    }

    /// The vertical gap of the wheel point at `t_w` to the rail directly
    /// below it (not a stationary point: `exact = false`). The rail point is
    /// searched near the envelope's point at that lateral position (a
    /// `t_r` from another roll could lie on another part of the rail).
    fn vertical_at(&self, side: Side, pose: &Pose, t_w: f64) -> Refined {
        let rail = self.rail(side);
        let (u, z_rel, _, _) = self.wheel_point(side, pose, t_w);
        let t_r_hint = rail.envelope.t_hint(u);
        let mut tr = t_r_hint;
        let (lo, hi) = (
            (t_r_hint - 3.0 * rail.curve.h).max(0.0),
            (t_r_hint + 3.0 * rail.curve.h).min(rail.curve.length),
        );
        for _ in 0..20 {
            let p = rail.curve.eval(tr);
            let c = p.angle.cos();
            if c.abs() < 1e-6 {
                break;
            }
            let step = (u - (p.s + rail.u_offset)) / c;
            tr = (tr + step).clamp(lo, hi);
            if step.abs() < 1e-14 {
                break;
            }
        }
        let p = rail.curve.eval(tr);
        Refined {
            t_w,
            t_r: tr,
            d: p.z - rail.z_top - z_rel,
            u,
            z_rel,
            theta_r: p.angle,
            exact: false,
        }
    }

    /// The largest exact vertical `d` (smallest vertical gap) of the wheel
    /// between scan samples `j − 1` and `j + 1`, by golden-section search
    /// (to 1e-9 m in arc length: a lift error of order κ·1e-18 m).
    fn refine_golden(&self, side: Side, pose: &Pose, j: usize) -> Refined {
        let wheel = self.wheel(side);
        let at = |t: f64| self.vertical_at(side, pose, t);
        let t_j = wheel.t_scan(j);
        let a = if j == 0 { t_j } else { wheel.t_scan(j - 1) };
        let b = if j + 1 >= wheel.u.len() {
            t_j
        } else {
            wheel.t_scan(j + 1)
        };
        let t = golden_min(
            |t| {
                let d = at(t).d;
                if d.is_finite() {
                    -d
                } else {
                    f64::INFINITY
                }
            },
            a,
            b,
            1e-9,
        );
        let (g, s) = (at(t), at(t_j));
        if g.d >= s.d {
            g
        } else {
            s
        }
    }

    /// Assembles the result row from converged candidates.
    fn row(&self, y: f64, roll: f64, cands: &[Vec<Refined>; 2]) -> ContactRow {
        let z_c = primary(&cands[0]).d.max(primary(&cands[1]).d);
        let mut lists: [Vec<ContactPoint>; 2] = [Vec::new(), Vec::new()];
        let mut next: [Option<f64>; 2] = [None, None];
        for side in Side::BOTH {
            let pose = Pose::new(side, y, roll);
            let wheel = self.wheel(side);
            let rail = self.rail(side);
            let mut points: Vec<ContactPoint> = cands[side as usize]
                .iter()
                .map(|c| {
                    let pw = wheel.curve.eval(c.t_w);
                    let pr = rail.curve.eval(c.t_r);
                    let delta = if c.exact {
                        wrap(pr.angle - pose.phi)
                    } else {
                        wrap(pw.angle)
                    };
                    let r = wheel.radius(pw.z);
                    ContactPoint {
                        y_wheel: pw.s,
                        z_wheel: pw.z,
                        y_rail: pr.s,
                        z_rail: pr.z,
                        y_track: side.sign() * c.u,
                        z_track: pr.z - rail.z_top,
                        delta,
                        r,
                        k_wheel: pw.curvature,
                        k_rail: -pr.curvature,
                        k_wheel_rolling: delta.cos() / r,
                        gap: z_c - c.d,
                        flange: delta > self.options.flange_angle,
                    }
                })
                .collect();
            points.sort_by(|a, b| a.gap.total_cmp(&b.gap));
            next[side as usize] = points.get(1).map(|p| p.gap);
            points.retain(|p| p.gap <= self.options.two_point_tolerance);
            lists[side as usize] = points;
        }
        let [left, right] = lists;
        let delta_r = left[0].r - right[0].r;
        ContactRow {
            y,
            roll,
            dz: z_c - self.nominal_radius(),
            delta_r,
            conicity: if y != 0.0 { Some(delta_r / (2.0 * y)) } else { None },
            two_point_left: left.len() > 1,
            two_point_right: right.len() > 1,
            left,
            right,
            next_gap_left: next[0],
            next_gap_right: next[1],
            roll_source: RollSource::Local,
        }
    }
}

/// Whether two profiles were built from the same points (then their curves
/// are identical: same points, same smoothing spline).
fn same_points(a: &wheelrail_profile::Profile, b: &wheelrail_profile::Profile) -> bool {
    let (p, q) = (a.points(), b.points());
    p.s == q.s && p.z == q.z && a.length() == b.length()
}

/// Whether candidate `a` should replace `b` of the same basin: it needs more
/// lift (or the same, and is an exact gap minimum where `b` is not).
fn better(a: &Refined, b: &Refined) -> bool {
    a.d > b.d || (a.exact && !b.exact && a.d >= b.d - 1e-13)
}

fn primary(c: &[Refined]) -> &Refined {
    c.iter()
        .max_by(|a, b| a.d.total_cmp(&b.d))
        .expect("candidates are not empty")
}
