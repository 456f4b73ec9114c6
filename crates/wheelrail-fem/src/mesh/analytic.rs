//! Analytic bodies: the thesis' crossed cylinders (Moas 1987, §4.4,
//! Example #1) and its non-Hertzian body of revolution (§4.5, Example #2),
//! with exact circular profiles.
//!
//! ```text
//!  wheel (body 1): radius R1 in the rolling plane, lateral crown of two
//!                  circular arcs tangent at y = 0 (R'1 below / above y = 0)
//!  rail  (body 2): straight (R2 = ∞), lateral crown R'2
//!
//!  exact gap at arc length s, lateral y:
//!     h(s, y) = R1 (1 − cos(s/R1)) + c_w(y) cos(s/R1) + c_r(y)
//!     c(y)    = R − √(R² − y²) on the side's arc (0 for R = ∞)
//!  ≈ s²/(2 R1) + y²/2 (1/R'1(y) + 1/R'2)   (the solver's gap, Moas eq 2.1)
//! ```
//!
//! The half-space solver of Example #2 (`wheelrail_contact::exact::gap::
//! moas_example2`) takes the second-order gap of each half with R'1 = 14 in
//! for y > 0 (the thesis' lateral "z > 0" is our y > 0, same sign) and
//! R'1 = ∞ for y < 0; the wheel here has the same sides, with the exact arcs.

use super::body::{rail_extrusion, wheel_of_revolution, BodyMesh};
use super::options::{MeshError, MeshOptions, SemiAxes};
use wheelrail_contact::exact::Grid;
use wheelrail_contact::literature::{MOAS_EX2_R1, MOAS_EX2_R1P_NEGATIVE_Y, MOAS_EX2_R1P_POSITIVE_Y, MOAS_EX2_R2P};

/// A lateral profile of two circular arcs tangent to the contact plane at
/// y = 0, one radius on each side (`f64::INFINITY` for flat), convex toward
/// the other body.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Crown {
    /// radius of the arc for y < 0 \[m\]
    pub radius_negative_y: f64,
    /// radius of the arc for y ≥ 0 \[m\]
    pub radius_positive_y: f64,
}

impl Crown {
    /// A flat profile (a cylinder's generatrix).
    pub const FLAT: Crown = Crown {
        radius_negative_y: f64::INFINITY,
        radius_positive_y: f64::INFINITY,
    };

    /// One circle of radius `r` \[m\] on both sides.
    pub fn circle(r: f64) -> Crown {
        Crown {
            radius_negative_y: r,
            radius_positive_y: r,
        }
    }

    /// The offset of the arc from the tangent plane at `y` \[m\]:
    /// `R − √(R² − y²)` (written `y² / (R + √(R² − y²))` to avoid
    /// cancellation), 0 for a flat side, NaN beyond the arc (|y| > R).
    pub fn offset(&self, y: f64) -> f64 {
        let r = if y < 0.0 {
            self.radius_negative_y
        } else {
            self.radius_positive_y
        };
        if r.is_infinite() {
            0.0
        } else {
            y * y / (r + (r * r - y * y).sqrt())
        }
    }

    fn validate(&self, field_negative: &'static str, field_positive: &'static str) -> Result<(), MeshError> {
        for (field, r) in [
            (field_negative, self.radius_negative_y),
            (field_positive, self.radius_positive_y),
        ] {
            if r.is_nan() || r <= 0.0 {
                return Err(MeshError::InvalidOption {
                    field,
                    value: r,
                    expected: "a convex radius > 0 (inf for flat) [m]",
                });
            }
        }
        Ok(())
    }
}

/// Two bodies crossed at right angles: a wheel of revolution (rolling
/// radius R1, lateral crown) on a straight rail (lateral crown).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CrossedBodies {
    /// R1: the wheel's radius in the rolling plane \[m\]
    pub rolling_radius: f64,
    /// the wheel's lateral profile (R'1 on each side)
    pub wheel_crown: Crown,
    /// the rail's lateral profile (R'2)
    pub rail_crown: Crown,
}

/// The wheel and rail meshes of one contact.
#[derive(Clone, Debug)]
pub struct BodyPair {
    /// body 1, z ≥ 0
    pub wheel: BodyMesh,
    /// body 2, z ≤ 0
    pub rail: BodyMesh,
}

impl CrossedBodies {
    /// Moas 1987, §4.4, Example #1: R1 = 16.5 in, R'1 = ∞; R2 = ∞,
    /// R'2 = 10 in (the same R1 and R'2 as Example #2, §4.5, whose
    /// constants are in `wheelrail_contact::literature`).
    pub fn moas_example1() -> CrossedBodies {
        CrossedBodies {
            rolling_radius: MOAS_EX2_R1,
            wheel_crown: Crown::FLAT,
            rail_crown: Crown::circle(MOAS_EX2_R2P),
        }
    }

    /// Moas 1987, §4.5, Example #2: body 1 with R1 = 16.5 in and
    /// R'1 = ∞ for y < 0, 14 in for y > 0; body 2 as in Example #1.
    pub fn moas_example2() -> CrossedBodies {
        CrossedBodies {
            rolling_radius: MOAS_EX2_R1,
            wheel_crown: Crown {
                radius_negative_y: MOAS_EX2_R1P_NEGATIVE_Y,
                radius_positive_y: MOAS_EX2_R1P_POSITIVE_Y,
            },
            rail_crown: Crown::circle(MOAS_EX2_R2P),
        }
    }

    /// The exact undeformed gap \[m\] between the wheel surface point at arc
    /// length `s` on the rolling circle and lateral `y` and the rail surface
    /// point at x = `s`, y, measured along z (module doc).
    pub fn gap(&self, s: f64, y: f64) -> f64 {
        let r1 = self.rolling_radius;
        let c = (s / r1).cos();
        r1 * (1.0 - c) + self.wheel_crown.offset(y) * c + self.rail_crown.offset(y)
    }

    /// Meshes both bodies on `grid`.
    ///
    /// # Errors
    /// As [`wheel_of_revolution`] and [`rail_extrusion`]; a radius that is
    /// not positive is [`MeshError::InvalidOption`] naming it.
    pub fn mesh(&self, grid: &Grid, semi: SemiAxes, options: &MeshOptions) -> Result<BodyPair, MeshError> {
        self.wheel_crown
            .validate("wheel_crown.radius_negative_y", "wheel_crown.radius_positive_y")?;
        self.rail_crown
            .validate("rail_crown.radius_negative_y", "rail_crown.radius_positive_y")?;
        let wheel = wheel_of_revolution(grid, semi, options, self.rolling_radius, |y| self.wheel_crown.offset(y))?;
        let rail = rail_extrusion(grid, semi, options, |y| self.rail_crown.offset(y))?;
        Ok(BodyPair { wheel, rail })
    }
}
