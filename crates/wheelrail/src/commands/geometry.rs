//! `wheelrail geometry CASE.toml`: the rigid contact-geometry table (WHRAIL).
//! The study is the library's (`wheelrail_case::geometry`); this file writes its files and text.

pub use wheelrail_case::geometry::*;

use crate::case::CaseFile;
use crate::output::{csv_string, say, Outputs};
use crate::plot::{stacked_svg, Panel, Series};
use crate::CommonArgs;
use anyhow::Result;
use std::path::Path;
use wheelrail_geometry::{ContactTable, Fit, Side};

/// One CSV line per shift (primary contacts) and one per contact point.
pub fn csv_files(table: &ContactTable, files: &mut Outputs) -> Result<()> {
    let mut rows = Vec::new();
    let mut contacts = Vec::new();
    for row in &table.rows {
        let (l, r) = (row.primary(Side::Left), row.primary(Side::Right));
        rows.push(vec![
            row.y,
            row.roll,
            row.dz,
            row.delta_r,
            l.y_wheel,
            l.y_rail,
            l.delta,
            l.r,
            r.y_wheel,
            r.y_rail,
            r.delta,
            r.r,
            row.left.len() as f64,
            row.right.len() as f64,
            row.next_gap_left.unwrap_or(f64::NAN),
            row.next_gap_right.unwrap_or(f64::NAN),
        ]);
        for (side, list) in [(0.0, &row.left), (1.0, &row.right)] {
            for (i, c) in list.iter().enumerate() {
                contacts.push(vec![
                    row.y,
                    side,
                    i as f64,
                    c.y_wheel,
                    c.y_rail,
                    c.delta,
                    c.r,
                    c.k_wheel,
                    c.k_rail,
                    c.k_wheel_rolling,
                    c.gap,
                    f64::from(u8::from(c.flange)),
                ]);
            }
        }
    }
    files.add(
        "geometry_rows.csv",
        csv_string(
            &[
                "y_m",
                "roll_rad",
                "dz_m",
                "delta_r_m",
                "left_y_wheel_m",
                "left_y_rail_m",
                "left_delta_rad",
                "left_r_m",
                "right_y_wheel_m",
                "right_y_rail_m",
                "right_delta_rad",
                "right_r_m",
                "left_contacts",
                "right_contacts",
                "left_next_gap_m",
                "right_next_gap_m",
            ],
            &rows,
        )?,
    );
    files.add(
        "geometry_contacts.csv",
        csv_string(
            &[
                "y_m",
                "side_0left_1right",
                "index",
                "y_wheel_m",
                "y_rail_m",
                "delta_rad",
                "r_m",
                "k_wheel_1_per_m",
                "k_rail_1_per_m",
                "k_wheel_rolling_1_per_m",
                "gap_m",
                "flange",
            ],
            &contacts,
        )?,
    );
    Ok(())
}

/// The thesis' Figure 2 for our table: roll angle and contact positions on
/// wheel and rail against lateral shift, plus contact angle and Δr.
pub fn figure2_svg(table: &ContactTable, title: &str) -> Result<String> {
    let mm = 1e3;
    let pts = |side: Side, f: &dyn Fn(&wheelrail_geometry::ContactPoint) -> f64| -> Vec<(f64, f64)> {
        table
            .rows
            .iter()
            .flat_map(|row| row.contacts(side).iter().map(move |c| (row.y * mm, f(c))))
            .collect()
    };
    let panels = [
        Panel {
            title: "wheelset roll angle".into(),
            x_label: "lateral shift y [mm] (+ toward the left rail)".into(),
            y_label: "roll [mrad]".into(),
            series: vec![Series::line(
                "roll",
                table.rows.iter().map(|r| (r.y * mm, r.roll * 1e3)).collect(),
            )],
        },
        Panel {
            title: "contact position on the wheel (profile s, + toward the field side)".into(),
            x_label: "lateral shift y [mm]".into(),
            y_label: "s on the wheel [mm]".into(),
            series: vec![
                Series::points("left wheel", pts(Side::Left, &|c| c.y_wheel * mm)),
                Series::points("right wheel", pts(Side::Right, &|c| c.y_wheel * mm)),
            ],
        },
        Panel {
            title: "contact position on the rail (profile s, + toward the field side)".into(),
            x_label: "lateral shift y [mm]".into(),
            y_label: "s on the rail [mm]".into(),
            series: vec![
                Series::points("left rail", pts(Side::Left, &|c| c.y_rail * mm)),
                Series::points("right rail", pts(Side::Right, &|c| c.y_rail * mm)),
            ],
        },
        Panel {
            title: "contact angle δ".into(),
            x_label: "lateral shift y [mm]".into(),
            y_label: "δ [°]".into(),
            series: vec![
                Series::points("left", pts(Side::Left, &|c| c.delta.to_degrees())),
                Series::points("right", pts(Side::Right, &|c| c.delta.to_degrees())),
            ],
        },
        Panel {
            title: "rolling-radius difference r_L − r_R".into(),
            x_label: "lateral shift y [mm]".into(),
            y_label: "r_L − r_R [mm]".into(),
            series: vec![Series::line(
                "r_L − r_R",
                table.rows.iter().map(|r| (r.y * mm, r.delta_r * mm)).collect(),
            )],
        },
    ];
    stacked_svg(title, &panels, 900, 300)
}

pub fn run(path: &Path, common: &CommonArgs) -> Result<()> {
    let case = CaseFile::load(path)?;
    let geometry = load_case(&case)?;
    let out = solve_checked(&case, &geometry)?;
    let table = &out.table;
    let written = {
        let dir = common.out_dir(&path.to_string_lossy());
        let mut files = Outputs::default();
        csv_files(table, &mut files)?;
        files.add(
            "geometry.svg",
            figure2_svg(table, geometry.title.as_deref().unwrap_or("contact geometry"))?,
        );
        files.write(&dir)?
    };
    if common.json {
        // pretty-printed like every command's JSON (one 250 KB line before)
        say(serde_json::to_string_pretty(&out)?);
    } else {
        print_text(&geometry, table, &out.fit);
    }
    written.tell(common.json);
    Ok(())
}

fn mm(v: Option<f64>) -> String {
    v.map(|v| format!("{:.3} mm", v * 1e3))
        .unwrap_or_else(|| "none within the table".into())
}

fn print_text(case: &GeometryCase, t: &ContactTable, fit: &Fit) {
    if let Some(title) = &case.title {
        say(title);
    }
    let i = &case.inputs;
    say(format!(
        "wheels {} / {}, rails {} / {} (left / right)",
        i.left_wheel, i.right_wheel, i.left_rail, i.right_rail
    ));
    say(format!(
        "gauge {:.1} mm at {:.1} mm, flange-back distance {:.1} mm, r0 {:.1} mm, rail inclination {:.5} rad (rotation applied {:.5} rad), smoothing wheel {:.2} mm / rail {:.2} mm",
        i.gauge * 1e3,
        i.gauge_height * 1e3,
        i.flange_back_distance * 1e3,
        i.nominal_radius * 1e3,
        i.rail_inclination,
        i.rail_rotation_applied,
        i.wheel_smoothing * 1e3,
        i.rail_smoothing * 1e3
    ));
    say(format!(
        "{} shifts from {:.2} to {:.2} mm",
        t.rows.len(),
        case.table.y_min * 1e3,
        case.table.y_max * 1e3
    ));
    let thick = |v: Option<f64>| v.map(|v| format!("{:.3} mm", v * 1e3)).unwrap_or_else(|| "—".into());
    say(format!(
        "fit at {:.1} mm below the tape circle: flange thickness left {}, right {}; flangeway clearance {}",
        fit.depth * 1e3,
        thick(fit.flange_thickness_left),
        thick(fit.flange_thickness_right),
        thick(fit.clearance)
    ));
    say(format!(
        "flange contact shift x_f: left {}, right {}",
        mm(t.x_f_left),
        mm(t.x_f_right)
    ));
    say(format!(
        "equivalent conicity (harmonic linearisation, amplitude {:.1} mm): {:.4}",
        t.conicity_amplitude * 1e3,
        t.equivalent_conicity
    ));
    for j in &t.jumps {
        let (inner, outer) = outward(j);
        say(format!(
            "jump at y = {:+.3} mm on the {} wheel (outward from the centre): y_wheel {:.2} → {:.2} mm, y_rail {:.2} → {:.2} mm, delta {:.2}° → {:.2}°{}",
            j.shift * 1e3,
            side_name(j.side),
            inner.0 * 1e3,
            outer.0 * 1e3,
            inner.1 * 1e3,
            outer.1 * 1e3,
            inner.2.to_degrees(),
            outer.2.to_degrees(),
            if j.flange { "  (flange)" } else { "" }
        ));
    }
}
