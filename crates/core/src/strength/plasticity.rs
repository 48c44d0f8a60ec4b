//! Visco-plastic relaxation of the stress deviator onto the von Mises surface (spec §3,
//! seed (5)–(11), (19)).
//!
//! Outside the surface `S:S ≤ (2/3) Y²` the deviator relaxes at the rate `(μ/η) Φ S`
//! with `Φ = 1 − √(2/3) Y/|S|`, `|S| = √(S:S)`. Along the ray of S that is
//! `d|S|/dt = −(μ/η)(|S| − √(2/3) Y)`, whose exact solution over a step is
//!
//! ```text
//!   |S|(Δt) = √(2/3) Y + (|S| − √(2/3) Y) exp(−μ Δt/η)
//! ```
//!
//! applied after the elastic update of the step: stable for any μ/η, and radial return
//! (Wilkins 1964) when η → 0. The equivalent plastic strain grows by what the stress
//! lost, `Δε^p = Δσ_eq/(3μ)` with `σ_eq = √(3/2) |S|`.
//!
//! S is `[S_xx, S_yy, S_xy, S_θθ]` (S_θθ the hoop component in RZ, the out-of-plane one
//! in planar strain), in Pa; `S:S = S_xx² + S_yy² + S_θθ² + 2 S_xy²`.

/// `√(S:S)` (Pa).
pub fn magnitude(s: [f64; 4]) -> f64 {
    (s[0] * s[0] + s[1] * s[1] + s[3] * s[3] + 2.0 * s[2] * s[2]).sqrt()
}

/// The deviator after relaxing for `dt` (s) towards the surface of yield stress `y` (Pa)
/// with shear modulus `mu` (Pa) and viscosity `eta` (Pa·s; 0 for rate-independent
/// plasticity), and the increment of equivalent plastic strain.
pub fn relax(s: [f64; 4], y: f64, mu: f64, eta: f64, dt: f64) -> ([f64; 4], f64) {
    let norm = magnitude(s);
    let limit = (2.0f64 / 3.0).sqrt() * y.max(0.0);
    if norm <= limit || norm == 0.0 {
        return (s, 0.0);
    }
    let decay = if eta > 0.0 { (-mu * dt / eta).exp() } else { 0.0 };
    let relaxed = limit + (norm - limit) * decay;
    let f = relaxed / norm;
    let d_eps = if mu > 0.0 { (1.5f64).sqrt() * (norm - relaxed) / (3.0 * mu) } else { 0.0 };
    ([f * s[0], f * s[1], f * s[2], f * s[3]], d_eps)
}

#[cfg(test)]
mod tests {
    use super::*;

    const S: [f64; 4] = [3.0e8, -1.0e8, 1.5e8, -2.0e8];

    #[test]
    fn rate_independent_limit_is_radial_return_onto_von_mises() {
        let (y, mu) = (2.0e8, 4.0e10);
        for eta in [0.0, 1e-12] {
            let (r, d_eps) = relax(S, y, mu, eta, 1e-8);
            assert!((magnitude(r) - (2.0f64 / 3.0).sqrt() * y).abs() < 1e-6 * y, "on the surface");
            // Same direction (radial), still traceless.
            let k = r[0] / S[0];
            for c in 0..4 {
                assert!((r[c] - k * S[c]).abs() < 1e-6);
            }
            // Δε^p = (σ_eq_trial − Y)/(3μ).
            let trial = (1.5f64).sqrt() * magnitude(S);
            assert!((d_eps - (trial - y) / (3.0 * mu)).abs() < 1e-9 * d_eps);
        }
    }

    #[test]
    fn finite_viscosity_decays_the_excess_exponentially() {
        let (y, mu, eta, dt) = (2.0e8, 4.0e10, 1.0e3, 2.0e-8);
        let limit = (2.0f64 / 3.0).sqrt() * y;
        let (r, _) = relax(S, y, mu, eta, dt);
        let expected = limit + (magnitude(S) - limit) * (-mu * dt / eta).exp();
        assert!((magnitude(r) - expected).abs() < 1e-9 * expected);
        // Two half steps are the same as one whole (the solution is exact).
        let (h, _) = relax(relax(S, y, mu, eta, 0.5 * dt).0, y, mu, eta, 0.5 * dt);
        assert!((magnitude(h) - magnitude(r)).abs() < 1e-6 * expected);
    }

    #[test]
    fn inside_the_surface_nothing_changes() {
        assert_eq!(relax(S, 1e10, 4e10, 0.0, 1.0), (S, 0.0));
    }
}
