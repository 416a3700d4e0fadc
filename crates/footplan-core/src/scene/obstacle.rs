//! Obstacles: a four-cornered outline seen from above plus a height (section 5.1), their
//! classification and the planar queries the planners need.

use nalgebra::{Point2, Vector2};
use serde::{Deserialize, Serialize};

use super::SceneError;
use crate::geometry::{ConvexQuad, convex_overlap, cross};
use crate::robot::WalkingParams;

/// Largest accepted absolute value of any coordinate or angle in a scene, in metres (or
/// radians). Anything beyond is treated as a typo, not a scene.
///
/// ```
/// assert_eq!(footplan_core::scene::MAX_COORDINATE, 1e6);
/// ```
pub const MAX_COORDINATE: f64 = 1e6;

/// Largest accepted obstacle height, in metres.
///
/// ```
/// assert_eq!(footplan_core::scene::MAX_HEIGHT, 1e3);
/// ```
pub const MAX_HEIGHT: f64 = 1e3;

/// Two corners closer than this (metres) count as the same corner.
///
/// ```
/// assert!(footplan_core::scene::MIN_CORNER_DISTANCE > 0.0);
/// ```
pub const MIN_CORNER_DISTANCE: f64 = 1e-9;

/// A corner whose two edges make an angle with |sin| at most this is "collinear": the outline
/// degenerates into a triangle or folds back on itself.
///
/// ```
/// assert!(footplan_core::scene::MIN_CORNER_SINE < 1e-6);
/// ```
pub const MIN_CORNER_SINE: f64 = 1e-9;

/// The three obstacle types of section 5.1, decided by height against the robot's
/// [`WalkingParams`].
///
/// ```
/// use footplan_core::scene::ObstacleType;
/// assert_eq!(ObstacleType::Low.number(), 2);
/// assert_eq!(ObstacleType::Tall.name(), "tall");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ObstacleType {
    /// Type 1: no taller than the ankle top (`height <= step_over_height`); may be stepped
    /// over when narrow enough.
    StepOver,
    /// Type 2: taller than the ankle but below the arms (`height < arm_height`); only the
    /// feet can hit it while dodging.
    Low,
    /// Type 3: at least as tall as the arms' lowest point; the arms must clear it too.
    Tall,
}

impl ObstacleType {
    /// The type's number in the chapter: 1, 2 or 3.
    ///
    /// ```
    /// use footplan_core::scene::ObstacleType;
    /// assert_eq!(ObstacleType::StepOver.number(), 1);
    /// assert_eq!(ObstacleType::Tall.number(), 3);
    /// ```
    pub fn number(self) -> u8 {
        match self {
            ObstacleType::StepOver => 1,
            ObstacleType::Low => 2,
            ObstacleType::Tall => 3,
        }
    }

    /// Snake-case name, as used in JSON output: `step_over`, `low`, `tall`.
    ///
    /// ```
    /// assert_eq!(footplan_core::scene::ObstacleType::StepOver.name(), "step_over");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            ObstacleType::StepOver => "step_over",
            ObstacleType::Low => "low",
            ObstacleType::Tall => "tall",
        }
    }
}

/// One obstacle: a simple quadrilateral (convex or not) seen from above, extruded to `height`.
///
/// Build it with [`Obstacle::new`], which validates the outline and stores the corners
/// counter-clockwise. The fields are public for reading; the queries below also work (with
/// either winding) on obstacles built by hand, but only validated outlines give meaningful
/// answers.
///
/// ```
/// use footplan_core::scene::Obstacle;
/// use nalgebra::Point2;
/// // Given clockwise, stored counter-clockwise.
/// let o = Obstacle::new(3, [[0.0, 0.0], [0.0, 1.0], [1.0, 1.0], [1.0, 0.0]], 0.2).unwrap();
/// assert_eq!(o.id, 3);
/// assert!(o.contains_point(&Point2::new(0.5, 0.5)));
/// assert!((o.area() - 1.0).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Obstacle {
    /// Unique positive identifier within its scene.
    pub id: u32,
    /// Corners in boundary order, counter-clockwise after validation.
    pub corners: [Point2<f64>; 4],
    /// Height above the floor in metres, > 0.
    pub height: f64,
}

impl Obstacle {
    /// Validates and builds an obstacle: `id >= 1`; finite corners with |coordinate| <=
    /// [`MAX_COORDINATE`]; no repeated corner, no collinear corner, no self-intersection,
    /// positive area; `0 < height <= MAX_HEIGHT`. Clockwise outlines are reversed to
    /// counter-clockwise (keeping the first corner first).
    ///
    /// ```
    /// use footplan_core::scene::Obstacle;
    /// let bowtie = Obstacle::new(1, [[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]], 0.1);
    /// assert!(bowtie.unwrap_err().to_string().contains("self-intersecting"));
    /// let e = Obstacle::new(2, [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], 0.0).unwrap_err();
    /// assert!(e.to_string().contains("obstacle 2") && e.to_string().contains("height"));
    /// ```
    pub fn new(id: u32, corners: [[f64; 2]; 4], height: f64) -> Result<Obstacle, SceneError> {
        let label = format!("obstacle {id}");
        if id == 0 {
            return Err(SceneError::invalid(format!("{label}.id"), "must be a positive integer, got 0"));
        }
        for (i, c) in corners.iter().enumerate() {
            for (j, v) in c.iter().enumerate() {
                check_coordinate(*v).map_err(|m| SceneError::invalid(format!("{label}.corners[{i}][{j}]"), m))?;
            }
        }
        let pts = corners.map(|c| Point2::new(c[0], c[1]));
        let corners = check_outline(&pts).map_err(|m| SceneError::invalid(format!("{label}.corners"), m))?;
        check_height(height).map_err(|m| SceneError::invalid(format!("{label}.height"), m))?;
        Ok(Obstacle { id, corners, height })
    }

    /// Section 5.1: type 1 (step-over) when `height <= p.step_over_height` and the enhanced
    /// swing lifts the foot above it (`height < p.enhanced_swing_height`, the legality rule's
    /// test for passing over), else type 2 (low) when `height < p.arm_height`, else type 3
    /// (tall). A robot whose ankle stands taller than its enhanced lift walks round what lies
    /// between the two, and the route and the walkable test must not count on stepping over it.
    ///
    /// ```
    /// use footplan_core::{robot::WalkingParams, scene::{Obstacle, ObstacleType}};
    /// let p = WalkingParams::example();
    /// let sq = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
    /// assert_eq!(Obstacle::new(1, sq, p.step_over_height).unwrap().classify(&p), ObstacleType::StepOver);
    /// assert_eq!(Obstacle::new(1, sq, 0.3).unwrap().classify(&p), ObstacleType::Low);
    /// assert_eq!(Obstacle::new(1, sq, p.arm_height).unwrap().classify(&p), ObstacleType::Tall);
    /// // A foot lifted only 6 cm cannot step over an 8 cm bar, however low the ankle says it is.
    /// let low_lift = WalkingParams { enhanced_swing_height: 0.06, ..p };
    /// assert_eq!(Obstacle::new(1, sq, 0.08).unwrap().classify(&low_lift), ObstacleType::Low);
    /// ```
    pub fn classify(&self, p: &WalkingParams) -> ObstacleType {
        if self.height <= p.step_over_height && self.height < p.enhanced_swing_height {
            ObstacleType::StepOver
        } else if self.height < p.arm_height {
            ObstacleType::Low
        } else {
            ObstacleType::Tall
        }
    }

    /// The four edges `(corners[i], corners[i + 1 mod 4])`, in boundary order.
    ///
    /// ```
    /// use footplan_core::scene::Obstacle;
    /// let o = Obstacle::new(1, [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], 0.1).unwrap();
    /// let e = o.edges();
    /// assert_eq!(e[3].0, o.corners[3]);
    /// assert_eq!(e[3].1, o.corners[0]);
    /// ```
    pub fn edges(&self) -> [(Point2<f64>, Point2<f64>); 4] {
        let c = &self.corners;
        [(c[0], c[1]), (c[1], c[2]), (c[2], c[3]), (c[3], c[0])]
    }

    /// Signed area of the outline (positive when counter-clockwise, as after validation).
    ///
    /// ```
    /// use footplan_core::scene::Obstacle;
    /// let o = Obstacle::new(1, [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]], 0.1).unwrap();
    /// assert!((o.signed_area() - 2.0).abs() < 1e-12);
    /// ```
    pub fn signed_area(&self) -> f64 {
        signed_area(&self.corners)
    }

    /// Area of the outline.
    ///
    /// ```
    /// use footplan_core::scene::Obstacle;
    /// let o = Obstacle::new(1, [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], 0.1).unwrap();
    /// assert!((o.area() - 1.0).abs() < 1e-12);
    /// ```
    pub fn area(&self) -> f64 {
        self.signed_area().abs()
    }

    /// True when the outline is convex.
    ///
    /// ```
    /// use footplan_core::scene::Obstacle;
    /// let dart = Obstacle::new(1, [[0.0, 0.0], [2.0, 1.0], [0.0, 2.0], [0.5, 1.0]], 0.1).unwrap();
    /// assert!(!dart.is_convex());
    /// ```
    pub fn is_convex(&self) -> bool {
        reflex_corner(&self.corners).is_none()
    }

    /// The outline split into two triangles along an interior diagonal (the one from the
    /// reflex corner, if any). Their union is the outline; they share only the diagonal.
    ///
    /// ```
    /// use footplan_core::scene::Obstacle;
    /// let dart = Obstacle::new(1, [[0.0, 0.0], [2.0, 1.0], [0.0, 2.0], [0.5, 1.0]], 0.1).unwrap();
    /// let [a, b] = dart.triangles();
    /// assert!(a.contains(&dart.corners[3]) && b.contains(&dart.corners[3]));
    /// ```
    pub fn triangles(&self) -> [[Point2<f64>; 3]; 2] {
        let c = &self.corners;
        let r = reflex_corner(c).unwrap_or(0);
        let at = |k: usize| c[(r + k) % 4];
        [[at(0), at(1), at(2)], [at(0), at(2), at(3)]]
    }

    /// True when `p` lies inside the outline or on its boundary; correct for non-convex
    /// outlines.
    ///
    /// ```
    /// use footplan_core::scene::Obstacle;
    /// use nalgebra::Point2;
    /// let dart = Obstacle::new(1, [[0.0, 0.0], [2.0, 1.0], [0.0, 2.0], [0.5, 1.0]], 0.1).unwrap();
    /// assert!(dart.contains_point(&Point2::new(1.0, 1.0)));
    /// assert!(!dart.contains_point(&Point2::new(0.2, 1.0))); // in the notch
    /// ```
    pub fn contains_point(&self, p: &Point2<f64>) -> bool {
        self.triangles().iter().any(|t| triangle_contains(t, p))
    }

    /// True when the obstacle and the convex polygon `convex` (corners in boundary order,
    /// e.g. a sole from [`crate::geometry::sole_corners`]) overlap with positive area.
    /// Touching does not count. A convex outline is tested whole
    /// ([`crate::geometry::ConvexQuad`]), a non-convex one by both triangles of
    /// [`Obstacle::triangles`] with [`crate::geometry::convex_overlap`].
    ///
    /// ```
    /// use footplan_core::geometry::{sole_corners, Pose2};
    /// use footplan_core::scene::Obstacle;
    /// let dart = Obstacle::new(1, [[0.0, 0.0], [2.0, 1.0], [0.0, 2.0], [0.5, 1.0]], 0.1).unwrap();
    /// let in_notch = sole_corners(&Pose2::new(0.15, 1.0, 0.0), 0.1, 0.1);
    /// let on_body = sole_corners(&Pose2::new(1.2, 1.0, 0.0), 0.1, 0.1);
    /// assert!(!dart.overlaps_polygon(&in_notch));
    /// assert!(dart.overlaps_polygon(&on_body));
    /// ```
    pub fn overlaps_polygon(&self, convex: &[Point2<f64>]) -> bool {
        // Most callers scan many obstacles for one polygon: the boxes part before the outline
        // is prepared.
        if self.boxes_apart(convex) {
            return false;
        }
        let quad = self.is_convex().then(|| ConvexQuad::new(&self.corners));
        self.outline_overlaps(quad.as_ref(), convex)
    }

    /// True when `convex` has fewer than three corners or its bounding box and the outline's
    /// at most touch: then the two cannot overlap.
    fn boxes_apart(&self, convex: &[Point2<f64>]) -> bool {
        if convex.len() < 3 {
            return true;
        }
        let (lo, hi) = self.aabb();
        let (plo, phi) = points_aabb(convex);
        phi.x <= lo.x || plo.x >= hi.x || phi.y <= lo.y || plo.y >= hi.y
    }

    /// [`Obstacle::overlaps_polygon`] with the outline already prepared: `quad` is
    /// `ConvexQuad::new(&self.corners)` for a convex outline, `None` for a non-convex one (a
    /// collision world prepares each obstacle once).
    pub(crate) fn overlaps_polygon_prepared(&self, quad: Option<&ConvexQuad>, convex: &[Point2<f64>]) -> bool {
        !self.boxes_apart(convex) && self.outline_overlaps(quad, convex)
    }

    /// The exact test behind the two above, once the bounding boxes overlap.
    fn outline_overlaps(&self, quad: Option<&ConvexQuad>, convex: &[Point2<f64>]) -> bool {
        match quad {
            Some(q) => q.overlaps(convex),
            None => self.triangles().iter().any(|t| convex_overlap(t, convex, 0.0)),
        }
    }

    /// `(min, max)` of the corners' projections on `dir` (expected to be a unit vector).
    ///
    /// ```
    /// use footplan_core::scene::Obstacle;
    /// use nalgebra::Vector2;
    /// let o = Obstacle::new(1, [[1.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0]], 0.1).unwrap();
    /// assert_eq!(o.extent_along(&Vector2::new(1.0, 0.0)), (1.0, 2.0));
    /// ```
    pub fn extent_along(&self, dir: &Vector2<f64>) -> (f64, f64) {
        self.corners.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), c| {
            let d = c.coords.dot(dir);
            (lo.min(d), hi.max(d))
        })
    }

    /// The area centroid of the outline (for a non-convex outline it may lie outside it).
    ///
    /// ```
    /// use footplan_core::scene::Obstacle;
    /// let o = Obstacle::new(1, [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]], 0.1).unwrap();
    /// let c = o.centroid();
    /// assert!((c.x - 1.0).abs() < 1e-12 && (c.y - 0.5).abs() < 1e-12);
    /// ```
    pub fn centroid(&self) -> Point2<f64> {
        let o = self.corners[0];
        let mut a2 = 0.0;
        let mut acc = Vector2::zeros();
        for i in 0..4 {
            let p = self.corners[i] - o;
            let q = self.corners[(i + 1) % 4] - o;
            let w = cross(&p, &q);
            a2 += w;
            acc += (p + q) * w;
        }
        if a2.abs() > 0.0 {
            o + acc / (3.0 * a2)
        } else {
            let sum = self.corners.iter().fold(Vector2::zeros(), |s, c| s + c.coords);
            Point2::from(sum / 4.0)
        }
    }

    /// Axis-aligned bounding box `(min corner, max corner)`.
    ///
    /// ```
    /// use footplan_core::scene::Obstacle;
    /// let o = Obstacle::new(1, [[0.0, 0.0], [2.0, 1.0], [0.0, 2.0], [0.5, 1.0]], 0.1).unwrap();
    /// let (lo, hi) = o.aabb();
    /// assert_eq!((lo.x, lo.y, hi.x, hi.y), (0.0, 0.0, 2.0, 2.0));
    /// ```
    pub fn aabb(&self) -> (Point2<f64>, Point2<f64>) {
        points_aabb(&self.corners)
    }
}

fn points_aabb(pts: &[Point2<f64>]) -> (Point2<f64>, Point2<f64>) {
    let mut lo = Point2::new(f64::INFINITY, f64::INFINITY);
    let mut hi = Point2::new(f64::NEG_INFINITY, f64::NEG_INFINITY);
    for p in pts {
        lo.x = lo.x.min(p.x);
        lo.y = lo.y.min(p.y);
        hi.x = hi.x.max(p.x);
        hi.y = hi.y.max(p.y);
    }
    (lo, hi)
}

/// Shoelace formula, relative to the first corner for precision.
fn signed_area(c: &[Point2<f64>; 4]) -> f64 {
    let o = c[0];
    let mut s = 0.0;
    for i in 0..4 {
        s += cross(&(c[i] - o), &(c[(i + 1) % 4] - o));
    }
    s / 2.0
}

/// Index of the corner whose turn is against the outline's winding, if any.
fn reflex_corner(c: &[Point2<f64>; 4]) -> Option<usize> {
    let s = signed_area(c).signum();
    (0..4).find(|&i| {
        let a = c[i] - c[(i + 3) % 4];
        let b = c[(i + 1) % 4] - c[i];
        cross(&a, &b) * s < 0.0
    })
}

fn orient(a: &Point2<f64>, b: &Point2<f64>, c: &Point2<f64>) -> f64 {
    cross(&(b - a), &(c - a))
}

fn triangle_contains(t: &[Point2<f64>; 3], p: &Point2<f64>) -> bool {
    let d = [orient(&t[0], &t[1], p), orient(&t[1], &t[2], p), orient(&t[2], &t[0], p)];
    let neg = d.iter().any(|&v| v < 0.0);
    let pos = d.iter().any(|&v| v > 0.0);
    !(neg && pos)
}

fn on_segment(a: &Point2<f64>, b: &Point2<f64>, p: &Point2<f64>) -> bool {
    p.x >= a.x.min(b.x) && p.x <= a.x.max(b.x) && p.y >= a.y.min(b.y) && p.y <= a.y.max(b.y)
}

/// Closed segments `ab` and `cd` share at least one point.
fn segments_intersect(a: &Point2<f64>, b: &Point2<f64>, c: &Point2<f64>, d: &Point2<f64>) -> bool {
    let d1 = orient(c, d, a);
    let d2 = orient(c, d, b);
    let d3 = orient(a, b, c);
    let d4 = orient(a, b, d);
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0)) {
        return true;
    }
    (d1 == 0.0 && on_segment(c, d, a))
        || (d2 == 0.0 && on_segment(c, d, b))
        || (d3 == 0.0 && on_segment(a, b, c))
        || (d4 == 0.0 && on_segment(a, b, d))
}

/// A coordinate or angle: finite, |v| <= MAX_COORDINATE.
pub(crate) fn check_coordinate(v: f64) -> Result<f64, String> {
    if !v.is_finite() {
        Err(format!("must be a finite number, got {v}"))
    } else if v.abs() > MAX_COORDINATE {
        // In scientific notation: 1e308 printed in full is 309 digits.
        Err(format!("absurdly large value {v:e} (limit |value| <= {MAX_COORDINATE:e})"))
    } else {
        Ok(v)
    }
}

pub(crate) fn check_height(h: f64) -> Result<f64, String> {
    if !h.is_finite() {
        Err(format!("must be a finite number, got {h}"))
    } else if h <= 0.0 {
        Err(format!("must be > 0, got {h}"))
    } else if h > MAX_HEIGHT {
        Err(format!("absurdly large height {h:e} (limit {MAX_HEIGHT:e} m)"))
    } else {
        Ok(h)
    }
}

/// Validates a finite outline; returns it counter-clockwise, or a message (without path).
pub(crate) fn check_outline(c: &[Point2<f64>; 4]) -> Result<[Point2<f64>; 4], String> {
    for i in 0..4 {
        for j in (i + 1)..4 {
            if (c[i] - c[j]).norm() <= MIN_CORNER_DISTANCE {
                return Err(format!("degenerate outline: corners {i} and {j} coincide"));
            }
        }
    }
    for i in 0..4 {
        let a = c[i] - c[(i + 3) % 4];
        let b = c[(i + 1) % 4] - c[i];
        if cross(&a, &b).abs() <= MIN_CORNER_SINE * a.norm() * b.norm() {
            return Err(format!("degenerate outline: corner {i} is collinear with its neighbours"));
        }
    }
    if segments_intersect(&c[0], &c[1], &c[2], &c[3]) {
        return Err("self-intersecting outline: edges 0-1 and 2-3 cross".to_string());
    }
    if segments_intersect(&c[1], &c[2], &c[3], &c[0]) {
        return Err("self-intersecting outline: edges 1-2 and 3-0 cross".to_string());
    }
    let area = signed_area(c);
    if area.is_nan() || area.abs() <= 0.0 {
        return Err("degenerate outline: zero area".to_string());
    }
    if area > 0.0 { Ok(*c) } else { Ok([c[0], c[3], c[2], c[1]]) }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sq() -> [[f64; 2]; 4] {
        [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]
    }

    #[test]
    fn clockwise_is_reversed_keeping_first_corner() {
        let o = Obstacle::new(1, [[0.0, 0.0], [0.0, 1.0], [1.0, 1.0], [1.0, 0.0]], 0.1).unwrap();
        assert!(o.signed_area() > 0.0);
        assert_eq!(o.corners[0], Point2::new(0.0, 0.0));
        assert_eq!(o.corners[1], Point2::new(1.0, 0.0));
    }

    #[test]
    fn ccw_is_kept() {
        let o = Obstacle::new(1, sq(), 0.1).unwrap();
        assert_eq!(o.corners[2], Point2::new(1.0, 1.0));
    }

    #[test]
    fn degenerate_outlines_rejected() {
        let rep = [[0.0, 0.0], [1.0, 0.0], [1.0, 0.0], [0.0, 1.0]];
        assert!(Obstacle::new(1, rep, 0.1).unwrap_err().to_string().contains("coincide"));
        let col = [[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [0.0, 1.0]];
        assert!(Obstacle::new(1, col, 0.1).unwrap_err().to_string().contains("collinear"));
        let line = [[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [3.0, 0.0]];
        assert!(Obstacle::new(1, line, 0.1).is_err());
        let spike = [[0.0, 0.0], [2.0, 0.0], [1.0, 0.0], [0.0, 1.0]];
        assert!(Obstacle::new(1, spike, 0.1).is_err());
        let bow = [[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]];
        assert!(Obstacle::new(1, bow, 0.1).unwrap_err().to_string().contains("self-intersecting"));
        let bow2 = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]];
        assert!(Obstacle::new(1, bow2, 0.1).unwrap_err().to_string().contains("self-intersecting"));
        // Corner 3 touching edge 0-1: not simple.
        let touch = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [1.0, 0.0]];
        assert!(Obstacle::new(1, touch, 0.1).is_err());
    }

    #[test]
    fn nonconvex_triangles_cover_outline() {
        let dart = Obstacle::new(1, [[0.0, 0.0], [2.0, 1.0], [0.0, 2.0], [0.5, 1.0]], 0.1).unwrap();
        assert!(!dart.is_convex());
        let [a, b] = dart.triangles();
        let ta = orient(&a[0], &a[1], &a[2]).abs() / 2.0;
        let tb = orient(&b[0], &b[1], &b[2]).abs() / 2.0;
        assert!((ta + tb - dart.area()).abs() < 1e-12);
    }

    #[test]
    fn classification_boundaries() {
        let p = WalkingParams::example();
        let at = |h: f64| Obstacle::new(1, sq(), h).unwrap().classify(&p);
        assert_eq!(at(p.step_over_height), ObstacleType::StepOver);
        assert_eq!(at(p.step_over_height * (1.0 + 1e-12)), ObstacleType::Low);
        assert_eq!(at(p.arm_height * (1.0 - 1e-12)), ObstacleType::Low);
        assert_eq!(at(p.arm_height), ObstacleType::Tall);
    }

    #[test]
    fn height_and_id_rules() {
        assert!(Obstacle::new(0, sq(), 0.1).unwrap_err().to_string().contains("id"));
        assert!(Obstacle::new(1, sq(), -0.1).is_err());
        assert!(Obstacle::new(1, sq(), f64::NAN).is_err());
        assert!(Obstacle::new(1, sq(), 1001.0).is_err());
        assert!(Obstacle::new(1, sq(), 1000.0).is_ok());
        let far = [[0.0, 0.0], [2e6, 0.0], [1.0, 1.0], [0.0, 1.0]];
        assert!(Obstacle::new(1, far, 0.1).unwrap_err().to_string().contains("corners[1][0]"));
    }

    #[test]
    fn touching_sole_does_not_overlap() {
        let o = Obstacle::new(1, sq(), 0.1).unwrap();
        let touching = [Point2::new(1.0, 0.0), Point2::new(2.0, 0.0), Point2::new(2.0, 1.0), Point2::new(1.0, 1.0)];
        assert!(!o.overlaps_polygon(&touching));
        let inside = [Point2::new(0.2, 0.2), Point2::new(0.3, 0.2), Point2::new(0.3, 0.3)];
        assert!(o.overlaps_polygon(&inside));
    }
}
