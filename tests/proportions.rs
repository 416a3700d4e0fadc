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
