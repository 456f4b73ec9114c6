//! Condensation of a body's stiffness onto its potential-contact surface:
//! the flexibility the exact contact solver takes in place of the
//! half-space influence coefficients (issue #11 item 4; the thesis solved
//! the whole FE model with penalty interface elements instead, Moas 1987
//! §4.1, which added the "stiffness in stick" compliance this avoids).
//!
//! # What is computed
//!
//! For each cell l of the contact [`Grid`] and each direction b ∈ (z, x, y)
//! the body is loaded by a uniform traction of 1 Pa in direction b over the
//! cell's element faces (consistent nodal forces `W`, scaled so that the
//! force is 1 Pa × the cell's projected area dx·dy, as the half-space
//! coefficients are per projected area); the displacement is read at
//! every cell centre k (`E`: the face's shape functions at the centre, for
//! one 20-node face per cell corners −¼ and mid-edges +½; for 2 × 2 faces
//! per cell the corner node at the centre). With the constrained stiffness
//! K of the body
//!
//! ```text
//! G = Eᵀ K⁻¹ W     (3n × 3n, [m/Pa]; component order (z, x, y) per cell)
//! ```
//!
//! G is the body's own flexibility: displacement of the body per unit
//! traction applied *to that body*. For the pair, with the traction T on
//! the wheel and −T on the rail, the displacement difference wheel − rail
//! is (G_wheel + G_rail) T, which is the sign contract of the exact
//! solver's compliance (`u_n = A_nn p ≥ 0`, `u_t` wheel minus rail under
//! the traction on the wheel; `wheelrail_contact::exact::compliance`), so
//! the pair's compliance is the plain sum, [`pair_compliance`].
//!
//! E and W differ (point value against consistent load), so G is symmetric
//! only up to the discretisation error; reciprocity says the exact operator
//! is symmetric, and the solvers need a symmetric positive definite A_nn,
//! so the pair's compliance is symmetrised, (G + Gᵀ)/2, and the measured
//! asymmetry max|G − Gᵀ| / max|diag G| is reported
//! ([`Flexibility::asymmetry`]).
//!
//! # Cost and the directions of the frame
//!
//! 3n solves (n = nx·ny cells) with one factorisation, in column blocks of
//! [`COLUMNS_PER_SOLVE`]. The loads and displacements are in the contact
//! frame's fixed axes for every cell, the planar approximation the
//! half-space solver makes too (the wheel's surface turns by x/r0 over the
//! patch, 1.4 ° at x = 10 mm on r0 = 0.42 m).
//!
//! The translation shortcut the issue names (loads on one cross-section,
//! shifted along x) works because the blocks are uniform along x over
//! their whole length (`mesh::body`); it is done in `model`
//! (`Condensation::Translated`, 3 ny solves per body) on the columns this
//! module computes ([`columns`]).

use crate::error::FemError;
use crate::load::add_face_traction;
use crate::mesh::body::BodyMesh;
use crate::mesh::surface::{ContactSurface, HexFace};
use crate::mesh::ElementKind;
use crate::solve::StaticSolver;
use faer::Mat;
use wheelrail_contact::exact::Grid;

/// Load cases solved together (columns of one multi-right-hand-side solve).
pub const COLUMNS_PER_SOLVE: usize = 96;

/// A body's (or a pair's) flexibility on the contact grid.
#[derive(Clone, Debug)]
pub struct Flexibility {
    /// the contact grid
    pub grid: Grid,
    /// row-major 3n × 3n \[m/Pa\]: `matrix[(3k + a)·3n + 3l + b]` is the
    /// displacement component a at the centre of cell k per unit uniform
    /// traction component b on cell l; components 0 = z (normal), 1 = x, 2 = y
    pub matrix: Vec<f64>,
}

impl Flexibility {
    /// Number of cells n.
    pub fn cells(&self) -> usize {
        self.grid.len()
    }

    /// Entry (k, a; l, b) \[m/Pa\].
    pub fn at(&self, k: usize, a: usize, l: usize, b: usize) -> f64 {
        let m = 3 * self.cells();
        self.matrix[(3 * k + a) * m + 3 * l + b]
    }

    /// max|G − Gᵀ| / max|diag G| (0 for a symmetric matrix).
    pub fn asymmetry(&self) -> f64 {
        let m = 3 * self.cells();
        let diag = (0..m).map(|i| self.matrix[i * m + i].abs()).fold(0.0, f64::max);
        let mut worst: f64 = 0.0;
        for i in 0..m {
            for j in i + 1..m {
                worst = worst.max((self.matrix[i * m + j] - self.matrix[j * m + i]).abs());
            }
        }
        worst / diag
    }

    /// The symmetric part (G + Gᵀ)/2.
    pub fn symmetrised(&self) -> Flexibility {
        let m = 3 * self.cells();
        let mut out = self.matrix.clone();
        for i in 0..m {
            for j in i + 1..m {
                let v = 0.5 * (self.matrix[i * m + j] + self.matrix[j * m + i]);
                out[i * m + j] = v;
                out[j * m + i] = v;
            }
        }
        Flexibility {
            grid: self.grid,
            matrix: out,
        }
    }

    /// The blocks of the exact solver's dense compliance (layout of
    /// `wheelrail_contact::exact::DenseCompliance`): `nn` n × n, `tt` 2n × 2n
    /// (x, y interleaved), `nt` n × 2n, `tn` 2n × n, all row-major.
    pub fn blocks(&self) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
        let n = self.cells();
        let mut nn = vec![0.0; n * n];
        let mut tt = vec![0.0; 4 * n * n];
        let mut nt = vec![0.0; 2 * n * n];
        let mut tn = vec![0.0; 2 * n * n];
        for k in 0..n {
            for l in 0..n {
                nn[k * n + l] = self.at(k, 0, l, 0);
                for a in 0..2 {
                    nt[k * 2 * n + 2 * l + a] = self.at(k, 0, l, 1 + a);
                    tn[(2 * k + a) * n + l] = self.at(k, 1 + a, l, 0);
                    for b in 0..2 {
                        tt[(2 * k + a) * 2 * n + 2 * l + b] = self.at(k, 1 + a, l, 1 + b);
                    }
                }
            }
        }
        (nn, tt, nt, tn)
    }
}

/// The face's parent index of the load module (0..6: r−, r+, s−, s+, t−, t+).
pub(crate) fn face_index(face: HexFace) -> usize {
    match face {
        HexFace::RMinus => 0,
        HexFace::RPlus => 1,
        HexFace::SMinus => 2,
        HexFace::SPlus => 3,
        HexFace::TMinus => 4,
        HexFace::TPlus => 5,
    }
}

/// The nodes and weights that give the displacement at the centre of cell
/// k from the nodal displacements (module doc, `E`).
pub fn centre_weights(surface: &ContactSurface, kind: ElementKind, k: usize) -> Vec<(usize, f64)> {
    let faces = surface.cell_faces(k);
    if surface.faces_per_cell == 2 {
        // faces (p, q) = (0, 0) … (1, 1): the centre is corner 2 (+, +) of face (0, 0)
        return vec![(faces[0].nodes[2], 1.0)];
    }
    let f = &faces[0];
    match kind {
        ElementKind::Hex8 => f.nodes.iter().map(|&n| (n, 0.25)).collect(),
        // serendipity face at (0, 0): corners −(1/4), mid-edges +1/2
        ElementKind::Hex20 => f
            .nodes
            .iter()
            .enumerate()
            .map(|(a, &n)| (n, if a < 4 { -0.25 } else { 0.5 }))
            .collect(),
    }
}

/// Adds to `forces` the consistent nodal forces of `traction` \[Pa\]
/// (contact-frame components (z, x, y)) uniform over cell k's faces, scaled
/// so that the total force is traction × the cell's projected area.
pub fn add_cell_traction(body: &BodyMesh, k: usize, traction: [f64; 3], forces: &mut [f64]) {
    let mesh = &body.mesh;
    let surface = &body.surface;
    let g = &surface.grid;
    let per_face = g.dx * g.dy / (surface.faces_per_cell * surface.faces_per_cell) as f64;
    for face in surface.cell_faces(k) {
        let fi = face_index(face.face);
        let area = crate::load::face_area(mesh, face.element, fi);
        let s = per_face / area;
        // (z, x, y) → (x, y, z)
        let t = [s * traction[1], s * traction[2], s * traction[0]];
        add_face_traction(mesh, face.element, fi, &|_, _| t, forces);
    }
}

/// Some columns of a body's flexibility: the displacements at every cell
/// centre under unit tractions on the `loaded` cells only.
#[derive(Clone, Debug)]
pub struct Columns {
    /// the grid of the body's contact surface
    pub grid: Grid,
    /// the loaded cells
    pub loaded: Vec<usize>,
    /// row-major 3n × 3L \[m/Pa\] (L = `loaded.len()`):
    /// `values[(3k + a)·3L + 3q + b]` is component a at cell k per unit
    /// traction component b on cell `loaded[q]`; components (z, x, y)
    pub values: Vec<f64>,
}

impl Columns {
    /// Entry (k, a; loaded\[q\], b) \[m/Pa\].
    pub fn at(&self, k: usize, a: usize, q: usize, b: usize) -> f64 {
        let w = 3 * self.loaded.len();
        self.values[(3 * k + a) * w + 3 * q + b]
    }
}

/// The flexibility columns of the `loaded` cells of one body (module doc),
/// with `solver` the factorised stiffness of `body.mesh` under its
/// supports. `progress(done, total)` is called after each block of solves.
///
/// # Errors
/// The solver's errors ([`FemError::RhsLength`] cannot happen here).
pub fn columns(
    body: &BodyMesh,
    solver: &StaticSolver,
    loaded: &[usize],
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Columns, FemError> {
    let grid = body.surface.grid;
    let n = grid.len();
    let width = 3 * loaded.len();
    let n_dof = body.mesh.n_dof();
    let readout: Vec<Vec<(usize, f64)>> = (0..n)
        .map(|k| centre_weights(&body.surface, body.mesh.kind, k))
        .collect();
    let mut values = vec![0.0; 3 * n * width];
    let mut start = 0;
    let mut f = vec![0.0; n_dof];
    while start < width {
        let cols = COLUMNS_PER_SOLVE.min(width - start);
        let mut w = Mat::<f64>::zeros(n_dof, cols);
        for c in 0..cols {
            let column = start + c;
            let (q, b) = (column / 3, column % 3);
            f.iter_mut().for_each(|v| *v = 0.0);
            let mut t = [0.0; 3];
            t[b] = 1.0;
            add_cell_traction(body, loaded[q], t, &mut f);
            for (i, v) in f.iter().enumerate() {
                if *v != 0.0 {
                    w[(i, c)] = *v;
                }
            }
        }
        let u = solver.solve_many(w.as_ref(), false)?;
        for c in 0..cols {
            let column = start + c;
            for (k, weights) in readout.iter().enumerate() {
                for a in 0..3 {
                    // contact-frame component a (z, x, y) → mesh direction (x, y, z)
                    let d = [2, 0, 1][a];
                    let v: f64 = weights.iter().map(|&(node, wt)| wt * u[(3 * node + d, c)]).sum();
                    values[(3 * k + a) * width + column] = v;
                }
            }
        }
        start += cols;
        progress(start, width);
    }
    Ok(Columns {
        grid,
        loaded: loaded.to_vec(),
        values,
    })
}

/// The whole flexibility of one body on its contact surface (every cell
/// loaded; module doc).
///
/// # Errors
/// As [`columns`].
pub fn flexibility(
    body: &BodyMesh,
    solver: &StaticSolver,
    mut progress: impl FnMut(usize, usize),
) -> Result<Flexibility, FemError> {
    let all: Vec<usize> = (0..body.surface.grid.len()).collect();
    let c = columns(body, solver, &all, &mut progress)?;
    Ok(Flexibility {
        grid: c.grid,
        matrix: c.values,
    })
}

/// The pair's compliance: the wheel's and the rail's flexibilities summed
/// and symmetrised (module doc), and the asymmetry of the sum before.
///
/// # Panics
/// If the two are on different grids.
pub fn pair_compliance(wheel: &Flexibility, rail: &Flexibility) -> (Flexibility, f64) {
    assert_eq!(wheel.grid, rail.grid, "the two bodies must be condensed on one grid");
    let sum = Flexibility {
        grid: wheel.grid,
        matrix: wheel.matrix.iter().zip(&rail.matrix).map(|(a, b)| a + b).collect(),
    };
    let asym = sum.asymmetry();
    (sum.symmetrised(), asym)
}
