//! # mirror_left_right_curve
//!
//! Source: symmetry. The benchmark wheelset and track are symmetric about
//! the track's x–z plane, so a left-hand curve is the mirror image of the
//! right-hand one: x → −x, θ → −θ, roll → −roll, β̇ → β̇, the left wheel's
//! contact ↔ the right wheel's with (Fx, Fy, Mz) → (Fx, −Fy, −Mz),
//! y_track → −y_track, and a two-point regime's jump shift → −shift.
//! Parameters: S1002/UIC60, W = 100 kN, μ = 0.3, heuristic; V = 20 m/s,
//! R = 1000 (single point), 300 (two-point at a tread jump), 100 (two-point
//! at the flange-root jump), 85 m (flange two-point contact).
use crate::common;

use wheelrail_contact::creep::Heuristic;
use wheelrail_curving::*;

fn close(a: f64, b: f64, scale: f64) -> bool {
    (a - b).abs() <= 1e-6 * scale
}

#[test]
fn left_curve_mirrors_right_curve() {
    let (_, geometry) = common::mbench();
    let model = Heuristic;
    let w = 100e3;
    let problem = CurvingProblem {
        geometry,
        load: WheelsetLoad::new(w),
        friction: 0.3,
        model: &model,
        newton: NewtonOptions::default(),
        terms: Terms::default(),
        validity: Validity::default(),
        patches: wheelrail_curving::PatchSource::Hertz,
    };
    let mut kinds = Vec::new();
    for radius in [1000.0, 300.0, 100.0, 85.0] {
        let op = |direction| Operating {
            speed: 20.0,
            radius,
            direction,
            superelevation: 0.02,
        };
        let r = solve(&problem, &op(CurveDirection::Right), None).unwrap();
        let l = solve(&problem, &op(CurveDirection::Left), None).unwrap();
        assert!(close(l.x, -r.x, 1e-3), "x {} vs {}", l.x, r.x);
        assert!(close(l.yaw, -r.yaw, 1e-3), "yaw {} vs {}", l.yaw, r.yaw);
        assert!(close(l.roll, -r.roll, 1e-3));
        assert!(close(l.spin_change, r.spin_change, 1.0));
        assert_eq!(l.contacts.len(), r.contacts.len());
        kinds.push(r.regime.name());
        match (r.regime, l.regime) {
            (Regime::SinglePoint, Regime::SinglePoint) => {}
            (Regime::TwoPointTread { shift: a }, Regime::TwoPointTread { shift: b })
            | (Regime::Flange { shift: a }, Regime::Flange { shift: b }) => {
                assert!((a + b).abs() < 1e-9, "jump shifts {a} vs {b}")
            }
            (a, b) => panic!("regimes differ: {a:?} vs {b:?}"),
        }
        for cr in &r.contacts {
            // the mirrored contact: other wheel, same place on its profile
            let cl = l
                .contacts
                .iter()
                .find(|c| c.wheel != cr.wheel && (c.y_wheel - cr.y_wheel).abs() < 1e-6)
                .expect("mirrored contact");
            assert!(close(cl.n, cr.n, w), "N {} vs {}", cl.n, cr.n);
            assert!(close(cl.fx, cr.fx, w), "Fx {} vs {}", cl.fx, cr.fx);
            assert!(close(cl.fy, -cr.fy, w), "Fy {} vs {}", cl.fy, cr.fy);
            assert!(close(cl.mz_used, -cr.mz_used, w), "Mz {} vs {}", cl.mz_used, cr.mz_used);
            assert!(close(cl.y_track, -cr.y_track, 1e-3));
            assert!(close(cl.delta, cr.delta, 1.0));
        }
        assert!(close(l.wheels[0].l_over_v, r.wheels[1].l_over_v, 1.0));
    }
    // R = 100 m: two-point at the flange-root jump 0.53 µm before x_f;
    // R = 85 m: the flange two-point contact
    assert_eq!(kinds, ["single_point", "two_point_tread", "two_point_tread", "flange"]);
}
