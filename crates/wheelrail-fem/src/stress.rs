//! Stresses: at the Gauss points of each element, extrapolated to the nodes
//! and averaged over the elements that share a node; von Mises and principal
//! stresses.
//!
//! Stress vectors are in the Voigt order of [`crate::material`]
//! (xx, yy, zz, yz, xz, xy) \[Pa\].
//!
//! Extrapolation (Zienkiewicz & Taylor vol. 1, §14.3; Hinton & Campbell,
//! Int. J. Numer. Meth. Eng. 8 (1974) 461): the Gauss-point values of an
//! element are interpolated by the tensor-product Lagrange polynomials through
//! the Gauss abscissas (trilinear through 2³ points for Hex8, triquadratic
//! through 3³ for Hex20) and that interpolant is evaluated at each node's
//! parent coordinates. It reproduces constant and linear stress fields
//! exactly.

use crate::element::gauss::{hex_rule, line_rule, points_per_direction};
use crate::element::shape::gradients;
use crate::element::stiffness::strain;
use crate::error::FemError;
use crate::material::Isotropic;
use crate::mesh::Mesh;
use rayon::prelude::*;

/// A stress 6-vector (xx, yy, zz, yz, xz, xy) \[Pa\].
pub type Stress = [f64; 6];

/// Stresses at the Gauss points of every element \[Pa\], element-major, in
/// the order of [`hex_rule`] (r fastest), for displacements `u` \[m\] (3 per node).
///
/// # Errors
/// [`FemError::NonPositiveJacobian`], [`FemError::InvalidMaterial`].
pub fn gauss_point_stresses(mesh: &Mesh, material: &Isotropic, u: &[f64]) -> Result<Vec<Vec<Stress>>, FemError> {
    material.validate()?;
    let d = material.d_matrix();
    let kind = mesh.kind;
    let rule = hex_rule(kind);
    (0..mesh.n_elements())
        .into_par_iter()
        .map(|e| {
            let el = mesh.element(e);
            let coords: Vec<[f64; 3]> = el.iter().map(|&n| mesh.nodes[n]).collect();
            let ue: Vec<f64> = el
                .iter()
                .flat_map(|&n| [u[3 * n], u[3 * n + 1], u[3 * n + 2]])
                .collect();
            rule.iter()
                .map(|gp| {
                    let g = gradients(kind, &coords, gp.parent, e)?;
                    let eps = strain(&g.dndx[..kind.nodes()], &ue);
                    let mut s = [0.0; 6];
                    for i in 0..6 {
                        s[i] = (0..6).map(|j| d[i][j] * eps[j]).sum();
                    }
                    Ok(s)
                })
                .collect()
        })
        .collect()
}

/// The weights that extrapolate Gauss-point values of an element to its
/// nodes: `w[node][gp]`.
pub fn extrapolation_weights(kind: crate::mesh::ElementKind) -> Vec<Vec<f64>> {
    let line = line_rule(points_per_direction(kind));
    let lagrange = |k: usize, x: f64| -> f64 {
        line.iter()
            .enumerate()
            .filter(|&(m, _)| m != k)
            .map(|(_, &(xm, _))| (x - xm) / (line[k].0 - xm))
            .product()
    };
    let n1 = line.len();
    kind.parent_nodes()
        .iter()
        .map(|p| {
            let mut w = Vec::with_capacity(n1 * n1 * n1);
            for k in 0..n1 {
                for j in 0..n1 {
                    for i in 0..n1 {
                        w.push(lagrange(i, p[0]) * lagrange(j, p[1]) * lagrange(k, p[2]));
                    }
                }
            }
            w
        })
        .collect()
}

/// Nodal stresses \[Pa\]: Gauss-point stresses extrapolated to each element's
/// nodes and averaged over the elements sharing the node.
///
/// # Errors
/// As [`gauss_point_stresses`].
pub fn nodal_stresses(mesh: &Mesh, material: &Isotropic, u: &[f64]) -> Result<Vec<Stress>, FemError> {
    let gp = gauss_point_stresses(mesh, material, u)?;
    let w = extrapolation_weights(mesh.kind);
    let mut sum = vec![[0.0; 6]; mesh.nodes.len()];
    let mut count = vec![0usize; mesh.nodes.len()];
    for (e, s_e) in gp.iter().enumerate() {
        for (a, &node) in mesh.element(e).iter().enumerate() {
            for (wg, s) in w[a].iter().zip(s_e) {
                for c in 0..6 {
                    sum[node][c] += wg * s[c];
                }
            }
            count[node] += 1;
        }
    }
    for (s, &c) in sum.iter_mut().zip(&count) {
        if c > 0 {
            for v in s.iter_mut() {
                *v /= c as f64;
            }
        }
    }
    Ok(sum)
}

/// The von Mises equivalent stress \[Pa\]:
/// √(½((σx−σy)² + (σy−σz)² + (σz−σx)²) + 3(τyz² + τxz² + τxy²)).
pub fn von_mises(s: &Stress) -> f64 {
    let [x, y, z, yz, xz, xy] = *s;
    (0.5 * ((x - y).powi(2) + (y - z).powi(2) + (z - x).powi(2)) + 3.0 * (yz * yz + xz * xz + xy * xy)).sqrt()
}

/// The principal stresses σ₁ ≥ σ₂ ≥ σ₃ \[Pa\]: eigenvalues of the symmetric
/// stress tensor by the trigonometric solution of the characteristic cubic
/// (O. K. Smith, "Eigenvalues of a symmetric 3 × 3 matrix", Comm. ACM 4
/// (1961) 168).
pub fn principal_stresses(s: &Stress) -> [f64; 3] {
    let [a, b, c, yz, xz, xy] = *s;
    let p1 = yz * yz + xz * xz + xy * xy;
    let q = (a + b + c) / 3.0;
    let p2 = (a - q).powi(2) + (b - q).powi(2) + (c - q).powi(2) + 2.0 * p1;
    if p2 == 0.0 {
        return [q; 3];
    }
    let p = (p2 / 6.0).sqrt();
    // B = (A − q I)/p, r = det(B)/2
    let (ba, bb, bc) = ((a - q) / p, (b - q) / p, (c - q) / p);
    let (byz, bxz, bxy) = (yz / p, xz / p, xy / p);
    let det = ba * (bb * bc - byz * byz) - bxy * (bxy * bc - byz * bxz) + bxz * (bxy * byz - bb * bxz);
    let r = (0.5 * det).clamp(-1.0, 1.0);
    let phi = r.acos() / 3.0;
    let e1 = q + 2.0 * p * phi.cos();
    let e3 = q + 2.0 * p * (phi + 2.0 * std::f64::consts::FRAC_PI_3).cos();
    [e1, 3.0 * q - e1 - e3, e3]
}

#[cfg(test)]
mod tests {
    use super::*;
    use faer::{Mat, Side};

    #[test]
    fn principal_stresses_match_a_dense_eigensolver() {
        // a fixed pseudo-random sequence of tensors, against faer's
        // self-adjoint eigenvalues
        let mut x = 0.123_f64;
        let mut next = || {
            x = (x * 3.7 + 0.31).fract();
            2.0 * x - 1.0
        };
        for case in 0..50 {
            let mut s = [0.0; 6];
            for v in s.iter_mut() {
                *v = next() * 1e8;
            }
            if case == 0 {
                s = [1e8, 1e8, 1e8, 0.0, 0.0, 0.0]; // hydrostatic
            }
            if case == 1 {
                s = [3e7, -2e7, 5e6, 0.0, 0.0, 0.0]; // diagonal
            }
            let m = Mat::from_fn(3, 3, |i, j| {
                let idx = [[0, 5, 4], [5, 1, 3], [4, 3, 2]];
                s[idx[i][j]]
            });
            let mut ev = m.self_adjoint_eigenvalues(Side::Lower).unwrap();
            ev.sort_by(|a, b| b.partial_cmp(a).unwrap());
            let p = principal_stresses(&s);
            for k in 0..3 {
                assert!((p[k] - ev[k]).abs() < 1e-6 * 1e8, "case {case}: {p:?} vs {ev:?}");
            }
        }
    }

    #[test]
    fn von_mises_of_uniaxial_and_pure_shear() {
        assert!((von_mises(&[2.0e8, 0.0, 0.0, 0.0, 0.0, 0.0]) - 2.0e8).abs() < 1e-6);
        // pure shear τ: √3 τ
        assert!((von_mises(&[0.0, 0.0, 0.0, 0.0, 0.0, 1.0e8]) - 3f64.sqrt() * 1.0e8).abs() < 1e-6);
        // hydrostatic: zero
        assert!(von_mises(&[5e7, 5e7, 5e7, 0.0, 0.0, 0.0]).abs() < 1e-8);
    }

    #[test]
    fn extrapolation_reproduces_linear_fields() {
        for kind in [crate::mesh::ElementKind::Hex8, crate::mesh::ElementKind::Hex20] {
            let f = |p: [f64; 3]| 1.0 + 2.0 * p[0] - 0.5 * p[1] + 0.25 * p[2];
            let vals: Vec<f64> = hex_rule(kind).iter().map(|g| f(g.parent)).collect();
            for (w, p) in extrapolation_weights(kind).iter().zip(kind.parent_nodes()) {
                let v: f64 = w.iter().zip(&vals).map(|(a, b)| a * b).sum();
                assert!((v - f(*p)).abs() < 1e-13);
            }
        }
    }
}
