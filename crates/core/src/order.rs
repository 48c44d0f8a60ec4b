//! Particle order along a space-filling curve (Morton, or Z-order): particles near in
//! space are near in memory, so the neighbour, cell and rate loops read memory that is
//! already in cache. The particles move, so the order is renewed every
//! [`crate::Numerics::reorder_every`] steps.
//!
//! The key of a particle is its position quantised to a 2¹⁶ × 2¹⁶ grid over the
//! particles' bounding box, the bits of the two coordinates interleaved; ties (two
//! particles in one grid cell) go by id, so the order depends on the state alone and
//! not on the thread count.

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

/// The indices of the particles at (x, y) with ids `id`, in Morton order.
pub fn morton_order(x: &[f64], y: &[f64], id: &[u64]) -> Vec<u32> {
    let lo_hi = |v: &[f64]| v.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &q| (a.min(q), b.max(q)));
    let ((x0, x1), (y0, y1)) = (lo_hi(x), lo_hi(y));
    let scale = |lo: f64, hi: f64| if hi > lo { 65535.0 / (hi - lo) } else { 0.0 };
    let (sx, sy) = (scale(x0, x1), scale(y0, y1));
    let mut keyed: Vec<(u64, u64, u32)> = (0..x.len())
        .into_par_iter()
        .map(|k| {
            let (i, j) = (((x[k] - x0) * sx) as u32, ((y[k] - y0) * sy) as u32);
            (morton(i, j), id[k], k as u32)
        })
        .collect();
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
        let order = morton_order(&x, &y, &id);
        assert_eq!(order, vec![0, 1, 4, 5, 2, 3, 6, 7, 8, 9, 12, 13, 10, 11, 14, 15]);
    }
}
