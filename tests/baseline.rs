//! Integration and property tests of the A* / greedy baseline (section 2) against the bundled
//! robot and the parametric walking model.

mod common;
use common::{rect, robot_model};

use footplan::baseline::{self, DEFAULT_SET_SIZE, FootstepSet, default_set, plan_with_set};
use footplan::geometry::{Foot, Pose2};
use footplan::planner::{PlanOptions, PlanStatus, StepKind, StepModel, check_plan};
use footplan::robot::WalkingParams;
use footplan::scene::{Goal, Obstacle, Scene};
use proptest::prelude::*;
use std::sync::OnceLock;

fn example() -> &'static WalkingParams {
    static P: OnceLock<WalkingParams> = OnceLock::new();
    P.get_or_init(WalkingParams::example)
}

fn models() -> [&'static dyn StepModel; 2] {
    [robot_model(), example()]
}

fn scene(goal: Goal, obstacles: Vec<Obstacle>) -> Scene {
    Scene::new(None, Pose2::new(0.0, 0.0, 0.0), goal, obstacles).expect("valid scene")
}

fn opts() -> PlanOptions {
    PlanOptions { max_nodes: Some(400_000), ..Default::default() }
}

/// A low thin bar across a corridor of tall walls (the human-like planner steps over it).
fn corridor_with_bar() -> Scene {
    scene(
        Goal::new(2.0, 0.0, None),
        vec![
            rect(1, 1.0, 0.0, 0.05, 1.0, 0.0, 0.05),
            rect(2, 1.0, 0.8, 2.0, 0.6, 0.0, 1.0),
            rect(3, 1.0, -0.8, 2.0, 0.6, 0.0, 1.0),
        ],
    )
}

/// Small scenes every search finishes quickly on (debug build).
fn small_scenes() -> Vec<Scene> {
    vec![
        scene(Goal::new(1.5, 0.0, None), vec![]),
        scene(Goal::new(1.0, 0.3, None), vec![]),
        scene(Goal::new(1.0, 0.0, Some(0.4)), vec![]),
        scene(Goal::new(1.4, 0.0, None), vec![rect(1, 0.7, 0.35, 0.3, 0.3, 0.0, 0.3)]),
        scene(
            Goal::new(1.4, 0.1, None),
            vec![rect(1, 0.8, -0.45, 0.4, 0.3, 0.2, 1.0), rect(2, 0.6, 0.5, 0.2, 0.2, 0.0, 0.3)],
        ),
    ]
}

#[test]
fn default_set_has_15_usable_placements_for_both_models() {
    for m in models() {
        let set = default_set(m);
        assert_eq!(set.len(), DEFAULT_SET_SIZE);
        let w = m.params().stance_width;
        for i in 0..set.len() {
            for f in [Foot::Left, Foot::Right] {
                let q = set.placement(f, i).expect("in range");
                // The high step (placement 0) lives in the enhanced area only; the rest in the
                // normal area.
                let normal = m.is_usable_step(false, f, &q);
                if i == 0 {
                    assert!(!normal && m.is_usable_step(true, f, &q), "high step {q:?} from the {f:?} foot");
                    assert!(q.x > m.params().max_step_length);
                } else {
                    assert!(normal, "placement {i} {q:?} from the {f:?} foot");
                }
                assert!(-f.side() * q.y >= w - 1e-9, "placement {i} crosses over");
            }
        }
        // Forward, side and both turning directions are represented.
        let ps = set.placements();
        assert!(ps.iter().any(|q| q.x > 0.9 * m.params().max_step_length && q.theta == 0.0));
        assert!(ps.iter().any(|q| q.y < -w - 1e-6));
        assert!(ps.iter().any(|q| q.theta > 0.0) && ps.iter().any(|q| q.theta < 0.0));
    }
}

#[test]
fn found_plans_pass_the_checker_for_both_models() {
    for s in small_scenes() {
        for m in models() {
            for greedy in [false, true] {
                let p = baseline::plan(&s, m, &opts(), greedy);
                assert!(p.found, "{:?} greedy={greedy} on {:?}", p.status, s.goal);
                assert_eq!(p.status, PlanStatus::Found);
                assert_eq!(p.planner, if greedy { "greedy" } else { "astar" });
                assert_eq!(p.stats.paths, 1);
                assert_eq!(p.stats.mesh_lines, 0);
                assert!(p.stats.expanded <= p.stats.nodes && p.stats.planning_time_ms >= 0.0);
                check_plan(&p, &s, m, 0.02).expect("invariants");
            }
        }
    }
}

#[test]
fn astar_is_never_worse_than_greedy() {
    let mut strictly_better = 0;
    for s in small_scenes() {
        for m in models() {
            let a = baseline::plan(&s, m, &opts(), false);
            let g = baseline::plan(&s, m, &opts(), true);
            assert!(a.found && g.found);
            assert!(a.cost <= g.cost, "A* {} > greedy {} on {:?}", a.cost, g.cost, s.goal);
            strictly_better += usize::from(a.cost < g.cost);
        }
    }
    // Not a vacuous comparison: greedy goes astray somewhere.
    assert!(strictly_better > 0);
}

#[test]
fn open_floor_is_walked_straight() {
    let s = scene(Goal::new(1.5, 0.0, None), vec![]);
    let p = baseline::plan(&s, example(), &opts(), false);
    assert!(p.footsteps[2..].iter().all(|f| f.kind == StepKind::Straight), "{:?}", p.footsteps);
    // Full steps alternate the feet; the body moves one step length per step.
    let l = example().max_step_length;
    assert!(p.cost as f64 <= (1.5 / l).ceil() + 2.0, "cost {}", p.cost);
    assert_eq!(p.footsteps[0].kind, StepKind::Initial);
    assert_eq!(p.footsteps[1].kind, StepKind::Initial);
}

#[test]
fn goal_heading_is_met_exactly() {
    let s = Scene::new(None, Pose2::new(0.0, 0.0, 0.3), Goal::new(0.9, 0.4, Some(1.2)), vec![]).expect("scene");
    for m in models() {
        let p = baseline::plan(&s, m, &opts(), false);
        assert!(p.found);
        check_plan(&p, &s, m, 0.02).expect("invariants");
        assert!(p.footsteps.iter().any(|f| f.kind == StepKind::Turning));
    }
}

#[test]
fn start_at_goal_needs_no_step() {
    let s = scene(Goal::new(0.0, 0.0, Some(0.0)), vec![]);
    let p = baseline::plan(&s, example(), &opts(), false);
    assert!(p.found && p.cost == 0 && p.footsteps.len() == 2);
    check_plan(&p, &s, example(), 0.02).expect("invariants");
}

#[test]
fn boxed_in_start_has_no_plan_and_terminates() {
    // Tall walls all round the start: the closed set exhausts the enclosure.
    let walls = vec![
        rect(1, -0.34, 0.0, 0.1, 0.78, 0.0, 1.0),
        rect(2, 0.34, 0.0, 0.1, 0.78, 0.0, 1.0),
        rect(3, 0.0, 0.34, 0.78, 0.1, 0.0, 1.0),
        rect(4, 0.0, -0.34, 0.78, 0.1, 0.0, 1.0),
    ];
    let s = scene(Goal::new(1.5, 0.0, None), walls);
    for greedy in [false, true] {
        let p = baseline::plan(&s, example(), &PlanOptions { max_nodes: None, ..Default::default() }, greedy);
        assert!(!p.found);
        assert_eq!(p.status, PlanStatus::NoPath);
        assert!(p.footsteps.is_empty() && p.cost == 0 && p.stats.paths == 0);
        assert!(p.stats.expanded > 10, "the enclosure was searched");
        check_plan(&p, &s, example(), 0.02).expect("a missing plan is consistent");
    }
}

#[test]
fn boxed_in_goal_is_not_reached() {
    let walls = vec![
        rect(1, 1.0, 0.0, 0.1, 0.9, 0.0, 1.0),
        rect(2, 1.8, 0.0, 0.1, 0.9, 0.0, 1.0),
        rect(3, 1.4, 0.4, 0.7, 0.1, 0.0, 1.0),
        rect(4, 1.4, -0.4, 0.7, 0.1, 0.0, 1.0),
    ];
    let s = scene(Goal::new(1.4, 0.0, None), walls);
    let o = PlanOptions { max_nodes: Some(20_000), ..Default::default() };
    for greedy in [false, true] {
        let p = baseline::plan(&s, example(), &o, greedy);
        assert!(!p.found && p.footsteps.is_empty());
        assert!(matches!(p.status, PlanStatus::NoPath | PlanStatus::BudgetExhausted));
        assert!(p.stats.nodes <= 20_000 + DEFAULT_SET_SIZE);
    }
}

#[test]
fn budgets_are_honoured() {
    let s = scene(Goal::new(3.0, 1.0, None), vec![rect(1, 1.5, 0.3, 0.3, 0.6, 0.0, 0.3)]);
    let p = baseline::plan(&s, example(), &PlanOptions { max_nodes: Some(50), ..Default::default() }, false);
    assert_eq!(p.status, PlanStatus::BudgetExhausted);
    assert!(!p.found && p.footsteps.is_empty());
    assert!(p.stats.nodes >= 50 && p.stats.nodes < 50 + DEFAULT_SET_SIZE, "{}", p.stats.nodes);
    let t = baseline::plan(
        &corridor_with_bar(),
        example(),
        &PlanOptions { max_nodes: None, timeout_ms: Some(30.0), ..Default::default() },
        false,
    );
    assert_eq!(t.status, PlanStatus::BudgetExhausted);
    assert!(t.stats.planning_time_ms < 3_000.0, "{}", t.stats.planning_time_ms);
}

#[test]
fn same_input_same_plan() {
    let s = &small_scenes()[4];
    for greedy in [false, true] {
        let a = baseline::plan(s, robot_model(), &opts(), greedy);
        let b = baseline::plan(s, robot_model(), &opts(), greedy);
        assert_eq!(a.footsteps, b.footsteps);
        assert_eq!((a.cost, a.stats.nodes, a.stats.expanded), (b.cost, b.stats.nodes, b.stats.expanded));
    }
}

#[test]
fn a_step_over_a_low_bar_is_enhanced() {
    // A parametric robot whose normal steps are longer than a sole plus the bar: crossing is
    // possible from the normal set, but only as an enhanced step.
    let mut p = *example();
    p.max_step_length = 0.3;
    p.enhanced_reach = 0.34;
    let s = scene(Goal::new(1.2, 0.0, None), vec![rect(1, 0.6, 0.0, 0.04, 3.0, 0.0, 0.05)]);
    let plan = baseline::plan(&s, &p, &opts(), false);
    assert!(plan.found, "{:?}", plan.status);
    check_plan(&plan, &s, &p, 0.02).expect("invariants");
    let enhanced: Vec<_> = plan.footsteps.iter().filter(|f| f.kind == StepKind::Enhanced).collect();
    assert_eq!(enhanced.len(), 2, "each foot crosses once");
    assert!(enhanced.iter().all(|f| f.swing_height == p.enhanced_swing_height && f.cost == 4));
    // A bar taller than the enhanced lift cannot be crossed.
    let tall = scene(Goal::new(1.2, 0.0, None), vec![rect(1, 0.6, 0.0, 0.04, 3.0, 0.0, p.step_over_height)]);
    let mut q = p;
    q.enhanced_swing_height = p.step_over_height * 0.9;
    q.normal_swing_height = q.enhanced_swing_height * 0.5;
    let none = baseline::plan(&tall, &q, &PlanOptions { max_nodes: Some(30_000), ..Default::default() }, false);
    assert!(!none.found);
}

#[test]
fn custom_set_without_turns_cannot_meet_a_turned_goal_heading() {
    let p = example();
    let straight = FootstepSet::new(vec![
        Pose2::new(p.max_step_length, -p.stance_width, 0.0),
        Pose2::new(0.0, -p.stance_width, 0.0),
    ]);
    let s = scene(Goal::new(1.0, 0.0, Some(1.5)), vec![]);
    let plan = plan_with_set(&s, p, &PlanOptions::default(), false, &straight);
    assert!(!plan.found);
    assert_eq!(plan.status, PlanStatus::NoPath);
    let s2 = scene(Goal::new(1.0, 0.0, None), vec![]);
    let ok = plan_with_set(&s2, p, &PlanOptions::default(), false, &straight);
    assert!(ok.found);
    check_plan(&ok, &s2, p, 0.02).expect("invariants");
}

#[test]
fn arms_keep_the_robot_out_of_a_door_only_its_feet_fit() {
    // A 0.4 m door: wider than the feet (stance + sole width), narrower than the arms.
    let p = example();
    assert!(p.stance_width + p.foot_width < 0.4 - 0.05 && p.arm_span > 0.4);
    let door = |h: f64| {
        scene(
            Goal::new(1.4, 0.0, None),
            vec![rect(1, 0.7, 1.6, 0.1, 2.8, 0.0, h), rect(2, 0.7, -1.6, 0.1, 2.8, 0.0, h)],
        )
    };
    let o = PlanOptions { max_nodes: Some(30_000), ..Default::default() };
    // Low walls: the feet walk through the door.
    let low = door(0.3);
    let through = baseline::plan(&low, p, &o, false);
    assert!(through.found, "{:?}", through.status);
    check_plan(&through, &low, p, 0.02).expect("invariants");
    assert!(through.footsteps[2..].iter().all(|f| f.kind == StepKind::Straight));
    // Tall walls: facing the door the arms hit them; the way through is sideways (arm span
    // along the walking line), which takes turning steps and costs more.
    let tall = door(1.0);
    for greedy in [false, true] {
        let plan = baseline::plan(&tall, p, &o, greedy);
        check_plan(&plan, &tall, p, 0.02).expect("invariants");
        if plan.found {
            assert!(plan.footsteps.iter().any(|f| f.kind == StepKind::Turning));
            assert!(plan.cost > through.cost);
        }
    }
}

fn arb_obstacle() -> impl Strategy<Value = (f64, f64, f64, f64, f64, f64)> {
    (
        0.3f64..1.5,
        -0.8f64..0.8,
        0.03f64..0.4,
        0.03f64..0.4,
        0.0f64..std::f64::consts::PI,
        prop_oneof![0.02f64..0.1, 0.15f64..0.55, 0.7f64..1.5],
    )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    #[test]
    fn random_small_scenes_give_valid_plans(
        obs in prop::collection::vec(arb_obstacle(), 0..5),
        gx in 0.6f64..1.6, gy in -0.5f64..0.5, theta in -0.6f64..0.6,
        heading in prop::option::of(-0.8f64..0.8),
        greedy in any::<bool>(), parametric in any::<bool>(),
    ) {
        let obstacles: Vec<Obstacle> = obs.iter().enumerate()
            .map(|(i, &(x, y, l, w, r, h))| rect(i as u32 + 1, x, y, l, w, r, h)).collect();
        let s = Scene::new(None, Pose2::new(0.0, 0.0, theta), Goal::new(gx, gy, heading), obstacles).expect("scene");
        let m: &dyn StepModel = if parametric { example() } else { robot_model() };
        prop_assume!(s.validate_for(m.params()).is_ok());
        let o = PlanOptions { max_nodes: Some(60_000), ..Default::default() };
        let p = baseline::plan(&s, m, &o, greedy);
        check_plan(&p, &s, m, 0.02).map_err(TestCaseError::fail)?;
        // Found means found; a plan may also come with a spent budget (the anytime A*'s
        // refinement cut short), and then it does not claim optimality.
        prop_assert!(p.status != PlanStatus::Found || p.found);
        if p.found && p.status == PlanStatus::BudgetExhausted {
            prop_assert_eq!(p.stats.optimal, Some(false));
        }
        if p.found {
            prop_assert_eq!(p.cost, p.footsteps.iter().map(|f| f.cost).sum::<u32>());
        }
    }
}

/// Prints nodes, expansions and times; run with `--ignored --nocapture` (release for timings).
#[test]
#[ignore]
fn profile_box() {
    let s = scene(Goal::new(3.0, 0.0, None), vec![rect(1, 1.5, 0.0, 0.3, 0.6, 0.0, 0.3)]);
    let p = baseline::plan(&s, robot_model(), &PlanOptions { max_nodes: Some(5_000_000), ..Default::default() }, false);
    eprintln!(
        "box astar cost={} nodes={} exp={} t={:.1}ms",
        p.cost, p.stats.nodes, p.stats.expanded, p.stats.planning_time_ms
    );
}

/// The human-like planner on the same scenes, for comparison (`--ignored --nocapture`).
#[test]
#[ignore]
fn measure_humanlike() {
    let scenes = [
        ("open diag", scene(Goal::new(1.5, 0.8, Some(1.0)), vec![])),
        ("box", scene(Goal::new(3.0, 0.0, None), vec![rect(1, 1.5, 0.0, 0.3, 0.6, 0.0, 0.3)])),
        ("bar", corridor_with_bar()),
    ];
    for (name, s) in &scenes {
        let p = footplan::planner::plan_with_model(s, robot_model(), &PlanOptions::default()).expect("plans");
        eprintln!(
            "{name} humanlike found={} cost={} nodes={} exp={} t={:.1}ms",
            p.found, p.cost, p.stats.nodes, p.stats.expanded, p.stats.planning_time_ms
        );
    }
}

#[test]
#[ignore]
fn measure() {
    let sets = default_set(robot_model());
    eprintln!("saika3 set ({}): {:?}", sets.len(), sets.placements());
    eprintln!("params {:?}", robot_model().params());
    let scenes = [
        ("open 2m", scene(Goal::new(2.0, 0.0, None), vec![])),
        ("open diag", scene(Goal::new(1.5, 0.8, Some(1.0)), vec![])),
        ("box", scene(Goal::new(3.0, 0.0, None), vec![rect(1, 1.5, 0.0, 0.3, 0.6, 0.0, 0.3)])),
        ("bar", corridor_with_bar()),
    ];
    for (name, s) in &scenes {
        for m in models() {
            for greedy in [false, true] {
                let p = baseline::plan(s, m, &PlanOptions { max_nodes: Some(5_000_000), ..Default::default() }, greedy);
                eprintln!(
                    "{name} {} found={} {:?} cost={} nodes={} exp={} t={:.1}ms",
                    p.planner, p.found, p.status, p.cost, p.stats.nodes, p.stats.expanded, p.stats.planning_time_ms
                );
                check_plan(&p, s, m, 0.02).expect("invariants");
            }
        }
    }
}
