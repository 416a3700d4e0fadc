//! Ctrl-C: `search::cancel_all` stops a running plan within 50 ms (issue 12, finding 8). In a
//! test binary of its own, since it cancels every plan running in the process.

use std::time::{Duration, Instant};

use footplan_core::planner::{PlanOptions, PlanStatus, PlannerKind, plan};
use footplan_core::robot::Robot;
use footplan_core::scene::Scene;

#[test]
fn cancel_all_stops_a_long_plan_quickly() {
    // The lattice A* proving room20's optimum: seconds of search even in a release build.
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/scenes/room20.json");
    let worker = std::thread::spawn(move || {
        let scene = Scene::load(path).expect("scene");
        let opts =
            PlanOptions { planner: PlannerKind::AStar, max_nodes: None, timeout_ms: None, ..PlanOptions::default() };
        let robot = Robot::saika3().expect("robot");
        let p = plan(&scene, &robot, &opts).expect("plans");
        (p, Instant::now())
    });
    std::thread::sleep(Duration::from_millis(300));
    let cancelled = Instant::now();
    footplan_core::search::cancel_all();
    let (p, returned) = worker.join().expect("no panic");
    assert_eq!(p.status, PlanStatus::BudgetExhausted, "the plan ended on its own: nothing was measured");
    let late = returned.saturating_duration_since(cancelled);
    // 50 ms is the promise; the rest is room for a loaded machine.
    assert!(late < Duration::from_millis(150), "returned {late:?} after cancel_all");
    // A plan started after the cancel runs normally.
    let scene = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":1.5,"y":0},"obstacles":[]}"#).expect("scene");
    assert!(plan(&scene, &Robot::saika3().expect("robot"), &PlanOptions::default()).expect("plans").found);
}
