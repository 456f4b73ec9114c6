//! Newton's method in several variables (Moas 1987 §5.1–5.3), on scaled
//! unknowns `z` and scaled residuals `f(z)`:
//!
//! ```text
//! J_ij ≈ (f_i(z + ε_j e_j) − f_i(z)) / ε_j,   ε_j = c |z_j|, at least c      (5.9, 5.10)
//! J dz = −f(z)                                (dense LU, faer)                (5.5)
//! z ← z + t dz                                                               (5.6)
//! ```
//!
//! stopped when `‖t dz‖∞ < δ` (eq 5.8) **and** `max |f_i| <` the residual
//! tolerance. Beyond the thesis: the step length `t` is halved (up to 30
//! times) while the residual norm `‖f‖₂` does not decrease (backtracking
//! line search, Armijo constant 1e-4) or the equations reject the trial
//! point (an error there is taken as an infinite residual), the first unknown may be confined
//! to an interval (a branch of the geometry) and limited per step, and a
//! non-finite number anywhere ends the iteration with an error; the yaw
//! step is limited too ([`NewtonOptions::max_yaw_step`]), since with
//! saturated creep forces the residuals are flat in the yaw and an
//! undamped step lands on roots far outside the small-angle model.

use crate::error::CurvingError;
use crate::problem::NewtonOptions;
use faer::linalg::solvers::Solve;
use faer::Mat;

/// The scaled residual function `z ↦ f(z)` Newton iterates on.
pub type Residual<'a> = dyn FnMut(&[f64; 5]) -> Result<[f64; 5], CurvingError> + 'a;

/// Confinement of `z[0]` to `[lo, hi]`, with a largest step per iteration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds {
    /// lowest `z[0]`
    pub lo: f64,
    /// highest `z[0]`
    pub hi: f64,
    /// largest |step| of `z[0]`
    pub max_step: f64,
}

/// How an iteration ended (other than with an error).
#[derive(Clone, Debug, PartialEq)]
pub enum Outcome {
    /// both tolerances met
    Converged {
        /// the solution
        z: [f64; 5],
        /// its scaled residuals
        f: [f64; 5],
        /// iterations
        iterations: usize,
    },
    /// `z[0]` sits at a bound and the Newton step points out of the interval
    /// twice in a row: the solution of these equations lies beyond it
    Exit {
        /// the upper bound (else the lower)
        high: bool,
        /// the iterate at the bound
        z: [f64; 5],
        /// iterations
        iterations: usize,
    },
    /// the iteration limit was reached or the line search stalled
    Stalled {
        /// the last iterate
        z: [f64; 5],
        /// its scaled residuals
        f: [f64; 5],
        /// iterations
        iterations: usize,
    },
}

fn max_abs(v: &[f64; 5]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

fn norm2(v: &[f64; 5]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// The forward-difference Jacobian of `f` at `z` (eqs 5.9–5.10).
/// The forward-difference Jacobian (eqs 5.9, 5.10). With `bounds` the
/// difference in the first unknown stays inside them: a step that would
/// leave the interval is taken backward, and it is at most half the
/// interval (a geometry branch can be narrower than the step: 0.53 µm
/// between S1002's two jumps near x_f, against `c |x|` = 0.6 µm at
/// x = 6.25 mm), so that it never samples the geometry beyond a jump.
pub fn jacobian(
    f: &mut Residual<'_>,
    z: &[f64; 5],
    fz: &[f64; 5],
    c: f64,
    bounds: Option<&Bounds>,
) -> Result<[[f64; 5]; 5], CurvingError> {
    let mut j = [[0.0; 5]; 5];
    for col in 0..5 {
        let mut eps = (c * z[col].abs()).max(c);
        let mut zp = *z;
        match bounds {
            Some(b) if col == 0 && b.hi > b.lo => {
                eps = eps.min(0.5 * (b.hi - b.lo));
                zp[0] = if z[0] + eps > b.hi { z[0] - eps } else { z[0] + eps };
            }
            _ => zp[col] += eps,
        }
        let h = zp[col] - z[col];
        let fp = f(&zp)?;
        for row in 0..5 {
            j[row][col] = (fp[row] - fz[row]) / h;
        }
    }
    Ok(j)
}

/// Newton iterations without a decrease of the best ‖F‖₂ by
/// [`STAGNATION_DECREASE`] after which Newton gives up
/// ([`Outcome::Stalled`]): a converging iteration decreases ‖F‖₂ at every
/// step, and a stalled one (an iterate of a regime that has no root near
/// it, or residuals at the noise floor of an iterative creep model) would
/// otherwise run all `max_iterations`, each with up to 30 line-search
/// evaluations.
pub const STAGNATION_ITERATIONS: usize = 8;

/// The relative decrease of the best ‖F‖₂ that counts as progress [-].
pub const STAGNATION_DECREASE: f64 = 1e-3;

/// Solves `J dz = −f` by LU with partial pivoting (faer); `None` when the
/// result is not finite (singular Jacobian).
pub fn newton_step(j: &[[f64; 5]; 5], f: &[f64; 5]) -> Option<[f64; 5]> {
    let a = Mat::<f64>::from_fn(5, 5, |r, c| j[r][c]);
    let mut rhs = Mat::<f64>::from_fn(5, 1, |r, _| -f[r]);
    a.partial_piv_lu().solve_in_place(&mut rhs);
    let dz = [rhs[(0, 0)], rhs[(1, 0)], rhs[(2, 0)], rhs[(3, 0)], rhs[(4, 0)]];
    dz.iter().all(|x| x.is_finite()).then_some(dz)
}

/// Newton's method from `z0` (module docs). `yaw` is the index of the
/// scaled yaw in `z` and the largest step of it (scaled), see
/// [`NewtonOptions::max_yaw_step`]: a longer step is scaled down whole.
pub fn newton(
    f: &mut Residual<'_>,
    z0: [f64; 5],
    options: &NewtonOptions,
    bounds: Option<Bounds>,
    yaw: Option<(usize, f64)>,
) -> Result<Outcome, CurvingError> {
    let mut z = z0;
    if let Some(b) = bounds {
        z[0] = z[0].clamp(b.lo, b.hi);
    }
    let mut fz = f(&z)?;
    let mut outward = 0usize;
    // stagnation: the best ‖F‖₂ so far and the iterations since it last
    // fell by STAGNATION_DECREASE
    let (mut best, mut stagnant) = (norm2(&fz), 0usize);
    let mut exhausted = 0usize;
    for it in 0..options.max_iterations {
        if stagnant >= STAGNATION_ITERATIONS {
            return Ok(Outcome::Stalled {
                z,
                f: fz,
                iterations: it,
            });
        }
        let j = jacobian(f, &z, &fz, options.jacobian_step, bounds.as_ref())?;
        let Some(mut dz) = newton_step(&j, &fz) else {
            return Ok(Outcome::Stalled {
                z,
                f: fz,
                iterations: it,
            });
        };
        // a step shortened by a cap or a bound is progress toward it, never stagnation
        let mut damped = false;
        if let Some((i, max)) = yaw {
            // damped step of the yaw
            if dz[i].abs() > max {
                damped = true;
                let s = max / dz[i].abs();
                dz.iter_mut().for_each(|d| *d *= s);
            }
        }
        if let Some(b) = bounds {
            // damped step of z[0]
            if dz[0].abs() > b.max_step {
                damped = true;
                let s = b.max_step / dz[0].abs();
                dz.iter_mut().for_each(|d| *d *= s);
            }
            let at_hi = z[0] >= b.hi && dz[0] > 0.0;
            let at_lo = z[0] <= b.lo && dz[0] < 0.0;
            if at_hi || at_lo {
                outward += 1;
                if outward >= 2 {
                    return Ok(Outcome::Exit {
                        high: at_hi,
                        z,
                        iterations: it,
                    });
                }
            } else {
                outward = 0;
            }
            // shorten the step so that z[0] lands on the bound; the other
            // unknowns take the full step (the constrained Newton step)
            let target = (z[0] + dz[0]).clamp(b.lo, b.hi);
            damped |= target != z[0] + dz[0];
            dz[0] = target - z[0];
        }
        let n0 = norm2(&fz);
        let mut t = 1.0;
        let mut trial = step(&z, &dz, t);
        // a trial point the equations reject (e.g. creepages beyond the
        // model's range far from the solution) counts as an infinite
        // residual: the step is shortened
        let mut ft = f(&trial);
        let no_descent = |ft: &Result<[f64; 5], CurvingError>, t: f64| match ft {
            Ok(v) => options.line_search && norm2(v) > (1.0 - 1e-4 * t) * n0,
            Err(_) => true,
        };
        let mut k = 0;
        while k < 30 && no_descent(&ft, t) {
            t *= 0.5;
            trial = step(&z, &dz, t);
            ft = f(&trial);
            k += 1;
        }
        // a line search that exhausted its halvings found no descent: twice
        // in a row, and Newton has stalled
        exhausted = if no_descent(&ft, t) { exhausted + 1 } else { 0 };
        if exhausted >= 2 {
            return Ok(Outcome::Stalled {
                z,
                f: fz,
                iterations: it + 1,
            });
        }
        let ft = match ft {
            Ok(v) => v,
            Err(_) => {
                return Ok(Outcome::Stalled {
                    z,
                    f: fz,
                    iterations: it + 1,
                })
            }
        };
        let moved = (0..5).fold(0.0f64, |m, i| m.max((trial[i] - z[i]).abs()));
        z = trial;
        fz = ft;
        let norm = norm2(&fz);
        if norm < (1.0 - STAGNATION_DECREASE) * best {
            best = norm;
            stagnant = 0;
        } else if !damped {
            stagnant += 1;
        }
        if moved < options.step_tolerance && max_abs(&fz) < options.residual_tolerance {
            return Ok(Outcome::Converged {
                z,
                f: fz,
                iterations: it + 1,
            });
        }
        if moved < 1e-15 && max_abs(&fz) >= options.residual_tolerance && outward == 0 {
            return Ok(Outcome::Stalled {
                z,
                f: fz,
                iterations: it + 1,
            });
        }
    }
    Ok(Outcome::Stalled {
        z,
        f: fz,
        iterations: options.max_iterations,
    })
}

fn step(z: &[f64; 5], dz: &[f64; 5], t: f64) -> [f64; 5] {
    let mut out = *z;
    for i in 0..5 {
        out[i] += t * dz[i];
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The thesis' check of eq 5.9 (Moas 1987 §5.2: "a set of polynomial
    /// functions that could be differentiated exactly"): the forward
    /// difference with c = 1e-4 matches the exact Jacobian of a polynomial
    /// system to O(c), and Newton finds its known root (1, −2, 0.5, 3, 0).
    #[test]
    fn polynomial_jacobian_and_root() {
        let root = [1.0, -2.0, 0.5, 3.0, 0.0];
        let mut f = |z: &[f64; 5]| -> Result<[f64; 5], CurvingError> {
            Ok([
                z[0] * z[0] - 1.0 + (z[1] + 2.0),
                z[1] * z[1] * z[1] + 8.0 + z[4],
                z[2] * z[3] - 1.5,
                z[3] - 3.0 + z[0] - 1.0,
                z[4] + (z[2] - 0.5) * z[0],
            ])
        };
        let z = [1.3, -1.7, 0.8, 2.5, 0.2];
        let fz = f(&z).unwrap();
        let j = jacobian(&mut f, &z, &fz, 1e-4, None).unwrap();
        let exact = [
            [2.0 * z[0], 1.0, 0.0, 0.0, 0.0],
            [0.0, 3.0 * z[1] * z[1], 0.0, 0.0, 1.0],
            [0.0, 0.0, z[3], z[2], 0.0],
            [1.0, 0.0, 0.0, 1.0, 0.0],
            [z[2] - 0.5, 0.0, z[0], 0.0, 1.0],
        ];
        for r in 0..5 {
            for c in 0..5 {
                // forward difference: error ≤ ½ |f''| ε with ε = 1e-4 |z_c|
                assert!(
                    (j[r][c] - exact[r][c]).abs() < 1e-3,
                    "J[{r}][{c}] {} vs {}",
                    j[r][c],
                    exact[r][c]
                );
            }
        }
        let out = newton(&mut f, z, &NewtonOptions::default(), None, None).unwrap();
        let Outcome::Converged { z, iterations, .. } = out else {
            panic!("{out:?}")
        };
        assert!(iterations < 20);
        for i in 0..5 {
            assert!((z[i] - root[i]).abs() < 1e-9, "z {z:?}");
        }
    }

    /// A bound on z[0] that cuts off the root: Newton reports the exit
    /// toward it instead of converging elsewhere (f = z − 2 componentwise,
    /// root z0 = 2 above the bound 1).
    #[test]
    fn bounded_iteration_reports_exit() {
        let mut f = |z: &[f64; 5]| -> Result<[f64; 5], CurvingError> { Ok(std::array::from_fn(|i| z[i] - 2.0)) };
        let bounds = Bounds {
            lo: -1.0,
            hi: 1.0,
            max_step: 0.5,
        };
        let out = newton(&mut f, [0.0; 5], &NewtonOptions::default(), Some(bounds), None).unwrap();
        assert!(matches!(out, Outcome::Exit { high: true, .. }), "{out:?}");
    }
}
