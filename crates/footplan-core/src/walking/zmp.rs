//! Support polygons and the ZMP reference: on one foot the reference sits at the support
//! sole's centre (or rolls from heel side to toe side, [`reference_heel_to_toe`]); on both it moves (in the initial double support only in its second half),
//! by a quintic blend, along the segment from the previous
//! support centre to the next — a segment inside the convex hull of the two soles.

use nalgebra::Point2;

use super::smoothstep5;
use super::timing::{Phase, PhaseKind, TimedPlan, idx};
use crate::geometry::Foot;
use crate::robot::support_polygon;

/// The support polygon of a phase (counter-clockwise): the support sole on one foot, the
/// convex hull of both soles on two.
///
/// ```
/// # let plan = footplan_core::walking::timing::example_plan();
/// let t = footplan_core::walking::TimedPlan::from_plan(&plan, &Default::default()).unwrap();
/// let hull = footplan_core::walking::zmp::phase_polygon(&t.phases[0], 0.18, 0.1);
/// let sole = footplan_core::walking::zmp::phase_polygon(&t.phases[1], 0.18, 0.1);
/// assert!(hull.len() >= 4 && sole.len() == 4);
/// ```
pub fn phase_polygon(phase: &Phase, length: f64, width: f64) -> Vec<Point2<f64>> {
    match (phase.kind, phase.support) {
        (PhaseKind::Single, Some(f)) => support_polygon(&[phase.sole(f)], length, width),
        _ => support_polygon(&[phase.left, phase.right], length, width),
    }
}

/// Signed distance from `p` to the boundary of the convex counter-clockwise polygon `poly`:
/// positive inside, negative outside (for outside points, the largest violated edge distance,
/// a lower bound of the true distance).
///
/// ```
/// use nalgebra::Point2;
/// use footplan_core::walking::zmp::signed_margin;
/// let sq = [Point2::new(0.0, 0.0), Point2::new(1.0, 0.0), Point2::new(1.0, 1.0), Point2::new(0.0, 1.0)];
/// assert!((signed_margin(&Point2::new(0.25, 0.5), &sq) - 0.25).abs() < 1e-12);
/// assert!(signed_margin(&Point2::new(1.5, 0.5), &sq) < 0.0);
/// ```
pub fn signed_margin(p: &Point2<f64>, poly: &[Point2<f64>]) -> f64 {
    let n = poly.len();
    if n < 3 {
        return f64::NEG_INFINITY;
    }
    let mut m = f64::INFINITY;
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        let e = b - a;
        let len = e.norm();
        if len <= 0.0 {
            continue;
        }
        m = m.min((e.x * (p.y - a.y) - e.y * (p.x - a.x)) / len);
    }
    m
}

/// The support sole's centre moved `shift` along its heading (negative: towards the heel).
fn on_sole(ph: &Phase, f: Foot, shift: f64) -> Point2<f64> {
    let s = ph.sole(f);
    Point2::new(s.x + shift * s.theta.cos(), s.y + shift * s.theta.sin())
}

fn midpoint(a: &crate::geometry::Pose2, b: &crate::geometry::Pose2) -> Point2<f64> {
    Point2::new(0.5 * (a.x + b.x), 0.5 * (a.y + b.y))
}

/// Where the ZMP is at the end of phase `k`: the toe side of a single support's sole, the heel
/// side of the next support sole after a double support, midway between the final soles.
fn end_of(timed: &TimedPlan, k: usize, shift: f64) -> Point2<f64> {
    let ph = &timed.phases[k];
    match (ph.kind, ph.support) {
        (PhaseKind::Single, Some(f)) => on_sole(ph, f, shift),
        (_, Some(f)) => on_sole(ph, f, -shift),
        (_, None) => midpoint(&timed.last[idx(Foot::Left)], &timed.last[idx(Foot::Right)]),
    }
}

/// The ZMP reference at time `t` in phase `k` with the sole centres (see the module docs);
/// [`reference_heel_to_toe`] with no shift.
///
/// ```
/// use footplan_core::walking::{TimedPlan, zmp::reference};
/// let t = TimedPlan::from_plan(&footplan_core::walking::timing::example_plan(), &Default::default()).unwrap();
/// let p0 = reference(&t, 0, 0.0);
/// assert!(p0.y.abs() < 1e-12); // midway between the feet at the start
/// let p1 = reference(&t, 1, t.phases[1].t0);
/// assert_eq!(p1.y, t.phases[1].left.y); // on the left foot while the right swings
/// ```
pub fn reference(timed: &TimedPlan, k: usize, t: f64) -> Point2<f64> {
    reference_heel_to_toe(timed, k, t, 0.0)
}

/// The ZMP reference at time `t` in phase `k`, rolling on each single support from `shift`
/// behind the sole centre to `shift` ahead of it (heel to toe), and blended between those
/// points in double support.
///
/// ```
/// use footplan_core::walking::{TimedPlan, zmp::reference_heel_to_toe};
/// let t = TimedPlan::from_plan(&footplan_core::walking::timing::example_plan(), &Default::default()).unwrap();
/// let ph = t.phases[1];
/// let a = reference_heel_to_toe(&t, 1, ph.t0, 0.03);
/// let b = reference_heel_to_toe(&t, 1, ph.t1, 0.03);
/// assert!((a.x - (ph.left.x - 0.03)).abs() < 1e-12 && (b.x - (ph.left.x + 0.03)).abs() < 1e-12);
/// ```
pub fn reference_heel_to_toe(timed: &TimedPlan, k: usize, t: f64, shift: f64) -> Point2<f64> {
    let ph = &timed.phases[k];
    let d = ph.t1 - ph.t0;
    if ph.kind == PhaseKind::Single {
        let Some(f) = ph.support else { return end_of(timed, k, shift) };
        let u = smoothstep5((t - ph.t0) / d);
        return on_sole(ph, f, shift * (2.0 * u - 1.0));
    }
    let end = end_of(timed, k, shift);
    let start = if k == 0 { midpoint(&timed.initial[0], &timed.initial[1]) } else { end_of(timed, k - 1, shift) };
    // The first transfer waits half the initial double support: the preview controller
    // starts from rest and would otherwise jerk the ZMP at t = 0 towards a transfer it sees
    // coming too soon.
    let s = if k == 0 { smoothstep5((t - ph.t0 - 0.5 * d) / (0.5 * d)) } else { smoothstep5((t - ph.t0) / d) };
    start + (end - start) * s
}
