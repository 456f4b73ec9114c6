//! The `creep` study (`wheelrail creep CASE.toml`): creep forces of one contact patch from one or
//! several creep-force models, at one creepage or along a sweep of ξ, η or φ.
//!
//! Outputs (docs/case-files.md, `[creep]`): `creep.csv` (one row per model
//! and point), `creep.svg` (normalised force against normalised creepage:
//! the thesis' Figure 7 for our models), `creep_components.svg` (Fx, Fy, Mz)
//! and, when FASTSIM is among the
//! models, `traction_map.svg` / `traction_map.csv` (its traction field with
//! the adhesion region outlined). `--json` prints an array with one object
//! per evaluation. `exact` (Kalker's exact theory, boundary elements) is
//! evaluated only when listed: [`MAX_WORK`] counts an element as some 500
//! FASTSIM cells ([`exact_work`]).

use crate::case::{choice, CaseFile};
use crate::hertz;
use crate::models::{RawModels, Use};
use anyhow::{anyhow, bail, Context, Result};
use serde::Serialize;
use wheelrail_contact::creep::{
    CreepForces, CreepInput, CreepModel, Creepage, EllipticPatch, ExactSpec, Fastsim, ModelKind, ModelSpec, Polach,
    TractionField, MAX_CREEPAGE, MAX_SPIN_CREEPAGE,
};
use wheelrail_contact::{CreepMatrix, HertzSolution};
use wheelrail_core::fmt::Sig;
use wheelrail_core::{Dimension, RawQuantity};

/// The models evaluated when `[creep] models` is not given (all but `exact`,
/// whose cost is another order).
pub const DEFAULT_MODELS: [ModelKind; 4] = [
    ModelKind::Linear,
    ModelKind::Heuristic,
    ModelKind::Fastsim,
    ModelKind::Polach,
];

/// The work of one exact-theory element per evaluation, in FASTSIM cells,
/// per binary digit of the element count: an evaluation of n elements
/// counts `n · 50 · log2(n)` cells, a little above the measured cost
/// (docs/contact.md, "Performance").
pub const EXACT_ELEMENT_WORK_PER_LOG2: u64 = 50;

/// The FASTSIM-cell work of one exact evaluation on an nx × ny grid.
pub fn exact_work(nx: usize, ny: usize) -> u64 {
    let n = (nx * ny) as u64;
    n * EXACT_ELEMENT_WORK_PER_LOG2 * u64::from(n.max(2).ilog2())
}

/// Which creepage a sweep varies.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Swept {
    Xi,
    Eta,
    Phi,
}

impl Swept {
    fn name(self) -> &'static str {
        match self {
            Swept::Xi => "xi",
            Swept::Eta => "eta",
            Swept::Phi => "phi",
        }
    }
    fn set(self, c: Creepage, v: f64) -> Creepage {
        match self {
            Swept::Xi => Creepage { xi: v, ..c },
            Swept::Eta => Creepage { eta: v, ..c },
            Swept::Phi => Creepage { phi: v, ..c },
        }
    }
}

/// A sweep of one creepage from `from` to `to` in `points` equal steps.
#[derive(Clone, Copy, Debug)]
pub struct Sweep {
    pub swept: Swept,
    pub from: f64,
    pub to: f64,
    pub points: usize,
}

/// A validated `[creep]` case in SI.
#[derive(Debug)]
pub struct CreepCase {
    pub title: Option<String>,
    /// where the patch came from, for the summary
    pub patch_source: String,
    pub patch: EllipticPatch,
    pub friction: f64,
    /// ξ, η, φ of a single evaluation, or the fixed ones of a sweep
    pub base: Creepage,
    pub sweep: Option<Sweep>,
    pub models: Vec<Box<dyn CreepModel>>,
    /// the creepage of the FASTSIM traction map
    pub map_creepage: Creepage,
    /// FASTSIM's options (for the traction map and the work estimate)
    pub fastsim: Fastsim,
    /// the exact model's options (for the work estimate)
    pub exact: ExactSpec,
}

/// One evaluation, as `--json` prints it (SI; `mz` null where the model has none).
#[derive(Clone, Debug, Serialize)]
pub struct Evaluation {
    pub model: String,
    pub xi: f64,
    pub eta: f64,
    /// φ \[1/m\]
    pub phi: f64,
    /// Fx \[N\] on the wheel
    pub fx: f64,
    /// Fy \[N\] on the wheel
    pub fy: f64,
    /// Mz [N·m] on the wheel
    pub mz: Option<f64>,
    /// μN \[N\]
    pub mu_n: f64,
}

impl Evaluation {
    /// The record of `model`'s forces `f` at creepage `c`; + 0.0 turns an
    /// exact −0 into 0, so a zero prints without a sign.
    pub fn new(model: &str, c: Creepage, f: &CreepForces, mu_n: f64) -> Evaluation {
        Evaluation {
            model: model.to_string(),
            xi: c.xi + 0.0,
            eta: c.eta + 0.0,
            phi: c.phi + 0.0,
            fx: f.fx + 0.0,
            fy: f.fy + 0.0,
            mz: f.mz.map(|v| v + 0.0),
            mu_n,
        }
    }
}

/// The models named in a case file, in the order given, with their options.
pub fn build_models(
    case: &CaseFile,
    names: &[String],
    fastsim: Fastsim,
    polach: Polach,
    exact: ExactSpec,
    raw_models: &RawModels,
) -> Result<Vec<Box<dyn CreepModel>>> {
    let mut models: Vec<Box<dyn CreepModel>> = Vec::new();
    for (i, name) in names.iter().enumerate() {
        let spec = match ModelKind::from_name(name) {
            Some(ModelKind::Linear) => ModelSpec::Linear,
            Some(ModelKind::Heuristic) => ModelSpec::Heuristic,
            Some(ModelKind::Fastsim) => ModelSpec::Fastsim(fastsim),
            Some(ModelKind::Polach) => ModelSpec::Polach(polach),
            Some(ModelKind::Exact) => ModelSpec::Exact(exact),
            Some(ModelKind::Table) => raw_models.spec(case, Use::Creep, ModelKind::Table)?,
            None => bail!(
                "{}: unknown creep model \"{}\"; expected one of {}",
                case.at("creep", &format!("models[{i}]")),
                name.trim().to_ascii_lowercase(),
                ModelKind::names()
            ),
        };
        if models.iter().any(|o| o.name() == spec.name()) {
            bail!(
                "{}: model \"{}\" is listed twice",
                case.at("creep", "models"),
                spec.name()
            );
        }
        // the options were checked against their keys when read
        models.push(
            spec.build()
                .map_err(|e| anyhow!("{}: {e}", case.at(&format!("creep.{}", spec.name()), "")))?,
        );
    }
    if models.is_empty() {
        bail!("{}: list at least one model", case.at("creep", "models"));
    }
    Ok(models)
}

fn dimensionless(case: &CaseFile, key: &str, raw: &Option<RawQuantity>) -> Result<f64> {
    let v = case.optional("creep", key, raw, Dimension::Dimensionless, 0.0)?;
    finite(case, key, v)
}

fn finite(case: &CaseFile, key: &str, v: f64) -> Result<f64> {
    if !v.is_finite() {
        bail!(
            "{}: must be a finite number, got {v}",
            case.at("creep", key),
            v = Sig(v)
        );
    }
    Ok(v)
}

/// The semi-axes a `[patch]` may have \[m\]: wheel/rail patches are a few
/// millimetres; beyond these bounds c³ and c⁴ of the creep coefficients
/// run out of `f64` long before (a = 1e300 m gave NaN forces).
const PATCH_SEMI_AXES: (f64, f64) = (1e-6, 1.0);

/// The smallest mean pressure N/(πab) of a `[patch]` \[Pa\]: below it the
/// exact theory's solver loses its scale (N = 1e-300 N gave "residual inf").
const PATCH_MIN_PRESSURE: f64 = 1.0;

/// Reads and validates `[creep]` with its patch (`[hertz]` or `[patch]`).
pub fn load_case(case: &CaseFile) -> Result<CreepCase> {
    let Some(c) = case.raw.creep.as_ref() else {
        bail!("{}: no [creep] section (see docs/case-files.md)", case.path.display());
    };
    for (section, given) in [
        ("wheelset", case.raw.wheelset.is_some()),
        ("track", case.raw.track.is_some()),
        ("geometry", case.raw.geometry.is_some()),
    ] {
        if given {
            bail!(
                "{}: [{section}] is not used by `wheelrail creep` (the patch comes from [hertz] or [patch]); remove it",
                case.path.display()
            );
        }
    }
    let materials = case.materials()?;
    let (patch, patch_source) = match (&case.raw.hertz, &case.raw.patch) {
        (Some(_), Some(_)) => bail!(
            "{}: give the contact patch either by [hertz] (radii and load) or by [patch] (a, b, load), not both",
            case.path.display()
        ),
        (None, None) => bail!(
            "{}: no contact patch: add [hertz] (radii and load) or [patch] (a, b, normal_load)",
            case.path.display()
        ),
        (Some(_), None) => {
            let hc = hertz::load_case(case)?;
            let h = HertzSolution::solve(&hc.geometry, hc.normal_load, &hc.materials)
                .with_context(|| case.at("hertz", hc.geometry_keys))?;
            let patch = EllipticPatch::from_hertz(&h, hc.normal_load, &materials)
                .with_context(|| case.at("hertz", "normal_load"))?;
            (patch, "Hertz solution of [hertz]".to_string())
        }
        (None, Some(p)) => {
            let a = case.positive("patch", "a", &p.a, Dimension::Length)?;
            let b = case.positive("patch", "b", &p.b, Dimension::Length)?;
            let n = case.positive("patch", "normal_load", &p.normal_load, Dimension::Force)?;
            for (key, v) in [("a", a), ("b", b)] {
                if !(PATCH_SEMI_AXES.0..=PATCH_SEMI_AXES.1).contains(&v) {
                    bail!(
                        "{}: a semi-axis of {} m is not a wheel/rail contact patch's (a few millimetres; accepted {} … {} m): check the unit",
                        case.at("patch", key),
                        Sig(v),
                        Sig(PATCH_SEMI_AXES.0),
                        Sig(PATCH_SEMI_AXES.1)
                    );
                }
            }
            let g = materials.combined_shear_modulus();
            let p_mean = n / (std::f64::consts::PI * a * b);
            if !(PATCH_MIN_PRESSURE..=g).contains(&p_mean) {
                bail!(
                    "{}: N = {} N on the patch {} × {} m is a mean pressure of {} Pa, outside {} Pa … G = {} Pa (above G no small-strain elastic contact; below, no force a creep model resolves)",
                    case.at("patch", "normal_load"),
                    Sig(n),
                    Sig(a),
                    Sig(b),
                    Sig(p_mean),
                    Sig(PATCH_MIN_PRESSURE),
                    Sig(g)
                );
            }
            let patch = EllipticPatch::new(
                a,
                b,
                n,
                materials.combined_shear_modulus(),
                materials.combined_poisson_ratio(),
            )
            .with_context(|| case.at("patch", "a / b"))?;
            (patch, "[patch] semi-axes".to_string())
        }
    };
    let friction = case.positive("creep", "friction", &c.friction, Dimension::Dimensionless)?;
    if friction > 5.0 {
        bail!(
            "{}: μ = {friction} is not a friction coefficient of metals (expected 0 < μ ≤ 5; dry wheel/rail 0.3–0.6)",
            case.at("creep", "friction"),
            friction = Sig(friction)
        );
    }
    let phi = case.optional("creep", "phi", &c.phi, Dimension::InverseLength, 0.0)?;
    let base = Creepage::new(
        dimensionless(case, "xi", &c.xi)?,
        dimensionless(case, "eta", &c.eta)?,
        finite(case, "phi", phi)?,
    );
    let sweep = match &c.sweep {
        None => None,
        Some(s) => {
            let swept = choice(
                case,
                ("creep.sweep", "creepage"),
                &s.creepage,
                "a creepage",
                &[
                    ("xi", Swept::Xi, "longitudinal"),
                    ("eta", Swept::Eta, "lateral"),
                    ("phi", Swept::Phi, "spin"),
                ],
            )?;
            let dim = if swept == Swept::Phi {
                Dimension::InverseLength
            } else {
                Dimension::Dimensionless
            };
            let from = case.quantity("creep.sweep", "from", &s.from, dim)?;
            let to = case.quantity("creep.sweep", "to", &s.to, dim)?;
            if !(from.is_finite() && to.is_finite()) || from == to {
                bail!(
                    "{}: need two different finite ends, got {from} and {to}",
                    case.at("creep.sweep", "from / to"),
                    from = Sig(from),
                    to = Sig(to)
                );
            }
            let points = s.points.unwrap_or(101);
            if !(2..=100_000).contains(&points) {
                bail!(
                    "{}: expected 2 … 100000 points, got {points}",
                    case.at("creep.sweep", "points")
                );
            }
            let given = match swept {
                Swept::Xi => c.xi.is_some(),
                Swept::Eta => c.eta.is_some(),
                Swept::Phi => c.phi.is_some(),
            };
            if given {
                bail!(
                    "{}: {} is swept by [creep.sweep]; remove the fixed value",
                    case.at("creep", swept.name()),
                    swept.name()
                );
            }
            Some(Sweep {
                swept,
                from,
                to,
                points,
            })
        }
    };
    let raw_models = RawModels {
        fastsim: c.fastsim.as_ref(),
        polach: c.polach.as_ref(),
        exact: c.exact.as_ref(),
        table: c.table.as_ref(),
    };
    let fastsim = raw_models.fastsim(case, Use::Creep)?;
    let polach = raw_models.polach(case, Use::Creep)?;
    let names: Vec<String> = match &c.models {
        Some(m) => m.clone(),
        None => DEFAULT_MODELS.iter().map(|k| k.name().to_string()).collect(),
    };
    let exact = raw_models.exact(case, Use::Creep)?;
    let models = build_models(case, &names, fastsim, polach, exact, &raw_models)?;
    let listed = |name: &str| models.iter().any(|m| m.name() == name);
    for (section, given, model) in [
        ("creep.fastsim", c.fastsim.is_some(), "fastsim"),
        ("creep.traction_map", c.traction_map.is_some(), "fastsim"),
        ("creep.polach", c.polach.is_some(), "polach"),
        ("creep.exact", c.exact.is_some(), "exact"),
        ("creep.table", c.table.is_some(), "table"),
    ] {
        if given && !listed(model) {
            bail!(
                "{}: [{section}] is given but \"{model}\" is not in [creep] models, so it would be ignored",
                case.path.display()
            );
        }
    }
    // the sweep's ends first: a map point derived from them must not be blamed on another key
    if let Some(s) = sweep {
        let limit = if s.swept == Swept::Phi {
            MAX_SPIN_CREEPAGE
        } else {
            MAX_CREEPAGE
        };
        for (key, v) in [("from", s.from), ("to", s.to)] {
            if v.abs() > limit {
                bail!(
                    "{}: {v} is beyond the accepted ±{limit}",
                    case.at("creep.sweep", key),
                    v = Sig(v),
                    limit = Sig(limit)
                );
            }
        }
    }
    let check = |section: &str, key: &str, v: f64, limit: f64| -> Result<()> {
        if v.abs() > limit {
            bail!(
                "{}: {v} is beyond the accepted ±{limit}",
                case.at(section, key),
                v = Sig(v),
                limit = Sig(limit)
            );
        }
        Ok(())
    };
    for (key, v, limit) in [
        ("xi", base.xi, MAX_CREEPAGE),
        ("eta", base.eta, MAX_CREEPAGE),
        ("phi", base.phi, MAX_SPIN_CREEPAGE),
    ] {
        check("creep", key, v, limit)?;
    }
    // default map point: the fixed creepages, and for the swept one the
    // middle of the sweep, or, when the sweep passes through zero, half its
    // end of larger magnitude (not the zero creepage of a symmetric sweep)
    let map_default = match sweep {
        Some(s) => {
            let v = if s.from * s.to <= 0.0 {
                0.5 * if s.to.abs() >= s.from.abs() { s.to } else { s.from }
            } else {
                0.5 * (s.from + s.to)
            };
            s.swept.set(base, v)
        }
        None => base,
    };
    let map_creepage = match &c.traction_map {
        Some(m) => {
            let d = map_default;
            let phi = case.optional("creep.traction_map", "phi", &m.phi, Dimension::InverseLength, d.phi)?;
            let map = Creepage::new(
                case.optional("creep.traction_map", "xi", &m.xi, Dimension::Dimensionless, d.xi)?,
                case.optional("creep.traction_map", "eta", &m.eta, Dimension::Dimensionless, d.eta)?,
                phi,
            );
            for (key, v, limit) in [
                ("xi", map.xi, MAX_CREEPAGE),
                ("eta", map.eta, MAX_CREEPAGE),
                ("phi", map.phi, MAX_SPIN_CREEPAGE),
            ] {
                if !v.is_finite() {
                    bail!(
                        "{}: must be a finite number, got {v}",
                        case.at("creep.traction_map", key),
                        v = Sig(v)
                    );
                }
                check("creep.traction_map", key, v, limit)?;
            }
            map
        }
        None => map_default,
    };
    let cc = CreepCase {
        title: case.raw.title.clone(),
        patch_source,
        patch,
        friction,
        base,
        sweep,
        models,
        map_creepage,
        fastsim,
        exact,
    };
    // 5e10 FASTSIM cells is ~15 minutes (docs/contact.md, "Performance")
    if cc.work() > MAX_WORK {
        bail!(
            "{}: {} points × ({}×{} FASTSIM cells{}) is {:.1e} cell evaluations (limit {MAX_WORK:e}, ~15 min); use fewer [creep.sweep] points or a coarser [creep.fastsim] / [creep.exact] grid",
            case.path.display(),
            cc.creepages().len(),
            cc.fastsim.grid.nx,
            cc.fastsim.grid.ny,
            if listed_exact(&cc) {
                format!(
                    " + {}×{} exact elements, counted as {} cells",
                    cc.exact.grid.nx,
                    cc.exact.grid.ny,
                    exact_work(cc.exact.grid.nx, cc.exact.grid.ny)
                )
            } else {
                String::new()
            },
            cc.work() as f64
        );
    }
    Ok(cc)
}

fn listed_exact(cc: &CreepCase) -> bool {
    cc.models.iter().any(|m| m.name() == "exact")
}

/// The most FASTSIM cell evaluations one run may ask for.
pub const MAX_WORK: u64 = 50_000_000_000;

impl CreepCase {
    /// The creepages evaluated, in order.
    pub fn creepages(&self) -> Vec<Creepage> {
        match self.sweep {
            None => vec![self.base],
            Some(s) => (0..s.points)
                .map(|i| {
                    let t = i as f64 / (s.points - 1) as f64;
                    s.swept.set(self.base, s.from + t * (s.to - s.from))
                })
                .collect(),
        }
    }

    fn input(&self, creepage: Creepage) -> CreepInput {
        CreepInput::ellipse(self.patch, self.friction, creepage)
    }

    /// The normalised creepage of the plots: the linear theory's force of
    /// the swept creepage alone over μN, c²GC11 ξ/(μN), c²GC22 η/(μN) or
    /// c³GC23 φ/(μN) (signed); without a sweep, ξ's. The linear theory is
    /// the diagonal when the other two creepages are zero.
    pub fn normalised_creepage(&self, creepage: Creepage) -> f64 {
        let p = &self.patch;
        let m = CreepMatrix::from_coefficients(p.a, p.b, p.shear_modulus, &p.kalker);
        let swept = self.sweep.map(|s| s.swept).unwrap_or(Swept::Xi);
        let f = match swept {
            Swept::Xi => m.f33 * creepage.xi,
            Swept::Eta => m.f11 * creepage.eta,
            Swept::Phi => m.f12 * creepage.phi,
        };
        f / (self.friction * p.normal_load)
    }

    /// Every model at every creepage.
    pub fn evaluate(&self) -> Result<Vec<Evaluation>> {
        self.evaluate_with(|| {})
    }

    /// A rough count of the work, in FASTSIM cells (an exact-theory
    /// evaluation counts [`exact_work`]; other models count 1 per point).
    pub fn work(&self) -> u64 {
        let per_point: u64 = self
            .models
            .iter()
            .map(|m| {
                if m.name() == "fastsim" {
                    (self.fastsim.grid.nx * self.fastsim.grid.ny) as u64
                } else if m.name() == "exact" {
                    exact_work(self.exact.grid.nx, self.exact.grid.ny)
                } else {
                    1
                }
            })
            .sum();
        per_point * self.creepages().len() as u64
    }

    /// [`evaluate`](Self::evaluate), calling `tick` after each evaluation.
    pub fn evaluate_with(&self, mut tick: impl FnMut()) -> Result<Vec<Evaluation>> {
        let mu_n = self.friction * self.patch.normal_load;
        let mut out = Vec::new();
        for m in &self.models {
            for c in self.creepages() {
                let f = m.forces(&self.input(c)).with_context(|| {
                    // the exact theory's failures (grid edge, convergence) depend on its keys
                    let grid = if m.name() == "exact" {
                        format!(
                            " on its [creep.exact] grid nx × ny = {} × {}, margin = {}",
                            self.exact.grid.nx,
                            self.exact.grid.ny,
                            Sig(self.exact.margin)
                        )
                    } else {
                        String::new()
                    };
                    format!(
                        "{} model at ξ = {}, η = {}, φ = {} 1/m{grid}",
                        m.name(),
                        Sig(c.xi),
                        Sig(c.eta),
                        Sig(c.phi)
                    )
                })?;
                let finite = f.fx.is_finite() && f.fy.is_finite() && f.mz.is_none_or(f64::is_finite);
                if !finite {
                    bail!(
                        "{} model at ξ = {}, η = {}, φ = {} 1/m gave a non-finite force (Fx = {} N, Fy = {} N, Mz = {})",
                        m.name(),
                        Sig(c.xi),
                        Sig(c.eta),
                        Sig(c.phi),
                        Sig(f.fx),
                        Sig(f.fy),
                        f.mz.map_or_else(|| "none".to_string(), |v| format!("{} N·m", Sig(v)))
                    );
                }
                out.push(Evaluation::new(m.name(), c, &f, mu_n));
                tick();
            }
        }
        Ok(out)
    }

    /// The FASTSIM traction field at the map creepage, when FASTSIM is listed.
    pub fn traction_map(&self) -> Result<Option<TractionField>> {
        if !self.models.iter().any(|m| m.name() == "fastsim") {
            return Ok(None);
        }
        let s = self
            .fastsim
            .solve(&self.input(self.map_creepage))
            .context("FASTSIM traction map")?;
        Ok(s.traction)
    }
}

/// The whole study of a case file: validation, every model at every
/// creepage (`tick` after each evaluation) and the finiteness check; what
/// `wheelrail creep --json` prints.
pub fn study(file: &CaseFile, tick: impl FnMut()) -> Result<Vec<Evaluation>> {
    evaluate_checked(file, &load_case(file)?, tick)
}

/// [`CreepCase::evaluate_with`] with its error named by the file and the
/// finiteness check of [`study`], on a case already validated.
pub fn evaluate_checked(file: &CaseFile, case: &CreepCase, tick: impl FnMut()) -> Result<Vec<Evaluation>> {
    let evals = case
        .evaluate_with(tick)
        .with_context(|| file.path.display().to_string())?;
    crate::finite::check_finite(&format!("{}: the creep forces", file.path.display()), &evals)?;
    Ok(evals)
}
