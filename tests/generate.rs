//! Seeded random rooms: determinism, density, validity, spacing and generation speed.

use footplan::geometry::convex_overlap;
use footplan::robot::{Robot, WalkingParams};
use footplan::scene::ObstacleType;
use footplan::scene::generate::{MIN_GAP, random_room, room_side};
use nalgebra::Point2;

fn params() -> WalkingParams {
    Robot::saika3().expect("bundled model").walking_params().expect("walking params")
}

#[test]
fn same_seed_same_scene() {
    let p = params();
    for seed in [0, 1, 42, u64::MAX] {
        let a = random_room(300, seed, 0.5, &p).expect("valid room");
        let b = random_room(300, seed, 0.5, &p).expect("valid room");
        assert_eq!(a, b);
        assert_eq!(a.to_json(), b.to_json());
    }
    assert_ne!(random_room(300, 1, 0.5, &p).expect("valid room"), random_room(300, 2, 0.5, &p).expect("valid room"));
}

#[test]
fn density_and_count_as_asked() {
    let p = params();
    for (n, density) in [(20, 0.5), (200, 0.5), (2_000, 0.5), (500, 0.25), (500, 0.8)] {
        let s = random_room(n, 3, density, &p).expect("valid room");
        assert_eq!(s.obstacles.len(), n, "n={n} density={density}");
        let side = room_side(n, density);
        let achieved = s.obstacles.len() as f64 / (side * side);
        assert!((achieved - density).abs() <= 1e-9 * density, "achieved {achieved} for {density}");
        for o in &s.obstacles {
            for c in &o.corners {
                assert!(c.x >= 0.0 && c.y >= 0.0 && c.x <= side && c.y <= side);
            }
        }
    }
}

#[test]
fn type_mix_and_sizes() {
    let p = params();
    let s = random_room(1_000, 9, 0.5, &p).expect("valid room");
    let count = |t| s.obstacles.iter().filter(|o| o.classify(&p) == t).count();
    assert_eq!(count(ObstacleType::StepOver), 350);
    assert_eq!(count(ObstacleType::Low), 400);
    assert_eq!(count(ObstacleType::Tall), 250);
    let mut thin = 0;
    let mut wide = 0;
    for o in s.obstacles.iter().filter(|o| o.classify(&p) == ObstacleType::StepOver) {
        let a = (o.corners[1] - o.corners[0]).norm();
        let b = (o.corners[2] - o.corners[1]).norm();
        if a.min(b) <= p.step_over_width { thin += 1 } else { wide += 1 }
    }
    assert!(thin > 100 && wide > 100, "thin {thin}, wide {wide}");
    for o in &s.obstacles {
        for k in 0..4 {
            let side = (o.corners[(k + 1) % 4] - o.corners[k]).norm();
            assert!((0.05 - 1e-9..=0.6 + 1e-9).contains(&side), "side {side}");
        }
    }
}

#[test]
fn valid_for_the_robot_and_the_example_params() {
    for p in [params(), WalkingParams::example()] {
        for seed in 0..20 {
            let s = random_room(20 + seed as usize * 10, seed, 0.5, &p).expect("valid room");
            s.validate_for(&p).unwrap();
        }
    }
}

/// Distance between two disjoint polygons: the nearest vertex-to-edge distance either way.
fn outline_distance(a: &[Point2<f64>; 4], b: &[Point2<f64>; 4]) -> f64 {
    let seg = |p: &Point2<f64>, s: &Point2<f64>, e: &Point2<f64>| {
        let d = e - s;
        let t = ((p - s).dot(&d) / d.norm_squared()).clamp(0.0, 1.0);
        (p - (s + d * t)).norm()
    };
    let mut best = f64::INFINITY;
    for (x, y) in [(a, b), (b, a)] {
        for p in x {
            for k in 0..4 {
                best = best.min(seg(p, &y[k], &y[(k + 1) % 4]));
            }
        }
    }
    best
}

#[test]
fn no_overlaps_and_gaps_kept() {
    let p = params();
    let s = random_room(3_000, 5, 0.5, &p).expect("valid room");
    // Every pair of obstacles close enough to matter, through a sort on x (sampled check of
    // the generator's own grid, with an independent method).
    let mut order: Vec<usize> = (0..s.obstacles.len()).collect();
    let cx = |i: usize| s.obstacles[i].centroid().x;
    order.sort_by(|&a, &b| cx(a).total_cmp(&cx(b)));
    let mut checked = 0;
    for (k, &i) in order.iter().enumerate() {
        for &j in &order[k + 1..] {
            if cx(j) - cx(i) > 1.5 {
                break;
            }
            let (a, b) = (&s.obstacles[i], &s.obstacles[j]);
            assert!(!convex_overlap(&a.corners, &b.corners, 0.0), "obstacles {} and {} overlap", a.id, b.id);
            let d = outline_distance(&a.corners, &b.corners);
            assert!(d >= MIN_GAP - 1e-9, "obstacles {} and {} only {d} m apart", a.id, b.id);
            checked += 1;
        }
    }
    assert!(checked > 1_000);
}

#[test]
fn twenty_thousand_obstacles_in_well_under_a_second() {
    let p = params();
    let t = std::time::Instant::now();
    let s = random_room(20_000, 1, 0.5, &p).expect("valid room");
    let dt = t.elapsed();
    assert_eq!(s.obstacles.len(), 20_000);
    // Debug builds are several times slower than release; the bound still shows O(n).
    assert!(dt.as_secs_f64() < 1.0, "took {dt:?}");
}
