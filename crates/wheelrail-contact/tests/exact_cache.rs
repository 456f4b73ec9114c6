//! The exact model's cache of prepared patches (`exact::model`, module
//! docs): a creep-model evaluation whose patch was seen before reuses the
//! grid, influence matrices and normal solution. The cache belongs to
//! the model (and its clones), so the hit counts are exact.

use wheelrail_contact::creep::{ContactPatch, CreepInput, CreepModel, Creepage, EllipticPatch};
use wheelrail_contact::exact::model::{Exact, GapPatch, CACHE_ENTRIES};

/// cached_evaluations_equal_fresh_solves — bit for bit.
///
/// Source: a second route through the public API: `Exact::solve_patch`
/// never uses the cache and solves the normal problem afresh.
/// Goal: two patches (left and right wheel: CONTACT's example ellipse and a
/// `GapPatch` of another ellipse) evaluated alternately with changing
/// creepages give Fx, Fy, Mz identical to the last bit to the fresh
/// solves; the cache counts one miss per patch and a hit for every later
/// evaluation; after more than `CACHE_ENTRIES` other patches the first is
/// solved again (a miss), still identical.
/// Grid: 24 × 24.
#[test]
fn cached_evaluations_equal_fresh_solves() {
    let m = Exact::new(24, 24).unwrap();
    let left = ContactPatch::Ellipse(EllipticPatch::new(8e-3, 4e-3, 82000.0, 82e9, 0.28).unwrap());
    let other = EllipticPatch::new(6e-3, 5e-3, 60000.0, 82e9, 0.28).unwrap();
    let (grid, gap) = m.ellipse_gap(&other).unwrap();
    let right = ContactPatch::Gap(GapPatch {
        grid,
        gap,
        normal_load: other.normal_load,
        shear_modulus: other.shear_modulus,
        poisson_ratio: other.poisson_ratio,
    });
    let check = |patch: &ContactPatch, creepage: Creepage| {
        let input = CreepInput {
            patch: patch.clone(),
            friction: 0.3,
            creepage,
        };
        let cached = m.forces(&input).unwrap();
        let fresh = m.solve_patch(patch, 0.3, creepage).unwrap().tangential;
        assert_eq!(
            cached.fx.to_bits(),
            fresh.fx.to_bits(),
            "Fx {} vs {}",
            cached.fx,
            fresh.fx
        );
        assert_eq!(
            cached.fy.to_bits(),
            fresh.fy.to_bits(),
            "Fy {} vs {}",
            cached.fy,
            fresh.fy
        );
        assert_eq!(cached.mz.unwrap().to_bits(), fresh.mz.to_bits());
        let traction = m.solve(&input).unwrap();
        assert_eq!(traction.forces, cached);
    };
    let start = m.cache_statistics();
    for k in 0..3 {
        let s = 1.0 + k as f64;
        check(&left, Creepage::new(1e-4 * s, -5e-4, 0.5));
        check(&right, Creepage::new(-2e-4 * s, 3e-4, -0.3));
    }
    let after = m.cache_statistics();
    // forces + solve per check: 12 evaluations, 2 misses
    assert_eq!(after.misses - start.misses, 2, "{start:?} → {after:?}");
    assert_eq!(after.hits - start.hits, 10, "{start:?} → {after:?}");
    // push the left patch out with CACHE_ENTRIES other loads
    for k in 0..CACHE_ENTRIES {
        let e = EllipticPatch::new(8e-3, 4e-3, 50000.0 + 1000.0 * k as f64, 82e9, 0.28).unwrap();
        m.forces(&CreepInput::ellipse(e, 0.3, Creepage::new(1e-4, 0.0, 0.0)))
            .unwrap();
    }
    let before = m.cache_statistics();
    check(&left, Creepage::new(3e-4, 0.0, 0.2));
    let end = m.cache_statistics();
    assert_eq!(end.misses - before.misses, 1, "{before:?} → {end:?}");
}

/// A model built afresh starts with an empty cache; a clone shares it.
///
/// Source: the cache's contract (module docs): per model, shared by clones.
#[test]
fn clones_share_the_cache_and_new_models_do_not() {
    let m = Exact::new(16, 16).unwrap();
    let input = CreepInput::ellipse(
        EllipticPatch::new(8e-3, 4e-3, 82000.0, 82e9, 0.28).unwrap(),
        0.3,
        Creepage::new(1e-4, 0.0, 0.0),
    );
    m.forces(&input).unwrap();
    let clone = m.clone();
    clone.forces(&input).unwrap();
    assert_eq!(m.cache_statistics().misses, 1);
    assert_eq!(m.cache_statistics().hits, 1);
    let fresh = Exact::new(16, 16).unwrap();
    fresh.forces(&input).unwrap();
    assert_eq!(fresh.cache_statistics().misses, 1);
    assert_eq!(fresh.cache_statistics().hits, 0);
}
