//! Assembly of the global stiffness into a fixed sparsity pattern, and its
//! reduction onto the unknowns left by the constraints.
//!
//! Two stages, so that a new material refills values without redoing any
//! structure:
//!
//! 1. **Symbolic** ([`Pattern::new`]): the upper triangle (row ≤ column) of
//!    the global K in compressed sparse columns, from the node adjacency of
//!    the connectivity. Rows sorted in each column.
//! 2. **Numeric** ([`Pattern::assemble`]): element matrices computed in
//!    parallel (`rayon`), in chunks, each scattered into the fixed pattern
//!    (a binary search per column: the "triplets" land on their slot).
//!
//! [`Reduction`] maps the global pattern onto the reduced system Tᵀ K T of
//! [`crate::constraint`] (only free DOFs enter; the DOFs of a tied set add
//! onto one row and column), again once as structure and per material as a
//! scatter of values.

use crate::constraint::{DofMap, DofState};
use crate::element::element_stiffness;
use crate::error::FemError;
use crate::material::Isotropic;
use crate::mesh::Mesh;
use rayon::prelude::*;

/// An upper-triangular CSC pattern (row ≤ column), rows sorted per column.
#[derive(Clone, Debug, PartialEq)]
pub struct Pattern {
    /// matrix order
    pub n: usize,
    /// column start offsets, length n + 1
    pub col_ptr: Vec<usize>,
    /// row indices
    pub row_idx: Vec<usize>,
}

impl Pattern {
    /// The pattern of the global stiffness of `mesh` (3 DOFs per node):
    /// DOFs of two nodes couple when an element holds both.
    pub fn new(mesh: &Mesh) -> Pattern {
        let nn = mesh.nodes.len();
        let adj = node_adjacency(mesh);
        let mut col_ptr = Vec::with_capacity(3 * nn + 1);
        let mut row_idx = Vec::new();
        col_ptr.push(0);
        for node in 0..nn {
            let nbrs = &adj[node];
            for c in 0..3 {
                for &m in nbrs {
                    if m < node {
                        row_idx.extend([3 * m, 3 * m + 1, 3 * m + 2]);
                    } else if m == node {
                        row_idx.extend((0..=c).map(|d| 3 * m + d));
                    }
                }
                col_ptr.push(row_idx.len());
            }
        }
        Pattern {
            n: 3 * nn,
            col_ptr,
            row_idx,
        }
    }

    /// Number of stored entries.
    pub fn nnz(&self) -> usize {
        self.row_idx.len()
    }

    /// The slot of entry (row, col), row ≤ col, if stored.
    pub fn slot(&self, row: usize, col: usize) -> Option<usize> {
        let (a, b) = (self.col_ptr[col], self.col_ptr[col + 1]);
        self.row_idx[a..b].binary_search(&row).ok().map(|k| a + k)
    }

    /// The global stiffness values \[N/m\] in this pattern (which must be
    /// `Pattern::new(mesh)`), element matrices computed in parallel.
    ///
    /// # Errors
    /// [`FemError::InvalidMaterial`], [`FemError::NonPositiveJacobian`].
    pub fn assemble(&self, mesh: &Mesh, material: &Isotropic) -> Result<Vec<f64>, FemError> {
        material.validate()?;
        let d = material.d_matrix();
        let kind = mesh.kind;
        let nn = kind.nodes();
        let nd = 3 * nn;
        let mut values = vec![0.0; self.nnz()];
        const CHUNK: usize = 512;
        let n_el = mesh.n_elements();
        for start in (0..n_el).step_by(CHUNK) {
            let end = (start + CHUNK).min(n_el);
            let kes: Vec<Vec<f64>> = (start..end)
                .into_par_iter()
                .map(|e| {
                    let coords: Vec<[f64; 3]> = mesh.element(e).iter().map(|&n| mesh.nodes[n]).collect();
                    element_stiffness(kind, &coords, &d, e)
                })
                .collect::<Result<_, _>>()?;
            for (e, ke) in (start..end).zip(&kes) {
                let el = mesh.element(e);
                for a in 0..nd {
                    let ga = 3 * el[a / 3] + a % 3;
                    for b in 0..nd {
                        let gb = 3 * el[b / 3] + b % 3;
                        if ga <= gb {
                            // each (ga, gb) pair of the element's upper triangle once
                            let slot = self.slot(ga, gb).expect("entry of the pattern");
                            values[slot] += ke[a * nd + b];
                        }
                    }
                }
            }
        }
        Ok(values)
    }

    /// y = K x for the symmetric matrix whose upper triangle `values` holds.
    pub fn sym_matvec(&self, values: &[f64], x: &[f64]) -> Vec<f64> {
        let mut y = vec![0.0; self.n];
        for j in 0..self.n {
            let mut yj = 0.0;
            for k in self.col_ptr[j]..self.col_ptr[j + 1] {
                let i = self.row_idx[k];
                let v = values[k];
                yj += v * x[i];
                if i != j {
                    y[i] += v * x[j];
                }
            }
            y[j] += yj;
        }
        y
    }
}

/// For each node, the sorted nodes sharing an element with it (itself included).
pub fn node_adjacency(mesh: &Mesh) -> Vec<Vec<usize>> {
    let nn = mesh.nodes.len();
    // node → elements (CSR)
    let mut count = vec![0usize; nn + 1];
    for &n in &mesh.connectivity {
        count[n + 1] += 1;
    }
    for i in 0..nn {
        count[i + 1] += count[i];
    }
    let mut fill = count.clone();
    let mut elems = vec![0usize; mesh.connectivity.len()];
    let npe = mesh.kind.nodes();
    for (k, &n) in mesh.connectivity.iter().enumerate() {
        elems[fill[n]] = k / npe;
        fill[n] += 1;
    }
    (0..nn)
        .into_par_iter()
        .map(|node| {
            let mut v: Vec<usize> = elems[count[node]..count[node + 1]]
                .iter()
                .flat_map(|&e| mesh.element(e).iter().copied())
                .collect();
            v.sort_unstable();
            v.dedup();
            v
        })
        .collect()
}

/// The structure of the reduced stiffness Tᵀ K T and the scatter from the
/// global pattern onto it.
#[derive(Clone, Debug, PartialEq)]
pub struct Reduction {
    /// the reduced pattern (order `DofMap::n_free`)
    pub pattern: Pattern,
    /// per global entry, its reduced slot (`usize::MAX`: a fixed DOF is in it)
    pub scatter: Vec<usize>,
}

impl Reduction {
    /// The reduced structure of `global` under `map`.
    pub fn new(global: &Pattern, map: &DofMap) -> Reduction {
        let n = map.n_free;
        let mut cols: Vec<Vec<usize>> = vec![Vec::new(); n];
        let pair = |i: usize, j: usize| match (map.state[i], map.state[j]) {
            (DofState::Free(a), DofState::Free(b)) => Some((a.min(b), a.max(b))),
            _ => None,
        };
        for j in 0..global.n {
            for &i in &global.row_idx[global.col_ptr[j]..global.col_ptr[j + 1]] {
                if let Some((a, b)) = pair(i, j) {
                    cols[b].push(a);
                }
            }
        }
        let mut col_ptr = Vec::with_capacity(n + 1);
        col_ptr.push(0);
        let mut row_idx = Vec::new();
        for c in cols.iter_mut() {
            c.sort_unstable();
            c.dedup();
            row_idx.extend_from_slice(c);
            col_ptr.push(row_idx.len());
            *c = Vec::new();
        }
        let pattern = Pattern { n, col_ptr, row_idx };
        let mut scatter = vec![usize::MAX; global.nnz()];
        for j in 0..global.n {
            for k in global.col_ptr[j]..global.col_ptr[j + 1] {
                if let Some((a, b)) = pair(global.row_idx[k], j) {
                    scatter[k] = pattern.slot(a, b).expect("reduced entry");
                }
            }
        }
        Reduction { pattern, scatter }
    }

    /// The reduced values from the global ones. An off-diagonal global entry
    /// (i, j) whose two DOFs share one unknown adds twice onto its diagonal
    /// (it stands for both K_ij and K_ji).
    pub fn reduce(&self, global: &Pattern, map: &DofMap, values: &[f64]) -> Vec<f64> {
        let mut out = vec![0.0; self.pattern.nnz()];
        for j in 0..global.n {
            for k in global.col_ptr[j]..global.col_ptr[j + 1] {
                let s = self.scatter[k];
                if s != usize::MAX {
                    let i = global.row_idx[k];
                    let tied = i != j && map.state[i] == map.state[j];
                    out[s] += if tied { 2.0 * values[k] } else { values[k] };
                }
            }
        }
        out
    }
}
