//! Electrical resistivity η (Ω m) of a plasma, for the resistive term `η j` of Ohm's
//! law (spec §5, seed (60)); the field it diffuses is [`crate::physics::induction`].
//!
//! **Spitzer** (electron–ion collisions; NRL Plasma Formulary, the resistivity across
//! the field, which is the one an azimuthal field's current `j ⊥ B` sees):
//!
//! ```text
//!   η_ei = 1.03×10⁻⁴ Z lnΛ T_e^{-3/2}        (Ω m, T_e in eV)
//!   lnΛ  = 23 − ln(n_e^{1/2} Z T_e^{-3/2})    (T_e < 10 Z² eV; n_e in cm⁻³)
//!   lnΛ  = 24 − ln(n_e^{1/2} T_e^{-1})        (T_e > 10 Z² eV)
//! ```
//!
//! with `n_e = Z ρ/m_i` and the ions' charge Z (1 where the gas is partly ionised,
//! `Z < 1`, its ions singly charged). The Coulomb logarithm is held at 2 or more: below it the
//! plasma is strongly coupled and the formula has no meaning; a cold, dense start
//! would otherwise get a negative resistivity.
//!
//! **Electron–neutral collisions** in a weakly ionised start (the seed's neon at
//! 2000 K with Z = 0.1, spec §5): where `Z < 1`, a fraction `1 − Z` of the atoms is
//! neutral and the electrons' drag on it adds
//!
//! ```text
//!   η_en = m_e ν_en/(n_e e²) = m_e ((1 − Z)/Z) σ_en v̄_e / e²,   v̄_e = √(8 k T_e/(π m_e))
//! ```
//!
//! (a momentum-transfer cross-section σ_en of the gas, m²); `η = η_ei + η_en`.
//! Z is the particle's mean ion charge (the scenario's fixed [`Plasma`] charge, or
//! its own with [`crate::ionisation`]); `T_e` is the electrons' temperature with two temperatures
//! ([`crate::two_temperature`]), the material's otherwise.

use serde::{Deserialize, Serialize};

/// Electron mass (kg), elementary charge (C), Boltzmann constant (J/K): CODATA 2018.
pub const ELECTRON_MASS: f64 = 9.109_383_701_5e-31;
pub const ELEMENTARY_CHARGE: f64 = 1.602_176_634e-19;
pub const BOLTZMANN: f64 = 1.380_649e-23;
/// Kelvin per electronvolt.
pub const KELVIN_PER_EV: f64 = ELEMENTARY_CHARGE / BOLTZMANN;

/// The least Coulomb logarithm the Spitzer resistivity takes.
pub const COULOMB_LOG_FLOOR: f64 = 2.0;

/// `plasma = {...}` in `[mhd]`: the ions of a plasma, for the models that count its
/// particles (the Spitzer resistivity, two temperatures).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Plasma {
    /// Ion mass (kg): neon 3.35e-26.
    pub ion_mass: f64,
    /// Mean ion charge Z (> 0): the start's, where `[mhd].ionisation` is on.
    pub charge: f64,
}

impl Plasma {
    /// The same ions at mean charge `z`: a particle's.
    pub fn with_charge(self, z: f64) -> Plasma {
        Plasma { charge: z, ..self }
    }

    /// Electron density `Z ρ/m_i` (m⁻³) at density `rho` (kg/m³).
    pub fn electron_density(&self, rho: f64) -> f64 {
        self.charge * rho / self.ion_mass
    }

    /// The charge of the ions the electrons collide with: the mean charge, or 1 where
    /// the gas is partly ionised (`Z < 1`: a fraction Z of the atoms singly ionised,
    /// the rest neutral).
    pub fn ion_charge(&self) -> f64 {
        self.charge.max(1.0)
    }

    pub fn validate(&self) -> Result<(), String> {
        for (name, v, unit) in [("ion_mass", self.ion_mass, "kg"), ("charge", self.charge, "the mean ion charge")] {
            if !(v > 0.0 && v.is_finite()) {
                return Err(format!("{name} must be a number > 0 ({unit}), got {v}"));
            }
        }
        Ok(())
    }
}

/// `resistivity = {...}` in `[mhd]`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum Resistivity {
    /// A fixed resistivity `value` (Ω m).
    Constant { value: f64 },
    /// Spitzer's, with electron–neutral drag where the gas is partly ionised; the ions
    /// are `[mhd]`'s `plasma`.
    Spitzer {
        /// A fixed Coulomb logarithm; computed from n_e and T_e when absent.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        coulomb_log: Option<f64>,
        /// Electron–neutral momentum-transfer cross-section (m²); 0 leaves the
        /// neutrals out.
        #[serde(default)]
        neutral_cross_section: f64,
    },
}

/// Coulomb logarithm (≥ [`COULOMB_LOG_FLOOR`]) at electron density `ne` (m⁻³),
/// temperature `te_ev` (eV) and charge `z` (NRL Plasma Formulary, electron–ion).
pub fn coulomb_log(ne: f64, te_ev: f64, z: f64) -> f64 {
    let ne_cc = ne * 1e-6;
    let l = if te_ev < 10.0 * z * z {
        23.0 - (ne_cc.sqrt() * z * te_ev.powf(-1.5)).ln()
    } else {
        24.0 - (ne_cc.sqrt() / te_ev).ln()
    };
    l.max(COULOMB_LOG_FLOOR)
}

/// Spitzer's resistivity across the field (Ω m).
pub fn spitzer(z: f64, coulomb_log: f64, te_ev: f64) -> f64 {
    1.03e-4 * z * coulomb_log * te_ev.powf(-1.5)
}

impl Resistivity {
    /// η (Ω m) at density `rho` (kg/m³) and electron temperature `te` (K) of a plasma
    /// of ions `plasma` (which a constant resistivity does not read).
    pub fn at(&self, rho: f64, te: f64, plasma: &Plasma) -> f64 {
        match *self {
            Resistivity::Constant { value } => value,
            Resistivity::Spitzer { coulomb_log: fixed, neutral_cross_section } => {
                let (z, zi) = (plasma.charge, plasma.ion_charge());
                // Held at 1 K: a particle whose electrons have no energy left (cold
                // matter, or the clamp of the two-temperature split) conducts poorly,
                // not infinitely badly.
                let te = te.max(1.0);
                let te_ev = te / KELVIN_PER_EV;
                let l = fixed.unwrap_or_else(|| coulomb_log(plasma.electron_density(rho), te_ev, zi));
                let neutral = ELECTRON_MASS * crate::conductivity::electron_neutral_rate(te, z, neutral_cross_section)
                    / (ELEMENTARY_CHARGE * ELEMENTARY_CHARGE);
                spitzer(zi, l, te_ev) + neutral
            }
        }
    }

    /// Whether η depends on the plasma (its ions and its electrons' temperature).
    pub fn needs_plasma(&self) -> bool {
        matches!(self, Resistivity::Spitzer { .. })
    }

    pub fn validate(&self) -> Result<(), String> {
        match *self {
            Resistivity::Constant { value } => {
                if value >= 0.0 && value.is_finite() {
                    Ok(())
                } else {
                    Err(format!("value must be a resistivity in Ohm m >= 0, got {value}"))
                }
            }
            Resistivity::Spitzer { coulomb_log, neutral_cross_section } => {
                if let Some(l) = coulomb_log {
                    if !(l > 0.0 && l.is_finite()) {
                        return Err(format!("coulomb_log must be a number > 0, got {l}"));
                    }
                }
                if !(neutral_cross_section >= 0.0 && neutral_cross_section.is_finite()) {
                    return Err(format!(
                        "neutral_cross_section must be a cross-section in m^2 >= 0, got {neutral_cross_section}"
                    ));
                }
                Ok(())
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// NRL Plasma Formulary: η⊥ = 1.03×10⁻² Z lnΛ T^{-3/2} Ω cm; at 1 keV, Z = 1,
    /// lnΛ = 10 that is 3.26×10⁻⁸ Ω m (a hot plasma conducts like copper at 20 K).
    #[test]
    fn spitzer_at_one_kev_is_the_formulary_value() {
        let eta = spitzer(1.0, 10.0, 1000.0);
        assert!((eta / 3.257e-8 - 1.0).abs() < 1e-3, "{eta}");
        // η ∝ T^{-3/2}: four times hotter, eight times smaller.
        assert!((spitzer(1.0, 10.0, 4000.0) * 8.0 / eta - 1.0).abs() < 1e-12);
    }

    /// lnΛ of a fusion plasma (n_e = 10²⁰ m⁻³, 10 keV) is about 17; that of a
    /// laboratory pinch (10²⁵ m⁻³, 100 eV, Z = 8) about 6; a cold dense gas hits the floor.
    #[test]
    fn the_coulomb_logarithm_has_its_textbook_values_and_a_floor() {
        let l = coulomb_log(1e20, 1e4, 1.0);
        assert!((l - 17.1).abs() < 0.1, "{l}");
        let l = coulomb_log(1e25, 100.0, 8.0);
        assert!((5.5..6.5).contains(&l), "{l}");
        assert_eq!(coulomb_log(1e28, 0.2, 0.1), COULOMB_LOG_FLOOR);
    }

    /// The seed's neon start (ρ = 0.1 kg/m³, 2000 K, Z = 0.1): with σ_en = 10⁻²⁰ m² the
    /// neutrals add m_e (0.9/0.1) σ v̄_e/e² ≈ 0.9 µΩ m beside Spitzer's.
    #[test]
    fn neutrals_add_their_drag_in_a_weakly_ionised_gas() {
        let neon = Plasma { ion_mass: 3.35e-26, charge: 0.1 };
        let base = Resistivity::Spitzer { coulomb_log: None, neutral_cross_section: 0.0 };
        let with = Resistivity::Spitzer { coulomb_log: None, neutral_cross_section: 1e-20 };
        let v = (8.0 * BOLTZMANN * 2000.0 / (std::f64::consts::PI * ELECTRON_MASS)).sqrt();
        let expected = ELECTRON_MASS * 9.0 * 1e-20 * v / (ELEMENTARY_CHARGE * ELEMENTARY_CHARGE);
        let added = with.at(0.1, 2000.0, &neon) - base.at(0.1, 2000.0, &neon);
        assert!((added / expected - 1.0).abs() < 1e-12);
        assert!((0.5e-6..1.5e-6).contains(&added), "{added}");
        assert!(Plasma { ion_mass: 3.35e-26, charge: 0.0 }.validate().is_err());
    }
}
