//! Rate of the stress deviator (spec §3, seed (5)–(8)): Hooke's law on the deviatoric
//! strain rate, with the Jaumann rotation (Wilkins' form) and, in RZ, the hoop strain
//! rate `u/r`:
//!
//! ```text
//!   D = sym ∇w,  D_θθ = α u/r,  div = D_xx + D_yy + D_θθ,  ω = ∂u/∂y − ∂v/∂x
//!   dS_xx/dt = 2μ (D_xx − div/3) + S_xy ω
//!   dS_yy/dt = 2μ (D_yy − div/3) − S_xy ω
//!   dS_xy/dt = 2μ D_xy − ½ (S_xx − S_yy) ω
//!   dS_θθ/dt = 2μ (D_θθ − div/3)
//! ```
//!
//! (x, y) stand for (r, z) in RZ. The plastic relaxation term of (5)–(8) is integrated
//! exactly over the step afterwards ([`crate::strength::plasticity`]). The rotation
//! terms keep S:S constant under a rigid rotation. Units: S, μ in Pa; rates in Pa/s.

/// `[dS_xx, dS_yy, dS_xy, dS_θθ]/dt` from the velocity gradient
/// `g = [∂u/∂x, ∂u/∂y, ∂v/∂x, ∂v/∂y]` (1/s), the hoop strain rate `hoop` (u/r in RZ,
/// 0 in planar strain; 1/s), the deviator `s` and the shear modulus `mu`.
pub fn rate(g: [f64; 4], hoop: f64, s: [f64; 4], mu: f64) -> [f64; 4] {
    let [dudx, dudy, dvdx, dvdy] = g;
    let third = (dudx + dvdy + hoop) / 3.0;
    let omega = dudy - dvdx;
    [
        2.0 * mu * (dudx - third) + s[2] * omega,
        2.0 * mu * (dvdy - third) - s[2] * omega,
        mu * (dudy + dvdx) - 0.5 * (s[0] - s[1]) * omega,
        2.0 * mu * (hoop - third),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::strength::plasticity::magnitude;

    #[test]
    fn deviatoric_and_traceless() {
        let r = rate([1.0, 0.3, -0.2, 0.5], 0.4, [0.0; 4], 2.0);
        assert!((r[0] + r[1] + r[3]).abs() < 1e-15);
        // Pure volume change gives no deviator.
        let r = rate([1.0, 0.0, 0.0, 1.0], 1.0, [0.0; 4], 2.0);
        assert!(r.iter().all(|v| v.abs() < 1e-15));
    }

    #[test]
    fn rigid_rotation_turns_the_deviator_without_changing_its_invariant() {
        // Spin ω about the out-of-plane axis, integrated with small steps: S:S stays.
        let omega = 2.0;
        let g = [0.0, omega, 0.0, 0.0]; // u = ω y: ∂u/∂y = ω (rotation plus shear)
        let g = [g[0], 0.5 * g[1], -0.5 * g[1], g[3]]; // the antisymmetric part only
        let mut s = [2.0, -1.5, 0.7, -0.5];
        let before = magnitude(s);
        let dt = 1e-5;
        for _ in 0..100_000 {
            let k1 = rate(g, 0.0, s, 1.0);
            let mid = std::array::from_fn(|k| s[k] + 0.5 * dt * k1[k]);
            let k2 = rate(g, 0.0, mid, 1.0);
            s = std::array::from_fn(|k| s[k] + dt * k2[k]);
        }
        assert!((magnitude(s) / before - 1.0).abs() < 1e-8, "S:S {} -> {}", before, magnitude(s));
    }
}
