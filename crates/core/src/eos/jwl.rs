//! Jones–Wilkins–Lee EOS of detonation products (spec §2, seed (32); Lee, Hornig &
//! Kury, UCRL-50422, 1968; parameters from Dobratz & Crawford, UCRL-52997, 1985):
//!
//! ```text
//!   V = ρ0/ρ
//!   p = A (1 − ω/(R1 V)) e^(−R1 V) + B (1 − ω/(R2 V)) e^(−R2 V) + ω ρ E
//! ```
//!
//! with E the specific internal energy (the handbook's energy per initial volume is
//! `ρ0 E`). The sound speed follows from `c² = ∂p/∂ρ|_E + (p/ρ²) ∂p/∂E|_ρ`, with
//! `∂p/∂E = ωρ` and `∂p/∂ρ|_E = −(V/ρ) ∂p/∂V|_E`.
//!
//! Units: ρ, ρ0 in kg/m³; A, B in Pa; R1, R2, ω dimensionless; E in J/kg; p in Pa.

/// The parameters of one explosive's products.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Jwl {
    pub rho0: f64,
    pub a: f64,
    pub b: f64,
    pub r1: f64,
    pub r2: f64,
    pub omega: f64,
}

impl Jwl {
    /// The two exponential terms at relative volume `v` and their derivative in v.
    fn exponentials(&self, v: f64) -> (f64, f64) {
        let term = |k: f64, r: f64| {
            let x = (-r * v).exp();
            (k * (1.0 - self.omega / (r * v)) * x, k * x * (self.omega / (r * v * v) - r + self.omega / v))
        };
        let (f1, d1) = term(self.a, self.r1);
        let (f2, d2) = term(self.b, self.r2);
        (f1 + f2, d1 + d2)
    }

    pub fn pressure(&self, rho: f64, e: f64) -> f64 {
        self.exponentials(self.rho0 / rho).0 + self.omega * rho * e
    }

    pub fn sound_speed(&self, rho: f64, e: f64) -> f64 {
        let v = self.rho0 / rho;
        let (f, df) = self.exponentials(v);
        let p = f + self.omega * rho * e;
        let c2 = -v / rho * df + self.omega * e + p * self.omega / rho;
        c2.max(0.0).sqrt()
    }

    /// The energy that gives pressure `p` at `rho`.
    pub fn energy(&self, rho: f64, p: f64) -> f64 {
        (p - self.exponentials(self.rho0 / rho).0) / (self.omega * rho)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// TNT of UCRL-52997.
    const TNT: Jwl = Jwl { rho0: 1630.0, a: 371.2e9, b: 3.231e9, r1: 4.15, r2: 0.95, omega: 0.30 };

    #[test]
    fn energy_inverts_pressure() {
        for (rho, e) in [(2200.0, 4e6), (1630.0, 4.3e6), (300.0, 1e6)] {
            let p = TNT.pressure(rho, e);
            assert!((TNT.energy(rho, p) / e - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn sound_speed_is_the_isentropic_derivative() {
        // Along an isentrope dE = −p dV/ρ0: c² = dp/dρ there, by finite differences.
        let (rho, e) = (2200.0, 5e6);
        let d = 1e-4 * rho;
        let p0 = TNT.pressure(rho, e);
        let up = TNT.pressure(rho + d, e + p0 / (rho * rho) * d);
        let down = TNT.pressure(rho - d, e - p0 / (rho * rho) * d);
        let c2 = (up - down) / (2.0 * d);
        assert!((TNT.sound_speed(rho, e) / c2.sqrt() - 1.0).abs() < 1e-6);
    }

    #[test]
    fn its_energy_floor_is_where_the_pressure_vanishes() {
        let Jwl { rho0, a, b, r1, r2, omega } = TNT;
        let eos = crate::eos::Eos::Jwl { rho0, a, b, r1, r2, omega };
        for rho in [2000.0, 1630.0, 800.0] {
            let floor = eos.energy_floor(rho);
            assert!(floor < 0.0 && eos.pressure(rho, floor).abs() < 1e-3, "rho {rho}: floor {floor}");
        }
    }

    #[test]
    fn expanded_far_it_is_an_ideal_gas_of_gamma_one_plus_omega() {
        let (rho, e) = (1630.0 / 50.0, 1e6);
        assert!((TNT.pressure(rho, e) / (TNT.omega * rho * e) - 1.0).abs() < 1e-6);
    }
}
