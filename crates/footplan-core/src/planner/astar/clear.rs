//! Clear floor: which axis-aligned boxes of the lattice region meet no obstacle's bounding box,
//! answered in constant time from summed counts on a coarse grid. A set step whose whole
//! footprint — the padded landing sole, the swing sweep, the arms at the new stance — lies in
//! a clear box passes every obstacle test of [`crate::footstep::check_footstep`] (each begins
//! by rejecting obstacles whose box misses the polygon's), so the search skips the query
//! (`search::Search::successor`); 40–65 % of the A*'s steps on the bundled rooms are such.
//!
//! Exact by construction: a cell counts every obstacle box that meets it (closed), and a query
//! sums the cells its box meets, so an obstacle box meeting the query box meets one of those
//! cells (the cell index is monotone in the coordinate, clamping included); a query may only
//! be answered "not clear" more often than the geometry would say, which costs time, never a
//! different answer.

use nalgebra::Point2;

use crate::collision::CollisionWorld;
use crate::scene::ObstacleType;

/// Smallest grid cell, metres.
const MIN_CELL: f64 = 0.04;
/// Most cells along either side (the summed tables stay under 2 MB each).
const MAX_SIDE: usize = 512;

/// Summed obstacle-box counts over the lattice region, for every obstacle and for the tall
/// ones (only those touch the arms).
pub(super) struct ClearGrid {
    lo: Point2<f64>,
    inv_cell: f64,
    nx: usize,
    ny: usize,
    /// `(nx + 1) × (ny + 1)` summed-area table of the boxes of every obstacle.
    all: Vec<u32>,
    /// The same for the tall (type-3) obstacles.
    tall: Vec<u32>,
}

impl ClearGrid {
    /// The grid over `lo`–`hi` (which holds every obstacle: boxes beyond it are clamped to
    /// its border cells, which keeps the answers exact).
    pub(super) fn new(world: &CollisionWorld, lo: Point2<f64>, hi: Point2<f64>) -> Self {
        let extent = (hi.x - lo.x).max(hi.y - lo.y).max(MIN_CELL);
        let cell = (extent / MAX_SIDE as f64).max(MIN_CELL);
        let side = |d: f64| ((d / cell).ceil() as usize).clamp(1, MAX_SIDE);
        let (nx, ny) = (side(hi.x - lo.x), side(hi.y - lo.y));
        let mut g = ClearGrid { lo, inv_cell: 1.0 / cell, nx, ny, all: vec![0; (nx + 1) * (ny + 1)], tall: Vec::new() };
        g.tall = g.all.clone();
        for (i, o) in world.obstacles().iter().enumerate() {
            let (a, b) = o.aabb();
            let (i0, i1) = (g.col(a.x), g.col(b.x));
            let (j0, j1) = (g.row(a.y), g.row(b.y));
            let tall = world.obstacle_type(i) == ObstacleType::Tall;
            // Difference marks of the cell range, one row and column in (the summed table's
            // first row and column stay zero); marks past the last cell cancel nothing.
            for (t, on) in [(&mut g.all, true), (&mut g.tall, tall)] {
                if !on {
                    continue;
                }
                let w = nx + 1;
                let mut mark = |j: usize, i: usize, add: bool| {
                    if j <= ny && i <= nx {
                        let v = &mut t[j * w + i];
                        *v = if add { v.wrapping_add(1) } else { v.wrapping_sub(1) };
                    }
                };
                mark(j0 + 1, i0 + 1, true);
                mark(j0 + 1, i1 + 2, false);
                mark(j1 + 2, i0 + 1, false);
                mark(j1 + 2, i1 + 2, true);
            }
        }
        for t in [&mut g.all, &mut g.tall] {
            // Twice summed: the difference marks become cell counts (shifted by one), then
            // the counts' prefix sums (wrapping: the marks' -1s cancel exactly).
            for _ in 0..2 {
                prefix_sums(t, nx + 1, ny + 1);
            }
        }
        g
    }

    fn col(&self, x: f64) -> usize {
        index((x - self.lo.x) * self.inv_cell, self.nx)
    }

    fn row(&self, y: f64) -> usize {
        index((y - self.lo.y) * self.inv_cell, self.ny)
    }

    /// True when no obstacle box (of every obstacle, or of the tall ones) meets the box
    /// `lo`–`hi`.
    pub(super) fn clear(&self, lo: (f64, f64), hi: (f64, f64), tall_only: bool) -> bool {
        let t = if tall_only { &self.tall } else { &self.all };
        let (i0, i1) = (self.col(lo.0), self.col(hi.0) + 1);
        let (j0, j1) = (self.row(lo.1), self.row(hi.1) + 1);
        let w = self.nx + 1;
        let s = t[j1 * w + i1].wrapping_sub(t[j0 * w + i1]).wrapping_sub(t[j1 * w + i0]).wrapping_add(t[j0 * w + i0]);
        s == 0
    }
}

/// The cell of grid coordinate `u`, clamped to `0..n` (NaN to 0; monotone in `u`).
fn index(u: f64, n: usize) -> usize {
    if u >= (n - 1) as f64 {
        n - 1
    } else if u > 0.0 {
        u as usize
    } else {
        0
    }
}

/// In place: `t[j][i]` becomes the sum of `t[..=j][..=i]` (row-major, `w` columns).
fn prefix_sums(t: &mut [u32], w: usize, h: usize) {
    for j in 0..h {
        for i in 1..w {
            t[j * w + i] = t[j * w + i].wrapping_add(t[j * w + i - 1]);
        }
    }
    for j in 1..h {
        for i in 0..w {
            t[j * w + i] = t[j * w + i].wrapping_add(t[(j - 1) * w + i]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Pose2;
    use crate::robot::WalkingParams;
    use crate::scene::{Goal, Obstacle, Scene};

    /// Against brute force over random rooms and boxes: "clear" only where no obstacle box
    /// (every one, or every tall one) meets the query box, and clear wherever the query box
    /// keeps two cells away from them all (the grid is not vacuously cautious).
    #[test]
    fn clear_boxes_meet_no_obstacle_box() {
        let p = WalkingParams::example();
        let mut rng = 0x2545_f491_4f6c_dd1du64;
        let mut unit = || {
            rng ^= rng << 13;
            rng ^= rng >> 7;
            rng ^= rng << 17;
            (rng >> 11) as f64 / (1u64 << 53) as f64
        };
        let (mut clear_seen, mut blocked_seen) = (0, 0);
        for room in 0..20 {
            let obstacles: Vec<Obstacle> = (0..15)
                .map(|k| {
                    let (cx, cy, a, b, t) =
                        (unit() * 6.0, unit() * 6.0, 0.02 + unit() * 0.4, 0.02 + unit() * 0.4, unit());
                    let (s, c) = (t * 3.0).sin_cos();
                    let corner = |u: f64, v: f64| [cx + c * u - s * v, cy + s * u + c * v];
                    let h = [0.05, 0.3, 1.5][k % 3];
                    Obstacle::new(k as u32 + 1, [corner(-a, -b), corner(a, -b), corner(a, b), corner(-a, b)], h)
                        .expect("valid box")
                })
                .collect();
            let scene = Scene::new(None, Pose2::new(-1.0, -1.0, 0.0), Goal::new(7.0, 7.0, None), obstacles)
                .expect("valid scene");
            let world = CollisionWorld::new(&scene, &p);
            let (lo, hi) = (Point2::new(-1.5, -1.5), Point2::new(7.5, 7.5 + room as f64 * 0.1));
            let grid = ClearGrid::new(&world, lo, hi);
            let cell = 1.0 / grid.inv_cell;
            for _ in 0..2_000 {
                let (x, y) = (-1.5 + unit() * 9.0, -1.5 + unit() * 9.0);
                let (q0, q1) = ((x - unit() * 0.5, y - unit() * 0.5), (x + unit() * 0.5, y + unit() * 0.5));
                for tall_only in [false, true] {
                    let gap = |g: f64| {
                        world.obstacles().iter().enumerate().all(|(i, o)| {
                            let (a, b) = o.aabb();
                            (tall_only && world.obstacle_type(i) != ObstacleType::Tall)
                                || a.x > q1.0 + g
                                || b.x < q0.0 - g
                                || a.y > q1.1 + g
                                || b.y < q0.1 - g
                        })
                    };
                    let got = grid.clear(q0, q1, tall_only);
                    assert!(!got || gap(0.0), "room {room}: {q0:?}-{q1:?} called clear");
                    if gap(2.0 * cell) {
                        assert!(got, "room {room}: {q0:?}-{q1:?} clear by two cells, not reported");
                    }
                    if got {
                        clear_seen += 1;
                    } else {
                        blocked_seen += 1;
                    }
                }
            }
        }
        assert!(clear_seen > 5_000 && blocked_seen > 5_000, "{clear_seen} {blocked_seen}");
    }
}
