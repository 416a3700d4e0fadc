//! The obstacle index: a forest of parry BVHs over obstacle outlines, built tile by tile so a
//! time budget can stop the build between tiles.
//!
//! One BVH over 20,000 outlines takes several milliseconds to build, longer than a tight time
//! budget; tiles of [`TILE`] spatially close obstacles take a fraction of a millisecond each, and
//! the clock is read between them. A scene of at most [`TILE`] obstacles is one tile whose leaves
//! are the obstacles in scene order, so small scenes query exactly as one BVH would.

use parry2d_f64::bounding_volume::Aabb;
use parry2d_f64::partitioning::{Bvh, BvhBuildStrategy, BvhNode};

/// Obstacles per tile: about a quarter of a millisecond of BVH build on a laptop core.
pub(crate) const TILE: usize = 1024;

/// One BVH and the obstacle index of each of its leaves.
#[derive(Debug)]
struct Tile {
    bvh: Bvh,
    /// `members[leaf]` is the scene index of that leaf's obstacle.
    members: Vec<u32>,
}

/// The obstacle outlines' boxes, indexed.
#[derive(Debug)]
pub(crate) struct ObstacleIndex {
    tiles: Vec<Tile>,
}

/// Interleaves the low 16 bits of `x` and `y` (a Morton code: nearby cells, nearby codes).
fn morton(x: u32, y: u32) -> u32 {
    fn spread(v: u32) -> u32 {
        let mut v = v & 0xffff;
        v = (v | (v << 8)) & 0x00ff_00ff;
        v = (v | (v << 4)) & 0x0f0f_0f0f;
        v = (v | (v << 2)) & 0x3333_3333;
        (v | (v << 1)) & 0x5555_5555
    }
    spread(x) | (spread(y) << 1)
}

/// Scene indices of `boxes` in Morton order of their centres, so consecutive runs of [`TILE`]
/// are compact tiles.
fn spatial_order(boxes: &[Aabb]) -> Vec<u32> {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for b in boxes {
        let c = b.center();
        for k in 0..2 {
            lo[k] = lo[k].min(c[k]);
            hi[k] = hi[k].max(c[k]);
        }
    }
    let cell = |v: f64, k: usize| {
        let span = hi[k] - lo[k];
        if span > 0.0 { ((v - lo[k]) / span * 65535.0).clamp(0.0, 65535.0) as u32 } else { 0 }
    };
    let mut keyed: Vec<(u32, u32)> = boxes
        .iter()
        .enumerate()
        .map(|(i, b)| {
            let c = b.center();
            (morton(cell(c.x, 0), cell(c.y, 1)), i as u32)
        })
        .collect();
    keyed.sort_unstable();
    keyed.into_iter().map(|(_, i)| i).collect()
}

impl ObstacleIndex {
    /// Indexes `boxes` (one per obstacle, in scene order). `stop` is asked before each tile;
    /// when it answers true the build ends and `None` is returned.
    pub(crate) fn build(boxes: &[Aabb], mut stop: impl FnMut() -> bool) -> Option<Self> {
        if boxes.len() <= TILE {
            let bvh = Bvh::from_leaves(BvhBuildStrategy::default(), boxes);
            return Some(Self { tiles: vec![Tile { bvh, members: (0..boxes.len() as u32).collect() }] });
        }
        if stop() {
            return None;
        }
        let order = spatial_order(boxes);
        let mut tiles = Vec::with_capacity(order.len().div_ceil(TILE));
        let mut leaf_boxes = Vec::with_capacity(TILE);
        for members in order.chunks(TILE) {
            if stop() {
                return None;
            }
            leaf_boxes.clear();
            leaf_boxes.extend(members.iter().map(|&i| boxes[i as usize]));
            let bvh = Bvh::from_leaves(BvhBuildStrategy::default(), &leaf_boxes);
            tiles.push(Tile { bvh, members: members.to_vec() });
        }
        Some(Self { tiles })
    }

    /// Calls `f` with every obstacle whose box meets `bb`.
    pub(crate) fn for_each_meeting(&self, bb: &Aabb, mut f: impl FnMut(usize)) {
        for t in &self.tiles {
            for leaf in t.bvh.intersect_aabb(bb) {
                f(t.members[leaf as usize] as usize);
            }
        }
    }

    /// Calls `f` with every obstacle whose box passes `check`, a test that must pass for every
    /// box enclosing a passing one (the BVH prunes subtrees with it).
    pub(crate) fn for_each_where(&self, check: impl Fn(&Aabb) -> bool, mut f: impl FnMut(usize)) {
        for t in &self.tiles {
            for leaf in t.bvh.leaves(|node: &BvhNode| check(&node.aabb())) {
                f(t.members[leaf as usize] as usize);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use parry2d_f64::bounding_volume::BoundingVolume;
    use parry2d_f64::math::Vector as PVec;

    fn boxes(n: usize) -> Vec<Aabb> {
        (0..n)
            .map(|i| {
                let (x, y) = ((i % 97) as f64 * 1.3, (i / 97) as f64 * 0.7);
                Aabb::new(PVec::new(x, y), PVec::new(x + 0.5, y + 0.4))
            })
            .collect()
    }

    fn brute(b: &[Aabb], q: &Aabb) -> Vec<usize> {
        (0..b.len()).filter(|&i| b[i].intersects(q)).collect()
    }

    #[test]
    fn a_tiled_index_answers_like_a_scan() {
        for n in [0, 1, 5, TILE, TILE + 1, 3 * TILE + 17] {
            let b = boxes(n);
            let idx = ObstacleIndex::build(&b, || false).expect("no stop");
            for k in 0..40 {
                let (x, y) = (k as f64 * 3.1 % 120.0, k as f64 * 1.7 % 30.0);
                let q = Aabb::new(PVec::new(x, y), PVec::new(x + 2.5, y + 1.5));
                let mut got = Vec::new();
                idx.for_each_meeting(&q, |i| got.push(i));
                got.sort_unstable();
                assert_eq!(got, brute(&b, &q), "n = {n}, query {k}");
                let mut got2 = Vec::new();
                idx.for_each_where(|bb| bb.intersects(&q), |i| got2.push(i));
                got2.sort_unstable();
                assert_eq!(got2, got);
            }
        }
    }

    #[test]
    fn the_build_stops_between_tiles_when_asked() {
        let b = boxes(4 * TILE);
        let mut asked = 0;
        assert!(
            ObstacleIndex::build(&b, || {
                asked += 1;
                asked > 2
            })
            .is_none()
        );
        assert_eq!(asked, 3);
        // One tile is built without asking: a small scene always gets its index.
        assert!(ObstacleIndex::build(&boxes(10), || true).is_some());
    }

    #[test]
    fn morton_codes_interleave_bits() {
        assert_eq!(morton(0, 0), 0);
        assert_eq!(morton(1, 0), 1);
        assert_eq!(morton(0, 1), 2);
        assert_eq!(morton(3, 3), 15);
    }
}
