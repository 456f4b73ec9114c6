//! Element stiffness K_e = ∫ Bᵀ D B dV and the element strain energy.
//!
//! DOF order within an element: 3a + i for node a (module node order) and
//! direction i ∈ {x, y, z}. With gₐ = ∇Nₐ, the strain–displacement block of
//! node a in the Voigt order of [`crate::material`] is (Bathe, §5.3.1,
//! eq. 5.29; Hughes, §3.9)
//!
//! ```text
//!       ⎡gx 0  0 ⎤ xx
//!       ⎢0  gy 0 ⎥ yy
//! Bₐ =  ⎢0  0  gz⎥ zz
//!       ⎢0  gz gy⎥ yz
//!       ⎢gz 0  gx⎥ xz
//!       ⎣gy gx 0 ⎦ xy
//! ```
//!
//! and K_ab = Σ_gp Bₐᵀ D B_b det J w, integrated with the full rule of
//! [`super::gauss`].

use super::gauss::hex_rule;
use super::shape::{gradients, MAX_NODES};
use crate::error::FemError;
use crate::material::Isotropic;
use crate::mesh::ElementKind;

/// Engineering strain ε = B u (Voigt order) from spatial gradients `dndx`
/// and element displacements `u` (3 per node) \[-\].
pub fn strain(dndx: &[[f64; 3]], u: &[f64]) -> [f64; 6] {
    let mut e = [0.0; 6];
    for (a, g) in dndx.iter().enumerate() {
        let (ux, uy, uz) = (u[3 * a], u[3 * a + 1], u[3 * a + 2]);
        e[0] += g[0] * ux;
        e[1] += g[1] * uy;
        e[2] += g[2] * uz;
        e[3] += g[2] * uy + g[1] * uz;
        e[4] += g[2] * ux + g[0] * uz;
        e[5] += g[1] * ux + g[0] * uy;
    }
    e
}

/// The element stiffness \[N/m\], `(3n)²` values row-major in the element
/// DOF order, for node coordinates `coords` \[m\] and constitutive matrix `d`
/// \[Pa\]; `element` names the element in an error.
///
/// # Errors
/// [`FemError::NonPositiveJacobian`] at a Gauss point with det J ≤ 0.
pub fn element_stiffness(
    kind: ElementKind,
    coords: &[[f64; 3]],
    d: &[[f64; 6]; 6],
    element: usize,
) -> Result<Vec<f64>, FemError> {
    let nn = kind.nodes();
    let nd = 3 * nn;
    let mut k = vec![0.0; nd * nd];
    let mut db = [[[0.0; 3]; 6]; MAX_NODES]; // D B_b w detJ, per node b: 6 × 3
    for gp in hex_rule(kind) {
        let g = gradients(kind, coords, gp.parent, element)?;
        let w = gp.weight * g.det;
        for b in 0..nn {
            let [gx, gy, gz] = g.dndx[b];
            // columns of B_b (6-vectors) for directions x, y, z
            let cols = [
                [gx, 0.0, 0.0, 0.0, gz, gy],
                [0.0, gy, 0.0, gz, 0.0, gx],
                [0.0, 0.0, gz, gy, gx, 0.0],
            ];
            for (r, drow) in d.iter().enumerate() {
                for (j, c) in cols.iter().enumerate() {
                    db[b][r][j] = w * (0..6).map(|m| drow[m] * c[m]).sum::<f64>();
                }
            }
        }
        for a in 0..nn {
            let [gx, gy, gz] = g.dndx[a];
            for b in a..nn {
                let m = &db[b];
                // rows of Bₐᵀ (D B_b): Bₐᵀ row x = (gx,0,0,0,gz,gy) etc.
                for j in 0..3 {
                    let kx = gx * m[0][j] + gz * m[4][j] + gy * m[5][j];
                    let ky = gy * m[1][j] + gz * m[3][j] + gx * m[5][j];
                    let kz = gz * m[2][j] + gy * m[3][j] + gx * m[4][j];
                    k[(3 * a) * nd + 3 * b + j] += kx;
                    k[(3 * a + 1) * nd + 3 * b + j] += ky;
                    k[(3 * a + 2) * nd + 3 * b + j] += kz;
                }
            }
        }
    }
    // mirror the upper node blocks into the lower ones
    for a in 0..nn {
        for b in 0..a {
            for i in 0..3 {
                for j in 0..3 {
                    k[(3 * a + i) * nd + 3 * b + j] = k[(3 * b + j) * nd + 3 * a + i];
                }
            }
        }
    }
    Ok(k)
}

/// The strain energy W = ∫ ½ σ : ε dV \[J\] of element displacements `u`
/// \[m\], computed from the displacement gradient and Lamé's form
/// σ = λ tr(ε) I + 2 μ ε — independently of B and D, so that the stiffness
/// can be checked against its derivatives.
///
/// # Errors
/// [`FemError::NonPositiveJacobian`] at a Gauss point with det J ≤ 0.
pub fn strain_energy(
    kind: ElementKind,
    coords: &[[f64; 3]],
    material: &Isotropic,
    u: &[f64],
    element: usize,
) -> Result<f64, FemError> {
    let (lambda, mu) = material.lame();
    let mut w = 0.0;
    for gp in hex_rule(kind) {
        let g = gradients(kind, coords, gp.parent, element)?;
        // H[i][j] = ∂uᵢ/∂xⱼ
        let mut h = [[0.0; 3]; 3];
        for a in 0..kind.nodes() {
            for i in 0..3 {
                for j in 0..3 {
                    h[i][j] += u[3 * a + i] * g.dndx[a][j];
                }
            }
        }
        let mut eps = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                eps[i][j] = 0.5 * (h[i][j] + h[j][i]);
            }
        }
        let tr = eps[0][0] + eps[1][1] + eps[2][2];
        let mut se = 0.0;
        for i in 0..3 {
            for j in 0..3 {
                let sigma = 2.0 * mu * eps[i][j] + if i == j { lambda * tr } else { 0.0 };
                se += sigma * eps[i][j];
            }
        }
        w += 0.5 * se * gp.weight * g.det;
    }
    Ok(w)
}
