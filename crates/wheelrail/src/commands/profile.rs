//! `wheelrail profile FILE`: summary, canonical CSV and plot of one profile.

use crate::output::{csv_string, say, Outputs};
use crate::plot::{stacked_svg, Panel, Series};
use crate::CommonArgs;
use anyhow::{bail, Result};
use serde::Serialize;
use std::path::Path;
use wheelrail_core::fmt::Sig;
use wheelrail_profile::{Profile, ProfileKind};

/// Sampling step of the smoothed curve in outputs \[m\].
const STEP: f64 = 1e-4;

/// Arc length left out at each end when looking for the smallest radius \[m\].
const END_MARGIN: f64 = 2e-3;

/// What `--json` prints.
#[derive(Serialize)]
struct Summary {
    name: String,
    kind: Option<ProfileKind>,
    points: usize,
    /// parameter length of the smoothed curve \[m\]
    length: f64,
    s_min: f64,
    s_max: f64,
    z_min: f64,
    z_max: f64,
    /// smallest |radius of curvature| on the smoothed curve \[m\] (none for a straight profile)
    min_radius: Option<f64>,
    /// where that radius is, s \[m\] (none for a straight profile)
    min_radius_s: Option<f64>,
    smoothing: f64,
}

pub fn run(spec: &str, smoothing: f64, common: &CommonArgs) -> Result<()> {
    if !smoothing.is_finite() || smoothing < 0.0 {
        bail!(
            "--smoothing must be a finite length ≥ 0, got {smoothing} m",
            smoothing = Sig(smoothing)
        );
    }
    let points = crate::profiles::load_points(spec, Path::new("."))?;
    let profile = Profile::from_points(points, smoothing)?;
    let samples = profile.sample(STEP);
    let raw = profile.points();
    let (s_min, s_max) = profile.s_range();
    let (mut z_min, mut z_max) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut kmax = (0.0f64, 0.0f64);
    // The natural spline's end condition (zero curvature at the ends) bends the
    // curvature within about a millimetre of each end (docs/profiles.md), so
    // the smallest radius is sought away from the ends.
    let length = profile.length();
    let end_margin = END_MARGIN.min(0.25 * length);
    for p in &samples {
        z_min = z_min.min(p.z);
        z_max = z_max.max(p.z);
        if p.t >= end_margin && p.t <= length - end_margin && p.curvature.abs() > kmax.0 {
            kmax = (p.curvature.abs(), p.s);
        }
    }
    let summary = Summary {
        name: profile.name().to_string(),
        kind: profile.kind(),
        points: raw.s.len(),
        length: profile.length(),
        s_min,
        s_max,
        z_min,
        z_max,
        min_radius: (kmax.0 > 0.0).then(|| 1.0 / kmax.0),
        min_radius_s: (kmax.0 > 0.0).then_some(kmax.1),
        smoothing,
    };

    let mut out = Outputs::default();
    let written = {
        let dir = common.out_dir_with_extension(spec);
        let stem = Path::new(spec)
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "profile".into());
        let rows: Vec<Vec<f64>> = raw.s.iter().zip(&raw.z).map(|(s, z)| vec![*s, *z]).collect();
        out.add(format!("{stem}.points.csv"), csv_string(&["s_m", "z_m"], &rows)?);
        let rows: Vec<Vec<f64>> = samples
            .iter()
            .map(|p| vec![p.t, p.s, p.z, p.angle, p.curvature])
            .collect();
        crate::output::check_finite(&format!("{spec}: the summary"), &summary)?;
        crate::output::check_finite(
            &format!("{spec}: the spline samples (t, s, z, angle, curvature)"),
            &rows,
        )?;
        out.add(
            format!("{stem}.spline.csv"),
            csv_string(&["t_m", "s_m", "z_m", "angle_rad", "curvature_1_per_m"], &rows)?,
        );
        let shape = Panel {
            title: "profile in the canonical frame (s toward the field side, z up)".into(),
            x_label: "s [mm]".into(),
            y_label: "z [mm]".into(),
            series: vec![
                Series::line("smoothed", samples.iter().map(|p| (p.s * 1e3, p.z * 1e3)).collect()),
                Series::points(
                    "file points",
                    raw.s.iter().zip(&raw.z).map(|(s, z)| (s * 1e3, z * 1e3)).collect(),
                ),
            ],
        };
        let curv = Panel {
            title: "signed curvature (+ counter-clockwise along the profile)".into(),
            x_label: "s [mm]".into(),
            y_label: "curvature [1/m]".into(),
            series: vec![Series::line(
                "curvature",
                samples.iter().map(|p| (p.s * 1e3, p.curvature)).collect(),
            )],
        };
        out.add(
            format!("{stem}.svg"),
            stacked_svg(profile.name(), &[shape, curv], 900, 380)?,
        );
        out.write(&dir)?
    };
    if common.json {
        say(serde_json::to_string_pretty(&summary)?);
    } else {
        say(format!("profile      {}", summary.name));
        say(format!(
            "kind         {}",
            summary
                .kind
                .map(|k| format!("{k:?}").to_lowercase())
                .unwrap_or_else(|| "not declared".into())
        ));
        say(format!("points       {}", summary.points));
        say(format!("s range      {:.3} … {:.3} mm", 1e3 * s_min, 1e3 * s_max));
        say(format!("z range      {:.3} … {:.3} mm", 1e3 * z_min, 1e3 * z_max));
        match (summary.min_radius, summary.min_radius_s) {
            (Some(r), Some(s)) => say(format!("min radius   {:.3} mm at s = {:.3} mm", 1e3 * r, 1e3 * s)),
            _ => say("min radius   none (straight)"),
        }
        say(format!("smoothing    {} mm", smoothing * 1e3));
    }
    written.tell(common.json);
    Ok(())
}
