//! `wheelrail reproduce`: every thesis example the program can compute so
//! far, from built-in defaults, as an HTML report with plots and tables of
//! our numbers beside the thesis' and an exact reference.
//!
//! The built-in cases are the files in `examples/` (compiled in), so the
//! report and `wheelrail hertz examples/thesis_ex1_hertz.toml` agree.

use crate::case::CaseFile;
use crate::commands::{creep, geometry, hertz};
use crate::output::{say, Outputs, Written};
use crate::plot::{panel_svg, Series};
use crate::report::{self, Comparison, Report, Unit};
use crate::thesis;
use anyhow::{Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use serde::Serialize;
use std::path::{Path, PathBuf};
use wheelrail_contact::literature;
use wheelrail_core::fmt::Sig;
use wheelrail_core::units::{FOOT, INCH, PSI};
use wheelrail_geometry::{ContactTable, Jump};

const EX1_CASE: &str = include_str!("../../../../examples/thesis_ex1_hertz.toml");
const MBENCH_CASE: &str = include_str!("../../../../examples/mbench_s1002_uic60.toml");
const EX1_CREEP_CASE: &str = include_str!("../../../../examples/thesis_ex1_creep.toml");

/// What `--json` prints: every number the report shows, SI.
#[derive(Serialize)]
struct ReproduceOut<'a> {
    example1: hertz::HertzOut,
    example1_comparisons: Vec<Comparison>,
    mbench_geometry: GeometrySummary,
    mbench_comparisons: Vec<Comparison>,
    figure7: Vec<creep::Evaluation>,
    figure7_comparisons: Vec<Comparison>,
    exact: crate::commands::reproduce_exact::ExactOut,
    /// section 5.4: the two curving cases and the conclusions
    curving: crate::commands::reproduce_curving::CurvingOut,
    /// curving on Hertz ellipses and on the profiles' patches
    curving_patches: &'a crate::commands::reproduce_patches::PatchRuns,
    /// the creep table against the exact theory, and curving with it
    creep_table: TableOut<'a>,
    /// Examples #1 and #2 by finite elements (their `time_s` is wall-clock
    /// time while the report's other parts compute beside them: `wheelrail
    /// fem` on the example times them alone)
    finite_elements: [crate::commands::fem::FemOut; 2],
    /// Example #3 by finite elements, per creepage (`time_s` as above)
    finite_element_rolling: Vec<crate::commands::fem_rolling::RollingOut>,
}

/// The creep-table section's numbers: each sweep's abscissa and, per
/// model, Fx/(μN), Fy/(μN) and Mz over the full-slip spin moment (null
/// where a model gives none); the curving runs with their time per point.
#[derive(Serialize)]
struct TableOut<'a> {
    figure7: SweepOut<'a>,
    spin: SweepOut<'a>,
    curving: Vec<CurveRunOut<'a>>,
}

#[derive(Serialize)]
struct SweepOut<'a> {
    /// ξ of the Figure 7 sweep, φ [1/m] of the spin sweep
    abscissa: &'a [f64],
    models: Vec<SweepModelOut<'a>>,
}

#[derive(Serialize)]
struct SweepModelOut<'a> {
    model: &'a str,
    fx_over_mu_n: Vec<f64>,
    fy_over_mu_n: Vec<f64>,
    mz_over_full_slip: Vec<Option<f64>>,
}

#[derive(Serialize)]
struct CurveRunOut<'a> {
    model: &'a str,
    /// the CPU time of the sweep's thread per point (crate::clock; the
    /// wall clock where the platform has no thread clock)
    seconds_per_point: f64,
    points: &'a [crate::commands::curve::PointOut],
}

fn sweep_out(s: &crate::commands::reproduce_table::Sweep) -> SweepOut<'_> {
    SweepOut {
        abscissa: &s.x,
        models: s
            .models
            .iter()
            .map(|(name, v)| SweepModelOut {
                model: name,
                fx_over_mu_n: v.iter().map(|f| f[0]).collect(),
                fy_over_mu_n: v.iter().map(|f| f[1]).collect(),
                mz_over_full_slip: v.iter().map(|f| f[2].is_finite().then_some(f[2])).collect(),
            })
            .collect(),
    }
}

fn table_out(t: &crate::commands::reproduce_table::TableResults) -> TableOut<'_> {
    TableOut {
        figure7: sweep_out(&t.figure7),
        spin: sweep_out(&t.spin),
        curving: t
            .curving
            .iter()
            .map(|c| CurveRunOut {
                model: &c.model,
                seconds_per_point: c.seconds,
                points: &c.points,
            })
            .collect(),
    }
}

#[derive(Serialize)]
struct GeometrySummary {
    x_f_left: Option<f64>,
    x_f_right: Option<f64>,
    jumps: Vec<Jump>,
    conicity_amplitude: f64,
    equivalent_conicity: f64,
}

pub fn run(out: Option<PathBuf>, json: bool) -> Result<()> {
    let dir = out.unwrap_or_else(|| PathBuf::from("out/report"));
    // before a minute of work, not after it (write_report checks again)
    out_folder_usable(&dir)?;
    let steps = 10;
    let bar = ProgressBar::new(steps)
        .with_style(ProgressStyle::with_template("{spinner} [{pos}/{len}] {wide_msg}").expect("static template"));

    bar.set_message("Example #1: exact Hertz");
    let ex1_case = CaseFile::from_text(EX1_CASE, Path::new("examples/thesis_ex1_hertz.toml"))?;
    let ex1 = hertz::solve(&hertz::load_case(&ex1_case)?).context("Example #1")?;
    bar.inc(1);

    bar.set_message("Figure 2: S1002/UIC60 contact geometry");
    let mb_case = CaseFile::from_text(MBENCH_CASE, Path::new("examples/mbench_s1002_uic60.toml"))?;
    let mb_geometry = geometry::load_case(&mb_case)?;
    let mb_out = geometry::solve(&mb_geometry).context("S1002/UIC60 contact table")?;
    let table = mb_out.table;
    bar.inc(1);

    bar.set_message("Figure 7: creep-force saturation on the Example #1 contact");
    let f7_file = CaseFile::from_text(EX1_CREEP_CASE, Path::new("examples/thesis_ex1_creep.toml"))?;
    let f7_case = creep::load_case(&f7_file)?;
    let f7 = f7_case.evaluate().context("Figure 7 analogue")?;
    bar.inc(1);

    // The heavy parts are independent: they run side by side, on 2 cores in
    // about half the time of one after the other. The curving sweeps the
    // report times per point count their own thread's CPU time
    // (crate::clock), so running beside other work does not inflate them;
    // the fleet study, which runs in parallel and is timed by the wall
    // clock, runs after them, alone.
    let parts = Parts::new(&bar);
    let (exact, on_profiles, table_results, fem_results, fem_curving) = std::thread::scope(|s| {
        let patches = parts.spawn(s, "curving on the profiles' contact patches", || {
            crate::commands::reproduce_patches::profiles()
        });
        let table = parts.spawn(s, "the creep table against the exact theory; curving with it", || {
            crate::commands::reproduce_table::compute(&f7_case)
        });
        let fem = parts.spawn(s, "Examples #1, #2 and #3 by finite elements", || {
            crate::commands::reproduce_fem::compute()
        });
        let fem_curving = parts.spawn(s, "curving on finite-element creep forces", || {
            crate::commands::reproduce_fem::curving_compute()
        });
        let exact = parts.run("Kalker's exact theory: Figures 19, 21 and 7", || {
            crate::commands::reproduce_exact::compute(&f7_case)
        });
        Ok::<_, anyhow::Error>((
            exact?,
            joined(patches)?,
            joined(table)?,
            joined(fem)?,
            joined(fem_curving)?,
        ))
    })?;
    // on Hertz ellipses: the table section's exact run of the same case
    let exact_hertz = table_results
        .curving
        .first()
        .context("the creep table section's exact curving run")?;
    let patch_runs = crate::commands::reproduce_patches::compute(on_profiles, exact_hertz)
        .context("curving on Hertz ellipses, beside the profiles' contact patches")?;
    let fleet = parts.run(
        "a fleet study: wheel and rail profiles of data/profiles, radius sweeps",
        crate::commands::reproduce_fleet::compute,
    )?;

    bar.set_message("writing the report");
    let mut files = Outputs::default();
    let mut report = Report::default();
    let ex1_rows = example1_section(&ex1, &mut report, &mut files)?;
    let mb_rows = geometry_section(
        &table,
        mb_geometry.title.as_deref().unwrap_or("S1002/UIC60"),
        &mut report,
        &mut files,
    )?;
    let f7_rows = figure7_section(&f7_case, &f7, exact.table1_reference(), &mut report, &mut files)?;
    let exact_out = crate::commands::reproduce_exact::sections(&exact, &f7_case, &f7, &mut report, &mut files)?;
    crate::commands::reproduce_fem::section(&fem_results, &mut report, &mut files)
        .context("Examples #1 and #2 by finite elements")?;
    crate::commands::reproduce_fem::rolling_section(&fem_results, &mut report, &mut files)
        .context("Example #3 by finite elements")?;
    let curving =
        crate::commands::reproduce_curving::section(&mut report, &mut files).context("section 5.4, steady curving")?;
    crate::commands::reproduce_patches::section(&patch_runs, &mut report, &mut files)
        .context("curving on the profiles' contact patches")?;
    crate::commands::reproduce_table::section(&table_results, &mut report, &mut files)
        .context("the creep table against the exact theory")?;
    crate::commands::reproduce_fem::curving_section(&fem_curving, &table_results, &mut report, &mut files)
        .context("curving on finite-element creep forces")?;
    crate::commands::reproduce_fleet::section(&fleet, &mut report, &mut files).context("the fleet study")?;
    later_section(&mut report);
    let html = report.html(
        "wheelrail: the examples of Moas (1987), reproduced",
        "Every example of E. Moas, Investigation of the Finite Element Method for Computing Wheel/Rail Contact Forces in Steady Curving (M.S. thesis, Virginia Tech, 1987), that wheelrail can compute so far, regenerated from built-in defaults (the case files in examples/). SI inside; thesis units shown where the thesis uses them.",
    );
    files.add("index.html", html);
    let written = write_report(&files, &dir)?;
    bar.inc(1);
    bar.finish_and_clear();

    if json {
        let summary = GeometrySummary {
            x_f_left: table.x_f_left,
            x_f_right: table.x_f_right,
            jumps: table.jumps.clone(),
            conicity_amplitude: table.conicity_amplitude,
            equivalent_conicity: table.equivalent_conicity,
        };
        let o = ReproduceOut {
            example1: ex1,
            example1_comparisons: ex1_rows,
            mbench_geometry: summary,
            mbench_comparisons: mb_rows,
            figure7: f7,
            figure7_comparisons: f7_rows,
            exact: exact_out,
            curving,
            curving_patches: &patch_runs,
            creep_table: table_out(&table_results),
            finite_elements: crate::commands::reproduce_fem::summaries(&fem_results),
            finite_element_rolling: crate::commands::reproduce_fem::rolling_summary(&fem_results),
        };
        say(serde_json::to_string_pretty(&o)?);
    } else {
        say(format!("report: {}", dir.join("index.html").display()));
    }
    written.tell(json);
    Ok(())
}

/// The report's parts being computed, named on the progress bar while they
/// run; each that ends moves the bar on by one.
struct Parts<'b> {
    bar: &'b ProgressBar,
    running: std::sync::Mutex<Vec<&'static str>>,
}

impl<'b> Parts<'b> {
    fn new(bar: &'b ProgressBar) -> Self {
        Parts {
            bar,
            running: std::sync::Mutex::new(Vec::new()),
        }
    }

    fn show(&self, change: impl FnOnce(&mut Vec<&'static str>)) {
        let mut running = self.running.lock().unwrap_or_else(|e| e.into_inner());
        change(&mut running);
        self.bar.set_message(running.join("; "));
    }

    /// Runs `f` on this thread; an error names the part.
    fn run<T>(&self, name: &'static str, f: impl FnOnce() -> Result<T>) -> Result<T> {
        self.show(|r| r.push(name));
        let out = f().context(name);
        self.show(|r| r.retain(|n| *n != name));
        self.bar.inc(1);
        out
    }

    /// Runs `f` on a thread of its own (with a main thread's stack).
    fn spawn<'s, 'e, T: Send + 's>(
        &'s self,
        scope: &'s std::thread::Scope<'s, 'e>,
        name: &'static str,
        f: impl FnOnce() -> Result<T> + Send + 's,
    ) -> std::thread::ScopedJoinHandle<'s, Result<T>> {
        std::thread::Builder::new()
            .name(name.into())
            .stack_size(8 << 20)
            .spawn_scoped(scope, move || self.run(name, f))
            .expect("a thread for a part of the report")
    }
}

/// The result of a part run on its own thread; a panic there is resumed here.
fn joined<T>(h: std::thread::ScopedJoinHandle<'_, Result<T>>) -> Result<T> {
    h.join().unwrap_or_else(|panic| std::panic::resume_unwind(panic))
}

/// Writes the report's files into `dir` (created if missing), the whole
/// set or none; nothing else in `dir` is touched.
fn write_report(files: &Outputs, dir: &Path) -> Result<Written> {
    out_folder_usable(dir)?;
    files.write(dir)
}

fn out_folder_usable(dir: &Path) -> Result<()> {
    if dir.exists() && !dir.is_dir() {
        anyhow::bail!("--out {}: exists and is not a folder", dir.display());
    }
    Ok(())
}

fn example1_section(o: &hertz::HertzOut, report: &mut Report, files: &mut Outputs) -> Result<Vec<Comparison>> {
    let h = &o.hertz;
    let k = &o.kalker;
    report.heading("Example #1: Hertzian contact of two perpendicular cylinders (thesis §4.4)");
    report.para("R1 = 419.1 mm (16.5 in) in the rolling direction, R2' = 254 mm (10 in) laterally, the other radii infinite; P = 15.569 kN (3500 lbf); steel, E = 206.84 GPa (30e6 psi) and ν = 0.30, for both bodies. The thesis reads the Hertz factors k, c_b and c_σ off Boresi's graphs (Figure 5); wheelrail solves the eccentricity equation exactly with Carlson's elliptic integrals. The reference column is an independent mpmath quadrature of the defining Hertz integrals (data/reference/hertz_mpmath.py).");
    let src = "mpmath quadrature of the Hertz integrals (data/reference/hertz_mpmath.out)";
    let boussinesq = "Boussinesq superposition by quadrature (data/reference/hertz_axis_boussinesq.out)";
    let rows = vec![
        Comparison::new("a, semi-axis along x", Unit::MM_IN, h.a)
            .thesis(thesis::EX1_A_IN * INCH)
            .reference(literature::MOAS_EX1_MPMATH_A, src),
        Comparison::new("b, semi-axis along y", Unit::MM_IN, h.b)
            .thesis(thesis::EX1_B_IN * INCH)
            .reference(literature::MOAS_EX1_MPMATH_B, src),
        Comparison::new("σmax = p0", Unit::MPA_KSI, h.p0)
            .thesis(thesis::EX1_SIGMA_MAX_KSI * 1e3 * PSI)
            .reference(literature::MOAS_EX1_MPMATH_P0, src),
        Comparison::new("approach", Unit::MM_IN, h.approach).reference(literature::MOAS_EX1_MPMATH_APPROACH, src),
        Comparison::new(
            "Δ = (1/(A+B))·Σ(1−ν²)/E (eq. 2.6)",
            Unit::M3_PER_N_IN3_PER_LBF,
            delta_si(o),
        )
        .thesis(thesis::EX1_DELTA_IN3_PER_LB / Unit::M3_PER_N_IN3_PER_LBF.thesis_factor),
        Comparison::new("a/b", Unit::NONE, h.g)
            .thesis(thesis::EX1_A_IN / thesis::EX1_B_IN)
            .reference(
                literature::MOAS_EX1_MPMATH_A / literature::MOAS_EX1_MPMATH_B,
                "ratio of the rows above",
            ),
        Comparison::new("τmax", Unit::MPA_KSI, h.tau_max).reference(thesis::EX1_BOUSSINESQ_TAU_MAX_PA, boussinesq),
        Comparison::new("depth of τmax", Unit::MM_IN, h.z_tau_max)
            .reference(thesis::EX1_BOUSSINESQ_Z_TAU_MAX_M, boussinesq),
        Comparison::new("τoct max", Unit::MPA_KSI, h.tau_oct_max)
            .reference(thesis::EX1_BOUSSINESQ_TAU_OCT_PA, boussinesq),
    ];
    report.comparisons(&rows);
    if let (Some((q_ref, d_ref)), Some((q_th, d_th))) = (
        report::worst(&rows, Comparison::vs_reference),
        report::worst(&rows, Comparison::vs_thesis),
    ) {
        report.shows(&format!(
            "wheelrail's exact Hertz solution agrees with an independent quadrature of the Hertz integrals to a relative {} at worst ({q_ref}); the thesis' numbers, read off Boresi's graphs, differ from it by up to {} ({q_th}): the reading error of the graphs, not a difference of theory.",
            Sig(d_ref.abs()),
            report::percent(d_th),
        ));
    }
    report.para(&format!(
        "The thesis' a is 3 % high because its graph-read k = 0.70 stands for the exact b/a = {:.4}; b and σmax agree within the graphs' reading precision. Kalker's linear coefficients at g = a/b = {:.4}, ν = {:.2} (Kalker 1990, Table E.3, interpolated): C11 = {:.4}, C22 = {:.4}, C23 = {:.4}; C33 is not tabulated in our source and comes with the exact half-space solver. Creep-force matrix (eq. 2.12, force on the wheel = −f·creepage): f11 = c²GC22 = {:.4e} N, f12 = c³GC23 = {:.4e} N m, f33 = c²GC11 = {:.4e} N, with c = √(ab) = {:.4} mm and G = {:.2} GPa.",
        h.b / h.a, h.g, k.nu, k.coefficients.c11, k.coefficients.c22, k.coefficients.c23, k.matrix.f11, k.matrix.f12, k.matrix.f33, h.c * 1e3, k.g_modulus / 1e9
    ));
    // the pressure along both axes, ours and the ellipse of the thesis' graph-read values
    let mut panel = hertz::pressure_panel(h);
    panel.title = "Example #1: Hertz pressure along the axes, exact and from the thesis' graph-read a, b, σmax".into();
    let thesis_p0 = thesis::EX1_SIGMA_MAX_KSI * 1e3 * PSI / 1e6;
    let ellipse = |semi_in: f64| -> Vec<(f64, f64)> {
        (0..=40)
            .map(|i| {
                let u = -1.0 + i as f64 / 20.0;
                (u * semi_in * INCH * 1e3, thesis_p0 * (1.0 - u * u).max(0.0).sqrt())
            })
            .collect()
    };
    panel
        .series
        .push(Series::points("thesis values, along x", ellipse(thesis::EX1_A_IN)));
    panel
        .series
        .push(Series::points("thesis values, along y", ellipse(thesis::EX1_B_IN)));
    files.add("ex1_pressure.svg", panel_svg(&panel, 900, 500)?);
    report.figure("ex1_pressure.svg", "Example #1, Hertz pressure p = p0 √(1 − x²/a² − y²/b²) along the rolling (x) and lateral (y) axes: wheelrail's exact solution (lines) and the ellipse of the thesis' graph-read a, b, σmax (dots). Look at the x axis: the thesis' a is 3 % wide of the exact one.");
    Ok(rows)
}

/// The thesis' Δ of eq. 2.6 \[m³/N\]: (1/(A+B))·((1−ν₁²)/E₁ + (1−ν₂²)/E₂) = 1/((A+B)E*).
fn delta_si(o: &hertz::HertzOut) -> f64 {
    1.0 / ((o.curvature_a + o.curvature_b) * o.hertz.e_star)
}

fn geometry_section(
    table: &ContactTable,
    title: &str,
    report: &mut Report,
    files: &mut Outputs,
) -> Result<Vec<Comparison>> {
    report.heading("Contact geometry: roll angle and contact positions against lateral shift (thesis §2.1, Figure 2)");
    report.para("The thesis' pair (new CNA 33-inch wheel on new AREA 132-lb rail) is not available as profile data; wheelrail uses the Manchester contact benchmark pair instead: S1002 wheels on UIC60 rails (1:40 cant, already in the benchmark's rail file), gauge 1435 mm, flange-back distance 1360 mm, nominal radius 460 mm. Rigid wheelset on rigid rails in the vertical plane, no yaw. Positive shift is toward the left rail (docs/conventions.md).");
    files.add("fig2_geometry.svg", geometry::figure2_svg(table, title)?);
    let mut csv = Outputs::default();
    geometry::csv_files(table, &mut csv)?;
    for (name, contents) in csv.into_files() {
        files.add(name, contents);
    }
    report.figure("fig2_geometry.svg", "Analogue of the thesis' Figure 2 for S1002/UIC60: roll angle, contact positions on wheel and rail (profile coordinate s, positive toward the field side), contact angle and rolling-radius difference against lateral shift; one dot per contact point, so two-point contact shows two dots. Tables: geometry_rows.csv, geometry_contacts.csv.");
    let mm = 1e3;
    let mut rows = vec![
        Comparison::new(
            "flange-contact shift x_f, toward the left",
            Unit::MM,
            table.x_f_left.unwrap_or(f64::NAN),
        ),
        Comparison::new(
            "flange-contact shift x_f, toward the right",
            Unit::MM,
            table.x_f_right.unwrap_or(f64::NAN),
        ),
    ];
    let left_jumps: Vec<&Jump> = table.jumps.iter().filter(|j| j.shift > 0.0).collect();
    for (i, j) in left_jumps.iter().enumerate() {
        // the rough positions known for this pair beforehand, as a check by eye
        let expected = thesis::MBENCH_JUMPS_M
            .get(i)
            .map(|v| format!(" (expected near {:.2} mm)", v * mm))
            .unwrap_or_default();
        rows.push(Comparison::new(
            format!(
                "contact-point jump {} toward the left{}{}",
                i + 1,
                if j.flange { ", flange" } else { "" },
                expected
            ),
            Unit::MM,
            j.shift,
        ));
    }
    report.comparisons(&rows);
    let n_left = left_jumps.len();
    report.shows(&format!(
        "for S1002 on UIC60 flange contact begins at a lateral shift of {:.2} mm toward the left and {:.2} mm toward the right; before that the contact point jumps {n_left} times across the tread toward the left (table), the shifts where one contact point and its curvatures stop describing the contact and the curving solver must switch regime.",
        table.x_f_left.unwrap_or(f64::NAN) * mm,
        table.x_f_right.unwrap_or(f64::NAN).abs() * mm,
    ));
    let jump_rows: Vec<Vec<String>> = table
        .jumps
        .iter()
        .map(|j| {
            let (a, b) = geometry::outward(j);
            vec![
                format!("{:+.3}", j.shift * mm),
                geometry::side_name(j.side).to_string(),
                format!("{:.2} → {:.2}", a.0 * mm, b.0 * mm),
                format!("{:.2} → {:.2}", a.1 * mm, b.1 * mm),
                format!("{:.2} → {:.2}", a.2.to_degrees(), b.2.to_degrees()),
                if j.flange { "flange".into() } else { "tread".into() },
            ]
        })
        .collect();
    report.table(
        &[
            "shift y [mm]",
            "wheel",
            "s on the wheel [mm]",
            "s on the rail [mm]",
            "contact angle δ [°]",
            "kind",
        ],
        &jump_rows,
    );
    report.para(&format!(
        "Every jump of a contact point in ±{4:.0} mm is listed above; each row reads outward from the centred position (before → after, as the wheelset is pushed toward that side). The thesis' x_f = {1:.3} mm ({0:.4} ft) belongs to its CNA/AREA 132 pair and is not comparable with the S1002/UIC60 value. Equivalent conicity by harmonic linearisation at {2:.1} mm amplitude: {3:.4}.",
        thesis::XF_FT,
        thesis::XF_FT * FOOT * mm,
        table.conicity_amplitude * mm,
        table.equivalent_conicity,
        table.rows.last().map(|r| r.y * mm).unwrap_or(0.0)
    ));
    Ok(rows)
}

/// Figure 7 analogue: every creep model on the Example #1 contact, μ = 0.65,
/// ξ from 0 to 0.01, beside the thesis' finite-element values (Table 1);
/// at ξ = 0.001 each model against the exact theory (`exact_reference`:
/// its grid and F/(μN)).
fn figure7_section(
    case: &creep::CreepCase,
    evals: &[creep::Evaluation],
    exact_reference: (usize, f64),
    report: &mut Report,
    files: &mut Outputs,
) -> Result<Vec<Comparison>> {
    report.heading("Saturation of the creep-force models (thesis §2.3, Figure 7)");
    let p = &case.patch;
    let mu_n = case.friction * p.normal_load;
    report.para(&format!(
        "The Example #1 contact (a = {:.4} mm, b = {:.4} mm, N = {:.1} N (3500 lbf), steel E = 206.84 GPa (30e6 psi), ν = 0.3) rolling with longitudinal creepage ξ = 0 … 0.01 at μ = {} (μN = {:.1} N). Kalker's coefficients at a/b = {:.4}: C11 = {:.4}, C22 = {:.4}, C23 = {:.4}. The thesis' Figure 7 (after Davila 1986) shows the models for a contact it does not specify; here the comparison is drawn for the thesis' own Example #1 contact, the one its rolling finite-element runs used (Example #3). Abscissa: the normalised creepage c²GC11 ξ/(μN), the linear theory's force over μN, so the linear theory is the diagonal and the heuristic law saturates at 3. FASTSIM on a {}×{} grid.",
        p.a * 1e3,
        p.b * 1e3,
        p.normal_load,
        case.friction,
        mu_n,
        p.a / p.b,
        p.kalker.c11,
        p.kalker.c22,
        p.kalker.c23,
        case.fastsim.grid.nx,
        case.fastsim.grid.ny,
    ));
    let title = "Creep-force saturation, Example #1 contact, μ = 0.65: −Fx/(μN) against the normalised creepage (thesis Figure 7)";
    files.add(
        "figure7_creep_saturation.svg",
        panel_svg(&creep::saturation_panel(evals, case, title), 900, 600)?,
    );
    report.figure(
        "figure7_creep_saturation.svg",
        "Analogue of the thesis' Figure 7: normalised longitudinal creep force of the four models against the normalised creepage. The linear theory is the diagonal; the saturating models part from it once the contact slips, near 0.3 on the abscissa, and reach Coulomb's limit 1.",
    );
    if let Some(field) = case.traction_map()? {
        let c = case.map_creepage;
        files.add(
            "figure7_fastsim_traction.svg",
            crate::plot::traction_map_svg(
                &field,
                p.a,
                p.b,
                &format!("FASTSIM traction at ξ = {}, μ = {}", c.xi, case.friction),
            )?,
        );
        report.figure(
            "figure7_fastsim_traction.svg",
            "FASTSIM tangential traction |τ| at partial slip; the adhesion region (black outline) lies at the leading edge (x = +a), slip at the trailing edge.",
        );
    }
    // the models at the thesis' small creepage ξ = 0.001 (Table 1)
    let xi = thesis::TABLE1_CREEPAGE;
    let single = |model: &str| -> Result<f64> {
        let m = case
            .models
            .iter()
            .find(|m| m.name() == model)
            .with_context(|| format!("model {model} missing from the Figure 7 case"))?;
        let input = wheelrail_contact::creep::CreepInput::ellipse(
            case.patch,
            case.friction,
            wheelrail_contact::creep::Creepage::new(xi, 0.0, 0.0),
        );
        Ok(-m.forces(&input)?.fx / mu_n)
    };
    let linear = single("linear")?;
    // the reference: Kalker's exact theory on its finest grid (the exact-theory section)
    let (grid, exact_value) = exact_reference;
    let source = format!("Kalker's exact theory, {grid}×{grid} elements (section \"The creep-force models against Kalker's exact theory\")");
    let mut rows = Vec::new();
    for name in ["linear", "heuristic", "fastsim", "polach"] {
        rows.push(
            Comparison::new(format!("F/(μN) at ξ = {xi}: {name}"), Unit::NONE, single(name)?)
                .reference(exact_value, source.clone()),
        );
    }
    report.comparisons(&rows);
    let vs: Vec<String> = rows
        .iter()
        .zip(["linear", "heuristic", "FASTSIM", "Polach"])
        .filter_map(|(r, name)| r.vs_reference().map(|d| format!("{name} {}", report::percent(d))))
        .collect();
    report.shows(&format!(
        "all models start on the linear theory and saturate at μN; in between they differ. At the thesis' small creepage ξ = {xi} they differ from Kalker's exact theory by: {}.",
        vs.join(", ")
    ));
    // the thesis' finite-element values as context: a different model, not a reproduction
    let mut table = Vec::new();
    for (sis, value) in thesis::TABLE1_FE_NORMALISED {
        table.push(vec![
            format!("thesis' ABAQUS model, stiffness in stick {sis:e} (Table 1)"),
            format!("{value:.4}"),
        ]);
    }
    table.push(vec![
        "thesis' ABAQUS model, stiffness in stick 5e8".into(),
        "no convergence".into(),
    ]);
    for name in ["linear", "heuristic", "fastsim", "polach"] {
        table.push(vec![format!("wheelrail {name}"), format!("{:.4}", single(name)?)]);
    }
    table.push(vec![
        format!("wheelrail exact theory, {grid}×{grid} elements"),
        format!("{exact_value:.4}"),
    ]);
    report.table(&["model at ξ = 0.001", "F/(μN)"], &table);
    report.para(&format!(
        "At ξ = {xi} the linear theory gives F/(μN) = {linear:.4}, {:.0} % above the exact theory's {exact_value:.4}: at this creepage the contact is already in partial slip, which the linear theory ignores; the saturating models lie within a few per cent of the exact value. The thesis' finite-element model reached 0.0371 and 0.2500 for stiffness in stick 1e7 and 1e8 and did not converge above: the penalty compliance in stick made it too soft. (The thesis calls these \"normalized creep force\" without defining the normalisation; F/(μN) is our reading, and the linear value they are measured against is what its text calls \"the creep force predicted by Kalker's theory\".) wheelrail's finite-element bodies with exact stick land on the exact theory instead (section \"Example #3 by finite elements\").",
        100.0 * (linear / exact_value - 1.0)
    ));
    Ok(rows)
}

fn later_section(report: &mut Report) {
    report.heading("Not yet reproduced");
    report.list(&[
        "The thesis' own finite-element results of Examples #1 to #3 (Figures 19, 21, 23, 24) and CONWHEEL's Example #2 solution are not available as numbers (only Table 1 is), so those figures compare ours with exact Hertz and the half-space only.".into(),
        "Finite-element creep forces inside the curving solution (the thesis' §6.1 end state) come through a table of the FE model over Hertz ellipses (its section above), not from FE bodies of the profiles at each lateral shift.".into(),
        "Steady curving, thesis §5.4, Figures 27–32: the thesis' profile pair (CNA 33-inch wheel on AREA 132-lb rail) is not available, so the curves above (a substitute North American pair) compare in their trends, not their numbers; case 1 runs on R = 762 m (2500 ft), an input changed on purpose, because our pair flanges on the thesis' 349 m (1145 ft).".into(),
    ]);
}
