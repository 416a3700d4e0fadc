//! The A*'s own options: the footstep set, the lattice, best-first ordering, budget and margins.

use crate::planner::astar::{FootstepSet, HEADING_BINS, POSITION_RESOLUTION};
use crate::planner::options::PlanError;

/// How the open list is ordered.
///
/// ```
/// use footplan_core::planner::astar::AStarMode;
/// assert_eq!(AStarMode::Greedy.name(), "greedy");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum AStarMode {
    /// A*: cost so far plus the admissible heuristic; the plan found is the cheapest.
    #[default]
    AStar,
    /// Greedy best-first (Kuffner 2001): the heuristic alone; quick, not optimal.
    Greedy,
}

impl AStarMode {
    /// Planner name in the plan JSON.
    ///
    /// ```
    /// assert_eq!(footplan_core::planner::astar::AStarMode::AStar.name(), "astar");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            AStarMode::AStar => "astar",
            AStarMode::Greedy => "greedy",
        }
    }
}

/// Which cost-to-go estimate orders the A*'s open list.
///
/// ```
/// use footplan_core::planner::astar::AStarHeuristic;
/// assert_eq!(AStarHeuristic::default(), AStarHeuristic::Route);
/// assert_eq!(AStarHeuristic::Euclidean.name(), "euclidean");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum AStarHeuristic {
    /// The 2D route's cost-to-go around the inflated obstacles ([`crate::route::Route`]),
    /// converted to steps: sees walls and detours.
    #[default]
    Route,
    /// The straight distance to the goal, converted to steps (the section-2 baseline's).
    Euclidean,
}

impl AStarHeuristic {
    /// Lower-case name (benches, reports).
    ///
    /// ```
    /// assert_eq!(footplan_core::planner::astar::AStarHeuristic::Route.name(), "route");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            AStarHeuristic::Route => "route",
            AStarHeuristic::Euclidean => "euclidean",
        }
    }
}

/// Options of the A* footstep planner. `Default` is the baseline of the benches: anytime A*
/// (ε from 3 down to 1) on the route heuristic, the default footstep set, a 1 cm lattice with
/// 64 heading bins, 5 M states.
///
/// ```
/// use footplan_core::planner::astar::AStarOptions;
/// let o = AStarOptions::default();
/// assert_eq!(o.heading_bins, 64);
/// assert!(o.validate().is_ok());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct AStarOptions {
    /// A* or greedy best-first.
    pub mode: AStarMode,
    /// The cost-to-go estimate: the route's (default) or the straight distance.
    pub heuristic: AStarHeuristic,
    /// Inflation of the heuristic in the first anytime pass (ARA*): the first plan costs at
    /// most `epsilon` × the optimum. 1 runs plain A* straight to the optimum.
    pub epsilon: f64,
    /// How much ε falls after each completed pass (it never goes below 1, and jumps lower when
    /// the incumbent already proves a tighter bound).
    pub epsilon_step: f64,
    /// The footstep set (the action set); `None` is [`crate::planner::astar::default_set`] of the model.
    pub set: Option<FootstepSet>,
    /// Edge of a lattice cell for the stance foot's position, metres.
    pub position_resolution: f64,
    /// Heading bins of the lattice over a full turn (at most 64).
    pub heading_bins: u32,
    /// Stop after generating this many states.
    pub max_nodes: Option<usize>,
    /// Stop after this many milliseconds.
    pub timeout_ms: Option<f64>,
    /// Margin kept between every landing sole and the obstacles, metres.
    pub clearance: f64,
    /// How close the final body centre must be to the goal, metres.
    pub goal_tolerance: f64,
    /// How far the final heading may differ from a goal heading, radians.
    pub heading_tolerance: f64,
}

impl Default for AStarOptions {
    fn default() -> Self {
        Self {
            mode: AStarMode::AStar,
            heuristic: AStarHeuristic::Route,
            epsilon: 3.0,
            epsilon_step: 0.5,
            set: None,
            position_resolution: POSITION_RESOLUTION,
            heading_bins: HEADING_BINS,
            max_nodes: Some(5_000_000),
            timeout_ms: None,
            clearance: 0.03,
            goal_tolerance: 0.02,
            heading_tolerance: 0.0,
        }
    }
}

impl AStarOptions {
    /// Checks the lattice (a resolution of 1 mm to 1 m, 1 to 64 heading bins: the state key
    /// packs the bin in six bits), the budget and the margins.
    ///
    /// ```
    /// use footplan_core::planner::astar::AStarOptions;
    /// let o = AStarOptions { heading_bins: 65, ..Default::default() };
    /// assert!(o.validate().unwrap_err().to_string().contains("heading_bins"));
    /// let o = AStarOptions { epsilon: 0.5, ..Default::default() };
    /// assert!(o.validate().unwrap_err().to_string().contains("epsilon"));
    /// ```
    pub fn validate(&self) -> Result<(), PlanError> {
        let r = self.position_resolution;
        if !(r.is_finite() && (0.001..=1.0).contains(&r)) {
            return Err(PlanError::Config(format!("position_resolution must be within [0.001, 1] m, got {r}")));
        }
        if !(1..=64).contains(&self.heading_bins) {
            return Err(PlanError::Config(format!("heading_bins must be from 1 to 64, got {}", self.heading_bins)));
        }
        if !(self.epsilon.is_finite() && (1.0..=100.0).contains(&self.epsilon)) {
            return Err(PlanError::Config(format!("epsilon must be within [1, 100], got {}", self.epsilon)));
        }
        if !(self.epsilon_step.is_finite() && self.epsilon_step > 0.0) {
            return Err(PlanError::Config(format!("epsilon_step must be positive, got {}", self.epsilon_step)));
        }
        crate::planner::options::check_budget(self.max_nodes, self.timeout_ms)?;
        if !(self.clearance.is_finite() && self.clearance >= 0.0) {
            return Err(PlanError::Config(format!("clearance must be a non-negative number, got {}", self.clearance)));
        }
        if !(self.goal_tolerance.is_finite() && self.goal_tolerance > 0.0) {
            return Err(PlanError::Config(format!("goal_tolerance must be positive, got {}", self.goal_tolerance)));
        }
        crate::planner::options::check_heading_tolerance(self.heading_tolerance)?;
        Ok(())
    }
}
