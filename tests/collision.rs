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
