//! Cracks: void growth in tension and closure in compression (spec §3, seed (21)–(27);
//! Kanel et al.). `V_C` (m³/kg) is the specific volume of the cracks, so that the solid
//! between them has the density `ρ_S = 1/(1/ρ − V_C)`, which the EOS and the strength
//! model read:
//!
//! ```text
//!   dV_C/dt = −k sign(p) (|p| − σ* ) (V_C + V_C0)   where |p| > σ* = σ0 V_C1/(V_C + V_C1)   (21)
//!   dV_C/dt = 0                                      otherwise                              (22)
//!   V_C ≥ 0                                                                                 (23)
//!   Y, μ, η  →  F Y, F μ, F η                                                              (25)
//!   F = V_C1/(V_C + V_C1)   (hyperbolic, aluminium and steel)                              (26)
//!   F = exp(−7 ρ V_C)       (exponential, copper)                                          (27)
//! ```
//!
//! Units: `k` in 1/(Pa s), `σ0` in Pa, `V_C0` and `V_C1` in m³/kg. The threshold σ*
//! falls as the cracks grow, so a cracking particle softens; a tension beyond σ0 opens
//! cracks at the rate `k (|p| − σ*)`, and the opening relieves the tension that drives it
//! (the solid's stiffness turns a crack volume of 10⁻⁴ of the specific volume into about
//! 0.01–0.1 GPa). That feedback is stiff, so the growth is integrated implicitly over
//! the step ([`Cracks::advance`]).

use serde::{Deserialize, Serialize};

/// How the cracks degrade yield stress, shear modulus and viscosity.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Degradation {
    /// (26): `F = V_C1/(V_C + V_C1)`.
    #[default]
    Hyperbolic,
    /// (27): `F = exp(−7 ρ V_C)`.
    Exponential,
}

/// The crack model's parameters.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Cracks {
    /// Growth coefficient k (1/(Pa s)).
    pub k: f64,
    /// Tension at which cracks start to open, σ0 (Pa).
    pub sigma0: f64,
    /// Seed crack volume V_C0 (m³/kg): the growth rate of an uncracked particle.
    pub vc0: f64,
    /// Crack volume V_C1 (m³/kg) over which the threshold and the strength fall.
    pub vc1: f64,
    #[serde(default)]
    pub degradation: Degradation,
}

/// Bisection steps of the implicit growth: the bracket shrinks below 10⁻¹⁵ of itself.
const BISECTIONS: usize = 52;

impl Cracks {
    /// Threshold σ* (Pa) at crack volume `vc`.
    pub fn threshold(&self, vc: f64) -> f64 {
        self.sigma0 * self.vc1 / (vc + self.vc1)
    }

    /// dV_C/dt (m³/(kg s)) at pressure `p` (Pa) and crack volume `vc`, (21)–(22).
    pub fn rate(&self, p: f64, vc: f64) -> f64 {
        let excess = p.abs() - self.threshold(vc);
        if excess <= 0.0 {
            return 0.0;
        }
        -self.k * p.signum() * excess * (vc + self.vc0)
    }

    /// Degradation factor F of Y, μ and η at bulk density `rho` (kg/m³).
    pub fn factor(&self, rho: f64, vc: f64) -> f64 {
        match self.degradation {
            Degradation::Hyperbolic => self.vc1 / (vc + self.vc1),
            Degradation::Exponential => (-7.0 * rho * vc).exp(),
        }
    }

    /// The crack volume after a step `dt` from `vc`, backward Euler:
    /// `V' = V + dt · rate(p(V'), V')`, with `pressure(V')` the pressure of the solid at
    /// crack volume V' (the particle's density and energy fixed). Tension drives the
    /// root up until the pressure it leaves no longer exceeds the threshold; compression
    /// drives it down, to zero at most. The cracks stay below `limit`, the particle's
    /// whole specific volume 1/ρ.
    pub fn advance(&self, vc: f64, dt: f64, limit: f64, pressure: impl Fn(f64) -> f64) -> f64 {
        let g = |v: f64| v - vc - dt * self.rate(pressure(v), v);
        let g0 = g(vc);
        if g0 == 0.0 {
            return vc;
        }
        let (mut lo, mut hi) = if g0 < 0.0 {
            // Opening: find where the residual turns positive (the tension relieved).
            let step = self.vc0.max(1e-3 * self.vc1);
            let mut hi = (vc + step).min(0.5 * (vc + limit));
            let mut tries = 0;
            while g(hi) < 0.0 {
                hi = (vc + 2.0 * (hi - vc)).min(0.5 * (hi + limit));
                tries += 1;
                if tries > 200 {
                    return hi;
                }
            }
            (vc, hi)
        } else {
            // Closing: the root lies below; at zero the cracks are shut.
            if g(0.0) >= 0.0 {
                return 0.0;
            }
            (0.0, vc)
        };
        for _ in 0..BISECTIONS {
            let mid = 0.5 * (lo + hi);
            if g(mid) < 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }

    /// Checks the parameters; the message names the offending one.
    pub fn validate(&self) -> Result<(), String> {
        for (name, v) in [("k", self.k), ("sigma0", self.sigma0), ("vc0", self.vc0), ("vc1", self.vc1)] {
            if !(v > 0.0 && v.is_finite()) {
                return Err(format!("cracks: {name} must be a number > 0, got {v}"));
            }
        }
        Ok(())
    }
}

/// Density of the solid between the cracks, `ρ_S = 1/(1/ρ − V_C)` (kg/m³).
pub fn solid_density(rho: f64, vc: f64) -> f64 {
    1.0 / (1.0 / rho - vc)
}

#[cfg(test)]
mod tests {
    use super::*;

    const CU: Cracks = Cracks { k: 1e-2, sigma0: 1.0e9, vc0: 1e-9, vc1: 1e-5, degradation: Degradation::Exponential };

    /// Linear solid: p = K (ρ_S/ρ0 − 1) at the fixed bulk density ρ.
    fn linear_solid(rho: f64) -> impl Fn(f64) -> f64 {
        move |vc| 140e9 * (solid_density(rho, vc) / 8930.0 - 1.0)
    }

    #[test]
    fn below_the_threshold_nothing_grows_or_closes() {
        assert_eq!(CU.rate(-0.9e9, 0.0), 0.0);
        assert_eq!(CU.rate(0.9e9, 0.0), 0.0);
        assert_eq!(CU.advance(0.0, 1e-8, 1.0, |_| -0.5e9), 0.0);
    }

    #[test]
    fn tension_opens_cracks_until_the_tension_left_is_the_threshold() {
        // 1 % stretched copper: −1.4 GPa without cracks. A long step lands where the
        // residual tension equals the (softened) threshold.
        let rho = 8930.0 / 1.01;
        let p = linear_solid(rho);
        let vc = CU.advance(0.0, 1.0, 1.0 / rho, &p);
        assert!(vc > 0.0);
        assert!(
            (p(vc).abs() - CU.threshold(vc)).abs() < 1e-6 * CU.sigma0,
            "p {} threshold {}",
            p(vc),
            CU.threshold(vc)
        );
        // A short step is the explicit rate to first order.
        let dt = 1e-12;
        let small = CU.advance(0.0, dt, 1.0 / rho, &p);
        let explicit = dt * CU.rate(p(0.0), 0.0);
        assert!((small / explicit - 1.0).abs() < 1e-3, "{small} vs {explicit}");
    }

    #[test]
    fn compression_closes_cracks_down_to_zero() {
        let rho = 8930.0 * 1.02;
        let p = linear_solid(rho);
        assert!(p(1e-6) > CU.sigma0);
        assert_eq!(CU.advance(1e-6, 1.0, 1.0 / rho, &p), 0.0);
        let partly = CU.advance(1e-6, 1e-12, 1.0 / rho, &p);
        assert!(partly < 1e-6 && partly > 0.0);
    }

    #[test]
    fn degradation_factors_follow_26_and_27() {
        let hyp = Cracks { degradation: Degradation::Hyperbolic, ..CU };
        assert_eq!(hyp.factor(8930.0, 0.0), 1.0);
        assert!((hyp.factor(8930.0, 1e-5) - 0.5).abs() < 1e-15);
        assert!((CU.factor(8930.0, 1e-5) - (-7.0 * 8930.0 * 1e-5f64).exp()).abs() < 1e-15);
    }
}
