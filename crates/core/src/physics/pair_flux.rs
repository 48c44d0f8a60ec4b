//! The interface state between two neighbouring particles, which carries the shock
//! capturing (spec §1.5) in pair form.
//!
//! At the midpoint of a pair (i, j), with unit normal `n` from i to j, the two sides are
//! the particles' states reconstructed to the midpoint: pressures `p_L, p_R` and normal
//! velocities `u_L, u_R`. With the pair impedances
//!
//! ```text
//!   Z_L = ρ_i (c_L c_i + c_Q s_i w/2),   Z_R = ρ_j (c_L c_j + c_Q s_j w/2),   w = max(0, u_L − u_R)
//! ```
//!
//! (`w` the speed at which the pair approaches, `w/2` the velocity jump each side sees,
//! `s` the material's shock slope `U_s ≈ c + s u_p`), the interface pressure and normal velocity are
//!
//! ```text
//!   p* = (Z_R p_L + Z_L p_R + Z_L Z_R (u_L − u_R)) / (Z_L + Z_R)
//!   u* = (Z_L u_L + Z_R u_R + (p_L − p_R)) / (Z_L + Z_R)
//! ```
//!
//! For equal impedances `p* = p̄ + ½ c_L ρ c w + ¼ c_Q s ρ w²`: the excess over the
//! mean pressure is the Richtmyer–von Neumann artificial viscosity, linear plus
//! quadratic in the approach speed, evaluated on the relative velocity of the *pair* rather
//! than on the least-squares divergence. That is what stops approaching particles from
//! interpenetrating and damps odd–even modes, which a divergence-based q cannot see
//! (METHOD-NOTES). With `c_L = c_Q = 1` it is the two-shock acoustic approximate Riemann
//! solver (Dukowicz 1985). Identical states give `p* = p`, `u* = u` exactly (the
//! differences are formed first), so uniform flows stay uniform to the last bit.

/// One side of a pair at the midpoint.
#[derive(Clone, Copy, Debug)]
pub struct Side {
    pub p: f64,
    pub u: f64,
    pub rho: f64,
    pub c: f64,
    pub s: f64,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Viscosity {
    pub linear: f64,
    pub quadratic: f64,
}

/// Interface state as differences from particle i's own pressure `p_i` and normal
/// velocity `u_i`: returns `(p* − p_i, u* − u_i, w)`.
#[inline]
pub fn interface(l: Side, r: Side, p_i: f64, u_i: f64, q: Viscosity) -> (f64, f64, f64) {
    let w = (l.u - r.u).max(0.0);
    let zl = l.rho * (q.linear * l.c + q.quadratic * l.s * 0.5 * w);
    let zr = r.rho * (q.linear * r.c + q.quadratic * r.s * 0.5 * w);
    let (dpl, dpr) = (l.p - p_i, r.p - p_i);
    let (dul, dur) = (l.u - u_i, r.u - u_i);
    let z = zl + zr;
    if z > 0.0 && z.is_finite() {
        ((zr * dpl + zl * dpr + zl * zr * (l.u - r.u)) / z, (zl * dul + zr * dur + (l.p - r.p)) / z, w)
    } else {
        // Cold matter at rest has no impedance: the mean is the only sensible state.
        (0.5 * (dpl + dpr), 0.5 * (dul + dur), w)
    }
}

/// A face between a particle (side `l`, its normal velocity `l.u` outward) and a given
/// outside pressure `p_b` (a magnetic piston, [`crate::mhd`]) pushing harder than the
/// particle: the face moves in by `Δ` relative to the particle, from the same two-shock
/// impedance as a pair, `p_b − p_L = ρ (c_L c + c_Q s Δ) Δ`. Returns `(u* − u_L, Δ)`,
/// `Δ ≥ 0` the approach speed; zero where the particle pushes back at least as hard.
#[inline]
pub fn piston(l: Side, p_b: f64, q: Viscosity) -> (f64, f64) {
    let dp = p_b - l.p;
    if !(dp > 0.0) {
        return (0.0, 0.0);
    }
    let a = l.rho * q.linear * l.c;
    let root = a * a + 4.0 * l.rho * q.quadratic * l.s * dp;
    let denom = a + root.sqrt();
    let delta = if denom > 0.0 { 2.0 * dp / denom } else { 0.0 };
    (-delta, delta)
}

/// Minmod of the gradient-projected difference `a` and the pair difference `b`: the
/// slope limiter of the midpoint reconstruction (exact for linear fields, no new
/// extrema inside a pair).
#[inline]
pub fn limited(a: f64, b: f64) -> f64 {
    if a * b <= 0.0 {
        0.0
    } else if a.abs() < b.abs() {
        a
    } else {
        b
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const Q: Viscosity = Viscosity { linear: 1.0, quadratic: 1.0 };

    #[test]
    fn identical_states_give_exactly_zero_differences() {
        let s = Side { p: 0.7, u: 0.3, rho: 1.3, c: 1.1, s: 1.2 };
        assert_eq!(interface(s, s, 0.7, 0.3, Q), (0.0, 0.0, 0.0));
    }

    #[test]
    fn strong_symmetric_collision_reproduces_the_ideal_gas_shock() {
        // Two cold ideal-gas streams (γ = 5/3, ρ0 = 1) colliding at ±u0: the interface is
        // at rest and the exact post-shock pressure is ρ0 u0 (u0 + D) with the shock speed
        // D = (γ−1)/2 u0, i.e. p = ρ0 (γ+1)/2 u0² (Noh 1987, planar).
        let g: f64 = 5.0 / 3.0;
        let u0 = 3.0;
        let l = Side { p: 0.0, u: u0, rho: 1.0, c: 0.0, s: 0.5 * (g + 1.0) };
        let r = Side { u: -u0, ..l };
        let (dp, du, w) = interface(l, r, 0.0, u0, Q);
        assert_eq!(w, 2.0 * u0);
        assert!((dp - 0.5 * (g + 1.0) * u0 * u0).abs() < 1e-12, "p* = {dp}");
        assert!((du + u0).abs() < 1e-12, "the interface is at rest");
    }

    #[test]
    fn acoustic_limit_matches_linear_acoustics() {
        // A weak jump in pressure with no velocity jump: u* = Δp/(2ρc), p* = mean.
        let l = Side { p: 1.0 + 1e-3, u: 0.0, rho: 1.0, c: 2.0, s: 1.2 };
        let r = Side { p: 1.0, ..l };
        let (dp, du, _) = interface(l, r, l.p, 0.0, Q);
        assert!((dp + 0.5e-3).abs() < 1e-15 && (du - 1e-3 / 4.0).abs() < 1e-15);
    }

    #[test]
    fn a_strong_piston_drives_the_ideal_gas_shock() {
        // Cold gas (γ = 5/3) under a sudden pressure P: the face moves at the piston speed
        // of the exact strong shock, P = ρ0 (γ+1)/2 u², u = √(2P/((γ+1)ρ0)).
        let g: f64 = 5.0 / 3.0;
        let l = Side { p: 0.0, u: 0.0, rho: 0.1, c: 0.0, s: 0.5 * (g + 1.0) };
        let big_p = 5.7e7;
        let (du, w) = piston(l, big_p, Q);
        let exact = (2.0 * big_p / ((g + 1.0) * 0.1)).sqrt();
        assert!((w - exact).abs() < 1e-9 * exact && du == -w, "{w} vs {exact}");
        // A weak push is acoustic, Δ = Δp/(ρc), to the quadratic term's s Δ/c ≈ 10⁻⁵;
        // no push, no motion.
        let l = Side { p: 1e5, c: 1200.0, ..l };
        let (_, w) = piston(l, 1e5 + 1.0, Q);
        assert!((w - 1.0 / (0.1 * 1200.0)).abs() < 3e-5 * w, "{w}");
        assert_eq!(piston(l, 0.5e5, Q), (0.0, 0.0));
    }

    #[test]
    fn limiter_is_exact_for_equal_slopes_and_zero_at_extrema() {
        assert_eq!(limited(0.5, 0.5), 0.5);
        assert_eq!(limited(0.5, -0.1), 0.0);
        assert_eq!(limited(0.5, 0.2), 0.2);
    }
}
