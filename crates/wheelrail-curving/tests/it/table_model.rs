//! # curving_with_the_creep_table
//!
//! Source: a second method — the same curving problem with Kalker's exact
//! theory on the table's own grid (32 × 32 elements per contact), the
//! model the shipped table was built from.
//! Goal: the table's solution agrees with the exact theory's: lateral
//! shift within 1 %, yaw within 2 % (issue #12), at radii from the tread
//! to flange contact.
//! Parameters: S1002/UIC60, W = 100 kN, μ = 0.3, V = 20 m/s, no cant,
//! R = 3000, 1000, 600, 300 m.
use crate::common;

use common::{op, problem};
use wheelrail_contact::creep::table::shipped;
use wheelrail_contact::creep::Table;
use wheelrail_contact::exact::model::Exact;
use wheelrail_curving::*;

#[test]
fn table_curving_matches_exact_curving() {
    let (_, geometry) = common::mbench();
    let table = Table::new(shipped());
    assert!(shipped()
        .provenance
        .options
        .starts_with("exact: 32 x 32 elements, margin 0.1,"));
    let exact = Exact::new(32, 32).unwrap();
    let radii = [3000.0, 1000.0, 600.0, 300.0];
    let ops: Vec<Operating> = radii.iter().map(|&r| op(r)).collect();
    let a = sweep(&problem(geometry, &table), &ops, &mut |_| {});
    let b = sweep(&problem(geometry, &exact), &ops, &mut |_| {});
    for ((r, a), b) in radii.iter().zip(a).zip(b) {
        let (a, b) = (a.unwrap(), b.unwrap());
        let dx = a.x / b.x - 1.0;
        let dyaw = a.yaw / b.yaw - 1.0;
        eprintln!(
            "R = {r} m ({:?}): x {:.4} mm vs {:.4} mm ({:+.3} %), yaw {:.4} vs {:.4} mrad ({:+.3} %)",
            b.regime,
            a.x * 1e3,
            b.x * 1e3,
            100.0 * dx,
            a.yaw * 1e3,
            b.yaw * 1e3,
            100.0 * dyaw
        );
        assert!(dx.abs() <= 0.01, "R = {r}: shift {dx}");
        assert!(dyaw.abs() <= 0.02, "R = {r}: yaw {dyaw}");
    }
}
