//! Numbers in messages: at most 6 significant digits, never hundreds.
//!
//! `format!("{v}")` prints an `f64` in its shortest round-trip form without
//! an exponent, so `1e300` comes out as 301 digits, `5e-324` as 324 zeros
//! and a computed `1.6898669246283307e-4` with 17 digits. [`Sig`] prints
//! what a message needs:
//!
//! * a value that has at most 6 significant digits (a number as the user
//!   typed it: `1e-30`, `0.65`, `3500`) exactly so; any other rounded to
//!   5 significant digits, trailing zeros dropped;
//! * positional from 0.001 up to 1e6, with an exponent outside (`1e300`,
//!   `5e-324`, `1.6899e-4`, `3.1155e8`);
//! * `inf`, `-inf`, `NaN` as such.
//!
//! ```
//! use wheelrail_core::fmt::Sig;
//! assert_eq!(Sig(1e300).to_string(), "1e300");
//! assert_eq!(Sig(5e-324).to_string(), "5e-324");
//! assert_eq!(Sig(0.09994717750577287).to_string(), "0.099947");
//! assert_eq!(Sig(3500.0).to_string(), "3500");
//! ```

use std::fmt;

/// An `f64` displayed with at most 6 significant digits (module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sig(pub f64);

/// Significant digits kept when a value has more than [`MAX_EXACT`].
const ROUNDED: usize = 5;
/// Values with at most this many significant digits print exactly.
const MAX_EXACT: usize = 6;

impl fmt::Display for Sig {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v = self.0;
        if !v.is_finite() {
            return write!(f, "{v}");
        }
        if v == 0.0 {
            return f.write_str("0");
        }
        let shortest = format!("{:e}", v.abs());
        let (mantissa, _) = shortest.split_once('e').expect("`{:e}` has an exponent");
        let digits = mantissa.bytes().filter(u8::is_ascii_digit).count();
        let scientific = if digits <= MAX_EXACT {
            shortest
        } else {
            format!("{:.*e}", ROUNDED - 1, v.abs())
        };
        let (mantissa, exponent) = scientific.split_once('e').expect("`{:e}` has an exponent");
        let exponent: i32 = exponent.parse().expect("`{:e}` has an integer exponent");
        let mut digits: String = mantissa.chars().filter(char::is_ascii_digit).collect();
        while digits.len() > 1 && digits.ends_with('0') {
            digits.pop();
        }
        if v < 0.0 {
            f.write_str("-")?;
        }
        if (-3..6).contains(&exponent) {
            if exponent < 0 {
                let zeros = "0".repeat((-exponent - 1) as usize);
                write!(f, "0.{zeros}{digits}")
            } else {
                let int_len = exponent as usize + 1;
                if digits.len() <= int_len {
                    write!(f, "{digits}{}", "0".repeat(int_len - digits.len()))
                } else {
                    write!(f, "{}.{}", &digits[..int_len], &digits[int_len..])
                }
            }
        } else if digits.len() == 1 {
            write!(f, "{digits}e{exponent}")
        } else {
            write!(f, "{}.{}e{exponent}", &digits[..1], &digits[1..])
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Sig;

    /// Each rule of the module docs, with the numbers issue #14 found
    /// printed in full (1e300, 5e-324, 1e-30, 17-digit computed values).
    #[test]
    fn numbers_have_at_most_six_significant_digits() {
        for (v, text) in [
            (1e300, "1e300"),
            (5e-324, "5e-324"),
            (1e-30, "1e-30"),
            (-1e-30, "-1e-30"),
            (0.65, "0.65"),
            (3500.0, "3500"),
            (123456.0, "123456"),
            (1234567.0, "1.2346e6"),
            (1e6, "1e6"),
            (0.001, "0.001"),
            (0.000999, "9.99e-4"),
            (1.6898669246283307e-4, "1.6899e-4"),
            (0.09994717750577287, "0.099947"),
            (311552948.4930604, "3.1155e8"),
            (1.1930326890956813, "1.193"),
            (113649845491.78615, "1.1365e11"),
            (9.999996, "10"),
            (-2.5, "-2.5"),
            (0.0, "0"),
            (-0.0, "0"),
            (f64::INFINITY, "inf"),
            (f64::NEG_INFINITY, "-inf"),
            (f64::NAN, "NaN"),
        ] {
            assert_eq!(Sig(v).to_string(), text, "{v:e}");
        }
    }
}
