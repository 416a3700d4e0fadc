//! The route search: an A* rooted at the goal over a grid that is rasterised lazily, one
//! 16 × 16 tile at a time, when the search first touches it — so the work grows with the area
//! searched, not with the scene's bounding box. Nodes are blocked when they lie deeper than
//! `h/√2` inside an inflated obstacle: every point outside the inflated obstacles then has a
//! free nearest node, and a continuous free path maps to an 8-connected chain of free nodes, so
//! "no grid path" proves "no route". The heuristic is the grid (octile) distance to the start,
//! consistent, so every node the search closes holds its exact grid distance to the goal.

use std::cmp::Reverse;
use std::collections::BinaryHeap;
use std::time::Instant;

use nalgebra::Point2;
use parry2d_f64::bounding_volume::Aabb;
use parry2d_f64::math::Vector as PVec;

use super::{MAX_GRID_NODES, OCTILE_FACTOR, RouteError, RouteOptions, RouteStats, distance_to_obstacle, is_steppable};
use crate::collision::index::ObstacleIndex;
use crate::robot::WalkingParams;
use crate::scene::{Obstacle, Scene};
use crate::search::Budget;

const T: usize = 16;
/// Grid nodes along the straight line from start to goal before the grid coarsens.
const ALONG: f64 = 700.0;
const TT: usize = T * T;
const HARD: u8 = 1;
const SOFT: u8 = 2;
const CLOSED: u8 = 4;
const VISITED: u8 = 8;
const BOUNDARY: u8 = 16;
/// Within the berth of the start or the goal: free whatever the obstacles (the stances
/// themselves may stand closer to an obstacle than its berth).
const ESCAPE: u8 = 32;
const NEIGHBOURS: [(i64, i64); 8] = [(1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (1, -1), (-1, 1), (-1, -1)];

/// An obstacle as the route sees it.
struct Inflated {
    obstacle: Obstacle,
    margin: f64,
    soft: bool,
    /// Outward unit normals of the edges when the outline is convex.
    normals: Option<[nalgebra::Vector2<f64>; 4]>,
}

impl Inflated {
    /// True when `q` lies closer than `limit` (> 0) to the outline: for convex outlines by the
    /// edges whose lines `q` is outside of (the nearest point lies on one of them).
    fn within(&self, q: &Point2<f64>, limit: f64) -> bool {
        let Some(normals) = &self.normals else {
            return distance_to_obstacle(&self.obstacle, q) < limit;
        };
        let c = &self.obstacle.corners;
        let mut best = f64::INFINITY;
        let mut outside = false;
        for k in 0..4 {
            let s = normals[k].dot(&(q - c[k]));
            if s >= limit {
                return false;
            }
            if s > 0.0 {
                outside = true;
                best = best.min(super::segment_distance(&c[k], &c[(k + 1) % 4], q));
            }
        }
        !outside || best < limit
    }
}

/// What the rasteriser needs besides the field.
struct Obstacles {
    list: Vec<Inflated>,
    index: ObstacleIndex,
}

impl Obstacles {
    /// The inflated obstacles and their index; `None` when `stop` ends the build.
    fn new(scene: &Scene, p: &WalkingParams, opts: &RouteOptions, stop: impl FnMut() -> bool) -> Option<Obstacles> {
        let list: Vec<Inflated> = scene
            .obstacles
            .iter()
            .map(|o| Inflated {
                obstacle: *o,
                margin: opts.margins.of(o.classify(p)),
                soft: is_steppable(o, p),
                normals: o.is_convex().then(|| {
                    let e = o.edges();
                    e.map(|(a, b)| {
                        let d = (b - a).normalize();
                        nalgebra::Vector2::new(d.y, -d.x)
                    })
                }),
            })
            .collect();
        let boxes: Vec<Aabb> = list.iter().map(|o| inflated_box(&o.obstacle, o.margin)).collect();
        Some(Obstacles { index: ObstacleIndex::build(&boxes, stop)?, list })
    }
}

fn inflated_box(o: &Obstacle, m: f64) -> Aabb {
    let (lo, hi) = o.aabb();
    Aabb::new(PVec::new(lo.x - m, lo.y - m), PVec::new(hi.x + m, hi.y + m))
}

/// The searched grid and its distances: what a [`super::Route`] answers queries from.
#[derive(Debug, Clone)]
pub(crate) struct Field {
    origin: Point2<f64>,
    h: f64,
    nx: usize,
    ny: usize,
    tx: usize,
    tile_done: Vec<bool>,
    flags: Vec<u8>,
    g: Vec<f32>,
    start: Point2<f64>,
    goal: Point2<f64>,
    escape: f64,
    penalty: f64,
    /// Distance from the goal to its grid node: grid distances start there.
    goal_offset: f64,
    /// Every node not closed has grid distance + distance to the start at least this.
    f_floor: f64,
    expanded: usize,
    tiles: usize,
}

impl Field {
    fn new(scene: &Scene, obstacles: &Obstacles, opts: &RouteOptions) -> Result<Field, RouteError> {
        let start = scene.start.position();
        let goal = scene.goal.position();
        let escape = opts.margins.low.max(opts.margins.tall);
        let (mut lo, mut hi) = (start.coords.inf(&goal.coords), start.coords.sup(&goal.coords));
        for o in &obstacles.list {
            let b = inflated_box(&o.obstacle, o.margin);
            lo = lo.inf(&nalgebra::Vector2::new(b.mins.x, b.mins.y));
            hi = hi.sup(&nalgebra::Vector2::new(b.maxs.x, b.maxs.y));
        }
        let (w, ht) = (hi.x - lo.x, hi.y - lo.y);
        // Long routes get a coarser grid (at most ALONG nodes start to goal, never coarser
        // than 0.7 of the feet's berth, which keeps every obstacle in the grid), so that the
        // work grows about linearly with the route's length rather than with its square.
        let coarse = (0.7 * opts.margins.low).max(opts.resolution);
        let mut h = ((goal - start).norm() / ALONG).clamp(opts.resolution, coarse);
        // Coarsen rather than allocate absurd grids for scenes kilometres wide.
        let pad = |h: f64| 2.0 * (escape + 3.0 * h);
        let nodes = |h: f64| ((w + pad(h)) / h + 2.0) * ((ht + pad(h)) / h + 2.0);
        if nodes(h) > MAX_GRID_NODES as f64 {
            h = ((w + pad(h)) * (ht + pad(h)) / (MAX_GRID_NODES as f64 * 0.8)).sqrt();
        }
        if nodes(h).is_nan() || nodes(h) > MAX_GRID_NODES as f64 {
            return Err(RouteError::Options(format!("scene too large for a route grid ({w:.0} × {ht:.0} m)")));
        }
        let origin = Point2::new(lo.x - pad(h) / 2.0, lo.y - pad(h) / 2.0);
        let nx = ((w + pad(h)) / h).ceil() as usize + 1;
        let ny = ((ht + pad(h)) / h).ceil() as usize + 1;
        let tx = nx.div_ceil(T);
        let ty = ny.div_ceil(T);
        Ok(Field {
            origin,
            h,
            nx,
            ny,
            tx,
            tile_done: vec![false; tx * ty],
            // Zeroed allocations are lazily backed by the OS: untouched tiles cost nothing.
            flags: vec![0; tx * ty * TT],
            g: vec![0.0; tx * ty * TT],
            start,
            goal,
            escape,
            penalty: opts.step_over_penalty,
            goal_offset: 0.0,
            f_floor: f64::INFINITY,
            expanded: 0,
            tiles: 0,
        })
    }

    fn index(&self, i: usize, j: usize) -> usize {
        ((j / T) * self.tx + i / T) * TT + (j % T) * T + i % T
    }

    fn pos(&self, i: usize, j: usize) -> Point2<f64> {
        Point2::new(self.origin.x + i as f64 * self.h, self.origin.y + j as f64 * self.h)
    }

    fn coords(&self, idx: usize) -> (usize, usize) {
        let (tile, local) = (idx / TT, idx % TT);
        ((tile % self.tx) * T + local % T, (tile / self.tx) * T + local / T)
    }

    fn nearest(&self, p: &Point2<f64>) -> Option<(usize, usize)> {
        let fi = ((p.x - self.origin.x) / self.h).round();
        let fj = ((p.y - self.origin.y) / self.h).round();
        (fi >= 0.0 && fj >= 0.0 && fi < self.nx as f64 && fj < self.ny as f64).then_some((fi as usize, fj as usize))
    }

    /// Rasterises the tile holding node (i, j) if that has not been done yet.
    fn touch(&mut self, i: usize, j: usize, obs: &Obstacles) {
        let t = (j / T) * self.tx + i / T;
        if self.tile_done[t] {
            return;
        }
        self.tile_done[t] = true;
        self.tiles += 1;
        let (i0, j0) = ((i / T) * T, (j / T) * T);
        let (i1, j1) = ((i0 + T).min(self.nx), (j0 + T).min(self.ny));
        let base = t * TT;
        self.g[base..base + TT].fill(f32::INFINITY);
        let (lo, hi) = (self.pos(i0, j0), self.pos(i1 - 1, j1 - 1));
        let bb = Aabb::new(PVec::new(lo.x, lo.y), PVec::new(hi.x, hi.y));
        let shrink = self.h * std::f64::consts::FRAC_1_SQRT_2;
        let (origin, h) = (self.origin, self.h);
        let pos = |i: usize, j: usize| Point2::new(origin.x + i as f64 * h, origin.y + j as f64 * h);
        let flags = &mut self.flags;
        obs.index.for_each_meeting(&bb, |leaf| {
            let o = &obs.list[leaf];
            let limit = o.margin - shrink;
            if limit <= 0.0 {
                return;
            }
            let b = inflated_box(&o.obstacle, o.margin);
            let cell = |v: f64, o0: f64| ((v - o0) / h).floor();
            let ia = (cell(b.mins.x, origin.x).max(i0 as f64)) as usize;
            let ib = ((cell(b.maxs.x, origin.x) + 1.0).min((i1 - 1) as f64)) as usize;
            let ja = (cell(b.mins.y, origin.y).max(j0 as f64)) as usize;
            let jb = ((cell(b.maxs.y, origin.y) + 1.0).min((j1 - 1) as f64)) as usize;
            let bit = if o.soft { SOFT } else { HARD };
            for jj in ja..=jb {
                for ii in ia..=ib {
                    let k = base + (jj % T) * T + ii % T;
                    if flags[k] & bit == 0 && o.within(&pos(ii, jj), limit) {
                        flags[k] |= bit;
                    }
                }
            }
        });
        for end in [self.start, self.goal] {
            let near = |v: f64, a: f64, b: f64| v >= a - self.escape && v <= b + self.escape;
            if near(end.x, lo.x, hi.x) && near(end.y, lo.y, hi.y) {
                for jj in j0..j1 {
                    for ii in i0..i1 {
                        if (self.pos(ii, jj) - end).norm() <= self.escape {
                            self.flags[base + (jj % T) * T + ii % T] |= ESCAPE;
                        }
                    }
                }
            }
        }
    }

    /// Whether the search may stand on node `idx`, and whether it counts as a step-over area.
    fn passable(&self, idx: usize) -> Option<bool> {
        let f = self.flags[idx];
        if f & (HARD | SOFT) == 0 || f & ESCAPE != 0 {
            Some(false)
        } else if f & HARD != 0 {
            None
        } else {
            Some(true)
        }
    }

    /// The grid neighbours of node (i, j) that lie in the grid.
    fn neighbours(&self, i: usize, j: usize) -> impl Iterator<Item = (usize, usize, f64)> + use<> {
        let (nx, ny, h) = (self.nx as i64, self.ny as i64, self.h);
        let (i, j) = (i as i64, j as i64);
        NEIGHBOURS.into_iter().filter_map(move |(di, dj)| {
            let (a, b) = (i + di, j + dj);
            let len = if di != 0 && dj != 0 { h * std::f64::consts::SQRT_2 } else { h };
            (a >= 0 && b >= 0 && a < nx && b < ny).then_some((a as usize, b as usize, len))
        })
    }

    pub(crate) fn stats(&self) -> RouteStats {
        RouteStats { expanded: self.expanded, tiles: self.tiles, resolution: self.h, time_ms: 0.0 }
    }

    pub(crate) fn cost_to_go(&self, p: &Point2<f64>) -> Option<f64> {
        if !(p.x.is_finite() && p.y.is_finite()) {
            return None;
        }
        let straight = (p - self.goal).norm();
        let Some((i, j)) = self.nearest(p) else {
            return Some(straight); // beyond every inflated obstacle
        };
        // Grid distances run from the goal's node, `goal_offset` away from the goal.
        let open_bound = |q: &Point2<f64>| (self.f_floor - octile(q, &self.start)) / OCTILE_FACTOR - self.goal_offset;
        if !self.tile_done[(j / T) * self.tx + i / T] {
            return Some(straight.max(open_bound(p)));
        }
        let idx = self.index(i, j);
        let n = self.pos(i, j);
        self.passable(idx)?;
        let d = (p - n).norm();
        let bound = if self.flags[idx] & CLOSED != 0 {
            f64::from(self.g[idx]) / OCTILE_FACTOR - self.goal_offset - d
        } else if self.f_floor.is_finite() {
            open_bound(&n) - d
        } else {
            return None; // the search ran dry: not connected to the goal
        };
        Some(straight.max(bound))
    }

    /// Step-over areas entered on the way from `a` to `b` (sampled at half the spacing), or
    /// `None` when the segment meets a blocked or unsearched node.
    fn segment_entries(&self, a: &Point2<f64>, b: &Point2<f64>) -> Option<usize> {
        let n = (((b - a).norm() / (0.5 * self.h)).ceil() as usize).max(1);
        let (mut inside, mut entries) = (false, 0);
        for k in 0..=n {
            let q = a + (b - a) * (k as f64 / n as f64);
            let (i, j) = self.nearest(&q)?;
            if !self.tile_done[(j / T) * self.tx + i / T] {
                return None;
            }
            let soft = self.passable(self.index(i, j))?;
            if soft && !inside {
                entries += 1;
            }
            inside = soft;
        }
        Some(entries)
    }

    /// Straightens the grid path (start to goal) into corners: from each corner, a far path node
    /// in clear view that enters no more step-over areas than the path does. The node is found
    /// by galloping then bisecting along the path (O(log n) sight tests per corner rather than
    /// one per node: a 140 m route of 1,000 nodes takes a millisecond, not 26).
    pub(crate) fn string_pull(
        &self,
        path: &[usize],
        start: &Point2<f64>,
        goal: &Point2<f64>,
    ) -> (Vec<Point2<f64>>, usize) {
        let mut pts = Vec::with_capacity(path.len() + 2);
        pts.push(*start);
        pts.extend(path.iter().map(|&k| {
            let (i, j) = self.coords(k);
            self.pos(i, j)
        }));
        pts.push(*goal);
        // entries[k]: step-over areas the path enters up to point k.
        let mut entries = vec![0usize; pts.len()];
        for k in 1..pts.len() {
            entries[k] = entries[k - 1] + self.segment_entries(&pts[k - 1], &pts[k]).unwrap_or(0);
        }
        let last = pts.len() - 1;
        let mut corners = vec![*start];
        let mut total = 0;
        let mut a = 0;
        while a < last {
            let sight = |k: usize| match self.segment_entries(&pts[a], &pts[k]) {
                Some(e) if e <= entries[k] - entries[a] => Some(e),
                _ => None,
            };
            let mut k = a + 1;
            let mut used = self.segment_entries(&pts[a], &pts[k]).unwrap_or(0);
            let (mut step, mut blocked) = (1, None);
            while k < last {
                let next = (k + step).min(last);
                match sight(next) {
                    Some(e) => (k, used, step) = (next, e, step * 2),
                    None => {
                        blocked = Some(next);
                        break;
                    }
                }
            }
            if let Some(mut hi) = blocked {
                while hi - k > 1 {
                    let mid = k + (hi - k) / 2;
                    match sight(mid) {
                        Some(e) => (k, used) = (mid, e),
                        None => hi = mid,
                    }
                }
            }
            corners.push(pts[k]);
            total += used;
            a = k;
        }
        if corners.len() >= 2 && corners[corners.len() - 2] == corners[corners.len() - 1] {
            corners.pop();
        }
        (corners, total)
    }
}

/// The 8-connected grid metric between two points: exact in open space, so as the
/// heuristic it keeps the search in a narrow corridor around the route.
fn octile(a: &Point2<f64>, b: &Point2<f64>) -> f64 {
    let (dx, dy) = ((a.x - b.x).abs(), (a.y - b.y).abs());
    dx.max(dy) + (std::f64::consts::SQRT_2 - 1.0) * dx.min(dy)
}

fn key(f: f64, idx: usize) -> Reverse<u64> {
    Reverse(((f as f32).to_bits() as u64) << 32 | idx as u64)
}

/// Runs the route search; returns the field and the grid path from the start to the goal.
pub(crate) fn search(
    scene: &Scene,
    p: &WalkingParams,
    opts: &RouteOptions,
    t0: Instant,
) -> Result<(Field, Vec<usize>), RouteError> {
    let mut budget = Budget::starting_at(None, opts.timeout_ms, t0);
    let spent =
        |f: &Field| RouteError::BudgetExhausted { expanded: f.expanded, elapsed_ms: t0.elapsed().as_secs_f64() * 1e3 };
    let Some(obs) = Obstacles::new(scene, p, opts, || budget.check(0, true)) else {
        return Err(RouteError::BudgetExhausted { expanded: 0, elapsed_ms: t0.elapsed().as_secs_f64() * 1e3 });
    };
    let mut f = Field::new(scene, &obs, opts)?;
    let (Some(gn), Some(sn)) = (f.nearest(&f.goal.clone()), f.nearest(&f.start.clone())) else {
        return Err(RouteError::Options("start or goal outside the route grid".into()));
    };
    f.touch(gn.0, gn.1, &obs);
    f.touch(sn.0, sn.1, &obs);
    let (goal_idx, start_idx) = (f.index(gn.0, gn.1), f.index(sn.0, sn.1));
    // Plus a little for the f32 distances.
    f.goal_offset = (f.pos(gn.0, gn.1) - f.goal).norm() + 1e-5;
    let start = f.start;
    let mut heap: BinaryHeap<Reverse<u64>> = BinaryHeap::with_capacity(1 << 12);
    let mut region: Vec<u32> = Vec::with_capacity(1 << 12);
    f.g[goal_idx] = 0.0;
    heap.push(key(octile(&f.pos(gn.0, gn.1), &start), goal_idx));
    let mut bound = f64::INFINITY;
    let mut reached = false;
    while let Some(Reverse(k)) = heap.pop() {
        let idx = (k & 0xFFFF_FFFF) as usize;
        let fk = f64::from(f32::from_bits((k >> 32) as u32));
        if f.flags[idx] & CLOSED != 0 {
            continue;
        }
        if fk > bound {
            f.f_floor = fk;
            break;
        }
        f.flags[idx] |= CLOSED;
        f.expanded += 1;
        region.push(idx as u32);
        let gi = f64::from(f.g[idx]);
        if idx == start_idx {
            reached = true;
            bound = gi + opts.corridor;
        }
        if f.expanded >= opts.max_nodes || budget.check(0, f.expanded.is_multiple_of(256)) {
            if reached {
                f.f_floor = fk;
                break;
            }
            return Err(spent(&f));
        }
        let (i, j) = f.coords(idx);
        let here_soft = f.passable(idx).unwrap_or(false);
        for (a, b, len) in f.neighbours(i, j) {
            f.touch(a, b, &obs);
            let n = f.index(a, b);
            if f.flags[n] & CLOSED != 0 {
                continue;
            }
            let q = f.pos(a, b);
            let Some(soft) = f.passable(n) else { continue };
            let w = len + if soft && !here_soft { f.penalty } else { 0.0 };
            let ng = gi + w;
            if ng < f64::from(f.g[n]) {
                f.g[n] = ng as f32;
                heap.push(key(ng + octile(&q, &start), n));
            }
        }
    }
    if !reached {
        return Err(enclosure(&mut f, &obs, &region, start_idx, &mut budget).unwrap_or_else(|| spent(&f)));
    }
    let path = descend(&f, start_idx, goal_idx);
    Ok((f, path))
}

/// The grid path from the start down the distance field to the goal.
fn descend(f: &Field, start_idx: usize, goal_idx: usize) -> Vec<usize> {
    let mut path = vec![start_idx];
    let mut cur = start_idx;
    // Each step strictly lowers the distance, so at most `expanded` steps.
    for _ in 0..f.expanded {
        if cur == goal_idx {
            break;
        }
        let (i, j) = f.coords(cur);
        let cur_soft = f.passable(cur).unwrap_or(false);
        let mut best = (f64::from(f.g[cur]), cur);
        for (a, b, len) in f.neighbours(i, j) {
            let m = f.index(a, b);
            if !f.tile_done[m / TT] || f.flags[m] & CLOSED == 0 {
                continue;
            }
            let Some(m_soft) = f.passable(m) else { continue };
            // The search stepped m -> cur, paying the penalty when cur is soft and m is not.
            let w = len + if cur_soft && !m_soft { f.penalty } else { 0.0 };
            let via = f64::from(f.g[m]) + w;
            if f64::from(f.g[m]) < best.0 && via <= f64::from(f.g[cur]) + 1e-4 {
                best = (f64::from(f.g[m]), m);
            }
        }
        if best.1 == cur {
            break;
        }
        cur = best.1;
        path.push(cur);
    }
    path
}

/// The search from the goal ran dry before reaching the start: name the wall. If the goal's
/// region reaches the grid's border the start is the enclosed one, and its region is flooded
/// (`None` when `budget` runs out meanwhile).
fn enclosure(
    f: &mut Field,
    obs: &Obstacles,
    goal_region: &[u32],
    start_idx: usize,
    budget: &mut Budget,
) -> Option<RouteError> {
    let on_border = |f: &Field, idx: usize| {
        let (i, j) = f.coords(idx);
        i == 0 || j == 0 || i + 1 == f.nx || j + 1 == f.ny
    };
    let (enclosed, region) = if goal_region.iter().any(|&k| on_border(f, k as usize)) {
        ("start", flood(f, obs, start_idx, budget)?)
    } else {
        ("goal", goal_region.to_vec())
    };
    // Blocked nodes next to the region; the one farthest in +x lies on the outer wall.
    let mut boundary: Vec<usize> = Vec::new();
    for &k in &region {
        let (i, j) = f.coords(k as usize);
        for (a, b, _) in f.neighbours(i, j) {
            let n = f.index(a, b);
            if f.flags[n] & BOUNDARY == 0 && f.passable(n).is_none() {
                f.flags[n] |= BOUNDARY;
                boundary.push(n);
            }
        }
    }
    let Some(&first) = boundary.iter().max_by_key(|&&k| f.coords(k)) else {
        return Some(RouteError::Enclosed { enclosed, obstacle_ids: Vec::new() });
    };
    // The wall: boundary nodes 8-connected to that one.
    let mut wall = vec![first];
    f.flags[first] &= !BOUNDARY;
    let mut at = 0;
    while at < wall.len() {
        let (i, j) = f.coords(wall[at]);
        at += 1;
        for (a, b, _) in f.neighbours(i, j) {
            let n = f.index(a, b);
            if f.tile_done[n / TT] && f.flags[n] & BOUNDARY != 0 {
                f.flags[n] &= !BOUNDARY;
                wall.push(n);
            }
        }
    }
    let shrink = f.h * std::f64::consts::FRAC_1_SQRT_2;
    let mut ids: Vec<u32> = Vec::new();
    for &k in &wall {
        let (i, j) = f.coords(k);
        let q = f.pos(i, j);
        let bb = Aabb::new(PVec::new(q.x, q.y), PVec::new(q.x, q.y));
        obs.index.for_each_meeting(&bb, |leaf| {
            let o = &obs.list[leaf];
            if !o.soft && distance_to_obstacle(&o.obstacle, &q) < o.margin - shrink {
                ids.push(o.obstacle.id);
            }
        });
    }
    ids.sort_unstable();
    ids.dedup();
    Some(RouteError::Enclosed { enclosed, obstacle_ids: ids })
}

/// Every passable node 8-connected to `seed` (bounded by the grid's size), or `None` when
/// `budget`'s clock runs out first.
fn flood(f: &mut Field, obs: &Obstacles, seed: usize, budget: &mut Budget) -> Option<Vec<u32>> {
    let mut region = vec![seed as u32];
    f.flags[seed] |= VISITED;
    let mut at = 0;
    while at < region.len() {
        let (i, j) = f.coords(region[at] as usize);
        at += 1;
        if budget.check(0, at.is_multiple_of(1024)) {
            return None;
        }
        for (a, b, _) in f.neighbours(i, j) {
            f.touch(a, b, obs);
            let n = f.index(a, b);
            if f.flags[n] & VISITED == 0 && f.passable(n).is_some() {
                f.flags[n] |= VISITED;
                region.push(n as u32);
            }
        }
    }
    Some(region)
}
