//! Magnetohydrodynamics of an azimuthal field (spec §5, seed (56)–(57) and (60), ideal
//! and resistive): `B = (0, B_φ, 0)` in RZ, the out-of-plane `B_z` in planar runs, SI units.
//!
//! **Frozen flux.** Each particle carries the magnetic flux through its cell's
//! meridional (in-plane) area, `Φ = B a` (T m²), which ideal induction keeps constant
//! along the particle's path (Faraday's law on a material surface); the field is
//! `B = Φ/a`. In RZ this is the seed's `B_φ/(ρ r) = const` with the cell's own
//! `V/(2π a)` in place of `r` (they differ by the offset of the particle from its
//! cell's centroid), and it holds to round-off, whatever the cells do.
//!
//! **Force.** The Maxwell stress `T = −p_B I + (B²/μ0) φ̂φ̂`, `p_B = B²/(2μ0)`, so that
//! `j×B = ∇·T` (57). On a particle's cell: the faces carry the total pressure `p + p_B`
//! through the same interface states as the gas (with the fast magnetosonic speed
//! `c_f = √(c² + B²/(μ0 ρ))` in the impedances), and in RZ the hoop term of the ring is
//! `2π a (p − S_θθ − 2 p_B)` instead of `2π a (p − S_θθ)`: the field's hoop tension
//! pinches, `f_r = −∂p_B/∂r − B²/(μ0 r)`.
//!
//! **Energy.** The specific magnetic energy `e_B = p_B/ρ = Φ² V/(2 μ0 a² m)` (J/kg) is
//! a function of the cell, set with it. A magnetised particle's internal energy follows
//! its own equation, worked by the faces' pressure less its field's (`p* − p_B`) and by
//! the gas's hoop term: at low β the total energy less the cell's magnetic energy is a
//! difference of large numbers (a uniform-current pinch's edge, β → 0, went to zero
//! energy in 220 steps that way). The sum with the magnetic energy is then conserved to
//! the truncation error, and measured (`Totals::balance`).
//!
//! **Sliding rows.** Neighbouring magnetised gas particles carry a shear impedance
//! `ρ SLIDING v_A` on their faces: a row displaced along a field's gradient keeps its
//! cell's area and so its field, and the hoop force drove rows to slide past each other
//! at the particles' scale.
//!
//! **Drive.** The pinch's free surface sees the field of the current `I(t)` it carries,
//! `B = μ0 I/(2π r)` (spec §5, the SI form of the seed's `2I/(cR)`), as a pressure
//! `μ0 I²/(8π² r²)` on its vacuum faces, as a force on the particle; or, in any
//! geometry, a given surface field `B(t)`, and an ambient pressure. Only the vacuum
//! outside the bodies sees it: a hole inside (a bubble opening in a neck) is not
//! threaded by the current, and its faces hold their particle's own field's pressure
//! ([`crate::physics::exterior`]). The energy it delivers, `Σ ∫ p_B A u_n dt` over the
//! vacuum faces, is the Poynting flux into the plasma and is counted beside the totals
//! (`driven`).
//!
//! **Resistive MHD** (`Mhd::resistivity`): the flux also diffuses, implicitly, after
//! each step ([`crate::physics::induction`], with η from [`crate::resistivity`]); the
//! surface then holds the drive's `ψ = r B = μ0 I/(2π)` (the field itself planar).

use crate::conductivity::Conductivity;
use crate::ion_viscosity::IonViscosity;
use crate::ionisation::Ionisation;
use crate::opacity::Opacity;
use crate::resistivity::{Plasma, Resistivity};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The shear impedance `ρ α v_A` between neighbouring magnetised gas particles, as a
/// fraction α of the Alfvén speed ([`crate::physics::continuum`]): it damps rows
/// sliding past each other at the particles' scale, which a field's hoop force drives.
pub const SLIDING: f64 = 0.5;

/// Vacuum permeability (N/A², CODATA 2018).
pub const MU0: f64 = 1.256_637_062_12e-6;

/// Magnetic pressure `B²/(2μ0)` (Pa) of a field `b` (T).
pub fn pressure(b: f64) -> f64 {
    b * b / (2.0 * MU0)
}

/// Alfvén speed squared `B²/(μ0 ρ)` (m²/s²).
pub fn alfven_speed_squared(b: f64, rho: f64) -> f64 {
    b * b / (MU0 * rho)
}

/// The field `μ0 I/(2π r)` (T) at radius `r` (m) outside a current `i` (A) on the axis.
pub fn line_current_field(i: f64, r: f64) -> f64 {
    MU0 * i / (2.0 * PI * r)
}

/// A function of time: a current (A) or a field (T).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum Waveform {
    Constant {
        value: f64,
    },
    /// `peak/2 (1 − cos(π t/rise))` up to `rise` (s), then a linear fall to zero over
    /// `fall` (s), zero after: the seed's current with peak 1.5 MA, rise 100 ns,
    /// fall 900 ns (spec §5).
    Pulse {
        peak: f64,
        rise: f64,
        fall: f64,
    },
    /// `[[t, value], ...]` with ascending times, linear between them, held at the ends.
    Table {
        points: Vec<[f64; 2]>,
    },
}

impl Waveform {
    pub fn at(&self, t: f64) -> f64 {
        match self {
            Waveform::Constant { value } => *value,
            Waveform::Pulse { peak, rise, fall } => {
                if t < 0.0 {
                    0.0
                } else if t < *rise {
                    0.5 * peak * (1.0 - (PI * t / rise).cos())
                } else if t < rise + fall {
                    peak * (1.0 - (t - rise) / fall)
                } else {
                    0.0
                }
            }
            Waveform::Table { points } => {
                let k = points.partition_point(|p| p[0] <= t);
                match (k, points.len()) {
                    (_, 0) => 0.0,
                    (0, _) => points[0][1],
                    (k, n) if k == n => points[n - 1][1],
                    (k, _) => {
                        let ([t0, v0], [t1, v1]) = (points[k - 1], points[k]);
                        v0 + (v1 - v0) * (t - t0) / (t1 - t0)
                    }
                }
            }
        }
    }

    pub fn validate(&self) -> Result<(), String> {
        let finite = |name: &str, v: f64| {
            if v.is_finite() {
                Ok(())
            } else {
                Err(format!("{name} must be a finite number, got {v}"))
            }
        };
        match self {
            Waveform::Constant { value } => finite("value", *value),
            Waveform::Pulse { peak, rise, fall } => {
                finite("peak", *peak)?;
                for (name, v) in [("rise", *rise), ("fall", *fall)] {
                    if !(v > 0.0 && v.is_finite()) {
                        return Err(format!("{name} must be a positive time in s, got {v}"));
                    }
                }
                Ok(())
            }
            Waveform::Table { points } => {
                if points.is_empty() {
                    return Err("points must hold at least one [t, value] pair".into());
                }
                for p in points {
                    finite("a time", p[0])?;
                    finite("a value", p[1])?;
                }
                if let Some(w) = points.windows(2).find(|w| w[1][0] <= w[0][0]) {
                    return Err(format!("the times must ascend, but {} follows {}", w[1][0], w[0][0]));
                }
                Ok(())
            }
        }
    }
}

/// `[mhd]`: magnetohydrodynamics on, with the drive of the free surface, if any.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Mhd {
    /// The current `I(t)` (A) through the pinch (RZ): surface field `μ0 I/(2π r)`.
    pub current: Option<Waveform>,
    /// The field (T) on every free surface, in any geometry.
    pub field: Option<Waveform>,
    /// A pressure (Pa) on every free surface besides the field's: the tenuous halo
    /// around a pinch whose profile does not end at zero pressure (a truncated Bennett
    /// pinch).
    #[serde(default)]
    pub ambient_pressure: f64,
    /// Resistive MHD: the plasma's resistivity, diffusing the field
    /// ([`crate::physics::induction`]) and heating it; ideal MHD without.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub resistivity: Option<Resistivity>,
    /// The plasma's ions, for the Spitzer resistivity and two temperatures.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub plasma: Option<Plasma>,
    /// Electrons and ions each with their temperature ([`crate::two_temperature`]).
    #[serde(default)]
    pub two_temperature: bool,
    /// Heat conduction ([`crate::physics::conduction`]) with this conductivity: the
    /// electrons' with two temperatures, the whole gas's otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub conduction: Option<Conductivity>,
    /// Collisional–radiative ionisation ([`crate::ionisation`]): each particle's
    /// charge follows its electrons, from the plasma's charge at the start.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ionisation: Option<Ionisation>,
    /// The walls' temperature (K) for heat conduction: the pinch's electrodes at T0
    /// (spec §5 (84)–(91)). Without it, walls pass no heat.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wall_temperature: Option<f64>,
    /// The Biermann battery, `∂B/∂t = −(k/(e n_e)) ∇n_e × ∇T_e` (needs two temperatures).
    #[serde(default)]
    pub battery: bool,
    /// The thermoelectric force in Ohm's law and the thermoelectric heat flux, with
    /// Braginskii's coefficients ([`crate::physics::thermoelectric`]; needs two
    /// temperatures).
    #[serde(default)]
    pub thermoelectric: bool,
    /// The Hall term `j×B/(e n_e)` in Ohm's law ([`crate::physics::hall`]; needs the
    /// plasma's ions).
    #[serde(default)]
    pub hall: bool,
    /// The ions' heat conduction with this conductivity (needs two temperatures).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ion_conduction: Option<Conductivity>,
    /// Radiation transport with this opacity ([`crate::physics::radiation`]): the
    /// electrons radiate with two temperatures, the gas otherwise, and the radiation
    /// leaves through the free surface.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radiation: Option<Opacity>,
    /// The ions' viscosity ([`crate::physics::viscosity`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ion_viscosity: Option<IonViscosity>,
}

impl Mhd {
    pub fn validate(&self, axisymmetric: bool) -> Result<(), String> {
        if !(self.ambient_pressure >= 0.0 && self.ambient_pressure.is_finite()) {
            return Err(format!("ambient_pressure must be a pressure in Pa >= 0, got {}", self.ambient_pressure));
        }
        if self.current.is_some() && self.field.is_some() {
            return Err("give the drive as current (A) or as field (T), not both".into());
        }
        if self.current.is_some() && !axisymmetric {
            return Err("a current drive needs the axisymmetric geometry (its field is μ0 I/(2π r)); a planar run takes field (T)".into());
        }
        self.current.iter().chain(&self.field).try_for_each(Waveform::validate)?;
        self.resistivity.as_ref().map_or(Ok(()), Resistivity::validate)?;
        self.plasma.as_ref().map_or(Ok(()), Plasma::validate)?;
        self.conduction.as_ref().map_or(Ok(()), Conductivity::validate)?;
        if let Some(t) = self.wall_temperature {
            if !(t > 0.0 && t.is_finite()) {
                return Err(format!("wall_temperature must be a temperature in K > 0, got {t}"));
            }
            if self.conduction.is_none() && self.ion_conduction.is_none() {
                return Err("wall_temperature needs heat conduction: add conduction = { ... }".into());
            }
        }
        self.ion_conduction.as_ref().map_or(Ok(()), Conductivity::validate)?;
        self.radiation.as_ref().map_or(Ok(()), Opacity::validate)?;
        self.ion_viscosity.as_ref().map_or(Ok(()), IonViscosity::validate)?;
        if self.ion_conduction.is_some() && !self.two_temperature {
            return Err("ion_conduction needs the ions' own temperature: set two_temperature = true".into());
        }
        if self.battery && !self.two_temperature {
            return Err("the battery needs the electrons' own temperature: set two_temperature = true".into());
        }
        if self.thermoelectric && !self.two_temperature {
            return Err("thermoelectric needs the electrons' own temperature: set two_temperature = true".into());
        }
        if let Some(ionisation) = &self.ionisation {
            ionisation.validate()?;
            if !self.two_temperature {
                return Err("ionisation needs the electrons' own temperature: set two_temperature = true".into());
            }
            if let Some(plasma) = &self.plasma {
                let nucleus = ionisation.nuclear_charge();
                if plasma.charge > nucleus {
                    return Err(format!(
                        "plasma.charge {} is more than the element's nuclear charge {nucleus}",
                        plasma.charge
                    ));
                }
            }
        }
        if self.plasma.is_none() {
            if self.two_temperature {
                return Err("two_temperature needs the plasma's ions: add plasma = { ion_mass (kg), charge }".into());
            }
            if self.conduction.as_ref().is_some_and(Conductivity::needs_plasma) {
                return Err(
                    "a Braginskii conduction needs the plasma's ions: add plasma = { ion_mass (kg), charge }".into()
                );
            }
            if self.hall {
                return Err(
                    "the Hall term needs the plasma's ions for n_e: add plasma = { ion_mass (kg), charge }".into()
                );
            }
            if self.ion_viscosity.as_ref().is_some_and(IonViscosity::needs_plasma) {
                return Err(
                    "a Braginskii ion viscosity needs the plasma's ions: add plasma = { ion_mass (kg), charge }".into(),
                );
            }
            if self.radiation.as_ref().is_some_and(Opacity::needs_plasma) {
                return Err(
                    "a free-free opacity needs the plasma's ions: add plasma = { ion_mass (kg), charge }".into()
                );
            }
            if self.resistivity.as_ref().is_some_and(Resistivity::needs_plasma) {
                return Err(
                    "a Spitzer resistivity needs the plasma's ions: add plasma = { ion_mass (kg), charge }".into()
                );
            }
        }
        Ok(())
    }

    /// The plasma's ions for the models that read them. `validate` lets only a
    /// constant resistivity or conductivity run without them, and those do not read
    /// them: a stand-in (singly charged ions of 1 kg) then.
    pub fn ions(&self) -> Plasma {
        self.plasma.unwrap_or(Plasma { ion_mass: 1.0, charge: 1.0 })
    }

    /// The electron–neutral momentum-transfer cross-section (m²) the Spitzer
    /// resistivity names, 0 otherwise: it shortens the electrons' collision time for
    /// the conduction and the thermoelectric coefficients too.
    pub fn neutral_cross_section(&self) -> f64 {
        match self.resistivity {
            Some(Resistivity::Spitzer { neutral_cross_section, .. }) => neutral_cross_section,
            _ => 0.0,
        }
    }

    /// Whether the models need each gas's temperature (and so its specific heat).
    pub fn needs_temperature(&self) -> bool {
        self.two_temperature
            || self.ionisation.is_some()
            || self.conduction.is_some()
            || self.ion_conduction.is_some()
            || self.radiation.is_some()
            || self.ion_viscosity.as_ref().is_some_and(IonViscosity::needs_plasma)
            || self.resistivity.as_ref().is_some_and(Resistivity::needs_plasma)
    }

    /// `ψ` on the free surface at time `t` for the field's diffusion
    /// ([`crate::physics::induction`]): `μ0 I/(2π)` (T m) for a current, the field (T)
    /// for a field drive, zero without a drive.
    pub fn surface_psi(&self, t: f64) -> f64 {
        match (&self.current, &self.field) {
            (Some(i), _) => MU0 * i.at(t) / (2.0 * PI),
            (None, Some(b)) => b.at(t),
            (None, None) => 0.0,
        }
    }

    /// The pressure on the free surface at time `t` (s).
    pub fn surface(&self, t: f64) -> SurfacePressure {
        let ambient = self.ambient_pressure;
        match (&self.current, &self.field) {
            (Some(i), _) => {
                let i = i.at(t);
                SurfacePressure { uniform: ambient, per_r2: MU0 * i * i / (8.0 * PI * PI) }
            }
            (None, Some(b)) => SurfacePressure { uniform: ambient + pressure(b.at(t)), per_r2: 0.0 },
            (None, None) => SurfacePressure { uniform: ambient, per_r2: 0.0 },
        }
    }
}

/// The drive's magnetic pressure on a free surface, `uniform + per_r2/r²` (Pa).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SurfacePressure {
    pub uniform: f64,
    pub per_r2: f64,
}

impl SurfacePressure {
    /// At radius `r` (m); the `1/r²` part only where `r > 0`.
    pub fn at(&self, r: f64) -> f64 {
        if self.per_r2 > 0.0 && r > 0.0 {
            self.uniform + self.per_r2 / (r * r)
        } else {
            self.uniform
        }
    }
}

/// A Z-pinch equilibrium (`dp/dr = −j_z B_φ`) laid as a body's initial state (RZ).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum Pinch {
    /// Bennett's isothermal pinch: `ρ = ρ0/(1 + r²/a²)²`,
    /// `B = (μ0 I/(2π r)) (r²/a²)/(1 + r²/a²)`, `p = p0 ρ/ρ0` with
    /// `p0 = μ0 I²/(8π² a²)` (so that `μ0 I² = 8π N k T`, `N` the line density).
    Bennett { current: f64, radius: f64 },
    /// A uniform current density inside `radius` `a`: uniform `ρ = ρ0`,
    /// `B = μ0 I r/(2π a²)`, `p = (μ0 I²/(4π² a²)) (1 − r²/a²)` (zero at the edge).
    UniformCurrent { current: f64, radius: f64 },
}

impl Pinch {
    /// `(ρ/ρ0, p (Pa), B (T))` at radius `r` (m).
    pub fn state(&self, r: f64) -> (f64, f64, f64) {
        match *self {
            Pinch::Bennett { current, radius } => {
                let x = (r / radius).powi(2);
                let f = 1.0 / ((1.0 + x) * (1.0 + x));
                let p0 = MU0 * current * current / (8.0 * PI * PI * radius * radius);
                let b = if r > 0.0 { line_current_field(current, r) * x / (1.0 + x) } else { 0.0 };
                (f, p0 * f, b)
            }
            Pinch::UniformCurrent { current, radius } => {
                let x = (r / radius).powi(2);
                let p = MU0 * current * current / (4.0 * PI * PI * radius * radius) * (1.0 - x).max(0.0);
                (1.0, p, MU0 * current * r.min(radius) / (2.0 * PI * radius * radius))
            }
        }
    }

    /// The current (A) and radius (m) of the profile.
    pub fn current_and_radius(&self) -> (f64, f64) {
        match *self {
            Pinch::Bennett { current, radius } | Pinch::UniformCurrent { current, radius } => (current, radius),
        }
    }

    pub fn validate(&self) -> Result<(), String> {
        let (i, a) = self.current_and_radius();
        if !(i.is_finite() && i != 0.0) {
            return Err(format!("current must be a finite, non-zero current in A, got {i}"));
        }
        if !(a > 0.0 && a.is_finite()) {
            return Err(format!("radius must be a positive radius in m, got {a}"));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_seed_pulse_peaks_at_1_5_ma_at_100_ns_and_ends_at_1_us() {
        let w = Waveform::Pulse { peak: 1.5e6, rise: 100e-9, fall: 900e-9 };
        assert_eq!(w.at(0.0), 0.0);
        assert!((w.at(100e-9) - 1.5e6).abs() < 1e-6);
        assert!((w.at(50e-9) - 0.75e6).abs() < 1e-6);
        assert!((w.at(550e-9) - 0.75e6).abs() < 1e-3);
        assert_eq!(w.at(1.2e-6), 0.0);
        // The seed's surface field at peak, 12 T on R0 = 2.5 cm (spec §5).
        assert!((line_current_field(1.5e6, 0.025) - 12.0).abs() < 1e-6);
    }

    #[test]
    fn a_table_interpolates_and_holds_its_ends() {
        let w = Waveform::Table { points: vec![[0.0, 0.0], [1.0, 10.0], [3.0, 30.0]] };
        assert_eq!(w.at(-1.0), 0.0);
        assert_eq!(w.at(0.5), 5.0);
        assert_eq!(w.at(2.0), 20.0);
        assert_eq!(w.at(5.0), 30.0);
        assert!(Waveform::Table { points: vec![[1.0, 0.0], [1.0, 1.0]] }.validate().is_err());
    }

    /// Both equilibria satisfy `dp/dr + B/(μ0 r) d(rB)/dr = 0` (numerically, by central
    /// differences) and carry the current `I` inside: `B(a_out) = μ0 I/(2π a_out)`.
    #[test]
    fn the_pinch_profiles_balance_pressure_against_the_pinch_force() {
        let (i, a) = (1.0e6, 5.0e-3);
        for pinch in [Pinch::Bennett { current: i, radius: a }, Pinch::UniformCurrent { current: i, radius: a }] {
            for r in [0.3 * a, 0.7 * a, 0.95 * a, 2.0 * a] {
                if matches!(pinch, Pinch::UniformCurrent { .. }) && r > a {
                    continue;
                }
                let d = 1e-6 * a;
                let (_, p1, _) = pinch.state(r + d);
                let (_, p0, _) = pinch.state(r - d);
                let (_, _, b) = pinch.state(r);
                let rb = |r: f64| r * pinch.state(r).2;
                let dp = (p1 - p0) / (2.0 * d);
                let force = b / (MU0 * r) * (rb(r + d) - rb(r - d)) / (2.0 * d);
                assert!((dp + force).abs() < 1e-6 * force.abs(), "{pinch:?} at r = {r}: {dp} vs {force}");
            }
        }
        let (_, _, b) = Pinch::Bennett { current: i, radius: a }.state(1e3 * a);
        assert!((b / line_current_field(i, 1e3 * a) - 1.0).abs() < 1e-5);
        let (_, _, b) = Pinch::UniformCurrent { current: i, radius: a }.state(a);
        assert!((b / line_current_field(i, a) - 1.0).abs() < 1e-12);
    }
}
