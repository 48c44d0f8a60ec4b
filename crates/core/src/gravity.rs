//! Gravity (spec §4): a uniform field for local impacts, and the self-gravity of the
//! particles' own mass for whole planets.
//!
//! - **Uniform** (§4a): `g⃗ = (0, −g)`, along −y (−z in RZ), `g` in m/s². Potential
//!   energy `Σ m g y` (J per unit depth in planar runs, J in RZ).
//! - **Self-gravity** (§4b, axisymmetric runs only): the potential of the rings about
//!   the centre `(0, z_c)` on the axis, expanded in Legendre polynomials up to `order`
//!   (0 is the monopole, `g(R) = G m(<R)/R²` towards the centre, consistent with the
//!   hydrostatic state (54); higher orders for an impactor that is a sizeable part of
//!   the planet). With `R, μ = cos θ` of each ring about the centre,
//!
//!   ```text
//!   Φ(R, μ) = −G Σ_l P_l(μ) [ R^−(l+1) A_l(R) + R^l B_l(R) ],
//!   A_l(R) = Σ_{R_k < R} m_k R_k^l P_l(μ_k),   B_l(R) = Σ_{R_k > R} m_k R_k^−(l+1) P_l(μ_k),
//!   ```
//!
//!   exact for axisymmetric mass (a ring has one `R` and one `μ`), and `g⃗ = −∇Φ`. The
//!   A ring's mass is spread evenly over the radii `R ± h/2` (its spacing `h`): a point
//!   estimate of `m(<R)` would jump by a whole ring's mass between neighbours at
//!   nearly the same radius (1.5 h/R of the enclosed mass), the spread one changes
//!   smoothly, and a ring counts half of its own mass inside its radius. The sums over
//!   the spread shells are prefix sums over their inner and outer edges sorted by
//!   radius (ties by index), so the field costs `O(N log N + N L)`, serially in a
//!   fixed order: the same at any thread count. Potential energy `½ Σ m Φ`.
//!   A distributed run sums the field of every rank's rings ([`Whole`], gathered in
//!   the cloud's order) at its own particles and its halo: the sweep's sums at a radius
//!   depend only on the sources, so a particle gets the bits it gets on one rank.
//!   `G = 6.672 × 10⁻¹¹ m³/(kg s²)`, the seed's value (55).

use crate::team::Whole;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// The gravitational constant of the seed's (55), m³/(kg s²).
pub const G: f64 = 6.672e-11;

/// Highest Legendre order of the self-gravity expansion.
pub const MAX_ORDER: usize = 32;

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum Gravity {
    /// Constant acceleration of magnitude `g` (m/s²) along −y (−z in RZ).
    Uniform { g: f64 },
    /// The particles' own gravity, expanded about the point `(0, centre)` (m) on the
    /// axis up to Legendre order `order` (0: the monopole).
    #[serde(rename = "self")]
    SelfGravity { centre: f64, order: usize },
}

/// Scratch space for the self-gravity sums (kept from step to step).
#[derive(Clone, Debug, Default)]
pub struct Field {
    /// The rings sorted by radius, by inner edge and by outer edge.
    by_radius: Vec<Ring>,
    by_start: Vec<Ring>,
    by_end: Vec<Ring>,
    /// The points the field is wanted at, where they are not the rings, by radius.
    at: Vec<Ring>,
    /// Each ring's `density × P_l(μ)`, l = 0 … L, by its index (the sweep's
    /// coefficients, computed once in parallel rather than at each of its edges; read
    /// by index, the one scattered read of the sweep, which costs less than the
    /// polynomials it saves: `docs/performance.md`).
    moments: Vec<f64>,
}

/// What the sweep reads of a ring, carried with it in sorted order (no scattered reads).
#[derive(Clone, Copy, Debug, Default)]
struct Ring {
    /// The radius, inner or outer edge (scaled) the list is sorted by.
    key: f64,
    /// Mass per unit scaled radius of its spread shell.
    density: f64,
    /// cos θ and sin θ about the centre.
    mu: f64,
    sin: f64,
    index: u32,
}

/// `P_0(μ) … P_L(μ)` into `p` (length L + 1), by Bonnet's recurrence.
fn legendre(mu: f64, p: &mut [f64]) {
    p[0] = 1.0;
    if p.len() > 1 {
        p[1] = mu;
    }
    for l in 2..p.len() {
        let lf = l as f64;
        p[l] = ((2.0 * lf - 1.0) * mu * p[l - 1] - (lf - 1.0) * p[l - 2]) / lf;
    }
}

/// `R^(l+1)` into `up` and the antiderivative of `R^−(l+1)`, `F_l(R)` (`ln R` for l = 0,
/// `−R^−l / l` above), into `anti`, for l = 0 … L (both of length L + 1), by running
/// products rather than a power per order (the sweep's cost at high order).
fn powers(r: f64, up: &mut [f64], anti: &mut [f64]) {
    let inv = 1.0 / r;
    let (mut rl1, mut inv_l) = (r, 1.0);
    for l in 0..up.len() {
        up[l] = rl1;
        anti[l] = if l == 0 { r.ln() } else { -inv_l / l as f64 };
        rl1 *= r;
        inv_l *= inv;
    }
}

/// `P_l'(μ)` from `P_0 … P_L`: `P_l' = P_{l−2}' + (2l − 1) P_{l−1}` (regular on the axis).
fn legendre_derivative(p: &[f64], dp: &mut [f64]) {
    dp[0] = 0.0;
    if dp.len() > 1 {
        dp[1] = 1.0;
    }
    for l in 2..dp.len() {
        dp[l] = dp[l - 2] + (2 * l - 1) as f64 * p[l - 1];
    }
}

impl Gravity {
    /// Checks the parameters; `axisymmetric` is the run's geometry.
    pub fn validate(&self, axisymmetric: bool) -> Result<(), String> {
        match *self {
            Gravity::Uniform { g } => {
                if !(g.is_finite() && g >= 0.0) {
                    return Err(format!("g must be a number >= 0 (m/s^2), got {g}"));
                }
            }
            Gravity::SelfGravity { centre, order } => {
                if !axisymmetric {
                    return Err("self-gravity needs the axisymmetric geometry: a planar body is an infinite prism, whose gravity is not a planet's".into());
                }
                if !centre.is_finite() {
                    return Err(format!("centre must be a number (m), got {centre}"));
                }
                if order > MAX_ORDER {
                    return Err(format!("order must lie in 0..={MAX_ORDER}, got {order}"));
                }
            }
        }
        Ok(())
    }

    /// The uniform field's vector (m/s²); zero for self-gravity, whose field varies.
    pub fn uniform(&self) -> [f64; 2] {
        match *self {
            Gravity::Uniform { g } => [0.0, -g],
            Gravity::SelfGravity { .. } => [0.0, 0.0],
        }
    }
}

impl Field {
    /// Accelerations `(gx, gy)` (m/s²) at every particle `(x, y)` of mass `mass` (kg,
    /// rings in RZ) and spacing `h` (m, the radial thickness its mass is spread over),
    /// and the potential `phi` (J/kg).
    #[allow(clippy::too_many_arguments)]
    pub fn evaluate(
        &mut self,
        gravity: &Gravity,
        x: &[f64],
        y: &[f64],
        mass: &[f64],
        h: &[f64],
        gx: &mut Vec<f64>,
        gy: &mut Vec<f64>,
        phi: &mut Vec<f64>,
    ) {
        let n = x.len();
        for v in [&mut *gx, &mut *gy, &mut *phi] {
            v.clear();
            v.resize(n, 0.0);
        }
        match *gravity {
            Gravity::Uniform { g } => {
                for i in 0..n {
                    gy[i] = -g;
                    phi[i] = g * y[i];
                }
            }
            Gravity::SelfGravity { centre, order } => {
                self.self_gravity(centre, order, (x, y), mass, h, None, (gx, gy, phi))
            }
        }
    }

    /// Self-gravity's acceleration and potential, as [`Field::evaluate`] gives them, at
    /// the points `(x, y)` (m) from the rings `sources` (the whole cloud, of which the
    /// points are part or lie near it): a point where a source lies gets that source's
    /// bits. A uniform field is evaluated at the points.
    #[allow(clippy::too_many_arguments)]
    pub fn evaluate_at(
        &mut self,
        gravity: &Gravity,
        sources: &Whole,
        (x, y): (&[f64], &[f64]),
        gx: &mut Vec<f64>,
        gy: &mut Vec<f64>,
        phi: &mut Vec<f64>,
    ) {
        match *gravity {
            Gravity::Uniform { .. } => self.evaluate(gravity, x, y, &[], &[], gx, gy, phi),
            Gravity::SelfGravity { centre, order } => {
                for v in [&mut *gx, &mut *gy, &mut *phi] {
                    v.clear();
                    v.resize(x.len(), 0.0);
                }
                let s = sources;
                self.self_gravity(centre, order, (&s.x, &s.y), &s.mass, &s.h, Some((x, y)), (gx, gy, phi))
            }
        }
    }

    /// The field of the rings at the rings themselves, or at the points `targets` (see
    /// the module's notes).
    #[allow(clippy::too_many_arguments)]
    fn self_gravity(
        &mut self,
        centre: f64,
        order: usize,
        (x, y): (&[f64], &[f64]),
        mass: &[f64],
        h: &[f64],
        targets: Option<(&[f64], &[f64])>,
        (gx, gy, phi): (&mut [f64], &mut [f64], &mut [f64]),
    ) {
        let n = x.len();
        if n == 0 {
            return;
        }
        let l1 = order + 1;
        // Radii in units of the outermost shell's edge, so that R^(l+1) and R^−l stay
        // within range at any order.
        let scale = (0..n).map(|i| x[i].hypot(y[i] - centre) + 0.5 * h[i]).fold(0.0, f64::max);
        let inv_scale = 1.0 / scale;
        // A point's radius and direction about the centre, scaled.
        let place = |x: f64, y: f64| {
            let (rx, rz) = (x * inv_scale, (y - centre) * inv_scale);
            let r = rx.hypot(rz);
            let (mu, sin) = if r > 0.0 { (rz / r, rx / r) } else { (1.0, 0.0) };
            (r, mu, sin)
        };
        self.by_radius.clear();
        self.by_radius.extend((0..n).map(|i| {
            let (r, mu, sin) = place(x[i], y[i]);
            let half = 0.5 * h[i] * inv_scale;
            let (start, end) = ((r - half).max(0.0), r + half);
            Ring { key: r, density: mass[i] / (end - start), mu, sin, index: i as u32 }
        }));
        self.at.clear();
        if let Some((tx, ty)) = targets {
            self.at.extend((0..tx.len()).map(|i| {
                let (r, mu, sin) = place(tx[i], ty[i]);
                Ring { key: r, density: 0.0, mu, sin, index: i as u32 }
            }));
        }
        let half = |q: &Ring| 0.5 * h[q.index as usize] * inv_scale;
        self.by_start.clear();
        self.by_start.extend(self.by_radius.iter().map(|q| Ring { key: (q.key - half(q)).max(0.0), ..*q }));
        self.by_end.clear();
        self.by_end.extend(self.by_radius.iter().map(|q| Ring { key: q.key + half(q), ..*q }));
        // The rings are in index order until sorted.
        self.moments.resize(n * l1, 0.0);
        self.moments.par_chunks_mut(l1).zip(&self.by_radius).for_each(|(c, q)| {
            legendre(q.mu, c);
            c.iter_mut().for_each(|c| *c *= q.density);
        });
        // A total order (ties by index), so the parallel sort gives the same sequence
        // at any thread count.
        for list in [&mut self.by_radius, &mut self.by_start, &mut self.by_end, &mut self.at] {
            list.par_sort_unstable_by(|a, b| a.key.total_cmp(&b.key).then(a.index.cmp(&b.index)));
        }
        // Per order, over the shells whose start (or end) lies below the current radius:
        // Σ c, Σ c R^(l+1) and Σ c F(R) at those edges, with c = density × P_l(μ) and
        // F the antiderivative of R^−(l+1) (`powers`).
        let mut sums = vec![[0.0f64; 6]; l1];
        // Σ c F(edge) over every edge with F finite (a shell starting at the centre has
        // F(0) = −∞ for l ≥ 1, and lies below every ring's radius).
        let moments = &self.moments;
        let coefficients = |q: &Ring| {
            let k = q.index as usize * l1;
            &moments[k..k + l1]
        };
        // Each list's sum on its own thread: the same sums, in the same order.
        let total = |list: &[Ring]| {
            let (mut sum, mut up, mut anti) = (vec![0.0f64; l1], vec![0.0; l1], vec![0.0; l1]);
            for q in list.iter().filter(|q| q.key > 0.0) {
                powers(q.key, &mut up, &mut anti);
                for (l, c) in coefficients(q).iter().enumerate() {
                    sum[l] += c * anti[l];
                }
            }
            sum
        };
        let (starts, ends) = rayon::join(|| total(&self.by_start), || total(&self.by_end));
        let totals: Vec<[f64; 2]> = (0..l1).map(|l| [starts[l], ends[l]]).collect();
        let (mut p, mut up, mut anti) = (vec![0.0; l1], vec![0.0; l1], vec![0.0; l1]);
        let add = |up: &mut [f64], anti: &mut [f64], q: &Ring, slot: usize, sums: &mut [[f64; 6]]| {
            powers(q.key, up, anti);
            for (l, &c) in coefficients(q).iter().enumerate() {
                sums[l][3 * slot] += c;
                sums[l][3 * slot + 1] += c * up[l];
                if q.key > 0.0 {
                    sums[l][3 * slot + 2] += c * anti[l];
                }
            }
        };
        let (mut ks, mut ke) = (0, 0);
        let (mut dp, mut up_r, mut anti_r) = (vec![0.0; l1], vec![0.0; l1], vec![0.0; l1]);
        let gs = G * inv_scale * inv_scale;
        let at = if targets.is_some() { &self.at } else { &self.by_radius };
        for ring in at.iter() {
            let (r, i) = (ring.key, ring.index as usize);
            while ks < n && self.by_start[ks].key < r {
                add(&mut up, &mut anti, &self.by_start[ks], 0, &mut sums);
                ks += 1;
            }
            while ke < n && self.by_end[ke].key < r {
                add(&mut up, &mut anti, &self.by_end[ke], 1, &mut sums);
                ke += 1;
            }
            if r <= 0.0 {
                continue;
            }
            legendre(ring.mu, &mut p);
            legendre_derivative(&p, &mut dp);
            powers(r, &mut up_r, &mut anti_r);
            let (mut potential, mut d_r, mut d_mu) = (0.0, 0.0, 0.0);
            let mut rl = 1.0; // R^l
            for l in 0..l1 {
                let [cs, ds, fs, ce, de, fe] = sums[l];
                let lf = l as f64;
                // Mass moments inside R (A) and outside it (B), each shell's mass
                // spread evenly over its radii.
                let a = (rl * r * (cs - ce) - (ds - de)) / (lf + 1.0);
                let b = (totals[l][1] - fe) - (totals[l][0] - fs) + anti_r[l] * (ce - cs);
                let inv = 1.0 / (rl * r); // R^−(l+1)
                let radial = a * inv + b * rl;
                potential += p[l] * radial;
                // ∂/∂R of R^−(l+1) A + R^l B: A' and B' cancel between the two.
                d_r += p[l] * (lf * b * rl - (lf + 1.0) * a * inv) / r;
                d_mu += dp[l] * radial;
                rl *= r;
            }
            // Φ = −(G/S) Σ(…); g = −∇Φ: g_R = (G/S²) ∂Σ/∂R̂, and with μ = cos θ,
            // g_θ = −(G/S²) (sin θ / R̂) ∂Σ/∂μ.
            let (sin, cos) = (ring.sin, ring.mu);
            let g_r = gs * d_r;
            let g_theta = -gs * sin * d_mu / r;
            phi[i] = -G * inv_scale * potential;
            gx[i] = g_r * sin + g_theta * cos;
            gy[i] = g_r * cos - g_theta * sin;
        }
    }
}

/// Potential energy (J) of the particles `(x, y)` of mass `mass` and spacing `h`:
/// `Σ m g y` in a uniform field (summed directly, nothing to allocate), `½ Σ m Φ` for
/// self-gravity (one evaluation of the field). Sums in index order.
pub fn potential_energy(gravity: &Gravity, x: &[f64], y: &[f64], mass: &[f64], h: &[f64]) -> f64 {
    match *gravity {
        Gravity::Uniform { g } => g * mass.iter().zip(y).map(|(m, y)| m * y).sum::<f64>(),
        Gravity::SelfGravity { .. } => {
            let (mut gx, mut gy, mut phi) = (Vec::new(), Vec::new(), Vec::new());
            Field::default().evaluate(gravity, x, y, mass, h, &mut gx, &mut gy, &mut phi);
            0.5 * mass.iter().zip(&phi).map(|(m, f)| m * f).sum::<f64>()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// Rings filling a sphere of radius `outer` about (0, zc) in `shells` shells, each
    /// cut at the Gauss–Legendre nodes of μ (so that the rings' moments of order below
    /// 2 × `angles` vanish as those of the sphere do), with the density `rho(R)` of each
    /// shell's midpoint and the exact volume of each piece.
    fn sphere(outer: f64, zc: f64, shells: usize, angles: usize, rho: impl Fn(f64) -> f64) -> [Vec<f64>; 4] {
        let (nodes, weights) = gauss_legendre(angles);
        let (mut x, mut y, mut m, mut h) = (vec![], vec![], vec![], vec![]);
        let dr = outer / shells as f64;
        for s in 0..shells {
            let (r0, r1) = (s as f64 * dr, (s + 1) as f64 * dr);
            let rm = 0.5 * (r0 + r1);
            for (mu, w) in nodes.iter().zip(&weights) {
                x.push(rm * (1.0 - mu * mu).sqrt());
                y.push(zc + rm * mu);
                // Volume of the shell piece: 2π/3 (r1³ − r0³) × (the μ-weight).
                m.push(rho(rm) * 2.0 * PI / 3.0 * (r1.powi(3) - r0.powi(3)) * w);
                h.push(dr);
            }
        }
        [x, y, m, h]
    }

    fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
        let (mut nodes, mut weights) = (vec![], vec![]);
        let mut p = vec![0.0; n + 1];
        let mut dp = vec![0.0; n + 1];
        for k in 0..n {
            let mut mu = (PI * (k as f64 + 0.75) / (n as f64 + 0.5)).cos();
            for _ in 0..50 {
                legendre(mu, &mut p);
                legendre_derivative(&p, &mut dp);
                mu -= p[n] / dp[n];
            }
            legendre(mu, &mut p);
            legendre_derivative(&p, &mut dp);
            nodes.push(mu);
            weights.push(2.0 / ((1.0 - mu * mu) * dp[n] * dp[n]));
        }
        (nodes, weights)
    }

    #[test]
    fn legendre_polynomials_and_their_derivatives() {
        let mut p = [0.0; 4];
        let mut dp = [0.0; 4];
        let mu = 0.3;
        legendre(mu, &mut p);
        legendre_derivative(&p, &mut dp);
        assert!((p[2] - 0.5 * (3.0 * mu * mu - 1.0)).abs() < 1e-15);
        assert!((p[3] - 0.5 * (5.0 * mu * mu * mu - 3.0 * mu)).abs() < 1e-15);
        assert!((dp[2] - 3.0 * mu).abs() < 1e-15);
        assert!((dp[3] - 0.5 * (15.0 * mu * mu - 3.0)).abs() < 1e-15);
    }

    /// The field at each ring against `g(R) = G m(<R)/R²`, with m(<R) the mass of the
    /// shells inside and half of its own shell.
    fn check_spherical(order: usize, rho: impl Fn(f64) -> f64 + Copy, exact: impl Fn(f64) -> f64, tol: f64) {
        let (outer, zc, shells) = (6.371e6, 1.0e5, 40);
        let [x, y, m, h] = sphere(outer, zc, shells, 24, rho);
        let (mut gx, mut gy, mut phi) = (vec![], vec![], vec![]);
        let mut field = Field::default();
        field.evaluate(&Gravity::SelfGravity { centre: zc, order }, &x, &y, &m, &h, &mut gx, &mut gy, &mut phi);
        let mut worst: f64 = 0.0;
        for i in 0..x.len() {
            let big_r = x[i].hypot(y[i] - zc);
            let g = gx[i].hypot(gy[i]);
            let inward = -(gx[i] * x[i] + gy[i] * (y[i] - zc)) / big_r;
            assert!(inward > 0.999 * g, "ring {i}: the field does not point to the centre");
            worst = worst.max((g / exact(big_r) - 1.0).abs());
        }
        assert!(worst < tol, "order {order}: worst relative error {worst:e}");
    }

    #[test]
    fn field_of_a_uniform_sphere_within_a_thousandth_of_the_exact_one() {
        // Uniform sphere: m(<R) at a ring on shell s (midpoint R) is the mass of the
        // s shells inside and half of its own: (4π/3) ρ (r0³ + r1³)/2. Measured: 5e-14
        // at orders 0 and 8 (round-off).
        let rho0 = 5514.0;
        let dr = 6.371e6 / 40.0;
        let exact = |r: f64| {
            let s = (r / dr).floor();
            let (r0, r1) = (s * dr, (s + 1.0) * dr);
            G * 4.0 * PI / 3.0 * rho0 * 0.5 * (r0.powi(3) + r1.powi(3)) / (r * r)
        };
        for order in [0, 8] {
            check_spherical(order, |_| rho0, exact, 1e-3);
        }
    }

    #[test]
    fn field_of_a_two_layer_sphere_within_a_thousandth_of_the_exact_one() {
        // A core of 11 000 kg/m³ to half the radius under a mantle of 4 000 kg/m³.
        let (outer, shells) = (6.371e6, 40);
        let dr = outer / shells as f64;
        let rho = |r: f64| if r < 0.5 * outer { 11_000.0 } else { 4_000.0 };
        let shell_mass = |s: f64| 4.0 * PI / 3.0 * rho((s + 0.5) * dr) * (((s + 1.0) * dr).powi(3) - (s * dr).powi(3));
        let exact = |r: f64| {
            let s = (r / dr).floor();
            let inside: f64 = (0..s as usize).map(|k| shell_mass(k as f64)).sum::<f64>() + 0.5 * shell_mass(s);
            G * inside / (r * r)
        };
        for order in [0, 8] {
            check_spherical(order, rho, exact, 1e-3);
        }
    }

    #[test]
    fn an_off_centre_sphere_pulls_as_a_point_mass_at_its_centre() {
        // A uniform sphere of radius 1000 km centred 3000 km up the axis from the
        // expansion's centre, and weightless rings 9000 km from that centre all round:
        // there the field is G M/d² towards the sphere's centre. The expansion's
        // truncation error at order 24 is ((3000 + 1000)/9000)^25 ≈ 2e-9; measured
        // 1.5e-5, from each ring's mass being spread over its thickness about the
        // expansion's centre rather than the sphere's.
        let (d, a) = (3.0e6, 1.0e6);
        let [mut x, mut y, mut m, mut h] = sphere(a, d, 20, 16, |_| 3000.0);
        let heavy: f64 = m.iter().sum();
        let probes = x.len();
        for theta in (0..19).map(|k| PI * (k as f64 + 0.5) / 19.0) {
            let rr = 9.0e6;
            x.push(rr * theta.sin());
            y.push(rr * theta.cos());
            m.push(1e-20 * heavy);
            h.push(1.0);
        }
        let (mut gx, mut gy, mut phi) = (vec![], vec![], vec![]);
        let mut field = Field::default();
        field.evaluate(&Gravity::SelfGravity { centre: 0.0, order: 24 }, &x, &y, &m, &h, &mut gx, &mut gy, &mut phi);
        let mut worst: f64 = 0.0;
        for i in probes..x.len() {
            let (dx, dy) = (-x[i], d - y[i]);
            let dist = dx.hypot(dy);
            let (ex, ey) = (G * heavy * dx / dist.powi(3), G * heavy * dy / dist.powi(3));
            // A ring is not a point: its field at its own place excludes itself (its
            // mass is negligible here), and the pull of the sphere on a ring's point
            // is that of a point mass at the sphere's centre.
            let err = (gx[i] - ex).hypot(gy[i] - ey) / ex.hypot(ey);
            worst = worst.max(err);
        }
        assert!(worst < 1e-3, "worst relative error {worst:e}");
    }

    #[test]
    fn a_point_where_a_ring_lies_gets_the_rings_own_field() {
        // A distributed rank's points: every third ring (its own and halo), in another
        // order, and a point between rings, against the field of all of them at once.
        let [x, y, m, h] = sphere(6.371e6, 1e5, 30, 20, |r| 1e4 - 1e-3 * r);
        let g = Gravity::SelfGravity { centre: 1e5, order: 8 };
        let (mut gx, mut gy, mut phi) = (vec![], vec![], vec![]);
        Field::default().evaluate(&g, &x, &y, &m, &h, &mut gx, &mut gy, &mut phi);
        let whole = Whole { x: x.clone(), y: y.clone(), mass: m.clone(), h: h.clone() };
        let picked: Vec<usize> = (0..x.len()).rev().step_by(3).collect();
        let mut px: Vec<f64> = picked.iter().map(|&i| x[i]).collect();
        let mut py: Vec<f64> = picked.iter().map(|&i| y[i]).collect();
        // Two rings on one ray (the sphere is laid shell by shell, 20 angles each).
        let (i, j) = (10 * 20 + 5, 11 * 20 + 5);
        px.push(0.5 * (x[i] + x[j]));
        py.push(0.5 * (y[i] + y[j]));
        let (mut ax, mut ay, mut aphi) = (vec![], vec![], vec![]);
        Field::default().evaluate_at(&g, &whole, (&px, &py), &mut ax, &mut ay, &mut aphi);
        for (k, &i) in picked.iter().enumerate() {
            assert_eq!([ax[k], ay[k], aphi[k]], [gx[i], gy[i], phi[i]], "ring {i}");
        }
        // The point between them, radially, lies between their potentials.
        let last = picked.len();
        let (lo, hi) = (phi[i].min(phi[j]), phi[i].max(phi[j]));
        assert!(aphi[last] > lo && aphi[last] < hi, "{} not within [{lo}, {hi}]", aphi[last]);
    }

    #[test]
    fn the_field_is_the_same_at_any_thread_count() {
        let [x, y, m, h] = sphere(6.371e6, 0.0, 200, 40, |r| 1e4 - 1e-3 * r);
        let field = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("pool");
            pool.install(|| {
                let (mut gx, mut gy, mut phi) = (vec![], vec![], vec![]);
                let g = Gravity::SelfGravity { centre: 1e5, order: 6 };
                Field::default().evaluate(&g, &x, &y, &m, &h, &mut gx, &mut gy, &mut phi);
                (gx, gy, phi)
            })
        };
        assert_eq!(field(1), field(2));
    }

    #[test]
    fn uniform_field_and_its_potential_energy() {
        let gravity = Gravity::Uniform { g: 9.81 };
        let (x, y, m) = (vec![1.0, 2.0], vec![0.0, 10.0], vec![2.0, 3.0]);
        let (mut gx, mut gy, mut phi) = (vec![], vec![], vec![]);
        Field::default().evaluate(&gravity, &x, &y, &m, &[1.0, 1.0], &mut gx, &mut gy, &mut phi);
        assert_eq!((gx[1], gy[1]), (0.0, -9.81));
        assert_eq!(phi, [0.0, 9.81 * 10.0]);
        assert!((potential_energy(&gravity, &x, &y, &m, &[1.0, 1.0]) - 3.0 * 9.81 * 10.0).abs() < 1e-12);
        assert!(gravity.validate(false).is_ok());
        assert!(Gravity::Uniform { g: -1.0 }.validate(false).is_err());
        assert!(Gravity::SelfGravity { centre: 0.0, order: 0 }.validate(false).is_err());
        assert!(Gravity::SelfGravity { centre: 0.0, order: 40 }.validate(true).is_err());
    }
}
