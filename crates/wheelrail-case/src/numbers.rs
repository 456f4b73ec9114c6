//! Numbers as the outputs write them.

use anyhow::Result;

/// Formats rows of numbers as CSV with a header line.
pub fn csv_string(header: &[&str], rows: &[Vec<f64>]) -> Result<String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(header)?;
    for row in rows {
        w.write_record(row.iter().map(|v| format_number(*v)))?;
    }
    Ok(String::from_utf8(w.into_inner().map_err(|e| anyhow::anyhow!("{e}"))?)?)
}

/// A number for CSV: shortest round-trip form, with an exponent for very
/// small or large magnitudes (`1e-300`, not 300 zeros); empty for NaN (no value).
pub fn format_number(v: f64) -> String {
    if v.is_nan() {
        String::new()
    } else if v == 0.0 || (1e-5..1e16).contains(&v.abs()) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// `v`, or 0 when it is round-off noise: smaller than 1e-9 of `scale`,
/// the size of the quantities it is computed from (a lateral force of
/// −1.5e-9 N beside a longitudinal one of 1e4 N is a zero).
pub fn round_off(v: f64, scale: f64) -> f64 {
    if v.abs() < 1e-9 * scale.abs() {
        0.0
    } else {
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_off_noise_is_zero() {
        assert_eq!(round_off(-1.5458e-9, 1.39e4), 0.0);
        assert_eq!(round_off(-12.18, 1.39e4), -12.18);
        assert_eq!(round_off(1e-30, 0.0), 1e-30);
    }

    #[test]
    fn csv_has_header_and_rows() {
        let s = csv_string(
            &["y", "r"],
            &[vec![0.0, 0.46], vec![0.001, f64::NAN], vec![1e-300, -2.5e20]],
        )
        .unwrap();
        assert_eq!(s, "y,r\n0,0.46\n0.001,\n1e-300,-2.5e20\n");
    }
}
