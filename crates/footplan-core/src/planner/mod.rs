//! The human-like footstep planner (sections 3–5 of the chapter) and the plan types shared
//! with the baseline planners.

mod types;
pub use types::{AlternativePath, Footstep, Plan, PlanStats, PlanStatus, RobotSummary, StepKind};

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
