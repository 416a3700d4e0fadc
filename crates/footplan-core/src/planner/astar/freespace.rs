//! The free-floor cost-to-go table: a lower bound, in step-cost units, on the cost from a
//! stance to a goal without a heading, as a function of the goal's position in the support
//! foot's frame alone. It sees what the distance bound cannot: a robot facing away from the
//! goal must turn (turning steps cost 2 or 3), side steps are short, the set has no step
//! backwards, and a plan ends with the exact two-step close.
//!
//! **The relaxation.** A state of the search is the support foot `P`, the swing foot `Q` and
//! the goal `G`. Drop the obstacles (they only remove steps or make them enhanced, cost 4),
//! the lattice region and the swing foot's rotation (a step's kind is then
//! [`step_kind`]`(a, 0)`, the cheapest it can be, or enhanced for a high step): what is left
//! of the future is invariant under rigid motions and, mirrored, under the swap of the feet.
//! So it depends only on `g`, the goal in `P`'s frame, mirrored (`y → −y`) when `P` is the
//! right foot ("canonical": the support is a left foot, the swing foot on its `−y` side). A
//! set placement `a` (canonical, left support) moves `g` to `T_a(g) = M·R(−a.θ)·(g − a.xy)`
//! (`M` the mirror) at cost `c(a)`. The close from a stance (`search::try_closing`) puts the
//! swing foot at `g + (0, −w/2)` (canonical) and then the support foot at `g + (0, w/2)`,
//! each step skipped when the foot is already there: cost 0 if `g = (0, −w/2)` and the swing
//! foot is beside (the goal stance); at least 1 if only one foot must move — the support foot
//! is in place (`g = (0, −w/2)`), or the swing foot is, which happens only where
//! `g = q + (0, w/2)` for a position `q` the swing foot can hold relative to the support foot
//! with no twist (the inverse of a set placement, mirrored, or the start's side-by-side
//! stance: finitely many points); at least 2 otherwise, and only where the close's own
//! necessary test passes (`g.x ≥ 0`, `g.y ≤ −w/2`, `|g − (0, w/2)| ≤ reach`).
//!
//! **The abstraction.** The plane of `g` is cut into square cells of side `cell`. The value
//! of a cell is the least cost of an abstract path: from cell `C`, a placement `a` may lead
//! to any cell meeting the box around `T_a(C)`, and a cell ends a path with the least close
//! cost of any point in it. Every concrete path maps to an abstract one of the same cost (a
//! step from a point of `C` lands in `T_a(C)`), so the value of the cell holding `g` is at
//! most the least cost of the relaxed problem from `g`, which is at most the true cost-to-go
//! on any floor: **admissible**. Paths leaving the table are charged `outside`, a distance
//! bound for any stance whose support foot is farther than the table's half-width from the
//! goal; the value is therefore the smaller of the cell's and `outside`. The values come
//! from a Dijkstra search backwards from the closing cells, in buckets of integer cost.
//!
//! Cost: cells × placements × the few cells each preimage box meets; the search stops at the
//! budget, and a value not reached by then is bounded by the bucket being processed (every
//! cell still unsettled costs at least that much), so a partial table is still a lower bound.

use std::sync::Arc;

use super::cache::TableCache;

use nalgebra::Point2;

use crate::footstep::{EPS, StepKind, step_kind};
use crate::geometry::{Foot, Pose2};
use crate::search::Budget;

/// Complete tables by spec (`cache.rs`).
static CACHE: TableCache<FreeTableSpec, FreeTable> = TableCache::new();

/// Cells processed between two looks at the clock.
const CLOCK_EVERY: usize = 4096;
/// Unset cell.
const UNSET: u8 = u8::MAX;

/// One placement of the abstraction: the preimage map `g = t + R(θ)·M·g'` and its cost.
#[derive(Debug, Clone, Copy)]
struct Move {
    cos: f64,
    sin: f64,
    tx: f64,
    ty: f64,
    /// Half-extent of the box around the preimage of a cell.
    r: f64,
    /// A placement without a turn: the column and row offsets (`i + lo..=i + hi`,
    /// `n − j + lo..=n − j + hi`) of the cells its preimage box meets.
    straight: Option<(isize, isize, isize, isize)>,
    cost: u8,
}

/// The table (see the module documentation).
pub(super) struct FreeTable {
    /// Half-width of the table, metres: cells cover `[-half, half)²` of canonical `g`.
    half: f64,
    cell: f64,
    /// Cells per side.
    n: usize,
    values: Vec<u8>,
    /// Per row, the columns of the cells that meet the disc of radius `half` (the rest can
    /// hold no stance: they stay unset and read as `outside`).
    rows: Vec<(usize, usize)>,
    /// `1 / cell`.
    inv_cell: f64,
    /// Every unset cell costs at least this (the bucket the search stopped in, or `outside`).
    floor: f64,
    /// The bound charged to a stance outside the table.
    outside: f64,
}

/// What the table is built from (and the cache's key): the set (canonical, left-support placements and whether
/// each is usable only as a high step), stance width, the close's reach, and the bound used
/// outside the table.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct FreeTableSpec {
    pub(super) moves: Vec<(Pose2, bool)>,
    pub(super) stance_width: f64,
    /// Where the swing foot stands relative to the support foot at each root (canonical).
    pub(super) swing_at_start: Vec<Pose2>,
    /// The close's necessary reach (`search::try_closing`).
    pub(super) close_reach: f64,
    /// Half-width of the table, metres.
    pub(super) half: f64,
    /// Edge of a cell, metres.
    pub(super) cell: f64,
    /// Lower bound on the cost from a stance whose support foot is farther than `half`
    /// (in either coordinate) from the goal.
    pub(super) outside: f64,
}

impl FreeTable {
    /// The table of `spec`: from the cache, else built within `budget` (and cached if the
    /// budget let it complete).
    pub(super) fn get(spec: &FreeTableSpec, budget: &mut Budget, nodes: usize) -> Arc<FreeTable> {
        if let Some(t) = FreeTable::cached(spec) {
            return t;
        }
        let t = Arc::new(FreeTable::build(spec, budget, nodes));
        if t.floor.is_infinite() {
            CACHE.keep(spec, &t);
        }
        t
    }

    /// The table of `spec` if a complete one is cached.
    pub(super) fn cached(spec: &FreeTableSpec) -> Option<Arc<FreeTable>> {
        CACHE.find(spec)
    }

    /// Builds the table within `budget` (a spent budget leaves a partial, still admissible
    /// table).
    pub(super) fn build(spec: &FreeTableSpec, budget: &mut Budget, nodes: usize) -> FreeTable {
        let n = ((2.0 * spec.half / spec.cell - 1e-9).ceil() as usize).max(1);
        // The table's own half-width: exactly n cells across, so that the mirror y → −y maps
        // row j onto row n − 1 − j (what `Move::straight` relies on). At least `spec.half`.
        let half = n as f64 * spec.cell / 2.0;
        let rows = (0..n)
            .map(|j| {
                // Nearest |y| of the row, then the half-width of the disc there.
                let (y0, y1) = (-half + j as f64 * spec.cell, -half + (j + 1) as f64 * spec.cell);
                let y = if y0 <= 0.0 && y1 >= 0.0 { 0.0 } else { y0.abs().min(y1.abs()) };
                let x = (half * half - y * y).max(0.0).sqrt();
                let i0 = ((half - x) / spec.cell).floor().max(0.0) as usize;
                let i1 = (((half + x) / spec.cell).floor() as usize).min(n - 1);
                (i0.min(i1), i1)
            })
            .collect();
        let mut t = FreeTable {
            half,
            cell: spec.cell,
            n,
            values: vec![UNSET; n * n],
            rows,
            inv_cell: 1.0 / spec.cell,
            floor: 0.0,
            outside: spec.outside.max(0.0),
        };
        let moves: Vec<Move> = spec
            .moves
            .iter()
            .map(|(a, high)| {
                let cost = if *high { StepKind::Enhanced.cost() } else { step_kind(a, 0.0).cost() };
                let (sin, cos) = a.theta.sin_cos();
                let r = spec.cell / 2.0 * (cos.abs() + sin.abs()) + 1e-9;
                // No turn: the preimage of cell (i, j) is the cell-sized square centred at
                // (a.x + cx, a.y − cy), which meets the cells i + [lo, hi] and
                // n − j + [lo, hi], the same offsets for every cell (`Move::straight`).
                let straight = (a.theta == 0.0).then(|| {
                    let inv = 1.0 / spec.cell;
                    (
                        (0.5 + (a.x - r) * inv).floor() as isize,
                        (0.5 + (a.x + r) * inv).floor() as isize,
                        ((a.y - r) * inv - 0.5).floor() as isize,
                        ((a.y + r) * inv - 0.5).floor() as isize,
                    )
                });
                Move { cos, sin, tx: a.x, ty: a.y, r, straight, cost: cost as u8 }
            })
            .collect();
        let mut buckets: Vec<Vec<u32>> = vec![Vec::new(); usize::from(UNSET)];
        t.seed(spec, &mut buckets);
        let mut processed = 0usize;
        for v in 0..buckets.len() {
            t.floor = v as f64;
            let bucket = std::mem::take(&mut buckets[v]);
            for &ci in &bucket {
                let ci = ci as usize;
                if usize::from(t.values[ci]) != v {
                    continue;
                }
                processed += 1;
                if processed.is_multiple_of(CLOCK_EVERY) && budget.check(nodes, true) {
                    return t;
                }
                let (i, j) = (ci % n, ci / n);
                let cx = -t.half + (i as f64 + 0.5) * t.cell;
                let cy = -t.half + (j as f64 + 0.5) * t.cell;
                for m in &moves {
                    let nv = v + usize::from(m.cost);
                    if nv >= usize::from(UNSET) {
                        continue;
                    }
                    if let Some((i0, i1, j0, j1)) = m.straight {
                        let (i, mj) = (i as isize, (n - j) as isize);
                        t.lower_cells((i + i0, i + i1), (mj + j0, mj + j1), nv, &mut buckets);
                        continue;
                    }
                    // Preimage of the cell: centre t + R(θ)·M·c, a square turned by θ.
                    let px = m.tx + m.cos * cx + m.sin * cy;
                    let py = m.ty + m.sin * cx - m.cos * cy;
                    t.relax_box(px - m.r, px + m.r, py - m.r, py + m.r, nv, &mut buckets);
                }
            }
        }
        t.floor = f64::INFINITY;
        t
    }

    /// The closing cells (module documentation): 0 at the goal stance, 1 where one foot is
    /// already in place, 2 where the close's necessary test can pass.
    fn seed(&mut self, spec: &FreeTableSpec, buckets: &mut [Vec<u32>]) {
        let w = spec.stance_width;
        let tiny = 1e-6;
        // Where the swing foot may already stand (no twist): the start's side-by-side stance
        // and the inverse of every set placement, mirrored.
        let mut points = vec![(0.0, -w / 2.0, 0u8)];
        for (a, _) in &spec.moves {
            if a.theta.abs() <= EPS {
                let inv = a.inverse();
                points.push((inv.x, -inv.y + w / 2.0, 1));
            }
        }
        points.extend(spec.swing_at_start.iter().filter(|q| q.theta.abs() <= EPS).map(|q| (q.x, q.y + w / 2.0, 1)));
        let n = self.n;
        // The close's necessary test: a cell meets {x ≥ 0, y ≤ −w/2, |g − (0, w/2)| ≤ reach}.
        let reach = spec.close_reach + tiny;
        let (half, cell) = (self.half, self.cell);
        let idx = |c: f64| (((c + half) / cell).floor().max(0.0) as usize).min(n - 1);
        for j in idx(w / 2.0 - reach)..=idx(-w / 2.0 + tiny) {
            let y0 = -self.half + j as f64 * self.cell;
            let y1 = y0 + self.cell;
            if y0 > -w / 2.0 + tiny {
                continue;
            }
            for i in idx(-tiny)..=idx(reach) {
                let x0 = -self.half + i as f64 * self.cell;
                let x1 = x0 + self.cell;
                if x1 < -tiny {
                    continue;
                }
                // Nearest point of the clipped box to (0, w/2).
                let nx = 0.0f64.clamp(x0.max(-tiny), x1);
                let ny = (w / 2.0).clamp(y0, y1.min(-w / 2.0 + tiny));
                if nx.hypot(ny - w / 2.0) <= reach {
                    self.lower(i + j * n, 2, buckets);
                }
            }
        }
        for (x, y, v) in points {
            self.relax_box(x - tiny, x + tiny, y - tiny, y + tiny, usize::from(v), buckets);
        }
    }

    /// Lowers every cell meeting the box to `v`.
    fn relax_box(&mut self, x0: f64, x1: f64, y0: f64, y1: f64, v: usize, buckets: &mut [Vec<u32>]) {
        // Cell range of [a, b] (floor without the libm call; clipped in `lower_cells`).
        let range = |a: f64, b: f64| {
            let (ua, ub) = ((a + self.half) * self.inv_cell, (b + self.half) * self.inv_cell);
            if ub < 0.0 || ua >= self.n as f64 { (1, 0) } else { ((ua.max(-1.0) as isize).max(0), ub as isize) }
        };
        self.lower_cells(range(x0, x1), range(y0, y1), v, buckets);
    }

    /// Lowers to `v` every cell of columns `i0..=i1` and rows `j0..=j1` that lies in the
    /// table and meets its disc.
    fn lower_cells(&mut self, (i0, i1): (isize, isize), (j0, j1): (isize, isize), v: usize, buckets: &mut [Vec<u32>]) {
        let last = self.n as isize - 1;
        for j in j0.max(0)..=j1.min(last) {
            let (r0, r1) = self.rows[j as usize];
            let (a, b) = (i0.max(r0 as isize), i1.min(r1 as isize));
            for i in a..=b {
                self.lower(i as usize + j as usize * self.n, v, buckets);
            }
        }
    }

    fn lower(&mut self, ci: usize, v: usize, buckets: &mut [Vec<u32>]) {
        if usize::from(self.values[ci]) > v {
            self.values[ci] = v as u8;
            buckets[v].push(ci as u32);
        }
    }

    /// Edge of a cell, metres.
    #[cfg(test)]
    pub(super) fn cell(&self) -> f64 {
        self.cell
    }

    /// True when the table was built to the end (not cut short by a budget).
    pub(super) fn complete(&self) -> bool {
        self.floor.is_infinite()
    }

    /// The lower bound for a stance whose support foot is `support` (`foot`) with the goal at
    /// `goal`.
    pub(super) fn eval(&self, support: &Pose2, foot: Foot, goal: &Point2<f64>) -> f64 {
        let (s, c) = support.theta.sin_cos();
        let (dx, dy) = (goal.x - support.x, goal.y - support.y);
        let gx = c * dx + s * dy;
        let gy = (-s * dx + c * dy) * foot.side();
        match (self.index(gx), self.index(gy)) {
            // A tentative value above the bucket a cut-short search stopped in may still fall,
            // but not below that bucket (`floor`, infinite once the search is complete).
            (Some(i), Some(j)) => f64::from(self.values[i + j * self.n]).min(self.floor).min(self.outside),
            _ => self.outside,
        }
    }

    /// The cell index of coordinate `v` along either axis, if inside the table (`floor`
    /// without the libm call: the offset is non-negative where it matters).
    fn index(&self, v: f64) -> Option<usize> {
        let u = (v + self.half) * self.inv_cell;
        (u >= 0.0 && u < self.n as f64).then_some(u as usize)
    }
}
