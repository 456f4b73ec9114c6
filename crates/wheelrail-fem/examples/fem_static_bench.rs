//! Static-solve benchmark on structured Hex20 blocks: prints the phases'
//! times, the factor's size and the peak memory (VmHWM) of this process.
//!
//! ```text
//! cargo run --release -p wheelrail-fem --example fem_static_bench -- N|NX,NY,NZ [amd|nd]
//! ```
//!
//! A block of NX × NY × NZ cubic Hex20 elements (N: a cube; N = 15: 46,848
//! DOF, 22: 141,243, 30: 348,843), fixed on its z = 0 face, a uniform pressure
//! of 1 MPa on the top face, steel. One
//! process per case, so that VmHWM is that case's peak. Issue #11's goals on
//! 2 cores: 50,000 DOF in under 10 s whole, 360,000 DOF in under 100 s and 8 GB.
//!
//! Measured (a shared 2-core machine, nested dissection, one run each;
//! "whole" = mesh, pattern, assembly, ordering, factor, one solve, nodal
//! stresses; the AMD comparison is in the `solve` module's doc):
//!
//! ```text
//! block          DOF      pattern  assembly  order+symb.  numeric  solve    whole    VmHWM
//! 40 × 10 × 10    56,463   0.18 s   0.40 s    0.45 s       1.61 s  0.05 s    2.7 s    639 MiB
//! cube 15³        46,848   0.29 s   0.47 s    0.43 s       3.26 s  0.06 s    4.6 s    589 MiB
//! cube 22³       141,243   0.67 s   2.01 s    1.43 s      32.2 s   0.23 s   36.7 s   2521 MiB
//! 106 × 16 × 16  359,295   1.26 s   3.69 s    3.74 s      69.0 s   0.59 s   78.6 s   6079 MiB
//! cube 30³       348,843   1.29 s   3.76 s    4.49 s     161.1 s   0.79 s  171.7 s   7954 MiB
//! ```
//!
//! The cube is the worst case of fill for its size (its separators are
//! the largest); the rail-like block, long in the rolling direction, is
//! the shape of the bodies to come and meets the issue's goals.

mod common;
use common::vm_hwm_mib;
use std::time::Instant;
use wheelrail_fem::load::{add_pressure, faces_on_node_set};
use wheelrail_fem::mesh::structured::Block;
use wheelrail_fem::mesh::ElementKind;
use wheelrail_fem::stress::{nodal_stresses, von_mises};
use wheelrail_fem::{Constraints, Isotropic, Ordering, SolverOptions, StaticSolver};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    // N (a cube) or NX,NY,NZ (a block of unit-size elements, e.g. rail-like 96,16,16)
    let dims: Vec<usize> = args
        .get(1)
        .map_or("15", String::as_str)
        .split(',')
        .map(|v| v.parse().expect("element counts"))
        .collect();
    let n = if dims.len() == 3 {
        [dims[0], dims[1], dims[2]]
    } else {
        [dims[0]; 3]
    };
    let ordering = match args.get(2).map(String::as_str) {
        Some("amd") => Ordering::Amd,
        Some("nd") => Ordering::NestedDissection,
        _ => Ordering::default(),
    };
    let t_all = Instant::now();
    let t = Instant::now();
    let h = 1.0 / n[2] as f64;
    let axis = |m: usize| (0..=m).map(|i| i as f64 * h).collect::<Vec<f64>>();
    let b = Block::new(ElementKind::Hex20, &axis(n[0]), &axis(n[1]), &axis(n[2]));
    let mesh = &b.mesh;
    let mut c = Constraints::new();
    for d in 0..3 {
        c.fix_node_set(mesh, "ZMIN", d, 0.0).unwrap();
    }
    let mut f = vec![0.0; mesh.n_dof()];
    add_pressure(mesh, &faces_on_node_set(mesh, "ZMAX").unwrap(), |_| 1e6, &mut f);
    let mesh_s = t.elapsed().as_secs_f64();
    let mat = Isotropic::default();
    let solver = StaticSolver::new(mesh, &c, &mat, SolverOptions { ordering }).expect("factor");
    let t = Instant::now();
    let u = solver.solve(&f).expect("solve");
    let solve_s = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let s = nodal_stresses(mesh, &mat, &u).expect("stresses");
    let stress_s = t.elapsed().as_secs_f64();
    let total_s = t_all.elapsed().as_secs_f64();
    let st = solver.stats();
    let r = solver.reactions(&u, &f);
    let rz: f64 = mesh.node_sets["ZMIN"].iter().map(|&i| r[3 * i + 2]).sum();
    let vm_max = s.iter().map(von_mises).fold(0.0, f64::max);
    println!(
        "block {}×{}×{} elements {} DOF {} free {} ordering {ordering:?} threads {}",
        n[0],
        n[1],
        n[2],
        mesh.n_elements(),
        st.n_dof,
        st.n_free,
        rayon::current_num_threads()
    );
    println!(
        "  nnz(K upper) {}  nnz(L stored) {}  ({:.1} MiB)",
        st.nnz_reduced,
        st.nnz_factor,
        st.nnz_factor as f64 * 8.0 / 1048576.0
    );
    println!(
        "  mesh+load {mesh_s:.2} s | pattern {:.2} s | assembly {:.2} s | ordering+symbolic {:.2} s | numeric {:.2} s | solve {solve_s:.3} s | stresses {stress_s:.2} s | total {total_s:.2} s",
        st.pattern_seconds, st.assembly_seconds, st.symbolic_seconds, st.numeric_seconds
    );
    println!(
        "  peak memory VmHWM {:.0} MiB | check: Σ R_z(base) / applied = {:.12} | max von Mises {:.3e} Pa",
        vm_hwm_mib(),
        -rz / f.iter().skip(2).step_by(3).sum::<f64>(),
        vm_max
    );
}
