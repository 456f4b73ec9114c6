//! The static analysis of the thesis (Moas 1987, §4.2.1, Figure 16): the
//! supports of each body, its factorised stiffness, and the recovery of
//! displacements, stresses and reactions from the contact tractions.
//!
//! # Supports
//!
//! "The wheel is constrained by rollers placed on all the interior edges";
//! "the rail is constrained in the 2- and 3-directions by rollers on the
//! interior edges" and its bottom nodes share one vertical displacement
//! carrying the load P (§4.2.1, §4.4). Here (thesis 1, 2, 3 = our z, x, y):
//!
//! | body | node set | fixed direction |
//! |---|---|---|
//! | wheel | WTOP (top face) | z |
//! | wheel | EDGE2 (faces across the rolling direction) | x |
//! | wheel | EDGE3 (lateral faces) | y |
//! | rail | RBOT (bottom face) | z |
//! | rail | RAIL2 (faces across the rolling direction) | x |
//! | rail | RAIL3 (lateral faces) | y |
//!
//! The thesis' tied RBOT with the load P on its one active node is the
//! same problem as RBOT fixed and the wheel and rail pressed together by
//! the rigid approach δ of the contact solver: the tied node's displacement
//! is δ, and the reaction at RBOT is the thesis' P. What is checked is its
//! eq. 4.1: the reactions at WTOP sum to −P (and at RBOT to +P).
//!
//! # Recovery
//!
//! With the contact tractions T (pressure and tangential tractions per
//! cell, on the wheel; −T on the rail), each body is solved once more for
//! the consistent loads of T, giving the displacement in the whole mesh,
//! the stresses (Gauss points extrapolated to the nodes and averaged) and
//! the reactions R = K u − f at the supports.

use crate::condense::add_cell_traction;
use crate::constraint::Constraints;
use crate::error::FemError;
use crate::material::Isotropic;
use crate::mesh::body::{BodyKind, BodyMesh};
use crate::solve::{node_set_sum, SolverOptions, StaticSolver};
use crate::stress::{nodal_stresses, Stress};

/// The thesis' supports of a body (module doc).
///
/// # Errors
/// [`FemError::UnknownNodeSet`] if the mesh lacks one of the sets.
pub fn supports(body: &BodyMesh) -> Result<Constraints, FemError> {
    let mut c = Constraints::new();
    let sets: [(&str, usize); 3] = match body.body {
        BodyKind::Wheel => [("WTOP", 2), ("EDGE2", 0), ("EDGE3", 1)],
        BodyKind::Rail => [("RBOT", 2), ("RAIL2", 0), ("RAIL3", 1)],
    };
    for (name, direction) in sets {
        c.fix_node_set(&body.mesh, name, direction, 0.0)?;
    }
    Ok(c)
}

/// The node set that carries the normal load of a body (WTOP or RBOT).
pub fn load_set(body: &BodyMesh) -> &'static str {
    match body.body {
        BodyKind::Wheel => "WTOP",
        BodyKind::Rail => "RBOT",
    }
}

/// A body ready for condensation and recovery: its mesh, material and
/// factorised stiffness under the thesis' supports.
#[derive(Debug)]
pub struct BodyModel {
    /// the mesh and its contact surface
    pub body: BodyMesh,
    /// the body's material
    pub material: Isotropic,
    /// the factorised stiffness
    pub solver: StaticSolver,
}

impl BodyModel {
    /// Assembles and factors the body's stiffness under [`supports`].
    ///
    /// # Errors
    /// The solver's errors (an inverted element, a bad material, …).
    pub fn new(body: BodyMesh, material: Isotropic, options: SolverOptions) -> Result<BodyModel, FemError> {
        let constraints = supports(&body)?;
        let solver = StaticSolver::new(&body.mesh, &constraints, &material, options)?;
        Ok(BodyModel { body, material, solver })
    }
}

/// The solution of one body under the contact tractions.
#[derive(Clone, Debug)]
pub struct BodyResult {
    /// displacement per node (x, y, z) \[m\], 3 per node
    pub displacement: Vec<f64>,
    /// nodal stresses (xx, yy, zz, yz, xz, xy) \[Pa\]
    pub stress: Vec<Stress>,
    /// the applied contact force on the body (x, y, z) \[N\]
    pub applied: [f64; 3],
    /// sum of the reactions over the load-carrying support (WTOP or RBOT),
    /// (x, y, z) \[N\]
    pub reaction_load_set: [f64; 3],
    /// sum of all reactions (x, y, z) \[N\]: −applied in equilibrium
    pub reaction_total: [f64; 3],
}

/// Solves `model` under the contact tractions `tractions` (per cell
/// (p, tx, ty) \[Pa\] acting on the wheel; the rail takes them negated),
/// and recovers displacements, stresses and reactions.
///
/// # Errors
/// [`FemError::TractionLength`] if `tractions` does not have one entry per
/// cell, the stress errors.
pub fn recover(model: &BodyModel, tractions: &[[f64; 3]]) -> Result<BodyResult, FemError> {
    let body = &model.body;
    let n = body.surface.grid.len();
    if tractions.len() != n {
        return Err(FemError::TractionLength {
            cells: n,
            got: tractions.len(),
        });
    }
    let sign = match body.body {
        BodyKind::Wheel => 1.0,
        BodyKind::Rail => -1.0,
    };
    let mut f = vec![0.0; body.mesh.n_dof()];
    for (k, t) in tractions.iter().enumerate() {
        if t.iter().any(|v| *v != 0.0) {
            add_cell_traction(body, k, [sign * t[0], sign * t[1], sign * t[2]], &mut f);
        }
    }
    let mut applied = [0.0; 3];
    for (i, v) in f.iter().enumerate() {
        applied[i % 3] += v;
    }
    let u = model.solver.solve(&f)?;
    let r = model.solver.reactions(&u, &f);
    let reaction_load_set = node_set_sum(&body.mesh, load_set(body), &r)?;
    let mut reaction_total = [0.0; 3];
    for (i, v) in r.iter().enumerate() {
        if model.solver.dof_map().free(i).is_none() {
            reaction_total[i % 3] += v;
        }
    }
    let stress = nodal_stresses(&body.mesh, &model.material, &u)?;
    Ok(BodyResult {
        displacement: u,
        stress,
        applied,
        reaction_load_set,
        reaction_total,
    })
}
