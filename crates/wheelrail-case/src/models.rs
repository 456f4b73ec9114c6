//! The creep-model sections of a case file: one raw schema per model
//! ([`RawFastsim`], [`RawPolach`], [`RawExact`]), the same under `[creep.*]`
//! (`wheelrail creep`) and `[curving.*]` (`wheelrail curve`), converted to
//! the library's [`ModelSpec`] here and nowhere else.
//!
//! The model's own rules live in [`ModelSpec::validate`]; an error it
//! returns is reported against the `[section] key` the user wrote. What a
//! program adds is its defaults and the cost it accepts ([`Use`]): curving
//! solves every contact at every Newton evaluation, so its grids are
//! coarser and bounded tighter. Keys, units and defaults: docs/case-files.md.

use crate::case::{choice, CaseFile};
use anyhow::{anyhow, bail, Result};

/// FASTSIM grids with fewer cells than this along an axis get a warning:
/// its linear-regime forces are off by about 1/(2n²) (+2 % at 5 cells).
pub const FASTSIM_WARN_CELLS: usize = 5;
use serde::Deserialize;
use wheelrail_contact::creep::fastsim::{FlexibilityWeighting, TractionBound};
use wheelrail_contact::creep::{
    ExactSpec, Fastsim, FastsimGrid, ModelKind, ModelSpec, Polach, PolachFrictionDecay, Table,
};
use wheelrail_contact::exact::model::ExactGrid;
use wheelrail_contact::CreepError;
use wheelrail_core::{Dimension, RawQuantity};

/// `[creep.fastsim]` / `[curving.fastsim]`: FASTSIM's grid, flexibility
/// weighting and traction bound.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawFastsim {
    pub nx: Option<usize>,
    pub ny: Option<usize>,
    /// "separate" (L1, L2, L3) or "weighted" (Kalker's single L)
    pub weighting: Option<String>,
    /// "parabolic" or "elliptic"
    pub bound: Option<String>,
}

/// `[creep.polach]` / `[curving.polach]`: Polach's reduction factors and
/// friction decay.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawPolach {
    pub k_a: Option<RawQuantity>,
    pub k_s: Option<RawQuantity>,
    /// friction decay μ = μ0 [(1 − A) e^(−B w) + A]: A
    pub decay_a: Option<RawQuantity>,
    /// B, a bare number in s/m
    pub decay_b: Option<f64>,
    /// V, the rolling speed turning creepage into slip velocity
    pub speed: Option<RawQuantity>,
}

/// `[creep.exact]` / `[curving.exact]`: the exact theory's grid, margin and
/// spin offset.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawExact {
    pub nx: Option<usize>,
    pub ny: Option<usize>,
    /// potential contact area = the ellipse's box × (1 + margin)
    pub margin: Option<RawQuantity>,
    /// CONTACT's facphi: the spin creepage taken at x + f·dx of each element
    pub spin_offset: Option<RawQuantity>,
}

/// `[creep.table]` / `[curving.table]`: the table file of the `table`
/// model (default: the shipped table of the exact theory).
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawTableModel {
    /// a table file written by `wheelrail table build`, relative to the case file
    pub file: Option<String>,
}

/// The model sections given under one program section.
#[derive(Clone, Copy, Debug, Default)]
pub struct RawModels<'a> {
    pub fastsim: Option<&'a RawFastsim>,
    pub polach: Option<&'a RawPolach>,
    pub exact: Option<&'a RawExact>,
    pub table: Option<&'a RawTableModel>,
}

/// The program the models are read for: its section, defaults and limits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Use {
    /// `wheelrail creep`, `[creep.*]`
    Creep,
    /// `wheelrail curve`, `[curving.*]`
    Curving,
    /// `wheelrail table build`, `[table.*]`: the model tabulated
    Table,
}

/// FASTSIM's default grid in `wheelrail creep` (the library's 50 × 50).
pub const CREEP_FASTSIM_GRID: usize = 50;
/// FASTSIM's default grid in curving (per contact, per Newton evaluation).
pub const CURVE_FASTSIM_GRID: usize = 20;
/// The exact theory's default grid in curving (per contact, per Newton evaluation).
pub const CURVE_EXACT_GRID: usize = 16;

impl Use {
    /// `creep` or `curving`.
    pub fn section(self) -> &'static str {
        match self {
            Use::Creep => "creep",
            Use::Curving => "curving",
            Use::Table => "table",
        }
    }

    fn sub(self, model: ModelKind) -> String {
        format!("{}.{}", self.section(), model.name())
    }

    fn fastsim_grid(self) -> usize {
        match self {
            Use::Creep | Use::Table => CREEP_FASTSIM_GRID,
            Use::Curving => CURVE_FASTSIM_GRID,
        }
    }

    fn exact_grid(self) -> ExactGrid {
        match self {
            // the model's own 64 × 64 (wheelrail_contact::exact::model)
            Use::Creep | Use::Table => ExactGrid::default(),
            Use::Curving => ExactGrid {
                nx: CURVE_EXACT_GRID,
                ny: CURVE_EXACT_GRID,
            },
        }
    }
}

/// The case-file key of a parameter [`ModelSpec::validate`] names.
fn key_of(model: ModelKind, name: &str) -> &str {
    match (model, name) {
        (ModelKind::Polach, "a_ratio") => "decay_a",
        (ModelKind::Polach, "b_coeff") => "decay_b",
        _ => name,
    }
}

/// The spec's own rules, reported against `[section] key`.
fn validated(case: &CaseFile, use_: Use, spec: ModelSpec) -> Result<ModelSpec> {
    spec.validate().map_err(|e| {
        let section = use_.sub(spec.kind());
        match e {
            CreepError::InvalidParameter { name, .. } => {
                anyhow!("{}: {e}", case.at(&section, key_of(spec.kind(), name)))
            }
            _ => anyhow!("{}: {e}", case.at(&section, "")),
        }
    })?;
    Ok(spec)
}

impl RawModels<'_> {
    /// The spec of `kind` from its section (defaults where a key or the
    /// section is absent), checked by its rules and by the limits of `use_`.
    pub fn spec(&self, case: &CaseFile, use_: Use, kind: ModelKind) -> Result<ModelSpec> {
        match kind {
            ModelKind::Linear => Ok(ModelSpec::Linear),
            ModelKind::Heuristic => Ok(ModelSpec::Heuristic),
            ModelKind::Fastsim => self.fastsim(case, use_).map(ModelSpec::Fastsim),
            ModelKind::Polach => self.polach(case, use_).map(ModelSpec::Polach),
            ModelKind::Exact => self.exact(case, use_).map(ModelSpec::Exact),
            ModelKind::Table => self.table(case, use_).map(ModelSpec::Table),
        }
    }

    /// The table model from `[<use>.table] file`, or the shipped table.
    pub fn table(&self, case: &CaseFile, use_: Use) -> Result<Table> {
        match self.table.and_then(|t| t.file.as_deref()) {
            None => Ok(Table::new(wheelrail_contact::creep::table::shipped())),
            Some(f) => {
                let path = case.dir().join(f);
                let t = crate::table::read_table(&path)
                    .map_err(|e| anyhow!("{}: {e:#}", case.at(&use_.sub(ModelKind::Table), "file")))?;
                Ok(Table::new(std::sync::Arc::new(t)))
            }
        }
    }

    /// FASTSIM from `[<use>.fastsim]`; fewer than [`FASTSIM_WARN_CELLS`]
    /// cells along an axis get a warning.
    pub fn fastsim(&self, case: &CaseFile, use_: Use) -> Result<Fastsim> {
        let section = use_.sub(ModelKind::Fastsim);
        let fs = self.fastsim;
        let n = use_.fastsim_grid();
        let mut f = Fastsim {
            grid: FastsimGrid {
                nx: fs.and_then(|f| f.nx).unwrap_or(n),
                ny: fs.and_then(|f| f.ny).unwrap_or(n),
            },
            ..Fastsim::default()
        };
        if let Some(w) = fs.and_then(|f| f.weighting.as_deref()) {
            f.weighting = choice(
                case,
                (&section, "weighting"),
                w,
                "a flexibility weighting",
                &[
                    ("separate", FlexibilityWeighting::Separate, "L1, L2, L3"),
                    ("weighted", FlexibilityWeighting::Weighted, "Kalker's single L"),
                ],
            )?;
        }
        if let Some(b) = fs.and_then(|f| f.bound.as_deref()) {
            f.bound = choice(
                case,
                (&section, "bound"),
                b,
                "a traction bound",
                &[
                    ("parabolic", TractionBound::Parabolic, "Kalker's simplified theory"),
                    ("elliptic", TractionBound::Elliptic, "Hertz pressure"),
                ],
            )?;
        }
        validated(case, use_, ModelSpec::Fastsim(f))?;
        for (key, n) in [("nx", f.grid.nx), ("ny", f.grid.ny)] {
            if n < FASTSIM_WARN_CELLS {
                crate::warn::emit(format!(
                    "{}: {n} FASTSIM cells: in the linear regime FASTSIM's forces are off by about 1/(2n²) in the cell count n (against Kalker's linear theory on the thesis' Example #1: +50 % at 1, +12.5 % at 2, +3.1 % at 4, +0.5 % at 10 cells); use {FASTSIM_WARN_CELLS} or more",
                    case.at(&section, key)
                ));
            }
        }
        if use_ == Use::Curving {
            for (key, n) in [("nx", f.grid.nx), ("ny", f.grid.ny)] {
                if !(2..=400).contains(&n) {
                    bail!("{}: expected 2 … 400 cells, got {n}", case.at(&section, key));
                }
            }
        }
        Ok(f)
    }

    /// Polach's method from `[<use>.polach]`. An unset k_s follows a k_a
    /// below the default k_s (Polach requires k_S ≤ k_A). Curving has no
    /// friction decay: its slip velocity would need each point's speed.
    pub fn polach(&self, case: &CaseFile, use_: Use) -> Result<Polach> {
        let section = use_.sub(ModelKind::Polach);
        let mut p = Polach::default();
        let Some(raw) = self.polach else {
            return Ok(p);
        };
        if let Some(k) = &raw.k_a {
            p.k_a = case.quantity(&section, "k_a", k, Dimension::Dimensionless)?;
        }
        p.k_s = match &raw.k_s {
            Some(k) => case.quantity(&section, "k_s", k, Dimension::Dimensionless)?,
            None => p.k_s.min(p.k_a),
        };
        match (&raw.decay_a, raw.decay_b, &raw.speed) {
            (None, None, None) => {}
            _ if use_ == Use::Curving => bail!(
                "{}: the friction decay is not available in curving (its slip velocity would need the speed of each point); remove decay_a, decay_b and speed",
                case.at(&section, "decay_a / decay_b / speed")
            ),
            (Some(a), Some(b), Some(v)) => {
                p.friction_decay = Some(PolachFrictionDecay {
                    a_ratio: case.quantity(&section, "decay_a", a, Dimension::Dimensionless)?,
                    b_coeff: b,
                    speed: case.quantity(&section, "speed", v, Dimension::Velocity)?,
                });
            }
            _ => bail!(
                "{}: the friction decay needs all three of decay_a, decay_b (s/m) and speed",
                case.at(&section, "decay_a / decay_b / speed")
            ),
        }
        validated(case, use_, ModelSpec::Polach(p))?;
        Ok(p)
    }

    /// The exact theory from `[<use>.exact]`.
    pub fn exact(&self, case: &CaseFile, use_: Use) -> Result<ExactSpec> {
        let section = use_.sub(ModelKind::Exact);
        let ex = self.exact;
        let mut e = ExactSpec::default();
        let n = use_.exact_grid();
        e.grid = ExactGrid {
            nx: ex.and_then(|e| e.nx).unwrap_or(n.nx),
            ny: ex.and_then(|e| e.ny).unwrap_or(n.ny),
        };
        if let Some(m) = ex.and_then(|e| e.margin.as_ref()) {
            e.margin = case.quantity(&section, "margin", m, Dimension::Dimensionless)?;
        }
        if let Some(f) = ex.and_then(|e| e.spin_offset.as_ref()) {
            e.tangential.spin_offset = case.quantity(&section, "spin_offset", f, Dimension::Dimensionless)?;
        }
        validated(case, use_, ModelSpec::Exact(e))?;
        match use_ {
            Use::Creep | Use::Table => {
                let max = crate::contact::MAX_ELEMENTS;
                if e.grid.nx * e.grid.ny > max {
                    bail!(
                        "{}: {} × {} elements is more than the {max} (512 × 512) accepted",
                        case.at(&section, "nx / ny"),
                        e.grid.nx,
                        e.grid.ny,
                    );
                }
            }
            Use::Curving => {
                for (key, n) in [("nx", e.grid.nx), ("ny", e.grid.ny)] {
                    if !(4..=128).contains(&n) {
                        bail!(
                            "{}: expected 4 … 128 elements (each Newton evaluation solves every contact), got {n}",
                            case.at(&section, key)
                        );
                    }
                }
            }
        }
        Ok(e)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    fn models(text: &str) -> CaseFile {
        CaseFile::from_text(text, Path::new("t.toml")).unwrap()
    }

    /// Raw TOML → spec → build → name(), for every model and both programs.
    #[test]
    fn raw_toml_round_trips_to_the_named_model() {
        let file = models(
            "[creep]\nfriction = 0.3\n[creep.fastsim]\nnx = 12\nbound = \"elliptic\"\nweighting = \"weighted\"\n[creep.polach]\nk_a = 0.5\n[creep.exact]\nnx = 20\nny = 24\nmargin = 0.2\nspin_offset = 0.25\n",
        );
        let c = file.raw.creep.as_ref().unwrap();
        let raw = RawModels {
            fastsim: c.fastsim.as_ref(),
            polach: c.polach.as_ref(),
            exact: c.exact.as_ref(),
            table: None,
        };
        for kind in ModelKind::ALL {
            let spec = raw.spec(&file, Use::Creep, kind).unwrap();
            assert_eq!(spec.build().unwrap().name(), kind.name());
            match spec {
                ModelSpec::Fastsim(f) => {
                    assert_eq!((f.grid.nx, f.grid.ny), (12, CREEP_FASTSIM_GRID));
                    assert_eq!(f.bound, TractionBound::Elliptic);
                    assert_eq!(f.weighting, FlexibilityWeighting::Weighted);
                }
                // the unset k_s follows the smaller k_a
                ModelSpec::Polach(p) => assert_eq!((p.k_a, p.k_s), (0.5, 0.5)),
                ModelSpec::Exact(e) => {
                    assert_eq!((e.grid.nx, e.grid.ny, e.margin), (20, 24, 0.2));
                    assert_eq!(e.tangential.spin_offset, 0.25);
                }
                ModelSpec::Linear | ModelSpec::Heuristic | ModelSpec::Table(_) => {}
            }
        }
    }

    /// A parameter the model refuses is reported against the key written.
    #[test]
    fn model_rules_name_the_key() {
        let file = models("[creep]\nfriction = 0.3\n[creep.exact]\nspin_offset = 2\n[creep.polach]\nk_a = 0.5\nk_s = 0.8\ndecay_a = 2\ndecay_b = 0.6\nspeed = 20\n");
        let c = file.raw.creep.as_ref().unwrap();
        let raw = RawModels {
            fastsim: None,
            polach: c.polach.as_ref(),
            exact: c.exact.as_ref(),
            table: None,
        };
        let e = raw.exact(&file, Use::Creep).unwrap_err().to_string();
        assert!(e.contains("t.toml: [creep.exact] spin_offset"), "{e}");
        let e = raw.polach(&file, Use::Creep).unwrap_err().to_string();
        assert!(e.contains("t.toml: [creep.polach] k_s"), "{e}");
        let e = raw.polach(&file, Use::Curving).unwrap_err().to_string();
        assert!(e.contains("t.toml: [curving.polach] decay_a / decay_b / speed"), "{e}");
    }
}
