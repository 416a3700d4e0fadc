//! The start stance of a scene, and whether the robot can stand in it.

use crate::footstep::{Stance, StepModel};
use crate::geometry::Foot;
use crate::scene::{Scene, SceneError};

impl Stance {
    /// The stance a plan of `scene` starts from: [`Scene::feet`] when given, else the parallel
    /// normal stance around `scene.start`, `stance_width` apart.
    ///
    /// ```
    /// use footplan_core::footstep::Stance;
    /// use footplan_core::scene::Scene;
    /// let s = Scene::from_json(r#"{"start": {"left": {"x": 0.1, "y": 0.08, "theta": 0}, "right": {"x": 0, "y": -0.08, "theta": 0}},
    ///   "goal": {"x": 3, "y": 0}, "obstacles": []}"#).unwrap();
    /// assert_eq!(Stance::start_of(&s, 0.16).left.x, 0.1);
    /// ```
    pub fn start_of(scene: &Scene, stance_width: f64) -> Stance {
        let f = scene.start_feet(stance_width);
        Stance { left: f.left, right: f.right }
    }
}

/// Checks that the robot can stand in the scene's start feet: the foot that landed last (the
/// one not lifting first) lies in the stepping area of the other, in the normal or the enhanced
/// posture — so it is a stance the robot could have stepped into. Without a first foot, either
/// foot may have landed last. The parallel normal start always passes.
///
/// ```
/// use footplan_core::footstep::check_start;
/// use footplan_core::scene::Scene;
/// let p = footplan_core::robot::WalkingParams::example();
/// let ok = Scene::from_json(r#"{"start": {"left": {"x": 0.1, "y": 0.08, "theta": 0}, "right": {"x": 0, "y": -0.08, "theta": 0},
///   "first_swing": "right"}, "goal": {"x": 3, "y": 0}, "obstacles": []}"#).unwrap();
/// assert!(check_start(&ok, &p).is_ok());
/// let split = Scene::from_json(r#"{"start": {"left": {"x": 0.9, "y": 0.08, "theta": 0}, "right": {"x": 0, "y": -0.08, "theta": 0}},
///   "goal": {"x": 3, "y": 0}, "obstacles": []}"#).unwrap();
/// assert!(check_start(&split, &p).unwrap_err().to_string().starts_with("start: the feet are not a stance"));
/// ```
pub fn check_start(scene: &Scene, model: &dyn StepModel) -> Result<(), SceneError> {
    let Some(feet) = scene.feet else { return Ok(()) };
    let landed_last = |last: Foot| {
        let rel = feet.foot(last.other()).relative(&feet.foot(last));
        model.is_usable_step(false, last.other(), &rel) || model.is_usable_step(true, last.other(), &rel)
    };
    let ok = match feet.first_swing {
        Some(first) => landed_last(first.other()),
        None => landed_last(Foot::Left) || landed_last(Foot::Right),
    };
    if ok {
        return Ok(());
    }
    let (l, r) = (feet.left, feet.right);
    let gap = (l.position() - r.position()).norm();
    let lifting = feet.first_swing.map_or(String::new(), |f| format!(" lifting the {} foot first", f.name()));
    Err(SceneError::StartFeet(format!(
        "the feet are not a stance the robot can stand in{lifting}: the soles are {gap:.3} m apart, \
         headings {:.3} and {:.3} rad, outside each other's stepping area",
        l.theta, r.theta
    )))
}
