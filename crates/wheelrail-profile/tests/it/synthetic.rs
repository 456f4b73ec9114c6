//! Synthetic profiles: closed-form checks (lines and circular arcs).

use wheelrail_profile::synthetic::{circular_arc, cone_wheel, cone_wheel_shape, knife_edge, ConeWheelOptions};
use wheelrail_profile::{Profile, ProfileKind};

#[test]
fn cone_wheel_shape_and_smoothness() {
    let o = ConeWheelOptions::default();
    let c = 0.025;
    let p = cone_wheel(c, &o);
    let sh = cone_wheel_shape(c, &o);
    assert_eq!(p.kind, Some(ProfileKind::Wheel));
    // Point spacing ≤ 0.2 mm.
    for i in 1..p.len() {
        assert!((p.s[i] - p.s[i - 1]).hypot(p.z[i] - p.z[i - 1]) <= 0.2e-3 + 1e-12);
    }
    // Back face at −70 mm, tip 28 mm below the tape circle, tread z = c·s.
    assert_eq!(p.s[0], -0.070);
    let zmin = p.z.iter().copied().fold(f64::INFINITY, f64::min);
    assert!((zmin + 0.028).abs() < 1e-7, "{zmin}");
    for i in 0..p.len() {
        if p.s[i] >= -0.030 {
            assert!((p.z[i] - c * p.s[i]).abs() < 1e-12);
        }
    }
    // C¹: interpolated tangent angle continuous; tip curvature = 1/R_tip.
    let prof = Profile::from_points(p, 0.0).unwrap();
    let smp = prof.sample(0.05e-3);
    for w in smp.windows(2) {
        assert!((w[1].angle - w[0].angle).abs() < 0.01, "angle jump at s = {}", w[0].s);
    }
    let lowest = smp.iter().min_by(|a, b| a.z.total_cmp(&b.z)).unwrap();
    assert!((lowest.curvature * sh.tip_radius - 1.0).abs() < 1e-3);
    assert!((lowest.s - sh.tip_centre.0).abs() < 1e-4);
}

#[test]
fn circular_arcs_and_knife_edge() {
    for (kind, sign) in [(ProfileKind::Rail, -1.0), (ProfileKind::Wheel, 1.0)] {
        let prof = Profile::from_points(circular_arc(0.1, 0.03, kind), 0.0).unwrap();
        let mid = prof.eval(prof.length() / 2.0);
        assert!(mid.s.abs() < 1e-9 && mid.z.abs() < 1e-12);
        assert!((mid.curvature * 0.1 - sign).abs() < 1e-4);
    }
    let k = Profile::from_points(knife_edge(0.002), 0.0).unwrap();
    let top = k.eval(k.length() / 2.0);
    assert!((top.curvature * 0.002 + 1.0).abs() < 1e-3);
}
