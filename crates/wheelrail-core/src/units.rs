//! Physical quantities with units at the boundary.
//!
//! A case file gives a quantity either as a bare number, taken as SI, or as a
//! string `"value unit"` such as `"16.5 in"`, `"3500 lbf"`, `"30e6 psi"`,
//! `"75 ft/s"` or `"2 mrad"`. [`parse_quantity`] turns either into an SI
//! `f64`, checking that the unit measures the [`Dimension`] the field expects.
//! `inf` (bare, as TOML's `inf`, or `"inf"` / `"inf m"`) is accepted for
//! lengths, so that a flat body can be given an infinite radius.
//!
//! Conversion factors are exact by definition (international inch and pound,
//! NIST SP 811, 2008): 1 in = 0.0254 m, 1 ft = 0.3048 m, 1 lb = 0.45359237 kg,
//! 1 lbf = 0.45359237 kg × 9.80665 m/s² = 4.4482216152605 N,
//! 1 psi = 1 lbf/in², 1 mph = 1609.344 m / 3600 s.

use serde::Deserialize;
use std::fmt;

/// What a quantity measures.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dimension {
    /// metres
    Length,
    /// newtons
    Force,
    /// pascals (stress, pressure, elastic modulus)
    Pressure,
    /// metres per second
    Velocity,
    /// radians (dimensionless, but named)
    Angle,
    /// kilograms
    Mass,
    /// 1/m (curvature, spin creepage)
    InverseLength,
    /// kg·m² (moment of inertia)
    MomentOfInertia,
    /// pascals per metre, N/m³ (a stiffness per unit area: the penalty
    /// "stiffness in stick" of an interface)
    StiffnessPerArea,
    /// a pure number (ratio, coefficient)
    Dimensionless,
}

impl Dimension {
    /// The SI unit name, as printed in messages and docs.
    pub fn si_unit(self) -> &'static str {
        match self {
            Dimension::Length => "m",
            Dimension::Force => "N",
            Dimension::Pressure => "Pa",
            Dimension::Velocity => "m/s",
            Dimension::Angle => "rad",
            Dimension::Mass => "kg",
            Dimension::InverseLength => "1/m",
            Dimension::MomentOfInertia => "kg m^2",
            Dimension::StiffnessPerArea => "Pa/m",
            Dimension::Dimensionless => "1",
        }
    }

    fn name(self) -> &'static str {
        match self {
            Dimension::Length => "length",
            Dimension::Force => "force",
            Dimension::Pressure => "pressure",
            Dimension::Velocity => "velocity",
            Dimension::Angle => "angle",
            Dimension::Mass => "mass",
            Dimension::InverseLength => "inverse length",
            Dimension::MomentOfInertia => "moment of inertia",
            Dimension::StiffnessPerArea => "stiffness per unit area",
            Dimension::Dimensionless => "dimensionless number",
        }
    }
}

impl fmt::Display for Dimension {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} [{}]", self.name(), self.si_unit())
    }
}

/// Exact SI factor of every unit name we accept, with its dimension.
const UNITS: &[(&str, Dimension, f64)] = &[
    // length
    ("m", Dimension::Length, 1.0),
    ("mm", Dimension::Length, 1e-3),
    ("um", Dimension::Length, 1e-6),
    ("µm", Dimension::Length, 1e-6),
    ("cm", Dimension::Length, 1e-2),
    ("km", Dimension::Length, 1e3),
    ("in", Dimension::Length, INCH),
    ("ft", Dimension::Length, FOOT),
    // force
    ("N", Dimension::Force, 1.0),
    ("kN", Dimension::Force, 1e3),
    ("MN", Dimension::Force, 1e6),
    ("lbf", Dimension::Force, LBF),
    ("kip", Dimension::Force, 1e3 * LBF),
    // pressure
    ("Pa", Dimension::Pressure, 1.0),
    ("kPa", Dimension::Pressure, 1e3),
    ("MPa", Dimension::Pressure, 1e6),
    ("GPa", Dimension::Pressure, 1e9),
    ("N/mm^2", Dimension::Pressure, 1e6),
    ("psi", Dimension::Pressure, PSI),
    ("ksi", Dimension::Pressure, 1e3 * PSI),
    // velocity
    ("m/s", Dimension::Velocity, 1.0),
    ("km/h", Dimension::Velocity, 1.0 / 3.6),
    ("mph", Dimension::Velocity, 1609.344 / 3600.0),
    ("ft/s", Dimension::Velocity, FOOT),
    // angle
    ("rad", Dimension::Angle, 1.0),
    ("mrad", Dimension::Angle, 1e-3),
    ("urad", Dimension::Angle, 1e-6),
    ("deg", Dimension::Angle, std::f64::consts::PI / 180.0),
    // mass
    ("kg", Dimension::Mass, 1.0),
    ("t", Dimension::Mass, 1e3),
    ("lb", Dimension::Mass, LB),
    // inverse length
    ("1/m", Dimension::InverseLength, 1.0),
    ("1/mm", Dimension::InverseLength, 1e3),
    ("1/in", Dimension::InverseLength, 1.0 / INCH),
    ("1/ft", Dimension::InverseLength, 1.0 / FOOT),
    // moment of inertia
    ("kg m^2", Dimension::MomentOfInertia, 1.0),
    ("kg*m^2", Dimension::MomentOfInertia, 1.0),
    ("lb ft^2", Dimension::MomentOfInertia, LB * FOOT * FOOT),
    ("lb*ft^2", Dimension::MomentOfInertia, LB * FOOT * FOOT),
    // stiffness per unit area (traction per displacement)
    ("Pa/m", Dimension::StiffnessPerArea, 1.0),
    ("N/m^3", Dimension::StiffnessPerArea, 1.0),
    ("N/mm^3", Dimension::StiffnessPerArea, 1e9),
    ("MPa/mm", Dimension::StiffnessPerArea, 1e9),
    ("lbf/in^3", Dimension::StiffnessPerArea, LBF / (INCH * INCH * INCH)),
    ("psi/in", Dimension::StiffnessPerArea, PSI / INCH),
    // dimensionless
    ("1", Dimension::Dimensionless, 1.0),
    ("%", Dimension::Dimensionless, 1e-2),
];

/// One inch, m (exact, international yard and pound agreement 1959).
pub const INCH: f64 = 0.0254;
/// One foot = 12 in, m (exact).
pub const FOOT: f64 = 0.3048;
/// One avoirdupois pound, kg (exact).
pub const LB: f64 = 0.453_592_37;
/// Standard gravity g\[m/s²\] (exact, CGPM 1901): the one g of wheelrail,
/// in the pound-force, in W = m g and in the cant deficiency
/// φ_D = V²/(R g) − φ_SE.
pub const STANDARD_GRAVITY: f64 = 9.806_65;
/// One pound-force, N (exact).
pub const LBF: f64 = LB * STANDARD_GRAVITY;
/// One pound-force per square inch, Pa (exact).
pub const PSI: f64 = LBF / (INCH * INCH);

/// Why a quantity could not be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum UnitError {
    /// The text was not `"value unit"`.
    #[error(
        "cannot read '{text}' as a quantity: expected a number or \"value unit\", e.g. \"16.5 in\" (a {expected})"
    )]
    Malformed {
        /// the text as given
        text: String,
        /// what was expected
        expected: Dimension,
    },
    /// The unit name is not known.
    #[error("unknown unit '{unit}' in '{text}': a {expected} takes one of {known}")]
    UnknownUnit {
        /// the unit as written
        unit: String,
        /// the whole text
        text: String,
        /// what was expected
        expected: Dimension,
        /// the unit names accepted for that dimension
        known: String,
    },
    /// The unit measures something else.
    #[error("'{text}' is a {found}, but a {expected} was expected")]
    WrongDimension {
        /// the whole text
        text: String,
        /// what the unit measures
        found: Dimension,
        /// what was expected
        expected: Dimension,
    },
    /// NaN, or an infinity where none is allowed.
    #[error("'{text}' is not a finite number (a {expected} was expected)")]
    NotFinite {
        /// the text as given
        text: String,
        /// what was expected
        expected: Dimension,
    },
}

/// A quantity as it stands in a case file, before conversion: a bare number
/// (SI) or a `"value unit"` string.
#[derive(Clone, Debug, PartialEq)]
pub enum RawQuantity {
    /// a bare number, SI
    Number(f64),
    /// `"value unit"`
    Text(String),
}

/// What a case file holds where a quantity goes, for the message when it
/// holds something else (a boolean, an array, a table).
pub const QUANTITY_EXPECTED: &str = "a quantity: a number (SI) or a string \"value unit\" such as \"16.5 in\"";

/// A number or a string; anything else is an error saying what a quantity
/// is (serde's `untagged` would say "data did not match any variant of
/// untagged enum RawQuantity").
impl<'de> Deserialize<'de> for RawQuantity {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct Quantity;
        impl serde::de::Visitor<'_> for Quantity {
            type Value = RawQuantity;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(QUANTITY_EXPECTED)
            }
            fn visit_f64<E: serde::de::Error>(self, v: f64) -> Result<RawQuantity, E> {
                Ok(RawQuantity::Number(v))
            }
            fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<RawQuantity, E> {
                Ok(RawQuantity::Number(v as f64))
            }
            fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<RawQuantity, E> {
                Ok(RawQuantity::Number(v as f64))
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<RawQuantity, E> {
                Ok(RawQuantity::Text(v.to_string()))
            }
        }
        deserializer.deserialize_any(Quantity)
    }
}

impl From<f64> for RawQuantity {
    fn from(v: f64) -> Self {
        RawQuantity::Number(v)
    }
}

impl From<&str> for RawQuantity {
    fn from(v: &str) -> Self {
        RawQuantity::Text(v.to_string())
    }
}

impl RawQuantity {
    /// Converts to SI, checking the dimension. Infinite values are accepted
    /// only for lengths (flat radii); NaN never.
    pub fn to_si(&self, expected: Dimension) -> Result<f64, UnitError> {
        match self {
            RawQuantity::Number(v) => check_finite(*v, &v.to_string(), expected),
            RawQuantity::Text(t) => parse_quantity(t, expected),
        }
    }
}

fn check_finite(v: f64, text: &str, expected: Dimension) -> Result<f64, UnitError> {
    if v.is_nan() || (v.is_infinite() && expected != Dimension::Length) {
        return Err(UnitError::NotFinite {
            text: text.to_string(),
            expected,
        });
    }
    Ok(v)
}

/// Parses `"value unit"` (or a bare `"value"`, taken as SI) into SI.
///
/// ```
/// use wheelrail_core::{parse_quantity, Dimension};
/// let r = parse_quantity("16.5 in", Dimension::Length).unwrap();
/// assert!((r - 0.4191).abs() < 1e-15); // 16.5 × 0.0254 m, exact
/// assert!(parse_quantity("3500 N", Dimension::Length).is_err());
/// ```
pub fn parse_quantity(text: &str, expected: Dimension) -> Result<f64, UnitError> {
    let t = text.trim();
    let malformed = || UnitError::Malformed {
        text: text.to_string(),
        expected,
    };
    // split at the first whitespace: number, then unit (which may hold spaces, "kg m^2")
    let (num, unit) = match t.find(char::is_whitespace) {
        Some(i) => (&t[..i], t[i..].trim()),
        None => split_glued(t),
    };
    let value: f64 = match num.to_ascii_lowercase().as_str() {
        "inf" | "+inf" | "infinity" => f64::INFINITY,
        "-inf" | "-infinity" => f64::NEG_INFINITY,
        s => s.parse().map_err(|_| malformed())?,
    };
    let factor = if unit.is_empty() {
        1.0
    } else {
        let hit = UNITS.iter().find(|(name, _, _)| *name == unit);
        match hit {
            Some((_, dim, f)) if *dim == expected => *f,
            Some((_, dim, _)) => {
                return Err(UnitError::WrongDimension {
                    text: text.to_string(),
                    found: *dim,
                    expected,
                })
            }
            None => {
                return Err(UnitError::UnknownUnit {
                    unit: unit.to_string(),
                    text: text.to_string(),
                    expected,
                    known: known_units(expected),
                })
            }
        }
    };
    check_finite(value * factor, text, expected)
}

/// `"16.5in"` → (`"16.5"`, `"in"`): the number ends where a letter other
/// than an exponent starts.
fn split_glued(t: &str) -> (&str, &str) {
    let lower = t.to_ascii_lowercase();
    if lower.trim_start_matches(['+', '-']).starts_with("inf") {
        let n = if lower.contains("infinity") {
            "infinity".len()
        } else {
            3
        };
        let sign = usize::from(lower.starts_with(['+', '-']));
        let cut = (sign + n).min(t.len());
        return (&t[..cut], t[cut..].trim());
    }
    let bytes = t.as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        let c = bytes[i] as char;
        let exponent = (c == 'e' || c == 'E')
            && i > 0
            && bytes[i - 1].is_ascii_digit()
            && bytes
                .get(i + 1)
                .is_some_and(|&n| n.is_ascii_digit() || n == b'-' || n == b'+');
        if c.is_ascii_digit()
            || c == '.'
            || exponent
            || ((c == '-' || c == '+') && (i == 0 || matches!(bytes[i - 1], b'e' | b'E')))
        {
            i += 1;
        } else {
            break;
        }
    }
    (&t[..i], t[i..].trim())
}

fn known_units(dim: Dimension) -> String {
    UNITS
        .iter()
        .filter(|(_, d, _)| *d == dim)
        .map(|(n, _, _)| *n)
        .collect::<Vec<_>>()
        .join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    // Expected factors: NIST SP 811 (2008), Appendix B, exact definitions.
    #[test]
    fn thesis_example_units_convert_exactly() {
        assert_relative_eq!(
            parse_quantity("16.5 in", Dimension::Length).unwrap(),
            0.4191,
            max_relative = 1e-15
        );
        assert_relative_eq!(
            parse_quantity("3500 lbf", Dimension::Force).unwrap(),
            3500.0 * 4.448_221_615_260_5,
            max_relative = 1e-14
        );
        assert_relative_eq!(
            parse_quantity("30e6 psi", Dimension::Pressure).unwrap(),
            30e6 * 6_894.757_293_168_36,
            max_relative = 1e-13
        );
        assert_relative_eq!(
            parse_quantity("75 ft/s", Dimension::Velocity).unwrap(),
            22.86,
            max_relative = 1e-15
        );
        assert_relative_eq!(
            parse_quantity("1145 ft", Dimension::Length).unwrap(),
            348.996,
            max_relative = 1e-15
        );
        assert_relative_eq!(
            parse_quantity("2 mrad", Dimension::Angle).unwrap(),
            0.002,
            max_relative = 1e-15
        );
        assert_relative_eq!(
            parse_quantity("100 km/h", Dimension::Velocity).unwrap(),
            27.777_777_777_777_78,
            max_relative = 1e-14
        );
        assert_relative_eq!(
            parse_quantity("60 mph", Dimension::Velocity).unwrap(),
            26.8224,
            max_relative = 1e-14
        );
        assert_relative_eq!(
            parse_quantity("90 deg", Dimension::Angle).unwrap(),
            std::f64::consts::FRAC_PI_2,
            max_relative = 1e-15
        );
        assert_relative_eq!(
            parse_quantity("1 lb", Dimension::Mass).unwrap(),
            0.453_592_37,
            max_relative = 1e-15
        );
        assert_relative_eq!(
            parse_quantity("210 GPa", Dimension::Pressure).unwrap(),
            210e9,
            max_relative = 1e-15
        );
        assert_relative_eq!(
            parse_quantity("1 ksi", Dimension::Pressure).unwrap(),
            6_894_757.293_168_36,
            max_relative = 1e-13
        );
    }

    /// The thesis' "stiffness in stick" (Moas 1987 Table 1: 1e7 … 5e8 in
    /// its units, pounds and inches): 1 lbf/in³ = 4.4482216152605 N /
    /// (0.0254 m)³ by the exact definitions of the pound-force and the
    /// inch, and the same through psi/in.
    #[test]
    fn stiffness_per_area_units() {
        let d = Dimension::StiffnessPerArea;
        let k = parse_quantity("1e7 lbf/in^3", d).unwrap();
        let exact = 1e7 * 4.448_221_615_260_5 / (0.0254f64 * 0.0254 * 0.0254);
        assert!((k - exact).abs() <= 1e-14 * exact, "{k} vs {exact}");
        let via_psi = parse_quantity("1e7 psi/in", d).unwrap();
        assert!((k - via_psi).abs() <= 1e-14 * k);
        assert_eq!(parse_quantity("2 N/mm^3", d).unwrap(), 2e9);
        assert!(
            parse_quantity("1e7 psi", d).is_err(),
            "a pressure is not a stiffness per area"
        );
    }

    #[test]
    fn bare_numbers_are_si_and_glued_units_read() {
        assert_eq!(parse_quantity("0.46", Dimension::Length).unwrap(), 0.46);
        assert_relative_eq!(
            parse_quantity("460mm", Dimension::Length).unwrap(),
            0.46,
            max_relative = 1e-15
        );
        assert_relative_eq!(
            parse_quantity("1.5e-3m", Dimension::Length).unwrap(),
            1.5e-3,
            max_relative = 1e-15
        );
        assert_eq!(RawQuantity::Number(3.0).to_si(Dimension::Force).unwrap(), 3.0);
    }

    #[test]
    fn infinity_only_for_lengths() {
        assert!(parse_quantity("inf", Dimension::Length).unwrap().is_infinite());
        assert!(parse_quantity("inf in", Dimension::Length).unwrap().is_infinite());
        assert!(RawQuantity::Number(f64::INFINITY)
            .to_si(Dimension::Length)
            .unwrap()
            .is_infinite());
        assert!(matches!(
            parse_quantity("inf", Dimension::Force),
            Err(UnitError::NotFinite { .. })
        ));
        assert!(matches!(
            RawQuantity::Number(f64::NAN).to_si(Dimension::Length),
            Err(UnitError::NotFinite { .. })
        ));
    }

    #[test]
    fn wrong_dimension_and_unknown_unit_are_errors() {
        let e = parse_quantity("3500 N", Dimension::Length).unwrap_err();
        assert!(
            matches!(
                e,
                UnitError::WrongDimension {
                    found: Dimension::Force,
                    ..
                }
            ),
            "{e}"
        );
        let e = parse_quantity("3 furlong", Dimension::Length).unwrap_err();
        assert!(e.to_string().contains("furlong") && e.to_string().contains("mm"), "{e}");
        assert!(matches!(
            parse_quantity("abc mm", Dimension::Length),
            Err(UnitError::Malformed { .. })
        ));
        assert!(matches!(
            parse_quantity("", Dimension::Length),
            Err(UnitError::Malformed { .. })
        ));
    }
}
