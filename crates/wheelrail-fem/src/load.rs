//! Consistent nodal forces of surface tractions on element faces.
//!
//! # Face numbering
//!
//! Face f of a hexahedron lies on a plane of constant parent coordinate:
//!
//! ```text
//! face 0: r = −1   face 1: r = +1
//! face 2: s = −1   face 3: s = +1
//! face 4: t = −1   face 5: t = +1
//! ```
//!
//! (in a [`crate::mesh::structured::Block`] before mapping: XMIN, XMAX,
//! YMIN, YMAX, ZMIN, ZMAX). A face is parametrised by the two other parent
//! coordinates (u, v) taken cyclically after the fixed one ((s, t) for
//! r-faces, (t, r) for s-faces, (r, s) for t-faces), so that
//! n dA = ± (∂x/∂u × ∂x/∂v) du dv is the *outward* normal (+ on the + faces
//! of an element with det J > 0).
//!
//! The consistent force on node a is fₐ = ∫_face Nₐ t(x, n) dA, integrated
//! with the full Gauss rule of the element on the face (Zienkiewicz & Taylor
//! vol. 1, §6.8; Bathe §5.3.3, eq. 4.28): exact for a uniform traction on a
//! flat face. On a flat 8-node serendipity face under a uniform traction each
//! corner receives −1/12 and each mid-side node +1/3 of the total.

use crate::element::gauss::quad_rule;
use crate::element::shape::{jacobian, shape};
use crate::error::FemError;
use crate::mesh::{ElementKind, Mesh};

/// The fixed parent axis and its sign of face `face` (0..6).
///
/// # Panics
/// If `face` ≥ 6.
pub fn face_axis(face: usize) -> (usize, f64) {
    assert!(face < 6, "a hexahedron has faces 0..6, not {face}");
    (face / 2, if face.is_multiple_of(2) { -1.0 } else { 1.0 })
}

/// The element-local nodes on face `face`.
pub fn face_nodes(kind: ElementKind, face: usize) -> Vec<usize> {
    let (axis, sign) = face_axis(face);
    kind.parent_nodes()
        .iter()
        .enumerate()
        .filter(|(_, p)| p[axis] == sign)
        .map(|(a, _)| a)
        .collect()
}

/// The parent point of face coordinates (u, v) on face `face`.
fn face_point(face: usize, u: f64, v: f64) -> [f64; 3] {
    let (axis, sign) = face_axis(face);
    let mut p = [0.0; 3];
    p[axis] = sign;
    p[(axis + 1) % 3] = u;
    p[(axis + 2) % 3] = v;
    p
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// One face integration point: position \[m\], unit outward normal, and
/// the weight × area Jacobian dA \[m²\], with the shape functions there.
struct FacePoint {
    x: [f64; 3],
    normal: [f64; 3],
    da: f64,
    n: [f64; 20],
}

fn face_points(mesh: &Mesh, element: usize, face: usize) -> Vec<FacePoint> {
    let kind = mesh.kind;
    let (axis, sign) = face_axis(face);
    let coords: Vec<[f64; 3]> = mesh.element(element).iter().map(|&n| mesh.nodes[n]).collect();
    quad_rule(kind)
        .iter()
        .map(|g| {
            let p = face_point(face, g.parent[0], g.parent[1]);
            let sh = shape(kind, p);
            let j = jacobian(&coords, &sh.dn[..kind.nodes()]);
            let col = |k: usize| [j[0][k], j[1][k], j[2][k]];
            let nv = cross(col((axis + 1) % 3), col((axis + 2) % 3));
            let len = (nv[0] * nv[0] + nv[1] * nv[1] + nv[2] * nv[2]).sqrt();
            let mut x = [0.0; 3];
            for (a, c) in coords.iter().enumerate() {
                for d in 0..3 {
                    x[d] += sh.n[a] * c[d];
                }
            }
            FacePoint {
                x,
                normal: [sign * nv[0] / len, sign * nv[1] / len, sign * nv[2] / len],
                da: g.weight * len,
                n: sh.n,
            }
        })
        .collect()
}

/// The area of face `face` of `element` \[m²\] (by the same rule).
pub fn face_area(mesh: &Mesh, element: usize, face: usize) -> f64 {
    face_points(mesh, element, face).iter().map(|p| p.da).sum()
}

/// Adds the consistent nodal forces \[N\] of the traction `traction(x, n)`
/// \[Pa\] (force per area on the body at point x with unit outward normal n)
/// over face `face` of `element` to `forces` (3 per node of the mesh).
pub fn add_face_traction(
    mesh: &Mesh,
    element: usize,
    face: usize,
    traction: &impl Fn([f64; 3], [f64; 3]) -> [f64; 3],
    forces: &mut [f64],
) {
    let el = mesh.element(element);
    let on_face = face_nodes(mesh.kind, face);
    for p in face_points(mesh, element, face) {
        let t = traction(p.x, p.normal);
        for &a in &on_face {
            for d in 0..3 {
                forces[3 * el[a] + d] += p.n[a] * t[d] * p.da;
            }
        }
    }
}

/// Adds the consistent forces of a pressure `pressure(x)` \[Pa\] (positive
/// pushing into the body: t = −p n) over the faces `faces`.
pub fn add_pressure(mesh: &Mesh, faces: &[(usize, usize)], pressure: impl Fn([f64; 3]) -> f64, forces: &mut [f64]) {
    let t = |x: [f64; 3], n: [f64; 3]| {
        let p = pressure(x);
        [-p * n[0], -p * n[1], -p * n[2]]
    };
    for &(e, f) in faces {
        add_face_traction(mesh, e, f, &t, forces);
    }
}

/// The element faces (element, face) whose nodes all lie in the node set
/// `name`: the boundary faces of a named surface.
///
/// # Errors
/// [`FemError::UnknownNodeSet`].
pub fn faces_on_node_set(mesh: &Mesh, name: &str) -> Result<Vec<(usize, usize)>, FemError> {
    let set = crate::constraint::node_set(mesh, name)?;
    let mut inside = vec![false; mesh.nodes.len()];
    for &n in set {
        inside[n] = true;
    }
    let faces: Vec<Vec<usize>> = (0..6).map(|f| face_nodes(mesh.kind, f)).collect();
    let mut out = Vec::new();
    for e in 0..mesh.n_elements() {
        let el = mesh.element(e);
        for (f, nodes) in faces.iter().enumerate() {
            if nodes.iter().all(|&a| inside[el[a]]) {
                out.push((e, f));
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::structured::Block;

    #[test]
    fn face_node_counts() {
        for f in 0..6 {
            assert_eq!(face_nodes(ElementKind::Hex8, f).len(), 4);
            assert_eq!(face_nodes(ElementKind::Hex20, f).len(), 8);
        }
    }

    #[test]
    fn uniform_pressure_on_a_flat_serendipity_face() {
        // one 2 × 3 × 1.5 element, pressure p on its top face (t = +1, area 6):
        // total −p·6 ẑ; corners −1/12, mid-sides +1/3 of the total
        // (Zienkiewicz & Taylor vol. 1, fig. 6.16)
        let b = Block::new(ElementKind::Hex20, &[0.0, 2.0], &[0.0, 3.0], &[0.0, 1.5]);
        let mesh = &b.mesh;
        let p = 1.0e6;
        let mut f = vec![0.0; mesh.n_dof()];
        let faces = faces_on_node_set(mesh, "ZMAX").unwrap();
        assert_eq!(faces, vec![(0, 5)]);
        add_pressure(mesh, &faces, |_| p, &mut f);
        let total = -p * 6.0;
        let el = mesh.element(0);
        for a in face_nodes(ElementKind::Hex20, 5) {
            let share = if a < 8 { -1.0 / 12.0 } else { 1.0 / 3.0 };
            assert!(
                (f[3 * el[a] + 2] - share * total).abs() < 1e-9 * p,
                "node {a}: {}",
                f[3 * el[a] + 2]
            );
            assert!(f[3 * el[a]].abs() < 1e-9 && f[3 * el[a] + 1].abs() < 1e-9);
        }
        assert!((f.iter().skip(2).step_by(3).sum::<f64>() - total).abs() < 1e-9 * p);
        // every face of the box: outward normals, areas
        for (face, area, axis, sign) in [
            (0, 4.5, 0, -1.0),
            (1, 4.5, 0, 1.0),
            (2, 3.0, 1, -1.0),
            (3, 3.0, 1, 1.0),
            (4, 6.0, 2, -1.0),
            (5, 6.0, 2, 1.0),
        ] {
            assert!((face_area(mesh, 0, face) - area).abs() < 1e-13);
            let mut g = vec![0.0; mesh.n_dof()];
            // traction = outward normal: total force = area × n
            add_face_traction(mesh, 0, face, &|_, n| n, &mut g);
            let s: f64 = g.iter().skip(axis).step_by(3).sum();
            assert!((s - sign * area).abs() < 1e-13, "face {face}");
        }
    }

    #[test]
    fn traction_on_a_distorted_face_sums_to_traction_times_area() {
        // a sheared, graded 8-node and 20-node face: Σ f = t · A for a uniform t,
        // A = the exact area of the (planar parallelogram) face
        for kind in [ElementKind::Hex8, ElementKind::Hex20] {
            let b = Block::new(kind, &[0.0, 1.0, 3.0], &[0.0, 2.0], &[0.0, 1.0])
                .map(|[x, y, z]| [x + 0.3 * y, y, z + 0.1 * x]);
            let mesh = &b.mesh;
            let faces = faces_on_node_set(mesh, "YMAX").unwrap();
            assert_eq!(faces.len(), 2);
            let mut f = vec![0.0; mesh.n_dof()];
            let t = [1.0, -2.0, 0.5];
            for &(e, face) in &faces {
                add_face_traction(mesh, e, face, &|_, _| t, &mut f);
            }
            // the y = 2 face: x ∈ [0.6, 3.6], z = 0.1 (x − 0.6) + [0, 1]: spanned
            // by (3, 0, 0.3) and (0, 0, 1), area |(3,0,0.3) × (0,0,1)| = 3
            let area = 3.0;
            for d in 0..3 {
                let s: f64 = f.iter().skip(d).step_by(3).sum();
                assert!((s - t[d] * area).abs() < 1e-13, "{kind:?} {d}: {s}");
            }
        }
    }
}
