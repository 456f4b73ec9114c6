//! Profile file formats, parsed from text into the canonical profile frame.
//!
//! | format | files | reader |
//! |---|---|---|
//! | [`Format::Simpack`] | `.prr` (rail), `.prw` (wheel) | [`simpack`] |
//! | [`Format::MiniProfWheel`] | `.whl` (old text and 2020 `#MINIWHEELPROF` variants) | [`miniprof`] |
//! | [`Format::MiniProfRail`] | `.ban` / `.BAN` | [`miniprof`] |
//! | [`Format::Csv`] | `.csv`, `.txt`, `.dat` | [`csv`] |
//!
//! Every reader returns [`ProfilePoints`] in the canonical frame (`s` toward
//! the field side, `z` up, metres, ordered gauge side → field side). The
//! per-format conversions are written in `docs/profiles.md`. Every error
//! names the file (the `name` argument) and the 1-based line.

pub mod csv;
pub mod miniprof;
pub mod simpack;

use crate::error::ProfileError;
use crate::points::{ProfileKind, ProfilePoints};

/// A profile file format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// SIMPACK rail-wheel profile, `.prr` (rail) / `.prw` (wheel).
    Simpack,
    /// MiniProf wheel profile, `.whl`.
    MiniProfWheel,
    /// MiniProf rail profile, `.ban` / `.BAN`.
    MiniProfRail,
    /// Plain two-column text (`s z`), `.csv` / `.txt` / `.dat`.
    Csv,
}

impl Format {
    /// The format implied by a file name's extension (case-insensitive), if any.
    pub fn from_name(name: &str) -> Option<Format> {
        let ext = name.rsplit_once('.')?.1.to_ascii_lowercase();
        match ext.as_str() {
            "prr" | "prw" => Some(Format::Simpack),
            "whl" => Some(Format::MiniProfWheel),
            "ban" => Some(Format::MiniProfRail),
            "csv" | "txt" | "dat" => Some(Format::Csv),
            _ => None,
        }
    }

    /// The format recognised from the text itself, if any.
    pub fn from_contents(text: &str) -> Option<Format> {
        let text = strip_bom(text);
        let head = text.trim_start();
        if head.starts_with("#MINIWHEELPROF") || head.starts_with("MINIPROF") {
            return Some(Format::MiniProfWheel);
        }
        let lower = text.to_ascii_lowercase();
        if lower.contains("point.begin") {
            return Some(Format::Simpack);
        }
        if text.lines().any(|l| l.trim().starts_with("ColumnDef=")) {
            return Some(Format::MiniProfRail);
        }
        None
    }
}

/// Parses a profile file's text into canonical points.
///
/// `name` is the file name (used for messages and, when `format` is `None`,
/// to pick the format by extension; failing that the contents decide, and
/// text that looks like nothing else is read as [`Format::Csv`]).
///
/// A leading UTF-8 byte-order mark is removed first; CRLF (and CR-only)
/// line ends and tabs are read like LF and spaces; decimal commas are read
/// in `;`-separated lines and an error elsewhere (see `docs/profiles.md`).
///
/// Besides the format's own checks, a file must hold at least 4 distinct
/// points ([`ProfileError::TooFewPoints`] at the line where the data end)
/// and have a plausible size: [`MIN_WIDTH`] to [`MAX_WIDTH`] wide and at
/// most [`MAX_HEIGHT_OVER_WIDTH`] times as high as wide
/// ([`ProfileError::ImplausibleSize`], with a hint on the units). These
/// checks are here and not in [`Profile::from_points`](crate::Profile::from_points)
/// because synthetic profiles may be narrow ([`knife_edge`](crate::synthetic::knife_edge)).
///
/// ```
/// use wheelrail_profile::{parse_profile, ProfileKind};
/// let text = "# kind = rail\n-10 -0.5\n-5 -0.125\n0 0\n5 -0.125\n10 -0.5\n";
/// let p = parse_profile(text, "crown.csv", None).unwrap();
/// assert_eq!(p.kind, Some(ProfileKind::Rail));
/// assert_eq!(p.s.len(), 5);
/// assert!((p.s[0] + 0.010).abs() < 1e-15); // mm → m
/// ```
pub fn parse_profile(text: &str, name: &str, format: Option<Format>) -> Result<ProfilePoints, ProfileError> {
    let text = strip_bom(text);
    // Old Mac line ends (CR only): read as lines. CRLF needs nothing (`str::lines`).
    let cr_only;
    let text = if text.contains('\r') && !text.contains('\n') {
        cr_only = text.replace('\r', "\n");
        cr_only.as_str()
    } else {
        text
    };
    let format = format
        .or_else(|| Format::from_name(name))
        .or_else(|| Format::from_contents(text))
        .unwrap_or(Format::Csv);
    let points = match format {
        Format::Simpack => simpack::parse(text, name),
        Format::MiniProfWheel => miniprof::parse_wheel(text, name),
        Format::MiniProfRail => miniprof::parse_rail(text, name),
        Format::Csv => csv::parse(text, name),
    }?;
    check_file_points(&points, text, format)?;
    Ok(points)
}

/// The smallest lateral extent \[m\] of the points of a profile file.
/// Real wheel and rail profiles are 25–150 mm wide; a profile in metres read
/// as millimetres is a fraction of a millimetre wide.
pub const MIN_WIDTH: f64 = 5e-3;

/// The largest lateral extent \[m\] of the points of a profile file (a profile
/// in millimetres read as metres is some 100 m wide).
pub const MAX_WIDTH: f64 = 1.0;

/// The largest ratio of height (max z − min z) to width (max s − min s) of
/// the points of a profile file. The shared files have at most 0.52
/// (`MBench_UIC60_v3.prr`: 38.5 mm high over 74.3 mm); a mostly vertical
/// set of points (a rail side alone, or a wrong factor in one column)
/// exceeds it.
pub const MAX_HEIGHT_OVER_WIDTH: f64 = 2.0;

/// Checks on a file's points that synthetic profiles need not meet:
/// at least 4 distinct points (reported at the line where the data end) and
/// a plausible size ([`MIN_WIDTH`], [`MAX_WIDTH`], [`MAX_HEIGHT_OVER_WIDTH`]).
fn check_file_points(points: &ProfilePoints, text: &str, format: Format) -> Result<(), ProfileError> {
    // Every number was read finite (`numbers`); a header value (a SIMPACK
    // shift, angle or tiny length factor) can still make a point overflow,
    // and the size checks below and the kind's shape test cannot see NaN.
    if let Some(i) = (0..points.s.len()).find(|&i| !(points.s[i].is_finite() && points.z[i].is_finite())) {
        return Err(ProfileError::NotFinite {
            name: points.name.clone(),
            line: points.lines.get(i).copied().unwrap_or(0),
        });
    }
    let count = points.distinct_len();
    if count < 4 {
        return Err(ProfileError::TooFewPoints {
            name: points.name.clone(),
            line: points.lines.last().copied().unwrap_or(text.lines().count().max(1)),
            count,
        });
    }
    let extent = |v: &[f64]| {
        let (lo, hi) = v.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
            (lo.min(*x), hi.max(*x))
        });
        hi - lo
    };
    let (width, height) = (extent(&points.s), extent(&points.z));
    let implausible = !(MIN_WIDTH..=MAX_WIDTH).contains(&width) || height > MAX_HEIGHT_OVER_WIDTH * width;
    if implausible && width.is_finite() && height.is_finite() {
        let hint = match format {
            Format::Simpack => "check the header's units.len.f (l[file]/l[m]: 1000 = millimetres, 1 = metres)",
            Format::MiniProfWheel | Format::MiniProfRail => {
                "MiniProf files are read in millimetres: is this a MiniProf file?"
            }
            Format::Csv => {
                "check the units directive ('# units = mm', the default, or '# units = m') and the columns 's z'"
            }
        };
        let mut hint = hint.to_string();
        let comma_between_digits = text
            .as_bytes()
            .windows(3)
            .any(|w| w[1] == b',' && w[0].is_ascii_digit() && w[2].is_ascii_digit());
        if format == Format::Csv && comma_between_digits {
            hint.push_str(
                "; if the numbers have decimal commas ('12,5'): use '.', or separate the columns by ';' \
                 (with ',' as separator '12,5,3,25' reads as the four numbers 12 5 3 25)",
            );
        }
        return Err(ProfileError::ImplausibleSize {
            name: points.name.clone(),
            first_line: points.lines[0],
            last_line: points.lines[points.lines.len() - 1],
            width,
            height,
            hint,
        });
    }
    Ok(())
}

/// Strips a leading UTF-8 byte-order mark (U+FEFF), which Windows editors
/// and spreadsheets write at the start of a text file.
pub(crate) fn strip_bom(text: &str) -> &str {
    text.strip_prefix('\u{feff}').unwrap_or(text)
}

/// Why a data line could not be read as numbers.
#[derive(Debug)]
pub(crate) enum BadData {
    /// This token is not a number.
    Token(String),
    /// This token reads as a number that is not finite (`inf`, `NaN`,
    /// `1e999`: beyond double precision).
    NotFinite(String),
    /// Whitespace-separated numbers written with decimal commas (`12,5 3,25`).
    DecimalComma,
}

/// `12,5` / `-0,25e-3`: digits, one comma, digits (a number with a decimal comma).
fn is_decimal_comma_number(token: &str) -> bool {
    let unsigned = token.strip_prefix(['-', '+']).unwrap_or(token);
    let Some((int, frac)) = unsigned.split_once(',') else {
        return false;
    };
    !int.is_empty()
        && int.bytes().all(|b| b.is_ascii_digit())
        && frac.starts_with(|c: char| c.is_ascii_digit())
        && format!("0.{frac}").parse::<f64>().is_ok()
}

/// Splits a data line into numbers.
///
/// * A line holding a `;` is `;`- (and whitespace-) separated and a `,` in
///   it is a decimal comma (`12,5;-3,25`: what spreadsheets in
///   decimal-comma locales write), unambiguous.
/// * Otherwise the separators are whitespace (spaces, tabs) and `,`. A field
///   that reads as a number with a decimal comma (`-0,25`) on a line of two
///   or more whitespace-separated fields (`12,5 -3,25`, `-5 0,25`) is
///   rejected ([`BadData::DecimalComma`]) instead of being read as several
///   numbers (`12 5 -3 25`). With `comma_separates = false` (SIMPACK,
///   MiniProf: whitespace-separated formats) such a field is rejected on any
///   line.
pub(crate) fn numbers(line: &str, comma_separates: bool) -> Result<Vec<f64>, BadData> {
    let parse = |t: &str, shown: &str| match t.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(BadData::NotFinite(shown.to_string())),
        Err(_) => Err(BadData::Token(shown.to_string())),
    };
    if line.contains(';') {
        return line
            .split(|c: char| c.is_whitespace() || c == ';')
            .filter(|t| !t.is_empty())
            .map(|t| parse(&t.replace(',', "."), t))
            .collect();
    }
    let fields: Vec<&str> = line.split_whitespace().collect();
    if (fields.len() >= 2 || !comma_separates) && fields.iter().any(|t| is_decimal_comma_number(t)) {
        return Err(BadData::DecimalComma);
    }
    line.split(|c: char| c.is_whitespace() || c == ',')
        .filter(|t| !t.is_empty())
        .map(|t| parse(t, t))
        .collect()
}

/// Error for a data line that is not numbers.
pub(crate) fn bad_number(name: &str, line: usize, bad: &BadData) -> ProfileError {
    ProfileError::Parse {
        name: name.to_string(),
        line,
        message: match bad {
            BadData::Token(token) => format!("cannot read '{token}' as a number"),
            BadData::NotFinite(token) => {
                format!("'{token}' is not a finite number (infinite, not a number, or beyond ±1.8e308)")
            }
            BadData::DecimalComma => {
                "decimal commas are not supported: use '.' (or separate the columns by ';')".to_string()
            }
        },
    }
}

/// Reverses the points if they run from the field side to the gauge side.
pub(crate) fn orient_gauge_to_field(points: &mut ProfilePoints) {
    if points.s.len() >= 2 && points.s[points.s.len() - 1] < points.s[0] {
        points.s.reverse();
        points.z.reverse();
        points.lines.reverse();
    }
}

/// Height of the polyline at `s = 0` (first crossing), if it reaches there.
pub(crate) fn height_at_origin(points: &ProfilePoints) -> Option<f64> {
    for i in 0..points.s.len().saturating_sub(1) {
        let (a, b) = (points.s[i], points.s[i + 1]);
        if (a <= 0.0 && b >= 0.0) || (a >= 0.0 && b <= 0.0) {
            if a == b {
                return Some(points.z[i]);
            }
            let f = (0.0 - a) / (b - a);
            return Some(points.z[i] + f * (points.z[i + 1] - points.z[i]));
        }
    }
    None
}

/// Fills `kind` from the declared kind.
pub(crate) fn new_points(name: &str, kind: Option<ProfileKind>) -> ProfilePoints {
    ProfilePoints {
        kind,
        name: name.to_string(),
        s: Vec::new(),
        z: Vec::new(),
        lines: Vec::new(),
    }
}
