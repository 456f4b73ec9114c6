//! Heat maps: coloured cells over a plane, outlines drawn over them, a
//! colour bar. A map of a contact patch is drawn at equal scales (one
//! millimetre is as long across as along), so its shape is the patch's.

use super::axis::{self, Axis};
use super::colour;
use super::svg::{Anchor, Rect, Rgb, Svg};
use super::text::{self, Fitted};
use super::ticks::{self, Ticks};

/// How the plotting area's sides relate to the data.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Aspect {
    /// one data unit is as many pixels along x as along y; the plotting
    /// area is at most `max_height` px tall
    Equal { max_height: f64 },
    /// the plotting area fills a document `height` px tall
    Free { height: f64 },
}

/// One cell: a rectangle in data units and its value (≥ 0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cell {
    pub x0: f64,
    pub x1: f64,
    pub y0: f64,
    pub y1: f64,
    pub value: f64,
}

/// Segments in data units drawn over the cells.
#[derive(Clone, Debug)]
pub struct Overlay {
    pub segments: Vec<[(f64, f64); 2]>,
    pub colour: Rgb,
    pub width: f64,
}

/// A heat map.
#[derive(Clone, Debug)]
pub struct Map {
    /// the document's title
    pub title: String,
    /// what the colours and lines mean, with the map's numbers
    pub subtitle: String,
    pub x_label: String,
    pub y_label: String,
    /// the colour bar's label, with unit
    pub unit: String,
    /// the data box the plotting area shows
    pub x_range: (f64, f64),
    pub y_range: (f64, f64),
    pub cells: Vec<Cell>,
    /// the value at the top of the colour scale
    pub vmax: f64,
    /// drawn over the cells, in order
    pub overlays: Vec<Overlay>,
    pub aspect: Aspect,
    /// the document's width \[px\]
    pub width: f64,
}

/// Title font size \[px\] (before fitting).
pub const TITLE_FONT: f64 = 16.0;
/// Subtitle font size \[px\] (before fitting).
pub const SUBTITLE_FONT: f64 = 12.0;
/// Width of the colour bar \[px\].
const BAR: f64 = 18.0;
/// The colour bar's least height \[px\].
const BAR_MIN_HEIGHT: f64 = 160.0;

/// The layout of a map.
#[derive(Clone, Debug)]
pub struct Layout {
    pub width: f64,
    pub height: f64,
    pub plot: Rect,
    pub x: Axis,
    pub y: Axis,
    pub x_ticks: Ticks,
    pub y_ticks: Ticks,
    pub bar: Rect,
    pub bar_ticks: Ticks,
    pub title: Fitted,
    pub subtitle: Fitted,
    pub x_label: Fitted,
    pub y_label: Fitted,
    pub unit: Fitted,
}

/// Lays out a map (module docs).
pub fn layout(m: &Map) -> Layout {
    let w = m.width;
    let title = text::fit(&m.title, TITLE_FONT, w - 24.0, 2, 11.0);
    let subtitle = text::fit(&m.subtitle, SUBTITLE_FONT, w - 40.0, 3, 9.5);
    let top = 8.0 + title.height() + 4.0 + subtitle.height() + 10.0;
    let (dx, dy) = (m.x_range.1 - m.x_range.0, m.y_range.1 - m.y_range.0);
    let vmax = m.vmax.max(1e-300);
    let bar_ticks = ticks::linear(0.0, vmax, 6);
    let bar_room = 22.0 + BAR + axis::TICK_LEN + 4.0 + axis::labels_width(&bar_ticks) + 8.0 + 18.0;
    // the y tick labels' width depends on the ticks, which depend on the height: estimate from the data
    let y_probe = ticks::linear(m.y_range.0, m.y_range.1, 8);
    let left_room = 10.0 + 18.0 + axis::labels_width(&y_probe) + axis::TICK_LEN + 6.0;
    let bottom_room = axis::X_TICKS_HEIGHT + 6.0 + 1.25 * axis::LABEL_FONT * 2.0 + 8.0;
    let max_w = (w - left_room - bar_room - 10.0).max(40.0);
    let (plot_w, plot_h) = match m.aspect {
        Aspect::Equal { max_height } => {
            let s = (max_w / dx).min(max_height / dy);
            (s * dx, s * dy)
        }
        Aspect::Free { height } => (max_w, (height - top - bottom_room).max(60.0)),
    };
    // centre the plot and its colour bar in the width
    let used = left_room + plot_w + bar_room;
    let x0 = ((w - used) / 2.0).max(0.0) + left_room;
    let plot = Rect {
        x: x0,
        y: top,
        w: plot_w,
        h: plot_h,
    };
    let x = Axis {
        lo: m.x_range.0,
        hi: m.x_range.1,
        p_lo: plot.x,
        p_hi: plot.right(),
    };
    let y = Axis {
        lo: m.y_range.0,
        hi: m.y_range.1,
        p_lo: plot.bottom(),
        p_hi: plot.y,
    };
    let (mut x_ticks, mut y_ticks) = (axis::x_ticks(x.lo, x.hi, plot.w), axis::y_ticks(y.lo, y.hi, plot.h));
    if matches!(m.aspect, Aspect::Equal { .. }) {
        // one step on both axes: the grid is square
        let step = x_ticks.step.max(y_ticks.step);
        x_ticks = with_step(x.lo, x.hi, step);
        y_ticks = with_step(y.lo, y.hi, step);
    }
    let bar_h = plot_h.max(BAR_MIN_HEIGHT);
    let bar = Rect {
        x: plot.right() + 22.0,
        y: top,
        w: BAR,
        h: bar_h,
    };
    let x_label = text::fit(&m.x_label, axis::LABEL_FONT, plot_w.max(160.0), 2, 9.0);
    let y_label = text::fit(&m.y_label, axis::LABEL_FONT, plot_h.max(60.0), 1, 8.0);
    let unit = text::fit(&m.unit, axis::LABEL_FONT, bar_h, 1, 8.0);
    let height = (top + plot_h + axis::X_TICKS_HEIGHT + 6.0 + x_label.height() + 10.0).max(top + bar_h + 12.0);
    Layout {
        width: w,
        height,
        plot,
        x,
        y,
        x_ticks,
        y_ticks,
        bar,
        bar_ticks,
        title,
        subtitle,
        x_label,
        y_label,
        unit,
    }
}

/// Ticks at multiples of `step` in [lo, hi].
fn with_step(lo: f64, hi: f64, step: f64) -> Ticks {
    let k0 = (lo / step - 1e-9).ceil() as i64;
    let k1 = (hi / step + 1e-9).floor() as i64;
    let values: Vec<f64> = (k0..=k1)
        .map(|k| k as f64 * step)
        .map(|v| if v.abs() < 1e-9 * step { 0.0 } else { v })
        .collect();
    let labels = ticks::labels(&values, step);
    Ticks { values, labels, step }
}

/// Draws a map.
pub fn svg(m: &Map) -> String {
    let l = layout(m);
    let mut svg = Svg::new(l.width, l.height, &m.title);
    axis::centred_lines(&mut svg, 0.5 * l.width, 8.0, &l.title);
    axis::centred_lines(&mut svg, 0.5 * l.width, 8.0 + l.title.height() + 4.0, &l.subtitle);
    axis::frame_and_grid(&mut svg, l.plot, &l.x, &l.x_ticks, &l.y, &l.y_ticks, true);
    let clip = svg.next_id("clip");
    svg.clip(&clip, l.plot);
    svg.open(&format!("clip-path=\"url(#{clip})\" shape-rendering=\"crispEdges\""));
    let vmax = m.vmax.max(1e-300);
    for c in &m.cells {
        let (px0, px1) = (l.x.px(c.x0), l.x.px(c.x1));
        let (py0, py1) = (l.y.px(c.y0), l.y.px(c.y1));
        // a little wider and taller than the cell, so that no seam of
        // background shows between neighbours however edges are rounded
        let r = Rect {
            x: px0.min(px1),
            y: py0.min(py1) - 0.5,
            w: (px1 - px0).abs() + 0.5,
            h: (py1 - py0).abs() + 0.5,
        };
        svg.rect(r, &colour::viridis(c.value / vmax).hex(), None, "");
    }
    svg.close();
    svg.open(&format!("clip-path=\"url(#{clip})\""));
    for o in &m.overlays {
        let segs: Vec<[(f64, f64); 2]> = o
            .segments
            .iter()
            .map(|[p, q]| [(l.x.px(p.0), l.y.px(p.1)), (l.x.px(q.0), l.y.px(q.1))])
            .collect();
        svg.segments(&segs, o.colour, o.width, "class=\"outline\"");
    }
    svg.close();
    // the frame again over the cells
    svg.rect(l.plot, "none", Some((Rgb(80, 80, 80), 1.0)), "");
    axis::tick_labels(&mut svg, l.plot, &l.x, &l.x_ticks, &l.y, &l.y_ticks);
    axis::centred_lines(
        &mut svg,
        l.plot.x + 0.5 * l.plot.w,
        l.plot.bottom() + axis::X_TICKS_HEIGHT + 6.0,
        &l.x_label,
    );
    let y_label_left = l.plot.x - axis::TICK_LEN - 6.0 - axis::labels_width(&l.y_ticks) - 6.0 - 1.25 * l.y_label.size;
    axis::rotated_lines(&mut svg, y_label_left, l.plot.y + 0.5 * l.plot.h, &l.y_label);
    // colour bar
    let grad = svg.next_id("viridis");
    svg.vertical_gradient(&grad, &colour::viridis_stops());
    svg.rect(l.bar, &format!("url(#{grad})"), Some((Rgb(80, 80, 80), 1.0)), "");
    let bar_axis = Axis {
        lo: 0.0,
        hi: vmax,
        p_lo: l.bar.bottom(),
        p_hi: l.bar.y,
    };
    let mut segs = Vec::new();
    for (v, s) in l.bar_ticks.values.iter().zip(&l.bar_ticks.labels) {
        let p = bar_axis.px(*v);
        segs.push([(l.bar.right(), p), (l.bar.right() + axis::TICK_LEN, p)]);
        svg.text(
            l.bar.right() + axis::TICK_LEN + 3.0,
            p + 0.36 * axis::TICK_FONT,
            s,
            axis::TICK_FONT,
            Anchor::Start,
            false,
        );
    }
    svg.segments(&segs, Rgb(80, 80, 80), 1.0, "");
    let unit_left = l.bar.right() + axis::TICK_LEN + 4.0 + axis::labels_width(&l.bar_ticks) + 6.0;
    axis::rotated_lines(&mut svg, unit_left, l.bar.y + 0.5 * l.bar.h, &l.unit);
    svg.finish()
}

/// An ellipse of semi-axes a, b about the origin as segments.
pub fn ellipse(a: f64, b: f64) -> Vec<[(f64, f64); 2]> {
    let n = 240;
    let p = |k: usize| {
        let t = std::f64::consts::TAU * k as f64 / n as f64;
        (a * t.cos(), b * t.sin())
    };
    (0..n).map(|k| [p(k), p(k + 1)]).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn map(x: (f64, f64), y: (f64, f64), aspect: Aspect) -> Map {
        Map {
            title: "t".into(),
            subtitle: "s".into(),
            x_label: "x [mm]".into(),
            y_label: "y [mm]".into(),
            unit: "p [MPa]".into(),
            x_range: x,
            y_range: y,
            cells: vec![Cell {
                x0: x.0,
                x1: x.1,
                y0: y.0,
                y1: y.1,
                value: 1.0,
            }],
            vmax: 1.0,
            overlays: Vec::new(),
            aspect,
            width: 900.0,
        }
    }

    /// Wide, tall and square patches: as many pixels per millimetre
    /// across as along, inside the document and the height limit, and the
    /// grid's step the same on both axes.
    #[test]
    fn maps_have_aspect_one_to_one() {
        for (x, y) in [
            ((-4.0, 4.0), (-2.7, 2.7)),
            ((-6.5, 6.5), (-16.0, 10.0)),
            ((-20.0, 20.0), (-0.5, 0.5)),
            ((0.0, 1e-3), (0.0, 3e-3)),
        ] {
            let l = layout(&map(x, y, Aspect::Equal { max_height: 620.0 }));
            assert!((l.x.scale() / l.y.scale() - 1.0).abs() < 1e-12, "{x:?} {y:?}");
            assert!(l.plot.h <= 620.0 + 1e-9 && l.plot.right() <= 900.0 && l.plot.x >= 0.0);
            assert!(l.bar.right() < 900.0 && l.plot.bottom() < l.height);
            assert_eq!(l.x_ticks.step, l.y_ticks.step);
        }
        // a free map fills its height
        let l = layout(&map((0.0, 1.0), (0.0, 10.0), Aspect::Free { height: 560.0 }));
        assert!((l.height - 560.0).abs() < 40.0 && l.x.scale() / l.y.scale() > 5.0);
    }

    #[test]
    fn the_document_has_its_title_and_cells() {
        let s = svg(&map((-1.0, 1.0), (-1.0, 1.0), Aspect::Equal { max_height: 400.0 }));
        assert!(s.starts_with("<svg") && s.contains("<title>t</title>") && s.contains("p [MPa]"));
        assert!(s.contains(&colour::viridis(1.0).hex()));
    }
}
