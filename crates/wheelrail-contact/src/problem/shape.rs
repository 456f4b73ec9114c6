//! The undeformed gap of one patch, in the patch frame (`x` rolling, `y`
//! lateral): a Hertz quadratic, the thesis' Example #2 bodies or a wheel/rail
//! gap surface of one contact region; where it falls below an approach, and
//! a rough approach for a load.

use crate::exact::{gap as exact_gap, Grid};
use crate::hertz::{HertzGeometry, HertzSolution};
use wheelrail_core::MaterialPair;
use wheelrail_geometry::GapSurface;

/// The undeformed gap `h(x, y)` of one patch.
#[derive(Clone, Debug, PartialEq)]
pub enum GapShape {
    /// `A x² + B y²` (Moas 1987 eq 2.1), `A = a_coef`, `B = b_coef` \[1/m\].
    Hertz {
        /// A \[1/m\]
        a_coef: f64,
        /// B \[1/m\]
        b_coef: f64,
    },
    /// The thesis' Example #2 bodies (Moas 1987 §4.5), radii \[m\]:
    /// `h = x²/(2 R1) + (y²/2)(1/R'1(y) + 1/R'2)`.
    Example2 {
        /// R1: body 1 in the rolling direction \[m\]
        r1: f64,
        /// R'1 for y < 0 \[m\]
        r1p_negative_y: f64,
        /// R'1 for y > 0 \[m\]
        r1p_positive_y: f64,
        /// R'2: body 2 laterally \[m\]
        r2p: f64,
    },
    /// A wheel/rail gap surface of one contact region; patch `y = σ s`
    /// (`wheelrail_geometry::gap`).
    Surface(Box<GapSurface>),
}

impl GapShape {
    /// The Hertz gap of a [`HertzGeometry`].
    pub fn hertz(geometry: &HertzGeometry) -> GapShape {
        GapShape::Hertz {
            a_coef: geometry.a_curv,
            b_coef: geometry.b_curv,
        }
    }

    /// h(x, y) \[m\].
    pub fn h(&self, x: f64, y: f64) -> f64 {
        match self {
            GapShape::Hertz { a_coef, b_coef } => a_coef * x * x + b_coef * y * y,
            GapShape::Example2 {
                r1,
                r1p_negative_y,
                r1p_positive_y,
                r2p,
            } => {
                let r1p = if y < 0.0 { r1p_negative_y } else { r1p_positive_y };
                x * x / (2.0 * r1) + 0.5 * y * y * (1.0 / r1p + 1.0 / r2p)
            }
            GapShape::Surface(s) => s.at(x, s.side.sign() * y),
        }
    }

    /// The gap at the element centres of `grid` \[m\].
    pub fn sample(&self, grid: &Grid) -> Vec<f64> {
        match self {
            GapShape::Hertz { a_coef, b_coef } => exact_gap::hertz(grid, *a_coef, *b_coef),
            GapShape::Example2 {
                r1,
                r1p_negative_y,
                r1p_positive_y,
                r2p,
            } => exact_gap::moas_example2(grid, *r1, *r1p_negative_y, *r1p_positive_y, *r2p),
            GapShape::Surface(_) => exact_gap::sampled(grid, |x, y| self.h(x, y)),
        }
    }

    /// A box `[x_min, x_max, y_min, y_max]` \[m\] that holds the region
    /// {h < δ} (which holds the contact area at approach δ), or `None` if
    /// the gap nowhere falls below δ.
    pub fn region(&self, delta: f64) -> Option<[f64; 4]> {
        if delta <= 0.0 {
            return None;
        }
        match self {
            GapShape::Hertz { a_coef, b_coef } => {
                let (x, y) = ((delta / a_coef).sqrt(), (delta / b_coef).sqrt());
                Some([-x, x, -y, y])
            }
            GapShape::Example2 {
                r1,
                r1p_negative_y,
                r1p_positive_y,
                r2p,
            } => {
                let x = (2.0 * r1 * delta).sqrt();
                let side = |r1p: f64| (2.0 * delta / (1.0 / r1p + 1.0 / r2p)).sqrt();
                Some([-x, x, -side(*r1p_negative_y), side(*r1p_positive_y)])
            }
            GapShape::Surface(s) => {
                let (mut lo, mut hi, mut xmax) = (f64::INFINITY, f64::NEG_INFINITY, 0.0_f64);
                let n = s.s.len();
                let ds = spacing(s, 0.0);
                for k in 0..n {
                    if s.h0[k] < delta {
                        lo = lo.min(s.s[k] - ds);
                        hi = hi.max(s.s[k] + ds);
                        let kr = s.rolling_curvature[k].max(1e-6);
                        xmax = xmax.max((2.0 * (delta - s.h0[k]) / kr).sqrt());
                    }
                }
                if lo >= hi || xmax <= 0.0 {
                    return None;
                }
                let (lo, hi) = (lo.max(s.s[0]), hi.min(s.s[n - 1]));
                let (y0, y1) = if s.side.sign() > 0.0 { (lo, hi) } else { (-hi, -lo) };
                Some([-xmax, xmax, y0, y1])
            }
        }
    }

    /// The lateral range \[m\] over which the gap is known (a gap surface's
    /// samples, in patch y), `None` where it is unbounded.
    pub fn y_limits(&self) -> Option<(f64, f64)> {
        match self {
            GapShape::Surface(s) => {
                let (lo, hi) = (s.s[0], s.s[s.s.len() - 1]);
                Some(if s.side.sign() > 0.0 { (lo, hi) } else { (-hi, -lo) })
            }
            _ => None,
        }
    }

    /// A rough approach \[m\] for the load `n` \[N\]: Hertz with the gap's
    /// curvatures at its lowest point (the larger where they differ; for a
    /// gap surface the lateral one by a second difference over ±1 mm, at
    /// least 2 % of the rolling one); 10 µm where Hertz fails.
    pub fn approach_estimate(&self, n: f64, materials: &MaterialPair) -> f64 {
        let (a_coef, b_coef) = match self {
            GapShape::Hertz { a_coef, b_coef } => (*a_coef, *b_coef),
            GapShape::Example2 {
                r1,
                r1p_negative_y,
                r1p_positive_y,
                r2p,
            } => (0.5 / r1, 0.5 * (1.0 / r1p_negative_y.min(*r1p_positive_y) + 1.0 / r2p)),
            GapShape::Surface(s) => {
                let k0 =
                    s.h0.iter()
                        .enumerate()
                        .min_by(|a, b| a.1.total_cmp(b.1))
                        .map(|(k, _)| k)
                        .unwrap_or(0);
                let a = 0.5 * s.rolling_curvature[k0].max(1e-3);
                let n = s.s.len();
                let ds = spacing(s, 1.0);
                let m = ((1e-3 / ds).round() as usize).max(1);
                let b = if k0 >= m && k0 + m < n {
                    (s.h0[k0 + m] + s.h0[k0 - m] - 2.0 * s.h0[k0]) / (2.0 * (m as f64 * ds).powi(2))
                } else {
                    a
                };
                (a, b.max(0.02 * a))
            }
        };
        HertzSolution::solve(&HertzGeometry::new(a_coef, b_coef), n, materials)
            .map(|h| h.approach)
            .unwrap_or(1e-5)
    }
}

/// The sample spacing of a gap surface \[m\] (`single` for one sample).
fn spacing(s: &GapSurface, single: f64) -> f64 {
    let n = s.s.len();
    if n > 1 {
        (s.s[n - 1] - s.s[0]) / (n - 1) as f64
    } else {
        single
    }
}
