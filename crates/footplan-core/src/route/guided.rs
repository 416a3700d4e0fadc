//! Prototype of the guided fallback (issue 9, item 3), kept apart so that the planner can
//! take it over: the intermediate targets a planner walks straight at, and the scene of one
//! leg towards such a target. It does not call the planner itself (the planner will depend
//! on the route, not the other way round); the batch example strings the legs together.

use nalgebra::Point2;

use super::Route;
use crate::geometry::Pose2;
use crate::scene::{Goal, Scene};

/// The route's corners after the start, ending with the goal: the targets to walk straight
/// at one after the other.
///
/// ```
/// use footplan_core::{robot::WalkingParams, route::{Route, RouteOptions, guided}, scene::Scene};
/// let scene = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":3,"y":0},
///   "obstacles":[{"id":1,"corners":[[1.3,-0.6],[1.7,-0.6],[1.7,0.6],[1.3,0.6]],"height":1.0}]}"#).unwrap();
/// let p = WalkingParams::example();
/// let route = Route::plan(&scene, &p, &RouteOptions::for_params(&p)).unwrap();
/// let t = guided::targets(&route);
/// assert_eq!(*t.last().unwrap(), scene.goal.position());
/// assert!(t.len() >= 2);
/// ```
pub fn targets(route: &Route) -> Vec<Point2<f64>> {
    route.corners().iter().skip(1).copied().collect()
}

/// The scene of one leg: the same obstacles, starting from the stance `from` (body midpoint
/// and heading) and heading for `target` (the scene's own goal heading on the last leg, none
/// before).
///
/// ```
/// use footplan_core::{geometry::Pose2, route::guided, scene::Scene};
/// use nalgebra::Point2;
/// let scene = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":3,"y":0,"theta":0.5},"obstacles":[]}"#).unwrap();
/// let leg = guided::leg_scene(&scene, Pose2::new(1.0, 0.0, 0.0), Point2::new(2.0, 1.0));
/// assert_eq!((leg.goal.x, leg.goal.y, leg.goal.theta), (2.0, 1.0, None));
/// let last = guided::leg_scene(&scene, Pose2::new(1.0, 0.0, 0.0), scene.goal.position());
/// assert_eq!(last.goal.theta, Some(0.5));
/// ```
pub fn leg_scene(scene: &Scene, from: Pose2, target: Point2<f64>) -> Scene {
    let last = target == scene.goal.position();
    Scene {
        name: scene.name.clone(),
        start: from,
        feet: None,
        goal: Goal::new(target.x, target.y, if last { scene.goal.theta } else { None }),
        obstacles: scene.obstacles.clone(),
    }
}
