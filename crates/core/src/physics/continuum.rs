//! Momentum and energy of a continuum — gas (seed (28)–(31)) and solid (seed (1)–(4)) —
//! in the conservative form of the particles' cells, with the stress `σ = −p I + S`:
//!
//! ```text
//!   m_i dw_i/dt = Σ_f A_f t*_f + α 2π a_i (p_i − S_θθ,i) r̂
//!   m_i dE_i/dt = Σ_f A_f t*_f·(w*_f − w_i) − α 2π a_i (p_i − S_θθ,i) u_i
//!   ρ_i = m_i / V_i                      (V_i, a_i: volume and planar area of the cell)
//! ```
//!
//! The sums run over the faces of particle i's cell ([`crate::cells`]), each shared with
//! one neighbour; `t*_f = σ*_nn n + σ*_nt t` is the traction of the interface state of
//! the pair, `w*_f` its velocity. Normal part: the acoustic two-shock state of
//! [`super::pair_flux`] between the two particles' normal stresses `p − n·S·n`, p and S
//! reconstructed to the pair's midpoint with their least-squares gradients (spec §1.3;
//! limited, second order); it carries the pair viscosity. Tangential part: the
//! acoustic state of the shear wave between the reconstructed `t·S·n`, with impedances
//! `ρ c_s`:
//!
//! ```text
//!   σ*_nt = (Z_R σ_L + Z_L σ_R + Z_L Z_R (v_R − v_L)) / (Z_L + Z_R),   σ = t·S·n
//!   v*    = (Z_L v_L + Z_R v_R + σ_R − σ_L) / (Z_L + Z_R)              (v the tangential velocity)
//! ```
//!
//! which is zero in a fluid. Where two bodies meet, a solid at least on one side, the
//! face is a free-slip contact ([`contact`]): no shear, and a normal traction that may
//! push but not pull (a contact under tension opens, and the bodies separate). The `α`
//! terms are the hoop force and work of a ring: with
//! them, a uniform stress exerts no force in RZ either, because
//! `Σ_f 2π r_f l_f n_f = 2π a_i r̂` for a closed polygon.
//!
//! The total energy `E + |w|²/2` changes by the face work `Σ_f A_f t*_f·w*_f / m`
//! alone; the integrator advances it and takes E as the difference, which keeps the
//! total exactly conserved in time as well (see `simulation::advance`). The stress
//! deviator's rate ([`super::stress`]) comes from the least-squares velocity gradient.
//!
//! MHD ([`crate::mhd`]): `p` is the total pressure `p_gas + B²/(2μ0)` on the faces
//! (and `c` the fast magnetosonic speed), the hoop term's `p` is `p_gas − B²/(2μ0)`
//! (the field's hoop tension), and a magnetised particle's internal energy is worked
//! by the faces' pressure less its own field's. A magnetic drive presses on the vacuum
//! faces with `B²/(2μ0)` of the surface field.
//!
//! Properties: a face flux leaves one particle and enters its neighbour, so momentum
//! (axial in RZ) and total energy are conserved to round-off; a closed cell feels no
//! force from a uniform stress and a uniform velocity does no work, so uniform states
//! stay uniform; density follows the particles' positions exactly, so shocks move at the
//! Rankine–Hugoniot speed.

use super::pair_flux::{interface, limited, piston, Side, Viscosity};
use super::points::Points;
use super::stress;
use crate::cells::{Cells, Face, VACUUM};
use crate::neighbours::NeighbourList;
use crate::stencil::{Stencils, MIN_CONDITION};
use rayon::prelude::*;
use std::f64::consts::PI;

/// `g += l (Δw ⊗ n)`: one face's share of the Green–Gauss velocity gradient
/// `[∂u/∂x, ∂u/∂y, ∂v/∂x, ∂v/∂y]`.
fn add_outer(g: &mut [f64; 4], l: f64, (du, dv): (f64, f64), (nx, ny): (f64, f64)) {
    g[0] += l * du * nx;
    g[1] += l * du * ny;
    g[2] += l * dv * nx;
    g[3] += l * dv * ny;
}

/// Largest pressure change reconstructed from a particle to a face, in units of the
/// particle's ρc² (for an ideal gas about 0.4 of its pressure).
const RECONSTRUCTION: f64 = 0.3;

/// A vacuum face shorter than this many spacings is a round-off sliver, not a free
/// surface, for a magnetic drive ([`crate::mhd`]).
const SURFACE_FACE: f64 = 1e-6;

/// A solid whose own volume `m/ρ` is below this fraction of its cell's flies almost
/// alone: its vacuum faces, drawn by vacuum points far from its matter, may expand it
/// (the release of its own stress) but not compress it.
const FLYING_ALONE: f64 = 0.1;

/// Time derivatives of every real particle.
#[derive(Clone, Debug, Default)]
pub struct Rates {
    pub ax: Vec<f64>,
    pub ay: Vec<f64>,
    pub de: Vec<f64>,
    /// Rate of specific total energy E + |w|²/2 (J/kg/s): the face work alone.
    pub de_total: Vec<f64>,
    /// Volume change rate over volume (1/s), for the time step.
    pub div: Vec<f64>,
    /// Volume change rate (m³/s; m²/s planar) from the interface velocities, vacuum
    /// faces included: the volume of a solid particle follows it (see
    /// `simulation::advance`).
    pub dvolume: Vec<f64>,
    /// Fastest approach of any pair (m/s), for the time step.
    pub approach: Vec<f64>,
    /// Rate of the stress deviator `[S_xx, S_yy, S_xy, S_θθ]` (Pa/s).
    pub ds: Vec<[f64; 4]>,
    /// Power delivered by the magnetic drive on the particle's vacuum faces (W; W/m
    /// planar), [`crate::mhd`].
    pub driven: Vec<f64>,
    /// The radius (x) of the particle's vacuum face nearest the axis, +∞ where it has
    /// none: where a magnetic drive presses on it (the time step's drive limit).
    pub exposed: Vec<f64>,
}

impl Rates {
    pub fn resize(&mut self, n: usize) {
        for v in [
            &mut self.ax,
            &mut self.ay,
            &mut self.de,
            &mut self.de_total,
            &mut self.div,
            &mut self.dvolume,
            &mut self.approach,
            &mut self.driven,
        ] {
            v.resize(n, 0.0);
        }
        self.ds.resize(n, [0.0; 4]);
        self.exposed.resize(n, f64::INFINITY);
    }
}

/// Whether points i and j belong to one continuum: the same body, or two gases (whose
/// faces are ordinary faces, not contacts).
fn one_continuum(pts: &Points, i: usize, j: usize) -> bool {
    pts.body[i] == pts.body[j] || (pts.gas[i] && pts.gas[j])
}

/// The least-squares velocity gradient `[∂u/∂x, ∂u/∂y, ∂v/∂x, ∂v/∂y]` of particle i
/// over the points of its stencil in its own continuum (zero where there are none).
/// Those points were not widened to a well-conditioned set, as the stencil was: where
/// they resolve a direction less well than a stencil must ([`MIN_CONDITION`]), the
/// gradient has no component along it. A spray particle sliding on a plate, its only
/// two own points ahead and behind it and 0.5 mm off its line, read −3.4 × 10⁶ /s of
/// compression across the line from their velocities, and its free faces, moving with
/// that gradient, crushed it to 85 times solid density.
fn own_velocity_gradient(list: &NeighbourList, pts: &Points, i: usize) -> [f64; 4] {
    let own = || list.of(i).iter().map(|&j| j as usize).filter(|&j| one_continuum(pts, i, j));
    let off = |j: usize| (pts.x[j] - pts.x[i], pts.y[j] - pts.y[i]);
    let (inv, _) = crate::stencil::inverse(&crate::stencil::moment_matrix(own().map(off)), MIN_CONDITION);
    let mut g = [0.0; 4];
    for j in own() {
        let [sx, sy] = crate::stencil::coefficient(&inv, off(j));
        let (du, dv) = (pts.vx[j] - pts.vx[i], pts.vy[j] - pts.vy[i]);
        g = [g[0] + sx * du, g[1] + sy * du, g[2] + sx * dv, g[3] + sy * dv];
    }
    g
}

/// Least-squares gradients of pressure, velocity and (outside gases) the stress deviator
/// at the real particles, then mirrored onto the images. The velocity's is its own
/// continuum's: across a contact the velocity jumps (the bodies slide and close), and a
/// free face extrapolates the gradient. A jet's stray particle flying alone towards a
/// plate, its stencil reaching the plate at rest, read −7 × 10⁵ /s of compression from
/// it and was crushed from 160 to 10⁴ kg/m³ in 47 steps before it touched anything.
pub fn gradients(list: &NeighbourList, st: &Stencils, pts: &mut Points) {
    let n = pts.n_real;
    let mut grad = std::mem::take(&mut pts.grad);
    let [gpx, gpy, gxx, gxy, gyx, gyy, rest @ ..] = &mut grad;
    let [sxxx, sxxy, syyx, syyy, sxyx, sxyy] = rest;
    let points = &*pts;
    let (p, vx, vy, gas) = (&points.p, &points.vx, &points.vy, &points.gas);
    let (sxx, syy, sxy) = (&points.sxx, &points.syy, &points.sxy);
    (&mut gpx[..n], &mut gpy[..n], &mut gxx[..n], &mut gxy[..n], &mut gyx[..n], &mut gyy[..n])
        .into_par_iter()
        .zip((&mut sxxx[..n], &mut sxxy[..n], &mut syyx[..n], &mut syyy[..n], &mut sxyx[..n], &mut sxyy[..n]))
        .enumerate()
        .for_each(|(i, ((a, b, c, d, e, f), s))| {
            (*a, *b) = st.gradient(list, i, p);
            if list.of(i).iter().all(|&j| one_continuum(points, i, j as usize)) {
                (*c, *d) = st.gradient(list, i, vx);
                (*e, *f) = st.gradient(list, i, vy);
            } else {
                [*c, *d, *e, *f] = own_velocity_gradient(list, points, i);
            }
            let (s0, s1, s2, s3, s4, s5) = s;
            if gas[i] {
                (*s0, *s1, *s2, *s3, *s4, *s5) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
            } else {
                (*s0, *s1) = st.gradient(list, i, sxx);
                (*s2, *s3) = st.gradient(list, i, syy);
                (*s4, *s5) = st.gradient(list, i, sxy);
            }
        });
    pts.grad = grad;
    pts.gradients_to_images();
}

/// A side of a contact is the flatter one when its normal's length is below this
/// fraction of the other's (flat 0.64, right-angled corner 0.90).
const FLATTER: f64 = 0.85;

/// One contact face's fluxes per unit face area, for particle i.
struct ContactFace {
    /// Traction on i (Pa).
    force: (f64, f64),
    /// `t*·(w* − w_i)` and `t*·w*` (W/m²).
    work: f64,
    flux: f64,
    /// Velocity of i's side of the face relative to i (m/s): its own tangential
    /// velocity, the interface's normal velocity.
    own: (f64, f64),
    approach: f64,
}

/// A free-slip contact between particle i and particle j of another body. The normal
/// is the bodies' interface — the flatter side's outward normal, or the mean of both
/// ([`contact_normals`]) — not the Voronoi face between the two particles: when the
/// bodies slide, the faces between offset rows tilt back and forth, and the sliding
/// speed projected on a tilted face would read as a collision (a block sliding at
/// 100 m/s on a slab lost 11 % of its speed that way). The acoustic state of the normal
/// stresses and velocities along `n_c` gives the pressure `p* ≥ 0` (a contact under
/// tension opens); it acts on the face's own area vector, so that a uniform pressure
/// still exerts no force; no shear. Energy flows with the common face velocity
/// `u* n_c + v_t n_t`, the same from both sides: `v_t` the tangential velocity of the
/// side holding less heat, so that the heat a tilted face's force makes or takes on the
/// sliding goes to the side holding more, all of it.
fn contact(pts: &Points, i: usize, j: usize, f: &Face, q: Viscosity) -> ContactFace {
    // The flatter side's normal where one is clearly flatter (a corner sliding on a
    // flat surface follows the surface), else the mean of both.
    let unit = |k: usize| {
        let (x, y) = (pts.contact_normal[0][k], pts.contact_normal[1][k]);
        let r = x.hypot(y);
        if r > 0.0 {
            (x / r, y / r, r)
        } else {
            (0.0, 0.0, 0.0)
        }
    };
    let ((ax, ay, ra), (bx, by, rb)) = (unit(i), unit(j));
    let (mx, my) = if ra > 0.0 && ra < FLATTER * rb {
        (ax, ay)
    } else if rb > 0.0 && rb < FLATTER * ra {
        (-bx, -by)
    } else {
        (ax - bx, ay - by)
    };
    let norm = mx.hypot(my);
    let (nx, ny) =
        if norm > 0.0 && (mx * f.nx + my * f.ny) > 0.5 * norm { (mx / norm, my / norm) } else { (f.nx, f.ny) };
    let normal_stress =
        |k: usize| pts.p[k] - (pts.sxx[k] * nx * nx + pts.syy[k] * ny * ny + 2.0 * pts.sxy[k] * nx * ny);
    let (ui, uj) = (pts.vx[i] * nx + pts.vy[i] * ny, pts.vx[j] * nx + pts.vy[j] * ny);
    let own = normal_stress(i);
    let left = Side { p: own, u: ui, rho: pts.rho[i], c: pts.c[i], s: pts.shock_slope[i] };
    let right = Side { p: normal_stress(j), u: uj, rho: pts.rho[j], c: pts.c[j], s: pts.shock_slope[j] };
    let (dp, mut du, approach) = interface(left, right, own, ui, q);
    let mut pstar = own + dp;
    if pstar < 0.0 {
        // Open: this side's face moves with the release of its own normal stress.
        pstar = 0.0;
        let z = left.rho * left.c;
        du = if z > 0.0 { own / z } else { 0.0 };
    }
    let (tx, ty) = (-ny, nx);
    // The force on the tilted face has a part along the interface, `f_t`, whose power
    // on the sliding, `f_t (v_tj − v_ti)`, is heat made (the force brakes the sliding)
    // or taken (it speeds it up) by a force free slip does not have; its sign changes as
    // the faces between offset rows tilt back and forth. All of it goes to the side
    // holding more heat above absolute zero: the common velocity is the other side's.
    // Halves took a shaped charge's copper apex, the products sliding over it, to
    // −1 150 K within 4 µs; shares by the heat each side holds, to 248 K by 6 µs. The
    // hotter side paying for the faces that take heat while the braking ones' went half
    // to each side made a one-way flow into the colder side: a fifth of the liner's
    // heating by 12 µs, and a cylinder test's products drained to their floor.
    let (vti, vtj) = (pts.vx[i] * tx + pts.vy[i] * ty, pts.vx[j] * tx + pts.vy[j] * ty);
    let vt = match pts.heat[i].total_cmp(&pts.heat[j]) {
        std::cmp::Ordering::Equal => 0.5 * (vti + vtj),
        std::cmp::Ordering::Less => vti,
        std::cmp::Ordering::Greater => vtj,
    };
    let common = ((ui + du) * nx + vt * tx, (ui + du) * ny + vt * ty);
    let force = (-pstar * f.nx, -pstar * f.ny);
    let dot = |a: (f64, f64), b: (f64, f64)| a.0 * b.0 + a.1 * b.1;
    ContactFace {
        force,
        work: dot(force, (common.0 - pts.vx[i], common.1 - pts.vy[i])),
        flux: dot(force, common),
        own: (du * nx, du * ny),
        approach,
    }
}

/// Outward normal of each particle's body where another body is within its stencil
/// (zero elsewhere): `m_i = −(1/N) Σ_j ê_ij` over the stencil's N points of i's own
/// body, the other bodies treated as vacuum. Its length measures how much of the
/// stencil's circle the body leaves open: about 2/π on a flat surface, more at a
/// corner (√8/π for a right angle), which is how [`contact`] tells the two sides apart.
/// Images get their sources', mirrored.
pub fn contact_normals(list: &NeighbourList, pts: &mut Points) {
    let n = pts.n_real;
    let (body, x, y) = (&pts.body, &pts.x, &pts.y);
    let [cx, cy] = &mut pts.contact_normal;
    (&mut cx[..n], &mut cy[..n]).into_par_iter().enumerate().for_each(|(i, (mx, my))| {
        (*mx, *my) = (0.0, 0.0);
        let stencil = list.of(i);
        if stencil.iter().all(|&j| body[j as usize] == body[i]) {
            return;
        }
        let (mut sx, mut sy, mut count) = (0.0, 0.0, 0usize);
        for &j in stencil.iter().filter(|&&j| body[j as usize] == body[i]) {
            let (dx, dy) = (x[j as usize] - x[i], y[j as usize] - y[i]);
            let d = dx.hypot(dy);
            sx += dx / d;
            sy += dy / d;
            count += 1;
        }
        if count > 0 {
            (*mx, *my) = (-sx / count as f64, -sy / count as f64);
        }
    });
    for (k, im) in pts.images.iter().enumerate() {
        let s = im.source as usize;
        pts.contact_normal[0][n + k] = im.s[0] * pts.contact_normal[0][s];
        pts.contact_normal[1][n + k] = im.s[1] * pts.contact_normal[1][s];
    }
}

pub struct Settings<'a> {
    pub axisymmetric: bool,
    pub viscosity: Viscosity,
    pub second_order: bool,
    /// Lowest interface pressure (Pa) per real particle's material.
    pub min_pressure: &'a [f64],
    pub mass: &'a [f64],
    /// Shear modulus (Pa) and hoop stress deviator S_θθ (Pa) of the real particles.
    pub shear: &'a [f64],
    pub sqq: &'a [f64],
    /// Magnetic field of the real particles (T; all zero without MHD) and the drive's
    /// pressure on free surfaces ([`crate::mhd`]).
    pub bphi: &'a [f64],
    pub surface: crate::mhd::SurfacePressure,
    /// Which free faces see the drive: those facing the vacuum outside the bodies; a
    /// hole's face holds its particle's own field's pressure instead.
    pub exterior: &'a super::exterior::Exterior,
}

/// The time derivatives of every real particle from the current points, cells and
/// gradients.
pub fn rates(cells: &Cells, pts: &Points, set: &Settings, out: &mut Rates) {
    let n = pts.n_real;
    out.resize(n);
    let g = &pts.grad;
    (
        &mut out.ax,
        &mut out.ay,
        &mut out.de,
        &mut out.de_total,
        &mut out.div,
        &mut out.dvolume,
        &mut out.approach,
        &mut out.ds,
        &mut out.driven,
        &mut out.exposed,
    )
        .into_par_iter()
        .enumerate()
        .for_each(|(i, (ax, ay, de, de_total, div, dvolume, approach, ds, driven, exposed))| {
            *exposed = f64::INFINITY;
            let (xi, yi, vxi, vyi, pi) = (pts.x[i], pts.y[i], pts.vx[i], pts.vy[i], pts.p[i]);
            let si = [pts.sxx[i], pts.syy[i], pts.sxy[i]];
            let (mut fx, mut fy, mut work, mut flux, mut dvol, mut wmax) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0f64);
            // Power of the magnetic drive on the vacuum faces (W; W/m planar).
            let mut drive = 0.0;
            // The particle's magnetic pressure: the internal energy is worked by the
            // faces' pressure less it (see the module's comment).
            let pb = crate::mhd::pressure(set.bphi[i]);
            // Volume rate of the vacuum faces' release (a solid's volume follows it).
            // For a solid flying almost alone the velocity field extrapolated to faces
            // far from its matter is its neighbours', not its own: a copper particle at
            // 1/280 of its cell, among a jet's spray, was compressed by its vacuum faces
            // (no work: its energy did not rise) as fast as its faces with the spray
            // expanded it (with work), and its internal energy ran down to −4.4 × 10⁷
            // J/kg over 280 steps until it and its neighbour blew up.
            let mut released = 0.0;
            let alone = set.mass[i] < FLYING_ALONE * pts.rho[i] * cells.volume[i];
            // The velocity gradient of the stress rate, Green–Gauss over the cell's faces
            // with the interface velocities, `∇w = (1/a) Σ_f l_f (w*_f − w_i) ⊗ n_f`: the
            // same face velocities as the work, so that the stress power Σ S:D equals
            // the work of the face tractions and elastic energy is neither made nor lost.
            let mut gg = [0.0f64; 4];
            for f in cells.faces_of(i) {
                if f.neighbour == VACUUM {
                    // Zero traction, no work. The face moves with the particle's
                    // least-squares velocity field extrapolated to it (a body spinning
                    // rigidly must not feel its surface as a shear) and the acoustic
                    // release of the particle's traction into vacuum:
                    // Δu_n = −σ_nn/(ρc), Δu_t = −σ_nt/(ρ c_s).
                    // Under gravity the traction released is the one extrapolated
                    // hydrostatically to the face, p + ρ g⃗·(x_f − x_i): a surface
                    // particle carrying the weight of its own half-row does not expand.
                    // Only as far as the particle's own pressure gradient agrees (the
                    // minmod of the two): a body in free fall has no gradient, and its
                    // faces must not feel gravity (a falling block would strain).
                    let (nx, ny, tx, ty) = (f.nx, f.ny, -f.ny, f.nx);
                    let (ex, ey) = (f.mx - xi, f.my - yi);
                    let (lx, ly) = (g[2][i] * ex + g[3][i] * ey, g[4][i] * ex + g[5][i] * ey);
                    let weight = if pts.gravity[0].is_empty() {
                        0.0
                    } else {
                        let hydrostatic = pts.rho[i] * (pts.gravity[0][i] * ex + pts.gravity[1][i] * ey);
                        limited(hydrostatic, g[0][i] * ex + g[1][i] * ey)
                    };
                    // A liquid that cavitates carries no tension to release either.
                    let released_p = (pi + weight).max(set.min_pressure[i]);
                    let snn = si[0] * nx * nx + si[1] * ny * ny + 2.0 * si[2] * nx * ny - released_p;
                    let snt = (si[1] - si[0]) * nx * ny + si[2] * (nx * nx - ny * ny);
                    let zn = pts.rho[i] * pts.c[i];
                    let zs = pts.rho[i] * pts.cs[i];
                    let mut dun = if zn > 0.0 { -snn / zn } else { 0.0 };
                    let dut = if zs > 0.0 { -snt / zs } else { 0.0 };
                    // A magnetic drive presses on the free surface ([`crate::mhd`]):
                    // the face moves with the release to that pressure, or, where it
                    // pushes harder than the particle, with the strong-shock piston.
                    // Not on the slivers that round-off leaves where a face was cut on
                    // one side only (10⁻¹⁶ to 10⁻¹⁴ spacings long, inside a body too,
                    // where the current's 1/r² would be read at their radius).
                    let spacing = cells.area[i].sqrt();
                    let surface = f.len > SURFACE_FACE * spacing;
                    let outside = surface && set.exterior.faces_outside((xi, yi), spacing, (nx, ny));
                    let p_ext = match (surface, outside) {
                        (true, true) => set.surface.at(f.mx),
                        (true, false) => crate::mhd::pressure(set.bphi[i]),
                        (false, _) => 0.0,
                    };
                    if outside {
                        *exposed = exposed.min(f.mx);
                    }
                    if p_ext > 0.0 {
                        let side = Side { p: -snn, u: 0.0, rho: pts.rho[i], c: pts.c[i], s: pts.shock_slope[i] };
                        let (push, w) = piston(side, p_ext, set.viscosity);
                        dun = if w > 0.0 {
                            push
                        } else if zn > 0.0 {
                            -(snn + p_ext) / zn
                        } else {
                            0.0
                        };
                        wmax = wmax.max(w);
                    }
                    let (dux, duy) = (lx + dun * nx + dut * tx, ly + dun * ny + dut * ty);
                    add_outer(&mut gg, f.len, (dux, duy), (nx, ny));
                    let opening = dux * nx + duy * ny;
                    released += f.area * if alone { opening.max(0.0) } else { opening };
                    if p_ext > 0.0 {
                        let (fnx, fny) = (-p_ext * f.area * nx, -p_ext * f.area * ny);
                        fx += fnx;
                        fy += fny;
                        // The drive pushes the particle as a whole: it works on its
                        // motion. A face speed of its own would heat or cool the thin
                        // surface layer without changing its volume: with the piston's,
                        // a shell's surface layer went to 2 MK at a tenth of the shell's
                        // density; with the velocity field extrapolated to the face, a
                        // corner at an electrode lost all its energy in 10² steps. Only
                        // a magnetised particle, whose internal energy follows its own
                        // equation, takes the gas's share of the drive's work on its own
                        // half-cell's compression (the drive less its field: a halo's
                        // pressure on a truncated Bennett pinch).
                        let own = if pb > 0.0 { (1.0 - pb / p_ext) * (fnx * lx + fny * ly) } else { 0.0 };
                        work += own;
                        let power = fnx * vxi + fny * vyi + own;
                        flux += power;
                        drive += power;
                    }
                    continue;
                }
                let j = f.neighbour as usize;
                if !one_continuum(pts, i, j) {
                    let c = contact(pts, i, j, f, set.viscosity);
                    fx += f.area * c.force.0;
                    fy += f.area * c.force.1;
                    work += f.area * c.work;
                    flux += f.area * c.flux;
                    dvol += f.area * (c.own.0 * f.nx + c.own.1 * f.ny);
                    add_outer(&mut gg, f.len, c.own, (f.nx, f.ny));
                    wmax = wmax.max(c.approach);
                    continue;
                }
                let (dx, dy) = (pts.x[j] - xi, pts.y[j] - yi);
                let (nx, ny) = (f.nx, f.ny);
                let (tx, ty) = (-ny, nx);
                let sj = [pts.sxx[j], pts.syy[j], pts.sxy[j]];
                // Normal and shear stress of each side on the face: n·S·n and t·S·n.
                let nn = |s: [f64; 3]| s[0] * nx * nx + s[1] * ny * ny + 2.0 * s[2] * nx * ny;
                let tn = |s: [f64; 3]| (s[1] - s[0]) * nx * ny + s[2] * (nx * nx - ny * ny);
                let half = |gi: f64, gj: f64, di: f64| (0.5 * limited(gi, di), 0.5 * limited(gj, di));
                // The deviator of each side at the midpoint, limited as the pressure
                // below. Taken at the particles it leaves a jump of h ∇S at every face,
                // which the acoustic states turn into face velocities: a disk holding a
                // residual stress in equilibrium lost 57 % of its S:S in 200 steps (42 %
                // with the reconstruction), and spinning, its rim tore.
                let (mut sl, mut sr) = (si, sj);
                // Between two fluids (no deviator on either side) there is nothing to
                // reconstruct: the limiter of a zero jump gives zero.
                if set.second_order && (si != [0.0; 3] || sj != [0.0; 3]) {
                    for k in 0..3 {
                        let (gx, gy) = (6 + 2 * k, 7 + 2 * k);
                        let (a, b) = half(g[gx][i] * dx + g[gy][i] * dy, g[gx][j] * dx + g[gy][j] * dy, sj[k] - si[k]);
                        sl[k] += a;
                        sr[k] -= b;
                    }
                }
                let own = pi - nn(si);
                let (mut pl, mut pr) = (pi - nn(sl), pts.p[j] - nn(sr));
                let (mut vxl, mut vyl, mut vxr, mut vyr) = (vxi, vyi, pts.vx[j], pts.vy[j]);
                if set.second_order {
                    // Under gravity the part of the pressure that departs from each
                    // side's hydrostatic gradient ρ g⃗ is what is reconstructed and
                    // limited: a body at rest has none, so its faces see p_l = p_r, also
                    // at a pressure maximum (a planet's centre) and at a mirror, whose
                    // image's gravity is mirrored (a wall under a column then carries its
                    // weight). Without gravity the weights are zero and this is the
                    // plain reconstruction.
                    let (wi, wj) = if pts.gravity[0].is_empty() {
                        (0.0, 0.0)
                    } else {
                        let [gx, gy] = &pts.gravity;
                        (pts.rho[i] * (gx[i] * dx + gy[i] * dy), pts.rho[j] * (gx[j] * dx + gy[j] * dy))
                    };
                    let (a, b) = half(
                        g[0][i] * dx + g[1][i] * dy - wi,
                        g[0][j] * dx + g[1][j] * dy - wj,
                        pts.p[j] - pi - 0.5 * (wi + wj),
                    );
                    let (dpl, dpr) = (a + 0.5 * wi, b + 0.5 * wj);
                    let (a, b) = half(g[2][i] * dx + g[3][i] * dy, g[2][j] * dx + g[3][j] * dy, vxr - vxl);
                    vxl += a;
                    vxr -= b;
                    let (a, b) = half(g[4][i] * dx + g[5][i] * dy, g[4][j] * dx + g[5][j] * dy, vyr - vyl);
                    vyl += a;
                    vyr -= b;
                    // The reconstructed pressures. In a pair moving apart, at most
                    // RECONSTRUCTION ρc² either way: a cold, thin particle expanding
                    // beside a steep rise of pressure must not see the neighbour's
                    // pressure at its own face, or it would do more work than its
                    // internal energy holds. In a pair closing, a shock's heating rules
                    // and nothing is bounded, unless both sides are pressureless (c = 0:
                    // cavitated water, cold dust): their face's impedance is then only
                    // the viscosity's ρ q₂ s w/2, and a jump reconstructed there (its two
                    // weights ρ g⃗·d differing) drove a spray's face at 10⁶ m/s. There
                    // the bound is RECONSTRUCTION ρ (q₂ s w/2)², w the approach of the
                    // reconstructed velocities, so that the jump moves the face by at
                    // most about w.
                    let apart = (pts.vx[j] - vxi) * dx + (pts.vy[j] - vyi) * dy > 0.0;
                    let w = ((vxl - vxr) * nx + (vyl - vyr) * ny).max(0.0);
                    let pressureless = pts.c[i] == 0.0 && pts.c[j] == 0.0;
                    let bound = |k: usize| {
                        let speed = if apart {
                            pts.c[k]
                        } else if pressureless {
                            set.viscosity.quadratic * 0.5 * pts.shock_slope[k] * w
                        } else {
                            f64::INFINITY
                        };
                        RECONSTRUCTION * pts.rho[k] * speed * speed
                    };
                    let (ci, cj) = (bound(i), bound(j));
                    // max/min, not clamp: a broken state (negative density) must
                    // reach the health check, not panic here.
                    pl += dpl.max(-ci).min(ci);
                    pr -= dpr.max(-cj).min(cj);
                }
                let ui = vxi * nx + vyi * ny;
                let left = Side { p: pl, u: vxl * nx + vyl * ny, rho: pts.rho[i], c: pts.c[i], s: pts.shock_slope[i] };
                let right = Side { p: pr, u: vxr * nx + vyr * ny, rho: pts.rho[j], c: pts.c[j], s: pts.shock_slope[j] };
                let (dp, du, w) = interface(left, right, own, ui, set.viscosity);
                let pstar = (own + dp).max(set.min_pressure[i]);
                // Shear: the acoustic state of the tangential wave (zero in a fluid).
                // A magnetised gas's rows may slide past each other freely (no shear
                // wave), but they must not do so unchecked: a row displaced along a
                // field's gradient keeps its cell's area, so its field, and the hoop
                // force then pushes it on (rows of a Bennett pinch alternated ±250 m/s
                // after 10 Alfvén times). A shear impedance ρ α v_A damps that mode at the
                // particles' scale ([`crate::mhd`]'s `SLIDING`).
                let shear_speed = |k: usize| pts.cs[k] + crate::mhd::SLIDING * pts.va[k];
                let (zl, zr) = (pts.rho[i] * shear_speed(i), pts.rho[j] * shear_speed(j));
                let (vl, vr) = (vxl * tx + vyl * ty, vxr * tx + vyr * ty);
                let (taul, taur) = (tn(sl), tn(sr));
                let vti = vxi * tx + vyi * ty;
                let (tau, dvt) = if zl + zr > 0.0 {
                    (
                        (zr * taul + zl * taur + zl * zr * (vr - vl)) / (zl + zr),
                        (zl * (vl - vti) + zr * (vr - vti) + taur - taul) / (zl + zr),
                    )
                } else {
                    (0.5 * (taul + taur), 0.5 * (vl + vr) - vti)
                };
                fx += f.area * (-pstar * nx + tau * tx);
                fy += f.area * (-pstar * ny + tau * ty);
                work += f.area * (-(pstar - pb) * du + tau * dvt);
                flux += f.area * (-pstar * (ui + du) + tau * (vti + dvt));
                dvol += f.area * du;
                let (du_x, du_y) = (du * nx + dvt * tx, du * ny + dvt * ty);
                add_outer(&mut gg, f.len, (du_x, du_y), (nx, ny));
                wmax = wmax.max(w);
            }
            let hoop = if set.axisymmetric { vxi / xi } else { 0.0 };
            if set.axisymmetric {
                let ring = 2.0 * PI * cells.area[i];
                // The field's hoop tension: T_θθ = +p_B against the gas's −p (the face
                // pressure pi holds both).
                let hoop_stress = pi - set.sqq[i] - 2.0 * pb;
                fx += ring * hoop_stress;
                work -= ring * (pi - pb - set.sqq[i]) * vxi;
                dvol += ring * vxi;
            }
            let m = set.mass[i];
            *ax = fx / m;
            *ay = fy / m;
            *de = work / m;
            *de_total = flux / m;
            // Relative to the volume the density is m/V of: a gas's cell, but a solid's
            // own volume, which for a particle flying almost alone is far smaller than
            // the cell its vacuum points draw (a jet's stray particle went to ρ < 0
            // within the volume limit of its cell).
            *div = dvol * pts.rho[i] / m;
            *dvolume = dvol + released;
            *approach = wmax;
            *driven = drive;
            *ds = if set.shear[i] > 0.0 {
                stress::rate(gg.map(|v| v / cells.area[i]), hoop, [si[0], si[1], si[2], set.sqq[i]], set.shear[i])
            } else {
                [0.0; 4]
            };
        });
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::neighbours::{select_brute_force, SelectionRule};

    /// A square lattice, 12 × 12 at 1 mm: a solid slab below y = 6 mm in a linear
    /// velocity field, another solid at rest above it. Along the interface the stencils
    /// reach across; each particle's velocity gradient is its own body's, exactly
    /// (a linear field is fitted exactly), where the whole stencil's is not.
    #[test]
    fn the_velocity_gradient_is_the_own_bodys_across_a_contact() {
        let (n, h) = (12, 1e-3);
        let mut pts = Points::default();
        for k in 0..n * n {
            let (x, y) = ((k % n) as f64 * h, (k / n) as f64 * h);
            let below = y < 6e-3;
            pts.x.push(x);
            pts.y.push(y);
            pts.vx.push(if below { 100.0 + 2e4 * x - 3e4 * y } else { 0.0 });
            pts.vy.push(if below { -50.0 + 1e4 * x + 4e4 * y } else { 0.0 });
            pts.body.push(u32::from(!below));
            pts.gas.push(false);
        }
        pts.n_real = n * n;
        let rule = SelectionRule { search_factor: 3.0, stencil_factor: 2.05, min_neighbours: 9 };
        let list = select_brute_force(&pts.x, &pts.y, &vec![h; n * n], &rule);
        let mut st = Stencils::default();
        st.build(&list, &pts.x, &pts.y);
        let mut mixed = 0;
        for i in (0..n * n).filter(|&i| pts.body[i] == 0) {
            let g = own_velocity_gradient(&list, &pts, i);
            for (got, want) in g.iter().zip([2e4, -3e4, 1e4, 4e4]) {
                assert!((got - want).abs() < 1e-9 * 4e4, "particle {i}: {g:?}");
            }
            if list.of(i).iter().any(|&j| pts.body[j as usize] != 0) {
                mixed += 1;
                let (_, whole) = st.gradient(&list, i, &pts.vy);
                assert!((whole - 4e4).abs() > 1e3, "particle {i}: the whole stencil's ∂v/∂y {whole}");
            }
        }
        assert!(mixed >= n, "only {mixed} stencils reach across");
    }

    /// The spray particle of [`own_velocity_gradient`]'s comment, at the origin on a
    /// plate at rest (1 mm lattice below y = −1.9 mm), with its two own points ahead and
    /// behind it, the one behind 0.49 mm off the line, at the velocities the gallery's
    /// shaped charge gave them (relative to it). No component of the gradient may exceed
    /// the largest difference quotient |Δv|/d of those points (4.3 × 10⁵ /s): a fit
    /// through two nearly aligned points read −3.4 × 10⁶ /s across their line.
    #[test]
    fn two_nearly_aligned_own_points_give_no_gradient_across_their_line() {
        let mut pts = Points::default();
        let mut add = |x: f64, y: f64, v: (f64, f64), body: u32| {
            pts.x.push(x);
            pts.y.push(y);
            pts.vx.push(v.0);
            pts.vy.push(v.1);
            pts.body.push(body);
            pts.gas.push(false);
        };
        add(0.0, 0.0, (2600.0, 200.0), 0);
        add(4.54e-3, 0.02e-3, (2140.0, 40.0), 0);
        add(-3.96e-3, 0.49e-3, (1930.0, -1378.0), 0);
        for k in 0..15 * 4 {
            add((k % 15) as f64 * 1e-3 - 7e-3, -1.9e-3 - (k / 15) as f64 * 1e-3, (0.0, 0.0), 1);
        }
        let n = pts.x.len();
        pts.n_real = n;
        let mut h = vec![1e-3; n];
        h[..3].fill(2e-3);
        let rule = SelectionRule { search_factor: 3.0, stencil_factor: 2.05, min_neighbours: 9 };
        let list = select_brute_force(&pts.x, &pts.y, &h, &rule);
        assert_eq!(list.of(0).iter().filter(|&&j| pts.body[j as usize] == 0).count(), 2, "{:?}", list.of(0));
        let bound = [1, 2]
            .iter()
            .map(|&j| (pts.vx[j] - pts.vx[0]).hypot(pts.vy[j] - pts.vy[0]) / pts.x[j].hypot(pts.y[j]))
            .fold(0.0, f64::max);
        let g = own_velocity_gradient(&list, &pts, 0);
        assert!(g.iter().all(|c| c.abs() <= bound), "gradient {g:?}, bound {bound:.3e} /s");
    }

    /// A contact face tilted 25° from the bodies' interface, one way and then the other,
    /// copper (cold, little heat) below, detonation products (hot) above sliding past it
    /// at 200 m/s, under 14 GPa. Tilted one way the face's force along the interface
    /// speeds the sliding up, and the kinetic energy it makes (`−f_t (v_tj − v_ti) > 0`)
    /// is paid by the products alone; tilted the other way it brakes the sliding, and
    /// its heat goes to the products alone. Either way the copper's work is the normal
    /// part's, the two sides' fluxes cancel (energy is conserved) and the products' work
    /// holds the rest. Shares by the heat each side holds (1 : 15) took a shaped charge's
    /// apex from 790 K to 250 K within 2 µs.
    #[test]
    fn the_hotter_side_takes_the_sliding_heat_of_a_tilted_contact_face() {
        let two = |a: f64, b: f64| vec![a, b];
        let pts = Points {
            n_real: 2,
            x: two(0.0, 0.0),
            y: two(0.0, 5e-4),
            vx: two(-214.0, -14.0),
            vy: two(-5.0, 3.0),
            p: two(1.36e10, 1.35e10),
            rho: two(9716.0, 2400.0),
            c: two(5000.0, 6000.0),
            shock_slope: two(1.489, 1.3),
            sxx: two(0.0, 0.0),
            syy: two(0.0, 0.0),
            sxy: two(0.0, 0.0),
            cs: two(2300.0, 0.0),
            va: two(0.0, 0.0),
            body: vec![0, 1],
            gas: vec![false, true],
            heat: two(1.39, 20.6),
            // Both flat (2/π): the interface normal is their mean, +y.
            contact_normal: [two(0.0, 0.0), two(0.64, -0.64)],
            ..Points::default()
        };
        let q = Viscosity { linear: 1.0, quadratic: 1.0 };
        for tilt in [25f64, -25.0] {
            let (s, c) = tilt.to_radians().sin_cos();
            let face = |sign: f64, neighbour: u32| Face {
                neighbour,
                area: 1e-6,
                nx: sign * s,
                ny: sign * c,
                mx: 0.0,
                my: 2.5e-4,
                len: 1e-3,
            };
            let (copper, products) = (contact(&pts, 0, 1, &face(1.0, 1), q), contact(&pts, 1, 0, &face(-1.0, 0), q));
            // Along the interface normal (+y) the copper's face moves with `own`, its
            // normal part; the rest of its work would be its share of the sliding.
            let normal_work = copper.force.0 * copper.own.0 + copper.force.1 * copper.own.1;
            assert!(
                (copper.work - normal_work).abs() <= 1e-12 * normal_work.abs(),
                "tilt {tilt}°: copper's work {:.6e} against its normal part {normal_work:.6e}",
                copper.work
            );
            assert!(
                (copper.flux + products.flux).abs() <= 1e-12 * copper.flux.abs(),
                "tilt {tilt}°: fluxes {:.6e} and {:.6e}",
                copper.flux,
                products.flux
            );
            // The face's whole sliding heat, `f_t (v_tj − v_ti)` with the interface along x:
            // negative where the force speeds the sliding up (25°), positive where it
            // brakes it (−25°). The products' work beyond its normal part is all of it.
            let products_normal = products.force.0 * products.own.0 + products.force.1 * products.own.1;
            let sliding = products.work - products_normal;
            let heat = products.force.0 * (pts.vx[0] - pts.vx[1]);
            assert!(
                heat.abs() > 1e-3 * products_normal.abs() && (heat > 0.0) == (tilt < 0.0),
                "tilt {tilt}°: the face's sliding heat {heat:.6e}"
            );
            assert!(
                (sliding - heat).abs() <= 1e-9 * heat.abs(),
                "tilt {tilt}°: the products' share {sliding:.6e} against the face's sliding heat {heat:.6e}"
            );
        }
    }

    /// A copper particle at rest with no stress, its cell a lone particle's 16-gon (area
    /// h²), its velocity gradient `∇w = (D/2) I` read from neighbours elsewhere. Its
    /// vacuum faces move with that field, and their release through the closed polygon
    /// is exactly `Σ_f l_f (∇w · (x_f − x_i))·n_f = D h²` (the divergence theorem; the
    /// midpoint rule is exact for a linear field). Filling its cell (m = ρ V), the
    /// particle's volume follows that rate in both directions, and so it does at twice
    /// [`FLYING_ALONE`]. Flying almost alone (m/ρ = V/280, the gallery's spray particle)
    /// it expands at the same rate, but the converging field may not compress it.
    #[test]
    fn a_solid_flying_almost_alone_is_expanded_but_not_compressed_by_its_vacuum_faces() {
        use crate::cells::CutPoints;
        use crate::neighbours::CellGrid;
        let (h, rho) = (1e-3, 8930.0);
        let rule = SelectionRule { search_factor: 3.0, stencil_factor: 2.05, min_neighbours: 9 };
        let mut list = select_brute_force(&[0.0], &[0.0], &[h], &rule);
        let mut cells = Cells::default();
        let pts_at = CutPoints { x: &[0.0], y: &[0.0], solid: 1 };
        cells.build(&mut CellGrid::default(), &mut list, pts_at, &[h], None, false);
        let area = cells.volume[0];
        assert!((area - h * h).abs() < 1e-12 * h * h && cells.faces_of(0).iter().all(|f| f.neighbour == VACUUM));
        let volume_rate = |divergence: f64, own_fraction: f64| {
            let one = |v: f64| vec![v];
            let mut pts = Points {
                n_real: 1,
                x: one(0.0),
                y: one(0.0),
                vx: one(0.0),
                vy: one(0.0),
                p: one(0.0),
                rho: one(rho),
                c: one(3940.0),
                shock_slope: one(1.489),
                sxx: one(0.0),
                syy: one(0.0),
                sxy: one(0.0),
                cs: one(2311.0),
                va: one(0.0),
                body: vec![0],
                gas: vec![false],
                heat: one(0.0),
                contact_normal: [one(0.0), one(0.0)],
                ..Points::default()
            };
            pts.grad = std::array::from_fn(|_| one(0.0));
            (pts.grad[2], pts.grad[5]) = (one(0.5 * divergence), one(0.5 * divergence));
            let set = Settings {
                axisymmetric: false,
                viscosity: Viscosity { linear: 1.0, quadratic: 1.0 },
                second_order: true,
                min_pressure: &[f64::NEG_INFINITY],
                mass: &[rho * area * own_fraction],
                shear: &[47.7e9],
                sqq: &[0.0],
                bphi: &[0.0],
                surface: Default::default(),
                exterior: &Default::default(),
            };
            let mut out = Rates::default();
            rates(&cells, &pts, &set, &mut out);
            out.dvolume[0]
        };
        let d = 1e4;
        let exact = d * area;
        for own_fraction in [1.0, 1.0 / 280.0] {
            let opening = volume_rate(d, own_fraction);
            assert!(
                (opening - exact).abs() < 1e-9 * exact,
                "expanding at m/ρ = {own_fraction} V: {opening} against {exact} m²/s"
            );
        }
        for own_fraction in [1.0, 2.0 * FLYING_ALONE] {
            let closing = volume_rate(-d, own_fraction);
            assert!(
                (closing + exact).abs() < 1e-9 * exact,
                "closing at m/ρ = {own_fraction} V: {closing} against {} m²/s",
                -exact
            );
        }
        assert_eq!(
            volume_rate(-d, 1.0 / 280.0),
            0.0,
            "a particle flying almost alone was compressed by its vacuum faces"
        );
    }
}
