//! Branching at an obstacle (sections 3.1, 5.3, 5.4): dodge it right and left through pivots round
//! its corners, approach the goal from another side, or step over it.

use super::*;

/// The pivots of one way round an obstacle, in order (section 5.3, Fig. 8), each computed
/// when the way first needs it: most ways leave the obstacle behind at the first.
#[derive(Debug, Clone, Copy)]
pub(super) struct Pivots {
    pts: [Point2<f64>; 4],
    /// How many of `pts` are computed.
    done: usize,
    /// How many pivots the way has: one fewer than the obstacle's hull has corners.
    pub(super) len: usize,
    hull: [Point2<f64>; 4],
    n: usize,
    /// The first corner rounded, and the step to the next one in the hull's order.
    k: usize,
    step: usize,
    /// Where the way to the next pivot starts, and the side of the hull it leads along.
    from: Point2<f64>,
    dir: Vector2<f64>,
    o: usize,
    roomy: bool,
    d0: f64,
    half_width: f64,
    sign: f64,
}

impl Pivots {
    /// The first pivot (computed when the chain is made).
    pub(super) fn first(&self) -> Point2<f64> {
        self.pts[0]
    }

    /// Pivot `j`, if it has been computed.
    fn known(&self, j: usize) -> Option<Point2<f64>> {
        (j < self.done).then(|| self.pts[j])
    }

    /// Pivot `j` (< `len`), computing it and those before it if need be.
    pub(super) fn at(&mut self, s: &Search<'_>, j: usize) -> Point2<f64> {
        let obstacle = &s.world.obstacles()[self.o].corners;
        let rho_max = if self.roomy { 3.0 } else { 1.0 } * self.d0;
        while self.done <= j.min(self.len - 1) {
            let i = self.done;
            let v = self.hull[(self.k + i * self.step) % self.n];
            if i > 0 {
                self.dir = v - self.hull[(self.k + (i - 1) * self.step) % self.n];
            }
            // A roomy berth tries many radii, each candidate `rho` from the corner: the
            // obstacles near any of them are gathered once.
            let near = if self.roomy { Near::around(s, &v, rho_max) } else { Near::none() };
            let mut rho = self.d0;
            let mut chosen = None;
            while rho <= rho_max {
                let q = tangent_point(&self.from, &v, rho, self.sign, &self.dir);
                chosen.get_or_insert(q);
                if near.room_to_turn(s, &q) && segment_outline_distance(&self.from, &q, obstacle) >= self.half_width {
                    chosen = Some(q);
                    break;
                }
                rho += 0.02;
            }
            self.pts[i] = chosen.unwrap_or(v);
            self.from = self.pts[i];
            self.done += 1;
        }
        self.pts[j.min(self.len - 1)]
    }

    /// True when both ways have the same pivots, computing only until they differ.
    pub(super) fn same_as(&mut self, other: &mut Pivots, s: &Search<'_>) -> bool {
        self.len == other.len && (0..self.len).all(|j| self.at(s, j) == other.at(s, j))
    }

    /// Every pivot, computed.
    #[cfg(test)]
    pub(super) fn all(&mut self, s: &Search<'_>) -> [Point2<f64>; 4] {
        for j in 0..self.len {
            self.at(s, j);
        }
        self.pts
    }
}

#[derive(Debug, Clone, Copy)]
pub(super) enum Side {
    Right,
    Left,
}

impl Search<'_> {
    /// Branches on a hindering obstacle: right, left, over (section 3.1, 5.3, 5.4).
    pub(super) fn overcome(
        &mut self,
        from: NodeId,
        o: usize,
        target: Target,
        hist: Option<NodeId>,
        bound: Bound,
        depth: u32,
    ) {
        if self.hist_contains(hist, o) {
            // Section 5.4: meeting an obstacle twice is a local loop or deadlock.
            return;
        }
        let h = self.push_hist(hist, o);
        let here = self.nodes[from].stance.body();
        // Each side has a tight berth (`d` at its smallest) and, where that is degenerate, a
        // roomy one (grown until there is room to turn); the roomy reuses what it shares.
        let sides = [Side::Right, Side::Left].map(|side| {
            let mut tight = self.pivots(&here, o, side, &target.point, false);
            // A tight pivot less than a step from where the robot stands dodges nothing: the
            // robot would turn on the spot beside the obstacle.
            let degenerate = self.roomy_everywhere
                || tight.is_some_and(|ch| (ch.first() - here.position()).norm() < self.p.max_step_length);
            let roomy = if degenerate {
                self.pivots(&here, o, side, &target.point, true).and_then(|mut r| {
                    let twin = tight.as_mut().is_some_and(|t| t.same_as(&mut r, self));
                    (!twin).then_some(r)
                })
            } else {
                None
            };
            (side, [tight, roomy])
        });
        // The side whose way round is shorter goes first, so a good path bounds the search
        // early (ties keep the chapter's order: right, left, then over).
        let way = |c: &Option<Pivots>| {
            c.map_or(f64::INFINITY, |ch| (ch.first() - here.position()).norm() + (target.point - ch.first()).norm())
        };
        let order = if way(&sides[1].1[0]) < way(&sides[0].1[0]) { [1, 0] } else { [0, 1] };
        for (side, variants) in order.map(|i| sides[i]) {
            // What the first variant's search found at each pivot of its chain: an arrival, or
            // (`Some(None)`) that it found none.
            let mut shared: Option<(Pivots, [Option<Option<NodeId>>; 4])> = None;
            for (roomy, pivots) in variants.into_iter().enumerate() {
                let Some(mut chain) = pivots else { continue };
                let m = chain.len;
                let key = |i: usize| PivotKey {
                    obstacle: o as u32,
                    side: side as u8 | ((roomy as u8) << 1),
                    corner: i as u8,
                    target: target.id,
                };
                let mut arrivals = [None; 4];
                // True while every pivot so far is the first variant's, reached by its search.
                let mut same = shared.is_some();
                let step = |s: &mut Self,
                            chain: &mut Pivots,
                            from: NodeId,
                            hist: Option<NodeId>,
                            j: usize,
                            same: &mut bool|
                 -> Option<NodeId> {
                    let pivot = chain.at(s, j);
                    // The same corner from the same node is the same search, whichever berth
                    // named it: its answer, arrival or none, is taken over.
                    if *same
                        && let Some((c, arr)) = shared
                        && c.known(j) == Some(pivot)
                        && let Some(found) = arr[j]
                    {
                        return found;
                    }
                    *same = false;
                    s.reach_best(from, pivot, &target, hist, depth, key(j))
                };
                let first = step(self, &mut chain, from, h, 0, &mut same);
                arrivals[0] = Some(first);
                let Some(mut a) = first else {
                    if shared.is_none() {
                        shared = Some((chain, arrivals));
                    }
                    continue;
                };
                let mut next = 1;
                loop {
                    let a_hist = self.nodes[a].hist;
                    let a_stance = self.nodes[a].stance;
                    let verdict = self.evaluate(&a_stance, target);
                    if verdict == Verdict::Blocked(o) && next < m {
                        // Still in the way: round its next corner on this side first.
                        let found = step(self, &mut chain, a, a_hist, next, &mut same);
                        arrivals[next] = Some(found);
                        let Some(b) = found else { break };
                        a = b;
                        next += 1;
                        continue;
                    }
                    // What follows the first variant's own pivots was explored with it.
                    if !same {
                        self.handle(a, target, a_hist, bound, depth + 1, verdict);
                    }
                    break;
                }
                if shared.is_none() {
                    shared = Some((chain, arrivals));
                }
            }
        }
        if target.is_goal {
            self.approach_goal(from, o, &target, h, bound, depth);
        }
        if let Some(c) = self.step_over(from, o, &target, h) {
            let c_hist = self.nodes[c].hist;
            self.reach(c, target, c_hist, bound, depth + 1);
        }
    }

    /// An obstacle beside the goal may block the stance there for the heading the robot
    /// arrives with, but not for others: a person would then come in from another side. When
    /// the goal has no heading of its own and `o` is within reach of its stance, the goal is
    /// also approached along the clear headings nearest the current bearing on either side,
    /// through a point two steps short of it.
    pub(super) fn approach_goal(
        &mut self,
        from: NodeId,
        o: usize,
        target: &Target,
        hist: Option<NodeId>,
        bound: Bound,
        depth: u32,
    ) {
        // The headings the scene's validation tries for a goal without one.
        const HEADINGS: usize = crate::scene::GOAL_HEADINGS;
        let p = self.p;
        if self.goal_theta.is_some()
            || distance_to_outline(&self.goal, &self.world.obstacles()[o].corners)
                > p.arm_half_diagonal() + p.foot_length + self.opts.clearance
        {
            return;
        }
        let here = self.nodes[from].stance.body();
        let bearing = bearing(&here.position(), &self.goal);
        // The clear heading nearest the bearing turning left, and turning right.
        let mut nearest: [Option<(f64, usize)>; 2] = [None, None];
        for k in 0..HEADINGS {
            let psi = k as f64 * std::f64::consts::TAU / HEADINGS as f64;
            let st = Stance::from_body(&Pose2::new(self.goal.x, self.goal.y, psi), p.stance_width);
            if self.world.sole_overlap(&st.left).is_some()
                || self.world.sole_overlap(&st.right).is_some()
                || self.world.arms_overlap(&st.left, &st.right).is_some()
            {
                continue;
            }
            let d = wrap_angle(psi - bearing);
            let slot = &mut nearest[usize::from(d < 0.0)];
            if slot.is_none_or(|(best, _)| d.abs() < best) {
                *slot = Some((d.abs(), k));
            }
        }
        for (k, (_, idx)) in nearest.into_iter().flatten().enumerate() {
            if k == 1 && nearest[0].is_some_and(|(_, i)| i == idx) {
                continue;
            }
            let psi = idx as f64 * std::f64::consts::TAU / HEADINGS as f64;
            let point = self.goal - Vector2::new(psi.cos(), psi.sin()) * (2.0 * p.max_step_length);
            let key = PivotKey { obstacle: o as u32, side: 4, corner: idx as u8, target: target.id };
            let Some(a) = self.reach_best(from, point, target, hist, depth, key) else { continue };
            let a_hist = self.nodes[a].hist;
            let a_stance = self.nodes[a].stance;
            let verdict = self.evaluate(&a_stance, *target);
            self.handle(a, *target, a_hist, bound, depth + 1, verdict);
        }
    }

    /// Convex hull of an obstacle (drops a reflex corner), counter-clockwise from its
    /// earliest corner, as the corners are stored.
    pub(super) fn hull(&self, o: usize) -> ([Point2<f64>; 4], usize) {
        let c = self.world.obstacles()[o].corners;
        let mut pts = c;
        let mut chain = [Point2::origin(); 8];
        let n = convex_hull_into(&mut pts, &mut chain, 0.0).min(4);
        // The chain starts at the lowest point; the pivots' tie-breaks follow the stored order.
        let rank = |p: &Point2<f64>| c.iter().position(|q| q == p).unwrap_or(4);
        let first = (0..n).min_by_key(|&i| rank(&chain[i])).unwrap_or(0);
        let mut out = [Point2::origin(); 4];
        for (k, slot) in out.iter_mut().enumerate().take(n) {
            *slot = chain[(first + k) % n];
        }
        (out, n)
    }

    /// Pivot points for dodging obstacle `o` on `side` (section 5.3, Fig. 8): the first near
    /// the corner that is extreme on that side as seen from `here`, the next near its
    /// neighbour on the far side, and so on around the obstacle. Each lies where the line from
    /// the previous point touches a circle of radius `d` around its corner — `d` out along the
    /// extended side, as in Fig. 8 — so the gallery leading to it clears the corner. `d` is
    /// half the diagonal of the double-support polygon (the arms' for type 3) plus the
    /// clearance, grown where the spot leaves no room to turn or the way there grazes the
    /// obstacle.
    pub(super) fn pivots(
        &self,
        here: &Pose2,
        o: usize,
        side: Side,
        target: &Point2<f64>,
        roomy: bool,
    ) -> Option<Pivots> {
        let (hull, n) = self.hull(o);
        if n < 3 {
            return None;
        }
        let c = here.position();
        let to = target - c;
        let e = if to.norm() > 1e-9 { to.normalize() } else { here.forward() };
        let angle = |v: &Point2<f64>| {
            let d = v - c;
            cross(&e, &d).atan2(e.dot(&d))
        };
        let mut k = 0;
        for i in 1..n {
            let better = match side {
                Side::Right => angle(&hull[i]) < angle(&hull[k]),
                Side::Left => angle(&hull[i]) > angle(&hull[k]),
            };
            if better {
                k = i;
            }
        }
        // On round it keeping it on the same hand: counter-clockwise (the hull's order) when
        // passing on its right, clockwise on its left. (The neighbour farther along the line
        // of sight is not always that one: seen end-on, a thin bar's far neighbour lies across
        // its near end, and rounding toward it cuts along the side facing the robot.)
        let step = match side {
            Side::Right => 1,
            Side::Left => n - 1,
        };
        let tall = self.world.obstacle_type(o) == ObstacleType::Tall;
        let d0 = if tall { self.p.arm_half_diagonal() } else { self.p.support_half_diagonal() } + self.opts.clearance;
        let half_width = if tall { self.p.arm_span / 2.0 } else { (self.p.stance_width + self.p.foot_width) / 2.0 };
        let sign = match side {
            Side::Right => -1.0,
            Side::Left => 1.0,
        };
        let mut chain = Pivots {
            pts: [Point2::origin(); 4],
            done: 0,
            len: n - 1,
            hull,
            n,
            k,
            step,
            from: c,
            dir: hull[k] - c,
            o,
            roomy,
            d0,
            half_width,
            sign,
        };
        chain.at(self, 0);
        Some(chain)
    }

    /// The feet's and the arms' turning radii with the clearance.
    fn turning_radii(&self) -> (f64, f64) {
        (self.p.support_half_diagonal() + self.opts.clearance, self.p.arm_half_diagonal() + self.opts.clearance)
    }

    /// How near obstacle `i` may come to a spot where the robot turns.
    fn turn_limit(&self, i: usize) -> f64 {
        let (feet, arms) = self.turning_radii();
        if self.world.obstacle_type(i) == ObstacleType::Tall { arms } else { feet }
    }

    /// True when a robot standing at `q` can turn on the spot: no obstacle within the feet's
    /// turning radius, no type-3 obstacle within the arms'.
    pub(super) fn room_to_turn(&self, q: &Point2<f64>) -> bool {
        let (feet, arms) = self.turning_radii();
        let reach = feet.max(arms);
        let lo = Point2::new(q.x - reach, q.y - reach);
        let hi = Point2::new(q.x + reach, q.y + reach);
        let mut clear = true;
        self.world.for_each_in_box(&lo, &hi, |i| {
            if clear && distance_to_outline(q, &self.world.obstacles()[i].corners) < self.turn_limit(i) {
                clear = false;
            }
        });
        clear
    }
}

/// The obstacles near one point, gathered once for many [`Search::room_to_turn`] tests within
/// a radius of it, each with its box and its limit; when there are too many to keep here
/// (`overflow`), the tests ask the index.
struct Near {
    items: [(u32, [f64; 4], f64); Near::CAP],
    len: usize,
    overflow: bool,
}

impl Near {
    const CAP: usize = 32;
    /// A box this much farther than the limit certainly clears it, whatever the rounding of
    /// the exact distance.
    const SURE: f64 = 1e-9;

    /// Gathers nothing: every test asks the index.
    fn none() -> Near {
        Near { items: [(0, [0.0; 4], 0.0); Near::CAP], len: 0, overflow: true }
    }

    fn around(s: &Search<'_>, centre: &Point2<f64>, radius: f64) -> Near {
        let (feet, arms) = s.turning_radii();
        let r = radius + feet.max(arms);
        let mut near = Near { items: [(0, [0.0; 4], 0.0); Near::CAP], len: 0, overflow: false };
        let (lo, hi) = (Point2::new(centre.x - r, centre.y - r), Point2::new(centre.x + r, centre.y + r));
        s.world.for_each_in_box(&lo, &hi, |i| {
            if near.len == Near::CAP {
                near.overflow = true;
                return;
            }
            let (blo, bhi) = s.world.obstacles()[i].aabb();
            near.items[near.len] = (i as u32, [blo.x, blo.y, bhi.x, bhi.y], s.turn_limit(i));
            near.len += 1;
        });
        near
    }

    /// [`Search::room_to_turn`] for a `q` within the gathered radius: the exact distance only
    /// where the obstacle's box comes within its limit (the outline lies inside the box).
    fn room_to_turn(&self, s: &Search<'_>, q: &Point2<f64>) -> bool {
        if self.overflow {
            return s.room_to_turn(q);
        }
        self.items[..self.len].iter().all(|&(i, b, limit)| {
            let dx = (b[0] - q.x).max(q.x - b[2]).max(0.0);
            let dy = (b[1] - q.y).max(q.y - b[3]).max(0.0);
            let sure = limit + Near::SURE;
            dx * dx + dy * dy >= sure * sure
                || distance_to_outline(q, &s.world.obstacles()[i as usize].corners) >= limit
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A thin bar whose near end is seen almost edge-on: its left-most corner, as seen from the
    /// robot, is the near end's lower one, whose neighbour farther along the line of sight lies on
    /// the side facing the robot. Dodged on the left, the pivots must go round the near end and
    /// along the far side, keeping the bar on the right.
    #[test]
    fn dodging_on_the_left_rounds_the_obstacle_clockwise() {
        let bar =
            crate::scene::Obstacle::new(1, [[0.5, 1.0], [1.5, 1.0], [1.54, 1.06], [0.54, 1.06]], 0.3).expect("bar");
        let scene = Scene::new(
            None,
            Pose2::new(0.0, 0.0, std::f64::consts::FRAC_PI_4),
            crate::scene::Goal::new(4.0, 4.0, None),
            vec![bar],
        )
        .expect("scene");
        let p = WalkingParams::example();
        let world = CollisionWorld::new(&scene, &p);
        let opts = PlanOptions::default();
        let leg = Leg::to_goal(&scene, Stance::from_body(&scene.start, p.stance_width));
        let s = Search::new(&world, &p, &opts, &leg, Instant::now());
        let mut left = s.pivots(&scene.start, 0, Side::Left, &scene.goal.position(), false).expect("pivots");
        assert_eq!(left.len, 3);
        // Computed as the way needs them, the pivots are those of the whole chain at once.
        let first = left.first();
        let chain = left.all(&s);
        assert_eq!(chain[0], first);
        // Each pivot beside the corner it rounds: the near end's lower, its upper, then the far
        // end's upper corner (corners 0, 3, 2 as stored).
        let (corners, _) = s.hull(0);
        let nearest =
            |q: &Point2<f64>| (0..4).min_by(|&a, &b| (corners[a] - q).norm().total_cmp(&(corners[b] - q).norm()));
        assert_eq!(chain[..3].iter().map(nearest).collect::<Vec<_>>(), [Some(0), Some(3), Some(2)], "{chain:?}");
        assert!(chain[0].x < 0.5 && chain[1].y > 1.06 && chain[2].y > 1.06, "{chain:?}");
        // On the right the way goes round the far end instead.
        let right = s.pivots(&scene.start, 0, Side::Right, &scene.goal.position(), false).expect("pivots").all(&s);
        assert!(right[0].y < 1.0 && right[1].x > 1.54, "{right:?}");
    }
}
