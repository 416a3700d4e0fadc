//! From footsteps to walking: step timing, swing trajectories, a centre-of-mass pattern by
//! preview control on the linear inverted pendulum, whole-body leg angles and an exportable
//! timed contact sequence.
//!
//! The pipeline, one file per stage:
//! - [`timing`]: [`TimedPlan`] — single/double-support phases, lift-off and touch-down times.
//! - [`swing`]: [`SwingPlan`] — smooth sole trajectories (quintic, zero velocity at both ends):
//!   a 0.05 m bell for a normal step, the chapter's Fig. 5 lift–over–lower path for a step
//!   over an obstacle, with the apex chosen from the obstacles under the swept sole.
//! - [`zmp`]: support polygons and the ZMP reference.
//! - [`preview`]: Kajita et al. (2003) preview control; the discrete Riccati equation solved
//!   here by the structure-preserving doubling algorithm.
//! - [`pattern`]: [`WalkPattern`] — everything sampled at a fixed rate, with its checks (ZMP in
//!   the support polygon, sole boxes clear of obstacles).
//! - [`whole_body`]: leg joint angles per sample (pelvis from the CoM, both soles).
//! - [`export`]: the versioned `footplan.timed/1` JSON.
//!
//! ```
//! use footplan_core::planner::{plan, PlanOptions};
//! use footplan_core::robot::Robot;
//! use footplan_core::scene::Scene;
//! use footplan_core::walking::{WalkOptions, WalkPattern};
//! let robot = Robot::saika3().unwrap();
//! let scene = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":1,"y":0},"obstacles":[]}"#).unwrap();
//! let p = plan(&scene, &robot, &PlanOptions::default()).unwrap();
//! let opts = WalkOptions::for_robot(&robot).unwrap();
//! let walk = WalkPattern::generate(&p, &scene, &opts).unwrap();
//! assert_eq!(walk.checks().sole_intersections, 0);
//! assert_eq!(walk.checks().zmp_excursions, 0);
//! ```

pub mod export;
pub mod pattern;
pub mod preview;
pub mod swing;
pub mod timing;
pub mod whole_body;
pub mod zmp;

pub use pattern::{MAX_SAMPLES, PatternChecks, WalkOptions, WalkPattern};
pub use preview::{PreviewController, PreviewOptions};
pub use swing::{SwingOptions, SwingPlan, SwingProfile, SwingTrajectory};
pub use timing::{Phase, PhaseKind, TimedPlan, TimedStep, TimingOptions};
pub use whole_body::{WholeBody, WholeBodyMotion};

use crate::robot::RobotError;

/// Errors of the walking pipeline.
///
/// ```
/// let e = footplan_core::walking::WalkingError::Option("dt must be positive".into());
/// assert!(e.to_string().contains("dt"));
/// ```
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum WalkingError {
    /// An option is out of range.
    #[error("invalid walking option: {0}")]
    Option(String),
    /// The plan cannot be walked (not found, fewer than two feet, non-finite poses).
    #[error("plan cannot be walked: {0}")]
    Plan(String),
    /// A footstep's sole lands on an obstacle, so no swing can keep clear of it.
    #[error("footstep {step} ({foot}) lands on obstacle {obstacle}")]
    LandsOnObstacle {
        /// Index into the plan's footsteps.
        step: usize,
        /// "left" or "right".
        foot: &'static str,
        /// Obstacle id.
        obstacle: u32,
    },
    /// The pattern would hold more samples than [`MAX_SAMPLES`] (a trip of hours, or a tiny `dt`).
    #[error(
        "the walking pattern would hold {samples:.0} samples ({duration_s:.0} s at dt = {dt} s), more than the {limit} a pattern may hold: walk a shorter plan or sample more coarsely"
    )]
    TooManySamples {
        /// Samples the pattern would hold.
        samples: f64,
        /// The walk's duration, seconds.
        duration_s: f64,
        /// The sample period, seconds.
        dt: f64,
        /// [`MAX_SAMPLES`].
        limit: usize,
    },
    /// The preview-control gains could not be computed.
    #[error("preview control: {0}")]
    Riccati(String),
    /// A pose of the whole-body motion is out of the legs' reach or joint limits.
    #[error("whole-body motion at t = {t:.3} s: {foot} leg: {reason}")]
    Unreachable {
        /// Sample time, seconds.
        t: f64,
        /// "left" or "right".
        foot: &'static str,
        /// What failed: out of reach, or the joint and its limits.
        reason: String,
    },
    /// The robot model could not answer (kinematics, missing legs).
    #[error(transparent)]
    Robot(#[from] RobotError),
}

/// Result alias of the walking pipeline.
pub type Result<T, E = WalkingError> = std::result::Result<T, E>;

/// Standard gravity, m/s².
pub const GRAVITY: f64 = 9.80665;

/// True when `v` is finite and strictly positive.
pub(crate) fn positive(v: f64) -> bool {
    v.is_finite() && v > 0.0
}

/// Quintic smooth step on [0, 1]: zero velocity and acceleration at both ends.
///
/// ```
/// use footplan_core::walking::smoothstep5;
/// assert_eq!(smoothstep5(0.0), 0.0);
/// assert_eq!(smoothstep5(1.0), 1.0);
/// assert!((smoothstep5(0.5) - 0.5).abs() < 1e-12);
/// ```
pub fn smoothstep5(s: f64) -> f64 {
    let s = s.clamp(0.0, 1.0);
    s * s * s * (10.0 + s * (-15.0 + 6.0 * s))
}
