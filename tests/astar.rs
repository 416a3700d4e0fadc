//! The strong A* (issue 9): the route heuristic against the straight-distance one, the anytime
//! passes' honesty (the reported ε bounds the cost against the optimum, `optimal` only when
//! proven), budgets, and the bundled rooms.

mod common;
use common::{rect, robot_model};

use footplan::geometry::Pose2;
use footplan::planner::astar::{self, AStarHeuristic, AStarOptions};
use footplan::planner::{Plan, PlanOptions, PlanStatus, StepModel, check_plan};
use footplan::robot::WalkingParams;
use footplan::scene::{Goal, Obstacle, Scene};

fn scene(goal: Goal, obstacles: Vec<Obstacle>) -> Scene {
    Scene::new(None, Pose2::new(0.0, 0.0, 0.0), goal, obstacles).expect("valid scene")
}

/// Small scenes whose ε = 1 optimum both heuristics reach quickly: a post to walk round, a
/// wall to detour, a turned goal.
fn small_scenes() -> Vec<Scene> {
    vec![
        scene(Goal::new(1.2, 0.0, None), vec![rect(1, 0.6, 0.05, 0.2, 0.2, 0.0, 1.0)]),
        scene(Goal::new(1.1, 0.2, None), vec![rect(1, 0.55, 0.1, 0.1, 0.6, 0.0, 0.3)]),
        scene(Goal::new(0.8, 0.3, Some(0.5)), vec![rect(1, 0.4, -0.3, 0.2, 0.2, 0.3, 0.3)]),
    ]
}

fn run(s: &Scene, m: &dyn StepModel, o: &AStarOptions) -> Plan {
    let p = astar::plan(s, m, o).expect("valid options");
    check_plan(&p, s, m, o.goal_tolerance).expect("A* plans pass the checker");
    p
}

/// The route heuristic's optimum equals the straight-distance heuristic's (consistent, so its
/// A* is exact), and the anytime run to completion ends at the same cost, proven.
#[test]
fn route_optimum_matches_the_euclidean_optimum() {
    let m = WalkingParams::example();
    for s in small_scenes() {
        let euclid = AStarOptions { heuristic: AStarHeuristic::Euclidean, epsilon: 1.0, ..Default::default() };
        let route = AStarOptions { epsilon: 1.0, ..Default::default() };
        let anytime = AStarOptions::default();
        let (e, r, a) = (run(&s, &m, &euclid), run(&s, &m, &route), run(&s, &m, &anytime));
        assert!(e.found && r.found && a.found, "{:?}", s.goal);
        assert_eq!(e.cost, r.cost, "route heuristic overestimates on {:?}", s.goal);
        assert_eq!(e.cost, a.cost, "anytime did not reach the optimum on {:?}", s.goal);
        for p in [&e, &r, &a] {
            assert_eq!((p.stats.epsilon, p.stats.optimal, p.status), (Some(1.0), Some(true), PlanStatus::Found));
        }
    }
}

/// Cut short at growing node budgets, every plan's reported ε bounds its cost against the
/// optimum, `optimal` is false unless the cost is the optimum, and ε never rises with the
/// budget at the points where a pass completed.
#[test]
fn reported_epsilon_is_honest_under_budgets() {
    let m = WalkingParams::example();
    // A room large enough that the first weighted plans are not the optimum.
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("crates/footplan-py/python/footplan/scenes/fig13_room.json");
    let s = &Scene::load(path.to_str().expect("utf-8 path")).expect("fig13");
    let best = run(s, &m, &AStarOptions { epsilon: 1.0, ..Default::default() });
    assert_eq!(best.stats.optimal, Some(true));
    let mut cut = 0;
    for n in (0..24).map(|k| (2_000.0 * 1.2f64.powi(k)) as usize) {
        let p = run(s, &m, &AStarOptions { max_nodes: Some(n), ..Default::default() });
        if !p.found {
            assert_eq!(p.status, PlanStatus::BudgetExhausted);
            continue;
        }
        let eps = p.stats.epsilon.expect("a found A* plan reports its bound");
        assert!(eps >= 1.0);
        assert!(f64::from(p.cost) <= eps * f64::from(best.cost) + 1e-9, "cost {} > {eps} x {}", p.cost, best.cost);
        if p.stats.optimal == Some(true) {
            assert_eq!(p.cost, best.cost);
        } else {
            cut += 1;
            assert_eq!(p.status, PlanStatus::BudgetExhausted);
        }
    }
    assert!(cut > 0, "some budget cut the refinement short");
}

#[test]
fn budgets_are_respected() {
    let m = WalkingParams::example();
    let s = scene(Goal::new(3.0, 1.0, None), vec![rect(1, 1.5, 0.3, 0.3, 0.6, 0.0, 0.3)]);
    let p = run(&s, &m, &AStarOptions { max_nodes: Some(500), ..Default::default() });
    assert_eq!(p.status, PlanStatus::BudgetExhausted);
    assert!(p.stats.nodes < 500 + astar::DEFAULT_SET_SIZE + 2, "{}", p.stats.nodes);
    assert_ne!(p.stats.optimal, Some(true));
    let t = run(&s, robot_model(), &AStarOptions { max_nodes: None, timeout_ms: Some(30.0), ..Default::default() });
    assert!(t.stats.planning_time_ms < 1_000.0, "{}", t.stats.planning_time_ms);
}

/// The plan JSON carries the A*'s bound and flag, and the human-like planner's does not.
#[test]
fn stats_serialise_for_astar_only() {
    let s = scene(Goal::new(0.8, 0.0, None), vec![]);
    let m = WalkingParams::example();
    let a = run(&s, &m, &AStarOptions::default()).to_value();
    assert_eq!(a["stats"]["optimal"], true);
    assert_eq!(a["stats"]["epsilon"], 1.0);
    let h = footplan::planner::plan_with_model(&s, &m, &PlanOptions::default()).expect("plans");
    let v = h.to_value();
    assert!(v["stats"].get("epsilon").is_none() && v["stats"].get("optimal").is_none());
}

/// On the bundled rooms, with a node budget a debug build affords: every plan is valid, and
/// the lower bound it proves for the optimum (cost / ε) is no more than the human-like plan's
/// cost — an overestimating heuristic or a dishonest ε would break it.
#[test]
fn bundled_rooms_bound_the_optimum_below_the_humanlike_cost() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .expect("assets")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    files.sort();
    let mut bounded = 0;
    for f in &files {
        let s = Scene::load(f).expect("bundled scene");
        let m = robot_model();
        let hl = footplan::planner::plan_with_model(&s, m, &PlanOptions::default()).expect("plans");
        let a = run(&s, m, &AStarOptions { max_nodes: Some(60_000), ..Default::default() });
        if let (true, true, Some(eps)) = (hl.found, a.found, a.stats.epsilon) {
            assert!(f64::from(a.cost) / eps <= f64::from(hl.cost) + 1e-9, "{f:?}: {} / {eps} > {}", a.cost, hl.cost);
            bounded += 1;
        }
    }
    assert!(bounded >= 2, "the budget yields plans on the bundled rooms");
}

/// Release-build check of the target (run with `--release -- --ignored`): the ε = 1
/// optimum on every bundled room is at most the human-like cost.
#[test]
#[ignore]
fn bundled_optimum_is_at_most_the_humanlike_cost() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes");
    for e in std::fs::read_dir(&dir).expect("assets").filter_map(Result::ok) {
        let f = e.path();
        if f.extension().is_none_or(|x| x != "json") {
            continue;
        }
        let s = Scene::load(&f).expect("bundled scene");
        let m = robot_model();
        let hl = footplan::planner::plan_with_model(&s, m, &PlanOptions::default()).expect("plans");
        let a =
            run(&s, m, &AStarOptions { max_nodes: Some(12_000_000), timeout_ms: Some(60_000.0), ..Default::default() });
        eprintln!(
            "{f:?}: A* {} {:?} {:?} {:.0} ms, human-like {}",
            a.cost, a.stats.epsilon, a.stats.optimal, a.stats.planning_time_ms, hl.cost
        );
        if a.stats.optimal == Some(true) && hl.found {
            assert!(a.cost <= hl.cost);
        }
    }
}
