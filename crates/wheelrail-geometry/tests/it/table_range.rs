//! # table_range
//!
//! `x_f` and the flange near-contact onset do not depend on where the table
//! starts (second review, item 3), and the table's shifts are the decimal
//! grid (item 5). Sources: the ±12 mm table (from the centre) as the
//! reference for the same quantity from other ranges (the definition in
//! `docs/geometry.md` does not involve the range); decimal arithmetic for
//! the shifts (`k / 10⁴` is the double nearest `k · 0.1 mm`).

use crate::common;

use wheelrail_geometry::{contact_table, table_shifts, TableOptions};

#[test]
fn x_f_independent_of_the_table_start() {
    let solver = common::mbench_solver();
    let full = contact_table(&solver, &TableOptions::default()).unwrap();
    let x_f = full.x_f_left.unwrap();
    let near = full.flange_near_contact_left.unwrap();
    // (docs/geometry.md: 6.2523 mm, 6.2484 mm.)
    assert!(
        (x_f - 6.2523e-3).abs() < 2e-6 && (near - 6.2484e-3).abs() < 2e-6,
        "{x_f} {near}"
    );
    for (y_min, y_max) in [(7e-3, 12e-3), (8e-3, 8e-3)] {
        let o = TableOptions {
            y_min,
            y_max,
            ..TableOptions::default()
        };
        let t = contact_table(&solver, &o).unwrap();
        let (a, b) = (t.x_f_left.unwrap(), t.flange_near_contact_left.unwrap());
        // To the 1 µm resolution (the old code said 7.000 mm).
        assert!((a - x_f).abs() <= 1e-6, "{y_min}: x_f {a} vs {x_f}");
        assert!((b - near).abs() <= 1e-6, "{y_min}: near {b} vs {near}");
        // Nothing toward the right in these tables.
        assert_eq!((t.x_f_right, t.flange_near_contact_right), (None, None));
    }
}

#[test]
fn shifts_are_the_decimal_grid() {
    let s = table_shifts(&TableOptions::default());
    assert_eq!(s.len(), 241);
    for (k, y) in s.iter().enumerate() {
        assert_eq!(*y, (k as f64 - 120.0) / 1e4, "row {k}");
    }
    let o = TableOptions {
        y_min: 0.0,
        y_max: 0.03,
        y_step: 1e-4,
        ..TableOptions::default()
    };
    let s = table_shifts(&o);
    assert_eq!(s.len(), 301);
    assert_eq!(s[299].to_string(), "0.0299");
    assert_eq!(s[300], 0.03);
}

#[test]
fn y_max_off_the_grid_is_the_last_row() {
    let o = |y_min: f64, y_max: f64, y_step: f64| TableOptions {
        y_min,
        y_max,
        y_step,
        ..TableOptions::default()
    };
    // 1 … 1.05 mm at 1 mm: both ends (the old code dropped y_max).
    assert_eq!(table_shifts(&o(1e-3, 1.05e-3, 1e-3)), vec![1e-3, 1.05e-3]);
    // −1 … 0.25 mm at 0.5 mm: −1, −0.5, 0, 0.25.
    assert_eq!(
        table_shifts(&o(-1e-3, 0.25e-3, 0.5e-3)),
        vec![-1e-3, -0.5e-3, 0.0, 0.25e-3]
    );
    // On the grid within float noise (0.3 / 0.1 = 2.9999999999999996): no extra row.
    assert_eq!(table_shifts(&o(0.0, 0.3e-3, 0.1e-3)), vec![0.0, 1e-4, 2e-4, 3e-4]);
    // A single row.
    assert_eq!(table_shifts(&o(8e-3, 8e-3, 1e-4)), vec![8e-3]);
}
