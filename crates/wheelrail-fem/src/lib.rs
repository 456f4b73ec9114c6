//! Finite-element wheel and rail bodies (the thesis' chapter 4: FEMG, RBC,
//! RFPP around ABAQUS), condensed onto the potential-contact surface so that
//! the exact contact solver of `wheelrail-contact` takes them as a compliance
//! in place of the half-space influence coefficients.
//!
//! Frames: every body is meshed in the contact frame of the exact solver,
//! x along the rolling direction, y lateral, z the contact normal pointing
//! from the rail into the wheel (see docs/fem.md).
//!
//! * [`mesh`]: hexahedral meshes — the structured block, the wheel (surface
//!   of revolution) and rail (extrusion) blocks around a contact with the
//!   thesis' node sets, their potential-contact faces on the exact solver's
//!   grid, analytic and real-profile bodies;
//! * [`vtk`]: `.vtu` files of a mesh and its results for ParaView.

pub mod mesh;
pub mod vtk;
