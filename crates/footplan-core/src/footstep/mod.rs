//! The footstep kernel, below every planner and above [`crate::collision`]: the stance and
//! footstep types, [`StepKind`] and the Table 1 rule that gives a step its kind
//! ([`step_kind`]), the robot as a [`StepModel`], the plan types, and the one legality rule
//! for a footstep ([`check_footstep`]) that every planner and [`check_plan`] apply.
//!
//! ```
//! use footplan_core::footstep::{Stance, StepKind};
//! use footplan_core::geometry::Pose2;
//! let s = Stance::from_body(&Pose2::new(0.0, 0.0, 0.0), 0.16);
//! assert_eq!(StepKind::Straight.cost(), 1);
//! assert!((s.body().x).abs() < 1e-12);
//! ```

mod kind;
mod legal;
mod model;
mod stance;
mod start;
mod types;
mod verify;

pub use kind::{EXTENDED_FORWARD, step_kind};
pub use legal::{PassOver, StepRules, SwingPosture, Violation, check_footstep};
pub(crate) use model::Memoized;
pub use model::{RobotStepModel, StepModel};
pub use stance::Stance;
pub use start::check_start;
pub use types::{AlternativePath, Footstep, Plan, PlanMethod, PlanStats, PlanStatus, RobotSummary, StepKind};
pub use verify::{check_plan, check_plan_with};

/// Numerical slack for "no twist" and "already there" decisions (metres or radians), the one
/// every planner uses.
///
/// ```
/// assert_eq!(footplan_core::footstep::EPS, 1e-9);
/// ```
pub const EPS: f64 = 1e-9;

/// The heading a plan ends with, facing from `current`: the goal's heading `goal` moved toward
/// `current` by at most `tolerance` (so a tolerance saves exactly the turning it allows), or
/// `current` itself when the goal has no heading.
///
/// ```
/// use footplan_core::footstep::final_heading;
/// assert_eq!(final_heading(Some(1.0), 0.0, 0.0), 1.0);
/// assert!((final_heading(Some(1.0), 0.0, 0.25) - 0.75).abs() < 1e-12);
/// assert_eq!(final_heading(Some(1.0), 0.9, 0.25), 0.9);
/// assert_eq!(final_heading(None, 0.3, 0.0), 0.3);
/// ```
pub fn final_heading(goal: Option<f64>, current: f64, tolerance: f64) -> f64 {
    match goal {
        None => current,
        Some(t) => {
            let d = crate::geometry::wrap_angle(current - t);
            if d.abs() <= tolerance { current } else { t + d.clamp(-tolerance, tolerance) }
        }
    }
}

/// One splitmix64 finalising round: a well-mixed 64-bit hash of `z`, the mixer behind every
/// hashed key of the planners (lattice cells, pivot identities).
///
/// ```
/// use footplan_core::footstep::mix64;
/// assert_ne!(mix64(1), mix64(2));
/// assert_eq!(mix64(0), 0);
/// ```
pub fn mix64(z: u64) -> u64 {
    let mut z = z;
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}
