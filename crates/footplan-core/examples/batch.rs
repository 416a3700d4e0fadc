//! Issue 9's batch: seeded random rooms of several densities, the walkable test, the 2D route,
//! and per planner how many walkable rooms it answers, its cost against the best known, its
//! time percentiles, and how many of its plans `check_plan` rejects. Prints a markdown table.
//!
//! Usage: `cargo run --release -p footplan-core --example batch -- [--rooms N] [--seed S]
//! [--astar-nodes N]` (0 skips the A* column; `FOOTPLAN_ROBOT=URDF` plans for another robot, its rooms
//! drawn to its own walking parameters; `FOOTPLAN_BATCH_DUMP=DIR` writes the walkable rooms
//! the human-like planner misses there as scene JSON, and with `FOOTPLAN_BATCH_SLOW_MS=T` also those
//! it takes longer than T ms over; rooms whose human-like plan costs more than 1.30× a proven A*
//! optimum are named on stderr and written there too). The default 300 rooms are 78 % 6 m rooms corner to corner at 20, 30 and 40
//! obstacles (half from `random_room`, which keeps 0.3 m between obstacles, half placed
//! uniformly with bounding circles merely disjoint), 17 % 6 m rooms of 30 obstacles with
//! random start, goal and headings, and 5 % 15 m rooms of 200 obstacles. The human-like planner
//! runs its whole chain (tree, guided, A*; `stats.method` says which answered); the cost ratio
//! compares its tree and guided plans with the A*'s where the A* found one (its optimum on its
//! lattice when the budget sufficed).
use std::time::Instant;

use footplan_core::geometry::Pose2;
use footplan_core::planner::{PlanMethod, PlanOptions, PlanStatus, PlannerKind, RobotStepModel, check_plan, plan};
use footplan_core::robot::{Robot, WalkingParams};
use footplan_core::route::{Route, RouteError, RouteOptions, distance_to_obstacle, walkable};
use footplan_core::scene::{Goal, Scene, generate::random_room};

/// Cost ratio against a proven optimum above which a room is reported (issue 9's worst case).
const DEAR_RATIO: f64 = 1.30;

struct Kind {
    name: &'static str,
    obstacles: usize,
    side: f64,
    random_ends: bool,
    /// Placed uniformly (bounding circles merely disjoint) instead of by `random_room`, which
    /// keeps 0.3 m between them.
    uniform: bool,
}

const KINDS: [Kind; 8] = [
    Kind { name: "6 m, 20 obstacles", obstacles: 20, side: 6.0, random_ends: false, uniform: false },
    Kind { name: "6 m, 30 obstacles", obstacles: 30, side: 6.0, random_ends: false, uniform: false },
    Kind { name: "6 m, 40 obstacles", obstacles: 40, side: 6.0, random_ends: false, uniform: false },
    Kind { name: "6 m uniform, 20", obstacles: 20, side: 6.0, random_ends: false, uniform: true },
    Kind { name: "6 m uniform, 30", obstacles: 30, side: 6.0, random_ends: false, uniform: true },
    Kind { name: "6 m uniform, 40", obstacles: 40, side: 6.0, random_ends: false, uniform: true },
    Kind { name: "6 m, 30, random ends", obstacles: 30, side: 6.0, random_ends: true, uniform: false },
    Kind { name: "15 m, 200 obstacles", obstacles: 200, side: 15.0, random_ends: false, uniform: false },
];

/// A room of `n` rotated rectangles placed uniformly at random, bounding circles disjoint, the
/// types in `random_room`'s proportions (35 % type 1, half of them steppable, 40 % type 2, 25 %
/// type 3), start and goal at opposite corners as there, stances kept clear.
fn uniform_room(n: usize, side: f64, seed: u64, p: &WalkingParams) -> Option<Scene> {
    let mut rng = Rng(seed ^ 0x0F0F_1234);
    let start = Pose2::new(0.4, 0.4, std::f64::consts::FRAC_PI_4);
    let goal = Goal::new(side - 0.4, side - 0.4, None);
    let clear = ((p.stance_width + p.foot_width) / 2.0).hypot(p.foot_length / 2.0).max(p.arm_span / 2.0) + 0.05;
    let mut placed: Vec<(f64, f64, f64)> = Vec::new();
    let mut obstacles = Vec::new();
    for _ in 0..200 * n {
        if obstacles.len() == n {
            break;
        }
        let u = rng.unit();
        let (len, wid, h) = if u < 0.35 {
            let wid = if rng.unit() < 0.5 { rng.range(0.03, 0.9 * p.step_over_width) } else { rng.range(0.15, 0.45) };
            (rng.range(0.2, 0.6), wid, p.step_over_height * rng.range(0.3, 0.95))
        } else if u < 0.75 {
            (
                rng.range(0.15, 0.6),
                rng.range(0.15, 0.5),
                p.step_over_height + (p.arm_height - p.step_over_height) * rng.range(0.2, 0.9),
            )
        } else {
            (rng.range(0.15, 0.5), rng.range(0.15, 0.5), p.arm_height * rng.range(1.1, 2.0) + 0.05)
        };
        let r = len.hypot(wid) / 2.0;
        let (x, y, rot) = (rng.range(r, side - r), rng.range(r, side - r), rng.range(0.0, std::f64::consts::PI));
        let near_end = [(start.x, start.y), (goal.x, goal.y)].iter().any(|&(a, b)| (x - a).hypot(y - b) < r + clear);
        if near_end || placed.iter().any(|&(a, b, q)| (x - a).hypot(y - b) < r + q) {
            continue;
        }
        let (c, sn) = rot.sin_cos();
        let (c, sn) = (sn, c);
        let corners = [(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)]
            .map(|(a, b): (f64, f64)| [x + c * a * len - sn * b * wid, y + sn * a * len + c * b * wid]);
        let o = footplan_core::scene::Obstacle::new(obstacles.len() as u32 + 1, corners, h).ok()?;
        placed.push((x, y, r));
        obstacles.push(o);
    }
    let scene = Scene::new(Some(format!("uniform room, seed {seed}")), start, goal, obstacles).ok()?;
    scene.validate_for(p).ok().map(|_| scene)
}

/// SplitMix64 for the random ends (the rooms themselves come from `random_room`).
struct Rng(u64);
impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Start and goal drawn anywhere in the room, clear of every obstacle by a stance and a step.
fn random_ends(mut scene: Scene, side: f64, seed: u64, p: &WalkingParams) -> Option<Scene> {
    let mut rng = Rng(seed ^ 0xE4D5);
    let clear = (p.stance_width + p.foot_width) / 2.0 + p.max_step_length;
    let clear = clear.max(p.arm_span / 2.0) + 0.05;
    let tau = std::f64::consts::TAU;
    for _ in 0..1000 {
        let mut pick = || {
            let (x, y) = (rng.range(0.4, side - 0.4), rng.range(0.4, side - 0.4));
            (x, y, rng.range(-std::f64::consts::PI, std::f64::consts::PI))
        };
        let (s, g) = (pick(), pick());
        if (s.0 - g.0).hypot(s.1 - g.1) < side / 3.0 {
            continue;
        }
        let ok = |x: f64, y: f64| {
            let q = nalgebra::Point2::new(x, y);
            scene.obstacles.iter().all(|o| distance_to_obstacle(o, &q) >= clear)
        };
        if ok(s.0, s.1) && ok(g.0, g.1) {
            scene.start = Pose2::new(s.0, s.1, s.2);
            scene.goal = Goal::new(g.0, g.1, Some(g.2 % tau));
            if scene.validate_for(p).is_ok() {
                return Some(scene);
            }
        }
    }
    None
}

impl Rng {
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
}

#[derive(Default)]
struct Tally {
    rooms: usize,
    walkable: usize,
    enclosed: usize,
    route_missing_walkable: usize,
    route_ms: Vec<f64>,
    /// Human-like plans found in walkable rooms, by `stats.method`: tree, guided, astar.
    found: [usize; 3],
    /// Human-like runs in walkable rooms that ended `no_path` (a bug) or `budget_exhausted`.
    no_path: usize,
    exhausted: usize,
    rejected: usize,
    ms: Vec<f64>,
    astar_found: usize,
    astar_ms: Vec<f64>,
    astar_rejected: usize,
    /// Human-like cost over the A* optimum, where the A* proved one (tree or guided plans only).
    ratio: Vec<f64>,
    /// Human-like cost over the best known (its own or the A*'s unproven plan), elsewhere.
    ratio_known: Vec<f64>,
    astar_optimal: usize,
    /// Human-like cost over the route's lower bound (one cost unit per longest step along the
    /// 2D route): an upper bound on the ratio to the optimum, wherever a plan was found.
    bound_ratio: Vec<f64>,
}

impl Tally {
    fn add(&mut self, t: &Tally) {
        self.rooms += t.rooms;
        self.walkable += t.walkable;
        self.enclosed += t.enclosed;
        self.route_missing_walkable += t.route_missing_walkable;
        self.route_ms.extend(&t.route_ms);
        for k in 0..3 {
            self.found[k] += t.found[k];
        }
        self.no_path += t.no_path;
        self.exhausted += t.exhausted;
        self.rejected += t.rejected;
        self.ms.extend(&t.ms);
        self.astar_found += t.astar_found;
        self.astar_ms.extend(&t.astar_ms);
        self.astar_rejected += t.astar_rejected;
        self.ratio.extend(&t.ratio);
        self.ratio_known.extend(&t.ratio_known);
        self.astar_optimal += t.astar_optimal;
        self.bound_ratio.extend(&t.bound_ratio);
    }
}

fn pct(v: &mut [f64], q: f64) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    v[((v.len() - 1) as f64 * q).round() as usize]
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let flag = |name: &str, default: u64| -> Result<u64, String> {
        match args.iter().position(|a| a == name) {
            None => Ok(default),
            Some(i) => args
                .get(i + 1)
                .and_then(|v| v.parse().ok())
                .ok_or_else(|| format!("{name} needs a non-negative integer")),
        }
    };
    let (rooms, seed, astar_nodes) = match (flag("--rooms", 300), flag("--seed", 1), flag("--astar-nodes", 30_000)) {
        (Ok(r), Ok(s), Ok(a)) => (r as usize, s, a as usize),
        (Err(e), _, _) | (_, Err(e), _) | (_, _, Err(e)) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    };
    if let Err(e) = run(rooms, seed, astar_nodes) {
        eprintln!("{e}");
        std::process::exit(2);
    }
}

fn run(rooms: usize, seed: u64, astar_nodes: usize) -> footplan_core::Result<()> {
    let robot = match std::env::var_os("FOOTPLAN_ROBOT") {
        Some(path) => Robot::from_urdf_file(path)?,
        None => Robot::saika3()?,
    };
    let params = robot.walking_params()?;
    let model = RobotStepModel::new(&robot)?;
    let opts = PlanOptions::default();
    let astar = PlanOptions { planner: PlannerKind::AStar, max_nodes: Some(astar_nodes.max(1)), ..opts };
    let ropts = RouteOptions::for_params(&params);
    let big = (rooms / 20).max(1);
    let rand = rooms * 17 / 100;
    let rest = rooms.saturating_sub(big + rand);
    let each = |k: usize| rest / 6 + usize::from(rest % 6 > k);
    let counts = [each(0), each(1), each(2), each(3), each(4), each(5), rand, big];
    let mut tallies: Vec<Tally> = KINDS.iter().map(|_| Tally::default()).collect();
    for (k, kind) in KINDS.iter().enumerate() {
        let t = &mut tallies[k];
        for r in 0..counts[k] {
            let s = seed.wrapping_mul(1_000_003).wrapping_add((k * 100_000 + r) as u64);
            let density = kind.obstacles as f64 / (kind.side * kind.side);
            let mut scene = if kind.uniform {
                match uniform_room(kind.obstacles, kind.side, s, &params) {
                    Some(sc) => sc,
                    None => continue,
                }
            } else {
                random_room(kind.obstacles, s, density, &params)?
            };
            if kind.random_ends {
                match random_ends(scene, kind.side, s, &params) {
                    Some(sc) => scene = sc,
                    None => continue,
                }
            }
            t.rooms += 1;
            let walk =
                walkable(&scene, &params).map_err(|e| footplan_core::planner::PlanError::Config(e.to_string()))?;
            t.walkable += usize::from(walk);
            let t0 = Instant::now();
            let route = Route::plan(&scene, &params, &ropts);
            t.route_ms.push(t0.elapsed().as_secs_f64() * 1e3);
            if let Err(RouteError::Enclosed { .. }) = &route {
                t.enclosed += 1;
            }
            if walk && let Err(e) = &route {
                t.route_missing_walkable += 1;
                eprintln!("{} seed {s}: walkable but {e}", kind.name);
            }
            let t0 = Instant::now();
            let p = plan(&scene, &robot, &opts)?;
            let ms = t0.elapsed().as_secs_f64() * 1e3;
            if check_plan(&p, &scene, &model, opts.goal_tolerance).is_err() {
                t.rejected += 1;
                eprintln!("{} seed {s}: plan rejected by check_plan", kind.name);
            }
            if !walk {
                continue;
            }
            t.ms.push(ms);
            match (p.found, p.stats.method, p.status) {
                (true, Some(PlanMethod::Tree), _) => t.found[0] += 1,
                (true, Some(PlanMethod::Guided), _) => t.found[1] += 1,
                (true, _, _) => t.found[2] += 1,
                (false, _, PlanStatus::BudgetExhausted) => t.exhausted += 1,
                (false, _, _) => t.no_path += 1,
            }
            if p.found
                && let Ok(r) = &route
            {
                let bound = (r.length() / params.max_step_length).ceil().max(1.0);
                t.bound_ratio.push(f64::from(p.cost) / bound);
            }
            let slow = std::env::var("FOOTPLAN_BATCH_SLOW_MS").ok().and_then(|v| v.parse::<f64>().ok());
            if let (Some(limit), Some(dir)) = (slow, std::env::var_os("FOOTPLAN_BATCH_DUMP"))
                && ms > limit
            {
                let path = std::path::Path::new(&dir).join(format!("slow_{s}.json"));
                eprintln!("{} seed {s}: {ms:.1} ms ({:?}) -> {}", kind.name, p.stats.method, path.display());
                if let Err(e) = std::fs::write(&path, scene.to_json()) {
                    eprintln!("{}: {e}", path.display());
                }
            }
            if !p.found {
                eprintln!("{} seed {s}: walkable, human-like {}", kind.name, p.status.name());
                if let Some(dir) = std::env::var_os("FOOTPLAN_BATCH_DUMP") {
                    let path = std::path::Path::new(&dir).join(format!("fail_{s}.json"));
                    if let Err(e) = std::fs::write(&path, scene.to_json()) {
                        eprintln!("{}: {e}", path.display());
                    }
                }
            }
            if astar_nodes == 0 {
                continue;
            }
            let t0 = Instant::now();
            let a = plan(&scene, &robot, &astar)?;
            t.astar_ms.push(t0.elapsed().as_secs_f64() * 1e3);
            if check_plan(&a, &scene, &model, opts.goal_tolerance).is_err() {
                t.astar_rejected += 1;
            }
            // The A*'s optimum where it proved one (`stats.optimal`, read from the JSON so the
            // tool builds with or without the anytime A*); else its plan as the best known.
            let optimal = a.to_value()["stats"]["optimal"] == true;
            if a.found {
                t.astar_found += 1;
                t.astar_optimal += usize::from(optimal);
                if p.found && p.stats.method != Some(PlanMethod::AStar) {
                    let r = f64::from(p.cost) / f64::from(a.cost.max(1));
                    if optimal {
                        t.ratio.push(r);
                        // Above the worst-case target: named, and kept for a look.
                        if r > DEAR_RATIO {
                            eprintln!(
                                "{} seed {s}: cost {} against the A* optimum {} ({r:.2})",
                                kind.name, p.cost, a.cost
                            );
                            if let Some(dir) = std::env::var_os("FOOTPLAN_BATCH_DUMP") {
                                let path = std::path::Path::new(&dir).join(format!("dear_{s}.json"));
                                if let Err(e) = std::fs::write(&path, scene.to_json()) {
                                    eprintln!("{}: {e}", path.display());
                                }
                            }
                        }
                    } else {
                        t.ratio_known.push(r.max(1.0));
                    }
                }
            }
        }
    }
    println!(
        "Batch: {rooms} rooms, seed {seed}, Saika-3, default options (27-line mesh, branch and bound, fallback on); \
         A* with its default lattice on a {astar_nodes}-node budget.\n"
    );
    println!(
        "| rooms | n | walkable | enclosed | walkable without route | human-like found / walkable | tree / guided / astar | no_path / budget | rejected | human-like ms p50 / p90 / p99 | A* found (optimal) / walkable | A* ms p50 / p99 | cost / A* optimum median / worst (rooms) | cost / best known median / worst (rooms) | cost / route bound median / p90 | route ms p50 / p99 |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    let mut all = Tally::default();
    for (kind, t) in KINDS.iter().zip(tallies.iter_mut()) {
        row(kind.name, t);
        all.add(t);
    }
    row("**all**", &mut all);
    Ok(())
}

fn row(name: &str, t: &mut Tally) {
    let ms3 = |v: &mut Vec<f64>| format!("{:.2} / {:.2} / {:.2}", pct(v, 0.5), pct(v, 0.9), pct(v, 0.99));
    let found: usize = t.found.iter().sum();
    let worst = t.ratio.iter().copied().fold(f64::NAN, f64::max);
    println!(
        "| {name} | {} | {} | {} | {} | {} / {} | {} / {} / {} | {} / {} | {} | {} | {} ({}) / {} | {:.2} / {:.2} | {:.2} / {:.2} ({}) | {:.2} / {:.2} ({}) | {:.2} / {:.2} | {:.2} / {:.2} |",
        t.rooms,
        t.walkable,
        t.enclosed,
        t.route_missing_walkable,
        found,
        t.walkable,
        t.found[0],
        t.found[1],
        t.found[2],
        t.no_path,
        t.exhausted,
        t.rejected + t.astar_rejected,
        ms3(&mut t.ms),
        t.astar_found,
        t.astar_optimal,
        t.walkable,
        pct(&mut t.astar_ms, 0.5),
        pct(&mut t.astar_ms, 0.99),
        pct(&mut t.ratio, 0.5),
        worst,
        t.ratio.len(),
        pct(&mut t.ratio_known, 0.5),
        t.ratio_known.iter().copied().fold(f64::NAN, f64::max),
        t.ratio_known.len(),
        pct(&mut t.bound_ratio, 0.5),
        pct(&mut t.bound_ratio, 0.9),
        pct(&mut t.route_ms, 0.5),
        pct(&mut t.route_ms, 0.99),
    );
}
