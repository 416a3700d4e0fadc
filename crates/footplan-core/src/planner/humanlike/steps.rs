//! Step generation (section 4.2): turning about a foot along the tangent to the goal circle,
//! split turns, extended (on-walk) turning, straight walking with a shortened last step, and
//! the in-place turn that ends a plan facing the goal heading.
//!
//! Everything here writes into a caller-owned `Vec<Footstep>` so the search never allocates
//! per node. (Over 400 lines with its unit tests, ~150 of them.)

use nalgebra::{Point2, Vector2};

use crate::footstep::{Footstep, Stance, StepKind};
use crate::geometry::{Foot, Pose2, wrap_angle};
use crate::robot::WalkingParams;

/// Why a segment cannot be generated at all (not an obstacle: geometry or the robot's limits).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum SegmentFail {
    /// The target is inside the turning circle of both feet.
    TargetTooClose,
    /// The final in-place turn would drift off the goal.
    GoalDrift,
    /// This turning technique does not apply here.
    NotApplicable,
}

/// A planned line of motion: after turning, both feet walk parallel to `heading`, the body
/// centre on the line through `target`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Line {
    pub target: Point2<f64>,
    pub heading: f64,
    /// Unit vector along `heading`, computed once: every footstep on the line reads it.
    dir: Vector2<f64>,
}

impl Line {
    pub fn new(target: Point2<f64>, heading: f64) -> Self {
        let (s, c) = heading.sin_cos();
        Line { target, heading, dir: Vector2::new(c, s) }
    }
    pub fn dir(&self) -> Vector2<f64> {
        self.dir
    }
    pub fn left(&self) -> Vector2<f64> {
        Vector2::new(-self.dir.y, self.dir.x)
    }
    /// Coordinate of `p` along the line, 0 at the target.
    pub fn u(&self, p: &Pose2) -> f64 {
        (p.position() - self.target).dot(&self.dir())
    }
    /// Sole pose of `foot` at coordinate `u`.
    pub fn foot_at(&self, foot: Foot, u: f64, r: f64) -> Pose2 {
        let p = self.target + self.dir() * u + self.left() * (foot.side() * r);
        Pose2::new(p.x, p.y, self.heading)
    }
    /// Body pose at coordinate `u`.
    pub fn body_at(&self, u: f64) -> Pose2 {
        let p = self.target + self.dir() * u;
        Pose2::new(p.x, p.y, self.heading)
    }
}

pub(crate) fn push(steps: &mut Vec<Footstep>, st: &mut Stance, foot: Foot, pose: Pose2, kind: StepKind, lift: f64) {
    // One rule labels every normal-posture step, the baseline's: what a step does decides its
    // Table 1 cost, not which technique produced it.
    let kind = match kind {
        StepKind::Enhanced | StepKind::Initial => kind,
        _ => {
            let rel = st.foot(foot.other()).relative(&pose);
            crate::footstep::step_kind(&rel, wrap_angle(pose.theta - st.foot(foot).theta))
        }
    };
    st.set(foot, pose);
    steps.push(Footstep::new(foot, pose, kind, lift));
}

/// Heading that puts the body line through `target` when turning about `pivot`'s sole
/// centre (Fig. 3): the tangent from the foot to the circle of radius r around the target.
pub(crate) fn tangent_heading(foot_pos: &Point2<f64>, pivot: Foot, target: &Point2<f64>, r: f64) -> Option<f64> {
    let d = target - foot_pos;
    let dist = d.norm();
    if dist <= r * (1.0 + 1e-9) {
        return None;
    }
    let bearing = d.y.atan2(d.x);
    // The body lies on the far side of the pivot foot from its own side: for the left foot
    // the target must end up to the right of the foot's line.
    Some(wrap_angle(bearing + pivot.side() * (r / dist).asin()))
}

/// Decides how to face `target` from a parallel stance: which foot to pivot on and the new
/// heading. `None` pivot means no turn is needed.
pub(crate) fn choose_turn(
    st: &Stance,
    target: &Point2<f64>,
    p: &WalkingParams,
    goal_tol: f64,
) -> Result<(Option<Foot>, f64), SegmentFail> {
    let body = st.body();
    let to = target - body.position();
    let dist = to.norm();
    if dist <= goal_tol {
        return Ok((None, body.theta));
    }
    let bearing = to.y.atan2(to.x);
    let delta0 = wrap_angle(bearing - body.theta);
    // Already on a line through the target (within a fraction of the tolerance).
    if delta0.abs() < std::f64::consts::FRAC_PI_2 && dist * delta0.sin().abs() < goal_tol * 0.25 {
        return Ok((None, body.theta));
    }
    let r = p.turning_radius();
    let first = if delta0 >= 0.0 { Foot::Left } else { Foot::Right };
    for pivot in [first, first.other()] {
        if let Some(h) = tangent_heading(&st.foot(pivot).position(), pivot, target, r) {
            return Ok((Some(pivot), h));
        }
    }
    Err(SegmentFail::TargetTooClose)
}

/// Pivot turn about `pivot` to `heading`, split into chunks no larger than [`in_place_twist`]:
/// each chunk turns the pivot foot in place, then brings the other foot parallel beside it.
pub(crate) fn pivot_turn(steps: &mut Vec<Footstep>, st: &mut Stance, pivot: Foot, heading: f64, p: &WalkingParams) {
    let start = st.foot(pivot).theta;
    let delta = wrap_angle(heading - start);
    if delta.abs() < 1e-12 {
        return;
    }
    let chunks = (delta.abs() / in_place_twist(p) - 1e-9).ceil().max(1.0) as usize;
    let other = pivot.other();
    for k in 1..=chunks {
        let th = wrap_angle(start + delta * k as f64 / chunks as f64);
        let f = st.foot(pivot);
        push(steps, st, pivot, Pose2::new(f.x, f.y, th), StepKind::Turning, p.normal_swing_height);
        let beside = Pose2::new(f.x, f.y, th).compose(&Pose2::new(0.0, other.side() * p.stance_width, 0.0));
        push(steps, st, other, beside, StepKind::Turning, p.normal_swing_height);
    }
}

/// Walks both feet along `line` until both stand parallel at coordinate `u_end`; each step
/// moves the trailing foot at most one maximum step ahead of the other, the last one
/// shortened to land exactly. `prefer` moves first when the feet are level.
pub(crate) fn walk(
    steps: &mut Vec<Footstep>,
    st: &mut Stance,
    line: &Line,
    u_end: f64,
    prefer: Foot,
    p: &WalkingParams,
) {
    walk_until(steps, st, line, u_end, prefer, p, WalkEnds { stop_at: f64::INFINITY, early: 0.0, deadline: None });
}

/// Where [`walk_until`] may end short of its target coordinate.
#[derive(Debug, Clone, Copy)]
pub(crate) struct WalkEnds {
    /// Stop as soon as a foot has reached this coordinate.
    pub stop_at: f64,
    /// Close the stance where it is once the trailing foot is less than this short of the end.
    pub early: f64,
    /// Give up once this instant has passed (checked every few thousand steps: a walk toward a
    /// goal hundreds of kilometres away must not outrun the time budget).
    pub deadline: Option<std::time::Instant>,
}

/// How many footsteps a walk generates between looks at the clock.
pub(crate) const CLOCK_EVERY: usize = 4096;

/// [`walk`], but stops as soon as a foot has reached coordinate `stop_at`: enough to check a
/// segment up to where the mesh found it blocked. When the trailing foot is less than `early`
/// short of `u_end`, it closes beside the other there instead (0 walks all the way). Returns
/// false when it stopped because the deadline passed.
pub(crate) fn walk_until(
    steps: &mut Vec<Footstep>,
    st: &mut Stance,
    line: &Line,
    u_end: f64,
    prefer: Foot,
    p: &WalkingParams,
    ends: WalkEnds,
) -> bool {
    let WalkEnds { stop_at, early, deadline } = ends;
    let mut u_end = u_end;
    let r = p.turning_radius();
    let s = p.max_step_length;
    let mut last: Option<Foot> = None;
    // Bounded: every iteration advances a foot by a full step or lands it at u_end.
    let max_iter = 4 + 2 * ((u_end - line.u(&st.left).min(line.u(&st.right))).abs() / s).ceil() as usize;
    for i in 0..max_iter {
        if i % CLOCK_EVERY == CLOCK_EVERY - 1 && deadline.is_some_and(|d| std::time::Instant::now() >= d) {
            return false;
        }
        let ul = line.u(&st.left);
        let ur = line.u(&st.right);
        let on_line = |f: Foot| {
            let q = st.foot(f);
            let want = line.foot_at(f, line.u(&q), r);
            (q.position() - want.position()).norm() < 1e-9 && wrap_angle(q.theta - line.heading).abs() < 1e-9
        };
        let done = |u: f64| u >= u_end - 1e-9;
        if done(ul) && done(ur) && on_line(Foot::Left) && on_line(Foot::Right) {
            return true;
        }
        let mover = if (ul - ur).abs() >= 1e-9 {
            if ul < ur { Foot::Left } else { Foot::Right }
        } else if !on_line(Foot::Left) {
            Foot::Left
        } else if !on_line(Foot::Right) {
            Foot::Right
        } else {
            last.map_or(prefer, Foot::other)
        };
        let u_other = line.u(&st.foot(mover.other()));
        // Within `early` of the end, the trailing foot closes beside the other instead of
        // taking a short step past it and needing another to close.
        if u_other < u_end && u_end - u_other < early && on_line(mover.other()) {
            if on_line(mover) && (line.u(&st.foot(mover)) - u_other).abs() < 1e-9 {
                return true;
            }
            u_end = u_other;
        }
        let mut u_new = (u_other + s).min(u_end);
        // A full step lies in the area when the other foot stands on the line; where it stands
        // off it (the first step after a turn), the step is shortened until it does.
        if !on_line(mover.other()) {
            u_new = within_reach(st.foot(mover.other()), mover, line, u_other.min(u_new), u_new, r, p);
        }
        push(steps, st, mover, line.foot_at(mover, u_new, r), StepKind::Straight, p.normal_swing_height);
        last = Some(mover);
        if u_new >= stop_at {
            return true;
        }
    }
    true
}

/// The farthest coordinate in `[lo, hi]` at which `mover`, on `line`, lands within the normal
/// area of the other foot standing at `other` (`hi` when it already does, or when not even
/// `lo`, beside the other foot, does: the plan check then refuses the walk).
fn within_reach(other: Pose2, mover: Foot, line: &Line, lo: f64, hi: f64, r: f64, p: &WalkingParams) -> f64 {
    use crate::footstep::StepModel;
    let usable = |u: f64| p.is_usable_step(false, mover.other(), &other.relative(&line.foot_at(mover, u, r)));
    if usable(hi) || lo >= hi || !usable(lo) {
        return hi;
    }
    let (mut a, mut b) = (lo, hi);
    for _ in 0..40 {
        let m = 0.5 * (a + b);
        if usable(m) { a = m } else { b = m }
    }
    a
}

/// How many two-step chunks [`turn_in_place`] takes to turn by `delta` (0 for no turn).
fn turn_chunks(delta: f64, p: &WalkingParams) -> usize {
    // Each chunk twists each foot by half of it.
    let chunk = p.max_twist.min(2.0 * in_place_twist(p));
    if delta.abs() < 1e-9 { 0 } else { (delta.abs() / chunk - 1e-9).ceil().max(1.0) as usize }
}

/// Gap kept between the soles when a foot twists on the spot beside the other.
const TWIST_GAP_M: f64 = 1e-4;

/// The largest twist of a foot turning on the spot beside the other, parallel one: at most
/// `max_twist`, and small enough that its corners stay clear of the other sole. A robot whose
/// soles stand close together for their size (a 0.15 m sole, 2.4 cm apart) would otherwise
/// twist a sole onto the other, and every turn on the spot would be illegal. The soles are kept
/// apart along the other sole's lateral axis, which is enough for them not to overlap.
pub(crate) fn in_place_twist(p: &WalkingParams) -> f64 {
    // A sole twisted by α reaches (L/2)·sin α + (W/2)·cos α = R·sin(α + φ) across.
    let room = p.stance_width - p.foot_width / 2.0 - TWIST_GAP_M;
    let r = p.foot_length.hypot(p.foot_width) / 2.0;
    let phi = p.foot_width.atan2(p.foot_length);
    if room <= 0.0 || room >= r {
        return p.max_twist;
    }
    let alpha = (room / r).asin() - phi;
    // Soles too close to twist at all: no smaller chunk helps, and the turns stay as they were.
    if alpha < 1e-3 { p.max_twist } else { alpha.min(p.max_twist) }
}

/// Farthest the body centre may drift in a turn in place. A robot whose hips twist far (two
/// radians in one step) would otherwise turn in two big chunks and drift centimetres, off the
/// goal it turns on; the drift shrinks with the square of the chunk, so a few more chunks
/// bring it under this.
const IN_PLACE_DRIFT_M: f64 = 0.005;
/// Most chunks tried for a turn in place (a half turn at a tenth of a degree per chunk).
const MAX_IN_PLACE_CHUNKS: usize = 1800;

/// Where the body centre ends after [`turn_in_place`] in `chunks` chunks (no steps pushed).
fn in_place_end(st: &Stance, delta: f64, chunks: usize, p: &WalkingParams) -> Stance {
    let mut st = *st;
    let inner = if delta > 0.0 { Foot::Left } else { Foot::Right };
    let half = delta / chunks as f64 / 2.0;
    for k in 0..chunks {
        let order = if k % 2 == 0 { [inner, inner.other()] } else { [inner.other(), inner] };
        for pivot in order {
            let f = st.foot(pivot);
            let turned = Pose2::new(f.x, f.y, wrap_angle(f.theta + half));
            st.set(pivot, turned);
            st.set(pivot.other(), turned.compose(&Pose2::new(0.0, pivot.other().side() * p.stance_width, 0.0)));
        }
    }
    st
}

/// Chunks of a turn in place by `delta` from `st`: the fewest that keep each foot's twist
/// within the limit and the body's drift within [`IN_PLACE_DRIFT_M`].
fn in_place_chunks(st: &Stance, delta: f64, p: &WalkingParams) -> usize {
    let fewest = turn_chunks(delta, p);
    if fewest == 0 {
        return 0;
    }
    let centre = st.body().position();
    let drift = |n: usize| (in_place_end(st, delta, n, p).body().position() - centre).norm();
    (fewest..fewest.max(MAX_IN_PLACE_CHUNKS)).find(|&n| drift(n) <= IN_PLACE_DRIFT_M).unwrap_or(fewest)
}

/// How many footsteps [`turn_in_place`] takes from `st` to `heading`: what a caller reserves
/// from the node budget before turning.
pub(crate) fn turn_in_place_steps(st: &Stance, heading: f64, p: &WalkingParams) -> usize {
    // Each chunk turns about both feet, two footsteps each (see `pivot_turn`).
    4 * in_place_chunks(st, wrap_angle(heading - st.body().theta), p)
}

/// Turns in place to `heading` keeping the body centre put: each chunk is two half-turns,
/// about one foot then the other, whose displacements cancel to second order; successive
/// chunks alternate the order so the residuals cancel too.
pub(crate) fn turn_in_place(steps: &mut Vec<Footstep>, st: &mut Stance, heading: f64, p: &WalkingParams) {
    let body = st.body();
    let delta = wrap_angle(heading - body.theta);
    if delta.abs() < 1e-9 {
        return;
    }
    let chunks = in_place_chunks(st, delta, p);
    let inner = if delta > 0.0 { Foot::Left } else { Foot::Right };
    let half = delta / chunks as f64 / 2.0;
    for k in 0..chunks {
        let order = if k % 2 == 0 { [inner, inner.other()] } else { [inner.other(), inner] };
        for pivot in order {
            let target = wrap_angle(st.foot(pivot).theta + half);
            pivot_turn(steps, st, pivot, target, p);
        }
    }
}

/// Side-stepping walk (an addition to the chapter): from the parallel normal stance, walk to
/// the stance centred on `target` without turning, the body keeping its heading. The foot on
/// the side of the drift steps forward and outward, the other steps straight forward beside
/// it, so every placement stays forward and outward of the stance foot; the last step closes
/// the stance on the target. `usable(support, rel)` is the stepping-area test. Stops early
/// once a foot passes `stop_at` metres along the way. Returns false, pushing nothing, when the
/// stance is not parallel, the target lies behind, or no gait of at most `max_steps` steps fits
/// the stepping area.
pub(crate) fn drift_walk(
    steps: &mut Vec<Footstep>,
    st: &mut Stance,
    target: &Point2<f64>,
    p: &WalkingParams,
    usable: impl Fn(Foot, &Pose2) -> bool,
    stop_at: f64,
    max_steps: usize,
) -> bool {
    let w = p.stance_width;
    let body = st.body();
    let rel = st.left.relative(&st.right);
    if rel.x.abs() > 1e-9 || (rel.y + w).abs() > 1e-9 || wrap_angle(rel.theta).abs() > 1e-9 {
        return false;
    }
    let d = target - body.position();
    let (x, y) = (d.dot(&body.forward()), d.dot(&body.left()));
    if x < 0.0 || y.abs() < 1e-9 {
        return false;
    }
    let drift = if y > 0.0 { Foot::Left } else { Foot::Right };
    let other = drift.other();
    let s = p.max_step_length;
    let m_min = ((y.abs() / p.lateral_range.max(1e-6)).ceil() as usize).max(1);
    // The fewest drifting steps that cover the way: forward reach from the disc of the step
    // length, shrunk while the model's stepping area says otherwise, then more steps.
    let mut fit = None;
    'counts: for m in m_min..=max_steps / 2 {
        let out = y.abs() / m as f64;
        let mut a_max = (s * s - out * out).max(0.0).sqrt();
        for _ in 0..3 {
            let capacity = m as f64 * a_max + (m - 1) as f64 * s;
            if capacity < x - 1e-12 {
                continue 'counts;
            }
            let k = if capacity > 0.0 { x / capacity } else { 0.0 };
            if usable(other, &Pose2::new(k * a_max, drift.side() * (w + out), 0.0))
                && (m == 1 || usable(drift, &Pose2::new(k * s, other.side() * w, 0.0)))
            {
                fit = Some((m, out, k * a_max, k * s));
                break 'counts;
            }
            a_max *= 0.85;
        }
    }
    let Some((m, out, a, b)) = fit else { return false };
    let e = d / d.norm();
    let origin = body.position();
    for j in 1..=m {
        let support = st.foot(other);
        let pose = support.compose(&Pose2::new(a, drift.side() * (w + out), 0.0));
        push(steps, st, drift, pose, StepKind::Straight, p.normal_swing_height);
        if (pose.position() - origin).dot(&e) >= stop_at {
            return true;
        }
        let fwd = if j == m { 0.0 } else { b };
        let pose = st.foot(drift).compose(&Pose2::new(fwd, other.side() * w, 0.0));
        push(steps, st, other, pose, StepKind::Straight, p.normal_swing_height);
        if (pose.position() - origin).dot(&e) >= stop_at {
            return true;
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p() -> WalkingParams {
        WalkingParams::example()
    }

    #[test]
    fn tangent_puts_body_line_through_target() {
        let params = p();
        let st = Stance::from_body(&Pose2::new(0.0, 0.0, 0.0), params.stance_width);
        let target = Point2::new(1.0, 1.0);
        let (pivot, h) = choose_turn(&st, &target, &params, 0.02).expect("turn");
        assert_eq!(pivot, Some(Foot::Left));
        let mut steps = vec![];
        let mut s2 = st;
        pivot_turn(&mut steps, &mut s2, Foot::Left, h, &params);
        let b = s2.body();
        // Distance from the target to the body line.
        let d = (target - b.position()).dot(&b.left());
        assert!(d.abs() < 1e-9, "target off the line by {d}");
        assert!(steps.len() >= 2 && steps.iter().all(|s| s.kind == StepKind::Turning));
    }

    #[test]
    fn walk_reaches_target_with_bounded_steps() {
        let params = p();
        let mut st = Stance::from_body(&Pose2::new(0.0, 0.0, 0.0), params.stance_width);
        let line = Line::new(Point2::new(1.0, 0.0), 0.0);
        let mut steps = vec![];
        walk(&mut steps, &mut st, &line, 0.0, Foot::Left, &params);
        assert!((st.body().x - 1.0).abs() < 1e-9);
        let mut prev = Stance::from_body(&Pose2::new(0.0, 0.0, 0.0), params.stance_width);
        for s in &steps {
            let stance = prev.foot(s.foot.other());
            let rel = stance.relative(&s.pose);
            assert!(rel.x >= -1e-9 && rel.x <= params.max_step_length + 1e-9, "{rel:?}");
            assert!((rel.y.abs() - params.stance_width).abs() < 1e-9);
            prev.set(s.foot, s.pose);
        }
        // ceil(1.0 / s) leading steps plus the closing one.
        assert_eq!(steps.len(), (1.0 / params.max_step_length).ceil() as usize + 1);
    }

    #[test]
    fn turn_in_place_keeps_centre() {
        let params = p();
        for delta in [0.3, -1.0, 2.5, std::f64::consts::PI] {
            let mut st = Stance::from_body(&Pose2::new(0.0, 0.0, 0.0), params.stance_width);
            let mut steps = vec![];
            turn_in_place(&mut steps, &mut st, delta, &params);
            let b = st.body();
            assert!(b.position().coords.norm() < 0.01, "drift {} for {delta}", b.position().coords.norm());
            assert!(wrap_angle(b.theta - delta).abs() < 1e-9);
        }
    }

    /// A robot whose hips twist two radians in one step and stand 0.24 m apart (G1): the
    /// fewest chunks would drift the body centimetres; the turn stays within its drift bound,
    /// and every footstep within the twist.
    #[test]
    fn turn_in_place_bounds_the_drift_of_a_far_twisting_robot() {
        let wide = WalkingParams { max_twist: 2.05, stance_width: 0.237, ..p() };
        let mut worst_fewest = 0.0f64;
        for k in 1..=36 {
            let delta = -std::f64::consts::PI + k as f64 * std::f64::consts::TAU / 37.0;
            let start = Stance::from_body(&Pose2::new(1.0, 2.0, 0.4), wide.stance_width);
            let end = in_place_end(&start, delta, turn_chunks(delta, &wide), &wide);
            worst_fewest = worst_fewest.max((end.body().position() - start.body().position()).norm());
            let (mut st, mut steps) = (start, vec![]);
            turn_in_place(&mut steps, &mut st, 0.4 + delta, &wide);
            let drift = (st.body().position() - start.body().position()).norm();
            assert!(drift <= IN_PLACE_DRIFT_M + 1e-12, "drift {drift} for {delta}");
            assert!(wrap_angle(st.body().theta - 0.4 - delta).abs() < 1e-9);
            assert_eq!(steps.len(), turn_in_place_steps(&start, 0.4 + delta, &wide));
            let mut feet = start;
            for s in &steps {
                assert!(wrap_angle(s.pose.theta - feet.foot(s.foot).theta).abs() <= wide.max_twist + 1e-9);
                feet.set(s.foot, s.pose);
            }
        }
        // Without the bound the same turns drift several times farther.
        assert!(worst_fewest > 2.0 * IN_PLACE_DRIFT_M, "fewest chunks drift only {worst_fewest}");
    }

    /// Soles 0.154 × 0.086 m standing 0.110 m apart, hips that twist 2 rad: a foot twisted on
    /// the spot by more than 0.35 rad would reach the other sole. Every footstep of a turn in
    /// place and of a pivot turn keeps the soles apart, and the chunk the twist alone allows
    /// would not.
    #[test]
    fn turns_on_the_spot_keep_close_soles_apart() {
        use crate::geometry::{convex_overlap, sole_corners};
        let narrow =
            WalkingParams { foot_length: 0.154, foot_width: 0.086, stance_width: 0.110, max_twist: 1.99, ..p() };
        let alpha = in_place_twist(&narrow);
        assert!((0.3..0.4).contains(&alpha), "twist on the spot {alpha}");
        let apart = |a: &Pose2, b: &Pose2| {
            !convex_overlap(
                &sole_corners(a, narrow.foot_length, narrow.foot_width),
                &sole_corners(b, narrow.foot_length, narrow.foot_width),
                0.0,
            )
        };
        let beside = Pose2::new(0.0, -narrow.stance_width, 0.0);
        assert!(!apart(&Pose2::new(0.0, 0.0, narrow.max_twist / 2.0), &beside), "the old chunk would not touch");
        for delta in [0.4, -1.2, 2.5, -3.1] {
            for turn in 0..3 {
                let start = Stance::from_body(&Pose2::new(0.0, 0.0, 0.3), narrow.stance_width);
                let (mut st, mut steps) = (start, vec![]);
                match turn {
                    0 => turn_in_place(&mut steps, &mut st, 0.3 + delta, &narrow),
                    1 => pivot_turn(&mut steps, &mut st, Foot::Left, 0.3 + delta, &narrow),
                    _ => pivot_turn(&mut steps, &mut st, Foot::Right, 0.3 + delta, &narrow),
                }
                let mut feet = start;
                for s in &steps {
                    assert!(apart(&s.pose, &feet.foot(s.foot.other())), "turn {turn} by {delta}: soles overlap");
                    feet.set(s.foot, s.pose);
                }
                assert!(wrap_angle(feet.body().theta - 0.3 - delta).abs() < 1e-9);
            }
        }
        // Soles far enough apart twist as far as the hips allow.
        assert_eq!(in_place_twist(&p()), p().max_twist);
    }

    /// Every step of `steps` from `start` lies in the model's normal usable area.
    fn all_usable(start: &Stance, steps: &[Footstep], params: &WalkingParams) -> bool {
        use crate::footstep::StepModel;
        let mut st = *start;
        steps.iter().all(|s| {
            let rel = st.foot(s.foot.other()).relative(&s.pose);
            st.set(s.foot, s.pose);
            params.is_usable_step(false, s.foot.other(), &rel)
        })
    }

    #[test]
    fn a_walk_starting_beside_an_off_line_foot_stays_in_reach() {
        // The left foot stands 5 mm outward of the line and a little ahead: the right foot's
        // full step past it would overreach the area (found by the proportions property test).
        let params = p();
        let w = params.stance_width;
        let start = Stance { left: Pose2::new(0.02, w / 2.0 + 0.005, 0.0), right: Pose2::new(0.0, -w / 2.0, 0.0) };
        let line = Line::new(Point2::new(1.0, 0.0), 0.0);
        let (mut st, mut steps) = (start, vec![]);
        walk(&mut steps, &mut st, &line, 0.0, Foot::Left, &params);
        assert!(all_usable(&start, &steps, &params));
        assert!((st.body().x - 1.0).abs() < 1e-9 && st.body().y.abs() < 1e-9);
        // Only the first step is shortened: the walk takes at most one step more than from
        // the line itself.
        let (mut on, mut plain) = (Stance::from_body(&Pose2::new(0.0, 0.0, 0.0), w), vec![]);
        walk(&mut plain, &mut on, &line, 0.0, Foot::Left, &params);
        assert!(steps.len() <= plain.len() + 1, "{} steps against {}", steps.len(), plain.len());
    }

    #[test]
    fn early_close_saves_the_short_step() {
        let params = p();
        let start = Stance::from_body(&Pose2::new(0.0, 0.0, 0.0), params.stance_width);
        // 0.36 m is two full steps and a short one of 0.02 m: closing early drops it.
        let line = Line::new(Point2::new(0.36, 0.0), 0.0);
        let ends = |early| WalkEnds { stop_at: f64::INFINITY, early, deadline: None };
        let (mut full, mut short) = (vec![], vec![]);
        let (mut a, mut b) = (start, start);
        walk_until(&mut full, &mut a, &line, 0.0, Foot::Left, &params, ends(0.0));
        walk_until(&mut short, &mut b, &line, 0.0, Foot::Left, &params, ends(0.5 * params.max_step_length));
        assert!((a.body().x - 0.36).abs() < 1e-9);
        assert_eq!(short.len() + 1, full.len());
        assert!(0.36 - b.body().x < 0.5 * params.max_step_length);
        assert!(all_usable(&start, &short, &params));
        // Within the early distance from the start the stance does not move at all.
        let mut c = start;
        let mut none = vec![];
        walk_until(&mut none, &mut c, &Line::new(Point2::new(0.02, 0.0), 0.0), 0.0, Foot::Left, &params, ends(0.05));
        assert!(none.is_empty());
    }

    #[test]
    fn drift_walk_side_steps_onto_the_target() {
        let params = p();
        let usable = |support: Foot, rel: &Pose2| {
            use crate::footstep::StepModel;
            params.is_usable_step(false, support, rel)
        };
        for (x, y) in [(1.0, 0.2), (0.8, -0.3), (0.1, 0.25), (1.5, 0.02)] {
            let start = Stance::from_body(&Pose2::new(0.0, 0.0, 0.0), params.stance_width);
            let mut st = start;
            let mut steps = vec![];
            let target = Point2::new(x, y);
            assert!(drift_walk(&mut steps, &mut st, &target, &params, usable, f64::INFINITY, 40), "({x}, {y})");
            assert!((st.body().position() - target).norm() < 1e-9, "ends at {:?}", st.body());
            assert!(steps.iter().all(|s| s.kind == StepKind::Straight && s.pose.theta == 0.0));
            assert!(all_usable(&start, &steps, &params), "({x}, {y})");
            let closed = st.left.relative(&st.right);
            assert!(closed.x.abs() < 1e-9 && (closed.y + params.stance_width).abs() < 1e-9);
        }
        // Behind, or more steps than allowed: no side-step, nothing pushed.
        let mut st = Stance::from_body(&Pose2::new(0.0, 0.0, 0.0), params.stance_width);
        let mut steps = vec![];
        assert!(!drift_walk(&mut steps, &mut st, &Point2::new(-0.5, 0.2), &params, usable, f64::INFINITY, 40));
        assert!(!drift_walk(&mut steps, &mut st, &Point2::new(2.0, 0.5), &params, usable, f64::INFINITY, 4));
        assert!(steps.is_empty());
    }
}
