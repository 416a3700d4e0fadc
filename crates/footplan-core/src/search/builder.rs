//! Turns a search's result into a [`Plan`]: the initial feet, the status, the statistics.

use crate::footstep::{AlternativePath, Footstep, Plan, PlanStats, PlanStatus, Stance};
use crate::robot::WalkingParams;
use crate::search::{Budget, Exhausted};

/// Builds the plan of one planning run.
///
/// ```
/// use footplan_core::footstep::{PlanStats, PlanStatus, Stance};
/// use footplan_core::geometry::Pose2;
/// use footplan_core::search::{Budget, PlanBuilder};
/// let p = footplan_core::robot::WalkingParams::example();
/// let mut b = PlanBuilder::new("astar", &p);
/// b.found(&Stance::from_body(&Pose2::default(), p.stance_width), 0);
/// let plan = b.finish(&Budget::new(None, None), PlanStats::default());
/// assert_eq!(plan.status, PlanStatus::Found);
/// assert_eq!(plan.footsteps.len(), 2);
/// ```
#[derive(Debug, Clone)]
pub struct PlanBuilder {
    plan: Plan,
}

impl PlanBuilder {
    /// A plan of `planner` that found nothing yet.
    ///
    /// ```
    /// let b = footplan_core::search::PlanBuilder::new("humanlike", &footplan_core::robot::WalkingParams::example());
    /// assert!(b.paths().is_empty());
    /// ```
    pub fn new(planner: &str, params: &WalkingParams) -> Self {
        Self { plan: Plan::empty(planner, params, PlanStatus::NoPath) }
    }

    /// Marks the plan found at `cost` from the `start` stance, whose two feet open the
    /// footsteps; returns the footsteps for the planner to extend.
    ///
    /// ```
    /// # use footplan_core::{footstep::Stance, geometry::Pose2};
    /// let p = footplan_core::robot::WalkingParams::example();
    /// let mut b = footplan_core::search::PlanBuilder::new("astar", &p);
    /// assert_eq!(b.found(&Stance::from_body(&Pose2::default(), 0.16), 3).len(), 2);
    /// ```
    pub fn found(&mut self, start: &Stance, cost: u32) -> &mut Vec<Footstep> {
        let plan = &mut self.plan;
        plan.found = true;
        plan.cost = cost;
        plan.footsteps.clear();
        plan.footsteps.extend(start.initial_footsteps());
        &mut plan.footsteps
    }

    /// Replaces the plan's cost (a later pass improved it).
    ///
    /// ```
    /// let mut b = footplan_core::search::PlanBuilder::new("humanlike", &footplan_core::robot::WalkingParams::example());
    /// b.set_cost(4);
    /// ```
    pub fn set_cost(&mut self, cost: u32) {
        self.plan.cost = cost;
    }

    /// The alternatives reported with the plan.
    ///
    /// ```
    /// let mut b = footplan_core::search::PlanBuilder::new("humanlike", &footplan_core::robot::WalkingParams::example());
    /// b.paths_mut().push(footplan_core::footstep::AlternativePath { cost: 1, best: true, waypoints: vec![] });
    /// assert_eq!(b.paths().len(), 1);
    /// ```
    pub fn paths_mut(&mut self) -> &mut Vec<AlternativePath> {
        &mut self.plan.paths
    }

    /// The alternatives so far.
    ///
    /// ```
    /// # let b = footplan_core::search::PlanBuilder::new("humanlike", &footplan_core::robot::WalkingParams::example());
    /// assert!(b.paths().is_empty());
    /// ```
    pub fn paths(&self) -> &[AlternativePath] {
        &self.plan.paths
    }

    /// The plan, its status from the budget (a run that ran out reports so even with a plan:
    /// the best found so far), `stats` with the planning time read from the budget's clock.
    ///
    /// ```
    /// use footplan_core::footstep::{PlanStats, PlanStatus};
    /// use footplan_core::search::{Budget, PlanBuilder};
    /// let b = PlanBuilder::new("greedy", &footplan_core::robot::WalkingParams::example());
    /// assert_eq!(b.finish(&Budget::new(None, None), PlanStats::default()).status, PlanStatus::NoPath);
    /// ```
    pub fn finish(self, budget: &Budget, stats: PlanStats) -> Plan {
        self.finish_inner(budget, stats)
    }

    /// The plan of a run whose budget ran out (or was cancelled) while the scene's
    /// `obstacles` were being indexed, before any search: no plan, and the reason says so.
    ///
    /// ```
    /// use footplan_core::footstep::PlanStatus;
    /// use footplan_core::search::{Budget, Exhausted, PlanBuilder};
    /// let mut b = Budget::new(None, Some(1.0));
    /// b.mark(Exhausted::Time);
    /// let p = PlanBuilder::stopped_indexing("astar", &footplan_core::robot::WalkingParams::example(), &b, 20_000);
    /// assert_eq!(p.status, PlanStatus::BudgetExhausted);
    /// assert!(p.reason.unwrap().contains("20000 obstacles"));
    /// ```
    pub fn stopped_indexing(planner: &str, params: &WalkingParams, budget: &Budget, obstacles: usize) -> Plan {
        let mut plan = Self::new(planner, params).finish_inner(budget, PlanStats::default());
        let what = match budget.exhausted() {
            Some(Exhausted::Cancelled) => "planning was cancelled",
            Some(Exhausted::Nodes) => "the node budget ran out",
            _ => "the time budget ran out",
        };
        plan.reason = Some(format!("{what} while indexing the scene's {obstacles} obstacles"));
        plan
    }

    fn finish_inner(self, budget: &Budget, stats: PlanStats) -> Plan {
        let mut plan = self.plan;
        plan.status = match (budget.exhausted().is_some(), plan.found) {
            (true, _) => PlanStatus::BudgetExhausted,
            (false, true) => PlanStatus::Found,
            (false, false) => PlanStatus::NoPath,
        };
        plan.stats = PlanStats { planning_time_ms: budget.elapsed_ms(), ..stats };
        plan
    }
}
