//! The results of one operating point.

use crate::operating::Operating;
use serde::Serialize;
use wheelrail_contact::creep::Creepage;
use wheelrail_geometry::Side;

/// The contact regime of a solution.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum Regime {
    /// one contact per wheel, both on the tread (x free)
    SinglePoint,
    /// two contacts on one wheel at a jump of its contact point between two
    /// tread points; x fixed at the jump shift \[m\]
    TwoPointTread {
        /// the jump shift \[m\]
        shift: f64,
    },
    /// tread and flange contact on the flanging wheel; x fixed at the flange
    /// jump shift `x_f` \[m\] (thesis §3.3)
    Flange {
        /// the jump shift \[m\] (signed: positive toward the left)
        shift: f64,
    },
    /// single-point contact on the flange (δ > 45°) of one wheel: the tread
    /// contact is lost (N_T → 0), the wheel climbs the flange (the thesis'
    /// derailment precursor)
    FlangeOnly,
}

impl Regime {
    /// Whether one wheel has two contacts.
    pub fn two_point(&self) -> bool {
        matches!(self, Regime::TwoPointTread { .. } | Regime::Flange { .. })
    }

    /// The name used in the JSON output.
    pub fn name(&self) -> &'static str {
        match self {
            Regime::SinglePoint => "single_point",
            Regime::TwoPointTread { .. } => "two_point_tread",
            Regime::Flange { .. } => "flange",
            Regime::FlangeOnly => "flange_only",
        }
    }
}

/// Tread or flange contact.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ContactKind {
    /// δ ≤ 45°
    Tread,
    /// δ > 45°
    Flange,
}

/// Where the spin moment used in the yaw and spin equations came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SpinMomentSource {
    /// the creep model's Mz
    Model,
    /// the model gave none (C33 unknown, or Polach): the lateral-creepage
    /// part of the linear spin moment, `c³ G C23 η`, scaled by the model's
    /// saturation `|F| / |F_lin|`; the spin part `−c⁴ G C33 φ` is left out
    LinearEtaPart,
    /// the contact carries no load (no forces)
    Unloaded,
}

/// One contact of the solution, forces on the wheel in its contact frame
/// (docs/curving.md: x along the track, z the normal from the rail into the
/// wheel, y = z × x pointing toward `+y` of the track on both wheels).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ContactResult {
    /// the wheel
    pub wheel: Side,
    /// tread or flange (δ > 45°)
    pub kind: ContactKind,
    /// N \[N\]: normal force on the wheel, positive in compression
    pub n: f64,
    /// Fx \[N\]: longitudinal creep force on the wheel
    pub fx: f64,
    /// Fy \[N\]: lateral creep force on the wheel (in the contact plane)
    pub fy: f64,
    /// Mz \[N·m\]: the model's spin moment, `None` when the model gives none
    pub mz: Option<f64>,
    /// the spin moment used in the equations \[N·m\]
    pub mz_used: f64,
    /// where `mz_used` came from
    pub mz_source: SpinMomentSource,
    /// δ \[rad\]: contact angle
    pub delta: f64,
    /// r \[m\]: rolling radius
    pub r: f64,
    /// lateral position of the contact in the track frame \[m\]
    pub y_track: f64,
    /// height of the contact in the track frame \[m\]
    pub z_track: f64,
    /// lateral position on the wheel profile \[m\]
    pub y_wheel: f64,
    /// the creepages ξ [-], η [-], φ \[1/m\] (docs/curving.md)
    pub creepage: Creepage,
    /// a \[m\]: Hertz semi-axis along the track (`"hertz"` patches; 0 on profile patches)
    pub a: f64,
    /// b \[m\]: Hertz semi-axis across (`"hertz"` patches; 0 on profile patches)
    pub b: f64,
    /// the patch the creep forces were computed on: `"hertz"` or `"profiles"`
    pub patch: &'static str,
    /// contact area \[m²\]: π a b for a Hertz ellipse, the elements in
    /// contact on a profile patch; 0 unloaded
    pub area: f64,
    /// largest contact pressure \[Pa\]: 3N/(2π a b) for a Hertz ellipse, the
    /// largest element pressure on a profile patch; 0 unloaded
    pub p_max: f64,
    /// on a profile patch, the contact reaches the cut toward the next
    /// contact region of the wheel (cut off there: the regions would join
    /// into one conformal patch; docs/curving.md §11)
    pub cut_contact: bool,
    /// Tγ \[N\]: wear number, the frictional power over V,
    /// `|Fx ξ| + |Fy η| + |Mz φ|` (ξ, η [-], φ \[1/m\]; the last term with
    /// `mz_used`, so it includes the spin work whenever a spin moment is
    /// used). Absolute values per term: an upper bound of the dissipated
    /// power `−(Fx ξ + Fy η + Mz φ) V` when a term has the "wrong" sign
    pub wear_number: f64,
}

/// Per-wheel summary.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct WheelSummary {
    /// the wheel
    pub wheel: Side,
    /// L/V [-]: the lateral force of the rail on the wheel toward the track
    /// centre over the vertical force (sums over the wheel's contacts in the
    /// track frame; positive when the rail pushes the wheel inward)
    pub l_over_v: f64,
    /// Nadal's limit `(tan γ − μ) / (1 + μ tan γ)` [-] with γ =
    /// [`Self::flange_angle`]; `None` (JSON null) when the wheel has no
    /// loaded contact with δ > 45°
    pub nadal_limit: Option<f64>,
    /// γ \[rad\]: the largest angle of a loaded flange contact's plane
    /// (δ > 45°) to the track plane, `σ ε = δ + σ φ` (the contact angle δ
    /// plus the wheelset's roll toward this wheel); `None` without one
    pub flange_angle: Option<f64>,
    /// the largest contact angle of the wheel \[rad\]
    pub max_delta: f64,
}

/// The solution at one operating point.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CurvingSolution {
    /// the operating point
    pub operating: Operating,
    /// φ_D \[rad\] (eq 3.46)
    pub cant_deficiency: f64,
    /// lateral shift of the wheelset \[m\], positive to the left (the thesis' x)
    pub x: f64,
    /// yaw angle θ about `+z` \[rad\] (the thesis' θ)
    pub yaw: f64,
    /// β̇ \[rad/s\]: steady change of the spin rate about the axle (ρ = 1/r0 + β̇/V)
    pub spin_change: f64,
    /// angle of attack \[rad\]: `s_c θ` (s_c = +1 right-hand, −1 left-hand
    /// curve): positive when the wheelset's front (its heading, the
    /// direction of travel) is turned toward the **outer** rail, i.e. the
    /// outer wheel's flange runs into its rail (the usual sign for a leading
    /// wheelset in flange contact); the same number for mirror-image curves
    pub angle_of_attack: f64,
    /// roll angle \[rad\] from the geometry
    pub roll: f64,
    /// axle-centre height above the rail-top plane minus r0 \[m\] (geometry);
    /// the centre of the wheelset is at `(x, r0 + dz)` in the track frame
    pub dz: f64,
    /// every contact (left first; on a two-point wheel the inner point first)
    pub contacts: Vec<ContactResult>,
    /// per wheel, left then right
    pub wheels: [WheelSummary; 2],
    /// the residuals of the lateral, vertical, yaw, roll and spin equations \[N, N, N·m, N·m, N·m\]
    pub residuals: [f64; 5],
    /// the largest residual scaled by W (forces) and W·a (moments) [-]
    pub residual_max: f64,
    /// Newton met both tolerances
    pub converged: bool,
    /// Newton iterations summed over the regimes tried
    pub iterations: usize,
    /// the contact regime
    pub regime: Regime,
    /// one wheel has two contacts
    pub two_point: bool,
}
