//! Tillotson EOS (Tillotson 1962; Melosh, *Impact Cratering*, 1989, appendix II), the
//! ocean's in the impact scenarios (spec §4a leaves the water's EOS to the code).
//!
//! With `η = ρ/ρ0`, `μ = η − 1`, `z = 1/η − 1` and `w = E/(E0 η²) + 1`:
//!
//! ```text
//! compressed, or expanded but cold (E ≤ E_iv):
//!     p_c = (a + b/w) ρ E + A μ + B μ²      (B μ² only where μ > 0)
//! expanded and hot (E ≥ E_cv):
//!     p_e = a ρ E + [b ρ E / w + A μ e^(−β z)] e^(−α z²)
//! expanded, in between: linear in E from p_c at E_iv to p_e at E_cv
//! ```
//!
//! In cold expansion `B μ²` is left out, as the polynomial EOS leaves out its `k2`: kept,
//! it turns the cold curve's slope negative below `η = 1 − A/(2B)` (0.92 for water),
//! where codes that keep it cut the pressure off instead. Sound speed from
//! `c² = ∂p/∂ρ|_E + (p/ρ²) ∂p/∂E|_ρ`, with the derivatives of each branch by hand. A liquid cavitates rather than pulls: the faces carry no tension
//! (`Eos::min_pressure` is 0), and its own pressure is floored at zero too: where
//! Tillotson's formula gives tension (cold expansion, `A μ < 0`) the water has cavitated
//! into a liquid–vapour mixture at its vapour pressure (2 kPa at 20 °C, taken as 0),
//! which is pressureless and, by Wood's formula, has next to no sound speed (taken as 0).
//! Left in, the tension reached −2 GPa in an impact's spray, and the hybrid branch's
//! `∂p/∂E` term then made `c²` negative, so the spray's faces had no impedance to resist
//! the pressure jumps between its particles.
//!
//! Units: A, B in Pa; E0, E_iv, E_cv in J/kg; a, b, α, β dimensionless; ρ0 in kg/m³.

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tillotson {
    pub rho0: f64,
    pub a: f64,
    pub b: f64,
    pub big_a: f64,
    pub big_b: f64,
    pub alpha: f64,
    pub beta: f64,
    pub e0: f64,
    pub e_iv: f64,
    pub e_cv: f64,
}

/// A branch's pressure and its derivatives `(p, ∂p/∂ρ|_E, ∂p/∂E|_ρ)`.
type State = (f64, f64, f64);

impl Tillotson {
    fn compressed(&self, rho: f64, e: f64) -> State {
        let eta = rho / self.rho0;
        let mu = eta - 1.0;
        let big_b = if mu > 0.0 { self.big_b } else { 0.0 };
        let w = e / (self.e0 * eta * eta) + 1.0;
        let p = (self.a + self.b / w) * rho * e + self.big_a * mu + big_b * mu * mu;
        let dp_drho = e * (self.a + self.b / w + 2.0 * self.b * (w - 1.0) / (w * w))
            + (self.big_a + 2.0 * big_b * mu) / self.rho0;
        let dp_de = rho * (self.a + self.b / w - self.b * (w - 1.0) / (w * w));
        (p, dp_drho, dp_de)
    }

    fn expanded(&self, rho: f64, e: f64) -> State {
        let eta = rho / self.rho0;
        let (mu, z) = (eta - 1.0, 1.0 / eta - 1.0);
        let w = e / (self.e0 * eta * eta) + 1.0;
        let (decay_b, decay_a) = ((-self.beta * z).exp(), (-self.alpha * z * z).exp());
        let inner = self.b * rho * e / w + self.big_a * mu * decay_b;
        let p = self.a * rho * e + inner * decay_a;
        // dz/dρ = −ρ0/ρ², dw/dρ = −2(w − 1)/ρ.
        let dz = -self.rho0 / (rho * rho);
        let d_inner = self.b * e / w + 2.0 * self.b * e * (w - 1.0) / (w * w) + self.big_a / self.rho0 * decay_b
            - self.big_a * mu * self.beta * decay_b * dz;
        let dp_drho = self.a * e + decay_a * (d_inner - inner * 2.0 * self.alpha * z * dz);
        let dp_de = self.a * rho + decay_a * self.b * rho * (1.0 / w - (w - 1.0) / (w * w));
        (p, dp_drho, dp_de)
    }

    /// The pressure and its derivatives, with cavitation: where the formula gives
    /// tension the water is a pressureless mixture.
    fn state(&self, rho: f64, e: f64) -> State {
        let s = self.branches(rho, e);
        if s.0 < 0.0 {
            (0.0, 0.0, 0.0)
        } else {
            s
        }
    }

    /// Tillotson's formula in its four regions.
    fn branches(&self, rho: f64, e: f64) -> State {
        if rho >= self.rho0 || e <= self.e_iv {
            return self.compressed(rho, e);
        }
        if e >= self.e_cv {
            return self.expanded(rho, e);
        }
        let (pc, dc, ec) = self.compressed(rho, e);
        let (pe, de, ee) = self.expanded(rho, e);
        let span = self.e_cv - self.e_iv;
        let (f, g) = ((e - self.e_iv) / span, (self.e_cv - e) / span);
        (f * pe + g * pc, f * de + g * dc, f * ee + g * ec + (pe - pc) / span)
    }

    pub fn pressure(&self, rho: f64, e: f64) -> f64 {
        self.state(rho, e).0
    }

    pub fn sound_speed(&self, rho: f64, e: f64) -> f64 {
        let (p, dp_drho, dp_de) = self.state(rho, e);
        (dp_drho + p / (rho * rho) * dp_de).max(0.0).sqrt()
    }

    /// The specific energy giving pressure `p` at density `rho`, by bisection (the
    /// pressure rises with energy at fixed density; the branches join with kinks that
    /// throw Newton's method off); NaN where no energy gives it.
    pub fn energy(&self, rho: f64, p: f64) -> f64 {
        let f = |e: f64| self.pressure(rho, e) - p;
        if f(0.0) == 0.0 {
            return 0.0;
        }
        super::rising_root(f, (-self.e0, self.e0), (|lo| 2.0 * lo, |hi| 2.0 * hi)).unwrap_or(f64::NAN)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Water (Melosh 1989, as SWIFT and Spheral tabulate it).
    const WATER: Tillotson = Tillotson {
        rho0: 998.0,
        a: 0.7,
        b: 0.15,
        big_a: 2.18e9,
        big_b: 13.25e9,
        alpha: 10.0,
        beta: 5.0,
        e0: 7.0e6,
        e_iv: 4.19e5,
        e_cv: 2.69e6,
    };

    #[test]
    fn water_at_rest_has_its_sound_speed_and_the_compressed_formula() {
        // c² = A/ρ0 at η = 1, E = 0: 1478 m/s.
        assert!((WATER.sound_speed(998.0, 0.0) - (2.18e9f64 / 998.0).sqrt()).abs() < 1e-9);
        assert_eq!(WATER.pressure(998.0, 0.0), 0.0);
        // η = 1.2, E = 1 MJ/kg, by hand.
        let (rho, e) = (1.2 * 998.0, 1.0e6);
        let w = e / (7.0e6 * 1.44) + 1.0;
        let by_hand = (0.7 + 0.15 / w) * rho * e + 2.18e9 * 0.2 + 13.25e9 * 0.04;
        assert!((WATER.pressure(rho, e) / by_hand - 1.0).abs() < 1e-14);
    }

    #[test]
    fn the_sound_speed_is_the_isentropes_slope_in_every_branch() {
        // ∂p/∂ρ along dE = p/ρ² dρ, by differences, against c²: compressed, cold
        // expanded, hybrid and hot expanded.
        for (rho, e) in [(1300.0, 2.0e6), (900.0, 3.0e5), (700.0, 1.5e6), (300.0, 5.0e6)] {
            let p = WATER.pressure(rho, e);
            let d = 1e-6 * rho;
            let up = WATER.pressure(rho + d, e + p / (rho * rho) * d);
            let down = WATER.pressure(rho - d, e - p / (rho * rho) * d);
            let slope = (up - down) / (2.0 * d);
            let c2 = WATER.sound_speed(rho, e).powi(2);
            assert!((c2 / slope - 1.0).abs() < 1e-5, "ρ {rho}, E {e}: c² {c2} vs {slope}");
        }
    }

    #[test]
    fn the_hybrid_joins_its_branches_and_energy_inverts_pressure() {
        let rho = 600.0;
        let at = |e: f64| WATER.branches(rho, e).0;
        let eps = 1e-3;
        assert!(
            (at(WATER.e_iv + eps) - WATER.compressed(rho, WATER.e_iv).0).abs() < 1e-3 * at(WATER.e_iv).abs().max(1.0)
        );
        assert!(
            (at(WATER.e_cv - eps) - WATER.expanded(rho, WATER.e_cv).0).abs() < 1e-3 * at(WATER.e_cv).abs().max(1.0)
        );
        for (rho, e) in [(1300.0, 2.0e6), (900.0, 3.0e5), (700.0, 1.5e6), (300.0, 5.0e6)] {
            let p = WATER.pressure(rho, e);
            assert!((WATER.energy(rho, p) / e - 1.0).abs() < 1e-9, "ρ {rho}, E {e}");
        }
    }

    #[test]
    fn cold_expanded_water_cavitates_to_a_pressureless_mixture() {
        // Half density and E < E_iv: the formula gives A μ ≈ −1.1 GPa of tension, and
        // just above E_iv (the hybrid) its c² is negative; cavitated, both are zero.
        for e in [1.0e5, 4.3e5] {
            assert!(WATER.branches(499.0, e).0 < -5.0e8, "E {e}: the formula's tension");
            assert_eq!((WATER.pressure(499.0, e), WATER.sound_speed(499.0, e)), (0.0, 0.0));
        }
        // Where the formula gives pressure the floor leaves it alone.
        assert_eq!(WATER.pressure(1100.0, 1.0e5), WATER.branches(1100.0, 1.0e5).0);
    }
}
