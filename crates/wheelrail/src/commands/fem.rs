//! `wheelrail fem CASE.toml`: the static contact of a finite-element wheel
//! and rail (the thesis' chapter 4, Moas 1987 §4.2.1, §4.4, §4.5) solved by
//! the exact contact solver on the bodies' condensed compliance, beside the
//! half-space solution of the same gap on the same grid.
//!
//! The case is a `[contact]` case (`problem = "normal"`; the gap, the load,
//! the grid and the materials as for `wheelrail contact`) with a `[fem]`
//! section for the meshes (docs/case-files.md, `[fem]`; docs/fem.md). The
//! half-space problem is solved first: it fixes the grid (the potential
//! contact area), and its semi-axes size the FE blocks. The wheel and the
//! rail are then meshed on that grid (`wheelrail_fem::mesh`), factorised
//! under the thesis' supports, condensed, and the normal problem solved
//! again with the FE compliance for the same load. Outputs: `wheel.vtu`,
//! `rail.vtu` (ParaView: displacement, stresses, von Mises, principal
//! stresses, contact pressure), `surface.csv` (per cell: gap, FE and
//! half-space pressure), `pressure_axes.svg` (the thesis' Figure 19/21
//! analogue: pressure along both axes, FE, half-space and Hertz) and
//! `pressure_fe.svg` (the FE pressure map).

use crate::case::CaseFile;
use crate::commands::contact::{self, one_of, ContactCase, GapKind, PatchResult, Problem};
use crate::commands::fem_rolling::{self, RollingRun, RollingSpec};
use crate::commands::geometry;
use crate::output::{csv_string, say, Outputs};
use crate::plot::{stacked_svg, Panel, Series};
use crate::CommonArgs;
use anyhow::{anyhow, bail, Context, Result};
use serde::Serialize;
use std::path::Path;
use std::time::Instant;
use wheelrail_contact::exact::{solve_normal, Compliance, Grid, NormalSolution, NormalTarget};
use wheelrail_core::fmt::Sig;
use wheelrail_core::{Dimension, RawQuantity};
use wheelrail_fem::mesh::{CrossedBodies, Crown, ElementKind, MeshOptions, ProfileContact, SemiAxes, Size};
use wheelrail_fem::model::{Condensation, FeContact, Phase};
use wheelrail_fem::statics::BodyResult;
use wheelrail_fem::stress::{principal_stresses, von_mises};
use wheelrail_fem::vtk::{write_vtu, Field};
use wheelrail_fem::{Isotropic, Ordering, SolverOptions};
use wheelrail_geometry::ContactSolver;

/// A validated `fem` case.
pub struct FemCase {
    /// the contact case (gap, load, grid, materials)
    pub contact: ContactCase,
    /// the `[fem]` options in SI
    pub mesh: MeshOptions,
    /// how the bodies are condensed
    pub condensation: Condensation,
    /// the solver's ordering
    pub ordering: Ordering,
    /// the rolling runs (`problem = "rolling"`)
    pub rolling: Option<RollingSpec>,
}

/// Reads and validates a `fem` case.
pub fn load_case(file: &CaseFile) -> Result<FemCase> {
    let contact = contact::load_case(file)?;
    if matches!(contact.problem, Problem::Shift { .. }) {
        bail!(
            "{}: `wheelrail fem` solves the static (\"normal\") and the \"rolling\" problem, not \"shift\"",
            file.at("contact", "problem")
        );
    }
    let raw = file.raw.fem.as_ref();
    let rolling = fem_rolling::load_spec(file, &contact.problem, raw.and_then(|r| r.rolling.as_ref()))?;
    let d = MeshOptions::default();
    let mut mesh = MeshOptions {
        half_length: Size::TimesSemiAxis(3.5),
        ..d
    };
    if let Some(r) = raw {
        let size = |key_len: &str,
                    len: &Option<RawQuantity>,
                    key_mult: &str,
                    mult: Option<f64>,
                    default: Size|
         -> Result<Size> {
            match (len, mult) {
                (Some(_), Some(_)) => bail!(
                    "{}: give {key_len} or {key_mult}, not both",
                    file.at("fem", &format!("{key_len} / {key_mult}"))
                ),
                (Some(q), None) => Ok(Size::Metres(file.positive("fem", key_len, q, Dimension::Length)?)),
                (None, Some(m)) => {
                    if !(m.is_finite() && m > 0.0) {
                        bail!(
                            "{}: a positive multiple is expected, got {}",
                            file.at("fem", key_mult),
                            Sig(m)
                        );
                    }
                    Ok(Size::TimesSemiAxis(m))
                }
                (None, None) => Ok(default),
            }
        };
        mesh.half_length = size(
            "half_length",
            &r.half_length,
            "half_length_in_a",
            r.half_length_in_a,
            mesh.half_length,
        )?;
        mesh.half_width = size(
            "half_width",
            &r.half_width,
            "half_width_in_b",
            r.half_width_in_b,
            mesh.half_width,
        )?;
        mesh.depth = size(
            "depth",
            &r.depth,
            "depth_in_semi_axes",
            r.depth_in_semi_axes,
            mesh.depth,
        )?;
        if let Some(g) = r.growth {
            mesh.growth = g;
        }
        if let Some(f) = r.faces_per_cell {
            mesh.faces_per_cell = f;
        }
        if let Some(e) = &r.element {
            mesh.kind = one_of(
                file,
                ("fem", "element"),
                e,
                &[("hex20", ElementKind::Hex20), ("hex8", ElementKind::Hex8)],
            )?;
        }
    }
    let condensation = match raw.and_then(|r| r.condensation.as_deref()) {
        Some(v) => one_of(
            file,
            ("fem", "condensation"),
            v,
            &[
                ("translated", Condensation::Translated),
                ("direct", Condensation::Direct),
            ],
        )?,
        None => Condensation::Translated,
    };
    let ordering = match raw.and_then(|r| r.ordering.as_deref()) {
        Some(v) => one_of(
            file,
            ("fem", "ordering"),
            v,
            &[
                ("nested_dissection", Ordering::NestedDissection),
                ("amd", Ordering::Amd),
            ],
        )?,
        None => Ordering::default(),
    };
    Ok(FemCase {
        contact,
        mesh,
        condensation,
        ordering,
        rolling,
    })
}

/// One solved FE case.
pub struct FemRun {
    /// the half-space solution (grid, gap, pressure) of the patch meshed
    pub halfspace: PatchResult,
    /// patches of the case (only the first is meshed)
    pub n_patches: usize,
    /// the FE contact model
    pub fe: FeContact,
    /// the FE normal solution
    pub normal: NormalSolution,
    /// the rolling runs (empty for the static problem)
    pub rolling: Vec<RollingRun>,
    /// the wheel's and the rail's recovered fields (under the first
    /// rolling run's steady tractions, or the static pressure)
    pub wheel: BodyResult,
    pub rail: BodyResult,
    /// contact solve and recovery times \[s\]
    pub contact_seconds: f64,
    pub recovery_seconds: f64,
}

fn materials(case: &ContactCase) -> (Isotropic, Isotropic) {
    (
        Isotropic::from(case.materials.body1),
        Isotropic::from(case.materials.body2),
    )
}

/// The crossed bodies of a `hertz` gap from the `[hertz]` radii.
fn hertz_bodies(file: &CaseFile) -> Result<CrossedBodies> {
    let h = file.raw.hertz.as_ref().context("the hertz gap needs [hertz]")?;
    let (Some(b1), Some(b2)) = (&h.body1, &h.body2) else {
        bail!(
            "{}: the FE bodies are meshed from radii: give body1 and body2 (radius_rolling, radius_lateral), not curvature_a/curvature_b",
            file.at("hertz", "body1 / body2")
        );
    };
    let r = |key: &str, raw| file.quantity("hertz", key, raw, Dimension::Length);
    let r1 = r("body1.radius_rolling", &b1.radius_rolling)?;
    let r1p = r("body1.radius_lateral", &b1.radius_lateral)?;
    let r2 = r("body2.radius_rolling", &b2.radius_rolling)?;
    let r2p = r("body2.radius_lateral", &b2.radius_lateral)?;
    if !r1.is_finite() {
        bail!(
            "{}: the FE wheel is a body of revolution: a finite rolling radius is expected, got {}",
            file.at("hertz", "body1.radius_rolling"),
            Sig(r1)
        );
    }
    if r2.is_finite() {
        bail!(
            "{}: the FE rail is an extrusion, straight along x: radius_rolling = \"inf\" is expected, got {} m",
            file.at("hertz", "body2.radius_rolling"),
            Sig(r2)
        );
    }
    let crown = |v: f64| if v.is_finite() { Crown::circle(v) } else { Crown::FLAT };
    Ok(CrossedBodies {
        rolling_radius: r1,
        wheel_crown: crown(r1p),
        rail_crown: crown(r2p),
    })
}

/// Solves the half-space problem, then the FE one on its grid.
/// `progress(text, done, total)` reports the phases.
pub fn solve(file: &CaseFile, case: &FemCase, progress: &mut dyn FnMut(&str, usize, usize)) -> Result<FemRun> {
    progress("half-space solution", 0, 1);
    let mut results = contact::solve(&case.contact).with_context(|| file.path.display().to_string())?;
    let n_patches = results.len();
    let k = results
        .iter()
        .position(|r| r.normal.is_some())
        .ok_or_else(|| anyhow!("{}: no patch is in contact", file.path.display()))?;
    let halfspace = results.swap_remove(k);
    let np = halfspace.normal.as_ref().expect("found above");
    let totals = contact::totals(&case.contact, &halfspace);
    let semi = SemiAxes {
        a: totals.a_moment,
        b: totals.b_moment,
    };
    let grid: Grid = np.grid;
    let options = case.mesh;
    let mats = materials(&case.contact);
    let solver = SolverOptions {
        ordering: case.ordering,
    };
    let mut report = |phase: Phase, done: usize, total: usize| {
        let name = match phase {
            Phase::Mesh => "meshing",
            Phase::FactorWheel => "assembling and factorising the wheel",
            Phase::FactorRail => "assembling and factorising the rail",
            Phase::CondenseWheel => "condensing the wheel",
            Phase::CondenseRail => "condensing the rail",
        };
        progress(name, done, total);
    };
    let keyed = |e: wheelrail_fem::model::FeModelError| anyhow!("{}: [fem]: {e}", file.path.display());
    let fe = match &case.contact.gap {
        GapKind::Hertz { .. } => {
            let bodies = hertz_bodies(file)?;
            let mesher = |g: &Grid| bodies.mesh(g, semi, &options);
            FeContact::build(&grid, &mesher, mats, solver, case.condensation, &mut report).map_err(keyed)?
        }
        GapKind::Example2 {
            r1,
            r1p_negative_y,
            r1p_positive_y,
            r2p,
        } => {
            let bodies = CrossedBodies {
                rolling_radius: *r1,
                wheel_crown: Crown {
                    radius_negative_y: *r1p_negative_y,
                    radius_positive_y: *r1p_positive_y,
                },
                rail_crown: Crown::circle(*r2p),
            };
            let mesher = |g: &Grid| bodies.mesh(g, semi, &options);
            FeContact::build(&grid, &mesher, mats, solver, case.condensation, &mut report).map_err(keyed)?
        }
        GapKind::Profiles {
            surfaces, shift, side, ..
        } => {
            // the placement of the profiles (the gap surfaces of the contact case carry only the gap)
            let g = geometry::load_case(file)?;
            let contact_solver =
                ContactSolver::new(&g.wheelset, &g.track, g.search.clone()).context("setting up the contact search")?;
            let row = contact_solver
                .solve(*shift)
                .with_context(|| file.at("contact.profiles", "shift"))?;
            // the patches of the contact case are its surfaces, in order
            let surface = &surfaces[k];
            let pc = ProfileContact {
                wheelset: &g.wheelset,
                track: &g.track,
                solver: &contact_solver,
                row: &row,
                side: *side,
                surface,
            };
            let mesher = |gr: &Grid| pc.mesh(gr, semi, &options);
            FeContact::build(&grid, &mesher, mats, solver, case.condensation, &mut report).map_err(keyed)?
        }
    };
    progress("contact problem on the FE compliance", 0, 1);
    let t = Instant::now();
    let normal_options = wheelrail_contact::exact::NormalOptions {
        allow_edge_contact: true,
        ..case.contact.normal_options
    };
    let normal = solve_normal(
        &fe.compliance,
        &np.gap,
        NormalTarget::Load(np.normal.load),
        &normal_options,
    )
    .map_err(|e| anyhow!("{}: the normal problem on the FE compliance: {e}", file.path.display()))?;
    let contact_seconds = t.elapsed().as_secs_f64();
    let rolling = match &case.rolling {
        Some(spec) => fem_rolling::run_all(file, &case.contact, &fe, np, spec, progress)?,
        None => Vec::new(),
    };
    progress("recovering displacements and stresses", 0, 1);
    let t = Instant::now();
    let tractions: Vec<[f64; 3]> = match rolling.first() {
        Some(r) => {
            let s = &r.steady;
            let t = &s.tangential;
            (0..s.normal.pressure.len())
                .map(|k| [s.normal.pressure[k], t.tx[k], t.ty[k]])
                .collect()
        }
        None => normal.pressure.iter().map(|&p| [p, 0.0, 0.0]).collect(),
    };
    let (wheel, rail) = fe
        .recover(&tractions)
        .map_err(|e| anyhow!("{}: recovering the FE fields: {e}", file.path.display()))?;
    let recovery_seconds = t.elapsed().as_secs_f64();
    Ok(FemRun {
        halfspace,
        n_patches,
        fe,
        normal,
        rolling,
        wheel,
        rail,
        contact_seconds,
        recovery_seconds,
    })
}

/// Time per phase \[s\].
#[derive(Debug, Serialize)]
pub struct PhaseTimes {
    pub mesh: f64,
    pub assembly: f64,
    pub ordering: f64,
    pub factorisation: f64,
    pub condensation: f64,
    pub contact: f64,
    pub recovery: f64,
}

/// The reference solutions beside the FE one.
#[derive(Debug, Serialize)]
pub struct Reference {
    /// p_max \[Pa\]
    pub p_max: f64,
    /// contact area \[m²\]
    pub contact_area: f64,
    /// load-weighted semi-axes √(5⟨x²⟩), √(5⟨y²⟩) \[m\]
    pub a: f64,
    pub b: f64,
    /// approach \[m\]
    pub approach: f64,
}

/// What `--json` prints (SI).
#[derive(Debug, Serialize)]
pub struct FemOut {
    pub title: Option<String>,
    pub n_dof: usize,
    pub n_elements: usize,
    pub element: String,
    pub grid: [usize; 2],
    /// the FE solution
    pub p_max: f64,
    pub contact_area: f64,
    pub a: f64,
    pub b: f64,
    /// the rigid approach of the supports \[m\]
    pub approach: f64,
    /// Σ p ΔA \[N\]
    #[serde(rename = "fn")]
    pub fn_: f64,
    /// Σ reactions at WTOP (z) \[N\]: −fn in equilibrium (thesis eq. 4.1)
    pub reaction_sum: f64,
    /// Σ reactions at RBOT (z) \[N\]: +fn
    pub reaction_sum_rail: f64,
    /// the largest relative difference of the diagonal compliance blocks
    /// (nn, xx, yy) from the half-space's on the same grid
    pub compliance_vs_halfspace: f64,
    /// max|G − Gᵀ|/max|diag G| before symmetrisation
    pub compliance_asymmetry: f64,
    /// max|A_nt|/max|A_nn|
    pub coupling_ratio: f64,
    pub condensation: String,
    /// the largest von Mises stress in the wheel and in the rail \[Pa\]
    pub von_mises_max_wheel: f64,
    pub von_mises_max_rail: f64,
    /// the half-space exact solution of the same gap on the same grid
    pub halfspace: Reference,
    /// exact Hertz (hertz gap only)
    pub hertz: Option<Reference>,
    pub time_s: PhaseTimes,
}

fn moments(grid: &Grid, p: &[f64]) -> (f64, f64) {
    let (mut s, mut sx, mut sy) = (0.0, 0.0, 0.0);
    for j in 0..grid.ny {
        for i in 0..grid.nx {
            let v = p[grid.index(i, j)];
            s += v;
            sx += v * grid.x(i).powi(2);
            sy += v * grid.y(j).powi(2);
        }
    }
    ((5.0 * sx / s).sqrt(), (5.0 * sy / s).sqrt())
}

/// The numbers of a run.
pub fn summary(case: &FemCase, run: &FemRun) -> FemOut {
    let np = run.halfspace.normal.as_ref().expect("the meshed patch is in contact");
    let grid = np.grid;
    let (a, b) = moments(&grid, &run.normal.pressure);
    let (ha, hb) = moments(&grid, &np.normal.pressure);
    let mut worst: f64 = 0.0;
    for k in 0..grid.len() {
        let f = run.fe.compliance.block(k, k);
        let h = np.influence.block(k, k);
        for c in 0..3 {
            worst = worst.max((f[c][c] - h[c][c]).abs() / h[c][c].abs());
        }
    }
    let hertz = match &case.contact.gap {
        GapKind::Hertz { solution, .. } => Some(Reference {
            p_max: solution.p0,
            contact_area: std::f64::consts::PI * solution.a * solution.b,
            a: solution.a,
            b: solution.b,
            approach: solution.approach,
        }),
        _ => None,
    };
    let vm = |r: &BodyResult| r.stress.iter().map(von_mises).fold(0.0, f64::max);
    let t = &run.fe.timings;
    FemOut {
        title: case.contact.title.clone(),
        n_dof: run.fe.n_dof(),
        n_elements: run.fe.n_elements(),
        element: match run.fe.wheel.body.mesh.kind {
            ElementKind::Hex20 => "hex20".into(),
            ElementKind::Hex8 => "hex8".into(),
        },
        grid: [grid.nx, grid.ny],
        p_max: run.normal.p_max,
        contact_area: run.normal.area,
        a,
        b,
        approach: run.normal.approach,
        fn_: run.normal.load,
        reaction_sum: run.wheel.reaction_load_set[2],
        reaction_sum_rail: run.rail.reaction_load_set[2],
        compliance_vs_halfspace: worst,
        compliance_asymmetry: run.fe.asymmetry,
        coupling_ratio: run.fe.coupling_ratio,
        condensation: match run.fe.condensation {
            Condensation::Translated => "translated".into(),
            Condensation::Direct => "direct".into(),
        },
        von_mises_max_wheel: vm(&run.wheel),
        von_mises_max_rail: vm(&run.rail),
        halfspace: Reference {
            p_max: np.normal.p_max,
            contact_area: np.normal.area,
            a: ha,
            b: hb,
            approach: np.normal.approach,
        },
        hertz,
        time_s: PhaseTimes {
            mesh: t.mesh,
            assembly: t.assembly,
            ordering: t.ordering,
            factorisation: t.factorisation,
            condensation: t.condensation,
            contact: run.contact_seconds,
            recovery: run.recovery_seconds,
        },
    }
}

/// The `.vtu` file of one body: displacement, stress, von Mises, principal
/// stresses and the contact pressure at the contact-surface nodes.
fn body_vtu(run: &FemRun, wheel: bool) -> Result<Vec<u8>> {
    let (model, result) = if wheel {
        (&run.fe.wheel, &run.wheel)
    } else {
        (&run.fe.rail, &run.rail)
    };
    let mesh = &model.body.mesh;
    let stress: Vec<f64> = result.stress.iter().flat_map(|s| s.iter().copied()).collect();
    let mises: Vec<f64> = result.stress.iter().map(von_mises).collect();
    let principal: Vec<[f64; 3]> = result.stress.iter().map(principal_stresses).collect();
    let displacement: Vec<[f64; 3]> = result
        .displacement
        .chunks_exact(3)
        .map(|c| [c[0], c[1], c[2]])
        .collect();
    // the contact pressure at the surface nodes: the mean of the cells around each node
    let mut p_sum = vec![0.0; mesh.nodes.len()];
    let mut p_count = vec![0usize; mesh.nodes.len()];
    let grid = run.fe.grid;
    let on = model.body.surface.grid;
    for j in 0..grid.ny {
        for i in 0..grid.nx {
            let p = run.normal.pressure[grid.index(i, j)];
            for face in model.body.surface.cell_faces(on.index(i + run.fe.column_offset, j)) {
                for &n in &face.nodes {
                    p_sum[n] += p;
                    p_count[n] += 1;
                }
            }
        }
    }
    let pressure: Vec<f64> = p_sum
        .iter()
        .zip(&p_count)
        .map(|(s, &c)| if c > 0 { s / c as f64 } else { 0.0 })
        .collect();
    let mut out = Vec::new();
    write_vtu(
        &mut out,
        mesh,
        &[
            Field::vector("displacement", &displacement),
            Field {
                name: "stress",
                components: 6,
                values: &stress,
            },
            Field::scalar("von_mises", &mises),
            Field::vector("principal_stress", &principal),
            Field::scalar("contact_pressure", &pressure),
        ],
        &[],
    )
    .map_err(|e| anyhow!("writing the {} mesh: {e}", if wheel { "wheel" } else { "rail" }))?;
    Ok(out)
}

/// The row j (or column i) of the grid nearest to y = 0 (x = 0).
fn nearest(n: usize, centre: impl Fn(usize) -> f64) -> usize {
    (0..n)
        .min_by(|&a, &b| centre(a).abs().total_cmp(&centre(b).abs()))
        .expect("a grid has cells")
}

/// The Figure 19/21 analogue: pressure along x (through the row nearest
/// y = 0) and along y (the column nearest x = 0), FE beside the half-space
/// and (for a Hertz gap) the Hertz ellipse.
pub fn axes_svg(case: &FemCase, run: &FemRun, title: &str) -> Result<String> {
    let np = run.halfspace.normal.as_ref().expect("meshed patch in contact");
    let g = np.grid;
    let j0 = nearest(g.ny, |j| g.y(j));
    let i0 = nearest(g.nx, |i| g.x(i));
    let mpa = 1e-6;
    let along_x = |p: &[f64]| {
        (0..g.nx)
            .map(|i| (g.x(i) * 1e3, p[g.index(i, j0)] * mpa))
            .collect::<Vec<_>>()
    };
    let along_y = |p: &[f64]| {
        (0..g.ny)
            .map(|j| (g.y(j) * 1e3, p[g.index(i0, j)] * mpa))
            .collect::<Vec<_>>()
    };
    let hertz_curve = |along_x_axis: bool| -> Option<Vec<(f64, f64)>> {
        let GapKind::Hertz { solution: h, .. } = &case.contact.gap else {
            return None;
        };
        let (semi, other, c) = if along_x_axis {
            (h.a, h.b, g.y(j0))
        } else {
            (h.b, h.a, g.x(i0))
        };
        let lo = if along_x_axis { g.x_min } else { g.y_min };
        let hi = lo
            + if along_x_axis {
                g.nx as f64 * g.dx
            } else {
                g.ny as f64 * g.dy
            };
        let n = 401;
        Some(
            (0..n)
                .map(|k| {
                    let s = lo + (hi - lo) * k as f64 / (n - 1) as f64;
                    let r = 1.0 - (s / semi).powi(2) - (c / other).powi(2);
                    (s * 1e3, h.p0 * r.max(0.0).sqrt() * mpa)
                })
                .collect(),
        )
    };
    let panel = |x_axis: bool| {
        let (name, fixed) = if x_axis {
            ("x", format!("y = {:.3} mm", g.y(j0) * 1e3))
        } else {
            ("y", format!("x = {:.3} mm", g.x(i0) * 1e3))
        };
        let mut series = Vec::new();
        if let Some(h) = hertz_curve(x_axis) {
            series.push(Series::line("exact Hertz", h));
        }
        let (fe, hs) = if x_axis {
            (along_x(&run.normal.pressure), along_x(&np.normal.pressure))
        } else {
            (along_y(&run.normal.pressure), along_y(&np.normal.pressure))
        };
        series.push(Series::line(&format!("half-space, {}×{}", g.nx, g.ny), hs));
        series.push(Series::points("finite elements", fe));
        Panel {
            title: format!("pressure along {name} (cells at {fixed})"),
            x_label: format!("{name} [mm]"),
            y_label: "p [MPa]".into(),
            series,
        }
    };
    stacked_svg(title, &[panel(true), panel(false)], 900, 330)
}

/// The files of a run.
pub fn outputs(case: &FemCase, run: &FemRun) -> Result<Outputs> {
    let np = run.halfspace.normal.as_ref().expect("meshed patch in contact");
    let g = np.grid;
    let mut files = Outputs::default();
    files.add("wheel.vtu", body_vtu(run, true)?);
    files.add("rail.vtu", body_vtu(run, false)?);
    let mut rows = Vec::with_capacity(g.len());
    for j in 0..g.ny {
        for i in 0..g.nx {
            let k = g.index(i, j);
            rows.push(vec![
                g.x(i),
                g.y(j),
                np.gap[k],
                run.normal.pressure[k],
                np.normal.pressure[k],
            ]);
        }
    }
    files.add(
        "surface.csv",
        csv_string(&["x_m", "y_m", "gap_m", "p_fe_pa", "p_halfspace_pa"], &rows)?,
    );
    let title = format!(
        "Contact pressure: finite elements ({} DOF) beside the half-space on the same {}×{} grid",
        run.fe.n_dof(),
        g.nx,
        g.ny
    );
    files.add("pressure_axes.svg", axes_svg(case, run, &title)?);
    let mut fe_patch = np.clone();
    fe_patch.normal = run.normal.clone();
    files.add(
        "pressure_fe.svg",
        contact::pressure_svg(
            &fe_patch,
            None,
            "Contact pressure on the finite-element compliance",
            None,
        )?,
    );
    Ok(files)
}

/// `wheelrail fem CASE.toml`.
pub fn run(path: &Path, common: &CommonArgs) -> Result<()> {
    let file = CaseFile::load(path)?;
    let case = load_case(&file)?;
    let bar = indicatif::ProgressBar::new(1).with_style(
        indicatif::ProgressStyle::with_template("{spinner} {msg} [{bar:30}] {pos}/{len}")
            .expect("a valid template")
            .progress_chars("=> "),
    );
    bar.enable_steady_tick(std::time::Duration::from_millis(150));
    let run = solve(&file, &case, &mut |msg, done, total| {
        bar.set_message(msg.to_string());
        bar.set_length(total as u64);
        bar.set_position(done as u64);
    })?;
    bar.finish_and_clear();
    let out = summary(&case, &run);
    crate::output::check_finite(&format!("{}: the finite-element solution", path.display()), &out)?;
    if run.n_patches > 1 {
        eprintln!(
            "warning: {}: the gap has {} contact regions; the finite elements mesh the first in contact only",
            file.path.display(),
            run.n_patches
        );
    }
    let mut files = outputs(&case, &run)?;
    if let Some(np) = run.halfspace.normal.as_ref().filter(|_| !run.rolling.is_empty()) {
        for (name, bytes) in fem_rolling::outputs(np, &run.rolling)?.into_files() {
            files.add(name, bytes);
        }
    }
    // a rerun with fewer creepages or increments leaves none of the old rolling files
    files.replacing(fem_rolling::is_output_name);
    let rolling = fem_rolling::summary(&run.fe, &run.rolling);
    crate::output::check_finite(
        &format!("{}: the finite-element rolling solution", path.display()),
        &rolling,
    )?;
    let dir = common.out_dir(&path.to_string_lossy());
    let written = files.write(&dir)?;
    if common.json {
        match rolling.len() {
            0 => say(serde_json::to_string_pretty(&out)?),
            1 => say(serde_json::to_string_pretty(&rolling[0])?),
            _ => say(serde_json::to_string_pretty(&rolling)?),
        }
        written.tell(true);
        return Ok(());
    }
    if let Some(t) = &out.title {
        say(t);
    }
    let t = &out.time_s;
    say(format!(
        "finite elements: {} {} elements, {} DOF (wheel and rail), {}×{} contact grid, condensed {}",
        out.n_elements, out.element, out.n_dof, out.grid[0], out.grid[1], out.condensation
    ));
    say(format!(
        "  FE:         p_max = {:.4} MPa, area = {:.4} mm², a = {:.4} mm, b = {:.4} mm, approach = {:.4} µm",
        out.p_max * 1e-6,
        out.contact_area * 1e6,
        out.a * 1e3,
        out.b * 1e3,
        out.approach * 1e6
    ));
    let line = |name: &str, r: &Reference| {
        say(format!(
            "  {name} p_max = {:.4} MPa, area = {:.4} mm², a = {:.4} mm, b = {:.4} mm, approach = {:.4} µm",
            r.p_max * 1e-6,
            r.contact_area * 1e6,
            r.a * 1e3,
            r.b * 1e3,
            r.approach * 1e6
        ))
    };
    line("half-space:", &out.halfspace);
    if let Some(h) = &out.hertz {
        line("Hertz:     ", h);
    }
    say(format!(
        "  N = {:.6e} N; reactions: WTOP {:.6e} N, RBOT {:.6e} N (eq. 4.1); von Mises max {:.4} MPa (wheel), {:.4} MPa (rail)",
        out.fn_,
        out.reaction_sum,
        out.reaction_sum_rail,
        out.von_mises_max_wheel * 1e-6,
        out.von_mises_max_rail * 1e-6
    ));
    say(format!(
        "  compliance: diagonal within {:.1} % of the half-space's; asymmetry {:.2e}; coupling max|A_nt|/max|A_nn| = {:.2e}",
        100.0 * out.compliance_vs_halfspace,
        out.compliance_asymmetry,
        out.coupling_ratio
    ));
    say(format!(
        "  time: mesh {:.2} s, assembly {:.2} s, ordering {:.2} s, factorisation {:.2} s, condensation {:.2} s, contact {:.3} s, recovery {:.2} s",
        t.mesh, t.assembly, t.ordering, t.factorisation, t.condensation, t.contact, t.recovery
    ));
    for r in &rolling {
        let p = |v: f64| v / r.mu_n;
        say(format!(
            "  rolling ξ = {}, η = {}, φ = {} 1/m: FE Fx/μN = {:+.5}, Fy/μN = {:+.5}, Mz = {:.4e} N·m; half-space Fx/μN = {:+.5} ({:+.2} %); {} stick / {} slip cells; μN = {:.1} N",
            Sig(r.creepage.xi),
            Sig(r.creepage.eta),
            Sig(r.creepage.phi),
            p(r.fx_steady),
            p(r.fy_steady),
            r.mz_steady,
            p(r.halfspace.fx),
            if r.halfspace.fx != 0.0 { 100.0 * (r.fx_steady / r.halfspace.fx - 1.0) } else { 0.0 },
            r.n_stick,
            r.n_slip,
            r.mu_n
        ));
        if r.increments > 0 {
            let end = r.history.last().map_or(0.0, |h| h[1]);
            say(format!(
                "    from rest: {} increments over {:.3} mm, end Fx/μN = {:+.5}{}; steady {:.3} s, transient {:.3} s",
                r.increments,
                r.history.last().map_or(0.0, |h| h[0]) * 1e3,
                p(end),
                if r.transient_steady == Some(true) {
                    " (steady)"
                } else {
                    " (not steady: see the warning)"
                },
                r.time_s.steady,
                r.time_s.transient
            ));
        }
        say(format!(
            "    reactions + (Fx, Fy, N) = ({:.1e}, {:.1e}, {:.1e}) N (eq. 4.3, 4.1)",
            r.reaction_sum[0] + r.fx_steady,
            r.reaction_sum[1] + r.fy_steady,
            r.reaction_sum[2] + r.normal_load
        ));
        for q in &r.penalty {
            say(format!(
                "    stiffness in stick {} Pa/m ({} lbf/in³): Fx/μN = {:+.5}, {:.3} of exact stick",
                Sig(q.stiffness_in_stick),
                Sig(q.stiffness_in_stick_lbf_in3),
                p(q.fx_steady),
                q.ratio_to_exact
            ));
        }
    }
    written.tell(false);
    Ok(())
}
