//! The structured block: a tensor-product lattice of hexahedra over node
//! coordinates `xs × ys × zs` (any grading), the parent of every body mesh
//! (a body is this block with its nodes mapped, [`Block::map`]).
//!
//! Element (i, j, k) spans `[xs[i], xs[i+1]] × [ys[j], ys[j+1]] × [zs[k], zs[k+1]]`,
//! flat index `i + nx (j + ny k)`. A 20-node block's mid-edge nodes sit at the
//! mid-points of the edges. Node sets `XMIN`, `XMAX`, `YMIN`, `YMAX`, `ZMIN`,
//! `ZMAX` hold the nodes of the six faces.

use super::{ElementKind, Mesh};
use std::collections::BTreeMap;

/// A structured block mesh and its lattice, so that a generator can find the
/// node of lattice point (I, J, K) (twice the element index, plus one at a
/// mid-edge for 20-node elements).
#[derive(Clone, Debug)]
pub struct Block {
    /// the mesh
    pub mesh: Mesh,
    /// elements along x, y, z
    pub n: [usize; 3],
    /// lattice index → node index (`usize::MAX` where no node is, e.g. a
    /// face centre of a 20-node block); lattice size `(m·nx+1)(m·ny+1)(m·nz+1)`,
    /// m = 1 for 8-node and 2 for 20-node elements, I fastest
    pub lattice: Vec<usize>,
}

impl Block {
    /// The block over `xs × ys × zs` (each strictly increasing, ≥ 2 values).
    ///
    /// # Panics
    /// If a coordinate list has fewer than two values (the generators build
    /// the lists and check this first).
    pub fn new(kind: ElementKind, xs: &[f64], ys: &[f64], zs: &[f64]) -> Block {
        assert!(xs.len() >= 2 && ys.len() >= 2 && zs.len() >= 2);
        let n = [xs.len() - 1, ys.len() - 1, zs.len() - 1];
        let m = match kind {
            ElementKind::Hex8 => 1,
            ElementKind::Hex20 => 2,
        };
        let l = [m * n[0] + 1, m * n[1] + 1, m * n[2] + 1];
        let coord = |c: &[f64], i: usize| {
            if i.is_multiple_of(m) {
                c[i / m]
            } else {
                0.5 * (c[i / m] + c[i / m + 1])
            }
        };
        let mut lattice = vec![usize::MAX; l[0] * l[1] * l[2]];
        let mut nodes = Vec::new();
        for k in 0..l[2] {
            for j in 0..l[1] {
                for i in 0..l[0] {
                    let odd = (i % m != 0) as u8 + (j % m != 0) as u8 + (k % m != 0) as u8;
                    if odd <= 1 {
                        lattice[i + l[0] * (j + l[1] * k)] = nodes.len();
                        nodes.push([coord(xs, i), coord(ys, j), coord(zs, k)]);
                    }
                }
            }
        }
        let at = |i: usize, j: usize, k: usize| lattice[i + l[0] * (j + l[1] * k)];
        let mut connectivity = Vec::with_capacity(n[0] * n[1] * n[2] * kind.nodes());
        for k in 0..n[2] {
            for j in 0..n[1] {
                for i in 0..n[0] {
                    for p in kind.parent_nodes() {
                        // parent −1, 0, +1 → lattice offset 0, m/2, m
                        let o = |r: f64, base: usize| base * m + ((r + 1.0) * 0.5 * m as f64) as usize;
                        connectivity.push(at(o(p[0], i), o(p[1], j), o(p[2], k)));
                    }
                }
            }
        }
        let mut node_sets = BTreeMap::new();
        let face = |axis: usize, value: usize| -> Vec<usize> {
            let mut v: Vec<usize> = (0..l[2])
                .flat_map(|k| (0..l[1]).flat_map(move |j| (0..l[0]).map(move |i| [i, j, k])))
                .filter(|ijk| ijk[axis] == value)
                .map(|[i, j, k]| at(i, j, k))
                .filter(|&node| node != usize::MAX)
                .collect();
            v.sort_unstable();
            v
        };
        for (axis, (lo, hi)) in [("XMIN", "XMAX"), ("YMIN", "YMAX"), ("ZMIN", "ZMAX")]
            .into_iter()
            .enumerate()
        {
            node_sets.insert(lo.to_string(), face(axis, 0));
            node_sets.insert(hi.to_string(), face(axis, l[axis] - 1));
        }
        Block {
            mesh: Mesh {
                kind,
                nodes,
                connectivity,
                node_sets,
            },
            n,
            lattice,
        }
    }

    /// Maps every node by `f` (the block's coordinates are then parameters:
    /// arc length, lateral position, depth for the wheel and the rail).
    pub fn map(mut self, f: impl Fn([f64; 3]) -> [f64; 3]) -> Block {
        for p in &mut self.mesh.nodes {
            *p = f(*p);
        }
        self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_of_a_20_node_block() {
        // a 2 × 3 × 4 block: corner lattice 3·4·5 = 60 nodes, mid-edge nodes on
        // x-edges 2·4·5 = 40, y-edges 3·3·5 = 45, z-edges 3·4·4 = 48
        let b = Block::new(
            ElementKind::Hex20,
            &[0.0, 1.0, 2.0],
            &[0.0, 1.0, 2.0, 3.0],
            &[0.0, 1.0, 2.0, 3.0, 4.0],
        );
        assert_eq!(b.mesh.n_elements(), 24);
        assert_eq!(b.mesh.nodes.len(), 60 + 40 + 45 + 48);
        // every element's nodes sit at its parent positions mapped affinely
        for e in 0..b.mesh.n_elements() {
            let el = b.mesh.element(e);
            let lo = b.mesh.nodes[el[0]];
            for (a, p) in ElementKind::Hex20.parent_nodes().iter().enumerate() {
                let x = b.mesh.nodes[el[a]];
                for d in 0..3 {
                    assert_eq!(x[d], lo[d] + 0.5 * (p[d] + 1.0));
                }
            }
        }
        assert_eq!(b.mesh.node_sets["ZMAX"].len(), 3 * 4 + 2 * 4 + 3 * 3);
    }

    #[test]
    fn counts_of_an_8_node_block() {
        let b = Block::new(ElementKind::Hex8, &[0.0, 1.0], &[0.0, 2.0, 3.0], &[0.0, 1.0]);
        assert_eq!(b.mesh.n_elements(), 2);
        assert_eq!(b.mesh.nodes.len(), 12);
        assert_eq!(b.mesh.node_sets["YMIN"].len(), 4);
    }
}
