//! The thesis' Example #3 (Moas 1987 §4.6: the crossed cylinders of
//! Example #1, P = 3500 lbf, μ = 0.65) rolled with longitudinal creepage
//! on the FE bodies: the steady creep force against the half-space exact
//! theory on the same grid and against Kalker's linear theory, the
//! transient history's end value, the penalty "stiffness in stick" of the
//! thesis' Table 1, and the time of each phase. A mesh study: the grid
//! (element size) and the block (half-length, half-width, depth in
//! multiples of the semi-axes) varied one at a time.
//!
//! ```text
//! cargo run --release -p wheelrail-fem --example fem_rolling_study -- N [BLOCK_SCALE] [transient] [penalty]
//! ```
//!
//! N × N cells over the Hertz box enlarged by 15 %; BLOCK_SCALE multiplies
//! the default block (3.5 a, 4 b, 5 max(a, b)). Results in docs/fem.md.

mod common;
use common::{example1, vm_hwm_mib};
use std::time::Instant;
use wheelrail_contact::creep::Creepage;
use wheelrail_contact::exact::tangential::{solve_rolling, TangentialOptions};
use wheelrail_contact::exact::transient::TransientOptions;
use wheelrail_contact::exact::{solve_normal, HalfSpace, Influence, NormalOptions, NormalTarget};
use wheelrail_contact::kalker::KalkerCoefficients;
use wheelrail_contact::literature::{MOAS_EX1_MPMATH_A, MOAS_EX1_MPMATH_B};
use wheelrail_core::units::{INCH, LBF};
use wheelrail_fem::mesh::{MeshOptions, Size};
use wheelrail_fem::model::Condensation;
use wheelrail_fem::rolling::{steady, transient, wheel_reactions, RollingContact, TransientStop};
use wheelrail_fem::Isotropic;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let n: usize = args.first().and_then(|s| s.parse().ok()).unwrap_or(12);
    let scale: f64 = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(1.0);
    let do_transient = args.iter().any(|a| a == "transient");
    let do_penalty = args.iter().any(|a| a == "penalty");
    let (a, b) = (MOAS_EX1_MPMATH_A, MOAS_EX1_MPMATH_B);
    let options = MeshOptions {
        half_length: Size::TimesSemiAxis(3.5 * scale),
        half_width: Size::TimesSemiAxis(4.0 * scale),
        depth: Size::TimesSemiAxis(5.0 * scale),
        ..MeshOptions::default()
    };
    let start = Instant::now();
    let (fe, gap) = example1(n, &options, Condensation::Translated);
    let build = start.elapsed().as_secs_f64();
    let grid = fe.grid;
    let steel = Isotropic::default();
    let load = 3500.0 * LBF;
    let mu = 0.65;
    let mu_n = mu * load;
    let opts = TransientOptions {
        normal: NormalOptions {
            allow_edge_contact: true,
            ..NormalOptions::default()
        },
        ..TransientOptions::default()
    };
    let contact = RollingContact {
        gap: &gap,
        load,
        friction: mu,
        penalty: None,
    };
    // the half-space on the same grid
    let g_mod = steel.youngs_modulus / (2.0 * (1.0 + steel.poisson_ratio));
    let hs = Influence::new(&grid, &HalfSpace::new(g_mod, steel.poisson_ratio).unwrap());
    let hn = solve_normal(&hs, &gap, NormalTarget::Load(load), &opts.normal).unwrap();
    let k = KalkerCoefficients::from_semi_axes(a, b, steel.poisson_ratio).unwrap();
    println!(
        "grid {n}×{n} (dx = {:.3} a), block ×{scale}: {} DOF, coupling {:.2e}, build {build:.2} s, VmHWM {:.0} MiB",
        grid.dx / a,
        fe.n_dof(),
        fe.coupling_ratio,
        vm_hwm_mib()
    );
    println!("  ξ        FE Fx/μN   half-space Fx/μN   FE/HS−1    linear G ab C11 ξ/μN   FE time [s]  outer");
    for xi in [0.0, 1e-5, -1e-5, 1e-4, 1e-3, -1e-3, 3e-3, 1e-2] {
        let c = Creepage::new(xi, 0.0, 0.0);
        let t = Instant::now();
        let fe_sol = steady(&fe, &contact, c, &opts).expect("FE steady rolling");
        let dt = t.elapsed().as_secs_f64();
        let hs_sol = solve_rolling(&hs, &hn.pressure, mu, c, &TangentialOptions::default()).unwrap();
        let lin = g_mod * a * b * k.c11 * xi;
        println!(
            "  {xi:<8.0e} {:+.5}   {:+.5}           {:+.3e}  {:.5}                {dt:.3}        {}",
            fe_sol.tangential.fx / mu_n,
            hs_sol.fx / mu_n,
            if xi == 0.0 {
                0.0
            } else {
                fe_sol.tangential.fx / hs_sol.fx - 1.0
            },
            lin / mu_n,
            fe_sol.iterations
        );
        if xi == 1e-3 {
            let r = wheel_reactions(&fe, &fe_sol).unwrap();
            println!(
                "    reactions + (Fx, Fy, N): {:+.2e} {:+.2e} {:+.2e} N",
                r[0] + fe_sol.tangential.fx,
                r[1] + fe_sol.tangential.fy,
                r[2] + fe_sol.normal.load
            );
        }
    }
    if do_transient {
        for xi in [1e-3, 1e-2] {
            let c = Creepage::new(xi, 0.0, 0.0);
            let t = Instant::now();
            let h = transient(&fe, &contact, c, 1, TransientStop::default(), &opts, &mut |_, _| {}).unwrap();
            let dt = t.elapsed().as_secs_f64();
            let s = steady(&fe, &contact, c, &opts).unwrap();
            let last = &h.states.last().unwrap().solution.tangential;
            println!(
                "  transient ξ = {xi:.0e}: {} increments, steady {}, end Fx/μN {:+.6} vs steady {:+.6} ({dt:.2} s); first five {:?}",
                h.states.len() - 1,
                h.steady,
                last.fx / mu_n,
                s.tangential.fx / mu_n,
                h.states.iter().skip(1).take(5).map(|s| (s.solution.tangential.fx / mu_n * 1e4).round() / 1e4).collect::<Vec<_>>()
            );
        }
    }
    if do_penalty {
        // the thesis' SIS in lbf/in³ (ABAQUS stiffness per unit area), converted to Pa/m
        let per = LBF / INCH.powi(3);
        for sis in [1e7, 1e8, 5e8, 1e9, 1e10] {
            let pc = RollingContact {
                penalty: Some(sis * per),
                ..contact
            };
            let s = steady(&fe, &pc, Creepage::new(1e-3, 0.0, 0.0), &opts).unwrap();
            println!(
                "  SIS {sis:.0e} lbf/in³ = {:.3e} Pa/m: Fx/μN = {:+.4}",
                sis * per,
                s.tangential.fx / mu_n
            );
        }
    }
}
