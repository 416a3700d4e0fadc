//! Walking parameters derived from the robot analysis: the only place the planners read step
//! lengths, gaps, twists and body dimensions from.

use serde::{Deserialize, Serialize};

/// Everything the planners need to know about the robot, derived from its model by
/// [`crate::robot::Robot::walking_params`]. No planner hard-codes any of these numbers.
///
/// Distances in metres, angles in radians. Lateral offsets are between sole centres.
///
/// ```
/// use footplan_core::robot::WalkingParams;
/// let p = WalkingParams::example();
/// assert!(p.validate().is_ok());
/// assert!(p.turning_radius() > 0.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WalkingParams {
    /// Sole length (along the foot's heading).
    pub foot_length: f64,
    /// Sole width (across the foot).
    pub foot_width: f64,
    /// Distance between the two sole centres in the normal stance.
    pub stance_width: f64,
    /// Full width across the arms' outer ends.
    pub arm_span: f64,
    /// Height of the arms' lowest point above the floor in the normal posture.
    pub arm_height: f64,
    /// Longest straight forward step (normal posture), swing-foot centre offset from the
    /// stance foot along its heading.
    pub max_step_length: f64,
    /// Largest outward lateral offset of the swing foot beyond the normal stance width.
    pub lateral_range: f64,
    /// Largest leg twist (relative foot yaw) in one step, normal posture.
    pub max_twist: f64,
    /// Forward offset usable in an extended (on-walk) turning step at any twist up to
    /// `max_twist`.
    pub extended_step_length: f64,
    /// Longest forward offset in the enhanced (lowered-hip) posture.
    pub enhanced_reach: f64,
    /// Height of the ankle top above the sole: type-1 obstacles are at most this tall (and
    /// lower than `enhanced_swing_height`, [`crate::scene::Obstacle::classify`]).
    pub step_over_height: f64,
    /// Gap between the current and next placement of the swing foot in the enhanced posture:
    /// the widest obstacle that can be stepped over.
    pub step_over_width: f64,
    /// Foot lift of an ordinary step.
    pub normal_swing_height: f64,
    /// Foot lift of an enhanced (stepping-over) step.
    pub enhanced_swing_height: f64,
}

impl WalkingParams {
    /// Radius of the circle the sole centres lie on around the body centre in the normal
    /// stance: (foot width + gap between the feet) / 2 (section 4.2, Fig. 3).
    ///
    /// ```
    /// let p = footplan_core::robot::WalkingParams::example();
    /// assert!((p.turning_radius() - p.stance_width / 2.0).abs() < 1e-12);
    /// ```
    pub fn turning_radius(&self) -> f64 {
        self.stance_width / 2.0
    }

    /// Half the diagonal of the double-support rectangle: the pivot distance `d` for type-1
    /// and type-2 obstacles (section 5.3).
    ///
    /// ```
    /// let p = footplan_core::robot::WalkingParams::example();
    /// assert!(p.support_half_diagonal() > p.foot_length / 2.0);
    /// ```
    pub fn support_half_diagonal(&self) -> f64 {
        let w = self.stance_width + self.foot_width;
        (w * w + self.foot_length * self.foot_length).sqrt() / 2.0
    }

    /// Pivot distance for type-3 obstacles: the arms, not the feet, are closest, so the
    /// berth is half the diagonal of the rectangle spanned by the arms and the soles.
    ///
    /// ```
    /// let p = footplan_core::robot::WalkingParams::example();
    /// assert!(p.arm_half_diagonal() > p.support_half_diagonal());
    /// ```
    pub fn arm_half_diagonal(&self) -> f64 {
        let w = self.arm_span.max(self.stance_width + self.foot_width);
        (w * w + self.foot_length * self.foot_length).sqrt() / 2.0
    }

    /// Checks that every field is finite and positive and that the numbers are mutually
    /// consistent (e.g. the soles of the normal stance do not overlap).
    ///
    /// ```
    /// let mut p = footplan_core::robot::WalkingParams::example();
    /// p.max_step_length = -1.0;
    /// assert!(p.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<(), String> {
        let fields = [
            ("foot_length", self.foot_length),
            ("foot_width", self.foot_width),
            ("stance_width", self.stance_width),
            ("arm_span", self.arm_span),
            ("arm_height", self.arm_height),
            ("max_step_length", self.max_step_length),
            ("max_twist", self.max_twist),
            ("extended_step_length", self.extended_step_length),
            ("enhanced_reach", self.enhanced_reach),
            ("step_over_height", self.step_over_height),
            ("normal_swing_height", self.normal_swing_height),
            ("enhanced_swing_height", self.enhanced_swing_height),
        ];
        for (name, v) in fields {
            if !v.is_finite() || v <= 0.0 {
                return Err(format!("walking parameter {name} must be finite and > 0, got {v}"));
            }
        }
        if !self.lateral_range.is_finite() || self.lateral_range < 0.0 {
            return Err(format!("walking parameter lateral_range must be >= 0, got {}", self.lateral_range));
        }
        if !self.step_over_width.is_finite() || self.step_over_width < 0.0 {
            return Err(format!("walking parameter step_over_width must be >= 0, got {}", self.step_over_width));
        }
        if self.stance_width <= self.foot_width {
            return Err(format!(
                "stance_width {} must exceed foot_width {}: the soles would overlap",
                self.stance_width, self.foot_width
            ));
        }
        Ok(())
    }

    /// Plausible Saika-3-like numbers for documentation examples and unit tests of code that
    /// only needs *some* consistent parameters. Real planning reads
    /// [`crate::robot::Robot::walking_params`].
    ///
    /// ```
    /// assert!(footplan_core::robot::WalkingParams::example().max_twist > 0.0);
    /// ```
    pub fn example() -> Self {
        Self {
            foot_length: 0.18,
            foot_width: 0.10,
            stance_width: 0.16,
            arm_span: 0.46,
            arm_height: 0.6,
            max_step_length: 0.15,
            lateral_range: 0.06,
            max_twist: 0.5,
            extended_step_length: 0.10,
            enhanced_reach: 0.26,
            step_over_height: 0.10,
            step_over_width: 0.08,
            normal_swing_height: 0.05,
            enhanced_swing_height: 0.12,
        }
    }
}
