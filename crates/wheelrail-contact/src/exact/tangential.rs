//! The tangential contact problem of the exact theory: Coulomb friction on
//! a given contact area and pressure, for **steady rolling** and for the
//! **transient shift** of bodies at rest (Kalker 1990, ch. 5; Johnson 1985
//! §7.1 for the shift, §8.2 for rolling).
//!
//! # Unknowns and the friction law
//!
//! The traction `t = (tx, ty)` \[Pa\] on the wheel is piecewise constant on
//! the elements of the [`Grid`]; it vanishes outside the contact area
//! (elements with pressure p ≤ 0, the *exterior*). On each contact element
//! `k` with the traction bound `g_k = μ p_k` Coulomb's law reads
//!
//! ```text
//! |t_k| ≤ g_k;    |t_k| < g_k ⇒ s_k = 0;    s_k ≠ 0 ⇒ t_k = −g_k s_k/|s_k|       (T1)
//! ```
//!
//! with `s_k` the slip of the wheel over the rail at the element centre.
//! The normal ↔ tangential coupling is dropped (quasi-identical materials,
//! Kalker's difference parameter K = 0; [`super::influence`]): the
//! pressure is the normal solution's and does not change.
//!
//! # Steady rolling: the slip
//!
//! In the contact frame the material of both bodies flows through the patch
//! from the leading edge x = +a toward −x at the rolling speed V. Let
//! `u(x, y) = u_wheel − u_rail` be the tangential displacement difference
//! caused by the traction on the wheel (`u = A t`, [`Compliance::tangential`]).
//! A material particle at (x, y) has the slip velocity of the rigid motion,
//! `V w = V (ξ − φ y, η + φ x)` (docs/conventions.md, Kalker's creepages:
//! the wheel's material relative to the rail's), plus the rate of change of
//! its elastic displacement difference, `Du/Dt = ∂u/∂t − V ∂u/∂x = −V ∂u/∂x`
//! in steady state. So the slip per unit rolling speed is
//!
//! ```text
//! s = w − ∂u/∂x                                                                (T2)
//! ```
//!
//! (Kalker 1990 ch. 5; the same law as FASTSIM's, [`crate::creep::fastsim`]
//! eq. F1). It is discretised upwind, as Kalker's time-stepping form with
//! the step `VΔt = dx`: a particle at element (i, j) came from element
//! (i + 1, j) one step before, so
//!
//! ```text
//! s_(i,j) = w_(i,j) + (u_(i,j) − u_(i+1,j)) / dx                               (T3)
//! ```
//!
//! (Kalker's `ξ + (u(x) − u(x + dx))/dx`: with `u = A t` this is the block
//! Toeplitz operator `L` with coefficients `D(di, dj) = (A(di, dj) −
//! A(di + 1, dj))/dx` \[1/Pa\], non-symmetric). The leading column
//! i = nx − 1 needs u outside the grid, so contact there is refused
//! ([`ExactError::ContactAtGridEdge`]); the normal solver refuses it too.
//!
//! **Spin offset** ([`TangentialOptions::spin_offset`], rolling only): the
//! spin part of the rigid slip may be taken a fraction f of an element
//! upstream of the centre,
//!
//! ```text
//! w_(i,j) = (ξ − φ y_j,  η + φ (x_i + f dx))                                   (T2a)
//! ```
//!
//! CONTACT does this with f = `facphi`, default 1/6 (read in
//! `src/m_sinput.f90`; applied in `set_tang_rhs` of `src/m_sdis.f90` as
//! `xofs_dq = cos χ · dq · facphi`, `w_y = (x + xofs_dq − spinxo) φ + η`,
//! with dq = dx in steady rolling; repository `eve70a/CONTACT`). It is a
//! first-order term in dx: both choices converge to the same continuum
//! limit. Our default is f = 0; f = 1/6 reproduces CONTACT's published
//! numbers (tests/exact_tangential.rs, `contact_exact_case1`).
//!
//! Check of the sign: in full stick s = 0, so ∂u/∂x = w, and with the
//! traction free at the leading edge u grows toward the trailing edge as
//! −w (a − x) (for a local compliance u = L t, FASTSIM's, exactly
//! t = −w (a − x)/L); u = A t with A positive definite makes t point like u,
//! against w: the force on the wheel opposes the wheel's slip (tested
//! against Kalker's linear theory, Fx = −c²GC11 ξ).
//!
//! # Transient shift (Cattaneo, Mindlin)
//!
//! Bodies pressed together at rest and then shifted rigidly by
//! `(sx, sy)` \[m\] and turned by θ \[rad\] about the normal (the wheel relative
//! to the rail) from an unloaded tangential state (u_previous = 0): the slip
//! distance \[m\] is
//!
//! ```text
//! s = (sx − θ y, sy + θ x) + u − u_previous,      u_previous = 0               (T4)
//! ```
//!
//! with `L = A` (symmetric positive definite).
//!
//! # Solver: semi-smooth Newton on the projection form
//!
//! (T1) is equivalent, for any ρ > 0, to the fixed point of the projection
//! onto the disc of radius g (Alart & Curnier 1991):
//!
//! ```text
//! F_k(t) = t_k − P_{g_k}(t_k − ρ s_k(t)) = 0,    P_g(z) = z min(1, g/|z|)      (T5)
//! ```
//!
//! with ρ = ρ_k = 1/L_self,k \[Pa\] (the mean of the two diagonal
//! self-coefficients of L at element k, the same for every element of the
//! translation-invariant half-space), so that `F` is the update of one projected Jacobi step and has the
//! units of a traction. Newton's method with the generalised Jacobian of
//! (T5): with `z = t − ρ s`, an element with |z| ≤ g (stick) has the row
//! `ρ (L dt)_k`, an element with |z| > g (slip) the row
//! `dt_k − Π_k (dt_k − ρ (L dt)_k)`, `Π_k = (g/|z|)(I − ẑ ẑᵀ)`. The linear
//! system `J d = −F` is solved matrix-free by restarted GMRES (products of
//! L by the operator, the FFT of [`super::Influence`] for the half-space),
//! right-preconditioned by the same
//! Jacobian with L replaced by its local part (blocks asked of the
//! operator per element pair, [`Compliance::block`]): the 2×2 self block and, for
//! rolling, the couplings to the upstream elements (i + 1 … i + m, j) of
//! the same strip, which is a block-triangular march from the leading edge
//! (a Gauss–Seidel sweep in the rolling direction, as Kalker's and
//! Vollebregt's solvers do), O(n). The default takes the direct upstream
//! neighbour only (m = 1: at 64 × 64, 122 GMRES iterations against 262 for
//! m = 4 and 412 for the 2×2 blocks alone). The inner tolerance follows
//! Eisenstat & Walker (1996); a backtracking line search on ‖F‖₂ safeguards
//! each step. **Nested iteration**: Newton starts from the solution on the
//! grid coarsened by 2 (pressure averaged over 2 × 2 children, tolerance
//! 1e-4, recursively while both counts are even and ≥ 32, the coarse
//! operator from [`Compliance::coarsen`]; skipped when it returns `None`), interpolated
//! bilinearly from the coarse contact elements; this halves the fine-grid
//! Newton steps (128 × 128: 6 instead of 17). The coarse start is skipped
//! silently (Newton then starts from t = 0, slower but with the same
//! result) when the coarse problem fails, in particular in rolling when
//! the fine contact reaches column nx − 2: that column's coarse parent is
//! the coarse grid's leading column, where contact is refused.
//!
//! **Warm start** ([`solve_rolling_from`]): Newton may instead start from
//! a given traction on the same grid, e.g. the solution of a nearby
//! creepage or pressure (a Newton iteration of the curving solver, whose
//! Jacobian columns change one unknown by 1e-4 of its scale). The start
//! is projected onto the current bound; if Newton does not converge from
//! it, the solve is repeated from the nested start.
//!
//! **Failure modes.** The line search accepts the step α < 1/64 even
//! when ‖F‖₂ grows (to leave a kink of the projection); if the best ‖F‖₂
//! has not fallen (by 1e-6 relative) for [`STAGNATION_STEPS`] = 5
//! Newton steps, the solve ends in [`ExactError::NotConverged`] with the
//! last residual instead of running all `max_newton` steps. The residual
//! of a converged solve bottoms out at about 5e-15 (rounding), so a
//! tolerance below [`MIN_TOLERANCE`] = 1e-13 is refused
//! ([`ExactError::InvalidOption`]). The problem is positively homogeneous
//! of degree 1 in (t, w, g): it is solved for t/τ_scale (w and g divided
//! by τ_scale), so that the squares in ‖F‖₂ and in GMRES neither underflow
//! nor overflow (ξ = 1e-300 gives Fx = −c²GC11ξ, not 0).
//!
//! **Convergence criterion**: `max_k |F_k| / τ_scale ≤ tolerance`, i.e.
//! the friction-law residual, which is also the size of the next projected
//! Jacobi update ‖Δt‖∞, relative to the traction scale
//! `τ_scale = min(μ p_max, ρ max_k |w_k|)`: the largest traction bound, or,
//! for creepages so small that the traction stays far below it, the
//! traction of one Jacobi step from rest (so that the linear regime is
//! solved to the same relative accuracy). The
//! solution reports the Newton iterations, the GMRES iterations and the
//! final residual; failure to converge is [`ExactError::NotConverged`] with
//! the last residual.
//!
//! # References
//!
//! - J.J. Kalker, *Three-Dimensional Elastic Bodies in Rolling Contact*,
//!   Kluwer 1990, §§5.1–5.3 (discretisation of steady rolling and shift).
//! - K.L. Johnson, *Contact Mechanics*, CUP 1985, §7.1 (Cattaneo–Mindlin),
//!   §8.2 (Carter).
//! - P. Alart, A. Curnier, A mixed formulation for frictional contact
//!   problems prone to Newton like solution methods, Comput. Methods Appl.
//!   Mech. Engrg. 92 (1991) 353–375.
//! - Y. Saad, M.H. Schultz, GMRES, SIAM J. Sci. Stat. Comput. 7 (1986)
//!   856–869.
//! - S.C. Eisenstat, H.F. Walker, Choosing the forcing terms in an inexact
//!   Newton method, SIAM J. Sci. Comput. 17 (1996) 16–32.
//! - E.A.H. Vollebregt, *User guide for CONTACT* (Vtech CMCC report 20-01)
//!   and the papers cited there (ConvexGS, SteadyGS), read for the
//!   discretisation.

use super::compliance::{coarse_grid, Compliance};
use super::error::ExactError;
use super::grid::Grid;
use crate::creep::Creepage;

/// The smallest accepted [`TangentialOptions::tolerance`]: the residual
/// max_k |F_k| / τ_scale of a converged solve bottoms out at about 5e-15
/// (rounding in the FFT products), so a tolerance below 1e-13 could only
/// end in [`ExactError::NotConverged`].
pub const MIN_TOLERANCE: f64 = 1e-13;

/// Newton steps without a decrease of ‖F‖₂ after which the solver gives up
/// ([`ExactError::NotConverged`] with the last residual; module docs).
pub const STAGNATION_STEPS: usize = 5;

/// Options of the tangential solver.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TangentialOptions {
    /// tolerance of max_k |F_k| / τ_scale (module docs) [-]
    pub tolerance: f64,
    /// maximum number of Newton iterations
    pub max_newton: usize,
    /// maximum number of GMRES iterations per Newton step
    pub max_linear: usize,
    /// GMRES restart length
    pub restart: usize,
    /// upstream elements of the same strip in the preconditioner (rolling; 0 = block Jacobi)
    pub band: usize,
    /// start from the solution on the grid coarsened by 2 (recursively,
    /// while both counts are even and ≥ 32): nested iteration (module docs)
    pub nested: bool,
    /// rolling only: the spin part of the rigid slip is evaluated at
    /// x + f·dx, w = (ξ − φy, η + φ(x + f·dx)) (module docs, T2a) [-],
    /// `f` a fraction of the element length dx; 0 (default) evaluates it at
    /// the element centre, CONTACT uses 1/6 (its `facphi`)
    pub spin_offset: f64,
}

impl Default for TangentialOptions {
    fn default() -> Self {
        TangentialOptions {
            tolerance: 1e-8,
            max_newton: 60,
            max_linear: 400,
            restart: 150,
            band: 1,
            nested: true,
            spin_offset: 0.0,
        }
    }
}

impl TangentialOptions {
    /// Checks the tolerance, the iteration counts and the spin offset
    /// ([`ExactError::InvalidOption`] naming the option).
    pub fn validate(&self) -> Result<(), ExactError> {
        let bad = |name, value: f64, expected| Err(ExactError::InvalidOption { name, value, expected });
        if !(self.tolerance >= MIN_TOLERANCE && self.tolerance < 1.0) {
            return bad("tolerance", self.tolerance, "1e-13 ≤ tolerance < 1");
        }
        if self.spin_offset.is_nan() || self.spin_offset.abs() > 1.0 {
            return bad(
                "spin_offset",
                self.spin_offset,
                "−1 ≤ spin_offset ≤ 1 (a fraction of dx)",
            );
        }
        if self.max_newton == 0 {
            return bad("max_newton", 0.0, "≥ 1");
        }
        if self.max_linear == 0 {
            return bad("max_linear", 0.0, "≥ 1");
        }
        if self.restart == 0 {
            return bad("restart", 0.0, "≥ 1");
        }
        Ok(())
    }
}

/// A rigid tangential shift of the wheel relative to the rail from the
/// unloaded state (module docs, T4).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RigidShift {
    /// shift along x \[m\]
    pub sx: f64,
    /// shift along y \[m\]
    pub sy: f64,
    /// rotation about the normal z \[rad\]
    pub rotation: f64,
}

/// State of one element of the tangential solution.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ElementState {
    /// outside the contact area (p ≤ 0): no traction
    Exterior,
    /// adhesion: |t| ≤ μp and no slip
    Stick,
    /// slip: t = −μp s/|s|
    Slip,
}

/// Which tangential problem (module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Kind {
    /// steady rolling, slip per rolling speed [-] (T3)
    Rolling,
    /// transient shift from rest, slip distance \[m\] (T4)
    Shift,
}

/// The solution of the tangential problem. Fields are per element of the
/// grid (flat index k = i + nx j).
#[derive(Clone, Debug, PartialEq)]
pub struct TangentialSolution {
    /// tx \[Pa\]: traction on the wheel along x
    pub tx: Vec<f64>,
    /// ty \[Pa\]: traction on the wheel along y
    pub ty: Vec<f64>,
    /// slip of the wheel over the rail along x: per rolling speed [-] for
    /// rolling, a distance \[m\] for a shift; 0 outside the contact area
    pub slip_x: Vec<f64>,
    /// slip along y (as `slip_x`)
    pub slip_y: Vec<f64>,
    /// exterior, stick or slip
    pub state: Vec<ElementState>,
    /// Fx \[N\]: Σ tx dA, on the wheel
    pub fx: f64,
    /// Fy \[N\]: Σ ty dA, on the wheel
    pub fy: f64,
    /// Mz [N·m]: Σ (x ty − y tx) dA about the grid origin and z (out of the rail into the wheel), on the wheel
    pub mz: f64,
    /// Newton iterations
    pub iterations: usize,
    /// GMRES iterations, all Newton steps together
    pub linear_iterations: usize,
    /// final max_k |F_k| / τ_scale (module docs)
    pub residual: f64,
}

impl TangentialSolution {
    /// Number of elements in stick.
    pub fn n_stick(&self) -> usize {
        self.state.iter().filter(|s| **s == ElementState::Stick).count()
    }

    /// Number of elements in slip.
    pub fn n_slip(&self) -> usize {
        self.state.iter().filter(|s| **s == ElementState::Slip).count()
    }
}

/// Steady rolling with creepages (ξ, η, φ) and friction μ on the contact
/// area where `pressure` \[Pa\] (per element, e.g. `NormalSolution::pressure`)
/// is positive (module docs, T3).
///
/// # Errors
/// [`ExactError::LengthMismatch`], [`ExactError::NonFiniteInput`] for bad
/// fields or creepages, [`ExactError::InvalidOption`] for μ ≤ 0 or bad
/// options, [`ExactError::ContactAtGridEdge`] for pressure in the leading
/// column i = nx − 1, [`ExactError::NotConverged`] with the last residual.
pub fn solve_rolling<C: Compliance + ?Sized>(
    influence: &C,
    pressure: &[f64],
    friction: f64,
    creepage: Creepage,
    options: &TangentialOptions,
) -> Result<TangentialSolution, ExactError> {
    solve_rolling_from(influence, pressure, friction, creepage, options, None)
}

/// A traction field to start the tangential solver from (a warm start):
/// `tx`, `ty` \[Pa\] per element of the same grid (flat index), e.g. the
/// [`TangentialSolution`] of a nearby creepage or pressure.
#[derive(Clone, Copy, Debug)]
pub struct TractionStart<'a> {
    /// tx \[Pa\] on the wheel
    pub tx: &'a [f64],
    /// ty \[Pa\] on the wheel
    pub ty: &'a [f64],
}

/// [`solve_rolling`] started from `start` instead of the coarse grid's
/// solution (module docs, "Warm start"). The start is projected onto the
/// traction bound of the current pressure; elements outside the contact
/// area are ignored. A warm start changes only the iterations, never the
/// converged solution (beyond the tolerance); if the warm-started Newton
/// iteration does not converge, the solve is repeated from the usual
/// (nested) start. A start of the wrong length is ignored.
pub fn solve_rolling_from<C: Compliance + ?Sized>(
    influence: &C,
    pressure: &[f64],
    friction: f64,
    creepage: Creepage,
    options: &TangentialOptions,
    start: Option<TractionStart>,
) -> Result<TangentialSolution, ExactError> {
    let n = influence.grid().len();
    // no creepage, no traction: the residual scale ρ max|w| is zero, so a
    // warm start would be accepted as converged whatever it holds
    let creeping = creepage.xi != 0.0 || creepage.eta != 0.0 || creepage.phi != 0.0;
    let start = start.filter(|st| creeping && st.tx.len() == n && st.ty.len() == n);
    solve_kind(
        influence,
        pressure,
        friction,
        TangentialProblem::Rolling(creepage),
        None,
        options,
        start,
    )
}

/// The three scalars of a creepage or a rigid shift are finite
/// (`NonFiniteInput` with index `usize::MAX`: not a field element).
fn all_finite(values: [f64; 3]) -> Result<(), ExactError> {
    match values.into_iter().find(|v| !v.is_finite()) {
        Some(value) => Err(ExactError::NonFiniteInput {
            index: usize::MAX,
            value,
        }),
        None => Ok(()),
    }
}

/// Transient shift from rest: rigid shift and rotation `shift` of the
/// wheel relative to the rail, friction μ, on the contact area where
/// `pressure` \[Pa\] is positive (module docs, T4).
///
/// # Errors
/// As [`solve_rolling`], except that contact may touch the grid edge.
pub fn solve_shift<C: Compliance + ?Sized>(
    influence: &C,
    pressure: &[f64],
    friction: f64,
    shift: RigidShift,
    options: &TangentialOptions,
) -> Result<TangentialSolution, ExactError> {
    solve_kind(
        influence,
        pressure,
        friction,
        TangentialProblem::Shift(shift),
        None,
        options,
        None,
    )
}

/// An extra tangential displacement difference \[m\] per grid element,
/// (u_x, u_y), that does not depend on the traction (the coupling
/// displacement `A_tn p` of [`super::coupled`]): it adds to `u` in the slip
/// (T3 or T4).
pub(crate) type ExtraDisplacement<'a> = Option<(&'a [f64], &'a [f64])>;

/// [`solve_rolling_from`] and [`solve_shift`], with an extra displacement
/// (for the coupled outer iteration): the start (warm) if given, and if
/// Newton does not converge from it, the usual (nested) start. The
/// rolling slip's spin part is taken at x + f·dx (T2a).
#[allow(clippy::too_many_arguments)]
pub(crate) fn solve_kind<C: Compliance + ?Sized>(
    influence: &C,
    pressure: &[f64],
    friction: f64,
    problem: TangentialProblem,
    extra: ExtraDisplacement,
    options: &TangentialOptions,
    start: Option<TractionStart>,
) -> Result<TangentialSolution, ExactError> {
    match problem {
        TangentialProblem::Rolling(creepage) => {
            all_finite([creepage.xi, creepage.eta, creepage.phi])?;
            options.validate()?;
            let x_offset = options.spin_offset * influence.grid().dx;
            let rigid = |x: f64, y: f64| {
                (
                    creepage.xi - creepage.phi * y,
                    creepage.eta + creepage.phi * (x + x_offset),
                )
            };
            if let Some(st) = start {
                match solve(
                    influence,
                    pressure,
                    friction,
                    Kind::Rolling,
                    &rigid,
                    extra,
                    options,
                    Some(st),
                ) {
                    Err(ExactError::NotConverged { .. }) => {}
                    other => return other,
                }
            }
            solve(
                influence,
                pressure,
                friction,
                Kind::Rolling,
                &rigid,
                extra,
                options,
                None,
            )
        }
        TangentialProblem::Shift(shift) => {
            all_finite([shift.sx, shift.sy, shift.rotation])?;
            let rigid = |x: f64, y: f64| (shift.sx - shift.rotation * y, shift.sy + shift.rotation * x);
            if let Some(st) = start {
                match solve(
                    influence,
                    pressure,
                    friction,
                    Kind::Shift,
                    &rigid,
                    extra,
                    options,
                    Some(st),
                ) {
                    Err(ExactError::NotConverged { .. }) => {}
                    other => return other,
                }
            }
            solve(influence, pressure, friction, Kind::Shift, &rigid, extra, options, None)
        }
    }
}

/// Which tangential problem, with its data (for [`super::coupled`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TangentialProblem {
    /// steady rolling with these creepages ([`solve_rolling`])
    Rolling(Creepage),
    /// transient shift from rest ([`solve_shift`])
    Shift(RigidShift),
}

#[allow(clippy::too_many_arguments)]
fn solve<C: Compliance + ?Sized>(
    influence: &C,
    pressure: &[f64],
    friction: f64,
    kind: Kind,
    rigid: &dyn Fn(f64, f64) -> (f64, f64),
    extra: ExtraDisplacement,
    options: &TangentialOptions,
    start: Option<TractionStart>,
) -> Result<TangentialSolution, ExactError> {
    options.validate()?;
    let grid = influence.grid();
    let n = grid.len();
    if pressure.len() != n {
        return Err(ExactError::LengthMismatch {
            expected: n,
            got: pressure.len(),
        });
    }
    if let Some((index, &value)) = pressure.iter().enumerate().find(|(_, p)| !p.is_finite()) {
        return Err(ExactError::NonFiniteInput { index, value });
    }
    if !(friction > 0.0 && friction.is_finite()) {
        return Err(ExactError::InvalidOption {
            name: "friction",
            value: friction,
            expected: "0 < μ < ∞",
        });
    }
    let p_max = pressure.iter().fold(0.0_f64, |m, &p| m.max(p));
    if kind == Kind::Rolling {
        let lead: Vec<f64> = (0..grid.ny)
            .map(|j| pressure[grid.index(grid.nx - 1, j)])
            .filter(|&p| p > 0.0)
            .collect();
        if !lead.is_empty() {
            return Err(ExactError::ContactAtGridEdge {
                n_edge: lead.len(),
                p_edge_max: lead.iter().fold(0.0_f64, |m, &p| m.max(p)),
                p_max,
            });
        }
    }
    if let Some((ex, ey)) = extra {
        if ex.len() != n || ey.len() != n {
            return Err(ExactError::LengthMismatch {
                expected: n,
                got: if ex.len() != n { ex.len() } else { ey.len() },
            });
        }
    }
    let mut solver = Solver::new(influence, pressure, friction, kind, grid, rigid, extra, options);
    // the start: given (warm), or the coarse grid's solution (nested), or zero;
    // `run` projects it onto the bound
    let coarse;
    let initial = match start {
        Some(st) => Some((st.tx, st.ty)),
        None => {
            coarse = coarse_start(influence, pressure, friction, kind, rigid, extra, options);
            coarse.as_ref().map(|c| (c.0.as_slice(), c.1.as_slice()))
        }
    };
    if let Some((tx, ty)) = initial {
        for (c, &k) in solver.elems.iter().enumerate() {
            solver.t[2 * c] = tx[k];
            solver.t[2 * c + 1] = ty[k];
        }
    }
    // traction scale of the criterion: the bound μ p_max, or the traction
    // ρ |w| of one Jacobi step from rest when the creepage is so small that
    // the traction stays far below the bound (module docs)
    let rho_w_max = (0..solver.elems.len()).fold(0.0_f64, |m, c| {
        m.max(solver.rho[c] * solver.w[2 * c].abs().max(solver.w[2 * c + 1].abs()))
    });
    let scale = (friction * p_max).min(rho_w_max);
    // the problem is positively homogeneous of degree 1 in (t, w, g): solve
    // it for t/τ_scale, so that no square of a residual under- or overflows
    // (creepage 1e-300 and 1e+300 alike)
    let sigma = if scale > 0.0 && scale.is_finite() { scale } else { 1.0 };
    // 1/σ overflows for a subnormal σ (creepages near 5e-324): scale in two
    // exact powers of two, so that every scaled quantity stays finite
    if (1.0 / sigma).is_finite() {
        solver.rescale(1.0 / sigma);
    } else {
        let pre = 2f64.powi(600);
        solver.rescale(pre);
        solver.rescale(1.0 / (sigma * pre));
    }
    if scale.is_nan() || scale <= 0.0 {
        // no rigid slip at all: the solution is t = 0, whatever the start held
        solver.t.iter_mut().for_each(|v| *v = 0.0);
    }
    let (iterations, linear_iterations, residual) = solver.run(options, if scale > 0.0 { 1.0 } else { 0.0 })?;
    Ok(solver.into_solution(iterations, linear_iterations, residual, sigma))
}

/// The traction of the problem on the grid coarsened by 2 (pressure and
/// extra displacement averaged over the 2 × 2 children, the operator's
/// [`Compliance::coarsen`]), injected into the fine grid; `None` if the
/// grid or the operator cannot be coarsened or the coarse problem fails.
fn coarse_start<C: Compliance + ?Sized>(
    influence: &C,
    pressure: &[f64],
    friction: f64,
    kind: Kind,
    rigid: &dyn Fn(f64, f64) -> (f64, f64),
    extra: ExtraDisplacement,
    options: &TangentialOptions,
) -> Option<(Vec<f64>, Vec<f64>)> {
    let g = influence.grid();
    let (nx, ny) = (g.nx, g.ny);
    if !options.nested || nx < 32 || ny < 32 {
        return None;
    }
    let coarse = coarse_grid(g)?;
    let (cx, cy) = (coarse.nx, coarse.ny);
    let average = |f: &[f64]| -> Vec<f64> {
        let mut c = vec![0.0; coarse.len()];
        for jj in 0..cy {
            for ii in 0..cx {
                let (i, j) = (2 * ii, 2 * jj);
                c[coarse.index(ii, jj)] =
                    0.25 * (f[g.index(i, j)] + f[g.index(i + 1, j)] + f[g.index(i, j + 1)] + f[g.index(i + 1, j + 1)]);
            }
        }
        c
    };
    let p = average(pressure);
    let coarse_extra = extra.map(|(ex, ey)| (average(ex), average(ey)));
    let coarse_influence = influence.coarsen()?;
    if *coarse_influence.grid() != coarse {
        return None;
    }
    let coarse_options = TangentialOptions {
        tolerance: options.tolerance.max(1e-4),
        ..*options
    };
    let sol = solve(
        &*coarse_influence,
        &p,
        friction,
        kind,
        rigid,
        coarse_extra.as_ref().map(|(x, y)| (x.as_slice(), y.as_slice())),
        &coarse_options,
        None,
    )
    .ok()?;
    // bilinear interpolation between the coarse centres, from coarse
    // contact elements only (weights renormalised), so that the start is
    // smooth where the traction is
    let mut tx = vec![0.0; g.len()];
    let mut ty = vec![0.0; g.len()];
    let neighbours = |i: usize, n: usize| -> [(usize, f64); 2] {
        // fine index i sits at coarse coordinate i/2 − 1/4
        let ic = i / 2;
        let other = if i.is_multiple_of(2) {
            ic.checked_sub(1)
        } else {
            Some(ic + 1).filter(|&o| o < n)
        };
        match other {
            Some(o) => [(ic, 0.75), (o, 0.25)],
            None => [(ic, 1.0), (ic, 0.0)],
        }
    };
    for j in 0..ny {
        let wy = neighbours(j, cy);
        for i in 0..nx {
            if pressure[g.index(i, j)] <= 0.0 {
                continue;
            }
            let wx = neighbours(i, cx);
            let (mut sx, mut sy, mut sw) = (0.0, 0.0, 0.0);
            for &(jj, vy) in &wy {
                for &(ii, vx) in &wx {
                    let kc = coarse.index(ii, jj);
                    let w = vx * vy;
                    if w > 0.0 && p[kc] > 0.0 {
                        sx += w * sol.tx[kc];
                        sy += w * sol.ty[kc];
                        sw += w;
                    }
                }
            }
            if sw > 0.0 {
                tx[g.index(i, j)] = sx / sw;
                ty[g.index(i, j)] = sy / sw;
            }
        }
    }
    Some((tx, ty))
}

/// Per-element data of the generalised Jacobian (module docs).
#[derive(Clone, Copy, Debug, Default)]
struct JacRow {
    /// true: stick row ρ (L dt)_k
    stick: bool,
    /// Π = (g/|z|)(I − ẑẑᵀ), symmetric: (p11, p12, p22)
    pi: [f64; 3],
}

/// The solver's workspace; compact vectors hold (tx, ty) of the contact
/// elements interleaved.
struct Solver<'a, C: Compliance + ?Sized> {
    influence: &'a C,
    kind: Kind,
    grid: Grid,
    /// flat grid index of each contact element
    elems: Vec<usize>,
    /// compact index of each grid element, usize::MAX outside contact
    pos: Vec<usize>,
    /// traction bound μ p per contact element \[Pa\]
    bound: Vec<f64>,
    /// rigid slip per contact element (compact, interleaved)
    w: Vec<f64>,
    /// ρ_c = 1/L_self of each contact element \[Pa per unit slip\]
    rho: Vec<f64>,
    /// upstream elements in the preconditioner
    band: usize,
    /// local blocks of L per contact element c, at `c (band + 1) + m`:
    /// m = 0 self, m ≥ 1 upstream (i + m, j); [xx, xy, yx, yy]
    blocks: Vec<[f64; 4]>,
    jac: Vec<JacRow>,
    // full-grid scratch
    ftx: Vec<f64>,
    fty: Vec<f64>,
    fux: Vec<f64>,
    fuy: Vec<f64>,
    // compact state
    t: Vec<f64>,
    s: Vec<f64>,
    f: Vec<f64>,
    products: usize,
}

impl<'a, C: Compliance + ?Sized> Solver<'a, C> {
    #[allow(clippy::too_many_arguments)]
    fn new(
        influence: &'a C,
        pressure: &[f64],
        friction: f64,
        kind: Kind,
        grid: &Grid,
        rigid: &dyn Fn(f64, f64) -> (f64, f64),
        extra: ExtraDisplacement,
        options: &TangentialOptions,
    ) -> Self {
        let n = grid.len();
        let mut elems = Vec::new();
        let mut pos = vec![usize::MAX; n];
        let mut bound = Vec::new();
        let mut w = Vec::new();
        for j in 0..grid.ny {
            for i in 0..grid.nx {
                let k = grid.index(i, j);
                if pressure[k] > 0.0 {
                    pos[k] = elems.len();
                    elems.push(k);
                    bound.push(friction * pressure[k]);
                    let (mut wx, mut wy) = rigid(grid.x(i), grid.y(j));
                    if let Some((ex, ey)) = extra {
                        // the extra displacement's part of s = w + L t (T3, T4)
                        match kind {
                            Kind::Rolling if i + 1 < grid.nx => {
                                wx += (ex[k] - ex[k + 1]) / grid.dx;
                                wy += (ey[k] - ey[k + 1]) / grid.dx;
                            }
                            Kind::Rolling => {}
                            Kind::Shift => {
                                wx += ex[k];
                                wy += ey[k];
                            }
                        }
                    }
                    w.push(wx);
                    w.push(wy);
                }
            }
        }
        let band = match kind {
            Kind::Rolling => options.band.min(grid.nx),
            Kind::Shift => 0,
        };
        // the local blocks of L, asked of the operator per element pair:
        // rolling D(k, l) = (A(k, l) − A(k + 1, l))/dx (T3), shift A(k, l)
        let tt = |k: usize, l: usize| {
            let b = influence.block(k, l);
            [b[1][1], b[1][2], b[2][1], b[2][2]]
        };
        let mut blocks = Vec::with_capacity(elems.len() * (band + 1));
        let mut rho = Vec::with_capacity(elems.len());
        for &k in &elems {
            let i = k % grid.nx;
            for m in 0..=band {
                let l = k + m;
                let block = match kind {
                    Kind::Rolling if i + m < grid.nx && i + 1 < grid.nx => {
                        let (a, b) = (tt(k, l), tt(k + 1, l));
                        let r = 1.0 / grid.dx;
                        [
                            (a[0] - b[0]) * r,
                            (a[1] - b[1]) * r,
                            (a[2] - b[2]) * r,
                            (a[3] - b[3]) * r,
                        ]
                    }
                    Kind::Rolling => [0.0; 4],
                    Kind::Shift => tt(k, l),
                };
                blocks.push(block);
            }
            let b0 = blocks[blocks.len() - band - 1];
            rho.push(1.0 / (0.5 * (b0[0] + b0[3])));
        }
        let nc = elems.len();
        Solver {
            influence,
            kind,
            grid: *grid,
            elems,
            pos,
            bound,
            w,
            rho,
            band,
            blocks,
            jac: vec![JacRow::default(); nc],
            ftx: vec![0.0; n],
            fty: vec![0.0; n],
            fux: vec![0.0; n],
            fuy: vec![0.0; n],
            t: vec![0.0; 2 * nc],
            s: vec![0.0; 2 * nc],
            f: vec![0.0; 2 * nc],
            products: 0,
        }
    }

    /// Multiplies the rigid slip, the traction bounds and the traction by
    /// `r` (the problem is homogeneous of degree 1 in them).
    fn rescale(&mut self, r: f64) {
        self.w.iter_mut().for_each(|v| *v *= r);
        self.bound.iter_mut().for_each(|v| *v *= r);
        self.t.iter_mut().for_each(|v| *v *= r);
    }

    /// y = L x on the contact elements (T3 or T4 without the rigid part).
    fn apply_l(&mut self, x: &[f64], y: &mut [f64]) {
        for (c, &k) in self.elems.iter().enumerate() {
            self.ftx[k] = x[2 * c];
            self.fty[k] = x[2 * c + 1];
        }
        self.influence
            .tangential(&self.ftx, &self.fty, &mut self.fux, &mut self.fuy);
        self.products += 1;
        match self.kind {
            Kind::Rolling => {
                let r = 1.0 / self.grid.dx;
                for (c, &k) in self.elems.iter().enumerate() {
                    y[2 * c] = (self.fux[k] - self.fux[k + 1]) * r;
                    y[2 * c + 1] = (self.fuy[k] - self.fuy[k + 1]) * r;
                }
            }
            Kind::Shift => {
                for (c, &k) in self.elems.iter().enumerate() {
                    y[2 * c] = self.fux[k];
                    y[2 * c + 1] = self.fuy[k];
                }
            }
        }
    }

    /// s = w + L t and F = t − P(t − ρ s) for the traction `t`; returns ‖F‖₂ and max |F_k|.
    fn residual(&mut self, t: &[f64], s: &mut [f64], f: &mut [f64]) -> (f64, f64) {
        self.apply_l(t, s);
        let (mut sum, mut max) = (0.0, 0.0_f64);
        for c in 0..self.elems.len() {
            let (sx, sy) = (s[2 * c] + self.w[2 * c], s[2 * c + 1] + self.w[2 * c + 1]);
            s[2 * c] = sx;
            s[2 * c + 1] = sy;
            let (tx, ty) = (t[2 * c], t[2 * c + 1]);
            let rho = self.rho[c];
            let (zx, zy) = (tx - rho * sx, ty - rho * sy);
            let (px, py) = project(zx, zy, self.bound[c]);
            let (fx, fy) = (tx - px, ty - py);
            f[2 * c] = fx;
            f[2 * c + 1] = fy;
            let m = fx.hypot(fy);
            sum += m * m;
            max = max.max(m);
        }
        (sum.sqrt(), max)
    }

    /// The generalised Jacobian's rows at the current t, s.
    fn update_jacobian(&mut self) {
        for c in 0..self.elems.len() {
            let (zx, zy) = (
                self.t[2 * c] - self.rho[c] * self.s[2 * c],
                self.t[2 * c + 1] - self.rho[c] * self.s[2 * c + 1],
            );
            let g = self.bound[c];
            let nz = zx.hypot(zy);
            self.jac[c] = if nz <= g {
                JacRow {
                    stick: true,
                    pi: [0.0; 3],
                }
            } else {
                let (ex, ey) = (zx / nz, zy / nz);
                let r = g / nz;
                JacRow {
                    stick: false,
                    pi: [r * (1.0 - ex * ex), -r * ex * ey, r * (1.0 - ey * ey)],
                }
            };
        }
    }

    /// Newton iterations (module docs); returns (iterations, GMRES iterations, residual).
    fn run(&mut self, options: &TangentialOptions, scale: f64) -> Result<(usize, usize, f64), ExactError> {
        let nc = self.elems.len();
        if nc == 0 || scale <= 0.0 {
            return Ok((0, 0, 0.0));
        }
        let tol = options.tolerance;
        let mut t = std::mem::take(&mut self.t);
        let mut s = std::mem::take(&mut self.s);
        // the start (zero or the coarse grid's) within the bound
        for c in 0..nc {
            let (px, py) = project(t[2 * c], t[2 * c + 1], self.bound[c]);
            t[2 * c] = px;
            t[2 * c + 1] = py;
        }
        let mut f = std::mem::take(&mut self.f);
        let (mut norm, mut max) = self.residual(&t, &mut s, &mut f);
        let mut gmres = Gmres::new(2 * nc, options.restart.min(2 * nc));
        let mut d = vec![0.0; 2 * nc];
        let mut rhs = vec![0.0; 2 * nc];
        let mut t_try = vec![0.0; 2 * nc];
        let mut s_try = vec![0.0; 2 * nc];
        let mut f_try = vec![0.0; 2 * nc];
        let mut eta = 0.1_f64;
        let mut prev_norm = norm;
        let mut linear = 0;
        let mut iterations = 0;
        // stagnation: the best ‖F‖₂ so far and the steps since it last fell
        let (mut best, mut stalled) = (norm, 0);
        while max / scale > tol {
            if iterations == options.max_newton || stalled == STAGNATION_STEPS {
                return Err(ExactError::NotConverged {
                    iterations,
                    residual: max / scale,
                    tolerance: tol,
                });
            }
            iterations += 1;
            self.t.clone_from(&t);
            self.s.clone_from(&s);
            self.update_jacobian();
            if iterations > 1 {
                // Eisenstat & Walker (1996), choice 2 with safeguard
                let ew = 0.9 * (norm / prev_norm).powi(2);
                let safe = 0.9 * eta * eta;
                eta = if safe > 0.1 { ew.max(safe) } else { ew };
                eta = eta.min(0.1);
            }
            // do not solve below what the tolerance needs
            let floor = 0.1 * tol * scale / norm;
            let eta_k = eta.max(floor).min(0.5);
            for (r, fv) in rhs.iter_mut().zip(&f) {
                *r = -fv;
            }
            d.iter_mut().for_each(|v| *v = 0.0);
            linear += gmres.solve(self, &rhs, &mut d, eta_k, options.max_linear);
            // backtracking line search on ‖F‖₂
            let mut alpha = 1.0;
            loop {
                for ((tt, tv), dv) in t_try.iter_mut().zip(&t).zip(&d) {
                    *tt = tv + alpha * dv;
                }
                let (n_try, m_try) = self.residual(&t_try, &mut s_try, &mut f_try);
                if n_try <= (1.0 - 1e-4 * alpha) * norm || alpha < 1.0 / 64.0 {
                    std::mem::swap(&mut t, &mut t_try);
                    std::mem::swap(&mut s, &mut s_try);
                    std::mem::swap(&mut f, &mut f_try);
                    prev_norm = norm;
                    norm = n_try;
                    max = m_try;
                    break;
                }
                alpha *= 0.5;
            }
            if norm < (1.0 - 1e-6) * best {
                best = norm;
                stalled = 0;
            } else {
                stalled += 1;
            }
        }
        self.t = t;
        self.s = s;
        self.f = f;
        Ok((iterations, linear, max / scale))
    }

    /// The solution in physical units: `sigma` undoes [`Solver::rescale`].
    fn into_solution(
        self,
        iterations: usize,
        linear_iterations: usize,
        residual: f64,
        sigma: f64,
    ) -> TangentialSolution {
        let n = self.grid.len();
        let mut sol = TangentialSolution {
            tx: vec![0.0; n],
            ty: vec![0.0; n],
            slip_x: vec![0.0; n],
            slip_y: vec![0.0; n],
            state: vec![ElementState::Exterior; n],
            fx: 0.0,
            fy: 0.0,
            mz: 0.0,
            iterations,
            linear_iterations,
            residual,
        };
        let da = self.grid.element_area();
        let (mut fx, mut fy, mut mz) = (0.0, 0.0, 0.0);
        for (c, &k) in self.elems.iter().enumerate() {
            let (tx, ty) = (self.t[2 * c], self.t[2 * c + 1]);
            let (sx, sy) = (self.s[2 * c], self.s[2 * c + 1]);
            let z = (tx - self.rho[c] * sx).hypot(ty - self.rho[c] * sy);
            sol.state[k] = if z <= self.bound[c] {
                ElementState::Stick
            } else {
                ElementState::Slip
            };
            let (tx, ty) = (tx * sigma, ty * sigma);
            sol.tx[k] = tx;
            sol.ty[k] = ty;
            sol.slip_x[k] = sx * sigma;
            sol.slip_y[k] = sy * sigma;
            let (i, j) = (k % self.grid.nx, k / self.grid.nx);
            let (x, y) = (self.grid.x(i), self.grid.y(j));
            fx += tx;
            fy += ty;
            mz += x * ty - y * tx;
        }
        sol.fx = fx * da;
        sol.fy = fy * da;
        sol.mz = mz * da;
        sol
    }
}

/// P_g(z): the projection of z onto the disc of radius g (T5).
fn project(zx: f64, zy: f64, g: f64) -> (f64, f64) {
    let n = zx.hypot(zy);
    if n <= g {
        (zx, zy)
    } else {
        let r = g / n;
        (zx * r, zy * r)
    }
}

/// What GMRES needs: the Jacobian and the preconditioner.
trait LinearSystem {
    /// y = J x
    fn apply(&mut self, x: &[f64], y: &mut [f64]);
    /// y = M⁻¹ x
    fn precondition(&mut self, x: &[f64], y: &mut [f64]);
}

impl<C: Compliance + ?Sized> LinearSystem for Solver<'_, C> {
    fn apply(&mut self, x: &[f64], y: &mut [f64]) {
        self.apply_l(x, y);
        for (c, row) in self.jac.iter().enumerate() {
            let rho = self.rho[c];
            let (vx, vy) = (y[2 * c], y[2 * c + 1]);
            if row.stick {
                y[2 * c] = rho * vx;
                y[2 * c + 1] = rho * vy;
            } else {
                let (dx, dy) = (x[2 * c], x[2 * c + 1]);
                let (ax, ay) = (dx - rho * vx, dy - rho * vy);
                let [p11, p12, p22] = row.pi;
                y[2 * c] = dx - (p11 * ax + p12 * ay);
                y[2 * c + 1] = dy - (p12 * ax + p22 * ay);
            }
        }
    }

    fn precondition(&mut self, x: &[f64], y: &mut [f64]) {
        let (nx, ny) = (self.grid.nx, self.grid.ny);
        let band = self.band;
        for j in 0..ny {
            for i in (0..nx).rev() {
                let c = self.pos[i + nx * j];
                if c == usize::MAX {
                    continue;
                }
                let rho = self.rho[c];
                let blocks = &self.blocks[c * (band + 1)..][..band + 1];
                let b0 = blocks[0];
                // q = Σ_m B_m y_(i+m, j), upstream elements already solved
                let (mut qx, mut qy) = (0.0, 0.0);
                for (m, bm) in blocks.iter().enumerate().take(band.min(nx - 1 - i) + 1).skip(1) {
                    let cu = self.pos[i + m + nx * j];
                    if cu != usize::MAX {
                        let (ux, uy) = (y[2 * cu], y[2 * cu + 1]);
                        qx += bm[0] * ux + bm[1] * uy;
                        qy += bm[2] * ux + bm[3] * uy;
                    }
                }
                let (rx, ry) = (x[2 * c], x[2 * c + 1]);
                let row = self.jac[c];
                // solve K y_c = r' with the 2×2 matrix K
                let (k, r) = if row.stick {
                    // ρ (B0 y + q) = r
                    (b0, (rx / rho - qx, ry / rho - qy))
                } else {
                    // (I − Π + ρ Π B0) y = r − ρ Π q
                    let [p11, p12, p22] = row.pi;
                    let pb = [
                        p11 * b0[0] + p12 * b0[2],
                        p11 * b0[1] + p12 * b0[3],
                        p12 * b0[0] + p22 * b0[2],
                        p12 * b0[1] + p22 * b0[3],
                    ];
                    (
                        [
                            1.0 - p11 + rho * pb[0],
                            -p12 + rho * pb[1],
                            -p12 + rho * pb[2],
                            1.0 - p22 + rho * pb[3],
                        ],
                        (rx - rho * (p11 * qx + p12 * qy), ry - rho * (p12 * qx + p22 * qy)),
                    )
                };
                let det = k[0] * k[3] - k[1] * k[2];
                y[2 * c] = (k[3] * r.0 - k[1] * r.1) / det;
                y[2 * c + 1] = (k[0] * r.1 - k[2] * r.0) / det;
            }
        }
    }
}

/// Restarted GMRES with right preconditioning (Saad & Schultz 1986),
/// workspace allocated once.
struct Gmres {
    /// Krylov basis, (m + 1) vectors of length n
    v: Vec<Vec<f64>>,
    /// Hessenberg matrix, column-major (m + 1) × m
    h: Vec<f64>,
    cs: Vec<f64>,
    sn: Vec<f64>,
    g: Vec<f64>,
    w: Vec<f64>,
    z: Vec<f64>,
    m: usize,
}

impl Gmres {
    fn new(n: usize, m: usize) -> Self {
        let m = m.max(1);
        Gmres {
            v: vec![vec![0.0; n]; m + 1],
            h: vec![0.0; (m + 1) * m],
            cs: vec![0.0; m],
            sn: vec![0.0; m],
            g: vec![0.0; m + 1],
            w: vec![0.0; n],
            z: vec![0.0; n],
            m,
        }
    }

    /// Solves A x = b to ‖b − A x‖ ≤ rel_tol ‖b‖ from the given x; returns the iterations.
    fn solve<S: LinearSystem>(
        &mut self,
        sys: &mut S,
        b: &[f64],
        x: &mut [f64],
        rel_tol: f64,
        max_iter: usize,
    ) -> usize {
        let m = self.m;
        let b_norm = norm2(b);
        if b_norm == 0.0 {
            x.iter_mut().for_each(|v| *v = 0.0);
            return 0;
        }
        let target = rel_tol * b_norm;
        let mut iters = 0;
        loop {
            // r = b − A x
            sys.apply(x, &mut self.w);
            for ((v, bv), wv) in self.v[0].iter_mut().zip(b).zip(&self.w) {
                *v = bv - wv;
            }
            let beta = norm2(&self.v[0]);
            if beta <= target || iters >= max_iter {
                return iters;
            }
            self.v[0].iter_mut().for_each(|v| *v /= beta);
            self.g.iter_mut().for_each(|v| *v = 0.0);
            self.g[0] = beta;
            let mut k_done = 0;
            for k in 0..m {
                // w = A M⁻¹ v_k
                sys.precondition(&self.v[k], &mut self.z);
                sys.apply(&self.z, &mut self.w);
                iters += 1;
                // modified Gram–Schmidt
                for i in 0..=k {
                    let hik = dot(&self.w, &self.v[i]);
                    self.h[i + (m + 1) * k] = hik;
                    for (wv, vv) in self.w.iter_mut().zip(&self.v[i]) {
                        *wv -= hik * vv;
                    }
                }
                let hk1 = norm2(&self.w);
                self.h[k + 1 + (m + 1) * k] = hk1;
                if hk1 > 0.0 {
                    for (vv, wv) in self.v[k + 1].iter_mut().zip(&self.w) {
                        *vv = wv / hk1;
                    }
                }
                // apply the previous rotations, then a new one
                for i in 0..k {
                    let (a, bb) = (self.h[i + (m + 1) * k], self.h[i + 1 + (m + 1) * k]);
                    self.h[i + (m + 1) * k] = self.cs[i] * a + self.sn[i] * bb;
                    self.h[i + 1 + (m + 1) * k] = -self.sn[i] * a + self.cs[i] * bb;
                }
                let (a, bb) = (self.h[k + (m + 1) * k], self.h[k + 1 + (m + 1) * k]);
                let r = a.hypot(bb);
                let (c, s) = if r == 0.0 { (1.0, 0.0) } else { (a / r, bb / r) };
                self.cs[k] = c;
                self.sn[k] = s;
                self.h[k + (m + 1) * k] = r;
                self.h[k + 1 + (m + 1) * k] = 0.0;
                self.g[k + 1] = -s * self.g[k];
                self.g[k] *= c;
                k_done = k + 1;
                if self.g[k + 1].abs() <= target || iters >= max_iter || hk1 == 0.0 {
                    break;
                }
            }
            // y = H⁻¹ g (upper triangular), x += M⁻¹ V y
            let mut y = vec![0.0; k_done];
            for i in (0..k_done).rev() {
                let mut s = self.g[i];
                for (l, yl) in y.iter().enumerate().take(k_done).skip(i + 1) {
                    s -= self.h[i + (m + 1) * l] * yl;
                }
                y[i] = s / self.h[i + (m + 1) * i];
            }
            self.w.iter_mut().for_each(|v| *v = 0.0);
            for (l, yl) in y.iter().enumerate() {
                for (wv, vv) in self.w.iter_mut().zip(&self.v[l]) {
                    *wv += yl * vv;
                }
            }
            sys.precondition(&self.w, &mut self.z);
            for (xv, zv) in x.iter_mut().zip(&self.z) {
                *xv += zv;
            }
            if self.g[k_done].abs() <= target || iters >= max_iter {
                return iters;
            }
        }
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn norm2(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::influence::{HalfSpace, Influence};

    /// stagnation_ends_the_solve — the D4 failure mode.
    ///
    /// Source: the solver's contract (module docs, "Failure modes"): a
    /// solve whose ‖F‖₂ stops falling ends after `STAGNATION_STEPS` more
    /// Newton steps, not after `max_newton`. A traction scale of 1e-30 Pa
    /// makes the tolerance unreachable (the residual floor is rounding,
    /// ~1e-6 Pa here), so the iteration must stagnate at that floor.
    /// Goal: `NotConverged` with fewer than 40 of the 60 allowed Newton
    /// steps (measured 24; 60 without the exit) and a finite residual.
    /// Grid: 16 × 16 Hertz circle.
    #[test]
    fn stagnation_ends_the_solve() {
        let grid = Grid::new(16, 16, -1.1e-3, 1.1e-3, -1.1e-3, 1.1e-3).unwrap();
        let influence = Influence::new(&grid, &HalfSpace::new(80e9, 0.3).unwrap());
        let pressure: Vec<f64> = (0..grid.len())
            .map(|k| {
                let (x, y) = (grid.x(k % 16), grid.y(k / 16));
                1e9 * (1.0 - (x * x + y * y) / 1e-6).max(0.0).sqrt()
            })
            .collect();
        let options = TangentialOptions::default();
        let rigid = |_x: f64, y: f64| (1e-3 - 0.5 * y, 0.0);
        let mut solver = Solver::new(&influence, &pressure, 0.3, Kind::Rolling, &grid, &rigid, None, &options);
        match solver.run(&options, 1e-30) {
            Err(ExactError::NotConverged {
                iterations, residual, ..
            }) => {
                println!("stagnation: NotConverged after {iterations} Newton steps, residual {residual:e}");
                assert!(iterations < 40, "stopped after {iterations} Newton steps");
                assert!(residual.is_finite() && residual > 0.0);
            }
            other => panic!("expected NotConverged, got {other:?}"),
        }
    }
}
