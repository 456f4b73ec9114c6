//! Finding profiles: a built-in name (`S1002`, `UIC60`) or a file path,
//! relative to the case file's folder.

use anyhow::{Context, Result};
use std::path::Path;
use wheelrail_profile::{builtin, expect_kind, parse_profile, Profile, ProfileKind, ProfilePoints};

/// Reads the raw points of a profile given by built-in name or path.
pub fn load_points(spec: &str, base: &Path) -> Result<ProfilePoints> {
    if let Some(points) = builtin(spec) {
        return Ok(points);
    }
    let path = if Path::new(spec).is_absolute() || base.as_os_str().is_empty() || base == Path::new(".") {
        Path::new(spec).to_path_buf()
    } else {
        base.join(spec)
    };
    let text = std::fs::read(&path).with_context(|| {
        format!(
            "cannot read profile file {} (and '{}' is not a built-in profile name)",
            path.display(),
            spec
        )
    })?;
    // Profile files in the wild are not always UTF-8 (MiniProf files from Windows): read lossily.
    let text = String::from_utf8_lossy(&text);
    let name = path.display().to_string();
    Ok(parse_profile(&text, &name, None)?)
}

/// Loads a profile that must be of `kind` and smooths it; also returns the
/// points as read (before the spline's clean-up), to recognise a built-in.
/// A file that declares no kind and has the shape of the other kind gets a
/// warning naming `key` and saying how to label it.
pub fn load(spec: &str, base: &Path, kind: ProfileKind, smoothing: f64, key: &str) -> Result<(Profile, ProfilePoints)> {
    let points = load_points(spec, base).with_context(|| key.to_string())?;
    expect_kind(&points, kind).with_context(|| key.to_string())?;
    if let Some(warning) = unlabelled_kind_warning(&points, kind, key) {
        crate::warn::emit(warning);
    }
    let profile = Profile::from_points(points.clone(), smoothing).with_context(|| key.to_string())?;
    Ok((profile, points))
}

/// The warning for points that declare no kind but look like the other
/// kind than `kind` ([`ProfilePoints::shape_kind`]), or `None`.
pub fn unlabelled_kind_warning(points: &ProfilePoints, kind: ProfileKind, key: &str) -> Option<String> {
    if points.kind.is_some() {
        return None;
    }
    let shape = points.shape_kind().filter(|s| *s != kind)?;
    let looks = match shape {
        ProfileKind::Rail => "a crowned head, its highest point inside and above both ends",
        ProfileKind::Wheel => "a flange, its lowest point inside and below both ends",
    };
    let section = match shape {
        ProfileKind::Rail => "[track]",
        ProfileKind::Wheel => "[wheelset]",
    };
    Some(format!(
        "{key}: {} declares no kind and has the shape of a {shape} ({looks}), but is used as a {kind}: if it is a {shape}, give it in {section}; if it is a {kind}, add the line `# kind = {kind}` to the file (docs/profiles.md)",
        points.name
    ))
}
