//! Micro-benchmarks of the planner's building blocks: one collision-mesh query (27 lines) and
//! one sole-overlap query in a 2,000-obstacle world, one swing sweep tested against an
//! obstacle (the outline split in two triangles, and prepared whole as a
//! [`footplan::geometry::ConvexQuad`]), one footstep through the legality rule, building that
//! world's BVHs, and one human-like plan (tree expansion) on a small 3-obstacle scene.
//!
//! Queries cycle through 256 fixed poses spread over the room, so the figures are averages over
//! hits and misses, not one lucky case. Besides criterion's report this writes the `micro`
//! section of `benches/RESULTS.md` from its own `Instant` timings.
//!
//! `cargo bench --bench micro`

mod common;
use common::*;

use std::fmt::Write as _;
use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{Criterion, criterion_group, criterion_main};
use footplan::collision::{CollisionWorld, Hull8};
use footplan::footstep::{PassOver, Stance, StepRules, SwingPosture, check_footstep};
use footplan::geometry::{ConvexQuad, Foot, Pose2, convex_overlap};
use footplan::planner::{PlanOptions, plan};
use footplan::robot::Robot;
use footplan::scene::Scene;
use footplan::scene::generate::{random_room, room_side};

const SMALL_SCENE: &str = r#"{"name": "three obstacles", "start": {"x": 0.0, "y": 0.0, "theta": 0.0}, "goal": {"x": 2.6, "y": 0.0},
  "obstacles": [
    {"id": 1, "corners": [[0.7, -0.25], [0.75, -0.25], [0.75, 0.25], [0.7, 0.25]], "height": 0.05},
    {"id": 2, "corners": [[1.3, -0.1], [1.6, -0.1], [1.6, 0.3], [1.3, 0.3]], "height": 0.3},
    {"id": 3, "corners": [[1.9, 0.6], [2.1, 0.6], [2.1, 0.9], [1.9, 0.9]], "height": 1.2}
  ]}"#;

/// 256 query poses over the room: a stance every so often, heading anywhere, moving `reach` m.
fn query_poses(side: f64, reach: f64) -> Vec<(Pose2, Pose2)> {
    let mut s = 0x1234_5678_9ABC_DEF0u64;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..256)
        .map(|_| {
            let (x, y, th) = (0.5 + next() * (side - 1.0), 0.5 + next() * (side - 1.0), next() * std::f64::consts::TAU);
            let from = Pose2::new(x, y, th);
            let to = Pose2::new(x + reach * th.cos(), y + reach * th.sin(), th);
            (from, to)
        })
        .collect()
}

/// Median over `batches` batches of `per` calls of `f`, in nanoseconds per call.
fn time_ns(batches: usize, per: usize, mut f: impl FnMut(usize)) -> f64 {
    let mut v = Vec::with_capacity(batches);
    let mut k = 0;
    for _ in 0..batches {
        let t = Instant::now();
        for _ in 0..per {
            f(k);
            k += 1;
        }
        v.push(t.elapsed().as_secs_f64() * 1e9 / per as f64);
    }
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn fmt_ns(ns: f64) -> String {
    if ns < 1e3 {
        format!("{ns:.0} ns")
    } else if ns < 1e6 {
        format!("{:.2} µs", ns / 1e3)
    } else {
        format!("{:.2} ms", ns / 1e6)
    }
}

fn micro(c: &mut Criterion) {
    let robot = Robot::saika3().unwrap_or_else(|e| panic!("bundled model must load: {e}"));
    let params = robot.walking_params().unwrap_or_else(|e| panic!("walking params: {e}"));
    let room = random_room(2_000, 7, 0.5, &params).expect("valid room");
    let side = room_side(2_000, 0.5);
    let world = CollisionWorld::new(&room, &params);
    let poses = query_poses(side, 0.3);
    let long = query_poses(side, 5.0);
    let small = Scene::from_json(SMALL_SCENE).unwrap_or_else(|e| panic!("{e}"));
    let opts = PlanOptions::default();
    let small_plan = plan(&small, &robot, &opts).unwrap_or_else(|e| panic!("{e}"));
    assert!(small_plan.found, "the small scene must be solvable");
    let hits = poses.iter().filter(|(a, b)| world.mesh_first_hit(a, b, 27).is_some()).count();
    let long_hits = long.iter().filter(|(a, b)| world.mesh_first_hit(a, b, 27).is_some()).count();
    let sole_hits = poses.iter().filter(|(a, _)| world.sole_overlap(a).is_some()).count();
    // Every (swing sweep, obstacle) pair whose boxes meet, over the 256 short moves: the pairs
    // the legality rule tests exactly.
    let mut sweeps: Vec<(Hull8, usize)> = Vec::new();
    for (a, b) in &poses {
        let hull = world.swing_hull(a, b);
        let (lo, hi) = hull.iter().fold(
            (
                nalgebra::Point2::new(f64::INFINITY, f64::INFINITY),
                nalgebra::Point2::new(f64::NEG_INFINITY, f64::NEG_INFINITY),
            ),
            |(lo, hi), p| (lo.inf(p), hi.sup(p)),
        );
        world.for_each_in_box(&lo, &hi, |i| sweeps.push((hull, i)));
    }
    assert!(!sweeps.is_empty(), "some sweeps must meet an obstacle's box");
    let obstacles = world.obstacles();
    let quads: Vec<ConvexQuad> = obstacles.iter().map(|o| ConvexQuad::new(&o.corners)).collect();
    let by_triangles = |(h, i): &(Hull8, usize)| obstacles[*i].triangles().iter().any(|t| convex_overlap(t, h, 0.0));
    let sweep_hits = sweeps.iter().filter(|q| by_triangles(q)).count();
    assert_eq!(sweeps.iter().filter(|(h, i)| quads[*i].overlaps(h)).count(), sweep_hits);
    // One step of a stance at each pose, the right foot swinging 0.25 m ahead: the rule as the
    // human-like planner asks it (no padding, nothing passed over, no area test).
    let steps: Vec<(Stance, Pose2)> = poses
        .iter()
        .map(|(a, _)| {
            let st = Stance::from_body(a, params.stance_width);
            let f = a.theta.sin_cos();
            (st, Pose2::new(st.right.x + 0.25 * f.1, st.right.y + 0.25 * f.0, a.theta))
        })
        .collect();
    let rules = StepRules {
        sole_margin: None,
        pass_over: PassOver::Nothing,
        check_area: false,
        lift: params.enhanced_swing_height,
    };
    let legal = |(st, to): &(Stance, Pose2)| {
        check_footstep(&world, &params, st, Foot::Right, to, None, SwingPosture::Normal, &rules)
    };
    let legal_steps = steps.iter().filter(|s| legal(s).is_ok()).count();

    // Own timings for RESULTS.md.
    let mesh_ns = time_ns(51, 2_000, |k| {
        let (a, b) = &poses[k % poses.len()];
        black_box(world.mesh_first_hit(black_box(a), black_box(b), 27));
    });
    let long_ns = time_ns(51, 500, |k| {
        let (a, b) = &long[k % long.len()];
        black_box(world.mesh_first_hit(black_box(a), black_box(b), 27));
    });
    let sole_ns = time_ns(51, 5_000, |k| {
        black_box(world.sole_overlap(black_box(&poses[k % poses.len()].0)));
    });
    let tri_ns = time_ns(51, 5_000, |k| {
        black_box(by_triangles(black_box(&sweeps[k % sweeps.len()])));
    });
    let quad_ns = time_ns(51, 5_000, |k| {
        let (h, i) = &sweeps[k % sweeps.len()];
        black_box(quads[*i].overlaps(black_box(h)));
    });
    let rule_ns = time_ns(51, 5_000, |k| {
        black_box(legal(black_box(&steps[k % steps.len()])).ok());
    });
    let valid = room.validate_for(&params).is_ok();
    let validate_ns = time_ns(31, 20, |_| {
        black_box(black_box(&room).validate_for(&params).is_ok());
    });
    let build_ns = time_ns(21, 3, |_| {
        black_box(CollisionWorld::new(black_box(&room), &params));
    });
    let plan_ns = time_ns(31, 20, |_| {
        black_box(plan(black_box(&small), &robot, &opts).ok());
    });
    let gen_ns = time_ns(7, 1, |_| {
        black_box(random_room(2_000, 7, 0.5, &params).expect("valid room"));
    });
    let mut md = String::new();
    let _ = writeln!(md, "## Micro-benchmarks (`cargo bench --bench micro`)\n");
    let _ = writeln!(md, "{}\n", provenance());
    let _ = writeln!(
        md,
        "World: `random_room(2000, seed 7, 0.5 per m²)` ({side:.1} m square), saika3 walking parameters. \
         Queries cycle through 256 fixed poses (random headings; 0.3 m moves — one step — and 5 m galleries, \
         like the planner's look toward a waypoint): {hits}/256 short and {long_hits}/256 long mesh queries hit, \
         {sole_hits}/256 soles overlap. Median of batches, `Instant`; criterion's figures are in \
         `target/criterion/micro/`.\n"
    );
    let _ = writeln!(md, "| operation | time per call |");
    let _ = writeln!(md, "|---|---:|");
    let _ = writeln!(md, "| `CollisionWorld::mesh_first_hit`, 27 lines, 2,000 obstacles | {} |", fmt_ns(mesh_ns));
    let _ = writeln!(
        md,
        "| `CollisionWorld::mesh_first_hit`, 27 lines, 5 m gallery, 2,000 obstacles | {} |",
        fmt_ns(long_ns)
    );
    let _ = writeln!(md, "| `CollisionWorld::sole_overlap`, 2,000 obstacles | {} |", fmt_ns(sole_ns));
    let _ = writeln!(
        md,
        "| a swing sweep against an obstacle whose box it meets ({} pairs, {sweep_hits} overlapping): two triangles, `convex_overlap` each | {} |",
        sweeps.len(),
        fmt_ns(tri_ns)
    );
    let _ =
        writeln!(md, "| the same pairs, the outline prepared whole (`ConvexQuad::overlaps`) | {} |", fmt_ns(quad_ns));
    let _ = writeln!(
        md,
        "| `check_footstep`, a 0.25 m step from a stance at each pose ({legal_steps}/256 legal), 2,000 obstacles | {} |",
        fmt_ns(rule_ns)
    );
    let _ = writeln!(
        md,
        "| `Scene::validate_for`, 2,000 obstacles (start and goal stances against each; valid: {valid}) | {} |",
        fmt_ns(validate_ns)
    );
    let _ = writeln!(md, "| `CollisionWorld::new`, 2,000 obstacles (8,000 edges) | {} |", fmt_ns(build_ns));
    let _ = writeln!(
        md,
        "| human-like plan (27 lines, bnb), 3 obstacles: {} nodes, {} paths, cost {} | {} ({:.0} ns/node) |",
        small_plan.stats.nodes,
        small_plan.stats.paths,
        small_plan.cost,
        fmt_ns(plan_ns),
        plan_ns / small_plan.stats.nodes.max(1) as f64
    );
    let _ = writeln!(md, "| `random_room(2000, …)` | {} |", fmt_ns(gen_ns));
    write_section(&root().join("benches").join("RESULTS.md"), "micro", &md);
    eprintln!("{md}");

    let mut group = c.benchmark_group("micro");
    group.warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(3));
    let mut k = 0usize;
    group.bench_function("mesh_first_hit 27 lines 2000 obstacles", |b| {
        b.iter(|| {
            k = (k + 1) % poses.len();
            let (a, t) = &poses[k];
            world.mesh_first_hit(black_box(a), black_box(t), 27)
        })
    });
    let mut k = 0usize;
    group.bench_function("mesh_first_hit 27 lines 5 m 2000 obstacles", |b| {
        b.iter(|| {
            k = (k + 1) % long.len();
            let (a, t) = &long[k];
            world.mesh_first_hit(black_box(a), black_box(t), 27)
        })
    });
    let mut k = 0usize;
    group.bench_function("sole_overlap 2000 obstacles", |b| {
        b.iter(|| {
            k = (k + 1) % poses.len();
            world.sole_overlap(black_box(&poses[k].0))
        })
    });
    let mut k = 0usize;
    group.bench_function("sweep against obstacle, two triangles", |b| {
        b.iter(|| {
            k = (k + 1) % sweeps.len();
            by_triangles(black_box(&sweeps[k]))
        })
    });
    let mut k = 0usize;
    group.bench_function("sweep against obstacle, ConvexQuad", |b| {
        b.iter(|| {
            k = (k + 1) % sweeps.len();
            let (h, i) = &sweeps[k];
            quads[*i].overlaps(black_box(h))
        })
    });
    let mut k = 0usize;
    group.bench_function("check_footstep 2000 obstacles", |b| {
        b.iter(|| {
            k = (k + 1) % steps.len();
            legal(black_box(&steps[k])).ok()
        })
    });
    group.bench_function("plan humanlike 3 obstacles", |b| b.iter(|| plan(black_box(&small), &robot, &opts)));
    // The scene's own check before any planning (start and goal stances against every
    // obstacle, outside the planner's clock): a scan that must stay a bounding-box scan.
    group.bench_function("Scene::validate_for 2000 obstacles", |b| {
        b.iter(|| black_box(&room).validate_for(&params).is_ok())
    });
    group.sample_size(20);
    group.bench_function("CollisionWorld::new 2000 obstacles", |b| {
        b.iter(|| CollisionWorld::new(black_box(&room), &params))
    });
    group.finish();
}

criterion_group!(benches, micro);
criterion_main!(benches);
