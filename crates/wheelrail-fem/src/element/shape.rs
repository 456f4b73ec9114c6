//! Shape functions, their parent derivatives, and the Jacobian of the
//! isoparametric map, in the crate's VTK node order (see [`crate::mesh`]).
//!
//! With (rᵢ, sᵢ, tᵢ) the parent coordinates of node i (Zienkiewicz & Taylor,
//! vol. 1, 6th ed., §6.5, eqs. 6.38–6.40; Hughes, *The Finite Element
//! Method*, §3.6):
//!
//! ```text
//! 8 nodes:   Nᵢ = (1 + r rᵢ)(1 + s sᵢ)(1 + t tᵢ) / 8
//! 20 nodes (serendipity):
//!   corner   Nᵢ = (1 + r rᵢ)(1 + s sᵢ)(1 + t tᵢ)(r rᵢ + s sᵢ + t tᵢ − 2) / 8
//!   rᵢ = 0   Nᵢ = (1 − r²)(1 + s sᵢ)(1 + t tᵢ) / 4      (and cyclically)
//! ```
//!
//! The Jacobian is J = ∂x/∂ξ, `J[i][j] = Σₐ xₐ,ᵢ ∂Nₐ/∂ξⱼ`, and the spatial
//! gradients are ∂Nₐ/∂xᵢ = Σⱼ (J⁻¹)ⱼᵢ ∂Nₐ/∂ξⱼ.

use crate::error::FemError;
use crate::mesh::ElementKind;

/// The most nodes an element has (20).
pub const MAX_NODES: usize = 20;

/// Shape function values and parent derivatives at one parent point; only
/// the first `kind.nodes()` entries are meaningful.
#[derive(Clone, Copy, Debug)]
pub struct Shape {
    /// Nₐ
    pub n: [f64; MAX_NODES],
    /// ∂Nₐ/∂(r, s, t)
    pub dn: [[f64; 3]; MAX_NODES],
}

/// Shape functions and parent derivatives of `kind` at parent point `p`.
pub fn shape(kind: ElementKind, p: [f64; 3]) -> Shape {
    let mut out = Shape {
        n: [0.0; MAX_NODES],
        dn: [[0.0; 3]; MAX_NODES],
    };
    let [r, s, t] = p;
    for (a, q) in kind.parent_nodes().iter().enumerate() {
        let [ri, si, ti] = *q;
        let (ar, bs, ct) = (1.0 + r * ri, 1.0 + s * si, 1.0 + t * ti);
        match kind {
            ElementKind::Hex8 => {
                out.n[a] = 0.125 * ar * bs * ct;
                out.dn[a] = [0.125 * ri * bs * ct, 0.125 * si * ar * ct, 0.125 * ti * ar * bs];
            }
            ElementKind::Hex20 => {
                if ri != 0.0 && si != 0.0 && ti != 0.0 {
                    let q = r * ri + s * si + t * ti - 2.0;
                    out.n[a] = 0.125 * ar * bs * ct * q;
                    out.dn[a] = [
                        0.125 * ri * bs * ct * (q + ar),
                        0.125 * si * ar * ct * (q + bs),
                        0.125 * ti * ar * bs * (q + ct),
                    ];
                } else if ri == 0.0 {
                    out.n[a] = 0.25 * (1.0 - r * r) * bs * ct;
                    out.dn[a] = [
                        -0.5 * r * bs * ct,
                        0.25 * (1.0 - r * r) * si * ct,
                        0.25 * (1.0 - r * r) * bs * ti,
                    ];
                } else if si == 0.0 {
                    out.n[a] = 0.25 * (1.0 - s * s) * ar * ct;
                    out.dn[a] = [
                        0.25 * (1.0 - s * s) * ri * ct,
                        -0.5 * s * ar * ct,
                        0.25 * (1.0 - s * s) * ar * ti,
                    ];
                } else {
                    out.n[a] = 0.25 * (1.0 - t * t) * ar * bs;
                    out.dn[a] = [
                        0.25 * (1.0 - t * t) * ri * bs,
                        0.25 * (1.0 - t * t) * ar * si,
                        -0.5 * t * ar * bs,
                    ];
                }
            }
        }
    }
    out
}

/// The Jacobian J = ∂x/∂ξ of the element with node coordinates `coords` \[m\].
pub fn jacobian(coords: &[[f64; 3]], dn: &[[f64; 3]]) -> [[f64; 3]; 3] {
    let mut j = [[0.0; 3]; 3];
    for (x, d) in coords.iter().zip(dn) {
        for i in 0..3 {
            for k in 0..3 {
                j[i][k] += x[i] * d[k];
            }
        }
    }
    j
}

/// Determinant and inverse of a 3 × 3 matrix (the inverse is meaningless
/// when the determinant is 0).
pub fn det_inv(m: &[[f64; 3]; 3]) -> (f64, [[f64; 3]; 3]) {
    let c = [
        [
            m[1][1] * m[2][2] - m[1][2] * m[2][1],
            m[0][2] * m[2][1] - m[0][1] * m[2][2],
            m[0][1] * m[1][2] - m[0][2] * m[1][1],
        ],
        [
            m[1][2] * m[2][0] - m[1][0] * m[2][2],
            m[0][0] * m[2][2] - m[0][2] * m[2][0],
            m[0][2] * m[1][0] - m[0][0] * m[1][2],
        ],
        [
            m[1][0] * m[2][1] - m[1][1] * m[2][0],
            m[0][1] * m[2][0] - m[0][0] * m[2][1],
            m[0][0] * m[1][1] - m[0][1] * m[1][0],
        ],
    ];
    let det = m[0][0] * c[0][0] + m[0][1] * c[1][0] + m[0][2] * c[2][0];
    let mut inv = [[0.0; 3]; 3];
    for i in 0..3 {
        for k in 0..3 {
            inv[i][k] = c[i][k] / det;
        }
    }
    (det, inv)
}

/// Spatial shape-function gradients at one point of an element.
#[derive(Clone, Copy, Debug)]
pub struct Gradients {
    /// shape functions and parent derivatives
    pub shape: Shape,
    /// ∂Nₐ/∂(x, y, z) \[1/m\]
    pub dndx: [[f64; 3]; MAX_NODES],
    /// det J \[m³ per unit parent volume\]
    pub det: f64,
}

/// Spatial gradients of element `element` (index used in the error) with
/// node coordinates `coords` at parent point `p`.
///
/// # Errors
/// [`FemError::NonPositiveJacobian`] where det J ≤ 0.
pub fn gradients(kind: ElementKind, coords: &[[f64; 3]], p: [f64; 3], element: usize) -> Result<Gradients, FemError> {
    let sh = shape(kind, p);
    let nn = kind.nodes();
    let j = jacobian(coords, &sh.dn[..nn]);
    let (det, inv) = det_inv(&j);
    if det.is_nan() || det <= 0.0 {
        return Err(FemError::NonPositiveJacobian { element, det, point: p });
    }
    let mut dndx = [[0.0; 3]; MAX_NODES];
    for a in 0..nn {
        for i in 0..3 {
            dndx[a][i] = (0..3).map(|k| inv[k][i] * sh.dn[a][k]).sum();
        }
    }
    Ok(Gradients { shape: sh, dndx, det })
}

#[cfg(test)]
mod tests {
    use super::*;

    const KINDS: [ElementKind; 2] = [ElementKind::Hex8, ElementKind::Hex20];

    #[test]
    fn kronecker_delta_at_nodes_and_partition_of_unity() {
        for kind in KINDS {
            let nn = kind.nodes();
            for (b, q) in kind.parent_nodes().iter().enumerate() {
                let sh = shape(kind, *q);
                for a in 0..nn {
                    let expect = if a == b { 1.0 } else { 0.0 };
                    assert!((sh.n[a] - expect).abs() < 1e-15, "{kind:?} N{a} at node {b}");
                }
            }
            for p in [[0.3, -0.7, 0.1], [0.0, 0.0, 0.0], [-0.9, 0.95, 0.4]] {
                let sh = shape(kind, p);
                assert!((sh.n[..nn].iter().sum::<f64>() - 1.0).abs() < 1e-15);
                for k in 0..3 {
                    assert!(sh.dn[..nn].iter().map(|d| d[k]).sum::<f64>().abs() < 1e-14);
                }
            }
        }
    }

    #[test]
    fn derivatives_match_central_differences() {
        let h = 1e-6;
        for kind in KINDS {
            let p = [0.31, -0.47, 0.83];
            let sh = shape(kind, p);
            for k in 0..3 {
                let (mut pp, mut pm) = (p, p);
                pp[k] += h;
                pm[k] -= h;
                let (sp, sm) = (shape(kind, pp), shape(kind, pm));
                for a in 0..kind.nodes() {
                    let fd = (sp.n[a] - sm.n[a]) / (2.0 * h);
                    assert!(
                        (fd - sh.dn[a][k]).abs() < 1e-9,
                        "{kind:?} dN{a}/dξ{k}: {fd} vs {}",
                        sh.dn[a][k]
                    );
                }
            }
        }
    }

    #[test]
    fn quadratic_completeness_of_the_serendipity_element() {
        // the 20-node element interpolates every monomial of the serendipity
        // space exactly, among them r², r s, r² s (not r² s² or r s t)
        let kind = ElementKind::Hex20;
        let fs: [fn([f64; 3]) -> f64; 4] = [|p| p[0] * p[0], |p| p[0] * p[1], |p| p[0] * p[0] * p[1], |p| 1.0 + p[2]];
        for f in fs {
            let p = [0.2, -0.6, 0.45];
            let sh = shape(kind, p);
            let v: f64 = kind
                .parent_nodes()
                .iter()
                .enumerate()
                .map(|(a, q)| sh.n[a] * f(*q))
                .sum();
            assert!((v - f(p)).abs() < 1e-14);
        }
    }

    #[test]
    fn inverted_element_is_named() {
        let kind = ElementKind::Hex8;
        // mirror the unit cube in x: det J < 0
        let coords: Vec<[f64; 3]> = kind.parent_nodes().iter().map(|q| [-q[0], q[1], q[2]]).collect();
        match gradients(kind, &coords, [0.0; 3], 7) {
            Err(FemError::NonPositiveJacobian { element, det, .. }) => {
                assert_eq!(element, 7);
                assert!((det + 1.0).abs() < 1e-15);
            }
            other => panic!("expected NonPositiveJacobian, got {other:?}"),
        }
    }
}
