//! Lamé's thick-walled cylinder under internal pressure, plane strain.
//!
//! - source: Timoshenko & Goodier, *Theory of Elasticity*, 3rd ed., §28;
//!   plane strain (ε_z = 0): u_r(r) = (1 + ν) p a² / (E (b² − a²)) ·
//!   ((1 − 2ν) r + b²/r);
//! - goal: the radial displacement at every node converges at the rate of the
//!   element (Hex8 ~ h², Hex20 clearly faster), and so does the nodal hoop
//!   stress σ_θθ = p a² (1 + b²/r²) / (b² − a²);
//! - mesh: a quarter annulus a = 1 m ≤ r ≤ b = 2 m, 0 ≤ θ ≤ π/2, one element
//!   thick (0.1 m), `Block` in (r, θ, z) mapped to (r cos θ, r sin θ, z);
//!   n × 2n elements, n = 1, 2, 4, 8;
//! - boundary conditions: u_y = 0 on θ = 0, u_x = 0 on θ = π/2 (symmetry),
//!   u_z = 0 on both ends (plane strain), pressure p on r = a;
//! - parameters: E = 30e6 psi, ν = 0.3, p = 10 MPa.

use std::f64::consts::FRAC_PI_2;
use wheelrail_fem::constraint::dof;
use wheelrail_fem::load::{add_pressure, faces_on_node_set};
use wheelrail_fem::mesh::structured::Block;
use wheelrail_fem::mesh::ElementKind;
use wheelrail_fem::stress::nodal_stresses;
use wheelrail_fem::{Constraints, Isotropic, SolverOptions, StaticSolver};

const A: f64 = 1.0;
const B: f64 = 2.0;
const P: f64 = 10e6;

fn exact(mat: &Isotropic, r: f64) -> f64 {
    let (e, nu) = (mat.youngs_modulus, mat.poisson_ratio);
    (1.0 + nu) * P * A * A / (e * (B * B - A * A)) * ((1.0 - 2.0 * nu) * r + B * B / r)
}

/// Hoop stress σ_θθ(r) = p a² (1 + b²/r²) / (b² − a²) (Timoshenko & Goodier §28).
fn hoop(r: f64) -> f64 {
    P * A * A * (1.0 + B * B / (r * r)) / (B * B - A * A)
}

/// Max over nodes of |u_r − exact| / u_r(a), and of the nodal (extrapolated,
/// averaged) hoop stress |σ_θθ − exact| / p.
fn errors(kind: ElementKind, n: usize) -> (f64, f64) {
    let lin = |lo: f64, hi: f64, m: usize| {
        (0..=m)
            .map(|i| lo + (hi - lo) * i as f64 / m as f64)
            .collect::<Vec<_>>()
    };
    let b = Block::new(kind, &lin(A, B, n), &lin(0.0, FRAC_PI_2, 2 * n), &[0.0, 0.1])
        .map(|[r, t, z]| [r * t.cos(), r * t.sin(), z]);
    let mesh = &b.mesh;
    let mat = Isotropic::default();
    let mut c = Constraints::new();
    c.fix_node_set(mesh, "YMIN", 1, 0.0).unwrap();
    c.fix_node_set(mesh, "YMAX", 0, 0.0).unwrap();
    c.fix_node_set(mesh, "ZMIN", 2, 0.0).unwrap();
    c.fix_node_set(mesh, "ZMAX", 2, 0.0).unwrap();
    let mut f = vec![0.0; mesh.n_dof()];
    add_pressure(mesh, &faces_on_node_set(mesh, "XMIN").unwrap(), |_| P, &mut f);
    let solver = StaticSolver::new(mesh, &c, &mat, SolverOptions::default()).unwrap();
    let u = solver.solve(&f).unwrap();
    let scale = exact(&mat, A);
    let s = nodal_stresses(mesh, &mat, &u).unwrap();
    let (mut eu, mut es) = (0.0f64, 0.0f64);
    for (i, x) in mesh.nodes.iter().enumerate() {
        let r = x[0].hypot(x[1]);
        let (c, sn) = (x[0] / r, x[1] / r);
        let ur = u[dof(i, 0)] * c + u[dof(i, 1)] * sn;
        eu = eu.max((ur - exact(&mat, r)).abs() / scale);
        // σ_θθ = s² σxx + c² σyy − 2 s c σxy
        let st = sn * sn * s[i][0] + c * c * s[i][1] - 2.0 * sn * c * s[i][5];
        es = es.max((st - hoop(r)).abs() / P);
    }
    (eu, es)
}

#[test]
fn lame_cylinder_converges_at_the_element_rate() {
    let levels = [1, 2, 4, 8];
    let mut rates = Vec::new();
    let mut finest = Vec::new();
    for kind in [ElementKind::Hex8, ElementKind::Hex20] {
        let both: Vec<(f64, f64)> = levels.iter().map(|&n| errors(kind, n)).collect();
        let errs: Vec<f64> = both.iter().map(|e| e.0).collect();
        let serrs: Vec<f64> = both.iter().map(|e| e.1).collect();
        let r: Vec<f64> = errs.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
        for k in 0..levels.len() {
            let rate = if k == 0 {
                String::new()
            } else {
                format!(" (rate {:.2})", r[k - 1])
            };
            println!(
                "{kind:?} n = {} ({} × {} elements): max |u_r − exact|/u_r(a) = {:.3e}{rate}; nodal max |σθθ − exact|/p = {:.3e}",
                levels[k],
                levels[k],
                2 * levels[k],
                errs[k],
                serrs[k]
            );
        }
        assert!(
            errs.windows(2).all(|w| w[1] < w[0]),
            "{kind:?}: not converging {errs:?}"
        );
        assert!(
            serrs.windows(2).all(|w| w[1] < w[0]),
            "{kind:?}: stresses not converging {serrs:?}"
        );
        rates.push(*r.last().unwrap());
        finest.push(both[levels.len() - 1]);
    }
    let (r8, r20) = (rates[0], rates[1]);
    assert!(r8 > 1.7, "Hex8 rate {r8}");
    assert!(r20 > 2.7, "Hex20 rate {r20}");
    assert!(r20 > r8 + 0.7, "Hex20 rate {r20} not clearly above Hex8's {r8}");
    // Hex20 on the finest level is far better than Hex8 there, displacement and stress
    assert!(finest[1].0 < 0.01 * finest[0].0);
    assert!(finest[1].1 < 0.1 * finest[0].1);
}
