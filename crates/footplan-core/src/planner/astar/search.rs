//! The anytime A* (ARA*-style) or greedy best-first search over the lattice of stance-foot
//! states: the passes of falling ε, the open list, the state table, expansion by the footstep
//! set, the exact two-step end, the plan.
//!
//! Over 400 lines because the passes, the expansion that feeds them, the exact end that
//! keeps the heuristic admissible (`try_closing`) and what the free-floor table is built
//! from (`free_spec`, which must mirror `try_closing` and the set exactly) read best
//! together; the heuristic is in `heuristic` and `freespace`, the state types and the
//! movement bounds in `state`.
//!
//! Integer costs: every plan costs a whole number of units and every key g + h is an
//! admissible lower bound, so once the smallest key exceeds the incumbent's cost less one
//! the incumbent is optimal (`beats`); the ε = 1 pass ends there, and a successor that cannot
//! beat the incumbent is dropped before its collision query.
//!
//! The free-floor table (`freespace`, or `headed` for a goal with a heading, `head_spec`) is
//! built before the first pass, within half the time left. Under a short time limit (`COARSE_FIRST_MS`), unless an earlier search left the
//! fine table in the cache, the first pass runs on a coarse table instead, and the fine one
//! is built at the end of that pass, replacing it if complete (the re-keyed states keep the
//! larger h; both are lower bounds). A set step on clear floor
//! (`clear`) skips its collision query, whose answer is known.
//!
//! Anytime (Likhachev, Gordon & Thrun, "ARA*", 2003): a pass orders the open list by
//! g + ε·h and ends once the best complete plan costs no more than the smallest key, so its
//! cost is at most ε × the optimum. A state improved after it was closed in the pass goes to
//! an "inconsistent" list instead of being re-expanded; the next pass, with a smaller ε,
//! starts from the open and inconsistent states re-keyed, reusing every g found so far. At
//! ε = 1 a state improved after closing is reopened at once (the route heuristic need not be
//! consistent), so the pass is A* and its end proves the optimum.

use nalgebra::Point2;

use crate::collision::CollisionWorld;
use crate::footstep::{
    EPS, Footstep, PassOver, Plan, PlanStats, Stance, StepKind, StepModel, StepRules, SwingPosture, check_footstep,
    step_kind,
};
use crate::geometry::{Foot, Pose2, convex_overlap, sole_corners, wrap_angle};
use crate::planner::astar::clear::ClearGrid;
use crate::planner::astar::freespace::{FreeTable, FreeTableSpec};
use crate::planner::astar::headed::{HeadTable, HeadTableSpec};
use crate::planner::astar::heuristic::Heuristic;
use crate::planner::astar::queue::OpenList;
use crate::planner::astar::set::mirror;
use crate::planner::astar::state::{Cell, Node, Open, State, Table, amortised_rate, max_displacement};
use crate::planner::astar::{AStarHeuristic, AStarOptions, FootstepSet};
use crate::robot::WalkingParams;
use crate::scene::Scene;
use crate::search::{Arena, Budget, Exhausted, NodeId, PlanBuilder};

/// Check the clock every this many expansions.
const CLOCK_EVERY: usize = 64;

/// Slack of the integer-cost tests (`Search::beats`) against rounding in the heuristic.
const INTEGER_SLACK: f64 = 1e-6;

/// Successors whose table cells are looked up together (see `Search::expand`).
const BATCH: usize = 16;
/// A time limit up to this (milliseconds) has the search start on a coarse free-floor table
/// (`COARSE_CELLS` lattice cells a side: 1/49 of the cells, room20's 450 ms build done in
/// 10 ms) and build the fine one at the end of the first pass: a fine table cut short at half
/// of 50 ms is weak wherever the search has not yet been (room20: no first plan in 50 ms).
const COARSE_FIRST_MS: f64 = 1_000.0;
/// Cell of the coarse free-floor table, in lattice cells.
const COARSE_CELLS: f64 = 7.0;
/// Largest radius of the free-floor table, metres: 2,000 cells across at the default 1 cm
/// lattice (4 MB), built in well under a second; a scene's extent alone (a 1,000 km outline,
/// once) must not size it.
const MAX_TABLE_HALF: f64 = 10.0;
/// Cell (metres) and heading bins of the heading table (`headed`), and of its coarse first
/// version: 6 cm and 64 bins build in about 0.4 s, 15 cm and 32 bins in about 20 ms.
const HEAD_CELL: f64 = 0.06;
const HEAD_BINS: usize = 64;
const HEAD_COARSE_CELL: f64 = 0.20;
const HEAD_COARSE_BINS: usize = 32;
/// Radius of the heading table, metres, the same for every scene so that one cached table
/// serves every room (beyond it, its distance bound `outside` and the route's stand in).
const HEAD_HALF: f64 = 3.0;

/// Runs the search with `set` and returns the plan (`opts` validated).
pub(super) fn run(scene: &Scene, model: &dyn StepModel, opts: &AStarOptions, set: &FootstepSet) -> Plan {
    let mut budget = Budget::new(opts.max_nodes, opts.timeout_ms);
    let p = *model.params();
    let Some(world) = CollisionWorld::build_until(scene, &p, || budget.check(0, true)) else {
        return PlanBuilder::stopped_indexing(opts.mode.name(), &p, &budget, scene.obstacles.len());
    };
    run_in(scene, &world, model, opts, set, budget)
}

/// [`run`] in a world already built (the human-like chain's), on `budget`.
pub(super) fn run_in(
    scene: &Scene,
    world: &CollisionWorld,
    model: &dyn StepModel,
    opts: &AStarOptions,
    set: &FootstepSet,
    budget: Budget,
) -> Plan {
    let greedy = opts.mode == super::AStarMode::Greedy;
    let mut search = Search::new(scene, model, opts, greedy, set, world, budget);
    search.run();
    search.finish(scene)
}
/// `v.round()` (halves away from zero) for |v| < 2⁶², as an integer, without the libm call
/// (`round` was 2 % of a search): `v − trunc(v)` is exact, so the result is bitwise
/// `v.round() as i64` (`tests::round_half_away_is_round`).
fn round_half_away(v: f64) -> i64 {
    let t = v as i64;
    let frac = v - t as f64;
    if frac >= 0.5 {
        t + 1
    } else if frac <= -0.5 {
        t - 1
    } else {
        t
    }
}

/// Farthest the body centre can be from the support foot: half the farthest the swing foot
/// can stand from it (after a set step `moves`, or at a root `swing_at_start`), at least half
/// the stance width.
fn body_reach(moves: &[(Pose2, bool)], swing_at_start: &[Pose2], w: f64) -> f64 {
    moves.iter().map(|(a, _)| a.x.hypot(a.y)).chain(swing_at_start.iter().map(|q| q.x.hypot(q.y))).fold(w, f64::max)
        / 2.0
}

/// The farthest the close's first step may land from the stance foot (its necessary test,
/// before the model is asked; the free-floor table relies on it).
fn close_reach(p: &WalkingParams) -> f64 {
    p.max_step_length.max(p.enhanced_reach) + p.stance_width + p.lateral_range
}

struct Search<'a> {
    world: &'a CollisionWorld,
    model: &'a dyn StepModel,
    p: WalkingParams,
    opts: &'a AStarOptions,
    greedy: bool,
    goal: Point2<f64>,
    goal_theta: Option<f64>,
    /// The stance the plan starts from ([`Stance::start_of`]).
    start_stance: Stance,
    /// The foot the scene asks to lift first.
    first_swing: Option<Foot>,
    /// Usable placements per stance foot (index 0 = left stance, 1 = right stance).
    /// Per stance foot: the set's placements and whether each may only be used to step over a
    /// type-1 obstacle (a high step outside the normal area).
    moves: [Vec<(Pose2, bool)>; 2],
    /// Per placement of `moves`: its sole stays clear of the stance sole by more than any
    /// rounding, so on clear floor the step needs no query at all (`clear_step`).
    apart: [Vec<bool>; 2],
    /// Which boxes of the region meet no obstacle (`clear`).
    clear: ClearGrid,
    /// Radii about the landing foot, the lifted foot and the body that hold the padded sole,
    /// the bare sole and the arms whatever their headings.
    radii: (f64, f64, f64),
    /// Largest body-centre displacement of one step (see `heuristic`).
    max_disp: f64,
    /// Largest body-heading change of one step, radians (see `heuristic`).
    max_turn: f64,
    /// 1, or 0 to turn A* into Dijkstra's search (unit tests of optimality).
    h_scale: f64,
    heur: Heuristic,
    /// ε of the current pass.
    eps: f64,
    /// The bound proven by the last completed pass.
    eps_done: Option<f64>,
    /// The free-floor table in use is the coarse one (`COARSE_FIRST_MS`); the fine one is
    /// still to be tried.
    fine_pending: bool,
    /// The answer is proven (the optimum, or no plan in the lattice).
    proven: bool,
    /// States improved after they were closed in the current pass (ARA*'s INCONS).
    incons: Vec<NodeId>,
    /// Each completed pass: its ε and the best plan's cost then (a few entries; tests).
    passes: Vec<(f64, Option<u32>)>,
    /// Lattice region: stance-foot positions outside it are never generated.
    lo: Point2<f64>,
    hi: Point2<f64>,
    nodes: Arena<Node>,
    /// Closing steps of terminal nodes (at most two each).
    closings: Vec<([Footstep; 2], u8)>,
    open: OpenList,
    table: Table,
    expanded: usize,
    /// States improved after they were closed (reopened at ε = 1, deferred above).
    reopened: usize,
    /// Number of the current pass (nodes record the pass that closed them).
    pass: u16,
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
        let apart = moves.clone().map(|m| {
            m.iter()
                .map(|(q, _)| !convex_overlap(&sole_corners(q, p.foot_length, p.foot_width), &origin, -1e-6))
                .collect()
        });
        // A hair more than the half-diagonals, against rounding in the corners.
        let pad = |r: f64| r * (1.0 + 1e-9) + 1e-9;
        let c = opts.clearance;
        let radii = (
            pad((p.foot_length / 2.0 + c).hypot(p.foot_width / 2.0 + c)),
            pad((p.foot_length / 2.0).hypot(p.foot_width / 2.0)),
            pad((p.foot_length / 2.0).hypot(p.arm_span / 2.0)),
        );
        let (max_disp, max_turn) = max_displacement(&moves, p.stance_width);
        let heur = Heuristic::new(scene, &p, opts, amortised_rate(&moves, p.stance_width), max_turn);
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
        let clear = ClearGrid::new(world, lo, hi);
        Self {
            world,
            model,
            p,
            opts,
            greedy,
            goal: scene.goal.position(),
            goal_theta: scene.goal.theta,
            start_stance: Stance::start_of(scene, p.stance_width),
            first_swing: scene.feet.and_then(|f| f.first_swing),
            moves,
            apart,
            clear,
            radii,
            max_disp,
            max_turn,
            h_scale: 1.0,
            heur,
            eps: if greedy { 1.0 } else { opts.epsilon },
            eps_done: None,
            fine_pending: false,
            proven: false,
            incons: Vec::new(),
            passes: Vec::new(),
            lo,
            hi,
            nodes: Arena::with_capacity(4096),
            closings: Vec::new(),
            open: OpenList::default(),
            table: Table::with_capacity_and_hasher(4096, Default::default()),
            expanded: 0,
            reopened: 0,
            pass: 0,
            budget,
            solution: None,
        }
    }

    /// The heuristic (see [`Heuristic::eval`]), scaled by `h_scale`.
    fn heuristic(&self, st: &Stance, support: Foot, last: StepKind) -> f64 {
        self.h_scale * self.heur.eval(st, support, Some(last))
    }

    fn key(&self, pose: &Pose2, foot: Foot) -> Option<u64> {
        if !(pose.x >= self.lo.x && pose.x <= self.hi.x && pose.y >= self.lo.y && pose.y <= self.hi.y) {
            return None;
        }
        // Inside the region (< 1e6 m + margin from the origin) the indices fit in 28 bits.
        let ix = round_half_away(((pose.x - self.lo.x) / self.opts.position_resolution).max(0.0)) as u64 & 0x0fff_ffff;
        let iy = round_half_away(((pose.y - self.lo.y) / self.opts.position_resolution).max(0.0)) as u64 & 0x0fff_ffff;
        let bins = i64::from(self.opts.heading_bins);
        let ih = round_half_away(wrap_angle(pose.theta) / std::f64::consts::TAU * bins as f64).rem_euclid(bins) as u64;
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
        let start = self.start_stance;
        // Already there: a plan of the two initial feet.
        if self.is_goal_stance(&start) {
            let root = self.nodes.push(Node {
                stance: start,
                support: Foot::Left,
                g: 0,
                h: 0.0,
                parent: None,
                state: State::Terminal,
                kind: StepKind::Initial,
                extra: None,
                closed_in: 0,
            });
            self.solution = Some(root);
            self.eps_done = Some(1.0);
            self.proven = !self.greedy;
            return;
        }
        // The free-floor table first, whatever ε: with the route's admissible margins (half the
        // footprint's depth) the first weighted pass wanders without it (room20: no plan in
        // 100 ms, against 71 at ε ≤ 2.34 with it; the optimum 4.5 s against 4.3 s).
        // The fine table already at hand (cached by an earlier search) costs nothing.
        let coarse = self.opts.timeout_ms.is_some_and(|t| t <= COARSE_FIRST_MS)
            && self.wants_free_table()
            && !self.fine_table_cached();
        self.build_free_table(coarse);
        if self.budget_hit() {
            return;
        }
        // Either foot may swing first (one root per stance foot), unless the scene names it.
        for support in [Foot::Left, Foot::Right] {
            if self.first_swing.is_some_and(|f| f == support) {
                continue;
            }
            let h = self.heuristic(&start, support, StepKind::Initial);
            let idx = self.nodes.push(Node {
                stance: start,
                support,
                g: 0,
                h,
                parent: None,
                state: State::Open,
                kind: StepKind::Initial,
                extra: None,
                closed_in: 0,
            });
            if let Some(k) = self.key(&start.foot(support), support) {
                self.table.insert(k, Cell { idx, g: 0 });
            }
            let f = self.f_of(0, h);
            self.open.push(Open { f, g: 0, idx });
        }
        // Passes of falling ε; each ends with the bound it proves, or a spent budget. At most
        // one pass per ε step plus the final ε = 1 pass.
        let passes = ((self.eps - 1.0) / self.opts.epsilon_step).ceil() as usize + 2;
        for _ in 0..passes {
            if !self.improve() {
                return;
            }
            if self.greedy {
                return;
            }
            self.passes.push((self.eps, self.solution.map(|s| self.nodes[s].g)));
            let lowest = self.lowest_key();
            let Some(best) = self.solution.map(|s| f64::from(self.nodes[s].g)) else {
                if lowest.is_none() {
                    // Nothing left to expand and no plan: none exists in the lattice.
                    self.proven = true;
                    self.eps_done = Some(self.eps);
                    return;
                }
                self.next_pass(self.eps - self.opts.epsilon_step);
                continue;
            };
            // ARA*'s bound: the incumbent against the smallest unweighted key left.
            let bound = lowest.map_or(1.0, |l| if l > 0.0 { (best / l).max(1.0) } else { f64::INFINITY });
            self.eps_done = Some(self.eps.min(bound));
            if self.eps <= 1.0 || bound <= 1.0 || lowest.is_some_and(|l| !self.beats(l)) {
                self.proven = true;
                self.eps_done = Some(1.0);
                return;
            }
            self.next_pass((self.eps - self.opts.epsilon_step).min(bound));
        }
    }

    /// One pass at the current ε: expands until the best plan costs no more than the smallest
    /// key (greedy: until a plan is found) or the open list is empty. False when a budget ran
    /// out.
    fn improve(&mut self) -> bool {
        while let Some(&top) = self.open.peek() {
            // At ε = 1 the keys are admissible lower bounds and plan costs integers: once the
            // smallest key exceeds the incumbent's cost less one, no cheaper plan is left.
            if let Some(sol) = self.solution
                && (self.greedy || f64::from(self.nodes[sol].g) <= top.f || (self.eps <= 1.0 && !self.beats(top.f)))
            {
                return true;
            }
            self.open.pop();
            let idx = top.idx;
            let n = self.nodes[idx];
            if n.state != State::Open {
                continue;
            }
            self.nodes[idx].state = State::Closed;
            self.nodes[idx].closed_in = self.pass;
            self.expanded += 1;
            if self.out_of_budget(true) {
                return false;
            }
            self.try_closing(idx, &n);
            self.expand(idx, &n);
            if self.budget_hit() {
                return false;
            }
        }
        true
    }

    /// True when a plan through a state whose unweighted key (an admissible lower bound on
    /// the cost of any plan through it) is `f` could still cost less than the incumbent:
    /// costs are integers, so it must cost at most the incumbent's less one.
    fn beats(&self, f: f64) -> bool {
        self.solution.is_none_or(|s| f <= f64::from(self.nodes[s].g) - 1.0 + INTEGER_SLACK)
    }

    /// The bound of the plan returned: the last completed pass's, or — when a budget cut a
    /// pass short — the incumbent against the smallest unweighted key left, if smaller.
    fn final_bound(&self) -> Option<f64> {
        if self.proven {
            return self.eps_done;
        }
        let best = f64::from(self.nodes[self.solution?].g);
        let now = self.lowest_key().filter(|l| *l > 0.0).map(|l| (best / l).max(1.0));
        match (self.eps_done, now) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    }

    /// Smallest g + h over the open and inconsistent states (`None` when there are none).
    fn lowest_key(&self) -> Option<f64> {
        let live = |i: &NodeId| self.nodes[*i].state == State::Open;
        let key = |i: &NodeId| f64::from(self.nodes[*i].g) + self.nodes[*i].h;
        self.open.iter().map(|o| &o.idx).chain(self.incons.iter()).filter(|i| live(i)).map(key).reduce(f64::min)
    }

    /// Starts a pass at `eps` (at least 1): the open and inconsistent states re-keyed, every
    /// state table cell open again (ARA* empties CLOSED per pass).
    ///
    /// The first time, the fine free-floor table is built if the search has none or the coarse
    /// one, and the heuristic of every state to re-key raised to it (both bounds are
    /// admissible; the larger is kept).
    fn next_pass(&mut self, eps: f64) {
        self.eps = eps.max(1.0);
        let refresh =
            (!self.heur.has_free() || self.fine_pending) && self.wants_free_table() && self.build_free_table(false);
        let mut entries: Vec<NodeId> = self.open.drain().into_iter().map(|o| o.idx).collect();
        entries.append(&mut self.incons);
        for idx in entries {
            let n = self.nodes[idx];
            if n.state != State::Open {
                continue;
            }
            let h = if refresh { self.heuristic(&n.stance, n.support, n.kind).max(n.h) } else { n.h };
            self.nodes[idx].h = h;
            let f = self.f_of(n.g, h);
            self.open.push(Open { f, g: n.g, idx });
        }
        // Nodes closed so far were closed in an earlier pass: open again for this one.
        self.pass = self.pass.wrapping_add(1);
    }

    /// True when node `i` was closed in the current pass.
    fn closed_now(&self, i: NodeId) -> bool {
        let n = &self.nodes[i];
        n.state == State::Closed && n.closed_in == self.pass
    }

    /// The free-floor table of the heuristic (`freespace`, or `headed` for a goal with a
    /// heading), built within half the time left (the whole budget is checked first): the fine
    /// one, or with `coarse` the coarse one (`COARSE_FIRST_MS`). A fine table cut short does
    /// not replace a complete coarse one. True when the heuristic changed.
    fn build_free_table(&mut self, coarse: bool) -> bool {
        if !self.wants_free_table() {
            return false;
        }
        self.fine_pending = false;
        if self.budget.check(self.nodes.len(), true) {
            return false;
        }
        // At most half the time left: a table cut short is still a lower bound (`freespace`),
        // and the search keeps the other half.
        let left = self.budget.deadline().map(|d| d.saturating_duration_since(std::time::Instant::now()));
        let mut own = Budget::new(None, left.map(|d| d.as_secs_f64() * 1e3 / 2.0));
        if self.goal_theta.is_some() {
            let table = HeadTable::get(&self.head_spec(coarse), &mut own);
            let installed = self.accept_table(&own, table.complete(), coarse);
            if installed {
                self.heur.set_head(table);
            }
            return installed;
        }
        let cell = self.opts.position_resolution * if coarse { COARSE_CELLS } else { 1.0 };
        let table = FreeTable::get(&self.free_spec(cell), &mut own, 0);
        let installed = self.accept_table(&own, table.complete(), coarse);
        if installed {
            self.heur.set_free(table);
        }
        installed
    }

    /// After a table's build within `own`: passes a cancellation on to the search, and says
    /// whether the table replaces the one in use (a table cut short never replaces one;
    /// `coarse` leaves the fine build pending).
    fn accept_table(&mut self, own: &Budget, complete: bool, coarse: bool) -> bool {
        if own.exhausted() == Some(Exhausted::Cancelled) {
            self.budget.mark(Exhausted::Cancelled);
        }
        if self.heur.has_free() && !complete {
            return false;
        }
        self.fine_pending = coarse;
        true
    }

    /// True when the fine table this search would use is already cached.
    fn fine_table_cached(&self) -> bool {
        if self.goal_theta.is_some() {
            HeadTable::cached(&self.head_spec(false)).is_some()
        } else {
            FreeTable::cached(&self.free_spec(self.opts.position_resolution)).is_some()
        }
    }

    /// What the heading table (`headed`) is built from: the free-floor table's set, roots and
    /// reach, the close's twist and the goal's heading tolerance, on coarser cells than the
    /// lattice's (`HEAD_CELL`, or `HEAD_COARSE_CELL` first under a short limit) and
    /// `HEAD_BINS` heading bins, at most `MAX_HEAD_HALF` wide with its own distance bound
    /// beyond.
    fn head_spec(&self, coarse: bool) -> HeadTableSpec {
        let (cell, bins) = if coarse { (HEAD_COARSE_CELL, HEAD_COARSE_BINS) } else { (HEAD_CELL, HEAD_BINS) };
        let f = self.free_spec(cell);
        let half = HEAD_HALF;
        let (rate, c_root) = self.heur.rate();
        let last = f64::from(StepKind::Enhanced.cost()).max(c_root);
        let outside = (half - body_reach(&f.moves, &f.swing_at_start, f.stance_width) - self.opts.goal_tolerance)
            / rate
            - last / 2.0;
        // The roots' swing foot to 1e-9 (the start heading leaves rounding in it), so that
        // one cached table serves every start; the seeds' 1e-6 boxes still hold the exact pose.
        let snap = |v: f64| (v * 1e9).round() / 1e9;
        let swing_at_start = f.swing_at_start.iter().map(|q| Pose2::new(snap(q.x), snap(q.y), snap(q.theta))).collect();
        HeadTableSpec {
            moves: f.moves,
            stance_width: f.stance_width,
            swing_at_start,
            close_reach: f.close_reach,
            max_twist: self.p.max_twist,
            heading_tolerance: self.opts.heading_tolerance,
            half,
            cell,
            bins,
            outside,
        }
    }

    /// The strong A* (route heuristic, not greedy) uses a free-floor table: `freespace`'s for
    /// a goal without a heading, `headed`'s for one with a heading; the Euclidean baseline
    /// stays the section-2 heuristic it was.
    fn wants_free_table(&self) -> bool {
        !self.greedy && self.opts.heuristic == AStarHeuristic::Route
    }

    /// What the free-floor table is built from: the canonical set (the left stance's
    /// placements and the right stance's mirrored: the model may accept different ones for
    /// each foot), the swing foot at the roots, the close's reach, a table as wide as the
    /// lattice region seen from the goal on cells of side `cell` (the lattice's own, or the
    /// coarse table's), and the distance bound for a support foot beyond it.
    fn free_spec(&self, cell: f64) -> FreeTableSpec {
        let w = self.p.stance_width;
        let mut moves: Vec<(Pose2, bool)> = self.moves[0].clone();
        for (q, high) in &self.moves[1] {
            let q = mirror(q, Foot::Right);
            if !moves.iter().any(|(o, h)| o == &q && h == high) {
                moves.push((q, *high));
            }
        }
        let start = self.start_stance;
        let swing_at_start = [Foot::Left, Foot::Right]
            .map(|f| {
                let q = start.foot(f).relative(&start.foot(f.other()));
                Pose2::new(q.x, q.y * f.side(), q.theta * f.side())
            })
            .to_vec();
        // Farthest the body centre can be from the support foot: half the farthest the swing
        // foot can stand from it (after a set step, or at a root).
        let rho = body_reach(&moves, &swing_at_start, w);
        let corners = [self.lo, self.hi, Point2::new(self.lo.x, self.hi.y), Point2::new(self.hi.x, self.lo.y)];
        // Rounded up to half metres, so that rooms of about one size share a cached table; at
        // most `MAX_TABLE_HALF` whatever the scene's extent (beyond the disc the distance bound
        // `outside` stands in, computed from this radius, so a smaller disc stays admissible).
        let reach = corners.iter().map(|c| (c - self.goal).norm()).fold(0.0, f64::max) + 2.0 * cell;
        let half = ((reach * 2.0).ceil() / 2.0).min(MAX_TABLE_HALF);
        // The distance bound (`Heuristic::eval`) with the dearest last step.
        let (rate, c_root) = self.heur.rate();
        let last = f64::from(StepKind::Enhanced.cost()).max(c_root);
        let outside = (half - rho - self.opts.goal_tolerance) / rate - last / 2.0;
        let p = self.p;
        FreeTableSpec { moves, stance_width: w, swing_at_start, close_reach: close_reach(&p), half, cell, outside }
    }

    /// The end condition of `check_plan`, slightly tightened: right foot exactly beside the
    /// left, body within the goal tolerance, heading exact when the goal has one.
    fn is_goal_stance(&self, st: &Stance) -> bool {
        let beside = st.left.compose(&Pose2::new(0.0, -self.p.stance_width, 0.0));
        (st.body().position() - self.goal).norm() <= self.opts.goal_tolerance
            && (beside.position() - st.right.position()).norm() <= 1e-7
            && wrap_angle(st.left.theta - st.right.theta).abs() <= 1e-9
            && self
                .goal_theta
                .is_none_or(|t| wrap_angle(st.body().theta - t).abs() <= self.opts.heading_tolerance + 1e-7)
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

    /// True when set placement `i` of `swing` from `stance` to `new` lies on clear floor:
    /// no obstacle box meets the box around the padded landing sole and the lifted sole (which
    /// holds the sweep, their hull), nor — with tall obstacles about — a tall one's the box
    /// around the arms at the old and the new stance (which holds their sweep); and the two soles are well apart. Then
    /// `check_footstep` passes every test (each obstacle test starts by rejecting obstacles
    /// whose box misses the polygon's) and finds nothing crossed: a normal step (`clear`).
    fn clear_step(&self, stance: &Stance, swing: Foot, new: &Pose2, i: usize) -> bool {
        let support = swing.other();
        if !self.apart[support as usize][i] {
            return false;
        }
        let (rp, rs, ra) = self.radii;
        let old = stance.foot(swing);
        let lo = ((new.x - rp).min(old.x - rs), (new.y - rp).min(old.y - rs));
        let hi = ((new.x + rp).max(old.x + rs), (new.y + rp).max(old.y + rs));
        if !self.clear.clear(lo, hi, false) {
            return false;
        }
        if !self.world.has_tall() {
            return true;
        }
        // The arms sweep from the old body centre to the new one (`check_footstep`).
        let s = stance.foot(support);
        let (mx, my) = ((new.x + s.x) / 2.0, (new.y + s.y) / 2.0);
        let (ox, oy) = ((old.x + s.x) / 2.0, (old.y + s.y) / 2.0);
        self.clear.clear((mx.min(ox) - ra, my.min(oy) - ra), (mx.max(ox) + ra, my.max(oy) + ra), true)
    }

    fn f_of(&self, g: u32, h: f64) -> f64 {
        if self.greedy { h } else { f64::from(g) + self.eps * h }
    }

    fn expand(&mut self, idx: NodeId, n: &Node) {
        let support = n.support;
        let swing = support.other();
        let here = n.stance.foot(support);
        let side = support as usize;
        let consistent = self.eps <= 1.0 && !self.heur.has_route();
        // The successors' table cells are looked up in batches before any is used: the lookups
        // are independent cache misses (the table is large and hashed), so issued together
        // they overlap instead of waiting for one another. A cell written earlier in the same
        // expansion (two placements landing in one cell) is looked up again.
        let (s, c) = here.theta.sin_cos();
        let count = self.moves[side].len();
        let mut written = [0u64; BATCH];
        let mut n_written = 0;
        for chunk in (0..count).step_by(BATCH) {
            let end = (chunk + BATCH).min(count);
            let mut news = [(Pose2::default(), None::<u64>); BATCH];
            for (slot, i) in news.iter_mut().zip(chunk..end) {
                let rel = self.moves[side][i].0;
                let new = here.compose_turned((s, c), &rel);
                *slot = (new, self.key(&new, swing));
            }
            let mut cells = [None::<Cell>; BATCH];
            for (cell, (_, key)) in cells.iter_mut().zip(&news[..end - chunk]) {
                *cell = key.and_then(|k| self.table.get(&k).copied());
            }
            n_written = 0;
            for (j, i) in (chunk..end).enumerate() {
                let (new, Some(key)) = news[j] else { continue };
                let existing =
                    if written[..n_written].contains(&key) { self.table.get(&key).copied() } else { cells[j] };
                if self.successor(idx, n, i, new, key, existing, consistent) {
                    written[n_written] = key;
                    n_written += 1;
                }
                if self.budget_hit() {
                    return;
                }
            }
        }
        let _ = n_written;
    }

    /// Successor `i` of node `idx` (stance `n`) at `new`, lattice key `key`, whose cell held
    /// `existing`: checked and pushed unless its cell already has it as cheap. True when the
    /// cell was written.
    #[allow(clippy::too_many_arguments)]
    fn successor(
        &mut self,
        idx: NodeId,
        n: &Node,
        i: usize,
        new: Pose2,
        key: u64,
        existing: Option<Cell>,
        consistent: bool,
    ) -> bool {
        let swing = n.support.other();
        let (rel, crossing_only) = self.moves[n.support as usize][i];
        // The step's cheapest kind: the one it has unless the check finds it crossing something
        // (enhanced, the dearest).
        let old = n.stance.foot(swing);
        let cheapest =
            if crossing_only { StepKind::Enhanced } else { step_kind(&rel, wrap_angle(new.theta - old.theta)) };
        // The state table first: a cell at least as cheap as this step at its cheapest needs
        // no heuristic nor collision query (it would be refused below), nor a closed one when
        // closed means optimal (A* on a consistent heuristic).
        if let Some(c) = existing
            && (c.g <= n.g + cheapest.cost() || (consistent && self.closed_now(c.idx)))
        {
            return false;
        }
        // The heuristic before the collision query: a successor that cannot lead to a plan
        // cheaper than the incumbent (even at its cheapest kind; a dearer kind only raises
        // g + h, see `Heuristic::eval`) is not worth checking.
        let mut st = n.stance;
        st.set(swing, new);
        // Past the incumbent's bound the route need not be asked (`Heuristic::eval_above`).
        let g0 = f64::from(n.g + cheapest.cost());
        let h0 = match self.solution {
            // The same bound as `beats`, so a successor cut short here is one it refuses.
            Some(s) if !self.greedy && self.h_scale == 1.0 => {
                let limit = f64::from(self.nodes[s].g) - 1.0 + INTEGER_SLACK;
                self.heur.eval_above(&st, swing, Some(cheapest), g0, limit)
            }
            _ => self.heuristic(&st, swing, cheapest),
        };
        if !self.greedy && !self.beats(g0 + h0) {
            return false;
        }
        let kind = if self.clear_step(&n.stance, swing, &new, i) {
            // Clear floor: `check_step` would find nothing to cross and nothing in the way.
            if crossing_only {
                return false;
            }
            cheapest
        } else {
            let Some((kind, _)) = self.check_step(&n.stance, swing, new, rel, false) else { return false };
            if crossing_only && kind != StepKind::Enhanced {
                return false;
            }
            kind
        };
        let g = n.g + kind.cost();
        // Improved after it was closed in this pass: ARA* defers it to the next pass; at
        // ε = 1 (A*) it is reopened.
        let mut reopens = false;
        if let Some(c) = existing {
            if c.g <= g {
                return false;
            }
            reopens = self.closed_now(c.idx);
            self.nodes[c.idx].state = State::Stale;
        }
        let h = if kind == cheapest { h0 } else { self.heuristic(&st, swing, kind) };
        let child = self.nodes.push(Node {
            stance: st,
            support: swing,
            g,
            h,
            parent: Some(idx),
            state: State::Open,
            kind,
            extra: None,
            closed_in: 0,
        });
        self.table.insert(key, Cell { idx: child, g });
        self.reopened += usize::from(reopens);
        if reopens && self.eps > 1.0 && !self.greedy {
            self.incons.push(child);
        } else {
            let f = self.f_of(g, h);
            self.open.push(Open { f, g, idx: child });
        }
        self.out_of_budget(false);
        true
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
        let heading = crate::footstep::final_heading(self.goal_theta, here.theta, self.opts.heading_tolerance);
        let target = Stance::from_body(&Pose2::new(self.goal.x, self.goal.y, heading), p.stance_width);
        let a = target.foot(swing);
        let rel_a = here.relative(&a);
        // Necessary conditions of any usable placement, before the model is asked.
        let reach = close_reach(&p);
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
        let last = self.heur.last_cost((n.parent.is_some()).then_some(n.kind));
        if dist > self.heur.reach(f64::from(cost), last) + 1e-12
            || 2.0 * turn > self.max_turn * f64::from(cost) + 1e-12
            || !self.is_goal_stance(&st)
        {
            return;
        }
        let g = n.g + cost;
        if self.solution.is_some_and(|s| self.nodes[s].g <= g) {
            return;
        }
        let extra = self.closings.len() as u32;
        self.closings.push((steps, k as u8));
        let child = self.nodes.push(Node {
            stance: st,
            support,
            g,
            h: 0.0,
            parent: Some(idx),
            state: State::Terminal,
            kind: StepKind::Initial,
            extra: Some(extra),
            closed_in: 0,
        });
        self.solution = Some(child);
    }

    fn finish(self, scene: &Scene) -> Plan {
        let name = if self.greedy { "greedy" } else { "astar" };
        let mut plan = PlanBuilder::new(name, &self.p);
        if let Some(sol) = self.solution {
            let footsteps = plan.found(&self.start_stance, self.nodes[sol].g);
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
            epsilon: if self.greedy { None } else { self.final_bound() },
            optimal: Some(self.proven),
            ..Default::default()
        };
        plan.finish(&self.budget, stats)
    }
}

#[cfg(test)]
#[path = "tests.rs"]
mod tests;
