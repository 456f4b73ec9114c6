//! A small SVG writer: the few elements the plots use, coordinates in
//! pixels (origin top left, y down), numbers to 0.01 px.
//!
//! Classes the browser test reads (`.ci/browser_test.py`): `legend` on a
//! legend's group, `legend-box` on its frame, `data` on every plotted mark
//! (polylines and dots), `plot-area` on the frame of a plotting area.

use std::fmt::Write;

/// An RGB colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rgb(pub u8, pub u8, pub u8);

impl Rgb {
    /// `#rrggbb`
    pub fn hex(self) -> String {
        format!("#{:02x}{:02x}{:02x}", self.0, self.1, self.2)
    }
}

pub const BLACK: Rgb = Rgb(0, 0, 0);

/// Escapes text for SVG/XML content and attributes.
pub fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A number for an attribute: at most two decimals, no trailing zeros, no "-0".
pub fn n(v: f64) -> String {
    let r = (v * 100.0).round() / 100.0;
    if r == 0.0 {
        return "0".into();
    }
    let s = format!("{r:.2}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// A rectangle in pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rect {
    pub x: f64,
    pub y: f64,
    pub w: f64,
    pub h: f64,
}

impl Rect {
    pub fn right(&self) -> f64 {
        self.x + self.w
    }
    pub fn bottom(&self) -> f64 {
        self.y + self.h
    }
    /// The rectangle grown by `d` on every side.
    pub fn inflate(&self, d: f64) -> Rect {
        Rect {
            x: self.x - d,
            y: self.y - d,
            w: self.w + 2.0 * d,
            h: self.h + 2.0 * d,
        }
    }
    /// Whether the two rectangles share interior points.
    #[cfg(test)]
    pub fn overlaps(&self, o: &Rect) -> bool {
        self.x < o.right() && o.x < self.right() && self.y < o.bottom() && o.y < self.bottom()
    }
    /// Whether `o` lies inside this rectangle (edges included).
    #[cfg(test)]
    pub fn contains(&self, o: &Rect) -> bool {
        o.x >= self.x - 1e-9
            && o.y >= self.y - 1e-9
            && o.right() <= self.right() + 1e-9
            && o.bottom() <= self.bottom() + 1e-9
    }
}

/// Horizontal text anchor.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Anchor {
    Start,
    Middle,
    End,
}

/// An SVG document being written.
pub struct Svg {
    width: f64,
    height: f64,
    title: String,
    defs: String,
    body: String,
    ids: usize,
}

impl Svg {
    /// A white document of the given size; `title` becomes its `<title>`
    /// (the whole title, however the drawn one is wrapped).
    pub fn new(width: f64, height: f64, title: &str) -> Self {
        Svg {
            width,
            height,
            title: title.to_string(),
            defs: String::new(),
            body: String::new(),
            ids: 0,
        }
    }

    /// A new id, unique in the document, starting with `prefix`.
    pub fn next_id(&mut self, prefix: &str) -> String {
        self.ids += 1;
        format!("{prefix}{}", self.ids)
    }

    /// A clipping rectangle for later elements (`clip-path="url(#id)"`).
    pub fn clip(&mut self, id: &str, r: Rect) {
        let _ = write!(
            self.defs,
            "<clipPath id=\"{id}\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/></clipPath>",
            n(r.x),
            n(r.y),
            n(r.w),
            n(r.h)
        );
    }

    /// A vertical linear gradient from `stops` (offset 0 at the bottom).
    pub fn vertical_gradient(&mut self, id: &str, stops: &[(f64, Rgb)]) {
        let _ = write!(
            self.defs,
            "<linearGradient id=\"{id}\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">"
        );
        for (o, c) in stops {
            let _ = write!(self.defs, "<stop offset=\"{}\" stop-color=\"{}\"/>", n(*o), c.hex());
        }
        self.defs.push_str("</linearGradient>");
    }

    /// Opens a group with the given attributes (`class="…"` etc.).
    pub fn open(&mut self, attrs: &str) {
        let _ = writeln!(self.body, "<g {attrs}>");
    }

    /// Closes the last group.
    pub fn close(&mut self) {
        self.body.push_str("</g>\n");
    }

    /// A rectangle; `fill` an SVG paint (`#rrggbb`, `none`, `url(#id)`).
    pub fn rect(&mut self, r: Rect, fill: &str, stroke: Option<(Rgb, f64)>, attrs: &str) {
        let _ = write!(
            self.body,
            "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{fill}\"",
            n(r.x),
            n(r.y),
            n(r.w),
            n(r.h)
        );
        if let Some((c, w)) = stroke {
            let _ = write!(self.body, " stroke=\"{}\" stroke-width=\"{}\"", c.hex(), n(w));
        }
        if !attrs.is_empty() {
            let _ = write!(self.body, " {attrs}");
        }
        self.body.push_str("/>\n");
    }

    /// A polyline of at least two points.
    pub fn polyline(&mut self, pts: &[(f64, f64)], stroke: Rgb, width: f64, attrs: &str) {
        if pts.len() < 2 {
            return;
        }
        self.body.push_str("<polyline points=\"");
        for (i, (x, y)) in pts.iter().enumerate() {
            if i > 0 {
                self.body.push(' ');
            }
            let _ = write!(self.body, "{},{}", n(*x), n(*y));
        }
        let _ = write!(
            self.body,
            "\" fill=\"none\" stroke=\"{}\" stroke-width=\"{}\" stroke-linejoin=\"round\"",
            stroke.hex(),
            n(width)
        );
        if !attrs.is_empty() {
            let _ = write!(self.body, " {attrs}");
        }
        self.body.push_str("/>\n");
    }

    /// Separate straight segments as one path.
    pub fn segments(&mut self, segs: &[[(f64, f64); 2]], stroke: Rgb, width: f64, attrs: &str) {
        if segs.is_empty() {
            return;
        }
        self.body.push_str("<path d=\"");
        for [p, q] in segs {
            let _ = write!(self.body, "M{},{}L{},{}", n(p.0), n(p.1), n(q.0), n(q.1));
        }
        let _ = write!(
            self.body,
            "\" fill=\"none\" stroke=\"{}\" stroke-width=\"{}\" stroke-linecap=\"square\"",
            stroke.hex(),
            n(width)
        );
        if !attrs.is_empty() {
            let _ = write!(self.body, " {attrs}");
        }
        self.body.push_str("/>\n");
    }

    /// A filled dot with an optional outline.
    pub fn circle(&mut self, c: (f64, f64), r: f64, fill: Rgb, stroke: Option<(Rgb, f64)>, attrs: &str) {
        let _ = write!(
            self.body,
            "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{}\"",
            n(c.0),
            n(c.1),
            n(r),
            fill.hex()
        );
        if let Some((s, w)) = stroke {
            let _ = write!(self.body, " stroke=\"{}\" stroke-width=\"{}\"", s.hex(), n(w));
        }
        if !attrs.is_empty() {
            let _ = write!(self.body, " {attrs}");
        }
        self.body.push_str("/>\n");
    }

    /// One line of text with its baseline at `y`; `rotate` turns it by −90°
    /// about (x, y) (a y-axis label reading upward).
    pub fn text(&mut self, x: f64, y: f64, s: &str, size: f64, anchor: Anchor, rotate: bool) {
        let a = match anchor {
            Anchor::Start => "start",
            Anchor::Middle => "middle",
            Anchor::End => "end",
        };
        let _ = write!(
            self.body,
            "<text x=\"{}\" y=\"{}\" font-size=\"{}\" text-anchor=\"{a}\"",
            n(x),
            n(y),
            n(size)
        );
        if rotate {
            let _ = write!(self.body, " transform=\"rotate(-90 {} {})\"", n(x), n(y));
        }
        let _ = writeln!(self.body, ">{}</text>", esc(s));
    }

    /// The document.
    pub fn finish(self) -> String {
        let (w, h) = (self.width.ceil(), self.height.ceil());
        format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" font-family=\"sans-serif\">\n<title>{}</title>\n<defs>{}</defs>\n<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n{}</svg>\n",
            esc(&self.title),
            self.defs,
            self.body
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short_and_never_negative_zero() {
        assert_eq!(n(1.0), "1");
        assert_eq!(n(1.256), "1.26");
        assert_eq!(n(-0.001), "0");
        assert_eq!(n(-2.5), "-2.5");
        assert_eq!(esc("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
    }

    #[test]
    fn rectangles_overlap_and_contain() {
        let a = Rect {
            x: 0.0,
            y: 0.0,
            w: 10.0,
            h: 10.0,
        };
        let b = Rect {
            x: 10.0,
            y: 0.0,
            w: 5.0,
            h: 5.0,
        };
        assert!(!a.overlaps(&b), "touching edges do not overlap");
        assert!(a.inflate(0.5).overlaps(&b));
        assert!(a.contains(&Rect {
            x: 1.0,
            y: 1.0,
            w: 9.0,
            h: 9.0
        }));
        assert!(!a.contains(&b));
    }
}
