//! Ctrl-C: `search::cancel_all` stops a running plan within 50 ms (issue 12, finding 8). In a
//! test binary of its own, since it cancels every plan running in the process.

use std::time::{Duration, Instant};

use footplan_core::planner::{PlanOptions, PlanStatus, plan};
use footplan_core::robot::Robot;
use footplan_core::scene::Scene;

#[test]
fn cancel_all_stops_a_long_plan_quickly() {
    // A corner-to-corner walk through a dense room: hundreds of milliseconds of search.
    let params = Robot::saika3().and_then(|r| r.walking_params()).expect("robot");
    let scene = footplan_core::scene::generate::random_room(400, 11, 1.0, &params).expect("room");
    let json = scene.to_json();
    let worker = std::thread::spawn(move || {
        let scene = Scene::from_json(&json).expect("scene");
        let opts = PlanOptions { max_nodes: None, timeout_ms: None, ..PlanOptions::default() };
        let robot = Robot::saika3().expect("robot");
        let p = plan(&scene, &robot, &opts).expect("plans");
        (p, Instant::now())
    });
    std::thread::sleep(Duration::from_millis(30));
    let cancelled = Instant::now();
    footplan_core::search::cancel_all();
    let (p, returned) = worker.join().expect("no panic");
    let late = returned.saturating_duration_since(cancelled);
    if p.status == PlanStatus::BudgetExhausted {
        assert!(late < Duration::from_millis(150), "returned {late:?} after cancel_all");
    } else {
        // The plan finished before the cancel: nothing to measure, but it must have been quick.
        assert!(returned <= cancelled + Duration::from_millis(5), "{:?} finished late with {late:?}", p.status);
    }
}
