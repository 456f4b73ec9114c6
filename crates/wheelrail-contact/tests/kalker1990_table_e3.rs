//! Kalker's linear creep coefficients against his Table E.3.
//!
//! Source: J.J. Kalker, *Three-Dimensional Elastic Bodies in Rolling
//! Contact*, Kluwer 1990, Appendix E, Table E.3, as held in
//! data/reference/kalker-coefficients.md (parsed here, so the markdown copy
//! and `literature.rs` are checked against each other), and the asymptotes
//! for g → 0 of the same table.
//! Goal: table points reproduced exactly; smooth, monotone interpolation;
//! continuity across the a = b seam and at the table's ends.

use approx::assert_relative_eq;
use wheelrail_contact::kalker::{CreepMatrix, KalkerCoefficients};
use wheelrail_contact::literature::{kalker_asymptote_small_a_over_b, kalker_asymptote_small_b_over_a};
use wheelrail_contact::KalkerError;

/// One markdown row: g and its nine entries.
type Row = (f64, [f64; 9]);

/// Rows of the two halves of the markdown table.
fn markdown_table() -> (Vec<Row>, Vec<Row>) {
    let text = include_str!("../../../data/reference/kalker-coefficients.md");
    let mut halves = (Vec::new(), Vec::new());
    let mut second = false;
    for line in text.lines() {
        if line.contains("Case a > b") {
            second = true;
        }
        let cells: Vec<_> = line
            .split('|')
            .map(|c| c.trim().trim_matches('*'))
            .filter(|c| !c.is_empty())
            .collect();
        if cells.len() != 10 {
            continue;
        }
        let Ok(g) = cells[0].parse::<f64>() else { continue };
        let mut v = [0.0; 9];
        for (i, c) in cells[1..].iter().enumerate() {
            v[i] = c.parse().unwrap();
        }
        if second {
            halves.1.push((g, v));
        } else {
            halves.0.push((g, v));
        }
    }
    assert_eq!((halves.0.len(), halves.1.len()), (10, 10));
    halves
}

#[test]
fn every_table_entry_is_reproduced_exactly() {
    // Kalker 1990, Table E.3 (data/reference/kalker-coefficients.md): 2 × 10 rows × 9 entries.
    let (le, gt) = markdown_table();
    for (half, rows) in [(0, &le), (1, &gt)] {
        for &(g, v) in rows.iter() {
            for (j, nu) in [0.0, 0.25, 0.5].into_iter().enumerate() {
                let (a, b) = if half == 0 { (g, 1.0) } else { (1.0, g) };
                let k = KalkerCoefficients::from_semi_axes(a, b, nu).unwrap();
                assert_eq!(k.c11, v[j], "C11 half {half} g {g} nu {nu}");
                assert_eq!(k.c22, v[3 + j], "C22 half {half} g {g} nu {nu}");
                assert_eq!(k.c23, v[6 + j], "C23 half {half} g {g} nu {nu}");
                // C33 is not in Table E.3: it comes from our computed table (tests/c33.rs)
                assert!(k.c33.is_some_and(|c| c > 0.0));
            }
        }
    }
}

#[test]
fn ratio_entry_point_agrees_with_semi_axes() {
    // from_ratio(1/h) for a > b differs from from_semi_axes(1, h) only by the rounding of 1/h.
    for &h in &[0.1, 0.25, 0.3, 0.77] {
        let k1 = KalkerCoefficients::from_ratio(1.0 / h, 0.28).unwrap();
        let k2 = KalkerCoefficients::from_semi_axes(1.0, h, 0.28).unwrap();
        assert_relative_eq!(k1.c11, k2.c11, max_relative = 1e-14);
        assert_relative_eq!(k1.c23, k2.c23, max_relative = 1e-14);
    }
}

#[test]
fn nu_zero_gives_c11_equal_c22() {
    // Kalker 1990, Table E.3: at ν = 0, C11 = C22 (in every row, so everywhere between).
    let mut s = -4.0;
    while s <= 4.0 {
        let k = KalkerCoefficients::from_ratio(f64::exp(s), 0.0).unwrap();
        assert_relative_eq!(k.c11, k.c22, max_relative = 1e-15);
        s += 0.01;
    }
}

/// Scan s = ln(a/b) on [−4, 4] at fixed ν and return (s, [C11, C22, C23]).
fn scan(nu: f64) -> Vec<(f64, [f64; 3])> {
    (0..=8000)
        .map(|i| {
            let s = -4.0 + 1e-3 * i as f64;
            let k = KalkerCoefficients::from_ratio(s.exp(), nu).unwrap();
            (s, [k.c11, k.c22, k.c23])
        })
        .collect()
}

#[test]
fn continuous_everywhere_including_the_seam_and_the_table_ends() {
    // No jumps: between neighbouring scan points (Δs = 1e-3) no coefficient
    // changes by more than 1 % (the steepest part, C23 at b/a = 0.02, has d ln C / ds ≈ 1.6).
    for &nu in &[0.0, 0.1, 0.25, 0.28, 0.4, 0.5] {
        let v = scan(nu);
        for w in v.windows(2) {
            for j in 0..3 {
                let rel = (w[1].1[j] / w[0].1[j] - 1.0).abs();
                assert!(rel < 0.01, "nu {nu} coef {j} jumps by {rel} at s = {}", w[0].0);
            }
        }
    }
    // the seam a = b from both sides
    for &nu in &[0.0, 0.17, 0.25, 0.33, 0.5] {
        let lo = KalkerCoefficients::from_ratio(1.0 - 1e-12, nu).unwrap();
        let hi = KalkerCoefficients::from_ratio(1.0 + 1e-12, nu).unwrap();
        let at = KalkerCoefficients::from_ratio(1.0, nu).unwrap();
        for (x, y, z) in [
            (lo.c11, hi.c11, at.c11),
            (lo.c22, hi.c22, at.c22),
            (lo.c23, hi.c23, at.c23),
        ] {
            assert_relative_eq!(x, z, max_relative = 1e-10);
            assert_relative_eq!(y, z, max_relative = 1e-10);
        }
    }
}

#[test]
fn c1_across_the_seam() {
    // The seam g = 1 is an interior knot of one C¹ interpolant in s = ln(a/b):
    // one-sided difference quotients agree.
    let h = 1e-6;
    for &nu in &[0.0, 0.25, 0.4] {
        let f = |s: f64| {
            let k = KalkerCoefficients::from_ratio(s.exp(), nu).unwrap();
            [k.c11, k.c22, k.c23]
        };
        let (m, l, r) = (f(0.0), f(-h), f(h));
        for j in 0..3 {
            let left = (m[j] - l[j]) / h;
            let right = (r[j] - m[j]) / h;
            assert!(
                (left - right).abs() < 1e-4 * (1.0 + left.abs()),
                "nu {nu} coef {j}: {left} vs {right}"
            );
        }
    }
}

#[test]
fn monotone_where_the_table_is() {
    // Kalker 1990, Table E.3: C22 and C23 rise with a/b on both halves for every ν,
    // C11 rises at ν = 0 and 0.25 (at ν = 0.5 it dips near a/b = 0.3).
    for &nu in &[0.0, 0.25, 0.5] {
        let v = scan(nu);
        let coefs: &[usize] = if nu == 0.5 { &[1, 2] } else { &[0, 1, 2] };
        for w in v.windows(2) {
            for &j in coefs {
                assert!(w[1].1[j] >= w[0].1[j], "nu {nu} coef {j} falls at s = {}", w[0].0);
            }
        }
    }
}

#[test]
fn beyond_the_table_tends_to_kalkers_asymptotes() {
    // Kalker 1990, Table E.3, asymptotes for g → 0 (literature.rs): the blend
    // factor 1 + (r − 1) g/0.1 tends to 1, so C / C_asym → 1 linearly in g.
    for &nu in &[0.0, 0.25, 0.5] {
        for &g in &[1e-3, 1e-4, 1e-6] {
            let k = KalkerCoefficients::from_ratio(g, nu).unwrap();
            let s = kalker_asymptote_small_a_over_b(g, nu);
            for (c, a) in [(k.c11, s[0]), (k.c22, s[1]), (k.c23, s[2])] {
                assert_relative_eq!(c, a, max_relative = 0.6 * g / 0.1 + 1e-15);
            }
            let k = KalkerCoefficients::from_ratio(1.0 / g, nu).unwrap();
            let s = kalker_asymptote_small_b_over_a(g, nu);
            for (c, a) in [(k.c11, s[0]), (k.c22, s[1]), (k.c23, s[2])] {
                assert_relative_eq!(c, a, max_relative = 0.6 * g / 0.1 + 1e-12);
            }
        }
    }
    // the leading terms: C11 → π²/(4(1−ν)), C22 → π²/4 as a/b → 0
    let k = KalkerCoefficients::from_ratio(1e-9, 0.3).unwrap();
    assert_relative_eq!(k.c11, std::f64::consts::PI.powi(2) / (4.0 * 0.7), max_relative = 1e-7);
    assert_relative_eq!(k.c22, std::f64::consts::PI.powi(2) / 4.0, max_relative = 1e-7);
}

#[test]
fn asymptotes_are_close_to_the_table_at_its_end() {
    // Sanity of the transcribed asymptotes: at g = 0.1 they are within 6 % of Table E.3.
    let (le, gt) = markdown_table();
    let (row_le, row_gt) = (le[0].1, gt[0].1);
    for (j, nu) in [0.0, 0.25, 0.5].into_iter().enumerate() {
        let s = kalker_asymptote_small_a_over_b(0.1, nu);
        let t = kalker_asymptote_small_b_over_a(0.1, nu);
        for i in 0..3 {
            assert_relative_eq!(s[i], row_le[3 * i + j], max_relative = 0.06);
            assert_relative_eq!(t[i], row_gt[3 * i + j], max_relative = 0.06);
        }
    }
}

#[test]
fn creep_matrix_scaling_and_signs() {
    // Moas 1987, eq 2.12 with positive magnitudes: f11 = c²G C22, f12 = c³G C23, f33 = c²G C11.
    let (a, b, g, nu) = (6e-3, 4e-3, 8e10, 0.28);
    let k = KalkerCoefficients::from_semi_axes(a, b, nu).unwrap();
    let m = CreepMatrix::new(a, b, g, nu).unwrap();
    let c2 = a * b;
    assert_relative_eq!(m.f11, c2 * g * k.c22, max_relative = 1e-15);
    assert_relative_eq!(m.f12, c2 * c2.sqrt() * g * k.c23, max_relative = 1e-15);
    assert_relative_eq!(m.f33, c2 * g * k.c11, max_relative = 1e-15);
    // f22 = c⁴G C33 (C33 from our computed table, data/reference/c33-exact.md)
    let f22 = c2 * c2 * g * k.c33.unwrap();
    assert_relative_eq!(m.f22.unwrap(), f22, max_relative = 1e-15);
    let f = m.forces(1e-3, 2e-3, 0.1);
    assert_relative_eq!(f.f_long, -m.f33 * 1e-3, max_relative = 1e-15);
    assert_relative_eq!(f.f_lat, -m.f11 * 2e-3 - m.f12 * 0.1, max_relative = 1e-15);
    assert_relative_eq!(f.m_spin.unwrap(), m.f12 * 2e-3 - f22 * 0.1, max_relative = 1e-14);
}

#[test]
fn invalid_input_gives_typed_errors() {
    assert_eq!(
        KalkerCoefficients::from_semi_axes(0.0, 1.0, 0.3),
        Err(KalkerError::InvalidSemiAxes { a: 0.0, b: 1.0 })
    );
    assert_eq!(
        KalkerCoefficients::from_semi_axes(1.0, 1.0, 0.6),
        Err(KalkerError::InvalidPoissonRatio { nu: 0.6 })
    );
    assert_eq!(
        CreepMatrix::new(1.0, 1.0, -1.0, 0.3),
        Err(KalkerError::InvalidShearModulus { g: -1.0 })
    );
}

/// The blend of Kalker's asymptotes meets the table at its ends: just inside
/// and just outside g = 0.1 (±1e-9, i.e. ±1e-8 relative) the coefficients
/// agree with Table E.3 at g = 0.1 to 1e-6 relative, on both halves and for
/// table and interpolated ν. (The coefficients' slope in g is O(C/g), so a
/// continuous blend moves by ~1e-8 relative over this step.)
#[test]
fn continuous_at_the_table_ends_g_0_1() {
    // Kalker 1990, Table E.3: a/b = 0.1 and b/a = 0.1 rows, ν = 0, 0.25, 0.5.
    let table_a_le_b = [[2.51, 3.31, 4.85], [2.51, 2.52, 2.53], [0.334, 0.473, 0.731]];
    let table_a_gt_b = [[10.7, 11.7, 12.9], [10.7, 12.8, 16.0], [12.2, 14.6, 18.0]];
    for (k, &nu) in [0.0, 0.25, 0.5].iter().enumerate() {
        for g in [0.1 - 1e-9, 0.1, 0.1 + 1e-9] {
            let thin_across = KalkerCoefficients::from_semi_axes(g, 1.0, nu).unwrap();
            let thin_along = KalkerCoefficients::from_semi_axes(1.0, g, nu).unwrap();
            for (c, i) in [(thin_across.c11, 0), (thin_across.c22, 1), (thin_across.c23, 2)] {
                assert_relative_eq!(c, table_a_le_b[i][k], max_relative = 1e-6);
            }
            for (c, i) in [(thin_along.c11, 0), (thin_along.c22, 1), (thin_along.c23, 2)] {
                assert_relative_eq!(c, table_a_gt_b[i][k], max_relative = 1e-6);
            }
        }
    }
    // Interpolated ν: the two sides agree with each other.
    for nu in [0.1, 0.3, 0.45] {
        for thin_across in [true, false] {
            let at = |g: f64| {
                let (a, b) = if thin_across { (g, 1.0) } else { (1.0, g) };
                KalkerCoefficients::from_semi_axes(a, b, nu).unwrap()
            };
            let (lo, hi) = (at(0.1 - 1e-9), at(0.1 + 1e-9));
            assert_relative_eq!(lo.c11, hi.c11, max_relative = 1e-6);
            assert_relative_eq!(lo.c22, hi.c22, max_relative = 1e-6);
            assert_relative_eq!(lo.c23, hi.c23, max_relative = 1e-6);
        }
    }
}
