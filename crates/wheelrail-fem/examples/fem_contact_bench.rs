//! Benchmark of the whole FE contact chain on the thesis' Example #1
//! (crossed cylinders R1 = 16.5 in, R2' = 10 in, P = 3500 lbf, steel):
//! mesh, assembly, ordering, factorisation, condensation, the contact solve
//! and the recovery, with the DOF, the peak memory and the error of p_max
//! against exact Hertz (mpmath, `wheelrail_contact::literature`).
//!
//! ```text
//! cargo run --release -p wheelrail-fem --example fem_contact_bench -- N [HALF_LENGTH_IN_A] [direct]
//! ```
//!
//! N × N cells over the Hertz box enlarged by 15 %, the default meshes
//! (20-node elements, half-length 3.5 a, half-width 4 b, depth 5 max(a, b),
//! growth 2), condensed by translation unless `direct`. One process per
//! case, so that VmHWM is that case's peak. Timings in docs/fem.md.

mod common;
use common::{example1, vm_hwm_mib};
use std::time::Instant;
use wheelrail_contact::exact::{solve_normal, NormalOptions, NormalTarget};
use wheelrail_contact::literature::MOAS_EX1_MPMATH_P0;
use wheelrail_fem::mesh::{MeshOptions, Size};
use wheelrail_fem::model::Condensation;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let n: usize = args.first().and_then(|s| s.parse().ok()).unwrap_or(12);
    let half_length: f64 = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(3.5);
    let condensation = if args.iter().any(|a| a == "direct") {
        Condensation::Direct
    } else {
        Condensation::Translated
    };
    let options = MeshOptions {
        half_length: Size::TimesSemiAxis(half_length),
        ..MeshOptions::default()
    };
    let start = Instant::now();
    let (fe, gap) = example1(n, &options, condensation);
    let load = 3500.0 * wheelrail_core::units::LBF;
    let t = Instant::now();
    let options = NormalOptions {
        allow_edge_contact: true,
        ..NormalOptions::default()
    };
    let normal =
        solve_normal(&fe.compliance, &gap, NormalTarget::Load(load), &options).expect("the normal problem solves");
    let contact = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let tractions: Vec<[f64; 3]> = normal.pressure.iter().map(|&p| [p, 0.0, 0.0]).collect();
    let (wheel, _) = fe.recover(&tractions).expect("the fields are recovered");
    let recovery = t.elapsed().as_secs_f64();
    let whole = start.elapsed().as_secs_f64();
    let tm = &fe.timings;
    println!(
        "grid {n}×{n}, {:?}: {} DOF, {} elements | mesh {:.2} s, assembly {:.2} s, ordering {:.2} s, factorisation {:.2} s, condensation {:.2} s, contact {:.3} s, recovery {:.2} s, whole {:.1} s | VmHWM {:.0} MiB | p_max/p0 − 1 = {:+.3e}, Σ R(WTOP)/P + 1 = {:+.1e}",
        condensation,
        fe.n_dof(),
        fe.n_elements(),
        tm.mesh,
        tm.assembly,
        tm.ordering,
        tm.factorisation,
        tm.condensation,
        contact,
        recovery,
        whole,
        vm_hwm_mib(),
        normal.p_max / MOAS_EX1_MPMATH_P0 - 1.0,
        wheel.reaction_load_set[2] / normal.load + 1.0,
    );
}
