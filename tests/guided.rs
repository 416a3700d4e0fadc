//! The human-like chain of issue 9: the chapter's tree, then guided legs along the 2D route,
//! then the A*; an honest "enclosed"; the chapter's own tree as an option. The property: a
//! walkable room (issue 9's conservative test) always gets a plan, and every plan is legal.

mod common;
use common::*;

use footplan::geometry::Pose2;
use footplan::planner::{PlanMethod, PlanOptions, PlanStatus, SearchMode, check_plan, plan};
use footplan::route::walkable;
use footplan::scene::generate::random_room;
use footplan::scene::{Goal, Obstacle, Scene};
use proptest::prelude::*;

/// A 6 m room of `n` rotated boxes placed uniformly, bounding circles merely disjoint (denser
/// than `random_room`, which keeps 0.3 m between them): types 1 to 3 by height, start and goal
/// at opposite corners, their stances kept clear.
fn uniform_room(n: usize, seed: u64) -> Option<Scene> {
    let p = robot().walking_params().ok()?;
    let mut state = seed ^ 0xA5A5_5A5A;
    let mut unit = move || {
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    };
    let side = 6.0;
    let (start, goal) = (Pose2::new(0.4, 0.4, std::f64::consts::FRAC_PI_4), Goal::new(side - 0.4, side - 0.4, None));
    let clear = p.support_half_diagonal().max(p.arm_span / 2.0) + 0.05;
    let mut placed: Vec<(f64, f64, f64)> = Vec::new();
    let mut obstacles: Vec<Obstacle> = Vec::new();
    for _ in 0..100 * n {
        if obstacles.len() == n {
            break;
        }
        let (len, wid) = (0.15 + 0.45 * unit(), 0.05 + 0.4 * unit());
        let h = [0.6 * p.step_over_height, 0.5 * (p.step_over_height + p.arm_height), 1.5 * p.arm_height]
            [(unit() * 3.0) as usize % 3];
        let r = len.hypot(wid) / 2.0;
        let (x, y, a) = (r + (side - 2.0 * r) * unit(), r + (side - 2.0 * r) * unit(), std::f64::consts::PI * unit());
        let near_end = [(start.x, start.y), (goal.x, goal.y)].iter().any(|&(u, v)| (x - u).hypot(y - v) < r + clear);
        if near_end || placed.iter().any(|&(u, v, q)| (x - u).hypot(y - v) < r + q) {
            continue;
        }
        placed.push((x, y, r));
        obstacles.push(rect(obstacles.len() as u32 + 1, x, y, len, wid, a, h));
    }
    let scene = Scene::new(None, start, goal, obstacles).ok()?;
    scene.validate_for(&p).ok().map(|_| scene)
}

/// Plans `scene` with the default chain; asserts a walkable room is answered by a legal plan.
fn walkable_is_found(scene: &Scene) -> Result<(), TestCaseError> {
    let p = robot().walking_params().expect("params");
    if !walkable(scene, &p).expect("walkable test") {
        return Ok(());
    }
    let plan = plan(scene, robot(), &PlanOptions::default()).expect("plans");
    prop_assert!(plan.found, "walkable but {} ({:?})", plan.status.name(), plan.reason);
    prop_assert!(plan.stats.method.is_some());
    let checked = check_plan(&plan, scene, robot_model(), PlanOptions::default().goal_tolerance);
    prop_assert!(checked.is_ok(), "{:?} plan rejected: {:?}", plan.stats.method, checked.err());
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    #[test]
    fn walkable_implies_found_in_spaced_rooms(seed in 0u64..1_000_000, n in 20usize..45) {
        let p = robot().walking_params().expect("params");
        walkable_is_found(&random_room(n, seed, n as f64 / 36.0, &p).expect("room"))?;
    }

    #[test]
    fn walkable_implies_found_in_uniform_rooms(seed in 0u64..1_000_000, n in 20usize..40) {
        if let Some(scene) = uniform_room(n, seed) {
            walkable_is_found(&scene)?;
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 8, ..ProptestConfig::default() })]

    /// Halls whose diagonal is a long trip (30 m and more): walked leg by leg, or by the chain
    /// behind it where a leg finds no way.
    #[test]
    fn walkable_implies_found_in_halls(seed in 0u64..1_000_000, n in 500usize..1200, density in 0.5f64..0.9) {
        let p = robot().walking_params().expect("params");
        walkable_is_found(&random_room(n, seed, density, &p).expect("room"))?;
    }
}

#[test]
fn where_the_tree_finds_nothing_the_guided_legs_do() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/guided_room.json");
    let scene = Scene::load(path.to_str().expect("utf-8 path")).expect("scene");
    let tree = plan(&scene, robot(), &PlanOptions { fallback: false, ..Default::default() }).expect("plans");
    assert_eq!((tree.found, tree.status, tree.stats.method), (false, PlanStatus::NoPath, Some(PlanMethod::Tree)));
    let p = plan(&scene, robot(), &PlanOptions::default()).expect("plans");
    assert!(p.found, "{}", p.status.name());
    assert_eq!(p.stats.method, Some(PlanMethod::Guided));
    check_plan(&p, &scene, robot_model(), 0.02).expect("legal");
    assert_eq!(p.cost, p.footsteps.iter().map(|f| f.cost).sum::<u32>());
    assert_eq!(p.to_value()["stats"]["method"], "guided");
    // The legs continue from the stance reached: the initial feet appear once.
    assert_eq!(p.footsteps.iter().filter(|f| f.kind == footplan::planner::StepKind::Initial).count(), 2);
}

/// The guided plan of the saved room `name` (in `tests/data/guided/`), checked legal; its cost.
fn guided_cost(name: &str) -> u32 {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("tests/data/guided/{name}.json"));
    let scene = Scene::load(path.to_str().expect("utf-8 path")).expect("scene");
    let p = plan(&scene, robot(), &PlanOptions::default()).expect("plans");
    assert_eq!((p.found, p.stats.method), (true, Some(PlanMethod::Guided)), "{name}");
    check_plan(&p, &scene, robot_model(), 0.02).expect("legal");
    p.cost
}

/// A room the tree finds no way through: walked along the roomy route (round a cluster, cost
/// 109) and along the bare one (through the gap beside it, cost 73), the cheaper walk is the
/// plan — a walk must not be kept only because its guide was tried first.
#[test]
fn of_the_two_guides_the_cheaper_walk_is_kept() {
    let cost = guided_cost("uniform_1400007");
    assert!(cost < 90, "cost {cost}");
}

/// A room where the bare route's gap is too tight for legs that keep their first berth but not
/// for legs that widen it: the roomy route's walk costs 140, the bare route's with widening legs
/// 106. Narrow legs failing the bare guide must not leave the roomy walk as the answer.
#[test]
fn a_bare_guide_the_narrow_legs_fail_is_walked_with_widening_ones() {
    let cost = guided_cost("uniform_1500017");
    assert!(cost < 120, "cost {cost}");
}

#[test]
fn the_tree_answers_first_where_it_can() {
    let s = Scene::new(
        None,
        Pose2::new(0.0, 0.0, 0.0),
        Goal::new(3.0, 0.0, None),
        vec![rect(1, 1.5, 0.0, 0.4, 0.6, 0.0, 0.4)],
    )
    .expect("scene");
    let p = plan(&s, robot(), &PlanOptions::default()).expect("plans");
    assert_eq!((p.found, p.stats.method), (true, Some(PlanMethod::Tree)));
    assert_eq!(p.to_value()["stats"]["method"], "tree");
}

#[test]
fn an_enclosed_goal_ends_at_once_with_its_walls_named() {
    let mut ring = Vec::new();
    for k in 0..12u32 {
        let a = f64::from(k) * std::f64::consts::TAU / 12.0;
        ring.push(rect(k + 1, 3.0 + 1.2 * a.cos(), 1.2 * a.sin(), 0.55, 0.2, a + std::f64::consts::FRAC_PI_2, 1.5));
    }
    let s = Scene::new(None, Pose2::new(0.0, 0.0, 0.0), Goal::new(3.0, 0.0, None), ring).expect("scene");
    let p = plan(&s, robot(), &PlanOptions { max_nodes: Some(200_000), ..Default::default() }).expect("plans");
    assert_eq!((p.found, p.status), (false, PlanStatus::Enclosed));
    assert_eq!(p.reason.as_deref(), Some("the goal is enclosed by obstacles 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12"));
    assert_eq!(p.to_value()["status"], "enclosed");
}

#[test]
fn a_spent_budget_is_reported_as_such() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/guided_room.json");
    let scene = Scene::load(path.to_str().expect("utf-8 path")).expect("scene");
    let p = plan(&scene, robot(), &PlanOptions { max_nodes: Some(40), ..Default::default() }).expect("plans");
    assert_eq!((p.found, p.status), (false, PlanStatus::BudgetExhausted));
}

#[test]
fn the_chapter_preset_lists_at_least_our_alternatives() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/room20.json");
    let scene = Scene::load(path.to_str().expect("utf-8 path")).expect("scene");
    let ours = PlanOptions { search: SearchMode::Exhaustive, ..Default::default() };
    let chapter = PlanOptions { search: SearchMode::Exhaustive, ..PlanOptions::chapter() };
    let (a, b) = (plan(&scene, robot(), &ours).expect("plans"), plan(&scene, robot(), &chapter).expect("plans"));
    assert!(a.found && b.found);
    assert_eq!(b.stats.method, Some(PlanMethod::Tree));
    // No merging across the tree: never fewer alternatives than the default search lists.
    assert!(b.stats.paths >= a.stats.paths, "chapter {} vs ours {}", b.stats.paths, a.stats.paths);
    // Listed: the complete paths, then each alternative merged on a pivot once.
    assert!(b.paths.len() >= b.stats.paths.min(4096));
    assert!(b.stats.alternatives.is_some_and(|n| n >= b.paths.len()));
    assert_eq!(b.paths.iter().filter(|p| p.best).count(), 1);
    check_plan(&b, &scene, robot_model(), 0.02).expect("legal");
}

/// Section 5.6: a box on the way to the wall's right-hand pivot is dodged on both sides; the two
/// intermediate paths converge on the pivot and only the cheaper goes on, but both are counted
/// (and listed) as alternatives, with the way round the wall's left: three in all, two complete.
#[test]
fn alternatives_converging_on_a_pivot_are_counted_as_the_chapter_counts_them() {
    let wall = rect(1, 2.1, 0.0, 0.2, 1.8, 0.0, 0.3);
    let boxed = rect(2, 0.95, -0.6, 0.2, 0.2, 0.0, 0.3);
    let s = Scene::new(None, Pose2::new(0.0, 0.0, 0.0), Goal::new(4.0, 0.0, None), vec![wall, boxed]).expect("scene");
    let chapter = PlanOptions { search: SearchMode::Exhaustive, ..PlanOptions::chapter() };
    let p = plan(&s, robot(), &chapter).expect("plans");
    check_plan(&p, &s, robot_model(), 0.02).expect("legal");
    assert_eq!((p.stats.paths, p.stats.alternatives, p.paths.len()), (2, Some(3), 3));
    let merged = &p.paths[2];
    assert!(!merged.best && merged.cost > p.cost);
    // It starts where the robot stands, ends at the goal, and passes the box's other side.
    let (first, last) = (merged.waypoints[0], merged.waypoints[merged.waypoints.len() - 1]);
    assert_eq!(first, [0.0, 0.0]);
    assert!((last[0] - 4.0).hypot(last[1]) <= 0.02);
    // Two of the three pass the wall on its right (below y = -0.8 beside it), one each side of
    // the box (its pivots before the wall, above and below the box's centre line).
    let right: Vec<_> = p.paths.iter().filter(|a| a.waypoints.iter().any(|w| w[0] > 1.5 && w[1] < -0.8)).collect();
    assert_eq!(right.len(), 2, "{:?}", p.paths);
    let by_box = |a: &&footplan::planner::AlternativePath, above: bool| {
        a.waypoints[1..].iter().any(|w| w[0] < 1.5 && (w[1] > -0.6) == above)
    };
    assert!(right.iter().any(|a| by_box(a, true)) && right.iter().any(|a| by_box(a, false)), "{:?}", right);
    // Merged globally as well, the count never falls below the complete paths.
    let ours = plan(&s, robot(), &PlanOptions { search: SearchMode::Exhaustive, ..Default::default() }).expect("plans");
    assert!(ours.stats.alternatives.is_some_and(|n| n >= ours.stats.paths));
}

/// A walk across a hall: the chain walks it leg by leg along the route, a legal plan within an
/// eighth of the tree's own cost for a small part of its footsteps; the chapter's tree alone
/// (`--no-fallback`) still walks straight at the goal. (Measured: 639 against 577, 1.107; 587
/// against 569 while the arms were checked only where the body stops, three of the legs' turns
/// then swinging them through tall obstacles.)
#[test]
fn a_long_trip_is_walked_leg_by_leg_along_the_route() {
    let r = robot();
    let p = r.walking_params().expect("params");
    let scene = random_room(2000, 2007, 0.8, &p).expect("room");
    let trip = (scene.goal.position() - scene.start.position()).norm();
    assert!(trip > 60.0, "corner to corner: {trip} m");
    let legs = plan(&scene, r, &PlanOptions::default()).expect("plan");
    assert!(legs.found, "{:?}", legs.status);
    assert_eq!(legs.stats.method, Some(PlanMethod::Guided));
    check_plan(&legs, &scene, robot_model(), 0.02).expect("legal");
    let tree = plan(&scene, r, &PlanOptions { fallback: false, ..Default::default() }).expect("tree");
    assert!(tree.found && tree.stats.method == Some(PlanMethod::Tree));
    assert!(
        f64::from(legs.cost) <= 1.125 * f64::from(tree.cost),
        "legs {} against the tree's {}",
        legs.cost,
        tree.cost
    );
    assert!(legs.stats.nodes * 10 < tree.stats.nodes, "{} against {}", legs.stats.nodes, tree.stats.nodes);
}

/// Boxed in on three sides with its back to the goal: every turn where the robot stands sweeps
/// into a box, so it steps ahead first and turns there (as a person would), and the human-like
/// chain answers; before, only the A* fallback did, cut short by its budget.
#[test]
fn boxed_in_with_its_back_to_the_goal_it_steps_ahead_before_turning() {
    let scene = Scene::new(
        None,
        Pose2::new(0.0, 0.0, std::f64::consts::PI),
        Goal::new(3.0, 0.0, None),
        vec![
            rect(1, 0.23, 0.0, 0.24, 0.12, 0.0, 0.3),
            rect(2, 0.05, 0.225, 0.14, 0.15, 0.0, 0.3),
            rect(3, 0.05, -0.225, 0.14, 0.15, 0.0, 0.3),
        ],
    )
    .expect("scene");
    let p = plan(&scene, robot(), &PlanOptions::default()).expect("plans");
    assert!(p.found, "{}", p.status.name());
    assert_ne!(p.stats.method, Some(PlanMethod::AStar));
    check_plan(&p, &scene, robot_model(), 0.02).expect("legal");
    // The first footstep after the initial two moves straight ahead (−x), not a turn.
    let first = &p.footsteps[2];
    assert!(first.pose.x < -0.05 && first.pose.theta.abs() > 3.0, "{first:?}");
}
