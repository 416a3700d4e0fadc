//! Scenes: obstacles, start and goal, JSON format, validation and classification.
//!
//! A [`Scene`] is what a planner is asked to solve: the start stance, the goal and the
//! obstacles, each a four-cornered outline seen from above with a height (section 5.1 of the
//! chapter). The JSON file format is described in `docs/scene-format.md`; [`Scene::from_json`]
//! rejects anything questionable with a one-line message naming the offending field (and the
//! obstacle's id, or its index when it has none).
//!
//! ```
//! use footplan_core::{robot::WalkingParams, scene::{ObstacleType, Scene}};
//! let scene = Scene::from_json(r#"{
//!     "start": {"x": 0.0, "y": 0.0},
//!     "goal": {"x": 4.0, "y": 2.5},
//!     "obstacles": [
//!         {"id": 1, "corners": [[1.0, 0.2], [1.3, 0.2], [1.3, 0.5], [1.0, 0.5]], "height": 0.08}
//!     ]
//! }"#).unwrap();
//! let p = WalkingParams::example();
//! scene.validate_for(&p).unwrap();
//! assert_eq!(scene.obstacle(1).unwrap().classify(&p), ObstacleType::StepOver);
//! assert_eq!(Scene::from_json(&scene.to_json()).unwrap(), scene);
//! ```

mod feet;
pub mod generate;
mod json;
mod obstacle;
mod parse;

use std::collections::HashMap;
use std::path::Path;

use crate::geometry::{Foot, Pose2, sole_corners};
use crate::robot::WalkingParams;

pub use feet::StartFeet;
use obstacle::check_coordinate;
pub use obstacle::{MAX_COORDINATE, MAX_HEIGHT, MIN_CORNER_DISTANCE, MIN_CORNER_SINE, Obstacle, ObstacleType};
pub use parse::MAX_NESTING;

/// Number of evenly spaced headings tried for a goal without `theta` (see
/// [`Scene::validate_for`]).
///
/// ```
/// assert_eq!(footplan_core::scene::GOAL_HEADINGS, 32);
/// ```
pub const GOAL_HEADINGS: usize = 32;

/// Errors from parsing or validating a scene. Every message is a single line.
///
/// ```
/// let e = footplan_core::scene::SceneError::Json("bad".into());
/// assert!(e.to_string().contains("bad"));
/// ```
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SceneError {
    /// The text is not valid JSON (syntax error, truncation, duplicate object key, number out
    /// of range, nesting deeper than 128), with line and column.
    #[error("invalid scene JSON: {0}")]
    Json(String),
    /// The text is empty or whitespace only.
    #[error("invalid scene JSON: the scene text is empty")]
    Empty,
    /// A field is missing, unknown, of the wrong type or has an invalid value. `path` names
    /// it, e.g. `obstacles[3] (id 7).corners` or `start.theta`.
    #[error("invalid scene: {path}: {message}")]
    Invalid {
        /// Where: the field path, naming the obstacle's index and id when it has one.
        path: String,
        /// What is wrong.
        message: String,
    },
    /// Two obstacles share an id.
    #[error("invalid scene: {second}.id: duplicate obstacle id {id} (already used by {first})")]
    DuplicateId {
        /// The shared id.
        id: u32,
        /// The first obstacle with it, e.g. `obstacles[1]`.
        first: String,
        /// The second obstacle with it.
        second: String,
    },
    /// A sole of the start stance, or of the goal stance with a given heading, overlaps an
    /// obstacle.
    #[error("{stance}: the {} sole of the {stance} stance overlaps obstacle {obstacle}", foot.name())]
    StanceOverlap {
        /// `"start"` or `"goal"`.
        stance: &'static str,
        /// Which sole.
        foot: Foot,
        /// The obstacle's id.
        obstacle: u32,
    },
    /// The goal has no heading and the goal stance overlaps an obstacle at every one of the
    /// [`GOAL_HEADINGS`] headings tried.
    #[error(
        "goal: the goal stance overlaps an obstacle at every one of {headings} headings (obstacles {})",
        join_ids(obstacles)
    )]
    GoalBlocked {
        /// Number of headings tried.
        headings: usize,
        /// Ids of the obstacles hit, ascending.
        obstacles: Vec<u32>,
    },
    /// The start feet are not a stance the robot can stand in (soles overlapping, or one foot
    /// outside the other's stepping area) or cannot lift the foot asked to move first.
    #[error("start: {0}")]
    StartFeet(String),
    /// The walking parameters given to [`Scene::validate_for`] are themselves invalid.
    #[error("cannot validate scene: {0}")]
    Params(String),
    /// A scene file could not be read.
    #[error("cannot read scene file {path}: {message}")]
    Io {
        /// The path given.
        path: String,
        /// The operating system's message.
        message: String,
    },
}

fn join_ids(ids: &[u32]) -> String {
    ids.iter().map(u32::to_string).collect::<Vec<_>>().join(", ")
}

impl SceneError {
    pub(crate) fn invalid(path: impl Into<String>, message: impl Into<String>) -> SceneError {
        SceneError::Invalid { path: path.into(), message: one_line(&message.into()) }
    }
}

/// Replaces control characters (newlines included) by spaces and caps the length, so that
/// every message stays on one line even when it quotes user input.
pub(crate) fn one_line(s: &str) -> String {
    const MAX: usize = 300;
    let mut out: String = s.chars().take(MAX).map(|c| if c.is_control() { ' ' } else { c }).collect();
    if s.chars().count() > MAX {
        out.push('…');
    }
    out
}

/// Where the robot must go: the midpoint between the two sole centres and, optionally, the
/// heading it must end with.
///
/// ```
/// use footplan_core::scene::Goal;
/// let g = Goal::new(4.0, 2.5, None);
/// assert!(g.pose().is_none());
/// assert_eq!(Goal::new(1.0, 0.0, Some(0.5)).pose().unwrap().theta, 0.5);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Goal {
    /// x of the stance midpoint, metres.
    pub x: f64,
    /// y of the stance midpoint, metres.
    pub y: f64,
    /// Final heading (radians, counter-clockwise from +x); `None`: any heading.
    pub theta: Option<f64>,
}

impl Goal {
    /// A goal from its components.
    ///
    /// ```
    /// assert_eq!(footplan_core::scene::Goal::new(1.0, 2.0, None).y, 2.0);
    /// ```
    pub const fn new(x: f64, y: f64, theta: Option<f64>) -> Goal {
        Goal { x, y, theta }
    }

    /// The goal position.
    ///
    /// ```
    /// assert_eq!(footplan_core::scene::Goal::new(1.0, 2.0, None).position().x, 1.0);
    /// ```
    pub fn position(&self) -> nalgebra::Point2<f64> {
        nalgebra::Point2::new(self.x, self.y)
    }

    /// The goal as a pose, when it has a heading.
    ///
    /// ```
    /// use footplan_core::scene::Goal;
    /// assert_eq!(Goal::new(1.0, 2.0, Some(0.3)).pose().unwrap().x, 1.0);
    /// ```
    pub fn pose(&self) -> Option<Pose2> {
        self.theta.map(|t| Pose2::new(self.x, self.y, t))
    }
}

/// The two sole poses `(left, right)` of the normal stance whose midpoint and heading are
/// `mid`: each sole centre is `stance_width / 2` along the left normal (left) or against it
/// (right), both heading `mid.theta`.
///
/// ```
/// use footplan_core::{geometry::Pose2, robot::WalkingParams, scene::stance_soles};
/// let p = WalkingParams::example();
/// let (l, r) = stance_soles(&Pose2::new(0.0, 0.0, 0.0), &p);
/// assert!((l.y - p.stance_width / 2.0).abs() < 1e-12 && (r.y + p.stance_width / 2.0).abs() < 1e-12);
/// ```
pub fn stance_soles(mid: &Pose2, p: &WalkingParams) -> (Pose2, Pose2) {
    let off = mid.left() * (p.stance_width / 2.0);
    (Pose2::new(mid.x + off.x, mid.y + off.y, mid.theta), Pose2::new(mid.x - off.x, mid.y - off.y, mid.theta))
}

/// A planning problem: start stance, goal and obstacles.
///
/// ```
/// use footplan_core::geometry::Pose2;
/// use footplan_core::scene::{Goal, Obstacle, Scene};
/// let box1 = Obstacle::new(1, [[1.0, -0.2], [1.4, -0.2], [1.4, 0.2], [1.0, 0.2]], 0.3).unwrap();
/// let s = Scene::new(Some("one box".into()), Pose2::new(0.0, 0.0, 0.0), Goal::new(3.0, 0.0, None), vec![box1]).unwrap();
/// assert_eq!(s.obstacles.len(), 1);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// Optional label.
    pub name: Option<String>,
    /// Midpoint between the two sole centres of the start stance and its heading: with `feet`
    /// `None`, the stance is the parallel normal stance around it; with `feet`, the body pose
    /// of those feet ([`StartFeet::body`]).
    pub start: Pose2,
    /// The start as two sole poses and the first foot to lift ([`Scene::with_feet`]), when
    /// the robot does not stand in the parallel normal stance or must lift a given foot first.
    pub feet: Option<StartFeet>,
    /// Where to go.
    pub goal: Goal,
    /// The obstacles, in file order, with unique positive ids.
    pub obstacles: Vec<Obstacle>,
}

impl Scene {
    /// Builds a scene, checking that start and goal are finite and within
    /// [`MAX_COORDINATE`], that every obstacle is valid (as [`Obstacle::new`] checks; the
    /// winding is normalised to counter-clockwise) and that the ids are unique.
    ///
    /// ```
    /// use footplan_core::geometry::Pose2;
    /// use footplan_core::scene::{Goal, Obstacle, Scene};
    /// let a = Obstacle::new(1, [[1.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0]], 0.3).unwrap();
    /// let e = Scene::new(None, Pose2::default(), Goal::new(3.0, 0.0, None), vec![a, a]).unwrap_err();
    /// assert!(e.to_string().contains("duplicate obstacle id 1"));
    /// let e = Scene::new(None, Pose2::new(f64::NAN, 0.0, 0.0), Goal::new(3.0, 0.0, None), vec![]).unwrap_err();
    /// assert!(e.to_string().contains("start.x"));
    /// ```
    pub fn new(name: Option<String>, start: Pose2, goal: Goal, obstacles: Vec<Obstacle>) -> Result<Scene, SceneError> {
        for (field, v) in [
            ("start.x", start.x),
            ("start.y", start.y),
            ("start.theta", start.theta),
            ("goal.x", goal.x),
            ("goal.y", goal.y),
        ] {
            check_coordinate(v).map_err(|m| SceneError::invalid(field, m))?;
        }
        if let Some(t) = goal.theta {
            check_coordinate(t).map_err(|m| SceneError::invalid("goal.theta", m))?;
        }
        let mut seen: HashMap<u32, usize> = HashMap::with_capacity(obstacles.len());
        let mut checked = Vec::with_capacity(obstacles.len());
        for (i, o) in obstacles.into_iter().enumerate() {
            let corners = o.corners.map(|c| [c.x, c.y]);
            let label = format!("obstacles[{i}] (id {})", o.id);
            let o = Obstacle::new(o.id, corners, o.height).map_err(|e| match e {
                SceneError::Invalid { path, message } => {
                    let field = path.split_once('.').map(|(_, f)| f).unwrap_or("corners");
                    SceneError::Invalid { path: format!("{label}.{field}"), message }
                }
                other => other,
            })?;
            if let Some(first) = seen.insert(o.id, i) {
                return Err(SceneError::DuplicateId {
                    id: o.id,
                    first: format!("obstacles[{first}]"),
                    second: format!("obstacles[{i}]"),
                });
            }
            checked.push(o);
        }
        Ok(Scene { name, start, feet: None, goal, obstacles: checked })
    }

    /// Parses and validates scene JSON (format in `docs/scene-format.md`). Obstacles without
    /// an `id` get the smallest positive integers not used by any explicit id, in file order.
    ///
    /// ```
    /// use footplan_core::scene::Scene;
    /// let s = Scene::from_json(r#"{"start": {"x": 0, "y": 0}, "goal": {"x": 1, "y": 0, "theta": 0.5},
    ///   "obstacles": [{"corners": [[2,0],[3,0],[3,1],[2,1]], "height": 1.0},
    ///                 {"id": 1, "corners": [[2,2],[3,2],[3,3],[2,3]], "height": 1.0}]}"#).unwrap();
    /// assert_eq!(s.obstacles[0].id, 2);
    /// assert_eq!(s.goal.theta, Some(0.5));
    /// let e = Scene::from_json(r#"{"start": {"x": 0, "y": 0}, "goal": {"x": 1, "y": 0}, "obstacles": [
    ///   {"id": 7, "corners": [[2,0],[3,0],[3,1]], "height": 1.0}]}"#).unwrap_err();
    /// assert_eq!(e.to_string(), "invalid scene: obstacles[0] (id 7).corners: expected 4 corners, got 3");
    /// ```
    pub fn from_json(text: &str) -> Result<Scene, SceneError> {
        json::parse(text)
    }

    /// Reads and parses a scene file of at most [`crate::input::max_input_bytes`] bytes. An
    /// I/O error names the path.
    ///
    /// ```
    /// let e = footplan_core::scene::Scene::load("/nonexistent/scene.json").unwrap_err();
    /// assert!(e.to_string().contains("/nonexistent/scene.json"));
    /// ```
    pub fn load(path: impl AsRef<Path>) -> Result<Scene, SceneError> {
        Scene::load_with_limit(path, crate::input::max_input_bytes())
    }

    /// Reads and parses a scene file of at most `max_bytes` bytes: a larger file (or a device
    /// such as `/dev/zero`) is refused after reading `max_bytes + 1` bytes.
    ///
    /// ```
    /// let e = footplan_core::scene::Scene::load_with_limit("/dev/zero", 1000).unwrap_err();
    /// assert!(e.to_string().contains("1000-byte input limit"));
    /// ```
    pub fn load_with_limit(path: impl AsRef<Path>, max_bytes: u64) -> Result<Scene, SceneError> {
        let text = crate::input::read_text(path, max_bytes)
            .map_err(|e| SceneError::Io { path: e.path().to_string(), message: e.reason() })?;
        Scene::from_json(&text)
    }

    /// Serialises to pretty-printed scene JSON that [`Scene::from_json`] reads back to an
    /// equal scene (for any scene [`Scene::new`] accepts). Every obstacle's id is written.
    ///
    /// ```
    /// use footplan_core::scene::Scene;
    /// let s = Scene::from_json(r#"{"start": {"x": 0.1, "y": 0, "theta": 0.2}, "goal": {"x": 1, "y": 0}, "obstacles": []}"#).unwrap();
    /// assert_eq!(Scene::from_json(&s.to_json()).unwrap(), s);
    /// ```
    pub fn to_json(&self) -> String {
        json::write(self)
    }

    /// The obstacle with this id.
    ///
    /// ```
    /// use footplan_core::scene::Scene;
    /// let s = Scene::from_json(r#"{"start": {"x": 0, "y": 0}, "goal": {"x": 1, "y": 0},
    ///   "obstacles": [{"id": 9, "corners": [[2,0],[3,0],[3,1],[2,1]], "height": 1.0}]}"#).unwrap();
    /// assert_eq!(s.obstacle(9).unwrap().height, 1.0);
    /// assert!(s.obstacle(1).is_none());
    /// ```
    pub fn obstacle(&self, id: u32) -> Option<&Obstacle> {
        self.obstacles.iter().find(|o| o.id == id)
    }

    /// The scene starting from `feet` instead: `start` becomes their body pose.
    ///
    /// ```
    /// use footplan_core::{geometry::{Foot, Pose2}, scene::{Scene, StartFeet}};
    /// let s = Scene::from_json(r#"{"start": {"x": 0, "y": 0}, "goal": {"x": 3, "y": 0}, "obstacles": []}"#).unwrap();
    /// let feet = StartFeet::new(Pose2::new(0.2, 0.08, 0.0), Pose2::new(0.0, -0.08, 0.0), Some(Foot::Right)).unwrap();
    /// let s = s.with_feet(feet);
    /// assert!((s.start.x - 0.1).abs() < 1e-12);
    /// assert_eq!(Scene::from_json(&s.to_json()).unwrap(), s);
    /// ```
    pub fn with_feet(mut self, feet: StartFeet) -> Scene {
        self.start = feet.body();
        self.feet = Some(feet);
        self
    }

    /// The start feet: [`Scene::feet`] when given, else the parallel normal stance around
    /// `start`, `stance_width` apart, with no first foot.
    ///
    /// ```
    /// use footplan_core::scene::Scene;
    /// let s = Scene::from_json(r#"{"start": {"x": 0, "y": 0}, "goal": {"x": 3, "y": 0}, "obstacles": []}"#).unwrap();
    /// assert!((s.start_feet(0.16).left.y - 0.08).abs() < 1e-12);
    /// ```
    pub fn start_feet(&self, stance_width: f64) -> StartFeet {
        self.feet.unwrap_or_else(|| StartFeet::beside(&self.start, stance_width))
    }

    /// The sole poses `(left, right)` of the start stance: the given feet, or the parallel
    /// normal stance (see [`stance_soles`]).
    ///
    /// ```
    /// use footplan_core::{robot::WalkingParams, scene::Scene};
    /// let s = Scene::from_json(r#"{"start": {"x": 0, "y": 0, "theta": 1.5707963267948966},
    ///   "goal": {"x": 0, "y": 3}, "obstacles": []}"#).unwrap();
    /// let p = WalkingParams::example();
    /// let (l, r) = s.start_stance(&p);
    /// assert!(l.x < 0.0 && r.x > 0.0); // facing +y, the left foot is at -x
    /// ```
    pub fn start_stance(&self, p: &WalkingParams) -> (Pose2, Pose2) {
        match self.feet {
            Some(f) => (f.left, f.right),
            None => stance_soles(&self.start, p),
        }
    }

    /// The sole poses `(left, right)` of the goal stance, when the goal has a heading.
    ///
    /// ```
    /// use footplan_core::{robot::WalkingParams, scene::Scene};
    /// let s = Scene::from_json(r#"{"start": {"x": 0, "y": 0}, "goal": {"x": 2, "y": 0, "theta": 0}, "obstacles": []}"#).unwrap();
    /// let (l, _) = s.goal_stance(&WalkingParams::example()).unwrap();
    /// assert_eq!(l.x, 2.0);
    /// ```
    pub fn goal_stance(&self, p: &WalkingParams) -> Option<(Pose2, Pose2)> {
        self.goal.pose().map(|g| stance_soles(&g, p))
    }

    /// The first obstacle (in scene order) that a sole of the stance with midpoint `mid`
    /// overlaps, with the sole's foot.
    ///
    /// ```
    /// use footplan_core::{geometry::{Foot, Pose2}, robot::WalkingParams, scene::Scene};
    /// let s = Scene::from_json(r#"{"start": {"x": 0, "y": 0}, "goal": {"x": 3, "y": 0},
    ///   "obstacles": [{"id": 4, "corners": [[1,0],[2,0],[2,1],[1,1]], "height": 0.2}]}"#).unwrap();
    /// let p = WalkingParams::example();
    /// assert_eq!(s.stance_collision(&Pose2::new(1.5, 0.0, 0.0), &p), Some((Foot::Left, 4)));
    /// assert_eq!(s.stance_collision(&Pose2::new(0.0, 0.0, 0.0), &p), None);
    /// ```
    pub fn stance_collision(&self, mid: &Pose2, p: &WalkingParams) -> Option<(Foot, u32)> {
        let (l, r) = stance_soles(mid, p);
        self.soles_collision(&l, &r, p)
    }

    /// The first obstacle a sole at `l` or `r` overlaps, with the sole's foot.
    fn soles_collision(&self, l: &Pose2, r: &Pose2, p: &WalkingParams) -> Option<(Foot, u32)> {
        for (foot, pose) in [(Foot::Left, l), (Foot::Right, r)] {
            let sole = sole_corners(pose, p.foot_length, p.foot_width);
            if let Some(o) = self.obstacles.iter().find(|o| o.overlaps_polygon(&sole)) {
                return Some((foot, o.id));
            }
        }
        None
    }

    /// Checks the scene against a robot: `p` must be valid; no sole of the start stance may
    /// overlap an obstacle; with a goal heading, neither may a sole of the goal stance;
    /// without one, the goal is rejected only when the stance overlaps some obstacle at every
    /// one of [`GOAL_HEADINGS`] evenly spaced headings (0, 2π/32, …). Start equal to goal is
    /// allowed (the plan is empty).
    ///
    /// ```
    /// use footplan_core::{robot::WalkingParams, scene::Scene};
    /// let s = Scene::from_json(r#"{"start": {"x": 0, "y": 0}, "goal": {"x": 3, "y": 0},
    ///   "obstacles": [{"id": 4, "corners": [[-0.1,0.05],[0.1,0.05],[0.1,0.2],[-0.1,0.2]], "height": 0.2}]}"#).unwrap();
    /// let e = s.validate_for(&WalkingParams::example()).unwrap_err();
    /// assert_eq!(e.to_string(), "start: the left sole of the start stance overlaps obstacle 4");
    /// ```
    pub fn validate_for(&self, p: &WalkingParams) -> Result<(), SceneError> {
        p.validate().map_err(|m| SceneError::Params(one_line(&m)))?;
        let (left, right) = self.start_stance(p);
        if let Some((foot, obstacle)) = self.soles_collision(&left, &right, p) {
            return Err(SceneError::StanceOverlap { stance: "start", foot, obstacle });
        }
        if self.feet.is_some() {
            let (a, b) =
                (sole_corners(&left, p.foot_length, p.foot_width), sole_corners(&right, p.foot_length, p.foot_width));
            if crate::geometry::convex_overlap(&a, &b, 0.0) {
                return Err(SceneError::StartFeet("the left and right soles overlap".into()));
            }
        }
        match self.goal.pose() {
            Some(g) => {
                if let Some((foot, obstacle)) = self.stance_collision(&g, p) {
                    return Err(SceneError::StanceOverlap { stance: "goal", foot, obstacle });
                }
            }
            None => {
                let mut hit = Vec::new();
                for k in 0..GOAL_HEADINGS {
                    let theta = k as f64 * std::f64::consts::TAU / GOAL_HEADINGS as f64;
                    match self.stance_collision(&Pose2::new(self.goal.x, self.goal.y, theta), p) {
                        None => return Ok(()),
                        Some((_, id)) => hit.push(id),
                    }
                }
                hit.sort_unstable();
                hit.dedup();
                return Err(SceneError::GoalBlocked { headings: GOAL_HEADINGS, obstacles: hit });
            }
        }
        Ok(())
    }
}

/// Serialises in the scene file format (the same shape as [`Scene::to_json`]).
///
/// ```
/// use footplan_core::scene::Scene;
/// let s = Scene::from_json(r#"{"start": {"x": 0, "y": 0}, "goal": {"x": 1, "y": 0}, "obstacles": []}"#).unwrap();
/// let v = serde_json::to_value(&s).unwrap();
/// assert_eq!(v["goal"]["x"], 1.0);
/// ```
impl serde::Serialize for Scene {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        json::FileScene::from(self).serialize(s)
    }
}

/// Deserialises from the scene file format with the same validation and messages as
/// [`Scene::from_json`]. Numbers are only as exact as the outer deserializer parses them
/// (`serde_json` without `float_roundtrip` may be one unit in the last place off); use
/// [`Scene::from_json`] for bit-exact reading.
///
/// ```
/// use footplan_core::scene::Scene;
/// let s: Scene = serde_json::from_str(r#"{"start": {"x": 0, "y": 0}, "goal": {"x": 1, "y": 0}, "obstacles": []}"#).unwrap();
/// assert_eq!(s.goal.x, 1.0);
/// assert!(serde_json::from_str::<Scene>(r#"{"start": 1}"#).is_err());
/// ```
impl<'de> serde::Deserialize<'de> for Scene {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Scene, D::Error> {
        let v = serde_json::Value::deserialize(d)?;
        json::from_value(&v).map_err(serde::de::Error::custom)
    }
}

/// Serialises as in the scene file: `{"id", "corners": [[x, y]; 4], "height"}`.
///
/// ```
/// use footplan_core::scene::Obstacle;
/// let o = Obstacle::new(2, [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], 0.5).unwrap();
/// let v = serde_json::to_value(&o).unwrap();
/// assert_eq!(v["id"], 2);
/// assert_eq!(v["corners"][2][0], 1.0);
/// ```
impl serde::Serialize for Obstacle {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        json::FileObstacle::from(self).serialize(s)
    }
}

/// Serialises as in the scene file: `{"x", "y"}` plus `"theta"` when present.
///
/// ```
/// let v = serde_json::to_value(footplan_core::scene::Goal::new(1.0, 2.0, None)).unwrap();
/// assert!(v.get("theta").is_none());
/// ```
impl serde::Serialize for Goal {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        json::FilePose::from(self).serialize(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_line_strips_newlines_and_caps() {
        assert_eq!(one_line("a\nb\r\tc"), "a b  c");
        assert!(one_line(&"x".repeat(1000)).chars().count() <= 301);
    }

    #[test]
    fn scene_new_relabels_obstacle_errors() {
        let bad = Obstacle { id: 5, corners: [nalgebra::Point2::new(0.0, 0.0); 4], height: 0.1 };
        let e = Scene::new(None, Pose2::default(), Goal::new(1.0, 0.0, None), vec![bad]).unwrap_err();
        assert_eq!(
            e.to_string(),
            "invalid scene: obstacles[0] (id 5).corners: degenerate outline: corners 0 and 1 coincide"
        );
    }

    #[test]
    fn scene_new_normalises_winding() {
        let mut o = Obstacle::new(1, [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], 0.1).unwrap();
        o.corners.reverse();
        let s = Scene::new(None, Pose2::default(), Goal::new(3.0, 0.0, None), vec![o]).unwrap();
        assert!(s.obstacles[0].signed_area() > 0.0);
    }

    #[test]
    fn goal_without_theta_needs_one_free_heading() {
        let p = WalkingParams::example();
        // A post right of the goal: heading 0 puts the right sole on it; at heading π/2 it
        // stands between the feet.
        let text = r#"{"start": {"x": 0, "y": 0}, "goal": {"x": 3, "y": 0},
          "obstacles": [{"id": 2, "corners": [[2.98,-0.12],[3.02,-0.12],[3.02,-0.04],[2.98,-0.04]], "height": 1}]}"#;
        let s = Scene::from_json(text).unwrap();
        assert!(s.validate_for(&p).is_ok());
        let mut with_theta = s.clone();
        with_theta.goal.theta = Some(0.0);
        assert_eq!(
            with_theta.validate_for(&p).unwrap_err(),
            SceneError::StanceOverlap { stance: "goal", foot: Foot::Right, obstacle: 2 }
        );
        // A pillar on the goal blocks every heading.
        let text = r#"{"start": {"x": 0, "y": 0}, "goal": {"x": 3, "y": 0},
          "obstacles": [{"id": 8, "corners": [[2.8,-0.2],[3.2,-0.2],[3.2,0.2],[2.8,0.2]], "height": 1}]}"#;
        let e = Scene::from_json(text).unwrap().validate_for(&p).unwrap_err();
        assert_eq!(e, SceneError::GoalBlocked { headings: 32, obstacles: vec![8] });
        assert!(e.to_string().contains("obstacles 8"));
    }

    #[test]
    fn invalid_params_reported() {
        let mut p = WalkingParams::example();
        p.foot_length = f64::NAN;
        let s = Scene::new(None, Pose2::default(), Goal::new(1.0, 0.0, None), vec![]).unwrap();
        assert!(matches!(s.validate_for(&p), Err(SceneError::Params(_))));
    }
}
