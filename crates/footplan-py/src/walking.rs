//! Bindings of `footplan_core::walking`: `timed(plan, ...)` returns a `Walk` (the sampled
//! pattern) with its JSON export, numpy arrays, whole-body joint angles and the link frames the
//! 3-D view draws. Registered by [`register`] from the module init.

use std::sync::{Arc, OnceLock};

use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::create_exception;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use footplan_core::robot::Robot;
use footplan_core::walking::{WalkOptions, WalkPattern, WalkingError as CoreWalkingError, WholeBody, export};

use super::{FootplanError, PyPlan, PyRobot, PyScene, robot_or_default, value_to_py};

create_exception!(footplan, WalkingError, FootplanError, "The plan cannot be turned into a walking pattern.");

fn walk_err(e: CoreWalkingError) -> PyErr {
    WalkingError::new_err(e.to_string())
}

/// An `n × k` float64 array from rows.
fn rows<'py, const K: usize>(py: Python<'py>, v: &[[f64; K]]) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let flat: Vec<f64> = v.iter().flatten().copied().collect();
    PyArray1::from_vec(py, flat).reshape([v.len(), K])
}

/// A timed walking pattern: steps, phases, contacts, and every sample at `dt`.
#[pyclass(name = "Walk", module = "footplan", frozen)]
struct PyWalk {
    inner: WalkPattern,
    robot: Arc<Robot>,
    /// Whole-body joint angles, solved on first use.
    body: OnceLock<Result<footplan_core::walking::WholeBodyMotion, String>>,
}

impl PyWalk {
    fn body(&self) -> PyResult<&footplan_core::walking::WholeBodyMotion> {
        let r = self.body.get_or_init(|| {
            WholeBody::new(&self.robot).and_then(|wb| wb.solve(&self.inner)).map_err(|e| e.to_string())
        });
        r.as_ref().map_err(|e| WalkingError::new_err(e.clone()))
    }
}

#[pymethods]
impl PyWalk {
    /// Total duration, seconds.
    #[getter]
    fn duration(&self) -> f64 {
        self.inner.timed.duration
    }
    /// Sample period, seconds.
    #[getter]
    fn dt(&self) -> f64 {
        self.inner.options.preview.dt
    }
    /// Constant CoM height of the pendulum (from the URDF), metres.
    #[getter]
    fn com_height(&self) -> f64 {
        self.inner.options.preview.com_height
    }
    /// The checks: samples, zmp_excursions, min_zmp_margin, max/rms_tracking_error,
    /// sole_intersections, min_sole_clearance.
    #[getter]
    fn checks<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        super::to_py_value(py, self.inner.checks())
    }
    /// The timed steps, phases and contacts as plain Python (the JSON without samples).
    #[getter]
    fn steps<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        value_to_py(py, &export::to_value(&self.inner, false)["steps"])
    }
    /// Support phases.
    #[getter]
    fn phases<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        value_to_py(py, &export::to_value(&self.inner, false)["phases"])
    }
    /// Sole contacts in order of touch-down: foot, pose, t_on, t_off.
    #[getter]
    fn contacts<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        value_to_py(py, &export::to_value(&self.inner, false)["contacts"])
    }
    /// The `footplan.timed/1` JSON; `samples=False` leaves out the per-sample arrays.
    #[pyo3(signature = (samples = true))]
    fn to_json(&self, samples: bool) -> String {
        export::to_value(&self.inner, samples).to_string()
    }
    /// Per-sample numpy arrays: t (n,), phase (n,), com/com_vel/com_acc (n, 3), zmp/zmp_ref
    /// (n, 2), zmp_margin (n,), left/right soles (n, 4: x, y, z, yaw); and per contact
    /// contact_foot (m,: 0 left, 1 right), contact_pose (m, 3), contact_time (m, 2: on, off).
    fn arrays<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let w = &self.inner;
        let d = PyDict::new(py);
        d.set_item("t", PyArray1::from_slice(py, &w.t))?;
        let phase: Vec<i64> = w.phase.iter().map(|&p| p as i64).collect();
        d.set_item("phase", PyArray1::from_vec(py, phase))?;
        d.set_item("com", rows(py, &w.com)?)?;
        d.set_item("com_vel", rows(py, &w.com_vel)?)?;
        d.set_item("com_acc", rows(py, &w.com_acc)?)?;
        d.set_item("zmp", rows(py, &w.zmp)?)?;
        d.set_item("zmp_ref", rows(py, &w.zmp_ref)?)?;
        d.set_item("zmp_margin", PyArray1::from_slice(py, &w.zmp_margin))?;
        d.set_item("left", rows(py, &w.left)?)?;
        d.set_item("right", rows(py, &w.right)?)?;
        let c = export::contacts(w);
        let foot: Vec<i64> = c.iter().map(|k| i64::from(k.foot == footplan_core::geometry::Foot::Right)).collect();
        d.set_item("contact_foot", PyArray1::from_vec(py, foot))?;
        let poses: Vec<[f64; 3]> = c.iter().map(|k| [k.pose.x, k.pose.y, k.pose.theta]).collect();
        d.set_item("contact_pose", rows(py, &poses)?)?;
        let times: Vec<[f64; 2]> = c.iter().map(|k| [k.t_on, k.t_off]).collect();
        d.set_item("contact_time", rows(py, &times)?)?;
        Ok(d)
    }
    /// Whole-body leg angles (solved once, then cached): q (n, dof), pelvis (n, 4: x, y, z,
    /// yaw), joint_names, max_sole_residual, max_com_residual. Raises WalkingError naming the
    /// sample time, the leg and the joint when a pose is out of reach.
    fn whole_body<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let b = py.detach(|| self.body().cloned())?;
        let d = PyDict::new(py);
        let dof = b.joint_names.len();
        let flat: Vec<f64> = b.q.iter().flatten().copied().collect();
        d.set_item("q", PyArray1::from_vec(py, flat).reshape([b.q.len(), dof])?)?;
        d.set_item("pelvis", rows(py, &b.pelvis)?)?;
        d.set_item("joint_names", b.joint_names.clone())?;
        d.set_item("max_sole_residual", b.max_sole_residual)?;
        d.set_item("max_com_residual", b.max_com_residual)?;
        Ok(d)
    }
    /// For the 3-D view, every `stride`-th sample: `links` (names of the links with collision
    /// boxes), `boxes` (per link a list of (4x4 pose in the link, [sx, sy, sz])), `frames`
    /// (k, L, 4, 4) world poses of those links, and `t` (k,).
    #[pyo3(signature = (stride = 4))]
    fn link_frames<'py>(&self, py: Python<'py>, stride: usize) -> PyResult<Bound<'py, PyDict>> {
        if stride == 0 {
            return Err(WalkingError::new_err("stride must be at least 1"));
        }
        let b = self.body()?;
        let model = self.robot.model();
        let links: Vec<usize> = (0..model.links().len()).filter(|&l| !model.links()[l].boxes.is_empty()).collect();
        let mut flat = Vec::new();
        let mut ts = Vec::new();
        for k in (0..b.q.len()).step_by(stride) {
            let t = self.robot.forward_kinematics(&b.q[k]).map_err(|e| WalkingError::new_err(e.to_string()))?;
            let [x, y, z, yaw] = b.pelvis[k];
            let pelvis = nalgebra::Isometry3::from_parts(
                nalgebra::Translation3::new(x, y, z),
                nalgebra::UnitQuaternion::from_euler_angles(0.0, 0.0, yaw),
            );
            for &l in &links {
                let m = (pelvis * t[l]).to_homogeneous();
                flat.extend((0..4).flat_map(|r| (0..4).map(move |c| (r, c))).map(|(r, c)| m[(r, c)]));
            }
            ts.push(b.t[k]);
        }
        let d = PyDict::new(py);
        d.set_item("links", links.iter().map(|&l| model.links()[l].name.clone()).collect::<Vec<_>>())?;
        let boxes = pyo3::types::PyList::empty(py);
        for &l in &links {
            let lb = pyo3::types::PyList::empty(py);
            for (p, s) in &model.links()[l].boxes {
                let m = p.to_homogeneous();
                let rows: Vec<Vec<f64>> = (0..4).map(|r| (0..4).map(|c| m[(r, c)]).collect()).collect();
                lb.append((rows, vec![s.x, s.y, s.z]))?;
            }
            boxes.append(lb)?;
        }
        d.set_item("boxes", boxes)?;
        let n = ts.len();
        d.set_item("frames", PyArray1::from_vec(py, flat).reshape([n, links.len(), 4, 4])?)?;
        d.set_item("t", PyArray1::from_vec(py, ts))?;
        Ok(d)
    }
    fn __repr__(&self) -> String {
        let c = self.inner.checks();
        format!(
            "Walk(steps={}, duration={:.2}, samples={}, zmp_excursions={}, sole_intersections={})",
            self.inner.timed.steps.len(),
            self.inner.timed.duration,
            c.samples,
            c.zmp_excursions,
            c.sole_intersections
        )
    }
}

/// Times `plan` and builds its walking pattern over `scene`'s obstacles (none if omitted) for
/// `robot` (default Saika-3): phase durations (seconds; None keeps the defaults), the swing
/// clearance (m) and the sample period `dt` (s). Raises WalkingError.
#[pyfunction]
#[pyo3(signature = (plan, scene = None, robot = None, dt = None, single_support = None, double_support = None, enhanced_factor = None, clearance = None))]
#[allow(clippy::too_many_arguments)]
fn timed(
    py: Python<'_>,
    plan: &Bound<'_, PyPlan>,
    scene: Option<&Bound<'_, PyScene>>,
    robot: Option<&Bound<'_, PyRobot>>,
    dt: Option<f64>,
    single_support: Option<f64>,
    double_support: Option<f64>,
    enhanced_factor: Option<f64>,
    clearance: Option<f64>,
) -> PyResult<PyWalk> {
    let robot = robot_or_default(robot)?;
    let mut o = WalkOptions::for_robot(&robot).map_err(walk_err)?;
    if let Some(v) = dt {
        o.preview.dt = v;
    }
    if let Some(v) = single_support {
        o.timing.single_support = v;
    }
    if let Some(v) = double_support {
        o.timing.double_support = v;
    }
    if let Some(v) = enhanced_factor {
        o.timing.enhanced_factor = v;
    }
    if let Some(v) = clearance {
        o.swing.clearance = v;
    }
    let empty;
    let scene = match scene {
        Some(s) => &s.get().inner,
        None => {
            empty = footplan_core::scene::Scene::from_json(
                r#"{"start":{"x":0,"y":0},"goal":{"x":1,"y":0},"obstacles":[]}"#,
            )
            .map_err(|e| FootplanError::new_err(e.to_string()))?;
            &empty
        }
    };
    let p = &plan.get().inner;
    let inner = py.detach(|| WalkPattern::generate(p, scene, &o)).map_err(walk_err)?;
    Ok(PyWalk { inner, robot, body: OnceLock::new() })
}

/// Adds `Walk`, `timed` and `WalkingError` to the extension module.
pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("WalkingError", m.py().get_type::<WalkingError>())?;
    m.add_class::<PyWalk>()?;
    m.add_function(wrap_pyfunction!(timed, m)?)?;
    Ok(())
}
