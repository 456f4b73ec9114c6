//! Isotropic linear elasticity and its 6 × 6 constitutive matrix.
//!
//! # Voigt order
//!
//! Stresses and strains are 6-vectors in the order **xx, yy, zz, yz, xz, xy**
//! with *engineering* shear strains γᵢⱼ = 2 εᵢⱼ, so that σ = D ε and the strain
//! energy density is ½ εᵀ D ε. With λ = E ν / ((1 + ν)(1 − 2ν)) and
//! μ = G = E / (2 (1 + ν)) (Bathe, *Finite Element Procedures*, table 4.3;
//! Zienkiewicz & Taylor vol. 1, §6.2):
//!
//! ```text
//!     ⎡λ+2μ  λ    λ            ⎤
//!     ⎢ λ   λ+2μ  λ            ⎥
//! D = ⎢ λ    λ   λ+2μ          ⎥
//!     ⎢               μ        ⎥
//!     ⎢                  μ     ⎥
//!     ⎣                     μ  ⎦
//! ```

use crate::error::FemError;

/// A homogeneous, isotropic, linear elastic material.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Isotropic {
    /// Young's modulus E \[Pa\], > 0
    pub youngs_modulus: f64,
    /// Poisson's ratio ν \[-\], −1 < ν < 0.5
    pub poisson_ratio: f64,
}

impl Default for Isotropic {
    /// Steel as in the thesis (Moas 1987, §4.1): E = 30e6 psi = 206.84 GPa,
    /// ν = 0.3.
    fn default() -> Self {
        Isotropic::from(wheelrail_core::material::Material::steel_thesis())
    }
}

impl From<wheelrail_core::material::Material> for Isotropic {
    fn from(m: wheelrail_core::material::Material) -> Self {
        Isotropic {
            youngs_modulus: m.youngs_modulus,
            poisson_ratio: m.poisson_ratio,
        }
    }
}

impl Isotropic {
    /// A validated material.
    ///
    /// # Errors
    /// [`FemError::InvalidMaterial`] unless E > 0 (finite) and −1 < ν < 0.5.
    pub fn new(youngs_modulus: f64, poisson_ratio: f64) -> Result<Self, FemError> {
        let m = Isotropic {
            youngs_modulus,
            poisson_ratio,
        };
        m.validate()?;
        Ok(m)
    }

    /// Checks E > 0 (finite) and −1 < ν < 0.5 (D is singular at ν = 0.5).
    ///
    /// # Errors
    /// [`FemError::InvalidMaterial`] with the given values.
    pub fn validate(&self) -> Result<(), FemError> {
        let (e, nu) = (self.youngs_modulus, self.poisson_ratio);
        if e > 0.0 && e.is_finite() && nu > -1.0 && nu < 0.5 {
            Ok(())
        } else {
            Err(FemError::InvalidMaterial {
                youngs_modulus: e,
                poisson_ratio: nu,
            })
        }
    }

    /// Lamé's constants (λ, μ) \[Pa\].
    pub fn lame(&self) -> (f64, f64) {
        let (e, nu) = (self.youngs_modulus, self.poisson_ratio);
        (e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)), e / (2.0 * (1.0 + nu)))
    }

    /// The constitutive matrix D \[Pa\] in the module's Voigt order.
    pub fn d_matrix(&self) -> [[f64; 6]; 6] {
        let (l, m) = self.lame();
        let mut d = [[0.0; 6]; 6];
        for i in 0..3 {
            for j in 0..3 {
                d[i][j] = l;
            }
            d[i][i] = l + 2.0 * m;
            d[i + 3][i + 3] = m;
        }
        d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_is_the_thesis_steel() {
        let m = Isotropic::default();
        // 30e6 lbf/in² = 30e6 × 4.448 221 615 260 5 N / (0.0254 m)² = 206.843 GPa
        assert!((m.youngs_modulus / 206.842_718_8e9 - 1.0).abs() < 1e-9);
        assert_eq!(m.poisson_ratio, 0.3);
    }

    #[test]
    fn uniaxial_stress_gives_young_and_poisson() {
        // invert D on σ = (1, 0, 0, 0, 0, 0): ε_xx = 1/E, ε_yy = ε_zz = −ν/E
        let m = Isotropic::new(2.0e11, 0.25).unwrap();
        let d = m.d_matrix();
        let e = 1.0 / m.youngs_modulus;
        let eps = [e, -0.25 * e, -0.25 * e];
        for (i, row) in d.iter().take(3).enumerate() {
            let s: f64 = (0..3).map(|j| row[j] * eps[j]).sum();
            let expect = if i == 0 { 1.0 } else { 0.0 };
            assert!((s - expect).abs() < 1e-12);
        }
        // engineering shear: τ = G γ
        assert!((d[5][5] - 2.0e11 / 2.5).abs() < 1e-3);
    }

    #[test]
    fn invalid_values_are_refused() {
        for (e, nu) in [
            (0.0, 0.3),
            (-1.0, 0.3),
            (1.0, 0.5),
            (1.0, -1.0),
            (f64::NAN, 0.3),
            (f64::INFINITY, 0.3),
        ] {
            assert!(
                matches!(Isotropic::new(e, nu), Err(FemError::InvalidMaterial { .. })),
                "{e} {nu}"
            );
        }
    }
}
