//! The exact-theory sections of `wheelrail reproduce` (Kalker's
//! half-space theory, boundary elements, `wheelrail_contact::exact`):
//!
//! * the Figure 19 analogue: Example #1's pressure along both axes, exact
//!   theory on a stated grid against the exact Hertz ellipse;
//! * the Figure 21 analogue: Example #2's pressure map and contact-patch
//!   shape (our exact solution in place of the thesis' CONWHEEL), with
//!   Example #1's Hertz ellipse outlined for comparison;
//! * the exact theory's curve on the Figure 7 saturation plot beside the
//!   other creep models, its grid convergence at ξ = 0.001, and its traction
//!   map at the FASTSIM map's creepage.
//!
//! The cases are the files `examples/thesis_ex1_exact.toml` and
//! `examples/thesis_ex2_exact.toml` (compiled in), on the grids below.
//! Cost in release on 2 cores: well under a second for all of it.

use crate::case::CaseFile;
use crate::commands::contact::{self, ContactCase, NormalPatch, PatchTotals, Problem};
use crate::commands::creep;
use crate::output::Outputs;
use crate::plot::{panel_svg, Panel, Series};
use crate::report::{self, Comparison, Report, Unit};
use crate::thesis;
use anyhow::{bail, Context, Result};
use serde::Serialize;
use std::path::Path;
use wheelrail_contact::creep::{CreepInput, CreepModel, Creepage};
use wheelrail_contact::exact::model::{Exact, ExactGrid};
use wheelrail_contact::literature;
use wheelrail_contact::HertzSolution;
use wheelrail_core::units::{INCH, PSI};

const EX1_EXACT_CASE: &str = include_str!("../../../../examples/thesis_ex1_exact.toml");
const EX2_EXACT_CASE: &str = include_str!("../../../../examples/thesis_ex2_exact.toml");

/// Elements per direction of the Figure 19 analogue (odd, so that a row and
/// a column of element centres lie on the axes).
pub const FIG19_GRID: usize = 63;
/// Elements per direction of the Figure 21 analogue.
pub const FIG21_GRID: usize = 64;
/// The exact theory's grid on the Figure 7 plot.
pub const FIG7_GRID: usize = 32;
/// Points of the exact curve on the Figure 7 plot (over the case's sweep).
pub const FIG7_POINTS: usize = 21;
/// Elements per direction of the exact traction map.
pub const MAP_GRID: usize = 64;
/// The small creepage at which the exact force is compared with Kalker's
/// linear theory (its own small-creepage limit): F/(μN) ≈ 4e-3 here.
pub const SMALL_CREEPAGE: f64 = 1e-5;
/// Grids of the convergence table at ξ = 0.001.
pub const FIG7_CONVERGENCE_GRIDS: [usize; 3] = [32, 64, 128];

/// What `--json` prints under `exact`.
#[derive(Serialize)]
pub struct ExactOut {
    /// Example #1, normal problem, Figure 19 grid
    pub example1_normal: PatchTotals,
    pub example1_comparisons: Vec<Comparison>,
    /// Example #2, normal problem, Figure 21 grid
    pub example2: PatchTotals,
    pub example2_comparisons: Vec<Comparison>,
    /// the exact curve of the Figure 7 plot
    pub figure7_exact: Vec<creep::Evaluation>,
    pub figure7_comparisons: Vec<Comparison>,
}

/// Everything the sections draw, computed before the report is written.
pub struct ExactResults {
    ex1_case: ContactCase,
    ex1: contact::PatchResult,
    ex1_hertz: HertzSolution,
    ex2: contact::PatchResult,
    ex2_case: ContactCase,
    figure7: Vec<creep::Evaluation>,
    /// (grid, F/(μN) at ξ = 0.001, F/F_linear at ξ = [`SMALL_CREEPAGE`])
    convergence: Vec<(usize, f64, f64)>,
    /// the exact traction at the FASTSIM map's creepage ([`MAP_GRID`])
    map: Option<(contact::PatchResult, Creepage)>,
}

impl ExactResults {
    /// The exact theory's F/(μN) at the thesis' ξ = 0.001 on the finest
    /// grid of the convergence study: (grid, value), the reference of the
    /// Figure 7 table.
    pub fn table1_reference(&self) -> (usize, f64) {
        self.convergence.last().map(|c| (c.0, c.1)).unwrap_or((0, f64::NAN))
    }
}

fn one(mut results: Vec<contact::PatchResult>) -> Result<contact::PatchResult> {
    match results.len() {
        1 => Ok(results.remove(0)),
        n => bail!("expected one contact patch, got {n}"),
    }
}

fn normal_of(r: &contact::PatchResult) -> Result<&NormalPatch> {
    r.normal.as_ref().context("no contact")
}

/// Solves the exact-theory cases; `f7` is the Figure 7 creep case (its
/// patch, friction and sweep).
pub fn compute(f7: &creep::CreepCase) -> Result<ExactResults> {
    let file = CaseFile::from_text(EX1_EXACT_CASE, Path::new("examples/thesis_ex1_exact.toml"))?;
    let mut ex1_case = contact::load_case(&file)?;
    ex1_case.problem = Problem::Normal;
    ex1_case.nx = FIG19_GRID;
    ex1_case.ny = FIG19_GRID;
    let ex1 = one(contact::solve(&ex1_case).context("Example #1, exact theory")?)?;
    let ex1_hertz = match &ex1_case.gap {
        contact::GapKind::Hertz { solution, .. } => *solution,
        _ => bail!("examples/thesis_ex1_exact.toml: expected the hertz gap"),
    };
    let file = CaseFile::from_text(EX2_EXACT_CASE, Path::new("examples/thesis_ex2_exact.toml"))?;
    let mut ex2_case = contact::load_case(&file)?;
    ex2_case.nx = FIG21_GRID;
    ex2_case.ny = FIG21_GRID;
    let ex2 = one(contact::solve(&ex2_case).context("Example #2, exact theory")?)?;

    // the exact curve on Figure 7, through the creep-model interface
    let exact = Exact::new(FIG7_GRID, FIG7_GRID)?;
    let mu_n = f7.friction * f7.patch.normal_load;
    let (from, to) = f7.sweep.map(|s| (s.from, s.to)).unwrap_or((0.0, 0.01));
    let mut figure7 = Vec::new();
    for k in 0..FIG7_POINTS {
        let xi = from + (to - from) * k as f64 / (FIG7_POINTS - 1) as f64;
        let c = Creepage::new(xi, f7.base.eta, f7.base.phi);
        let f = exact
            .forces(&CreepInput::ellipse(f7.patch, f7.friction, c))
            .with_context(|| format!("exact theory at ξ = {xi}"))?;
        figure7.push(creep::Evaluation::new("exact", c, &f, mu_n));
    }
    let mut convergence = Vec::new();
    for n in FIG7_CONVERGENCE_GRIDS {
        let m = Exact {
            grid: ExactGrid { nx: n, ny: n },
            ..exact.clone()
        };
        let at = |xi: f64| -> Result<f64> {
            let input = CreepInput::ellipse(f7.patch, f7.friction, Creepage::new(xi, 0.0, 0.0));
            Ok(-m.forces(&input)?.fx / mu_n)
        };
        let small = Creepage::new(SMALL_CREEPAGE, 0.0, 0.0);
        convergence.push((
            n,
            at(thesis::TABLE1_CREEPAGE)?,
            at(SMALL_CREEPAGE)? / f7.normalised_creepage(small),
        ));
    }
    // the exact traction map at the FASTSIM map's creepage
    let map = if f7.models.iter().any(|m| m.name() == "fastsim") {
        let c = f7.map_creepage;
        let mut case = contact::load_case(&CaseFile::from_text(
            EX1_EXACT_CASE,
            Path::new("examples/thesis_ex1_exact.toml"),
        )?)?;
        case.nx = MAP_GRID;
        case.ny = MAP_GRID;
        case.problem = Problem::Rolling {
            friction: f7.friction,
            creepage: c,
        };
        Some((one(contact::solve(&case).context("exact traction map")?)?, c))
    } else {
        None
    };
    Ok(ExactResults {
        ex1_case,
        ex1,
        ex1_hertz,
        ex2,
        ex2_case,
        figure7,
        convergence,
        map,
    })
}

/// The pressure along the row j (x-axis) or column i (y-axis) of a patch \[MPa vs mm\].
fn along(p: &NormalPatch, x_axis: bool) -> Vec<(f64, f64)> {
    let g = &p.grid;
    let nearest = |lo: f64, d: f64, n: usize| (((0.0 - lo) / d - 0.5).round().max(0.0) as usize).min(n - 1);
    if x_axis {
        let j = nearest(g.y_min, g.dy, g.ny);
        (0..g.nx)
            .map(|i| (g.x(i) * 1e3, p.normal.pressure[g.index(i, j)] / 1e6))
            .collect()
    } else {
        let i = nearest(g.x_min, g.dx, g.nx);
        (0..g.ny)
            .map(|j| (g.y(j) * 1e3, p.normal.pressure[g.index(i, j)] / 1e6))
            .collect()
    }
}

/// The Hertz pressure along an axis of semi-axis `semi` \[MPa vs mm\].
fn hertz_along(h: &HertzSolution, semi: f64) -> Vec<(f64, f64)> {
    crate::commands::hertz::elliptic_profile(h.p0, semi)
}

/// Largest penetration and largest gap error in the contact area of a
/// normal solution, both relative to the approach: e = h − δ + A p
/// recomputed from the pressure (an equilibrium and complementarity check).
fn complementarity(p: &NormalPatch) -> (f64, f64) {
    let mut un = vec![0.0; p.grid.len()];
    p.influence.normal(&p.normal.pressure, &mut un);
    let d = p.normal.approach;
    let (mut pen, mut err) = (0.0_f64, 0.0_f64);
    for (k, u) in un.iter().enumerate() {
        let e = p.gap[k] - d + u;
        if p.normal.pressure[k] > 0.0 {
            err = err.max(e.abs() / d);
        } else {
            pen = pen.max(-e / d);
        }
    }
    (pen, err)
}

/// Writes the sections into the report; returns the numbers for `--json`.
pub fn sections(
    r: &ExactResults,
    f7_case: &creep::CreepCase,
    f7: &[creep::Evaluation],
    report: &mut Report,
    files: &mut Outputs,
) -> Result<ExactOut> {
    let ksi = 1e3 * PSI;
    let h = &r.ex1_hertz;
    // (a) Figure 19 analogue
    report.heading("Example #1 by Kalker's exact theory (thesis §4.4, Figure 19)");
    let p1 = normal_of(&r.ex1)?;
    let t1 = contact::totals(&r.ex1_case, &r.ex1);
    report.para(&format!(
        "The thesis compares its finite-element pressure with the Hertz ellipse (Figure 19). Here the reference half-space solution comes from Kalker's exact theory instead: a {n}×{n} boundary-element grid of piecewise-constant pressure over the Hertz ellipse's box enlarged by {m:.0} % (elements {dx:.3} × {dy:.3} mm), the undeformed gap A x² + B y² of Example #1's curvatures, the load 15.569 kN (3500 lbf), steel E = 206.84 GPa (30e6 psi), ν = 0.3; conjugate-gradient normal solver to a complementarity residual of 1e-10 ({it} iterations). The semi-axes of the exact solution are its load-weighted ones, √(5⟨x²⟩) and √(5⟨y²⟩), which equal a and b for a Hertz pressure; the contact area counts the elements in contact.",
        n = FIG19_GRID,
        m = 100.0 * match r.ex1_case.extent { contact::Extent::Auto { margin } => margin, _ => 0.0 },
        dx = p1.grid.dx * 1e3,
        dy = p1.grid.dy * 1e3,
        it = p1.normal.iterations,
    ));
    let src = "exact Hertz: mpmath quadrature of the Hertz integrals (data/reference/hertz_mpmath.out)";
    let pi = std::f64::consts::PI;
    let ex1_rows = vec![
        Comparison::new(
            format!("p_max, exact theory {FIG19_GRID}×{FIG19_GRID}"),
            Unit::MPA_KSI,
            p1.normal.p_max,
        )
        .thesis(thesis::EX1_SIGMA_MAX_KSI * ksi)
        .reference(literature::MOAS_EX1_MPMATH_P0, src),
        Comparison::new("a = √(5⟨x²⟩), exact theory", Unit::MM_IN, t1.a_moment)
            .thesis(thesis::EX1_A_IN * INCH)
            .reference(literature::MOAS_EX1_MPMATH_A, src),
        Comparison::new("b = √(5⟨y²⟩), exact theory", Unit::MM_IN, t1.b_moment)
            .thesis(thesis::EX1_B_IN * INCH)
            .reference(literature::MOAS_EX1_MPMATH_B, src),
        Comparison::new("contact area, elements in contact", Unit::MM2_IN2, p1.normal.area)
            .thesis(pi * thesis::EX1_A_IN * thesis::EX1_B_IN * INCH * INCH)
            .reference(
                pi * literature::MOAS_EX1_MPMATH_A * literature::MOAS_EX1_MPMATH_B,
                "πab of the exact Hertz semi-axes (thesis: of its graph-read a, b)",
            ),
        Comparison::new("approach, exact theory", Unit::MM_IN, p1.normal.approach)
            .reference(literature::MOAS_EX1_MPMATH_APPROACH, src),
    ];
    report.comparisons(&ex1_rows);
    if let Some((q, d)) = report::worst(&ex1_rows, Comparison::vs_reference) {
        report.shows(&format!(
            "Kalker's exact theory on {n}×{n} elements reproduces exact Hertz for Example #1 to {} at worst ({q}): the discretisation error of piecewise-constant pressure, the yardstick for any other discretisation of this contact (the finite elements among them).",
            report::percent(d),
            n = FIG19_GRID,
        ));
    }
    let panel = Panel {
        title: format!("Example #1 pressure, exact theory {FIG19_GRID}×{FIG19_GRID} against Hertz (thesis Figure 19)"),
        x_label: "position along the axis [mm]".into(),
        y_label: "pressure [MPa]".into(),
        series: vec![
            Series::line("Hertz, along x (rolling, y = 0)", hertz_along(h, h.a)),
            Series::line("Hertz, along y (lateral, x = 0)", hertz_along(h, h.b)),
            Series::points("exact theory, along x (element centres)", along(p1, true)),
            Series::points("exact theory, along y (element centres)", along(p1, false)),
        ],
    };
    files.add("fig19_exact_pressure.svg", panel_svg(&panel, 900, 500)?);
    report.figure(
        "fig19_exact_pressure.svg",
        &format!("Pressure along the rolling (x) and lateral (y) axes: exact Hertz (lines) and Kalker's exact theory on {FIG19_GRID}×{FIG19_GRID} elements (dots, one per element centre on the axis). The boundary-element pressure is piecewise constant; its edge is resolved to about one element."),
    );
    files.add(
        "fig19_exact_pressure_map.svg",
        contact::pressure_svg(
            p1,
            None,
            "Example #1, exact theory: pressure (red: the Hertz ellipse)",
            Some((h.a, h.b)),
        )?,
    );
    report.figure(
        "fig19_exact_pressure_map.svg",
        "Example #1 pressure map of the exact theory; grey: the elements in contact; red: the exact Hertz ellipse.",
    );

    // (b) Figure 21 analogue
    report.heading("Example #2, non-Hertzian, by Kalker's exact theory (thesis §4.5, Figure 21)");
    let p2 = normal_of(&r.ex2)?;
    let t2 = contact::totals(&r.ex2_case, &r.ex2);
    let (pen, err) = complementarity(p2);
    report.para(&format!(
        "Body 1: R1 = {r1_mm:.1} mm ({r1} in) in the rolling direction and the lateral radius R'1 = ∞ for z < 0, {r1p_mm:.1} mm ({r1p} in) for z > 0 (the thesis' lateral z is our y, same sign), against the cylinder R'2 = {r2p_mm:.1} mm ({r2p} in) of Example #1; P = 15.569 kN (3500 lbf), steel as before (Moas 1987 §4.5). The undeformed gap h = x²/(2R1) + (y²/2)(1/R'1(y) + 1/R'2) has a jump of curvature at y = 0, so the patch is not an ellipse: it is shorter on the curved side (y > 0). The thesis compares its finite elements with CONWHEEL (Paul and Singh 1982, finite differences); wheelrail's reference is Kalker's exact theory on {n}×{n} elements over the box of the contact found on a first, generous grid, enlarged by {m:.0} %. Checks of the solution itself: the load Σ p ΔA equals P, the largest penetration outside the contact area is {pen:.1e} of the approach, the largest gap error inside it {err:.1e}.",
        r1 = thesis::EX2_R1_IN,
        r1p = thesis::EX2_R1P_POSITIVE_Z_IN,
        r2p = thesis::EX2_R2P_IN,
        r1_mm = thesis::EX2_R1_IN * INCH * 1e3,
        r1p_mm = thesis::EX2_R1P_POSITIVE_Z_IN * INCH * 1e3,
        r2p_mm = thesis::EX2_R2P_IN * INCH * 1e3,
        n = FIG21_GRID,
        m = 100.0 * match r.ex2_case.extent { contact::Extent::Auto { margin } => margin, _ => 0.0 },
    ));
    files.add(
        "fig21_exact_pressure.svg",
        contact::pressure_svg(
            p2,
            None,
            "Example #2 pressure, exact theory (red: Example #1's Hertz ellipse; thesis Figure 21)",
            Some((h.a, h.b)),
        )?,
    );
    report.figure(
        "fig21_exact_pressure.svg",
        "Example #2 pressure map by the exact theory; grey: the outline of the contact patch; red: the Hertz ellipse of Example #1 (the same bodies with R'1 = ∞ on both sides), for comparison of the patch shape.",
    );
    let panel = Panel {
        title: "Example #2 pressure along the axes, exact theory, beside Example #1's Hertz (thesis Figure 21)".into(),
        x_label: "position along the axis [mm]".into(),
        y_label: "pressure [MPa]".into(),
        series: vec![
            Series::line("Example #1 Hertz, along x", hertz_along(h, h.a)),
            Series::line("Example #1 Hertz, along y", hertz_along(h, h.b)),
            Series::points("Example #2 exact, along x (y = 0)", along(p2, true)),
            Series::points("Example #2 exact, along y (x = 0)", along(p2, false)),
        ],
    };
    files.add("fig21_exact_axes.svg", panel_svg(&panel, 900, 500)?);
    report.figure(
        "fig21_exact_axes.svg",
        "Example #2 pressure along the rolling axis and across the patch (element centres nearest the axes) by the exact theory, and the Example #1 Hertz pressure for comparison: the curved half (y > 0) carries a higher, narrower pressure.",
    );
    let load = 3500.0 * wheelrail_core::units::LBF;
    let (y_lo, y_hi) = contact_y_extent(p2);
    let ex2_rows = vec![
        Comparison::new("load Σ p ΔA", Unit::N_LBF, p2.normal.load)
            .thesis(load)
            .reference(load, "the load asked for (equilibrium)"),
        Comparison::new(
            "p_max (reference: Example #1 Hertz p0, a different problem)",
            Unit::MPA_KSI,
            p2.normal.p_max,
        )
        .reference(h.p0, "Example #1 exact Hertz, for scale"),
        Comparison::new(
            "patch extent toward y < 0 (flat side), element edge",
            Unit::MM_IN,
            -y_lo,
        )
        .reference(h.b, "Example #1 Hertz b, for scale"),
        Comparison::new(
            "patch extent toward y > 0 (curved side), element edge",
            Unit::MM_IN,
            y_hi,
        )
        .reference(h.b, "Example #1 Hertz b, for scale"),
        Comparison::new("a = √(5⟨x²⟩)", Unit::MM_IN, t2.a_moment).reference(h.a, "Example #1 Hertz a, for scale"),
        Comparison::new("contact area", Unit::MM2_IN2, p2.normal.area)
            .reference(std::f64::consts::PI * h.a * h.b, "Example #1 Hertz πab, for scale"),
    ];
    report.comparisons(&ex2_rows);
    report.shows(&format!(
        "with a jump of lateral curvature at the contact point the patch is no ellipse: it reaches {:.2} mm toward the flat side and {:.2} mm toward the curved side, and its peak pressure is {} that of the Example #1 Hertz contact with the same load; a Hertz ellipse from either side's curvature would miss both.",
        -y_lo * 1e3,
        y_hi * 1e3,
        report::percent(p2.normal.p_max / h.p0 - 1.0),
    ));

    // (c) Figure 7 with the exact theory
    report.heading("The creep-force models against Kalker's exact theory (thesis Figure 7)");
    let mu_n = f7_case.friction * f7_case.patch.normal_load;
    let title =
        "Creep-force saturation with the exact theory: −Fx/(μN), Example #1 contact, μ = 0.65 (thesis Figure 7)";
    let mut panel = creep::saturation_panel(f7, f7_case, title);
    panel.series.push(Series::points(
        &format!("exact ({FIG7_GRID}×{FIG7_GRID})"),
        r.figure7
            .iter()
            .map(|e| {
                (
                    f7_case.normalised_creepage(Creepage::new(e.xi, e.eta, e.phi)),
                    -e.fx / e.mu_n,
                )
            })
            .collect(),
    ));
    files.add("figure7_exact.svg", panel_svg(&panel, 900, 600)?);
    report.figure(
        "figure7_exact.svg",
        &format!("The saturation plot of the earlier section with Kalker's exact theory added (dots: {FIG7_POINTS} creepages, {FIG7_GRID}×{FIG7_GRID} elements over the ellipse's box + 10 %, the same patch a, b, N, G, ν): the reference every simpler model is measured against."),
    );
    let finest = r.convergence.last().copied().unwrap_or((0, f64::NAN, f64::NAN));
    let mut f7_rows = Vec::new();
    for &(n, _, v) in &r.convergence {
        f7_rows.push(
            Comparison::new(
                format!("Fx / (c²GC11 ξ) at ξ = {SMALL_CREEPAGE:e}: exact theory {n}×{n}"),
                Unit::NONE,
                v,
            )
            .reference(
                1.0,
                "Kalker's linear theory (Kalker 1990 Table E.3), the exact theory's small-creepage limit",
            ),
        );
    }
    for &(n, v, _) in &r.convergence {
        let row = Comparison::new(
            format!("F/(μN) at ξ = {}: exact theory {n}×{n}", thesis::TABLE1_CREEPAGE),
            Unit::NONE,
            v,
        );
        f7_rows.push(if n != finest.0 {
            row.reference(finest.1, format!("exact theory {0}×{0}", finest.0))
        } else {
            row
        });
    }
    if let Some(last) = r.figure7.last() {
        f7_rows.push(
            Comparison::new(
                format!("F/(μN) at ξ = {}: exact theory {FIG7_GRID}×{FIG7_GRID}", last.xi),
                Unit::NONE,
                -last.fx / mu_n,
            )
            .reference(1.0, "Coulomb: |F| ≤ μN, reached in full slip"),
        );
    }
    report.comparisons(&f7_rows);
    if let (Some(&(n0, v0, _)), Some(&(n1, v1, _))) = (r.convergence.first(), r.convergence.last()) {
        report.shows(&format!(
            "the exact theory, the reference of the models, has converged with its grid at the thesis' small creepage (F/(μN) changes by {} from {n0}×{n0} to {n1}×{n1} elements) and reaches Coulomb's μN in full slip; the table beside it says how far each faster model is from it.",
            report::percent(v0 / v1 - 1.0),
        ));
    }
    let c = &r.convergence;
    if c.len() == 3 {
        let ratio = (c[0].1 - c[1].1) / (c[1].1 - c[2].1);
        report.para(&format!(
            "At the thesis' ξ = {xi} (normalised creepage {nc:.3}: partial slip) the exact force converges with the grid: F/(μN) = {f0:.4}, {f1:.4}, {f2:.4} on {n0}², {n1}², {n2}² elements; successive differences fall by {ratio:.2} per halving of the element, about first order, so the {n2}² value is within about {err:.1} % of the limit. At the tiny creepage ξ = {small:e} the exact force over Kalker's linear force (the exact theory's own small-creepage limit, Kalker 1990 Table E.3) is {r0:.4}, {r1:.4}, {r2:.4} on the same grids. The table of the saturation section compares the linear theory, the heuristic law, FASTSIM and Polach's method with the {n2}² value.",
            xi = thesis::TABLE1_CREEPAGE,
            nc = f7_case.normalised_creepage(Creepage::new(thesis::TABLE1_CREEPAGE, 0.0, 0.0)),
            f0 = c[0].1,
            f1 = c[1].1,
            f2 = c[2].1,
            n0 = c[0].0,
            n1 = c[1].0,
            n2 = c[2].0,
            err = 100.0 * ((c[1].1 - c[2].1) / (ratio - 1.0) / c[2].1).abs(),
            small = SMALL_CREEPAGE,
            r0 = c[0].2,
            r1 = c[1].2,
            r2 = c[2].2,
        ));
    }
    if let Some((m, c)) = &r.map {
        let p = normal_of(m)?;
        if let Some(t) = &m.tangential {
            files.add(
                "figure7_exact_traction.svg",
                contact::traction_svg(
                    p,
                    t,
                    &format!(
                        "Exact theory {MAP_GRID}×{MAP_GRID}: traction at ξ = {}, μ = {}",
                        c.xi, f7_case.friction
                    ),
                )?,
            );
            report.figure(
                "figure7_exact_traction.svg",
                "Kalker's exact theory at the creepage of the FASTSIM map above: |τ| with the stick region (black outline) at the leading edge x = +a and slip at the trailing edge; compare the shape of FASTSIM's adhesion region.",
            );
        }
    }
    Ok(ExactOut {
        example1_normal: t1,
        example1_comparisons: ex1_rows,
        example2: t2,
        example2_comparisons: ex2_rows,
        figure7_exact: r.figure7.clone(),
        figure7_comparisons: f7_rows,
    })
}

/// The lateral extent of the elements in contact (outer edges) \[m\].
fn contact_y_extent(p: &NormalPatch) -> (f64, f64) {
    let g = &p.grid;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for j in 0..g.ny {
        for i in 0..g.nx {
            if p.normal.pressure[g.index(i, j)] > 0.0 {
                lo = lo.min(g.y(j) - 0.5 * g.dy);
                hi = hi.max(g.y(j) + 0.5 * g.dy);
            }
        }
    }
    (lo, hi)
}
