//! Compatibility paths of the A* baseline, which now lives in [`crate::planner::astar`] with
//! its own [`AStarOptions`]: `plan` and `plan_with_set` here take the shared
//! [`PlanOptions`] and a `greedy` flag, as before.
//!
//! ```
//! use footplan_core::baseline;
//! use footplan_core::planner::PlanOptions;
//! use footplan_core::scene::Scene;
//! let scene = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":1.0,"y":0.2},"obstacles":[]}"#).unwrap();
//! let plan = baseline::plan(&scene, &footplan_core::robot::WalkingParams::example(), &PlanOptions::default(), false);
//! assert!(plan.found && plan.planner == "astar");
//! ```

pub use crate::footstep::{EXTENDED_FORWARD, step_kind};
pub use crate::planner::astar::{
    AStarMode, AStarOptions, DEFAULT_SET_SIZE, FootstepSet, HEADING_BINS, POSITION_RESOLUTION, default_set,
};

use crate::footstep::{Plan, PlanStatus, StepModel};
use crate::planner::{PlanOptions, astar, astar_options};
use crate::scene::Scene;

/// The A* (greedy best-first when `greedy`) with the [`default_set`], budget and margins
/// from `opts` (assumed validated).
///
/// ```
/// use footplan_core::{baseline, planner::PlanOptions, scene::Scene};
/// let scene = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":1.0,"y":0},"obstacles":[]}"#).unwrap();
/// let g = baseline::plan(&scene, &footplan_core::robot::WalkingParams::example(), &PlanOptions::default(), true);
/// assert_eq!(g.planner, "greedy");
/// ```
pub fn plan(scene: &Scene, model: &dyn StepModel, opts: &PlanOptions, greedy: bool) -> Plan {
    run(scene, model, opts, greedy, None)
}

/// [`plan`] with a caller-chosen footstep set.
///
/// ```
/// use footplan_core::baseline::{plan_with_set, FootstepSet};
/// use footplan_core::geometry::Pose2;
/// use footplan_core::planner::PlanOptions;
/// use footplan_core::scene::Scene;
/// let p = footplan_core::robot::WalkingParams::example();
/// let scene = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":1.0,"y":0},"obstacles":[]}"#).unwrap();
/// let set = FootstepSet::new(vec![Pose2::new(p.max_step_length, -p.stance_width, 0.0)]);
/// let plan = plan_with_set(&scene, &p, &PlanOptions::default(), false, &set);
/// assert!(plan.found);
/// ```
pub fn plan_with_set(
    scene: &Scene,
    model: &dyn StepModel,
    opts: &PlanOptions,
    greedy: bool,
    set: &FootstepSet,
) -> Plan {
    run(scene, model, opts, greedy, Some(set.clone()))
}

fn run(scene: &Scene, model: &dyn StepModel, opts: &PlanOptions, greedy: bool, set: Option<FootstepSet>) -> Plan {
    let mode = if greedy { AStarMode::Greedy } else { AStarMode::AStar };
    let a = AStarOptions { set, ..astar_options(opts, mode) };
    // Options from a validated `PlanOptions` are valid; an invalid one plans nothing.
    astar::plan(scene, model, &a).unwrap_or_else(|_| Plan::empty(mode.name(), model.params(), PlanStatus::NoPath))
}
