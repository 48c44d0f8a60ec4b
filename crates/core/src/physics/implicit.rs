//! The implicit diffusion steps' shared parts: what lies across a cell's face, and a
//! symmetric positive-definite system with one row per particle and one coupling per
//! face, solved by conjugate gradients with a Jacobi preconditioner
//! ([`super::induction`], [`super::conduction`]).
//!
//! A row i is `diag_i x_i − Σ_k c_ik x_{col_ik} = rhs_i`, its couplings in `MAX_FACES`
//! slots: `c_ik > 0`, or `< 0` to a wall's mirror of an odd component
//! ([`Row::couple_mirrored`]), with `diag_i ≥ Σ_k |c_ik|`. The sums of the iteration are
//! taken in fixed chunks and added in order, so the solution has the same bits at any
//! thread count.

use super::points::Points;
use crate::cells::{MAX_FACES, VACUUM};
use rayon::prelude::*;

/// Relative residual the conjugate gradients stop at (in the preconditioner's norm).
const TOLERANCE: f64 = 1e-12;
/// Most iterations before the solve is reported as failed.
const MAX_ITERATIONS: usize = 5000;
/// Entries per chunk of an ordered sum.
const CHUNK: usize = 1024;

/// What lies across a face.
pub enum Across {
    /// A particle (real, or a periodic image of it at point index `point`).
    Particle {
        source: usize,
        point: usize,
    },
    /// The symmetry axis (RZ): the particle's mirror image across it.
    Axis,
    Vacuum,
    /// A wall: the particle's mirror image across it, at point index `point`.
    Wall {
        point: usize,
    },
    /// A particle that takes no part.
    Closed,
}

/// What lies across face neighbour `k` of the extended cloud `pts`, for a
/// quantity that the particles flagged in `taking_part` carry.
pub fn across(pts: &Points, k: u32, rz: bool, taking_part: &[bool]) -> Across {
    if k == VACUUM {
        return Across::Vacuum;
    }
    let k = k as usize;
    let source = if k < pts.n_real {
        k
    } else {
        let image = &pts.images[k - pts.n_real];
        if image.s == [1.0, 1.0] {
            image.source as usize
        } else if rz && image.s[0] == -1.0 && image.t[0] == 0.0 {
            return Across::Axis;
        } else {
            return Across::Wall { point: k };
        }
    };
    if taking_part[source] {
        Across::Particle { source, point: k }
    } else {
        Across::Closed
    }
}

/// The harmonic mean, zero where either is: two half-cells in series.
pub fn harmonic(a: f64, b: f64) -> f64 {
    if a > 0.0 && b > 0.0 {
        2.0 * a * b / (a + b)
    } else {
        0.0
    }
}

/// `Σ v_i` in fixed chunks, summed in order.
pub fn ordered_sum(v: &[f64], partials: &mut Vec<f64>) -> f64 {
    v.par_chunks(CHUNK).map(|c| c.iter().sum::<f64>()).collect_into_vec(partials);
    partials.iter().sum()
}

fn dot(a: &[f64], b: &[f64], partials: &mut Vec<f64>) -> f64 {
    a.par_chunks(CHUNK)
        .zip(b.par_chunks(CHUNK))
        .map(|(x, y)| x.iter().zip(y).map(|(u, v)| u * v).sum::<f64>())
        .collect_into_vec(partials);
    partials.iter().sum()
}

/// The solve did not converge.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NotConverged {
    pub iterations: usize,
    pub residual: f64,
}

/// One row being assembled.
pub struct Row<'a> {
    coupling: &'a mut [f64],
    column: &'a mut [u32],
    count: &'a mut u8,
    pub diag: &'a mut f64,
    pub rhs: &'a mut f64,
}

impl Row<'_> {
    /// Adds the coupling `c` (> 0) to column `j`, and to the diagonal.
    pub fn couple(&mut self, j: usize, c: f64) {
        self.push(j, c, c);
    }

    /// Adds the coupling `c` (> 0) to the mirror of column `j` whose value is `−x_j`
    /// (an odd component across a wall): `c (−x_j − x_i)`, stored as `−c`. The system
    /// stays symmetric positive-definite (the pair adds `c (x_i + x_j)²`).
    pub fn couple_mirrored(&mut self, j: usize, c: f64) {
        self.push(j, -c, c);
    }

    fn push(&mut self, j: usize, stored: f64, c: f64) {
        let k = *self.count as usize;
        if c > 0.0 && k < MAX_FACES {
            (self.coupling[k], self.column[k]) = (stored, j as u32);
            *self.count += 1;
            *self.diag += c;
        }
    }
}

/// The system and the solver's workspace, kept between steps.
#[derive(Clone, Debug, Default)]
pub struct System {
    coupling: Vec<f64>,
    column: Vec<u32>,
    count: Vec<u8>,
    diag: Vec<f64>,
    rhs: Vec<f64>,
    x: Vec<f64>,
    r: Vec<f64>,
    z: Vec<f64>,
    p: Vec<f64>,
    q: Vec<f64>,
    pub partials: Vec<f64>,
}

impl System {
    /// Clears the system to `n` empty rows and assembles row i with `fill(i, row)`,
    /// in parallel.
    pub fn assemble(&mut self, n: usize, fill: impl Fn(usize, &mut Row) + Sync) {
        self.coupling.resize(n * MAX_FACES, 0.0);
        self.column.resize(n * MAX_FACES, 0);
        self.count.resize(n, 0);
        self.diag.resize(n, 0.0);
        self.rhs.resize(n, 0.0);
        (self.coupling.par_chunks_mut(MAX_FACES), self.column.par_chunks_mut(MAX_FACES))
            .into_par_iter()
            .zip((&mut self.count, &mut self.diag, &mut self.rhs))
            .enumerate()
            .for_each(|(i, ((coupling, column), (count, diag, rhs)))| {
                (*count, *diag, *rhs) = (0, 0.0, 0.0);
                fill(i, &mut Row { coupling, column, count, diag, rhs });
            });
    }

    /// Row i's couplings `(c, column)`, negative to a mirrored column.
    pub fn couplings(&self, i: usize) -> impl Iterator<Item = (f64, usize)> + '_ {
        let row = i * MAX_FACES;
        (0..self.count[i] as usize).map(move |k| (self.coupling[row + k], self.column[row + k] as usize))
    }

    /// Solves from the first guess `start`; returns the iterations taken.
    pub fn solve(&mut self, start: &[f64]) -> Result<usize, NotConverged> {
        let n = start.len();
        for v in [&mut self.x, &mut self.r, &mut self.z, &mut self.p, &mut self.q] {
            v.resize(n, 0.0);
        }
        self.x.copy_from_slice(start);
        let System { coupling, column, count, diag, rhs, x, r, z, p, q, partials } = self;
        // y = A x on chunk `c` of the rows.
        let apply = |c: usize, x: &[f64], y: &mut [f64]| {
            for (k, y) in y.iter_mut().enumerate() {
                let i = c * CHUNK + k;
                let row = i * MAX_FACES;
                let off: f64 = (0..count[i] as usize).map(|k| coupling[row + k] * x[column[row + k] as usize]).sum();
                *y = diag[i] * x[i] - off;
            }
        };
        q.par_chunks_mut(CHUNK).enumerate().for_each(|(c, q)| apply(c, x, q));
        (r.as_mut_slice(), z.as_mut_slice(), p.as_mut_slice()).into_par_iter().enumerate().for_each(
            |(i, (r, z, p))| {
                *r = rhs[i] - q[i];
                *z = *r / diag[i];
                *p = *z;
            },
        );
        q.par_iter_mut().enumerate().for_each(|(i, q)| *q = rhs[i] / diag[i]);
        let scale = dot(rhs, q, partials);
        let mut rz = dot(r, z, partials);
        let mut iterations = 0;
        // Each iteration in three passes over the rows: q = A p with its chunk's share
        // of p·q; x, r, z with theirs of r·z; p. The chunks' sums are those of
        // [`dot`], added in the same order: the same bits as five passes.
        while rz > TOLERANCE * TOLERANCE * scale {
            if iterations == MAX_ITERATIONS || !rz.is_finite() {
                return Err(NotConverged { iterations, residual: (rz / scale).sqrt() });
            }
            let p_now: &[f64] = p;
            q.par_chunks_mut(CHUNK)
                .enumerate()
                .map(|(c, q)| {
                    apply(c, p_now, q);
                    p_now[c * CHUNK..].iter().zip(q.iter()).map(|(u, v)| u * v).sum::<f64>()
                })
                .collect_into_vec(partials);
            let alpha = rz / partials.iter().sum::<f64>();
            let q_now: &[f64] = q;
            (x.par_chunks_mut(CHUNK), r.par_chunks_mut(CHUNK), z.par_chunks_mut(CHUNK))
                .into_par_iter()
                .enumerate()
                .map(|(c, (x, r, z))| {
                    for k in 0..x.len() {
                        let i = c * CHUNK + k;
                        x[k] += alpha * p_now[i];
                        r[k] -= alpha * q_now[i];
                        z[k] = r[k] / diag[i];
                    }
                    r.iter().zip(z.iter()).map(|(u, v)| u * v).sum::<f64>()
                })
                .collect_into_vec(partials);
            let next = partials.iter().sum::<f64>();
            let beta = next / rz;
            rz = next;
            p.par_iter_mut().zip(z.par_iter()).for_each(|(p, z)| *p = z + beta * *p);
            iterations += 1;
        }
        Ok(iterations)
    }

    /// Row i's diagonal.
    pub fn diagonal(&self, i: usize) -> f64 {
        self.diag[i]
    }

    /// The solution of the last solve.
    pub fn solution(&self) -> &[f64] {
        &self.x
    }
}
