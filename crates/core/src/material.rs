//! A material: a name and its constitutive models: an EOS, a strength model with the
//! viscosity of its plastic flow, and the specific heat that gives the temperature
//! `T = 300 K + E/c_v` in a solid (E measured from the reference state at 300 K, cold
//! energy neglected: spec §3's first approximation) and `T = E/c_v` in a gas (a plasma's
//! one-temperature ideal gas, spec §5), a crack model ([`crate::damage`]), and
//! for an explosive its detonation ([`crate::burn`]), whose products the EOS describes.
//!
//! [`presets`] is the material library: named materials with every parameter, its unit
//! and where the value comes from (`hefp materials` prints them, and a scenario's
//! `[[material]]` may name one with `preset = "air"`).

pub mod presets;

pub use presets::{eos_kind, preset, presets, Parameter, Preset};

use crate::burn::Detonation;
use crate::damage::Cracks;
use crate::eos::Eos;
use crate::strength::{Strength, Viscosity};
use serde::{Deserialize, Serialize};

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Material {
    pub name: String,
    pub eos: Eos,
    #[serde(default)]
    pub strength: Strength,
    /// Viscosity of the plastic flow; none: rate-independent plasticity.
    #[serde(default)]
    pub viscosity: Option<Viscosity>,
    /// Specific heat at constant volume (J/(kg K)); needed by temperature-dependent models.
    #[serde(default)]
    pub specific_heat: Option<f64>,
    /// Void growth in tension (spec §3 (21)–(27)); none: the solid holds any tension.
    #[serde(default)]
    pub cracks: Option<Cracks>,
    /// An explosive's detonation (programmed burn); none: inert.
    #[serde(default)]
    pub detonation: Option<Detonation>,
}

/// Temperature of the reference state (K).
pub const ROOM_TEMPERATURE: f64 = 300.0;

impl Material {
    /// A fluid: an EOS alone.
    pub fn fluid(name: impl Into<String>, eos: Eos) -> Self {
        Material {
            name: name.into(),
            eos,
            strength: Strength::None,
            viscosity: None,
            specific_heat: None,
            cracks: None,
            detonation: None,
        }
    }

    /// Temperature (K) at specific internal energy `e` (J/kg); room temperature
    /// without a specific heat.
    pub fn temperature(&self, e: f64) -> f64 {
        // A gas's energy is measured from absolute zero (an ideal gas's E = c_v T), a
        // solid's from its reference state at room temperature.
        let base = if self.is_gas() { 0.0 } else { ROOM_TEMPERATURE };
        self.specific_heat.map_or(ROOM_TEMPERATURE, |cv| base + e / cv)
    }

    /// Whether this is a gas: an EOS without a reference density (a solid's energy is
    /// measured from its reference state and may fall below zero in tension; its
    /// density follows its volume rate, not its cell).
    pub fn is_gas(&self) -> bool {
        self.eos.reference_density().is_none()
    }

    /// Lowest pressure (Pa) the material's faces carry: its EOS's (a gas or a liquid
    /// cannot pull), and the tension cut-off of its strength.
    pub fn min_pressure(&self) -> f64 {
        self.eos.min_pressure().max(self.tension_cutoff())
    }

    /// The most tension (a pressure, Pa) the material holds before it has failed, its
    /// own pressure floored there as its faces' are: for rock the apex of its
    /// Mohr–Coulomb line ([`crate::strength::mohr_coulomb::MohrCoulomb::tension_cutoff`]),
    /// −∞ for anything else (a metal's spall is its cracks' business).
    pub fn tension_cutoff(&self) -> f64 {
        match &self.strength {
            Strength::MohrCoulomb(m) => m.tension_cutoff(),
            _ => f64::NEG_INFINITY,
        }
    }

    /// Initial density of an explosive (kg/m³), the ρ0 of its JWL products.
    pub fn initial_density(&self) -> Option<f64> {
        match self.eos {
            Eos::Jwl { rho0, .. } => Some(rho0),
            _ => None,
        }
    }

    /// The share of its pressure a particle of this material exerts: an explosive's
    /// burnt fraction (programmed burn), 1 for anything else.
    pub fn burnt(&self, burn: f64) -> f64 {
        if self.detonation.is_some() {
            burn
        } else {
            1.0
        }
    }

    /// Density of the solid between the cracks and the degradation factor F of its
    /// strength (spec §3 (23), (25)–(27)): `(ρ, 1)` without cracks.
    pub fn cracked(&self, rho: f64, crack: f64) -> (f64, f64) {
        match &self.cracks {
            Some(c) => (crate::damage::solid_density(rho, crack), c.factor(rho, crack)),
            None => (rho, 1.0),
        }
    }

    /// Checks every model's parameters; the message names the offending one.
    pub fn validate(&self) -> Result<(), String> {
        self.eos.validate()?;
        self.strength.validate()?;
        if let Some(c) = &self.cracks {
            c.validate()?;
            if self.is_gas() {
                return Err("cracks need a solid's equation of state (one with a reference density)".into());
            }
        }
        if let Some(d) = &self.detonation {
            d.validate()?;
            if !self.is_gas() || !self.strength.is_none() {
                return Err(
                    "an explosive's EOS is that of its products: a gas's (jwl or ideal_gas), without strength".into()
                );
            }
            if d.cj_volume && self.initial_density().is_none() {
                return Err(
                    "the CJ-volume criterion needs the explosive's initial density, the rho0 of a jwl EOS".into()
                );
            }
        }
        if let Some(v) = self.viscosity {
            if !(v.eta0 > 0.0 && v.eta0.is_finite() && v.t0 >= 0.0 && v.t0.is_finite()) {
                return Err(format!("viscosity needs eta0 > 0 and t0 >= 0, got {} and {}", v.eta0, v.t0));
            }
        }
        match self.specific_heat {
            Some(cv) if !(cv > 0.0 && cv.is_finite()) => Err(format!("specific_heat must be a number > 0, got {cv}")),
            None if self.strength.needs_temperature() => {
                Err("this strength model needs a specific_heat (J/(kg K))".into())
            }
            _ => Ok(()),
        }
    }
}
