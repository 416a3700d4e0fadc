//! PyO3 bindings of footplan: conversion and delegation only, no logic.
//!
//! Built by maturin into the `footplan._core` extension module of the `footplan` Python
//! package (the pure-Python part lives in `python/footplan`). Every function converts its
//! Python arguments, calls `footplan_core`, and converts the result back; errors become
//! `footplan.FootplanError` subclasses carrying the core's one-line message.

use std::sync::{Arc, OnceLock};

use nalgebra::Isometry3;
use numpy::{AllowTypeChange, PyArray1, PyArray2, PyArrayLike1, PyArrayMethods};
use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};

use footplan_core::geometry::Foot;
use footplan_core::planner::{Footstep, Plan, PlanOptions, PlannerKind, SearchMode};
use footplan_core::robot::{CellClass, Posture, Robot, SteppingArea, SteppingAreaOptions};
use footplan_core::scene::Scene;

mod walking;

create_exception!(footplan, FootplanError, PyValueError, "Base class of every footplan error (a ValueError).");
create_exception!(footplan, RobotError, FootplanError, "The robot model could not be loaded or analysed.");
create_exception!(footplan, SceneError, FootplanError, "The scene is malformed or inconsistent with the robot.");
create_exception!(footplan, PlanError, FootplanError, "The planner was given an invalid configuration.");

/// Maps a core error to the matching Python exception, keeping the Display text.
trait ToPyErr {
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
trait PyResultExt<T> {
    fn py(self) -> PyResult<T>;
}

impl<T, E: ToPyErr> PyResultExt<T> for Result<T, E> {
    fn py(self) -> PyResult<T> {
        self.map_err(ToPyErr::to_py)
    }
}

/// A `serde_json::Value` as plain Python objects (dict, list, int, float, str, bool, None).
fn value_to_py<'py>(py: Python<'py>, v: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    use serde_json::Value;
    Ok(match v {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => b.into_pyobject(py)?.to_owned().into_any(),
        Value::Number(n) => {
            if let Some(i) = n.as_i64() {
                i.into_pyobject(py)?.into_any()
            } else if let Some(u) = n.as_u64() {
                u.into_pyobject(py)?.into_any()
            } else {
                n.as_f64().unwrap_or(f64::NAN).into_pyobject(py)?.into_any()
            }
        }
        Value::String(s) => s.into_pyobject(py)?.into_any(),
        Value::Array(items) => {
            let list = PyList::empty(py);
            for item in items {
                list.append(value_to_py(py, item)?)?;
            }
            list.into_any()
        }
        Value::Object(map) => {
            let dict = PyDict::new(py);
            for (k, item) in map {
                dict.set_item(k, value_to_py(py, item)?)?;
            }
            dict.into_any()
        }
    })
}

/// Any serialisable value as plain Python objects.
fn to_py_value<'py, T: serde::Serialize>(py: Python<'py>, v: &T) -> PyResult<Bound<'py, PyAny>> {
    let value = serde_json::to_value(v).map_err(|e| FootplanError::new_err(e.to_string()))?;
    value_to_py(py, &value)
}

// ---------------------------------------------------------------------------------------------
// Robots and stepping areas

/// The bundled Saika-3, loaded once per process.
fn saika3() -> PyResult<Arc<Robot>> {
    static SAIKA3: OnceLock<Result<Arc<Robot>, footplan_core::robot::RobotError>> = OnceLock::new();
    SAIKA3.get_or_init(|| Robot::saika3().map(Arc::new)).clone().py()
}

/// A 4x4 homogeneous transform as a numpy array.
fn homogeneous<'py>(py: Python<'py>, t: &Isometry3<f64>) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let m = t.to_homogeneous();
    let flat: Vec<f64> = (0..4).flat_map(|r| (0..4).map(move |c| (r, c))).map(|(r, c)| m[(r, c)]).collect();
    PyArray1::from_vec(py, flat).reshape([4, 4])
}

/// A joint vector from any array-like of numbers (list, tuple, numpy array of any real dtype).
/// Length and finiteness are checked by the core.
fn joint_vector(q: PyArrayLike1<'_, f64, AllowTypeChange>) -> Vec<f64> {
    q.as_array().to_vec()
}

/// A humanoid robot model loaded from URDF (plus its optional `.footplan.json` sidecar).
#[pyclass(name = "Robot", module = "footplan", frozen)]
struct PyRobot {
    inner: Arc<Robot>,
}

#[pymethods]
impl PyRobot {
    /// Loads a URDF file (and the sidecar `<stem>.footplan.json` beside it, if any).
    #[staticmethod]
    fn from_urdf(path: std::path::PathBuf) -> PyResult<Self> {
        Ok(Self { inner: Arc::new(Robot::from_urdf_file(&path).py()?) })
    }

    /// Loads URDF text, with optional sidecar JSON text.
    #[staticmethod]
    #[pyo3(signature = (urdf, sidecar = None))]
    fn from_urdf_str(urdf: &str, sidecar: Option<&str>) -> PyResult<Self> {
        Ok(Self { inner: Arc::new(Robot::from_urdf_str(urdf, sidecar).py()?) })
    }

    /// The bundled Saika-3-like robot (loaded once and shared).
    #[staticmethod]
    fn saika3() -> PyResult<Self> {
        Ok(Self { inner: saika3()? })
    }

    /// Robot name from the URDF.
    #[getter]
    fn name(&self) -> String {
        self.inner.name().to_string()
    }

    /// Movable joints in URDF order: the order of the joint vector `q`.
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        self.inner.joint_names().to_vec()
    }

    /// Link names in URDF order.
    #[getter]
    fn link_names(&self) -> Vec<String> {
        self.inner.link_names().to_vec()
    }

    /// Total mass, kg.
    #[getter]
    fn mass(&self) -> f64 {
        self.inner.mass()
    }

    /// Pose of `link` in the URDF root frame at joint vector `q`: a (4, 4) homogeneous matrix.
    fn link_pose<'py>(
        &self,
        py: Python<'py>,
        link: &str,
        q: PyArrayLike1<'py, f64, AllowTypeChange>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let t = self.inner.link_pose(link, &joint_vector(q)).py()?;
        homogeneous(py, &t)
    }

    /// Every link's pose in the root frame: a dict link name -> (4, 4) matrix.
    fn forward_kinematics<'py>(
        &self,
        py: Python<'py>,
        q: PyArrayLike1<'py, f64, AllowTypeChange>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let poses = self.inner.forward_kinematics(&joint_vector(q)).py()?;
        let d = PyDict::new(py);
        for (name, t) in self.inner.link_names().iter().zip(&poses) {
            d.set_item(name, homogeneous(py, t)?)?;
        }
        Ok(d)
    }

    /// Whole-body centre of gravity in the root frame at `q`: shape (3,).
    fn center_of_mass<'py>(
        &self,
        py: Python<'py>,
        q: PyArrayLike1<'py, f64, AllowTypeChange>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let c = self.inner.center_of_mass(&joint_vector(q)).py()?;
        Ok(PyArray1::from_vec(py, vec![c.x, c.y, c.z]))
    }

    /// The walking parameters derived from the robot analysis, as a dict.
    #[getter]
    fn walking_params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let p = self.inner.walking_params().py()?;
        to_py_value(py, &p)
    }

    fn __repr__(&self) -> String {
        format!(
            "Robot(name='{}', joints={}, links={}, mass={:.3})",
            self.inner.name(),
            self.inner.joint_names().len(),
            self.inner.link_names().len(),
            self.inner.mass()
        )
    }
}

/// The robot behind an optional Python `Robot` argument (default: the bundled Saika-3).
fn robot_or_default(robot: Option<&Bound<'_, PyRobot>>) -> PyResult<Arc<Robot>> {
    match robot {
        Some(r) => Ok(r.get().inner.clone()),
        None => saika3(),
    }
}

fn parse_posture(s: &str) -> PyResult<Posture> {
    match s {
        "normal" => Ok(Posture::Normal),
        "enhanced" => Ok(Posture::Enhanced),
        other => Err(RobotError::new_err(format!("unknown posture '{other}' (expected 'normal' or 'enhanced')"))),
    }
}

fn parse_foot(s: &str) -> PyResult<Foot> {
    match s {
        "left" => Ok(Foot::Left),
        "right" => Ok(Foot::Right),
        other => Err(RobotError::new_err(format!("unknown foot '{other}' (expected 'left' or 'right')"))),
    }
}

/// A rasterised stepping area (Figs. 2 and 4 of the chapter), in the support sole frame.
#[pyclass(name = "SteppingArea", module = "footplan", frozen)]
struct PySteppingArea {
    inner: SteppingArea,
}

#[pymethods]
impl PySteppingArea {
    /// "normal" or "enhanced".
    #[getter]
    fn posture(&self) -> &'static str {
        self.inner.posture.name()
    }
    /// The supporting foot, "left" or "right" (the other foot is the one placed).
    #[getter]
    fn support(&self) -> &'static str {
        self.inner.support.name()
    }
    /// Cell-centre x coordinates (forward), metres.
    #[getter]
    fn xs<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.inner.xs)
    }
    /// Cell-centre y coordinates (left), metres.
    #[getter]
    fn ys<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.inner.ys)
    }
    /// Class codes, int8 of shape (len(ys), len(xs)): STABLE_REACHABLE, JOINT_LIMITED,
    /// ON_OTHER_FOOT or UNSTABLE.
    #[getter]
    fn classes<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<i8>>> {
        let codes: Vec<i8> = self.inner.classes.iter().map(|c| *c as i8).collect();
        PyArray1::from_vec(py, codes).reshape([self.inner.ys.len(), self.inner.xs.len()])
    }
    /// Cells the planner may use, bool of shape (len(ys), len(xs)).
    #[getter]
    fn usable<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<bool>>> {
        PyArray1::from_slice(py, &self.inner.usable).reshape([self.inner.ys.len(), self.inner.xs.len()])
    }
    /// Longest straight forward step within the usable region, metres.
    #[getter]
    fn max_step_length(&self) -> f64 {
        self.inner.max_step_length
    }
    /// Gap between the current and the next placement of the swing foot at the longest step.
    #[getter]
    fn gap(&self) -> f64 {
        self.inner.gap
    }
    /// Area of the usable region, square metres.
    #[getter]
    fn usable_area(&self) -> f64 {
        self.inner.usable_area
    }
    /// Largest outward lateral offset of the swing foot beyond the normal stance width.
    #[getter]
    fn lateral_range(&self) -> f64 {
        self.inner.lateral_range
    }
    /// Sole length, metres.
    #[getter]
    fn foot_length(&self) -> f64 {
        self.inner.foot_length
    }
    /// Sole width, metres.
    #[getter]
    fn foot_width(&self) -> f64 {
        self.inner.foot_width
    }
    /// Distance between the sole centres in the normal stance, metres.
    #[getter]
    fn stance_width(&self) -> f64 {
        self.inner.stance_width
    }
    fn __repr__(&self) -> String {
        format!(
            "SteppingArea(posture='{}', support='{}', grid={}x{}, max_step_length={:.3}, gap={:.3})",
            self.posture(),
            self.support(),
            self.inner.xs.len(),
            self.inner.ys.len(),
            self.inner.max_step_length,
            self.inner.gap
        )
    }
}

/// Rasterises the stepping area of `robot` (default Saika-3): the swing foot's centre is
/// placed on a `size` x `size` grid of pitch `resolution` around its normal position, turned
/// by `foot_turn` radians, while the robot balances on `support` in `posture`.
#[pyfunction]
#[pyo3(signature = (robot = None, posture = "normal", support = "left", size = 0.4, resolution = 0.01, foot_turn = 0.0))]
fn stepping_area(
    py: Python<'_>,
    robot: Option<&Bound<'_, PyRobot>>,
    posture: &str,
    support: &str,
    size: f64,
    resolution: f64,
    foot_turn: f64,
) -> PyResult<PySteppingArea> {
    let robot = robot_or_default(robot)?;
    let opts = SteppingAreaOptions {
        posture: parse_posture(posture)?,
        support: parse_foot(support)?,
        size,
        resolution,
        foot_turn,
    };
    let area = py.detach(|| robot.stepping_area(&opts)).py()?;
    Ok(PySteppingArea { inner: area })
}

// ---------------------------------------------------------------------------------------------
// Scenes

/// A Python value as JSON, for the scene constructor: dicts (string keys), lists, tuples,
/// numbers, strings, booleans and None; numpy arrays and scalars through `tolist()`.
fn py_to_value(obj: &Bound<'_, PyAny>, path: &str) -> PyResult<serde_json::Value> {
    use serde_json::Value;
    let invalid = |message: String| {
        SceneError::new_err(footplan_core::scene::SceneError::Invalid { path: path.to_string(), message }.to_string())
    };
    if obj.is_none() {
        return Ok(Value::Null);
    }
    if let Ok(b) = obj.cast::<PyBool>() {
        return Ok(Value::Bool(b.is_true()));
    }
    if let Ok(i) = obj.cast::<PyInt>() {
        if let Ok(v) = i.extract::<i64>() {
            return Ok(Value::from(v));
        }
        if let Ok(v) = i.extract::<u64>() {
            return Ok(Value::from(v));
        }
        let v: f64 = i.extract()?;
        return Ok(Value::from(v));
    }
    if let Ok(f) = obj.cast::<PyFloat>() {
        let v = f.value();
        return serde_json::Number::from_f64(v)
            .map(Value::Number)
            .ok_or_else(|| invalid(format!("expected a finite number, got {v}")));
    }
    if let Ok(s) = obj.cast::<PyString>() {
        return Ok(Value::String(s.to_cow()?.into_owned()));
    }
    if let Ok(d) = obj.cast::<PyDict>() {
        let mut map = serde_json::Map::new();
        for (k, v) in d.iter() {
            let key: String = k.extract().map_err(|_| {
                invalid(format!(
                    "dict keys must be strings, got {}",
                    k.repr().map(|r| r.to_string()).unwrap_or_default()
                ))
            })?;
            let sub = if path.is_empty() { key.clone() } else { format!("{path}.{key}") };
            map.insert(key, py_to_value(&v, &sub)?);
        }
        return Ok(Value::Object(map));
    }
    if obj.cast::<PyList>().is_ok() || obj.cast::<PyTuple>().is_ok() {
        let mut items = Vec::new();
        for (i, item) in obj.try_iter()?.enumerate() {
            items.push(py_to_value(&item?, &format!("{path}[{i}]"))?);
        }
        return Ok(Value::Array(items));
    }
    if obj.hasattr("tolist")? {
        // numpy arrays and numpy scalars
        return py_to_value(&obj.call_method0("tolist")?, path);
    }
    if let Ok(v) = obj.extract::<f64>() {
        return serde_json::Number::from_f64(v)
            .map(Value::Number)
            .ok_or_else(|| invalid(format!("expected a finite number, got {v}")));
    }
    let type_name = obj.get_type().name().map(|n| n.to_string()).unwrap_or_else(|_| "?".into());
    Err(invalid(format!("cannot convert a Python {type_name} to a scene value")))
}

/// True for Python lists and tuples.
fn is_sequence(obj: &Bound<'_, PyAny>) -> bool {
    obj.cast::<PyList>().is_ok() || obj.cast::<PyTuple>().is_ok()
}

/// Builds a JSON object from positional items named by `keys`, converting each under its
/// field path (`start.x`, `obstacles[2].height`). `None` items are left out.
fn named_items(items: Vec<Bound<'_, PyAny>>, keys: &[&str], path: &str) -> PyResult<serde_json::Value> {
    let mut map = serde_json::Map::new();
    for (k, item) in keys.iter().zip(items) {
        if !item.is_none() {
            map.insert((*k).to_string(), py_to_value(&item, &format!("{path}.{k}"))?);
        }
    }
    Ok(serde_json::Value::Object(map))
}

fn sequence_items<'py>(obj: &Bound<'py, PyAny>) -> PyResult<Vec<Bound<'py, PyAny>>> {
    obj.try_iter()?.collect()
}

/// `start` / `goal` given as a sequence `(x, y)` or `(x, y, theta)` become `{"x", "y", "theta"}`;
/// dicts pass through.
fn pose_value(obj: &Bound<'_, PyAny>, path: &str) -> PyResult<serde_json::Value> {
    if is_sequence(obj) {
        let items = sequence_items(obj)?;
        if items.len() == 2 || items.len() == 3 {
            return named_items(items, &["x", "y", "theta"], path);
        }
    }
    Ok(drop_none(py_to_value(obj, path)?, "theta"))
}

/// Python's `None` for an optional field means "absent" (`{"theta": None}` is what `Scene.goal`
/// returns for a goal without a heading).
fn drop_none(mut v: serde_json::Value, key: &str) -> serde_json::Value {
    if let serde_json::Value::Object(map) = &mut v
        && map.get(key).is_some_and(serde_json::Value::is_null)
    {
        map.remove(key);
    }
    v
}

/// An obstacle given as a sequence `(corners, height)` or `(id, corners, height)` becomes a
/// JSON object; dicts pass through.
fn obstacle_value(obj: &Bound<'_, PyAny>, path: &str) -> PyResult<serde_json::Value> {
    if is_sequence(obj) {
        let items = sequence_items(obj)?;
        match items.len() {
            2 => return named_items(items, &["corners", "height"], path),
            3 => return named_items(items, &["id", "corners", "height"], path),
            _ => {}
        }
    }
    Ok(drop_none(py_to_value(obj, path)?, "id"))
}

/// A planning problem: start stance, goal and obstacles (the scene JSON format).
#[pyclass(name = "Scene", module = "footplan", frozen)]
struct PyScene {
    inner: Scene,
}

#[pymethods]
impl PyScene {
    /// `Scene(start, goal, obstacles=(), name=None)`: `start` and `goal` as dicts
    /// `{"x", "y", "theta"}` (theta optional) or tuples `(x, y[, theta])`; obstacles as dicts
    /// `{"id", "corners", "height"}` (id optional) or tuples `([id,] corners, height)`.
    /// Validated exactly as `Scene.from_json`.
    #[new]
    #[pyo3(signature = (start, goal, obstacles = None, name = None))]
    fn new(
        start: &Bound<'_, PyAny>,
        goal: &Bound<'_, PyAny>,
        obstacles: Option<&Bound<'_, PyAny>>,
        name: Option<String>,
    ) -> PyResult<Self> {
        let mut map = serde_json::Map::new();
        if let Some(name) = name {
            map.insert("name".into(), serde_json::Value::String(name));
        }
        map.insert("start".into(), pose_value(start, "start")?);
        map.insert("goal".into(), pose_value(goal, "goal")?);
        let mut list = Vec::new();
        if let Some(obstacles) = obstacles {
            for (i, o) in obstacles.try_iter()?.enumerate() {
                list.push(obstacle_value(&o?, &format!("obstacles[{i}]"))?);
            }
        }
        map.insert("obstacles".into(), serde_json::Value::Array(list));
        let text = serde_json::Value::Object(map).to_string();
        Ok(Self { inner: Scene::from_json(&text).py()? })
    }

    /// Parses scene JSON text.
    #[staticmethod]
    fn from_json(text: &str) -> PyResult<Self> {
        Ok(Self { inner: Scene::from_json(text).py()? })
    }

    /// Reads a scene JSON file.
    #[staticmethod]
    fn load(path: std::path::PathBuf) -> PyResult<Self> {
        Ok(Self { inner: Scene::load(&path).py()? })
    }

    /// The scene as JSON text that `from_json` reads back to an equal scene.
    fn to_json(&self) -> String {
        self.inner.to_json()
    }

    /// The optional label.
    #[getter]
    fn name(&self) -> Option<String> {
        self.inner.name.clone()
    }

    /// The start stance midpoint and heading: `{"x", "y", "theta"}`.
    #[getter]
    fn start<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("x", self.inner.start.x)?;
        d.set_item("y", self.inner.start.y)?;
        d.set_item("theta", self.inner.start.theta)?;
        Ok(d)
    }

    /// The goal: `{"x", "y", "theta"}`, theta None when any heading will do.
    #[getter]
    fn goal<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("x", self.inner.goal.x)?;
        d.set_item("y", self.inner.goal.y)?;
        d.set_item("theta", self.inner.goal.theta)?;
        Ok(d)
    }

    /// The obstacles: dicts with id, corners (4 [x, y] lists, counter-clockwise) and height.
    #[getter]
    fn obstacles<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let list = PyList::empty(py);
        for o in &self.inner.obstacles {
            let d = PyDict::new(py);
            d.set_item("id", o.id)?;
            let corners: Vec<[f64; 2]> = o.corners.iter().map(|c| [c.x, c.y]).collect();
            d.set_item("corners", corners)?;
            d.set_item("height", o.height)?;
            list.append(d)?;
        }
        Ok(list)
    }

    /// The type (1, 2 or 3, section 5.1) of every obstacle for `robot` (default Saika-3), in
    /// `obstacles` order.
    #[pyo3(signature = (robot = None))]
    fn obstacle_types(&self, robot: Option<&Bound<'_, PyRobot>>) -> PyResult<Vec<u32>> {
        let params = robot_or_default(robot)?.walking_params().py()?;
        Ok(self.inner.obstacles.iter().map(|o| u32::from(o.classify(&params).number())).collect())
    }

    /// Checks the scene against `robot` (default Saika-3): the start and goal stances must be
    /// free of obstacles. Raises SceneError.
    #[pyo3(signature = (robot = None))]
    fn validate_for(&self, robot: Option<&Bound<'_, PyRobot>>) -> PyResult<()> {
        let params = robot_or_default(robot)?.walking_params().py()?;
        self.inner.validate_for(&params).py()
    }

    fn __len__(&self) -> usize {
        self.inner.obstacles.len()
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        match other.cast::<PyScene>() {
            Ok(o) => o.get().inner == self.inner,
            Err(_) => false,
        }
    }

    fn __repr__(&self) -> String {
        format!(
            "Scene(name={:?}, start=({}, {}, {}), goal=({}, {}, {}), obstacles={})",
            self.inner.name,
            self.inner.start.x,
            self.inner.start.y,
            self.inner.start.theta,
            self.inner.goal.x,
            self.inner.goal.y,
            self.inner.goal.theta.map(|t| t.to_string()).unwrap_or_else(|| "None".into()),
            self.inner.obstacles.len()
        )
    }
}

// ---------------------------------------------------------------------------------------------
// Plans

/// One foot placement of a plan.
#[pyclass(name = "Footstep", module = "footplan", frozen)]
#[derive(Clone)]
struct PyFootstep {
    inner: Footstep,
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
#[pyclass(name = "Plan", module = "footplan", frozen)]
struct PyPlan {
    inner: Plan,
}

#[pymethods]
impl PyPlan {
    /// True when the footsteps reach the goal.
    #[getter]
    fn found(&self) -> bool {
        self.inner.found
    }
    /// "found", "no_path" or "budget_exhausted".
    #[getter]
    fn status(&self) -> &'static str {
        self.inner.status.name()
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

/// Plans footsteps for `scene` with `robot` (default: the bundled Saika-3). `max_nodes` and
/// `timeout_ms` left at None keep the core's default budgets. The GIL is released while
/// planning.
#[pyfunction]
#[pyo3(signature = (scene, robot = None, mesh_lines = 27, planner = "humanlike", search = "bnb", max_nodes = None, timeout_ms = None))]
#[allow(clippy::too_many_arguments)]
fn plan(
    py: Python<'_>,
    scene: &Bound<'_, PyScene>,
    robot: Option<&Bound<'_, PyRobot>>,
    mesh_lines: usize,
    planner: &str,
    search: &str,
    max_nodes: Option<usize>,
    timeout_ms: Option<f64>,
) -> PyResult<PyPlan> {
    let robot = robot_or_default(robot)?;
    // Unset budgets keep the core's defaults.
    let mut opts = PlanOptions {
        planner: planner.parse::<PlannerKind>().py()?,
        mesh_lines,
        search: search.parse::<SearchMode>().py()?,
        ..PlanOptions::default()
    };
    if max_nodes.is_some() {
        opts.max_nodes = max_nodes;
    }
    if timeout_ms.is_some() {
        opts.timeout_ms = timeout_ms;
    }
    let scene: &Scene = &scene.get().inner;
    let result = py.detach(|| footplan_core::planner::plan(scene, &robot, &opts)).py()?;
    Ok(PyPlan { inner: result })
}

/// The compiled core of the `footplan` Python package.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("FootplanError", py.get_type::<FootplanError>())?;
    m.add("RobotError", py.get_type::<RobotError>())?;
    m.add("SceneError", py.get_type::<SceneError>())?;
    m.add("PlanError", py.get_type::<PlanError>())?;
    m.add("STABLE_REACHABLE", CellClass::StableReachable as i8)?;
    m.add("JOINT_LIMITED", CellClass::JointLimited as i8)?;
    m.add("ON_OTHER_FOOT", CellClass::OnOtherFoot as i8)?;
    m.add("UNSTABLE", CellClass::Unstable as i8)?;
    m.add_class::<PyRobot>()?;
    m.add_class::<PySteppingArea>()?;
    m.add_function(wrap_pyfunction!(stepping_area, m)?)?;
    m.add_class::<PyScene>()?;
    m.add_class::<PyFootstep>()?;
    m.add_class::<PyPlan>()?;
    m.add_function(wrap_pyfunction!(plan, m)?)?;
    walking::register(m)?;
    Ok(())
}
