//! The totals of each patch of a contact case, as `--json` prints them.

use super::patch::{PatchResult, SurfaceInfo};
use super::{ContactCase, Problem};
use serde::Serialize;
use wheelrail_contact::creep::Creepage;

/// The totals of one patch, as `--json` prints them (SI; forces on the wheel).
#[derive(Clone, Debug, Serialize)]
pub struct PatchTotals {
    /// what the patch is
    pub label: String,
    /// "normal", "rolling" or "shift"
    pub problem: String,
    /// Fx \[N\] on the wheel (0 for the normal problem)
    pub fx: f64,
    /// Fy \[N\] on the wheel
    pub fy: f64,
    /// Mz [N·m] on the wheel about the grid origin and the normal
    pub mz: f64,
    /// N \[N\]: normal load of the patch
    pub n: f64,
    /// contact area \[m²\]
    pub area: f64,
    /// largest element pressure \[Pa\]
    pub p_max: f64,
    /// elements of the grid, nx · ny
    pub n_elements: usize,
    /// iterations of the final solves: normal CG + tangential Newton
    pub iterations: usize,
    /// normal CG iterations
    pub iterations_normal: usize,
    /// tangential Newton iterations (0 for the normal problem)
    pub iterations_tangential: usize,
    /// approach δ \[m\]
    pub approach: f64,
    /// elements in contact
    pub n_contact: usize,
    /// elements in stick (tangential problems)
    pub n_stick: Option<usize>,
    /// elements in slip (tangential problems)
    pub n_slip: Option<usize>,
    /// √(5 Σp(x−x̄)²/Σp) \[m\]: the Hertz-equivalent semi-axis along x (exactly a for a Hertz pressure)
    pub a_moment: f64,
    /// the same along y \[m\]
    pub b_moment: f64,
    /// load centroid x̄, ȳ \[m\]
    pub x_centroid: f64,
    pub y_centroid: f64,
    /// grid: nx, ny and the potential contact area \[m\]
    pub nx: usize,
    pub ny: usize,
    pub x_min: f64,
    pub x_max: f64,
    pub y_min: f64,
    pub y_max: f64,
    /// μ (tangential problems)
    pub friction: Option<f64>,
    /// the creepages (rolling)
    pub creepage: Option<Creepage>,
    /// the rigid shift sx, sy \[m\] and rotation \[rad\] (transient shift)
    pub shift: Option<[f64; 3]>,
    /// final residuals of the normal and tangential solvers [-]
    pub residual_normal: f64,
    pub residual_tangential: Option<f64>,
    /// where the patch sits (profiles gap)
    pub surface: Option<SurfaceInfo>,
    /// the contact reaches the cut between two contact regions (accepted
    /// with `[contact.profiles] allow_joined_regions = true`)
    pub cut_contact: bool,
}

/// The totals of a solved patch.
pub fn totals(case: &ContactCase, r: &PatchResult) -> PatchTotals {
    let (friction, creepage) = match case.problem {
        Problem::Normal => (None, None),
        Problem::Rolling { friction, creepage } => (Some(friction), Some(creepage)),
        Problem::Shift { friction, .. } => (Some(friction), None),
    };
    let t = r.tangential.as_ref();
    let (grid, n) = match &r.normal {
        Some(p) => (Some(p.grid), Some(&p.normal)),
        None => (None, None),
    };
    let (mut sp, mut sx, mut sy) = (0.0, 0.0, 0.0);
    if let (Some(g), Some(n)) = (grid, n) {
        for j in 0..g.ny {
            for i in 0..g.nx {
                let p = n.pressure[g.index(i, j)];
                sp += p;
                sx += p * g.x(i);
                sy += p * g.y(j);
            }
        }
    }
    let (xc, yc) = if sp > 0.0 { (sx / sp, sy / sp) } else { (0.0, 0.0) };
    let (mut mxx, mut myy) = (0.0, 0.0);
    if let (Some(g), Some(n)) = (grid, n) {
        for j in 0..g.ny {
            for i in 0..g.nx {
                let p = n.pressure[g.index(i, j)];
                mxx += p * (g.x(i) - xc).powi(2);
                myy += p * (g.y(j) - yc).powi(2);
            }
        }
    }
    let moment = |m: f64| if sp > 0.0 { (5.0 * m / sp).sqrt() } else { 0.0 };
    let z = |v: f64| v + 0.0;
    PatchTotals {
        label: r.spec.label.clone(),
        problem: case.problem.name().into(),
        fx: z(t.map_or(0.0, |t| t.fx)),
        fy: z(t.map_or(0.0, |t| t.fy)),
        mz: z(t.map_or(0.0, |t| t.mz)),
        n: n.map_or(0.0, |n| n.load),
        area: n.map_or(0.0, |n| n.area),
        p_max: n.map_or(0.0, |n| n.p_max),
        n_elements: grid.map_or(0, |g| g.len()),
        iterations: n.map_or(0, |n| n.iterations) + t.map_or(0, |t| t.iterations),
        iterations_normal: n.map_or(0, |n| n.iterations),
        iterations_tangential: t.map_or(0, |t| t.iterations),
        approach: n.map_or(0.0, |n| n.approach),
        n_contact: n.map_or(0, |n| n.n_contact),
        n_stick: t.map(|t| t.n_stick()),
        n_slip: t.map(|t| t.n_slip()),
        a_moment: moment(mxx),
        b_moment: moment(myy),
        x_centroid: z(xc),
        y_centroid: z(yc),
        nx: grid.map_or(case.nx, |g| g.nx),
        ny: grid.map_or(case.ny, |g| g.ny),
        x_min: grid.map_or(0.0, |g| g.x_min),
        x_max: grid.map_or(0.0, |g| g.x_min + g.nx as f64 * g.dx),
        y_min: grid.map_or(0.0, |g| g.y_min),
        y_max: grid.map_or(0.0, |g| g.y_min + g.ny as f64 * g.dy),
        friction,
        creepage,
        shift: r.shift.map(|s| [s.sx, s.sy, s.rotation]),
        residual_normal: n.map_or(0.0, |n| n.residual),
        residual_tangential: t.map(|t| t.residual),
        surface: r.spec.surface.clone(),
        cut_contact: r.cut.is_some(),
    }
}
