//! SVG plots (plotters' SVG backend): line and scatter series on shared axes,
//! stacked panels for tables against one abscissa.

use anyhow::{anyhow, Result};
use plotters::prelude::*;
use wheelrail_contact::creep::{CellState, TractionCell, TractionField, TractionStrip};

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Style {
    /// a polyline; NaN values break the line
    Line,
    /// dots, for quantities that jump (contact positions)
    Points,
}

/// One named series of (x, y) values.
#[derive(Clone, Debug)]
pub struct Series {
    /// legend text
    pub name: String,
    /// the points; NaN y values are gaps
    pub points: Vec<(f64, f64)>,
    /// drawing style
    pub style: Style,
}

impl Series {
    /// A line series.
    pub fn line(name: &str, points: Vec<(f64, f64)>) -> Self {
        Series {
            name: name.into(),
            points,
            style: Style::Line,
        }
    }
    /// A scatter series.
    pub fn points(name: &str, points: Vec<(f64, f64)>) -> Self {
        Series {
            name: name.into(),
            points,
            style: Style::Points,
        }
    }
}

/// One panel: a title, axis labels and its series.
#[derive(Clone, Debug)]
pub struct Panel {
    /// caption above the panel
    pub title: String,
    /// abscissa label, with unit
    pub x_label: String,
    /// ordinate label, with unit
    pub y_label: String,
    /// the data
    pub series: Vec<Series>,
}

const COLORS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
];

fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    // a flat series (all equal to 1e-9 relative, or all zero) gets a readable range
    if hi - lo <= 1e-9 * lo.abs().max(hi.abs()) {
        let d = if lo == 0.0 { 1.0 } else { 0.05 * lo.abs() };
        return (lo - d, hi + d);
    }
    let pad = 0.05 * (hi - lo);
    (lo - pad, hi + pad)
}

/// Renders panels stacked vertically into one SVG document.
pub fn stacked_svg(title: &str, panels: &[Panel], width: u32, panel_height: u32) -> Result<String> {
    let mut svg = String::new();
    {
        let height = panel_height * panels.len() as u32 + 40;
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| anyhow!("plot: {e}"))?;
        let root = root
            .titled(title, ("sans-serif", 20))
            .map_err(|e| anyhow!("plot: {e}"))?;
        let areas = root.split_evenly((panels.len(), 1));
        for (area, panel) in areas.iter().zip(panels) {
            draw_panel(area, panel)?;
        }
        root.present().map_err(|e| anyhow!("plot: {e}"))?;
    }
    Ok(svg)
}

/// Renders one panel as an SVG document.
pub fn panel_svg(panel: &Panel, width: u32, height: u32) -> Result<String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| anyhow!("plot: {e}"))?;
        draw_panel(&root, panel)?;
        root.present().map_err(|e| anyhow!("plot: {e}"))?;
    }
    Ok(svg)
}

fn draw_panel<DB: DrawingBackend>(area: &DrawingArea<DB, plotters::coord::Shift>, panel: &Panel) -> Result<()> {
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow!("plot: {e}");
    let xs = range(panel.series.iter().flat_map(|s| s.points.iter().map(|p| p.0)));
    let ys = range(panel.series.iter().flat_map(|s| s.points.iter().map(|p| p.1)));
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, ("sans-serif", 16))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(xs.0..xs.1, ys.0..ys.1)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc(&panel.x_label)
        .y_desc(&panel.y_label)
        .label_style(("sans-serif", 12))
        .draw()
        .map_err(err)?;
    for (i, s) in panel.series.iter().enumerate() {
        let color = COLORS[i % COLORS.len()];
        match s.style {
            Style::Line => {
                // split at NaN so gaps stay gaps
                let mut first = true;
                for run in s.points.split(|p| !p.1.is_finite() || !p.0.is_finite()) {
                    if run.is_empty() {
                        continue;
                    }
                    let drawn = chart
                        .draw_series(LineSeries::new(run.iter().copied(), color.stroke_width(2)))
                        .map_err(err)?;
                    if first {
                        drawn
                            .label(&s.name)
                            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2)));
                        first = false;
                    }
                }
            }
            Style::Points => {
                let pts = s.points.iter().copied().filter(|p| p.0.is_finite() && p.1.is_finite());
                chart
                    .draw_series(pts.map(|p| Circle::new(p, 2, color.filled())))
                    .map_err(err)?
                    .label(&s.name)
                    .legend(move |(x, y)| Circle::new((x + 9, y), 3, color.filled()));
            }
        }
    }
    if panel.series.len() > 1 {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.mix(0.3))
            .label_font(("sans-serif", 12))
            .position(SeriesLabelPosition::UpperLeft)
            .draw()
            .map_err(err)?;
    }
    Ok(())
}

/// The merged x-intervals of the stick cells of one strip.
fn stick_intervals(strip: &TractionStrip) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::new();
    for c in &strip.cells {
        if c.state != CellState::Stick {
            continue;
        }
        let (lo, hi) = (c.x - 0.5 * strip.dx, c.x + 0.5 * strip.dx);
        match out.last_mut() {
            Some(last) if (last.0 - hi).abs() <= 1e-9 * strip.dx || (last.1 - lo).abs() <= 1e-9 * strip.dx => {
                last.0 = last.0.min(lo);
                last.1 = last.1.max(hi);
            }
            _ => out.push((lo, hi)),
        }
    }
    out
}

/// The parts of the line where exactly one of the two interval sets covers it.
fn symmetric_difference(a: &[(f64, f64)], b: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut cuts: Vec<f64> = a.iter().chain(b).flat_map(|&(l, h)| [l, h]).collect();
    cuts.sort_by(f64::total_cmp);
    let inside = |set: &[(f64, f64)], x: f64| set.iter().any(|&(l, h)| l <= x && x <= h);
    cuts.windows(2)
        .filter(|w| w[1] > w[0])
        .filter(|w| {
            let m = 0.5 * (w[0] + w[1]);
            inside(a, m) != inside(b, m)
        })
        .map(|w| (w[0], w[1]))
        .collect()
}

/// The outline of the adhesion (stick) region of a traction field, as
/// segments [(x0, y0), (x1, y1)] \[m\].
pub fn stick_outline(field: &TractionField) -> Vec<[(f64, f64); 2]> {
    let mut segs = Vec::new();
    let intervals: Vec<Vec<(f64, f64)>> = field.strips.iter().map(stick_intervals).collect();
    for (s, iv) in field.strips.iter().zip(&intervals) {
        let (y0, y1) = (s.y - 0.5 * s.dy, s.y + 0.5 * s.dy);
        for &(lo, hi) in iv {
            segs.push([(lo, y0), (lo, y1)]);
            segs.push([(hi, y0), (hi, y1)]);
        }
    }
    let empty = Vec::new();
    for j in 0..=field.strips.len() {
        let below = if j > 0 { &intervals[j - 1] } else { &empty };
        let above = intervals.get(j).unwrap_or(&empty);
        let y = if j < field.strips.len() {
            field.strips[j].y - 0.5 * field.strips[j].dy
        } else {
            let s = &field.strips[j - 1];
            s.y + 0.5 * s.dy
        };
        for (l, h) in symmetric_difference(below, above) {
            segs.push([(l, y), (h, y)]);
        }
    }
    segs
}

/// The most strips, and cells per strip, a traction map draws.
pub const MAP_MAX_CELLS: usize = 200;

/// A coarser copy of a field for drawing, when it has more than `max`
/// strips or cells per strip: groups of neighbouring strips become one
/// (the middle strip's cells, the group's width), groups of neighbouring
/// cells one cell (mean traction and pressure; stick if at least half
/// stick). `None` when the field is small enough.
fn reduce_field(field: &TractionField, max: usize) -> Option<TractionField> {
    let ny = field.strips.len();
    let nx = field.strips.iter().map(|s| s.cells.len()).max().unwrap_or(0);
    if ny <= max && nx <= max {
        return None;
    }
    let (ky, kx) = (ny.div_ceil(max), nx.div_ceil(max));
    let strips = field
        .strips
        .chunks(ky)
        .map(|group| {
            let mid = &group[group.len() / 2];
            let dy: f64 = group.iter().map(|s| s.dy).sum();
            let y = group.iter().map(|s| s.y * s.dy).sum::<f64>() / dy;
            // re-bin the strip into equal cells of about kx original cells:
            // each original cell goes to the bin its centre falls in
            let n_bins = mid.cells.len().div_ceil(kx);
            let dx = mid.dx * mid.cells.len() as f64 / n_bins as f64;
            let mut bins = vec![(0.0, 0.0, 0.0, 0usize, 0usize); n_bins]; // Σp, Στx, Στy, stick, count
            for c in &mid.cells {
                let k = (((mid.x_lead - c.x) / dx) as usize).min(n_bins - 1);
                let b = &mut bins[k];
                b.0 += c.pressure;
                b.1 += c.tx;
                b.2 += c.ty;
                b.3 += usize::from(c.state == CellState::Stick);
                b.4 += 1;
            }
            let cells = bins
                .iter()
                .enumerate()
                .filter(|(_, b)| b.4 > 0)
                .map(|(k, &(p, tx, ty, stick, n))| {
                    let n_f = n as f64;
                    TractionCell {
                        x: mid.x_lead - (k as f64 + 0.5) * dx,
                        pressure: p / n_f,
                        tx: tx / n_f,
                        ty: ty / n_f,
                        state: if 2 * stick >= n {
                            CellState::Stick
                        } else {
                            CellState::Slip
                        },
                    }
                })
                .collect();
            TractionStrip {
                y,
                dy,
                x_lead: mid.x_lead,
                dx,
                cells,
            }
        })
        .collect();
    Some(TractionField { strips })
}

/// A heat map of the tangential traction |τ| over the contact ellipse with
/// the adhesion region outlined, x (rolling direction) to the right.
pub fn traction_map_svg(field: &TractionField, a: f64, b: f64, title: &str) -> Result<String> {
    use plotters::style::colors::colormaps::ViridisRGB;
    // the caption's numbers come from the full field, the picture maybe from a reduced one
    let tmax = field
        .strips
        .iter()
        .flat_map(|s| s.cells.iter().map(|c| c.tx.hypot(c.ty)))
        .fold(0.0_f64, f64::max);
    let (stick, total) = field.stick_and_total_area();
    let reduced = reduce_field(field, MAP_MAX_CELLS);
    let drawn_at_full = reduced.is_none();
    let field = reduced.as_ref().unwrap_or(field);
    let tmax_drawn = field
        .strips
        .iter()
        .flat_map(|s| s.cells.iter().map(|c| c.tx.hypot(c.ty)))
        .fold(0.0_f64, f64::max);
    let mm = 1e3;
    let width = 900u32;
    let plot_w = 700.0;
    let height = ((plot_w * b / a).clamp(200.0, 900.0) + 140.0) as u32;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| anyhow!("plot: {e}"))?;
        let root = root
            .titled(title, ("sans-serif", 18))
            .map_err(|e| anyhow!("plot: {e}"))?;
        let (left, right) = root.split_horizontally(width - 140);
        let err = |e: DrawingAreaErrorKind<std::io::Error>| anyhow!("plot: {e}");
        let mut chart = ChartBuilder::on(&left)
            .caption(
                format!(
                    "colour: |τ| (max {:.1} MPa); black: adhesion region ({:.0} % of the area); leading edge at x = +a{}",
                    tmax / 1e6,
                    100.0 * stick / total.max(f64::MIN_POSITIVE),
                    if drawn_at_full { "" } else { "; drawn at reduced resolution (the CSV has every cell)" }
                ),
                ("sans-serif", 13),
            )
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(-1.05 * a * mm..1.05 * a * mm, -1.05 * b * mm..1.05 * b * mm)
            .map_err(|e| anyhow!("plot: {e}"))?;
        chart
            .configure_mesh()
            .x_desc("x [mm] (rolling direction)")
            .y_desc("y [mm] (lateral)")
            .label_style(("sans-serif", 12))
            .draw()
            .map_err(|e| anyhow!("plot: {e}"))?;
        let cells = field.strips.iter().flat_map(|s| {
            s.cells.iter().map(move |c| {
                let t = if tmax_drawn > 0.0 {
                    c.tx.hypot(c.ty) / tmax_drawn
                } else {
                    0.0
                };
                let color = ViridisRGB::get_color(t);
                Rectangle::new(
                    [
                        ((c.x - 0.5 * s.dx) * mm, (s.y - 0.5 * s.dy) * mm),
                        ((c.x + 0.5 * s.dx) * mm, (s.y + 0.5 * s.dy) * mm),
                    ],
                    color.filled(),
                )
            })
        });
        chart.draw_series(cells).map_err(|e| anyhow!("plot: {e}"))?;
        let ellipse: Vec<(f64, f64)> = (0..=200)
            .map(|i| {
                let t = std::f64::consts::TAU * i as f64 / 200.0;
                (a * t.cos() * mm, b * t.sin() * mm)
            })
            .collect();
        chart
            .draw_series(LineSeries::new(ellipse, RGBColor(120, 120, 120).stroke_width(1)))
            .map_err(|e| anyhow!("plot: {e}"))?;
        chart
            .draw_series(stick_outline(field).into_iter().map(|[p, q]| {
                PathElement::new(vec![(p.0 * mm, p.1 * mm), (q.0 * mm, q.1 * mm)], BLACK.stroke_width(2))
            }))
            .map_err(|e| anyhow!("plot: {e}"))?;
        // colour bar
        let bar = ChartBuilder::on(&right)
            .margin(12)
            .margin_top(60)
            .y_label_area_size(50)
            .x_label_area_size(20)
            .build_cartesian_2d(0.0..1.0, 0.0..(tmax_drawn / 1e6).max(1e-12));
        let mut bar = bar.map_err(|e| anyhow!("plot: {e}"))?;
        bar.configure_mesh()
            .disable_x_mesh()
            .disable_x_axis()
            .y_desc("|τ| [MPa]")
            .label_style(("sans-serif", 12))
            .draw()
            .map_err(|e| anyhow!("plot: {e}"))?;
        let n = 100;
        let top = (tmax_drawn / 1e6).max(1e-12);
        bar.draw_series((0..n).map(|i| {
            let (t0, t1) = (i as f64 / n as f64, (i + 1) as f64 / n as f64);
            Rectangle::new(
                [(0.0, t0 * top), (1.0, t1 * top)],
                ViridisRGB::get_color(0.5 * (t0 + t1)).filled(),
            )
        }))
        .map_err(|e| anyhow!("plot: {e}"))?;
        let _ = err;
        root.present().map_err(|e| anyhow!("plot: {e}"))?;
    }
    Ok(svg)
}

/// A heat map's data and labels ([`heat_map_svg`]).
pub struct HeatMap {
    pub title: String,
    pub subtitle: String,
    pub x_desc: String,
    pub y_desc: String,
    /// cell centres along x (uniform)
    pub xs: Vec<f64>,
    /// cell centres along y (uniform)
    pub ys: Vec<f64>,
    /// values ≥ 0, index i_y · n_x + i_x
    pub values: Vec<f64>,
    /// the colour bar's label
    pub unit: String,
}

/// A heat map of `values` (index i_y · n_x + i_x, ≥ 0) over cells centred at
/// `xs` × `ys` (uniform spacing), with a colour bar labelled `unit`; the
/// largest value is named in the subtitle.
pub fn heat_map_svg(map: &HeatMap) -> Result<String> {
    let HeatMap {
        title,
        subtitle,
        x_desc,
        y_desc,
        xs,
        ys,
        values,
        unit,
    } = map;
    let (xs, ys, values) = (xs.as_slice(), ys.as_slice(), values.as_slice());
    use plotters::style::colors::colormaps::ViridisRGB;
    let err = |e: DrawingAreaErrorKind<std::io::Error>| anyhow!("plot: {e:?}");
    let half = |v: &[f64]| if v.len() > 1 { 0.5 * (v[1] - v[0]) } else { 0.5 };
    let (hx, hy) = (half(xs), half(ys));
    let (x0, x1) = (xs[0] - hx, xs[xs.len() - 1] + hx);
    let (y0, y1) = (ys[0] - hy, ys[ys.len() - 1] + hy);
    let vmax = values.iter().cloned().fold(0.0_f64, f64::max).max(1e-300);
    let (width, height) = (900u32, 560u32);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let root = root.titled(title, ("sans-serif", 18)).map_err(err)?;
        let (left, right) = root.split_horizontally(width - 130);
        let mut chart = ChartBuilder::on(&left)
            .caption(subtitle, ("sans-serif", 13))
            .margin(14)
            .x_label_area_size(45)
            .y_label_area_size(60)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(err)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(x_desc)
            .y_desc(y_desc)
            .label_style(("sans-serif", 12))
            .draw()
            .map_err(err)?;
        let nx = xs.len();
        chart
            .draw_series(values.iter().enumerate().map(|(k, &v)| {
                let (x, y) = (xs[k % nx], ys[k / nx]);
                Rectangle::new(
                    [(x - hx, y - hy), (x + hx, y + hy)],
                    ViridisRGB::get_color(v / vmax).filled(),
                )
            }))
            .map_err(err)?;
        let mut bar = ChartBuilder::on(&right)
            .margin(14)
            .margin_top(60)
            .y_label_area_size(55)
            .x_label_area_size(20)
            .build_cartesian_2d(0.0..1.0, 0.0..vmax)
            .map_err(err)?;
        bar.configure_mesh()
            .disable_x_mesh()
            .disable_x_axis()
            .y_desc(unit)
            .label_style(("sans-serif", 12))
            .draw()
            .map_err(err)?;
        let n = 100;
        bar.draw_series((0..n).map(|i| {
            let (t0, t1) = (i as f64 / n as f64, (i + 1) as f64 / n as f64);
            Rectangle::new(
                [(0.0, t0 * vmax), (1.0, t1 * vmax)],
                ViridisRGB::get_color(0.5 * (t0 + t1)).filled(),
            )
        }))
        .map_err(err)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn strip(y: f64, states: &[CellState]) -> TractionStrip {
        // cells of length 1 from x_lead = n/2 downwards
        let n = states.len() as f64;
        TractionStrip {
            y,
            dy: 1.0,
            x_lead: 0.5 * n,
            dx: 1.0,
            cells: states
                .iter()
                .enumerate()
                .map(|(i, &state)| TractionCell {
                    x: 0.5 * n - (i as f64 + 0.5),
                    pressure: 1.0,
                    tx: 0.0,
                    ty: 0.0,
                    state,
                })
                .collect(),
        }
    }

    #[test]
    fn stick_outline_is_the_boundary_of_the_stick_cells() {
        use CellState::{Slip, Stick};
        // two strips of four cells (x from +2 to −2), y = 0 and 1:
        // strip 0: stick on [0, 2], strip 1: stick on [1, 2]
        let field = TractionField {
            strips: vec![
                strip(0.0, &[Stick, Stick, Slip, Slip]),
                strip(1.0, &[Stick, Slip, Slip, Slip]),
            ],
        };
        let mut segs: Vec<[(f64, f64); 2]> = stick_outline(&field);
        let total: f64 = segs.iter().map(|[p, q]| (q.0 - p.0).hypot(q.1 - p.1)).sum();
        // perimeter of the union of [0,2]×[−½,½] and [1,2]×[½,1½]: 2 + 1 + 1 + 1 + 1 + 2 = 8
        assert!((total - 8.0).abs() < 1e-12, "{segs:?}");
        // the step at y = ½ between x = 0 and 1 is on the outline
        segs.retain(|[p, q]| (p.1 - 0.5).abs() < 1e-12 && (q.1 - 0.5).abs() < 1e-12);
        assert_eq!(segs, vec![[(0.0, 0.5), (1.0, 0.5)]]);
        // no stick cell: no outline
        let slip = TractionField {
            strips: vec![strip(0.0, &[Slip, Slip])],
        };
        assert!(stick_outline(&slip).is_empty());
    }

    #[test]
    fn large_fields_are_drawn_reduced() {
        use CellState::Stick;
        // 431 cells (kx = 3 leaves a remainder), 450 strips (ky = 3)
        let big = TractionField {
            strips: (0..450).map(|j| strip(j as f64, &[Stick; 431])).collect(),
        };
        let r = reduce_field(&big, 200).unwrap();
        assert_eq!(r.strips.len(), 150);
        assert!(r.strips.iter().all(|s| s.cells.len() == 144));
        // the area drawn is the field's area, and the cells span the strip exactly
        let area = |f: &TractionField| f.strips.iter().map(|s| s.dy * s.dx * s.cells.len() as f64).sum::<f64>();
        assert!((area(&r) / area(&big) - 1.0).abs() < 1e-12);
        for s in &r.strips {
            let last = s.cells.last().unwrap();
            assert!((last.x - 0.5 * s.dx - (s.x_lead - 431.0)).abs() < 1e-9, "trailing edge");
        }
        assert!(reduce_field(&r, 200).is_none());
    }

    #[test]
    fn svg_holds_titles_and_one_path_per_unbroken_run() {
        let p = Panel {
            title: "roll".into(),
            x_label: "y [mm]".into(),
            y_label: "roll [mrad]".into(),
            series: vec![Series::line(
                "a",
                vec![(0.0, 0.0), (1.0, 1.0), (2.0, f64::NAN), (3.0, 1.0), (4.0, 2.0)],
            )],
        };
        let svg = panel_svg(&p, 400, 300).unwrap();
        assert!(svg.starts_with("<svg") && svg.contains("roll [mrad]"));
        // the first series colour (#1F77B4) is used by the data only
        assert_eq!(
            svg.matches("stroke=\"#1F77B4\" stroke-width=\"2\"").count(),
            2,
            "NaN must split the line in two (one series: no legend)"
        );
    }
}
