//! Kalker's linear creep coefficients C11, C22, C23 for any ellipse and
//! Poisson's ratio, from his Table E.3 and its asymptotes, and C33 from
//! the table our exact half-space solver computed ([`super::c33`]).
//!
//! # Interpolation
//!
//! The table gives C_ij at ν = 0, 0.25, 0.5 and at g = 0.1 … 1.0 on two
//! halves (g = a/b for a ≤ b, g = b/a for a > b). Both halves are joined on
//! one axis, the logarithm of the axis ratio,
//!
//! ```text
//! s = ln(a/b)   ∈ [ln 0.1, ln 10]   (19 knots; g = 1 is an interior knot)
//! ```
//!
//! so the seam a = b is an ordinary knot and the interpolant is C¹ across
//! it. In s the coefficients are smooth and monotone (C11, C22, C23 rise with
//! a/b on the whole range, except C11 at ν = 0.5 which has a shallow minimum
//! near a/b = 0.3).
//!
//! 1. In ν, at each knot, 1/C is the quadratic through the three columns.
//!    1/C rather than C because Kalker's asymptotes are linear in ν for 1/C
//!    (C11 = π²/(4(1−ν)) as a/b → 0); a table column is returned unchanged.
//! 2. In s, a monotone piecewise cubic Hermite interpolant (Fritsch–Carlson
//!    derivatives, harmonic-mean form of Fritsch–Butland): C¹, exact at the
//!    knots, monotone where the data are, no overshoot.
//! 3. Beyond the table (a/b < 0.1 or b/a < 0.1) Kalker's asymptotic
//!    expressions [`crate::literature`] are used, multiplied by a factor that
//!    makes them meet the table at g = 0.1 and tends to 1 as g → 0:
//!
//! ```text
//! C(g) = C_asym(g) · (1 + (r − 1) g/0.1),   r = C_table(0.1) / C_asym(0.1)
//! ```
//!
//!    (r − 1 is between −1 % and +5 %: the asymptotes are not yet exact at
//!    g = 0.1). The result is continuous at g = 0.1 but not C¹ there.
//!
//! C33 (spin–spin) is not in the transcription of Table E.3 we hold and no
//! source giving it was found and read. It is interpolated the same way
//! (steps 1 and 2) in the table [`super::c33`], which this crate's exact
//! half-space solver computed on Table E.3's knots (small-spin limit, full
//! stick, Richardson-extrapolated; estimated error ≤ 0.3 % for most
//! entries, at most 2.7 % (b/a = 0.4, ν = 0.5),
//! data/reference/c33-exact.md). No asymptote of C33 for g → 0 is held,
//! so beyond the table (a/b < 0.1 or b/a < 0.1) `c33` is `None`
//! (refused, not extrapolated).
//!
//! # References
//!
//! - J.J. Kalker, *Three-Dimensional Elastic Bodies in Rolling Contact*,
//!   Kluwer 1990, Appendix E, Table E.3 (values and asymptotes, see
//!   [`crate::literature`]).
//! - F.N. Fritsch, R.E. Carlson, Monotone piecewise cubic interpolation,
//!   SIAM J. Numer. Anal. 17 (1980) 238–246; F.N. Fritsch, J. Butland,
//!   SIAM J. Sci. Stat. Comput. 5 (1984) 300–304.

use super::c33::{C33_EXACT_A_GT_B, C33_EXACT_A_LE_B};
use crate::error::KalkerError;
use crate::literature::{
    kalker_asymptote_small_a_over_b, kalker_asymptote_small_b_over_a, KalkerRow, KALKER_A_GT_B, KALKER_A_LE_B,
    KALKER_G, KALKER_NU,
};
use serde::Serialize;

/// Kalker's dimensionless creep coefficients for one contact ellipse.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct KalkerCoefficients {
    /// C11 [-]: longitudinal force per longitudinal creepage
    pub c11: f64,
    /// C22 [-]: lateral force per lateral creepage
    pub c22: f64,
    /// C23 [-]: lateral force per spin creepage (and spin moment per lateral creepage)
    pub c23: f64,
    /// C33 [-]: spin moment per spin creepage, from the table computed by
    /// our exact half-space solver ([`super::c33`], not Kalker's published
    /// table); `None` beyond the table (a/b < 0.1 or b/a < 0.1: no
    /// asymptote is held)
    pub c33: Option<f64>,
}

/// Number of knots on the joined s = ln(a/b) axis.
const N_KNOTS: usize = 19;

/// The table row of knot `j` (0 ↦ a/b = 0.1, 9 ↦ a = b, 18 ↦ b/a = 0.1).
fn knot_row(j: usize) -> &'static KalkerRow {
    if j < 10 {
        &KALKER_A_LE_B[j]
    } else {
        &KALKER_A_GT_B[18 - j]
    }
}

/// s = ln(a/b) of knot `j`, computed the same way the argument is.
fn knot_s(j: usize) -> f64 {
    if j < 10 {
        KALKER_G[j].ln()
    } else {
        -KALKER_G[18 - j].ln()
    }
}

/// The three ν columns of coefficient `coef` (0: C11, 1: C22, 2: C23 from
/// Table E.3; 3: C33 from [`super::c33`]) at knot `j`.
fn knot_columns(j: usize, coef: usize) -> [f64; 3] {
    if coef < 3 {
        knot_row(j)[coef]
    } else if j < 10 {
        C33_EXACT_A_LE_B[j]
    } else {
        C33_EXACT_A_GT_B[18 - j]
    }
}

/// Coefficient `coef` (0: C11, 1: C22, 2: C23, 3: C33) of knot `j` at
/// Poisson's ratio ν: the table column, or 1/C quadratic through the three
/// columns.
fn knot_value(j: usize, coef: usize, nu: f64) -> f64 {
    let c = knot_columns(j, coef);
    if let Some(i) = KALKER_NU.iter().position(|&v| v == nu) {
        return c[i];
    }
    let [n0, n1, n2] = KALKER_NU;
    let l0 = (nu - n1) * (nu - n2) / ((n0 - n1) * (n0 - n2));
    let l1 = (nu - n0) * (nu - n2) / ((n1 - n0) * (n1 - n2));
    let l2 = (nu - n0) * (nu - n1) / ((n2 - n0) * (n2 - n1));
    1.0 / (l0 / c[0] + l1 / c[1] + l2 / c[2])
}

/// Fritsch–Carlson derivative at knot `j` of the data `y` on the knots.
fn pchip_slope(j: usize, y: &[f64; N_KNOTS]) -> f64 {
    let h = |i: usize| knot_s(i + 1) - knot_s(i);
    let del = |i: usize| (y[i + 1] - y[i]) / h(i);
    if j == 0 || j == N_KNOTS - 1 {
        // shape-preserving three-point end formula
        let (h0, h1, d0, d1) = if j == 0 {
            (h(0), h(1), del(0), del(1))
        } else {
            (h(j - 1), h(j - 2), del(j - 1), del(j - 2))
        };
        let mut d = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
        if d.signum() != d0.signum() {
            d = 0.0;
        } else if d0.signum() != d1.signum() && d.abs() > 3.0 * d0.abs() {
            d = 3.0 * d0;
        }
        return d;
    }
    let (h0, h1, d0, d1) = (h(j - 1), h(j), del(j - 1), del(j));
    if d0 * d1 <= 0.0 {
        return 0.0;
    }
    let w1 = 2.0 * h1 + h0;
    let w2 = h1 + 2.0 * h0;
    (w1 + w2) / (w1 / d0 + w2 / d1)
}

/// Interpolate coefficient `coef` at s inside the table range.
fn interpolate_in_table(s: f64, coef: usize, nu: f64) -> f64 {
    // interval i with s_i ≤ s ≤ s_{i+1}
    let i = (0..N_KNOTS - 1).find(|&i| s <= knot_s(i + 1)).unwrap_or(N_KNOTS - 2);
    // the slopes at i and i + 1 need the knots i − 1 … i + 2 (i − 2 … i + 3 at the ends)
    let mut y = [f64::NAN; N_KNOTS];
    for (j, yj) in y
        .iter_mut()
        .enumerate()
        .take((i + 4).min(N_KNOTS))
        .skip(i.saturating_sub(2))
    {
        *yj = knot_value(j, coef, nu);
    }
    let (s0, s1) = (knot_s(i), knot_s(i + 1));
    if s == s0 {
        return y[i];
    }
    if s == s1 {
        return y[i + 1];
    }
    let h = s1 - s0;
    let t = (s - s0) / h;
    let (d0, d1) = (pchip_slope(i, &y), pchip_slope(i + 1, &y));
    let h00 = (1.0 + 2.0 * t) * (1.0 - t) * (1.0 - t);
    let h10 = t * (1.0 - t) * (1.0 - t);
    let h01 = t * t * (3.0 - 2.0 * t);
    let h11 = t * t * (t - 1.0);
    h00 * y[i] + h10 * h * d0 + h01 * y[i + 1] + h11 * h * d1
}

impl KalkerCoefficients {
    /// The coefficients for semi-axes `a` (rolling direction) and `b`
    /// (lateral) [m, or any common unit] and Poisson's ratio ν ∈ [0, 0.5]
    /// (for two bodies: [`wheelrail_core::MaterialPair::combined_poisson_ratio`]).
    /// Table points are reproduced exactly when a/b (a ≤ b) or b/a (a > b)
    /// is a table row.
    pub fn from_semi_axes(a: f64, b: f64, nu: f64) -> Result<KalkerCoefficients, KalkerError> {
        if !(a > 0.0 && b > 0.0 && a.is_finite() && b.is_finite()) {
            return Err(KalkerError::InvalidSemiAxes { a, b });
        }
        if !(0.0..=0.5).contains(&nu) {
            return Err(KalkerError::InvalidPoissonRatio { nu });
        }
        let g_min = KALKER_G[0];
        let coef = |i: usize| -> f64 {
            if a <= b {
                let g = a / b;
                if g < g_min {
                    let r = knot_value(0, i, nu) / kalker_asymptote_small_a_over_b(g_min, nu)[i];
                    return kalker_asymptote_small_a_over_b(g, nu)[i] * (1.0 + (r - 1.0) * g / g_min);
                }
                interpolate_in_table(g.ln(), i, nu)
            } else {
                let g = b / a;
                if g < g_min {
                    let r = knot_value(N_KNOTS - 1, i, nu) / kalker_asymptote_small_b_over_a(g_min, nu)[i];
                    return kalker_asymptote_small_b_over_a(g, nu)[i] * (1.0 + (r - 1.0) * g / g_min);
                }
                interpolate_in_table(-g.ln(), i, nu)
            }
        };
        // C33: inside the table only (module docs)
        let (g, s) = if a <= b {
            (a / b, (a / b).ln())
        } else {
            (b / a, -(b / a).ln())
        };
        let c33 = (g >= g_min).then(|| interpolate_in_table(s, 3, nu));
        Ok(KalkerCoefficients {
            c11: coef(0),
            c22: coef(1),
            c23: coef(2),
            c33,
        })
    }

    /// The coefficients for the axis ratio g = a/b (any positive value) and ν.
    pub fn from_ratio(g: f64, nu: f64) -> Result<KalkerCoefficients, KalkerError> {
        if g <= 1.0 {
            Self::from_semi_axes(g, 1.0, nu)
        } else {
            Self::from_semi_axes(1.0, 1.0 / g, nu)
        }
    }
}
