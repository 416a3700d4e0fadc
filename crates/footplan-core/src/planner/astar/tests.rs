//! Unit and property tests of the search (`search`): over 400 lines because they need its
//! private state (the passes, the heuristic, the clear-floor shortcut, the free-floor tables)
//! and share its fixtures; the open list and the clear grid test themselves in their files.

use super::*;
use crate::footstep::{PlanStatus, check_plan};
use crate::planner::astar::{AStarOptions, DEFAULT_SET_SIZE, default_set, plan};
use crate::scene::{Goal, Obstacle};
use std::collections::BinaryHeap;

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

/// A 1.1 m walk past one box: small enough for several anytime passes and a table build.
fn box_room() -> Scene {
    scene(
        Goal::new(1.1, 0.3, None),
        vec![Obstacle::new(1, [[0.45, -0.1], [0.6, -0.1], [0.6, 0.45], [0.45, 0.45]], 0.3).expect("box")],
    )
}

/// The anytime passes: ε falls strictly from the first pass's to 1, the incumbent's cost never
/// rises, and the last pass's plan is the Dijkstra optimum (proven: `optimal` true, ε 1).
#[test]
fn anytime_passes_lower_epsilon_to_the_optimum() {
    let p = params();
    let s = box_room();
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

#[test]
fn compose_turned_is_compose() {
    let mut x = 0.123_f64;
    for _ in 0..200 {
        x = (x * 7.31 + 0.377).fract();
        let here = Pose2::new(10.0 * x - 5.0, 3.0 * x, 13.0 * x - 6.0);
        let rel = Pose2::new(0.2 - x / 3.0, -0.16 - x / 10.0, 0.5 - x);
        let a = here.compose(&rel);
        let b = here.compose_turned(here.theta.sin_cos(), &rel);
        assert_eq!(
            (a.x.to_bits(), a.y.to_bits(), a.theta.to_bits()),
            (b.x.to_bits(), b.y.to_bits(), b.theta.to_bits())
        );
    }
}

#[test]
fn round_half_away_is_round() {
    let mut x = 0.377_f64;
    let mut cases = vec![0.5, -0.5, 1.5, -1.5, 2.5, 0.49999999999999994, -0.49999999999999994, 0.0, -0.0, 1e9 + 0.5];
    for _ in 0..2000 {
        x = (x * 8.13 + 0.071).fract();
        cases.push((x - 0.5) * 600.0);
        cases.push(((x - 0.5) * 64.0).round() + 0.5);
    }
    for v in cases {
        assert_eq!(round_half_away(v), v.round() as i64, "{v}");
    }
}

/// A coarse lattice keeps the Dijkstra searches of the admissibility tests quick.
fn coarse() -> AStarOptions {
    AStarOptions { epsilon: 1.0, position_resolution: 0.02, heading_bins: 32, ..Default::default() }
}

/// How much dearer than Dijkstra an A* on an admissible heuristic may come out on the 2 cm
/// lattice: one turning step. Which stance a cell keeps depends on the order the cells are
/// reached in, so two searches may keep stances of different futures. In 260 random goals
/// (both tests below) A* was dearer twice, by 1 and by 2 (that case saved in
/// proptest-regressions; even a quarter of the heuristic gives 16 against Dijkstra's 14 there,
/// and a 1 cm lattice gives 14 for every weight), and never by more.
const LATTICE_SLACK: u32 = 2;

/// The search of `s` run to the end, with the heuristic scaled by `h_scale` (0: Dijkstra).
fn searched<'a>(
    s: &Scene,
    p: &'a WalkingParams,
    o: &'a AStarOptions,
    set: &FootstepSet,
    world: &'a CollisionWorld,
    h_scale: f64,
) -> Search<'a> {
    let mut search = Search::new(s, p, o, false, set, world, Budget::new(None, None));
    search.h_scale = h_scale;
    search.run();
    search
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(10))]
    /// The whole heuristic (distance, route and free-floor table) never exceeds the true
    /// cost-to-go: at every state of a Dijkstra-optimal plan (cost-to-go exactly C* − g there),
    /// for random goals and start headings, on an empty floor and beside a box.
    #[test]
    fn heuristic_never_exceeds_the_cost_to_go(
        gx in -0.5f64..0.8, gy in -0.5f64..0.5, theta in -3.1f64..3.1, boxed in proptest::bool::ANY,
    ) {
        let p = params();
        let obstacles = if boxed {
            vec![Obstacle::new(1, [[0.25, -0.05], [0.35, -0.05], [0.35, 0.25], [0.25, 0.25]], 0.3).expect("box")]
        } else {
            vec![]
        };
        let s = Scene::new(None, Pose2::new(0.0, 0.0, theta), Goal::new(gx, gy, None), obstacles);
        let Ok(s) = s else { return Ok(()) };
        let o = coarse();
        let set = default_set(&p);
        let world = CollisionWorld::new(&s, &p);
        let d = searched(&s, &p, &o, &set, &world, 0.0);
        let Some(sol) = d.solution else { return Ok(()) };
        // A start that already stands at the goal is the whole plan: no search, no table.
        if d.nodes[sol].parent.is_none() {
            proptest::prop_assert_eq!(d.nodes[sol].g, 0);
            return Ok(());
        }
        proptest::prop_assert!(d.heur.has_free());
        let c = d.nodes[sol].g;
        // The coarse table of short time limits (`COARSE_FIRST_MS`) is held to the same bound.
        let spec = d.free_spec(o.position_resolution * COARSE_CELLS);
        let coarse_table = FreeTable::build(&spec, &mut Budget::new(None, None), 0);
        for id in d.nodes.path_from_root(sol) {
            let n = d.nodes[id];
            if n.state == State::Terminal {
                continue;
            }
            let last = n.parent.is_some().then_some(n.kind);
            let h = d.heur.eval(&n.stance, n.support, last);
            proptest::prop_assert!(h <= f64::from(c - n.g) + 1e-9, "h {} > cost-to-go {} at g {}", h, c - n.g, n.g);
            let hc = coarse_table.eval(&n.stance.foot(n.support), n.support, &s.goal.position());
            proptest::prop_assert!(hc <= f64::from(c - n.g) + 1e-9, "coarse {} > cost-to-go {}", hc, c - n.g);
        }
        // A* with the heuristic finds the optimum too, up to the lattice's duplicate detection:
        // a cell keeps the first stance of least cost to reach it, and two searches that reach
        // a cell in another order may keep two stances of equal cost but different futures
        // (shrunk cases: Dijkstra 25, A* 24; Dijkstra 19, A* 17; Dijkstra 14, A* 16). So the A*
        // may come out cheaper, and is held to at most LATTICE_SLACK dearer: a heuristic that
        // overestimated would make it dearer by far more on some case.
        let a = searched(&s, &p, &o, &set, &world, 1.0);
        let ga = a.solution.map(|i| a.nodes[i].g);
        proptest::prop_assert!(ga.is_some_and(|g| g <= c + LATTICE_SLACK), "A* {:?} against Dijkstra {}", ga, c);
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(10))]
    /// The same for a goal with a heading (the heading table of `headed`, fine and coarse),
    /// with and without a heading tolerance: every state of a Dijkstra-optimal plan, and A*
    /// finds the optimum.
    #[test]
    fn heading_heuristic_never_exceeds_the_cost_to_go(
        gx in -0.4f64..0.7, gy in -0.4f64..0.4, theta in -3.1f64..3.1, goal_theta in -3.1f64..3.1,
        tolerant in proptest::bool::ANY, boxed in proptest::bool::ANY,
    ) {
        let p = params();
        let obstacles = if boxed {
            vec![Obstacle::new(1, [[0.25, -0.05], [0.35, -0.05], [0.35, 0.25], [0.25, 0.25]], 0.3).expect("box")]
        } else {
            vec![]
        };
        let s = Scene::new(None, Pose2::new(0.0, 0.0, theta), Goal::new(gx, gy, Some(goal_theta)), obstacles);
        let Ok(s) = s else { return Ok(()) };
        let o = AStarOptions { heading_tolerance: if tolerant { 0.3 } else { 0.0 }, ..coarse() };
        let set = default_set(&p);
        let world = CollisionWorld::new(&s, &p);
        let d = searched(&s, &p, &o, &set, &world, 0.0);
        let Some(sol) = d.solution else { return Ok(()) };
        // Already at the goal, heading within tolerance: no search, no table.
        if d.nodes[sol].parent.is_none() {
            proptest::prop_assert_eq!(d.nodes[sol].g, 0);
            return Ok(());
        }
        proptest::prop_assert!(d.heur.has_free());
        let c = d.nodes[sol].g;
        let coarse_table = HeadTable::build(&d.head_spec(true), &mut Budget::new(None, None));
        for id in d.nodes.path_from_root(sol) {
            let n = d.nodes[id];
            if n.state == State::Terminal {
                continue;
            }
            let last = n.parent.is_some().then_some(n.kind);
            let h = d.heur.eval(&n.stance, n.support, last);
            proptest::prop_assert!(h <= f64::from(c - n.g) + 1e-9, "h {} > cost-to-go {} at g {}", h, c - n.g, n.g);
            let hc = coarse_table.eval(&n.stance.foot(n.support), n.support, &s.goal.position(), goal_theta);
            proptest::prop_assert!(hc <= f64::from(c - n.g) + 1e-9, "coarse {} > cost-to-go {}", hc, c - n.g);
        }
        // Duplicate detection may make either search the luckier; only an A* dearer by more
        // than LATTICE_SLACK would say the heuristic overestimates (see the test above).
        let a = searched(&s, &p, &o, &set, &world, 1.0);
        let ga = a.solution.map(|i| a.nodes[i].g);
        proptest::prop_assert!(ga.is_some_and(|g| g <= c + LATTICE_SLACK), "A* {:?} against Dijkstra {}", ga, c);
    }
}

/// The free-floor table, cut short by its budget, stays below the complete one (a partial
/// table is still a lower bound), and the complete one sees what the distance cannot: facing
/// away from a goal costs turning steps.
#[test]
fn free_table_partial_is_below_complete_and_sees_turning() {
    let p = params();
    let s = scene(Goal::new(1.0, 0.0, None), vec![]);
    let o = AStarOptions { epsilon: 1.0, ..Default::default() };
    let set = default_set(&p);
    let world = CollisionWorld::new(&s, &p);
    let search = Search::new(&s, &p, &o, false, &set, &world, Budget::new(None, None));
    let spec = search.free_spec(o.position_resolution);
    let full = FreeTable::build(&spec, &mut Budget::new(None, None), 0);
    let mut spent = Budget::new(Some(0), None);
    let partial = FreeTable::build(&spec, &mut spent, 0);
    assert!(spent.exhausted().is_some());
    let goal = Point2::new(1.0, 0.0);
    let mut x = 0.31_f64;
    for _ in 0..500 {
        x = (x * 9.17 + 0.53).fract();
        let pose = Pose2::new(4.0 * x - 1.5, 2.0 * (1.0 - x) - 1.0, std::f64::consts::TAU * x);
        for f in [Foot::Left, Foot::Right] {
            assert!(partial.eval(&pose, f, &goal) <= full.eval(&pose, f, &goal));
        }
    }
    // One metre ahead, then the same metre behind: the distance bound is equal, the table
    // charges the turn.
    let ahead = full.eval(&Pose2::new(0.0, 0.08, 0.0), Foot::Left, &goal);
    let behind = full.eval(&Pose2::new(0.0, -0.08, std::f64::consts::PI), Foot::Left, &goal);
    assert!(ahead >= 1.0 / p.max_step_length - 1.0, "{ahead}");
    assert!(behind >= ahead + 4.0, "{behind} vs {ahead}");
}

/// The cache hands back the very table a build makes (so planning stays deterministic), and
/// keeps none that a budget cut short.
#[test]
fn free_table_cache_returns_what_a_build_makes() {
    let p = params();
    let s = scene(Goal::new(0.7, -0.2, None), vec![]);
    let o = AStarOptions { epsilon: 1.0, position_resolution: 0.03, ..Default::default() };
    let set = default_set(&p);
    let world = CollisionWorld::new(&s, &p);
    let search = Search::new(&s, &p, &o, false, &set, &world, Budget::new(None, None));
    let spec = search.free_spec(o.position_resolution);
    let cut = FreeTable::get(&spec, &mut Budget::new(Some(0), None), 0);
    let a = FreeTable::get(&spec, &mut Budget::new(None, None), 0);
    let b = FreeTable::get(&spec, &mut Budget::new(None, None), 0);
    assert!(!std::sync::Arc::ptr_eq(&cut, &a), "a partial table is not cached");
    assert!(std::sync::Arc::ptr_eq(&a, &b));
    let fresh = FreeTable::build(&spec, &mut Budget::new(None, None), 0);
    let goal = Point2::new(0.7, -0.2);
    let mut x = 0.77_f64;
    for _ in 0..300 {
        x = (x * 5.13 + 0.29).fract();
        let pose = Pose2::new(3.0 * x - 1.0, 1.0 - 2.0 * x, std::f64::consts::TAU * x);
        assert_eq!(a.eval(&pose, Foot::Left, &goal), fresh.eval(&pose, Foot::Left, &goal));
    }
}

/// The route bound's margins are ones no stance undercuts at any heading: a wall's distance
/// from the body centre of a stance touching it (the footprint's extent along the wall's
/// normal) never falls below the margin, and some heading comes within a millimetre of it.
#[test]
fn passing_margins_hold_at_every_heading() {
    use crate::footstep::Stance;
    use crate::geometry::sole_corners;
    let mut p = params();
    for (fl, aspan) in [(p.foot_length, p.arm_span), (0.4, 0.3), (0.12, 0.9)] {
        p.foot_length = fl;
        p.arm_span = aspan;
        let m = crate::planner::astar::heuristic::passing_margins(&p);
        let (mut low_min, mut tall_min) = (f64::INFINITY, f64::INFINITY);
        for k in 0..720 {
            let theta = f64::from(k) * std::f64::consts::TAU / 720.0;
            let st = Stance::from_body(&Pose2::new(0.0, 0.0, theta), p.stance_width);
            // The extent along +x of the soles, and of the soles with the arm band.
            let soles = [st.left, st.right]
                .iter()
                .flat_map(|f| sole_corners(f, p.foot_length, p.foot_width))
                .fold(f64::MIN, |a, c| a.max(c.x));
            let arms = sole_corners(&Pose2::new(0.0, 0.0, theta), p.foot_length, p.arm_span)
                .iter()
                .fold(f64::MIN, |a, c| a.max(c.x));
            low_min = low_min.min(soles);
            tall_min = tall_min.min(soles.max(arms));
        }
        assert!(m.low <= low_min + 1e-9 && low_min - m.low < 1e-3, "low {} against {low_min}", m.low);
        assert!(m.tall <= tall_min + 1e-9 && tall_min - m.tall < 1e-3, "tall {} against {tall_min}", m.tall);
    }
}

/// The clear-floor shortcut (`Search::clear_step`) answers exactly as the full check would:
/// wherever it skips the query, `check_step` accepts the step as the normal step of its
/// cheapest kind; and it is not vacuous (it skips many, and the rooms block many others).
#[test]
fn clear_steps_are_what_check_step_accepts() {
    let p = params();
    let boxes = [([0.5, 0.3], 0.08, 0.05), ([1.2, -0.4], 0.3, 0.3), ([0.9, 0.6], 1.5, 0.1), ([1.6, 0.2], 0.3, 0.2)];
    let obstacles = boxes
        .iter()
        .enumerate()
        .map(|(k, ([x, y], h, r))| {
            Obstacle::new(k as u32 + 1, [[x - r, y - r], [x + r, y - r], [x + r, y + r], [x - r, y + r]], *h)
                .expect("box")
        })
        .collect();
    let s = scene(Goal::new(2.5, 0.0, None), obstacles);
    let set = default_set(&p);
    let world = CollisionWorld::new(&s, &p);
    let o = AStarOptions::default();
    let search = Search::new(&s, &p, &o, false, &set, &world, Budget::new(None, None));
    let (mut skipped, mut refused) = (0, 0);
    for k in 0..4_000 {
        let t = k as f64;
        let body = Pose2::new(-0.3 + (t * 0.618_034).fract() * 2.4, -1.0 + (t * 0.414_214).fract() * 2.0, t * 0.37);
        let mut st = Stance::from_body(&body, p.stance_width);
        // Some stances not side by side: the right foot one set step from the left.
        if k % 2 == 1 {
            let q = search.moves[Foot::Left as usize][k % search.moves[0].len()].0;
            st.set(Foot::Right, st.left.compose(&q));
        }
        for support in [Foot::Left, Foot::Right] {
            let swing = support.other();
            let here = st.foot(support);
            for (i, (rel, crossing_only)) in search.moves[support as usize].iter().enumerate() {
                let new = here.compose(rel);
                let full = search.check_step(&st, swing, new, *rel, false);
                if search.clear_step(&st, swing, &new, i) {
                    skipped += 1;
                    let old = st.foot(swing);
                    let kind = step_kind(rel, wrap_angle(new.theta - old.theta));
                    assert_eq!(full, Some((kind, p.normal_swing_height)), "stance {k}, placement {i}");
                    assert!(!crossing_only || kind != StepKind::Enhanced);
                } else if full.is_none() {
                    refused += 1;
                }
            }
        }
    }
    assert!(skipped > 20_000 && refused > 2_000, "{skipped} skipped, {refused} refused");
}

/// A short time limit starts on the coarse free-floor table and moves to the fine one after
/// the first pass, ending on the same proven optimum as a run without a limit.
#[test]
fn short_limits_start_coarse_and_end_fine() {
    let p = params();
    let s = box_room();
    let set = default_set(&p);
    let world = CollisionWorld::new(&s, &p);
    // The options ask for a short limit; the budget itself is long, so that a slow machine
    // still builds the fine table to the end (the test is about the order, not the clock).
    let timed = AStarOptions { timeout_ms: Some(COARSE_FIRST_MS), ..Default::default() };
    let budget = || Budget::new(None, Some(60_000.0));
    let mut search = Search::new(&s, &p, &timed, false, &set, &world, budget());
    search.build_free_table(true);
    let cell = |s: &Search| s.heur.free_table().map(|t| t.cell());
    assert_eq!(cell(&search), Some(COARSE_CELLS * timed.position_resolution));
    assert!(search.fine_pending);
    let mut search = Search::new(&s, &p, &timed, false, &set, &world, budget());
    search.run();
    assert!(search.passes.len() >= 2, "{:?}", search.passes);
    assert_eq!(cell(&search), Some(timed.position_resolution));
    let plan = search.finish(&s);
    let free = plan_in_full(&s, &p);
    assert_eq!((plan.cost, plan.stats.optimal), (free.cost, Some(true)));
}

fn plan_in_full(s: &Scene, p: &WalkingParams) -> Plan {
    plan(s, p, &AStarOptions::default()).expect("valid options")
}

/// The heading table: 0 at the goal stance, and facing away from the goal heading at the goal
/// costs turning steps; a table cut short by its budget stays below the complete one.
#[test]
fn head_table_sees_facing_about_and_partial_is_below() {
    let p = params();
    let s = scene(Goal::new(1.0, 0.0, Some(0.0)), vec![]);
    let o = AStarOptions::default();
    let set = default_set(&p);
    let world = CollisionWorld::new(&s, &p);
    let d = Search::new(&s, &p, &o, false, &set, &world, Budget::new(None, None));
    let spec = d.head_spec(true);
    let full = HeadTable::build(&spec, &mut Budget::new(None, None));
    assert!(full.complete());
    let goal = s.goal.position();
    let at = |theta: f64| Stance::from_body(&Pose2::new(1.0, 0.0, theta), p.stance_width);
    assert_eq!(full.eval(&at(0.0).left, Foot::Left, &goal, 0.0), 0.0);
    let about = full.eval(&at(std::f64::consts::PI).left, Foot::Left, &goal, 0.0);
    // More than the close and the first turning steps (a table blind to the heading says 2).
    assert!(about >= 6.0, "facing about costs {about}");
    let mut tiny = Budget::new(Some(1), Some(0.0));
    let part = HeadTable::build(&spec, &mut tiny);
    for theta in [0.0, 1.0, 2.0, 3.0] {
        let st = Stance::from_body(&Pose2::new(0.2, 0.3, theta), p.stance_width);
        assert!(part.eval(&st.left, Foot::Left, &goal, 0.0) <= full.eval(&st.left, Foot::Left, &goal, 0.0));
    }
}
