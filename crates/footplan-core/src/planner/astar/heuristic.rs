//! The A*'s cost-to-go estimate in steps: the 2D route's distance around the inflated
//! obstacles (or the straight distance), divided by the farthest the body moves per unit of
//! step cost, a bound from the goal heading, and a free-floor table: for a goal without a
//! heading `freespace`'s, which charges turning towards the goal, short side steps and the
//! close; for a goal with one `headed`'s, which also knows the goal heading relative to the
//! support foot (walking there and then facing about costs both). The largest of these
//! admissible bounds is used.

use nalgebra::Point2;

use crate::footstep::{Stance, StepKind};
use crate::geometry::{Foot, wrap_angle};
use crate::planner::astar::freespace::FreeTable;
use crate::planner::astar::headed::HeadTable;
use crate::planner::astar::{AStarHeuristic, AStarMode, AStarOptions};
use crate::robot::WalkingParams;
use crate::route::{Margins, Route, RouteOptions};
use crate::scene::Scene;

/// The estimate of one search: built once, asked for every generated state.
pub(super) struct Heuristic {
    route: Option<Route>,
    goal: Point2<f64>,
    goal_theta: Option<f64>,
    /// How far the final heading may miss the goal's, radians.
    heading_tolerance: f64,
    tolerance: f64,
    /// Amortised body-centre displacement per unit of step cost (`state::amortised_rate`).
    rate: f64,
    /// The cost charged to the start as the "last step" (`state::amortised_rate`).
    c_root: f64,
    /// Greedy best-first: no admissibility to keep, and the last-step credit would draw the
    /// search to dear steps, so it is left out.
    greedy: bool,
    /// Largest body-heading change of one step, radians.
    max_turn: f64,
    /// The free-floor table (`freespace`), for a goal without a heading.
    free: Option<std::sync::Arc<FreeTable>>,
    /// The free-floor table with the goal heading (`headed`), for a goal with a heading.
    head: Option<std::sync::Arc<HeadTable>>,
}

/// Passing margins of the body centre that no legal stance undercuts (as far as the route's
/// lower bound needs them). A stance's soles span `foot_length` along its heading and
/// `stance_width + foot_width` across it, and its arm band `foot_length` by `arm_span`; a
/// robot may pass an obstacle with either side of that footprint toward it — side-stepping
/// through a gap presents its depth, not its width — so the body centre comes within half the
/// footprint's smaller extent of a low obstacle, and of a tall one within half the smaller
/// extent of soles and arms together. Wider margins (walking by, or the route's default berths
/// with the turning radius) would overestimate where the robot squeezes by sideways.
pub(super) fn passing_margins(p: &WalkingParams) -> Margins {
    let across = p.stance_width + p.foot_width;
    let low = p.foot_length.min(across) / 2.0;
    let tall = p.foot_length.min(across.max(p.arm_span)) / 2.0;
    Margins { low, tall: tall.max(low) }
}

impl Heuristic {
    /// The estimate for `scene`; the route is planned when `opts.heuristic` asks for it, and
    /// any route failure (a budget, an enclosure it may have misjudged) falls back to the
    /// straight distance, which is always a lower bound.
    pub(super) fn new(scene: &Scene, p: &WalkingParams, opts: &AStarOptions, rate: (f64, f64), max_turn: f64) -> Self {
        let route = (opts.heuristic == AStarHeuristic::Route)
            .then(|| {
                let ro = RouteOptions {
                    margins: passing_margins(p),
                    timeout_ms: opts.timeout_ms,
                    ..RouteOptions::for_params(p)
                };
                Route::plan(scene, p, &ro).ok()
            })
            .flatten();
        Self {
            route,
            goal: scene.goal.position(),
            goal_theta: scene.goal.theta,
            tolerance: opts.goal_tolerance,
            heading_tolerance: opts.heading_tolerance,
            rate: rate.0,
            c_root: rate.1,
            greedy: opts.mode == AStarMode::Greedy,
            max_turn,
            free: None,
            head: None,
        }
    }

    /// Adds the free-floor table to the estimate (the larger of the bounds is used).
    pub(super) fn set_free(&mut self, table: std::sync::Arc<FreeTable>) {
        self.free = Some(table);
    }

    /// Adds the free-floor table of a goal with a heading (`headed`).
    pub(super) fn set_head(&mut self, table: std::sync::Arc<HeadTable>) {
        self.head = Some(table);
    }

    /// The free-floor table in use.
    #[cfg(test)]
    pub(super) fn free_table(&self) -> Option<&FreeTable> {
        self.free.as_deref()
    }

    /// True when the free-floor table is in use.
    pub(super) fn has_free(&self) -> bool {
        self.free.is_some() || self.head.is_some()
    }

    /// The amortised rate and the start's last-step charge (`state::amortised_rate`).
    pub(super) fn rate(&self) -> (f64, f64) {
        (self.rate, self.c_root)
    }

    /// True when the route field is in use.
    pub(super) fn has_route(&self) -> bool {
        self.route.is_some()
    }

    /// The cost the distance bound charges for the step that put the support foot down:
    /// its cost, or `c_root` at the start (`last` = `None`).
    pub(super) fn last_cost(&self, last: Option<StepKind>) -> f64 {
        if self.greedy {
            return 0.0;
        }
        match last {
            Some(k) if k != StepKind::Initial => f64::from(k.cost()),
            _ => self.c_root,
        }
    }

    /// Body displacement that future steps of total cost `cost` can achieve after a last step
    /// costing `last` (see `eval`).
    pub(super) fn reach(&self, cost: f64, last: f64) -> f64 {
        self.rate * (cost + last / 2.0)
    }

    /// Admissible cost-to-go in steps from `st`, whose support foot was put
    /// down by a step of kind `last` (`None` or `Initial` at the start): the larger of a
    /// distance and a heading bound.
    ///
    /// Distance: after a step `a` placed from stance foot P with the swing foot coming from Q,
    /// the body centre (midpoint of the soles) moves by `D(b, a) = |Q' − Q| / 2`, where
    /// Q' − P = `a` and Q − P is the inverse of the step `b` that put P down (or the
    /// side-by-side offset at the start). `rate` bounds `D(b, a)` by `rate · (c(b) + c(a)) / 2`
    /// (`state::amortised_rate`), so future steps of total cost C move the body at most
    /// `rate · (C + c_last / 2)`: C ≥ ℓ / `rate` − `c_last` / 2 for a body path of length ℓ. The
    /// body must come within the tolerance of the goal along a path no shorter than the
    /// straight line and — with the route — no shorter than the route's cost-to-go around
    /// the obstacles inflated by [`passing_margins`] (a lower bound of the shortest such
    /// path, `docs/route.md`; a step over a bar is charged one step length, below the
    /// enhanced step's cost). Where the route has no estimate (the body inside an inflated
    /// outline) the straight distance stands in. Consistency of the straight form: an edge
    /// of cost c(a) lowers ℓ / `rate` by at most (c(b) + c(a)) / 2 and the `c_last` term
    /// rises from c(b) / 2 to c(a) / 2, so h drops by at most c(a).
    ///
    /// Heading: the body heading changes by at most `max_turn` per step, and a step that
    /// changes it rotates the swing foot, so it costs 2 or more: facing a goal heading Δ away
    /// costs at least 2|Δ| / `max_turn` (consistent likewise).
    ///
    /// The route form is admissible but need not be consistent on the lattice, so the search
    /// reopens a closed state reached more cheaply.
    ///
    /// Free floor: the table of `freespace` at the goal's position in the frame of the support
    /// foot `support` (goal without a heading), or of `headed` at its position and relative
    /// heading (goal with one); either is a lower bound on any floor (their module docs).
    pub(super) fn eval(&self, st: &Stance, support: Foot, last: Option<StepKind>) -> f64 {
        self.eval_above(st, support, last, 0.0, f64::INFINITY)
    }

    /// [`Heuristic::eval`], except that when `g` plus the bounds other than the route's
    /// already exceeds `limit`, those bounds are returned without asking the route: the caller
    /// only needs to know that `g + h` exceeds `limit` (it does; the route only raises `h`).
    pub(super) fn eval_above(&self, st: &Stance, support: Foot, last: Option<StepKind>, g: f64, limit: f64) -> f64 {
        // The body's position (as `Stance::body` computes it); its heading only for a goal
        // heading (two `fmod` calls).
        let here = Point2::new((st.left.x + st.right.x) / 2.0, (st.left.y + st.right.y) / 2.0);
        let straight = (here - self.goal).norm();
        let last = self.last_cost(last);
        let by_distance = |d: f64| ((d - self.tolerance) / self.rate - last / 2.0).max(0.0);
        let by_heading = self.goal_theta.map_or(0.0, |t| {
            2.0 * (wrap_angle(t - st.body().theta).abs() - self.heading_tolerance).max(0.0) / self.max_turn
        });
        let by_free = match (&self.free, &self.head, self.goal_theta) {
            (Some(t), _, _) => t.eval(&st.foot(support), support, &self.goal),
            (None, Some(t), Some(theta)) => t.eval(&st.foot(support), support, &self.goal, theta),
            _ => 0.0,
        };
        let others = by_heading.max(by_free);
        let Some(route) = &self.route else { return by_distance(straight).max(others) };
        let without_route = by_distance(straight).max(others);
        if g + without_route > limit {
            return without_route;
        }
        let d = route.cost_to_go(&here).map_or(straight, |c| c.max(straight));
        by_distance(d).max(others)
    }
}
