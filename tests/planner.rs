//! Integration and property tests of the human-like planner against the bundled robot.

mod common;
use common::{rect, robot, robot_model};

use footplan::geometry::Pose2;
use footplan::planner::{PlanMethod, PlanOptions, PlanStatus, SearchMode, StepKind, check_plan, plan};
use footplan::scene::{Goal, Obstacle, Scene};
use proptest::prelude::*;

fn scene(goal: (f64, f64), obstacles: Vec<Obstacle>) -> Scene {
    Scene::new(None, Pose2::new(0.0, 0.0, 0.0), Goal::new(goal.0, goal.1, None), obstacles).expect("valid scene")
}

fn opts(search: SearchMode) -> PlanOptions {
    PlanOptions { search, ..Default::default() }
}

#[test]
fn open_floor_goes_straight() {
    let s = scene((2.0, 0.0), vec![]);
    let p = plan(&s, robot(), &PlanOptions::default()).expect("plans");
    assert!(p.found);
    assert!(p.footsteps[2..].iter().all(|f| f.kind == StepKind::Straight));
    let step = robot().walking_params().expect("params").max_step_length;
    // ceil(2 / step) steps to bring the lead foot to the goal, one to close the stance.
    assert_eq!(p.footsteps.len() - 2, (2.0 / step).ceil() as usize + 1);
    check_plan(&p, &s, robot_model(), 0.02).expect("invariants");
}

#[test]
fn wall_is_dodged_and_bar_is_stepped_over() {
    // A low thin bar across a corridor of tall walls: only stepping over reaches the goal.
    let obstacles = vec![
        rect(1, 1.0, 0.0, 0.05, 1.0, 0.0, 0.05),
        rect(2, 1.0, 0.8, 2.0, 0.6, 0.0, 1.0),
        rect(3, 1.0, -0.8, 2.0, 0.6, 0.0, 1.0),
    ];
    let s = scene((2.0, 0.0), obstacles);
    let p = plan(&s, robot(), &PlanOptions::default()).expect("plans");
    assert!(p.found, "{:?}", p.status);
    assert_eq!(p.footsteps.iter().filter(|f| f.kind == StepKind::Enhanced).count(), 2);
    check_plan(&p, &s, robot_model(), 0.02).expect("invariants");
}

#[test]
fn boxed_in_goal_is_reported_enclosed_by_its_walls() {
    let obstacles = vec![
        rect(1, 2.0, 0.0, 0.1, 1.4, 0.0, 1.0),
        rect(2, 3.0, 0.0, 0.1, 1.4, 0.0, 1.0),
        rect(3, 2.5, 0.65, 1.1, 0.1, 0.0, 1.0),
        rect(4, 2.5, -0.65, 1.1, 0.1, 0.0, 1.0),
    ];
    let s = scene((2.5, 0.0), obstacles);
    let p = plan(&s, robot(), &PlanOptions::default()).expect("plans");
    assert!(!p.found);
    assert_eq!(p.status, PlanStatus::Enclosed);
    assert!(p.footsteps.is_empty());
    let reason = p.reason.as_deref().expect("a reason");
    assert!(reason.contains("goal is enclosed by obstacles 1, 2, 3, 4"), "{reason}");
    assert_eq!(p.to_value()["reason"], reason);
    // Without the fallback the tree's own answer stands, and says what it rests on.
    let tree = plan(&s, robot(), &PlanOptions { fallback: false, ..Default::default() }).expect("plans");
    assert_eq!(tree.status, PlanStatus::NoPath);
    let reason = tree.reason.unwrap_or_default();
    assert!(reason.starts_with("the chapter's tree found no way (the fallback"), "{reason}");
}

#[test]
fn a_start_whose_arms_are_in_a_tall_box_gets_a_no_path_with_its_ground() {
    // Found by an input audit: the soles are clear (so the scene is valid), the arms are not,
    // and no step leads anywhere. The answer was a bare no_path.
    let s = Scene::from_json(
        r#"{"start": {"x": 0, "y": 0, "theta": 7.23742763451769}, "goal": {"x": -0.0601, "y": -2.2895},
        "obstacles": [{"corners": [[1.1938665292097568, -0.6727415390101275], [0.23900049164101483, 0.0651428251456374],
        [-0.029563372489484208, -0.2823947095056667], [0.9253026650792577, -1.0202790736614316]],
        "height": 1.1574147223393112}]}"#,
    )
    .expect("valid scene");
    let astar = PlanOptions { planner: footplan::planner::PlannerKind::AStar, ..Default::default() };
    let a = plan(&s, robot(), &astar).expect("plans");
    assert_eq!(a.status, PlanStatus::NoPath);
    let reason = a.reason.unwrap_or_default();
    assert!(reason.starts_with("the search reached every lattice state it could"), "{reason}");
    let chain = plan(&s, robot(), &PlanOptions::default()).expect("plans");
    assert!(!chain.found);
    assert!(chain.reason.is_some_and(|r| r.contains("found no way")), "{:?}", chain.status);
}

#[test]
fn tall_obstacles_get_a_wider_berth() {
    let low = scene((3.0, 0.0), vec![rect(1, 1.5, 0.0, 0.3, 0.6, 0.0, 0.3)]);
    let tall = scene((3.0, 0.0), vec![rect(1, 1.5, 0.0, 0.3, 0.6, 0.0, 1.2)]);
    let clearance = |s: &Scene| {
        let p = plan(s, robot(), &PlanOptions::default()).expect("plans");
        assert!(p.found);
        check_plan(&p, s, robot_model(), 0.02).expect("invariants");
        p.footsteps.iter().map(|f| f.pose.y.abs()).fold(0.0, f64::max)
    };
    assert!(clearance(&tall) > clearance(&low) + 0.05);
}

#[test]
fn budget_exhaustion_is_reported() {
    let s = scene((3.0, 0.0), vec![rect(1, 1.5, 0.0, 0.3, 0.6, 0.0, 0.3)]);
    let o = PlanOptions { max_nodes: Some(5), ..Default::default() };
    let p = plan(&s, robot(), &o).expect("plans");
    assert_eq!(p.status, PlanStatus::BudgetExhausted);
}

#[test]
fn goal_heading_is_reached() {
    let s = Scene::new(None, Pose2::new(0.0, 0.0, 0.0), Goal::new(1.0, 0.5, Some(2.5)), vec![]).expect("scene");
    let p = plan(&s, robot(), &PlanOptions::default()).expect("plans");
    assert!(p.found);
    check_plan(&p, &s, robot_model(), 0.02).expect("invariants");
}

#[test]
fn same_input_same_plan() {
    let s = scene((3.0, 0.4), vec![rect(1, 1.5, 0.0, 0.3, 0.6, 0.3, 0.3), rect(2, 2.2, 0.5, 0.05, 0.5, 0.2, 0.06)]);
    let a = plan(&s, robot(), &PlanOptions::default()).expect("plans");
    let b = plan(&s, robot(), &PlanOptions::default()).expect("plans");
    assert_eq!(a.footsteps, b.footsteps);
    assert_eq!(a.paths, b.paths);
}

/// The human-like planner labels its steps as the A* baseline's `step_kind` would, so the two
/// are compared on the same costs.
fn kinds_as_the_baseline_counts_them(p: &footplan::planner::Plan) -> Result<(), String> {
    let mut feet = [p.footsteps.first(), p.footsteps.get(1)];
    for (k, s) in p.footsteps.iter().enumerate().skip(2) {
        let (Some(a), Some(b)) = (feet[0], feet[1]) else { return Err("no initial feet".into()) };
        let (support, old) = if a.foot == s.foot { (b, a) } else { (a, b) };
        if s.kind != StepKind::Enhanced {
            let rel = support.pose.relative(&s.pose);
            let want =
                footplan::baseline::step_kind(&rel, footplan::geometry::wrap_angle(s.pose.theta - old.pose.theta));
            if want != s.kind {
                return Err(format!("footstep {k} is {:?}, the baseline counts it {want:?} ({rel:?})", s.kind));
            }
        }
        feet = if a.foot == s.foot { [Some(s), Some(b)] } else { [Some(a), Some(s)] };
    }
    Ok(())
}

fn arb_obstacle() -> impl Strategy<Value = (f64, f64, f64, f64, f64, f64)> {
    (
        0.4f64..3.6,
        -1.5f64..1.5,
        0.03f64..0.8,
        0.03f64..0.8,
        0.0f64..std::f64::consts::PI,
        prop_oneof![0.02f64..0.1, 0.15f64..0.55, 0.7f64..1.5],
    )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 160, ..ProptestConfig::default() })]

    #[test]
    fn random_scenes_satisfy_invariants_and_searches_agree(
        obs in prop::collection::vec(arb_obstacle(), 0..9),
        gx in 2.0f64..4.0, gy in -1.5f64..1.5, theta in -3.1f64..3.1,
    ) {
        let obstacles: Vec<Obstacle> = obs.iter().enumerate()
            .map(|(i, &(x, y, l, w, r, h))| rect(i as u32 + 1, x, y, l, w, r, h)).collect();
        let s = Scene::new(None, Pose2::new(0.0, 0.0, theta), Goal::new(gx, gy, None), obstacles).expect("scene");
        prop_assume!(s.validate_for(&robot().walking_params().expect("params")).is_ok());
        let bnb = plan(&s, robot(), &opts(SearchMode::BranchAndBound)).expect("plans");
        check_plan(&bnb, &s, robot_model(), 0.02).map_err(TestCaseError::fail)?;
        kinds_as_the_baseline_counts_them(&bnb).map_err(TestCaseError::fail)?;
        let ex = plan(&s, robot(), &PlanOptions { max_nodes: Some(2_000_000), ..opts(SearchMode::Exhaustive) }).expect("plans");
        check_plan(&ex, &s, robot_model(), 0.02).map_err(TestCaseError::fail)?;
        prop_assume!(ex.status != PlanStatus::BudgetExhausted);
        prop_assert_eq!(bnb.found, ex.found);
        prop_assert_eq!(bnb.cost, ex.cost);
        // Brute force over the exhaustive tree's complete paths gives the chosen cost.
        if ex.found {
            let min = ex.paths.iter().map(|p| p.cost).min().expect("paths");
            prop_assert_eq!(min, ex.cost);
            prop_assert_eq!(ex.paths.iter().filter(|p| p.best).count(), 1);
            prop_assert_eq!(&bnb.footsteps, &ex.footsteps);
            // Section 5.6's count covers every listed alternative (complete or merged).
            if ex.stats.method == Some(PlanMethod::Tree) {
                prop_assert!(ex.stats.alternatives.is_some_and(|n| n >= ex.paths.len() && ex.paths.len() >= ex.stats.paths));
            }
        }
        prop_assert!(bnb.stats.nodes <= ex.stats.nodes);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    /// Robots other than the bundled one: every plan is checked against that robot's own
    /// stepping areas, and the steps are labelled as the baseline labels them.
    #[test]
    fn other_robots_plan_valid_paths(
        obs in prop::collection::vec(arb_obstacle(), 0..9),
        gx in 1.0f64..4.0, gy in -1.5f64..1.5, theta in -3.1f64..3.1, goal_theta in prop::option::of(-3.1f64..3.1),
    ) {
        let obstacles: Vec<Obstacle> = obs.iter().enumerate()
            .map(|(i, &(x, y, l, w, r, h))| rect(i as u32 + 1, x, y, l, w, r, h)).collect();
        let s = Scene::new(None, Pose2::new(0.0, 0.0, theta), Goal::new(gx, gy, goal_theta), obstacles).expect("scene");
        for (name, r) in common::other_robots() {
            let model = footplan::planner::RobotStepModel::new(r).expect("walking parameters");
            let params = r.walking_params().expect("params");
            if s.validate_for(&params).is_err() {
                continue;
            }
            let p = plan(&s, r, &PlanOptions { max_nodes: Some(400_000), ..PlanOptions::default() }).expect("plans");
            check_plan(&p, &s, &model, 0.02).map_err(|e| TestCaseError::fail(format!("{name}: {e}")))?;
            kinds_as_the_baseline_counts_them(&p).map_err(|e| TestCaseError::fail(format!("{name}: {e}")))?;
        }
    }
}

#[test]
fn far_goal_ends_on_the_budget_not_in_memory() {
    let s = scene((900_000.0, 0.0), vec![]);
    let o = PlanOptions { max_nodes: Some(10_000), ..Default::default() };
    let p = plan(&s, robot(), &o).expect("plans");
    assert_eq!(p.status, PlanStatus::BudgetExhausted);
    assert!(!p.found);
}

#[test]
fn tilted_bar_is_crossed_with_the_foot_perpendicular_to_its_far_side() {
    // A low bar tilted by 0.3 rad across a corridor of tall walls.
    let tilt = 0.3;
    let obstacles = vec![
        rect(1, 1.0, 0.0, 0.04, 1.2, tilt, 0.05),
        rect(2, 1.0, 0.9, 2.4, 0.5, 0.0, 1.0),
        rect(3, 1.0, -0.9, 2.4, 0.5, 0.0, 1.0),
    ];
    let s = scene((2.0, 0.0), obstacles);
    let p = plan(&s, robot(), &PlanOptions::default()).expect("plans");
    assert!(p.found);
    check_plan(&p, &s, robot_model(), 0.02).expect("invariants");
    let enhanced: Vec<_> = p.footsteps.iter().filter(|f| f.kind == StepKind::Enhanced).collect();
    assert_eq!(enhanced.len(), 2);
    // The bar's far side faces +x rotated by the tilt; both crossing feet end up facing it.
    for f in enhanced {
        assert!((footplan::geometry::wrap_angle(f.pose.theta - tilt)).abs() < 1e-6, "{}", f.pose.theta);
        assert!((f.swing_height - robot().walking_params().expect("params").enhanced_swing_height).abs() < 1e-12);
    }
}

#[test]
fn bundled_ring_needs_the_step_over() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/scenes/fig10_ring.json");
    let s = Scene::load(path).expect("bundled scene");
    for search in [SearchMode::BranchAndBound, SearchMode::Exhaustive] {
        let p = plan(&s, robot(), &opts(search)).expect("plans");
        assert!(p.found);
        check_plan(&p, &s, robot_model(), 0.02).expect("invariants");
        assert_eq!(p.footsteps.iter().filter(|f| f.kind == StepKind::Enhanced).count(), 2);
        // Every alternative the tree found crosses the bar: dodging it loops (section 5.4).
        assert!(p.paths.iter().all(|a| a.waypoints.len() >= 2));
    }
    // Without stepping over (a bar too tall for it) there is no way in at all.
    let mut tall = s.clone();
    tall.obstacles[0].height = 0.3;
    let p = plan(&tall, robot(), &PlanOptions::default()).expect("plans");
    assert!(!p.found);
}

#[test]
fn every_bundled_scene_plans_and_checks() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/scenes");
    let mut n = 0;
    for entry in std::fs::read_dir(dir).expect("scenes dir") {
        let path = entry.expect("entry").path();
        if path.extension().and_then(|e| e.to_str()) != Some("json") {
            continue;
        }
        let s = Scene::load(&path).expect("bundled scene parses");
        for lines in [3, 27] {
            let p = plan(&s, robot(), &PlanOptions { mesh_lines: lines, ..Default::default() }).expect("plans");
            assert!(p.found, "{}", path.display());
            check_plan(&p, &s, robot_model(), 0.02).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            kinds_as_the_baseline_counts_them(&p).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        }
        n += 1;
    }
    assert!(n >= 5);
}

#[test]
fn regression_low_bar_box_and_tall_post_is_solved() {
    // Once returned no path while the greedy baseline found one.
    let s = Scene::from_json(
        r#"{"start": {"x": 0, "y": 0, "theta": 0}, "goal": {"x": 2.4, "y": 0.3}, "obstacles": [
        {"id": 1, "corners": [[0.7,-0.25],[0.75,-0.25],[0.75,0.25],[0.7,0.25]], "height": 0.05},
        {"id": 2, "corners": [[1.3,-0.1],[1.6,-0.1],[1.6,0.3],[1.3,0.3]], "height": 0.3},
        {"id": 3, "corners": [[1.9,0.5],[2.1,0.5],[2.1,0.8],[1.9,0.8]], "height": 1.2}]}"#,
    )
    .expect("scene");
    for search in [SearchMode::BranchAndBound, SearchMode::Exhaustive] {
        let p = plan(&s, robot(), &opts(search)).expect("plans");
        assert!(p.found);
        check_plan(&p, &s, robot_model(), 0.02).expect("invariants");
    }
}

#[test]
fn goal_beside_a_tall_post_is_approached_from_another_side() {
    // From a 200-obstacle room: a low box in the way and a tall post just right of the goal.
    // Arriving along the box's sides, the arms would hit the post; the goal is reached along
    // a heading where they clear it.
    let box_ = Obstacle::new(83, [[2.6061, -0.199], [2.6474, -0.0354], [2.1808, 0.0825], [2.1394, -0.0811]], 0.31)
        .expect("box");
    let post = Obstacle::new(157, [[3.2979, -0.2446], [3.1471, -0.0709], [2.9717, -0.2231], [3.1225, -0.3969]], 0.97)
        .expect("post");
    let s = scene((3.0, 0.0), vec![box_, post]);
    for search in [SearchMode::BranchAndBound, SearchMode::Exhaustive] {
        let p = plan(&s, robot(), &opts(search)).expect("plans");
        assert!(p.found, "{search:?}: {:?}", p.status);
        check_plan(&p, &s, robot_model(), 0.02).expect("invariants");
    }
}

#[test]
fn a_goal_slightly_off_the_heading_is_reached_by_side_stepping() {
    // 0.2 m to the left over 1.5 m: well inside a twist of the heading.
    let s = scene((1.5, 0.2), vec![]);
    let p = plan(&s, robot(), &PlanOptions::default()).expect("plans");
    assert!(p.found);
    check_plan(&p, &s, robot_model(), 0.02).expect("invariants");
    assert!(p.footsteps[2..].iter().all(|f| f.kind == StepKind::Straight && f.pose.theta == 0.0), "{:?}", p.footsteps);
}

#[test]
fn a_turn_of_up_to_two_twists_is_made_on_walk() {
    // The goal 0.8 rad to the left: two extended steps, each foot twisting half of it, and no
    // turning on the spot.
    let s = scene((2.0 * 0.8f64.cos(), 2.0 * 0.8f64.sin()), vec![]);
    let p = plan(&s, robot(), &PlanOptions::default()).expect("plans");
    assert!(p.found);
    check_plan(&p, &s, robot_model(), 0.02).expect("invariants");
    let kinds: Vec<StepKind> = p.footsteps[2..].iter().map(|f| f.kind).collect();
    assert_eq!(&kinds[..2], &[StepKind::Extended, StepKind::Extended], "{kinds:?}");
    assert!(kinds[2..].iter().all(|k| *k == StepKind::Straight), "{kinds:?}");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// On open floor a goal heading is faced by a pivot turn on arrival, two footsteps per
    /// twist, not by a turn in place (four per chunk, which keeps the body put by turning about
    /// each foot in turn): the walk aims beside the goal so that the pivot lands the body on it.
    #[test]
    fn a_goal_heading_is_faced_by_a_pivot_turn(
        gx in 1.0f64..4.0, gy in -2.0f64..2.0, theta in -3.1f64..3.1, goal_theta in -3.1f64..3.1,
    ) {
        let s = Scene::new(None, Pose2::new(0.0, 0.0, theta), Goal::new(gx, gy, Some(goal_theta)), vec![])
            .expect("scene");
        let p = plan(&s, robot(), &PlanOptions::default()).expect("plans");
        prop_assert!(p.found && p.stats.method == Some(PlanMethod::Tree));
        check_plan(&p, &s, robot_model(), 0.02).map_err(TestCaseError::fail)?;
        let steps = &p.footsteps;
        let turning = steps.iter().rev().take_while(|f| f.kind == StepKind::Turning).count();
        let last = steps.len() - 1;
        if turning > 0 && turning < steps.len() - 2 {
            let before = steps[last - turning].pose.theta;
            let turned = footplan::geometry::wrap_angle(steps[last].pose.theta - before).abs();
            let twist = robot().walking_params().expect("params").max_twist;
            let chunks = (turned / twist - 1e-9).ceil();
            prop_assert!(turning as f64 <= 2.0 * chunks, "{turning} turning steps for {turned:.3} rad");
        }
    }
}
