//! The regime logic around Newton's method: one operating point
//! ([`solve()`](fn@solve)) and sweeps with continuation ([`sweep`]).
//!
//! # Regimes
//!
//! The geometry is cut into branches at the jumps of the contact points
//! ([`crate::geometry`]). The single-point equations are solved on one
//! branch with the lateral shift confined to it. When the Newton iterate
//! sits at a jump and its step points across it (the equilibrium of this
//! branch lies beyond), the two-point equations at that jump are solved
//! (x fixed at the jump shift; the thesis' flanging switch `x ≥ x_f`,
//! §5.3, generalised to every jump):
//!
//! * both normal forces of the jumping wheel `≥ 0`: the solution, in the
//!   regime [`Regime::TwoPointTread`] or, at the flange jump, [`Regime::Flange`];
//! * the inner point's force `< 0`: it lifts; the single-point equations
//!   are solved on the branch beyond the jump (on the flange jump: a
//!   single-point flange contact, [`Regime::FlangeOnly`], wheel climb);
//! * the outer point's force `< 0`: back to the branch on the inner side.
//!
//! A state visited a third time ends with [`CurvingError::RegimeCycle`].

use crate::equations::{residuals, Equations, Evaluation, Scales, EQUATION_NAMES};
use crate::error::CurvingError;
use crate::geometry::JUMP_OFFSET;
use crate::newton::{newton, Bounds, Outcome};
use crate::operating::Operating;
use crate::problem::{CurvingProblem, PatchSource};
use crate::solution::{ContactKind, CurvingSolution, Regime, WheelSummary};
use wheelrail_contact::creep::Heuristic;
use wheelrail_geometry::Side;

/// Most regime changes per point.
const MAX_VISITS: usize = 12;
/// Initial share of the axle load given to a newly touching point [-].
const NEW_POINT_SHARE: f64 = 0.02;

/// The unknowns of `equations` from a solution of any regime (SI).
fn unknowns_from(problem: &CurvingProblem, equations: Equations, s: &CurvingSolution) -> [f64; 5] {
    let n_of = |side: Side| -> f64 { s.contacts.iter().filter(|c| c.wheel == side).map(|c| c.n).sum() };
    match equations {
        Equations::SinglePoint { .. } => [s.x, s.yaw, n_of(Side::Left), n_of(Side::Right), s.spin_change],
        Equations::TwoPoint { jump } => {
            let tp = &problem.geometry.jumps()[jump];
            let on: Vec<f64> = s.contacts.iter().filter(|c| c.wheel == tp.side).map(|c| c.n).collect();
            let w = problem.load.axle_load;
            let (n_in, n_out) = if on.len() == 2 {
                (on[0], on[1])
            } else {
                let n = on.iter().sum::<f64>();
                // the point of the branch the solution is on keeps the load
                if (s.x - tp.shift) * tp.shift.signum() <= 0.0 {
                    (n, NEW_POINT_SHARE * w)
                } else {
                    (NEW_POINT_SHARE * w, n)
                }
            };
            [s.yaw, n_in, n_out, n_of(tp.side.other()), s.spin_change]
        }
    }
}

/// The state of the regime search.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum State {
    Single(usize),
    Two(usize),
}

fn to_scaled(u: &[f64; 5], scale: &[f64; 5]) -> [f64; 5] {
    std::array::from_fn(|i| u[i] / scale[i])
}

fn from_scaled(z: &[f64; 5], scale: &[f64; 5]) -> [f64; 5] {
    std::array::from_fn(|i| z[i] * scale[i])
}

/// Solves one operating point, starting from `start` (the previous point
/// of a sweep) or, without one, from the centred wheelset (x = 0, θ = 0,
/// N_L = N_R = W/2, β̇ = 0); on profile patches, without a start, first
/// from the solution with the heuristic law on Hertz ellipses
/// ([`PatchSource::Profiles`]). See the module docs for the regimes.
///
/// Without a start, when Newton fails from the centred wheelset (a sharp
/// curve saturates the creep forces, the Jacobian loses the shift), the
/// point is reached by continuation in the curvature: the curve
/// `λ/R` with superelevation `λ φ_SE` (so `φ_D` scales with λ) for
/// λ = 1/16, 1/8, 1/4, 1/2, 3/4, 1, each from the last, a failed step
/// halved up to 4 times. The iterations of every step are counted.
pub fn solve(
    problem: &CurvingProblem,
    operating: &Operating,
    start: Option<&CurvingSolution>,
) -> Result<CurvingSolution, CurvingError> {
    operating.validate()?;
    validate_problem(problem)?;
    if start.is_none() {
        if let Some(s) = surrogate_start(problem, operating) {
            if let Ok(r) = solve_once(problem, operating, Some(&s)) {
                return Ok(r);
            }
        }
    }
    let direct = solve_once(problem, operating, start);
    if direct.is_ok() || start.is_some() {
        return direct;
    }
    let at = |lambda: f64| Operating {
        radius: operating.radius / lambda,
        superelevation: operating.superelevation * lambda,
        ..*operating
    };
    let mut last: Option<CurvingSolution> = None;
    let mut lambda: f64 = 0.0;
    let mut step: f64 = 1.0 / 16.0;
    let mut iterations = 0;
    let mut halvings = 0;
    while lambda < 1.0 {
        let next = (lambda + step).min(1.0);
        let first = last.is_none();
        match solve_once(problem, &at(next), last.as_ref()) {
            Ok(s) => {
                iterations += s.iterations;
                lambda = next;
                last = Some(s);
                if !first {
                    step = (2.0 * step).min(0.25);
                }
            }
            Err(e) => {
                halvings += 1;
                if halvings > 4 {
                    return Err(e);
                }
                step *= 0.5;
            }
        }
    }
    let mut s = last.ok_or(CurvingError::RegimeCycle { visits: 0, shift: 0.0 })?;
    s.operating = *operating;
    s.iterations = iterations;
    Ok(s)
}

/// Without a start, a model on profile patches (each evaluation an exact
/// half-space solve, milliseconds) starts from the solution of the same
/// point with the thesis' heuristic law on Hertz ellipses (microseconds):
/// the regime search and a cold Newton start, which cost hundreds of
/// evaluations, are then paid on the cheap model (docs/curving.md §11).
/// `None` for Hertz patches, or when the surrogate does not converge.
fn surrogate_start(problem: &CurvingProblem, operating: &Operating) -> Option<CurvingSolution> {
    let PatchSource::Profiles(_) = problem.patches else {
        return None;
    };
    let surrogate = CurvingProblem {
        model: &Heuristic,
        patches: PatchSource::Hertz,
        ..*problem
    };
    solve(&surrogate, operating, None).ok()
}

fn solve_once(
    problem: &CurvingProblem,
    operating: &Operating,
    start: Option<&CurvingSolution>,
) -> Result<CurvingSolution, CurvingError> {
    let geometry = problem.geometry;
    let w = problem.load.axle_load;
    let scales = Scales::new(problem, operating);
    let (mut state, mut u) = match start {
        Some(s) => {
            let state = match s.regime {
                Regime::TwoPointTread { shift } | Regime::Flange { shift } => geometry
                    .jumps()
                    .iter()
                    .position(|j| j.shift == shift)
                    .map(State::Two)
                    .unwrap_or(State::Single(geometry.branch_of(shift)?)),
                _ => State::Single(geometry.branch_of(s.x)?),
            };
            let eq = equations_of(state);
            (state, unknowns_from(problem, eq, s))
        }
        None => (
            State::Single(geometry.branch_of(0.0)?),
            [0.0, 0.0, 0.5 * w, 0.5 * w, 0.0],
        ),
    };
    let mut visits: Vec<State> = Vec::new();
    let mut iterations = 0usize;
    // states still to try after a stall, with their starting unknowns
    let mut pending: std::collections::VecDeque<(State, [f64; 5])> = std::collections::VecDeque::new();
    let mut last_stall: Option<CurvingError> = None;
    for _ in 0..MAX_VISITS {
        visits.push(state);
        if visits.iter().filter(|&&v| v == state).count() > 2 {
            match pending.pop_front() {
                Some((s, us)) => {
                    state = s;
                    u = us;
                    continue;
                }
                None => break,
            }
        }
        let eq = equations_of(state);
        let scale = scales.unknowns(eq);
        let rscale = scales.residuals();
        let mut f = |z: &[f64; 5]| -> Result<[f64; 5], CurvingError> {
            let r = residuals(problem, operating, eq, &from_scaled(z, &scale))?.residuals;
            Ok(std::array::from_fn(|i| r[i] / rscale[i]))
        };
        let bounds = match state {
            State::Single(k) => {
                let (lo, hi) = geometry.branch_range(k);
                Some(Bounds {
                    lo: lo / scale[0],
                    hi: hi / scale[0],
                    max_step: problem.newton.max_shift_step / scale[0],
                })
            }
            State::Two(_) => None,
        };
        let yaw_index = match state {
            State::Single(_) => 1,
            State::Two(_) => 0,
        };
        let yaw_step = Some((yaw_index, problem.newton.max_yaw_step / scale[yaw_index]));
        let outcome = newton(&mut f, to_scaled(&u, &scale), &problem.newton, bounds, yaw_step)?;
        match outcome {
            Outcome::Converged { z, iterations: it, .. } => {
                iterations += it;
                let us = from_scaled(&z, &scale);
                let eval = residuals(problem, operating, eq, &us)?;
                match state {
                    State::Single(_) => {
                        for c in &eval.contacts {
                            if c.n < 0.0 {
                                return Err(CurvingError::WheelLift { wheel: c.wheel, n: c.n });
                            }
                        }
                        let flange = eval.contacts.iter().any(|c| c.kind == ContactKind::Flange);
                        let regime = if flange {
                            Regime::FlangeOnly
                        } else {
                            Regime::SinglePoint
                        };
                        check_validity(problem, &eval, us[1], &us)?;
                        return Ok(build(problem, operating, &scales, eval, us, regime, iterations));
                    }
                    State::Two(j) => {
                        let tp = &geometry.jumps()[j];
                        let [_, n_in, n_out, n_other, _] = us;
                        if n_other < 0.0 {
                            return Err(CurvingError::WheelLift {
                                wheel: tp.side.other(),
                                n: n_other,
                            });
                        }
                        // the branches on the inner and the outer side of the jump
                        let (inner_branch, outer_branch) = if tp.shift >= 0.0 { (j, j + 1) } else { (j + 1, j) };
                        let tol = problem.newton.residual_tolerance * w;
                        if n_in >= -tol && n_out >= -tol {
                            let regime = if tp.flange {
                                Regime::Flange { shift: tp.shift }
                            } else {
                                Regime::TwoPointTread { shift: tp.shift }
                            };
                            check_validity(problem, &eval, us[0], &us)?;
                            return Ok(build(problem, operating, &scales, eval, us, regime, iterations));
                        }
                        let (branch, n_wheel) = if n_in < 0.0 {
                            (outer_branch, n_out.max(0.0) + n_in.max(0.0))
                        } else {
                            (inner_branch, n_in.max(0.0))
                        };
                        let x = beside(problem, branch, tp.shift);
                        let (n_l, n_r) = match tp.side {
                            Side::Left => (n_wheel, n_other),
                            Side::Right => (n_other, n_wheel),
                        };
                        state = State::Single(branch);
                        u = [x, us[0], n_l, n_r, us[4]];
                    }
                }
            }
            Outcome::Exit {
                high,
                z,
                iterations: it,
            } => {
                iterations += it;
                let us = from_scaled(&z, &scale);
                let next = match state {
                    State::Single(k) => across(problem, k, high, &us),
                    // only single-point iterations are bounded
                    State::Two(_) => None,
                };
                match next {
                    Some((s, v)) => {
                        state = s;
                        u = v;
                    }
                    None => {
                        let (min, max) = geometry.range();
                        return Err(CurvingError::OutOfTable { shift: us[0], min, max });
                    }
                }
            }
            Outcome::Stalled { z, f, iterations: it } => {
                iterations += it;
                let us = from_scaled(&z, &scale);
                let r = residuals(problem, operating, eq, &us)
                    .map(|e| e.residuals)
                    .unwrap_or([f64::NAN; 5]);
                let (worst, value) =
                    f.iter()
                        .enumerate()
                        .fold((0, 0.0f64), |b, (i, v)| if v.abs() > b.1 { (i, v.abs()) } else { b });
                last_stall = Some(CurvingError::NotConverged {
                    iterate: us,
                    residuals: r,
                    worst_residual: value,
                    worst_equation: EQUATION_NAMES[worst],
                    iterations,
                });
                if let State::Single(k) = state {
                    // stalled at a jump: try the two-point equations there
                    let (lo, hi) = geometry.branch_range(k);
                    let near = 10.0 * JUMP_OFFSET;
                    for (high, at) in [(true, (us[0] - hi).abs() < near), (false, (us[0] - lo).abs() < near)] {
                        if let Some(next) = at.then(|| across(problem, k, high, &us)).flatten() {
                            pending.push_front(next);
                        }
                    }
                }
                if let State::Two(j) = state {
                    // no two-point equilibrium found: try the single-point
                    // branches on both sides, the one whose point carries
                    // more load first
                    let tp = &geometry.jumps()[j];
                    let [yaw, n_in, n_out, n_other, beta] = us;
                    let (inner_branch, outer_branch) = if tp.shift >= 0.0 { (j, j + 1) } else { (j + 1, j) };
                    let n_wheel = n_in.max(0.0) + n_out.max(0.0);
                    let (n_l, n_r) = match tp.side {
                        Side::Left => (n_wheel, n_other),
                        Side::Right => (n_other, n_wheel),
                    };
                    let x_in = beside(problem, inner_branch, tp.shift);
                    let x_out = beside(problem, outer_branch, tp.shift);
                    let a = (State::Single(outer_branch), [x_out, yaw, n_l, n_r, beta]);
                    let b = (State::Single(inner_branch), [x_in, yaw, n_l, n_r, beta]);
                    if n_in < n_out {
                        pending.push_back(a);
                        pending.push_back(b);
                    } else {
                        pending.push_back(b);
                        pending.push_back(a);
                    }
                }
                match pending.pop_front() {
                    Some((s, us)) => {
                        state = s;
                        u = us;
                    }
                    None => break,
                }
            }
        }
    }
    if let Some(e) = last_stall {
        return Err(e);
    }
    Err(CurvingError::RegimeCycle {
        visits: visits.len(),
        shift: match state {
            State::Single(_) => u[0],
            State::Two(j) => geometry.jumps()[j].shift,
        },
    })
}

/// A shift on branch `branch` next to its end at the jump `shift`:
/// `2 JUMP_OFFSET` inside, or the branch's midpoint if it is narrower than
/// `4 JUMP_OFFSET` (S1002/UIC60's flange-root branch between its two jumps
/// near x_f is 0.53 µm wide).
fn beside(problem: &CurvingProblem, branch: usize, shift: f64) -> f64 {
    let (lo, hi) = problem.geometry.branch_range(branch);
    let d = (2.0 * JUMP_OFFSET).min(0.5 * (hi - lo));
    if hi <= shift {
        shift - d
    } else {
        shift + d
    }
}

/// The two-point state at the jump at the upper (`high`) or lower end of
/// branch `k`, with unknowns from the single-point iterate `us` (`None` at
/// the ends of the table).
fn across(problem: &CurvingProblem, k: usize, high: bool, us: &[f64; 5]) -> Option<(State, [f64; 5])> {
    let geometry = problem.geometry;
    let j = if high {
        (k + 1 < geometry.branch_count()).then_some(k)?
    } else {
        k.checked_sub(1)?
    };
    let tp = &geometry.jumps()[j];
    let [_, yaw, n_l, n_r, beta] = *us;
    let (n_w, n_o) = match tp.side {
        Side::Left => (n_l, n_r),
        Side::Right => (n_r, n_l),
    };
    // coming from the inner branch: the outer point is new
    let from_inner = (tp.shift >= 0.0) == high;
    let new = NEW_POINT_SHARE * problem.load.axle_load;
    let (n_in, n_out) = if from_inner { (n_w, new) } else { (new, n_w) };
    Some((State::Two(j), [yaw, n_in, n_out, n_o, beta]))
}

fn equations_of(state: State) -> Equations {
    match state {
        State::Single(branch) => Equations::SinglePoint { branch },
        State::Two(jump) => Equations::TwoPoint { jump },
    }
}

fn validate_problem(problem: &CurvingProblem) -> Result<(), CurvingError> {
    let checks = [
        ("axle_load", problem.load.axle_load),
        ("gravity", problem.load.gravity),
        ("friction", problem.friction),
        ("newton.step_tolerance", problem.newton.step_tolerance),
        ("newton.residual_tolerance", problem.newton.residual_tolerance),
        ("newton.jacobian_step", problem.newton.jacobian_step),
        ("newton.max_shift_step", problem.newton.max_shift_step),
        ("newton.max_yaw_step", problem.newton.max_yaw_step),
        ("validity.max_yaw", problem.validity.max_yaw),
        ("validity.max_creepage", problem.validity.max_creepage),
    ];
    for (field, value) in checks {
        if !(value > 0.0 && value.is_finite()) {
            return Err(CurvingError::InvalidInput {
                field,
                value,
                reason: "must be positive and finite",
            });
        }
    }
    if problem.newton.max_iterations == 0 {
        return Err(CurvingError::InvalidInput {
            field: "newton.max_iterations",
            value: 0.0,
            reason: "must be at least 1",
        });
    }
    Ok(())
}

/// Rejects a converged solution outside [`crate::Validity`]: |θ| above
/// `max_yaw`, or |ξ|, |η| of a loaded contact above `max_creepage`.
fn check_validity(
    problem: &CurvingProblem,
    eval: &Evaluation,
    yaw: f64,
    iterate: &[f64; 5],
) -> Result<(), CurvingError> {
    let v = &problem.validity;
    if yaw.abs() > v.max_yaw {
        return Err(CurvingError::OutOfValidity {
            iterate: *iterate,
            which: "yaw".into(),
            value: yaw,
            limit: v.max_yaw,
        });
    }
    for c in eval.contacts.iter().filter(|c| c.n > 0.0) {
        for (name, value) in [("xi", c.creepage.xi), ("eta", c.creepage.eta)] {
            if value.abs() > v.max_creepage {
                let kind = match c.kind {
                    ContactKind::Tread => "tread",
                    ContactKind::Flange => "flange",
                };
                return Err(CurvingError::OutOfValidity {
                    iterate: *iterate,
                    which: format!("{name}_{}_{kind}", c.wheel),
                    value,
                    limit: v.max_creepage,
                });
            }
        }
    }
    Ok(())
}

/// Nadal's limit `(tan γ − μ) / (1 + μ tan γ)` [-] (Nadal 1908) for a
/// contact plane at the angle γ to the track plane (our outputs pass the
/// track-frame angle `σ ε = δ + σ φ` of the flange contact).
pub fn nadal_limit(delta: f64, friction: f64) -> f64 {
    let t = delta.tan();
    (t - friction) / (1.0 + friction * t)
}

fn build(
    problem: &CurvingProblem,
    operating: &Operating,
    scales: &Scales,
    eval: Evaluation,
    unknowns: [f64; 5],
    regime: Regime,
    iterations: usize,
) -> CurvingSolution {
    let (yaw, spin_change) = match regime {
        Regime::SinglePoint | Regime::FlangeOnly => (unknowns[1], unknowns[4]),
        _ => (unknowns[0], unknowns[4]),
    };
    let rs = scales.residuals();
    let residual_max = (0..5).fold(0.0f64, |m, i| m.max((eval.residuals[i] / rs[i]).abs()));
    let wheels = Side::BOTH.map(|side| {
        let (mut lat, mut vert, mut max_delta) = (0.0, 0.0, f64::NEG_INFINITY);
        // the largest track-frame angle σ ε = δ + σ φ of a loaded flange contact
        let mut flange_angle: Option<f64> = None;
        for c in eval.contacts.iter().filter(|c| c.wheel == side) {
            let eps = eval.roll + side.sign() * c.delta;
            lat += c.fy * eps.cos() - c.n * eps.sin();
            vert += c.fy * eps.sin() + c.n * eps.cos();
            if c.n > 0.0 {
                max_delta = max_delta.max(c.delta);
                if c.kind == ContactKind::Flange {
                    let a = side.sign() * eps;
                    flange_angle = Some(flange_angle.map_or(a, |b: f64| b.max(a)));
                }
            }
        }
        if max_delta == f64::NEG_INFINITY {
            max_delta = eval
                .contacts
                .iter()
                .filter(|c| c.wheel == side)
                .map(|c| c.delta)
                .fold(0.0, f64::max);
        }
        WheelSummary {
            wheel: side,
            l_over_v: if vert > 0.0 { -side.sign() * lat / vert } else { 0.0 },
            nadal_limit: flange_angle.map(|a| nadal_limit(a, problem.friction)),
            flange_angle,
            max_delta,
        }
    });
    CurvingSolution {
        operating: *operating,
        cant_deficiency: operating.cant_deficiency(problem.load.gravity),
        x: eval.shift,
        yaw,
        spin_change,
        angle_of_attack: operating.direction.sign() * yaw,
        roll: eval.roll,
        dz: eval.dz,
        contacts: eval.contacts,
        wheels,
        residuals: eval.residuals,
        residual_max,
        converged: true,
        iterations,
        regime,
        two_point: regime.two_point(),
    }
}

/// Solves the points in order, each from the last converged solution
/// (continuation); `progress(k)` is called after point `k`.
pub fn sweep(
    problem: &CurvingProblem,
    points: &[Operating],
    progress: &mut dyn FnMut(usize),
) -> Vec<Result<CurvingSolution, CurvingError>> {
    let mut out = Vec::with_capacity(points.len());
    let mut last: Option<CurvingSolution> = None;
    for (k, op) in points.iter().enumerate() {
        let mut r = solve(problem, op, last.as_ref());
        if r.is_err() && last.is_some() {
            // a poor continuation start: try once from the centred wheelset
            if let Ok(s) = solve(problem, op, None) {
                r = Ok(s);
            }
        }
        if let Ok(s) = &r {
            last = Some(s.clone());
        }
        out.push(r);
        progress(k);
    }
    out
}
