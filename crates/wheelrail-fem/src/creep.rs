//! `fem` as a creep-force model behind the common interface
//! ([`wheelrail_contact::creep::CreepModel`]): the steady creep force of
//! the finite-element bodies of a Hertz ellipse (issue #13 item 5).
//!
//! # The bodies of an ellipse
//!
//! For a Hertz patch (a, b, N, G, ν) the gap is h = A x² + B y² with A, B
//! from Hertz's theory ([`hertz_gap_coefficients`]). The bodies meshed are
//! the thesis' crossed ones: a wheel of revolution of rolling radius
//! R1 = 1/(2A) on a rail straight along x, the lateral curvature shared
//! by both (each crowned with R' = 1/B, so that 1/R'1 + 1/R'2 = 2B), both of the patch's material (E = 2G(1 + ν), ν), the blocks
//! sized in multiples of the semi-axes ([`MeshOptions`]), on an n × n grid
//! over the ellipse's box enlarged by `margin`. Their steady rolling on the
//! exact solver ([`crate::rolling::steady`]) gives Fx, Fy, Mz (about the
//! patch centre).
//!
//! **What this assumes.** Only the patch's curvatures are the real
//! bodies': a wheel and rail of other shape away from the patch (a flange,
//! a web) are replaced by the crossed blocks. The normalised forces of
//! these bodies depend on a/b and ν, and, beyond the half-space, weakly on
//! the load level through the bodies' shape beyond the gap (R1/a grows
//! as the patch shrinks); the finite-body effects are those measured in
//! docs/fem.md ("Rolling").
//!
//! **Uncoupled.** The model drops the FE bodies' normal–tangential
//! coupling blocks A_nt, A_tn and solves the normal and the tangential
//! problem one after the other, as Kalker's exact theory does for
//! quasi-identical materials (K = 0). Two truncated blocks of different
//! shape couple weakly (max|A_nt|/max|A_nn| ≈ 9e-4), which gives a small
//! creep force at zero creepage, the free-rolling force of the blocks
//! (−7e-4 μN at the default block, −1.7e-4 at twice its size; docs/fem.md,
//! "Rolling"): a finite-body effect of the truncation, not of the wheel
//! and rail, and one that would break the odd symmetry F(−υ) = −F(υ) a
//! creep-force law and its table rely on (the table divides by the
//! creepage's magnitude). `wheelrail fem` keeps the coupling.
//!
//! **Cost.** A model costs seconds (12 × 12: about 8 s, 100 k DOF, 1 GB
//! with its factors) and a creep force milliseconds, so the condensed
//! compliance of each patch geometry is kept (the factors dropped: 2 MB
//! at 12 × 12), every one that was built: a table builder asking many
//! creepages of each of its ellipses, pass after pass, builds each once. Curving with FE creep forces goes through a table of
//! this model (`wheelrail table build` with `model = "fem"`; the patch
//! changes with every Newton step, a table does not).

use crate::cache::{CacheKey, FeCache};
use crate::material::Isotropic;
use crate::mesh::{CrossedBodies, Crown, MeshOptions, SemiAxes, Size};
use crate::model::{Condensation, FeContact, FeModelError};
use crate::rolling::{steady_on, RollingContact};
use crate::solve::SolverOptions;
use std::sync::Arc;
use wheelrail_contact::creep::table::build::{
    evaluate_tasks, normalised_forces, patch_groups, BuildError, OnPoint, PointSource, Query, REFERENCE,
};
use wheelrail_contact::creep::{ContactPatch, CreepForces, CreepInput, CreepModel, EllipticPatch};
use wheelrail_contact::error::CreepError;
use wheelrail_contact::exact::gap;
use wheelrail_contact::exact::model::hertz_gap_coefficients;
use wheelrail_contact::exact::transient::TransientOptions;
use wheelrail_contact::exact::{DenseCompliance, Grid, NormalOptions};

const MODEL: &str = "fem";

/// The finite-element creep model (module docs).
#[derive(Clone, Debug)]
pub struct FeCreep {
    /// cells per side of the contact grid
    pub cells: usize,
    /// the grid's enlargement of the ellipse's box (0.15: 15 %)
    pub margin: f64,
    /// the blocks (sizes in multiples of the semi-axes)
    pub mesh: MeshOptions,
    /// the sparse solver
    pub solver: SolverOptions,
    /// the solvers' options of the contact problem
    pub options: TransientOptions,
    /// the condensed compliances built, per patch geometry, shared (all kept)
    pub cache: Arc<FeCache<DenseCompliance>>,
}

impl FeCreep {
    /// The model on `cells` × `cells` cells with the default blocks
    /// (half-length 3.5 a, half-width 4 b, depth 5 max(a, b)), the exact
    /// model's margin rule (15 %, raised to 2/(n − 2) on coarse grids, so
    /// that `exact` on the same cell count solves on the same grid) and a
    /// cache of two models.
    pub fn new(cells: usize) -> FeCreep {
        FeCreep {
            cells,
            margin: if cells > 2 {
                0.15f64.max(2.0 / (cells as f64 - 2.0))
            } else {
                0.15
            },
            mesh: MeshOptions {
                half_length: Size::TimesSemiAxis(3.5),
                ..MeshOptions::default()
            },
            solver: SolverOptions::default(),
            options: TransientOptions {
                normal: NormalOptions {
                    allow_edge_contact: true,
                    ..NormalOptions::default()
                },
                ..TransientOptions::default()
            },
            cache: Arc::new(FeCache::new(usize::MAX)),
        }
    }

    /// The grid, gap and bodies of a patch.
    fn geometry(&self, e: &EllipticPatch) -> Result<(Grid, Vec<f64>, CrossedBodies), CreepError> {
        let (ca, cb) = hertz_gap_coefficients(e.a, e.b, e.normal_load, e.shear_modulus, e.poisson_ratio);
        if !(ca > 0.0 && cb > 0.0 && ca.is_finite() && cb.is_finite()) {
            return Err(CreepError::External {
                model: MODEL,
                message: format!("the Hertz gap of the patch is not positive definite (A = {ca}, B = {cb} 1/m)"),
            });
        }
        let (ax, by) = (e.a * (1.0 + self.margin), e.b * (1.0 + self.margin));
        let grid = Grid::new(self.cells, self.cells, -ax, ax, -by, by)?;
        // the lateral curvature shared by both bodies: each crowned 1/B,
        // so that a narrow ellipse (large a/b, large B) keeps crowns wider
        // than the blocks (4 b)
        let bodies = CrossedBodies {
            rolling_radius: 1.0 / (2.0 * ca),
            wheel_crown: Crown::circle(1.0 / cb),
            rail_crown: Crown::circle(1.0 / cb),
        };
        Ok((grid, gap::hertz(&grid, ca, cb), bodies))
    }

    /// The condensed FE compliance of a patch and its gap, from the cache
    /// or built.
    pub fn model(&self, e: &EllipticPatch) -> Result<(Arc<DenseCompliance>, Vec<f64>), CreepError> {
        let (grid, gap, bodies) = self.geometry(e)?;
        let material = Isotropic::new(2.0 * e.shear_modulus * (1.0 + e.poisson_ratio), e.poisson_ratio)
            .map_err(|err| external(err.to_string()))?;
        let key = CacheKey {
            grid,
            bodies: format!(
                "crossed: R1 = {:e} m, R'2 = {:e} m",
                bodies.rolling_radius, bodies.rail_crown.radius_positive_y
            ),
            mesh: self.mesh,
            solver: self.solver,
            materials: (material, material),
            condensation: Condensation::Translated,
        };
        let semi = SemiAxes { a: e.a, b: e.b };
        let fe = self
            .cache
            .get_or_build(&key, || {
                let mesher = |g: &Grid| bodies.mesh(g, semi, &self.mesh);
                let fe = FeContact::build(
                    &grid,
                    &mesher,
                    (material, material),
                    self.solver,
                    Condensation::Translated,
                    &mut |_, _, _| {},
                )?;
                // the factors and the coupling blocks are dropped here
                // (module docs, "Uncoupled")
                DenseCompliance::from_blocks(fe.grid, fe.compliance.nn().to_vec(), fe.compliance.tt().to_vec(), None)
                    .map_err(FeModelError::Compliance)
            })
            .map_err(|err| external(err.to_string()))?;
        Ok((fe, gap))
    }
}

fn external(message: String) -> CreepError {
    CreepError::External { model: MODEL, message }
}

impl CreepModel for FeCreep {
    fn name(&self) -> &'static str {
        MODEL
    }

    fn forces(&self, input: &CreepInput) -> Result<CreepForces, CreepError> {
        input.validate()?;
        let ContactPatch::Ellipse(e) = &input.patch else {
            return Err(CreepError::UnsupportedPatch { model: MODEL });
        };
        let (fe, gap) = self.model(e)?;
        let contact = RollingContact {
            gap: &gap,
            load: e.normal_load,
            friction: input.friction,
            penalty: None,
        };
        let s = steady_on(&fe, &contact, input.creepage, &self.options)?;
        let t = &s.tangential;
        Ok(CreepForces {
            fx: t.fx,
            fy: t.fy,
            mz: Some(t.mz),
        })
    }
}

/// The wheel's rolling radius of the FE table's reference bodies \[m\]: a
/// standard wheel (920 mm diameter), so that the crossed bodies of every
/// tabulated ellipse have a real wheel's curvature along x.
pub const TABLE_WHEEL_RADIUS: f64 = 0.46;

/// The reference patch of an FE table point (ν, a/b): the creep tables'
/// c = √(ab) = 6 mm and G = 80 GPa ([`REFERENCE`]), and the load N that
/// makes the wheel's radius 1/(2A) = [`TABLE_WHEEL_RADIUS`] (for fixed
/// a and b the Hertz gap coefficients grow linearly with N, so
/// N = N_ref · A_target/A_ref). The half-space's normalised forces do not
/// depend on N; the FE bodies' do, weakly (module docs), so their table
/// fixes the wheel instead of the load.
///
/// # Errors
/// The patch's ([`CreepError`]).
pub fn table_patch(nu: f64, ratio: f64) -> Result<EllipticPatch, CreepError> {
    let (c, n_ref, g, _) = REFERENCE;
    let r = ratio.sqrt();
    let reference = EllipticPatch::new(c * r, c / r, n_ref, g, nu)?;
    let (ca, _) = hertz_gap_coefficients(reference.a, reference.b, n_ref, g, nu);
    let n = n_ref * (1.0 / (2.0 * TABLE_WHEEL_RADIUS)) / ca;
    EllipticPatch::new(c * r, c / r, n, g, nu)
}

/// The FE model as a point source of the table builder
/// ([`wheelrail_contact::creep::table::build`]): each query on its
/// [`table_patch`], the (ν, a/b) groups in parallel (one FE model each,
/// built once through the model's cache), the points of a group in order.
#[derive(Clone, Debug)]
pub struct FeSource {
    /// the model
    pub model: FeCreep,
}

impl PointSource for FeSource {
    fn evaluate(&self, queries: &[Query], done: &OnPoint) -> Result<Vec<[f64; 3]>, BuildError> {
        // one task per (ν, a/b): the FE model is built once per patch
        let groups = patch_groups(queries);
        let tasks: Vec<&[usize]> = groups.iter().map(Vec::as_slice).collect();
        evaluate_tasks(
            queries,
            &tasks,
            done,
            || Ok(()),
            |_, q| {
                let (_, _, _, mu) = REFERENCE;
                let patch = table_patch(q.nu, q.ratio).map_err(|source| BuildError::Model {
                    nu: q.nu,
                    ratio: q.ratio,
                    ux: q.u.ux,
                    uy: q.u.uy,
                    uf: q.u.uf,
                    source,
                })?;
                let c = (patch.a * patch.b).sqrt();
                normalised_forces(&self.model, q, patch, c, mu)
            },
        )
    }
}
