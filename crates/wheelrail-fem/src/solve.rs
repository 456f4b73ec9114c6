//! The static solve: faer's sparse Cholesky of the reduced stiffness,
//! factored symbolically once and numerically once per stiffness, solved for
//! one or many load cases; reactions R = K u − f.
//!
//! # Fill-reducing ordering
//!
//! Two orderings of the reduced unknowns are offered ([`Ordering`]): faer's
//! approximate minimum degree (AMD, Amestoy, Davis & Duff 1996) and METIS'
//! nested dissection (`METIS_NodeND`, Karypis & Kumar 1998) on the quotient
//! graph of the mesh nodes (the unknowns of a node numbered together).
//! Measured with the example `fem_static_bench` (`--release`, a shared
//! 2-core machine, faer's supernodal LLᵀ on 2 rayon threads; Hex20 blocks
//! fixed on one face; nnz(L) counts the values faer stores, dense
//! supernodal blocks whole):
//!
//! ```text
//! block (elements)   DOF (free)          ordering  order+symb.  nnz(L)   numeric   whole   VmHWM
//! cube 15³            46,848 ( 44,640)   AMD        0.33 s       96.9 M   10.9 s   12.1 s   977 MiB
//!                                        ND         0.43 s       46.4 M    3.3 s    4.6 s   589 MiB
//! 40 × 10 × 10        56,463 ( 52,560)   AMD        0.32 s       69.9 M    2.8 s    3.9 s   798 MiB
//!                                        ND         0.45 s       48.5 M    1.6 s    2.7 s   639 MiB
//! cube 22³           141,243 (136,620)   AMD        1.32 s      519.6 M  130.7 s  134.5 s  4686 MiB
//!                                        ND         1.43 s      230.4 M   32.2 s   36.7 s  2521 MiB
//! 106 × 16 × 16      359,295 (343,296)   ND         3.74 s      570.0 M   69.0 s   78.6 s  6079 MiB
//! cube 30³           348,843 (340,380)   ND         4.49 s      815.7 M  161.1 s  171.7 s  7954 MiB
//! ```
//!
//! Nested dissection costs ~0.1 s more to order and halves the fill (4× less
//! numeric work on the 141k cube), so it is the default where the `metis`
//! feature (default on) is built; without it, AMD.
//!
//! The numeric factorisation ran on one core in effect (user time ≈ wall
//! time on the 47k cube under `/usr/bin/time`): faer's
//! supernodal LLᵀ passes `Par` to its dense block kernels only, which the
//! blocks of these meshes rarely make worth splitting. Subtree parallelism
//! over the nested-dissection tree is the step left if cube-like meshes must
//! meet the 100 s goal at 360k DOF.
//!
//! # References
//! - T. A. Davis, *Direct Methods for Sparse Linear Systems*, SIAM 2006, ch. 4, 7.
//! - G. Karypis, V. Kumar, "A fast and high quality multilevel scheme for
//!   partitioning irregular graphs", SIAM J. Sci. Comput. 20 (1998) 359–392.
//! - Moas 1987, eq. 4.1 (RFPP: the reactions balance the applied load).

use crate::assembly::{Pattern, Reduction};
use crate::constraint::{Constraints, DofMap};
use crate::error::FemError;
use crate::material::Isotropic;
use crate::mesh::Mesh;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::LltError;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, CholeskySymbolicParams, LltRef, SymbolicCholesky, SymmetricOrdering,
};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Conj, Mat, MatMut, Par, Side};
use std::time::Instant;

/// The parallelism of faer's numeric factorisation and solves: a fixed
/// task count, not `Par::rayon(0)` (one task per thread of the pool).
/// faer and gemm split the supernodal updates and the dense products into
/// as many parts as this says, and the parts' sums are added in that
/// split's order: with the pool's size the results (e.g. the reaction sum)
/// changed in their last bits between `RAYON_NUM_THREADS=1` and `=2`. A
/// fixed count gives the same bits for any pool; the tasks still run on
/// all of the pool's threads (2 is this project's reference machine, and
/// more threads help little at the meshes' sizes).
fn par() -> Par {
    Par::rayon(2)
}

/// The fill-reducing ordering of the reduced unknowns.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ordering {
    /// faer's approximate minimum degree
    Amd,
    /// METIS nested dissection (feature `metis`)
    NestedDissection,
}

impl Default for Ordering {
    /// The faster of the two on the block meshes measured (module doc).
    fn default() -> Self {
        if cfg!(feature = "metis") {
            Ordering::NestedDissection
        } else {
            Ordering::Amd
        }
    }
}

/// Options of the static solver.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SolverOptions {
    /// fill-reducing ordering
    pub ordering: Ordering,
}

/// Sizes and timings of the solver's set-up, for benchmarks and reports.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SolverStats {
    /// DOFs of the mesh
    pub n_dof: usize,
    /// unknowns of the reduced system
    pub n_free: usize,
    /// stored entries of the upper triangle of the global K
    pub nnz_global: usize,
    /// stored entries of the upper triangle of the reduced K
    pub nnz_reduced: usize,
    /// values stored in the Cholesky factor L (supernodal blocks count whole)
    pub nnz_factor: usize,
    /// pattern + DOF map + reduced structure \[s\]
    pub pattern_seconds: f64,
    /// element matrices and scatter (global and reduced values) \[s\]
    pub assembly_seconds: f64,
    /// fill-reducing ordering and symbolic factorisation \[s\]
    pub symbolic_seconds: f64,
    /// numeric factorisation \[s\]
    pub numeric_seconds: f64,
}

/// A static linear-elastic solver for one mesh and one set of constraints:
/// it owns the global stiffness (for reactions), the reduced structure and
/// the Cholesky factor of Tᵀ K T.
#[derive(Debug)]
pub struct StaticSolver {
    map: DofMap,
    global: Pattern,
    k_values: Vec<f64>,
    reduction: Reduction,
    symbolic: SymbolicCholesky<usize>,
    l_values: Vec<f64>,
    stats: SolverStats,
}

impl StaticSolver {
    /// Assembles and factors K for `mesh` of `material` under `constraints`.
    ///
    /// # Errors
    /// Constraint errors ([`FemError::ConflictingConstraint`], …), element
    /// errors, [`FemError::NotPositiveDefinite`] when the constraints leave
    /// a rigid motion free, [`FemError::Sparse`].
    pub fn new(
        mesh: &Mesh,
        constraints: &Constraints,
        material: &Isotropic,
        options: SolverOptions,
    ) -> Result<Self, FemError> {
        let t = Instant::now();
        let map = DofMap::new(mesh.n_dof(), constraints)?;
        let global = Pattern::new(mesh);
        let reduction = Reduction::new(&global, &map);
        let pattern_seconds = t.elapsed().as_secs_f64();

        let t = Instant::now();
        let groups = node_groups(&map);
        let symbolic = symbolic_factor(&reduction.pattern, options.ordering, Some(&groups))?;
        let symbolic_seconds = t.elapsed().as_secs_f64();

        let mut solver = StaticSolver {
            stats: SolverStats {
                n_dof: mesh.n_dof(),
                n_free: map.n_free,
                nnz_global: global.nnz(),
                nnz_reduced: reduction.pattern.nnz(),
                nnz_factor: symbolic.len_val(),
                pattern_seconds,
                symbolic_seconds,
                ..Default::default()
            },
            map,
            global,
            k_values: Vec::new(),
            reduction,
            symbolic,
            l_values: Vec::new(),
        };
        solver.refactor(mesh, material)?;
        Ok(solver)
    }

    /// Reassembles and refactors numerically for another material, keeping
    /// every structure (pattern, ordering, symbolic factor).
    ///
    /// # Errors
    /// As [`StaticSolver::new`].
    pub fn refactor(&mut self, mesh: &Mesh, material: &Isotropic) -> Result<(), FemError> {
        let t = Instant::now();
        self.k_values = self.global.assemble(mesh, material)?;
        let reduced = self.reduction.reduce(&self.global, &self.map, &self.k_values);
        self.stats.assembly_seconds = t.elapsed().as_secs_f64();

        let t = Instant::now();
        let p = &self.reduction.pattern;
        let a = SparseColMatRef::new(
            SymbolicSparseColMatRef::new_checked(p.n, p.n, &p.col_ptr, None, &p.row_idx),
            &reduced,
        );
        let par = par();
        let mut l_values = vec![0.0; self.symbolic.len_val()];
        let mut mem = MemBuffer::try_new(
            self.symbolic
                .factorize_numeric_llt_scratch::<f64>(par, Default::default()),
        )
        .map_err(|e| FemError::Sparse { what: format!("{e:?}") })?;
        self.symbolic
            .factorize_numeric_llt(
                &mut l_values,
                a,
                Side::Upper,
                Default::default(),
                par,
                MemStack::new(&mut mem),
                Default::default(),
            )
            .map_err(|e| match e {
                LltError::NonPositivePivot { index } => FemError::NotPositiveDefinite { pivot: index },
            })?;
        self.l_values = l_values;
        self.stats.numeric_seconds = t.elapsed().as_secs_f64();
        Ok(())
    }

    /// Sizes and timings of the set-up.
    pub fn stats(&self) -> SolverStats {
        self.stats
    }

    /// The DOF map of the constraints.
    pub fn dof_map(&self) -> &DofMap {
        &self.map
    }

    /// The displacement u \[m\] (all DOFs) under nodal forces `forces` \[N\]
    /// (all DOFs; entries at fixed DOFs are ignored) and the constraints'
    /// enforced displacements.
    ///
    /// # Errors
    /// [`FemError::RhsLength`].
    pub fn solve(&self, forces: &[f64]) -> Result<Vec<f64>, FemError> {
        let f = Mat::from_fn(forces.len(), 1, |i, _| forces[i]);
        let u = self.solve_many(f.as_ref(), true)?;
        Ok(u.col(0).iter().copied().collect())
    }

    /// Displacements for many load cases at once: `forces` is n_dof × k
    /// \[N\], the result n_dof × k \[m\]. With `enforced` false the enforced
    /// displacements are taken as zero (influence columns for condensation).
    ///
    /// # Errors
    /// [`FemError::RhsLength`].
    pub fn solve_many(&self, forces: faer::MatRef<'_, f64>, enforced: bool) -> Result<Mat<f64>, FemError> {
        let n_dof = self.map.n_dof();
        if forces.nrows() != n_dof {
            return Err(FemError::RhsLength {
                got: forces.nrows(),
                n_dof,
            });
        }
        let k = forces.ncols();
        // Tᵀ (f − K u_c)
        let uc = self.map.enforced();
        let kuc = if enforced && uc.iter().any(|&v| v != 0.0) {
            Some(self.global.sym_matvec(&self.k_values, &uc))
        } else {
            None
        };
        let mut rhs = Mat::zeros(self.map.n_free, k);
        for j in 0..k {
            let col: Vec<f64> = (0..n_dof)
                .map(|i| forces[(i, j)] - kuc.as_ref().map_or(0.0, |v| v[i]))
                .collect();
            let r = self.map.restrict(&col);
            for (i, v) in r.into_iter().enumerate() {
                rhs[(i, j)] = v;
            }
        }
        self.solve_reduced_in_place(rhs.as_mut());
        let mut u = Mat::zeros(n_dof, k);
        for j in 0..k {
            let red: Vec<f64> = rhs.col(j).iter().copied().collect();
            let full = if enforced {
                self.map.expand(&red)
            } else {
                expand_homogeneous(&self.map, &red)
            };
            for (i, v) in full.into_iter().enumerate() {
                u[(i, j)] = v;
            }
        }
        Ok(u)
    }

    /// Solves (Tᵀ K T) x = b in place for the columns of `rhs` (n_free × k).
    pub fn solve_reduced_in_place(&self, rhs: MatMut<'_, f64>) {
        let par = par();
        let mut mem = MemBuffer::new(self.symbolic.solve_in_place_scratch::<f64>(rhs.ncols(), par));
        LltRef::new(&self.symbolic, &self.l_values).solve_in_place_with_conj(
            Conj::No,
            rhs,
            par,
            MemStack::new(&mut mem),
        );
    }

    /// K u \[N\] with the global (unconstrained) stiffness.
    pub fn k_times(&self, u: &[f64]) -> Vec<f64> {
        self.global.sym_matvec(&self.k_values, u)
    }

    /// The reactions R = K u − f \[N\] at every DOF: the force the supports
    /// and ties exert on the body; zero (to round-off) at unconstrained DOFs.
    pub fn reactions(&self, u: &[f64], forces: &[f64]) -> Vec<f64> {
        self.k_times(u).iter().zip(forces).map(|(a, b)| a - b).collect()
    }
}

/// Full vector from reduced unknowns with the fixed DOFs at zero.
fn expand_homogeneous(map: &DofMap, reduced: &[f64]) -> Vec<f64> {
    map.state
        .iter()
        .map(|s| match *s {
            crate::constraint::DofState::Free(i) => reduced[i],
            crate::constraint::DofState::Fixed(_) => 0.0,
        })
        .collect()
}

/// The sum over the nodes of set `name` of a nodal vector field `v` (3 per
/// node, e.g. reactions \[N\]): (Σ vx, Σ vy, Σ vz).
///
/// # Errors
/// [`FemError::UnknownNodeSet`].
pub fn node_set_sum(mesh: &Mesh, name: &str, v: &[f64]) -> Result<[f64; 3], FemError> {
    let mut s = [0.0; 3];
    for &n in crate::constraint::node_set(mesh, name)? {
        for d in 0..3 {
            s[d] += v[3 * n + d];
        }
    }
    Ok(s)
}

/// The node of each reduced unknown (of its smallest global DOF), renumbered
/// 0.. over the nodes that have an unknown: the groups of unknowns that
/// nested dissection orders together.
pub fn node_groups(map: &DofMap) -> Vec<usize> {
    let mut group = vec![usize::MAX; map.n_free];
    let mut node_id = vec![usize::MAX; map.n_dof().div_ceil(3)];
    let mut next = 0;
    for (d, s) in map.state.iter().enumerate() {
        if let crate::constraint::DofState::Free(i) = *s {
            if group[i] == usize::MAX {
                let node = d / 3;
                if node_id[node] == usize::MAX {
                    node_id[node] = next;
                    next += 1;
                }
                group[i] = node_id[node];
            }
        }
    }
    group
}

/// Ordering and symbolic Cholesky factorisation of an upper-triangular
/// pattern. With `groups` (group id per unknown, ids 0..), nested dissection
/// orders the quotient graph of the groups (the nodes: 3× fewer vertices,
/// ~9× fewer edges) and numbers each group's unknowns consecutively.
///
/// # Errors
/// [`FemError::Sparse`] when faer or METIS fail.
pub fn symbolic_factor(
    p: &Pattern,
    ordering: Ordering,
    groups: Option<&[usize]>,
) -> Result<SymbolicCholesky<usize>, FemError> {
    let a = SymbolicSparseColMatRef::new_checked(p.n, p.n, &p.col_ptr, None, &p.row_idx);
    let err = |e: faer::sparse::FaerError| FemError::Sparse { what: format!("{e:?}") };
    match ordering {
        Ordering::Amd => factorize_symbolic_cholesky(
            a,
            Side::Upper,
            SymmetricOrdering::Amd,
            CholeskySymbolicParams::default(),
        )
        .map_err(err),
        Ordering::NestedDissection => {
            let (fwd, inv) = match groups {
                Some(g) => {
                    let q = quotient(p, g);
                    let (gfwd, _) = nested_dissection(&q)?;
                    expand_group_order(g, &gfwd)
                }
                None => nested_dissection(p)?,
            };
            let perm = faer::perm::PermRef::new_checked(&fwd, &inv, p.n);
            factorize_symbolic_cholesky(
                a,
                Side::Upper,
                SymmetricOrdering::Custom(perm),
                CholeskySymbolicParams::default(),
            )
            .map_err(err)
        }
    }
}

/// The upper pattern of the quotient graph: groups as vertices, an edge
/// where any two of their unknowns couple.
fn quotient(p: &Pattern, groups: &[usize]) -> Pattern {
    let ng = groups.iter().copied().max().map_or(0, |m| m + 1);
    let mut cols: Vec<Vec<usize>> = vec![Vec::new(); ng];
    for j in 0..p.n {
        for &i in &p.row_idx[p.col_ptr[j]..p.col_ptr[j + 1]] {
            let (a, b) = (groups[i], groups[j]);
            if a != b {
                cols[a.max(b)].push(a.min(b));
            }
        }
    }
    let mut col_ptr = vec![0];
    let mut row_idx = Vec::new();
    for c in cols.iter_mut() {
        c.sort_unstable();
        c.dedup();
        row_idx.append(c);
        col_ptr.push(row_idx.len());
    }
    Pattern {
        n: ng,
        col_ptr,
        row_idx,
    }
}

/// The unknowns' order (fwd, inv) from the groups' order `gfwd` (fwd\[new\] = old).
fn expand_group_order(groups: &[usize], gfwd: &[usize]) -> (Vec<usize>, Vec<usize>) {
    let ng = gfwd.len();
    let mut start = vec![0usize; ng + 1];
    for &g in groups {
        start[g + 1] += 1;
    }
    for g in 0..ng {
        start[g + 1] += start[g];
    }
    let mut members = vec![0usize; groups.len()];
    let mut fill = start.clone();
    for (i, &g) in groups.iter().enumerate() {
        members[fill[g]] = i;
        fill[g] += 1;
    }
    let fwd: Vec<usize> = gfwd
        .iter()
        .flat_map(|&g| members[start[g]..start[g + 1]].iter().copied())
        .collect();
    let mut inv = vec![0; fwd.len()];
    for (new, &old) in fwd.iter().enumerate() {
        inv[old] = new;
    }
    (fwd, inv)
}

/// METIS nested dissection of the graph of a symmetric pattern: (fwd, inv)
/// with fwd\[new\] = old.
///
/// # Errors
/// [`FemError::Sparse`] when METIS fails, or without the `metis` feature.
#[cfg(feature = "metis")]
pub fn nested_dissection(p: &Pattern) -> Result<(Vec<usize>, Vec<usize>), FemError> {
    use metis_sys::idx_t;
    let n = p.n;
    // full adjacency without the diagonal
    let mut deg = vec![0usize; n + 1];
    for j in 0..n {
        for &i in &p.row_idx[p.col_ptr[j]..p.col_ptr[j + 1]] {
            if i != j {
                deg[i + 1] += 1;
                deg[j + 1] += 1;
            }
        }
    }
    for i in 0..n {
        deg[i + 1] += deg[i];
    }
    let too_big = || FemError::Sparse {
        what: "graph too large for 32-bit METIS indices".into(),
    };
    let mut fill = deg.clone();
    let mut adjncy: Vec<idx_t> = vec![0; deg[n]];
    for j in 0..n {
        for &i in &p.row_idx[p.col_ptr[j]..p.col_ptr[j + 1]] {
            if i != j {
                adjncy[fill[i]] = idx_t::try_from(j).map_err(|_| too_big())?;
                fill[i] += 1;
                adjncy[fill[j]] = idx_t::try_from(i).map_err(|_| too_big())?;
                fill[j] += 1;
            }
        }
    }
    let mut xadj: Vec<idx_t> = deg
        .iter()
        .map(|&d| idx_t::try_from(d).map_err(|_| too_big()))
        .collect::<Result<_, _>>()?;
    let mut nvtxs = idx_t::try_from(n).map_err(|_| too_big())?;
    let mut perm: Vec<idx_t> = vec![0; n];
    let mut iperm: Vec<idx_t> = vec![0; n];
    // SAFETY: xadj has n + 1 and adjncy xadj[n] entries, a valid CSR graph
    // with 0-based indices < n (METIS' default numbering); perm and iperm
    // hold n entries; null vwgt and options select METIS' defaults.
    let status = unsafe {
        metis_sys::METIS_NodeND(
            &mut nvtxs,
            xadj.as_mut_ptr(),
            adjncy.as_mut_ptr(),
            std::ptr::null_mut(),
            std::ptr::null_mut(),
            perm.as_mut_ptr(),
            iperm.as_mut_ptr(),
        )
    };
    if status != metis_sys::rstatus_et_METIS_OK {
        return Err(FemError::Sparse {
            what: format!("METIS_NodeND returned {status}"),
        });
    }
    Ok((
        perm.into_iter().map(|v| v as usize).collect(),
        iperm.into_iter().map(|v| v as usize).collect(),
    ))
}

/// Without the `metis` feature nested dissection is not available.
///
/// # Errors
/// Always [`FemError::Sparse`].
#[cfg(not(feature = "metis"))]
pub fn nested_dissection(_p: &Pattern) -> Result<(Vec<usize>, Vec<usize>), FemError> {
    Err(FemError::Sparse {
        what: "nested dissection needs the `metis` feature".into(),
    })
}
