//! The free-floor table for a goal WITH a heading: the `freespace` relaxation with one more
//! coordinate, the goal heading relative to the support foot, so that it charges what the
//! distance and heading bounds each miss alone — a robot that must walk to the goal and then
//! face about pays for the walk and the turn.
//!
//! **The relaxation.** As in `freespace` (obstacles, lattice and the swing foot's rotation
//! dropped; a step costs [`step_kind`]`(a, 0)`, or enhanced for a high step), the future
//! depends only on the goal in the support foot's canonical frame: its position `g` and its
//! heading `φ = goal_θ − P.θ`, both mirrored (`y → −y`, `φ → −φ`) for a right support foot.
//! A set placement `a` (canonical) maps `(g, φ)` to `(M·R(−a.θ)·(g − a.xy), −(φ − a.θ))` at
//! cost `c(a)`.
//!
//! The close (`search::try_closing`) turns the stance to `P.θ + ψ` with `ψ = ψ(φ)`: 0 when
//! `|φ| ≤ tol` (the heading tolerance), else `φ ∓ tol` (`footstep::final_heading`); `ψ` is
//! non-decreasing in `φ`. Its first step puts the swing foot at `A = g + R(ψ)·(0, −w/2)`
//! (heading `ψ`), its second the support foot at `B = g + R(ψ)·(0, w/2)`; a step is skipped
//! when the foot is already there. So the close costs: 0 only at the goal stance (`g = (0,
//! −w/2)`, `|φ| ≤ tol`); at least 1 where one foot is in place — the support foot (`B = P`:
//! `ψ = 0`, so the same points) or the swing foot (`A = Q` for a pose `q` the swing foot can
//! hold relative to the support foot: the inverse of a set placement, mirrored, or a root's;
//! then `ψ = q.θ`, so `|φ − q.θ| ≤ tol`, and `g = q.xy + R(q.θ)·(0, w/2)`); at least 2
//! otherwise, and only where its necessary test passes: `|ψ| ≤ max_twist`, `A.x ≥ 0`,
//! `A.y ≤ −w`, `|A| ≤ reach`. The twist of the close is thus modelled exactly as the search
//! does it, only relaxed to these necessary conditions.
//!
//! **The abstraction.** Cells: squares of side `cell` in `g` times `bins` equal intervals of
//! `φ` over `[−π, π)`. From a cell, placement `a` leads to every cell meeting the box around
//! the image of the square (a turned square) times the image of the interval (an interval of
//! the same width, wrapped); a cell ends a path with the least close cost over its points (the
//! closing sets above are met by boxes that contain them: the arc of `R(ψ)·(0, −w/2)` over
//! the cell's `ψ` range is replaced by its bounding box). Every relaxed path from a point maps
//! to an abstract path of the same cost from its cell, so the value of the cell holding
//! `(g, φ)` is at most the relaxed optimum, itself at most the true cost-to-go on any floor:
//! **admissible**. Beyond the table's disc the value is `outside`, a distance bound for a
//! support foot farther than the half-width from the goal (as in `freespace`), and a
//! partial table reads no higher than the bucket its search stopped in.
//!
//! Cost: cells × bins × placements × the few cells each image meets; the table is kept
//! small (a coarse cell, a radius of a few metres, the route bound beyond) and cached.

use std::f64::consts::{PI, TAU};
use std::sync::Arc;

use super::cache::TableCache;

use nalgebra::Point2;

use crate::footstep::{StepKind, step_kind};
use crate::geometry::{Foot, Pose2, wrap_angle};
use crate::search::Budget;

/// Complete tables by spec (`cache.rs`).
static CACHE: TableCache<HeadTableSpec, HeadTable> = TableCache::new();

/// States processed between two looks at the clock.
const CLOCK_EVERY: usize = 4096;
/// Unset cell.
const UNSET: u8 = u8::MAX;
/// Padding of every closing set and image against rounding (larger than the search's `EPS`
/// comparisons and its 1e-6 slack in the close's test).
const TINY: f64 = 1e-6;

/// What the table is built from, and the cache's key.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct HeadTableSpec {
    /// Canonical left-support placements and whether each is usable only as a high step.
    pub(super) moves: Vec<(Pose2, bool)>,
    pub(super) stance_width: f64,
    /// Where the swing foot stands relative to the support foot at each root (canonical).
    pub(super) swing_at_start: Vec<Pose2>,
    /// The close's necessary reach and twist (`search::try_closing`).
    pub(super) close_reach: f64,
    pub(super) max_twist: f64,
    /// The goal's heading tolerance, radians.
    pub(super) heading_tolerance: f64,
    /// Half-width (metres), edge of a cell (metres), heading bins.
    pub(super) half: f64,
    pub(super) cell: f64,
    pub(super) bins: usize,
    /// Lower bound for a support foot farther than `half` (in either coordinate) from the goal.
    pub(super) outside: f64,
}

/// One placement: the preimage map `g = t + R(θ)·M·g'`, `φ = θ − φ'`, and its cost.
#[derive(Debug, Clone, Copy)]
struct Move {
    cos: f64,
    sin: f64,
    tx: f64,
    ty: f64,
    theta: f64,
    r: f64,
    cost: u8,
}

/// The table (module documentation).
pub(super) struct HeadTable {
    half: f64,
    cell: f64,
    inv_cell: f64,
    n: usize,
    bins: usize,
    /// Index `(b · n + j) · n + i`.
    values: Vec<u8>,
    /// Per row, the columns meeting the disc of radius `half`.
    rows: Vec<(usize, usize)>,
    floor: f64,
    outside: f64,
}

impl HeadTable {
    /// The table of `spec`: cached, else built within `budget` (and cached when complete).
    pub(super) fn get(spec: &HeadTableSpec, budget: &mut Budget) -> Arc<HeadTable> {
        if let Some(t) = HeadTable::cached(spec) {
            return t;
        }
        let t = Arc::new(HeadTable::build(spec, budget));
        if t.complete() {
            CACHE.keep(spec, &t);
        }
        t
    }

    /// The table of `spec` if a complete one is cached.
    pub(super) fn cached(spec: &HeadTableSpec) -> Option<Arc<HeadTable>> {
        CACHE.find(spec)
    }

    /// True when built to the end.
    pub(super) fn complete(&self) -> bool {
        self.floor.is_infinite()
    }

    /// Builds the table within `budget` (cut short, it is still a lower bound).
    pub(super) fn build(spec: &HeadTableSpec, budget: &mut Budget) -> HeadTable {
        let n = ((2.0 * spec.half / spec.cell - 1e-9).ceil() as usize).max(1);
        let half = n as f64 * spec.cell / 2.0;
        let bins = spec.bins.max(1);
        let rows = (0..n)
            .map(|j| {
                let (y0, y1) = (-half + j as f64 * spec.cell, -half + (j + 1) as f64 * spec.cell);
                let y = if y0 <= 0.0 && y1 >= 0.0 { 0.0 } else { y0.abs().min(y1.abs()) };
                let x = (half * half - y * y).max(0.0).sqrt();
                let i0 = ((half - x) / spec.cell).floor().max(0.0) as usize;
                let i1 = (((half + x) / spec.cell).floor() as usize).min(n - 1);
                (i0.min(i1), i1)
            })
            .collect();
        let mut t = HeadTable {
            half,
            cell: spec.cell,
            inv_cell: 1.0 / spec.cell,
            n,
            bins,
            values: vec![UNSET; n * n * bins],
            rows,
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
                Move { cos, sin, tx: a.x, ty: a.y, theta: a.theta, r, cost: cost as u8 }
            })
            .collect();
        let mut buckets: Vec<Vec<u32>> = vec![Vec::new(); usize::from(UNSET)];
        t.seed(spec, &mut buckets);
        let width = TAU / bins as f64;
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
                if processed.is_multiple_of(CLOCK_EVERY) && budget.check(0, true) {
                    return t;
                }
                let (i, j, b) = (ci % n, (ci / n) % n, ci / (n * n));
                let cx = -t.half + (i as f64 + 0.5) * t.cell;
                let cy = -t.half + (j as f64 + 0.5) * t.cell;
                let (l, u) = (-PI + b as f64 * width, -PI + (b + 1) as f64 * width);
                for m in &moves {
                    let nv = v + usize::from(m.cost);
                    if nv >= usize::from(UNSET) {
                        continue;
                    }
                    // Preimage: φ ∈ [θ − u, θ − l], the square centred at t + R(θ)·M·c.
                    let (h0, h1) = t.bin_range(m.theta - u - TINY, m.theta - l + TINY);
                    let px = m.tx + m.cos * cx + m.sin * cy;
                    let py = m.ty + m.sin * cx - m.cos * cy;
                    for hb in h0..=h1 {
                        let hb = hb.rem_euclid(bins as isize) as usize;
                        t.relax_box((px - m.r, px + m.r), (py - m.r, py + m.r), hb, nv, &mut buckets);
                    }
                }
            }
        }
        t.floor = f64::INFINITY;
        t
    }

    /// Bins (unwrapped: taken modulo `bins` by the caller) meeting the heading interval
    /// `[a, b]` (`b − a` below a full turn).
    fn bin_range(&self, a: f64, b: f64) -> (isize, isize) {
        let w = TAU / self.bins as f64;
        let lo = ((a + PI) / w).floor() as isize;
        let hi = ((b + PI) / w).floor() as isize;
        (lo, hi.max(lo))
    }

    /// `ψ(φ)` of the close (module documentation).
    fn psi(phi: f64, tol: f64) -> f64 {
        if phi.abs() <= tol { 0.0 } else { phi - tol * phi.signum() }
    }

    /// The closing cells: 0 at the goal stance, 1 where one foot is in place, 2 where the
    /// close's necessary test can pass (module documentation).
    fn seed(&mut self, spec: &HeadTableSpec, buckets: &mut [Vec<u32>]) {
        let w = spec.stance_width;
        let tol = spec.heading_tolerance.max(0.0);
        let width = TAU / self.bins as f64;
        let reach = spec.close_reach + TINY;
        let mt = spec.max_twist + TINY;
        let (n, half, cell) = (self.n, self.half, self.cell);
        let idx = |c: f64| (((c + half) / cell).floor().max(0.0) as usize).min(n - 1);
        for b in 0..self.bins {
            let (l, u) = (-PI + b as f64 * width, -PI + (b + 1) as f64 * width);
            let (p0, p1) = (Self::psi(l, tol).max(-mt), Self::psi(u, tol).min(mt));
            if p0 > p1 {
                continue;
            }
            // Bounding box of R(ψ)·(0, −w/2) = (sin ψ, −cos ψ)·w/2 over [p0, p1] (|ψ| < π/2).
            let (ox0, ox1) = (p0.sin() * w / 2.0, p1.sin() * w / 2.0);
            let cmax = if p0 <= 0.0 && p1 >= 0.0 { 1.0 } else { p0.cos().max(p1.cos()) };
            let cmin = p0.cos().min(p1.cos());
            let (oy0, oy1) = (-cmax * w / 2.0, -cmin * w / 2.0);
            // A = g + o must meet {x ≥ 0, y ≤ −w, |A| ≤ reach}.
            for j in idx(-reach - oy1 - cell)..=idx(-w - oy0 + cell) {
                let y0 = -half + j as f64 * cell + oy0;
                let y1 = -half + (j + 1) as f64 * cell + oy1;
                if y0 > -w + TINY {
                    continue;
                }
                for i in idx(-ox1 - cell)..=idx(reach - ox0 + cell) {
                    let x0 = -half + i as f64 * cell + ox0;
                    let x1 = -half + (i + 1) as f64 * cell + ox1;
                    if x1 < -TINY {
                        continue;
                    }
                    let nx = 0.0f64.clamp(x0.max(-TINY), x1.max(-TINY));
                    let ny = 0.0f64.clamp(y0, y1.min(-w + TINY));
                    if nx.hypot(ny) <= reach {
                        self.lower(i + j * n + b * n * n, 2, buckets);
                    }
                }
            }
        }
        // One foot in place: the swing foot at a pose it can hold (its heading ψ = q.θ, so
        // |φ − q.θ| ≤ tol); the support foot in place is the goal stance's point.
        let mut points: Vec<(Pose2, u8)> = vec![(Pose2::new(0.0, -w / 2.0, 0.0), 0)];
        let held = spec.moves.iter().map(|(a, _)| {
            let inv = a.inverse();
            Pose2::new(inv.x, -inv.y, -inv.theta)
        });
        for q in held.chain(spec.swing_at_start.iter().copied()) {
            let (s, c) = q.theta.sin_cos();
            points.push((Pose2::new(q.x - s * w / 2.0, q.y + c * w / 2.0, q.theta), 1));
        }
        for (g, v) in points {
            let (h0, h1) = self.bin_range(g.theta - tol - TINY, g.theta + tol + TINY);
            for hb in h0..=h1 {
                let hb = hb.rem_euclid(self.bins as isize) as usize;
                self.relax_box((g.x - TINY, g.x + TINY), (g.y - TINY, g.y + TINY), hb, usize::from(v), buckets);
            }
        }
    }

    /// Lowers to `v` every cell of bin `b` meeting the box (and the table's disc).
    fn relax_box(&mut self, (x0, x1): (f64, f64), (y0, y1): (f64, f64), b: usize, v: usize, buckets: &mut [Vec<u32>]) {
        let range = |a: f64, c: f64| {
            let (ua, uc) = ((a + self.half) * self.inv_cell, (c + self.half) * self.inv_cell);
            if uc < 0.0 || ua >= self.n as f64 { (1, 0) } else { ((ua.max(-1.0) as isize).max(0), uc as isize) }
        };
        let ((i0, i1), (j0, j1)) = (range(x0, x1), range(y0, y1));
        let last = self.n as isize - 1;
        for j in j0.max(0)..=j1.min(last) {
            let (r0, r1) = self.rows[j as usize];
            for i in i0.max(r0 as isize)..=i1.min(r1 as isize) {
                self.lower(i as usize + j as usize * self.n + b * self.n * self.n, v, buckets);
            }
        }
    }

    fn lower(&mut self, ci: usize, v: usize, buckets: &mut [Vec<u32>]) {
        if usize::from(self.values[ci]) > v {
            self.values[ci] = v as u8;
            buckets[v].push(ci as u32);
        }
    }

    /// The lower bound for a stance whose support foot is `support` (`foot`), the goal at
    /// `goal` with heading `theta`.
    pub(super) fn eval(&self, support: &Pose2, foot: Foot, goal: &Point2<f64>, theta: f64) -> f64 {
        let (s, c) = support.theta.sin_cos();
        let (dx, dy) = (goal.x - support.x, goal.y - support.y);
        let gx = c * dx + s * dy;
        let gy = (-s * dx + c * dy) * foot.side();
        let phi = wrap_angle(theta - support.theta) * foot.side();
        let index = |v: f64| {
            let u = (v + self.half) * self.inv_cell;
            (u >= 0.0 && u < self.n as f64).then_some(u as usize)
        };
        let b = (((phi + PI) / TAU * self.bins as f64).floor().max(0.0) as usize).min(self.bins - 1);
        match (index(gx), index(gy)) {
            (Some(i), Some(j)) => {
                f64::from(self.values[i + j * self.n + b * self.n * self.n]).min(self.floor).min(self.outside)
            }
            _ => self.outside,
        }
    }
}
