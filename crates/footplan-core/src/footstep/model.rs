//! What a planner needs of a robot: the [`StepModel`] trait, with the parametric stand-in
//! ([`WalkingParams`]) and the real robot ([`RobotStepModel`]).

use crate::geometry::{Foot, Pose2};
use crate::robot::WalkingParams;

/// What a planner needs of a robot: its walking parameters and a test of whether a swing-foot
/// placement lies in the usable stepping area. Implemented by [`crate::robot::Robot`] (the
/// real kinematic and stability analysis) and by [`WalkingParams`] (a parametric stand-in).
///
/// ```
/// use footplan_core::planner::StepModel;
/// use footplan_core::geometry::{Foot, Pose2};
/// let p = footplan_core::robot::WalkingParams::example();
/// assert!(p.is_usable_step(false, Foot::Left, &Pose2::new(0.1, -p.stance_width, 0.0)));
/// assert!(!p.is_usable_step(false, Foot::Left, &Pose2::new(-0.1, -p.stance_width, 0.0)));
/// ```
pub trait StepModel: Sync {
    /// Walking parameters derived from the model.
    fn params(&self) -> &WalkingParams;
    /// True when the swing sole may land at `swing` (its pose in the `support` sole's frame),
    /// in the enhanced posture if `enhanced`, else the normal one.
    fn is_usable_step(&self, enhanced: bool, support: Foot, swing: &Pose2) -> bool;
}

impl StepModel for WalkingParams {
    fn params(&self) -> &WalkingParams {
        self
    }

    /// Forward and outward of the normal placement, within the reach disc of the posture,
    /// twist at most `max_twist`.
    fn is_usable_step(&self, enhanced: bool, support: Foot, swing: &Pose2) -> bool {
        let tol = 1e-6;
        let outward = -support.side() * swing.y - self.stance_width;
        let reach = if enhanced { self.enhanced_reach } else { self.max_step_length };
        swing.x >= -tol
            && outward >= -tol
            && swing.theta.abs() <= self.max_twist + tol
            && (swing.x * swing.x + outward * outward).sqrt() <= reach + tol
    }
}

/// A robot as a [`StepModel`]: its derived walking parameters and its exact stepping-area
/// test (inverse kinematics, joint limits, static stability). What [`crate::planner::plan`] plans with, and
/// what to hand [`crate::planner::check_plan`] to verify a plan against the robot.
///
/// ```
/// use footplan_core::planner::{RobotStepModel, StepModel};
/// use footplan_core::geometry::{Foot, Pose2};
/// let robot = footplan_core::robot::Robot::saika3().unwrap();
/// let model = RobotStepModel::new(&robot).unwrap();
/// let w = model.params().stance_width;
/// assert!(model.is_usable_step(false, Foot::Left, &Pose2::new(0.1, -w, 0.0)));
/// ```
#[derive(Debug, Clone, Copy)]
pub struct RobotStepModel<'a> {
    robot: &'a crate::robot::Robot,
    params: WalkingParams,
}

impl<'a> RobotStepModel<'a> {
    /// Wraps `robot`; fails when its analysis did not yield walking parameters.
    ///
    /// ```
    /// let robot = footplan_core::robot::Robot::saika3().unwrap();
    /// assert!(footplan_core::planner::RobotStepModel::new(&robot).is_ok());
    /// ```
    pub fn new(robot: &'a crate::robot::Robot) -> crate::Result<Self> {
        Ok(Self { robot, params: robot.walking_params()? })
    }
}

impl StepModel for RobotStepModel<'_> {
    fn params(&self) -> &WalkingParams {
        &self.params
    }

    fn is_usable_step(&self, enhanced: bool, support: Foot, swing: &Pose2) -> bool {
        let posture = if enhanced { crate::robot::Posture::Enhanced } else { crate::robot::Posture::Normal };
        self.robot.is_usable_step(posture, support, *swing)
    }
}
