//! The thermoelectric terms of the electrons (spec §5): the thermal force in Ohm's law
//! (seed (74)) and the thermoelectric heat flux (81), with Braginskii's coefficients
//! ([`crate::braginskii`]), explicit over the step on the neighbours and cells of its
//! end. SI, `B = B φ̂` (RZ) or `B ẑ` (planar), `b = B/|B|`, `s = sign B`.
//!
//! **The field.** `E_T = R_T/(e n_e) = −(k/e) (β⊥ ∇T_e + β∧ b×∇T_e)`. Its β⊥ part
//! is `−(k/e) ∇(β⊥ T_e) + E''`, `E'' = (k/e) T_e ∇β⊥`: the gradient makes no field,
//! and its work on the current, `−(k/e) ∇·(β⊥ T_e j)` (∇·j = 0), is exactly undone by
//! the β⊥ part of the heat flux below, so both are left out and `E''` alone stands for
//! them (zero where β⊥ is uniform). On each face, Faraday's law on the cell
//! (`dΦ_i/dt = −∮E·dl`, `t = φ̂×n` the face's direction):
//!
//! ```text
//!   dΦ_i/dt = −Σ_f (F_f + E''_t l_f)
//!   F_f  = g B (T_i − T_j) l_f/d_f,        g = (k/e) β∧/|B|   (the β∧ part, −E∧_t l_f)
//!   E''_t = (k/e) T̄ ∇β⊥·t                 (T̄, ∇β⊥ the pair's means)
//! ```
//!
//! `F` is the Nernst effect, which carries the field down the temperature gradient at
//! `v_N = g ∇T` across each face: an advection of the flux, so the face takes `g B` of
//! its upwind (hotter) particle, donor-cell (first order; positive for sub-steps that
//! move at most half a cell's flux out).
//!
//! **The heat.** The flux `h^w = −(k T_e/e)(β⊥ j + β∧ b×j)`, `j = ∇×B/μ0`, less its
//! β⊥ part (above): with `ψ = r B` (`B` planar) `b×j = s ∇ψ/(μ0 r)`, so on a face
//!
//! ```text
//!   h∧·n = −(k/e) T_e c_f,   c_f = s β∧ (ψ_j − ψ_i)/(μ0 r_f d_f)   (s β∧ the pair's mean)
//! ```
//!
//! The heat rides the current, so the face takes the upwind particle's temperature,
//! donor-cell as the field.
//!
//! **Energy.** The field's energy `W_i = κ Φ_i²/(2μ0 m_i)` (κ = 2π RZ, 1 planar,
//! `Φ_i = m_i ψ_i`; see [`super::induction`]) changes by exactly `(κ/μ0) ψ̄_i ΔΦ_i`, ψ̄
//! the mean of a sub-step's start and end. A face that moves the flux `δ_f` from i to j
//! changes it by `(κ/μ0)(ψ̄_j − ψ̄_i) δ_f`, the work `j·E_T` there, which the pair's
//! electrons share; the heat flux moves energy between pairs. The total is conserved to
//! round-off.
//!
//! **Boundaries.** Nothing crosses a free surface (whose field the drive holds), a
//! wall (the electrodes' `E_r^T = 0`, seed (87), and no heat), the axis, or into a
//! particle that takes no part.

use super::implicit::{across, Across};
use super::points::EndOfStep;
use crate::braginskii::Electrons;
use crate::cells::Face;
use crate::conductivity::electron_hall_parameter;
use crate::mhd::MU0;
use crate::resistivity::{BOLTZMANN, ELECTRON_MASS, ELEMENTARY_CHARGE};
use rayon::prelude::*;
use std::f64::consts::PI;

/// Most flux (or heat) a sub-step may move out of a cell, as a fraction of it.
const COURANT: f64 = 0.5;

/// The step's inputs.
pub struct Step<'a> {
    pub at: EndOfStep<'a>,
    /// Electron density (m⁻³) and temperature (K) at every point.
    pub ne: &'a [f64],
    pub te: &'a [f64],
    /// Each particle's charge and field (T).
    pub charge: &'a [f64],
    pub field: &'a [f64],
    /// Each particle's electrons' heat capacity (J/K; J/(K m) planar).
    pub capacity: &'a [f64],
    /// Electron–neutral cross-section (m²) where the gas is partly ionised
    /// ([`crate::conductivity::electron_hall_parameter`]).
    pub neutral_cross_section: f64,
    pub dt: f64,
}

/// What a step did.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Report {
    pub substeps: usize,
}

/// A particle's frozen coefficients over the step.
#[derive(Clone, Copy, Debug, Default)]
struct Coefficients {
    /// `g = (k/e) β∧/|B|` (m²/(s K); zero where the particle takes no part), `s β∧`
    /// and β⊥.
    nernst: f64,
    cross: f64,
    beta: f64,
    /// ∇β⊥ (1/m) and ∇(g B) (m/(s K)).
    bx: f64,
    by: f64,
    gx: f64,
    gy: f64,
}

/// The workspace, kept between steps.
#[derive(Clone, Debug, Default)]
pub struct Thermoelectric {
    /// β⊥, ψ and `g B` (at the step's start) at every point.
    beta: Vec<f64>,
    psi: Vec<f64>,
    carried: Vec<f64>,
    /// Per particle: the coefficients, `m` (flux per ψ), ψ̄ of a sub-step, T_e, the
    /// rates and state of a sub-step's first stage, and the flux and heat it gives.
    coefficients: Vec<Coefficients>,
    mass: Vec<f64>,
    mean_psi: Vec<f64>,
    temperature: Vec<f64>,
    rate_field: Vec<f64>,
    rate_heat: Vec<f64>,
    stage_flux: Vec<f64>,
    stage_temperature: Vec<f64>,
    dflux: Vec<f64>,
    dheat: Vec<f64>,
}

impl Thermoelectric {
    /// One step: updates `flux` (T m²) and adds the electrons' gain (J; J/m planar) of
    /// each particle to `heat`.
    pub fn step(&mut self, s: &Step, flux: &mut [f64], heat: &mut [f64]) -> Report {
        let pts = s.at.points;
        let n = pts.n_real;
        let rz = s.at.axisymmetric;
        // t = φ̂ × n: φ̂ is −ẑ of the (r, z) plane.
        let sigma = if rz { -1.0 } else { 1.0 };
        let kappa = if rz { 2.0 * PI } else { 1.0 };
        const K_E: f64 = BOLTZMANN / ELEMENTARY_CHARGE;
        let source_of = |k: usize| if k < n { k } else { pts.images[k - n].source as usize };
        let radius = |i: usize| if rz { s.at.cells.volume[i] / (2.0 * PI * s.at.cells.area[i]) } else { 1.0 };
        let Thermoelectric {
            beta,
            psi,
            carried,
            coefficients: co,
            mass,
            mean_psi,
            temperature,
            rate_field,
            rate_heat,
            stage_flux,
            stage_temperature,
            dflux,
            dheat,
        } = self;
        mass.clear();
        mass.extend((0..n).map(|i| s.at.cells.area[i] / radius(i)));
        // Each particle's coefficients once; then β⊥, ψ and `g B` at every point (an
        // image takes its source's: all even across a mirror), and their gradients.
        co.clear();
        co.par_extend((0..n).into_par_iter().map(|i| {
            if !s.at.taking_part[i] || s.ne[i] <= 0.0 {
                return Coefficients::default();
            }
            let (tau, x) =
                electron_hall_parameter(s.ne[i], s.te[i].max(1.0), s.charge[i], s.field[i], s.neutral_cross_section);
            let e = Electrons::at_charge(s.charge[i]);
            let over_x = e.thermal_force_cross_over_x(x);
            Coefficients {
                nernst: BOLTZMANN * tau / ELECTRON_MASS * over_x,
                cross: ELEMENTARY_CHARGE * s.field[i] * tau / ELECTRON_MASS * over_x,
                beta: e.thermal_force(x),
                ..Coefficients::default()
            }
        }));
        let at_points = |v: &mut Vec<f64>, f: &(dyn Fn(usize) -> f64 + Sync)| {
            v.clear();
            v.par_extend((0..pts.x.len()).into_par_iter().map(|k| f(source_of(k))));
        };
        at_points(beta, &|i| co[i].beta);
        at_points(psi, &|i| if co[i].nernst > 0.0 { flux[i] / mass[i] } else { 0.0 });
        at_points(carried, &|i| co[i].nernst * s.field[i]);
        co.par_iter_mut().enumerate().for_each(|(i, c)| {
            if c.nernst > 0.0 {
                (c.bx, c.by) = s.at.stencils.gradient(s.at.list, i, beta);
                (c.gx, c.gy) = s.at.stencils.gradient(s.at.list, i, carried);
            }
        });
        temperature.clear();
        temperature.extend((0..n).map(|i| if s.at.taking_part[i] { s.te[i] } else { 0.0 }));
        // Each face of i to a particle j taking part: (j, its point, the face, d).
        let faces = |i: usize| {
            let (xi, yi) = (pts.x[i], pts.y[i]);
            s.at.cells.faces_of(i).iter().filter_map(move |f| match across(pts, f.neighbour, rz, s.at.taking_part) {
                Across::Particle { source, point } => {
                    let d = (pts.x[point] - xi).hypot(pts.y[point] - yi);
                    Some((source, point, f, d))
                }
                _ => None,
            })
        };
        // The flux the face moves from i to j per second, at the fields `flux`: `g B`
        // of the upwind particle, carried to the face by its gradient at the step's
        // start, held between the pair's values (second order where it is smooth).
        let moved = |flux: &[f64], i: usize, j: usize, point: usize, f: &Face, d: f64| {
            let drop = s.te[i] - s.te[point];
            let q = |k: usize| co[k].nernst * flux[k] / s.at.cells.area[k];
            let (up, at, down) = if drop > 0.0 { (i, i, j) } else { (j, point, i) };
            let slope = co[up].gx * (f.mx - pts.x[at]) + co[up].gy * (f.my - pts.y[at]);
            let (lo, hi) = (q(up).min(q(down)), q(up).max(q(down)));
            let nernst = (q(up) + slope).clamp(lo, hi) * drop * f.len / d;
            let (tx, ty) = (-sigma * f.ny, sigma * f.nx);
            let grad = 0.5 * ((co[i].bx + co[j].bx) * tx + (co[i].by + co[j].by) * ty);
            nernst + K_E * 0.5 * (s.te[i] + s.te[point]) * grad * f.len
        };
        // The heat's face coefficient `−(k/e) c_f A_f` (W/K): > 0 carries heat out of i.
        let heat_rate = |i: usize, j: usize, point: usize, f: &Face, d: f64| {
            let rf = if rz { f.mx } else { 1.0 };
            -K_E * 0.5 * (co[i].cross + co[j].cross) * (psi[point] - psi[i]) / (MU0 * rf * d) * f.area
        };
        // Sub-steps: at most COURANT of a cell's flux (Nernst) or heat out in one.
        let fastest = (0..n)
            .into_par_iter()
            .map(|i| {
                if !s.at.taking_part[i] {
                    return 0.0;
                }
                let (mut field_out, mut heat_out) = (0.0, 0.0);
                for (j, point, f, d) in faces(i) {
                    let drop = s.te[i] - s.te[point];
                    if drop > 0.0 {
                        field_out += co[i].nernst * drop * f.len / d;
                    }
                    heat_out += heat_rate(i, j, point, f, d).max(0.0);
                }
                let field = field_out / s.at.cells.area[i];
                let heat = if s.capacity[i] > 0.0 { heat_out / s.capacity[i] } else { 0.0 };
                field.max(heat)
            })
            .reduce(|| 0.0, f64::max);
        let substeps = ((s.dt * fastest / COURANT).ceil() as usize).max(1);
        let h = s.dt / substeps as f64;
        // Heun's two stages in each sub-step (convex in Euler's: positive as they are).
        let flux_rate = |fl: &[f64], i: usize| {
            if !s.at.taking_part[i] {
                return 0.0;
            }
            -faces(i).map(|(j, point, f, d)| moved(fl, i, j, point, f, d)).sum::<f64>()
        };
        let heat_flow = |t: &[f64], i: usize| {
            if !s.at.taking_part[i] {
                return 0.0;
            }
            -faces(i)
                .map(|(j, point, f, d)| {
                    let rate = heat_rate(i, j, point, f, d);
                    rate * if rate > 0.0 { t[i] } else { t[j] }
                })
                .sum::<f64>()
        };
        let warm = |t: f64, q: f64, c: f64| if c > 0.0 { t + q / c } else { t };
        for _ in 0..substeps {
            let (fl, t) = (&*flux, &*temperature);
            (0..n).into_par_iter().map(|i| (flux_rate(fl, i), heat_flow(t, i))).unzip_into_vecs(rate_field, rate_heat);
            stage_flux.clear();
            stage_flux.extend((0..n).map(|i| flux[i] + h * rate_field[i]));
            stage_temperature.clear();
            stage_temperature.extend((0..n).map(|i| warm(temperature[i], h * rate_heat[i], s.capacity[i])));
            let (f1, t1) = (&*stage_flux, &*stage_temperature);
            (0..n)
                .into_par_iter()
                .map(|i| (0.5 * h * (rate_field[i] + flux_rate(f1, i)), 0.5 * h * (rate_heat[i] + heat_flow(t1, i))))
                .unzip_into_vecs(dflux, dheat);
            mean_psi.clear();
            mean_psi.extend((0..n).map(|i| (flux[i] + 0.5 * dflux[i]) / mass[i]));
            // The electrons' share of the field's work on each face.
            let (fl, psi_mean) = (&*flux, &*mean_psi);
            dheat.par_iter_mut().enumerate().for_each(|(i, gain)| {
                if !s.at.taking_part[i] {
                    return;
                }
                for (j, point, f, d) in faces(i) {
                    let delta = 0.5 * h * (moved(fl, i, j, point, f, d) + moved(f1, i, j, point, f, d));
                    *gain -= 0.5 * kappa / MU0 * (psi_mean[j] - psi_mean[i]) * delta;
                }
            });
            for i in 0..n {
                flux[i] += dflux[i];
                heat[i] += dheat[i];
                temperature[i] = warm(temperature[i], dheat[i], s.capacity[i]);
            }
        }
        Report { substeps }
    }
}
