//! # profile_patches_equal_hertz_on_a_hertzian_pair
//!
//! Source: second method on a limit case. A cone wheel (conicity 0.05,
//! no lateral curvature) on circular rails of 0.3 m crown radius is an
//! exactly Hertzian pair at every shift: the undeformed gap of the
//! profiles, `h(x, s) = s²/(2 · 0.3 m) + k x²/2` with `k = cos δ / r`, is
//! the Hertz quadratic of the contact point's curvatures (Moas 1987
//! eq 2.1), up to terms of order s⁴/R³ and the variation of r over the
//! patch (a few parts in 10⁴). So curving with `contact_patch =
//! "profiles"` (the exact theory on each contact's real gap surface) must
//! equal curving with `"hertz"` (the exact theory on the Hertz ellipse) to
//! the exact solver's discretisation error: the two grids differ (the
//! ellipse's box × 1.1 against the extent rule's contact box × 1.15), and
//! on 32 × 32 elements the linear creep coefficients carry +3…4 % (module
//! docs of `exact::model`), so forces are compared to 4 % of the largest
//! creep force of the point and the kinematics to 4 % of their value; the
//! normal forces (an equilibrium, nearly independent of the creep model)
//! to 0.5 %; the contact area of the profile patch (elements in contact)
//! to π a b within 6 % (the area converges at first order in the element
//! size, 2 rows of elements around a 30-element patch).
//! Parameters: W = 100 kN, μ = 0.3, V = 20 m/s, no cant, R = 5000 and
//! 3000 m (single point; x = 1.4 and 2.3 mm on the ±4 mm table).
use crate::common;

use wheelrail_contact::exact::model::Exact;
use wheelrail_contact::exact::NormalOptions;
use wheelrail_contact::problem::ProblemOptions;
use wheelrail_curving::*;
use wheelrail_geometry::GapOptions;

fn rel(a: f64, b: f64, scale: f64) -> f64 {
    (a - b).abs() / scale
}

#[test]
fn profile_patches_equal_hertz_on_a_hertzian_pair() {
    let (_, geometry) = common::cone();
    let n = 32;
    let hertz_model = Exact::new(n, n).unwrap();
    let profile_model = Exact {
        warm_start: true,
        normal: NormalOptions {
            allow_edge_contact: true,
            ..NormalOptions::default()
        },
        ..Exact::new(n, n).unwrap()
    };
    let patches = ProfilePatches::new(
        common::cone_solver(),
        GapOptions::default(),
        ProblemOptions {
            nx: n,
            ny: n,
            ..ProblemOptions::default()
        },
        common::steel(),
    );
    let hertz = common::problem(geometry, &hertz_model);
    let profiles = CurvingProblem {
        patches: PatchSource::Profiles(&patches),
        ..common::problem(geometry, &profile_model)
    };
    for radius in [5000.0, 3000.0] {
        let op = common::op(radius);
        let h = solve(&hertz, &op, None).unwrap();
        let p = solve(&profiles, &op, None).unwrap();
        assert_eq!(h.regime.name(), "single_point");
        assert_eq!(p.regime.name(), "single_point");
        let f_max = h.contacts.iter().map(|c| c.fx.hypot(c.fy)).fold(0.0, f64::max);
        println!(
            "R {radius}: x {:.6e} / {:.6e} m, yaw {:.6e} / {:.6e} rad, iterations {} / {}",
            p.x, h.x, p.yaw, h.yaw, p.iterations, h.iterations
        );
        for (cp, ch) in p.contacts.iter().zip(&h.contacts) {
            println!(
                "  {:?}: N {:.6e}/{:.6e} Fx {:.5e}/{:.5e} Fy {:.5e}/{:.5e} Mz {:.5e}/{:.5e} area {:.5e}/{:.5e}",
                cp.wheel, cp.n, ch.n, cp.fx, ch.fx, cp.fy, ch.fy, cp.mz_used, ch.mz_used, cp.area, ch.area
            );
        }
        assert!(rel(p.x, h.x, h.x.abs()) < 0.04, "R {radius}: x {} vs {}", p.x, h.x);
        assert!(
            rel(p.yaw, h.yaw, h.yaw.abs().max(1e-5)) < 0.04,
            "R {radius}: yaw {} vs {}",
            p.yaw,
            h.yaw
        );
        for (cp, ch) in p.contacts.iter().zip(&h.contacts) {
            assert_eq!(cp.wheel, ch.wheel);
            assert_eq!(cp.patch, "profiles");
            assert_eq!(ch.patch, "hertz");
            assert!(rel(cp.n, ch.n, ch.n) < 5e-3, "R {radius}: N {} vs {}", cp.n, ch.n);
            assert!(rel(cp.fx, ch.fx, f_max) < 0.04, "R {radius}: Fx {} vs {}", cp.fx, ch.fx);
            assert!(rel(cp.fy, ch.fy, f_max) < 0.04, "R {radius}: Fy {} vs {}", cp.fy, ch.fy);
            let area = std::f64::consts::PI * ch.a * ch.b;
            assert!(
                rel(cp.area, area, area) < 0.06,
                "R {radius}: area {} vs π a b {}",
                cp.area,
                area
            );
        }
        // the equations hold at the profile solution
        assert!(p.residual_max < 1e-9, "residual {}", p.residual_max);
    }
}

/// # profile_patches_mirror_left_right_curve
///
/// Source: symmetry. S1002/UIC60 is symmetric about the track's x–z plane,
/// so a left-hand curve mirrors a right-hand one on the real contact
/// patches too: x → −x, θ → −θ, the left wheel's contact ↔ the right
/// wheel's with (Fx, Fy, Mz) → (Fx, −Fy, −Mz), same N, area and p_max.
/// This checks the lateral orientation of the (asymmetric) gap surfaces in
/// the patch frame, y = σ s (docs/geometry.md).
/// Parameters: W = 137.8 kN, μ = 0.3, V = 20 m/s, no cant, exact theory on
/// 16 × 16 elements; R = 600 m (single point) and 300 m (two-point at a
/// tread jump). Tolerance 1e-6 of W (forces) and of 1 mm (x): the two
/// curves solve mirror-image discrete problems, equal up to round-off and
/// the solvers' tolerances.
#[test]
fn profile_patches_mirror_left_right_curve() {
    let (_, geometry) = common::mbench();
    let model = Exact {
        warm_start: true,
        normal: NormalOptions {
            allow_edge_contact: true,
            ..NormalOptions::default()
        },
        ..Exact::new(16, 16).unwrap()
    };
    let options = ProblemOptions {
        nx: 16,
        ny: 16,
        ..ProblemOptions::default()
    };
    let w = 137.8e3;
    let mut regimes = Vec::new();
    for radius in [600.0, 300.0] {
        let mut out = Vec::new();
        for direction in [CurveDirection::Right, CurveDirection::Left] {
            // patches of their own per direction: no grid kept from the other
            let patches = ProfilePatches::new(common::mbench_solver(), GapOptions::default(), options, common::steel());
            let problem = CurvingProblem {
                load: WheelsetLoad::new(w),
                patches: PatchSource::Profiles(&patches),
                ..common::problem(geometry, &model)
            };
            let op = Operating {
                direction,
                ..common::op(radius)
            };
            out.push(solve(&problem, &op, None).unwrap());
        }
        let (r, l) = (&out[0], &out[1]);
        regimes.push(r.regime.name());
        assert_eq!(r.regime.name(), l.regime.name());
        assert!((l.x + r.x).abs() < 1e-6 * 1e-3, "x {} vs {}", l.x, r.x);
        assert!((l.yaw + r.yaw).abs() < 1e-6 * 1e-3, "yaw {} vs {}", l.yaw, r.yaw);
        for cr in &r.contacts {
            let cl = l
                .contacts
                .iter()
                .find(|c| c.wheel != cr.wheel && (c.y_wheel - cr.y_wheel).abs() < 1e-6)
                .expect("mirrored contact");
            let close = |a: f64, b: f64| (a - b).abs() < 1e-6 * w;
            assert!(close(cl.n, cr.n), "N {} vs {}", cl.n, cr.n);
            assert!(close(cl.fx, cr.fx), "Fx {} vs {}", cl.fx, cr.fx);
            assert!(close(cl.fy, -cr.fy), "Fy {} vs {}", cl.fy, cr.fy);
            assert!(close(cl.mz_used, -cr.mz_used), "Mz {} vs {}", cl.mz_used, cr.mz_used);
            assert!(
                (cl.area - cr.area).abs() < 1e-9 * cr.area,
                "area {} vs {}",
                cl.area,
                cr.area
            );
            assert_eq!(cr.patch, "profiles");
        }
    }
    assert_eq!(regimes, ["single_point", "two_point_tread"]);
}
