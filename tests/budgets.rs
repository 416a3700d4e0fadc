//! Budgets hold in every phase of planning (issue 12, findings 2 and 4): a node budget is not
//! overshot by a turn, and a time budget is not outrun by a walk toward a goal hundreds of
//! kilometres away or along an obstacle a thousand kilometres long. The time bounds here are
//! generous (twice the budget plus 50 ms, for a loaded CI machine); before the fix these plans
//! took 7 to 20 times their budget.

use std::time::Instant;

use footplan_core::planner::{PlanOptions, PlanStatus, PlannerKind, plan};
use footplan_core::robot::Robot;
use footplan_core::scene::Scene;

fn robot() -> Robot {
    Robot::saika3().expect("bundled robot")
}

fn timed(scene: &str, max_nodes: Option<usize>, timeout_ms: Option<f64>) -> (footplan_core::planner::Plan, f64) {
    let scene = Scene::from_json(scene).expect("valid scene");
    let opts = PlanOptions { max_nodes, timeout_ms, ..PlanOptions::default() };
    let started = Instant::now();
    let p = plan(&scene, &robot(), &opts).expect("plans");
    (p, started.elapsed().as_secs_f64() * 1e3)
}

#[test]
fn a_goal_849_km_ahead_stops_at_the_time_budget() {
    let (p, ms) =
        timed(r#"{"start":{"x":0,"y":0,"theta":0},"goal":{"x":849000,"y":0},"obstacles":[]}"#, None, Some(200.0));
    assert_eq!(p.status, PlanStatus::BudgetExhausted);
    assert!(ms < 2.0 * 200.0 + 50.0, "{ms:.0} ms under a 200 ms budget");
}

#[test]
fn a_goal_100_km_ahead_stops_at_a_20_ms_budget() {
    let (p, ms) =
        timed(r#"{"start":{"x":0,"y":0,"theta":0},"goal":{"x":100000,"y":0},"obstacles":[]}"#, None, Some(20.0));
    assert_eq!(p.status, PlanStatus::BudgetExhausted);
    // The no-plan answer names its ground: which budget ran out.
    let reason = p.reason.unwrap_or_default();
    assert!(reason.starts_with("the time limit of 20 ms ran out"), "{reason}");
    assert!(ms < 2.0 * 20.0 + 50.0, "{ms:.0} ms under a 20 ms budget");
}

#[test]
fn an_obstacle_a_thousand_km_long_costs_no_more_than_the_budget() {
    // Found by the fuzzer: pivots at the far corner of this wall made galleries 1e6 m long.
    let scene = r#"{"start":{"x":0.3,"y":1.5,"theta":0},"goal":{"x":4.2,"y":1.5},"obstacles":[
        {"id":1,"corners":[[2.0,0.2],[2.3,0.2],[2.3,1000000.0],[2.0,1000000.0]],"height":1.0}]}"#;
    let (p, ms) = timed(scene, Some(20_000), Some(50.0));
    assert!(!p.found || p.stats.nodes <= 20_000);
    assert!(ms < 2.0 * 50.0 + 50.0, "{ms:.0} ms under a 50 ms budget");
    // Without a clock, the node budget alone bounds the scan.
    let (_, ms) = timed(scene, Some(20_000), None);
    assert!(ms < 1000.0, "{ms:.0} ms under a 20,000-node budget");
}

#[test]
fn a_turn_in_place_respects_a_tiny_node_budget() {
    let (p, _) =
        timed(r#"{"start":{"x":0,"y":0,"theta":0},"goal":{"x":0,"y":0,"theta":3.0},"obstacles":[]}"#, Some(5), None);
    assert!(p.stats.nodes <= 5, "{} nodes under a 5-node budget", p.stats.nodes);
    assert_eq!(p.status, PlanStatus::BudgetExhausted);
    let reason = p.reason.unwrap_or_default();
    assert!(reason.starts_with("the node budget of 5 ran out"), "{reason}");
}

/// 141 × 141 boxes a metre apart: 19,881 obstacles, a goal 140 m away along a free lane.
fn twenty_thousand_boxes() -> String {
    let mut obs = Vec::new();
    for i in 0..141 {
        for j in 0..141 {
            let (x, y) = (2.0 + f64::from(i), -70.0 + f64::from(j));
            obs.push(format!(
                r#"{{"corners":[[{x},{y}],[{},{y}],[{},{}],[{x},{}]],"height":1.0}}"#,
                x + 0.3,
                x + 0.3,
                y + 0.3,
                y + 0.3
            ));
        }
    }
    format!(r#"{{"start":{{"x":0,"y":0.5,"theta":0}},"goal":{{"x":140,"y":0.5}},"obstacles":[{}]}}"#, obs.join(","))
}

/// The fastest of three runs of `f`, milliseconds (a loaded machine slows some runs, not all).
fn fastest_ms<T>(mut f: impl FnMut() -> T) -> (T, f64) {
    let mut best = None;
    for _ in 0..3 {
        let started = Instant::now();
        let out = f();
        let ms = started.elapsed().as_secs_f64() * 1e3;
        if best.as_ref().is_none_or(|(_, b)| ms < *b) {
            best = Some((out, ms));
        }
    }
    best.expect("three runs")
}

#[test]
fn indexing_twenty_thousand_obstacles_keeps_a_one_ms_budget() {
    // The issue's bound: 10 % over the budget plus 5 ms. Before the tiled index, building it
    // took 37 ms whatever the budget.
    let scene = Scene::from_json(&twenty_thousand_boxes()).expect("valid scene");
    let robot = robot();
    for planner in [PlannerKind::HumanLike, PlannerKind::AStar] {
        let opts = PlanOptions { planner, timeout_ms: Some(1.0), ..PlanOptions::default() };
        let (p, ms) = fastest_ms(|| plan(&scene, &robot, &opts).expect("plans"));
        assert_eq!(p.status, PlanStatus::BudgetExhausted, "{planner:?}");
        assert!(p.reason.as_deref().is_some_and(|r| r.contains("19881 obstacles")), "{:?}", p.reason);
        assert!(ms < 1.1 + 5.0, "{planner:?}: {ms:.1} ms under a 1 ms budget");
    }
}

#[test]
fn the_route_keeps_its_budget_over_twenty_thousand_obstacles() {
    use footplan_core::route::{Route, RouteError, RouteOptions};
    let scene = Scene::from_json(&twenty_thousand_boxes()).expect("valid scene");
    let p = robot().walking_params().expect("params");
    let tight = RouteOptions { timeout_ms: Some(1.0), ..RouteOptions::for_params(&p) };
    let (r, ms) = fastest_ms(|| Route::plan(&scene, &p, &tight));
    assert!(matches!(r, Err(RouteError::BudgetExhausted { .. })), "{r:?}");
    assert!(ms < 1.1 + 5.0, "{ms:.1} ms under a 1 ms budget");
    // With time enough, the lane is found: 140 m in at most a few corners.
    let r = Route::plan(&scene, &p, &RouteOptions::for_params(&p)).expect("a route");
    assert!((r.length() - 140.0).abs() < 0.5, "length {}", r.length());
}

#[test]
fn the_whole_chain_keeps_one_node_budget() {
    // Rooms where the tree finds no way and the guided legs answer (found by the batch tool):
    // the chain's node count — tree, guided legs, A* — is what `max_nodes` bounds.
    let robot = robot();
    for name in ["uniform_1400007", "uniform_1500024", "uniform_1500038"] {
        let path = format!("{}/tests/data/guided/{name}.json", env!("CARGO_MANIFEST_DIR"));
        let scene = Scene::load(&path).expect("scene");
        let full = plan(&scene, &robot, &PlanOptions::default()).expect("plans");
        assert!(full.found && full.stats.method == Some(footplan_core::planner::PlanMethod::Guided), "{name}");
        let n = full.stats.nodes;
        for budget in [n / 3, n / 2, n - 1, n, 2 * n] {
            let opts = PlanOptions { max_nodes: Some(budget), ..PlanOptions::default() };
            let p = plan(&scene, &robot, &opts).expect("plans");
            // One walk segment the tree reserves may pass the budget.
            assert!(p.stats.nodes <= budget + 200, "{name}: {} nodes under {budget}", p.stats.nodes);
        }
    }
}

/// A scene from `start` (0, 0) heading +x to `goal` (3, 0.5), with `obstacles` as JSON.
fn scene_with(obstacles: &str) -> Scene {
    Scene::from_json(&format!(
        r#"{{"start":{{"x":0,"y":0,"theta":0}},"goal":{{"x":3,"y":0.5}},"obstacles":[{obstacles}]}}"#
    ))
    .expect("valid scene")
}

#[test]
fn a_wall_of_touching_boxes_plans_like_one_box() {
    // Each box of a wall is an obstacle the tree branches on, so a wall of many touching boxes
    // multiplies its alternatives: 50 boxes once spent the whole 5 M-footstep budget (3.8 s) and
    // answered no plan. The tree's share of the budget hands such rooms to the route-guided
    // legs, which walk round the wall as the single box would be walked round.
    let robot = robot();
    let one = scene_with(r#"{"corners":[[1,-5],[1.2,-5],[1.2,5],[1,5]],"height":0.5}"#);
    let single = plan(&one, &robot, &PlanOptions::default()).expect("plans");
    assert!(single.found);
    for n in [20, 50, 100] {
        let h = 10.0 / n as f64;
        let boxes: Vec<String> = (0..n)
            .map(|i| {
                let (y0, y1) = (-5.0 + h * i as f64, -5.0 + h * (i + 1) as f64);
                format!(r#"{{"corners":[[1,{y0}],[1.2,{y0}],[1.2,{y1}],[1,{y1}]],"height":0.5}}"#)
            })
            .collect();
        let wall = scene_with(&boxes.join(","));
        let p = plan(&wall, &robot, &PlanOptions::default()).expect("plans");
        assert!(p.found, "{n} boxes: {:?} {:?}", p.status, p.reason);
        let model = footplan_core::planner::RobotStepModel::new(&robot).expect("model");
        footplan_core::planner::check_plan(&p, &wall, &model, 0.02).expect("a legal plan");
        assert!(p.stats.nodes < 1_000_000, "{n} boxes: {} footsteps", p.stats.nodes);
        // Walking round the wall's end is the one way: no dearer than twice the single box's.
        assert!(p.cost <= 2 * single.cost, "{n} boxes: cost {} against {}", p.cost, single.cost);
    }
}

#[test]
fn a_bar_two_thousand_km_long_is_stepped_over() {
    // Dodging this low bar means a pivot 1,000 km away, a walk no budget holds; that branch is
    // dropped and the tree steps over the bar as it does a 10 m one (it once ended the whole
    // tree after 13 nodes as `budget_exhausted`).
    let robot = robot();
    let bar = |half: f64| {
        scene_with(&format!(r#"{{"corners":[[1,-{half}],[1.05,-{half}],[1.05,{half}],[1,{half}]],"height":0.05}}"#))
    };
    let short = plan(&bar(5.0), &robot, &PlanOptions::default()).expect("plans");
    assert!(short.found);
    assert!(
        short.footsteps.iter().any(|f| f.kind == footplan_core::planner::StepKind::Enhanced),
        "the 10 m bar is stepped over"
    );
    let long = plan(&bar(1e6), &robot, &PlanOptions::default()).expect("plans");
    assert!(long.found, "{:?} {:?}", long.status, long.reason);
    assert_eq!(long.status, PlanStatus::Found);
    assert_eq!(long.cost, short.cost);
    assert_eq!(long.stats.method, Some(footplan_core::planner::PlanMethod::Tree));
}
