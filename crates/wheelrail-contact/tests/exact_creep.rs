//! `exact` as a creep model (`exact::model`): the trait path against a
//! direct call, the gap patch against the ellipse, the traction field, the
//! other models' refusal of a gap patch, input validation, and the
//! small-spin coefficient C33.

use wheelrail_contact::creep::{
    ContactPatch, CreepInput, CreepModel, Creepage, EllipticPatch, Fastsim, FastsimGrid, Heuristic, Linear, Polach,
};
use wheelrail_contact::exact::model::{c33_small_spin, Exact, ExactGrid, GapPatch};
use wheelrail_contact::exact::normal::{solve_normal, NormalTarget};
use wheelrail_contact::exact::tangential::solve_rolling;
use wheelrail_contact::exact::{ExactError, Grid, HalfSpace, Influence};
use wheelrail_contact::CreepError;

/// CONTACT's example patch (data/reference/contact-fastsim-example.md).
fn patch() -> EllipticPatch {
    EllipticPatch::new(8e-3, 4e-3, 82000.0, 82e9, 0.28).unwrap()
}

fn model() -> Exact {
    Exact::new(24, 24).unwrap()
}

const CREEPAGE: Creepage = Creepage {
    xi: 0.0003,
    eta: -0.000625,
    phi: 0.625,
};

/// trait_agrees_with_direct_call — the `CreepModel` path.
///
/// Source: a second route through the public API: the Hertz gap, the
/// normal solver and `solve_rolling` called by hand on the same grid.
/// Goal: identical forces (to 1e-12 relative), `name() == "exact"`, Mz given.
#[test]
fn trait_agrees_with_direct_call() {
    let m = model();
    assert_eq!(m.name(), "exact");
    let e = patch();
    let f = m.forces(&CreepInput::ellipse(e, 0.3, CREEPAGE)).unwrap();
    let (grid, h) = m.ellipse_gap(&e).unwrap();
    let infl = Influence::new(&grid, &HalfSpace::new(e.shear_modulus, e.poisson_ratio).unwrap());
    let normal = solve_normal(&infl, &h, NormalTarget::Load(e.normal_load), &m.normal).unwrap();
    let t = solve_rolling(&infl, &normal.pressure, 0.3, CREEPAGE, &m.tangential).unwrap();
    let scale = 0.3 * e.normal_load;
    assert!((f.fx - t.fx).abs() <= 1e-12 * scale);
    assert!((f.fy - t.fy).abs() <= 1e-12 * scale);
    assert!((f.mz.unwrap() - t.mz).abs() <= 1e-12 * scale * e.a);
}

/// gap_patch_agrees_with_ellipse — `ContactPatch::Gap` with a Hertz gap.
///
/// Source: the same problem posed two ways: the ellipse (gap built by the
/// model) and a `GapPatch` holding that gap on the same grid.
/// Goal: the same forces to 1e-12 of μN; the traction field's sums equal the
/// forces (1e-9) and every cell carries p > 0.
#[test]
fn gap_patch_agrees_with_ellipse() {
    let m = model();
    let e = patch();
    let (grid, gap) = m.ellipse_gap(&e).unwrap();
    let gp = GapPatch {
        grid,
        gap,
        normal_load: e.normal_load,
        shear_modulus: e.shear_modulus,
        poisson_ratio: e.poisson_ratio,
    };
    let from_gap = m
        .solve(&CreepInput {
            patch: ContactPatch::Gap(gp),
            friction: 0.3,
            creepage: CREEPAGE,
        })
        .unwrap();
    let from_ellipse = m.forces(&CreepInput::ellipse(e, 0.3, CREEPAGE)).unwrap();
    let scale = 0.3 * e.normal_load;
    let f = from_gap.forces;
    assert!((f.fx - from_ellipse.fx).abs() <= 1e-12 * scale);
    assert!((f.fy - from_ellipse.fy).abs() <= 1e-12 * scale);
    assert!((f.mz.unwrap() - from_ellipse.mz.unwrap()).abs() <= 1e-12 * scale * e.a);

    let field = from_gap.traction.unwrap();
    let (mut fx, mut fy, mut mz) = (0.0, 0.0, 0.0);
    for s in &field.strips {
        let da = s.dx * s.dy;
        for (i, c) in s.cells.iter().enumerate() {
            assert!(c.pressure > 0.0);
            assert!((c.x - (s.x_lead - (i as f64 + 0.5) * s.dx)).abs() < 1e-12);
            fx += c.tx * da;
            fy += c.ty * da;
            mz += (c.x * c.ty - s.y * c.tx) * da;
        }
    }
    assert!((fx - f.fx).abs() < 1e-9 * scale && (fy - f.fy).abs() < 1e-9 * scale);
    assert!((mz - f.mz.unwrap()).abs() < 1e-9 * scale * e.a);
    let (stick, total) = field.stick_and_total_area();
    assert!(stick > 0.0 && stick < total);
}

/// other_models_reject_gap_patch — `UnsupportedPatch`.
///
/// Source: the creep interface's contract (creep module docs): a model that
/// cannot use a patch kind says so.
#[test]
fn other_models_reject_gap_patch() {
    let m = model();
    let e = patch();
    let (grid, gap) = m.ellipse_gap(&e).unwrap();
    let input = CreepInput {
        patch: ContactPatch::Gap(GapPatch {
            grid,
            gap,
            normal_load: e.normal_load,
            shear_modulus: e.shear_modulus,
            poisson_ratio: e.poisson_ratio,
        }),
        friction: 0.3,
        creepage: CREEPAGE,
    };
    let models: Vec<Box<dyn CreepModel>> = vec![
        Box::new(Linear),
        Box::new(Heuristic),
        Box::new(Fastsim::new(FastsimGrid::new(10, 10).unwrap()).unwrap()),
        Box::new(Polach::default()),
    ];
    for model in models {
        assert!(
            matches!(model.forces(&input), Err(CreepError::UnsupportedPatch { .. })),
            "{}",
            model.name()
        );
    }
    assert_eq!(input.patch.normal_load(), e.normal_load);
}

/// invalid_gap_patch_is_refused — `CreepInput::validate` for gap patches.
///
/// Source: the input contract: a gap of the wrong length, a NaN gap value,
/// N ≤ 0 are errors, not NaN forces; so is a grid below 2 elements; a
/// `GapPatch` whose (public) grid has nx or ny 0 or above 1024, dx or
/// dy ≤ 0 or NaN, or a non-finite origin is `ExactError::InvalidGrid`.
#[test]
fn invalid_gap_patch_is_refused() {
    let m = model();
    let e = patch();
    let (grid, gap) = m.ellipse_gap(&e).unwrap();
    let good = GapPatch {
        grid,
        gap,
        normal_load: e.normal_load,
        shear_modulus: e.shear_modulus,
        poisson_ratio: e.poisson_ratio,
    };
    let input = |p: GapPatch| CreepInput {
        patch: ContactPatch::Gap(p),
        friction: 0.3,
        creepage: CREEPAGE,
    };
    let mut short = good.clone();
    short.gap.pop();
    assert!(matches!(
        m.forces(&input(short)),
        Err(CreepError::InvalidParameter { name: "gap length", .. })
    ));
    let mut nan = good.clone();
    nan.gap[3] = f64::NAN;
    assert!(m.forces(&input(nan)).is_err());
    let mut no_load = good.clone();
    no_load.normal_load = 0.0;
    assert!(matches!(
        m.forces(&input(no_load)),
        Err(CreepError::InvalidNormalLoad { .. })
    ));
    // a grid that `Grid::new` would not build: typed errors, no panic
    // (nx = 0 used to panic inside `Influence::new`)
    let with_grid = |f: &dyn Fn(&mut Grid)| {
        let mut p = good.clone();
        f(&mut p.grid);
        p.gap = vec![0.0; p.grid.nx.min(4096) * p.grid.ny.min(4096)];
        input(p)
    };
    let bad_grids: [&dyn Fn(&mut Grid); 8] = [
        &|g| g.nx = 0,
        &|g| g.ny = 0,
        &|g| g.nx = ExactGrid::MAX + 1,
        &|g| g.dx = 0.0,
        &|g| g.dy = -1e-4,
        &|g| g.dx = f64::NAN,
        &|g| g.x_min = f64::INFINITY,
        &|g| g.y_min = f64::NAN,
    ];
    for (case, f) in bad_grids.iter().enumerate() {
        let r = m.forces(&with_grid(f));
        assert!(
            matches!(r, Err(CreepError::Exact(ExactError::InvalidGrid { .. }))),
            "bad grid {case}: {r:?}"
        );
    }
    assert!(Exact::new(1, 10).is_err());
    let bad_grid = Exact {
        grid: ExactGrid { nx: 0, ny: 10 },
        ..Exact::default()
    };
    assert!(bad_grid.forces(&CreepInput::ellipse(e, 0.3, CREEPAGE)).is_err());
}

/// exact_mirror_symmetry_through_trait — the sign convention of the creep
/// interface.
///
/// Source: docs/conventions.md: (ξ, η, φ) → (ξ, −η, −φ) gives
/// (Fx, −Fy, −Mz); and Kalker's linear theory gives the signs at small
/// creepage: Fx < 0 for ξ > 0, Fy < 0 for η > 0, Mz > 0 for η > 0
/// (Mz = +c³GC23 η).
/// Goal: symmetry within 1e-6 μN; the signs.
#[test]
fn exact_mirror_symmetry_through_trait() {
    let m = model();
    let e = patch();
    let f = m.forces(&CreepInput::ellipse(e, 0.3, CREEPAGE)).unwrap();
    let g = m.forces(&CreepInput::ellipse(e, 0.3, CREEPAGE.mirrored())).unwrap();
    let scale = 0.3 * e.normal_load;
    assert!((f.fx - g.fx).abs() < 1e-6 * scale);
    assert!((f.fy + g.fy).abs() < 1e-6 * scale);
    assert!((f.mz.unwrap() + g.mz.unwrap()).abs() < 1e-6 * scale * e.a);
    let small = m
        .forces(&CreepInput::ellipse(e, 0.3, Creepage::new(1e-6, 1e-6, 0.0)))
        .unwrap();
    assert!(small.fx < 0.0 && small.fy < 0.0 && small.mz.unwrap() > 0.0, "{small:?}");
}

/// c33_small_spin_converges — Kalker's spin–spin coefficient.
///
/// Source: no published C33 is held by this crate; the expected behaviour
/// is the linear theory's structure: Mz = −c⁴GC33 φ is linear in φ and
/// independent of G and N. Checked through a second route (the creep
/// model on another G, N and a φ 100 times larger, all elements in stick)
/// to 1e-6, and C33 > 0. The value itself is reported, not asserted
/// (docs/contact.md §9).
#[test]
fn c33_small_spin_is_linear() {
    let grid = ExactGrid { nx: 16, ny: 16 };
    let (a, b, nu) = (6e-3, 4e-3, 0.3);
    let c33 = c33_small_spin(a, b, nu, grid).unwrap();
    let e = EllipticPatch::new(a, b, 50e3, 70e9, nu).unwrap();
    let m = Exact {
        grid,
        ..Exact::default()
    };
    let c = (a * b).sqrt();
    let phi = 1e-7 / c;
    let mz = m
        .forces(&CreepInput::ellipse(e, 1.0, Creepage::new(0.0, 0.0, phi)))
        .unwrap()
        .mz
        .unwrap();
    let second = -mz / (c.powi(4) * 70e9 * phi);
    assert!(c33 > 0.0 && (c33 / second - 1.0).abs() < 1e-6, "{c33} vs {second}");
}
