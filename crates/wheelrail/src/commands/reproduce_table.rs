//! `wheelrail reproduce`, beyond the thesis: the shipped creep table
//! (`table`, docs/contact.md §12) against Kalker's exact theory on the
//! same 32 × 32 grid, beside FASTSIM and Polach, on the Figure 7 sweep
//! and on a spin sweep of the Example #1 contact; and steady curving of
//! the S1002/UIC60 radius sweep with `table`, `exact` and `heuristic`.

use crate::case::CaseFile;
use crate::clock::{duration, ThreadClock};
use crate::commands::creep;
use crate::commands::curve::{self, PointOut};
use crate::commands::reproduce_patches::{curve_of, wheel_sum};
use crate::output::Outputs;
use crate::plot::{stacked_svg, Panel, Series};
use crate::report::Report;
use anyhow::{Context, Result};
use std::path::PathBuf;
use wheelrail_contact::creep::table::build::{validate, ModelSource, Quiet, Validation};
use wheelrail_contact::creep::table::{param::spin_scale, shipped};
use wheelrail_contact::creep::{CreepInput, CreepModel, Creepage, ExactSpec, Fastsim, ModelSpec, Polach, Table};
use wheelrail_contact::exact::model::{Exact, ExactGrid};
use wheelrail_geometry::Side;

/// Points of each creep sweep.
const POINTS: usize = 41;
/// The spin sweep's end [1/m] (normalised spin G c³ φ/(μN) ≈ 10 on the Example #1 contact).
const SPIN_MAX: f64 = 40.0;
/// The grid of the exact theory: the table's own.
const GRID: usize = 32;
/// Random off-grid points of the report's own check of the table.
const VALIDATION_POINTS: usize = 150;

const CURVE_CASE: &str = include_str!("../../../../examples/mbench_curving_profiles.toml");
pub const CURVE_NAME: &str = "mbench_curving_profiles.toml";

/// One sweep: per model, (abscissa, Fx/μN, Fy/μN, Mz/(μN c m_fs)).
pub struct Sweep {
    pub x: Vec<f64>,
    pub models: Vec<(String, Vec<[f64; 3]>)>,
}

/// One curving run.
pub struct CurveRun {
    pub model: String,
    /// the model it ran with
    pub spec: ModelSpec,
    pub points: Vec<PointOut>,
    /// per point, by [`ThreadClock`]
    pub seconds: f64,
}

/// Everything the section draws.
pub struct TableResults {
    /// the table against the exact theory at random off-grid points
    pub validation: Validation,
    pub figure7: Sweep,
    pub spin: Sweep,
    pub curving: Vec<CurveRun>,
}

fn models() -> Vec<(String, Box<dyn CreepModel>)> {
    vec![
        (
            format!("exact {GRID}×{GRID}"),
            Box::new(Exact {
                grid: ExactGrid { nx: GRID, ny: GRID },
                ..Exact::default()
            }) as Box<dyn CreepModel>,
        ),
        ("table".into(), Box::new(Table::new(shipped()))),
        ("fastsim 50×50".into(), Box::new(Fastsim::default())),
        ("polach".into(), Box::new(Polach::default())),
    ]
}

fn sweep(case: &creep::CreepCase, x: Vec<f64>, creepage: impl Fn(f64) -> Creepage) -> Result<Sweep> {
    let p = case.patch;
    let mu_n = case.friction * p.normal_load;
    let m_scale = mu_n * p.c() * spin_scale(p.a / p.b);
    let mut out = Vec::new();
    for (name, m) in models() {
        let mut v = Vec::new();
        for &xi in &x {
            let f = m
                .forces(&CreepInput::ellipse(p, case.friction, creepage(xi)))
                .with_context(|| format!("{name} at {:?}", creepage(xi)))?;
            v.push([f.fx / mu_n, f.fy / mu_n, f.mz.map(|m| m / m_scale).unwrap_or(f64::NAN)]);
        }
        out.push((name, v));
    }
    Ok(Sweep { x, models: out })
}

/// The case file of the S1002/UIC60 radius sweep of the curving runs.
pub fn curve_file() -> Result<CaseFile> {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples")
        .join(CURVE_NAME);
    CaseFile::from_text(CURVE_CASE, &path)
}

/// One curving sweep of `file` on Hertz ellipses with the model `spec`,
/// timed per point by the CPU time of this thread ([`ThreadClock`]: the
/// sweep runs on one thread, and `reproduce` runs other parts beside it).
pub fn curve_run(file: &CaseFile, case_name: &str, name: &str, spec: ModelSpec) -> Result<CurveRun> {
    let mut case = curve::load_case(file)?;
    case.curving.profile_patches = false;
    case.curving.model = spec.clone();
    let prepared = case.prepare().with_context(|| format!("examples/{case_name}"))?;
    let t = ThreadClock::start();
    let points: Vec<PointOut> = curve::solve_all(&case, &prepared, &mut |_| {})
        .iter()
        .map(|(op, r)| curve::point_out(op, r))
        .collect();
    Ok(CurveRun {
        model: name.into(),
        spec,
        seconds: t.seconds() / points.len().max(1) as f64,
        points,
    })
}

/// Solves the sweeps; `f7` is the Figure 7 creep case (Example #1 contact, μ = 0.65).
pub fn compute(f7: &creep::CreepCase) -> Result<TableResults> {
    let (from, to) = f7.sweep.map(|s| (s.from, s.to)).unwrap_or((0.0, 0.01));
    let xs: Vec<f64> = (0..POINTS)
        .map(|k| from + (to - from) * k as f64 / (POINTS - 1) as f64)
        .collect();
    let figure7 = sweep(f7, xs, |xi| Creepage::new(xi, 0.0, 0.0))?;
    let exact_source = ModelSource {
        spec: ModelSpec::Exact(ExactSpec {
            grid: ExactGrid { nx: GRID, ny: GRID },
            ..ExactSpec::default()
        }),
    };
    let validation = validate(&shipped(), &exact_source, VALIDATION_POINTS, 11, &Quiet)
        .map_err(|e| anyhow::anyhow!("the shipped table against the exact theory: {e}"))?;
    // denser where Fy from spin peaks (φ ≈ 2 1/m here)
    let phis: Vec<f64> = (0..POINTS)
        .map(|k| SPIN_MAX * (k as f64 / (POINTS - 1) as f64).powi(2))
        .collect();
    let spin = sweep(f7, phis, |phi| Creepage::new(0.0, 0.0, phi))?;
    let file = curve_file()?;
    let mut curving = Vec::new();
    for (name, spec) in [
        (
            "exact 32×32",
            ModelSpec::Exact(ExactSpec {
                grid: ExactGrid { nx: GRID, ny: GRID },
                ..ExactSpec::default()
            }),
        ),
        ("table", ModelSpec::Table(Table::new(shipped()))),
        ("heuristic", ModelSpec::Heuristic),
    ] {
        curving.push(curve_run(&file, CURVE_NAME, name, spec)?);
    }
    Ok(TableResults {
        validation,
        figure7,
        spin,
        curving,
    })
}

/// Each model's error against the exact theory (the first model, drawn as
/// its zero line so every model keeps its colour of the value panels).
fn err_series(s: &Sweep, k: usize, sign: f64, scale_x: f64) -> Vec<Series> {
    let exact = &s.models[0].1;
    s.models
        .iter()
        .enumerate()
        .filter(|(_, (_, v))| v.iter().all(|f| f[k].is_finite()))
        .map(|(i, (name, v))| {
            let pts: Vec<(f64, f64)> =
                s.x.iter()
                    .zip(v.iter().zip(exact))
                    .map(|(&x, (a, b))| (x * scale_x, 100.0 * sign * (a[k] - b[k])))
                    .collect();
            if i == 0 {
                Series::points(&format!("{name} (the reference)"), pts)
            } else {
                Series::line(name, pts)
            }
        })
        .collect()
}

fn value_series(s: &Sweep, k: usize, sign: f64, scale_x: f64) -> Vec<Series> {
    s.models
        .iter()
        .enumerate()
        .filter(|(_, (_, v))| v.iter().all(|f| f[k].is_finite()))
        .map(|(i, (name, v))| {
            let pts = s.x.iter().zip(v).map(|(&x, f)| (x * scale_x, sign * f[k])).collect();
            if i == 0 {
                Series::points(name, pts)
            } else {
                Series::line(name, pts)
            }
        })
        .collect()
}

fn worst(s: &Sweep, model: usize, k: usize) -> f64 {
    s.models[model]
        .1
        .iter()
        .zip(&s.models[0].1)
        .map(|(a, b)| (a[k] - b[k]).abs())
        .fold(0.0, f64::max)
}

/// The report section.
pub fn section(r: &TableResults, report: &mut Report, files: &mut Outputs) -> Result<()> {
    let t = shipped();
    report.heading("Beyond the thesis: a creep table with the exact theory's accuracy");
    report.para(&format!(
        "The `table` creep model interpolates a table of Kalker's exact theory ({}) over the axis ratio a/b = {:.2} … {:.0}, ν = {:?} and the creepage's magnitude and direction, normalised so that it holds for any size, load, modulus and μ (docs/contact.md §12). Checked here against the exact theory on the same grid, {} (seeded random a/b, ν, creepage magnitude and direction). Below: the table beside FASTSIM and Polach on the Example #1 contact of the Figure 7 plot (μ = 0.65).",
        t.provenance.options,
        t.ratio_range().0,
        t.ratio_range().1,
        t.poisson,
        crate::commands::table::validation_text(&r.validation),
    ));
    let v = &r.validation;
    // each model's largest error against the exact theory along the two sweeps below, % of μN
    let sweep_err = |name: &str| -> f64 {
        [(&r.figure7, 0), (&r.spin, 1)]
            .iter()
            .filter_map(|(s, k)| {
                let exact = &s.models.first()?.1;
                let (_, m) = s.models.iter().find(|(n, _)| n.starts_with(name))?;
                Some(
                    m.iter()
                        .zip(exact)
                        .map(|(a, b)| 100.0 * (a[*k] - b[*k]).abs())
                        .fold(0.0, f64::max),
                )
            })
            .fold(0.0, f64::max)
    };
    let worst_point = v.max.iter().copied().fold(0.0, f64::max);
    let p95 = v.p95.iter().copied().fold(0.0, f64::max);
    report.shows(&format!(
        "an interpolated table gives the exact theory's creep forces at a fast model's cost: its largest error at the random points is {:.1} % (95 % of them within {:.1} %; per force above), and along the two sweeps below it is off by at most {:.1} % of μN where FASTSIM is off by {:.1} % and Polach by {:.1} %. It is not yet within 1 % everywhere.",
        100.0 * worst_point,
        100.0 * p95,
        sweep_err("table"),
        sweep_err("fastsim"),
        sweep_err("polach"),
    ));
    let f7 = &r.figure7;
    files.add(
        "table_figure7.svg",
        stacked_svg(
            "Figure 7 analogue with the creep table: pure longitudinal creepage, Example #1 contact",
            &[
                Panel {
                    title: "−Fx/(μN)".into(),
                    x_label: "ξ [‰]".into(),
                    y_label: "−Fx/(μN)".into(),
                    series: value_series(f7, 0, -1.0, 1e3),
                },
                Panel {
                    title: "error against the exact theory on 32 × 32 elements".into(),
                    x_label: "ξ [‰]".into(),
                    y_label: "Δ(−Fx) [% of μN]".into(),
                    series: err_series(f7, 0, -1.0, 1e3),
                },
            ],
            900,
            320,
        )?,
    );
    report.figure("table_figure7.svg", "Top: −Fx/(μN) against ξ for the exact theory (dots), the table, FASTSIM and Polach. Bottom: each model's error against the exact theory in % of μN.");
    let sp = &r.spin;
    files.add(
        "table_spin.svg",
        stacked_svg(
            "Pure spin on the Example #1 contact: the creep table, FASTSIM and Polach against the exact theory",
            &[
                Panel {
                    title: "lateral force from spin".into(),
                    x_label: "φ [1/m]".into(),
                    y_label: "−Fy/(μN)".into(),
                    series: value_series(sp, 1, -1.0, 1.0),
                },
                Panel {
                    title: "error in Fy against the exact theory".into(),
                    x_label: "φ [1/m]".into(),
                    y_label: "Δ(−Fy) [% of μN]".into(),
                    series: err_series(sp, 1, -1.0, 1.0),
                },
                Panel {
                    title: "spin moment (Polach gives none)".into(),
                    x_label: "φ [1/m]".into(),
                    y_label: "−Mz / full-slip spin moment".into(),
                    series: value_series(sp, 2, -1.0, 1.0),
                },
                Panel {
                    title: "error in Mz against the exact theory".into(),
                    x_label: "φ [1/m]".into(),
                    y_label: "Δ(−Mz) [% of full slip]".into(),
                    series: err_series(sp, 2, -1.0, 1.0),
                },
            ],
            900,
            260,
        )?,
    );
    report.figure("table_spin.svg", "Pure spin φ = 0 … 40 1/m (normalised spin G c³ φ/(μN) = 0 … 10): Fy and Mz of each model and their errors against the exact theory; Mz is divided by the full-slip moment of pure spin, μ ∫ p r dA.");
    let mut rows = Vec::new();
    for (i, (name, _)) in f7.models.iter().enumerate().skip(1) {
        let mz = worst(sp, i, 2);
        rows.push(vec![
            name.clone(),
            format!("{:.2}", 100.0 * worst(f7, i, 0)),
            format!("{:.2}", 100.0 * worst(sp, i, 1)),
            if mz.is_finite() {
                format!("{:.2}", 100.0 * mz)
            } else {
                "no Mz".into()
            },
        ]);
    }
    report.table(
        &[
            "model",
            "largest |ΔFx|, ξ sweep [% μN]",
            "largest |ΔFy|, spin sweep [% μN]",
            "largest |ΔMz|, spin sweep [% full slip]",
        ],
        &rows,
    );
    // curving
    report.para(&format!("Steady curving with the table: the free S1002/UIC60 wheelset of the section above (axle load 137.8 kN, μ = 0.3, V = 20 m/s, radius 3000 → 150 m) on Hertz ellipses with the exact theory on 32 × 32 elements, the table built from it, and the thesis' heuristic law. Time per point ({} on this machine, release build): {}.",
        ThreadClock::KIND,
        r.curving.iter().map(|c| format!("{} {}", c.model, duration(c.seconds))).collect::<Vec<_>>().join(", ")));
    let label = "curvature 1000/R [1/km]";
    let panel = |title: &str, y: &str, q: &dyn Fn(&PointOut) -> f64| Panel {
        title: title.into(),
        x_label: label.into(),
        y_label: y.into(),
        series: r
            .curving
            .iter()
            .enumerate()
            .map(|(i, run)| {
                if i == 0 {
                    Series::points(&run.model, curve_of(&run.points, q))
                } else {
                    Series::line(&run.model, curve_of(&run.points, q))
                }
            })
            .collect(),
    };
    let x_mm = |p: &PointOut| p.x.unwrap_or(f64::NAN) * 1e3;
    let yaw = |p: &PointOut| p.yaw.unwrap_or(f64::NAN) * 1e3;
    let fy_l = |p: &PointOut| wheel_sum(p, Side::Left, |c| c.fy) * 1e-3;
    let fy_r = |p: &PointOut| wheel_sum(p, Side::Right, |c| c.fy) * 1e-3;
    let mz_l = |p: &PointOut| wheel_sum(p, Side::Left, |c| c.mz);
    files.add(
        "curving_table.svg",
        stacked_svg(
            "Curving with the creep table against the exact theory and the heuristic law",
            &[
                panel("lateral shift x", "x [mm]", &x_mm),
                panel("yaw θ", "θ [mrad]", &yaw),
                panel("left (outer) wheel: lateral creep force Fy", "Fy [kN]", &fy_l),
                panel("right (inner) wheel: lateral creep force Fy", "Fy [kN]", &fy_r),
                panel("left (outer) wheel: spin moment Mz", "Mz [N·m]", &mz_l),
            ],
            900,
            240,
        )?,
    );
    report.figure("curving_table.svg", "Lateral shift, yaw, and the outer and inner wheels' lateral creep force and the outer wheel's spin moment (summed over its contacts) against the curvature: exact theory (dots), table, heuristic.");
    let (exact, table) = (&r.curving[0], &r.curving[1]);
    let mut rows = Vec::new();
    for (e, tb) in exact.points.iter().zip(&table.points) {
        let (Some(rad), true, true) = (e.radius, e.converged, tb.converged) else {
            continue;
        };
        let d = |a: Option<f64>, b: Option<f64>| match (a, b) {
            (Some(a), Some(b)) if b.abs() > 0.0 => format!("{:+.2}", 100.0 * (a / b - 1.0)),
            _ => "".into(),
        };
        let max_n = e.contacts.iter().map(|c| c.n).fold(0.0, f64::max);
        let dn = tb
            .contacts
            .iter()
            .zip(&e.contacts)
            .map(|(a, b)| (a.n - b.n).abs())
            .fold(0.0, f64::max);
        let dfy = tb
            .contacts
            .iter()
            .zip(&e.contacts)
            .map(|(a, b)| (a.fy - b.fy).abs().max((a.fx - b.fx).abs()))
            .fold(0.0, f64::max);
        rows.push(vec![
            format!("{rad:.0}"),
            e.regime.clone().unwrap_or_default(),
            format!("{:.3}", e.x.unwrap_or(f64::NAN) * 1e3),
            d(tb.x, e.x),
            d(tb.yaw, e.yaw),
            format!("{:.3}", 100.0 * dn / max_n.max(1e-300)),
            format!("{:.3}", 100.0 * dfy / (0.3 * max_n.max(1e-300))),
        ]);
    }
    report.table(
        &[
            "R [m]",
            "regime (exact)",
            "x exact [mm]",
            "x table vs exact [%]",
            "θ table vs exact [%]",
            "largest |ΔN| [% of largest N]",
            "largest |ΔFx|, |ΔFy| [% of μ·largest N]",
        ],
        &rows,
    );
    Ok(())
}
