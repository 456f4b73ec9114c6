//! Independent check of a curving solution (docs/curving.md §3–§4),
//! written again here from the free-body diagram and the contact search,
//! not through the solver's code:
//!
//! * the geometry of every contact is solved again by the contact search
//!   (`ContactSolver::solve_from`) at the solution's shift (1 µm inside the
//!   jump on either side for the two points of a two-point wheel) and
//!   compared with the reported δ, r, y, z and roll (the solver
//!   interpolates a table);
//! * the contact frames are built from that geometry (δ and roll of the
//!   search), not from the solver's ε;
//! * the creepages are derived from the searched geometry (eq 5.11 in
//!   the exact-roll form: η = −r ρ θ cos φ / cos δ);
//! * the Hertz semi-axes are solved again at the reported normal force
//!   from the searched curvatures (`a, b ∝ N^(1/3)` is then checked, not
//!   assumed);
//! * the creep forces are recomputed with the model from those;
//! * the five residuals use the searched geometry and the body forces
//!   exact in the cant.

use wheelrail_contact::creep::{CreepInput, CreepModel, EllipticPatch};
use wheelrail_contact::hertz::{HertzGeometry, HertzSolution};
use wheelrail_core::MaterialPair;
use wheelrail_curving::geometry::JUMP_OFFSET;
use wheelrail_curving::{CurveDirection, CurvingSolution, Regime, SpinMomentSource, WheelsetLoad};
use wheelrail_geometry::{ContactPoint, ContactSolver, Side};

/// Tolerances of the comparison with the contact search.
#[derive(Clone, Copy, Debug)]
pub struct Tolerances {
    /// δ and roll \[rad\]
    pub angle: f64,
    /// r, y, z \[m\]
    pub length: f64,
    /// creepages [-] (φ in 1/m times 1 m)
    pub creepage: f64,
    /// a, b relative [-]
    pub semi_axis: f64,
    /// residuals scaled by W and W·a [-]
    pub residual: f64,
}

/// What [`verify`] measured (worst values).
#[derive(Clone, Copy, Debug, Default)]
pub struct Measured {
    pub angle: f64,
    pub length: f64,
    pub creepage: f64,
    pub semi_axis: f64,
    pub residual: f64,
}

fn sigma(side: Side) -> f64 {
    match side {
        Side::Left => 1.0,
        Side::Right => -1.0,
    }
}

/// Checks `s` against the contact search `solver` and the creep `model`;
/// panics with the numbers when a tolerance is exceeded; returns the worst
/// deviations.
pub fn verify(
    s: &CurvingSolution,
    solver: &ContactSolver,
    model: &dyn CreepModel,
    materials: &MaterialPair,
    load: &WheelsetLoad,
    friction: f64,
    tol: &Tolerances,
) -> Measured {
    let op = &s.operating;
    let r0 = solver.nominal_radius();
    let s_c = match op.direction {
        CurveDirection::Right => 1.0,
        CurveDirection::Left => -1.0,
    };
    let rho = 1.0 / r0 + s.spin_change / op.speed;
    let mut got = Measured::default();
    // the contact search at the solution's shift, and on either side of a jump
    let row_at = |y: f64| solver.solve_from(y, s.roll).unwrap();
    let centre_row = row_at(s.x);
    let (jump_side, below, above) = match s.regime {
        Regime::TwoPointTread { shift } | Regime::Flange { shift } => {
            let side = [Side::Left, Side::Right]
                .into_iter()
                .find(|&w| s.contacts.iter().filter(|c| c.wheel == w).count() == 2)
                .unwrap();
            (
                Some(side),
                Some(row_at(shift - JUMP_OFFSET)),
                Some(row_at(shift + JUMP_OFFSET)),
            )
        }
        _ => (None, None, None),
    };
    // the roll and axle height at a jump: the mean of both sides
    let (roll, dz) = match (&below, &above) {
        (Some(b), Some(a)) => (0.5 * (b.roll + a.roll), 0.5 * (b.dz + a.dz)),
        _ => (centre_row.roll, centre_row.dz),
    };
    got.angle = got.angle.max((roll - s.roll).abs());
    got.length = got.length.max((dz - s.dz).abs());
    let m = load.axle_load / load.gravity;
    let v2r = op.speed * op.speed / op.radius;
    let (sse, cse) = op.superelevation.sin_cos();
    // body forces in the canted track frame: centrifugal V²/R outward along
    // the horizontal, gravity g down
    let mut f = [
        0.0f64,
        s_c * m * (v2r * cse - load.gravity * sse),
        -m * (load.gravity * cse + v2r * sse),
    ];
    let mut moment = [0.0f64; 3];
    let centre = [0.0, s.x, r0 + dz];
    for side in [Side::Left, Side::Right] {
        let mine: Vec<_> = s.contacts.iter().filter(|c| c.wheel == side).collect();
        // the searched point of each reported contact
        let points: Vec<ContactPoint> = if Some(side) == jump_side {
            let (b, a) = (below.as_ref().unwrap(), above.as_ref().unwrap());
            let (pb, pa) = (b.primary(side).clone(), a.primary(side).clone());
            // inner point first: below the jump for a jump at a positive shift
            if s.x >= 0.0 {
                vec![pb, pa]
            } else {
                vec![pa, pb]
            }
        } else if jump_side.is_some() {
            // the other wheel at a jump: the mean of the search on both
            // sides (its point moves smoothly; the mean is the value at
            // the jump shift to O(1 µm²))
            let (pb, pa) = (
                below.as_ref().unwrap().primary(side),
                above.as_ref().unwrap().primary(side),
            );
            let mean = |u: f64, v: f64| 0.5 * (u + v);
            let mut p = pb.clone();
            p.delta = mean(pb.delta, pa.delta);
            p.r = mean(pb.r, pa.r);
            p.y_track = mean(pb.y_track, pa.y_track);
            p.z_track = mean(pb.z_track, pa.z_track);
            p.k_wheel = mean(pb.k_wheel, pa.k_wheel);
            p.k_rail = mean(pb.k_rail, pa.k_rail);
            p.k_wheel_rolling = mean(pb.k_wheel_rolling, pa.k_wheel_rolling);
            vec![p]
        } else {
            vec![centre_row.primary(side).clone()]
        };
        assert_eq!(points.len(), mine.len(), "contacts on the {side} wheel");
        for (c, p) in mine.iter().zip(&points) {
            let sg = sigma(side);
            got.angle = got.angle.max((c.delta - p.delta).abs());
            for d in [c.r - p.r, c.y_track - p.y_track, c.z_track - p.z_track] {
                got.length = got.length.max(d.abs());
            }
            // contact frame from the searched geometry
            let e = roll + sg * p.delta;
            let tx = [1.0, 0.0, 0.0];
            let ty = [0.0, e.cos(), e.sin()];
            let n = [0.0, -e.sin(), e.cos()];
            // creepages from the searched geometry
            let xi = 1.0 + s_c * p.y_track / op.radius - p.r * rho;
            let eta = -p.r * rho * s.yaw * roll.cos() / p.delta.cos();
            let phi = -sg * rho * p.delta.sin() - s_c * e.cos() / op.radius;
            for d in [c.creepage.xi - xi, c.creepage.eta - eta, (c.creepage.phi - phi) * 1.0] {
                got.creepage = got.creepage.max(d.abs());
            }
            assert!(c.n >= -1e-9 * load.axle_load, "N {} on the {side} wheel", c.n);
            if c.n > 0.0 && c.mz_source != SpinMomentSource::Unloaded {
                // Hertz at the reported load from the searched curvatures
                let h = HertzSolution::solve(
                    &HertzGeometry::new(0.5 * p.k_wheel_rolling, 0.5 * (p.k_wheel + p.k_rail)),
                    c.n,
                    materials,
                )
                .unwrap();
                got.semi_axis = got.semi_axis.max((c.a / h.a - 1.0).abs()).max((c.b / h.b - 1.0).abs());
                // the model's forces at the reported creepages on that patch
                let patch = EllipticPatch::new(
                    h.a,
                    h.b,
                    c.n,
                    materials.combined_shear_modulus(),
                    materials.combined_poisson_ratio(),
                )
                .unwrap();
                let fm = model.forces(&CreepInput::ellipse(patch, friction, c.creepage)).unwrap();
                let scale = friction * c.n;
                assert!(
                    (fm.fx - c.fx).abs() < 2e-3 * scale && (fm.fy - c.fy).abs() < 2e-3 * scale,
                    "creep forces: model ({}, {}) vs reported ({}, {}) N",
                    fm.fx,
                    fm.fy,
                    c.fx,
                    c.fy
                );
                assert_eq!(fm.mz.is_some(), c.mz_source == SpinMomentSource::Model);
            }
            let force: Vec<f64> = (0..3).map(|i| c.fx * tx[i] + c.fy * ty[i] + c.n * n[i]).collect();
            let torque: Vec<f64> = (0..3).map(|i| c.mz_used * n[i]).collect();
            let arm = [0.0, p.y_track - centre[1], p.z_track - centre[2]];
            let cross = [
                arm[1] * force[2] - arm[2] * force[1],
                arm[2] * force[0] - arm[0] * force[2],
                arm[0] * force[1] - arm[1] * force[0],
            ];
            for i in 0..3 {
                f[i] += force[i];
                moment[i] += cross[i] + torque[i];
            }
        }
    }
    let r = [f[1], f[2], moment[2], moment[0], moment[1]];
    let w = load.axle_load;
    let a = 0.75;
    let scales = [w, w, w * a, w * a, w * a];
    got.residual = (0..5).fold(0.0f64, |mx, i| mx.max((r[i] / scales[i]).abs()));
    let ok = got.angle < tol.angle
        && got.length < tol.length
        && got.creepage < tol.creepage
        && got.semi_axis < tol.semi_axis
        && got.residual < tol.residual;
    assert!(
        ok,
        "R {} V {} {:?}: measured {got:?} vs tolerances {tol:?}; residuals {r:?}",
        op.radius, op.speed, s.regime
    );
    got
}
