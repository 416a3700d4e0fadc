//! The 2D route (issue 9): admissible against an exact reference, walkable ⇒ route exists,
//! enclosures proven and named, budgets reported, steppable obstacles crossed at a cost, and
//! work bounded by the area searched.
//!
//! The reference is a brute-force visibility graph over polygons *inscribed* in the inflated
//! obstacles (chords of the rounded corners), so its distances are at most the true shortest
//! route's: a cost-to-go at or below it is at or below the truth.

mod common;
use common::*;

use footplan::geometry::Pose2;
use footplan::robot::WalkingParams;
use footplan::route::{Margins, Route, RouteError, RouteOptions, walkable};
use footplan::scene::generate::random_room;
use footplan::scene::{Goal, Obstacle, ObstacleType, Scene};
use nalgebra::{Point2, Vector2};
use proptest::prelude::*;

fn params() -> WalkingParams {
    robot().walking_params().expect("params")
}

/// Convex polygon inscribed in `o` ⊕ disc(r) (o convex, counter-clockwise): each corner's arc
/// sampled at its ends and every ≤ 10°.
fn inscribed(o: &Obstacle, r: f64) -> Vec<Point2<f64>> {
    let c = &o.corners;
    let mut out = Vec::new();
    for k in 0..4 {
        let (prev, next) = (c[(k + 3) % 4], c[(k + 1) % 4]);
        let e0 = c[k] - prev;
        let e1 = next - c[k];
        let a0 = e0.y.atan2(e0.x) - std::f64::consts::FRAC_PI_2;
        let mut a1 = e1.y.atan2(e1.x) - std::f64::consts::FRAC_PI_2;
        while a1 < a0 {
            a1 += std::f64::consts::TAU;
        }
        let n = ((a1 - a0) / 10f64.to_radians()).ceil().max(1.0) as usize;
        for s in 0..=n {
            let a = a0 + (a1 - a0) * s as f64 / n as f64;
            out.push(c[k] + Vector2::new(a.cos(), a.sin()) * r);
        }
    }
    out
}

/// True when segment ab passes through the open interior of convex polygon `poly` (ccw).
fn crosses(poly: &[Point2<f64>], a: &Point2<f64>, b: &Point2<f64>) -> bool {
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    let d = b - a;
    for k in 0..poly.len() {
        let (p, q) = (poly[k], poly[(k + 1) % poly.len()]);
        let e = q - p;
        let inward = Vector2::new(-e.y, e.x);
        let num = inward.dot(&(a - p));
        let den = inward.dot(&d);
        if den.abs() < 1e-15 {
            if num <= 1e-12 {
                return false;
            }
        } else {
            let t = -num / den;
            if den > 0.0 { t0 = t0.max(t) } else { t1 = t1.min(t) }
        }
    }
    t1 - t0 > 1e-9
}

/// Exact shortest distance from every query point to the goal around the inscribed polygons
/// (None when unreachable or inside one).
fn reference(scene: &Scene, m: &Margins, p: &WalkingParams, queries: &[Point2<f64>]) -> Vec<Option<f64>> {
    let polys: Vec<Vec<Point2<f64>>> = scene.obstacles.iter().map(|o| inscribed(o, m.of(o.classify(p)))).collect();
    let inside = |q: &Point2<f64>| polys.iter().any(|poly| poly_contains(poly, q));
    let goal = scene.goal.position();
    let mut nodes: Vec<Point2<f64>> = vec![goal];
    nodes.extend(polys.iter().flatten().filter(|q| !inside(q)));
    let free = |a: &Point2<f64>, b: &Point2<f64>| polys.iter().all(|poly| !crosses(poly, a, b));
    let n = nodes.len();
    let mut dist = vec![f64::INFINITY; n];
    let mut done = vec![false; n];
    dist[0] = 0.0;
    for _ in 0..n {
        let Some(u) = (0..n).filter(|&i| !done[i] && dist[i].is_finite()).min_by(|&a, &b| dist[a].total_cmp(&dist[b]))
        else {
            break;
        };
        done[u] = true;
        for v in 0..n {
            if !done[v] {
                let d = dist[u] + (nodes[v] - nodes[u]).norm();
                if d < dist[v] && free(&nodes[u], &nodes[v]) {
                    dist[v] = d;
                }
            }
        }
    }
    queries
        .iter()
        .map(|q| {
            if inside(q) {
                return None;
            }
            let best = (0..n)
                .filter(|&i| dist[i].is_finite() && free(q, &nodes[i]))
                .map(|i| dist[i] + (nodes[i] - q).norm())
                .fold(f64::INFINITY, f64::min);
            best.is_finite().then_some(best)
        })
        .collect()
}

fn poly_contains(poly: &[Point2<f64>], q: &Point2<f64>) -> bool {
    (0..poly.len()).all(|k| {
        let (a, b) = (poly[k], poly[(k + 1) % poly.len()]);
        let e = b - a;
        e.x * (q.y - a.y) - e.y * (q.x - a.x) > 1e-12
    })
}

fn arb_block() -> impl Strategy<Value = (f64, f64, f64, f64, f64, bool)> {
    (0.6f64..3.4, -1.4f64..1.4, 0.1f64..0.8, 0.1f64..0.5, 0.0f64..3.0, any::<bool>())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// The cost-to-go never exceeds the exact route around the inflated obstacles (here only
    /// blocking types, so no step-over costs), at the start and at random free points, and it
    /// is no weaker than the straight distance.
    #[test]
    fn cost_to_go_is_admissible(
        blocks in prop::collection::vec(arb_block(), 1..7),
        probes in prop::collection::vec((-0.5f64..4.5, -2.0f64..2.0), 8),
    ) {
        let p = params();
        let obstacles: Vec<Obstacle> = blocks.iter().enumerate()
            .map(|(i, &(x, y, l, w, r, tall))| rect(i as u32 + 1, x, y, l, w, r, if tall { 1.5 } else { 0.3 }))
            .collect();
        let scene = Scene::new(None, Pose2::new(-0.6, 0.0, 0.0), Goal::new(4.6, 0.0, None), obstacles).expect("scene");
        let opts = RouteOptions::for_params(&p);
        let mut queries = vec![scene.start.position()];
        queries.extend(probes.iter().map(|&(x, y)| Point2::new(x, y)));
        let exact = reference(&scene, &opts.margins, &p, &queries);
        match Route::plan(&scene, &p, &opts) {
            Ok(route) => {
                for (q, e) in queries.iter().zip(&exact) {
                    if let (Some(h), Some(e)) = (route.cost_to_go(q), e) {
                        prop_assert!(h <= e + 1e-9, "cost_to_go {h} above the exact {e} at {q:?}");
                        prop_assert!(h + 1e-9 >= (q - scene.goal.position()).norm());
                    }
                }
                // The route is never longer than the exact one plus the grid's slack.
                if let Some(e) = exact[0] {
                    prop_assert!(route.length() <= e * 1.1 + 0.1, "route {} vs exact {e}", route.length());
                }
            }
            Err(RouteError::Enclosed { .. }) => prop_assert!(exact[0].is_none(), "enclosed, but the reference routes it"),
            Err(e) => prop_assert!(false, "{e}"),
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    /// Walkable (the berths plus 0.10 m on a 2 cm grid) ⇒ a route exists around the obstacles
    /// inflated by the berths alone.
    #[test]
    fn walkable_implies_route(seed in 0u64..1_000_000, n in 15usize..45) {
        let p = params();
        let scene = random_room(n, seed, n as f64 / 36.0, &p).expect("room");
        if walkable(&scene, &p).expect("walkable test") {
            let r = Route::plan(&scene, &p, &RouteOptions::for_params(&p));
            prop_assert!(r.is_ok(), "walkable but {:?}", r.err());
        }
    }
}

/// A ring of tall boxes (gaps far too narrow) around `centre`, and one island inside it.
fn ring(centre: Point2<f64>, first_id: u32) -> Vec<Obstacle> {
    let mut v = Vec::new();
    for k in 0..12 {
        let a = k as f64 * std::f64::consts::TAU / 12.0;
        let (x, y) = (centre.x + 1.2 * a.cos(), centre.y + 1.2 * a.sin());
        v.push(rect(first_id + k, x, y, 0.55, 0.2, a + std::f64::consts::FRAC_PI_2, 1.5));
    }
    v.push(rect(first_id + 12, centre.x + 0.35, centre.y, 0.1, 0.1, 0.0, 1.5));
    v
}

#[test]
fn an_enclosed_goal_or_start_is_proven_and_its_wall_named() {
    let p = params();
    let opts = RouteOptions::for_params(&p);
    let wall: Vec<u32> = (1..=12).collect();
    let scene =
        Scene::new(None, Pose2::new(-3.0, 0.0, 0.0), Goal::new(0.0, 0.0, None), ring(Point2::origin(), 1)).unwrap();
    assert!(!walkable(&scene, &p).unwrap());
    assert_eq!(
        Route::plan(&scene, &p, &opts).unwrap_err(),
        RouteError::Enclosed { enclosed: "goal", obstacle_ids: wall.clone() }
    );
    let scene =
        Scene::new(None, Pose2::new(0.0, 0.0, 0.0), Goal::new(3.0, 0.5, None), ring(Point2::origin(), 1)).unwrap();
    assert_eq!(
        Route::plan(&scene, &p, &opts).unwrap_err(),
        RouteError::Enclosed { enclosed: "start", obstacle_ids: wall }
    );
    // Open one gap (drop a box): a route again, through it.
    let mut open = ring(Point2::origin(), 1);
    open.remove(6);
    let scene = Scene::new(None, Pose2::new(-3.0, 0.0, 0.0), Goal::new(0.0, 0.0, None), open).unwrap();
    let route = Route::plan(&scene, &p, &opts).unwrap();
    assert!(route.length() < 4.0, "through the gap facing the start: {}", route.length());
}

#[test]
fn budgets_are_reported() {
    let p = params();
    let scene = random_room(40, 3, 40.0 / 36.0, &p).unwrap();
    let mut opts = RouteOptions::for_params(&p);
    opts.max_nodes = 50;
    assert!(matches!(Route::plan(&scene, &p, &opts), Err(RouteError::BudgetExhausted { expanded: 50, .. })));
    opts.max_nodes = 0;
    assert!(matches!(Route::plan(&scene, &p, &opts), Err(RouteError::Options(_))));
}

#[test]
fn steppable_bars_are_crossed_at_a_cost_and_blocking_ones_walked_round() {
    let p = params();
    let opts = RouteOptions::for_params(&p);
    let bar = |h: f64, w: f64| rect(1, 1.5, 0.0, w, 6.0, 0.0, h);
    let cross = Scene::new(None, Pose2::new(0.0, 0.0, 0.0), Goal::new(3.0, 0.0, None), vec![bar(0.05, 0.04)]).unwrap();
    assert_eq!(cross.obstacles[0].classify(&p), ObstacleType::StepOver);
    let r = Route::plan(&cross, &p, &opts).unwrap();
    assert_eq!(r.step_overs(), 1);
    assert!(r.length() < 3.2);
    let h = r.cost_to_go(&cross.start.position()).unwrap();
    assert!(h > 3.0 / footplan::route::OCTILE_FACTOR + 0.5 * opts.step_over_penalty, "{h}");
    let round = Scene::new(None, Pose2::new(0.0, 0.0, 0.0), Goal::new(3.0, 0.0, None), vec![bar(0.3, 0.04)]).unwrap();
    let r = Route::plan(&round, &p, &opts).unwrap();
    assert_eq!(r.step_overs(), 0);
    assert!(r.length() > 6.0);
}

#[test]
fn work_grows_with_the_area_searched_not_the_scene() {
    let p = params();
    let opts = RouteOptions::for_params(&p);
    let mut room = random_room(2000, 5, 0.8, &p).unwrap();
    // A short hop in a corner of the 50 m room.
    room.goal = Goal::new(room.start.x + 1.5, room.start.y + 1.0, None);
    if room.validate_for(&p).is_ok()
        && let Ok(r) = Route::plan(&room, &p, &opts)
    {
        let total_tiles = (50.0f64 / (16.0 * r.stats().resolution)).powi(2);
        assert!((r.stats().tiles as f64) < total_tiles / 50.0, "{} tiles of {total_tiles}", r.stats().tiles);
    }
    let far = random_room(2000, 5, 0.8, &p).unwrap();
    let r = Route::plan(&far, &p, &opts).unwrap();
    assert!(r.length() >= (far.goal.position() - far.start.position()).norm());
    assert!(r.corners().len() > 2);
}
