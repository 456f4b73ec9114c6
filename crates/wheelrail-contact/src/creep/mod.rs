//! Creep-force models behind one interface (Moas 1987 §2.3, §5.4).
//!
//! Every model answers the same question: for one contact patch, a
//! friction coefficient μ and the creepages (ξ, η, φ), what are the
//! tangential force (Fx, Fy) and the spin moment Mz on the wheel? The
//! models are interchangeable through the [`CreepModel`] trait; the binary
//! and the curving solver pick one by name through the [`registry`]
//! ([`ModelSpec`]: the model and its options as plain data, one
//! `validate()`, one `build()`).
//!
//! | model | module | saturates | Mz | traction field |
//! |---|---|---|---|---|
//! | Kalker's linear theory | [`linear`] | no | yes (C33 computed, a/b and b/a ≥ 0.1 when φ ≠ 0) | no |
//! | modified Vermeulen–Johnson (the thesis' CURV) | [`heuristic`] | yes | as linear, scaled | no |
//! | Kalker's simplified theory, FASTSIM | [`fastsim`] | yes | yes | yes, with stick/slip |
//! | Polach's method | [`polach`] | yes | no (Polach 2005 gives none) | no |
//! | Kalker's exact theory (boundary elements) | [`crate::exact::model`] | yes | yes | yes, with stick/slip; also non-Hertzian gap patches |
//!
//! # Frame, creepages and sign convention
//!
//! Contact frame: `x` along the rolling direction (the direction the
//! contact point travels over both surfaces), `y` lateral so that
//! `x, y, z` is right-handed with `z` the contact normal pointing from the
//! rail into the wheel; `a` is the semi-axis along `x`, `b` along `y`
//! (docs/conventions.md, docs/contact.md). With V the rolling speed, the
//! creepages are the **velocity of the wheel's material relative to the
//! rail's** at the patch centre, divided by V (Kalker's convention):
//!
//! ```text
//! ξ = Δv_x / V  [-]     η = Δv_y / V  [-]     φ = Δω_z / V  [1/m]
//! ```
//!
//! so the rigid slip of the wheel over the rail at a point (x, y) of the
//! patch is `V (ξ − φ y, η + φ x)`. All forces are those **on the wheel
//! (body 1) from the rail**; they oppose the slip. In Kalker's linear
//! theory (Moas 1987 eqs 2.11–2.12, written with positive magnitudes, see
//! [`crate::kalker::matrix`]):
//!
//! ```text
//! Fx = −c² G C11 ξ
//! Fy = −c² G C22 η − c³ G C23 φ
//! Mz =  c³ G C23 η − c⁴ G C33 φ          c = √(ab)
//! ```
//!
//! Mz is the moment about the patch centre and the normal `z`,
//! `Mz = ∫ (x τy − y τx) dA`. Mirror symmetry (a left wheel is the mirror
//! of a right one in the x–z plane): (ξ, η, φ) → (ξ, −η, −φ) maps
//! (Fx, Fy, Mz) → (Fx, −Fy, −Mz) for every model; tests check it.
//!
//! # Inputs
//!
//! A [`CreepInput`] holds the [`ContactPatch`] (the Hertz ellipse,
//! [`EllipticPatch`]: a, b, N, the combined shear modulus G and Poisson's
//! ratio ν, and Kalker's coefficients for that ellipse computed once when
//! the patch is made; or a non-Hertzian gap sampled on a grid,
//! [`ContactPatch::Gap`]), μ and the [`Creepage`]. Only the exact theory
//! can use a gap patch; the other models return
//! [`CreepError::UnsupportedPatch`]. The patch enum is `#[non_exhaustive]`.
//!
//! # References
//!
//! - D.J. Moas, thesis, Virginia Tech 1987, §2.3 (eqs 2.11–2.12), §5.4.
//! - J.J. Kalker, *Three-Dimensional Elastic Bodies in Rolling Contact*,
//!   Kluwer 1990, §1.6 (creepage definition and sign), Appendix E.

pub mod fastsim;
pub mod heuristic;
pub mod linear;
pub mod polach;
pub mod registry;
pub mod table;

pub use fastsim::{Fastsim, FastsimGrid, TractionBound};
pub use heuristic::Heuristic;
pub use linear::Linear;
pub use polach::{Polach, PolachFrictionDecay, DRY_RAIL_MU0};
pub use registry::{ExactSpec, ModelKind, ModelSpec};
pub use table::{CreepTable, Table};

use crate::error::CreepError;
use crate::hertz::HertzSolution;
use crate::kalker::KalkerCoefficients;
use serde::Serialize;
use wheelrail_core::MaterialPair;

/// The largest |ξ|, |η| a model accepts [-] ([`CreepInput::validate`]).
pub const MAX_CREEPAGE: f64 = 1e6;
/// The largest |φ| a model accepts \[1/m\] ([`CreepInput::validate`]).
pub const MAX_SPIN_CREEPAGE: f64 = 1e9;

/// The three creepages of one contact (Kalker's convention, module docs).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Creepage {
    /// ξ [-]: longitudinal creepage, wheel relative to rail along x
    pub xi: f64,
    /// η [-]: lateral creepage, wheel relative to rail along y
    pub eta: f64,
    /// φ [1/m]: spin creepage, relative angular velocity about the normal z over V
    pub phi: f64,
}

impl Creepage {
    /// The creepage (ξ, η, φ).
    pub fn new(xi: f64, eta: f64, phi: f64) -> Self {
        Creepage { xi, eta, phi }
    }

    /// The mirror image in the x–z plane: (ξ, −η, −φ).
    pub fn mirrored(self) -> Self {
        Creepage::new(self.xi, -self.eta, -self.phi)
    }
}

/// A Hertzian (elliptic) contact patch with its materials and Kalker's
/// linear coefficients for its axis ratio.
///
/// Build it with [`EllipticPatch::new`] or [`EllipticPatch::from_hertz`]
/// so that `kalker` belongs to `a / b` and `poisson_ratio`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct EllipticPatch {
    /// a \[m\]: semi-axis along the rolling direction x
    pub a: f64,
    /// b \[m\]: semi-axis along the lateral direction y
    pub b: f64,
    /// N \[N\]: normal load, positive in compression
    pub normal_load: f64,
    /// G \[Pa\]: combined shear modulus 2/(1/G1 + 1/G2) (Moas eq 2.11)
    pub shear_modulus: f64,
    /// ν [-]: combined Poisson's ratio (Kalker 1990 eq 1.64)
    pub poisson_ratio: f64,
    /// Kalker's C11, C22, C23 and our computed C33 (where tabulated) for a/b and ν
    pub kalker: KalkerCoefficients,
}

impl EllipticPatch {
    /// A patch of semi-axes a, b \[m\] carrying N \[N\], combined shear modulus
    /// G \[Pa\] and Poisson's ratio ν [-].
    pub fn new(a: f64, b: f64, normal_load: f64, shear_modulus: f64, poisson_ratio: f64) -> Result<Self, CreepError> {
        if !(normal_load > 0.0 && normal_load.is_finite()) {
            return Err(CreepError::InvalidNormalLoad { n: normal_load });
        }
        if !(shear_modulus > 0.0 && shear_modulus.is_finite()) {
            return Err(CreepError::Kalker(crate::KalkerError::InvalidShearModulus {
                g: shear_modulus,
            }));
        }
        let kalker = KalkerCoefficients::from_semi_axes(a, b, poisson_ratio)?;
        Ok(EllipticPatch {
            a,
            b,
            normal_load,
            shear_modulus,
            poisson_ratio,
            kalker,
        })
    }

    /// The patch of a solved Hertz contact carrying `normal_load` \[N\],
    /// with G and ν combined from the two materials.
    pub fn from_hertz(hertz: &HertzSolution, normal_load: f64, materials: &MaterialPair) -> Result<Self, CreepError> {
        EllipticPatch::new(
            hertz.a,
            hertz.b,
            normal_load,
            materials.combined_shear_modulus(),
            materials.combined_poisson_ratio(),
        )
    }

    /// The same contact under another normal load: a and b scale with
    /// N^(1/3) at fixed curvatures (Hertz; Moas eq 2.6), the axis ratio and
    /// therefore Kalker's coefficients are unchanged.
    pub fn with_load(&self, normal_load: f64) -> Result<Self, CreepError> {
        if !(normal_load > 0.0 && normal_load.is_finite()) {
            return Err(CreepError::InvalidNormalLoad { n: normal_load });
        }
        let s = (normal_load / self.normal_load).cbrt();
        Ok(EllipticPatch {
            a: self.a * s,
            b: self.b * s,
            normal_load,
            ..*self
        })
    }

    /// c = √(ab) \[m\]
    pub fn c(&self) -> f64 {
        (self.a * self.b).sqrt()
    }
}

/// The contact patch a creep model works on.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[non_exhaustive]
pub enum ContactPatch {
    /// A Hertzian ellipse.
    Ellipse(EllipticPatch),
    /// A non-Hertzian patch: the undeformed gap sampled on a grid (only the
    /// exact theory, [`crate::exact::model`], can use it).
    Gap(crate::exact::model::GapPatch),
}

impl ContactPatch {
    /// N \[N\]: the normal load carried by the patch.
    pub fn normal_load(&self) -> f64 {
        match self {
            ContactPatch::Ellipse(e) => e.normal_load,
            ContactPatch::Gap(g) => g.normal_load,
        }
    }
}

/// Everything a creep model needs for one evaluation.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CreepInput {
    /// the contact patch and its materials
    pub patch: ContactPatch,
    /// μ [-]: Coulomb friction coefficient
    pub friction: f64,
    /// the creepages ξ, η, φ
    pub creepage: Creepage,
}

impl CreepInput {
    /// An input on a Hertz ellipse.
    pub fn ellipse(patch: EllipticPatch, friction: f64, creepage: Creepage) -> Self {
        CreepInput {
            patch: ContactPatch::Ellipse(patch),
            friction,
            creepage,
        }
    }

    /// μN \[N\]: the saturation (adhesion) limit of the tangential force.
    pub fn mu_n(&self) -> f64 {
        self.friction * self.patch.normal_load()
    }

    /// Checks μ and the creepages; every model calls it first.
    pub fn validate(&self) -> Result<(), CreepError> {
        if !(self.friction > 0.0 && self.friction.is_finite()) {
            return Err(CreepError::InvalidFriction { mu: self.friction });
        }
        let c = self.creepage;
        // Beyond these the slip velocity is a million times the rolling
        // speed (or the patch turns a million radians per metre rolled):
        // no rolling contact, and the kernels' intermediate sums could
        // overflow. The bounds are far outside any wheel/rail state.
        let bounded = c.xi.abs() <= MAX_CREEPAGE && c.eta.abs() <= MAX_CREEPAGE && c.phi.abs() <= MAX_SPIN_CREEPAGE;
        if !bounded {
            return Err(CreepError::InvalidCreepage {
                xi: c.xi,
                eta: c.eta,
                phi: c.phi,
            });
        }
        if let ContactPatch::Gap(g) = &self.patch {
            g.validate()?;
        }
        Ok(())
    }

    /// The elliptic patch, or [`CreepError::UnsupportedPatch`] for `model`.
    pub fn ellipse_for(&self, model: &'static str) -> Result<&EllipticPatch, CreepError> {
        match &self.patch {
            ContactPatch::Ellipse(e) => Ok(e),
            ContactPatch::Gap(_) => Err(CreepError::UnsupportedPatch { model }),
        }
    }
}

/// Creep forces on the wheel (body 1), in the contact frame.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct CreepForces {
    /// Fx \[N\]: longitudinal creep force on the wheel
    pub fx: f64,
    /// Fy \[N\]: lateral creep force on the wheel
    pub fy: f64,
    /// Mz [N·m]: spin moment on the wheel about the patch centre and the
    /// normal; `None` when the model cannot give it (linear theory with
    /// φ ≠ 0 beyond the C33 table, a/b or b/a < 0.1; Polach's method)
    pub mz: Option<f64>,
}

/// The state of one cell of a traction field.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum CellState {
    /// adhesion: the traction is below μp and the surfaces do not slip
    Stick,
    /// the traction is at the bound μp and opposes the slip
    Slip,
}

/// One cell of a traction field.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct TractionCell {
    /// x \[m\]: centre of the cell along the rolling direction
    pub x: f64,
    /// p \[Pa\]: normal pressure the model uses at the cell (positive in compression)
    pub pressure: f64,
    /// τx \[Pa\]: tangential traction on the wheel along x
    pub tx: f64,
    /// τy \[Pa\]: tangential traction on the wheel along y
    pub ty: f64,
    /// stick or slip
    pub state: CellState,
}

/// One strip of cells at fixed y, listed from the leading edge (x = +x_lead,
/// where material enters the patch) to the trailing edge.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TractionStrip {
    /// y \[m\]: centre line of the strip
    pub y: f64,
    /// Δy \[m\]: width of the strip
    pub dy: f64,
    /// x \[m\]: leading edge of the strip
    pub x_lead: f64,
    /// Δx \[m\]: length of each cell along x
    pub dx: f64,
    /// the cells, leading edge first
    pub cells: Vec<TractionCell>,
}

/// The tangential traction over the patch, as strips of cells.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TractionField {
    /// strips in increasing y
    pub strips: Vec<TractionStrip>,
}

impl TractionField {
    /// Area of the cells in stick and in total \[m²\].
    pub fn stick_and_total_area(&self) -> (f64, f64) {
        let mut stick = 0.0;
        let mut total = 0.0;
        for s in &self.strips {
            let da = s.dx * s.dy;
            for c in &s.cells {
                total += da;
                if c.state == CellState::Stick {
                    stick += da;
                }
            }
        }
        (stick, total)
    }
}

/// Forces and, where the model has them, the traction field.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CreepSolution {
    /// totals on the wheel
    pub forces: CreepForces,
    /// tangential tractions with the stick/slip split; `None` for models without a field
    pub traction: Option<TractionField>,
}

/// A creep-force model: one interface for all (module docs).
pub trait CreepModel: Send + Sync + std::fmt::Debug {
    /// The model's name as the case files and the JSON output spell it.
    fn name(&self) -> &'static str;

    /// Fx, Fy, Mz on the wheel for one input.
    fn forces(&self, input: &CreepInput) -> Result<CreepForces, CreepError>;

    /// The forces with the traction field where the model has one (the
    /// default has none).
    fn solve(&self, input: &CreepInput) -> Result<CreepSolution, CreepError> {
        Ok(CreepSolution {
            forces: self.forces(input)?,
            traction: None,
        })
    }
}
