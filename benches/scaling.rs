//! Scaling with obstacle count: seeded random rooms (`scene::generate::random_room`) of 20,
//! 200, 2,000 and 20,000 obstacles at 0.5 obstacles per m², planned by the human-like planner
//! (27 lines, branch-and-bound) and by A*, both under budgets, on two trips per room: corner to
//! corner, and a fixed 6 m walk across the centre (criterion times the latter). Budget
//! exhaustion is reported as such. Writes the `scaling` section of `benches/RESULTS.md` (and `target/scaling-table.md`).
//!
//! `cargo bench --bench scaling`; set `FOOTPLAN_BENCH_TABLE_ONLY=1` to skip criterion.

mod common;
use common::*;

use std::fmt::Write as _;
use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use footplan::planner::{Plan, PlanOptions, PlannerKind, SearchMode, StepKind, plan};
use footplan::robot::Robot;
use footplan::scene::Scene;
use footplan::scene::generate::{random_room, room_side};

const DENSITY: f64 = 0.5;
const SEED: u64 = 2007;
const COUNTS: [usize; 4] = [20, 200, 2_000, 20_000];
/// Length of the fixed trip across each room's centre: the same walk whatever the room size,
/// so what changes with `n` is only how many obstacles are in the room, not in the way.
const TRIP_M: f64 = 6.0;
const CORNER: &str = "corner to corner";
const FIXED: &str = "6 m across the centre";

/// The same room with a fixed-length trip through its centre; the start and goal are nudged
/// sideways (deterministically) until both stances are clear.
fn fixed_trip(room: &Scene, params: &footplan::robot::WalkingParams) -> Scene {
    let side = (room.goal.x - room.start.x).abs().max((room.goal.y - room.start.y).abs()) + 0.8;
    let c = side / 2.0;
    for k in 0..200 {
        let dy = if k % 2 == 0 { 0.07 * k as f64 } else { -0.07 * k as f64 };
        let start = footplan::geometry::Pose2::new(c - TRIP_M / 2.0, c + dy, 0.0);
        let goal = footplan::scene::Goal::new(c + TRIP_M / 2.0, c + dy, None);
        if let Ok(s) = Scene::new(Some(format!("{TRIP_M} m trip")), start, goal, room.obstacles.clone())
            && s.validate_for(params).is_ok()
        {
            return s;
        }
    }
    panic!("no clear {TRIP_M} m trip found in the room");
}

/// The human-like planner stopped after this long: the anytime use, best plan found so far.
const ANYTIME_MS: f64 = 20.0;
const ANYTIME: &str = "humanlike 27 lines bnb, 20 ms budget";

/// Budgets: the human-like planner and A* both stop here at the latest.
const MAX_NODES: usize = 2_000_000;
const TIMEOUT_MS: f64 = 20_000.0;

fn configs() -> Vec<(&'static str, PlanOptions)> {
    vec![
        (
            "humanlike 27 lines bnb",
            PlanOptions {
                mesh_lines: 27,
                search: SearchMode::BranchAndBound,
                max_nodes: Some(MAX_NODES),
                timeout_ms: Some(TIMEOUT_MS),
                ..PlanOptions::default()
            },
        ),
        (
            ANYTIME,
            PlanOptions {
                mesh_lines: 27,
                search: SearchMode::BranchAndBound,
                timeout_ms: Some(ANYTIME_MS),
                ..PlanOptions::default()
            },
        ),
        (
            "astar",
            PlanOptions {
                planner: PlannerKind::AStar,
                max_nodes: Some(MAX_NODES),
                timeout_ms: Some(TIMEOUT_MS),
                ..PlanOptions::default()
            },
        ),
    ]
}

struct Row {
    trip: &'static str,
    obstacles: usize,
    side: f64,
    gen_ms: f64,
    config: &'static str,
    plan: Plan,
    median_ms: f64,
    runs: usize,
}

fn table(rows: &[Row]) -> String {
    let mut md = String::new();
    let _ = writeln!(md, "## Scaling with obstacle count (`cargo bench --bench scaling`)\n");
    let _ = writeln!(md, "{}\n", provenance());
    let _ = writeln!(
        md,
        "Rooms from `scene::generate::random_room(n, seed {SEED}, {DENSITY} per m², saika3 params)`: square rooms \
         whose side grows with √n, start near one corner, goal near the opposite one (so the path also grows \
         with √n). Both planners run with a budget of {MAX_NODES} nodes / {} s; `budget_exhausted` means the \
         budget ran out (the plan, if any, is the best found by then). Median of N runs (`Instant`).\n",
        TIMEOUT_MS / 1e3
    );
    let _ = writeln!(
        md,
        "Two trips per room: *{CORNER}* (the path, and the obstacles in its way, grow with √n) and *{FIXED}* \
         (a {TRIP_M} m walk through the same room: the obstacles in the way stay about the same while the \
         room fills up — the human-like planner's cost should not grow with n). The row *{ANYTIME}* is the \
         same search stopped after {ANYTIME_MS} ms: branch and bound is anytime, and this is the plan a \
         controller with that budget gets.\n"
    );
    let _ = writeln!(
        md,
        "| trip | obstacles | room side m | generate ms | planner | status | nodes | expanded | paths | median ms (N) | cost | steps | µs per node |"
    );
    let _ = writeln!(md, "|---|---:|---:|---:|---|---|---:|---:|---:|---:|---:|---:|---:|");
    for r in rows {
        let s = &r.plan.stats;
        let steps = r.plan.footsteps.iter().filter(|f| f.kind != StepKind::Initial).count();
        let _ = writeln!(
            md,
            "| {} | {} | {:.1} | {} | {} | {} | {} | {} | {} | {} ({}) | {} | {} | {:.2} |",
            r.trip,
            r.obstacles,
            r.side,
            fmt_ms(r.gen_ms),
            r.config,
            r.plan.status.name(),
            s.nodes,
            s.expanded,
            s.paths,
            fmt_ms(r.median_ms),
            r.runs,
            if r.plan.found { r.plan.cost.to_string() } else { "–".into() },
            if r.plan.found { steps.to_string() } else { "–".into() },
            r.median_ms * 1e3 / s.nodes.max(1) as f64,
        );
    }
    let _ = writeln!(md, "\n### Human-like vs A* by obstacle count\n");
    let _ =
        writeln!(md, "| trip | obstacles | speed-up (A* ms / HL ms) | node ratio (A* / HL) | cost ratio (HL / A*) |");
    let _ = writeln!(md, "|---|---:|---:|---:|---:|");
    for (trip, n) in [CORNER, FIXED].into_iter().flat_map(|t| COUNTS.map(|n| (t, n))) {
        let h = rows.iter().find(|r| r.trip == trip && r.obstacles == n && r.config.starts_with("humanlike"));
        let a = rows.iter().find(|r| r.trip == trip && r.obstacles == n && r.config == "astar");
        if let (Some(h), Some(a)) = (h, a) {
            let lb = if a.plan.status.name() == "budget_exhausted" { "≥ " } else { "" };
            let cost = if h.plan.found && a.plan.found {
                format!("{:.3}", f64::from(h.plan.cost) / f64::from(a.plan.cost.max(1)))
            } else {
                format!("n/a (HL {}, A* {})", h.plan.status.name(), a.plan.status.name())
            };
            let _ = writeln!(
                md,
                "| {trip} | {n} | {lb}{:.0}× | {lb}{:.0}× | {cost} |",
                a.median_ms / h.median_ms,
                a.plan.stats.nodes as f64 / h.plan.stats.nodes.max(1) as f64
            );
        }
    }
    md
}

fn scaling(c: &mut Criterion) {
    let robot = Robot::saika3().unwrap_or_else(|e| panic!("bundled model must load: {e}"));
    let params = robot.walking_params().unwrap_or_else(|e| panic!("walking params: {e}"));
    let table_only = std::env::var_os("FOOTPLAN_BENCH_TABLE_ONLY").is_some();
    let mut scenes = Vec::new();
    let mut rows = Vec::new();
    for n in COUNTS {
        let t = Instant::now();
        let scene = random_room(n, SEED, DENSITY, &params).expect("valid room");
        let gen_ms = t.elapsed().as_secs_f64() * 1e3;
        let fixed = fixed_trip(&scene, &params);
        for (trip, s) in [(CORNER, &scene), (FIXED, &fixed)] {
            for (label, opts) in configs() {
                let (p, median_ms, runs) = measure(s, &robot, &opts, 11);
                eprintln!(
                    "{n:>6} obstacles {trip:<22} {label:<24} {:<17} nodes {:>9} median {:>10.3} ms ({runs} runs) cost {}",
                    p.status.name(),
                    p.stats.nodes,
                    median_ms,
                    p.cost
                );
                rows.push(Row {
                    trip,
                    obstacles: n,
                    side: room_side(n, DENSITY),
                    gen_ms,
                    config: label,
                    plan: p,
                    median_ms,
                    runs,
                });
            }
        }
        scenes.push((n, fixed));
    }
    let md = table(&rows);
    let target = target_dir();
    let _ = std::fs::create_dir_all(&target);
    std::fs::write(target.join("scaling-table.md"), &md)
        .unwrap_or_else(|e| panic!("cannot write scaling-table.md: {e}"));
    write_section(&root().join("benches").join("RESULTS.md"), "scaling", &md);
    eprintln!("wrote {} and benches/RESULTS.md", target.join("scaling-table.md").display());
    if table_only {
        return;
    }

    let mut group = c.benchmark_group("scaling");
    group.sample_size(10).warm_up_time(Duration::from_millis(300)).measurement_time(Duration::from_secs(2));
    group.bench_function("random_room generate 20000", |b| {
        b.iter(|| random_room(black_box(20_000), SEED, DENSITY, &params).expect("valid room"))
    });
    for (n, scene) in &scenes {
        for (label, opts) in configs() {
            if label == ANYTIME {
                continue;
            }
            let slow =
                rows.iter().any(|r| r.trip == FIXED && r.obstacles == *n && r.config == label && r.median_ms > 1_500.0);
            if slow {
                eprintln!("scaling/{label}/{n}: skipped in criterion (> 1.5 s a run; see the table)");
                continue;
            }
            group.bench_with_input(BenchmarkId::new(label, n), scene, |b, s| {
                b.iter(|| plan(black_box(s), &robot, &opts))
            });
        }
    }
    group.finish();
}

criterion_group!(benches, scaling);
criterion_main!(benches);
