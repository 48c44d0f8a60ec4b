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
//!
//! **Ductile nucleation** (optional, [`Nucleation`]). The threshold σ0 is the tension
//! that nucleates voids in virgin metal; plastic flow nucleates them too (at inclusions
//! and grain boundaries), which is how a ductile bar breaks in its neck, where the mean
//! tension is only about Y/3. A damage `D` accumulates with the plastic strain against
//! Johnson and Cook's fracture strain (Eng. Fract. Mech. 21 (1985) 31–48) and lowers
//! the threshold in proportion:
//!
//! ```text
//!   σ* = σ0 (1 − D) V_C1/(V_C + V_C1),       dD = dε^p / ε_f,   D ≤ 1
//!   ε_f = (D1 + D2 exp(D3 σ_m/σ_eq)) (1 + D4 ln max(ε̇^p/ε̇0, 1)) (1 + D5 T*)
//! ```
//!
//! with `σ_m = −p` the mean stress, `σ_eq = √(3/2 S:S)`, `T* = (T − 300 K)/(T_m − 300 K)`
//! the homologous temperature and `ε̇0 = 1 /s`. The triaxiality is read between −1/3
//! (below it no damage accumulates: compression closes voids) and 1.5, the highest of
//! Johnson and Cook's tests; beyond it, in the uniaxial strain of spall, the voids
//! nucleate by tension alone, which the threshold σ0 is calibrated to. So a fully
//! damaged particle (`D = 1`) cracks under any tension, and the cracks, not the
//! thinning of the lattice, part the metal.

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
    /// Ductile nucleation by plastic flow; none: the threshold depends on V_C alone.
    #[serde(default)]
    pub nucleation: Option<Nucleation>,
}

/// Johnson–Cook's fracture strain, the plastic strain at which a particle's damage
/// reaches 1 (dimensionless parameters D1–D5).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Nucleation {
    pub d1: f64,
    pub d2: f64,
    pub d3: f64,
    /// Strain-rate factor (with ε̇0 = 1 /s).
    #[serde(default)]
    pub d4: f64,
    /// Temperature factor.
    #[serde(default)]
    pub d5: f64,
}

/// The triaxiality range over which the fracture strain is read (see the module's top).
const TRIAXIALITY_FLOOR: f64 = -1.0 / 3.0;
const TRIAXIALITY_CAP: f64 = 1.5;
/// Fracture strains below this are read as this: a fit may cross zero outside its data.
const LEAST_FRACTURE_STRAIN: f64 = 0.01;

impl Nucleation {
    /// ε_f at triaxiality `triax` (σ_m/σ_eq, capped at 1.5), plastic strain rate `rate`
    /// (1/s) and homologous temperature `t_star`.
    pub fn fracture_strain(&self, triax: f64, rate: f64, t_star: f64) -> f64 {
        let s = triax.min(TRIAXIALITY_CAP);
        let base = self.d1 + self.d2 * (self.d3 * s).exp();
        let rate_factor = 1.0 + self.d4 * rate.max(1.0).ln();
        let heat_factor = 1.0 + self.d5 * t_star.clamp(0.0, 1.0);
        (base * rate_factor * heat_factor).max(LEAST_FRACTURE_STRAIN)
    }

    /// The damage after a plastic strain increment `d_eps` over `dt` (s), from `d`, at
    /// pressure `p` (Pa), stress deviator `s` (`[S_xx, S_yy, S_xy, S_θθ]`, Pa) and
    /// homologous temperature `t_star`.
    pub fn accumulate(&self, d: f64, d_eps: f64, dt: f64, p: f64, s: [f64; 4], t_star: f64) -> f64 {
        if d_eps <= 0.0 || d >= 1.0 {
            return d;
        }
        let [sxx, syy, sxy, sqq] = s;
        let eq = (1.5 * (sxx * sxx + syy * syy + sqq * sqq + 2.0 * sxy * sxy)).sqrt();
        let triax = if eq > 0.0 { -p / eq } else { 0.0 };
        if triax < TRIAXIALITY_FLOOR {
            return d;
        }
        (d + d_eps / self.fracture_strain(triax, d_eps / dt, t_star)).min(1.0)
    }

    fn validate(&self) -> Result<(), String> {
        for (name, v) in [("d1", self.d1), ("d2", self.d2), ("d3", self.d3), ("d4", self.d4), ("d5", self.d5)] {
            if !v.is_finite() {
                return Err(format!("cracks: nucleation {name} must be a finite number, got {v}"));
            }
        }
        if self.fracture_strain(0.0, 1.0, 0.0) <= LEAST_FRACTURE_STRAIN {
            return Err(format!(
                "cracks: nucleation gives no fracture strain in pure shear (d1 + d2 = {}); expected > 0",
                self.d1 + self.d2
            ));
        }
        Ok(())
    }
}

/// Bisection steps of the implicit growth: the bracket shrinks below 10⁻¹⁵ of itself.
const BISECTIONS: usize = 52;

impl Cracks {
    /// Threshold σ* (Pa) at crack volume `vc` and ductile damage `d`.
    pub fn threshold(&self, vc: f64, d: f64) -> f64 {
        self.sigma0 * (1.0 - d.clamp(0.0, 1.0)) * self.vc1 / (vc + self.vc1)
    }

    /// dV_C/dt (m³/(kg s)) at pressure `p` (Pa), crack volume `vc` and ductile damage
    /// `d`, (21)–(22).
    pub fn rate(&self, p: f64, vc: f64, d: f64) -> f64 {
        let excess = p.abs() - self.threshold(vc, d);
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

    /// The crack volume after a step `dt` from `vc` at ductile damage `d`, backward
    /// Euler: `V' = V + dt · rate(p(V'), V')`, with `pressure(V')` the pressure of the solid at
    /// crack volume V' (the particle's density and energy fixed). Tension drives the
    /// root up until the pressure it leaves no longer exceeds the threshold; compression
    /// drives it down, to zero at most. The cracks stay below `limit`, the particle's
    /// whole specific volume 1/ρ: a step that compressed the particle by more than its
    /// solid's share of it (0.6 % of a copper particle that is 99.4 % cracks) leaves
    /// `vc` above `limit`, and the cracks must close at least that far, into the range
    /// where the solid has a density.
    pub fn advance(&self, vc: f64, d: f64, dt: f64, limit: f64, pressure: impl Fn(f64) -> f64) -> f64 {
        let g = |v: f64| v - vc - dt * self.rate(pressure(v), v, d);
        if vc >= limit {
            return if g(0.0) >= 0.0 { 0.0 } else { Self::bisect(&g, 0.0, limit) };
        }
        let g0 = g(vc);
        if g0 == 0.0 {
            return vc;
        }
        let (lo, hi) = if g0 < 0.0 {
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
        Self::bisect(&g, lo, hi)
    }

    /// The root of an increasing residual `g` between `lo` (below it) and `hi` (above).
    fn bisect(g: &impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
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
        self.nucleation.as_ref().map_or(Ok(()), Nucleation::validate)
    }
}

/// Density of the solid between the cracks, `ρ_S = 1/(1/ρ − V_C)` (kg/m³).
pub fn solid_density(rho: f64, vc: f64) -> f64 {
    1.0 / (1.0 / rho - vc)
}

#[cfg(test)]
mod tests {
    use super::*;

    const CU: Cracks = Cracks {
        k: 1e-2,
        sigma0: 1.0e9,
        vc0: 1e-9,
        vc1: 1e-5,
        degradation: Degradation::Exponential,
        nucleation: None,
    };

    /// Linear solid: p = K (ρ_S/ρ0 − 1) at the fixed bulk density ρ.
    fn linear_solid(rho: f64) -> impl Fn(f64) -> f64 {
        move |vc| 140e9 * (solid_density(rho, vc) / 8930.0 - 1.0)
    }

    #[test]
    fn below_the_threshold_nothing_grows_or_closes() {
        assert_eq!(CU.rate(-0.9e9, 0.0, 0.0), 0.0);
        assert_eq!(CU.rate(0.9e9, 0.0, 0.0), 0.0);
        assert_eq!(CU.advance(0.0, 0.0, 1e-8, 1.0, |_| -0.5e9), 0.0);
    }

    #[test]
    fn tension_opens_cracks_until_the_tension_left_is_the_threshold() {
        // 1 % stretched copper: −1.4 GPa without cracks. A long step lands where the
        // residual tension equals the (softened) threshold.
        let rho = 8930.0 / 1.01;
        let p = linear_solid(rho);
        let vc = CU.advance(0.0, 0.0, 1.0, 1.0 / rho, &p);
        assert!(vc > 0.0);
        assert!(
            (p(vc).abs() - CU.threshold(vc, 0.0)).abs() < 1e-6 * CU.sigma0,
            "p {} threshold {}",
            p(vc),
            CU.threshold(vc, 0.0)
        );
        // A short step is the explicit rate to first order.
        let dt = 1e-12;
        let small = CU.advance(0.0, 0.0, dt, 1.0 / rho, &p);
        let explicit = dt * CU.rate(p(0.0), 0.0, 0.0);
        assert!((small / explicit - 1.0).abs() < 1e-3, "{small} vs {explicit}");
    }

    #[test]
    fn compression_closes_cracks_down_to_zero() {
        let rho = 8930.0 * 1.02;
        let p = linear_solid(rho);
        assert!(p(1e-6) > CU.sigma0);
        assert_eq!(CU.advance(1e-6, 0.0, 1.0, 1.0 / rho, &p), 0.0);
        let partly = CU.advance(1e-6, 0.0, 1e-12, 1.0 / rho, &p);
        assert!(partly < 1e-6 && partly > 0.0);
    }

    /// Copper spray, 99.4 % cracks (55 kg/m³), pressed by 10 % in one step (the volume
    /// limit allows that much): the bulk's specific volume is then below the cracks'
    /// own. The cracks close into the range where the solid has a density, to the root
    /// of the backward-Euler step, and the solid is left near its reference density at
    /// the pressure that closes them that fast. Before, the bisection searched up to the
    /// old crack volume, through densities below zero, and left the solid at 56 kg/m³.
    #[test]
    fn a_step_that_crushes_spray_below_its_crack_volume_closes_the_cracks_that_far() {
        let vc = 1.0 / 55.0 - 1.0 / 8930.0;
        let rho = 55.0 / 0.9;
        assert!(vc > 1.0 / rho);
        let (dt, p) = (1e-8, linear_solid(rho));
        let closed = CU.advance(vc, 0.0, dt, 1.0 / rho, &p);
        let rho_s = solid_density(rho, closed);
        assert!(rho_s > 8930.0 && rho_s < 1.1 * 8930.0, "solid density {rho_s}");
        let residual = closed - vc - dt * CU.rate(p(closed), closed, 0.0);
        assert!(residual.abs() < 1e-12 * vc, "residual {residual:e}");
    }

    #[test]
    fn degradation_factors_follow_26_and_27() {
        let hyp = Cracks { degradation: Degradation::Hyperbolic, ..CU };
        assert_eq!(hyp.factor(8930.0, 0.0), 1.0);
        assert!((hyp.factor(8930.0, 1e-5) - 0.5).abs() < 1e-15);
        assert!((CU.factor(8930.0, 1e-5) - (-7.0 * 8930.0 * 1e-5f64).exp()).abs() < 1e-15);
    }

    /// Johnson and Cook's OFHC copper (1985, table 2).
    const JC_CU: Nucleation = Nucleation { d1: 0.54, d2: 4.89, d3: -3.03, d4: 0.014, d5: 1.12 };

    #[test]
    fn fracture_strain_follows_johnson_cook_within_its_triaxiality_range() {
        // Uniaxial tension (σ* = 1/3), at the reference rate and room temperature.
        let uni = JC_CU.fracture_strain(1.0 / 3.0, 1.0, 0.0);
        assert!((uni - (0.54 + 4.89 * (-3.03f64 / 3.0).exp())).abs() < 1e-12, "{uni}");
        // Faster and hotter is more ductile: 10⁴ /s and half way to melt.
        let fast_hot = JC_CU.fracture_strain(1.0 / 3.0, 1e4, 0.5);
        assert!((fast_hot / uni - (1.0 + 0.014 * 1e4f64.ln()) * 1.56).abs() < 1e-12);
        // Beyond σ* = 1.5 the strain is read at 1.5; a fit that crosses zero is floored.
        assert_eq!(JC_CU.fracture_strain(5.0, 1.0, 0.0), JC_CU.fracture_strain(1.5, 1.0, 0.0));
        let iron = Nucleation { d1: -2.20, d2: 5.43, d3: -0.47, d4: 0.016, d5: 0.63 };
        assert!(iron.fracture_strain(1.5, 1.0, 0.0) > 0.4);
        let brittle = Nucleation { d1: -1.0, d2: 0.5, d3: -1.0, d4: 0.0, d5: 0.0 };
        assert_eq!(brittle.fracture_strain(1.0, 1.0, 0.0), LEAST_FRACTURE_STRAIN);
        assert!(brittle.validate().is_err());
    }

    #[test]
    fn damage_grows_with_plastic_strain_in_tension_only_and_lowers_the_threshold() {
        // Uniaxial tension at Y = 0.3 GPa: S = (−Y/3, 2Y/3, 0, −Y/3) with z along y,
        // p = −Y/3, so σ_eq = Y and σ* = 1/3.
        let y = 0.3e9;
        let s = [-y / 3.0, 2.0 * y / 3.0, 0.0, -y / 3.0];
        let eps_f = JC_CU.fracture_strain(1.0 / 3.0, 1.0, 0.0);
        let d = JC_CU.accumulate(0.0, 0.1, 0.1, -y / 3.0, s, 0.0);
        assert!((d - 0.1 / eps_f).abs() < 1e-12, "{d}");
        // Uniaxial compression (σ* = −1/3 − round-off) leaves it, as does no plastic flow.
        assert_eq!(JC_CU.accumulate(0.2, 0.1, 0.1, y / 3.0 * (1.0 + 1e-9), s.map(|v| -v), 0.0), 0.2);
        assert_eq!(JC_CU.accumulate(0.2, 0.0, 0.1, -y / 3.0, s, 0.0), 0.2);
        // It stops at 1, where the threshold is gone and any tension opens cracks.
        assert_eq!(JC_CU.accumulate(0.9, 10.0, 0.1, -y / 3.0, s, 0.0), 1.0);
        let cu = Cracks { nucleation: Some(JC_CU), ..CU };
        assert!((cu.threshold(0.0, 0.25) - 0.75 * CU.sigma0).abs() < 1e-6);
        assert_eq!(cu.threshold(0.0, 1.0), 0.0);
        assert!(cu.rate(-0.05e9, 0.0, 1.0) > 0.0);
        assert_eq!(cu.rate(-0.05e9, 0.0, 0.0), 0.0);
    }
}
