//! Rolling contact on the FE bodies (issue #13): the thesis' Example #3
//! (Moas 1987 §4.6: Example #1's crossed cylinders, P = 3500 lbf,
//! μ = 0.65) rolled with creepage, against independent references: the
//! half-space exact theory on the same grid (a second method), Kalker's
//! linear theory (Table E.3, `wheelrail_contact::kalker`), Coulomb's law
//! in full slip, mirror symmetry in y, the steady solution as the end of
//! the transient history (two methods), and the support reactions (the
//! thesis' RFPP, eq. 4.3).
//!
//! One FE model is built for the file (12 × 12 cells over ±1.15 a ×
//! ±1.15 b, default block 3.5 a × 4 b × 5 max(a, b), 20-node elements,
//! 100 k DOF, about 8 s in release): the grid of `examples/
//! thesis_ex3_fem_rolling.toml`. The mesh study (docs/fem.md, "Rolling")
//! shows how the numbers move with grid and block.

use std::sync::OnceLock;
use wheelrail_contact::creep::Creepage;
use wheelrail_contact::exact::tangential::{solve_rolling, TangentialOptions, TangentialSolution};
use wheelrail_contact::exact::transient::TransientOptions;
use wheelrail_contact::exact::{solve_normal, Grid, HalfSpace, Influence, NormalOptions, NormalTarget};
use wheelrail_contact::kalker::KalkerCoefficients;
use wheelrail_contact::literature::{MOAS_EX1_MPMATH_A, MOAS_EX1_MPMATH_B, MOAS_EX2_LOAD};
use wheelrail_core::units::{INCH, LBF};
use wheelrail_fem::mesh::{CrossedBodies, MeshOptions, SemiAxes, Size};
use wheelrail_fem::model::{Condensation, FeContact};
use wheelrail_fem::rolling::{steady, transient, wheel_reactions, RollingContact, TransientStop};
use wheelrail_fem::{Isotropic, SolverOptions};

const LOAD: f64 = MOAS_EX2_LOAD;
/// the thesis' friction coefficient (§4.1)
const MU: f64 = 0.65;

struct Model {
    grid: Grid,
    fe: FeContact,
    gap: Vec<f64>,
    halfspace: Influence,
    /// the half-space pressure of the same gap and load
    pressure: Vec<f64>,
}

fn model() -> &'static Model {
    static M: OnceLock<Model> = OnceLock::new();
    M.get_or_init(|| {
        let (a, b) = (MOAS_EX1_MPMATH_A, MOAS_EX1_MPMATH_B);
        let grid = Grid::new(12, 12, -1.15 * a, 1.15 * a, -1.15 * b, 1.15 * b).unwrap();
        let options = MeshOptions {
            half_length: Size::TimesSemiAxis(3.5),
            ..MeshOptions::default()
        };
        let bodies = CrossedBodies::moas_example1();
        let mesher = |g: &Grid| bodies.mesh(g, SemiAxes { a, b }, &options);
        let steel = Isotropic::default();
        let fe = FeContact::build(
            &grid,
            &mesher,
            (steel, steel),
            SolverOptions::default(),
            Condensation::Translated,
            &mut |_, _, _| {},
        )
        .unwrap();
        let (r1, r2) = (bodies.rolling_radius, bodies.rail_crown.radius_positive_y);
        let gap: Vec<f64> = (0..grid.len())
            .map(|k| {
                let (x, y) = (grid.x(k % grid.nx), grid.y(k / grid.nx));
                x * x / (2.0 * r1) + y * y / (2.0 * r2)
            })
            .collect();
        let g = steel.youngs_modulus / (2.0 * (1.0 + steel.poisson_ratio));
        let halfspace = Influence::new(&grid, &HalfSpace::new(g, steel.poisson_ratio).unwrap());
        let pressure = solve_normal(&halfspace, &gap, NormalTarget::Load(LOAD), &options_normal())
            .unwrap()
            .pressure;
        Model {
            grid,
            fe,
            gap,
            halfspace,
            pressure,
        }
    })
}

fn options_normal() -> NormalOptions {
    NormalOptions {
        allow_edge_contact: true,
        ..NormalOptions::default()
    }
}

fn options() -> TransientOptions {
    TransientOptions {
        normal: options_normal(),
        ..TransientOptions::default()
    }
}

fn contact(m: &Model, penalty: Option<f64>) -> RollingContact<'_> {
    RollingContact {
        gap: &m.gap,
        load: LOAD,
        friction: MU,
        penalty,
    }
}

fn fe_steady(c: Creepage) -> TangentialSolution {
    let m = model();
    steady(&m.fe, &contact(m, None), c, &options()).unwrap().tangential
}

fn hs_steady(c: Creepage) -> TangentialSolution {
    let m = model();
    solve_rolling(&m.halfspace, &m.pressure, MU, c, &TangentialOptions::default()).unwrap()
}

fn xi(v: f64) -> Creepage {
    Creepage::new(v, 0.0, 0.0)
}

/// steady_creep_force_against_half_space
///
/// Source: the half-space exact theory on the same grid, gap, load and μ
/// (`exact::tangential::solve_rolling` on the Boussinesq–Cerruti
/// influence coefficients): a second method whose only difference is the
/// bodies (infinite half-spaces against the FE blocks), so the grid's own
/// discretisation error cancels.
/// Goal (issue #13 item 4): the FE steady Fx within 5 % of it at the
/// thesis' ξ = 0.001, and at 1e-4, 3e-3 and 1e-2 too (1e-4 carries the
/// largest part of the finite bodies' coupling, see the next test).
#[test]
fn steady_creep_force_against_half_space() {
    for v in [1e-4, 1e-3, 3e-3, 1e-2] {
        let (f, h) = (fe_steady(xi(v)).fx, hs_steady(xi(v)).fx);
        eprintln!(
            "ξ = {v:e}: FE Fx/μN = {:+.5}, half-space {:+.5}, {:+.2} %",
            f / (MU * LOAD),
            h / (MU * LOAD),
            100.0 * (f / h - 1.0)
        );
        assert!((f / h - 1.0).abs() <= 0.05, "ξ = {v}: FE {f} vs half-space {h}");
        assert!(f < 0.0, "the force on the wheel opposes its creepage");
    }
}

/// linear_limit_against_kalker
///
/// Source: Kalker's linear theory, Fx = −G a b C11 ξ (C11 of Table E.3 at
/// a/b of Example #1 and ν = 0.3, `KalkerCoefficients`), the continuum
/// limit of small creepage.
/// The finite bodies couple the normal and tangential problems
/// (max|A_nt|/max|A_nn| ≈ 9e-4), which gives a small creep force at zero
/// creepage (the free-rolling force of two bodies of different shape,
/// as of dissimilar materials: Bentall & Johnson 1967); the slope is taken
/// from the odd part, (Fx(ξ) − Fx(−ξ))/(2ξ) at ξ = 1e-5 (full stick but
/// for the trailing row). The stated discretisation error is the
/// half-space's own on this grid against Kalker (asserted ≤ 8 %: about
/// 10 cells across the patch), to which the FE bodies may add the 5 % of
/// the previous test.
/// Goal: half-space slope within 8 % of Kalker, FE slope within that
/// error + 5 %.
#[test]
fn linear_limit_against_kalker() {
    let (a, b) = (MOAS_EX1_MPMATH_A, MOAS_EX1_MPMATH_B);
    let steel = Isotropic::default();
    let g = steel.youngs_modulus / (2.0 * (1.0 + steel.poisson_ratio));
    let k = KalkerCoefficients::from_semi_axes(a, b, steel.poisson_ratio).unwrap();
    let v = 1e-5;
    let kalker = g * a * b * k.c11;
    let slope = |f: &dyn Fn(Creepage) -> TangentialSolution| -(f(xi(v)).fx - f(xi(-v)).fx) / (2.0 * v);
    let fe = slope(&fe_steady);
    let hs = slope(&hs_steady);
    let grid_error = (hs / kalker - 1.0).abs();
    eprintln!(
        "slope / (G a b C11): FE {:.4}, half-space {:.4}; free-rolling Fx/μN {:+.2e}",
        fe / kalker,
        hs / kalker,
        fe_steady(xi(0.0)).fx / (MU * LOAD)
    );
    assert!(grid_error <= 0.08, "half-space {hs} vs Kalker {kalker}");
    assert!(
        (fe / kalker - 1.0).abs() <= grid_error + 0.05,
        "FE {fe} vs Kalker {kalker}"
    );
}

/// mirror_and_saturation
///
/// Source: mirror symmetry in y (both bodies and the grid are symmetric
/// about y = 0, so η → −η flips Fy and Mz and keeps Fx) and Coulomb's law
/// (|t| = μp on every slipping element, so Σ|t|ΔA = μN in full slip).
/// Goal: mirrored lateral creepage η = ±1e-3 with ξ = 5e-4: Fy and Mz
/// flip, Fx stays, to 1e-6 of μN (μN·a); at ξ = ±0.01 every contact element
/// slips, Σ|t|ΔA = μN to 1e-9, and Fx(−ξ) = −Fx(ξ) to 1e-3 of μN.
#[test]
fn mirror_and_saturation() {
    let mu_n = MU * LOAD;
    let (p, m) = (
        fe_steady(Creepage::new(5e-4, 1e-3, 0.0)),
        fe_steady(Creepage::new(5e-4, -1e-3, 0.0)),
    );
    assert!((p.fy + m.fy).abs() <= 1e-6 * mu_n, "Fy {} vs {}", p.fy, m.fy);
    assert!((p.fx - m.fx).abs() <= 1e-6 * mu_n, "Fx {} vs {}", p.fx, m.fx);
    assert!(
        (p.mz + m.mz).abs() <= 1e-6 * mu_n * MOAS_EX1_MPMATH_A,
        "Mz {} vs {}",
        p.mz,
        m.mz
    );
    assert!(p.fy.abs() > 0.05 * mu_n, "a real lateral force: {}", p.fy);
    let grid = model().grid;
    let plus = fe_steady(xi(0.01));
    let minus = fe_steady(xi(-0.01));
    assert_eq!(plus.n_stick(), 0, "full slip");
    let total: f64 = plus.tx.iter().zip(&plus.ty).map(|(x, y)| x.hypot(*y)).sum::<f64>() * grid.dx * grid.dy;
    assert!((total - mu_n).abs() <= 1e-9 * mu_n, "Σ|t|ΔA {total} vs μN {mu_n}");
    assert!((plus.fx + minus.fx).abs() <= 1e-3 * mu_n, "{} vs {}", plus.fx, minus.fx);
}

/// transient_end_equals_steady
///
/// Source: two methods (`wheelrail_fem::rolling` module docs): the
/// transient history in increments of one cell (the thesis' RBC rolling)
/// ends on the steady-rolling solution of the same model, whose slip is
/// the transient's at a state that no longer changes.
/// Goal: at ξ = 0.001, rolled until an increment changes Fx by < 1e-9 μN,
/// the end value within 1e-6 μN of the steady one; |Fx| grows
/// monotonically to it (Figure 24). At ξ = 0.01 the force is within 1 %
/// of μN by the fourth increment (Figure 23: "within two steps" of the
/// thesis' 0.05 in, about 1.7 of our 0.73 mm cells each).
#[test]
fn transient_end_equals_steady() {
    let m = model();
    let mu_n = MU * LOAD;
    let stop = TransientStop {
        tolerance: 1e-9,
        max_increments: 1000,
    };
    let h = transient(&m.fe, &contact(m, None), xi(1e-3), 1, stop, &options(), &mut |_, _| {}).unwrap();
    assert!(h.steady, "steady within 1000 increments");
    let end = h.states.last().unwrap().solution.tangential.fx;
    let s = fe_steady(xi(1e-3)).fx;
    assert!((end - s).abs() <= 1e-6 * mu_n, "transient {end} vs steady {s}");
    let fx: Vec<f64> = h
        .states
        .iter()
        .skip(1)
        .map(|s| s.solution.tangential.fx.abs())
        .collect();
    for w in fx.windows(2) {
        assert!(w[1] >= w[0] * (1.0 - 1e-9), "|Fx| grows: {w:?}");
    }
    let big = transient(
        &m.fe,
        &contact(m, None),
        xi(1e-2),
        1,
        TransientStop::default(),
        &options(),
        &mut |_, _| {},
    )
    .unwrap();
    let f4 = big.states[4].solution.tangential.fx.abs();
    assert!(f4 >= 0.99 * mu_n, "fourth increment: {f4} vs μN {mu_n}");
}

/// reactions_equal_contact_forces
///
/// Source: the thesis' check (RFPP, eq. 4.3: Σ R₂ⁱ = −F_LO, and eq. 4.1
/// for the load): the wheel's support reactions under the steady
/// tractions (p, tx, ty) recovered through the FE model, against the
/// contact solver's Fx, Fy and N (global equilibrium of the meshed body).
/// Goal: within 1e-9 of N in each direction.
#[test]
fn reactions_equal_contact_forces() {
    let m = model();
    let s = steady(&m.fe, &contact(m, None), Creepage::new(1e-3, 5e-4, 0.0), &options()).unwrap();
    let r = wheel_reactions(&m.fe, &s).unwrap();
    let t = &s.tangential;
    for (name, r, f) in [("x", r[0], t.fx), ("y", r[1], t.fy), ("z", r[2], s.normal.load)] {
        assert!(
            (r + f).abs() <= 1e-9 * LOAD,
            "{name}: reaction {r} vs contact force {f}"
        );
    }
}

/// penalty_under_predicts
///
/// Source: an ordering and a limit (module docs of `exact::penalty`): the
/// thesis' interface spring in series (Table 1's SIS of 1e7 and 1e8
/// lbf/in³) adds compliance, so at ξ = 0.001 the creep force falls below
/// the exact-constraint value and grows with the stiffness; a spring 1e4
/// times stiffer than the thesis' largest converged one gives the exact
/// value back.
/// Goal: |Fx(1e7)| < |Fx(1e8)| < |Fx(exact)|, |Fx(1e7)| below a fifth of
/// exact, and |Fx(1e12)| within 0.1 % of exact.
#[test]
fn penalty_under_predicts() {
    let m = model();
    let per = LBF / INCH.powi(3);
    let f = |sis: f64| {
        steady(&m.fe, &contact(m, Some(sis * per)), xi(1e-3), &options())
            .unwrap()
            .tangential
            .fx
            .abs()
    };
    let exact = fe_steady(xi(1e-3)).fx.abs();
    let (f7, f8, f12) = (f(1e7), f(1e8), f(1e12));
    eprintln!(
        "Fx/μN: SIS 1e7 {:.4}, 1e8 {:.4}, exact {:.4} (thesis: 0.0371, 0.2500)",
        f7 / (MU * LOAD),
        f8 / (MU * LOAD),
        exact / (MU * LOAD)
    );
    assert!(f7 < f8 && f8 < exact, "{f7} < {f8} < {exact}");
    assert!(f7 < 0.2 * exact);
    assert!((f12 / exact - 1.0).abs() <= 1e-3, "{f12} vs {exact}");
}
