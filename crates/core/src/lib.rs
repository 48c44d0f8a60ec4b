//! hefp-core: the method of free particles (spec `PHYSICS.md` §1) and gas dynamics (§2).
//!
//! Numerics and physics only; no file I/O. The order of a time step is decided in one
//! place, [`simulation::Simulation::step`]; everything else is a stage it calls.

pub mod boundary;
pub mod braginskii;
pub mod burn;
pub mod cells;
pub mod cloud;
pub mod conductivity;
pub mod damage;
pub mod diagnostics;
pub mod earth;
pub mod eos;
pub mod exact_sum;
pub mod fragments;
pub mod geometry;
pub mod gravity;
pub mod ion_viscosity;
pub mod ionisation;
pub mod material;
pub mod mhd;
pub mod neighbours;
pub mod opacity;
pub mod order;
pub mod particles;
pub mod physics;
pub mod ragged;
pub mod rays;
pub mod resistivity;
pub mod simulation;
pub mod stencil;
pub mod strength;
pub mod surface;
pub mod team;
pub mod timestep;
pub mod two_temperature;

pub use geometry::Geometry;
pub use material::Material;
pub use particles::Particles;
pub use simulation::{Checkpoint, FloorRule, Numerics, SimError, Simulation, StepReport};
