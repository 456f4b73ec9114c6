//! Independent recomputation of the five equilibrium residuals from the
//! reported contacts (docs/curving.md §4), written again here from the
//! free-body diagram, not through the solver's code.

use wheelrail_curving::{CurvingSolution, WheelsetLoad};

/// The residuals [lateral, vertical, yaw, roll, spin] of a solution:
/// the contact forces transformed to the track frame with the contact
/// plane tilted by ε = roll ± δ, summed with gravity and the centrifugal
/// force, and their moments about the wheelset's centre `(x, r0 + dz)`.
pub fn residuals(s: &CurvingSolution, load: &WheelsetLoad, r0: f64) -> [f64; 5] {
    let op = &s.operating;
    let m = load.axle_load / load.gravity;
    let s_c = match op.direction {
        wheelrail_curving::CurveDirection::Right => 1.0,
        wheelrail_curving::CurveDirection::Left => -1.0,
    };
    // body forces per unit mass along the track's y and z (small cant):
    // centrifugal V²/R outward, gravity g down and −g φ_SE outward along the cant
    let v2r = op.speed * op.speed / op.radius;
    let mut f = [0.0f64; 3]; // x, y, z on the wheelset
    let mut moment = [0.0f64; 3]; // about x, y, z
    f[1] += s_c * m * (v2r - load.gravity * op.superelevation);
    f[2] += -m * (load.gravity + v2r * op.superelevation);
    let centre = (s.x, r0 + s.dz);
    for c in &s.contacts {
        let sigma = match c.wheel {
            wheelrail_geometry::Side::Left => 1.0,
            wheelrail_geometry::Side::Right => -1.0,
        };
        let e = s.roll + sigma * c.delta;
        // unit vectors of the contact frame in the track frame
        let tx = [1.0, 0.0, 0.0];
        let ty = [0.0, e.cos(), e.sin()];
        let n = [0.0, -e.sin(), e.cos()];
        let force: Vec<f64> = (0..3).map(|i| c.fx * tx[i] + c.fy * ty[i] + c.n * n[i]).collect();
        let torque: Vec<f64> = (0..3).map(|i| c.mz_used * n[i]).collect();
        let p = [0.0, c.y_track - centre.0, c.z_track - centre.1];
        let cross = [
            p[1] * force[2] - p[2] * force[1],
            p[2] * force[0] - p[0] * force[2],
            p[0] * force[1] - p[1] * force[0],
        ];
        for i in 0..3 {
            f[i] += force[i];
            moment[i] += cross[i] + torque[i];
        }
    }
    // (the centrifugal force is the inertial force of the steady circular motion)
    [f[1], f[2], moment[2], moment[0], moment[1]]
}

/// Largest residual scaled by W (forces) and W·a (moments).
pub fn scaled_max(r: &[f64; 5], w: f64, a: f64) -> f64 {
    let s = [w, w, w * a, w * a, w * a];
    (0..5).fold(0.0f64, |m, i| m.max((r[i] / s[i]).abs()))
}
