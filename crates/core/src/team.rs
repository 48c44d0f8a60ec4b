//! What the ranks of a distributed run must agree on inside a step, so that each steps
//! its share of the cloud as the whole cloud would be stepped on one machine.
//!
//! A rank holds its own particles and a halo of other ranks' around them, in the
//! cloud's order ([`crate::Particles::order`]), and steps them all; the halo is deep
//! enough that every quantity of its own particles is computed from the same points in
//! the same order as in a run on one machine, so it comes out bit for bit the same.
//! What a step takes from every particle is its length: the shortest of every rank's
//! own choice ([`Team::agree_step`]); every 20 steps the cells' grid and, every
//! `reorder_every`, the Morton curve are laid over the whole cloud's box and spacings
//! ([`Team::bounds`], [`Team::sum`]). A run on one machine is [`Alone`].

use crate::particles::Particles;
use crate::timestep::Choice;

pub trait Team {
    /// The step every rank takes: the shortest of the ranks' `local` choices (each over
    /// its own particles), ties to the particle first in the cloud's order, a
    /// particle's limit before a side's. Its `particle` is this rank's index of that
    /// particle where this rank holds it as its own, and none elsewhere.
    fn agree_step(&mut self, local: Choice, particles: &Particles) -> Choice;

    /// The box `[x0, y0, x1, y1]` (m) around every rank's `local` box.
    fn bounds(&mut self, local: [f64; 4]) -> [f64; 4];

    /// Every rank's `counts` summed, in place.
    fn sum(&mut self, counts: &mut [u64]);

    /// At the end of a step, before its last cells: the halo of `particles` (their
    /// search radii `search_factor` spacings) afresh from the particles' own ranks, so
    /// that the cells the step ends with serve the next step too.
    fn renew_halo(&mut self, _particles: &mut Particles, _search_factor: f64) {}

    /// Every rank's own particles, gathered into `whole` in the cloud's order, for a
    /// sum over the whole cloud (self-gravity, the drive's exterior); false where
    /// `particles` are the whole cloud (one machine).
    fn gather_whole(&mut self, _particles: &Particles, _whole: &mut Whole) -> bool {
        false
    }

    /// `Σ values[i]` over the particles every rank owns, exactly
    /// ([`crate::exact_sum`]): the same bits on any number of ranks.
    fn cloud_sum(&mut self, _particles: &Particles, values: &[f64]) -> f64 {
        crate::exact_sum::exact_sum(values.iter().copied())
    }

    /// Whether `flag` holds on any rank.
    fn any_rank(&mut self, flag: bool) -> bool {
        flag
    }
}

/// The whole cloud where it is spread over the ranks of a distributed run: every rank's
/// own particles' places `(x, y)` (m), masses (kg) and spacings (m), in the cloud's
/// order.
#[derive(Clone, Debug, Default)]
pub struct Whole {
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub mass: Vec<f64>,
    pub h: Vec<f64>,
}

/// A run on one machine: its own choice is everyone's.
pub struct Alone;

impl Team for Alone {
    fn agree_step(&mut self, local: Choice, _particles: &Particles) -> Choice {
        local
    }

    fn bounds(&mut self, local: [f64; 4]) -> [f64; 4] {
        local
    }

    fn sum(&mut self, _counts: &mut [u64]) {}
}
