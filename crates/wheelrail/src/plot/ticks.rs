//! Axis ticks at round numbers and their labels: as many decimals as the
//! step needs and no more ("700", not "700.0"), the same on every label of
//! an axis, zero without a sign (never "−0.0"), a true minus sign, and an exponent for very small
//! or very large magnitudes.

/// The ticks of an axis.
#[derive(Clone, Debug, PartialEq)]
pub struct Ticks {
    /// tick positions, in data units, ascending
    pub values: Vec<f64>,
    /// their labels
    pub labels: Vec<String>,
    /// the spacing
    pub step: f64,
}

/// A round step (1, 2, 2.5 or 5 × 10ᵏ) that gives at most `max_ticks`
/// intervals over `span`.
pub fn nice_step(span: f64, max_ticks: usize) -> f64 {
    let raw = span / max_ticks.max(1) as f64;
    if !(raw.is_finite() && raw > 0.0) {
        return 1.0;
    }
    let mag = 10f64.powf(raw.log10().floor());
    for m in [1.0, 2.0, 2.5, 5.0, 10.0] {
        if m * mag >= raw * (1.0 - 1e-9) {
            return m * mag;
        }
    }
    10.0 * mag
}

/// The decimals a step needs: the fewest d with step·10ᵈ an integer.
fn decimals(step: f64) -> usize {
    (0..15)
        .find(|&d| {
            let s = step * 10f64.powi(d as i32);
            (s - s.round()).abs() <= 1e-6 * s.abs().max(1.0)
        })
        .unwrap_or(15)
}

/// Ticks at multiples of a round step inside [lo, hi], at most about
/// `max_ticks` intervals but at least three ticks (a finer step when the
/// range holds fewer: one tick labels nothing); a value within 1e-9 of a
/// step from zero is zero.
pub fn linear(lo: f64, hi: f64, max_ticks: usize) -> Ticks {
    let at = |step: f64| -> Vec<f64> {
        let k0 = (lo / step - 1e-9).ceil() as i64;
        let k1 = (hi / step + 1e-9).floor() as i64;
        (k0..=k1.max(k0))
            .map(|k| k as f64 * step)
            .map(|v| if v.abs() < 1e-9 * step { 0.0 } else { v })
            .filter(|v| *v >= lo - 1e-9 * step && *v <= hi + 1e-9 * step)
            .collect()
    };
    let mut n = max_ticks.max(1);
    let (mut step, mut values) = (nice_step(hi - lo, n), Vec::new());
    while n <= 4 * max_ticks.max(2) {
        step = nice_step(hi - lo, n);
        values = at(step);
        if values.len() >= 3 {
            break;
        }
        n += 1;
    }
    let labels = labels(&values, step);
    Ticks { values, labels, step }
}

/// The labels of ticks spaced `step` apart (see the module docs).
pub fn labels(values: &[f64], step: f64) -> Vec<String> {
    let biggest = values.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let scientific = biggest >= 1e5 || (biggest > 0.0 && biggest < 1e-3);
    values
        .iter()
        .map(|&v| {
            // zero in the axis's decimals and without a sign ("0.0", never "−0.0")
            let zero = || {
                if scientific {
                    "0".to_string()
                } else {
                    format!("{:.*}", decimals(step), 0.0)
                }
            };
            if v == 0.0 || v.abs() < 1e-9 * step {
                return zero();
            }
            let s = if scientific {
                let e = v.abs().log10().floor() as i32;
                let digits = decimals(step / 10f64.powi(e));
                let m = format!("{:.*}", digits, v / 10f64.powi(e));
                let m = if m.contains('.') {
                    m.trim_end_matches('0').trim_end_matches('.').to_string()
                } else {
                    m
                };
                format!("{m}e{e}")
            } else {
                format!("{:.*}", decimals(step), v)
            };
            if s.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') {
                zero()
            } else if let Some(positive) = s.strip_prefix('-') {
                format!("−{positive}")
            } else {
                s
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Seeded ranges of every sign and magnitude: the ticks lie in the
    /// range, are evenly spaced, include 0 when the range does, and no label
    /// is "−0", "-0" or ends in a needless ".0".
    #[test]
    fn tick_labels_are_never_minus_zero_or_padded() {
        let mut s = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..2000 {
            let e = (next() * 16.0 - 8.0).floor();
            let scale = 10f64.powf(e);
            let a = (next() * 2.0 - 1.0) * 10.0 * scale;
            let b = a + (0.01 + next() * 20.0) * scale;
            let t = linear(a, b, 2 + (next() * 8.0) as usize);
            assert!(t.values.len() >= 3, "{a} {b}: {:?}", t.values);
            for (v, l) in t.values.iter().zip(&t.labels) {
                assert!(*v >= a - 1e-9 * t.step && *v <= b + 1e-9 * t.step);
                let digits_zero = l.trim_start_matches(['-', '−']).chars().all(|c| c == '0' || c == '.');
                assert!(!digits_zero || !l.starts_with(['-', '−']), "a signed zero: {l}");
                assert!(!digits_zero || *v == 0.0, "a label 0 for {v}: {l}");
                assert!(!l.starts_with('-'), "a hyphen for a minus sign: {l}");
            }
            if a < 0.0 && b > 0.0 {
                assert!(t.values.contains(&0.0), "{a} {b}: {:?}", t.values);
            }
            let d: Vec<f64> = t.values.windows(2).map(|w| w[1] - w[0]).collect();
            assert!(d.iter().all(|x| (x - t.step).abs() < 1e-6 * t.step));
            // integer steps have integer labels
            if t.step >= 1.0 && t.step.fract() == 0.0 && b.abs().max(a.abs()) < 1e5 {
                assert!(t.labels.iter().all(|l| !l.contains('.')), "{:?}", t.labels);
            }
        }
    }

    #[test]
    fn labels_of_typical_axes() {
        assert_eq!(linear(-0.05, 0.95, 5).labels, ["0.0", "0.2", "0.4", "0.6", "0.8"]);
        assert_eq!(
            linear(0.0, 3000.0, 6).labels,
            ["0", "500", "1000", "1500", "2000", "2500", "3000"]
        );
        assert_eq!(linear(-12.0, 12.0, 6).labels, ["−10", "−5", "0", "5", "10"]);
        assert_eq!(linear(0.0, 1.0, 4).labels, ["0.00", "0.25", "0.50", "0.75", "1.00"]);
        assert_eq!(
            linear(-1e-17, 1.0, 4).labels[0],
            "0.00",
            "a rounding-noise tick is zero"
        );
        assert_eq!(linear(0.0, 4e-5, 4).labels, ["0", "1e-5", "2e-5", "3e-5", "4e-5"]);
        assert_eq!(linear(0.0, 2e6, 4).labels, ["0", "5e5", "1e6", "1.5e6", "2e6"]);
        // a range that holds one tick at the coarse step gets a finer one
        assert_eq!(linear(1.4, 9.6, 3).labels, ["2.5", "5.0", "7.5"]);
    }
}
