//! The patches of a contact case: the undeformed gap of each ([`Shape`]),
//! the potential contact area (module docs of `contact`), the normal
//! problem (one patch; or several with a common vertical approach) and the
//! tangential problem on its pressure.

use super::{ContactCase, Extent, GapKind, LoadSpec, Problem, ShiftTarget};
use crate::commands::geometry;
use anyhow::{anyhow, bail, Context, Result};
use serde::Serialize;
use wheelrail_contact::exact::tangential::{solve_rolling, solve_shift, RigidShift, TangentialSolution};
use wheelrail_contact::exact::{
    gap as exact_gap, solve_normal, ExactError, Grid, Influence, NormalOptions, NormalSolution, NormalTarget,
};
use wheelrail_contact::{HertzGeometry, HertzSolution};
use wheelrail_core::MaterialPair;
use wheelrail_geometry::GapSurface;

/// The undeformed gap of one patch, in the patch frame (x rolling, y lateral).
#[derive(Clone, Debug)]
pub enum Shape {
    /// `A x² + B y²`, with the Hertz semi-axes a, b \[m\] of the case's load
    Hertz { a_coef: f64, b_coef: f64, a: f64, b: f64 },
    /// the thesis' Example #2 (radii \[m\])
    Example2 {
        r1: f64,
        r1p_negative_y: f64,
        r1p_positive_y: f64,
        r2p: f64,
    },
    /// a wheel/rail gap surface; `y = σ s` (docs/geometry.md)
    Surface(Box<GapSurface>),
}

impl Shape {
    /// h(x, y) \[m\].
    pub fn h(&self, x: f64, y: f64) -> f64 {
        match self {
            Shape::Hertz { a_coef, b_coef, .. } => a_coef * x * x + b_coef * y * y,
            Shape::Example2 {
                r1,
                r1p_negative_y,
                r1p_positive_y,
                r2p,
            } => {
                let r1p = if y < 0.0 { r1p_negative_y } else { r1p_positive_y };
                x * x / (2.0 * r1) + 0.5 * y * y * (1.0 / r1p + 1.0 / r2p)
            }
            Shape::Surface(s) => s.at(x, s.side.sign() * y),
        }
    }

    /// The gap at the element centres of `grid` \[m\].
    pub fn sample(&self, grid: &Grid) -> Vec<f64> {
        match self {
            Shape::Hertz { a_coef, b_coef, .. } => exact_gap::hertz(grid, *a_coef, *b_coef),
            Shape::Example2 {
                r1,
                r1p_negative_y,
                r1p_positive_y,
                r2p,
            } => exact_gap::moas_example2(grid, *r1, *r1p_negative_y, *r1p_positive_y, *r2p),
            Shape::Surface(_) => exact_gap::sampled(grid, |x, y| self.h(x, y)),
        }
    }

    /// A box [x_min, x_max, y_min, y_max] \[m\] that holds the region
    /// {h < δ} (which holds the contact area at approach δ), or `None` if
    /// the gap nowhere falls below δ.
    pub fn region(&self, delta: f64) -> Option<[f64; 4]> {
        if delta <= 0.0 {
            return None;
        }
        match self {
            Shape::Hertz { a_coef, b_coef, .. } => {
                let (x, y) = ((delta / a_coef).sqrt(), (delta / b_coef).sqrt());
                Some([-x, x, -y, y])
            }
            Shape::Example2 {
                r1,
                r1p_negative_y,
                r1p_positive_y,
                r2p,
            } => {
                let x = (2.0 * r1 * delta).sqrt();
                let side = |r1p: f64| (2.0 * delta / (1.0 / r1p + 1.0 / r2p)).sqrt();
                Some([-x, x, -side(*r1p_negative_y), side(*r1p_positive_y)])
            }
            Shape::Surface(s) => {
                let (mut lo, mut hi, mut xmax) = (f64::INFINITY, f64::NEG_INFINITY, 0.0_f64);
                let n = s.s.len();
                let ds = if n > 1 {
                    (s.s[n - 1] - s.s[0]) / (n - 1) as f64
                } else {
                    0.0
                };
                for k in 0..n {
                    if s.h0[k] < delta {
                        lo = lo.min(s.s[k] - ds);
                        hi = hi.max(s.s[k] + ds);
                        let kr = s.rolling_curvature[k].max(1e-6);
                        xmax = xmax.max((2.0 * (delta - s.h0[k]) / kr).sqrt());
                    }
                }
                if lo >= hi || xmax <= 0.0 {
                    return None;
                }
                let (lo, hi) = (lo.max(s.s[0]), hi.min(s.s[n - 1]));
                let (y0, y1) = if s.side.sign() > 0.0 { (lo, hi) } else { (-hi, -lo) };
                Some([-xmax, xmax, y0, y1])
            }
        }
    }

    /// The lateral range \[m\] over which the gap is known (a gap surface's
    /// samples, in patch y), `None` where it is unbounded.
    pub fn y_limits(&self) -> Option<(f64, f64)> {
        match self {
            Shape::Surface(s) => {
                let (lo, hi) = (s.s[0], s.s[s.s.len() - 1]);
                Some(if s.side.sign() > 0.0 { (lo, hi) } else { (-hi, -lo) })
            }
            _ => None,
        }
    }

    /// A rough approach \[m\] for the load N \[N\]: Hertz with the gap's
    /// curvatures at its lowest point (the larger where they differ).
    fn approach_estimate(&self, n: f64, materials: &MaterialPair) -> f64 {
        let (a_coef, b_coef) = match self {
            Shape::Hertz { a_coef, b_coef, .. } => (*a_coef, *b_coef),
            Shape::Example2 {
                r1,
                r1p_negative_y,
                r1p_positive_y,
                r2p,
            } => (0.5 / r1, 0.5 * (1.0 / r1p_negative_y.min(*r1p_positive_y) + 1.0 / r2p)),
            Shape::Surface(s) => {
                let k0 =
                    s.h0.iter()
                        .enumerate()
                        .min_by(|a, b| a.1.total_cmp(b.1))
                        .map(|(k, _)| k)
                        .unwrap_or(0);
                let a = 0.5 * s.rolling_curvature[k0].max(1e-3);
                // second difference over ±1 mm (or the samples there are)
                let n = s.s.len();
                let ds = if n > 1 {
                    (s.s[n - 1] - s.s[0]) / (n - 1) as f64
                } else {
                    1.0
                };
                let m = ((1e-3 / ds).round() as usize).max(1);
                let b = if k0 >= m && k0 + m < n {
                    (s.h0[k0 + m] + s.h0[k0 - m] - 2.0 * s.h0[k0]) / (2.0 * (m as f64 * ds).powi(2))
                } else {
                    a
                };
                (a, b.max(0.02 * a))
            }
        };
        HertzSolution::solve(&HertzGeometry::new(a_coef, b_coef), n, materials)
            .map(|h| h.approach)
            .unwrap_or(1e-5)
    }
}

/// The solved normal problem of one patch on its final grid.
pub struct NormalPatch {
    pub grid: Grid,
    pub gap: Vec<f64>,
    pub influence: Influence,
    pub normal: NormalSolution,
}

fn grid_on(b: [f64; 4], nx: usize, ny: usize) -> Result<Grid> {
    Grid::new(nx, ny, b[0], b[1], b[2], b[3]).map_err(|e| anyhow!("potential contact area: {e}"))
}

fn solve_on(
    shape: &Shape,
    b: [f64; 4],
    case: &ContactCase,
    target: NormalTarget,
    allow_edge: bool,
) -> Result<std::result::Result<NormalPatch, ExactError>> {
    let grid = grid_on(b, case.nx, case.ny)?;
    let gap = shape.sample(&grid);
    let influence = Influence::new(&grid, &case.body);
    let options = NormalOptions {
        allow_edge_contact: allow_edge,
        ..case.normal_options
    };
    Ok(
        solve_normal(&influence, &gap, target, &options).map(|normal| NormalPatch {
            grid,
            gap,
            influence,
            normal,
        }),
    )
}

/// True if an element on an edge of the grid that matters carries
/// pressure: every edge, except a lateral one that lies at the end of the
/// sampled gap surface (`ends`), where the gap itself ends (the next
/// contact region's plane, or a body no longer a graph over the plane).
/// Contact that reaches an inter-region cut is caught after the normal
/// solve instead (`cut_contact`, refused by [`solve`] unless allowed).
fn touches_edge(p: &NormalPatch, ends: Option<(f64, f64)>) -> bool {
    let g = &p.grid;
    let tol = 1e-9 * (g.dy * g.ny as f64);
    let (y_lo, y_hi) = (g.y_min, g.y_min + g.ny as f64 * g.dy);
    let free_lo = ends.is_some_and(|(lo, _)| (y_lo - lo).abs() <= tol);
    let free_hi = ends.is_some_and(|(_, hi)| (y_hi - hi).abs() <= tol);
    (0..g.ny).any(|j| {
        (0..g.nx).any(|i| {
            let on_x_edge = i == 0 || i + 1 == g.nx;
            let on_y_edge = (j == 0 && !free_lo) || (j + 1 == g.ny && !free_hi);
            (on_x_edge || on_y_edge) && p.normal.pressure[g.index(i, j)] > 0.0
        })
    })
}

/// The box of the elements in contact (their outer edges) \[m\].
fn contact_box(p: &NormalPatch) -> Option<[f64; 4]> {
    let g = &p.grid;
    let mut b = [f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY];
    for j in 0..g.ny {
        for i in 0..g.nx {
            if p.normal.pressure[g.index(i, j)] > 0.0 {
                let (x, y) = (g.x(i), g.y(j));
                b[0] = b[0].min(x - 0.5 * g.dx);
                b[1] = b[1].max(x + 0.5 * g.dx);
                b[2] = b[2].min(y - 0.5 * g.dy);
                b[3] = b[3].max(y + 0.5 * g.dy);
            }
        }
    }
    (b[0] < b[1] && b[2] < b[3]).then_some(b)
}

/// `b` enlarged about its centre: half-sizes × (1 + margin) plus `pad` \[m\] per side.
fn enlarged(b: [f64; 4], margin: f64, pad: (f64, f64)) -> [f64; 4] {
    let (cx, cy) = (0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]));
    let hx = 0.5 * (b[1] - b[0]) * (1.0 + margin) + pad.0;
    let hy = 0.5 * (b[3] - b[2]) * (1.0 + margin) + pad.1;
    [cx - hx, cx + hx, cy - hy, cy + hy]
}

/// The normal problem of one patch with the case's extent rule (module docs).
pub fn solve_normal_patch(shape: &Shape, case: &ContactCase, target: NormalTarget) -> Result<NormalPatch> {
    let edge_hint = "the potential contact area is too small";
    let ends = shape.y_limits();
    let clip = |b: [f64; 4]| match ends {
        Some((lo, hi)) => [b[0], b[1], b[2].max(lo), b[3].min(hi)],
        None => b,
    };
    match case.extent {
        Extent::Given(b) => {
            let b = clip(b);
            if b[2] >= b[3] {
                bail!("the given [contact.grid] y_min … y_max lies outside the sampled gap surface ({ends:?} m)");
            }
            let p = solve_on(shape, b, case, target, true)?.map_err(|e| anyhow!(e))?;
            if touches_edge(&p, ends) {
                bail!(
                    "the contact area touches the grid edge: {edge_hint}; widen [contact.grid] x_min … y_max (or drop them for the automatic extent)"
                );
            }
            Ok(p)
        }
        Extent::Auto { margin } => {
            if let (Shape::Hertz { a, b, .. }, NormalTarget::Load(_)) = (shape, target) {
                let (hx, hy) = (a * (1.0 + margin), b * (1.0 + margin));
                return solve_on(shape, [-hx, hx, -hy, hy], case, target, false)?.map_err(|e| match e {
                    ExactError::ContactAtGridEdge { .. } => {
                        anyhow!("{e}: {edge_hint}; raise [contact.grid] margin (now {margin})")
                    }
                    e => anyhow!(e),
                });
            }
            // 1. a generous trial: the interpenetration box at twice the estimated approach
            let mut delta = match target {
                NormalTarget::Approach(d) => d,
                NormalTarget::Load(n) => 2.0 * shape.approach_estimate(n, &case.materials),
            };
            let mut trial = None;
            for _ in 0..8 {
                let Some(b) = shape.region(delta) else {
                    bail!("no contact: the gap nowhere falls below the approach {delta:e} m");
                };
                let p = solve_on(shape, b, case, target, true)?.map_err(|e| anyhow!(e))?;
                if touches_edge(&p, ends) && matches!(target, NormalTarget::Load(_)) {
                    delta = (2.5 * delta).max(1.2 * p.normal.approach);
                    continue;
                }
                trial = Some(p);
                break;
            }
            let Some(trial) = trial else {
                bail!("could not find a potential contact area that holds the contact (8 enlargements)");
            };
            // 2. refit to the contact found, enlarged by the margin and one trial element
            let Some(found) = contact_box(&trial) else {
                bail!("no element in contact on the trial grid");
            };
            let mut b = clip(enlarged(found, margin, (trial.grid.dx, trial.grid.dy)));
            for _ in 0..4 {
                let p = solve_on(shape, b, case, target, true)?.map_err(|e| anyhow!(e))?;
                if !touches_edge(&p, ends) {
                    return Ok(p);
                }
                b = clip(enlarged(b, 0.3, (0.0, 0.0)));
            }
            bail!("{edge_hint} after 4 enlargements; set [contact.grid] x_min … y_max")
        }
    }
}

/// One patch to solve: its gap and, for the `profiles` gap, the cosine of
/// its plane's inclination (the vertical part of its normal), else 1.
pub struct PatchSpec {
    pub label: String,
    pub shape: Shape,
    pub vertical: f64,
    /// the gap surface's contact angle and reference point, for the outputs
    pub surface: Option<SurfaceInfo>,
}

/// Where a profiles patch sits.
#[derive(Clone, Debug, Serialize)]
pub struct SurfaceInfo {
    /// "left" or "right"
    pub side: String,
    /// wheelset lateral shift \[m\]
    pub shift: f64,
    /// contact angle of the reference point (wheelset frame) \[rad\]
    pub contact_angle: f64,
    /// inclination of the reference plane in the track frame, angle + σ·roll \[rad\]
    pub plane_inclination: f64,
    /// reference point (y, z) in the track frame \[m\]
    pub origin_track: (f64, f64),
    /// lateral positions s of the row's contact points on this plane \[m\]
    pub contact_s: Vec<f64>,
}

/// The patches of a case.
pub fn patches(case: &ContactCase) -> Vec<PatchSpec> {
    match &case.gap {
        GapKind::Hertz { geometry, solution } => vec![PatchSpec {
            label: "Hertz gap A x² + B y²".into(),
            shape: Shape::Hertz {
                a_coef: geometry.a_curv,
                b_coef: geometry.b_curv,
                a: solution.a,
                b: solution.b,
            },
            vertical: 1.0,
            surface: None,
        }],
        GapKind::Example2 {
            r1,
            r1p_negative_y,
            r1p_positive_y,
            r2p,
        } => vec![PatchSpec {
            label: "Moas (1987) Example #2 bodies".into(),
            shape: Shape::Example2 {
                r1: *r1,
                r1p_negative_y: *r1p_negative_y,
                r1p_positive_y: *r1p_positive_y,
                r2p: *r2p,
            },
            vertical: 1.0,
            surface: None,
        }],
        GapKind::Profiles {
            surfaces, shift, side, ..
        } => surfaces
            .iter()
            .enumerate()
            .map(|(k, s)| {
                let incl = s.angle + s.side.sign() * s.roll;
                PatchSpec {
                    label: format!(
                        "{} wheel at shift {:.3} mm, region {} (contact angle {:.2}°)",
                        geometry::side_name(*side),
                        shift * 1e3,
                        k + 1,
                        s.angle.to_degrees()
                    ),
                    shape: Shape::Surface(Box::new(s.clone())),
                    vertical: incl.cos(),
                    surface: Some(SurfaceInfo {
                        side: geometry::side_name(*side).into(),
                        shift: *shift,
                        contact_angle: s.angle,
                        plane_inclination: incl,
                        origin_track: s.origin_track,
                        contact_s: s.contact_s.clone(),
                    }),
                }
            })
            .collect(),
    }
}

/// The normal problems of all patches: one load or approach for one patch;
/// for several (profiles), a common vertical approach dz, each patch's
/// normal approach dz·cos(inclination), and for a load Q the dz at which
/// Σ N_i cos(inclination_i) = Q (Illinois regula falsi on F^(2/3), which
/// is nearly linear in dz). `None` for a patch the approach does not close.
pub fn solve_normals(case: &ContactCase, specs: &[PatchSpec]) -> Result<Vec<Option<NormalPatch>>> {
    let several = specs.len() > 1;
    match (case.load, several) {
        (LoadSpec::Load(q), false) => {
            let s = &specs[0];
            Ok(vec![Some(solve_normal_patch(
                &s.shape,
                case,
                NormalTarget::Load(q / s.vertical),
            )?)])
        }
        (LoadSpec::Approach(dz), _) => specs
            .iter()
            .map(|s| {
                let d = dz * s.vertical;
                if s.shape.region(d).is_none() {
                    return Ok(None);
                }
                match solve_normal_patch(&s.shape, case, NormalTarget::Approach(d)) {
                    Ok(p) => Ok(Some(p)),
                    Err(e)
                        if e.downcast_ref::<ExactError>()
                            .is_some_and(|e| matches!(e, ExactError::NoContact { .. })) =>
                    {
                        Ok(None)
                    }
                    Err(e) => Err(e),
                }
            })
            .collect(),
        (LoadSpec::Load(q), true) => {
            // an upper bound of dz: twice the Hertz-like estimate of the first
            // patch alone carrying Q, doubled until the patches carry Q
            let mut dz_hi =
                2.0 * specs[0].shape.approach_estimate(q / specs[0].vertical, &case.materials) / specs[0].vertical;
            let mut grids: Vec<Option<NormalPatch>> = Vec::new();
            for _ in 0..12 {
                // grids that hold the contact of every dz ≤ dz_hi
                grids.clear();
                let mut carried = 0.0;
                for s in specs {
                    let d = dz_hi * s.vertical;
                    let p = if s.shape.region(d).is_none() {
                        None
                    } else {
                        match solve_normal_patch(&s.shape, case, NormalTarget::Approach(d)) {
                            Ok(p) => Some(p),
                            Err(e)
                                if e.downcast_ref::<ExactError>()
                                    .is_some_and(|e| matches!(e, ExactError::NoContact { .. })) =>
                            {
                                None
                            }
                            Err(e) => return Err(e),
                        }
                    };
                    carried += p.as_ref().map_or(0.0, |p| p.normal.load * s.vertical);
                    grids.push(p);
                }
                if carried >= q {
                    break;
                }
                dz_hi *= 2.0;
            }
            if grids.iter().all(Option::is_none) {
                bail!("no contact region closes under the wheel load {q} N");
            }
            let vertical: Vec<f64> = specs.iter().map(|s| s.vertical).collect();
            let total = |grids: &mut [Option<NormalPatch>], dz: f64| -> Result<f64> {
                let mut f = 0.0;
                for (p, c) in grids.iter_mut().zip(&vertical) {
                    let Some(p) = p else { continue };
                    // the grids hold the contact of every dz ≤ dz_hi; a lateral
                    // edge may be the end of the gap surface itself
                    let options = NormalOptions {
                        allow_edge_contact: true,
                        ..case.normal_options
                    };
                    match solve_normal(&p.influence, &p.gap, NormalTarget::Approach(dz * c), &options) {
                        Ok(n) => {
                            f += n.load * c;
                            p.normal = n;
                        }
                        Err(ExactError::NoContact { .. }) => {
                            p.normal.pressure.iter_mut().for_each(|v| *v = 0.0);
                            p.normal.load = 0.0;
                            p.normal.area = 0.0;
                            p.normal.p_max = 0.0;
                            p.normal.n_contact = 0;
                            p.normal.approach = dz * c;
                        }
                        Err(e) => return Err(anyhow!(e)),
                    }
                }
                Ok(f)
            };
            let g = |f: f64| f.cbrt().powi(2) - q.cbrt().powi(2);
            let mut lo = (0.0, g(0.0));
            let mut hi = (dz_hi, g(total(&mut grids, dz_hi)?));
            let mut side = 0i8;
            for _ in 0..60 {
                let dz = (lo.0 * hi.1 - hi.0 * lo.1) / (hi.1 - lo.1);
                let f = total(&mut grids, dz)?;
                if (f - q).abs() <= 1e-7 * q {
                    return Ok(grids);
                }
                let gv = g(f);
                if gv > 0.0 {
                    hi = (dz, gv);
                    if side == 1 {
                        lo.1 *= 0.5;
                    }
                    side = 1;
                } else {
                    lo = (dz, gv);
                    if side == -1 {
                        hi.1 *= 0.5;
                    }
                    side = -1;
                }
            }
            bail!("the vertical approach carrying the wheel load {q} N was not found in 60 iterations")
        }
    }
}

/// The tangential problem of one patch on its normal solution.
pub fn solve_tangential(
    case: &ContactCase,
    p: &NormalPatch,
    allow_force_target: bool,
) -> Result<Option<(TangentialSolution, Option<RigidShift>)>> {
    let opts = &case.tangential_options;
    match case.problem {
        Problem::Normal => Ok(None),
        Problem::Rolling { friction, creepage } => Ok(Some((
            solve_rolling(&p.influence, &p.normal.pressure, friction, creepage, opts)
                .context("steady rolling (tangential problem)")?,
            None,
        ))),
        Problem::Shift { friction, target } => {
            let shift = |s: RigidShift| {
                solve_shift(&p.influence, &p.normal.pressure, friction, s, opts)
                    .context("transient shift (tangential problem)")
            };
            let (along_x, f_target) = match target {
                ShiftTarget::Rigid(s) => return Ok(Some((shift(s)?, Some(s)))),
                ShiftTarget::ForceX(f) => (true, f),
                ShiftTarget::ForceY(f) => (false, f),
            };
            if !allow_force_target {
                bail!("a force target of the shift needs one contact patch; give shift_x / shift_y / rotation instead");
            }
            let mu_n = friction * p.normal.load;
            if f_target.abs() >= mu_n {
                bail!(
                    "|F| = {} N is not below μN = {mu_n} N: the bodies would slide",
                    f_target.abs()
                );
            }
            // Cattaneo–Mindlin: q = 1 − (1 − |F|/μN)^(2/3) is proportional to
            // the shift on a circle (Johnson 1985 eq 7.44), nearly so on any
            // patch; regula falsi on it. The force opposes the shift.
            let q_of = |f: f64| 1.0 - (1.0 - (f.abs() / mu_n).min(1.0)).powf(2.0 / 3.0);
            let q_target = q_of(f_target);
            let direction = -f_target.signum();
            let rigid = |s: f64| {
                if along_x {
                    RigidShift {
                        sx: direction * s,
                        ..RigidShift::default()
                    }
                } else {
                    RigidShift {
                        sy: direction * s,
                        ..RigidShift::default()
                    }
                }
            };
            let force = |t: &TangentialSolution| if along_x { t.fx } else { t.fy };
            // full slip near s = μ δ (2 − ν)/(2 (1 − ν)) on a circle: start at μ δ / 2
            let mut hi_s = 0.5 * friction * p.normal.approach.abs().max(1e-9);
            let mut sol = shift(rigid(hi_s))?;
            let mut hi_q = q_of(force(&sol));
            let mut grow = 0;
            while hi_q < q_target {
                hi_s *= 2.0;
                sol = shift(rigid(hi_s))?;
                hi_q = q_of(force(&sol));
                grow += 1;
                if grow > 40 {
                    bail!("no shift reaches the force {f_target} N");
                }
            }
            let (mut lo_s, mut lo_q) = (0.0, 0.0);
            let mut side = 0i8;
            for _ in 0..80 {
                let s = lo_s + (q_target - lo_q) * (hi_s - lo_s) / (hi_q - lo_q);
                sol = shift(rigid(s))?;
                let f = force(&sol);
                if (f - f_target).abs() <= 1e-6 * mu_n {
                    return Ok(Some((sol, Some(rigid(s)))));
                }
                let q = q_of(f);
                if q > q_target {
                    (hi_s, hi_q) = (s, q);
                    if side == 1 {
                        lo_q = q_target - 0.5 * (q_target - lo_q);
                    }
                    side = 1;
                } else {
                    (lo_s, lo_q) = (s, q);
                    if side == -1 {
                        hi_q = q_target + 0.5 * (hi_q - q_target);
                    }
                    side = -1;
                }
            }
            bail!("the shift giving the force {f_target} N was not found in 80 iterations")
        }
    }
}

/// One patch solved.
pub struct PatchResult {
    pub spec: PatchSpec,
    /// `None` where the approach does not close this patch
    pub normal: Option<NormalPatch>,
    pub tangential: Option<TangentialSolution>,
    /// the rigid shift used (transient shift)
    pub shift: Option<RigidShift>,
    /// the contact reaches an inter-region cut of the `profiles` gap
    /// (accepted with `[contact.profiles] allow_joined_regions = true`)
    pub cut: Option<CutContact>,
}

/// Contact that reaches the cut between two contact regions of the
/// `profiles` gap: there the two regions join into one contact that one
/// planar half-space per region cannot represent.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CutContact {
    /// contact angle of this patch's region \[rad\]
    pub angle: f64,
    /// contact angle of the region beyond the cut \[rad\]
    pub other_angle: f64,
    /// undeformed gap h0 at the cut (x = 0, normal to this patch's plane) \[m\]
    pub gap_at_cut: f64,
    /// this patch's normal approach \[m\]
    pub approach: f64,
    /// elements in contact in the grid row at the cut
    pub elements_at_cut: usize,
}

/// The first cut end of a `profiles` patch that its contact reaches: an
/// element in contact in the grid row at the cut, or an undeformed gap at
/// the cut below the approach (so that the bodies interpenetrate there
/// before deformation and the contact continues beyond the cut).
fn cut_contact(case: &ContactCase, k: usize, spec: &PatchSpec, p: &NormalPatch) -> Option<CutContact> {
    let GapKind::Profiles { surfaces, cuts, .. } = &case.gap else {
        return None;
    };
    let Shape::Surface(s) = &spec.shape else {
        return None;
    };
    let g = &p.grid;
    let tol = 1e-9 * (g.dy * g.ny as f64);
    let (y_lo, y_hi) = (g.y_min, g.y_min + g.ny as f64 * g.dy);
    let n = s.s.len();
    for (end, other) in cuts.get(k)?.iter().enumerate() {
        let Some(other) = other else { continue };
        let idx = if end == 0 { 0 } else { n - 1 };
        let y_cut = s.patch_y(s.s[idx]);
        let row = if (y_cut - y_lo).abs() <= tol {
            Some(0)
        } else if (y_cut - y_hi).abs() <= tol {
            Some(g.ny - 1)
        } else {
            None
        };
        let elements_at_cut = row.map_or(0, |j| {
            (0..g.nx).filter(|&i| p.normal.pressure[g.index(i, j)] > 0.0).count()
        });
        let gap_at_cut = s.h0[idx];
        if elements_at_cut > 0 || (p.normal.n_contact > 0 && gap_at_cut < p.normal.approach) {
            return Some(CutContact {
                angle: s.angle,
                other_angle: surfaces[*other].angle,
                gap_at_cut,
                approach: p.normal.approach,
                elements_at_cut,
            });
        }
    }
    None
}

/// Solves a validated case: every patch, normal then tangential.
pub fn solve(case: &ContactCase) -> Result<Vec<PatchResult>> {
    let specs = patches(case);
    let normals = solve_normals(case, &specs)?;
    let single = specs.len() == 1;
    let allow_joined = matches!(case.gap, GapKind::Profiles { allow_joined: true, .. });
    let mut cut = Vec::with_capacity(specs.len());
    for (k, (spec, normal)) in specs.iter().zip(&normals).enumerate() {
        let c = normal.as_ref().and_then(|p| cut_contact(case, k, spec, p));
        if let (Some(c), false) = (c, allow_joined) {
            bail!(
                "[contact.profiles] shift: the contact of {} reaches the cut toward the region at contact angle {:.2}° (this region {:.2}°): the undeformed gap at the cut is {:.4e} m against the approach {:.4e} m ({} elements in contact in the grid row at the cut), so the two regions join into one contact that a planar half-space per region cannot represent; choose another shift, or set [contact.profiles] allow_joined_regions = true to accept it with a warning",
                spec.label,
                c.other_angle.to_degrees(),
                c.angle.to_degrees(),
                c.gap_at_cut,
                c.approach,
                c.elements_at_cut
            );
        }
        cut.push(c);
    }
    let mut out = Vec::new();
    for ((spec, normal), cut) in specs.into_iter().zip(normals).zip(cut) {
        let (tangential, shift) = match &normal {
            Some(p) if p.normal.n_contact > 0 => match solve_tangential(case, p, single)? {
                Some((t, s)) => (Some(t), s),
                None => (None, None),
            },
            _ => (None, None),
        };
        out.push(PatchResult {
            spec,
            normal,
            tangential,
            shift,
            cut,
        });
    }
    Ok(out)
}
