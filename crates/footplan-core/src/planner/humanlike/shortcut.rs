//! The shortcut pass: walk the best path again heading straight for later waypoints in clear view.

use super::*;

impl Search<'_> {
    /// Walks the best path again as a person who can see past a corner would: from each of
    /// its waypoints, straight for any later waypoint in clear view, keeping the cheapest way
    /// to every waypoint (a shortest path over the waypoints, the tree's own segments included).
    /// Returns the footsteps, cost and waypoints when that is cheaper, else `None`.
    pub(super) fn shortcut(&mut self, best: NodeId) -> Option<(Vec<Footstep>, u32, Vec<[f64; 2]>)> {
        /// One way to stand at a waypoint other than the tree's own: where, at what cost, and
        /// how — the tree's path up to waypoint `left`, then `steps` through `waypoints`.
        struct Way {
            stance: Stance,
            cost: u32,
            left: usize,
            steps: Vec<Footstep>,
            waypoints: Vec<[f64; 2]>,
        }
        let ids = self.chain(best);
        let k = ids.len();
        let body = |st: &Stance| {
            let b = st.body();
            [b.x, b.y]
        };
        // Per waypoint: the tree's own arrival (node `ids[i]`, whose next segment may be a
        // step-over only the tree can replay) and the cheapest arrival by any other way.
        let mut other: Vec<Option<Way>> = (0..k).map(|_| None).collect();
        for i in 0..k - 1 {
            // The time budget covers the whole call: past it, the tree's own path stands.
            if self.budget.past_deadline() {
                return None;
            }
            // The tree's arrival at `i` may head for any waypoint after `i + 1` (its own next
            // segment is the tree's); another arrival may head for any later waypoint.
            let node = self.nodes[ids[i]];
            let sources = [
                Some((node.stance, node.cost, i + 2, false)),
                other[i].as_ref().map(|w| (w.stance, w.cost, i + 1, true)),
            ];
            for (stance, cost, first, via_other) in sources.into_iter().flatten() {
                for j in first..k.min(i + 1 + SHORTCUT_WINDOW) {
                    let goal = j == k - 1;
                    let point = if goal { self.goal } else { self.nodes[ids[j]].stance.body().position() };
                    if self.evaluate(&stance, Target { point, is_goal: goal, id: 0, rest: 0.0 }) != Verdict::Clear {
                        continue;
                    }
                    let mut st = stance;
                    let mut c = cost;
                    for f in &self.scratch {
                        st.set(f.foot, f.pose);
                        c += f.cost;
                    }
                    let better = other[j].as_ref().is_none_or(|o| c < o.cost) && c < self.nodes[ids[j]].cost;
                    if better {
                        let (left, mut steps, mut waypoints) = match other[i].as_ref().filter(|_| via_other) {
                            Some(w) => (w.left, w.steps.clone(), w.waypoints.clone()),
                            None => (i, Vec::new(), Vec::new()),
                        };
                        steps.extend_from_slice(&self.scratch);
                        waypoints.push(body(&st));
                        other[j] = Some(Way { stance: st, cost: c, left, steps, waypoints });
                    }
                }
            }
            // Another arrival no cheaper than the tree's own is of no use.
            if other[i + 1].as_ref().is_some_and(|o| o.cost >= self.nodes[ids[i + 1]].cost) {
                other[i + 1] = None;
            }
        }
        let done = other[k - 1].take()?;
        // The tree's path up to where the way left it, then the way.
        let mut steps = Vec::new();
        let mut waypoints = Vec::new();
        for &id in &ids[..=done.left] {
            let n = self.nodes[id];
            steps.extend_from_slice(&self.steps[n.steps_start as usize..n.steps_end as usize]);
            waypoints.push(body(&n.stance));
        }
        steps.extend(done.steps);
        waypoints.extend(done.waypoints);
        (done.cost < self.nodes[best].cost).then_some((steps, done.cost, waypoints))
    }
}
