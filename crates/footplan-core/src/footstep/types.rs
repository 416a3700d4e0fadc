//! Plan, footstep and statistics types shared by every planner (human-like, A*, greedy).

use serde::{Deserialize, Serialize};

use crate::geometry::{Foot, Pose2};
use crate::robot::WalkingParams;

/// Kind of a foot placement, with its heuristic cost from Table 1 of the chapter.
///
/// ```
/// use footplan_core::planner::StepKind;
/// assert_eq!(StepKind::Enhanced.cost(), 4);
/// assert_eq!(StepKind::Straight.name(), "straight");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum StepKind {
    /// One of the two feet of the start stance (cost 0).
    Initial,
    /// A straight step in the normal posture (cost 1).
    Straight,
    /// A turning step about one foot (cost 2).
    Turning,
    /// An extended (on-walk) turning step: twist and step forward at once (cost 3).
    Extended,
    /// An enhanced (lowered-hip) step, used to step over an obstacle (cost 4).
    Enhanced,
}

impl StepKind {
    /// The step's cost (Table 1).
    ///
    /// ```
    /// assert_eq!(footplan_core::planner::StepKind::Turning.cost(), 2);
    /// ```
    pub fn cost(self) -> u32 {
        match self {
            StepKind::Initial => 0,
            StepKind::Straight => 1,
            StepKind::Turning => 2,
            StepKind::Extended => 3,
            StepKind::Enhanced => 4,
        }
    }

    /// Lower-case name used in JSON.
    ///
    /// ```
    /// assert_eq!(footplan_core::planner::StepKind::Extended.name(), "extended");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            StepKind::Initial => "initial",
            StepKind::Straight => "straight",
            StepKind::Turning => "turning",
            StepKind::Extended => "extended",
            StepKind::Enhanced => "enhanced",
        }
    }
}

/// One foot placement: which foot, where its sole centre lands, and how it got there.
///
/// ```
/// use footplan_core::geometry::{Foot, Pose2};
/// use footplan_core::planner::{Footstep, StepKind};
/// let f = Footstep::new(Foot::Left, Pose2::new(0.0, 0.08, 0.0), StepKind::Straight, 0.05);
/// assert_eq!(f.cost, 1);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Footstep {
    /// The foot placed.
    pub foot: Foot,
    /// Sole-centre pose on the floor.
    pub pose: Pose2,
    /// Step kind.
    pub kind: StepKind,
    /// Cost of this placement (`kind.cost()`).
    pub cost: u32,
    /// Peak foot lift of the swing trajectory, metres (0 for initial feet).
    pub swing_height: f64,
}

impl Footstep {
    /// A footstep whose cost follows from its kind.
    ///
    /// ```
    /// use footplan_core::geometry::{Foot, Pose2};
    /// use footplan_core::planner::{Footstep, StepKind};
    /// assert_eq!(Footstep::new(Foot::Right, Pose2::default(), StepKind::Enhanced, 0.12).cost, 4);
    /// ```
    pub fn new(foot: Foot, pose: Pose2, kind: StepKind, swing_height: f64) -> Self {
        Self { foot, pose, kind, cost: kind.cost(), swing_height }
    }
}

/// How a planning run ended.
///
/// ```
/// assert_eq!(footplan_core::planner::PlanStatus::NoPath.name(), "no_path");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PlanStatus {
    /// A complete plan was found (and is optimal for the search that ran).
    Found,
    /// The search space was exhausted without reaching the goal.
    NoPath,
    /// A node or time budget ran out; the plan is the best found so far (possibly none).
    BudgetExhausted,
    /// The 2D route proved the goal unreachable: obstacles wall in the goal or the start
    /// (`Plan::reason` names them).
    Enclosed,
}

impl PlanStatus {
    /// Snake-case name used in JSON.
    ///
    /// ```
    /// assert_eq!(footplan_core::planner::PlanStatus::BudgetExhausted.name(), "budget_exhausted");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            PlanStatus::Found => "found",
            PlanStatus::NoPath => "no_path",
            PlanStatus::BudgetExhausted => "budget_exhausted",
            PlanStatus::Enclosed => "enclosed",
        }
    }
}

/// Counters of a planning run.
///
/// ```
/// let s = footplan_core::planner::PlanStats::default();
/// assert_eq!(s.nodes, 0);
/// // The A*'s fields are left out of the JSON when absent (the human-like planner's plans).
/// assert!(!serde_json::to_string(&s).unwrap().contains("epsilon"));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct PlanStats {
    /// Nodes generated (tree nodes for the human-like planner, states for A*): for the
    /// human-like chain, every link's that ran (tree, guided legs, A*). `max_nodes` bounds
    /// these and, in a tree, also the footsteps of segments it generated and dropped (a walk
    /// an obstacle hindered), so a tree may stop for its budget with fewer nodes than that.
    pub nodes: usize,
    /// Nodes expanded.
    pub expanded: usize,
    /// Complete alternative paths found.
    pub paths: usize,
    /// The chapter's tree only: its alternative paths counted as section 5.6 counts them —
    /// intermediate paths that converge on a pivot are merged into the cheapest, and each
    /// complete path counts once for every combination of the alternatives merged on its way
    /// (so at least `paths`). Absent for the other searches.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub alternatives: Option<usize>,
    /// Collision-mesh lines used (0 for planners without a mesh).
    pub mesh_lines: usize,
    /// Wall-clock planning time in milliseconds.
    pub planning_time_ms: f64,
    /// A* only: the suboptimality bound of the returned plan (its cost is at most `epsilon` ×
    /// the lattice optimum); 1 when proven optimal. Absent for the other planners.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub epsilon: Option<f64>,
    /// A* only: true when the search proved its answer (the plan is the lattice optimum, or no
    /// plan exists in the lattice); false when a budget cut the refinement short or the search
    /// was greedy. Absent for the other planners.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub optimal: Option<bool>,
    /// Which search produced the plan (human-like runs through the dispatcher; absent in
    /// older plan files).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub method: Option<PlanMethod>,
}

/// Which search of the human-like planner's chain produced a plan: the chapter's tree toward
/// the goal, the tree leg by leg toward the 2D route's corners, or the A* as a last resort.
///
/// ```
/// use footplan_core::planner::PlanMethod;
/// assert_eq!(PlanMethod::Guided.name(), "guided");
/// assert_eq!(serde_json::to_string(&PlanMethod::AStar).unwrap(), "\"astar\"");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum PlanMethod {
    /// The chapter's tree search toward the goal.
    Tree,
    /// The tree search toward successive intermediate targets on the 2D route.
    Guided,
    /// The A* footstep search.
    AStar,
}

impl PlanMethod {
    /// Lower-case name used in JSON (`stats.method`).
    ///
    /// ```
    /// assert_eq!(footplan_core::planner::PlanMethod::Tree.name(), "tree");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            PlanMethod::Tree => "tree",
            PlanMethod::Guided => "guided",
            PlanMethod::AStar => "astar",
        }
    }
}

/// One complete alternative found by the planner, as body-centre waypoints.
///
/// ```
/// let p = footplan_core::planner::AlternativePath { cost: 3, best: true, waypoints: vec![[0.0, 0.0], [1.0, 0.0]] };
/// assert!(p.best);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AlternativePath {
    /// Total step cost of this alternative.
    pub cost: u32,
    /// True for the chosen path.
    pub best: bool,
    /// Body-centre waypoints from start to goal.
    pub waypoints: Vec<[f64; 2]>,
}

/// The robot dimensions a plan was made with, as reported in the plan JSON.
///
/// ```
/// use footplan_core::planner::RobotSummary;
/// let r = RobotSummary::from(&footplan_core::robot::WalkingParams::example());
/// assert!(r.max_step_length > 0.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RobotSummary {
    /// Sole length.
    pub foot_length: f64,
    /// Sole width.
    pub foot_width: f64,
    /// Distance between sole centres in the normal stance.
    pub stance_width: f64,
    /// Full width across the arms.
    pub arm_span: f64,
    /// Lowest point of the arms above the floor.
    pub arm_height: f64,
    /// Longest straight step.
    pub max_step_length: f64,
    /// Tallest obstacle that can be stepped over.
    pub step_over_height: f64,
    /// Widest obstacle that can be stepped over.
    pub step_over_width: f64,
    /// Largest leg twist per step, radians.
    pub max_twist: f64,
}

impl From<&WalkingParams> for RobotSummary {
    fn from(p: &WalkingParams) -> Self {
        Self {
            foot_length: p.foot_length,
            foot_width: p.foot_width,
            stance_width: p.stance_width,
            arm_span: p.arm_span,
            arm_height: p.arm_height,
            max_step_length: p.max_step_length,
            step_over_height: p.step_over_height,
            step_over_width: p.step_over_width,
            max_twist: p.max_twist,
        }
    }
}

/// A planning result. Serialises to the documented plan JSON (`docs/plan-format.md`).
///
/// ```
/// use footplan_core::planner::{Plan, PlanStatus};
/// let p = Plan::empty("humanlike", &footplan_core::robot::WalkingParams::example(), PlanStatus::NoPath);
/// assert!(!p.found);
/// assert!(p.to_json().contains("\"planner\":\"humanlike\""));
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Plan {
    /// True when `footsteps` reaches the goal.
    pub found: bool,
    /// How the run ended.
    pub status: PlanStatus,
    /// Which planner produced it: "humanlike", "astar" or "greedy".
    pub planner: String,
    /// Sum of the footsteps' costs (0 when not found).
    pub cost: u32,
    /// Robot dimensions used.
    pub robot: RobotSummary,
    /// The two initial feet, then every placement in order.
    pub footsteps: Vec<Footstep>,
    /// Counters.
    pub stats: PlanStats,
    /// Every complete alternative found (human-like planner), the best flagged.
    pub paths: Vec<AlternativePath>,
    /// Why there is no plan, when a reason is known (status `enclosed`: the obstacles that
    /// wall in the goal or the start).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
}

impl Plan {
    /// A plan with no footsteps, for runs that found nothing.
    ///
    /// ```
    /// use footplan_core::planner::{Plan, PlanStatus};
    /// let p = Plan::empty("astar", &footplan_core::robot::WalkingParams::example(), PlanStatus::BudgetExhausted);
    /// assert_eq!(p.cost, 0);
    /// ```
    pub fn empty(planner: &str, params: &WalkingParams, status: PlanStatus) -> Self {
        Self {
            found: false,
            status,
            planner: planner.to_string(),
            cost: 0,
            robot: RobotSummary::from(params),
            footsteps: Vec::new(),
            stats: PlanStats::default(),
            paths: Vec::new(),
            reason: None,
        }
    }

    /// The plan as compact JSON in the documented shape (footsteps flattened to
    /// `foot, x, y, theta, kind, cost, swing_height`).
    ///
    /// ```
    /// use footplan_core::planner::{Plan, PlanStatus};
    /// let p = Plan::empty("greedy", &footplan_core::robot::WalkingParams::example(), PlanStatus::NoPath);
    /// let v: serde_json::Value = serde_json::from_str(&p.to_json()).unwrap();
    /// assert_eq!(v["found"], false);
    /// ```
    pub fn to_json(&self) -> String {
        let mut out = Vec::with_capacity(512 + 128 * self.footsteps.len());
        // Writing into memory cannot fail, and serde_json writes UTF-8 only.
        let _ = self.write_json(&mut out);
        String::from_utf8(out).unwrap_or_default()
    }

    /// Streams the plan's JSON (the same text as [`Plan::to_json`]) into `w` without building
    /// it in memory first: a plan of millions of footsteps costs the writer's buffer, not a
    /// copy of the document. Pass a buffered writer.
    ///
    /// ```
    /// use footplan_core::planner::{Plan, PlanStatus};
    /// let p = Plan::empty("astar", &footplan_core::robot::WalkingParams::example(), PlanStatus::NoPath);
    /// let mut out = Vec::new();
    /// p.write_json(&mut out).unwrap();
    /// assert_eq!(String::from_utf8(out).unwrap(), p.to_json());
    /// ```
    pub fn write_json<W: std::io::Write>(&self, w: W) -> std::io::Result<()> {
        serde_json::to_writer(w, &PlanDoc(self)).map_err(std::io::Error::other)
    }

    /// The plan as a `serde_json::Value` in the documented shape.
    ///
    /// ```
    /// use footplan_core::planner::{Plan, PlanStatus};
    /// let p = Plan::empty("greedy", &footplan_core::robot::WalkingParams::example(), PlanStatus::NoPath);
    /// assert_eq!(p.to_value()["status"], "no_path");
    /// ```
    pub fn to_value(&self) -> serde_json::Value {
        serde_json::to_value(PlanDoc(self)).unwrap_or(serde_json::Value::Null)
    }
}

/// The documented JSON shape of a plan (docs/plan-format.md): the one place it is written.
struct PlanDoc<'a>(&'a Plan);

impl Serialize for PlanDoc<'_> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let p = self.0;
        let mut m = s.serialize_map(Some(8 + usize::from(p.reason.is_some())))?;
        m.serialize_entry("found", &p.found)?;
        m.serialize_entry("status", p.status.name())?;
        m.serialize_entry("planner", &p.planner)?;
        m.serialize_entry("cost", &p.cost)?;
        m.serialize_entry("robot", &p.robot)?;
        m.serialize_entry("footsteps", &StepsDoc(&p.footsteps))?;
        m.serialize_entry("stats", &p.stats)?;
        m.serialize_entry("paths", &p.paths)?;
        if let Some(reason) = &p.reason {
            m.serialize_entry("reason", reason)?;
        }
        m.end()
    }
}

/// Footsteps flattened to `foot, x, y, theta, kind, cost, swing_height`, streamed one by one.
struct StepsDoc<'a>(&'a [Footstep]);

impl Serialize for StepsDoc<'_> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::{SerializeMap, SerializeSeq};
        struct One<'a>(&'a Footstep);
        impl Serialize for One<'_> {
            fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                let f = self.0;
                let mut m = s.serialize_map(Some(7))?;
                m.serialize_entry("foot", f.foot.name())?;
                m.serialize_entry("x", &f.pose.x)?;
                m.serialize_entry("y", &f.pose.y)?;
                m.serialize_entry("theta", &f.pose.theta)?;
                m.serialize_entry("kind", f.kind.name())?;
                m.serialize_entry("cost", &f.cost)?;
                m.serialize_entry("swing_height", &f.swing_height)?;
                m.end()
            }
        }
        let mut seq = s.serialize_seq(Some(self.0.len()))?;
        for f in self.0 {
            seq.serialize_element(&One(f))?;
        }
        seq.end()
    }
}
