//! The potential-contact surface of a body mesh: which element faces lie on
//! which cell of the contact solver's [`Grid`].
//!
//! Each grid cell k = i + nx·j is covered by f × f element faces
//! (f = [`ContactSurface::faces_per_cell`], 1 or 2). Face (p, q) of cell
//! (i, j), p along x, q along y, has index `k·f² + p + f·q` in
//! [`ContactSurface::faces`], so cell k's faces are
//! `faces[k·f² .. (k+1)·f²]`.
//!
//! A face's nodes are listed in its own (x, y) parent coordinates (the
//! element's r and s, both increasing with the body's x and y):
//!
//! ```text
//!   y ↑   3 ───── 6 ───── 2         corners  0 (−,−)  1 (+,−)  2 (+,+)  3 (−,+)
//!     │   │               │         mid-edge 4 (0,−)  5 (+,0)  6 (0,+)  7 (−,0)
//!     │   7               5         (mid-edge nodes for 20-node elements only)
//!     │   │               │
//!     │   0 ───── 4 ───── 1
//!     └──────────────→ x (rolling; arc length on the wheel)
//! ```
//!
//! The face's parent axes give r × s along +z: the rail's outward normal
//! (its contact face is the element face t = +1) and the wheel's inward
//! one (its contact face is t = −1). The contact pressure pushes the
//! wheel toward +z and the rail toward −z: into each body, whichever way
//! its face's parent normal points.

use super::ElementKind;
use wheelrail_contact::exact::Grid;

/// A face of a hexahedron, by the parent coordinate that is constant on it
/// (VTK's face order: r = −1, r = +1, s = −1, s = +1, t = −1, t = +1).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum HexFace {
    /// r = −1
    RMinus,
    /// r = +1
    RPlus,
    /// s = −1
    SMinus,
    /// s = +1
    SPlus,
    /// t = −1 (the wheel's contact face: its depth parameter grows with t)
    TMinus,
    /// t = +1 (the rail's contact face)
    TPlus,
}

impl HexFace {
    /// Element-local node numbers (module [`super`]'s order) of a t-face in
    /// the face order of this module: 4 corners, then for 20-node elements
    /// 4 mid-edge nodes. `None` for the r- and s-faces, which never carry
    /// contact.
    pub fn local_nodes(self, kind: ElementKind) -> Option<&'static [usize]> {
        let all: &'static [usize] = match self {
            HexFace::TMinus => &[0, 1, 2, 3, 8, 9, 10, 11],
            HexFace::TPlus => &[4, 5, 6, 7, 12, 13, 14, 15],
            _ => return None,
        };
        Some(match kind {
            ElementKind::Hex8 => &all[..4],
            ElementKind::Hex20 => all,
        })
    }
}

/// One element face on the potential-contact surface.
#[derive(Clone, Debug, PartialEq)]
pub struct SurfaceFace {
    /// the element it belongs to
    pub element: usize,
    /// which face of that element
    pub face: HexFace,
    /// its nodes (mesh node indices) in the module's face order: 4 for
    /// 8-node, 8 for 20-node elements
    pub nodes: Vec<usize>,
}

/// The potential-contact surface of a body: its element faces cell by cell.
#[derive(Clone, Debug, PartialEq)]
pub struct ContactSurface {
    /// the contact solver's grid the faces cover
    pub grid: Grid,
    /// element faces per cell along x and along y (1 or 2)
    pub faces_per_cell: usize,
    /// the faces, `faces_per_cell²` per cell, cell-major (module doc)
    pub faces: Vec<SurfaceFace>,
    /// every node of the faces, sorted ascending (the node set `CONTACT`)
    pub nodes: Vec<usize>,
}

impl ContactSurface {
    /// The faces covering cell k = i + nx·j.
    pub fn cell_faces(&self, k: usize) -> &[SurfaceFace] {
        let m = self.faces_per_cell * self.faces_per_cell;
        &self.faces[k * m..(k + 1) * m]
    }
}
