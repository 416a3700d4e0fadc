//! Property test of the collision mesh: the BVH-backed `mesh_first_hit` (edges scanned nearest
//! first, gallery in pieces, only the outermost lines that reach an edge cast) finds exactly
//! the hit a brute-force cast of every mesh line against every obstacle edge finds.

use footplan::collision::CollisionWorld;
use footplan::geometry::{Pose2, cross};
use footplan::robot::WalkingParams;
use footplan::scene::{ObstacleType, generate::random_room};
use proptest::prelude::*;

/// Nearest (distance, obstacle) over every mesh line and every edge, by plain geometry.
fn brute_force(
    world: &CollisionWorld,
    p: &WalkingParams,
    from: &Pose2,
    to: &Pose2,
    lines: usize,
) -> Option<(f64, usize)> {
    let e = from.forward();
    let n = from.left();
    let start = from.position() - e * (p.foot_length / 2.0);
    let len = (to.position() + e * (p.foot_length / 2.0) - start).dot(&e);
    if len <= 0.0 {
        return None;
    }
    let feet = (p.stance_width + p.foot_width) / 2.0;
    let spacing = 2.0 * feet / (lines - 1) as f64;
    let arms = p.arm_span / 2.0;
    let arm_lines = if arms > feet + 1e-9 { ((arms - feet) / spacing).ceil().max(1.0) as usize } else { 0 };
    let mut offsets: Vec<(f64, bool)> = (0..lines).map(|k| (-feet + spacing * k as f64, false)).collect();
    for k in 1..=arm_lines {
        let o = feet + (arms - feet) * k as f64 / arm_lines as f64;
        offsets.push((-o, true));
        offsets.push((o, true));
    }
    let mut best: Option<(f64, usize)> = None;
    for (i, o) in world.obstacles().iter().enumerate() {
        let tall = world.obstacle_type(i) == ObstacleType::Tall;
        for k in 0..4 {
            let (a, b) = (o.corners[k], o.corners[(k + 1) % 4]);
            for &(off, arm) in &offsets {
                if arm && !tall {
                    continue;
                }
                // start + n off + e t meets a + (b - a) s, 0 <= s <= 1, 0 <= t <= len.
                let q = start + n * off;
                let ab = b - a;
                let denom = cross(&e, &ab);
                if denom.abs() < 1e-15 {
                    continue;
                }
                let t = cross(&(a - q), &ab) / denom;
                let s = cross(&(a - q), &e) / denom;
                if (-1e-12..=1.0 + 1e-12).contains(&s)
                    && (0.0..=len).contains(&t)
                    && best.is_none_or(|(d, j)| t < d || (t == d && i < j))
                {
                    best = Some((t, i));
                }
            }
        }
    }
    best
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn mesh_matches_brute_force(
        seed in 0u64..10_000, count in 5usize..120,
        x in 0.0f64..1.0, y in 0.0f64..1.0, heading in -3.2f64..3.2, length in 0.05f64..12.0,
        many in any::<bool>(),
    ) {
        let p = WalkingParams::example();
        let scene = random_room(count, seed, 0.5, &p).expect("room");
        let world = CollisionWorld::new(&scene, &p);
        let side = footplan::scene::generate::room_side(count, 0.5);
        let from = Pose2::new(x * side, y * side, heading);
        let to = Pose2::new(from.x + length * heading.cos(), from.y + length * heading.sin(), heading);
        let lines = if many { 27 } else { 3 };
        let got = world.mesh_first_hit(&from, &to, lines).map(|h| (h.distance, h.obstacle));
        let want = brute_force(&world, &p, &from, &to, lines);
        match (got, want) {
            (None, None) => {}
            (Some((d, i)), Some((dw, iw))) => {
                prop_assert!((d - dw).abs() < 1e-9, "distance {d} vs {dw}");
                // Two obstacles hit at the same distance (touching outlines) may tie.
                prop_assert!(i == iw || (d - dw).abs() < 1e-12, "obstacle {i} vs {iw}");
            }
            other => prop_assert!(false, "mesh {:?} vs brute force {:?}", other.0, other.1),
        }
    }
}

/// The type-3 obstacle of lowest index that the hull of the arm footprints at `before` and
/// `after` meets, by a scan of every obstacle.
fn arms_sweep_brute_force(world: &CollisionWorld, before: [Pose2; 2], after: [Pose2; 2]) -> Option<usize> {
    let (a, b) = (world.arm_box(&before[0], &before[1]), world.arm_box(&after[0], &after[1]));
    let mut pts = [a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]];
    let hull = footplan::collision::Hull8::of(&mut pts);
    (0..world.obstacles().len())
        .find(|&i| world.obstacle_type(i) == ObstacleType::Tall && world.obstacles()[i].overlaps_polygon(&hull))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    /// The indexed arms sweep finds exactly what a scan of every obstacle finds, and never
    /// less than the arms at either stance.
    #[test]
    fn arms_sweep_matches_brute_force(
        seed in 0u64..10_000, count in 5usize..80,
        x in 0.0f64..1.0, y in 0.0f64..1.0, heading in -3.2f64..3.2,
        dx in -0.2f64..0.2, dy in -0.1f64..0.1, twist in -0.5f64..0.5, left_moves in any::<bool>(),
    ) {
        let p = WalkingParams::example();
        let scene = random_room(count, seed, 0.5, &p).expect("room");
        let world = CollisionWorld::new(&scene, &p);
        let side = footplan::scene::generate::room_side(count, 0.5);
        let body = Pose2::new(x * side, y * side, heading);
        let left = body.compose(&Pose2::new(0.0, p.stance_width / 2.0, 0.0));
        let right = body.compose(&Pose2::new(0.0, -p.stance_width / 2.0, 0.0));
        let (moved, fixed) = if left_moves { (left, right) } else { (right, left) };
        let landed = moved.compose(&Pose2::new(dx, dy, twist));
        let before = [left, right];
        let after = if left_moves { [landed, fixed] } else { [fixed, landed] };
        let got = world.arms_sweep_overlap([&before[0], &before[1]], [&after[0], &after[1]]);
        prop_assert_eq!(got, arms_sweep_brute_force(&world, before, after));
        for st in [before, after] {
            if world.arms_overlap(&st[0], &st[1]).is_some() {
                prop_assert!(got.is_some());
            }
        }
    }
}

/// A thin tall post that neither stance's arms touch but the arms sweep through on the way
/// (the body turns past it): the step is illegal, whichever planner asks.
#[test]
fn a_step_whose_arms_sweep_through_a_post_is_illegal() {
    use footplan::footstep::{PassOver, Stance, StepRules, SwingPosture, Violation, check_footstep};
    use footplan::geometry::Foot;
    use footplan::scene::{Goal, Obstacle, Scene};
    let p = WalkingParams::example();
    let stance = Stance::from_body(&Pose2::new(0.0, 0.0, 0.0), p.stance_width);
    // The left foot turns on the spot by the largest twist: the body turns by half of it.
    let to = Pose2::new(stance.left.x, stance.left.y, p.max_twist);
    let mut after = stance;
    after.set(Foot::Left, to);
    let empty = Scene::new(None, Pose2::new(0.0, 0.0, 0.0), Goal::new(3.0, 0.0, None), vec![]).expect("scene");
    let bare = CollisionWorld::new(&empty, &p);
    let (a, b) = (bare.arm_box(&stance.left, &stance.right), bare.arm_box(&after.left, &after.right));
    let mut pts = [a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]];
    let hull = footplan::collision::Hull8::of(&mut pts);
    // A point of the hull clear of both footprints by a post's half-width: on the chord
    // between a corner of one footprint and the same corner turned.
    let post = |c: nalgebra::Point2<f64>| {
        let h = 0.002;
        Obstacle::new(9, [[c.x - h, c.y - h], [c.x + h, c.y - h], [c.x + h, c.y + h], [c.x - h, c.y + h]], 1.5)
            .expect("post")
    };
    let spot = (0..4)
        .flat_map(|i| (0..4).map(move |j| (i, j)))
        .map(|(i, j)| nalgebra::center(&a[i], &b[j]))
        .find(|c| {
            let o = post(*c);
            o.overlaps_polygon(&hull) && !o.overlaps_polygon(&a) && !o.overlaps_polygon(&b)
        })
        .expect("a point the sweep alone covers");
    let scene =
        Scene::new(None, Pose2::new(0.0, 0.0, 0.0), Goal::new(3.0, 0.0, None), vec![post(spot)]).expect("scene");
    let world = CollisionWorld::new(&scene, &p);
    assert_eq!(world.arms_overlap(&stance.left, &stance.right), None);
    assert_eq!(world.arms_overlap(&after.left, &after.right), None);
    let rules = StepRules {
        sole_margin: Some(0.0),
        pass_over: PassOver::Nothing,
        check_area: false,
        lift: p.enhanced_swing_height,
    };
    let got = check_footstep(&world, &p, &stance, Foot::Left, &to, None, SwingPosture::Normal, &rules);
    assert_eq!(got, Err(Violation::Arms(0)));
}
