//! `wheelrail fem CASE.toml` for a rolling case (`[contact] problem =
//! "rolling"`): the FE bodies rolled with creepage (the thesis' Example #3,
//! Moas 1987 §4.6; `wheelrail_fem::rolling`), steady and from rest,
//! beside the half-space exact theory on the same grid, with the thesis'
//! penalty "stiffness in stick" as an option (its Table 1).
//!
//! `[fem.rolling]` (docs/case-files.md): `xi` (a list of longitudinal
//! creepages, each one run; default the `[contact] xi`; `eta` and `phi`
//! come from `[contact]`), `transient` (roll from rest, default true),
//! `cells_per_increment` (1), `max_increments` (400), `steady_tolerance`
//! (1e-6 of μN per increment), `stiffness_in_stick` (a list of penalty
//! stiffnesses per unit area, e.g. `["1e7 lbf/in^3"]`).

use crate::case::CaseFile;
use crate::commands::contact::{self, Problem};
use crate::output::{csv_string, Outputs};
use crate::plot::{stacked_svg, Panel, Series};
use anyhow::{anyhow, bail, Result};
use serde::Serialize;
use std::time::Instant;
pub use wheelrail_case::fem::RawFemRolling;
use wheelrail_contact::creep::{Creepage, MAX_CREEPAGE};
use wheelrail_contact::exact::coupled::CoupledSolution;
use wheelrail_contact::exact::tangential::{solve_rolling, ElementState, TangentialSolution};
use wheelrail_contact::exact::transient::TransientOptions;
use wheelrail_contact::exact::{Compliance, CoupledOptions, ExactError, NormalOptions};
use wheelrail_contact::problem::NormalPatch;
use wheelrail_core::fmt::Sig;
use wheelrail_core::units::{INCH, LBF};
use wheelrail_core::Dimension;
use wheelrail_fem::model::FeContact;
use wheelrail_fem::rolling::{steady, transient, wheel_reactions, RollingContact, TransientHistory, TransientStop};
use wheelrail_fem::vtk::{write_pvd, write_quads_vtu, Field};

/// A validated rolling specification.
#[derive(Clone, Debug)]
pub struct RollingSpec {
    pub friction: f64,
    pub creepages: Vec<Creepage>,
    pub transient: bool,
    pub cells: usize,
    pub stop: TransientStop,
    /// penalty stiffnesses \[Pa/m\]
    pub penalties: Vec<f64>,
}

/// Reads `[fem.rolling]` of a rolling case (`problem` the contact case's).
pub fn load_spec(file: &CaseFile, problem: &Problem, raw: Option<&RawFemRolling>) -> Result<Option<RollingSpec>> {
    let Problem::Rolling { friction, creepage } = *problem else {
        if raw.is_some() {
            bail!(
                "{}: [fem.rolling] needs problem = \"rolling\" in [contact]",
                file.at("contact", "problem")
            );
        }
        return Ok(None);
    };
    let d = RawFemRolling::default();
    let r = raw.unwrap_or(&d);
    let creepages = match &r.xi {
        None => vec![creepage],
        Some(list) if list.is_empty() => bail!("{}: at least one creepage is expected", file.at("fem.rolling", "xi")),
        Some(list) => list
            .iter()
            .map(|q| {
                let v = file.quantity("fem.rolling", "xi", q, Dimension::Dimensionless)?;
                if v.abs() > MAX_CREEPAGE {
                    bail!(
                        "{}: {} is beyond the accepted ±{}",
                        file.at("fem.rolling", "xi"),
                        Sig(v),
                        Sig(MAX_CREEPAGE)
                    );
                }
                Ok(Creepage::new(v, creepage.eta, creepage.phi))
            })
            .collect::<Result<Vec<_>>>()?,
    };
    let cells = r.cells_per_increment.unwrap_or(1);
    if cells == 0 {
        bail!(
            "{}: at least 1 cell is expected",
            file.at("fem.rolling", "cells_per_increment")
        );
    }
    let mut stop = TransientStop::default();
    if let Some(m) = r.max_increments {
        if m < 2 {
            bail!(
                "{}: at least 2 increments are expected",
                file.at("fem.rolling", "max_increments")
            );
        }
        stop.max_increments = m;
    }
    if let Some(t) = r.steady_tolerance {
        if !(t > 0.0 && t < 1.0) {
            bail!(
                "{}: 0 < tolerance < 1 (a fraction of μN) is expected, got {}",
                file.at("fem.rolling", "steady_tolerance"),
                Sig(t)
            );
        }
        stop.tolerance = t;
    }
    let penalties = r
        .stiffness_in_stick
        .iter()
        .flatten()
        .map(|q| file.positive("fem.rolling", "stiffness_in_stick", q, Dimension::StiffnessPerArea))
        .collect::<Result<Vec<_>>>()?;
    Ok(Some(RollingSpec {
        friction,
        creepages,
        transient: r.transient.unwrap_or(true),
        cells,
        stop,
        penalties,
    }))
}

/// One penalty run.
pub struct PenaltyRun {
    /// stiffness in stick \[Pa/m\]
    pub stiffness: f64,
    pub solution: CoupledSolution,
}

/// One creepage's results.
pub struct RollingRun {
    pub creepage: Creepage,
    /// Coulomb's μ
    pub friction: f64,
    /// the FE steady solution (exact stick)
    pub steady: CoupledSolution,
    /// the half-space steady solution on the same grid and pressure
    pub halfspace: TangentialSolution,
    pub history: Option<TransientHistory>,
    pub penalties: Vec<PenaltyRun>,
    /// the wheel's support reactions under the steady tractions (RFPP)
    pub reactions: [f64; 3],
    pub steady_seconds: f64,
    pub transient_seconds: f64,
}

/// The solver options of a case's rolling runs.
pub fn options(case: &contact::ContactCase) -> TransientOptions {
    TransientOptions {
        normal: NormalOptions {
            allow_edge_contact: true,
            ..case.normal_options
        },
        tangential: case.tangential_options,
        coupled: CoupledOptions::default(),
    }
}

/// A rolling-solver error with the key that changes it.
fn explain(file: &CaseFile, c: &Creepage, what: &str, e: ExactError) -> anyhow::Error {
    let hint = match e {
        ExactError::ContactAtGridEdge { .. } => format!(" (enlarge {})", file.at("contact.grid", "margin")),
        ExactError::NotConverged { .. } => format!(" (see {})", file.at("contact.solver", "tolerance")),
        _ => String::new(),
    };
    anyhow!(
        "{}: {what} at ξ = {}, η = {}, φ = {} 1/m: {e}{hint}",
        file.path.display(),
        Sig(c.xi),
        Sig(c.eta),
        Sig(c.phi)
    )
}

/// Runs every creepage of `spec` on `fe` (the gap and half-space of `np`).
/// `progress(text, done, total)` reports the runs.
pub fn run_all(
    file: &CaseFile,
    case: &contact::ContactCase,
    fe: &FeContact,
    np: &NormalPatch,
    spec: &RollingSpec,
    progress: &mut dyn FnMut(&str, usize, usize),
) -> Result<Vec<RollingRun>> {
    let opts = options(case);
    let rc = RollingContact {
        gap: &np.gap,
        load: np.normal.load,
        friction: spec.friction,
        penalty: None,
    };
    let total = spec.creepages.len();
    let mut runs = Vec::with_capacity(total);
    for (k, c) in spec.creepages.iter().enumerate() {
        progress(&format!("steady rolling, ξ = {}", Sig(c.xi)), k, total);
        let t = Instant::now();
        let st = steady(fe, &rc, *c, &opts).map_err(|e| explain(file, c, "steady rolling on the FE bodies", e))?;
        let steady_seconds = t.elapsed().as_secs_f64();
        let halfspace = solve_rolling(
            &np.influence,
            &np.normal.pressure,
            spec.friction,
            *c,
            &case.tangential_options,
        )
        .map_err(|e| explain(file, c, "steady rolling on the half-space", e))?;
        let mut penalties = Vec::new();
        for &k_pen in &spec.penalties {
            let pc = RollingContact {
                penalty: Some(k_pen),
                ..rc
            };
            let solution = steady(fe, &pc, *c, &opts).map_err(|e| {
                explain(
                    file,
                    c,
                    &format!("steady rolling with the stiffness in stick {} Pa/m", Sig(k_pen)),
                    e,
                )
            })?;
            penalties.push(PenaltyRun {
                stiffness: k_pen,
                solution,
            });
        }
        let t = Instant::now();
        let history = if spec.transient {
            let label = format!("rolling from rest, ξ = {}", Sig(c.xi));
            let h = transient(fe, &rc, *c, spec.cells, spec.stop, &opts, &mut |n, _| {
                progress(&format!("{label}: increment {n}"), k, total)
            })
            .map_err(|e| explain(file, c, "transient rolling on the FE bodies", e))?;
            if !h.steady {
                eprintln!(
                    "warning: {}: rolling from rest at ξ = {} was not steady after {} increments (the last changed Fx, Fy by {} of μN); raise {} or {}",
                    file.path.display(),
                    Sig(c.xi),
                    h.states.len() - 1,
                    Sig(h.last_change),
                    file.at("fem.rolling", "max_increments"),
                    file.at("fem.rolling", "steady_tolerance")
                );
            }
            Some(h)
        } else {
            None
        };
        let transient_seconds = t.elapsed().as_secs_f64();
        let reactions =
            wheel_reactions(fe, &st).map_err(|e| anyhow!("{}: recovering the reactions: {e}", file.path.display()))?;
        runs.push(RollingRun {
            creepage: *c,
            friction: spec.friction,
            steady: st,
            halfspace,
            history,
            penalties,
            reactions,
            steady_seconds,
            transient_seconds,
        });
    }
    progress("rolling", total, total);
    Ok(runs)
}

/// The thesis' SIS unit, lbf/in³ \[Pa/m\].
pub const LBF_PER_CUBIC_INCH: f64 = LBF / (INCH * INCH * INCH);

/// What `--json` prints per creepage (SI).
#[derive(Debug, Serialize)]
pub struct CreepageOut {
    pub xi: f64,
    pub eta: f64,
    /// \[1/m\]
    pub phi: f64,
}

#[derive(Debug, Serialize)]
pub struct ForcesOut {
    pub fx: f64,
    pub fy: f64,
    pub mz: f64,
}

#[derive(Debug, Serialize)]
pub struct PenaltyOut {
    /// \[Pa/m\]
    pub stiffness_in_stick: f64,
    /// the same in the thesis' lbf/in³
    pub stiffness_in_stick_lbf_in3: f64,
    pub fx_steady: f64,
    pub fy_steady: f64,
    /// fx_steady over the exact-stick fx_steady
    pub ratio_to_exact: f64,
    /// k times the bodies' mean tangential self-compliance of a cell: how
    /// much stiffer the spring is than the bodies over one cell
    pub stiffness_ratio: f64,
    pub newton_iterations: usize,
}

#[derive(Debug, Serialize)]
pub struct RollingTimes {
    /// building the FE model (mesh, assembly, ordering, factorisation, condensation)
    pub build: f64,
    pub steady: f64,
    pub transient: f64,
}

/// One creepage in `--json`.
#[derive(Debug, Serialize)]
pub struct RollingOut {
    pub creepage: CreepageOut,
    pub fx_steady: f64,
    pub fy_steady: f64,
    pub mz_steady: f64,
    /// the normal load N \[N\]
    pub normal_load: f64,
    pub mu_n: f64,
    pub n_dof: usize,
    /// increments of the transient history (0 without it)
    pub increments: usize,
    /// the history met the steady tolerance
    pub transient_steady: Option<bool>,
    /// the half-space exact theory on the same grid and pressure
    pub halfspace: ForcesOut,
    /// Σ wheel support reactions (x, y, z) under the steady tractions \[N\]:
    /// −(Fx, Fy, N) (thesis eq. 4.3, 4.1)
    pub reaction_sum: [f64; 3],
    pub n_stick: usize,
    pub n_slip: usize,
    pub penalty: Vec<PenaltyOut>,
    pub time_s: RollingTimes,
    /// `[distance_rolled, fx, fy]` per increment \[m, N, N\]
    pub history: Vec<[f64; 3]>,
}

/// The bodies' mean tangential self-compliance of a contact cell \[m/Pa\].
fn mean_self_compliance(fe: &FeContact, p: &[f64]) -> f64 {
    let (mut s, mut n) = (0.0, 0usize);
    for (k, &pk) in p.iter().enumerate() {
        if pk > 0.0 {
            let b = fe.compliance.block(k, k);
            s += 0.5 * (b[1][1] + b[2][2]);
            n += 1;
        }
    }
    s / n.max(1) as f64
}

/// The `--json` records of the runs.
pub fn summary(fe: &FeContact, runs: &[RollingRun]) -> Vec<RollingOut> {
    let build = {
        let t = &fe.timings;
        t.mesh + t.assembly + t.ordering + t.factorisation + t.condensation
    };
    runs.iter()
        .map(|r| {
            let t = &r.steady.tangential;
            let mu_n = r.steady.normal.load * r.friction;
            let self_c = mean_self_compliance(fe, &r.steady.normal.pressure);
            RollingOut {
                creepage: CreepageOut {
                    xi: r.creepage.xi,
                    eta: r.creepage.eta,
                    phi: r.creepage.phi,
                },
                fx_steady: t.fx,
                fy_steady: t.fy,
                mz_steady: t.mz,
                normal_load: r.steady.normal.load,
                mu_n,
                n_dof: fe.n_dof(),
                increments: r.history.as_ref().map_or(0, |h| h.states.len() - 1),
                transient_steady: r.history.as_ref().map(|h| h.steady),
                halfspace: ForcesOut {
                    fx: r.halfspace.fx,
                    fy: r.halfspace.fy,
                    mz: r.halfspace.mz,
                },
                reaction_sum: r.reactions,
                n_stick: t.n_stick(),
                n_slip: t.n_slip(),
                penalty: r
                    .penalties
                    .iter()
                    .map(|p| PenaltyOut {
                        stiffness_in_stick: p.stiffness,
                        stiffness_in_stick_lbf_in3: p.stiffness / LBF_PER_CUBIC_INCH,
                        fx_steady: p.solution.tangential.fx,
                        fy_steady: p.solution.tangential.fy,
                        ratio_to_exact: if t.fx != 0.0 {
                            p.solution.tangential.fx / t.fx
                        } else {
                            0.0
                        },
                        stiffness_ratio: p.stiffness * self_c,
                        newton_iterations: p.solution.tangential.iterations,
                    })
                    .collect(),
                time_s: RollingTimes {
                    build,
                    steady: r.steady_seconds,
                    transient: r.transient_seconds,
                },
                history: r
                    .history
                    .iter()
                    .flat_map(|h| h.states.iter())
                    .map(|s| [s.distance, s.solution.tangential.fx, s.solution.tangential.fy])
                    .collect(),
            }
        })
        .collect()
}

/// The contact grid as quadrilaterals in the plane z = 0 (points and cells
/// in the grid's flat order).
fn grid_quads(g: &wheelrail_contact::exact::Grid) -> (Vec<[f64; 3]>, Vec<[usize; 4]>) {
    let (nx, ny) = (g.nx, g.ny);
    let mut points = Vec::with_capacity((nx + 1) * (ny + 1));
    for j in 0..=ny {
        for i in 0..=nx {
            points.push([g.x_min + i as f64 * g.dx, g.y_min + j as f64 * g.dy, 0.0]);
        }
    }
    let id = |i: usize, j: usize| i + (nx + 1) * j;
    let mut quads = Vec::with_capacity(g.len());
    for j in 0..ny {
        for i in 0..nx {
            quads.push([id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    (points, quads)
}

/// The contact surface of one state as a `.vtu`: pressure, traction,
/// |traction|, slip and the element state (0 exterior, 1 stick, 2 slip).
fn surface_vtu(g: &wheelrail_contact::exact::Grid, s: &CoupledSolution) -> Result<Vec<u8>> {
    let (points, quads) = grid_quads(g);
    let t = &s.tangential;
    let traction: Vec<[f64; 3]> = t.tx.iter().zip(&t.ty).map(|(&x, &y)| [x, y, 0.0]).collect();
    let magnitude: Vec<f64> = t.tx.iter().zip(&t.ty).map(|(x, y)| x.hypot(*y)).collect();
    let slip: Vec<[f64; 3]> = t.slip_x.iter().zip(&t.slip_y).map(|(&x, &y)| [x, y, 0.0]).collect();
    let state: Vec<f64> = t
        .state
        .iter()
        .map(|e| match e {
            ElementState::Exterior => 0.0,
            ElementState::Stick => 1.0,
            ElementState::Slip => 2.0,
        })
        .collect();
    let mut out = Vec::new();
    write_quads_vtu(
        &mut out,
        &points,
        &quads,
        &[
            Field::scalar("pressure", &s.normal.pressure),
            Field::vector("traction", &traction),
            Field::scalar("traction_magnitude", &magnitude),
            Field::vector("slip", &slip),
            Field::scalar("state_exterior0_stick1_slip2", &state),
        ],
    )
    .map_err(|e| anyhow!("writing the contact surface: {e}"))?;
    Ok(out)
}

/// True for the names of the rolling files (for replacing a rerun's set).
pub fn is_output_name(name: &str) -> bool {
    let stem = name.rsplit_once('.').map_or(name, |(s, _)| s);
    name == "rolling.csv"
        || name == "history.svg"
        || name == "penalty.svg"
        || name == "penalty.csv"
        || ["history_", "traction_", "surface_"].iter().any(|p| {
            stem.strip_prefix(p)
                .is_some_and(|r| r.chars().next().is_some_and(|c| c.is_ascii_digit()))
        })
}

/// The history plot (the thesis' Figures 23 and 24): Fx/μN against the
/// distance rolled, one line per creepage, with the steady FE and
/// half-space values as references.
pub fn history_svg(runs: &[RollingRun], title: &str) -> Result<Option<String>> {
    if runs.iter().all(|r| r.history.is_none()) {
        return Ok(None);
    }
    let mut series = Vec::new();
    for r in runs {
        let Some(h) = &r.history else { continue };
        let mu_n = r.friction * r.steady.normal.load;
        let pts: Vec<(f64, f64)> = h
            .states
            .iter()
            .map(|s| (s.distance * 1e3, s.solution.tangential.fx / mu_n))
            .collect();
        let end = pts.last().map_or(0.0, |p| p.0);
        series.push(Series::points(
            &format!("FE, rolling from rest, ξ = {}", Sig(r.creepage.xi)),
            pts,
        ));
        series.push(Series::reference(
            &format!("half-space exact, steady, ξ = {}", Sig(r.creepage.xi)),
            vec![(0.0, r.halfspace.fx / mu_n), (end, r.halfspace.fx / mu_n)],
        ));
    }
    let panel = Panel {
        title: "longitudinal creep force on the wheel against the distance rolled".into(),
        x_label: "distance rolled [mm]".into(),
        y_label: "Fx / μN".into(),
        series,
    };
    Ok(Some(stacked_svg(title, &[panel], 900, 420)?))
}

/// The penalty plot (the thesis' Table 1): Fx/μN against log₁₀ of the
/// stiffness in stick in lbf/in³, per creepage, with the exact-stick FE
/// value as a reference line; `thesis` adds the thesis' points.
pub fn penalty_svg(runs: &[RollingRun], title: &str, thesis: &[(f64, f64)]) -> Result<Option<String>> {
    if runs.iter().all(|r| r.penalties.is_empty()) {
        return Ok(None);
    }
    let mut series = Vec::new();
    let lg = |k: f64| (k / LBF_PER_CUBIC_INCH).log10();
    let (lo, hi) = runs
        .iter()
        .flat_map(|r| r.penalties.iter().map(|p| lg(p.stiffness)))
        .chain(thesis.iter().map(|t| t.0.log10()))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
    for r in runs.iter().filter(|r| !r.penalties.is_empty()) {
        let mu_n = r.friction * r.steady.normal.load;
        series.push(Series::points(
            &format!("FE with the penalty, ξ = {}", Sig(r.creepage.xi)),
            r.penalties
                .iter()
                .map(|p| (lg(p.stiffness), p.solution.tangential.fx.abs() / mu_n))
                .collect(),
        ));
        series.push(Series::reference(
            &format!("FE, exact stick (no penalty), ξ = {}", Sig(r.creepage.xi)),
            vec![
                (lo, r.steady.tangential.fx.abs() / mu_n),
                (hi, r.steady.tangential.fx.abs() / mu_n),
            ],
        ));
    }
    if !thesis.is_empty() {
        series.push(Series::points(
            "Moas 1987 Table 1 (ABAQUS interface elements)",
            thesis.iter().map(|&(k, f)| (k.log10(), f)).collect(),
        ));
    }
    let panel = Panel {
        title: "steady creep force against the penalty stiffness in stick".into(),
        x_label: "log₁₀ stiffness in stick [lbf/in³]".into(),
        y_label: "|Fx| / μN".into(),
        series,
    };
    Ok(Some(stacked_svg(title, &[panel], 900, 420)?))
}

/// The files of the rolling runs (beside the static ones of `fem`).
pub fn outputs(np: &NormalPatch, runs: &[RollingRun]) -> Result<Outputs> {
    let g = np.grid;
    let mut files = Outputs::default();
    let mut rows = Vec::new();
    for (k, r) in runs.iter().enumerate() {
        let t = &r.steady.tangential;
        rows.push(vec![
            (k + 1) as f64,
            r.creepage.xi,
            r.creepage.eta,
            r.creepage.phi,
            t.fx,
            t.fy,
            t.mz,
            r.halfspace.fx,
            r.halfspace.fy,
            r.halfspace.mz,
            r.friction * r.steady.normal.load,
            r.history.as_ref().map_or(0.0, |h| (h.states.len() - 1) as f64),
        ]);
        let mut patch = np.clone();
        patch.normal = r.steady.normal.clone();
        files.add(
            format!("traction_{}.svg", k + 1),
            contact::traction_svg(
                &patch,
                t,
                &format!(
                    "Steady traction on the finite-element bodies, ξ = {}, η = {}, φ = {} 1/m",
                    Sig(r.creepage.xi),
                    Sig(r.creepage.eta),
                    Sig(r.creepage.phi)
                ),
            )?,
        );
        match &r.history {
            Some(h) => {
                let mut hist = Vec::new();
                let mut steps = Vec::new();
                let names: Vec<String> = (0..h.states.len())
                    .map(|n| format!("surface_{}_{n:04}.vtu", k + 1))
                    .collect();
                for (n, s) in h.states.iter().enumerate() {
                    let ts = &s.solution.tangential;
                    hist.push(vec![
                        n as f64,
                        s.distance,
                        ts.fx,
                        ts.fy,
                        ts.mz,
                        ts.n_stick() as f64,
                        ts.n_slip() as f64,
                    ]);
                    files.add(names[n].clone(), surface_vtu(&g, &s.solution)?);
                    steps.push((s.distance, names[n].as_str()));
                }
                let mut pvd = Vec::new();
                write_pvd(&mut pvd, &steps).map_err(|e| anyhow!("writing the time series: {e}"))?;
                files.add(format!("surface_{}.pvd", k + 1), pvd);
                files.add(
                    format!("history_{}.csv", k + 1),
                    csv_string(
                        &["increment", "distance_m", "fx_n", "fy_n", "mz_nm", "n_stick", "n_slip"],
                        &hist,
                    )?,
                );
            }
            None => files.add(format!("surface_{}.vtu", k + 1), surface_vtu(&g, &r.steady)?),
        }
    }
    files.add(
        "rolling.csv",
        csv_string(
            &[
                "run",
                "xi",
                "eta",
                "phi_1_per_m",
                "fx_fe_n",
                "fy_fe_n",
                "mz_fe_nm",
                "fx_halfspace_n",
                "fy_halfspace_n",
                "mz_halfspace_nm",
                "mu_n_n",
                "increments",
            ],
            &rows,
        )?,
    );
    if let Some(svg) = history_svg(
        runs,
        "Rolling from rest on the finite-element bodies (the thesis' Figures 23–24)",
    )? {
        files.add("history.svg", svg);
    }
    if runs.iter().any(|r| !r.penalties.is_empty()) {
        let mut prow = Vec::new();
        for (k, r) in runs.iter().enumerate() {
            for p in &r.penalties {
                prow.push(vec![
                    (k + 1) as f64,
                    r.creepage.xi,
                    p.stiffness,
                    p.stiffness / LBF_PER_CUBIC_INCH,
                    p.solution.tangential.fx,
                    r.steady.tangential.fx,
                ]);
            }
        }
        files.add(
            "penalty.csv",
            csv_string(
                &[
                    "run",
                    "xi",
                    "sis_pa_per_m",
                    "sis_lbf_per_in3",
                    "fx_penalty_n",
                    "fx_exact_n",
                ],
                &prow,
            )?,
        );
        if let Some(svg) = penalty_svg(runs, "The thesis' penalty stiffness in stick against exact stick", &[])? {
            files.add("penalty.svg", svg);
        }
    }
    Ok(files)
}
