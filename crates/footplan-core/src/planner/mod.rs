//! The dispatcher over the footstep planners, siblings that never import it: the human-like
//! planner of the chapter (sections 3–5, `humanlike`) and the A* / greedy baseline
//! ([`astar`], with its own options). [`plan`] runs the one [`PlanOptions`] chooses. The plan
//! types live in [`crate::footstep`] and are re-exported here.

pub mod astar;
mod humanlike;
mod options;

pub use options::{PlanError, PlanOptions, PlannerKind, SearchMode};

pub use crate::footstep::{
    AlternativePath, Footstep, Plan, PlanStats, PlanStatus, RobotStepModel, RobotSummary, Stance, StepKind, StepModel,
    check_plan,
};
use crate::scene::Scene;

/// Plans footsteps through `scene` for the robot described by any [`StepModel`].
///
/// Validates the options and the scene against the robot (start and goal stances clear of
/// obstacles) first; a plan that is not found is still `Ok` with `found == false`.
///
/// ```
/// use footplan_core::planner::{plan_with_model, PlanOptions};
/// use footplan_core::scene::Scene;
/// let scene = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":2,"y":0},
///   "obstacles":[{"id":1,"corners":[[1,-0.2],[1.3,-0.2],[1.3,0.2],[1,0.2]],"height":0.3}]}"#).unwrap();
/// let params = footplan_core::robot::WalkingParams::example();
/// let p = plan_with_model(&scene, &params, &PlanOptions::default()).unwrap();
/// assert!(p.found);
/// assert_eq!(p.cost, p.footsteps.iter().map(|f| f.cost).sum::<u32>());
/// ```
pub fn plan_with_model(scene: &Scene, model: &dyn StepModel, opts: &PlanOptions) -> crate::Result<Plan> {
    opts.validate()?;
    model.params().validate().map_err(PlanError::Config)?;
    scene.validate_for(model.params())?;
    let plan = match opts.planner {
        PlannerKind::HumanLike => humanlike::plan(scene, model, opts),
        PlannerKind::AStar => astar::plan(scene, model, &astar_options(opts, astar::AStarMode::AStar))?,
        PlannerKind::Greedy => astar::plan(scene, model, &astar_options(opts, astar::AStarMode::Greedy))?,
    };
    Ok(plan)
}

/// Plans footsteps through `scene` for `robot`, whose stepping areas decide every placement.
///
/// ```
/// use footplan_core::planner::{plan, PlanOptions};
/// use footplan_core::robot::Robot;
/// use footplan_core::scene::Scene;
/// let scene = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":2,"y":0.5},"obstacles":[]}"#).unwrap();
/// let p = plan(&scene, &Robot::saika3().unwrap(), &PlanOptions::default()).unwrap();
/// assert!(p.found);
/// ```
pub fn plan(scene: &Scene, robot: &crate::robot::Robot, opts: &PlanOptions) -> crate::Result<Plan> {
    plan_with_model(scene, &RobotStepModel::new(robot)?, opts)
}

/// The A*'s options for a run through [`plan`]: the budget and margins of `opts`, the default
/// footstep set and lattice (the human-like fields of `opts` do not apply to it).
///
/// ```
/// use footplan_core::planner::{astar::AStarMode, astar_options, PlanOptions};
/// let o = astar_options(&PlanOptions { clearance: 0.05, ..Default::default() }, AStarMode::Greedy);
/// assert_eq!((o.clearance, o.mode), (0.05, AStarMode::Greedy));
/// ```
pub fn astar_options(opts: &PlanOptions, mode: astar::AStarMode) -> astar::AStarOptions {
    astar::AStarOptions {
        mode,
        max_nodes: opts.max_nodes,
        timeout_ms: opts.timeout_ms,
        clearance: opts.clearance,
        goal_tolerance: opts.goal_tolerance,
        ..Default::default()
    }
}
