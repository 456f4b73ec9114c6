//! Verification of the exact theory's tangential solver
//! (`exact::tangential`): closed forms (Cattaneo–Mindlin, Carter), limit
//! cases (full slip, Kalker's linear theory), symmetry and an independent
//! residual check of the friction law.
//!
//! The normal problem is solved by `exact::normal` on the Hertz gap rebuilt
//! from the semi-axes (`exact::model::hertz_gap_coefficients`); the expected
//! values below use the analytic Hertz a, b, p0 only.

use std::f64::consts::PI;
use wheelrail_contact::creep::Creepage;
use wheelrail_contact::exact::gap;
use wheelrail_contact::exact::model::hertz_gap_coefficients;
use wheelrail_contact::exact::normal::{solve_normal, NormalOptions, NormalSolution, NormalTarget};
use wheelrail_contact::exact::tangential::{
    solve_rolling, solve_shift, ElementState, RigidShift, TangentialOptions, TangentialSolution,
};
use wheelrail_contact::exact::{ExactError, Grid, HalfSpace, Influence};
use wheelrail_contact::KalkerCoefficients;

/// A Hertzian contact of semi-axes a, b under N, solved on an nx × ny grid
/// over the box enlarged by 1.1 (CONTACT's examples).
struct Case {
    grid: Grid,
    influence: Influence,
    normal: NormalSolution,
    a: f64,
    n: f64,
}

fn case(a: f64, b: f64, n: f64, g: f64, nu: f64, nx: usize, ny: usize) -> Case {
    let (ax, by) = (a * 1.1, b * 1.1);
    let grid = Grid::new(nx, ny, -ax, ax, -by, by).unwrap();
    let influence = Influence::new(&grid, &HalfSpace::new(g, nu).unwrap());
    let (ca, cb) = hertz_gap_coefficients(a, b, n, g, nu);
    let h = gap::hertz(&grid, ca, cb);
    let normal = solve_normal(&influence, &h, NormalTarget::Load(n), &NormalOptions::default()).unwrap();
    Case {
        grid,
        influence,
        normal,
        a,
        n,
    }
}

impl Case {
    fn roll(&self, mu: f64, creepage: Creepage) -> TangentialSolution {
        solve_rolling(
            &self.influence,
            &self.normal.pressure,
            mu,
            creepage,
            &TangentialOptions::default(),
        )
        .unwrap()
    }
}

/// CONTACT's exact-theory example (data/reference/contact-fastsim-example.md).
fn contact_example(nx: usize) -> Case {
    case(8e-3, 4e-3, 82000.0, 82e9, 0.28, nx, nx)
}

/// cattaneo_circle_shift — transient shift of a Hertzian circle.
///
/// Source: Cattaneo (1938), Mindlin (1949); Johnson 1985 §7.1:
/// for a shift of the wheel relative to the rail from rest, the traction is
/// τ(r) = (μp0/a)[√(a² − r²) − √(c² − r²)] (the second term for r < c only),
/// opposite to the shift, with the stick radius c = a(1 − Q/μP)^(1/3). The
/// uniform displacement of the difference of the two Hertz-shaped
/// tractions (Johnson 1985 §3.6, ū = π(2−ν)q0a/(8G) per body) gives the shift
/// in closed form, for the combined G of two bodies:
/// δ = π(2−ν)μp0(a² − c²)/(4Ga). With ν = 0 the Cerruti cross term vanishes
/// and the solution is exact (for ν ≠ 0 Mindlin's slip direction is an
/// approximation).
/// Goal: prescribe δ for c/a = 0.6, then compare Q/μP with 1 − c³/a³, the
/// traction along the central rows with τ(r), and the stick radius.
/// Grid: 40 × 40 over 1.1a × 1.1a (element a/18). Tolerances (discretisation
/// of the edge of the contact and of the stick/slip boundary): Q within
/// 0.002 μP (measured 2e-5), the traction within 3 % of μp0 per element
/// (measured 2.0 %), the stick radius within half an element (measured 0.09).
#[test]
fn cattaneo_circle_shift() {
    let (a, n, g, nu, mu) = (1e-3, 1000.0, 80e9, 0.0, 0.3);
    let c = case(a, a, n, g, nu, 40, 40);
    let p0 = 1.5 * n / (PI * a * a);
    let stick = 0.6 * a;
    let delta = PI * (2.0 - nu) * mu * p0 * (a * a - stick * stick) / (4.0 * g * a);
    let shift = RigidShift {
        sx: delta,
        sy: 0.0,
        rotation: 0.0,
    };
    let s = solve_shift(
        &c.influence,
        &c.normal.pressure,
        mu,
        shift,
        &TangentialOptions::default(),
    )
    .unwrap();
    let q_expected = 1.0 - (stick / a).powi(3);
    let q = -s.fx / (mu * c.normal.load);
    println!("cattaneo: Q/μP {q} vs {q_expected}");
    assert!((q - q_expected).abs() < 0.002, "Q/μP = {q}, Cattaneo {q_expected}");
    assert!(s.fy.abs() < 1e-9 * mu * n, "Fy = {}", s.fy);

    let grid = c.grid;
    let mut max_err: f64 = 0.0;
    let (mut x_stick_min, mut x_stick_max) = (f64::INFINITY, f64::NEG_INFINITY);
    for j in [grid.ny / 2 - 1, grid.ny / 2] {
        for i in 0..grid.nx {
            let k = grid.index(i, j);
            let (x, y) = (grid.x(i), grid.y(j));
            let r2 = x * x + y * y;
            let outer = (a * a - r2).max(0.0).sqrt();
            let inner = (stick * stick - r2).max(0.0).sqrt();
            let tau = -mu * p0 / a * (outer - inner);
            if c.normal.pressure[k] > 0.0 {
                max_err = max_err.max((s.tx[k] - tau).abs() / (mu * p0));
            }
            if s.state[k] == ElementState::Stick {
                x_stick_min = x_stick_min.min(x);
                x_stick_max = x_stick_max.max(x);
            }
        }
    }
    println!(
        "cattaneo: traction err {max_err}, stick radius {} vs {stick}, dx {}",
        0.5 * (x_stick_max - x_stick_min + grid.dx),
        grid.dx
    );
    assert!(max_err < 0.03, "traction error {max_err} of μp0");
    let radius = 0.5 * (x_stick_max - x_stick_min + grid.dx);
    assert!(
        (radius - stick).abs() < 0.5 * grid.dx,
        "stick radius {radius} m, Cattaneo {stick} m"
    );
}

/// carter2d_rolling — longitudinal creep of a contact strip long laterally.
///
/// Source: Carter (1926); Johnson 1985 §8.2: in 2-D steady rolling
/// with longitudinal creepage ξ the traction per unit length is
/// F/(μP) = 1 − (1 − |ξ|/ξ_sat)² for |ξ| < ξ_sat, 1 above, opposite to ξ,
/// with ξ_sat = μa/R = 2μp0/E*. For quasi-identical bodies the plane-strain
/// tangential and normal kernels have the same modulus, E* = G/(1 − ν) for
/// the combined G, ν (derivation in docs/contact.md §9).
/// Goal: the central rows of an ellipse with b/a = 12 (3-D effects small:
/// Kalker's C11 at a/b = 0.1 is within 1 % of the 2-D asymptote
/// π²/(4(1−ν))) follow Carter's curve, per unit length: Σ_i tx dx / (μ Σ_i p dx).
/// ξ_sat from the analytic Hertz p0 = 3N/(2πab) at the centre.
/// Grid: 40 (along x) × 24 (along y, elements 7.2 times longer than wide,
/// the strip varies slowly along y). Tolerance: 0.01 in F/(μP) (measured
/// 0.3625, 0.7550, 0.9653, 1.0000 against 0.36, 0.75, 0.96, 1).
#[test]
fn carter2d_rolling() {
    let (a, b, n, g, nu, mu) = (0.5e-3, 6e-3, 5000.0, 80e9, 0.3, 0.3);
    let c = case(a, b, n, g, nu, 40, 24);
    let p0 = 1.5 * n / (PI * a * b);
    let xi_sat = 2.0 * mu * p0 * (1.0 - nu) / g;
    let grid = c.grid;
    for frac in [0.2, 0.5, 0.8, 1.5] {
        let s = c.roll(mu, Creepage::new(frac * xi_sat, 0.0, 0.0));
        let (mut f, mut p) = (0.0, 0.0);
        for j in [grid.ny / 2 - 1, grid.ny / 2] {
            for i in 0..grid.nx {
                let k = grid.index(i, j);
                f += s.tx[k];
                p += c.normal.pressure[k];
            }
        }
        let ours = -f / (mu * p);
        let carter = if frac < 1.0 { 1.0 - (1.0 - frac).powi(2) } else { 1.0 };
        println!("carter: {frac}: {ours} vs {carter}");
        assert!(
            (ours - carter).abs() < 0.01,
            "ξ/ξ_sat = {frac}: F/μP = {ours}, Carter {carter}"
        );
    }
}

/// contact_exact_case1 — CONTACT's published exact-theory result.
///
/// Source: CONTACT (Vollebregt & Kalker), `examples/fastsim.ref_out`,
/// case 1 (data/reference/contact-fastsim-example.md): a = 8 mm, b = 4 mm,
/// N = 82 kN, G = 82 GPa, ν = 0.28, μ = 0.3, η = −0.000625, φ = 0.625 1/m,
/// 44 × 44 elements over 1.1 × the ellipse's box: Fy/(μN) = −0.6074,
/// Mz = −4.821e4 N mm. CONTACT evaluates the spin part of the rigid slip at
/// x + dx/6 (`facphi` = 1/6, default of `src/m_sinput.f90`, used in
/// `set_tang_rhs`, `src/m_sdis.f90`, repository eve70a/CONTACT), i.e.
/// `TangentialOptions::spin_offset = 1/6`.
/// Goal: with spin_offset = 1/6 the same grid gives the same numbers within
/// 1e-3 relative (the printed digits of the reference: 0.6074 ± 0.00005 is
/// 8e-5, Mz ± 0.005 N m is 1e-4). With spin_offset = 0 (our default), the
/// first-order difference between the two discretisations halves when the
/// elements are halved (44² → 88²: ratio within 0.3 … 0.7; measured 0.468 for Fy, 0.401 for Mz), i.e. both
/// converge toward the same limit.
#[test]
fn contact_exact_case1() {
    let mu = 0.3;
    let cr = Creepage::new(0.0, -0.000625, 0.625);
    let contact = TangentialOptions {
        spin_offset: 1.0 / 6.0,
        ..TangentialOptions::default()
    };
    let (fy_ref, mz_ref) = (-0.6074, -4.821e4 * 1e-3); // CONTACT fastsim.ref_out, case 1 [-], [N mm] → [N m]
    let mut diffs = Vec::new();
    for n in [44, 88] {
        let c = contact_example(n);
        let ours = c.roll(mu, cr);
        let theirs = solve_rolling(&c.influence, &c.normal.pressure, mu, cr, &contact).unwrap();
        let (fy0, fy6) = (ours.fy / (mu * c.n), theirs.fy / (mu * c.n));
        println!(
            "contact case 1, {n}²: f = 0: Fy/μN {fy0:.5} Mz {:.4}; f = 1/6: Fy/μN {fy6:.5} Mz {:.4}",
            ours.mz, theirs.mz
        );
        if n == 44 {
            assert!((fy6 / fy_ref - 1.0).abs() < 1e-3, "Fy/μN = {fy6}, CONTACT {fy_ref}");
            assert!(
                (theirs.mz / mz_ref - 1.0).abs() < 1e-3,
                "Mz = {} N m, CONTACT {mz_ref}",
                theirs.mz
            );
        }
        diffs.push((fy6 - fy0, theirs.mz - ours.mz));
    }
    let (rf, rm) = (diffs[1].0 / diffs[0].0, diffs[1].1 / diffs[0].1);
    println!("contact case 1: difference ratio 88²/44²: Fy {rf:.3}, Mz {rm:.3}");
    assert!(
        (0.3..0.7).contains(&rf) && (0.3..0.7).contains(&rm),
        "ratios {rf}, {rm}"
    );
}

/// full_slip_force_is_mu_n — large creepage.
///
/// Source: Coulomb's law: when every element slips in the direction of the
/// rigid slip, |F| = μ Σ p dA = μN and F opposes (ξ, η).
/// Goal: |F|/(μN) = 1 within 1e-6 and the direction within 1e-6 rad of
/// −(ξ, η)/|(ξ, η)|, no element in stick. Creepage |(ξ, η)| = 10: the
/// elastic part of the slip, ~μp0/G ≈ 4e-3, is 4e-4 of it. Also ξ = 1e300:
/// Fx = −μN within 1e-6 (no overflow).
/// Grid: 24 × 24.
#[test]
fn full_slip_force_is_mu_n() {
    let c = contact_example(24);
    let mu = 0.3;
    let (xi, eta) = (6.0, -8.0);
    let s = c.roll(mu, Creepage::new(xi, eta, 0.0));
    let f = s.fx.hypot(s.fy);
    println!("full slip: |F|/μN − 1 = {:e}", f / (mu * c.n) - 1.0);
    assert!((f / (mu * c.n) - 1.0).abs() < 1e-6, "|F|/μN = {}", f / (mu * c.n));
    let cross = (s.fx * eta - s.fy * xi) / (f * xi.hypot(eta));
    let dot = (s.fx * xi + s.fy * eta) / (f * xi.hypot(eta));
    assert!(cross.abs() < 1e-6 && dot < 0.0, "direction: cross {cross}, dot {dot}");
    assert_eq!(s.n_stick(), 0);
    // huge creepage: no overflow in the residual's squares (the solve is
    // scaled by τ_scale = μ p_max)
    let huge = c.roll(mu, Creepage::new(1e300, 0.0, 0.0));
    println!("ξ = 1e300: Fx/μN = {}", huge.fx / (mu * c.n));
    assert!((huge.fx / (mu * c.n) + 1.0).abs() < 1e-6 && huge.fy.abs() < 1e-6 * mu * c.n);
}

/// mirror_symmetry — left/right mirror image.
///
/// Source: symmetry of the problem in the x–z plane (docs/conventions.md):
/// (ξ, η, φ) → (ξ, −η, −φ) maps (Fx, Fy, Mz) → (Fx, −Fy, −Mz) and the
/// traction field to its mirror image tx(x, −y) = tx(x, y),
/// ty(x, −y) = −ty(x, y).
/// Goal: equality within 1e-6 of μN (the solver tolerance is 1e-8 of μp_max
/// per element), per element within 1e-6 μp_max. Combined creepage with
/// partial slip. Grid: 24 × 24 (symmetric about y = 0).
#[test]
fn mirror_symmetry() {
    let c = contact_example(24);
    let mu = 0.3;
    let cr = Creepage::new(0.0005, -0.0004, 0.4);
    let s = c.roll(mu, cr);
    let m = c.roll(mu, cr.mirrored());
    let scale = mu * c.n;
    assert!(s.n_stick() > 0 && s.n_slip() > 0, "partial slip expected");
    assert!((s.fx - m.fx).abs() < 1e-6 * scale, "Fx {} vs {}", s.fx, m.fx);
    assert!((s.fy + m.fy).abs() < 1e-6 * scale, "Fy {} vs {}", s.fy, m.fy);
    assert!((s.mz + m.mz).abs() < 1e-6 * scale * c.a, "Mz {} vs {}", s.mz, m.mz);
    let grid = c.grid;
    let p_max = c.normal.p_max;
    for j in 0..grid.ny {
        for i in 0..grid.nx {
            let (k, km) = (grid.index(i, j), grid.index(i, grid.ny - 1 - j));
            assert!((s.tx[k] - m.tx[km]).abs() < 1e-6 * mu * p_max);
            assert!((s.ty[k] + m.ty[km]).abs() < 1e-6 * mu * p_max);
        }
    }
}

/// friction_law_and_force_balance — an independent residual check.
///
/// Source: the problem statement itself: the slip recomputed from the
/// returned traction by a separate influence product (module docs T3,
/// s = w + (u_i − u_(i+1))/dx), Coulomb's law per element, and the totals
/// Σ p dA = N, Σ t dA = (Fx, Fy), Σ (x ty − y tx) dA = Mz.
/// Goal: stick elements slip less than 1e-6 of the rigid slip scale and
/// carry |t| ≤ μp (1 + 1e-6); slip elements carry |t| = μp within 1e-6 μp_max
/// and t ∥ −s within 1e-5; the sums within 1e-9.
/// Grid: 24 × 24, CONTACT's example creepages.
#[test]
fn friction_law_and_force_balance() {
    let c = contact_example(24);
    let mu = 0.3;
    let cr = Creepage::new(0.0003, -0.000625, 0.625);
    let s = c.roll(mu, cr);
    let grid = c.grid;
    let n = grid.len();
    let (mut ux, mut uy) = (vec![0.0; n], vec![0.0; n]);
    c.influence.tangential(&s.tx, &s.ty, &mut ux, &mut uy);
    let da = grid.element_area();
    let p_max = c.normal.p_max;
    let w_scale = cr.xi.abs() + cr.eta.abs() + cr.phi.abs() * c.a;
    let (mut fx, mut fy, mut mz, mut load) = (0.0, 0.0, 0.0, 0.0);
    for j in 0..grid.ny {
        for i in 0..grid.nx {
            let k = grid.index(i, j);
            let (x, y) = (grid.x(i), grid.y(j));
            let p = c.normal.pressure[k];
            load += p * da;
            fx += s.tx[k] * da;
            fy += s.ty[k] * da;
            mz += (x * s.ty[k] - y * s.tx[k]) * da;
            if p <= 0.0 {
                assert_eq!(s.state[k], ElementState::Exterior);
                assert_eq!((s.tx[k], s.ty[k]), (0.0, 0.0));
                continue;
            }
            let sx = cr.xi - cr.phi * y + (ux[k] - ux[k + 1]) / grid.dx;
            let sy = cr.eta + cr.phi * x + (uy[k] - uy[k + 1]) / grid.dx;
            assert!((sx - s.slip_x[k]).abs() < 1e-9 * w_scale && (sy - s.slip_y[k]).abs() < 1e-9 * w_scale);
            let t = s.tx[k].hypot(s.ty[k]);
            let g = mu * p;
            match s.state[k] {
                ElementState::Stick => {
                    assert!(sx.hypot(sy) < 1e-6 * w_scale, "stick element slips: {sx}, {sy}");
                    assert!(t <= g * (1.0 + 1e-6) + 1e-9 * mu * p_max, "stick |t| {t} > μp {g}");
                }
                ElementState::Slip => {
                    assert!((t - g).abs() < 1e-6 * mu * p_max, "slip |t| {t} ≠ μp {g}");
                    let sn = sx.hypot(sy);
                    let cross = (s.tx[k] * sy - s.ty[k] * sx) / (t * sn);
                    let dot = (s.tx[k] * sx + s.ty[k] * sy) / (t * sn);
                    assert!(
                        cross.abs() < 1e-5 && dot < 0.0,
                        "slip direction: cross {cross}, dot {dot}"
                    );
                }
                ElementState::Exterior => panic!("element with pressure marked exterior"),
            }
        }
    }
    assert!((load / c.n - 1.0).abs() < 1e-9, "Σ p dA = {load}, N = {}", c.n);
    let scale = mu * c.n;
    assert!((fx - s.fx).abs() < 1e-9 * scale && (fy - s.fy).abs() < 1e-9 * scale);
    assert!((mz - s.mz).abs() < 1e-9 * scale * c.a);
}

/// kalker_linear_coefficients — the small-creepage limit.
///
/// Source: Kalker 1990, Table E.3 (`KalkerCoefficients::from_semi_axes`,
/// interpolated to ν = 0.28, b/a = 0.5): C11 = 5.204, C22 = 4.971,
/// C23 = 2.657. In the limit of vanishing creepage every element sticks and
/// Fx = −c²GC11 ξ, Fy = −c²GC22 η − c³GC23 φ.
/// Goal: on grids of 32², 64², 128² elements the coefficients approach the
/// table (measured: C11 5.392, 5.269, 5.232; C22 5.188, 5.049, 5.011; C23
/// 2.718, 2.657, 2.656): within 2 % at 128 × 128, and the error at 128 ×
/// 128 smaller than at 32 × 32. Also Kalker's reciprocity (Kalker 1990
/// §1.6): the Mz(η) coefficient equals the Fy(φ) one, within 1e-6.
/// Creepage 1e-9 with μ = 0.3: no element slips (checked).
/// Fine grids: the crate is optimised in the dev profile too (workspace Cargo.toml).
#[test]
fn kalker_linear_coefficients() {
    let (a, b, n, g, nu) = (8e-3, 4e-3, 82000.0, 82e9, 0.28);
    let k = KalkerCoefficients::from_semi_axes(a, b, nu).unwrap();
    let cc = (a * b).sqrt();
    let eps = 1e-9;
    let mut errors = Vec::new();
    for nx in [32, 64, 128] {
        let c = case(a, b, n, g, nu, nx, nx);
        let sx = c.roll(0.3, Creepage::new(eps, 0.0, 0.0));
        let sy = c.roll(0.3, Creepage::new(0.0, eps, 0.0));
        let sp = c.roll(0.3, Creepage::new(0.0, 0.0, eps / cc));
        for s in [&sx, &sy, &sp] {
            assert_eq!(s.n_slip(), 0, "{nx}: slip at small creepage");
        }
        let c2g = cc * cc * g * eps;
        let c11 = -sx.fx / c2g;
        let c22 = -sy.fy / c2g;
        let c23 = -sp.fy / c2g;
        let c23_mz = sy.mz / (c2g * cc);
        assert!((c23 / c23_mz - 1.0).abs() < 1e-6, "{nx}: reciprocity {c23} vs {c23_mz}");
        println!("kalker {nx}: C11 {c11} C22 {c22} C23 {c23} (Mz(η): {c23_mz})");
        errors.push([c11 / k.c11 - 1.0, c22 / k.c22 - 1.0, c23 / k.c23 - 1.0]);
    }
    for (m, name) in ["C11", "C22", "C23"].iter().enumerate() {
        assert!(errors[2][m].abs() < 0.02, "{name}: error {} at 128 × 128", errors[2][m]);
        assert!(errors[2][m].abs() < errors[0][m].abs(), "{name}: errors {errors:?}");
    }
}

/// rolling_rejects_bad_input — typed errors.
///
/// Source: the API contract (module docs): pressure in the leading column
/// is refused; μ ≤ 0, NaN creepage and a wrong field length are errors.
#[test]
fn rolling_rejects_bad_input() {
    let c = contact_example(16);
    let opt = TangentialOptions::default();
    let cr = Creepage::new(0.001, 0.0, 0.0);
    let mut p = c.normal.pressure.clone();
    p[c.grid.index(c.grid.nx - 1, c.grid.ny / 2)] = 1e6;
    assert!(matches!(
        solve_rolling(&c.influence, &p, 0.3, cr, &opt),
        Err(ExactError::ContactAtGridEdge { n_edge: 1, .. })
    ));
    assert!(matches!(
        solve_rolling(&c.influence, &c.normal.pressure, 0.0, cr, &opt),
        Err(ExactError::InvalidOption { name: "friction", .. })
    ));
    assert!(matches!(
        solve_rolling(
            &c.influence,
            &c.normal.pressure,
            0.3,
            Creepage::new(f64::NAN, 0.0, 0.0),
            &opt
        ),
        Err(ExactError::NonFiniteInput { .. })
    ));
    assert!(matches!(
        solve_rolling(&c.influence, &p[1..], 0.3, cr, &opt),
        Err(ExactError::LengthMismatch { .. })
    ));
    let tight = TangentialOptions { max_newton: 1, ..opt };
    match solve_rolling(
        &c.influence,
        &c.normal.pressure,
        0.3,
        Creepage::new(0.0, -0.000625, 0.625),
        &tight,
    ) {
        Err(ExactError::NotConverged { residual, .. }) => assert!(residual.is_finite() && residual > 0.0),
        other => panic!("expected NotConverged, got {other:?}"),
    }
}

/// tiny_creepage_does_not_underflow — ξ = 1e-300.
///
/// Source: Kalker's linear theory, Fx = −c²GC11ξ (Kalker 1990, Table E.3,
/// `KalkerCoefficients::from_semi_axes`: C11 = 5.204 at b/a = 0.5,
/// ν = 0.28), and the homogeneity of the full-stick problem: the traction
/// is linear in the creepage, so Fx/ξ at ξ = 1e-300 equals Fx/ξ at
/// ξ = 1e-9.
/// Goal: Fx finite, nonzero, within 3 % of −c²GC11ξ (the 64² grid is 1.3 %
/// off, `kalker_linear_coefficients`) and within 1e-6 of the ξ = 1e-9
/// result scaled by 1e-291; |Fy| < 1e-9 |Fx| (0 by symmetry up to
/// rounding), no slip. Before the fix the squares of
/// the ~1e-289 Pa residuals underflowed and Fx came out 0.
/// Grid: 64 × 64.
#[test]
fn tiny_creepage_does_not_underflow() {
    let (a, b, nu) = (8e-3, 4e-3, 0.28);
    let c = case(a, b, 82000.0, 82e9, nu, 64, 64);
    let k = KalkerCoefficients::from_semi_axes(a, b, nu).unwrap();
    let cc2 = a * b;
    let tiny = c.roll(0.3, Creepage::new(1e-300, 0.0, 0.0));
    let small = c.roll(0.3, Creepage::new(1e-9, 0.0, 0.0));
    let linear = -cc2 * 82e9 * k.c11 * 1e-300;
    println!(
        "ξ = 1e-300: Fx {:e} (linear theory {linear:e}), Newton {}, residual {:e}",
        tiny.fx, tiny.iterations, tiny.residual
    );
    assert!(tiny.fx.is_finite() && tiny.fx < 0.0, "Fx = {}", tiny.fx);
    assert!(
        (tiny.fx / linear - 1.0).abs() < 0.03,
        "Fx = {:e}, linear {linear:e}",
        tiny.fx
    );
    let ratio = (tiny.fx / 1e-300) / (small.fx / 1e-9);
    assert!((ratio - 1.0).abs() < 1e-6, "Fx/ξ ratio {ratio}");
    assert!(tiny.fy.abs() < 1e-9 * tiny.fx.abs(), "Fy = {:e}", tiny.fy);
    assert_eq!(tiny.n_slip(), 0);
}

/// subnormal_creepage_gives_finite_forces — ξ = 5e-324 and 1e-320 (issue #14).
///
/// Source: the homogeneity of the full-stick problem (as
/// `tiny_creepage_does_not_underflow`): Fx/ξ is the same at every creepage
/// small enough for full stick, here the ξ = 1e-9 value.
/// Goal: Fx, Fy, Mz and every traction finite (before the fix 1/τ_scale
/// overflowed for a subnormal τ_scale and the forces came out NaN); Fx < 0
/// and ≤ 0 by sign; Fx/ξ within 1 % of the ξ = 1e-9 value where the
/// subnormal Fx still carries enough digits (ξ = 1e-320: Fx ≈ 1e-314 N,
/// about 9 significant bits are lost below 2.2e-308).
/// Grid: 32 × 32.
#[test]
fn subnormal_creepage_gives_finite_forces() {
    let c = case(8e-3, 4e-3, 82000.0, 82e9, 0.28, 32, 32);
    let small = c.roll(0.3, Creepage::new(1e-9, 0.0, 0.0));
    for xi in [5e-324, 1e-320] {
        let t = c.roll(0.3, Creepage::new(xi, 0.0, 0.0));
        assert!(
            t.fx.is_finite() && t.fy.is_finite() && t.mz.is_finite(),
            "ξ = {xi:e}: {} {} {}",
            t.fx,
            t.fy,
            t.mz
        );
        assert!(
            t.tx.iter().chain(&t.ty).all(|v| v.is_finite()),
            "ξ = {xi:e}: a traction is not finite"
        );
        assert!(t.fx <= 0.0, "ξ = {xi:e}: Fx = {:e} opposes the slip", t.fx);
        if xi == 1e-320 {
            let ratio = (t.fx / xi) / (small.fx / 1e-9);
            assert!((ratio - 1.0).abs() < 0.01, "ξ = {xi:e}: Fx/ξ ratio {ratio}");
        }
    }
}

/// options_are_validated — tolerance floor and spin offset.
///
/// Source: the API contract (module docs of `exact::tangential`): the
/// residual floor is ~5e-15, so a tolerance below `MIN_TOLERANCE` = 1e-13
/// is `InvalidOption`; so is a spin offset outside [−1, 1] or NaN. 1e-13
/// itself is accepted and reached.
#[test]
fn options_are_validated() {
    use wheelrail_contact::exact::tangential::MIN_TOLERANCE;
    let c = contact_example(16);
    let cr = Creepage::new(0.0003, -0.000625, 0.625);
    let run = |o: TangentialOptions| solve_rolling(&c.influence, &c.normal.pressure, 0.3, cr, &o);
    let opt = TangentialOptions::default();
    for tolerance in [1e-14, 0.0, f64::NAN] {
        assert!(matches!(
            run(TangentialOptions { tolerance, ..opt }),
            Err(ExactError::InvalidOption { name: "tolerance", .. })
        ));
    }
    for spin_offset in [1.5, -2.0, f64::NAN] {
        assert!(matches!(
            run(TangentialOptions { spin_offset, ..opt }),
            Err(ExactError::InvalidOption {
                name: "spin_offset",
                ..
            })
        ));
    }
    let s = run(TangentialOptions {
        tolerance: MIN_TOLERANCE,
        ..opt
    })
    .unwrap();
    assert!(s.residual <= MIN_TOLERANCE, "residual {}", s.residual);
}
