//! The body meshes of the thesis' examples (Moas 1987, §4.4 Example #1,
//! §4.5 Example #2): the potential-contact surface on the solver's grid,
//! the undeformed gap from the two meshes against closed-form geometry,
//! mirror symmetry, node sets, element orientation, option errors, size.
//!
//! Grid: the exact solver's for Example #1 (`examples/thesis_ex1_exact.toml`):
//! the Hertz ellipse's box enlarged by 15 %, a = 3.796 mm, b = 2.720 mm
//! (mpmath quadrature of the Hertz integrals,
//! `data/reference/hertz_mpmath.out`, rounded).

use wheelrail_contact::exact::gap::moas_example2;
use wheelrail_contact::exact::Grid;
use wheelrail_fem::mesh::{BodyMesh, BodyPair, CrossedBodies, ElementKind, MeshError, MeshOptions, SemiAxes, Size};

const INCH: f64 = 0.0254;
const R1: f64 = 16.5 * INCH; // Moas 1987, §4.4: R1 = 16.5 in
const R2P: f64 = 10.0 * INCH; // Moas 1987, §4.4: R'2 = 10 in
const R1P_EX2: f64 = 14.0 * INCH; // Moas 1987, §4.5: R'1 = 14 in for (thesis) z > 0
const SEMI: SemiAxes = SemiAxes {
    a: 3.796e-3,
    b: 2.720e-3,
}; // mpmath, rounded

fn ex1_grid(n: usize) -> Grid {
    let (a, b) = (1.15 * SEMI.a, 1.15 * SEMI.b);
    Grid::new(n, n, -a, a, -b, b).unwrap()
}

fn options(kind: ElementKind, faces_per_cell: usize) -> MeshOptions {
    MeshOptions {
        kind,
        faces_per_cell,
        ..MeshOptions::default()
    }
}

/// Arc length on the rolling circle and depth-free y of a wheel node, from
/// its Cartesian position (axle at z = R1, parallel to y).
fn arc_length(p: [f64; 3], r0: f64) -> f64 {
    r0 * p[0].atan2(r0 - p[2])
}

/// (x, y) of local face node `a` of face (p, q) of cell (i, j) as the grid
/// defines it: corners (−,−),(+,−),(+,+),(−,+), mid-edges (0,−),(+,0),(0,+),(−,0).
fn expected_xy(grid: &Grid, f: usize, k: usize, sub: usize, a: usize) -> (f64, f64) {
    const PARENT: [(f64, f64); 8] = [
        (-1.0, -1.0),
        (1.0, -1.0),
        (1.0, 1.0),
        (-1.0, 1.0),
        (0.0, -1.0),
        (1.0, 0.0),
        (0.0, 1.0),
        (-1.0, 0.0),
    ];
    let (i, j) = (k % grid.nx, k / grid.nx);
    let (p, q) = (sub % f, sub / f);
    let (r, s) = PARENT[a];
    let fx = (p as f64 + 0.5 * (r + 1.0)) / f as f64;
    let fy = (q as f64 + 0.5 * (s + 1.0)) / f as f64;
    (
        grid.x_min + (i as f64 + fx) * grid.dx,
        grid.y_min + (j as f64 + fy) * grid.dy,
    )
}

fn close(a: f64, b: f64, scale: f64) -> bool {
    (a - b).abs() <= 1e-12 * scale
}

/// The surface invariant: every face node sits at its cell corner or
/// mid-edge (x as arc length on the wheel), and every node of the block
/// lies on a uniform lattice of x (arc length) with the grid's spacing.
fn check_surface_on_grid(body: &BodyMesh, grid: &Grid, kind: ElementKind, f: usize) {
    let r0 = body.rolling_radius;
    let scale = grid.dx.max(grid.dy) * (grid.nx.max(grid.ny) as f64);
    let s_of = |p: [f64; 3]| r0.map_or(p[0], |r| arc_length(p, r));
    let per_face = if kind == ElementKind::Hex8 { 4 } else { 8 };
    assert_eq!(body.surface.faces.len(), grid.len() * f * f);
    for k in 0..grid.len() {
        for (sub, face) in body.surface.cell_faces(k).iter().enumerate() {
            assert_eq!(face.nodes.len(), per_face);
            let el = body.mesh.element(face.element);
            for (a, &n) in face.nodes.iter().enumerate() {
                assert!(el.contains(&n), "face node of its element");
                let p = body.mesh.nodes[n];
                let (x, y) = expected_xy(grid, f, k, sub, a);
                assert!(close(s_of(p), x, scale), "cell {k} node {a}: x {} vs {x}", s_of(p));
                assert!(close(p[1], y, scale), "cell {k} node {a}: y {} vs {y}", p[1]);
            }
        }
    }
    // uniform x over the whole block: each node's x (arc length) is on the lattice
    let m = if kind == ElementKind::Hex20 { 2 } else { 1 };
    let step = grid.dx / (f * m) as f64;
    let mut lattice: Vec<i64> = Vec::new();
    for &p in &body.mesh.nodes {
        let t = (s_of(p) - grid.x_min) / step;
        let n = t.round();
        assert!((t - n).abs() < 1e-9, "x {} off the uniform lattice", s_of(p));
        lattice.push(n as i64);
    }
    lattice.sort_unstable();
    lattice.dedup();
    // contiguous, and beyond the grid on both sides
    assert_eq!(lattice.len() as i64, lattice[lattice.len() - 1] - lattice[0] + 1);
    assert!(lattice[0] < 0 && lattice[lattice.len() - 1] > (grid.nx * f * m) as i64);
    let half_length = 2.0 * SEMI.a; // the default
    assert!(lattice[0] as f64 * step + grid.x_min <= -half_length + 1e-12);
    assert!(*lattice.last().unwrap() as f64 * step + grid.x_min >= half_length - 1e-12);
}

#[test]
fn moas1987_example1_contact_faces_lie_on_the_grid() {
    for kind in [ElementKind::Hex20, ElementKind::Hex8] {
        for f in [1, 2] {
            let grid = ex1_grid(8);
            let pair = CrossedBodies::moas_example1()
                .mesh(&grid, SEMI, &options(kind, f))
                .unwrap();
            check_surface_on_grid(&pair.wheel, &grid, kind, f);
            check_surface_on_grid(&pair.rail, &grid, kind, f);
        }
    }
}

/// Pairs of (wheel node, rail node, x, y) at the same face position.
fn surface_pairs(pair: &BodyPair, grid: &Grid) -> Vec<([f64; 3], [f64; 3], f64, f64)> {
    let f = pair.wheel.surface.faces_per_cell;
    let mut v = Vec::new();
    for k in 0..grid.len() {
        let (w, r) = (pair.wheel.surface.cell_faces(k), pair.rail.surface.cell_faces(k));
        for sub in 0..f * f {
            for a in 0..w[sub].nodes.len() {
                let (x, y) = expected_xy(grid, f, k, sub, a);
                v.push((
                    pair.wheel.mesh.nodes[w[sub].nodes[a]],
                    pair.rail.mesh.nodes[r[sub].nodes[a]],
                    x,
                    y,
                ));
            }
        }
    }
    v
}

#[test]
fn moas1987_example1_gap_of_the_meshes_is_the_crossed_cylinders_gap() {
    // Source: Moas 1987, §4.4; the gap of two crossed circular cylinders,
    // wheel point at arc length x and rail point at x: R1(1 − cos(x/R1)) +
    // R'2 − √(R'2² − y²), ≈ x²/(2R1) + y²/(2R'2) (Moas eq 2.1).
    let grid = ex1_grid(16);
    let pair = CrossedBodies::moas_example1()
        .mesh(&grid, SEMI, &MeshOptions::default())
        .unwrap();
    let mut worst_quadratic: f64 = 0.0;
    for (w, r, x, y) in surface_pairs(&pair, &grid) {
        let exact = R1 * (1.0 - (x / R1).cos()) + R2P - (R2P * R2P - y * y).sqrt();
        let h = w[2] - r[2];
        // coordinates on a 0.42 m wheel carry rounding of a few ulp(R1) ≈ 1e-16 m
        let tol = 1e-12 * exact + 8.0 * f64::EPSILON * R1;
        assert!((h - exact).abs() <= tol, "h {h} vs {exact} at ({x}, {y})");
        assert!(w[2] >= 0.0 && r[2] <= 0.0, "wheel above, rail below the contact plane");
        let quadratic = x * x / (2.0 * R1) + y * y / (2.0 * R2P);
        // fourth-order remainder: x⁴/(24 R1³) + y⁴/(8 R'2³) (Taylor series)
        let remainder = x.powi(4) / (24.0 * R1.powi(3)) + y.powi(4) / (8.0 * R2P.powi(3));
        assert!((h - quadratic).abs() <= 1.01 * remainder + 1e-18);
        worst_quadratic = worst_quadratic.max((h - quadratic).abs() / quadratic.max(1e-12));
    }
    // the quadratic is good to 1e-4 relative on the grid (x/R1 ≈ 0.01)
    assert!(worst_quadratic < 1e-4, "{worst_quadratic}");
}

#[test]
fn moas1987_example2_gap_matches_the_half_space_gap_at_the_cell_centres() {
    // Source: Moas 1987, §4.5 (R'1 = 14 in on y > 0, ∞ on y < 0) and the
    // half-space solver's gap of the same case (exact::gap::moas_example2,
    // second order per side). With 2 × 2 faces per cell each cell centre is
    // a face corner; the FE gap there must equal the solver's up to the
    // fourth-order remainder of the circles.
    let grid = ex1_grid(16);
    let pair = CrossedBodies::moas_example2()
        .mesh(&grid, SEMI, &options(ElementKind::Hex20, 2))
        .unwrap();
    let solver_gap = moas_example2(&grid, R1, f64::INFINITY, R1P_EX2, R2P);
    for (k, &solver) in solver_gap.iter().enumerate() {
        // face (1, 1) of the cell: its corner 0 is the cell centre
        let (w, r) = (
            &pair.wheel.surface.cell_faces(k)[3],
            &pair.rail.surface.cell_faces(k)[3],
        );
        let (wn, rn) = (pair.wheel.mesh.nodes[w.nodes[0]], pair.rail.mesh.nodes[r.nodes[0]]);
        let (x, y) = (grid.x(k % grid.nx), grid.y(k / grid.nx));
        assert!((wn[1] - y).abs() < 1e-15 && (rn[0] - x).abs() < 1e-15);
        let h = wn[2] - rn[2];
        let r1p = if y < 0.0 { f64::INFINITY } else { R1P_EX2 };
        let remainder = x.powi(4) / (24.0 * R1.powi(3))
            + y.powi(4) / (8.0 * R2P.powi(3))
            + y.powi(4) / (8.0 * r1p.powi(3))
            + y * y / (2.0 * r1p) * (x / R1).powi(2);
        assert!(
            (h - solver).abs() <= 1.05 * remainder + 1e-18,
            "cell {k}: FE gap {h} vs solver {solver}"
        );
    }
    // and the side with the curved arc is the side y > 0
    let at = |y: f64| CrossedBodies::moas_example2().gap(0.0, y);
    let d = 2e-3;
    assert!(at(d) > at(-d) && (at(d) - d * d / 2.0 * (1.0 / R1P_EX2 + 1.0 / R2P)).abs() < 1e-9);
}

/// Sorted coordinates, rounded to 1e-13 m, to compare point sets.
fn key(p: [f64; 3]) -> [i64; 3] {
    p.map(|c| (c * 1e13).round() as i64)
}

fn mirror_symmetric(body: &BodyMesh, mirror: impl Fn([f64; 3]) -> [f64; 3]) -> bool {
    let mut a: Vec<[i64; 3]> = body.mesh.nodes.iter().map(|&p| key(p)).collect();
    let mut b: Vec<[i64; 3]> = body.mesh.nodes.iter().map(|&p| key(mirror(p))).collect();
    a.sort_unstable();
    b.sort_unstable();
    a == b
}

#[test]
fn moas1987_example1_mesh_is_mirror_symmetric_in_x_and_y() {
    let grid = ex1_grid(16);
    let pair = CrossedBodies::moas_example1()
        .mesh(&grid, SEMI, &MeshOptions::default())
        .unwrap();
    for body in [&pair.wheel, &pair.rail] {
        assert!(mirror_symmetric(body, |[x, y, z]| [-x, y, z]));
        assert!(mirror_symmetric(body, |[x, y, z]| [x, -y, z]));
    }
    // Example #2's wheel is symmetric in x only
    let pair2 = CrossedBodies::moas_example2()
        .mesh(&grid, SEMI, &MeshOptions::default())
        .unwrap();
    assert!(mirror_symmetric(&pair2.wheel, |[x, y, z]| [-x, y, z]));
    assert!(!mirror_symmetric(&pair2.wheel, |[x, y, z]| [x, -y, z]));
}

#[test]
fn node_sets_are_the_thesis_boundaries() {
    let grid = ex1_grid(8);
    let o = MeshOptions::default();
    let pair = CrossedBodies::moas_example1().mesh(&grid, SEMI, &o).unwrap();
    let (w, r) = (&pair.wheel, &pair.rail);
    let depth = 5.0 * SEMI.a; // default depth: 5 max(a, b)
    assert!((w.depth - depth).abs() < 1e-15 && (r.depth - depth).abs() < 1e-15);
    let half_width = 4.0 * SEMI.b;
    let tol = 1e-12;
    // wheel: WTOP on the cylinder of radius R1 − D about the axle (0, ·, R1)
    for &n in &w.mesh.node_sets["WTOP"] {
        let p = w.mesh.nodes[n];
        assert!((p[0].hypot(R1 - p[2]) - (R1 - depth)).abs() < tol);
    }
    // EDGE2 on the two radial planes θ = ±θ_max, EDGE3 on y = ±W
    let theta: Vec<f64> = w.mesh.node_sets["EDGE2"]
        .iter()
        .map(|&n| arc_length(w.mesh.nodes[n], R1).abs())
        .collect();
    let t_max = theta.iter().cloned().fold(0.0, f64::max);
    assert!(theta.iter().all(|t| (t - t_max).abs() < tol) && t_max >= 2.0 * SEMI.a);
    for &n in &w.mesh.node_sets["EDGE3"] {
        assert!((w.mesh.nodes[n][1].abs() - half_width).abs() < tol);
    }
    // rail: RBOT the plane z = −D, RAIL2 x = ±L, RAIL3 y = ±W
    for &n in &r.mesh.node_sets["RBOT"] {
        assert!((r.mesh.nodes[n][2] + depth).abs() < tol);
    }
    for &n in &r.mesh.node_sets["RAIL2"] {
        assert!((r.mesh.nodes[n][0].abs() - t_max).abs() < tol);
    }
    for &n in &r.mesh.node_sets["RAIL3"] {
        assert!((r.mesh.nodes[n][1].abs() - half_width).abs() < tol);
    }
    // CONTACT: the 20-node face lattice of an 8 × 8 grid, (2·8+1)² − 8² nodes
    for body in [w, r] {
        assert_eq!(body.mesh.node_sets["CONTACT"].len(), 17 * 17 - 64);
        assert_eq!(body.mesh.node_sets["CONTACT"], body.surface.nodes);
        for &n in &body.surface.nodes {
            assert_eq!(body.parameters[n][2], 0.0, "contact nodes at depth 0");
        }
    }
    // every set is non-empty and sorted
    for body in [w, r] {
        for (name, set) in &body.mesh.node_sets {
            assert!(!set.is_empty() && set.windows(2).all(|p| p[0] < p[1]), "{name}");
        }
    }
}

#[test]
fn every_element_is_right_handed() {
    // the corner triple product (n1 − n0) × (n3 − n0) · (n4 − n0) > 0: the
    // element's parent frame maps onto a right-handed, non-degenerate cell
    let grid = ex1_grid(8);
    for kind in [ElementKind::Hex20, ElementKind::Hex8] {
        let pair = CrossedBodies::moas_example2()
            .mesh(&grid, SEMI, &options(kind, 1))
            .unwrap();
        // and wheels on axles inclined as at a flange contact, either side
        let o = options(kind, 1);
        let incline = |a: f64| wheelrail_fem::mesh::wheel_of_inclined_revolution(&grid, SEMI, &o, 0.46, a, |_| 0.0);
        let (left, right) = (incline(-1.2).unwrap(), incline(1.2).unwrap());
        for body in [&pair.wheel, &pair.rail, &left, &right] {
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
                assert!(det > 0.0, "element {e}: {det}");
            }
        }
    }
}

#[test]
fn invalid_options_name_the_field() {
    let grid = ex1_grid(8);
    let body = CrossedBodies::moas_example1();
    let bad = |o: MeshOptions| body.mesh(&grid, SEMI, &o).unwrap_err();
    assert!(matches!(
        bad(MeshOptions {
            growth: 0.5,
            ..MeshOptions::default()
        }),
        MeshError::InvalidOption { field: "growth", .. }
    ));
    assert!(matches!(
        bad(MeshOptions {
            faces_per_cell: 3,
            ..MeshOptions::default()
        }),
        MeshError::InvalidOption {
            field: "faces_per_cell",
            ..
        }
    ));
    // a block shorter than the grid (which spans ±1.15 a)
    assert!(matches!(
        bad(MeshOptions {
            half_length: Size::TimesSemiAxis(1.0),
            ..MeshOptions::default()
        }),
        MeshError::BlockWithinGrid {
            field: "half_length",
            ..
        }
    ));
    assert!(matches!(
        bad(MeshOptions {
            half_width: Size::Metres(1e-3),
            ..MeshOptions::default()
        }),
        MeshError::BlockWithinGrid {
            field: "half_width",
            ..
        }
    ));
    assert!(matches!(
        bad(MeshOptions {
            depth: Size::Metres(f64::NAN),
            ..MeshOptions::default()
        }),
        MeshError::InvalidOption { field: "depth", .. }
    ));
    // a rail crown too tight for the block: the profile leaves the block depth
    let tight = CrossedBodies {
        rail_crown: wheelrail_fem::mesh::Crown::circle(10e-3),
        ..CrossedBodies::moas_example1()
    };
    let e = tight.mesh(&grid, SEMI, &MeshOptions::default()).unwrap_err();
    assert!(matches!(e, MeshError::Surface { body: "rail", .. }), "{e}");
    let e = body
        .mesh(&grid, SemiAxes { a: -1.0, b: 1e-3 }, &MeshOptions::default())
        .unwrap_err();
    assert!(matches!(
        e,
        MeshError::InvalidOption {
            field: "semi_axes.a",
            ..
        }
    ));
}

#[test]
fn default_meshes_stay_within_the_dof_budget() {
    // issue #11: a default over ~60k DOF per body for a 16 × 16 grid is too heavy
    for n in [16, 32] {
        let grid = ex1_grid(n);
        for kind in [ElementKind::Hex20, ElementKind::Hex8] {
            let pair = CrossedBodies::moas_example1()
                .mesh(&grid, SEMI, &options(kind, 1))
                .unwrap();
            for (name, b) in [("wheel", &pair.wheel), ("rail", &pair.rail)] {
                println!(
                    "{n}x{n} {kind:?} {name}: {} nodes, {} DOF, {} elements",
                    b.mesh.nodes.len(),
                    b.mesh.n_dof(),
                    b.mesh.n_elements()
                );
                if n == 16 {
                    assert!(b.mesh.n_dof() <= 60_000, "{} DOF", b.mesh.n_dof());
                }
            }
        }
    }
}

#[test]
fn a_coned_wheel_on_an_inclined_axle_is_the_exact_cone() {
    // A cone of half-angle α touching the contact plane along the line
    // x = 0, z = 0 (a coned tread at contact angle α; its cross-section
    // profile is straight, rise 0). Closed form for the generatrix point at
    // lateral y0, turned by θ = s/r0 about the axle: radius ρ = r0 + y0 sin α,
    // x = ρ sin θ, y = y0 − ρ sin α (1 − cos θ), z = ρ cos α (1 − cos θ);
    // z ≈ cos α x²/(2ρ), the rolling-direction curvature cos δ / r of
    // docs/conventions.md.
    let grid = ex1_grid(8);
    let (r0, alpha) = (0.46, 0.3);
    for kind in [ElementKind::Hex20, ElementKind::Hex8] {
        let o = options(kind, 1);
        let wheel = wheelrail_fem::mesh::wheel_of_inclined_revolution(&grid, SEMI, &o, r0, alpha, |_| 0.0).unwrap();
        for k in 0..grid.len() {
            for face in wheel.surface.cell_faces(k) {
                for (a, &n) in face.nodes.iter().enumerate() {
                    let (s, y0) = expected_xy(&grid, 1, k, 0, a);
                    let (theta, rho) = (s / r0, r0 + y0 * alpha.sin());
                    let p = wheel.mesh.nodes[n];
                    let expected = [
                        rho * theta.sin(),
                        y0 - rho * alpha.sin() * (1.0 - theta.cos()),
                        rho * alpha.cos() * (1.0 - theta.cos()),
                    ];
                    for d in 0..3 {
                        assert!((p[d] - expected[d]).abs() < 1e-15 * r0 * 8.0, "{p:?} vs {expected:?}");
                    }
                    let q = wheel.parameters[n];
                    assert!(close(q[0], s, r0) && close(q[1], y0, r0), "surface coordinates {q:?}");
                }
            }
        }
        // rotation by one cell about the axle maps nodes onto nodes (steady rolling)
        let (sa, ca) = alpha.sin_cos();
        let dtheta = grid.dx / r0;
        let centre = [0.0, -r0 * sa, r0 * ca];
        let turn = |p: [f64; 3]| {
            // rotate about the axle through `centre` along (0, cos α, sin α) by dθ
            let v = [p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]];
            let axial = v[1] * ca + v[2] * sa;
            let radial_n = -v[1] * sa + v[2] * ca; // component along e_n
            let (st, ct) = dtheta.sin_cos();
            let x = v[0] * ct - radial_n * st;
            let n = v[0] * st + radial_n * ct;
            [
                x + centre[0],
                axial * ca - n * sa + centre[1],
                axial * sa + n * ca + centre[2],
            ]
        };
        let all: std::collections::BTreeSet<[i64; 3]> = wheel.mesh.nodes.iter().map(|&p| key(p)).collect();
        let s_last = wheel.parameters.iter().map(|p| p[0]).fold(f64::MIN, f64::max);
        let mut turned = 0;
        for (n, &p) in wheel.mesh.nodes.iter().enumerate() {
            if wheel.parameters[n][0] + grid.dx < s_last + 1e-12 {
                let q = key(turn(p));
                let found = [-1, 0, 1].iter().any(|e| {
                    [-1, 0, 1]
                        .iter()
                        .any(|f| [-1, 0, 1].iter().any(|g| all.contains(&[q[0] + e, q[1] + f, q[2] + g])))
                });
                assert!(found, "node {n} turned by one cell is not a node");
                turned += 1;
            }
        }
        assert!(turned > wheel.mesh.nodes.len() / 2);
    }
}
