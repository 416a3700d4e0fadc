//! Reading input files (scenes, URDFs, sidecars, meshes) with a size limit, so that a wrong path (`/dev/zero`, a video, a log
//! that is still growing) fails at once with a clear message instead of filling memory.
//!
//! The limit is [`DEFAULT_MAX_INPUT_BYTES`] unless the environment variable
//! [`MAX_INPUT_BYTES_ENV`] gives another number of bytes; the `*_with_limit` loaders of
//! [`crate::scene::Scene`] take it explicitly.
//!
//! ```
//! use footplan_core::input::{read_text, ReadError};
//! let dir = std::env::temp_dir().join("footplan-input-doc");
//! std::fs::create_dir_all(&dir).unwrap();
//! let path = dir.join("big.json");
//! std::fs::write(&path, "x".repeat(100)).unwrap();
//! assert_eq!(read_text(&path, 100).unwrap().len(), 100);
//! assert!(matches!(read_text(&path, 99), Err(ReadError::TooLarge { limit: 99, .. })));
//! ```

use std::io::Read;
use std::path::Path;

/// The default largest input file: 64 MiB, far above any scene or URDF seen (the 20,000-obstacle
/// scene is about 4 MB) and far below what would strain a controller's memory.
///
/// ```
/// assert_eq!(footplan_core::input::DEFAULT_MAX_INPUT_BYTES, 64 << 20);
/// ```
pub const DEFAULT_MAX_INPUT_BYTES: u64 = 64 << 20;

/// The environment variable that overrides [`DEFAULT_MAX_INPUT_BYTES`] (a positive integer
/// number of bytes; anything else is ignored).
///
/// ```
/// assert_eq!(footplan_core::input::MAX_INPUT_BYTES_ENV, "FOOTPLAN_MAX_INPUT_BYTES");
/// ```
pub const MAX_INPUT_BYTES_ENV: &str = "FOOTPLAN_MAX_INPUT_BYTES";

/// Why a file could not be read. Messages are one line and name the path.
///
/// ```
/// let e = footplan_core::input::ReadError::TooLarge { path: "a.json".into(), limit: 10 };
/// assert_eq!(e.to_string(), "a.json: file is larger than the 10-byte input limit (set FOOTPLAN_MAX_INPUT_BYTES to raise it)");
/// ```
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum ReadError {
    /// Opening or reading failed.
    #[error("{path}: {message}")]
    Io {
        /// The path as given.
        path: String,
        /// The operating system's message.
        message: String,
    },
    /// The file holds more than the limit.
    #[error("{path}: file is larger than the {limit}-byte input limit (set {MAX_INPUT_BYTES_ENV} to raise it)")]
    TooLarge {
        /// The path as given.
        path: String,
        /// The limit in bytes.
        limit: u64,
    },
    /// The file is not UTF-8 text.
    #[error("{path}: not UTF-8 text")]
    NotText {
        /// The path as given.
        path: String,
    },
}

/// The limit in force: [`MAX_INPUT_BYTES_ENV`] when it holds a positive integer, else
/// [`DEFAULT_MAX_INPUT_BYTES`].
///
/// ```
/// assert!(footplan_core::input::max_input_bytes() > 0);
/// ```
pub fn max_input_bytes() -> u64 {
    std::env::var(MAX_INPUT_BYTES_ENV)
        .ok()
        .and_then(|v| v.trim().parse::<u64>().ok())
        .filter(|&n| n > 0)
        .unwrap_or(DEFAULT_MAX_INPUT_BYTES)
}

/// Reads a UTF-8 text file of at most `limit` bytes. Reads at most `limit + 1` bytes whatever
/// the file is (a device, a pipe, a growing file), so memory stays bounded by the limit.
///
/// ```
/// let e = footplan_core::input::read_text("/nonexistent/x.urdf", 1000).unwrap_err();
/// assert!(e.to_string().starts_with("/nonexistent/x.urdf: "));
/// ```
pub fn read_text(path: impl AsRef<Path>, limit: u64) -> Result<String, ReadError> {
    let path = path.as_ref();
    let bytes = read_bytes(path, limit)?;
    String::from_utf8(bytes).map_err(|_| ReadError::NotText { path: one_line(&path.display().to_string()) })
}

/// Reads a file of at most `limit` bytes (a mesh, say), reading at most `limit + 1` bytes.
///
/// ```
/// let e = footplan_core::input::read_bytes("/dev/zero", 10).unwrap_err();
/// assert!(e.to_string().contains("10-byte input limit"));
/// ```
pub fn read_bytes(path: impl AsRef<Path>, limit: u64) -> Result<Vec<u8>, ReadError> {
    let path = path.as_ref();
    let shown = one_line(&path.display().to_string());
    let io = |e: std::io::Error| ReadError::Io { path: shown.clone(), message: one_line(&e.to_string()) };
    let file = std::fs::File::open(path).map_err(io)?;
    let mut bytes = Vec::new();
    file.take(limit.saturating_add(1)).read_to_end(&mut bytes).map_err(io)?;
    if bytes.len() as u64 > limit {
        return Err(ReadError::TooLarge { path: shown, limit });
    }
    Ok(bytes)
}

impl ReadError {
    /// The message without the path, for callers that name the path themselves.
    ///
    /// ```
    /// let e = footplan_core::input::ReadError::NotText { path: "a.urdf".into() };
    /// assert_eq!(e.reason(), "not UTF-8 text");
    /// ```
    pub fn reason(&self) -> String {
        match self {
            ReadError::Io { message, .. } => message.clone(),
            ReadError::TooLarge { limit, .. } => {
                format!("file is larger than the {limit}-byte input limit (set {MAX_INPUT_BYTES_ENV} to raise it)")
            }
            ReadError::NotText { .. } => "not UTF-8 text".to_string(),
        }
    }

    /// The path as given.
    ///
    /// ```
    /// let e = footplan_core::input::ReadError::NotText { path: "a.urdf".into() };
    /// assert_eq!(e.path(), "a.urdf");
    /// ```
    pub fn path(&self) -> &str {
        match self {
            ReadError::Io { path, .. } | ReadError::TooLarge { path, .. } | ReadError::NotText { path } => path,
        }
    }
}

fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dev_zero_is_refused_without_reading_it_all() {
        let e = read_text("/dev/zero", 1 << 20).unwrap_err();
        assert!(matches!(e, ReadError::TooLarge { limit: 1_048_576, .. }), "{e}");
    }

    #[test]
    fn a_directory_is_an_io_error() {
        let e = read_text(std::env::temp_dir(), 1000).unwrap_err();
        assert!(matches!(e, ReadError::Io { .. }), "{e}");
    }

    #[test]
    fn binary_is_not_text() {
        let path = std::env::temp_dir().join("footplan-input-binary.bin");
        std::fs::write(&path, [0xff, 0xfe, 0x00]).unwrap();
        assert!(matches!(read_text(&path, 10), Err(ReadError::NotText { .. })));
    }

    #[test]
    fn exactly_the_limit_is_accepted() {
        let path = std::env::temp_dir().join("footplan-input-exact.txt");
        std::fs::write(&path, "abcd").unwrap();
        assert_eq!(read_text(&path, 4).unwrap(), "abcd");
        assert!(read_text(&path, 3).is_err());
    }
}
