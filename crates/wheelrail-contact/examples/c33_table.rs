//! Kalker's spin coefficient C33 by the exact half-space theory, small-spin
//! limit (full stick), on Table E.3's grid of axis ratios and Poisson's
//! ratios, with first-order Richardson extrapolation over the grids.
//!
//! ```text
//! cargo run --release -p wheelrail-contact --example c33_table            # table, grids 64, 128, 256
//! cargo run --release -p wheelrail-contact --example c33_table -- 32,64   # other grids (nx = ny)
//! cargo run --release -p wheelrail-contact --example c33_table -- validate 64,128,256
//! ```
//!
//! With `nx = ny = n` the potential contact area is the ellipse's bounding
//! box × 1.1, so each semi-axis gets n/2.2 elements whatever a/b is. The
//! element size h ∝ 1/n; for first-order convergence C(h) = C∞ + k h, the
//! extrapolation from grids n and 2n is
//!
//! ```text
//! C∞ ≈ 2 C(n) − C(n/2)        (Richardson, first order)
//! ```
//!
//! and the error estimate is the difference of the extrapolations from the
//! two finest pairs of grids (or, with two grids only, |C(finest) − C∞|).
//! `validate` computes C11, C22, C23 the same way (small ξ, η, φ, full
//! stick) for some entries of Kalker's Table E.3 and prints the deviation
//! from the table (data/reference/kalker-coefficients.md). Output is
//! Markdown and a Rust array (the one stored in `kalker::c33`).

use std::time::Instant;
use wheelrail_contact::creep::{ContactPatch, Creepage, EllipticPatch};
use wheelrail_contact::exact::model::Exact;
use wheelrail_contact::literature::{KALKER_A_GT_B, KALKER_A_LE_B, KALKER_G, KALKER_NU};

/// Semi-axes (a, b) of table entry `half` (0: g = a/b, 1: g = b/a) row g.
fn semi_axes(half: usize, g: f64) -> (f64, f64) {
    if half == 0 {
        (g, 1.0)
    } else {
        (1.0, g)
    }
}

/// Richardson first-order extrapolations 2 C(2n) − C(n) of consecutive grids.
fn extrapolations(c: &[f64]) -> Vec<f64> {
    c.windows(2).map(|w| 2.0 * w[1] - w[0]).collect()
}

/// (C∞, error estimate) from the values on the doubling grids.
fn limit(c: &[f64]) -> (f64, f64) {
    let e = extrapolations(c);
    match e.len() {
        0 => (c[0], f64::NAN),
        1 => (e[0], (c[1] - e[0]).abs()),
        k => (e[k - 1], (e[k - 1] - e[k - 2]).abs()),
    }
}

/// Scale of the solved patch: c = √(ab) = 5 mm, G = 80 GPa, N = 10 kN
/// (the coefficients depend on a/b and ν only).
const C: f64 = 5e-3;
const G: f64 = 80e9;
const LOAD: f64 = 1e4;
/// Friction coefficient: large, so that no element slips at creepage 1e-9
/// (in full stick the traction is linear in the creepage and does not
/// depend on μ; with μ = 1 a few elements at the edge of the 256 × 256
/// contact area slip, where the pressure is nearly zero).
const MU: f64 = 1e3;
/// Creepage magnitude ξ, η and φ·c.
const S: f64 = 1e-9;

/// Element counts for level n: nx = m n, ny = n with m = max(1, ⌈(a/b)/2⌉),
/// so that elements of a long ellipse (a > b) are at most 2 times longer
/// than wide (module docs).
fn counts(a: f64, b: f64, n: usize) -> (usize, usize) {
    let m = ((a / b) / 2.0).ceil().max(1.0) as usize;
    (m * n, n)
}

/// The doubling grids of an ellipse (module docs): base counts 64, 128, 256,
/// or 32, 64, 128 when nx is multiplied (a > 2b); `grids` overrides.
fn levels(a: f64, b: f64, grids: &Option<Vec<usize>>) -> Vec<(usize, usize)> {
    let base = match grids {
        Some(g) => g.clone(),
        None if a > 2.0 * b => vec![32, 64, 128],
        None => vec![64, 128, 256],
    };
    base.into_iter().map(|n| counts(a, b, n)).collect()
}

/// Steady rolling in full stick (checked) on an nx × ny grid; returns
/// (Fx, Fy, Mz) and c.
fn stick(a: f64, b: f64, nu: f64, nx: usize, ny: usize, cr: [f64; 3]) -> ([f64; 3], f64) {
    let c0 = (a * b).sqrt();
    let (a, b) = (a / c0 * C, b / c0 * C);
    let c = (a * b).sqrt();
    let model = Exact::new(nx, ny).expect("grid");
    let patch = ContactPatch::Ellipse(EllipticPatch::new(a, b, LOAD, G, nu).expect("patch"));
    let sol = model
        .solve_patch(&patch, MU, Creepage::new(cr[0], cr[1], cr[2] / c))
        .expect("exact solve");
    assert_eq!(sol.tangential.n_slip(), 0, "an element slipped");
    let t = sol.tangential;
    ([t.fx, t.fy, t.mz], c)
}

/// C33 = −Mz / (c⁴ G φ) in full stick.
fn c33(a: f64, b: f64, nu: f64, nx: usize, ny: usize) -> f64 {
    let (f, c) = stick(a, b, nu, nx, ny, [0.0, 0.0, S]);
    -f[2] / (c.powi(3) * G * S)
}

/// C11, C22, C23 (from Fy per φ) and C23' (from Mz per η) in full stick.
fn c11_c22_c23(a: f64, b: f64, nu: f64, nx: usize, ny: usize) -> [f64; 4] {
    let (fx, c) = stick(a, b, nu, nx, ny, [S, 0.0, 0.0]);
    let (fy, _) = stick(a, b, nu, nx, ny, [0.0, S, 0.0]);
    let (fp, _) = stick(a, b, nu, nx, ny, [0.0, 0.0, S]);
    let c2g = c * c * G;
    [
        -fx[0] / (c2g * S),
        -fy[1] / (c2g * S),
        -fp[1] / (c2g * S),
        fy[2] / (c2g * c * S),
    ]
}

fn grids_from(arg: Option<&String>) -> Option<Vec<usize>> {
    arg.map(|s| {
        s.split(',')
            .map(|v| v.trim().parse().expect("grid sizes: n1,n2,..."))
            .collect()
    })
}

fn validate(grids: &Option<Vec<usize>>) {
    // (half, row index, ν index): a handful of Table E.3 entries
    let entries = [
        (0, 9, 1),
        (0, 4, 0),
        (0, 1, 2),
        (0, 0, 1),
        (1, 4, 1),
        (1, 1, 0),
        (1, 7, 2),
        (1, 0, 1),
    ];
    println!("| entry | coef | grids | values | C∞ | err est | Table E.3 | dev |");
    println!("|---|---|---|---|---|---|---|---|");
    let mut max_dev: f64 = 0.0;
    for (half, row, inu) in entries {
        let g = KALKER_G[row];
        let (a, b) = semi_axes(half, g);
        let nu = KALKER_NU[inu];
        let lv = levels(a, b, grids);
        let vals: Vec<[f64; 4]> = lv.iter().map(|&(nx, ny)| c11_c22_c23(a, b, nu, nx, ny)).collect();
        let table = if half == 0 {
            KALKER_A_LE_B[row]
        } else {
            KALKER_A_GT_B[row]
        };
        for (k, name) in ["C11", "C22", "C23 (Fy/φ)", "C23 (Mz/η)"].iter().enumerate() {
            let c: Vec<f64> = vals.iter().map(|v| v[k]).collect();
            let (lim, err) = limit(&c);
            let t = table[k.min(2)][inu];
            let dev = (lim - t) / t;
            max_dev = max_dev.max(dev.abs());
            let label = format!("{}={g}, ν={nu}", if half == 0 { "a/b" } else { "b/a" });
            println!(
                "| {label} | {name} | {} | {} | {lim:.4} | {err:.4} | {t} | {:+.2} % |",
                lv.iter()
                    .map(|(nx, ny)| format!("{nx}×{ny}"))
                    .collect::<Vec<_>>()
                    .join(", "),
                c.iter().map(|v| format!("{v:.4}")).collect::<Vec<_>>().join(" | "),
                100.0 * dev
            );
        }
    }
    println!("\nmax |deviation| from Table E.3: {:.2} %", 100.0 * max_dev);
}

fn table(grids: &Option<Vec<usize>>) {
    let threads = std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1);
    // jobs: (half, row, ν index); the seam g = 1 once (half 0)
    let mut jobs = Vec::new();
    for half in 0..2 {
        for row in 0..10 {
            if half == 1 && row == 9 {
                continue;
            }
            for inu in 0..3 {
                jobs.push((half, row, inu));
            }
        }
    }
    let next = std::sync::atomic::AtomicUsize::new(0);
    let results = std::sync::Mutex::new(Vec::new());
    std::thread::scope(|scope| {
        for _ in 0..threads {
            scope.spawn(|| loop {
                let j = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                let Some(&(half, row, inu)) = jobs.get(j) else { break };
                let (a, b) = semi_axes(half, KALKER_G[row]);
                let c: Vec<f64> = levels(a, b, grids)
                    .iter()
                    .map(|&(nx, ny)| c33(a, b, KALKER_NU[inu], nx, ny))
                    .collect();
                eprintln!("done {half} {row} {inu}: {c:?}");
                results.lock().unwrap().push(((half, row, inu), c));
            });
        }
    });
    let mut results = results.into_inner().unwrap();
    results.sort_by_key(|r| r.0);
    let get = |half: usize, row: usize, inu: usize| {
        let (h, r) = if half == 1 && row == 9 { (0, 9) } else { (half, row) };
        results
            .iter()
            .find(|x| x.0 == (h, r, inu))
            .map(|x| x.1.clone())
            .unwrap()
    };
    let mut max_err: f64 = 0.0;
    let mut max_rel: f64 = 0.0;
    for half in 0..2 {
        let (case, gname) = if half == 0 {
            ("a ≤ b", "a/b")
        } else {
            ("a > b", "b/a")
        };
        println!("\n**Case {case} (g = {gname}):**\n");
        println!("| g | C33 ν=0 | C33 .25 | C33 .5 | err ν=0 | err .25 | err .5 |");
        println!("|---|---|---|---|---|---|---|");
        for (row, g) in KALKER_G.iter().enumerate() {
            let v: Vec<(f64, f64)> = (0..3).map(|inu| limit(&get(half, row, inu))).collect();
            for &(l, e) in &v {
                max_err = max_err.max(e);
                max_rel = max_rel.max(e / l);
            }
            println!(
                "| {g:.1} | {} | {} | {} | {} | {} | {} |",
                sig3(v[0].0),
                sig3(v[1].0),
                sig3(v[2].0),
                up2(v[0].1),
                up2(v[1].1),
                up2(v[2].1)
            );
        }
    }
    println!("\nmax error estimate {max_err:.4} (relative {:.2} %)", 100.0 * max_rel);
    for half in 0..2 {
        let gname = if half == 0 { "a/b" } else { "b/a" };
        println!("\n**Raw values, g = {gname}** (C(h) on the three grids nx×ny, coarse to fine):\n");
        println!("| g | grids | ν=0 | ν=.25 | ν=.5 |");
        println!("|---|---|---|---|---|");
        for (row, &g) in KALKER_G.iter().enumerate() {
            let (a, b) = semi_axes(half, g);
            let lv = levels(a, b, grids);
            let raw: Vec<String> = (0..3)
                .map(|inu| {
                    get(half, row, inu)
                        .iter()
                        .map(|v| format!("{v:.4}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                })
                .collect();
            println!(
                "| {g:.1} | {} | {} |",
                lv.iter()
                    .map(|(nx, ny)| format!("{nx}×{ny}"))
                    .collect::<Vec<_>>()
                    .join(", "),
                raw.join(" | ")
            );
        }
    }
}

/// x to 3 significant digits, as Table E.3 prints them (trailing zeros kept).
fn sig3(x: f64) -> String {
    let digits = (2 - x.abs().log10().floor() as i32).max(0) as usize;
    format!("{x:.digits$}")
}

/// x rounded up to 2 significant digits (error estimates).
fn up2(x: f64) -> String {
    if x <= 0.0 {
        return "0".to_string();
    }
    let k = x.log10().floor() as i32 - 1;
    let scale = 10f64.powi(k);
    let digits = (-k).max(0) as usize;
    format!("{:.digits$}", (x / scale).ceil() * scale)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let start = Instant::now();
    if args.first().map(String::as_str) == Some("validate") {
        validate(&grids_from(args.get(1)));
    } else {
        table(&grids_from(args.first()));
    }
    eprintln!("total time {:.1} s", start.elapsed().as_secs_f64());
}
