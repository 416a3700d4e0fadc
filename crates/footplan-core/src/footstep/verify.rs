//! An independent checker of a plan's physical invariants, used by the tests of every planner
//! and available to users who build or edit plans themselves.

use crate::collision::CollisionWorld;
use crate::footstep::{
    PassOver, Plan, Stance, StepKind, StepModel, StepRules, SwingPosture, Violation, check_footstep,
};
use crate::geometry::{Foot, wrap_angle};
use crate::scene::Scene;

/// Checks every invariant a returned plan must satisfy; the error names the first violation.
///
/// For a found plan: the first two footsteps are the start stance's feet; no sole overlaps an
/// obstacle; a swing foot passes over an obstacle only in an enhanced step, and only over a
/// type-1 obstacle lower than its swing height; the soles never overlap each other; every
/// placement lies in the model's usable stepping area (enhanced for enhanced steps) relative to
/// the stance foot; the arms clear every type-3 obstacle at every stance; the final stance is
/// within `goal_tolerance` of the goal (and faces its heading if given, within 1e-6 rad: see
/// [`check_plan_with`] for a heading tolerance); the cost is the sum of the step costs; no
/// listed alternative is cheaper than the chosen path; with start feet, the first step lifts
/// the foot they name.
///
/// ```
/// use footplan_core::planner::{check_plan, plan_with_model, PlanOptions};
/// use footplan_core::scene::Scene;
/// let scene = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":1.5,"y":0.3},"obstacles":[]}"#).unwrap();
/// let model = footplan_core::robot::WalkingParams::example();
/// let mut p = plan_with_model(&scene, &model, &PlanOptions::default()).unwrap();
/// assert!(check_plan(&p, &scene, &model, 0.02).is_ok());
/// p.cost += 1;
/// assert!(check_plan(&p, &scene, &model, 0.02).unwrap_err().contains("cost"));
/// ```
pub fn check_plan(plan: &Plan, scene: &Scene, model: &dyn StepModel, goal_tolerance: f64) -> Result<(), String> {
    check_plan_with(plan, scene, model, goal_tolerance, 0.0)
}

/// [`check_plan`] with the final heading allowed to miss a goal heading by up to
/// `heading_tolerance` radians (plus 1e-6), as `PlanOptions::heading_tolerance` lets a planner.
///
/// ```
/// use footplan_core::planner::{check_plan, check_plan_with, plan_with_model, PlanOptions};
/// use footplan_core::scene::Scene;
/// let scene = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":1.5,"y":0,"theta":0.3},"obstacles":[]}"#).unwrap();
/// let model = footplan_core::robot::WalkingParams::example();
/// let opts = PlanOptions { heading_tolerance: 0.3, ..Default::default() };
/// let p = plan_with_model(&scene, &model, &opts).unwrap();
/// assert!(check_plan_with(&p, &scene, &model, 0.02, 0.3).is_ok());
/// assert!(check_plan(&p, &scene, &model, 0.02).unwrap_err().contains("final heading"));
/// ```
pub fn check_plan_with(
    plan: &Plan,
    scene: &Scene,
    model: &dyn StepModel,
    goal_tolerance: f64,
    heading_tolerance: f64,
) -> Result<(), String> {
    if !plan.found {
        return if plan.footsteps.is_empty() {
            Ok(())
        } else {
            Err("a plan that was not found lists footsteps".into())
        };
    }
    let p = model.params();
    let world = CollisionWorld::new(scene, p);
    let steps = &plan.footsteps;
    if steps.len() < 2 || steps[0].kind != StepKind::Initial || steps[1].kind != StepKind::Initial {
        return Err("the first two footsteps must be the initial feet".into());
    }
    let start = Stance::start_of(scene, p.stance_width);
    let mut st = start;
    for s in &steps[..2] {
        let expect = start.foot(s.foot);
        if (s.pose.position() - expect.position()).norm() > 1e-9 || wrap_angle(s.pose.theta - expect.theta).abs() > 1e-9
        {
            return Err(format!("initial {} foot is not at the start stance", s.foot.name()));
        }
    }
    if steps[0].foot == steps[1].foot {
        return Err("the initial feet must be one left and one right".into());
    }
    if let (Some(first), Some(s)) = (scene.feet.and_then(|f| f.first_swing), steps.get(2))
        && s.foot != first
    {
        return Err(format!(
            "the first step moves the {} foot, the scene asks for the {}",
            s.foot.name(),
            first.name()
        ));
    }
    let mut cost = 0u32;
    for (k, s) in steps.iter().enumerate().skip(2) {
        let at = |msg: String| format!("footstep {k} ({} {}): {msg}", s.foot.name(), s.kind.name());
        if s.kind == StepKind::Initial {
            return Err(at("initial steps may only open the plan".into()));
        }
        if s.cost != s.kind.cost() {
            return Err(at(format!("cost {} does not match its kind", s.cost)));
        }
        cost += s.cost;
        let support = st.foot(s.foot.other());
        let rel = support.relative(&s.pose);
        let posture = if s.kind == StepKind::Enhanced { SwingPosture::Enhanced } else { SwingPosture::Normal };
        // Everything is tested: the bare sole first, any low type-1 obstacle under an enhanced
        // swing as high as the step says it lifts (checked against the robot below).
        let rules =
            StepRules { sole_margin: Some(0.0), pass_over: PassOver::AnyLow, check_area: true, lift: s.swing_height };
        if let Err(v) = check_footstep(&world, model, &st, s.foot, &s.pose, Some(&rel), posture, &rules) {
            let id = |i: usize| world.obstacles()[i].id;
            return Err(at(match v {
                Violation::NonFinite => "non-finite pose".into(),
                Violation::Sole(i) => format!("sole overlaps obstacle {}", id(i)),
                Violation::Sweep(i) => format!("swing foot passes over obstacle {}", id(i)),
                Violation::SolesOverlap => "soles overlap".into(),
                Violation::Area => {
                    format!("placement ({:.4}, {:.4}, {:.4}) outside the usable stepping area", rel.x, rel.y, rel.theta)
                }
                Violation::Arms(i) => format!("arms hit type-3 obstacle {}", id(i)),
            }));
        }
        let lift = if s.kind == StepKind::Enhanced { p.enhanced_swing_height } else { p.normal_swing_height };
        if (s.swing_height - lift).abs() > 1e-12 {
            return Err(at(format!("swing height {} should be {lift}", s.swing_height)));
        }
        st.set(s.foot, s.pose);
    }
    if cost != plan.cost {
        return Err(format!("cost {} is not the sum of the step costs {cost}", plan.cost));
    }
    let body = st.body();
    let miss = (body.position() - scene.goal.position()).norm();
    if miss > goal_tolerance {
        return Err(format!("final stance is {miss:.4} m from the goal"));
    }
    let left = st.foot(Foot::Left);
    let right = st.foot(Foot::Right);
    if wrap_angle(left.theta - right.theta).abs() > 1e-6
        || (left.position() - right.position()).norm() > p.stance_width + 1e-6
    {
        return Err("final stance is not the parallel normal stance".into());
    }
    if let Some(theta) = scene.goal.theta
        && wrap_angle(body.theta - theta).abs() > heading_tolerance + 1e-6
    {
        return Err(format!("final heading {:.4} differs from the goal's {theta:.4}", body.theta));
    }
    if let Some(alt) = plan.paths.iter().find(|a| a.cost < plan.cost) {
        return Err(format!("alternative of cost {} is cheaper than the chosen {}", alt.cost, plan.cost));
    }
    Ok(())
}
