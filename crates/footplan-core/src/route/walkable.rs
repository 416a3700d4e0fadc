//! Issue 9's "walkable" test: the conservative check that a person would walk through a room
//! without thinking. Deliberately independent of the route search (its own fine grid, its own
//! wider margins), so that the batch tool can hold the planners against it.

use nalgebra::Point2;

use super::{Margins, RouteError, distance_to_obstacle, is_steppable};
use crate::robot::WalkingParams;
use crate::scene::Scene;

/// Cell size of the walkable grid, metres.
///
/// ```
/// assert_eq!(footplan_core::route::WALKABLE_CELL, 0.02);
/// ```
pub const WALKABLE_CELL: f64 = 0.02;

/// Extra berth of the walkable test over the planner's berths, metres.
///
/// ```
/// assert_eq!(footplan_core::route::WALKABLE_EXTRA, 0.10);
/// ```
pub const WALKABLE_EXTRA: f64 = 0.10;

/// Largest walkable grid, cells.
const MAX_CELLS: usize = 1 << 27;

/// True when a 4-connected path of [`WALKABLE_CELL`] cells leads from the start to the goal
/// with every cell centre outside the obstacles that are not steppable, each inflated by
/// [`Margins::berths`] plus [`WALKABLE_EXTRA`] (the turning radius for types 1–2, `arm_span/2`
/// for type 3). Steppable obstacles ([`super::is_steppable`]) are ignored.
///
/// # Errors
/// [`RouteError::Options`] when the parameters are invalid or the scene is too large for a
/// 2 cm grid.
///
/// ```
/// use footplan_core::{robot::WalkingParams, route::walkable, scene::Scene};
/// let p = WalkingParams::example();
/// let open = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":3,"y":0},
///   "obstacles":[{"id":1,"corners":[[1.4,-0.2],[1.6,-0.2],[1.6,0.2],[1.4,0.2]],"height":1}]}"#).unwrap();
/// assert!(walkable(&open, &p).unwrap());
/// // A wall across the way, far wider than the scene's reach? No: walls can be walked round,
/// // so close the way with a ring instead.
/// let ring = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":3,"y":0},"obstacles":[
///   {"id":1,"corners":[[2,-1],[4,-1],[4,-0.9],[2,-0.9]],"height":1},
///   {"id":2,"corners":[[2,0.9],[4,0.9],[4,1],[2,1]],"height":1},
///   {"id":3,"corners":[[2,-1],[2.1,-1],[2.1,1],[2,1]],"height":1},
///   {"id":4,"corners":[[3.9,-1],[4,-1],[4,1],[3.9,1]],"height":1}]}"#).unwrap();
/// assert!(!walkable(&ring, &p).unwrap());
/// ```
pub fn walkable(scene: &Scene, params: &WalkingParams) -> Result<bool, RouteError> {
    params.validate().map_err(RouteError::Options)?;
    let m = Margins::berths(params);
    let blocking: Vec<(usize, f64)> = scene
        .obstacles
        .iter()
        .enumerate()
        .filter(|(_, o)| !is_steppable(o, params))
        .map(|(i, o)| (i, m.of(o.classify(params)) + WALKABLE_EXTRA))
        .collect();
    let (start, goal) = (scene.start.position(), scene.goal.position());
    let (mut lo, mut hi) = (start.coords.inf(&goal.coords), start.coords.sup(&goal.coords));
    for &(i, r) in &blocking {
        let (a, b) = scene.obstacles[i].aabb();
        lo = lo.inf(&(a.coords.add_scalar(-r)));
        hi = hi.sup(&(b.coords.add_scalar(r)));
    }
    let c = WALKABLE_CELL;
    let origin = Point2::from(lo.add_scalar(-2.0 * c));
    let nx = ((hi.x - origin.x) / c).ceil() + 2.0;
    let ny = ((hi.y - origin.y) / c).ceil() + 2.0;
    if (nx * ny).is_nan() || nx * ny > MAX_CELLS as f64 {
        return Err(RouteError::Options(format!(
            "scene too large for the walkable test ({:.0} × {:.0} m)",
            hi.x - lo.x,
            hi.y - lo.y
        )));
    }
    let (nx, ny) = (nx as usize, ny as usize);
    let centre = |i: usize, j: usize| Point2::new(origin.x + (i as f64 + 0.5) * c, origin.y + (j as f64 + 0.5) * c);
    let cell = |p: &Point2<f64>| (((p.x - origin.x) / c).floor() as usize, ((p.y - origin.y) / c).floor() as usize);
    let mut blocked = vec![false; nx * ny];
    for &(i, r) in &blocking {
        let o = &scene.obstacles[i];
        let (a, b) = o.aabb();
        let (i0, j0) = cell(&Point2::new(a.x - r, a.y - r));
        let (i1, j1) = cell(&Point2::new(b.x + r, b.y + r));
        for jj in j0..=j1.min(ny - 1) {
            for ii in i0..=i1.min(nx - 1) {
                let k = jj * nx + ii;
                if !blocked[k] && distance_to_obstacle(o, &centre(ii, jj)) < r {
                    blocked[k] = true;
                }
            }
        }
    }
    let (s, g) = (cell(&start), cell(&goal));
    let (s, g) = (s.1 * nx + s.0, g.1 * nx + g.0);
    if blocked[s] || blocked[g] {
        return Ok(false);
    }
    // Breadth-first flood; `blocked` doubles as the visited mark. Each cell enters once.
    let mut queue = vec![s];
    blocked[s] = true;
    let mut at = 0;
    while at < queue.len() {
        let k = queue[at];
        at += 1;
        if k == g {
            return Ok(true);
        }
        let (i, j) = (k % nx, k / nx);
        let mut visit = |n: usize| {
            if !blocked[n] {
                blocked[n] = true;
                queue.push(n);
            }
        };
        if i > 0 {
            visit(k - 1);
        }
        if i + 1 < nx {
            visit(k + 1);
        }
        if j > 0 {
            visit(k - nx);
        }
        if j + 1 < ny {
            visit(k + nx);
        }
    }
    Ok(false)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Pose2;
    use crate::scene::{Goal, Obstacle};

    fn p() -> WalkingParams {
        WalkingParams::example()
    }

    fn scene(obstacles: Vec<Obstacle>) -> Scene {
        Scene::new(None, Pose2::new(0.0, 0.0, 0.0), Goal::new(3.0, 0.0, None), obstacles).unwrap()
    }

    /// Two boxes of `height` side by side across the way, leaving a gap of `gap` between them
    /// (and walls far out so the way round is closed).
    fn gate(gap: f64, height: f64) -> Scene {
        let b = |id, y0: f64, y1: f64| Obstacle::new(id, [[1.4, y0], [1.6, y0], [1.6, y1], [1.4, y1]], height).unwrap();
        let ring = |id, c: [[f64; 2]; 4]| Obstacle::new(id, c, 1.0).unwrap();
        scene(vec![
            b(1, gap / 2.0, 3.0),
            b(2, -3.0, -gap / 2.0),
            ring(3, [[-1.0, 2.9], [1.5, 2.9], [1.5, 3.0], [-1.0, 3.0]]),
            ring(4, [[-1.0, -3.0], [1.5, -3.0], [1.5, -2.9], [-1.0, -2.9]]),
            ring(5, [[-1.1, -3.0], [-1.0, -3.0], [-1.0, 3.0], [-1.1, 3.0]]),
        ])
    }

    #[test]
    fn gap_threshold_follows_the_margins() {
        let m = Margins::berths(&p());
        let need_low = 2.0 * (m.low + WALKABLE_EXTRA);
        assert!(walkable(&gate(need_low + 0.08, 0.3), &p()).unwrap());
        assert!(!walkable(&gate(need_low - 0.04, 0.3), &p()).unwrap());
        let need_tall = 2.0 * (m.tall + WALKABLE_EXTRA);
        assert!(need_tall > need_low + 0.08);
        assert!(!walkable(&gate(need_low + 0.08, 1.0), &p()).unwrap());
        assert!(walkable(&gate(need_tall + 0.08, 1.0), &p()).unwrap());
    }

    #[test]
    fn steppable_bars_do_not_block_but_wide_slabs_do() {
        let q = p();
        let bar =
            |id, w: f64, x: f64| Obstacle::new(id, [[x, -5.0], [x + w, -5.0], [x + w, 5.0], [x, 5.0]], 0.05).unwrap();
        assert!(walkable(&scene(vec![bar(1, q.step_over_width * 0.8, 1.5)]), &q).unwrap());
        // A long wide slab is walked round, not blocked for ever.
        assert!(walkable(&scene(vec![bar(1, 0.3, 1.5)]), &q).unwrap());
    }

    #[test]
    fn a_start_hemmed_in_is_not_walkable() {
        let close = Obstacle::new(1, [[0.2, -0.1], [0.4, -0.1], [0.4, 0.1], [0.2, 0.1]], 1.0).unwrap();
        // The start centre lies within arm_span/2 + 0.10 of the box.
        assert!(!walkable(&scene(vec![close]), &p()).unwrap());
    }
}
