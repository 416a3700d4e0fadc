//! Seeded random rooms for benchmarks and tests.
//!
//! [`random_room`] lays out a square room of rotated rectangles of the three obstacle types
//! (section 5.1) at a given density, with the start stance near one corner facing the goal
//! near the opposite corner. The same arguments always give the same scene: the generator
//! uses its own SplitMix64 stream, not a system random source.
//!
//! ```
//! use footplan_core::robot::WalkingParams;
//! use footplan_core::scene::generate::random_room;
//! let p = WalkingParams::example();
//! let room = random_room(50, 7, 0.5, &p).unwrap();
//! assert_eq!(room.obstacles.len(), 50);
//! assert_eq!(room, random_room(50, 7, 0.5, &p).unwrap());
//! room.validate_for(&p).unwrap();
//! ```

use std::f64::consts::PI;

use crate::geometry::Pose2;
use crate::robot::WalkingParams;
use crate::scene::{Goal, Obstacle, Scene, SceneError};

/// Free space kept between the bounding circles of any two obstacles, metres.
///
/// ```
/// assert_eq!(footplan_core::scene::generate::MIN_GAP, 0.3);
/// ```
pub const MIN_GAP: f64 = 0.3;

/// Smallest side length of a generated room, metres (so that tiny rooms still have room for
/// the start and goal stances).
///
/// ```
/// assert!(footplan_core::scene::generate::MIN_SIDE >= 2.0);
/// ```
pub const MIN_SIDE: f64 = 2.5;

/// Longest rectangle side generated, metres.
const MAX_SIZE: f64 = 0.6;
/// Shortest rectangle side generated, metres.
const MIN_SIZE: f64 = 0.05;
/// Distance of the start and goal stance midpoints from the room's walls, metres.
const CORNER_INSET: f64 = 0.4;

/// SplitMix64 (Steele, Lea and Flood): tiny, fast and good enough for scene layout.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in [lo, hi).
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// Uniform in 0..n (n > 0), by rejection so every value is equally likely.
    fn below(&mut self, n: usize) -> usize {
        let n = n as u64;
        let zone = u64::MAX - u64::MAX % n;
        loop {
            let v = self.next_u64();
            if v < zone {
                return (v % n) as usize;
            }
        }
    }
}

/// Side length of the room [`random_room`] builds for `obstacles` at `density`:
/// `max(sqrt(obstacles / density), MIN_SIDE)`.
///
/// ```
/// use footplan_core::scene::generate::room_side;
/// assert!((room_side(200, 0.5) - 20.0).abs() < 1e-12);
/// assert_eq!(room_side(1, 0.5), footplan_core::scene::generate::MIN_SIDE);
/// ```
pub fn room_side(obstacles: usize, density: f64) -> f64 {
    (obstacles as f64 / density).sqrt().max(MIN_SIDE)
}

/// Uniform grid of buckets over the room: each cell lists the obstacles whose centre lies in
/// it. Cells are at least as wide as the largest centre distance that can conflict, so a
/// candidate only needs the 3×3 cells around its own.
struct Buckets {
    cell: f64,
    cols: usize,
    cells: Vec<Vec<u32>>,
}

impl Buckets {
    fn new(side: f64, cell: f64) -> Self {
        let cols = ((side / cell).ceil() as usize).max(1);
        Self { cell, cols, cells: vec![Vec::new(); cols * cols] }
    }

    fn index(&self, v: f64) -> usize {
        ((v / self.cell).floor().max(0.0) as usize).min(self.cols - 1)
    }

    fn insert(&mut self, x: f64, y: f64, id: u32) {
        let (i, j) = (self.index(x), self.index(y));
        self.cells[j * self.cols + i].push(id);
    }

    /// Calls `f` with every obstacle index stored in the 3×3 cells around (x, y), until `f`
    /// returns true; returns whether it did.
    fn any_near(&self, x: f64, y: f64, mut f: impl FnMut(u32) -> bool) -> bool {
        let (i, j) = (self.index(x), self.index(y));
        for jj in j.saturating_sub(1)..=(j + 1).min(self.cols - 1) {
            for ii in i.saturating_sub(1)..=(i + 1).min(self.cols - 1) {
                if self.cells[jj * self.cols + ii].iter().any(|&k| f(k)) {
                    return true;
                }
            }
        }
        false
    }
}

/// A candidate rectangle: centre, bounding radius, outline and height.
struct Candidate {
    x: f64,
    y: f64,
    radius: f64,
    corners: [[f64; 2]; 4],
    height: f64,
}

fn rectangle(cx: f64, cy: f64, length: f64, width: f64, rot: f64) -> [[f64; 2]; 4] {
    let (s, c) = rot.sin_cos();
    [(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)].map(|(a, b)| {
        let (dx, dy) = (a * length, b * width);
        [cx + c * dx - s * dy, cy + s * dx + c * dy]
    })
}

/// Draws the shape and height of one obstacle of `kind` (1, 2 or 3) for `p`, centred at the
/// origin; the caller places it.
fn draw_shape(rng: &mut SplitMix64, kind: u8, p: &WalkingParams) -> (f64, f64, f64) {
    let step_h = p.step_over_height;
    let arm_h = p.arm_height;
    match kind {
        1 => {
            // Low bars and slabs. Half are narrower than the step-over width (steppable),
            // half are wider (to be walked around although they are low).
            let length = rng.range(0.2, MAX_SIZE);
            let thin_max = (p.step_over_width * 0.9).max(MIN_SIZE + 1e-3);
            let width = if rng.unit() < 0.5 { rng.range(MIN_SIZE, thin_max) } else { rng.range(0.15, 0.45) };
            let height = step_h * rng.range(0.3, 0.95);
            (length, width, height)
        }
        2 => {
            let length = rng.range(0.15, MAX_SIZE);
            let width = rng.range(0.15, 0.5);
            let height = step_h + (arm_h - step_h) * rng.range(0.2, 0.9);
            (length, width, height)
        }
        _ => {
            let length = rng.range(0.15, 0.5);
            let width = rng.range(0.15, 0.5);
            let height = arm_h * rng.range(1.1, 2.0) + 0.05;
            (length, width, height)
        }
    }
}

/// A seeded random room of `obstacles` rotated rectangles at `density` obstacles per m².
///
/// The room is a square of side [`room_side`]`(obstacles, density)` with its lower-left
/// corner at the origin. The start stance is near (0, 0), heading straight at the goal near
/// the opposite corner (the goal has no fixed heading). Obstacle types come in fixed
/// proportions — 35 % type 1 (height below `params.step_over_height`; about half of them
/// narrower than `params.step_over_width`, so steppable, the others wider), 40 % type 2
/// (below the arms) and 25 % type 3 (above the arms) — shuffled by the seed. Rectangle sides
/// are 0.05–0.6 m. Obstacles are placed by rejection sampling against a uniform grid of
/// buckets (expected O(n)): the bounding circles of any two obstacles stay at least
/// [`MIN_GAP`] apart, every obstacle lies inside the room, and none comes near the start or
/// goal stance. The result always passes [`Scene::validate_for`]`(params)`.
///
/// At densities too high for the gaps (above roughly 1 obstacle per m²) fewer obstacles
/// than asked may fit; the generator gives up after `200 + 100 * obstacles` rejected draws.
///
/// # Errors
///
/// [`SceneError::Params`] when `density` is not a positive finite number, when `params` is
/// invalid, when more than [`MAX_GENERATED`] obstacles are asked for, or when the room would
/// exceed [`crate::scene::MAX_COORDINATE`].
///
/// ```
/// use footplan_core::robot::WalkingParams;
/// use footplan_core::scene::{ObstacleType, generate::{random_room, room_side}};
/// let p = WalkingParams::example();
/// let room = random_room(200, 1, 0.5, &p).unwrap();
/// assert_eq!(room.obstacles.len(), 200);
/// let side = room_side(200, 0.5);
/// assert!(room.obstacles.iter().all(|o| o.corners.iter().all(|c| c.x >= 0.0 && c.x <= side && c.y >= 0.0 && c.y <= side)));
/// let tall = room.obstacles.iter().filter(|o| o.classify(&p) == ObstacleType::Tall).count();
/// assert_eq!(tall, 50);
/// // Different seeds, different rooms.
/// assert_ne!(room, random_room(200, 2, 0.5, &p).unwrap());
/// assert!(random_room(10, 1, -1.0, &p).is_err());
/// ```
pub fn random_room(obstacles: usize, seed: u64, density: f64, params: &WalkingParams) -> Result<Scene, SceneError> {
    if !(density.is_finite() && density > 0.0) {
        return Err(SceneError::Params(format!("random_room: density must be a positive number, got {density}")));
    }
    if obstacles > MAX_GENERATED {
        return Err(SceneError::Params(format!("random_room: at most {MAX_GENERATED} obstacles, got {obstacles}")));
    }
    params.validate().map_err(|m| SceneError::Params(format!("random_room: {m}")))?;
    let side = room_side(obstacles, density);
    if side >= crate::scene::MAX_COORDINATE {
        return Err(SceneError::Params(format!("random_room: a room of side {side} m is too large")));
    }
    let mut rng = SplitMix64(seed ^ 0x5EED_F007_9A17_0001);

    let start = Pose2::new(CORNER_INSET, CORNER_INSET, PI / 4.0);
    let goal = Goal::new(side - CORNER_INSET, side - CORNER_INSET, None);
    // Keep bounding circles this far from the stance midpoints: the stance's own reach plus
    // room for a first step.
    let stance_radius = (p_stance_half(params) + params.max_step_length).max(0.35);

    // Fixed proportions, shuffled.
    let n1 = (obstacles as f64 * 0.35).round() as usize;
    let n2 = ((obstacles as f64 * 0.40).round() as usize).min(obstacles - n1);
    let mut kinds: Vec<u8> = Vec::with_capacity(obstacles);
    kinds.extend(std::iter::repeat_n(1u8, n1));
    kinds.extend(std::iter::repeat_n(2u8, n2));
    kinds.extend(std::iter::repeat_n(3u8, obstacles - n1 - n2));
    for i in (1..kinds.len()).rev() {
        let j = rng.below(i + 1);
        kinds.swap(i, j);
    }

    let max_radius = MAX_SIZE * std::f64::consts::SQRT_2 / 2.0;
    let mut grid = Buckets::new(side, 2.0 * max_radius + MIN_GAP);
    let mut placed: Vec<Candidate> = Vec::with_capacity(obstacles);
    let mut rejections = 0usize;
    let max_rejections = 200 + 100 * obstacles;
    while placed.len() < obstacles && rejections < max_rejections {
        let kind = kinds[placed.len()];
        let (length, width, height) = draw_shape(&mut rng, kind, params);
        let radius = length.hypot(width) / 2.0;
        let rot = rng.range(0.0, PI);
        let x = rng.range(radius, side - radius);
        let y = rng.range(radius, side - radius);
        let near_stance = [(start.x, start.y), (goal.x, goal.y)]
            .iter()
            .any(|&(sx, sy)| (x - sx).hypot(y - sy) < radius + stance_radius);
        let clash = near_stance
            || grid.any_near(x, y, |k| {
                let o = &placed[k as usize];
                (x - o.x).hypot(y - o.y) < radius + o.radius + MIN_GAP
            });
        if clash {
            rejections += 1;
            continue;
        }
        grid.insert(x, y, placed.len() as u32);
        placed.push(Candidate { x, y, radius, corners: rectangle(x, y, length, width, rot), height });
    }

    // The rectangles are counter-clockwise, finite, non-degenerate and within range by
    // construction, and the ids are 1..=n: what `Scene::new` would check (done in debug
    // builds; skipped in release to keep 20,000 obstacles fast).
    let mut list: Vec<Obstacle> = placed
        .iter()
        .enumerate()
        .map(|(i, c)| Obstacle {
            id: i as u32 + 1,
            corners: c.corners.map(|[x, y]| nalgebra::Point2::new(x, y)),
            height: c.height,
        })
        .collect();
    let name = format!("random room: {obstacles} obstacles, seed {seed}, {density} per m²");
    // The stance clearance above is generous, so this loop normally runs once; it guarantees
    // validity for any walking parameters.
    loop {
        let scene = Scene { name: Some(name.clone()), start, feet: None, goal, obstacles: list };
        #[cfg(debug_assertions)]
        if scene.obstacles.len() <= 2_000 {
            let again = Scene::new(scene.name.clone(), scene.start, scene.goal, scene.obstacles.clone());
            debug_assert_eq!(again.as_ref().ok(), Some(&scene), "generated scene must be valid: {again:?}");
        }
        let remove: Vec<u32> = match scene.validate_for(params) {
            Ok(()) => return Ok(scene),
            Err(SceneError::StanceOverlap { obstacle, .. }) => vec![obstacle],
            Err(SceneError::GoalBlocked { obstacles, .. }) => obstacles,
            Err(e) => return Err(e),
        };
        list = scene.obstacles;
        list.retain(|o| !remove.contains(&o.id));
    }
}

/// Largest obstacle count [`random_room`] generates.
pub const MAX_GENERATED: usize = 10_000_000;

/// Half the extent of a stance around its midpoint (to the outer sole edge or the sole tip).
fn p_stance_half(p: &WalkingParams) -> f64 {
    let lateral = (p.stance_width + p.foot_width) / 2.0;
    let along = p.foot_length / 2.0;
    lateral.hypot(along).max(p.arm_span / 2.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splitmix_is_uniform_enough() {
        let mut r = SplitMix64(1);
        let mean = (0..10_000).map(|_| r.unit()).sum::<f64>() / 10_000.0;
        assert!((mean - 0.5).abs() < 0.02);
        assert!((0..1000).all(|_| r.below(7) < 7));
    }

    #[test]
    fn buckets_find_neighbours_across_cells() {
        let mut g = Buckets::new(10.0, 1.0);
        g.insert(1.95, 1.95, 0);
        assert!(g.any_near(2.05, 2.05, |k| k == 0));
        assert!(!g.any_near(5.0, 5.0, |_| true));
    }
}
