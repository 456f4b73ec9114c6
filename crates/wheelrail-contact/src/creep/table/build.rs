//! The table builder: evaluate a creep model on a grid of (ν, ln a/b, s,
//! θ, ψ) and refine the grid where the measured interpolation error is
//! largest.
//!
//! # Algorithm
//!
//! 1. **Linear limit** of each (ν, a/b) node from the model itself:
//!    M = (4 f(δ e_k) − f(2δ e_k)) / (2δ) per column k, δ = 1e-5
//!    (Richardson: a quadratic nonlinearity cancels). δ is small because
//!    the exact theory's small-creepage nonlinearity is not quadratic but
//!    the onset of slip in the edge elements: at a/b = 0.1 on 32 × 32
//!    elements Mz/υφ is 9.1223 at υφ = 1e-5, 9.1207 at 1e-4, 9.0921 at
//!    1e-3 and 8.9876 at 2e-3, so δ = 1e-3 extrapolated to 9.197 (+0.8 %).
//!    The scaling L of (T2) in [`super::param`] comes from M.
//! 2. **Nodes**: s = 0 from M (no evaluation), s = 1 from the model at
//!    s = 1 − [`super::FULL_SLIP_GAP`], the rest from the model at the
//!    node's creepage; a point already evaluated (the poles θ = 0, π, a
//!    measuring point that became a node, a resumed run) is not evaluated
//!    again.
//! 3. **Measure**: on each axis, at the midpoint of every interval, with
//!    the other coordinates at randomly chosen nodes (`samples` points per
//!    interval, seeded), the table is compared with the model: the error of
//!    the interval is the largest |Δfx|, |Δfy| (in μN) or |Δmz| (in μN c).
//! 4. **Refine**: on each axis the `refine_per_pass` intervals of largest
//!    error above `tolerance` get their midpoints as new nodes (an added
//!    node costs a whole hyperplane of evaluations, so few at a time, where
//!    the error is largest), and the passes repeat from 1 until no interval
//!    exceeds the tolerance, `max_passes` is reached, an axis reaches
//!    `max_nodes`, or the next grid would exceed `max_evaluations`.
//! 5. **Validate** at `validation` random points off the grid (uniform in
//!    ln a/b, s, θ, ψ; seeded) against the model: the report's error.
//!
//! The model is reached through [`PointSource`], so the caller can add a
//! cache on disk (a resumable build) or a progress bar; [`ModelSource`]
//! evaluates any [`ModelSpec`] in parallel (rayon), one (ν, a/b) patch per
//! task, the points of a task in the order given (neighbours in s follow
//! one another, so the exact model's warm start helps).

use super::interp::Axis;
use super::param::{Normalised, Polar, KNEE};
use super::{CreepTable, Provenance, Slice, FULL_SLIP_GAP};
use crate::creep::{CreepInput, Creepage, EllipticPatch, ModelSpec};
use crate::error::CreepError;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::f64::consts::PI;
use thiserror::Error;

/// One evaluation the builder asks for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Query {
    /// ν [-]
    pub nu: f64,
    /// a/b [-]
    pub ratio: f64,
    /// the normalised creepage (T1)
    pub u: Normalised,
}

impl Query {
    /// The exact bit patterns, as a key.
    pub fn key(&self) -> [u64; 5] {
        [self.nu, self.ratio, self.u.ux, self.u.uy, self.u.uf].map(f64::to_bits)
    }
}

/// Where the builder's values come from.
pub trait PointSource: Sync {
    /// The normalised forces (fx, fy, mz) of each query, in order; calls
    /// `done` with each query and its value as it is finished (in any
    /// order, from any thread).
    fn evaluate(&self, queries: &[Query], done: &OnPoint) -> Result<Vec<[f64; 3]>, BuildError>;
}

/// The callback of [`PointSource::evaluate`] for each finished point.
pub type OnPoint<'a> = dyn Fn(&Query, &[f64; 3]) + Sync + 'a;

/// Progress of a build, for a caller's progress bar.
pub trait Progress: Sync {
    /// A phase begins with `total` model evaluations.
    fn phase(&self, name: &str, total: usize);
    /// `n` more evaluations are done.
    fn advance(&self, n: usize);
}

/// No progress report.
pub struct Quiet;

impl Progress for Quiet {
    fn phase(&self, _: &str, _: usize) {}
    fn advance(&self, _: usize) {}
}

/// Why a table could not be built.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum BuildError {
    /// The model failed at a point.
    #[error(
        "the model failed at ν = {nu}, a/b = {ratio:.5}, normalised creepage ({ux:.4e}, {uy:.4e}, {uf:.4e}): {source}"
    )]
    Model {
        /// ν
        nu: f64,
        /// a/b
        ratio: f64,
        /// υx
        ux: f64,
        /// υy
        uy: f64,
        /// υφ
        uf: f64,
        /// the model's error
        source: CreepError,
    },
    /// The model does not saturate or its linear limit has the wrong sign.
    #[error("the model's linear limit at ν = {nu}, a/b = {ratio:.5} has L = ({l0:.4}, {l1:.4}, {l2:.4}) (T2); a tabulated model must oppose the creepages (all positive)")]
    LinearLimit {
        /// ν
        nu: f64,
        /// a/b
        ratio: f64,
        /// the scale of υx
        l0: f64,
        /// the scale of υy
        l1: f64,
        /// the scale of υφ
        l2: f64,
    },
    /// The model gave no spin moment Mz at a point (the table holds Mz).
    #[error("the model gives no spin moment Mz at ν = {nu}, a/b = {ratio:.5}; the table holds Mz, so only models with Mz can be tabulated")]
    NoSpinMoment {
        /// ν
        nu: f64,
        /// a/b
        ratio: f64,
    },
    /// An option is out of range.
    #[error("table option {name} = {value} is out of range ({expected})")]
    Option {
        /// the option
        name: &'static str,
        /// its value
        value: f64,
        /// what was expected
        expected: &'static str,
    },
    /// A point source of the caller failed (e.g. its cache file).
    #[error("{0}")]
    Source(String),
}

/// The builder's options.
#[derive(Clone, Debug, PartialEq)]
pub struct BuildOptions {
    /// the Poisson's ratios to tabulate
    pub poisson: Vec<f64>,
    /// smallest a/b
    pub ratio_min: f64,
    /// largest a/b
    pub ratio_max: f64,
    /// the first grid's node counts: ln(a/b), s, θ, ψ (each ≥ 4, uniform)
    pub initial: [usize; 4],
    /// the largest node count per axis
    pub max_nodes: [usize; 4],
    /// target interpolation error at the interval midpoints (fraction of
    /// μN, and of μN c for mz)
    pub tolerance: f64,
    /// refinement passes at most
    pub max_passes: usize,
    /// new nodes per axis and pass at most
    pub refine_per_pass: usize,
    /// model evaluations at most (a grid that would need more is not
    /// refined further; the report says so)
    pub max_evaluations: usize,
    /// measuring points per interval and pass
    pub samples: usize,
    /// random validation points at the end
    pub validation: usize,
    /// seed of the measuring and validation points
    pub seed: u64,
}

impl Default for BuildOptions {
    /// ν = 0.28 and 0.30, a/b 0.05 … 20, 9 nodes per axis to begin,
    /// tolerance 0.4 % (the test allows 1 % off the grid), up to 40 passes
    /// of 2 new nodes per axis, 250,000 evaluations, 8 measuring points per
    /// interval, 300 validation points.
    fn default() -> Self {
        BuildOptions {
            poisson: vec![0.28, 0.30],
            ratio_min: 0.05,
            ratio_max: 20.0,
            initial: [9, 9, 9, 9],
            max_nodes: [33, 33, 33, 33],
            tolerance: 0.004,
            max_passes: 40,
            refine_per_pass: 2,
            max_evaluations: 250_000,
            samples: 8,
            validation: 300,
            seed: 1,
        }
    }
}

impl BuildOptions {
    /// Checks every option.
    pub fn validate(&self) -> Result<(), BuildError> {
        let bad = |name, value: f64, expected| Err(BuildError::Option { name, value, expected });
        if self.poisson.is_empty() {
            return bad("poisson", f64::NAN, "one or more values");
        }
        for &p in &self.poisson {
            if !(0.0..0.5).contains(&p) {
                return bad("poisson", p, "0 <= nu < 0.5");
            }
        }
        if !(self.ratio_min > 0.0 && self.ratio_min.is_finite()) {
            return bad("ratio_min", self.ratio_min, "a positive a/b");
        }
        if !(self.ratio_max > self.ratio_min && self.ratio_max.is_finite()) {
            return bad("ratio_max", self.ratio_max, "a finite a/b above ratio_min");
        }
        for (k, &n) in self.initial.iter().enumerate() {
            if !(4..=self.max_nodes[k]).contains(&n) {
                return bad("initial", n as f64, "4 <= nodes <= max_nodes on every axis");
            }
        }
        if !(self.tolerance > 0.0 && self.tolerance < 1.0) {
            return bad("tolerance", self.tolerance, "0 < tolerance < 1, a fraction of mu N");
        }
        if self.samples == 0 {
            return bad("samples", 0.0, "1 or more");
        }
        if self.refine_per_pass == 0 {
            return bad("refine_per_pass", 0.0, "1 or more");
        }
        Ok(())
    }
}

/// One refinement pass.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PassReport {
    /// nodes of ln(a/b), s, θ, ψ in this pass
    pub nodes: [usize; 4],
    /// model evaluations so far
    pub evaluations: usize,
    /// the largest midpoint error on each axis [fraction of μN]
    pub max_error: [f64; 4],
}

/// The error at the random validation points.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Validation {
    /// points
    pub points: usize,
    /// largest |Δfx|, |Δfy|, |Δmz| [fraction of μN, μN c]
    pub max: [f64; 3],
    /// mean of each
    pub mean: [f64; 3],
    /// 95th percentile of each
    pub p95: [f64; 3],
    /// the worst point: ν, a/b, s, θ, ψ
    pub worst_at: [f64; 5],
}

/// What a build did.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BuildReport {
    /// the passes
    pub passes: Vec<PassReport>,
    /// model evaluations in all (a resumed build counts those it found)
    pub evaluations: usize,
    /// the off-grid validation
    pub validation: Validation,
    /// the tolerance the grid was refined to
    pub tolerance: f64,
    /// why the refinement stopped
    pub stopped: String,
    /// wall-clock time \[s\], filled in by the caller
    pub seconds: f64,
}

/// Evaluates a [`ModelSpec`] on a reference Hertz patch (c = 6 mm, N =
/// 100 kN, G = 80 GPa, μ = 0.3: any other gives the same normalised
/// forces, [`super::param`]).
#[derive(Clone, Debug)]
pub struct ModelSource {
    /// the model
    pub spec: ModelSpec,
}

/// The reference patch's c = √(ab) \[m\], N \[N\], G \[Pa\], μ [-].
pub const REFERENCE: (f64, f64, f64, f64) = (0.006, 1e5, 8e10, 0.3);

impl ModelSource {
    fn one(&self, model: &dyn crate::creep::CreepModel, q: &Query) -> Result<[f64; 3], BuildError> {
        let (c, n, g, mu) = REFERENCE;
        let r = q.ratio.sqrt();
        let patch = EllipticPatch::new(c * r, c / r, n, g, q.nu).map_err(|e| model_error(q, e))?;
        normalised_forces(model, q, patch, c, mu)
    }
}

/// [`BuildError::Model`] of a query.
fn model_error(q: &Query, source: CreepError) -> BuildError {
    BuildError::Model {
        nu: q.nu,
        ratio: q.ratio,
        ux: q.u.ux,
        uy: q.u.uy,
        uf: q.u.uf,
        source,
    }
}

/// The normalised forces (fx, fy, mz) = (Fx, Fy)/(μN), Mz/(μN c) of
/// `model` at the query's normalised creepage on `patch` (of the query's
/// ν and a/b, c = √(ab) as the caller has it) with friction μ: the
/// creepage is υ scaled by μN/(G c²) (1/c more for the spin,
/// [`super::param`]).
///
/// # Errors
/// [`BuildError::Model`] with the model's error;
/// [`BuildError::NoSpinMoment`] for a model without Mz.
pub fn normalised_forces(
    model: &dyn crate::creep::CreepModel,
    q: &Query,
    patch: EllipticPatch,
    c: f64,
    mu: f64,
) -> Result<[f64; 3], BuildError> {
    let (n, g) = (patch.normal_load, patch.shear_modulus);
    let k = mu * n / (g * c * c);
    let creepage = Creepage::new(k * q.u.ux, k * q.u.uy, k * q.u.uf / c);
    let f = model
        .forces(&CreepInput::ellipse(patch, mu, creepage))
        .map_err(|e| model_error(q, e))?;
    let mz = f.mz.ok_or(BuildError::NoSpinMoment {
        nu: q.nu,
        ratio: q.ratio,
    })?;
    Ok([f.fx / (mu * n), f.fy / (mu * n), mz / (mu * n * c)])
}

/// The indices of `queries` grouped by patch (ν, a/b), the groups in the
/// order first seen, the given order inside a group.
pub fn patch_groups(queries: &[Query]) -> Vec<Vec<usize>> {
    let mut groups: Vec<Vec<usize>> = Vec::new();
    let mut index: HashMap<(u64, u64), usize> = HashMap::new();
    for (k, q) in queries.iter().enumerate() {
        let g = *index.entry((q.nu.to_bits(), q.ratio.to_bits())).or_insert_with(|| {
            groups.push(Vec::new());
            groups.len() - 1
        });
        groups[g].push(k);
    }
    groups
}

/// Evaluates `tasks` (lists of indices into `queries`) in parallel (rayon),
/// each with its own context from `init` (a model built per task), its
/// points in the order given by `one`, calling `done` as each is finished;
/// the values in the order of `queries`.
///
/// # Errors
/// The first error of `init` or `one`.
pub fn evaluate_tasks<M>(
    queries: &[Query],
    tasks: &[&[usize]],
    done: &OnPoint,
    init: impl Fn() -> Result<M, BuildError> + Sync,
    one: impl Fn(&M, &Query) -> Result<[f64; 3], BuildError> + Sync,
) -> Result<Vec<[f64; 3]>, BuildError> {
    type TaskResult = Result<Vec<(usize, [f64; 3])>, BuildError>;
    let results: Vec<TaskResult> = tasks
        .par_iter()
        .map(|task| {
            let context = init()?;
            let mut out = Vec::with_capacity(task.len());
            for &k in task.iter() {
                let v = one(&context, &queries[k])?;
                done(&queries[k], &v);
                out.push((k, v));
            }
            Ok(out)
        })
        .collect();
    let mut values = vec![[f64::NAN; 3]; queries.len()];
    for r in results {
        for (k, v) in r? {
            values[k] = v;
        }
    }
    Ok(values)
}

impl PointSource for ModelSource {
    fn evaluate(&self, queries: &[Query], done: &OnPoint) -> Result<Vec<[f64; 3]>, BuildError> {
        let groups = patch_groups(queries);
        // split big groups so that both cores stay busy at the end. The
        // chunking must not depend on the thread count: each task warm-starts
        // the model from its previous point, so a chunk boundary changes the
        // results in their last bits (a fixed 8 tasks per batch, four per
        // core on two cores, keeps the tables bit-identical for any
        // RAYON_NUM_THREADS)
        let chunk = (queries.len() / 8).max(16);
        let tasks: Vec<&[usize]> = groups.iter().flat_map(|v| v.chunks(chunk)).collect();
        evaluate_tasks(
            queries,
            &tasks,
            done,
            || self.spec.build().map_err(|e| BuildError::Source(e.to_string())),
            |model, q| self.one(model.as_ref(), q),
        )
    }
}

/// The linear limit of one (ν, a/b) node: M and the scaling L of (T2).
type Linear = ([[f64; 3]; 3], [f64; 3]);

/// The builder's working state.
struct Builder<'a> {
    source: &'a dyn PointSource,
    progress: &'a dyn Progress,
    options: &'a BuildOptions,
    axes: [Vec<f64>; 4],
    known: HashMap<[u64; 5], [f64; 3]>,
    /// per (ν, ln a/b) bit patterns: M and the scaling L
    linear: HashMap<(u64, u64), Linear>,
    evaluations: usize,
}

/// The table's error at one point against the model's value: |Δfx|,
/// |Δfy| in μN and |Δmz| in the full-slip spin moment m_fs of the point's a/b.
fn point_error(q: &Query, table: &[f64; 3], model: &[f64; 3]) -> [f64; 3] {
    let scale = [1.0, 1.0, super::param::spin_scale(q.ratio)];
    [0, 1, 2].map(|k| (table[k] - model[k]).abs() / scale[k])
}

/// A small deterministic generator (SplitMix64) for the measuring points.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// uniform in [0, 1)
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

fn uniform(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| {
            if i + 1 == n {
                hi
            } else {
                lo + (hi - lo) * i as f64 / (n - 1) as f64
            }
        })
        .collect()
}

/// The creepage of a table node (s < 1).
fn node_creepage(s: f64, theta: f64, psi: f64, l: [f64; 3]) -> Normalised {
    Polar::creepage(s.min(1.0 - FULL_SLIP_GAP), theta, psi, l)
}

impl Builder<'_> {
    /// Evaluates the queries not known yet (one batch) and remembers them.
    fn fill(&mut self, phase: &str, queries: &[Query]) -> Result<(), BuildError> {
        let mut seen = std::collections::HashSet::new();
        let missing: Vec<Query> = queries
            .iter()
            .filter(|q| !self.known.contains_key(&q.key()) && seen.insert(q.key()))
            .copied()
            .collect();
        if missing.is_empty() {
            return Ok(());
        }
        self.progress.phase(phase, missing.len());
        let values = self.source.evaluate(&missing, &|_, _| self.progress.advance(1))?;
        for (q, v) in missing.iter().zip(values) {
            self.known.insert(q.key(), v);
        }
        self.evaluations += missing.len();
        Ok(())
    }

    fn value(&self, q: &Query) -> [f64; 3] {
        self.known[&q.key()]
    }

    /// Step 1 for every (ν, a/b) node without its linear limit.
    fn linear_limits(&mut self) -> Result<(), BuildError> {
        const DELTA: f64 = 1e-5;
        let mut queries = Vec::new();
        let mut todo = Vec::new();
        for &nu in &self.options.poisson {
            for &q in &self.axes[0] {
                if self.linear.contains_key(&(nu.to_bits(), q.to_bits())) {
                    continue;
                }
                todo.push((nu, q));
                for k in 0..3 {
                    for m in [1.0, 2.0] {
                        let mut u = [0.0; 3];
                        u[k] = m * DELTA;
                        queries.push(Query {
                            nu,
                            ratio: q.exp(),
                            u: Normalised {
                                ux: u[0],
                                uy: u[1],
                                uf: u[2],
                            },
                        });
                    }
                }
            }
        }
        self.fill("linear limit", &queries)?;
        for (t, (nu, q)) in todo.into_iter().enumerate() {
            let mut m = [[0.0; 3]; 3];
            for k in 0..3 {
                let f1 = self.value(&queries[6 * t + 2 * k]);
                let f2 = self.value(&queries[6 * t + 2 * k + 1]);
                for (row, mrow) in m.iter_mut().enumerate() {
                    mrow[k] = (4.0 * f1[row] - f2[row]) / (2.0 * DELTA);
                }
            }
            let l = super::param::scaling(m, q.exp());
            if !l.iter().all(|&x| x > 0.0 && x.is_finite()) {
                return Err(BuildError::LinearLimit {
                    nu,
                    ratio: q.exp(),
                    l0: l[0],
                    l1: l[1],
                    l2: l[2],
                });
            }
            self.linear.insert((nu.to_bits(), q.to_bits()), (m, l));
        }
        Ok(())
    }

    /// Step 2: every node's value, then the table.
    fn table(&mut self) -> Result<CreepTable, BuildError> {
        self.linear_limits()?;
        let [qs, ss, ts, ps] = self.axes.clone();
        let [qs, ss, ts, ps] = [&qs, &ss, &ts, &ps];
        let mut queries = Vec::new();
        for &nu in &self.options.poisson {
            for &q in qs {
                let (_, l) = self.linear[&(nu.to_bits(), q.to_bits())];
                for &t in ts {
                    for &p in ps {
                        for &s in ss.iter().filter(|&&s| s > 0.0) {
                            queries.push(Query {
                                nu,
                                ratio: q.exp(),
                                u: node_creepage(s, t, p, l),
                            });
                        }
                    }
                }
            }
        }
        self.fill("nodes", &queries)?;
        let mut slices = Vec::new();
        for &nu in &self.options.poisson {
            for &q in qs {
                let (m, l) = self.linear[&(nu.to_bits(), q.to_bits())];
                let mut h = Vec::with_capacity(ss.len() * ts.len() * ps.len());
                for &s in ss {
                    for &t in ts {
                        for &p in ps {
                            if s == 0.0 {
                                let d = Polar::direction(t, p);
                                let u = [d[0] / l[0], d[1] / l[1], d[2] / l[2]];
                                h.push([0, 1, 2].map(|r| KNEE * (m[r][0] * u[0] + m[r][1] * u[1] + m[r][2] * u[2])));
                            } else {
                                let se = s.min(1.0 - FULL_SLIP_GAP);
                                let f = self.value(&Query {
                                    nu,
                                    ratio: q.exp(),
                                    u: node_creepage(s, t, p, l),
                                });
                                h.push(f.map(|x| x / se));
                            }
                        }
                    }
                }
                slices.push(Slice { linear: m, scale: l, h });
            }
        }
        let axis = |v: &Vec<f64>| Axis::new(v.clone()).expect("the builder's axes are increasing");
        Ok(CreepTable {
            provenance: Provenance {
                model: String::new(),
                options: String::new(),
                program: String::new(),
                report: BuildReport::default(),
            },
            poisson: self.options.poisson.clone(),
            ratio: axis(qs),
            s: axis(ss),
            theta: axis(ts),
            psi: axis(ps),
            slices,
        })
    }

    /// Compares the table with the source at `points` (ν, ln a/b, s, θ, ψ):
    /// the largest |Δ| of each point.
    fn errors(&mut self, table: &CreepTable, phase: &str, points: &[[f64; 5]]) -> Result<Vec<[f64; 3]>, BuildError> {
        let source = |e: CreepError| BuildError::Source(e.to_string());
        let queries: Vec<Query> = points
            .iter()
            .map(|p| {
                // any creepage will do; the table's own scaling puts it at (s, θ, ψ)
                let l = table.scale_at(table.poisson_index(p[0]).map_err(source)?, p[1]);
                Ok(Query {
                    nu: p[0],
                    ratio: p[1].exp(),
                    u: node_creepage(p[2], p[3], p[4], l),
                })
            })
            .collect::<Result<_, BuildError>>()?;
        self.fill(phase, &queries)?;
        queries
            .iter()
            .zip(points)
            .map(|(q, p)| {
                let t = table
                    .normalised_limited(p[0], p[1], q.u)
                    .map_err(|e| BuildError::Source(e.to_string()))?;
                Ok(point_error(q, &t, &self.value(q)))
            })
            .collect()
    }

    /// Steps 3 and 4: one measuring pass; returns the largest error per
    /// axis and whether a node was added.
    fn refine(&mut self, table: &CreepTable, rng: &mut Rng) -> Result<([f64; 4], bool), BuildError> {
        let o = self.options;
        let mut points = Vec::new();
        let mut owner = Vec::new();
        for axis in 0..4 {
            for i in 0..self.axes[axis].len() - 1 {
                for _ in 0..o.samples {
                    let mut p = [0.0; 5];
                    p[0] = o.poisson[rng.below(o.poisson.len())];
                    for (k, ax) in self.axes.iter().enumerate() {
                        p[k + 1] = if k == axis {
                            0.5 * (ax[i] + ax[i + 1])
                        } else {
                            ax[rng.below(ax.len())]
                        };
                    }
                    points.push(p);
                    owner.push((axis, i));
                }
            }
        }
        // at s = 0 the table and every model are exactly zero: not measured
        let keep: Vec<bool> = points.iter().map(|p| p[2] > 0.0).collect();
        let points: Vec<[f64; 5]> = points
            .into_iter()
            .zip(&keep)
            .filter(|(_, &k)| k)
            .map(|(p, _)| p)
            .collect();
        let owner: Vec<(usize, usize)> = owner
            .into_iter()
            .zip(&keep)
            .filter(|(_, &k)| k)
            .map(|(o, _)| o)
            .collect();
        let errs = self.errors(table, "measuring", &points)?;
        let mut per_interval: [Vec<f64>; 4] = std::array::from_fn(|a| vec![0.0; self.axes[a].len() - 1]);
        for ((axis, i), e) in owner.into_iter().zip(errs) {
            let m = e[0].max(e[1]).max(e[2]);

            per_interval[axis][i] = per_interval[axis][i].max(m);
        }
        let max_error = std::array::from_fn(|a| per_interval[a].iter().cloned().fold(0.0, f64::max));
        let mut added = false;
        for (axis, errs) in per_interval.iter().enumerate() {
            let mut over: Vec<(f64, usize)> = errs
                .iter()
                .enumerate()
                .filter(|(_, &e)| e > o.tolerance)
                .map(|(i, &e)| (e, i))
                .collect();
            over.sort_by(|a, b| b.0.total_cmp(&a.0));
            let room = o.max_nodes[axis].saturating_sub(self.axes[axis].len());
            over.truncate(room.min(o.refine_per_pass));
            if over.is_empty() {
                continue;
            }
            let ax = &mut self.axes[axis];
            let mids: Vec<f64> = over.iter().map(|&(_, i)| 0.5 * (ax[i] + ax[i + 1])).collect();
            ax.extend(mids);
            ax.sort_by(f64::total_cmp);
            added = true;
        }
        Ok((max_error, added))
    }

    /// Step 5.
    fn validate(&mut self, table: &CreepTable, rng: &mut Rng) -> Result<Validation, BuildError> {
        let o = self.options;
        let (q0, q1) = (self.axes[0][0], *self.axes[0].last().expect("nodes"));
        let points: Vec<[f64; 5]> = (0..o.validation)
            .map(|_| {
                [
                    o.poisson[rng.below(o.poisson.len())],
                    q0 + (q1 - q0) * rng.unit(),
                    rng.unit(),
                    PI * rng.unit(),
                    PI * rng.unit(),
                ]
            })
            .collect();
        if points.is_empty() {
            return Ok(Validation::default());
        }
        let errs = self.errors(table, "validation", &points)?;
        let mut v = Validation {
            points: points.len(),
            ..Validation::default()
        };
        let mut worst = -1.0;
        for k in 0..3 {
            let mut col: Vec<f64> = errs.iter().map(|e| e[k]).collect();
            v.mean[k] = col.iter().sum::<f64>() / col.len() as f64;
            col.sort_by(f64::total_cmp);
            v.max[k] = col[col.len() - 1];
            v.p95[k] = col[((col.len() as f64 * 0.95) as usize).min(col.len() - 1)];
        }
        for (e, p) in errs.iter().zip(&points) {
            let m = e[0].max(e[1]).max(e[2]);
            if m > worst {
                worst = m;
                v.worst_at = [p[0], p[1].exp(), p[2], p[3], p[4]];
            }
        }
        Ok(v)
    }
}

/// Step 5 alone: `table` against `source` at `points` random off-grid
/// points (seeded), e.g. a shipped table against a finer model.
pub fn validate(
    table: &CreepTable,
    source: &dyn PointSource,
    points: usize,
    seed: u64,
    progress: &dyn Progress,
) -> Result<Validation, BuildError> {
    let options = BuildOptions {
        poisson: table.poisson.clone(),
        validation: points,
        seed,
        ..BuildOptions::default()
    };
    let mut b = Builder {
        source,
        progress,
        options: &options,
        axes: [
            table.ratio.nodes.clone(),
            table.s.nodes.clone(),
            table.theta.nodes.clone(),
            table.psi.nodes.clone(),
        ],
        known: HashMap::new(),
        linear: HashMap::new(),
        evaluations: 0,
    };
    let mut rng = Rng(seed);
    b.validate(table, &mut rng)
}

/// Builds a table of `source` (module docs). The provenance's model,
/// options and program are left empty for the caller to fill in; the
/// report's `seconds` too.
pub fn build(
    source: &dyn PointSource,
    options: &BuildOptions,
    progress: &dyn Progress,
) -> Result<CreepTable, BuildError> {
    options.validate()?;
    let [n_q, n_s, n_t, n_p] = options.initial;
    let mut b = Builder {
        source,
        progress,
        options,
        axes: [
            uniform(options.ratio_min.ln(), options.ratio_max.ln(), n_q),
            uniform(0.0, 1.0, n_s),
            uniform(0.0, PI, n_t),
            uniform(0.0, PI, n_p),
        ],
        known: HashMap::new(),
        linear: HashMap::new(),
        evaluations: 0,
    };
    let mut rng = Rng(options.seed);
    let mut passes = Vec::new();
    let mut table = b.table()?;
    let mut stopped = format!("{} passes done", options.max_passes);
    for _ in 0..options.max_passes {
        let before = b.axes.clone();
        let (max_error, added) = b.refine(&table, &mut rng)?;
        passes.push(PassReport {
            nodes: [table.ratio.len(), table.s.len(), table.theta.len(), table.psi.len()],
            evaluations: b.evaluations,
            max_error,
        });
        if !added {
            stopped = if max_error.iter().all(|&e| e <= options.tolerance) {
                "tolerance met on every axis".into()
            } else {
                "max_nodes reached on the axes above the tolerance".into()
            };
            break;
        }
        // the new hyperplanes: the next grid's nodes less the current's
        let count = |axes: &[Vec<f64>; 4]| options.poisson.len() * axes.iter().map(Vec::len).product::<usize>();
        let new = count(&b.axes) - count(&before);
        if b.evaluations + new > options.max_evaluations {
            b.axes = before;
            stopped = format!("max_evaluations: the next grid would need up to {new} more");
            break;
        }
        table = b.table()?;
    }
    let validation = b.validate(&table, &mut rng)?;
    table.provenance.report = BuildReport {
        passes,
        evaluations: b.evaluations,
        validation,
        tolerance: options.tolerance,
        stopped,
        seconds: 0.0,
    };
    Ok(table)
}

/// The table's largest error over a map of (a/b, s): per cell, the largest
/// |Δfx|, |Δfy| (of μN) or |Δmz| (of the full-slip spin moment) against the
/// source over `directions` creepage directions (seeded, uniform on the
/// sphere of v) and every tabulated ν, at the cell centre.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ErrorMap {
    /// cell centres in ln(a/b)
    pub ln_ratio: Vec<f64>,
    /// cell centres in s
    pub s: Vec<f64>,
    /// largest error per cell, index i_s · n_ratio + i_ratio
    pub max: Vec<f64>,
}

/// The [`ErrorMap`] of `table` against `source` on `n_ratio × n_s` cells.
pub fn error_map(
    table: &CreepTable,
    source: &dyn PointSource,
    n_ratio: usize,
    n_s: usize,
    directions: usize,
    seed: u64,
    progress: &dyn Progress,
) -> Result<ErrorMap, BuildError> {
    let (q0, q1) = (table.ratio.min(), table.ratio.max());
    let ln_ratio: Vec<f64> = (0..n_ratio)
        .map(|i| q0 + (q1 - q0) * (i as f64 + 0.5) / n_ratio as f64)
        .collect();
    let s: Vec<f64> = (0..n_s).map(|i| (i as f64 + 0.5) / n_s as f64).collect();
    let mut rng = Rng(seed);
    let mut queries = Vec::new();
    let mut cell = Vec::new();
    for (is, &sv) in s.iter().enumerate() {
        for (iq, &q) in ln_ratio.iter().enumerate() {
            for (i_nu, &nu) in table.poisson.iter().enumerate() {
                // the scaling of the nearest node: only to place the point
                let l = table.slice(i_nu, table.ratio.interval(q)).scale;
                for _ in 0..directions {
                    let theta = (1.0 - 2.0 * rng.unit()).acos();
                    let psi = PI * rng.unit();
                    queries.push(Query {
                        nu,
                        ratio: q.exp(),
                        u: node_creepage(sv, theta, psi, l),
                    });
                    cell.push(is * n_ratio + iq);
                }
            }
        }
    }
    progress.phase("error map", queries.len());
    let values = source.evaluate(&queries, &|_, _| progress.advance(1))?;
    let mut max = vec![0.0; n_ratio * n_s];
    for ((q, v), &c) in queries.iter().zip(values).zip(&cell) {
        let t = table
            .normalised_limited(q.nu, q.ratio.ln(), q.u)
            .map_err(|e| BuildError::Source(e.to_string()))?;
        let e = point_error(q, &t, &v);
        max[c] = f64::max(max[c], e[0].max(e[1]).max(e[2]));
    }
    Ok(ErrorMap { ln_ratio, s, max })
}
