//! Scenes: obstacles, start and goal, JSON format, validation and classification.

/// Errors from parsing or validating a scene.
///
/// ```
/// let e = footplan_core::scene::SceneError::Json("bad".into());
/// assert!(e.to_string().contains("bad"));
/// ```
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SceneError {
    /// The text is not valid scene JSON.
    #[error("invalid scene JSON: {0}")]
    Json(String),
}
