//! Line scans of the exact theory and the shipped table along one of the
//! table's coordinates (ln a/b, s, θ, ψ), the others fixed: to see whether
//! the tabulated surface is smooth, kinked or noisy between the nodes.
//!
//! `cargo run --release -p wheelrail-contact --example table_scan -- AXIS
//! NU RATIO S THETA PSI FROM TO STEPS` prints one line per point: the
//! coordinate, the exact (fx, fy, mz/m_fs) and the table's. A tenth
//! argument `warm` turns the exact model's warm start on. The exact model
//! runs on 32 × 32 elements (the shipped table's grid) unless
//! `WHEELRAIL_SCAN_GRID=N` asks for N × N: to tell a feature of the theory
//! from one of its discretisation.

use wheelrail_contact::creep::table::build::{ModelSource, PointSource, Query};
use wheelrail_contact::creep::table::param::{spin_scale, Polar};
use wheelrail_contact::creep::table::shipped;
use wheelrail_contact::creep::{ExactSpec, ModelSpec};
use wheelrail_contact::exact::model::ExactGrid;

fn main() {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let axis = a[0].as_str();
    let v: Vec<f64> = a[1..8].iter().map(|x| x.parse().expect("a number")).collect();
    let steps: usize = a[8].parse().expect("steps");
    let (nu, ratio, s, theta, psi, from, to) = (v[0], v[1], v[2], v[3], v[4], v[5], v[6]);
    let table = shipped();
    let i_nu = table.poisson_index(nu).expect("a tabulated nu");
    let n: usize = std::env::var("WHEELRAIL_SCAN_GRID")
        .map(|g| g.parse().expect("WHEELRAIL_SCAN_GRID: an element count"))
        .unwrap_or(32);
    let src = ModelSource {
        spec: ModelSpec::Exact(ExactSpec {
            grid: ExactGrid { nx: n, ny: n },
            warm_start: a.get(9).map(|w| w == "warm").unwrap_or(false),
            ..ExactSpec::default()
        }),
    };
    let mut pts = Vec::new();
    let mut qs = Vec::new();
    for k in 0..=steps {
        let x = from + (to - from) * k as f64 / steps as f64;
        let (mut g, mut sv, mut t, mut p) = (ratio, s, theta, psi);
        match axis {
            "ratio" => g = x.exp(),
            "s" => sv = x,
            "theta" => t = x,
            "psi" => p = x,
            _ => panic!("axis: ratio, s, theta or psi"),
        }
        let l = table.scale_at(i_nu, g.ln());
        let u = Polar::creepage(sv, t, p, l);
        pts.push((x, g, u));
        qs.push(Query { nu, ratio: g, u });
    }
    let exact = src.evaluate(&qs, &|_, _| {}).expect("the exact model");
    for ((x, g, u), e) in pts.iter().zip(exact) {
        let t = table.normalised_limited(nu, g.ln(), *u).expect("in range");
        let m = spin_scale(*g);
        println!(
            "{x:.6} {:.7} {:.7} {:.7} {:.7} {:.7} {:.7}",
            e[0],
            e[1],
            e[2] / m,
            t[0],
            t[1],
            t[2] / m
        );
    }
}
