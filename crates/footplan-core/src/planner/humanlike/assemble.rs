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
        let stats = PlanStats {
            nodes: self.earlier_steps + self.steps.len(),
            expanded: self.segments,
            paths: self.complete.len(),
            mesh_lines: self.opts.mesh_lines,
            planning_time_ms: 0.0,
            method: Some(PlanMethod::Tree),
            ..Default::default()
        };
        for &c in self.complete.iter().take(MAX_REPORTED_PATHS) {
            let mut waypoints = vec![start_xy];
            for id in self.chain(c).into_iter().skip(1) {
                let b = self.nodes[id].stance.body();
                waypoints.push([b.x, b.y]);
            }
            plan.paths_mut().push(AlternativePath { cost: self.nodes[c].cost, best: Some(c) == self.best, waypoints });
        }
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
}
