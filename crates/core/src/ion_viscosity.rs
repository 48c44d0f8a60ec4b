//! The ions' viscosity μ_v (Pa s) of the seed's stress `σ = −p I + 2 μ_v S` (spec §5,
//! seed (61)–(65)); the viscous step itself is [`crate::physics::viscosity`].
//!
//! **Braginskii across the field.** With the field azimuthal, the flow (u, 0, v) shears
//! in the plane across it, where the ions' viscosity is Braginskii's η1 (1965):
//!
//! ```text
//!   η1 = n_i k T_i τ_i (6/5 y² + 2.23)/(y⁴ + 4.03 y² + 2.33),   y = 2 x,  x = ω_ci τ_i = Z e B τ_i/m_i
//! ```
//!
//! with τ_i as the ions' conduction's ([`crate::conductivity::ion_collision_time`]):
//! `0.957 n_i k T_i τ_i` without a field (his η0 is 0.96), NRL's `3 n_i k T_i/(10 ω_ci² τ_i)`
//! in a strong one. His parallel η0 (which acts on the stretching along the field, the
//! `u/r` of the ring) and the gyroviscosity η3, η4 (which dissipates nothing) are left
//! out: the seed's isotropic form with the coefficient of the shear that the pinch has.

use crate::conductivity::ion_collision_time;
use crate::resistivity::{coulomb_log, Plasma, BOLTZMANN, ELEMENTARY_CHARGE, KELVIN_PER_EV};
use serde::{Deserialize, Serialize};

/// `ion_viscosity = {...}` in `[mhd]`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum IonViscosity {
    /// A fixed viscosity `value` (Pa s).
    Constant { value: f64 },
    /// Braginskii's η1, across the field (needs `[mhd]`'s `plasma`).
    Braginskii {},
}

/// Braginskii's η1 (Pa s) at ion density `ni` (m⁻³), temperature `ti` (K), charge `z`,
/// ion mass `mi` (kg) and field `b` (T).
pub fn braginskii_perpendicular(ni: f64, ti: f64, z: f64, mi: f64, b: f64) -> f64 {
    let ti_ev = ti / KELVIN_PER_EV;
    let tau = ion_collision_time(ni, ti_ev, z, mi, coulomb_log(z * ni, ti_ev, z));
    let y = 2.0 * z * ELEMENTARY_CHARGE * b.abs() * tau / mi;
    let y2 = y * y;
    ni * BOLTZMANN * ti * tau * (1.2 * y2 + 2.23) / (y2 * y2 + 4.03 * y2 + 2.33)
}

impl IonViscosity {
    /// μ_v (Pa s) at density `rho` (kg/m³), ion temperature `ti` (K) and field `b` (T)
    /// of a plasma of ions `plasma` (which a constant viscosity does not read).
    pub fn at(&self, rho: f64, ti: f64, b: f64, plasma: &Plasma) -> f64 {
        match *self {
            IonViscosity::Constant { value } => value,
            IonViscosity::Braginskii {} => {
                braginskii_perpendicular(rho / plasma.ion_mass, ti.max(1.0), plasma.ion_charge(), plasma.ion_mass, b)
            }
        }
    }

    pub fn needs_plasma(&self) -> bool {
        matches!(self, IonViscosity::Braginskii {})
    }

    pub fn validate(&self) -> Result<(), String> {
        match *self {
            IonViscosity::Constant { value } if !(value >= 0.0 && value.is_finite()) => {
                Err(format!("value must be a viscosity in Pa s >= 0, got {value}"))
            }
            _ => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Without a field, 0.957 n k T τ (Braginskii's η0 = 0.96); in a strong one, NRL's
    /// `3 n k T/(10 ω² τ)`; and the field always lowers it.
    #[test]
    fn the_ion_viscosity_has_its_two_limits() {
        let (ni, ti, z, mi) = (1e24, 100.0 * KELVIN_PER_EV, 2.0, 3.35e-26);
        let tau = ion_collision_time(ni, 100.0, z, mi, coulomb_log(z * ni, 100.0, z));
        let free = ni * BOLTZMANN * ti * tau;
        assert!((braginskii_perpendicular(ni, ti, z, mi, 0.0) / (0.96 * free) - 1.0).abs() < 0.005);
        let b = 1e5;
        let omega = z * ELEMENTARY_CHARGE * b / mi;
        assert!(omega * tau > 100.0);
        let strong = 0.3 * free / (omega * tau).powi(2);
        assert!((braginskii_perpendicular(ni, ti, z, mi, b) / strong - 1.0).abs() < 0.01);
        let mu: Vec<f64> =
            [0.0, 1.0, 10.0, 100.0, 1e3].iter().map(|&b| braginskii_perpendicular(ni, ti, z, mi, b)).collect();
        assert!(mu.windows(2).all(|w| w[1] < w[0]), "{mu:?}");
    }
}
