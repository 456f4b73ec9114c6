//! `exact`: Kalker's exact half-space theory as a [`CreepModel`].
//!
//! One evaluation solves the normal problem on a grid ([`super::normal`])
//! and then steady rolling ([`super::tangential`]) with the creepages and
//! μ of the [`CreepInput`]. Two patch kinds:
//!
//! * [`ContactPatch::Ellipse`]: the Hertz gap `h = A x² + B y²` is rebuilt
//!   from the patch's a, b, N and the combined G, ν by the Hertz relations
//!   (Johnson 1985 §3.6 with Carlson's RD, docs/contact.md §1):
//!
//!   ```text
//!   A = N/(2πE*) RD(0, b², a²)      B = N/(2πE*) RD(0, a², b²)      E* = G/(1 − ν)   (M1)
//!   ```
//!
//!   (E* = G/(1−ν) is the combined contact modulus of quasi-identical
//!   bodies: 1/E* = Σ(1−νᵢ)/(2Gᵢ) with the combined constants of Kalker
//!   1990 eq. 1.64). The potential contact area is the ellipse's bounding
//!   box enlarged by `1 + margin` (CONTACT's examples use 10 %), covered by
//!   `grid.nx × grid.ny` elements; Mz is about the ellipse centre.
//! * [`ContactPatch::Gap`] ([`GapPatch`]): any undeformed gap sampled on a
//!   grid, for non-Hertzian contact; Mz is about the grid origin.
//!
//! The normal/tangential coupling is dropped (quasi-identical materials,
//! K = 0): the pressure is solved first and kept.
//!
//! **Default grid 64 × 64, margin 0.1.** The discrete contact area covers
//! about π/4/1.1² = 65 % of the grid (≈ 2700 elements, ~58 across the
//! ellipse). The forces converge at about first order in the element size
//! (tests/exact_tangential.rs): in the linear regime the coefficients are
//! off by 3–4 % at 32 × 32, 1.0–1.5 % at 64 × 64 and 0.4–0.8 % at 128 ×
//! 128 (b/a = 0.5 and 1, ν = 0.28); in partial slip with spin (CONTACT's
//! example) Fy is off by ~5 % at 44 × 44, ~3.5 % at 64 × 64 and ~1.8 % at
//! 128 × 128 of the first-order extrapolated limit (Mz 3.0 %, 1.9 %, 0.9 %).
//! 40 × 40 would be 2.5 times cheaper but 3–5 % off; 64 × 64 is the
//! coarsest power of two near the 1 % aim, at 50–100 ms per evaluation on
//! 2 shared cores (docs/contact.md §9). Set `grid` for other trade-offs.
//!
//! # References
//!
//! - J.J. Kalker, *Three-Dimensional Elastic Bodies in Rolling Contact*,
//!   Kluwer 1990, ch. 5 and eq. 1.64.
//! - K.L. Johnson, *Contact Mechanics*, CUP 1985, §3.6.

use super::error::ExactError;
use super::gap;
use super::grid::Grid;
use super::influence::{HalfSpace, Influence};
use super::normal::{solve_normal, NormalOptions, NormalSolution, NormalTarget};
use super::tangential::{solve_rolling, ElementState, TangentialOptions, TangentialSolution};
use crate::creep::{
    CellState, ContactPatch, CreepForces, CreepInput, CreepModel, CreepSolution, Creepage, EllipticPatch, TractionCell,
    TractionField, TractionStrip,
};
use crate::error::CreepError;
use serde::{Serialize, Serializer};
use std::f64::consts::PI;

const MODEL: &str = "exact";

/// The element counts of the exact theory's grid.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct ExactGrid {
    /// elements along x (rolling direction)
    pub nx: usize,
    /// elements along y (lateral)
    pub ny: usize,
}

impl ExactGrid {
    /// The largest count accepted in either direction.
    pub const MAX: usize = 1024;

    /// Checks 2 ≤ nx, ny ≤ [`ExactGrid::MAX`].
    pub fn validate(&self) -> Result<(), CreepError> {
        for (name, v) in [("nx", self.nx), ("ny", self.ny)] {
            if !(2..=Self::MAX).contains(&v) {
                return Err(CreepError::InvalidParameter {
                    model: MODEL,
                    name,
                    value: v as f64,
                    expected: "2 ..= 1024 elements",
                });
            }
        }
        Ok(())
    }
}

impl Default for ExactGrid {
    /// 64 × 64 (module docs).
    fn default() -> Self {
        ExactGrid { nx: 64, ny: 64 }
    }
}

/// A non-Hertzian contact patch: the undeformed gap sampled on a grid.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GapPatch {
    /// the grid over the potential contact area (x rolling, y lateral)
    #[serde(serialize_with = "serialize_grid")]
    pub grid: Grid,
    /// undeformed gap h \[m\] at the element centres (flat index k = i + nx j)
    pub gap: Vec<f64>,
    /// N \[N\]: normal load, positive in compression
    pub normal_load: f64,
    /// G \[Pa\]: combined shear modulus
    pub shear_modulus: f64,
    /// ν [-]: combined Poisson's ratio
    pub poisson_ratio: f64,
}

impl GapPatch {
    /// Checks N > 0, G > 0, 0 ≤ ν ≤ 0.5, the gap's length and finiteness.
    pub fn validate(&self) -> Result<(), CreepError> {
        if !(self.normal_load > 0.0 && self.normal_load.is_finite()) {
            return Err(CreepError::InvalidNormalLoad { n: self.normal_load });
        }
        if !(self.shear_modulus > 0.0 && self.shear_modulus.is_finite()) {
            return Err(CreepError::Kalker(crate::KalkerError::InvalidShearModulus {
                g: self.shear_modulus,
            }));
        }
        if !(0.0..=0.5).contains(&self.poisson_ratio) {
            return Err(CreepError::Kalker(crate::KalkerError::InvalidPoissonRatio {
                nu: self.poisson_ratio,
            }));
        }
        if self.gap.len() != self.grid.len() {
            return Err(CreepError::InvalidParameter {
                model: "gap patch",
                name: "gap length",
                value: self.gap.len() as f64,
                expected: "one value per grid element",
            });
        }
        if let Some(&h) = self.gap.iter().find(|h| !h.is_finite()) {
            return Err(CreepError::InvalidParameter {
                model: "gap patch",
                name: "gap",
                value: h,
                expected: "finite values",
            });
        }
        Ok(())
    }
}

fn serialize_grid<S: Serializer>(grid: &Grid, s: S) -> Result<S::Ok, S::Error> {
    #[derive(Serialize)]
    struct G {
        nx: usize,
        ny: usize,
        dx: f64,
        dy: f64,
        x_min: f64,
        y_min: f64,
    }
    G {
        nx: grid.nx,
        ny: grid.ny,
        dx: grid.dx,
        dy: grid.dy,
        x_min: grid.x_min,
        y_min: grid.y_min,
    }
    .serialize(s)
}

/// Kalker's exact theory on a grid (module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Exact {
    /// element counts (for elliptic patches; a [`GapPatch`] brings its own grid)
    pub grid: ExactGrid,
    /// potential contact area = the ellipse's bounding box × (1 + margin) [-]
    pub margin: f64,
    /// normal solver options
    pub normal: NormalOptions,
    /// tangential solver options
    pub tangential: TangentialOptions,
}

impl Default for Exact {
    /// 64 × 64 elements, margin 0.1, default solver options.
    fn default() -> Self {
        Exact {
            grid: ExactGrid::default(),
            margin: 0.1,
            normal: NormalOptions::default(),
            tangential: TangentialOptions::default(),
        }
    }
}

/// Everything one exact-theory evaluation computed.
#[derive(Clone, Debug, PartialEq)]
pub struct ExactSolution {
    /// the grid
    pub grid: Grid,
    /// the normal problem's solution
    pub normal: NormalSolution,
    /// the tangential problem's solution
    pub tangential: TangentialSolution,
}

/// The Hertz gap coefficients (A, B) [1/m] of an ellipse with semi-axes a
/// (along x), b \[m\] under N \[N\] between quasi-identical bodies of combined
/// G \[Pa\] and ν [-] (module docs, M1).
pub fn hertz_gap_coefficients(a: f64, b: f64, normal_load: f64, shear_modulus: f64, poisson_ratio: f64) -> (f64, f64) {
    let e_star = shear_modulus / (1.0 - poisson_ratio);
    let k = normal_load / (2.0 * PI * e_star);
    let rd = |x: f64, y: f64, z: f64| ellip::elliprd(x, y, z).unwrap_or(f64::NAN);
    (k * rd(0.0, b * b, a * a), k * rd(0.0, a * a, b * b))
}

impl Exact {
    /// The model on an nx × ny grid with the default margin and options.
    pub fn new(nx: usize, ny: usize) -> Result<Self, CreepError> {
        let grid = ExactGrid { nx, ny };
        grid.validate()?;
        Ok(Exact {
            grid,
            ..Exact::default()
        })
    }

    /// The grid and gap for an elliptic patch (module docs).
    pub fn ellipse_gap(&self, e: &EllipticPatch) -> Result<(Grid, Vec<f64>), ExactError> {
        let (ax, by) = (e.a * (1.0 + self.margin), e.b * (1.0 + self.margin));
        let grid = Grid::new(self.grid.nx, self.grid.ny, -ax, ax, -by, by)?;
        let (ca, cb) = hertz_gap_coefficients(e.a, e.b, e.normal_load, e.shear_modulus, e.poisson_ratio);
        if !(ca.is_finite() && cb.is_finite()) {
            return Err(ExactError::NonFiniteInput {
                index: usize::MAX,
                value: if ca.is_finite() { cb } else { ca },
            });
        }
        Ok((grid, gap::hertz(&grid, ca, cb)))
    }

    /// Normal problem and steady rolling on a patch: the full solution
    /// (for the CLI's maps).
    pub fn solve_patch(
        &self,
        patch: &ContactPatch,
        friction: f64,
        creepage: Creepage,
    ) -> Result<ExactSolution, ExactError> {
        let (grid, gap, n, g, nu) = match patch {
            ContactPatch::Ellipse(e) => {
                let (grid, gap) = self.ellipse_gap(e)?;
                (grid, gap, e.normal_load, e.shear_modulus, e.poisson_ratio)
            }
            ContactPatch::Gap(p) => (p.grid, p.gap.clone(), p.normal_load, p.shear_modulus, p.poisson_ratio),
        };
        let body = HalfSpace::new(g, nu)?;
        let influence = Influence::new(&grid, &body);
        let normal = solve_normal(&influence, &gap, NormalTarget::Load(n), &self.normal)?;
        let tangential = solve_rolling(&influence, &normal.pressure, friction, creepage, &self.tangential)?;
        Ok(ExactSolution {
            grid,
            normal,
            tangential,
        })
    }

    fn run(&self, input: &CreepInput) -> Result<ExactSolution, CreepError> {
        input.validate()?;
        if let ContactPatch::Ellipse(_) = input.patch {
            self.grid.validate()?;
            if !(self.margin >= 0.0 && self.margin <= 10.0) {
                return Err(CreepError::InvalidParameter {
                    model: MODEL,
                    name: "margin",
                    value: self.margin,
                    expected: "0 ≤ margin ≤ 10",
                });
            }
        }
        self.solve_patch(&input.patch, input.friction, input.creepage)
            .map_err(creep_error)
    }
}

/// Kalker's spin–spin coefficient C33 [-] in the small-spin limit,
/// `Mz = −c⁴ G C33 φ` (c = √(ab)), computed by the exact theory for the
/// Hertzian ellipse of semi-axes a (along x), b \[m\] and Poisson's ratio ν
/// on `grid` (margin 0.1, as [`Exact::default`]). The spin creepage is
/// φ = 1e-9/c with μ = 1: every element sticks, so the result is the
/// linear theory's. It depends on a/b and ν only: the ellipse is scaled to
/// c = 5 mm with G = 80 GPa and N = 10 kN. The grid convergence is slow (about first order; docs/contact.md §9).
///
/// # Errors
/// Those of the normal and tangential solvers; [`ExactError::InvalidOption`]
/// (`"spin"`) if an element slipped (cannot happen for valid input).
pub fn c33_small_spin(a: f64, b: f64, nu: f64, grid: ExactGrid) -> Result<f64, ExactError> {
    let (g, n) = (80e9, 1e4);
    let c0 = (a * b).sqrt();
    if !(c0 > 0.0 && c0.is_finite()) {
        return Err(ExactError::NonFiniteInput {
            index: usize::MAX,
            value: c0,
        });
    }
    // C33 depends on a/b and ν only: solve the ellipse scaled to c = 5 mm,
    // a wheel/rail size for the chosen G and N
    let (a, b) = (a / c0 * 5e-3, b / c0 * 5e-3);
    let c = (a * b).sqrt();
    let phi = 1e-9 / c;
    let model = Exact {
        grid,
        ..Exact::default()
    };
    let patch = ContactPatch::Ellipse(EllipticPatch {
        a,
        b,
        normal_load: n,
        shear_modulus: g,
        poisson_ratio: nu,
        kalker: crate::KalkerCoefficients {
            c11: 0.0,
            c22: 0.0,
            c23: 0.0,
            c33: None,
        },
    });
    let s = model.solve_patch(&patch, 1.0, Creepage::new(0.0, 0.0, phi))?;
    if s.tangential.n_slip() > 0 {
        return Err(ExactError::InvalidOption {
            name: "spin",
            value: phi,
            expected: "no slip in the small-spin limit",
        });
    }
    Ok(-s.tangential.mz / (c.powi(4) * g * phi))
}

/// An [`ExactError`] as a [`CreepError`]: a non-positive load keeps the
/// interface's own variant, everything else is carried whole.
fn creep_error(e: ExactError) -> CreepError {
    match e {
        ExactError::NonPositiveLoad { load } => CreepError::InvalidNormalLoad { n: load },
        other => CreepError::Exact(other),
    }
}

/// The traction field as strips: one strip per run of consecutive contact
/// elements of a grid row, leading edge (largest x) first.
fn traction_field(grid: &Grid, pressure: &[f64], t: &TangentialSolution) -> TractionField {
    let mut strips = Vec::new();
    for j in 0..grid.ny {
        let mut current: Option<TractionStrip> = None;
        for i in (0..grid.nx).rev() {
            let k = grid.index(i, j);
            let state = match t.state[k] {
                ElementState::Exterior => None,
                ElementState::Stick => Some(CellState::Stick),
                ElementState::Slip => Some(CellState::Slip),
            };
            match state {
                Some(state) => {
                    let strip = current.get_or_insert_with(|| TractionStrip {
                        y: grid.y(j),
                        dy: grid.dy,
                        x_lead: grid.x(i) + 0.5 * grid.dx,
                        dx: grid.dx,
                        cells: Vec::new(),
                    });
                    strip.cells.push(TractionCell {
                        x: grid.x(i),
                        pressure: pressure[k],
                        tx: t.tx[k],
                        ty: t.ty[k],
                        state,
                    });
                }
                None => strips.extend(current.take()),
            }
        }
        strips.extend(current.take());
    }
    TractionField { strips }
}

impl CreepModel for Exact {
    fn name(&self) -> &'static str {
        MODEL
    }

    fn forces(&self, input: &CreepInput) -> Result<CreepForces, CreepError> {
        let s = self.run(input)?;
        Ok(CreepForces {
            fx: s.tangential.fx,
            fy: s.tangential.fy,
            mz: Some(s.tangential.mz),
        })
    }

    fn solve(&self, input: &CreepInput) -> Result<CreepSolution, CreepError> {
        let s = self.run(input)?;
        Ok(CreepSolution {
            forces: CreepForces {
                fx: s.tangential.fx,
                fy: s.tangential.fy,
                mz: Some(s.tangential.mz),
            },
            traction: Some(traction_field(&s.grid, &s.normal.pressure, &s.tangential)),
        })
    }
}
