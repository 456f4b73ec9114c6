//! The operating point: speed, curve, superelevation; the wheelset load;
//! sweeps of operating points.
//!
//! The cant deficiency (Moas 1987 eq 3.46) ties speed, radius and
//! superelevation together, and is inverted for either free variable:
//!
//! ```text
//! φ_D = V²/(R g) − φ_SE        V = √(R g (φ_D + φ_SE))        R = V² / (g (φ_D + φ_SE))
//! ```
//!
//! with g = [`STANDARD_GRAVITY`] unless a caller passes another. A
//! [`Sweep`] varies V at fixed R, R at fixed V (equally spaced in the
//! curvature 1/R, so in φ_D), or φ_D at a fixed R (V derived) or fixed V
//! (R derived).

use serde::Serialize;
use wheelrail_core::fmt::Sig;
pub use wheelrail_core::units::STANDARD_GRAVITY;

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

    /// The radius at which a speed `speed` \[m/s\] gives the cant deficiency
    /// `phi_d` \[rad\], `R = V²/(g (φ_D + φ_SE))` \[m\]: infinite (tangent track)
    /// when φ_D + φ_SE = 0, `None` when it is negative (no curve gives it).
    pub fn radius_for_cant_deficiency(speed: f64, superelevation: f64, phi_d: f64, g: f64) -> Option<f64> {
        let total = phi_d + superelevation;
        if total > 0.0 {
            Some(speed * speed / (g * total))
        } else if total == 0.0 {
            Some(f64::INFINITY)
        } else {
            None
        }
    }

    /// Checks the point against `range` on a track of gauge `gauge` \[m\]
    /// under gravity `g` (speed, then radius, then cant deficiency).
    pub fn check_range(&self, range: &OperatingRange, gauge: f64, g: f64) -> Result<(), OutOfRange> {
        if self.speed > range.max_speed {
            return Err(OutOfRange::Speed {
                speed: self.speed,
                max: range.max_speed,
            });
        }
        let min = range.min_radius_per_gauge * gauge;
        if self.radius < min {
            return Err(OutOfRange::Radius {
                radius: self.radius,
                min,
                per_gauge: range.min_radius_per_gauge,
            });
        }
        let cant_deficiency = self.cant_deficiency(g);
        if cant_deficiency.is_nan() || cant_deficiency.abs() >= range.max_cant_deficiency {
            return Err(OutOfRange::CantDeficiency {
                cant_deficiency,
                speed: self.speed,
                radius: self.radius,
                max: range.max_cant_deficiency,
            });
        }
        Ok(())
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

/// The range of operating points the steady-curving model admits; a point
/// outside it is refused before solving ([`Operating::check_range`]). The
/// limits and their reasons: docs/curving.md §7, "Operating range".
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct OperatingRange {
    /// V_max \[m/s\]: 200 m/s (720 km/h), above the wheel-on-rail speed
    /// record (574.8 km/h = 159.7 m/s, 2007); the model neglects the
    /// gyroscopic moments and the track's dynamics, which grow with V.
    pub max_speed: f64,
    /// |φ_D|_max \[rad\]: 0.5, the small-angle bound of φ_SE too: a lateral
    /// body force of half the axle load, above the overturning limit of any
    /// vehicle and 2.5 × the largest cant deficiency operated (0.2 rad).
    pub max_cant_deficiency: f64,
    /// R_min / gauge [-]: 2. The curve asks the two wheels for longitudinal
    /// creepages differing by (y_L − y_R)/R ≥ gauge/R; within the model's
    /// validity (|ξ| ≤ 0.05, [`crate::Validity`]) the rolling-radius
    /// difference must supply all but 0.1 of it, which below 2 gauges is
    /// more than 0.37 of the wheel radius: no profile pair gives that (a
    /// flange is less than 0.15 of the wheel radius high).
    pub min_radius_per_gauge: f64,
}

impl Default for OperatingRange {
    fn default() -> Self {
        OperatingRange {
            max_speed: 200.0,
            max_cant_deficiency: 0.5,
            min_radius_per_gauge: 2.0,
        }
    }
}

/// Which limit of the [`OperatingRange`] an operating point exceeds.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum OutOfRange {
    /// V above the largest speed.
    #[error(
        "V = {} m/s is above {} m/s, the largest speed the steady-curving model admits (the wheel-on-rail speed record is 159.7 m/s; docs/curving.md §7)",
        Sig(*speed),
        Sig(*max)
    )]
    Speed {
        /// V \[m/s\]
        speed: f64,
        /// the limit \[m/s\]
        max: f64,
    },
    /// R below the smallest radius.
    #[error(
        "R = {} m is below {} m = {} × the track gauge, the sharpest curve the model admits: the wheels' longitudinal creepages would differ by more than 0.49, which no rolling-radius difference of a wheel takes up within the model's |ξ| ≤ 0.05 (docs/curving.md §7)",
        Sig(*radius),
        Sig(*min),
        Sig(*per_gauge)
    )]
    Radius {
        /// R \[m\]
        radius: f64,
        /// the limit \[m\]
        min: f64,
        /// the limit over the gauge [-]
        per_gauge: f64,
    },
    /// |φ_D| above the small-angle bound.
    #[error(
        "the cant deficiency φ_D = V²/(R g) − φ_SE = {} rad (V = {} m/s, R = {} m) is outside |φ_D| < {} rad, the small-angle range of the model: a lateral body force of more than half the axle load, beyond the overturning limit of any vehicle (docs/curving.md §7)",
        Sig(*cant_deficiency),
        Sig(*speed),
        Sig(*radius),
        Sig(*max)
    )]
    CantDeficiency {
        /// φ_D \[rad\]
        cant_deficiency: f64,
        /// V \[m/s\]
        speed: f64,
        /// R \[m\]
        radius: f64,
        /// the limit \[rad\]
        max: f64,
    },
}

/// The vertical load of the wheelset.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct WheelsetLoad {
    /// W = m g \[N\]: axle load (the wheelset's share of the vehicle weight, > 0)
    pub axle_load: f64,
    /// g \[m/s²\]: gravitational acceleration ([`STANDARD_GRAVITY`])
    pub gravity: f64,
}

impl WheelsetLoad {
    /// An axle load W \[N\] under standard gravity.
    pub fn new(axle_load: f64) -> Self {
        WheelsetLoad {
            axle_load,
            gravity: STANDARD_GRAVITY,
        }
    }

    /// The weight W = m g \[N\] of a mass m \[kg\] under standard gravity.
    pub fn from_mass(mass: f64) -> Self {
        WheelsetLoad::new(mass * STANDARD_GRAVITY)
    }

    /// m = W / g \[kg\]
    pub fn mass(&self) -> f64 {
        self.axle_load / self.gravity
    }
}

/// Which variable a [`Sweep`] varies.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SweepVariable {
    /// V, at fixed R
    Speed,
    /// R, at fixed V; points equally spaced in curvature 1/R
    Radius,
    /// φ_D, at fixed R (V derived) or fixed V (R derived)
    CantDeficiency,
}

impl SweepVariable {
    /// The case-file name.
    pub fn name(self) -> &'static str {
        match self {
            SweepVariable::Speed => "speed",
            SweepVariable::Radius => "radius",
            SweepVariable::CantDeficiency => "cant_deficiency",
        }
    }
}

/// A sweep of one variable from `from` to `to` in `points` points, ends
/// included, SI (m/s, m or rad).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Sweep {
    /// what is swept
    pub variable: SweepVariable,
    /// the first value
    pub from: f64,
    /// the last value
    pub to: f64,
    /// the number of points (≥ 2)
    pub points: usize,
}

/// The fixed part of the operating points: the curve, its superelevation
/// and whichever of V and R is not swept or derived.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct OperatingBase {
    /// V \[m/s\], when fixed
    pub speed: Option<f64>,
    /// R \[m\], when fixed (`f64::INFINITY` is tangent track)
    pub radius: Option<f64>,
    /// direction of the curve
    pub direction: CurveDirection,
    /// φ_SE \[rad\]
    pub superelevation: f64,
}

impl OperatingBase {
    /// The one operating point without a sweep (a missing V is 0, a
    /// missing R tangent track; [`Operating::validate`] refuses V = 0).
    pub fn point(&self) -> Operating {
        self.at(self.speed.unwrap_or(0.0), self.radius.unwrap_or(f64::INFINITY))
    }

    fn at(&self, speed: f64, radius: f64) -> Operating {
        Operating {
            speed,
            radius,
            direction: self.direction,
            superelevation: self.superelevation,
        }
    }

    /// The operating points of `sweep` in order, under gravity `g`. A speed
    /// or cant-deficiency sweep is equally spaced in its variable; a radius
    /// sweep equally in curvature 1/R (so in φ_D at the fixed speed). A
    /// cant deficiency no curve gives at the fixed speed yields tangent
    /// track, one no speed gives on the fixed curve yields V = 0 (a caller
    /// validates the ends first).
    pub fn sweep(&self, sweep: &Sweep, g: f64) -> Vec<Operating> {
        let t = |i: usize| i as f64 / (sweep.points - 1) as f64;
        let (from, to) = (sweep.from, sweep.to);
        (0..sweep.points)
            .map(|i| match sweep.variable {
                SweepVariable::Speed => self.at(from + t(i) * (to - from), self.radius.unwrap_or(f64::INFINITY)),
                SweepVariable::Radius => {
                    let k = 1.0 / from + t(i) * (1.0 / to - 1.0 / from);
                    self.at(self.speed.unwrap_or(0.0), 1.0 / k)
                }
                SweepVariable::CantDeficiency => {
                    let phi_d = from + t(i) * (to - from);
                    let se = self.superelevation;
                    match (self.speed, self.radius) {
                        (Some(v), _) => self.at(
                            v,
                            Operating::radius_for_cant_deficiency(v, se, phi_d, g).unwrap_or(f64::INFINITY),
                        ),
                        (None, r) => {
                            let r = r.unwrap_or(f64::INFINITY);
                            self.at(Operating::speed_for_cant_deficiency(r, se, phi_d, g).unwrap_or(0.0), r)
                        }
                    }
                }
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn base(speed: Option<f64>, radius: Option<f64>, superelevation: f64) -> OperatingBase {
        OperatingBase {
            speed,
            radius,
            direction: CurveDirection::Right,
            superelevation,
        }
    }

    /// Moas eq 3.46 by hand: V = 20 m/s on R = 500 m with φ_SE = 0.05 rad
    /// gives φ_D = 400/(500 × 9.80665) − 0.05; with g = 10 m/s², 0.03.
    #[test]
    fn cant_deficiency_is_the_closed_form() {
        let op = base(Some(20.0), Some(500.0), 0.05).point();
        assert!((op.cant_deficiency(9.80665) - (400.0 / (500.0 * 9.80665) - 0.05)).abs() < 1e-15);
        assert!((op.cant_deficiency(10.0) - 0.03).abs() < 1e-15);
        assert_eq!(STANDARD_GRAVITY, 9.80665);
    }

    /// The inversions, with g = 10 m/s²: φ_D + φ_SE = 0.1 on R = 1000 m
    /// needs V² = 1000 m²/s²; at V = √1000 m/s it needs R = 1000 m.
    #[test]
    fn the_inversions_are_the_closed_forms() {
        let v = Operating::speed_for_cant_deficiency(1000.0, 0.04, 0.06, 10.0).unwrap();
        assert!((v - 1000f64.sqrt()).abs() < 1e-12, "{v}");
        let r = Operating::radius_for_cant_deficiency(1000f64.sqrt(), 0.04, 0.06, 10.0).unwrap();
        assert!((r - 1000.0).abs() < 1e-9, "{r}");
        // φ_D = −φ_SE: balanced at any speed on tangent track; below it, no curve
        assert_eq!(
            Operating::radius_for_cant_deficiency(30.0, 0.04, -0.04, 10.0),
            Some(f64::INFINITY)
        );
        assert_eq!(Operating::radius_for_cant_deficiency(30.0, 0.04, -0.05, 10.0), None);
        assert_eq!(Operating::speed_for_cant_deficiency(1000.0, 0.04, -0.05, 10.0), None);
    }

    /// A cant-deficiency sweep at a fixed radius or a fixed speed: every
    /// point has the φ_D asked for (eq 3.46), the fixed variable unchanged.
    #[test]
    fn cant_deficiency_sweeps_hit_every_value() {
        let sweep = Sweep {
            variable: SweepVariable::CantDeficiency,
            from: -0.02,
            to: 0.1,
            points: 5,
        };
        for b in [base(None, Some(800.0), 0.05), base(Some(25.0), None, 0.05)] {
            let ops = b.sweep(&sweep, 10.0);
            assert_eq!(ops.len(), 5);
            for (i, op) in ops.iter().enumerate() {
                let phi_d = -0.02 + 0.03 * i as f64;
                let got = op.speed * op.speed / (op.radius * 10.0) - 0.05;
                assert!((got - phi_d).abs() < 1e-12, "{b:?} {i}: {got} vs {phi_d}");
                if let Some(r) = b.radius {
                    assert_eq!(op.radius, r);
                }
                if let Some(v) = b.speed {
                    assert_eq!(op.speed, v);
                }
            }
        }
    }

    /// The range check: each limit on its own (standard gauge 1.435 m, so
    /// R_min = 2.87 m), the boundary values inside, in the order speed,
    /// radius, cant deficiency.
    #[test]
    fn operating_range_refuses_each_limit() {
        let range = OperatingRange::default();
        let at = |v: f64, r: f64| base(Some(v), Some(r), 0.0).point().check_range(&range, 1.435, 10.0);
        assert_eq!(at(200.0, f64::INFINITY), Ok(()));
        assert!(matches!(at(200.5, 1e9), Err(OutOfRange::Speed { .. })));
        assert!(matches!(at(1.0, 2.86), Err(OutOfRange::Radius { .. })));
        assert_eq!(at(1.0, 2.87), Ok(()));
        // V²/(R g) = 0.5 exactly: outside |φ_D| < 0.5
        assert!(matches!(at(10.0, 20.0), Err(OutOfRange::CantDeficiency { .. })));
        assert_eq!(at(10.0, 20.1), Ok(()));
        assert!(matches!(at(1e4, 1.0), Err(OutOfRange::Speed { .. })));
    }

    /// A radius sweep is equally spaced in curvature, ends included; a
    /// speed sweep equally in speed.
    #[test]
    fn radius_and_speed_sweeps_are_equally_spaced() {
        let ops = base(Some(20.0), None, 0.0).sweep(
            &Sweep {
                variable: SweepVariable::Radius,
                from: 2000.0,
                to: 400.0,
                points: 5,
            },
            10.0,
        );
        for (i, op) in ops.iter().enumerate() {
            // 1/2000 … 1/400 in 4 steps of 5e-4 1/m
            assert!(
                (1.0 / op.radius - (5e-4 + 5e-4 * i as f64)).abs() < 1e-15,
                "{i}: {op:?}"
            );
        }
        let ops = base(None, Some(600.0), 0.0).sweep(
            &Sweep {
                variable: SweepVariable::Speed,
                from: 10.0,
                to: 30.0,
                points: 3,
            },
            10.0,
        );
        let speeds: Vec<f64> = ops.iter().map(|o| o.speed).collect();
        assert_eq!(speeds, [10.0, 20.0, 30.0]);
    }
}
