//! Starting from the feet (issue 10, item 3): a scene gives the two current sole poses and
//! the first foot to lift; the file format reads and writes them, validation refuses a stance
//! the robot cannot stand in, and a plan replanned from the middle of another continues it.

mod common;
use common::{rect, robot, robot_model};

use footplan::geometry::{Foot, Pose2};
use footplan::planner::{PlanOptions, PlannerKind, StepKind, check_plan, plan};
use footplan::scene::{Goal, Scene, StartFeet};
use proptest::prelude::*;

fn room20() -> Scene {
    Scene::load(concat!(env!("CARGO_MANIFEST_DIR"), "/assets/scenes/room20.json")).expect("room20")
}

fn open_floor(goal: (f64, f64)) -> Scene {
    Scene::new(None, Pose2::default(), Goal::new(goal.0, goal.1, None), vec![]).expect("scene")
}

/// The stance after the first `k` footsteps of `steps` (the two initial ones included).
fn stance_after(steps: &[footplan::planner::Footstep], k: usize) -> (Pose2, Pose2) {
    let (mut l, mut r) = (Pose2::default(), Pose2::default());
    for s in &steps[..k] {
        match s.foot {
            Foot::Left => l = s.pose,
            Foot::Right => r = s.pose,
        }
    }
    (l, r)
}

#[test]
fn the_feet_form_reads_writes_and_names_its_errors() {
    let text = r#"{"start": {"left": {"x": 0.1, "y": 0.08, "theta": 0.05}, "right": {"x": 0, "y": -0.08, "theta": 0},
        "first_swing": "right"}, "goal": {"x": 3, "y": 0}, "obstacles": []}"#;
    let s = Scene::from_json(text).expect("parses");
    let feet = s.feet.expect("feet");
    assert_eq!(feet.first_swing, Some(Foot::Right));
    assert!((s.start.x - 0.05).abs() < 1e-12 && (s.start.theta - 0.025).abs() < 1e-12);
    assert_eq!(Scene::from_json(&s.to_json()).expect("round trip"), s);
    let v = serde_json::to_value(&s).expect("serialises");
    assert_eq!(v["start"]["first_swing"], "right");
    let bad = |start: &str| {
        Scene::from_json(&format!(r#"{{"start": {start}, "goal": {{"x": 3, "y": 0}}, "obstacles": []}}"#))
            .expect_err("rejected")
            .to_string()
    };
    let l = r#""left": {"x": 0, "y": 0.08, "theta": 0}"#;
    assert_eq!(
        bad(&format!(r#"{{{l}, "right": {{"x": 0, "y": -0.08}}}}"#)),
        "invalid scene: start.right.theta: missing required field"
    );
    assert_eq!(bad(&format!("{{{l}}}")), "invalid scene: start.right: missing required field");
    assert!(bad(&format!(r#"{{{l}, "x": 0}}"#)).contains("start.\"x\": unknown field"));
    let r = r#""right": {"x": 0, "y": -0.08, "theta": 0}"#;
    assert!(bad(&format!(r#"{{{l}, {r}, "first_swing": "both"}}"#)).contains("start.first_swing: expected"));
    assert!(bad(&format!(r#"{{{l}, "right": {{"x": 0, "y": -0.08, "theta": 1e300}}}}"#)).contains("start.right.theta"));
}

#[test]
fn a_stance_the_robot_cannot_stand_in_is_a_clear_error() {
    let s = open_floor((3.0, 0.0));
    let err = |feet: StartFeet, scene: &Scene| {
        plan(&scene.clone().with_feet(feet), robot(), &PlanOptions::default()).expect_err("refused").to_string()
    };
    let feet = |l: (f64, f64, f64), r: (f64, f64, f64), first| {
        StartFeet::new(Pose2::new(l.0, l.1, l.2), Pose2::new(r.0, r.1, r.2), first).expect("finite")
    };
    // Soles on top of each other.
    assert_eq!(err(feet((0.0, 0.02, 0.0), (0.0, -0.02, 0.0), None), &s), "start: the left and right soles overlap");
    // A split no leg reaches.
    let e = err(feet((0.8, 0.08, 0.0), (0.0, -0.08, 0.0), None), &s);
    assert!(e.starts_with("start: the feet are not a stance the robot can stand in"), "{e}");
    // Mid-stride, the front foot landed last: it cannot be the one that lifts first... unless
    // the rear one could have landed last too, which a 0.1 m stride ahead cannot.
    assert!(
        plan(
            &s.clone().with_feet(feet((0.1, 0.08, 0.0), (0.0, -0.08, 0.0), Some(Foot::Right))),
            robot(),
            &Default::default()
        )
        .is_ok()
    );
    let e = err(feet((0.1, 0.08, 0.0), (0.0, -0.08, 0.0), Some(Foot::Left)), &s);
    assert!(e.contains("lifting the left foot first"), "{e}");
    // A sole on an obstacle names it.
    let boxed =
        Scene::new(None, Pose2::default(), Goal::new(3.0, 0.0, None), vec![rect(7, 0.1, -0.3, 0.1, 0.2, 0.0, 0.3)])
            .expect("scene");
    let e = err(feet((0.0, 0.08, 0.0), (0.1, -0.25, 0.0), None), &boxed);
    assert_eq!(e, "start: the right sole of the start stance overlaps obstacle 7");
}

#[test]
fn the_parallel_stance_given_as_feet_plans_as_the_pose_does() {
    let s = room20();
    let p = robot().walking_params().expect("params");
    let by_pose = plan(&s, robot(), &PlanOptions::default()).expect("plans");
    let by_feet = plan(&s.clone().with_feet(StartFeet::beside(&s.start, p.stance_width)), robot(), &Default::default())
        .expect("plans");
    assert_eq!(by_feet.cost, by_pose.cost);
    assert_eq!(by_feet.footsteps, by_pose.footsteps);
}

#[test]
fn the_first_foot_is_the_one_asked_for_by_both_planners() {
    let s = open_floor((1.5, 0.4));
    let p = robot().walking_params().expect("params");
    for first in [Foot::Left, Foot::Right] {
        let feet = StartFeet { first_swing: Some(first), ..StartFeet::beside(&s.start, p.stance_width) };
        let scene = s.clone().with_feet(feet);
        for planner in [PlannerKind::HumanLike, PlannerKind::AStar] {
            let out = plan(&scene, robot(), &PlanOptions { planner, ..Default::default() }).expect("plans");
            assert!(out.found, "{planner:?} {first:?}");
            assert_eq!(out.footsteps[2].foot, first, "{planner:?}");
            check_plan(&out, &scene, robot_model(), 0.02).expect("valid");
        }
    }
}

#[test]
fn a_straight_walk_replanned_in_mid_stride_continues_without_stopping() {
    let s = open_floor((3.0, 0.0));
    let whole = plan(&s, robot(), &PlanOptions::default()).expect("plans");
    let k = 7;
    let (l, r) = stance_after(&whole.footsteps, k);
    let feet = StartFeet::new(l, r, Some(whole.footsteps[k].foot)).expect("feet");
    let rest = plan(&s.clone().with_feet(feet), robot(), &PlanOptions::default()).expect("plans");
    assert!(rest.found);
    check_plan(&rest, &s.clone().with_feet(feet), robot_model(), 0.02).expect("valid");
    // The same steps as the rest of the original walk: no settling step.
    assert_eq!(&rest.footsteps[2..], &whole.footsteps[k..]);
}

#[test]
fn replanning_from_anywhere_in_room20_reaches_the_goal() {
    // From the stance after each footstep of room20's plan, with the next foot to lift, the
    // chain plans on: every plan legal from those feet and lifting that foot first. The tree
    // heads for the goal from where it stands, not for the old plan's next corner, so it may
    // choose another way round (in one stance of room20, 70 against the 38 left of the
    // original); none is dearer than twice what was left, plus a settling turn.
    let s = room20();
    let whole = plan(&s, robot(), &PlanOptions::default()).expect("plans");
    assert!(whole.found);
    for k in 3..whole.footsteps.len() {
        let (l, r) = stance_after(&whole.footsteps, k);
        let feet = StartFeet::new(l, r, Some(whole.footsteps[k].foot)).expect("feet");
        let scene = s.clone().with_feet(feet);
        let rest = plan(&scene, robot(), &PlanOptions::default()).expect("plans");
        assert!(rest.found, "from footstep {k}: {:?} {:?}", rest.status, rest.reason);
        check_plan(&rest, &scene, robot_model(), 0.02).unwrap_or_else(|e| panic!("from footstep {k}: {e}"));
        assert_eq!(rest.footsteps[2].foot, whole.footsteps[k].foot);
        let remaining: u32 = whole.footsteps[k..].iter().map(|f| f.cost).sum();
        assert!(
            rest.cost <= 2 * remaining + 2 * StepKind::Turning.cost(),
            "from {k}: {} against {remaining}",
            rest.cost
        );
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]
    /// Any stance the robot can stand in (a step of its stepping area ahead of the other foot)
    /// plans to a goal across open floor, and the plan is legal from those feet.
    #[test]
    fn any_standable_stance_plans_on(dx in 0.0..0.15f64, dy in 0.0..0.06f64, turn in -0.3..0.3f64,
                                     gx in 1.0..3.0f64, gy in -1.5..1.5f64, rear_first in any::<bool>()) {
        let p = robot().walking_params().expect("params");
        let right = Pose2::new(0.0, -p.stance_width / 2.0, 0.0);
        let left = right.compose(&Pose2::new(dx, p.stance_width + dy, turn));
        let first = if rear_first { Foot::Right } else { Foot::Left };
        let Ok(feet) = StartFeet::new(left, right, Some(first)) else { return Ok(()) };
        let scene = open_floor((gx, gy)).with_feet(feet);
        match plan(&scene, robot(), &PlanOptions::default()) {
            Ok(out) => {
                prop_assert!(out.found, "{:?} {:?}", out.status, out.reason);
                prop_assert_eq!(out.footsteps[2].foot, first);
                check_plan(&out, &scene, robot_model(), 0.02).map_err(TestCaseError::fail)?;
            }
            // Only a stance outside the stepping area is refused, and then by name.
            Err(e) => prop_assert!(e.to_string().starts_with("start: the feet are not a stance"), "{}", e),
        }
    }
}

#[test]
fn a_heading_tolerance_saves_the_last_turn_and_is_checked() {
    use footplan::planner::check_plan_with;
    let s = Scene::new(None, Pose2::default(), Goal::new(2.0, 0.0, Some(1.2)), vec![]).expect("scene");
    for planner in [PlannerKind::HumanLike, PlannerKind::AStar] {
        // The A* on a node budget (deterministic): its anytime plans, not its proof of the optimum.
        let max_nodes = Some(if planner == PlannerKind::AStar { 250_000 } else { 5_000_000 });
        let strict = plan(&s, robot(), &PlanOptions { planner, max_nodes, ..Default::default() }).expect("plans");
        let loose =
            plan(&s, robot(), &PlanOptions { planner, max_nodes, heading_tolerance: 0.5, ..Default::default() })
                .expect("plans");
        assert!(strict.found && loose.found, "{planner:?}");
        assert!(loose.cost < strict.cost, "{planner:?}: {} not below {}", loose.cost, strict.cost);
        check_plan_with(&loose, &s, robot_model(), 0.02, 0.5).expect("within the tolerance");
        assert!(check_plan(&loose, &s, robot_model(), 0.02).is_err(), "{planner:?}: the exact check must refuse it");
        let n = loose.footsteps.len();
        let theta = (loose.footsteps[n - 1].pose.theta + loose.footsteps[n - 2].pose.theta) / 2.0;
        assert!((theta - 1.2).abs() <= 0.5 + 1e-6, "{planner:?}: final heading {theta}");
    }
    let e = plan(&s, robot(), &PlanOptions { heading_tolerance: -0.1, ..Default::default() }).expect_err("refused");
    assert_eq!(e.to_string(), "invalid planner option: heading_tolerance must be within [0, π] rad, got -0.1");
}
