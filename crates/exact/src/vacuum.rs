//! Expansion of an ideal gas at rest into vacuum: the centred rarefaction (Toro,
//! *Riemann Solvers and Numerical Methods for Fluid Dynamics*, 3rd ed., §4.6, the
//! "vacuum right state" case; Zel'dovich & Raizer ch. I §10).
//!
//! Gas `ρ0, p0, u = 0` fills `x < 0` at `t = 0`, vacuum `x > 0`. With `c0 = √(γ p0/ρ0)`
//! and `ξ = x/t`, the rarefaction's head runs into the gas at `−c0` and its front into the
//! vacuum at `2 c0/(γ − 1)`; inside the fan (the C− characteristics `ξ = u − c`, the
//! Riemann invariant `u + 2c/(γ − 1) = 2 c0/(γ − 1)`):
//!
//! ```text
//!   u = 2 (c0 + ξ)/(γ + 1),   c = c0 − (γ − 1) u / 2,
//!   ρ = ρ0 (c/c0)^(2/(γ − 1)),   p = p0 (c/c0)^(2γ/(γ − 1)).
//! ```
//!
//! Units: SI (ρ in kg/m³, u and c in m/s, p in Pa, ξ in m/s).

use crate::riemann::Primitive;

/// The state at `ξ = x/t` of gas `(ρ0, p0)` expanding into vacuum at `x > 0`; `None` if
/// γ ≤ 1 or the state is not positive and finite. In the vacuum, ρ = p = 0 and u is
/// the front speed.
pub fn expansion(rho0: f64, p0: f64, gamma: f64, xi: f64) -> Option<Primitive> {
    let valid = |v: f64| v.is_finite() && v > 0.0;
    if !(valid(rho0) && valid(p0) && gamma.is_finite() && gamma > 1.0 && xi.is_finite()) {
        return None;
    }
    let c0 = (gamma * p0 / rho0).sqrt();
    let front = 2.0 * c0 / (gamma - 1.0);
    if xi <= -c0 {
        return Some(Primitive { rho: rho0, u: 0.0, p: p0 });
    }
    if xi >= front {
        return Some(Primitive { rho: 0.0, u: front, p: 0.0 });
    }
    let u = 2.0 * (c0 + xi) / (gamma + 1.0);
    let ratio = (c0 - 0.5 * (gamma - 1.0) * u) / c0;
    Some(Primitive { rho: rho0 * ratio.powf(2.0 / (gamma - 1.0)), u, p: p0 * ratio.powf(2.0 * gamma / (gamma - 1.0)) })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fan_is_continuous_isentropic_and_keeps_its_riemann_invariant() {
        let (rho0, p0, g) = (1.0f64, 1.0f64, 1.4f64);
        let c0 = (g * p0 / rho0).sqrt();
        let at = |xi: f64| expansion(rho0, p0, g, xi).expect("valid");
        // Continuous at the head and at the front.
        let head = at(-c0 + 1e-12);
        assert!((head.rho - rho0).abs() < 1e-10 && head.u.abs() < 1e-10);
        let front = at(2.0 * c0 / (g - 1.0) - 1e-9);
        assert!(front.rho < 1e-20 && (front.u - 2.0 * c0 / (g - 1.0)).abs() < 1e-8);
        for k in 1..100 {
            let xi = -c0 + k as f64 * (2.0 * c0 / (g - 1.0) + c0) / 100.0;
            let s = at(xi);
            let c = (g * s.p / s.rho).sqrt();
            assert!((s.u - c - xi).abs() < 1e-12, "ξ = u − c at {xi}");
            assert!((s.u + 2.0 * c / (g - 1.0) - 2.0 * c0 / (g - 1.0)).abs() < 1e-12, "invariant at {xi}");
            assert!((s.p / s.rho.powf(g) - p0 / rho0.powf(g)).abs() < 1e-12, "isentropic at {xi}");
        }
    }

    #[test]
    fn rejects_non_physical_states() {
        assert!(expansion(-1.0, 1.0, 1.4, 0.0).is_none());
        assert!(expansion(1.0, 1.0, 1.0, 0.0).is_none());
        assert!(expansion(1.0, f64::NAN, 1.4, 0.0).is_none());
    }
}
