//! Least-squares gradients, the "9-point schemes" of the seed (spec §1.3).
//!
//! For particle 0 and neighbours i at offsets `Δx_i` (distance `d_i`), the linear fit
//! `f ≈ f0 + ∇f·(x − x0)` minimising `Σ w_i (∇f·Δx_i − Δf_i)²` with `w_i = 1/d_i²` (the
//! seed's projection of every neighbour onto a common circle) gives
//!
//! ```text
//!   ∇f = M⁻¹ Σ w_i Δf_i Δx_i = Σ ψ_i Δf_i,    M = Σ w_i Δx_i Δx_iᵀ,    ψ_i = M⁻¹ w_i Δx_i.
//! ```
//!
//! `ψ_i` depends only on positions: it is computed once per particle per stage and
//! applied to every field. The fit is exact for linear fields. A near-singular `M`
//! (neighbours almost on a line) is first repaired by widening the stencil
//! ([`crate::neighbours`]); if it stays singular, the gradient is taken in the
//! pseudo-inverse sense (no component along the unresolved direction), never by
//! dividing through a vanishing determinant.

use crate::neighbours::{NeighbourList, MAX_NEIGHBOURS};
use crate::ragged::{Ragged, BLOCK};
use rayon::prelude::*;

/// Smallest accepted ratio λ_min/λ_max of the moment matrix.
pub const MIN_CONDITION: f64 = 0.02;

/// Moment matrix `(M_xx, M_xy, M_yy)` of the offsets, with weights 1/d².
pub fn moment_matrix(offsets: impl Iterator<Item = (f64, f64)>) -> [f64; 3] {
    let mut m = [0.0; 3];
    for (dx, dy) in offsets {
        let w = 1.0 / (dx * dx + dy * dy);
        m[0] += w * dx * dx;
        m[1] += w * dx * dy;
        m[2] += w * dy * dy;
    }
    m
}

/// Eigenvalues (ascending) of the symmetric 2×2 matrix.
fn eigenvalues(m: &[f64; 3]) -> (f64, f64) {
    let tr = 0.5 * (m[0] + m[2]);
    let det = m[0] * m[2] - m[1] * m[1];
    let disc = (tr * tr - det).max(0.0).sqrt();
    (tr - disc, tr + disc)
}

pub fn well_conditioned(m: &[f64; 3]) -> bool {
    let (lo, hi) = eigenvalues(m);
    hi > 0.0 && lo >= MIN_CONDITION * hi
}

/// Ratio λ_min/λ_max below which a widened stencil's moment matrix counts as singular.
pub const SINGULAR: f64 = 1e-6;

/// `M⁻¹`, or its pseudo-inverse when `λ_min < min_ratio λ_max` (the direction of
/// λ_min unresolved). The flag says whether the pseudo-inverse was needed.
pub fn inverse(m: &[f64; 3], min_ratio: f64) -> ([f64; 3], bool) {
    let (lo, hi) = eigenvalues(m);
    if hi <= 0.0 {
        return ([0.0; 3], true);
    }
    if lo >= min_ratio * hi {
        let det = m[0] * m[2] - m[1] * m[1];
        return ([m[2] / det, -m[1] / det, m[0] / det], false);
    }
    // Keep only the resolved direction e (eigenvector of hi): M⁺ = e eᵀ / hi.
    let (ex, ey) = if m[1].abs() > 1e-300 {
        let (a, b) = (hi - m[2], m[1]);
        let n = (a * a + b * b).sqrt();
        (a / n, b / n)
    } else if m[0] >= m[2] {
        (1.0, 0.0)
    } else {
        (0.0, 1.0)
    };
    ([ex * ex / hi, ex * ey / hi, ey * ey / hi], true)
}

/// `ψ = M⁻¹ w Δx` of one neighbour at offset `(dx, dy)`, `w = 1/d²`, from `M⁻¹`.
pub fn coefficient(inv: &[f64; 3], (dx, dy): (f64, f64)) -> [f64; 2] {
    let w = 1.0 / (dx * dx + dy * dy);
    [w * (inv[0] * dx + inv[1] * dy), w * (inv[1] * dx + inv[2] * dy)]
}

/// The least-squares coefficients ψ = (ψ_x, ψ_y) of every stencil slot, in the
/// neighbour lists' order.
#[derive(Clone, Debug, Default)]
pub struct Stencils {
    pub psi: Ragged<[f64; 2]>,
    /// Particles whose moment matrix needed the pseudo-inverse.
    pub degenerate: Vec<bool>,
}

impl Stencils {
    /// Coefficients for the `list.len()` real particles over points (px, py).
    pub fn build(&mut self, list: &NeighbourList, px: &[f64], py: &[f64]) {
        let n = list.len();
        self.degenerate.resize(n, false);
        self.psi.refill(n).zip(self.degenerate.par_chunks_mut(BLOCK)).for_each_init(
            || [[0.0; 2]; MAX_NEIGHBOURS],
            |psi, (mut block, degenerate)| {
                for (k, degenerate) in degenerate.iter_mut().enumerate() {
                    let i = block.start + k;
                    let nb = list.of(i);
                    let off = |j: u32| (px[j as usize] - px[i], py[j as usize] - py[i]);
                    let m = moment_matrix(nb.iter().map(|&j| off(j)));
                    let (inv, pseudo) = inverse(&m, SINGULAR);
                    *degenerate = pseudo;
                    for (s, &j) in psi.iter_mut().zip(nb) {
                        *s = coefficient(&inv, off(j));
                    }
                    block.set(k, &psi[..nb.len()]);
                }
            },
        );
    }

    /// `∇f` at real particle `i` from the values `f` at all points.
    #[inline]
    pub fn gradient(&self, list: &NeighbourList, i: usize, f: &[f64]) -> (f64, f64) {
        let (mut gx, mut gy) = (0.0, 0.0);
        for (&j, &[sx, sy]) in list.of(i).iter().zip(self.psi.of(i)) {
            let df = f[j as usize] - f[i];
            gx += sx * df;
            gy += sy * df;
        }
        (gx, gy)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::neighbours::{select_brute_force, SelectionRule};
    use rand::{Rng, SeedableRng};

    const RULE: SelectionRule = SelectionRule { search_factor: 3.0, stencil_factor: 2.05, min_neighbours: 9 };

    fn random_cloud(n: usize, spacing: f64, seed: u64) -> (Vec<f64>, Vec<f64>) {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        (0..n * n)
            .map(|k| {
                let (i, j) = ((k % n) as f64, (k / n) as f64);
                (spacing * (i + rng.gen_range(-0.4..0.4)), spacing * (j + rng.gen_range(-0.4..0.4)))
            })
            .unzip()
    }

    fn interior_errors(n: usize, f: impl Fn(f64, f64) -> f64, g: impl Fn(f64, f64) -> (f64, f64)) -> (f64, f64) {
        let spacing = 1.0 / n as f64;
        let (x, y) = random_cloud(n, spacing, 3);
        let h = vec![spacing; x.len()];
        let list = select_brute_force(&x, &y, &h, &RULE);
        let mut st = Stencils::default();
        st.build(&list, &x, &y);
        let vals: Vec<f64> = x.iter().zip(&y).map(|(&a, &b)| f(a, b)).collect();
        // Root-mean-square over the interior: (gradient error, error of the linear
        // reconstruction f_i + ∇f_i·Δx at the midpoints of the particle's pairs).
        let (mut eg, mut er, mut ng, mut nr) = (0.0, 0.0, 0.0, 0.0);
        for i in 0..x.len() {
            if x[i] < 0.25 || x[i] > 0.75 || y[i] < 0.25 || y[i] > 0.75 {
                continue;
            }
            let (gx, gy) = st.gradient(&list, i, &vals);
            let (ex, ey) = g(x[i], y[i]);
            eg += (gx - ex).powi(2) + (gy - ey).powi(2);
            ng += 1.0;
            for &j in list.of(i) {
                let (mx, my) = (0.5 * (x[j as usize] - x[i]), 0.5 * (y[j as usize] - y[i]));
                er += (vals[i] + gx * mx + gy * my - f(x[i] + mx, y[i] + my)).powi(2);
                nr += 1.0;
            }
        }
        ((eg / ng).sqrt(), (er / nr).sqrt())
    }

    #[test]
    fn exact_for_linear_fields_on_a_random_cloud_including_edges() {
        let (x, y) = random_cloud(20, 0.05, 11);
        let h = vec![0.05; x.len()];
        let list = select_brute_force(&x, &y, &h, &RULE);
        let mut st = Stencils::default();
        st.build(&list, &x, &y);
        let f: Vec<f64> = x.iter().zip(&y).map(|(&a, &b)| 3.0 - 2.0 * a + 5.0 * b).collect();
        for i in 0..x.len() {
            let (gx, gy) = st.gradient(&list, i, &f);
            assert!((gx + 2.0).abs() < 1e-10 && (gy - 5.0).abs() < 1e-10, "particle {i}: {gx} {gy}");
        }
    }

    #[test]
    fn second_order_for_a_smooth_field_on_a_uniform_lattice() {
        // On a lattice the stencils are symmetric, so the error is O(h²).
        let f = |x: f64, y: f64| (2.0 * x).sin() * (3.0 * y).cos();
        let g = |x: f64, y: f64| (2.0 * (2.0 * x).cos() * (3.0 * y).cos(), -3.0 * (2.0 * x).sin() * (3.0 * y).sin());
        let err = |n: usize| {
            let s = 1.0 / n as f64;
            let x: Vec<f64> = (0..n * n).map(|k| s * (k % n) as f64).collect();
            let y: Vec<f64> = (0..n * n).map(|k| s * (k / n) as f64).collect();
            let list = select_brute_force(&x, &y, &vec![s; x.len()], &RULE);
            let mut st = Stencils::default();
            st.build(&list, &x, &y);
            let v: Vec<f64> = x.iter().zip(&y).map(|(&a, &b)| f(a, b)).collect();
            (0..x.len())
                .filter(|&i| x[i] > 0.25 && x[i] < 0.75 && y[i] > 0.25 && y[i] < 0.75)
                .map(|i| {
                    let (gx, gy) = st.gradient(&list, i, &v);
                    let (ex, ey) = g(x[i], y[i]);
                    (gx - ex).abs().max((gy - ey).abs())
                })
                .fold(0.0, f64::max)
        };
        let (e1, e2) = (err(20), err(40));
        assert!(e1 / e2 > 3.6, "order: errors {e1} -> {e2}");
    }

    #[test]
    fn second_order_reconstruction_on_a_random_cloud() {
        // On an irregular cloud the fitted gradient is first-order accurate and the
        // linear reconstruction it gives (what the scheme uses at pair midpoints) is
        // second order. RMS errors at two resolutions.
        let f = |x: f64, y: f64| (2.0 * x).sin() * (3.0 * y).cos();
        let g = |x: f64, y: f64| (2.0 * (2.0 * x).cos() * (3.0 * y).cos(), -3.0 * (2.0 * x).sin() * (3.0 * y).sin());
        let ((g1, r1), (g2, r2)) = (interior_errors(20, f, g), interior_errors(40, f, g));
        assert!(g1 / g2 > 1.8, "gradient errors {g1} -> {g2}");
        assert!(r1 / r2 > 3.5, "reconstruction errors {r1} -> {r2}");
    }

    #[test]
    fn correct_next_to_the_axis_with_mirror_images() {
        // RZ cloud by r = 0 with its images across the axis (u → −u): the radial
        // velocity u = a r is odd and its gradient a must come out exactly, also for
        // the particles nearest the axis; an even scalar f = 1 + b z has ∂f/∂r = 0.
        use crate::boundary::{Domain, Image, SideKind};
        let (x, y) = random_cloud(12, 0.05, 9);
        let (x, y): (Vec<f64>, Vec<f64>) = x.iter().zip(&y).map(|(&a, &b)| (a + 0.025, b)).unzip();
        let dom = Domain {
            min: [0.0, -1.0],
            max: [1.0, 2.0],
            sides: [SideKind::Axis, SideKind::Free, SideKind::Free, SideKind::Free],
        };
        let mut images: Vec<Image> = Vec::new();
        dom.build_images(&x, &y, &vec![0.15; x.len()], &mut images);
        let (mut px, mut py, mut u, mut f) = (x.clone(), y.clone(), Vec::new(), Vec::new());
        for im in &images {
            let (a, b) = im.map(x[im.source as usize], y[im.source as usize]);
            px.push(a);
            py.push(b);
        }
        for k in 0..px.len() {
            let sign = if k < x.len() { 1.0 } else { images[k - x.len()].s[0] };
            let src = if k < x.len() { k } else { images[k - x.len()].source as usize };
            u.push(sign * 0.7 * x[src]);
            f.push(1.0 + 3.0 * py[k]);
        }
        let list = {
            let mut grid = crate::neighbours::CellGrid::default();
            let mut list = NeighbourList::default();
            crate::neighbours::select(&mut grid, &px, &py, &vec![0.05; x.len()], &RULE, &mut list);
            list
        };
        let mut st = Stencils::default();
        st.build(&list, &px, &py);
        let near: Vec<usize> = (0..x.len()).filter(|&i| x[i] < 0.1 && y[i] > 0.1 && y[i] < 0.5).collect();
        assert!(near.len() >= 10);
        for i in near {
            let (ur, uz) = st.gradient(&list, i, &u);
            let (fr, fz) = st.gradient(&list, i, &f);
            assert!((ur - 0.7).abs() < 1e-12 && uz.abs() < 1e-12, "particle {i} at r = {}: ∇u = ({ur}, {uz})", x[i]);
            assert!(fr.abs() < 1e-12 && (fz - 3.0).abs() < 1e-12, "particle {i}: ∇f = ({fr}, {fz})");
        }
    }

    #[test]
    fn collinear_neighbours_give_the_pseudo_inverse_not_a_division() {
        let x = [0.0, 1.0, 2.0, 3.0, -1.0];
        let y = [0.0; 5];
        let list = select_brute_force(&x, &y, &[1.0; 5], &RULE);
        let mut st = Stencils::default();
        st.build(&list, &x, &y);
        let f: Vec<f64> = x.iter().map(|&a| 2.0 * a).collect();
        let (gx, gy) = st.gradient(&list, 0, &f);
        assert!(st.degenerate[0]);
        assert!((gx - 2.0).abs() < 1e-12 && gy == 0.0);
    }
}
