//! The ions' viscous stress `2 μ_v S` (spec §5, seed (61)–(65)), implicit in time so
//! that the step is not held to `ρ h²/μ_v`, on the cells at the step's end, with μ_v
//! from [`crate::ion_viscosity`].
//!
//! For a viscosity that varies slowly, `∇·(2 μ S) = μ ∇²w + (μ/3) ∇(∇·w)`; the step
//! takes the first, the vector Laplacian, which holds all of an incompressible shear:
//! backward Euler across the Voronoi faces, each velocity component apart,
//!
//! ```text
//!   m_i (w_i' − w_i) = Δt Σ_f μ_f A_f (w_j' − w_i')/d_ij  −  Δt μ_i V_i (u_i'/r_i²) r̂
//! ```
//!
//! (`A_f` the face's area, `2π r l` in RZ, μ_f the harmonic mean; the last term the
//! ring's, `−μ u/r²` of the radial component in RZ). The compressive part
//! `(μ/3) ∇(∇·w)` is left out: in a shock the artificial viscosity is far larger.
//! The couplings are symmetric, so momentum is conserved (along the axis in RZ), and
//! the kinetic energy the step takes is each particle's heat:
//!
//! ```text
//!   Q_i = ½ Σ_f Δt c_f |w_i' − w_j'|² + Δt μ_i V_i u_i'²/r_i² + ½ m_i |w_i' − w_i|²
//! ```
//!
//! (`c_f` the face's coupling), so the total energy is conserved to the solver's
//! tolerance; the heat is the ions'. No stress crosses a free surface (traction free),
//! a wall (the electrodes' zero tangential stress, seed (85)), the axis (its mirror is
//! the ring term's) or into a solid.

use super::implicit::{across, harmonic, Across, NotConverged, System};
use super::points::Points;
use crate::cells::Cells;
use rayon::prelude::*;
use std::f64::consts::PI;

/// The workspace of the solve, kept between steps.
#[derive(Clone, Debug, Default)]
pub struct ViscousStep {
    system: System,
    /// Each particle's ring coupling `Δt μ V/r²` (kg/s · s: the units of mass).
    ring: Vec<f64>,
    u: Vec<f64>,
    v: Vec<f64>,
}

/// The step's inputs besides the workspace.
pub struct Step<'a> {
    pub points: &'a Points,
    pub cells: &'a Cells,
    /// Which particles take part.
    pub viscous: &'a [bool],
    /// Viscosity (Pa s) and mass (kg; kg/m planar) of each particle.
    pub mu: &'a [f64],
    pub mass: &'a [f64],
    pub axisymmetric: bool,
    pub dt: f64,
}

impl ViscousStep {
    /// One step: the velocity (m/s) updated, each particle's heat (J; J/m planar) in
    /// `heat`.
    pub fn step(&mut self, s: &Step, vx: &mut [f64], vy: &mut [f64], heat: &mut [f64]) -> Result<(), NotConverged> {
        let pts = s.points;
        let rz = s.axisymmetric;
        let n = pts.n_real;
        let ViscousStep { system, ring, u, v } = self;
        ring.clear();
        ring.extend((0..n).map(|i| {
            if rz && s.viscous[i] {
                let r = s.cells.volume[i] / (2.0 * PI * s.cells.area[i]);
                s.dt * s.mu[i] * s.cells.volume[i] / (r * r)
            } else {
                0.0
            }
        }));
        // The same couplings for both components; the ring's on the radial one only.
        let assemble = |system: &mut System, velocity: &[f64], ring: Option<&[f64]>| {
            system.assemble(n, |i, row| {
                *row.diag = if s.viscous[i] { s.mass[i] + ring.map_or(0.0, |r| r[i]) } else { 1.0 };
                *row.rhs = if s.viscous[i] { s.mass[i] * velocity[i] } else { velocity[i] };
                if !s.viscous[i] {
                    return;
                }
                let (xi, yi) = (pts.x[i], pts.y[i]);
                for f in s.cells.faces_of(i) {
                    if let Across::Particle { source, point } = across(pts, f.neighbour, rz, s.viscous) {
                        let d = (pts.x[point] - xi).hypot(pts.y[point] - yi);
                        row.couple(source, s.dt * harmonic(s.mu[i], s.mu[source]) * f.area / d);
                    }
                }
            });
        };
        assemble(system, vx, Some(ring.as_slice()));
        system.solve(vx)?;
        u.clear();
        u.extend_from_slice(system.solution());
        assemble(system, vy, None);
        system.solve(vy)?;
        v.clear();
        v.extend_from_slice(system.solution());
        let (u, v, ring, system) = (&*u, &*v, &*ring, &*system);
        heat.par_iter_mut().enumerate().for_each(|(i, q)| {
            if !s.viscous[i] {
                *q = 0.0;
                return;
            }
            let pairs: f64 =
                system.couplings(i).map(|(c, j)| c * ((u[i] - u[j]).powi(2) + (v[i] - v[j]).powi(2))).sum();
            let jump = (u[i] - vx[i]).powi(2) + (v[i] - vy[i]).powi(2);
            *q = 0.5 * pairs + ring[i] * u[i] * u[i] + 0.5 * s.mass[i] * jump;
        });
        vx[..n].copy_from_slice(u);
        vy[..n].copy_from_slice(v);
        Ok(())
    }
}
