//! The options of the body mesh generators and their validation.
//!
//! Block sizes are given in metres or as multiples of the contact
//! semi-axes (`a` along x, `b` along y, from Hertz or the half-space
//! solution), so that one case file meshes small and large patches alike.

use super::ElementKind;
use thiserror::Error;
use wheelrail_core::fmt::Sig;

/// The contact semi-axes that size a body block \[m\]: `a` along the rolling
/// direction x, `b` laterally along y (docs/conventions.md, "Hertz and
/// creep"). For a non-elliptic patch: the half-lengths of its bounding box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SemiAxes {
    /// semi-axis along x \[m\], > 0
    pub a: f64,
    /// semi-axis along y \[m\], > 0
    pub b: f64,
}

/// A block dimension: an absolute length, or a multiple of a semi-axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Size {
    /// a length \[m\]
    Metres(f64),
    /// this many times the semi-axis the dimension refers to (`a` for the
    /// half-length, `b` for the half-width, `max(a, b)` for the depth)
    TimesSemiAxis(f64),
}

impl Size {
    /// The length \[m\] for the semi-axis `semi` \[m\].
    pub fn resolve(self, semi: f64) -> f64 {
        match self {
            Size::Metres(v) => v,
            Size::TimesSemiAxis(f) => f * semi,
        }
    }

    fn value(self) -> f64 {
        match self {
            Size::Metres(v) | Size::TimesSemiAxis(v) => v,
        }
    }
}

/// Options of the wheel and rail block meshes ([`super::body`]).
///
/// The defaults and why: the compliance of a finite block supported on its
/// far faces converges to the half-space's as the block grows, the error
/// falling like (patch size / block size) and showing mostly as a rigid
/// offset of the whole patch, which the contact solver's approach absorbs.
/// In the rolling direction the mesh must be uniform with the grid's `dx`
/// over the whole block (steady rolling translates loads by whole cells),
/// so the element count grows linearly with `half_length`; laterally and in
/// depth only logarithmically (geometric grading). Hence a short block
/// along x (2 a: with the solver's usual 15 % margin the grid spans
/// ±1.15 a, so the mesh reaches 0.85 a beyond it on each side), a wider
/// one along y (4 b) and a deep one (5 max(a, b), far below the largest
/// subsurface shear at ≈ 0.5–0.8 b), graded by 2 (20-node elements take
/// that well). For the thesis' Example #1 (a = 3.80 mm, b = 2.72 mm) on a
/// 16 × 16 grid this is 28 × 24 × 6 elements, 57 591 DOF per body with
/// 20-node elements (15 225 with 8-node ones); on a 32 × 32 grid
/// 56 × 42 × 7, 225 543 DOF. Larger blocks are a case-file choice.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeshOptions {
    /// half-length of the block along x (arc length on the wheel); default
    /// 2 a. It is rounded up to whole grid cells beyond the grid.
    pub half_length: Size,
    /// half-width of the block along y; default 4 b
    pub half_width: Size,
    /// depth of the block below the contact surface; default 5 max(a, b)
    pub depth: Size,
    /// geometric growth ratio of consecutive element sizes laterally
    /// outside the grid and in depth, in \[1, 3\]; default 2
    pub growth: f64,
    /// element family; default 20-node (the thesis'), 8-node as a cross-check
    pub kind: ElementKind,
    /// element faces per grid cell along each of x and y: 1 (one face per
    /// cell, default) or 2 (2 × 2 faces, so that each cell centre is a
    /// corner node, the half-space's collocation point)
    pub faces_per_cell: usize,
}

impl Default for MeshOptions {
    fn default() -> Self {
        MeshOptions {
            half_length: Size::TimesSemiAxis(2.0),
            half_width: Size::TimesSemiAxis(4.0),
            depth: Size::TimesSemiAxis(5.0),
            growth: 2.0,
            kind: ElementKind::Hex20,
            faces_per_cell: 1,
        }
    }
}

/// Why a body mesh could not be built.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum MeshError {
    /// An option or input is out of its range.
    #[error("mesh option `{field}` = {}: {expected}", Sig(*value))]
    InvalidOption {
        /// the option's name (its key in a case file)
        field: &'static str,
        /// the value given
        value: f64,
        /// what is accepted
        expected: &'static str,
    },
    /// The block would end inside the potential-contact grid.
    #[error(
        "mesh option `{field}` = {} m: the block must reach beyond the potential-contact grid, whose edge is at {} m (with the translated condensation the grid is extended to 2 nx − 1 columns along x)", Sig(*value), Sig(*grid_edge)
    )]
    BlockWithinGrid {
        /// `half_length` or `half_width`
        field: &'static str,
        /// the resolved half-size \[m\]
        value: f64,
        /// the largest |coordinate| of the grid's edges along that axis \[m\]
        grid_edge: f64,
    },
    /// The body's surface cannot be meshed at lateral position `y`.
    #[error("{body} surface at y = {} m: {problem} (value {} m); narrow the block (`half_width`)", Sig(*y), Sig(*value))]
    Surface {
        /// `"wheel"` or `"rail"`
        body: &'static str,
        /// lateral position \[m\]
        y: f64,
        /// the offending value (the profile's rise, or the radius) \[m\]
        value: f64,
        /// what is wrong
        problem: &'static str,
    },
}

impl MeshOptions {
    /// Checks the options, naming the field that is out of range.
    ///
    /// # Errors
    /// [`MeshError::InvalidOption`].
    pub fn validate(&self) -> Result<(), MeshError> {
        for (field, size) in [
            ("half_length", self.half_length),
            ("half_width", self.half_width),
            ("depth", self.depth),
        ] {
            let v = size.value();
            if !(v.is_finite() && v > 0.0) {
                return Err(MeshError::InvalidOption {
                    field,
                    value: v,
                    expected: "a finite length or multiple of the semi-axis > 0",
                });
            }
        }
        if !(1.0..=3.0).contains(&self.growth) {
            return Err(MeshError::InvalidOption {
                field: "growth",
                value: self.growth,
                expected: "a growth ratio in [1, 3]",
            });
        }
        if !(1..=2).contains(&self.faces_per_cell) {
            return Err(MeshError::InvalidOption {
                field: "faces_per_cell",
                value: self.faces_per_cell as f64,
                expected: "1 or 2",
            });
        }
        Ok(())
    }
}

impl SemiAxes {
    /// Checks that both semi-axes are finite and positive.
    ///
    /// # Errors
    /// [`MeshError::InvalidOption`] naming `semi_axes.a` or `semi_axes.b`.
    pub fn validate(&self) -> Result<(), MeshError> {
        for (field, v) in [("semi_axes.a", self.a), ("semi_axes.b", self.b)] {
            if !(v.is_finite() && v > 0.0) {
                return Err(MeshError::InvalidOption {
                    field,
                    value: v,
                    expected: "a finite semi-axis > 0 [m]",
                });
            }
        }
        Ok(())
    }
}
