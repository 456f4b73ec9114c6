//! Plain two-column text: `s z` per line.
//!
//! * separators: whitespace, `,` or `;`; extra columns are ignored; in a
//!   line holding a `;` a `,` is a decimal comma (`12,5;-3,25`); elsewhere a
//!   number with a decimal comma among whitespace-separated fields
//!   (`12,5 -3,25`) is an error at the line;
//! * `#` starts a comment; one non-numeric header line before the first
//!   point is allowed (e.g. `s,z` or `y_mm;z_mm`);
//! * default: millimetres, canonical axes (`s` toward the field side, `z` up);
//! * directives in comments (`# key = value`, case-insensitive, before or
//!   between the points; they apply to the whole file):
//!
//! | directive | values | default |
//! |---|---|---|
//! | `kind` | `wheel`, `rail` | none declared |
//! | `units` | `mm`, `m` | `mm` |
//! | `z` | `up`, `down` | `up` |
//! | `s` | `field` (positive toward the field side), `gauge` (positive toward the gauge side: `s → −s`) | `field` |
//!
//! The points are reordered gauge → field if they run the other way.
//! No origin shift is applied: the file's origin is the profile's.

use super::{bad_number, new_points, numbers, orient_gauge_to_field, strip_bom, BadData};
use crate::error::ProfileError;
use crate::points::ProfileKind;
use crate::points::ProfilePoints;

/// Parses a plain `s z` text; `name` is the file name.
pub fn parse(text: &str, name: &str) -> Result<ProfilePoints, ProfileError> {
    let mut kind = None;
    let mut scale = 1e-3;
    let mut z_sign = 1.0;
    let mut s_sign = 1.0;
    let mut header_seen = false;
    let mut raw: Vec<(f64, f64, usize)> = Vec::new();
    let parse_err = |line: usize, message: String| ProfileError::Parse {
        name: name.to_string(),
        line,
        message,
    };
    for (idx, full) in strip_bom(text).lines().enumerate() {
        let line_no = idx + 1;
        let (data, comment) = match full.split_once('#') {
            Some((d, c)) => (d.trim(), Some(c.trim())),
            None => (full.trim(), None),
        };
        if let Some(c) = comment {
            if let Some((key, value)) = c.split_once('=') {
                let key = key.trim().to_ascii_lowercase();
                let value = value.trim().to_ascii_lowercase();
                match key.as_str() {
                    "kind" => {
                        kind = Some(match value.as_str() {
                            "wheel" => ProfileKind::Wheel,
                            "rail" => ProfileKind::Rail,
                            _ => {
                                return Err(parse_err(
                                    line_no,
                                    format!("kind must be 'wheel' or 'rail', found '{value}'"),
                                ))
                            }
                        })
                    }
                    "units" => {
                        scale = match value.as_str() {
                            "mm" => 1e-3,
                            "m" => 1.0,
                            _ => {
                                return Err(parse_err(
                                    line_no,
                                    format!("units must be 'mm' or 'm', found '{value}'"),
                                ))
                            }
                        }
                    }
                    "z" => {
                        z_sign = match value.as_str() {
                            "up" => 1.0,
                            "down" => -1.0,
                            _ => return Err(parse_err(line_no, format!("z must be 'up' or 'down', found '{value}'"))),
                        }
                    }
                    "s" => {
                        s_sign = match value.as_str() {
                            "field" => 1.0,
                            "gauge" => -1.0,
                            _ => {
                                return Err(parse_err(
                                    line_no,
                                    format!("s must be 'field' or 'gauge', found '{value}'"),
                                ))
                            }
                        }
                    }
                    _ => {} // other comments are free text
                }
            }
        }
        if data.is_empty() {
            continue;
        }
        match numbers(data, true) {
            Ok(v) if v.len() >= 2 => raw.push((v[0], v[1], line_no)),
            Ok(v) => {
                return Err(parse_err(
                    line_no,
                    format!("expected two numbers 's z', found {}", v.len()),
                ))
            }
            Err(bad @ (BadData::DecimalComma | BadData::NotFinite(_))) => return Err(bad_number(name, line_no, &bad)),
            Err(bad) => {
                let looks_like_header = raw.is_empty()
                    && !header_seen
                    && !data.starts_with(|c: char| c.is_ascii_digit() || c == '-' || c == '+' || c == '.');
                if looks_like_header {
                    header_seen = true;
                } else {
                    return Err(bad_number(name, line_no, &bad));
                }
            }
        }
    }
    let mut out = new_points(name, kind);
    for (s, z, line) in raw {
        out.s.push(s_sign * s * scale);
        out.z.push(z_sign * z * scale);
        out.lines.push(line);
    }
    orient_gauge_to_field(&mut out);
    Ok(out)
}
