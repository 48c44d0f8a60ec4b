//! Steinberg–Guinan strength and shear modulus (spec §3, seed (14)–(17); Steinberg,
//! Cochran & Guinan, J. Appl. Phys. 51, 1498 (1980); Steinberg, UCRL-MA-106439, 1996):
//!
//! ```text
//!   G = G0 [1 + A p η^(−1/3) − B (T − 300)]              η = ρ_S/ρ0
//!   Y = Y0 [1 + β (ε^p + ε_i)]^n · G/G0,   Y0 [1 + β(ε^p + ε_i)]^n ≤ Y_max
//!   T_m = T_m0 exp(2a (1 − 1/η)) η^(2(Γ0 − a − 1/3))       (Steinberg's melt law)
//!   T_m = T_m0 η^(−4/3) exp(2Γ0 (1 − 1/η))                  (the seed's (17), a choice)
//!   G = Y = 0 above T_m
//! ```
//!
//! (The seed's `(ρ0/ρ_S)³` is an OCR loss of the `1/3`; spec §3.) Units: G0, Y0, Y_max
//! in Pa; A in Pa⁻¹ (tables give Mbar⁻¹: 1 Mbar⁻¹ = 10⁻¹¹ Pa⁻¹); B in K⁻¹; T in K.

use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MeltLaw {
    /// Steinberg's modified Lindemann law.
    Steinberg,
    /// The seed's (17).
    Seed,
}

/// (Unknown keys are refused by the scenario reader, which names them.)
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SteinbergGuinan {
    /// Shear modulus at the reference state (Pa).
    pub shear_modulus: f64,
    /// Yield stress at zero plastic strain (Pa).
    pub yield_stress: f64,
    /// Largest work-hardened yield stress (Pa).
    pub max_yield_stress: f64,
    /// Work-hardening coefficient β and exponent n; initial plastic strain ε_i.
    pub beta: f64,
    pub n: f64,
    #[serde(default)]
    pub initial_plastic_strain: f64,
    /// Pressure coefficient A of the modulus (Pa⁻¹).
    pub pressure_coefficient: f64,
    /// Temperature coefficient B of the modulus (K⁻¹).
    pub temperature_coefficient: f64,
    /// Melting temperature at the reference density (K).
    pub melt_temperature: f64,
    /// Γ0 and a of the melt law.
    pub gamma0: f64,
    pub melt_a: f64,
    #[serde(default = "default_melt_law")]
    pub melt_law: MeltLaw,
}

fn default_melt_law() -> MeltLaw {
    MeltLaw::Steinberg
}

impl SteinbergGuinan {
    /// Melting temperature (K) at compression `eta = ρ_S/ρ0`.
    pub fn melt(&self, eta: f64) -> f64 {
        match self.melt_law {
            MeltLaw::Steinberg => {
                self.melt_temperature
                    * (2.0 * self.melt_a * (1.0 - 1.0 / eta)).exp()
                    * eta.powf(2.0 * (self.gamma0 - self.melt_a - 1.0 / 3.0))
            }
            MeltLaw::Seed => {
                self.melt_temperature * eta.powf(-4.0 / 3.0) * (2.0 * self.gamma0 * (1.0 - 1.0 / eta)).exp()
            }
        }
    }

    /// The factor `G/G0 = 1 + A p η^(−1/3) − B (T − 300)`, zero above melt and never negative.
    fn modulus_factor(&self, eta: f64, p: f64, t: f64) -> f64 {
        if t >= self.melt(eta) {
            return 0.0;
        }
        (1.0 + self.pressure_coefficient * p * eta.powf(-1.0 / 3.0) - self.temperature_coefficient * (t - 300.0))
            .max(0.0)
    }

    /// Shear modulus (Pa) at compression η, pressure p (Pa), temperature T (K).
    pub fn shear(&self, eta: f64, p: f64, t: f64) -> f64 {
        self.shear_modulus * self.modulus_factor(eta, p, t)
    }

    /// Yield stress (Pa) at compression η, pressure p, temperature T and equivalent
    /// plastic strain ε^p.
    pub fn yield_stress_at(&self, eta: f64, p: f64, t: f64, eps_p: f64) -> f64 {
        let hardened = (self.yield_stress * (1.0 + self.beta * (eps_p + self.initial_plastic_strain)).powf(self.n))
            .min(self.max_yield_stress);
        hardened * self.modulus_factor(eta, p, t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// OFHC copper, Steinberg (1996) as in `shared/data/materials.md`.
    pub(crate) fn copper() -> SteinbergGuinan {
        SteinbergGuinan {
            shear_modulus: 47.7e9,
            yield_stress: 0.12e9,
            max_yield_stress: 0.64e9,
            beta: 36.0,
            n: 0.45,
            initial_plastic_strain: 0.0,
            pressure_coefficient: 2.83e-11,
            temperature_coefficient: 3.77e-4,
            melt_temperature: 1790.0,
            gamma0: 2.02,
            melt_a: 1.5,
            melt_law: MeltLaw::Steinberg,
        }
    }

    #[test]
    fn reference_state_gives_the_tabulated_values() {
        let cu = copper();
        assert_eq!(cu.shear(1.0, 0.0, 300.0), 47.7e9);
        assert_eq!(cu.yield_stress_at(1.0, 0.0, 300.0, 0.0), 0.12e9);
        assert_eq!(cu.melt(1.0), 1790.0);
    }

    #[test]
    fn hardening_saturates_and_pressure_stiffens() {
        let cu = copper();
        // Y0 (1 + 36 ε)^0.45 reaches Y_max = 0.64 GPa at ε = ((0.64/0.12)^(1/0.45) − 1)/36 ≈ 1.14.
        assert!((cu.yield_stress_at(1.0, 0.0, 300.0, 0.5) - 0.12e9 * 19.0f64.powf(0.45)).abs() < 1.0);
        assert_eq!(cu.yield_stress_at(1.0, 0.0, 300.0, 5.0), 0.64e9);
        // 10 GPa at η = 1.1: G/G0 = 1 + 2.83e-11 · 1e10 · 1.1^(−1/3).
        let f = 1.0 + 0.283 * 1.1f64.powf(-1.0 / 3.0);
        assert!((cu.shear(1.1, 1e10, 300.0) / 47.7e9 - f).abs() < 1e-12);
    }

    #[test]
    fn melting_removes_strength_and_rises_with_compression() {
        let cu = copper();
        assert!(cu.melt(1.2) > cu.melt(1.0));
        assert_eq!(cu.shear(1.0, 0.0, 1800.0), 0.0);
        assert_eq!(cu.yield_stress_at(1.0, 0.0, 1800.0, 0.1), 0.0);
        let seed = SteinbergGuinan { melt_law: MeltLaw::Seed, ..cu };
        assert_eq!(seed.melt(1.0), 1790.0);
        assert!(seed.melt(1.2) > seed.melt(1.0));
    }
}
