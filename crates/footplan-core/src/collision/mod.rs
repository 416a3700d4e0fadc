//! Collision detection (section 5.2): the chapter's mesh of segments between a current and a
//! destination stance, ray-cast against the obstacle edges a parry BVH finds, plus the footprint
//! queries (soles, swing sweeps, arms) every planner and every invariant test shares.
//!
//! One index is built per scene: parry BVHs over the obstacle *outlines* (`index`, tiled so a
//! time budget can stop the build). Sole and arm rectangles query it directly; the mesh lines
//! take the edges of the obstacles it yields and ray-cast them with parry's `Segment`. No query
//! loops over all obstacles.

pub(crate) mod index;

use nalgebra::{Point2, Vector2};
use parry2d_f64::bounding_volume::Aabb;
use parry2d_f64::math::Vector as PVec;
use parry2d_f64::query::{Ray, RayCast};
use parry2d_f64::shape::Segment;

use crate::geometry::{ConvexQuad, Pose2, sole_corners};
use crate::robot::WalkingParams;
use crate::scene::{Obstacle, ObstacleType, Scene};
use index::ObstacleIndex;

/// Where the mesh first meets an obstacle.
///
/// ```
/// use footplan_core::collision::MeshHit;
/// let h = MeshHit { obstacle: 0, edge: 3, distance: 0.5, point: nalgebra::Point2::new(0.5, 0.0), line: 13 };
/// assert_eq!(h.obstacle, 0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshHit {
    /// Index of the obstacle in the scene's obstacle list.
    pub obstacle: usize,
    /// Which of its edges was hit (edge `k` runs from corner `k` to corner `k + 1`).
    pub edge: usize,
    /// Distance along the line of motion from the rear of the current stance to the hit.
    pub distance: f64,
    /// The intersection point on the floor.
    pub point: Point2<f64>,
    /// Index of the mesh line that hit (0 = rightmost foot line; arm lines follow the foot lines).
    pub line: usize,
}

/// A hindering obstacle as section 5.2 describes it. Sides and corners are indices into the
/// obstacle's `corners` (side `k` runs from corner `k` to corner `k + 1`).
///
/// ```
/// # use footplan_core::collision::{Hindrance, MeshHit};
/// let hit = MeshHit { obstacle: 2, edge: 0, distance: 1.0, point: nalgebra::Point2::new(1.0, 0.0), line: 0 };
/// let h = Hindrance { hit, near_side: 0, far_side: 2, left_corner: 1, right_corner: 0 };
/// assert_eq!(h.hit.obstacle, 2);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hindrance {
    /// The nearest mesh hit.
    pub hit: MeshHit,
    /// The side the mesh met first.
    pub near_side: usize,
    /// The side facing most along the line of motion.
    pub far_side: usize,
    /// The corner extreme to the left as seen from the current stance.
    pub left_corner: usize,
    /// The corner extreme to the right.
    pub right_corner: usize,
}

/// One obstacle edge (edge `k` of obstacle `i` is number `4 i + k`).
#[derive(Debug, Clone, Copy)]
struct Edge {
    seg: Segment,
    obstacle: u32,
}

/// Collision world of one scene for one robot: obstacle types, edges and the outline index.
///
/// ```
/// use footplan_core::collision::CollisionWorld;
/// use footplan_core::geometry::Pose2;
/// use footplan_core::robot::WalkingParams;
/// use footplan_core::scene::Scene;
/// let scene = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":2,"y":0},
///   "obstacles":[{"id":1,"corners":[[1,-0.1],[1.2,-0.1],[1.2,0.1],[1,0.1]],"height":0.3}]}"#).unwrap();
/// let world = CollisionWorld::new(&scene, &WalkingParams::example());
/// let hit = world.mesh_first_hit(&Pose2::new(0.0, 0.0, 0.0), &Pose2::new(2.0, 0.0, 0.0), 27).unwrap();
/// assert_eq!(hit.obstacle, 0);
/// assert!((hit.point.x - 1.0).abs() < 1e-9);
/// ```
#[derive(Debug)]
pub struct CollisionWorld {
    params: WalkingParams,
    obstacles: Vec<Obstacle>,
    types: Vec<ObstacleType>,
    edges: Vec<Edge>,
    /// The bounding box of each edge (the mesh scan's exact pre-test).
    edge_boxes: Vec<Aabb>,
    index: ObstacleIndex,
    /// The type-3 obstacles alone (scene indices in `tall_ids`), for the arms' checks: a
    /// stance's arm band meets far fewer of them than of all obstacles.
    tall_index: ObstacleIndex,
    tall_ids: Vec<u32>,
    has_tall: bool,
    /// Each convex outline prepared for the overlap tests (`None`: not convex).
    quads: Vec<Option<ConvexQuad>>,
}

thread_local! {
    /// Reused candidate list for mesh queries: no allocation per query.
    static CANDIDATES: std::cell::RefCell<Vec<(f64, u32)>> = const { std::cell::RefCell::new(Vec::new()) };
}

/// Separating-axis test of an axis-aligned box against a rectangle (corners in order).
fn aabb_meets_rect(bb: &Aabb, rect: &[Point2<f64>; 4]) -> bool {
    let (lo, hi) = (bb.mins, bb.maxs);
    let (mut rx0, mut rx1, mut ry0, mut ry1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
    for c in rect {
        rx0 = rx0.min(c.x);
        rx1 = rx1.max(c.x);
        ry0 = ry0.min(c.y);
        ry1 = ry1.max(c.y);
    }
    if rx1 < lo.x || rx0 > hi.x || ry1 < lo.y || ry0 > hi.y {
        return false;
    }
    let box_pts = [Point2::new(lo.x, lo.y), Point2::new(hi.x, lo.y), Point2::new(hi.x, hi.y), Point2::new(lo.x, hi.y)];
    for k in 0..2 {
        let edge = rect[k + 1] - rect[k];
        let axis = Vector2::new(-edge.y, edge.x);
        let (mut a0, mut a1) = (f64::INFINITY, f64::NEG_INFINITY);
        for c in rect {
            let d = c.coords.dot(&axis);
            a0 = a0.min(d);
            a1 = a1.max(d);
        }
        let (mut b0, mut b1) = (f64::INFINITY, f64::NEG_INFINITY);
        for c in &box_pts {
            let d = c.coords.dot(&axis);
            b0 = b0.min(d);
            b1 = b1.max(d);
        }
        if a1 < b0 || b1 < a0 {
            return false;
        }
    }
    true
}

fn pv(p: &Point2<f64>) -> PVec {
    PVec::new(p.x, p.y)
}

fn aabb_of(points: &[Point2<f64>]) -> Aabb {
    let (mut lo, mut hi) = (PVec::new(f64::INFINITY, f64::INFINITY), PVec::new(f64::NEG_INFINITY, f64::NEG_INFINITY));
    for p in points {
        lo = lo.min(pv(p));
        hi = hi.max(pv(p));
    }
    Aabb::new(lo, hi)
}

impl CollisionWorld {
    /// Builds the index of `scene`'s obstacles and classifies them for `params`.
    ///
    /// ```
    /// use footplan_core::collision::CollisionWorld;
    /// use footplan_core::scene::Scene;
    /// let scene = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":1,"y":0},"obstacles":[]}"#).unwrap();
    /// let w = CollisionWorld::new(&scene, &footplan_core::robot::WalkingParams::example());
    /// assert_eq!(w.obstacles().len(), 0);
    /// ```
    pub fn new(scene: &Scene, params: &WalkingParams) -> Self {
        let built = Self::build_until(scene, params, || false);
        built.unwrap_or_else(|| unreachable!("a build that is never stopped completes"))
    }

    /// Like [`CollisionWorld::new`], but asks `stop` every thousand or so obstacles and gives up
    /// (`None`) as soon as it answers true: how a planner keeps a time budget while indexing a
    /// scene of many thousand obstacles. A scene of at most 1,024 obstacles is always built.
    ///
    /// ```
    /// use footplan_core::collision::CollisionWorld;
    /// use footplan_core::scene::Scene;
    /// let scene = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":1,"y":0},"obstacles":[]}"#).unwrap();
    /// assert!(CollisionWorld::build_until(&scene, &footplan_core::robot::WalkingParams::example(), || true).is_some());
    /// ```
    pub fn build_until(scene: &Scene, params: &WalkingParams, mut stop: impl FnMut() -> bool) -> Option<Self> {
        let n = scene.obstacles.len();
        let mut obstacles = Vec::with_capacity(n);
        let mut types = Vec::with_capacity(n);
        let mut edges = Vec::with_capacity(n * 4);
        let mut edge_boxes = Vec::with_capacity(n * 4);
        let mut outline_boxes = Vec::with_capacity(n);
        // Prepared in the loop that checks the budget: over 20,000 obstacles this is
        // milliseconds.
        let mut quads = Vec::with_capacity(n);
        for (i, o) in scene.obstacles.iter().enumerate() {
            if i % index::TILE == index::TILE - 1 && stop() {
                return None;
            }
            for k in 0..4 {
                let a = o.corners[k];
                let b = o.corners[(k + 1) % 4];
                edges.push(Edge { seg: Segment::new(pv(&a), pv(&b)), obstacle: i as u32 });
                edge_boxes.push(aabb_of(&[a, b]));
            }
            outline_boxes.push(aabb_of(&o.corners));
            types.push(o.classify(params));
            quads.push(o.is_convex().then(|| ConvexQuad::new(&o.corners)));
            obstacles.push(*o);
        }
        let index = ObstacleIndex::build(&outline_boxes, &mut stop)?;
        let tall_ids: Vec<u32> = (0..n as u32).filter(|&i| types[i as usize] == ObstacleType::Tall).collect();
        let tall_boxes: Vec<Aabb> = tall_ids.iter().map(|&i| outline_boxes[i as usize]).collect();
        let tall_index = ObstacleIndex::build(&tall_boxes, &mut stop)?;
        let has_tall = !tall_ids.is_empty();
        Some(Self {
            params: *params,
            obstacles,
            types,
            edges,
            edge_boxes,
            index,
            tall_index,
            tall_ids,
            has_tall,
            quads,
        })
    }

    /// True when the scene has a type-3 obstacle, i.e. when arm checks can fail at all.
    ///
    /// ```
    /// # use footplan_core::{collision::CollisionWorld, scene::Scene, robot::WalkingParams};
    /// # let s = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":1,"y":0},"obstacles":[]}"#).unwrap();
    /// assert!(!CollisionWorld::new(&s, &WalkingParams::example()).has_tall());
    /// ```
    pub fn has_tall(&self) -> bool {
        self.has_tall
    }

    /// The walking parameters the world was built for.
    ///
    /// ```
    /// # use footplan_core::{collision::CollisionWorld, scene::Scene, robot::WalkingParams};
    /// # let s = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":1,"y":0},"obstacles":[]}"#).unwrap();
    /// let w = CollisionWorld::new(&s, &WalkingParams::example());
    /// assert_eq!(w.params().foot_length, WalkingParams::example().foot_length);
    /// ```
    pub fn params(&self) -> &WalkingParams {
        &self.params
    }

    /// The obstacles, in scene order.
    ///
    /// ```
    /// # use footplan_core::{collision::CollisionWorld, scene::Scene, robot::WalkingParams};
    /// # let s = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":1,"y":0},"obstacles":[]}"#).unwrap();
    /// assert!(CollisionWorld::new(&s, &WalkingParams::example()).obstacles().is_empty());
    /// ```
    pub fn obstacles(&self) -> &[Obstacle] {
        &self.obstacles
    }

    /// The type (section 5.1) of obstacle `index`.
    ///
    /// ```
    /// # use footplan_core::{collision::CollisionWorld, scene::{Scene, ObstacleType}, robot::WalkingParams};
    /// let s = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":3,"y":0},
    ///   "obstacles":[{"id":1,"corners":[[1,1],[1.2,1],[1.2,1.2],[1,1.2]],"height":0.05}]}"#).unwrap();
    /// assert_eq!(CollisionWorld::new(&s, &WalkingParams::example()).obstacle_type(0), ObstacleType::StepOver);
    /// ```
    pub fn obstacle_type(&self, index: usize) -> ObstacleType {
        self.types[index]
    }

    /// The chapter's collision mesh between two body poses (section 5.2, Fig. 7).
    ///
    /// `from` and `to` are body-centre poses whose heading is the line of motion. The gallery
    /// runs from the rear edge of the stance at `from` to the front edge of the stance at `to`;
    /// `lines` equidistant segments (odd, ≥ 3) span the double-support width, and further
    /// lines out to the arms' ends (same spacing, at least one each side) count only type-3
    /// obstacles. Returns the nearest intersection along the line of motion.
    ///
    /// ```
    /// # use footplan_core::{collision::CollisionWorld, scene::Scene, robot::WalkingParams, geometry::Pose2};
    /// let s = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":3,"y":0},
    ///   "obstacles":[{"id":1,"corners":[[1,0.4],[1.2,0.4],[1.2,0.6],[1,0.6]],"height":0.3}]}"#).unwrap();
    /// let w = CollisionWorld::new(&s, &WalkingParams::example());
    /// // Off to the side of the feet and too low for the arms: no hit.
    /// assert!(w.mesh_first_hit(&Pose2::new(0.0, 0.0, 0.0), &Pose2::new(3.0, 0.0, 0.0), 27).is_none());
    /// ```
    pub fn mesh_first_hit(&self, from: &Pose2, to: &Pose2, lines: usize) -> Option<MeshHit> {
        self.mesh_first_hit_within(from, to, lines, &ScanLimit::NONE).unwrap_or_default()
    }

    /// [`CollisionWorld::mesh_first_hit`] that gives up where its caller's budget would: it scans
    /// no farther than `limit.max_distance` along the gallery and stops once `limit.deadline`
    /// has passed (checked between pieces of the gallery). A hit within the distance is the
    /// same nearest hit as the unlimited scan finds; `Err` says what stopped the scan.
    ///
    /// ```
    /// # use footplan_core::{collision::{CollisionWorld, ScanLimit, ScanStop}, scene::Scene, robot::WalkingParams, geometry::Pose2};
    /// let s = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":3,"y":0},
    ///   "obstacles":[{"id":1,"corners":[[10,-0.2],[10.2,-0.2],[10.2,0.2],[10,0.2]],"height":0.3}]}"#).unwrap();
    /// let w = CollisionWorld::new(&s, &WalkingParams::example());
    /// let (from, to) = (Pose2::new(0.0, 0.0, 0.0), Pose2::new(20.0, 0.0, 0.0));
    /// let near = ScanLimit { max_distance: 5.0, deadline: None };
    /// assert_eq!(w.mesh_first_hit_within(&from, &to, 27, &near), Err(ScanStop::Distance));
    /// let far = ScanLimit { max_distance: 50.0, deadline: None };
    /// assert_eq!(w.mesh_first_hit_within(&from, &to, 27, &far).unwrap().unwrap().obstacle, 0);
    /// ```
    pub fn mesh_first_hit_within(
        &self,
        from: &Pose2,
        to: &Pose2,
        lines: usize,
        limit: &ScanLimit,
    ) -> Result<Option<MeshHit>, ScanStop> {
        let p = &self.params;
        let lines = lines.max(2);
        let e = from.forward();
        let n = from.left();
        let half = p.foot_length / 2.0;
        let start = from.position() - e * half;
        let end = to.position() + e * half;
        let len = (end - start).dot(&e);
        if len <= 0.0 {
            return Ok(None);
        }
        let dir = e * len;
        let feet_half = (p.stance_width + p.foot_width) / 2.0;
        let spacing = 2.0 * feet_half / (lines - 1) as f64;
        let arm_half = p.arm_span / 2.0;
        let arm_lines =
            if arm_half > feet_half + 1e-9 { ((arm_half - feet_half) / spacing).ceil().max(1.0) as usize } else { 0 };
        let outer = feet_half.max(arm_half);
        // The gallery is scanned in pieces, nearest first: a long one (a leg toward a far goal)
        // usually ends at its first piece's hit, and the BVH never visits the rest.
        let piece = MESH_PIECE_STEPS * p.max_step_length;
        let frame = MeshFrame { start, e, n, dir, len, lines, spacing, feet_half, arm_half, arm_lines };
        CANDIDATES.with(|cell| {
            let mut cand = cell.borrow_mut();
            let mut best: Option<MeshHit> = None;
            let mut c0 = 0.0;
            while c0 < len {
                if c0 > limit.max_distance {
                    return Err(ScanStop::Distance);
                }
                if limit.deadline.is_some_and(|d| c0 > 0.0 && std::time::Instant::now() >= d) {
                    return Err(ScanStop::Deadline);
                }
                let c1 = if len - c0 < 1.5 * piece { len } else { c0 + piece };
                let (a, b) = (start + e * c0, start + e * c1);
                let gallery = [a - n * outer, b - n * outer, b + n * outer, a + n * outer];
                frame.scan(self, &gallery, &mut cand, &mut best);
                if best.is_some_and(|h| h.distance <= c1) {
                    break;
                }
                c0 = c1;
            }
            Ok(best)
        })
    }

    /// The hindering obstacle of a leg, described as in section 5.2: the nearest mesh hit, the
    /// obstacle's near side (the edge hit), its far side (the edge facing most along the line of
    /// motion) and its left and right corners (extreme by angle as seen from `from`).
    ///
    /// ```
    /// # use footplan_core::{collision::CollisionWorld, scene::Scene, robot::WalkingParams, geometry::Pose2};
    /// let s = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":3,"y":0},
    ///   "obstacles":[{"id":1,"corners":[[1,-0.2],[1.2,-0.2],[1.2,0.2],[1,0.2]],"height":0.3}]}"#).unwrap();
    /// let w = CollisionWorld::new(&s, &WalkingParams::example());
    /// let h = w.hindrance(&Pose2::new(0.0, 0.0, 0.0), &Pose2::new(3.0, 0.0, 0.0), 27).unwrap();
    /// let c = &w.obstacles()[h.hit.obstacle].corners;
    /// assert_eq!(c[h.near_side].x, 1.0);                // the near side is x = 1
    /// assert_eq!(c[h.far_side].x, 1.2);                 // the far side is x = 1.2
    /// assert!(c[h.left_corner].y > 0.0 && c[h.right_corner].y < 0.0);
    /// ```
    pub fn hindrance(&self, from: &Pose2, to: &Pose2, lines: usize) -> Option<Hindrance> {
        let hit = self.mesh_first_hit(from, to, lines)?;
        let c = &self.obstacles[hit.obstacle].corners;
        let e = from.forward();
        let mut far_side = 0;
        let mut best = f64::NEG_INFINITY;
        for k in 0..4 {
            let d = c[(k + 1) % 4] - c[k];
            // Corners are counter-clockwise, so (dy, -dx) points out of the obstacle.
            let facing = Vector2::new(d.y, -d.x).normalize().dot(&e);
            if facing > best {
                best = facing;
                far_side = k;
            }
        }
        let angle = |p: &Point2<f64>| {
            let d = p - from.position();
            (e.x * d.y - e.y * d.x).atan2(e.dot(&d))
        };
        let (mut left_corner, mut right_corner) = (0, 0);
        for k in 1..4 {
            if angle(&c[k]) > angle(&c[left_corner]) {
                left_corner = k;
            }
            if angle(&c[k]) < angle(&c[right_corner]) {
                right_corner = k;
            }
        }
        Some(Hindrance { hit, near_side: hit.edge, far_side, left_corner, right_corner })
    }

    /// The lowest-index obstacle whose outline overlaps the convex polygon `poly` (positive-area
    /// overlap) and passes `filter`, if any. BVH-pruned: only obstacles whose bounding box meets
    /// the polygon's are tested exactly.
    ///
    /// ```
    /// # use footplan_core::{collision::CollisionWorld, scene::Scene, robot::WalkingParams, geometry::{Pose2, sole_corners}};
    /// let s = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":3,"y":0},
    ///   "obstacles":[{"id":1,"corners":[[1,-0.1],[1.2,-0.1],[1.2,0.1],[1,0.1]],"height":0.3}]}"#).unwrap();
    /// let w = CollisionWorld::new(&s, &WalkingParams::example());
    /// let sole = sole_corners(&Pose2::new(1.1, 0.0, 0.0), 0.2, 0.1);
    /// assert_eq!(w.first_overlap(&sole, |_| true), Some(0));
    /// assert_eq!(w.first_overlap(&sole, |i| i != 0), None);
    /// ```
    pub fn first_overlap(&self, poly: &[Point2<f64>], filter: impl Fn(usize) -> bool) -> Option<usize> {
        let bb = aabb_of(poly);
        let mut best: Option<usize> = None;
        self.index.for_each_meeting(&bb, |i| {
            if best.is_none_or(|b| i < b) && filter(i) && self.overlaps(i, poly) {
                best = Some(i);
            }
        });
        best
    }

    /// [`Obstacle::overlaps_polygon`] of obstacle `i`, its outline prepared once.
    fn overlaps(&self, i: usize, poly: &[Point2<f64>]) -> bool {
        self.obstacles[i].overlaps_polygon_prepared(self.quads[i].as_ref(), poly)
    }

    /// Calls `f` with every obstacle whose bounding box meets the box `lo`–`hi` (a BVH query,
    /// no exact test).
    ///
    /// ```
    /// # use footplan_core::{collision::CollisionWorld, scene::Scene, robot::WalkingParams};
    /// # use nalgebra::Point2;
    /// let s = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":3,"y":0},
    ///   "obstacles":[{"id":1,"corners":[[1,-0.1],[1.2,-0.1],[1.2,0.1],[1,0.1]],"height":0.3}]}"#).unwrap();
    /// let w = CollisionWorld::new(&s, &WalkingParams::example());
    /// let mut n = 0;
    /// w.for_each_in_box(&Point2::new(0.9, -1.0), &Point2::new(1.1, 1.0), |_| n += 1);
    /// assert_eq!(n, 1);
    /// ```
    pub fn for_each_in_box(&self, lo: &Point2<f64>, hi: &Point2<f64>, f: impl FnMut(usize)) {
        let bb = Aabb::new(pv(lo), pv(hi));
        self.index.for_each_meeting(&bb, f);
    }

    /// Calls `f` with every obstacle index whose outline overlaps the convex polygon `poly`
    /// (in no particular order).
    ///
    /// ```
    /// # use footplan_core::{collision::CollisionWorld, scene::Scene, robot::WalkingParams, geometry::{Pose2, sole_corners}};
    /// let s = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":3,"y":0},
    ///   "obstacles":[{"id":1,"corners":[[1,-0.1],[1.2,-0.1],[1.2,0.1],[1,0.1]],"height":0.3}]}"#).unwrap();
    /// let w = CollisionWorld::new(&s, &WalkingParams::example());
    /// let mut n = 0;
    /// w.for_each_overlap(&sole_corners(&Pose2::new(1.1, 0.0, 0.0), 0.2, 0.1), |_| n += 1);
    /// assert_eq!(n, 1);
    /// ```
    pub fn for_each_overlap(&self, poly: &[Point2<f64>], mut f: impl FnMut(usize)) {
        let bb = aabb_of(poly);
        self.index.for_each_meeting(&bb, |i| {
            if self.overlaps(i, poly) {
                f(i);
            }
        });
    }

    /// The lowest-index obstacle a sole at `pose` overlaps, if any.
    ///
    /// ```
    /// # use footplan_core::{collision::CollisionWorld, scene::Scene, robot::WalkingParams, geometry::Pose2};
    /// let s = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":3,"y":0},
    ///   "obstacles":[{"id":1,"corners":[[1,-0.1],[1.2,-0.1],[1.2,0.1],[1,0.1]],"height":0.3}]}"#).unwrap();
    /// let w = CollisionWorld::new(&s, &WalkingParams::example());
    /// assert_eq!(w.sole_overlap(&Pose2::new(1.05, 0.0, 0.3)), Some(0));
    /// assert_eq!(w.sole_overlap(&Pose2::new(0.5, 0.0, 0.0)), None);
    /// ```
    pub fn sole_overlap(&self, pose: &Pose2) -> Option<usize> {
        let sole = sole_corners(pose, self.params.foot_length, self.params.foot_width);
        self.first_overlap(&sole, |_| true)
    }

    /// The convex region swept by a sole moving from `from` to `to` (hull of both soles).
    ///
    /// ```
    /// # use footplan_core::{collision::CollisionWorld, scene::Scene, robot::WalkingParams, geometry::Pose2};
    /// # let s = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":1,"y":0},"obstacles":[]}"#).unwrap();
    /// let w = CollisionWorld::new(&s, &WalkingParams::example());
    /// let hull = w.swing_hull(&Pose2::new(0.0, 0.0, 0.0), &Pose2::new(0.3, 0.0, 0.0));
    /// assert_eq!(hull.len(), 4);
    /// ```
    pub fn swing_hull(&self, from: &Pose2, to: &Pose2) -> Hull8 {
        let a = sole_corners(from, self.params.foot_length, self.params.foot_width);
        let b = sole_corners(to, self.params.foot_length, self.params.foot_width);
        let mut pts = [a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]];
        Hull8::of(&mut pts)
    }

    /// Calls `f` with every obstacle the sole's sweep from `from` to `to` overlaps (the
    /// [`Self::swing_hull`]), in no particular order. Most swings have no obstacle near, so
    /// the hull is built only when an obstacle's box meets the two soles' box, which is the
    /// hull's own.
    ///
    /// ```
    /// # use footplan_core::{collision::CollisionWorld, scene::Scene, robot::WalkingParams, geometry::Pose2};
    /// let s = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":3,"y":0},
    ///   "obstacles":[{"id":1,"corners":[[1,-0.1],[1.2,-0.1],[1.2,0.1],[1,0.1]],"height":0.03}]}"#).unwrap();
    /// let w = CollisionWorld::new(&s, &WalkingParams::example());
    /// let mut hits = vec![];
    /// w.for_each_sweep_overlap(&Pose2::new(0.8, 0.0, 0.0), &Pose2::new(1.4, 0.0, 0.0), |i| hits.push(i));
    /// assert_eq!(hits, [0]);
    /// hits.clear();
    /// w.for_each_sweep_overlap(&Pose2::new(0.2, 0.0, 0.0), &Pose2::new(0.5, 0.0, 0.0), |i| hits.push(i));
    /// assert!(hits.is_empty());
    /// ```
    pub fn for_each_sweep_overlap(&self, from: &Pose2, to: &Pose2, mut f: impl FnMut(usize)) {
        const CAP: usize = 32;
        let a = sole_corners(from, self.params.foot_length, self.params.foot_width);
        let b = sole_corners(to, self.params.foot_length, self.params.foot_width);
        let mut pts = [a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]];
        let bb = aabb_of(&pts);
        let (lo, hi) = (bb.mins, bb.maxs);
        let (mut near, mut n, mut overflow) = ([0u32; CAP], 0usize, false);
        self.index.for_each_meeting(&bb, |i| {
            // The exact test's own box test (strict), done here so a touching box builds no hull.
            let (olo, ohi) = self.obstacles[i].aabb();
            if hi.x <= olo.x || lo.x >= ohi.x || hi.y <= olo.y || lo.y >= ohi.y {
                return;
            }
            if n < CAP {
                near[n] = i as u32;
                n += 1;
            } else {
                overflow = true;
            }
        });
        if n == 0 {
            return;
        }
        let hull = Hull8::of(&mut pts);
        if overflow {
            self.for_each_overlap(&hull, f);
            return;
        }
        for &i in &near[..n] {
            if self.overlaps(i as usize, &hull) {
                f(i as usize);
            }
        }
    }

    /// The arms' footprint at a stance: a rectangle `arm_span` wide and one sole long, centred
    /// on the midpoint of the two soles and aligned with their mean heading.
    ///
    /// ```
    /// # use footplan_core::{collision::CollisionWorld, scene::Scene, robot::WalkingParams, geometry::Pose2};
    /// # let s = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":1,"y":0},"obstacles":[]}"#).unwrap();
    /// let w = CollisionWorld::new(&s, &WalkingParams::example());
    /// let arms = w.arm_box(&Pose2::new(0.0, 0.08, 0.0), &Pose2::new(0.0, -0.08, 0.0));
    /// assert!((arms[1].y - WalkingParams::example().arm_span / 2.0).abs() < 1e-12);
    /// ```
    pub fn arm_box(&self, left: &Pose2, right: &Pose2) -> [Point2<f64>; 4] {
        let body = stance_body(left, right);
        sole_corners(&body, self.params.foot_length, self.params.arm_span)
    }

    /// The lowest-index type-3 obstacle the arms overlap at a stance, if any.
    ///
    /// ```
    /// # use footplan_core::{collision::CollisionWorld, scene::Scene, robot::WalkingParams, geometry::Pose2};
    /// let s = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":3,"y":0},
    ///   "obstacles":[{"id":1,"corners":[[-0.1,0.2],[0.1,0.2],[0.1,0.4],[-0.1,0.4]],"height":1.0}]}"#).unwrap();
    /// let w = CollisionWorld::new(&s, &WalkingParams::example());
    /// assert_eq!(w.arms_overlap(&Pose2::new(0.0, 0.08, 0.0), &Pose2::new(0.0, -0.08, 0.0)), Some(0));
    /// ```
    pub fn arms_overlap(&self, left: &Pose2, right: &Pose2) -> Option<usize> {
        let arms = self.arm_box(left, right);
        let mut best: Option<usize> = None;
        self.tall_index.for_each_meeting(&aabb_of(&arms), |k| {
            let i = self.tall_ids[k] as usize;
            if best.is_none_or(|b| i < b) && self.overlaps(i, &arms) {
                best = Some(i);
            }
        });
        best
    }

    /// The lowest-index type-3 obstacle the arms sweep into while the body moves from the
    /// stance `before` to the stance `after` (each `[left, right]`), if any: the hull of the two
    /// arm footprints, as the swing sweep is the hull of the two soles. Checking the arms only
    /// where the body stops would let it jump through a gap narrower than the arms.
    ///
    /// ```
    /// # use footplan_core::{collision::CollisionWorld, scene::Scene, robot::WalkingParams, geometry::Pose2};
    /// // A tall post between two stances 0.3 m apart: clear at both, hit on the way.
    /// let s = Scene::from_json(r#"{"start":{"x":-1,"y":0},"goal":{"x":3,"y":0},
    ///   "obstacles":[{"id":1,"corners":[[-0.02,0.2],[0.02,0.2],[0.02,0.22],[-0.02,0.22]],"height":1.0}]}"#).unwrap();
    /// let w = CollisionWorld::new(&s, &WalkingParams::example());
    /// let at = |x: f64| [Pose2::new(x, 0.08, 0.0), Pose2::new(x, -0.08, 0.0)];
    /// let (a, b) = (at(-0.15), at(0.15));
    /// assert_eq!(w.arms_overlap(&a[0], &a[1]), None);
    /// assert_eq!(w.arms_overlap(&b[0], &b[1]), None);
    /// assert_eq!(w.arms_sweep_overlap([&a[0], &a[1]], [&b[0], &b[1]]), Some(0));
    /// ```
    pub fn arms_sweep_overlap(&self, before: [&Pose2; 2], after: [&Pose2; 2]) -> Option<usize> {
        let a = self.arm_box(before[0], before[1]);
        let b = self.arm_box(after[0], after[1]);
        let mut pts = [a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]];
        let bb = aabb_of(&pts);
        // The hull only once some tall obstacle's box meets the two footprints' box.
        let mut hull: Option<Hull8> = None;
        let mut best: Option<usize> = None;
        self.tall_index.for_each_meeting(&bb, |k| {
            let i = self.tall_ids[k] as usize;
            if best.is_none_or(|b| i < b) {
                let h = hull.get_or_insert_with(|| Hull8::of(&mut pts));
                if self.overlaps(i, h) {
                    best = Some(i);
                }
            }
        });
        best
    }
}

/// How far a bounded mesh scan may go: see [`CollisionWorld::mesh_first_hit_within`].
///
/// ```
/// assert!(footplan_core::collision::ScanLimit::NONE.max_distance.is_infinite());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScanLimit {
    /// Metres along the gallery beyond which the scan does not start another piece.
    pub max_distance: f64,
    /// The instant after which the scan does not start another piece.
    pub deadline: Option<std::time::Instant>,
}

impl ScanLimit {
    /// No limit.
    pub const NONE: ScanLimit = ScanLimit { max_distance: f64::INFINITY, deadline: None };
}

/// Why a bounded mesh scan stopped before the end of its gallery.
///
/// ```
/// assert_ne!(footplan_core::collision::ScanStop::Distance, footplan_core::collision::ScanStop::Deadline);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ScanStop {
    /// The gallery goes on past `max_distance` with no hit before it.
    Distance,
    /// The deadline passed.
    Deadline,
}

/// How many longest steps of gallery [`CollisionWorld::mesh_first_hit`] scans at a time.
const MESH_PIECE_STEPS: f64 = 12.0;

/// The mesh lines of one gallery: where they start, their direction and lateral offsets.
struct MeshFrame {
    start: Point2<f64>,
    e: Vector2<f64>,
    n: Vector2<f64>,
    dir: Vector2<f64>,
    len: f64,
    lines: usize,
    spacing: f64,
    feet_half: f64,
    arm_half: f64,
    arm_lines: usize,
}

impl MeshFrame {
    /// Lateral offset of mesh line `line`: foot lines first, then arm lines alternating sides.
    fn offset(&self, line: usize) -> f64 {
        if line < self.lines {
            -self.feet_half + self.spacing * line as f64
        } else {
            let k = (line - self.lines) / 2 + 1;
            let off = self.feet_half + (self.arm_half - self.feet_half) * k as f64 / self.arm_lines as f64;
            if (line - self.lines).is_multiple_of(2) { -off } else { off }
        }
    }

    /// Casts the mesh lines against the obstacle edges inside `gallery` (part of the frame's
    /// gallery), nearest first, improving `best`. The edge BVH yields the few edges inside;
    /// the scan stops as soon as no remaining edge can be hit before the best hit so far.
    fn scan(
        &self,
        world: &CollisionWorld,
        gallery: &[Point2<f64>; 4],
        cand: &mut Vec<(f64, u32)>,
        best: &mut Option<MeshHit>,
    ) {
        let (start, e, n) = (self.start, self.e, self.n);
        cand.clear();
        world.index.for_each_where(
            |bb| aabb_meets_rect(bb, gallery),
            |i| {
                for leaf in 4 * i..4 * i + 4 {
                    if !aabb_meets_rect(&world.edge_boxes[leaf], gallery) {
                        continue;
                    }
                    let seg = &world.edges[leaf].seg;
                    let near = ((seg.a.x - start.x) * e.x + (seg.a.y - start.y) * e.y)
                        .min((seg.b.x - start.x) * e.x + (seg.b.y - start.y) * e.y);
                    cand.push((near, leaf as u32));
                }
            },
        );
        cand.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        for &(near, leaf) in cand.iter() {
            if best.is_some_and(|h| near > h.distance) {
                break;
            }
            let edge = &world.edges[leaf as usize];
            let seg = &edge.seg;
            let i = edge.obstacle as usize;
            let tall = world.types[i] == ObstacleType::Tall;
            let total = self.lines + if tall { 2 * self.arm_lines } else { 0 };
            // Along a straight edge the hit distance is linear in the line's offset, so the
            // nearest hit is on one of the two outermost lines that reach the edge — unless the
            // edge starts behind the gallery, where a middle line may hit first.
            let (sa, sb) = (Point2::new(seg.a.x, seg.a.y), Point2::new(seg.b.x, seg.b.y));
            let (la, lb) = ((sa - start).dot(&n), (sb - start).dot(&n));
            let (lo, hi) = (la.min(lb) - 1e-9, la.max(lb) + 1e-9);
            let behind = (sa - start).dot(&e).min((sb - start).dot(&e)) < 0.0;
            let mut outer = [usize::MAX; 2];
            if !behind {
                for line in 0..total {
                    let o = self.offset(line);
                    if o < lo || o > hi {
                        continue;
                    }
                    if outer[0] == usize::MAX || o < self.offset(outer[0]) {
                        outer[0] = line;
                    }
                    if outer[1] == usize::MAX || o > self.offset(outer[1]) {
                        outer[1] = line;
                    }
                }
            }
            for line in 0..total {
                if !behind && line != outer[0] && line != outer[1] {
                    continue;
                }
                let a = start + n * self.offset(line);
                let ray = Ray::new(pv(&a), PVec::new(self.dir.x, self.dir.y));
                let max_toi = best.map_or(1.0, |h| (h.distance / self.len).min(1.0));
                if let Some(toi) = seg.cast_local_ray(&ray, max_toi, true) {
                    let d = toi * self.len;
                    if best.is_none_or(|h| d < h.distance || (d == h.distance && i < h.obstacle)) {
                        *best = Some(MeshHit {
                            obstacle: i,
                            edge: leaf as usize % 4,
                            distance: d,
                            point: a + self.dir * toi,
                            line,
                        });
                    }
                }
            }
        }
    }
}

/// Body pose of a stance: midpoint of the two sole centres, mean heading.
///
/// ```
/// use footplan_core::collision::stance_body;
/// use footplan_core::geometry::Pose2;
/// let b = stance_body(&Pose2::new(0.0, 0.08, 0.2), &Pose2::new(0.0, -0.08, 0.0));
/// assert!((b.theta - 0.1).abs() < 1e-12 && b.y.abs() < 1e-12);
/// ```
pub fn stance_body(left: &Pose2, right: &Pose2) -> Pose2 {
    crate::geometry::soles_body(left, right)
}

/// A convex hull of at most eight points (two soles), stored inline so the search never
/// allocates for it. Dereferences to the counter-clockwise vertex slice.
///
/// ```
/// use footplan_core::collision::Hull8;
/// use nalgebra::Point2;
/// let mut p = [Point2::new(0.0, 0.0), Point2::new(1.0, 0.0), Point2::new(0.5, 0.2), Point2::new(1.0, 1.0),
///              Point2::new(0.0, 1.0), Point2::new(0.5, 0.5), Point2::new(0.2, 0.2), Point2::new(0.9, 0.9)];
/// assert_eq!(Hull8::of(&mut p).len(), 4);
/// ```
#[derive(Debug, Clone, Copy)]
pub struct Hull8 {
    pts: [Point2<f64>; 17],
    len: usize,
}

impl Hull8 {
    /// Monotone-chain hull of `pts` (sorted in place); collinear points dropped.
    ///
    /// ```
    /// # use footplan_core::collision::Hull8;
    /// # use nalgebra::Point2;
    /// let mut p = [Point2::new(0.0, 0.0); 8];
    /// p[1] = Point2::new(1.0, 0.0);
    /// p[2] = Point2::new(0.0, 1.0);
    /// assert_eq!(Hull8::of(&mut p).len(), 3);
    /// ```
    pub fn of(pts: &mut [Point2<f64>; 8]) -> Hull8 {
        let mut h = Hull8 { pts: [Point2::origin(); 17], len: 0 };
        h.len = crate::geometry::convex_hull_into(pts, &mut h.pts, 1e-15);
        h
    }
}

impl std::ops::Deref for Hull8 {
    type Target = [Point2<f64>];
    fn deref(&self) -> &[Point2<f64>] {
        &self.pts[..self.len]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene(obstacles: &str) -> Scene {
        Scene::from_json(&format!(r#"{{"start":{{"x":0,"y":0}},"goal":{{"x":5,"y":0}},"obstacles":[{obstacles}]}}"#))
            .expect("test scene parses")
    }

    #[test]
    fn three_lines_miss_what_27_lines_catch() {
        // A thin post between the centre line and a body-end line.
        let s = scene(r#"{"id":1,"corners":[[1,0.06],[1.02,0.06],[1.02,0.08],[1,0.08]],"height":0.3}"#);
        let w = CollisionWorld::new(&s, &WalkingParams::example());
        let a = Pose2::new(0.0, 0.0, 0.0);
        let b = Pose2::new(3.0, 0.0, 0.0);
        assert!(w.mesh_first_hit(&a, &b, 3).is_none());
        assert_eq!(w.mesh_first_hit(&a, &b, 27).map(|h| h.obstacle), Some(0));
    }

    #[test]
    fn nearest_obstacle_wins() {
        let s = scene(
            r#"{"id":1,"corners":[[2,-0.1],[2.2,-0.1],[2.2,0.1],[2,0.1]],"height":0.3},
               {"id":2,"corners":[[1,-0.1],[1.2,-0.1],[1.2,0.1],[1,0.1]],"height":0.3}"#,
        );
        let w = CollisionWorld::new(&s, &WalkingParams::example());
        let h = w.mesh_first_hit(&Pose2::new(0.0, 0.0, 0.0), &Pose2::new(4.0, 0.0, 0.0), 27).expect("hit");
        assert_eq!(h.obstacle, 1);
    }

    #[test]
    fn arm_band_sees_only_tall_obstacles() {
        let p = WalkingParams::example();
        let y = (p.stance_width + p.foot_width) / 2.0 + 0.03;
        for (height, expect) in [(0.3, None), (1.0, Some(0))] {
            let s = scene(&format!(
                r#"{{"id":1,"corners":[[1,{y}],[1.1,{y}],[1.1,{}],[1,{}]],"height":{height}}}"#,
                y + 0.5,
                y + 0.5
            ));
            let w = CollisionWorld::new(&s, &p);
            let h = w.mesh_first_hit(&Pose2::new(0.0, 0.0, 0.0), &Pose2::new(3.0, 0.0, 0.0), 27);
            assert_eq!(h.map(|h| h.obstacle), expect, "height {height}");
        }
    }

    #[test]
    fn rotated_line_of_motion() {
        let s = scene(r#"{"id":1,"corners":[[-0.1,1],[0.1,1],[0.1,1.2],[-0.1,1.2]],"height":0.3}"#);
        let w = CollisionWorld::new(&s, &WalkingParams::example());
        let th = std::f64::consts::FRAC_PI_2;
        let h = w.mesh_first_hit(&Pose2::new(0.0, 0.0, th), &Pose2::new(0.0, 3.0, th), 27).expect("hit");
        assert!((h.point.y - 1.0).abs() < 1e-9);
    }

    #[test]
    fn hull_of_two_soles() {
        let s = scene("");
        let w = CollisionWorld::new(&s, &WalkingParams::example());
        let h = w.swing_hull(&Pose2::new(0.0, 0.0, 0.0), &Pose2::new(0.2, 0.1, 0.3));
        assert!(h.len() >= 5 && h.len() <= 8);
    }

    /// The sweep test builds its hull only when an obstacle's box is near; it must find what
    /// the hull's own overlap query finds, in crowded and open places alike (more obstacles
    /// near than it keeps on the stack, too).
    #[test]
    fn sweep_overlaps_are_the_hulls_overlaps() {
        let mut obs = String::new();
        for i in 0..60 {
            let (x, y) = ((i % 10) as f64 * 0.13, (i / 10) as f64 * 0.11);
            if i > 0 {
                obs.push(',');
            }
            obs.push_str(&format!(
                r#"{{"id":{},"corners":[[{x},{y}],[{},{y}],[{},{}],[{x},{}]],"height":0.3}}"#,
                i + 1,
                x + 0.05,
                x + 0.05,
                y + 0.04,
                y + 0.04
            ));
        }
        let s = scene(&obs);
        let w = CollisionWorld::new(&s, &WalkingParams::example());
        let mut seed = 7u64;
        let mut next = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut met = 0;
        for _ in 0..2000 {
            let a = Pose2::new(next() * 2.0 - 0.3, next() * 1.2 - 0.3, next() * 6.0);
            let b = Pose2::new(a.x + next() * 0.6 - 0.3, a.y + next() * 0.6 - 0.3, next() * 6.0);
            let mut want = vec![];
            w.for_each_overlap(&w.swing_hull(&a, &b), |i| want.push(i));
            let mut got = vec![];
            w.for_each_sweep_overlap(&a, &b, |i| got.push(i));
            want.sort();
            got.sort();
            assert_eq!(got, want, "{a:?} -> {b:?}");
            met += usize::from(!want.is_empty());
        }
        assert!(met > 200 && met < 1900, "{met} of 2000 sweeps meet an obstacle");
    }
}
