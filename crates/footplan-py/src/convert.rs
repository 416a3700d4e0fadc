//! Conversions between Python objects and the core's values: JSON-like values both ways,
//! numpy arrays, and option strings ("choices") converted once, at the argument boundary.

use nalgebra::Isometry3;
use numpy::{AllowTypeChange, PyArray1, PyArray2, PyArrayLike1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};

use crate::errors::FootplanError;

/// A `serde_json::Value` as plain Python objects (dict, list, int, float, str, bool, None).
pub(crate) fn value_to_py<'py>(py: Python<'py>, v: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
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
pub(crate) fn to_py_value<'py, T: serde::Serialize>(py: Python<'py>, v: &T) -> PyResult<Bound<'py, PyAny>> {
    let value = serde_json::to_value(v).map_err(|e| FootplanError::new_err(e.to_string()))?;
    value_to_py(py, &value)
}

/// Why a Python value could not become JSON: the field path (`obstacles[2].height`) and what
/// was wrong. The caller chooses the exception class.
#[derive(Debug)]
pub(crate) struct ValueError {
    pub path: String,
    pub message: String,
}

/// A Python value as JSON: dicts (string keys), lists, tuples, numbers, strings, booleans and
/// None; numpy arrays and scalars through `tolist()`. Python floats are IEEE doubles, so the
/// numbers are exact (no decimal round trip).
pub(crate) fn py_to_value(obj: &Bound<'_, PyAny>, path: &str) -> Result<serde_json::Value, ValueError> {
    value_at(obj, path, 0)
}

/// [`py_to_value`] at nesting `depth`: deeper than the JSON reader's limit is refused, which
/// also ends a value that contains itself (recursion without it overflows the stack).
fn value_at(obj: &Bound<'_, PyAny>, path: &str, depth: usize) -> Result<serde_json::Value, ValueError> {
    use serde_json::Value;
    let invalid = |message: String| ValueError { path: path.to_string(), message };
    if depth > footplan_core::scene::MAX_NESTING {
        return Err(invalid(format!(
            "nested deeper than {} levels (a list or dict that contains itself?)",
            footplan_core::scene::MAX_NESTING
        )));
    }
    let finite = |v: f64| {
        serde_json::Number::from_f64(v)
            .map(Value::Number)
            .ok_or_else(|| invalid(format!("expected a finite number, got {v}")))
    };
    let py_err = |e: PyErr| invalid(e.to_string());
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
        return finite(i.extract::<f64>().map_err(py_err)?);
    }
    if let Ok(f) = obj.cast::<PyFloat>() {
        return finite(f.value());
    }
    if let Ok(s) = obj.cast::<PyString>() {
        return Ok(Value::String(s.to_cow().map_err(py_err)?.into_owned()));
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
            map.insert(key, value_at(&v, &sub, depth + 1)?);
        }
        return Ok(Value::Object(map));
    }
    if is_sequence(obj) {
        let mut items = Vec::new();
        for (i, item) in obj.try_iter().map_err(py_err)?.enumerate() {
            items.push(value_at(&item.map_err(py_err)?, &format!("{path}[{i}]"), depth + 1)?);
        }
        return Ok(Value::Array(items));
    }
    if obj.hasattr("tolist").unwrap_or(false) {
        // numpy arrays and numpy scalars
        return value_at(&obj.call_method0("tolist").map_err(py_err)?, path, depth + 1);
    }
    if let Ok(v) = obj.extract::<f64>() {
        return finite(v);
    }
    let type_name = obj.get_type().name().map(|n| n.to_string()).unwrap_or_else(|_| "?".into());
    Err(invalid(format!("cannot convert a Python {type_name} to a JSON value")))
}

/// True for Python lists and tuples.
pub(crate) fn is_sequence(obj: &Bound<'_, PyAny>) -> bool {
    obj.cast::<PyList>().is_ok() || obj.cast::<PyTuple>().is_ok()
}

/// A 4x4 homogeneous transform as a numpy array.
pub(crate) fn homogeneous<'py>(py: Python<'py>, t: &Isometry3<f64>) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let m = t.to_homogeneous();
    let flat: Vec<f64> = (0..4).flat_map(|r| (0..4).map(move |c| (r, c))).map(|(r, c)| m[(r, c)]).collect();
    PyArray1::from_vec(py, flat).reshape([4, 4])
}

/// A joint vector from any array-like of numbers (list, tuple, numpy array of any real dtype);
/// anything else raises `RobotError` naming what it got. Length and finiteness are checked by
/// the core.
pub(crate) fn joint_vector(q: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    match q.extract::<PyArrayLike1<'_, f64, AllowTypeChange>>() {
        Ok(a) => Ok(a.as_array().to_vec()),
        Err(_) => Err(crate::errors::RobotError::new_err(format!(
            "q must be a 1-D sequence of joint positions (numbers), got {}",
            short_repr(q)
        ))),
    }
}

/// `repr(v)`, its middle cut out past 40 characters (10**400 has 401 digits).
pub(crate) fn short_repr(v: &Bound<'_, PyAny>) -> String {
    let r = v.repr().map(|r| r.to_string()).unwrap_or_else(|_| "?".into());
    let chars: Vec<char> = r.chars().collect();
    if chars.len() <= 40 {
        return r;
    }
    let head: String = chars[..18].iter().collect();
    let tail: String = chars[chars.len() - 18..].iter().collect();
    format!("{head}…{tail} ({} characters)", chars.len())
}

/// A closed set of option strings naming core values (`"astar"` → `PlannerKind::AStar`).
/// The table is the one list of names: parsing, the error message and the reverse lookup
/// (`name_of`) all read it.
pub(crate) trait Choice: Sized + Copy + PartialEq + 'static {
    /// The argument's name in messages ("planner").
    const WHAT: &'static str;
    /// Every accepted name with its value; the first name of a value is its canonical name.
    const CHOICES: &'static [(&'static str, Self)];
    /// The exception raised for an unknown name.
    fn error(message: String) -> PyErr;

    /// The value named `name`, or an error listing the allowed names.
    fn parse(name: &str) -> PyResult<Self> {
        Self::CHOICES.iter().find(|(n, _)| *n == name).map(|(_, v)| *v).ok_or_else(|| {
            let allowed: Vec<String> = Self::CHOICES.iter().map(|(n, _)| format!("'{n}'")).collect();
            Self::error(format!("{} must be one of {}, got '{name}'", Self::WHAT, allowed.join(", ")))
        })
    }

    /// The canonical name of `value`.
    fn name_of(value: Self) -> &'static str {
        Self::CHOICES.iter().find(|(_, v)| *v == value).map_or("?", |(n, _)| n)
    }
}

/// A Python `str` argument converted to a [`Choice`] when the arguments are extracted.
pub(crate) struct Chosen<T>(pub T);

impl<'a, 'py, T: Choice> FromPyObject<'a, 'py> for Chosen<T> {
    type Error = PyErr;

    fn extract(obj: Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        let name: String = obj.extract().map_err(|_| {
            let repr = obj.repr().map(|r| r.to_string()).unwrap_or_default();
            T::error(format!("{} must be a string, got {repr}", T::WHAT))
        })?;
        T::parse(&name).map(Chosen)
    }
}
