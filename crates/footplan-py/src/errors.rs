//! The Python exception hierarchy and the mapping of core errors onto it.
//!
//! Every exception is a `ValueError` subclass rooted at `footplan.FootplanError`; the message is
//! the core error's one-line `Display` text, unchanged.

use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

create_exception!(footplan, FootplanError, PyValueError, "Base class of every footplan error (a ValueError).");
create_exception!(footplan, RobotError, FootplanError, "The robot model could not be loaded or analysed.");
create_exception!(footplan, SceneError, FootplanError, "The scene is malformed or inconsistent with the robot.");
create_exception!(footplan, PlanError, FootplanError, "The planner was given an invalid configuration.");

/// Maps a core error to the matching Python exception, keeping the Display text.
pub(crate) trait ToPyErr {
    fn to_py(self) -> PyErr;
}

impl ToPyErr for footplan_core::Error {
    fn to_py(self) -> PyErr {
        use footplan_core::Error as E;
        let msg = self.to_string();
        match self {
            E::Robot(_) => RobotError::new_err(msg),
            E::Scene(_) => SceneError::new_err(msg),
            E::Plan(_) => PlanError::new_err(msg),
            _ => FootplanError::new_err(msg),
        }
    }
}

impl ToPyErr for footplan_core::robot::RobotError {
    fn to_py(self) -> PyErr {
        RobotError::new_err(self.to_string())
    }
}

impl ToPyErr for footplan_core::scene::SceneError {
    fn to_py(self) -> PyErr {
        SceneError::new_err(self.to_string())
    }
}

impl ToPyErr for footplan_core::planner::PlanError {
    fn to_py(self) -> PyErr {
        PlanError::new_err(self.to_string())
    }
}

/// `result.map_err(ToPyErr::to_py)` spelled shorter.
pub(crate) trait PyResultExt<T> {
    fn py(self) -> PyResult<T>;
}

impl<T, E: ToPyErr> PyResultExt<T> for Result<T, E> {
    fn py(self) -> PyResult<T> {
        self.map_err(ToPyErr::to_py)
    }
}

/// Registers the exception classes on the module.
pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("FootplanError", py.get_type::<FootplanError>())?;
    m.add("RobotError", py.get_type::<RobotError>())?;
    m.add("SceneError", py.get_type::<SceneError>())?;
    m.add("PlanError", py.get_type::<PlanError>())?;
    Ok(())
}
