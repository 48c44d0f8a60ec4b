//! Rock strength for impacts (spec §4a, seed (41)–(42)): a Mohr–Coulomb yield line
//! capped by the von Mises limit,
//!
//! ```text
//! Y(p) = min(C0 + α_f p, Y_vm),   Y ≥ 0,   S:S ≤ (2/3) Y²,
//! ```
//!
//! `C0` the cohesion (Pa), `α_f` the slope of the yield line against the pressure
//! (dimensionless), `Y_vm` the von Mises limit (Pa). Rock in tension below
//! `p = −C0/α_f` holds no shear, and no more tension either: there it has failed, and
//! its pressure and its faces' stop at that tension (`Material::tension_cutoff`; the
//! tension cut-off that geomechanics codes put on a Mohr–Coulomb material, which may
//! not exceed the line's apex). Without it a 10 km impact's granite ejecta held
//! −1.5 GPa at 0.57 ρ0 across kilometres of empty cell, were drawn to the axis at
//! 7 km/s and collapsed. The return onto the surface is the exact relaxation
//! of [`super::plasticity`] at the particle's pressure: as η → 0, the radial return.
//! The shear modulus is constant.

use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MohrCoulomb {
    /// Shear modulus G (Pa).
    pub shear_modulus: f64,
    /// Cohesion C0 (Pa): the strength at zero pressure.
    pub cohesion: f64,
    /// Slope α_f of the yield line, dY/dp.
    pub friction: f64,
    /// The von Mises limit Y_vm (Pa) that caps the line.
    pub von_mises_limit: f64,
}

impl MohrCoulomb {
    /// Yield stress (Pa) at pressure `p` (Pa).
    pub fn yield_stress(&self, p: f64) -> f64 {
        (self.cohesion + self.friction * p).min(self.von_mises_limit).max(0.0)
    }

    /// The most tension (a pressure, Pa, ≤ 0) the rock carries: the apex `−C0/α_f` of
    /// the yield line (−∞ for a line without friction).
    pub fn tension_cutoff(&self) -> f64 {
        if self.friction > 0.0 {
            -self.cohesion / self.friction
        } else {
            f64::NEG_INFINITY
        }
    }

    pub fn validate(&self) -> Result<(), String> {
        for (name, v) in [("shear_modulus", self.shear_modulus), ("von_mises_limit", self.von_mises_limit)] {
            if !(v > 0.0 && v.is_finite()) {
                return Err(format!("{name} must be a number > 0 (Pa), got {v}"));
            }
        }
        if !(self.cohesion >= 0.0 && self.cohesion <= self.von_mises_limit) {
            return Err(format!(
                "cohesion must be a number from 0 to von_mises_limit ({} Pa), got {}",
                self.von_mises_limit, self.cohesion
            ));
        }
        if !(self.friction >= 0.0 && self.friction.is_finite()) {
            return Err(format!("friction must be a number >= 0, got {}", self.friction));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::strength::plasticity::{magnitude, relax};

    const GRANITE: MohrCoulomb =
        MohrCoulomb { shear_modulus: 24e9, cohesion: 10e6, friction: 2.0, von_mises_limit: 2.5e9 };

    #[test]
    fn the_yield_line_rises_with_pressure_to_the_von_mises_cap() {
        assert_eq!(GRANITE.yield_stress(0.0), 10e6);
        assert_eq!(GRANITE.yield_stress(100e6), 210e6);
        assert_eq!(GRANITE.yield_stress(5e9), 2.5e9);
        // Tension beyond −C0/α_f holds no shear.
        assert_eq!(GRANITE.yield_stress(-5e6), 0.0);
        assert_eq!(GRANITE.yield_stress(-1e9), 0.0);
    }

    #[test]
    fn the_return_lands_on_the_surface_of_the_particles_pressure() {
        // A deviator well outside the surface, relaxed with η → 0 at three pressures:
        // its invariant S:S ends at (2/3) Y(p)², its direction unchanged.
        let s = [3e9, -1e9, 2e9, -2e9];
        for p in [0.0, 200e6, 3e9] {
            let y = GRANITE.yield_stress(p);
            let (r, _) = relax(s, y, GRANITE.shear_modulus, 0.0, 1e-6);
            let ss = magnitude(r).powi(2);
            assert!((ss / (2.0 / 3.0 * y * y) - 1.0).abs() < 1e-12, "p = {p}: S:S {ss}");
            let k = r[0] / s[0];
            for c in 0..4 {
                assert!((r[c] - k * s[c]).abs() <= 1e-9 * s[c].abs(), "component {c} turned");
            }
        }
    }

    #[test]
    fn rock_carries_no_tension_beyond_the_apex_of_its_line() {
        // C0 = 10 MPa, α_f = 2: the line reaches zero strength at −5 MPa.
        assert_eq!(GRANITE.tension_cutoff(), -5e6);
        assert_eq!(GRANITE.yield_stress(GRANITE.tension_cutoff()), 0.0);
        assert_eq!(MohrCoulomb { friction: 0.0, ..GRANITE }.tension_cutoff(), f64::NEG_INFINITY);
    }

    #[test]
    fn bad_parameters_are_named() {
        let bad = MohrCoulomb { cohesion: 3e9, ..GRANITE };
        assert!(bad.validate().unwrap_err().contains("cohesion"));
        let bad = MohrCoulomb { friction: -1.0, ..GRANITE };
        assert!(bad.validate().unwrap_err().contains("friction"));
        assert!(GRANITE.validate().is_ok());
    }
}
