//! Gauss–Legendre rules on the parent cube [−1, 1]³ and square [−1, 1]².
//!
//! Full integration (Zienkiewicz & Taylor, *The Finite Element Method*,
//! vol. 1, 6th ed., §6.8 and table 6.3; Bathe, *Finite Element Procedures*,
//! §5.5.5): 2 × 2 × 2 points for the 8-node hexahedron (exact for the
//! trilinear Bᵀ D B of an undistorted element), 3 × 3 × 3 for the 20-node
//! one. One-dimensional points and weights:
//!
//! ```text
//! n = 2:  ξ = ±1/√3,          w = 1
//! n = 3:  ξ = 0, ±√(3/5),     w = 8/9, 5/9
//! ```

use crate::mesh::ElementKind;

/// 1/√3.
const G2: f64 = 0.577_350_269_189_625_8;
/// √(3/5).
const G3: f64 = 0.774_596_669_241_483_4;

/// The one-dimensional rule with `n` ∈ {2, 3} points: (ξ, w) pairs, ascending ξ.
///
/// # Panics
/// For another `n`.
pub fn line_rule(n: usize) -> &'static [(f64, f64)] {
    const R2: [(f64, f64); 2] = [(-G2, 1.0), (G2, 1.0)];
    const R3: [(f64, f64); 3] = [(-G3, 5.0 / 9.0), (0.0, 8.0 / 9.0), (G3, 5.0 / 9.0)];
    match n {
        2 => &R2,
        3 => &R3,
        _ => panic!("Gauss rule with {n} points not tabulated"),
    }
}

/// Points per direction of the full rule of an element family.
pub fn points_per_direction(kind: ElementKind) -> usize {
    match kind {
        ElementKind::Hex8 => 2,
        ElementKind::Hex20 => 3,
    }
}

/// One integration point in parent coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GaussPoint {
    /// parent coordinates (r, s, t) (or (u, v, 0) on a face)
    pub parent: [f64; 3],
    /// weight (parent volume or area)
    pub weight: f64,
}

/// The full tensor-product rule on the cube, r fastest, then s, then t.
pub fn hex_rule(kind: ElementKind) -> Vec<GaussPoint> {
    let line = line_rule(points_per_direction(kind));
    let mut v = Vec::with_capacity(line.len().pow(3));
    for &(t, wt) in line {
        for &(s, ws) in line {
            for &(r, wr) in line {
                v.push(GaussPoint {
                    parent: [r, s, t],
                    weight: wr * ws * wt,
                });
            }
        }
    }
    v
}

/// The full tensor-product rule on the square (u fastest); `parent[2]` = 0.
pub fn quad_rule(kind: ElementKind) -> Vec<GaussPoint> {
    let line = line_rule(points_per_direction(kind));
    let mut v = Vec::with_capacity(line.len().pow(2));
    for &(s, ws) in line {
        for &(r, wr) in line {
            v.push(GaussPoint {
                parent: [r, s, 0.0],
                weight: wr * ws,
            });
        }
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rules_integrate_monomials_exactly() {
        // ∫_{-1}^{1} ξ^k dξ = 2/(k+1) for even k, 0 for odd; an n-point rule is
        // exact up to degree 2n − 1
        for n in [2, 3] {
            for k in 0..2 * n {
                let q: f64 = line_rule(n).iter().map(|&(x, w)| w * x.powi(k as i32)).sum();
                let exact = if k % 2 == 0 { 2.0 / (k as f64 + 1.0) } else { 0.0 };
                assert!((q - exact).abs() < 1e-15, "n {n} k {k}: {q} vs {exact}");
            }
        }
        for kind in [ElementKind::Hex8, ElementKind::Hex20] {
            let w: f64 = hex_rule(kind).iter().map(|g| g.weight).sum();
            assert!((w - 8.0).abs() < 1e-14);
            let w: f64 = quad_rule(kind).iter().map(|g| g.weight).sum();
            assert!((w - 4.0).abs() < 1e-14);
        }
    }
}
