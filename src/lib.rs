//! `footplan`: human-like footstep planning for humanoid robots.
//!
//! This crate re-exports [`footplan_core`]; see its documentation for the modules
//! (`robot`, `scene`, `collision`, `planner`, `baseline`).
//!
//! ```
//! use footplan::geometry::{Foot, Pose2};
//! assert_eq!(Foot::Left.other(), Foot::Right);
//! assert!(Pose2::new(0.0, 0.0, 0.0).is_finite());
//! ```
pub use footplan_core::*;
