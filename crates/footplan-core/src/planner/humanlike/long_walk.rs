//! Long walks: the chapter's tree leg by leg at points along the 2D route.
//!
//! The tree's search grows faster than the trip: every obstacle that hinders the walk toward
//! the goal multiplies the alternatives, and a walk across a hall meets far more of them than
//! the chapter's rooms. Corner to corner through a 50 m room of 2,000 obstacles the tree
//! toward the goal spends 45,635 footsteps (95 ms). A person crossing such a hall heads for
//! a point down the way they mean to go and plans the next few metres there; so here the tree
//! walks at points [`LEG_M`] apart along the route (pushed off the obstacles' berths, as the
//! guided targets are), arriving within half a step and without a heading of its own, each
//! leg from the stance the last one left: 2,243 footsteps (14 ms) there, for a plan 3 % dearer.
//! Legs end where the route says rather than where the tree would turn, which costs up to a
//! tenth more on trips of 15–20 m, so only trips of [`LONG_TRIP_M`] or more are walked so.
//! A leg that finds no way is tried at the next point on, then at the point halfway to it; if
//! none answers, the long walk gives up and the chain's tree toward the goal runs as for any
//! trip.

use super::guided::{Guided, Walked, append_leg, final_stance, free_targets, joined};
use super::*;
use crate::route::{Margins, Route};

/// Length of one leg, metres: the size of the chapter's rooms (Figs. 11–15 are about 6 m
/// across), where its tree is at home.
pub(crate) const LEG_M: f64 = 6.0;

/// Trips at least this long (start to goal, straight) are walked leg by leg: five legs, past
/// which the tree toward the goal costs tens of milliseconds and more.
pub(crate) const LONG_TRIP_M: f64 = 5.0 * LEG_M;

/// Points `spacing` apart along the route's polyline, the goal last and exact.
fn along(route: &Route, spacing: f64) -> Vec<Point2<f64>> {
    let c = route.corners();
    let Some(&goal) = c.last() else { return Vec::new() };
    // Bounded by the route's length (itself bounded by the route's search area).
    let n = (route.length() / spacing).ceil().clamp(1.0, 1e5) as usize;
    let step = route.length() / n as f64;
    let mut out = Vec::with_capacity(n);
    let (mut want, mut walked) = (step, 0.0);
    for w in c.windows(2) {
        let len = (w[1] - w[0]).norm();
        while out.len() + 1 < n && want <= walked + len {
            let t = if len > EPS { (want - walked) / len } else { 1.0 };
            out.push(w[0] + (w[1] - w[0]) * t.clamp(0.0, 1.0));
            want += step;
        }
        walked += len;
    }
    out.push(goal);
    out
}

/// The long walk of `scene` along `route`, the budget counted from `started`: the plan, or
/// the nodes spent when a leg found no way (the caller plans otherwise) or the budget ran out.
pub(crate) fn plan_long_walk(
    scene: &Scene,
    world: &CollisionWorld,
    model: &dyn StepModel,
    opts: &PlanOptions,
    route: &Route,
    started: Instant,
) -> Guided {
    let p = *model.params();
    let mut targets = along(route, LEG_M);
    free_targets(world, &p, &Margins::berths(&p), opts.clearance + 0.02, &mut targets);
    let Some(last) = targets.len().checked_sub(1) else { return Guided::Failed { nodes: 0 } };
    let tolerance = opts.goal_tolerance.max(0.5 * p.max_step_length).min(1.0);
    let mut stance = Stance::start_of(scene, p.stance_width);
    let mut footsteps: Vec<Footstep> = Vec::new();
    let mut waypoints = vec![[scene.start.x, scene.start.y]];
    let (mut cost, mut nodes, mut expanded) = (0u32, 0usize, 0usize);
    let mut next = 0;
    // Each leg reaches a target or halves the way to one; halving stops mattering within
    // a few legs, so the count is bounded by the targets.
    let max_legs = 4 * (last + 1) + 8;
    for _ in 0..max_legs {
        let here = stance.body().position();
        // The next point, the one after it, and the point halfway to the next.
        let mid = here + (targets[next] - here) / 2.0;
        let after = (next + 1).min(last);
        let tries = [(targets[next], Some(next)), (targets[after], Some(after)), (mid, None)];
        let mut reached = None;
        for (k, &(goal, index)) in tries.iter().enumerate() {
            if k == 1 && index == Some(next) {
                continue;
            }
            let is_goal = index == Some(last);
            let left = opts.max_nodes.map(|m| m.saturating_sub(nodes));
            if left == Some(0) {
                return Guided::Budget { nodes };
            }
            let leg_opts = if is_goal {
                PlanOptions { max_nodes: left, ..*opts }
            } else {
                PlanOptions { max_nodes: left, goal_tolerance: tolerance, ..*opts }
            };
            let goal_theta = if is_goal { scene.goal.theta } else { None };
            let leg = Leg { start: stance, start_xy: [here.x, here.y], goal, goal_theta };
            let plan = plan_leg(world, model, &leg_opts, &leg, started);
            nodes += plan.stats.nodes;
            expanded += plan.stats.expanded;
            if plan.status == crate::footstep::PlanStatus::BudgetExhausted && !plan.found {
                return Guided::Budget { nodes };
            }
            if plan.found {
                reached = Some((plan, index));
                break;
            }
        }
        let Some((plan, index)) = reached else { return Guided::Failed { nodes } };
        let Some(end) = final_stance(&plan.footsteps) else { return Guided::Failed { nodes } };
        append_leg(&mut footsteps, &mut waypoints, &plan);
        cost += plan.cost;
        stance = end;
        if index == Some(last) {
            return joined(scene, model, opts, started, Walked { footsteps, waypoints, cost, nodes, expanded });
        }
        // A halfway point leaves the next target as it was.
        if let Some(i) = index {
            next = i + 1;
        }
    }
    Guided::Failed { nodes }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn points_along_the_route_are_evenly_spaced_and_end_at_the_goal() {
        let scene = Scene::from_json(
            r#"{"start":{"x":0,"y":0},"goal":{"x":20,"y":0},
            "obstacles":[{"id":1,"corners":[[9.5,-1],[10.5,-1],[10.5,1],[9.5,1]],"height":1.0}]}"#,
        )
        .unwrap();
        let p = WalkingParams::example();
        let route = Route::plan(&scene, &p, &crate::route::RouteOptions::for_params(&p)).unwrap();
        let pts = along(&route, LEG_M);
        assert_eq!(pts.len(), (route.length() / LEG_M).ceil() as usize);
        assert_eq!(pts.last(), Some(&scene.goal.position()));
        let mut from = scene.start.position();
        for q in &pts {
            let d = (q - from).norm();
            assert!(d <= route.length() / pts.len() as f64 + 1e-9, "{d}");
            from = *q;
        }
    }
}
