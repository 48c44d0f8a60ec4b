//! Exact Riemann solver for the one-dimensional Euler equations of an ideal gas.
//!
//! Reference: E. F. Toro, *Riemann Solvers and Numerical Methods for Fluid Dynamics*,
//! 3rd ed., Springer 2009, chapter 4 (sections 4.2–4.5).
//!
//! Equation of state `p = (γ − 1) ρ e`, sound speed `a = sqrt(γ p / ρ)`. Units are any
//! consistent set (SI: ρ in kg/m³, u in m/s, p in Pa); the solution is self-similar and
//! depends on `ξ = (x − x0)/t` only.
//!
//! The star pressure `p*` is the root of the pressure function (Toro section 4.2)
//!
//! ```text
//! f(p) = f_L(p) + f_R(p) + (u_R − u_L) = 0,
//! f_K(p) = (p − p_K) sqrt(A_K / (p + B_K))                   p > p_K  (shock),
//!        = 2 a_K / (γ − 1) [ (p / p_K)^((γ−1)/(2γ)) − 1 ]    p ≤ p_K  (rarefaction),
//! A_K = 2 / ((γ + 1) ρ_K),   B_K = (γ − 1)/(γ + 1) p_K,
//! ```
//!
//! and `u* = (u_L + u_R)/2 + (f_R(p*) − f_L(p*))/2` (section 4.2). `f` is monotone increasing
//! and concave, so Newton's method started from the two-rarefaction estimate (section 4.3)
//! converges; every step is additionally kept inside a bracket `[lo, hi]` of the root and
//! replaced by bisection when it would leave it, which makes the iteration unconditionally
//! convergent. Star densities follow from the shock adiabat or the isentrope (section
//! 4.4); the solution is sampled following section 4.5.
//!
//! Vacuum: if `u_R − u_L ≥ 2 (a_L + a_R)/(γ − 1)` (the pressure positivity condition of
//! section 4.2 fails, see also section 4.6) the two rarefactions separate and a vacuum forms; this solver returns
//! [`RiemannError::VacuumGenerated`] instead of the vacuum solution. Initial states with
//! zero density or pressure are rejected as well.

use std::fmt;

/// Primitive state of an ideal gas: density, velocity, pressure.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Primitive {
    /// Density (kg/m³).
    pub rho: f64,
    /// Velocity (m/s).
    pub u: f64,
    /// Pressure (Pa).
    pub p: f64,
}

/// One of the two non-linear waves of the solution, with its speeds in the `ξ = x/t` plane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Wave {
    /// A shock moving with speed `speed` (m/s).
    Shock { speed: f64 },
    /// A rarefaction fan between the `head` (facing the undisturbed state) and the `tail`
    /// (facing the star region) characteristic speeds (m/s).
    Rarefaction { head: f64, tail: f64 },
}

/// Which side of the initial discontinuity a state belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    Left,
    Right,
}

/// Why [`RiemannSolution::solve`] did not produce a solution.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RiemannError {
    /// γ must be finite and greater than 1.
    InvalidGamma(f64),
    /// Density and pressure must be finite and positive, the velocity finite.
    InvalidState { side: Side, state: Primitive },
    /// The pressure positivity condition fails: `u_R − u_L` reaches the critical value
    /// `2 (a_L + a_R)/(γ − 1)` and a vacuum region forms between the rarefactions.
    VacuumGenerated { velocity_difference: f64, critical: f64 },
    /// The pressure iteration did not converge (not expected for valid input).
    NoConvergence { iterations: usize },
}

impl fmt::Display for RiemannError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::InvalidGamma(g) => write!(f, "ratio of specific heats must be > 1, got {g}"),
            Self::InvalidState { side, state } => write!(
                f,
                "{side:?} state {state:?} is invalid: density and pressure must be positive and finite"
            ),
            Self::VacuumGenerated { velocity_difference, critical } => write!(
                f,
                "the initial data generate vacuum: u_R - u_L = {velocity_difference} >= 2(a_L + a_R)/(gamma - 1) = {critical}"
            ),
            Self::NoConvergence { iterations } => {
                write!(f, "star-pressure iteration did not converge in {iterations} iterations")
            }
        }
    }
}

impl std::error::Error for RiemannError {}

/// Maximum number of Newton/bisection steps for the star pressure.
const MAX_ITERATIONS: usize = 200;
/// Relative change of the star pressure at which the iteration stops.
const PRESSURE_TOLERANCE: f64 = 1e-14;

/// The exact solution of one Riemann problem.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RiemannSolution {
    left: Primitive,
    right: Primitive,
    gamma: f64,
    p_star: f64,
    u_star: f64,
    rho_star_left: f64,
    rho_star_right: f64,
}

impl RiemannSolution {
    /// Solves the Riemann problem with initial data `left` (x < x0) and `right` (x > x0).
    pub fn solve(left: Primitive, right: Primitive, gamma: f64) -> Result<Self, RiemannError> {
        if !(gamma.is_finite() && gamma > 1.0) {
            return Err(RiemannError::InvalidGamma(gamma));
        }
        for (side, state) in [(Side::Left, left), (Side::Right, right)] {
            let valid =
                state.rho.is_finite() && state.rho > 0.0 && state.p.is_finite() && state.p > 0.0 && state.u.is_finite();
            if !valid {
                return Err(RiemannError::InvalidState { side, state });
            }
        }

        let p_star = star_pressure(left, right, gamma)?;
        let (f_left, _) = pressure_function(p_star, left, gamma);
        let (f_right, _) = pressure_function(p_star, right, gamma);
        let u_star = 0.5 * (left.u + right.u) + 0.5 * (f_right - f_left);
        Ok(Self {
            left,
            right,
            gamma,
            p_star,
            u_star,
            rho_star_left: star_density(p_star, left, gamma),
            rho_star_right: star_density(p_star, right, gamma),
        })
    }

    /// Pressure in the star region (Pa).
    pub fn p_star(&self) -> f64 {
        self.p_star
    }

    /// Velocity of the star region, i.e. of the contact discontinuity (m/s).
    pub fn u_star(&self) -> f64 {
        self.u_star
    }

    /// Density between the left wave and the contact (kg/m³).
    pub fn rho_star_left(&self) -> f64 {
        self.rho_star_left
    }

    /// Density between the contact and the right wave (kg/m³).
    pub fn rho_star_right(&self) -> f64 {
        self.rho_star_right
    }

    /// The left-facing wave (Toro section 4.4).
    pub fn left_wave(&self) -> Wave {
        let Primitive { rho, u, p } = self.left;
        let g = self.gamma;
        let a = sound_speed(rho, p, g);
        if self.p_star > p {
            let mach = ((g + 1.0) / (2.0 * g) * self.p_star / p + (g - 1.0) / (2.0 * g)).sqrt();
            Wave::Shock { speed: u - a * mach }
        } else {
            let a_star = a * (self.p_star / p).powf((g - 1.0) / (2.0 * g));
            Wave::Rarefaction { head: u - a, tail: self.u_star - a_star }
        }
    }

    /// The right-facing wave (Toro section 4.4).
    pub fn right_wave(&self) -> Wave {
        let Primitive { rho, u, p } = self.right;
        let g = self.gamma;
        let a = sound_speed(rho, p, g);
        if self.p_star > p {
            let mach = ((g + 1.0) / (2.0 * g) * self.p_star / p + (g - 1.0) / (2.0 * g)).sqrt();
            Wave::Shock { speed: u + a * mach }
        } else {
            let a_star = a * (self.p_star / p).powf((g - 1.0) / (2.0 * g));
            Wave::Rarefaction { head: u + a, tail: self.u_star + a_star }
        }
    }

    /// Speed of the right shock (m/s); `None` if the right wave is a rarefaction.
    pub fn right_shock_speed(&self) -> Option<f64> {
        match self.right_wave() {
            Wave::Shock { speed } => Some(speed),
            Wave::Rarefaction { .. } => None,
        }
    }

    /// Speed of the left shock (m/s); `None` if the left wave is a rarefaction.
    pub fn left_shock_speed(&self) -> Option<f64> {
        match self.left_wave() {
            Wave::Shock { speed } => Some(speed),
            Wave::Rarefaction { .. } => None,
        }
    }

    /// The state at `xi = (x − x0)/t` (m/s) (Toro section 4.5). Exactly on a discontinuity
    /// the state on its downstream (star) side is returned.
    pub fn sample(&self, xi: f64) -> Primitive {
        let g = self.gamma;
        if xi <= self.u_star {
            let star = Primitive { rho: self.rho_star_left, u: self.u_star, p: self.p_star };
            match self.left_wave() {
                Wave::Shock { speed } if xi < speed => self.left,
                Wave::Shock { .. } => star,
                Wave::Rarefaction { head, .. } if xi < head => self.left,
                Wave::Rarefaction { tail, .. } if xi > tail => star,
                Wave::Rarefaction { .. } => {
                    // Inside the left fan (Toro section 4.4).
                    let Primitive { rho, u, p } = self.left;
                    let a = sound_speed(rho, p, g);
                    let c = 2.0 / (g + 1.0) + (g - 1.0) / ((g + 1.0) * a) * (u - xi);
                    Primitive {
                        rho: rho * c.powf(2.0 / (g - 1.0)),
                        u: 2.0 / (g + 1.0) * (a + 0.5 * (g - 1.0) * u + xi),
                        p: p * c.powf(2.0 * g / (g - 1.0)),
                    }
                }
            }
        } else {
            let star = Primitive { rho: self.rho_star_right, u: self.u_star, p: self.p_star };
            match self.right_wave() {
                Wave::Shock { speed } if xi > speed => self.right,
                Wave::Shock { .. } => star,
                Wave::Rarefaction { head, .. } if xi > head => self.right,
                Wave::Rarefaction { tail, .. } if xi < tail => star,
                Wave::Rarefaction { .. } => {
                    // Inside the right fan (Toro section 4.4).
                    let Primitive { rho, u, p } = self.right;
                    let a = sound_speed(rho, p, g);
                    let c = 2.0 / (g + 1.0) - (g - 1.0) / ((g + 1.0) * a) * (u - xi);
                    Primitive {
                        rho: rho * c.powf(2.0 / (g - 1.0)),
                        u: 2.0 / (g + 1.0) * (-a + 0.5 * (g - 1.0) * u + xi),
                        p: p * c.powf(2.0 * g / (g - 1.0)),
                    }
                }
            }
        }
    }
}

fn sound_speed(rho: f64, p: f64, gamma: f64) -> f64 {
    (gamma * p / rho).sqrt()
}

/// `f_K(p)` and its derivative `f_K'(p)` (Toro sections 4.2, 4.3).
fn pressure_function(p: f64, state: Primitive, gamma: f64) -> (f64, f64) {
    let Primitive { rho, p: pk, .. } = state;
    if p > pk {
        let a_k = 2.0 / ((gamma + 1.0) * rho);
        let b_k = (gamma - 1.0) / (gamma + 1.0) * pk;
        let root = (a_k / (p + b_k)).sqrt();
        let f = (p - pk) * root;
        let df = root * (1.0 - 0.5 * (p - pk) / (p + b_k));
        (f, df)
    } else {
        let a = sound_speed(rho, pk, gamma);
        let ratio = p / pk;
        let f = 2.0 * a / (gamma - 1.0) * (ratio.powf((gamma - 1.0) / (2.0 * gamma)) - 1.0);
        let df = ratio.powf(-(gamma + 1.0) / (2.0 * gamma)) / (rho * a);
        (f, df)
    }
}

/// Root of `f(p) = f_L(p) + f_R(p) + u_R − u_L` by bracketed Newton iteration.
fn star_pressure(left: Primitive, right: Primitive, gamma: f64) -> Result<f64, RiemannError> {
    let a_left = sound_speed(left.rho, left.p, gamma);
    let a_right = sound_speed(right.rho, right.p, gamma);
    let du = right.u - left.u;
    // f(0+) = du − 2(a_L + a_R)/(γ − 1): unless it is negative there is no positive root.
    let critical = 2.0 * (a_left + a_right) / (gamma - 1.0);
    if du >= critical {
        return Err(RiemannError::VacuumGenerated { velocity_difference: du, critical });
    }
    let f = |p: f64| {
        let (fl, dfl) = pressure_function(p, left, gamma);
        let (fr, dfr) = pressure_function(p, right, gamma);
        (fl + fr + du, dfl + dfr)
    };

    // Two-rarefaction estimate (Toro section 4.3); positive because du < critical.
    let z = (gamma - 1.0) / (2.0 * gamma);
    let guess = ((a_left + a_right - 0.5 * (gamma - 1.0) * du) / (a_left / left.p.powf(z) + a_right / right.p.powf(z)))
        .powf(1.0 / z);

    // Bracket [lo, hi] with f(lo) < 0 < f(hi); f(0+) < 0 was checked above.
    let mut lo = 0.0;
    let mut hi = guess;
    let mut iterations = 0;
    while f(hi).0 <= 0.0 {
        lo = hi;
        hi *= 2.0;
        iterations += 1;
        if iterations > MAX_ITERATIONS || !hi.is_finite() {
            return Err(RiemannError::NoConvergence { iterations });
        }
    }

    let mut p = guess;
    for _ in 0..MAX_ITERATIONS {
        let (value, slope) = f(p);
        if value == 0.0 {
            return Ok(p);
        }
        if value < 0.0 {
            lo = p;
        } else {
            hi = p;
        }
        let newton = p - value / slope;
        let next = if newton > lo && newton < hi { newton } else { 0.5 * (lo + hi) };
        if (next - p).abs() <= PRESSURE_TOLERANCE * 0.5 * (next + p) {
            return Ok(next);
        }
        p = next;
    }
    Err(RiemannError::NoConvergence { iterations: MAX_ITERATIONS })
}

/// Density behind the wave facing `state`: shock adiabat or isentrope (Toro section 4.4).
fn star_density(p_star: f64, state: Primitive, gamma: f64) -> f64 {
    let ratio = p_star / state.p;
    if p_star > state.p {
        let k = (gamma - 1.0) / (gamma + 1.0);
        state.rho * (ratio + k) / (k * ratio + 1.0)
    } else {
        state.rho * ratio.powf(1.0 / gamma)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GAMMA: f64 = 1.4;

    fn state(rho: f64, u: f64, p: f64) -> Primitive {
        Primitive { rho, u, p }
    }

    /// `a` agrees with the tabulated value `b` to within `tolerance`.
    fn assert_tabulated(a: f64, b: f64, tolerance: f64, what: &str) {
        assert!((a - b).abs() <= tolerance, "{what}: computed {a}, tabulated {b}");
    }

    /// Tolerance for Toro's Table 4.2: half a unit of the last printed digit or 1e-5
    /// relative, whichever is larger. The table is not fully converged in its last digit
    /// (test 5: p* = 1691.64 printed, 1691.647 is the root; u* = 8.68975 printed, 8.689774
    /// is the root), as from an iteration stopped at a relative change of order 1e-6, and
    /// test 5's data are themselves six-digit roundings.
    fn table_tolerance(b: f64, half_unit: f64) -> f64 {
        half_unit.max(1e-5 * b.abs())
    }

    #[test]
    fn sod_star_state_matches_toro_table_4_2() {
        let s = RiemannSolution::solve(state(1.0, 0.0, 1.0), state(0.125, 0.0, 0.1), GAMMA).unwrap();
        assert_tabulated(s.p_star(), 0.30313, 5e-6, "p*");
        assert_tabulated(s.u_star(), 0.92745, 5e-6, "u*");
        assert_tabulated(s.rho_star_left(), 0.42632, 5e-6, "rho*L");
        assert_tabulated(s.rho_star_right(), 0.26557, 5e-6, "rho*R");
        assert_tabulated(s.right_shock_speed().unwrap(), 1.75216, 5e-6, "shock speed");
        assert_eq!(s.left_shock_speed(), None);
        // Head of the left fan: u_L − a_L = −sqrt(1.4).
        match s.left_wave() {
            Wave::Rarefaction { head, tail } => {
                assert!((head + 1.4_f64.sqrt()).abs() < 1e-14);
                assert!(tail > head && tail < s.u_star());
            }
            Wave::Shock { .. } => panic!("Sod's left wave is a rarefaction"),
        }
    }

    /// Toro Tables 4.1 (data) and 4.2 (star states), tests 2–5, γ = 1.4. Test 2 (two
    /// strong rarefactions, near vacuum), 3 (left rarefaction, strong right shock),
    /// 4 (strong left shock, right rarefaction), 5 (two colliding shocks).
    #[test]
    fn toro_tests_2_to_5_match_table_4_2() {
        // (left, right, p*, half unit of p*, u*, half unit of u*, rho*L, rho*R, half unit
        // of the densities)
        let cases = [
            (state(1.0, -2.0, 0.4), state(1.0, 2.0, 0.4), 0.00189, 5e-6, 0.0, 5e-6, 0.02185, 0.02185, 5e-6),
            (state(1.0, 0.0, 1000.0), state(1.0, 0.0, 0.01), 460.894, 5e-4, 19.5975, 5e-5, 0.57506, 5.99924, 5e-6),
            (state(1.0, 0.0, 0.01), state(1.0, 0.0, 100.0), 46.0950, 5e-5, -6.19633, 5e-6, 5.99242, 0.57511, 5e-6),
            (
                state(5.99924, 19.5975, 460.894),
                state(5.99242, -6.19633, 46.0950),
                1691.64,
                5e-3,
                8.68975,
                5e-6,
                14.2823,
                31.0426,
                5e-5,
            ),
        ];
        for (i, (l, r, p, dp, u, du, rl, rr, drho)) in cases.into_iter().enumerate() {
            let s = RiemannSolution::solve(l, r, GAMMA).unwrap();
            let what = format!("Toro test {}", i + 2);
            assert_tabulated(s.p_star(), p, table_tolerance(p, dp), &format!("{what} p*"));
            assert_tabulated(s.u_star(), u, table_tolerance(u, du), &format!("{what} u*"));
            let (tl, tr) = (table_tolerance(rl, drho), table_tolerance(rr, drho));
            assert_tabulated(s.rho_star_left(), rl, tl, &format!("{what} rho*L"));
            assert_tabulated(s.rho_star_right(), rr, tr, &format!("{what} rho*R"));
        }
    }

    #[test]
    fn star_state_satisfies_both_wave_relations() {
        // Left shock, right shock (Toro test 5): the Rankine–Hugoniot mass and momentum
        // fluxes across each shock must balance in the shock frame.
        let l = state(5.99924, 19.5975, 460.894);
        let r = state(5.99242, -6.19633, 46.0950);
        let s = RiemannSolution::solve(l, r, GAMMA).unwrap();
        for (speed, outer, rho_star) in [
            (s.left_shock_speed().unwrap(), l, s.rho_star_left()),
            (s.right_shock_speed().unwrap(), r, s.rho_star_right()),
        ] {
            let mass_outer = outer.rho * (outer.u - speed);
            let mass_star = rho_star * (s.u_star() - speed);
            assert!((mass_outer - mass_star).abs() <= 1e-10 * mass_outer.abs());
            let mom_outer = mass_outer * outer.u + outer.p;
            let mom_star = mass_star * s.u_star() + s.p_star();
            assert!((mom_outer - mom_star).abs() <= 1e-10 * mom_outer.abs());
        }
    }

    #[test]
    fn mirrored_problem_gives_mirrored_solution() {
        let l = state(1.0, 0.3, 2.0);
        let r = state(0.2, -0.4, 0.05);
        let s = RiemannSolution::solve(l, r, 5.0 / 3.0).unwrap();
        let m = RiemannSolution::solve(state(0.2, 0.4, 0.05), state(1.0, -0.3, 2.0), 5.0 / 3.0).unwrap();
        assert!((s.p_star() - m.p_star()).abs() <= 1e-12 * s.p_star());
        assert!((s.u_star() + m.u_star()).abs() <= 1e-12);
        assert!((s.rho_star_left() - m.rho_star_right()).abs() <= 1e-12);
        for xi in [-3.0, -1.0, -0.5, 0.0, 0.2, 0.9, 2.5] {
            let a = s.sample(xi);
            let b = m.sample(-xi);
            assert!((a.rho - b.rho).abs() <= 1e-12 && (a.p - b.p).abs() <= 1e-12, "xi = {xi}");
            assert!((a.u + b.u).abs() <= 1e-12, "xi = {xi}");
        }
    }

    #[test]
    fn rarefaction_fan_is_continuous_at_head_and_tail() {
        let s = RiemannSolution::solve(state(1.0, 0.0, 1.0), state(0.125, 0.0, 0.1), GAMMA).unwrap();
        let Wave::Rarefaction { head, tail } = s.left_wave() else { panic!("expected a left rarefaction") };
        let eps = 1e-9;
        for (inside, outside) in [(head + eps, head - eps), (tail - eps, tail + eps)] {
            let a = s.sample(inside);
            let b = s.sample(outside);
            assert!((a.rho - b.rho).abs() < 1e-7 && (a.u - b.u).abs() < 1e-7);
            assert!((a.p - b.p).abs() < 1e-7);
        }
    }

    #[test]
    fn vacuum_generation_is_an_error() {
        // a = sqrt(1.4 · 0.4) ≈ 0.7483, critical du = 4 a / 0.4 ≈ 7.483 < 10.
        let err = RiemannSolution::solve(state(1.0, -5.0, 0.4), state(1.0, 5.0, 0.4), GAMMA).unwrap_err();
        match err {
            RiemannError::VacuumGenerated { velocity_difference, critical } => {
                assert_eq!(velocity_difference, 10.0);
                assert!((critical - 10.0 * 0.56_f64.sqrt()).abs() < 1e-12);
            }
            other => panic!("unexpected error {other}"),
        }
    }

    #[test]
    fn invalid_input_is_an_error() {
        let good = state(1.0, 0.0, 1.0);
        assert_eq!(RiemannSolution::solve(good, good, 1.0), Err(RiemannError::InvalidGamma(1.0)));
        let bad = state(0.0, 0.0, 1.0);
        assert_eq!(
            RiemannSolution::solve(good, bad, GAMMA),
            Err(RiemannError::InvalidState { side: Side::Right, state: bad })
        );
        let nan = state(1.0, f64::NAN, 1.0);
        assert!(matches!(
            RiemannSolution::solve(nan, good, GAMMA),
            Err(RiemannError::InvalidState { side: Side::Left, .. })
        ));
    }
}
