//! What a profile reader must do with any bytes at all: return the points
//! or an error that names the file, never panic or hang; and points it
//! returns must make a profile whose samples are finite numbers (the
//! `profile` command prints and plots them).
//!
//! Shared by the fuzz targets (`fuzz/fuzz_targets/`) and the regression
//! test of the inputs they found (`crates/wheelrail-profile/tests/it/fuzz_regressions.rs`,
//! which compiles this file with `#[path]`), so both check the same thing.

use wheelrail_profile::{parse_profile, Format, Profile, ProfileError};

/// The file name a format's input is read under (its extension is the one
/// the format is recognised by).
pub fn file_name(format: Format) -> &'static str {
    match format {
        Format::Simpack => "fuzz.prw",
        Format::MiniProfWheel => "fuzz.whl",
        Format::MiniProfRail => "fuzz.ban",
        Format::Csv => "fuzz.csv",
    }
}

/// Reads `data` as a profile file of `format` as the program does (lossy
/// UTF-8, as `wheelrail`'s profile loader), smooths it and samples it.
/// Panics where the contract above is broken; returns the reader's error
/// otherwise.
pub fn check(data: &[u8], format: Format) -> Result<(), ProfileError> {
    let name = file_name(format);
    let text = String::from_utf8_lossy(data);
    let result = read(&text, name, format);
    if let Err(e) = &result {
        let message = e.to_string();
        assert!(message.contains(name), "the message does not name the file: {message}");
    }
    result
}

fn read(text: &str, name: &str, format: Format) -> Result<(), ProfileError> {
    let points = parse_profile(text, name, Some(format))?;
    assert!(
        points.s.len() == points.z.len() && points.s.iter().chain(&points.z).all(|v| v.is_finite()),
        "a reader returned non-finite or unpaired points"
    );
    for smoothing in [0.0, 5e-4] {
        let profile = match Profile::from_points(points.clone(), smoothing) {
            Ok(p) => p,
            // a smoothing length above the file's limit is the caller's choice
            Err(ProfileError::InvalidSmoothing { .. }) if smoothing > 0.0 => continue,
            Err(e) => return Err(e),
        };
        let (lo, hi) = profile.s_range();
        assert!(lo.is_finite() && hi.is_finite() && profile.length().is_finite());
        for p in profile.sample(1e-4) {
            assert!(
                p.s.is_finite() && p.z.is_finite() && p.curvature.is_finite(),
                "a non-finite sample of a profile that was accepted: t = {}, s = {}, z = {}, curvature = {}",
                p.t,
                p.s,
                p.z,
                p.curvature
            );
        }
    }
    Ok(())
}
