//! Loading a robot: reading the files within their limits, finding the legs, soles, arms and
//! postures, and balancing the postures (the constructors of [`Robot`]).

use std::path::{Path, PathBuf};

use nalgebra::{Isometry3, Point3, Translation3};

use super::heading::{self, SoleHint};
use super::legs::Leg;
use super::{
    JointLimits, KinematicModel, MeshSource, Posture, PosturesSpec, Robot, RobotError, Sidecar, Stance, UpAxis, area,
    bounds, discover, foot_index, input, max_file_bytes,
};
use crate::geometry::{Foot, Pose2};

const SAIKA3_URDF: &str = include_str!("../../assets/saika3.urdf");
const SAIKA3_SIDECAR: &str = include_str!("../../assets/saika3.footplan.json");
/// Posture search without a sidecar: enhanced knee bends tried, from the default down.
const BENDS: u8 = 23;
const BEND_STEP: f64 = 0.05;

impl Robot {
    /// Loads a URDF file and, if present, the sidecar `<stem>.footplan.json` beside it.
    /// Meshes named `package://` are looked up above the file's folder and in
    /// `ROS_PACKAGE_PATH` (see [`Self::from_urdf_file_with`] for explicit package folders).
    /// Files are read up to [`max_file_bytes`].
    ///
    /// ```
    /// let e = footplan_core::robot::Robot::from_urdf_file("/no/such.urdf").unwrap_err();
    /// assert!(matches!(e, footplan_core::robot::RobotError::Io { .. }));
    /// ```
    pub fn from_urdf_file(path: impl AsRef<Path>) -> Result<Robot, RobotError> {
        Self::from_urdf_file_with(path, &LoadOptions::default())
    }

    /// [`Self::from_urdf_file`] with options: package folders for `package://` meshes and a
    /// sidecar file other than the one beside the URDF.
    ///
    /// ```
    /// use footplan_core::robot::{LoadOptions, Robot};
    /// let urdf = concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets/saika3.urdf");
    /// let r = Robot::from_urdf_file_with(urdf, &LoadOptions { package_dirs: vec!["/opt/pkgs".into()], ..Default::default() }).unwrap();
    /// assert_eq!(r.name(), "saika3");
    /// ```
    pub fn from_urdf_file_with(path: impl AsRef<Path>, opts: &LoadOptions) -> Result<Robot, RobotError> {
        let path = path.as_ref();
        let limit = max_file_bytes();
        let urdf = input::read_text_limited(path, limit)?;
        let side = match &opts.sidecar {
            Some(p) => Some(p.clone()),
            None => {
                let stem = path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
                Some(path.with_file_name(format!("{stem}.footplan.json"))).filter(|p| p.is_file())
            }
        };
        let mut sidecar = match side {
            Some(side) => {
                let text = input::read_text_limited(&side, limit)?;
                Some(Sidecar::from_json(&text, &side.display().to_string())?)
            }
            None => None,
        };
        if let Some(l) = opts.joint_limits {
            sidecar.get_or_insert_with(Sidecar::default).joint_limits = l;
        }
        let src = MeshSource {
            urdf_dir: path
                .parent()
                .map(|d| if d.as_os_str().is_empty() { PathBuf::from(".") } else { d.to_path_buf() }),
            package_dirs: opts.package_dirs.clone(),
        };
        let up = sidecar.as_ref().map_or(UpAxis::PlusZ, |s| s.up);
        let built = Self::build(KinematicModel::from_urdf_str_up(&urdf, up)?, sidecar, src);
        upright_hint(&urdf, up, built)
    }

    /// Loads URDF text with optional sidecar JSON.
    ///
    /// ```
    /// let e = footplan_core::robot::Robot::from_urdf_str("not xml", None).unwrap_err();
    /// assert!(matches!(e, footplan_core::robot::RobotError::Xml { .. }));
    /// ```
    pub fn from_urdf_str(urdf: &str, sidecar_json: Option<&str>) -> Result<Robot, RobotError> {
        Self::from_urdf_str_with(urdf, sidecar_json, MeshSource::default())
    }

    /// [`Self::from_urdf_str`] with a place to look meshes up.
    ///
    /// ```
    /// use footplan_core::robot::{MeshSource, Robot};
    /// let e = Robot::from_urdf_str_with("<robot", None, MeshSource::default()).unwrap_err();
    /// assert!(matches!(e, footplan_core::robot::RobotError::Xml { .. }));
    /// ```
    pub fn from_urdf_str_with(urdf: &str, sidecar_json: Option<&str>, src: MeshSource) -> Result<Robot, RobotError> {
        let sidecar = sidecar_json.map(|s| Sidecar::from_json(s, "(string)")).transpose()?;
        let up = sidecar.as_ref().map_or(UpAxis::PlusZ, |s| s.up);
        let built = Self::build(KinematicModel::from_urdf_str_up(urdf, up)?, sidecar, src);
        upright_hint(urdf, up, built)
    }

    /// The bundled Saika-3-like model (`assets/saika3.urdf` + sidecar).
    ///
    /// ```
    /// assert_eq!(footplan_core::robot::Robot::saika3().unwrap().name(), "saika3");
    /// ```
    pub fn saika3() -> Result<Robot, RobotError> {
        Self::from_urdf_str(SAIKA3_URDF, Some(SAIKA3_SIDECAR))
    }

    fn build(mut model: KinematicModel, sidecar: Option<Sidecar>, src: MeshSource) -> Result<Robot, RobotError> {
        let sidecar = sidecar.unwrap_or_default();
        model.set_joint_limits(sidecar.joint_limits);
        let named = feet_from_sidecar(&model, &sidecar)?;
        let mut feet = named.map_or_else(|| discover::find_feet(&model), Ok)?;
        let t0 = model.fk_unchecked(&vec![0.0; model.dof()]);
        // Soles in each foot link's frame: from the sidecar (given for the left foot, y
        // mirrored for the right), else from the lowest face of the foot's geometry (length
        // along root x, width along root y), read once per foot.
        let mut geometric = [None, None];
        for (k, &fl) in feet.iter().enumerate() {
            if sidecar.sole.is_none() {
                geometric[k] = Some(discover::find_sole(&model, fl, &src)?);
            }
        }
        let sole_of = |found: Option<discover::FoundSole>, left: bool| match (sidecar.sole, found) {
            (Some(s), _) => {
                let y = if left { s.offset[1] } else { -s.offset[1] };
                (nalgebra::Vector3::new(s.offset[0], y, s.offset[2]), s.length, s.width)
            }
            (None, Some(found)) => (found.centre.coords, found.length, found.width),
            (None, None) => (nalgebra::Vector3::zeros(), 0.0, 0.0),
        };
        // Which way the robot faces, from its knees and feet; left is then its +y.
        let hints = [0, 1].map(|k| {
            let (c, along_x, along_y) = sole_of(geometric[k], k == 0);
            SoleHint { centre: t0[feet[k]] * Point3::from(c), along_x, along_y }
        });
        let walk = heading::find_heading(&model, feet, hints)?;
        let side_y = |f: usize| walk.to_walk(t0[f].translation.vector).y;
        let (ya, yb) = (side_y(feet[0]), side_y(feet[1]));
        if (ya - yb).abs() < 1e-9 {
            return Err(RobotError::Feet {
                message: format!(
                    "cannot tell left from right: feet '{}' and '{}' are side by side along the robot's forward ({})",
                    model.links()[feet[0]].name,
                    model.links()[feet[1]].name,
                    walk.describe()
                ),
            });
        }
        let swapped = ya < yb;
        if swapped && named.is_some() {
            return Err(RobotError::Feet {
                message: format!(
                    "the sidecar's left foot '{}' is on the robot's right (forward is {}, from its knees and feet)",
                    model.links()[feet[0]].name,
                    walk.describe()
                ),
            });
        }
        if swapped {
            feet.swap(0, 1);
            geometric.swap(0, 1);
        }
        let names = |f: Foot| {
            sidecar.legs.as_ref().map(|l| match f {
                Foot::Left => l.left.joints.clone(),
                Foot::Right => l.right.joints.clone(),
            })
        };
        let (ln, rn) = (names(Foot::Left), names(Foot::Right));
        let left = Leg::new(&model, Foot::Left, feet[0], ln.as_deref(), walk)?;
        let right = Leg::new(&model, Foot::Right, feet[1], rn.as_deref(), walk)?;
        if left.q_idx.iter().any(|i| right.q_idx.contains(i)) {
            return Err(RobotError::Feet { message: "the two legs share joints".into() });
        }
        // Sole frames: at the sole centre, aligned with the walking frame at q = 0.
        let mut soles = [Isometry3::identity(); 2];
        let mut dims = [(0.0, 0.0); 2];
        for (k, &fl) in feet.iter().enumerate() {
            let (centre, l, w) = sole_of(geometric[k], k == 0);
            soles[k] = Isometry3::from_parts(Translation3::from(centre), t0[fl].rotation.inverse() * walk.rotation());
            // A geometric sole's length is along root x: along root y when the robot faces y.
            dims[k] = if sidecar.sole.is_none() && walk.swaps_axes() { (w, l) } else { (l, w) };
        }
        let names = [model.links()[feet[0]].name.as_str(), model.links()[feet[1]].name.as_str()];
        let (foot_length, foot_width) = bounds::common_sole(dims, names)?;
        let sole0 = [t0[feet[0]] * soles[0], t0[feet[1]] * soles[1]];
        let stance_width = match sidecar.stance_width {
            Some(w) => w,
            None => walk.to_walk(sole0[0].translation.vector - sole0[1].translation.vector).y.abs(),
        };
        if stance_width <= foot_width {
            return Err(RobotError::Feet {
                message: format!(
                    "stance width {stance_width:.4} m does not exceed the sole width {foot_width:.4} m: the soles overlap"
                ),
            });
        }
        let ankle_height = (t0[feet[0]].translation.vector.z - sole0[0].translation.vector.z).max(0.0);
        let arm_links = match &sidecar.arm_links {
            Some(list) => list
                .iter()
                .map(|n| {
                    let bad = |message: String| RobotError::Sidecar { source_name: "arm_links".into(), message };
                    let l = model.link_index(n).ok_or_else(|| bad(format!("arm link '{n}' is not in the URDF")))?;
                    // A link below a hip would put the "arms" at the floor, and every obstacle
                    // would reach them.
                    let hips = [left.joint_idx[0], right.joint_idx[0]];
                    if model.chain_to(l).iter().any(|j| hips.contains(j)) {
                        return Err(bad(format!("arm link '{n}' is part of a leg (below a hip joint)")));
                    }
                    Ok(l)
                })
                .collect::<Result<Vec<_>, _>>()?,
            None => discover::upper_body_links(&model, &feet),
        };
        let placeholder = Stance { pelvis: Isometry3::identity(), q: vec![0.0; model.dof()], com: Default::default() };
        let mut robot = Robot {
            model,
            walk,
            legs: [left, right],
            soles,
            foot_length,
            foot_width,
            sole_polygon: super::stability::support_polygon(&[Pose2::new(0.0, 0.0, 0.0)], foot_length, foot_width),
            stance_width,
            ankle_height,
            sidecar,
            arm_links,
            src,
            postures: PosturesSpec::default(),
            stances: [[placeholder.clone(), placeholder.clone()], [placeholder.clone(), placeholder]],
            params: Err(RobotError::Analysis("not computed".into())),
        };
        robot.model.check_inertias()?;
        robot.find_postures().map_err(|e| match e {
            // A limit that blocks every posture may be the model's error, not the robot's.
            RobotError::Analysis(m) if robot.model.joint_limits() == JointLimits::Urdf && failed_on_a_limit(&m) => {
                RobotError::Analysis(format!(
                    "{m}; if the URDF's joint limits are known to be wrong, load it with joint_limits \"ignore\""
                ))
            }
            other => other,
        })?;
        robot.params = area::derive_params(&robot);
        if let Err(e @ RobotError::Implausible { .. }) = &robot.params {
            return Err(e.clone());
        }
        Ok(robot)
    }

    /// The sidecar's postures, or the deepest default-like bend the robot balances in (its
    /// joint limits decide), balanced on both feet.
    fn find_postures(&mut self) -> Result<(), RobotError> {
        match self.sidecar.postures {
            Some(p) => {
                self.postures = p;
                self.balance_postures()?;
            }
            None => {
                // The deepest default-like bend the robot balances in (its joint limits decide).
                let first = self.balance_postures();
                if let Err(e) = first {
                    let d = PosturesSpec::default();
                    let found = (0..BENDS).map(|k| d.enhanced.knee - BEND_STEP * f64::from(k)).find(|&ke| {
                        self.postures.enhanced.knee = ke;
                        self.postures.normal.knee = d.normal.knee.min(ke / 2.0);
                        self.balance_postures().is_ok()
                    });
                    if found.is_none() {
                        return Err(match e {
                            RobotError::Analysis(m) => RobotError::Analysis(format!(
                                "{m}; no shallower bend balances either (enhanced knee {:.2} down to {:.2} rad, normal half of it)",
                                d.enhanced.knee,
                                d.enhanced.knee - BEND_STEP * f64::from(BENDS - 1)
                            )),
                            other => other,
                        });
                    }
                }
            }
        }
        Ok(())
    }

    /// Balances both postures on both feet into `self.stances`.
    fn balance_postures(&mut self) -> Result<(), RobotError> {
        for posture in [Posture::Normal, Posture::Enhanced] {
            for support in [Foot::Left, Foot::Right] {
                let feet = [(support, Pose2::new(0.0, 0.0, 0.0)), (support.other(), self.swing_home(support))];
                let st = self.balance(posture, &feet).map_err(|e| {
                    RobotError::Analysis(format!(
                        "cannot balance the {} posture (knee {:.2} rad) on the {} foot: {e}",
                        posture.name(),
                        match posture {
                            Posture::Normal => self.postures.normal.knee,
                            Posture::Enhanced => self.postures.enhanced.knee,
                        },
                        support.name()
                    ))
                })?;
                let mut st = st;
                st.com = self.model.com_frame(&st.q, &self.legs[foot_index(support.other())].q_idx);
                self.stances[posture.index()][foot_index(support)] = st;
            }
        }
        Ok(())
    }
}

/// True when a posture failed on a joint limit (the balance's own wording, `mod.rs`).
/// A model refused as not a biped when read z-up (URDF's convention), with fewer than two leg
/// chains, that shows exactly two when read with another axis up is refused with that axis
/// named, for the sidecar's `up` to say. It is not loaded so unasked: an upper body stood on
/// its arms would show two "legs" as well.
fn upright_hint(urdf: &str, up: UpAxis, built: Result<Robot, RobotError>) -> Result<Robot, RobotError> {
    let Err(RobotError::NotBiped { count, chains }) = built else { return built };
    // Four legs read z-up are a quadruped (stood on two of them another way up); one or none,
    // a model that may hang its legs along another axis.
    if up != UpAxis::PlusZ || count >= 2 {
        return Err(RobotError::NotBiped { count, chains });
    }
    // Parsed once (it parsed before), stood upright each other way.
    let Ok(robot) = super::model::parse_urdf(urdf) else { return Err(RobotError::NotBiped { count, chains }) };
    let upright = UpAxis::ALL[1..]
        .iter()
        .copied()
        .find(|&axis| KinematicModel::from_urdf_robot_up(&robot, axis).is_ok_and(|m| discover::find_feet(&m).is_ok()));
    Err(match upright {
        Some(axis) => RobotError::NotUpright { up: axis.name(), count, chains },
        None => RobotError::NotBiped { count, chains },
    })
}

fn failed_on_a_limit(m: &str) -> bool {
    m.contains("outside [") || m.contains("leaves its limits")
}

/// Foot links named in the sidecar, if it names them.
fn feet_from_sidecar(model: &KinematicModel, sidecar: &Sidecar) -> Result<Option<[usize; 2]>, RobotError> {
    let Some(l) = &sidecar.legs else { return Ok(None) };
    let find = |n: &str| {
        model.link_index(n).ok_or_else(|| RobotError::Feet {
            message: format!("foot link '{n}' named in the sidecar is not in the URDF"),
        })
    };
    let (a, b) = (find(&l.left.foot)?, find(&l.right.foot)?);
    if a == b {
        return Err(RobotError::Feet { message: format!("both feet are link '{}'", l.left.foot) });
    }
    Ok(Some([a, b]))
}

/// Options for [`Robot::from_urdf_file_with`].
///
/// ```
/// let o = footplan_core::robot::LoadOptions::default();
/// assert!(o.package_dirs.is_empty() && o.sidecar.is_none() && o.joint_limits.is_none());
/// ```
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct LoadOptions {
    /// Folders holding ROS packages (or being one) for `package://` mesh names.
    pub package_dirs: Vec<PathBuf>,
    /// A sidecar file to use instead of `<stem>.footplan.json` beside the URDF.
    pub sidecar: Option<PathBuf>,
    /// Overrides the sidecar's `joint_limits` (see [`JointLimits`]).
    pub joint_limits: Option<JointLimits>,
}
