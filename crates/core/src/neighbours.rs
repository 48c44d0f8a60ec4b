//! Neighbour selection (spec §1.2) with an O(N) cell-list search.
//!
//! For each real particle `i` with spacing `h_i`, the candidates are all points (real
//! particles and boundary images) within the search radius `R_i = search_factor · h_i`.
//! From them the stencil takes, in order of distance (ties broken by index, so the
//! choice is deterministic and symmetric on lattices):
//! - the nearest point in each of 8 angular sectors of 45°; the sectors are centred on
//!   the axes (edges at 22.5° + k·45°), so lattice directions never fall on an edge and
//!   the selection is mirror-symmetric;
//! - every point within `stencil_factor · h_i` (a symmetric disc, not a fixed count);
//! - further nearest points until there are at least `min_neighbours` (≥ 9).
//! Sectors left empty mark a boundary particle (see [`crate::cells`] for the free
//! surface).
//!
//! The brute-force search [`select_brute_force`] applies the same rule over all points
//! and is the oracle of the tests.

use crate::stencil;
use rayon::prelude::*;

/// The largest stencil a particle may have.
pub const MAX_NEIGHBOURS: usize = 32;

/// How many of the nearest candidates are kept for cutting the particle's cell.
pub const MAX_CLIP: usize = 40;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SelectionRule {
    pub search_factor: f64,
    pub stencil_factor: f64,
    pub min_neighbours: usize,
}

/// Flat neighbour lists with a fixed stride of [`MAX_NEIGHBOURS`] slots.
#[derive(Clone, Debug, Default)]
pub struct NeighbourList {
    pub count: Vec<u32>,
    pub index: Vec<u32>,
    /// Bit k set: sector k holds no neighbour.
    pub empty_sectors: Vec<u8>,
    /// The points whose bisectors cut the particle's cell: its Delaunay neighbours
    /// among all points (see [`delaunay_clip_lists`]), or before that the nearest
    /// candidates of the search.
    pub clip_count: Vec<u32>,
    pub clip: Vec<u32>,
}

impl NeighbourList {
    pub fn of(&self, i: usize) -> &[u32] {
        &self.index[i * MAX_NEIGHBOURS..i * MAX_NEIGHBOURS + self.count[i] as usize]
    }

    pub fn resize(&mut self, n: usize) {
        self.count.resize(n, 0);
        self.index.resize(n * MAX_NEIGHBOURS, 0);
        self.empty_sectors.resize(n, 0);
        self.clip_count.resize(n, 0);
        self.clip.resize(n * MAX_CLIP, 0);
    }

    pub fn clip_of(&self, i: usize) -> &[u32] {
        &self.clip[i * MAX_CLIP..i * MAX_CLIP + self.clip_count[i] as usize]
    }

    /// Keeps the nearest sorted candidates as the clip list of particle `i`.
    fn keep_clip(cand: &[(f64, u32)], clip: &mut [u32], count: &mut u32) {
        let k = cand.len().min(MAX_CLIP);
        for (c, &(_, j)) in clip.iter_mut().zip(&cand[..k]) {
            *c = j;
        }
        *count = k as u32;
    }
}

/// Sector 0..8 of the direction (dx, dy), sectors centred on multiples of 45°.
pub fn sector(dx: f64, dy: f64) -> usize {
    let a = dy.atan2(dx) + std::f64::consts::FRAC_PI_8;
    let k = (a / std::f64::consts::FRAC_PI_4).floor() as i64;
    k.rem_euclid(8) as usize
}

/// Candidates sorted by (distance², index): the deterministic order of selection.
fn select_from(
    cand: &mut [(f64, u32)],
    xi: f64,
    yi: f64,
    h: f64,
    rule: &SelectionRule,
    px: &[f64],
    py: &[f64],
    out: &mut [u32],
) -> (u32, u8) {
    cand.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    let mut factor = rule.stencil_factor;
    loop {
        let disc2 = (factor * h).powi(2);
        let mut taken = 0u8;
        let mut n = 0usize;
        for &(d2, j) in cand.iter() {
            if n == MAX_NEIGHBOURS {
                break;
            }
            let s = sector(px[j as usize] - xi, py[j as usize] - yi);
            let first_in_sector = taken & (1 << s) == 0;
            if first_in_sector || d2 <= disc2 || n < rule.min_neighbours {
                out[n] = j;
                n += 1;
                taken |= 1 << s;
            }
        }
        // An ill-conditioned stencil (neighbours nearly on a line) is widened, not
        // divided through; what stays ill-conditioned is handled in `stencil`.
        let offsets = out[..n].iter().map(|&j| (px[j as usize] - xi, py[j as usize] - yi));
        let ok = stencil::well_conditioned(&stencil::moment_matrix(offsets));
        if ok || n == cand.len() || n == MAX_NEIGHBOURS || factor >= rule.search_factor {
            return (n as u32, !taken);
        }
        factor = (factor * 1.5).min(rule.search_factor);
    }
}

/// Replaces the clip lists of the real particles (the first `list.count.len()` points)
/// by their Delaunay neighbours among all points: exactly the particles that share a
/// Voronoi face with them, found the same way from both sides of every face, so cells
/// agree on their shared faces even where a large cell borders small ones.
pub fn delaunay_clip_lists(px: &[f64], py: &[f64], list: &mut NeighbourList) {
    let n = list.count.len();
    let points: Vec<delaunator::Point> = px.iter().zip(py).map(|(&x, &y)| delaunator::Point { x, y }).collect();
    let tri = delaunator::triangulate(&points);
    if tri.triangles.is_empty() {
        return; // fewer than three points or all on a line: keep the search's lists
    }
    list.clip_count[..n].fill(0);
    let mut add = |a: usize, b: usize| {
        if a < n {
            let c = list.clip_count[a] as usize;
            let slot = &mut list.clip[a * MAX_CLIP..a * MAX_CLIP + c];
            if c < MAX_CLIP && !slot.contains(&(b as u32)) {
                list.clip[a * MAX_CLIP + c] = b as u32;
                list.clip_count[a] += 1;
            }
        }
    };
    for t in tri.triangles.chunks_exact(3) {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            add(a, b);
            add(b, a);
        }
    }
    for i in 0..n {
        // Nearest first, so that a full list keeps the nearest faces.
        let c = list.clip_count[i] as usize;
        let slot = &mut list.clip[i * MAX_CLIP..i * MAX_CLIP + c];
        slot.sort_unstable_by(|&a, &b| {
            let d = |j: u32| (px[j as usize] - px[i]).powi(2) + (py[j as usize] - py[i]).powi(2);
            d(a).total_cmp(&d(b)).then(a.cmp(&b))
        });
    }
}

/// A uniform grid of square cells holding point indices (counting sort).
#[derive(Clone, Debug, Default)]
pub struct CellGrid {
    origin: [f64; 2],
    size: f64,
    dims: [usize; 2],
    start: Vec<u32>,
    points: Vec<u32>,
    cell_of: Vec<u32>,
}

impl CellGrid {
    /// Bins the points into cells of about `cell` metres (enlarged when the bounding
    /// box would need more than four cells per point).
    pub fn build(&mut self, px: &[f64], py: &[f64], cell: f64) {
        let n = px.len();
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for k in 0..n {
            lo[0] = lo[0].min(px[k]);
            lo[1] = lo[1].min(py[k]);
            hi[0] = hi[0].max(px[k]);
            hi[1] = hi[1].max(py[k]);
        }
        let ext = [(hi[0] - lo[0]).max(0.0), (hi[1] - lo[1]).max(0.0)];
        let mut size = cell.max(1e-300);
        let max_cells = (4 * n).max(16) as f64;
        while ((ext[0] / size).floor() + 1.0) * ((ext[1] / size).floor() + 1.0) > max_cells {
            size *= 1.5;
        }
        self.origin = lo;
        self.size = size;
        self.dims = [(ext[0] / size) as usize + 1, (ext[1] / size) as usize + 1];
        let ncell = self.dims[0] * self.dims[1];
        self.start.clear();
        self.start.resize(ncell + 1, 0);
        let mut cell_of = std::mem::take(&mut self.cell_of);
        cell_of.clear();
        cell_of.extend((0..n).map(|k| self.cell_index(px[k], py[k]) as u32));
        for &c in &cell_of {
            self.start[c as usize + 1] += 1;
        }
        for c in 0..ncell {
            self.start[c + 1] += self.start[c];
        }
        self.points.resize(n, 0);
        let mut fill = self.start.clone();
        for (k, &c) in cell_of.iter().enumerate() {
            self.points[fill[c as usize] as usize] = k as u32;
            fill[c as usize] += 1;
        }
        self.cell_of = cell_of;
    }

    fn coords(&self, x: f64, y: f64) -> [usize; 2] {
        let cx = ((x - self.origin[0]) / self.size).floor().clamp(0.0, (self.dims[0] - 1) as f64);
        let cy = ((y - self.origin[1]) / self.size).floor().clamp(0.0, (self.dims[1] - 1) as f64);
        [cx as usize, cy as usize]
    }

    fn cell_index(&self, x: f64, y: f64) -> usize {
        let [cx, cy] = self.coords(x, y);
        cy * self.dims[0] + cx
    }

    /// Calls `f` for every point in the cells that overlap the disc of radius `r`.
    fn for_each_near(&self, x: f64, y: f64, r: f64, mut f: impl FnMut(u32)) {
        let k = (r / self.size).ceil() as usize;
        let [cx, cy] = self.coords(x, y);
        let (x0, x1) = (cx.saturating_sub(k), (cx + k).min(self.dims[0] - 1));
        let (y0, y1) = (cy.saturating_sub(k), (cy + k).min(self.dims[1] - 1));
        for gy in y0..=y1 {
            let row = gy * self.dims[0];
            let (a, b) = (self.start[row + x0] as usize, self.start[row + x1 + 1] as usize);
            for &p in &self.points[a..b] {
                f(p);
            }
        }
    }
}

/// Selects the stencils of the first `h.len()` points of (px, py) (the real particles);
/// the remaining points are boundary images that can be neighbours but need none.
pub fn select(grid: &mut CellGrid, px: &[f64], py: &[f64], h: &[f64], rule: &SelectionRule, list: &mut NeighbourList) {
    let n = h.len();
    let mut hs: Vec<f64> = h.to_vec();
    let mid = n / 2;
    let cell = if n > 0 { *hs.select_nth_unstable_by(mid, f64::total_cmp).1 } else { 1.0 };
    grid.build(px, py, 1.5 * cell);
    list.resize(n);
    let grid = &*grid;
    list.index
        .par_chunks_mut(MAX_NEIGHBOURS)
        .zip(list.count.par_iter_mut())
        .zip(list.empty_sectors.par_iter_mut())
        .zip(list.clip.par_chunks_mut(MAX_CLIP))
        .zip(list.clip_count.par_iter_mut())
        .enumerate()
        .for_each_init(Vec::new, |cand, (i, ((((out, count), empty), clip), clip_count))| {
            cand.clear();
            let (xi, yi) = (px[i], py[i]);
            let r = rule.search_factor * h[i];
            grid.for_each_near(xi, yi, r, |j| {
                if j as usize != i {
                    let d2 = (px[j as usize] - xi).powi(2) + (py[j as usize] - yi).powi(2);
                    if d2 <= r * r {
                        cand.push((d2, j));
                    }
                }
            });
            (*count, *empty) = select_from(cand, xi, yi, h[i], rule, px, py, out);
            NeighbourList::keep_clip(cand, clip, clip_count);
        });
}

/// The same rule by looking at every point: O(N²), the oracle of the tests.
pub fn select_brute_force(px: &[f64], py: &[f64], h: &[f64], rule: &SelectionRule) -> NeighbourList {
    let mut list = NeighbourList::default();
    list.resize(h.len());
    let mut cand = Vec::new();
    for i in 0..h.len() {
        cand.clear();
        let r = rule.search_factor * h[i];
        for j in 0..px.len() {
            let d2 = (px[j] - px[i]).powi(2) + (py[j] - py[i]).powi(2);
            if j != i && d2 <= r * r {
                cand.push((d2, j as u32));
            }
        }
        let out = &mut list.index[i * MAX_NEIGHBOURS..(i + 1) * MAX_NEIGHBOURS];
        (list.count[i], list.empty_sectors[i]) = select_from(&mut cand, px[i], py[i], h[i], rule, px, py, out);
        let clip = &mut list.clip[i * MAX_CLIP..(i + 1) * MAX_CLIP];
        NeighbourList::keep_clip(&cand, clip, &mut list.clip_count[i]);
    }
    list
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    const RULE: SelectionRule = SelectionRule { search_factor: 3.0, stencil_factor: 2.05, min_neighbours: 9 };

    fn lattice(n: usize, jitter: f64, seed: u64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let (mut x, mut y) = (Vec::new(), Vec::new());
        for j in 0..n {
            for i in 0..n {
                x.push(i as f64 + jitter * rng.gen_range(-0.5..0.5));
                y.push(j as f64 + jitter * rng.gen_range(-0.5..0.5));
            }
        }
        let h = vec![1.0; x.len()];
        (x, y, h)
    }

    #[test]
    fn cell_list_matches_brute_force_on_a_jittered_cloud() {
        let (x, y, mut h) = lattice(30, 0.6, 7);
        h.iter_mut().enumerate().for_each(|(k, v)| *v = 0.8 + 0.4 * ((k * 37 % 11) as f64 / 11.0));
        let mut grid = CellGrid::default();
        let mut list = NeighbourList::default();
        select(&mut grid, &x, &y, &h, &RULE, &mut list);
        let oracle = select_brute_force(&x, &y, &h, &RULE);
        assert_eq!(list.count, oracle.count);
        assert_eq!(list.index, oracle.index);
        assert_eq!(list.empty_sectors, oracle.empty_sectors);
        assert_eq!(list.clip, oracle.clip);
    }

    #[test]
    fn interior_lattice_point_gets_the_symmetric_twelve_and_edges_are_flagged() {
        let (x, y, h) = lattice(9, 0.0, 0);
        let list = select_brute_force(&x, &y, &h, &RULE);
        let centre = 4 * 9 + 4;
        assert_eq!(list.count[centre], 12);
        assert_eq!(list.empty_sectors[centre], 0);
        // A point on the left edge has exactly its three left sectors (3, 4, 5) empty.
        let edge = 4 * 9;
        assert_eq!(list.empty_sectors[edge], 0b0011_1000);
        assert!(list.count[edge] >= 9);
    }

    #[test]
    fn sectors_are_centred_on_the_axes() {
        assert_eq!(sector(1.0, 0.0), 0);
        assert_eq!(sector(1.0, 1.0), 1);
        assert_eq!(sector(0.0, 1.0), 2);
        assert_eq!(sector(-1.0, 0.0), 4);
        assert_eq!(sector(1.0, -1.0), 7);
        assert_eq!(sector(1.0, -0.01), 0);
    }
}
