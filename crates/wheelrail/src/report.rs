//! The HTML report of `wheelrail reproduce`: numbered sections with a
//! table of contents, comparison tables (ours beside the thesis and an
//! exact reference) and numbered figures.
//!
//! How numbers are shown, in one place:
//!
//! * comparison values are held in SI base units and shown in SI (mm, MPa,
//!   N …), the thesis' values also in its own unit, in parentheses, where
//!   it used another ([`Unit`]);
//! * five significant digits; a value below 1e-9 of the largest in its row
//!   is round-off noise and shown as 0; a signed zero loses its sign;
//! * a column that would be "—" in every row is left out, and a reference
//!   source shared by every row is named once under the table;
//! * an input we changed on purpose is labelled so, not given a deviation.

use serde::Serialize;
use std::fmt::Write;

/// How a quantity's values are shown: the SI unit and, where the thesis
/// used another, the thesis' unit; each as a factor from the SI base unit
/// (m, Pa, N, …) the values are held in.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Unit {
    /// the SI unit shown ("" for a pure number)
    pub si: &'static str,
    /// shown value = base value × this
    pub si_factor: f64,
    /// the thesis' unit, if it used another
    pub thesis: Option<&'static str>,
    /// thesis value = base value × this
    pub thesis_factor: f64,
}

const INCH: f64 = wheelrail_core::units::INCH;
const FOOT: f64 = wheelrail_core::units::FOOT;
const KSI: f64 = 1e3 * wheelrail_core::units::PSI;
const LBF: f64 = wheelrail_core::units::LBF;

impl Unit {
    const fn new(si: &'static str, si_factor: f64, thesis: Option<&'static str>, thesis_factor: f64) -> Self {
        Unit {
            si,
            si_factor,
            thesis,
            thesis_factor,
        }
    }
    /// a pure number
    pub const NONE: Unit = Unit::new("", 1.0, None, 1.0);
    /// radians
    pub const RAD: Unit = Unit::new("rad", 1.0, None, 1.0);
    /// millimetres
    pub const MM: Unit = Unit::new("mm", 1e3, None, 1.0);
    /// millimetres, the thesis in inches
    pub const MM_IN: Unit = Unit::new("mm", 1e3, Some("in"), 1.0 / INCH);
    /// millimetres, the thesis in feet
    pub const MM_FT: Unit = Unit::new("mm", 1e3, Some("ft"), 1.0 / FOOT);
    /// metres, the thesis in feet
    pub const M_FT: Unit = Unit::new("m", 1.0, Some("ft"), 1.0 / FOOT);
    /// m/s, the thesis in ft/s
    pub const M_S_FT_S: Unit = Unit::new("m/s", 1.0, Some("ft/s"), 1.0 / FOOT);
    /// square millimetres, the thesis in square inches
    pub const MM2_IN2: Unit = Unit::new("mm²", 1e6, Some("in²"), 1.0 / (INCH * INCH));
    /// megapascals, the thesis in ksi
    pub const MPA_KSI: Unit = Unit::new("MPa", 1e-6, Some("ksi"), 1.0 / KSI);
    /// newtons, the thesis in pounds-force
    pub const N_LBF: Unit = Unit::new("N", 1.0, Some("lbf"), 1.0 / LBF);
    /// the thesis' Δ of eq. 2.6: m³/N, the thesis in in³/lbf
    pub const M3_PER_N_IN3_PER_LBF: Unit = Unit::new("m³/N", 1.0, Some("in³/lbf"), LBF / (INCH * INCH * INCH));

    /// " \[mm\]", or "" for a pure number.
    pub fn label(&self) -> String {
        match self.si {
            "" => String::new(),
            si => format!(" [{si}]"),
        }
    }
}

/// One row of a comparison table. Values are in SI base units.
#[derive(Clone, Debug, Serialize)]
pub struct Comparison {
    /// what is compared (its unit is `unit`)
    pub quantity: String,
    /// how the values are shown
    pub unit: Unit,
    /// our number
    pub ours: f64,
    /// the thesis' number, if it gives one
    pub thesis: Option<f64>,
    /// an exact or independent reference, if there is one
    pub reference: Option<f64>,
    /// where the reference comes from
    pub reference_source: Option<String>,
    /// our value is an input we changed on purpose from the thesis' (a
    /// deviation from it means nothing)
    pub changed_input: bool,
}

impl Comparison {
    /// A row with our value only.
    pub fn new(quantity: impl Into<String>, unit: Unit, ours: f64) -> Self {
        Comparison {
            quantity: quantity.into(),
            unit,
            ours,
            thesis: None,
            reference: None,
            reference_source: None,
            changed_input: false,
        }
    }
    /// With the thesis' value (SI base units).
    pub fn thesis(mut self, v: f64) -> Self {
        self.thesis = Some(v);
        self
    }
    /// With a reference value (SI base units) and its source.
    pub fn reference(mut self, v: f64, source: impl Into<String>) -> Self {
        self.reference = Some(v);
        self.reference_source = Some(source.into());
        self
    }
    /// Marks our value as an input changed on purpose.
    pub fn changed_input(mut self) -> Self {
        self.changed_input = true;
        self
    }
    /// Relative difference ours/thesis − 1 (none for a changed input).
    pub fn vs_thesis(&self) -> Option<f64> {
        if self.changed_input {
            return None;
        }
        self.thesis.map(|t| self.ours / t - 1.0)
    }
    /// Relative difference ours/reference − 1.
    pub fn vs_reference(&self) -> Option<f64> {
        self.reference.map(|r| self.ours / r - 1.0)
    }
}

/// The row of `rows` farthest from its reference or thesis value
/// (`by` is [`Comparison::vs_reference`] or [`Comparison::vs_thesis`]):
/// its quantity and the relative difference, for a section's "what this
/// shows" line.
pub fn worst(rows: &[Comparison], by: fn(&Comparison) -> Option<f64>) -> Option<(&str, f64)> {
    rows.iter()
        .filter_map(|r| by(r).filter(|d| d.is_finite()).map(|d| (r.quantity.as_str(), d)))
        .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
}

/// A relative difference as the comparison tables show it ("+2.00 %").
pub fn percent(d: f64) -> String {
    pct(Some(d))
}

/// Escapes text for HTML.
pub fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A number with five significant digits: positional from 1e-3 to 1e6,
/// with an exponent outside; 0 for a value below 1e-9 of `scale` (round-off
/// noise); never "-0".
pub fn num(v: f64, scale: f64) -> String {
    if !v.is_finite() {
        return if v.is_nan() { "—".into() } else { format!("{v}") };
    }
    if v == 0.0 || v.abs() < 1e-9 * scale.abs() {
        return "0".into();
    }
    let a = v.abs();
    let s = if (1e-3..1e6).contains(&a) {
        let digits = (4 - a.log10().floor() as i32).max(0) as usize;
        format!("{v:.digits$}")
    } else {
        let s = format!("{v:.4e}");
        s.replace("e-", "e−")
    };
    unsign_zero(&s)
}

/// A percentage to two decimals with its sign; "0.00 %" unsigned.
fn pct(v: Option<f64>) -> String {
    match v {
        Some(d) if d.is_finite() => {
            let s = format!("{:+.2} %", 100.0 * d);
            if s == "+0.00 %" || s == "-0.00 %" {
                "0.00 %".into()
            } else {
                s
            }
        }
        _ => "—".into(),
    }
}

/// Each space-separated token that is a signed zero ("-0", "-0.00",
/// "+0.0") without its sign.
pub fn unsign_zero(s: &str) -> String {
    s.split(' ')
        .map(|t| {
            let body = t.trim_start_matches(['-', '+', '−']);
            let zero = body.len() < t.len()
                && !body.is_empty()
                && body.starts_with('0')
                && body.chars().all(|c| c == '0' || c == '.');
            if zero {
                body.to_string()
            } else {
                t.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join(" ")
}

/// Whether a table cell holds a number (right-aligned, kept on one line).
fn numeric(cell: &str) -> bool {
    let t = cell.trim_start_matches(['+', '-', '−', '≈', ' ']);
    t.chars().next().is_some_and(|c| c.is_ascii_digit())
}

/// One section: its anchor, heading and figure numbers.
struct Section {
    id: String,
    title: String,
    figures: Vec<usize>,
    /// where in the body the heading ends (the "what this shows" line goes there)
    after_heading: usize,
    /// the section's "what this shows" line
    shows: Option<String>,
}

/// A report being built.
#[derive(Default)]
pub struct Report {
    body: String,
    sections: Vec<Section>,
    figures: usize,
}

impl Report {
    /// A numbered section heading (listed in the table of contents).
    pub fn heading(&mut self, text: &str) {
        let n = self.sections.len() + 1;
        let id = format!("s{n}");
        let _ = writeln!(self.body, "<h2 id=\"{id}\">{n}. {}</h2>", esc(text));
        self.sections.push(Section {
            id,
            title: text.to_string(),
            figures: Vec::new(),
            after_heading: self.body.len(),
            shows: None,
        });
    }
    /// The current section's "what this shows" line: what a reader should
    /// take from it, with its numbers. Shown right under the heading, so it
    /// may be given once the section's results are known.
    pub fn shows(&mut self, text: &str) {
        if let Some(sec) = self.sections.last_mut() {
            sec.shows = Some(text.to_string());
        }
    }
    /// A paragraph of plain text (escaped).
    pub fn para(&mut self, text: &str) {
        let _ = writeln!(self.body, "<p>{}</p>", esc(text));
    }
    /// A list of plain-text items.
    pub fn list(&mut self, items: &[String]) {
        self.body.push_str("<ul>\n");
        for i in items {
            let _ = writeln!(self.body, "<li>{}</li>", esc(i));
        }
        self.body.push_str("</ul>\n");
    }
    /// A comparison table (module docs for how numbers are shown).
    pub fn comparisons(&mut self, rows: &[Comparison]) {
        let any_thesis = rows.iter().any(|r| r.thesis.is_some());
        let any_reference = rows.iter().any(|r| r.reference.is_some());
        let any_thesis_unit = any_thesis && rows.iter().any(|r| r.thesis.is_some() && r.unit.thesis.is_some());
        let mut header = vec!["quantity", "wheelrail"];
        if any_thesis {
            header.extend(["thesis", "vs thesis"]);
        }
        // one source for every reference: said once, under the table
        let sources: Vec<&str> = rows.iter().filter_map(|r| r.reference_source.as_deref()).collect();
        let one_source = (rows.len() > 1 && sources.len() == rows.len() && sources.iter().all(|s| *s == sources[0]))
            .then(|| sources[0].to_string());
        if any_reference {
            header.extend(["reference", "vs reference"]);
            if one_source.is_none() {
                header.push("reference source");
            }
        }
        let body: Vec<Vec<String>> = rows
            .iter()
            .map(|r| {
                let scale = [Some(r.ours), r.thesis, r.reference]
                    .iter()
                    .flatten()
                    .fold(0.0_f64, |m, v| m.max(v.abs()));
                let si = |v: f64| num(v * r.unit.si_factor, scale * r.unit.si_factor);
                // the thesis' number also as it printed it, in its unit
                let as_printed = |v: f64| match r.unit.thesis {
                    Some(unit) => format!(
                        "{} ({} {unit})",
                        si(v),
                        wheelrail_core::fmt::Sig(v * r.unit.thesis_factor)
                    ),
                    None => si(v),
                };
                let mut row = vec![format!("{}{}", r.quantity, r.unit.label()), si(r.ours)];
                if any_thesis {
                    row.push(r.thesis.map(as_printed).unwrap_or_else(|| "—".into()));
                    row.push(if r.changed_input && r.thesis.is_some() {
                        "input, changed on purpose".into()
                    } else {
                        pct(r.vs_thesis())
                    });
                }
                if any_reference {
                    row.push(r.reference.map(si).unwrap_or_else(|| "—".into()));
                    row.push(pct(r.vs_reference()));
                    if one_source.is_none() {
                        row.push(r.reference_source.clone().unwrap_or_else(|| "—".into()));
                    }
                }
                row
            })
            .collect();
        if any_thesis_unit {
            self.body.push_str(
                "<p class=\"units\">Values in SI; the thesis' values also in its own units, in parentheses.</p>\n",
            );
        }
        self.table(&header, &body);
        if let Some(source) = one_source {
            let _ = writeln!(self.body, "<p class=\"units\">Reference: {}.</p>", esc(&source));
        }
    }
    /// A plain table of strings: columns of numbers right-aligned and kept
    /// on one line, signed zeros unsigned.
    pub fn table(&mut self, header: &[&str], rows: &[Vec<String>]) {
        let cols = header.len();
        let is_num: Vec<bool> = (0..cols)
            .map(|c| {
                let cells: Vec<&String> = rows
                    .iter()
                    .filter_map(|r| r.get(c))
                    .filter(|s| !s.is_empty() && s.as_str() != "—")
                    .collect();
                // numbers in most cells (a few words such as "no convergence" may stand among them)
                !cells.is_empty() && 2 * cells.iter().filter(|s| numeric(s)).count() > cells.len()
            })
            .collect();
        let class = |c: usize| {
            if is_num.get(c).copied().unwrap_or(false) {
                " class=\"num\""
            } else {
                ""
            }
        };
        // a table wider than a narrow window scrolls in its own box, not the page
        self.body.push_str("<div class=\"table\"><table><thead><tr>");
        for (c, h) in header.iter().enumerate() {
            let _ = write!(self.body, "<th{}>{}</th>", class(c), esc(h));
        }
        self.body.push_str("</tr></thead>\n<tbody>\n");
        for row in rows {
            self.body.push_str("<tr>");
            for (c, cell) in row.iter().enumerate() {
                let text = esc(&unsign_zero(cell));
                // prose may break after '/' and '_' (file paths, regime names), never inside a word
                let text = if is_num.get(c).copied().unwrap_or(false) {
                    text
                } else {
                    text.replace('/', "/<wbr>").replace('_', "_<wbr>")
                };
                let _ = write!(self.body, "<td{}>{}</td>", class(c), text);
            }
            self.body.push_str("</tr>\n");
        }
        self.body.push_str("</tbody></table></div>\n");
    }
    /// A numbered figure: an image file in the report folder and its
    /// caption; returns its number.
    pub fn figure(&mut self, file: &str, caption: &str) -> usize {
        self.figures += 1;
        let n = self.figures;
        if let Some(s) = self.sections.last_mut() {
            s.figures.push(n);
        }
        let _ = writeln!(
            self.body,
            "<figure id=\"fig{n}\"><img src=\"{}\" alt=\"Figure {n}: {}\"><figcaption><b>Figure {n}.</b> {}</figcaption></figure>",
            esc(file),
            esc(caption),
            esc(caption)
        );
        n
    }
    /// The table of contents: every section with its figures.
    fn contents(&self) -> String {
        let mut s = String::from("<nav class=\"toc\"><h2>Contents</h2>\n<ol>\n");
        for sec in &self.sections {
            let figs = match sec.figures.as_slice() {
                [] => String::new(),
                [one] => format!(" (<a href=\"#fig{one}\">Figure {one}</a>)"),
                [first, .., last] => {
                    format!(" (Figures <a href=\"#fig{first}\">{first}</a>–<a href=\"#fig{last}\">{last}</a>)")
                }
            };
            let _ = writeln!(s, "<li><a href=\"#{}\">{}</a>{figs}</li>", sec.id, esc(&sec.title));
        }
        s.push_str("</ol></nav>\n");
        s
    }
    /// The whole page.
    pub fn html(&self, title: &str, intro: &str) -> String {
        format!(
            "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{t}</title>\n<style>\n{css}</style></head><body>\n<h1>{t}</h1>\n<p>{i}</p>\n{toc}{b}</body></html>\n",
            t = esc(title),
            i = esc(intro),
            css = CSS,
            toc = self.contents(),
            b = self.body_with_shows()
        )
    }
    /// The body with each section's "what this shows" line under its heading.
    fn body_with_shows(&self) -> String {
        let mut out = String::with_capacity(self.body.len() + 256 * self.sections.len());
        let mut from = 0;
        for sec in &self.sections {
            if let Some(text) = &sec.shows {
                out.push_str(&self.body[from..sec.after_heading]);
                let _ = writeln!(
                    out,
                    "<p class=\"shows\"><strong>What this shows:</strong> {}</p>",
                    esc(text)
                );
                from = sec.after_heading;
            }
        }
        out.push_str(&self.body[from..]);
        out
    }
}

/// The page's style: tables with numbers right-aligned on one line and
/// headers aligned as their columns; for print, figures and table rows are
/// not split across pages.
const CSS: &str = "body{font-family:sans-serif;max-width:1000px;margin:2em auto;padding:0 1em;color:#222;line-height:1.4}
div.table{overflow-x:auto}
table{border-collapse:collapse;margin:1em 0}
td,th{border:1px solid #bbb;padding:3px 8px;text-align:left;vertical-align:top;overflow-wrap:break-word}
th{background:#eee}
td.num,th.num{text-align:right}
td.num{white-space:nowrap;overflow-wrap:normal}
p.units{font-size:90%;color:#555;margin-bottom:0}
p.shows{background:#f3f6fa;border-left:4px solid #5b7fa6;padding:0.4em 0.8em}
figure{margin:1.5em 0}
img{max-width:100%;height:auto;border:1px solid #ddd}
figcaption{font-size:90%;color:#444}
nav.toc ol{padding-left:1.5em}
@media print{body{max-width:none;margin:0}figure,tr,img{break-inside:avoid;page-break-inside:avoid}h2{break-after:avoid;page-break-after:avoid}nav.toc a{color:inherit;text-decoration:none}}
";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn comparison_differences_and_escaping() {
        let c = Comparison::new("a", Unit::MM_IN, 1.02 * INCH).thesis(INCH);
        assert!((c.vs_thesis().unwrap() - 0.02).abs() < 1e-12);
        let mut r = Report::default();
        r.comparisons(&[c]);
        r.para("a < b & c");
        let html = r.html("T", "i");
        assert!(html.contains("+2.00 %") && html.contains("a &lt; b &amp; c"));
        // SI with the thesis' unit in parentheses
        assert!(
            html.contains("a [mm]")
                && html.contains("<td class=\"num\">25.908</td><td class=\"num\">25.400 (1 in)</td>"),
            "{html}"
        );
        // no reference anywhere: no reference columns
        assert!(!html.contains("reference"));
        // one source for all rows: named once, under the table
        let mut r = Report::default();
        let row = |v| Comparison::new("F/(μN)", Unit::NONE, v).reference(0.34, "exact theory");
        r.comparisons(&[row(0.38), row(0.33)]);
        let html = r.html("T", "i");
        assert!(
            !html.contains("reference source") && html.matches("exact theory").count() == 1,
            "{html}"
        );
    }

    /// Round-off noise is 0 and a zero has no sign; a changed input has no
    /// deviation; a column of "—" only is left out.
    #[test]
    fn noise_signs_and_changed_inputs() {
        assert_eq!(num(-1.5458e-9, 1.39e4), "0");
        assert_eq!(num(-4.1648e-12, 50.0), "0");
        assert_eq!(num(3500.0, 3500.0), "3500.0");
        assert_eq!(num(0.14946, 1.0), "0.14946");
        assert_eq!(num(7.5547e-7, 1.0), "7.5547e−7");
        assert_eq!(num(-0.000001, 1e9), "0");
        assert_eq!(unsign_zero("-0.00"), "0.00");
        assert_eq!(unsign_zero("0.209 / -0.000"), "0.209 / 0.000");
        assert_eq!(unsign_zero("-0.5 → -0"), "-0.5 → 0");
        assert_eq!(pct(Some(-1e-7)), "0.00 %");
        let r = Comparison::new("R", Unit::M_FT, 2500.0 * FOOT)
            .thesis(1145.0 * FOOT)
            .changed_input();
        assert_eq!(r.vs_thesis(), None);
        let mut rep = Report::default();
        rep.comparisons(&[r, Comparison::new("V", Unit::M_S_FT_S, 75.0 * FOOT).thesis(75.0 * FOOT)]);
        let html = rep.html("T", "i");
        assert!(
            html.contains("input, changed on purpose") && !html.contains("+118"),
            "{html}"
        );
        assert!(!html.contains("reference source"));
    }

    /// Sections are numbered and listed with their figures; figures are
    /// numbered once, in order, across sections.
    #[test]
    fn contents_and_figure_numbers() {
        let mut r = Report::default();
        r.heading("One");
        assert_eq!(r.figure("a.svg", "first"), 1);
        assert_eq!(r.figure("b.svg", "second"), 2);
        r.heading("Two");
        assert_eq!(r.figure("c.svg", "third"), 3);
        r.heading("Three");
        r.shows("the third's result");
        let html = r.html("T", "i");
        // the line sits under its own heading, before the section's body
        assert!(
            html.contains("3. Three</h2>\n<p class=\"shows\"><strong>What this shows:</strong> the third's result</p>"),
            "{html}"
        );
        assert!(html.contains("<h2 id=\"s2\">2. Two</h2>"));
        assert!(html.contains("<a href=\"#s1\">One</a> (Figures <a href=\"#fig1\">1</a>–<a href=\"#fig2\">2</a>)"));
        assert!(html.contains("<a href=\"#s2\">Two</a> (<a href=\"#fig3\">Figure 3</a>)"));
        assert!(html.contains("<b>Figure 3.</b> third"));
        assert_eq!(html.matches("<figure").count(), 3);
    }

    #[test]
    fn numeric_columns_are_right_aligned() {
        let mut r = Report::default();
        r.table(
            &["R [m]", "regime"],
            &[
                vec!["3000".into(), "two_point_tread".into()],
                vec!["-0.00".into(), "single_point".into()],
            ],
        );
        let html = r.html("T", "i");
        assert!(html.contains("<th class=\"num\">R [m]</th><th>regime</th>"));
        assert!(html.contains("<td class=\"num\">0.00</td>"), "{html}");
    }
}
