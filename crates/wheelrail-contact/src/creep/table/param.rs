//! The table's coordinates: a creepage, made dimensionless, as a magnitude
//! and a direction.
//!
//! With c = √(ab), the exact theory's forces on a Hertz ellipse depend on
//! size, load, modulus and μ only through the normalised creepages
//! (Kalker 1990 §2.1; the slip equation divided by μN/(G c²)):
//!
//! ```text
//! υx = G c² ξ / (μN)     υy = G c² η / (μN)     υφ = G c³ φ / (μN)        (T1)
//! fx = Fx / (μN)         fy = Fy / (μN)         mz = Mz / (μN c)
//! ```
//!
//! so f = f(a/b, ν, υ). In the linear limit f = M υ with M the creep
//! matrix of the table's grid (Kalker's −C11, −C22, −C23 and C33 in the
//! convention of [`crate::creep`]). The creepage is scaled so that the
//! directions saturate alike and the features of the full-slip regime are
//! not crowded into a few degrees of direction:
//!
//! ```text
//! v = (κ υx, κ υy, max(√(κ K33), K23) υφ)   κ = (K11 + K22)/2,  Kij = −Mij  (T2)
//! ```
//!
//! κ puts the knee of pure creepage at |v| ≈ 3 (below: in full slip the
//! force direction is the slip direction, so ξ and η are scaled alike).
//! For spin three scales compete: the spin moment saturates at K33 υφ ≈
//! m_fs (the full-slip spin moment, [`spin_scale`]), the full-slip regime
//! depends on the slip ratio m_fs υφ/υx (the spin's slip over the patch
//! against the creepage), and on long patches (a ≫ b) the lateral force
//! from spin, K23 υφ, saturates first. The geometric mean of the first two,
//! √(κ K33), or K23 where that is larger, is used. Measured on test tables
//! at the same node counts (largest error at 300 random points off the
//! grid): FASTSIM 10 × 10 on 19⁴ nodes, K33/m_fs alone 11.6 %, κ m_fs alone
//! 5.6 %, √(κ K33) 3.3 %; the exact theory on 16 × 16 elements and 13⁴
//! nodes, √(κ K33) 12.0 % (95 % within 1.3 %), with K23 as above 3.5 %
//! (95 % within 0.9 %). The magnitude and direction are
//!
//! ```text
//! s = r / (r + R_K),  r = |v|       s ∈ [0, 1): 0 no creep, 1 full slip    (T3)
//! θ = acos(v_x / r) ∈ [0, π]        ψ = atan2(v_y, v_φ) ∈ [0, π]
//! ```
//!
//! R_K = 3 puts the Vermeulen–Johnson knee (full slip at |v| = 3 without
//! spin) at s = 1/2. The only symmetry of rolling contact used is the
//! mirror in the x–z plane, (υy, υφ) → −(υy, υφ) maps (fx, fy, mz) →
//! (fx, −fy, −mz) ([`crate::creep`]): a creepage with υy < 0 (or υy = 0 and
//! υφ < 0) is mirrored first, so v_y ≥ 0 and ψ ∈ [0, π]. There is no
//! symmetry in ξ alone (rolling is not reversible: with spin, Fx(−ξ) ≠
//! −Fx(ξ) in the exact theory), so θ covers [0, π].
//!
//! The tabulated value is h = f / s, smooth in s on [0, 1]: h(0) = R_K M
//! (d/L) is the linear theory (d the direction, d/L elementwise), h(1) the
//! full-slip force of the direction.

use std::f64::consts::PI;

/// R_K of (T3): the scaled creepage magnitude put at s = 1/2.
pub const KNEE: f64 = 3.0;

/// m_fs of (T2): the full-slip spin moment of pure spin on a Hertz ellipse
/// of axis ratio a/b = `ratio`, divided by μN c [-] (3π/16 for a circle).
/// The perimeter by the trapezoidal rule, exact to round-off for this
/// smooth periodic integrand with 256 points.
pub fn spin_scale(ratio: f64) -> f64 {
    // a = √ratio, b = 1/√ratio: c = 1
    let (a, b) = (ratio.sqrt(), 1.0 / ratio.sqrt());
    let n = 256;
    let h = 2.0 * PI / n as f64;
    let perimeter: f64 = (0..n)
        .map(|k| {
            let (st, ct) = (k as f64 * h).sin_cos();
            (a * a * ct * ct + b * b * st * st).sqrt()
        })
        .sum::<f64>()
        * h;
    3.0 * perimeter / 32.0
}

/// The scaling L of (T2) from the linear creep matrix M (rows fx, fy, mz;
/// columns υx, υy, υφ).
pub fn scaling(m: [[f64; 3]; 3], _ratio: f64) -> [f64; 3] {
    let k = 0.5 * (-m[0][0] - m[1][1]);
    [k, k, (k * -m[2][2]).sqrt().max(-m[1][2])]
}

/// The normalised creepage υ of (T1) [-].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Normalised {
    /// υx = G c² ξ/(μN)
    pub ux: f64,
    /// υy = G c² η/(μN)
    pub uy: f64,
    /// υφ = G c³ φ/(μN)
    pub uf: f64,
}

/// A point of the table's creepage space (T3), after the mirror.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Polar {
    /// s ∈ [0, 1] [-]
    pub s: f64,
    /// θ ∈ [0, π]: angle of v from the +υx axis
    pub theta: f64,
    /// ψ ∈ [0, π]: angle of (v_y, v_φ) from the +υφ axis
    pub psi: f64,
    /// +1, or −1 when the creepage was mirrored (fy and mz change sign)
    pub mirror: f64,
}

impl Polar {
    /// The coordinates of υ for the scales `l` of (T2) ([`scaling`]).
    /// υ = 0 gives s = 0 (θ = ψ = 0).
    pub fn of(u: Normalised, l: [f64; 3]) -> Polar {
        let mirror = if u.uy < 0.0 || (u.uy == 0.0 && u.uf < 0.0) {
            -1.0
        } else {
            1.0
        };
        let v = [l[0] * u.ux, l[1] * u.uy * mirror, l[2] * u.uf * mirror];
        // the magnitude without overflow or underflow of the squares
        let big = v.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        if big == 0.0 || !big.is_finite() {
            return Polar {
                s: if big == 0.0 { 0.0 } else { 1.0 },
                theta: 0.0,
                psi: 0.0,
                mirror,
            };
        }
        let w = v.map(|x| x / big);
        let rw = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
        let r = big * rw;
        Polar {
            s: r / (r + KNEE),
            theta: (w[0] / rw).clamp(-1.0, 1.0).acos(),
            psi: w[1].atan2(w[2]).clamp(0.0, PI),
            mirror,
        }
    }

    /// The unit direction d = v/|v| of (θ, ψ).
    pub fn direction(theta: f64, psi: f64) -> [f64; 3] {
        // the poles exactly on the υx axis (sin π is 1.2e-16, not 0)
        let (st, ct) = if theta >= PI { (0.0, -1.0) } else { theta.sin_cos() };
        let (sp, cp) = psi.sin_cos();
        [ct, st * sp, st * cp]
    }

    /// The normalised creepage of (s, θ, ψ) for the scaling `l`, s < 1
    /// (not mirrored).
    pub fn creepage(s: f64, theta: f64, psi: f64, l: [f64; 3]) -> Normalised {
        let r = KNEE * s / (1.0 - s);
        let d = Self::direction(theta, psi);
        Normalised {
            ux: r * d[0] / l[0],
            uy: r * d[1] / l[1],
            uf: r * d[2] / l[2],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// m_fs is 3π/16 for a circle and 3·4a E(e)/32 for an ellipse: a/b = 4
    /// (a = 2, b = 1/2, e² = 15/16), E(15/16) = 1.0672… (Abramowitz & Stegun
    /// 17.3; ellip's comp_ellint_2 as the second method).
    #[test]
    fn spin_scale_is_the_hertz_full_slip_moment() {
        assert!((spin_scale(1.0) - 3.0 * PI / 16.0).abs() < 1e-14);
        let e = ellip::ellipe(15.0 / 16.0).unwrap();
        assert!((spin_scale(4.0) - 3.0 * 4.0 * 2.0 * e / 32.0).abs() < 1e-12);
        assert!((spin_scale(0.25) - spin_scale(4.0)).abs() < 1e-12);
    }

    /// (T3) and its inverse are one another's inverse, and the mirror maps
    /// (υy, υφ) → −(υy, υφ) onto the same point.
    #[test]
    fn coordinates_round_trip_and_mirror() {
        let l = [3.8, 3.2, 1.4];
        for &(s, t, p) in &[(0.3, 0.4, 1.0), (0.9, 2.5, 0.1), (0.01, 1.0, 3.0)] {
            let u = Polar::creepage(s, t, p, l);
            let q = Polar::of(u, l);
            assert!((q.s - s).abs() < 1e-14 && (q.theta - t).abs() < 1e-12 && (q.psi - p).abs() < 1e-12);
            assert_eq!(q.mirror, 1.0);
            let m = Polar::of(
                Normalised {
                    ux: u.ux,
                    uy: -u.uy,
                    uf: -u.uf,
                },
                l,
            );
            assert_eq!(m.mirror, -1.0);
            assert!((m.s - s).abs() < 1e-14 && (m.theta - t).abs() < 1e-12 && (m.psi - p).abs() < 1e-12);
        }
        let zero = Polar::of(
            Normalised {
                ux: 0.0,
                uy: 0.0,
                uf: 0.0,
            },
            l,
        );
        assert_eq!(zero.s, 0.0);
        // magnitudes near the overflow limit stay finite
        let huge = Polar::of(
            Normalised {
                ux: 1e300,
                uy: 1e300,
                uf: 0.0,
            },
            l,
        );
        assert!(huge.s <= 1.0 && huge.theta.is_finite() && huge.psi.is_finite());
    }
}
