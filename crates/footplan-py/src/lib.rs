//! PyO3 bindings of footplan: conversion and delegation only, no planning logic.
//!
//! Built by maturin into the `footplan._core` extension module of the `footplan` Python
//! package (the pure-Python part lives in `python/footplan`). Every function converts its
//! Python arguments, calls `footplan_core`, and converts the result back; errors become
//! `footplan.FootplanError` subclasses carrying the core's one-line message.
//!
//! One file per concern: `errors` (exceptions), `convert` (Python values, arrays, option
//! strings), `options` (keyword arguments → `PlanOptions`, the core's defaults), `robot`,
//! `scene`, `plan`, `batch` (many scenes on Rust threads), `interrupt` (Ctrl-C during a plan,
//! streamed output), `walking` (timed steps, the walking pattern).

mod batch;
mod convert;
mod errors;
mod interrupt;
mod options;
mod plan;
mod robot;
mod scene;
mod walking;

use pyo3::prelude::*;

use footplan_core::robot::CellClass;

// The names the single-file binding had at its root, so that a module written against it
// (`crate::PyRobot`, `crate::PyResultExt`, ...) still finds them.
#[allow(unused_imports)]
pub(crate) use convert::{homogeneous, joint_vector, to_py_value, value_to_py};
#[allow(unused_imports)]
pub(crate) use errors::{FootplanError, PlanError, PyResultExt, RobotError, SceneError, ToPyErr};
#[allow(unused_imports)]
pub(crate) use plan::{PyFootstep, PyPlan};
#[allow(unused_imports)]
pub(crate) use robot::{PyRobot, PySteppingArea, robot_or_default, saika3};
#[allow(unused_imports)]
pub(crate) use scene::PyScene;

/// The compiled core of the `footplan` Python package.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    errors::register(m)?;
    m.add("STABLE_REACHABLE", CellClass::StableReachable as i8)?;
    m.add("JOINT_LIMITED", CellClass::JointLimited as i8)?;
    m.add("ON_OTHER_FOOT", CellClass::OnOtherFoot as i8)?;
    m.add("UNSTABLE", CellClass::Unstable as i8)?;
    m.add("PLAN_DEFAULTS", options::plan_defaults(py)?)?;
    m.add("AREA_DEFAULTS", options::area_defaults(py)?)?;
    m.add("CHOICES", options::plan_choices(py)?)?;
    m.add_class::<PyRobot>()?;
    m.add_class::<PySteppingArea>()?;
    m.add_function(wrap_pyfunction!(robot::stepping_area, m)?)?;
    m.add_class::<PyScene>()?;
    m.add_class::<PyFootstep>()?;
    m.add_class::<PyPlan>()?;
    m.add_function(wrap_pyfunction!(plan::plan, m)?)?;
    m.add_function(wrap_pyfunction!(batch::plan_batch, m)?)?;
    walking::register(m)?;
    Ok(())
}
