//! The versioned `footplan.timed/1` JSON (filled in with the export commit).
