//! Finite-element wheel and rail bodies (the thesis' chapter 4: FEMG, RBC,
//! RFPP around ABAQUS), condensed onto the potential-contact surface so that
//! the exact contact solver of `wheelrail-contact` takes them as a compliance
//! in place of the half-space influence coefficients.
//!
//! Frames: every body is meshed in the contact frame of the exact solver,
//! x along the rolling direction, y lateral, z the contact normal pointing
//! from the rail into the wheel (see docs/fem.md).

pub mod mesh;
pub mod vtk;
