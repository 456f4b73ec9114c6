//! The `fem` creep model (`wheelrail_fem::creep::FeCreep`) against the
//! exact half-space theory on the same grid, over ellipse ratios a/b and
//! normalised creepages, on the FE table's reference patch
//! (`creep::table_patch`: c = 6 mm, G = 80 GPa, the wheel's radius 0.46 m;
//! μ = 0.3, ν = 0.28):
//!
//! ```text
//! cargo run --release -p wheelrail-fem --example fem_creep_ratios -- CELLS RATIO...
//! ```
use std::time::Instant;
use wheelrail_contact::creep::{CreepInput, CreepModel, Creepage, EllipticPatch};
use wheelrail_contact::exact::model::Exact;
use wheelrail_fem::creep::{table_patch, FeCreep};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let cells: usize = args.first().and_then(|s| s.parse().ok()).unwrap_or(12);
    let ratios: Vec<f64> = args.iter().skip(1).filter_map(|s| s.parse().ok()).collect();
    let (mu, nu) = (0.3, 0.28);
    let fe = FeCreep::new(cells);
    let mut exact = Exact::new(cells, cells).unwrap();
    exact.margin = 0.15;
    for ratio in ratios {
        let patch: EllipticPatch = table_patch(nu, ratio).unwrap();
        let (n, g, c) = (patch.normal_load, patch.shear_modulus, (patch.a * patch.b).sqrt());
        let k = mu * n / (g * c * c);
        let t = Instant::now();
        let _ = fe.model(&patch).unwrap();
        let build = t.elapsed().as_secs_f64();
        println!("a/b = {ratio}: N = {n:.0} N, FE model {build:.1} s");
        for (ux, uy, uf) in [
            (0.2, 0.0, 0.0),
            (0.0, 0.2, 0.0),
            (0.0, 0.0, 0.2),
            (0.5, 0.3, 0.2),
            (1.0, 0.0, 0.0),
        ] {
            let cr = Creepage::new(k * ux, k * uy, k * uf / c);
            let input = CreepInput::ellipse(patch, mu, cr);
            let f = fe.forces(&input).unwrap();
            let e = exact.forces(&input).unwrap();
            let s = mu * n;
            println!(
                "  υ = ({ux}, {uy}, {uf}): FE ({:+.4}, {:+.4}, {:+.4})  exact ({:+.4}, {:+.4}, {:+.4})  Δ/μN ({:+.4}, {:+.4}), Δmz/(μN c) {:+.4}",
                f.fx / s, f.fy / s, f.mz.unwrap() / (s * c),
                e.fx / s, e.fy / s, e.mz.unwrap() / (s * c),
                (f.fx - e.fx) / s, (f.fy - e.fy) / s, (f.mz.unwrap() - e.mz.unwrap()) / (s * c)
            );
        }
    }
}
