//! What a caller chooses: the planner, the human-like search, budgets and margins.

use std::str::FromStr;

pub use crate::error::PlanError;

/// Which planner to run.
///
/// ```
/// use footplan_core::planner::PlannerKind;
/// assert_eq!("astar".parse::<PlannerKind>().unwrap(), PlannerKind::AStar);
/// assert!("dijkstra".parse::<PlannerKind>().is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PlannerKind {
    /// The chapter's human-like planner.
    #[default]
    HumanLike,
    /// Kuffner/Chestnutt-style A* over a fixed set of footstep placements.
    AStar,
    /// Greedy best-first variant of the same (Kuffner 2001).
    Greedy,
}

impl PlannerKind {
    /// Name used on the command line and in the plan JSON.
    ///
    /// ```
    /// assert_eq!(footplan_core::planner::PlannerKind::HumanLike.name(), "humanlike");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            PlannerKind::HumanLike => "humanlike",
            PlannerKind::AStar => "astar",
            PlannerKind::Greedy => "greedy",
        }
    }
}

impl FromStr for PlannerKind {
    type Err = PlanError;
    fn from_str(s: &str) -> Result<Self, PlanError> {
        match s {
            "humanlike" => Ok(PlannerKind::HumanLike),
            "astar" => Ok(PlannerKind::AStar),
            "greedy" => Ok(PlannerKind::Greedy),
            other => Err(PlanError::Config(format!("planner must be humanlike, astar or greedy, got {other:?}"))),
        }
    }
}

/// How the human-like planner searches its tree.
///
/// ```
/// use footplan_core::planner::SearchMode;
/// assert_eq!("exhaustive".parse::<SearchMode>().unwrap(), SearchMode::Exhaustive);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SearchMode {
    /// Depth-first, pruning branches whose cost so far plus an admissible bound cannot beat
    /// the best path found: the same best path as `Exhaustive`, far fewer nodes.
    #[default]
    BranchAndBound,
    /// The chapter's plain exhaustive depth-first search (section 5.7): every alternative.
    Exhaustive,
}

impl FromStr for SearchMode {
    type Err = PlanError;
    fn from_str(s: &str) -> Result<Self, PlanError> {
        match s {
            "bnb" | "branch-and-bound" => Ok(SearchMode::BranchAndBound),
            "exhaustive" => Ok(SearchMode::Exhaustive),
            other => Err(PlanError::Config(format!("search must be bnb or exhaustive, got {other:?}"))),
        }
    }
}

/// Planner options. `Default` gives the chapter's 27-line mesh and branch-and-bound search.
///
/// ```
/// let o = footplan_core::planner::PlanOptions::default();
/// assert_eq!(o.mesh_lines, 27);
/// assert!(o.validate().is_ok());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct PlanOptions {
    /// Which planner runs.
    pub planner: PlannerKind,
    /// Collision-mesh lines across the feet (odd, ≥ 3; section 5.2).
    pub mesh_lines: usize,
    /// Tree search of the human-like planner.
    pub search: SearchMode,
    /// Stop after generating this many footsteps (tree nodes or search states).
    pub max_nodes: Option<usize>,
    /// Stop after this many milliseconds of planning.
    pub timeout_ms: Option<f64>,
    /// Extra distance kept from obstacles, metres: by the human-like planner's pivots round the
    /// corners it dodges and its step-overs' gaps, by the A*'s padded soles. A human-like walk
    /// along an obstacle's side is checked by the collision mesh across the soles alone, so it
    /// may pass that side closer than this (as the chapter's robot does).
    pub clearance: f64,
    /// How close the final body centre must be to the goal, metres.
    pub goal_tolerance: f64,
    /// How far the final heading may differ from a goal heading, radians (0: exactly; a
    /// larger tolerance saves the last turning steps). Ignored for a goal without a heading.
    pub heading_tolerance: f64,
    /// After the search, walk the best path again, heading straight for later waypoints in
    /// clear view where that is cheaper (human-like look-ahead); off, the plan is the tree's
    /// best path as the search found it.
    pub shortcut: bool,
    /// Keep only the cheapest of the alternatives that reach the same pivot (same corner,
    /// side and target) anywhere in the tree — section 5.6 applied globally. Off, only
    /// alternatives within one intermediate path are merged, as in the chapter.
    pub merge_pivots: bool,
    /// Our additions to the pivots (not in the chapter): a segment to a pivot may close up to
    /// half a step short of it (a pivot is a berth, not a mark), and when the first tree holds
    /// no way at all, the search runs again with pivots reached exactly, then with roomy berths
    /// everywhere. Off, one search reaches every pivot exactly, as the chapter's robot stands
    /// on them (section 5.3).
    pub widen: bool,
    /// When the tree finds no plan: check the 2D route (an enclosed goal ends the run with
    /// status `enclosed`), walk the tree leg by leg at the route's corners (`guided`), and
    /// last the A* (`astar`), so a walkable room gets a plan. A trip of 30 m or more is first
    /// walked leg by leg along the route (`guided` too). Off, the tree's answer stands.
    pub fallback: bool,
}

impl Default for PlanOptions {
    fn default() -> Self {
        Self {
            planner: PlannerKind::HumanLike,
            mesh_lines: 27,
            search: SearchMode::BranchAndBound,
            max_nodes: Some(5_000_000),
            timeout_ms: None,
            clearance: 0.03,
            goal_tolerance: 0.02,
            heading_tolerance: 0.0,
            shortcut: true,
            merge_pivots: true,
            widen: true,
            fallback: true,
        }
    }
}

impl PlanOptions {
    /// The chapter's own tree and nothing more: alternatives merged only within one
    /// intermediate path (section 5.6), no shortcut pass, no widened second search, no
    /// fallback — with `SearchMode::Exhaustive` it lists every alternative the chapter would.
    ///
    /// ```
    /// use footplan_core::planner::{PlanOptions, SearchMode};
    /// let o = PlanOptions { search: SearchMode::Exhaustive, ..PlanOptions::chapter() };
    /// assert!(!o.merge_pivots && !o.shortcut && !o.widen && !o.fallback);
    /// assert!(o.validate().is_ok());
    /// ```
    pub fn chapter() -> Self {
        Self { shortcut: false, merge_pivots: false, widen: false, fallback: false, ..Self::default() }
    }

    /// Checks ranges: odd mesh lines ≥ 3 (at most 1001), positive budgets, sane clearances.
    ///
    /// ```
    /// let mut o = footplan_core::planner::PlanOptions::default();
    /// o.mesh_lines = 4;
    /// assert!(o.validate().unwrap_err().to_string().contains("mesh_lines"));
    /// ```
    pub fn validate(&self) -> Result<(), PlanError> {
        if self.mesh_lines < 3 || self.mesh_lines.is_multiple_of(2) || self.mesh_lines > 1001 {
            return Err(PlanError::Config(format!(
                "mesh_lines must be an odd number from 3 to 1001, got {}",
                self.mesh_lines
            )));
        }
        check_budget(self.max_nodes, self.timeout_ms)?;
        if !(self.clearance.is_finite() && (0.0..=0.5).contains(&self.clearance)) {
            return Err(PlanError::Config(format!("clearance must be within [0, 0.5] m, got {}", self.clearance)));
        }
        if !(self.goal_tolerance.is_finite() && self.goal_tolerance > 0.0 && self.goal_tolerance <= 1.0) {
            return Err(PlanError::Config(format!(
                "goal_tolerance must be within (0, 1] m, got {}",
                self.goal_tolerance
            )));
        }
        check_heading_tolerance(self.heading_tolerance)?;
        Ok(())
    }
}

/// The heading tolerance rule both planners' options share: within [0, π] radians.
pub(crate) fn check_heading_tolerance(t: f64) -> Result<(), PlanError> {
    if !(t.is_finite() && (0.0..=std::f64::consts::PI).contains(&t)) {
        return Err(PlanError::Config(format!("heading_tolerance must be within [0, π] rad, got {t}")));
    }
    Ok(())
}

/// The budget rule every planner's options share: at least one node, a positive timeout.
pub(crate) fn check_budget(max_nodes: Option<usize>, timeout_ms: Option<f64>) -> Result<(), PlanError> {
    if max_nodes == Some(0) {
        return Err(PlanError::Config("max_nodes must be at least 1".into()));
    }
    if let Some(t) = timeout_ms
        && !(t.is_finite() && t > 0.0)
    {
        return Err(PlanError::Config(format!("timeout_ms must be a positive number, got {t}")));
    }
    Ok(())
}
