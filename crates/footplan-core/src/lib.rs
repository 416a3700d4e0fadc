//! Core of **footplan**: human-like footstep planning for humanoid robots, after
//! Ayaz et al., "A Human-Like Approach to Footstep Planning" (2007).
//!
//! Architecture, one module per concern:
//! - [`robot`]: URDF model, forward/inverse kinematics, centre of gravity, static stability,
//!   stepping-area rasters and the derived [`robot::WalkingParams`].
//! - [`scene`]: obstacles, start and goal, JSON format, validation, obstacle classification.
//! - [`collision`]: the chapter's mesh of segments between two stances, tested against a BVH of
//!   obstacle edges with parry.
//! - [`planner`]: the human-like branching planner, its arena tree and the exhaustive search.
//! - [`baseline`]: the Kuffner/Chestnutt-style A* (and greedy) footstep planner for comparison.
//!
//! ```
//! use footplan_core::geometry::Pose2;
//! let p = Pose2::new(1.0, 2.0, 0.0);
//! assert_eq!(p.x, 1.0);
//! ```
#![forbid(unsafe_code)]

pub mod baseline;
pub mod collision;
pub mod error;
pub mod geometry;
pub mod planner;
pub mod robot;
pub mod scene;
pub mod walking;

pub use error::{Error, Result};
