//! The scalar root finder on closed-form functions.
//!
//! Goal: Illinois regula falsi finds the roots of functions whose roots are
//! known in closed form (√2, the Dottie number cos x = x to its published
//! value, a steep exponential), converges superlinearly where plain regula
//! falsi stalls, and fails with a typed error carrying numbers when the
//! root is not bracketed, when it runs out of iterations and when the
//! function fails.

use wheelrail_core::numeric::{bisect, find_root, illinois, Bracket, RootError};

#[test]
fn square_root_of_two() {
    let r = find_root(|x| x * x - 2.0, 0.0, 2.0, 1e-14, 100).unwrap();
    assert!((r.x - 2f64.sqrt()).abs() < 1e-14, "{r:?}");
    // Illinois: superlinear; plain regula falsi needs ~ 40 steps here
    assert!(r.iterations < 15, "{r:?}");
}

#[test]
fn dottie_number() {
    // the fixed point of cos: 0.739085133215160641655... (OEIS A003957)
    let r = find_root(|x| x.cos() - x, 0.0, 1.0, 1e-15, 100).unwrap();
    assert!((r.x - 0.739_085_133_215_160_6).abs() < 1e-14, "{r:?}");
}

#[test]
fn steep_exponential_and_reversed_bracket() {
    // e^(10x) = 1e3 at x = ln(1000)/10; bracket given high end first
    let root = 1000f64.ln() / 10.0;
    let r = find_root(|x| (10.0 * x).exp() - 1e3, 2.0, -1.0, 1e-9, 200).unwrap();
    assert!((r.x - root).abs() < 1e-12, "{r:?}");
}

#[test]
fn a_zero_end_is_the_root() {
    let r = find_root(|x| x - 1.0, 1.0, 3.0, 0.0, 10).unwrap();
    assert_eq!((r.x, r.iterations), (1.0, 0));
}

#[test]
fn not_bracketed_is_a_typed_error() {
    match find_root(|x| x * x + 1.0, -1.0, 2.0, 1e-12, 50) {
        Err(RootError::NotBracketed { lo, f_lo, hi, f_hi }) => {
            assert_eq!((lo, f_lo, hi, f_hi), (-1.0, 2.0, 2.0, 5.0));
        }
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        find_root(|x| x.ln(), -1.0, 2.0, 1e-12, 50),
        Err(RootError::NotBracketed { .. })
    ));
}

#[test]
fn not_converged_carries_the_last_iterate() {
    match find_root(|x| x.powi(3) - 0.5, 0.0, 1.0, 0.0, 3) {
        Err(RootError::NotConverged {
            iterations,
            last,
            residual,
        }) => {
            assert_eq!(iterations, 3);
            assert!((last.powi(3) - 0.5 - residual).abs() < 1e-15);
            assert!(last > 0.0 && last < 1.0);
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn function_errors_pass_through() {
    let bracket = Bracket::new::<String>(0.0, -1.0, 1.0, 1.0).unwrap();
    let r = illinois(
        |x| {
            if x > 0.25 {
                Err(format!("failed at {x}"))
            } else {
                Ok(x - 0.3)
            }
        },
        bracket,
        50,
        |_, f| f.abs() < 1e-12,
    );
    assert_eq!(r, Err(RootError::Function("failed at 0.5".into())));
}

#[test]
fn caller_convergence_test_on_a_physical_residual() {
    // iterate on F^(2/3) − Q^(2/3), stop when |F − Q| ≤ 1e-9 Q, with
    // F(d) = d^(3/2) (Hertz): the root is d = Q^(2/3)
    let q: f64 = 5e4;
    let g = |d: f64| Ok::<_, ()>(d.powf(1.5).cbrt().powi(2) - q.cbrt().powi(2));
    let bracket = Bracket::new::<()>(0.0, g(0.0).unwrap(), 3e3, g(3e3).unwrap()).unwrap();
    let r = illinois(g, bracket, 60, |d, _| (d.powf(1.5) - q).abs() <= 1e-9 * q).unwrap();
    assert!((r.x - q.powf(2.0 / 3.0)).abs() < 1e-6 * r.x, "{r:?}");
}

#[test]
fn bisection_of_a_cubic() {
    let x = bisect(|x| x.powi(3) - 2.0, 0.0, 2.0, 1e-14);
    assert!((x - 2f64.cbrt()).abs() < 1e-14);
}
