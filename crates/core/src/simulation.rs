//! The time step, top to bottom: the one place where the order of the stages is decided.
//!
//! ```text
//! step:
//!   1. boundary images of the mirror and periodic sides        (boundary)
//!   2. neighbours: cell list, sector rule, stencil widening     (neighbours)
//!   3. Voronoi neighbours and cells, ρ = m/V and spacing, burn, EOS (cells, burn, eos)
//!      (1–3 are those the last step ended with, unless the particles were moved since)
//!   4. least-squares coefficients ψ and gradients                (stencil)
//!   5. rates at tⁿ: face interface states → dw/dt, dE/dt         (physics::continuum)
//!   6. time step from every limit                                (timestep)
//!   7. predictor to tⁿ⁺¹ (Euler; a solid's density by its volume rate), plastic
//!      relaxation and crack growth over the step; steps 3–5 again at the predictor
//!      (same stencils, new Voronoi neighbours)
//!   8. corrector: the mean of both rates (Heun, second order), relaxation and cracks,
//!      cell-centroid nudge (gas)
//!   9. sides enforced; steps 1–3 at the final positions; health check
//!  10. insertion / merging / detached points                     (cloud)
//! ```

use crate::boundary::Domain;
use crate::cells::{self, Cells, CutPoints};
use crate::cloud::{self, CloudCounts, CloudRules};
use crate::damage;
use crate::geometry::Geometry;
use crate::gravity::{self, Gravity};
use crate::material::Material;
use crate::mhd::{self, Mhd};
use crate::neighbours::{self, CellGrid, NeighbourList, SelectionRule, MAX_NEIGHBOURS};
use crate::particles::Particles;
use crate::physics::conduction::{self, Conduction};
use crate::physics::continuum::{self, Rates, Settings};
use crate::physics::exterior::Exterior;
use crate::physics::hall::{self, Hall};
use crate::physics::induction::{self, Induction};
use crate::physics::pair_flux::Viscosity;
use crate::physics::points::Points;
use crate::physics::radiation::{self, Radiation};
use crate::physics::thermoelectric::{self, Thermoelectric};
use crate::physics::viscosity::{self, ViscousStep};
use crate::resistivity::{Plasma, BOLTZMANN, ELEMENTARY_CHARGE};
use crate::stencil::Stencils;
use crate::strength::{plasticity, LocalState};
use crate::surface::VacuumPoints;
use crate::timestep::{self, Choice, Controls, Limit};
use crate::two_temperature;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::time::Instant;

/// Steps between sizings of the cells' grid ([`Simulation::prepare`]).
pub const GRID_EVERY: u64 = 20;

/// Wall time spent in each phase of the step since the simulation was made or restarted
/// (s), for the run manifest and the profiles of `docs/performance.md`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct PhaseTimes {
    /// Boundary images, candidate search, sector rule, vacuum points.
    pub neighbours: f64,
    /// Voronoi neighbours, the cells, their shared faces; densities and spacings.
    pub cells: f64,
    /// Burn fractions, EOS, strength moduli, the gas energy floor.
    pub eos: f64,
    /// Least-squares coefficients, point states and gradients.
    pub gradients: f64,
    /// Face interface states and the rates.
    pub rates: f64,
    /// Time-step choice, predictor and corrector, relaxation, cracks, sides, health;
    /// the field's resistive diffusion, heat conduction and the electron–ion exchange.
    pub integrate: f64,
    /// Merging, insertion and removal (the rebuild after them counts as neighbours
    /// and cells).
    pub upkeep: f64,
}

impl PhaseTimes {
    pub fn total(&self) -> f64 {
        self.neighbours + self.cells + self.eos + self.gradients + self.rates + self.integrate + self.upkeep
    }

    /// The times of `self` and `other` added phase by phase.
    pub fn plus(&self, other: &PhaseTimes) -> PhaseTimes {
        PhaseTimes {
            neighbours: self.neighbours + other.neighbours,
            cells: self.cells + other.cells,
            eos: self.eos + other.eos,
            gradients: self.gradients + other.gradients,
            rates: self.rates + other.rates,
            integrate: self.integrate + other.integrate,
            upkeep: self.upkeep + other.upkeep,
        }
    }
}

/// Adds the time since `start` to `slot`.
fn lap(slot: &mut f64, start: Instant) {
    *slot += start.elapsed().as_secs_f64();
}

/// Numerical parameters; every one has a default that the verification suite uses.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Numerics {
    /// Courant number C of Δt ≤ C h/(c + w).
    pub cfl: f64,
    /// Largest relative volume change of a particle in one step.
    pub max_volume_change: f64,
    /// Largest growth of Δt from one step to the next.
    pub dt_growth: f64,
    /// A step below this fraction of the elapsed time (or of the first step) has collapsed.
    pub dt_floor: f64,
    /// Candidates are searched within this many spacings.
    pub search_factor: f64,
    /// Every candidate within this many spacings joins the stencil.
    pub stencil_factor: f64,
    /// Smallest stencil (more than eight, spec §1.2).
    pub min_neighbours: usize,
    /// Linear coefficient c_L of the pair viscosity.
    pub viscosity_linear: f64,
    /// Quadratic coefficient c_Q of the pair viscosity.
    pub viscosity_quadratic: f64,
    /// Midpoint reconstruction with limited gradients (false: first order).
    pub second_order: bool,
    pub cloud: CloudRules,
    /// What a gas whose energy falls below its EOS's floor (where its pressure vanishes)
    /// does: stop the run with a diagnosis, or be lifted back to the floor, the energy
    /// added counted in [`Simulation::floor_energy`] (the time step's energy limit is then
    /// off: the floor does its work).
    pub gas_energy_floor: FloorRule,
    /// The particles are put in Morton order ([`crate::order`]) every this many steps
    /// (0: never), so that neighbours stay near in memory as they move.
    pub reorder_every: u64,
    /// A solid surface particle's vacuum point is moved until its cell holds its own
    /// volume ([`crate::surface`]); the cells are then cut again (off: the mirror of
    /// the row beneath alone).
    pub match_surface_volumes: bool,
}

/// See [`Numerics::gas_energy_floor`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum FloorRule {
    #[default]
    Stop,
    /// Detonation products spreading into vacuum past a metal edge (a shaped charge's
    /// liner rim, an expanding case) cool faster than their isentrope at the corner
    /// and would stop the run; the lifted energy is reported beside the totals.
    Clamp,
}

impl Default for Numerics {
    fn default() -> Self {
        Numerics {
            cfl: 0.3,
            max_volume_change: 0.1,
            dt_growth: 1.1,
            dt_floor: 1e-9,
            search_factor: 3.0,
            stencil_factor: 2.05,
            min_neighbours: 9,
            viscosity_linear: 1.0,
            viscosity_quadratic: 1.0,
            second_order: true,
            cloud: CloudRules::default(),
            gas_energy_floor: FloorRule::Stop,
            reorder_every: 20,
            match_surface_volumes: false,
        }
    }
}

impl Numerics {
    pub fn validate(&self) -> Result<(), String> {
        let positive = [
            ("cfl", self.cfl),
            ("max_volume_change", self.max_volume_change),
            ("search_factor", self.search_factor),
            ("stencil_factor", self.stencil_factor),
        ];
        for (name, v) in positive {
            if !(v > 0.0 && v.is_finite()) {
                return Err(format!("{name} must be a positive number, got {v}"));
            }
        }
        if self.cfl > 1.0 {
            return Err(format!("cfl must be at most 1, got {}", self.cfl));
        }
        if self.dt_growth < 1.0 {
            return Err(format!("dt_growth must be at least 1, got {}", self.dt_growth));
        }
        if self.min_neighbours < 9 || self.min_neighbours > MAX_NEIGHBOURS {
            return Err(format!("min_neighbours must lie in 9..={MAX_NEIGHBOURS}, got {}", self.min_neighbours));
        }
        if self.stencil_factor > self.search_factor {
            return Err("stencil_factor must not exceed search_factor".into());
        }
        if self.viscosity_linear < 0.0 || self.viscosity_quadratic < 0.0 {
            return Err("viscosity coefficients must not be negative".into());
        }
        Ok(())
    }
}

/// What a step did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepReport {
    pub step: u64,
    pub time: f64,
    pub dt: Choice,
    /// The particle whose own limit set the step, as it was at the step's start:
    /// its id, material index and position (m).
    pub limiting: Option<(u64, u16, [f64; 2])>,
}

/// A run that went wrong, with what is needed to find out why.
#[derive(Clone, Debug, PartialEq)]
pub enum SimError {
    Unstable {
        step: u64,
        time: f64,
        particle_id: u64,
        material: String,
        x: f64,
        y: f64,
        quantity: &'static str,
        value: f64,
        limit: &'static str,
    },
    StepCollapsed {
        step: u64,
        time: f64,
        dt: f64,
        limit: &'static str,
        particle_id: Option<u64>,
        x: f64,
        y: f64,
    },
    /// An implicit solve did not converge.
    Solver {
        step: u64,
        time: f64,
        what: &'static str,
        iterations: usize,
        residual: f64,
    },
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimError::Unstable { step, time, particle_id, material, x, y, quantity, value, limit } => write!(
                f,
                "unstable at step {step}, t = {time:.6e} s: particle {particle_id} ({material}) at ({x:.6e}, {y:.6e}) m has {quantity} = {value:e}; the time step was limited by {limit}"
            ),
            SimError::StepCollapsed { step, time, dt, limit, particle_id, x, y } => {
                write!(f, "time step collapsed at step {step}, t = {time:.6e} s: dt = {dt:e} s, limited by {limit}")?;
                if let Some(id) = particle_id {
                    write!(f, " at particle {id} ({x:.6e}, {y:.6e}) m")?;
                }
                Ok(())
            }
            SimError::Solver { step, time, what, iterations, residual } => write!(
                f,
                "{what} did not converge at step {step}, t = {time:.6e} s: relative residual {residual:e} after {iterations} iterations"
            ),
        }
    }
}

impl std::error::Error for SimError {}

/// Everything a run needs to go on exactly as if it had not stopped: the state and the
/// counters. (The scratch space is rebuilt from the positions at every step.)
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Checkpoint {
    pub geometry: Geometry,
    pub domain: Domain,
    pub materials: Vec<Material>,
    pub numerics: Numerics,
    pub particles: Particles,
    pub time: f64,
    pub step: u64,
    pub last_dt: Option<Choice>,
    pub cloud_counts: CloudCounts,
    #[serde(default)]
    pub floor_energy: f64,
    #[serde(default)]
    pub gravity: Option<Gravity>,
    #[serde(default)]
    pub mhd: Option<Mhd>,
    #[serde(default)]
    pub driven_energy: f64,
    #[serde(default)]
    pub radiated_energy: f64,
    /// The side of the cells' grid squares (m; 0 in checkpoints written before it: set
    /// anew at the next step).
    #[serde(default)]
    pub cut_grid_size: f64,
}

/// Scratch space reused from step to step (no allocation per particle per step).
#[derive(Clone, Debug, Default)]
struct Workspace {
    grid: CellGrid,
    /// The grid of every point the cells are cut among.
    cut_grid: CellGrid,
    list: NeighbourList,
    stencils: Stencils,
    cells: Cells,
    points: Points,
    vacuum: VacuumPoints,
    /// Every point the cells are cut among: `points`, then the vacuum points.
    cut_x: Vec<f64>,
    cut_y: Vec<f64>,
    rates0: Rates,
    rates1: Rates,
    radius: Vec<f64>,
    saved: Particles,
    /// The predicted velocities (m/s), all the corrector takes from the predicted state.
    predicted_vx: Vec<f64>,
    predicted_vy: Vec<f64>,
    /// Positions and spacings the neighbours and cells were last built for.
    built: (Vec<f64>, Vec<f64>, Vec<f64>),
    settings_min_pressure: Vec<f64>,
    /// Whether each particle is a gas (its internal energy must stay above its floor).
    gas: Vec<bool>,
    /// Specific internal energy above the floor of each particle's EOS (J/kg).
    headroom: Vec<f64>,
    /// Gravity's sums, and its acceleration (m/s²) and potential (J/kg) at each particle.
    field: gravity::Field,
    /// The whole cloud, gathered from the ranks of a distributed run.
    whole: crate::team::Whole,
    gx: Vec<f64>,
    gy: Vec<f64>,
    phi: Vec<f64>,
    /// The field's resistive diffusion: its solver, and each particle's resistivity
    /// (Ω m) and Joule heat (J; J/m planar) over the step.
    induction: Induction,
    eta: Vec<f64>,
    heat: Vec<f64>,
    /// Each particle's mean rate of the drive's work over the step (W; W/m planar).
    driven: Vec<f64>,
    /// Two temperatures: each particle's density (kg/m³) and `p/(ρ e)` (γ − 1 of an
    /// ideal gas) at the step's start, for the electrons' adiabatic compression.
    rho_start: Vec<f64>,
    adiabatic_start: Vec<f64>,
    /// The battery and the thermoelectric terms: n_e (m⁻³) and T_e (K) at every point,
    /// each particle's magnetic energy (J/kg) before the battery, and the
    /// thermoelectric terms' workspace, the electrons' heat capacity (J/K; J/(K m)
    /// planar) and their gain (J; J/m planar).
    electron_ne: Vec<f64>,
    electron_te: Vec<f64>,
    battery_emag: Vec<f64>,
    thermoelectric: Thermoelectric,
    hall: Hall,
    electron_capacity: Vec<f64>,
    electron_gain: Vec<f64>,
    /// Which free faces see the magnetic drive (the outside's, not a hole's).
    exterior: Exterior,
    /// Heat conduction: its solver, and each particle's conductivity (W/(m K)),
    /// temperature (K) and heat capacity (J/K; J/(K m) planar).
    conduction: Conduction,
    conducting: Vec<bool>,
    kappa: Vec<f64>,
    conducted: Vec<f64>,
    capacity: Vec<f64>,
    /// The carrier's specific heat (J/(kg K)) of each particle, 0 where it has none.
    specific: Vec<f64>,
    /// The ions' viscosity: its solver, and each particle's viscosity (Pa s).
    viscosity: ViscousStep,
    mu: Vec<f64>,
    /// Radiation transport: its solver, each particle's radiation energy density
    /// (J/m³), and its Rosseland and Planck lengths (m).
    radiation: Radiation,
    radiation_density: Vec<f64>,
    rosseland: Vec<f64>,
    planck: Vec<f64>,
}

/// The cloud, cells and stencils of the step's end, for the explicit field terms.
macro_rules! end_of_step {
    ($w:expr, $axisymmetric:expr) => {
        crate::physics::points::EndOfStep {
            points: &$w.points,
            cells: &$w.cells,
            list: &$w.list,
            stencils: &$w.stencils,
            taking_part: &$w.gas,
            axisymmetric: $axisymmetric,
        }
    };
}

#[derive(Clone, Debug)]
pub struct Simulation {
    pub geometry: Geometry,
    pub domain: Domain,
    pub materials: Vec<Material>,
    pub numerics: Numerics,
    pub particles: Particles,
    pub time: f64,
    pub step: u64,
    pub last_dt: Option<Choice>,
    pub cloud_counts: CloudCounts,
    /// Energy added by lifting gases to their energy floor (J, since the start; see
    /// [`Numerics::gas_energy_floor`]).
    pub floor_energy: f64,
    /// Gravity (spec §4), if any.
    pub gravity: Option<Gravity>,
    /// Magnetohydrodynamics (spec §5), if any.
    pub mhd: Option<Mhd>,
    /// Energy the magnetic drive has delivered through the free surfaces (J, J/m
    /// planar, since the start): the Poynting flux into the plasma, less the heat the
    /// walls took and the radiation that left.
    pub driven_energy: f64,
    /// Energy the radiation carried out through the free surfaces (J, J/m planar, since
    /// the start; [`crate::physics::radiation`]).
    pub radiated_energy: f64,
    /// Stencils that needed widening or the pseudo-inverse in the last step.
    pub degenerate_stencils: usize,
    /// Sub-steps the thermoelectric terms took in the last step (not part of the state).
    pub thermoelectric_substeps: usize,
    /// The sub-steps the Hall term took in the last step.
    pub hall_substeps: usize,
    /// The radiation solve's iterations in the last step.
    pub radiation_iterations: usize,
    /// The side of the squares of the grid the cells are cut from (m), renewed every
    /// [`GRID_EVERY`] steps ([`cells::grid_size`]), when the grid is `shared_grid`.
    pub cut_grid_size: f64,
    /// Whether the cells' grid is a lattice shared by every rank of a distributed run
    /// (set by its driver), rather than laid over this simulation's own points. The
    /// cells agree to round-off either way; with the lattice, they agree to the bit
    /// among any number of ranks (one included: `mpirun -n 1`).
    pub shared_grid: bool,
    /// The parents' places in the cloud's order `(order, id)` of the halves the last
    /// step's splits appended, in the order they were appended (a distributed run
    /// numbers its ranks' new particles from them).
    pub born: Vec<(u64, u64)>,
    /// Wall time per phase (not part of the state: a restart starts it from zero).
    pub times: PhaseTimes,
    work: Workspace,
}

impl Simulation {
    /// A simulation of the given particles. Their masses are set from the densities
    /// they were given and the volumes of their cells, so the initial density field is
    /// exactly the one asked for, on any layout.
    pub fn new(
        geometry: Geometry,
        domain: Domain,
        materials: Vec<Material>,
        numerics: Numerics,
        particles: Particles,
    ) -> Self {
        let mut sim = Simulation {
            geometry,
            domain,
            materials,
            numerics,
            particles,
            time: 0.0,
            step: 0,
            last_dt: None,
            cloud_counts: CloudCounts::default(),
            floor_energy: 0.0,
            gravity: None,
            mhd: None,
            driven_energy: 0.0,
            radiated_energy: 0.0,
            degenerate_stencils: 0,
            thermoelectric_substeps: 0,
            hall_substeps: 0,
            radiation_iterations: 0,
            cut_grid_size: 0.0,
            shared_grid: false,
            born: Vec::new(),
            times: PhaseTimes::default(),
            work: Workspace::default(),
        };
        if !sim.particles.is_empty() {
            let wanted = sim.particles.rho.clone();
            sim.build_neighbours();
            sim.update_cells();
            let w = &sim.work;
            let p = &mut sim.particles;
            for i in 0..p.len() {
                p.rho[i] = wanted[i];
                p.mass[i] = wanted[i] * w.cells.volume[i];
                p.h[i] = w.cells.area[i].sqrt();
                p.h0[i] = p.h[i];
                // The field asked for, as the flux through the cell it will be read from.
                p.flux[i] = p.bphi[i] * w.cells.area[i];
                p.emag[i] = mhd::pressure(p.bphi[i]) / p.rho[i];
            }
        }
        sim.update_eos();
        sim
    }

    /// The state to write to a checkpoint.
    pub fn checkpoint(&self) -> Checkpoint {
        Checkpoint {
            geometry: self.geometry,
            domain: self.domain.clone(),
            materials: self.materials.clone(),
            numerics: self.numerics.clone(),
            particles: self.particles.clone(),
            time: self.time,
            step: self.step,
            last_dt: self.last_dt,
            cloud_counts: self.cloud_counts,
            floor_energy: self.floor_energy,
            gravity: self.gravity,
            mhd: self.mhd.clone(),
            driven_energy: self.driven_energy,
            radiated_energy: self.radiated_energy,
            cut_grid_size: self.cut_grid_size,
        }
    }

    /// A simulation that continues from a checkpoint bit for bit.
    pub fn restart(mut c: Checkpoint) -> Self {
        let n = c.particles.len();
        // Written before the particles carried their charge: the plasma's, as it was.
        let uncharged = c.particles.charge.len() < n;
        c.particles.fill_rest_state();
        let mut sim = Simulation {
            geometry: c.geometry,
            domain: c.domain,
            materials: c.materials,
            numerics: c.numerics,
            particles: c.particles,
            time: c.time,
            step: c.step,
            last_dt: c.last_dt,
            cloud_counts: c.cloud_counts,
            floor_energy: c.floor_energy,
            gravity: c.gravity,
            mhd: c.mhd,
            driven_energy: c.driven_energy,
            radiated_energy: c.radiated_energy,
            degenerate_stencils: 0,
            thermoelectric_substeps: 0,
            hall_substeps: 0,
            radiation_iterations: 0,
            cut_grid_size: c.cut_grid_size,
            shared_grid: false,
            born: Vec::new(),
            times: PhaseTimes::default(),
            work: Workspace::default(),
        };
        if uncharged {
            sim.charge_plasma();
        }
        sim
    }

    /// Pressure, temperature and shear modulus of every particle from its density,
    /// energy and plastic strain; the sound speed is the longitudinal one,
    /// `c² = c_b² + 4μ/(3ρ)`, in a solid, and the fast magnetosonic one,
    /// `c² = c_b² + B²/(μ0 ρ)`, in a magnetised gas.
    pub fn update_eos(&mut self) {
        let p = &mut self.particles;
        let mats = &self.materials;
        let rest = (&p.rest_rho, &p.rest_p, &p.rest_gamma);
        (&mut p.p, &mut p.c, &mut p.shear, &mut p.temperature, &p.rho, &p.e, &p.eps_p, &p.crack, &p.material)
            .into_par_iter()
            .zip((&p.burn, &p.bphi))
            .zip(rest)
            .for_each(|(((p, c, shear, temperature, &rho, &e, &eps_p, &crack, &m), (&burn, &b)), (&r0, &p0, &g0))| {
                let mat = &mats[m as usize];
                let eos = mat.eos.with_rest_state(r0, p0, g0);
                // The EOS and the strength read the solid between the cracks.
                let (rho_s, f) = mat.cracked(rho, crack);
                // Failed rock is rubble: its own pressure, not only its faces', stops at
                // its tension cut-off, or the Riemann states of its faces would meet
                // the −27 GPa that an impactor's fragments reach at a quarter of ρ0.
                *p = (mat.burnt(burn) * eos.pressure(rho_s, e)).max(mat.tension_cutoff());
                *temperature = mat.temperature(e);
                let cb = eos.sound_speed(rho_s, e);
                *shear = if mat.strength.is_none() {
                    0.0
                } else {
                    let eta = eos.reference_density().map_or(1.0, |rho0| rho_s / rho0);
                    f * mat.strength.shear_modulus(&LocalState {
                        eta,
                        pressure: *p,
                        temperature: *temperature,
                        plastic_strain: eps_p,
                    })
                };
                *c = (cb * cb + 4.0 * *shear / (3.0 * rho) + mhd::alfven_speed_squared(b, rho)).sqrt();
            });
    }

    fn rule(&self) -> SelectionRule {
        SelectionRule {
            search_factor: self.numerics.search_factor,
            stencil_factor: self.numerics.stencil_factor,
            min_neighbours: self.numerics.min_neighbours,
        }
    }

    /// Stages 1–2: images and neighbour lists at the current positions.
    fn build_neighbours(&mut self) {
        let start = Instant::now();
        let rule = self.rule();
        let w = &mut self.work;
        let p = &self.particles;
        w.radius.clear();
        w.radius.extend(p.h.iter().map(|h| rule.search_factor * h));
        self.domain.build_images(&p.x, &p.y, &w.radius, &mut w.points.images);
        w.points.set_positions(p);
        neighbours::select(&mut w.grid, &w.points.x, &w.points.y, &p.h, &rule, &mut w.list);
        w.vacuum.find(&w.list, &w.points.x, &w.points.y);
        w.gas.clear();
        w.gas.extend(p.material.iter().map(|&m| self.materials[m as usize].is_gas()));
        lap(&mut self.times.neighbours, start);
    }

    /// Stage 3 (without the EOS): cells at the current positions; the spacing, and the
    /// density of a gas (a solid's density follows its volume rate, see [`advance`]).
    fn update_cells(&mut self) {
        self.build_cells();
        self.from_cells(true);
    }

    /// A gas's density `m/V` from the cells, and the spacings `√A` if `spacing`. In
    /// MHD, a gas's field `Φ/a` and specific magnetic energy `B² V/(2μ0 m)` from its new
    /// cell ([`crate::mhd`]).
    fn from_cells(&mut self, spacing: bool) {
        let start = Instant::now();
        let w = &self.work;
        let p = &mut self.particles;
        let cells = &w.cells;
        let gas = &w.gas;
        let magnetic = self.mhd.is_some();
        (&mut p.rho, &mut p.h, &p.mass).into_par_iter().enumerate().for_each(|(i, (rho, h, &m))| {
            if gas[i] {
                *rho = m / cells.volume[i];
            }
            if spacing {
                *h = cells.area[i].sqrt();
            }
        });
        if magnetic {
            (&mut p.bphi, &mut p.emag, &p.flux, &p.mass).into_par_iter().enumerate().for_each(
                |(i, (b, emag, &flux, &m))| {
                    if gas[i] && flux != 0.0 {
                        *b = flux / cells.area[i];
                        *emag = mhd::pressure(*b) * cells.volume[i] / m;
                    }
                },
            );
        }
        lap(&mut self.times.cells, start);
    }

    /// Whether the neighbours and cells in the workspace are those of the particles'
    /// positions and spacings (as the end of the last step left them).
    fn cells_current(&self) -> bool {
        let (p, b) = (&self.particles, &self.work.built);
        p.x == b.0 && p.y == b.1 && p.h == b.2
    }

    /// Neighbours and cells at the end of a step, for what is read between steps and
    /// for the next step's start; remembered with the positions and spacings they are
    /// for. The spacings stay those of the predictor's cells until the next step takes
    /// them from these (a restart, whose workspace is empty, then searches with the
    /// same radii as the uninterrupted run).
    fn end_of_step_cells(&mut self, team: &mut dyn crate::team::Team) {
        self.rebuild();
        // What the implicit steps after the step read of the drive's exterior (the next
        // step's start finds it afresh).
        if self.mhd.as_ref().is_some_and(|m| m.resistivity.is_some() || m.radiation.is_some()) {
            self.find_exterior(team);
        }
        self.from_cells(false);
    }

    /// Images, neighbours and cells at the current positions, remembered with the
    /// positions and spacings they were built for (what [`Simulation::fragments`] reads,
    /// for a simulation made from a checkpoint).
    pub fn rebuild(&mut self) {
        self.build_neighbours();
        self.build_cells();
        let (p, b) = (&self.particles, &mut self.work.built);
        b.0.clone_from(&p.x);
        b.1.clone_from(&p.y);
        b.2.clone_from(&p.h);
    }

    /// The cells at the current positions, the particles untouched.
    fn build_cells(&mut self) {
        let start = Instant::now();
        let w = &mut self.work;
        let p = &self.particles;
        w.points.update_positions(p);
        w.cut_x.clone_from(&w.points.x);
        w.cut_y.clone_from(&w.points.y);
        // The Voronoi neighbours of the current positions, so that the cells agree on
        // every shared face at every stage (the points move within a step).
        let (lattice, rz) = (self.shared_grid.then_some(self.cut_grid_size), self.geometry.is_axisymmetric());
        let cut = |w: &mut Workspace| {
            let solid = w.points.len();
            w.cut_x.truncate(solid);
            w.cut_y.truncate(solid);
            w.vacuum.append_positions(&p.x, &p.y, &w.points.images, &mut w.cut_x, &mut w.cut_y);
            let pts = CutPoints { x: &w.cut_x, y: &w.cut_y, solid };
            w.cells.build(&mut w.cut_grid, &mut w.list, pts, &p.h, lattice, rz);
        };
        cut(w);
        let gas = &w.gas;
        let own = |i: usize| (!gas[i]).then(|| p.mass[i] / p.rho[i]);
        if self.numerics.match_surface_volumes && w.vacuum.match_volumes(&w.cells, own) {
            cut(w);
        }
        lap(&mut self.times.cells, start);
    }

    /// With a drive, which free faces see the vacuum outside the bodies
    /// ([`crate::physics::exterior`]), from the whole cloud (of every rank of `team`)
    /// at the current positions and spacings.
    fn find_exterior(&mut self, team: &mut dyn crate::team::Team) {
        if !self.mhd.as_ref().is_some_and(|m| m.current.is_some() || m.field.is_some()) {
            return;
        }
        let start = Instant::now();
        let (w, p) = (&mut self.work, &self.particles);
        if team.gather_whole(p, &mut w.whole) {
            w.exterior.find(&w.whole.x, &w.whole.y, &w.whole.h, &self.domain);
        } else {
            w.exterior.find(&p.x, &p.y, &p.h, &self.domain);
        }
        lap(&mut self.times.cells, start);
    }

    /// Stages 3–5: cells, burn at time `t`, EOS, stencils, gradients and rates of the
    /// current state (the whole cloud's, of every rank of `team`, where a sum needs it).
    fn evaluate(&mut self, second: bool, t: f64, team: &mut dyn crate::team::Team) {
        if second {
            self.build_cells();
        }
        self.find_exterior(team);
        self.from_cells(true);
        let start = Instant::now();
        burn(&mut self.particles, &self.materials, t);
        self.update_eos();
        lap(&mut self.times.eos, start);
        let start = Instant::now();
        let w = &mut self.work;
        let p = &self.particles;
        w.settings_min_pressure.clear();
        w.settings_min_pressure.extend(p.material.iter().map(|&m| self.materials[m as usize].min_pressure()));
        w.stencils.build(&w.list, &w.points.x, &w.points.y);
        self.degenerate_stencils = w.stencils.degenerate.iter().zip(&p.halo).filter(|&(&d, &halo)| d && !halo).count();
        w.points.update_states(p, &self.materials);
        match &self.gravity {
            Some(gravity) => {
                // Self-gravity's sources are the whole cloud: on several ranks, every
                // rank's own particles.
                let spread = matches!(gravity, Gravity::SelfGravity { .. }) && team.gather_whole(p, &mut w.whole);
                if spread {
                    let at = (&p.x[..], &p.y[..]);
                    w.field.evaluate_at(gravity, &w.whole, at, &mut w.gx, &mut w.gy, &mut w.phi);
                } else {
                    w.field.evaluate(gravity, &p.x, &p.y, &p.mass, &p.h, &mut w.gx, &mut w.gy, &mut w.phi);
                }
                w.points.set_gravity(&w.gx, &w.gy);
            }
            None => w.points.set_gravity(&[], &[]),
        }
        continuum::gradients(&w.list, &w.stencils, &mut w.points);
        continuum::contact_normals(&w.list, &mut w.points);
        lap(&mut self.times.gradients, start);
        let start = Instant::now();
        let set = Settings {
            axisymmetric: self.geometry.is_axisymmetric(),
            viscosity: Viscosity {
                linear: self.numerics.viscosity_linear,
                quadratic: self.numerics.viscosity_quadratic,
            },
            second_order: self.numerics.second_order,
            min_pressure: &w.settings_min_pressure,
            mass: &p.mass,
            shear: &p.shear,
            sqq: &p.sqq,
            bphi: &p.bphi,
            surface: self.mhd.as_ref().map(|m| m.surface(t)).unwrap_or_default(),
            exterior: &w.exterior,
        };
        let out = if second { &mut w.rates1 } else { &mut w.rates0 };
        continuum::rates(&w.cells, &w.points, &set, out);
        if self.gravity.is_some() {
            // The body force and its work on the total energy (the internal energy
            // does not see it).
            (&mut out.ax, &mut out.ay, &mut out.de_total).into_par_iter().enumerate().for_each(|(i, (ax, ay, de))| {
                *ax += w.gx[i];
                *ay += w.gy[i];
                *de += w.gx[i] * p.vx[i] + w.gy[i] * p.vy[i];
            });
        }
        lap(&mut self.times.rates, start);
    }

    /// Gravitational potential energy of the particles where they are now (J; zero
    /// without gravity), [`gravity::potential_energy`].
    pub fn gravitational_energy(&self) -> f64 {
        let p = &self.particles;
        self.gravity.map_or(0.0, |g| gravity::potential_energy(&g, &p.x, &p.y, &p.mass, &p.h))
    }

    /// Mass, momentum and energy of the particles, gravitational energy and the
    /// magnetic drive's delivered energy included.
    pub fn totals(&self) -> crate::diagnostics::Totals {
        crate::diagnostics::Totals {
            gravitational: self.gravitational_energy(),
            driven: self.driven_energy,
            radiated: self.radiated_energy,
            ..crate::diagnostics::Totals::of(&self.particles)
        }
    }

    /// Advances by one step, landing exactly on `t_stop` if it comes first; every
    /// `reorder_every` steps the particles are first put in Morton order.
    pub fn step(&mut self, t_stop: f64) -> Result<StepReport, SimError> {
        self.prepare(&mut crate::team::Alone);
        self.step_with(t_stop, &mut crate::team::Alone)
    }

    /// What a step starts with now and then, over the whole cloud (of every rank of
    /// `team`): every `reorder_every` steps (not the first) the particles are put in
    /// Morton order, and with a [`Simulation::shared_grid`] the cells' grid is sized
    /// from the whole cloud's spacings every [`GRID_EVERY`] steps. Returns whether the
    /// particles were reordered.
    pub fn prepare(&mut self, team: &mut dyn crate::team::Team) -> bool {
        let p = &self.particles;
        let every = self.numerics.reorder_every;
        let reorder = every > 0 && self.step > 0 && self.step % every == 0;
        let regrid = self.shared_grid && (self.step % GRID_EVERY == 0 || self.cut_grid_size <= 0.0);
        if !(reorder || regrid) {
            return false;
        }
        let bounds = team.bounds(crate::order::bounds(&p.x, &p.y, |i| !p.halo[i]));
        if reorder {
            self.reorder(bounds);
        }
        if regrid {
            let p = &self.particles;
            let mut counts = cells::binades(&p.h, |i| !p.halo[i]);
            team.sum(&mut counts);
            self.cut_grid_size = cells::grid_size(&counts, bounds);
        }
        reorder
    }

    /// Puts the particles in Morton order over the box `[x0, y0, x1, y1]` (m; the
    /// whole cloud's, in a distributed run every rank's), each particle's place
    /// remembered in [`Particles::order`].
    fn reorder(&mut self, bounds: [f64; 4]) {
        let p = &mut self.particles;
        let mut keys = std::mem::take(&mut p.order);
        crate::order::morton_keys(&p.x, &p.y, bounds, &mut keys);
        p.order = keys;
        let order = crate::order::sorted_order(&p.order, &p.id);
        p.permute(&order);
        // The electrons' start-of-step state (two temperatures) moves with them.
        for v in [&mut self.work.rho_start, &mut self.work.adiabatic_start] {
            if !v.is_empty() {
                *v = order.iter().map(|&k| v[k as usize]).collect();
            }
        }
    }

    /// One step, its length agreed with the other ranks of `team` (a distributed run;
    /// [`crate::team::Alone`] on one machine).
    pub fn step_with(&mut self, t_stop: f64, team: &mut dyn crate::team::Team) -> Result<StepReport, SimError> {
        if !self.cells_current() {
            self.rebuild();
        }
        self.evaluate(false, self.time, team);
        let start = Instant::now();
        let ctl = Controls {
            cfl: self.numerics.cfl,
            viscosity_linear: self.numerics.viscosity_linear,
            max_volume_change: self.numerics.max_volume_change,
            growth: self.numerics.dt_growth,
        };
        let until = t_stop - self.time;
        let p = &self.particles;
        let side = timestep::side_limit(&self.domain, &p.x, &p.y, &p.vx, &p.vy, &p.h, &p.halo);
        let mats = &self.materials;
        self.work.headroom.clear();
        // Lifted to its floor, a gas has no headroom left and would stop the clock: the
        // floor itself stands in for the energy limit then.
        let clamp = self.numerics.gas_energy_floor == FloorRule::Clamp;
        self.work.headroom.extend((0..p.len()).map(|i| {
            if clamp {
                f64::INFINITY
            } else {
                p.e[i] - mats[p.material[i] as usize].eos.energy_floor(p.rho[i])
            }
        }));
        let shortest = timestep::choose(
            &self.particles.h,
            &self.particles.c,
            &self.work.headroom,
            &self.work.gas,
            &self.particles.halo,
            &self.work.rates0,
            &ctl,
            side,
        );
        let shortest = team.agree_step(shortest, &self.particles);
        let mut choice = timestep::settle(shortest, ctl.growth, self.last_dt.map(|c| c.dt), until);
        if let Some(m) = &self.mhd {
            let (p, w, mats) = (&self.particles, &self.work, &self.materials);
            let q = Viscosity { linear: self.numerics.viscosity_linear, quadratic: self.numerics.viscosity_quadratic };
            let speed = |i: usize, t: f64| {
                let side = crate::physics::pair_flux::Side {
                    p: p.p[i] + mhd::pressure(p.bphi[i]),
                    u: 0.0,
                    rho: p.rho[i],
                    c: p.c[i],
                    s: mats[p.material[i] as usize].eos.shock_slope(),
                };
                crate::physics::pair_flux::piston(side, m.surface(t).at(w.rates0.exposed[i]), q).1
            };
            let exposed = &w.rates0.exposed;
            let local = timestep::drive_limit(&ctl, choice.dt, self.time, &p.h, &p.c, exposed, &p.halo, speed).map_or(
                Choice { dt: f64::INFINITY, limit: Limit::Drive, particle: None },
                |(dt, i)| Choice { dt, limit: Limit::Drive, particle: Some(i) },
            );
            // Each rank's limit is the bisection's step for its own particles; the
            // least of them is the step for all (the bisection's test holds for every
            // rank at a step exactly when it holds for the whole cloud).
            let drive = team.agree_step(local, p);
            if drive.dt.is_finite() {
                choice = timestep::land(drive, until);
            }
        }
        self.check_step(choice)?;
        let limiting = choice.particle.map(|i| {
            let p = &self.particles;
            (p.id[i], p.material[i], [p.x[i], p.y[i]])
        });
        self.remember_electron_state();
        self.work.saved.clone_from(&self.particles);
        let (mut retries, mut start) = (0, start);
        let dt = loop {
            let dt = choice.dt;
            // Predictor.
            let w = &self.work;
            advance(&mut self.particles, &w.saved, (&w.saved.vx, &w.saved.vy), &[&w.rates0], &w.gas, dt);
            relax_stress(&mut self.particles, &w.saved, &self.materials, dt);
            grow_cracks(&mut self.particles, &w.saved, &self.materials, dt);
            // A particle at the axis or a wall may step across it (see `timestep`).
            let p = &mut self.particles;
            self.domain.reflect(&mut p.x, &mut p.y, &mut p.vx, &mut p.vy);
            lap(&mut self.times.integrate, start);
            self.evaluate(true, self.time + dt, team);
            start = Instant::now();
            // The step's Courant number at its predicted end (see `timestep`).
            let p = &self.particles;
            let overshoot = retries < timestep::RETRIES
                && timestep::courant_overshoot(dt, &p.h, &p.c, &p.halo, &self.work.rates1, self.numerics.cfl);
            if team.any_rank(overshoot) {
                retries += 1;
                choice = Choice { dt: 0.25 * dt, limit: Limit::Retried, particle: choice.particle };
                self.particles.clone_from(&self.work.saved);
                continue;
            }
            // Corrector: Heun's mean of the two rates, from the saved start.
            let w = &mut self.work;
            w.predicted_vx.clone_from(&self.particles.vx);
            w.predicted_vy.clone_from(&self.particles.vy);
            self.particles.clone_from(&w.saved);
            let ends = (&w.predicted_vx[..], &w.predicted_vy[..]);
            advance(&mut self.particles, &w.saved, ends, &[&w.rates0, &w.rates1], &w.gas, dt);
            relax_stress(&mut self.particles, &w.saved, &self.materials, dt);
            grow_cracks(&mut self.particles, &w.saved, &self.materials, dt);
            lap(&mut self.times.integrate, start);
            let crushed = retries < timestep::RETRIES && self.crushed_solid();
            if !team.any_rank(crushed) {
                break dt;
            }
            retries += 1;
            choice = Choice { dt: 0.25 * dt, limit: Limit::Retried, particle: choice.particle };
            self.particles.clone_from(&self.work.saved);
            start = Instant::now();
        };
        let start = Instant::now();
        if self.mhd.is_some() {
            // Exactly: the same sum at any thread count and any ranks.
            let w = &mut self.work;
            w.driven.clear();
            w.driven.extend(w.rates0.driven.iter().zip(&w.rates1.driven).map(|(a, b)| 0.5 * (a + b)));
            self.driven_energy += dt * team.cloud_sum(&self.particles, &w.driven);
        }
        regularise(&mut self.particles, &self.work.cells, &self.work.gas);

        // The sides, then fresh images, neighbours and cells at the final positions.
        let p = &mut self.particles;
        self.domain.reflect(&mut p.x, &mut p.y, &mut p.vx, &mut p.vy);
        self.domain.keep_off_sides(&mut p.x, &mut p.y, &mut p.vx, &mut p.vy, &p.h);
        self.domain.enforce(&mut p.x, &mut p.y, &mut p.vx, &mut p.vy);
        team.renew_halo(&mut self.particles, self.numerics.search_factor);
        lap(&mut self.times.integrate, start);
        self.end_of_step_cells(team);
        let start = Instant::now();
        self.compress_electrons();
        self.diffuse_field(dt, self.time + dt)?;
        self.viscous(dt)?;
        self.conduct_heat(dt)?;
        self.radiate(dt)?;
        // Strang: the exchange between two halves of the ionisation.
        self.ionise(0.5 * dt);
        self.relax_electrons(dt);
        self.ionise(0.5 * dt);
        self.electron_terms(dt);
        lap(&mut self.times.integrate, start);
        let start = Instant::now();
        burn(&mut self.particles, &self.materials, self.time + dt);
        if self.numerics.gas_energy_floor == FloorRule::Clamp {
            self.lift_to_floor();
        }
        self.update_eos();
        lap(&mut self.times.eos, start);
        let start = Instant::now();
        self.time = if choice.limit == Limit::Output { t_stop } else { self.time + dt };
        self.step += 1;
        self.last_dt = Some(choice);
        self.check_health(choice)?;
        lap(&mut self.times.integrate, start);
        let start = Instant::now();
        let before = self.particles.len();
        let (w, rz) = (&self.work, self.geometry.is_axisymmetric());
        let pts = CutPoints { x: &w.cut_x, y: &w.cut_y, solid: w.points.len() };
        let behind = |i, h, ex, ey| cells::fraction_behind(i, &w.list, pts, h, rz, (ex, ey));
        let mut born = std::mem::take(&mut self.born);
        cloud::maintain(
            &mut self.particles,
            &w.list,
            &self.numerics.cloud,
            &mut self.cloud_counts,
            &w.gas,
            &w.cells.volume,
            behind,
            &mut |merged| team.any_rank(merged),
            &mut born,
        );
        self.born = born;
        let changed = self.particles.len() != before;
        if changed {
            // A particle split beside a wall or the axis may have put a half across it.
            let p = &mut self.particles;
            self.domain.enforce(&mut p.x, &mut p.y, &mut p.vx, &mut p.vy);
            // Keep the EOS consistent with the merged states, and the neighbours and
            // cells with the particles, for what is read between steps (fragments) and
            // for the next step. Densities and spacings wait for the next step's start.
            self.update_eos();
        }
        lap(&mut self.times.upkeep, start);
        if changed {
            self.rebuild();
        }
        Ok(StepReport { step: self.step, time: self.time, dt: choice, limiting })
    }

    /// Resistive MHD: the field diffuses over the step on the cells at its end
    /// ([`crate::physics::induction`], backward Euler), its Joule heat goes to the
    /// particles and the Poynting flux it lets in to the driven energy.
    fn diffuse_field(&mut self, dt: f64, t: f64) -> Result<(), SimError> {
        let Some(mhd) = &self.mhd else { return Ok(()) };
        let Some(model) = &mhd.resistivity else { return Ok(()) };
        let split = self.two_temperature_plasma();
        let (p, w, mats) = (&mut self.particles, &mut self.work, &self.materials);
        let gas = &w.gas;
        let plasma = mhd.ions();
        let two = mhd.two_temperature;
        w.eta.clear();
        w.eta.extend((0..p.len()).map(|i| {
            if !gas[i] {
                return 0.0;
            }
            let (te, _) = electron_and_ion_temperatures(&mats[p.material[i] as usize], p, i, split.as_ref());
            model.at(p.rho[i], te, &plasma.with_charge(p.charge[i]))
        }));
        w.heat.clear();
        w.heat.resize(p.len(), 0.0);
        let step = induction::Step {
            points: &w.points,
            cells: &w.cells,
            conducting: gas,
            eta: &w.eta,
            psi_boundary: mhd.surface_psi(t),
            exterior: &w.exterior,
            axisymmetric: self.geometry.is_axisymmetric(),
            dt,
        };
        let report = w.induction.diffuse(&step, &mut p.flux, &mut w.heat).map_err(|e| SimError::Solver {
            step: self.step,
            time: t,
            what: "the field's resistive diffusion",
            iterations: e.iterations,
            residual: e.residual,
        })?;
        self.driven_energy += report.poynting;
        (&mut p.e, &w.heat, &p.mass).into_par_iter().for_each(|(e, q, m)| *e += q / m);
        if two {
            // Joule heat is the electrons'.
            (&mut p.e_electron, &w.heat, &p.mass).into_par_iter().for_each(|(e, q, m)| *e += q / m);
        }
        self.from_cells(false);
        Ok(())
    }

    /// The ions' viscosity over the step on the cells at its end
    /// ([`crate::physics::viscosity`]: the compressive part explicit, then the
    /// Laplacian by backward Euler): the kinetic energy it takes is the ions' heat.
    fn viscous(&mut self, dt: f64) -> Result<(), SimError> {
        let Some(mhd) = &self.mhd else { return Ok(()) };
        let Some(model) = mhd.ion_viscosity.clone() else { return Ok(()) };
        let (plasma, split) = (mhd.ions(), self.two_temperature_plasma());
        let (p, w, mats) = (&mut self.particles, &mut self.work, &self.materials);
        let gas = &w.gas;
        w.mu.clear();
        w.mu.extend((0..p.len()).map(|i| {
            if !gas[i] {
                return 0.0;
            }
            let (_, ti) = electron_and_ion_temperatures(&mats[p.material[i] as usize], p, i, split.as_ref());
            model.at(p.rho[i], ti, p.bphi[i], &plasma.with_charge(p.charge[i]))
        }));
        w.heat.clear();
        w.heat.resize(p.len(), 0.0);
        let step = viscosity::Step {
            points: &w.points,
            cells: &w.cells,
            viscous: gas,
            mu: &w.mu,
            mass: &p.mass,
            axisymmetric: self.geometry.is_axisymmetric(),
            dt,
        };
        w.viscosity.step(&step, &mut p.vx, &mut p.vy, &mut w.heat).map_err(|e| SimError::Solver {
            step: self.step,
            time: self.time + dt,
            what: "the ions' viscosity",
            iterations: e.iterations,
            residual: e.residual,
        })?;
        (&mut p.e, &w.heat, &p.mass).into_par_iter().for_each(|(e, q, m)| *e += q / m);
        Ok(())
    }

    /// Heat conduction over the step on the cells at its end
    /// ([`crate::physics::conduction`], backward Euler): the electrons' energy with two
    /// temperatures, the gas's otherwise; then the ions', with `ion_conduction`.
    fn conduct_heat(&mut self, dt: f64) -> Result<(), SimError> {
        let Some(mhd) = &self.mhd else { return Ok(()) };
        let (electrons, ions) = (mhd.conduction.is_some(), mhd.ion_conduction.is_some());
        if electrons {
            self.conduct(dt, if mhd.two_temperature { Carrier::Electrons } else { Carrier::Gas })?;
        }
        if ions {
            self.conduct(dt, Carrier::Ions)?;
        }
        Ok(())
    }

    /// One conduction step of the energy `carrier` holds.
    fn conduct(&mut self, dt: f64, carrier: Carrier) -> Result<(), SimError> {
        let Some(mhd) = &self.mhd else { return Ok(()) };
        let model = if carrier == Carrier::Ions { &mhd.ion_conduction } else { &mhd.conduction };
        let Some(model) = model.clone() else { return Ok(()) };
        let (plasma, wall_temperature, neutrals) = (mhd.ions(), mhd.wall_temperature, mhd.neutral_cross_section());
        self.carrier_temperatures(carrier);
        let p = &self.particles;
        let Workspace { conducted, capacity, kappa, conducting, conduction, points, cells, specific, .. } =
            &mut self.work;
        kappa.clear();
        kappa.extend((0..p.len()).map(|i| {
            let ions = plasma.with_charge(p.charge[i]);
            match (conducting[i], carrier) {
                (false, _) => 0.0,
                (true, Carrier::Ions) => model.of_ions(p.rho[i], conducted[i], p.bphi[i], &ions),
                (true, _) => model.at(p.rho[i], conducted[i], p.bphi[i], &ions, neutrals),
            }
        }));
        let step = conduction::Step {
            points,
            cells,
            conducting,
            kappa,
            temperature: conducted,
            capacity,
            wall_temperature,
            axisymmetric: self.geometry.is_axisymmetric(),
            dt,
        };
        let (t, to_walls) = conduction.conduct(&step).map_err(|e| SimError::Solver {
            step: self.step,
            time: self.time + dt,
            what: if carrier == Carrier::Ions { "the ions' heat conduction" } else { "heat conduction" },
            iterations: e.iterations,
            residual: e.residual,
        })?;
        give_heat(&mut self.particles, carrier, specific, conducted, t);
        // What the walls took left through the boundary, as the drive's energy came in.
        self.driven_energy -= to_walls;
        Ok(())
    }

    /// Radiation transport over the step on the cells at its end
    /// ([`crate::physics::radiation`]): the electrons' energy with two temperatures,
    /// the gas's otherwise, exchanged with the radiation the particles hold.
    fn radiate(&mut self, dt: f64) -> Result<(), SimError> {
        let Some(mhd) = &self.mhd else { return Ok(()) };
        let Some(opacity) = mhd.radiation.clone() else { return Ok(()) };
        let plasma = mhd.ions();
        let carrier = if mhd.two_temperature { Carrier::Electrons } else { Carrier::Gas };
        self.carrier_temperatures(carrier);
        let p = &self.particles;
        let w = &mut self.work;
        w.radiation_density.clear();
        w.radiation_density.extend((0..p.len()).map(|i| p.rho[i] * p.e_radiation[i]));
        let lengths = (0..p.len()).map(|i| {
            if w.conducting[i] {
                opacity.lengths(p.rho[i], w.conducted[i], &plasma.with_charge(p.charge[i]))
            } else {
                (f64::INFINITY, f64::INFINITY)
            }
        });
        (w.rosseland.clear(), w.planck.clear());
        for (r, l) in lengths {
            w.rosseland.push(r);
            w.planck.push(l);
        }
        let step = radiation::Step {
            points: &w.points,
            cells: &w.cells,
            exterior: &w.exterior,
            radiating: &w.conducting,
            temperature: &w.conducted,
            capacity: &w.capacity,
            energy: &w.radiation_density,
            rosseland: &w.rosseland,
            planck: &w.planck,
            axisymmetric: self.geometry.is_axisymmetric(),
            dt,
        };
        let report = w.radiation.radiate(&step).map_err(|e| SimError::Solver {
            step: self.step,
            time: self.time + dt,
            what: "the radiation transport",
            iterations: e.iterations,
            residual: e.residual,
        })?;
        self.radiation_iterations = report.iterations;
        let p = &mut self.particles;
        for i in 0..p.len() {
            if w.conducting[i] {
                p.e_radiation[i] = report.energy[i] / p.rho[i];
            }
        }
        give_heat(p, carrier, &w.specific, &w.conducted, report.temperature);
        // What left through the surface left the system, as the drive's energy came in.
        self.driven_energy -= report.lost;
        self.radiated_energy += report.lost;
        Ok(())
    }

    /// Fills the work's `specific` (J/(kg K), 0 where none), `conducting`, `conducted`
    /// (K) and `capacity` (J/K; J/(K m) planar) with what the energy `carrier` holds:
    /// the electrons' `z c_i`, the ions' `c_i`, or the gas's `c_v`.
    fn carrier_temperatures(&mut self, carrier: Carrier) {
        let plasma = self.mhd.as_ref().map_or(Plasma { ion_mass: 1.0, charge: 1.0 }, |m| m.ions());
        let (p, mats) = (&self.particles, &self.materials);
        let Workspace { gas, specific, conducted, capacity, conducting, .. } = &mut self.work;
        specific.clear();
        specific.extend((0..p.len()).map(|i| {
            let Some(cv) = mats[p.material[i] as usize].specific_heat.filter(|_| gas[i]) else { return 0.0 };
            let ci = two_temperature::ion_specific_heat(cv, plasma.charge);
            match carrier {
                Carrier::Electrons => ci * p.charge[i],
                Carrier::Ions => ci,
                Carrier::Gas => cv,
            }
        }));
        conducting.clear();
        conducting.extend(specific.iter().map(|&c| c > 0.0));
        conducted.clear();
        conducted.extend((0..p.len()).map(|i| match (conducting[i], carrier) {
            (false, _) => 0.0,
            (true, Carrier::Electrons) => p.e_electron[i] / specific[i],
            (true, Carrier::Ions) => (p.e[i] - p.e_electron[i]) / specific[i],
            (true, Carrier::Gas) => p.e[i] / specific[i],
        }));
        capacity.clear();
        capacity.extend((0..p.len()).map(|i| p.mass[i] * specific[i]));
    }

    /// The two-temperature plasma's ions, if it has two temperatures.
    fn two_temperature_plasma(&self) -> Option<Plasma> {
        self.mhd.as_ref().filter(|m| m.two_temperature).and_then(|m| m.plasma)
    }

    /// A new run's plasma: every gas particle at the plasma's charge, holding its
    /// ionisation energy, with electrons and ions at one temperature.
    pub fn start_plasma(&mut self) {
        self.charge_plasma();
        let Some(plasma) = self.two_temperature_plasma() else { return };
        let (p, mats) = (&mut self.particles, &self.materials);
        for i in 0..p.len() {
            if mats[p.material[i] as usize].is_gas() {
                p.e_electron[i] = two_temperature::equilibrium_share(p.e[i], plasma.charge);
            }
        }
    }

    /// Every gas particle at the plasma's charge (1 without `[mhd].plasma`), holding its
    /// ionisation energy.
    fn charge_plasma(&mut self) {
        let Some(mhd) = &self.mhd else { return };
        let z0 = mhd.ions().charge;
        let held = mhd.ionisation.as_ref().map_or(0.0, |ion| ion.energy(z0) * ELEMENTARY_CHARGE / mhd.ions().ion_mass);
        let (p, mats) = (&mut self.particles, &self.materials);
        for i in 0..p.len() {
            if mats[p.material[i] as usize].is_gas() {
                p.charge[i] = z0;
                p.e_ionisation[i] = held;
            }
        }
    }

    /// Two temperatures: the density and `p/(ρ e)` at the step's start.
    fn remember_electron_state(&mut self) {
        if self.two_temperature_plasma().is_none() {
            return;
        }
        let (p, w) = (&self.particles, &mut self.work);
        w.rho_start.clone_from(&p.rho);
        w.adiabatic_start.clear();
        w.adiabatic_start.extend((0..p.len()).map(|i| if p.e[i] > 0.0 { p.p[i] / (p.rho[i] * p.e[i]) } else { 0.0 }));
    }

    /// Two temperatures: the electrons' share of the step's compression is adiabatic,
    /// `e_e ∝ ρ^{γ−1}`; the rest of the change of `e` is the ions' (which keep at
    /// least nothing: the electrons hold at most all of `e`).
    fn compress_electrons(&mut self) {
        if self.two_temperature_plasma().is_none() {
            return;
        }
        let (p, w) = (&mut self.particles, &self.work);
        (&mut p.e_electron, &p.e, &p.rho).into_par_iter().enumerate().for_each(|(i, (ee, &e, &rho))| {
            if w.gas[i] {
                let ratio = rho / w.rho_start[i];
                *ee = (*ee * ratio.powf(w.adiabatic_start[i])).clamp(0.0, e.max(0.0));
            }
        });
    }

    /// Two temperatures: electrons and ions exchange energy over the step
    /// ([`two_temperature::relax`]).
    fn relax_electrons(&mut self, dt: f64) {
        let Some(plasma) = self.two_temperature_plasma() else { return };
        let (p, w, mats) = (&mut self.particles, &self.work, &self.materials);
        (&mut p.e_electron, &p.e, &p.rho, &p.material, &p.charge).into_par_iter().enumerate().for_each(
            |(i, (ee, &e, &rho, &m, &z))| {
                if let (true, Some(cv)) = (w.gas[i], mats[m as usize].specific_heat) {
                    if e > 0.0 {
                        let ci = two_temperature::ion_specific_heat(cv, plasma.charge);
                        *ee = two_temperature::relax(&plasma.with_charge(z), rho, e, *ee, ci, dt);
                    }
                }
            },
        );
    }

    /// Ionisation over the step ([`crate::ionisation`]): each gas particle's charge
    /// follows its electrons, which pay for it; the particle holds what they paid.
    fn ionise(&mut self, dt: f64) {
        let Some(mhd) = &self.mhd else { return };
        let Some(model) = &mhd.ionisation else { return };
        let plasma = mhd.ions();
        let (p, w, mats) = (&mut self.particles, &self.work, &self.materials);
        (&mut p.charge, &mut p.e_electron, &mut p.e, &mut p.e_ionisation, &p.rho, &p.material)
            .into_par_iter()
            .enumerate()
            .for_each(|(i, (z, ee, e, held, &rho, &m))| {
                if let (true, Some(cv)) = (w.gas[i], mats[m as usize].specific_heat) {
                    let ci = two_temperature::ion_specific_heat(cv, plasma.charge);
                    let (z1, ee1) = model.advance(*z, *ee, rho / plasma.ion_mass, plasma.ion_mass, ci, dt);
                    let paid = *ee - ee1;
                    *z = z1;
                    *ee = ee1;
                    *e -= paid;
                    *held += paid;
                }
            });
    }

    /// The explicit electron terms, on the neighbours of the step's end: the Biermann
    /// battery, then the thermoelectric force and heat flux
    /// ([`crate::physics::thermoelectric`]).
    fn electron_terms(&mut self, dt: f64) {
        let Some(mhd) = &self.mhd else { return };
        let (battery, thermo, hall) = (mhd.battery, mhd.thermoelectric, mhd.hall);
        if !(battery || thermo || hall) {
            return;
        }
        let (plasma, split) = (mhd.ions(), self.two_temperature_plasma());
        let (p, w, mats) = (&self.particles, &mut self.work, &self.materials);
        // The stencils of the end's neighbours (the step's were of its predictor).
        w.stencils.build(&w.list, &w.points.x, &w.points.y);
        let pts = &w.points;
        let source = |k: usize| if k < pts.n_real { k } else { pts.images[k - pts.n_real].source as usize };
        // n_e and T_e at every point: an image takes its source's.
        let electrons = |i: usize| {
            let te = electron_and_ion_temperatures(&mats[p.material[i] as usize], p, i, split.as_ref()).0;
            (plasma.with_charge(p.charge[i]).electron_density(p.rho[i]), te)
        };
        let gas = &w.gas;
        let at = |k: usize| if gas[source(k)] { electrons(source(k)) } else { (0.0, 0.0) };
        (0..pts.x.len()).into_par_iter().map(at).unzip_into_vecs(&mut w.electron_ne, &mut w.electron_te);
        if battery {
            self.battery(dt);
        }
        if let Some(plasma) = split.filter(|_| thermo) {
            self.thermoelectric(dt, &plasma);
        }
        if hall {
            self.hall(dt);
        }
    }

    /// The Hall term over the step ([`crate::physics::hall`]).
    fn hall(&mut self, dt: f64) {
        let (p, w) = (&mut self.particles, &mut self.work);
        let step = hall::Step { at: end_of_step!(w, self.geometry.is_axisymmetric()), ne: &w.electron_ne, dt };
        self.hall_substeps = w.hall.step(&step, &mut p.flux);
        self.from_cells(false);
    }

    /// The Biermann battery (spec §5: the `−∇p_e/(e n_e)` of Ohm's law), explicit over
    /// the step:
    ///
    /// ```text
    ///   ∂B/∂t = −(k/(e n_e)) (∇n_e × ∇T_e)   (its φ component in RZ, z planar)
    /// ```
    ///
    /// added to each gas particle's flux. The field's energy it makes is the
    /// electrons': each particle's pay its own magnetic energy's change.
    fn battery(&mut self, dt: f64) {
        let rz = self.geometry.is_axisymmetric();
        let (p, w) = (&mut self.particles, &mut self.work);
        let (ne, te, list, stencils, cells, gas) =
            (&w.electron_ne, &w.electron_te, &w.list, &w.stencils, &w.cells, &w.gas);
        w.battery_emag.clone_from(&p.emag);
        p.flux.par_iter_mut().enumerate().for_each(|(i, flux)| {
            if gas[i] && ne[i] > 0.0 {
                let (nx, ny) = stencils.gradient(list, i, ne);
                let (tx, ty) = stencils.gradient(list, i, te);
                // (a × b)_φ = a_z b_r − a_r b_z in (r, φ, z); (a × b)_z = a_x b_y − a_y b_x.
                let cross = if rz { ny * tx - nx * ty } else { nx * ty - ny * tx };
                *flux -= BOLTZMANN / (ELEMENTARY_CHARGE * ne[i]) * cross * dt * cells.area[i];
            }
        });
        // A flux that was zero is a field the cells now set (`from_cells` skips zero).
        self.from_cells(false);
        let (p, w) = (&mut self.particles, &self.work);
        (&mut p.e, &mut p.e_electron, &p.emag).into_par_iter().enumerate().for_each(|(i, (e, ee, &emag))| {
            if w.gas[i] {
                let paid = emag - w.battery_emag[i];
                *e -= paid;
                *ee -= paid;
            }
        });
    }

    /// The thermoelectric force and heat flux over the step
    /// ([`crate::physics::thermoelectric`]): the electrons get the field's energy it
    /// gives up.
    fn thermoelectric(&mut self, dt: f64, plasma: &Plasma) {
        let neutrals = self.mhd.as_ref().map_or(0.0, Mhd::neutral_cross_section);
        let (p, w, mats) = (&mut self.particles, &mut self.work, &self.materials);
        let gas = &w.gas;
        w.electron_capacity.clear();
        w.electron_capacity.extend((0..p.len()).map(|i| match mats[p.material[i] as usize].specific_heat {
            Some(cv) if gas[i] => p.mass[i] * p.charge[i] * two_temperature::ion_specific_heat(cv, plasma.charge),
            _ => 0.0,
        }));
        w.electron_gain.clear();
        w.electron_gain.resize(p.len(), 0.0);
        let step = thermoelectric::Step {
            at: end_of_step!(w, self.geometry.is_axisymmetric()),
            ne: &w.electron_ne,
            te: &w.electron_te,
            charge: &p.charge,
            field: &p.bphi,
            capacity: &w.electron_capacity,
            neutral_cross_section: neutrals,
            dt,
        };
        let report = w.thermoelectric.step(&step, &mut p.flux, &mut w.electron_gain);
        self.thermoelectric_substeps = report.substeps;
        (&mut p.e, &mut p.e_electron, &w.electron_gain, &p.mass).into_par_iter().for_each(|(e, ee, q, m)| {
            *e += q / m;
            *ee += q / m;
        });
        self.from_cells(false);
    }

    /// `(T_e, T_i)` (K) of particle i: its electrons' and ions' with two temperatures,
    /// its material's temperature for both otherwise.
    pub fn electron_and_ion_temperatures(&self, i: usize) -> (f64, f64) {
        let p = &self.particles;
        let split = self.two_temperature_plasma();
        electron_and_ion_temperatures(&self.materials[p.material[i] as usize], p, i, split.as_ref())
    }

    fn check_step(&self, choice: Choice) -> Result<(), SimError> {
        let reference = self.time;
        let collapsed = !(choice.dt > 0.0) || !choice.dt.is_finite() || choice.dt < self.numerics.dt_floor * reference;
        if collapsed && choice.limit != Limit::Output {
            let (id, x, y) = match choice.particle {
                Some(i) => (Some(self.particles.id[i]), self.particles.x[i], self.particles.y[i]),
                None => (None, f64::NAN, f64::NAN),
            };
            return Err(SimError::StepCollapsed {
                step: self.step,
                time: self.time,
                dt: choice.dt,
                limit: choice.limit.name(),
                particle_id: id,
                x,
                y,
            });
        }
        Ok(())
    }

    /// Whether the step just taken changed a solid particle's own volume by more than
    /// [`timestep::RETRY_VOLUME_FACTOR`], or through zero, from the saved start.
    fn crushed_solid(&self) -> bool {
        let (p, start, gas) = (&self.particles, &self.work.saved, &self.work.gas);
        let f = timestep::RETRY_VOLUME_FACTOR;
        (0..p.len()).into_par_iter().any(|i| {
            let ratio = p.rho[i] / start.rho[i];
            !gas[i] && !p.halo[i] && !(1.0 / f..f).contains(&ratio)
        })
    }

    /// First particle (lowest index) with a non-finite or non-physical value.
    fn check_health(&self, choice: Choice) -> Result<(), SimError> {
        let p = &self.particles;
        let bad = (0..p.len()).into_par_iter().filter(|&i| !p.halo[i]).find_first(|&i| {
            let finite = [p.x[i], p.y[i], p.vx[i], p.vy[i], p.rho[i], p.e[i], p.p[i]].iter().all(|v| v.is_finite());
            !finite || p.rho[i] <= 0.0 || p.e[i] < self.energy_floor(i)
        });
        let Some(i) = bad else { return Ok(()) };
        let checks: [(&'static str, f64, bool); 7] = [
            ("x", p.x[i], p.x[i].is_finite()),
            ("y", p.y[i], p.y[i].is_finite()),
            ("vx", p.vx[i], p.vx[i].is_finite()),
            ("vy", p.vy[i], p.vy[i].is_finite()),
            ("density", p.rho[i], p.rho[i].is_finite() && p.rho[i] > 0.0),
            ("specific internal energy", p.e[i], p.e[i].is_finite() && p.e[i] >= self.energy_floor(i)),
            ("pressure", p.p[i], p.p[i].is_finite()),
        ];
        let (quantity, value, _) = checks.into_iter().find(|c| !c.2).unwrap_or(("state", f64::NAN, false));
        Err(SimError::Unstable {
            step: self.step,
            time: self.time,
            particle_id: p.id[i],
            material: self.materials[p.material[i] as usize].name.clone(),
            x: p.x[i],
            y: p.y[i],
            quantity,
            value,
            limit: choice.limit.name(),
        })
    }

    /// Lifts every gas below its energy floor back to it, in index order (so the sum is
    /// the same at any thread count), and counts the energy added.
    fn lift_to_floor(&mut self) {
        let p = &mut self.particles;
        for i in 0..p.len() {
            if self.work.gas[i] {
                let floor = self.materials[p.material[i] as usize].eos.energy_floor(p.rho[i]);
                if p.e[i] < floor {
                    if !p.halo[i] {
                        self.floor_energy += p.mass[i] * (floor - p.e[i]);
                    }
                    p.e[i] = floor;
                }
            }
        }
    }

    /// The lowest energy particle i's EOS allows at its density (J/kg): a gas's where
    /// its pressure vanishes; none for a solid, whose energy is measured from its
    /// reference state and may fall below zero in tension.
    fn energy_floor(&self, i: usize) -> f64 {
        let p = &self.particles;
        self.materials[p.material[i] as usize].eos.energy_floor(p.rho[i])
    }

    /// The neighbour lists of the last step (for diagnostics and tests).
    pub fn neighbour_list(&self) -> &NeighbourList {
        &self.work.list
    }

    /// The fragments of solid at the last step ([`crate::fragments`]).
    pub fn fragments(&self) -> Vec<crate::fragments::Fragment> {
        let solid = |i: usize| !self.materials[self.particles.material[i] as usize].is_gas();
        crate::fragments::find(&self.particles, &self.work.cells, solid)
    }
}

/// The energy a conduction step carries.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Carrier {
    Electrons,
    Ions,
    /// The whole gas's, with one temperature.
    Gas,
}

/// Each carrying particle's energy from its temperature `before` to `after` (K), with
/// the carrier's specific heat `specific` (J/(kg K)).
fn give_heat(p: &mut Particles, carrier: Carrier, specific: &[f64], before: &[f64], after: &[f64]) {
    for i in 0..p.len() {
        if specific[i] > 0.0 {
            let de = specific[i] * (after[i] - before[i]);
            p.e[i] += de;
            if carrier == Carrier::Electrons {
                p.e_electron[i] += de;
            }
        }
    }
}

/// `(T_e, T_i)` (K) of particle i of material `mat`: split by its electrons' share of
/// the energy where `split` holds the two-temperature plasma's ions, else its
/// material's temperature for both.
fn electron_and_ion_temperatures(mat: &Material, p: &Particles, i: usize, split: Option<&Plasma>) -> (f64, f64) {
    match (split, mat.specific_heat, mat.is_gas()) {
        (Some(plasma), Some(cv), true) => two_temperature::temperatures(
            p.e[i],
            p.e_electron[i],
            two_temperature::ion_specific_heat(cv, plasma.charge),
            p.charge[i],
        ),
        _ => {
            let t = mat.temperature(p.e[i]);
            (t, t)
        }
    }
}

/// A particle that has drifted far from the centroid of its cell (more than a quarter
/// spacing) is moved back half of the excess. A free particle can otherwise slide to
/// the edge of its cell — towards the axis, where the cell's inner face has no area and
/// nothing resists it — and its cell stops following it. Within a quarter spacing
/// nothing moves, so uniform states on jittered clouds are untouched. The cells are
/// those of the predictor, which is where the particle is heading.
///
/// Only gas is moved: a move changes the cells and so the densities without any flow,
/// which a gas shrugs off but a solid (ρc² of 100 GPa) feels as a pressure pulse — a
/// block's corner cell, whose centroid lies off its particle along the diagonal, was
/// moved at every step.
fn regularise(p: &mut Particles, cells: &Cells, gas: &[bool]) {
    (&mut p.x, &mut p.y, &p.h).into_par_iter().enumerate().for_each(|(i, (x, y, &h))| {
        if !gas[i] {
            return;
        }
        let (dx, dy) = (cells.centroid_x[i] - *x, cells.centroid_y[i] - *y);
        let d = (dx * dx + dy * dy).sqrt();
        let allowed = 0.25 * h;
        if d > allowed {
            let f = 0.5 * (d - allowed) / d;
            *x += f * dx;
            *y += f * dy;
        }
    });
}

/// The largest internal energy, as a fraction of the kinetic, at which the dual-energy
/// safeguard of [`advance`] may choose the internal-energy equation.
const COLD_FRACTION: f64 = 0.1;

/// The new specific internal energy (J/kg) from the total-energy equation's
/// `from_total` and the internal-energy equation's `from_internal`, the particle's
/// specific kinetic energy being `kinetic` (see [`advance`]).
fn dual_energy(from_total: f64, from_internal: f64, kinetic: f64) -> f64 {
    let cold_and_fast = from_internal < COLD_FRACTION * kinetic;
    if from_total < 0.5 * from_internal && cold_and_fast {
        from_internal
    } else {
        from_total
    }
}

/// `out = start + dt · rate`, the rate being the mean of the given stages' rates; the
/// positions move with the mean of the velocities at the start and at `end` (vx, vy; m/s).
///
/// Energy: the specific total energy is advanced by the face work and the internal
/// energy is the total less the new kinetic energy, so the sum over particles is
/// conserved exactly by the time integration too. Where that difference would fall
/// below half of what the internal-energy equation gives, and the internal energy is
/// below [`COLD_FRACTION`] of the kinetic (cold matter moving fast), the internal-energy
/// equation is used instead (the usual dual-energy safeguard). Without the second
/// condition the 55 km impactor's smallest ring by the axis, hot (4 × 10⁸ J/kg) and as
/// fast, switched at contact and gained 10 % of the impact's energy.
///
/// Density: a gas's is its cell's (`m/V`, set with the cells); a solid's follows the
/// volume rate of its faces' interface velocities, `V' = V + Δt Σ_f A_f Δu_f` (seed
/// (1)), the same velocities as its strain rate and its work. A solid's stiffness turns
/// 0.1 % of volume into 0.1 GPa, more than the geometry of a free surface's vacuum
/// points can be trusted with: a cell cut by them follows the points, not the flow
/// (a Taylor anvil's foot went to −30 GPa at 8 % below ρ0 from that alone).
fn advance(out: &mut Particles, start: &Particles, end: (&[f64], &[f64]), stages: &[&Rates], gas: &[bool], dt: f64) {
    let (end_vx, end_vy) = end;
    let w = 1.0 / stages.len() as f64;
    (&mut out.x, &mut out.y, &mut out.vx, &mut out.vy, &mut out.e, &mut out.rho).into_par_iter().enumerate().for_each(
        |(i, (x, y, vx, vy, e, rho))| {
            let rate = |f: fn(&Rates) -> &Vec<f64>| w * stages.iter().map(|r| f(r)[i]).sum::<f64>();
            *x = start.x[i] + dt * 0.5 * (start.vx[i] + end_vx[i]);
            *y = start.y[i] + dt * 0.5 * (start.vy[i] + end_vy[i]);
            *vx = start.vx[i] + dt * rate(|r| &r.ax);
            *vy = start.vy[i] + dt * rate(|r| &r.ay);
            let kinetic = |u: f64, v: f64| 0.5 * (u * u + v * v);
            let new_kinetic = kinetic(*vx, *vy);
            let from_total = start.e[i] + kinetic(start.vx[i], start.vy[i]) + dt * rate(|r| &r.de_total) - new_kinetic;
            let from_internal = start.e[i] + dt * rate(|r| &r.de);
            // A magnetised particle's internal energy follows its own equation: its
            // magnetic energy is its cell's, not what the face work left ([`crate::mhd`]).
            *e = if start.flux[i] != 0.0 { from_internal } else { dual_energy(from_total, from_internal, new_kinetic) };
            if !gas[i] {
                let m = start.mass[i];
                *rho = m / (m / start.rho[i] + dt * rate(|r| &r.dvolume));
            }
        },
    );
    (&mut out.sxx, &mut out.syy, &mut out.sxy, &mut out.sqq).into_par_iter().enumerate().for_each(
        |(i, (sxx, syy, sxy, sqq))| {
            if start.shear[i] > 0.0 {
                let rate = |k: usize| stages.iter().map(|r| r.ds[i][k]).sum::<f64>() / stages.len() as f64;
                *sxx = start.sxx[i] + dt * rate(0);
                *syy = start.syy[i] + dt * rate(1);
                *sxy = start.sxy[i] + dt * rate(2);
                *sqq = start.sqq[i] + dt * rate(3);
            }
        },
    );
}

/// The visco-plastic relaxation of the stress deviator over the step (spec §3), exact
/// for any μ/η ([`crate::strength::plasticity::relax`]), with the yield stress, shear
/// modulus and viscosity of the step's start; the plastic strain grows by what the
/// stress lost, and with it the ductile damage of a material that nucleates cracks by
/// plastic flow ([`damage::Nucleation`], at the start's stress and temperature). A
/// particle without shear modulus (a fluid, or molten) has no deviator.
fn relax_stress(out: &mut Particles, start: &Particles, materials: &[Material], dt: f64) {
    (&mut out.sxx, &mut out.syy, &mut out.sxy, &mut out.sqq, &mut out.eps_p, &mut out.ductile)
        .into_par_iter()
        .enumerate()
        .for_each(|(i, (sxx, syy, sxy, sqq, eps_p, ductile))| {
            let mat = &materials[start.material[i] as usize];
            if mat.strength.is_none() {
                return;
            }
            let mu = start.shear[i];
            if mu <= 0.0 {
                (*sxx, *syy, *sxy, *sqq) = (0.0, 0.0, 0.0, 0.0);
                return;
            }
            // Cracks degrade the yield stress and viscosity as they do μ (25).
            let (rho_s, f) = mat.cracked(start.rho[i], start.crack[i]);
            let eos = mat.eos.with_rest_state(start.rest_rho[i], start.rest_p[i], start.rest_gamma[i]);
            let eta = eos.reference_density().map_or(1.0, |rho0| rho_s / rho0);
            let state = LocalState {
                eta,
                pressure: start.p[i],
                temperature: start.temperature[i],
                plastic_strain: start.eps_p[i],
            };
            let y = f * mat.strength.yield_stress(&state);
            let viscosity = f * mat.viscosity.map_or(0.0, |v| v.at(start.temperature[i]));
            let (s, d_eps) = plasticity::relax([*sxx, *syy, *sxy, *sqq], y, mu, viscosity, dt);
            [*sxx, *syy, *sxy, *sqq] = s;
            *eps_p = start.eps_p[i] + d_eps;
            if let Some(n) = mat.cracks.as_ref().and_then(|c| c.nucleation.as_ref()) {
                let t = start.temperature[i];
                let t_star = mat.strength.melt_temperature(eta).map_or(0.0, |tm| {
                    (t - crate::material::ROOM_TEMPERATURE) / (tm - crate::material::ROOM_TEMPERATURE)
                });
                let s0 = [start.sxx[i], start.syy[i], start.sxy[i], start.sqq[i]];
                *ductile = n.accumulate(start.ductile[i], d_eps, dt, start.p[i], s0, t_star);
            }
        });
}

/// Burn fraction of every explosive particle at time `t` ([`crate::burn`]).
fn burn(p: &mut Particles, materials: &[Material], t: f64) {
    (&mut p.burn, &p.light, &p.h0, &p.rho, &p.material).into_par_iter().for_each(|(f, &light, &h0, &rho, &m)| {
        let mat = &materials[m as usize];
        if let Some(d) = &mat.detonation {
            *f = d.fraction(*f, t, light, h0, rho, mat.initial_density());
        }
    });
}

/// Crack growth and closure over the step ([`damage::Cracks::advance`], implicit), from
/// the step's start to the density and energy reached: the pressure that drives it is
/// the solid's at the new crack volume, the threshold the one at the damage reached.
fn grow_cracks(out: &mut Particles, start: &Particles, materials: &[Material], dt: f64) {
    (&mut out.crack, &out.rho, &out.e, &out.ductile, &out.material).into_par_iter().enumerate().for_each(
        |(i, (crack, &rho, &e, &d, &m))| {
            let mat = &materials[m as usize];
            if let Some(cr) = &mat.cracks {
                let eos = mat.eos.with_rest_state(start.rest_rho[i], start.rest_p[i], start.rest_gamma[i]);
                *crack =
                    cr.advance(start.crack[i], d, dt, 1.0 / rho, |vc| eos.pressure(damage::solid_density(rho, vc), e));
            }
        },
    );
}

#[cfg(test)]
mod tests {
    use super::dual_energy;

    #[test]
    fn the_dual_energy_safeguard_takes_the_internal_equation_only_for_cold_fast_matter() {
        // Cold and fast (1 kJ/kg moving at 1 km/s): the total less the kinetic energy is
        // a small difference of large numbers, and the internal equation is taken.
        assert_eq!(dual_energy(200.0, 1.0e3, 5.0e5), 1.0e3);
        // The same disagreement in hot matter as fast as the 55 km impactor (4e8 J/kg
        // at 20 km/s): the total-energy equation keeps the sum conserved.
        assert_eq!(dual_energy(1.9e8, 4.2e8, 2.0e8), 1.9e8);
        // Agreement within a half: the total-energy equation, cold or not.
        assert_eq!(dual_energy(800.0, 1.0e3, 5.0e5), 800.0);
    }
}
