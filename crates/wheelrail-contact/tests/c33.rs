//! C33, the spin–spin coefficient, computed by our exact half-space solver
//! (`kalker::c33`, data/reference/c33-exact.md), and its use in the
//! `linear` and `heuristic` models.
//!
//! Sources of the expected values: the markdown copy of the computed table
//! (parsed here, so it and `kalker::c33` are checked against each other);
//! Kalker's reciprocity of the lateral–spin coupling (the same C23 couples
//! η → Mz and φ → Fy, Kalker 1990 §1.6); positivity of the dissipation
//! (C33 > 0); continuity at the a = b seam; a recomputation of table
//! entries by the exact solver on coarse grids (a consistency check of the
//! stored numbers, not an independent source); and Kalker's Table E.3
//! values of C23 (for the heuristic's saturation by hand).

use wheelrail_contact::creep::{ContactPatch, CreepInput, CreepModel, Creepage, EllipticPatch, Heuristic, Linear};
use wheelrail_contact::exact::model::Exact;
use wheelrail_contact::kalker::c33::{C33_EXACT_A_GT_B, C33_EXACT_A_GT_B_ERR, C33_EXACT_A_LE_B, C33_EXACT_A_LE_B_ERR};
use wheelrail_contact::kalker::{CreepMatrix, KalkerCoefficients};
use wheelrail_contact::literature::{KALKER_G, KALKER_NU};

const G: f64 = 80e9;

/// One markdown row: g, C33 at ν = 0, 0.25, 0.5 and the three error estimates.
type Row = (f64, [f64; 6]);

/// The two halves of the C33 table in data/reference/c33-exact.md.
fn markdown_table() -> (Vec<Row>, Vec<Row>) {
    let text = include_str!("../../../data/reference/c33-exact.md");
    let mut halves = (Vec::new(), Vec::new());
    let mut second = false;
    for line in text.lines() {
        if line.contains("Case a > b") {
            second = true;
        }
        let cells: Vec<_> = line.split('|').map(str::trim).filter(|c| !c.is_empty()).collect();
        if cells.len() != 7 {
            continue;
        }
        let Ok(g) = cells[0].parse::<f64>() else { continue };
        let mut v = [0.0; 6];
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

/// c33_table_matches_its_markdown_copy — every knot reproduced exactly.
///
/// Source: data/reference/c33-exact.md (the regenerated table with its
/// provenance); the interpolation returns the knots unchanged.
#[test]
fn c33_table_matches_its_markdown_copy() {
    let (le, gt) = markdown_table();
    for (half, rows, table, err) in [
        (0, &le, &C33_EXACT_A_LE_B, &C33_EXACT_A_LE_B_ERR),
        (1, &gt, &C33_EXACT_A_GT_B, &C33_EXACT_A_GT_B_ERR),
    ] {
        for (i, &(g, v)) in rows.iter().enumerate() {
            assert_eq!(g, KALKER_G[i]);
            for (j, nu) in KALKER_NU.into_iter().enumerate() {
                assert_eq!(table[i][j], v[j], "C33 half {half} g {g} ν {nu}");
                assert_eq!(err[i][j], v[3 + j], "err half {half} g {g} ν {nu}");
                let (a, b) = if half == 0 { (g, 1.0) } else { (1.0, g) };
                let k = KalkerCoefficients::from_semi_axes(a, b, nu).unwrap();
                assert_eq!(k.c33, Some(v[j]), "interpolant at half {half} g {g} ν {nu}");
            }
        }
    }
}

/// c33_is_positive_and_continuous_at_the_seam.
///
/// Source: positivity of the frictional dissipation in full stick
/// (−Mz φ > 0 for pure spin); the two halves of the table are one function
/// of ln(a/b), so C33 is continuous at a = b to the table's precision
/// (0.005 at C33 ≈ 1.2).
#[test]
fn c33_is_positive_and_continuous_at_the_seam() {
    for i in 0..=200 {
        // g from 0.1 to 1 on both halves
        let g = 0.1 + 0.9 * i as f64 / 200.0;
        for nu in [0.0, 0.1, 0.25, 0.28, 0.4, 0.5] {
            for (a, b) in [(g, 1.0), (1.0, g)] {
                let k = KalkerCoefficients::from_semi_axes(a, b, nu).unwrap();
                let c33 = k.c33.expect("inside the table");
                assert!(c33 > 0.0 && c33.is_finite(), "C33 = {c33} at a = {a}, b = {b}");
            }
        }
    }
    for nu in [0.0, 0.25, 0.28, 0.5] {
        let below = KalkerCoefficients::from_semi_axes(1.0 - 1e-9, 1.0, nu)
            .unwrap()
            .c33
            .unwrap();
        let above = KalkerCoefficients::from_semi_axes(1.0, 1.0 - 1e-9, nu)
            .unwrap()
            .c33
            .unwrap();
        let at = KalkerCoefficients::from_semi_axes(1.0, 1.0, nu).unwrap().c33.unwrap();
        assert!(
            (below - at).abs() < 5e-3 && (above - at).abs() < 5e-3,
            "ν {nu}: {below} {at} {above}"
        );
        // slopes on both sides of the seam (C¹ interpolant): finite differences agree
        let h: f64 = 1e-3;
        let left = (at - KalkerCoefficients::from_ratio((-h).exp(), nu).unwrap().c33.unwrap()) / h;
        let right = (KalkerCoefficients::from_ratio(h.exp(), nu).unwrap().c33.unwrap() - at) / h;
        assert!(
            (left - right).abs() < 0.02 * left.abs().max(right.abs()),
            "ν {nu}: {left} {right}"
        );
    }
}

/// c33_is_none_beyond_the_table — no asymptote of C33 is held.
///
/// Source: the documented refusal (kalker::coefficients module docs);
/// C11..C23 are still given there by Kalker's asymptotes.
#[test]
fn c33_is_none_beyond_the_table() {
    for (a, b) in [(0.05, 1.0), (1.0, 0.05), (0.0999, 1.0)] {
        let k = KalkerCoefficients::from_semi_axes(a, b, 0.28).unwrap();
        assert_eq!(k.c33, None);
        assert!(k.c11 > 0.0 && k.c22 > 0.0 && k.c23 > 0.0);
        let m = CreepMatrix::new(a * 1e-3, b * 1e-3, G, 0.28).unwrap();
        assert_eq!(m.f22, None);
    }
    let m = CreepMatrix::new(0.1e-3, 1e-3, G, 0.28).unwrap();
    assert!(m.f22.is_some());
}

/// The exact solver in full stick (μ = 10³, checked): (Fx, Fy, Mz) for
/// creepages (ξ, η, φ·c) on an nx × ny grid, the ellipse scaled to c = 5 mm.
fn exact_stick(a: f64, b: f64, nu: f64, n: (usize, usize), cr: [f64; 3]) -> ([f64; 3], f64) {
    let c0 = (a * b).sqrt();
    let (a, b) = (a / c0 * 5e-3, b / c0 * 5e-3);
    let c = (a * b).sqrt();
    let model = Exact::new(n.0, n.1).unwrap();
    let patch = ContactPatch::Ellipse(EllipticPatch::new(a, b, 1e4, G, nu).unwrap());
    let s = model
        .solve_patch(&patch, 1e3, Creepage::new(cr[0], cr[1], cr[2] / c))
        .unwrap();
    assert_eq!(s.tangential.n_slip(), 0, "full stick expected");
    let t = s.tangential;
    ([t.fx, t.fy, t.mz], c)
}

/// coarse_recomputation_agrees_with_the_stored_table — consistency check.
///
/// Source: the exact solver again (the stored table's own method, so this
/// checks the stored numbers and the regeneration, not the method), on
/// coarser grids 32² and 64² (nx doubled for b/a = 0.5 is not needed:
/// a ≤ 2b), extrapolated C∞ = 2C(64) − C(32). Tolerance: the stored error
/// estimate + the 3-digit rounding (half a unit in the last place) + a
/// bound on the coarse extrapolation's remainder, a quarter of its
/// first-order correction |C(64) − C(32)| (the second-order term at
/// refinement ratio 2).
#[test]
fn coarse_recomputation_agrees_with_the_stored_table() {
    // (half, row, ν index)
    for (half, row, inu) in [(0usize, 9usize, 1usize), (0, 4, 0), (1, 4, 2)] {
        let g = KALKER_G[row];
        let (a, b) = if half == 0 { (g, 1.0) } else { (1.0, g) };
        let nu = KALKER_NU[inu];
        let c33 = |n: usize| {
            let (f, c) = exact_stick(a, b, nu, (n, n), [0.0, 0.0, 1e-9]);
            -f[2] / (c.powi(3) * G * 1e-9)
        };
        let (c32, c64) = (c33(32), c33(64));
        let lim = 2.0 * c64 - c32;
        let (stored, err) = if half == 0 {
            (C33_EXACT_A_LE_B[row][inu], C33_EXACT_A_LE_B_ERR[row][inu])
        } else {
            (C33_EXACT_A_GT_B[row][inu], C33_EXACT_A_GT_B_ERR[row][inu])
        };
        let rounding = if stored >= 1.0 { 0.005 } else { 0.0005 };
        let tol = err + rounding + 0.25 * (c64 - c32).abs();
        println!("half {half} g {g} ν {nu}: C(32) {c32:.4}, C(64) {c64:.4}, C∞ {lim:.4}, stored {stored} ± {tol:.4}");
        assert!((lim - stored).abs() <= tol, "{lim} vs {stored} ± {tol}");
        // first-order convergence from above
        assert!(c32 > c64 && c64 > stored);
    }
}

/// reciprocity_of_the_lateral_spin_coupling.
///
/// Source: Kalker's reciprocity (Kalker 1990 §1.6): in the linear theory
/// the coefficient of Mz per η equals that of Fy per φ (both c³GC23), so
/// the exact solver's two couplings must agree on any grid; and both agree
/// with Table E.3's C23 = 1.47 (a/b = 1, ν = 0.25) within the 64² grid's
/// first-order error (≤ 1.5 %, exact::model module docs).
#[test]
fn reciprocity_of_the_lateral_spin_coupling() {
    let s = 1e-9;
    for (a, b, nu) in [(1.0, 1.0, 0.25), (1.5, 1.0, 0.28), (0.4, 1.0, 0.0)] {
        let (fy, c) = exact_stick(a, b, nu, (48, 48), [0.0, s, 0.0]);
        let (fp, _) = exact_stick(a, b, nu, (48, 48), [0.0, 0.0, s]);
        let from_mz = fy[2] / (c.powi(3) * G * s);
        let from_fy = -fp[1] / (c * c * G * s);
        assert!((from_mz / from_fy - 1.0).abs() < 1e-6, "{from_mz} vs {from_fy}");
        if a == b {
            assert!((from_fy / 1.47 - 1.0).abs() < 0.015, "C23 = {from_fy}");
        }
    }
}

/// linear_spin_moment_equals_the_exact_solver — a second method.
///
/// Source: the exact solver's Mz at small spin (full stick) on 64² and
/// 128² grids, extrapolated 2Mz(128) − Mz(64), for an ellipse between the
/// knots (a/b = 1.5, ν = 0.28: the interpolation in s and ν is tested too);
/// the linear model's Mz = −c⁴GC33φ must agree within 2 %.
#[test]
fn linear_spin_moment_equals_the_exact_solver() {
    let (a, b, nu): (f64, f64, f64) = (6e-3, 4e-3, 0.28);
    let c = (a * b).sqrt();
    let phi = 1e-9 / 5e-3; // at the exact solve's scale c = 5 mm: φ c = 1e-9
    let mz_exact = |n| {
        let (f, c5) = exact_stick(a, b, nu, (n, n), [0.0, 0.0, 1e-9]);
        // scale back: Mz ∝ c⁴ φ = c³ (φ c)
        f[2] * (c / c5).powi(3)
    };
    let exact = 2.0 * mz_exact(128) - mz_exact(64);
    let patch = EllipticPatch::new(a, b, 1e4, G, nu).unwrap();
    let lin = Linear
        .forces(&CreepInput::ellipse(patch, 0.3, Creepage::new(0.0, 0.0, 1e-9 / c)))
        .unwrap();
    let mz = lin.mz.expect("C33 is tabulated at a/b = 1.5");
    println!("Mz linear {mz:.6e}, exact {exact:.6e}, φ {phi:e}");
    assert!(mz < 0.0);
    assert!((mz / exact - 1.0).abs() < 0.02, "{mz} vs {exact}");
}

/// linear_and_heuristic_spin_moment_by_hand_on_a_circle.
///
/// Source: Mz = c³GC23η − c⁴GC33φ (docs/conventions.md) with C23 = 1.47
/// (Kalker 1990 Table E.3, a/b = 1, ν = 0.25) and C33 = 1.18 (our computed
/// table, data/reference/c33-exact.md, a/b = 1, ν = 0.25); the heuristic
/// scales it by ε(β) with β = |F_lin|/(μN) from the forces alone, evaluated
/// here by hand. Mirror: η, φ → −η, −φ flips Fy and Mz.
#[test]
fn linear_and_heuristic_spin_moment_by_hand_on_a_circle() {
    let (r, n, mu) = (5e-3, 1e5, 0.4);
    let p = EllipticPatch::new(r, r, n, G, 0.25).unwrap();
    for (eta, phi) in [(0.0, 0.5), (2e-4, -0.3), (-1e-4, 0.2)] {
        let mz = r.powi(3) * G * 1.47 * eta - r.powi(4) * G * 1.18 * phi;
        let fy = -r * r * G * 3.67 * eta - r.powi(3) * G * 1.47 * phi;
        let l = Linear
            .forces(&CreepInput::ellipse(p, mu, Creepage::new(0.0, eta, phi)))
            .unwrap();
        assert!((l.mz.unwrap() / mz - 1.0).abs() < 1e-12, "{:?} vs {mz}", l.mz);
        let beta = fy.abs() / (mu * n);
        let eps = if beta <= 3.0 {
            1.0 - beta / 3.0 + beta * beta / 27.0
        } else {
            1.0 / beta
        };
        let h = Heuristic
            .forces(&CreepInput::ellipse(p, mu, Creepage::new(0.0, eta, phi)))
            .unwrap();
        assert!(
            (h.mz.unwrap() / (eps * mz) - 1.0).abs() < 1e-12,
            "{:?} vs {}",
            h.mz,
            eps * mz
        );
        for m in [&Linear as &dyn CreepModel, &Heuristic] {
            let f = m
                .forces(&CreepInput::ellipse(p, mu, Creepage::new(0.0, eta, phi)))
                .unwrap();
            let g = m
                .forces(&CreepInput::ellipse(p, mu, Creepage::new(0.0, -eta, -phi)))
                .unwrap();
            assert_eq!(g.mz, f.mz.map(|v| -v), "{}", m.name());
        }
    }
}
