//! Per-particle lists of varying length (neighbours, clip lists, stencil coefficients,
//! faces), stored by blocks of [`BLOCK`] particles.
//!
//! The lists of particle `i` are `blocks[i / BLOCK][first[i]..][..count[i]]`: one
//! growable array per block, so that the store holds only the entries there are (a
//! fixed number of slots per particle holds two to three times as many) and is filled
//! block by block in parallel, in the same order at any thread count. A block's array
//! keeps its capacity from step to step; where it has grown by doubling it is trimmed
//! back to what it holds and a sixteenth more, so that the store stays near its size.

use rayon::prelude::*;

/// Particles per block.
pub const BLOCK: usize = 256;

#[derive(Clone, Debug, Default)]
pub struct Ragged<T> {
    count: Vec<u32>,
    first: Vec<u32>,
    blocks: Vec<Vec<T>>,
}

/// One block's lists, being written in order (particle `start`, `start + 1`, …) or
/// changed in place. Its array is trimmed when the view is dropped.
pub struct BlockMut<'a, T> {
    /// The block's first particle.
    pub start: usize,
    entries: &'a mut Vec<T>,
    first: &'a mut [u32],
    count: &'a mut [u32],
}

impl<T: Copy> BlockMut<'_, T> {
    /// Particles in the block.
    pub fn len(&self) -> usize {
        self.count.len()
    }

    pub fn is_empty(&self) -> bool {
        self.count.is_empty()
    }

    /// Sets the list of the block's `k`-th particle; a refilled block's lists are set
    /// in order of `k`.
    pub fn set(&mut self, k: usize, list: &[T]) {
        self.first[k] = self.entries.len() as u32;
        self.count[k] = list.len() as u32;
        self.entries.extend_from_slice(list);
    }

    pub fn get_mut(&mut self, k: usize) -> &mut [T] {
        let a = self.first[k] as usize;
        &mut self.entries[a..a + self.count[k] as usize]
    }
}

impl<T> Drop for BlockMut<'_, T> {
    fn drop(&mut self) {
        trim(self.entries);
    }
}

/// Gives back what doubling added beyond the block's entries and a sixteenth.
fn trim<T>(v: &mut Vec<T>) {
    let keep = v.len() + v.len() / 16;
    if v.capacity() > keep + v.len() / 16 + 16 {
        v.shrink_to(keep);
    }
}

impl<T: Copy + Send + Sync> Ragged<T> {
    /// Number of lists.
    pub fn len(&self) -> usize {
        self.count.len()
    }

    pub fn is_empty(&self) -> bool {
        self.count.is_empty()
    }

    /// The list of particle `i`.
    pub fn of(&self, i: usize) -> &[T] {
        let a = self.first[i] as usize;
        &self.blocks[i / BLOCK][a..a + self.count[i] as usize]
    }

    /// Every block of `n` emptied lists, to be set in order, in parallel.
    pub fn refill(&mut self, n: usize) -> impl IndexedParallelIterator<Item = BlockMut<'_, T>> {
        self.count.resize(n, 0);
        self.first.resize(n, 0);
        self.blocks.resize_with(n.div_ceil(BLOCK), Vec::new);
        self.blocks.iter_mut().for_each(Vec::clear);
        self.blocks_mut()
    }

    /// Every block, to change its lists' entries in place, in parallel.
    pub fn blocks_mut(&mut self) -> impl IndexedParallelIterator<Item = BlockMut<'_, T>> {
        let n = self.count.len();
        self.blocks[..n.div_ceil(BLOCK)]
            .par_iter_mut()
            .zip(self.first.par_chunks_mut(BLOCK))
            .zip(self.count.par_chunks_mut(BLOCK))
            .enumerate()
            .map(|(b, ((entries, first), count))| BlockMut { start: b * BLOCK, entries, first, count })
    }

    /// Replaces the lists of the particles `which` (ascending) by `lists.of(0)`,
    /// `lists.of(1)`, …, block by block in parallel. The new lists go to the end of their
    /// blocks and the old ones' entries stay unused until the block is refilled.
    pub fn replace_from(&mut self, which: &[usize], lists: &Ragged<T>) {
        self.blocks_mut().for_each(|mut block| {
            let lo = which.partition_point(|&i| i < block.start);
            let hi = which.partition_point(|&i| i < block.start + block.len());
            block.entries.reserve_exact((lo..hi).map(|m| lists.of(m).len()).sum());
            for (m, &i) in which.iter().enumerate().take(hi).skip(lo) {
                block.set(i - block.start, lists.of(m));
            }
        });
    }

    /// The same lists as `other`, reusing this store's arrays.
    pub fn copy_from(&mut self, other: &Self) {
        self.count.clone_from(&other.count);
        self.first.clone_from(&other.first);
        self.blocks.resize_with(other.blocks.len(), Vec::new);
        self.blocks.par_iter_mut().zip(&other.blocks).for_each(|(a, b)| {
            a.clear();
            a.reserve_exact(b.len());
            a.extend_from_slice(b);
        });
    }

    /// Bytes the store holds (its arrays' capacities).
    #[cfg(test)]
    fn bytes(&self) -> usize {
        let entries: usize = self.blocks.iter().map(Vec::capacity).sum();
        entries * std::mem::size_of::<T>() + 4 * (self.count.capacity() + self.first.capacity())
    }
}

impl<T: Copy + Send + Sync + PartialEq> PartialEq for Ragged<T> {
    /// The same lists, wherever they lie in the blocks.
    fn eq(&self, other: &Self) -> bool {
        self.len() == other.len() && (0..self.len()).all(|i| self.of(i) == other.of(i))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn filled(n: usize) -> Ragged<u32> {
        let mut r = Ragged::default();
        r.refill(n).for_each(|mut b| {
            for k in 0..b.len() {
                let i = (b.start + k) as u32;
                let list: Vec<u32> = (0..i % 7).map(|m| 10 * i + m).collect();
                b.set(k, &list);
            }
        });
        r
    }

    #[test]
    fn lists_come_back_as_set_across_blocks() {
        let r = filled(3 * BLOCK + 5);
        assert_eq!(r.len(), 3 * BLOCK + 5);
        for i in 0..r.len() {
            let expected: Vec<u32> = (0..i as u32 % 7).map(|m| 10 * i as u32 + m).collect();
            assert_eq!(r.of(i), &expected[..], "list {i}");
        }
    }

    #[test]
    fn replaced_lists_are_found_and_their_neighbours_are_untouched() {
        let mut r = filled(600);
        let before = r.clone();
        let mut lists = Ragged::default();
        lists.refill(3).for_each(|mut b| (0..b.len()).for_each(|k| b.set(k, &vec![k as u32; 9 + k])));
        let which = [3, 300, 301];
        r.replace_from(&which, &lists);
        for (k, &i) in which.iter().enumerate() {
            assert_eq!(r.of(i), &vec![k as u32; 9 + k][..]);
        }
        assert!((0..600).filter(|i| !which.contains(i)).all(|i| r.of(i) == before.of(i)));
        assert!(r != before);
        let mut copy = Ragged::default();
        copy.copy_from(&r);
        assert!(copy == r);
    }

    #[test]
    fn a_refill_with_shorter_lists_gives_back_its_spare_capacity() {
        let mut r: Ragged<u64> = Ragged::default();
        r.refill(BLOCK).for_each(|mut b| (0..b.len()).for_each(|k| b.set(k, &[1; 20])));
        r.refill(BLOCK).for_each(|mut b| (0..b.len()).for_each(|k| b.set(k, &[2; 5])));
        let held = 5 * BLOCK;
        assert!(r.bytes() - 8 * BLOCK <= 8 * (held + held / 8 + 16), "{} bytes for {held} entries", r.bytes());
        assert!((0..BLOCK).all(|i| r.of(i) == [2; 5]));
    }
}
