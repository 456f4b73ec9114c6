//! Influence coefficients of the elastic half-space for uniform tractions
//! on the rectangular elements of a [`Grid`], both bodies combined, and the
//! influence-matrix products (direct or by FFT).
//!
//! # Sign contract
//!
//! * Normal: the deformed distance is `e = h − δ + u_n`, with `h` the
//!   undeformed gap \[m\], `δ` the approach \[m\] and `u_n = A_nn p` the
//!   normal displacement difference, `u_n ≥ 0` for `p ≥ 0` (pressure
//!   compresses; Kalker 1990 §1.5 convention). Contact: `e = 0` where
//!   `p > 0`, `e ≥ 0` and `p = 0` elsewhere.
//! * Tangential: `u_t` is the surface displacement of the wheel (body 1)
//!   minus that of the rail (body 2) caused by the traction `t` on the wheel
//!   (`−t` on the rail), so `A_tt` is symmetric positive definite with
//!   positive self-influence.
//! * Coupling: the normal ↔ tangential coupling is proportional to Kalker's
//!   difference parameter `K = (G/4)[(1−2ν₁)/G₁ − (1−2ν₂)/G₂]`
//!   (Kalker 1990, eq. 1.64). It vanishes exactly for quasi-identical
//!   materials (steel on steel: `K = 0`). It is **always dropped** here:
//!   the normal and tangential problems are solved uncoupled (as a
//!   [`super::Compliance`], `Influence` reports `coupled() == false`);
//!   [`HalfSpace::coupling`] reports `K` so that a caller can say how large
//!   the neglected term is. A coupled operator is solved by the outer
//!   iteration of [`super::coupled`].
//!
//! # Coefficients
//!
//! With the combined constants `1/G = (1/G₁ + 1/G₂)/2`,
//! `ν/G = (ν₁/G₁ + ν₂/G₂)/2`, the displacement difference at `(x, y)` from a
//! point load at the origin is (Boussinesq and Cerruti, Johnson 1985
//! eqs. 3.19b, 3.86a–b, summed over the two bodies)
//!
//! ```text
//! u_n = (1−ν)/(πG) · P_n / r
//! u_x = (1/(πG)) · [ (1−ν)/r + ν x²/r³ ] · Q_x + (ν/(πG)) · x y / r³ · Q_y
//! u_y = (ν/(πG)) · x y / r³ · Q_x + (1/(πG)) · [ (1−ν)/r + ν y²/r³ ] · Q_y
//! ```
//!
//! Integrated over a rectangle `[x₁, x₂] × [y₁, y₂]` of the relative
//! position (observation point minus load point) by the primitives
//! (Love 1929 for `1/r`; Kalker 1990 §5.2; Johnson 1985 §3.2)
//!
//! ```text
//! ∬ 1/r     = x asinh(y/|x|) + y asinh(x/|y|)
//! ∬ x²/r³   = y asinh(x/|y|)
//! ∬ y²/r³   = x asinh(y/|x|)
//! ∬ x y/r³  = −r
//! ```
//!
//! evaluated as `F(x₂,y₂) − F(x₁,y₂) − F(x₂,y₁) + F(x₁,y₁)` (a term with a
//! zero `|x|` or `|y|` denominator is 0, its limit). The coefficient of
//! element offset `(di, dj)` takes `x₁,₂ = di·dx ∓ dx/2`, `y₁,₂ = dj·dy ∓ dy/2`.
//! The primitives are evaluated once on the lattice of element corners.
//!
//! # Products
//!
//! The matrices are block Toeplitz (they depend on `(di, dj)` only).
//! [`Product::Direct`] sums the double loop, O(n²) for n elements;
//! [`Product::Fft`] embeds the kernel in a `px × py ≥ (2nx−1) × (2ny−1)` circulant and
//! convolves by `rustfft` (zero-padded input, exact linear convolution;
//! lengths rounded up to 2^a 3^b 5^c ≥ 2n − 1, even along x),
//! O(n log n), with the kernel spectra computed once in [`Influence::new`].
//! The kernels are even (`Normal`, `Xx`, `Yy`) or odd–odd (`Xy`) in
//! `(di, dj)`, so their spectra are real; the normal product transforms
//! its real input along x by a half-length complex FFT (even and odd
//! samples packed, px even), the tangential product packs `t_x + i t_y`
//! into one complex transform.
//! [`Product::Auto`] uses the FFT from [`AUTO_FFT_MIN_ELEMENTS`] elements on
//! (the measured crossover, `benches/exact_normal.rs`).
//!
//! # References
//! * J.J. Kalker, *Three-Dimensional Elastic Bodies in Rolling Contact*,
//!   Kluwer 1990, §1.5 (combined constants), §5.2 (influence numbers).
//! * K.L. Johnson, *Contact Mechanics*, CUP 1985, §3.2–3.3, §3.5.
//! * A.E.H. Love, The stress produced in a semi-infinite solid by pressure
//!   on part of the boundary, Phil. Trans. R. Soc. A 228 (1929) 377–420.

use super::error::ExactError;
use super::grid::Grid;
use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlanner};
use std::f64::consts::PI;
use std::sync::{Arc, Mutex};

/// From this many elements on, [`Product::Auto`] uses the FFT (measured
/// crossover on a 2-core machine, see docs/contact.md §8).
pub const AUTO_FFT_MIN_ELEMENTS: usize = 64;

/// The two bodies' elasticity combined (Kalker 1990 §1.5): 1/G = (1/G1 + 1/G2)/2, ν/G = (ν1/G1 + ν2/G2)/2,
/// and Kalker's difference parameter K = (G/4)[(1−2ν1)/G1 − (1−2ν2)/G2] (0 for quasi-identical materials).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HalfSpace {
    /// combined modulus of rigidity G \[Pa\]
    pub shear_modulus: f64,
    /// combined Poisson's ratio ν [-]
    pub poisson_ratio: f64,
    /// Kalker's difference parameter K [-]; the normal ↔ tangential coupling
    /// it causes is dropped (module docs)
    pub coupling: f64,
}

impl HalfSpace {
    /// Quasi-identical bodies with combined G \[Pa\] and ν [-] (K = 0).
    ///
    /// # Errors
    /// [`ExactError::InvalidHalfSpace`] unless 0 < G < ∞ and 0 ≤ ν ≤ 0.5.
    pub fn new(g: f64, nu: f64) -> Result<HalfSpace, ExactError> {
        if !(g.is_finite() && g > 0.0 && (0.0..=0.5).contains(&nu)) {
            return Err(ExactError::InvalidHalfSpace {
                shear_modulus: g,
                poisson_ratio: nu,
            });
        }
        Ok(HalfSpace {
            shear_modulus: g,
            poisson_ratio: nu,
            coupling: 0.0,
        })
    }

    /// The combined constants of a material pair (Kalker 1990, eq. 1.64).
    pub fn from_materials(materials: &wheelrail_core::MaterialPair) -> HalfSpace {
        let g = materials.combined_shear_modulus();
        let (g1, g2) = (materials.body1.shear_modulus(), materials.body2.shear_modulus());
        let (nu1, nu2) = (materials.body1.poisson_ratio, materials.body2.poisson_ratio);
        HalfSpace {
            shear_modulus: g,
            poisson_ratio: materials.combined_poisson_ratio(),
            coupling: 0.25 * g * ((1.0 - 2.0 * nu1) / g1 - (1.0 - 2.0 * nu2) / g2),
        }
    }
}

/// How the influence-matrix products are computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Product {
    /// FFT from [`AUTO_FFT_MIN_ELEMENTS`] elements on, direct below
    #[default]
    Auto,
    /// plain double loop over the Toeplitz kernel, O(n²)
    Direct,
    /// zero-padded 2-D circular convolution by FFT, O(n log n)
    Fft,
}

/// One block of the influence matrix.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Component {
    /// u_n from p
    Normal,
    /// u_x from t_x
    Xx,
    /// u_x from t_y (= u_y from t_x)
    Xy,
    /// u_y from t_y
    Yy,
}

/// `a · asinh(b/|a|)`, 0 for a = 0 (its limit).
fn a_asinh(a: f64, b: f64) -> f64 {
    if a == 0.0 {
        0.0
    } else {
        a * (b / a.abs()).asinh()
    }
}

/// The primitives (module docs) of the point-load kernels at corner (x, y),
/// combined with the elastic factors of `component`.
fn primitive(component: Component, body: &HalfSpace, x: f64, y: f64) -> f64 {
    let nu = body.poisson_ratio;
    let c = 1.0 / (PI * body.shear_modulus);
    let fx = a_asinh(x, y); // ∬ y²/r³
    let fy = a_asinh(y, x); // ∬ x²/r³
    match component {
        Component::Normal => c * (1.0 - nu) * (fx + fy),
        Component::Xx => c * ((1.0 - nu) * (fx + fy) + nu * fy),
        Component::Yy => c * ((1.0 - nu) * (fx + fy) + nu * fx),
        Component::Xy => -c * nu * x.hypot(y),
    }
}

/// The Toeplitz kernels of Normal, Xx, Xy, Yy, (2nx−1) × (2ny−1) values
/// each, offset (di, dj) at `(di + nx − 1) + (2nx − 1)(dj + ny − 1)`: the
/// three primitives `x asinh(y/|x|)`, `y asinh(x/|y|)`, `r` on the lattice of
/// element corners, box-differenced, then combined with the elastic factors.
fn kernels(grid: &Grid, body: &HalfSpace) -> [Vec<f64>; 4] {
    let (nx, ny) = (grid.nx, grid.ny);
    let (mx, my) = (2 * nx, 2 * ny); // corner lattice
    let xc: Vec<f64> = (0..mx).map(|m| (m as f64 - nx as f64 + 0.5) * grid.dx).collect();
    let yc: Vec<f64> = (0..my).map(|l| (l as f64 - ny as f64 + 0.5) * grid.dy).collect();
    let mut f = [vec![0.0; mx * my], vec![0.0; mx * my], vec![0.0; mx * my]];
    for (l, &y) in yc.iter().enumerate() {
        for (m, &x) in xc.iter().enumerate() {
            let q = m + mx * l;
            f[0][q] = a_asinh(x, y); // ∬ y²/r³
            f[1][q] = a_asinh(y, x); // ∬ x²/r³
            f[2][q] = x.hypot(y); // −∬ xy/r³
        }
    }
    let kx = mx - 1;
    let boxed = f.map(|f| {
        let mut k = vec![0.0; kx * (my - 1)];
        for l in 0..my - 1 {
            for m in 0..mx - 1 {
                k[m + kx * l] = f[m + 1 + mx * (l + 1)] - f[m + mx * (l + 1)] - f[m + 1 + mx * l] + f[m + mx * l];
            }
        }
        k
    });
    let nu = body.poisson_ratio;
    let c = 1.0 / (PI * body.shear_modulus);
    let [bx, by, br] = &boxed;
    let combine = |w: [f64; 3]| -> Vec<f64> {
        bx.iter()
            .zip(by)
            .zip(br)
            .map(|((x, y), r)| c * (w[0] * x + w[1] * y + w[2] * r))
            .collect()
    };
    // see `primitive`: Normal (1−ν)(fx+fy), Xx (1−ν)(fx+fy) + ν fy, Xy −ν r, Yy (1−ν)(fx+fy) + ν fx
    [
        combine([1.0 - nu, 1.0 - nu, 0.0]),
        combine([1.0 - nu, 1.0, 0.0]),
        combine([0.0, 0.0, -nu]),
        combine([1.0, 1.0 - nu, 0.0]),
    ]
}

/// Scratch buffers of the FFT products.
struct Scratch {
    a: Vec<Complex<f64>>,
    b: Vec<Complex<f64>>,
    fft: Vec<Complex<f64>>,
}

/// The FFT data: plans and the real kernel spectra (transposed layout,
/// index `ky + py · kx`).
struct FftData {
    fwd_x: Arc<dyn Fft<f64>>,
    inv_x: Arc<dyn Fft<f64>>,
    fwd_y: Arc<dyn Fft<f64>>,
    inv_y: Arc<dyn Fft<f64>>,
    /// half-length transforms along x for real input (px even)
    fwd_half: Arc<dyn Fft<f64>>,
    inv_half: Arc<dyn Fft<f64>>,
    /// e^{−2πik/px}, k = 0 … px/2
    twiddles: Vec<Complex<f64>>,
    /// spectra of Normal, Xx, Xy, Yy, each divided by the transform size
    spectra: [Vec<f64>; 4],
    scratch_len: usize,
    scratch: Mutex<Scratch>,
}

/// The influence matrices of a grid on a combined half-space and their
/// products. `Send + Sync`: the products take `&self` (the FFT scratch sits
/// behind a `Mutex`; a concurrent caller allocates its own).
pub struct Influence {
    grid: Grid,
    body: HalfSpace,
    product: Product,
    /// direct kernels of Normal, Xx, Xy, Yy (kept with the FFT too: single
    /// columns for the normal solver, local blocks for the preconditioner)
    kernels: [Vec<f64>; 4],
    fft: Option<FftData>,
}

impl std::fmt::Debug for Influence {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Influence")
            .field("grid", &self.grid)
            .field("body", &self.body)
            .field("product", &self.product)
            .field("uses_fft", &self.uses_fft())
            .finish()
    }
}

impl Clone for Influence {
    fn clone(&self) -> Influence {
        Influence::with_product(&self.grid, &self.body, self.product)
    }
}

impl Influence {
    /// The influence matrices with [`Product::Auto`].
    pub fn new(grid: &Grid, body: &HalfSpace) -> Influence {
        Influence::with_product(grid, body, Product::Auto)
    }

    /// The influence matrices with products computed as `product` says.
    pub fn with_product(grid: &Grid, body: &HalfSpace, product: Product) -> Influence {
        let use_fft = match product {
            Product::Auto => grid.len() >= AUTO_FFT_MIN_ELEMENTS,
            Product::Direct => false,
            Product::Fft => true,
        };
        let kernels = kernels(grid, body);
        if !use_fft {
            return Influence {
                grid: *grid,
                body: *body,
                product,
                kernels,
                fft: None,
            };
        }
        let (nx, ny) = (grid.nx, grid.ny);
        let (px, py) = (fft_size(nx, true), fft_size(ny, false));
        let mut planner = FftPlanner::<f64>::new();
        let fwd_x = planner.plan_fft_forward(px);
        let inv_x = planner.plan_fft_inverse(px);
        let fwd_y = planner.plan_fft_forward(py);
        let inv_y = planner.plan_fft_inverse(py);
        let fwd_half = planner.plan_fft_forward(px / 2);
        let inv_half = planner.plan_fft_inverse(px / 2);
        let twiddles = (0..=px / 2)
            .map(|k| Complex::from_polar(1.0, -2.0 * PI * k as f64 / px as f64))
            .collect();
        let scratch_len = [&fwd_x, &inv_x, &fwd_y, &inv_y, &fwd_half, &inv_half]
            .iter()
            .map(|f| f.get_inplace_scratch_len())
            .max()
            .unwrap_or(0);
        let mut scratch = Scratch {
            a: vec![Complex::default(); px * py],
            b: vec![Complex::default(); px * py],
            fft: vec![Complex::default(); scratch_len],
        };
        let kx = 2 * nx - 1;
        let scale = 1.0 / (px * py) as f64;
        let spectra = kernels.each_ref().map(|k| {
            // circulant embedding: offset d at d mod px (px ≥ 2n − 1, the rest 0)
            let a = &mut scratch.a;
            a.iter_mut().for_each(|z| *z = Complex::default());
            for dj in -(ny as isize - 1)..ny as isize {
                for di in -(nx as isize - 1)..nx as isize {
                    let src = (di + nx as isize - 1) as usize + kx * (dj + ny as isize - 1) as usize;
                    let dst = di.rem_euclid(px as isize) as usize + px * dj.rem_euclid(py as isize) as usize;
                    a[dst] = Complex::new(k[src], 0.0);
                }
            }
            fwd_x.process_with_scratch(a, &mut scratch.fft);
            transpose(a, &mut scratch.b, px, py, py);
            fwd_y.process_with_scratch(&mut scratch.b, &mut scratch.fft);
            scratch.b.iter().map(|z| z.re * scale).collect::<Vec<f64>>()
        });
        Influence {
            grid: *grid,
            body: *body,
            product,
            kernels,
            fft: Some(FftData {
                fwd_x,
                inv_x,
                fwd_y,
                inv_y,
                fwd_half,
                inv_half,
                twiddles,
                spectra,
                scratch_len,
                scratch: Mutex::new(scratch),
            }),
        }
    }

    /// The grid.
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// The combined half-space.
    pub fn body(&self) -> &HalfSpace {
        &self.body
    }

    /// True if the products are computed by FFT.
    pub fn uses_fft(&self) -> bool {
        self.fft.is_some()
    }

    /// Coefficient \[m/Pa\]: displacement difference at element (i, j) from a unit uniform traction \[Pa\] on
    /// element (i − di, j − dj). Closed form (module docs), defined for any offset.
    pub fn coefficient(&self, component: Component, di: isize, dj: isize) -> f64 {
        let (dx, dy) = (self.grid.dx, self.grid.dy);
        let (x1, x2) = ((di as f64 - 0.5) * dx, (di as f64 + 0.5) * dx);
        let (y1, y2) = ((dj as f64 - 0.5) * dy, (dj as f64 + 0.5) * dy);
        let f = |x, y| primitive(component, &self.body, x, y);
        f(x2, y2) - f(x1, y2) - f(x2, y1) + f(x1, y1)
    }

    /// u_n = A_nn p: normal displacement difference \[m\] from pressure p \[Pa\] (p ≥ 0 compresses).
    ///
    /// # Panics
    /// If `p` or `un` does not have `grid().len()` elements (a programming
    /// error; the solvers check lengths first).
    pub fn normal(&self, p: &[f64], un: &mut [f64]) {
        let n = self.grid.len();
        assert!(p.len() == n && un.len() == n, "field lengths must equal grid.len()");
        match &self.fft {
            None => self.direct(0, p, un, false),
            Some(f) => self.with_scratch(f, |s| self.fft_normal(f, s, p, un)),
        }
    }

    /// (u_x, u_y) = A_tt (t_x, t_y): tangential displacement difference \[m\] from the traction on the wheel \[Pa\].
    ///
    /// # Panics
    /// If a field does not have `grid().len()` elements.
    pub fn tangential(&self, tx: &[f64], ty: &[f64], ux: &mut [f64], uy: &mut [f64]) {
        let n = self.grid.len();
        assert!(
            tx.len() == n && ty.len() == n && ux.len() == n && uy.len() == n,
            "field lengths must equal grid.len()"
        );
        match &self.fft {
            None => {
                self.direct(1, tx, ux, false);
                self.direct(2, ty, ux, true);
                self.direct(2, tx, uy, false);
                self.direct(3, ty, uy, true);
            }
            Some(f) => self.with_scratch(f, |s| self.fft_tangential(f, s, tx, ty, ux, uy)),
        }
    }

    fn with_scratch(&self, f: &FftData, run: impl FnOnce(&mut Scratch)) {
        match f.scratch.try_lock() {
            Ok(mut s) => run(&mut s),
            Err(_) => {
                let (px, py) = self.fft_len();
                let m = px * py;
                let mut s = Scratch {
                    a: vec![Complex::default(); m],
                    b: vec![Complex::default(); m],
                    fft: vec![Complex::default(); f.scratch_len],
                };
                run(&mut s)
            }
        }
    }

    /// The stored kernel of `component` at offset (di, dj), |di| < nx,
    /// |dj| < ny: [`Influence::coefficient`] up to rounding, by lookup.
    pub(crate) fn kernel(&self, component: Component, di: isize, dj: isize) -> f64 {
        let (nx, ny) = (self.grid.nx as isize, self.grid.ny as isize);
        let c = match component {
            Component::Normal => 0,
            Component::Xx => 1,
            Component::Xy => 2,
            Component::Yy => 3,
        };
        self.kernels[c][((di + nx - 1) + (2 * nx - 1) * (dj + ny - 1)) as usize]
    }

    /// u += d · (column `k` of A_nn): the normal displacement of a pressure
    /// d \[Pa\] on element k alone, by the stored Toeplitz kernel (O(n)).
    pub(crate) fn add_normal_column(&self, k: usize, d: f64, u: &mut [f64]) {
        let (nx, ny) = (self.grid.nx, self.grid.ny);
        let (ik, jk) = (k % nx, k / nx);
        let kx = 2 * nx - 1;
        let kernel = &self.kernels[0];
        for j in 0..ny {
            // offset (i − ik, j − jk) at (i − ik + nx − 1) + kx (j − jk + ny − 1)
            let row = &kernel[kx * (j + ny - 1 - jk) + nx - 1 - ik..][..nx];
            for (uk, c) in u[nx * j..nx * (j + 1)].iter_mut().zip(row) {
                *uk += d * c;
            }
        }
    }

    /// Transform lengths (px, py) of the circulant embedding.
    fn fft_len(&self) -> (usize, usize) {
        self.fft.as_ref().map_or((0, 0), |f| (f.fwd_x.len(), f.fwd_y.len()))
    }

    /// out (+)= K_c · v by the double loop.
    fn direct(&self, c: usize, v: &[f64], out: &mut [f64], add: bool) {
        let (nx, ny) = (self.grid.nx, self.grid.ny);
        let kx = 2 * nx - 1;
        let k = &self.kernels[c];
        for j in 0..ny {
            for i in 0..nx {
                let mut s = 0.0;
                for jj in 0..ny {
                    // offset (i − ii, j − jj) at (i − ii + nx − 1) + kx (j − jj + ny − 1)
                    let row = &k[kx * (j + ny - 1 - jj) + i..][..nx];
                    let vrow = &v[nx * jj..][..nx];
                    // row[nx − 1 − ii] pairs with vrow[ii]
                    s += row.iter().rev().zip(vrow).map(|(a, b)| a * b).sum::<f64>();
                }
                let o = &mut out[i + nx * j];
                *o = if add { *o + s } else { s };
            }
        }
    }

    /// Forward 2-D transform of the zero-padded field already in `s.a`
    /// (rows j < ny filled); leaves the spectrum in `s.b` (transposed).
    fn forward(&self, f: &FftData, s: &mut Scratch) {
        let (px, py, ny) = (self.fft_len().0, self.fft_len().1, self.grid.ny);
        f.fwd_x.process_with_scratch(&mut s.a[..px * ny], &mut s.fft);
        transpose(&s.a, &mut s.b, px, py, ny);
        f.fwd_y.process_with_scratch(&mut s.b, &mut s.fft);
    }

    /// Inverse 2-D transform of the (transposed) spectrum in `s.a`; leaves
    /// rows j < ny of the field in `s.b`.
    fn inverse(&self, f: &FftData, s: &mut Scratch) {
        let (px, py, ny) = (self.fft_len().0, self.fft_len().1, self.grid.ny);
        f.inv_y.process_with_scratch(&mut s.a, &mut s.fft);
        transpose_back(&s.a, &mut s.b, px, py, ny);
        f.inv_x.process_with_scratch(&mut s.b[..px * ny], &mut s.fft);
    }

    fn load(&self, s: &mut Scratch, re: &[f64], im: Option<&[f64]>) {
        let (nx, ny, px) = (self.grid.nx, self.grid.ny, self.fft_len().0);
        for j in 0..ny {
            let row = &mut s.a[px * j..px * (j + 1)];
            for (i, z) in row[..nx].iter_mut().enumerate() {
                let k = i + nx * j;
                *z = Complex::new(re[k], im.map_or(0.0, |v| v[k]));
            }
            row[nx..].iter_mut().for_each(|z| *z = Complex::default());
        }
    }

    /// u = K_n * p for real p: real-input transform along x by the
    /// half-length complex FFT (even and odd samples packed as re + i im),
    /// so only px/2 + 1 columns are transformed along y.
    fn fft_normal(&self, f: &FftData, s: &mut Scratch, p: &[f64], un: &mut [f64]) {
        let (nx, ny) = (self.grid.nx, self.grid.ny);
        let (px, py) = self.fft_len();
        let m = px / 2;
        let tw = &f.twiddles;
        // rows j < ny: z[q] = p[2q] + i p[2q + 1], zero-padded
        for j in 0..ny {
            let row = &mut s.a[m * j..m * (j + 1)];
            for (q, z) in row.iter_mut().enumerate() {
                let v = |i: usize| if i < nx { p[i + nx * j] } else { 0.0 };
                *z = Complex::new(v(2 * q), v(2 * q + 1));
            }
        }
        f.fwd_half.process_with_scratch(&mut s.a[..m * ny], &mut s.fft);
        // X[k] = E[k] + W^k O[k], E = (Z[k] + conj Z[m−k])/2, O = −i (Z[k] − conj Z[m−k])/2; transposed into b
        let i_unit = Complex::new(0.0, 1.0);
        for (k, w) in tw.iter().enumerate() {
            let col = &mut s.b[py * k..py * (k + 1)];
            for (j, c) in col[..ny].iter_mut().enumerate() {
                let z = s.a[m * j + k % m];
                let zc = s.a[m * j + (m - k) % m].conj();
                *c = 0.5 * (z + zc) - 0.5 * i_unit * w * (z - zc);
            }
            col[ny..].iter_mut().for_each(|z| *z = Complex::default());
        }
        let cols = &mut s.b[..py * (m + 1)];
        f.fwd_y.process_with_scratch(cols, &mut s.fft);
        // the half-length inverse along x returns half of the full one: factor 2
        for (c, k) in cols.iter_mut().zip(&f.spectra[0]) {
            *c *= 2.0 * k;
        }
        f.inv_y.process_with_scratch(cols, &mut s.fft);
        // Z[k] = E[k] + i O[k], E = (X[k] + conj X[m−k])/2, O = (X[k] − conj X[m−k]) W^−k / 2
        for j in 0..ny {
            for (k, (z, w)) in s.a[m * j..m * (j + 1)].iter_mut().zip(tw).enumerate() {
                let x = s.b[j + py * k];
                let xc = s.b[j + py * (m - k)].conj();
                *z = 0.5 * (x + xc) + 0.5 * i_unit * w.conj() * (x - xc);
            }
        }
        f.inv_half.process_with_scratch(&mut s.a[..m * ny], &mut s.fft);
        for j in 0..ny {
            let out = &mut un[nx * j..nx * (j + 1)];
            for (i, u) in out.iter_mut().enumerate() {
                let z = s.a[m * j + i / 2];
                *u = if i % 2 == 0 { z.re } else { z.im };
            }
        }
    }

    fn fft_tangential(&self, f: &FftData, s: &mut Scratch, tx: &[f64], ty: &[f64], ux: &mut [f64], uy: &mut [f64]) {
        // Z = F(t_x + i t_y); with real spectra K:
        // F(u_x + i u_y) = Z(k) (Kxx + Kyy)/2 + conj Z(−k) [(Kxx − Kyy)/2 + i Kxy]
        self.load(s, tx, Some(ty));
        self.forward(f, s);
        let (px, py) = self.fft_len();
        let [_, kxx, kxy, kyy] = &f.spectra;
        for kx in 0..px {
            let mx = (px - kx) % px;
            for ky in 0..py {
                let my = (py - ky) % py;
                let k = ky + py * kx;
                let z = s.b[k];
                let zm = s.b[my + py * mx].conj();
                let even = 0.5 * (kxx[k] + kyy[k]);
                let odd = Complex::new(0.5 * (kxx[k] - kyy[k]), kxy[k]);
                s.a[k] = z * even + zm * odd;
            }
        }
        self.inverse(f, s);
        let (nx, ny) = (self.grid.nx, self.grid.ny);
        for j in 0..ny {
            for i in 0..nx {
                let z = s.b[i + px * j];
                ux[i + nx * j] = z.re;
                uy[i + nx * j] = z.im;
            }
        }
    }
}

/// The transform length for n elements: the smallest 2^a 3^b 5^c ≥ 2n − 1
/// (room for offsets −(n−1) … n−1 without wrap-around; smooth lengths keep
/// `rustfft` on its fast radix algorithms), even if `even` (for the
/// half-length real transform).
fn fft_size(n: usize, even: bool) -> usize {
    let smooth = |mut c: usize| {
        for f in [2, 3, 5] {
            while c.is_multiple_of(f) {
                c /= f;
            }
        }
        c == 1
    };
    (2 * n - 1..)
        .find(|&c| smooth(c) && (!even || c % 2 == 0))
        .unwrap_or(2 * n)
}

/// `dst[j + py i] = src[i + px j]` for rows j < rows (the rest of dst 0).
fn transpose(src: &[Complex<f64>], dst: &mut [Complex<f64>], px: usize, py: usize, rows: usize) {
    for i in 0..px {
        let col = &mut dst[py * i..py * (i + 1)];
        for j in 0..rows {
            col[j] = src[i + px * j];
        }
        col[rows..].iter_mut().for_each(|z| *z = Complex::default());
    }
}

/// `dst[i + px j] = src[j + py i]` for rows j < rows.
fn transpose_back(src: &[Complex<f64>], dst: &mut [Complex<f64>], px: usize, py: usize, rows: usize) {
    for j in 0..rows {
        let row = &mut dst[px * j..px * (j + 1)];
        for (i, r) in row.iter_mut().enumerate() {
            *r = src[j + py * i];
        }
    }
}
