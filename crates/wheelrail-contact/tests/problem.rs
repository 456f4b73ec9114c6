//! The wheel/rail contact problem as a library (`wheelrail_contact::problem`)
//! against closed forms and second methods.
//!
//! * `hertz_gap_gives_hertz`: a Hertz gap under a load against Hertz's
//!   closed form (`hertz::HertzSolution`, Moas 1987 eqs 2.1–2.9): N exact,
//!   p_max, the approach and the semi-axes (from the pressure's second
//!   moments, ⟨x²⟩ = a²/5 for Hertz's p ∝ √(1 − x²/a² − y²/b²)).
//! * `two_regions_share_the_load`: two Hertz-like regions of known
//!   curvatures inclined by 0° and 60°: Σ N_i cos θ_i = Q to the solver's
//!   tolerance, one common vertical approach, and each N_i equal to a
//!   separate single-patch solve at the same approach on the same area (a
//!   second method) and to Hertz's N(δ) within the discretisation error.
//! * `force_target_follows_cattaneo_mindlin`: the shift for a tangential
//!   force on a circle against Johnson (1985) eq 7.44.
//! * `no_contact_is_a_value`: approaches that close nothing give `None`.
//!
//! Bodies: steel E = 210 GPa, ν = 0.3 on both sides.

use wheelrail_contact::exact::tangential::TangentialOptions;
use wheelrail_contact::exact::NormalTarget;
use wheelrail_contact::hertz::{HertzGeometry, HertzSolution};
use wheelrail_contact::problem::{
    share_load, shift_for_force, solve_patch, Extent, GapShape, NormalPatch, ProblemError, ProblemOptions, Region,
    VerticalLoad,
};
use wheelrail_core::{Material, MaterialPair};
use wheelrail_geometry::{GapSurface, Side, SurfaceEnd};

fn steel() -> MaterialPair {
    MaterialPair::same(Material {
        youngs_modulus: 210e9,
        poisson_ratio: 0.3,
    })
}

fn options(n: usize) -> ProblemOptions {
    ProblemOptions {
        nx: n,
        ny: n,
        ..ProblemOptions::default()
    }
}

/// Second moments of the pressure about its centroid → Hertz semi-axes.
fn moment_axes(p: &NormalPatch) -> (f64, f64) {
    let g = &p.grid;
    let (mut s, mut sx, mut sy, mut sxx, mut syy) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for j in 0..g.ny {
        for i in 0..g.nx {
            let v = p.normal.pressure[g.index(i, j)];
            let (x, y) = (g.x(i), g.y(j));
            s += v;
            sx += v * x;
            sy += v * y;
            sxx += v * x * x;
            syy += v * y * y;
        }
    }
    let (xc, yc) = (sx / s, sy / s);
    ((5.0 * (sxx / s - xc * xc)).sqrt(), (5.0 * (syy / s - yc * yc)).sqrt())
}

#[test]
fn hertz_gap_gives_hertz() {
    let (a_coef, b_coef) = (1.0 / (2.0 * 0.46), 1.0 / (2.0 * 0.3) + 1.0 / (2.0 * 0.46));
    let n = 80e3;
    let h = HertzSolution::solve(&HertzGeometry::new(a_coef, b_coef), n, &steel()).unwrap();
    let p = solve_patch(
        &GapShape::Hertz { a_coef, b_coef },
        NormalTarget::Load(n),
        &steel(),
        &options(48),
    )
    .unwrap()
    .expect("a load always gives a patch");
    let (a, b) = moment_axes(&p);
    eprintln!(
        "N {:.6e}, p_max {:.4e} / {:.4e}, δ {:.4e} / {:.4e}, a {:.4e} / {:.4e}, b {:.4e} / {:.4e}",
        p.normal.load, p.normal.p_max, h.p0, p.normal.approach, h.approach, a, h.a, b, h.b
    );
    assert!((p.normal.load / n - 1.0).abs() < 1e-9);
    assert!((p.normal.p_max / h.p0 - 1.0).abs() < 0.01); // measured −0.05 % (48 × 48)
    assert!((p.normal.approach / h.approach - 1.0).abs() < 0.005);
    assert!((a / h.a - 1.0).abs() < 0.005 && (b / h.b - 1.0).abs() < 0.005);
}

#[test]
fn two_regions_share_the_load() {
    let regions = [
        Region {
            shape: GapShape::Hertz {
                a_coef: 1.1,
                b_coef: 2.8,
            },
            vertical: 1.0,
        },
        Region {
            shape: GapShape::Hertz {
                a_coef: 1.1,
                b_coef: 12.0,
            },
            vertical: 60f64.to_radians().cos(),
        },
    ];
    let q = 60e3;
    let materials = steel();
    // (1) the same given area for every solve: the shared and the separate
    // solves are then the same discrete problem
    let given = ProblemOptions {
        extent: Extent::Given([-16e-3, 16e-3, -10e-3, 10e-3]),
        ..options(40)
    };
    let shared = share_load(&regions, VerticalLoad::Load(q), &materials, &given).unwrap();
    let patches: Vec<&NormalPatch> = shared.iter().map(|p| p.as_ref().unwrap()).collect();
    let vertical: f64 = patches
        .iter()
        .zip(&regions)
        .map(|(p, r)| p.normal.load * r.vertical)
        .sum();
    assert!((vertical / q - 1.0).abs() <= 1e-7, "Σ N cos θ = {vertical}");
    let dz = patches[0].normal.approach / regions[0].vertical;
    assert!((patches[1].normal.approach / regions[1].vertical / dz - 1.0).abs() < 1e-12);
    for (p, r) in patches.iter().zip(&regions) {
        let alone = solve_patch(&r.shape, NormalTarget::Approach(dz * r.vertical), &materials, &given)
            .unwrap()
            .unwrap();
        assert!(
            (alone.normal.load / p.normal.load - 1.0).abs() < 1e-8,
            "{} vs {}",
            alone.normal.load,
            p.normal.load
        );
    }
    // (2) automatic areas: each N_i against Hertz's N(δ) = N_ref (δ/δ_ref)^(3/2)
    let auto = share_load(&regions, VerticalLoad::Load(q), &materials, &options(40)).unwrap();
    let mut vertical = 0.0;
    for (p, r) in auto.iter().zip(&regions) {
        let p = p.as_ref().unwrap();
        let GapShape::Hertz { a_coef, b_coef } = r.shape else {
            unreachable!()
        };
        let h = HertzSolution::solve(&HertzGeometry::new(a_coef, b_coef), 1e4, &materials).unwrap();
        let hertz_n = 1e4 * (p.normal.approach / h.approach).powf(1.5);
        eprintln!("N {:.5e} vs Hertz N(δ) {:.5e}", p.normal.load, hertz_n);
        assert!((p.normal.load / hertz_n - 1.0).abs() < 0.01); // measured +0.05 %
        assert!(p.normal.load > 5e3);
        vertical += p.normal.load * r.vertical;
    }
    assert!((vertical / q - 1.0).abs() <= 1e-7);
}

#[test]
fn force_target_follows_cattaneo_mindlin() {
    // sphere R = 0.1 m on a flat: A = B = 1/(2R); N = 10 kN, μ = 0.3
    let (e, nu, n, r, mu): (f64, f64, f64, f64, f64) = (210e9, 0.3, 10e3, 0.1, 0.3);
    let shape = GapShape::Hertz {
        a_coef: 0.5 / r,
        b_coef: 0.5 / r,
    };
    let p = solve_patch(&shape, NormalTarget::Load(n), &steel(), &options(32))
        .unwrap()
        .unwrap();
    let g = e / (2.0 * (1.0 + nu));
    let e_star = e / (2.0 * (1.0 - nu * nu));
    let a = (3.0 * n * r / (4.0 * e_star)).cbrt();
    // Johnson (1985) eq 7.44: δ = 3μN(2 − ν)/(8Ga) [1 − (1 − F/μN)^(2/3)]
    let mindlin = |ratio: f64| 3.0 * mu * n * (2.0 - nu) / (8.0 * g * a) * (1.0 - (1.0 - ratio).powf(2.0 / 3.0));
    let topts = TangentialOptions::default();
    let mut shifts = Vec::new();
    for ratio in [0.3, 0.8] {
        let f = ratio * mu * n;
        let (t, s) = shift_for_force(&p, mu, true, f, &topts).unwrap();
        assert!((t.fx - f).abs() <= 1e-6 * mu * n, "Fx {} for {f}", t.fx);
        assert!(s.sx < 0.0 && s.sy == 0.0, "the force opposes the shift: {s:?}");
        eprintln!("F/μN {ratio}: shift {:.5e} vs Mindlin {:.5e}", -s.sx, mindlin(ratio));
        assert!((-s.sx / mindlin(ratio) - 1.0).abs() < 0.005); // measured −0.1 % (32 × 32)
        shifts.push(-s.sx);
    }
    // the shape of the curve, free of the overall discretisation error
    let ratio = shifts[1] / shifts[0];
    assert!((ratio / (mindlin(0.8) / mindlin(0.3)) - 1.0).abs() < 0.002, "{ratio}");
    match shift_for_force(&p, mu, false, 1.1 * mu * n, &topts) {
        Err(ProblemError::Sliding { force, limit }) => {
            assert!((force - 1.1 * mu * n).abs() < 1e-6 && (limit / (mu * n) - 1.0).abs() < 1e-9)
        }
        other => panic!("{:?}", other.map(|r| r.1)),
    }
}

/// A lateral strip `h = h_min + s²/(2 R') + k x²/2` as a gap surface.
fn strip(h_min: f64) -> GapSurface {
    let s: Vec<f64> = (0..201).map(|i| -10e-3 + i as f64 * 1e-4).collect();
    GapSurface {
        side: Side::Left,
        shift: 0.0,
        angle: 0.0,
        roll: 0.0,
        origin_track: (0.0, 0.0),
        h0: s.iter().map(|s| h_min + s * s / (2.0 * 0.3)).collect(),
        rolling_curvature: vec![1.0 / 0.46; s.len()],
        y_wheel: s.clone(),
        delta: vec![0.0; s.len()],
        contact_s: vec![0.0],
        contact_h0: vec![h_min],
        ends: [SurfaceEnd::HalfWidth; 2],
        s,
    }
}

#[test]
fn no_contact_is_a_value() {
    let materials = steel();
    let o = options(24);
    let hertz = GapShape::Hertz {
        a_coef: 1.0,
        b_coef: 2.0,
    };
    assert!(solve_patch(&hertz, NormalTarget::Approach(-1e-6), &materials, &o)
        .unwrap()
        .is_none());
    let lifted = GapShape::Surface(Box::new(strip(50e-6)));
    assert!(solve_patch(&lifted, NormalTarget::Approach(30e-6), &materials, &o)
        .unwrap()
        .is_none());
    let closed = solve_patch(&lifted, NormalTarget::Approach(80e-6), &materials, &o)
        .unwrap()
        .unwrap();
    assert!(closed.normal.load > 0.0);
    // two regions at one approach: the lifted one does not close
    let regions = [
        Region {
            shape: hertz,
            vertical: 1.0,
        },
        Region {
            shape: lifted,
            vertical: 1.0,
        },
    ];
    let both = share_load(&regions, VerticalLoad::Approach(20e-6), &materials, &o).unwrap();
    assert!(both[0].is_some() && both[1].is_none());
    // under a load that 20 µm does not reach, the lifted region carries
    // nothing or a share, and the sum is the load
    let loaded = share_load(&regions, VerticalLoad::Load(5e3), &materials, &o).unwrap();
    let total: f64 = loaded.iter().flatten().map(|p| p.normal.load).sum();
    assert!((total / 5e3 - 1.0).abs() <= 1e-7);
}
