//! Conservation totals (spec §1, "Conservation"): the scheme is not conservative by
//! construction, so every output measures mass, momentum and energy.
//!
//! Units: per unit depth in planar runs (kg/m, kg/s, J/m), whole-body totals in RZ
//! (kg, kg·m/s, J). In RZ only the axial momentum (y) is a conserved total; the radial
//! component of ring momenta sums to zero by symmetry and is not reported as one.
//! Sums run in index order, so they are the same at any thread count.

use crate::particles::Particles;
use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Totals {
    pub mass: f64,
    pub momentum_x: f64,
    pub momentum_y: f64,
    pub kinetic: f64,
    /// Thermal plus ionisation energy (J; J/m planar).
    pub internal: f64,
    /// Gravitational potential energy ([`crate::gravity::potential_energy`]; zero
    /// without gravity, and as [`Totals::of`] leaves it: see `Simulation::totals`).
    #[serde(default)]
    pub gravitational: f64,
    /// Magnetic energy `Σ B² V/(2μ0)` of the particles (J; J/m planar).
    #[serde(default)]
    pub magnetic: f64,
    /// Energy of the radiation the particles hold (J; J/m planar).
    #[serde(default)]
    pub radiation: f64,
    /// Energy the radiation carried out through the free surfaces since the start (J;
    /// J/m planar), counted in `driven` too (zero as [`Totals::of`] leaves it).
    #[serde(default)]
    pub radiated: f64,
    /// Energy delivered by the magnetic drive through the free surfaces since the
    /// start, less the heat that walls held at a temperature took and the radiation that left ([`crate::mhd`]; zero as [`Totals::of`] leaves it: see `Simulation::totals`).
    #[serde(default)]
    pub driven: f64,
}

impl Totals {
    pub fn of(p: &Particles) -> Totals {
        Totals::default().adding(p, |i| p.halo.get(i) != Some(&true))
    }

    /// These totals with the particles that are `counted` added in index order: the
    /// sum a distributed run takes rank after rank, each rank's share next in the
    /// cloud's order, to the bits of [`Totals::of`] for the whole cloud.
    pub fn adding(mut self, p: &Particles, counted: impl Fn(usize) -> bool) -> Totals {
        let t = &mut self;
        for i in (0..p.len()).filter(|&i| counted(i)) {
            let m = p.mass[i];
            t.mass += m;
            t.momentum_x += m * p.vx[i];
            t.momentum_y += m * p.vy[i];
            t.kinetic += 0.5 * m * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]);
            t.internal += m * (p.e[i] + p.e_ionisation[i]);
            t.radiation += m * p.e_radiation[i];
            t.magnetic += m * p.emag[i];
        }
        self
    }

    /// Kinetic, internal, gravitational, magnetic and radiation energy.
    pub fn energy(&self) -> f64 {
        self.kinetic + self.internal + self.gravitational + self.magnetic + self.radiation
    }

    /// The energy less what the drive delivered: conserved.
    pub fn balance(&self) -> f64 {
        self.energy() - self.driven
    }
}
