//! `plan_batch`: many scenes planned in parallel on Rust threads (rayon), the GIL released.
//!
//! A parallel map over the core's `plan`, nothing more: results come back in input order,
//! one `(plan, None)` or `(None, message)` per scene, so one bad scene does not stop the rest.
//! `footplan.plan_many` (Python) adds loading, progress and the Ray backend on top.

use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;

use footplan_core::scene::Scene;

use crate::errors::{PlanError, PyResultExt};
use crate::options::plan_options;
use crate::plan::PyPlan;
use crate::robot::{PyRobot, robot_or_default};
use crate::scene::PyScene;

/// Most threads a batch starts, whatever `workers` asks.
const MAX_WORKERS: usize = 256;

/// Plans every scene with the same robot and options on `workers` threads (None: one per
/// core; at most one per scene and at most `MAX_WORKERS`). Options are those of `plan` and are
/// checked once, before any planning. Returns a list, in input order, of `(Plan, None)` or
/// `(None, error message)`.
#[pyfunction]
#[pyo3(
    signature = (scenes, robot = None, workers = None, **options),
    text_signature = "(scenes, robot=None, workers=None, **options)"
)]
pub(crate) fn plan_batch(
    py: Python<'_>,
    scenes: Vec<Bound<'_, PyScene>>,
    robot: Option<&Bound<'_, PyRobot>>,
    workers: Option<i64>,
    options: Option<&Bound<'_, PyDict>>,
) -> PyResult<Vec<(Option<PyPlan>, Option<String>)>> {
    let robot = robot_or_default(robot)?;
    let opts = plan_options(options)?;
    opts.validate().py()?;
    let refs: Vec<&Scene> = scenes.iter().map(|s| &s.get().inner).collect();
    let run = || -> Vec<Result<footplan_core::planner::Plan, String>> {
        refs.par_iter()
            .map(|scene| footplan_core::planner::plan(scene, &robot, &opts).map_err(|e| e.to_string()))
            .collect()
    };
    let results = match workers {
        None => py.detach(run),
        Some(n) if n < 1 => return Err(PlanError::new_err(format!("workers must be at least 1, got {n}"))),
        Some(n) => {
            // No more threads than scenes, nor than MAX_WORKERS: starting thousands of threads
            // takes seconds that no budget counts.
            let n = usize::try_from(n).map_or(MAX_WORKERS, |n| n.min(MAX_WORKERS)).min(refs.len().max(1));
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .map_err(|e| PlanError::new_err(format!("cannot start {n} worker threads: {e}")))?;
            py.detach(|| pool.install(run))
        }
    };
    Ok(results
        .into_iter()
        .map(|r| match r {
            Ok(p) => (Some(PyPlan::new(p)), None),
            Err(message) => (None, Some(message)),
        })
        .collect())
}
