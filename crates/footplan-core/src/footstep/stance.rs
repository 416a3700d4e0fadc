//! The double-support stance: the poses of both soles.

use crate::geometry::{Foot, Pose2};

/// Double-support stance: both sole poses.
///
/// ```
/// use footplan_core::planner::Stance;
/// use footplan_core::geometry::Pose2;
/// let s = Stance::from_body(&Pose2::new(0.0, 0.0, 0.0), 0.16);
/// assert!((s.left.y - 0.08).abs() < 1e-12 && (s.body().y).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stance {
    /// Left sole pose.
    pub left: Pose2,
    /// Right sole pose.
    pub right: Pose2,
}

impl Stance {
    /// The parallel normal stance around a body pose.
    ///
    /// ```
    /// # use footplan_core::{planner::Stance, geometry::Pose2};
    /// let s = Stance::from_body(&Pose2::new(1.0, 2.0, 0.0), 0.2);
    /// assert!((s.right.y - 1.9).abs() < 1e-12);
    /// ```
    pub fn from_body(body: &Pose2, stance_width: f64) -> Stance {
        let (left, right) = crate::geometry::soles_beside(body, stance_width);
        Stance { left, right }
    }

    /// Body pose: midpoint of the soles, mean heading.
    ///
    /// ```
    /// # use footplan_core::{planner::Stance, geometry::Pose2};
    /// let s = Stance::from_body(&Pose2::new(1.0, 2.0, 0.5), 0.2);
    /// assert!((s.body().theta - 0.5).abs() < 1e-12);
    /// ```
    pub fn body(&self) -> Pose2 {
        crate::collision::stance_body(&self.left, &self.right)
    }

    /// The pose of one foot.
    ///
    /// ```
    /// # use footplan_core::{planner::Stance, geometry::{Pose2, Foot}};
    /// let s = Stance::from_body(&Pose2::new(0.0, 0.0, 0.0), 0.2);
    /// assert!(s.foot(Foot::Right).y < 0.0);
    /// ```
    pub fn foot(&self, f: Foot) -> Pose2 {
        match f {
            Foot::Left => self.left,
            Foot::Right => self.right,
        }
    }

    /// The two `initial` footsteps that open a plan from this stance, left then right.
    ///
    /// ```
    /// # use footplan_core::{planner::{Stance, StepKind}, geometry::Pose2};
    /// let [l, r] = Stance::from_body(&Pose2::default(), 0.2).initial_footsteps();
    /// assert!(l.kind == StepKind::Initial && r.pose.y < 0.0);
    /// ```
    pub fn initial_footsteps(&self) -> [crate::footstep::Footstep; 2] {
        use crate::footstep::{Footstep, StepKind};
        [
            Footstep::new(Foot::Left, self.left, StepKind::Initial, 0.0),
            Footstep::new(Foot::Right, self.right, StepKind::Initial, 0.0),
        ]
    }

    /// Replaces one foot's pose.
    ///
    /// ```
    /// # use footplan_core::{planner::Stance, geometry::{Pose2, Foot}};
    /// let mut s = Stance::from_body(&Pose2::new(0.0, 0.0, 0.0), 0.2);
    /// s.set(Foot::Left, Pose2::new(0.1, 0.1, 0.0));
    /// assert_eq!(s.left.x, 0.1);
    /// ```
    pub fn set(&mut self, f: Foot, p: Pose2) {
        match f {
            Foot::Left => self.left = p,
            Foot::Right => self.right = p,
        }
    }
}
