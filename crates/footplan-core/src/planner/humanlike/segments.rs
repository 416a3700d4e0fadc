//! Segments and turn techniques (section 4.2, Table 1): build the segment to a target with the cheapest
//! turning technique that works, and find what hinders it: the mesh's hit or a footstep that breaks
//! the kernel's legality rule.

use super::*;
use crate::collision::{MeshHit, ScanLimit, ScanStop};
use crate::search::Exhausted;

/// Ways to face a new target, cheapest first (Table 1): extended (on-walk) turning, turning
/// about the foot on the side of the turn, about the other foot, and turning in place.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Turn {
    /// No turn: side-step toward a target slightly off the heading.
    Drift,
    Extended,
    Pivot(bool),
    InPlace,
    /// One step straight ahead, then in place: where an obstacle beside the robot blocks every
    /// turn where it stands (a person steps clear first).
    StepFirst,
}

pub(super) const TURNS: [Turn; 6] =
    [Turn::Drift, Turn::Extended, Turn::Pivot(true), Turn::Pivot(false), Turn::InPlace, Turn::StepFirst];

/// The line of motion through the stance's body along its heading, its origin at the point
/// nearest `target`.
pub(super) fn line_through(st: &Stance, target: &Point2<f64>) -> Line {
    let b = st.body();
    let e = b.forward();
    let origin = b.position() + e * (target - b.position()).dot(&e);
    Line::new(origin, b.theta)
}

/// A generated segment: where its gallery starts, how many of its steps turn, the mesh's hit.
pub(super) struct Segment {
    from: Pose2,
    turned: usize,
    hit: Option<crate::collision::MeshHit>,
    /// It ends at a goal with a heading turned to in place: no pivot turn landed the body on
    /// the goal (see `Search::arrive_to_pivot`).
    in_place_arrival: bool,
}

impl Search<'_> {
    /// Builds the segment from `stance` to `target` into `scratch` and checks it. Turning
    /// techniques are tried cheapest first; one whose turn itself collides gives way to the
    /// next, since branching around an obstacle the robot merely turns into is pointless.
    pub(super) fn evaluate(&mut self, stance: &Stance, target: Target) -> Verdict {
        self.segments += 1;
        // Branches meet the same segment again (both berths of a corner, the shortcut pass
        // re-walking the tree's segments): a segment depends only on where it starts and ends.
        let key = SegmentKey::new(stance, &target);
        if let Some(&(verdict, lo, hi)) = self.segment_memo.get(&key) {
            // Reused footsteps still count against the node budget: they enter the tree. So a
            // reuse the budget cannot hold is refused as a fresh segment is (`reserve`): a
            // fuzzed sliver 2.7 km long gave one segment of 15,832 footsteps, which fitted
            // once, and its reuse took the tree to 32,133 under a budget of 20,000.
            if self.reserve(f64::from(hi - lo)).is_err() {
                self.scratch.clear();
                return Verdict::Infeasible;
            }
            self.generated += (hi - lo) as usize;
            self.scratch.clear();
            self.scratch.extend_from_slice(&self.memo_steps[lo as usize..hi as usize]);
            return verdict;
        }
        let verdict = self.evaluate_fresh(stance, target);
        let lo = self.memo_steps.len() as u32;
        if verdict == Verdict::Clear {
            self.memo_steps.extend_from_slice(&self.scratch);
        }
        self.segment_memo.insert(key, (verdict, lo, self.memo_steps.len() as u32));
        verdict
    }

    pub(super) fn evaluate_fresh(&mut self, stance: &Stance, target: Target) -> Verdict {
        let mut turn_blocked = None;
        // A clear side-step onto a goal with a heading that it faces by turning in place: its
        // cost, its footsteps kept in `drift_steps` while the turns after it are tried (a turn
        // then a walk that pivots onto the heading may cost less).
        let mut drift_in_place: Option<u32> = None;
        for turn in TURNS {
            self.scratch.clear();
            let Ok(segment) = self.build_segment(stance, target, turn) else { continue };
            self.generated += self.scratch.len();
            let (verdict, at) = self.first_hindrance(stance, &segment);
            // Side-stepping is taken only when it clears the way: where it is blocked, the
            // hindrance is judged on the segment the robot would walk after turning.
            if turn == Turn::Drift && verdict != Verdict::Clear {
                continue;
            }
            if turn == Turn::Drift && segment.in_place_arrival {
                drift_in_place = Some(self.scratch_cost());
                self.drift_steps.clear();
                self.drift_steps.extend_from_slice(&self.scratch);
                continue;
            }
            if verdict != Verdict::Clear && at < segment.turned {
                turn_blocked.get_or_insert(verdict);
                continue;
            }
            if drift_in_place.is_some_and(|d| verdict != Verdict::Clear || d <= self.scratch_cost()) {
                break;
            }
            return verdict;
        }
        if drift_in_place.is_some() {
            self.scratch.clear();
            self.scratch.extend_from_slice(&self.drift_steps);
            return Verdict::Clear;
        }
        self.scratch.clear();
        turn_blocked.unwrap_or(Verdict::Infeasible)
    }

    /// Table 1 cost of the footsteps in `scratch`.
    fn scratch_cost(&self) -> u32 {
        self.scratch.iter().map(|s| s.cost).sum()
    }

    /// Turns toward `target` with the given technique, pushing the turning steps into
    /// `scratch`. Returns the line of motion, built from the stance after the turn so that both
    /// feet lie exactly on it, and the foot that should step first.
    pub(super) fn turn_towards(
        &mut self,
        st: &mut Stance,
        target: &Point2<f64>,
        turn: Turn,
    ) -> Result<(Line, Foot), SegmentFail> {
        let p = self.p;
        let r = p.turning_radius();
        let (first, heading) = steps::choose_turn(st, target, &p, self.opts.goal_tolerance)?;
        let Some(first) = first else {
            // Already facing the target: one way only.
            if turn != Turn::Extended {
                return Err(SegmentFail::NotApplicable);
            }
            return Ok((line_through(st, target), Foot::Left));
        };
        match turn {
            Turn::Drift => Err(SegmentFail::NotApplicable),
            Turn::Extended => {
                let delta = wrap_angle(heading - st.foot(first).theta);
                let line = Line::new(*target, heading);
                let u0 = line.u(&st.foot(first));
                let s_e = p.extended_step_length.min(-u0);
                if delta.signum() != first.side() || s_e < 0.5 * p.extended_step_length {
                    return Err(SegmentFail::NotApplicable);
                }
                // Up to two twists: two on-walk steps, each foot twisting half the turn. The
                // second lands beside-ahead of the first, on a line through the target (the
                // tangent from where it lands); the next straight step brings the first onto it.
                if delta.abs() > p.max_twist && delta.abs() <= 2.0 * p.max_twist {
                    let f = st.foot(first);
                    let mid = wrap_angle(f.theta + delta / 2.0);
                    let lead = Pose2::new(f.x + s_e * mid.cos(), f.y + s_e * mid.sin(), mid);
                    let beside = lead.compose(&Pose2::new(s_e, first.other().side() * p.stance_width, 0.0));
                    let other = st.foot(first.other());
                    if let Some(h) = steps::tangent_heading(&beside.position(), first.other(), target, r) {
                        let follow = Pose2::new(beside.x, beside.y, h);
                        let line = Line::new(*target, h);
                        // The walk then moves the first foot onto the line: a full step, a
                        // shortened one, or a closing one beside the second.
                        let u = line.u(&follow);
                        let nexts = [u + p.max_step_length, 0.0f64.clamp(u, u + p.max_step_length), u]
                            .map(|v| line.foot_at(first, v, r));
                        if wrap_angle(h - mid).abs() <= p.max_twist
                            && line.u(&lead) < u - EPS
                            && self.model.is_usable_step(false, first.other(), &other.relative(&lead))
                            && self.model.is_usable_step(false, first, &lead.relative(&follow))
                            && nexts
                                .iter()
                                .all(|n| self.model.is_usable_step(false, first.other(), &follow.relative(n)))
                        {
                            steps::push(&mut self.scratch, st, first, lead, StepKind::Extended, p.normal_swing_height);
                            steps::push(
                                &mut self.scratch,
                                st,
                                first.other(),
                                follow,
                                StepKind::Extended,
                                p.normal_swing_height,
                            );
                            return Ok((line, first));
                        }
                    }
                }
                // Turn beyond one twist about the foot first; the last twist goes on-walk.
                if delta.abs() > p.max_twist {
                    let part = wrap_angle(heading - delta.signum() * p.max_twist);
                    steps::pivot_turn(&mut self.scratch, st, first, part, &p);
                }
                let other = st.foot(first.other());
                let landing = line.foot_at(first, u0 + s_e, r);
                if !self.model.is_usable_step(false, first.other(), &other.relative(&landing)) {
                    return Err(SegmentFail::NotApplicable);
                }
                steps::push(&mut self.scratch, st, first, landing, StepKind::Extended, p.normal_swing_height);
                Ok((line, first.other()))
            }
            Turn::Pivot(use_first) => {
                let pivot = if use_first { first } else { first.other() };
                let h = if use_first {
                    heading
                } else {
                    steps::tangent_heading(&st.foot(pivot).position(), pivot, target, r)
                        .ok_or(SegmentFail::TargetTooClose)?
                };
                steps::pivot_turn(&mut self.scratch, st, pivot, h, &p);
                Ok((line_through(st, target), pivot))
            }
            Turn::InPlace => {
                self.turn_in_place_towards(st, target)?;
                Ok((line_through(st, target), Foot::Left))
            }
            Turn::StepFirst => {
                let b = st.body();
                let ahead = b.position() + b.forward() * p.max_step_length;
                self.reserve(4.0)?;
                steps::walk(&mut self.scratch, st, &line_through(st, &ahead), 0.0, Foot::Left, &p);
                self.turn_in_place_towards(st, target)?;
                Ok((line_through(st, target), Foot::Left))
            }
        }
    }

    /// Turns in place from `st` to face `target`, pushing the steps into `scratch`.
    fn turn_in_place_towards(&mut self, st: &mut Stance, target: &Point2<f64>) -> Result<(), SegmentFail> {
        let p = self.p;
        // The in-place turn drifts the body by millimetres; aim from where it ends up.
        let mut aim = st.body();
        for _ in 0..3 {
            let mut trial = *st;
            let mark = self.scratch.len();
            let h = bearing(&aim.position(), target);
            steps::turn_in_place(&mut self.scratch, &mut trial, h, &p);
            self.scratch.truncate(mark);
            aim = trial.body();
        }
        let h = bearing(&aim.position(), target);
        self.reserve(steps::turn_in_place_steps(st, h, &p) as f64)?;
        steps::turn_in_place(&mut self.scratch, st, h, &p);
        Ok(())
    }

    /// The mesh's first hit between two body poses, scanning no farther than the node budget
    /// could walk (at `steps_per_metre` footsteps per longest step's length) and not past the
    /// deadline. A gallery too long for the budget fails as [`Self::reserve`] would on it; a scan
    /// past the deadline marks the clock run out. So a huge obstacle or a far goal costs no more
    /// than the budget, and within the budget the hit is the same as an unlimited scan's.
    fn scan(&mut self, from: &Pose2, to: &Pose2, steps_per_metre: f64) -> Result<Option<MeshHit>, SegmentFail> {
        let p = &self.p;
        let max_distance = self.budget.remaining_nodes(self.generated).map_or(f64::INFINITY, |r| {
            (r as f64 - 4.0).max(0.0) * p.max_step_length / steps_per_metre + 2.0 * p.foot_length
        });
        let limit = ScanLimit { max_distance, deadline: self.budget.deadline() };
        match self.world.mesh_first_hit_within(from, to, self.opts.mesh_lines, &limit) {
            Ok(hit) => Ok(hit),
            Err(ScanStop::Distance) => self.reserve(f64::INFINITY).map(|()| None),
            Err(ScanStop::Deadline) => {
                self.budget.mark(Exhausted::Time);
                Err(SegmentFail::NotApplicable)
            }
        }
    }

    /// Drops a segment of `planned` footsteps that the node budget cannot hold (a goal kilometres
    /// away, a pivot round an obstacle kilometres long) instead of filling memory with them. The
    /// search goes on with its other branches (stepping over that obstacle may still do); if none
    /// finds a way, the tree reports its budget exhausted.
    pub(super) fn reserve(&mut self, planned: f64) -> Result<(), SegmentFail> {
        if self.budget.fits(self.generated, planned) {
            return Ok(());
        }
        self.dropped_for_budget = true;
        Err(SegmentFail::NotApplicable)
    }

    /// At the goal, faces its heading, if it has one: in place, or about `pivot`.
    fn face_goal(&mut self, st: &mut Stance, pivot: Option<Foot>) -> Result<(), SegmentFail> {
        match pivot {
            None => self.face_goal_heading(st),
            Some(pivot) => self.pivot_onto_goal(st, pivot),
        }
    }

    /// Beside the goal, turns about `pivot` to its heading (see [`Self::arrive_to_pivot`]); the
    /// body must end within the goal tolerance.
    fn pivot_onto_goal(&mut self, st: &mut Stance, pivot: Foot) -> Result<(), SegmentFail> {
        let Some(goal) = self.goal_theta else { return Ok(()) };
        let theta = crate::footstep::final_heading(Some(goal), st.body().theta, self.opts.heading_tolerance);
        self.reserve(4.0 * (wrap_angle(theta - st.foot(pivot).theta).abs() / self.p.max_twist).ceil() + 4.0)?;
        steps::pivot_turn(&mut self.scratch, st, pivot, theta, &self.p);
        if (st.body().position() - self.goal).norm() > self.opts.goal_tolerance {
            return Err(SegmentFail::GoalDrift);
        }
        Ok(())
    }

    /// At the goal, turns in place to its heading, if it has one.
    pub(super) fn face_goal_heading(&mut self, st: &mut Stance) -> Result<(), SegmentFail> {
        if let Some(goal) = self.goal_theta {
            let theta = crate::footstep::final_heading(Some(goal), st.body().theta, self.opts.heading_tolerance);
            self.reserve(steps::turn_in_place_steps(st, theta, &self.p) as f64)?;
            steps::turn_in_place(&mut self.scratch, st, theta, &self.p);
            if (st.body().position() - self.goal).norm() > self.opts.goal_tolerance {
                return Err(SegmentFail::GoalDrift);
            }
        }
        Ok(())
    }

    /// The segment as a side-stepping walk, when the target is off the heading by less than a
    /// twist and side-stepping costs no more than turning would.
    pub(super) fn drift_segment(
        &mut self,
        stance: &Stance,
        target: Target,
        pivot: Option<Foot>,
    ) -> Result<Segment, SegmentFail> {
        let p = self.p;
        let (turn, _) = steps::choose_turn(stance, &target.point, &p, self.opts.goal_tolerance)?;
        let body = stance.body();
        let d = target.point - body.position();
        let dist = d.norm();
        let bearing = d.y.atan2(d.x);
        if turn.is_none() || wrap_angle(bearing - body.theta).abs() > p.max_twist {
            return Err(SegmentFail::NotApplicable);
        }
        let from = Pose2::new(body.x, body.y, bearing);
        let to = Pose2::new(target.point.x, target.point.y, bearing);
        // Only a clear side-step is taken (see `evaluate`): a hit ends it here.
        if self.scan(&from, &to, 2.0)?.is_some() {
            return Err(SegmentFail::NotApplicable);
        }
        let hit = None;
        let stop_at = f64::INFINITY;
        self.reserve(dist / p.max_step_length * 2.0 + 4.0)?;
        // Turning on-walk costs an extended step's premium on a walk of ⌈dist/step⌉ + 1 steps.
        let max_steps = (dist / p.max_step_length).ceil() as usize + 3;
        let mut st = *stance;
        let model = self.model;
        let usable = |support: Foot, rel: &Pose2| model.is_usable_step(false, support, rel);
        if !steps::drift_walk(&mut self.scratch, &mut st, &target.point, &p, usable, stop_at, max_steps) {
            return Err(SegmentFail::NotApplicable);
        }
        if hit.is_none() && target.is_goal {
            self.face_goal(&mut st, pivot)?;
        }
        Ok(Segment { from, turned: 0, hit, in_place_arrival: false })
    }

    /// Generates the segment into `scratch` with turning technique `turn`: face `target`, walk
    /// there, and at the goal turn to its heading. Returns the body poses bounding the
    /// collision gallery and how many of the steps belong to the initial turn.
    pub(super) fn build_segment(
        &mut self,
        stance: &Stance,
        target: Target,
        turn: Turn,
    ) -> Result<Segment, SegmentFail> {
        if target.is_goal
            && let Some(goal) = self.goal_theta
        {
            let mark = self.scratch.len();
            if let Some(segment) = self.arrive_to_pivot(stance, target, turn, goal) {
                return Ok(segment);
            }
            self.scratch.truncate(mark);
            return self.segment_with(stance, target, turn, None).map(|s| Segment { in_place_arrival: true, ..s });
        }
        self.segment_with(stance, target, turn, None)
    }

    /// The segment of `turn` toward `target`; its goal heading, if any, faced by a turn in
    /// place (`pivot` = `None`) or by a pivot turn about `pivot` that must end with the body on
    /// the goal (see [`Self::arrive_to_pivot`]).
    fn segment_with(
        &mut self,
        stance: &Stance,
        target: Target,
        turn: Turn,
        pivot: Option<Foot>,
    ) -> Result<Segment, SegmentFail> {
        if turn == Turn::Drift {
            self.drift_segment(stance, target, pivot)
        } else {
            self.walk_segment(stance, target, turn, pivot)
        }
    }

    /// The segment to a goal with a heading that ends with a pivot turn onto it, about the foot
    /// on the side of the turn or the other, instead of a turn in place: the walk aims beside
    /// the goal so that the turn brings the body onto it. A pivot turn takes half the footsteps
    /// of a turn in place, which keeps the body put by turning about each foot in turn. `None`
    /// when neither pivot lands the body within the goal tolerance, or the turn itself is
    /// blocked (the caller then turns in place).
    fn arrive_to_pivot(&mut self, stance: &Stance, target: Target, turn: Turn, goal: f64) -> Option<Segment> {
        let p = self.p;
        let mark = self.scratch.len();
        let left_of = |h: f64| Vector2::new(-h.sin(), h.cos());
        // The heading the walk takes toward a point: a side-step keeps the stance's; a turn is
        // made on a copy to find it.
        let heading_to = |s: &mut Self, aim: &Point2<f64>| -> Option<f64> {
            if turn == Turn::Drift {
                return Some(stance.body().theta);
            }
            let mut trial = *stance;
            let line = s.turn_towards(&mut trial, aim, turn).ok().map(|(line, _)| line.heading);
            s.scratch.truncate(mark);
            line
        };
        let h0 = heading_to(self, &target.point)?;
        let side = if wrap_angle(goal - h0) >= 0.0 { Foot::Left } else { Foot::Right };
        for pivot in [side, side.other()] {
            // The aim moves with the walk's heading: a few rounds settle it. An aim this turn
            // cannot face gives the other pivot its chance.
            let mut aim = target.point;
            let mut h = Some(h0);
            for _ in 0..3 {
                let Some(now) = h else { break };
                let g = crate::footstep::final_heading(Some(goal), now, self.opts.heading_tolerance);
                aim = target.point - (left_of(now) - left_of(g)) * (pivot.side() * p.stance_width / 2.0);
                h = heading_to(self, &aim);
            }
            if h.is_none() {
                continue;
            }
            let aimed = Target { point: aim, ..target };
            // Taken only when clear all the way, turn included: where the walk beside the goal
            // is hindered, the walk straight at it is judged instead.
            if let Ok(segment) = self.segment_with(stance, aimed, turn, Some(pivot))
                && segment.hit.is_none()
                && self.verify(stance, mark, self.scratch.len(), None, |_| true).0 == Verdict::Clear
            {
                return Some(segment);
            }
            self.scratch.truncate(mark);
        }
        None
    }

    /// The segment of a turn toward `target` and a walk along the line (see
    /// [`Self::segment_with`]).
    fn walk_segment(
        &mut self,
        stance: &Stance,
        target: Target,
        turn: Turn,
        pivot: Option<Foot>,
    ) -> Result<Segment, SegmentFail> {
        let p = self.p;
        let mut st = *stance;
        let (line, prefer) = self.turn_towards(&mut st, &target.point, turn)?;
        let mut turned = self.scratch.len();
        let faced = st;
        let u_start = line.u(&st.left).min(line.u(&st.right)).min(0.0);
        let from = line.body_at(u_start);
        let to = line.body_at(0.0);
        let moving = (to.position() - from.position()).norm() > EPS;
        let hit = if moving { self.scan(&from, &to, 1.0)? } else { None };
        // A blocked segment is only checked up to a sole's length past the hit: generate no more.
        let stop_at = hit.map_or(f64::INFINITY, |h| u_start - p.foot_length / 2.0 + h.distance + p.foot_length);
        self.reserve((stop_at.min(0.0) - u_start) / p.max_step_length + 4.0)?;
        let early = if target.is_goal { 0.0 } else { self.early_close * p.max_step_length };
        let ends = steps::WalkEnds { stop_at, early, deadline: self.budget.deadline() };
        if !steps::walk_until(&mut self.scratch, &mut st, &line, 0.0, prefer, &p, ends) {
            self.budget.mark(Exhausted::Time);
            return Err(SegmentFail::NotApplicable);
        }
        // The walk's first steps that still rotate a foot (an on-walk turn leaves the other foot
        // to follow) finish the turn: the arms sweep round with them, so an obstacle they meet
        // blocks this way of turning, not the segment.
        let mut feet = faced;
        for s in &self.scratch[turned..] {
            if wrap_angle(s.pose.theta - feet.foot(s.foot).theta).abs() <= 1e-9 {
                break;
            }
            feet.set(s.foot, s.pose);
            turned += 1;
        }
        if hit.is_none() && target.is_goal {
            self.face_goal(&mut st, pivot)?;
        }
        Ok(Segment { from, turned, hit, in_place_arrival: false })
    }

    /// The nearest obstacle hindering the segment in `scratch`: the mesh's nearest hit, unless a
    /// footstep check (soles, swing sweeps, arms) fails earlier along the segment. Also returns the
    /// index of the failing footstep (`usize::MAX` for a mesh hit).
    pub(super) fn first_hindrance(&self, stance: &Stance, segment: &Segment) -> (Verdict, usize) {
        let from = segment.from;
        let rear = from.position() - from.forward() * (self.p.foot_length / 2.0);
        let limit = segment.hit.map_or(f64::INFINITY, |h| h.distance + self.p.foot_length);
        let e = from.forward();
        match self.verify(stance, 0, self.scratch.len(), None, |s| (s.pose.position() - rear).dot(&e) <= limit) {
            (Verdict::Clear, _) => (segment.hit.map_or(Verdict::Clear, |h| Verdict::Blocked(h.obstacle)), usize::MAX),
            v => v,
        }
    }

    /// Checks `scratch[lo..hi]` from `stance`: soles on the floor, swing sweeps clear (enhanced
    /// steps may pass over `allowed`), soles apart, arms clear of type-3 obstacles. Stops at the
    /// first step for which `keep_going` is false.
    pub(super) fn verify(
        &self,
        stance: &Stance,
        lo: usize,
        hi: usize,
        allowed: Option<usize>,
        keep_going: impl Fn(&Footstep) -> bool,
    ) -> (Verdict, usize) {
        // The berth is kept by pivots and the mesh: soles unpadded, covered by the sweep; the
        // segments are built from usable placements; only the obstacle stepped over may be crossed.
        let rules = StepRules {
            sole_margin: None,
            pass_over: allowed.map_or(PassOver::Nothing, PassOver::Obstacle),
            check_area: false,
            lift: self.p.enhanced_swing_height,
        };
        let mut st = *stance;
        let deadline = self.budget.deadline();
        for (k, s) in self.scratch[lo..hi].iter().enumerate() {
            if !keep_going(s) {
                break;
            }
            // A walk of millions of steps must not outrun the clock: past the deadline the
            // segment counts as infeasible, and the search stops at its next budget check.
            if k % steps::CLOCK_EVERY == steps::CLOCK_EVERY - 1
                && (deadline.is_some_and(|d| Instant::now() >= d) || self.budget.cancelled())
            {
                return (Verdict::Infeasible, lo + k);
            }
            let posture = if s.kind == StepKind::Enhanced { SwingPosture::Enhanced } else { SwingPosture::Normal };
            if let Err(v) = check_footstep(self.world, self.model, &st, s.foot, &s.pose, None, posture, &rules) {
                let verdict = v.obstacle().map_or(Verdict::Infeasible, Verdict::Blocked);
                return (verdict, lo + k);
            }
            st.set(s.foot, s.pose);
        }
        (Verdict::Clear, usize::MAX)
    }
}
