//! The Table 1 rule: what a normal-posture step does decides its kind and so its cost.

use crate::footstep::{EPS, StepKind};
use crate::geometry::Pose2;

/// Forward offset (relative to the stance foot) beyond which a twisting step counts as
/// extended turning rather than turning on the spot, metres.
pub const EXTENDED_FORWARD: f64 = 0.02;

/// Table 1 kind of a normal-posture step whose landing is `rel` in the stance sole's frame and
/// which rotates the swing foot by `rotation` from its last pose. Counted as the human-like
/// planner counts its own steps: a twist relative to the stance foot is turning on the spot,
/// and the chapter's extended (on-walk) turning when it comes with a step forward; a foot that
/// only rotates to come parallel to the stance foot turns on the spot (the second step of a
/// pivot) but walks straight when it steps forward (the step after an on-walk turn).
///
/// ```
/// use footplan_core::footstep::step_kind;
/// use footplan_core::geometry::Pose2;
/// use footplan_core::planner::StepKind;
/// assert_eq!(step_kind(&Pose2::new(0.15, 0.16, 0.3), 0.3), StepKind::Extended);
/// assert_eq!(step_kind(&Pose2::new(0.0, 0.16, 0.3), 0.3), StepKind::Turning);
/// assert_eq!(step_kind(&Pose2::new(0.0, 0.16, 0.0), 0.3), StepKind::Turning);
/// assert_eq!(step_kind(&Pose2::new(0.15, 0.16, 0.0), 0.3), StepKind::Straight);
/// assert_eq!(step_kind(&Pose2::new(0.15, 0.16, 0.0), 0.0), StepKind::Straight);
/// ```
pub fn step_kind(rel: &Pose2, rotation: f64) -> StepKind {
    let twist = rel.theta.abs() > EPS;
    let rotates = rotation.abs() > EPS;
    match (twist, rotates, rel.x > EXTENDED_FORWARD) {
        (true, _, true) => StepKind::Extended,
        (true, _, false) | (false, true, false) => StepKind::Turning,
        (false, _, _) => StepKind::Straight,
    }
}
