//! Legends that do not cover the data: inside the plotting area only where
//! a box fits with no plotted mark under it (the corners first, then the
//! free place nearest a corner), otherwise in rows above the plotting area.

use super::svg::{Anchor, Rect, Rgb, Svg};
use super::text;

/// Legend font size \[px\].
pub const FONT: f64 = 11.0;
/// Height of one legend row \[px\].
pub const ROW: f64 = 16.0;
/// Padding inside the legend box \[px\].
pub const PAD: f64 = 6.0;
/// Length of a line swatch \[px\].
pub const SWATCH: f64 = 20.0;
/// Space kept between the box and any mark or the frame \[px\].
pub const CLEARANCE: f64 = 4.0;

/// How an entry's swatch is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Swatch {
    Line,
    Dot,
    Dashed,
}

/// One legend entry.
#[derive(Clone, Debug)]
pub struct Entry {
    pub name: String,
    pub colour: Rgb,
    pub swatch: Swatch,
}

/// A plotted mark in pixels, as the legend must avoid it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Mark {
    /// a dot of radius `r` (its outline included)
    Dot { c: (f64, f64), r: f64 },
    /// a stroke from `p` to `q` of half-width `hw`
    Segment { p: (f64, f64), q: (f64, f64), hw: f64 },
}

/// Whether segment p–q meets the rectangle (Liang–Barsky clipping).
fn segment_meets(p: (f64, f64), q: (f64, f64), r: &Rect) -> bool {
    let (dx, dy) = (q.0 - p.0, q.1 - p.1);
    let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
    for (pi, qi) in [
        (-dx, p.0 - r.x),
        (dx, r.right() - p.0),
        (-dy, p.1 - r.y),
        (dy, r.bottom() - p.1),
    ] {
        if pi == 0.0 {
            if qi < 0.0 {
                return false;
            }
        } else {
            let t = qi / pi;
            if pi < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
            if t0 > t1 {
                return false;
            }
        }
    }
    true
}

impl Mark {
    /// Whether the mark touches the rectangle.
    pub fn meets(&self, r: &Rect) -> bool {
        match *self {
            Mark::Dot { c, r: rad } => {
                let dx = (r.x - c.0).max(0.0).max(c.0 - r.right());
                let dy = (r.y - c.1).max(0.0).max(c.1 - r.bottom());
                dx * dx + dy * dy < rad * rad
            }
            Mark::Segment { p, q, hw } => segment_meets(p, q, &r.inflate(hw)),
        }
    }
}

/// Width of one entry (swatch, gap, text) \[px\].
pub fn entry_width(e: &Entry) -> f64 {
    SWATCH + 6.0 + text::width(&e.name, FONT)
}

/// Size of the boxed legend of `entries` \[px\].
pub fn box_size(entries: &[Entry]) -> (f64, f64) {
    let w = entries.iter().map(entry_width).fold(0.0, f64::max) + 2.0 * PAD;
    (w, entries.len() as f64 * ROW + 2.0 * PAD - 2.0)
}

/// The place for a legend box of `size` inside `plot` that no mark
/// touches (with [`CLEARANCE`] around it): a corner if one is free, else
/// the free place nearest a corner on an 8 px grid; `None` when there is
/// none.
pub fn place_inside(plot: Rect, size: (f64, f64), marks: &[Mark]) -> Option<Rect> {
    let inset = CLEARANCE + 2.0;
    let (x_lo, x_hi) = (plot.x + inset, plot.right() - inset - size.0);
    let (y_lo, y_hi) = (plot.y + inset, plot.bottom() - inset - size.1);
    if x_hi < x_lo || y_hi < y_lo {
        return None;
    }
    let free = |x: f64, y: f64| {
        let r = Rect {
            x,
            y,
            w: size.0,
            h: size.1,
        }
        .inflate(CLEARANCE);
        !marks.iter().any(|m| m.meets(&r))
    };
    // corners, upper ones first
    for (x, y) in [(x_hi, y_lo), (x_lo, y_lo), (x_hi, y_hi), (x_lo, y_hi)] {
        if free(x, y) {
            return Some(Rect {
                x,
                y,
                w: size.0,
                h: size.1,
            });
        }
    }
    let steps = |lo: f64, hi: f64| -> Vec<f64> {
        let n = ((hi - lo) / 8.0).floor() as usize;
        let mut v: Vec<f64> = (0..=n).map(|k| lo + k as f64 * 8.0).collect();
        v.push(hi);
        v
    };
    let (xs, ys) = (steps(x_lo, x_hi), steps(y_lo, y_hi));
    let corner_distance = |x: f64, y: f64| {
        let dx = (x - x_lo).min(x_hi - x);
        let dy = (y - y_lo).min(y_hi - y);
        dx.hypot(dy)
    };
    let mut candidates: Vec<(f64, f64)> = xs.iter().flat_map(|&x| ys.iter().map(move |&y| (x, y))).collect();
    candidates.sort_by(|a, b| corner_distance(a.0, a.1).total_cmp(&corner_distance(b.0, b.1)));
    candidates.into_iter().find(|&(x, y)| free(x, y)).map(|(x, y)| Rect {
        x,
        y,
        w: size.0,
        h: size.1,
    })
}

/// The entries in rows no wider than `max_w` (indices), for a legend
/// outside the plotting area.
pub fn rows(entries: &[Entry], max_w: f64) -> Vec<Vec<usize>> {
    let gap = 18.0;
    let mut rows: Vec<Vec<usize>> = Vec::new();
    let mut used = 0.0;
    for (i, e) in entries.iter().enumerate() {
        let w = entry_width(e);
        match rows.last_mut() {
            Some(row) if used + gap + w <= max_w => {
                row.push(i);
                used += gap + w;
            }
            _ => {
                rows.push(vec![i]);
                used = w;
            }
        }
    }
    rows
}

/// Height of a legend in `n` rows above the plotting area \[px\].
pub fn rows_height(n: usize) -> f64 {
    n as f64 * ROW + 4.0
}

fn draw_entry(svg: &mut Svg, x: f64, y_mid: f64, e: &Entry) {
    match e.swatch {
        Swatch::Line => svg.polyline(&[(x, y_mid), (x + SWATCH, y_mid)], e.colour, 2.0, ""),
        Swatch::Dashed => svg.polyline(
            &[(x, y_mid), (x + SWATCH, y_mid)],
            e.colour,
            1.5,
            "stroke-dasharray=\"7 4\"",
        ),
        Swatch::Dot => svg.circle(
            (x + 0.5 * SWATCH, y_mid),
            3.5,
            e.colour,
            Some((Rgb(40, 40, 40), 0.7)),
            "",
        ),
    }
    svg.text(
        x + SWATCH + 6.0,
        y_mid + 0.36 * FONT,
        &e.name,
        FONT,
        Anchor::Start,
        false,
    );
}

/// Draws a boxed legend at `r`.
pub fn draw_box(svg: &mut Svg, r: Rect, entries: &[Entry]) {
    svg.open("class=\"legend\"");
    svg.rect(
        r,
        "#ffffff",
        Some((Rgb(150, 150, 150), 1.0)),
        "fill-opacity=\"0.92\" class=\"legend-box\"",
    );
    for (i, e) in entries.iter().enumerate() {
        draw_entry(svg, r.x + PAD, r.y + PAD + (i as f64 + 0.5) * ROW - 1.0, e);
    }
    svg.close();
}

/// Draws a legend in rows from (x, top).
pub fn draw_rows(svg: &mut Svg, x: f64, top: f64, rows: &[Vec<usize>], entries: &[Entry]) {
    svg.open("class=\"legend legend-outside\"");
    for (k, row) in rows.iter().enumerate() {
        let mut cx = x;
        for &i in row {
            draw_entry(svg, cx, top + (k as f64 + 0.5) * ROW, &entries[i]);
            cx += entry_width(&entries[i]) + 18.0;
        }
    }
    svg.close();
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn marks_meet_rectangles() {
        let r = Rect {
            x: 10.0,
            y: 10.0,
            w: 10.0,
            h: 10.0,
        };
        let seg = |p, q| Mark::Segment { p, q, hw: 1.0 };
        assert!(seg((0.0, 15.0), (30.0, 15.0)).meets(&r), "through");
        assert!(seg((0.0, 9.5), (30.0, 9.5)).meets(&r), "its stroke grazes the box");
        assert!(!seg((0.0, 8.0), (30.0, 8.0)).meets(&r));
        assert!(!seg((0.0, 0.0), (5.0, 30.0)).meets(&r));
        assert!(seg((12.0, 12.0), (13.0, 13.0)).meets(&r), "inside");
        assert!(Mark::Dot { c: (8.0, 15.0), r: 3.0 }.meets(&r));
        assert!(!Mark::Dot { c: (6.0, 6.0), r: 3.0 }.meets(&r));
    }

    /// Data filling the upper left and upper right: the box goes to a lower
    /// corner; data everywhere: no place inside.
    #[test]
    fn the_box_goes_where_the_data_are_not() {
        let plot = Rect {
            x: 0.0,
            y: 0.0,
            w: 400.0,
            h: 200.0,
        };
        let top: Vec<Mark> = (0..=40)
            .map(|i| Mark::Dot {
                c: (10.0 * i as f64, 20.0),
                r: 3.0,
            })
            .collect();
        let r = place_inside(plot, (100.0, 40.0), &top).unwrap();
        assert!(r.y > 100.0, "{r:?}");
        let full: Vec<Mark> = (0..=40)
            .flat_map(|i| {
                (0..=20).map(move |j| Mark::Dot {
                    c: (10.0 * i as f64, 10.0 * j as f64),
                    r: 2.0,
                })
            })
            .collect();
        assert!(place_inside(plot, (100.0, 40.0), &full).is_none());
    }

    #[test]
    fn rows_fit_their_width() {
        let e = |n: &str| Entry {
            name: n.into(),
            colour: Rgb(0, 0, 0),
            swatch: Swatch::Line,
        };
        let entries: Vec<Entry> = ["left tread", "left flange", "right tread", "right flange"]
            .into_iter()
            .map(e)
            .collect();
        for max in [100.0, 250.0, 900.0] {
            for row in rows(&entries, max) {
                let w: f64 = row.iter().map(|&i| entry_width(&entries[i])).sum::<f64>() + 18.0 * (row.len() - 1) as f64;
                assert!(row.len() == 1 || w <= max);
            }
        }
        assert_eq!(rows(&entries, 900.0).len(), 1);
    }
}
