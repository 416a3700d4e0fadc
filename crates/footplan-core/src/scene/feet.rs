//! Starting from the feet: the two soles the robot stands on when it (re)plans, and which
//! foot lifts first — what a walking controller knows at every instant of double support.

use super::SceneError;
use super::obstacle::check_coordinate;
use crate::geometry::{Foot, Pose2};

/// The two sole poses of the start stance and, optionally, the foot that must lift first.
/// Feet need not be parallel or side by side: a stance in mid-stride, taken from a plan being
/// walked, is a start like any other. Whether the robot can stand in it is checked against
/// the robot when planning (`footstep::check_start`).
///
/// ```
/// use footplan_core::geometry::{Foot, Pose2};
/// use footplan_core::scene::StartFeet;
/// let f = StartFeet::new(Pose2::new(0.1, 0.08, 0.0), Pose2::new(-0.05, -0.08, 0.0), Some(Foot::Right)).unwrap();
/// assert!((f.body().x - 0.025).abs() < 1e-12);
/// assert_eq!(f.foot(Foot::Right).x, -0.05);
/// assert!(StartFeet::new(Pose2::new(f64::NAN, 0.0, 0.0), Pose2::default(), None).is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StartFeet {
    /// The left sole's centre and heading.
    pub left: Pose2,
    /// The right sole's centre and heading.
    pub right: Pose2,
    /// The foot the plan must move first; `None` lets the planner choose.
    pub first_swing: Option<Foot>,
}

impl StartFeet {
    /// Checks that both poses are finite and within the scene's coordinate bound.
    ///
    /// ```
    /// # use footplan_core::{geometry::Pose2, scene::StartFeet};
    /// let e = StartFeet::new(Pose2::new(0.0, 1e12, 0.0), Pose2::default(), None).unwrap_err();
    /// assert!(e.to_string().contains("start.left.y"), "{e}");
    /// ```
    pub fn new(left: Pose2, right: Pose2, first_swing: Option<Foot>) -> Result<StartFeet, SceneError> {
        for (foot, p) in [("left", left), ("right", right)] {
            for (field, v) in [("x", p.x), ("y", p.y), ("theta", p.theta)] {
                check_coordinate(v).map_err(|m| SceneError::invalid(format!("start.{foot}.{field}"), m))?;
            }
        }
        Ok(StartFeet { left, right, first_swing })
    }

    /// The parallel normal stance around `body`, `stance_width` apart, with no first foot.
    ///
    /// ```
    /// # use footplan_core::{geometry::Pose2, scene::StartFeet};
    /// let f = StartFeet::beside(&Pose2::new(1.0, 0.0, 0.0), 0.2);
    /// assert!((f.left.y - 0.1).abs() < 1e-12 && f.first_swing.is_none());
    /// ```
    pub fn beside(body: &Pose2, stance_width: f64) -> StartFeet {
        let (left, right) = crate::geometry::soles_beside(body, stance_width);
        StartFeet { left, right, first_swing: None }
    }

    /// The pose of one foot.
    ///
    /// ```
    /// # use footplan_core::{geometry::{Foot, Pose2}, scene::StartFeet};
    /// assert!(StartFeet::beside(&Pose2::default(), 0.2).foot(Foot::Right).y < 0.0);
    /// ```
    pub fn foot(&self, f: Foot) -> Pose2 {
        match f {
            Foot::Left => self.left,
            Foot::Right => self.right,
        }
    }

    /// The body pose: the soles' midpoint and their mean heading.
    ///
    /// ```
    /// # use footplan_core::{geometry::Pose2, scene::StartFeet};
    /// let f = StartFeet::new(Pose2::new(0.0, 0.1, 0.2), Pose2::new(0.0, -0.1, 0.0), None).unwrap();
    /// assert!((f.body().theta - 0.1).abs() < 1e-12);
    /// ```
    pub fn body(&self) -> Pose2 {
        crate::geometry::soles_body(&self.left, &self.right)
    }
}
