//! Patch tests (Zienkiewicz & Taylor vol. 1, 6th ed., ch. 10; Irons & Razzaque
//! 1972; MacNeal & Harder, Finite Elem. Anal. Des. 1 (1985) 3, the 3-D patch):
//!
//! - goal: a linear displacement field u = c + G x prescribed on the
//!   boundary is reproduced at the interior nodes to round-off, and the
//!   stress is the constant D ε(G) at every Gauss point and node; rigid-body
//!   motions (translation + linearised rotation, G skew) give zero stress;
//! - mesh: one element with all nodes prescribed, and a 3 × 3 × 3 block of
//!   Hex8 and Hex20 on [0, 1] × [0, 1.5] × [0, 0.8] whose interior nodes
//!   (and for Hex20 the interior mid-edge nodes, curving the edges) are moved
//!   at random by up to 0.2 of the element size;
//! - boundary conditions: all three displacements of every boundary node;
//! - material: E = 210 GPa, ν = 0.3.
//!
//! Also the force patch (test C): one element under uniform tension σ on its
//! x-faces, minimal supports, gives u = σ/E x, −ν σ/E y, −ν σ/E z exactly.

use wheelrail_fem::constraint::dof;
use wheelrail_fem::load::{add_face_traction, faces_on_node_set};
use wheelrail_fem::mesh::structured::Block;
use wheelrail_fem::mesh::{ElementKind, Mesh};
use wheelrail_fem::stress::{gauss_point_stresses, nodal_stresses};
use wheelrail_fem::{Constraints, Isotropic, SolverOptions, StaticSolver};

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let v = self.0.wrapping_mul(0x2545_f491_4f6c_dd1d);
        (v >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

const G: [[f64; 3]; 3] = [
    [1.0e-3, 2.0e-4, -3.0e-4],
    [-1.0e-4, -5.0e-4, 4.0e-4],
    [2.5e-4, 1.5e-4, 7.0e-4],
];
const C: [f64; 3] = [1.0e-4, -2.0e-4, 3.0e-4];

fn field(g: &[[f64; 3]; 3], x: [f64; 3]) -> [f64; 3] {
    let mut u = C;
    for i in 0..3 {
        for j in 0..3 {
            u[i] += g[i][j] * x[j];
        }
    }
    u
}

/// D ε(G) in Voigt order xx yy zz yz xz xy with engineering shears.
fn exact_stress(mat: &Isotropic, g: &[[f64; 3]; 3]) -> [f64; 6] {
    let eps = [
        g[0][0],
        g[1][1],
        g[2][2],
        g[1][2] + g[2][1],
        g[0][2] + g[2][0],
        g[0][1] + g[1][0],
    ];
    let d = mat.d_matrix();
    let mut s = [0.0; 6];
    for i in 0..6 {
        for j in 0..6 {
            s[i] += d[i][j] * eps[j];
        }
    }
    s
}

fn boundary_nodes(mesh: &Mesh) -> Vec<usize> {
    let mut v: Vec<usize> = ["XMIN", "XMAX", "YMIN", "YMAX", "ZMIN", "ZMAX"]
        .iter()
        .flat_map(|s| mesh.node_sets[*s].iter().copied())
        .collect();
    v.sort_unstable();
    v.dedup();
    v
}

fn distorted_block(kind: ElementKind) -> Mesh {
    let mut b = Block::new(
        kind,
        &[0.0, 0.3, 0.7, 1.0],
        &[0.0, 0.5, 1.0, 1.5],
        &[0.0, 0.25, 0.55, 0.8],
    );
    let on_boundary = boundary_nodes(&b.mesh);
    let mut rng = Rng(0x1234_5678);
    let h = 0.25;
    for (n, p) in b.mesh.nodes.iter_mut().enumerate() {
        if on_boundary.binary_search(&n).is_err() {
            for c in p.iter_mut() {
                *c += 0.2 * h * rng.next();
            }
        }
    }
    b.mesh
}

/// Max relative interior-node displacement error and max relative stress error.
fn run_patch(kind: ElementKind, g: &[[f64; 3]; 3]) -> (f64, f64, usize) {
    let mesh = distorted_block(kind);
    let mat = Isotropic::new(210e9, 0.3).unwrap();
    let mut c = Constraints::new();
    c.fix_field(&mesh, &boundary_nodes(&mesh), |x| field(g, x));
    let solver = StaticSolver::new(&mesh, &c, &mat, SolverOptions::default()).unwrap();
    let u = solver.solve(&vec![0.0; mesh.n_dof()]).unwrap();
    let umax = 2e-3;
    let mut du = 0.0f64;
    for (n, x) in mesh.nodes.iter().enumerate() {
        let e = field(g, *x);
        for d in 0..3 {
            du = du.max((u[dof(n, d)] - e[d]).abs() / umax);
        }
    }
    let s_exact = exact_stress(&mat, g);
    let scale = 1e-3 * mat.youngs_modulus;
    let mut ds = 0.0f64;
    for s_e in gauss_point_stresses(&mesh, &mat, &u).unwrap() {
        for s in s_e {
            for k in 0..6 {
                ds = ds.max((s[k] - s_exact[k]).abs() / scale);
            }
        }
    }
    for s in nodal_stresses(&mesh, &mat, &u).unwrap() {
        for k in 0..6 {
            ds = ds.max((s[k] - s_exact[k]).abs() / scale);
        }
    }
    (du, ds, solver.stats().n_free)
}

#[test]
fn linear_field_on_a_distorted_mesh() {
    for kind in [ElementKind::Hex8, ElementKind::Hex20] {
        let (du, ds, n_free) = run_patch(kind, &G);
        println!("{kind:?} patch ({n_free} interior DOFs): max |u − u_exact|/|u| = {du:.2e}, max |σ − Dε|/(E·1e-3) = {ds:.2e}");
        assert!(n_free > 0);
        assert!(du < 1e-12, "{kind:?}: displacement error {du:e}");
        assert!(ds < 1e-10, "{kind:?}: stress error {ds:e}");
    }
}

#[test]
fn rigid_body_motion_gives_zero_stress() {
    // G skew: a linearised rotation ω = (2, −1, 3)·1e-4 (plus the translation C)
    let w = [2e-4, -1e-4, 3e-4];
    let g = [[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]];
    for kind in [ElementKind::Hex8, ElementKind::Hex20] {
        let (du, ds, _) = run_patch(kind, &g);
        println!("{kind:?} rigid motion: max |u − u_exact|/|u| = {du:.2e}, max |σ|/(E·1e-3) = {ds:.2e}");
        assert!(du < 1e-12 && ds < 1e-10, "{kind:?}: {du:e} {ds:e}");
    }
}

#[test]
fn one_distorted_element_with_all_nodes_prescribed() {
    let mat = Isotropic::default();
    let mut rng = Rng(99);
    for kind in [ElementKind::Hex8, ElementKind::Hex20] {
        let mut b = Block::new(kind, &[0.0, 1.0], &[0.0, 1.0], &[0.0, 1.0]);
        for p in b.mesh.nodes.iter_mut() {
            for c in p.iter_mut() {
                *c += 0.1 * rng.next();
            }
        }
        let mesh = &b.mesh;
        let u: Vec<f64> = mesh.nodes.iter().flat_map(|x| field(&G, *x)).collect();
        let s_exact = exact_stress(&mat, &G);
        for s in &gauss_point_stresses(mesh, &mat, &u).unwrap()[0] {
            for k in 0..6 {
                assert!((s[k] - s_exact[k]).abs() < 1e-10 * 1e-3 * mat.youngs_modulus);
            }
        }
    }
}

#[test]
fn one_element_under_uniform_tension() {
    // force patch: traction σ on x = 2 (outward +x) and −σ on x = 0, supports
    // u = 0 at the origin, uy = uz = 0 at (2,0,0), uz = 0 at (0,1.5,0)
    let (lx, ly, lz) = (2.0, 1.5, 1.0);
    let sigma = 1.0e8;
    let mat = Isotropic::new(200e9, 0.25).unwrap();
    for kind in [ElementKind::Hex8, ElementKind::Hex20] {
        let b = Block::new(kind, &[0.0, lx], &[0.0, ly], &[0.0, lz]);
        let mesh = &b.mesh;
        let mut f = vec![0.0; mesh.n_dof()];
        for set in ["XMIN", "XMAX"] {
            for (e, face) in faces_on_node_set(mesh, set).unwrap() {
                add_face_traction(mesh, e, face, &|_, n| [sigma * n[0], 0.0, 0.0], &mut f);
            }
        }
        let find = |p: [f64; 3]| mesh.nodes.iter().position(|x| *x == p).unwrap();
        let (o, a, bb) = (find([0.0; 3]), find([lx, 0.0, 0.0]), find([0.0, ly, 0.0]));
        let mut c = Constraints::new();
        c.fix(dof(o, 0), 0.0).fix(dof(o, 1), 0.0).fix(dof(o, 2), 0.0);
        c.fix(dof(a, 1), 0.0).fix(dof(a, 2), 0.0).fix(dof(bb, 2), 0.0);
        let solver = StaticSolver::new(mesh, &c, &mat, SolverOptions::default()).unwrap();
        let u = solver.solve(&f).unwrap();
        let e = sigma / mat.youngs_modulus;
        let nu = mat.poisson_ratio;
        let mut err = 0.0f64;
        for (n, x) in mesh.nodes.iter().enumerate() {
            let exact = [e * x[0], -nu * e * x[1], -nu * e * x[2]];
            for d in 0..3 {
                err = err.max((u[dof(n, d)] - exact[d]).abs() / (e * lx));
            }
        }
        println!("{kind:?} uniaxial tension: max |u − u_exact| / (σ L/E) = {err:.2e}");
        assert!(err < 1e-12);
        // the supports carry nothing (self-equilibrated load)
        let r = solver.reactions(&u, &f);
        assert!(r.iter().all(|v| v.abs() < 1e-6 * sigma * ly * lz));
    }
}
