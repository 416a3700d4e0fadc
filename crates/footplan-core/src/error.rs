//! The crate-wide error type: every fallible public function returns [`Result`].
//!
//! Each module owns a typed error enum; [`Error`] wraps them so callers can match on the
//! module that failed or simply print the one-line message. The planners' [`PlanError`] is
//! defined here (and re-exported as `planner::PlanError`), so that this module, which the
//! footstep kernel uses, imports nothing from the planners above it.

/// Any error footplan can report. The `Display` text is a single line suitable for a CLI.
///
/// ```
/// use footplan_core::Error;
/// let e: Error = footplan_core::scene::SceneError::Json("unexpected end".into()).into();
/// assert!(e.to_string().contains("unexpected end"));
/// ```
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The robot model could not be loaded or analysed.
    #[error(transparent)]
    Robot(#[from] crate::robot::RobotError),
    /// The scene is malformed or inconsistent with the robot.
    #[error(transparent)]
    Scene(#[from] crate::scene::SceneError),
    /// The planner was given an invalid configuration.
    #[error(transparent)]
    Plan(#[from] PlanError),
}

/// Errors from planner configuration.
///
/// ```
/// let e = footplan_core::planner::PlanError::Config("mesh_lines must be odd".into());
/// assert!(e.to_string().contains("odd"));
/// ```
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum PlanError {
    /// An option is out of range.
    #[error("invalid planner option: {0}")]
    Config(String),
}

/// `Result` with footplan's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
