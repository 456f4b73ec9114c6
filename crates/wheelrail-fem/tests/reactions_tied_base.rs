//! Reactions and constraints (the thesis' RFPP check, Moas 1987 eq. 4.1:
//! the support reactions balance the applied load).
//!
//! - tied base: a unit cube of 2 × 2 × 2 Hex20 fixed on its top face, its base
//!   ZMIN tied in z (RBOT: one vertical unknown for all base nodes) and the
//!   load P applied to the active node: Σ R_z(top) = −P to 1e-10 relative,
//!   every base node moves the same u_z, the ties' internal forces sum to zero;
//! - enforced displacement: uniaxial stress under u_z = δ on the top face
//!   (closed form u = (−ν δ x, −ν δ y, δ z)/L, Σ R_z = E δ A / L);
//! - many right-hand sides equal single solves; a refactor with E/2 doubles u;
//!   AMD and nested dissection agree.

use faer::Mat;
use wheelrail_fem::constraint::dof;
use wheelrail_fem::mesh::structured::Block;
use wheelrail_fem::mesh::ElementKind;
use wheelrail_fem::solve::node_set_sum;
use wheelrail_fem::{Constraints, FemError, Isotropic, Ordering, SolverOptions, StaticSolver};

fn cube(kind: ElementKind) -> Block {
    Block::new(kind, &[0.0, 0.4, 1.0], &[0.0, 0.5, 1.0], &[0.0, 0.6, 1.0])
}

#[test]
fn tied_base_reactions_balance_the_load() {
    for kind in [ElementKind::Hex8, ElementKind::Hex20] {
        let b = cube(kind);
        let mesh = &b.mesh;
        let mut c = Constraints::new();
        for d in 0..3 {
            c.fix_node_set(mesh, "ZMAX", d, 0.0).unwrap();
        }
        let active = c.tie_node_set(mesh, "ZMIN", 2).unwrap();
        let p = -3500.0 * 4.448_221_615_260_5; // 3500 lbf pulling down
        let mut f = vec![0.0; mesh.n_dof()];
        f[active] = p;
        let solver = StaticSolver::new(mesh, &c, &Isotropic::default(), SolverOptions::default()).unwrap();
        let u = solver.solve(&f).unwrap();
        let r = solver.reactions(&u, &f);
        let top = node_set_sum(mesh, "ZMAX", &r).unwrap();
        let rel = (top[2] + p).abs() / p.abs();
        println!(
            "{kind:?}: Σ R_z(ZMAX) = {:.10e} N for P = {p:.6e} N, relative error {rel:.1e}",
            top[2]
        );
        assert!(rel < 1e-10);
        assert!(top[0].abs() < 1e-10 * p.abs() && top[1].abs() < 1e-10 * p.abs());
        let base = &mesh.node_sets["ZMIN"];
        let uz0 = u[dof(base[0], 2)];
        assert!(uz0 < 0.0);
        assert!(base.iter().all(|&n| u[dof(n, 2)] == uz0));
        // the ties' internal forces add up to nothing
        let tie_sum: f64 = base.iter().map(|&n| r[dof(n, 2)]).sum();
        assert!(tie_sum.abs() < 1e-10 * p.abs(), "{tie_sum}");
        // free DOFs carry no reaction
        let scale = p.abs();
        for n in 0..mesh.nodes.len() {
            if !mesh.node_sets["ZMAX"].contains(&n) {
                for d in 0..2 {
                    assert!(r[dof(n, d)].abs() < 1e-10 * scale);
                }
            }
        }
    }
}

#[test]
fn enforced_displacement_uniaxial_stress() {
    let (e, nu) = (200e9, 0.3);
    let mat = Isotropic::new(e, nu).unwrap();
    let delta = 1e-4;
    for kind in [ElementKind::Hex8, ElementKind::Hex20] {
        let b = cube(kind);
        let mesh = &b.mesh;
        let find = |p: [f64; 3]| mesh.nodes.iter().position(|x| *x == p).unwrap();
        let mut c = Constraints::new();
        c.fix_node_set(mesh, "ZMIN", 2, 0.0).unwrap();
        c.fix_node_set(mesh, "ZMAX", 2, delta).unwrap();
        let (o, a) = (find([0.0; 3]), find([1.0, 0.0, 0.0]));
        c.fix(dof(o, 0), 0.0).fix(dof(o, 1), 0.0).fix(dof(a, 1), 0.0);
        let solver = StaticSolver::new(mesh, &c, &mat, SolverOptions::default()).unwrap();
        let f = vec![0.0; mesh.n_dof()];
        let u = solver.solve(&f).unwrap();
        let mut err = 0.0f64;
        for (n, x) in mesh.nodes.iter().enumerate() {
            let ex = [-nu * delta * x[0], -nu * delta * x[1], delta * x[2]];
            for d in 0..3 {
                err = err.max((u[dof(n, d)] - ex[d]).abs() / delta);
            }
        }
        let r = solver.reactions(&u, &f);
        let top = node_set_sum(mesh, "ZMAX", &r).unwrap();
        let bottom = node_set_sum(mesh, "ZMIN", &r).unwrap();
        let exact = e * delta; // E δ A / L, A = L = 1
        println!(
            "{kind:?}: enforced δ: max |u − u_exact|/δ = {err:.1e}, Σ R_z(top) = {:.9e} (exact {exact:.9e})",
            top[2]
        );
        assert!(err < 1e-12);
        assert!((top[2] - exact).abs() < 1e-10 * exact);
        assert!((bottom[2] + exact).abs() < 1e-10 * exact);
    }
}

#[test]
fn many_rhs_refactor_and_orderings_agree() {
    let b = cube(ElementKind::Hex20);
    let mesh = &b.mesh;
    let mut c = Constraints::new();
    for d in 0..3 {
        c.fix_node_set(mesh, "ZMIN", d, 0.0).unwrap();
    }
    let top = mesh.node_sets["ZMAX"].clone();
    let k = 5;
    let forces = Mat::from_fn(
        mesh.n_dof(),
        k,
        |i, j| if i == dof(top[j], j % 3) { 1.0e4 } else { 0.0 },
    );
    let mat = Isotropic::default();
    let amd = StaticSolver::new(
        mesh,
        &c,
        &mat,
        SolverOptions {
            ordering: Ordering::Amd,
        },
    )
    .unwrap();
    let many = amd.solve_many(forces.as_ref(), true).unwrap();
    let umax = many.norm_max();
    for j in 0..k {
        let f: Vec<f64> = forces.col(j).iter().copied().collect();
        let one = amd.solve(&f).unwrap();
        for i in 0..mesh.n_dof() {
            assert!((one[i] - many[(i, j)]).abs() < 1e-12 * umax);
        }
    }
    if cfg!(feature = "metis") {
        let nd = StaticSolver::new(
            mesh,
            &c,
            &mat,
            SolverOptions {
                ordering: Ordering::NestedDissection,
            },
        )
        .unwrap();
        let m2 = nd.solve_many(forces.as_ref(), true).unwrap();
        assert!((&m2 - &many).norm_max() < 1e-10 * umax);
    }
    let mut soft = amd;
    let half = Isotropic {
        youngs_modulus: 0.5 * mat.youngs_modulus,
        ..mat
    };
    soft.refactor(mesh, &half).unwrap();
    let m3 = soft.solve_many(forces.as_ref(), true).unwrap();
    assert!((&m3 - &(&many * faer::Scale(2.0))).norm_max() < 1e-10 * umax);
}

#[test]
fn a_free_body_is_not_positive_definite() {
    let b = cube(ElementKind::Hex8);
    let mut c = Constraints::new();
    c.fix_node_set(&b.mesh, "ZMIN", 2, 0.0).unwrap(); // x, y translations and z rotation free
    let r = StaticSolver::new(&b.mesh, &c, &Isotropic::default(), SolverOptions::default());
    assert!(matches!(r, Err(FemError::NotPositiveDefinite { .. })), "{r:?}");
}

#[test]
fn an_inverted_element_and_a_bad_material_are_named() {
    let mut b = cube(ElementKind::Hex20);
    // fold element 3 by swapping two of its opposite corners' positions
    let el = b.mesh.element(3).to_vec();
    b.mesh.nodes.swap(el[0], el[6]);
    let mut c = Constraints::new();
    for d in 0..3 {
        c.fix_node_set(&b.mesh, "ZMIN", d, 0.0).unwrap();
    }
    match StaticSolver::new(&b.mesh, &c, &Isotropic::default(), SolverOptions::default()) {
        Err(FemError::NonPositiveJacobian { element, .. }) => assert!(
            element == 3 || b.mesh.element(element).contains(&el[0]) || b.mesh.element(element).contains(&el[6])
        ),
        other => panic!("expected NonPositiveJacobian, got {other:?}"),
    }
    let good = cube(ElementKind::Hex8);
    let bad = Isotropic {
        youngs_modulus: 1.0,
        poisson_ratio: 0.5,
    };
    let mut c = Constraints::new();
    for d in 0..3 {
        c.fix_node_set(&good.mesh, "ZMIN", d, 0.0).unwrap();
    }
    assert!(matches!(
        StaticSolver::new(&good.mesh, &c, &bad, SolverOptions::default()),
        Err(FemError::InvalidMaterial { poisson_ratio, .. }) if poisson_ratio == 0.5
    ));
}
