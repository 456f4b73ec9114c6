//! Probe: Example #1 by the FE contact model against the half-space.
// Index loops mirror the sums of the formulas (Σₖ), as in the crate.
#![allow(clippy::needless_range_loop)]
use std::time::Instant;
use wheelrail_contact::exact::{solve_normal, Compliance, Grid, HalfSpace, Influence, NormalOptions, NormalTarget};
use wheelrail_fem::mesh::{CrossedBodies, MeshOptions, SemiAxes, Size};
use wheelrail_fem::model::{Condensation, FeContact};
use wheelrail_fem::{Isotropic, SolverOptions};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let f = |i: usize, d: f64| args.get(i).map(|s| s.parse().unwrap()).unwrap_or(d);
    let n = f(0, 8.0) as usize;
    let options = MeshOptions {
        half_length: Size::TimesSemiAxis(f(1, 3.5)),
        half_width: Size::TimesSemiAxis(f(2, 4.0)),
        depth: Size::TimesSemiAxis(f(3, 5.0)),
        faces_per_cell: f(4, 1.0) as usize,
        ..MeshOptions::default()
    };
    let cond = if args.get(5).map(|s| s == "direct").unwrap_or(false) {
        Condensation::Direct
    } else {
        Condensation::Translated
    };
    let (a, b) = (3.796e-3, 2.720e-3);
    let grid = Grid::new(n, n, -1.15 * a, 1.15 * a, -1.15 * b, 1.15 * b).unwrap();
    let t = Instant::now();
    let bodies = CrossedBodies::moas_example1();
    let mesher = |g: &Grid| bodies.mesh(g, SemiAxes { a, b }, &options);
    let mat = Isotropic::default();
    let fe = FeContact::build(
        &grid,
        &mesher,
        (mat, mat),
        SolverOptions::default(),
        cond,
        &mut |_, _, _| {},
    )
    .unwrap();
    println!(
        "{:?} dof {} build {:.2}s {:?} asym {:.2e} coupling {:.2e}",
        cond,
        fe.n_dof(),
        t.elapsed().as_secs_f64(),
        fe.timings,
        fe.asymmetry,
        fe.coupling_ratio
    );
    let g = mat.youngs_modulus / (2.0 * (1.0 + mat.poisson_ratio));
    let inf = Influence::new(&grid, &HalfSpace::new(g, mat.poisson_ratio).unwrap());
    let k = grid.index(n / 2, n / 2);
    println!(
        "centre diag FE {:.4e} {:.4e} | HS {:.4e} {:.4e}",
        fe.compliance.block(k, k)[0][0],
        fe.compliance.block(k, k)[1][1],
        inf.block(k, k)[0][0],
        inf.block(k, k)[1][1]
    );
    let r1 = 16.5 * 0.0254;
    let r2 = 10.0 * 0.0254;
    let gap: Vec<f64> = (0..grid.len())
        .map(|k| {
            let (x, y) = (grid.x(k % n), grid.y(k / n));
            x * x / (2.0 * r1) + y * y / (2.0 * r2)
        })
        .collect();
    let load = 3500.0 * 4.4482216152605;
    let opts = NormalOptions {
        allow_edge_contact: true,
        ..NormalOptions::default()
    };
    let t = Instant::now();
    let s = solve_normal(&fe.compliance, &gap, NormalTarget::Load(load), &opts).unwrap();
    let ts = t.elapsed().as_secs_f64();
    let hsn = solve_normal(&inf, &gap, NormalTarget::Load(load), &opts).unwrap();
    let mom = |p: &[f64]| {
        let (mut s, mut sx, mut sy) = (0.0, 0.0, 0.0);
        for k in 0..grid.len() {
            let (x, y) = (grid.x(k % n), grid.y(k / n));
            s += p[k];
            sx += p[k] * x * x;
            sy += p[k] * y * y;
        }
        ((5.0 * sx / s).sqrt(), (5.0 * sy / s).sqrt())
    };
    let (fa, fb) = mom(&s.pressure);
    let (ha, hb) = mom(&hsn.pressure);
    println!(
        "FE ({ts:.3}s): p_max {:.4e} area {:.4e} a {:.4e} b {:.4e} approach {:.4e}",
        s.p_max, s.area, fa, fb, s.approach
    );
    println!(
        "HS: p_max {:.4e} area {:.4e} a {:.4e} b {:.4e} approach {:.4e}",
        hsn.p_max, hsn.area, ha, hb, hsn.approach
    );
    let tr: Vec<[f64; 3]> = s.pressure.iter().map(|&p| [p, 0.0, 0.0]).collect();
    let (w, r) = fe.recover(&tr).unwrap();
    println!(
        "applied w {:?} reaction WTOP {:?} total {:?}; rail RBOT {:?}",
        w.applied, w.reaction_load_set, w.reaction_total, r.reaction_load_set
    );
}
