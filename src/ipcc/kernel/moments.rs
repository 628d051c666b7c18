//! The per-link kernel moments as a sparse table: only the (object sample, link) pairs with a
//! nonzero moment are stored, sorted by sample and then by link.

use nalgebra::{Point3, Vector3};

use super::MOMENTS_PER_LINK;

/// The moments of one (object sample, link) pair.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MomentEntry {
    /// Index of the object sample.
    pub target: u32,
    /// Column block: the position of the link in [`KernelMoments::links`].
    pub block: u32,
    /// `[a, u.x, u.y, u.z, (x cross u).x, .y, .z]` (see [`crate::ipcc::kernel`]).
    pub m: [f64; MOMENTS_PER_LINK],
}

impl MomentEntry {
    /// The entry of sample `target` at `x` (m) with `a = sum_y K` and `u = sum_y (x - y) K` (m).
    pub fn new(target: u32, block: u32, x: &Point3<f64>, a: f64, u: Vector3<f64>) -> MomentEntry {
        let xu = x.coords.cross(&u);
        MomentEntry {
            target,
            block,
            m: [a, u.x, u.y, u.z, xu.x, xu.y, xu.z],
        }
    }
}

/// The moments of every (object sample, link) pair that has any: entries sorted by
/// `(target, block)`, each pair at most once. Absent pairs are zero (every hand sample of the
/// link is beyond the evaluator's reach of that object sample).
#[derive(Clone, Debug, PartialEq)]
pub struct KernelMoments {
    /// The link indices (into `Robot::links`), in the order of the column blocks.
    pub links: Vec<usize>,
    target_count: usize,
    entries: Vec<MomentEntry>,
}

impl KernelMoments {
    /// The table over `target_count` object samples and the column blocks `links`.
    ///
    /// # Panics
    /// If the entries are not sorted by `(target, block)` without repeats, or refer to a
    /// target or block out of range (a bug of the evaluator, not of the input).
    pub fn new(links: Vec<usize>, target_count: usize, entries: Vec<MomentEntry>) -> Self {
        let sorted = entries
            .windows(2)
            .all(|w| (w[0].target, w[0].block) < (w[1].target, w[1].block));
        let in_range = entries
            .last()
            .is_none_or(|e| (e.target as usize) < target_count)
            && entries.iter().all(|e| (e.block as usize) < links.len());
        assert!(sorted && in_range, "kernel moments out of order or range");
        KernelMoments {
            links,
            target_count,
            entries,
        }
    }

    /// Number of object samples.
    pub fn target_count(&self) -> usize {
        self.target_count
    }

    /// The stored entries, sorted by `(target, block)`.
    pub fn entries(&self) -> &[MomentEntry] {
        &self.entries
    }

    /// The moments of object sample `x` and column block `block` (zero when absent).
    pub fn get(&self, x: usize, block: usize) -> [f64; MOMENTS_PER_LINK] {
        let key = (x as u32, block as u32);
        match self
            .entries
            .binary_search_by(|e| (e.target, e.block).cmp(&key))
        {
            Ok(i) => self.entries[i].m,
            Err(_) => [0.0; MOMENTS_PER_LINK],
        }
    }

    /// `sum_l weight_l a_l(x)` for every object sample: with `weight_l` the area per sample of
    /// link `l` this is the kernel integral `int_{S_r} K(|x - y|) dy` of Eq. 4 (m^2).
    pub fn kernel_integral(&self, link_weights: &[f64]) -> Vec<f64> {
        assert_eq!(link_weights.len(), self.links.len());
        let mut c = vec![0.0; self.target_count];
        for e in &self.entries {
            c[e.target as usize] += link_weights[e.block as usize] * e.m[0];
        }
        c
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn entry(target: u32, block: u32, a: f64) -> MomentEntry {
        MomentEntry::new(target, block, &Point3::new(1.0, 2.0, 3.0), a, Vector3::x())
    }

    #[test]
    fn lookup_and_kernel_integral() {
        let m = KernelMoments::new(
            vec![4, 7],
            3,
            vec![entry(0, 1, 2.0), entry(2, 0, 1.0), entry(2, 1, 3.0)],
        );
        assert_eq!(m.get(2, 1)[0], 3.0);
        assert_eq!(m.get(1, 0), [0.0; MOMENTS_PER_LINK]);
        // x cross u with x = (1, 2, 3), u = (1, 0, 0) is (0, 3, -2).
        assert_eq!(m.get(0, 1)[4..], [0.0, 3.0, -2.0]);
        assert_eq!(m.kernel_integral(&[10.0, 100.0]), vec![200.0, 0.0, 310.0]);
    }

    #[test]
    #[should_panic(expected = "out of order")]
    fn unsorted_entries_are_a_bug() {
        KernelMoments::new(vec![0, 1], 2, vec![entry(1, 0, 1.0), entry(0, 0, 1.0)]);
    }
}
