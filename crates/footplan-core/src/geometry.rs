//! Small planar geometry shared by every module: poses on the floor, feet, angle helpers.
//!
//! Conventions (ROS REP-103): metres and radians, x and y on the floor, z up, angles
//! counter-clockwise from +x.

use nalgebra::{Point2, Vector2};
use serde::{Deserialize, Serialize};

/// A planar pose: position on the floor and heading.
///
/// ```
/// use footplan_core::geometry::Pose2;
/// let p = Pose2::new(1.0, 0.0, std::f64::consts::FRAC_PI_2);
/// let q = p.compose(&Pose2::new(1.0, 0.0, 0.0));
/// assert!((q.x - 1.0).abs() < 1e-12 && (q.y - 1.0).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct Pose2 {
    /// x in metres.
    pub x: f64,
    /// y in metres.
    pub y: f64,
    /// Heading in radians, counter-clockwise from +x.
    pub theta: f64,
}

impl Pose2 {
    /// A pose from its components.
    ///
    /// ```
    /// let p = footplan_core::geometry::Pose2::new(0.5, -0.2, 0.1);
    /// assert_eq!(p.theta, 0.1);
    /// ```
    pub const fn new(x: f64, y: f64, theta: f64) -> Self {
        Self { x, y, theta }
    }

    /// The position as a point.
    ///
    /// ```
    /// let p = footplan_core::geometry::Pose2::new(0.5, -0.2, 0.1);
    /// assert_eq!(p.position().y, -0.2);
    /// ```
    pub fn position(&self) -> Point2<f64> {
        Point2::new(self.x, self.y)
    }

    /// Unit vector along the heading.
    ///
    /// ```
    /// let p = footplan_core::geometry::Pose2::new(0.0, 0.0, 0.0);
    /// assert_eq!(p.forward().x, 1.0);
    /// ```
    pub fn forward(&self) -> Vector2<f64> {
        let (s, c) = sin_cos(self.theta);
        Vector2::new(c, s)
    }

    /// Unit vector pointing to the left of the heading.
    ///
    /// ```
    /// let p = footplan_core::geometry::Pose2::new(0.0, 0.0, 0.0);
    /// assert_eq!(p.left().y, 1.0);
    /// ```
    pub fn left(&self) -> Vector2<f64> {
        let (s, c) = sin_cos(self.theta);
        Vector2::new(-s, c)
    }

    /// `self ∘ other`: `other` expressed in this pose's frame, mapped to the world.
    ///
    /// ```
    /// use footplan_core::geometry::Pose2;
    /// let a = Pose2::new(1.0, 2.0, 0.3);
    /// let b = a.compose(&a.inverse());
    /// assert!(b.x.abs() < 1e-12 && b.y.abs() < 1e-12 && b.theta.abs() < 1e-12);
    /// ```
    pub fn compose(&self, other: &Pose2) -> Pose2 {
        self.compose_turned(sin_cos(self.theta), other)
    }

    /// [`Pose2::compose`] with this pose's `theta.sin_cos()` given: a caller composing many
    /// poses onto one (the A*'s successors of a state) turns by it once.
    pub(crate) fn compose_turned(&self, sc: (f64, f64), other: &Pose2) -> Pose2 {
        let p = rotate(sc, other.x, other.y);
        Pose2::new(self.x + p.x, self.y + p.y, wrap_angle(self.theta + other.theta))
    }

    /// The inverse transform.
    ///
    /// ```
    /// use footplan_core::geometry::Pose2;
    /// let a = Pose2::new(0.0, 0.0, 0.5);
    /// assert!((a.inverse().theta + 0.5).abs() < 1e-12);
    /// ```
    pub fn inverse(&self) -> Pose2 {
        let p = rotate(sin_cos(-self.theta), -self.x, -self.y);
        Pose2::new(p.x, p.y, wrap_angle(-self.theta))
    }

    /// `other` expressed in this pose's frame (`self⁻¹ ∘ other`).
    ///
    /// ```
    /// use footplan_core::geometry::Pose2;
    /// let a = Pose2::new(1.0, 1.0, 0.0);
    /// let rel = a.relative(&Pose2::new(1.2, 0.9, 0.1));
    /// assert!((rel.x - 0.2).abs() < 1e-12 && (rel.y + 0.1).abs() < 1e-12);
    /// ```
    pub fn relative(&self, other: &Pose2) -> Pose2 {
        self.inverse().compose(other)
    }

    /// True when every component is finite.
    ///
    /// ```
    /// assert!(!footplan_core::geometry::Pose2::new(f64::NAN, 0.0, 0.0).is_finite());
    /// ```
    pub fn is_finite(&self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.theta.is_finite()
    }
}

/// Which foot.
///
/// ```
/// use footplan_core::geometry::Foot;
/// assert_eq!(Foot::Left.other(), Foot::Right);
/// assert_eq!(Foot::Right.side(), -1.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Foot {
    /// The left foot.
    Left,
    /// The right foot.
    Right,
}

impl Foot {
    /// The other foot.
    ///
    /// ```
    /// assert_eq!(footplan_core::geometry::Foot::Right.other(), footplan_core::geometry::Foot::Left);
    /// ```
    pub fn other(self) -> Foot {
        match self {
            Foot::Left => Foot::Right,
            Foot::Right => Foot::Left,
        }
    }

    /// +1 for the left foot, -1 for the right: the sign of its lateral offset from the body.
    ///
    /// ```
    /// assert_eq!(footplan_core::geometry::Foot::Left.side(), 1.0);
    /// ```
    pub fn side(self) -> f64 {
        match self {
            Foot::Left => 1.0,
            Foot::Right => -1.0,
        }
    }

    /// Lower-case name, as used in JSON and on the command line.
    ///
    /// ```
    /// assert_eq!(footplan_core::geometry::Foot::Left.name(), "left");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Foot::Left => "left",
            Foot::Right => "right",
        }
    }
}

/// Wraps an angle to (-π, π].
///
/// ```
/// use footplan_core::geometry::wrap_angle;
/// assert!((wrap_angle(3.0 * std::f64::consts::PI) - std::f64::consts::PI).abs() < 1e-12);
/// ```
pub fn wrap_angle(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    // `a.rem_euclid(TAU)` without the remainder call where the remainder is `a` itself (it is
    // exact): the same bits, a fifth of the time.
    let m = if a.abs() < TAU { a } else { a % TAU };
    let mut r = if m < 0.0 { m + TAU } else { m };
    if r > PI {
        r -= TAU;
    }
    r
}

/// `theta.sin_cos()`, remembered per thread for the last headings seen (the same bits every
/// time): a plan's poses share few headings — a walk's steps all face one way — and the
/// legality rule, the sweeps and the frames ask for the same ones again and again.
pub(crate) fn sin_cos(theta: f64) -> (f64, f64) {
    use std::cell::Cell;
    const SLOTS: usize = 256;
    thread_local! {
        // Each slot: the heading's bits, its sine and cosine (0.0 holds its own values).
        static MEMO: [Cell<(u64, f64, f64)>; SLOTS] = const { [const { Cell::new((0, 0.0, 1.0)) }; SLOTS] };
    }
    let bits = theta.to_bits();
    let slot = ((bits ^ (bits >> 31)).wrapping_mul(0x9e37_79b9_7f4a_7c15) >> 56) as usize % SLOTS;
    MEMO.with(|m| {
        let (k, s, c) = m[slot].get();
        if k == bits {
            return (s, c);
        }
        let (s, c) = theta.sin_cos();
        m[slot].set((bits, s, c));
        (s, c)
    })
}

/// The vector `(x, y)` turned by the angle whose sine and cosine are `(s, c)`, as
/// `Rotation2::new(theta) * v` computes it.
fn rotate((s, c): (f64, f64), x: f64, y: f64) -> Vector2<f64> {
    Vector2::new(c * x - s * y, s * x + c * y)
}

/// The four corners of a sole rectangle (length along the heading, width across), counter-clockwise.
///
/// ```
/// use footplan_core::geometry::{sole_corners, Pose2};
/// let c = sole_corners(&Pose2::new(0.0, 0.0, 0.0), 0.2, 0.1);
/// assert!((c[0].x - 0.1).abs() < 1e-12 && (c[0].y + 0.05).abs() < 1e-12);
/// ```
pub fn sole_corners(pose: &Pose2, length: f64, width: f64) -> [Point2<f64>; 4] {
    let c = pose.position();
    let (sn, cs) = sin_cos(pose.theta);
    let f = Vector2::new(cs, sn) * (length / 2.0);
    let l = Vector2::new(-sn, cs) * (width / 2.0);
    [c + f - l, c + f + l, c - f + l, c - f - l]
}

/// 2-D cross product (z of the 3-D cross product).
///
/// ```
/// use nalgebra::Vector2;
/// assert_eq!(footplan_core::geometry::cross(&Vector2::new(1.0, 0.0), &Vector2::new(0.0, 1.0)), 1.0);
/// ```
pub fn cross(a: &Vector2<f64>, b: &Vector2<f64>) -> f64 {
    a.x * b.y - a.y * b.x
}

/// True when two convex polygons (corners in boundary order) overlap with positive area
/// beyond `margin` (separating-axis test). Touching polygons do not overlap.
///
/// ```
/// use footplan_core::geometry::{convex_overlap, sole_corners, Pose2};
/// let a = sole_corners(&Pose2::new(0.0, 0.0, 0.0), 0.2, 0.1);
/// let b = sole_corners(&Pose2::new(0.15, 0.0, 0.0), 0.2, 0.1);
/// let c = sole_corners(&Pose2::new(0.0, 0.2, 0.0), 0.2, 0.1);
/// assert!(convex_overlap(&a, &b, 0.0));
/// assert!(!convex_overlap(&a, &c, 0.0));
/// ```
pub fn convex_overlap(a: &[Point2<f64>], b: &[Point2<f64>], margin: f64) -> bool {
    for poly in [a, b] {
        for (p, q) in edges(poly) {
            let e = q - p;
            let len = e.norm();
            if len <= 0.0 {
                continue;
            }
            let axis = Vector2::new(-e.y, e.x) / len;
            let (amin, amax) = project(a, &axis);
            let (bmin, bmax) = project(b, &axis);
            if amax <= bmin + margin || bmax <= amin + margin {
                return false;
            }
        }
    }
    true
}

/// A convex quadrilateral prepared for many overlap tests: its edge normals (not normalised:
/// the test compares extents along each, which scaling leaves in order) and its own extent
/// along each, its half of every separating-axis test done once.
///
/// ```
/// use footplan_core::geometry::{ConvexQuad, sole_corners, Pose2};
/// let q = ConvexQuad::new(&sole_corners(&Pose2::new(0.0, 0.0, 0.3), 0.4, 0.2));
/// assert!(q.overlaps(&sole_corners(&Pose2::new(0.3, 0.0, 0.0), 0.4, 0.2)));
/// assert!(!q.overlaps(&sole_corners(&Pose2::new(0.0, 0.5, 0.0), 0.4, 0.2)));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConvexQuad {
    corners: [Point2<f64>; 4],
    normals: [Vector2<f64>; 4],
    lo: [f64; 4],
    hi: [f64; 4],
}

impl ConvexQuad {
    /// Prepares `corners`, a convex outline in boundary order (either sense).
    ///
    /// ```
    /// use footplan_core::geometry::ConvexQuad;
    /// use nalgebra::Point2;
    /// let sq = [Point2::new(0.0, 0.0), Point2::new(1.0, 0.0), Point2::new(1.0, 1.0), Point2::new(0.0, 1.0)];
    /// assert!(ConvexQuad::new(&sq).overlaps(&[Point2::new(0.5, 0.5), Point2::new(2.0, 0.5), Point2::new(2.0, 2.0)]));
    /// ```
    pub fn new(corners: &[Point2<f64>; 4]) -> ConvexQuad {
        let mut q = ConvexQuad { corners: *corners, normals: [Vector2::zeros(); 4], lo: [0.0; 4], hi: [0.0; 4] };
        for k in 0..4 {
            let e = corners[(k + 1) % 4] - corners[k];
            q.normals[k] = Vector2::new(-e.y, e.x);
            (q.lo[k], q.hi[k]) = project(corners, &q.normals[k]);
        }
        q
    }

    /// True when the quadrilateral and the convex polygon `poly` (corners in boundary order)
    /// overlap with positive area: [`convex_overlap`] with no margin, the quadrilateral's axes
    /// taken as prepared. Touching does not count; fewer than three corners never overlap.
    ///
    /// ```
    /// use footplan_core::geometry::ConvexQuad;
    /// use nalgebra::Point2;
    /// let sq = |x: f64| [Point2::new(x, 0.0), Point2::new(x + 1.0, 0.0), Point2::new(x + 1.0, 1.0), Point2::new(x, 1.0)];
    /// assert!(!ConvexQuad::new(&sq(0.0)).overlaps(&sq(1.0))); // sharing an edge
    /// assert!(ConvexQuad::new(&sq(0.0)).overlaps(&sq(0.999)));
    /// ```
    pub fn overlaps(&self, poly: &[Point2<f64>]) -> bool {
        if poly.len() < 3 {
            return false;
        }
        for k in 0..4 {
            let (lo, hi) = project(poly, &self.normals[k]);
            if hi <= self.lo[k] || self.hi[k] <= lo {
                return false;
            }
        }
        for (p, q) in edges(poly) {
            let e = q - p;
            if e.x == 0.0 && e.y == 0.0 {
                continue;
            }
            let axis = Vector2::new(-e.y, e.x);
            let (alo, ahi) = project(&self.corners, &axis);
            let (blo, bhi) = project(poly, &axis);
            if ahi <= blo || bhi <= alo {
                return false;
            }
        }
        true
    }
}

fn project(poly: &[Point2<f64>], axis: &Vector2<f64>) -> (f64, f64) {
    poly.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
        let d = p.coords.dot(axis);
        (lo.min(d), hi.max(d))
    })
}

/// The edges of a closed polygon given by its corners in boundary order: `(corner i, corner
/// i + 1)`, the last back to the first.
///
/// ```
/// use footplan_core::geometry::edges;
/// use nalgebra::Point2;
/// let tri = [Point2::new(0.0, 0.0), Point2::new(1.0, 0.0), Point2::new(0.0, 1.0)];
/// let e: Vec<_> = edges(&tri).collect();
/// assert_eq!(e.len(), 3);
/// assert_eq!(e[2], (tri[2], tri[0]));
/// ```
pub fn edges(poly: &[Point2<f64>]) -> impl Iterator<Item = (Point2<f64>, Point2<f64>)> + '_ {
    poly.iter().zip(poly.iter().cycle().skip(1)).map(|(a, b)| (*a, *b))
}

/// The two sole poses `(left, right)` of the parallel normal stance around the body pose
/// `mid`: each sole centre `stance_width / 2` to the left (right) of it, both heading
/// `mid.theta`.
///
/// ```
/// use footplan_core::geometry::{soles_beside, Pose2};
/// let (l, r) = soles_beside(&Pose2::new(0.0, 0.0, 0.0), 0.2);
/// assert!((l.y - 0.1).abs() < 1e-12 && (r.y + 0.1).abs() < 1e-12);
/// ```
pub fn soles_beside(mid: &Pose2, stance_width: f64) -> (Pose2, Pose2) {
    let off = mid.left() * (stance_width / 2.0);
    (Pose2::new(mid.x + off.x, mid.y + off.y, mid.theta), Pose2::new(mid.x - off.x, mid.y - off.y, mid.theta))
}

/// Body pose of two soles: their midpoint and mean heading (the shorter way round).
///
/// ```
/// use footplan_core::geometry::{soles_body, Pose2};
/// let b = soles_body(&Pose2::new(0.0, 0.08, 0.2), &Pose2::new(0.0, -0.08, 0.0));
/// assert!((b.theta - 0.1).abs() < 1e-12 && b.y.abs() < 1e-12);
/// ```
pub fn soles_body(left: &Pose2, right: &Pose2) -> Pose2 {
    let d = wrap_angle(left.theta - right.theta);
    Pose2::new((left.x + right.x) / 2.0, (left.y + right.y) / 2.0, wrap_angle(right.theta + d / 2.0))
}

/// Convex hull of `pts` by the monotone chain: sorts `pts` in place, writes the hull into
/// `out` counter-clockwise from the lowest (x, y) point, dropping every point where the
/// boundary turns by no more than `tol` (collinear points), and returns the vertex count.
/// `out` needs room for `2 * pts.len()` points; with fewer than three points the sorted
/// points are copied as they are. The one hull of the crate: the swept soles of a step, the
/// support polygon, an obstacle's outline.
///
/// ```
/// use footplan_core::geometry::convex_hull_into;
/// use nalgebra::Point2;
/// let mut pts = [Point2::new(0.0, 0.0), Point2::new(1.0, 0.0), Point2::new(0.5, 0.2), Point2::new(0.5, 1.0)];
/// let mut out = [Point2::origin(); 8];
/// let n = convex_hull_into(&mut pts, &mut out, 0.0);
/// assert_eq!(n, 3);
/// assert_eq!(out[0], Point2::new(0.0, 0.0));
/// ```
pub fn convex_hull_into(pts: &mut [Point2<f64>], out: &mut [Point2<f64>], tol: f64) -> usize {
    pts.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    let n = pts.len();
    if n < 3 {
        out[..n].copy_from_slice(pts);
        return n;
    }
    let turn = |o: &Point2<f64>, a: &Point2<f64>, b: &Point2<f64>| cross(&(a - o), &(b - o));
    let mut len = 0;
    for pass in 0..2 {
        let start = len;
        for k in 0..n {
            let p = if pass == 0 { pts[k] } else { pts[n - 1 - k] };
            while len >= start + 2 && turn(&out[len - 2], &out[len - 1], &p) <= tol {
                len -= 1;
            }
            out[len] = p;
            len += 1;
        }
        len -= 1;
    }
    len
}

/// Heading of the direction from `from` to `to`.
///
/// ```
/// use nalgebra::Point2;
/// let b = footplan_core::geometry::bearing(&Point2::new(0.0, 0.0), &Point2::new(0.0, 1.0));
/// assert!((b - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
/// ```
pub fn bearing(from: &Point2<f64>, to: &Point2<f64>) -> f64 {
    let d = to - from;
    d.y.atan2(d.x)
}

/// Where the line from `from` touches the circle of radius `rho` around `v`, passing it on the
/// right (`sign` = -1) or left (+1). From inside the circle: `v` pushed out by `rho`
/// perpendicular to `dir`.
///
/// ```
/// use footplan_core::geometry::tangent_point;
/// use nalgebra::{Point2, Vector2};
/// let q = tangent_point(&Point2::new(0.0, 0.0), &Point2::new(2.0, 0.0), 0.5, 1.0, &Vector2::new(1.0, 0.0));
/// assert!(((q - Point2::new(2.0, 0.0)).norm() - 0.5).abs() < 1e-12 && q.y > 0.0);
/// ```
pub fn tangent_point(from: &Point2<f64>, v: &Point2<f64>, rho: f64, sign: f64, dir: &Vector2<f64>) -> Point2<f64> {
    let d = v - from;
    let dist = d.norm();
    if dist <= rho * 1.0001 {
        let u = if dir.norm() > 1e-12 { dir.normalize() } else { Vector2::new(1.0, 0.0) };
        return v + Vector2::new(-u.y, u.x) * (sign * rho);
    }
    let a = sign * (rho / dist).asin();
    let (sa, ca) = a.sin_cos();
    let u = d / dist;
    let dir = Vector2::new(ca * u.x - sa * u.y, sa * u.x + ca * u.y);
    from + dir * (dist * dist - rho * rho).sqrt()
}

/// Distance between segment `a`–`b` and a quadrilateral outline (0 when they cross or the
/// segment is inside).
///
/// ```
/// use footplan_core::geometry::{segment_outline_distance, sole_corners, Pose2};
/// use nalgebra::Point2;
/// let quad = sole_corners(&Pose2::new(0.0, 0.0, 0.0), 2.0, 2.0);
/// let d = segment_outline_distance(&Point2::new(-3.0, 2.0), &Point2::new(3.0, 2.0), &quad);
/// assert!((d - 1.0).abs() < 1e-12);
/// ```
pub fn segment_outline_distance(a: &Point2<f64>, b: &Point2<f64>, c: &[Point2<f64>; 4]) -> f64 {
    let mut best = distance_to_outline(a, c).min(distance_to_outline(b, c));
    for (p, q) in edges(c) {
        let d1 = cross(&(b - a), &(p - a));
        let d2 = cross(&(b - a), &(q - a));
        let d3 = cross(&(q - p), &(a - p));
        let d4 = cross(&(q - p), &(b - p));
        if d1 * d2 < 0.0 && d3 * d4 < 0.0 {
            return 0.0;
        }
        for (pt, s0, s1) in [(p, a, b), (q, a, b)] {
            let ab = s1 - s0;
            let len2 = ab.norm_squared();
            let t = if len2 > 0.0 { ((pt - s0).dot(&ab) / len2).clamp(0.0, 1.0) } else { 0.0 };
            best = best.min((pt - (s0 + ab * t)).norm());
        }
    }
    best
}

/// Distance from `q` to a quadrilateral outline (0 inside).
///
/// ```
/// use footplan_core::geometry::{distance_to_outline, sole_corners, Pose2};
/// use nalgebra::Point2;
/// let quad = sole_corners(&Pose2::new(0.0, 0.0, 0.0), 2.0, 2.0);
/// assert_eq!(distance_to_outline(&Point2::new(0.5, 0.0), &quad), 0.0);
/// assert!((distance_to_outline(&Point2::new(3.0, 0.0), &quad) - 2.0).abs() < 1e-12);
/// ```
pub fn distance_to_outline(q: &Point2<f64>, c: &[Point2<f64>; 4]) -> f64 {
    let mut inside = false;
    let mut best = f64::INFINITY;
    for (a, b) in edges(c) {
        let ab = b - a;
        let t = ((q - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0);
        best = best.min((q - (a + ab * t)).norm());
        if (a.y > q.y) != (b.y > q.y) && q.x < a.x + (q.y - a.y) / (b.y - a.y) * (b.x - a.x) {
            inside = !inside;
        }
    }
    if inside { 0.0 } else { best }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// The reference the fast path must match bit for bit.
    fn wrap_by_remainder(a: f64) -> f64 {
        use std::f64::consts::PI;
        let mut r = a.rem_euclid(2.0 * PI);
        if r > PI {
            r -= 2.0 * PI;
        }
        r
    }

    #[test]
    fn wrap_angle_matches_the_remainder_at_its_edges() {
        use std::f64::consts::{PI, TAU};
        let edges = [0.0, -0.0, PI, -PI, TAU, -TAU, 3.0 * PI, -3.0 * PI, 1e-300, -1e-300, 1e9, -1e9];
        for a in edges
            .into_iter()
            .flat_map(|a| [a, f64::from_bits(a.to_bits() + 1), f64::from_bits(a.to_bits().saturating_sub(1))])
        {
            assert_eq!(wrap_angle(a).to_bits(), wrap_by_remainder(a).to_bits(), "{a:e}");
        }
        for a in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert!(wrap_angle(a).is_nan() && wrap_by_remainder(a).is_nan());
        }
        // Every heading a search composes lies within two turns: a dense sweep of them.
        for k in 0..200_000 {
            let a = (k as f64 / 200_000.0 - 0.5) * 4.0 * TAU + 1e-7 * (k % 7) as f64;
            assert_eq!(wrap_angle(a).to_bits(), wrap_by_remainder(a).to_bits(), "{a:e}");
        }
    }

    #[test]
    fn remembered_sines_are_the_computed_ones() {
        // More headings than slots, asked twice in two orders: every answer, hit or miss,
        // carries the bits `sin_cos` computes.
        let headings: Vec<f64> = (0..2_000).map(|k| (k as f64 * 0.737).sin() * 7.0).collect();
        for round in 0..2 {
            for (i, &t) in headings.iter().enumerate() {
                let t = if round == 0 { t } else { headings[headings.len() - 1 - i] };
                let (s, c) = sin_cos(t);
                let (s0, c0) = t.sin_cos();
                assert_eq!((s.to_bits(), c.to_bits()), (s0.to_bits(), c0.to_bits()), "{t}");
            }
        }
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        assert!(sin_cos(f64::NAN).0.is_nan());
    }

    proptest! {
        #[test]
        fn wrap_angle_is_the_remainder(a in prop::num::f64::ANY) {
            let (got, want) = (wrap_angle(a), wrap_by_remainder(a));
            prop_assert!(got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan()), "{a:e}: {got} vs {want}");
        }

        /// The prepared quadrilateral answers as the separating-axis test does wherever the
        /// two are not within rounding of touching (random rectangles and sweeps of soles).
        #[test]
        fn a_prepared_quad_overlaps_as_the_axis_test_does(
            q in (-1.0..1.0f64, -1.0..1.0f64, -4.0..4.0f64, 0.02..1.0f64, 0.02..1.0f64),
            a in (-1.5..1.5f64, -1.5..1.5f64, -4.0..4.0f64),
            b in (-1.5..1.5f64, -1.5..1.5f64, -4.0..4.0f64),
        ) {
            let quad = sole_corners(&Pose2::new(q.0, q.1, q.2), q.3, q.4);
            let mut pts = [Point2::origin(); 8];
            pts[..4].copy_from_slice(&sole_corners(&Pose2::new(a.0, a.1, a.2), 0.25, 0.12));
            pts[4..].copy_from_slice(&sole_corners(&Pose2::new(b.0, b.1, b.2), 0.25, 0.12));
            let mut hull = [Point2::origin(); 17];
            let n = convex_hull_into(&mut pts, &mut hull, 1e-15);
            let got = ConvexQuad::new(&quad).overlaps(&hull[..n]);
            if convex_overlap(&quad, &hull[..n], 1e-9) {
                prop_assert!(got, "clearly overlapping, called apart");
            }
            if !convex_overlap(&quad, &hull[..n], -1e-9) {
                prop_assert!(!got, "clearly apart, called overlapping");
            }
        }

        #[test]
        fn poses_compose_as_the_rotation_does(x in -50.0..50.0f64, y in -50.0..50.0f64, t in -7.0..7.0f64, u in -3.0..3.0f64, v in -3.0..3.0f64) {
            let r = nalgebra::Rotation2::new(t) * Vector2::new(u, v);
            let p = Pose2::new(x, y, t).compose(&Pose2::new(u, v, 0.0));
            prop_assert_eq!((p.x.to_bits(), p.y.to_bits()), ((x + r.x).to_bits(), (y + r.y).to_bits()));
        }
    }
}
