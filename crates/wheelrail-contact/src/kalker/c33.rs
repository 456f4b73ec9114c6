//! C33, the spin–spin coefficient of Kalker's linear theory, **computed by
//! this crate's exact half-space solver** — not Kalker's published table.
//!
//! ```text
//! Mz = −c⁴ G C33 φ        (small-spin limit, full stick; c = √(ab))
//! ```
//!
//! No readable source of Kalker's C33 column (Kalker 1990, Table E.3) was
//! found (data/reference/kalker-coefficients.md), so the numbers below are
//! ours: steady rolling by boundary elements ([`crate::exact`]) with pure
//! spin φ = 10⁻⁹/c and μ = 10³, every element in stick (checked), on the
//! rows of Table E.3 (g = a/b and g = b/a = 0.1 … 1.0) and its columns
//! ν = 0, 0.25, 0.5.
//!
//! * Grids: potential contact area = the ellipse's bounding box × 1.1;
//!   nx × ny = (64, 128, 256) × (64, 128, 256), and for long ellipses
//!   (a > 2b) nx = m·ny, ny = 32, 64, 128 with m = ⌈(a/b)/2⌉ (elements at
//!   most twice as long as wide).
//! * Extrapolation: the solver converges at first order in the element
//!   size h, so C∞ = 2 C(h/2) − C(h) from the two finest grids (Richardson).
//! * Error estimate (the `*_ERR` tables): the difference between that
//!   extrapolation and the one from the two coarser grids.
//!   Largest: 0.020 absolute (a/b = 0.1, ν = 0.5), 2.7 % relative
//!   (b/a = 0.4, ν = 0.5); most entries ≤ 0.3 %.
//! * Validation of the procedure: the same computation of C11, C22, C23
//!   reproduces Kalker's Table E.3 (independent of our solver) to within
//!   1.01 % on 8 entries (24 coefficients; worst C22 at b/a = 0.1, mostly
//!   ≤ 0.35 %), data/reference/c33-exact.md.
//!
//! Regenerate with `cargo run --release -p wheelrail-contact --example
//! c33_table`; the same numbers, the raw values per grid and the timing are
//! in data/reference/c33-exact.md. Stored to 3 significant digits, as
//! Table E.3.

/// C33 for a ≤ b, rows g = a/b = 0.1 … 1.0, columns ν = 0, 0.25, 0.5
/// (module docs: computed, not published).
#[rustfmt::skip]
pub const C33_EXACT_A_LE_B: [[f64; 3]; 10] = [
    [6.45, 8.32, 11.7], // a/b = 0.1
    [3.47, 4.29, 5.69], // a/b = 0.2
    [2.50, 2.97, 3.74], // a/b = 0.3
    [2.03, 2.32, 2.78], // a/b = 0.4
    [1.75, 1.94, 2.23], // a/b = 0.5
    [1.56, 1.68, 1.86], // a/b = 0.6
    [1.43, 1.50, 1.61], // a/b = 0.7
    [1.34, 1.37, 1.42], // a/b = 0.8
    [1.26, 1.27, 1.27], // a/b = 0.9
    [1.21, 1.18, 1.16], // a/b = 1.0
];

/// C33 for a > b, rows g = b/a = 0.1 … 1.0, columns ν = 0, 0.25, 0.5
/// (module docs: computed, not published).
#[rustfmt::skip]
pub const C33_EXACT_A_GT_B: [[f64; 3]; 10] = [
    [0.800, 0.529, 0.229], // b/a = 0.1
    [0.833, 0.603, 0.340], // b/a = 0.2
    [0.872, 0.676, 0.446], // b/a = 0.3
    [0.915, 0.748, 0.547], // b/a = 0.4
    [0.959, 0.819, 0.648], // b/a = 0.5
    [1.01, 0.891, 0.749], // b/a = 0.6
    [1.05, 0.963, 0.850], // b/a = 0.7
    [1.10, 1.04, 0.952], // b/a = 0.8
    [1.15, 1.11, 1.05], // b/a = 0.9
    [1.21, 1.18, 1.16], // b/a = 1.0
];

/// Estimated absolute error of [`C33_EXACT_A_LE_B`] (module docs).
#[rustfmt::skip]
pub const C33_EXACT_A_LE_B_ERR: [[f64; 3]; 10] = [
    [0.013, 0.016, 0.02], // a/b = 0.1
    [0.0066, 0.0084, 0.012], // a/b = 0.2
    [0.0064, 0.0076, 0.0096], // a/b = 0.3
    [0.0058, 0.0062, 0.0068], // a/b = 0.4
    [0.0055, 0.0062, 0.0072], // a/b = 0.5
    [0.0013, 0.00087, 0.00012], // a/b = 0.6
    [0.0014, 0.0012, 0.00084], // a/b = 0.7
    [0.0015, 0.0014, 0.0013], // a/b = 0.8
    [0.0015, 0.0017, 0.0018], // a/b = 0.9
    [0.0016, 0.0017, 0.0019], // a/b = 1.0
];

/// Estimated absolute error of [`C33_EXACT_A_GT_B`] (module docs).
#[rustfmt::skip]
pub const C33_EXACT_A_GT_B_ERR: [[f64; 3]; 10] = [
    [0.0057, 0.0034, 0.00086], // b/a = 0.1
    [0.0011, 0.003, 0.0053], // b/a = 0.2
    [0.0087, 0.0088, 0.009], // b/a = 0.3
    [0.016, 0.016, 0.015], // b/a = 0.4
    [0.0023, 0.0015, 0.00047], // b/a = 0.5
    [0.0019, 0.002, 0.0022], // b/a = 0.6
    [0.0016, 0.0018, 0.0021], // b/a = 0.7
    [0.0016, 0.0018, 0.0021], // b/a = 0.8
    [0.0016, 0.0018, 0.002], // b/a = 0.9
    [0.0016, 0.0017, 0.0019], // b/a = 1.0
];
