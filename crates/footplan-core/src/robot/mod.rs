//! Robot model: URDF loading, kinematics, centre of gravity, static stability, stepping areas.
//! (Being built; see issue "Workspace and robot model".)

mod params;
pub use params::WalkingParams;

/// Errors from loading or analysing a robot model.
///
/// ```
/// let e = footplan_core::robot::RobotError::Io { path: "x.urdf".into(), message: "not found".into() };
/// assert!(e.to_string().contains("x.urdf"));
/// ```
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RobotError {
    /// The file could not be read.
    #[error("cannot read robot file {path}: {message}")]
    Io {
        /// The path given.
        path: String,
        /// The operating system's message.
        message: String,
    },
}
