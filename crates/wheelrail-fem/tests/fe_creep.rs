//! `fem` as a creep model (`wheelrail_fem::creep`) and the shipped table
//! of it (`data/tables/fem_hertz.wrct`), against independent references:
//! the exact half-space theory on the same grid (a second method), the
//! mirror symmetry of the creepages, Coulomb's bound, and the FE model
//! itself off the table's grid (the table's interpolation error).
//!
//! One FE model (a/b = 1 at ν = 0.28, 12 × 12 cells, about 95 k DOF and
//! 8 s) serves the file.

use std::sync::{Arc, OnceLock};
use wheelrail_contact::creep::table::format;
use wheelrail_contact::creep::{CreepInput, CreepModel, Creepage, EllipticPatch, Table};
use wheelrail_contact::exact::model::Exact;
use wheelrail_fem::creep::{table_patch, FeCreep};

const MU: f64 = 0.3;

fn model() -> &'static FeCreep {
    static M: OnceLock<FeCreep> = OnceLock::new();
    M.get_or_init(|| FeCreep::new(12))
}

/// The patch at a/b = r and the creepage of normalised (ux, uy, uf).
fn at(r: f64, u: [f64; 3]) -> (EllipticPatch, Creepage, f64, f64) {
    let p = table_patch(0.28, r).unwrap();
    let c = (p.a * p.b).sqrt();
    let k = MU * p.normal_load / (p.shear_modulus * c * c);
    (
        p,
        Creepage::new(k * u[0], k * u[1], k * u[2] / c),
        MU * p.normal_load,
        c,
    )
}

/// fem_against_exact_on_the_same_grid
///
/// Source: Kalker's exact half-space theory on the same 12 × 12 grid
/// (`Exact` with the same margin rule), a second method that differs only
/// in the bodies (half-spaces against the finite crossed blocks).
/// Goal: |ΔFx|, |ΔFy| ≤ 1 % of μN and |ΔMz| ≤ 1 % of μN c at pure
/// longitudinal, lateral and spin creepage, combined creepage, and full
/// slip; |F| ≤ μN.
#[test]
fn fem_against_exact_on_the_same_grid() {
    let exact = Exact::new(12, 12).unwrap();
    for u in [
        [0.2, 0.0, 0.0],
        [0.0, 0.2, 0.0],
        [0.0, 0.0, 0.2],
        [0.5, 0.3, 0.2],
        [1.0, 0.0, 0.0],
    ] {
        let (p, cr, mu_n, c) = at(1.0, u);
        let input = CreepInput::ellipse(p, MU, cr);
        let f = model().forces(&input).unwrap();
        let e = exact.forces(&input).unwrap();
        eprintln!(
            "υ = {u:?}: ΔFx {:+.4}, ΔFy {:+.4} μN, ΔMz {:+.4} μN c",
            (f.fx - e.fx) / mu_n,
            (f.fy - e.fy) / mu_n,
            (f.mz.unwrap() - e.mz.unwrap()) / (mu_n * c)
        );
        assert!((f.fx - e.fx).abs() <= 0.01 * mu_n, "{u:?}: Fx {} vs {}", f.fx, e.fx);
        assert!((f.fy - e.fy).abs() <= 0.01 * mu_n, "{u:?}: Fy {} vs {}", f.fy, e.fy);
        assert!((f.mz.unwrap() - e.mz.unwrap()).abs() <= 0.01 * mu_n * c, "{u:?}: Mz");
        assert!(f.fx.hypot(f.fy) <= mu_n * (1.0 + 1e-9), "Coulomb");
    }
}

/// mirror_symmetry
///
/// Source: the crossed bodies are symmetric about y = 0, so the mirror
/// (ξ, η, φ) → (ξ, −η, −φ) maps (Fx, Fy, Mz) → (Fx, −Fy, −Mz)
/// (docs/conventions.md).
/// Goal: to 1e-6 of μN (μN c for Mz).
#[test]
fn mirror_symmetry() {
    let (p, cr, mu_n, c) = at(1.0, [0.3, 0.2, 0.15]);
    let m = model();
    let f = m.forces(&CreepInput::ellipse(p, MU, cr)).unwrap();
    let g = m
        .forces(&CreepInput::ellipse(p, MU, Creepage::new(cr.xi, -cr.eta, -cr.phi)))
        .unwrap();
    assert!((f.fx - g.fx).abs() <= 1e-6 * mu_n);
    assert!((f.fy + g.fy).abs() <= 1e-6 * mu_n);
    assert!((f.mz.unwrap() + g.mz.unwrap()).abs() <= 1e-6 * mu_n * c);
    assert_eq!(m.cache.len(), 1, "one patch geometry, one model built");
}

/// shipped_fem_table_against_the_model
///
/// Source: the FE model itself (a second evaluation, off the table's
/// (s, θ, ψ) grid) at a tabulated a/b node of ν = 0.28 (one FE model): the
/// table's interpolation error in the creepage, which its build refined
/// to 1 % of μN (docs/fem.md).
/// Goal: at 24 seeded random creepages, |ΔFx|, |ΔFy| ≤ 2 % of μN and
/// |ΔMz| ≤ 2 % of μN c; the table's range is the documented 0.3 … 8.
#[test]
fn shipped_fem_table_against_the_model() {
    let bytes = std::fs::read(concat!(env!("CARGO_MANIFEST_DIR"), "/../../data/tables/fem_hertz.wrct")).unwrap();
    let table = Arc::new(format::from_bytes(&bytes).unwrap());
    let (lo, hi) = table.ratio_range();
    assert!((lo - 0.3).abs() < 1e-9 && (hi - 8.0).abs() < 1e-9, "range {lo} … {hi}");
    assert_eq!(table.provenance.model, "fem");
    // the tabulated node nearest a/b = 1
    let node = table
        .ratio
        .nodes
        .iter()
        .map(|q| q.exp())
        .min_by(|a, b| (a.ln().abs()).total_cmp(&b.ln().abs()))
        .unwrap();
    let t = Table::new(table);
    let mut seed = 7u64;
    let mut unit = || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let fe = FeCreep::new(12);
    let mut worst = [0.0f64; 3];
    for _ in 0..24 {
        let u = [2.0 * unit() - 1.0, 2.0 * unit() - 1.0, 2.0 * unit() - 1.0].map(|v| 1.5 * v);
        let (p, cr, mu_n, c) = at(node, u);
        let input = CreepInput::ellipse(p, MU, cr);
        let a = t.forces(&input).unwrap();
        let b = fe.forces(&input).unwrap();
        let d = [
            (a.fx - b.fx).abs() / mu_n,
            (a.fy - b.fy).abs() / mu_n,
            (a.mz.unwrap() - b.mz.unwrap()).abs() / (mu_n * c),
        ];
        for k in 0..3 {
            worst[k] = worst[k].max(d[k]);
        }
    }
    eprintln!(
        "a/b = {node:.4}: worst |ΔFx|, |ΔFy| {:.4}, {:.4} μN, |ΔMz| {:.4} μN c",
        worst[0], worst[1], worst[2]
    );
    assert!(worst.iter().all(|&w| w <= 0.02), "{worst:?}");
}
