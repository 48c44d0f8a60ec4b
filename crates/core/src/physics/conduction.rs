//! Heat conduction (spec §5: the heat flux `W = −∇·h`, seed (78)–(83)), implicit in time
//! so that the step is not held to `ρ c h²/κ`, on the cells at the step's end.
//!
//! For the conducting energy (the electrons' with two temperatures, else the whole
//! internal energy) with heat capacity `C_i = m_i c_i` (J/K; J/(K m) planar) and
//! temperature `T`, backward Euler across the Voronoi faces:
//!
//! ```text
//!   C_i (T_i' − T_i) = Δt Σ_f κ_f A_f (T_j' − T_i')/d_ij,   κ_f the harmonic mean
//! ```
//!
//! (`A_f` the face's area, `2π r l` in RZ). The couplings are symmetric, so the heat
//! one particle loses another gains: the energy is conserved to the solver's tolerance.
//! No heat crosses a free surface, the axis or into a solid (the seed's radiative loss
//! at the surface is [`super::radiation`]'s). A wall either passes none, or is held at a
//! temperature `T_w` (the seed's electrodes at T0, spec §5 (84)–(91)): across the half
//! distance to the particle's mirror image,
//!
//! ```text
//!   C_i (T_i' − T_i) = … + Δt κ_i A_f (T_w − T_i')/(d/2),
//! ```
//!
//! and the heat the walls take is reported. κ is taken at the state before conduction
//! (the step's end, its Joule heat in). A free surface inside the body (a hole) is a
//! free surface like the outer one.

use super::implicit::{across, harmonic, ordered_sum, Across, NotConverged, System};
use super::points::Points;
use crate::cells::Cells;

/// The workspace of the solve, kept between steps.
#[derive(Clone, Debug, Default)]
pub struct Conduction {
    system: System,
    /// Each particle's coupling to the walls, `Δt Σ κ_i A_f/(d/2)` (J/K).
    wall: Vec<f64>,
    gained: Vec<f64>,
}

/// The step's inputs besides the workspace.
pub struct Step<'a> {
    pub points: &'a Points,
    pub cells: &'a Cells,
    /// Which particles conduct.
    pub conducting: &'a [bool],
    /// Conductivity (W/(m K)), temperature (K) and heat capacity (J/K) of each particle.
    pub kappa: &'a [f64],
    pub temperature: &'a [f64],
    pub capacity: &'a [f64],
    /// The walls' temperature (K), if they hold one; else they pass no heat.
    pub wall_temperature: Option<f64>,
    pub axisymmetric: bool,
    pub dt: f64,
}

impl Conduction {
    /// One step: the new temperatures (K), and the heat (J; J/m planar) the walls took.
    pub fn conduct(&mut self, s: &Step) -> Result<(&[f64], f64), NotConverged> {
        let pts = s.points;
        let rz = s.axisymmetric;
        let n = pts.n_real;
        let Conduction { system, wall, gained } = self;
        wall.clear();
        wall.resize(n, 0.0);
        system.assemble(n, |i, row| {
            *row.diag = if s.conducting[i] { s.capacity[i] } else { 1.0 };
            *row.rhs = *row.diag * s.temperature[i];
            if !s.conducting[i] {
                return;
            }
            let (xi, yi) = (pts.x[i], pts.y[i]);
            for f in s.cells.faces_of(i) {
                match across(pts, f.neighbour, rz, s.conducting) {
                    Across::Particle { source, point } => {
                        let d = (pts.x[point] - xi).hypot(pts.y[point] - yi);
                        row.couple(source, s.dt * harmonic(s.kappa[i], s.kappa[source]) * f.area / d);
                    }
                    Across::Wall { point } => {
                        if let Some(tw) = s.wall_temperature {
                            let d = (pts.x[point] - xi).hypot(pts.y[point] - yi);
                            let c = s.dt * s.kappa[i] * f.area / (0.5 * d);
                            *row.diag += c;
                            *row.rhs += c * tw;
                        }
                    }
                    Across::Axis | Across::Vacuum | Across::Closed => {}
                }
            }
        });
        system.solve(s.temperature)?;
        let Some(tw) = s.wall_temperature else { return Ok((system.solution(), 0.0)) };
        // The wall couplings again, now that the rows are built: diag − C − Σ c.
        for i in 0..n {
            if s.conducting[i] {
                let pairs: f64 = system.couplings(i).map(|(c, _)| c).sum();
                wall[i] = system.diagonal(i) - s.capacity[i] - pairs;
            }
        }
        let t = system.solution();
        gained.clear();
        gained.extend((0..n).map(|i| wall[i] * (t[i] - tw)));
        let to_walls = ordered_sum(gained, &mut system.partials);
        Ok((system.solution(), to_walls))
    }
}
