//! The step-over manoeuvre (sections 4.3, 5.3, Fig. 6): stop short, lead with one foot, cross with
//! enhanced steps.

use super::*;

impl Search<'_> {
    /// Entry and exit coordinates of obstacle `o` along the strip a sole sweeps on `line`.
    pub(super) fn strip_extent(&self, o: usize, line: &Line, foot: Foot) -> Option<(f64, f64)> {
        let obs = &self.world.obstacles()[o];
        let r = self.p.turning_radius();
        let e = line.dir();
        let n = line.left();
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        // Clip each of five lines across the sole's width against the obstacle's triangles.
        for k in 0..5 {
            let off = foot.side() * r + (k as f64 / 4.0 - 0.5) * self.p.foot_width;
            let base = line.target + n * off;
            for tri in obs.triangles() {
                let mut t0 = f64::NEG_INFINITY;
                let mut t1 = f64::INFINITY;
                let mut empty = false;
                for (a, b) in edges(&tri) {
                    let edge = b - a;
                    let sgn = if cross(&(tri[1] - tri[0]), &(tri[2] - tri[0])) >= 0.0 { 1.0 } else { -1.0 };
                    // Inside when sgn * cross(edge, x - a) >= 0, with x = base + e t.
                    let c0 = sgn * cross(&edge, &(base - a));
                    let c1 = sgn * cross(&edge, &e);
                    if c1.abs() < 1e-15 {
                        if c0 < 0.0 {
                            empty = true;
                        }
                    } else if c1 > 0.0 {
                        t0 = t0.max(-c0 / c1);
                    } else {
                        t1 = t1.min(-c0 / c1);
                    }
                }
                if !empty && t0 < t1 {
                    lo = lo.min(t0);
                    hi = hi.max(t1);
                }
            }
        }
        (lo < hi).then_some((lo, hi))
    }

    /// Section 4.3 / 5.3 / Fig. 6: stop one step short, put the lead foot forward, cross with
    /// enhanced steps, the crossing foot turned perpendicular to the far side.
    pub(super) fn step_over(
        &mut self,
        from: NodeId,
        o: usize,
        target: &Target,
        hist: Option<NodeId>,
    ) -> Option<NodeId> {
        let p = self.p;
        let obs = self.world.obstacles()[o];
        if self.world.obstacle_type(o) != ObstacleType::StepOver || obs.height >= p.enhanced_swing_height {
            return None;
        }
        let stance = self.nodes[from].stance;
        self.segments += 1;
        self.scratch.clear();
        let mut st = stance;
        let (pivot, heading) = steps::choose_turn(&st, &target.point, &p, self.opts.goal_tolerance).ok()?;
        if let Some(pv) = pivot {
            steps::pivot_turn(&mut self.scratch, &mut st, pv, heading, &p);
        }
        let turned = self.scratch.len();
        let after_turn = st;
        let line = Line::new(target.point, heading);
        let e = line.dir();
        // Far side: the hull edge facing most along the line of motion.
        let (hull, n) = self.hull(o);
        let mut far_normal = e;
        let mut best = f64::NEG_INFINITY;
        let mut far_point = hull[0];
        for (a, b) in edges(&hull[..n]) {
            let d = b - a;
            let out = Vector2::new(d.y, -d.x).normalize();
            if out.dot(&e) > best {
                best = out.dot(&e);
                far_normal = out;
                far_point = a;
            }
        }
        let tilt = wrap_angle(far_normal.y.atan2(far_normal.x) - heading);
        let cross_heading = if tilt.abs() <= p.max_twist { wrap_angle(heading + tilt) } else { heading };
        let cross_dir = Vector2::new(cross_heading.cos(), cross_heading.sin());
        let (wlo, whi) = obs.extent_along(&cross_dir);
        if whi - wlo > p.step_over_width {
            return None;
        }
        let extents = [self.strip_extent(o, &line, Foot::Left), self.strip_extent(o, &line, Foot::Right)];
        let any = extents.iter().flatten().copied().reduce(|a, b| (a.0.min(b.0), a.1.max(b.1)))?;
        let ext = |f: Foot| extents[if f == Foot::Left { 0 } else { 1 }].unwrap_or(any);
        // The chapter leads with the foot on the side where the obstacle is farther.
        let first = if ext(Foot::Left).0 >= ext(Foot::Right).0 { Foot::Left } else { Foot::Right };
        let r = p.turning_radius();
        let half = p.foot_length / 2.0;
        // The obstacle is centred in the enhanced gap: what the gap leaves over is the margin.
        let c = self.opts.clearance.min((p.step_over_width - (whi - wlo)) / 2.0).max(0.0);
        for lead in [first, first.other()] {
            self.scratch.truncate(turned);
            st = after_turn;
            let crossing = lead.other();
            let u0 = line.u(&st.left).max(line.u(&st.right));
            let u_lead = ext(lead).0 - c - half;
            if u_lead < u0 - 1e-9 {
                continue;
            }
            let u_stop = (u_lead - p.max_step_length).max(u0);
            steps::walk(&mut self.scratch, &mut st, &line, u_stop, lead, &p);
            let lead_pose = line.foot_at(lead, u_lead, r);
            steps::push(&mut self.scratch, &mut st, lead, lead_pose, StepKind::Straight, p.normal_swing_height);
            // Crossing foot: on its own line, its back edge parallel to and clear of the far side.
            let base = line.foot_at(crossing, 0.0, r).position();
            let cross_pose = if cross_heading != heading {
                let denom = e.dot(&cross_dir);
                if denom <= 1e-6 {
                    continue;
                }
                let u = (half + c - (base - far_point).dot(&cross_dir)) / denom;
                let q = base + e * u;
                Pose2::new(q.x, q.y, cross_heading)
            } else {
                line.foot_at(crossing, ext(crossing).1 + c + half, r)
            };
            if !self.model.is_usable_step(true, lead, &lead_pose.relative(&cross_pose)) {
                continue;
            }
            steps::push(&mut self.scratch, &mut st, crossing, cross_pose, StepKind::Enhanced, p.enhanced_swing_height);
            let follow_rel = Pose2::new(0.0, lead.side() * p.stance_width, 0.0);
            if !self.model.is_usable_step(true, crossing, &follow_rel) {
                continue;
            }
            let follow = cross_pose.compose(&follow_rel);
            steps::push(&mut self.scratch, &mut st, lead, follow, StepKind::Enhanced, p.enhanced_swing_height);
            // Standing just past the far side there may be no room to turn toward the next
            // target without sweeping back over the obstacle: walk on until there is.
            let body = st.body();
            if !self.room_to_turn(&body.position()) {
                let gap = distance_to_outline(&body.position(), &obs.corners);
                let needed = p.support_half_diagonal() + self.opts.clearance - gap + 0.01;
                let away = Line::new(body.position() + body.forward() * needed, body.theta);
                steps::walk(&mut self.scratch, &mut st, &away, 0.0, crossing, &p);
            }
            self.generated += self.scratch.len();
            if self.verify(&stance, 0, self.scratch.len(), Some(o), |_| true).0 != Verdict::Clear {
                continue;
            }
            return Some(self.add_node(from, hist));
        }
        None
    }
}
