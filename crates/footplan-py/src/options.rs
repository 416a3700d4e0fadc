//! Option names and values: the choice tables of every string option, and the one place where
//! Python keyword arguments become the core's `PlanOptions`.
//!
//! Defaults are the core's: an option left out (or `None`) keeps `PlanOptions::default()`'s
//! value, and `PLAN_DEFAULTS` shows those values to Python (the CLI help reads it), so no
//! default is written twice. Planner-specific options (today none for the A*) are rows of
//! `apply` below.

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};

use footplan_core::geometry::Foot;
use footplan_core::planner::{PlanOptions, PlannerKind, SearchMode};
use footplan_core::robot::{Posture, SteppingAreaOptions};

use crate::convert::{Choice, Chosen, short_repr};
use crate::errors::{PlanError, RobotError};

impl Choice for PlannerKind {
    const WHAT: &'static str = "planner";
    const CHOICES: &'static [(&'static str, Self)] =
        &[("humanlike", PlannerKind::HumanLike), ("astar", PlannerKind::AStar), ("greedy", PlannerKind::Greedy)];
    fn error(message: String) -> PyErr {
        PlanError::new_err(message)
    }
}

impl Choice for SearchMode {
    const WHAT: &'static str = "search";
    const CHOICES: &'static [(&'static str, Self)] =
        &[("bnb", SearchMode::BranchAndBound), ("exhaustive", SearchMode::Exhaustive)];
    fn error(message: String) -> PyErr {
        PlanError::new_err(message)
    }
}

impl Choice for Posture {
    const WHAT: &'static str = "posture";
    const CHOICES: &'static [(&'static str, Self)] = &[("normal", Posture::Normal), ("enhanced", Posture::Enhanced)];
    fn error(message: String) -> PyErr {
        RobotError::new_err(message)
    }
}

impl Choice for Foot {
    const WHAT: &'static str = "foot";
    const CHOICES: &'static [(&'static str, Self)] = &[("left", Foot::Left), ("right", Foot::Right)];
    fn error(message: String) -> PyErr {
        RobotError::new_err(message)
    }
}

/// The keyword arguments `plan`, `plan_batch` and `footplan.plan_many` accept, in the order
/// the documentation lists them.
pub(crate) const PLAN_OPTION_NAMES: &[&str] = &[
    "planner",
    "search",
    "mesh_lines",
    "max_nodes",
    "timeout_ms",
    "clearance",
    "goal_tolerance",
    "heading_tolerance",
    "shortcut",
    "merge_pivots",
    "widen",
    "fallback",
];

fn count(v: &Bound<'_, PyAny>, name: &str) -> PyResult<usize> {
    if v.cast::<pyo3::types::PyInt>().is_ok() && v.extract::<i64>().is_err() {
        // An integer all the same, past what a budget or count can be (or below zero).
        if v.lt(0).unwrap_or(false) {
            return Err(PlanError::new_err(format!("{name} must be a positive integer, got {}", short_repr(v))));
        }
        return Err(PlanError::new_err(format!("{name} is too large (at most {}), got {}", i64::MAX, short_repr(v))));
    }
    let n: i64 =
        v.extract().map_err(|_| PlanError::new_err(format!("{name} must be an integer, got {}", short_repr(v))))?;
    usize::try_from(n).map_err(|_| PlanError::new_err(format!("{name} must be a positive integer, got {n}")))
}

fn number(v: &Bound<'_, PyAny>, name: &str) -> PyResult<f64> {
    if v.cast::<PyString>().is_ok() {
        return Err(PlanError::new_err(format!("{name} must be a number, got {}", short_repr(v))));
    }
    v.extract().map_err(|_| PlanError::new_err(format!("{name} must be a number, got {}", short_repr(v))))
}

fn flag(v: &Bound<'_, PyAny>, name: &str) -> PyResult<bool> {
    v.extract().map_err(|_| PlanError::new_err(format!("{name} must be True or False, got {}", short_repr(v))))
}

/// Sets option `name` from `v` (not None).
fn apply(opts: &mut PlanOptions, name: &str, v: &Bound<'_, PyAny>) -> PyResult<()> {
    match name {
        "planner" => opts.planner = v.extract::<Chosen<PlannerKind>>()?.0,
        "search" => opts.search = v.extract::<Chosen<SearchMode>>()?.0,
        "mesh_lines" => opts.mesh_lines = count(v, name)?,
        "max_nodes" => opts.max_nodes = Some(count(v, name)?),
        "timeout_ms" => opts.timeout_ms = Some(number(v, name)?),
        "clearance" => opts.clearance = number(v, name)?,
        "goal_tolerance" => opts.goal_tolerance = number(v, name)?,
        "heading_tolerance" => opts.heading_tolerance = number(v, name)?,
        "shortcut" => opts.shortcut = flag(v, name)?,
        "merge_pivots" => opts.merge_pivots = flag(v, name)?,
        "widen" => opts.widen = flag(v, name)?,
        "fallback" => opts.fallback = flag(v, name)?,
        other => {
            return Err(PlanError::new_err(format!(
                "unknown plan option '{other}' (expected one of {})",
                PLAN_OPTION_NAMES.join(", ")
            )));
        }
    }
    Ok(())
}

/// `PlanOptions` from keyword arguments: left-out and `None` options keep the core's default.
/// Ranges are checked by the core (`PlanOptions::validate`), here only types and names.
pub(crate) fn plan_options(kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<PlanOptions> {
    let mut opts = PlanOptions::default();
    if let Some(kwargs) = kwargs {
        for (k, v) in kwargs.iter() {
            let name: String = k.extract()?;
            if !v.is_none() {
                apply(&mut opts, &name, &v)?;
            }
        }
    }
    Ok(opts)
}

/// The core's default options as a dict keyed like the keyword arguments (`None`: no limit).
pub(crate) fn plan_defaults(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let o = PlanOptions::default();
    let d = PyDict::new(py);
    d.set_item("planner", PlannerKind::name_of(o.planner))?;
    d.set_item("search", SearchMode::name_of(o.search))?;
    d.set_item("mesh_lines", o.mesh_lines)?;
    d.set_item("max_nodes", o.max_nodes)?;
    d.set_item("timeout_ms", o.timeout_ms)?;
    d.set_item("clearance", o.clearance)?;
    d.set_item("goal_tolerance", o.goal_tolerance)?;
    d.set_item("heading_tolerance", o.heading_tolerance)?;
    d.set_item("shortcut", o.shortcut)?;
    d.set_item("merge_pivots", o.merge_pivots)?;
    d.set_item("widen", o.widen)?;
    d.set_item("fallback", o.fallback)?;
    Ok(d)
}

/// The core's default stepping-area options (`SteppingAreaOptions::default()`), keyed like
/// `stepping_area`'s keywords.
pub(crate) fn area_defaults(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let o = SteppingAreaOptions::default();
    let d = PyDict::new(py);
    d.set_item("posture", Posture::name_of(o.posture))?;
    d.set_item("support", Foot::name_of(o.support))?;
    d.set_item("size", o.size)?;
    d.set_item("resolution", o.resolution)?;
    d.set_item("foot_turn", o.foot_turn)?;
    Ok(d)
}

/// The allowed names of every string option, for the CLI's `choices`.
pub(crate) fn plan_choices(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    fn names<T: Choice>() -> Vec<&'static str> {
        T::CHOICES.iter().map(|(n, _)| *n).collect()
    }
    let d = PyDict::new(py);
    d.set_item("planner", names::<PlannerKind>())?;
    d.set_item("search", names::<SearchMode>())?;
    d.set_item("posture", names::<Posture>())?;
    d.set_item("foot", names::<Foot>())?;
    Ok(d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn canonical_names_are_the_cores() {
        for (name, kind) in PlannerKind::CHOICES {
            assert_eq!(PlannerKind::name_of(*kind), *name);
            assert_eq!(kind.name(), *name);
            assert_eq!(name.parse::<PlannerKind>().ok(), Some(*kind));
        }
        for (name, mode) in SearchMode::CHOICES {
            assert_eq!(name.parse::<SearchMode>().ok(), Some(*mode));
        }
        for (name, foot) in Foot::CHOICES {
            assert_eq!(foot.name(), *name);
        }
        for (name, posture) in Posture::CHOICES {
            assert_eq!(posture.name(), *name);
        }
    }
}
