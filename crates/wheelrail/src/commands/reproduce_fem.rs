//! The report's finite-element section: the thesis' Examples #1 and #2
//! (§4.4, §4.5; Figures 19 and 21) by the finite-element wheel and rail,
//! beside exact Hertz and the half-space exact solution of the same gap on
//! the same grid (`wheelrail fem`, examples/thesis_ex1_fem.toml and
//! thesis_ex2_fem.toml); and Example #3 (§4.6; Figures 23, 24, Table 1),
//! the same bodies rolled with creepage (examples/thesis_ex3_fem_rolling.toml).

use crate::case::CaseFile;
use crate::commands::contact;
use crate::commands::curve::PointOut;
use crate::commands::fem::{self, FemCase, FemOut, FemRun};
use crate::commands::fem_rolling::{self, RollingOut, RollingRun, LBF_PER_CUBIC_INCH};
use crate::commands::reproduce_patches::{curve_of, wheel_sum};
use crate::commands::reproduce_table::{self, CurveRun, TableResults};
use crate::output::Outputs;
use crate::plot::{stacked_svg, Panel, Series};
use crate::report::{self, Comparison, Report, Unit};
use crate::thesis;
use anyhow::{anyhow, Context, Result};
use std::path::{Path, PathBuf};
use std::sync::{Arc, OnceLock};
use wheelrail_contact::creep::table::{format, CreepTable};
use wheelrail_contact::creep::{ExactSpec, ModelSpec, Table};
use wheelrail_contact::exact::model::ExactGrid;
use wheelrail_geometry::Side;

const EX1_FEM_CASE: &str = include_str!("../../../../examples/thesis_ex1_fem.toml");
const EX2_FEM_CASE: &str = include_str!("../../../../examples/thesis_ex2_fem.toml");
const EX3_FEM_CASE: &str = include_str!("../../../../examples/thesis_ex3_fem_rolling.toml");

/// The two solved FE examples.
pub struct FemResults {
    pub ex1: (FemCase, FemRun),
    pub ex2: (FemCase, FemRun),
    pub ex3: (FemCase, FemRun),
}

fn one(text: &str, name: &str) -> Result<(FemCase, FemRun)> {
    let file = CaseFile::from_text(text, Path::new(name))?;
    let case = fem::load_case(&file)?;
    let run = fem::solve(&file, &case, &mut |_, _, _| {}).with_context(|| name.to_string())?;
    Ok((case, run))
}

/// Solves both examples.
pub fn compute() -> Result<FemResults> {
    Ok(FemResults {
        ex1: one(EX1_FEM_CASE, "examples/thesis_ex1_fem.toml")?,
        ex2: one(EX2_FEM_CASE, "examples/thesis_ex2_fem.toml")?,
        ex3: one(EX3_FEM_CASE, "examples/thesis_ex3_fem_rolling.toml")?,
    })
}

/// The numbers of both, for `reproduce --json`.
pub fn summaries(r: &FemResults) -> [FemOut; 2] {
    [fem::summary(&r.ex1.0, &r.ex1.1), fem::summary(&r.ex2.0, &r.ex2.1)]
}

/// Example #3's numbers per creepage, for `reproduce --json`.
pub fn rolling_summary(r: &FemResults) -> Vec<RollingOut> {
    fem_rolling::summary(&r.ex3.1.fe, &r.ex3.1.rolling)
}

/// The run of Example #3 at creepage ξ.
fn at_xi(runs: &[RollingRun], xi: f64) -> Result<&RollingRun> {
    runs.iter()
        .find(|r| r.creepage.xi == xi)
        .with_context(|| format!("examples/thesis_ex3_fem_rolling.toml has no run at ξ = {xi}"))
}

/// The rolling section: Example #3, Figures 23 and 24, Table 1.
pub fn rolling_section(r: &FemResults, report: &mut Report, files: &mut Outputs) -> Result<()> {
    let run = &r.ex3.1;
    let runs = &run.rolling;
    let small = at_xi(runs, thesis::TABLE1_CREEPAGE)?;
    let large = at_xi(runs, 0.01)?;
    let mu_n = small.friction * small.steady.normal.load;
    let g = run.fe.grid;
    let kalker = {
        let case = &r.ex3.0.contact;
        let nu = case.materials.combined_poisson_ratio();
        let hertz = match &case.gap {
            contact::GapKind::Hertz { solution, .. } => solution,
            _ => anyhow::bail!("Example #3 is a Hertz gap"),
        };
        let k = wheelrail_contact::kalker::KalkerCoefficients::from_semi_axes(hertz.a, hertz.b, nu)?;
        case.materials.combined_shear_modulus() * hertz.a * hertz.b * k.c11 * thesis::TABLE1_CREEPAGE / mu_n
    };
    report.heading("Example #3 by finite elements: rolling with creepage (thesis §4.6, Figures 23–24, Table 1)");
    report.para(&format!(
        "The thesis' rolling analysis, which failed: the Example #1 cylinders pressed by P = 3500 lbf and rolled with longitudinal creepage ζ = 0.01 and 0.001, μ = {mu}. Its ABAQUS model transmitted shear through interface elements with a penalty \"stiffness in stick\" (SIS) and reached only 0.0371 and 0.25 of μN at ζ = 0.001 (SIS 1e7 and 1e8; no convergence at 5e8), below Kalker's theory. Here the same finite-element bodies ({dof} DOF, {nx}×{ny} grid) are condensed onto the contact grid, and the exact solver's steady rolling enforces stick exactly (no interface elements, no penalty), with the bodies' normal–tangential coupling by an outer iteration; the wheel is also rolled from rest in increments of one cell ({dx:.3} mm; the thesis' increment was 0.05 in = 1.27 mm), its state carried from increment to increment (the thesis' RBC), until the force is steady. The penalty is an option: the thesis' SIS values, converted from lbf/in³, put in series with the bodies (docs/fem.md, \"Rolling\").",
        mu = small.friction,
        dof = run.fe.n_dof(),
        nx = g.nx,
        ny = g.ny,
        dx = g.dx * 1e3,
    ));
    let hs_src = format!("Kalker's exact half-space theory, same grid ({}×{}) and μ", g.nx, g.ny);
    let fe_small = small.steady.tangential.fx / mu_n;
    let hs_small = small.halfspace.fx / mu_n;
    let end_small = small
        .history
        .as_ref()
        .and_then(|h| h.states.last())
        .map_or(f64::NAN, |s| s.solution.tangential.fx / mu_n);
    let rows = vec![
        Comparison::new(
            "Example #3, ζ = 0.001: steady Fx/μN, finite elements with exact stick (thesis: ABAQUS, SIS 1e8)",
            Unit::NONE,
            fe_small.abs(),
        )
        .thesis(thesis::TABLE1_FE_NORMALISED[1].1)
        .reference(hs_small.abs(), hs_src.clone()),
        Comparison::new(
            "Example #3, ζ = 0.001: Fx/μN at the end of rolling from rest",
            Unit::NONE,
            end_small.abs(),
        )
        .reference(
            fe_small.abs(),
            "the steady solution of the same FE model (a second method)",
        ),
        Comparison::new(
            "Example #3, ζ = 0.01: steady Fx/μN, finite elements",
            Unit::NONE,
            (large.steady.tangential.fx / mu_n).abs(),
        )
        .reference(1.0, "full slip: μN (Coulomb)"),
    ];
    report.comparisons(&rows);
    let mut table = Vec::new();
    for (sis, value) in thesis::TABLE1_FE_NORMALISED.iter() {
        let ours = small
            .penalties
            .iter()
            .find(|p| (p.stiffness / LBF_PER_CUBIC_INCH / sis - 1.0).abs() < 1e-9);
        table.push(vec![
            format!("{sis:.0e}"),
            format!("{value:.4}"),
            ours.map_or("—".into(), |p| {
                format!("{:.4}", (p.solution.tangential.fx / mu_n).abs())
            }),
        ]);
    }
    let ours_5e8 = small
        .penalties
        .iter()
        .find(|p| (p.stiffness / LBF_PER_CUBIC_INCH / 5e8 - 1.0).abs() < 1e-9);
    table.push(vec![
        "5e8".into(),
        "no convergence".into(),
        ours_5e8.map_or("—".into(), |p| {
            format!("{:.4}", (p.solution.tangential.fx / mu_n).abs())
        }),
    ]);
    table.push(vec![
        "∞: exact stick, no penalty".into(),
        "—".into(),
        format!(
            "{:.4} (half-space, same grid: {:.4}; Kalker's linear theory: {:.4})",
            fe_small.abs(),
            hs_small.abs(),
            kalker
        ),
    ]);
    report.table(
        &[
            "SIS [lbf/in³]",
            "thesis (ABAQUS), F/(μN)",
            "ours: FE bodies + the same penalty, F/(μN)",
        ],
        &table,
    );
    report.shows(&format!(
        "with stick enforced exactly, the finite-element creep force at ζ = 0.001 is {fe:.4} μN, {d} from the half-space exact theory on the same grid ({hs:.4} μN); the thesis' penalty values, put in series with our bodies, give {p7} and {p8} μN against its 0.0371 and 0.25: the under-prediction of Table 1 is the penalty's compliance, reproduced, and it goes when the penalty goes. Our solver converges at every SIS, 5e8 included ({p5} μN): the penalty here is a compliance in series, which only makes the tangential problem better conditioned; ABAQUS's non-convergence came from the penalty stiffness entering its global stiffness, whose conditioning worsens as the SIS grows.",
        fe = fe_small.abs(),
        d = report::percent(fe_small / hs_small - 1.0),
        hs = hs_small.abs(),
        p7 = small.penalties.first().map_or("—".into(), |p| format!("{:.4}", (p.solution.tangential.fx / mu_n).abs())),
        p8 = small.penalties.get(1).map_or("—".into(), |p| format!("{:.4}", (p.solution.tangential.fx / mu_n).abs())),
        p5 = ours_5e8.map_or("—".into(), |p| format!("{:.4}", (p.solution.tangential.fx / mu_n).abs())),
    ));
    for (name, run, what, caption) in [
        (
            "fem_figure23.svg",
            large,
            "Example #3, ζ = 0.01: rolling from rest on the finite-element bodies (thesis Figure 23)",
            "Analogue of the thesis' Figure 23: the creep force against the distance rolled at the large creepage ζ = 0.01, increments of one cell from the pressed state; the force reaches the adhesion limit μN within a few increments (the thesis: \"within two steps\" of 0.05 in). The dashed line is the half-space's steady value.",
        ),
        (
            "fem_figure24.svg",
            small,
            "Example #3, ζ = 0.001: rolling from rest on the finite-element bodies (thesis Figure 24)",
            "Analogue of the thesis' Figure 24: at ζ = 0.001 the force rises over about two patch lengths and settles on the steady value, which here lies on the half-space exact theory's (dashed), not below it as the thesis' did. `wheelrail fem examples/thesis_ex3_fem_rolling.toml` writes the contact surface per increment as a ParaView time series (surface_2.pvd: pressure, traction, slip, stick/slip state).",
        ),
    ] {
        let svg = fem_rolling::history_svg(std::slice::from_ref(run), what)?
            .context("Example #3 rolls from rest (transient = true)")?;
        files.add(name, svg);
        report.figure(name, caption);
    }
    let thesis_points: Vec<(f64, f64)> = thesis::TABLE1_FE_NORMALISED.to_vec();
    if let Some(svg) = fem_rolling::penalty_svg(
        std::slice::from_ref(small),
        "Example #3, ζ = 0.001: the penalty stiffness in stick against exact stick (thesis Table 1)",
        &thesis_points,
    )? {
        files.add("fem_table1.svg", svg);
        report.figure("fem_table1.svg", "The thesis' Table 1 as a plot: the steady creep force at ζ = 0.001 against the stiffness in stick, the thesis' ABAQUS values (dots) beside our finite-element bodies with the same penalty in series (dots) and with exact stick (dashed). The penalty's curve approaches exact stick only well beyond the SIS at which ABAQUS stopped converging.");
    }
    Ok(())
}

/// The report section.
pub fn section(r: &FemResults, report: &mut Report, files: &mut Outputs) -> Result<()> {
    let [o1, o2] = summaries(r);
    report.heading("Examples #1 and #2 by finite elements (thesis §4.4–4.5, Figures 19 and 21)");
    report.para(&format!(
        "The thesis' finite-element model (§4.1–4.5): the wheel a body of revolution and the rail an extrusion, meshed around the contact with 20-node hexahedra (full 27-point Gauss integration), steel E = 206.84 GPa (30e6 psi), ν = 0.3, supported as in the thesis (rollers on the wheel's top WTOP and edges EDGE2, EDGE3; the rail's edges RAIL2, RAIL3 and base RBOT). Unlike the thesis, no interface elements and no penalty: each body's stiffness is condensed onto the contact grid (a flexibility matrix, by 3 ny solves per body thanks to the bodies' uniformity along the rolling direction) and the same exact contact solver as the half-space's solves the normal problem with it (docs/fem.md). Example #1: {} DOF, {}×{} grid; Example #2: {} DOF, {}×{} grid. The reference columns are exact Hertz (mpmath quadrature, Example #1) and Kalker's exact half-space theory on the same grid and gap (both). The reactions at the wheel's supports sum to −P (thesis eq. 4.1): {:.6e} N against P = {:.6e} N.",
        o1.n_dof, o1.grid[0], o1.grid[1], o2.n_dof, o2.grid[0], o2.grid[1], o1.reaction_sum, o1.fn_
    ));
    let hertz_src = "exact Hertz: mpmath quadrature of the Hertz integrals (data/reference/hertz_mpmath.out)";
    let hs = |g: [usize; 2]| format!("Kalker's exact half-space theory, same gap, {}×{} grid", g[0], g[1]);
    let rows1 = vec![
        Comparison::new("Example #1: p_max, finite elements", Unit::MPA_KSI, o1.p_max)
            .thesis(thesis::EX1_SIGMA_MAX_KSI * 1e3 * wheelrail_core::units::PSI)
            .reference(wheelrail_contact::literature::MOAS_EX1_MPMATH_P0, hertz_src),
        Comparison::new("Example #1: a = √(5⟨x²⟩), finite elements", Unit::MM_IN, o1.a)
            .thesis(thesis::EX1_A_IN * wheelrail_core::units::INCH)
            .reference(wheelrail_contact::literature::MOAS_EX1_MPMATH_A, hertz_src),
        Comparison::new("Example #1: b = √(5⟨y²⟩), finite elements", Unit::MM_IN, o1.b)
            .thesis(thesis::EX1_B_IN * wheelrail_core::units::INCH)
            .reference(wheelrail_contact::literature::MOAS_EX1_MPMATH_B, hertz_src),
    ];
    report.comparisons(&rows1);
    let rows2 = vec![
        Comparison::new("Example #1: p_max, finite elements", Unit::MPA_KSI, o1.p_max)
            .reference(o1.halfspace.p_max, hs(o1.grid)),
        Comparison::new(
            "Example #1: contact area, finite elements",
            Unit::MM2_IN2,
            o1.contact_area,
        )
        .reference(o1.halfspace.contact_area, hs(o1.grid)),
        Comparison::new("Example #2: p_max, finite elements", Unit::MPA_KSI, o2.p_max)
            .reference(o2.halfspace.p_max, hs(o2.grid)),
        Comparison::new(
            "Example #2: contact area, finite elements",
            Unit::MM2_IN2,
            o2.contact_area,
        )
        .reference(o2.halfspace.contact_area, hs(o2.grid)),
        Comparison::new("Example #2: a = √(5⟨x²⟩), finite elements", Unit::MM_IN, o2.a)
            .reference(o2.halfspace.a, hs(o2.grid)),
        Comparison::new("Example #2: b = √(5⟨y²⟩), finite elements", Unit::MM_IN, o2.b)
            .reference(o2.halfspace.b, hs(o2.grid)),
    ];
    report.comparisons(&rows2);
    let worst_hertz = report::worst(&rows1, Comparison::vs_reference);
    let worst_hs = report::worst(&rows2, Comparison::vs_reference);
    if let (Some((q1, d1)), Some((q2, d2))) = (worst_hertz, worst_hs) {
        report.shows(&format!(
            "with the contact constraints exact (no penalty, no interface elements), finite elements give the Hertz contact of Example #1 to {} at worst ({q1}) and agree with the half-space solution of the same gap to {} ({q2}), in the non-Hertzian Example #2 too: the finite-element bodies and the half-space are interchangeable compliances of one contact solver, and the difference left is the finite block's.",
            report::percent(d1),
            report::percent(d2),
        ));
    }
    files.add(
        "fem_figure19.svg",
        fem::axes_svg(
            &r.ex1.0,
            &r.ex1.1,
            "Example #1, finite elements: pressure along both axes against exact Hertz and the half-space (thesis Figure 19)",
        )?,
    );
    report.figure("fem_figure19.svg", &format!("Analogue of the thesis' Figure 19: the contact pressure of Example #1 along the rolling direction x (top) and laterally along y (bottom), through the cells nearest the axes; finite elements ({} DOF, dots), the half-space on the same grid (line) and exact Hertz (line). The finite-element approach is {:.2} µm against the half-space's {:.2} µm: the finite block, supported on its far faces, is stiffer as a whole, which the approach absorbs; the pressure is the same.", o1.n_dof, o1.approach * 1e6, o1.halfspace.approach * 1e6));
    files.add(
        "fem_figure21.svg",
        fem::axes_svg(
            &r.ex2.0,
            &r.ex2.1,
            "Example #2, finite elements: pressure along both axes against the half-space (thesis Figure 21)",
        )?,
    );
    report.figure("fem_figure21.svg", &format!("Analogue of the thesis' Figure 21: the non-Hertzian contact of Example #2 (lateral curvature jumping at y = 0), pressure along x and along y; finite elements ({} DOF, dots) and the half-space exact solution of the same gap on the same grid (line; the thesis compared with CONWHEEL). The patch is shorter on the curved side (y > 0). `wheelrail fem examples/thesis_ex2_fem.toml` writes the bodies' VTK files (displacement, stresses, von Mises) for ParaView.", o2.n_dof));
    Ok(())
}

/// The shipped table of the `fem` creep model (data/tables/fem_hertz.wrct,
/// built by `wheelrail table build data/tables/fem_hertz.toml`; docs/fem.md).
pub const FEM_TABLE: &[u8] = include_bytes!("../../../../data/tables/fem_hertz.wrct");

/// The shipped FE table, read once.
pub fn fem_table() -> Result<Arc<CreepTable>> {
    static TABLE: OnceLock<Arc<CreepTable>> = OnceLock::new();
    if let Some(t) = TABLE.get() {
        return Ok(t.clone());
    }
    let t = Arc::new(format::from_bytes(FEM_TABLE).map_err(|e| anyhow!("data/tables/fem_hertz.wrct: {e}"))?);
    Ok(TABLE.get_or_init(|| t).clone())
}

const THESIS_CURVE_CASE: &str = include_str!("../../../../examples/thesis_curving_speed.toml");
const THESIS_CURVE_NAME: &str = "thesis_curving_speed.toml";

/// Curving with the FE creep forces (issue #13 item 5).
pub struct FemCurving {
    /// the S1002/UIC60 radius sweep of the table section with the FE
    /// table (its exact and heuristic runs are the table section's)
    pub mbench_fem: CurveRun,
    /// the thesis' speed sweep: exact, FE table, heuristic
    pub thesis: Vec<CurveRun>,
}

/// Solves the FE-table curving runs.
pub fn curving_compute() -> Result<FemCurving> {
    let fem = || -> Result<ModelSpec> { Ok(ModelSpec::Table(Table::new(fem_table()?))) };
    let mbench = reproduce_table::curve_file()?;
    let mbench_fem = reproduce_table::curve_run(&mbench, reproduce_table::CURVE_NAME, "fem table", fem()?)?;
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples")
        .join(THESIS_CURVE_NAME);
    let thesis_file = CaseFile::from_text(THESIS_CURVE_CASE, &path)?;
    let mut thesis = Vec::new();
    for (name, spec) in [
        (
            "exact 32×32",
            ModelSpec::Exact(ExactSpec {
                grid: ExactGrid { nx: 32, ny: 32 },
                ..ExactSpec::default()
            }),
        ),
        ("fem table", fem()?),
        ("heuristic", ModelSpec::Heuristic),
    ] {
        thesis.push(reproduce_table::curve_run(&thesis_file, THESIS_CURVE_NAME, name, spec)?);
    }
    Ok(FemCurving { mbench_fem, thesis })
}

/// The worst differences of `run` from `exact` over the points both
/// solved: |Δx| and |Δθ| of the sweep's largest |x|, |θ| (the yaw passes
/// near zero, where a per-point ratio says nothing), |ΔN| of the point's
/// largest N, |ΔFx|, |ΔFy| of μ times it; and the points compared.
fn differences(run: &CurveRun, exact: &CurveRun, mu: f64) -> ([f64; 4], usize) {
    let mut worst = [0.0f64; 4];
    let mut count = 0;
    let largest = |q: &dyn Fn(&PointOut) -> Option<f64>| {
        exact
            .points
            .iter()
            .filter(|p| p.converged)
            .filter_map(q)
            .fold(0.0f64, |m, v| m.max(v.abs()))
            .max(1e-300)
    };
    let (x_max, yaw_max) = (largest(&|p| p.x), largest(&|p| p.yaw));
    for (p, e) in run.points.iter().zip(&exact.points) {
        if !(p.converged && e.converged) || p.contacts.len() != e.contacts.len() {
            continue;
        }
        count += 1;
        let rel = |a: Option<f64>, b: Option<f64>, scale: f64| match (a, b) {
            (Some(a), Some(b)) => (a - b).abs() / scale,
            _ => 0.0,
        };
        let n_max = e.contacts.iter().map(|c| c.n).fold(0.0, f64::max).max(1e-300);
        let dn = p
            .contacts
            .iter()
            .zip(&e.contacts)
            .map(|(a, b)| (a.n - b.n).abs())
            .fold(0.0, f64::max);
        let df = p
            .contacts
            .iter()
            .zip(&e.contacts)
            .map(|(a, b)| (a.fx - b.fx).abs().max((a.fy - b.fy).abs()))
            .fold(0.0, f64::max);
        for (w, v) in worst.iter_mut().zip([
            rel(p.x, e.x, x_max),
            rel(p.yaw, e.yaw, yaw_max),
            dn / n_max,
            df / (mu * n_max),
        ]) {
            *w = w.max(v);
        }
    }
    (worst, count)
}

/// The FE-curving section (after the table section, whose S1002/UIC60
/// exact and heuristic runs it compares with).
pub fn curving_section(fc: &FemCurving, tables: &TableResults, report: &mut Report, files: &mut Outputs) -> Result<()> {
    let table = fem_table()?;
    let (lo, hi) = table.ratio_range();
    let v = &table.provenance.report.validation;
    report.heading("Finite-element creep forces in curving (thesis §6.1's end state)");
    report.para(&format!(
        "The thesis built its curving solver to be fed by finite-element creep forces and could not compute them. Here the `fem` creep model (the crossed finite-element bodies of each Hertz ellipse: a wheel of revolution of radius {r} m on an extruded rail, the lateral curvature shared, 12 × 12 cells, exact stick; docs/fem.md) is tabulated by the creep-table builder over a/b = {lo:.2} … {hi:.2} and ν = {nus:?} (data/tables/fem_hertz.wrct; {nodes} a/b nodes, each one FE model; {points} FE evaluations; off-grid error against the FE model at {vp} random points: {vtext}), and the curving solver runs on the table (`model = \"table\"`, `[curving.table] file`). A curving point then costs microseconds per creep force, where one FE creep force costs milliseconds on a model of seconds. Beside it: Kalker's exact theory on 32 × 32 elements and the thesis' heuristic law. Outside the table's a/b range a point fails with the range named (the thesis case's flange contact, a/b ≈ 24, is not tabulated).",
        r = wheelrail_fem::creep::TABLE_WHEEL_RADIUS,
        nus = table.poisson,
        nodes = table.ratio.len(),
        points = table.provenance.report.evaluations,
        vp = v.points,
        vtext = crate::commands::table::validation_text(v),
    ));
    let exact_mb = tables
        .curving
        .iter()
        .find(|r| r.model.starts_with("exact"))
        .context("the table section's exact curving run")?;
    let heur_mb = tables
        .curving
        .iter()
        .find(|r| r.model == "heuristic")
        .context("the table section's heuristic curving run")?;
    let mut rows = Vec::new();
    let mut fem_worst = [0.0f64; 4];
    for (case, mu, runs, exact) in [
        (
            "S1002/UIC60 radius sweep (examples/mbench_curving_profiles.toml on Hertz ellipses)",
            0.3,
            vec![&fc.mbench_fem, heur_mb],
            exact_mb,
        ),
        (
            "the thesis' speed sweep (examples/thesis_curving_speed.toml)",
            0.65,
            fc.thesis.iter().skip(1).collect::<Vec<_>>(),
            &fc.thesis[0],
        ),
    ] {
        for run in runs {
            let (w, n) = differences(run, exact, mu);
            if run.model == "fem table" {
                for (a, b) in fem_worst.iter_mut().zip(w) {
                    *a = a.max(b);
                }
            }
            let failed = run.points.iter().filter(|p| !p.converged).count();
            rows.push(vec![
                case.to_string(),
                run.model.clone(),
                format!("{n} ({failed} failed)"),
                format!("{:.2}", 100.0 * w[0]),
                format!("{:.2}", 100.0 * w[1]),
                format!("{:.2}", 100.0 * w[2]),
                format!("{:.2}", 100.0 * w[3]),
                crate::clock::duration(run.seconds),
            ]);
        }
        rows.push(vec![
            case.to_string(),
            exact.model.clone(),
            format!("{}", exact.points.iter().filter(|p| p.converged).count()),
            "reference".into(),
            String::new(),
            String::new(),
            String::new(),
            crate::clock::duration(exact.seconds),
        ]);
    }
    report.table(
        &[
            "case",
            "model",
            "points compared",
            "largest |Δx| [% of the sweep's largest x]",
            "largest |Δθ| [% of the sweep's largest θ]",
            "largest |ΔN| [% of largest N]",
            "largest |ΔFx|, |ΔFy| [% of μ · largest N]",
            &format!("time per point ({})", crate::clock::ThreadClock::KIND),
        ],
        &rows,
    );
    let heur_worst = [heur_mb, &fc.thesis[2]]
        .iter()
        .zip([(exact_mb, 0.3), (&fc.thesis[0], 0.65)])
        .map(|(run, (exact, mu))| differences(run, exact, mu).0)
        .fold([0.0f64; 4], |a, b| [0, 1, 2, 3].map(|k| a[k].max(b[k])));
    let p = |w: [f64; 4]| {
        format!(
            "{} in shift, {} in yaw, {} in normal force and {} (of μN) in creep force",
            report::percent(w[0]),
            report::percent(w[1]),
            report::percent(w[2]),
            report::percent(w[3])
        )
    };
    report.shows(&format!(
        "the thesis' intended chain runs: finite-element creep forces inside the Newton iteration of the curving equations, at microseconds a point through a table built once. Over both sweeps the solution on them lies within {} of the exact half-space theory's (the heuristic law: {}). Two errors make that difference: the finite bodies' own, which grows with a/b on the square 12 × 12 cell count (cells a/b times longer than wide: within 1 % of μN of the half-space up to a/b = 1, about 4 % in spin at a/b = 8; docs/fem.md), and the FE table's interpolation (validation above); the yaw, set by a small balance of the longitudinal forces, magnifies both, most near the flange root where a/b is largest.",
        p(fem_worst),
        p(heur_worst),
    ));
    // the figure: both sweeps, x and θ, the three models
    let radius_panel = |title: &str, y: &str, q: &dyn Fn(&PointOut) -> f64| Panel {
        title: title.into(),
        x_label: "curvature 1000/R [1/km]".into(),
        y_label: y.into(),
        series: [exact_mb, &fc.mbench_fem, heur_mb]
            .iter()
            .enumerate()
            .map(|(i, run)| {
                let pts = curve_of(&run.points, q);
                if i == 0 {
                    Series::points(&run.model, pts)
                } else {
                    Series::line(&run.model, pts)
                }
            })
            .collect(),
    };
    let cd_panel = |title: &str, y: &str, q: &dyn Fn(&PointOut) -> f64| Panel {
        title: title.into(),
        x_label: "cant deficiency φ_D [rad]".into(),
        y_label: y.into(),
        series: fc
            .thesis
            .iter()
            .enumerate()
            .map(|(i, run)| {
                let pts: Vec<(f64, f64)> = run
                    .points
                    .iter()
                    .filter(|p| p.converged)
                    .map(|p| (p.cant_deficiency, q(p)))
                    .collect();
                if i == 0 {
                    Series::points(&run.model, pts)
                } else {
                    Series::line(&run.model, pts)
                }
            })
            .collect(),
    };
    let x_mm = |p: &PointOut| p.x.unwrap_or(f64::NAN) * 1e3;
    let yaw = |p: &PointOut| p.yaw.unwrap_or(f64::NAN) * 1e3;
    let fy_l = |p: &PointOut| wheel_sum(p, Side::Left, |c| c.fy) * 1e-3;
    let n_l = |p: &PointOut| wheel_sum(p, Side::Left, |c| c.n) * 1e-3;
    files.add(
        "fem_curving.svg",
        stacked_svg(
            "Curving on finite-element creep forces (the FE table) against the exact theory and the heuristic law",
            &[
                radius_panel("S1002/UIC60: lateral shift x", "x [mm]", &x_mm),
                radius_panel("S1002/UIC60: yaw θ", "θ [mrad]", &yaw),
                radius_panel("S1002/UIC60: left (outer) wheel lateral creep force", "Fy [kN]", &fy_l),
                cd_panel("the thesis' speed sweep: lateral shift x", "x [mm]", &x_mm),
                cd_panel("the thesis' speed sweep: yaw θ", "θ [mrad]", &yaw),
                cd_panel("the thesis' speed sweep: left wheel normal force", "N [kN]", &n_l),
            ],
            900,
            220,
        )?,
    );
    report.figure("fem_curving.svg", "Steady curving with finite-element creep forces (the FE table, line), Kalker's exact theory (dots) and the heuristic law (line): the S1002/UIC60 radius sweep against the curvature (top three) and the thesis' speed sweep against the cant deficiency (bottom three).");
    Ok(())
}
