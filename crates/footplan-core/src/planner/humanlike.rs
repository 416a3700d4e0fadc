//! The human-like planner (sections 3 and 5): try the straight line; when an obstacle hinders
//! it, branch into dodging it on the right, on the left and — for low, thin obstacles —
//! stepping over it; check every leg again; prune paths that meet an obstacle twice; keep only
//! the cheapest of alternatives converging on a pivot; pick the cheapest complete path.
//!
//! The tree lives in an arena: nodes, footsteps and obstacle histories are indices into three
//! vectors, so expanding a node allocates nothing.

use std::time::Instant;

use nalgebra::{Point2, Vector2};

use crate::collision::CollisionWorld;
use crate::footstep::{EPS, PassOver, Stance, StepRules, SwingPosture, check_footstep};
use crate::geometry::{Foot, Pose2, cross, wrap_angle};
use crate::planner::steps::{self, LegFail, Line};
use crate::planner::{AlternativePath, Footstep, Plan, PlanOptions, PlanStats, SearchMode, StepKind, StepModel};
use crate::robot::WalkingParams;
use crate::scene::{ObstacleType, Scene};
use crate::search::{Arena, Budget, Linked, NodeId, PlanBuilder};

/// Deepest nesting of branches; the loop rule bounds it by the obstacle count, this bounds
/// the native stack whatever the scene.
const MAX_DEPTH: u32 = 192;
/// Most alternatives reported in `Plan::paths` (all are counted in the stats).
const MAX_REPORTED_PATHS: usize = 4096;
/// A leg to a pivot that would end on a step shorter than this fraction of the longest step
/// closes the stance where it is instead: the pivot is a berth around a corner, not a mark
/// (first search; see `plan`).
const EARLY_CLOSE: f64 = 0.5;
/// How many waypoints ahead the shortcut pass looks from each waypoint.
const SHORTCUT_WINDOW: usize = 8;

#[derive(Debug, Clone, Copy)]
struct Node {
    parent: Option<NodeId>,
    stance: Stance,
    cost: u32,
    steps_start: u32,
    steps_end: u32,
    /// Head of this path's obstacle history (in `hist`).
    hist: Option<NodeId>,
}

impl Linked for Node {
    fn parent(&self) -> Option<NodeId> {
        self.parent
    }
}

#[derive(Debug, Clone, Copy)]
struct HistEntry {
    obstacle: u32,
    next: Option<NodeId>,
}

impl Linked for HistEntry {
    fn parent(&self) -> Option<NodeId> {
        self.next
    }
}

#[derive(Debug, Clone, Copy)]
enum Bound {
    /// Bound on the complete path's cost.
    Global,
    /// Bound inside the sub-search for the cheapest way to a pivot (index into `groups`).
    Group(usize),
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct Target {
    point: Point2<f64>,
    is_goal: bool,
    /// Stable identity: the goal, or the pivot key's hash — pivot coordinates depend on where
    /// they were computed from, their identity does not.
    id: u64,
    /// Length of the way on from `point` to the goal through the targets still pending (0 for
    /// the goal): every path below this target walks at least that far after arriving.
    rest: f64,
}

impl Target {
    /// A pivot on the way to `then`.
    fn via(point: Point2<f64>, id: u64, then: &Target, slack: f64) -> Self {
        // Arrivals at a pivot stand at most `slack` short of it (see `EARLY_CLOSE`).
        let rest = ((then.point - point).norm() - slack - 1e-6).max(0.0) + then.rest;
        Target { point, is_goal: false, id, rest }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Verdict {
    Clear,
    Blocked(usize),
    Infeasible,
}

/// Ways to face a new target, cheapest first (Table 1): extended (on-walk) turning, turning
/// about the foot on the side of the turn, about the other foot, and turning in place.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Turn {
    /// No turn: side-step toward a target slightly off the heading.
    Drift,
    Extended,
    Pivot(bool),
    InPlace,
}

const TURNS: [Turn; 5] = [Turn::Drift, Turn::Extended, Turn::Pivot(true), Turn::Pivot(false), Turn::InPlace];

fn bearing(from: &Point2<f64>, to: &Point2<f64>) -> f64 {
    let d = to - from;
    d.y.atan2(d.x)
}

/// The line of motion through the stance's body along its heading, its origin at the point
/// nearest `target`.
fn line_through(st: &Stance, target: &Point2<f64>) -> Line {
    let b = st.body();
    let e = b.forward();
    let origin = b.position() + e * (target - b.position()).dot(&e);
    Line::new(origin, b.theta)
}

/// Where the line from `from` touches the circle of radius `rho` around `v`, passing it on the
/// right (`sign` = -1) or left (+1). From inside the circle: `v` pushed out by `rho`
/// perpendicular to `dir`.
fn tangent_point(from: &Point2<f64>, v: &Point2<f64>, rho: f64, sign: f64, dir: &Vector2<f64>) -> Point2<f64> {
    let d = v - from;
    let dist = d.norm();
    if dist <= rho * 1.0001 {
        let u = if dir.norm() > 1e-12 { dir.normalize() } else { Vector2::new(1.0, 0.0) };
        return v + Vector2::new(-u.y, u.x) * (sign * rho);
    }
    let a = sign * (rho / dist).asin();
    let (sa, ca) = a.sin_cos();
    let u = d / dist;
    let dir = Vector2::new(ca * u.x - sa * u.y, sa * u.x + ca * u.y);
    from + dir * (dist * dist - rho * rho).sqrt()
}

/// Distance between segment `a`–`b` and a quadrilateral outline (0 when they cross or the
/// segment is inside).
fn segment_outline_distance(a: &Point2<f64>, b: &Point2<f64>, c: &[Point2<f64>; 4]) -> f64 {
    let mut best = distance_to_outline(a, c).min(distance_to_outline(b, c));
    for i in 0..4 {
        let p = c[i];
        let q = c[(i + 1) % 4];
        let d1 = cross(&(b - a), &(p - a));
        let d2 = cross(&(b - a), &(q - a));
        let d3 = cross(&(q - p), &(a - p));
        let d4 = cross(&(q - p), &(b - p));
        if d1 * d2 < 0.0 && d3 * d4 < 0.0 {
            return 0.0;
        }
        for (pt, s0, s1) in [(p, a, b), (q, a, b)] {
            let ab = s1 - s0;
            let len2 = ab.norm_squared();
            let t = if len2 > 0.0 { ((pt - s0).dot(&ab) / len2).clamp(0.0, 1.0) } else { 0.0 };
            best = best.min((pt - (s0 + ab * t)).norm());
        }
    }
    best
}

/// Distance from `q` to a quadrilateral outline (0 inside).
fn distance_to_outline(q: &Point2<f64>, c: &[Point2<f64>; 4]) -> f64 {
    let mut inside = false;
    let mut best = f64::INFINITY;
    for i in 0..4 {
        let a = c[i];
        let b = c[(i + 1) % 4];
        let ab = b - a;
        let t = ((q - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0);
        best = best.min((q - (a + ab * t)).norm());
        if (a.y > q.y) != (b.y > q.y) && q.x < a.x + (q.y - a.y) / (b.y - a.y) * (b.x - a.x) {
            inside = !inside;
        }
    }
    if inside { 0.0 } else { best }
}

/// Identity of a leg for the memo: the exact start stance and target.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
struct LegKey([u64; 8], bool);

impl LegKey {
    fn new(st: &Stance, target: &Target) -> Self {
        let v = [
            st.left.x,
            st.left.y,
            st.left.theta,
            st.right.x,
            st.right.y,
            st.right.theta,
            target.point.x,
            target.point.y,
        ];
        LegKey(v.map(f64::to_bits), target.is_goal)
    }
}

/// A generated leg: where its gallery starts, how many of its steps turn, the mesh's hit.
struct Leg {
    from: Pose2,
    turned: usize,
    hit: Option<crate::collision::MeshHit>,
}

/// Identity of a pivot for merging converging alternatives: which corner of which obstacle,
/// rounded on which side, on the way to which target.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
struct PivotKey {
    obstacle: u32,
    /// 0 right, 1 left, plus 2 for the roomy berth; 4 for an approach to the goal.
    side: u8,
    /// Index along the pivot chain (the heading index for a goal approach).
    corner: u8,
    target: u64,
}

impl PivotKey {
    /// A well-mixed identity for use as the target id of legs heading to this pivot.
    fn id(&self) -> u64 {
        let mut h = 0x9E37_79B9_7F4A_7C15u64;
        for v in [self.obstacle as u64, self.side as u64, self.corner as u64, self.target] {
            h = crate::footstep::mix64(h ^ v);
        }
        h
    }
}

/// The pivots of one way round an obstacle, in order.
type PivotChain = [Point2<f64>; 4];

#[derive(Debug, Clone, Copy)]
enum Side {
    Right,
    Left,
}

struct Search<'a> {
    world: &'a CollisionWorld,
    model: &'a dyn StepModel,
    p: WalkingParams,
    opts: &'a PlanOptions,
    goal: Point2<f64>,
    goal_theta: Option<f64>,
    nodes: Arena<Node>,
    steps: Vec<Footstep>,
    hist: Arena<HistEntry>,
    scratch: Vec<Footstep>,
    arrivals: Vec<NodeId>,
    /// Per open pivot sub-search: the pivot and the cheapest arrival's cost so far.
    groups: Vec<(Point2<f64>, Option<u32>)>,
    complete: Vec<NodeId>,
    merged: std::collections::HashMap<PivotKey, u32>,
    leg_memo: std::collections::HashMap<LegKey, (Verdict, u32, u32)>,
    memo_steps: Vec<Footstep>,
    best: Option<NodeId>,
    legs: usize,
    generated: usize,
    budget: Budget,
    /// Try the roomy berth of every corner, not only where the tight one is degenerate.
    roomy_everywhere: bool,
    /// Fraction of a step short of a pivot within which a leg closes the stance (`EARLY_CLOSE`
    /// in the first search, 0 in the later ones).
    early_close: f64,
    /// Footsteps of the trees of earlier, narrower searches (reported in the statistics).
    earlier_steps: usize,
}

/// Runs the human-like planner. Called through [`crate::planner::plan`].
pub(crate) fn plan(scene: &Scene, model: &dyn StepModel, opts: &PlanOptions) -> Plan {
    let started = Instant::now();
    let p = *model.params();
    let world = CollisionWorld::new(scene, &p);
    let start = Stance::from_body(&scene.start, p.stance_width);
    let mut s = Search {
        world: &world,
        model,
        p,
        opts,
        goal: scene.goal.position(),
        goal_theta: scene.goal.theta,
        nodes: Arena::with_capacity(256),
        steps: Vec::with_capacity(4096),
        hist: Arena::with_capacity(256),
        scratch: Vec::with_capacity(256),
        arrivals: Vec::with_capacity(64),
        groups: Vec::with_capacity(32),
        complete: Vec::with_capacity(64),
        merged: std::collections::HashMap::new(),
        leg_memo: std::collections::HashMap::with_capacity(256),
        memo_steps: Vec::with_capacity(1024),
        best: None,
        legs: 0,
        generated: 0,
        budget: Budget::starting_at(opts.max_nodes, opts.timeout_ms, started),
        roomy_everywhere: false,
        early_close: EARLY_CLOSE,
        earlier_steps: 0,
    };
    let goal = Target { point: s.goal, is_goal: true, id: u64::MAX, rest: 0.0 };
    // The first search closes legs early at pivots and tries a roomy berth only where the
    // tight one is degenerate (see `overcome`). Both choices, and the merging of converging
    // alternatives, shape the tree; when it holds no way at all, the search runs again with
    // pivots reached exactly, then also with roomy berths everywhere.
    for (k, (early, roomy)) in [(EARLY_CLOSE, false), (0.0, false), (0.0, true)].into_iter().enumerate() {
        if k > 0 {
            if s.best.is_some() || s.budget_hit() {
                break;
            }
            s.earlier_steps += s.steps.len();
            s.restart();
        }
        s.early_close = early;
        s.roomy_everywhere = roomy;
        let root =
            s.nodes.push(Node { parent: None, stance: start, cost: 0, steps_start: 0, steps_end: 0, hist: None });
        s.reach(root, goal, None, Bound::Global, 0);
    }
    // The pass is bounded by the path's length; it must not turn a finished search into an
    // exhausted one.
    let searched_out = s.budget.exhausted();
    let shortcut = if opts.shortcut { s.best.and_then(|b| s.shortcut(b)) } else { None };
    s.budget.restore(searched_out);
    s.finish(scene, start, shortcut)
}

impl Search<'_> {
    /// Clears the tree for another search. The legs change with `early_close`, so the memo
    /// goes too.
    fn restart(&mut self) {
        self.leg_memo.clear();
        self.memo_steps.clear();
        self.nodes.clear();
        self.steps.clear();
        self.hist.clear();
        self.arrivals.clear();
        self.groups.clear();
        self.complete.clear();
        self.merged.clear();
        self.best = None;
    }

    /// The node budget, and the clock every 16 legs.
    fn out_of_budget(&mut self) -> bool {
        let due = self.legs.is_multiple_of(16);
        self.budget.check(self.generated, due)
    }

    fn budget_hit(&self) -> bool {
        self.budget.exhausted().is_some()
    }

    fn hist_contains(&self, h: Option<NodeId>, obstacle: usize) -> bool {
        h.is_some_and(|h| self.hist.path_to_root(h).any(|e| self.hist[e].obstacle as usize == obstacle))
    }

    fn push_hist(&mut self, h: Option<NodeId>, obstacle: usize) -> Option<NodeId> {
        Some(self.hist.push(HistEntry { obstacle: obstacle as u32, next: h }))
    }

    /// Admissible lower bound on the cost of walking `extra` metres beyond `from`–`to`: each
    /// step costs at least 1 and moves the body centre at most one maximum step length.
    fn lower_bound(&self, from: &Pose2, to: &Point2<f64>, extra: f64) -> u32 {
        let d = (to - from.position()).norm() + extra - self.opts.goal_tolerance;
        if d <= 0.0 { 0 } else { (d / self.p.max_step_length).ceil().min(u32::MAX as f64 / 2.0) as u32 }
    }

    /// Branch and bound: a node is pruned when its cost plus the bound to the goal — through
    /// every target still pending — cannot beat the best complete path, or, inside the search
    /// for the cheapest way to a pivot, cannot beat the best arrival there.
    fn pruned_by_bound(&self, node: &Node, target: &Target, bound: Bound) -> bool {
        if self.opts.search != SearchMode::BranchAndBound {
            return false;
        }
        let body = node.stance.body();
        if let Some(b) = self.best
            && node.cost + self.lower_bound(&body, &target.point, target.rest) >= self.nodes[b].cost
        {
            return true;
        }
        match bound {
            Bound::Global => false,
            Bound::Group(g) => {
                let (point, best) = self.groups[g];
                best.is_some_and(|best| node.cost + self.lower_bound(&body, &point, 0.0) >= best)
            }
        }
    }

    /// Explores every way from node `from` to `target`, recording arrivals.
    fn reach(&mut self, from: NodeId, target: Target, hist: Option<NodeId>, bound: Bound, depth: u32) {
        if depth > MAX_DEPTH || self.out_of_budget() {
            return;
        }
        let node = self.nodes[from];
        if self.pruned_by_bound(&node, &target, bound) {
            return;
        }
        let verdict = self.evaluate(&node.stance, target);
        self.handle(from, target, hist, bound, depth, verdict);
    }

    /// Builds the leg from `stance` to `target` into `scratch` and checks it. Turning
    /// techniques are tried cheapest first; one whose turn itself collides gives way to the
    /// next, since branching around an obstacle the robot merely turns into is pointless.
    fn evaluate(&mut self, stance: &Stance, target: Target) -> Verdict {
        self.legs += 1;
        // Branches meet the same leg again (both berths of a corner, the shortcut pass
        // re-walking the tree's legs): a leg depends only on where it starts and ends.
        let key = LegKey::new(stance, &target);
        if let Some(&(verdict, lo, hi)) = self.leg_memo.get(&key) {
            // Reused footsteps still count against the node budget: they enter the tree.
            self.generated += (hi - lo) as usize;
            self.scratch.clear();
            self.scratch.extend_from_slice(&self.memo_steps[lo as usize..hi as usize]);
            return verdict;
        }
        let verdict = self.evaluate_fresh(stance, target);
        let lo = self.memo_steps.len() as u32;
        if verdict == Verdict::Clear {
            self.memo_steps.extend_from_slice(&self.scratch);
        }
        self.leg_memo.insert(key, (verdict, lo, self.memo_steps.len() as u32));
        verdict
    }

    fn evaluate_fresh(&mut self, stance: &Stance, target: Target) -> Verdict {
        let mut turn_blocked = None;
        for turn in TURNS {
            self.scratch.clear();
            let Ok(leg) = self.build_leg(stance, target, turn) else { continue };
            self.generated += self.scratch.len();
            let (verdict, at) = self.first_hindrance(stance, &leg);
            // Side-stepping is taken only when it clears the way: where it is blocked, the
            // hindrance is judged on the leg the robot would walk after turning.
            if turn == Turn::Drift && verdict != Verdict::Clear {
                continue;
            }
            if verdict != Verdict::Clear && at < leg.turned {
                turn_blocked.get_or_insert(verdict);
                continue;
            }
            return verdict;
        }
        self.scratch.clear();
        turn_blocked.unwrap_or(Verdict::Infeasible)
    }

    fn handle(
        &mut self,
        from: NodeId,
        target: Target,
        hist: Option<NodeId>,
        bound: Bound,
        depth: u32,
        verdict: Verdict,
    ) {
        match verdict {
            Verdict::Clear => {
                let id = self.add_node(from, hist);
                self.arrive(id, target, bound);
            }
            Verdict::Blocked(o) => self.overcome(from, o, target, hist, bound, depth),
            Verdict::Infeasible => {}
        }
    }

    fn add_node(&mut self, parent: NodeId, hist: Option<NodeId>) -> NodeId {
        let par = self.nodes[parent];
        let mut stance = par.stance;
        let start = self.steps.len() as u32;
        let mut cost = par.cost;
        for s in &self.scratch {
            stance.set(s.foot, s.pose);
            cost += s.cost;
        }
        self.steps.extend_from_slice(&self.scratch);
        self.nodes.push(Node {
            parent: Some(parent),
            stance,
            cost,
            steps_start: start,
            steps_end: self.steps.len() as u32,
            hist,
        })
    }

    fn arrive(&mut self, id: NodeId, target: Target, bound: Bound) {
        let cost = self.nodes[id].cost;
        if target.is_goal {
            self.complete.push(id);
            if self.best.is_none_or(|b| cost < self.nodes[b].cost) {
                self.best = Some(id);
            }
        } else {
            self.arrivals.push(id);
        }
        if let Bound::Group(g) = bound {
            let best = &mut self.groups[g].1;
            *best = Some(best.map_or(cost, |b| b.min(cost)));
        }
    }

    /// Section 5.6: of all alternatives that reach `pivot`, only the cheapest continues.
    ///
    /// With `merge_pivots`, the same rule holds across the whole tree: an arrival at the same
    /// corner of the same obstacle, rounded on the same side toward the same target, that is
    /// not cheaper than an earlier one is pruned — the chapter's argument that converging
    /// paths have similar descendants, and what keeps large rooms from exploding.
    fn reach_best(
        &mut self,
        from: NodeId,
        pivot: Point2<f64>,
        then: &Target,
        hist: Option<NodeId>,
        depth: u32,
        key: PivotKey,
    ) -> Option<NodeId> {
        let mark = self.arrivals.len();
        self.groups.push((pivot, None));
        let g = self.groups.len() - 1;
        self.reach(
            from,
            Target::via(pivot, key.id(), then, self.early_close * self.p.max_step_length),
            hist,
            Bound::Group(g),
            depth + 1,
        );
        self.groups.pop();
        let best = self.arrivals[mark..].iter().copied().min_by_key(|&a| self.nodes[a].cost);
        self.arrivals.truncate(mark);
        let best = best?;
        if self.opts.merge_pivots {
            let cost = self.nodes[best].cost;
            match self.merged.entry(key) {
                std::collections::hash_map::Entry::Occupied(mut e) => {
                    if *e.get() <= cost {
                        return None;
                    }
                    e.insert(cost);
                }
                std::collections::hash_map::Entry::Vacant(e) => {
                    e.insert(cost);
                }
            }
        }
        Some(best)
    }

    /// Branches on a hindering obstacle: right, left, over (section 3.1, 5.3, 5.4).
    fn overcome(&mut self, from: NodeId, o: usize, target: Target, hist: Option<NodeId>, bound: Bound, depth: u32) {
        if self.hist_contains(hist, o) {
            // Section 5.4: meeting an obstacle twice is a local loop or deadlock.
            return;
        }
        let h = self.push_hist(hist, o);
        let here = self.nodes[from].stance.body();
        // Each side has a tight berth (`d` at its smallest) and, where that is degenerate, a
        // roomy one (grown until there is room to turn); the roomy reuses what it shares.
        let sides = [Side::Right, Side::Left].map(|side| {
            let tight = self.pivots(&here, o, side, &target.point, false);
            // A tight pivot less than a step from where the robot stands dodges nothing: the
            // robot would turn on the spot beside the obstacle.
            let degenerate = self.roomy_everywhere
                || tight.is_some_and(|(ch, _)| (ch[0] - here.position()).norm() < self.p.max_step_length);
            let roomy = if degenerate {
                self.pivots(&here, o, side, &target.point, true).filter(|r| tight.is_none_or(|t| t.0 != r.0))
            } else {
                None
            };
            (side, [tight, roomy])
        });
        // The side whose way round is shorter goes first, so a good path bounds the search
        // early (ties keep the chapter's order: right, left, then over).
        let way = |c: &Option<([Point2<f64>; 4], usize)>| {
            c.map_or(f64::INFINITY, |(chain, _)| (chain[0] - here.position()).norm() + (target.point - chain[0]).norm())
        };
        let order = if way(&sides[1].1[0]) < way(&sides[0].1[0]) { [1, 0] } else { [0, 1] };
        for (side, variants) in order.map(|i| sides[i]) {
            // Arrivals of the first variant at each pivot of its chain.
            let mut shared: Option<(PivotChain, [Option<NodeId>; 4])> = None;
            for (roomy, pivots) in variants.into_iter().enumerate() {
                let Some((chain, m)) = pivots else { continue };
                let key = |i: usize| PivotKey {
                    obstacle: o as u32,
                    side: side as u8 | ((roomy as u8) << 1),
                    corner: i as u8,
                    target: target.id,
                };
                let mut arrivals = [None; 4];
                // True while every pivot so far is the first variant's, reached by its search.
                let mut same = shared.is_some();
                let step =
                    |s: &mut Self, from: NodeId, hist: Option<NodeId>, j: usize, same: &mut bool| -> Option<NodeId> {
                        if *same
                            && let Some((c, arr)) = shared
                            && c[j] == chain[j]
                            && let Some(a) = arr[j]
                        {
                            return Some(a);
                        }
                        *same = false;
                        s.reach_best(from, chain[j], &target, hist, depth, key(j))
                    };
                let Some(mut a) = step(self, from, h, 0, &mut same) else { continue };
                arrivals[0] = Some(a);
                let mut next = 1;
                loop {
                    let a_hist = self.nodes[a].hist;
                    let a_stance = self.nodes[a].stance;
                    let verdict = self.evaluate(&a_stance, target);
                    if verdict == Verdict::Blocked(o) && next < m {
                        // Still in the way: round its next corner on this side first.
                        let Some(b) = step(self, a, a_hist, next, &mut same) else { break };
                        a = b;
                        arrivals[next] = Some(a);
                        next += 1;
                        continue;
                    }
                    // What follows the first variant's own pivots was explored with it.
                    if !same {
                        self.handle(a, target, a_hist, bound, depth + 1, verdict);
                    }
                    break;
                }
                if shared.is_none() {
                    shared = Some((chain, arrivals));
                }
            }
        }
        if target.is_goal {
            self.approach_goal(from, o, &target, h, bound, depth);
        }
        if let Some(c) = self.step_over(from, o, &target, h) {
            let c_hist = self.nodes[c].hist;
            self.reach(c, target, c_hist, bound, depth + 1);
        }
    }

    /// An obstacle beside the goal may block the stance there for the heading the robot
    /// arrives with, but not for others: a person would then come in from another side. When
    /// the goal has no heading of its own and `o` is within reach of its stance, the goal is
    /// also approached along the clear headings nearest the current bearing on either side,
    /// through a point two steps short of it.
    fn approach_goal(
        &mut self,
        from: NodeId,
        o: usize,
        target: &Target,
        hist: Option<NodeId>,
        bound: Bound,
        depth: u32,
    ) {
        // The headings the scene's validation tries for a goal without one.
        const HEADINGS: usize = crate::scene::GOAL_HEADINGS;
        let p = self.p;
        if self.goal_theta.is_some()
            || distance_to_outline(&self.goal, &self.world.obstacles()[o].corners)
                > p.arm_half_diagonal() + p.foot_length + self.opts.clearance
        {
            return;
        }
        let here = self.nodes[from].stance.body();
        let bearing = bearing(&here.position(), &self.goal);
        // The clear heading nearest the bearing turning left, and turning right.
        let mut nearest: [Option<(f64, usize)>; 2] = [None, None];
        for k in 0..HEADINGS {
            let psi = k as f64 * std::f64::consts::TAU / HEADINGS as f64;
            let st = Stance::from_body(&Pose2::new(self.goal.x, self.goal.y, psi), p.stance_width);
            if self.world.sole_overlap(&st.left).is_some()
                || self.world.sole_overlap(&st.right).is_some()
                || self.world.arms_overlap(&st.left, &st.right).is_some()
            {
                continue;
            }
            let d = wrap_angle(psi - bearing);
            let slot = &mut nearest[usize::from(d < 0.0)];
            if slot.is_none_or(|(best, _)| d.abs() < best) {
                *slot = Some((d.abs(), k));
            }
        }
        for (k, (_, idx)) in nearest.into_iter().flatten().enumerate() {
            if k == 1 && nearest[0].is_some_and(|(_, i)| i == idx) {
                continue;
            }
            let psi = idx as f64 * std::f64::consts::TAU / HEADINGS as f64;
            let point = self.goal - Vector2::new(psi.cos(), psi.sin()) * (2.0 * p.max_step_length);
            let key = PivotKey { obstacle: o as u32, side: 4, corner: idx as u8, target: target.id };
            let Some(a) = self.reach_best(from, point, target, hist, depth, key) else { continue };
            let a_hist = self.nodes[a].hist;
            let a_stance = self.nodes[a].stance;
            let verdict = self.evaluate(&a_stance, *target);
            self.handle(a, *target, a_hist, bound, depth + 1, verdict);
        }
    }

    /// Convex hull of an obstacle (drops a reflex corner), counter-clockwise.
    fn hull(&self, o: usize) -> ([Point2<f64>; 4], usize) {
        let c = self.world.obstacles()[o].corners;
        let mut out = [Point2::origin(); 4];
        let mut n = 0;
        for i in 0..4 {
            let prev = c[(i + 3) % 4];
            let next = c[(i + 1) % 4];
            if cross(&(c[i] - prev), &(next - c[i])) > 0.0 {
                out[n] = c[i];
                n += 1;
            }
        }
        (out, n)
    }

    /// Pivot points for dodging obstacle `o` on `side` (section 5.3, Fig. 8): the first near
    /// the corner that is extreme on that side as seen from `here`, the next near its
    /// neighbour on the far side, and so on around the obstacle. Each lies where the line from
    /// the previous point touches a circle of radius `d` around its corner — `d` out along the
    /// extended side, as in Fig. 8 — so the gallery leading to it clears the corner. `d` is
    /// half the diagonal of the double-support polygon (the arms' for type 3) plus the
    /// clearance, grown where the spot leaves no room to turn or the way there grazes the
    /// obstacle.
    fn pivots(
        &self,
        here: &Pose2,
        o: usize,
        side: Side,
        target: &Point2<f64>,
        roomy: bool,
    ) -> Option<([Point2<f64>; 4], usize)> {
        let (hull, n) = self.hull(o);
        if n < 3 {
            return None;
        }
        let c = here.position();
        let to = target - c;
        let e = if to.norm() > 1e-9 { to.normalize() } else { here.forward() };
        let angle = |v: &Point2<f64>| {
            let d = v - c;
            cross(&e, &d).atan2(e.dot(&d))
        };
        let mut k = 0;
        for i in 1..n {
            let better = match side {
                Side::Right => angle(&hull[i]) < angle(&hull[k]),
                Side::Left => angle(&hull[i]) > angle(&hull[k]),
            };
            if better {
                k = i;
            }
        }
        let along = |i: usize| (hull[i] - c).dot(&e);
        let step = if along((k + 1) % n) >= along((k + n - 1) % n) { 1 } else { n - 1 };
        let tall = self.world.obstacle_type(o) == ObstacleType::Tall;
        let d0 = if tall { self.p.arm_half_diagonal() } else { self.p.support_half_diagonal() } + self.opts.clearance;
        let half_width = if tall { self.p.arm_span / 2.0 } else { (self.p.stance_width + self.p.foot_width) / 2.0 };
        let sign = match side {
            Side::Right => -1.0,
            Side::Left => 1.0,
        };
        let obstacle = &self.world.obstacles()[o].corners;
        let mut chain = [Point2::origin(); 4];
        let mut from = c;
        let mut dir = hull[k] - c;
        for (j, slot) in chain.iter_mut().enumerate().take(n - 1) {
            let v = hull[(k + j * step) % n];
            if j > 0 {
                dir = v - hull[(k + (j - 1) * step) % n];
            }
            let mut rho = d0;
            let mut chosen = None;
            while rho <= if roomy { 3.0 } else { 1.0 } * d0 {
                let q = tangent_point(&from, &v, rho, sign, &dir);
                chosen.get_or_insert(q);
                if self.room_to_turn(&q) && segment_outline_distance(&from, &q, obstacle) >= half_width {
                    chosen = Some(q);
                    break;
                }
                rho += 0.02;
            }
            *slot = chosen.unwrap_or(v);
            from = *slot;
        }
        Some((chain, n - 1))
    }

    /// Turns toward `target` with the given technique, pushing the turning steps into
    /// `scratch`. Returns the line of motion, built from the stance after the turn so that both
    /// feet lie exactly on it, and the foot that should step first.
    fn turn_towards(&mut self, st: &mut Stance, target: &Point2<f64>, turn: Turn) -> Result<(Line, Foot), LegFail> {
        let p = self.p;
        let r = p.turning_radius();
        let (first, heading) = steps::choose_turn(st, target, &p, self.opts.goal_tolerance)?;
        let Some(first) = first else {
            // Already facing the target: one way only.
            if turn != Turn::Extended {
                return Err(LegFail::NotApplicable);
            }
            return Ok((line_through(st, target), Foot::Left));
        };
        match turn {
            Turn::Drift => Err(LegFail::NotApplicable),
            Turn::Extended => {
                let delta = wrap_angle(heading - st.foot(first).theta);
                let line = Line::new(*target, heading);
                let u0 = line.u(&st.foot(first));
                let s_e = p.extended_step_length.min(-u0);
                if delta.signum() != first.side() || s_e < 0.5 * p.extended_step_length {
                    return Err(LegFail::NotApplicable);
                }
                // Up to two twists: two on-walk steps, each foot twisting half the turn. The
                // second lands beside-ahead of the first, on a line through the target (the
                // tangent from where it lands); the next straight step brings the first onto it.
                if delta.abs() > p.max_twist && delta.abs() <= 2.0 * p.max_twist {
                    let f = st.foot(first);
                    let mid = wrap_angle(f.theta + delta / 2.0);
                    let lead = Pose2::new(f.x + s_e * mid.cos(), f.y + s_e * mid.sin(), mid);
                    let beside = lead.compose(&Pose2::new(s_e, first.other().side() * p.stance_width, 0.0));
                    let other = st.foot(first.other());
                    if let Some(h) = steps::tangent_heading(&beside.position(), first.other(), target, r) {
                        let follow = Pose2::new(beside.x, beside.y, h);
                        let line = Line::new(*target, h);
                        // The walk then moves the first foot onto the line: a full step, a
                        // shortened one, or a closing one beside the second.
                        let u = line.u(&follow);
                        let nexts = [u + p.max_step_length, 0.0f64.clamp(u, u + p.max_step_length), u]
                            .map(|v| line.foot_at(first, v, r));
                        if wrap_angle(h - mid).abs() <= p.max_twist
                            && line.u(&lead) < u - EPS
                            && self.model.is_usable_step(false, first.other(), &other.relative(&lead))
                            && self.model.is_usable_step(false, first, &lead.relative(&follow))
                            && nexts
                                .iter()
                                .all(|n| self.model.is_usable_step(false, first.other(), &follow.relative(n)))
                        {
                            steps::push(&mut self.scratch, st, first, lead, StepKind::Extended, p.normal_swing_height);
                            steps::push(
                                &mut self.scratch,
                                st,
                                first.other(),
                                follow,
                                StepKind::Extended,
                                p.normal_swing_height,
                            );
                            return Ok((line, first));
                        }
                    }
                }
                // Turn beyond one twist about the foot first; the last twist goes on-walk.
                if delta.abs() > p.max_twist {
                    let part = wrap_angle(heading - delta.signum() * p.max_twist);
                    steps::pivot_turn(&mut self.scratch, st, first, part, &p);
                }
                let other = st.foot(first.other());
                let landing = line.foot_at(first, u0 + s_e, r);
                if !self.model.is_usable_step(false, first.other(), &other.relative(&landing)) {
                    return Err(LegFail::NotApplicable);
                }
                steps::push(&mut self.scratch, st, first, landing, StepKind::Extended, p.normal_swing_height);
                Ok((line, first.other()))
            }
            Turn::Pivot(use_first) => {
                let pivot = if use_first { first } else { first.other() };
                let h = if use_first {
                    heading
                } else {
                    steps::tangent_heading(&st.foot(pivot).position(), pivot, target, r)
                        .ok_or(LegFail::TargetTooClose)?
                };
                steps::pivot_turn(&mut self.scratch, st, pivot, h, &p);
                Ok((line_through(st, target), pivot))
            }
            Turn::InPlace => {
                // The in-place turn drifts the body by millimetres; aim from where it ends up.
                let mut aim = st.body();
                for _ in 0..3 {
                    let mut trial = *st;
                    let mark = self.scratch.len();
                    let h = bearing(&aim.position(), target);
                    steps::turn_in_place(&mut self.scratch, &mut trial, h, &p);
                    self.scratch.truncate(mark);
                    aim = trial.body();
                }
                let h = bearing(&aim.position(), target);
                steps::turn_in_place(&mut self.scratch, st, h, &p);
                Ok((line_through(st, target), Foot::Left))
            }
        }
    }

    /// True when a robot standing at `q` can turn on the spot: no obstacle within the feet's
    /// turning radius, no type-3 obstacle within the arms'.
    fn room_to_turn(&self, q: &Point2<f64>) -> bool {
        let feet = self.p.support_half_diagonal() + self.opts.clearance;
        let arms = self.p.arm_half_diagonal() + self.opts.clearance;
        let reach = feet.max(arms);
        let lo = Point2::new(q.x - reach, q.y - reach);
        let hi = Point2::new(q.x + reach, q.y + reach);
        let mut clear = true;
        self.world.for_each_in_box(&lo, &hi, |i| {
            let limit = if self.world.obstacle_type(i) == ObstacleType::Tall { arms } else { feet };
            if clear && distance_to_outline(q, &self.world.obstacles()[i].corners) < limit {
                clear = false;
            }
        });
        clear
    }

    /// Ends the search instead of generating a leg of `planned` footsteps that the node budget
    /// cannot hold (a goal kilometres away), rather than filling memory with them.
    fn reserve(&mut self, planned: f64) -> Result<(), LegFail> {
        if self.budget.reserve(self.generated, planned) { Ok(()) } else { Err(LegFail::NotApplicable) }
    }

    /// At the goal, turns in place to its heading, if it has one.
    fn face_goal_heading(&mut self, st: &mut Stance) -> Result<(), LegFail> {
        if let Some(theta) = self.goal_theta {
            steps::turn_in_place(&mut self.scratch, st, theta, &self.p);
            if (st.body().position() - self.goal).norm() > self.opts.goal_tolerance {
                return Err(LegFail::GoalDrift);
            }
        }
        Ok(())
    }

    /// The leg as a side-stepping walk, when the target is off the heading by less than a
    /// twist and side-stepping costs no more than turning would.
    fn drift_leg(&mut self, stance: &Stance, target: Target) -> Result<Leg, LegFail> {
        let p = self.p;
        let (turn, _) = steps::choose_turn(stance, &target.point, &p, self.opts.goal_tolerance)?;
        let body = stance.body();
        let d = target.point - body.position();
        let dist = d.norm();
        let bearing = d.y.atan2(d.x);
        if turn.is_none() || wrap_angle(bearing - body.theta).abs() > p.max_twist {
            return Err(LegFail::NotApplicable);
        }
        let from = Pose2::new(body.x, body.y, bearing);
        let to = Pose2::new(target.point.x, target.point.y, bearing);
        // Only a clear side-step is taken (see `evaluate`): a hit ends it here.
        if self.world.mesh_first_hit(&from, &to, self.opts.mesh_lines).is_some() {
            return Err(LegFail::NotApplicable);
        }
        let hit = None;
        let stop_at = f64::INFINITY;
        self.reserve(dist / p.max_step_length * 2.0 + 4.0)?;
        // Turning on-walk costs an extended step's premium on a walk of ⌈dist/step⌉ + 1 steps.
        let max_steps = (dist / p.max_step_length).ceil() as usize + 3;
        let mut st = *stance;
        let model = self.model;
        let usable = |support: Foot, rel: &Pose2| model.is_usable_step(false, support, rel);
        if !steps::drift_walk(&mut self.scratch, &mut st, &target.point, &p, usable, stop_at, max_steps) {
            return Err(LegFail::NotApplicable);
        }
        if hit.is_none() && target.is_goal {
            self.face_goal_heading(&mut st)?;
        }
        Ok(Leg { from, turned: 0, hit })
    }

    /// Generates the leg into `scratch` with turning technique `turn`: face `target`, walk
    /// there, and at the goal turn to its heading. Returns the body poses bounding the
    /// collision gallery and how many of the steps belong to the initial turn.
    fn build_leg(&mut self, stance: &Stance, target: Target, turn: Turn) -> Result<Leg, LegFail> {
        if turn == Turn::Drift {
            return self.drift_leg(stance, target);
        }
        let p = self.p;
        let mut st = *stance;
        let (line, prefer) = self.turn_towards(&mut st, &target.point, turn)?;
        let turned = self.scratch.len();
        let u_start = line.u(&st.left).min(line.u(&st.right)).min(0.0);
        let from = line.body_at(u_start);
        let to = line.body_at(0.0);
        let moving = (to.position() - from.position()).norm() > EPS;
        let hit = if moving { self.world.mesh_first_hit(&from, &to, self.opts.mesh_lines) } else { None };
        // A blocked leg is only checked up to a sole's length past the hit: generate no more.
        let stop_at = hit.map_or(f64::INFINITY, |h| u_start - p.foot_length / 2.0 + h.distance + p.foot_length);
        self.reserve((stop_at.min(0.0) - u_start) / p.max_step_length + 4.0)?;
        let early = if target.is_goal { 0.0 } else { self.early_close * p.max_step_length };
        steps::walk_until(&mut self.scratch, &mut st, &line, 0.0, prefer, &p, steps::WalkEnds { stop_at, early });
        if hit.is_none() && target.is_goal {
            self.face_goal_heading(&mut st)?;
        }
        Ok(Leg { from, turned, hit })
    }

    /// The nearest obstacle hindering the leg in `scratch`: the mesh's nearest hit, unless a
    /// footstep check (soles, swing sweeps, arms) fails earlier along the leg. Also returns the
    /// index of the failing footstep (`usize::MAX` for a mesh hit).
    fn first_hindrance(&self, stance: &Stance, leg: &Leg) -> (Verdict, usize) {
        let from = leg.from;
        let rear = from.position() - from.forward() * (self.p.foot_length / 2.0);
        let limit = leg.hit.map_or(f64::INFINITY, |h| h.distance + self.p.foot_length);
        let e = from.forward();
        match self.verify(stance, 0, self.scratch.len(), None, |s| (s.pose.position() - rear).dot(&e) <= limit) {
            (Verdict::Clear, _) => (leg.hit.map_or(Verdict::Clear, |h| Verdict::Blocked(h.obstacle)), usize::MAX),
            v => v,
        }
    }

    /// Checks `scratch[lo..hi]` from `stance`: soles on the floor, swing sweeps clear (enhanced
    /// steps may pass over `allowed`), soles apart, arms clear of type-3 obstacles. Stops at the
    /// first step for which `keep_going` is false.
    fn verify(
        &self,
        stance: &Stance,
        lo: usize,
        hi: usize,
        allowed: Option<usize>,
        keep_going: impl Fn(&Footstep) -> bool,
    ) -> (Verdict, usize) {
        // The berth is kept by pivots and the mesh: soles unpadded, covered by the sweep; the
        // legs are built from usable placements; only the obstacle stepped over may be crossed.
        let rules = StepRules {
            sole_margin: None,
            pass_over: allowed.map_or(PassOver::Nothing, PassOver::Obstacle),
            check_area: false,
            lift: self.p.enhanced_swing_height,
        };
        let mut st = *stance;
        for (k, s) in self.scratch[lo..hi].iter().enumerate() {
            if !keep_going(s) {
                break;
            }
            let posture = if s.kind == StepKind::Enhanced { SwingPosture::Enhanced } else { SwingPosture::Normal };
            if let Err(v) = check_footstep(self.world, self.model, &st, s.foot, &s.pose, None, posture, &rules) {
                let verdict = v.obstacle().map_or(Verdict::Infeasible, Verdict::Blocked);
                return (verdict, lo + k);
            }
            st.set(s.foot, s.pose);
        }
        (Verdict::Clear, usize::MAX)
    }

    /// Entry and exit coordinates of obstacle `o` along the strip a sole sweeps on `line`.
    fn strip_extent(&self, o: usize, line: &Line, foot: Foot) -> Option<(f64, f64)> {
        let obs = &self.world.obstacles()[o];
        let r = self.p.turning_radius();
        let e = line.dir();
        let n = line.left();
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        // Clip each of five lines across the sole's width against the obstacle's triangles.
        for k in 0..5 {
            let off = foot.side() * r + (k as f64 / 4.0 - 0.5) * self.p.foot_width;
            let base = line.target + n * off;
            for tri in obs.triangles() {
                let mut t0 = f64::NEG_INFINITY;
                let mut t1 = f64::INFINITY;
                let mut empty = false;
                for i in 0..3 {
                    let a = tri[i];
                    let b = tri[(i + 1) % 3];
                    let edge = b - a;
                    let sgn = if cross(&(tri[1] - tri[0]), &(tri[2] - tri[0])) >= 0.0 { 1.0 } else { -1.0 };
                    // Inside when sgn * cross(edge, x - a) >= 0, with x = base + e t.
                    let c0 = sgn * cross(&edge, &(base - a));
                    let c1 = sgn * cross(&edge, &e);
                    if c1.abs() < 1e-15 {
                        if c0 < 0.0 {
                            empty = true;
                        }
                    } else if c1 > 0.0 {
                        t0 = t0.max(-c0 / c1);
                    } else {
                        t1 = t1.min(-c0 / c1);
                    }
                }
                if !empty && t0 < t1 {
                    lo = lo.min(t0);
                    hi = hi.max(t1);
                }
            }
        }
        (lo < hi).then_some((lo, hi))
    }

    /// Section 4.3 / 5.3 / Fig. 6: stop one step short, put the lead foot forward, cross with
    /// enhanced steps, the crossing foot turned perpendicular to the far side.
    fn step_over(&mut self, from: NodeId, o: usize, target: &Target, hist: Option<NodeId>) -> Option<NodeId> {
        let p = self.p;
        let obs = self.world.obstacles()[o];
        if self.world.obstacle_type(o) != ObstacleType::StepOver || obs.height >= p.enhanced_swing_height {
            return None;
        }
        let stance = self.nodes[from].stance;
        self.legs += 1;
        self.scratch.clear();
        let mut st = stance;
        let (pivot, heading) = steps::choose_turn(&st, &target.point, &p, self.opts.goal_tolerance).ok()?;
        if let Some(pv) = pivot {
            steps::pivot_turn(&mut self.scratch, &mut st, pv, heading, &p);
        }
        let turned = self.scratch.len();
        let after_turn = st;
        let line = Line::new(target.point, heading);
        let e = line.dir();
        // Far side: the hull edge facing most along the line of motion.
        let (hull, n) = self.hull(o);
        let mut far_normal = e;
        let mut best = f64::NEG_INFINITY;
        let mut far_point = hull[0];
        for i in 0..n {
            let a = hull[i];
            let b = hull[(i + 1) % n];
            let d = b - a;
            let out = Vector2::new(d.y, -d.x).normalize();
            if out.dot(&e) > best {
                best = out.dot(&e);
                far_normal = out;
                far_point = a;
            }
        }
        let tilt = wrap_angle(far_normal.y.atan2(far_normal.x) - heading);
        let cross_heading = if tilt.abs() <= p.max_twist { wrap_angle(heading + tilt) } else { heading };
        let cross_dir = Vector2::new(cross_heading.cos(), cross_heading.sin());
        let (wlo, whi) = obs.extent_along(&cross_dir);
        if whi - wlo > p.step_over_width {
            return None;
        }
        let extents = [self.strip_extent(o, &line, Foot::Left), self.strip_extent(o, &line, Foot::Right)];
        let any = extents.iter().flatten().copied().reduce(|a, b| (a.0.min(b.0), a.1.max(b.1)))?;
        let ext = |f: Foot| extents[if f == Foot::Left { 0 } else { 1 }].unwrap_or(any);
        // The chapter leads with the foot on the side where the obstacle is farther.
        let first = if ext(Foot::Left).0 >= ext(Foot::Right).0 { Foot::Left } else { Foot::Right };
        let r = p.turning_radius();
        let half = p.foot_length / 2.0;
        // The obstacle is centred in the enhanced gap: what the gap leaves over is the margin.
        let c = self.opts.clearance.min((p.step_over_width - (whi - wlo)) / 2.0).max(0.0);
        for lead in [first, first.other()] {
            self.scratch.truncate(turned);
            st = after_turn;
            let crossing = lead.other();
            let u0 = line.u(&st.left).max(line.u(&st.right));
            let u_lead = ext(lead).0 - c - half;
            if u_lead < u0 - 1e-9 {
                continue;
            }
            let u_stop = (u_lead - p.max_step_length).max(u0);
            steps::walk(&mut self.scratch, &mut st, &line, u_stop, lead, &p);
            let lead_pose = line.foot_at(lead, u_lead, r);
            steps::push(&mut self.scratch, &mut st, lead, lead_pose, StepKind::Straight, p.normal_swing_height);
            // Crossing foot: on its own line, its back edge parallel to and clear of the far side.
            let base = line.foot_at(crossing, 0.0, r).position();
            let cross_pose = if cross_heading != heading {
                let denom = e.dot(&cross_dir);
                if denom <= 1e-6 {
                    continue;
                }
                let u = (half + c - (base - far_point).dot(&cross_dir)) / denom;
                let q = base + e * u;
                Pose2::new(q.x, q.y, cross_heading)
            } else {
                line.foot_at(crossing, ext(crossing).1 + c + half, r)
            };
            if !self.model.is_usable_step(true, lead, &lead_pose.relative(&cross_pose)) {
                continue;
            }
            steps::push(&mut self.scratch, &mut st, crossing, cross_pose, StepKind::Enhanced, p.enhanced_swing_height);
            let follow_rel = Pose2::new(0.0, lead.side() * p.stance_width, 0.0);
            if !self.model.is_usable_step(true, crossing, &follow_rel) {
                continue;
            }
            let follow = cross_pose.compose(&follow_rel);
            steps::push(&mut self.scratch, &mut st, lead, follow, StepKind::Enhanced, p.enhanced_swing_height);
            // Standing just past the far side there may be no room to turn toward the next
            // target without sweeping back over the obstacle: walk on until there is.
            let body = st.body();
            if !self.room_to_turn(&body.position()) {
                let gap = distance_to_outline(&body.position(), &obs.corners);
                let needed = p.support_half_diagonal() + self.opts.clearance - gap + 0.01;
                let away = Line::new(body.position() + body.forward() * needed, body.theta);
                steps::walk(&mut self.scratch, &mut st, &away, 0.0, crossing, &p);
            }
            self.generated += self.scratch.len();
            if self.verify(&stance, 0, self.scratch.len(), Some(o), |_| true).0 != Verdict::Clear {
                continue;
            }
            return Some(self.add_node(from, hist));
        }
        None
    }

    /// Node ids from the root to `id`.
    fn chain(&self, id: NodeId) -> Vec<NodeId> {
        self.nodes.path_from_root(id)
    }

    /// Walks the best path again as a person who can see past a corner would: from each of
    /// its waypoints, straight for any later waypoint in clear view, keeping the cheapest way
    /// to every waypoint (a shortest path over the waypoints, the tree's own legs included).
    /// Returns the footsteps, cost and waypoints when that is cheaper, else `None`.
    fn shortcut(&mut self, best: NodeId) -> Option<(Vec<Footstep>, u32, Vec<[f64; 2]>)> {
        /// One way to stand at a waypoint other than the tree's own: where, at what cost, and
        /// how — the tree's path up to waypoint `left`, then `steps` through `waypoints`.
        struct Way {
            stance: Stance,
            cost: u32,
            left: usize,
            steps: Vec<Footstep>,
            waypoints: Vec<[f64; 2]>,
        }
        let ids = self.chain(best);
        let k = ids.len();
        let body = |st: &Stance| {
            let b = st.body();
            [b.x, b.y]
        };
        // Per waypoint: the tree's own arrival (node `ids[i]`, whose next leg may be a
        // step-over only the tree can replay) and the cheapest arrival by any other way.
        let mut other: Vec<Option<Way>> = (0..k).map(|_| None).collect();
        for i in 0..k - 1 {
            // The time budget covers the whole call: past it, the tree's own path stands.
            if self.budget.past_deadline() {
                return None;
            }
            // The tree's arrival at `i` may head for any waypoint after `i + 1` (its own next
            // leg is the tree's); another arrival may head for any later waypoint.
            let node = self.nodes[ids[i]];
            let sources = [
                Some((node.stance, node.cost, i + 2, false)),
                other[i].as_ref().map(|w| (w.stance, w.cost, i + 1, true)),
            ];
            for (stance, cost, first, via_other) in sources.into_iter().flatten() {
                for j in first..k.min(i + 1 + SHORTCUT_WINDOW) {
                    let goal = j == k - 1;
                    let point = if goal { self.goal } else { self.nodes[ids[j]].stance.body().position() };
                    if self.evaluate(&stance, Target { point, is_goal: goal, id: 0, rest: 0.0 }) != Verdict::Clear {
                        continue;
                    }
                    let mut st = stance;
                    let mut c = cost;
                    for f in &self.scratch {
                        st.set(f.foot, f.pose);
                        c += f.cost;
                    }
                    let better = other[j].as_ref().is_none_or(|o| c < o.cost) && c < self.nodes[ids[j]].cost;
                    if better {
                        let (left, mut steps, mut waypoints) = match other[i].as_ref().filter(|_| via_other) {
                            Some(w) => (w.left, w.steps.clone(), w.waypoints.clone()),
                            None => (i, Vec::new(), Vec::new()),
                        };
                        steps.extend_from_slice(&self.scratch);
                        waypoints.push(body(&st));
                        other[j] = Some(Way { stance: st, cost: c, left, steps, waypoints });
                    }
                }
            }
            // Another arrival no cheaper than the tree's own is of no use.
            if other[i + 1].as_ref().is_some_and(|o| o.cost >= self.nodes[ids[i + 1]].cost) {
                other[i + 1] = None;
            }
        }
        let done = other[k - 1].take()?;
        // The tree's path up to where the way left it, then the way.
        let mut steps = Vec::new();
        let mut waypoints = Vec::new();
        for &id in &ids[..=done.left] {
            let n = self.nodes[id];
            steps.extend_from_slice(&self.steps[n.steps_start as usize..n.steps_end as usize]);
            waypoints.push(body(&n.stance));
        }
        steps.extend(done.steps);
        waypoints.extend(done.waypoints);
        (done.cost < self.nodes[best].cost).then_some((steps, done.cost, waypoints))
    }

    fn finish(self, scene: &Scene, start: Stance, shortcut: Option<(Vec<Footstep>, u32, Vec<[f64; 2]>)>) -> Plan {
        let mut plan = PlanBuilder::new("humanlike", &self.p);
        let stats = PlanStats {
            nodes: self.earlier_steps + self.steps.len(),
            expanded: self.legs,
            paths: self.complete.len(),
            mesh_lines: self.opts.mesh_lines,
            planning_time_ms: 0.0,
        };
        for &c in self.complete.iter().take(MAX_REPORTED_PATHS) {
            let mut waypoints = vec![[scene.start.x, scene.start.y]];
            for id in self.chain(c).into_iter().skip(1) {
                let b = self.nodes[id].stance.body();
                waypoints.push([b.x, b.y]);
            }
            plan.paths_mut().push(AlternativePath { cost: self.nodes[c].cost, best: Some(c) == self.best, waypoints });
        }
        if let Some(b) = self.best {
            let footsteps = plan.found(&start, self.nodes[b].cost);
            match shortcut {
                Some((steps, cost, waypoints)) => {
                    footsteps.extend(steps);
                    plan.set_cost(cost);
                    if let Some(best) = plan.paths_mut().iter_mut().find(|a| a.best) {
                        best.cost = cost;
                        best.waypoints = waypoints;
                    }
                }
                None => {
                    for id in self.chain(b) {
                        let n = self.nodes[id];
                        footsteps.extend_from_slice(&self.steps[n.steps_start as usize..n.steps_end as usize]);
                    }
                }
            }
        }
        plan.finish(&self.budget, stats)
    }
}
