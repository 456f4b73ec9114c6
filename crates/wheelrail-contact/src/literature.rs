//! Numbers taken from the literature, each with its citation on the line.
//!
//! Nothing else in this crate holds a published number; the kernels read
//! them from here. The human-readable copy of the Kalker table, with its
//! provenance and the checks it passes, is
//! `data/reference/kalker-coefficients.md`; a test compares the two.
//!
//! # References
//!
//! - J.J. Kalker, *Three-Dimensional Elastic Bodies in Rolling Contact*,
//!   Kluwer, 1990, Appendix E, Table E.3 (linear creep coefficients and
//!   their asymptotes for g → 0), as transcribed in the open-source CONTACT
//!   program (Vollebregt & Kalker, `src/m_hertz.f90`, subroutine `linrol`,
//!   Apache-2.0; read, not copied).

// Table entries such as 3.14 are Kalker's numbers, not approximations of π.
#![allow(clippy::approx_constant)]

/// Poisson's ratios of the three columns of Kalker's Table E.3.
pub const KALKER_NU: [f64; 3] = [0.0, 0.25, 0.5]; // Kalker 1990, Table E.3, column heads

/// The axis ratios of the rows of Kalker's Table E.3: g = a/b in the first
/// half (a ≤ b), g = b/a in the second half (a > b).
pub const KALKER_G: [f64; 10] = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]; // Kalker 1990, Table E.3, row heads

/// One row of Kalker's Table E.3: `[C11, C22, C23]`, each at ν = 0, 0.25, 0.5.
pub type KalkerRow = [[f64; 3]; 3];

/// Kalker's Table E.3, case a ≤ b, rows g = a/b = 0.1 … 1.0:
/// `[[C11 ν=0, .25, .5], [C22 …], [C23 …]]`.
#[rustfmt::skip]
pub const KALKER_A_LE_B: [KalkerRow; 10] = [
    [[2.51, 3.31, 4.85], [2.51, 2.52, 2.53], [0.334, 0.473, 0.731]], // Kalker 1990, Table E.3, a/b = 0.1
    [[2.59, 3.37, 4.81], [2.59, 2.63, 2.66], [0.483, 0.603, 0.809]], // Kalker 1990, Table E.3, a/b = 0.2
    [[2.68, 3.44, 4.80], [2.68, 2.75, 2.81], [0.607, 0.715, 0.889]], // Kalker 1990, Table E.3, a/b = 0.3
    [[2.78, 3.53, 4.82], [2.78, 2.88, 2.98], [0.720, 0.823, 0.977]], // Kalker 1990, Table E.3, a/b = 0.4
    [[2.88, 3.62, 4.83], [2.88, 3.01, 3.14], [0.827, 0.929, 1.07]],  // Kalker 1990, Table E.3, a/b = 0.5
    [[2.98, 3.72, 4.91], [2.98, 3.14, 3.31], [0.930, 1.03, 1.18]],   // Kalker 1990, Table E.3, a/b = 0.6
    [[3.09, 3.81, 4.97], [3.09, 3.28, 3.48], [1.03, 1.14, 1.29]],    // Kalker 1990, Table E.3, a/b = 0.7
    [[3.19, 3.91, 5.05], [3.19, 3.41, 3.65], [1.13, 1.25, 1.40]],    // Kalker 1990, Table E.3, a/b = 0.8 (1.25, not 1.15: see the data README)
    [[3.29, 4.01, 5.12], [3.29, 3.54, 3.82], [1.23, 1.36, 1.51]],    // Kalker 1990, Table E.3, a/b = 0.9
    [[3.40, 4.12, 5.20], [3.40, 3.67, 3.98], [1.33, 1.47, 1.63]],    // Kalker 1990, Table E.3, a/b = 1.0
];

/// Kalker's Table E.3, case a > b, rows g = b/a = 0.1 … 1.0:
/// `[[C11 ν=0, .25, .5], [C22 …], [C23 …]]`.
#[rustfmt::skip]
pub const KALKER_A_GT_B: [KalkerRow; 10] = [
    [[10.7, 11.7, 12.9], [10.7, 12.8, 16.0], [12.2, 14.6, 18.0]],    // Kalker 1990, Table E.3, b/a = 0.1
    [[6.96, 7.78, 8.82], [6.96, 8.14, 9.79], [5.72, 6.63, 7.89]],    // Kalker 1990, Table E.3, b/a = 0.2
    [[5.57, 6.34, 7.34], [5.57, 6.40, 7.51], [3.79, 4.32, 5.01]],    // Kalker 1990, Table E.3, b/a = 0.3
    [[4.84, 5.57, 6.57], [4.84, 5.48, 6.31], [2.88, 3.24, 3.70]],    // Kalker 1990, Table E.3, b/a = 0.4
    [[4.37, 5.10, 6.11], [4.37, 4.90, 5.56], [2.35, 2.62, 2.96]],    // Kalker 1990, Table E.3, b/a = 0.5
    [[4.06, 4.78, 5.80], [4.06, 4.50, 5.04], [2.01, 2.23, 2.50]],    // Kalker 1990, Table E.3, b/a = 0.6
    [[3.82, 4.54, 5.58], [3.82, 4.21, 4.67], [1.76, 1.95, 2.18]],    // Kalker 1990, Table E.3, b/a = 0.7
    [[3.65, 4.36, 5.42], [3.65, 3.99, 4.39], [1.58, 1.75, 1.94]],    // Kalker 1990, Table E.3, b/a = 0.8
    [[3.51, 4.22, 5.30], [3.51, 3.81, 4.16], [1.44, 1.59, 1.77]],    // Kalker 1990, Table E.3, b/a = 0.9
    [[3.40, 4.12, 5.20], [3.40, 3.67, 3.98], [1.33, 1.47, 1.63]],    // Kalker 1990, Table E.3, b/a = 1.0
];

/// Kalker's asymptotes for a thin ellipse across the rolling direction,
/// g = a/b → 0 (Kalker 1990, Table E.3, asymptote row, as given in CONTACT's
/// `linrol`):
///
/// ```text
/// C11 = π² / (4 (1 − ν))
/// C22 = π² / 4
/// C23 = π √g / (3 (1 − ν)) · (1 + ν (ln(16/g) − 5))
/// ```
///
/// Returns `[C11, C22, C23]`.
pub fn kalker_asymptote_small_a_over_b(g: f64, nu: f64) -> [f64; 3] {
    use std::f64::consts::PI;
    let c11 = PI * PI / 4.0 / (1.0 - nu); // Kalker 1990, Table E.3, g = a/b → 0
    let c22 = PI * PI / 4.0; // Kalker 1990, Table E.3, g = a/b → 0
    let c23 = PI * g.sqrt() / 3.0 / (1.0 - nu) * (1.0 + nu * ((16.0 / g).ln() - 5.0)); // Kalker 1990, Table E.3, g = a/b → 0
    [c11, c22, c23]
}

/// Kalker's asymptotes for a thin ellipse along the rolling direction,
/// g = b/a → 0, with Λ = ln(16/g²) (Kalker 1990, Table E.3, asymptote row,
/// as given in CONTACT's `linrol`):
///
/// ```text
/// C11 = 2π / ((Λ − 2ν) g) · (1 + (3 − ln 4) / (Λ − 2ν))
/// C22 = 2π / g · (1 + (1 − ν)(3 − ln 4) / ((1 − ν)Λ + 2ν)) / ((1 − ν)Λ + 2ν)
/// C23 = 2π / (3 g^{3/2} ((1 − ν)Λ − 2 + 4ν))
/// ```
///
/// Returns `[C11, C22, C23]`.
pub fn kalker_asymptote_small_b_over_a(g: f64, nu: f64) -> [f64; 3] {
    use std::f64::consts::PI;
    let lam = (16.0 / (g * g)).ln();
    let ln4 = 4.0_f64.ln();
    let c11 = 2.0 * PI / ((lam - 2.0 * nu) * g) * (1.0 + (3.0 - ln4) / (lam - 2.0 * nu)); // Kalker 1990, Table E.3, g = b/a → 0
    let d = (1.0 - nu) * lam + 2.0 * nu;
    let c22 = 2.0 * PI / g * (1.0 + (1.0 - nu) * (3.0 - ln4) / d) / d; // Kalker 1990, Table E.3, g = b/a → 0
    let c23 = 2.0 * PI / (3.0 * g.powf(1.5) * ((1.0 - nu) * lam - 2.0 + 4.0 * nu)); // Kalker 1990, Table E.3, g = b/a → 0
    [c11, c22, c23]
}

// ---------------------------------------------------------------------------
// Moas 1987, §4.5, Example #2 (non-Hertzian normal contact), for the exact
// theory (`exact::gap::moas_example2`). The thesis' lateral coordinate z is
// our y (same sign). Lengths in m (1 in = 0.0254 m), force in N
// (`wheelrail_core::units::LBF`).
// ---------------------------------------------------------------------------

/// R1 \[m\]: body 1's radius in the rolling direction, 16.5 in (Moas 1987, §4.5).
pub const MOAS_EX2_R1: f64 = 16.5 * 0.0254; // Moas 1987, §4.5: R1 = 16.5 in
/// R'1 \[m\] for y < 0 (thesis z < 0): ∞, flat (Moas 1987, §4.5).
pub const MOAS_EX2_R1P_NEGATIVE_Y: f64 = f64::INFINITY; // Moas 1987, §4.5: R'1 = ∞, z < 0
/// R'1 \[m\] for y > 0 (thesis z > 0): 14 in (Moas 1987, §4.5).
pub const MOAS_EX2_R1P_POSITIVE_Y: f64 = 14.0 * 0.0254; // Moas 1987, §4.5: R'1 = 14.0 in, z > 0
/// R'2 \[m\]: body 2 (cylinder, R2 = ∞) lateral radius, 10 in (Moas 1987, §4.5).
pub const MOAS_EX2_R2P: f64 = 10.0 * 0.0254; // Moas 1987, §4.5: R'2 = 10.0 in
/// P \[N\]: the normal load, 3500 lbf (Moas 1987, §4.5).
pub const MOAS_EX2_LOAD: f64 = 3500.0 * wheelrail_core::units::LBF; // Moas 1987, §4.5: P = 3500 lbf

// ---------------------------------------------------------------------------
// Moas 1987, §4.4, Example #1 (crossed cylinders R1 = 16.5 in, R'2 = 10 in,
// P = 3500 lbf, E = 30e6 psi, ν = 0.3): the exact Hertz solution, evaluated
// independently by mpmath quadrature of the defining Hertz integrals
// (`data/reference/hertz_mpmath.py`, output `data/reference/hertz_mpmath.out`).
// ---------------------------------------------------------------------------

/// a \[m\]: the semi-axis along the rolling direction of Example #1.
pub const MOAS_EX1_MPMATH_A: f64 = 3.796_207_708_105_88e-3; // data/reference/hertz_mpmath.out: a = 0.0037962077081058805 m
/// b \[m\]: the lateral semi-axis of Example #1.
pub const MOAS_EX1_MPMATH_B: f64 = 2.719_739_235_093_21e-3; // data/reference/hertz_mpmath.out: b = 0.0027197392350932104 m
/// p0 \[Pa\]: the maximum Hertz pressure of Example #1.
pub const MOAS_EX1_MPMATH_P0: f64 = 719_976_984.754_866_6; // data/reference/hertz_mpmath.out: p0 = 719976984.75486658 Pa
/// δ \[m\]: the approach of Example #1.
pub const MOAS_EX1_MPMATH_APPROACH: f64 = 3.175_401_151_214_08e-5; // data/reference/hertz_mpmath.out: approach = 3.1754011512140794e-5 m
