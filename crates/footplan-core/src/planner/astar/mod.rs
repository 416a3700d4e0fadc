//! The section-2 baseline: a Kuffner/Chestnutt-style footstep planner. A fixed set of
//! statically stable swing-foot placements relative to the stance foot is expanded by A*
//! (or greedy best-first) search over a lattice of stance-foot states, every step lifted to
//! the fixed swing height of its posture, checked against the same scene, robot and rules
//! as the human-like planner ([`crate::collision::CollisionWorld`], [`crate::footstep::StepModel`]).
//!
//! The strong A* of issue 9: the heuristic is the 2D route's cost-to-go around the obstacles
//! (`heuristic`, [`AStarHeuristic::Route`]; [`AStarHeuristic::Euclidean`] keeps the straight
//! distance for the bench), and the search is anytime (ARA*-style): a first pass with the
//! heuristic weighted by [`AStarOptions::epsilon`] returns a plan quickly, later passes lower ε
//! to 1, reusing every cost found, and the plan's `stats.epsilon` / `stats.optimal` say what
//! was proven when the budget ended.
//!
//! Files: `options` (the A*'s own [`AStarOptions`]), `set` (the action set), `heuristic` (the
//! cost-to-go estimate), `freespace` (its free-floor table: the exact cost of turning, side
//! steps and the close, as a function of where the goal lies from the support foot), `headed`
//! (the same with the goal's heading relative to the support foot, for a goal with one), `cache`
//! (the process-wide cache both tables are kept in), `search`
//! (passes, state table, expansion, plan), `queue` (the open list), `clear` (the floor no
//! obstacle box meets, where a set step needs no collision query). Every step is judged by
//! the footstep kernel's [`crate::footstep::check_footstep`].
//!
//! Search layout: nodes live in an arena with parent ids; the open list (`queue`) holds
//! `(f, g, index)` entries in binary heaps bucketed by f, popped in one heap's order; a
//! hashed table maps each discretised state (stance-foot x, y at
//! [`AStarOptions::position_resolution`], heading in [`AStarOptions::heading_bins`] bins,
//! which foot) to its best node. Poses are kept exact (never snapped), so every returned
//! footstep is the pose that was checked. Expanding a node allocates nothing beyond the growth
//! of the arena, the open list and the table.
//!
//! ```
//! use footplan_core::planner::astar::{self, AStarOptions};
//! use footplan_core::planner::check_plan;
//! use footplan_core::scene::Scene;
//! let scene = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":1.0,"y":0.2},"obstacles":[]}"#).unwrap();
//! let model = footplan_core::robot::WalkingParams::example();
//! let plan = astar::plan(&scene, &model, &AStarOptions::default()).unwrap();
//! assert!(plan.found && plan.planner == "astar");
//! assert!(check_plan(&plan, &scene, &model, 0.02).is_ok());
//! ```

mod cache;
mod clear;
mod freespace;
mod headed;
mod heuristic;
mod options;
mod queue;
mod search;
mod set;
mod state;

pub use options::{AStarHeuristic, AStarMode, AStarOptions};
pub use set::{DEFAULT_SET_SIZE, FootstepSet, default_set};

use crate::collision::CollisionWorld;
use crate::footstep::{Plan, StepModel};
use crate::planner::options::PlanError;
use crate::scene::Scene;

/// Default edge of a lattice cell for the stance foot's position, metres.
///
/// ```
/// assert_eq!(footplan_core::planner::astar::POSITION_RESOLUTION, 0.01);
/// ```
pub const POSITION_RESOLUTION: f64 = 0.01;

/// Default number of heading bins of the lattice (over a full turn).
///
/// ```
/// assert_eq!(footplan_core::planner::astar::HEADING_BINS, 64);
/// ```
pub const HEADING_BINS: u32 = 64;

/// Runs the A* (or greedy best-first, per [`AStarOptions::mode`]) with the options' footstep
/// set, by default [`default_set`]. `opts.max_nodes` bounds the states generated and
/// `opts.timeout_ms` the wall-clock time. A* returns a plan only when it reached the goal.
/// Placements the model rejects for a stance foot, or whose sole overlaps the stance sole,
/// are skipped for that foot.
///
/// Statistics: `nodes` counts every state generated (the two roots, one per stance foot, each
/// accepted step, each complete closing), `expanded` the states taken off the open list,
/// `paths` is 1 for a found plan; there is no collision mesh (`mesh_lines` 0). `Plan::paths`
/// holds the one path's body-centre waypoints.
///
/// Anytime: with `opts.epsilon` above 1 the first pass returns a plan costing at most ε × the
/// optimum; each completed pass lowers ε (by `opts.epsilon_step`, or to the bound the incumbent
/// already proves) until the ε = 1 pass proves the optimum (`stats.optimal = true`,
/// `stats.epsilon = 1`). A budget that runs out after a plan was found returns that plan with
/// `status` `budget_exhausted`, `found` true, `optimal` false and the bound proven so far.
///
/// The end is exact: from every expanded stance near the goal the planner tries the two
/// steps into the goal's parallel stance (swing foot to its place, stance foot beside it,
/// facing the goal heading if one is given, else keeping the stance foot's heading), checked
/// like every other step; A* stops when such a complete plan is the cheapest open entry.
///
/// ```
/// use footplan_core::planner::astar::{plan, AStarMode, AStarOptions};
/// use footplan_core::{planner::PlanStatus, scene::Scene};
/// let scene = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":1.5,"y":0},"obstacles":[]}"#).unwrap();
/// let model = footplan_core::robot::WalkingParams::example();
/// let a = plan(&scene, &model, &AStarOptions::default()).unwrap();
/// let g = plan(&scene, &model, &AStarOptions { mode: AStarMode::Greedy, ..Default::default() }).unwrap();
/// assert_eq!(a.status, PlanStatus::Found);
/// assert!(g.found && a.cost <= g.cost);
/// assert!(plan(&scene, &model, &AStarOptions { heading_bins: 0, ..Default::default() }).is_err());
/// ```
pub fn plan(scene: &Scene, model: &dyn StepModel, opts: &AStarOptions) -> Result<Plan, PlanError> {
    opts.validate()?;
    Ok(match &opts.set {
        Some(set) => search::run(scene, model, opts, set),
        None => search::run(scene, model, opts, &default_set(model)),
    })
}

/// [`plan`] in a collision world already built for `scene` and `model` (the human-like chain
/// reuses its own); the budget starts now.
pub(crate) fn plan_in(
    scene: &Scene,
    world: &CollisionWorld,
    model: &dyn StepModel,
    opts: &AStarOptions,
) -> Result<Plan, PlanError> {
    opts.validate()?;
    let budget = crate::search::Budget::new(opts.max_nodes, opts.timeout_ms);
    Ok(match &opts.set {
        Some(set) => search::run_in(scene, world, model, opts, set, budget),
        None => search::run_in(scene, world, model, opts, &default_set(model), budget),
    })
}
