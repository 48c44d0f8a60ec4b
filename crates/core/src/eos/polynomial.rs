//! Polynomial EOS of the seed, (12)–(13) (spec §3), for liners and casings:
//!
//! ```text
//!   x = 1 − ρ0/ρ_S,   p = k1 x + k2 x² + k3 x³ + γ0 ρ0 E,   k2 = 0 if x < 0
//! ```
//!
//! From a linear `U_s = c0 + s u_p` Hugoniot, `k1 = ρ0 c0²`, `k2 = 2 s ρ0 c0²`,
//! `k3 = 3 s² ρ0 c0²` (the series of `ρ0 c0² x/(1 − s x)²`; `shared/data/materials.md`).
//! Sound speed from `c² = ∂p/∂ρ|_E + (p/ρ²) ∂p/∂E|_ρ`.
//!
//! Units: k1..k3 in Pa; ρ, ρ0 in kg/m³; γ0 dimensionless; E in J/kg; p in Pa.

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coefficients {
    pub rho0: f64,
    pub k1: f64,
    pub k2: f64,
    pub k3: f64,
    pub gamma0: f64,
}

impl Coefficients {
    fn cold(&self, rho: f64) -> (f64, f64) {
        let x = 1.0 - self.rho0 / rho;
        let k2 = if x < 0.0 { 0.0 } else { self.k2 };
        let p = x * (self.k1 + x * (k2 + x * self.k3));
        let dpdx = self.k1 + x * (2.0 * k2 + 3.0 * x * self.k3);
        (p, dpdx * self.rho0 / (rho * rho))
    }

    pub fn pressure(&self, rho: f64, e: f64) -> f64 {
        self.cold(rho).0 + self.gamma0 * self.rho0 * e
    }

    pub fn sound_speed(&self, rho: f64, e: f64) -> f64 {
        let (pc, dpdrho) = self.cold(rho);
        let p = pc + self.gamma0 * self.rho0 * e;
        (dpdrho + p / (rho * rho) * self.gamma0 * self.rho0).max(0.0).sqrt()
    }

    pub fn energy(&self, rho: f64, p: f64) -> f64 {
        (p - self.cold(rho).0) / (self.gamma0 * self.rho0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn copper_series_is_the_hugoniot_to_third_order() {
        // The series agrees with ρ0 c0² x/(1 − s x)² to O(x⁴) and is 8 % low at x = 0.2
        // (materials.md: 51.6 vs 56.2 GPa).
        let (rho0, c0, s) = (8930.0, 3940.0, 1.489);
        let k = rho0 * c0 * c0;
        let eos = Coefficients { rho0, k1: k, k2: 2.0 * s * k, k3: 3.0 * s * s * k, gamma0: 2.02 };
        let at = |x: f64| eos.pressure(rho0 / (1.0 - x), 0.0);
        let series = |x: f64| k * x / (1.0 - s * x).powi(2);
        // The first term left out is 4 s³ x⁴: a relative remainder of 4 s³ x³.
        let x = 1e-3;
        assert!((at(x) / series(x) - 1.0).abs() < 1.01 * 4.0 * s.powi(3) * x.powi(3));
        assert!((at(0.2) / 1e9 - 51.6).abs() < 0.1 && (series(0.2) / 1e9 - 56.2).abs() < 0.1);
        assert!((eos.sound_speed(rho0, 0.0) - c0).abs() < 1e-9);
        // k2 drops out in tension.
        assert!((eos.pressure(rho0 / 1.01, 0.0) - (k * (1.0 - 1.01) + eos.k3 * (1.0 - 1.01f64).powi(3))).abs() < 1.0);
    }
}
