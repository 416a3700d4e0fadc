//! Planning from the feet where they are: the tree from the given stance, and the tree after
//! one step that brings a swing foot beside the other — the parallel normal stance the
//! chapter's tree starts from; the cheaper of those plans that is legal from the given feet as
//! a whole (and lifts the foot asked for first) is the answer. A stance in mid-stride on a
//! straight walk is continued without the settling step.

use std::time::Instant;

use super::{Leg, plan_leg, steps};
use crate::collision::CollisionWorld;
use crate::footstep::{PassOver, Plan, PlanStatus, Stance, StepKind, StepModel, StepRules, SwingPosture};
use crate::footstep::{check_footstep, check_plan_with};
use crate::geometry::{Foot, Pose2};
use crate::planner::options::PlanOptions;
use crate::scene::Scene;

/// The human-like tree from `scene`'s start feet (which it has: see [`super::plan`]).
pub(super) fn plan_from_feet(
    scene: &Scene,
    world: &CollisionWorld,
    model: &dyn StepModel,
    opts: &PlanOptions,
    started: Instant,
) -> Plan {
    let p = *model.params();
    let start = Stance::start_of(scene, p.stance_width);
    let feet = scene.start_feet(p.stance_width);
    let leg = |stance: Stance| Leg::to_goal(scene, stance);
    let legal = |plan: &Plan| check_plan_with(plan, scene, model, opts.goal_tolerance, opts.heading_tolerance).is_ok();
    let direct = plan_leg(world, model, opts, &leg(start), started);
    if direct.status == PlanStatus::BudgetExhausted && !direct.found {
        return direct;
    }
    let mut best = (direct.found && legal(&direct)).then_some(direct.clone());
    // The settling step: the first foot, or the one behind along the way to the goal first.
    let to_goal = scene.goal.position() - scene.start.position();
    let behind = |f: Foot| feet.foot(f).position().coords.dot(&to_goal);
    let trailing = if behind(Foot::Left) <= behind(Foot::Right) { Foot::Left } else { Foot::Right };
    let order = match feet.first_swing {
        Some(f) => [Some(f), None],
        None => [Some(trailing), Some(trailing.other())],
    };
    let rules = StepRules { sole_margin: Some(0.0), pass_over: PassOver::Nothing, check_area: true, lift: 0.0 };
    let mut nodes = direct.stats.nodes;
    for foot in order.into_iter().flatten() {
        let support = start.foot(foot.other());
        let beside = support.compose(&Pose2::new(0.0, foot.side() * p.stance_width, 0.0));
        let rel = support.relative(&beside);
        if check_footstep(world, model, &start, foot, &beside, Some(&rel), SwingPosture::Normal, &rules).is_err() {
            continue;
        }
        let mut settled = start;
        let mut first = Vec::with_capacity(1);
        steps::push(&mut first, &mut settled, foot, beside, StepKind::Straight, p.normal_swing_height);
        // The settled tree draws on what the direct one left of the node budget.
        let left = opts.max_nodes.map(|m| m.saturating_sub(nodes));
        if left == Some(0) {
            return best.unwrap_or_else(|| no_plan(&p, PlanStatus::BudgetExhausted, nodes, started, None));
        }
        let rest = plan_leg(world, model, &PlanOptions { max_nodes: left, ..*opts }, &leg(settled), started);
        nodes += rest.stats.nodes;
        if rest.status == PlanStatus::BudgetExhausted && !rest.found {
            return best.unwrap_or_else(|| no_plan(&p, PlanStatus::BudgetExhausted, nodes, started, None));
        }
        if !rest.found {
            continue;
        }
        let extra = first[0].cost;
        let mut out = rest;
        // The given feet open the plan, then the settling step, then the tree's steps.
        let mut footsteps = Vec::with_capacity(out.footsteps.len() + 1);
        footsteps.extend(start.initial_footsteps());
        footsteps.extend(first);
        footsteps.extend_from_slice(out.footsteps.get(2..).unwrap_or(&[]));
        out.footsteps = footsteps;
        out.cost += extra;
        for alt in &mut out.paths {
            alt.cost += extra;
        }
        out.stats.nodes = nodes + 1;
        if best.as_ref().is_none_or(|b| out.cost < b.cost) && legal(&out) {
            best = Some(out);
        }
    }
    if let Some(mut out) = best {
        out.stats.nodes = out.stats.nodes.max(nodes);
        out.stats.planning_time_ms = started.elapsed().as_secs_f64() * 1e3;
        return out;
    }
    let reason = match feet.first_swing {
        Some(f) => format!("no plan from the given feet that lifts the {} foot first", f.name()),
        None => "no plan from the given feet".to_string(),
    };
    no_plan(&p, PlanStatus::NoPath, nodes, started, Some(reason))
}

fn no_plan(
    p: &crate::robot::WalkingParams,
    status: PlanStatus,
    nodes: usize,
    started: Instant,
    reason: Option<String>,
) -> Plan {
    let mut out = Plan::empty("humanlike", p, status);
    out.stats.nodes = nodes;
    out.stats.planning_time_ms = started.elapsed().as_secs_f64() * 1e3;
    out.reason = reason;
    out
}
