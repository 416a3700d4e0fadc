//! The chapter's experiments (section 6) on every bundled scene: the human-like planner with
//! 3 and 27 mesh lines, exhaustive and branch-and-bound, against the A* and greedy footstep
//! planners, all for the bundled Saika-3-like robot.
//!
//! Besides criterion's timings this writes a Markdown table (own median timings over the same
//! runs, counters, costs, the chapter's and Kuffner's figures, ratios against A*) to
//! `target/paper-table.md` and into the `paper` section of `benches/RESULTS.md`.
//!
//! `cargo bench --bench paper`; set `FOOTPLAN_BENCH_TABLE_ONLY=1` to skip criterion.

mod common;
use common::*;

use std::fmt::Write as _;
use std::hint::black_box;
use std::path::PathBuf;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use footplan::planner::{Plan, PlanOptions, PlannerKind, SearchMode, StepKind, plan};
use footplan::robot::Robot;
use footplan::scene::Scene;

/// Budget of the A* and greedy baselines: enough for A* to finish room20 (≈9 M states).
const BASELINE_NODES: usize = 12_000_000;
const BASELINE_MS: f64 = 180_000.0;

/// One planner configuration of the comparison.
#[derive(Clone)]
struct Config {
    label: &'static str,
    opts: PlanOptions,
}

fn configs() -> Vec<Config> {
    let hl = |lines: usize, search: SearchMode| PlanOptions { mesh_lines: lines, search, ..PlanOptions::default() };
    let chapter =
        |lines: usize| PlanOptions { mesh_lines: lines, search: SearchMode::Exhaustive, ..PlanOptions::chapter() };
    let base = |planner: PlannerKind| PlanOptions {
        planner,
        max_nodes: Some(BASELINE_NODES),
        timeout_ms: Some(BASELINE_MS),
        ..PlanOptions::default()
    };
    vec![
        Config { label: "humanlike 3 lines exhaustive", opts: hl(3, SearchMode::Exhaustive) },
        Config { label: "humanlike 27 lines exhaustive", opts: hl(27, SearchMode::Exhaustive) },
        Config { label: "humanlike 3 lines bnb", opts: hl(3, SearchMode::BranchAndBound) },
        Config { label: "humanlike 27 lines bnb", opts: hl(27, SearchMode::BranchAndBound) },
        // The strong A* (route heuristic, anytime ε 3 → 1): its first plan within 50 ms, and
        // the proven optimum (within the baseline budget).
        Config {
            label: "astar first plan (50 ms)",
            opts: PlanOptions { timeout_ms: Some(50.0), ..base(PlannerKind::AStar) },
        },
        // The chapter's own tree (`PlanOptions::chapter`: no merging beyond 5.6, no shortcut,
        // no widening, no fallback), beside the chapter's counts.
        Config { label: "humanlike chapter 3 lines exhaustive", opts: chapter(3) },
        Config { label: "humanlike chapter 27 lines exhaustive", opts: chapter(27) },
        Config { label: "astar", opts: base(PlannerKind::AStar) },
        Config { label: "greedy", opts: base(PlannerKind::Greedy) },
    ]
}

/// The chapter's reported figures (exhaustive search, 2007 hardware) for a bundled scene.
fn chapter_figures(scene: &str, cfg: &str) -> &'static str {
    // Both modes of the human-like planner stand beside the same figures.
    let cfg = cfg.replace("humanlike chapter ", "humanlike ");
    match (scene, cfg.as_str()) {
        ("room20", "humanlike 3 lines exhaustive") => "Figs. 11–12: 1,529 nodes / 54 paths / 437 ms",
        ("room20", "humanlike 27 lines exhaustive") => "Figs. 11–12: 1,529 nodes / 54 paths / 864 ms",
        ("fig13_room", "humanlike 3 lines exhaustive") => "Fig. 13: 752 nodes / 28 paths / 234 ms",
        ("fig14_type3", "humanlike 27 lines exhaustive") => "Fig. 14: 582 nodes / 17 paths / 688 ms",
        ("fig15_sparse", "humanlike 27 lines exhaustive") => "Fig. 15: 401 nodes / 8 paths / 422 ms",
        (_, "astar") => "Kuffner: ≈830,000 nodes / 4 s (1.6 GHz P-IV)",
        (_, "greedy") => "Kuffner: ≈6,700 nodes / 12 s (800 MHz P-II)",
        _ => "",
    }
}

fn bundled_scenes() -> Vec<(String, Scene)> {
    let dir = root().join("assets").join("scenes");
    let mut paths: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("cannot list {}: {e}", dir.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    paths.sort();
    paths
        .into_iter()
        .map(|p| {
            let name = p.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
            let scene = Scene::load(&p).unwrap_or_else(|e| panic!("{e}"));
            (name, scene)
        })
        .collect()
}

/// One measured row: the plan of the last run and the median wall time over `runs`.
struct Row {
    scene: String,
    config: &'static str,
    plan: Plan,
    median_ms: f64,
    runs: usize,
}

fn steps(p: &Plan) -> usize {
    p.footsteps.iter().filter(|f| f.kind != StepKind::Initial).count()
}

fn thousands(n: usize) -> String {
    let s = n.to_string();
    let mut out = String::new();
    for (i, c) in s.chars().enumerate() {
        if i > 0 && (s.len() - i).is_multiple_of(3) {
            out.push(',');
        }
        out.push(c);
    }
    out
}

/// The status, with the anytime A*'s proven bound (`ε=…`, `optimal`) when it reports one.
fn status(p: &Plan) -> String {
    match (p.stats.optimal, p.stats.epsilon) {
        (Some(true), _) if p.found => format!("{} (optimal)", p.status.name()),
        (_, Some(e)) => format!("{} (ε≤{e:.2})", p.status.name()),
        _ => p.status.name().to_string(),
    }
}

fn table(rows: &[Row]) -> String {
    let mut md = String::new();
    let _ = writeln!(md, "## Bundled scenes (`cargo bench --bench paper`)\n");
    let _ = writeln!(md, "{}\n", provenance());
    let _ = writeln!(
        md,
        "Robot: bundled Saika-3-like model (`Robot::saika3()`), planned through `footplan::planner::plan`. \
         Median wall time of N runs measured with `std::time::Instant` (after one warm-up run when N > 1), \
         release build, on a shared 2-core machine. Baselines run with a budget of {} states / {} s. \
         `bnb` = branch-and-bound (default), `exhaustive` = the chapter's full depth-first search. \
         Cost = sum of the Table 1 step costs; steps = placements after the two initial feet.\n",
        thousands(BASELINE_NODES),
        BASELINE_MS / 1e3
    );
    let _ = writeln!(
        md,
        "| scene | planner | status | nodes | expanded | paths (§5.6 count) | median ms (N) | cost | steps | chapter / Kuffner |"
    );
    let _ = writeln!(md, "|---|---|---|---:|---:|---:|---:|---:|---:|---|");
    for r in rows {
        let s = &r.plan.stats;
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} | {} ({}) | {} | {} | {} |",
            r.scene,
            r.config,
            status(&r.plan),
            thousands(s.nodes),
            thousands(s.expanded),
            match s.alternatives {
                Some(n) if n != s.paths => format!("{} ({n})", s.paths),
                _ => s.paths.to_string(),
            },
            fmt_ms(r.median_ms),
            r.runs,
            if r.plan.found { r.plan.cost.to_string() } else { "–".into() },
            if r.plan.found { steps(&r.plan).to_string() } else { "–".into() },
            chapter_figures(&r.scene, r.config),
        );
    }
    let _ = writeln!(
        md,
        "\nThe chapter's times are for 2007 hardware and its own implementation; Kuffner's figures are \
         from his published experiments on his own rooms, quoted for scale only.\n"
    );

    // Ratios against A*.
    let _ = writeln!(md, "### Human-like vs A* (per scene)\n");
    let _ = writeln!(
        md,
        "speed-up = A* median time / human-like median time; node ratio = A* nodes / human-like nodes; \
         cost ratio = human-like cost / A* cost. When A* ran out of budget its time and nodes are lower \
         bounds and there is no cost to compare.\n"
    );
    let _ = writeln!(
        md,
        "| scene | human-like config | HL ms | A* ms | A* status | speed-up | node ratio | cost ratio | ≥20× faster | ≥100× fewer nodes | cost ≤1.25× |"
    );
    let _ = writeln!(md, "|---|---|---:|---:|---|---:|---:|---:|---|---|---|");
    let mut all_met = [true; 3];
    let mut scenes: Vec<&str> = rows.iter().map(|r| r.scene.as_str()).collect();
    scenes.dedup();
    for sc in &scenes {
        let Some(a) = rows.iter().find(|r| r.scene == *sc && r.config == "astar") else { continue };
        for cfg in ["humanlike 27 lines bnb", "humanlike 3 lines bnb", "humanlike 27 lines exhaustive"] {
            let Some(h) = rows.iter().find(|r| r.scene == *sc && r.config == cfg) else { continue };
            let speed = a.median_ms / h.median_ms;
            let nodes = a.plan.stats.nodes as f64 / h.plan.stats.nodes.max(1) as f64;
            let bound = if a.plan.found { "" } else { "≥ " };
            let (cost_txt, cost_ok) = match (h.plan.found, a.plan.found) {
                (true, true) => {
                    let c = f64::from(h.plan.cost) / f64::from(a.plan.cost.max(1));
                    (format!("{c:.3}"), Some(c <= 1.25))
                }
                (true, false) => ("A* none".into(), None),
                (false, _) => ("HL none".into(), Some(false)),
            };
            let met = |b: bool| if b { "met" } else { "**not met**" };
            let speed_ok = speed >= 20.0;
            let nodes_ok = nodes >= 100.0;
            if cfg == "humanlike 27 lines bnb" {
                all_met[0] &= speed_ok;
                all_met[1] &= nodes_ok;
                all_met[2] &= cost_ok.unwrap_or(true);
            }
            let _ = writeln!(
                md,
                "| {sc} | {cfg} | {} | {} | {} | {bound}{speed:.0}× | {bound}{nodes:.0}× | {cost_txt} | {} | {} | {} |",
                fmt_ms(h.median_ms),
                fmt_ms(a.median_ms),
                status(&a.plan),
                met(speed_ok),
                met(nodes_ok),
                cost_ok.map(met).unwrap_or("n/a (A* found none)"),
            );
        }
    }

    let _ = writeln!(md, "\n### Targets (human-like = 27 lines, branch-and-bound, the default)\n");
    let room20 = rows.iter().find(|r| r.scene == "room20" && r.config == "humanlike 27 lines bnb");
    if let Some(r) = room20 {
        let ok = r.median_ms <= 1.0 && r.plan.found;
        let _ = writeln!(
            md,
            "- ≤ 1 ms median on the 20-obstacle room (room20) with 27 lines: {} ms → **{}**",
            fmt_ms(r.median_ms),
            if ok { "met" } else { "not met" }
        );
    }
    let word = |b: bool| if b { "met" } else { "not met" };
    let _ = writeln!(md, "- ≥ 20× faster than A* on every scene: **{}**", word(all_met[0]));
    let _ = writeln!(md, "- ≥ 100× fewer nodes than A* on every scene: **{}**", word(all_met[1]));
    let _ = writeln!(md, "- cost ≤ 1.25× A*'s on every scene where A* found a plan: **{}**", word(all_met[2]));
    md
}

fn paper(c: &mut Criterion) {
    let robot = Robot::saika3().unwrap_or_else(|e| panic!("bundled model must load: {e}"));
    let scenes = bundled_scenes();
    let configs = configs();
    let table_only = std::env::var_os("FOOTPLAN_BENCH_TABLE_ONLY").is_some();

    let mut rows = Vec::new();
    for (name, scene) in &scenes {
        for cfg in &configs {
            let (p, median_ms, runs) = measure(scene, &robot, &cfg.opts, 15);
            eprintln!(
                "{name:>14} {:<30} {:<17} nodes {:>9} paths {:>4} median {:>10.3} ms ({runs} runs) cost {}",
                cfg.label,
                p.status.name(),
                p.stats.nodes,
                p.stats.paths,
                median_ms,
                p.cost
            );
            rows.push(Row { scene: name.clone(), config: cfg.label, plan: p, median_ms, runs });
        }
    }
    let md = table(&rows);
    let target = target_dir();
    let _ = std::fs::create_dir_all(&target);
    std::fs::write(target.join("paper-table.md"), &md).unwrap_or_else(|e| panic!("cannot write paper-table.md: {e}"));
    write_section(&root().join("benches").join("RESULTS.md"), "paper", &md);
    eprintln!("wrote {} and benches/RESULTS.md", target.join("paper-table.md").display());

    if table_only {
        return;
    }
    for (name, scene) in &scenes {
        let mut group = c.benchmark_group(format!("paper/{name}"));
        group.sample_size(10).warm_up_time(Duration::from_millis(300)).measurement_time(Duration::from_secs(2));
        for cfg in &configs {
            // Runs of several seconds: criterion's ten samples would take minutes per scene and
            // add nothing over the table's own timing.
            let slow = rows.iter().any(|r| &r.scene == name && r.config == cfg.label && r.median_ms > 1_500.0);
            if slow {
                eprintln!("paper/{name}/{}: skipped in criterion (> 1.5 s a run; see the table)", cfg.label);
                continue;
            }
            group.bench_function(cfg.label, |b| b.iter(|| plan(black_box(scene), &robot, black_box(&cfg.opts))));
        }
        group.finish();
    }
}

criterion_group!(benches, paper);
criterion_main!(benches);
