//! The numbering of the cases of a grid: the product of several axes, each a list of
//! values, numbered in mixed radix with the LAST axis varying fastest (as nested loops
//! written in the order of the axes). Case numbers start at 0 and are stable: they depend
//! only on the axes' lengths and order.
//!
//! A shard `K/N` (0 ≤ K < N) holds the cases K, K + N, K + 2N, ...: every N-th case
//! starting at K, so N shards together hold every case exactly once.

use crate::error::ModelError;

/// The product of axes of the given lengths.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Grid {
    sizes: Vec<usize>,
}

impl Grid {
    /// A grid of axes with these lengths (each ≥ 1). No axes: one case.
    pub fn new(sizes: Vec<usize>) -> Result<Self, ModelError> {
        if sizes.contains(&0) {
            return Err(ModelError::inconsistent(
                "grid",
                "an axis of a grid has no values".into(),
            ));
        }
        let mut n: usize = 1;
        for &s in &sizes {
            n = n
                .checked_mul(s)
                .ok_or_else(|| ModelError::inconsistent("grid", "a grid of more than usize::MAX cases".into()))?;
        }
        Ok(Grid { sizes })
    }

    /// The number of cases: the product of the lengths.
    pub fn count(&self) -> usize {
        self.sizes.iter().product()
    }

    /// The index on every axis of case `case` (< `count()`), the last axis fastest.
    pub fn digits(&self, mut case: usize) -> Vec<usize> {
        let mut d = vec![0; self.sizes.len()];
        for (slot, &s) in d.iter_mut().zip(&self.sizes).rev() {
            *slot = case % s;
            case /= s;
        }
        d
    }
}

/// Every N-th case starting at K.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// K, 0 ≤ K < N.
    pub index: usize,
    /// N ≥ 1.
    pub count: usize,
}

impl Shard {
    /// The whole grid: shard 0/1.
    pub const ALL: Shard = Shard { index: 0, count: 1 };

    /// Shard K/N, checked: N ≥ 1 and 0 ≤ K < N.
    pub fn new(index: usize, count: usize) -> Result<Self, ModelError> {
        if count == 0 || index >= count {
            return Err(ModelError::inconsistent(
                "shard",
                format!("shard {index}/{count}: expected K/N with N >= 1 and 0 <= K < N"),
            ));
        }
        Ok(Shard { index, count })
    }

    /// Whether case `case` belongs to this shard.
    pub fn contains(&self, case: usize) -> bool {
        case % self.count == self.index
    }

    /// The cases of this shard out of `total`, in order.
    pub fn cases(&self, total: usize) -> impl Iterator<Item = usize> {
        (self.index..total).step_by(self.count)
    }

    /// How many of `total` cases this shard holds.
    pub fn len(&self, total: usize) -> usize {
        total.saturating_sub(self.index).div_ceil(self.count)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn last_axis_fastest() {
        let g = Grid::new(vec![2, 3]).unwrap();
        assert_eq!(g.count(), 6);
        let all: Vec<Vec<usize>> = (0..6).map(|i| g.digits(i)).collect();
        assert_eq!(all, [[0, 0], [0, 1], [0, 2], [1, 0], [1, 1], [1, 2]]);
        assert_eq!(Grid::new(vec![]).unwrap().count(), 1);
        assert!(Grid::new(vec![3, 0]).is_err());
    }

    #[test]
    fn shards_partition_the_cases() {
        for n in 1..6 {
            let mut seen = [0; 17];
            for k in 0..n {
                let s = Shard::new(k, n).unwrap();
                assert_eq!(s.cases(17).count(), s.len(17));
                for c in s.cases(17) {
                    assert!(s.contains(c));
                    seen[c] += 1;
                }
            }
            assert!(seen.iter().all(|&x| x == 1));
        }
        assert!(Shard::new(2, 2).is_err());
        assert!(Shard::new(0, 0).is_err());
    }
}
