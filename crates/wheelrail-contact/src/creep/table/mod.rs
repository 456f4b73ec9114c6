//! `table`: a creep-force model read from a precomputed table of another
//! model (by default Kalker's exact theory), at the cost of an
//! interpolation — Kalker's "book of tables" (USETAB) done by measured
//! error.
//!
//! # What is tabulated
//!
//! For a Hertz ellipse the normalised forces f = (Fx, Fy)/(μN), mz =
//! Mz/(μN c) of the exact theory depend only on the axis ratio a/b,
//! Poisson's ratio ν and the normalised creepages υ (T1 in [`param`]): the
//! table is independent of size, load, modulus and μ. It holds, for each
//! tabulated ν and each node of ln(a/b), the value h = f/s on a grid of the
//! creepage's magnitude s ∈ [0, 1] and direction θ, ψ (T2–T3 in
//! [`param`]), together with the linear creep matrix M of that node.
//!
//! * **Linear limit.** The nodes s = 0 hold R_K M d/L, so f → M υ as υ → 0
//!   to the interpolation error of a linear function of the direction:
//!   Kalker's linear theory *of the grid the table was built on* (for the
//!   exact theory on 64 × 64 elements that is Table E.3 + 1.0…2.6 %, the
//!   grid's discretisation error, [`crate::exact::model`]).
//! * **Saturation knee and full slip.** The nodes s = 1 hold the model at
//!   s = 1 − [`FULL_SLIP_GAP`] (|v| = 3·10⁴, beyond full slip for pure
//!   creepage; with spin within about 1e-4 of the limit). Nothing is
//!   special at the knee (the point where the stick area vanishes): the
//!   cubic in s runs through it and the refinement puts nodes there while
//!   the error there exceeds the tolerance. The in-plane force is finally
//!   limited to |F| ≤ μN (a cubic can overshoot the plateau by a few 1e-4).
//! * **Interpolation**: piecewise cubic in each of ln(a/b), s, θ, ψ
//!   ([`interp`]), a tensor product of 4⁴ nodes. The coordinates (s, θ, ψ)
//!   of a creepage are taken with the scaling L interpolated (cubic in
//!   ln a/b) through the nodes' own scalings: at a node it is that node's,
//!   so each node's values are read at the coordinates they were computed
//!   at, and between nodes the interpolated function, h(ln a/b, s, θ, ψ)
//!   with L(ln a/b), is as smooth as L. (Transforming the creepage once
//!   instead of once per neighbouring a/b node halved the cost.)
//! * **ν**: at a tabulated value (or within [`POISSON_MATCH`] of the first
//!   or last) that value's slices alone; between two tabulated values
//!   linear in ν (continuous, not snapped to a node) at the same
//!   normalised creepage υ, f = (1 − w) f(ν₀) + w f(ν₁), w = (ν − ν₀)/(ν₁ −
//!   ν₀) (two interpolations, twice the cost). The normalised forces
//!   depend on ν smoothly, through the creep coefficients (Kalker's Table
//!   E.3 tabulates them at ν = 0, 0.25, 0.5), so over the 0.02 between the
//!   shipped table's ν the linear term dominates; the interpolation is
//!   measured against a direct exact solve at ν = 0.29 in
//!   `tests/creep_table.rs`.
//! * **Range**: a/b outside the table's range, a ν outside the tabulated
//!   ones, or a non-Hertzian patch are errors ([`CreepError::TableRange`],
//!   [`CreepError::UnsupportedPatch`]), never an extrapolation. Every
//!   creepage is inside (s ∈ [0, 1] covers all of them).
//! * **Symmetry**: the mirror (η, φ) → −(η, φ) is built in ([`param`]), so
//!   the table is mirror-symmetric to round-off; no other symmetry is
//!   assumed.
//!
//! The builder ([`build`]) chooses the nodes by the measured interpolation
//! error; the file format is [`mod@format`]. The default table the binary ships
//! is documented in docs/contact.md, with its error map.
//!
//! # References
//!
//! - J.J. Kalker, *Three-Dimensional Elastic Bodies in Rolling Contact*,
//!   Kluwer 1990, §2.1 (the normalisation), §5 (the exact theory), and the
//!   "book of tables" of his program USETAB.

pub mod build;
pub mod format;
pub mod interp;
pub mod param;

use super::{CreepForces, CreepInput, CreepModel};
use crate::error::CreepError;
use interp::Axis;
use param::{Normalised, Polar};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

const MODEL: &str = "table";

/// How far below s = 1 the full-slip nodes are evaluated [-].
pub const FULL_SLIP_GAP: f64 = 1e-4;

/// A ν is matched to a tabulated one within this [-].
pub const POISSON_MATCH: f64 = 5e-4;

/// Where a table came from: the model it tabulates and how it was built.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Provenance {
    /// the tabulated model's name (`exact`, `fastsim`, ...)
    pub model: String,
    /// the model's options as the builder's caller describes them (e.g.
    /// the grid `64x64`, margin, solver tolerances), free text
    pub options: String,
    /// the program and version that built it
    pub program: String,
    /// the builder's own report: passes, points, measured errors
    pub report: build::BuildReport,
}

/// The values of one (ν, a/b) node.
#[derive(Clone, Debug, PartialEq)]
pub struct Slice {
    /// M: ∂(fx, fy, mz)/∂(υx, υy, υφ) of the model in the linear limit,
    /// rows (fx, fy, mz)
    pub linear: [[f64; 3]; 3],
    /// the three scales of v in (T2) [`param::scaling`], all positive
    pub scale: [f64; 3],
    /// h = f/s per node, index ((i_s · n_θ) + i_θ) · n_ψ + i_ψ, three values each
    pub h: Vec<[f64; 3]>,
}

/// The shipped table file (docs/contact.md §12): the exact theory on
/// 32 × 32 elements on Hertz ellipses at ν = 0.28 and 0.30, a/b 0.02 … 50
/// (the thesis' worn-profile curving example reaches a/b = 24), built by
/// `wheelrail table build data/tables/exact_hertz.toml`.
pub const SHIPPED: &[u8] = include_bytes!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../data/tables/exact_hertz.wrct"
));

/// The shipped table, read once and shared.
pub fn shipped() -> Arc<CreepTable> {
    static TABLE: std::sync::OnceLock<Arc<CreepTable>> = std::sync::OnceLock::new();
    TABLE
        .get_or_init(|| Arc::new(format::from_bytes(SHIPPED).expect("the shipped creep table is a valid table file")))
        .clone()
}

/// A creep-force table (module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct CreepTable {
    /// what was tabulated and how
    pub provenance: Provenance,
    /// the tabulated Poisson's ratios, increasing
    pub poisson: Vec<f64>,
    /// nodes of ln(a/b)
    pub ratio: Axis,
    /// nodes of s ∈ [0, 1]
    pub s: Axis,
    /// nodes of θ ∈ [0, π]
    pub theta: Axis,
    /// nodes of ψ ∈ [0, π]
    pub psi: Axis,
    /// per node (ν, ln a/b), index i_ν · n_ratio + i_ratio
    pub slices: Vec<Slice>,
}

impl CreepTable {
    /// The index of the tabulated ν within [`POISSON_MATCH`] of `nu`.
    pub fn poisson_index(&self, nu: f64) -> Result<usize, CreepError> {
        self.poisson
            .iter()
            .position(|&p| (p - nu).abs() <= POISSON_MATCH)
            .ok_or(CreepError::TableRange {
                quantity: "Poisson's ratio ν",
                value: nu,
                min: self.poisson[0],
                max: self.poisson[self.poisson.len() - 1],
                count: self.poisson.len(),
            })
    }

    /// The ν interpolation (module docs): the indices of the two tabulated
    /// ν around `nu` and the weight w of the second, f = (1 − w) f₀ + w f₁
    /// (one index twice and w = 0 at a tabulated ν, or within
    /// [`POISSON_MATCH`] of the first or last one outside their span).
    /// Inside the span w is not snapped, so f is continuous in ν.
    pub fn poisson_weights(&self, nu: f64) -> Result<(usize, usize, f64), CreepError> {
        let above = self.poisson.partition_point(|&p| p < nu);
        if above < self.poisson.len() && self.poisson[above] == nu {
            return Ok((above, above, 0.0));
        }
        if above == 0 || above == self.poisson.len() || !nu.is_finite() {
            // outside the span: a tabulated ν within the match, else an error
            return self.poisson_index(nu).map(|i| (i, i, 0.0));
        }
        let (p0, p1) = (self.poisson[above - 1], self.poisson[above]);
        Ok((above - 1, above, (nu - p0) / (p1 - p0)))
    }

    /// The range of a/b the table covers.
    pub fn ratio_range(&self) -> (f64, f64) {
        (self.ratio.min().exp(), self.ratio.max().exp())
    }

    /// The slice of node (i_ν, i_ratio).
    pub fn slice(&self, i_nu: usize, i_ratio: usize) -> &Slice {
        &self.slices[i_nu * self.ratio.len() + i_ratio]
    }

    /// The scaling L at ln(a/b) = `ln_ratio` for the ν of index `i_nu`
    /// (module docs, "Interpolation").
    pub fn scale_at(&self, i_nu: usize, ln_ratio: f64) -> [f64; 3] {
        self.scale_of(i_nu, &self.ratio.stencil(ln_ratio))
    }

    /// The scaling on the ln(a/b) stencil `sq`: the cubic through the
    /// nodes' scalings, so that at a node it is the node's own and the
    /// nodes' values are read at the coordinates they were computed at.
    fn scale_of(&self, i_nu: usize, sq: &interp::Stencil) -> [f64; 3] {
        let mut l = [0.0; 3];
        for (j, wj) in sq.weights.iter().enumerate() {
            let sc = self.slice(i_nu, sq.first + j).scale;
            for k in 0..3 {
                l[k] += wj * sc[k];
            }
        }
        l
    }

    /// Adds `weight` × h interpolated in (s, θ, ψ) on one slice to `h`.
    fn add_slice(&self, slice: &Slice, weight: f64, st: [&interp::Stencil; 3], h: &mut [f64; 3]) {
        let [ss, st, sp] = st;
        let (nt, np) = (self.theta.len(), self.psi.len());
        for (a, wa) in ss.weights.iter().enumerate() {
            for (b, wb) in st.weights.iter().enumerate() {
                let wab = weight * wa * wb;
                let row = ((ss.first + a) * nt + st.first + b) * np + sp.first;
                // one bounds check per row of four
                for (wc, v) in sp.weights.iter().zip(&slice.h[row..row + 4]) {
                    let w = wab * wc;
                    h[0] += w * v[0];
                    h[1] += w * v[1];
                    h[2] += w * v[2];
                }
            }
        }
    }

    /// The normalised forces (fx, fy, mz) at ν, ln(a/b) = `ln_ratio` and the
    /// normalised creepage `u` (T1), before the |f| ≤ 1 limit; between two
    /// tabulated ν linear in ν (module docs).
    pub fn normalised(&self, nu: f64, ln_ratio: f64, u: Normalised) -> Result<[f64; 3], CreepError> {
        let (i0, i1, w) = self.poisson_weights(nu)?;
        let f0 = self.normalised_at(i0, ln_ratio, u)?;
        if i1 == i0 {
            return Ok(f0);
        }
        let f1 = self.normalised_at(i1, ln_ratio, u)?;
        Ok([0, 1, 2].map(|k| (1.0 - w) * f0[k] + w * f1[k]))
    }

    /// [`CreepTable::normalised`] on the slices of the tabulated ν of index
    /// `i_nu`.
    fn normalised_at(&self, i_nu: usize, ln_ratio: f64, u: Normalised) -> Result<[f64; 3], CreepError> {
        let (lo, hi) = (self.ratio.min(), self.ratio.max());
        let slack = 1e-12 * (hi - lo);
        if !(ln_ratio >= lo - slack && ln_ratio <= hi + slack) {
            return Err(CreepError::TableRange {
                quantity: "axis ratio a/b",
                value: ln_ratio.exp(),
                min: lo.exp(),
                max: hi.exp(),
                count: self.ratio.len(),
            });
        }
        let sq = self.ratio.stencil(ln_ratio);
        let p = Polar::of(u, self.scale_of(i_nu, &sq));
        let stencils = [
            self.s.stencil(p.s),
            self.theta.stencil(p.theta),
            self.psi.stencil(p.psi),
        ];
        let mut h = [0.0; 3];
        for (j, wj) in sq.weights.iter().enumerate() {
            let slice = self.slice(i_nu, sq.first + j);
            self.add_slice(slice, *wj, [&stencils[0], &stencils[1], &stencils[2]], &mut h);
        }
        let f = [p.s * h[0], p.s * h[1] * p.mirror, p.s * h[2] * p.mirror];
        Ok(f)
    }

    /// [`CreepTable::normalised`] with the in-plane force limited to
    /// |(fx, fy)| ≤ 1 (module docs), as the model returns it.
    pub fn normalised_limited(&self, nu: f64, ln_ratio: f64, u: Normalised) -> Result<[f64; 3], CreepError> {
        let f = self.normalised(nu, ln_ratio, u)?;
        let t = f[0].hypot(f[1]);
        let limit = if t > 1.0 { 1.0 / t } else { 1.0 };
        Ok([f[0] * limit, f[1] * limit, f[2]])
    }
}

/// The `table` creep model: a shared [`CreepTable`].
#[derive(Clone, Debug)]
pub struct Table {
    /// the table (read once, shared by clones)
    pub table: Arc<CreepTable>,
}

impl Table {
    /// The model on `table`.
    pub fn new(table: Arc<CreepTable>) -> Self {
        Table { table }
    }
}

impl PartialEq for Table {
    /// Two models are equal when they share a table or their tables are equal.
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.table, &other.table) || self.table == other.table
    }
}

impl CreepModel for Table {
    fn name(&self) -> &'static str {
        MODEL
    }

    /// (T1): normalise, interpolate, limit |F| ≤ μN, scale back.
    fn forces(&self, input: &CreepInput) -> Result<CreepForces, CreepError> {
        input.validate()?;
        let e = input.ellipse_for(MODEL)?;
        let mu_n = input.mu_n();
        let c = e.c();
        let k = e.shear_modulus * c * c / mu_n;
        let cr = input.creepage;
        let u = Normalised {
            ux: k * cr.xi,
            uy: k * cr.eta,
            uf: k * c * cr.phi,
        };
        let f = self.table.normalised_limited(e.poisson_ratio, (e.a / e.b).ln(), u)?;
        Ok(CreepForces {
            fx: mu_n * f[0],
            fy: mu_n * f[1],
            mz: Some(mu_n * c * f[2]),
        })
    }
}
