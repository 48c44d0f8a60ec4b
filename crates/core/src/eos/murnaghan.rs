//! Murnaghan EOS with a Grüneisen term, for the whole Earth (spec §4b, seed (51)–(53)):
//!
//! ```text
//!   p − p0 = (K0/K0') [(ρ/ρ0)^K0' − 1] + γ ρ (E − E0),    K0 = K00 + K0' p0
//! ```
//!
//! `ρ0, p0` are the undisturbed density and pressure, `γ` the Grüneisen parameter. In a
//! planet each particle has its own (its PREM density, hydrostatic pressure and
//! Grüneisen parameter at its original radius, [`crate::earth`]); a uniform body (the
//! impactor) uses the material's. The specific energy is counted from the undisturbed
//! state, `E0 = 0`: a body at rest is laid with `E = 0`. The seed's constants are
//! `K00 = 2.25×10¹¹ Pa`, `K0' = 3.35`.
//!
//! In expansion the cold part `p0 + (K0/K0')[(ρ/ρ0)^K0' − 1]` stops at zero: the
//! strengthless rock cavitates rather than pulls, and its vapour keeps the thermal
//! pressure `γ ρ E` (the seed's form pulls with up to `K0/K0' − p0`, 67 GPa for the
//! seed's constants, which left a 20 km/s impactor's vapour, at 10⁸ J/kg, at no
//! pressure at all).
//!
//! Sound speed from `c² = ∂p/∂ρ|_E + (p/ρ²) ∂p/∂E|_ρ`
//! `= (K0/ρ0)(ρ/ρ0)^(K0'−1) + γ E + γ p/ρ`; at rest the adiabatic modulus is `K0 + γ p0`.
//!
//! Units: K00, p0, p in Pa; ρ, ρ0 in kg/m³; K0', γ dimensionless; E in J/kg.

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Murnaghan {
    pub rho0: f64,
    pub p0: f64,
    pub k00: f64,
    pub k0_prime: f64,
    pub gamma: f64,
}

impl Murnaghan {
    /// The bulk modulus at the undisturbed state, `K0 = K00 + K0' p0` (Pa).
    pub fn k0(&self) -> f64 {
        self.k00 + self.k0_prime * self.p0
    }

    /// Pressure at energy `E0` (Pa) and its slope ∂p/∂ρ (m²/s²) at density `rho`; the
    /// pressure zero where the closed form would pull (the slope kept: a body laid at
    /// p0 = 0 keeps its sound speed when it swells a little).
    fn cold(&self, rho: f64) -> (f64, f64) {
        let (k0, n) = (self.k0(), self.k0_prime);
        let eta = rho / self.rho0;
        // (η^n − 1) as expm1(n ln η) keeps its digits near rest.
        let p = self.p0 + k0 / n * (n * eta.ln()).exp_m1();
        (p.max(0.0), k0 / self.rho0 * eta.powf(n - 1.0))
    }

    pub fn pressure(&self, rho: f64, e: f64) -> f64 {
        self.cold(rho).0 + self.gamma * rho * e
    }

    pub fn sound_speed(&self, rho: f64, e: f64) -> f64 {
        let (pc, dpdrho) = self.cold(rho);
        let p = pc + self.gamma * rho * e;
        (dpdrho + self.gamma * e + self.gamma * p / rho).max(0.0).sqrt()
    }

    pub fn energy(&self, rho: f64, p: f64) -> f64 {
        (p - self.cold(rho).0) / (self.gamma * rho)
    }

    /// The strong-shock slope of `U_s = c + s u_p` at small compression,
    /// `s = (1 + K')/4` with the EOS's own `K' = K0'`.
    pub fn shock_slope(&self) -> f64 {
        0.25 * (1.0 + self.k0_prime)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Earth's lower mantle at 100 GPa with the seed's constants.
    fn mantle() -> Murnaghan {
        Murnaghan { rho0: 5200.0, p0: 100e9, k00: 2.25e11, k0_prime: 3.35, gamma: 1.1 }
    }

    #[test]
    fn the_undisturbed_state_has_its_own_pressure_and_modulus() {
        let m = mantle();
        assert_eq!(m.pressure(m.rho0, 0.0), m.p0);
        // K = ρ ∂p/∂ρ|_E at rest is K0, by a centred difference.
        let d = 1e-6 * m.rho0;
        let k = m.rho0 * (m.pressure(m.rho0 + d, 0.0) - m.pressure(m.rho0 - d, 0.0)) / (2.0 * d);
        assert!((k / m.k0() - 1.0).abs() < 1e-8, "{k} vs {}", m.k0());
        assert_eq!(m.k0(), 2.25e11 + 3.35 * 100e9);
    }

    #[test]
    fn the_cold_curve_is_the_closed_form() {
        let m = mantle();
        for eta in [0.8, 1.0, 1.1, 1.5] {
            let rho = eta * m.rho0;
            let exact = m.p0 + m.k0() / m.k0_prime * (f64::powf(eta, m.k0_prime) - 1.0);
            assert!((m.pressure(rho, 0.0) - exact).abs() < 1e-12 * exact.abs().max(m.p0), "{eta}");
        }
    }

    #[test]
    fn expanded_vapour_keeps_its_thermal_pressure() {
        // At a tenth of ρ0 the closed form's cold part would be −(K0/K0') (1 − 0.1^K0')
        // + p0 < 0: it stops at zero, and p = γ ρ E, c² = (K0/ρ0) η^(K0'−1) + γ E + γ p/ρ.
        let m = Murnaghan { p0: 0.0, ..mantle() };
        let (rho, e) = (0.1 * m.rho0, 1.0e8);
        assert_eq!(m.pressure(rho, e), m.gamma * rho * e);
        let c2 = m.k0() / m.rho0 * f64::powf(0.1, m.k0_prime - 1.0) + m.gamma * e + m.gamma * m.pressure(rho, e) / rho;
        assert!((m.sound_speed(rho, e).powi(2) / c2 - 1.0).abs() < 1e-12);
        assert!((m.energy(rho, m.pressure(rho, e)) / e - 1.0).abs() < 1e-12);
        // Just below rest it still follows the closed form (tension is the thermal's to
        // balance, down to where the cold part reaches zero).
        let mantle = mantle();
        let eta: f64 = 0.95;
        let exact = mantle.p0 + mantle.k0() / mantle.k0_prime * (eta.powf(mantle.k0_prime) - 1.0);
        assert!((mantle.pressure(eta * mantle.rho0, 0.0) / exact - 1.0).abs() < 1e-12);
    }

    #[test]
    fn energy_inverts_pressure_and_sound_speed_is_the_isentropic_slope() {
        let m = mantle();
        let (rho, e) = (1.2 * m.rho0, 3e5);
        let p = m.pressure(rho, e);
        assert!((m.energy(rho, p) - e).abs() < 1e-6 * e);
        // Along an isentrope dE = p dρ/ρ², so c² = dp/dρ there.
        let d = 1e-5 * rho;
        let step = |s: f64| {
            let r = rho + s * d;
            m.pressure(r, e + s * p * d / (rho * rho))
        };
        let c2 = (step(1.0) - step(-1.0)) / (2.0 * d);
        let c = m.sound_speed(rho, e);
        assert!((c * c / c2 - 1.0).abs() < 1e-6, "{} vs {c2}", c * c);
    }
}
