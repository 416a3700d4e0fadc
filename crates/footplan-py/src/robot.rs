//! `Robot` and `SteppingArea`: the robot model and its stepping-area analysis.

use std::path::{Path, PathBuf};
use std::sync::{Arc, OnceLock};

use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

use footplan_core::geometry::Foot;
use footplan_core::robot::{JointLimits, Posture, Robot, SteppingArea, SteppingAreaOptions};

use crate::convert::{Chosen, homogeneous, joint_vector, to_py_value};
use crate::errors::PyResultExt;

/// The bundled Saika-3, loaded once per process.
pub(crate) fn saika3() -> PyResult<Arc<Robot>> {
    static SAIKA3: OnceLock<Result<Arc<Robot>, footplan_core::robot::RobotError>> = OnceLock::new();
    SAIKA3.get_or_init(|| Robot::saika3().map(Arc::new)).clone().py()
}

/// What a robot was built from: pickling rebuilds it from this.
#[derive(Clone)]
enum Source {
    /// `Robot.saika3()`.
    Bundled,
    /// URDF text and optional sidecar JSON text.
    Text { urdf: String, sidecar: Option<String> },
    /// A URDF file with explicit package folders or sidecar: reloaded from the same paths
    /// (its meshes are found through them, which the text alone cannot do).
    File { path: PathBuf, package_dirs: Vec<PathBuf>, sidecar: Option<PathBuf>, joint_limits: Option<JointLimits> },
}

/// A humanoid robot model loaded from URDF (plus its optional `.footplan.json` sidecar).
///
/// Immutable; pickling and `copy.deepcopy` rebuild it from its URDF and sidecar text (the
/// bundled robot by name; a robot loaded with `package_dirs` or an explicit `sidecar` from the
/// same paths, which must then exist where it is unpickled).
#[pyclass(name = "Robot", module = "footplan", frozen)]
pub(crate) struct PyRobot {
    pub(crate) inner: Arc<Robot>,
    source: Source,
}

/// The sidecar the core loads beside `path` (`<stem>.footplan.json`), if there is one.
fn sidecar_text(path: &Path) -> PyResult<Option<String>> {
    let stem = path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    let side = path.with_file_name(format!("{stem}.footplan.json"));
    if side.is_file() { Ok(Some(std::fs::read_to_string(&side)?)) } else { Ok(None) }
}

#[pymethods]
impl PyRobot {
    /// Loads a URDF file and its sidecar (`sidecar`, or `<stem>.footplan.json` beside the URDF
    /// if there is one). `package://` mesh names are looked up in `package_dirs`, then in the
    /// folders above the URDF and `ROS_PACKAGE_PATH`. `joint_limits` ("urdf" or "ignore")
    /// overrides the sidecar's policy for the URDF's joint limits.
    #[staticmethod]
    #[pyo3(signature = (path, package_dirs = None, sidecar = None, joint_limits = None))]
    fn from_urdf(
        path: PathBuf,
        package_dirs: Option<Vec<PathBuf>>,
        sidecar: Option<PathBuf>,
        joint_limits: Option<String>,
    ) -> PyResult<Self> {
        let package_dirs = package_dirs.unwrap_or_default();
        let joint_limits =
            joint_limits.map(|s| s.parse::<JointLimits>()).transpose().map_err(crate::errors::RobotError::new_err)?;
        if !package_dirs.is_empty() || sidecar.is_some() || joint_limits.is_some() {
            let opts = footplan_core::robot::LoadOptions {
                package_dirs: package_dirs.clone(),
                sidecar: sidecar.clone(),
                joint_limits,
            };
            let inner = Arc::new(Robot::from_urdf_file_with(&path, &opts).py()?);
            return Ok(Self { inner, source: Source::File { path, package_dirs, sidecar, joint_limits } });
        }
        let inner = Arc::new(Robot::from_urdf_file(&path).py()?);
        // The core read these files successfully just now; keep their text for pickling.
        let urdf = std::fs::read_to_string(&path)?;
        let sidecar = sidecar_text(&path)?;
        Ok(Self { inner, source: Source::Text { urdf, sidecar } })
    }

    /// Loads URDF text, with optional sidecar JSON text.
    #[staticmethod]
    #[pyo3(signature = (urdf, sidecar = None))]
    fn from_urdf_str(urdf: String, sidecar: Option<String>) -> PyResult<Self> {
        let inner = Arc::new(Robot::from_urdf_str(&urdf, sidecar.as_deref()).py()?);
        Ok(Self { inner, source: Source::Text { urdf, sidecar } })
    }

    /// The bundled Saika-3-like robot (loaded once and shared).
    #[staticmethod]
    fn saika3() -> PyResult<Self> {
        Ok(Self { inner: saika3()?, source: Source::Bundled })
    }

    /// Robot name from the URDF.
    #[getter]
    fn name(&self) -> String {
        self.inner.name().to_string()
    }

    /// "urdf" when the URDF's joint limits bound postures and steps, "ignore" when not.
    #[getter]
    fn joint_limits(&self) -> &'static str {
        self.inner.joint_limits().name()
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
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let t = self.inner.link_pose(link, &joint_vector(q)?).py()?;
        homogeneous(py, &t)
    }

    /// Every link's pose in the root frame: a dict link name -> (4, 4) matrix.
    fn forward_kinematics<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyDict>> {
        let poses = self.inner.forward_kinematics(&joint_vector(q)?).py()?;
        let d = PyDict::new(py);
        for (name, t) in self.inner.link_names().iter().zip(&poses) {
            d.set_item(name, homogeneous(py, t)?)?;
        }
        Ok(d)
    }

    /// Whole-body centre of gravity in the root frame at `q`: shape (3,).
    fn center_of_mass<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let c = self.inner.center_of_mass(&joint_vector(q)?).py()?;
        Ok(PyArray1::from_vec(py, vec![c.x, c.y, c.z]))
    }

    /// The walking parameters derived from the robot analysis, as a dict.
    #[getter]
    fn walking_params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let p = self.inner.walking_params().py()?;
        to_py_value(py, &p)
    }

    /// Pickling: `Robot.saika3()` for the bundled robot, else `Robot.from_urdf_str(urdf, sidecar)`.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let cls = py.get_type::<PyRobot>();
        match &slf.get().source {
            Source::Bundled => Ok((cls.getattr("saika3")?, PyTuple::empty(py))),
            Source::Text { urdf, sidecar } => Ok((
                cls.getattr("from_urdf_str")?,
                PyTuple::new(py, [urdf.into_pyobject(py)?.into_any(), sidecar.into_pyobject(py)?])?,
            )),
            Source::File { path, package_dirs, sidecar, joint_limits } => Ok((
                cls.getattr("from_urdf")?,
                PyTuple::new(
                    py,
                    [
                        path.into_pyobject(py)?.into_any(),
                        package_dirs.clone().into_pyobject(py)?.into_any(),
                        sidecar.into_pyobject(py)?.into_any(),
                        joint_limits.map(JointLimits::name).into_pyobject(py)?.into_any(),
                    ],
                )?,
            )),
        }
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
pub(crate) fn robot_or_default(robot: Option<&Bound<'_, PyRobot>>) -> PyResult<Arc<Robot>> {
    match robot {
        Some(r) => Ok(r.get().inner.clone()),
        None => saika3(),
    }
}

/// A rasterised stepping area (Figs. 2 and 4 of the chapter), in the support sole frame.
#[pyclass(name = "SteppingArea", module = "footplan", frozen)]
pub(crate) struct PySteppingArea {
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
/// by `foot_turn` radians, while the robot balances on `support` in `posture`. Options left
/// at None keep the core's defaults (`SteppingAreaOptions::default()`).
#[pyfunction]
#[pyo3(signature = (robot = None, posture = None, support = None, size = None, resolution = None, foot_turn = None))]
pub(crate) fn stepping_area(
    py: Python<'_>,
    robot: Option<&Bound<'_, PyRobot>>,
    posture: Option<Chosen<Posture>>,
    support: Option<Chosen<Foot>>,
    size: Option<f64>,
    resolution: Option<f64>,
    foot_turn: Option<f64>,
) -> PyResult<PySteppingArea> {
    let robot = robot_or_default(robot)?;
    let mut opts = SteppingAreaOptions::default();
    if let Some(Chosen(p)) = posture {
        opts.posture = p;
    }
    if let Some(Chosen(f)) = support {
        opts.support = f;
    }
    opts.size = size.unwrap_or(opts.size);
    opts.resolution = resolution.unwrap_or(opts.resolution);
    opts.foot_turn = foot_turn.unwrap_or(opts.foot_turn);
    let area = py.detach(|| robot.stepping_area(&opts)).py()?;
    Ok(PySteppingArea { inner: area })
}
