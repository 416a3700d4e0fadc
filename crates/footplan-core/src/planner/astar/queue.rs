//! The A*'s open list: binary heaps in buckets of the key, popped in exactly the order of one
//! binary heap of [`Open`] entries (smallest f, then largest g, then oldest).
//!
//! Why buckets: a search of a million states keeps a heap of a million entries, and each pop
//! walks its twenty levels through memory the cache no longer holds (15 % of room20's A*). The
//! keys of the entries still worth popping lie within a few units (the plan costs an integer
//! number of units, and a pass ends at the incumbent's cost), so a bucket of an eighth of a
//! unit holds a small heap that stays in cache, and the buckets are visited in key order.

use std::collections::BinaryHeap;

use crate::planner::astar::state::Open;

/// Buckets per unit of key.
const PER_UNIT: f64 = 8.0;
/// Number of buckets: keys of 8,192 units and above (and NaN) share the last one.
const BUCKETS: usize = 1 << 16;

/// A priority queue of [`Open`] entries (see the module documentation).
#[derive(Default)]
pub(super) struct OpenList {
    /// Bucket `b` holds the entries whose key lies in `[b, b + 1) / PER_UNIT` (the first also
    /// those below, the last those above); grown on demand.
    buckets: Vec<BinaryHeap<Open>>,
    /// No bucket below this one holds an entry (`buckets.len()` when the list is empty).
    min: usize,
    len: usize,
}

/// The bucket of key `f`: monotone in `f64::total_cmp` over non-negative keys, infinity and
/// NaN, so that bucket order never contradicts the heap order.
fn bucket(f: f64) -> usize {
    let x = f * PER_UNIT;
    if x.is_nan() || x >= (BUCKETS - 1) as f64 {
        BUCKETS - 1
    } else if x > 0.0 {
        x as usize
    } else {
        0
    }
}

impl OpenList {
    /// Adds an entry.
    pub(super) fn push(&mut self, o: Open) {
        let b = bucket(o.f);
        if b >= self.buckets.len() {
            self.buckets.resize_with(b + 1, BinaryHeap::new);
        }
        self.buckets[b].push(o);
        self.min = if self.len == 0 { b } else { self.min.min(b) };
        self.len += 1;
    }

    /// The entry to pop next.
    pub(super) fn peek(&self) -> Option<&Open> {
        self.buckets.get(self.min).and_then(|h| h.peek())
    }

    /// Removes and returns the entry to pop next.
    pub(super) fn pop(&mut self) -> Option<Open> {
        let o = self.buckets.get_mut(self.min)?.pop()?;
        self.len -= 1;
        if self.len == 0 {
            self.min = self.buckets.len();
        } else {
            // Bounded: some bucket above holds an entry.
            while self.buckets[self.min].is_empty() {
                self.min += 1;
            }
        }
        Some(o)
    }

    /// Every entry, in no particular order.
    pub(super) fn iter(&self) -> impl Iterator<Item = &Open> + '_ {
        self.buckets.iter().flat_map(|h| h.iter())
    }

    /// Removes every entry (in no particular order); the buckets keep their memory.
    pub(super) fn drain(&mut self) -> Vec<Open> {
        let mut out = Vec::with_capacity(self.len);
        for h in &mut self.buckets {
            out.extend(h.drain());
        }
        self.len = 0;
        self.min = self.buckets.len();
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::search::NodeId;

    /// Pops in exactly the order of one binary heap, whatever the keys (ties, far apart,
    /// infinite, NaN) and however pushes and pops interleave.
    #[test]
    fn pops_like_one_binary_heap() {
        let mut rng = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            rng ^= rng << 13;
            rng ^= rng >> 7;
            rng ^= rng << 17;
            rng
        };
        let mut ours = OpenList::default();
        let mut heap = BinaryHeap::new();
        for i in 0..20_000u32 {
            let r = next();
            let f = match r % 10 {
                0 => f64::INFINITY,
                1 => f64::NAN,
                2 => 9_000.0 + (r >> 20) as f64 % 100.0,
                3 => 0.0,
                _ => ((r >> 8) % 4000) as f64 / 37.0,
            };
            let o = Open { f, g: ((r >> 40) % 5) as u32, idx: NodeId::from_index(i as usize) };
            ours.push(o);
            heap.push(o);
            if next() % 3 == 0 {
                let (a, b) = (ours.pop(), heap.pop());
                assert_eq!(a.map(|o| o.idx), b.map(|o| o.idx));
            }
            if i % 5_000 == 4_999 {
                let mut all: Vec<_> = ours.drain().into_iter().map(|o| o.idx).collect();
                let mut want: Vec<_> = heap.drain().map(|o| o.idx).collect();
                all.sort();
                want.sort();
                assert_eq!(all, want);
                assert!(ours.peek().is_none() && ours.pop().is_none());
            }
        }
        assert_eq!(ours.iter().count(), heap.len());
        while let Some(b) = heap.pop() {
            assert_eq!(ours.peek().map(|o| o.idx), Some(b.idx));
            assert_eq!(ours.pop().map(|o| o.idx), Some(b.idx));
        }
        assert!(ours.pop().is_none());
    }
}
