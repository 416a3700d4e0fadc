//! `Footstep`, `Plan` and `plan()`: planning one scene, and plans to and from JSON.

use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

use footplan_core::planner::{Footstep, Plan};

use crate::convert::{py_to_value, to_py_value, value_to_py};
use crate::errors::{FootplanError, PyResultExt};
use crate::interrupt::{PyTextWriter, interruptible};
use crate::options::plan_options;
use crate::robot::{PyRobot, robot_or_default};
use crate::scene::PyScene;

/// One foot placement of a plan.
#[pyclass(name = "Footstep", module = "footplan", frozen)]
#[derive(Clone)]
pub(crate) struct PyFootstep {
    pub(crate) inner: Footstep,
}

#[pymethods]
impl PyFootstep {
    /// "left" or "right".
    #[getter]
    fn foot(&self) -> &'static str {
        self.inner.foot.name()
    }
    /// Sole-centre x, metres.
    #[getter]
    fn x(&self) -> f64 {
        self.inner.pose.x
    }
    /// Sole-centre y, metres.
    #[getter]
    fn y(&self) -> f64 {
        self.inner.pose.y
    }
    /// Sole heading, radians.
    #[getter]
    fn theta(&self) -> f64 {
        self.inner.pose.theta
    }
    /// "initial", "straight", "turning", "extended" or "enhanced".
    #[getter]
    fn kind(&self) -> &'static str {
        self.inner.kind.name()
    }
    /// Cost of the placement (Table 1 of the chapter).
    #[getter]
    fn cost(&self) -> u32 {
        self.inner.cost
    }
    /// Peak foot lift of the swing, metres.
    #[getter]
    fn swing_height(&self) -> f64 {
        self.inner.swing_height
    }
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other.cast::<PyFootstep>().is_ok_and(|o| o.get().inner == self.inner)
    }
    fn __repr__(&self) -> String {
        format!(
            "Footstep(foot='{}', x={:.4}, y={:.4}, theta={:.4}, kind='{}', cost={}, swing_height={:.3})",
            self.foot(),
            self.x(),
            self.y(),
            self.theta(),
            self.kind(),
            self.cost(),
            self.swing_height()
        )
    }
}

/// A planning result.
///
/// Immutable; pickling and `copy.deepcopy` go through `to_json` / `from_json`, which round
/// trip exactly.
#[pyclass(name = "Plan", module = "footplan", frozen)]
pub(crate) struct PyPlan {
    pub(crate) inner: Plan,
}

impl PyPlan {
    pub(crate) fn new(inner: Plan) -> Self {
        Self { inner }
    }
}

#[pymethods]
impl PyPlan {
    /// Reads plan JSON (what `to_json` writes; see docs/plan-format.md). The numbers are
    /// parsed by Python's `json`, which rounds correctly, so `from_json(p.to_json()) == p`.
    #[staticmethod]
    fn from_json(py: Python<'_>, text: &str) -> PyResult<Self> {
        let doc = py.import("json")?.call_method1("loads", (text,)).map_err(|e| invalid(&e.to_string()))?;
        Self::from_dict(&doc)
    }

    /// A plan from its JSON document as Python objects (`json.loads(p.to_json())`).
    #[staticmethod]
    fn from_dict(doc: &Bound<'_, PyAny>) -> PyResult<Self> {
        let value = py_to_value(doc, "").map_err(|e| invalid(&format!("{}: {}", e.path, e.message)))?;
        Ok(Self { inner: plan_from_value(value).map_err(|e| invalid(&e))? })
    }

    /// True when the footsteps reach the goal.
    #[getter]
    fn found(&self) -> bool {
        self.inner.found
    }
    /// "found", "no_path", "budget_exhausted" or "enclosed".
    #[getter]
    fn status(&self) -> &'static str {
        self.inner.status.name()
    }
    /// Why there is no plan, when the planner can say (e.g. the obstacles enclosing the goal).
    #[getter]
    fn reason(&self) -> Option<String> {
        self.inner.reason.clone()
    }
    /// Sum of the footsteps' costs (0 when not found).
    #[getter]
    fn cost(&self) -> u32 {
        self.inner.cost
    }
    /// "humanlike", "astar" or "greedy".
    #[getter]
    fn planner(&self) -> String {
        self.inner.planner.clone()
    }
    /// The two initial feet, then every placement in order.
    #[getter]
    fn footsteps(&self) -> Vec<PyFootstep> {
        self.inner.footsteps.iter().map(|f| PyFootstep { inner: *f }).collect()
    }
    /// Footstep poses as a float64 array of shape (N, 3): x, y, theta.
    fn footsteps_array<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let flat: Vec<f64> = self.inner.footsteps.iter().flat_map(|f| [f.pose.x, f.pose.y, f.pose.theta]).collect();
        PyArray1::from_vec(py, flat).reshape([self.inner.footsteps.len(), 3])
    }
    /// Every footstep as a numpy structured array of N records with fields `foot` ("left" or
    /// "right"), `x`, `y`, `theta`, `kind`, `cost` and `swing_height`.
    fn footsteps_table<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let np = py.import("numpy")?;
        let dtype = vec![
            ("foot", "<U5"),
            ("x", "<f8"),
            ("y", "<f8"),
            ("theta", "<f8"),
            ("kind", "<U8"),
            ("cost", "<u4"),
            ("swing_height", "<f8"),
        ];
        let rows: Vec<Bound<'py, PyTuple>> = self
            .inner
            .footsteps
            .iter()
            .map(|f| {
                (f.foot.name(), f.pose.x, f.pose.y, f.pose.theta, f.kind.name(), f.cost, f.swing_height)
                    .into_pyobject(py)
            })
            .collect::<PyResult<_>>()?;
        let kwargs = PyDict::new(py);
        kwargs.set_item("dtype", dtype)?;
        np.call_method("array", (rows,), Some(&kwargs))
    }
    /// Counters: nodes, expanded, paths, mesh_lines, planning_time_ms.
    #[getter]
    fn stats<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py_value(py, &self.inner.stats)
    }
    /// Every alternative path: dicts with cost, best and waypoints.
    #[getter]
    fn paths<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py_value(py, &self.inner.paths)
    }
    /// The robot dimensions the plan was made with.
    #[getter]
    fn robot<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py_value(py, &self.inner.robot)
    }
    /// The plan as JSON (see docs/plan-format.md).
    fn to_json(&self) -> String {
        self.inner.to_json()
    }
    /// Writes the plan's JSON (the text of `to_json`) to a text file object such as
    /// `sys.stdout`, in 64 KiB pieces: a plan of millions of footsteps is never one string.
    fn write_json(&self, file: Bound<'_, PyAny>) -> PyResult<()> {
        let mut w = PyTextWriter::new(file);
        match self.inner.write_json(&mut w).and_then(|()| std::io::Write::flush(&mut w)) {
            Ok(()) => Ok(()),
            Err(e) => Err(w.into_py_err(e)),
        }
    }
    /// The plan's JSON document as Python objects (dicts, lists, numbers, strings).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        value_to_py(py, &self.inner.to_value())
    }
    /// Pickling: `Plan.from_json(self.to_json())`.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let from_json = py.get_type::<PyPlan>().getattr("from_json")?;
        Ok((from_json, PyTuple::new(py, [slf.get().inner.to_json()])?))
    }
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other.cast::<PyPlan>().is_ok_and(|o| o.get().inner == self.inner)
    }
    fn __len__(&self) -> usize {
        self.inner.footsteps.len()
    }
    fn __repr__(&self) -> String {
        format!(
            "Plan(found={}, status='{}', planner='{}', cost={}, footsteps={}, nodes={}, paths={})",
            if self.inner.found { "True" } else { "False" },
            self.status(),
            self.inner.planner,
            self.inner.cost,
            self.inner.footsteps.len(),
            self.inner.stats.nodes,
            self.inner.stats.paths
        )
    }
}

/// A plan from the documented JSON shape (`Plan::to_value`), whose footsteps are flat records
/// `{"foot", "x", "y", "theta", "kind", "cost", "swing_height"}`: each footstep's pose is
/// regrouped for the core's serde shape, the rest is the core's own deserialisation.
fn plan_from_value(mut v: serde_json::Value) -> Result<Plan, String> {
    let steps = v.get_mut("footsteps").and_then(serde_json::Value::as_array_mut).ok_or("missing field `footsteps`")?;
    for (i, step) in steps.iter_mut().enumerate() {
        let obj = step.as_object_mut().ok_or_else(|| format!("footsteps[{i}] must be an object"))?;
        let mut pose = serde_json::Map::new();
        for key in ["x", "y", "theta"] {
            let x = obj.remove(key).ok_or_else(|| format!("footsteps[{i}]: missing field `{key}`"))?;
            pose.insert(key.to_string(), x);
        }
        obj.insert("pose".to_string(), serde_json::Value::Object(pose));
    }
    serde_json::from_value(v).map_err(|e| e.to_string())
}

fn invalid(message: &str) -> PyErr {
    FootplanError::new_err(format!("invalid plan JSON: {}", message.split_whitespace().collect::<Vec<_>>().join(" ")))
}

/// Plans footsteps for `scene` with `robot` (default: the bundled Saika-3). Every option is a
/// keyword (`footplan.PLAN_DEFAULTS` lists them with the core's defaults); one left out or
/// None keeps the core's default. The GIL is released while planning.
#[pyfunction]
#[pyo3(
    signature = (scene, robot = None, **options),
    text_signature = "(scene, robot=None, *, planner=None, search=None, mesh_lines=None, max_nodes=None, \
                      timeout_ms=None, clearance=None, goal_tolerance=None, heading_tolerance=None, shortcut=None, \
                      merge_pivots=None, widen=None, fallback=None)"
)]
pub(crate) fn plan(
    py: Python<'_>,
    scene: &Bound<'_, PyScene>,
    robot: Option<&Bound<'_, PyRobot>>,
    options: Option<&Bound<'_, PyDict>>,
) -> PyResult<PyPlan> {
    let robot = robot_or_default(robot)?;
    let opts = plan_options(options)?;
    let scene = &scene.get().inner;
    let result = interruptible(py, || footplan_core::planner::plan(scene, &robot, &opts))?.py()?;
    Ok(PyPlan::new(result))
}
