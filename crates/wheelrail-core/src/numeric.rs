//! Scalar root finding: the one regula falsi (Illinois) and the one
//! bisection every wheelrail crate uses.
//!
//! # Illinois regula falsi
//!
//! On a bracket `[lo, hi]` with `f(lo)` and `f(hi)` of opposite sign, the
//! next iterate is the secant through the two ends,
//!
//! ```text
//!   x = (lo f(hi) − hi f(lo)) / (f(hi) − f(lo))
//! ```
//!
//! which replaces the end of the same sign. Plain regula falsi keeps one
//! end for ever on a convex `f` and converges linearly; the Illinois
//! modification halves the function value kept at an end that survives two
//! steps in a row, which restores superlinear convergence (order ≈ 1.44)
//! while the root stays bracketed (Dowell & Jarratt 1971).
//!
//! The caller says when an iterate is good enough (`converged(x, f(x))`):
//! our users stop on a physical residual (a load to 1e-7 of itself, a force
//! to 1e-6 of μN), not on `|f|` of the transformed function the iteration
//! runs on. The function may fail (`Result`): a boundary-element solve
//! inside it is passed through as [`RootError::Function`].
//!
//! # References
//! * M. Dowell, P. Jarratt, A modified regula falsi method for computing the
//!   root of an equation, *BIT* 11 (1971) 168–174.

use crate::fmt::Sig;
use thiserror::Error;

/// Why a root was not found.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum RootError<E = std::convert::Infallible> {
    /// `f(lo)` and `f(hi)` have the same sign (or one is not finite).
    #[error("the root is not bracketed: f({}) = {} and f({}) = {} do not differ in sign", Sig(*.lo), Sig(*.f_lo), Sig(*.hi), Sig(*.f_hi))]
    NotBracketed {
        /// one end of the interval
        lo: f64,
        /// f at `lo`
        f_lo: f64,
        /// the other end
        hi: f64,
        /// f at `hi`
        f_hi: f64,
    },
    /// The iteration did not satisfy the caller's test in `iterations` steps.
    #[error("not converged in {iterations} iterations: last iterate {}, residual f = {}", Sig(*.last), Sig(*.residual))]
    NotConverged {
        /// iterations done
        iterations: usize,
        /// the last iterate x
        last: f64,
        /// f at the last iterate
        residual: f64,
    },
    /// The function itself failed.
    #[error(transparent)]
    Function(E),
}

/// Two points with function values of opposite sign (or one of them zero).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bracket {
    /// one end
    pub lo: f64,
    /// f at `lo`
    pub f_lo: f64,
    /// the other end (need not be larger than `lo`)
    pub hi: f64,
    /// f at `hi`
    pub f_hi: f64,
}

impl Bracket {
    /// A bracket of already evaluated ends; [`RootError::NotBracketed`]
    /// unless `f_lo · f_hi ≤ 0` and both are finite.
    pub fn new<E>(lo: f64, f_lo: f64, hi: f64, f_hi: f64) -> Result<Bracket, RootError<E>> {
        let finite = lo.is_finite() && hi.is_finite() && f_lo.is_finite() && f_hi.is_finite();
        if !finite || f_lo.signum() == f_hi.signum() && f_lo != 0.0 && f_hi != 0.0 {
            return Err(RootError::NotBracketed { lo, f_lo, hi, f_hi });
        }
        Ok(Bracket { lo, f_lo, hi, f_hi })
    }
}

/// A root found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Root {
    /// the accepted iterate x
    pub x: f64,
    /// f(x)
    pub residual: f64,
    /// function evaluations done (the bracket's ends not counted)
    pub iterations: usize,
}

/// The root of `f` inside `bracket` by Illinois regula falsi (module docs),
/// stopping at the first iterate `x` with `converged(x, f(x))` (an end of
/// the bracket where `f` is exactly 0 is returned at once). At most
/// `max_iterations` evaluations; then [`RootError::NotConverged`] with the
/// last iterate.
pub fn illinois<E>(
    mut f: impl FnMut(f64) -> Result<f64, E>,
    bracket: Bracket,
    max_iterations: usize,
    mut converged: impl FnMut(f64, f64) -> bool,
) -> Result<Root, RootError<E>> {
    let Bracket {
        lo: mut a,
        f_lo: mut fa,
        hi: mut b,
        f_hi: mut fb,
    } = Bracket::new::<E>(bracket.lo, bracket.f_lo, bracket.hi, bracket.f_hi)?;
    for (x, fx) in [(a, fa), (b, fb)] {
        if fx == 0.0 {
            return Ok(Root {
                x,
                residual: 0.0,
                iterations: 0,
            });
        }
    }
    // which end was kept last: -1 a, +1 b
    let mut kept = 0i8;
    let mut last = (a, fa);
    for k in 1..=max_iterations {
        let x = (a * fb - b * fa) / (fb - fa);
        let fx = f(x).map_err(RootError::Function)?;
        last = (x, fx);
        if converged(x, fx) || fx == 0.0 {
            return Ok(Root {
                x,
                residual: fx,
                iterations: k,
            });
        }
        if (fx > 0.0) == (fb > 0.0) {
            (b, fb) = (x, fx);
            if kept == -1 {
                fa *= 0.5;
            }
            kept = -1;
        } else {
            (a, fa) = (x, fx);
            if kept == 1 {
                fb *= 0.5;
            }
            kept = 1;
        }
    }
    Err(RootError::NotConverged {
        iterations: max_iterations,
        last: last.0,
        residual: last.1,
    })
}

/// The root of the infallible `f` on `[a, b]` by Illinois regula falsi,
/// converged where `|f(x)| ≤ tolerance`.
pub fn find_root(
    mut f: impl FnMut(f64) -> f64,
    a: f64,
    b: f64,
    tolerance: f64,
    max_iterations: usize,
) -> Result<Root, RootError> {
    let bracket = Bracket::new(a, f(a), b, f(b))?;
    illinois(|x| Ok(f(x)), bracket, max_iterations, |_, fx| fx.abs() <= tolerance)
}

/// A root of `f` on `[a, b]` where `f(a)` and `f(b)` differ in sign, by
/// bisection to an interval width of `tol` (at most 200 halvings); the
/// midpoint of the last interval. Robust where `f` is only continuous (a
/// crossing of sampled curves); no bracket check: with no sign change it
/// returns a point near an end.
pub fn bisect(mut f: impl FnMut(f64) -> f64, mut a: f64, mut b: f64, tol: f64) -> f64 {
    let mut fa = f(a);
    for _ in 0..200 {
        if (b - a).abs() <= tol {
            break;
        }
        let m = 0.5 * (a + b);
        let fm = f(m);
        if fm == 0.0 {
            return m;
        }
        if (fm < 0.0) == (fa < 0.0) {
            a = m;
            fa = fm;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

/// Minimiser of a unimodal `f` on `[a, b]` by golden-section search, to an
/// interval width of `tol`.
pub fn golden_min(mut f: impl FnMut(f64) -> f64, mut a: f64, mut b: f64, tol: f64) -> f64 {
    const G: f64 = 0.618_033_988_749_894_9;
    let mut c = b - G * (b - a);
    let mut d = a + G * (b - a);
    let (mut fc, mut fd) = (f(c), f(d));
    while (b - a).abs() > tol {
        if fc < fd {
            b = d;
            d = c;
            fd = fc;
            c = b - G * (b - a);
            fc = f(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + G * (b - a);
            fd = f(d);
        }
    }
    0.5 * (a + b)
}
