//! SIMPACK rail-wheel profiles (`.prr` rail, `.prw` wheel).
//!
//! ```text
//! header.begin
//!   version = 1
//!   type    = 0            ! 0 = rail profile, 1 = wheel profile
//! header.end
//! spline.begin
//!   units.len.f = 1000.    ! l[user] / l\[m\]: 1000 = millimetres
//!   mirror.y    = 1        ! y → −y
//!   inversion   = 1        ! reverse the point order
//!   ...
//!   point.begin
//!   ! commented points are skipped
//!   y  z  [weight]
//!   point.end
//! spline.end
//! ```
//!
//! Every `point.begin`, `spline.begin` and `header.begin` must be closed by
//! its `.end`: a file that ends inside a block (or whose last line inside
//! the point block is unreadable) is reported as truncated, at the last line.
//! `!` starts a comment anywhere on a line. The file's axes are SIMPACK's
//! profile axes: `y` lateral, positive toward the field side (after the
//! header's `mirror.y`), `z` positive **down**. The header transformations
//! are applied in SIMPACK's numbered order: (1) `point.dist.min`,
//! (2) `shift.y`, `shift.z`, (3) `rotate` (about `x`, in `units.ang.f`
//! units), (4) `bound.y.min/max`, `bound.z.min/max` (only when min < max),
//! (5) `mirror.y`, `mirror.z`, (6) `inversion`; then the canonical frame is
//! `s = y / f`, `z = −z / f` (`f = units.len.f`), ordered gauge → field.
//! `approx.smooth` and the weight column are not used (smoothing is chosen
//! by the caller of [`Profile::from_points`](crate::Profile::from_points)).

use super::{bad_number, new_points, numbers, orient_gauge_to_field, strip_bom, BadData};
use crate::error::ProfileError;
use crate::points::{ProfileKind, ProfilePoints};

/// The header values honoured, with SIMPACK's defaults.
#[derive(Clone, Debug)]
struct Settings {
    kind: Option<ProfileKind>,
    len_factor: f64,
    ang_factor: f64,
    dist_min: f64,
    shift_y: f64,
    shift_z: f64,
    rotate: f64,
    bound_y: (f64, f64),
    bound_z: (f64, f64),
    mirror_y: bool,
    mirror_z: bool,
    inversion: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            kind: None,
            len_factor: 1.0,
            ang_factor: 1.0,
            dist_min: 0.0,
            shift_y: 0.0,
            shift_z: 0.0,
            rotate: 0.0,
            bound_y: (1.0, 0.0),
            bound_z: (1.0, 0.0),
            mirror_y: false,
            mirror_z: false,
            inversion: false,
        }
    }
}

#[derive(Clone, Copy, PartialEq)]
enum Block {
    None,
    Header,
    Spline,
    Points,
}

/// Parses a SIMPACK `.prr` / `.prw` text; `name` is the file name.
pub fn parse(text: &str, name: &str) -> Result<ProfilePoints, ProfileError> {
    let text = strip_bom(text);
    let mut set = Settings::default();
    let mut block = Block::None;
    let mut raw: Vec<(f64, f64, usize)> = Vec::new();
    let mut saw_points = false;
    // Line of the open `header.begin` / `spline.begin` / `point.begin`.
    let (mut header_open, mut spline_open, mut points_open) = (None, None, None);
    let last_line = text.lines().count();
    let truncated = |line: usize, what: &str, begin: usize, end: &str, extra: &str| ProfileError::Parse {
        name: name.to_string(),
        line,
        message: format!(
            "file ends at line {last_line} inside the {what} block (begun at line {begin}, no {end}){extra}: truncated?"
        ),
    };
    for (idx, full) in text.lines().enumerate() {
        let line_no = idx + 1;
        let line = full.split('!').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let lower = line.to_ascii_lowercase();
        match lower.as_str() {
            "header.begin" => {
                block = Block::Header;
                header_open = Some(line_no);
                continue;
            }
            "spline.begin" => {
                block = Block::Spline;
                spline_open = Some(line_no);
                continue;
            }
            "point.begin" => {
                block = Block::Points;
                saw_points = true;
                points_open = Some(line_no);
                continue;
            }
            "point.end" => {
                block = Block::Spline;
                points_open = None;
                continue;
            }
            "header.end" => {
                block = Block::None;
                header_open = None;
                continue;
            }
            "spline.end" => {
                block = Block::None;
                spline_open = None;
                continue;
            }
            _ => {}
        }
        if block == Block::Points {
            let parsed = numbers(line, false);
            let bad = match &parsed {
                Ok(v) => v.len() < 2 || v.len() > 3,
                Err(BadData::Token(_)) => true,
                // a complete line, in the wrong notation or out of range
                Err(BadData::DecimalComma | BadData::NotFinite(_)) => false,
            };
            if bad && line_no == last_line {
                // An unreadable last line inside the point block: the file was cut short.
                let begin = points_open.unwrap_or(line_no);
                let extra = format!(", last line '{line}' incomplete");
                return Err(truncated(line_no, "point", begin, "point.end", &extra));
            }
            let v = parsed.map_err(|t| bad_number(name, line_no, &t))?;
            if v.len() < 2 || v.len() > 3 {
                return Err(ProfileError::Parse {
                    name: name.to_string(),
                    line: line_no,
                    message: format!("expected 'y z [weight]', found {} numbers", v.len()),
                });
            }
            raw.push((v[0], v[1], line_no));
            continue;
        }
        let Some((key, value)) = line.split_once('=') else {
            return Err(ProfileError::Parse {
                name: name.to_string(),
                line: line_no,
                message: format!("expected 'key = value' or a block keyword, found '{line}'"),
            });
        };
        let key = key.trim().to_ascii_lowercase();
        let value = value.trim();
        let num = || -> Result<f64, ProfileError> {
            let error = |what: &str| ProfileError::Parse {
                name: name.to_string(),
                line: line_no,
                message: format!("value of '{key}' is not {what}: '{value}'"),
            };
            match value.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                Ok(_) => Err(error("a finite number")),
                Err(_) => Err(error("a number")),
            }
        };
        match (block, key.as_str()) {
            (Block::Header, "type") => {
                set.kind = match num()? as i64 {
                    0 => Some(ProfileKind::Rail),
                    1 => Some(ProfileKind::Wheel),
                    _ => {
                        return Err(ProfileError::Parse {
                            name: name.to_string(),
                            line: line_no,
                            message: format!("type must be 0 (rail) or 1 (wheel), found {value}"),
                        })
                    }
                }
            }
            (Block::Spline, "units.len.f") => set.len_factor = num()?,
            (Block::Spline, "units.ang.f") => set.ang_factor = num()?,
            (Block::Spline, "point.dist.min") => set.dist_min = num()?,
            (Block::Spline, "shift.y") => set.shift_y = num()?,
            (Block::Spline, "shift.z") => set.shift_z = num()?,
            (Block::Spline, "rotate") => set.rotate = num()?,
            (Block::Spline, "bound.y.min") => set.bound_y.0 = num()?,
            (Block::Spline, "bound.y.max") => set.bound_y.1 = num()?,
            (Block::Spline, "bound.z.min") => set.bound_z.0 = num()?,
            (Block::Spline, "bound.z.max") => set.bound_z.1 = num()?,
            (Block::Spline, "mirror.y") => set.mirror_y = num()? != 0.0,
            (Block::Spline, "mirror.z") => set.mirror_z = num()? != 0.0,
            (Block::Spline, "inversion") => set.inversion = num()? != 0.0,
            _ => {} // other keys (version, comment, file, approx.smooth, ...) are not needed
        }
        if key == "units.len.f" && !(set.len_factor.is_finite() && set.len_factor > 0.0) {
            return Err(ProfileError::Parse {
                name: name.to_string(),
                line: line_no,
                message: format!("units.len.f must be > 0, found {value}"),
            });
        }
    }
    if let Some(begin) = points_open {
        return Err(truncated(last_line, "point", begin, "point.end", ""));
    }
    if let Some(begin) = spline_open {
        return Err(truncated(last_line, "spline", begin, "spline.end", ""));
    }
    if let Some(begin) = header_open {
        return Err(truncated(last_line, "header", begin, "header.end", ""));
    }
    if !saw_points {
        return Err(ProfileError::Parse {
            name: name.to_string(),
            line: text.lines().count().max(1),
            message: "no 'point.begin' block found".to_string(),
        });
    }
    if set.kind.is_none() {
        let lower = name.to_ascii_lowercase();
        if lower.ends_with(".prr") {
            set.kind = Some(ProfileKind::Rail);
        } else if lower.ends_with(".prw") {
            set.kind = Some(ProfileKind::Wheel);
        }
    }
    Ok(transform(raw, &set, name))
}

/// Applies the header transformations in SIMPACK's order and converts to
/// the canonical frame.
fn transform(raw: Vec<(f64, f64, usize)>, set: &Settings, name: &str) -> ProfilePoints {
    let mut pts: Vec<(f64, f64, usize)> = Vec::with_capacity(raw.len());
    // (1) minimum point distance
    for p in raw {
        if set.dist_min > 0.0 {
            if let Some(q) = pts.last() {
                if (p.0 - q.0).hypot(p.1 - q.1) < set.dist_min {
                    continue;
                }
            }
        }
        pts.push(p);
    }
    let (sin, cos) = (set.rotate / set.ang_factor).sin_cos();
    for p in pts.iter_mut() {
        // (2) shift, (3) rotation about x (y → z)
        let (y, z) = (p.0 + set.shift_y, p.1 + set.shift_z);
        p.0 = y * cos - z * sin;
        p.1 = y * sin + z * cos;
    }
    // (4) bounds, only when given as a proper interval
    if set.bound_y.0 < set.bound_y.1 {
        pts.retain(|p| p.0 >= set.bound_y.0 && p.0 <= set.bound_y.1);
    }
    if set.bound_z.0 < set.bound_z.1 {
        pts.retain(|p| p.1 >= set.bound_z.0 && p.1 <= set.bound_z.1);
    }
    // (5) mirroring, (6) inversion
    for p in pts.iter_mut() {
        if set.mirror_y {
            p.0 = -p.0;
        }
        if set.mirror_z {
            p.1 = -p.1;
        }
    }
    if set.inversion {
        pts.reverse();
    }
    let mut out = new_points(name, set.kind);
    for (y, z, line) in pts {
        out.s.push(y / set.len_factor);
        out.z.push(-z / set.len_factor);
        out.lines.push(line);
    }
    orient_gauge_to_field(&mut out);
    out
}
