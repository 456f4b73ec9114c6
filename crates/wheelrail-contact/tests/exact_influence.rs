//! exact_influence — half-space influence coefficients and products.
//!
//! Source: Boussinesq–Cerruti point-load solutions for two quasi-identical
//! bodies (Johnson 1985, eqs. 3.19b, 3.86; Kalker 1990 §1.5):
//! u_n = (1−ν)/(πG r), u_x/Q_x = [(1−ν)/r + ν x²/r³]/(πG),
//! u_x/Q_y = ν x y/(πG r³).
//! Goal: the closed-form rectangle coefficients (Love 1929) against a
//! second method — tensor Gauss–Legendre quadrature of the point-load
//! kernels over the element (far and adjacent elements), and a polar
//! quadrature about the singular point for the self-influence; the direct
//! product against an explicit sum of coefficients; the FFT product against
//! the direct one on seeded random fields.
//! Mesh: small non-square grids, dx ≠ dy. Parameters: G = 80 GPa, ν = 0.28.

use std::f64::consts::PI;
use wheelrail_contact::exact::{Component, Grid, HalfSpace, Influence, Product};
use wheelrail_core::{Material, MaterialPair};

const G: f64 = 80e9;
const NU: f64 = 0.28;

/// Gauss–Legendre nodes and weights on [−1, 1] (Newton on P_n).
fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|k| {
            let mut x = (PI * (k as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut dp = 0.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, x);
                for m in 2..=n {
                    let p2 = ((2 * m - 1) as f64 * x * p1 - (m - 1) as f64 * p0) / m as f64;
                    p0 = p1;
                    p1 = p2;
                }
                dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                let dx = p1 / dp;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            (x, 2.0 / ((1.0 - x * x) * dp * dp))
        })
        .collect()
}

/// The point-load kernel of `c` at relative position (x, y) \[m/N\].
fn green(c: Component, x: f64, y: f64) -> f64 {
    let r = x.hypot(y);
    let k = 1.0 / (PI * G);
    match c {
        Component::Normal => k * (1.0 - NU) / r,
        Component::Xx => k * ((1.0 - NU) / r + NU * x * x / r.powi(3)),
        Component::Yy => k * ((1.0 - NU) / r + NU * y * y / r.powi(3)),
        Component::Xy => k * NU * x * y / r.powi(3),
    }
}

/// ∬ green over [x1, x2] × [y1, y2] by composite tensor Gauss (panels × points).
fn quad_rect(c: Component, x1: f64, x2: f64, y1: f64, y2: f64, panels: usize) -> f64 {
    let gl = gauss_legendre(12);
    let (hx, hy) = ((x2 - x1) / panels as f64, (y2 - y1) / panels as f64);
    let mut s = 0.0;
    for a in 0..panels {
        for b in 0..panels {
            let (cx, cy) = (x1 + (a as f64 + 0.5) * hx, y1 + (b as f64 + 0.5) * hy);
            for &(u, wu) in &gl {
                for &(v, wv) in &gl {
                    s += wu * wv * green(c, cx + 0.5 * hx * u, cy + 0.5 * hy * v);
                }
            }
        }
    }
    s * 0.25 * hx * hy
}

/// ∬ green over the rectangle [−a, a] × [−b, b] about its centre, in polar
/// coordinates: the kernels are f(θ)/r, so the integral is
/// ∫ f(θ) R(θ) dθ with R the distance to the boundary (Gauss per
/// corner-to-corner arc, where R is smooth).
fn quad_polar_self(c: Component, a: f64, b: f64) -> f64 {
    let gl = gauss_legendre(40);
    let t0 = (b / a).atan();
    let arcs = [(-t0, t0), (t0, PI - t0), (PI - t0, PI + t0), (PI + t0, 2.0 * PI - t0)];
    let mut s = 0.0;
    for (t1, t2) in arcs {
        for &(u, w) in &gl {
            let t = 0.5 * (t1 + t2) + 0.5 * (t2 - t1) * u;
            let (ct, st) = (t.cos(), t.sin());
            let r = (a / ct.abs()).min(b / st.abs());
            // green(c, r cosθ, r sinθ) · r = angular factor, times ∫0^R dr = R
            s += w * 0.5 * (t2 - t1) * green(c, ct, st) * r;
        }
    }
    s
}

fn grid() -> Grid {
    Grid::new(9, 6, -0.9e-3, 1.8e-3, -0.4e-3, 0.8e-3).unwrap() // dx = 0.3 mm, dy = 0.2 mm
}

/// Expected: tensor Gauss quadrature of the point-load kernels over the
/// source element (independent of the closed-form primitives), for far and
/// adjacent offsets, all four components; agreement to 1e-10 relative (far)
/// and 1e-7 (adjacent, near-singular integrand).
#[test]
fn coefficients_against_gauss_quadrature() {
    let grid = grid();
    let body = HalfSpace::new(G, NU).unwrap();
    let inf = Influence::with_product(&grid, &body, Product::Direct);
    let (dx, dy) = (grid.dx, grid.dy);
    for &(di, dj, panels, tol) in &[
        (7isize, -4isize, 1usize, 1e-11),
        (-3, 5, 1, 1e-10),
        (1, 0, 16, 1e-7),
        (1, -1, 16, 1e-7),
        (0, 2, 8, 1e-8),
    ] {
        for c in [Component::Normal, Component::Xx, Component::Xy, Component::Yy] {
            let (x, y) = (di as f64 * dx, dj as f64 * dy);
            let q = quad_rect(c, x - 0.5 * dx, x + 0.5 * dx, y - 0.5 * dy, y + 0.5 * dy, panels);
            let got = inf.coefficient(c, di, dj);
            let scale = inf.coefficient(Component::Normal, di, dj).abs();
            assert!(
                (got - q).abs() <= tol * scale,
                "{c:?} ({di}, {dj}): closed form {got:e}, quadrature {q:e}"
            );
        }
    }
}

/// Expected: polar quadrature about the loaded element's centre (the
/// singular point), an integration independent of the Cartesian primitives;
/// and Love's closed form for a square, w = (1−ν)/(πG) · 8 a ln(1 + √2)
/// (Johnson 1985, §3.5) for side 2a. Xy vanishes by symmetry.
#[test]
fn self_influence_against_polar_quadrature() {
    let grid = grid();
    let body = HalfSpace::new(G, NU).unwrap();
    let inf = Influence::new(&grid, &body);
    let (a, b) = (0.5 * grid.dx, 0.5 * grid.dy);
    for c in [Component::Normal, Component::Xx, Component::Yy] {
        let q = quad_polar_self(c, a, b);
        let got = inf.coefficient(c, 0, 0);
        assert!((got / q - 1.0).abs() < 1e-12, "{c:?}: closed form {got:e}, polar {q:e}");
    }
    assert!(inf.coefficient(Component::Xy, 0, 0).abs() < 1e-14 * inf.coefficient(Component::Xx, 0, 0));
    // Xx > Yy on an element longer in x (ν x²/r³ weighs the long direction)
    assert!(inf.coefficient(Component::Xx, 0, 0) > inf.coefficient(Component::Yy, 0, 0));
    let sq = Grid::new(1, 1, -1e-3, 1e-3, -1e-3, 1e-3).unwrap();
    let love = (1.0 - NU) / (PI * G) * 8.0 * 1e-3 * (1.0 + 2f64.sqrt()).ln();
    let got = Influence::new(&sq, &body).coefficient(Component::Normal, 0, 0);
    assert!((got / love - 1.0).abs() < 1e-14, "{got:e} vs Love {love:e}");
}

/// Expected: the combined constants of a material pair, 1/G = (1/G₁+1/G₂)/2,
/// ν/G = (ν₁/G₁+ν₂/G₂)/2 (Kalker 1990, eq. 1.64) — identical steel gives
/// back G = E/(2(1+ν)), ν, and K = 0 exactly; steel on a material with
/// ν = 0.5, G₂ = G₁ gives K = (G/4)(1−2ν₁)/G₁ = (1 − 2·0.28)/4 = 0.11.
#[test]
fn combined_constants() {
    let steel = Material::steel();
    let h = HalfSpace::from_materials(&MaterialPair::same(steel));
    assert!((h.shear_modulus / (210e9 / 2.56) - 1.0).abs() < 1e-14);
    assert!((h.poisson_ratio - 0.28).abs() < 1e-15);
    assert_eq!(h.coupling, 0.0);
    let rubbery = Material {
        youngs_modulus: steel.shear_modulus() * 3.0,
        poisson_ratio: 0.5,
    };
    let h = HalfSpace::from_materials(&MaterialPair {
        body1: steel,
        body2: rubbery,
    });
    assert!((h.coupling - 0.11).abs() < 1e-14, "K = {}", h.coupling);
    assert!(HalfSpace::new(-1.0, 0.3).is_err());
    assert!(HalfSpace::new(1.0, 0.6).is_err());
    assert!(HalfSpace::new(f64::NAN, 0.3).is_err());
}

/// Deterministic pseudo-random numbers in [−1, 1) (xorshift64*).
fn random_field(n: usize, seed: u64) -> Vec<f64> {
    let mut s = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    (0..n)
        .map(|_| {
            s ^= s >> 12;
            s ^= s << 25;
            s ^= s >> 27;
            (s.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        })
        .collect()
}

/// Expected: u = Σ coefficient(i − i', j − j') v(i', j') summed explicitly
/// element by element (the definition), against the direct product.
#[test]
fn direct_product_is_the_coefficient_sum() {
    let grid = grid();
    let inf = Influence::with_product(&grid, &HalfSpace::new(G, NU).unwrap(), Product::Direct);
    assert!(!inf.uses_fft());
    let n = grid.len();
    let (tx, ty) = (random_field(n, 1), random_field(n, 2));
    let (mut un, mut ux, mut uy) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    inf.normal(&tx, &mut un);
    inf.tangential(&tx, &ty, &mut ux, &mut uy);
    for j in 0..grid.ny {
        for i in 0..grid.nx {
            let (mut en, mut ex, mut ey) = (0.0, 0.0, 0.0);
            for jj in 0..grid.ny {
                for ii in 0..grid.nx {
                    let (di, dj) = (i as isize - ii as isize, j as isize - jj as isize);
                    let k = grid.index(ii, jj);
                    let c = |c| inf.coefficient(c, di, dj);
                    en += c(Component::Normal) * tx[k];
                    ex += c(Component::Xx) * tx[k] + c(Component::Xy) * ty[k];
                    ey += c(Component::Xy) * tx[k] + c(Component::Yy) * ty[k];
                }
            }
            let k = grid.index(i, j);
            let s = inf.coefficient(Component::Normal, 0, 0);
            for (got, want) in [(un[k], en), (ux[k], ex), (uy[k], ey)] {
                assert!(
                    (got - want).abs() < 1e-13 * s,
                    "element ({i}, {j}): {got:e} vs {want:e}"
                );
            }
        }
    }
}

fn rel_max_diff(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    a.iter().zip(b).fold(0.0f64, |m, (x, y)| m.max((x - y).abs())) / scale
}

/// Expected: the FFT product equals the direct one (the same linear map,
/// exact linear convolution by zero padding) to 1e-12 relative to the
/// largest displacement, on seeded random fields, square and non-square,
/// odd and even grids.
#[test]
fn fft_product_equals_direct() {
    let body = HalfSpace::new(G, NU).unwrap();
    for &(nx, ny) in &[(1usize, 1usize), (9, 6), (16, 16), (7, 23)] {
        let grid = Grid::new(nx, ny, -1e-3, 1.3e-3, -0.7e-3, 0.5e-3).unwrap();
        let d = Influence::with_product(&grid, &body, Product::Direct);
        let f = Influence::with_product(&grid, &body, Product::Fft);
        assert!(f.uses_fft());
        let n = grid.len();
        let (tx, ty) = (random_field(n, 3 + nx as u64), random_field(n, 5 + ny as u64));
        let mut out: [Vec<f64>; 6] = std::array::from_fn(|_| vec![0.0; n]);
        let [a, b, c, e, g, h] = &mut out;
        d.normal(&tx, a);
        f.normal(&tx, b);
        d.tangential(&tx, &ty, c, e);
        f.tangential(&tx, &ty, g, h);
        let errs = [rel_max_diff(b, a), rel_max_diff(g, c), rel_max_diff(h, e)];
        assert!(errs.iter().all(|&e| e < 1e-12), "{nx}×{ny}: FFT vs direct {errs:?}");
    }
}

/// Expected: A_nn and A_tt are symmetric (reciprocity, Betti) and positive
/// definite: vᵀ A w = wᵀ A v and vᵀ A v > 0 on random fields.
#[test]
fn products_symmetric_positive() {
    let grid = Grid::new(12, 10, 0.0, 1.2e-3, 0.0, 2e-3).unwrap();
    let inf = Influence::new(&grid, &HalfSpace::new(G, NU).unwrap());
    let n = grid.len();
    let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
    let (v, w, v2, w2) = (
        random_field(n, 7),
        random_field(n, 8),
        random_field(n, 9),
        random_field(n, 10),
    );
    let (mut av, mut aw) = (vec![0.0; n], vec![0.0; n]);
    inf.normal(&v, &mut av);
    inf.normal(&w, &mut aw);
    assert!((dot(&w, &av) - dot(&v, &aw)).abs() < 1e-12 * dot(&v, &av));
    assert!(dot(&v, &av) > 0.0);
    let (mut ax, mut ay, mut bx, mut by) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    inf.tangential(&v, &v2, &mut ax, &mut ay);
    inf.tangential(&w, &w2, &mut bx, &mut by);
    let vav = dot(&v, &ax) + dot(&v2, &ay);
    assert!(vav > 0.0);
    assert!((dot(&w, &ax) + dot(&w2, &ay) - dot(&v, &bx) - dot(&v2, &by)).abs() < 1e-12 * vav);
}

/// Expected: the type can be shared between threads, and concurrent
/// products (one takes the scratch, the other allocates) agree.
#[test]
fn influence_is_send_sync() {
    fn assert_send_sync<T: Send + Sync>() {}
    assert_send_sync::<Influence>();
    let grid = Grid::new(20, 20, -1.0, 1.0, -1.0, 1.0).unwrap();
    let inf = Influence::with_product(&grid, &HalfSpace::new(1.0, 0.3).unwrap(), Product::Fft);
    let p = random_field(grid.len(), 11);
    let results: Vec<Vec<f64>> = std::thread::scope(|s| {
        let hs: Vec<_> = (0..2)
            .map(|_| {
                s.spawn(|| {
                    let mut u = vec![0.0; grid.len()];
                    for _ in 0..20 {
                        inf.normal(&p, &mut u);
                    }
                    u
                })
            })
            .collect();
        hs.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(results[0], results[1]);
}
