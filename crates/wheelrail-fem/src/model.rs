//! The finite-element contact model of a wheel and a rail: both bodies
//! meshed around one contact, factorised under the thesis' supports and
//! condensed onto the contact grid, as a compliance of the exact contact
//! solver ([`wheelrail_contact::exact::Compliance`], through
//! [`DenseCompliance`]), with the recovery of the fields in the whole mesh.
//!
//! # Condensation by translation
//!
//! Both bodies are uniform along the rolling direction: the rail is an
//! extrusion, the wheel a surface of revolution meshed uniformly in angle
//! (`mesh::body`). So a load on one cross-section of cells gives the
//! flexibility for every other by a shift of whole cells (CONTACT's
//! y-varying influence coefficients, here read off the FE bodies), and
//! 3 × ny solves per body replace 3 × nx × ny
//! ([`Condensation::Translated`], the default):
//!
//! ```text
//! G[(i, j), (i', j')] = g_{j j'}(i − i'),   g_{j j'}(d) = G_ext[(c + d, j), (c, j')]
//! ```
//!
//! with `G_ext` the flexibility on an extended grid of 2nx − 1 columns
//! (the contact grid extended by ⌊nx/2⌋ columns before it and the rest
//! after, on which the body is meshed) loaded only at its column c = nx − 1.
//! The contact grid's own cells are columns ⌊nx/2⌋ … ⌊nx/2⌋ + nx − 1 of the
//! extended grid, so the surface nodes still lie exactly on the contact
//! grid. What this neglects is the ends of the meshed block: the translated
//! coefficient of two cells a distance d apart is taken with the load at
//! the block's middle, while in the contact problem the load may sit up to
//! nx/2 cells off it, nearer one end. [`Condensation::Direct`] loads every
//! cell (3 nx ny solves) and has no such error. Measured
//! (`tests/fe_contact.rs`, Example #1 on 8 × 8 cells over ±1.15 a ×
//! ±1.15 b, half-length 3.5 a): the largest entry difference of the two
//! compliances is 2.0e-3 of the largest diagonal entry, and p_max differs
//! by 9.4e-6 relative; the asymmetry before symmetrisation is 1.6e-3
//! translated against 8.0e-4 direct.
//!
//! # The normal–tangential coupling
//!
//! Two finite bodies of different shape couple the normal and tangential
//! problems even in one material (`A_nt ≠ 0`). The pair's coupling blocks
//! are kept in the compliance ([`FeContact::coupling_ratio`] reports
//! max|A_nt| / max|A_nn|): the static normal problem without friction does
//! not need them; the coupled outer iteration of
//! `wheelrail_contact::exact::solve_coupled` uses them where friction acts.

use crate::condense::{columns, flexibility, pair_compliance, Columns, Flexibility};
use crate::error::FemError;
use crate::material::Isotropic;
use crate::mesh::{BodyPair, MeshError};
use crate::solve::SolverOptions;
use crate::statics::{recover, BodyModel, BodyResult};
use std::time::Instant;
use thiserror::Error;
use wheelrail_contact::exact::{DenseCompliance, ExactError, Grid};

/// How the bodies' stiffness is condensed onto the contact grid.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Condensation {
    /// loads on one cross-section, shifted along x (module doc); 3 ny solves per body
    #[default]
    Translated,
    /// a load on every cell; 3 nx ny solves per body
    Direct,
}

/// The phases reported to a progress callback.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// meshing both bodies
    Mesh,
    /// assembling and factorising the wheel's stiffness
    FactorWheel,
    /// assembling and factorising the rail's stiffness
    FactorRail,
    /// the wheel's condensation solves
    CondenseWheel,
    /// the rail's condensation solves
    CondenseRail,
}

/// Errors of building the FE contact model.
#[derive(Debug, Error)]
pub enum FeModelError {
    /// the meshes could not be made
    #[error("mesh: {0}")]
    Mesh(#[from] MeshError),
    /// the FE solution failed
    #[error("finite elements: {0}")]
    Fem(#[from] FemError),
    /// the compliance was not accepted by the contact solver
    #[error("compliance: {0}")]
    Compliance(#[from] ExactError),
    /// the two meshes are not on the grid they were asked for
    #[error("the {body} mesh is on another contact grid than the one asked for")]
    GridMismatch {
        /// "wheel" or "rail"
        body: &'static str,
    },
}

/// Wall-clock times of the phases \[s\].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Timings {
    /// meshing both bodies
    pub mesh: f64,
    /// pattern, assembly and element matrices of both bodies
    pub assembly: f64,
    /// ordering and symbolic factorisation of both bodies
    pub ordering: f64,
    /// numeric factorisation of both bodies
    pub factorisation: f64,
    /// condensation solves of both bodies
    pub condensation: f64,
}

/// The FE contact model of one wheel/rail contact.
#[derive(Debug)]
pub struct FeContact {
    /// the contact grid
    pub grid: Grid,
    /// the wheel: mesh, material, factorised stiffness
    pub wheel: BodyModel,
    /// the rail
    pub rail: BodyModel,
    /// columns of the meshed surface grid before the contact grid's first
    /// (0 unless condensed by translation)
    pub column_offset: usize,
    /// the pair's compliance on `grid` (symmetrised)
    pub compliance: DenseCompliance,
    /// max|G − Gᵀ| / max|diag G| of the pair's flexibility before it was
    /// symmetrised ([`Flexibility::asymmetry`])
    pub asymmetry: f64,
    /// max|A_nt| / max|A_nn|: how strongly the bodies couple the normal and
    /// tangential problems
    pub coupling_ratio: f64,
    /// how it was condensed
    pub condensation: Condensation,
    /// wall-clock times of the phases
    pub timings: Timings,
}

/// The grid the bodies are meshed on for `condensation`, and its column
/// offset to the contact grid (module doc).
pub fn mesh_grid(grid: &Grid, condensation: Condensation) -> (Grid, usize) {
    match condensation {
        Condensation::Direct => (*grid, 0),
        Condensation::Translated => {
            let before = grid.nx / 2;
            let after = grid.nx - 1 - before;
            let x_max = grid.x_min + grid.nx as f64 * grid.dx;
            let ext = Grid {
                nx: 2 * grid.nx - 1,
                ny: grid.ny,
                dx: grid.dx,
                dy: grid.dy,
                x_min: grid.x_min - before as f64 * grid.dx,
                y_min: grid.y_min,
            };
            debug_assert!((ext.x_min + ext.nx as f64 * ext.dx - (x_max + after as f64 * grid.dx)).abs() < 1e-12);
            (ext, before)
        }
    }
}

/// The flexibility on the contact grid from the translated columns of the
/// extended grid's flexibility (module doc; `ext` loaded at its column
/// c = nx − 1, cell (c, j) being `ext.loaded[j]`).
fn translate(grid: &Grid, ext: &Columns) -> Flexibility {
    let (nx, ny) = (grid.nx, grid.ny);
    let n = grid.len();
    let m = 3 * n;
    let c = nx - 1;
    let mut matrix = vec![0.0; m * m];
    for j in 0..ny {
        for i in 0..nx {
            let k = grid.index(i, j);
            for jp in 0..ny {
                for ip in 0..nx {
                    let l = grid.index(ip, jp);
                    // observation column c + (i − i') of the extended grid
                    let io = c + i - ip;
                    let ko = ext.grid.index(io, j);
                    for a in 0..3 {
                        for b in 0..3 {
                            matrix[(3 * k + a) * m + 3 * l + b] = ext.at(ko, a, jp, b);
                        }
                    }
                }
            }
        }
    }
    Flexibility { grid: *grid, matrix }
}

/// The translated flexibility of one body: only column c's loads solved.
fn translated_flexibility(
    grid: &Grid,
    model: &BodyModel,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Flexibility, FemError> {
    let ext = model.body.surface.grid;
    let c = grid.nx - 1;
    let loaded: Vec<usize> = (0..ext.ny).map(|j| ext.index(c, j)).collect();
    let partial = columns(&model.body, &model.solver, &loaded, progress)?;
    Ok(translate(grid, &partial))
}

impl FeContact {
    /// Meshes both bodies with `mesher` (given the grid to mesh on, which
    /// for [`Condensation::Translated`] is the extended grid of
    /// [`mesh_grid`]), factorises them under the thesis' supports and
    /// condenses them onto `grid`. `progress(phase, done, total)` is called
    /// as the phases advance.
    ///
    /// # Errors
    /// [`FeModelError`]: the mesher's, the FE solver's, or the compliance's.
    pub fn build(
        grid: &Grid,
        mesher: &dyn Fn(&Grid) -> Result<BodyPair, MeshError>,
        materials: (Isotropic, Isotropic),
        solver: SolverOptions,
        condensation: Condensation,
        progress: &mut dyn FnMut(Phase, usize, usize),
    ) -> Result<FeContact, FeModelError> {
        let mut timings = Timings::default();
        let (mesh_on, column_offset) = mesh_grid(grid, condensation);
        progress(Phase::Mesh, 0, 1);
        let t = Instant::now();
        let pair = mesher(&mesh_on)?;
        timings.mesh = t.elapsed().as_secs_f64();
        progress(Phase::Mesh, 1, 1);
        for (body, mesh) in [("wheel", &pair.wheel), ("rail", &pair.rail)] {
            if mesh.surface.grid != mesh_on {
                return Err(FeModelError::GridMismatch { body });
            }
        }
        progress(Phase::FactorWheel, 0, 1);
        let wheel = BodyModel::new(pair.wheel, materials.0, solver)?;
        progress(Phase::FactorWheel, 1, 1);
        progress(Phase::FactorRail, 0, 1);
        let rail = BodyModel::new(pair.rail, materials.1, solver)?;
        progress(Phase::FactorRail, 1, 1);
        for s in [wheel.solver.stats(), rail.solver.stats()] {
            timings.assembly += s.pattern_seconds + s.assembly_seconds;
            timings.ordering += s.symbolic_seconds;
            timings.factorisation += s.numeric_seconds;
        }
        let t = Instant::now();
        let (gw, gr) = match condensation {
            Condensation::Direct => (
                flexibility(&wheel.body, &wheel.solver, |d, n| progress(Phase::CondenseWheel, d, n))?,
                flexibility(&rail.body, &rail.solver, |d, n| progress(Phase::CondenseRail, d, n))?,
            ),
            Condensation::Translated => (
                translated_flexibility(grid, &wheel, &mut |d, n| progress(Phase::CondenseWheel, d, n))?,
                translated_flexibility(grid, &rail, &mut |d, n| progress(Phase::CondenseRail, d, n))?,
            ),
        };
        timings.condensation = t.elapsed().as_secs_f64();
        let (pair_flex, asymmetry) = pair_compliance(&gw, &gr);
        let (nn, tt, nt, tn) = pair_flex.blocks();
        let max_abs = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let coupling_ratio = max_abs(&nt).max(max_abs(&tn)) / max_abs(&nn);
        let compliance = DenseCompliance::from_blocks(*grid, nn, tt, Some((nt, tn)))?;
        Ok(FeContact {
            grid: *grid,
            wheel,
            rail,
            column_offset,
            compliance,
            asymmetry,
            coupling_ratio,
            condensation,
            timings,
        })
    }

    /// Degrees of freedom of both bodies.
    pub fn n_dof(&self) -> usize {
        self.wheel.body.mesh.n_dof() + self.rail.body.mesh.n_dof()
    }

    /// Elements of both bodies.
    pub fn n_elements(&self) -> usize {
        self.wheel.body.mesh.n_elements() + self.rail.body.mesh.n_elements()
    }

    /// The displacements, stresses and reactions of both bodies under the
    /// contact tractions (p, tx, ty) per cell of the contact grid \[Pa\],
    /// acting on the wheel (the rail takes them negated).
    ///
    /// # Errors
    /// [`FemError::TractionLength`] for a field of another length than the
    /// grid's; the stress recovery's errors.
    pub fn recover(&self, tractions: &[[f64; 3]]) -> Result<(BodyResult, BodyResult), FemError> {
        if tractions.len() != self.grid.len() {
            return Err(FemError::TractionLength {
                cells: self.grid.len(),
                got: tractions.len(),
            });
        }
        let on = self.wheel.body.surface.grid;
        let mut ext = vec![[0.0; 3]; on.len()];
        for j in 0..self.grid.ny {
            for i in 0..self.grid.nx {
                ext[on.index(i + self.column_offset, j)] = tractions[self.grid.index(i, j)];
            }
        }
        Ok((recover(&self.wheel, &ext)?, recover(&self.rail, &ext)?))
    }
}
