//! From text to a checked [`Scenario`]: serde reads the [`schema`] types, then every value
//! is checked here, each error pointing at its value through [`SourceMap::error`].
//!
//! What needs the particles (empty bodies, overlaps, deposits that catch nothing) is
//! checked by [`crate::build`]; everything else is checked here, so that a file that
//! parses builds unless its bodies or deposits miss the lattice.

use crate::build::{self, Window};
use crate::error::{self, listed, suggestion};
use crate::schema;
use crate::shapes::{self, Shape};
use crate::spans::{FieldPath, SourceMap};
use crate::{
    Body, Deposit, Lattice, LatticeKind, Output, Picture, Planet, Run, Scenario, ScenarioError, Schedule, State,
    Velocity, COLORMAPS, FIELDS, MAX_PARTICLES,
};
use hefp_core::boundary::{Domain, SideKind, SIDE_NAMES};
use hefp_core::burn::Detonator;
use hefp_core::eos::Eos;
use hefp_core::gravity::Gravity;
use hefp_core::material::{self, Preset};
use hefp_core::{Geometry, Material, Numerics};
use std::path::Path;

type Result<T> = std::result::Result<T, ScenarioError>;

/// Most outputs (or checkpoints) an interval may ask for.
const MAX_OUTPUTS: f64 = 100_000.0;

/// The largest `[resolution] refine`.
const MAX_REFINE: u32 = 64;

/// Most corners of one polygon (the simplicity check takes their square).
const MAX_POLYGON_CORNERS: usize = 10_000;

/// The output fields with their meaning and unit, for messages.
const FIELD_HELP: &str = "rho (density, kg/m^3), p (pressure, Pa), e (specific internal energy, J/kg), \
    velocity (m/s), c (sound speed, m/s), h (particle spacing, m), material (material index), \
    id (particle id), speed (m/s)";

const AXES: [&str; 2] = ["x", "y"];

/// Names people reach for, and the field they mean.
const FIELD_SYNONYMS: [(&str, &str); 8] = [
    ("density", "rho"),
    ("pressure", "p"),
    ("energy", "e"),
    ("sound_speed", "c"),
    ("spacing", "h"),
    ("v", "velocity"),
    ("u", "velocity"),
    ("mat", "material"),
];

pub(crate) fn parse(text: &str, file_name: &str) -> Result<Scenario> {
    let map = SourceMap::new(file_name, text);
    let file: schema::File = toml::from_str(text).map_err(|e| error::from_toml(&map, &e))?;
    let check = Check { map: &map };
    let run = check.run(file.run, file_name)?;
    let domain = check.domain(file.domain, run.geometry)?;
    let numerics = check.numerics(file.numerics)?;
    let materials = check.materials(file.material)?;
    let refine = check.resolution(file.resolution)?;
    let bodies = check.bodies(file.body, &materials, run.geometry, domain.as_ref(), refine.unwrap_or(1))?;
    let deposits = check.deposits(file.deposit, run.geometry)?;
    let detonators = check.detonators(file.detonator, &materials, &bodies)?;
    let output = check.output(file.output, run.end_time)?;
    let gravity = file.gravity.map(|g| check.gravity(g, run.geometry, domain.as_ref())).transpose()?;
    let mhd = file.mhd.map(|m| check.mhd(m, run.geometry)).transpose()?;
    if mhd.as_ref().is_some_and(hefp_core::mhd::Mhd::needs_temperature) {
        if let Some(k) = materials.iter().position(|m| m.is_gas() && m.specific_heat.is_none()) {
            return Err(check.error(
                &root().key("material").index(k),
                &format!(
                    "material \"{}\" needs specific_heat (J/(kg K)): [mhd] reads its temperature (for the Spitzer resistivity or two temperatures)",
                    materials[k].name
                ),
            ));
        }
    }
    if mhd.is_none() {
        if let Some(b) = bodies.iter().position(|b| b.state.field != 0.0 || b.state.pinch.is_some()) {
            let key = if bodies[b].state.pinch.is_some() { "pinch" } else { "field" };
            return Err(check.error(
                &root().key("body").index(b).key("state").key(key),
                "a magnetic field needs magnetohydrodynamics on: add an [mhd] table (with its drive, if any)",
            ));
        }
    }
    if let Some(b) = bodies.iter().position(|b| b.state.planet.is_some()) {
        if !matches!(gravity, Some(Gravity::SelfGravity { .. })) {
            return Err(check.error(
                &root().key("body").index(b).key("state").key("planet"),
                "a planet is laid about the centre of its self-gravity: add [gravity] with type = \"self\" and centre (m)",
            ));
        }
    }
    if let Some(b) = bodies.iter().position(|b| b.state.hydrostatic) {
        if !matches!(gravity, Some(Gravity::Uniform { .. })) {
            return Err(check.error(
                &root().key("body").index(b).key("state").key("hydrostatic"),
                "a hydrostatic state needs a uniform gravity: add [gravity] with type = \"uniform\" and g (m/s^2)",
            ));
        }
    }
    Ok(Scenario {
        file_name: file_name.to_string(),
        source: text.to_string(),
        run,
        domain,
        numerics,
        materials,
        bodies,
        deposits,
        detonators,
        output,
        gravity,
        mhd,
        refine,
    })
}

/// A computed number, to 6 significant digits.
pub(crate) fn approx(v: f64) -> String {
    num(format!("{v:.5e}").parse().unwrap_or(v))
}

/// A number as the messages show it: plain where that is short, else in e-notation,
/// and `nan` / `inf` as TOML spells them.
pub(crate) fn num(v: f64) -> String {
    if v.is_nan() {
        "nan".into()
    } else if v.is_infinite() {
        if v > 0.0 { "inf" } else { "-inf" }.into()
    } else if v == 0.0 || (1e-4..1e7).contains(&v.abs()) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

fn root() -> FieldPath {
    FieldPath::root()
}

struct Check<'a> {
    map: &'a SourceMap<'a>,
}

impl Check<'_> {
    fn error(&self, path: &FieldPath, message: impl Into<String>) -> ScenarioError {
        self.map.error(path, message)
    }

    fn finite(&self, path: &FieldPath, v: f64, what: &str) -> Result<f64> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(self.error(path, format!("expected a finite {what}, got {}", num(v))))
        }
    }

    fn positive(&self, path: &FieldPath, v: f64, what: &str) -> Result<f64> {
        self.finite(path, v, what)?;
        if v > 0.0 {
            Ok(v)
        } else {
            Err(self.error(path, format!("expected a positive {what}, got {}", num(v))))
        }
    }

    fn non_negative(&self, path: &FieldPath, v: f64, what: &str) -> Result<f64> {
        self.finite(path, v, what)?;
        if v >= 0.0 {
            Ok(v)
        } else {
            let article = if what.starts_with(['a', 'e', 'i', 'o', 'u']) { "an" } else { "a" };
            Err(self.error(path, format!("expected {article} {what} >= 0, got {}", num(v))))
        }
    }

    /// `[x, y]` with both finite.
    fn point(&self, path: &FieldPath, p: schema::Pair, what: &str) -> Result<[f64; 2]> {
        let p = p.0;
        for (d, &v) in p.iter().enumerate() {
            self.finite(&path.index(d), v, what)?;
        }
        Ok(p)
    }

    /// A non-empty name without surrounding space.
    fn name(&self, path: &FieldPath, name: String, what: &str) -> Result<String> {
        if name.is_empty() {
            Err(self.error(path, format!("expected a non-empty {what}")))
        } else if name.trim() != name {
            Err(self.error(path, format!("expected a {what} without leading or trailing spaces, got {name:?}")))
        } else {
            Ok(name)
        }
    }

    /// A message from `hefp-core` (`Numerics::validate`, `Domain::validate`,
    /// `Eos::validate`), placed at the first of `keys` that it names.
    fn core_error(&self, table: &FieldPath, message: &str, keys: &[String]) -> ScenarioError {
        let is_word = |c: char| c.is_ascii_alphanumeric() || c == '_';
        let position = |key: &str| {
            message.match_indices(key).map(|(i, _)| i).find(|&i| {
                let before = message[..i].chars().next_back().is_none_or(|c| !is_word(c));
                let after = message[i + key.len()..].chars().next().is_none_or(|c| !is_word(c));
                before && after
            })
        };
        let named = keys.iter().filter_map(|k| position(k).map(|i| (i, k))).min();
        match named {
            Some((_, key)) => {
                // "cfl must be at most 1" and "xmin: the axis ..." name the key the path
                // already names.
                let text = message.strip_prefix(&format!("{key}: ")).unwrap_or(message);
                let text = match text.strip_prefix(&format!("{key} ")) {
                    Some(rest) if rest.starts_with("must") => rest,
                    _ => text,
                };
                self.error(&table.key(key), text)
            }
            None => self.error(table, message),
        }
    }

    fn run(&self, raw: schema::Run, file_name: &str) -> Result<Run> {
        let path = root().key("run");
        let name = match raw.name {
            Some(name) => {
                let at = path.key("name");
                let name = self.name(&at, name, "run name")?;
                if !name.chars().all(file_name_char) || name.starts_with('.') {
                    return Err(self.error(
                        &at,
                        format!("expected a run name of letters, digits, `-`, `_` and `.` (it names the run directory), got {name:?}"),
                    ));
                }
                name
            }
            None => default_name(file_name),
        };
        let end_time = self.positive(&path.key("end_time"), raw.end_time, "end time in s")?;
        Ok(Run { name, geometry: raw.geometry, end_time })
    }

    fn domain(&self, raw: Option<schema::Domain>, geometry: Geometry) -> Result<Option<Domain>> {
        let path = root().key("domain");
        let Some(raw) = raw else {
            if geometry.is_axisymmetric() {
                return Err(self.error(
                    &root().key("run").key("geometry"),
                    "an axisymmetric run needs a [domain] with xmin = \"axis\" and min[0] = 0 (x is the radius r)",
                ));
            }
            return Ok(None);
        };
        let min = self.point(&path.key("min"), raw.min, "coordinate in m")?;
        let max = self.point(&path.key("max"), raw.max, "coordinate in m")?;
        for d in 0..2 {
            if max[d] <= min[d] {
                return Err(self.error(
                    &path.key("max").index(d),
                    format!("expected max[{d}] above min[{d}] = {} m, got {} m", num(min[d]), num(max[d])),
                ));
            }
        }
        let domain = Domain { min, max, sides: [raw.xmin, raw.xmax, raw.ymin, raw.ymax] };
        let keys: Vec<String> = SIDE_NAMES.iter().chain(&["min", "max"]).map(|s| s.to_string()).collect();
        domain.validate(geometry.is_axisymmetric()).map_err(|m| self.core_error(&path, &m, &keys))?;
        Ok(Some(domain))
    }

    fn numerics(&self, numerics: Numerics) -> Result<Numerics> {
        let path = root().key("numerics");
        // TOML allows nan and inf, which the core checks do not all catch.
        let table = toml::Value::try_from(&numerics).ok().and_then(|v| v.as_table().cloned()).unwrap_or_default();
        self.all_finite(&path, &table)?;
        let cloud = &numerics.cloud;
        let at = path.key("cloud");
        if cloud.split_ratio != 0.0 && cloud.split_ratio <= 1.0 {
            return Err(self.error(
                &at.key("split_ratio"),
                format!("expected 0 (no splitting) or a ratio h/h0 above 1, got {}", num(cloud.split_ratio)),
            ));
        }
        if !(0.0..1.0).contains(&cloud.merge_fraction) {
            return Err(self.error(
                &at.key("merge_fraction"),
                format!(
                    "expected 0 (no merging) or a fraction of the spacing in (0, 1), got {}",
                    num(cloud.merge_fraction)
                ),
            ));
        }
        let keys: Vec<String> = table.keys().cloned().collect();
        numerics.validate().map_err(|m| self.core_error(&path, &m, &keys))?;
        Ok(numerics)
    }

    fn gravity(&self, gravity: Gravity, geometry: Geometry, domain: Option<&Domain>) -> Result<Gravity> {
        let path = root().key("gravity");
        let table = toml::Value::try_from(gravity).ok().and_then(|v| v.as_table().cloned()).unwrap_or_default();
        self.all_finite(&path, &table)?;
        let keys: Vec<String> = table.keys().cloned().collect();
        gravity.validate(geometry.is_axisymmetric()).map_err(|m| self.core_error(&path, &m, &keys))?;
        let periodic_y = domain.is_some_and(|d| d.sides[2] == SideKind::Periodic);
        if matches!(gravity, Gravity::Uniform { .. }) && periodic_y {
            return Err(self.error(
                &root().key("domain").key("ymin"),
                "a uniform gravity acts along -y, so ymin and ymax cannot be periodic (the weight of a column has no period); make them walls or free",
            ));
        }
        Ok(gravity)
    }

    fn mhd(&self, mhd: hefp_core::mhd::Mhd, geometry: Geometry) -> Result<hefp_core::mhd::Mhd> {
        let path = root().key("mhd");
        let table = toml::Value::try_from(&mhd).ok().and_then(|v| v.as_table().cloned()).unwrap_or_default();
        self.all_finite(&path, &table)?;
        let keys: Vec<String> = table.keys().cloned().collect();
        let inner = |key: &str| -> Vec<String> {
            table.get(key).and_then(|v| v.as_table()).map(|t| t.keys().cloned().collect()).unwrap_or_default()
        };
        let parts = [
            ("resistivity", mhd.resistivity.as_ref().map(|r| r.validate())),
            ("plasma", mhd.plasma.as_ref().map(|p| p.validate())),
            ("conduction", mhd.conduction.as_ref().map(|c| c.validate())),
            ("ionisation", mhd.ionisation.as_ref().map(|c| c.validate())),
            ("ion_conduction", mhd.ion_conduction.as_ref().map(|c| c.validate())),
            ("radiation", mhd.radiation.as_ref().map(|c| c.validate())),
            ("ion_viscosity", mhd.ion_viscosity.as_ref().map(|c| c.validate())),
        ];
        for (key, result) in parts {
            if let Some(Err(m)) = result {
                return Err(self.core_error(&path.key(key), &m, &inner(key)));
            }
        }
        let at = match (&mhd.current, &mhd.field) {
            (Some(_), _) => path.key("current"),
            (None, Some(_)) => path.key("field"),
            (None, None) => path.clone(),
        };
        mhd.validate(geometry.is_axisymmetric()).map_err(|m| {
            let whole = [
                "not both",
                "geometry",
                "needs the plasma",
                "ionisation needs",
                "nuclear charge",
                "battery needs",
                "thermoelectric needs",
                "Hall term needs",
                "ion_conduction needs",
            ]
            .iter()
            .any(|w| m.contains(w));
            if whole || m.starts_with("ambient_pressure") || m.starts_with("wall_temperature") {
                self.core_error(&path, &m, &keys)
            } else {
                self.core_error(&at, &m, &inner(at.keys().last().copied().unwrap_or_default()))
            }
        })?;
        Ok(mhd)
    }

    fn all_finite(&self, path: &FieldPath, table: &toml::Table) -> Result<()> {
        for (key, value) in table {
            match value {
                toml::Value::Float(v) => {
                    self.finite(&path.key(key), *v, "number")?;
                }
                toml::Value::Table(t) => self.all_finite(&path.key(key), t)?,
                _ => {}
            }
        }
        Ok(())
    }

    fn materials(&self, raw: Vec<schema::Material>) -> Result<Vec<Material>> {
        let list = root().key("material");
        if raw.len() > usize::from(u16::MAX) + 1 {
            return Err(self.error(&list.index(usize::from(u16::MAX) + 1), "expected at most 65536 materials"));
        }
        let mut materials: Vec<Material> = Vec::with_capacity(raw.len());
        for (i, m) in raw.into_iter().enumerate() {
            let path = list.index(i);
            let name = match m.name {
                Some(name) => Some(self.name(&path.key("name"), name, "material name")?),
                None => None,
            };
            let (eos, preset) = self.model(&path, m.eos, m.preset)?;
            // Without a name, a preset names the material.
            let name = match (name, preset) {
                (Some(name), _) => name,
                (None, Some(p)) => p.name.to_string(),
                (None, None) => {
                    return Err(self.error(
                        &path,
                        "missing key `name`: the material's name, a string (it may be left out only with `preset`, whose name it then takes)",
                    ));
                }
            };
            if let Some(j) = materials.iter().position(|other| other.name == name) {
                return Err(
                    self.error(&path.key("name"), format!("the name `{name}` is already used by material[{j}]"))
                );
            }
            // A preset brings its strength, viscosity and specific heat; the file's own
            // keys replace them.
            let base = preset.map(|p| p.material());
            if let Some(strength) = &m.strength {
                self.checked_table(&path.key("strength"), strength, "strength model", || strength.validate())?;
            }
            if let Some(v) = &m.viscosity {
                self.checked_table(&path.key("viscosity"), v, "viscosity", || Ok(()))?;
            }
            if let Some(c) = &m.cracks {
                self.checked_table(&path.key("cracks"), c, "crack model", || c.validate())?;
            }
            if let Some(d) = &m.detonation {
                self.checked_table(&path.key("detonation"), d, "detonation", || d.validate())?;
            }
            let material = Material {
                name,
                eos,
                strength: m.strength.or(base.as_ref().map(|b| b.strength)).unwrap_or_default(),
                // `eta0 = 0` asks for none: rate-independent plasticity even where the
                // preset has a viscosity.
                viscosity: match m.viscosity {
                    Some(v) if v.eta0 == 0.0 => None,
                    Some(v) => Some(v),
                    None => base.as_ref().and_then(|b| b.viscosity),
                },
                specific_heat: m.specific_heat.or(base.as_ref().and_then(|b| b.specific_heat)),
                cracks: m.cracks.or(base.as_ref().and_then(|b| b.cracks)),
                detonation: m.detonation.or(base.as_ref().and_then(|b| b.detonation)),
            };
            material.validate().map_err(|msg| self.error(&path, msg))?;
            materials.push(material);
        }
        Ok(materials)
    }

    /// The material's EOS: its own `eos`, or that of the library's `preset` (exactly one
    /// of the two), with the preset when it is one.
    fn model(
        &self,
        path: &FieldPath,
        eos: Option<Eos>,
        preset: Option<String>,
    ) -> Result<(Eos, Option<&'static Preset>)> {
        match (eos, preset) {
            (Some(_), Some(_)) => {
                // Point at whichever of the two comes second in the file.
                let second = self.map.keys_of(path).into_iter().rfind(|k| k == "eos" || k == "preset");
                Err(self.error(
                    &path.key(second.as_deref().unwrap_or("preset")),
                    "give either `eos` (an equation of state) or `preset` (a material of the library), not both",
                ))
            }
            (None, None) => Err(self.error(
                path,
                "missing the material's model: give `eos`, an equation of state such as { type = \"ideal_gas\", gamma = 1.4 }, or `preset`, the name of a material of the library such as \"air\" (`hefp materials` lists them)",
            )),
            (Some(eos), None) => {
                self.eos(&path.key("eos"), &eos)?;
                Ok((eos, None))
            }
            (None, Some(name)) => match material::preset(&name) {
                Some(p) => match &p.flaw {
                    Some(flaw) => Err(self.error(
                        &path.key("preset"),
                        format!("the preset `{name}` is flagged and not used: {flaw}. Give the parameters as your own `eos` and `detonation` if you mean to use them"),
                    )),
                    None => Ok((p.eos.clone(), Some(p))),
                },
                None => {
                    let names: Vec<&str> = material::presets().iter().map(|p| p.name).collect();
                    let hint = suggestion(&name, names.iter().copied());
                    Err(self.error(
                        &path.key("preset"),
                        format!(
                            "unknown preset `{name}`: the presets are {} (`hefp materials` describes them){hint}",
                            listed(&names, "and")
                        ),
                    ))
                }
            },
        }
    }

    fn eos(&self, path: &FieldPath, eos: &Eos) -> Result<()> {
        self.checked_table(path, eos, "equation of state", || eos.validate())
    }

    /// The model enums of `hefp-core` do not refuse unknown keys, so they are compared
    /// here with the keys of the model that was read; then every number must be finite
    /// and the model's own check must pass.
    fn checked_table<T: serde::Serialize>(
        &self,
        path: &FieldPath,
        value: &T,
        what: &str,
        check: impl Fn() -> std::result::Result<(), String>,
    ) -> Result<()> {
        let model = toml::Value::try_from(value).ok().and_then(|v| v.as_table().cloned()).unwrap_or_default();
        let kind = model.get("type").and_then(|t| t.as_str()).map_or(String::new(), |t| format!("{t} "));
        let known: Vec<String> = model.keys().filter(|k| *k != "type").cloned().collect();
        for key in self.map.keys_of(path) {
            if key != "type" && !known.contains(&key) {
                let names: Vec<&str> = known.iter().map(String::as_str).collect();
                let expected = if names.is_empty() {
                    "it takes no key but `type`".to_string()
                } else {
                    format!("expected {}{}", listed(&names, "or"), suggestion(&key, names.iter().copied()))
                };
                return Err(self
                    .map
                    .key_error(&path.key(&key), format!("unknown key `{key}` for a {kind}{what}: {expected}")));
            }
        }
        self.all_finite(path, &model)?;
        check().map_err(|m| self.core_error(path, &m, &known))
    }

    fn bodies(
        &self,
        raw: Vec<schema::Body>,
        materials: &[Material],
        geometry: Geometry,
        domain: Option<&Domain>,
        refine: u32,
    ) -> Result<Vec<Body>> {
        let list = root().key("body");
        if raw.is_empty() {
            return Err(
                self.error(&list, "the file has no [[body]]: a scenario needs at least one body to make particles")
            );
        }
        let mut bodies: Vec<Body> = Vec::with_capacity(raw.len());
        let mut total = 0.0;
        for (i, b) in raw.into_iter().enumerate() {
            let path = list.index(i);
            let name = match b.name {
                Some(name) => self.name(&path.key("name"), name, "body name")?,
                None => format!("body {i}"),
            };
            if let Some(j) = bodies.iter().position(|other| other.name == name) {
                return Err(self.error(&path.key("name"), format!("the name `{name}` is already used by body[{j}]")));
            }
            let material = self.material_index(&path.key("material"), &b.material, materials)?;
            let shape = self.shape(&path.key("shape"), b.shape)?;
            self.inside(&path.key("shape"), &shape, geometry, domain)?;
            let lattice = self.lattice(&path.key("lattice"), b.lattice, &name, &shape, domain, refine, &mut total)?;
            let state = self.state(&path.key("state"), b.state, &materials[usize::from(material)], geometry)?;
            self.masses(&path.key("state").key("density"), &state, &lattice, &shape, geometry, domain)?;
            let piece = match b.part_of {
                None => i as u32,
                Some(other) => match bodies.iter().find(|o| o.name == other) {
                    Some(o) => o.piece,
                    None => {
                        let names: Vec<&str> = bodies.iter().map(|o| o.name.as_str()).collect();
                        let expected = if names.is_empty() {
                            "the first body cannot be part of another".to_string()
                        } else {
                            format!("expected the name of an earlier body: {}", listed(&names, "or"))
                        };
                        return Err(self
                            .error(&path.key("part_of"), format!("no earlier body is called `{other}`: {expected}")));
                    }
                },
            };
            bodies.push(Body { name, material, shape, lattice, state, overlap: b.overlap, piece });
        }
        Ok(bodies)
    }

    /// `[resolution] refine`, if the file has the table.
    fn resolution(&self, raw: Option<schema::Resolution>) -> Result<Option<u32>> {
        let Some(raw) = raw else { return Ok(None) };
        match u32::try_from(raw.refine) {
            Ok(n @ 1..=MAX_REFINE) => Ok(Some(n)),
            _ => Err(self.error(
                &root().key("resolution").key("refine"),
                format!(
                    "expected a whole number from 1 to {MAX_REFINE} (the lattice spacings are divided by it), got {}",
                    raw.refine
                ),
            )),
        }
    }

    /// The lattice of a body: a spacing that double precision can lay out over the
    /// body, that fits the periodic sides, and that makes no more than
    /// [`MAX_PARTICLES`] (counting the bodies before it in `total`); the file's spacing
    /// divided by `refine`.
    #[allow(clippy::too_many_arguments)]
    fn lattice(
        &self,
        path: &FieldPath,
        raw: schema::Lattice,
        name: &str,
        shape: &Shape,
        domain: Option<&Domain>,
        refine: u32,
        total: &mut f64,
    ) -> Result<Lattice> {
        let at = path.key("spacing");
        let given = self.positive(&at, raw.spacing, "lattice spacing in m")?;
        let lattice = Lattice { kind: raw.kind, spacing: given / f64::from(refine) };
        let s = lattice.spacing;
        // What a message says of the spacing it reads: the file's, refined.
        let refined = |msg: String| {
            if refine == 1 {
                msg
            } else {
                format!("{msg} (the file's {} m divided by [resolution] refine = {refine})", num(given))
            }
        };
        if !(1e-150..=1e150).contains(&s) {
            return Err(self.error(
                &at,
                refined(format!("expected a lattice spacing between 1e-150 m and 1e150 m, got {} m", num(s))),
            ));
        }
        if lattice.kind == LatticeKind::Rings && !matches!(shape, Shape::Disk { .. }) {
            return Err(self.error(
                &path.key("type"),
                "a rings lattice is laid about a disk's centre: give the body a shape of type \"disk\", or use a \"square\" or \"hexagonal\" lattice",
            ));
        }
        let (origin, fill) = (build::origin(domain), build::fill_box(shape, domain));
        let reach =
            (0..2).map(|d| (fill.min[d] - origin[d]).abs().max((fill.max[d] - origin[d]).abs())).fold(0.0, f64::max);
        if s < 1e-9 * reach {
            return Err(self.error(
                &at,
                refined(format!(
                    "expected a lattice spacing of at least {} m for a body reaching {} m from the lattice origin (finer points are not distinct in double precision), got {} m",
                    approx(1e-9 * reach),
                    approx(reach),
                    num(s)
                )),
            ));
        }
        if let Some(d) = domain {
            self.periodic_fit(&at, &lattice, d)?;
        }
        let count = Window::new(&lattice, origin, fill).count();
        *total += count;
        let limit = MAX_PARTICLES as f64;
        if count > limit || *total > limit {
            let (n, whose) = if count > limit {
                (count, format!("body `{name}`"))
            } else {
                (*total, "the bodies up to this one".into())
            };
            return Err(self.error(
                &at,
                refined(format!(
                    "{whose} would make up to {} particles, more than the limit of {MAX_PARTICLES}: use a spacing of at least {} m{}",
                    approx(n.ceil()),
                    approx(given * (n / limit).sqrt()),
                    if refine == 1 { "" } else { " in the file" }
                )),
            ));
        }
        Ok(lattice)
    }

    /// The particles' masses (smallest and largest radius in RZ) are positive normal
    /// numbers.
    fn masses(
        &self,
        path: &FieldPath,
        state: &State,
        lattice: &Lattice,
        shape: &Shape,
        geometry: Geometry,
        domain: Option<&Domain>,
    ) -> Result<()> {
        let fill = build::fill_box(shape, domain);
        for r in [fill.min[0].max(0.5 * lattice.spacing), fill.max[0]] {
            let m = geometry.particle_mass(state.density, lattice.cell_area(), r);
            if !m.is_normal() {
                return Err(self.error(
                    path,
                    format!(
                        "this density and spacing give particles of mass {} kg, out of the range of double precision",
                        approx(m)
                    ),
                ));
            }
        }
        Ok(())
    }

    fn material_index(&self, path: &FieldPath, name: &str, materials: &[Material]) -> Result<u16> {
        if let Some(i) = materials.iter().position(|m| m.name == name) {
            // At most 65536 materials (checked), so the index fits.
            return Ok(u16::try_from(i).unwrap_or(u16::MAX));
        }
        let names: Vec<&str> = materials.iter().map(|m| m.name.as_str()).collect();
        let known = match names[..] {
            [] => "the file defines no [[material]]".to_string(),
            [only] => format!("the only [[material]] is `{only}`"),
            _ => format!(
                "the [[material]] names are {}{}",
                listed(&names, "and"),
                suggestion(name, names.iter().copied())
            ),
        };
        Err(self.error(path, format!("unknown material `{name}`: {known}")))
    }

    fn shape(&self, path: &FieldPath, raw: schema::Shape) -> Result<Shape> {
        let kind = raw.kind;
        let (required, optional) = kind.keys();
        let given = [
            ("min", raw.min.is_some()),
            ("max", raw.max.is_some()),
            ("center", raw.center.is_some()),
            ("radius", raw.radius.is_some()),
            ("inner_radius", raw.inner_radius.is_some()),
            ("points", raw.points.is_some()),
            ("shapes", raw.shapes.is_some()),
        ];
        let takes: Vec<&str> = required.iter().chain(optional).copied().collect();
        if let Some((key, _)) = given.iter().find(|(k, there)| *there && !takes.contains(k)) {
            return Err(self.map.key_error(
                &path.key(key),
                format!("a {} has no `{key}`: it takes {}", kind.name(), listed(&takes, "and")),
            ));
        }
        let need = |key: &str| {
            let what = schema::describe(&path.key(key).keys()).unwrap_or("");
            self.error(path, format!("a {} needs `{key}`: {what}", kind.name()))
        };
        match kind {
            schema::ShapeKind::Rectangle => {
                let min = self.point(&path.key("min"), raw.min.ok_or_else(|| need("min"))?, "coordinate in m")?;
                let max = self.point(&path.key("max"), raw.max.ok_or_else(|| need("max"))?, "coordinate in m")?;
                for d in 0..2 {
                    if max[d] <= min[d] {
                        return Err(self.error(
                            &path.key("max").index(d),
                            format!(
                                "expected the upper corner above the lower one: max[{d}] = {} m, min[{d}] = {} m",
                                num(max[d]),
                                num(min[d])
                            ),
                        ));
                    }
                }
                Ok(Shape::Rectangle { min, max })
            }
            schema::ShapeKind::Disk => {
                let center =
                    self.point(&path.key("center"), raw.center.ok_or_else(|| need("center"))?, "coordinate in m")?;
                let radius =
                    self.positive(&path.key("radius"), raw.radius.ok_or_else(|| need("radius"))?, "radius in m")?;
                let at = path.key("inner_radius");
                let inner_radius = self.non_negative(&at, raw.inner_radius.unwrap_or(0.0), "inner radius in m")?;
                if inner_radius >= radius {
                    return Err(self.error(
                        &at,
                        format!(
                            "expected an inner radius below the radius {} m, got {} m",
                            num(radius),
                            num(inner_radius)
                        ),
                    ));
                }
                Ok(Shape::Disk { center, radius, inner_radius })
            }
            schema::ShapeKind::Polygon => {
                let points = self.polygon(&path.key("points"), raw.points.ok_or_else(|| need("points"))?)?;
                Ok(Shape::Polygon { points })
            }
            schema::ShapeKind::Union => {
                let at = path.key("shapes");
                let members = raw.shapes.ok_or_else(|| need("shapes"))?;
                if members.is_empty() {
                    return Err(self.error(&at, "expected at least one shape in the union"));
                }
                let shapes =
                    members.into_iter().enumerate().map(|(k, s)| self.shape(&at.index(k), s)).collect::<Result<_>>()?;
                Ok(Shape::Union { shapes })
            }
        }
    }

    fn polygon(&self, path: &FieldPath, points: Vec<schema::Pair>) -> Result<Vec<[f64; 2]>> {
        let n = points.len();
        if n < 3 {
            return Err(self.error(path, format!("expected at least 3 corners, got {n}")));
        }
        if n > MAX_POLYGON_CORNERS {
            return Err(self.error(path, format!("expected at most {MAX_POLYGON_CORNERS} corners, got {n}")));
        }
        let points = points
            .into_iter()
            .enumerate()
            .map(|(k, p)| self.point(&path.index(k), p, "coordinate in m"))
            .collect::<Result<Vec<_>>>()?;
        for k in 0..n {
            let next = (k + 1) % n;
            if points[k] == points[next] {
                return Err(self.error(
                    &path.index(next),
                    format!("corner {next} repeats corner {k}: list each corner once (the polygon closes by itself)"),
                ));
            }
        }
        if let Some((i, j)) = shapes::self_intersection(&points) {
            return Err(self.error(
                &path.index(j),
                format!(
                    "the polygon crosses itself: the edge from corner {i} meets the edge from corner {j} (edge k runs from corner k to the next); the corners must outline a simple polygon"
                ),
            ));
        }
        if shapes::twice_signed_area(&points) == 0.0 {
            return Err(self.error(path, "the polygon has zero area"));
        }
        Ok(points)
    }

    /// A shape must lie in the domain, except a disk centred on a wall or the axis, which
    /// that side cuts (in RZ, a disk centred on the axis is a sphere).
    fn inside(&self, path: &FieldPath, shape: &Shape, geometry: Geometry, domain: Option<&Domain>) -> Result<()> {
        if let Shape::Union { shapes } = shape {
            for (k, s) in shapes.iter().enumerate() {
                self.inside(&path.key("shapes").index(k), s, geometry, domain)?;
            }
            return Ok(());
        }
        let Some(d) = domain else { return Ok(()) };
        let b = shape.bounding_box();
        let cut = |side: usize, at: f64| match shape {
            Shape::Disk { center, .. } => {
                matches!(d.sides[side], SideKind::Wall | SideKind::Axis) && center[side / 2] == at
            }
            _ => false,
        };
        let kind = shape.kind();
        for (dim, axis) in AXES.iter().enumerate() {
            let (low, high) = (
                b.min[dim] < d.min[dim] && !cut(2 * dim, d.min[dim]),
                b.max[dim] > d.max[dim] && !cut(2 * dim + 1, d.max[dim]),
            );
            if !(low || high) {
                continue;
            }
            let message = if low && dim == 0 && geometry.is_axisymmetric() {
                format!(
                    "in an axisymmetric run x is the radius r >= 0, and this {kind} reaches r = {} m; only a disk centred on the axis may cross it (it is then a sphere)",
                    num(b.min[0])
                )
            } else {
                let v = if low { b.min[dim] } else { b.max[dim] };
                format!(
                    "this {kind} reaches {axis} = {} m, outside the domain ({axis} from {} m to {} m); only a disk centred on a wall or axis side may cross that side (which cuts it)",
                    num(v),
                    num(d.min[dim]),
                    num(d.max[dim])
                )
            };
            return Err(self.error(path, message));
        }
        Ok(())
    }

    /// Across periodic sides the lattice must continue without a seam: the period is a
    /// whole number of spacings (of pairs of rows for a hexagonal lattice in y).
    fn periodic_fit(&self, path: &FieldPath, lattice: &Lattice, d: &Domain) -> Result<()> {
        for (dim, axis) in AXES.iter().enumerate() {
            if d.sides[2 * dim] != SideKind::Periodic {
                continue;
            }
            let period = d.max[dim] - d.min[dim];
            let (pitch, unit) = match (dim, lattice.kind) {
                (1, LatticeKind::Hexagonal) => (2.0 * lattice.row_pitch(), "pairs of hexagonal rows (s·√3)"),
                _ => (lattice.spacing, "lattice spacings"),
            };
            let k = period / pitch;
            let whole = k.round().max(1.0);
            if (k - whole).abs() > 1e-6 * whole {
                return Err(self.error(
                    path,
                    format!(
                        "the domain is periodic in {axis} with period {} m, which must be a whole number of {unit}, but it holds {}; a spacing of {} m would fit",
                        num(period),
                        approx(k),
                        approx(lattice.spacing * k / whole)
                    ),
                ));
            }
        }
        Ok(())
    }

    fn state(&self, path: &FieldPath, raw: schema::State, material: &Material, geometry: Geometry) -> Result<State> {
        let eos = &material.eos;
        if let Some(planet) = raw.planet {
            return self.planet_state(path, raw, planet, material);
        }
        let Some(density) = raw.density else {
            return Err(self.error(
                path,
                format!("missing key `density`: {}", schema::describe(&path.key("density").keys()).unwrap_or_default()),
            ));
        };
        let density = self.positive(&path.key("density"), density, "density in kg/m^3")?;
        let field = match raw.field {
            Some(b) => self.finite(&path.key("field"), b, "magnetic field in T")?,
            None => 0.0,
        };
        if field != 0.0 && !material.is_gas() {
            return Err(self.error(
                &path.key("field"),
                format!(
                    "material `{}` has strength: a magnetic field is carried by a gas (a plasma) only",
                    material.name
                ),
            ));
        }
        if let Some(pinch) = raw.pinch {
            return self.pinch_state(path, &raw, pinch, density, material, geometry);
        }
        let energy = match (raw.pressure, raw.energy) {
            // An explosive starts unreacted, holding its detonation energy.
            (p, e) if material.detonation.is_some() => {
                let keys =
                    [(p.is_some(), "pressure"), (e.is_some(), "energy"), (raw.hydrostatic.is_some(), "hydrostatic")];
                if let Some(key) = keys.into_iter().find(|q| q.0).map(|q| q.1) {
                    return Err(self.error(
                        &path.key(key),
                        format!("material `{}` is an explosive: it starts unreacted with its detonation energy E0/rho0, so its state takes no {key}", material.name),
                    ));
                }
                let d = material.detonation.expect("explosive");
                d.energy_per_volume / material.initial_density().unwrap_or(density)
            }
            (Some(_), Some(_)) => {
                return Err(self.error(
                    &path.key("energy"),
                    "give either pressure (Pa) or energy (specific internal energy, J/kg), not both",
                ));
            }
            (None, None) => {
                return Err(self.error(
                    path,
                    "missing the thermal state: give pressure (Pa) or energy (specific internal energy, J/kg)",
                ));
            }
            (None, Some(e)) => self.non_negative(&path.key("energy"), e, "specific internal energy in J/kg")?,
            (Some(p), None) => {
                let at = path.key("pressure");
                let p = self.non_negative(&at, p, "pressure in Pa")?;
                let e = eos.energy_from_pressure(density, p);
                if !(e.is_finite() && e >= 0.0) {
                    return Err(self.error(
                        &at,
                        format!("this pressure and density give a specific internal energy of {} J/kg, not a finite number >= 0", num(e)),
                    ));
                }
                e
            }
        };
        let at = path.key("velocity");
        let velocity = match raw.velocity {
            None => Velocity::Uniform([0.0, 0.0]),
            Some(schema::Velocity::Uniform(v)) => Velocity::Uniform(self.point(&at, v, "velocity component in m/s")?),
            Some(schema::Velocity::Radial(r)) => {
                let speed = self.finite(&at.key("radial"), r.radial, "radial speed in m/s")?;
                let center = self.point(&at.key("center"), r.center, "coordinate in m")?;
                if geometry.is_axisymmetric() && center[0] != 0.0 {
                    return Err(self.error(
                        &at.key("center").index(0),
                        format!("in an axisymmetric run a radial velocity must be centred on the axis (x = 0), got x = {} m", num(center[0])),
                    ));
                }
                Velocity::Radial { speed, center }
            }
            Some(schema::Velocity::Linear(l)) => {
                let g = &at.key("gradient");
                let rows = [
                    self.point(&g.index(0), l.gradient[0], "velocity gradient in 1/s")?,
                    self.point(&g.index(1), l.gradient[1], "velocity gradient in 1/s")?,
                ];
                let center = self.point(&at.key("center"), l.center, "coordinate in m")?;
                if geometry.is_axisymmetric() && (center[0] != 0.0 || rows[0][1] != 0.0) {
                    let (field, msg) = if center[0] != 0.0 {
                        (at.key("center").index(0), format!("in an axisymmetric run a velocity gradient must be centred on the axis (x = 0), got x = {} m", num(center[0])))
                    } else {
                        (g.index(0).index(1), format!("in an axisymmetric run the radial velocity cannot vary along the axis (it must vanish on it): dvx/dy must be 0, got {} 1/s", num(rows[0][1])))
                    };
                    return Err(self.error(&field, msg));
                }
                Velocity::Linear { gradient: rows, center }
            }
        };
        Ok(State {
            density,
            energy,
            velocity,
            hydrostatic: raw.hydrostatic.unwrap_or(false),
            planet: None,
            field,
            pinch: None,
        })
    }

    /// A pinch equilibrium's state: the profile gives the pressure and the field, the
    /// file the density on the axis; at rest, in RZ, in a gas.
    fn pinch_state(
        &self,
        path: &FieldPath,
        raw: &schema::State,
        pinch: hefp_core::mhd::Pinch,
        density: f64,
        material: &Material,
        geometry: Geometry,
    ) -> Result<State> {
        let at = path.key("pinch");
        let given = [
            (raw.pressure.is_some(), "pressure"),
            (raw.energy.is_some(), "energy"),
            (raw.field.is_some(), "field"),
            (raw.hydrostatic.is_some(), "hydrostatic"),
            (raw.velocity.is_some(), "velocity"),
        ];
        if let Some(key) = given.into_iter().find(|q| q.0).map(|q| q.1) {
            return Err(self.error(
                &path.key(key),
                format!("a pinch equilibrium gives the pressure and field itself, at rest: the state takes density (on the axis, kg/m^3) and pinch, not {key}"),
            ));
        }
        if !geometry.is_axisymmetric() {
            return Err(self.error(&at, "a pinch equilibrium is about the axis: it needs geometry = \"axisymmetric\""));
        }
        if !material.is_gas() {
            return Err(
                self.error(&at, format!("material `{}` has strength: a pinch is a gas (a plasma)", material.name))
            );
        }
        let keys = ["current".to_string(), "radius".to_string()];
        pinch.validate().map_err(|m| self.core_error(&at, &m, &keys))?;
        Ok(State {
            density,
            energy: 0.0,
            velocity: Velocity::Uniform([0.0, 0.0]),
            hydrostatic: false,
            planet: None,
            field: 0.0,
            pinch: Some(pinch),
        })
    }

    /// A planet's state: its model gives the density and pressure, so the file gives
    /// neither, and its material must carry the model's reference state (Murnaghan).
    fn planet_state(&self, path: &FieldPath, raw: schema::State, planet: Planet, material: &Material) -> Result<State> {
        let given = [
            (raw.density.is_some(), "density"),
            (raw.pressure.is_some(), "pressure"),
            (raw.energy.is_some(), "energy"),
            (raw.hydrostatic.is_some(), "hydrostatic"),
            (raw.velocity.is_some(), "velocity"),
        ];
        if let Some(key) = given.into_iter().find(|q| q.0).map(|q| q.1) {
            return Err(self.error(
                &path.key(key),
                format!("a planet's state is its model's, at rest: it takes no {key} (give the planet alone, planet = \"prem\")"),
            ));
        }
        if !matches!(material.eos, Eos::Murnaghan { .. }) {
            return Err(self.error(
                &path.key("planet"),
                format!("a planet's particles carry their own undisturbed density, pressure and Grüneisen parameter, which only the Murnaghan EOS reads; material `{}` has another EOS: give it eos = {{ type = \"murnaghan\", ... }}", material.name),
            ));
        }
        let Planet::Prem = planet;
        let earth = hefp_core::earth::Earth::prem();
        Ok(State {
            density: earth.density(earth.surface_radius()),
            energy: 0.0,
            velocity: Velocity::Uniform([0.0, 0.0]),
            hydrostatic: false,
            planet: Some(planet),
            field: 0.0,
            pinch: None,
        })
    }

    fn deposits(&self, raw: Vec<schema::Deposit>, geometry: Geometry) -> Result<Vec<Deposit>> {
        let unit = match geometry {
            Geometry::Planar => "energy in J/m (per unit depth)",
            Geometry::Axisymmetric => "energy in J",
        };
        raw.into_iter()
            .enumerate()
            .map(|(i, d)| {
                let path = root().key("deposit").index(i);
                Ok(Deposit {
                    center: self.point(&path.key("center"), d.center, "coordinate in m")?,
                    radius: self.positive(&path.key("radius"), d.radius, "radius in m")?,
                    energy: self.positive(&path.key("energy"), d.energy, unit)?,
                })
            })
            .collect()
    }

    /// The detonators, each with the keys of its kind; explosives and detonators come
    /// together (a detonator with nothing to light, or an explosive never lit, is a
    /// mistake).
    fn detonators(
        &self,
        raw: Vec<schema::Detonator>,
        materials: &[Material],
        bodies: &[Body],
    ) -> Result<Vec<Detonator>> {
        let explosive = |b: &Body| materials[usize::from(b.material)].detonation.is_some();
        let list = root().key("detonator");
        if raw.is_empty() {
            if let Some((k, b)) = bodies.iter().enumerate().find(|(_, b)| explosive(b)) {
                return Err(self.error(
                    &root().key("body").index(k).key("material"),
                    format!(
                        "body `{}` is made of the explosive `{}`, but no [[detonator]] lights it: add one, e.g. [[detonator]] type = \"point\", at = [x, y] (m), time = 0 (s)",
                        b.name,
                        materials[usize::from(b.material)].name
                    ),
                ));
            }
            return Ok(Vec::new());
        }
        if !bodies.iter().any(explosive) {
            return Err(self.error(
                &list.index(0),
                "a detonator needs an explosive to light: no body is made of a material with `detonation`",
            ));
        }
        raw.into_iter()
            .enumerate()
            .map(|(i, d)| {
                let path = list.index(i);
                let given = [("at", d.at), ("from", d.from), ("to", d.to), ("normal", d.normal)];
                for (key, value) in given {
                    let wanted = d.kind.keys().contains(&key);
                    if value.is_some() && !wanted {
                        return Err(self.error(
                            &path.key(key),
                            format!(
                                "a {} detonator takes {} (and `time`), not `{key}`",
                                d.kind.name(),
                                listed(d.kind.keys(), "and")
                            ),
                        ));
                    }
                }
                let point = |key: &str, v: Option<schema::Pair>| -> Result<[f64; 2]> {
                    match v {
                        Some(v) => self.point(&path.key(key), v, "coordinate in m"),
                        None => Err(self
                            .error(&path, format!("a {} detonator needs `{key}`, a point [x, y] in m", d.kind.name()))),
                    }
                };
                let time = self.non_negative(&path.key("time"), d.time, "time in s")?;
                Ok(match d.kind {
                    schema::DetonatorKind::Point => Detonator::Point { at: point("at", d.at)?, time },
                    schema::DetonatorKind::Line => {
                        Detonator::Line { from: point("from", d.from)?, to: point("to", d.to)?, time }
                    }
                    schema::DetonatorKind::Plane => {
                        let at = point("at", d.at)?;
                        let normal = match d.normal {
                            Some(v) => self.point(&path.key("normal"), v, "normal vector component")?,
                            None => {
                                return Err(self.error(
                                    &path,
                                    "a plane detonator needs `normal`, the direction [nx, ny] across its line",
                                ))
                            }
                        };
                        if normal[0] == 0.0 && normal[1] == 0.0 {
                            return Err(self.error(&path.key("normal"), "the normal must not be [0, 0]"));
                        }
                        Detonator::Plane { at, normal, time }
                    }
                })
            })
            .collect()
    }

    fn output(&self, raw: schema::Output, end_time: f64) -> Result<Output> {
        let path = root().key("output");
        let schedule = match (raw.times, raw.every) {
            (Some(_), Some(_)) => {
                return Err(self.error(&path.key("every"), "give either `times` or `every`, not both"))
            }
            (None, None) => Schedule::End,
            (Some(times), None) => Schedule::Times(self.times(&path.key("times"), times, end_time)?),
            (None, Some(every)) => Schedule::Every(self.interval(&path.key("every"), every, end_time, "output")?),
        };
        let fields = match raw.fields {
            None => FIELDS.iter().map(|f| f.to_string()).collect(),
            Some(list) => {
                let at = path.key("fields");
                if list.is_empty() {
                    return Err(self.error(&at, "expected at least one field; leave `fields` out to write them all"));
                }
                for (k, f) in list.iter().enumerate() {
                    self.field(&at.index(k), f)?;
                    if list[..k].contains(f) {
                        return Err(self.error(&at.index(k), format!("`{f}` is listed twice")));
                    }
                }
                list
            }
        };
        let pictures = raw
            .pictures
            .into_iter()
            .enumerate()
            .map(|(k, p)| self.picture(&path.key("pictures").index(k), p))
            .collect::<Result<_>>()?;
        let checkpoint_every = match raw.checkpoint_every {
            Some(dt) => Some(self.interval(&path.key("checkpoint_every"), dt, end_time, "checkpoint")?),
            None => None,
        };
        Ok(Output { schedule, fields, pictures, checkpoint_every })
    }

    fn times(&self, path: &FieldPath, times: Vec<f64>, end_time: f64) -> Result<Vec<f64>> {
        if times.is_empty() {
            return Err(self.error(path, "expected at least one time; leave `times` out to write only the end state"));
        }
        for (k, &t) in times.iter().enumerate() {
            let at = path.index(k);
            self.positive(&at, t, "output time in s")?;
            if t > end_time {
                return Err(self.error(
                    &at,
                    format!("expected an output time no later than end_time = {} s, got {} s", num(end_time), num(t)),
                ));
            }
            if k > 0 && t <= times[k - 1] {
                return Err(self.error(
                    &at,
                    format!("expected ascending output times, got {} s after {} s", num(t), num(times[k - 1])),
                ));
            }
        }
        Ok(times)
    }

    fn interval(&self, path: &FieldPath, dt: f64, end_time: f64, what: &str) -> Result<f64> {
        self.positive(path, dt, &format!("{what} interval in s"))?;
        let count = end_time / dt;
        if count > MAX_OUTPUTS {
            return Err(self.error(
                path,
                format!(
                    "an interval of {} s makes {} {what}s before end_time = {} s, more than the limit of {MAX_OUTPUTS}",
                    num(dt),
                    approx(count.floor()),
                    num(end_time)
                ),
            ));
        }
        Ok(dt)
    }

    fn field(&self, path: &FieldPath, name: &str) -> Result<()> {
        if FIELDS.contains(&name) {
            return Ok(());
        }
        let synonym = FIELD_SYNONYMS.iter().find(|(s, _)| s.eq_ignore_ascii_case(name)).map(|(_, f)| *f);
        let hint = match synonym {
            Some(s) => format!("; did you mean `{s}`?"),
            None => suggestion(name, FIELDS),
        };
        Err(self.error(path, format!("unknown field `{name}`: the fields are {FIELD_HELP}{hint}")))
    }

    fn picture(&self, path: &FieldPath, raw: schema::Picture) -> Result<Picture> {
        let at = path.key("field");
        self.field(&at, &raw.field)?;
        if raw.field == "velocity" {
            return Err(self
                .error(&at, "a picture shows one number per particle: use `speed` for the magnitude of the velocity"));
        }
        let colormap = raw.colormap.unwrap_or_else(|| "viridis".into());
        if !COLORMAPS.contains(&colormap.as_str()) {
            let hint = suggestion(&colormap, COLORMAPS);
            return Err(self.error(
                &path.key("colormap"),
                format!("unknown colour map `{colormap}`: expected {}{hint}", listed(&COLORMAPS, "or")),
            ));
        }
        let range = match raw.range {
            None => None,
            Some(r) => {
                let at = path.key("range");
                let [lo, hi] = self.point(&at, r, "colour range bound")?;
                if hi <= lo {
                    return Err(self.error(
                        &at.index(1),
                        format!("expected an upper bound above the lower bound {}, got {}", num(lo), num(hi)),
                    ));
                }
                if raw.log && lo <= 0.0 {
                    return Err(
                        self.error(&at.index(0), format!("a log scale needs a lower bound above 0, got {}", num(lo)))
                    );
                }
                Some((lo, hi))
            }
        };
        let arrows = match raw.arrows {
            None => None,
            Some(a) => {
                let at = path.key("arrows");
                let scale = self.positive(&at.key("scale"), a.scale, "arrow scale in s (m of arrow per m/s)")?;
                let spacing = match a.spacing {
                    None => None,
                    Some(v) => Some(self.positive(&at.key("spacing"), v, "arrow spacing in m")?),
                };
                Some((scale, spacing))
            }
        };
        Ok(Picture { field: raw.field, log: raw.log, colormap, range, arrows })
    }
}

fn file_name_char(c: char) -> bool {
    c.is_alphanumeric() || matches!(c, '-' | '_' | '.')
}

/// The file stem, with characters that do not belong in a directory name replaced.
fn default_name(file_name: &str) -> String {
    let stem = Path::new(file_name).file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    let name: String = stem.chars().map(|c| if file_name_char(c) { c } else { '_' }).collect();
    match name.trim_start_matches('.') {
        "" => "scenario".into(),
        n => n.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_print_short() {
        assert_eq!(num(-1.0), "-1");
        assert_eq!(num(0.25), "0.25");
        assert_eq!(num(1e-5), "1e-5");
        assert_eq!(num(2.5e8), "2.5e8");
        assert_eq!(num(f64::NAN), "nan");
        assert_eq!(num(f64::NEG_INFINITY), "-inf");
        assert_eq!(approx(0.07071067811865474), "0.0707107");
        assert_eq!(approx(1.0000400004e10), "1.00004e10");
    }

    const PRESET_FILE: &str = r#"
[run]
geometry = "planar"
end_time = 1.0

[[material]]
preset = "Helium"

[[material]]
name = "heavy"
preset = "carbon dioxide"

[[body]]
material = "helium"
shape = { type = "rectangle", min = [0.0, 0.0], max = [1.0, 1.0] }
lattice = { type = "square", spacing = 0.1 }
state = { density = 0.1692, pressure = 101325.0 }
"#;

    #[test]
    fn a_preset_gives_its_eos_and_names_the_material() {
        let s = parse(PRESET_FILE, "presets.toml").unwrap_or_else(|e| panic!("{e:#}"));
        assert_eq!(s.materials[0].name, "helium");
        assert_eq!(s.materials[0].eos, Eos::IdealGas { gamma: 5.0 / 3.0 });
        assert_eq!(s.materials[1].name, "heavy");
        assert_eq!(s.materials[1].eos, material::preset("carbon_dioxide").unwrap().eos);
        assert_eq!(s.bodies[0].material, 0);
    }

    #[test]
    fn a_preset_must_be_a_name() {
        let text = PRESET_FILE.replace("preset = \"Helium\"", "preset = 1");
        let e = parse(&text, "presets.toml").unwrap_err();
        assert_eq!((e.line(), e.path.as_str()), (Some(7), "material[0].preset"));
        assert!(e.message.contains("the name of a material of the library"), "{e}");
    }

    #[test]
    fn default_names_come_from_the_stem() {
        assert_eq!(default_name("dir/sod.toml"), "sod");
        assert_eq!(default_name("my run.toml"), "my_run");
        assert_eq!(default_name(""), "scenario");
    }
}
