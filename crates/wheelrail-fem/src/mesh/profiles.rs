//! The wheel and rail of a real wheelset on its track (profiles via
//! `wheelrail-profile`, placed by `wheelrail-geometry`): the wheel a true
//! surface of revolution of its profile about the placed axle, the rail an
//! extrusion of its canted head profile, both in the contact frame of one
//! [`GapSurface`] (the reference plane the exact solver's gap lives on).
//!
//! # The same surfaces as the solver's gap
//!
//! The geometry crate's gap at x = 0 is `h0(s) = n_w(s) − n_r(s)`: the
//! heights above the reference plane (through the rail contact point O,
//! inclined by `θ_p = δ + σ φ` in the side's outward frame) where the line
//! normal to the plane at `s` crosses the placed wheel and rail curves
//! (`wheelrail_geometry::gap`, docs/geometry.md). Here the same placement
//! is repeated from public data — the profiles, [`ContactSolver::placement`],
//! the row's shift, roll and dz, the surface's origin and angle — and the
//! same crossings are found by Newton on the profiles' arc length:
//!
//! ```text
//!   wheel point  U = σy + u_w cos φσ − z_w sin φσ,   Z = z_c + u_w sin φσ + z_w cos φσ
//!                u_w = s_p + wheel_u_offset,  z_w = z_p − z_tape − r0,  z_c = dz + r0
//!   rail point   u = s' + rail_u_offset,  z = z' − z_top   ((s', z') canted by the inclination)
//!   plane        s = (P − O)·(cos θ_p, sin θ_p),   n = (P − O)·(−sin θ_p, cos θ_p)
//! ```
//!
//! The wheel's cross-section rise is `g_w(y) = n_w(σ y)`, the rail's drop
//! `g_r(y) = −n_r(σ y)` (patch y = σ s, docs/conventions.md), and the axle,
//! along `(cos δ, −sin δ)` in (s, n), is inclined to the plane by
//! `α = −σ δ` in (y, z), at the distance `r_ref` from O
//! ([`super::body::wheel_of_inclined_revolution`]). The solver's curves
//! are the profiles' Hermite samples (1e-12 m from `Profile::eval`,
//! docs/geometry.md), so the FE surfaces and the solver's gap agree to
//! that order at x = 0; along x the FE wheel is the exact surface of
//! revolution where the solver takes `h0 + k x²/2`.

use super::analytic::BodyPair;
use super::body::{rail_extrusion, wheel_of_inclined_revolution};
use super::options::{MeshError, MeshOptions, SemiAxes};
use wheelrail_contact::exact::Grid;
use wheelrail_geometry::{ContactRow, ContactSolver, GapSurface, Side, Track, Wheelset};
use wheelrail_profile::Profile;

/// One contact of a real wheelset: the bodies, the solved contact row and
/// the gap surface whose reference plane is the contact frame.
#[derive(Clone, Copy, Debug)]
pub struct ProfileContact<'a> {
    /// the wheelset the solver was built from
    pub wheelset: &'a Wheelset,
    /// the track the solver was built from
    pub track: &'a Track,
    /// the contact solver (for the placement of the profiles)
    pub solver: &'a ContactSolver,
    /// the solved row (shift, roll, dz)
    pub row: &'a ContactRow,
    /// the wheel
    pub side: Side,
    /// the gap surface of the region to mesh (its plane is the contact frame)
    pub surface: &'a GapSurface,
}

/// A curve placed in the side's outward frame: (u, z, tangent angle).
type Placed<'a> = Box<dyn Fn(f64) -> (f64, f64, f64) + 'a>;

/// The reference plane: origin O and inclination θ_p in the outward frame.
struct Plane {
    o: (f64, f64),
    es: (f64, f64),
    en: (f64, f64),
    theta: f64,
}

impl Plane {
    fn coords(&self, u: f64, z: f64) -> (f64, f64) {
        let (du, dz) = (u - self.o.0, z - self.o.1);
        (du * self.es.0 + dz * self.es.1, du * self.en.0 + dz * self.en.1)
    }
}

/// Height n above the plane where the curve crosses the normal line at
/// plane coordinate `target`, by Newton on arc length from `t0` (steps up
/// to 1 mm); NaN where the curve ends or folds (tangent within 3° of the
/// plane normal), which the mesh generators report as a surface error.
fn crossing(curve: &Placed, length: f64, plane: &Plane, t0: f64, target: f64) -> f64 {
    let mut t = t0;
    for _ in 0..200 {
        let (u, z, angle) = curve(t);
        let (s, n) = plane.coords(u, z);
        if (target - s).abs() < 1e-13 {
            return n;
        }
        let slope = (angle - plane.theta).cos();
        if slope < 0.05 {
            return f64::NAN;
        }
        t += ((target - s) / slope).clamp(-1e-3, 1e-3);
        if !(0.0..=length).contains(&t) {
            return f64::NAN;
        }
    }
    f64::NAN
}

/// The arc length of the profile sample nearest the plane's origin.
fn nearest(curve: &Placed, length: f64, plane: &Plane) -> f64 {
    let n = (length / 1e-4).ceil() as usize;
    (0..=n)
        .map(|i| (i as f64 * length / n as f64).min(length))
        .min_by(|&a, &b| {
            let d = |t: f64| {
                let (u, z, _) = curve(t);
                (u - plane.o.0).hypot(z - plane.o.1)
            };
            d(a).total_cmp(&d(b))
        })
        .unwrap_or(0.0)
}

impl ProfileContact<'_> {
    /// Meshes the wheel and the rail of this contact on `grid` (patch
    /// coordinates of the surface's plane).
    ///
    /// # Errors
    /// As [`wheel_of_inclined_revolution`] and [`rail_extrusion`]; a
    /// profile that ends or folds inside the block is
    /// [`MeshError::Surface`].
    pub fn mesh(&self, grid: &Grid, semi: SemiAxes, options: &MeshOptions) -> Result<BodyPair, MeshError> {
        let sigma = self.side.sign();
        let place = self.solver.placement(self.side);
        let r0 = self.solver.nominal_radius();
        let (y_s, phi, z_c) = (sigma * self.row.y, sigma * self.row.roll, self.row.dz + r0);
        let delta = self.surface.angle;
        let theta = delta + phi;
        let plane = Plane {
            o: (sigma * self.surface.origin_track.0, self.surface.origin_track.1),
            es: (theta.cos(), theta.sin()),
            en: (-theta.sin(), theta.cos()),
            theta,
        };
        let wheel_profile: &Profile = self.wheelset.profile(self.side);
        let (sp, cp) = phi.sin_cos();
        let wheel: Placed = Box::new(move |t| {
            let p = wheel_profile.eval(t);
            let (uw, zw) = (p.s + place.wheel_u_offset, p.z - place.wheel_z_tape - r0);
            (y_s + uw * cp - zw * sp, z_c + uw * sp + zw * cp, p.angle + phi)
        });
        let rail_profile: &Profile = self.track.profile(self.side);
        let (sb, cb) = self.track.rail_inclination.sin_cos();
        let rail: Placed = Box::new(move |t| {
            let p = rail_profile.eval(t);
            let (s, z) = (p.s * cb - p.z * sb, p.s * sb + p.z * cb);
            (
                s + place.rail_u_offset,
                z - place.rail_z_top,
                p.angle + self.track.rail_inclination,
            )
        });
        let (lw, lr) = (wheel_profile.length(), rail_profile.length());
        let (tw0, tr0) = (nearest(&wheel, lw, &plane), nearest(&rail, lr, &plane));
        // the axle: its centre in plane coordinates, its distance from O
        let (s_c, n_c) = plane.coords(y_s, z_c);
        let r_ref = s_c * delta.sin() + n_c * delta.cos();
        let rise = |y: f64| crossing(&wheel, lw, &plane, tw0, sigma * y);
        let drop = |y: f64| -crossing(&rail, lr, &plane, tr0, sigma * y);
        let wheel_mesh = wheel_of_inclined_revolution(grid, semi, options, r_ref, -sigma * delta, rise)?;
        let rail_mesh = rail_extrusion(grid, semi, options, drop)?;
        Ok(BodyPair {
            wheel: wheel_mesh,
            rail: rail_mesh,
        })
    }
}
