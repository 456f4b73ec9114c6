//! exact_normal — the normal contact problem of the half-space BEM.
//!
//! Source: the exact Hertz solution (`wheelrail_contact::hertz`, Carlson
//! elliptic integrals, independent of the BEM) for the quadratic gap; Moas
//! 1987 §4.4 Example #1 (R1 = 16.5 in, R'2 = 10 in, P = 3500 lbf, steel
//! E = 30e6 psi, ν = 0.3) and §4.5 Example #2 (R'1 = ∞ for y < 0, 14 in for
//! y > 0); mirror symmetry; the complementarity conditions themselves.
//! Goal: p0, semi-axes (load-weighted second moments, ∫x² p / ∫p = a²/5 for
//! the Hertz pressure), approach and load converge to Hertz with refinement;
//! the non-Hertzian Example #2 satisfies equilibrium and contact conditions.
//! Mesh: m elements per semi-axis (the Hertz edge on element centres along
//! the axes), n = 2(m + m/3) + 1 elements per side, m = 3, 6, 12.
//! Boundary conditions: none (half-space). Run with `--nocapture` to see
//! the measured errors.

use wheelrail_contact::exact::{
    gap, solve_normal, ExactError, Grid, HalfSpace, Influence, NormalOptions, NormalSolution, NormalTarget, Product,
};
use wheelrail_contact::hertz::{hertz_ellipse, HertzEllipse, HertzGeometry};
use wheelrail_contact::literature::{
    MOAS_EX2_LOAD, MOAS_EX2_R1, MOAS_EX2_R1P_NEGATIVE_Y, MOAS_EX2_R1P_POSITIVE_Y, MOAS_EX2_R2P,
};
use wheelrail_core::{units, Material, MaterialPair};

const INCH: f64 = 0.0254;

fn steel() -> MaterialPair {
    MaterialPair::same(Material::steel_thesis())
}

fn load() -> f64 {
    3500.0 * units::LBF // Moas 1987, §4.4: P = 3500 lbf
}

fn hertz(a_coef: f64, b_coef: f64) -> HertzEllipse {
    hertz_ellipse(&HertzGeometry::new(a_coef, b_coef), load(), steel().contact_modulus()).unwrap()
}

/// Grid with m elements per Hertz semi-axis and m/3 elements of margin.
fn hertz_grid(h: &HertzEllipse, m: usize) -> Grid {
    let n = 2 * (m + m / 3) + 1;
    let f = n as f64 / (2.0 * m as f64);
    Grid::new(n, n, -f * h.a, f * h.a, -f * h.b, f * h.b).unwrap()
}

/// Load-weighted semi-axes sqrt(5 ∫x²p/∫p), sqrt(5 ∫y²p/∫p) about the pressure centroid.
fn moment_semi_axes(grid: &Grid, p: &[f64]) -> (f64, f64) {
    let (mut s, mut sx, mut sy, mut sxx, mut syy) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for j in 0..grid.ny {
        for i in 0..grid.nx {
            let (x, y, pk) = (grid.x(i), grid.y(j), p[grid.index(i, j)]);
            s += pk;
            sx += pk * x;
            sy += pk * y;
            sxx += pk * x * x;
            syy += pk * y * y;
        }
    }
    let (cx, cy) = (sx / s, sy / s);
    ((5.0 * (sxx / s - cx * cx)).sqrt(), (5.0 * (syy / s - cy * cy)).sqrt())
}

/// Relative errors (p0, a, b, approach) of a solve against Hertz.
fn errors(grid: &Grid, s: &NormalSolution, h: &HertzEllipse) -> [f64; 4] {
    let (a, b) = moment_semi_axes(grid, &s.pressure);
    [
        s.p_max / h.p0 - 1.0,
        a / h.a - 1.0,
        b / h.b - 1.0,
        s.approach / h.approach - 1.0,
    ]
}

/// Least-squares slope of log|err| against log(element size).
fn rate(sizes: &[f64], errs: &[f64]) -> f64 {
    let xs: Vec<f64> = sizes.iter().map(|v| v.ln()).collect();
    let ys: Vec<f64> = errs.iter().map(|v| v.abs().ln()).collect();
    let n = xs.len() as f64;
    let (mx, my) = (xs.iter().sum::<f64>() / n, ys.iter().sum::<f64>() / n);
    let sxy: f64 = xs.iter().zip(&ys).map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = xs.iter().map(|x| (x - mx) * (x - mx)).sum();
    sxy / sxx
}

/// Deformed distance e = h − δ + A p of a solution.
fn deformed_distance(inf: &Influence, gap: &[f64], s: &NormalSolution) -> Vec<f64> {
    let mut u = vec![0.0; gap.len()];
    inf.normal(&s.pressure, &mut u);
    gap.iter().zip(&u).map(|(h, u)| h - s.approach + u).collect()
}

fn solve(grid: &Grid, g: &[f64], target: NormalTarget) -> (Influence, NormalSolution) {
    let inf = Influence::new(grid, &HalfSpace::from_materials(&steel()));
    let s = solve_normal(&inf, g, target, &NormalOptions::default()).unwrap();
    (inf, s)
}

/// Refinement study against exact Hertz for a gap (A, B): m = 3, 6, 12
/// elements per semi-axis. Returns the errors per grid and the element sizes dx.
fn refinement(a_coef: f64, b_coef: f64) -> (Vec<[f64; 4]>, Vec<f64>, Vec<NormalSolution>) {
    let h = hertz(a_coef, b_coef);
    let (mut errs, mut sizes, mut sols) = (Vec::new(), Vec::new(), Vec::new());
    for m in [3, 6, 12] {
        let grid = hertz_grid(&h, m);
        let g = gap::hertz(&grid, a_coef, b_coef);
        let (_, s) = solve(&grid, &g, NormalTarget::Load(load()));
        let e = errors(&grid, &s, &h);
        println!(
            "A/B = {:.3}, {}×{}: p0 {:+.3e}, a {:+.3e}, b {:+.3e}, δ {:+.3e}, N {:+.1e}, {} iterations, residual {:.1e}",
            a_coef / b_coef,
            grid.nx,
            grid.ny,
            e[0],
            e[1],
            e[2],
            e[3],
            s.load / load() - 1.0,
            s.iterations,
            s.residual
        );
        errs.push(e);
        sizes.push(grid.dx);
        sols.push(s);
    }
    (errs, sizes, sols)
}

/// Checks shared by the Hertz refinement tests: the load is the target to
/// rounding, p0 and the semi-axes converge (errors fall on every refinement,
/// fitted rate ≥ 1.5 over the three grids), and on the finest grid
/// (12 elements per semi-axis) p0 is within 1 %, the semi-axes and the
/// approach within 0.5 %.
fn check_refinement(a_coef: f64, b_coef: f64) {
    let (errs, sizes, sols) = refinement(a_coef, b_coef);
    for s in &sols {
        assert!((s.load / load() - 1.0).abs() < 1e-12, "load {} vs {}", s.load, load());
        assert!(s.pressure.iter().all(|&p| p >= 0.0));
    }
    for c in 0..3 {
        let e: Vec<f64> = errs.iter().map(|e| e[c]).collect();
        assert!(
            e[1].abs() < e[0].abs() && e[2].abs() < e[1].abs(),
            "component {c} not converging: {e:?}"
        );
        let r = rate(&sizes, &e);
        println!(
            "A/B = {:.3}: fitted rate of component {c} (p0, a, b) = {r:.2}",
            a_coef / b_coef
        );
        assert!(r >= 1.5, "rate {r} for component {c}: {e:?}");
    }
    let fine = errs[2];
    assert!(fine[0].abs() < 0.01, "p0 error {}", fine[0]);
    assert!(
        fine[1].abs() < 0.005 && fine[2].abs() < 0.005,
        "semi-axes errors {fine:?}"
    );
    assert!(fine[3].abs() < 0.005, "approach error {}", fine[3]);
}

/// moas1987_example1 as a BEM problem: A = 1/(2·16.5 in), B = 1/(2·10 in),
/// P = 3500 lbf, steel 30e6 psi (B/A = 1.65). Expected: exact Hertz.
#[test]
fn moas1987_example1_converges_to_hertz() {
    check_refinement(0.5 / (16.5 * INCH), 0.5 / (10.0 * INCH));
}

/// Circular contact, A = B = 1 1/m. Expected: exact Hertz.
#[test]
fn hertz_circle_converges() {
    check_refinement(1.0, 1.0);
}

/// Ellipse with A/B = 3 (a/b ≈ 0.48). Expected: exact Hertz.
#[test]
fn hertz_ellipse_a_over_b_3_converges() {
    check_refinement(3.0, 1.0);
}

/// A second route: prescribe the Hertz approach δ instead of the load.
/// Expected: the Hertz load N (and p0) for that δ, within 1 % on a grid of
/// 8 elements per semi-axis (δ ∝ N^{2/3}, so a 1 % load error is a 0.7 %
/// approach error); the complementarity residual below the tolerance.
#[test]
fn approach_control_gives_hertz_load() {
    let (ac, bc) = (0.5 / (16.5 * INCH), 0.5 / (10.0 * INCH));
    let h = hertz(ac, bc);
    let grid = hertz_grid(&h, 8);
    let g = gap::hertz(&grid, ac, bc);
    let (_, s) = solve(&grid, &g, NormalTarget::Approach(h.approach));
    println!(
        "approach control: N {:+.3e}, p0 {:+.3e}, {} iterations",
        s.load / load() - 1.0,
        s.p_max / h.p0 - 1.0,
        s.iterations
    );
    assert!(
        (s.load / load() - 1.0).abs() < 0.01,
        "load {} vs Hertz {}",
        s.load,
        load()
    );
    assert!((s.p_max / h.p0 - 1.0).abs() < 0.01);
    assert!(s.residual <= NormalOptions::default().tolerance);
    assert_eq!(s.approach, h.approach);
}

/// Expected: the mirror image y → −y of the gap gives the mirror image of
/// the pressure (and the same approach and load), to 1e-8 of p_max; on the
/// Example #2 gap (which has no symmetry in y of its own).
#[test]
fn mirror_symmetry() {
    let h = hertz(0.5 / (16.5 * INCH), 0.5 / (10.0 * INCH));
    let grid = Grid::new(15, 16, -1.4 * h.a, 1.4 * h.a, -1.5 * h.b, 1.5 * h.b).unwrap();
    let (r1, r1p, r2p) = (16.5 * INCH, 14.0 * INCH, 10.0 * INCH);
    let g1 = gap::moas_example2(&grid, r1, f64::INFINITY, r1p, r2p);
    let g2 = gap::moas_example2(&grid, r1, r1p, f64::INFINITY, r2p);
    let (_, s1) = solve(&grid, &g1, NormalTarget::Load(load()));
    let (_, s2) = solve(&grid, &g2, NormalTarget::Load(load()));
    for j in 0..grid.ny {
        for i in 0..grid.nx {
            let (p1, p2) = (
                s1.pressure[grid.index(i, j)],
                s2.pressure[grid.index(i, grid.ny - 1 - j)],
            );
            assert!((p1 - p2).abs() < 1e-8 * s1.p_max, "({i}, {j}): {p1} vs mirrored {p2}");
        }
    }
    assert!((s1.approach / s2.approach - 1.0).abs() < 1e-8);
}

/// moas1987_example2: R1 = 16.5 in; R'1 = ∞ for y < 0, 14 in for y > 0;
/// R'2 = 10 in; P = 3500 lbf (Moas 1987, §4.5). No closed form; expected:
/// equilibrium (ΔA Σp = P to rounding), p ≥ 0, no penetration
/// (e ≥ −1e-9 max u everywhere), e = 0 on the contact set, the patch off the
/// grid edge, and — the larger lateral curvature on y > 0 closes the gap
/// faster — a patch narrower on the y > 0 side than on the y < 0 side;
/// the y < 0 half-width wider than the Hertz b of the curved half's
/// curvature, the y > 0 half-width narrower than the Hertz b of the flat
/// half's (Example #1): each half lies between the two Hertz patches.
#[test]
fn moas1987_example2_contact_conditions() {
    let (r1, r1p, r2p) = (MOAS_EX2_R1, MOAS_EX2_R1P_POSITIVE_Y, MOAS_EX2_R2P);
    assert_eq!(MOAS_EX2_LOAD, load());
    let h_flat = hertz(0.5 / r1, 0.5 / r2p); // the y < 0 half: Example #1
    let h_curved = hertz(0.5 / r1, 0.5 * (1.0 / r1p + 1.0 / r2p)); // the y > 0 half
    let grid = Grid::new(25, 25, -1.4 * h_flat.a, 1.4 * h_flat.a, -1.4 * h_flat.b, 1.4 * h_flat.b).unwrap();
    let g = gap::moas_example2(&grid, r1, MOAS_EX2_R1P_NEGATIVE_Y, r1p, r2p);
    let (inf, s) = solve(&grid, &g, NormalTarget::Load(MOAS_EX2_LOAD));
    assert!((s.load / load() - 1.0).abs() < 1e-12);
    assert!(s.pressure.iter().all(|&p| p >= 0.0));
    let e = deformed_distance(&inf, &g, &s);
    let mut u = vec![0.0; g.len()];
    inf.normal(&s.pressure, &mut u);
    let u_max = u.iter().cloned().fold(0.0, f64::max);
    for (k, (&ek, &pk)) in e.iter().zip(&s.pressure).enumerate() {
        assert!(ek >= -1e-9 * u_max, "penetration {ek} m at element {k}");
        if pk > 0.0 {
            assert!(ek.abs() <= 1e-9 * u_max, "gap {ek} m under pressure at element {k}");
        }
    }
    // lateral extent of the contact set on each side (element edges)
    let (mut y_lo, mut y_hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for j in 0..grid.ny {
        for i in 0..grid.nx {
            if s.pressure[grid.index(i, j)] > 0.0 {
                y_lo = y_lo.min(grid.y(j) - 0.5 * grid.dy);
                y_hi = y_hi.max(grid.y(j) + 0.5 * grid.dy);
            }
        }
    }
    println!(
        "Example #2: y ∈ [{:.4}, {:.4}] in, Hertz b of the halves {:.4} / {:.4} in, p_max {:.1} ksi, \
         area {:.4} in², {} iterations",
        y_lo / INCH,
        y_hi / INCH,
        h_flat.b / INCH,
        h_curved.b / INCH,
        s.p_max / (1e3 * units::PSI),
        s.area / (INCH * INCH),
        s.iterations
    );
    assert!(y_hi < -y_lo, "patch not narrower on y > 0: y ∈ [{y_lo}, {y_hi}]");
    assert!(
        -y_lo > h_curved.b,
        "y < 0 half-width {} m, Hertz b of the curved half {} m",
        -y_lo,
        h_curved.b
    );
    assert!(
        y_hi < h_flat.b,
        "y > 0 half-width {y_hi} m, Hertz b of the flat half {} m",
        h_flat.b
    );
}

/// Expected: FFT and direct products give the same solution (same linear
/// algebra; differences are rounding), pressure to 1e-9 of p_max.
#[test]
fn fft_and_direct_solutions_agree() {
    let h = hertz(1.0, 2.0);
    let grid = hertz_grid(&h, 6);
    let g = gap::hertz(&grid, 1.0, 2.0);
    let body = HalfSpace::from_materials(&steel());
    let opts = NormalOptions::default();
    let sd = solve_normal(
        &Influence::with_product(&grid, &body, Product::Direct),
        &g,
        NormalTarget::Load(load()),
        &opts,
    )
    .unwrap();
    let sf = solve_normal(
        &Influence::with_product(&grid, &body, Product::Fft),
        &g,
        NormalTarget::Load(load()),
        &opts,
    )
    .unwrap();
    let d = sd
        .pressure
        .iter()
        .zip(&sf.pressure)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    assert!(d < 1e-9 * sd.p_max, "max difference {d} Pa");
}

/// Expected: the typed errors of the solver's contract.
#[test]
fn errors_on_bad_input() {
    let h = hertz(1.0, 1.0);
    let grid = hertz_grid(&h, 3);
    let inf = Influence::new(&grid, &HalfSpace::from_materials(&steel()));
    let g = gap::hertz(&grid, 1.0, 1.0);
    let o = NormalOptions::default();
    let n = grid.len();
    assert!(matches!(
        solve_normal(&inf, &g[1..], NormalTarget::Load(1.0), &o),
        Err(ExactError::LengthMismatch { expected, got }) if expected == n && got == n - 1
    ));
    let mut bad = g.clone();
    bad[5] = f64::NAN;
    assert!(matches!(
        solve_normal(&inf, &bad, NormalTarget::Load(1.0), &o),
        Err(ExactError::NonFiniteInput { index: 5, .. })
    ));
    assert!(matches!(
        solve_normal(&inf, &g, NormalTarget::Load(f64::INFINITY), &o),
        Err(ExactError::NonFiniteInput { .. })
    ));
    assert!(matches!(
        solve_normal(&inf, &g, NormalTarget::Load(0.0), &o),
        Err(ExactError::NonPositiveLoad { .. })
    ));
    let shifted: Vec<f64> = g.iter().map(|v| v + 1e-6).collect();
    assert!(matches!(
        solve_normal(&inf, &shifted, NormalTarget::Approach(0.5e-6), &o),
        Err(ExactError::NoContact { .. })
    ));
    // exactly the iterations a solve needs are enough; one fewer is not
    let k = solve_normal(&inf, &g, NormalTarget::Load(load()), &o)
        .unwrap()
        .iterations;
    let exact = NormalOptions { max_iterations: k, ..o };
    assert_eq!(
        solve_normal(&inf, &g, NormalTarget::Load(load()), &exact)
            .unwrap()
            .iterations,
        k
    );
    let fewer = NormalOptions {
        max_iterations: k - 1,
        ..o
    };
    assert!(matches!(
        solve_normal(&inf, &g, NormalTarget::Load(load()), &fewer),
        Err(ExactError::NotConverged { iterations, residual, .. }) if iterations == k - 1 && residual > o.tolerance
    ));
    let one = NormalOptions { max_iterations: 1, ..o };
    assert!(matches!(
        solve_normal(&inf, &g, NormalTarget::Load(load()), &one),
        Err(ExactError::NotConverged { iterations: 1, .. })
    ));
    let zero_tol = NormalOptions { tolerance: 0.0, ..o };
    assert!(matches!(
        solve_normal(&inf, &g, NormalTarget::Load(load()), &zero_tol),
        Err(ExactError::InvalidOption { .. })
    ));
    // a potential area of ±0.8 a cuts the Hertz patch: contact at the edge
    let small = Grid::new(9, 9, -0.8 * h.a, 0.8 * h.a, -0.8 * h.b, 0.8 * h.b).unwrap();
    let inf = Influence::new(&small, &HalfSpace::from_materials(&steel()));
    let g = gap::hertz(&small, 1.0, 1.0);
    assert!(matches!(
        solve_normal(&inf, &g, NormalTarget::Load(load()), &o),
        Err(ExactError::ContactAtGridEdge { n_edge, .. }) if n_edge == 32
    ));
    let allow = NormalOptions {
        allow_edge_contact: true,
        ..o
    };
    let s = solve_normal(&inf, &g, NormalTarget::Load(load()), &allow).unwrap();
    assert_eq!(s.n_contact, small.len());
    // Hertz p0 for the area A = π a² at the same load is exceeded when the patch is confined
    assert!(s.p_max > h.p0);
}

/// Expected: gap functions at element centres equal the closed forms.
#[test]
fn gap_functions() {
    let grid = Grid::new(4, 3, -2.0, 2.0, -1.5, 1.5).unwrap();
    let h = gap::hertz(&grid, 2.0, 3.0);
    assert_eq!(h[grid.index(0, 0)], 2.0 * 1.5 * 1.5 + 3.0 * 1.0); // x = −1.5, y = −1
    let e2 = gap::moas_example2(&grid, 2.0, f64::INFINITY, 4.0, 1.0);
    assert_eq!(e2[grid.index(3, 0)], 1.5 * 1.5 / 4.0 + 0.5 * (0.0 + 1.0)); // y = −1: flat body 1
    assert_eq!(e2[grid.index(3, 2)], 1.5 * 1.5 / 4.0 + 0.5 * (0.25 + 1.0)); // y = +1: R'1 = 4
    let s = gap::sampled(&grid, |x, y| x - 10.0 * y);
    assert_eq!(s[grid.index(1, 2)], -0.5 - 10.0);
    assert!(Grid::new(0, 3, 0.0, 1.0, 0.0, 1.0).is_err());
    assert!(Grid::new(3, 3, 1.0, 1.0, 0.0, 1.0).is_err());
    assert!(Grid::new(3, 3, 0.0, f64::NAN, 0.0, 1.0).is_err());
}
