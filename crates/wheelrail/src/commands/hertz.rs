//! `wheelrail hertz CASE.toml`: exact Hertz contact and Kalker's linear creep coefficients.
//! The study is the library's (`wheelrail_case::hertz`); this file writes its files and text.

pub use wheelrail_case::hertz::*;

use crate::case::CaseFile;
use crate::output::{csv_string, say, Outputs};
use crate::plot::{panel_svg, Panel, Series};
use crate::CommonArgs;
use anyhow::Result;
use std::path::Path;
use wheelrail_contact::HertzSolution;

/// The elliptic pressure p0 √(1 − u²) along an axis of semi-axis `semi`
/// \[m, Pa\] as (position \[mm\], pressure \[MPa\]), at u = −cos(πk/200):
/// points crowd toward the edges ±semi, where the pressure falls with
/// infinite slope (uniform points left a vertical drop from 0.14 p0 to 0).
pub fn elliptic_profile(p0: f64, semi: f64) -> Vec<(f64, f64)> {
    let n = 200;
    (0..=n)
        .map(|k| {
            let u = -(std::f64::consts::PI * k as f64 / n as f64).cos();
            (u * semi * 1e3, p0 * (1.0 - u * u).max(0.0).sqrt() / 1e6)
        })
        .collect()
}

/// The elliptic pressure p = p0 √(1 − x²/a² − y²/b²) along both axes (Moas 1987, section 4.4).
pub fn pressure_panel(h: &HertzSolution) -> Panel {
    let along = |semi: f64| elliptic_profile(h.p0, semi);
    Panel {
        title: format!(
            "Hertz pressure: a = {:.4} mm, b = {:.4} mm, p0 = {:.1} MPa",
            h.a * 1e3,
            h.b * 1e3,
            h.p0 / 1e6
        ),
        x_label: "position along the axis [mm]".into(),
        y_label: "pressure [MPa]".into(),
        series: vec![
            Series::line("along x (rolling, y = 0)", along(h.a)),
            Series::line("along y (lateral, x = 0)", along(h.b)),
        ],
    }
}

pub fn run(path: &Path, common: &CommonArgs) -> Result<()> {
    let case = CaseFile::load(path)?;
    let out = study(&case)?;
    let written = {
        let dir = common.out_dir(&path.to_string_lossy());
        let h = &out.hertz;
        let k = &out.kalker;
        let mut files = Outputs::default();
        let header = [
            "a_m",
            "b_m",
            "c_m",
            "p0_pa",
            "approach_m",
            "tau_max_pa",
            "z_tau_max_m",
            "tau_oct_max_pa",
            "z_tau_oct_max_m",
            "e_star_pa",
            "g",
            "c11",
            "c22",
            "c23",
            "c33",
            "f11_n",
            "f12_nm",
            "f22_nm2",
            "f33_n",
        ];
        let row = vec![
            h.a,
            h.b,
            h.c,
            h.p0,
            h.approach,
            h.tau_max,
            h.z_tau_max,
            h.tau_oct_max,
            h.z_tau_oct_max,
            h.e_star,
            h.g,
            k.coefficients.c11,
            k.coefficients.c22,
            k.coefficients.c23,
            k.coefficients.c33.unwrap_or(f64::NAN),
            k.matrix.f11,
            k.matrix.f12,
            k.matrix.f22.unwrap_or(f64::NAN),
            k.matrix.f33,
        ];
        files.add("hertz.csv", csv_string(&header, &[row])?);
        files.add("hertz_pressure.svg", panel_svg(&pressure_panel(h), 800, 450)?);
        files.write(&dir)?
    };
    if common.json {
        say(serde_json::to_string_pretty(&out)?);
    } else {
        print_text(&out);
    }
    written.tell(common.json);
    Ok(())
}

fn print_text(o: &HertzOut) {
    let h = &o.hertz;
    let k = &o.kalker;
    if let Some(t) = &o.title {
        say(t);
    }
    say(format!(
        "A = {} 1/m, B = {} 1/m, N = {} N, E* = {} Pa",
        g(o.curvature_a),
        g(o.curvature_b),
        g(o.normal_load),
        g(h.e_star)
    ));
    say(format!("a        = {} m   (rolling direction)", g(h.a)));
    say(format!("b        = {} m   (lateral)", g(h.b)));
    say(format!("c = √ab  = {} m,  g = a/b = {:.6}", g(h.c), h.g));
    say(format!("p0       = {} Pa", g(h.p0)));
    say(format!("approach = {} m", g(h.approach)));
    say(format!(
        "tau_max  = {} Pa at depth {} m (in the wheel, body 1)",
        g(h.tau_max),
        g(h.z_tau_max)
    ));
    say(format!(
        "tau_oct  = {} Pa at depth {} m (in the wheel, body 1)",
        g(h.tau_oct_max),
        g(h.z_tau_oct_max)
    ));
    let c33 = k
        .coefficients
        .c33
        .map(|v| format!("{v:.4}"))
        .unwrap_or_else(|| "not available".into());
    say(format!(
        "Kalker (nu = {:.4}): C11 = {:.4}, C22 = {:.4}, C23 = {:.4}, C33 = {}",
        k.nu, k.coefficients.c11, k.coefficients.c22, k.coefficients.c23, c33
    ));
    let f22 = k
        .matrix
        .f22
        .map(|v| format!("{} N m²", g(v)))
        .unwrap_or_else(|| "not available".into());
    say(format!(
        "creep matrix (force on the wheel = −f·creepage): f11 = {} N, f12 = {} N m, f22 = {}, f33 = {} N",
        g(k.matrix.f11),
        g(k.matrix.f12),
        f22,
        g(k.matrix.f33)
    ));
    if k.coefficients.c33.is_none() {
        say("C33 and f22 have no source in our reference table; they will come from the exact half-space solver.");
    }
}

/// Six significant digits, with an exponent only where it helps.
fn g(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 || (0.1..1e6).contains(&a) {
        format!("{v:.6}")
    } else {
        format!("{v:.6e}")
    }
}
