//! Undeformed gap functions h(x, y) \[m\] sampled at the element centres of
//! a [`Grid`] (the collocation points of the normal problem), flat index
//! `k = i + nx j`.
//!
//! * [`hertz`]: the Hertz quadratic `h = A x² + B y²` (Moas 1987, eq 2.1).
//! * [`moas_example2`]: the thesis' Example #2 (Moas 1987, §4.5), a body of
//!   revolution whose lateral radius jumps at the contact point.
//! * [`sampled`]: any gap function, e.g. the real wheel/rail gap from two
//!   profiles (written in the geometry crate).
//!
//! The thesis names the rolling direction y and the lateral direction z;
//! here x is the rolling direction (the thesis' y) and y the lateral one
//! (the thesis' z, same sign).

use super::grid::Grid;

/// Gap `f(x, y)` \[m\] at every element centre of `grid`.
pub fn sampled(grid: &Grid, f: impl Fn(f64, f64) -> f64) -> Vec<f64> {
    let mut h = Vec::with_capacity(grid.len());
    for j in 0..grid.ny {
        let y = grid.y(j);
        for i in 0..grid.nx {
            h.push(f(grid.x(i), y));
        }
    }
    h
}

/// The Hertz gap `h = A x² + B y²` \[m\] with `a_coef` = A, `b_coef` = B
/// [1/m] (Moas 1987, eq 2.1; A = (1/R1 + 1/R2)/2 along x, B = (1/R'1 + 1/R'2)/2 along y).
pub fn hertz(grid: &Grid, a_coef: f64, b_coef: f64) -> Vec<f64> {
    sampled(grid, |x, y| a_coef * x * x + b_coef * y * y)
}

/// The gap of Moas 1987, §4.5, Example #2 \[m\]: body 1 of rolling radius
/// `r1` (R1 = 16.5 in in the thesis) whose lateral radius is
/// `r1p_negative_y` for y < 0 (R'1 = ∞ there) and `r1p_positive_y` for
/// y > 0 (R'1 = 14 in), against the cylinder of lateral radius `r2p`
/// (R'2 = 10 in; R2 = ∞):
///
/// ```text
/// h(x, y) = x² / (2 R1) + (y² / 2) · (1/R'1(y) + 1/R'2),
/// ```
///
/// the second-order gap of each half (Moas 1987, eq 2.1 per side). The
/// thesis' lateral coordinate z is our y with the same sign, so its
/// "z > 0" (R'1 = 14 in) is our y > 0. Radii in \[m\]; `f64::INFINITY` is
/// flat. The gap and its slope are continuous at y = 0, its curvature jumps.
pub fn moas_example2(grid: &Grid, r1: f64, r1p_negative_y: f64, r1p_positive_y: f64, r2p: f64) -> Vec<f64> {
    sampled(grid, |x, y| {
        let r1p = if y < 0.0 { r1p_negative_y } else { r1p_positive_y };
        x * x / (2.0 * r1) + 0.5 * y * y * (1.0 / r1p + 1.0 / r2p)
    })
}
