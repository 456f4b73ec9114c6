//! Hexahedral elements: Gauss rules, shape functions and Jacobians, element
//! stiffness and strain energy.
//!
//! # References
//! - O. C. Zienkiewicz, R. L. Taylor, J. Z. Zhu, *The Finite Element Method:
//!   Its Basis and Fundamentals*, 6th ed., 2005, ch. 6.
//! - K.-J. Bathe, *Finite Element Procedures*, 1996, ch. 5.
//! - T. J. R. Hughes, *The Finite Element Method*, 1987, ch. 3.

pub mod gauss;
pub mod shape;
pub mod stiffness;

pub use stiffness::{element_stiffness, strain_energy};
