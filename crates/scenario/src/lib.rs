//! hefp-scenario: scenario files (TOML) for hefp.
//!
//! [`Scenario::load`] / [`Scenario::parse`] read a file and check all of it, and
//! [`Scenario::build`] makes the particles and the [`hefp_core::Simulation`]. Every error
//! is a [`ScenarioError`] that names the file, line, column and dotted path of the
//! offending value and says what was expected, with its unit:
//!
//! ```text
//! sod.toml:14:11: body[1].state.density: expected a positive density in kg/m^3, got -1
//! ```
//!
//! The schema is documented in `docs/scenarios.md`. Units are SI throughout.
//!
//! Modules: `schema` is the file as serde reads it; `validate` checks it and makes the
//! types below, with `spans` finding the line and column of any value; [`shapes`] is the
//! plane geometry of bodies; `build` makes the particles.

mod build;
mod error;
mod schema;
pub mod shapes;
mod spans;
mod validate;

pub use error::{did_you_mean, Location, ScenarioError};
pub use shapes::Shape;

use hefp_core::boundary::Domain;
pub use hefp_core::burn::Detonator;
use hefp_core::{Geometry, Material, Numerics, Particles, Simulation};
use serde::Deserialize;
use std::path::Path;

/// Most particles one body, or all bodies together, may make (a guard against a
/// spacing typed a few orders of magnitude too small).
pub const MAX_PARTICLES: usize = 20_000_000;

/// Output fields that may be listed in `output.fields`, in their default order.
pub const FIELDS: [&str; 27] = [
    "rho",
    "p",
    "e",
    "velocity",
    "c",
    "h",
    "material",
    "body",
    "id",
    "speed",
    "temperature",
    "plastic_strain",
    "crack_volume",
    "ductile_damage",
    "von_mises",
    "sxx",
    "syy",
    "sxy",
    "sqq",
    "burn_fraction",
    "light_time",
    "overpressure",
    "radial_velocity",
    "bphi",
    "electron_temperature",
    "ion_temperature",
    "ionisation",
];

/// Colour maps that pictures may use.
pub const COLORMAPS: [&str; 7] = ["viridis", "inferno", "magma", "plasma", "cividis", "diverging", "qualitative"];

/// A scenario file, read and checked.
#[derive(Clone, Debug)]
pub struct Scenario {
    /// The file name as given (used in error messages).
    pub file_name: String,
    /// The text of the file, to copy into the run directory.
    pub source: String,
    pub run: Run,
    /// The bounded domain; `None` when the file has no `[domain]` (unbounded, all sides
    /// free).
    pub domain: Option<Domain>,
    pub numerics: Numerics,
    /// The materials in file order; [`Body::material`] indexes this.
    pub materials: Vec<Material>,
    pub bodies: Vec<Body>,
    pub deposits: Vec<Deposit>,
    /// Where and when the explosives are lit (programmed burn).
    pub detonators: Vec<Detonator>,
    pub output: Output,
    /// `[gravity]`, if any (spec §4).
    pub gravity: Option<hefp_core::gravity::Gravity>,
    /// `[mhd]`, if any (spec §5).
    pub mhd: Option<hefp_core::mhd::Mhd>,
    /// `[resolution] refine`, if the file has the table: the bodies' lattice spacings
    /// are the file's divided by it.
    pub refine: Option<u32>,
}

/// `[run]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Run {
    /// The run's name (the file stem when not given).
    pub name: String,
    pub geometry: Geometry,
    /// End time in s, > 0.
    pub end_time: f64,
}

/// One `[[body]]`: a region of one material filled with particles on a lattice.
#[derive(Clone, Debug, PartialEq)]
pub struct Body {
    /// The body's name (`body N` when not given, N its index from 0).
    pub name: String,
    /// Index into [`Scenario::materials`].
    pub material: u16,
    pub shape: Shape,
    pub lattice: Lattice,
    pub state: State,
    pub overlap: Overlap,
    /// The piece the body belongs to: its own index, or that of the earlier body it is
    /// `part_of`. Pieces meet at free-slip contacts; bodies of one piece are bonded.
    pub piece: u32,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lattice {
    pub kind: LatticeKind,
    /// Distance between neighbouring particles in m, > 0.
    pub spacing: f64,
}

impl Lattice {
    /// In-plane area of one particle in m²: s² (square and rings) or s²·√3/2
    /// (hexagonal).
    pub fn cell_area(&self) -> f64 {
        self.spacing * self.row_pitch()
    }

    /// Distance between rows in m: s (square) or s·√3/2 (hexagonal).
    pub fn row_pitch(&self) -> f64 {
        match self.kind {
            LatticeKind::Square | LatticeKind::Rings => self.spacing,
            LatticeKind::Hexagonal => self.spacing * 0.75f64.sqrt(),
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LatticeKind {
    /// Points at `origin + ((i + ½) s, (j + ½) s)`.
    Square,
    /// Rows `s·√3/2` apart, every other row shifted by `s/2`: each point has six
    /// neighbours at distance `s`.
    Hexagonal,
    /// Concentric rings about a disk's centre, a whole number of them between its
    /// inner and outer radius (the spacing adjusted to fit), each with an even number
    /// of points about `s` apart: a sphere in RZ, or a planet, whose surface is then a
    /// ring half a spacing inside the radius.
    Rings,
}

/// What a body does where it overlaps an earlier one.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Overlap {
    /// Overlapping is an error (the default).
    #[default]
    Error,
    /// This body's particles replace the earlier bodies' particles inside its shape.
    Replace,
}

/// The initial state of a body.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State {
    /// Density in kg/m³, > 0.
    pub density: f64,
    /// Specific internal energy in J/kg, >= 0 (from the pressure through the
    /// material's EOS when the file gives a pressure).
    pub energy: f64,
    pub velocity: Velocity,
    /// In hydrostatic equilibrium under the uniform gravity: `density` and `energy`
    /// are the state at the top of the body's box, and below it the pressure carries
    /// the weight above, `dp/dy = −ρ g`, at the same specific energy (an isothermal
    /// ideal gas; a solid's lithostatic compression), the density from the EOS.
    pub hydrostatic: bool,
    /// A planet's undisturbed state laid by radius from the self-gravity's centre;
    /// `density` is then its surface density and `energy` 0.
    pub planet: Option<Planet>,
    /// Magnetic field B_φ (B_z planar) in T, uniform (MHD runs).
    pub field: f64,
    /// A Z-pinch equilibrium about the axis: `density` is then the density on the
    /// axis, and the pressure and field follow the profile ([`hefp_core::mhd::Pinch`]).
    pub pinch: Option<hefp_core::mhd::Pinch>,
}

/// A planet model for a body's state.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Planet {
    /// PREM (Dziewonski & Anderson 1981), [`hefp_core::earth::Earth::prem`]: each
    /// particle gets ρ0(R), p0(R) and γ(R) as its density and its Murnaghan EOS's
    /// undisturbed state, and `E = 0`.
    Prem,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Velocity {
    /// The same `[vx, vy]` in m/s everywhere.
    Uniform([f64; 2]),
    /// `speed` (m/s) along the unit vector from `center` (m) to each particle: negative
    /// speeds converge (Noh's problem). A particle at the centre gets zero.
    Radial { speed: f64, center: [f64; 2] },
    /// `v = G (p − center)`: `gradient` G (1/s) rows `[dvx/dx, dvx/dy]`,
    /// `[dvy/dx, dvy/dy]` — a uniform stretching, shear or spin.
    Linear { gradient: [[f64; 2]; 2], center: [f64; 2] },
}

impl Velocity {
    /// The velocity (m/s) of a particle at `p` (m).
    pub fn at(&self, p: [f64; 2]) -> [f64; 2] {
        match *self {
            Velocity::Uniform(v) => v,
            Velocity::Radial { speed, center } => {
                let (dx, dy) = (p[0] - center[0], p[1] - center[1]);
                let r = dx.hypot(dy);
                if r > 0.0 {
                    [speed * dx / r, speed * dy / r]
                } else {
                    [0.0, 0.0]
                }
            }
            Velocity::Linear { gradient: g, center } => {
                let (dx, dy) = (p[0] - center[0], p[1] - center[1]);
                [g[0][0] * dx + g[0][1] * dy, g[1][0] * dx + g[1][1] * dy]
            }
        }
    }
}

/// One `[[deposit]]`: energy added to the particles within a circle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Deposit {
    /// Centre in m.
    pub center: [f64; 2],
    /// Radius in m, > 0.
    pub radius: f64,
    /// Energy in J (axisymmetric: the whole ring masses) or J/m (planar), > 0.
    pub energy: f64,
}

/// `[output]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Output {
    pub schedule: Schedule,
    /// Field names (from [`FIELDS`]) to write, in the order given.
    pub fields: Vec<String>,
    pub pictures: Vec<Picture>,
    /// Simulated time in s between checkpoints, if any.
    pub checkpoint_every: Option<f64>,
}

/// When outputs are written.
#[derive(Clone, Debug, PartialEq)]
pub enum Schedule {
    /// Only at the end time.
    End,
    /// At these times in s, ascending, each in (0, end_time].
    Times(Vec<f64>),
    /// At every multiple of this interval in s up to the end time.
    Every(f64),
}

impl Output {
    /// The output times in s: [`Schedule::times`].
    pub fn output_times(&self, end_time: f64) -> Vec<f64> {
        self.schedule.times(end_time)
    }
}

impl Schedule {
    /// The times in s, ascending, none after `end_time`; the end time itself is among
    /// them for [`Schedule::End`] and when it is listed or a multiple of the interval
    /// (a multiple within 1e-9 of an interval counts). A multiple is `k × dt`, not a
    /// running sum, whose last bits drift: a harness that samples a run with the same
    /// interval stops it at the same times as `hefp run`, so takes the same steps.
    pub fn times(&self, end_time: f64) -> Vec<f64> {
        match self {
            Schedule::End => vec![end_time],
            Schedule::Times(t) => t.clone(),
            &Schedule::Every(dt) => {
                let n = (end_time / dt + 1e-9).floor() as usize;
                // The last multiple may fall an ulp short of the end (13 × 5e-8 <
                // 6.5e-7): it is the end, not a stop a sliver of a step before it.
                let at = |k: usize| {
                    let t = k as f64 * dt;
                    if (end_time - t).abs() <= 1e-9 * dt {
                        end_time
                    } else {
                        t.min(end_time)
                    }
                };
                (1..=n).map(at).collect()
            }
        }
    }
}

/// One picture to draw at each output.
#[derive(Clone, Debug, PartialEq)]
pub struct Picture {
    /// A name from [`FIELDS`], not `velocity` (use `speed`).
    pub field: String,
    /// Logarithmic colour scale.
    pub log: bool,
    /// A name from [`COLORMAPS`] (`viridis` when not given).
    pub colormap: String,
    /// Colour range `(lo, hi)` with `lo < hi` (`lo > 0` for a log scale); automatic when
    /// `None`.
    pub range: Option<(f64, f64)>,
    /// Velocity arrows over the picture: `(scale` in s (m of arrow per m/s)`, spacing` in
    /// m, automatic when `None`).
    pub arrows: Option<(f64, Option<f64>)>,
}

impl Scenario {
    /// Reads and checks a scenario file.
    pub fn load(path: &Path) -> Result<Scenario, ScenarioError> {
        let text = std::fs::read_to_string(path).map_err(|e| ScenarioError::unreadable(path, &e))?;
        Scenario::parse(&text, &path.display().to_string())
    }

    /// The scenario again with `[resolution] refine = n` appended to its text (after
    /// the file's last line, so that messages still name the file's own lines, and the
    /// run directory's copy of the text says how it was run). A file that has the table
    /// already is refused: the two would disagree.
    pub fn refined(&self, n: u32) -> Result<Scenario, ScenarioError> {
        if let Some(k) = self.refine {
            let at = spans::FieldPath::root().key("resolution").key("refine");
            return Err(spans::SourceMap::new(&self.file_name, &self.source).error(
                &at,
                format!("the file sets refine = {k} already, and --refine {n} would set it again: give one of them"),
            ));
        }
        let sep = if self.source.ends_with('\n') { "" } else { "\n" };
        let text = format!("{}{sep}\n[resolution]\nrefine = {n}    # added by --refine {n}\n", self.source);
        Scenario::parse(&text, &self.file_name)
    }

    /// Checks a scenario given as text; `file_name` is used in messages and, through its
    /// stem, as the default run name.
    pub fn parse(text: &str, file_name: &str) -> Result<Scenario, ScenarioError> {
        validate::parse(text, file_name)
    }

    /// The particles of the bodies as laid on their lattices, with the masses of their
    /// lattice cells and no deposits; [`Scenario::build`] hands them to the simulation.
    /// Fails like `build` for a body that makes no particle or overlapping bodies.
    pub fn particles(&self) -> Result<Particles, ScenarioError> {
        build::particles(self)
    }

    /// Makes the particles and the simulation. Errors that need the particles are found
    /// here: a body that makes no particle, bodies that overlap without
    /// `overlap = "replace"`, a deposit that catches no particle.
    pub fn build(&self) -> Result<Simulation, ScenarioError> {
        build::build(self)
    }
}
