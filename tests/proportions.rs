//! Robots of other proportions than the bundled one: walking parameters drawn over the range
//! real humanoids span (soles 0.6–1.6 times the bundled robot's, stance 0.8–1.4 times as wide for
//! its soles, steps half to one and a half times as long, hips that twist 0.2–2.1 rad). In an
//! empty room the chapter's tree alone must reach any goal with any heading from any start
//! heading, and its plan must be legal for those parameters. Two faults were found this way: a
//! robot with far-twisting hips turned on the spot in chunks so big that its body drifted off
//! the goal, and a robot with soles close together for their size twisted one sole onto the
//! other.

use footplan::geometry::Pose2;
use footplan::planner::{PlanMethod, PlanOptions, check_plan, plan_with_model};
use footplan::robot::WalkingParams;
use footplan::scene::{Goal, Scene};
use proptest::prelude::*;

/// The bundled robot's parameters scaled by `size`, the stance by `stance` on top, the step by
/// `step`, and the hips' twist set to `twist`.
fn proportions(size: f64, stance: f64, step: f64, twist: f64) -> WalkingParams {
    let b = WalkingParams::example();
    WalkingParams {
        foot_length: b.foot_length * size,
        foot_width: b.foot_width * size,
        stance_width: b.stance_width * size * stance,
        arm_span: b.arm_span * size,
        arm_height: b.arm_height * size,
        max_step_length: b.max_step_length * size * step,
        lateral_range: b.lateral_range * size,
        max_twist: twist,
        extended_step_length: b.extended_step_length * size,
        enhanced_reach: b.enhanced_reach * size,
        step_over_height: b.step_over_height * size,
        step_over_width: b.step_over_width * size,
        normal_swing_height: b.normal_swing_height * size,
        enhanced_swing_height: b.enhanced_swing_height * size,
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn the_tree_reaches_any_goal_heading_in_an_empty_room(
        size in 0.6f64..1.6,
        stance in 0.8f64..1.4,
        step in 0.5f64..1.5,
        twist in 0.2f64..2.1,
        start_theta in -3.1f64..3.1,
        goal in (-3.0f64..3.0, -3.0f64..3.0, proptest::option::of(-3.1f64..3.1)),
    ) {
        let p = proportions(size, stance, step, twist);
        prop_assume!(p.validate().is_ok());
        let scene = Scene::new(None, Pose2::new(0.0, 0.0, start_theta), Goal::new(goal.0, goal.1, goal.2), vec![])
            .expect("scene");
        let result = plan_with_model(&scene, &p, &PlanOptions::default()).expect("plans");
        prop_assert!(result.found, "{:?} ({:?}) for {p:?}", result.status, result.reason);
        prop_assert_eq!(result.stats.method, Some(PlanMethod::Tree));
        let checked = check_plan(&result, &scene, &p, PlanOptions::default().goal_tolerance);
        prop_assert!(checked.is_ok(), "plan rejected: {:?} for {p:?}", checked.err());
    }
}

/// A thin bar of `height` from `(x0, y0)` to `(x1, y1)`.
fn bar(id: u32, (x0, y0): (f64, f64), (x1, y1): (f64, f64), height: f64) -> footplan::scene::Obstacle {
    let (dx, dy) = (x1 - x0, y1 - y0);
    let n = (dx * dx + dy * dy).sqrt();
    let (nx, ny) = (-dy / n * 0.02, dx / n * 0.02);
    footplan::scene::Obstacle::new(id, [[x0 - nx, y0 - ny], [x1 - nx, y1 - ny], [x1 + nx, y1 + ny], [x0 + nx, y0 + ny]], height)
        .expect("bar")
}

/// A robot whose ankle stands taller than its enhanced swing lifts the foot (a large robot
/// on a small one's swing heights) cannot step over what lies between the two: for it such a
/// bar is a type-2 obstacle, the route and the walkable test must not count on crossing it, and
/// a pen of such bars encloses the start. (A 1.6-times Saika-3 on the bundled sidecar had rooms
/// the walkable test passed that no planner could walk: the route led over bars the foot could
/// not clear, the guided walks failed along it and the A* ran out.)
#[test]
fn a_bar_above_the_enhanced_lift_is_walked_round_not_stepped_over() {
    use footplan::footstep::{PlanStatus, StepKind};
    use footplan::scene::ObstacleType;
    let p = WalkingParams::example();
    let low_lift = WalkingParams { enhanced_swing_height: p.step_over_height * 0.6, ..p };
    let h = p.step_over_height * 0.8;
    let pen = vec![
        bar(1, (-0.7, -0.7), (0.7, -0.7), h),
        bar(2, (0.7, -0.7), (0.7, 0.7), h),
        bar(3, (0.7, 0.7), (-0.7, 0.7), h),
        bar(4, (-0.7, 0.7), (-0.7, -0.7), h),
    ];
    assert_eq!(pen[0].classify(&p), ObstacleType::StepOver);
    assert_eq!(pen[0].classify(&low_lift), ObstacleType::Low);
    let scene = Scene::new(None, Pose2::new(0.0, 0.0, 0.0), Goal::new(2.0, 0.0, None), pen).expect("scene");
    let over = plan_with_model(&scene, &p, &PlanOptions::default()).expect("plans");
    assert!(over.found, "{:?} ({:?})", over.status, over.reason);
    assert!(over.footsteps.iter().any(|f| f.kind == StepKind::Enhanced), "the pen is left by stepping over it");
    let penned = plan_with_model(&scene, &low_lift, &PlanOptions::default()).expect("plans");
    assert!(!penned.found);
    assert_eq!(penned.status, PlanStatus::Enclosed, "{:?}", penned.reason);
    let reason = penned.reason.unwrap_or_default();
    assert!(["1", "2", "3", "4"].iter().all(|id| reason.contains(id)), "{reason}");
}
