//! The outputs of a contact case: `grid.csv` and the SVG heat maps of
//! pressure and traction (the totals are `wheelrail_case::contact`'s).

use super::{ContactCase, GapKind, NormalPatch, PatchResult};
use crate::output::{format_number, round_off, Outputs};
use crate::plot::map::{self, Aspect, Cell, Map, Overlay};
use crate::plot::svg::{Rgb, BLACK};
use crate::plot::traction::OUTLINE_GREY;
use anyhow::{anyhow, Result};
use wheelrail_contact::exact::tangential::{ElementState, TangentialSolution};
use wheelrail_contact::exact::Grid;
use wheelrail_core::fmt::Sig;

/// The state of element k: "exterior", "contact" (normal problem), "stick" or "slip".
fn state_name(p: &NormalPatch, t: Option<&TangentialSolution>, k: usize) -> &'static str {
    match t.map(|t| t.state[k]) {
        Some(ElementState::Stick) => "stick",
        Some(ElementState::Slip) => "slip",
        Some(ElementState::Exterior) => "exterior",
        None if p.normal.pressure[k] > 0.0 => "contact",
        None => "exterior",
    }
}

/// `grid.csv`: one row per element of every patch.
pub fn grid_csv(results: &[PatchResult]) -> Result<String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record([
        "patch", "i", "j", "x_m", "y_m", "h_m", "p_pa", "tx_pa", "ty_pa", "state",
    ])?;
    for (n, r) in results.iter().enumerate() {
        let Some(p) = &r.normal else { continue };
        let g = &p.grid;
        let t = r.tangential.as_ref();
        for j in 0..g.ny {
            for i in 0..g.nx {
                let k = g.index(i, j);
                w.write_record([
                    (n + 1).to_string(),
                    i.to_string(),
                    j.to_string(),
                    format_number(g.x(i)),
                    format_number(g.y(j)),
                    format_number(p.gap[k]),
                    format_number(p.normal.pressure[k]),
                    format_number(t.map_or(0.0, |t| t.tx[k]) + 0.0),
                    format_number(t.map_or(0.0, |t| t.ty[k]) + 0.0),
                    state_name(p, t, k).into(),
                ])?;
            }
        }
    }
    Ok(String::from_utf8(w.into_inner().map_err(|e| anyhow!("{e}"))?)?)
}

/// The outline of a set of grid elements: the element edges between a
/// member and a non-member (or the grid's border) \[m\].
pub fn cell_outline(g: &Grid, member: &dyn Fn(usize) -> bool) -> Vec<[(f64, f64); 2]> {
    let mut segs = Vec::new();
    let inside = |i: isize, j: isize| -> bool {
        i >= 0 && j >= 0 && (i as usize) < g.nx && (j as usize) < g.ny && member(g.index(i as usize, j as usize))
    };
    for j in 0..g.ny as isize {
        for i in 0..g.nx as isize {
            if !inside(i, j) {
                continue;
            }
            let (x0, x1) = (g.x_min + i as f64 * g.dx, g.x_min + (i + 1) as f64 * g.dx);
            let (y0, y1) = (g.y_min + j as f64 * g.dy, g.y_min + (j + 1) as f64 * g.dy);
            if !inside(i - 1, j) {
                segs.push([(x0, y0), (x0, y1)]);
            }
            if !inside(i + 1, j) {
                segs.push([(x1, y0), (x1, y1)]);
            }
            if !inside(i, j - 1) {
                segs.push([(x0, y0), (x1, y0)]);
            }
            if !inside(i, j + 1) {
                segs.push([(x0, y1), (x1, y1)]);
            }
        }
    }
    segs
}

/// An outline drawn over a heat map.
pub struct Outline {
    pub segments: Vec<[(f64, f64); 2]>,
    pub color: Rgb,
    pub width: f64,
}

/// A heat map (viridis) of `values` on the elements of `g` \[in the unit of
/// `unit`, after dividing by `scale`\], at equal scales in x and y (the
/// patch's true shape); elements with a value ≤ 0 or NaN are left white.
/// Optional outlines, and an ellipse (a, b, centre) drawn red.
#[allow(clippy::too_many_arguments)]
pub fn heat_map_svg(
    g: &Grid,
    values: &[f64],
    scale: f64,
    unit: &str,
    title: &str,
    caption: &str,
    outlines: &[Outline],
    ellipse: Option<(f64, f64)>,
) -> Result<String> {
    let vmax = values.iter().copied().filter(|v| v.is_finite()).fold(0.0_f64, f64::max) / scale;
    let mm = 1e3;
    let (x0, x1) = (g.x_min, g.x_min + g.nx as f64 * g.dx);
    let (y0, y1) = (g.y_min, g.y_min + g.ny as f64 * g.dy);
    let (mut bx, mut by) = ((x0, x1), (y0, y1));
    if let Some((a, b)) = ellipse {
        bx = (bx.0.min(-a), bx.1.max(a));
        by = (by.0.min(-b), by.1.max(b));
    }
    let pad = |r: (f64, f64)| {
        let d = 0.03 * (r.1 - r.0);
        ((r.0 - d) * mm, (r.1 + d) * mm)
    };
    let cells = (0..g.ny)
        .flat_map(|j| {
            (0..g.nx).filter_map(move |i| {
                let v = values[g.index(i, j)] / scale;
                if v.is_nan() || v <= 0.0 {
                    return None;
                }
                let (cx, cy) = (g.x(i), g.y(j));
                Some(Cell {
                    x0: (cx - 0.5 * g.dx) * mm,
                    x1: (cx + 0.5 * g.dx) * mm,
                    y0: (cy - 0.5 * g.dy) * mm,
                    y1: (cy + 0.5 * g.dy) * mm,
                    value: v,
                })
            })
        })
        .collect();
    let mut overlays: Vec<Overlay> = outlines
        .iter()
        .map(|o| Overlay {
            segments: o
                .segments
                .iter()
                .map(|[p, q]| [(p.0 * mm, p.1 * mm), (q.0 * mm, q.1 * mm)])
                .collect(),
            colour: o.color,
            width: o.width,
        })
        .collect();
    if let Some((a, b)) = ellipse {
        // under the stick outline, over the contact outline
        let at = overlays.len().min(1);
        overlays.insert(
            at,
            Overlay {
                segments: map::ellipse(a * mm, b * mm),
                colour: Rgb(230, 60, 60),
                width: 2.0,
            },
        );
    }
    Ok(map::svg(&Map {
        title: title.to_string(),
        subtitle: caption.to_string(),
        x_label: "x [mm] (rolling direction)".into(),
        y_label: "y [mm] (lateral)".into(),
        unit: unit.to_string(),
        x_range: pad(bx),
        y_range: pad(by),
        cells,
        vmax,
        overlays,
        aspect: Aspect::Equal { max_height: 620.0 },
        width: 900.0,
    }))
}

/// The contact-area outline (grey) and, for a tangential problem, the stick outline (black).
pub fn outlines(p: &NormalPatch, t: Option<&TangentialSolution>) -> Vec<Outline> {
    let mut v = vec![Outline {
        segments: cell_outline(&p.grid, &|k| p.normal.pressure[k] > 0.0),
        color: OUTLINE_GREY,
        width: 2.0,
    }];
    if let Some(t) = t {
        v.push(Outline {
            segments: cell_outline(&p.grid, &|k| t.state[k] == ElementState::Stick),
            color: BLACK,
            width: 2.0,
        });
    }
    v
}

/// The pressure map of one patch.
pub fn pressure_svg(
    p: &NormalPatch,
    t: Option<&TangentialSolution>,
    title: &str,
    ellipse: Option<(f64, f64)>,
) -> Result<String> {
    let n = &p.normal;
    let caption = format!(
        "colour: p (max {:.1} MPa); N = {} N, area {} mm²; grey outline: the {} of {}×{} elements in contact{}",
        n.p_max / 1e6,
        Sig(n.load),
        Sig(n.area * 1e6),
        n.n_contact,
        p.grid.nx,
        p.grid.ny,
        if t.is_some() { "; black outline: stick" } else { "" }
    );
    heat_map_svg(
        &p.grid,
        &n.pressure,
        1e6,
        "p [MPa]",
        title,
        &caption,
        &outlines(p, t),
        ellipse,
    )
}

/// The tangential traction map |t| of one patch with the stick region outlined.
pub fn traction_svg(p: &NormalPatch, t: &TangentialSolution, title: &str) -> Result<String> {
    let mag: Vec<f64> = t.tx.iter().zip(&t.ty).map(|(x, y)| x.hypot(*y)).collect();
    let tmax = mag.iter().copied().fold(0.0_f64, f64::max);
    // forces and moment with round-off noise (a zero lateral force of 1e-9 N) as 0
    let force_scale = t.fx.hypot(t.fy);
    let moment_scale = force_scale * p.normal.area.sqrt();
    let caption = format!(
        "colour: |τ| (max {:.1} MPa); black outline: stick ({} elements), grey outline: contact area ({} elements); Fx = {} N, Fy = {} N, Mz = {} N·m; leading edge at +x",
        tmax / 1e6,
        t.n_stick(),
        p.normal.n_contact,
        Sig(round_off(t.fx, force_scale)),
        Sig(round_off(t.fy, force_scale)),
        Sig(round_off(t.mz, moment_scale))
    );
    heat_map_svg(
        &p.grid,
        &mag,
        1e6,
        "|τ| [MPa]",
        title,
        &caption,
        &outlines(p, Some(t)),
        None,
    )
}

/// True for the names of the files [`outputs`] writes: `grid.csv`,
/// `pressure.svg`, `traction.svg`, and `pressure_K.svg`, `traction_K.svg`
/// for patch K (several patches).
pub fn is_output_name(name: &str) -> bool {
    if name == "grid.csv" {
        return true;
    }
    let Some(stem) = name.strip_suffix(".svg") else {
        return false;
    };
    ["pressure", "traction"].iter().any(|base| {
        stem.strip_prefix(base).is_some_and(|rest| {
            rest.is_empty()
                || rest
                    .strip_prefix('_')
                    .is_some_and(|k| !k.is_empty() && k.bytes().all(|b| b.is_ascii_digit()))
        })
    })
}

/// All output files of a solved case, computed before anything is written.
pub fn outputs(case: &ContactCase, results: &[PatchResult]) -> Result<Outputs> {
    let mut files = Outputs::default();
    files.add("grid.csv", grid_csv(results)?);
    let several = results.len() > 1;
    let name = case.title.as_deref().unwrap_or("exact theory");
    for (k, r) in results.iter().enumerate() {
        let Some(p) = &r.normal else { continue };
        let suffix = if several { format!("_{}", k + 1) } else { String::new() };
        let title = if several {
            format!("{name}: {}", r.spec.label)
        } else {
            name.to_string()
        };
        let ellipse = match &case.gap {
            GapKind::Hertz { solution, .. } => Some((solution.a, solution.b)),
            _ => None,
        };
        files.add(
            format!("pressure{suffix}.svg"),
            pressure_svg(p, r.tangential.as_ref(), &format!("{title}: pressure"), ellipse)?,
        );
        if let Some(t) = &r.tangential {
            files.add(
                format!("traction{suffix}.svg"),
                traction_svg(p, t, &format!("{title}: tangential traction ({})", case.problem.name()))?,
            );
        }
    }
    Ok(files)
}
