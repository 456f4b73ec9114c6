//! Kalker's simplified theory of rolling contact and its fast algorithm,
//! FASTSIM (Kalker 1982).
//!
//! # The simplified theory
//!
//! The simplified theory replaces the elastic half-space by a bed of
//! independent springs: the elastic displacement difference u (wheel
//! relative to rail) at a point depends only on the tangential traction τ
//! (on the wheel) at that point, `u = L τ`, with a flexibility L \[m/Pa\].
//! In steady rolling the material crosses the patch from the leading edge
//! x = +l(y) to the trailing edge x = −l(y) at speed V, so d/dt = −V ∂/∂x
//! and the slip of the wheel over the rail is (frame and creepages: the
//! [`crate::creep`] module docs)
//!
//! ```text
//! s / V = w(x, y) − ∂u/∂x,        w = (ξ − φ y, η + φ x)                     (F1)
//! ```
//!
//! Coulomb's law with the traction bound g = μ p: where |τ| < g the
//! surfaces stick (s = 0); where |τ| = g they slip and τ opposes s. The
//! traction enters the patch free, τ(x = l) = 0.
//!
//! ## Three flexibilities (the default)
//!
//! The flexibility is chosen so that the theory reproduces Kalker's linear
//! theory for vanishing creepage. One L cannot fit all three coefficients,
//! so a separate flexibility is used for each creepage component: in stick
//! ∂τ/∂x = W with
//!
//! ```text
//! W(x, y) = ( ξ/L1 − φ y/L3 ,  η/L2 + φ x/L3 )                               (F2)
//! ```
//!
//! (the rigid slip w of F1 with each part divided by its own flexibility).
//! Integrating from the leading edge, the full-stick traction is
//!
//! ```text
//! τx = −(ξ/L1)(l − x) + (φ y/L3)(l − x)
//! τy = −(η/L2)(l − x) − (φ/(2 L3))(l² − x²)                                  (F3)
//! ```
//!
//! which opposes the slip, as it must. Over the ellipse, with
//! l(y) = a √(1 − y²/b²), ∫∫(l − x) dA = ∫ 2l² dy = 8a²b/3 and
//! ∫∫(l² − x²) dA = ∫ (4/3) l³ dy = (4/3)(3π/8) a³b = πa³b/2, so
//!
//! ```text
//! Fx = −(8a²b / (3 L1)) ξ        Fy = −(8a²b / (3 L2)) η − (π a³ b / (4 L3)) φ  (F4)
//! ```
//!
//! (the φ y term of τx is odd in y and adds nothing to Fx). Equating F4 to
//! Kalker's linear theory, Fx = −c²GC11 ξ, Fy = −c²GC22 η − c³GC23 φ with
//! c² = ab, gives the three flexibilities (Kalker 1982)
//!
//! ```text
//! L1 = 8a / (3 C11 G)     L2 = 8a / (3 C22 G)     L3 = π a √(a/b) / (4 C23 G)   (F5)
//! ```
//!
//! so that in the continuum the small-creepage Fx(ξ), Fy(η) and Fy(φ) are
//! Kalker's linear values exactly.
//!
//! The spin moment `Mz = ∫∫(x τy − y τx) dA` of F3 is (the x τy part of the
//! spin traction is odd in x)
//!
//! ```text
//! Mz = (π a³ b / (4 L2)) η − (8 a² b³ / (15 L3)) φ
//!    = (3π/32) √(a/b) (C22/C23) · c³GC23 η − (32/(15π)) (b/a)^(3/2) C23 · c⁴G φ   (F6)
//! ```
//!
//! It is **not** the exact theory's. The η term is the linear c³GC23 η
//! scaled by (3π/32) √(a/b) C22/C23 (0.73 for a = b, ν = 0.28; 0.76 for the
//! thesis' Example #1): the linear theory's lateral–spin coupling is
//! symmetric, the simplified theory's is not (Fy(φ) goes through L3, Mz(η)
//! through L2). The φ term amounts to an effective C33 =
//! (32/(15π)) (b/a)^(3/2) C23; compare the exact theory's C33 in
//! [`crate::kalker::c33`] (computed by this crate's exact solver).
//!
//! ## One weighted flexibility (option)
//!
//! [`FlexibilityWeighting::Weighted`] uses Kalker's single weighted
//! flexibility for all components (Kalker 1982),
//!
//! ```text
//! L = (L1 |ξ| + L2 |η| + L3 c |φ|) / √(ξ² + η² + c² φ²)                        (F7)
//! ```
//!
//! and W = w / L. It reproduces the linear theory for pure ξ, pure η and
//! pure φ (Fy) and interpolates between them for combined creepage; zero
//! creepage gives zero force.
//!
//! ## Elliptic bound (option)
//!
//! [`TractionBound::Elliptic`] bounds the traction by μ times Hertz's
//! ellipsoidal pressure, `p = (3N/(2πab)) √(1 − x²/a² − y²/b²)`, instead of
//! the paraboloid (CONTACT's "elliptical traction bound", Vollebregt's user
//! guide); scaled the same way so that the grid carries N (the scale s_e of
//! [`FastsimGrid::elliptic_pressure_scale`] is a midpoint sum over the cells).
//! The stick tractions do not depend on the bound, so the small-creepage limit
//! is the same; full slip still gives μN; in partial slip the adhesion region
//! is smaller (the ellipsoid's peak is 1.5 p̄ against the paraboloid's 2 p̄,
//! p̄ = N/(πab), so the bound is lower over the middle of the patch, where
//! the stick traction meets it) and Mz is closer to
//! the exact theory's (CONTACT's example: −4.83e4 N mm elliptic, −3.90e4
//! parabolic, −4.82e4 exact at 44 × 44). Cost: one square root more per cell
//! and a pass over the grid for s_e.
//!
//! ## Pressure and bound
//!
//! The simplified theory's pressure is the paraboloid, not Hertz's
//! ellipsoid:
//!
//! ```text
//! p(x, y) = (2N / (π a b)) (1 − x²/a² − y²/b²) = k (l(y)² − x²),   k = 2N/(π a³ b)   (F8)
//! ```
//!
//! which carries N (it is also CONTACT's "parabolical traction bound",
//! B = 3, with FASTSIM). The bound is g = μ p. In full slip the traction is
//! μp everywhere in one direction and |F| = μN.
//!
//! # The algorithm (FASTSIM) on the elliptic grid
//!
//! `ny` strips of equal width Δy = 2b/ny; strip j has centre
//! y_j = (2j + 1 − ny) b/ny and half-length l_j = l(y_j), cut into `nx`
//! cells of length Δx_j = 2 l_j / nx, listed from the leading edge. Cell i
//! has its centre at x_i = l_j − (i + ½) Δx_j.
//!
//! **The traction and the bound are evaluated at the cell centres.**
//! Marching from the leading edge with zero traction entering,
//!
//! ```text
//! trial_0 = −W(l − Δx/4, y) Δx/2                  (from x = l to x_0)
//! trial_i = τ_{i−1} − W(l − iΔx, y) Δx            (from x_{i−1} to x_i, i ≥ 1)    (F9)
//! τ_i     = trial_i                      if |trial_i| ≤ g_i      (stick)
//!         = g_i trial_i / |trial_i|       otherwise              (slip)
//! g_i     = μ s k (l² − x_i²)
//! ```
//!
//! Because W is linear in x, each step is the **exact** integral of W over
//! the distance travelled (the midpoint of the segment times its length), so
//! in stick τ_i is F3 at x_i exactly. The trial is the traction the cell
//! would carry if it stuck; if that exceeds the bound the cell slips and
//! its traction is the bound in the direction of the trial, which opposes
//! the slip (Kalker 1982). The totals are midpoint sums,
//!
//! ```text
//! Fx = Σ_j Δx_j Δy Σ_i τx_ij     Fy = Σ_j Δx_j Δy Σ_i τy_ij
//! Mz = Σ_j Δx_j Δy (Σ_i x_i τy_ij − y_j Σ_i τx_ij)                                (F10)
//! ```
//!
//! summed strip by strip in this order ([`CreepModel::solve`] returns the
//! same cells, so the field reproduces the forces to the bit when summed
//! the same way).
//!
//! **Normalised pressure.** The midpoint sum of F8 over the grid is not
//! exactly N; the pressure is multiplied by
//! s = N / (Σ_ij k (l_j² − x_i²) Δx_j Δy) so that the grid carries N exactly.
//! The x sums are exact, Σ_i (l² − x_i²) Δx = (4/3) l³ (1 + 1/(2 nx²)), so
//! s = (3π/8) / ((1 + 1/(2 nx²)) Σ_j (1 − t_j²)^(3/2) Δt), t_j = y_j/b, a
//! number of the grid alone ([`FastsimGrid::pressure_scale`]; 1 − s is
//! 0.65 % at 10 × 10, 0.15 % at 20 × 20, 0.023 % at 50 × 50). Consequently
//! full slip gives |F| = μN on every grid (to rounding) and |F| ≤ μN always.
//!
//! ## Consequences for the convergence rate
//!
//! - Full stick (vanishing creepage): along x the midpoint sums of the
//!   linear tractions (ξ, η) are exact and that of the quadratic spin
//!   traction is high by 1/(2 nx²); across y the midpoint sum of
//!   l² ∝ 1 − t² is high by exactly 1/(2 ny²) of its integral. So
//!
//! ```text
//! Fx_h / Fx_lin = Fy_h(η) / Fy_lin(η) = 1 + 1/(2 ny²)                             (F11)
//! Fy_h(φ) / Fy_lin(φ) = (1 + 1/(2 nx²)) · Σ_j (1 − t_j²)^(3/2) Δt / (3π/8) = 1/s     (F12)
//! ```
//!
//!   (the last factor is 1 + O(ny^(−5/2)): the integrand's derivative
//!   vanishes at t = ±1). Second order, where sampling the traction at the
//!   cell ends (a one-sided Riemann sum) would be first order, an error ∝ 1/nx.
//! - Partial slip with a fixed slip direction (no spin: ξ and η only): the
//!   cell tractions are exactly min(stick traction, bound) at the centres, a
//!   function with a kink at the stick/slip boundary; the midpoint rule
//!   keeps an O(h²) error whose coefficient oscillates with the kink's
//!   position in its cell. Measured on the pure-ξ closed form
//!   (tests/fastsim.rs, least squares over 10 × 10 … 320 × 320): order 2.17
//!   at ξ = ξ_sat/2 and 1.99 at ξ = ξ_sat, ξ_sat = μN/(c²GC11); the relative
//!   error is 1.5 % / 0.38 % at 10 × 10 and 9e-5 / 6e-5 at 80 × 80.
//! - With spin the slip direction turns through the slip zone, and the
//!   projection onto the bound is an explicit one-step (Euler-like) update of
//!   that direction; the measured order drops to 1 (errors halve with each
//!   doubling of nx = ny).
//!
//! # Cost
//!
//! O(nx · ny), no allocation in [`CreepModel::forces`]: about twenty flops
//! and one comparison per cell, a square root only for slipping cells.
//!
//! # References
//!
//! - J.J. Kalker, A fast algorithm for the simplified theory of rolling
//!   contact, Vehicle System Dynamics 11 (1982) 1–13 (the algorithm, the
//!   parabolic bound, the flexibilities F5 and F7).
//! - J.J. Kalker, Rolling contact phenomena: linear elasticity, CISM
//!   lecture notes (in B. Jacobson, J.J. Kalker (eds), *Rolling Contact
//!   Phenomena*, Springer 2000), Section 3: the simplified theory.
//! - E.A.H. Vollebregt, *User guide for CONTACT*, Vtech CMCC report 20-01,
//!   section "The use of the FASTSIM algorithm" (the published check in
//!   tests/fastsim.rs).

use super::{
    CellState, CreepForces, CreepInput, CreepModel, CreepSolution, Creepage, EllipticPatch, TractionCell,
    TractionField, TractionStrip,
};
use crate::error::CreepError;
use serde::Serialize;
use std::f64::consts::PI;

/// FASTSIM's elliptic grid: `nx` cells per strip along x, `ny` strips across y.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct FastsimGrid {
    /// cells per strip along the rolling direction, 1 ..= [`FastsimGrid::MAX`]
    pub nx: usize,
    /// strips across the lateral direction, 1 ..= [`FastsimGrid::MAX`]
    pub ny: usize,
}

impl FastsimGrid {
    /// The largest `nx` and `ny` accepted (4 million cells).
    pub const MAX: usize = 2000;

    /// A grid of `nx` cells per strip and `ny` strips, validated.
    pub fn new(nx: usize, ny: usize) -> Result<Self, CreepError> {
        let g = FastsimGrid { nx, ny };
        g.validate()?;
        Ok(g)
    }

    /// Checks 1 ≤ nx, ny ≤ [`FastsimGrid::MAX`].
    pub fn validate(&self) -> Result<(), CreepError> {
        for (name, n) in [("nx", self.nx), ("ny", self.ny)] {
            if !(1..=Self::MAX).contains(&n) {
                return Err(CreepError::InvalidParameter {
                    model: "fastsim",
                    name,
                    value: n as f64,
                    expected: "an integer from 1 to 2000",
                });
            }
        }
        Ok(())
    }

    /// s = N / (grid sum of the paraboloid): the factor the pressure is
    /// scaled by so that the grid carries N (module docs).
    pub fn pressure_scale(&self) -> f64 {
        let ny = self.ny as f64;
        let nx = self.nx as f64;
        let mut sum = 0.0;
        for j in 0..self.ny {
            let t = (2.0 * j as f64 + 1.0 - ny) / ny;
            let q = (1.0 - t) * (1.0 + t);
            sum += q * q.sqrt();
        }
        let sum = sum * (2.0 / ny) * (1.0 + 0.5 / (nx * nx));
        (3.0 * PI / 8.0) / sum
    }
}

impl FastsimGrid {
    /// s_e = N / (grid sum of Hertz's ellipsoid): the elliptic bound's
    /// counterpart of [`pressure_scale`](Self::pressure_scale), summed over
    /// the cells (no closed form for the midpoint sum of the square root).
    pub fn elliptic_pressure_scale(&self) -> f64 {
        let (nx, ny) = (self.nx as f64, self.ny as f64);
        let mut sum = 0.0;
        for j in 0..self.ny {
            let t = (2.0 * j as f64 + 1.0 - ny) / ny;
            let l = ((1.0 - t) * (1.0 + t)).sqrt(); // half-length over a
            let dx = 2.0 * l / nx;
            let mut strip = 0.0;
            for i in 0..self.nx {
                let u = (i as f64 + 0.5) * dx;
                strip += (u * (2.0 * l - u)).sqrt();
            }
            sum += strip * dx;
        }
        // ∫∫ √(1 − ξ² − υ²) dξ dυ over the unit disc = 2π/3
        (2.0 * PI / 3.0) / (sum * 2.0 / ny)
    }
}

impl Default for FastsimGrid {
    /// 50 × 50, the binary's default (about 0.02 % from the continuum at small
    /// creepage, F11).
    fn default() -> Self {
        FastsimGrid { nx: 50, ny: 50 }
    }
}

/// How the flexibility of the simplified theory is chosen (module docs).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum FlexibilityWeighting {
    /// L1, L2, L3 each for its own creepage component (F2, F5)
    #[default]
    Separate,
    /// Kalker's single weighted flexibility L of F7 for all components
    Weighted,
}

/// Kalker's flexibilities of the simplified theory for one patch (F5).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Flexibilities {
    /// L1 = 8a/(3 C11 G) \[m/Pa\]: longitudinal
    pub l1: f64,
    /// L2 = 8a/(3 C22 G) \[m/Pa\]: lateral
    pub l2: f64,
    /// L3 = π a √(a/b)/(4 C23 G) \[m/Pa\]: spin
    pub l3: f64,
}

impl Flexibilities {
    /// L1, L2, L3 of an elliptic patch from its Kalker coefficients.
    pub fn of(e: &EllipticPatch) -> Self {
        let g = e.shear_modulus;
        let k = &e.kalker;
        Flexibilities {
            l1: 8.0 * e.a / (3.0 * k.c11 * g),
            l2: 8.0 * e.a / (3.0 * k.c22 * g),
            l3: PI * e.a * (e.a / e.b).sqrt() / (4.0 * k.c23 * g),
        }
    }

    /// Kalker's weighted flexibility L \[m/Pa\] (F7) for a creepage, with
    /// c = √(ab) \[m\]; `None` for zero creepage.
    pub fn weighted(&self, c: f64, creepage: Creepage) -> Option<f64> {
        let Creepage { xi, eta, phi } = creepage;
        let norm = (xi * xi + eta * eta + c * c * phi * phi).sqrt();
        if norm > 0.0 {
            Some((self.l1 * xi.abs() + self.l2 * eta.abs() + self.l3 * c * phi.abs()) / norm)
        } else {
            None
        }
    }
}

/// The pressure that bounds the traction, g = μ p (module docs, F8 and
/// "Elliptic bound").
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum TractionBound {
    /// the simplified theory's paraboloid (2N/(πab))(1 − x²/a² − y²/b²), Kalker 1982
    #[default]
    Parabolic,
    /// Hertz's ellipsoid (3N/(2πab))√(1 − x²/a² − y²/b²) (CONTACT's "elliptical traction bound")
    Elliptic,
}

/// Kalker's FASTSIM on an elliptic grid (module docs).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Fastsim {
    /// the grid
    pub grid: FastsimGrid,
    /// three flexibilities (default) or Kalker's single weighted one
    pub weighting: FlexibilityWeighting,
    /// parabolic (default) or elliptic traction bound
    pub bound: TractionBound,
}

impl Fastsim {
    /// FASTSIM on `grid` with three flexibilities; rejects a grid outside
    /// 1 ..= [`FastsimGrid::MAX`] in either direction.
    pub fn new(grid: FastsimGrid) -> Result<Self, CreepError> {
        grid.validate()?;
        Ok(Fastsim {
            grid,
            weighting: FlexibilityWeighting::Separate,
            bound: TractionBound::Parabolic,
        })
    }

    /// The same model with another traction bound.
    pub fn with_bound(self, bound: TractionBound) -> Self {
        Fastsim { bound, ..self }
    }

    /// The same model with another flexibility weighting.
    pub fn with_weighting(self, weighting: FlexibilityWeighting) -> Self {
        Fastsim { weighting, ..self }
    }

    /// Validates the input and runs the march, handing each strip and cell to `sink`.
    fn run<S: Sink>(&self, input: &CreepInput, sink: &mut S) -> Result<CreepForces, CreepError> {
        input.validate()?;
        self.grid.validate()?;
        let e = input.ellipse_for(self.name())?;
        Ok(march(
            e,
            input.friction,
            input.creepage,
            self.grid,
            self.weighting,
            self.bound,
            sink,
        ))
    }
}

/// Receives the strips and cells of the march ([`Fastsim::solve`]); the
/// unit sink of [`Fastsim::forces`] does nothing and compiles away.
trait Sink {
    fn strip(&mut self, _y: f64, _dy: f64, _x_lead: f64, _dx: f64) {}
    fn cell(&mut self, _cell: TractionCell) {}
}

impl Sink for () {}

/// Collects the traction field.
struct FieldSink {
    strips: Vec<TractionStrip>,
    nx: usize,
}

impl Sink for FieldSink {
    fn strip(&mut self, y: f64, dy: f64, x_lead: f64, dx: f64) {
        self.strips.push(TractionStrip {
            y,
            dy,
            x_lead,
            dx,
            cells: Vec::with_capacity(self.nx),
        });
    }
    fn cell(&mut self, cell: TractionCell) {
        if let Some(s) = self.strips.last_mut() {
            s.cells.push(cell);
        }
    }
}

/// The FASTSIM march over the elliptic grid (F9, F10).
fn march<S: Sink>(
    e: &EllipticPatch,
    mu: f64,
    creepage: Creepage,
    grid: FastsimGrid,
    weighting: FlexibilityWeighting,
    bound: TractionBound,
    sink: &mut S,
) -> CreepForces {
    let (a, b) = (e.a, e.b);
    let flex = Flexibilities::of(e);
    let (inv_l1, inv_l2, inv_l3) = match weighting {
        FlexibilityWeighting::Separate => (1.0 / flex.l1, 1.0 / flex.l2, 1.0 / flex.l3),
        FlexibilityWeighting::Weighted => match flex.weighted(e.c(), creepage) {
            Some(l) => (1.0 / l, 1.0 / l, 1.0 / l),
            None => (0.0, 0.0, 0.0),
        },
    };
    // W(x, y) = (wx0 − ws y, wy0 + ws x)   (F2)
    let wx0 = creepage.xi * inv_l1;
    let wy0 = creepage.eta * inv_l2;
    let ws = creepage.phi * inv_l3;

    let (nx, ny) = (grid.nx, grid.ny);
    let nxf = nx as f64;
    // pressure s k (l² − x²) (F8, normalised), or s_e k_e √(l² − x²) for
    // the elliptic bound; the bound is g = μ p
    let pressure_coef = match bound {
        TractionBound::Parabolic => grid.pressure_scale() * 2.0 * e.normal_load / (PI * a * a * a * b),
        TractionBound::Elliptic => grid.elliptic_pressure_scale() * 3.0 * e.normal_load / (2.0 * PI * a * a * b),
    };
    let y_unit = b / ny as f64;
    let dy = 2.0 * y_unit;

    let (mut fx, mut fy, mut mz) = (0.0, 0.0, 0.0);
    for j in 0..ny {
        // y_j = (2j + 1 − ny) b/ny: exactly antisymmetric, so mirror images are exact
        let y = (2.0 * j as f64 + 1.0 - ny as f64) * y_unit;
        let t = y / b;
        let l = a * ((1.0 - t) * (1.0 + t)).sqrt();
        let dx = 2.0 * l / nxf;
        sink.strip(y, dy, l, dx);
        let wx = wx0 - ws * y;

        // entering half cell, from x = l to x_0 = l − Δx/2: W at l − Δx/4
        let mut tx = -wx * 0.5 * dx;
        let mut ty = -(wy0 + ws * (l - 0.25 * dx)) * 0.5 * dx;
        let (mut sum_tx, mut sum_ty, mut sum_xty) = (0.0, 0.0, 0.0);
        for i in 0..nx {
            let fi = i as f64;
            if i > 0 {
                // from x_{i−1} to x_i: W at the cell boundary l − iΔx
                let xb = l - fi * dx;
                tx -= wx * dx;
                ty -= (wy0 + ws * xb) * dx;
            }
            let u = (fi + 0.5) * dx; // distance of the centre from the leading edge
            let x = l - u;
            let q = u * (2.0 * l - u); // (l − x)(l + x)
            let p = match bound {
                TractionBound::Parabolic => pressure_coef * q,
                TractionBound::Elliptic => pressure_coef * q.sqrt(),
            };
            let g = mu * p;
            let t2 = tx * tx + ty * ty;
            let state = if t2 > g * g {
                let f = g / t2.sqrt();
                tx *= f;
                ty *= f;
                CellState::Slip
            } else {
                CellState::Stick
            };
            sum_tx += tx;
            sum_ty += ty;
            sum_xty += x * ty;
            sink.cell(TractionCell {
                x,
                pressure: p,
                tx,
                ty,
                state,
            });
        }
        let da = dx * dy;
        fx += sum_tx * da;
        fy += sum_ty * da;
        mz += (sum_xty - y * sum_tx) * da;
    }
    CreepForces { fx, fy, mz: Some(mz) }
}

impl CreepModel for Fastsim {
    fn name(&self) -> &'static str {
        "fastsim"
    }

    fn forces(&self, input: &CreepInput) -> Result<CreepForces, CreepError> {
        self.run(input, &mut ())
    }

    fn solve(&self, input: &CreepInput) -> Result<CreepSolution, CreepError> {
        let mut sink = FieldSink {
            strips: Vec::with_capacity(self.grid.ny.min(FastsimGrid::MAX)),
            nx: self.grid.nx.min(FastsimGrid::MAX),
        };
        let forces = self.run(input, &mut sink)?;
        Ok(CreepSolution {
            forces,
            traction: Some(TractionField { strips: sink.strips }),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_validation() {
        assert!(FastsimGrid::new(1, 1).is_ok());
        assert!(FastsimGrid::new(2000, 3).is_ok());
        assert!(matches!(
            FastsimGrid::new(0, 10),
            Err(CreepError::InvalidParameter { name: "nx", .. })
        ));
        assert!(matches!(
            FastsimGrid::new(10, 2001),
            Err(CreepError::InvalidParameter { name: "ny", .. })
        ));
        assert!(Fastsim::new(FastsimGrid { nx: 5, ny: 0 }).is_err());
    }

    #[test]
    fn pressure_scale_is_close_to_one() {
        // 1/s − 1 = 1/(2nx²) + O(ny^(−5/2)) (module docs)
        let s = FastsimGrid::new(100, 100).unwrap().pressure_scale();
        assert!((1.0 - s).abs() < 1e-4, "s = {s}");
        let s1 = FastsimGrid::new(1, 1).unwrap().pressure_scale();
        // one cell: (1 + 1/2) · 2 = 3 against 3π/8
        assert!((s1 - PI / 8.0).abs() < 1e-15);
    }
}
