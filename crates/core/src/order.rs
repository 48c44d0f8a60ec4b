//! Particle order along a space-filling curve (Morton, or Z-order): particles near in
//! space are near in memory, so the neighbour, cell and rate loops read memory that is
//! already in cache. The particles move, so the order is renewed every
//! [`crate::Numerics::reorder_every`] steps.
//!
//! The key of a particle is its position quantised to a 2¹⁶ × 2¹⁶ grid over the
//! particles' bounding box, the bits of the two coordinates interleaved; ties (two
//! particles in one grid cell) go by id, so the order depends on the state alone and
//! not on the thread count. Each particle keeps its key until the next renewal
//! ([`crate::Particles::order`]); the box is the whole cloud's, every rank's in a
//! distributed run, whose ranks each own a range of the curve.

use rayon::prelude::*;

/// Spreads the 16 low bits of `v` to the even bits of the result.
fn spread(v: u32) -> u64 {
    let mut x = v as u64 & 0xffff;
    x = (x | (x << 8)) & 0x00ff_00ff;
    x = (x | (x << 4)) & 0x0f0f_0f0f;
    x = (x | (x << 2)) & 0x3333_3333;
    x = (x | (x << 1)) & 0x5555_5555;
    x
}

/// Morton key of the grid cell (i, j).
pub fn morton(i: u32, j: u32) -> u64 {
    spread(i) | (spread(j) << 1)
}

/// The bounding box `[x0, y0, x1, y1]` (m) of the points at (x, y) for which `counted`
/// holds.
pub fn bounds(x: &[f64], y: &[f64], counted: impl Fn(usize) -> bool) -> [f64; 4] {
    (0..x.len())
        .filter(|&k| counted(k))
        .fold([f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY], |b, k| {
            [b[0].min(x[k]), b[1].min(y[k]), b[2].max(x[k]), b[3].max(y[k])]
        })
}

/// Morton key of each point at (x, y) on the grid over the box `[x0, y0, x1, y1]`.
pub fn morton_keys(x: &[f64], y: &[f64], [x0, y0, x1, y1]: [f64; 4], keys: &mut Vec<u64>) {
    let scale = |lo: f64, hi: f64| if hi > lo { 65535.0 / (hi - lo) } else { 0.0 };
    let (sx, sy) = (scale(x0, x1), scale(y0, y1));
    let cell = |v: f64, lo: f64, s: f64| ((v - lo) * s).clamp(0.0, 65535.0) as u32;
    keys.clear();
    keys.par_extend((0..x.len()).into_par_iter().map(|k| morton(cell(x[k], x0, sx), cell(y[k], y0, sy))));
}

/// The indices that put particles of places `order` and ids `id` in the order of
/// `(order, id)`.
pub fn sorted_order(order: &[u64], id: &[u64]) -> Vec<u32> {
    let mut keyed: Vec<(u64, u64, u32)> = (0..id.len()).into_par_iter().map(|k| (order[k], id[k], k as u32)).collect();
    keyed.par_sort_unstable();
    keyed.into_iter().map(|(_, _, k)| k).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn morton_keys_interleave_the_bits() {
        assert_eq!(morton(0, 0), 0);
        assert_eq!(morton(1, 0), 1);
        assert_eq!(morton(0, 1), 2);
        assert_eq!(morton(1, 1), 3);
        assert_eq!(morton(2, 0), 4);
        assert_eq!(morton(0xffff, 0xffff), 0xffff_ffff);
    }

    #[test]
    fn the_order_visits_quadrants_one_after_another() {
        // A 4 × 4 lattice in row-major order: the Z-curve takes the lower-left 2 × 2
        // block first, then the lower-right, the upper-left, the upper-right.
        let (x, y): (Vec<f64>, Vec<f64>) = (0..16).map(|k| ((k % 4) as f64, (k / 4) as f64)).unzip();
        let id: Vec<u64> = (0..16).collect();
        let mut keys = Vec::new();
        morton_keys(&x, &y, bounds(&x, &y, |_| true), &mut keys);
        let order = sorted_order(&keys, &id);
        assert_eq!(order, vec![0, 1, 4, 5, 2, 3, 6, 7, 8, 9, 12, 13, 10, 11, 14, 15]);
    }
}
