//! The compliance seam of the exact solvers (`exact::compliance`,
//! `exact::coupled`): the solvers on an explicit dense operator against the
//! FFT half-space, on operators that are not translation invariant, and on
//! a coupled operator against a direct dense LU solve of the linear
//! full-stick problem.
//!
//! Independent references: the dense operator is filled from the closed
//! form influence coefficients (`Influence::coefficient`, not the FFT
//! products); residuals are recomputed here by dense matrix–vector products;
//! the coupled full-stick problem is solved a second way by faer's LU.

use wheelrail_contact::creep::Creepage;
use wheelrail_contact::exact::coupled::{solve_coupled, CoupledOptions};
use wheelrail_contact::exact::gap;
use wheelrail_contact::exact::model::hertz_gap_coefficients;
use wheelrail_contact::exact::normal::{solve_normal, NormalOptions, NormalSolution, NormalTarget};
use wheelrail_contact::exact::tangential::{
    solve_rolling, solve_shift, ElementState, RigidShift, TangentialOptions, TangentialProblem, TangentialSolution,
};
use wheelrail_contact::exact::{Compliance, Component, DenseCompliance, ExactError, Grid, HalfSpace, Influence};

const G: f64 = 82e9;
const NU: f64 = 0.28;

/// The dense n × n, 2n × 2n blocks of the half-space from the closed-form
/// coefficients (one evaluation per offset, then placed by offset).
fn halfspace_blocks(inf: &Influence) -> (Vec<f64>, Vec<f64>) {
    let g = *inf.grid();
    let (nx, ny, n) = (g.nx as isize, g.ny as isize, g.len());
    let kx = 2 * nx - 1;
    let table = |c| -> Vec<f64> {
        let mut t = Vec::new();
        for dj in -(ny - 1)..ny {
            for di in -(nx - 1)..nx {
                t.push(inf.coefficient(c, di, dj));
            }
        }
        t
    };
    let [tn, txx, txy, tyy] = [Component::Normal, Component::Xx, Component::Xy, Component::Yy].map(table);
    let (mut nn, mut tt) = (vec![0.0; n * n], vec![0.0; 4 * n * n]);
    for k in 0..n {
        for l in 0..n {
            let di = (k % g.nx) as isize - (l % g.nx) as isize;
            let dj = (k / g.nx) as isize - (l / g.nx) as isize;
            let o = ((di + nx - 1) + kx * (dj + ny - 1)) as usize;
            nn[k * n + l] = tn[o];
            tt[2 * k * 2 * n + 2 * l] = txx[o];
            tt[2 * k * 2 * n + 2 * l + 1] = txy[o];
            tt[(2 * k + 1) * 2 * n + 2 * l] = txy[o];
            tt[(2 * k + 1) * 2 * n + 2 * l + 1] = tyy[o];
        }
    }
    (nn, tt)
}

/// A Hertzian case (a = 6 mm, b = 4 mm, N = 80 kN) on nx × ny elements
/// over 1.1 × the ellipse's box: grid, FFT influence, gap.
fn hertz_case(nx: usize, ny: usize) -> (Grid, Influence, Vec<f64>) {
    let (a, b, n) = (6e-3, 4e-3, 80e3);
    let grid = Grid::new(nx, ny, -1.1 * a, 1.1 * a, -1.1 * b, 1.1 * b).unwrap();
    let inf = Influence::new(&grid, &HalfSpace::new(G, NU).unwrap());
    assert!(inf.uses_fft());
    let (ca, cb) = hertz_gap_coefficients(a, b, n, G, NU);
    (grid, inf, gap::hertz(&grid, ca, cb))
}

const LOAD: f64 = 80e3;

fn tight_normal() -> NormalOptions {
    NormalOptions {
        tolerance: 1e-13,
        ..Default::default()
    }
}

fn tight_tangential() -> TangentialOptions {
    TangentialOptions {
        tolerance: 1e-12,
        ..Default::default()
    }
}

fn max_rel(a: &[f64], b: &[f64]) -> f64 {
    let scale = a.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    a.iter().zip(b).fold(0.0_f64, |m, (x, y)| m.max((x - y).abs())) / scale
}

fn compare_tangential(a: &TangentialSolution, b: &TangentialSolution) -> f64 {
    let tx = max_rel(&a.tx, &b.tx);
    let ty = max_rel(&a.ty, &b.ty);
    let f = ((a.fx - b.fx).hypot(a.fy - b.fy)) / a.fx.hypot(a.fy);
    assert_eq!(a.state, b.state, "stick/slip states differ");
    tx.max(ty).max(f)
}

/// dense_halfspace_normal_matches_fft — Source: the same discrete problem
/// by two products (closed-form dense matrix vs FFT convolution of the
/// kernel). Goal: pressures, approach and area to round-off (1e-10).
/// Grid: 24 × 24, Hertz ellipse a = 6, b = 4 mm, N = 80 kN, G = 82 GPa, ν = 0.28.
#[test]
fn dense_halfspace_normal_matches_fft() {
    let (grid, inf, h) = hertz_case(24, 24);
    let (nn, tt) = halfspace_blocks(&inf);
    let dense = DenseCompliance::from_blocks(grid, nn, tt, None).unwrap();
    let o = tight_normal();
    let fft = solve_normal(&inf, &h, NormalTarget::Load(LOAD), &o).unwrap();
    let den = solve_normal(&dense, &h, NormalTarget::Load(LOAD), &o).unwrap();
    let dp = max_rel(&fft.pressure, &den.pressure);
    let dd = (fft.approach - den.approach).abs() / fft.approach;
    println!(
        "normal 24x24: |Δp|/p_max = {dp:.2e}, Δδ/δ = {dd:.2e}, {} vs {} contact elements, CG {} vs {}",
        fft.n_contact, den.n_contact, fft.iterations, den.iterations
    );
    assert_eq!(fft.n_contact, den.n_contact);
    assert_eq!(fft.area, den.area);
    assert!(dp < 1e-10 && dd < 1e-10);
    // through a trait object too
    let dyn_op: &dyn Compliance = &dense;
    let via_dyn = solve_normal(dyn_op, &h, NormalTarget::Load(LOAD), &o).unwrap();
    assert_eq!(via_dyn, den);
}

/// The normal solution of the Hertz case on the FFT half-space (for the
/// tangential comparisons: both operators get the same pressure).
fn hertz_pressure(inf: &Influence, h: &[f64]) -> NormalSolution {
    solve_normal(inf, h, NormalTarget::Load(LOAD), &tight_normal()).unwrap()
}

/// dense_halfspace_rolling_with_spin_matches_fft — Source: as above, for
/// steady rolling (the preconditioner's blocks asked per element pair of
/// the dense matrix vs the Toeplitz kernels). Goal: tractions, forces,
/// stick/slip states to 1e-10. Grid 24 × 24 (below the nested start's 32);
/// μ = 0.3, ξ = 2e-4, η = −6.25e-4, φ = 0.625 1/m: partial slip with spin.
#[test]
fn dense_halfspace_rolling_with_spin_matches_fft() {
    let (grid, inf, h) = hertz_case(24, 24);
    let (nn, tt) = halfspace_blocks(&inf);
    let dense = DenseCompliance::from_blocks(grid, nn, tt, None).unwrap();
    let normal = hertz_pressure(&inf, &h);
    let c = Creepage::new(2e-4, -6.25e-4, 0.625);
    let o = tight_tangential();
    let fft = solve_rolling(&inf, &normal.pressure, 0.3, c, &o).unwrap();
    let den = solve_rolling(&dense, &normal.pressure, 0.3, c, &o).unwrap();
    let d = compare_tangential(&fft, &den);
    println!(
        "rolling 24x24: rel diff {d:.2e}; {} stick, {} slip; Newton {} vs {}, GMRES {} vs {}",
        fft.n_stick(),
        fft.n_slip(),
        fft.iterations,
        den.iterations,
        fft.linear_iterations,
        den.linear_iterations
    );
    assert!(fft.n_stick() > 0 && fft.n_slip() > 0);
    assert!(d < 1e-10, "{d:e}");
}

/// dense_halfspace_shift_matches_fft — as above for the transient shift
/// (sx = 2 µm, sy = −1 µm, θ = 2e-4 rad, μ = 0.3): partial slip.
#[test]
fn dense_halfspace_shift_matches_fft() {
    let (grid, inf, h) = hertz_case(24, 24);
    let (nn, tt) = halfspace_blocks(&inf);
    let dense = DenseCompliance::from_blocks(grid, nn, tt, None).unwrap();
    let normal = hertz_pressure(&inf, &h);
    let s = RigidShift {
        sx: 2e-6,
        sy: -1e-6,
        rotation: 2e-4,
    };
    let o = tight_tangential();
    let fft = solve_shift(&inf, &normal.pressure, 0.3, s, &o).unwrap();
    let den = solve_shift(&dense, &normal.pressure, 0.3, s, &o).unwrap();
    let d = compare_tangential(&fft, &den);
    println!(
        "shift 24x24: rel diff {d:.2e}; {} stick, {} slip",
        fft.n_stick(),
        fft.n_slip()
    );
    assert!(fft.n_stick() > 0 && fft.n_slip() > 0);
    assert!(d < 1e-10, "{d:e}");
}

/// dense_from_operator_nested_start — the dense matrix read off the FFT
/// products (`DenseCompliance::from_operator`) on a 32 × 32 grid, where the
/// nested start is used: the dense operator coarsens by aggregation, the
/// half-space by rebuilding, so the starts differ and the converged
/// tractions agree to the solver tolerance (1e-12 → 1e-9 here), not to
/// round-off. Also: the matrix read off the products equals the
/// closed-form one to round-off.
#[test]
fn dense_from_operator_nested_start() {
    let (grid, inf, h) = hertz_case(32, 32);
    let dense = DenseCompliance::from_operator(&inf);
    let (nn, tt) = halfspace_blocks(&inf);
    assert!(max_rel(&nn, dense.nn()) < 1e-12 && max_rel(&tt, dense.tt()) < 1e-12);
    assert!(!dense.coupled() && dense.coarsen().is_some());
    assert_eq!(*dense.grid(), grid);
    let normal = hertz_pressure(&inf, &h);
    let c = Creepage::new(2e-4, -6.25e-4, 0.625);
    let o = tight_tangential();
    let fft = solve_rolling(&inf, &normal.pressure, 0.3, c, &o).unwrap();
    let den = solve_rolling(&dense, &normal.pressure, 0.3, c, &o).unwrap();
    let d = compare_tangential(&fft, &den);
    println!("rolling 32x32 nested: rel diff {d:.2e}");
    assert!(d < 1e-9, "{d:e}");
}

/// A·s_k s_l: the half-space blocks scaled by a smooth positive factor per
/// element (symmetric, positive definite, not translation invariant).
fn scaled(grid: &Grid, nn: &[f64], tt: &[f64], factor: impl Fn(f64, f64) -> f64) -> DenseCompliance {
    let n = grid.len();
    let s: Vec<f64> = (0..n)
        .map(|k| factor(grid.x(k % grid.nx), grid.y(k / grid.nx)))
        .collect();
    let nn = (0..n * n).map(|q| nn[q] * s[q / n] * s[q % n]).collect();
    let tt = (0..4 * n * n)
        .map(|q| tt[q] * s[q / (2 * n) / 2] * s[(q % (2 * n)) / 2])
        .collect();
    DenseCompliance::from_blocks(*grid, nn, tt, None).unwrap()
}

/// non_invariant_operator_satisfies_contact_and_friction_laws — Source:
/// the discrete contact conditions themselves, recomputed here by dense
/// products. Operator: the half-space scaled by s(x, y) = 1 + 0.3 x/a +
/// 0.2 y/b (elements k, l: A_kl s_k s_l), stiffer on one side. Goal: normal
/// complementarity ≤ 1e-9 of u_max, equilibrium ΔA Σ p = N to 1e-12;
/// rolling: |t| ≤ μp, slip ≤ 1e-7 of max|w| where stick, t ∥ −s with
/// |t| = μp where slip.
#[test]
fn non_invariant_operator_satisfies_contact_and_friction_laws() {
    let (grid, inf, h) = hertz_case(24, 24);
    let (nn, tt) = halfspace_blocks(&inf);
    let op = scaled(&grid, &nn, &tt, |x, y| 1.0 + 0.3 * x / 6e-3 + 0.2 * y / 4e-3);
    let normal = solve_normal(&op, &h, NormalTarget::Load(LOAD), &NormalOptions::default()).unwrap();
    let n = grid.len();
    let mut u = vec![0.0; n];
    for (k, uk) in u.iter_mut().enumerate() {
        *uk = (0..n).map(|l| op.nn()[k * n + l] * normal.pressure[l]).sum();
    }
    let u_max = u.iter().fold(0.0_f64, |m, v| m.max(*v));
    let mut err = 0.0_f64;
    for k in 0..n {
        let e = h[k] - normal.approach + u[k];
        err = err.max(if normal.pressure[k] > 0.0 {
            e.abs()
        } else {
            (-e).max(0.0)
        });
    }
    let load = grid.element_area() * normal.pressure.iter().sum::<f64>();
    println!(
        "non-invariant normal: complementarity {:.2e}, load error {:.2e}",
        err / u_max,
        (load / LOAD - 1.0).abs()
    );
    assert!(err / u_max < 1e-9);
    assert!((load / LOAD - 1.0).abs() < 1e-12);
    // the pressure is no longer symmetric in x: the stiffer side carries less
    let (mut left, mut right) = (0.0, 0.0);
    for k in 0..n {
        if grid.x(k % grid.nx) < 0.0 {
            left += normal.pressure[k];
        } else {
            right += normal.pressure[k];
        }
    }
    assert!(left > 1.05 * right, "left {left:e}, right {right:e}");

    let (mu, c) = (0.3, Creepage::new(2e-4, -6.25e-4, 0.625));
    let t = solve_rolling(&op, &normal.pressure, mu, c, &TangentialOptions::default()).unwrap();
    let mut ux = vec![0.0; n];
    let mut uy = vec![0.0; n];
    for k in 0..n {
        for l in 0..n {
            let row = |a: usize| &op.tt()[(2 * k + a) * 2 * n..][..2 * n];
            ux[k] += row(0)[2 * l] * t.tx[l] + row(0)[2 * l + 1] * t.ty[l];
            uy[k] += row(1)[2 * l] * t.tx[l] + row(1)[2 * l + 1] * t.ty[l];
        }
    }
    let (mut w_max, mut stick_err, mut slip_err, mut bound_err) = (0.0_f64, 0.0_f64, 0.0_f64, 0.0_f64);
    for k in 0..n {
        let (i, j) = (k % grid.nx, k / grid.nx);
        if normal.pressure[k] <= 0.0 {
            continue;
        }
        let (x, y) = (grid.x(i), grid.y(j));
        let (wx, wy) = (c.xi - c.phi * y, c.eta + c.phi * x);
        w_max = w_max.max(wx.hypot(wy));
        let sx = wx + (ux[k] - ux[k + 1]) / grid.dx;
        let sy = wy + (uy[k] - uy[k + 1]) / grid.dx;
        let g = mu * normal.pressure[k];
        let tn = t.tx[k].hypot(t.ty[k]);
        bound_err = bound_err.max((tn - g).max(0.0) / g);
        match t.state[k] {
            ElementState::Stick => stick_err = stick_err.max(sx.hypot(sy)),
            ElementState::Slip => {
                let sn = sx.hypot(sy);
                let (ex, ey) = (t.tx[k] + g * sx / sn, t.ty[k] + g * sy / sn);
                slip_err = slip_err.max(ex.hypot(ey) / g);
            }
            ElementState::Exterior => panic!("contact element reported exterior"),
        }
    }
    println!(
        "non-invariant rolling: stick slip {:.2e} of max|w|, slip-law error {slip_err:.2e}, bound {bound_err:.2e}; \
         {} stick, {} slip",
        stick_err / w_max,
        t.n_stick(),
        t.n_slip()
    );
    assert!(t.n_stick() > 0 && t.n_slip() > 0);
    assert!(stick_err / w_max < 1e-7 && slip_err < 1e-7 && bound_err < 1e-7);
}

/// uniformly_scaled_operator_scales_the_approach — Source: closed form.
/// If p, δ solve (A, h, N), then the same p and c δ solve (c A, c h, N):
/// e' = c h − c δ + c A p = c e. Goal: pressures to 1e-9, approach c δ to
/// 1e-9, same contact set, for c = 2.5 and the non-invariant operator above.
#[test]
fn uniformly_scaled_operator_scales_the_approach() {
    let (grid, inf, h) = hertz_case(24, 24);
    let (nn, tt) = halfspace_blocks(&inf);
    let factor = |x: f64, y: f64| 1.0 + 0.3 * x / 6e-3 + 0.2 * y / 4e-3;
    let base = scaled(&grid, &nn, &tt, factor);
    let c: f64 = 2.5;
    let times_c = scaled(&grid, &nn, &tt, |x, y| c.sqrt() * factor(x, y));
    let hc: Vec<f64> = h.iter().map(|v| c * v).collect();
    let o = tight_normal();
    let a = solve_normal(&base, &h, NormalTarget::Load(LOAD), &o).unwrap();
    let b = solve_normal(&times_c, &hc, NormalTarget::Load(LOAD), &o).unwrap();
    let dp = max_rel(&a.pressure, &b.pressure);
    let dd = (b.approach / (c * a.approach) - 1.0).abs();
    println!("scaled by {c}: |Δp|/p_max = {dp:.2e}, δ'/(c δ) − 1 = {dd:.2e}");
    assert_eq!(a.n_contact, b.n_contact);
    assert!(dp < 1e-9 && dd < 1e-9);
}

/// A coupled test operator: the half-space blocks plus A_nt = κ ΔA/(πG) ·
/// d_b/(|d|² + (dx/2)²), d = (x_k − x_l, y_k − y_l) (the shape of the
/// half-space's coupling kernel x/r², regularised), and A_tn = A_ntᵀ
/// (reciprocity).
fn coupled_operator(grid: &Grid, nn: Vec<f64>, tt: Vec<f64>, kappa: f64) -> DenseCompliance {
    let n = grid.len();
    let mut nt = vec![0.0; 2 * n * n];
    let c = kappa * grid.element_area() / (std::f64::consts::PI * G);
    let eps2 = 0.25 * grid.dx * grid.dx;
    let pos = |k: usize| (grid.x(k % grid.nx), grid.y(k / grid.nx));
    for k in 0..n {
        for l in 0..n {
            let ((xk, yk), (xl, yl)) = (pos(k), pos(l));
            let (dx, dy) = (xk - xl, yk - yl);
            let r2 = dx * dx + dy * dy + eps2;
            nt[k * 2 * n + 2 * l] = c * dx / r2;
            nt[k * 2 * n + 2 * l + 1] = c * dy / r2;
        }
    }
    let mut tn = vec![0.0; 2 * n * n];
    for k in 0..n {
        for a in 0..2 {
            for l in 0..n {
                tn[(2 * k + a) * n + l] = nt[l * 2 * n + 2 * k + a];
            }
        }
    }
    DenseCompliance::from_blocks(*grid, nn, tt, Some((nt, tn))).unwrap()
}

/// coupled_full_stick_shift_matches_dense_lu — Source: a second method.
/// A flat punch (h = 0 on a disc of radius 0.6 mm, 1 m elsewhere, so the
/// contact set is the disc, known) pressed by δ = 10 µm and shifted
/// (sx = 2 µm, sy = −1 µm, θ = 1e-3 rad) with μ = 1000 (no slip): the
/// coupled problem is linear,
///
/// ```text
/// [A_nn A_nt; A_tn A_tt]_S [p; t] = [δ − h; −w]_S,
/// ```
///
/// solved by faer's partial-pivoting LU. Grid 16 × 16 over ±1 mm,
/// half-space G = 82 GPa, ν = 0.28, coupling κ = 0.3. Goal: p and t of the
/// outer iteration to 1e-8 of their maxima; all elements of S in contact
/// and in stick.
#[test]
fn coupled_full_stick_shift_matches_dense_lu() {
    let grid = Grid::new(16, 16, -1e-3, 1e-3, -1e-3, 1e-3).unwrap();
    let inf = Influence::new(&grid, &HalfSpace::new(G, NU).unwrap());
    let (nn, tt) = halfspace_blocks(&inf);
    let op = coupled_operator(&grid, nn, tt, 0.3);
    let radius = 0.6e-3;
    let h = gap::sampled(&grid, |x, y| if x.hypot(y) < radius { 0.0 } else { 1.0 });
    let delta = 10e-6;
    let shift = RigidShift {
        sx: 2e-6,
        sy: -1e-6,
        rotation: 1e-3,
    };
    let options = CoupledOptions {
        tolerance: 1e-11,
        max_iterations: 100,
    };
    let sol = solve_coupled(
        &op,
        &h,
        NormalTarget::Approach(delta),
        1000.0,
        TangentialProblem::Shift(shift),
        &tight_normal(),
        &tight_tangential(),
        &options,
    )
    .unwrap();
    // the linear system on S
    let n = grid.len();
    let set: Vec<usize> = (0..n).filter(|&k| h[k] == 0.0).collect();
    let m = set.len();
    let a = faer::Mat::<f64>::from_fn(3 * m, 3 * m, |r, c| {
        let (k, a) = (set[r / 3], r % 3);
        let (l, b) = (set[c / 3], c % 3);
        op.block(k, l)[a][b]
    });
    let mut rhs = faer::Mat::<f64>::from_fn(3 * m, 1, |r, _| {
        let k = set[r / 3];
        let (x, y) = (grid.x(k % grid.nx), grid.y(k / grid.nx));
        match r % 3 {
            0 => delta - h[k],
            1 => -(shift.sx - shift.rotation * y),
            _ => -(shift.sy + shift.rotation * x),
        }
    });
    use faer::linalg::solvers::Solve;
    a.partial_piv_lu().solve_in_place(&mut rhs);
    let pick = |c: usize| -> (Vec<f64>, Vec<f64>) {
        let lu: Vec<f64> = (0..m).map(|i| rhs[(3 * i + c, 0)]).collect();
        let it: Vec<f64> = set
            .iter()
            .map(|&k| [sol.normal.pressure[k], sol.tangential.tx[k], sol.tangential.ty[k]][c])
            .collect();
        (lu, it)
    };
    let (p_lu, p_it) = pick(0);
    let (tx_lu, tx_it) = pick(1);
    let (ty_lu, ty_it) = pick(2);
    let dp = max_rel(&p_lu, &p_it);
    let t_max = tx_lu.iter().zip(&ty_lu).fold(0.0_f64, |m, (x, y)| m.max(x.hypot(*y)));
    let dt = tx_lu
        .iter()
        .zip(&tx_it)
        .zip(ty_lu.iter().zip(&ty_it))
        .fold(0.0_f64, |m, ((a, b), (c, d))| m.max((a - b).hypot(c - d)))
        / t_max;
    // how strongly coupled: the pressure of the uncoupled punch
    let plain = solve_normal(&inf, &h, NormalTarget::Approach(delta), &tight_normal()).unwrap();
    let coupling_effect = max_rel(&p_lu, &set.iter().map(|&k| plain.pressure[k]).collect::<Vec<_>>());
    println!(
        "coupled full stick, {m} elements: {} outer iterations, last change {:.1e}; LU vs iteration: \
         |Δp|/p_max = {dp:.2e}, |Δt|/t_max = {dt:.2e} (coupling changes p by {coupling_effect:.2e})",
        sol.iterations, sol.change
    );
    assert_eq!(sol.normal.n_contact, m);
    assert_eq!(sol.tangential.n_slip(), 0);
    assert!(sol.iterations > 2 && sol.change <= options.tolerance);
    assert!(coupling_effect > 1e-3, "the test operator must couple noticeably");
    assert!(dp < 1e-8 && dt < 1e-8);
}

/// zero_coupling_reproduces_the_uncoupled_solvers — Source: limit case.
/// A coupled operator with zero coupling blocks: the outer iteration must
/// give the uncoupled solvers' result exactly (bit for bit), in two outer
/// iterations (the second finds the same pressure and reuses the
/// tangential solution). Also an uncoupled operator: one pass.
#[test]
fn zero_coupling_reproduces_the_uncoupled_solvers() {
    let (grid, inf, h) = hertz_case(24, 24);
    let (nn, tt) = halfspace_blocks(&inf);
    let op = coupled_operator(&grid, nn.clone(), tt.clone(), 0.0);
    assert!(op.coupled());
    let c = Creepage::new(2e-4, -6.25e-4, 0.625);
    let (no, to) = (NormalOptions::default(), TangentialOptions::default());
    let coupled = solve_coupled(
        &op,
        &h,
        NormalTarget::Load(LOAD),
        0.3,
        TangentialProblem::Rolling(c),
        &no,
        &to,
        &CoupledOptions::default(),
    )
    .unwrap();
    let normal = solve_normal(&op, &h, NormalTarget::Load(LOAD), &no).unwrap();
    let rolling = solve_rolling(&op, &normal.pressure, 0.3, c, &to).unwrap();
    assert_eq!(coupled.iterations, 2);
    assert_eq!(coupled.change, 0.0);
    assert_eq!(coupled.normal, normal);
    assert_eq!(coupled.tangential, rolling);
    // an operator without coupling (the half-space): one pass
    let one = solve_coupled(
        &inf,
        &h,
        NormalTarget::Load(LOAD),
        0.3,
        TangentialProblem::Rolling(c),
        &no,
        &to,
        &CoupledOptions::default(),
    )
    .unwrap();
    assert_eq!(one.iterations, 1);
    assert_eq!(
        one.normal,
        solve_normal(&inf, &h, NormalTarget::Load(LOAD), &no).unwrap()
    );
}

/// coupled_rolling_converges_and_fails_typed — a coupled Hertzian rolling
/// contact (κ = 0.3, partial slip) converges in a few outer iterations;
/// with 2 allowed and an unreachable tolerance it ends in
/// `CouplingNotConverged` with a finite change, never NaN.
#[test]
fn coupled_rolling_converges_and_fails_typed() {
    let (grid, inf, h) = hertz_case(24, 24);
    let (nn, tt) = halfspace_blocks(&inf);
    let op = coupled_operator(&grid, nn, tt, 0.3);
    let c = Creepage::new(2e-4, -6.25e-4, 0.625);
    let (no, to) = (NormalOptions::default(), TangentialOptions::default());
    let run = |o: CoupledOptions| {
        solve_coupled(
            &op,
            &h,
            NormalTarget::Load(LOAD),
            0.3,
            TangentialProblem::Rolling(c),
            &no,
            &to,
            &o,
        )
    };
    let sol = run(CoupledOptions::default()).unwrap();
    let plain = solve_normal(&op, &h, NormalTarget::Load(LOAD), &no).unwrap();
    println!(
        "coupled rolling: {} outer iterations, change {:.1e}; p_max {:.4e} vs uncoupled {:.4e}; {} slip",
        sol.iterations,
        sol.change,
        sol.normal.p_max,
        plain.p_max,
        sol.tangential.n_slip()
    );
    assert!(sol.iterations >= 3 && sol.iterations < 50);
    assert!(sol.normal.pressure != plain.pressure);
    match run(CoupledOptions {
        tolerance: 1e-300,
        max_iterations: 2,
    }) {
        Err(ExactError::CouplingNotConverged {
            iterations: 2, change, ..
        }) => assert!(change.is_finite() && change > 0.0),
        other => panic!("expected CouplingNotConverged, got {other:?}"),
    }
    assert!(matches!(
        run(CoupledOptions {
            tolerance: 1e-8,
            max_iterations: 1
        }),
        Err(ExactError::InvalidOption { .. })
    ));
}
