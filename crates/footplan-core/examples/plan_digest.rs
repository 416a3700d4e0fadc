//! Behaviour-equivalence digest: plans every bundled scene (human-like bnb and exhaustive, A* and
//! greedy on a node budget), the rooms of `tests/data/guided` (the human-like chain's fallbacks)
//! and a seeded batch of random rooms (human-like under rotating
//! options, A* on a small budget for some), printing one line per plan: cost, status, footstep
//! count, search counters and a hash of every footstep (foot, kind, pose rounded to 1e-9).
//! A refactor that keeps behaviour keeps every line. `tests/equivalence.rs` compares a small
//! sample with `tests/data/plan_digest.txt`.
//!
//! Usage: `cargo run -p footplan-core --example plan_digest -- [ROOMS] [ASSETS_DIR]` (300 rooms
//! and `assets/scenes` by default; the guided rooms are always `tests/data/guided`).
//! `FOOTPLAN_TIME=N` instead prints the median of N human-like runs on room20 (build with
//! `--release` for a figure comparable with the benches).

use footplan_core::planner::{Plan, PlanOptions, PlannerKind, RobotStepModel, SearchMode, StepModel};
use footplan_core::robot::{Robot, WalkingParams};
use footplan_core::scene::Scene;

/// Node budget of the A* and greedy runs: deterministic (no clock), quick.
const ASTAR_NODES: usize = 40_000;
/// Random rooms whose A* is also digested.
const ASTAR_ROOMS: u64 = 40;

/// FNV-1a over the words of a plan's footsteps.
fn hash_plan(p: &Plan) -> u64 {
    let mut h = 0xcbf2_9ce4_8422_2325u64;
    let mut eat = |v: u64| {
        for b in v.to_le_bytes() {
            h = (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
        }
    };
    let round = |x: f64| (x * 1e9).round() as i64 as u64;
    for f in &p.footsteps {
        eat(f.foot as u64);
        eat(u64::from(f.cost));
        eat(f.kind.name().len() as u64 ^ (u64::from(f.kind.name().as_bytes()[0]) << 8));
        eat(round(f.pose.x));
        eat(round(f.pose.y));
        eat(round(f.pose.theta));
        eat(round(f.swing_height));
    }
    for a in &p.paths {
        eat(u64::from(a.cost) ^ (u64::from(a.best) << 40));
        for w in &a.waypoints {
            eat(round(w[0]));
            eat(round(w[1]));
        }
    }
    h
}

/// One digest line.
fn line(label: &str, p: &Plan) -> String {
    format!(
        "{label}: cost={} status={} found={} steps={} nodes={} expanded={} paths={} listed={} method={} hash={:016x}",
        p.cost,
        p.status.name(),
        p.found,
        p.footsteps.len(),
        p.stats.nodes,
        p.stats.expanded,
        p.stats.paths,
        p.paths.len(),
        p.stats.method.map_or("-", |m| m.name()),
        hash_plan(p)
    )
}

fn plan_line(label: &str, scene: &Scene, model: &dyn StepModel, opts: &PlanOptions) -> String {
    match footplan_core::planner::plan_with_model(scene, model, opts) {
        Ok(p) => {
            let ok = footplan_core::planner::check_plan(&p, scene, model, opts.goal_tolerance).is_ok();
            format!("{} valid={ok}", line(label, &p))
        }
        Err(e) => format!("{label}: error {e}"),
    }
}

/// Options rotated over the random rooms, so that every option's code path is digested.
fn variant(seed: u64) -> (&'static str, PlanOptions) {
    let d = PlanOptions::default();
    match seed % 5 {
        0 => ("default", d),
        1 => ("mesh3", PlanOptions { mesh_lines: 3, ..d }),
        2 => ("chapter", PlanOptions { shortcut: false, merge_pivots: false, ..d }),
        3 => ("clear0", PlanOptions { clearance: 0.0, ..d }),
        _ => ("clear8", PlanOptions { clearance: 0.08, goal_tolerance: 0.05, ..d }),
    }
}

/// The scenes (`.json` files) in `dir` with their file stems, sorted by name.
fn scenes_in(dir: &std::path::Path) -> Result<Vec<(String, Scene)>, Box<dyn std::error::Error>> {
    let mut files: Vec<_> = std::fs::read_dir(dir)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    files.sort();
    files
        .iter()
        .map(|f| {
            let name = f.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
            Ok((name, Scene::load(f)?))
        })
        .collect()
}

/// Every digest line: bundled scenes in `assets` (sorted by name), the rooms in `guided` where
/// the tree finds no way (the chain's guided walks, sorted by name), then `rooms` random rooms.
pub fn digest(
    rooms: u64,
    assets: &std::path::Path,
    guided: &std::path::Path,
) -> Result<Vec<String>, Box<dyn std::error::Error>> {
    let robot = Robot::saika3()?;
    let model = RobotStepModel::new(&robot)?;
    let example = WalkingParams::example();
    let params = *model.params();
    let mut out = Vec::new();
    for (name, scene) in &scenes_in(assets)? {
        for search in [SearchMode::BranchAndBound, SearchMode::Exhaustive] {
            let opts = PlanOptions { search, ..Default::default() };
            out.push(plan_line(&format!("{name} humanlike {search:?}"), scene, &model, &opts));
        }
        let chapter = PlanOptions { shortcut: false, merge_pivots: false, mesh_lines: 3, ..Default::default() };
        out.push(plan_line(&format!("{name} humanlike chapter3"), scene, &model, &chapter));
        out.push(plan_line(&format!("{name} humanlike example-model"), scene, &example, &PlanOptions::default()));
        for planner in [PlannerKind::AStar, PlannerKind::Greedy] {
            let opts = PlanOptions { planner, max_nodes: Some(ASTAR_NODES), ..Default::default() };
            out.push(plan_line(&format!("{name} {}", planner.name()), scene, &model, &opts));
        }
    }
    // Short scenes the A* finishes: open floor, a low bar to step over, a post to walk round.
    let short = [
        r#"{"start":{"x":0,"y":0},"goal":{"x":1.2,"y":0.3},"obstacles":[]}"#,
        r#"{"start":{"x":0,"y":0},"goal":{"x":1.0,"y":0,"theta":1.0},"obstacles":[]}"#,
        r#"{"start":{"x":0,"y":0},"goal":{"x":1.1,"y":0},"obstacles":[{"id":1,"corners":[[0.5,-0.4],[0.56,-0.4],[0.56,0.4],[0.5,0.4]],"height":0.02}]}"#,
        r#"{"start":{"x":0,"y":0},"goal":{"x":1.4,"y":0},"obstacles":[{"id":1,"corners":[[0.6,-0.1],[0.8,-0.1],[0.8,0.1],[0.6,0.1]],"height":1.5}]}"#,
    ];
    for (i, json) in short.iter().enumerate() {
        let scene = Scene::from_json(json)?;
        for planner in [PlannerKind::HumanLike, PlannerKind::AStar, PlannerKind::Greedy] {
            let opts = PlanOptions { planner, max_nodes: Some(400_000), ..Default::default() };
            out.push(plan_line(&format!("short{i} {}", planner.name()), &scene, &model, &opts));
            out.push(plan_line(&format!("short{i} {} example-model", planner.name()), &scene, &example, &opts));
        }
    }
    for (name, scene) in &scenes_in(guided)? {
        out.push(plan_line(&format!("{name} humanlike"), scene, &model, &PlanOptions::default()));
    }
    for seed in 0..rooms {
        let n = [6, 12, 20, 30][(seed % 4) as usize];
        let density = [0.3, 0.5, 0.8][(seed % 3) as usize];
        let scene = footplan_core::scene::generate::random_room(n, 7000 + seed, density, &params)?;
        let (vname, opts) = variant(seed);
        out.push(plan_line(&format!("room {seed} n={n} d={density} {vname}"), &scene, &model, &opts));
        if seed < ASTAR_ROOMS {
            let planner = if seed % 2 == 0 { PlannerKind::AStar } else { PlannerKind::Greedy };
            let opts = PlanOptions { planner, max_nodes: Some(ASTAR_NODES / 4), ..opts };
            out.push(plan_line(&format!("room {seed} {}", planner.name()), &scene, &model, &opts));
        }
    }
    Ok(out)
}

/// Median wall-clock time of the default human-like planner on room20.
#[allow(dead_code)]
fn time_room20(assets: &std::path::Path, runs: usize) {
    let (Ok(robot), Ok(scene)) = (Robot::saika3(), Scene::load(assets.join("room20.json"))) else {
        eprintln!("cannot load the robot or room20");
        std::process::exit(2);
    };
    let mut ms: Vec<f64> = (0..runs)
        .filter_map(|_| {
            let t = std::time::Instant::now();
            footplan_core::planner::plan(&scene, &robot, &PlanOptions::default()).ok()?;
            Some(t.elapsed().as_secs_f64() * 1e3)
        })
        .collect();
    ms.sort_by(f64::total_cmp);
    if let Some(m) = ms.get(ms.len() / 2) {
        println!("room20 humanlike bnb 27 lines: median {m:.3} ms over {} runs", ms.len());
    }
}

#[allow(dead_code)]
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let rooms = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(300);
    let assets = args.get(2).map_or_else(
        || std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/scenes"),
        std::path::PathBuf::from,
    );
    if let Some(runs) = std::env::var("FOOTPLAN_TIME").ok().and_then(|v| v.parse::<usize>().ok()) {
        time_room20(&assets, runs.max(1));
        return;
    }
    let guided = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/data/guided");
    match digest(rooms, &assets, &guided) {
        Ok(lines) => {
            for l in lines {
                println!("{l}");
            }
        }
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    }
}
