//! Integration and property tests of the walking pipeline: timing, swings over obstacles,
//! the preview-control CoM pattern and the whole-body legs, on the bundled robot.

mod common;
use common::robot;

use footplan::geometry::{Pose2, convex_overlap, sole_corners};
use footplan::planner::{Plan, PlanOptions, StepKind, plan};
use footplan::scene::{Obstacle, Scene, generate::random_room};
use footplan::walking::{SwingProfile, WalkOptions, WalkPattern};
use proptest::prelude::*;

fn options() -> WalkOptions {
    WalkOptions::for_robot(robot()).expect("options from the URDF")
}

fn room20() -> (Scene, Plan) {
    let scene = Scene::load(concat!(env!("CARGO_MANIFEST_DIR"), "/assets/scenes/room20.json")).expect("room20");
    let p = plan(&scene, robot(), &PlanOptions::default()).expect("plans");
    assert!(p.found);
    (scene, p)
}

/// Independent 3-D check: the prism `sole × [z, z + ankle]` against every obstacle prism
/// `corners × [0, height]`, by the obstacle's triangles and the separating-axis test.
fn prism_hits(sole: [f64; 4], o: &WalkOptions, obstacles: &[Obstacle]) -> usize {
    let c = sole_corners(&Pose2::new(sole[0], sole[1], sole[3]), o.swing.foot_length, o.swing.foot_width);
    obstacles
        .iter()
        .filter(|ob| sole[2] < ob.height && ob.triangles().iter().any(|t| convex_overlap(t, &c, 0.0)))
        .count()
}

/// Every invariant of a walk; returns the smallest ZMP margin.
fn check_walk(w: &WalkPattern, scene: &Scene, o: &WalkOptions) -> Result<f64, String> {
    let mut min_margin = f64::INFINITY;
    for k in 0..w.t.len() {
        for sole in [w.left[k], w.right[k]] {
            if prism_hits(sole, o, &scene.obstacles) > 0 {
                return Err(format!("sole box meets an obstacle at t = {:.2}: {sole:?}", w.t[k]));
            }
        }
        min_margin = min_margin.min(w.zmp_margin[k]);
    }
    let c = w.checks();
    if c.sole_intersections != 0 || c.zmp_excursions != 0 {
        return Err(format!("checks: {c:?}"));
    }
    if min_margin <= 0.0 {
        return Err(format!("ZMP margin {min_margin}"));
    }
    // The ZMP of the CoM motion, recomputed from the samples: cart-table with vertical motion.
    for k in 0..w.t.len() {
        let f = w.com[k][2] / (footplan::walking::GRAVITY + w.com_acc[k][2]);
        let zx = w.com[k][0] - f * w.com_acc[k][0];
        if (zx - w.zmp[k][0]).abs() > 1e-12 {
            return Err(format!("ZMP sample {k} inconsistent with the CoM"));
        }
    }
    // Each swing leaves and lands exactly on its footstep.
    for (s, tr) in w.timed.steps.iter().zip(&w.swings.swings) {
        let a = tr.sole_at(s.lift_off);
        let b = tr.sole_at(s.touch_down);
        if a != [s.from.x, s.from.y, 0.0, s.from.theta] || b != [s.to.x, s.to.y, 0.0, s.to.theta] {
            return Err(format!("swing of footstep {} does not start and end on its soles", s.index));
        }
    }
    Ok(min_margin)
}

#[test]
fn room20_walks_with_zmp_inside_and_soles_clear() {
    let (scene, p) = room20();
    let o = options();
    let w = WalkPattern::generate(&p, &scene, &o).expect("pattern");
    let margin = check_walk(&w, &scene, &o).expect("invariants");
    let c = w.checks();
    eprintln!(
        "room20: {} steps, {:.2} s, {} samples, ZMP margin {:.4} m, tracking max {:.4} m rms {:.4} m, sole clearance {:?}",
        w.timed.steps.len(),
        w.timed.duration,
        c.samples,
        margin,
        c.max_tracking_error,
        c.rms_tracking_error,
        c.min_sole_clearance
    );
    // Enhanced steps step over their obstacle with the Fig. 5 profile, at least 0.12 m up.
    for (s, tr) in w.timed.steps.iter().zip(&w.swings.swings) {
        if s.kind == StepKind::Enhanced {
            assert!(tr.profile.height() >= 0.12 - 1e-12);
        }
        if !tr.obstacles_under.is_empty() {
            assert!(matches!(tr.profile, SwingProfile::StepOver { .. }));
            assert!(tr.profile.height() >= tr.obstacle_height + o.swing.clearance - 1e-12);
        }
    }
}

/// A low thin bar across a corridor of tall walls: only stepping over reaches the goal.
fn bar_corridor() -> (Scene, Plan) {
    use footplan::scene::Goal;
    let obstacles = vec![
        common::rect(1, 1.0, 0.0, 0.05, 1.0, 0.0, 0.05),
        common::rect(2, 1.0, 0.8, 2.0, 0.6, 0.0, 1.0),
        common::rect(3, 1.0, -0.8, 2.0, 0.6, 0.0, 1.0),
    ];
    let scene = Scene::new(None, Pose2::new(0.0, 0.0, 0.0), Goal::new(2.0, 0.0, None), obstacles).expect("scene");
    let p = plan(&scene, robot(), &PlanOptions::default()).expect("plans");
    assert!(p.found);
    (scene, p)
}

#[test]
fn the_bar_is_stepped_over_with_the_stated_clearance() {
    let (scene, p) = bar_corridor();
    let o = options();
    let w = WalkPattern::generate(&p, &scene, &o).expect("pattern");
    let margin = check_walk(&w, &scene, &o).expect("invariants");
    let over: Vec<_> = w.swings.swings.iter().filter(|s| s.obstacles_under.contains(&1)).collect();
    assert_eq!(over.len(), 2, "both feet cross the bar");
    for s in &over {
        assert!(matches!(s.profile, SwingProfile::StepOver { .. }));
        assert!(s.profile.height() >= 0.12 - 1e-12, "the chapter's 0.12 m lift");
    }
    let c = w.checks();
    let clearance = c.min_sole_clearance.expect("soles pass over the bar");
    assert!(clearance >= o.swing.clearance - 1e-9, "{clearance}");
    eprintln!(
        "bar corridor: sole clearance {clearance:.4} m over the 0.05 m bar, ZMP margin {margin:.4} m, tracking max {:.4} m",
        c.max_tracking_error
    );
}

#[test]
fn a_bell_over_the_bar_would_be_caught() {
    // The checker is not vacuous: a low bell over the bar meets it.
    let (scene, p) = bar_corridor();
    let o = options();
    let mut w = WalkPattern::generate(&p, &scene, &o).expect("pattern");
    let Some(k) = w.swings.swings.iter().position(|s| !s.obstacles_under.is_empty()) else {
        panic!("the plan steps over the bar");
    };
    w.swings.swings[k].profile = SwingProfile::Bell { apex: 0.02 };
    let s = &w.swings.swings[k];
    let hits = (0..=200)
        .map(|i| s.sole_at(s.t0 + (s.t1 - s.t0) * i as f64 / 200.0))
        .filter(|sole| prism_hits(*sole, &o, &scene.obstacles) > 0)
        .count();
    assert!(hits > 0);
}

/// Plans and walks one random room; `None` when the planner finds no plan.
fn walk_random(seed: u64, count: usize) -> Option<Result<(f64, usize), String>> {
    let params = robot().walking_params().expect("params");
    let scene = random_room(count, seed, 0.5, &params).ok()?;
    let opts = PlanOptions { timeout_ms: Some(2_000.0), ..Default::default() };
    let p = plan(&scene, robot(), &opts).ok()?;
    if !p.found {
        return None;
    }
    let o = options();
    Some(match WalkPattern::generate(&p, &scene, &o) {
        Ok(w) => {
            let overs = w.swings.swings.iter().filter(|s| !s.obstacles_under.is_empty()).count();
            check_walk(&w, &scene, &o).map(|m| (m, overs))
        }
        Err(e) => Err(format!("seed {seed}: {e}")),
    })
}

/// The batch target: 0 sole–obstacle intersections and 0 ZMP excursions over random plans.
/// `FOOTPLAN_WALK_BATCH=200 cargo test --release --test walking random_batch` runs the full
/// 200; CI runs the default sample.
#[test]
fn random_batch() {
    let n: u64 = std::env::var("FOOTPLAN_WALK_BATCH").ok().and_then(|v| v.parse().ok()).unwrap_or(12);
    let (mut walked, mut min_margin, mut step_overs) = (0, f64::INFINITY, 0);
    for seed in 0..n {
        if let Some(r) = walk_random(1000 + seed, 20) {
            let (m, overs) = r.unwrap_or_else(|e| panic!("seed {}: {e}", 1000 + seed));
            min_margin = min_margin.min(m);
            step_overs += overs;
            walked += 1;
        }
    }
    eprintln!(
        "random batch: {walked} of {n} rooms walked ({step_overs} step-overs), 0 intersections, 0 excursions, min ZMP margin {min_margin:.4} m"
    );
    assert!(walked * 2 >= n as usize, "too few plans found: {walked} of {n}");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 8, .. ProptestConfig::default() })]
    #[test]
    fn random_plans_keep_soles_clear_and_zmp_inside(seed in any::<u64>(), count in 4usize..16) {
        if let Some(r) = walk_random(seed, count) {
            prop_assert!(r.is_ok(), "{:?}", r);
        }
    }
}

#[test]
fn whole_body_legs_reproduce_the_soles_and_the_com() {
    use footplan::geometry::Foot;
    use footplan::walking::WholeBody;
    for (scene, p) in [room20()] {
        let o = options();
        let w = WalkPattern::generate(&p, &scene, &o).expect("pattern");
        let r = robot();
        let m = WholeBody::new(r).expect("legs").solve(&w).expect("reachable");
        assert_eq!(m.q.len(), w.t.len());
        // Independent FK: the robot's own sole_pose (root frame, planar) composed with the pelvis,
        // and the foot height from the link pose and the ankle height.
        let mut worst: f64 = 0.0;
        for k in (0..w.t.len()).step_by(7) {
            let [px, py, pz, yaw] = m.pelvis[k];
            for (foot, want, link) in [(Foot::Left, w.left[k], "l_foot"), (Foot::Right, w.right[k], "r_foot")] {
                let s = r.sole_pose(foot, &m.q[k]).expect("fk");
                let (c, sn) = (yaw.cos(), yaw.sin());
                let x = px + c * s.x - sn * s.y;
                let y = py + sn * s.x + c * s.y;
                let z = pz + r.link_pose(link, &m.q[k]).expect("fk").translation.vector.z - r.ankle_height();
                let dyaw = footplan::geometry::wrap_angle(yaw + s.theta - want[3]);
                worst =
                    worst.max((x - want[0]).abs()).max((y - want[1]).abs()).max((z - want[2]).abs()).max(dyaw.abs());
            }
        }
        assert!(worst < 1e-6, "FK of the joint angles misses the soles by {worst}");
        assert!(m.max_com_residual < 1e-6, "CoM residual {}", m.max_com_residual);
        eprintln!(
            "whole body: {} samples, sole residual {:.1e}, CoM residual {:.1e}",
            m.q.len(),
            m.max_sole_residual,
            m.max_com_residual
        );
    }
}

#[test]
fn a_sole_out_of_reach_is_a_clear_error() {
    use footplan::walking::{WalkingError, WholeBody};
    let (scene, p) = room20();
    let mut w = WalkPattern::generate(&p, &scene, &options()).expect("pattern");
    // Lift the left sole 0.5 m at one sample: no leg reaches that.
    let k = w.t.len() / 2;
    w.left[k][2] = 0.5;
    let e = WholeBody::new(robot()).expect("legs").solve(&w).unwrap_err();
    assert!(matches!(e, WalkingError::Unreachable { foot: "left", .. }), "{e}");
    assert!(e.to_string().contains(&format!("t = {:.3}", w.t[k])), "{e}");
}
#[test]
fn the_step_over_legs_are_solved_or_refused_by_name() {
    // Saika-3's trailing leg meets its hip-pitch or ankle-pitch limit while the foot lifts
    // behind the body to cross the bar: the solver must say which joint, never return angles.
    use footplan::walking::{WalkingError, WholeBody};
    let (scene, p) = bar_corridor();
    let w = WalkPattern::generate(&p, &scene, &options()).expect("pattern");
    match WholeBody::new(robot()).expect("legs").solve(&w) {
        Ok(m) => assert!(m.max_sole_residual < 1e-6),
        Err(WalkingError::Unreachable { reason, .. }) => assert!(reason.contains("joint '"), "{reason}"),
        Err(e) => panic!("unexpected error {e}"),
    }
}

#[test]
fn a_sole_grazing_a_tall_obstacle_is_not_a_step_over() {
    // Found by the property test: a heel passing within the 5 mm growth of a 0.44 m box.
    let r = walk_random(13_188_838_810_970_745_627, 14).expect("the planner finds this room");
    assert!(r.is_ok(), "{r:?}");
}

#[test]
fn a_walk_too_long_to_sample_is_refused_before_it_is_sampled() {
    // A 10 km trip once filled over 2 GB of samples; the limit answers before any is made.
    use footplan::walking::{MAX_SAMPLES, WalkingError};
    let (scene, p) = room20();
    let mut o = options();
    o.timing.single_support = 60.0;
    o.timing.double_support = 60.0;
    o.preview.dt = 0.001;
    let e = WalkPattern::generate(&p, &scene, &o).unwrap_err();
    let WalkingError::TooManySamples { samples, limit, .. } = e else { panic!("{e}") };
    assert_eq!(limit, MAX_SAMPLES);
    assert!(samples > MAX_SAMPLES as f64);
    // The same plan at its usual timing is sampled whole.
    let w = WalkPattern::generate(&p, &scene, &options()).expect("pattern");
    assert!(w.t.len() <= MAX_SAMPLES);
}

/// The bundled URDF with every length (origins, box sizes, radii, cylinder lengths; not the
/// joint axes) times `k`, and its sidecar's swing heights likewise.
fn saika_scaled(k: f64) -> footplan::robot::Robot {
    let urdf = include_str!("../assets/saika3.urdf");
    let mut out = String::with_capacity(urdf.len());
    let mut rest = urdf;
    while let Some(at) =
        ["xyz=\"", "size=\"", "radius=\"", "length=\""].iter().filter_map(|a| rest.find(a).map(|i| (i, a.len()))).min()
    {
        let (i, n) = at;
        let end = rest[i + n..].find('"').expect("closing quote") + i + n;
        let is_axis = rest[..i].trim_end().ends_with("<axis");
        out.push_str(&rest[..i + n]);
        let values = &rest[i + n..end];
        if is_axis {
            out.push_str(values);
        } else {
            let scaled: Vec<String> =
                values.split_whitespace().map(|v| (v.parse::<f64>().expect("number") * k).to_string()).collect();
            out.push_str(&scaled.join(" "));
        }
        rest = &rest[end..];
    }
    out.push_str(rest);
    let mut sidecar: serde_json::Value =
        serde_json::from_str(include_str!("../assets/saika3.footplan.json")).expect("sidecar");
    for posture in ["normal", "enhanced"] {
        let h = sidecar["swing_height"][posture].as_f64().expect("swing height");
        sidecar["swing_height"][posture] = (h * k).into();
    }
    footplan::robot::Robot::from_urdf_str(&out, Some(&sidecar.to_string())).expect("scaled robot")
}

#[test]
fn a_tall_robot_starts_walking_without_a_jolt() {
    // Three times Saika-3 (CoM 1.6 m high) once had its ZMP 0.44 m off the reference at
    // t = 0.01 s, outside the soles: the default durations suit a short pendulum only.
    let tall = saika_scaled(3.0);
    let o = WalkOptions::for_robot(&tall).expect("options");
    assert!(o.preview.com_height > 1.4, "CoM at {} m", o.preview.com_height);
    let short = options();
    assert!(o.timing.single_support > 1.5 * short.timing.single_support);
    let scene =
        Scene::from_json(r#"{"start":{"x":0,"y":0,"theta":0},"goal":{"x":6,"y":0.5},"obstacles":[]}"#).expect("scene");
    let p = plan(&scene, &tall, &PlanOptions::default()).expect("plans");
    assert!(p.found);
    let w = WalkPattern::generate(&p, &scene, &o).expect("pattern");
    let c = w.checks();
    assert_eq!(c.zmp_excursions, 0, "{c:?}");
    assert!(c.max_tracking_error < 0.05, "{c:?}");
    // The scaling leaves the bundled robot's durations as they are.
    assert_eq!(short.timing, footplan::walking::TimingOptions::default());
}
