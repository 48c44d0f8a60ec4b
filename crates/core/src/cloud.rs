//! Keeping the particle cloud healthy (spec §1.7).
//!
//! - **Insertion** where particles spread apart: a particle whose spacing has grown to
//!   `split_ratio` times its initial spacing (or its spacing when it was last split) is
//!   split in two along the direction in which its neighbours lie farthest. The line
//!   through the parent normal to that direction divides its cell in two, and each half
//!   takes the mass of its part of the cell (so both start at the parent's density) and
//!   the parent's velocity and energy: mass, momentum and energy are conserved exactly.
//!   The halves start a quarter of a spacing apart, about the parent's centre of mass, so
//!   that their cells together are close to the parent's and the neighbours' cells
//!   barely change
//!   (as in moving-mesh codes, e.g. AREPO); the cell-centroid regularisation then moves
//!   them apart over the next steps. A solid particle whose own volume `m/ρ` fills less
//!   than `1/split_ratio` of its cell is not split: its cell has grown because it flies
//!   apart from its neighbours (a fragment, a jet's particulate), not because its
//!   material stretched, and its halves would carry the cell's faces on a fraction of
//!   its mass (a shaped charge's jet particle split to a ninth of its mass in a cell 250
//!   times its volume took 50 km/s in two steps).
//! - **Merging** where particles crowd: two particles of the same body closer than
//!   `merge_fraction` times the smaller spacing, and still approaching, become one at their centre of mass, with
//!   the summed mass and momentum; the kinetic energy lost in the merge goes into internal
//!   energy, so total energy is conserved exactly. Solid particles are also merged once
//!   closer than `merge_fraction` of their nominal spacing `h0`, approaching or not: a
//!   solid is not regularised (its density is not its cell's), and in heavy shear — an
//!   eroding rod's nose, a crater's floor — its particles line up in rows a twentieth of
//!   a spacing apart, whose cells are so thin that they set a time step ten times too
//!   small. No compression a solid meets brings particles that close (it takes 25-fold),
//!   and a fresh split's halves lie 0.35 h0 apart.
//! - **Detached points**: a particle with neighbours in at most two of its eight sectors
//!   (a point that has come off a sharp corner) is merged into its nearest particle.
//!
//! Candidates are visited in index order and each particle takes part in at most one
//! change per pass, so the result does not depend on the thread count.

use crate::neighbours::NeighbourList;
use crate::particles::{ParticleInit, Particles};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CloudRules {
    /// Split a particle when h/h0 exceeds this (0 switches insertion off).
    pub split_ratio: f64,
    /// Merge two particles closer than this fraction of the smaller spacing (0: off).
    pub merge_fraction: f64,
    /// Merge detached points (neighbours in ≤ 2 sectors) into their nearest particle.
    pub remove_detached: bool,
}

impl Default for CloudRules {
    fn default() -> Self {
        CloudRules { split_ratio: 0.0, merge_fraction: 0.2, remove_detached: true }
    }
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct CloudCounts {
    pub inserted: u64,
    pub removed: u64,
}

/// Merges `b` into `a`, conserving mass, momentum and total energy.
pub fn merged(a: ParticleInit, b: ParticleInit) -> ParticleInit {
    let m = a.mass + b.mass;
    let (vx, vy) = ((a.mass * a.vx + b.mass * b.vx) / m, (a.mass * a.vy + b.mass * b.vy) / m);
    let ke = |q: &ParticleInit| 0.5 * q.mass * (q.vx * q.vx + q.vy * q.vy);
    let lost = ke(&a) + ke(&b) - 0.5 * m * (vx * vx + vy * vy);
    let volume = a.mass / a.rho + b.mass / b.rho;
    ParticleInit {
        material: a.material,
        body: a.body,
        mass: m,
        x: (a.mass * a.x + b.mass * b.x) / m,
        y: (a.mass * a.y + b.mass * b.y) / m,
        vx,
        vy,
        rho: m / volume,
        e: (a.mass * a.e + b.mass * b.e + lost) / m,
        h: (a.h * a.h + b.h * b.h).sqrt(),
        stress: std::array::from_fn(|k| (a.mass * a.stress[k] + b.mass * b.stress[k]) / m),
        eps_p: (a.mass * a.eps_p + b.mass * b.eps_p) / m,
        crack: (a.mass * a.crack + b.mass * b.crack) / m,
        ductile: (a.mass * a.ductile + b.mass * b.ductile) / m,
        burn: (a.mass * a.burn + b.mass * b.burn) / m,
        light: a.light.min(b.light),
        // The undisturbed volumes add, as the present ones do.
        rest_rho: if a.rest_rho > 0.0 && b.rest_rho > 0.0 {
            m / (a.mass / a.rest_rho + b.mass / b.rest_rho)
        } else {
            a.rest_rho
        },
        rest_p: (a.mass * a.rest_p + b.mass * b.rest_p) / m,
        rest_gamma: (a.mass * a.rest_gamma + b.mass * b.rest_gamma) / m,
        // The fluxes through the two cells add; the field and magnetic energy are the
        // merged cell's, set with it (the internal energy takes the difference).
        flux: a.flux + b.flux,
        bphi: (a.mass * a.bphi + b.mass * b.bphi) / m,
        emag: (a.mass * a.emag + b.mass * b.emag) / m,
        // The electrons keep their mean; the merge's heat is the ions'.
        e_electron: (a.mass * a.e_electron + b.mass * b.e_electron) / m,
        charge: (a.mass * a.charge + b.mass * b.charge) / m,
        e_ionisation: (a.mass * a.e_ionisation + b.mass * b.e_ionisation) / m,
        e_radiation: (a.mass * a.e_radiation + b.mass * b.e_radiation) / m,
    }
}

/// Separation of the two halves of a split particle, in spacings of the parent.
const SPLIT_SEPARATION: f64 = 0.25;

/// The two halves of `a`, split along the unit direction `(ex, ey)`, `d` apart; the
/// first takes the fraction `behind` of the mass and lies behind (towards −e).
pub fn split(a: ParticleInit, ex: f64, ey: f64, behind: f64, d: f64) -> [ParticleInit; 2] {
    let h = a.h * std::f64::consts::FRAC_1_SQRT_2;
    // Offsets −d(1−f) and +d f keep the centre of mass where it was.
    let (db, da) = (d * (1.0 - behind), d * behind);
    [
        ParticleInit { mass: behind * a.mass, flux: behind * a.flux, h, x: a.x - db * ex, y: a.y - db * ey, ..a },
        ParticleInit {
            mass: a.mass - behind * a.mass,
            flux: a.flux - behind * a.flux,
            h,
            x: a.x + da * ex,
            y: a.y + da * ey,
            ..a
        },
    ]
}

/// Direction in which the neighbours of `i` spread most (principal axis of their
/// offsets).
fn stretch_direction(p: &Particles, list: &NeighbourList, i: usize) -> (f64, f64) {
    let (mut sxx, mut sxy, mut syy) = (0.0, 0.0, 0.0);
    for &j in list.of(i) {
        let j = j as usize;
        if j >= p.len() {
            continue;
        }
        let (dx, dy) = (p.x[j] - p.x[i], p.y[j] - p.y[i]);
        sxx += dx * dx;
        sxy += dx * dy;
        syy += dy * dy;
    }
    let angle = 0.5 * (2.0 * sxy).atan2(sxx - syy);
    (angle.cos(), angle.sin())
}

/// Whether a solid particle of own volume `own` (m/ρ) in a cell of volume `cell` is a
/// fragment, not split however far its neighbours are: it fills less than
/// `1/split_ratio` of its cell.
fn is_fragment(own: f64, cell: f64, split_ratio: f64) -> bool {
    own * split_ratio < cell
}

/// One pass of merging, removal and splitting. `gas` marks the particles that are a gas;
/// `list` holds the stencils of the step
/// just taken (indices ≥ `p.len()` are boundary points and are skipped);
/// `fraction_behind(i, h_i, ex, ey)` is the part of particle i's cell behind the line
/// through it normal to `e` ([`crate::cells::fraction_behind`]).
///
/// `cell_volume` holds the particles' cell volumes (m³; m² planar), `gas` which have
/// their density from them.
///
/// Particles split only where none merged, in the whole cloud: `merged_anywhere` says
/// whether any did, given whether one here did (a distributed run's ranks agree on
/// it). Each half a split adds is appended, and its parent's place in the cloud's
/// order `(order, id)` pushed to `born`.
#[allow(clippy::too_many_arguments)]
pub fn maintain(
    p: &mut Particles,
    list: &NeighbourList,
    rules: &CloudRules,
    counts: &mut CloudCounts,
    gas: &[bool],
    cell_volume: &[f64],
    fraction_behind: impl Fn(usize, f64, f64, f64) -> f64,
    merged_anywhere: &mut dyn FnMut(bool) -> bool,
    born: &mut Vec<(u64, u64)>,
) {
    born.clear();
    let n = p.len();
    let f = rules.merge_fraction;
    let detached = |i: usize| rules.remove_detached && 8 - list.empty_sectors[i].count_ones() <= 2;
    // i and j, a distance d apart, are too close. Approaching: the two halves of a fresh
    // split (same velocity) are left alone.
    let crowded = |p: &Particles, i: usize, j: usize, d: f64| {
        let approaching = (p.x[j] - p.x[i]) * (p.vx[j] - p.vx[i]) + (p.y[j] - p.y[i]) * (p.vy[j] - p.vy[i]) < 0.0;
        f > 0.0 && ((d < f * p.h[i].min(p.h[j]) && approaching) || (!gas[i] && d < f * p.h0[i].min(p.h0[j])))
    };
    // The particles that could merge at all (in parallel): the merging below, in index
    // order, looks at these alone, and a particle none of whose neighbours is crowded
    // would not merge with whichever of them is nearest.
    let candidates: Vec<usize> = (0..n)
        .into_par_iter()
        .filter(|&i| {
            detached(i)
                || list.of(i).iter().map(|&j| j as usize).any(|j| {
                    j < n
                        && p.body[j] == p.body[i]
                        && crowded(p, i, j, ((p.x[j] - p.x[i]).powi(2) + (p.y[j] - p.y[i]).powi(2)).sqrt())
                })
        })
        .collect();
    let mut touched = vec![false; if candidates.is_empty() { 0 } else { n }];
    let mut remove = touched.clone();
    let mut changed = false;
    for i in candidates {
        if touched[i] {
            continue;
        }
        let mut nearest: Option<(f64, usize)> = None;
        for &j in list.of(i) {
            let j = j as usize;
            if j >= n || touched[j] || p.body[j] != p.body[i] {
                continue;
            }
            let d = ((p.x[j] - p.x[i]).powi(2) + (p.y[j] - p.y[i]).powi(2)).sqrt();
            if nearest.map_or(true, |(dn, jn)| d < dn || (d == dn && j < jn)) {
                nearest = Some((d, j));
            }
        }
        let Some((d, j)) = nearest else { continue };
        if crowded(p, i, j, d) || detached(i) {
            let q = merged(p.get(j), p.get(i));
            let h0 = (p.h0[i].powi(2) + p.h0[j].powi(2)).sqrt();
            p.set(j, q);
            p.h0[j] = h0;
            remove[i] = true;
            touched[i] = true;
            touched[j] = true;
            // Another rank's particle is counted by its own rank.
            if !p.halo[i] {
                counts.removed += 1;
            }
            changed = true;
        }
    }
    if changed {
        p.retain(&remove);
    }
    if rules.split_ratio > 0.0 && !merged_anywhere(changed) {
        // Nothing merged, so the indices are still the cells'.
        let fragment = |p: &Particles, i: usize| {
            !gas[i] && cell_volume.get(i).is_some_and(|&v| is_fragment(p.mass[i] / p.rho[i], v, rules.split_ratio))
        };
        for i in 0..p.len() {
            if p.h[i] > rules.split_ratio * p.h0[i] && !fragment(p, i) {
                let (ex, ey) = stretch_direction(p, list, i);
                let d = SPLIT_SEPARATION * p.h[i];
                let [a, b] = split(p.get(i), ex, ey, fraction_behind(i, p.h[i], ex, ey), d);
                born.push((p.order[i], p.id[i]));
                // The halves start afresh: each splits again only once it has spread by
                // another factor split_ratio.
                let h0 = a.h;
                p.set(i, a);
                p.h0[i] = h0;
                p.push(b);
                *p.h0.last_mut().expect("just pushed") = h0;
                // A half of another rank's particle is that rank's too.
                let halo = p.halo[i];
                *p.halo.last_mut().expect("just pushed") = halo;
                if !halo {
                    counts.inserted += 1;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(x: f64, vx: f64, m: f64, e: f64) -> ParticleInit {
        ParticleInit { material: 0, mass: m, x, y: 0.5 * x, vx, vy: -vx, rho: 2.0 * m, e, h: 0.1, ..Default::default() }
    }

    fn totals(ps: &[ParticleInit]) -> [f64; 5] {
        let mut t = [0.0; 5];
        for a in ps {
            t[0] += a.mass;
            t[1] += a.mass * a.vx;
            t[2] += a.mass * a.vy;
            t[3] += a.mass * (a.e + 0.5 * (a.vx * a.vx + a.vy * a.vy));
            t[4] += a.mass * a.x;
        }
        t
    }

    #[test]
    fn merge_conserves_mass_momentum_energy_and_centre_of_mass() {
        let (a, b) = (q(0.0, 3.0, 1.0, 2.0), q(0.1, -1.0, 3.0, 5.0));
        let before = totals(&[a, b]);
        let after = totals(&[merged(a, b)]);
        for k in 0..5 {
            assert!((before[k] - after[k]).abs() <= 1e-14 * before[k].abs().max(1.0), "total {k}");
        }
    }

    #[test]
    fn a_solid_that_fills_less_than_its_share_of_its_cell_is_a_fragment() {
        // Stretched twice along one direction, a continuum's own volume is still its
        // cell's; a particle flown apart from its neighbours fills a fraction of it.
        assert!(!is_fragment(1.0, 1.02, 2.0));
        assert!(!is_fragment(1.0, 1.99, 2.0));
        assert!(is_fragment(1.0, 2.01, 2.0));
        assert!(is_fragment(2.7e-9, 2.3e-7, 2.0));
    }

    #[test]
    fn split_conserves_mass_momentum_energy_and_centre_of_mass() {
        let a = q(0.3, 2.0, 1.5, 4.0);
        let before = totals(&[a]);
        let after = totals(&split(a, 0.6, 0.8, 0.3, 0.02));
        for k in 0..5 {
            assert!((before[k] - after[k]).abs() <= 1e-14 * before[k].abs().max(1.0), "total {k}");
        }
    }
}
