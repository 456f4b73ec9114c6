//! Independent check of a curving solution (docs/curving.md §3–§4),
//! written again here from the free-body diagram and the contact search,
//! not through the solver's code:
//!
//! * the geometry of every contact is solved again by the contact search
//!   (`ContactSolver::solve_from`) at the solution's shift and compared
//!   with the reported δ, r, y, z and roll (the solver interpolates a
//!   table); on a two-point wheel the two contacts of the search with the
//!   smallest gaps must both touch (gap ≤ [`TOUCHING`]) at that shift;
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
use wheelrail_curving::{CurveDirection, CurvingSolution, Regime, SpinMomentSource, WheelsetLoad};
use wheelrail_geometry::{ContactPoint, ContactSolver, Side};

/// Both points of a two-point contact touch: the search lists each with a
/// vertical gap of at most this \[m\] (1 nm: 1e-4 of the ≈ 10–100 µm
/// elastic approach of a loaded contact, so neither point could carry a
/// different share of the load for it; the search's own lift tolerance is
/// 1e-11 m).
pub const TOUCHING: f64 = 1e-9;

/// Tolerances of the comparison with the contact search.
#[derive(Clone, Copy, Debug)]
pub struct Tolerances {
    /// δ and roll \[rad\]
    pub angle: f64,
    /// r, y, z (track frame) and y on the wheel \[m\]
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
    // the contact search at the solution's shift
    let row_at = |y: f64| solver.solve_from(y, s.roll).unwrap();
    let centre_row = row_at(s.x);
    // a two-point wheel: the two contacts of the search with the smallest
    // gaps, both touching, inner first (the inner one is the search's
    // primary 10 nm toward the centre)
    let two_point: Option<(Side, Vec<ContactPoint>)> = match s.regime {
        Regime::TwoPointTread { shift } | Regime::Flange { shift } => {
            let side = [Side::Left, Side::Right]
                .into_iter()
                .find(|&w| s.contacts.iter().filter(|c| c.wheel == w).count() == 2)
                .unwrap();
            let list = centre_row.contacts(side);
            assert!(
                list.len() >= 2,
                "the search lists {} contact(s) at the jump",
                list.len()
            );
            for p in &list[..2] {
                assert!(
                    p.gap <= TOUCHING,
                    "two-point at {shift} m: gap {} m at δ = {}",
                    p.gap,
                    p.delta
                );
            }
            let inward = row_at(shift - 1e-8 * shift.signum());
            let reference = inward.primary(side).y_wheel;
            let mut pair = vec![list[0].clone(), list[1].clone()];
            pair.sort_by(|a, b| (a.y_wheel - reference).abs().total_cmp(&(b.y_wheel - reference).abs()));
            Some((side, pair))
        }
        _ => None,
    };
    let (roll, dz) = (centre_row.roll, centre_row.dz);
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
        let points: Vec<ContactPoint> = match &two_point {
            Some((w, pair)) if *w == side => pair.clone(),
            _ => vec![centre_row.primary(side).clone()],
        };
        assert_eq!(points.len(), mine.len(), "contacts on the {side} wheel");
        for (c, p) in mine.iter().zip(&points) {
            let sg = sigma(side);
            got.angle = got.angle.max((c.delta - p.delta).abs());
            for d in [
                c.r - p.r,
                c.y_track - p.y_track,
                c.z_track - p.z_track,
                c.y_wheel - p.y_wheel,
            ] {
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
