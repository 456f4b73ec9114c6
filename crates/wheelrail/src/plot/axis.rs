//! Axes: the map from data to pixels, and the frame, grid, ticks and
//! labels of a plotting area, the same for line plots and maps.

use super::svg::{Anchor, Rect, Rgb, Svg};
use super::text::{self, Fitted};
use super::ticks::Ticks;

/// Tick label font size \[px\].
pub const TICK_FONT: f64 = 11.0;
/// Axis label font size \[px\] (before fitting).
pub const LABEL_FONT: f64 = 12.0;
/// Length of a tick mark outside the frame \[px\].
pub const TICK_LEN: f64 = 4.0;

/// A linear map from the data interval [lo, hi] to the pixel interval
/// [p_lo, p_hi] (p_hi < p_lo for a y axis, which grows upward).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Axis {
    pub lo: f64,
    pub hi: f64,
    pub p_lo: f64,
    pub p_hi: f64,
}

impl Axis {
    /// The pixel of data value `v`.
    pub fn px(&self, v: f64) -> f64 {
        self.p_lo + (v - self.lo) / (self.hi - self.lo) * (self.p_hi - self.p_lo)
    }
    /// Pixels per data unit (absolute).
    #[cfg(test)]
    pub fn scale(&self) -> f64 {
        ((self.p_hi - self.p_lo) / (self.hi - self.lo)).abs()
    }
}

/// The data range of `values` with 5 % padding; a flat or empty set gets
/// a readable range around its value.
pub fn padded_range(values: impl Iterator<Item = f64>) -> (f64, f64) {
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

/// The most x ticks whose labels do not crowd each other over `width` px.
pub fn x_ticks(lo: f64, hi: f64, width: f64) -> Ticks {
    let mut n = ((width / 70.0) as usize).clamp(2, 12);
    loop {
        let t = super::ticks::linear(lo, hi, n);
        let widest = t.labels.iter().map(|l| text::width(l, TICK_FONT)).fold(0.0, f64::max);
        let spacing = t.step / (hi - lo) * width;
        if spacing >= widest + 12.0 || n <= 2 {
            return t;
        }
        n -= 1;
    }
}

/// Y ticks about 45 px apart over `height` px.
pub fn y_ticks(lo: f64, hi: f64, height: f64) -> Ticks {
    super::ticks::linear(lo, hi, ((height / 45.0) as usize).clamp(2, 10))
}

/// The width of the widest tick label \[px\].
pub fn labels_width(t: &Ticks) -> f64 {
    t.labels.iter().map(|l| text::width(l, TICK_FONT)).fold(0.0, f64::max)
}

/// Draws grid lines at the ticks inside `plot`, then the frame.
pub fn frame_and_grid(svg: &mut Svg, plot: Rect, x: &Axis, xt: &Ticks, y: &Axis, yt: &Ticks, grid: bool) {
    if grid {
        let mut segs = Vec::new();
        for v in &xt.values {
            let p = x.px(*v);
            segs.push([(p, plot.y), (p, plot.bottom())]);
        }
        for v in &yt.values {
            let p = y.px(*v);
            segs.push([(plot.x, p), (plot.right(), p)]);
        }
        svg.segments(&segs, Rgb(228, 228, 228), 1.0, "");
    }
    svg.rect(plot, "none", Some((Rgb(80, 80, 80), 1.0)), "class=\"plot-area\"");
}

/// Draws the tick marks and labels below and left of `plot`.
pub fn tick_labels(svg: &mut Svg, plot: Rect, x: &Axis, xt: &Ticks, y: &Axis, yt: &Ticks) {
    let mut segs = Vec::new();
    for (v, l) in xt.values.iter().zip(&xt.labels) {
        let p = x.px(*v);
        segs.push([(p, plot.bottom()), (p, plot.bottom() + TICK_LEN)]);
        svg.text(
            p,
            plot.bottom() + TICK_LEN + 2.0 + 0.9 * TICK_FONT,
            l,
            TICK_FONT,
            Anchor::Middle,
            false,
        );
    }
    for (v, l) in yt.values.iter().zip(&yt.labels) {
        let p = y.px(*v);
        segs.push([(plot.x - TICK_LEN, p), (plot.x, p)]);
        svg.text(
            plot.x - TICK_LEN - 3.0,
            p + 0.36 * TICK_FONT,
            l,
            TICK_FONT,
            Anchor::End,
            false,
        );
    }
    svg.segments(&segs, Rgb(80, 80, 80), 1.0, "");
}

/// Height below the frame taken by x tick labels \[px\].
pub const X_TICKS_HEIGHT: f64 = TICK_LEN + 2.0 + 1.2 * TICK_FONT;

/// Draws fitted lines of text centred at `cx`, the first line's top at `top`.
pub fn centred_lines(svg: &mut Svg, cx: f64, top: f64, f: &Fitted) {
    for (i, l) in f.lines.iter().enumerate() {
        svg.text(
            cx,
            top + f.size * (0.95 + 1.25 * i as f64),
            l,
            f.size,
            Anchor::Middle,
            false,
        );
    }
}

/// Draws fitted lines rotated to read upward, centred at height `cy`, the
/// first line's left edge at `left`.
pub fn rotated_lines(svg: &mut Svg, left: f64, cy: f64, f: &Fitted) {
    for (i, l) in f.lines.iter().enumerate() {
        svg.text(
            left + f.size * (0.95 + 1.25 * i as f64),
            cy,
            l,
            f.size,
            Anchor::Middle,
            true,
        );
    }
}
