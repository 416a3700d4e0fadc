//! The A* (or greedy best-first) search over the lattice of stance-foot states: the open list,
//! the state table, expansion by the footstep set, the exact two-step end, the plan.
//!
//! Over 400 lines because the admissibility argument of the heuristic (its doc comment) and the
//! exact end that keeps it admissible (`try_closing`) read best beside the loop that relies on
//! them; the state types and the movement bounds are in `state`.

use std::collections::BinaryHeap;

use nalgebra::Point2;

use crate::collision::CollisionWorld;
use crate::footstep::{
    EPS, Footstep, PassOver, Plan, PlanStats, Stance, StepKind, StepModel, StepRules, SwingPosture, check_footstep,
    step_kind,
};
use crate::geometry::{Foot, Pose2, convex_overlap, sole_corners, wrap_angle};
use crate::planner::astar::set::mirror;
use crate::planner::astar::state::{Cell, Node, Open, State, Table, max_displacement};
use crate::planner::astar::{AStarOptions, FootstepSet};
use crate::robot::WalkingParams;
use crate::scene::Scene;
use crate::search::{Arena, Budget, NodeId, PlanBuilder};

/// Check the clock every this many expansions.
const CLOCK_EVERY: usize = 64;

/// Runs the search with `set` and returns the plan (`opts` validated).
pub(super) fn run(scene: &Scene, model: &dyn StepModel, opts: &AStarOptions, set: &FootstepSet) -> Plan {
    let budget = Budget::new(opts.max_nodes, opts.timeout_ms);
    let p = *model.params();
    let world = CollisionWorld::new(scene, &p);
    let greedy = opts.mode == super::AStarMode::Greedy;
    let mut search = Search::new(scene, model, opts, greedy, set, &world, budget);
    search.run();
    search.finish(scene)
}
struct Search<'a> {
    world: &'a CollisionWorld,
    model: &'a dyn StepModel,
    p: WalkingParams,
    opts: &'a AStarOptions,
    greedy: bool,
    goal: Point2<f64>,
    goal_theta: Option<f64>,
    start: Pose2,
    /// Usable placements per stance foot (index 0 = left stance, 1 = right stance).
    /// Per stance foot: the set's placements and whether each may only be used to step over a
    /// type-1 obstacle (a high step outside the normal area).
    moves: [Vec<(Pose2, bool)>; 2],
    /// Largest body-centre displacement of one step (see `heuristic`).
    max_disp: f64,
    /// Largest body-heading change of one step, radians (see `heuristic`).
    max_turn: f64,
    /// 1, or 0 to turn A* into Dijkstra's search (unit tests of optimality).
    h_scale: f64,
    /// Lattice region: stance-foot positions outside it are never generated.
    lo: Point2<f64>,
    hi: Point2<f64>,
    nodes: Arena<Node>,
    /// Closing steps of terminal nodes (at most two each).
    closings: Vec<([Footstep; 2], u8)>,
    open: BinaryHeap<Open>,
    table: Table,
    expanded: usize,
    budget: Budget,
    solution: Option<NodeId>,
}

impl<'a> Search<'a> {
    fn new(
        scene: &Scene,
        model: &'a dyn StepModel,
        opts: &'a AStarOptions,
        greedy: bool,
        set: &FootstepSet,
        world: &'a CollisionWorld,
        budget: Budget,
    ) -> Self {
        let p = *model.params();
        let origin = sole_corners(&Pose2::default(), p.foot_length, p.foot_width);
        let prep = |support: Foot| -> Vec<(Pose2, bool)> {
            set.placements
                .iter()
                .map(|q| mirror(q, support))
                .filter(|q| {
                    q.is_finite() && !convex_overlap(&sole_corners(q, p.foot_length, p.foot_width), &origin, 0.0)
                })
                .filter_map(|q| {
                    if model.is_usable_step(false, support, &q) {
                        Some((q, false))
                    } else {
                        model.is_usable_step(true, support, &q).then_some((q, true))
                    }
                })
                .collect()
        };
        let moves = [prep(Foot::Left), prep(Foot::Right)];
        let (max_disp, max_turn) = max_displacement(&moves, p.stance_width);
        // Region: everything of interest plus a margin wide enough to walk round any obstacle
        // (arms, a sole and two steps). Without it an unreachable goal would let the search
        // roam the unbounded floor.
        let margin = p.arm_span + p.foot_length + 2.0 * p.max_step_length.max(p.enhanced_reach) + p.stance_width;
        let mut lo = Point2::new(scene.start.x.min(scene.goal.x), scene.start.y.min(scene.goal.y));
        let mut hi = Point2::new(scene.start.x.max(scene.goal.x), scene.start.y.max(scene.goal.y));
        for o in &scene.obstacles {
            for c in &o.corners {
                lo = Point2::new(lo.x.min(c.x), lo.y.min(c.y));
                hi = Point2::new(hi.x.max(c.x), hi.y.max(c.y));
            }
        }
        lo -= nalgebra::Vector2::new(margin, margin);
        hi += nalgebra::Vector2::new(margin, margin);
        Self {
            world,
            model,
            p,
            opts,
            greedy,
            goal: scene.goal.position(),
            goal_theta: scene.goal.theta,
            start: scene.start,
            moves,
            max_disp,
            max_turn,
            h_scale: 1.0,
            lo,
            hi,
            nodes: Arena::with_capacity(4096),
            closings: Vec::new(),
            open: BinaryHeap::with_capacity(4096),
            table: Table::with_capacity_and_hasher(4096, Default::default()),
            expanded: 0,
            budget,
            solution: None,
        }
    }

    /// Admissible (and consistent) cost-to-go: the larger of a distance and a heading bound.
    ///
    /// Why it never overestimates. Distance: after a step placed from stance foot P with the
    /// swing foot coming from Q, the body centre (midpoint of the soles) moves by |Q' − Q| / 2,
    /// where Q' − P is a set placement `a` and Q − P is the inverse of the placement `b` that
    /// put P down (or the side-by-side offset at the start). `max_disp` is the maximum of
    /// that over all pairs (a, b), so no set step moves the body more than `max_disp`, and
    /// every step costs at least 1 (Table 1): reaching a stance within the tolerance of a goal
    /// d away costs at least (d − tolerance) / `max_disp`. Heading: the body heading (mean of
    /// the feet's) changes by (a.θ + b.θ) / 2 ≤ `max_turn` per step, and a step that changes
    /// it rotates the swing foot, so it is a turning (2) or enhanced (4) step: facing a goal
    /// heading Δ away costs at least 2|Δ| / `max_turn`. A closing sequence is accepted only
    /// when it respects both rates per unit of its cost (see `try_closing`), so the bounds hold
    /// for every completion. Each bound drops by at most the cost of any edge (a straight step
    /// does not turn), so their maximum is also consistent and the closed set never discards
    /// a cheaper path to a (continuous) state.
    fn heuristic(&self, st: &Stance) -> f64 {
        let body = st.body();
        let d = (body.position() - self.goal).norm();
        let by_distance = (d - self.opts.goal_tolerance).max(0.0) / self.max_disp;
        let by_heading = self.goal_theta.map_or(0.0, |t| 2.0 * wrap_angle(t - body.theta).abs() / self.max_turn);
        self.h_scale * by_distance.max(by_heading)
    }

    fn key(&self, pose: &Pose2, foot: Foot) -> Option<u64> {
        if !(pose.x >= self.lo.x && pose.x <= self.hi.x && pose.y >= self.lo.y && pose.y <= self.hi.y) {
            return None;
        }
        // Inside the region (< 1e6 m + margin from the origin) the indices fit in 28 bits.
        let ix = ((pose.x - self.lo.x) / self.opts.position_resolution).round() as u64 & 0x0fff_ffff;
        let iy = ((pose.y - self.lo.y) / self.opts.position_resolution).round() as u64 & 0x0fff_ffff;
        let bins = f64::from(self.opts.heading_bins);
        let ih = ((wrap_angle(pose.theta) / std::f64::consts::TAU * bins).round().rem_euclid(bins)) as u64;
        Some((ix << 35) | (iy << 7) | (ih << 1) | (foot == Foot::Right) as u64)
    }

    /// Node budget, and the clock when `clock` (once every `CLOCK_EVERY` expansions).
    fn out_of_budget(&mut self, clock: bool) -> bool {
        let due = clock && self.expanded.is_multiple_of(CLOCK_EVERY);
        self.budget.check(self.nodes.len(), due)
    }

    fn budget_hit(&self) -> bool {
        self.budget.exhausted().is_some()
    }

    fn run(&mut self) {
        let start = Stance::from_body(&self.start, self.p.stance_width);
        // Already there: a plan of the two initial feet.
        if self.is_goal_stance(&start) {
            let root = self.nodes.push(Node {
                stance: start,
                support: Foot::Left,
                g: 0,
                parent: None,
                state: State::Terminal,
                kind: StepKind::Initial,
                extra: None,
            });
            self.solution = Some(root);
            return;
        }
        // Either foot may swing first: one root per stance foot.
        for support in [Foot::Left, Foot::Right] {
            let idx = self.nodes.push(Node {
                stance: start,
                support,
                g: 0,
                parent: None,
                state: State::Open,
                kind: StepKind::Initial,
                extra: None,
            });
            if let Some(k) = self.key(&start.foot(support), support) {
                self.table.insert(k, Cell { idx, g: 0, closed: false });
            }
            let f = self.heuristic(&start);
            self.open.push(Open { f, g: 0, idx });
        }
        while let Some(Open { idx, .. }) = self.open.pop() {
            let n = self.nodes[idx];
            match n.state {
                State::Terminal => {
                    self.solution = Some(idx);
                    return;
                }
                State::Open => {}
                State::Closed | State::Stale => continue,
            }
            self.nodes[idx].state = State::Closed;
            if let Some(k) = self.key(&n.stance.foot(n.support), n.support)
                && let Some(c) = self.table.get_mut(&k)
                && c.idx == idx
            {
                c.closed = true;
            }
            self.expanded += 1;
            if self.out_of_budget(true) {
                return;
            }
            self.try_closing(idx, &n);
            self.expand(idx, &n);
            if self.budget_hit() {
                return;
            }
        }
    }

    /// The end condition of `check_plan`, slightly tightened: right foot exactly beside the
    /// left, body within the goal tolerance, heading exact when the goal has one.
    fn is_goal_stance(&self, st: &Stance) -> bool {
        let beside = st.left.compose(&Pose2::new(0.0, -self.p.stance_width, 0.0));
        (st.body().position() - self.goal).norm() <= self.opts.goal_tolerance
            && (beside.position() - st.right.position()).norm() <= 1e-7
            && wrap_angle(st.left.theta - st.right.theta).abs() <= 1e-9
            && self.goal_theta.is_none_or(|t| wrap_angle(st.body().theta - t).abs() <= 1e-7)
    }

    /// Checks one step of `foot` from `stance` to `new` (`rel`: `new` in the stance sole's
    /// frame), cheapest test first; returns its kind and swing height. `general` steps (not
    /// from the pre-filtered set) are also checked against the stance sole and the usable
    /// area of the normal posture.
    fn check_step(
        &self,
        stance: &Stance,
        foot: Foot,
        new: Pose2,
        rel: Pose2,
        general: bool,
    ) -> Option<(StepKind, f64)> {
        let p = &self.p;
        // The A* keeps its berth by padding the landing sole with the clearance; its set steps
        // do not know their posture: a sweep over a low type-1 obstacle makes a step enhanced.
        // Set steps were checked against the stance sole and the normal area when the set was
        // prepared; `general` ones are checked here.
        let rules = StepRules {
            sole_margin: Some(self.opts.clearance),
            pass_over: PassOver::AnyLow,
            check_area: general,
            lift: p.enhanced_swing_height,
        };
        let posture = SwingPosture::CrossingDecides;
        match check_footstep(self.world, self.model, stance, foot, &new, Some(&rel), posture, &rules) {
            Ok(true) => Some((StepKind::Enhanced, p.enhanced_swing_height)),
            Ok(false) => {
                let old = stance.foot(foot);
                Some((step_kind(&rel, wrap_angle(new.theta - old.theta)), p.normal_swing_height))
            }
            Err(_) => None,
        }
    }

    fn f_of(&self, g: u32, h: f64) -> f64 {
        if self.greedy { h } else { f64::from(g) + h }
    }

    fn expand(&mut self, idx: NodeId, n: &Node) {
        let support = n.support;
        let swing = support.other();
        let here = n.stance.foot(support);
        let side = support as usize;
        for i in 0..self.moves[side].len() {
            let (rel, crossing_only) = self.moves[side][i];
            let new = here.compose(&rel);
            let Some(key) = self.key(&new, swing) else { continue };
            // The state table first: a closed cell, or an open one at least as cheap as the
            // cheapest possible step, needs no collision query.
            let existing = self.table.get(&key).copied();
            if let Some(c) = existing
                && (c.closed || c.g <= n.g + 1)
            {
                continue;
            }
            let Some((kind, _)) = self.check_step(&n.stance, swing, new, rel, false) else { continue };
            if crossing_only && kind != StepKind::Enhanced {
                continue;
            }
            let g = n.g + kind.cost();
            if let Some(c) = existing {
                if c.g <= g {
                    continue;
                }
                self.nodes[c.idx].state = State::Stale;
            }
            let mut st = n.stance;
            st.set(swing, new);
            let child = self.nodes.push(Node {
                stance: st,
                support: swing,
                g,
                parent: Some(idx),
                state: State::Open,
                kind,
                extra: None,
            });
            self.table.insert(key, Cell { idx: child, g, closed: false });
            let f = self.f_of(g, self.heuristic(&st));
            self.open.push(Open { f, g, idx: child });
            if self.out_of_budget(false) {
                return;
            }
        }
    }

    /// From the stance of node `n`, the exact two-step end: the swing foot to its place in
    /// the goal stance, then the stance foot beside it. Pushed as a terminal node if every
    /// check passes and it moves the body at most `max_disp` per unit of cost (keeping the
    /// heuristic admissible).
    fn try_closing(&mut self, idx: NodeId, n: &Node) {
        let p = self.p;
        let support = n.support;
        let swing = support.other();
        let here = n.stance.foot(support);
        let dist = (n.stance.body().position() - self.goal).norm();
        // Two steps cost at most 8.
        if dist > 8.0 * self.max_disp {
            return;
        }
        let heading = self.goal_theta.unwrap_or(here.theta);
        let target = Stance::from_body(&Pose2::new(self.goal.x, self.goal.y, heading), p.stance_width);
        let a = target.foot(swing);
        let rel_a = here.relative(&a);
        // Necessary conditions of any usable placement, before the model is asked.
        let reach = p.max_step_length.max(p.enhanced_reach) + p.stance_width + p.lateral_range;
        if rel_a.x < -1e-6
            || -support.side() * rel_a.y < p.stance_width - 1e-6
            || rel_a.theta.abs() > p.max_twist + 1e-6
            || rel_a.x.hypot(rel_a.y) > reach
        {
            return;
        }
        let same = |u: &Pose2, v: &Pose2| {
            (u.position() - v.position()).norm() < EPS && wrap_angle(u.theta - v.theta).abs() < EPS
        };
        let blank = Footstep::new(Foot::Left, Pose2::default(), StepKind::Initial, 0.0);
        let (mut steps, mut k, mut cost) = ([blank; 2], 0, 0u32);
        let mut st = n.stance;
        if !same(&st.foot(swing), &a) {
            let Some((kind, lift)) = self.check_step(&st, swing, a, rel_a, true) else { return };
            st.set(swing, a);
            steps[k] = Footstep::new(swing, a, kind, lift);
            k += 1;
            cost += kind.cost();
        }
        let b = target.foot(support);
        if !same(&st.foot(support), &b) {
            let rel_b = a.relative(&b);
            let Some((kind, lift)) = self.check_step(&st, support, b, rel_b, true) else { return };
            st.set(support, b);
            steps[k] = Footstep::new(support, b, kind, lift);
            k += 1;
            cost += kind.cost();
        }
        let turn = wrap_angle(st.body().theta - n.stance.body().theta).abs();
        if dist > self.max_disp * f64::from(cost) + 1e-12
            || 2.0 * turn > self.max_turn * f64::from(cost) + 1e-12
            || !self.is_goal_stance(&st)
        {
            return;
        }
        let g = n.g + cost;
        let extra = self.closings.len() as u32;
        self.closings.push((steps, k as u8));
        let child = self.nodes.push(Node {
            stance: st,
            support,
            g,
            parent: Some(idx),
            state: State::Terminal,
            kind: StepKind::Initial,
            extra: Some(extra),
        });
        let f = self.f_of(g, 0.0);
        self.open.push(Open { f, g, idx: child });
    }

    fn finish(self, scene: &Scene) -> Plan {
        let name = if self.greedy { "greedy" } else { "astar" };
        let mut plan = PlanBuilder::new(name, &self.p);
        if let Some(sol) = self.solution {
            let start = Stance::from_body(&scene.start, self.p.stance_width);
            let footsteps = plan.found(&start, self.nodes[sol].g);
            let mut waypoints = vec![[scene.start.x, scene.start.y]];
            for id in self.nodes.path_from_root(sol) {
                let n = &self.nodes[id];
                let before = footsteps.len();
                if n.state == State::Terminal {
                    if let Some((steps, k)) = n.extra.and_then(|e| self.closings.get(e as usize)) {
                        footsteps.extend_from_slice(&steps[..usize::from(*k)]);
                    }
                } else if n.parent.is_some() {
                    let lift = if n.kind == StepKind::Enhanced {
                        self.p.enhanced_swing_height
                    } else {
                        self.p.normal_swing_height
                    };
                    footsteps.push(Footstep::new(n.support, n.stance.foot(n.support), n.kind, lift));
                }
                if footsteps.len() > before {
                    let b = n.stance.body();
                    waypoints.push([b.x, b.y]);
                }
            }
            let cost = self.nodes[sol].g;
            plan.paths_mut().push(crate::footstep::AlternativePath { cost, best: true, waypoints });
        }
        let stats = PlanStats {
            nodes: self.nodes.len(),
            expanded: self.expanded,
            paths: usize::from(self.solution.is_some()),
            mesh_lines: 0,
            planning_time_ms: 0.0,
            ..Default::default()
        };
        plan.finish(&self.budget, stats)
    }
}

#[cfg(test)]
#[path = "tests.rs"]
mod tests;
