//! The plots of a sweep: shift and yaw, spin change, normal loads, L/V,
//! against the swept variable and against cant deficiency.

use super::case::CurveCase;
use super::output::{kind_name, points_csv, PointOut};
use super::Prepared;
use crate::output::Outputs;
use crate::plot::{stacked_svg, Panel, Series, Style};
use anyhow::Result;
use wheelrail_curving::{ContactKind, SweepVariable};
use wheelrail_geometry::Side;

/// The abscissa of the plots against the swept variable. A radius sweep
/// is drawn against the curvature 1000/R: on a radius axis the small radii,
/// where the wheelset flanges, would be squeezed against one end.
fn swept_axis(case: &CurveCase, p: &PointOut) -> f64 {
    match case.curving.sweep.map(|s| s.variable) {
        Some(SweepVariable::Speed) => p.speed,
        Some(SweepVariable::Radius) => p.radius.map_or(f64::NAN, |r| 1e3 / r),
        _ => p.cant_deficiency,
    }
}

fn swept_label(case: &CurveCase) -> &'static str {
    match case.curving.sweep.map(|s| s.variable) {
        Some(SweepVariable::Speed) => "speed V [m/s]",
        Some(SweepVariable::Radius) => "curvature 1000/R [1/km]",
        _ => "cant deficiency φ_D [rad]",
    }
}

const PHI_D_LABEL: &str = "cant deficiency φ_D [rad]";

fn series(
    points: &[PointOut],
    name: &str,
    xf: &dyn Fn(&PointOut) -> f64,
    yf: &dyn Fn(&PointOut) -> Option<f64>,
) -> Series {
    Series::line(
        name,
        points
            .iter()
            .map(|p| {
                (
                    xf(p),
                    if p.converged {
                        yf(p).unwrap_or(f64::NAN)
                    } else {
                        f64::NAN
                    },
                )
            })
            .collect(),
    )
}

/// The normal force of a wheel's contact of one kind, summed (0 when the
/// point has none of that kind, NaN when failed).
fn normal(p: &PointOut, wheel: Side, kind: ContactKind) -> Option<f64> {
    if !p.converged {
        return None;
    }
    Some(
        p.contacts
            .iter()
            .filter(|c| c.wheel == wheel && c.kind == kind)
            .map(|c| c.n)
            .sum(),
    )
}

/// The panels: x and yaw, spin change, normal loads, L/V; against `x` (`x_label`).
pub fn panels(
    points: &[PointOut],
    xf: &dyn Fn(&PointOut) -> f64,
    x_label: &str,
    outer: Side,
    x_f: Option<f64>,
) -> [Vec<Panel>; 4] {
    let mm = 1e3;
    let mut shift = vec![series(points, "lateral shift x", xf, &|p| p.x.map(|v| v * mm))];
    if let Some(xf_v) = x_f {
        let s = outer.sign() * xf_v * mm;
        shift.push(Series::reference(
            "flange contact x_f",
            points.iter().map(|p| (xf(p), s)).collect(),
        ));
    }
    let shift_yaw = vec![
        Panel {
            title: "lateral shift of the wheelset (+ toward the left rail)".into(),
            x_label: x_label.into(),
            y_label: "x [mm]".into(),
            series: shift,
        },
        Panel {
            title: "yaw angle (about +z)".into(),
            x_label: x_label.into(),
            y_label: "yaw θ [mrad]".into(),
            series: vec![series(points, "yaw θ", xf, &|p| p.yaw.map(|v| v * 1e3))],
        },
    ];
    let spin = vec![Panel {
        title: "steady change of the wheelset spin rate".into(),
        x_label: x_label.into(),
        y_label: "β̇ [rad/s]".into(),
        series: vec![series(points, "β̇", xf, &|p| p.spin_change)],
    }];
    let kn = 1e-3;
    let mut normal_series = Vec::new();
    for wheel in [Side::Left, Side::Right] {
        for kind in [ContactKind::Tread, ContactKind::Flange] {
            let any = points
                .iter()
                .any(|p| p.contacts.iter().any(|c| c.wheel == wheel && c.kind == kind));
            if !any {
                continue;
            }
            // two contacts of a kind on one wheel (the two-point tread
            // regime): the line is their sum, dots show each
            let of_kind = |p: &PointOut| p.contacts.iter().filter(|c| c.wheel == wheel && c.kind == kind).count();
            let two = points.iter().any(|p| p.converged && of_kind(p) > 1);
            let name = format!("{wheel} {}{}", kind_name(kind), if two { " (total)" } else { "" });
            normal_series.push(series(points, &name, xf, &|p| normal(p, wheel, kind).map(|v| v * kn)));
            if two {
                let each = points
                    .iter()
                    .filter(|p| p.converged && of_kind(p) > 1)
                    .flat_map(|p| {
                        p.contacts
                            .iter()
                            .filter(|c| c.wheel == wheel && c.kind == kind)
                            .map(|c| (xf(p), c.n * kn))
                            .collect::<Vec<_>>()
                    })
                    .collect();
                normal_series.push(Series::points(
                    &format!("{wheel} {}, each of two contacts", kind_name(kind)),
                    each,
                ));
            }
        }
    }
    let normal = vec![Panel {
        title: "normal forces on the wheels (flange force once flanging)".into(),
        x_label: x_label.into(),
        y_label: "N [kN]".into(),
        series: normal_series,
    }];
    let lv_of = |wheel: Side| move |p: &PointOut| p.wheels.iter().find(|w| w.wheel == wheel).map(|w| w.l_over_v);
    let nadal_of =
        |wheel: Side| move |p: &PointOut| p.wheels.iter().find(|w| w.wheel == wheel).and_then(|w| w.nadal_limit);
    let lv = vec![Panel {
        title: "L/V per wheel with Nadal's limit at its flange contact's angle".into(),
        x_label: x_label.into(),
        y_label: "L/V [-]".into(),
        series: vec![
            series(points, "left L/V", xf, &lv_of(Side::Left)),
            series(points, "right L/V", xf, &lv_of(Side::Right)),
            // a limit to compare with: dashed, under the data
            Series {
                style: Style::Reference,
                ..series(points, &format!("Nadal limit, {outer} wheel"), xf, &nadal_of(outer))
            },
        ],
    }];
    [shift_yaw, spin, normal, lv]
}

/// All output files of a run, computed before anything is written.
pub fn outputs(case: &CurveCase, prepared: &Prepared, points: &[PointOut]) -> Result<Outputs> {
    let mut files = Outputs::default();
    files.add("curve.csv", points_csv(points)?);
    if points.len() > 1 {
        let outer = case.outer_side();
        let x_f = match outer {
            Side::Left => prepared.x_f.0,
            Side::Right => prepared.x_f.1,
        };
        let title = case.title.clone().unwrap_or_else(|| "steady curving".into());
        let by_swept = panels(points, &|p| swept_axis(case, p), swept_label(case), outer, x_f);
        let by_phi = panels(points, &|p| p.cant_deficiency, PHI_D_LABEL, outer, x_f);
        let mut shift_yaw = by_swept[0].clone();
        if case.curving.sweep.map(|s| s.variable) != Some(SweepVariable::CantDeficiency) {
            shift_yaw.extend(by_phi[0].iter().cloned());
        }
        files.add("curve.svg", stacked_svg(&title, &shift_yaw, 900, 300)?);
        files.add("curve_spin.svg", stacked_svg(&title, &by_phi[1], 900, 360)?);
        files.add("curve_normal.svg", stacked_svg(&title, &by_phi[2], 900, 420)?);
        files.add("curve_lv.svg", stacked_svg(&title, &by_phi[3], 900, 420)?);
    }
    Ok(files)
}
