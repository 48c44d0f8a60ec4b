//! The ions' viscous stress `2 μ_v S` (spec §5, seed (61)–(65)), on the cells at the
//! step's end, with μ_v from [`crate::ion_viscosity`]. For a viscosity that varies
//! slowly, `∇·(2 μ S) = μ ∇²w + (μ/3) ∇(∇·w)`.
//!
//! **The vector Laplacian** `μ ∇²w`, which holds all of an incompressible shear, is
//! implicit (backward Euler) so that the step is not held to `ρ h²/μ_v`: across the
//! Voronoi faces, each velocity component apart,
//!
//! ```text
//!   m_i (w_i' − w_i*) = Δt Σ_f μ_f A_f (w_j' − w_i')/d_ij  −  Δt μ_i V_i (u_i'/r_i²) r̂
//! ```
//!
//! (`A_f` the face's area, `2π r l` in RZ, μ_f the harmonic mean; the last term the
//! ring's, `−μ u/r²` of the radial component in RZ). Across a wall `w_j'` is the
//! mirror's: the component along the wall's normal is odd (`−w_j'`: the wall holds it
//! at zero and takes its normal stress), the other even (no tangential stress, seed
//! (85)); a particle's own mirror adds `2c` to the diagonal of its odd component.
//!
//! **The compressive part** `(μ/3) ∇(∇·w)` is the gradient of an isotropic stress
//! `−q`, `q_i = −(μ_i/3) D_i`: explicit, from the step's start velocities `w`, before the
//! implicit solve (`w* = w + Δt F/m`). Each cell's divergence and the force are each
//! other's adjoints over the same faces,
//!
//! ```text
//!   V_i D_i = Σ_f (A_f/2) n_f·(w_k − w_i) + [RZ] 2π a_i u_i,
//!   F_i = −Σ_f (A_f/2) n_f (q_i + q_k) + [RZ] 2π a_i q_i r̂
//! ```
//!
//! (`k` the particle across, or its mirror in a wall; `a_i` the cell's meridional area,
//! `2π a_i = V_i/r_i`), so `Σ F·w = −Σ (μ/3) D² V`: the work is a dissipation. For a
//! Fourier mode the explicit part takes at most a third of what the implicit one does
//! (`(1 − c)/(1 + a)` with `c ≤ a/3`), so the pair is stable at any step. A face to the
//! vacuum or to what takes no part is left out: the velocity taken as the cell's own
//! there, the stress across it zero.
//!
//! The couplings are symmetric, so momentum is conserved (along the axis in RZ), and
//! the kinetic energy the two take is each particle's heat:
//!
//! ```text
//!   Q_i = ½ Σ_f Δt c_f |w_i' − w_j'|² + Δt μ_i V_i u_i'²/r_i² + ½ m_i |w_i' − w_i*|²
//!         + Δt (μ_i/3) D_i² V_i − ½ m_i |w_i* − w_i|²
//! ```
//!
//! (`c_f` the face's coupling, `w_j'` the mirror's across a wall; a wall's own mirror
//! adds `2c_f u_n'²`), so the total energy is conserved to the solver's tolerance (the
//! wall does no work: it does not move); the heat is the ions'. The last term, the
//! push's own kinetic energy, is second order in Δt and can make one particle's heat
//! negative at a large step; the sum is exact. No stress crosses a free surface
//! (traction free), the axis (its mirror is the ring term's) or into a solid.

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
    /// The compressive part: each cell's `V D` (m³/s; m²/s planar), `q` (Pa), and the
    /// velocity after it, `w*` (m/s).
    dilatation: Vec<f64>,
    q: Vec<f64>,
    pushed: [Vec<f64>; 2],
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
        let ViscousStep { system, ring, u, v, dilatation, q, pushed } = self;
        ring.clear();
        ring.extend((0..n).map(|i| {
            if rz && s.viscous[i] {
                let r = s.cells.volume[i] / (2.0 * PI * s.cells.area[i]);
                s.dt * s.mu[i] * s.cells.volume[i] / (r * r)
            } else {
                0.0
            }
        }));
        compressive_push(s, vx, vy, dilatation, q, pushed);
        let (vx0, vy0) = (&*vx, &*vy);
        // The same couplings for both components, but across a wall (its mirror images):
        // the component along the wall's normal is odd there (the wall holds it at zero),
        // the other even (no tangential stress); the ring's on the radial one only.
        let assemble = |system: &mut System, velocity: &[f64], component: usize| {
            system.assemble(n, |i, row| {
                let ring = if component == 0 { ring[i] } else { 0.0 };
                *row.diag = if s.viscous[i] { s.mass[i] + ring } else { 1.0 };
                *row.rhs = if s.viscous[i] { s.mass[i] * velocity[i] } else { velocity[i] };
                if !s.viscous[i] {
                    return;
                }
                let (xi, yi) = (pts.x[i], pts.y[i]);
                for f in s.cells.faces_of(i) {
                    let Some((source, point, signs)) = partner(s, f.neighbour) else { continue };
                    let d = (pts.x[point] - xi).hypot(pts.y[point] - yi);
                    let c = s.dt * harmonic(s.mu[i], s.mu[source]) * f.area / d;
                    match (source == i, signs[component] > 0.0) {
                        // Its own mirror: an even component passes nothing, an odd
                        // one `c (−x_i − x_i)`.
                        (true, true) => {}
                        (true, false) => *row.diag += 2.0 * c,
                        (false, true) => row.couple(source, c),
                        (false, false) => row.couple_mirrored(source, c),
                    }
                }
            });
        };
        // Each component's heat: its pairs' `½ |c| (x_i − sgn(c) x_j)²`, the diagonal's
        // own share (the ring's, a wall's own mirror's) and the jump from `w*`.
        let heat_of = |system: &System, x: &[f64], start: &[f64], i: usize| {
            let (mut pairs, mut own) = (0.0, system.diagonal(i) - s.mass[i]);
            for (c, j) in system.couplings(i) {
                pairs += c.abs() * (x[i] - c.signum() * x[j]).powi(2);
                own -= c.abs();
            }
            0.5 * pairs + own * x[i] * x[i] + 0.5 * s.mass[i] * (x[i] - start[i]).powi(2)
        };
        let [wx, wy] = &*pushed;
        heat.fill(0.0);
        for (component, start, out) in [(0, wx, &mut *u), (1, wy, &mut *v)] {
            assemble(system, start, component);
            system.solve(start)?;
            out.clear();
            out.extend_from_slice(system.solution());
            let (x, system) = (&*out, &*system);
            heat.par_iter_mut().enumerate().for_each(|(i, q)| {
                if s.viscous[i] {
                    *q += heat_of(system, x, start, i);
                }
            });
        }
        let (u, v) = (&*u, &*v);
        heat.par_iter_mut().enumerate().for_each(|(i, q)| {
            if s.viscous[i] {
                let push = (wx[i] - vx0[i]).powi(2) + (wy[i] - vy0[i]).powi(2);
                let compressive = s.dt * s.mu[i] / 3.0 * dilatation[i] * dilatation[i] / s.cells.volume[i];
                *q += compressive - 0.5 * s.mass[i] * push;
            }
        });
        vx[..n].copy_from_slice(u);
        vy[..n].copy_from_slice(v);
        Ok(())
    }
}

/// The viscous particle across face neighbour `k`: its index, the point's (a periodic
/// image or a wall's mirror of it), and the signs its velocity components are seen
/// with; `None` across the axis, the vacuum, or to (the mirror of) what takes no part,
/// whose side would miss the pair's reciprocal term.
fn partner(s: &Step, k: u32) -> Option<(usize, usize, [f64; 2])> {
    let pts = s.points;
    match across(pts, k, s.axisymmetric, s.viscous) {
        Across::Particle { source, point } => Some((source, point, [1.0, 1.0])),
        Across::Wall { point } => {
            let image = &pts.images[point - pts.n_real];
            let source = image.source as usize;
            s.viscous[source].then_some((source, point, image.s))
        }
        Across::Axis | Across::Vacuum | Across::Closed => None,
    }
}

/// The compressive part's explicit push (see the module's comment): each viscous
/// cell's `V D` into `dilatation`, its `q`, and `w* = w + Δt F/m` into `pushed`.
fn compressive_push(
    s: &Step,
    vx: &[f64],
    vy: &[f64],
    dilatation: &mut Vec<f64>,
    q: &mut Vec<f64>,
    pushed: &mut [Vec<f64>; 2],
) {
    let (rz, n) = (s.axisymmetric, s.points.n_real);
    let other = |k: u32| partner(s, k).map(|(source, _, signs)| (source, signs));
    let ring_area = |i: usize| if rz { 2.0 * PI * s.cells.area[i] } else { 0.0 };
    dilatation.clear();
    dilatation.par_extend((0..n).into_par_iter().map(|i| {
        if !s.viscous[i] {
            return 0.0;
        }
        let own: f64 = s
            .cells
            .faces_of(i)
            .iter()
            .filter_map(|f| {
                let (k, sign) = other(f.neighbour)?;
                Some(0.5 * f.area * (f.nx * (sign[0] * vx[k] - vx[i]) + f.ny * (sign[1] * vy[k] - vy[i])))
            })
            .sum();
        own + ring_area(i) * vx[i]
    }));
    q.clear();
    q.par_extend((0..n).into_par_iter().map(|i| {
        if s.viscous[i] {
            -s.mu[i] / 3.0 * dilatation[i] / s.cells.volume[i]
        } else {
            0.0
        }
    }));
    let q = &*q;
    let [wx, wy] = pushed;
    wx.clear();
    wy.clear();
    wx.extend_from_slice(&vx[..n]);
    wy.extend_from_slice(&vy[..n]);
    (wx, wy).into_par_iter().enumerate().for_each(|(i, (wx, wy))| {
        if !s.viscous[i] {
            return;
        }
        let (mut fx, mut fy) = (ring_area(i) * q[i], 0.0);
        for f in s.cells.faces_of(i) {
            if let Some((k, _)) = other(f.neighbour) {
                let stress = 0.5 * f.area * (q[i] + q[k]);
                fx -= stress * f.nx;
                fy -= stress * f.ny;
            }
        }
        *wx += s.dt * fx / s.mass[i];
        *wy += s.dt * fy / s.mass[i];
    });
}
