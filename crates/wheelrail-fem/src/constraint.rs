//! Constraints on DOFs and the map from the mesh's DOFs to the unknowns of
//! the reduced system.
//!
//! Global DOF numbering: `3 · node + direction` (direction 0, 1, 2 = x, y, z).
//!
//! Two kinds of constraint (the thesis' boundary conditions, Moas 1987
//! §4.2: fixed faces, and the rail base RBOT where "all nodes have the same
//! vertical displacement, one node active, the load P applied to it"):
//!
//! - **fixed** DOFs, uᵢ = value (zero for a support, non-zero for an
//!   enforced displacement);
//! - **tied** DOFs, a set of DOFs that share one unknown. Tied sets that
//!   share a DOF merge; a tied set with a fixed DOF is fixed as a whole.
//!
//! With T the 0/1 matrix that sends the reduced unknowns ũ to the free DOFs
//! (one 1 per row) and u_c the enforced values, u = T ũ + u_c and the reduced
//! system is Tᵀ K T ũ = Tᵀ (f − K u_c): symmetric positive definite when no
//! rigid motion is left free. A force on any DOF of a tied set acts on the
//! shared unknown.

use crate::error::FemError;
use crate::mesh::Mesh;

/// The global DOF of `node` in `direction` (0, 1, 2 = x, y, z).
pub fn dof(node: usize, direction: usize) -> usize {
    3 * node + direction
}

/// One fixed DOF.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FixedDof {
    /// global DOF index
    pub dof: usize,
    /// enforced displacement \[m\]
    pub value: f64,
}

/// The constraints of a static problem.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Constraints {
    /// fixed DOFs with their enforced displacements
    pub fixed: Vec<FixedDof>,
    /// sets of DOFs that share one unknown
    pub tied: Vec<Vec<usize>>,
}

impl Constraints {
    /// No constraint.
    pub fn new() -> Self {
        Self::default()
    }

    /// Fixes `dof` to `value` \[m\].
    pub fn fix(&mut self, dof: usize, value: f64) -> &mut Self {
        self.fixed.push(FixedDof { dof, value });
        self
    }

    /// Fixes `direction` of every node of the set `name` to `value` \[m\].
    ///
    /// # Errors
    /// [`FemError::UnknownNodeSet`].
    pub fn fix_node_set(
        &mut self,
        mesh: &Mesh,
        name: &str,
        direction: usize,
        value: f64,
    ) -> Result<&mut Self, FemError> {
        for &n in node_set(mesh, name)? {
            self.fix(dof(n, direction), value);
        }
        Ok(self)
    }

    /// Fixes all three directions of `nodes` to the displacement field
    /// `field(x)` \[m\] at each node's position.
    pub fn fix_field(&mut self, mesh: &Mesh, nodes: &[usize], field: impl Fn([f64; 3]) -> [f64; 3]) -> &mut Self {
        for &n in nodes {
            let u = field(mesh.nodes[n]);
            for (d, v) in u.into_iter().enumerate() {
                self.fix(dof(n, d), v);
            }
        }
        self
    }

    /// Ties `dofs` to one unknown.
    pub fn tie(&mut self, dofs: Vec<usize>) -> &mut Self {
        self.tied.push(dofs);
        self
    }

    /// Ties `direction` of every node of the set `name` to one unknown (the
    /// thesis' RBOT) and returns the DOF of the set's first node, the
    /// "active" one where the set's load may be applied.
    ///
    /// # Errors
    /// [`FemError::UnknownNodeSet`] (or an empty set, reported the same way).
    pub fn tie_node_set(&mut self, mesh: &Mesh, name: &str, direction: usize) -> Result<usize, FemError> {
        let nodes = node_set(mesh, name)?;
        let first = *nodes
            .first()
            .ok_or_else(|| FemError::UnknownNodeSet { name: name.to_string() })?;
        self.tie(nodes.iter().map(|&n| dof(n, direction)).collect());
        Ok(dof(first, direction))
    }
}

/// The nodes of the set `name`.
///
/// # Errors
/// [`FemError::UnknownNodeSet`].
pub fn node_set<'m>(mesh: &'m Mesh, name: &str) -> Result<&'m [usize], FemError> {
    mesh.node_sets
        .get(name)
        .map(|v| v.as_slice())
        .ok_or_else(|| FemError::UnknownNodeSet { name: name.to_string() })
}

/// What a global DOF is in the reduced system.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum DofState {
    /// reduced unknown number
    Free(usize),
    /// enforced displacement \[m\]
    Fixed(f64),
}

/// The map global DOF → reduced unknown or enforced value.
#[derive(Clone, Debug, PartialEq)]
pub struct DofMap {
    /// state of each global DOF
    pub state: Vec<DofState>,
    /// number of reduced unknowns
    pub n_free: usize,
}

impl DofMap {
    /// The map for `n_dof` DOFs under `constraints`. Unknowns are numbered
    /// in the order of their smallest global DOF.
    ///
    /// # Errors
    /// [`FemError::DofOutOfRange`], [`FemError::ConflictingConstraint`] (two
    /// different values on one DOF or one tied set).
    pub fn new(n_dof: usize, constraints: &Constraints) -> Result<Self, FemError> {
        let check = |d: usize| {
            if d < n_dof {
                Ok(d)
            } else {
                Err(FemError::DofOutOfRange { dof: d, n_dof })
            }
        };
        // union–find over the tied sets
        let mut parent: Vec<usize> = (0..n_dof).collect();
        fn root(parent: &mut [usize], mut i: usize) -> usize {
            while parent[i] != i {
                parent[i] = parent[parent[i]];
                i = parent[i];
            }
            i
        }
        for set in &constraints.tied {
            if let Some((&first, rest)) = set.split_first() {
                let mut r0 = root(&mut parent, check(first)?);
                for &d in rest {
                    let r = root(&mut parent, check(d)?);
                    // the smaller index stays the root
                    let (lo, hi) = if r < r0 { (r, r0) } else { (r0, r) };
                    parent[hi] = lo;
                    r0 = lo;
                }
            }
        }
        let mut fixed_of_root: Vec<Option<f64>> = vec![None; n_dof];
        for f in &constraints.fixed {
            let r = root(&mut parent, check(f.dof)?);
            match fixed_of_root[r] {
                Some(v) if v != f.value => {
                    return Err(FemError::ConflictingConstraint {
                        dof: f.dof,
                        first: v,
                        second: f.value,
                    })
                }
                _ => fixed_of_root[r] = Some(f.value),
            }
        }
        let mut number = vec![usize::MAX; n_dof];
        let mut state = Vec::with_capacity(n_dof);
        let mut n_free = 0;
        for d in 0..n_dof {
            let r = root(&mut parent, d);
            state.push(match fixed_of_root[r] {
                Some(v) => DofState::Fixed(v),
                None => {
                    if number[r] == usize::MAX {
                        number[r] = n_free;
                        n_free += 1;
                    }
                    DofState::Free(number[r])
                }
            });
        }
        if n_free == 0 {
            return Err(FemError::NoFreeDof);
        }
        Ok(DofMap { state, n_free })
    }

    /// Number of global DOFs.
    pub fn n_dof(&self) -> usize {
        self.state.len()
    }

    /// The reduced unknown of a global DOF, `None` where it is fixed.
    pub fn free(&self, dof: usize) -> Option<usize> {
        match self.state[dof] {
            DofState::Free(i) => Some(i),
            DofState::Fixed(_) => None,
        }
    }

    /// The full displacement u = T ũ + u_c \[m\] from the reduced unknowns.
    pub fn expand(&self, reduced: &[f64]) -> Vec<f64> {
        self.state
            .iter()
            .map(|s| match *s {
                DofState::Free(i) => reduced[i],
                DofState::Fixed(v) => v,
            })
            .collect()
    }

    /// Tᵀ f: the forces of the global DOFs summed onto the reduced unknowns
    /// (fixed DOFs dropped).
    pub fn restrict(&self, global: &[f64]) -> Vec<f64> {
        let mut out = vec![0.0; self.n_free];
        for (s, f) in self.state.iter().zip(global) {
            if let DofState::Free(i) = *s {
                out[i] += f;
            }
        }
        out
    }

    /// The enforced displacements u_c \[m\] (zero at free DOFs).
    pub fn enforced(&self) -> Vec<f64> {
        self.state
            .iter()
            .map(|s| match *s {
                DofState::Free(_) => 0.0,
                DofState::Fixed(v) => v,
            })
            .collect()
    }

    /// How many global DOFs each reduced unknown stands for.
    pub fn members_per_unknown(&self) -> Vec<usize> {
        let mut c = vec![0; self.n_free];
        for s in &self.state {
            if let DofState::Free(i) = *s {
                c[i] += 1;
            }
        }
        c
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tied_sets_merge_and_fixed_values_spread() {
        let mut c = Constraints::new();
        c.tie(vec![1, 4])
            .tie(vec![4, 7])
            .tie(vec![2, 5])
            .fix(5, 0.25)
            .fix(0, 0.0);
        let m = DofMap::new(9, &c).unwrap();
        assert_eq!(m.state[0], DofState::Fixed(0.0));
        assert_eq!(m.state[2], DofState::Fixed(0.25));
        assert_eq!(m.state[5], DofState::Fixed(0.25));
        let u1 = m.free(1).unwrap();
        assert_eq!(m.free(4), Some(u1));
        assert_eq!(m.free(7), Some(u1));
        // 9 DOFs − 3 fixed − 2 merged into DOF 1's unknown
        assert_eq!(m.n_free, 4);
        let full = m.expand(&[1.0, 2.0, 3.0, 4.0]);
        assert_eq!(full[7], full[1]);
        assert_eq!(full[2], 0.25);
        let r = m.restrict(&[1.0; 9]);
        assert_eq!(r[u1], 3.0);
    }

    #[test]
    fn conflicts_and_ranges_are_reported() {
        let mut c = Constraints::new();
        c.tie(vec![0, 3]).fix(0, 1.0).fix(3, 2.0);
        assert_eq!(
            DofMap::new(6, &c),
            Err(FemError::ConflictingConstraint {
                dof: 3,
                first: 1.0,
                second: 2.0
            })
        );
        let mut c = Constraints::new();
        c.fix(6, 0.0);
        assert_eq!(DofMap::new(6, &c), Err(FemError::DofOutOfRange { dof: 6, n_dof: 6 }));
    }
}
