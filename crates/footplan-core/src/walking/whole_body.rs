//! Whole-body leg angles per sample (placeholder, filled in the IK commit).

/// Whole-body solver.
///
/// ```
/// let _ = footplan_core::walking::WholeBody;
/// ```
#[derive(Debug, Clone, Copy)]
pub struct WholeBody;

/// Joint angles per sample.
///
/// ```
/// let _ = footplan_core::walking::WholeBodyMotion::default();
/// ```
#[derive(Debug, Clone, Default)]
pub struct WholeBodyMotion;
