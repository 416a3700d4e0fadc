//! Core of **footplan**: human-like footstep planning for humanoid robots, after
//! Ayaz et al., "A Human-Like Approach to Footstep Planning" (2007).
//!
//! Architecture, one module per concern:
//! - [`robot`]: URDF model, forward/inverse kinematics, centre of gravity, static stability,
//!   stepping-area rasters and the derived [`robot::WalkingParams`].
//! - [`scene`]: obstacles, start and goal, JSON format, validation, obstacle classification.
//! - [`collision`]: the chapter's mesh of segments between two stances, tested against a BVH of
//!   obstacle edges with parry.
//! - [`footstep`]: the footstep kernel below every planner: stance, footstep and plan types,
//!   the Table 1 step kinds, the robot as a step model and the one legality rule for a step.
//! - [`search`]: search plumbing free of the domain: typed node ids, an arena tree, the node
//!   and time budget, the plan builder.
//! - [`planner`]: the dispatcher over sibling planners: the human-like branching planner and the
//!   Kuffner/Chestnutt-style A* (and greedy) baseline [`planner::astar`].
//! - [`baseline`]: compatibility paths of the A* baseline, now [`planner::astar`].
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
pub mod footstep;
pub mod geometry;
pub mod input;
pub mod planner;
pub mod robot;
pub mod route;
pub mod scene;
pub mod search;
pub mod walking;

pub use error::{Error, Result};
