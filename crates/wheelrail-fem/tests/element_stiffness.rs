//! Element stiffness checks: K_e is the Hessian of the strain energy
//! (central differences, energy computed independently of B and D from the
//! displacement gradient and Lamé's form), symmetric, positive semidefinite
//! with exactly six zero eigenvalues (the rigid-body modes) for a free
//! element and for a small free mesh.

#![allow(clippy::needless_range_loop)]

use faer::{Mat, Side};
use wheelrail_fem::assembly::Pattern;
use wheelrail_fem::element::{element_stiffness, strain_energy};
use wheelrail_fem::mesh::structured::Block;
use wheelrail_fem::mesh::ElementKind;
use wheelrail_fem::Isotropic;

/// A small deterministic generator in [−1, 1) (xorshift64*).
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let v = self.0.wrapping_mul(0x2545_f491_4f6c_dd1d);
        (v >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

/// The parent cube scaled to 2 × 1.5 × 1 with every node moved by up to
/// ±0.08 in each direction.
fn distorted_element(kind: ElementKind, rng: &mut Rng) -> Vec<[f64; 3]> {
    kind.parent_nodes()
        .iter()
        .map(|p| {
            [
                p[0] + 0.08 * rng.next(),
                0.75 * p[1] + 0.08 * rng.next(),
                0.5 * p[2] + 0.08 * rng.next(),
            ]
        })
        .collect()
}

fn eigenvalues(n: usize, a: impl Fn(usize, usize) -> f64) -> Vec<f64> {
    let m = Mat::from_fn(n, n, a);
    let mut ev = m.self_adjoint_eigenvalues(Side::Lower).unwrap();
    ev.sort_by(|a, b| a.partial_cmp(b).unwrap());
    ev
}

#[test]
fn stiffness_is_the_hessian_of_the_strain_energy() {
    let mat = Isotropic::new(2.0e11, 0.3).unwrap();
    let d = mat.d_matrix();
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for kind in [ElementKind::Hex8, ElementKind::Hex20] {
        let x = distorted_element(kind, &mut rng);
        let nd = 3 * kind.nodes();
        let k = element_stiffness(kind, &x, &d, 0).unwrap();
        let kmax = k.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let u: Vec<f64> = (0..nd).map(|_| rng.next()).collect();
        let w = |v: &[f64]| strain_energy(kind, &x, &mat, v, 0).unwrap();
        // W = ½ uᵀ K u exactly
        let ku: Vec<f64> = (0..nd).map(|i| (0..nd).map(|j| k[i * nd + j] * u[j]).sum()).collect();
        let quad: f64 = 0.5 * u.iter().zip(&ku).map(|(a, b)| a * b).sum::<f64>();
        assert!(
            (quad - w(&u)).abs() < 1e-12 * w(&u),
            "{kind:?}: ½uᵀKu {quad} vs W {}",
            w(&u)
        );
        // gradient: ∂W/∂uᵢ = (K u)ᵢ by central differences (exact for a quadratic)
        let h = 0.1;
        let mut max_grad_err = 0.0f64;
        for i in 0..nd {
            let (mut up, mut um) = (u.clone(), u.clone());
            up[i] += h;
            um[i] -= h;
            let g = (w(&up) - w(&um)) / (2.0 * h);
            max_grad_err = max_grad_err.max((g - ku[i]).abs());
        }
        let kumax = ku.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(
            max_grad_err < 1e-9 * kumax,
            "{kind:?}: gradient error {max_grad_err:e} of {kumax:e}"
        );
        // Hessian: K_ij = [W(+i+j) − W(+i−j) − W(−i+j) + W(−i−j)] / 4h²
        let mut max_hess_err = 0.0f64;
        for i in 0..nd {
            for j in i..nd {
                let e = |si: f64, sj: f64| {
                    let mut v = u.clone();
                    v[i] += si * h;
                    v[j] += sj * h;
                    w(&v)
                };
                let hij = (e(1.0, 1.0) - e(1.0, -1.0) - e(-1.0, 1.0) + e(-1.0, -1.0)) / (4.0 * h * h);
                max_hess_err = max_hess_err.max((hij - k[i * nd + j]).abs());
            }
        }
        println!(
            "{kind:?}: max |FD gradient − K u| / max|K u| = {:.2e}, max |FD Hessian − K| / max|K| = {:.2e}",
            max_grad_err / kumax,
            max_hess_err / kmax
        );
        assert!(
            max_hess_err < 1e-8 * kmax,
            "{kind:?}: Hessian error {max_hess_err:e} of {kmax:e}"
        );
    }
}

#[test]
fn free_element_has_six_rigid_modes_and_is_symmetric() {
    let d = Isotropic::default().d_matrix();
    let mut rng = Rng(42);
    for kind in [ElementKind::Hex8, ElementKind::Hex20] {
        let x = distorted_element(kind, &mut rng);
        let nd = 3 * kind.nodes();
        let k = element_stiffness(kind, &x, &d, 0).unwrap();
        let kmax = k.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for i in 0..nd {
            for j in 0..nd {
                assert!((k[i * nd + j] - k[j * nd + i]).abs() <= 1e-13 * kmax);
            }
        }
        let ev = eigenvalues(nd, |i, j| k[i * nd + j]);
        let top = ev[nd - 1];
        println!(
            "{kind:?}: |λ₁..₆|/λmax ≤ {:.1e}, λ₇/λmax = {:.2e}",
            ev[..6].iter().fold(0.0f64, |m, v| m.max(v.abs())) / top,
            ev[6] / top
        );
        for (m, &l) in ev.iter().enumerate() {
            if m < 6 {
                assert!(l.abs() < 1e-12 * top, "{kind:?} λ{m} = {l:e}");
            } else {
                assert!(l > 1e-6 * top, "{kind:?} λ{m} = {l:e}: a spurious zero-energy mode");
            }
        }
    }
}

#[test]
fn free_mesh_has_six_rigid_modes() {
    // a 2 × 2 × 1 block with its nodes shuffled a little, assembled through the
    // sparse pattern and expanded to a dense matrix
    let mut rng = Rng(7);
    for kind in [ElementKind::Hex8, ElementKind::Hex20] {
        let mut b = Block::new(kind, &[0.0, 1.0, 2.0], &[0.0, 0.7, 1.5], &[0.0, 1.0]);
        for p in &mut b.mesh.nodes {
            for c in p.iter_mut() {
                *c += 0.05 * rng.next();
            }
        }
        let mesh = &b.mesh;
        let pat = Pattern::new(mesh);
        let vals = pat.assemble(mesh, &Isotropic::default()).unwrap();
        let n = mesh.n_dof();
        let mut dense = vec![0.0; n * n];
        for j in 0..n {
            for k in pat.col_ptr[j]..pat.col_ptr[j + 1] {
                let i = pat.row_idx[k];
                dense[i * n + j] = vals[k];
                dense[j * n + i] = vals[k];
            }
        }
        let ev = eigenvalues(n, |i, j| dense[i * n + j]);
        let top = ev[n - 1];
        println!(
            "{kind:?} mesh, {n} DOF: |λ₁..₆|/λmax ≤ {:.1e}, λ₇/λmax = {:.2e}",
            ev[..6].iter().fold(0.0f64, |m, v| m.max(v.abs())) / top,
            ev[6] / top
        );
        for (m, &l) in ev.iter().enumerate() {
            if m < 6 {
                assert!(l.abs() < 1e-11 * top, "{kind:?} λ{m} = {l:e}");
            } else {
                assert!(l > 1e-7 * top, "{kind:?} λ{m} = {l:e}");
            }
        }
    }
}
