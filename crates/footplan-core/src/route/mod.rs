//! The 2D route: the shortest way for the robot's body centre from start to goal around the
//! obstacles inflated by type, as a cost-to-go field and as a polyline of corners.
//!
//! Obstacles that are not steppable are inflated by [`Margins`] — type 1 and 2 by the stance's
//! turning radius `hypot(stance_width/2 + foot_width/2, foot_length/2)`, type 3 by `arm_span/2`
//! — and block the route; steppable type-1 obstacles (low and narrow enough) are inflated the
//! same way but only cost [`RouteOptions::step_over_penalty`] metres per crossing. The search is
//! an A* over a lazily rasterised grid rooted at the goal (see `docs/route.md` for the method
//! and its measurements), bounded by a node and a time budget. When the goal cannot be
//! reached, [`RouteError::Enclosed`] names the obstacles that wall it (or the start) in.
//!
//! [`walkable`] is the batch tool's conservative "a person walks through" test (issue 9), and
//! [`guided`] the prototype of the guided fallback's intermediate targets.
//!
//! ```
//! use footplan_core::{robot::WalkingParams, route::{Route, RouteOptions}, scene::Scene};
//! let scene = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":3,"y":0},
//!   "obstacles":[{"id":1,"corners":[[1.3,-0.6],[1.7,-0.6],[1.7,0.6],[1.3,0.6]],"height":1.0}]}"#).unwrap();
//! let p = WalkingParams::example();
//! let route = Route::plan(&scene, &p, &RouteOptions::for_params(&p)).unwrap();
//! assert!(route.corners().len() >= 3); // it bends around the box
//! assert!(route.length() > 3.0);
//! let h = route.cost_to_go(&scene.start.position()).unwrap();
//! assert!(h <= route.length() + 1e-9 && h >= 3.0);
//! ```

mod grid;
pub mod guided;
mod walkable;

use nalgebra::{Point2, Vector2};

use crate::robot::WalkingParams;
use crate::scene::{Obstacle, ObstacleType, Scene};

pub use walkable::{WALKABLE_CELL, WALKABLE_EXTRA, walkable};

/// Worst ratio of the 8-connected grid metric to the Euclidean length of the same
/// displacement, `1 / cos(22.5°)`: grid distances are divided by it to stay below routes.
///
/// ```
/// assert!((footplan_core::route::OCTILE_FACTOR - 1.0823922).abs() < 1e-6);
/// ```
pub const OCTILE_FACTOR: f64 = 1.082_392_200_292_393_9;

/// How far each obstacle type is inflated, metres.
///
/// ```
/// use footplan_core::{robot::WalkingParams, route::Margins};
/// let p = WalkingParams::example();
/// let m = Margins::berths(&p);
/// assert!((m.low - p.support_half_diagonal()).abs() < 1e-12);
/// assert!(m.tall >= p.arm_span / 2.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Margins {
    /// Types 1 and 2 (the feet are what may touch them).
    pub low: f64,
    /// Type 3 (the arms may touch them too).
    pub tall: f64,
}

impl Margins {
    /// The planner's berths: the stance's turning radius
    /// `hypot(stance_width/2 + foot_width/2, foot_length/2)` for types 1–2, `arm_span/2` (at
    /// least the former) for type 3.
    ///
    /// ```
    /// let p = footplan_core::robot::WalkingParams::example();
    /// assert!(footplan_core::route::Margins::berths(&p).tall > 0.0);
    /// ```
    pub fn berths(p: &WalkingParams) -> Margins {
        let low = p.support_half_diagonal();
        Margins { low, tall: (p.arm_span / 2.0).max(low) }
    }

    /// The margin for an obstacle of type `t`.
    ///
    /// ```
    /// use footplan_core::{route::Margins, scene::ObstacleType};
    /// let m = Margins { low: 0.1, tall: 0.3 };
    /// assert_eq!(m.of(ObstacleType::StepOver), 0.1);
    /// assert_eq!(m.of(ObstacleType::Tall), 0.3);
    /// ```
    pub fn of(&self, t: ObstacleType) -> f64 {
        if t == ObstacleType::Tall { self.tall } else { self.low }
    }
}

/// True when obstacle `o` can be stepped over by the robot: type 1 and no wider than
/// `step_over_width` across its narrowest direction (an edge normal of its outline).
///
/// ```
/// use footplan_core::{robot::WalkingParams, route::is_steppable, scene::Obstacle};
/// let p = WalkingParams::example();
/// let bar = Obstacle::new(1, [[0.0, 0.0], [1.0, 0.0], [1.0, 0.05], [0.0, 0.05]], 0.05).unwrap();
/// let slab = Obstacle::new(2, [[0.0, 0.0], [1.0, 0.0], [1.0, 0.5], [0.0, 0.5]], 0.05).unwrap();
/// assert!(is_steppable(&bar, &p) && !is_steppable(&slab, &p));
/// ```
pub fn is_steppable(o: &Obstacle, p: &WalkingParams) -> bool {
    if o.classify(p) != ObstacleType::StepOver {
        return false;
    }
    let width = o
        .edges()
        .iter()
        .filter_map(|(a, b)| {
            let d = b - a;
            let n = d.norm();
            (n > 0.0).then(|| {
                let (lo, hi) = o.extent_along(&(Vector2::new(-d.y, d.x) / n));
                hi - lo
            })
        })
        .fold(f64::INFINITY, f64::min);
    width <= p.step_over_width
}

/// Distance from `q` to the obstacle's outline (0 inside).
///
/// ```
/// use footplan_core::{route::distance_to_obstacle, scene::Obstacle};
/// use nalgebra::Point2;
/// let o = Obstacle::new(1, [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], 0.3).unwrap();
/// assert_eq!(distance_to_obstacle(&o, &Point2::new(0.5, 0.5)), 0.0);
/// assert!((distance_to_obstacle(&o, &Point2::new(2.0, 0.5)) - 1.0).abs() < 1e-12);
/// ```
pub fn distance_to_obstacle(o: &Obstacle, q: &Point2<f64>) -> f64 {
    if o.contains_point(q) {
        return 0.0;
    }
    o.edges().iter().map(|(a, b)| segment_distance(a, b, q)).fold(f64::INFINITY, f64::min)
}

fn segment_distance(a: &Point2<f64>, b: &Point2<f64>, q: &Point2<f64>) -> f64 {
    let d = b - a;
    let len2 = d.norm_squared();
    let t = if len2 > 0.0 { ((q - a).dot(&d) / len2).clamp(0.0, 1.0) } else { 0.0 };
    (q - (a + d * t)).norm()
}

/// Options of [`Route::plan`].
///
/// ```
/// let p = footplan_core::robot::WalkingParams::example();
/// let o = footplan_core::route::RouteOptions::for_params(&p);
/// assert_eq!(o.resolution, 0.05);
/// assert!(o.validate().is_ok());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct RouteOptions {
    /// Inflation per obstacle type.
    pub margins: Margins,
    /// Grid spacing, metres: the finest used. Start and goal more than 700 spacings apart get
    /// a coarser grid (up to 0.7 × `margins.low`), and no grid exceeds [`MAX_GRID_NODES`].
    pub resolution: f64,
    /// Extra cost, metres, of entering an inflated steppable obstacle (stepping over it).
    pub step_over_penalty: f64,
    /// Keep searching until every point whose route is at most this much longer than the
    /// start's is settled (exact field in a corridor around the route), metres.
    pub corridor: f64,
    /// Stop after expanding this many grid nodes.
    pub max_nodes: usize,
    /// Stop after this many milliseconds.
    pub timeout_ms: Option<f64>,
}

/// Largest number of grid nodes a route may allocate.
///
/// ```
/// assert!(footplan_core::route::MAX_GRID_NODES >= 1 << 24);
/// ```
pub const MAX_GRID_NODES: usize = 1 << 26;

impl RouteOptions {
    /// Defaults for a robot: the planner's berths ([`Margins::berths`]), a 5 cm grid, one
    /// straight step's length as the step-over penalty, a 0.3 m corridor, 4 M nodes, no
    /// time limit.
    ///
    /// ```
    /// let p = footplan_core::robot::WalkingParams::example();
    /// assert_eq!(footplan_core::route::RouteOptions::for_params(&p).step_over_penalty, p.max_step_length);
    /// ```
    pub fn for_params(p: &WalkingParams) -> RouteOptions {
        RouteOptions {
            margins: Margins::berths(p),
            resolution: 0.05,
            step_over_penalty: p.max_step_length,
            corridor: 0.3,
            max_nodes: 4_000_000,
            timeout_ms: None,
        }
    }

    /// Checks every field is finite and in range.
    ///
    /// ```
    /// let p = footplan_core::robot::WalkingParams::example();
    /// let mut o = footplan_core::route::RouteOptions::for_params(&p);
    /// o.resolution = 0.0;
    /// assert!(o.validate().unwrap_err().to_string().contains("resolution"));
    /// ```
    pub fn validate(&self) -> Result<(), RouteError> {
        let bad = |m: String| Err(RouteError::Options(m));
        for (name, v) in [
            ("margins.low", self.margins.low),
            ("margins.tall", self.margins.tall),
            ("step_over_penalty", self.step_over_penalty),
            ("corridor", self.corridor),
        ] {
            if !(v.is_finite() && (0.0..=100.0).contains(&v)) {
                return bad(format!("{name} must be within [0, 100] m, got {v}"));
            }
        }
        if !(self.resolution.is_finite() && self.resolution >= 1e-3 && self.resolution <= 10.0) {
            return bad(format!("resolution must be within [0.001, 10] m, got {}", self.resolution));
        }
        if self.max_nodes == 0 {
            return bad("max_nodes must be at least 1".into());
        }
        if let Some(t) = self.timeout_ms
            && !(t.is_finite() && t > 0.0)
        {
            return bad(format!("timeout_ms must be a positive number, got {t}"));
        }
        Ok(())
    }
}

/// Why no route was returned. Every message is one line.
///
/// ```
/// let e = footplan_core::route::RouteError::Enclosed { enclosed: "goal", obstacle_ids: vec![3, 4] };
/// assert_eq!(e.to_string(), "the goal is enclosed by obstacles 3, 4");
/// ```
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum RouteError {
    /// Proven unreachable: the inflated obstacles `obstacle_ids` (ascending) form a wall
    /// around the start or the goal (`enclosed`).
    #[error("the {enclosed} is enclosed by obstacles {}", join(obstacle_ids))]
    Enclosed {
        /// `"start"` or `"goal"`.
        enclosed: &'static str,
        /// The ids of the walling obstacles.
        obstacle_ids: Vec<u32>,
    },
    /// The node or time budget ran out before the start was reached.
    #[error("route search budget exhausted after {expanded} nodes and {elapsed_ms:.1} ms")]
    BudgetExhausted {
        /// Nodes expanded.
        expanded: usize,
        /// Time spent.
        elapsed_ms: f64,
    },
    /// An option, the walking parameters or the scene is unusable.
    #[error("invalid route input: {0}")]
    Options(String),
}

fn join(ids: &[u32]) -> String {
    ids.iter().map(u32::to_string).collect::<Vec<_>>().join(", ")
}

/// What a route search did.
///
/// ```
/// let s = footplan_core::route::RouteStats::default();
/// assert_eq!(s.expanded, 0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RouteStats {
    /// Grid nodes expanded.
    pub expanded: usize,
    /// Grid tiles rasterised (16 × 16 nodes each): the area actually searched.
    pub tiles: usize,
    /// Grid spacing used, metres.
    pub resolution: f64,
    /// Wall-clock time, milliseconds.
    pub time_ms: f64,
}

/// A route from the scene's start to its goal: corners, length and cost-to-go field.
///
/// ```
/// use footplan_core::{robot::WalkingParams, route::{Route, RouteOptions}, scene::Scene};
/// let scene = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":2,"y":1},"obstacles":[]}"#).unwrap();
/// let p = WalkingParams::example();
/// let r = Route::plan(&scene, &p, &RouteOptions::for_params(&p)).unwrap();
/// assert_eq!(r.corners().len(), 2);
/// assert!((r.length() - 5f64.sqrt()).abs() < 1e-9);
/// ```
#[derive(Debug, Clone)]
pub struct Route {
    field: grid::Field,
    corners: Vec<Point2<f64>>,
    length: f64,
    crossings: usize,
    stats: RouteStats,
}

impl Route {
    /// Searches the route of `scene` for a robot with `params`.
    ///
    /// # Errors
    /// [`RouteError::Enclosed`] when the goal is proven unreachable, with the obstacles
    /// that wall it in; [`RouteError::BudgetExhausted`] when a budget ran out;
    /// [`RouteError::Options`] for invalid options or parameters.
    ///
    /// ```
    /// use footplan_core::{robot::WalkingParams, route::{Route, RouteError, RouteOptions}, scene::Scene};
    /// // Four tall walls around the goal.
    /// let scene = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":3,"y":0},"obstacles":[
    ///   {"id":1,"corners":[[2,-1],[4,-1],[4,-0.9],[2,-0.9]],"height":1},
    ///   {"id":2,"corners":[[2,0.9],[4,0.9],[4,1],[2,1]],"height":1},
    ///   {"id":3,"corners":[[2,-1],[2.1,-1],[2.1,1],[2,1]],"height":1},
    ///   {"id":4,"corners":[[3.9,-1],[4,-1],[4,1],[3.9,1]],"height":1}]}"#).unwrap();
    /// let p = WalkingParams::example();
    /// let e = Route::plan(&scene, &p, &RouteOptions::for_params(&p)).unwrap_err();
    /// assert_eq!(e, RouteError::Enclosed { enclosed: "goal", obstacle_ids: vec![1, 2, 3, 4] });
    /// ```
    pub fn plan(scene: &Scene, params: &WalkingParams, opts: &RouteOptions) -> Result<Route, RouteError> {
        opts.validate()?;
        params.validate().map_err(RouteError::Options)?;
        let t0 = std::time::Instant::now();
        let (field, path) = grid::search(scene, params, opts, t0)?;
        let (corners, crossings) = field.string_pull(&path, &scene.start.position(), &scene.goal.position());
        let length = corners.windows(2).map(|w| (w[1] - w[0]).norm()).sum();
        let mut stats = field.stats();
        stats.time_ms = t0.elapsed().as_secs_f64() * 1e3;
        Ok(Route { field, corners, length, crossings, stats })
    }

    /// The route's corners, from the start to the goal (both included).
    ///
    /// ```
    /// # use footplan_core::{robot::WalkingParams, route::{Route, RouteOptions}, scene::Scene};
    /// # let scene = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":2,"y":1},"obstacles":[]}"#).unwrap();
    /// # let p = WalkingParams::example();
    /// let r = Route::plan(&scene, &p, &RouteOptions::for_params(&p)).unwrap();
    /// assert_eq!(r.corners()[1], scene.goal.position());
    /// ```
    pub fn corners(&self) -> &[Point2<f64>] {
        &self.corners
    }

    /// Euclidean length of the polyline of corners, metres.
    ///
    /// ```
    /// # use footplan_core::{robot::WalkingParams, route::{Route, RouteOptions}, scene::Scene};
    /// # let scene = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":2,"y":0},"obstacles":[]}"#).unwrap();
    /// # let p = WalkingParams::example();
    /// assert!((Route::plan(&scene, &p, &RouteOptions::for_params(&p)).unwrap().length() - 2.0).abs() < 1e-9);
    /// ```
    pub fn length(&self) -> f64 {
        self.length
    }

    /// How many inflated steppable obstacles the polyline enters (each one a step over).
    ///
    /// ```
    /// # use footplan_core::{robot::WalkingParams, route::{Route, RouteOptions}, scene::Scene};
    /// # let scene = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":2,"y":0},"obstacles":[]}"#).unwrap();
    /// # let p = WalkingParams::example();
    /// assert_eq!(Route::plan(&scene, &p, &RouteOptions::for_params(&p)).unwrap().step_overs(), 0);
    /// ```
    pub fn step_overs(&self) -> usize {
        self.crossings
    }

    /// A lower bound, metres, on the route from `p` to the goal around the inflated
    /// obstacles (step-over penalties included); `None` when `p` lies inside an inflated
    /// blocking obstacle (or is not finite). Exact up to the grid within the settled
    /// corridor, a weaker bound (never below the straight distance) elsewhere. O(1).
    ///
    /// ```
    /// # use footplan_core::{robot::WalkingParams, route::{Route, RouteOptions}, scene::Scene};
    /// # use nalgebra::Point2;
    /// # let scene = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":2,"y":0},
    /// #   "obstacles":[{"id":1,"corners":[[0.9,-0.5],[1.1,-0.5],[1.1,0.5],[0.9,0.5]],"height":1}]}"#).unwrap();
    /// # let p = WalkingParams::example();
    /// let r = Route::plan(&scene, &p, &RouteOptions::for_params(&p)).unwrap();
    /// assert!(r.cost_to_go(&Point2::new(1.0, 0.0)).is_none()); // inside the box
    /// assert!(r.cost_to_go(&Point2::new(0.0, 0.0)).unwrap() > 2.0); // around it
    /// assert!(r.cost_to_go(&Point2::new(f64::NAN, 0.0)).is_none());
    /// ```
    pub fn cost_to_go(&self, p: &Point2<f64>) -> Option<f64> {
        self.field.cost_to_go(p)
    }

    /// What the search did.
    ///
    /// ```
    /// # use footplan_core::{robot::WalkingParams, route::{Route, RouteOptions}, scene::Scene};
    /// # let scene = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":2,"y":0},"obstacles":[]}"#).unwrap();
    /// # let p = WalkingParams::example();
    /// assert!(Route::plan(&scene, &p, &RouteOptions::for_params(&p)).unwrap().stats().expanded > 0);
    /// ```
    pub fn stats(&self) -> RouteStats {
        self.stats
    }
}
