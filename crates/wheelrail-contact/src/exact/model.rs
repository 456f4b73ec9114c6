//! `exact`: Kalker's exact half-space theory as a [`CreepModel`].
//!
//! One evaluation solves the normal problem on a grid ([`super::normal`])
//! and then steady rolling ([`super::tangential`]) with the creepages and
//! μ of the [`CreepInput`]. Two patch kinds:
//!
//! * [`ContactPatch::Ellipse`]: the Hertz gap `h = A x² + B y²` is rebuilt
//!   from the patch's a, b, N and the combined G, ν by the Hertz relations
//!   (Johnson 1985 §3.6 with Carlson's RD, docs/contact.md §1):
//!
//!   ```text
//!   A = N/(2πE*) RD(0, b², a²)      B = N/(2πE*) RD(0, a², b²)      E* = G/(1 − ν)   (M1)
//!   ```
//!
//!   (E* = G/(1−ν) is the combined contact modulus of quasi-identical
//!   bodies: 1/E* = Σ(1−νᵢ)/(2Gᵢ) with the combined constants of Kalker
//!   1990 eq. 1.64). The potential contact area is the ellipse's bounding
//!   box enlarged by `1 + margin` (CONTACT's examples use 10 %), covered by
//!   `grid.nx × grid.ny` elements; Mz is about the ellipse centre.
//! * [`ContactPatch::Gap`] ([`GapPatch`]): any undeformed gap sampled on a
//!   grid, for non-Hertzian contact. Mz and the spin pole are at
//!   (x, y) = (0, 0) of the gap's own coordinates (the point the grid's
//!   `x_min`, `y_min` are measured from, not the grid corner), like
//!   CONTACT's `spinxo`, `spinyo` = 0. [`GapPatch::validate`] checks the
//!   public grid too (1 ≤ nx, ny ≤ 1024, dx, dy > 0, finite extent).
//!
//! The normal/tangential coupling is dropped (quasi-identical materials,
//! K = 0): the pressure is solved first and kept. Solver failures reach
//! the creep interface whole, as [`CreepError::Exact`] (a non-positive load
//! as [`CreepError::InvalidNormalLoad`]).
//!
//! **Default grid 64 × 64, margin 0.1.** The discrete contact area covers
//! about π/4/1.1² = 65 % of the grid (≈ 2700 elements, ~58 across the
//! ellipse in each direction, whatever its aspect ratio). The forces
//! converge at about first order in the element size
//! (tests/exact_tangential.rs). Linear coefficients on the default 64 × 64
//! against Kalker's Table E.3 (ν = 0.28): a/b = 10: C11 +2.15 %, C22
//! +2.62 %; a/b = 2 (b/a = 0.5): +1.26 %, +1.55 %; a/b = 1: +1.02 %,
//! +1.24 %; a/b = 0.1: +1.35 %, +1.47 % (32 × 32: 3–4 %, 128 × 128:
//! 0.4–0.8 % at b/a = 0.5 and 1). The error comes mostly from the element
//! length along the rolling direction (the upwind difference): at a/b =
//! 10, 128 × 32 gives +1.42 %, +1.79 % for the same element count, at
//! a/b = 0.1, 128 × 64 gives +0.64 %, +0.73 %; but at a/b = 2, 90 × 45 is
//! worse than 64 × 64 (+1.37 %, +1.61 %), so the counts are not chosen
//! from the aspect ratio. In partial slip with spin (CONTACT's example) Fy
//! is off by ~5 % at 44 × 44, ~3.5 % at 64 × 64 and ~1.8 % at 128 × 128 of
//! the first-order extrapolated limit (Mz 3.0 %, 1.9 %, 0.9 %). 40 × 40
//! would be 2.5 times cheaper but 3–5 % off; 64 × 64 is the coarsest power
//! of two near the 1 % aim; its cost is measured in docs/contact.md,
//! "Performance". Set `grid` for other trade-offs.
//!
//! **Spin offset.** `tangential.spin_offset` (default 0) evaluates the spin
//! part of the rigid slip at x + f·dx ([`super::tangential`], T2a); f = 1/6
//! is CONTACT's `facphi` and reproduces its case-1 numbers on the same
//! 44 × 44 grid within 1e-4 (the 2.4 % gap in Fy at f = 0 is this
//! first-order term; both converge to the same limit).
//!
//! **Cache.** [`CreepModel::forces`] and [`CreepModel::solve`] keep the
//! grid, influence matrices and normal solution of the last
//! [`CACHE_ENTRIES`] = 4 patches, keyed by the exact bit patterns of
//! (a, b, N, G, ν, nx, ny, margin) or of the whole [`GapPatch`], and of the
//! normal options: a curving solver's Jacobian columns that change only
//! the creepage (and the left and right wheel alternating) then pay for
//! the rolling solve alone. The results are bit-for-bit those of a fresh
//! solve ([`Exact::solve_patch`], which never uses the cache;
//! tests/exact_cache.rs). The cache is a field of the model, shared by its
//! clones (an `Arc<Mutex<..>>`, held only to look up and insert, never
//! during a solve; no global state); since the key holds everything the
//! prepared patch depends on, sharing it cannot change a result.
//! Patches above [`CACHE_MAX_ELEMENTS`] (256 × 256) are not cached. The
//! influence coefficients are kept apart, per grid and body, for the last
//! [`CACHE_ENTRIES`] grids: a patch whose gap or load changes on the same
//! grid (a curving contact on the profiles keeps its grid) only solves its
//! normal problem again. They depend on the grid and G, ν alone, so
//! sharing them cannot change a result.
//! [`Exact::cache_statistics`] counts hits and misses.
//!
//! **Warm start.** With [`Exact::warm_start`] (off by default) each rolling
//! solve starts from the traction last solved on the same grid (exact bit
//! patterns of counts, element sizes and origin; the last
//! [`CACHE_ENTRIES`] grids are remembered in the cache) instead of the
//! nested coarse-grid start ([`super::tangential::solve_rolling_from`]).
//! That is the curving solver's case: its Jacobian columns change one
//! unknown by 1e-4 of its scale, and its patches keep their grid between
//! Newton iterates. The converged traction is the same to the solver's
//! tolerance, but not bit for bit: with a warm start a result depends on
//! what was solved before on that grid.
//!
//! # References
//!
//! - J.J. Kalker, *Three-Dimensional Elastic Bodies in Rolling Contact*,
//!   Kluwer 1990, ch. 5 and eq. 1.64.
//! - K.L. Johnson, *Contact Mechanics*, CUP 1985, §3.6.

use super::error::ExactError;
use super::gap;
use super::grid::Grid;
use super::influence::{HalfSpace, Influence};
use super::normal::{solve_normal, NormalOptions, NormalSolution, NormalTarget};
use super::tangential::{
    solve_rolling, solve_rolling_from, ElementState, TangentialOptions, TangentialSolution, TractionStart,
};
use crate::creep::{
    CellState, ContactPatch, CreepForces, CreepInput, CreepModel, CreepSolution, Creepage, EllipticPatch, TractionCell,
    TractionField, TractionStrip,
};
use crate::error::CreepError;
use serde::{Serialize, Serializer};
use std::f64::consts::PI;
use std::sync::{Arc, Mutex};

const MODEL: &str = "exact";

/// The element counts of the exact theory's grid.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct ExactGrid {
    /// elements along x (rolling direction)
    pub nx: usize,
    /// elements along y (lateral)
    pub ny: usize,
}

impl ExactGrid {
    /// The largest count accepted in either direction.
    pub const MAX: usize = 1024;

    /// Checks 2 ≤ nx, ny ≤ [`ExactGrid::MAX`].
    pub fn validate(&self) -> Result<(), CreepError> {
        for (name, v) in [("nx", self.nx), ("ny", self.ny)] {
            if !(2..=Self::MAX).contains(&v) {
                return Err(CreepError::InvalidParameter {
                    model: MODEL,
                    name,
                    value: v as f64,
                    expected: "2 ..= 1024 elements",
                });
            }
        }
        Ok(())
    }
}

impl Default for ExactGrid {
    /// 64 × 64 (module docs).
    fn default() -> Self {
        ExactGrid { nx: 64, ny: 64 }
    }
}

/// A non-Hertzian contact patch: the undeformed gap sampled on a grid.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GapPatch {
    /// the grid over the potential contact area (x rolling, y lateral)
    #[serde(serialize_with = "serialize_grid")]
    pub grid: Grid,
    /// undeformed gap h \[m\] at the element centres (flat index k = i + nx j)
    pub gap: Vec<f64>,
    /// N \[N\]: normal load, positive in compression
    pub normal_load: f64,
    /// G \[Pa\]: combined shear modulus
    pub shear_modulus: f64,
    /// ν [-]: combined Poisson's ratio
    pub poisson_ratio: f64,
}

impl GapPatch {
    /// Checks the grid (1 ≤ nx, ny ≤ [`ExactGrid::MAX`], dx, dy > 0, the
    /// extent finite: [`ExactError::InvalidGrid`] inside
    /// [`CreepError::Exact`]), N > 0, G > 0, 0 ≤ ν ≤ 0.5, the gap's length
    /// and finiteness.
    pub fn validate(&self) -> Result<(), CreepError> {
        let g = &self.grid;
        let (x_max, y_max) = (g.x_min + g.nx as f64 * g.dx, g.y_min + g.ny as f64 * g.dy);
        let counts_ok = (1..=ExactGrid::MAX).contains(&g.nx) && (1..=ExactGrid::MAX).contains(&g.ny);
        // the grid must be what `Grid::new` builds from its extent
        let rebuilt = Grid::new(g.nx, g.ny, g.x_min, x_max, g.y_min, y_max);
        let sizes_ok = g.dx > 0.0 && g.dy > 0.0 && g.dx.is_finite() && g.dy.is_finite();
        if !(counts_ok && sizes_ok && rebuilt.is_ok()) {
            return Err(CreepError::Exact(ExactError::InvalidGrid {
                nx: g.nx,
                ny: g.ny,
                x_min: g.x_min,
                x_max,
                y_min: g.y_min,
                y_max,
            }));
        }
        if !(self.normal_load > 0.0 && self.normal_load.is_finite()) {
            return Err(CreepError::InvalidNormalLoad { n: self.normal_load });
        }
        if !(self.shear_modulus > 0.0 && self.shear_modulus.is_finite()) {
            return Err(CreepError::Kalker(crate::KalkerError::InvalidShearModulus {
                g: self.shear_modulus,
            }));
        }
        if !(0.0..=0.5).contains(&self.poisson_ratio) {
            return Err(CreepError::Kalker(crate::KalkerError::InvalidPoissonRatio {
                nu: self.poisson_ratio,
            }));
        }
        if self.gap.len() != self.grid.len() {
            return Err(CreepError::InvalidParameter {
                model: "gap patch",
                name: "gap length",
                value: self.gap.len() as f64,
                expected: "one value per grid element",
            });
        }
        if let Some(&h) = self.gap.iter().find(|h| !h.is_finite()) {
            return Err(CreepError::InvalidParameter {
                model: "gap patch",
                name: "gap",
                value: h,
                expected: "finite values",
            });
        }
        Ok(())
    }
}

fn serialize_grid<S: Serializer>(grid: &Grid, s: S) -> Result<S::Ok, S::Error> {
    #[derive(Serialize)]
    struct G {
        nx: usize,
        ny: usize,
        dx: f64,
        dy: f64,
        x_min: f64,
        y_min: f64,
    }
    G {
        nx: grid.nx,
        ny: grid.ny,
        dx: grid.dx,
        dy: grid.dy,
        x_min: grid.x_min,
        y_min: grid.y_min,
    }
    .serialize(s)
}

/// Kalker's exact theory on a grid (module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct Exact {
    /// element counts (for elliptic patches; a [`GapPatch`] brings its own grid)
    pub grid: ExactGrid,
    /// potential contact area = the ellipse's bounding box × (1 + margin) [-]
    pub margin: f64,
    /// normal solver options
    pub normal: NormalOptions,
    /// tangential solver options
    pub tangential: TangentialOptions,
    /// prepared patches (module docs, "Cache"); clones share it
    pub cache: PatchCache,
    /// start each rolling solve from the last traction solved on the same
    /// grid (module docs, "Warm start"); off by default
    pub warm_start: bool,
}

impl Default for Exact {
    /// 64 × 64 elements, margin 0.1, default solver options.
    fn default() -> Self {
        Exact {
            grid: ExactGrid::default(),
            margin: 0.1,
            normal: NormalOptions::default(),
            tangential: TangentialOptions::default(),
            cache: PatchCache::default(),
            warm_start: false,
        }
    }
}

/// Everything one exact-theory evaluation computed.
#[derive(Clone, Debug, PartialEq)]
pub struct ExactSolution {
    /// the grid
    pub grid: Grid,
    /// the normal problem's solution
    pub normal: NormalSolution,
    /// the tangential problem's solution
    pub tangential: TangentialSolution,
}

/// The Hertz gap coefficients (A, B) [1/m] of an ellipse with semi-axes a
/// (along x), b \[m\] under N \[N\] between quasi-identical bodies of combined
/// G \[Pa\] and ν [-] (module docs, M1).
pub fn hertz_gap_coefficients(a: f64, b: f64, normal_load: f64, shear_modulus: f64, poisson_ratio: f64) -> (f64, f64) {
    let e_star = shear_modulus / (1.0 - poisson_ratio);
    let k = normal_load / (2.0 * PI * e_star);
    let rd = |x: f64, y: f64, z: f64| ellip::elliprd(x, y, z).unwrap_or(f64::NAN);
    (k * rd(0.0, b * b, a * a), k * rd(0.0, a * a, b * b))
}

impl Exact {
    /// The model on an nx × ny grid with the default margin and options.
    pub fn new(nx: usize, ny: usize) -> Result<Self, CreepError> {
        let grid = ExactGrid { nx, ny };
        grid.validate()?;
        Ok(Exact {
            grid,
            ..Exact::default()
        })
    }

    /// The grid and gap for an elliptic patch (module docs). On coarse
    /// grids the margin is raised per axis to at least 2/(n − 2), so that
    /// the discrete contact (which reaches about one element beyond the
    /// ellipse) stays off the edge elements: with the default 0.1 this
    /// changes nothing from 22 elements up; below, a grid of 8 or 14
    /// elements would otherwise always end in `ContactAtGridEdge`.
    pub fn ellipse_gap(&self, e: &EllipticPatch) -> Result<(Grid, Vec<f64>), ExactError> {
        let margin = |n: usize| {
            if n > 2 {
                self.margin.max(2.0 / (n as f64 - 2.0))
            } else {
                self.margin
            }
        };
        let (ax, by) = (e.a * (1.0 + margin(self.grid.nx)), e.b * (1.0 + margin(self.grid.ny)));
        let grid = Grid::new(self.grid.nx, self.grid.ny, -ax, ax, -by, by)?;
        let (ca, cb) = hertz_gap_coefficients(e.a, e.b, e.normal_load, e.shear_modulus, e.poisson_ratio);
        if !(ca.is_finite() && cb.is_finite()) {
            return Err(ExactError::NonFiniteInput {
                index: usize::MAX,
                value: if ca.is_finite() { cb } else { ca },
            });
        }
        Ok((grid, gap::hertz(&grid, ca, cb)))
    }

    /// Normal problem and steady rolling on a patch: the full solution
    /// (for the CLI's maps). Always computed afresh (no cache; the
    /// [`CreepModel`] methods use the cache, module docs).
    pub fn solve_patch(
        &self,
        patch: &ContactPatch,
        friction: f64,
        creepage: Creepage,
    ) -> Result<ExactSolution, ExactError> {
        let prepared = self.prepare(patch)?;
        let tangential = solve_rolling(
            &*prepared.influence,
            &prepared.normal.pressure,
            friction,
            creepage,
            &self.tangential,
        )?;
        Ok(ExactSolution {
            grid: prepared.grid,
            normal: prepared.normal,
            tangential,
        })
    }

    /// The grid, influence matrices and normal solution of a patch.
    fn prepare(&self, patch: &ContactPatch) -> Result<Prepared, ExactError> {
        let (grid, gap, n, g, nu) = match patch {
            ContactPatch::Ellipse(e) => {
                let (grid, gap) = self.ellipse_gap(e)?;
                (grid, gap, e.normal_load, e.shear_modulus, e.poisson_ratio)
            }
            ContactPatch::Gap(p) => (p.grid, p.gap.clone(), p.normal_load, p.shear_modulus, p.poisson_ratio),
        };
        let body = HalfSpace::new(g, nu)?;
        let influence = self.cache.influence(&grid, &body);
        let normal = solve_normal(&*influence, &gap, NormalTarget::Load(n), &self.normal)?;
        Ok(Prepared {
            grid,
            influence,
            normal,
        })
    }

    /// [`Exact::prepare`] through the cache (module docs): a patch, grid
    /// and normal options seen among the last [`CACHE_ENTRIES`] are not
    /// solved again.
    fn prepare_cached(&self, patch: &ContactPatch) -> Result<Arc<Prepared>, ExactError> {
        let Some(key) = self.cache_key(patch) else {
            return self.prepare(patch).map(Arc::new);
        };
        let lock = || self.cache.0.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
        {
            let mut cache = lock();
            if let Some(pos) = cache.entries.iter().position(|(k, _)| *k == key) {
                // most recently used last
                let entry = cache.entries.remove(pos);
                let prepared = Arc::clone(&entry.1);
                cache.entries.push(entry);
                cache.hits += 1;
                return Ok(prepared);
            }
            cache.misses += 1;
        }
        // solved outside the lock: other threads are not held up
        let prepared = Arc::new(self.prepare(patch)?);
        let mut cache = lock();
        if !cache.entries.iter().any(|(k, _)| *k == key) {
            cache.entries.push((key, Arc::clone(&prepared)));
            while cache.entries.len() > CACHE_ENTRIES {
                cache.entries.remove(0);
            }
        }
        Ok(prepared)
    }

    /// The cache key of a patch on this model: the exact bit patterns of
    /// everything the normal solution depends on; `None` (not cached) above
    /// [`CACHE_MAX_ELEMENTS`] elements.
    fn cache_key(&self, patch: &ContactPatch) -> Option<CacheKey> {
        let o = &self.normal;
        let normal = (o.tolerance.to_bits(), o.max_iterations, o.allow_edge_contact);
        let (patch, elements) = match patch {
            ContactPatch::Ellipse(e) => (
                PatchKey::Ellipse {
                    bits: [e.a, e.b, e.normal_load, e.shear_modulus, e.poisson_ratio, self.margin].map(f64::to_bits),
                    nx: self.grid.nx,
                    ny: self.grid.ny,
                },
                self.grid.nx * self.grid.ny,
            ),
            ContactPatch::Gap(p) => (
                PatchKey::Gap {
                    bits: [
                        p.grid.dx,
                        p.grid.dy,
                        p.grid.x_min,
                        p.grid.y_min,
                        p.normal_load,
                        p.shear_modulus,
                        p.poisson_ratio,
                    ]
                    .map(f64::to_bits),
                    nx: p.grid.nx,
                    ny: p.grid.ny,
                    gap: p.gap.iter().map(|h| h.to_bits()).collect(),
                },
                p.grid.len(),
            ),
        };
        (elements <= CACHE_MAX_ELEMENTS).then_some(CacheKey { patch, normal })
    }

    /// Steady rolling on a cached patch.
    fn run(&self, input: &CreepInput) -> Result<(Arc<Prepared>, TangentialSolution), CreepError> {
        input.validate()?;
        if let ContactPatch::Ellipse(_) = input.patch {
            self.grid.validate()?;
            if !(self.margin >= 0.0 && self.margin <= 10.0) {
                return Err(CreepError::InvalidParameter {
                    model: MODEL,
                    name: "margin",
                    value: self.margin,
                    expected: "0 ≤ margin ≤ 10",
                });
            }
        }
        let prepared = self.prepare_cached(&input.patch).map_err(creep_error)?;
        if !self.warm_start {
            let tangential = solve_rolling(
                &*prepared.influence,
                &prepared.normal.pressure,
                input.friction,
                input.creepage,
                &self.tangential,
            )
            .map_err(creep_error)?;
            return Ok((prepared, tangential));
        }
        let key = GridKey::of(&prepared.grid);
        let start = self.cache.warm_start(&key);
        let tangential = solve_rolling_from(
            &*prepared.influence,
            &prepared.normal.pressure,
            input.friction,
            input.creepage,
            &self.tangential,
            start.as_ref().map(|t| TractionStart { tx: &t.0, ty: &t.1 }),
        )
        .map_err(creep_error)?;
        self.cache
            .store_warm_start(key, Arc::new((tangential.tx.clone(), tangential.ty.clone())));
        Ok((prepared, tangential))
    }
}

/// Entries of the cache of prepared patches (module docs): the left and
/// right wheel of a wheelset, each with a second contact, alternate.
pub const CACHE_ENTRIES: usize = 4;

/// Patches with more elements than this (256 × 256) are not cached: their
/// influence matrices take ~20 MB each, and the rolling solve dominates.
pub const CACHE_MAX_ELEMENTS: usize = 256 * 256;

/// A patch's grid, influence matrices and normal solution: everything
/// before the creepage enters.
struct Prepared {
    grid: Grid,
    influence: Arc<Influence>,
    normal: NormalSolution,
}

/// What a [`Prepared`] depends on, as exact bit patterns.
#[derive(PartialEq, Eq)]
struct CacheKey {
    patch: PatchKey,
    /// NormalOptions: tolerance bits, max_iterations, allow_edge_contact
    normal: (u64, usize, bool),
}

#[derive(PartialEq, Eq)]
enum PatchKey {
    /// a, b, N, G, ν, margin and the element counts
    Ellipse { bits: [u64; 6], nx: usize, ny: usize },
    /// dx, dy, x_min, y_min, N, G, ν, the counts and the gap
    Gap {
        bits: [u64; 7],
        nx: usize,
        ny: usize,
        gap: Vec<u64>,
    },
}

/// The cache of prepared patches of an [`Exact`] model and its clones
/// (module docs, "Cache"). It compares equal to any other cache: it never
/// changes a result.
#[derive(Clone, Default)]
pub struct PatchCache(Arc<Mutex<CacheInner>>);

#[derive(Default)]
struct CacheInner {
    /// most recently used last
    entries: Vec<(CacheKey, Arc<Prepared>)>,
    hits: usize,
    misses: usize,
    /// the last traction (tx, ty) solved on each of the last
    /// [`CACHE_ENTRIES`] grids, most recently used last ([`Exact::warm_start`])
    warm: Vec<(GridKey, WarmTraction)>,
    /// the influence coefficients of the last [`CACHE_ENTRIES`] grids and
    /// bodies (G, ν bits), most recently used last: a patch whose gap or
    /// load changes on the same grid (a curving contact's kept grid) does
    /// not rebuild them
    influences: Vec<(InfluenceKey, Arc<Influence>)>,
}

/// A grid and the bits of the body's G and ν.
type InfluenceKey = (GridKey, [u64; 2]);

/// A traction field (tx, ty) \[Pa\] kept for a warm start.
type WarmTraction = Arc<(Vec<f64>, Vec<f64>)>;

/// A grid as exact bit patterns: counts, element sizes, origin.
#[derive(Clone, Copy, PartialEq, Eq)]
struct GridKey {
    counts: (usize, usize),
    bits: [u64; 4],
}

impl GridKey {
    fn of(g: &Grid) -> GridKey {
        GridKey {
            counts: (g.nx, g.ny),
            bits: [g.dx, g.dy, g.x_min, g.y_min].map(f64::to_bits),
        }
    }
}

impl PartialEq for PatchCache {
    fn eq(&self, _: &PatchCache) -> bool {
        true
    }
}

impl std::fmt::Debug for PatchCache {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let s = self.statistics();
        write!(f, "PatchCache {{ hits: {}, misses: {} }}", s.hits, s.misses)
    }
}

impl PatchCache {
    fn lock(&self) -> std::sync::MutexGuard<'_, CacheInner> {
        self.0.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
    }

    /// The influence coefficients of `grid` for `body`, built once for the
    /// last [`CACHE_ENTRIES`] grids (module docs, "Cache"); grids above
    /// [`CACHE_MAX_ELEMENTS`] are built afresh every time.
    fn influence(&self, grid: &Grid, body: &HalfSpace) -> Arc<Influence> {
        if grid.len() > CACHE_MAX_ELEMENTS {
            return Arc::new(Influence::new(grid, body));
        }
        let key = (
            GridKey::of(grid),
            [body.shear_modulus.to_bits(), body.poisson_ratio.to_bits()],
        );
        if let Some((_, i)) = self.lock().influences.iter().find(|(k, _)| *k == key) {
            return Arc::clone(i);
        }
        let influence = Arc::new(Influence::new(grid, body));
        let mut inner = self.lock();
        inner.influences.retain(|(k, _)| *k != key);
        inner.influences.push((key, Arc::clone(&influence)));
        while inner.influences.len() > CACHE_ENTRIES {
            inner.influences.remove(0);
        }
        influence
    }

    /// The traction last solved on grid `key`, if any.
    fn warm_start(&self, key: &GridKey) -> Option<WarmTraction> {
        let inner = self.lock();
        inner
            .warm
            .iter()
            .rev()
            .find(|(k, _)| k == key)
            .map(|(_, t)| Arc::clone(t))
    }

    /// Keeps `traction` as the warm start of grid `key` (the last
    /// [`CACHE_ENTRIES`] grids).
    fn store_warm_start(&self, key: GridKey, traction: WarmTraction) {
        let mut inner = self.lock();
        inner.warm.retain(|(k, _)| *k != key);
        inner.warm.push((key, traction));
        while inner.warm.len() > CACHE_ENTRIES {
            inner.warm.remove(0);
        }
    }

    /// Hits and misses so far (this cache and the models sharing it).
    pub fn statistics(&self) -> CacheStatistics {
        let inner = self.0.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
        CacheStatistics {
            hits: inner.hits,
            misses: inner.misses,
        }
    }
}

/// Counts of a patch cache (module docs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CacheStatistics {
    /// evaluations that found their patch prepared
    pub hits: usize,
    /// evaluations that prepared their patch (and stored it)
    pub misses: usize,
}

impl Exact {
    /// The patch cache's counts so far (this model and its clones).
    pub fn cache_statistics(&self) -> CacheStatistics {
        self.cache.statistics()
    }
}

/// Kalker's spin–spin coefficient C33 [-] in the small-spin limit,
/// `Mz = −c⁴ G C33 φ` (c = √(ab)), computed by the exact theory for the
/// Hertzian ellipse of semi-axes a (along x), b \[m\] and Poisson's ratio ν
/// on `grid` (margin 0.1, as [`Exact::default`]). The spin creepage is
/// φ = 1e-9/c with μ = 1: every element sticks, so the result is the
/// linear theory's. It depends on a/b and ν only: the ellipse is scaled to
/// c = 5 mm with G = 80 GPa and N = 10 kN. The grid convergence is slow (about first order; docs/contact.md §9).
///
/// This is our own number, not a validated one: the crate holds no
/// independent C33 (no readable source of Kalker's C33 table was found);
/// the tests check only its structure (linearity, independence of G and N).
///
/// # Errors
/// Those of the normal and tangential solvers; [`ExactError::InvalidOption`]
/// (`"spin"`) if an element slipped (cannot happen for valid input).
pub fn c33_small_spin(a: f64, b: f64, nu: f64, grid: ExactGrid) -> Result<f64, ExactError> {
    let (g, n) = (80e9, 1e4);
    let c0 = (a * b).sqrt();
    if !(c0 > 0.0 && c0.is_finite()) {
        return Err(ExactError::NonFiniteInput {
            index: usize::MAX,
            value: c0,
        });
    }
    // C33 depends on a/b and ν only: solve the ellipse scaled to c = 5 mm,
    // a wheel/rail size for the chosen G and N
    let (a, b) = (a / c0 * 5e-3, b / c0 * 5e-3);
    let c = (a * b).sqrt();
    let phi = 1e-9 / c;
    let model = Exact {
        grid,
        ..Exact::default()
    };
    let patch = ContactPatch::Ellipse(EllipticPatch {
        a,
        b,
        normal_load: n,
        shear_modulus: g,
        poisson_ratio: nu,
        kalker: crate::KalkerCoefficients {
            c11: 0.0,
            c22: 0.0,
            c23: 0.0,
            c33: None,
        },
    });
    let s = model.solve_patch(&patch, 1.0, Creepage::new(0.0, 0.0, phi))?;
    if s.tangential.n_slip() > 0 {
        return Err(ExactError::InvalidOption {
            name: "spin",
            value: phi,
            expected: "no slip in the small-spin limit",
        });
    }
    Ok(-s.tangential.mz / (c.powi(4) * g * phi))
}

/// An [`ExactError`] as a [`CreepError`]: a non-positive load keeps the
/// interface's own variant, everything else is carried whole.
fn creep_error(e: ExactError) -> CreepError {
    match e {
        ExactError::NonPositiveLoad { load } => CreepError::InvalidNormalLoad { n: load },
        other => CreepError::Exact(other),
    }
}

/// The traction field as strips: one strip per run of consecutive contact
/// elements of a grid row, leading edge (largest x) first.
fn traction_field(grid: &Grid, pressure: &[f64], t: &TangentialSolution) -> TractionField {
    let mut strips = Vec::new();
    for j in 0..grid.ny {
        let mut current: Option<TractionStrip> = None;
        for i in (0..grid.nx).rev() {
            let k = grid.index(i, j);
            let state = match t.state[k] {
                ElementState::Exterior => None,
                ElementState::Stick => Some(CellState::Stick),
                ElementState::Slip => Some(CellState::Slip),
            };
            match state {
                Some(state) => {
                    let strip = current.get_or_insert_with(|| TractionStrip {
                        y: grid.y(j),
                        dy: grid.dy,
                        x_lead: grid.x(i) + 0.5 * grid.dx,
                        dx: grid.dx,
                        cells: Vec::new(),
                    });
                    strip.cells.push(TractionCell {
                        x: grid.x(i),
                        pressure: pressure[k],
                        tx: t.tx[k],
                        ty: t.ty[k],
                        state,
                    });
                }
                None => strips.extend(current.take()),
            }
        }
        strips.extend(current.take());
    }
    TractionField { strips }
}

impl CreepModel for Exact {
    fn name(&self) -> &'static str {
        MODEL
    }

    fn forces(&self, input: &CreepInput) -> Result<CreepForces, CreepError> {
        let (_, t) = self.run(input)?;
        Ok(CreepForces {
            fx: t.fx,
            fy: t.fy,
            mz: Some(t.mz),
        })
    }

    fn solve(&self, input: &CreepInput) -> Result<CreepSolution, CreepError> {
        let (p, t) = self.run(input)?;
        Ok(CreepSolution {
            forces: CreepForces {
                fx: t.fx,
                fy: t.fy,
                mz: Some(t.mz),
            },
            traction: Some(traction_field(&p.grid, &p.normal.pressure, &t)),
        })
    }
}
