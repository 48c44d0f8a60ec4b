//! Noh's implosion problem for an ideal gas `p = (γ − 1) ρ e`.
//!
//! Reference: W. F. Noh, "Errors for calculations of strong shocks using an artificial
//! viscosity and an artificial heat flux", J. Comput. Phys. 72 (1987) 78–120.
//!
//! Initial state: cold gas (`p0 = 0`, `e0 = 0`) of uniform density `ρ0` moving towards the
//! centre (planar `j = 1`: the plane x = 0, cylindrical `j = 2`: the axis, spherical
//! `j = 3`: the point) with speed `u0 > 0`. A shock leaves the centre at constant speed
//! `D = (γ − 1) u0 / 2`, so `r_s(t) = D t`, and for `t > 0`
//!
//! ```text
//! r <= r_s:   ρ = ρ0 ((γ + 1)/(γ − 1))^j,   u = 0,    e = u0²/2,   p = (γ − 1) ρ e,
//! r >  r_s:   ρ = ρ0 (1 + u0 t / r)^(j − 1), u = −u0,  e = 0,       p = 0.
//! ```
//!
//! Units: SI (ρ in kg/m³, u in m/s, p in Pa, e in J/kg, r in m, t in s). `u` is the radial
//! (outward) velocity, negative in the inflow; `r` is the distance from the centre.

use std::fmt;

/// Hydrodynamic state at one point of Noh's solution.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NohState {
    /// Density (kg/m³).
    pub rho: f64,
    /// Radial (outward) velocity (m/s).
    pub u: f64,
    /// Pressure (Pa).
    pub p: f64,
    /// Specific internal energy (J/kg).
    pub e: f64,
}

/// Why [`noh`] rejected its arguments.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum NohError {
    /// The geometry index must be 1 (planar), 2 (cylindrical) or 3 (spherical).
    InvalidGeometry(u32),
    /// γ must be finite and greater than 1.
    InvalidGamma(f64),
    /// The ambient density must be finite and positive.
    InvalidDensity(f64),
    /// The inflow speed must be finite and positive.
    InvalidSpeed(f64),
    /// The radius must be finite and non-negative.
    InvalidRadius(f64),
    /// The time must be finite and non-negative.
    InvalidTime(f64),
}

impl fmt::Display for NohError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::InvalidGeometry(j) => write!(f, "geometry index must be 1, 2 or 3, got {j}"),
            Self::InvalidGamma(g) => write!(f, "ratio of specific heats must be > 1, got {g}"),
            Self::InvalidDensity(rho) => {
                write!(f, "ambient density must be positive and finite, got {rho}")
            }
            Self::InvalidSpeed(u) => write!(f, "inflow speed must be positive and finite, got {u}"),
            Self::InvalidRadius(r) => write!(f, "radius must be non-negative and finite, got {r}"),
            Self::InvalidTime(t) => write!(f, "time must be non-negative and finite, got {t}"),
        }
    }
}

impl std::error::Error for NohError {}

/// Shock radius `r_s = (γ − 1) u0 t / 2` (m) for inflow speed `u0` (m/s) at time `t` (s).
pub fn noh_shock_radius(gamma: f64, u0: f64, t: f64) -> f64 {
    0.5 * (gamma - 1.0) * u0 * t
}

/// Noh's solution in geometry `j` for ratio of specific heats `gamma`, ambient density
/// `rho0` (kg/m³) and inflow speed `u0 > 0` (m/s), at distance `r` (m) from the centre and
/// time `t` (s). At `t = 0` the initial state (ρ0, −u0, 0, 0) is returned everywhere; at
/// the shock itself (`r = r_s`, t > 0) the post-shock state.
pub fn noh(j: u32, gamma: f64, rho0: f64, u0: f64, r: f64, t: f64) -> Result<NohState, NohError> {
    if !(1..=3).contains(&j) {
        return Err(NohError::InvalidGeometry(j));
    }
    if !(gamma.is_finite() && gamma > 1.0) {
        return Err(NohError::InvalidGamma(gamma));
    }
    if !(rho0.is_finite() && rho0 > 0.0) {
        return Err(NohError::InvalidDensity(rho0));
    }
    if !(u0.is_finite() && u0 > 0.0) {
        return Err(NohError::InvalidSpeed(u0));
    }
    if !(r.is_finite() && r >= 0.0) {
        return Err(NohError::InvalidRadius(r));
    }
    if !(t.is_finite() && t >= 0.0) {
        return Err(NohError::InvalidTime(t));
    }
    let exponent = j as i32;
    if t == 0.0 {
        return Ok(NohState { rho: rho0, u: -u0, p: 0.0, e: 0.0 });
    }
    if r <= noh_shock_radius(gamma, u0, t) {
        let rho = rho0 * ((gamma + 1.0) / (gamma - 1.0)).powi(exponent);
        let e = 0.5 * u0 * u0;
        Ok(NohState { rho, u: 0.0, p: (gamma - 1.0) * rho * e, e })
    } else {
        let rho = rho0 * (1.0 + u0 * t / r).powi(exponent - 1);
        Ok(NohState { rho, u: -u0, p: 0.0, e: 0.0 })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GAMMA: f64 = 5.0 / 3.0;

    #[test]
    fn post_shock_state_for_gamma_five_thirds() {
        // (γ+1)/(γ−1) = 4: ρ = 4, 16, 64; e = u0²/2 = 1/2; p = (2/3) ρ / 2.
        for (j, rho) in [(1, 4.0), (2, 16.0), (3, 64.0)] {
            let s = noh(j, GAMMA, 1.0, 1.0, 0.1, 0.6).unwrap();
            assert!((s.rho - rho).abs() < 1e-12 * rho, "j = {j}: {}", s.rho);
            assert_eq!(s.u, 0.0);
            assert!((s.e - 0.5).abs() < 1e-15);
            assert!((s.p - rho / 3.0).abs() < 1e-12 * rho);
        }
    }

    #[test]
    fn shock_moves_at_one_third_of_the_inflow_speed() {
        assert!((noh_shock_radius(GAMMA, 1.0, 1.0) - 1.0 / 3.0).abs() < 1e-15);
        assert!((noh_shock_radius(GAMMA, 3.0, 0.6) - 0.6).abs() < 1e-15);
        let rs = noh_shock_radius(GAMMA, 1.0, 0.6);
        assert_eq!(noh(2, GAMMA, 1.0, 1.0, rs, 0.6).unwrap().u, 0.0);
        assert_eq!(noh(2, GAMMA, 1.0, 1.0, rs * (1.0 + 1e-12), 0.6).unwrap().u, -1.0);
    }

    #[test]
    fn upstream_density_grows_by_convergence() {
        // ρ = ρ0 (1 + u0 t / r)^(j−1) at r = 0.5, u0 t = 1: factors 1, 3, 9.
        for (j, rho) in [(1, 2.0), (2, 6.0), (3, 18.0)] {
            let s = noh(j, GAMMA, 2.0, 2.0, 0.5, 0.5).unwrap();
            assert!((s.rho - rho).abs() < 1e-12 * rho, "j = {j}: {}", s.rho);
            assert_eq!((s.u, s.p, s.e), (-2.0, 0.0, 0.0));
        }
    }

    /// Mass conservation: the gas inside the shock started inside `r_s + u0 t`, so
    /// `ρ_post r_s^j = ρ0 (r_s + u0 t)^j`; the upstream profile carries the same mass flux
    /// to the shock, `ρ_pre(r_s+) r_s^(j−1) = ρ0 (r_s + u0 t)^(j−1)`.
    #[test]
    fn shocked_mass_equals_inflowing_mass() {
        for j in 1..=3 {
            let (gamma, u0, t) = (1.4, 1.7, 0.9);
            let rs = noh_shock_radius(gamma, u0, t);
            let post = noh(j, gamma, 1.0, u0, 0.0, t).unwrap();
            let jf = f64::from(j);
            let inflow = (rs + u0 * t).powf(jf);
            assert!((post.rho * rs.powf(jf) - inflow).abs() < 1e-12 * inflow, "j = {j}");
            let r = rs * (1.0 + 1e-14);
            let pre = noh(j, gamma, 1.0, u0, r, t).unwrap();
            let flux = (r + u0 * t).powf(jf - 1.0);
            assert!((pre.rho * r.powf(jf - 1.0) - flux).abs() < 1e-12 * flux, "j = {j}");
        }
    }

    #[test]
    fn initial_state_and_invalid_input() {
        assert_eq!(noh(3, GAMMA, 1.0, 1.0, 0.0, 0.0), Ok(NohState { rho: 1.0, u: -1.0, p: 0.0, e: 0.0 }));
        assert_eq!(noh(0, GAMMA, 1.0, 1.0, 0.1, 0.1), Err(NohError::InvalidGeometry(0)));
        assert_eq!(noh(3, 1.0, 1.0, 1.0, 0.1, 0.1), Err(NohError::InvalidGamma(1.0)));
        assert_eq!(noh(3, GAMMA, 0.0, 1.0, 0.1, 0.1), Err(NohError::InvalidDensity(0.0)));
        assert_eq!(noh(3, GAMMA, 1.0, -1.0, 0.1, 0.1), Err(NohError::InvalidSpeed(-1.0)));
        assert_eq!(noh(3, GAMMA, 1.0, 1.0, -0.1, 0.1), Err(NohError::InvalidRadius(-0.1)));
        assert_eq!(noh(3, GAMMA, 1.0, 1.0, 0.1, -0.1), Err(NohError::InvalidTime(-0.1)));
    }
}
