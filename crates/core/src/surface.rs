//! Fictitious points outside free surfaces (spec §1.6).
//!
//! A particle whose neighbours leave an angular gap wider than 120° lies on a free
//! surface (checked only where the search found an empty 45° sector). Its outward normal is `n = −Σ_j d̂_j / |Σ_j d̂_j|`
//! over its near neighbours (the direction they are not), and a vacuum point is put at
//! `x_i + g n`, where `g` is the depth of its nearest neighbour inwards (within 53° of
//! `−n`): the mirror of the row beneath. The bisector with that point bounds the cell
//! half a row out, as if the body went on one more row — so a body's cells add up to
//! its shape and the surface particles start at the density they were given; the vacuum
//! points of a surface together bound the cells of the particles beside them too, which
//! keeps a cell from jumping in size when a particle's own surface test flips.
//!
//! The points carry no state: faces towards them are vacuum faces (zero pressure). They
//! are found once per step, at the step's start, and move with their particles within it.
//!
//! A solid's density follows its own volume `m/ρ` (its faces' volume rate), not its
//! cell; inside a body the cells tile it and the two agree, but at a surface the cell's
//! outer side is set by the mirror rule alone, and nothing ties it to the matter. Where
//! asked ([`crate::simulation::Numerics::match_surface_volumes`]), a solid surface
//! particle whose cell is smaller than its own volume has its point moved out along
//! its normal until the cell holds it: one Newton step per stage on the cell's volume
//! `V(g)`, whose rate is half the area of its vacuum faces (`dV/dg = A_vac/2`: the face
//! moves half as far as the point), `g' = g + 2 (m/ρ − V)/A_vac`, at most twice `g`.
//! A cell smaller than its matter is what lets a surface particle sink among its
//! neighbours: its faces cannot carry the weight of what it holds, and the mirror rule
//! draws the cell's top down with it. Only outwards, and only where the own volume is
//! within twice the cell's: a surface cell larger than its matter is a surface being
//! released (a crater's floor, debris); matching those too (pulling their points in)
//! made the 55 km impact's axis column ten times as energetic (docs/verification.md).

use crate::boundary::Image;
use crate::cells::{Cells, VACUUM};
use crate::neighbours::NeighbourList;
use rayon::prelude::*;

/// A vacuum point closer than this fraction of its depth `g` to a neighbour of its
/// particle would lie inside the body (a thin layer, a concave corner): it is left out.
const CLEARANCE: f64 = 0.5;
/// Cosine of the widest angle from −n of a neighbour that sets the depth: 53°, clear of
/// both the 45° of a square lattice's corner (whose depth is then that of the edge
/// particles beside it, so that its cell is a lattice cell) and the 60° of a hexagonal
/// one — a neighbour exactly on the bound would make the depth hang on round-off.
const INWARD: f64 = 0.6;
/// Neighbours within this multiple of the nearest distance set the normal.
const NEAR: f64 = 1.5;
/// Widest angular gap between neighbours, in radians, of a particle inside the body.
const GAP: f64 = 2.0 * std::f64::consts::FRAC_PI_3;
/// Largest factor by which a solid's own volume may exceed its surface cell's for the
/// cell to be matched to it, and by which one Newton step may move its point out.
const MATCHED: f64 = 2.0;

/// The widest angle between consecutive neighbours of particle i, seen from it.
fn widest_gap(list: &NeighbourList, px: &[f64], py: &[f64], i: usize) -> f64 {
    let mut angles = [0.0f64; crate::neighbours::MAX_NEIGHBOURS];
    let k = list.of(i).len();
    for (a, &j) in angles.iter_mut().zip(list.of(i)) {
        *a = (py[j as usize] - py[i]).atan2(px[j as usize] - px[i]);
    }
    let angles = &mut angles[..k];
    angles.sort_unstable_by(f64::total_cmp);
    let wrap = angles[0] + std::f64::consts::TAU - angles[k - 1];
    angles.windows(2).map(|w| w[1] - w[0]).fold(wrap, f64::max)
}

#[derive(Clone, Debug, Default)]
pub struct VacuumPoints {
    /// The particle each point belongs to.
    pub owner: Vec<u32>,
    /// Offset of the point from its particle (m).
    pub dx: Vec<f64>,
    pub dy: Vec<f64>,
    /// Scratch: the offset of every real particle's point (NaN: none).
    offset: Vec<(f64, f64)>,
}

impl VacuumPoints {
    pub fn len(&self) -> usize {
        self.owner.len()
    }

    pub fn is_empty(&self) -> bool {
        self.owner.is_empty()
    }

    /// Finds the surface particles of the first `list.len()` points (the real
    /// particles; the rest of `px, py` are images) and places their vacuum points.
    pub fn find(&mut self, list: &NeighbourList, px: &[f64], py: &[f64]) {
        let n = list.len();
        self.offset.resize(n, (f64::NAN, f64::NAN));
        self.offset
            .par_iter_mut()
            .enumerate()
            .for_each(|(i, o)| *o = offset(list, px, py, i).unwrap_or((f64::NAN, f64::NAN)));
        self.owner.clear();
        self.dx.clear();
        self.dy.clear();
        for (i, &(dx, dy)) in self.offset.iter().enumerate() {
            if dx.is_finite() {
                self.owner.push(i as u32);
                self.dx.push(dx);
                self.dy.push(dy);
            }
        }
    }

    /// Moves out the point of each surface particle whose own volume (`own(i)`, m³ in
    /// RZ, m² planar: a solid's) exceeds its cell in `cells`, by one Newton step along
    /// its normal towards a cell of that volume (see the module's notes). Returns
    /// whether any moved.
    pub fn match_volumes(&mut self, cells: &Cells, own: impl Fn(usize) -> Option<f64>) -> bool {
        let mut moved = false;
        for k in 0..self.len() {
            let i = self.owner[k] as usize;
            let Some(v) = own(i) else { continue };
            if !(v > cells.volume[i] && v <= MATCHED * cells.volume[i]) {
                continue;
            }
            let vacuum: f64 = cells.faces_of(i).iter().filter(|f| f.neighbour == VACUUM).map(|f| f.area).sum();
            if !(vacuum > 0.0) {
                continue;
            }
            let g = self.dx[k].hypot(self.dy[k]);
            let to = (g + 2.0 * (v - cells.volume[i]) / vacuum).min(MATCHED * g);
            if to > g {
                moved = true;
                let f = to / g;
                self.dx[k] *= f;
                self.dy[k] *= f;
                self.offset[i] = (self.dx[k], self.dy[k]);
            }
        }
        moved
    }

    /// Appends the points' positions, with their particles at `(x, y)`, to `(ox, oy)`;
    /// then the images of the points of particles that have images, so that a surface
    /// that crosses a periodic or mirror side is bounded alike on both sides of it.
    pub fn append_positions(&self, x: &[f64], y: &[f64], images: &[Image], ox: &mut Vec<f64>, oy: &mut Vec<f64>) {
        for k in 0..self.len() {
            let i = self.owner[k] as usize;
            ox.push(x[i] + self.dx[k]);
            oy.push(y[i] + self.dy[k]);
        }
        for im in images {
            let s = im.source as usize;
            let (dx, dy) = self.offset[s];
            if dx.is_finite() {
                let (a, b) = im.map(x[s] + dx, y[s] + dy);
                ox.push(a);
                oy.push(b);
            }
        }
    }
}

/// The offset of particle i's vacuum point, if it is on a surface.
fn offset(list: &NeighbourList, px: &[f64], py: &[f64], i: usize) -> Option<(f64, f64)> {
    if list.empty_sectors[i] == 0 || list.of(i).is_empty() {
        return None;
    }
    let (xi, yi) = (px[i], py[i]);
    if widest_gap(list, px, py, i) < GAP {
        return None; // a small cell whose search radius fell short, not a surface
    }
    let dist = |j: u32| ((px[j as usize] - xi).powi(2) + (py[j as usize] - yi).powi(2)).sqrt();
    let nearest = list.of(i).iter().map(|&j| dist(j)).fold(f64::INFINITY, f64::min);
    // The near neighbours only: the stencil's far members are picked sector by sector
    // and would tilt the normal of a flat surface.
    let (mut sx, mut sy) = (0.0, 0.0);
    for &j in list.of(i) {
        let d = dist(j);
        if d <= NEAR * nearest {
            sx -= (px[j as usize] - xi) / d;
            sy -= (py[j as usize] - yi) / d;
        }
    }
    let s = (sx * sx + sy * sy).sqrt();
    if s < 1e-6 * list.of(i).len() as f64 {
        return None; // neighbours all round after all
    }
    let (nx, ny) = (sx / s, sy / s);
    let mut depth = f64::INFINITY;
    for &j in list.of(i) {
        let (dx, dy) = (px[j as usize] - xi, py[j as usize] - yi);
        let d = (dx * dx + dy * dy).sqrt();
        let inward = -(dx * nx + dy * ny);
        if inward > INWARD * d {
            depth = depth.min(inward);
        }
    }
    let g = if depth.is_finite() { depth } else { nearest };
    let (gx, gy) = (xi + g * nx, yi + g * ny);
    let inside = list
        .of(i)
        .iter()
        .any(|&j| (px[j as usize] - gx).powi(2) + (py[j as usize] - gy).powi(2) < (CLEARANCE * g).powi(2));
    (!inside).then_some((g * nx, g * ny))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::neighbours::{select_brute_force, SelectionRule};

    const RULE: SelectionRule = SelectionRule { search_factor: 3.0, stencil_factor: 2.05, min_neighbours: 9 };

    #[test]
    fn the_top_row_of_a_block_mirrors_the_row_beneath() {
        // A 10 × 6 block of spacing 1: the top row's points sit one row above it, the
        // interior has none.
        let (x, y): (Vec<f64>, Vec<f64>) = (0..60).map(|k| ((k % 10) as f64, (k / 10) as f64)).unzip();
        let h = vec![1.0; x.len()];
        let list = select_brute_force(&x, &y, &h, &RULE);
        let mut v = VacuumPoints::default();
        v.find(&list, &x, &y);
        for k in 0..v.len() {
            let i = v.owner[k] as usize;
            assert!(
                x[i] == 0.0 || x[i] == 9.0 || y[i] == 0.0 || y[i] == 5.0,
                "interior particle {i} has a vacuum point"
            );
        }
        for i in 53..57 {
            let k = v.owner.iter().position(|&o| o as usize == i).expect("top row on the surface");
            assert!(v.dx[k].abs() < 1e-12 && (v.dy[k] - 1.0).abs() < 1e-12, "offset {} {}", v.dx[k], v.dy[k]);
        }
    }

    #[test]
    fn a_surface_cell_smaller_than_its_matter_is_matched_to_it() {
        // The same block, its top row holding 1.2 times the volume its mirrored cells
        // give (they are 1 × 1), but for one particle holding 0.8: one Newton step
        // moves the points of the others to 1.4 above the row, which puts their cells'
        // tops at 0.7 and their areas at 1.2 (exact: a rectangle's area is linear in
        // the point's distance); the one whose cell is larger than its matter keeps
        // its point and its cell, and so do the rows beneath. (The corners' cells, cut
        // by their diagonal points, and the cells beside the unmoved point, whose
        // corners it cuts, are not rectangles.)
        let (x, y): (Vec<f64>, Vec<f64>) = (0..60).map(|k| ((k % 10) as f64, (k / 10) as f64)).unzip();
        let h = vec![1.0; x.len()];
        let mut list = select_brute_force(&x, &y, &h, &RULE);
        let mut v = VacuumPoints::default();
        v.find(&list, &x, &y);
        let cut = |v: &VacuumPoints, list: &mut NeighbourList| {
            let (mut cx, mut cy) = (x.clone(), y.clone());
            v.append_positions(&x, &y, &[], &mut cx, &mut cy);
            let mut cells = Cells::default();
            let pts = crate::cells::CutPoints { x: &cx, y: &cy, solid: x.len() };
            cells.build(&mut crate::neighbours::CellGrid::default(), list, pts, &h, None, false);
            cells
        };
        let before = cut(&v, &mut list);
        let own = |i: usize| {
            Some(match i {
                55 => 0.8,
                51..=58 => 1.2,
                _ => before.volume[i],
            })
        };
        assert!(v.match_volumes(&before, own));
        let after = cut(&v, &mut list);
        for i in (0..50).filter(|i| (2..8).contains(&(i % 10))).chain([52, 53, 55, 57]) {
            let want = if i == 55 || i < 50 { before.volume[i] } else { 1.2 };
            assert!((after.volume[i] - want).abs() < 1e-12, "cell {i}: {} against {want}", after.volume[i]);
        }
        let point = |i: u32| v.dy[v.owner.iter().position(|&o| o == i).expect("on the surface")];
        assert!((point(53) - 1.4).abs() < 1e-12 && point(55) == 1.0, "points at {} and {}", point(53), point(55));
    }
}
