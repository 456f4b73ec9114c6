//! Raw profile points as read from a file, in the canonical profile frame.

use crate::error::ProfileError;

/// Whether a profile describes a wheel or a rail.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ProfileKind {
    /// A wheel profile (flange hanging down, negative `z`, at negative `s`).
    Wheel,
    /// A rail profile (top of rail near `z = 0`).
    Rail,
}

impl std::fmt::Display for ProfileKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            ProfileKind::Wheel => "wheel",
            ProfileKind::Rail => "rail",
        })
    }
}

/// Points as read, in the canonical profile frame (`docs/conventions.md`):
/// `s` \[m\] lateral, positive toward the field side; `z` \[m\] up. Ordered from
/// the gauge/flange side to the field side.
#[derive(Clone, Debug)]
pub struct ProfilePoints {
    /// What the file declares, if it does.
    pub kind: Option<ProfileKind>,
    /// File name or built-in name, used in messages.
    pub name: String,
    /// Lateral coordinate \[m\], positive toward the field side.
    pub s: Vec<f64>,
    /// Vertical coordinate \[m\], positive up.
    pub z: Vec<f64>,
    /// 1-based source line of each point (0 for synthetic points).
    pub lines: Vec<usize>,
}

impl ProfilePoints {
    /// Number of points.
    pub fn len(&self) -> usize {
        self.s.len()
    }

    /// True when there are no points.
    pub fn is_empty(&self) -> bool {
        self.s.is_empty()
    }

    /// Number of points after merging consecutive points closer than
    /// [`MIN_POINT_DISTANCE`](crate::profile::MIN_POINT_DISTANCE) (what
    /// [`Profile::from_points`](crate::Profile::from_points) keeps).
    pub(crate) fn distinct_len(&self) -> usize {
        let n = self.s.len().min(self.z.len());
        let mut count = 0;
        let mut last: Option<(f64, f64)> = None;
        for i in 0..n {
            let p = (self.s[i], self.z[i]);
            // NaN distances compare false: a non-finite point counts (and is reported later).
            if last.is_some_and(|q| (p.0 - q.0).hypot(p.1 - q.1) < crate::profile::MIN_POINT_DISTANCE) {
                continue;
            }
            last = Some(p);
            count += 1;
        }
        count
    }

    /// Points from coordinates with no source lines (synthetic: line 0).
    pub fn synthetic(name: &str, kind: Option<ProfileKind>, s: Vec<f64>, z: Vec<f64>) -> Self {
        let lines = vec![0; s.len()];
        ProfilePoints {
            kind,
            name: name.to_string(),
            s,
            z,
            lines,
        }
    }
}

/// How far \[m\] the extreme point must stand beyond both ends for
/// [`ProfilePoints::shape_kind`] to read a shape: 0.5 mm (the measured
/// rail `avg_HR.BAN` stops 1.5 mm below its crown on the field side).
pub const SHAPE_MARGIN: f64 = 0.5e-3;

impl ProfilePoints {
    /// The kind the points' shape shows, for a file that declares none: a
    /// rail's crowned head has its highest point inside, above both ends (a
    /// wheel's highest point is an end: the field-side chamfer or the flange
    /// back); a wheel's flange hangs down, its lowest point (the flange tip)
    /// inside, below both ends (a rail's lowest point is an end: the foot
    /// of the gauge face). `None` when neither or both hold by
    /// [`SHAPE_MARGIN`] (a flat plane, a tread without its flange).
    ///
    /// ```
    /// use wheelrail_profile::{builtin, ProfileKind};
    /// assert_eq!(builtin("S1002").unwrap().shape_kind(), Some(ProfileKind::Wheel));
    /// assert_eq!(builtin("UIC60").unwrap().shape_kind(), Some(ProfileKind::Rail));
    /// ```
    pub fn shape_kind(&self) -> Option<ProfileKind> {
        let n = self.s.len().min(self.z.len());
        if n < 3 || self.z[..n].iter().any(|z| !z.is_finite()) {
            return None;
        }
        let z = &self.z[..n];
        let (first, last) = (z[0], z[n - 1]);
        let inside = &z[1..n - 1];
        let top = inside.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let bottom = inside.iter().copied().fold(f64::INFINITY, f64::min);
        let crowned = top > first.max(last) + SHAPE_MARGIN;
        let flanged = bottom < first.min(last) - SHAPE_MARGIN;
        match (crowned, flanged) {
            (true, false) => Some(ProfileKind::Rail),
            (false, true) => Some(ProfileKind::Wheel),
            _ => None,
        }
    }
}

/// Rejects a profile that declares the other kind (`kind: None` passes).
///
/// ```
/// use wheelrail_profile::{builtin, expect_kind, ProfileKind};
/// let s1002 = builtin("S1002").unwrap();
/// assert!(expect_kind(&s1002, ProfileKind::Wheel).is_ok());
/// assert!(expect_kind(&s1002, ProfileKind::Rail).is_err());
/// ```
pub fn expect_kind(points: &ProfilePoints, kind: ProfileKind) -> Result<(), ProfileError> {
    match points.kind {
        Some(found) if found != kind => Err(ProfileError::WrongKind {
            name: points.name.clone(),
            expected: kind,
            found,
        }),
        _ => Ok(()),
    }
}
