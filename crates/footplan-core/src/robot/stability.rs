//! Static stability (section 4.1.1): the ZMP is the ground projection of the COG (eq. 1) and
//! the robot is stable if and only if it lies inside the support polygon.

use nalgebra::Point2;

use crate::geometry::{Pose2, cross, sole_corners};

/// The support polygon: convex hull (counter-clockwise) of the corners of the given soles.
/// One sole gives its rectangle (single support), two give the double-support hull.
///
/// ```
/// use footplan_core::{geometry::Pose2, robot::support_polygon};
/// let p = support_polygon(&[Pose2::new(0.0, 0.1, 0.0), Pose2::new(0.0, -0.1, 0.0)], 0.2, 0.1);
/// assert_eq!(p.len(), 4);
/// ```
pub fn support_polygon(soles: &[Pose2], length: f64, width: f64) -> Vec<Point2<f64>> {
    let pts: Vec<Point2<f64>> = soles.iter().flat_map(|s| sole_corners(s, length, width)).collect();
    convex_hull(pts)
}

/// Convex hull (monotone chain), counter-clockwise, without collinear points.
///
/// ```
/// use nalgebra::Point2;
/// let h = footplan_core::robot::convex_hull(vec![Point2::new(0.0, 0.0), Point2::new(1.0, 0.0), Point2::new(0.5, 0.2), Point2::new(0.5, 1.0)]);
/// assert_eq!(h.len(), 3);
/// ```
pub fn convex_hull(mut pts: Vec<Point2<f64>>) -> Vec<Point2<f64>> {
    pts.retain(|p| p.x.is_finite() && p.y.is_finite());
    pts.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    pts.dedup();
    let mut hull = vec![Point2::origin(); 2 * pts.len()];
    let n = crate::geometry::convex_hull_into(&mut pts, &mut hull, 0.0);
    hull.truncate(n);
    hull
}

/// True when `zmp` lies inside (or on the boundary, within `1e-9` m) the convex polygon given
/// counter-clockwise, e.g. from [`support_polygon`].
///
/// ```
/// use footplan_core::{geometry::Pose2, robot::{is_statically_stable, support_polygon}};
/// let p = support_polygon(&[Pose2::new(0.0, 0.0, 0.0)], 0.2, 0.1);
/// assert!(is_statically_stable(&nalgebra::Point2::new(0.09, 0.0), &p));
/// assert!(!is_statically_stable(&nalgebra::Point2::new(0.11, 0.0), &p));
/// ```
pub fn is_statically_stable(zmp: &Point2<f64>, polygon: &[Point2<f64>]) -> bool {
    const TOL: f64 = 1e-9;
    let n = polygon.len();
    if n < 3 || !(zmp.x.is_finite() && zmp.y.is_finite()) {
        return false;
    }
    (0..n).all(|i| {
        let a = polygon[i];
        let e = polygon[(i + 1) % n] - a;
        let len = e.norm();
        len == 0.0 || cross(&e, &(zmp - a)) / len >= -TOL
    })
}
