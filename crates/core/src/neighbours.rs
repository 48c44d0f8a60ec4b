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

use crate::ragged::{Ragged, BLOCK};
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

/// Every real particle's stencil and clip list.
#[derive(Clone, Debug, Default)]
pub struct NeighbourList {
    /// The stencil of each particle, nearest first.
    pub index: Ragged<u32>,
    /// Bit k set: sector k holds no neighbour.
    pub empty_sectors: Vec<u8>,
    /// The points whose bisectors cut the particle's cell: its Voronoi (Delaunay)
    /// neighbours among all points, set by [`crate::cells::Cells::build`].
    pub clip: Ragged<u32>,
}

impl NeighbourList {
    /// Number of real particles.
    pub fn len(&self) -> usize {
        self.empty_sectors.len()
    }

    pub fn is_empty(&self) -> bool {
        self.empty_sectors.is_empty()
    }

    pub fn of(&self, i: usize) -> &[u32] {
        self.index.of(i)
    }

    pub fn clip_of(&self, i: usize) -> &[u32] {
        self.clip.of(i)
    }
}

/// Sector 0..8 of the direction (dx, dy), sectors centred on multiples of 45°.
/// Found by comparisons with tan 22.5° (no arctangent: this runs for every candidate).
pub fn sector(dx: f64, dy: f64) -> usize {
    const TAN: f64 = 0.41421356237309503; // tan(π/8) = √2 − 1
    let (ax, ay) = (dx.abs(), dy.abs());
    // Octant of the first quadrant: 0 near the x axis, 1 the diagonal, 2 near the y axis.
    let q = if ay < TAN * ax {
        0
    } else if ax < TAN * ay {
        2
    } else {
        1
    };
    match (dx >= 0.0, dy >= 0.0) {
        (true, true) => q,
        (false, true) => 4 - q,
        (false, false) => (4 + q) % 8,
        (true, false) => (8 - q) % 8,
    }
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
) -> (u32, u8, bool) {
    cand.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    let mut factor = rule.stencil_factor;
    let mut widened = false;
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
            return (n as u32, !taken, widened || !ok);
        }
        widened = true;
        factor = (factor * 1.5).min(rule.search_factor);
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
    /// The points' positions in the order of `points`, so that a search reads them
    /// from consecutive memory.
    at: Vec<[f64; 2]>,
    cell_of: Vec<u32>,
    /// Scratch for the median spacing.
    spacings: Vec<f64>,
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
        self.fill(px, py, lo, hi, size);
    }

    /// Bins the points into cells of side `size` from `origin` over the box up to `hi`.
    fn fill(&mut self, px: &[f64], py: &[f64], origin: [f64; 2], hi: [f64; 2], size: f64) {
        let n = px.len();
        self.origin = origin;
        self.size = size;
        let span = |k: usize| if n == 0 { 0 } else { ((hi[k] - origin[k]).max(0.0) / size) as usize + 1 };
        self.dims = [span(0).max(1), span(1).max(1)];
        let ncell = self.dims[0] * self.dims[1];
        self.start.clear();
        self.start.resize(ncell + 1, 0);
        let mut cell_of = std::mem::take(&mut self.cell_of);
        cell_of.resize(n, 0);
        let this = &*self;
        cell_of.par_iter_mut().enumerate().for_each(|(k, c)| *c = this.cell_index(px[k], py[k]) as u32);
        for &c in &cell_of {
            self.start[c as usize + 1] += 1;
        }
        for c in 0..ncell {
            self.start[c + 1] += self.start[c];
        }
        self.points.resize(n, 0);
        self.at.resize(n, [0.0; 2]);
        let mut fill = self.start.clone();
        for (k, &c) in cell_of.iter().enumerate() {
            let slot = fill[c as usize] as usize;
            self.points[slot] = k as u32;
            self.at[slot] = [px[k], py[k]];
            fill[c as usize] += 1;
        }
        self.cell_of = cell_of;
    }

    /// Bins the points into the squares of side `size` (m) of the lattice through the
    /// origin: which square a point is in, and so the order in which
    /// [`CellGrid::for_each_in_ring`] visits the points, depends on its position alone,
    /// not on what other points there are.
    pub fn build_on_lattice(&mut self, px: &[f64], py: &[f64], size: f64) {
        let (lo, hi) = px.iter().zip(py).fold(([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]), |(lo, hi), (&x, &y)| {
            ([lo[0].min(x), lo[1].min(y)], [hi[0].max(x), hi[1].max(y)])
        });
        let snap = |v: f64| if v.is_finite() { (v / size).floor() * size } else { 0.0 };
        self.fill(px, py, [snap(lo[0]), snap(lo[1])], [hi[0].max(lo[0]), hi[1].max(lo[1])], size);
    }

    /// Bins the points into cells of `factor` times the median of the spacings `h`.
    pub fn build_scaled(&mut self, px: &[f64], py: &[f64], h: &[f64], factor: f64) {
        let mut hs = std::mem::take(&mut self.spacings);
        hs.clear();
        hs.extend_from_slice(h);
        let mid = hs.len() / 2;
        let cell = if hs.is_empty() { 1.0 } else { *hs.select_nth_unstable_by(mid, f64::total_cmp).1 };
        self.spacings = hs;
        self.build(px, py, factor * cell);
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

    /// Side of a grid cell (m).
    pub fn cell_size(&self) -> f64 {
        self.size
    }

    /// Calls `f` with the index and position of every point in the grid cells `k` cells
    /// away (in the max norm) from the one holding (x, y); false when that ring lies
    /// wholly outside the grid (every point has been visited by rings 0..k).
    pub fn for_each_in_ring(&self, x: f64, y: f64, k: usize, mut f: impl FnMut(u32, [f64; 2])) -> bool {
        let [cx, cy] = self.coords(x, y);
        let (nx, ny) = (self.dims[0] as i64, self.dims[1] as i64);
        let (cx, cy, k) = (cx as i64, cy as i64, k as i64);
        if cx - k < 0 && cy - k < 0 && cx + k >= nx && cy + k >= ny {
            return false;
        }
        let mut row = |gy: i64, x0: i64, x1: i64| {
            let (x0, x1) = (x0.max(0), x1.min(nx - 1));
            if gy < 0 || gy >= ny || x0 > x1 {
                return;
            }
            let base = gy as usize * self.dims[0];
            let (a, b) = (self.start[base + x0 as usize] as usize, self.start[base + x1 as usize + 1] as usize);
            for (&p, &at) in self.points[a..b].iter().zip(&self.at[a..b]) {
                f(p, at);
            }
        };
        if k == 0 {
            row(cy, cx, cx);
            return true;
        }
        row(cy - k, cx - k, cx + k);
        row(cy + k, cx - k, cx + k);
        for gy in cy - k + 1..cy + k {
            row(gy, cx - k, cx - k);
            row(gy, cx + k, cx + k);
        }
        true
    }

    /// Calls `f` with the index and position of every point in the cells that overlap
    /// the disc of radius `r`.
    fn for_each_near(&self, x: f64, y: f64, r: f64, mut f: impl FnMut(u32, [f64; 2])) {
        let k = (r / self.size).ceil() as usize;
        let [cx, cy] = self.coords(x, y);
        let (x0, x1) = (cx.saturating_sub(k), (cx + k).min(self.dims[0] - 1));
        let (y0, y1) = (cy.saturating_sub(k), (cy + k).min(self.dims[1] - 1));
        for gy in y0..=y1 {
            let row = gy * self.dims[0];
            let (a, b) = (self.start[row + x0] as usize, self.start[row + x1 + 1] as usize);
            for (&p, &at) in self.points[a..b].iter().zip(&self.at[a..b]) {
                f(p, at);
            }
        }
    }
}

/// Selects the stencils of the first `h.len()` points of (px, py) (the real particles);
/// the remaining points are boundary images that can be neighbours but need none.
pub fn select(grid: &mut CellGrid, px: &[f64], py: &[f64], h: &[f64], rule: &SelectionRule, list: &mut NeighbourList) {
    let n = h.len();
    grid.build_scaled(px, py, h, 0.5 * rule.stencil_factor);
    list.empty_sectors.resize(n, 0);
    let grid = &*grid;
    list.index.refill(n).zip(list.empty_sectors.par_chunks_mut(BLOCK)).for_each_init(
        || (Vec::new(), [0u32; MAX_NEIGHBOURS]),
        |(cand, out), (mut block, empty)| {
            for (k, empty) in empty.iter_mut().enumerate() {
                let i = block.start + k;
                let (xi, yi) = (px[i], py[i]);
                let gather = |cand: &mut Vec<(f64, u32)>, r: f64| {
                    cand.clear();
                    grid.for_each_near(xi, yi, r, |j, [xj, yj]| {
                        if j as usize != i {
                            let d2 = (xj - xi).powi(2) + (yj - yi).powi(2);
                            if d2 <= r * r {
                                cand.push((d2, j));
                            }
                        }
                    });
                };
                // First the stencil's own disc: if it fills every sector and the smallest
                // stencil and is well conditioned, no point farther out could join (the
                // rule takes a farther point only for an empty sector, a short stencil or
                // a widening), so the full search would choose the same.
                let r = rule.search_factor * h[i];
                let disc = (rule.stencil_factor * h[i]).min(r);
                gather(cand, disc);
                let (mut count, e, widened) = select_from(cand, xi, yi, h[i], rule, px, py, out);
                *empty = e;
                if e != 0 || (count as usize) < rule.min_neighbours || widened {
                    gather(cand, r);
                    (count, *empty, _) = select_from(cand, xi, yi, h[i], rule, px, py, out);
                }
                block.set(k, &out[..count as usize]);
            }
        },
    );
}

/// The same rule by looking at every point: O(N²), the oracle of the tests.
pub fn select_brute_force(px: &[f64], py: &[f64], h: &[f64], rule: &SelectionRule) -> NeighbourList {
    let mut list = NeighbourList { empty_sectors: vec![0; h.len()], ..Default::default() };
    let mut cand = Vec::new();
    let mut out = [0u32; MAX_NEIGHBOURS];
    for mut block in list.index.refill(h.len()).collect::<Vec<_>>() {
        for k in 0..block.len() {
            let i = block.start + k;
            cand.clear();
            let r = rule.search_factor * h[i];
            for j in 0..px.len() {
                let d2 = (px[j] - px[i]).powi(2) + (py[j] - py[i]).powi(2);
                if j != i && d2 <= r * r {
                    cand.push((d2, j as u32));
                }
            }
            let (count, empty, _) = select_from(&mut cand, px[i], py[i], h[i], rule, px, py, &mut out);
            list.empty_sectors[i] = empty;
            block.set(k, &out[..count as usize]);
        }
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
        assert!(list.index == oracle.index);
        assert_eq!(list.empty_sectors, oracle.empty_sectors);
    }

    #[test]
    fn interior_lattice_point_gets_the_symmetric_twelve_and_edges_are_flagged() {
        let (x, y, h) = lattice(9, 0.0, 0);
        let list = select_brute_force(&x, &y, &h, &RULE);
        let centre = 4 * 9 + 4;
        assert_eq!(list.of(centre).len(), 12);
        assert_eq!(list.empty_sectors[centre], 0);
        // A point on the left edge has exactly its three left sectors (3, 4, 5) empty.
        let edge = 4 * 9;
        assert_eq!(list.empty_sectors[edge], 0b0011_1000);
        assert!(list.of(edge).len() >= 9);
    }

    #[test]
    fn sectors_are_centred_on_the_axes() {
        assert_eq!(sector(1.0, 0.0), 0);
        assert_eq!(sector(1.0, 1.0), 1);
        assert_eq!(sector(0.0, 1.0), 2);
        assert_eq!(sector(-1.0, 0.0), 4);
        assert_eq!(sector(1.0, -1.0), 7);
        assert_eq!(sector(1.0, -0.01), 0);
        // Away from the edges, the sector of the angle itself.
        for k in 0..3600 {
            let deg = k as f64 * 0.1 + 0.05;
            if (deg - 22.5).rem_euclid(45.0) < 1e-6 {
                continue;
            }
            let a = deg.to_radians();
            let expected = ((deg + 22.5) / 45.0).floor() as usize % 8;
            assert_eq!(sector(a.cos(), a.sin()), expected, "{deg}°");
        }
    }
}
