//! The guided fallback (issue 9, item 3): where the tree toward the goal holds no way, walk
//! the chapter's tree leg by leg at intermediate targets on the 2D route, each leg continuing
//! from the stance the last one reached — the chapter's own "walk straight at the target",
//! still dodging and stepping over as it does.
//!
//! Route corners hug the inflated obstacles at exactly the berth, where a stance has no room to
//! turn; so each corner is pushed outward (away from the inside of its turn) by the clearance
//! plus a sole's width, each leg aims at the farthest pending corner in clear view, and an
//! intermediate target counts as reached within half a step.

use super::*;
use crate::route::{Margins, Route, distance_to_obstacle, is_steppable};

/// Most legs tried for one guided plan (each a tree search), whatever the route: the walk
/// backtracks, and without a cap it could try every order of the targets.
const MAX_LEGS: usize = 64;

/// How a guided run ended.
pub(crate) enum Guided {
    /// Every leg reached its target: the whole plan.
    Found(Box<Plan>),
    /// A leg ran out of the budget, the nodes spent by then.
    Budget {
        /// Nodes spent.
        nodes: usize,
    },
    /// No way along this route; the footsteps the legs generated trying.
    Failed {
        /// Nodes spent.
        nodes: usize,
    },
}

/// The targets to walk at: [`corners`], with points every `spacing` metres along the way
/// between them (away from the obstacles a corner hugs, so a leg that cannot end at a corner
/// can end short of it).
fn targets(route: &Route, push: f64, spacing: f64) -> Vec<Point2<f64>> {
    let c = corners(route, push);
    let mut out = Vec::with_capacity(2 * c.len());
    let mut from = route.corners().first().copied().unwrap_or(Point2::origin());
    for q in c {
        let n = ((q - from).norm() / spacing).floor() as usize;
        // Bounded by the route's length over the spacing, capped whatever the route.
        for k in 1..n.min(64) {
            out.push(from + (q - from) * (k as f64 / n as f64));
        }
        out.push(q);
        from = q;
    }
    out
}

/// The route's corners after the start, each interior one pushed outward by `push`, the goal
/// last and exact.
fn corners(route: &Route, push: f64) -> Vec<Point2<f64>> {
    let c = route.corners();
    let mut out = Vec::with_capacity(c.len());
    for i in 1..c.len() {
        if i + 1 == c.len() {
            out.push(c[i]);
            continue;
        }
        let (u, v) = (c[i - 1] - c[i], c[i + 1] - c[i]);
        let (nu, nv) = (u.norm(), v.norm());
        let mut q = c[i];
        if nu > EPS && nv > EPS {
            let inward = u / nu + v / nv;
            if inward.norm() > EPS {
                q -= inward.normalize() * push;
            }
        }
        out.push(q);
    }
    out
}

/// Moves each target but the goal out of every obstacle's berth plus `room` (a stance must fit
/// there at any heading), away from the nearest point of the obstacle; drops a target that no
/// few pushes free (a narrow gap the tree walks through on its way to the next one).
///
/// Only obstacles the index finds near a target are looked at: one farther than the widest
/// berth plus [`PUSH_SLACK`] would be passed over anyway, so the result is that of a scan
/// of every obstacle (which a round falls back to if its pushes carry the target farther).
pub(super) fn free_targets(
    world: &CollisionWorld,
    p: &WalkingParams,
    m: &Margins,
    room: f64,
    targets: &mut Vec<Point2<f64>>,
) {
    let obstacles = world.obstacles();
    let reach = m.low.max(m.tall) + room;
    let mut near: Vec<usize> = Vec::new();
    let n = targets.len();
    let mut keep = Vec::with_capacity(n);
    for (i, &t) in targets.iter().enumerate() {
        if i + 1 == n {
            keep.push(t);
            break;
        }
        let mut q = t;
        let mut ok = false;
        // A few rounds settle a target between two obstacles, or show there is no room.
        for _ in 0..4 {
            let r = reach + PUSH_SLACK;
            near.clear();
            world.for_each_in_box(&Point2::new(q.x - r, q.y - r), &Point2::new(q.x + r, q.y + r), |k| near.push(k));
            // In the scene's order, as a scan of them all would push.
            near.sort_unstable();
            let (pushed, moved) = match push_round(obstacles, near.iter().copied(), q, p, m, room, Some(PUSH_SLACK)) {
                Some(r) => r,
                // Pushed beyond what the index was asked about: the round again over them all.
                None => push_round(obstacles, 0..obstacles.len(), q, p, m, room, None).unwrap_or((q, true)),
            };
            q = pushed;
            if !moved {
                ok = true;
                break;
            }
        }
        if ok {
            keep.push(q);
        }
    }
    *targets = keep;
}

/// One round of [`free_targets`] over `ids` (in the scene's order): each obstacle whose berth
/// plus `room` holds `q` pushes it out, away from its nearest point. Returns where `q` ends and
/// whether it moved; `None` once the pushes carry it farther than `slack` from where it began.
fn push_round(
    obstacles: &[crate::scene::Obstacle],
    ids: impl Iterator<Item = usize>,
    mut q: Point2<f64>,
    p: &WalkingParams,
    m: &Margins,
    room: f64,
    slack: Option<f64>,
) -> Option<(Point2<f64>, bool)> {
    let q0 = q;
    let mut moved = false;
    for o in ids.map(|k| &obstacles[k]) {
        let need = m.of(o.classify(p)).max(m.low) + room;
        let d = distance_to_obstacle(o, &q);
        if d >= need {
            continue;
        }
        let away = if d > EPS {
            let h = 1e-4;
            let gx = distance_to_obstacle(o, &Point2::new(q.x + h, q.y)) - d;
            let gy = distance_to_obstacle(o, &Point2::new(q.x, q.y + h)) - d;
            Vector2::new(gx, gy)
        } else {
            q - o.centroid()
        };
        if away.norm() > EPS {
            q += away.normalize() * (need - d + 1e-3);
            moved = true;
            if slack.is_some_and(|s| (q - q0).norm() > s) {
                return None;
            }
        }
    }
    Some((q, moved))
}

/// How far a target's pushes in one round may carry it before [`free_targets`] looks at every
/// obstacle instead of those near where the round began.
const PUSH_SLACK: f64 = 0.5;

/// True when the body centre can slide from `a` to `b` outside every blocking obstacle's berth
/// (a little inside it, since the corners themselves sit on the berth). The index hands over
/// the obstacles near the segment; the others are farther than any berth.
fn in_view(world: &CollisionWorld, p: &WalkingParams, m: &Margins, a: &Point2<f64>, b: &Point2<f64>) -> bool {
    let r = 0.9 * m.low.max(m.tall) + 1e-6;
    let lo = Point2::new(a.x.min(b.x) - r, a.y.min(b.y) - r);
    let hi = Point2::new(a.x.max(b.x) + r, a.y.max(b.y) + r);
    let obstacles = world.obstacles();
    let mut clear = true;
    world.for_each_in_box(&lo, &hi, |k| {
        let o = &obstacles[k];
        if clear && !is_steppable(o, p) && segment_outline_distance(a, b, &o.corners) < 0.9 * m.of(o.classify(p)) {
            clear = false;
        }
    });
    clear
}

/// The stance the plan's last two placements make.
pub(super) fn final_stance(steps: &[Footstep]) -> Option<Stance> {
    let left = steps.iter().rev().find(|f| f.foot == Foot::Left)?;
    let right = steps.iter().rev().find(|f| f.foot == Foot::Right)?;
    Some(Stance { left: left.pose, right: right.pose })
}

/// One stance reached on the way, with the legs still to try from it.
struct Frame {
    stance: Stance,
    /// Targets to try, best first.
    tries: [usize; 6],
    n_tries: usize,
    /// Next entry of `tries`.
    k: usize,
    /// Lengths of the plan's footsteps and waypoints, and its cost, on arrival here.
    steps: usize,
    waypoints: usize,
    cost: u32,
}

/// The guided plan of `scene` along `route`, the budget counted from `started`.
///
/// A depth-first walk over legs: from each stance reached, the farthest target in view, then
/// nearer ones, then one or two beyond; when none can be reached from a stance (a pivot turn
/// there sweeps into an obstacle), the leg that led there is replaced by its next option.
///
/// With `give_up_after`, the walk fails once its legs have spent that many nodes, checked
/// between legs: a walk that ends within it answers as it would without it (the legs' own
/// budgets are not touched, and a tree's search depends on its budget).
pub(crate) fn plan_guided(
    scene: &Scene,
    world: &CollisionWorld,
    model: &dyn StepModel,
    opts: &PlanOptions,
    route: &Route,
    started: Instant,
    give_up_after: Option<usize>,
) -> Guided {
    let p = *model.params();
    let margins = Margins::berths(&p);
    let mut targets = targets(route, opts.clearance + p.foot_width, 2.0 * p.max_step_length);
    free_targets(world, &p, &margins, opts.clearance + 0.02, &mut targets);
    let Some(last) = targets.len().checked_sub(1) else { return Guided::Failed { nodes: 0 } };
    let tolerance = opts.goal_tolerance.max(0.5 * p.max_step_length).min(1.0);
    let leg_opts = PlanOptions { goal_tolerance: tolerance, ..*opts };
    let frame = |stance: Stance, from: usize, steps: usize, waypoints: usize, cost: u32| {
        let here = stance.body().position();
        let mut next = from;
        while next < last && (targets[next] - here).norm() <= tolerance {
            next += 1;
        }
        let far = (next..=last).rev().find(|&j| in_view(world, &p, &margins, &here, &targets[j])).unwrap_or(next);
        let cand = [far, (far + next) / 2, next, far + 1, far + 2, last];
        let mut tries = [0; 6];
        let mut n_tries = 0;
        for j in cand {
            if j <= last && !tries[..n_tries].contains(&j) {
                tries[n_tries] = j;
                n_tries += 1;
            }
        }
        Frame { stance, tries, n_tries, k: 0, steps, waypoints, cost }
    };
    let mut footsteps: Vec<Footstep> = Vec::new();
    let mut waypoints = vec![[scene.start.x, scene.start.y]];
    let (mut nodes, mut expanded) = (0usize, 0usize);
    let mut frames = vec![frame(Stance::start_of(scene, p.stance_width), 0, 0, 1, 0)];
    let mut cost = None;
    // Legs that found no way: the target and the stance they started from.
    let mut failed: Vec<(usize, Stance)> = Vec::new();
    for _ in 0..MAX_LEGS {
        if give_up_after.is_some_and(|g| nodes >= g) {
            return Guided::Failed { nodes };
        }
        let Some(top) = frames.last_mut() else { break };
        if top.k == top.n_tries {
            frames.pop();
            continue;
        }
        let j = top.tries[top.k];
        top.k += 1;
        let (stance, base_cost) = (top.stance, top.cost);
        footsteps.truncate(top.steps);
        waypoints.truncate(top.waypoints);
        let here = stance.body().position();
        let is_goal = j == last;
        // An intermediate target has no heading of its own: the next leg turns from however
        // the robot arrived. (Turning on the spot there to face the next target first made
        // guided plans 20-38 % dearer in the batch, and found no room more.)
        let goal_theta = if is_goal { scene.goal.theta } else { None };
        let leg = Leg { start: stance, start_xy: [here.x, here.y], goal: targets[j], goal_theta };
        // Every leg draws on what is left of the one node budget.
        let left = opts.max_nodes.map(|m| m.saturating_sub(nodes));
        if left == Some(0) {
            return Guided::Budget { nodes };
        }
        // A leg toward a target that failed from about where the robot stands now would fail
        // again: the walk reaches the same place by other legs and retried it each time.
        if failed.iter().any(|(fj, from)| *fj == j && about_the_same(from, &stance, &p)) {
            continue;
        }
        let base = if is_goal { opts } else { &leg_opts };
        let this_leg = PlanOptions { max_nodes: left, ..*base };
        let plan = plan_leg(world, model, &this_leg, &leg, started);
        if !plan.found {
            failed.push((j, stance));
        }
        nodes += plan.stats.nodes;
        expanded += plan.stats.expanded;
        if plan.status == crate::footstep::PlanStatus::BudgetExhausted {
            return Guided::Budget { nodes };
        }
        if !plan.found {
            continue;
        }
        let Some(reached) = final_stance(&plan.footsteps) else { continue };
        append_leg(&mut footsteps, &mut waypoints, &plan);
        if is_goal {
            cost = Some(base_cost + plan.cost);
            break;
        }
        frames.push(frame(reached, j + 1, footsteps.len(), waypoints.len(), base_cost + plan.cost));
    }
    let Some(cost) = cost else { return Guided::Failed { nodes } };
    joined(scene, model, opts, started, Walked { footsteps, waypoints, cost, nodes, expanded })
}

/// True when each sole of `b` lies within [`SAME_PLACE`] of a sole width, and within
/// [`SAME_HEADING`], of the same sole of `a`: a leg's tree from there searches almost the same
/// floor.
fn about_the_same(a: &Stance, b: &Stance, p: &WalkingParams) -> bool {
    let near = |u: &Pose2, v: &Pose2| {
        (u.position() - v.position()).norm() <= SAME_PLACE * p.foot_width
            && wrap_angle(u.theta - v.theta).abs() <= SAME_HEADING
    };
    near(&a.left, &b.left) && near(&a.right, &b.right)
}

/// Fraction of a sole's width, and heading in radians, within which two stances count as one
/// for a leg that failed: half of what was measured to leave every plan as it was (1,286 rooms,
/// five humanoids, up to a whole sole's width and 0.15 rad).
const SAME_PLACE: f64 = 0.5;
const SAME_HEADING: f64 = 0.1;

/// Joins a leg's plan to the walk so far: every leg after the first repeats the two feet it
/// starts from, and its waypoints after its first.
pub(super) fn append_leg(footsteps: &mut Vec<Footstep>, waypoints: &mut Vec<[f64; 2]>, leg: &Plan) {
    let skip = if footsteps.is_empty() { 0 } else { 2 };
    footsteps.extend_from_slice(leg.footsteps.get(skip..).unwrap_or(&[]));
    if let Some(best) = leg.paths.iter().find(|a| a.best) {
        waypoints.extend(best.waypoints.iter().skip(1));
    }
}

/// What a walk of legs produced: the footsteps and waypoints joined, their cost, the search's work.
pub(super) struct Walked {
    pub footsteps: Vec<Footstep>,
    pub waypoints: Vec<[f64; 2]>,
    pub cost: u32,
    pub nodes: usize,
    pub expanded: usize,
}

/// The plan of legs planned one by one and joined where one ended. It must still pass the one
/// legality rule as a whole (a junction's first step is checked against the stance the previous
/// leg left): a plan that does not is no answer, and the chain goes on.
pub(super) fn joined(scene: &Scene, model: &dyn StepModel, opts: &PlanOptions, started: Instant, w: Walked) -> Guided {
    let mut out = Plan::empty("humanlike", model.params(), crate::footstep::PlanStatus::Found);
    out.found = true;
    out.cost = w.cost;
    out.footsteps = w.footsteps;
    // Field by field, so that counters other planners add keep their defaults.
    out.stats.nodes = w.nodes;
    out.stats.expanded = w.expanded;
    out.stats.paths = 1;
    out.stats.mesh_lines = opts.mesh_lines;
    out.stats.planning_time_ms = started.elapsed().as_secs_f64() * 1e3;
    out.stats.method = Some(PlanMethod::Guided);
    out.paths = vec![AlternativePath { cost: w.cost, best: true, waypoints: w.waypoints }];
    if crate::footstep::check_plan_with(&out, scene, model, opts.goal_tolerance, opts.heading_tolerance).is_err() {
        return Guided::Failed { nodes: w.nodes };
    }
    Guided::Found(Box::new(out))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stances_are_about_the_same_only_foot_by_foot() {
        let p = WalkingParams::example();
        let a = Stance::from_body(&Pose2::new(1.0, 2.0, 0.3), p.stance_width);
        let moved = |dx: f64, dtheta: f64| Stance::from_body(&Pose2::new(1.0 + dx, 2.0, 0.3 + dtheta), p.stance_width);
        assert!(about_the_same(&a, &a, &p));
        assert!(about_the_same(&a, &moved(0.4 * p.foot_width, 0.0), &p));
        assert!(about_the_same(&a, &moved(0.0, 0.05), &p));
        assert!(!about_the_same(&a, &moved(0.6 * p.foot_width, 0.0), &p));
        assert!(!about_the_same(&a, &moved(0.0, 0.15), &p));
        // The same body centre, the feet swapped side to side: another stance.
        let swapped = Stance { left: a.right, right: a.left };
        assert!(!about_the_same(&a, &swapped, &p));
        // One foot a step ahead: another stance, though the body moved half a step.
        let mut ahead = a;
        ahead.left.x += p.max_step_length;
        assert!(!about_the_same(&a, &ahead, &p));
    }

    #[test]
    fn interior_corners_move_off_the_inside_of_their_turn() {
        let scene = Scene::from_json(
            r#"{"start":{"x":0,"y":0},"goal":{"x":3,"y":0},
            "obstacles":[{"id":1,"corners":[[1.3,-0.6],[1.7,-0.6],[1.7,0.6],[1.3,0.6]],"height":1.0}]}"#,
        )
        .unwrap();
        let p = WalkingParams::example();
        let route = Route::plan(&scene, &p, &crate::route::RouteOptions::for_params(&p)).unwrap();
        let (raw, pushed) = (corners(&route, 0.0), corners(&route, 0.1));
        assert_eq!(raw.len(), pushed.len());
        assert_eq!(pushed.last(), Some(&scene.goal.position()));
        let centre = Point2::new(1.5, 0.0);
        for (a, b) in raw.iter().zip(&pushed).take(raw.len() - 1) {
            assert!((b - centre).norm() > (a - centre).norm(), "{a} -> {b} not away from the box");
        }
    }

    /// The index-backed target pushes and view test agree with scans of every obstacle, over
    /// dense random rooms and targets anywhere in them (on berths, inside obstacles).
    #[test]
    fn index_backed_pushes_and_views_match_full_scans() {
        let p = WalkingParams::example();
        let m = Margins::berths(&p);
        let room = 0.05;
        let scan_view = |scene: &Scene, a: &Point2<f64>, b: &Point2<f64>| {
            scene.obstacles.iter().all(|o| {
                is_steppable(o, &p) || segment_outline_distance(a, b, &o.corners) >= 0.9 * m.of(o.classify(&p))
            })
        };
        let scan_push = |scene: &Scene, t: Point2<f64>| -> Option<Point2<f64>> {
            let mut q = t;
            for _ in 0..4 {
                let mut moved = false;
                for o in &scene.obstacles {
                    let need = m.of(o.classify(&p)).max(m.low) + room;
                    let d = distance_to_obstacle(o, &q);
                    if d >= need {
                        continue;
                    }
                    let away = if d > EPS {
                        let h = 1e-4;
                        Vector2::new(
                            distance_to_obstacle(o, &Point2::new(q.x + h, q.y)) - d,
                            distance_to_obstacle(o, &Point2::new(q.x, q.y + h)) - d,
                        )
                    } else {
                        q - o.centroid()
                    };
                    if away.norm() > EPS {
                        q += away.normalize() * (need - d + 1e-3);
                        moved = true;
                    }
                }
                if !moved {
                    return Some(q);
                }
            }
            None
        };
        let mut checked = (0, 0);
        for seed in 0..12u64 {
            let scene = crate::scene::generate::random_room(40, seed, 40.0 / 36.0, &p).unwrap();
            let world = CollisionWorld::new(&scene, &p);
            let pts: Vec<Point2<f64>> = (0..60)
                .map(|k| {
                    let u = crate::footstep::mix64(seed * 1000 + k) as f64 / u64::MAX as f64;
                    let v = crate::footstep::mix64(seed * 1000 + k + 500) as f64 / u64::MAX as f64;
                    Point2::new(6.0 * u, 6.0 * v)
                })
                .collect();
            for w in pts.windows(2) {
                assert_eq!(in_view(&world, &p, &m, &w[0], &w[1]), scan_view(&scene, &w[0], &w[1]));
                checked.0 += 1;
            }
            let mut targets = pts.clone();
            targets.push(scene.goal.position());
            free_targets(&world, &p, &m, room, &mut targets);
            let mut expect: Vec<Point2<f64>> = pts.iter().filter_map(|&t| scan_push(&scene, t)).collect();
            expect.push(scene.goal.position());
            assert_eq!(targets, expect, "room {seed}");
            checked.1 += expect.len();
        }
        assert!(checked.1 > 300, "{checked:?}");
    }

    /// A walk given up after as many nodes as it spends answers as one never given up (the cap
    /// is checked between legs and does not reach into them); a cap of none gives up at once.
    #[test]
    fn a_walk_given_up_only_past_its_own_nodes_answers_as_without() {
        let p = WalkingParams::example();
        let opts = PlanOptions::default();
        let mut walks = 0;
        for seed in 0..10u64 {
            let scene = crate::scene::generate::random_room(40, seed, 40.0 / 36.0, &p).unwrap();
            let world = CollisionWorld::new(&scene, &p);
            let Ok(route) = Route::plan(&scene, &p, &crate::route::RouteOptions::for_params(&p)) else { continue };
            let walk = |cap| plan_guided(&scene, &world, &p, &opts, &route, Instant::now(), cap);
            let Guided::Found(free) = walk(None) else { continue };
            let Guided::Found(capped) = walk(Some(free.stats.nodes)) else { panic!("room {seed}: given up") };
            assert_eq!(capped.footsteps, free.footsteps, "room {seed}");
            assert!(matches!(walk(Some(0)), Guided::Failed { nodes: 0 }), "room {seed}");
            walks += 1;
        }
        assert!(walks >= 5, "{walks} walks");
    }

    #[test]
    fn final_stance_takes_the_last_foot_of_each_side() {
        let f = |foot, x| Footstep::new(foot, Pose2::new(x, 0.0, 0.0), StepKind::Straight, 0.05);
        let s = final_stance(&[f(Foot::Left, 0.0), f(Foot::Right, 0.0), f(Foot::Left, 0.3)]).unwrap();
        assert_eq!((s.left.x, s.right.x), (0.3, 0.0));
        assert!(final_stance(&[f(Foot::Left, 0.0)]).is_none());
    }
}
