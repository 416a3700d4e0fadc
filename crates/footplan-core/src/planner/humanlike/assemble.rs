//! Plan assembly: the best path (or its shortcut), the alternatives, the statistics.

use super::*;

impl Search<'_> {
    pub(super) fn finish(
        self,
        start_xy: [f64; 2],
        start: Stance,
        shortcut: Option<(Vec<Footstep>, u32, Vec<[f64; 2]>)>,
    ) -> Plan {
        let mut plan = PlanBuilder::new("humanlike", &self.p);
        let alternatives = self.complete.iter().fold(0u64, |w, &c| w.saturating_add(self.nodes[c].ways));
        let stats = PlanStats {
            nodes: self.earlier_steps + self.steps.len(),
            expanded: self.segments,
            paths: self.complete.len(),
            alternatives: Some(usize::try_from(alternatives).unwrap_or(usize::MAX)),
            mesh_lines: self.opts.mesh_lines,
            planning_time_ms: 0.0,
            method: Some(PlanMethod::Tree),
            ..Default::default()
        };
        for &c in self.complete.iter().take(MAX_REPORTED_PATHS) {
            let waypoints = self.waypoints(start_xy, c, None);
            plan.paths_mut().push(AlternativePath { cost: self.nodes[c].cost, best: Some(c) == self.best, waypoints });
        }
        self.list_converged(start_xy, plan.paths_mut());
        if let Some(b) = self.best {
            let footsteps = plan.found(&start, self.nodes[b].cost);
            match shortcut {
                Some((steps, cost, waypoints)) => {
                    footsteps.extend(steps);
                    plan.set_cost(cost);
                    if let Some(best) = plan.paths_mut().iter_mut().find(|a| a.best) {
                        best.cost = cost;
                        best.waypoints = waypoints;
                    }
                }
                None => {
                    for id in self.chain(b) {
                        let n = self.nodes[id];
                        footsteps.extend_from_slice(&self.steps[n.steps_start as usize..n.steps_end as usize]);
                    }
                }
            }
        }
        plan.finish(&self.budget, stats)
    }

    /// Body-centre waypoints from the start to `end`; with `after`, the way on from that node
    /// (a pivot's kept arrival) along `end`'s chain instead.
    fn waypoints(&self, start_xy: [f64; 2], end: NodeId, after: Option<(NodeId, NodeId)>) -> Vec<[f64; 2]> {
        let mut out = vec![start_xy];
        let body = |id: NodeId| {
            let b = self.nodes[id].stance.body();
            [b.x, b.y]
        };
        match after {
            None => out.extend(self.chain(end).into_iter().skip(1).map(body)),
            Some((kept, merged)) => {
                out.extend(self.chain(merged).into_iter().skip(1).map(body));
                let on = self.chain(end);
                let from = on.iter().position(|&id| id == kept).map_or(on.len(), |i| i + 1);
                out.extend(on[from..].iter().map(|&id| body(id)));
            }
        }
        out
    }

    /// Lists each alternative merged on a pivot (section 5.6) once, spliced onto the cheapest
    /// complete path through the arrival it lost to, so a plot shows every way the tree found;
    /// the combinations are counted in `stats.alternatives`, not listed.
    fn list_converged(&self, start_xy: [f64; 2], out: &mut Vec<AlternativePath>) {
        if self.converged.is_empty() || out.len() >= MAX_REPORTED_PATHS {
            return;
        }
        // The cheapest complete path through each node of the complete paths.
        let mut through: Vec<Option<NodeId>> = vec![None; self.nodes.len()];
        for &c in &self.complete {
            let cost = self.nodes[c].cost;
            for id in self.chain(c) {
                let slot = &mut through[id.index()];
                if slot.is_none_or(|b| cost < self.nodes[b].cost) {
                    *slot = Some(c);
                }
            }
        }
        for &(kept, merged) in &self.converged {
            if out.len() >= MAX_REPORTED_PATHS {
                break;
            }
            let Some(end) = through[kept.index()] else { continue };
            let cost = self.nodes[end].cost - self.nodes[kept].cost + self.nodes[merged].cost;
            let waypoints = self.waypoints(start_xy, end, Some((kept, merged)));
            out.push(AlternativePath { cost, best: false, waypoints });
        }
    }
}
