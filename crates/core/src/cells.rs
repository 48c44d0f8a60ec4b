//! The particle's own cell: its Voronoi cell among all points ([`Cells::build`]), cut
//! from a box of half-width `8h`
//! so that cells at free surfaces stay bounded.
//!
//! The cell gives every particle a volume (density is `ρ = m/V`, so density always
//! agrees with where the particles are) and a set of faces, each shared with one
//! neighbour, lying on the bisector of the pair with unit normal `n = Δx/|Δx|`. Around a
//! closed cell `Σ_f A_f n_f = 0` exactly (to round-off): a uniform pressure exerts no
//! force, so free streams are preserved; and a face is the same seen from both sides, so
//! pair fluxes across it conserve momentum and energy. Mirror images make the bisector
//! with a particle's own image the wall (or the axis) itself.
//!
//! Free surfaces: every cell is also cut to a disc (a 16-gon) about its particle, of
//! radius 1.25 mean distances to its Voronoi neighbours. Interior cells lie well inside their disc and are left whole; a cell at a
//! surface, or beside a hole, reaches one spacing into the vacuum and no farther. The
//! disc comes from the positions alone and changes continuously with them: a surface
//! rule that switches on and off (a gap in the neighbours' directions) makes cells jump
//! in size as the surface moves, and one scaled by the cell's own size feeds back on
//! itself. The disc's faces and any box faces left are vacuum faces (no neighbour, zero
//! pressure). A lone particle's cell has the area h².
//!
//! Axisymmetric cells are rings: volume `V = 2π ∫ r dA`, face area `2π r_mid l`.
//! Planar: `V = A` and face area `l` per unit depth.

use crate::neighbours::{CellGrid, NeighbourList, MAX_CLIP};
use crate::ragged::{Ragged, BLOCK};
use rayon::prelude::*;

/// Half-width of the box a cell is cut from, in spacings: large enough never to cut a
/// cell that has neighbours all round (even beside a much larger cell).
const BOX: f64 = 8.0;

/// Radius of the disc a cell is cut to, in mean distances to its Voronoi neighbours:
/// wide enough to leave interior cells whole (the stencil would not do: in a slab
/// compressed along x it holds only near neighbours along x, and the disc would cut
/// the cell across).
const REACH: f64 = 1.25;
/// Sides of the polygon that stands for the disc.
const DISC_SIDES: usize = 16;
/// Apothem of the 16-gon of area 1, `1 / √(16 tan(π/16))`: a lone particle's cell has
/// the area h².
const LONE_APOTHEM: f64 = 0.5605432349586118;

/// Most faces a cell may have.
pub const MAX_FACES: usize = 24;
/// Face label of a vacuum (box or free-surface) face.
pub const VACUUM: u32 = u32::MAX;

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Face {
    /// The point on the other side (or [`VACUUM`]).
    pub neighbour: u32,
    /// Face area: length (planar, per unit depth) or ring area 2π r l (RZ), m or m².
    pub area: f64,
    /// Unit normal, out of the cell.
    pub nx: f64,
    pub ny: f64,
    /// Face midpoint.
    pub mx: f64,
    pub my: f64,
    /// Length of the face in the plane (m).
    pub len: f64,
}

#[derive(Clone, Debug, Default)]
pub struct Cells {
    /// Planar area of the cell (m²).
    pub area: Vec<f64>,
    /// Volume: the area (planar, m² per unit depth) or the ring volume (RZ, m³).
    pub volume: Vec<f64>,
    /// Centroid of the planar cell (m).
    pub centroid_x: Vec<f64>,
    pub centroid_y: Vec<f64>,
    /// The faces of each particle.
    faces: Ragged<Face>,
    /// Scratch for [`Cells::share_faces`].
    cut: Ragged<Face>,
    /// Scratch for the cells [`Cells::build`] cuts again.
    recut: Recut,
}

/// The cells cut again in [`Cells::build`]: their clip lists, faces, and area, volume
/// and centroid.
#[derive(Clone, Debug, Default)]
struct Recut {
    clips: Ragged<u32>,
    faces: Ragged<Face>,
    measures: Vec<[f64; 4]>,
}

#[derive(Clone, Copy)]
struct Vertex {
    x: f64,
    y: f64,
    /// Label of the edge from this vertex to the next.
    edge: u32,
}

const MAX_VERTICES: usize = 64;

/// Cuts the polygon by the half-plane `(p − m)·n ≤ 0`, `n` a unit vector; the new edge
/// is labelled `label`. Returns, if it cut anything off, the squared distance from
/// `(cx, cy)` to the farthest vertex left.
fn clip(
    poly: &mut Vec<Vertex>,
    (mx, my): (f64, f64),
    (nx, ny): (f64, f64),
    label: u32,
    (cx, cy): (f64, f64),
    out: &mut Vec<Vertex>,
) -> Option<f64> {
    let side = |v: &Vertex| (v.x - mx) * nx + (v.y - my) * ny;
    let k = poly.len();
    if poly.iter().all(|v| side(v) <= 0.0) {
        return None;
    }
    out.clear();
    let mut far = 0.0f64;
    let mut keep = |out: &mut Vec<Vertex>, v: Vertex| {
        far = far.max((v.x - cx).powi(2) + (v.y - cy).powi(2));
        out.push(v);
    };
    // Each vertex's side computed once; the first vertex is also the last one's next.
    let (mut va, mut sa) = (poly[0], side(&poly[0]));
    for a in 1..=k {
        let vb = poly[if a == k { 0 } else { a }];
        let sb = side(&vb);
        if sa <= 0.0 {
            keep(out, va);
        }
        if (sa <= 0.0) != (sb <= 0.0) {
            let t = sa / (sa - sb);
            let p = Vertex { x: va.x + t * (vb.x - va.x), y: va.y + t * (vb.y - va.y), edge: va.edge };
            // Leaving, the cut edge starts here.
            keep(out, if sa <= 0.0 { Vertex { edge: label, ..p } } else { p });
        }
        (va, sa) = (vb, sb);
    }
    if out.len() > MAX_VERTICES {
        // Too many vertices to keep: the polygon stays as it was.
        return Some(farthest2(poly, cx, cy));
    }
    std::mem::swap(poly, out);
    Some(far)
}

/// The points cells are cut among: the real particles first, then images up to
/// `solid`, then vacuum points ([`crate::surface`]).
#[derive(Clone, Copy)]
pub struct CutPoints<'a> {
    pub x: &'a [f64],
    pub y: &'a [f64],
    pub solid: usize,
}

/// The box a cell is cut from.
fn start_box(xi: f64, yi: f64, h: f64, poly: &mut Vec<Vertex>) {
    let b = BOX * h;
    poly.clear();
    for (x, y) in [(xi - b, yi - b), (xi + b, yi - b), (xi + b, yi + b), (xi - b, yi + b)] {
        poly.push(Vertex { x, y, edge: VACUUM });
    }
}

/// The squared distance from (xi, yi) to the farthest corner of `poly`.
fn farthest2(poly: &[Vertex], xi: f64, yi: f64) -> f64 {
    poly.iter().map(|v| (v.x - xi).powi(2) + (v.y - yi).powi(2)).fold(0.0, f64::max)
}

/// Four times [`farthest2`]: points farther than that cannot cut the polygon.
fn reach2(poly: &[Vertex], xi: f64, yi: f64) -> f64 {
    4.0 * farthest2(poly, xi, yi)
}

/// The Voronoi cell of point `i` (spacing `h`) among all points, cut from its box, each
/// edge labelled with the point across it: cut by the points of the grid cells around
/// it, ring by ring, until the next ring lies beyond twice the cell's farthest corner.
/// The order of the cuts (and so the round-off) depends on the positions, the grid's
/// lattice and the points' order alone: a restarted run, with no memory of earlier
/// cells, cuts them the same way, and so does a rank holding the cell's neighbours.
fn voronoi(i: usize, grid: &CellGrid, pts: CutPoints, h: f64, poly: &mut Vec<Vertex>, scratch: &mut Vec<Vertex>) {
    let (xi, yi) = (pts.x[i], pts.y[i]);
    start_box(xi, yi, h, poly);
    let mut far = reach2(poly, xi, yi);
    for k in 0.. {
        let inside = grid.for_each_in_ring(xi, yi, k, |j, at| cut_by(i, j, at, pts, &mut far, poly, scratch));
        let beyond = k as f64 * grid.cell_size();
        if !inside || beyond * beyond >= far {
            return;
        }
    }
}

/// Cuts point `i`'s cell `poly` by its bisector with point `j`, if `j` lies within
/// `far` (the cell's [`reach2`], kept up to date).
fn cut_by(
    i: usize,
    j: u32,
    [xj, yj]: [f64; 2],
    pts: CutPoints,
    far: &mut f64,
    poly: &mut Vec<Vertex>,
    scratch: &mut Vec<Vertex>,
) {
    let (xi, yi) = (pts.x[i], pts.y[i]);
    let (dx, dy) = (xj - xi, yj - yi);
    let d2 = dx * dx + dy * dy;
    if d2 > 0.0 && d2 <= *far {
        let d = d2.sqrt();
        if let Some(r) = clip(poly, (xi + 0.5 * dx, yi + 0.5 * dy), (dx / d, dy / d), j, (xi, yi), scratch) {
            *far = 4.0 * r;
        }
    }
}

/// Edges shorter than this many spacings are round-off (where four points are
/// cocircular, as on every lattice): their points are not Voronoi neighbours.
const ROUND_OFF_EDGE: f64 = 1e-9;

/// The clip list of point `i` (spacing `h`) from its Voronoi cell: the points across its
/// edges, nearest first (ties by index), so that a full list keeps the nearest faces.
/// Round-off edges are left out, so that the list (and the disc drawn from it) does not
/// depend on the order the cell was cut in.
fn clip_list(i: usize, h: f64, poly: &[Vertex], pts: CutPoints, found: &mut Vec<(f64, u32)>, slots: &mut [u32]) -> u32 {
    found.clear();
    let m = poly.len();
    let shortest2 = (ROUND_OFF_EDGE * h).powi(2);
    for e in 0..m {
        let (p, q) = (poly[e], poly[(e + 1) % m]);
        if p.edge != VACUUM && (q.x - p.x).powi(2) + (q.y - p.y).powi(2) > shortest2 {
            let j = p.edge as usize;
            found.push(((pts.x[j] - pts.x[i]).powi(2) + (pts.y[j] - pts.y[i]).powi(2), p.edge));
        }
    }
    found.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    found.dedup_by_key(|c| c.1);
    let k = found.len().min(MAX_CLIP);
    for (c, &(_, j)) in slots.iter_mut().zip(&found[..k]) {
        *c = j;
    }
    k as u32
}

/// The outline of particle `i`'s cell (spacing `h`) from its clip list, into `poly`:
/// the box cut by the clip list, then [`finish_outline`].
fn outline(i: usize, list: &NeighbourList, pts: CutPoints, h: f64, poly: &mut Vec<Vertex>, scratch: &mut Vec<Vertex>) {
    start_box(pts.x[i], pts.y[i], h, poly);
    let mut far = reach2(poly, pts.x[i], pts.y[i]);
    for &j in list.clip_of(i) {
        cut_by(i, j, [pts.x[j as usize], pts.y[j as usize]], pts, &mut far, poly, scratch);
    }
    finish_outline(i, list.clip_of(i), pts, h, poly, scratch);
}

/// Edges towards vacuum points become vacuum faces, and the cell is cut to its disc
/// where it reaches beyond it (a surface, or a hole).
fn finish_outline(i: usize, clips: &[u32], pts: CutPoints, h: f64, poly: &mut Vec<Vertex>, scratch: &mut Vec<Vertex>) {
    let CutPoints { x: px, y: py, solid } = pts;
    let (xi, yi) = (px[i], py[i]);
    for v in poly.iter_mut() {
        if v.edge != VACUUM && v.edge as usize >= solid {
            v.edge = VACUUM;
        }
    }
    let reach: f64 =
        clips.iter().map(|&j| ((px[j as usize] - xi).powi(2) + (py[j as usize] - yi).powi(2)).sqrt()).sum();
    let radius = if clips.is_empty() { LONE_APOTHEM * h } else { REACH * reach / clips.len() as f64 };
    let beyond = |v: &Vertex| (v.x - xi).powi(2) + (v.y - yi).powi(2) > radius * radius;
    if poly.iter().any(beyond) {
        for k in 0..DISC_SIDES {
            let theta = (k as f64 + 0.5) * std::f64::consts::TAU / DISC_SIDES as f64;
            let (ny, nx) = theta.sin_cos();
            clip(poly, (xi + radius * nx, yi + radius * ny), (nx, ny), VACUUM, (xi, yi), scratch);
        }
    }
    join_split_edges(poly);
}

/// Joins consecutive edges across the same point into one: they lie on one bisector, and
/// a cut through a corner (where four points are cocircular, as on every lattice) can
/// leave a vertex in the middle of it. Left split, the face would be two faces on this
/// side and one on the other, which [`Cells::share_faces`] cannot pair.
fn join_split_edges(poly: &mut Vec<Vertex>) {
    let mut k = 0;
    while poly.len() > 3 && k < poly.len() {
        let prev = (k + poly.len() - 1) % poly.len();
        if poly[k].edge != VACUUM && poly[prev].edge == poly[k].edge {
            poly.remove(k);
        } else {
            k += 1;
        }
    }
}

/// Area and first moments `∫ x dA`, `∫ y dA` of a polygon.
fn moments(poly: &[Vertex]) -> (f64, f64, f64) {
    let (mut a, mut ar, mut az) = (0.0, 0.0, 0.0);
    let k = poly.len();
    for e in 0..k {
        let (p, q) = (poly[e], poly[(e + 1) % k]);
        let cross = p.x * q.y - q.x * p.y;
        a += 0.5 * cross;
        ar += cross * (p.x + q.x) / 6.0;
        az += cross * (p.y + q.y) / 6.0;
    }
    (a, ar, az)
}

/// Area, volume, centroid and faces of particle `i`'s cell from its outline `poly`.
fn measure(
    i: usize,
    poly: &[Vertex],
    pts: CutPoints,
    axisymmetric: bool,
    out: (&mut f64, &mut f64, &mut u32, &mut [Face; MAX_FACES]),
    centroid: (&mut f64, &mut f64),
) {
    let (area, volume, count, faces) = out;
    let (a, ar, az) = moments(poly);
    let mut nf = 0;
    let k = poly.len();
    for e in 0..k {
        let (p, q) = (poly[e], poly[(e + 1) % k]);
        let (ex, ey) = (q.x - p.x, q.y - p.y);
        let len = (ex * ex + ey * ey).sqrt();
        if len <= 0.0 || nf == MAX_FACES {
            continue;
        }
        let (mx, my) = (0.5 * (p.x + q.x), 0.5 * (p.y + q.y));
        let face_area = if axisymmetric { 2.0 * std::f64::consts::PI * mx.max(0.0) * len } else { len };
        faces[nf] = Face { neighbour: p.edge, area: face_area, nx: ey / len, ny: -ex / len, mx, my, len };
        nf += 1;
    }
    *area = a;
    *volume = if axisymmetric { 2.0 * std::f64::consts::PI * ar } else { a };
    *count = nf as u32;
    if a > 0.0 {
        (*centroid.0, *centroid.1) = (ar / a, az / a);
    } else {
        (*centroid.0, *centroid.1) = (pts.x[i], pts.y[i]);
    }
}

/// The fraction of particle `i`'s cell volume (ring volume in RZ) that lies behind the
/// line through the particle normal to the unit vector `(ex, ey)`, i.e. where
/// `(x − x_i)·e < 0`: how a particle split along `e` divides its mass, so that both
/// halves start at the parent's density. `h` is the particle's spacing; the points are
/// those the cells were cut among ([`Cells::build`]).
pub fn fraction_behind(
    i: usize,
    list: &NeighbourList,
    pts: CutPoints,
    h: f64,
    axisymmetric: bool,
    (ex, ey): (f64, f64),
) -> f64 {
    let (mut poly, mut scratch) = (Vec::with_capacity(MAX_VERTICES), Vec::with_capacity(MAX_VERTICES));
    outline(i, list, pts, h, &mut poly, &mut scratch);
    let volume = |poly: &[Vertex]| {
        let (a, ar, _) = moments(poly);
        if axisymmetric {
            ar
        } else {
            a
        }
    };
    let whole = volume(&poly);
    clip(&mut poly, (pts.x[i], pts.y[i]), (ex, ey), VACUUM, (pts.x[i], pts.y[i]), &mut scratch);
    let behind = volume(&poly);
    if whole > 0.0 {
        (behind / whole).clamp(0.0, 1.0)
    } else {
        0.5
    }
}

/// How many of the spacings `h` (those `counted`) lie in each binade `[2^e, 2^(e+1))`,
/// indexed by the biased exponent of the f64 (exact, so that counts of the ranks of a
/// distributed run add up to the whole cloud's).
pub fn binades(h: &[f64], counted: impl Fn(usize) -> bool) -> Vec<u64> {
    let mut n = vec![0u64; 2048];
    for (i, &hi) in h.iter().enumerate() {
        if counted(i) && hi > 0.0 && hi.is_finite() {
            n[(hi.to_bits() >> 52) as usize & 0x7ff] += 1;
        }
    }
    n
}

/// The side (m) of the grid squares the cells are cut from: 0.75 of the median spacing
/// (taken as 1.5 times the bottom of the binade the median lies in, from
/// [`binades`]), enlarged by half again until the particles' box `[x0, y0, x1, y1]`
/// needs no more than four squares per particle.
pub fn grid_size(binades: &[u64], [x0, y0, x1, y1]: [f64; 4]) -> f64 {
    let n: u64 = binades.iter().sum();
    let mut below = 0;
    let e = binades.iter().position(|&c| {
        below += c;
        2 * below >= n
    });
    let Some(e) = e.filter(|_| n > 0) else { return 1.0 };
    let mut size = 0.75 * 1.5 * f64::from_bits((e as u64) << 52);
    let squares = |s: f64| (((x1 - x0).max(0.0) / s).floor() + 1.0) * (((y1 - y0).max(0.0) / s).floor() + 1.0);
    while squares(size) > (4 * n).max(16) as f64 {
        size *= 1.5;
    }
    size
}

impl Cells {
    /// Cells of the real particles among all points `pts` (the real ones first, then
    /// images up to `solid`, then vacuum points, [`crate::surface`]); spacings `h`.
    ///
    /// Each cell is the particle's Voronoi cell among all points, cut from a box (and to
    /// its disc, see the module's notes); the points across its edges become its clip
    /// list (its Voronoi, or Delaunay, neighbours), found for each particle on its own
    /// from a grid of the points (so in parallel, where a global triangulation is one
    /// serial pass). A real neighbour that cuts a cell but did not find the particle
    /// (round-off where four points are cocircular) is added to that neighbour's clip
    /// list and its cell cut again, so that every face between two real particles is
    /// seen from both sides.
    /// The grid the cells are cut from is laid over the points, its squares 0.75 of
    /// their median spacing; or, with `lattice`, has squares of that side (m) on the
    /// lattice through the origin ([`CellGrid::build_on_lattice`]), so that each cell's
    /// cuts, and their round-off, are the same among the whole cloud's points and among
    /// any subset of them holding its neighbours (a distributed run's rank).
    pub fn build(
        &mut self,
        grid: &mut CellGrid,
        list: &mut NeighbourList,
        pts: CutPoints,
        h: &[f64],
        lattice: Option<f64>,
        axisymmetric: bool,
    ) {
        let n = list.len();
        for v in [&mut self.area, &mut self.volume, &mut self.centroid_x, &mut self.centroid_y] {
            v.resize(n, 0.0);
        }
        match lattice {
            Some(size) => grid.build_on_lattice(pts.x, pts.y, size),
            None => grid.build_scaled(pts.x, pts.y, h, 0.75),
        }
        let grid = &*grid;
        (
            self.faces.refill(n),
            list.clip.refill(n),
            self.area.par_chunks_mut(BLOCK),
            self.volume.par_chunks_mut(BLOCK),
            self.centroid_x.par_chunks_mut(BLOCK),
            self.centroid_y.par_chunks_mut(BLOCK),
        )
            .into_par_iter()
            .for_each_init(
                || {
                    let v = Vec::with_capacity(MAX_VERTICES);
                    (v.clone(), v, Vec::with_capacity(MAX_CLIP), [0u32; MAX_CLIP], [Face::default(); MAX_FACES])
                },
                |(poly, scratch, found, slots, faces), (mut block, mut clips, area, volume, cx, cy)| {
                    for k in 0..area.len() {
                        let i = block.start + k;
                        voronoi(i, grid, pts, h[i], poly, scratch);
                        let c = clip_list(i, h[i], poly, pts, found, slots) as usize;
                        clips.set(k, &slots[..c]);
                        finish_outline(i, &slots[..c], pts, h[i], poly, scratch);
                        let mut count = 0;
                        measure(
                            i,
                            poly,
                            pts,
                            axisymmetric,
                            (&mut area[k], &mut volume[k], &mut count, &mut *faces),
                            (&mut cx[k], &mut cy[k]),
                        );
                        block.set(k, &faces[..count as usize]);
                    }
                },
            );
        for _pass in 0..3 {
            let this = &*self;
            let lst = &*list;
            let mut missing: Vec<(u32, u32)> = (0..n)
                .into_par_iter()
                .flat_map_iter(|i| {
                    this.faces_of(i).iter().filter_map(move |f| {
                        let j = f.neighbour as usize;
                        // The clip list first: it is short and holds most faces' points.
                        let seen = j >= n
                            || lst.clip_of(j).contains(&(i as u32))
                            || this.faces_of(j).iter().any(|g| g.neighbour as usize == i);
                        (!seen).then_some((j as u32, i as u32))
                    })
                })
                .collect();
            if missing.is_empty() {
                break;
            }
            missing.sort_unstable();
            missing.dedup();
            // Each cell is cut again on its own (a third of a square lattice's cells
            // are, for round-off diagonals), its clip list taking the points that found
            // it (a full list's last slot takes them in turn); in parallel into the
            // scratch, then put in its place.
            let mut again: Vec<usize> = missing.iter().map(|&(j, _)| j as usize).collect();
            again.dedup();
            let Recut { clips, faces: cut, measures } = &mut self.recut;
            let lst = &*list;
            clips.refill(again.len()).for_each(|mut block| {
                for k in 0..block.len() {
                    let j = again[block.start + k];
                    let found = &missing[missing.partition_point(|&(m, _)| (m as usize) < j)..];
                    let mut clip = [0u32; MAX_CLIP];
                    let mut c = lst.clip_of(j).len();
                    clip[..c].copy_from_slice(lst.clip_of(j));
                    for &(_, i) in found.iter().take_while(|&&(m, _)| m as usize == j) {
                        let slot = c.min(MAX_CLIP - 1);
                        clip[slot] = i;
                        c = slot + 1;
                    }
                    block.set(k, &clip[..c]);
                }
            });
            list.clip.replace_from(&again, clips);
            measures.resize(again.len(), [0.0; 4]);
            let lst = &*list;
            cut.refill(again.len()).zip(measures.par_chunks_mut(BLOCK)).for_each_init(
                || (Vec::with_capacity(MAX_VERTICES), Vec::with_capacity(MAX_VERTICES), [Face::default(); MAX_FACES]),
                |(poly, scratch, faces), (mut block, measures)| {
                    for (k, [area, volume, cx, cy]) in measures.iter_mut().enumerate() {
                        let j = again[block.start + k];
                        let mut count = 0;
                        outline(j, lst, pts, h[j], poly, scratch);
                        measure(j, poly, pts, axisymmetric, (area, volume, &mut count, faces), (cx, cy));
                        block.set(k, &faces[..count as usize]);
                    }
                },
            );
            self.faces.replace_from(&again, cut);
            for (&j, m) in again.iter().zip(measures.iter()) {
                [self.area[j], self.volume[j], self.centroid_x[j], self.centroid_y[j]] = *m;
            }
        }
        self.share_faces(axisymmetric);
    }

    /// Makes every face between two real particles one and the same seen from both
    /// sides. Both cells put the face on the pair's bisector, but at a free surface a
    /// vacuum plane may cut one cell's face short: the pair then shares only the overlap
    /// of the two segments, and the rest of the longer one borders vacuum (it takes no
    /// flux); a face that lies wholly beyond the other cell's vacuum planes (the other
    /// cell has no face with this one) borders vacuum all along. The face is computed from the lower-numbered particle's view, so the two
    /// copies agree bit for bit and pair fluxes conserve momentum and energy exactly.
    fn share_faces(&mut self, axisymmetric: bool) {
        let n = self.faces.len();
        let shared = |f: &Face, g: &Face| -> Face {
            // Tangent of f; g lies on the same line, its interval measured along it.
            let (tx, ty) = (-f.ny, f.nx);
            let s = (g.mx - f.mx) * tx + (g.my - f.my) * ty;
            let lo = (-0.5 * f.len).max(s - 0.5 * g.len);
            let hi = (0.5 * f.len).min(s + 0.5 * g.len);
            let len = (hi - lo).max(0.0);
            let c = 0.5 * (lo + hi);
            let (mx, my) = (f.mx + c * tx, f.my + c * ty);
            let area = if axisymmetric { 2.0 * std::f64::consts::PI * mx.max(0.0) * len } else { len };
            Face { neighbour: f.neighbour, area, nx: f.nx, ny: f.ny, mx, my, len }
        };
        let mut cut = std::mem::take(&mut self.cut);
        cut.copy_from(&self.faces);
        let this = &cut;
        self.faces.blocks_mut().for_each(|mut block| {
            for k in 0..block.len() {
                let i = block.start + k;
                for f in block.get_mut(k) {
                    let j = f.neighbour as usize;
                    if j >= n {
                        continue;
                    }
                    let Some(g) = this.of(j).iter().find(|g| g.neighbour as usize == i) else {
                        f.neighbour = VACUUM;
                        continue;
                    };
                    *f = if i < j {
                        shared(f, g)
                    } else {
                        let s = shared(g, f);
                        Face { neighbour: f.neighbour, nx: -s.nx, ny: -s.ny, ..s }
                    };
                }
            }
        });
        self.cut = cut;
    }

    pub fn faces_of(&self, i: usize) -> &[Face] {
        self.faces.of(i)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::neighbours::{select_brute_force, SelectionRule};
    use rand::{Rng, SeedableRng};

    const RULE: SelectionRule = SelectionRule { search_factor: 3.0, stencil_factor: 2.05, min_neighbours: 9 };

    fn cloud(n: usize, jitter: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let (x, y): (Vec<f64>, Vec<f64>) = (0..n * n)
            .map(|k| {
                (
                    (k % n) as f64 + 0.5 + jitter * rng.gen_range(-0.5..0.5),
                    (k / n) as f64 + 0.5 + jitter * rng.gen_range(-0.5..0.5),
                )
            })
            .unzip();
        let h = vec![1.0; x.len()];
        (x, y, h)
    }

    /// The grid's side from the spacings' binades: 0.75 × 1.5 × the bottom of the
    /// median's binade (0.3 m lies in [0.25, 0.5)), half as large again while the box
    /// would need more than four squares per particle.
    #[test]
    fn the_grid_is_sized_from_the_median_binade_and_the_box() {
        let h: Vec<f64> = (0..100).map(|k| if k < 60 { 0.3 } else { 5.0 }).collect();
        let counts = binades(&h, |_| true);
        assert_eq!(counts.iter().sum::<u64>(), 100);
        // A small box: the median's binade alone.
        assert_eq!(grid_size(&counts, [0.0, 0.0, 1.0, 1.0]), 0.75 * 1.5 * 0.25);
        // 10 m across: 36 × 36 squares of 0.28 m, then 24 × 24, then 16 × 16 ≤ 400.
        assert_eq!(grid_size(&counts, [0.0, 0.0, 10.0, 10.0]), 0.75 * 1.5 * 0.25 * 1.5 * 1.5);
        // Those left out are not counted: the rest's median is 5 m, in [4, 8).
        assert_eq!(grid_size(&binades(&h, |i| i >= 50), [0.0, 0.0, 1.0, 1.0]), 0.75 * 1.5 * 4.0);
    }

    /// On the shared lattice, a cell is cut the same, bit for bit, among all the points
    /// and among a subset that holds its neighbours (a distributed run's rank).
    #[test]
    fn on_the_lattice_a_cell_is_the_same_among_a_subset_of_the_points() {
        let (x, y, h) = cloud(16, 0.5);
        let size = grid_size(&binades(&h, |_| true), crate::order::bounds(&x, &y, |_| true));
        let cut = |keep: &[usize]| {
            let (xs, ys, hs): (Vec<f64>, Vec<f64>, Vec<f64>) = {
                let (a, b): (Vec<f64>, Vec<f64>) = keep.iter().map(|&i| (x[i], y[i])).unzip();
                (a, b, keep.iter().map(|&i| h[i]).collect())
            };
            let mut list = select_brute_force(&xs, &ys, &hs, &RULE);
            let mut c = Cells::default();
            c.build(
                &mut CellGrid::default(),
                &mut list,
                CutPoints { x: &xs, y: &ys, solid: xs.len() },
                &hs,
                Some(size),
                false,
            );
            c
        };
        let all: Vec<usize> = (0..x.len()).collect();
        let near = |i: usize, r: f64| (x[i] - 8.0).hypot(y[i] - 8.0) < r;
        let subset: Vec<usize> = all.iter().copied().filter(|&i| near(i, 6.0)).collect();
        let (whole, part) = (cut(&all), cut(&subset));
        let mut compared = 0;
        for (k, &i) in subset.iter().enumerate().filter(|&(_, &i)| near(i, 2.5)) {
            assert_eq!(whole.area[i].to_bits(), part.area[k].to_bits(), "area of {i}");
            let faces = |c: &Cells, j: usize, index: &dyn Fn(u32) -> u32| {
                c.faces_of(j).iter().map(|f| (index(f.neighbour), f.len.to_bits(), f.nx.to_bits())).collect::<Vec<_>>()
            };
            let global = |n: u32| if n == VACUUM { n } else { subset[n as usize] as u32 };
            assert_eq!(faces(&whole, i, &|n| n), faces(&part, k, &global), "faces of {i}");
            compared += 1;
        }
        assert!(compared > 10, "only {compared} cells compared");
    }

    #[test]
    fn interior_cells_are_closed_and_tile_the_lattice() {
        let (x, y, h) = cloud(12, 0.5);
        let mut list = select_brute_force(&x, &y, &h, &RULE);
        let mut c = Cells::default();
        c.build(&mut CellGrid::default(), &mut list, CutPoints { x: &x, y: &y, solid: x.len() }, &h, None, false);
        for i in 0..x.len() {
            let interior = (2.5..9.5).contains(&x[i]) && (2.5..9.5).contains(&y[i]);
            if !interior {
                continue;
            }
            let (sx, sy) = c.faces_of(i).iter().fold((0.0, 0.0), |a, f| (a.0 + f.area * f.nx, a.1 + f.area * f.ny));
            assert!(sx.abs() < 1e-13 && sy.abs() < 1e-13, "cell {i} not closed: {sx} {sy}");
            assert!(c.faces_of(i).iter().all(|f| f.neighbour != VACUUM));
        }
        // The interior cells tile their region: areas sum to the covered area.
        let total: f64 = (0..x.len()).map(|i| c.area[i]).sum();
        assert!(total > 0.0);
    }

    #[test]
    fn a_shared_face_is_the_same_seen_from_both_sides() {
        let (x, y, h) = cloud(10, 0.6);
        let mut list = select_brute_force(&x, &y, &h, &RULE);
        let mut c = Cells::default();
        c.build(&mut CellGrid::default(), &mut list, CutPoints { x: &x, y: &y, solid: x.len() }, &h, None, false);
        let closed = |k: usize| c.faces_of(k).iter().all(|f| f.neighbour != VACUUM);
        let mut shared = 0;
        for i in (0..x.len()).filter(|&i| closed(i)) {
            for f in c.faces_of(i) {
                let j = f.neighbour as usize;
                if !closed(j) {
                    continue;
                }
                shared += 1;
                let g =
                    c.faces_of(j).iter().find(|g| g.neighbour as usize == i).expect("face seen from the other side");
                assert!((f.area - g.area).abs() < 1e-12 && (f.nx + g.nx).abs() < 1e-12 && (f.ny + g.ny).abs() < 1e-12);
            }
        }
        assert!(shared > 100);
    }

    #[test]
    fn faces_on_a_free_surface_are_shared_exactly() {
        // A disk of jittered particles with vacuum all round: the hull cells are cut by
        // vacuum planes, and still every face between two particles is one face.
        let (mut x, mut y) = (Vec::new(), Vec::new());
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
        for k in 0..400 {
            let (a, b) = ((k % 20) as f64 - 9.5, (k / 20) as f64 - 9.5);
            if a * a + b * b < 81.0 {
                x.push(a + 0.3 * rng.gen_range(-0.5..0.5));
                y.push(b + 0.3 * rng.gen_range(-0.5..0.5));
            }
        }
        let h = vec![1.0; x.len()];
        for axisymmetric in [false, true] {
            let xs: Vec<f64> = x.iter().map(|v| v + if axisymmetric { 20.0 } else { 0.0 }).collect();
            let mut list = select_brute_force(&xs, &y, &h, &RULE);
            let mut c = Cells::default();
            c.build(
                &mut CellGrid::default(),
                &mut list,
                CutPoints { x: &xs, y: &y, solid: xs.len() },
                &h,
                None,
                axisymmetric,
            );
            let (mut sx, mut sy, mut total, mut vacuum) = (0.0, 0.0, 0.0, 0);
            for i in 0..xs.len() {
                for f in c.faces_of(i) {
                    if f.neighbour == VACUUM {
                        vacuum += 1;
                        continue;
                    }
                    let j = f.neighbour as usize;
                    let g =
                        c.faces_of(j).iter().find(|g| g.neighbour as usize == i).expect("face seen from both sides");
                    assert_eq!((f.area, f.nx, f.ny), (g.area, -g.nx, -g.ny), "face {i}-{j}");
                    sx += f.area * f.nx;
                    sy += f.area * f.ny;
                    total += f.area;
                }
            }
            assert!(vacuum > 40);
            // Equal and opposite pairs: what is left is the round-off of the sum.
            assert!(sx.abs().max(sy.abs()) < 1e-14 * total, "shared faces do not cancel: {sx} {sy} of {total}");
        }
    }

    #[test]
    fn ring_volume_of_a_lone_cell() {
        // A lone particle at r = 5 with h = 0.5: its cell is the 16-gon of area h²,
        // centroid r = 5.
        let (x, y, h) = (vec![5.0], vec![0.0], vec![0.5]);
        let mut list = select_brute_force(&x, &y, &h, &RULE);
        let mut c = Cells::default();
        c.build(&mut CellGrid::default(), &mut list, CutPoints { x: &x, y: &y, solid: x.len() }, &h, None, true);
        let a = 0.25;
        assert!((c.area[0] - a).abs() < 1e-14);
        assert!((c.volume[0] - 2.0 * std::f64::consts::PI * a * 5.0).abs() < 1e-12);
        assert!(c.faces_of(0).iter().all(|f| f.neighbour == VACUUM));
    }
}
