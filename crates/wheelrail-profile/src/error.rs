//! The one error type of this crate.
//!
//! Every variant carries the profile's name (the file name or the built-in
//! name) and, where a single point or line is to blame, its 1-based source
//! line, so that a message can point the user at the place to fix.

use crate::points::ProfileKind;
use wheelrail_core::fmt::Sig;

/// What can go wrong while reading or building a profile.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ProfileError {
    /// A line could not be understood (unreadable number, bad header value, ...).
    #[error("{name}, line {line}: {message}")]
    Parse {
        /// File or built-in name.
        name: String,
        /// 1-based line in the source text.
        line: usize,
        /// What was wrong.
        message: String,
    },
    /// The file's format could not be recognised from its name or contents.
    #[error("{name}: cannot tell the profile format from the file name or contents")]
    UnknownFormat {
        /// File or built-in name.
        name: String,
    },
    /// Fewer than 4 distinct points (after merging consecutive points closer
    /// than [`MIN_POINT_DISTANCE`](crate::profile::MIN_POINT_DISTANCE)).
    #[error("{name}, line {line}: only {count} distinct profile points up to here, at least 4 are needed")]
    TooFewPoints {
        /// File or built-in name.
        name: String,
        /// 1-based line where the data end: the line of the last point, or
        /// the last line of the file when it holds no point (0 for synthetic
        /// points).
        line: usize,
        /// Number of distinct points found.
        count: usize,
    },
    /// The points' extent is implausible for a wheel or rail profile: the
    /// units are probably wrong (checked by [`parse_profile`](crate::parse_profile)
    /// only, see [`crate::format::MIN_WIDTH`]).
    #[error(
        "{name}, lines {first_line}-{last_line}: the profile is {width_mm:.3} mm wide and {height_mm:.3} mm high, \
         expected {min_mm} mm to {max_mm} mm wide and at most {ratio} times as high as wide: {hint}",
        width_mm = width * 1e3,
        height_mm = height * 1e3,
        min_mm = crate::format::MIN_WIDTH * 1e3,
        max_mm = crate::format::MAX_WIDTH * 1e3,
        ratio = crate::format::MAX_HEIGHT_OVER_WIDTH
    )]
    ImplausibleSize {
        /// File or built-in name.
        name: String,
        /// 1-based line of the first point.
        first_line: usize,
        /// 1-based line of the last point.
        last_line: usize,
        /// Lateral extent max s − min s of the points \[m\], as read.
        width: f64,
        /// Vertical extent max z − min z of the points \[m\], as read.
        height: f64,
        /// What to check (the format's unit directive or factor).
        hint: String,
    },
    /// A coordinate is NaN or infinite.
    #[error("{name}, line {line}: coordinate is not a finite number")]
    NotFinite {
        /// File or built-in name.
        name: String,
        /// 1-based line of the offending point (0 for synthetic points).
        line: usize,
    },
    /// The polyline turns back on itself at a point (turn larger than
    /// [`MAX_TURN_DEG`](crate::profile::MAX_TURN_DEG)).
    #[error("{name}, line {line}: profile folds back on itself (turns by {turn_deg:.1} degrees)")]
    FoldsBack {
        /// File or built-in name.
        name: String,
        /// 1-based line of the point where the direction reverses.
        line: usize,
        /// The turn between the two segments meeting there \[deg\].
        turn_deg: f64,
    },
    /// Two non-adjacent segments of the polyline cross.
    #[error(
        "{name}, line {line}: profile crosses itself (segment from line {line} crosses segment from line {other_line})"
    )]
    CrossesItself {
        /// File or built-in name.
        name: String,
        /// 1-based line of the first point of the later segment.
        line: usize,
        /// 1-based line of the first point of the earlier segment.
        other_line: usize,
    },
    /// The polyline comes back onto itself without crossing: a point lies on
    /// (within [`MIN_POINT_DISTANCE`](crate::profile::MIN_POINT_DISTANCE) of)
    /// a segment far from it along the curve — a profile listed twice, or a
    /// closed outline.
    #[error(
        "{name}, line {line}: profile runs back over itself: it touches its part at line {other_line}, \
         {along_mm:.3} mm further back along the curve (points listed twice, or a closed outline?)",
        along_mm = along * 1e3
    )]
    RunsOverItself {
        /// File or built-in name.
        name: String,
        /// 1-based line of the later point, or of the first point of the later segment.
        line: usize,
        /// 1-based line of the earlier point, or of the first point of the earlier segment.
        other_line: usize,
        /// Chord length of the points between the two places \[m\].
        along: f64,
    },
    /// The points do not run from the gauge/flange side to the field side
    /// (the last point has a smaller `s` than the first).
    #[error("{name}: points must run from the gauge side to the field side (first s = {} m, last s = {} m)", Sig(*.first_s), Sig(*.last_s))]
    Misordered {
        /// File or built-in name.
        name: String,
        /// `s` of the first point \[m\].
        first_s: f64,
        /// `s` of the last point \[m\].
        last_s: f64,
    },
    /// The file declares a wheel where a rail is expected, or the reverse.
    #[error("{name}: expected a {expected} profile, the file declares a {found} profile")]
    WrongKind {
        /// File or built-in name.
        name: String,
        /// The kind the caller asked for.
        expected: ProfileKind,
        /// The kind the file declares.
        found: ProfileKind,
    },
    /// The smoothing length is negative, not finite, or larger than
    /// [`MAX_SMOOTHING_FRACTION`](crate::profile::MAX_SMOOTHING_FRACTION) of
    /// the profile's length (it would flatten the whole profile).
    #[error(
        "{name}: smoothing must be a length from 0 m to {max:.3e} m ({fraction} of the profile's length {length:.3e} m), \
         got {} m: smoothing is a length in metres (1 mm = 1e-3)",
        Sig(*.value),
        fraction = crate::profile::MAX_SMOOTHING_FRACTION
    )]
    InvalidSmoothing {
        /// File or built-in name.
        name: String,
        /// The value given \[m\].
        value: f64,
        /// The largest accepted value for this profile \[m\].
        max: f64,
        /// Chord length of the profile's points \[m\].
        length: f64,
    },
    /// `s`, `z` and `lines` of a [`ProfilePoints`](crate::ProfilePoints) differ in length.
    #[error("{name}: s, z and lines have different lengths ({s}, {z}, {lines})")]
    LengthMismatch {
        /// File or built-in name.
        name: String,
        /// Length of `s`.
        s: usize,
        /// Length of `z`.
        z: usize,
        /// Length of `lines`.
        lines: usize,
    },
}
