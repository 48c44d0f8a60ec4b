//! The extended point cloud that the operators read: the real particles first, then
//! the images of the mirror and periodic sides ([`crate::boundary`]), each carrying its
//! source's state mapped by the image's transform.

use crate::boundary::Image;
use crate::material::Material;
use crate::particles::Particles;
use rayon::prelude::*;

/// What an explicit field term on the cloud at a step's end reads
/// ([`super::thermoelectric`], [`super::hall`]).
pub struct EndOfStep<'a> {
    pub points: &'a Points,
    pub cells: &'a crate::cells::Cells,
    pub list: &'a crate::neighbours::NeighbourList,
    /// The least-squares stencils of the end's neighbours.
    pub stencils: &'a crate::stencil::Stencils,
    /// Which particles take part (the plasma).
    pub taking_part: &'a [bool],
    pub axisymmetric: bool,
}

#[derive(Clone, Debug, Default)]
pub struct Points {
    pub n_real: usize,
    pub images: Vec<Image>,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub vx: Vec<f64>,
    pub vy: Vec<f64>,
    /// Pressure (Pa): the gas's and, in MHD, the field's `B²/(2μ0)`.
    pub p: Vec<f64>,
    pub rho: Vec<f64>,
    pub c: Vec<f64>,
    pub shock_slope: Vec<f64>,
    /// Stress deviator, in-plane components (Pa).
    pub sxx: Vec<f64>,
    pub syy: Vec<f64>,
    pub sxy: Vec<f64>,
    /// Shear wave speed √(μ/ρ) (m/s).
    pub cs: Vec<f64>,
    /// Alfvén speed B/√(μ0 ρ) (m/s; 0 without a field).
    pub va: Vec<f64>,
    /// Body of each point (an image belongs to its source's).
    pub body: Vec<u32>,
    /// Whether the point is a gas (no reference density).
    pub gas: Vec<bool>,
    /// Heat the point holds above absolute zero, `m c_v T` (J; `m e` without a specific
    /// heat; none below zero): what it can give up to the work a contact's sliding takes
    /// ([`super::continuum`]'s `contact`).
    pub heat: Vec<f64>,
    /// Outward normal of the point's body where another body is near (else zero),
    /// see [`super::continuum::contact_normals`].
    pub contact_normal: [Vec<f64>; 2],
    /// Gravity's acceleration at every point (m/s²; an image's mirrored as its
    /// velocity is), empty without gravity: the faces reconstruct the pressure's
    /// departure from hydrostatic ([`super::continuum::rates`]).
    pub gravity: [Vec<f64>; 2],
    /// Least-squares gradients: ∂p/∂x, ∂p/∂y, ∂vx/∂x, ∂vx/∂y, ∂vy/∂x, ∂vy/∂y, then
    /// those of the deviator (zero in a gas): ∂S_xx/∂x, ∂S_xx/∂y, ∂S_yy/∂x, ∂S_yy/∂y,
    /// ∂S_xy/∂x, ∂S_xy/∂y.
    pub grad: [Vec<f64>; 12],
}

impl Points {
    pub fn len(&self) -> usize {
        self.n_real + self.images.len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Positions of the real particles and their images (before the neighbour search).
    pub fn set_positions(&mut self, parts: &Particles) {
        self.n_real = parts.len();
        let n = self.len();
        for v in [
            &mut self.x,
            &mut self.y,
            &mut self.vx,
            &mut self.vy,
            &mut self.p,
            &mut self.rho,
            &mut self.c,
            &mut self.shock_slope,
            &mut self.sxx,
            &mut self.syy,
            &mut self.sxy,
            &mut self.cs,
            &mut self.va,
            &mut self.heat,
        ] {
            v.resize(n, 0.0);
        }
        for g in self.grad.iter_mut().chain(self.contact_normal.iter_mut()) {
            g.resize(n, 0.0);
        }
        self.body.clear();
        self.body.extend_from_slice(&parts.body);
        self.body.extend(self.images.iter().map(|im| parts.body[im.source as usize]));
        self.update_positions(parts);
    }

    /// Moves every point with its particle (the stencils' topology is kept).
    pub fn update_positions(&mut self, parts: &Particles) {
        let n = self.n_real;
        self.x[..n].copy_from_slice(&parts.x);
        self.y[..n].copy_from_slice(&parts.y);
        for (k, im) in self.images.iter().enumerate() {
            let s = im.source as usize;
            (self.x[n + k], self.y[n + k]) = im.map(parts.x[s], parts.y[s]);
        }
    }

    /// Gravity at every point from that at the real particles (`gx`, `gy`; empty for
    /// none).
    pub fn set_gravity(&mut self, gx: &[f64], gy: &[f64]) {
        for (a, g) in [gx, gy].into_iter().enumerate() {
            let out = &mut self.gravity[a];
            out.clear();
            if g.is_empty() {
                continue;
            }
            out.extend_from_slice(g);
            out.extend(self.images.iter().map(|im| im.s[a] * g[im.source as usize]));
        }
    }

    /// Velocities and thermodynamic state of every point.
    pub fn update_states(&mut self, parts: &Particles, materials: &[Material]) {
        let n = self.n_real;
        self.vx[..n].copy_from_slice(&parts.vx);
        self.vy[..n].copy_from_slice(&parts.vy);
        // The faces carry the total pressure, the field's included ([`crate::mhd`]).
        let total = |i: usize| parts.p[i] + crate::mhd::pressure(parts.bphi[i]);
        for (i, p) in self.p[..n].iter_mut().enumerate() {
            *p = total(i);
        }
        self.rho[..n].copy_from_slice(&parts.rho);
        self.c[..n].copy_from_slice(&parts.c);
        self.sxx[..n].copy_from_slice(&parts.sxx);
        self.syy[..n].copy_from_slice(&parts.syy);
        self.sxy[..n].copy_from_slice(&parts.sxy);
        self.heat[..n].par_iter_mut().enumerate().for_each(|(i, h)| {
            let material = &materials[parts.material[i] as usize];
            let above_zero = material.specific_heat.map_or(parts.e[i], |cv| cv * material.temperature(parts.e[i]));
            *h = (parts.mass[i] * above_zero).max(0.0);
        });
        self.gas.clear();
        let gas = |m: u16| materials[m as usize].is_gas();
        self.gas.extend(parts.material.iter().map(|&m| gas(m)));
        self.gas.extend(self.images.iter().map(|im| gas(parts.material[im.source as usize])));
        (&mut self.shock_slope[..n], &mut self.cs[..n], &mut self.va[..n]).into_par_iter().enumerate().for_each(
            |(i, (slope, cs, va))| {
                *slope = materials[parts.material[i] as usize].eos.shock_slope();
                *cs = if parts.shear[i] > 0.0 { (parts.shear[i] / parts.rho[i]).sqrt() } else { 0.0 };
                *va = crate::mhd::alfven_speed_squared(parts.bphi[i], parts.rho[i]).sqrt();
            },
        );
        for (k, im) in self.images.iter().enumerate() {
            let s = im.source as usize;
            self.vx[n + k] = im.s[0] * parts.vx[s];
            self.vy[n + k] = im.s[1] * parts.vy[s];
            self.p[n + k] = total(s);
            self.rho[n + k] = parts.rho[s];
            self.c[n + k] = parts.c[s];
            self.shock_slope[n + k] = self.shock_slope[s];
            // A stress component S_ab maps with s_a s_b.
            self.sxx[n + k] = parts.sxx[s];
            self.syy[n + k] = parts.syy[s];
            self.sxy[n + k] = im.s[0] * im.s[1] * parts.sxy[s];
            self.cs[n + k] = self.cs[s];
            self.va[n + k] = self.va[s];
            self.heat[n + k] = self.heat[s];
        }
    }

    /// Copies the real particles' gradients to their images, mirrored.
    pub fn gradients_to_images(&mut self) {
        let n = self.n_real;
        // Component signs: ∂p/∂x_b → s_b; ∂v_a/∂x_b → s_a s_b; ∂S_ab/∂x_c → s_a s_b s_c
        // (s_a² = 1).
        let sign = |im: &Image, g: usize| -> f64 {
            let [sx, sy] = im.s;
            [sx, sy, 1.0, sx * sy, sx * sy, 1.0, sx, sy, sx, sy, sy, sx][g]
        };
        for (k, im) in self.images.iter().enumerate() {
            let s = im.source as usize;
            for g in 0..12 {
                self.grad[g][n + k] = sign(im, g) * self.grad[g][s];
            }
        }
    }
}
