//! The human-like planner (sections 3 and 5): try the straight line; when an obstacle hinders
//! it, branch into dodging it on the right, on the left and — for low, thin obstacles —
//! stepping over it; check every segment again; prune paths that meet an obstacle twice; keep only
//! the cheapest of alternatives converging on a pivot; pick the cheapest complete path.
//!
//! A *segment* is one walk from a stance to a target: the turn toward it, the straight walk,
//! at the goal the turn to its heading (the chapter's "leg"; in [`crate::robot`] a leg is a
//! kinematic chain).
//!
//! The tree lives in arenas: nodes, footsteps and obstacle histories are ids into three
//! vectors, so expanding a node allocates nothing.
//!
//! Files, one job each: this one holds the tree, the search state and [`plan`]; `bound`
//! (search and bound), `branch` (branching at obstacles), `segments` (segments and turn techniques, on
//! the step generators of `steps`), `step_over`, `shortcut`, `assemble` (the plan), `start` (from
//! the feet), `guided` (legs at the route's corners) and `long_walk` (legs along the route).

mod assemble;
mod bound;
mod branch;
mod guided;
mod long_walk;
mod segments;
mod shortcut;
mod start;
mod step_over;
mod steps;

use std::time::Instant;

use nalgebra::{Point2, Vector2};

use crate::collision::CollisionWorld;
use crate::footstep::{AlternativePath, Footstep, Plan, PlanMethod, PlanStats, StepKind, StepModel};
use crate::footstep::{EPS, PassOver, Stance, StepRules, SwingPosture, check_footstep};
use crate::geometry::{
    Foot, Pose2, bearing, convex_hull_into, cross, distance_to_outline, edges, segment_outline_distance, tangent_point,
    wrap_angle,
};
use crate::planner::options::{PlanOptions, SearchMode};
use crate::robot::WalkingParams;
use crate::scene::{ObstacleType, Scene};
use crate::search::{Arena, Budget, Linked, NodeId, PlanBuilder};
pub(crate) use guided::{Guided, plan_guided};
pub(crate) use long_walk::{LONG_TRIP_M, plan_long_walk};
use steps::{Line, SegmentFail};

/// Deepest nesting of branches; the loop rule bounds it by the obstacle count, this bounds
/// the native stack whatever the scene.
const MAX_DEPTH: u32 = 192;
/// Most alternatives reported in `Plan::paths` (all are counted in the stats).
const MAX_REPORTED_PATHS: usize = 4096;
/// A segment to a pivot that would end on a step shorter than this fraction of the longest step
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
    /// Ways from the root to this node as section 5.6 counts them: alternatives that
    /// converged on a pivot are merged into the cheapest, which carries their count on.
    ways: u64,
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

/// Identity of a segment for the memo: the exact start stance and target.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
struct SegmentKey([u64; 8], bool);

impl SegmentKey {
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
        SegmentKey(v.map(f64::to_bits), target.is_goal)
    }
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
    /// A well-mixed identity for use as the target id of segments heading to this pivot.
    fn id(&self) -> u64 {
        let mut h = 0x9E37_79B9_7F4A_7C15u64;
        for v in [self.obstacle as u64, self.side as u64, self.corner as u64, self.target] {
            h = crate::footstep::mix64(h ^ v);
        }
        h
    }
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
    /// A clear side-step's footsteps while other turns are tried (`Search::evaluate_fresh`).
    drift_steps: Vec<Footstep>,
    arrivals: Vec<NodeId>,
    /// Per open pivot sub-search: the pivot and the cheapest arrival's cost so far.
    groups: Vec<(Point2<f64>, Option<u32>)>,
    complete: Vec<NodeId>,
    /// Alternatives that converged on a pivot and lost to a cheaper one: (kept, merged).
    converged: Vec<(NodeId, NodeId)>,
    merged: std::collections::HashMap<PivotKey, u32>,
    segment_memo: std::collections::HashMap<SegmentKey, (Verdict, u32, u32)>,
    memo_steps: Vec<Footstep>,
    best: Option<NodeId>,
    segments: usize,
    generated: usize,
    budget: Budget,
    /// Try the roomy berth of every corner, not only where the tight one is degenerate.
    roomy_everywhere: bool,
    /// Fraction of a step short of a pivot within which a segment closes the stance (`EARLY_CLOSE`
    /// in the first search, 0 in the later ones).
    early_close: f64,
    /// Footsteps of the trees of earlier, narrower searches (reported in the statistics).
    earlier_steps: usize,
    /// A segment was dropped as too long for what is left of the node budget (see
    /// `Search::reserve`): a search that then finds no way ran out of budget, it proves nothing.
    dropped_for_budget: bool,
}

/// Runs the human-like planner in `world` (built for `scene` and `model`), its budget counted
/// from `started`. Called through [`crate::planner::plan`].
pub(crate) fn plan(
    scene: &Scene,
    world: &CollisionWorld,
    model: &dyn StepModel,
    opts: &PlanOptions,
    started: Instant,
) -> Plan {
    if scene.feet.is_some() {
        return start::plan_from_feet(scene, world, model, opts, started);
    }
    let leg = Leg::to_goal(scene, Stance::from_body(&scene.start, model.params().stance_width));
    let plan = plan_leg(world, model, opts, &leg, started);
    if !plan.found {
        return plan;
    }
    // The tree's walks are built from placements usable by construction and are not asked of
    // the stepping area one by one. Should a construction miss (as a walk's first step beside
    // a foot off the line once did, `steps::walk_until`), the plan fails here and the chain
    // goes on to the guided legs, which check theirs, rather than hand out an illegal step.
    match crate::footstep::check_plan_with(&plan, scene, model, opts.goal_tolerance, opts.heading_tolerance) {
        Ok(()) => plan,
        Err(e) => {
            let mut out = Plan::empty("humanlike", model.params(), crate::footstep::PlanStatus::NoPath);
            out.stats = plan.stats;
            out.stats.paths = 0;
            out.reason = Some(format!("the tree's best path failed the plan check: {e}"));
            out
        }
    }
}

/// One run of the tree: from a stance (not necessarily a normal one) to a target.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Leg {
    /// The stance the robot stands in.
    pub start: Stance,
    /// Where the alternatives' waypoints begin (the scene's start on a first leg).
    pub start_xy: [f64; 2],
    /// The target the tree walks at.
    pub goal: Point2<f64>,
    /// Its heading, if any.
    pub goal_theta: Option<f64>,
}

impl Leg {
    /// The first leg of `scene`: from `start` to the scene's goal and its heading.
    pub(crate) fn to_goal(scene: &Scene, start: Stance) -> Leg {
        Leg {
            start,
            start_xy: [scene.start.x, scene.start.y],
            goal: scene.goal.position(),
            goal_theta: scene.goal.theta,
        }
    }
}

/// The chapter's tree from `leg.start` to `leg.goal` in `world`, budget counted from `started`.
pub(crate) fn plan_leg(
    world: &CollisionWorld,
    model: &dyn StepModel,
    opts: &PlanOptions,
    leg: &Leg,
    started: Instant,
) -> Plan {
    let start = leg.start;
    let mut s = Search::new(world, model, opts, leg, started);
    let goal = Target { point: s.goal, is_goal: true, id: u64::MAX, rest: 0.0 };
    // The first search closes segments early at pivots and tries a roomy berth only where the
    // tight one is degenerate (see `overcome`). Both choices, and the merging of converging
    // alternatives, shape the tree; when it holds no way at all, the search runs again with
    // pivots reached exactly, then also with roomy berths everywhere. Without `widen` there is
    // one search, every pivot reached exactly: the chapter's robot stands on its pivots.
    let passes: &[(f64, bool)] =
        if opts.widen { &[(EARLY_CLOSE, false), (0.0, false), (0.0, true)] } else { &[(0.0, false)] };
    for (k, &(early, roomy)) in passes.iter().enumerate() {
        if k > 0 {
            if s.best.is_some() || s.budget_hit() {
                break;
            }
            s.earlier_steps += s.steps.len();
            // A segment's walk depends on its stance, its target and `early_close` alone.
            s.restart(s.early_close != early);
        }
        s.early_close = early;
        s.roomy_everywhere = roomy;
        let root = s.nodes.push(Node {
            parent: None,
            stance: start,
            cost: 0,
            steps_start: 0,
            steps_end: 0,
            hist: None,
            ways: 1,
        });
        s.reach(root, goal, None, Bound::Global, 0);
    }
    // The pass is bounded by the path's length; it must not turn a finished search into an
    // exhausted one.
    if s.best.is_none() && s.dropped_for_budget {
        s.budget.mark(crate::search::Exhausted::Nodes);
    }
    let searched_out = s.budget.exhausted();
    let shortcut = if opts.shortcut { s.best.and_then(|b| s.shortcut(b)) } else { None };
    s.budget.restore(searched_out);
    s.finish(leg.start_xy, start, shortcut)
}

impl<'a> Search<'a> {
    /// An empty tree for `leg`, its budget counted from `started`.
    fn new(
        world: &'a CollisionWorld,
        model: &'a dyn StepModel,
        opts: &'a PlanOptions,
        leg: &Leg,
        started: Instant,
    ) -> Self {
        let p = *model.params();
        Search {
            world,
            model,
            p,
            opts,
            goal: leg.goal,
            goal_theta: leg.goal_theta,
            nodes: Arena::with_capacity(256),
            steps: Vec::with_capacity(4096),
            hist: Arena::with_capacity(256),
            scratch: Vec::with_capacity(256),
            drift_steps: Vec::with_capacity(256),
            arrivals: Vec::with_capacity(64),
            groups: Vec::with_capacity(32),
            complete: Vec::with_capacity(64),
            converged: Vec::with_capacity(64),
            merged: std::collections::HashMap::new(),
            segment_memo: std::collections::HashMap::with_capacity(256),
            memo_steps: Vec::with_capacity(1024),
            best: None,
            segments: 0,
            generated: 0,
            budget: Budget::starting_at(opts.max_nodes, opts.timeout_ms, started),
            roomy_everywhere: false,
            early_close: EARLY_CLOSE,
            earlier_steps: 0,
            dropped_for_budget: false,
        }
    }
}

impl Search<'_> {
    /// Clears the tree for another search; the segment memo too when `forget_segments` (the
    /// segments change with `early_close`).
    fn restart(&mut self, forget_segments: bool) {
        if forget_segments {
            self.segment_memo.clear();
            self.memo_steps.clear();
        }
        self.nodes.clear();
        self.steps.clear();
        self.hist.clear();
        self.arrivals.clear();
        self.groups.clear();
        self.complete.clear();
        self.converged.clear();
        self.merged.clear();
        self.best = None;
    }

    /// The node budget, and the clock every 16 segments.
    fn out_of_budget(&mut self) -> bool {
        let due = self.segments.is_multiple_of(16);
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

    /// Node ids from the root to `id`.
    fn chain(&self, id: NodeId) -> Vec<NodeId> {
        self.nodes.path_from_root(id)
    }
}
