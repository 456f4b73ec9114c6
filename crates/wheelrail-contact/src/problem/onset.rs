//! Where a wheel's primary contact moves onto its flange.

use wheelrail_geometry::{ContactSolver, GeometryError, Side};

/// The first shift, on the grid `j · step` from 0 toward `shift` \[m\] (and
/// `shift` itself), at which the primary contact of `side` is a flange
/// contact (`ContactPoint::flange`): the flange-contact shift x_f to within
/// one step, if the wheelset's shift toward that wheel reaches it; `None`
/// if it does not. Only shifts toward the wheel's own rail are scanned
/// (σ·shift > 0).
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
    for y in shifts {
        let row = solver.solve(y)?;
        if !row.contacts(side).is_empty() && row.primary(side).flange {
            return Ok(Some(y));
        }
    }
    Ok(None)
}
