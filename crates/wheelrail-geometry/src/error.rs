//! The one error type of this crate.

use crate::side::Side;
use wheelrail_core::fmt::Sig;
use wheelrail_profile::ProfileKind;

/// What can go wrong while placing the bodies or searching for contact.
///
/// Every variant carries the numbers that explain it; none of them is ever
/// reported as a NaN in the results instead.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GeometryError {
    /// An input number is out of its range (not finite, not positive, ...).
    #[error("invalid {field} = {}: {reason}", Sig(*.value))]
    InvalidInput {
        /// Name of the field, as in the input structs.
        field: &'static str,
        /// The value given \[SI\].
        value: f64,
        /// What the value must satisfy.
        reason: &'static str,
    },
    /// A wheel profile was given where a rail is expected, or the reverse.
    #[error("{field}: profile {name} is declared a {found} profile")]
    WrongProfileKind {
        /// Name of the field (`wheelset.left`, `track.right`, ...).
        field: &'static str,
        /// Profile name.
        name: String,
        /// The kind the profile declares.
        found: ProfileKind,
    },
    /// The wheel profile does not reach `s = 0` (the tape circle), so the
    /// rolling radius `r(s) = r0 − (z(s) − z(0))` is undefined.
    #[error("wheel profile {name} does not reach the tape circle s = 0 (its s range is {} … {} m)", Sig(*.s_min), Sig(*.s_max))]
    NoTapeCircle {
        /// Profile name.
        name: String,
        /// Smallest `s` of the profile \[m\].
        s_min: f64,
        /// Largest `s` of the profile \[m\].
        s_max: f64,
    },
    /// No part of the wheel lies above its rail at this shift: the wheelset
    /// has fallen off the track, or the inputs place the bodies apart.
    #[error("no contact on the {side} wheel at lateral shift y = {} m: no part of it is above its rail (check track.gauge, wheelset.flange_back_distance and the profiles)", Sig(*.shift))]
    NoContact {
        /// Lateral shift of the wheelset \[m\].
        shift: f64,
        /// The wheel without contact.
        side: Side,
    },
    /// The roll angle at which both wheels touch was not found.
    #[error("contact search at lateral shift y = {} m did not converge after {iterations} iterations: lift mismatch {} m (left − right) at roll {} rad; the profiles may be too rough for an interpolating spline: try a smoothing length (0.1–1 mm)", Sig(*.shift), Sig(*.residual), Sig(*.roll))]
    NotConverged {
        /// Lateral shift of the wheelset \[m\].
        shift: f64,
        /// Iterations done.
        iterations: usize,
        /// Remaining difference of the left and right lifts \[m\].
        residual: f64,
        /// Roll angle of the last iterate \[rad\].
        roll: f64,
    },
    /// The rail profile does not reach `track.gauge_height` below its top on
    /// the gauge side (the part of the profile before its top), so it has no
    /// gauge point: a profile cut short (a measured head only), a flat
    /// "rail", or a gauge height deeper than the file.
    #[error(
        "{side} rail profile {name} reaches only {:.3} mm below its top on the gauge side; the gauge is measured {:.3} mm below the top (track.gauge_height): the profile has no gauge point (check that it includes the gauge face down to that depth, and track.gauge_height)",
        *.depth_reached * 1e3, *.gauge_height * 1e3
    )]
    NoGaugePoint {
        /// The rail.
        side: Side,
        /// Profile name.
        name: String,
        /// `track.gauge_height` \[m\].
        gauge_height: f64,
        /// How far below its top the gauge side of the (canted) profile
        /// reaches \[m\].
        depth_reached: f64,
    },
    /// The nominal radius is too small for the wheel profile: somewhere the
    /// rolling radius `r(s) = r0 − (z(s) − z(0))` falls to half of `r0` or
    /// below (the wheel surface would approach the axle).
    #[error("wheelset.nominal_radius = {} m is too small for {side} wheel profile {name}: its surface rises up to {} m above the tape circle, so the rolling radius r0 − {} m there is not above r0/2 (check the units of the profile and of wheelset.nominal_radius)", Sig(*.nominal_radius), Sig(*.height_above_tape), Sig(*.height_above_tape))]
    RadiusTooSmall {
        /// The wheel.
        side: Side,
        /// Profile name.
        name: String,
        /// `wheelset.nominal_radius` \[m\].
        nominal_radius: f64,
        /// Largest height of the wheel profile above its tape-circle height
        /// `z(0)` \[m\].
        height_above_tape: f64,
    },
    /// The wheelset does not fit the track: no flangeway clearance, or the
    /// centred wheelset does not rest on its treads.
    #[error(
        "the wheelset does not fit the track: {problem}; flangeway clearance {} (track.gauge {} m − flange-face distance {}, from wheelset.flange_back_distance {} m and the flange thicknesses {} m below the tape circle); check track.gauge, wheelset.flange_back_distance, wheelset.flange_back_position and the profiles",
        metres(*.clearance), Sig(*.gauge), metres(*.flange_face_distance), Sig(*.flange_back_distance), Sig(*.depth)
    )]
    DoesNotFit {
        /// What is wrong.
        problem: Misfit,
        /// Flangeway clearance `gauge − flange_face_distance` \[m\] (`None`
        /// when a wheel has no flange that deep; `crate::fit`).
        clearance: Option<f64>,
        /// Track gauge \[m\].
        gauge: f64,
        /// Flange-back distance of the wheelset \[m\].
        flange_back_distance: f64,
        /// Distance between the active flange faces at `depth` \[m\].
        flange_face_distance: Option<f64>,
        /// Depth below the tape circle at which the flanges were measured \[m\].
        depth: f64,
    },
    /// A non-zero yaw angle was asked for: only the vertical-plane problem
    /// (the thesis' WHRAIL, yaw = 0) is implemented.
    #[error("yaw angle {} rad is not supported yet (only 0)", Sig(*.yaw))]
    YawNotSupported {
        /// The yaw angle asked for \[rad\].
        yaw: f64,
    },
}

/// Why a wheelset does not fit its track ([`GeometryError::DoesNotFit`]).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Misfit {
    /// The flangeway clearance is not positive: the flanges do not pass
    /// between the rails.
    #[error("the flanges are wider apart than the gauge")]
    NoClearance,
    /// Centred, this wheel's primary contact is on its flange (or its tip).
    #[error("centred, the {side} wheel's contact is on its flange (contact angle {} rad, y_wheel {} m)", Sig(*.delta), Sig(*.y_wheel))]
    FlangeContactCentred {
        /// The wheel.
        side: Side,
        /// Its contact angle \[rad\].
        delta: f64,
        /// Its contact point on the wheel profile \[m\].
        y_wheel: f64,
    },
    /// Centred, this wheel's primary contact is at an end of its profile
    /// (within 1 mm): the rail is not under the tread (gauge too wide, or
    /// the wheels too close together).
    #[error("centred, the {side} wheel touches its rail at y_wheel {} m, the edge of its profile (s from {} to {} m)", Sig(*.y_wheel), Sig(*.s_min), Sig(*.s_max))]
    EdgeContactCentred {
        /// The wheel.
        side: Side,
        /// Its contact point on the wheel profile \[m\].
        y_wheel: f64,
        /// Smallest `s` of the wheel profile \[m\].
        s_min: f64,
        /// Largest `s` of the wheel profile \[m\].
        s_max: f64,
    },
    /// The highest point of this rail profile (canted) is one of its end
    /// points, with the surface falling away from it: the profile has no
    /// crowned head (upside down, or only a ramp).
    #[error("the {side} rail profile's highest point (s' {} m, z' {} m) is an end of the profile, not a crowned head: is the profile upside down or cut off?", Sig(*.s_top), Sig(*.z_top))]
    RailTopAtEnd {
        /// The rail.
        side: Side,
        /// `s'` of the highest point (canted profile frame) \[m\].
        s_top: f64,
        /// `z'` of the highest point \[m\].
        z_top: f64,
    },
    /// Centred, this rail's contact is within 1 mm of an end of the rail
    /// profile: the wheel rests on the profile's cut end, not on the head.
    #[error("centred, the {side} rail is touched at y_rail {} m, z_rail {} m, {} m from an end of its profile (not on its head)", Sig(*.y_rail), Sig(*.z_rail), Sig(*.end_distance))]
    RailEdgeContactCentred {
        /// The rail.
        side: Side,
        /// Its contact point, canted rail profile frame \[m\].
        y_rail: f64,
        /// Its contact height, canted rail profile frame \[m\].
        z_rail: f64,
        /// Distance of the contact from the nearer end of the rail profile \[m\].
        end_distance: f64,
    },
    /// Centred, the contact search failed.
    #[error("centred, the contact search failed ({0})")]
    CentredSearchFailed(Box<GeometryError>),
}

fn metres(v: Option<f64>) -> String {
    v.map_or_else(
        || "undefined (no flange that deep)".to_string(),
        |v| format!("{} m", Sig(v)),
    )
}
