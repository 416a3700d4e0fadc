use super::*;
use crate::footstep::{PlanStatus, check_plan};
use crate::planner::astar::{AStarOptions, DEFAULT_SET_SIZE, default_set, plan};
use crate::scene::{Goal, Obstacle};

fn params() -> WalkingParams {
    WalkingParams::example()
}

fn scene(goal: Goal, obstacles: Vec<Obstacle>) -> Scene {
    Scene::new(None, Pose2::new(0.0, 0.0, 0.0), goal, obstacles).expect("valid scene")
}

#[test]
fn default_set_is_usable_from_both_feet() {
    let p = params();
    let set = default_set(&p);
    assert_eq!(set.len(), DEFAULT_SET_SIZE);
    for i in 0..set.len() {
        for f in [Foot::Left, Foot::Right] {
            let q = set.placement(f, i).expect("in range");
            // Placement 0 is the high step: enhanced area only.
            let ok = if i == 0 {
                !p.is_usable_step(false, f, &q) && p.is_usable_step(true, f, &q)
            } else {
                p.is_usable_step(false, f, &q)
            };
            assert!(ok, "placement {i} from {f:?}");
        }
    }
}

#[test]
fn body_displacement_bound_covers_straight_walking() {
    let p = params();
    let set = default_set(&p);
    let moves = [Foot::Left, Foot::Right]
        .map(|f| set.placements_for(f).map(|q| (q, !p.is_usable_step(false, f, &q))).collect());
    let (d, turn) = max_displacement(&moves, p.stance_width);
    assert!((turn - p.max_twist).abs() < 1e-9, "{turn}");
    // Alternating full steps move the body one step length per step.
    assert!(d >= p.max_step_length - 1e-12, "{d}");
    assert!(d < p.max_step_length + p.lateral_range + 0.05, "{d}");
}

#[test]
fn open_floor_plan_passes_the_checker() {
    let p = params();
    let s = scene(Goal::new(1.2, 0.0, None), vec![]);
    let plan = plan(&s, &p, &AStarOptions::default()).expect("valid options");
    assert_eq!(plan.status, PlanStatus::Found);
    check_plan(&plan, &s, &p, 0.02).expect("invariants");
    // Straight ahead: ceil(1.2 / L) steps plus the closing one, all straight.
    assert!(plan.footsteps[2..].iter().all(|f| f.kind == StepKind::Straight));
    assert_eq!(plan.cost as usize, plan.footsteps.len() - 2);
}

#[test]
fn open_list_pops_lowest_f_then_deepest() {
    let mut h = BinaryHeap::new();
    h.push(Open { f: 2.0, g: 0, idx: NodeId::from_index(0) });
    h.push(Open { f: 1.0, g: 0, idx: NodeId::from_index(1) });
    h.push(Open { f: 1.0, g: 3, idx: NodeId::from_index(2) });
    assert_eq!(h.pop().map(|o| o.idx), Some(NodeId::from_index(2)));
    assert_eq!(h.pop().map(|o| o.idx), Some(NodeId::from_index(1)));
    assert_eq!(h.pop().map(|o| o.idx), Some(NodeId::from_index(0)));
}

/// A* with the heuristic against the same search without it (Dijkstra): an inadmissible
/// heuristic would show as a dearer A* plan.
#[test]
fn astar_matches_dijkstra() {
    let p = params();
    let scenes = [
        scene(Goal::new(0.6, 0.0, None), vec![]),
        scene(Goal::new(0.5, 0.25, None), vec![]),
        scene(Goal::new(0.4, 0.1, Some(0.6)), vec![]),
        scene(
            Goal::new(0.7, 0.0, None),
            vec![Obstacle::new(1, [[0.3, -0.02], [0.45, -0.02], [0.45, 0.3], [0.3, 0.3]], 0.3).expect("box")],
        ),
    ];
    let set = default_set(&p);
    for s in &scenes {
        let o = AStarOptions::default();
        let world = CollisionWorld::new(s, &p);
        let run = |h_scale: f64| {
            let budget = Budget::new(o.max_nodes, o.timeout_ms);
            let mut search = Search::new(s, &p, &o, false, &set, &world, budget);
            search.h_scale = h_scale;
            search.run();
            search.finish(s)
        };
        let (a, d) = (run(1.0), run(0.0));
        assert!(a.found && d.found, "{:?}", s.goal);
        check_plan(&a, s, &p, 0.02).expect("A* invariants");
        check_plan(&d, s, &p, 0.02).expect("Dijkstra invariants");
        assert_eq!(a.cost, d.cost, "goal {:?}", s.goal);
        assert!(a.stats.expanded < d.stats.expanded, "the heuristic saves work");
    }
}

/// The anytime passes: ε falls strictly from the first pass's to 1, the incumbent's cost never
/// rises, and the last pass's plan is the Dijkstra optimum (proven: `optimal` true, ε 1).
#[test]
fn anytime_passes_lower_epsilon_to_the_optimum() {
    let p = params();
    let s = scene(
        Goal::new(1.1, 0.3, None),
        vec![Obstacle::new(1, [[0.45, -0.1], [0.6, -0.1], [0.6, 0.45], [0.45, 0.45]], 0.3).expect("box")],
    );
    let set = default_set(&p);
    let world = CollisionWorld::new(&s, &p);
    let o = AStarOptions { epsilon: 3.0, epsilon_step: 0.5, ..Default::default() };
    let mut search = Search::new(&s, &p, &o, false, &set, &world, Budget::new(None, None));
    search.run();
    let passes = search.passes.clone();
    let plan = search.finish(&s);
    assert!(passes.len() >= 2, "{passes:?}");
    assert!(passes.windows(2).all(|w| w[1].0 < w[0].0), "ε falls: {passes:?}");
    assert!(passes.windows(2).all(|w| w[1].1 <= w[0].1 || w[0].1.is_none()), "cost never rises: {passes:?}");
    assert_eq!(passes.last().map(|x| x.0), Some(1.0));
    let mut dijkstra = Search::new(&s, &p, &o, false, &set, &world, Budget::new(None, None));
    dijkstra.h_scale = 0.0;
    dijkstra.run();
    let d = dijkstra.finish(&s);
    assert_eq!(plan.cost, d.cost);
    assert_eq!((plan.stats.epsilon, plan.stats.optimal), (Some(1.0), Some(true)));
}

/// The amortised rate of the default set is one straight step for both bundled models' kind
/// of set (a straight step after a turn moves the body farther, but the turn paid for it).
#[test]
fn amortised_rate_is_below_the_per_step_bound() {
    let p = params();
    let set = default_set(&p);
    let moves = [Foot::Left, Foot::Right]
        .map(|f| set.placements_for(f).map(|q| (q, !p.is_usable_step(false, f, &q))).collect());
    let (k, c_root) = amortised_rate(&moves, p.stance_width);
    let (d, _) = max_displacement(&moves, p.stance_width);
    assert!(k >= p.max_step_length - 1e-12 && k <= d + 1e-12, "{k} vs {d}");
    assert!(c_root >= 0.0);
}
