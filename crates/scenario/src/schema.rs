//! The scenario file as written: serde types that mirror its tables one to one.
//!
//! Nothing here is checked beyond the types and the names of the keys
//! (`deny_unknown_fields` everywhere); [`crate::validate`] turns these into a
//! [`crate::Scenario`]. Names and values that are checked by hand (materials, output
//! fields, colour maps) stay strings here, so that their errors can say more than serde
//! can. [`describe`] says in words what each key holds, for the messages.

use crate::{LatticeKind, Overlap};
use hefp_core::boundary::SideKind;
use hefp_core::eos::Eos;
use hefp_core::strength::{Strength, Viscosity};
use hefp_core::{Geometry, Numerics};
use serde::de::{self, Deserializer, SeqAccess, Visitor};
use serde::Deserialize;
use std::fmt;

/// `[x, y]`: exactly two numbers (serde's arrays would let a third one pass unseen).
#[derive(Clone, Copy)]
pub struct Pair(pub [f64; 2]);

impl<'de> Deserialize<'de> for Pair {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Two;
        impl<'de> Visitor<'de> for Two {
            type Value = Pair;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("2 elements in sequence")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Pair, A::Error> {
                let mut v = Vec::with_capacity(2);
                while let Some(x) = seq.next_element::<f64>()? {
                    v.push(x);
                }
                match v[..] {
                    [x, y] => Ok(Pair([x, y])),
                    _ => Err(de::Error::invalid_length(v.len(), &self)),
                }
            }
        }
        d.deserialize_seq(Two)
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct File {
    pub run: Run,
    pub domain: Option<Domain>,
    #[serde(default)]
    pub numerics: Numerics,
    #[serde(default)]
    pub material: Vec<Material>,
    #[serde(default)]
    pub body: Vec<Body>,
    #[serde(default)]
    pub deposit: Vec<Deposit>,
    #[serde(default)]
    pub detonator: Vec<Detonator>,
    #[serde(default)]
    pub output: Output,
    pub gravity: Option<hefp_core::gravity::Gravity>,
    pub mhd: Option<hefp_core::mhd::Mhd>,
    pub resolution: Option<Resolution>,
}

/// `[resolution]`: the whole scenario on a finer lattice.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Resolution {
    pub refine: i64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Run {
    pub name: Option<String>,
    pub geometry: Geometry,
    pub end_time: f64,
}

fn free() -> SideKind {
    SideKind::Free
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Domain {
    pub min: Pair,
    pub max: Pair,
    #[serde(default = "free")]
    pub xmin: SideKind,
    #[serde(default = "free")]
    pub xmax: SideKind,
    #[serde(default = "free")]
    pub ymin: SideKind,
    #[serde(default = "free")]
    pub ymax: SideKind,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Material {
    /// Required unless `preset` names the material.
    pub name: Option<String>,
    /// Exactly one of `eos` and `preset` (checked by hand).
    pub eos: Option<Eos>,
    /// The name of a material of the library ([`hefp_core::material::presets`]).
    pub preset: Option<String>,
    /// Strength model of a solid (none: a fluid).
    pub strength: Option<Strength>,
    /// Viscosity of the plastic flow, η = eta0 exp(t0/T).
    pub viscosity: Option<Viscosity>,
    /// Specific heat at constant volume, J/(kg K).
    pub specific_heat: Option<f64>,
    /// Void growth (spec §3 (21)–(27)).
    pub cracks: Option<hefp_core::damage::Cracks>,
    /// An explosive's detonation (programmed burn, spec §2).
    pub detonation: Option<hefp_core::burn::Detonation>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Body {
    pub name: Option<String>,
    pub material: String,
    pub shape: Shape,
    pub lattice: Lattice,
    pub state: State,
    #[serde(default)]
    pub overlap: Overlap,
    /// The earlier body this one is bonded to (one piece), by name.
    pub part_of: Option<String>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ShapeKind {
    Rectangle,
    Disk,
    Polygon,
    Union,
}

impl ShapeKind {
    pub fn name(self) -> &'static str {
        match self {
            ShapeKind::Rectangle => "rectangle",
            ShapeKind::Disk => "disk",
            ShapeKind::Polygon => "polygon",
            ShapeKind::Union => "union",
        }
    }

    /// The keys each kind takes besides `type`, required first.
    pub fn keys(self) -> (&'static [&'static str], &'static [&'static str]) {
        match self {
            ShapeKind::Rectangle => (&["min", "max"], &[]),
            ShapeKind::Disk => (&["center", "radius"], &["inner_radius"]),
            ShapeKind::Polygon => (&["points"], &[]),
            ShapeKind::Union => (&["shapes"], &[]),
        }
    }
}

/// Every key of every kind of shape; which belong to which kind is checked by hand, so
/// that the message can say "a disk needs `radius`" (serde's tagged enums lose the spans
/// of the values inside them).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Shape {
    #[serde(rename = "type")]
    pub kind: ShapeKind,
    pub min: Option<Pair>,
    pub max: Option<Pair>,
    pub center: Option<Pair>,
    pub radius: Option<f64>,
    pub inner_radius: Option<f64>,
    pub points: Option<Vec<Pair>>,
    pub shapes: Option<Vec<Shape>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Lattice {
    #[serde(rename = "type")]
    pub kind: LatticeKind,
    pub spacing: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct State {
    pub density: Option<f64>,
    pub pressure: Option<f64>,
    pub energy: Option<f64>,
    pub velocity: Option<Velocity>,
    pub hydrostatic: Option<bool>,
    pub planet: Option<crate::Planet>,
    pub field: Option<f64>,
    pub pinch: Option<hefp_core::mhd::Pinch>,
}

#[derive(Deserialize)]
#[serde(
    untagged,
    expecting = "expected a velocity in m/s: [vx, vy], { radial = speed, center = [x, y] }, or { gradient = [[dvx/dx, dvx/dy], [dvy/dx, dvy/dy]], center = [x, y] }"
)]
pub enum Velocity {
    Uniform(Pair),
    Radial(Radial),
    Linear(Linear),
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Linear {
    pub gradient: [Pair; 2],
    pub center: Pair,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Radial {
    pub radial: f64,
    pub center: Pair,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Deposit {
    pub center: Pair,
    pub radius: f64,
    pub energy: f64,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum DetonatorKind {
    Point,
    Line,
    Plane,
}

impl DetonatorKind {
    pub fn name(self) -> &'static str {
        match self {
            DetonatorKind::Point => "point",
            DetonatorKind::Line => "line",
            DetonatorKind::Plane => "plane",
        }
    }

    /// The keys each kind needs besides `type` and `time`.
    pub fn keys(self) -> &'static [&'static str] {
        match self {
            DetonatorKind::Point => &["at"],
            DetonatorKind::Line => &["from", "to"],
            DetonatorKind::Plane => &["at", "normal"],
        }
    }
}

/// Every key of every kind of detonator; which belong to which is checked by hand.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Detonator {
    #[serde(rename = "type")]
    pub kind: DetonatorKind,
    pub at: Option<Pair>,
    pub from: Option<Pair>,
    pub to: Option<Pair>,
    pub normal: Option<Pair>,
    #[serde(default)]
    pub time: f64,
}

#[derive(Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Output {
    pub times: Option<Vec<f64>>,
    pub every: Option<f64>,
    pub fields: Option<Vec<String>>,
    #[serde(default)]
    pub pictures: Vec<Picture>,
    pub checkpoint_every: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Picture {
    pub field: String,
    #[serde(default)]
    pub log: bool,
    pub colormap: Option<String>,
    pub range: Option<Pair>,
    pub arrows: Option<Arrows>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Arrows {
    pub scale: f64,
    pub spacing: Option<f64>,
}

/// What the key at the end of `keys` (a path without its indices) holds, in words and
/// with its unit, for messages about wrong types and missing keys.
pub fn describe(keys: &[&str]) -> Option<&'static str> {
    let (&last, above) = keys.split_last()?;
    let parent = above.last().copied();
    let shape = matches!(parent, Some("shape" | "shapes"));
    Some(match (parent, last) {
        (None, "run") => "a [run] table with geometry and end_time",
        (None, "domain") => "a [domain] table with min, max and the sides",
        (None, "numerics") => "a [numerics] table",
        (None, "material") => "[[material]] tables (an array of tables)",
        (None, "body") => "[[body]] tables (an array of tables)",
        (None, "deposit") => "[[deposit]] tables (an array of tables)",
        (None, "output") => "an [output] table",
        (None, "resolution") => "a [resolution] table with refine, a whole number from 1 to 64",
        (Some("resolution"), "refine") => {
            "a whole number from 1 to 64: every body's lattice spacing is divided by it"
        }
        (None, "gravity") => {
            "a [gravity] table: type = \"uniform\" with g (m/s^2), or type = \"self\" with centre (m) and order"
        }
        (Some("gravity"), "type") => "\"uniform\" or \"self\"",
        (None, "mhd") => {
            "an [mhd] table: magnetohydrodynamics, driven by current = a waveform (A, axisymmetric) or field = a waveform (T)"
        }
        (Some("mhd"), "current") => {
            "the current through the pinch in A: { type = \"pulse\", peak, rise, fall }, { type = \"constant\", value } or { type = \"table\", points = [[t, I], ...] }"
        }
        (Some("mhd"), "field") => {
            "the magnetic field on the free surfaces in T: { type = \"constant\", value }, { type = \"pulse\", peak, rise, fall } or { type = \"table\", points = [[t, B], ...] }"
        }
        (Some("mhd"), "ambient_pressure") => {
            "a pressure in Pa on every free surface besides the drive's field (a tenuous halo), a number >= 0"
        }
        (Some("mhd"), "resistivity") => {
            "the plasma's resistivity (resistive MHD): { type = \"constant\", value (Ohm m) } or { type = \"spitzer\", coulomb_log, neutral_cross_section (m^2) }"
        }
        (Some("mhd"), "plasma") => "the plasma's ions: { ion_mass (kg), charge (the mean ion charge) }",
        (Some("mhd"), "conduction") => {
            "heat conduction: { type = \"constant\", value (W/(m K)) } or { type = \"braginskii\" } (the electrons', across the field)"
        }
        (Some("conduction"), "type") => "\"constant\" or \"braginskii\"",
        (Some("conduction"), "value") => "the conductivity in W/(m K), a number >= 0",
        (Some("mhd"), "two_temperature") => "whether electrons and ions each have their temperature, true or false",
        (Some("mhd"), "ionisation") => {
            "collisional-radiative ionisation: { element = \"neon\" } or { potentials = [eV, ...] } (needs two_temperature = true)"
        }
        (Some("mhd"), "ion_conduction") => {
            "the ions' heat conduction: { type = \"constant\", value (W/(m K)) } or { type = \"braginskii\" } (needs two_temperature = true)"
        }
        (Some("mhd"), "battery") => "whether the Biermann battery makes field, true or false (needs two_temperature = true)",
        (Some("mhd"), "thermoelectric") => {
            "whether the thermoelectric force and heat flux act, true or false (needs two_temperature = true)"
        }
        (Some("mhd"), "wall_temperature") => {
            "the walls' temperature in K for heat conduction (the electrodes at T0), a number > 0"
        }
        (Some("mhd"), "ion_viscosity") => {
            "the ions' viscosity: { type = \"constant\", value (Pa s) } or { type = \"braginskii\" } (needs plasma)"
        }
        (Some("ion_viscosity"), "type") => "\"constant\" or \"braginskii\"",
        (Some("ion_viscosity"), "value") => "the viscosity in Pa s, a number >= 0",
        (Some("mhd"), "hall") => "whether the Hall term j×B/(e n_e) moves the field, true or false (needs plasma)",
        (Some("mhd"), "radiation") => {
            "radiation transport: { type = \"free_free\" } (needs plasma) or { type = \"constant\", rosseland_length (m), planck_length (m) }"
        }
        (Some("radiation"), "type") => "\"free_free\" or \"constant\"",
        (Some("radiation"), "rosseland_length") => "the Rosseland mean free path in m, a number > 0",
        (Some("radiation"), "planck_length") => "the Planck mean free path in m, a number > 0",
        (Some("ionisation"), "element") => "a built-in element: \"neon\"",
        (Some("ionisation"), "potentials") => "the ionisation potentials in eV, neutral atom first, each > 0",
        (Some("resistivity"), "type") => "\"constant\" or \"spitzer\"",
        (Some("resistivity"), "value") => "the resistivity in Ohm m, a number >= 0",
        (Some("plasma"), "ion_mass") => "the ion mass in kg, a number > 0 (neon 3.35e-26)",
        (Some("plasma"), "charge") => "the mean ion charge Z, a number > 0",
        (Some("resistivity"), "coulomb_log") => "a fixed Coulomb logarithm, a number > 0 (computed from n_e and T_e when absent)",
        (Some("resistivity"), "neutral_cross_section") => {
            "the electron-neutral momentum-transfer cross-section in m^2, a number >= 0 (default 0: no neutrals)"
        }
        (Some("current" | "field"), "type") => "\"pulse\", \"constant\" or \"table\"",
        (Some("current" | "field"), "peak") => "the peak value (A or T), a number",
        (Some("current" | "field"), "rise") => "the rise time to the peak in s, a number > 0",
        (Some("current" | "field"), "fall") => "the fall time from the peak to zero in s, a number > 0",
        (Some("current" | "field"), "value") => "the constant value (A or T), a number",
        (Some("current" | "field"), "points") => "the [t (s), value] pairs, times ascending",
        (Some("state"), "field") => "the magnetic field B_phi (B_z in planar runs) in T, a number",
        (Some("state"), "pinch") => {
            "a Z-pinch equilibrium: { type = \"bennett\" or \"uniform_current\", current = I (A), radius = a (m) }"
        }
        (Some("pinch"), "type") => "\"bennett\" or \"uniform_current\"",
        (Some("pinch"), "current") => "the pinch's current in A, a number other than 0",
        (Some("pinch"), "radius") => "the profile's radius a in m, a number > 0",
        (Some("gravity"), "g") => "the acceleration of gravity in m/s^2 (along -y), a number >= 0",
        (Some("gravity"), "centre") => "the z of the expansion's centre on the axis in m",
        (Some("gravity"), "order") => "the highest Legendre order, an integer from 0 (monopole) to 32",
        (Some("run"), "name") => "the run's name, a string",
        (Some("run"), "geometry") => "the geometry, \"planar\" or \"axisymmetric\"",
        (Some("run"), "end_time") => "the end time in s, a number > 0",
        (Some("domain"), "min") => "the domain's lower corner [x, y] in m",
        (Some("domain"), "max") => "the domain's upper corner [x, y] in m",
        (Some("domain"), "xmin" | "xmax" | "ymin" | "ymax") => "a side: \"free\", \"wall\", \"axis\" or \"periodic\"",
        (Some("material"), "name") => "the material's name, a string",
        (Some("material"), "eos") => "an equation of state such as { type = \"ideal_gas\", gamma = 1.4 }",
        (Some("material"), "preset") => {
            "the name of a material of the library such as \"air\" (`hefp materials` lists them)"
        }
        (Some("body"), "name") => "the body's name, a string",
        (Some("body"), "material") => "the name of a [[material]]",
        (Some("body"), "shape") => "a shape: { type = \"rectangle\", \"disk\", \"polygon\" or \"union\", ... }",
        (_, "type") if shape => "\"rectangle\", \"disk\", \"polygon\" or \"union\"",
        (_, "min") if shape => "the lower corner [x, y] in m",
        (_, "max") if shape => "the upper corner [x, y] in m",
        (_, "center") if shape => "the centre [x, y] in m",
        (_, "radius") if shape => "the radius in m, a number > 0",
        (_, "inner_radius") if shape => "the inner radius in m, a number >= 0",
        (_, "points") if shape => "the corners [[x, y], ...] in m",
        (_, "shapes") if shape => "an array of shapes",
        (Some("body"), "lattice") => "a lattice: { type = \"square\", \"hexagonal\" or \"rings\", spacing = ... }",
        (Some("lattice"), "type") => "\"square\", \"hexagonal\" or \"rings\" (about a disk's centre)",
        (Some("lattice"), "spacing") => "the lattice spacing in m, a number > 0",
        (Some("body"), "state") => {
            "the initial state: { density = ..., pressure = ... or energy = ..., velocity = [vx, vy] }"
        }
        (Some("state"), "hydrostatic") => {
            "true for a state in hydrostatic equilibrium under the uniform gravity (density and pressure are those at the body's top)"
        }
        (Some("state"), "planet") => {
            "\"prem\": the undisturbed Earth of PREM about the self-gravity's centre (density, hydrostatic pressure and Grüneisen parameter by radius; a Murnaghan material)"
        }
        (Some("state"), "density") => "the density in kg/m^3, a number > 0",
        (Some("state"), "pressure") => "the pressure in Pa, a number >= 0",
        (Some("state"), "energy") => "the specific internal energy in J/kg, a number >= 0",
        (Some("body"), "overlap") => "\"error\" or \"replace\"",
        (Some("deposit"), "center") => "the deposit's centre [x, y] in m",
        (Some("deposit"), "radius") => "the deposit's radius in m, a number > 0",
        (Some("deposit"), "energy") => "the deposited energy, a number > 0 in J (axisymmetric) or J/m (planar)",
        (Some("output"), "times") => "output times in s, an array of numbers",
        (Some("output"), "every") => "the output interval in s, a number > 0",
        (Some("output"), "fields") => "an array of field names",
        (Some("output"), "pictures") => "an array of pictures such as { field = \"rho\" }",
        (Some("output"), "checkpoint_every") => "the checkpoint interval in s, a number > 0",
        (Some("pictures"), "field") => "the name of the field to show",
        (Some("pictures"), "log") => "true or false",
        (Some("pictures"), "colormap") => "the name of a colour map",
        (Some("pictures"), "range") => "the colour range [lo, hi]",
        (Some("pictures"), "arrows") => "a table { scale = s, spacing = m } of velocity arrows",
        (Some("arrows"), "scale") => "the arrows' length per unit of velocity in s (m per m/s)",
        (Some("arrows"), "spacing") => "the distance between arrows in m",
        _ => return None,
    })
}
