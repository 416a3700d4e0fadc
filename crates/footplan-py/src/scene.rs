//! `Scene`: the planning problem (start, goal, obstacles), built from Python values or JSON.

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};

use footplan_core::scene::Scene;

use crate::convert::{ValueError, is_sequence, py_to_value};
use crate::errors::{PyResultExt, SceneError};
use crate::robot::{PyRobot, robot_or_default};

/// A conversion failure as the core's own scene error, naming the field.
fn scene_error(e: ValueError) -> PyErr {
    SceneError::new_err(footplan_core::scene::SceneError::Invalid { path: e.path, message: e.message }.to_string())
}

fn value(obj: &Bound<'_, PyAny>, path: &str) -> PyResult<serde_json::Value> {
    py_to_value(obj, path).map_err(scene_error)
}

/// Builds a JSON object from positional items named by `keys`, converting each under its
/// field path (`start.x`, `obstacles[2].height`). `None` items are left out.
fn named_items(items: Vec<Bound<'_, PyAny>>, keys: &[&str], path: &str) -> PyResult<serde_json::Value> {
    let mut map = serde_json::Map::new();
    for (k, item) in keys.iter().zip(items) {
        if !item.is_none() {
            map.insert((*k).to_string(), value(&item, &format!("{path}.{k}"))?);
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
    Ok(drop_none(value(obj, path)?, "theta"))
}

/// `start` as a pose (see [`pose_value`]) or as the feet `{"left": pose, "right": pose,
/// "first_swing": "left" | "right" | None}`, each pose a dict or a tuple `(x, y, theta)`.
fn start_value(obj: &Bound<'_, PyAny>) -> PyResult<serde_json::Value> {
    let Ok(d) = obj.cast::<PyDict>() else { return pose_value(obj, "start") };
    if !(d.contains("left")? || d.contains("right")?) {
        return pose_value(obj, "start");
    }
    let mut map = serde_json::Map::new();
    for (k, v) in d.iter() {
        let key: String = k.extract()?;
        let v = match key.as_str() {
            "left" | "right" => pose_value(&v, &format!("start.{key}"))?,
            _ => value(&v, &format!("start.{key}"))?,
        };
        map.insert(key, v);
    }
    Ok(drop_none(serde_json::Value::Object(map), "first_swing"))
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
    Ok(drop_none(value(obj, path)?, "id"))
}

/// A planning problem: start stance, goal and obstacles (the scene JSON format).
///
/// Immutable; pickling and `copy.deepcopy` go through `to_json` / `from_json`, which round
/// trip exactly.
/// The scene's name: text that UTF-8 can hold (no lone surrogate), else `SceneError` as the
/// JSON loader would say it.
fn scene_name(name: &Bound<'_, PyAny>) -> PyResult<String> {
    let invalid = |message: String| scene_error(ValueError { path: "name".into(), message });
    let s = name
        .cast::<pyo3::types::PyString>()
        .map_err(|_| invalid(format!("expected a string, got {}", crate::convert::short_repr(name))))?;
    match s.to_cow() {
        Ok(text) => Ok(text.into_owned()),
        Err(_) => Err(invalid("not valid Unicode text (a lone surrogate?)".into())),
    }
}

#[pyclass(name = "Scene", module = "footplan", frozen)]
pub(crate) struct PyScene {
    pub(crate) inner: Scene,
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
        name: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let mut map = serde_json::Map::new();
        if let Some(name) = name.filter(|n| !n.is_none()) {
            map.insert("name".into(), serde_json::Value::String(scene_name(name)?));
        }
        map.insert("start".into(), start_value(start)?);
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

    /// The start feet, when the scene gives them: `{"left": {"x", "y", "theta"}, "right": …,
    /// "first_swing": "left" | "right" | None}`; None for the parallel normal start.
    #[getter]
    fn feet<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        let Some(f) = self.inner.feet else { return Ok(None) };
        let pose = |p: footplan_core::geometry::Pose2| -> PyResult<Bound<'py, PyDict>> {
            let d = PyDict::new(py);
            d.set_item("x", p.x)?;
            d.set_item("y", p.y)?;
            d.set_item("theta", p.theta)?;
            Ok(d)
        };
        let d = PyDict::new(py);
        d.set_item("left", pose(f.left)?)?;
        d.set_item("right", pose(f.right)?)?;
        d.set_item("first_swing", f.first_swing.map(|s| s.name()))?;
        Ok(Some(d))
    }

    /// The same scene starting from the two sole poses `left` and `right` (dicts or tuples
    /// `(x, y, theta)`), lifting `first_swing` ("left", "right" or None: the planner's choice)
    /// first — how a controller replans from where its feet are.
    #[pyo3(signature = (left, right, first_swing = None))]
    fn with_feet(
        &self,
        left: &Bound<'_, PyAny>,
        right: &Bound<'_, PyAny>,
        first_swing: Option<String>,
    ) -> PyResult<Self> {
        let mut feet = serde_json::Map::new();
        feet.insert("left".into(), pose_value(left, "start.left")?);
        feet.insert("right".into(), pose_value(right, "start.right")?);
        if let Some(f) = first_swing {
            feet.insert("first_swing".into(), serde_json::Value::String(f));
        }
        // The feet are read by the scene parser (its validation and messages) from a scene of
        // their own; the rest of this scene is kept as it is.
        let probe = serde_json::json!({"start": feet, "goal": {"x": 0, "y": 0}, "obstacles": []});
        let parsed = Scene::from_json(&probe.to_string()).py()?;
        let feet =
            parsed.feet.ok_or_else(|| SceneError::new_err("invalid scene: start: expected the left and right feet"))?;
        Ok(Self { inner: self.inner.clone().with_feet(feet) })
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

    /// Pickling: `Scene.from_json(self.to_json())`.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let from_json = py.get_type::<PyScene>().getattr("from_json")?;
        Ok((from_json, PyTuple::new(py, [slf.get().inner.to_json()])?))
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
        let s = &self.inner;
        let name = s.name.as_deref().map_or_else(|| "None".to_string(), |n| format!("'{n}'"));
        let goal_theta = s.goal.theta.map_or_else(|| "None".to_string(), |t| t.to_string());
        let start = match &s.feet {
            None => format!("({}, {}, {})", s.start.x, s.start.y, s.start.theta),
            Some(f) => format!(
                "{{'left': ({}, {}, {}), 'right': ({}, {}, {}), 'first_swing': {}}}",
                f.left.x,
                f.left.y,
                f.left.theta,
                f.right.x,
                f.right.y,
                f.right.theta,
                f.first_swing.map_or_else(|| "None".to_string(), |g| format!("'{}'", g.name()))
            ),
        };
        format!(
            "Scene(name={name}, start={start}, goal=({}, {}, {goal_theta}), obstacles={})",
            s.goal.x,
            s.goal.y,
            s.obstacles.len()
        )
    }
}
