//! A plasma's mean free paths for thermal radiation (spec §5, seed (82)–(83)): the
//! Rosseland length `l_R` (m), which sets the diffusion `κ^p = 16 σ l_R T³/3`, and the
//! Planck length `l_P` (m), which sets the emission `4 σ T⁴/l_P` (W/m³) of an optically
//! thin plasma; the transport itself is [`crate::physics::radiation`].
//!
//! **Free–free** (bremsstrahlung of a fully ionised plasma, the only opacity of the seed's
//! hot neon that needs no atomic data):
//!
//! ```text
//!   P_ff = 1.69×10⁻³⁸ z² n_i n_e √T_e   W/m³   (NRL Plasma Formulary; T_e in eV, n in m⁻³)
//!   l_P  = 4 σ T⁴/P_ff                          (the Planck mean: P_ff = 4 σ T⁴/l_P)
//!   l_R  = 4.8×10³⁴ T^{7/2}/(z² n_i n_e)  m     (Zel'dovich & Raizer (1966) ch. V §7; T in K)
//! ```
//!
//! so `l_R ≈ 33 l_P` at every temperature and density. Bound–free and line radiation are
//! left out: below full ionisation they emit more, so this is the least a plasma loses.

use crate::resistivity::{Plasma, KELVIN_PER_EV};
use serde::{Deserialize, Serialize};

/// Stefan–Boltzmann constant (W/(m² K⁴), CODATA 2018).
pub const STEFAN_BOLTZMANN: f64 = 5.670_374_419e-8;
/// Speed of light (m/s).
pub const LIGHT_SPEED: f64 = 299_792_458.0;
/// The radiation constant `a = 4σ/c` (J/(m³ K⁴)): the equilibrium energy density `a T⁴`.
pub const RADIATION_CONSTANT: f64 = 4.0 * STEFAN_BOLTZMANN / LIGHT_SPEED;

/// `radiation = {...}` in `[mhd]`: the opacity of the radiating gas.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum Opacity {
    /// Fixed Rosseland and Planck lengths (m).
    Constant { rosseland_length: f64, planck_length: f64 },
    /// The free–free opacity of the plasma's ions at their charge (needs `[mhd]`'s
    /// `plasma`).
    FreeFree {},
}

/// The bremsstrahlung power density `P_ff` (W/m³) at ion density `ni` (m⁻³), charge
/// `z` and electron temperature `te` (K).
pub fn free_free_power(ni: f64, z: f64, te: f64) -> f64 {
    1.69e-38 * z * z * ni * (z * ni) * (te / KELVIN_PER_EV).sqrt()
}

impl Opacity {
    pub fn validate(&self) -> Result<(), String> {
        if let Opacity::Constant { rosseland_length, planck_length } = self {
            for (name, v) in [("rosseland_length", rosseland_length), ("planck_length", planck_length)] {
                if !(*v > 0.0 && v.is_finite()) {
                    return Err(format!("{name} must be a length in m > 0, got {v}"));
                }
            }
        }
        Ok(())
    }

    pub fn needs_plasma(&self) -> bool {
        matches!(self, Opacity::FreeFree {})
    }

    /// The Rosseland and Planck lengths `(l_R, l_P)` (m) at density `rho` (kg/m³) and
    /// temperature `t` (K) of a plasma of `ions`; infinite where nothing absorbs (no
    /// charge).
    pub fn lengths(&self, rho: f64, t: f64, ions: &Plasma) -> (f64, f64) {
        match *self {
            Opacity::Constant { rosseland_length, planck_length } => (rosseland_length, planck_length),
            Opacity::FreeFree {} => {
                let ni = rho / ions.ion_mass;
                let z2nn = ions.charge * ions.charge * ni * (ions.charge * ni);
                if !(z2nn > 0.0 && t > 0.0) {
                    return (f64::INFINITY, f64::INFINITY);
                }
                let rosseland = 4.8e34 * t.powf(3.5) / z2nn;
                let planck = 4.0 * STEFAN_BOLTZMANN * t.powi(4) / free_free_power(ni, ions.charge, t);
                (rosseland, planck)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_free_free_lengths_keep_their_ratio_and_scale_as_t_to_the_seven_halves() {
        let ions = Plasma { ion_mass: 3.35e-26, charge: 8.0 };
        let f = Opacity::FreeFree {};
        let (r1, p1) = f.lengths(0.1, 1e6, &ions);
        let (r2, p2) = f.lengths(0.2, 2e6, &ions);
        // 4σ·√11604.5/1.69e-38 = 1.446e33, so l_R/l_P = 4.8e34/1.446e33.
        assert!((r1 / p1 - 33.2).abs() < 0.1, "l_R/l_P = {}", r1 / p1);
        assert!((r2 / r1 / (2f64.powf(3.5) / 4.0) - 1.0).abs() < 1e-12);
        assert!((p2 / p1 / (2f64.powf(3.5) / 4.0) - 1.0).abs() < 1e-12);
        // NRL's form in its units, 1.69e-32 W/cm³ · N_e √T_e Z² N_i: 10¹⁴ cm⁻³ of
        // protons at 1 keV radiate 5.34e-3 W/cm³.
        let p = free_free_power(1e20, 1.0, 1000.0 * KELVIN_PER_EV);
        assert!((p * 1e-6 / 5.344e-3 - 1.0).abs() < 1e-3, "P_ff = {p}");
    }
}
