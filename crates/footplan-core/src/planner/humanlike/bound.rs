//! Search and bound: reach a target from a node, prune by the admissible bound, record arrivals,
//! and keep only the cheapest way to a pivot (section 5.6).

use super::*;

impl Search<'_> {
    /// Admissible lower bound on the cost of walking `extra` metres beyond `from`–`to`: each
    /// step costs at least 1 and moves the body centre at most one maximum step length.
    pub(super) fn lower_bound(&self, from: &Pose2, to: &Point2<f64>, extra: f64) -> u32 {
        let d = (to - from.position()).norm() + extra - self.opts.goal_tolerance;
        if d <= 0.0 { 0 } else { (d / self.p.max_step_length).ceil().min(u32::MAX as f64 / 2.0) as u32 }
    }

    /// Branch and bound: a node is pruned when its cost plus the bound to the goal — through
    /// every target still pending — cannot beat the best complete path, or, inside the search
    /// for the cheapest way to a pivot, cannot beat the best arrival there.
    pub(super) fn pruned_by_bound(&self, node: &Node, target: &Target, bound: Bound) -> bool {
        if self.opts.search != SearchMode::BranchAndBound {
            return false;
        }
        let body = node.stance.body();
        if let Some(b) = self.best
            && node.cost + self.lower_bound(&body, &target.point, target.rest) >= self.nodes[b].cost
        {
            return true;
        }
        match bound {
            Bound::Global => false,
            Bound::Group(g) => {
                let (point, best) = self.groups[g];
                best.is_some_and(|best| node.cost + self.lower_bound(&body, &point, 0.0) >= best)
            }
        }
    }

    /// Explores every way from node `from` to `target`, recording arrivals.
    pub(super) fn reach(&mut self, from: NodeId, target: Target, hist: Option<NodeId>, bound: Bound, depth: u32) {
        if depth > MAX_DEPTH || self.out_of_budget() {
            return;
        }
        let node = self.nodes[from];
        if self.pruned_by_bound(&node, &target, bound) {
            return;
        }
        let verdict = self.evaluate(&node.stance, target);
        self.handle(from, target, hist, bound, depth, verdict);
    }

    pub(super) fn handle(
        &mut self,
        from: NodeId,
        target: Target,
        hist: Option<NodeId>,
        bound: Bound,
        depth: u32,
        verdict: Verdict,
    ) {
        match verdict {
            Verdict::Clear => {
                let id = self.add_node(from, hist);
                self.arrive(id, target, bound);
            }
            Verdict::Blocked(o) => self.overcome(from, o, target, hist, bound, depth),
            Verdict::Infeasible => {}
        }
    }

    pub(super) fn add_node(&mut self, parent: NodeId, hist: Option<NodeId>) -> NodeId {
        let par = self.nodes[parent];
        let mut stance = par.stance;
        let start = self.steps.len() as u32;
        let mut cost = par.cost;
        for s in &self.scratch {
            stance.set(s.foot, s.pose);
            cost += s.cost;
        }
        self.steps.extend_from_slice(&self.scratch);
        self.nodes.push(Node {
            parent: Some(parent),
            stance,
            cost,
            steps_start: start,
            steps_end: self.steps.len() as u32,
            hist,
            ways: par.ways,
        })
    }

    pub(super) fn arrive(&mut self, id: NodeId, target: Target, bound: Bound) {
        let cost = self.nodes[id].cost;
        if target.is_goal {
            self.complete.push(id);
            if self.best.is_none_or(|b| cost < self.nodes[b].cost) {
                self.best = Some(id);
            }
        } else {
            self.arrivals.push(id);
        }
        if let Bound::Group(g) = bound {
            let best = &mut self.groups[g].1;
            *best = Some(best.map_or(cost, |b| b.min(cost)));
        }
    }

    /// Section 5.6: of all alternatives that reach `pivot`, only the cheapest continues.
    ///
    /// With `merge_pivots`, the same rule holds across the whole tree: an arrival at the same
    /// corner of the same obstacle, rounded on the same side toward the same target, that is
    /// not cheaper than an earlier one is pruned — the chapter's argument that converging
    /// paths have similar descendants, and what keeps large rooms from exploding.
    pub(super) fn reach_best(
        &mut self,
        from: NodeId,
        pivot: Point2<f64>,
        then: &Target,
        hist: Option<NodeId>,
        depth: u32,
        key: PivotKey,
    ) -> Option<NodeId> {
        let mark = self.arrivals.len();
        self.groups.push((pivot, None));
        let g = self.groups.len() - 1;
        self.reach(
            from,
            Target::via(pivot, key.id(), then, self.early_close * self.p.max_step_length),
            hist,
            Bound::Group(g),
            depth + 1,
        );
        self.groups.pop();
        let best = self.arrivals[mark..].iter().copied().min_by_key(|&a| self.nodes[a].cost);
        if let Some(best) = best {
            // The others converge here and have the best one's descendants: they count on in
            // its tally, and are kept to be listed spliced onto its completions.
            let mut ways = 0u64;
            for &a in &self.arrivals[mark..] {
                ways = ways.saturating_add(self.nodes[a].ways);
                if a != best {
                    self.converged.push((best, a));
                }
            }
            self.nodes[best].ways = ways;
        }
        self.arrivals.truncate(mark);
        let best = best?;
        if self.opts.merge_pivots {
            let cost = self.nodes[best].cost;
            match self.merged.entry(key) {
                std::collections::hash_map::Entry::Occupied(mut e) => {
                    if *e.get() <= cost {
                        return None;
                    }
                    e.insert(cost);
                }
                std::collections::hash_map::Entry::Vacant(e) => {
                    e.insert(cost);
                }
            }
        }
        Some(best)
    }
}
