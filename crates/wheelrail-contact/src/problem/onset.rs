//! Where a wheel's primary contact moves onto its flange.

use wheelrail_core::numeric::bisect;
use wheelrail_geometry::{ContactSolver, GeometryError, Side};

/// The flange-contact shift x_f of `side` \[m\] if the wheelset's shift
/// toward that wheel reaches it before `shift`: the first shift of the grid
/// `j · step` from 0 toward `shift` (and `shift` itself) at which the
/// primary contact of `side` is a flange contact (`ContactPoint::flange`),
/// then bisected between it and the grid shift before it to
/// [`ONSET_RESOLUTION`] (the contact table's jump resolution), so that it
/// agrees with the table's x_f. `None` if the shift does not reach it.
/// Only shifts toward the wheel's own rail are scanned (σ·shift > 0).
pub fn flange_onset_before(
    solver: &ContactSolver,
    shift: f64,
    side: Side,
    step: f64,
) -> Result<Option<f64>, GeometryError> {
    if side.sign() * shift <= 0.0 {
        return Ok(None);
    }
    let n = (shift.abs() / step).floor() as usize;
    let shifts = (1..=n)
        .map(|j| shift.signum() * j as f64 * step)
        .chain(std::iter::once(shift));
    let on_flange = |y: f64| -> Result<bool, GeometryError> {
        let row = solver.solve(y)?;
        Ok(!row.contacts(side).is_empty() && row.primary(side).flange)
    };
    let mut before = 0.0;
    for y in shifts {
        if on_flange(y)? {
            // +1 on the flange, −1 before it; a failed search ends the bisection
            let mut failure = None;
            let x_f = bisect(
                |t| match on_flange(t) {
                    Ok(true) => 1.0,
                    Ok(false) => -1.0,
                    Err(e) => {
                        failure.get_or_insert(e);
                        1.0
                    }
                },
                before,
                y,
                ONSET_RESOLUTION,
            );
            return match failure {
                Some(e) => Err(e),
                None => Ok(Some(x_f)),
            };
        }
        before = y;
    }
    Ok(None)
}

/// The width to which the flange onset is bisected \[m\] (1 µm, the
/// contact table's default `jump_resolution`).
pub const ONSET_RESOLUTION: f64 = 1e-6;
