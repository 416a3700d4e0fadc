//! The crate-wide error type: every fallible public function returns [`Result`].
//!
//! Each module owns a typed error enum; [`Error`] wraps them so callers can match on the
//! module that failed or simply print the one-line message.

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
    Plan(#[from] crate::planner::PlanError),
}

/// `Result` with footplan's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
