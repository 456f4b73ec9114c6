//! The compliance seam: what the exact solvers ([`super::normal`],
//! [`super::tangential`], [`super::coupled`]) ask of the elastic bodies.
//!
//! A [`Compliance`] operator maps piecewise-constant tractions on the
//! elements of a [`Grid`] to the displacement differences at the element
//! centres (collocation), both bodies combined:
//!
//! ```text
//! ⎡u_n⎤   ⎡A_nn  A_nt⎤ ⎡p⎤        u_n, p: n values;   u_t, t: 2n values
//! ⎣u_t⎦ = ⎣A_tn  A_tt⎦ ⎣t⎦        (x and y of each element)
//! ```
//!
//! in \[m/Pa\] (displacement per unit uniform traction over one element).
//! The sign contract is that of [`super::influence`]: `u_n = A_nn p ≥ 0`
//! for `p ≥ 0` (pressure compresses, the deformed distance is
//! `e = h − δ + u_n`); `u_t` is the displacement of the wheel (body 1)
//! minus that of the rail (body 2) caused by the traction `t` on the wheel
//! (`−t` on the rail). `A_nn` and `A_tt` must be symmetric positive
//! definite; a coupled operator (finite bodies of different shape, or
//! dissimilar materials) has `A_nt ≠ 0`, and a reciprocal one
//! `A_tn = A_ntᵀ` (the solvers do not need this).
//!
//! The solvers never assume translation invariance: the local blocks that
//! the tangential preconditioner uses are asked per element pair
//! ([`Compliance::block`]), the normal solver's column update per element
//! ([`Compliance::add_normal_column`]) and the nested start's coarse
//! operator from the operator itself ([`Compliance::coarsen`]; `None`
//! skips the nested start). Coupling is asked by [`Compliance::coupled`];
//! the plain solvers ignore it (they solve the uncoupled problems), the
//! outer iteration of [`super::coupled`] uses the coupling products.
//!
//! Implementations: the half-space [`Influence`] (block Toeplitz, FFT
//! products, never coupled: Kalker's difference parameter K is dropped,
//! [`super::influence`]) and the explicit [`DenseCompliance`] (tests, and
//! the condensed flexibility of finite-element bodies).

use super::error::ExactError;
use super::grid::Grid;
use super::influence::{Component, Influence};
use rayon::prelude::*;

/// The local 3 × 3 block of a compliance operator between two elements,
/// `block[a][b]` \[m/Pa\]: displacement component `a` at the observation
/// element from a unit uniform traction component `b` on the loaded element,
/// components in the order (n, x, y), i.e.
///
/// ```text
/// ⎡A_nn  A_nx  A_ny⎤
/// ⎢A_xn  A_xx  A_xy⎥
/// ⎣A_yn  A_yx  A_yy⎦
/// ```
pub type Block = [[f64; 3]; 3];

/// A compliance operator of a contact grid: the matrix products and local
/// blocks the exact solvers use (module docs: layout, units, signs).
///
/// Fields are per element, flat index `k = i + nx j` of [`Compliance::grid`];
/// the products panic on fields of the wrong length (the solvers check
/// lengths first).
pub trait Compliance: Send + Sync {
    /// The contact grid the operator acts on.
    fn grid(&self) -> &Grid;

    /// `u_n = A_nn p`: normal displacement difference \[m\] from the pressure
    /// `p` \[Pa\] (overwrites `un`).
    fn normal(&self, p: &[f64], un: &mut [f64]);

    /// `(u_x, u_y) = A_tt (t_x, t_y)`: tangential displacement difference
    /// \[m\] from the traction on the wheel \[Pa\] (overwrites `ux`, `uy`).
    fn tangential(&self, tx: &[f64], ty: &[f64], ux: &mut [f64], uy: &mut [f64]);

    /// The 3 × 3 block ([`Block`]) of displacement at element `k` from a
    /// unit traction on element `l` \[m/Pa\].
    fn block(&self, k: usize, l: usize) -> Block;

    /// `u += d · (column l of A_nn)`: the normal displacement of a pressure
    /// `d` \[Pa\] on element `l` alone. The default asks [`Compliance::block`]
    /// for every element (O(n) blocks); implementations with a cheaper
    /// column override it.
    fn add_normal_column(&self, l: usize, d: f64, u: &mut [f64]) {
        for (k, uk) in u.iter_mut().enumerate() {
            *uk += d * self.block(k, l)[0][0];
        }
    }

    /// True if the normal and tangential displacements are coupled
    /// (`A_nt ≠ 0` or `A_tn ≠ 0`). Default: false.
    fn coupled(&self) -> bool {
        false
    }

    /// `u_n = A_nt (t_x, t_y)`: normal displacement difference \[m\] from
    /// the tangential traction on the wheel \[Pa\] (overwrites `un`).
    /// Default: 0 (not coupled).
    fn normal_from_tangential(&self, tx: &[f64], ty: &[f64], un: &mut [f64]) {
        let _ = (tx, ty);
        un.iter_mut().for_each(|v| *v = 0.0);
    }

    /// `(u_x, u_y) = A_tn p`: tangential displacement difference \[m\] from
    /// the pressure \[Pa\] (overwrites `ux`, `uy`). Default: 0 (not coupled).
    fn tangential_from_normal(&self, p: &[f64], ux: &mut [f64], uy: &mut [f64]) {
        let _ = p;
        ux.iter_mut().for_each(|v| *v = 0.0);
        uy.iter_mut().for_each(|v| *v = 0.0);
    }

    /// The operator on the grid coarsened by 2 in both directions (element
    /// (I, J) of the coarse grid covers elements (2I … 2I+1, 2J … 2J+1)
    /// here; nx and ny are even when the solver asks), for the nested start
    /// of the tangential solver. `None` (the default): the operator cannot
    /// coarsen and the solver starts on the fine grid.
    fn coarsen(&self) -> Option<Box<dyn Compliance>> {
        None
    }
}

/// The grid coarsened by 2 (`None` unless nx and ny are even).
pub(crate) fn coarse_grid(g: &Grid) -> Option<Grid> {
    if !g.nx.is_multiple_of(2) || !g.ny.is_multiple_of(2) {
        return None;
    }
    Grid::new(
        g.nx / 2,
        g.ny / 2,
        g.x_min,
        g.x_min + g.nx as f64 * g.dx,
        g.y_min,
        g.y_min + g.ny as f64 * g.dy,
    )
    .ok()
}

/// The half-space: block Toeplitz, products by FFT or the direct loop,
/// blocks from the stored kernels, coarsening by rebuilding on the coarse
/// grid; never coupled (Kalker's K is dropped, [`super::influence`]).
impl Compliance for Influence {
    fn grid(&self) -> &Grid {
        Influence::grid(self)
    }

    fn normal(&self, p: &[f64], un: &mut [f64]) {
        Influence::normal(self, p, un)
    }

    fn tangential(&self, tx: &[f64], ty: &[f64], ux: &mut [f64], uy: &mut [f64]) {
        Influence::tangential(self, tx, ty, ux, uy)
    }

    fn block(&self, k: usize, l: usize) -> Block {
        let nx = self.grid().nx;
        let di = (k % nx) as isize - (l % nx) as isize;
        let dj = (k / nx) as isize - (l / nx) as isize;
        let c = |c| self.kernel(c, di, dj);
        let xy = c(Component::Xy);
        [
            [c(Component::Normal), 0.0, 0.0],
            [0.0, c(Component::Xx), xy],
            [0.0, xy, c(Component::Yy)],
        ]
    }

    fn add_normal_column(&self, l: usize, d: f64, u: &mut [f64]) {
        Influence::add_normal_column(self, l, d, u)
    }

    fn coarsen(&self) -> Option<Box<dyn Compliance>> {
        let coarse = coarse_grid(self.grid())?;
        Some(Box::new(Influence::new(&coarse, self.body())))
    }
}

/// An explicit dense compliance operator: the blocks of the module docs
/// stored as full matrices, products by (row-parallel) matrix–vector
/// multiplication, O(n²). For tests (filled from the half-space by
/// [`DenseCompliance::from_operator`]) and for bodies whose compliance is
/// known only as a matrix (the condensed flexibility of finite-element
/// bodies: not translation invariant, possibly coupled).
///
/// Layout (all row-major, n = `grid.len()`, units \[m/Pa\]):
///
/// * `nn`: n × n, `nn[k n + l]` = u_n at element k from p = 1 Pa on element l;
/// * `tt`: 2n × 2n, `tt[(2k + a) 2n + 2l + b]` = u_a at element k from t_b
///   = 1 Pa on element l, a, b ∈ {0 = x, 1 = y} (x and y interleaved);
/// * coupling (optional) `nt`: n × 2n, `nt[k 2n + 2l + b]` = u_n at k from
///   t_b = 1 Pa on l; `tn`: 2n × n, `tn[(2k + a) n + l]` = u_a at k from p
///   = 1 Pa on l.
///
/// Signs as the module docs: `nn` and `tt` symmetric positive definite
/// with positive diagonals; u_t is wheel minus rail under the traction on
/// the wheel.
#[derive(Clone, Debug, PartialEq)]
pub struct DenseCompliance {
    grid: Grid,
    nn: Vec<f64>,
    tt: Vec<f64>,
    coupling: Option<(Vec<f64>, Vec<f64>)>,
}

/// Rows per parallel task of the dense products; below this many elements
/// the products run on one thread.
const DENSE_PARALLEL_MIN: usize = 256;

/// `y = M x` for the row-major `rows × x.len()` matrix `m`.
fn mat_vec(m: &[f64], x: &[f64], y: &mut [f64]) {
    let cols = x.len();
    let row = |(r, yr): (usize, &mut f64)| {
        *yr = m[r * cols..(r + 1) * cols].iter().zip(x).map(|(a, b)| a * b).sum();
    };
    if y.len() >= DENSE_PARALLEL_MIN {
        y.par_iter_mut().enumerate().for_each(row);
    } else {
        y.iter_mut().enumerate().for_each(row);
    }
}

impl DenseCompliance {
    /// The operator from its blocks (layout and units in the type's docs);
    /// `coupling` = `Some((nt, tn))` for a coupled operator.
    ///
    /// # Errors
    /// [`ExactError::LengthMismatch`] if a block does not have the length of
    /// its layout (`expected` is that length), [`ExactError::NonFiniteInput`]
    /// for a NaN or infinite entry (`index` into the offending block).
    pub fn from_blocks(
        grid: Grid,
        nn: Vec<f64>,
        tt: Vec<f64>,
        coupling: Option<(Vec<f64>, Vec<f64>)>,
    ) -> Result<DenseCompliance, ExactError> {
        let n = grid.len();
        let check = |v: &[f64], len: usize| -> Result<(), ExactError> {
            if v.len() != len {
                return Err(ExactError::LengthMismatch {
                    expected: len,
                    got: v.len(),
                });
            }
            match v.iter().position(|x| !x.is_finite()) {
                Some(index) => Err(ExactError::NonFiniteInput { index, value: v[index] }),
                None => Ok(()),
            }
        };
        check(&nn, n * n)?;
        check(&tt, 4 * n * n)?;
        if let Some((nt, tn)) = &coupling {
            check(nt, 2 * n * n)?;
            check(tn, 2 * n * n)?;
        }
        Ok(DenseCompliance { grid, nn, tt, coupling })
    }

    /// The dense matrix of any operator, by applying it to unit tractions
    /// on each element (3n products; with the coupling products if the
    /// operator is coupled).
    pub fn from_operator<C: Compliance + ?Sized>(op: &C) -> DenseCompliance {
        let grid = *op.grid();
        let n = grid.len();
        let mut nn = vec![0.0; n * n];
        let mut tt = vec![0.0; 4 * n * n];
        let coupled = op.coupled();
        let (mut nt, mut tn) = if coupled {
            (vec![0.0; 2 * n * n], vec![0.0; 2 * n * n])
        } else {
            (Vec::new(), Vec::new())
        };
        let mut e = vec![0.0; n];
        let zero = vec![0.0; n];
        let (mut un, mut ux, mut uy) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        for l in 0..n {
            e[l] = 1.0;
            op.normal(&e, &mut un);
            for k in 0..n {
                nn[k * n + l] = un[k];
            }
            if coupled {
                op.tangential_from_normal(&e, &mut ux, &mut uy);
                for k in 0..n {
                    tn[2 * k * n + l] = ux[k];
                    tn[(2 * k + 1) * n + l] = uy[k];
                }
            }
            for b in 0..2 {
                let (tx, ty) = if b == 0 { (&e, &zero) } else { (&zero, &e) };
                op.tangential(tx, ty, &mut ux, &mut uy);
                for k in 0..n {
                    tt[2 * k * 2 * n + 2 * l + b] = ux[k];
                    tt[(2 * k + 1) * 2 * n + 2 * l + b] = uy[k];
                }
                if coupled {
                    op.normal_from_tangential(tx, ty, &mut un);
                    for k in 0..n {
                        nt[k * 2 * n + 2 * l + b] = un[k];
                    }
                }
            }
            e[l] = 0.0;
        }
        DenseCompliance {
            grid,
            nn,
            tt,
            coupling: coupled.then_some((nt, tn)),
        }
    }

    /// The n × n block `A_nn` (layout in the type's docs).
    pub fn nn(&self) -> &[f64] {
        &self.nn
    }

    /// The 2n × 2n block `A_tt`, x and y interleaved.
    pub fn tt(&self) -> &[f64] {
        &self.tt
    }

    /// The coupling blocks (`A_nt`, n × 2n; `A_tn`, 2n × n), if any.
    pub fn coupling(&self) -> Option<(&[f64], &[f64])> {
        self.coupling.as_ref().map(|(a, b)| (a.as_slice(), b.as_slice()))
    }
}

impl Compliance for DenseCompliance {
    fn grid(&self) -> &Grid {
        &self.grid
    }

    fn normal(&self, p: &[f64], un: &mut [f64]) {
        let n = self.grid.len();
        assert!(p.len() == n && un.len() == n, "field lengths must equal grid.len()");
        mat_vec(&self.nn, p, un);
    }

    fn tangential(&self, tx: &[f64], ty: &[f64], ux: &mut [f64], uy: &mut [f64]) {
        let n = self.grid.len();
        assert!(
            tx.len() == n && ty.len() == n && ux.len() == n && uy.len() == n,
            "field lengths must equal grid.len()"
        );
        let t: Vec<f64> = tx.iter().zip(ty).flat_map(|(&a, &b)| [a, b]).collect();
        let mut u = vec![0.0; 2 * n];
        mat_vec(&self.tt, &t, &mut u);
        for k in 0..n {
            ux[k] = u[2 * k];
            uy[k] = u[2 * k + 1];
        }
    }

    fn block(&self, k: usize, l: usize) -> Block {
        let n = self.grid.len();
        let tt = |a: usize, b: usize| self.tt[(2 * k + a) * 2 * n + 2 * l + b];
        let (nx, ny, xn, yn) = match &self.coupling {
            Some((nt, tn)) => (
                nt[k * 2 * n + 2 * l],
                nt[k * 2 * n + 2 * l + 1],
                tn[2 * k * n + l],
                tn[(2 * k + 1) * n + l],
            ),
            None => (0.0, 0.0, 0.0, 0.0),
        };
        [
            [self.nn[k * n + l], nx, ny],
            [xn, tt(0, 0), tt(0, 1)],
            [yn, tt(1, 0), tt(1, 1)],
        ]
    }

    fn add_normal_column(&self, l: usize, d: f64, u: &mut [f64]) {
        let n = self.grid.len();
        for (k, uk) in u.iter_mut().enumerate() {
            *uk += d * self.nn[k * n + l];
        }
    }

    fn coupled(&self) -> bool {
        self.coupling.is_some()
    }

    fn normal_from_tangential(&self, tx: &[f64], ty: &[f64], un: &mut [f64]) {
        match &self.coupling {
            Some((nt, _)) => {
                let t: Vec<f64> = tx.iter().zip(ty).flat_map(|(&a, &b)| [a, b]).collect();
                mat_vec(nt, &t, un);
            }
            None => un.iter_mut().for_each(|v| *v = 0.0),
        }
    }

    fn tangential_from_normal(&self, p: &[f64], ux: &mut [f64], uy: &mut [f64]) {
        let n = self.grid.len();
        match &self.coupling {
            Some((_, tn)) => {
                let mut u = vec![0.0; 2 * n];
                mat_vec(tn, p, &mut u);
                for k in 0..n {
                    ux[k] = u[2 * k];
                    uy[k] = u[2 * k + 1];
                }
            }
            None => {
                ux.iter_mut().for_each(|v| *v = 0.0);
                uy.iter_mut().for_each(|v| *v = 0.0);
            }
        }
    }

    /// Aggregation: the coarse operator maps a traction uniform over each
    /// 2 × 2 group of fine elements to the displacement averaged over each
    /// group, `A_c = ¼ Rᵀ A R` with R the 0/1 prolongation (symmetric
    /// positive definite when A is). Not the half-space's collocation on
    /// the coarse grid, but close enough to start the fine Newton iteration.
    fn coarsen(&self) -> Option<Box<dyn Compliance>> {
        let coarse = coarse_grid(&self.grid)?;
        let (nx, n, nc) = (self.grid.nx, self.grid.len(), coarse.len());
        let parent = |k: usize| coarse.index((k % nx) / 2, (k / nx) / 2);
        let aggregate = |m: &[f64], ra: usize, ca: usize| -> Vec<f64> {
            // m is (ra n) × (ca n), components interleaved ra and ca per element
            let mut out = vec![0.0; ra * nc * ca * nc];
            for k in 0..n {
                for a in 0..ra {
                    let row = &m[(ra * k + a) * ca * n..][..ca * n];
                    let out_row = (ra * parent(k) + a) * ca * nc;
                    for l in 0..n {
                        for b in 0..ca {
                            out[out_row + ca * parent(l) + b] += 0.25 * row[ca * l + b];
                        }
                    }
                }
            }
            out
        };
        let nn = aggregate(&self.nn, 1, 1);
        let tt = aggregate(&self.tt, 2, 2);
        let coupling = self
            .coupling
            .as_ref()
            .map(|(nt, tn)| (aggregate(nt, 1, 2), aggregate(tn, 2, 1)));
        Some(Box::new(DenseCompliance {
            grid: coarse,
            nn,
            tt,
            coupling,
        }))
    }
}
