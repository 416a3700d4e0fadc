//! The dispatcher over the footstep planners, siblings that never import it: the human-like
//! planner of the chapter (sections 3–5, `humanlike`) and the A* / greedy baseline
//! ([`astar`], with its own options). [`plan`] runs the one [`PlanOptions`] chooses. The plan
//! types live in [`crate::footstep`] and are re-exported here.

pub mod astar;
mod humanlike;
mod options;

pub use options::{PlanError, PlanOptions, PlannerKind, SearchMode};

use crate::collision::CollisionWorld;
pub use crate::footstep::{
    AlternativePath, Footstep, Plan, PlanMethod, PlanStats, PlanStatus, RobotStepModel, RobotSummary, Stance, StepKind,
    StepModel, check_plan, check_plan_with,
};
use crate::scene::Scene;
use crate::search::{Budget, PlanBuilder};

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
    crate::footstep::check_start(scene, model)?;
    let mut plan = match opts.planner {
        PlannerKind::HumanLike => human_like(scene, model, opts)?,
        PlannerKind::AStar => astar::plan(scene, model, &astar_options(opts, astar::AStarMode::AStar))?,
        PlannerKind::Greedy => astar::plan(scene, model, &astar_options(opts, astar::AStarMode::Greedy))?,
    };
    name_the_ground(&mut plan, opts);
    Ok(plan)
}

/// A plan without a path says why, unless the search that stopped already did (a no-plan
/// answer is a claim, and this is its ground): which budget ran out — the caller's time
/// limit, the caller's node budget, or the cap of the A* that ends the human-like chain — or,
/// with no budget spent, which searches came up empty.
fn name_the_ground(plan: &mut Plan, opts: &PlanOptions) {
    if plan.found || plan.reason.is_some() {
        return;
    }
    let (ms, nodes) = (plan.stats.planning_time_ms, plan.stats.nodes);
    // The answer is the A* at the end of the human-like chain: the tree and the guided walks
    // came first and found nothing.
    let chain_astar = plan.stats.method == Some(PlanMethod::AStar) && opts.planner == PlannerKind::HumanLike;
    const BEFORE_THE_ASTAR: &str = "the chapter's tree and the route-guided walks found no way, and the A* after them";
    let what = match (plan.status, opts.planner) {
        (PlanStatus::BudgetExhausted, _) => match (opts.timeout_ms, opts.max_nodes) {
            (Some(t), _) if ms >= t => format!("the time limit of {t} ms ran out"),
            (_, m) if chain_astar && m.is_none_or(|m| nodes < m) => {
                format!("{BEFORE_THE_ASTAR} ran out of its {FALLBACK_ASTAR_NODES} states")
            }
            (_, Some(m)) => format!("the node budget of {m} ran out"),
            (_, None) => "planning was cancelled or a budget ran out".to_string(),
        },
        (PlanStatus::NoPath, _) if chain_astar => {
            format!("{BEFORE_THE_ASTAR} reached every state it could without reaching the goal")
        }
        (PlanStatus::NoPath, PlannerKind::HumanLike) if !opts.fallback => {
            "the chapter's tree found no way (the fallback to the route-guided walks and the A* is off)".to_string()
        }
        (PlanStatus::NoPath, PlannerKind::HumanLike) => {
            "the chapter's tree and the route-guided walks found no way".to_string()
        }
        (PlanStatus::NoPath, PlannerKind::AStar | PlannerKind::Greedy) => {
            "the search reached every lattice state it could without reaching the goal".to_string()
        }
        _ => return,
    };
    plan.reason = Some(format!("{what} ({nodes} nodes, {ms:.0} ms)"));
}

/// The chapter tree's share of the node budget (footsteps generated) when the fallbacks are on.
/// The trees of the bundled and the batch rooms stay far below it.
const TREE_SHARE: usize = 250_000;

/// How many times the nodes of the walk in hand the guided walks that can only better it may
/// spend together (the bare guide's narrow legs, then its widening ones) before they are given
/// up. In the batch's rooms (seeds 1, 7, 23) the bare walks that bettered a roomy one spent up
/// to 15× the roomy walk's nodes, both walks counted; the slowest that failed, 40× and more.
const SPECULATIVE_SHARE: usize = 16;

/// Node budget of the A* at the end of the human-like chain (at most the caller's).
const FALLBACK_ASTAR_NODES: usize = 300_000;

/// The human-like chain: the chapter's tree toward the goal; where it holds no way (and
/// `opts.fallback`), the 2D route — an enclosed goal or start ends the run with status
/// `enclosed` and the obstacles named — then the tree leg by leg at the route's corners, then
/// the A* on a modest budget. With `opts.fallback`, a trip of [`humanlike::LONG_TRIP_M`] or
/// more is first walked leg by leg along the route (the tree toward the goal follows if that
/// fails). `stats.method` says which answered.
fn human_like(scene: &Scene, model: &dyn StepModel, opts: &PlanOptions) -> crate::Result<Plan> {
    use crate::route::{Margins, Route, RouteError, RouteOptions, WALKABLE_EXTRA};
    let memo = crate::footstep::Memoized::new(model);
    let model: &dyn StepModel = &memo;
    let started = std::time::Instant::now();
    let params = model.params();
    // The index is built once for the tree, the guided legs and the A*, inside the budget.
    let mut budget = Budget::starting_at(opts.max_nodes, opts.timeout_ms, started);
    let Some(world) = CollisionWorld::build_until(scene, params, || budget.check(0, true)) else {
        return Ok(PlanBuilder::stopped_indexing("humanlike", params, &budget, scene.obstacles.len()));
    };
    let elapsed = |mut p: Plan, nodes: usize| {
        p.stats.planning_time_ms = started.elapsed().as_secs_f64() * 1e3;
        // The plan's node count is the whole chain's: the budget it was held to.
        p.stats.nodes = nodes;
        p
    };
    // The route gets what is left of the time budget.
    let left = || opts.timeout_ms.map(|t| (t - started.elapsed().as_secs_f64() * 1e3).max(0.001));
    // The default corridor stays: the corners depend on it (the descent picks among the nodes
    // it settles, and the string-pulling sees only the tiles it rasterises).
    let route_opts = || RouteOptions { timeout_ms: left(), ..RouteOptions::for_params(params) };
    // The route, planned once when the chain first needs it: `Err` holds the enclosure's
    // plan, `Ok(None)` a route that ran out or could not be built (it proves nothing).
    let plan_route = || match Route::plan(scene, params, &route_opts()) {
        Ok(r) => Ok(Some(r)),
        Err(e @ RouteError::Enclosed { .. }) => {
            let mut p = Plan::empty("humanlike", params, PlanStatus::Enclosed);
            p.reason = Some(e.to_string());
            Err(Box::new(p))
        }
        Err(_) => Ok(None),
    };
    let mut route: Option<Option<Route>> = None;
    // Nodes spent so far, by every search of the chain.
    let mut used = 0;
    let long = (scene.goal.position() - scene.start.position()).norm() >= humanlike::LONG_TRIP_M;
    if opts.fallback && long {
        let r = match plan_route() {
            Ok(r) => r,
            Err(p) => return Ok(elapsed(*p, 0)),
        };
        if let Some(r) = &r {
            match humanlike::plan_long_walk(scene, &world, model, opts, r, started) {
                humanlike::Guided::Found(p) => {
                    let nodes = p.stats.nodes;
                    return Ok(elapsed(*p, nodes));
                }
                humanlike::Guided::Failed { nodes } => used = nodes,
                humanlike::Guided::Budget { nodes } => {
                    return Ok(elapsed(Plan::empty("humanlike", params, PlanStatus::BudgetExhausted), nodes));
                }
            }
        }
        route = Some(r);
    }
    // With the fallbacks on, the tree gets a share of the node budget: obstacles that touch
    // (a wall of boxes) multiply its branches, and the route-guided legs walk round them as one.
    let left_nodes = opts.max_nodes.map(|m| m.saturating_sub(used));
    let share = opts.fallback.then_some(TREE_SHARE).filter(|&s| left_nodes.is_none_or(|m| s < m));
    let tree_opts = PlanOptions { max_nodes: share.or(left_nodes), ..*opts };
    let mut tree = humanlike::plan(scene, &world, model, &tree_opts, started);
    // A search cut short by the caller's budget proves nothing, and leaves nothing for the
    // fallbacks; one cut short by its share hands over to them.
    let out_of_share = share.is_some() && !budget.interrupted();
    if tree.found || !opts.fallback || (tree.status == PlanStatus::BudgetExhausted && !out_of_share) {
        return Ok(tree);
    }
    used += tree.stats.nodes;
    // The guide keeps the walkable test's extra berth where the room allows (a route at the bare
    // berth threads gaps the tree cannot walk with its clearance), else the bare one. A roomy
    // route also shows that the goal is not enclosed (its free floor lies within the bare
    // route's), so the bare route is planned only when the roomy one fails or its walks do.
    let ropts = route_opts();
    let m = ropts.margins;
    let roomy_opts =
        RouteOptions { margins: Margins { low: m.low + WALKABLE_EXTRA, tall: m.tall + WALKABLE_EXTRA }, ..ropts };
    let roomy = Route::plan(scene, params, &roomy_opts).ok();
    let mut bare = route;
    // Both guides first with legs that do not widen (a leg that finds no way gives its turn to
    // the next target, quicker than searching it out three times), then, if those walks fail,
    // with legs that do. Where the roomy guide's walk succeeds and the bare route is shorter
    // by more than a step (it threads a gap the roomy one walks round), the bare guide is walked
    // too — with widening legs as well if the narrow ones fail it — and the cheaper walk kept:
    // either may be the dearer one.
    let mut walked: Option<Box<Plan>> = None;
    let mut bare_failed = false;
    // Nodes the walks after the one in hand have spent.
    let mut speculative = 0;
    for widen in [false, true].into_iter().filter(|&w| !w || opts.widen) {
        for roomy_guide in [true, false] {
            let guide = if roomy_guide {
                // Walked already, by narrower legs.
                if walked.is_some() {
                    continue;
                }
                let Some(r) = &roomy else { continue };
                r
            } else {
                if bare.is_none() {
                    bare = Some(match plan_route() {
                        Ok(r) => r,
                        // A walk along the roomy route already answers: nothing is enclosed.
                        Err(_) if walked.is_some() => None,
                        Err(mut p) => {
                            p.stats = std::mem::take(&mut tree.stats);
                            return Ok(elapsed(*p, used));
                        }
                    });
                }
                let Some(Some(r)) = &bare else { continue };
                if walked.is_some() && roomy.as_ref().is_some_and(|w| r.length() + params.max_step_length >= w.length())
                {
                    continue;
                }
                r
            };
            let left = PlanOptions { max_nodes: opts.max_nodes.map(|m| m.saturating_sub(used)), widen, ..*opts };
            // A walk after one in hand only tries to better it: it may spend a few times what
            // that walk spent (a bare guide through a gap the legs cannot walk fails slowly,
            // leg after leg).
            let give_up =
                walked.as_ref().map(|w| (SPECULATIVE_SHARE * w.stats.nodes.max(1)).saturating_sub(speculative));
            if give_up == Some(0) {
                continue;
            }
            match humanlike::plan_guided(scene, &world, model, &left, guide, started, give_up) {
                humanlike::Guided::Found(p) => {
                    used += p.stats.nodes;
                    let best = match walked.take() {
                        Some(first) if first.cost <= p.cost => first,
                        Some(_) | None => p,
                    };
                    if !roomy_guide {
                        return Ok(elapsed(*best, used));
                    }
                    walked = Some(best);
                }
                humanlike::Guided::Budget { nodes } => {
                    if let Some(first) = walked {
                        return Ok(elapsed(*first, used + nodes));
                    }
                    let mut p = Plan::empty("humanlike", params, PlanStatus::BudgetExhausted);
                    p.stats = std::mem::take(&mut tree.stats);
                    return Ok(elapsed(p, used + nodes));
                }
                humanlike::Guided::Failed { nodes } => {
                    used += nodes;
                    if walked.is_some() {
                        speculative += nodes;
                    }
                    bare_failed |= !roomy_guide;
                }
            }
        }
        // With a walk in hand, the widening pass is only for a bare guide the narrow legs failed.
        if walked.is_some() && (widen || !opts.widen || !bare_failed) {
            break;
        }
    }
    if let Some(first) = walked {
        return Ok(elapsed(*first, used));
    }
    // The A* gets what the tree and the legs left of the node budget (at most its own cap).
    let nodes = opts.max_nodes.map_or(FALLBACK_ASTAR_NODES, |n| n.saturating_sub(used).clamp(1, FALLBACK_ASTAR_NODES));
    let a_opts = astar::AStarOptions {
        max_nodes: Some(nodes),
        timeout_ms: left(),
        ..astar_options(opts, astar::AStarMode::AStar)
    };
    let mut p = astar::plan_in(scene, &world, model, &a_opts)?;
    p.planner = "humanlike".into();
    p.stats.method = Some(PlanMethod::AStar);
    let nodes = p.stats.nodes + used;
    Ok(elapsed(p, nodes))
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
        heading_tolerance: opts.heading_tolerance,
        ..Default::default()
    }
}
