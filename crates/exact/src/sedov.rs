//! Sedov–Taylor point-blast similarity solution (standard case: uniform ambient density,
//! zero ambient pressure) for planar (`j = 1`), cylindrical (`j = 2`) and spherical
//! (`j = 3`) geometry and an ideal gas `p = (γ − 1) ρ e`.
//!
//! References: L. I. Sedov, *Similarity and Dimensional Methods in Mechanics*, ch. IV;
//! J. R. Kamm, "Evaluation of the Sedov–von Neumann–Taylor blast wave solution",
//! LA-UR-00-6055 (2000); J. R. Kamm & F. X. Timmes, "On efficient generation of
//! numerically robust Sedov solutions", LA-UR-07-2849 (2007).
//!
//! Units: SI (ρ0 in kg/m³, r in m, t in s). The blast energy `E` is the total energy in
//! J for `j = 3`, the energy per unit length in J/m for `j = 2` and the energy per unit
//! area in J/m² for `j = 1`. Planar convention (Kamm's, and that of the tabulated
//! α = 0.5387 for γ = 1.4): `E` is the energy of ONE side, `0 < x < r_s`; a blast in the
//! middle of a slab `−r_s < x < r_s` carries `2E` per unit area in total, while a blast
//! against a reflecting wall at `x = 0` carries `E`. `alpha` and the similarity functions
//! are dimensionless.
//!
//! The shock radius and speed are
//!
//! ```text
//! r_s(t) = (E t² / (α ρ0))^(1/(j+2)),    U_s = dr_s/dt = 2 r_s / ((j + 2) t),
//! ```
//!
//! and the strong-shock values are `ρ2 = ρ0 (γ+1)/(γ−1)`, `u2 = 2 U_s/(γ+1)`,
//! `p2 = 2 ρ0 U_s²/(γ+1)`. Behind the shock, with `λ = r/r_s`, `u = u2 f(λ)`,
//! `ρ = ρ2 g(λ)`, `p = p2 h(λ)`. Kamm's closed-form solution for the standard case (Kamm
//! 2000; ambient density exponent `w = 0`) is parametric in the similarity velocity `V = u t / r`,
//! which runs from `V2 = 4/((j+2)(γ+1))` at the shock to `V0 = 2/((j+2)γ)` at the centre:
//!
//! ```text
//! a0 = 2/(j+2),                     a2 = (1−γ)/(2(γ−1)+j),     a3 = j/(2(γ−1)+j),
//! a1 = (j+2)γ/(2+j(γ−1)) · [2j(2−γ)/(γ(j+2)²) − a2],
//! a4 = (j+2) a1/(2−γ),              a5 = −2/(2−γ),
//! a = (j+2)(γ+1)/4,  b = (γ+1)/(γ−1),  c = (j+2)γ/2,  e = (2+j(γ−1))/2,
//! d = (j+2)(γ+1)/((j+2)(γ+1) − 2(2+j(γ−1))),
//! x1 = a V,  x2 = b (c V − 1),  x3 = d (1 − e V),  x4 = b (1 − c V/γ),
//! λ = x1^(−a0) x2^(−a2) x3^(−a1),
//! f = x1 λ,   g = x2^a3 x3^a4 x4^a5,   h = x1^(a0 j) x3^(a4 − 2 a1) x4^(1 + a5).
//! ```
//!
//! All `x_i` equal 1 at the shock; `x2 → 0` at the centre. Because `c V − 1` cancels
//! catastrophically near the centre, the code uses `y = ln x2 ∈ (−∞, 0]` as the parameter
//! (`V = (1 + e^y / b)/c`) and evaluates all powers in logarithms; `λ(y)` is inverted by a
//! bracketed Newton iteration. The energy integral
//!
//! ```text
//! E = α ρ0 r_s^(j+2) / t²,   α = 8 σ_j J / ((γ² − 1)(j + 2)²),
//! J = ∫_0^1 (g f² + h) λ^(j−1) dλ,   σ_1 = 1 (one side), σ_2 = 2π, σ_3 = 4π,
//! ```
//!
//! is computed by Gauss–Legendre quadrature in `τ = x2^(1/m)`, `m = 1/(j q)`,
//! `q = −a2`; in that variable `λ^j ∝ τ` near the centre and the integrable endpoint
//! singularity of the integrand in `V` disappears.
//!
//! Supported: `1 < γ < 2` (γ = 2 is the singular case `j(2 − γ) = w` of Kamm–Timmes;
//! γ > 2 is not implemented).

use std::f64::consts::PI;
use std::fmt;

/// Why [`Sedov::new`] rejected its arguments.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SedovError {
    /// The geometry index must be 1 (planar), 2 (cylindrical) or 3 (spherical).
    InvalidGeometry(u32),
    /// γ must lie in the open interval (1, 2).
    UnsupportedGamma(f64),
    /// The ambient density must be finite and positive.
    InvalidDensity(f64),
    /// The blast energy must be finite and positive.
    InvalidEnergy(f64),
}

impl fmt::Display for SedovError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::InvalidGeometry(j) => {
                write!(f, "geometry index must be 1, 2 or 3, got {j}")
            }
            Self::UnsupportedGamma(g) => write!(f, "the Sedov solution is implemented for 1 < gamma < 2 only, got {g}"),
            Self::InvalidDensity(rho) => {
                write!(f, "ambient density must be positive and finite, got {rho}")
            }
            Self::InvalidEnergy(e) => {
                write!(f, "blast energy must be positive and finite, got {e}")
            }
        }
    }
}

impl std::error::Error for SedovError {}

/// Hydrodynamic state at one point of the Sedov solution.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SedovState {
    /// Density (kg/m³).
    pub rho: f64,
    /// Radial (outward) velocity (m/s).
    pub u: f64,
    /// Pressure (Pa).
    pub p: f64,
    /// Specific internal energy (J/kg); `+∞` where the density vanishes (at the centre).
    pub e: f64,
}

/// Constants of Kamm's closed-form solution for one `(j, γ)` (see the module comment).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Coefficients {
    a0: f64,
    a1: f64,
    a2: f64,
    a3: f64,
    a4: f64,
    a5: f64,
    a: f64,
    b: f64,
    c: f64,
    d: f64,
    e: f64,
}

impl Coefficients {
    fn new(j: f64, gamma: f64) -> Self {
        let g = gamma;
        let a0 = 2.0 / (j + 2.0);
        let a2 = (1.0 - g) / (2.0 * (g - 1.0) + j);
        let a1 = (j + 2.0) * g / (2.0 + j * (g - 1.0)) * (2.0 * j * (2.0 - g) / (g * (j + 2.0).powi(2)) - a2);
        let a3 = j / (2.0 * (g - 1.0) + j);
        let a4 = (j + 2.0) * a1 / (2.0 - g);
        let a5 = -2.0 / (2.0 - g);
        let a = (j + 2.0) * (g + 1.0) / 4.0;
        let b = (g + 1.0) / (g - 1.0);
        let c = (j + 2.0) * g / 2.0;
        let d = (j + 2.0) * (g + 1.0) / ((j + 2.0) * (g + 1.0) - 2.0 * (2.0 + j * (g - 1.0)));
        let e = (2.0 + j * (g - 1.0)) / 2.0;
        Self { a0, a1, a2, a3, a4, a5, a, b, c, d, e }
    }
}

/// The similarity solution at one value of the parameter `y = ln x2`.
#[derive(Clone, Copy, Debug)]
struct Point {
    /// Similarity velocity `V = u t / r`.
    v: f64,
    ln_lambda: f64,
    /// `d ln λ / d y`.
    dln_lambda: f64,
    ln_g: f64,
    ln_h: f64,
}

/// Number of Gauss–Legendre nodes per panel of the energy quadrature.
const GAUSS_NODES: usize = 16;
/// The panels are `[2^-(k+1), 2^-k]`, k < GRADED_PANELS, and `[0, 2^-GRADED_PANELS]`,
/// each split into `SPLIT` equal parts.
const GRADED_PANELS: i32 = 40;
const SPLIT: usize = 4;
/// Maximum number of steps when inverting `λ(y)`; bisection alone needs fewer.
const MAX_ITERATIONS: usize = 300;

/// The Sedov–Taylor solution for one geometry, gas and blast energy.
#[derive(Clone, Debug, PartialEq)]
pub struct Sedov {
    j: u32,
    gamma: f64,
    rho0: f64,
    energy: f64,
    alpha: f64,
    coeffs: Coefficients,
}

impl Sedov {
    /// Sets up the solution for geometry `j` (1 planar, 2 cylindrical, 3 spherical), ratio
    /// of specific heats `gamma` (1 < γ < 2), ambient density `rho0` (kg/m³) and blast
    /// energy `energy` (J, J/m, J/m² for j = 3, 2, 1; planar: one side of the plane, see
    /// the module comment); computes the energy constant α.
    pub fn new(j: u32, gamma: f64, rho0: f64, energy: f64) -> Result<Self, SedovError> {
        if !(1..=3).contains(&j) {
            return Err(SedovError::InvalidGeometry(j));
        }
        if !(gamma > 1.0 && gamma < 2.0) {
            return Err(SedovError::UnsupportedGamma(gamma));
        }
        if !(rho0.is_finite() && rho0 > 0.0) {
            return Err(SedovError::InvalidDensity(rho0));
        }
        if !(energy.is_finite() && energy > 0.0) {
            return Err(SedovError::InvalidEnergy(energy));
        }
        // The similarity functions do not depend on α, which is filled in from them below.
        let mut sedov =
            Self { j, gamma, rho0, energy, alpha: f64::NAN, coeffs: Coefficients::new(f64::from(j), gamma) };
        let c = sedov.coeffs;
        let integral = sedov.integrate_over_lambda(|pt| {
            let f = c.a * pt.v * pt.ln_lambda.exp();
            pt.ln_g.exp() * f * f + pt.ln_h.exp()
        });
        let sigma = match j {
            1 => 1.0,
            2 => 2.0 * PI,
            _ => 4.0 * PI,
        };
        let jf = f64::from(j);
        sedov.alpha = 8.0 * sigma * integral / ((gamma * gamma - 1.0) * (jf + 2.0).powi(2));
        Ok(sedov)
    }

    /// The dimensionless energy constant α in `E = α ρ0 r_s^(j+2) / t²`.
    pub fn alpha(&self) -> f64 {
        self.alpha
    }

    /// Shock radius `r_s = (E t² / (α ρ0))^(1/(j+2))` (m) at time `t` (s) (0 for `t ≤ 0`).
    pub fn shock_radius(&self, t: f64) -> f64 {
        if t <= 0.0 {
            return 0.0;
        }
        (self.energy * t * t / (self.alpha * self.rho0)).powf(1.0 / (f64::from(self.j) + 2.0))
    }

    /// The state at distance `r` (m) from the blast centre (the sign of `r` is ignored;
    /// `u` is the outward radial velocity) at time `t` (s). Outside the shock, and for
    /// `t ≤ 0`, this is the ambient state `(ρ0, 0, 0, 0)`; at `r = r_s` it is the
    /// post-shock state. NaN arguments give a NaN state.
    pub fn state(&self, r: f64, t: f64) -> SedovState {
        if r.is_nan() || t.is_nan() {
            return SedovState { rho: f64::NAN, u: f64::NAN, p: f64::NAN, e: f64::NAN };
        }
        let ambient = SedovState { rho: self.rho0, u: 0.0, p: 0.0, e: 0.0 };
        let r = r.abs();
        let r_shock = self.shock_radius(t);
        if t <= 0.0 || r > r_shock {
            return ambient;
        }
        let g = self.gamma;
        let shock_speed = 2.0 * r_shock / ((f64::from(self.j) + 2.0) * t);
        let rho2 = self.rho0 * (g + 1.0) / (g - 1.0);
        let p2 = 2.0 * self.rho0 * shock_speed * shock_speed / (g + 1.0);
        let pt = self.point(self.invert_lambda((r / r_shock).ln()));
        let rho = rho2 * pt.ln_g.exp();
        let p = p2 * pt.ln_h.exp();
        let e = (p2 / ((g - 1.0) * rho2)).ln() + pt.ln_h - pt.ln_g;
        SedovState { rho, u: pt.v * r / t, p, e: e.exp() }
    }

    /// The solution at parameter `y = ln x2 ≤ 0` (`y = −∞` is the centre).
    fn point(&self, y: f64) -> Point {
        let c = &self.coeffs;
        let x2 = y.exp();
        let v = (1.0 + x2 / c.b) / c.c;
        let ln_x1 = (c.a * v).ln();
        let x3 = c.d * (1.0 - c.e * v);
        let ln_x3 = x3.ln();
        let ln_x4 = (c.b * (1.0 - c.c * v / self.gamma)).ln();
        // The x2 factors enter as multiples of y, which also covers the centre, y = −∞.
        let ln_lambda = -c.a0 * ln_x1 - c.a2 * y - c.a1 * ln_x3;
        let dln_lambda = -c.a2 + x2 / (c.b * c.c) * (-c.a0 / v + c.a1 * c.d * c.e / x3);
        let ln_g = c.a3 * y + c.a4 * ln_x3 + c.a5 * ln_x4;
        let ln_h = c.a0 * f64::from(self.j) * ln_x1 + (c.a4 - 2.0 * c.a1) * ln_x3 + (1.0 + c.a5) * ln_x4;
        Point { v, ln_lambda, dln_lambda, ln_g, ln_h }
    }

    /// The parameter `y ≤ 0` with `ln λ(y) = ln_lambda` (`ln_lambda ≤ 0`). `ln λ(y)` is
    /// increasing, ≈ `q y` for `y → −∞`, and 0 at `y = 0`.
    fn invert_lambda(&self, ln_lambda: f64) -> f64 {
        if ln_lambda == f64::NEG_INFINITY {
            return f64::NEG_INFINITY;
        }
        let q = -self.coeffs.a2;
        let residual = |y: f64| self.point(y).ln_lambda - ln_lambda;
        let mut hi = 0.0;
        let mut lo = ln_lambda / q - 1.0;
        for _ in 0..MAX_ITERATIONS {
            if residual(lo) < 0.0 {
                break;
            }
            hi = lo;
            lo = 2.0 * lo - 1.0;
        }
        let mut y = (ln_lambda / q).clamp(lo, hi);
        for _ in 0..MAX_ITERATIONS {
            let pt = self.point(y);
            let res = pt.ln_lambda - ln_lambda;
            if res == 0.0 {
                break;
            }
            if res < 0.0 {
                lo = y;
            } else {
                hi = y;
            }
            let newton = y - res / pt.dln_lambda;
            let next = if newton > lo && newton < hi { newton } else { 0.5 * (lo + hi) };
            let converged = (next - y).abs() <= 1e-15 * (1.0 + y.abs());
            y = next;
            if converged {
                break;
            }
        }
        y
    }

    /// `∫_0^1 F λ^(j−1) dλ` for a function `F` of the similarity point, by composite
    /// Gauss–Legendre quadrature in `τ` (`x2 = τ^m`, see the module comment), where
    /// `λ^(j−1) dλ = (λ^j / τ) m (d ln λ/dy) dτ` with `λ^j/τ` finite at `τ = 0`.
    fn integrate_over_lambda(&self, integrand: impl Fn(&Point) -> f64) -> f64 {
        let j = f64::from(self.j);
        let m = 1.0 / (j * -self.coeffs.a2);
        let (nodes, weights) = gauss_legendre(GAUSS_NODES);
        let mut edges = vec![0.0];
        edges.extend((0..=GRADED_PANELS).rev().map(|k| 0.5_f64.powi(k)));
        let mut sum = 0.0;
        for panel in edges.windows(2) {
            let width = (panel[1] - panel[0]) / SPLIT as f64;
            for s in 0..SPLIT {
                let start = panel[0] + width * s as f64;
                for (x, w) in nodes.iter().zip(&weights) {
                    let tau = start + 0.5 * width * (x + 1.0);
                    let pt = self.point(m * tau.ln());
                    let lambda_j_over_tau = (j * pt.ln_lambda - tau.ln()).exp();
                    sum += 0.5 * width * w * integrand(&pt) * lambda_j_over_tau * m * pt.dln_lambda;
                }
            }
        }
        sum
    }
}

/// Nodes and weights of the `n`-point Gauss–Legendre rule on [−1, 1], from Newton's method
/// on the Legendre polynomial `P_n` (three-term recurrence).
fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    let nf = n as f64;
    let mut nodes = Vec::with_capacity(n);
    let mut weights = Vec::with_capacity(n);
    for i in 0..n {
        let mut x = (PI * (i as f64 + 0.75) / (nf + 0.5)).cos();
        let mut derivative = 1.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, x);
            for k in 2..=n {
                let kf = k as f64;
                let p2 = ((2.0 * kf - 1.0) * x * p1 - (kf - 1.0) * p0) / kf;
                p0 = p1;
                p1 = p2;
            }
            derivative = nf * (x * p1 - p0) / (x * x - 1.0);
            let dx = p1 / derivative;
            x -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        nodes.push(x);
        weights.push(2.0 / ((1.0 - x * x) * derivative * derivative));
    }
    (nodes, weights)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_legendre_integrates_polynomials_exactly() {
        let (x, w) = gauss_legendre(GAUSS_NODES);
        // ∫_{−1}^{1} t^k dt = 2/(k+1) for even k, 0 for odd k, exact up to degree 2n − 1.
        for k in 0..(2 * GAUSS_NODES as i32) {
            let sum: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(k)).sum();
            let exact = if k % 2 == 0 { 2.0 / (k as f64 + 1.0) } else { 0.0 };
            assert!((sum - exact).abs() < 1e-14, "degree {k}: {sum} vs {exact}");
        }
    }

    /// Published constants. Spherical, γ = 1.4: the Kamm & Timmes standard case puts the
    /// shock at r = 1 at t = 1 (ρ0 = 1) with E = 0.851072, so α = 0.851072 (six digits).
    /// Spherical, γ = 5/3: ξ0 = α^(−1/5) = 1.15167 is the value quoted in the
    /// astrophysical literature (six digits).
    #[test]
    fn spherical_alpha_matches_published_values() {
        let s = Sedov::new(3, 1.4, 1.0, 1.0).unwrap();
        assert!((s.alpha() - 0.851072).abs() < 1e-6, "alpha = {}", s.alpha());
        let s = Sedov::new(3, 5.0 / 3.0, 1.0, 1.0).unwrap();
        let xi0 = s.alpha().powf(-0.2);
        assert!((xi0 - 1.15167).abs() < 5e-6, "xi0 = {xi0}");
    }

    /// Kamm & Timmes' planar and cylindrical standard cases (γ = 1.4, ρ0 = 1, t = 1):
    /// E = 0.0673185 for r_s = 0.5 and E = 0.311357 for r_s = 0.75, i.e. α = 0.538548 and
    /// 0.984042. These energies are accurate to a few 1e-4 only: the converged constants are
    /// 0.5387428 and 0.9840740 (this closed form and the independent ODE integration in
    /// `alpha_agrees_with_direct_integration_of_the_similarity_odes` agree to 1e-7, and the
    /// ExactPack cylindrical profile in tests/data, generated with E = 0.311357, has its
    /// shock at 0.749994, not 0.75, as this α predicts). The check is therefore at the
    /// 5e-4 level; it still pins the planar one-sided energy convention (a factor of 2).
    #[test]
    fn planar_and_cylindrical_alpha_match_kamm_timmes_standard_energies() {
        for (j, alpha) in [(1, 0.0673185 / 0.5_f64.powi(3)), (2, 0.311357 / 0.75_f64.powi(4))] {
            let s = Sedov::new(j, 1.4, 1.0, 1.0).unwrap();
            let rel = (s.alpha() - alpha).abs() / alpha;
            assert!(rel < 5e-4, "j = {j}: alpha = {} vs {alpha}", s.alpha());
        }
    }

    /// α from a second, independent method: the similarity ODEs of the Euler equations in
    /// `s = ln λ` (u = (r/t) U, ρ = ρ0 G, p = ρ0 (r/t)² H, δ = 2/(j+2), a = U − δ):
    ///
    /// ```text
    /// a G_s/G + U_s = −j U,   a U_s + (H/G) H_s/H = U − U² − 2H/G,
    /// a (H_s/H − γ G_s/G) = 2 (1 − U),
    /// ```
    ///
    /// integrated by RK4 from the strong-shock state at s = 0 down to s = −24/j, with
    /// `α = σ_j ∫ (G U²/2 + H/(γ−1)) λ^(j+2) ds` by Simpson's rule. The integrand decays
    /// like λ^j = e^(j s), so the truncation costs e^(−24) ≈ 4e−11; going further is
    /// pointless because the centre is approached along an unstable direction of the
    /// ODEs (perturbations of U grow like λ^(−j)), which amplifies round-off.
    #[test]
    fn alpha_agrees_with_direct_integration_of_the_similarity_odes() {
        fn derivatives(y: [f64; 3], j: f64, gamma: f64) -> [f64; 3] {
            let [u, ln_g, ln_h] = y;
            let a = u - 2.0 / (j + 2.0);
            let w = (ln_h - ln_g).exp();
            let du = (u - u * u - 2.0 * w + w * (gamma * j * u + 2.0 * (u - 1.0)) / a) / (a - w * gamma / a);
            let dln_g = (-j * u - du) / a;
            let dln_h = gamma * dln_g + 2.0 * (1.0 - u) / a;
            [du, dln_g, dln_h]
        }
        for gamma in [1.4, 5.0 / 3.0] {
            for j in 1..=3 {
                let jf = f64::from(j);
                let delta = 2.0 / (jf + 2.0);
                let mut y = [
                    2.0 * delta / (gamma + 1.0),
                    ((gamma + 1.0) / (gamma - 1.0)).ln(),
                    (2.0 * delta * delta / (gamma + 1.0)).ln(),
                ];
                let steps = 200_000;
                let h = -24.0 / jf / steps as f64;
                let energy = |s: f64, y: [f64; 3]| {
                    let [u, ln_g, ln_h] = y;
                    (0.5 * ln_g.exp() * u * u + ln_h.exp() / (gamma - 1.0)) * ((jf + 2.0) * s).exp()
                };
                let mut sum = energy(0.0, y);
                for i in 1..=steps {
                    let step = |y: [f64; 3], k: [f64; 3], f: f64| {
                        [y[0] + f * h * k[0], y[1] + f * h * k[1], y[2] + f * h * k[2]]
                    };
                    let k1 = derivatives(y, jf, gamma);
                    let k2 = derivatives(step(y, k1, 0.5), jf, gamma);
                    let k3 = derivatives(step(y, k2, 0.5), jf, gamma);
                    let k4 = derivatives(step(y, k3, 1.0), jf, gamma);
                    for c in 0..3 {
                        y[c] += h / 6.0 * (k1[c] + 2.0 * k2[c] + 2.0 * k3[c] + k4[c]);
                    }
                    let weight = if i == steps {
                        1.0
                    } else if i % 2 == 1 {
                        4.0
                    } else {
                        2.0
                    };
                    sum += weight * energy(h * i as f64, y);
                }
                let sigma = [1.0, 2.0 * PI, 4.0 * PI][j as usize - 1];
                let alpha_ode = sigma * sum * h.abs() / 3.0;
                let s = Sedov::new(j, gamma, 1.0, 1.0).unwrap();
                let rel = (s.alpha() - alpha_ode).abs() / alpha_ode;
                assert!(rel < 1e-9, "j = {j}, gamma = {gamma}: {} vs ODE {alpha_ode}", s.alpha());
            }
        }
    }

    /// The mass behind the shock equals the ambient mass swept up:
    /// `∫_0^1 g λ^(j−1) dλ = ρ0 / (j ρ2) = (γ − 1)/((γ + 1) j)`.
    #[test]
    fn swept_up_mass_is_conserved() {
        for gamma in [1.4, 5.0 / 3.0, 1.1, 1.9] {
            for j in 1..=3 {
                let s = Sedov::new(j, gamma, 1.0, 1.0).unwrap();
                let mass = s.integrate_over_lambda(|pt| pt.ln_g.exp());
                let exact = (gamma - 1.0) / ((gamma + 1.0) * f64::from(j));
                assert!((mass - exact).abs() < 1e-10 * exact, "j = {j}, gamma = {gamma}: {mass}");
            }
        }
    }

    #[test]
    fn post_shock_state_is_the_strong_shock_jump() {
        for gamma in [1.4, 5.0 / 3.0] {
            for j in 1..=3 {
                let rho0 = 2.5;
                let s = Sedov::new(j, gamma, rho0, 3.0).unwrap();
                let t = 0.7;
                let rs = s.shock_radius(t);
                let us = 2.0 * rs / ((f64::from(j) + 2.0) * t);
                let st = s.state(rs, t);
                let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
                assert!(rel(st.rho, rho0 * (gamma + 1.0) / (gamma - 1.0)) < 1e-12);
                assert!(rel(st.u, 2.0 * us / (gamma + 1.0)) < 1e-12);
                assert!(rel(st.p, 2.0 * rho0 * us * us / (gamma + 1.0)) < 1e-12);
                assert!(rel(st.e, st.p / ((gamma - 1.0) * st.rho)) < 1e-12);
                let outside = s.state(rs * (1.0 + 1e-12), t);
                assert_eq!(outside, SedovState { rho: rho0, u: 0.0, p: 0.0, e: 0.0 });
            }
        }
    }

    /// `r_s = (E t² / (α ρ0))^(1/(j+2))`, checked through `E = α ρ0 r_s^(j+2)/t²`.
    #[test]
    fn shock_radius_follows_the_energy_scaling() {
        let s = Sedov::new(3, 1.4, 2.0, 5.0).unwrap();
        let t = 0.3;
        let rs = s.shock_radius(t);
        assert!((s.alpha() * 2.0 * rs.powi(5) / (t * t) - 5.0).abs() < 1e-12);
        assert_eq!(s.shock_radius(0.0), 0.0);
    }

    /// The total energy of the profile, integrated in r with a fine midpoint rule that is
    /// independent of the quadrature defining α, equals E.
    #[test]
    fn profile_carries_the_blast_energy() {
        for gamma in [1.4, 5.0 / 3.0] {
            for j in 1..=3 {
                let energy = 0.8;
                let s = Sedov::new(j, gamma, 1.3, energy).unwrap();
                let t = 0.5;
                let rs = s.shock_radius(t);
                let n = 200_000;
                let dr = rs / n as f64;
                let total: f64 = (0..n)
                    .map(|i| {
                        let r = (i as f64 + 0.5) * dr;
                        let st = s.state(r, t);
                        let measure = match j {
                            1 => 1.0,
                            2 => 2.0 * PI * r,
                            _ => 4.0 * PI * r * r,
                        };
                        (0.5 * st.rho * st.u * st.u + st.p / (gamma - 1.0)) * measure * dr
                    })
                    .sum();
                assert!((total - energy).abs() < 1e-6 * energy, "j = {j}, gamma = {gamma}: {total}");
            }
        }
    }

    /// The profile solves the Euler equations: with centred differences in r and t the
    /// residuals of mass, momentum and entropy conservation vanish to truncation error.
    #[test]
    fn profile_satisfies_the_euler_equations() {
        for gamma in [1.4, 5.0 / 3.0] {
            for j in 1..=3 {
                let s = Sedov::new(j, gamma, 1.0, 1.0).unwrap();
                let t = 1.0;
                let rs = s.shock_radius(t);
                let h = 1e-5;
                let k = f64::from(j) - 1.0;
                for lambda in [0.5, 0.7, 0.9, 0.97] {
                    let r = lambda * rs;
                    let st = s.state(r, t);
                    let d_dr = |f: &dyn Fn(&SedovState, f64) -> f64| {
                        (f(&s.state(r + h, t), r + h) - f(&s.state(r - h, t), r - h)) / (2.0 * h)
                    };
                    let d_dt =
                        |f: &dyn Fn(&SedovState) -> f64| (f(&s.state(r, t + h)) - f(&s.state(r, t - h))) / (2.0 * h);
                    // ∂ρ/∂t + r^−(j−1) ∂(r^(j−1) ρ u)/∂r = 0
                    let mass = d_dt(&|q| q.rho) + d_dr(&|q, x| x.powf(k) * q.rho * q.u) / r.powf(k);
                    // ∂u/∂t + u ∂u/∂r + (1/ρ) ∂p/∂r = 0
                    let momentum = d_dt(&|q| q.u) + st.u * d_dr(&|q, _| q.u) + d_dr(&|q, _| q.p) / st.rho;
                    // ∂s/∂t + u ∂s/∂r = 0 with s = ln(p ρ^−γ)
                    let entropy = |q: &SedovState| (q.p * q.rho.powf(-gamma)).ln();
                    let adiabatic = d_dt(&entropy) + st.u * d_dr(&|q, _| entropy(q));
                    let scale_mass = st.rho * st.u / r;
                    let scale_momentum = st.u * st.u / r;
                    let scale_entropy = st.u / r;
                    let what = format!("j = {j}, gamma = {gamma}, lambda = {lambda}");
                    assert!(mass.abs() < 1e-6 * scale_mass, "{what}: mass {mass}");
                    assert!(momentum.abs() < 1e-6 * scale_momentum, "{what}: momentum {momentum}");
                    assert!(adiabatic.abs() < 1e-6 * scale_entropy, "{what}: entropy {adiabatic}");
                }
            }
        }
    }

    #[test]
    fn centre_has_zero_density_and_finite_pressure() {
        let s = Sedov::new(3, 1.4, 1.0, 1.0).unwrap();
        let centre = s.state(0.0, 1.0);
        let near = s.state(1e-8, 1.0);
        assert_eq!(centre.rho, 0.0);
        assert_eq!(centre.u, 0.0);
        assert_eq!(centre.e, f64::INFINITY);
        assert!(centre.p > 0.0 && (near.p - centre.p).abs() < 1e-12 * centre.p);
        // ρ ∝ r^(j/(γ−1)) near the centre: ρ(2r)/ρ(r) = 2^7.5 for j = 3, γ = 1.4.
        let ratio = s.state(2e-3, 1.0).rho / s.state(1e-3, 1.0).rho;
        assert!((ratio / 2_f64.powf(7.5) - 1.0).abs() < 1e-6, "{ratio}");
    }

    #[test]
    fn invalid_input_is_an_error() {
        assert_eq!(Sedov::new(0, 1.4, 1.0, 1.0), Err(SedovError::InvalidGeometry(0)));
        assert_eq!(Sedov::new(4, 1.4, 1.0, 1.0), Err(SedovError::InvalidGeometry(4)));
        assert_eq!(Sedov::new(3, 2.0, 1.0, 1.0), Err(SedovError::UnsupportedGamma(2.0)));
        assert_eq!(Sedov::new(3, 1.0, 1.0, 1.0), Err(SedovError::UnsupportedGamma(1.0)));
        assert_eq!(Sedov::new(3, 1.4, -1.0, 1.0), Err(SedovError::InvalidDensity(-1.0)));
        assert!(matches!(Sedov::new(3, 1.4, 1.0, f64::NAN), Err(SedovError::InvalidEnergy(_))));
    }
}
