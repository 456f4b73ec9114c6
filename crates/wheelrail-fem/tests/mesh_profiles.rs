//! # mbench_s1002_uic60 meshes: the FE surfaces are the solver's gap surface
//!
//! Source: the geometry crate's gap surface (`wheelrail_geometry::gap`, a
//! different algorithm on different curves: Hermite samples of the
//! profiles, its own Newton along the plane normal), which the exact
//! contact solver samples, and its rolling-direction form `h0 + k x²/2`.
//! Goal: the wheel (surface of revolution) and rail (extrusion) meshes of
//! the Manchester benchmark pair (S1002 on UIC60 canted 1:40, r0 = 460 mm,
//! Shackleton & Iwnicki 2008) built from the profiles give, node pair by
//! node pair, the solver's gap: at x = 0 to 1e-10 m, along x to 0.01 % of
//! the x-term (the solver's parabola vs the exact surface of revolution)
//! plus the lateral drift of the turned wheel point that the planar gap
//! neglects (x² sin δ/(2r) times the wheel's slope to the plane).
//! Mesh: 16 × 16 grid over ±4 mm × ±4 mm (0.5 mm cells: corners on the
//! gap surface's 0.1 mm samples), default options, semi-axes 3 mm.
//! Cases: both wheels at shifts 0 and +3 mm.

use wheelrail_contact::exact::Grid;
use wheelrail_fem::mesh::{ElementKind, MeshOptions, ProfileContact, SemiAxes};
use wheelrail_geometry::{gap_surfaces_for_row, ContactSolver, GapOptions, SearchOptions, Side, Track, Wheelset};
use wheelrail_profile::{builtin, Profile};

fn mbench() -> (Wheelset, Track) {
    let wheel = Profile::from_points(builtin("S1002").unwrap(), 0.0).unwrap();
    let rail = Profile::from_points(builtin("UIC60").unwrap(), 0.0).unwrap();
    (Wheelset::symmetric(wheel), Track::symmetric(rail, 0.0))
}

#[test]
fn mbench_s1002_uic60_meshes_give_the_solvers_gap() {
    let (wheelset, track) = mbench();
    let solver = ContactSolver::new(&wheelset, &track, SearchOptions::default()).unwrap();
    let grid = Grid::new(16, 16, -4e-3, 4e-3, -4e-3, 4e-3).unwrap();
    let semi = SemiAxes { a: 3e-3, b: 3e-3 };
    let options = MeshOptions {
        kind: ElementKind::Hex20,
        ..MeshOptions::default()
    };
    for shift in [0.0, 3e-3] {
        let row = solver.solve(shift).unwrap();
        for side in Side::BOTH {
            let surfaces = gap_surfaces_for_row(&solver, &row, side, &GapOptions::default()).unwrap();
            let g = &surfaces[0];
            let contact = ProfileContact {
                wheelset: &wheelset,
                track: &track,
                solver: &solver,
                row: &row,
                side,
                surface: g,
            };
            let pair = contact.mesh(&grid, semi, &options).unwrap();
            let sigma = side.sign();
            let ds = g.s[1] - g.s[0];
            let mut worst_x0: f64 = 0.0;
            let mut worst_x: f64 = 0.0;
            for k in 0..grid.len() {
                let (w, r) = (
                    &pair.wheel.surface.cell_faces(k)[0],
                    &pair.rail.surface.cell_faces(k)[0],
                );
                // corner 0 of each cell: (x_min + i dx, y_min + j dy)
                let (i, j) = (k % grid.nx, k / grid.nx);
                let x = grid.x_min + i as f64 * grid.dx;
                let y = grid.y_min + j as f64 * grid.dy;
                let (pw, pr) = (pair.wheel.mesh.nodes[w.nodes[0]], pair.rail.mesh.nodes[r.nodes[0]]);
                assert!((pr[0] - x).abs() < 1e-15 && (pr[1] - y).abs() < 1e-15);
                let h = pw[2] - pr[2];
                let s = sigma * y;
                if x.abs() < 1e-12 {
                    // x = 0: the surface's own sample at s (no interpolation)
                    let m = ((s - g.s[0]) / ds).round() as usize;
                    assert!((g.s[m] - s).abs() < 1e-12);
                    let err = (h - g.h0[m]).abs();
                    assert!(err < 1e-10, "{side} shift {shift}: s {s}: FE {h} vs solver {}", g.h0[m]);
                    worst_x0 = worst_x0.max(err);
                } else {
                    let m = ((s - g.s[0]) / ds).round() as usize;
                    let x_term = 0.5 * g.rolling_curvature[m] * x * x;
                    // the solver's planar gap neglects the lateral drift of a wheel point
                    // turned about the inclined axle, x² sin δ / (2r) (docs/geometry.md);
                    // the FE wheel has it exactly: their difference is that drift times
                    // the wheel's slope to the plane, tan(δ(s) − δ_ref)
                    let drift = x * x * g.angle.sin().abs() / (2.0 * 0.46);
                    let slope = (g.delta[m] - g.angle).tan().abs();
                    // the wheel node sits at arc length x on the circle through O: compare
                    // at its own Cartesian x (the rail is straight along x)
                    let solver_h = g.at(pw[0], s);
                    let err = (h - solver_h).abs();
                    assert!(
                        err < 1e-4 * x_term + 1.2 * drift * slope + 1e-10,
                        "{side} shift {shift}: ({x}, {s}): FE {h} vs solver {solver_h}, delta {}",
                        g.angle
                    );
                    worst_x = worst_x.max((err - drift * slope).max(0.0) / x_term);
                }
                // no penetration (the wheel itself may dip below the plane: S1002 is
                // laterally concave in places, the gap is what is non-negative)
                assert!(h >= -1e-12, "{side} shift {shift}: ({x}, {s}): gap {h}");
            }
            // every element right-handed (corner triple product > 0)
            for body in [&pair.wheel, &pair.rail] {
                let m = &body.mesh;
                for e in 0..m.n_elements() {
                    let el = m.element(e);
                    let d = |a: usize| {
                        let (p, q) = (m.nodes[el[a]], m.nodes[el[0]]);
                        [p[0] - q[0], p[1] - q[1], p[2] - q[2]]
                    };
                    let (u, v, w) = (d(1), d(3), d(4));
                    let det = u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0])
                        + u[2] * (v[0] * w[1] - v[1] * w[0]);
                    assert!(det > 0.0, "{side} shift {shift}: element {e}");
                }
            }
            eprintln!("{side} shift {shift}: |FE − h0| ≤ {worst_x0:e} m at x = 0, ≤ {worst_x:e} of the x term beyond the drift");
        }
    }
}

/// Source: mirror symmetry of a symmetric wheelset (docs/conventions.md):
/// the left wheel at shift +y and the right wheel at −y see the same gap
/// h0(s), and patch y = σ s, so the right wheel's and rail's meshes are the
/// left ones mirrored in the x–z plane (y → −y), node for node within
/// 1e-10 m (the two contact searches converge independently).
#[test]
fn mbench_s1002_uic60_meshes_are_mirror_images_left_and_right() {
    use std::collections::BTreeSet;
    let (wheelset, track) = mbench();
    let solver = ContactSolver::new(&wheelset, &track, SearchOptions::default()).unwrap();
    let grid = Grid::new(8, 8, -4e-3, 4e-3, -4e-3, 4e-3).unwrap();
    let semi = SemiAxes { a: 3e-3, b: 3e-3 };
    let options = MeshOptions::default();
    let mesh = |shift: f64, side: Side| {
        let row = solver.solve(shift).unwrap();
        let surfaces = gap_surfaces_for_row(&solver, &row, side, &GapOptions::default()).unwrap();
        ProfileContact {
            wheelset: &wheelset,
            track: &track,
            solver: &solver,
            row: &row,
            side,
            surface: &surfaces[0],
        }
        .mesh(&grid, semi, &options)
        .unwrap()
    };
    let (left, right) = (mesh(3e-3, Side::Left), mesh(-3e-3, Side::Right));
    let key = |p: [f64; 3]| p.map(|c| (c * 1e10).round() as i64);
    for (l, r) in [(&left.wheel, &right.wheel), (&left.rail, &right.rail)] {
        assert_eq!(l.mesh.nodes.len(), r.mesh.nodes.len());
        let set: BTreeSet<[i64; 3]> = r.mesh.nodes.iter().map(|&p| key(p)).collect();
        for &[x, y, z] in &l.mesh.nodes {
            let q = key([x, -y, z]);
            let near =
                (-1..=1).any(|a| (-1..=1).any(|b| (-1..=1).any(|c| set.contains(&[q[0] + a, q[1] + b, q[2] + c]))));
            assert!(near, "left node ({x}, {y}, {z}) has no mirror image on the right");
        }
    }
}
