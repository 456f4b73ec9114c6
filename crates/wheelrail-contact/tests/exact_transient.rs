//! Transient rolling from rest (`exact::transient`) and the penalty
//! "stiffness in stick" (`exact::penalty`) on the half-space.

use wheelrail_contact::creep::{Creepage, EllipticPatch};
use wheelrail_contact::exact::model::Exact;
use wheelrail_contact::exact::tangential::{solve_rolling, TangentialOptions};
use wheelrail_contact::exact::transient::{start, step, TransientOptions};
use wheelrail_contact::exact::{
    solve_normal, Compliance, Grid, HalfSpace, Influence, NormalOptions, NormalTarget, Penalised, RollingState,
};

const LOAD: f64 = 82000.0;

/// CONTACT's Hertzian example ellipse (a = 8, b = 4 mm, N = 82 kN,
/// G = 82 GPa, ν = 0.28) on an n × n grid: grid, gap, influence.
fn patch(n: usize, g: f64) -> (Grid, Vec<f64>, Influence) {
    let m = Exact::new(n, n).unwrap();
    let e = EllipticPatch::new(8e-3, 4e-3, LOAD, 82e9, 0.28).unwrap();
    let (grid, gap) = m.ellipse_gap(&e).unwrap();
    let influence = Influence::new(&grid, &HalfSpace::new(g, 0.28).unwrap());
    (grid, gap, influence)
}

/// Rolls `steps` increments of one element from the pressed state; the
/// force history (distance, Fx) and the last state.
fn roll<C: Compliance + ?Sized>(
    op: &C,
    gap: &[f64],
    mu: f64,
    c: Creepage,
    cells: usize,
    steps: usize,
) -> (Vec<(f64, f64, f64)>, RollingState) {
    let o = TransientOptions::default();
    let mut state = start(op, gap, NormalTarget::Load(LOAD), mu, &o).unwrap();
    let mut history = Vec::new();
    for _ in 0..steps {
        state = step(op, gap, NormalTarget::Load(LOAD), mu, c, cells, &state, &o).unwrap();
        let t = &state.solution.tangential;
        history.push((state.distance, t.fx, t.fy));
    }
    (history, state)
}

/// Rolls increments of one element until Fx and Fy change by less than
/// `tol`·μN over an increment (at most `max` increments).
fn roll_to_steady<C: Compliance + ?Sized>(
    op: &C,
    gap: &[f64],
    mu: f64,
    c: Creepage,
    tol: f64,
    max: usize,
) -> (Vec<(f64, f64, f64)>, RollingState) {
    let o = TransientOptions::default();
    let mut state = start(op, gap, NormalTarget::Load(LOAD), mu, &o).unwrap();
    let mut history: Vec<(f64, f64, f64)> = Vec::new();
    for _ in 0..max {
        state = step(op, gap, NormalTarget::Load(LOAD), mu, c, 1, &state, &o).unwrap();
        let t = &state.solution.tangential;
        let done = history
            .last()
            .is_some_and(|l| (l.1 - t.fx).abs().max((l.2 - t.fy).abs()) <= tol * mu * LOAD);
        history.push((state.distance, t.fx, t.fy));
        if done {
            break;
        }
    }
    (history, state)
}

/// transient_end_equals_steady
///
/// Source: two methods on one discrete problem (module docs of
/// `exact::transient`, "The steady limit"): with increments of one
/// element the transient slip (R1) at a state that no longer changes is
/// dx times the steady-rolling slip (T3), so the history must end on
/// `solve_rolling`'s forces of the same grid, pressure and creepages.
/// The history converges geometrically (about e⁻¹ per half patch length
/// here), so it is rolled until an increment changes Fx and Fy by less
/// than 1e-10 μN, which bounds the remaining distance to the end value
/// well below the goal. Goal: Fx, Fy and Mz within 1e-6 of μN (μN·a for
/// Mz) of the steady solve; the history monotone in |Fx| at
/// constant creepage (longitudinal case); the steady stick/slip split.
/// Grid 24 × 24, μ = 0.3; ξ = 1e-3 (partial slip), and with spin.
#[test]
fn transient_end_equals_steady() {
    let (_, gap, influence) = patch(24, 82e9);
    let mu = 0.3;
    let normal = solve_normal(&influence, &gap, NormalTarget::Load(LOAD), &NormalOptions::default()).unwrap();
    for c in [Creepage::new(1e-3, 0.0, 0.0), Creepage::new(6e-4, -4e-4, 0.6)] {
        let steady = solve_rolling(&influence, &normal.pressure, mu, c, &TangentialOptions::default()).unwrap();
        let (history, end) = roll_to_steady(&influence, &gap, mu, c, 1e-10, 2000);
        assert!(history.len() < 2000, "{c:?}: steady within 2000 increments");
        let t = &end.solution.tangential;
        let mu_n = mu * LOAD;
        for (name, a, b) in [("Fx", t.fx, steady.fx), ("Fy", t.fy, steady.fy)] {
            assert!(
                (a - b).abs() <= 1e-6 * mu_n,
                "{c:?}: {name} transient {a} vs steady {b}"
            );
        }
        assert!(
            (t.mz - steady.mz).abs() <= 1e-6 * mu_n * 8e-3,
            "{c:?}: Mz {} vs {}",
            t.mz,
            steady.mz
        );
        assert_eq!(t.n_slip(), steady.n_slip(), "{c:?}: the same elements slip");
        assert!(steady.n_slip() > 0 && steady.n_stick() > 0, "partial slip");
        if c.eta == 0.0 {
            for w in history.windows(2) {
                assert!(w[1].1.abs() >= w[0].1.abs() * (1.0 - 1e-9), "|Fx| grows: {:?}", w);
            }
            assert!(history[0].1.abs() < 0.5 * steady.fx.abs(), "starts well below steady");
        }
    }
}

/// saturation_and_reversal
///
/// Source: Coulomb's law (|t| = μp on every slipping element, so
/// Σ|t|ΔA = μN in full slip) and the mirror of the creepage (ξ → −ξ flips
/// Fx on a pressure symmetric in y).
/// Goal: at ξ = 0.01 (about three times the creepage of full slip of
/// this patch) every contact element slips within 3 increments of one
/// element and Σ|t|ΔA = μN to 1e-9; |Fx| is then within 5e-4 of μN (the
/// rest is the traction's small y component, which the elastic coupling
/// of x and y turns out of the x direction, ±y symmetric so Fy = 0);
/// −ξ gives −Fx to 1e-9 of μN at every increment.
#[test]
fn saturation_and_reversal() {
    let (_, gap, influence) = patch(16, 82e9);
    let mu = 0.3;
    let mu_n = mu * LOAD;
    let (plus, end) = roll(&influence, &gap, mu, Creepage::new(0.01, 0.0, 0.0), 1, 3);
    let (minus, _) = roll(&influence, &gap, mu, Creepage::new(-0.01, 0.0, 0.0), 1, 3);
    let t = &end.solution.tangential;
    assert_eq!(t.n_stick(), 0, "full slip after 3 increments");
    let grid = *influence.grid();
    let total: f64 = t.tx.iter().zip(&t.ty).map(|(x, y)| x.hypot(*y)).sum::<f64>() * grid.dx * grid.dy;
    assert!((total - mu_n).abs() <= 1e-9 * mu_n, "Σ|t|ΔA = {total} vs μN = {mu_n}");
    for (p, m) in plus.iter().zip(&minus) {
        assert!((p.1 + m.1).abs() <= 1e-9 * mu_n, "reversal: {} vs {}", p.1, m.1);
        assert!(p.1.abs() <= mu_n * (1.0 + 1e-9), "|Fx| ≤ μN: {}", p.1);
    }
    let last = plus.last().unwrap().1;
    assert!(
        (last.abs() - mu_n).abs() <= 5e-4 * mu_n,
        "saturated: |Fx| = {} vs μN = {mu_n}",
        last.abs()
    );
    assert!(last < 0.0, "the force on the wheel opposes its creepage");
}

/// penalty_spring_alone_is_the_closed_form
///
/// Source: closed form of the discrete problem. With bodies ~1e11 times
/// stiffer than steel (G = 8.2e21 Pa), the penalty spring k alone carries
/// the compliance (P1), u = t/k. In full stick the steady slip (T3)
/// vanishes, (u_i − u_(i+1))/dx = −ξ with u = 0 at the first element
/// ahead of the contact, so the element m of a strip counted from its
/// leading element (m = 1, 2, …) carries t = −k ξ m dx, and
/// Fx = −k ξ dx ΔA Σ_strips N(N + 1)/2 over the strips' contact counts N.
/// μ = 1e6 keeps every element in stick. Goal: steady and transient
/// (after 3 patch lengths) Fx equal to the sum to 1e-8 relative, and to
/// each other.
#[test]
fn penalty_spring_alone_is_the_closed_form() {
    let (grid, gap, influence) = patch(20, 8.2e21);
    let k = 1e13; // Pa/m
    let xi = 1e-4;
    let mu = 1e6;
    let op = Penalised::new(&influence, k).unwrap();
    let normal = solve_normal(&op, &gap, NormalTarget::Load(LOAD), &NormalOptions::default()).unwrap();
    let mut sum = 0.0;
    let mut columns = 0;
    for j in 0..grid.ny {
        let n = (0..grid.nx)
            .filter(|&i| normal.pressure[grid.index(i, j)] > 0.0)
            .count() as f64;
        sum += n * (n + 1.0) / 2.0;
        columns = columns.max(n as usize);
    }
    let expected = -k * xi * grid.dx * grid.dx * grid.dy * sum;
    let c = Creepage::new(xi, 0.0, 0.0);
    let steady = solve_rolling(&op, &normal.pressure, mu, c, &TangentialOptions::default()).unwrap();
    assert_eq!(steady.n_slip(), 0, "full stick");
    assert!(
        (steady.fx - expected).abs() <= 1e-8 * expected.abs(),
        "steady {} vs closed form {expected}",
        steady.fx
    );
    let (_, end) = roll(&op, &gap, mu, c, 1, 3 * columns);
    let fx = end.solution.tangential.fx;
    assert!(
        (fx - expected).abs() <= 1e-8 * expected.abs(),
        "transient {fx} vs {expected}"
    );
}

/// penalty_lowers_the_creep_force_monotonically
///
/// Source: a limit and an ordering: a spring in series adds compliance, so
/// the steady creep force at small creepage grows with k toward the
/// exact-constraint value (k → ∞), never above it.
/// Goal: |Fx| strictly increasing over k = 1e11 … 1e17 Pa/m, below the
/// exact value, and within 1e-4 of it at 1e17.
#[test]
fn penalty_lowers_the_creep_force_monotonically() {
    let (_, gap, influence) = patch(16, 82e9);
    let normal = solve_normal(&influence, &gap, NormalTarget::Load(LOAD), &NormalOptions::default()).unwrap();
    let c = Creepage::new(5e-4, 0.0, 0.0);
    let o = TangentialOptions::default();
    let exact = solve_rolling(&influence, &normal.pressure, 0.3, c, &o).unwrap().fx;
    let mut last = 0.0;
    for k in [1e11, 1e12, 1e13, 1e14, 1e15, 1e17] {
        let op = Penalised::new(&influence, k).unwrap();
        let fx = solve_rolling(&op, &normal.pressure, 0.3, c, &o).unwrap().fx;
        assert!(
            fx.abs() > last && fx.abs() < exact.abs(),
            "k = {k}: |Fx| {} (exact {})",
            fx.abs(),
            exact.abs()
        );
        last = fx.abs();
    }
    assert!(
        (last - exact.abs()) <= 1e-4 * exact.abs(),
        "k = 1e17: {last} vs {}",
        exact.abs()
    );
    assert!(Penalised::new(&influence, 0.0).is_err());
    assert!(Penalised::new(&influence, f64::INFINITY).is_err());
}

/// transient_input_errors
///
/// Source: the documented errors of `transient::step`.
#[test]
fn transient_input_errors() {
    let (grid, gap, influence) = patch(16, 82e9);
    let o = TransientOptions::default();
    let s = start(&influence, &gap, NormalTarget::Load(LOAD), 0.3, &o).unwrap();
    let c = Creepage::new(1e-3, 0.0, 0.0);
    let at = NormalTarget::Load(LOAD);
    assert!(step(&influence, &gap, at, 0.3, c, 0, &s, &o).is_err(), "0 cells");
    assert!(step(&influence, &gap, at, 0.3, c, grid.nx, &s, &o).is_err(), "nx cells");
    assert!(step(&influence, &gap, at, 0.3, Creepage::new(f64::NAN, 0.0, 0.0), 1, &s, &o).is_err());
    // the contact reaches into the last 5 columns: their material came from outside the grid
    let err = step(&influence, &gap, at, 0.3, c, 5, &s, &o).unwrap_err();
    assert!(err.to_string().contains("grid edge"), "{err}");
}
