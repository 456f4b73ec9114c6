//! Line and dot panels: the layout of one panel in its frame (title,
//! axes, legend) and its drawing.

use super::axis::{self, Axis};
use super::colour;
use super::legend::{self, Entry, Mark, Swatch};
use super::svg::{Rect, Rgb, Svg};
use super::text::{self, Fitted};
use super::ticks::Ticks;
use super::{Panel, Style};

/// Panel title font size \[px\] (before fitting).
pub const TITLE_FONT: f64 = 14.0;
/// Radius of a dot \[px\], and of a dot of a dense series (over 80 points).
pub const DOT: f64 = 3.2;
pub const DENSE_DOT: f64 = 2.4;

/// The dot radius of a series \[px\].
pub fn dot_radius(s: &super::Series) -> f64 {
    if s.points.len() > 80 {
        DENSE_DOT
    } else {
        DOT
    }
}
/// Width of a line \[px\], and of a reference line.
pub const LINE: f64 = 2.0;
pub const REFERENCE: f64 = 1.5;

/// Where a panel's legend goes.
#[derive(Clone, Debug, PartialEq)]
pub enum LegendPlace {
    /// no legend (fewer than two named series with data)
    None,
    /// a box inside the plotting area, where no mark is
    Inside(Rect),
    /// rows above the plotting area: their area and the entries per row
    Above(Rect, Vec<Vec<usize>>),
}

/// The layout of one panel.
#[derive(Clone, Debug)]
pub struct Layout {
    pub frame: Rect,
    pub plot: Rect,
    pub x: Axis,
    pub y: Axis,
    pub x_ticks: Ticks,
    pub y_ticks: Ticks,
    pub title: Fitted,
    pub x_label: Fitted,
    pub y_label: Fitted,
    /// the colour of each series
    pub colours: Vec<Rgb>,
    pub entries: Vec<Entry>,
    pub legend: LegendPlace,
}

/// The legend entries: every series with at least one finite point.
fn entries(panel: &Panel, colours: &[Rgb]) -> Vec<Entry> {
    panel
        .series
        .iter()
        .enumerate()
        .filter(|(_, s)| s.points.iter().any(|p| p.0.is_finite() && p.1.is_finite()))
        .map(|(i, s)| Entry {
            name: s.name.clone(),
            colour: colours[i],
            swatch: match s.style {
                Style::Line => Swatch::Line,
                Style::Points => Swatch::Dot,
                Style::Reference => Swatch::Dashed,
            },
        })
        .collect()
}

/// The marks of the panel's data in pixels: a segment per pair of
/// neighbouring finite points of a line, a dot per finite point.
pub fn marks(panel: &Panel, x: &Axis, y: &Axis) -> Vec<Mark> {
    let mut out = Vec::new();
    for s in &panel.series {
        let px = |p: &(f64, f64)| (x.px(p.0), y.px(p.1));
        match s.style {
            Style::Line | Style::Reference => {
                for run in s.points.split(|p| !(p.0.is_finite() && p.1.is_finite())) {
                    if run.len() == 1 {
                        out.push(Mark::Dot {
                            c: px(&run[0]),
                            r: 0.5 * LINE,
                        });
                    }
                    for w in run.windows(2) {
                        out.push(Mark::Segment {
                            p: px(&w[0]),
                            q: px(&w[1]),
                            hw: 0.5 * LINE,
                        });
                    }
                }
            }
            Style::Points => {
                let r = dot_radius(s) + 0.7;
                for p in s.points.iter().filter(|p| p.0.is_finite() && p.1.is_finite()) {
                    out.push(Mark::Dot { c: px(p), r });
                }
            }
        }
    }
    out
}

/// Lays out `panel` in `frame`: title on top, y label and ticks on the
/// left, x ticks and label below, the legend where it covers no data; the
/// plotting area starts at `min_left` or right of it (stacked panels line
/// up).
pub fn layout(panel: &Panel, frame: Rect, min_left: f64, colours: &[Rgb]) -> Layout {
    let colours: Vec<Rgb> = (0..panel.series.len())
        .map(|i| colours.get(i).copied().unwrap_or_else(|| colour::series(i)))
        .collect();
    let xs = axis::padded_range(panel.series.iter().flat_map(|s| s.points.iter().map(|p| p.0)));
    let ys = axis::padded_range(panel.series.iter().flat_map(|s| s.points.iter().map(|p| p.1)));
    let title = text::fit(&panel.title, TITLE_FONT, frame.w - 20.0, 2, 10.0);
    // fitted to about the plotting area's width (the frame less the axes' room)
    let x_label = text::fit(&panel.x_label, axis::LABEL_FONT, frame.w - 130.0, 2, 9.0);
    let top = frame.y + 6.0 + title.height() + 6.0;
    let bottom_room = 6.0 + x_label.height() + 4.0 + axis::X_TICKS_HEIGHT;
    let build = |legend_rows: f64| -> (Rect, Axis, Axis, Ticks, Ticks, Fitted) {
        let plot_top = top + legend_rows;
        let plot_h = (frame.bottom() - bottom_room - plot_top).max(20.0);
        let y_ticks = axis::y_ticks(ys.0, ys.1, plot_h);
        let y_label = text::fit(&panel.y_label, axis::LABEL_FONT, plot_h, 2, 9.0);
        let left = (frame.x + 8.0 + y_label.height() + 6.0 + axis::labels_width(&y_ticks) + axis::TICK_LEN + 5.0)
            .max(min_left);
        let right = frame.right() - 16.0;
        let plot = Rect {
            x: left,
            y: plot_top,
            w: (right - left).max(20.0),
            h: plot_h,
        };
        let x_ticks = axis::x_ticks(xs.0, xs.1, plot.w);
        let x = Axis {
            lo: xs.0,
            hi: xs.1,
            p_lo: plot.x,
            p_hi: plot.right(),
        };
        let y = Axis {
            lo: ys.0,
            hi: ys.1,
            p_lo: plot.bottom(),
            p_hi: plot.y,
        };
        (plot, x, y, x_ticks, y_ticks, y_label)
    };
    let entries = entries(panel, &colours);
    let (plot, x, y, x_ticks, y_ticks, y_label) = build(0.0);
    let mut out = Layout {
        frame,
        plot,
        x,
        y,
        x_ticks,
        y_ticks,
        title,
        x_label,
        y_label,
        colours,
        entries,
        legend: LegendPlace::None,
    };
    if out.entries.len() < 2 {
        return out;
    }
    let size = legend::box_size(&out.entries);
    if let Some(r) = legend::place_inside(out.plot, size, &marks(panel, &out.x, &out.y)) {
        out.legend = LegendPlace::Inside(r);
        return out;
    }
    // no free place inside: rows above the plotting area, which shrinks
    let rows = legend::rows(&out.entries, out.plot.w);
    let h = legend::rows_height(rows.len());
    let (plot, x, y, x_ticks, y_ticks, y_label) = build(h);
    out.legend = LegendPlace::Above(
        Rect {
            x: plot.x,
            y: plot.y - h,
            w: plot.w,
            h: h - 2.0,
        },
        rows,
    );
    out.plot = plot;
    out.x = x;
    out.y = y;
    out.x_ticks = x_ticks;
    out.y_ticks = y_ticks;
    out.y_label = y_label;
    out
}

/// Draws `panel` with its layout.
pub fn draw(svg: &mut Svg, panel: &Panel, l: &Layout) {
    let f = l.frame;
    axis::centred_lines(svg, f.x + 0.5 * f.w, f.y + 6.0, &l.title);
    axis::frame_and_grid(svg, l.plot, &l.x, &l.x_ticks, &l.y, &l.y_ticks, true);
    let clip = svg.next_id("clip");
    svg.clip(&clip, l.plot.inflate(DOT + 1.0));
    svg.open(&format!("clip-path=\"url(#{clip})\""));
    let px = |p: &(f64, f64)| (l.x.px(p.0), l.y.px(p.1));
    // reference lines under the data, then lines, dots on top of every line
    for style in [Style::Reference, Style::Line] {
        for (i, s) in panel.series.iter().enumerate() {
            if s.style != style {
                continue;
            }
            let (width, attrs) = match style {
                Style::Reference => (REFERENCE, "class=\"data\" stroke-dasharray=\"7 4\""),
                _ => (LINE, "class=\"data\""),
            };
            for run in s.points.split(|p| !(p.0.is_finite() && p.1.is_finite())) {
                let pts: Vec<(f64, f64)> = run.iter().map(px).collect();
                if pts.len() == 1 {
                    svg.circle(pts[0], 0.5 * width, l.colours[i], None, "class=\"data\"");
                } else {
                    svg.polyline(&pts, l.colours[i], width, attrs);
                }
            }
        }
    }
    for (i, s) in panel.series.iter().enumerate() {
        if s.style != Style::Points {
            continue;
        }
        let r = dot_radius(s);
        for p in s.points.iter().filter(|p| p.0.is_finite() && p.1.is_finite()) {
            svg.circle(px(p), r, l.colours[i], Some((Rgb(40, 40, 40), 0.7)), "class=\"data\"");
        }
    }
    svg.close();
    axis::tick_labels(svg, l.plot, &l.x, &l.x_ticks, &l.y, &l.y_ticks);
    let x_label_top = l.plot.bottom() + axis::X_TICKS_HEIGHT + 4.0;
    axis::centred_lines(svg, l.plot.x + 0.5 * l.plot.w, x_label_top, &l.x_label);
    axis::rotated_lines(svg, f.x + 8.0, l.plot.y + 0.5 * l.plot.h, &l.y_label);
    match &l.legend {
        LegendPlace::None => {}
        LegendPlace::Inside(r) => legend::draw_box(svg, *r, &l.entries),
        LegendPlace::Above(r, rows) => legend::draw_rows(svg, r.x, r.y, rows, &l.entries),
    }
}
