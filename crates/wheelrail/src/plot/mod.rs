//! SVG plots, in one style for every command and the report.
//!
//! * [`lines`]: line and dot panels, alone ([`panel_svg`]) or stacked
//!   under one title ([`stacked_svg`]);
//! * [`map`]: heat maps with outlines and a colour bar, at equal scales
//!   for contact patches ([`heat_map_svg`], and the traction maps of
//!   [`traction`]);
//! * [`legend`]: a legend goes inside the plotting area only where no
//!   plotted mark is under it, otherwise in rows above it;
//! * [`text`]: titles, captions and labels are wrapped (or set smaller) to
//!   fit their width, never clipped;
//! * [`ticks`]: round ticks, labels with the decimals the step needs, no
//!   "−0";
//! * [`axis`], [`colour`], [`svg`]: the shared pieces.
//!
//! Every document carries its whole title in `<title>`, and classes the
//! browser test checks (`legend`, `legend-box`, `data`, `plot-area`;
//! `svg.rs`).

pub mod axis;
pub mod colour;
pub mod legend;
pub mod lines;
pub mod map;
pub mod svg;
pub mod text;
pub mod ticks;
pub mod traction;

use anyhow::Result;
use svg::{Rect, Svg};
pub use traction::traction_map_svg;

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Style {
    /// a polyline; NaN values break the line
    Line,
    /// dots, for quantities that jump (contact positions) and for
    /// reference values; drawn over every line
    Points,
    /// a thin dashed line under the data: a level or limit to compare
    /// with (the flange-contact shift x_f)
    Reference,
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
    /// A reference line (dashed, under the data).
    pub fn reference(name: &str, points: Vec<(f64, f64)>) -> Self {
        Series {
            name: name.into(),
            points,
            style: Style::Reference,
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

/// Font size of a stacked document's title \[px\] (before fitting).
pub const DOC_TITLE_FONT: f64 = 17.0;

/// Renders panels stacked vertically under one title into one SVG
/// document, each panel `panel_height` px tall.
pub fn stacked_svg(title: &str, panels: &[Panel], width: u32, panel_height: u32) -> Result<String> {
    let w = width as f64;
    let head = text::fit(title, DOC_TITLE_FONT, w - 24.0, 2, 11.0);
    let top = 8.0 + head.height() + 4.0;
    let ph = panel_height as f64;
    let mut doc = Svg::new(w, top + ph * panels.len() as f64, title);
    axis::centred_lines(&mut doc, 0.5 * w, 8.0, &head);
    let frame = |k: usize| Rect {
        x: 0.0,
        y: top + k as f64 * ph,
        w,
        h: ph,
    };
    let colours = document_colours(panels);
    // the plotting areas line up under each other
    let left = (0..panels.len())
        .map(|k| lines::layout(&panels[k], frame(k), 0.0, &colours[k]).plot.x)
        .fold(0.0, f64::max);
    for (k, p) in panels.iter().enumerate() {
        lines::draw(&mut doc, p, &lines::layout(p, frame(k), left, &colours[k]));
    }
    Ok(doc.finish())
}

/// The colours of the series of stacked panels: a name seen in an earlier
/// panel keeps its colour (one model, one colour, in every panel); any
/// other series takes its own index's colour if no series of the panel
/// holds it, else the first free one.
fn document_colours(panels: &[Panel]) -> Vec<Vec<svg::Rgb>> {
    let mut seen: Vec<(String, svg::Rgb)> = Vec::new();
    let mut out = Vec::new();
    for p in panels {
        let fixed: Vec<Option<svg::Rgb>> = p
            .series
            .iter()
            .map(|s| seen.iter().find(|(n, _)| *n == s.name).map(|(_, c)| *c))
            .collect();
        let mut taken: Vec<svg::Rgb> = fixed.iter().flatten().copied().collect();
        let mut cs = Vec::new();
        for (i, s) in p.series.iter().enumerate() {
            let c = fixed[i].unwrap_or_else(|| {
                let own = colour::series(i);
                let c = if taken.contains(&own) {
                    (0..colour::SERIES.len())
                        .map(colour::series)
                        .find(|c| !taken.contains(c))
                        .unwrap_or(own)
                } else {
                    own
                };
                taken.push(c);
                c
            });
            if !seen.iter().any(|(n, _)| *n == s.name) {
                seen.push((s.name.clone(), c));
            }
            cs.push(c);
        }
        out.push(cs);
    }
    out
}

/// Renders one panel as an SVG document; its title is the document's.
pub fn panel_svg(panel: &Panel, width: u32, height: u32) -> Result<String> {
    let frame = Rect {
        x: 0.0,
        y: 0.0,
        w: width as f64,
        h: height as f64,
    };
    let mut doc = Svg::new(frame.w, frame.h, &panel.title);
    lines::draw(&mut doc, panel, &lines::layout(panel, frame, 0.0, &[]));
    Ok(doc.finish())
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
/// axes are of different quantities, so the map fills its area (900 × 560).
pub fn heat_map_svg(m: &HeatMap) -> Result<String> {
    let half = |v: &[f64]| if v.len() > 1 { 0.5 * (v[1] - v[0]) } else { 0.5 };
    let (hx, hy) = (half(&m.xs), half(&m.ys));
    anyhow::ensure!(
        !m.xs.is_empty() && !m.ys.is_empty() && m.values.len() == m.xs.len() * m.ys.len(),
        "plot: a heat map needs nx · ny values"
    );
    let nx = m.xs.len();
    let cells = m
        .values
        .iter()
        .enumerate()
        .map(|(k, &v)| {
            let (x, y) = (m.xs[k % nx], m.ys[k / nx]);
            map::Cell {
                x0: x - hx,
                x1: x + hx,
                y0: y - hy,
                y1: y + hy,
                value: v,
            }
        })
        .collect();
    let vmax = m
        .values
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .fold(0.0_f64, f64::max);
    Ok(map::svg(&map::Map {
        title: m.title.clone(),
        subtitle: m.subtitle.clone(),
        x_label: m.x_desc.clone(),
        y_label: m.y_desc.clone(),
        unit: m.unit.clone(),
        x_range: (m.xs[0] - hx, m.xs[nx - 1] + hx),
        y_range: (m.ys[0] - hy, m.ys[m.ys.len() - 1] + hy),
        cells,
        vmax,
        overlays: Vec::new(),
        aspect: map::Aspect::Free { height: 560.0 },
        width: 900.0,
    }))
}

#[cfg(test)]
mod tests {
    use super::legend::Mark;
    use super::*;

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
        assert_eq!(
            svg.matches("<polyline").count(),
            2,
            "NaN must split the line in two (one series: no legend)"
        );
        assert!(!svg.contains("class=\"legend"));
    }

    /// One model, one colour: a series keeps the colour its name had in an
    /// earlier panel, even when a panel leaves a series out (the error
    /// panels of the creep-table section have no "exact" series).
    #[test]
    fn a_name_keeps_its_colour_across_panels() {
        let panel = |names: &[&str]| Panel {
            title: String::new(),
            x_label: String::new(),
            y_label: String::new(),
            series: names
                .iter()
                .map(|n| Series::line(n, vec![(0.0, 0.0), (1.0, 1.0)]))
                .collect(),
        };
        let c = document_colours(&[
            panel(&["exact", "table", "fastsim"]),
            panel(&["table", "fastsim"]),
            panel(&["left", "right"]),
        ]);
        assert_eq!(c[1], c[0][1..].to_vec());
        assert_eq!(c[2], vec![colour::series(0), colour::series(1)]);
    }

    /// A tiny seeded generator (xorshift64*), uniform in [0, 1).
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// Whether any plotted mark of the panel comes within `d` px of `r`,
    /// checked independently of the layout's own test: segments sampled
    /// every 0.25 px, each sample with the stroke's half-width.
    fn covered(panel: &Panel, l: &lines::Layout, r: &Rect, d: f64) -> bool {
        lines::marks(panel, &l.x, &l.y).iter().any(|m| match *m {
            Mark::Dot { c, r: rad } => {
                let dx = (r.x - c.0).max(0.0).max(c.0 - r.right());
                let dy = (r.y - c.1).max(0.0).max(c.1 - r.bottom());
                dx.hypot(dy) < rad + d
            }
            Mark::Segment { p, q, hw } => {
                let n = ((q.0 - p.0).hypot(q.1 - p.1) / 0.25).ceil().max(1.0) as usize;
                (0..=n).any(|k| {
                    let t = k as f64 / n as f64;
                    let (x, y) = (p.0 + t * (q.0 - p.0), p.1 + t * (q.1 - p.1));
                    x > r.x - hw - d && x < r.right() + hw + d && y > r.y - hw - d && y < r.bottom() + hw + d
                })
            }
        })
    }

    /// Seeded random panels (curves, level lines, scattered and clustered
    /// dots, a few to many series): the legend box never covers a data
    /// point or line, inside the plotting area; when it cannot go inside,
    /// it lies above the plotting area, outside it. Both placements occur.
    #[test]
    fn legend_never_overlaps_the_data() {
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        let (mut inside, mut above) = (0, 0);
        for case in 0..150 {
            let n_series = 2 + (rng.next() * 4.0) as usize;
            let mut series = Vec::new();
            for k in 0..n_series {
                let kind = (rng.next() * 4.0) as usize;
                let n = 5 + (rng.next() * 120.0) as usize;
                let (a, b, c) = (rng.next() * 4.0 - 2.0, rng.next() * 3.0, rng.next() * 10.0);
                let pts: Vec<(f64, f64)> = (0..n)
                    .map(|i| {
                        let x = i as f64 / (n - 1) as f64 * 10.0;
                        let y = match kind {
                            0 => a * x + b,
                            1 => b * (x + c).sin(),
                            2 => a,                        // a level line
                            _ => a + b * rng.next() * 4.0, // scatter
                        };
                        (x, y)
                    })
                    .collect();
                let name = format!("series {k} {}", "x".repeat((rng.next() * 20.0) as usize));
                series.push(if kind == 3 || k % 3 == 2 {
                    Series::points(&name, pts)
                } else {
                    Series::line(&name, pts)
                });
            }
            let panel = Panel {
                title: format!("case {case}"),
                x_label: "x [-]".into(),
                y_label: "y [-]".into(),
                series,
            };
            let frame = Rect {
                x: 0.0,
                y: 0.0,
                w: 500.0 + rng.next() * 500.0,
                h: 240.0 + rng.next() * 300.0,
            };
            let l = lines::layout(&panel, frame, 0.0, &[]);
            match &l.legend {
                lines::LegendPlace::Inside(r) => {
                    inside += 1;
                    assert!(l.plot.contains(r), "case {case}: inside the plotting area");
                    assert!(!covered(&panel, &l, r, 0.0), "case {case}: the legend covers data");
                }
                lines::LegendPlace::Above(r, _) => {
                    above += 1;
                    assert!(!r.overlaps(&l.plot) && r.bottom() <= l.plot.y, "case {case}");
                    assert!(frame.contains(r), "case {case}: in the frame");
                }
                lines::LegendPlace::None => panic!("case {case}: two or more series have a legend"),
            }
        }
        assert!(
            inside > 10 && above > 10,
            "both placements tested: {inside} inside, {above} above"
        );
    }

    /// The Figure 2 analogue's contact-position panel (issue #15: the legend
    /// hid the wheel's contact points at y = −12 … −9 mm): the dots of the
    /// left wheel fill the upper left, so the legend goes elsewhere.
    #[test]
    fn legend_leaves_the_upper_left_data_of_figure_2_visible() {
        let left: Vec<(f64, f64)> = (0..=240)
            .map(|i| {
                let y = -12.0 + 0.1 * i as f64;
                (
                    y,
                    if y < -6.3 {
                        22.0 + 0.3 * (y + 12.0)
                    } else {
                        14.0 - 2.0 * y
                    },
                )
            })
            .collect();
        let right: Vec<(f64, f64)> = left.iter().map(|&(y, s)| (-y, s)).collect();
        let panel = Panel {
            title: "contact position on the wheel".into(),
            x_label: "lateral shift y [mm]".into(),
            y_label: "s on the wheel [mm]".into(),
            series: vec![Series::points("left wheel", left), Series::points("right wheel", right)],
        };
        let frame = Rect {
            x: 0.0,
            y: 0.0,
            w: 900.0,
            h: 300.0,
        };
        let l = lines::layout(&panel, frame, 0.0, &[]);
        let r = match &l.legend {
            lines::LegendPlace::Inside(r) | lines::LegendPlace::Above(r, _) => *r,
            lines::LegendPlace::None => panic!("a legend"),
        };
        assert!(!covered(&panel, &l, &r, 0.0));
    }

    /// A stacked document: its whole title in `<title>`, each panel's
    /// legend group present, and no text element beyond the document's
    /// width by the width estimate.
    #[test]
    fn stacked_titles_fit_the_document() {
        let long = "Moas 1987, Example #1 contact: creep-force saturation, μ = 0.65: N = 15.5688 kN, a = 3.796 mm, b = 2.720 mm, and more words to make it too long for one line";
        let p = Panel {
            title: "longitudinal force on the wheel".into(),
            x_label: "normalised creepage".into(),
            y_label: "Fx/(μN)".into(),
            series: vec![
                Series::line("linear", vec![(0.0, 0.0), (1.0, -1.0)]),
                Series::line("fastsim", vec![(0.0, 0.0), (1.0, -0.5)]),
            ],
        };
        let s = stacked_svg(long, &[p.clone(), p], 900, 300).unwrap();
        assert!(s.contains(&format!("<title>{}</title>", svg::esc(long))));
        assert_eq!(s.matches("<g class=\"legend").count(), 2);
        for line in s.lines().filter(|l| l.starts_with("<text") && !l.contains("rotate")) {
            let x: f64 = line
                .split("x=\"")
                .nth(1)
                .unwrap()
                .split('"')
                .next()
                .unwrap()
                .parse()
                .unwrap();
            let size: f64 = line
                .split("font-size=\"")
                .nth(1)
                .unwrap()
                .split('"')
                .next()
                .unwrap()
                .parse()
                .unwrap();
            let content = line.split('>').nth(1).unwrap().split('<').next().unwrap();
            let w = text::width(content, size);
            let (lo, hi) = if line.contains("\"middle\"") {
                (x - 0.5 * w, x + 0.5 * w)
            } else if line.contains("\"end\"") {
                (x - w, x)
            } else {
                (x, x + w)
            };
            assert!(lo >= 0.0 && hi <= 900.0, "{line}");
        }
    }
}
