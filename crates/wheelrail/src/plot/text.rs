//! Text widths and wrapping, so that titles, captions and labels fit the
//! space they are given instead of being clipped at the picture's edge.
//!
//! Widths are estimates from font metrics: for each character the larger
//! advance of Liberation Sans (metric twin of Arial/Helvetica) and DejaVu
//! Sans, the two faces `sans-serif` resolves to on most systems, measured
//! in Chromium (canvas `measureText` at 100 px). Characters not in the
//! table count 1 em; combining marks 0. So an estimate is never short for
//! those faces.

/// Advance widths of ASCII 32 … 126 in 1/100 em.
const ASCII: [u8; 95] = [
    32, 41, 46, 84, 64, 95, 78, 28, 39, 39, 50, 84, 32, 37, 32, 34, 64, 64, 64, 64, 64, 64, 64, 64, 64, 64, 34, 34, 84,
    84, 84, 56, 102, 69, 69, 73, 77, 67, 62, 78, 76, 30, 50, 67, 56, 87, 75, 79, 67, 79, 73, 67, 62, 74, 69, 99, 69,
    67, 69, 39, 34, 39, 84, 56, 50, 62, 64, 55, 64, 62, 36, 64, 64, 28, 28, 58, 28, 98, 64, 62, 64, 64, 42, 53, 40, 64,
    60, 82, 60, 60, 53, 64, 34, 64, 84,
];

/// Advance widths of the other characters the plots use, in 1/100 em.
const OTHER: [(char, u8); 50] = [
    ('§', 56),
    ('°', 50),
    ('±', 84),
    ('²', 41),
    ('³', 41),
    ('·', 32),
    ('½', 97),
    ('×', 84),
    ('Δ', 69),
    ('Σ', 64),
    ('Ω', 77),
    ('α', 66),
    ('β', 64),
    ('γ', 60),
    ('δ', 62),
    ('ε', 55),
    ('η', 64),
    ('θ', 62),
    ('κ', 59),
    ('λ', 60),
    ('μ', 64),
    ('ν', 56),
    ('ξ', 56),
    ('π', 69),
    ('ρ', 64),
    ('σ', 64),
    ('τ', 61),
    ('υ', 58),
    ('φ', 66),
    ('ψ', 72),
    ('ω', 84),
    ('–', 56),
    ('—', 100),
    ('…', 100),
    ('‰', 135),
    ('⁴', 41),
    ('₁', 41),
    ('₂', 41),
    ('ℓ', 42),
    ('→', 100),
    ('−', 84),
    ('√', 64),
    ('∝', 72),
    ('∞', 84),
    ('∫', 53),
    ('≈', 84),
    ('≠', 84),
    ('≤', 84),
    ('≥', 84),
    ('⟨', 39),
];

fn char_width(c: char) -> f64 {
    let hundredths = match c {
        ' '..='~' => ASCII[c as usize - 32] as f64,
        '\u{0300}'..='\u{036f}' => 0.0,
        '⟩' => 39.0,
        _ => OTHER.iter().find(|(k, _)| *k == c).map_or(100.0, |(_, w)| *w as f64),
    };
    hundredths / 100.0
}

/// The width of `s` at font size `size` \[px\].
pub fn width(s: &str, size: f64) -> f64 {
    s.chars().map(char_width).sum::<f64>() * size
}

/// Greedy line breaking at spaces so that each line is at most `max` px
/// wide at `size`; a single word wider than `max` gets a line of its own.
pub fn wrap(s: &str, size: f64, max: f64) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for word in s.split(' ').filter(|w| !w.is_empty()) {
        let candidate = if line.is_empty() {
            word.to_string()
        } else {
            format!("{line} {word}")
        };
        if line.is_empty() || width(&candidate, size) <= max {
            line = candidate;
        } else {
            lines.push(std::mem::take(&mut line));
            line = word.to_string();
        }
    }
    if !line.is_empty() || lines.is_empty() {
        lines.push(line);
    }
    lines
}

/// The same number of lines as `lines` (the greedy wrap at `max`), as
/// even in width as they can be: the narrowest wrap width that still needs
/// no more lines (no lone last word under a long first line).
fn balanced(s: &str, size: f64, max: f64, lines: Vec<String>) -> Vec<String> {
    let n = lines.len();
    if n < 2 {
        return lines;
    }
    let (mut lo, mut hi) = (0.0, max);
    for _ in 0..30 {
        let mid = 0.5 * (lo + hi);
        if wrap(s, size, mid).len() <= n {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let even = wrap(s, size, hi);
    if even.len() == n && even.iter().all(|l| width(l, size) <= max) {
        even
    } else {
        lines
    }
}

/// Text set to fit a width: its lines and font size.
#[derive(Clone, Debug, PartialEq)]
pub struct Fitted {
    pub lines: Vec<String>,
    pub size: f64,
}

impl Fitted {
    /// Height of the block at line spacing 1.25.
    pub fn height(&self) -> f64 {
        self.lines.len() as f64 * self.size * 1.25
    }
}

/// Sets `s` within `max` px: at `size` in at most `max_lines` lines if it
/// can, else at smaller sizes down to `min_size`, else at `min_size` in as
/// many lines as it takes; a word wider than `max` on its own shrinks the
/// size until it fits. Every line of the result is at most `max` wide.
pub fn fit(s: &str, size: f64, max: f64, max_lines: usize, min_size: f64) -> Fitted {
    let mut sz = size;
    loop {
        let lines = wrap(s, sz, max);
        let fits = lines.iter().all(|l| width(l, sz) <= max);
        if fits && (lines.len() <= max_lines || sz <= min_size) {
            return Fitted {
                lines: balanced(s, sz, max, lines),
                size: sz,
            };
        }
        if sz <= min_size {
            // a word too long even at the smallest size: shrink to it
            let widest = lines.iter().map(|l| width(l, 1.0)).fold(0.0, f64::max);
            let s2 = (max / widest).min(min_size);
            return Fitted {
                lines: wrap(s, s2, max),
                size: s2,
            };
        }
        sz = (sz - 0.5).max(min_size);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn widths_add_up_and_unknown_characters_count_one_em() {
        assert!((width("0", 10.0) - 6.4).abs() < 1e-12);
        assert!((width("ab", 100.0) - 126.0).abs() < 1e-9);
        assert!(
            (width("β\u{307}", 100.0) - 64.0).abs() < 1e-9,
            "the combining dot has no width"
        );
        assert!((width("漢", 10.0) - 10.0).abs() < 1e-12);
    }

    /// Every line fits, the words are kept in order, and long text moves to
    /// more lines before it shrinks below the smallest size.
    #[test]
    fn fitted_text_never_exceeds_its_width() {
        let s = "colour: |τ| (max 243.8 MPa); black: stick (546 elements), grey: contact area (846); Fx = −1.3902e4 N, Fy = 0 N, Mz = −44.141 N·m; leading edge at +x";
        for max in [120.0, 300.0, 640.0, 900.0] {
            let f = fit(s, 13.0, max, 2, 10.0);
            assert!(f.lines.iter().all(|l| width(l, f.size) <= max), "{max}: {f:?}");
            assert_eq!(f.lines.join(" "), s);
            assert!(f.size >= 10.0 && f.size <= 13.0);
        }
        assert_eq!(fit("short", 13.0, 900.0, 1, 10.0).lines, ["short"]);
        // two lines of about equal width, not a lone word on the second
        let f = fit("one two three four five six seven eight nine ten", 10.0, 170.0, 2, 10.0);
        assert_eq!(f.lines.len(), 2);
        let (w0, w1) = (width(&f.lines[0], 10.0), width(&f.lines[1], 10.0));
        assert!((w0 - w1).abs() < 0.25 * w0.max(w1), "{f:?}");
        // one word wider than the space: shrunk until it fits
        let f = fit("0123456789012345678901234567890123456789", 13.0, 100.0, 1, 10.0);
        assert!(width(&f.lines[0], f.size) <= 100.0 + 1e-9 && f.size < 10.0);
    }
}
