//! Issue 9's batch: seeded random rooms of several densities, the walkable test, the 2D route,
//! and per planner how many walkable rooms it answers, its cost against the best known, its
//! time percentiles, and how many of its plans `check_plan` rejects. Prints a markdown table.
//!
//! Usage: `cargo run --release -p footplan-core --example batch -- [--rooms N] [--seed S]
//! [--no-guided]`. The default 300 rooms are 78 % 6 m rooms corner to corner at 20, 30 and 40
//! obstacles (half from `random_room`, which keeps 0.3 m between obstacles, half placed
//! uniformly with bounding circles merely disjoint), 17 % 6 m rooms of 30 obstacles with
//! random start, goal and headings, and 5 % 15 m rooms of 200 obstacles. "guided" is the prototype fallback of
//! `route::guided`: where the direct plan fails, plan to each route corner in turn.
use std::time::Instant;

use footplan_core::collision::stance_body;
use footplan_core::geometry::Pose2;
use footplan_core::planner::{PlanOptions, RobotStepModel, check_plan, plan};
use footplan_core::robot::{Robot, WalkingParams};
use footplan_core::route::{Route, RouteError, RouteOptions, distance_to_obstacle, guided, walkable};
use footplan_core::scene::{Goal, Scene, generate::random_room};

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
    route: usize,
    enclosed: usize,
    route_missing_walkable: usize,
    route_ms: Vec<f64>,
    direct_found_walkable: usize,
    direct_ms: Vec<f64>,
    direct_rejected: usize,
    direct_ratio: Vec<f64>,
    guided_rescued: usize,
    guided_tried: usize,
    guided_rejected: usize,
    combined_ms: Vec<f64>,
}

fn pct(v: &mut [f64], q: f64) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    v[((v.len() - 1) as f64 * q).round() as usize]
}

/// Plans to each route corner in turn; the total cost and time, or None when a leg fails.
fn guided_plan(
    scene: &Scene,
    route: &Route,
    robot: &Robot,
    model: &RobotStepModel,
    opts: &PlanOptions,
    rejected: &mut usize,
) -> Option<u32> {
    let mut from = scene.start;
    let mut cost = 0;
    for target in guided::targets(route) {
        let leg = guided::leg_scene(scene, from, target);
        let why = |m: String| {
            if std::env::var_os("FOOTPLAN_BATCH_DEBUG").is_some() {
                eprintln!("guided leg to ({:.2}, {:.2}) of {:?}: {m}", target.x, target.y, scene.name);
            }
        };
        let plan = match plan(&leg, robot, opts) {
            Ok(p) => p,
            Err(e) => {
                why(e.to_string());
                return None;
            }
        };
        if !plan.found {
            why(plan.status.name().to_string());
            return None;
        }
        if check_plan(&plan, &leg, model, opts.goal_tolerance).is_err() {
            *rejected += 1;
        }
        cost += plan.cost;
        let n = plan.footsteps.len();
        let (a, b) = (plan.footsteps[n - 2], plan.footsteps[n - 1]);
        let (l, r) = if a.foot == footplan_core::geometry::Foot::Left { (a, b) } else { (b, a) };
        from = stance_body(&l.pose, &r.pose);
    }
    Some(cost)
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
    let (rooms, seed) = match (flag("--rooms", 300), flag("--seed", 1)) {
        (Ok(r), Ok(s)) => (r as usize, s),
        (Err(e), _) | (_, Err(e)) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    };
    let with_guided = !args.iter().any(|a| a == "--no-guided");
    if let Err(e) = run(rooms, seed, with_guided) {
        eprintln!("{e}");
        std::process::exit(2);
    }
}

fn run(rooms: usize, seed: u64, with_guided: bool) -> footplan_core::Result<()> {
    let robot = Robot::saika3()?;
    let params = robot.walking_params()?;
    let model = RobotStepModel::new(&robot)?;
    let opts = PlanOptions::default();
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
            match &route {
                Ok(_) => t.route += 1,
                Err(RouteError::Enclosed { .. }) => t.enclosed += 1,
                Err(_) => {}
            }
            if walk && route.is_err() {
                t.route_missing_walkable += 1;
                eprintln!(
                    "{} seed {s}: walkable but {}",
                    kind.name,
                    route.as_ref().err().map(|e| e.to_string()).unwrap_or_default()
                );
            }
            let t0 = Instant::now();
            let p = plan(&scene, &robot, &opts)?;
            let direct_ms = t0.elapsed().as_secs_f64() * 1e3;
            t.direct_ms.push(direct_ms);
            if check_plan(&p, &scene, &model, opts.goal_tolerance).is_err() {
                t.direct_rejected += 1;
            }
            if !p.found
                && walk
                && let Some(dir) = std::env::var_os("FOOTPLAN_BATCH_DUMP")
            {
                let path = std::path::Path::new(&dir).join(format!("fail_{s}.json"));
                if let Err(e) = std::fs::write(&path, scene.to_json()) {
                    eprintln!("{}: {e}", path.display());
                }
            }
            let mut best = p.found.then_some(p.cost);
            if p.found && walk {
                t.direct_found_walkable += 1;
            }
            let mut combined = direct_ms;
            if !p.found
                && with_guided
                && walk
                && let Ok(route) = &route
            {
                t.guided_tried += 1;
                let t1 = Instant::now();
                if let Some(c) = guided_plan(&scene, route, &robot, &model, &opts, &mut t.guided_rejected) {
                    t.guided_rescued += 1;
                    best = Some(c);
                }
                combined += t1.elapsed().as_secs_f64() * 1e3;
            }
            if walk {
                t.combined_ms.push(combined);
            }
            if let (true, Some(b)) = (p.found, best) {
                t.direct_ratio.push(f64::from(p.cost) / f64::from(b.max(1)));
            }
        }
    }
    println!("Batch: {rooms} rooms, seed {seed}, Saika-3, default options (27-line mesh, branch and bound).\n");
    println!(
        "| rooms | n | walkable | route found (enclosed) | walkable without route | human-like found / walkable | rejected | human-like ms p50 / p90 / p99 | guided rescues / tried | human-like + guided found / walkable | combined ms p50 / p90 / p99 | route ms p50 / p99 |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|");
    let mut all = Tally::default();
    for (kind, t) in KINDS.iter().zip(tallies.iter_mut()) {
        row(kind.name, t);
        all.rooms += t.rooms;
        all.walkable += t.walkable;
        all.route += t.route;
        all.enclosed += t.enclosed;
        all.route_missing_walkable += t.route_missing_walkable;
        all.direct_found_walkable += t.direct_found_walkable;
        all.direct_rejected += t.direct_rejected;
        all.guided_rescued += t.guided_rescued;
        all.guided_tried += t.guided_tried;
        all.guided_rejected += t.guided_rejected;
        all.route_ms.extend(&t.route_ms);
        all.direct_ms.extend(&t.direct_ms);
        all.combined_ms.extend(&t.combined_ms);
        all.direct_ratio.extend(&t.direct_ratio);
    }
    row("**all**", &mut all);
    println!(
        "\nGuided legs rejected by check_plan: {}. Cost ratio of the human-like plan to the best known (itself; no A* yet): median {:.2}.",
        all.guided_rejected,
        pct(&mut all.direct_ratio, 0.5)
    );
    Ok(())
}

fn row(name: &str, t: &mut Tally) {
    let ms3 = |v: &mut Vec<f64>| format!("{:.2} / {:.2} / {:.2}", pct(v, 0.5), pct(v, 0.9), pct(v, 0.99));
    println!(
        "| {name} | {} | {} | {} ({}) | {} | {} / {} | {} | {} | {} / {} | {} / {} | {} | {:.2} / {:.2} |",
        t.rooms,
        t.walkable,
        t.route,
        t.enclosed,
        t.route_missing_walkable,
        t.direct_found_walkable,
        t.walkable,
        t.direct_rejected,
        ms3(&mut t.direct_ms),
        t.guided_rescued,
        t.guided_tried,
        t.direct_found_walkable + t.guided_rescued,
        t.walkable,
        ms3(&mut t.combined_ms),
        pct(&mut t.route_ms, 0.5),
        pct(&mut t.route_ms, 0.99),
    );
}
