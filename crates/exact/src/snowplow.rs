//! The snowplow model of a Z-pinch implosion (Rosenbluth 1954; `../shared/data/plasma.md`):
//! a thin current sheet at radius `r(t)` sweeps up all the gas it passes,
//!
//! ```text
//!   d/dt [ M(r) dr/dt ] = −μ0 I(t)² / (4π r),      M(r) = π ρ0 (R0² − r²),
//! ```
//!
//! per unit length (SI: kg/m, A, m, s), starting at rest at `R0`. The magnetic pressure
//! `μ0 I²/(8π² r²)` on the sheet's area `2π r` gives the force. Integrated for the
//! momentum `P = M dr/dt` and `r` with fourth-order Runge–Kutta in fixed steps, until
//! the sheet reaches `r_min`.

/// `(t, r)` samples (s, m) of the sheet from rest at `r0` until it reaches `r_min` or
/// the time `t_end`, in `steps` equal steps of `t_end/steps`; `current(t)` in A.
pub fn trajectory(
    rho0: f64,
    r0: f64,
    current: impl Fn(f64) -> f64,
    r_min: f64,
    t_end: f64,
    steps: usize,
) -> Vec<(f64, f64)> {
    let mu0 = 1.256_637_062_12e-6;
    let pi = std::f64::consts::PI;
    let mass = |r: f64| pi * rho0 * (r0 * r0 - r * r);
    // State (r, P): dr/dt = P/M, dP/dt = −μ0 I²/(4π r). The sheet starts a millionth
    // of R0 in, at rest: with no mass swept, dr/dt = P/M is 0/0 at R0 itself, and the
    // momentum the force gives is independent of that tiny start (dP/dt depends on r
    // alone through 1/r).
    let rate = |t: f64, (r, p): (f64, f64)| {
        let i = current(t);
        (p / mass(r), -mu0 * i * i / (4.0 * pi * r))
    };
    let dt = t_end / steps as f64;
    let mut out = vec![(0.0, r0)];
    let (mut t, mut s) = (0.0, (r0 * (1.0 - 1e-6), 0.0));
    for _ in 0..steps {
        let k1 = rate(t, s);
        let k2 = rate(t + 0.5 * dt, (s.0 + 0.5 * dt * k1.0, s.1 + 0.5 * dt * k1.1));
        let k3 = rate(t + 0.5 * dt, (s.0 + 0.5 * dt * k2.0, s.1 + 0.5 * dt * k2.1));
        let k4 = rate(t + dt, (s.0 + dt * k3.0, s.1 + dt * k3.1));
        s = (
            s.0 + dt / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0),
            s.1 + dt / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1),
        );
        t += dt;
        out.push((t, s.0));
        if s.0 <= r_min {
            break;
        }
    }
    out
}

/// The time (s) at which the sheet of `trajectory` first reaches radius `r` (linear
/// between samples), if it does.
pub fn time_at(samples: &[(f64, f64)], r: f64) -> Option<f64> {
    samples.windows(2).find(|w| w[0].1 >= r && w[1].1 <= r).map(|w| {
        let f = if w[0].1 != w[1].1 { (w[0].1 - r) / (w[0].1 - w[1].1) } else { 0.0 };
        w[0].0 + f * (w[1].0 - w[0].0)
    })
}

/// The radius (m) of the sheet at time `t` (s), linear between samples; `None` after
/// the last sample.
pub fn radius_at(samples: &[(f64, f64)], t: f64) -> Option<f64> {
    samples.windows(2).find(|w| w[0].0 <= t && t <= w[1].0).map(|w| {
        let f = (t - w[0].0) / (w[1].0 - w[0].0);
        w[0].1 + f * (w[1].1 - w[0].1)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Constant current: the collapse to 0.01 R0 at τ = 0.925 in units of
    /// T = 2π R0² √(ρ0/μ0)/I (plasma.md).
    #[test]
    fn constant_current_collapses_at_the_tabulated_time() {
        let (rho0, r0, i) = (0.1f64, 0.025f64, 1.0e6f64);
        let mu0 = 1.256_637_062_12e-6;
        let unit = 2.0 * std::f64::consts::PI * r0 * r0 * (rho0 / mu0).sqrt() / i;
        let s = trajectory(rho0, r0, |_| i, 0.005 * r0, 2.0 * unit, 200_000);
        let tau = time_at(&s, 0.01 * r0).expect("collapses") / unit;
        assert!((tau - 0.925).abs() < 0.005, "tau = {tau}");
    }

    /// The seed's pinch with its current pulse: the radii at the times of plasma.md.
    #[test]
    fn the_seed_pinch_passes_the_tabulated_radii() {
        let current = |t: f64| {
            if t < 100e-9 {
                0.75e6 * (1.0 - (std::f64::consts::PI * t / 100e-9).cos())
            } else {
                1.5e6 * (1.0 - (t - 100e-9) / 900e-9)
            }
        };
        let s = trajectory(0.1, 0.025, current, 0.001, 1.5e-6, 150_000);
        for (f, t) in [(0.9, 0.163e-6), (0.5, 0.574e-6), (0.25, 0.841e-6), (0.1, 1.008e-6)] {
            let got = time_at(&s, f * 0.025).expect("reaches");
            assert!((got / t - 1.0).abs() < 0.01, "r = {f} R0 at {got} s, tabulated {t} s");
        }
    }
}
