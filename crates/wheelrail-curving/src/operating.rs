//! The operating point: speed, curve, superelevation; the wheelset load.

use serde::Serialize;

/// Direction of the curve, seen in the direction of travel.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum CurveDirection {
    /// Right-hand curve: its centre lies to the right (`−y`); the outer rail
    /// is the left one, the wheelset moves toward `+y` and flanges on the
    /// left wheel (the thesis' case, Moas 1987 Fig. 26).
    Right,
    /// Left-hand curve: centre to the left (`+y`); flanging on the right wheel.
    Left,
}

impl CurveDirection {
    /// `s_c`: +1 for a right-hand curve, −1 for a left-hand one. The outward
    /// direction of the curve is `s_c ŷ`; the track turns about `+z` at
    /// `−s_c V/R`.
    pub fn sign(self) -> f64 {
        match self {
            CurveDirection::Right => 1.0,
            CurveDirection::Left => -1.0,
        }
    }

    /// The side of the outer (flanging) wheel.
    pub fn outer_side(self) -> wheelrail_geometry::Side {
        match self {
            CurveDirection::Right => wheelrail_geometry::Side::Left,
            CurveDirection::Left => wheelrail_geometry::Side::Right,
        }
    }
}

/// One operating point of steady curving.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Operating {
    /// V \[m/s\]: forward speed of the wheelset centre (> 0)
    pub speed: f64,
    /// R \[m\]: curve radius of the track centre line (> 0; `f64::INFINITY` is tangent track)
    pub radius: f64,
    /// direction of the curve
    pub direction: CurveDirection,
    /// φ_SE \[rad\]: superelevation (cant) angle, positive raises the outer rail
    pub superelevation: f64,
}

impl Operating {
    /// φ_D \[rad\]: cant deficiency `V²/(R g) − φ_SE` (Moas 1987 eq 3.46),
    /// positive when the centrifugal force exceeds the gravity component
    /// down the cant (unbalance toward the outer rail).
    pub fn cant_deficiency(&self, g: f64) -> f64 {
        self.speed * self.speed / (self.radius * g) - self.superelevation
    }

    /// The speed at which `cant_deficiency(g) = phi_d` on this curve
    /// \[m/s\] (`None` when `V² = R g (φ_D + φ_SE)` is negative).
    pub fn speed_for_cant_deficiency(radius: f64, superelevation: f64, phi_d: f64, g: f64) -> Option<f64> {
        let v2 = radius * g * (phi_d + superelevation);
        (v2 >= 0.0 && v2.is_finite()).then(|| v2.sqrt())
    }

    /// Checks the fields.
    pub fn validate(&self) -> Result<(), crate::CurvingError> {
        if !(self.speed > 0.0 && self.speed.is_finite()) {
            return Err(crate::CurvingError::InvalidInput {
                field: "speed",
                value: self.speed,
                reason: "must be positive and finite",
            });
        }
        if self.radius.is_nan() || self.radius <= 0.0 {
            return Err(crate::CurvingError::InvalidInput {
                field: "radius",
                value: self.radius,
                reason: "must be positive",
            });
        }
        if self.superelevation.is_nan() || self.superelevation.abs() >= 0.5 {
            return Err(crate::CurvingError::InvalidInput {
                field: "superelevation",
                value: self.superelevation,
                reason: "must be a small angle (|φ_SE| < 0.5 rad)",
            });
        }
        Ok(())
    }
}

/// The vertical load of the wheelset.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct WheelsetLoad {
    /// W = m g \[N\]: axle load (the wheelset's share of the vehicle weight, > 0)
    pub axle_load: f64,
    /// g \[m/s²\]: gravitational acceleration (9.80665)
    pub gravity: f64,
}

impl WheelsetLoad {
    /// Standard gravity 9.80665 m/s².
    pub const STANDARD_GRAVITY: f64 = 9.80665;

    /// An axle load W \[N\] under standard gravity.
    pub fn new(axle_load: f64) -> Self {
        WheelsetLoad {
            axle_load,
            gravity: Self::STANDARD_GRAVITY,
        }
    }

    /// m = W / g \[kg\]
    pub fn mass(&self) -> f64 {
        self.axle_load / self.gravity
    }
}
