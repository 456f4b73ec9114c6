//! The `curve` study (`wheelrail curve CASE.toml`): steady-state curving of one wheelset (the
//! thesis' CURV, Moas 1987 §3.4 and §5), at one operating point or along a
//! sweep of speed, radius or cant deficiency.
//!
//! The case gives the wheelset and track as for `wheelrail geometry`
//! (`[wheelset]`, `[track]`, `[geometry]`: the contact table the solver
//! reads its contact angles, rolling radii and curvatures from),
//! `[materials]`, and `[curving]` (docs/case-files.md). Outputs:
//! `curve.csv` (one row per point), `curve.svg` (lateral shift and yaw
//! against the swept variable and against cant deficiency),
//! `curve_spin.svg`, `curve_normal.svg` (normal loads, with the flange
//! force) and `curve_lv.svg` (L/V with the Nadal limit). `--json` prints an
//! array, one object per point.
//!
//! Exit status: 1 on a bad case or an operating point outside the model's
//! range (nothing is written), when no point converges (nothing is
//! written), or when more than half of the points fail ([`more_than_half_failed`];
//! the output is written); 0 otherwise. Each point that did not converge
//! gets a warning on stderr (its row carries `converged = false` and the reason).
//!
//! | file | holds |
//! |---|---|
//! | this file | case → [`Prepared`] (contact table, curving geometry, the built creep model) → [`solve_all`]; [`study`] |
//! | [`case`] | the raw `[curving]` sections and their validation into [`CurveCase`]; the operating points come from `wheelrail_curving::operating` |
//! | [`output`] | [`PointOut`] per point (`--json`), `curve.csv` |
//!
//! The binary adds the plots (its `commands::curve::plot`) and the exit status.

pub mod case;
pub mod output;

pub use case::{load_case, CurveCase, RawCurving};
pub use output::{point_out, points_csv, PointOut};
pub use wheelrail_curving::{Sweep as CurveSweep, SweepVariable};

use crate::case::CaseFile;
use anyhow::{anyhow, Context, Result};
use wheelrail_contact::creep::{CreepModel, ExactSpec, ModelSpec};
use wheelrail_contact::exact::NormalOptions;
use wheelrail_contact::problem::ProblemOptions;
use wheelrail_curving::{
    CurvingError, CurvingGeometry, CurvingProblem, CurvingSolution, NewtonOptions, Operating, PatchSource,
    ProfilePatches, Terms, Validity, WheelsetLoad,
};
use wheelrail_geometry::{contact_table, ContactSolver, GapOptions, Side};

/// The solver's inputs built from a case: contact geometry and creep model.
pub struct Prepared {
    /// the branches of the contact table with their Hertz ellipses
    pub geometry: CurvingGeometry,
    /// the creep model
    pub model: Box<dyn CreepModel>,
    /// Newton's options
    pub newton: NewtonOptions,
    /// x_f toward the left and the right \[m\]
    pub x_f: (Option<f64>, Option<f64>),
    /// each contact's patch from the profiles (`contact_patch = "profiles"`)
    pub patches: Option<ProfilePatches>,
}

/// What the cases of one wheelset on one track share: the contact search,
/// its table and the curving geometry (`wheelrail batch` builds it once per
/// profile pair).
#[derive(Clone)]
pub struct SharedGeometry {
    pub solver: ContactSolver,
    /// the branches of the contact table with their Hertz ellipses
    pub geometry: CurvingGeometry,
    /// x_f toward the left and the right \[m\]
    pub x_f: (Option<f64>, Option<f64>),
}

impl CurveCase {
    /// Computes the contact table and the curving geometry and builds the model.
    pub fn prepare(&self) -> Result<Prepared> {
        self.prepare_with(&self.shared_geometry()?)
    }

    /// The contact search, table and curving geometry of this case's
    /// wheelset, track, `[geometry]` and materials.
    pub fn shared_geometry(&self) -> Result<SharedGeometry> {
        let g = &self.geometry;
        let solver =
            ContactSolver::new(&g.wheelset, &g.track, g.search.clone()).context("setting up the contact search")?;
        let table = contact_table(&solver, &g.table).context("the contact-geometry table")?;
        let x_f = (table.x_f_left, table.x_f_right);
        let geometry =
            CurvingGeometry::new(&solver, &table, &self.materials).context("the curving geometry (branches, Hertz)")?;
        Ok(SharedGeometry { solver, geometry, x_f })
    }

    /// [`prepare`](Self::prepare) on a geometry already computed for the
    /// same wheelset, track, `[geometry]` and materials.
    pub fn prepare_with(&self, shared: &SharedGeometry) -> Result<Prepared> {
        let SharedGeometry { solver, geometry, x_f } = shared.clone();
        let c = &self.curving;
        // profile patches: the exact model starts each rolling solve from the
        // last traction on the contact's kept grid, and accepts contact at the
        // grid's edges (checked by the patches, which know the surface's ends)
        let (spec, patches) = match (&c.model, c.profile_patches) {
            (ModelSpec::Exact(e), true) => {
                let e = ExactSpec {
                    warm_start: true,
                    normal: NormalOptions {
                        allow_edge_contact: true,
                        ..e.normal
                    },
                    ..*e
                };
                let options = ProblemOptions {
                    nx: e.grid.nx,
                    ny: e.grid.ny,
                    normal: e.normal,
                    tangential: e.tangential,
                    ..ProblemOptions::default()
                };
                let patches = ProfilePatches::new(solver.clone(), GapOptions::default(), options, self.materials);
                (ModelSpec::Exact(e), Some(patches))
            }
            (spec, _) => (spec.clone(), None),
        };
        // checked against its keys when read
        let model = spec.build().map_err(|e| anyhow!("[curving.{}]: {e}", c.model.name()))?;
        let mut newton = NewtonOptions::default();
        if let Some(t) = c.tolerance {
            newton.step_tolerance = t;
        }
        if let Some(n) = c.max_iterations {
            newton.max_iterations = n;
        }
        if let Some(h) = c.jacobian_step {
            newton.jacobian_step = h;
        }
        Ok(Prepared {
            geometry,
            model,
            newton,
            x_f,
            patches,
        })
    }
}

/// Solves every operating point of a prepared case, in order, each from
/// the last converged one; `tick` after each point.
pub fn solve_all(
    case: &CurveCase,
    prepared: &Prepared,
    tick: &mut dyn FnMut(usize),
) -> Vec<(Operating, Result<CurvingSolution, CurvingError>)> {
    let problem = CurvingProblem {
        geometry: &prepared.geometry,
        load: WheelsetLoad::new(case.curving.axle_load),
        friction: case.curving.friction,
        model: prepared.model.as_ref(),
        newton: prepared.newton,
        terms: Terms::default(),
        validity: Validity::default(),
        patches: match &prepared.patches {
            Some(p) => PatchSource::Profiles(p),
            None => PatchSource::Hertz,
        },
    };
    let ops = case.operating_points();
    let results = wheelrail_curving::sweep(&problem, &ops, tick);
    ops.into_iter().zip(results).collect()
}

/// The exit-status rule of a run: more than half of its points failed
/// (README, docs/case-files.md). Then `curve` exits 1, its output written.
pub fn more_than_half_failed(failed: usize, points: usize) -> bool {
    2 * failed > points
}

/// The warning before a sweep when the outer wheel has no flange contact
/// within the contact table: a point that pushes the wheelset beyond the
/// table does not converge.
pub fn warn_no_flange_contact(file: &CaseFile, case: &CurveCase, prepared: &Prepared) {
    let outer = case.outer_side();
    let outer_x_f = match outer {
        Side::Left => prepared.x_f.0,
        Side::Right => prepared.x_f.1,
    };
    if outer_x_f.is_none() {
        let (lo, hi) = prepared.geometry.range();
        crate::warn::emit(format!(
            "{}: no flange contact of the {outer} (outer) wheel within the table's shifts {:.2} … {:.2} mm; a point that pushes the wheelset beyond them will not converge: extend [geometry] {}",
            file.path.display(),
            lo * 1e3,
            hi * 1e3,
            if outer == Side::Left { "shift_max" } else { "shift_min" }
        ));
    }
}

/// The warnings after a sweep: each point that did not converge, and the
/// points whose patch reaches the cut toward the next contact region.
pub fn warn_points(file: &CaseFile, points: &[PointOut]) {
    for p in points.iter().filter(|p| !p.converged) {
        crate::warn::emit(format!(
            "{}: the point V = {:.4} m/s, R = {} m (φ_D = {:.5} rad) did not converge: {}",
            file.path.display(),
            p.speed,
            p.radius.map(|r| format!("{r:.3}")).unwrap_or_else(|| "inf".into()),
            p.cant_deficiency,
            p.reason.as_deref().unwrap_or("")
        ));
    }
    let cut: Vec<&PointOut> = points
        .iter()
        .filter(|p| p.converged && p.contacts.iter().any(|c| c.cut_contact))
        .collect();
    if let Some(first) = cut.first() {
        crate::warn::emit(format!(
            "{}: at {} point(s) (the first at R = {} m) a contact patch reaches the cut toward the next contact region of its wheel: the two regions would join into one conformal patch, which one plane per region cuts off there (\"cut_contact\": true in the JSON; docs/curving.md §11)",
            file.path.display(),
            cut.len(),
            first.radius.map(|r| format!("{r:.3}")).unwrap_or_else(|| "inf".into()),
        ));
    }
}

/// The whole study of a case file: validation, the contact table and
/// model, every operating point (`tick` after each) and the warnings; the
/// points are what `wheelrail curve --json` prints. A point that did not
/// converge is a row with `converged = false` and its reason, not an
/// error; the binary's exit status adds the rule of
/// [`more_than_half_failed`].
pub fn study(file: &CaseFile, tick: &mut dyn FnMut(usize)) -> Result<Vec<PointOut>> {
    solve_checked(file, &load_case(file)?, tick)
}

/// The contact table, the model, the points and the warnings of [`study`],
/// on a case already validated.
pub fn solve_checked(file: &CaseFile, case: &CurveCase, tick: &mut dyn FnMut(usize)) -> Result<Vec<PointOut>> {
    let prepared = case.prepare().with_context(|| file.path.display().to_string())?;
    Ok(solve_prepared(file, case, &prepared, tick))
}

/// Every point of a prepared case as its [`PointOut`], with the warnings
/// of [`study`] (the flange contact before, the failed and cut points after).
pub fn solve_prepared(
    file: &CaseFile,
    case: &CurveCase,
    prepared: &Prepared,
    tick: &mut dyn FnMut(usize),
) -> Vec<PointOut> {
    warn_no_flange_contact(file, case, prepared);
    let points: Vec<PointOut> = solve_all(case, prepared, tick)
        .iter()
        .map(|(op, r)| point_out(op, r))
        .collect();
    warn_points(file, &points);
    points
}
