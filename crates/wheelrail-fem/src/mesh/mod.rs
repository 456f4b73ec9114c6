//! Meshes of hexahedral elements: the node and element data, and the
//! structured block generator every body mesh is mapped from.
//!
//! # Node order
//!
//! Elements follow VTK's node order (`VTK_HEXAHEDRON` = 12 for 8 nodes,
//! `VTK_QUADRATIC_HEXAHEDRON` = 25 for 20), so a mesh writes to a `.vtu`
//! file without renumbering. In the element's parent coordinates
//! (r, s, t) ∈ [−1, 1]³:
//!
//! ```text
//! corners  0 (−,−,−)  1 (+,−,−)  2 (+,+,−)  3 (−,+,−)
//!          4 (−,−,+)  5 (+,−,+)  6 (+,+,+)  7 (−,+,+)
//! mid-edge 8 (0-1)  9 (1-2)  10 (2-3)  11 (3-0)
//!          12 (4-5) 13 (5-6) 14 (6-7)  15 (7-4)
//!          16 (0-4) 17 (1-5) 18 (2-6)  19 (3-7)
//! ```
//!
//! # Modules
//!
//! * [`structured`]: the tensor-product block every body is mapped from;
//! * [`body`]: the wheel (surface of revolution) and rail (extrusion)
//!   blocks around a contact, in the contact solver's frame, with the
//!   thesis' node sets;
//! * [`surface`]: the potential-contact faces, cell by cell of the
//!   solver's grid;
//! * [`analytic`]: the thesis' Example #1 and #2 bodies;
//! * [`profiles`]: the wheel and rail of a real wheelset from its
//!   profiles, on the geometry crate's gap surface;
//! * [`options`]: sizes, grading, element kind, and the errors.

pub mod analytic;
pub mod body;
mod grading;
pub mod options;
pub mod profiles;
pub mod structured;
pub mod surface;

pub use analytic::{BodyPair, CrossedBodies, Crown};
pub use body::{rail_extrusion, wheel_of_inclined_revolution, wheel_of_revolution, BodyKind, BodyMesh};
pub use options::{MeshError, MeshOptions, SemiAxes, Size};
pub use profiles::ProfileContact;
pub use surface::{ContactSurface, HexFace, SurfaceFace};

use std::collections::BTreeMap;

/// The element family of a mesh.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ElementKind {
    /// trilinear 8-node hexahedron (a cross-check only)
    Hex8,
    /// quadratic serendipity 20-node hexahedron (the thesis' element)
    Hex20,
}

impl ElementKind {
    /// Nodes per element.
    pub fn nodes(self) -> usize {
        match self {
            ElementKind::Hex8 => 8,
            ElementKind::Hex20 => 20,
        }
    }

    /// The VTK cell type number.
    pub fn vtk_type(self) -> u8 {
        match self {
            ElementKind::Hex8 => 12,
            ElementKind::Hex20 => 25,
        }
    }

    /// Parent coordinates (r, s, t) of each node, in the module's node order.
    pub fn parent_nodes(self) -> &'static [[f64; 3]] {
        match self {
            ElementKind::Hex8 => &PARENT_NODES[..8],
            ElementKind::Hex20 => &PARENT_NODES,
        }
    }
}

const PARENT_NODES: [[f64; 3]; 20] = [
    [-1.0, -1.0, -1.0],
    [1.0, -1.0, -1.0],
    [1.0, 1.0, -1.0],
    [-1.0, 1.0, -1.0],
    [-1.0, -1.0, 1.0],
    [1.0, -1.0, 1.0],
    [1.0, 1.0, 1.0],
    [-1.0, 1.0, 1.0],
    [0.0, -1.0, -1.0],
    [1.0, 0.0, -1.0],
    [0.0, 1.0, -1.0],
    [-1.0, 0.0, -1.0],
    [0.0, -1.0, 1.0],
    [1.0, 0.0, 1.0],
    [0.0, 1.0, 1.0],
    [-1.0, 0.0, 1.0],
    [-1.0, -1.0, 0.0],
    [1.0, -1.0, 0.0],
    [1.0, 1.0, 0.0],
    [-1.0, 1.0, 0.0],
];

/// A mesh of one element family: node coordinates \[m\], connectivity and
/// named node sets (the thesis' WTOP, EDGE2, EDGE3, RAIL2, RAIL3, RBOT and
/// the faces of a block).
#[derive(Clone, Debug, PartialEq)]
pub struct Mesh {
    /// element family
    pub kind: ElementKind,
    /// node coordinates (x, y, z) \[m\] in the body's frame
    pub nodes: Vec<[f64; 3]>,
    /// `kind.nodes()` node indices per element, in the module's node order
    pub connectivity: Vec<usize>,
    /// named node sets, node indices sorted ascending
    pub node_sets: BTreeMap<String, Vec<usize>>,
}

impl Mesh {
    /// Number of elements.
    pub fn n_elements(&self) -> usize {
        self.connectivity.len() / self.kind.nodes()
    }

    /// The node indices of element e.
    pub fn element(&self, e: usize) -> &[usize] {
        let n = self.kind.nodes();
        &self.connectivity[e * n..(e + 1) * n]
    }

    /// Number of degrees of freedom (three per node).
    pub fn n_dof(&self) -> usize {
        3 * self.nodes.len()
    }
}
