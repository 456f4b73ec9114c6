//! Curving with Kalker's exact theory on the Hertz ellipse and on the real
//! profile patches (`PatchSource::Profiles`), timed: a 30-point radius
//! sweep 3000 → 150 m (equal steps in 1/R) of the Manchester benchmark
//! pair (S1002/UIC60, gauge 1435 mm, r0 = 460 mm), axle load 137.8 kN,
//! μ = 0.3, V = 20 m/s, no cant; 32 × 32 elements per patch, tolerance
//! 1e-8, the model's warm start on. Prints the time per converged point,
//! the Newton iterations, the grids found, and the comparison table of
//! docs/curving.md §11 (x, yaw, per contact N, Fy, Mz, area).
//!
//! Run: `cargo bench -p wheelrail-curving --bench profile_patches`. Not a
//! criterion loop: one sweep takes tens of seconds; it is run once per
//! patch source, after one unmeasured warm-up point.
use std::time::Instant;
use wheelrail_contact::exact::model::Exact;
use wheelrail_contact::exact::NormalOptions;
use wheelrail_contact::problem::ProblemOptions;
use wheelrail_core::{Material, MaterialPair};
use wheelrail_curving::*;
use wheelrail_geometry::{contact_table, ContactSolver, GapOptions, SearchOptions, TableOptions, Track, Wheelset};
use wheelrail_profile::{builtin, Profile};

const N: usize = 32;

fn main() {
    let steel = MaterialPair::same(Material::steel());
    let wheel = Profile::from_points(builtin("S1002").unwrap(), 0.0).unwrap();
    let rail = Profile::from_points(builtin("UIC60").unwrap(), 0.0).unwrap();
    let solver = ContactSolver::new(
        &Wheelset::symmetric(wheel),
        &Track::symmetric(rail, 0.0),
        SearchOptions::default(),
    )
    .unwrap();
    let table = contact_table(
        &solver,
        &TableOptions {
            y_min: -9e-3,
            y_max: 9e-3,
            ..TableOptions::default()
        },
    )
    .unwrap();
    let geometry = CurvingGeometry::new(&solver, &table, &steel).unwrap();
    let points: Vec<Operating> = (0..30)
        .map(|k| {
            let (c0, c1) = (1.0 / 3000.0, 1.0 / 150.0);
            Operating {
                speed: 20.0,
                radius: 1.0 / (c0 + (c1 - c0) * k as f64 / 29.0),
                direction: CurveDirection::Right,
                superelevation: 0.0,
            }
        })
        .collect();
    let model = |warm| Exact {
        warm_start: warm,
        normal: NormalOptions {
            allow_edge_contact: warm,
            ..NormalOptions::default()
        },
        ..Exact::new(N, N).unwrap()
    };
    let (hertz_model, profile_model) = (model(false), model(true));
    let patches = ProfilePatches::new(
        solver.clone(),
        GapOptions::default(),
        ProblemOptions {
            nx: N,
            ny: N,
            ..ProblemOptions::default()
        },
        steel,
    );
    let base = CurvingProblem {
        geometry: &geometry,
        load: WheelsetLoad::new(137.8e3),
        friction: 0.3,
        model: &hertz_model,
        newton: NewtonOptions::default(),
        terms: Terms::default(),
        validity: Validity::default(),
        patches: PatchSource::Hertz,
    };
    let profiles = CurvingProblem {
        model: &profile_model,
        patches: PatchSource::Profiles(&patches),
        ..base
    };
    let mut results = Vec::new();
    for (name, problem) in [("hertz", &base), ("profiles", &profiles)] {
        let _ = solve(problem, &points[0], None);
        let t = Instant::now();
        let out = sweep(problem, &points, &mut |_| {});
        let dt = t.elapsed();
        let ok: Vec<&CurvingSolution> = out.iter().filter_map(|r| r.as_ref().ok()).collect();
        let its: usize = ok.iter().map(|s| s.iterations).sum();
        eprintln!(
            "{name}: {} of {} points converged in {dt:.2?}: {:.3} s per point, {its} Newton iterations ({:.1} per point){}",
            ok.len(),
            points.len(),
            dt.as_secs_f64() / ok.len().max(1) as f64,
            its as f64 / ok.len().max(1) as f64,
            if name == "profiles" {
                format!(", {} grids found", patches.refits())
            } else {
                String::new()
            }
        );
        for (k, r) in out.iter().enumerate() {
            if let Err(e) = r {
                eprintln!("  point {k} (R = {:.1} m): {e}", points[k].radius);
            }
        }
        results.push(out);
    }
    println!("| R [m] | regime (hertz / profiles) | x [mm] | yaw [mrad] | left N [kN] | left Fy [kN] | left Mz [N·m] | right Fy [kN] | right Mz [N·m] | left area [mm²] |");
    println!("|---|---|---|---|---|---|---|---|---|---|");
    for (k, op) in points.iter().enumerate() {
        let (Ok(h), Ok(p)) = (&results[0][k], &results[1][k]) else {
            continue;
        };
        let left = |s: &CurvingSolution| {
            s.contacts
                .iter()
                .filter(|c| c.wheel == Wheel::Left)
                .fold((0.0, 0.0, 0.0, 0.0), |a, c| {
                    (a.0 + c.n, a.1 + c.fy, a.2 + c.mz_used, a.3 + c.area)
                })
        };
        let right = |s: &CurvingSolution| {
            s.contacts
                .iter()
                .filter(|c| c.wheel == Wheel::Right)
                .fold((0.0, 0.0), |a, c| (a.0 + c.fy, a.1 + c.mz_used))
        };
        let (lh, lp, rh, rp) = (left(h), left(p), right(h), right(p));
        println!(
            "| {:.0} | {} / {} | {:.3} / {:.3} | {:.3} / {:.3} | {:.2} / {:.2} | {:.3} / {:.3} | {:.1} / {:.1} | {:.3} / {:.3} | {:.1} / {:.1} | {:.1} / {:.1} |",
            op.radius,
            h.regime.name(),
            p.regime.name(),
            h.x * 1e3,
            p.x * 1e3,
            h.yaw * 1e3,
            p.yaw * 1e3,
            lh.0 * 1e-3,
            lp.0 * 1e-3,
            lh.1 * 1e-3,
            lp.1 * 1e-3,
            lh.2,
            lp.2,
            rh.0 * 1e-3,
            rp.0 * 1e-3,
            rh.1,
            rp.1,
            lh.3 * 1e6,
            lp.3 * 1e6
        );
    }
}
