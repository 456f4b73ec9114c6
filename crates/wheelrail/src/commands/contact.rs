//! `wheelrail contact CASE.toml`: one contact problem solved by Kalker's
//! exact half-space theory (boundary elements, `wheelrail_contact::exact`).
//!
//! The undeformed gap comes from `[hertz]` (the quadratic A x² + B y²), the
//! thesis' Example #2 bodies (`[contact.moas_example2]`) or two real
//! profiles at a lateral shift (`[wheelset]`, `[track]`, `[geometry]` and
//! `[contact.profiles]`, one reference plane per contact region of the
//! wheel). The normal problem is solved for the load (or the approach);
//! then, for `problem = "rolling"` or `"shift"`, the tangential problem on
//! that pressure. Outputs (docs/case-files.md, `[contact]`): `grid.csv`,
//! `pressure.svg`, `traction.svg` (tangential problems), and with `--json`
//! the totals: one object, or for the `profiles` gap an array with one
//! object per contact region.
//!
//! For the `profiles` gap, contact that reaches the cut between two contact
//! regions (their planes meet at the wheel arc-length midpoint between the
//! contact groups) is refused unless `[contact.profiles]
//! allow_joined_regions = true` (`wheelrail_contact::problem::regions`); shifts
//! outside `[geometry] shift_min … shift_max` are refused and shifts beyond
//! the flange-contact shift warned about; p_max/G above
//! [`PLAUSIBLE_PRESSURE_RATIO`] is warned about; files of this command's
//! output names left in the output folder are deleted before writing.
//!
//! The contact problem itself (the gap of each patch, the potential contact
//! area, the load sharing, the region cuts, the force target, the flange
//! onset) is the library's `wheelrail_contact::problem`; this command
//! validates the case into its options, calls it, names the case-file key
//! of each library error and prints the warnings.
//!
//! | module | holds |
//! |---|---|
//! The study (the case, the patches, the totals) is the library's
//! `wheelrail_case::contact`; here: `run` and `output` (`grid.csv`, the SVG heat maps).

mod output;

pub use output::{pressure_svg, traction_svg};
pub use wheelrail_case::contact::*;

use crate::case::CaseFile;
use crate::output::say;
use crate::CommonArgs;
use anyhow::Result;
use std::path::Path;

pub fn run(path: &Path, common: &CommonArgs) -> Result<()> {
    let file = CaseFile::load(path)?;
    let case = load_case(&file)?;
    let n_patches = match &case.gap {
        GapKind::Profiles { surfaces, .. } => surfaces.len(),
        _ => 1,
    };
    let bar = if case.nx * case.ny * n_patches >= PROGRESS_ELEMENTS {
        let b = indicatif::ProgressBar::new_spinner().with_message(format!(
            "solving {} patch(es) on {}×{} elements",
            n_patches, case.nx, case.ny
        ));
        b.enable_steady_tick(std::time::Duration::from_millis(120));
        b
    } else {
        indicatif::ProgressBar::hidden()
    };
    let (results, all) = solve_checked(&file, &case)?;
    bar.finish_and_clear();
    let mut files = output::outputs(&case, &results)?;
    // the maps of an earlier run with more patches go with the new set
    files.replacing(output::is_output_name);
    let dir = common.out_dir(&path.to_string_lossy());
    let written = files.write(&dir)?;
    if common.json {
        say(serde_json::to_string_pretty(&ContactJson::of(&case, &all))?);
        written.tell(true);
        return Ok(());
    }
    if let Some(t) = &case.title {
        say(t);
    }
    say(format!(
        "G = {:.4e} Pa, ν = {:.4} (combined; coupling K = {:.2e} dropped)",
        case.body.shear_modulus, case.body.poisson_ratio, case.body.coupling
    ));
    for t in &all {
        say(format!("{} ({} problem):", t.label, t.problem));
        say(format!(
            "  grid {}×{} over x [{:.4}, {:.4}] mm, y [{:.4}, {:.4}] mm; {} elements in contact",
            t.nx,
            t.ny,
            t.x_min * 1e3,
            t.x_max * 1e3,
            t.y_min * 1e3,
            t.y_max * 1e3,
            t.n_contact
        ));
        say(format!(
            "  N = {:.6e} N, approach = {:.6e} m, area = {:.6e} m², p_max = {:.6e} Pa, Hertz-equivalent semi-axes {:.4} × {:.4} mm",
            t.n,
            t.approach,
            t.area,
            t.p_max,
            t.a_moment * 1e3,
            t.b_moment * 1e3
        ));
        if t.problem != "normal" {
            say(format!(
                "  Fx = {:.6e} N, Fy = {:.6e} N, Mz = {:.6e} N·m on the wheel; |F|/(μN) = {:.4}; stick {} / slip {} elements",
                t.fx,
                t.fy,
                t.mz,
                t.fx.hypot(t.fy) / (t.friction.unwrap_or(1.0) * t.n).max(f64::MIN_POSITIVE),
                t.n_stick.unwrap_or(0),
                t.n_slip.unwrap_or(0)
            ));
        }
        say(format!(
            "  iterations: {} normal, {} tangential",
            t.iterations_normal, t.iterations_tangential
        ));
    }
    written.tell(false);
    Ok(())
}
