//! Thermal conductivity κ (W/(m K)) of a plasma's electrons and of its ions, for the heat
//! fluxes `q = −κ ∇T` (spec §5, seed (78) and (80)); the conduction itself is
//! [`crate::physics::conduction`].
//!
//! **Braginskii across the field.** With the field azimuthal, every gradient in the
//! (r, z) plane is across it, and the electrons conduct with (Braginskii 1965)
//!
//! ```text
//!   κ⊥ = (n_e k² T_e τ_e/m_e) γ⊥(x, Z),   x = ω_ce τ_e = e B τ_e/m_e
//!   τ_e = 3.44×10⁵ T_e^{3/2}/(n_e Z lnΛ) s          (NRL; T_e in eV, n_e in cm⁻³)
//! ```
//!
//! with γ⊥ from [`crate::braginskii`]: Spitzer's `3.16 n_e k² T_e τ_e/m_e` without a
//! field at Z = 1 (12.5 at Z = ∞), falling as `1/x²` in a strong one; Z is each
//! particle's charge, and the ions' charge Zi = max(Z, 1) (a partly ionised gas's ions
//! are singly charged, as the resistivity's).
//!
//! **Neutrals.** In a partly ionised gas (Z < 1) the electrons also collide with the
//! neutral atoms, a fraction `1 − Z` of them, at the resistivity's momentum-transfer
//! cross-section σ_en ([`crate::resistivity`]):
//!
//! ```text
//!   1/τ_e = 1/τ_ei + ν_en,   ν_en = ((1 − Z)/Z) n_e σ_en v̄_e,   v̄_e = √(8 k T_e/(π m_e))
//! ```
//!
//! which shortens τ_e for the conduction and the thermoelectric coefficients as the
//! drag raises η (a Lorentz-gas correction to Braginskii's coefficients is left out).
//!
//! **The ions**, across the field (Braginskii 1965; NRL Plasma Formulary):
//!
//! ```text
//!   κ⊥ⁱ = (n_i k² T_i τ_i/m_i) (2 x² + 2.645)/(x⁴ + 2.70 x² + 0.677),   x = ω_ci τ_i = Z e B τ_i/m_i
//!   τ_i = 2.09×10⁷ T_i^{3/2} μ^{1/2}/(n_i Z⁴ lnΛ) s   (NRL; T_i in eV, n_i in cm⁻³, μ = m_i/m_p)
//! ```
//!
//! (3.906 n_i k² T_i τ_i/m_i without a field), n_i = ρ/m_i, with the electrons'
//! Coulomb logarithm at the ions' temperature.

use crate::braginskii::Electrons;
use crate::resistivity::{coulomb_log, Plasma, BOLTZMANN, ELECTRON_MASS, ELEMENTARY_CHARGE, KELVIN_PER_EV};
use serde::{Deserialize, Serialize};

/// `conduction = {...}` in `[mhd]`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum Conductivity {
    /// A fixed conductivity `value` (W/(m K)).
    Constant { value: f64 },
    /// The electrons', across the field (needs `[mhd]`'s `plasma`).
    Braginskii {},
}

/// The electron collision time τ_e (s) at density `ne` (m⁻³), temperature `te_ev` (eV),
/// charge `z`.
pub fn electron_collision_time(ne: f64, te_ev: f64, z: f64) -> f64 {
    3.44e5 * te_ev.powf(1.5) / (ne * 1e-6 * z * coulomb_log(ne, te_ev, z))
}

/// The electron–neutral collision frequency per electron density, `ν_en/n_e` (m³/s), at
/// electron temperature `te` (K) and mean charge `z` (0 where `z ≥ 1`), cross-section
/// `neutral_cross_section` (m²).
pub fn electron_neutral_rate(te: f64, z: f64, neutral_cross_section: f64) -> f64 {
    if z < 1.0 && neutral_cross_section > 0.0 {
        let mean_speed = (8.0 * BOLTZMANN * te / (std::f64::consts::PI * ELECTRON_MASS)).sqrt();
        (1.0 - z) / z * neutral_cross_section * mean_speed
    } else {
        0.0
    }
}

/// The electrons' collision time τ_e (s), with the ions (charge max(z, 1)) and the
/// neutrals, and Hall parameter `x = e |B| τ_e/m_e` at density `ne` (m⁻³), temperature
/// `te` (K), mean charge `z`, field `b` (T) and electron–neutral cross-section
/// `neutral_cross_section` (m²).
pub fn electron_hall_parameter(ne: f64, te: f64, z: f64, b: f64, neutral_cross_section: f64) -> (f64, f64) {
    let ions = electron_collision_time(ne, te / KELVIN_PER_EV, z.max(1.0));
    let neutrals = ne * electron_neutral_rate(te, z, neutral_cross_section);
    let tau = if neutrals > 0.0 { 1.0 / (1.0 / ions + neutrals) } else { ions };
    (tau, ELEMENTARY_CHARGE * b.abs() * tau / ELECTRON_MASS)
}

/// Braginskii's κ⊥ (W/(m K)) at electron density `ne` (m⁻³), temperature `te` (K),
/// mean charge `z`, field `b` (T) and electron–neutral cross-section (m²).
pub fn braginskii_perpendicular(ne: f64, te: f64, z: f64, b: f64, neutral_cross_section: f64) -> f64 {
    let (tau, x) = electron_hall_parameter(ne, te, z, b, neutral_cross_section);
    ne * BOLTZMANN * BOLTZMANN * te * tau / ELECTRON_MASS * Electrons::at_charge(z).conductivity(x)
}

/// Proton mass (kg, CODATA 2018).
const PROTON_MASS: f64 = 1.672_621_923_69e-27;

/// The ion collision time τ_i (s) at ion density `ni` (m⁻³), temperature `ti_ev` (eV),
/// charge `z` and ion mass `mi` (kg), with the Coulomb logarithm `l`.
pub fn ion_collision_time(ni: f64, ti_ev: f64, z: f64, mi: f64, l: f64) -> f64 {
    2.09e7 * ti_ev.powf(1.5) * (mi / PROTON_MASS).sqrt() / (ni * 1e-6 * z.powi(4) * l)
}

/// Braginskii's ion κ⊥ (W/(m K)) at ion density `ni` (m⁻³), temperature `ti` (K),
/// charge `z`, ion mass `mi` (kg) and field `b` (T).
pub fn braginskii_ion_perpendicular(ni: f64, ti: f64, z: f64, mi: f64, b: f64) -> f64 {
    let ti_ev = ti / KELVIN_PER_EV;
    let tau = ion_collision_time(ni, ti_ev, z, mi, coulomb_log(z * ni, ti_ev, z));
    let x = z * ELEMENTARY_CHARGE * b.abs() * tau / mi;
    let x2 = x * x;
    ni * BOLTZMANN * BOLTZMANN * ti * tau / mi * (2.0 * x2 + 2.645) / (x2 * x2 + 2.70 * x2 + 0.677)
}

impl Conductivity {
    /// The ions' κ (W/(m K)) at density `rho` (kg/m³), ion temperature `ti` (K) and field
    /// `b` (T) of a plasma of ions `plasma`.
    pub fn of_ions(&self, rho: f64, ti: f64, b: f64, plasma: &Plasma) -> f64 {
        match *self {
            Conductivity::Constant { value } => value,
            Conductivity::Braginskii {} => braginskii_ion_perpendicular(
                rho / plasma.ion_mass,
                ti.max(1.0),
                plasma.ion_charge(),
                plasma.ion_mass,
                b,
            ),
        }
    }

    /// κ (W/(m K)) at density `rho` (kg/m³), electron temperature `te` (K) and field `b`
    /// (T) of a plasma of ions `plasma` with electron–neutral cross-section
    /// `neutral_cross_section` (m²; neither read by a constant conductivity).
    pub fn at(&self, rho: f64, te: f64, b: f64, plasma: &Plasma, neutral_cross_section: f64) -> f64 {
        match *self {
            Conductivity::Constant { value } => value,
            Conductivity::Braginskii {} => braginskii_perpendicular(
                plasma.electron_density(rho),
                te.max(1.0),
                plasma.charge,
                b,
                neutral_cross_section,
            ),
        }
    }

    pub fn needs_plasma(&self) -> bool {
        matches!(self, Conductivity::Braginskii {})
    }

    pub fn validate(&self) -> Result<(), String> {
        match *self {
            Conductivity::Constant { value } if !(value >= 0.0 && value.is_finite()) => {
                Err(format!("value must be a conductivity in W/(m K) >= 0, got {value}"))
            }
            _ => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Without a field, Spitzer's `3.1616 n k² T τ/m_e`; in a strong one, Braginskii's
    /// `4.664 n k² T/(m_e ω² τ)`; and the field always lowers it.
    #[test]
    fn the_conductivity_has_its_two_limits() {
        let (ne, te) = (1e25, 100.0 * KELVIN_PER_EV);
        let tau = electron_collision_time(ne, 100.0, 1.0);
        let free = ne * BOLTZMANN * BOLTZMANN * te * tau / ELECTRON_MASS;
        assert!((braginskii_perpendicular(ne, te, 1.0, 0.0, 0.0) / (3.1616 * free) - 1.0).abs() < 1e-3);
        let b = 1e3;
        let omega = ELEMENTARY_CHARGE * b / ELECTRON_MASS;
        let strong = 4.664 * free / (omega * tau).powi(2);
        assert!((braginskii_perpendicular(ne, te, 1.0, b, 0.0) / strong - 1.0).abs() < 0.01);
        let k: Vec<f64> =
            [0.0, 1.0, 10.0, 100.0].iter().map(|&b| braginskii_perpendicular(ne, te, 1.0, b, 0.0)).collect();
        assert!(k.windows(2).all(|w| w[1] < w[0]), "{k:?}");
    }

    /// The ions: 3.906 n k² T τ_i/m_i without a field, `2 n k² T/(m_i ω_ci² τ_i)` in a
    /// strong one; NRL's τ_i for protons at 1 keV, 10¹⁴ cm⁻³, lnΛ = 15: 0.44 ms; and at
    /// one temperature the ions conduct `(3.906/3.16) (τ_i/τ_e)(m_e/m_i)`, about
    /// `1.75 √(m_e/m_p)` = 0.041 of the electrons' for protons.
    #[test]
    fn the_ions_conductivity_has_its_two_limits_and_the_formulary_s_time() {
        let (ni, ti) = (1e20, 1000.0 * KELVIN_PER_EV);
        let tau = ion_collision_time(ni, 1000.0, 1.0, PROTON_MASS, 15.0);
        assert!((tau / (2.09e7 * 1000f64.powf(1.5) / (1e14 * 15.0)) - 1.0).abs() < 1e-12);
        assert!((4.3e-4..4.5e-4).contains(&tau), "{tau}");
        let l = coulomb_log(ni, 1000.0, 1.0);
        let tau = ion_collision_time(ni, 1000.0, 1.0, PROTON_MASS, l);
        let free = ni * BOLTZMANN * BOLTZMANN * ti * tau / PROTON_MASS;
        let k0 = braginskii_ion_perpendicular(ni, ti, 1.0, PROTON_MASS, 0.0);
        assert!((k0 / (3.906 * free) - 1.0).abs() < 1e-3, "{}", k0 / free);
        let b = 10.0;
        let omega = ELEMENTARY_CHARGE * b / PROTON_MASS;
        let strong = 2.0 * free / (omega * tau).powi(2);
        assert!((braginskii_ion_perpendicular(ni, ti, 1.0, PROTON_MASS, b) / strong - 1.0).abs() < 0.01);
        let ratio = k0 / braginskii_perpendicular(ni, ti, 1.0, 0.0, 0.0);
        assert!((0.035..0.047).contains(&ratio), "ions over electrons {ratio}");
    }

    /// A partly ionised gas (Z = 0.1): its electrons collide with singly charged ions
    /// (τ_ei as at Z = 1 for the same n_e) and with the neutrals, `1/τ = 1/τ_ei + ν_en`,
    /// ν_en = 9 n_e σ v̄_e; and the resistivity's drag is `m_e ν_en/(n_e e²)` of the same
    /// ν_en.
    #[test]
    fn neutrals_shorten_the_electrons_collision_time_as_they_raise_the_resistivity() {
        let (ne, te, sigma) = (1e20, KELVIN_PER_EV, 1e-19);
        let ions = electron_collision_time(ne, 1.0, 1.0);
        assert_eq!(electron_hall_parameter(ne, te, 0.1, 0.0, 0.0).0, ions);
        let mean_speed = (8.0 * BOLTZMANN * te / (std::f64::consts::PI * ELECTRON_MASS)).sqrt();
        let nu = 9.0 * ne * sigma * mean_speed;
        let (tau, x) = electron_hall_parameter(ne, te, 0.1, 2.0, sigma);
        assert!((tau * (1.0 / ions + nu) - 1.0).abs() < 1e-12, "{tau} against {}", 1.0 / (1.0 / ions + nu));
        assert!((x / (ELEMENTARY_CHARGE * 2.0 * tau / ELECTRON_MASS) - 1.0).abs() < 1e-12);
        assert!(nu * ions > 0.01, "the neutrals matter here: ν_en τ_ei = {}", nu * ions);
        let plasma = Plasma { ion_mass: 3.35e-26, charge: 0.1 };
        let rho = ne * plasma.ion_mass / plasma.charge;
        let eta =
            |sigma: f64| crate::resistivity::Resistivity::Spitzer { coulomb_log: None, neutral_cross_section: sigma };
        let drag = eta(sigma).at(rho, te, &plasma) - eta(0.0).at(rho, te, &plasma);
        let expected = ELECTRON_MASS * nu / (ne * ELEMENTARY_CHARGE * ELEMENTARY_CHARGE);
        assert!((drag / expected - 1.0).abs() < 1e-9, "{drag} against {expected}");
    }

    /// NRL: τ_e = 3.44 × 10⁵ T^{3/2}/(n lnΛ) s; 1 keV, 10¹⁴ cm⁻³, lnΛ = 14.8: 7.4 µs.
    #[test]
    fn the_electron_collision_time_is_the_formulary_s() {
        let tau = electron_collision_time(1e20, 1000.0, 1.0);
        let l = coulomb_log(1e20, 1000.0, 1.0);
        assert!((tau - 3.44e5 * 1000f64.powf(1.5) / (1e14 * l)).abs() < 1e-12 * tau);
        assert!((7.2e-6..7.5e-6).contains(&tau), "{tau}");
    }
}
