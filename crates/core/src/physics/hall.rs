//! The Hall term of Ohm's law (spec §5, seed (60)): `E_H = j×B/(e n_e)`, explicit over
//! the step on the neighbours and cells of its end. SI, `B = B φ̂` (RZ) or `B ẑ`
//! (planar), `j = ∇×B/μ0` in the plane.
//!
//! With `u_e = −j/(e n_e)` (the electrons' drift relative to the ions), `E_H = −u_e×B`:
//! the field is carried by the electrons, `∂B/∂t = ∇×(u_e×B) = −∇·(u_e B)` in the
//! plane (in RZ too: `B` is the density of the flux through the meridional plane). So
//! the Hall term is an advection of each particle's flux `Φ = B a` across its cell's
//! faces at the face's `u_e·n`, as the Nernst effect's ([`super::thermoelectric`]):
//!
//! ```text
//!   dΦ_i/dt = −Σ_f (ū_e·n)_f B_up l_f,     u_e = −j/(e n_e),   j = s (∂ψ/∂y, −∂ψ/∂x)/(μ0 r)
//! ```
//!
//! (`ψ = r B`, `B` planar; `s = −1` in RZ, where φ̂ is −ẑ of the (r, z) plane, `+1`
//! planar), `ū_e` the pair's mean from each particle's least-squares `∇ψ`, `B_up` the
//! upwind particle's (donor cell), in sub-steps that move at most half a cell's flux
//! out, Heun's stages in each. In RZ it reduces to
//! `∂B/∂t = ∂(B²/(e n_e μ0 r))/∂z + [∇(1/(e n_e)) × ∇(B²/(2μ0))]_φ`, planar to the
//! second term's z component: the field drifts along the axis, and across density
//! gradients.
//!
//! **Energy.** The Hall field does no work (`j·(j×B) = 0`): it moves the field's
//! energy about (its Poynting flux) and heats nothing, so the particles' internal
//! energies are left alone. The limited upwinding's diffusion makes the field's energy
//! change by a little (second order where smooth), which is not returned: the energy
//! balance carries it (measured in `hefp::pinch::hall_drift`). A face's share of it
//! cannot be handed to its pair instead, as the thermoelectric work is: face by face it
//! is the Poynting flux's, first order and of either sign, and it drove a cold
//! particle's energy negative.
//!
//! **Boundaries.** Nothing crosses a free surface (whose field the drive holds), a
//! wall (the electrodes' `E_r = 0`), the axis, or into a particle that takes no part.
//! The drift `u_e` is frozen over the step, at the field of its end.

use super::implicit::{across, Across};
use super::points::EndOfStep;
use crate::mhd::MU0;
use crate::resistivity::ELEMENTARY_CHARGE;
use rayon::prelude::*;
use std::f64::consts::PI;

/// Most flux a sub-step may move out of a cell, as a fraction of it.
const COURANT: f64 = 0.5;

/// The step's inputs.
pub struct Step<'a> {
    pub at: EndOfStep<'a>,
    /// Electron density (m⁻³) of each particle.
    pub ne: &'a [f64],
    pub dt: f64,
}

/// The workspace, kept between steps.
#[derive(Clone, Debug, Default)]
pub struct Hall {
    /// ψ and B at every point; per particle `m` (flux per ψ), the drift `u_e` (m/s),
    /// ∇B (T/m), and the state and rates of a sub-step.
    psi: Vec<f64>,
    field: Vec<f64>,
    mass: Vec<f64>,
    drift: Vec<(f64, f64)>,
    slope: Vec<(f64, f64)>,
    rate: Vec<f64>,
    stage: Vec<f64>,
    dflux: Vec<f64>,
}

impl Hall {
    /// One step: updates `flux` (T m²); returns the sub-steps taken.
    pub fn step(&mut self, s: &Step, flux: &mut [f64]) -> usize {
        let pts = s.at.points;
        let n = pts.n_real;
        let rz = s.at.axisymmetric;
        let sigma = if rz { -1.0 } else { 1.0 };
        let source_of = |k: usize| if k < n { k } else { pts.images[k - n].source as usize };
        let radius = |i: usize| if rz { s.at.cells.volume[i] / (2.0 * PI * s.at.cells.area[i]) } else { 1.0 };
        let Hall { psi, field, mass, drift, slope, rate, stage, dflux } = self;
        mass.clear();
        mass.extend((0..n).map(|i| s.at.cells.area[i] / radius(i)));
        let takes_part = |i: usize| s.at.taking_part[i] && s.ne[i] > 0.0;
        psi.clear();
        psi.par_extend((0..pts.x.len()).into_par_iter().map(|k| {
            let i = source_of(k);
            if takes_part(i) {
                flux[i] / mass[i]
            } else {
                0.0
            }
        }));
        field.clear();
        field.par_extend((0..pts.x.len()).into_par_iter().map(|k| {
            let i = source_of(k);
            if takes_part(i) {
                flux[i] / s.at.cells.area[i]
            } else {
                0.0
            }
        }));
        slope.clear();
        slope.par_extend((0..n).into_par_iter().map(|i| {
            if takes_part(i) {
                s.at.stencils.gradient(s.at.list, i, field)
            } else {
                (0.0, 0.0)
            }
        }));
        drift.clear();
        drift.par_extend((0..n).into_par_iter().map(|i| {
            if !takes_part(i) {
                return (0.0, 0.0);
            }
            let (gx, gy) = s.at.stencils.gradient(s.at.list, i, psi);
            let over = -1.0 / (ELEMENTARY_CHARGE * s.ne[i] * MU0 * radius(i));
            (over * sigma * gy, -over * sigma * gx)
        }));
        let (drift, slope) = (&*drift, &*slope);
        // Each face of i to a particle j taking part: (j, the face's speed u_e·n, l_f,
        // and the upwind particle's reconstruction `∇B·(m_f − x_up)` to the face).
        let faces = |i: usize| {
            let (xi, yi) = (pts.x[i], pts.y[i]);
            s.at.cells.faces_of(i).iter().filter_map(move |f| match across(pts, f.neighbour, rz, s.at.taking_part) {
                Across::Particle { source, point } if takes_part(source) => {
                    let (u, v) = (0.5 * (drift[i].0 + drift[source].0), 0.5 * (drift[i].1 + drift[source].1));
                    let speed = u * f.nx + v * f.ny;
                    let (up, x, y) = if speed > 0.0 { (i, xi, yi) } else { (source, pts.x[point], pts.y[point]) };
                    let reach = slope[up].0 * (f.mx - x) + slope[up].1 * (f.my - y);
                    Some((source, speed, f.len, reach))
                }
                _ => None,
            })
        };
        // The flux the face moves from i to j per second.
        let moved = |fl: &[f64], i: usize, j: usize, (speed, len, reach): (f64, f64, f64)| {
            let (up, down) = if speed > 0.0 { (i, j) } else { (j, i) };
            let b = |k: usize| fl[k] / s.at.cells.area[k];
            let (lo, hi) = (b(up).min(b(down)), b(up).max(b(down)));
            speed * len * (b(up) + reach).clamp(lo, hi)
        };
        let fastest = (0..n)
            .into_par_iter()
            .map(|i| {
                if takes_part(i) {
                    faces(i).map(|(_, u, l, _)| u.max(0.0) * l).sum::<f64>() / s.at.cells.area[i]
                } else {
                    0.0
                }
            })
            .reduce(|| 0.0, f64::max);
        let substeps = ((s.dt * fastest / COURANT).ceil() as usize).max(1);
        let h = s.dt / substeps as f64;
        let flux_rate = |fl: &[f64], i: usize| {
            if !takes_part(i) {
                return 0.0;
            }
            -faces(i).map(|(j, u, l, r)| moved(fl, i, j, (u, l, r))).sum::<f64>()
        };
        for _ in 0..substeps {
            let fl = &*flux;
            rate.clear();
            rate.par_extend((0..n).into_par_iter().map(|i| flux_rate(fl, i)));
            stage.clear();
            stage.extend((0..n).map(|i| flux[i] + h * rate[i]));
            let f1 = &*stage;
            dflux.clear();
            dflux.par_extend((0..n).into_par_iter().map(|i| 0.5 * h * (rate[i] + flux_rate(f1, i))));
            for i in 0..n {
                flux[i] += dflux[i];
            }
        }
        substeps
    }
}
