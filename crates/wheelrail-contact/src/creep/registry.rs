//! One registry of the creep-force models: a [`ModelSpec`] names a model
//! and carries its options as plain data; [`ModelSpec::validate`] holds
//! every rule on those options once, and [`ModelSpec::build`] turns a
//! checked spec into the [`CreepModel`] object the curving solver, the
//! CLI and the benchmarks call.
//!
//! | name | [`ModelKind`] | spec | options |
//! |---|---|---|---|
//! | `linear` | [`ModelKind::Linear`] | [`ModelSpec::Linear`] | none |
//! | `heuristic` | [`ModelKind::Heuristic`] | [`ModelSpec::Heuristic`] | none |
//! | `fastsim` | [`ModelKind::Fastsim`] | [`ModelSpec::Fastsim`] ([`Fastsim`]) | grid nx × ny, traction bound, flexibility weighting |
//! | `polach` | [`ModelKind::Polach`] | [`ModelSpec::Polach`] ([`Polach`]) | k_A, k_S (0 < k_S ≤ k_A ≤ 1), friction decay A, B, V |
//! | `exact` | [`ModelKind::Exact`] | [`ModelSpec::Exact`] ([`ExactSpec`]) | grid nx × ny, margin, normal and tangential solver options, spin offset |
//! | `table` | [`ModelKind::Table`] | [`ModelSpec::Table`] ([`Table`]) | the table (default: the shipped table of the exact theory, [`super::table::shipped`]) |
//!
//! FASTSIM's and Polach's model structs are plain data already and serve as
//! their specs; the exact model carries a cache of prepared patches, so its
//! spec is [`ExactSpec`], the same fields without the cache. The table
//! model's spec is the model itself: a shared (`Arc`) table, so a spec is
//! `Clone`, not `Copy`.
//!
//! A case file's raw sections (serde structs mirroring the TOML) are
//! converted into a spec in one place per program, which then calls
//! [`ModelSpec::validate`]; the [`CreepError::InvalidParameter`] it returns
//! names the parameter, so the caller can name the key the user wrote.
//!
//! ```
//! use wheelrail_contact::creep::registry::{ModelKind, ModelSpec};
//!
//! let kind = ModelKind::from_name("Polach").unwrap();
//! let mut spec = ModelSpec::default_for(kind);
//! if let ModelSpec::Polach(p) = &mut spec {
//!     p.k_a = 0.5;
//!     p.k_s = 0.8; // Polach requires k_S ≤ k_A
//! }
//! assert!(spec.validate().is_err());
//! let model = ModelSpec::default_for(ModelKind::Exact).build().unwrap();
//! assert_eq!(model.name(), "exact");
//! ```

use super::{CreepModel, Fastsim, Heuristic, Linear, Polach, Table};
use crate::error::CreepError;
use crate::exact::model::{Exact, ExactGrid, PatchCache};
use crate::exact::normal::NormalOptions;
use crate::exact::tangential::TangentialOptions;
use crate::exact::ExactError;

/// Which creep-force model, without its options.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ModelKind {
    /// Kalker's linear theory ([`Linear`])
    Linear,
    /// the thesis' modified Vermeulen–Johnson saturation ([`Heuristic`])
    Heuristic,
    /// Kalker's simplified theory, FASTSIM ([`Fastsim`])
    Fastsim,
    /// Polach's method ([`Polach`])
    Polach,
    /// Kalker's exact half-space theory ([`Exact`])
    Exact,
    /// a precomputed table of another model ([`Table`])
    Table,
}

impl ModelKind {
    /// Every model, in the order the documentation lists them.
    pub const ALL: [ModelKind; 6] = [
        ModelKind::Linear,
        ModelKind::Heuristic,
        ModelKind::Fastsim,
        ModelKind::Polach,
        ModelKind::Exact,
        ModelKind::Table,
    ];

    /// The name case files and [`CreepModel::name`] use.
    pub fn name(self) -> &'static str {
        match self {
            ModelKind::Linear => "linear",
            ModelKind::Heuristic => "heuristic",
            ModelKind::Fastsim => "fastsim",
            ModelKind::Polach => "polach",
            ModelKind::Exact => "exact",
            ModelKind::Table => "table",
        }
    }

    /// The model of a name, ignoring case and surrounding blanks; `None`
    /// for an unknown name.
    pub fn from_name(name: &str) -> Option<ModelKind> {
        let name = name.trim().to_ascii_lowercase();
        Self::ALL.into_iter().find(|k| k.name() == name)
    }

    /// All names, comma separated, for messages.
    pub fn names() -> String {
        Self::ALL.map(ModelKind::name).join(", ")
    }
}

impl std::fmt::Display for ModelKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// The smallest and largest margin of the exact model's potential contact
/// area accepted by [`ExactSpec::validate`] (a fraction of the semi-axes).
pub const EXACT_MARGIN_RANGE: (f64, f64) = (0.02, 3.0);

/// The exact theory's options ([`Exact`] without its cache).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExactSpec {
    /// element counts for elliptic patches
    pub grid: ExactGrid,
    /// potential contact area = the ellipse's bounding box × (1 + margin) [-]
    pub margin: f64,
    /// normal solver options
    pub normal: NormalOptions,
    /// tangential solver options, among them `spin_offset` (CONTACT's
    /// `facphi`: the spin creepage taken at x + f·dx of each element,
    /// [`crate::exact::tangential`], T2a)
    pub tangential: TangentialOptions,
    /// start each rolling solve from the last traction on the same grid
    /// ([`Exact::warm_start`]; the curving solver on profile patches sets it)
    pub warm_start: bool,
}

impl Default for ExactSpec {
    /// The model's defaults: 64 × 64 elements, margin 0.1, spin offset 0.
    fn default() -> Self {
        let e = Exact::default();
        ExactSpec {
            grid: e.grid,
            margin: e.margin,
            normal: e.normal,
            tangential: e.tangential,
            warm_start: e.warm_start,
        }
    }
}

impl ExactSpec {
    /// Checks the grid (2 ≤ nx, ny ≤ [`ExactGrid::MAX`]), the margin
    /// ([`EXACT_MARGIN_RANGE`]) and the solver options (tolerances,
    /// iteration counts, −1 ≤ spin_offset ≤ 1).
    pub fn validate(&self) -> Result<(), CreepError> {
        self.grid.validate()?;
        let (lo, hi) = EXACT_MARGIN_RANGE;
        if !(lo..=hi).contains(&self.margin) {
            return Err(CreepError::InvalidParameter {
                model: "exact",
                name: "margin",
                value: self.margin,
                expected: "0.02 <= margin <= 3, a fraction of the semi-axes",
            });
        }
        let invalid = |name, value, expected| CreepError::InvalidParameter {
            model: "exact",
            name,
            value,
            expected,
        };
        self.normal.validate().map_err(|e| match e {
            ExactError::InvalidOption { name, value, expected } => invalid(
                if name == "tolerance" {
                    "normal_tolerance"
                } else {
                    "normal_max_iterations"
                },
                value,
                expected,
            ),
            other => CreepError::Exact(other),
        })?;
        self.tangential.validate().map_err(|e| match e {
            ExactError::InvalidOption { name, value, expected } => invalid(name, value, expected),
            other => CreepError::Exact(other),
        })
    }

    /// The model, with an empty cache of its own.
    pub fn model(&self) -> Exact {
        Exact {
            grid: self.grid,
            margin: self.margin,
            normal: self.normal,
            tangential: self.tangential,
            cache: PatchCache::default(),
            warm_start: self.warm_start,
        }
    }
}

/// A creep-force model with its options (module docs).
#[derive(Clone, Debug, PartialEq)]
pub enum ModelSpec {
    /// Kalker's linear theory
    Linear,
    /// the modified Vermeulen–Johnson saturation of the linear forces
    Heuristic,
    /// FASTSIM with its grid, traction bound and flexibility weighting
    Fastsim(Fastsim),
    /// Polach's method with its reduction factors and friction decay
    Polach(Polach),
    /// Kalker's exact theory with its grid and solver options
    Exact(ExactSpec),
    /// a creep-force table
    Table(Table),
}

impl ModelSpec {
    /// The model `kind` with its default options: FASTSIM 50 × 50 cells,
    /// three flexibilities, parabolic bound; Polach k_A = k_S = 1 without
    /// friction decay; exact 64 × 64 elements, margin 0.1, spin offset 0;
    /// the shipped table ([`super::table::shipped`]).
    pub fn default_for(kind: ModelKind) -> ModelSpec {
        match kind {
            ModelKind::Linear => ModelSpec::Linear,
            ModelKind::Heuristic => ModelSpec::Heuristic,
            ModelKind::Fastsim => ModelSpec::Fastsim(Fastsim::default()),
            ModelKind::Polach => ModelSpec::Polach(Polach::default()),
            ModelKind::Exact => ModelSpec::Exact(ExactSpec::default()),
            ModelKind::Table => ModelSpec::Table(Table::new(super::table::shipped())),
        }
    }

    /// Which model.
    pub fn kind(&self) -> ModelKind {
        match self {
            ModelSpec::Linear => ModelKind::Linear,
            ModelSpec::Heuristic => ModelKind::Heuristic,
            ModelSpec::Fastsim(_) => ModelKind::Fastsim,
            ModelSpec::Polach(_) => ModelKind::Polach,
            ModelSpec::Exact(_) => ModelKind::Exact,
            ModelSpec::Table(_) => ModelKind::Table,
        }
    }

    /// The model's name, as [`CreepModel::name`] of the built model.
    pub fn name(&self) -> &'static str {
        self.kind().name()
    }

    /// Every rule on the options, once: FASTSIM's grid 1 ≤ nx, ny ≤
    /// [`super::FastsimGrid::MAX`]; Polach's 0 < k_S ≤ k_A ≤ 1, A ∈ \[0, 1\],
    /// B ≥ 0, V ≥ 0 ([`Polach::validate`]); the exact model's
    /// [`ExactSpec::validate`]. Errors are [`CreepError::InvalidParameter`]
    /// naming the parameter.
    pub fn validate(&self) -> Result<(), CreepError> {
        match self {
            ModelSpec::Linear | ModelSpec::Heuristic | ModelSpec::Table(_) => Ok(()),
            ModelSpec::Fastsim(f) => f.grid.validate(),
            ModelSpec::Polach(p) => p.validate(),
            ModelSpec::Exact(e) => e.validate(),
        }
    }

    /// The checked model object.
    pub fn build(&self) -> Result<Box<dyn CreepModel>, CreepError> {
        self.validate()?;
        Ok(match self {
            ModelSpec::Linear => Box::new(Linear),
            ModelSpec::Heuristic => Box::new(Heuristic),
            ModelSpec::Fastsim(f) => Box::new(*f),
            ModelSpec::Polach(p) => Box::new(*p),
            ModelSpec::Exact(e) => Box::new(e.model()),
            ModelSpec::Table(t) => Box::new(t.clone()),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_match_the_built_models() {
        for kind in ModelKind::ALL {
            assert_eq!(
                ModelKind::from_name(&format!(" {} ", kind.name().to_uppercase())),
                Some(kind)
            );
            let spec = ModelSpec::default_for(kind);
            assert_eq!(spec.kind(), kind);
            assert_eq!(spec.build().unwrap().name(), kind.name());
        }
        assert_eq!(ModelKind::from_name("hueristic"), None);
    }

    /// Polach 2005 requires k_S ≤ k_A; the spec refuses the reverse and
    /// names k_s.
    #[test]
    fn polach_k_s_above_k_a_is_refused() {
        let spec = ModelSpec::Polach(Polach {
            k_a: 0.5,
            k_s: 0.8,
            friction_decay: None,
        });
        match spec.validate() {
            Err(CreepError::InvalidParameter { name: "k_s", .. }) => {}
            other => panic!("{other:?}"),
        }
        assert!(spec.build().is_err());
    }

    /// Each exact option's rule names the option.
    #[test]
    fn exact_rules_name_their_option() {
        let base = ExactSpec::default();
        for (spec, name) in [
            (ExactSpec { margin: 0.01, ..base }, "margin"),
            (
                ExactSpec {
                    grid: ExactGrid { nx: 1, ny: 8 },
                    ..base
                },
                "nx",
            ),
            (
                ExactSpec {
                    tangential: TangentialOptions {
                        spin_offset: 1.5,
                        ..base.tangential
                    },
                    ..base
                },
                "spin_offset",
            ),
        ] {
            match spec.validate() {
                Err(CreepError::InvalidParameter { name: n, .. }) => assert_eq!(n, name),
                other => panic!("{name}: {other:?}"),
            }
        }
    }
}
