//! The owned kinematic tree loaded from URDF: links with inertials and collision boxes,
//! joints with axes and limits, forward kinematics and the centre of gravity.

use std::collections::HashMap;

use nalgebra::{Isometry3, Matrix3, Point3, Translation3, Unit, UnitQuaternion, Vector3};

use super::error::{RobotError, one_line};
use super::input::{MAX_XML_DEPTH, check_xml_structure, patch_for_urdf_rs};
use super::shapes::Shape;
use super::sidecar::{JointLimits, UpAxis};

/// Kind of a URDF joint the model supports.
///
/// ```
/// use footplan_core::robot::JointKind;
/// assert!(JointKind::Revolute.is_movable() && !JointKind::Fixed.is_movable());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum JointKind {
    /// Rotation about the axis within limits.
    Revolute,
    /// Rotation about the axis without limits.
    Continuous,
    /// Translation along the axis within limits.
    Prismatic,
    /// Rigid attachment.
    Fixed,
}

impl JointKind {
    /// True for joints that take an entry of the joint vector `q`.
    ///
    /// ```
    /// assert!(footplan_core::robot::JointKind::Prismatic.is_movable());
    /// ```
    pub fn is_movable(self) -> bool {
        !matches!(self, JointKind::Fixed)
    }
}

/// One link: its mass properties (in the link frame) and collision boxes.
///
/// ```
/// let m = footplan_core::robot::KinematicModel::from_urdf_str(
///     r#"<robot name="r"><link name="a"><inertial><mass value="2"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link></robot>"#,
/// ).unwrap();
/// assert_eq!(m.links()[0].mass, 2.0);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct LinkInfo {
    /// Link name.
    pub name: String,
    /// Mass in kg (0 only for pure frames on fixed joints, see [`KinematicModel`]).
    pub mass: f64,
    /// Centre of mass in the link frame.
    pub com: Point3<f64>,
    /// Inertia tensor about the centre of mass, in the inertial frame.
    pub inertia: Matrix3<f64>,
    /// Collision boxes: pose in the link frame and full size (x, y, z).
    pub boxes: Vec<(Isometry3<f64>, Vector3<f64>)>,
    /// Every collision shape (boxes included): pose in the link frame and shape.
    pub shapes: Vec<(Isometry3<f64>, Shape)>,
    /// Visual shapes, used for the sole only when a foot has no collision geometry.
    pub visuals: Vec<(Isometry3<f64>, Shape)>,
    /// Index of the joint whose child this link is (`None` for the root).
    pub parent_joint: Option<usize>,
}

/// One joint.
///
/// ```
/// let m = footplan_core::robot::KinematicModel::from_urdf_str(
///     r#"<robot name="r"><link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
///        <link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
///        <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>"#,
/// ).unwrap();
/// assert_eq!(m.joints()[0].q_index, Some(0));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct JointInfo {
    /// Joint name.
    pub name: String,
    /// Kind.
    pub kind: JointKind,
    /// Parent link index.
    pub parent: usize,
    /// Child link index.
    pub child: usize,
    /// Child frame relative to the parent frame at q = 0.
    pub origin: Isometry3<f64>,
    /// Unit axis in the joint frame.
    pub axis: Unit<Vector3<f64>>,
    /// Lower limit (−∞ for continuous joints).
    pub lower: f64,
    /// Upper limit (+∞ for continuous joints).
    pub upper: f64,
    /// Index into the joint vector for movable joints.
    pub q_index: Option<usize>,
    /// False when the robot is loaded with [`JointLimits::Ignore`](super::JointLimits): the
    /// limits above stay as declared (they still say which way a knee flexes) but no longer
    /// bound any posture.
    pub enforced: bool,
}

impl JointInfo {
    /// The child frame relative to the parent frame at joint value `v`.
    ///
    /// ```
    /// # let m = footplan_core::robot::KinematicModel::from_urdf_str(
    /// #   r#"<robot name="r"><link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    /// #      <link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    /// #      <joint name="j" type="prismatic"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>"#).unwrap();
    /// let t = m.joints()[0].transform(0.5);
    /// assert!((t.translation.vector.z - 0.5).abs() < 1e-12);
    /// ```
    pub fn transform(&self, v: f64) -> Isometry3<f64> {
        match self.kind {
            JointKind::Fixed => self.origin,
            JointKind::Revolute | JointKind::Continuous => self.origin * UnitQuaternion::from_axis_angle(&self.axis, v),
            JointKind::Prismatic => self.origin * Translation3::from(self.axis.into_inner() * v),
        }
    }

    /// True when `v` is within the limits (with tolerance `tol`), or the limits are not enforced.
    ///
    /// ```
    /// # let m = footplan_core::robot::KinematicModel::from_urdf_str(
    /// #   r#"<robot name="r"><link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    /// #      <link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    /// #      <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>"#).unwrap();
    /// assert!(m.joints()[0].within_limits(0.9, 0.0) && !m.joints()[0].within_limits(1.1, 0.0));
    /// ```
    pub fn within_limits(&self, v: f64, tol: f64) -> bool {
        !self.enforced || (v >= self.lower - tol && v <= self.upper + tol)
    }
}

/// An owned kinematic tree with mass properties, loaded from URDF.
///
/// Rules checked at load: unique link and joint names; every joint's links exist; exactly one
/// root; every link reachable from it with one parent (no loops); finite origins; non-zero
/// axes; `lower <= upper` for revolute and prismatic joints (continuous joints are
/// unlimited); floating/planar/spherical joints are rejected. As in Pinocchio, a link may
/// have no `<inertial>` or zero mass (a frame); the total mass must be positive. Each
/// inertial needs a finite mass >= 0 and a finite, symmetric positive semi-definite inertia
/// whose principal moments obey the triangle inequality, both within round-off
/// (1e-12 kg m² + 1e-9 of the largest moment).
///
/// ```
/// use footplan_core::robot::KinematicModel;
/// let m = KinematicModel::from_urdf_str(
///     r#"<robot name="r"><link name="a"><inertial><origin xyz="0 0 1"/><mass value="2"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link></robot>"#,
/// ).unwrap();
/// assert!((m.center_of_mass(&[]).unwrap().z - 1.0).abs() < 1e-12);
/// ```
#[derive(Debug, Clone)]
pub struct KinematicModel {
    name: String,
    links: Vec<LinkInfo>,
    joints: Vec<JointInfo>,
    link_names: Vec<String>,
    joint_names: Vec<String>,
    movable: Vec<usize>,
    order: Vec<usize>,
    root: usize,
    mass: f64,
    link_index: HashMap<String, usize>,
    limits: JointLimits,
}

fn vec3(v: &urdf_rs::Vec3) -> Vector3<f64> {
    Vector3::new(v[0], v[1], v[2])
}

fn pose(p: &urdf_rs::Pose) -> Option<Isometry3<f64>> {
    let t = vec3(&p.xyz);
    let r = vec3(&p.rpy);
    if !(t.iter().chain(r.iter()).all(|v| v.is_finite())) {
        return None;
    }
    // URDF rpy: fixed-axis roll about x, then pitch about y, then yaw about z.
    Some(Isometry3::from_parts(Translation3::from(t), UnitQuaternion::from_euler_angles(r.x, r.y, r.z)))
}

impl KinematicModel {
    /// Parses URDF text.
    ///
    /// ```
    /// let e = footplan_core::robot::KinematicModel::from_urdf_str("<robot").unwrap_err();
    /// assert!(matches!(e, footplan_core::robot::RobotError::Xml { .. }));
    /// ```
    pub fn from_urdf_str(urdf: &str) -> Result<Self, RobotError> {
        Self::from_urdf_str_up(urdf, UpAxis::PlusZ)
    }

    /// [`Self::from_urdf_str`] for a model whose root frame has `up` pointing up: a new root
    /// link above the model's own, joined by a fixed turn ([`UpAxis::rpy`]), stands it
    /// upright, so that every frame of the model is read z-up.
    ///
    /// ```
    /// use footplan_core::robot::{KinematicModel, UpAxis};
    /// let urdf = r#"<robot name="r">
    ///   <link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    ///   <link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    ///   <joint name="j" type="fixed"><origin xyz="0 -1 0"/><parent link="a"/><child link="b"/></joint></robot>"#;
    /// let m = KinematicModel::from_urdf_str_up(urdf, UpAxis::PlusY).unwrap();
    /// let b = m.links().iter().position(|l| l.name == "b").unwrap();
    /// let t = m.forward_kinematics(&[]).unwrap();
    /// assert!((t[b].translation.vector.z + 1.0).abs() < 1e-12); // b hangs below a
    /// ```
    pub fn from_urdf_str_up(urdf: &str, up: UpAxis) -> Result<Self, RobotError> {
        Self::from_urdf_robot_up(&parse_urdf(urdf)?, up)
    }

    /// [`Self::from_urdf_robot`] stood upright with `up` pointing up (see
    /// [`Self::from_urdf_str_up`]).
    pub(crate) fn from_urdf_robot_up(robot: &urdf_rs::Robot, up: UpAxis) -> Result<Self, RobotError> {
        if up == UpAxis::PlusZ {
            return Self::from_urdf_robot(robot);
        }
        let mut robot = robot.clone();
        stand_upright(&mut robot, up);
        Self::from_urdf_robot(&robot)
    }

    /// Builds the model from an already parsed `urdf_rs::Robot`.
    ///
    /// ```
    /// let r = urdf_rs::read_from_string(r#"<robot name="r"><link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link></robot>"#).unwrap();
    /// assert_eq!(footplan_core::robot::KinematicModel::from_urdf_robot(&r).unwrap().name(), "r");
    /// ```
    pub fn from_urdf_robot(robot: &urdf_rs::Robot) -> Result<Self, RobotError> {
        if robot.links.is_empty() {
            return Err(RobotError::Empty { robot: robot.name.clone() });
        }
        let mut link_index = HashMap::new();
        for (i, l) in robot.links.iter().enumerate() {
            if link_index.insert(l.name.clone(), i).is_some() {
                return Err(RobotError::Duplicate { kind: "link", name: l.name.clone() });
            }
        }
        let mut seen_joint = HashMap::new();
        let mut joints = Vec::with_capacity(robot.joints.len());
        let mut parent_of: Vec<Option<usize>> = vec![None; robot.links.len()];
        let mut q_count = 0usize;
        for (ji, j) in robot.joints.iter().enumerate() {
            if seen_joint.insert(j.name.clone(), ji).is_some() {
                return Err(RobotError::Duplicate { kind: "joint", name: j.name.clone() });
            }
            let find = |name: &str| {
                link_index
                    .get(name)
                    .copied()
                    .ok_or_else(|| RobotError::MissingLink { joint: j.name.clone(), link: name.to_string() })
            };
            let parent = find(&j.parent.link)?;
            let child = find(&j.child.link)?;
            if parent == child {
                return Err(RobotError::NotATree {
                    message: format!("joint '{}' connects link '{}' to itself", j.name, j.parent.link),
                });
            }
            if let Some(prev) = parent_of[child] {
                return Err(RobotError::NotATree {
                    message: format!(
                        "link '{}' has several parents (joints '{}' and '{}')",
                        j.child.link, robot.joints[prev].name, j.name
                    ),
                });
            }
            parent_of[child] = Some(ji);
            let bad = |m: &str| RobotError::BadJoint { joint: j.name.clone(), message: m.to_string() };
            let kind = match j.joint_type {
                urdf_rs::JointType::Revolute => JointKind::Revolute,
                urdf_rs::JointType::Continuous => JointKind::Continuous,
                urdf_rs::JointType::Prismatic => JointKind::Prismatic,
                urdf_rs::JointType::Fixed => JointKind::Fixed,
                _ => {
                    return Err(bad("unsupported joint type (only revolute, continuous, prismatic, fixed)"));
                }
            };
            let origin = pose(&j.origin).ok_or_else(|| bad("origin is not finite"))?;
            let a = vec3(&j.axis.xyz);
            let norm = a.norm();
            if (!norm.is_finite() || norm < 1e-9) && kind.is_movable() {
                return Err(bad("axis is zero or not finite"));
            }
            let axis = if norm.is_finite() && norm >= 1e-9 { Unit::new_normalize(a) } else { Vector3::x_axis() };
            let (lower, upper) = match kind {
                JointKind::Continuous => (f64::NEG_INFINITY, f64::INFINITY),
                JointKind::Fixed => (0.0, 0.0),
                _ => {
                    let (lo, hi) = (j.limit.lower, j.limit.upper);
                    if lo.is_nan() || hi.is_nan() || lo > hi {
                        return Err(bad(&format!("limits lower {lo} > upper {hi} or not numbers")));
                    }
                    (lo, hi)
                }
            };
            let q_index = if kind.is_movable() {
                q_count += 1;
                Some(q_count - 1)
            } else {
                None
            };
            joints.push(JointInfo {
                name: j.name.clone(),
                kind,
                parent,
                child,
                origin,
                axis,
                lower,
                upper,
                q_index,
                enforced: true,
            });
        }
        let roots: Vec<usize> = (0..robot.links.len()).filter(|&i| parent_of[i].is_none()).collect();
        let root = match roots.as_slice() {
            [r] => *r,
            [] => {
                return Err(RobotError::NotATree { message: "no root link: the joints form a kinematic loop".into() });
            }
            many => {
                let names: Vec<&str> = many.iter().take(4).map(|&i| robot.links[i].name.as_str()).collect();
                return Err(RobotError::NotATree { message: format!("several root links ({})", names.join(", ")) });
            }
        };
        // Parent-first joint order by a walk from the root; anything not reached is on a loop.
        let mut children: Vec<Vec<usize>> = vec![Vec::new(); robot.links.len()];
        for (ji, j) in joints.iter().enumerate() {
            children[j.parent].push(ji);
        }
        let mut order = Vec::with_capacity(joints.len());
        let mut reached = vec![false; robot.links.len()];
        reached[root] = true;
        let mut stack = vec![root];
        while let Some(l) = stack.pop() {
            for &ji in &children[l] {
                let c = joints[ji].child;
                if !reached[c] {
                    reached[c] = true;
                    order.push(ji);
                    stack.push(c);
                }
            }
        }
        if let Some(i) = reached.iter().position(|r| !r) {
            return Err(RobotError::NotATree {
                message: format!(
                    "link '{}' is on a kinematic loop, not reachable from root '{}'",
                    robot.links[i].name, robot.links[root].name
                ),
            });
        }
        let mut links = Vec::with_capacity(robot.links.len());
        let mut total = 0.0;
        for (i, l) in robot.links.iter().enumerate() {
            let (m, com, inertia) = inertial_of(l)?;
            let mut boxes = Vec::new();
            let mut shapes = Vec::new();
            for c in &l.collision {
                let Some(p) = pose(&c.origin) else { continue };
                if let Some(s) = Shape::from_urdf(&c.geometry) {
                    if let Shape::Box { size } = s {
                        boxes.push((p, size));
                    }
                    shapes.push((p, s));
                }
            }
            let visuals =
                l.visual.iter().filter_map(|v| Some((pose(&v.origin)?, Shape::from_urdf(&v.geometry)?))).collect();
            total += m;
            links.push(LinkInfo {
                name: l.name.clone(),
                mass: m,
                com,
                inertia,
                boxes,
                shapes,
                visuals,
                parent_joint: parent_of[i],
            });
        }
        if !(total.is_finite() && total > 0.0) {
            return Err(RobotError::BadMass {
                link: format!("(all {} links of robot '{}')", links.len(), robot.name),
                mass: total,
            });
        }
        let movable: Vec<usize> = (0..joints.len()).filter(|&j| joints[j].kind.is_movable()).collect();
        Ok(Self {
            name: robot.name.clone(),
            link_names: links.iter().map(|l| l.name.clone()).collect(),
            joint_names: movable.iter().map(|&j| joints[j].name.clone()).collect(),
            links,
            joints,
            movable,
            order,
            root,
            mass: total,
            link_index,
            limits: JointLimits::Urdf,
        })
    }

    /// Robot name from the URDF.
    ///
    /// ```
    /// let m = footplan_core::robot::Robot::saika3().unwrap();
    /// assert_eq!(m.model().name(), "saika3");
    /// ```
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Links in URDF order.
    ///
    /// ```
    /// let m = footplan_core::robot::Robot::saika3().unwrap();
    /// assert_eq!(m.model().links().len(), m.link_names().len());
    /// ```
    pub fn links(&self) -> &[LinkInfo] {
        &self.links
    }

    /// Joints in URDF order (movable and fixed).
    ///
    /// ```
    /// let m = footplan_core::robot::Robot::saika3().unwrap();
    /// assert!(m.model().joints().len() >= 12);
    /// ```
    pub fn joints(&self) -> &[JointInfo] {
        &self.joints
    }

    /// Link names in URDF order.
    ///
    /// ```
    /// let m = footplan_core::robot::Robot::saika3().unwrap();
    /// assert!(m.model().link_names().iter().any(|n| n == "pelvis"));
    /// ```
    pub fn link_names(&self) -> &[String] {
        &self.link_names
    }

    /// Whether the joint limits bound postures: [`JointLimits::Ignore`](super::JointLimits)
    /// keeps every joint's declared range (for the cues that read it, such as the side a
    /// knee flexes to) but lets any value pass [`JointInfo::within_limits`].
    ///
    /// ```
    /// use footplan_core::robot::{JointLimits, Robot};
    /// let mut m = Robot::saika3().unwrap().model().clone();
    /// m.set_joint_limits(JointLimits::Ignore);
    /// assert!(m.joints().iter().all(|j| j.within_limits(100.0, 0.0)));
    /// assert_eq!(m.joint_limits(), JointLimits::Ignore);
    /// ```
    pub fn set_joint_limits(&mut self, limits: JointLimits) {
        self.limits = limits;
        for j in &mut self.joints {
            j.enforced = limits == JointLimits::Urdf;
        }
    }

    /// The joint-limit policy in force (see [`Self::set_joint_limits`]).
    ///
    /// ```
    /// let m = footplan_core::robot::Robot::saika3().unwrap();
    /// assert_eq!(m.model().joint_limits(), footplan_core::robot::JointLimits::Urdf);
    /// ```
    pub fn joint_limits(&self) -> JointLimits {
        self.limits
    }

    /// Movable joint names in URDF order: the order of `q`.
    ///
    /// ```
    /// let m = footplan_core::robot::Robot::saika3().unwrap();
    /// assert_eq!(m.model().joint_names().len(), 12);
    /// ```
    pub fn joint_names(&self) -> &[String] {
        &self.joint_names
    }

    /// Number of movable joints (length of `q`).
    ///
    /// ```
    /// assert_eq!(footplan_core::robot::Robot::saika3().unwrap().model().dof(), 12);
    /// ```
    pub fn dof(&self) -> usize {
        self.movable.len()
    }

    /// Index of the root link.
    ///
    /// ```
    /// let m = footplan_core::robot::Robot::saika3().unwrap();
    /// assert_eq!(m.model().link_names()[m.model().root()], "pelvis");
    /// ```
    pub fn root(&self) -> usize {
        self.root
    }

    /// Total mass in kg.
    ///
    /// ```
    /// assert!(footplan_core::robot::Robot::saika3().unwrap().model().mass() > 0.0);
    /// ```
    pub fn mass(&self) -> f64 {
        self.mass
    }

    /// Index of a link by name.
    ///
    /// ```
    /// let m = footplan_core::robot::Robot::saika3().unwrap();
    /// assert!(m.model().link_index("nope").is_none());
    /// ```
    pub fn link_index(&self, name: &str) -> Option<usize> {
        self.link_index.get(name).copied()
    }

    /// Index into `q` of a joint by name (movable joints only).
    ///
    /// ```
    /// let m = footplan_core::robot::Robot::saika3().unwrap();
    /// assert_eq!(m.model().q_index("l_hip_yaw"), Some(0));
    /// ```
    pub fn q_index(&self, joint: &str) -> Option<usize> {
        self.joints.iter().find(|j| j.name == joint).and_then(|j| j.q_index)
    }

    /// Joint indices (into [`Self::joints`]) from the root down to `link`, root first.
    ///
    /// ```
    /// let m = footplan_core::robot::Robot::saika3().unwrap();
    /// let l = m.model().link_index("l_foot").unwrap();
    /// assert_eq!(m.model().chain_to(l).len(), 6);
    /// ```
    pub fn chain_to(&self, link: usize) -> Vec<usize> {
        let mut out = Vec::new();
        let mut l = link;
        while let Some(ji) = self.links.get(l).and_then(|x| x.parent_joint) {
            out.push(ji);
            l = self.joints[ji].parent;
        }
        out.reverse();
        out
    }

    /// Checks every link's inertia tensor (see [`KinematicModel`]). Kept apart from parsing so
    /// that a model that is not a biped is refused for that first.
    ///
    /// ```
    /// assert!(footplan_core::robot::Robot::saika3().unwrap().model().check_inertias().is_ok());
    /// ```
    pub fn check_inertias(&self) -> Result<(), RobotError> {
        self.links.iter().try_for_each(|l| check_inertia(&l.name, &l.inertia))
    }

    /// Checks `q` has one finite value per movable joint.
    pub(crate) fn check_q(&self, q: &[f64]) -> Result<(), RobotError> {
        if q.len() != self.movable.len() {
            return Err(RobotError::BadJointVector { expected: self.movable.len(), got: q.len() });
        }
        if let Some(i) = q.iter().position(|v| !v.is_finite()) {
            return Err(RobotError::BadJointVector { expected: self.movable.len(), got: i });
        }
        Ok(())
    }

    /// Pose of every link in the root frame, in link order.
    ///
    /// ```
    /// let r = footplan_core::robot::Robot::saika3().unwrap();
    /// let q = vec![0.0; r.model().dof()];
    /// let t = r.model().forward_kinematics(&q).unwrap();
    /// assert_eq!(t[r.model().root()], nalgebra::Isometry3::identity());
    /// ```
    pub fn forward_kinematics(&self, q: &[f64]) -> Result<Vec<Isometry3<f64>>, RobotError> {
        self.check_q(q)?;
        Ok(self.fk_unchecked(q))
    }

    pub(crate) fn fk_unchecked(&self, q: &[f64]) -> Vec<Isometry3<f64>> {
        let mut t = vec![Isometry3::identity(); self.links.len()];
        for &ji in &self.order {
            let j = &self.joints[ji];
            let v = j.q_index.map_or(0.0, |i| q[i]);
            t[j.child] = t[j.parent] * j.transform(v);
        }
        t
    }

    /// Centre of gravity in the root frame: `Σ m_i T_i P_i / m` (section 4.1.1).
    ///
    /// ```
    /// let r = footplan_core::robot::Robot::saika3().unwrap();
    /// let c = r.model().center_of_mass(&vec![0.0; 12]).unwrap();
    /// assert!(c.coords.iter().all(|v| v.is_finite()));
    /// ```
    pub fn center_of_mass(&self, q: &[f64]) -> Result<Point3<f64>, RobotError> {
        self.check_q(q)?;
        Ok(self.com_of(&self.fk_unchecked(q)))
    }

    pub(crate) fn com_of(&self, t: &[Isometry3<f64>]) -> Point3<f64> {
        let mut s = Vector3::zeros();
        for (l, ti) in self.links.iter().zip(t) {
            s += (ti * l.com).coords * l.mass;
        }
        Point3::from(s / self.mass)
    }

    /// The centre of gravity's terms at configuration `q`, for [`Self::com_moving`] to
    /// recompute only the links that the joints `moving` (indices into q) carry.
    pub(crate) fn com_frame(&self, q: &[f64], moving: &[usize]) -> ComFrame {
        let t = self.fk_unchecked(q);
        let terms = self.links.iter().zip(&t).map(|(l, ti)| (ti * l.com).coords * l.mass).collect();
        let mut slot = vec![None; self.links.len()];
        let mut moved = Vec::new();
        for &ji in &self.order {
            let j = &self.joints[ji];
            let carried = j.q_index.is_some_and(|i| moving.contains(&i)) || slot[j.parent].is_some();
            if carried {
                slot[j.child] = Some(moved.len() as u32);
                moved.push(ji);
            }
        }
        ComFrame { t, terms, slot, moved }
    }

    /// The centre of gravity in the root frame with the joints of `frame`'s moving set at
    /// `value(q index)` and every other joint as in the frame. It equals
    /// `com_of(&fk_unchecked(q))` bit for bit: each term is computed as there and summed in
    /// the same order; only the unmoved links' terms are taken from the frame.
    pub(crate) fn com_moving(&self, frame: &ComFrame, value: impl Fn(usize) -> f64) -> Point3<f64> {
        thread_local! {
            static MOVED: std::cell::RefCell<Vec<Isometry3<f64>>> = const { std::cell::RefCell::new(Vec::new()) };
        }
        MOVED.with(|m| {
            let mut m = m.borrow_mut();
            m.clear();
            for &ji in &frame.moved {
                let j = &self.joints[ji];
                let v = j.q_index.map_or(0.0, &value);
                let parent = match frame.slot[j.parent] {
                    Some(k) => m[k as usize],
                    None => frame.t[j.parent],
                };
                m.push(parent * j.transform(v));
            }
            let mut s = Vector3::zeros();
            for (k, l) in self.links.iter().enumerate() {
                s += match frame.slot[k] {
                    Some(i) => (m[i as usize] * l.com).coords * l.mass,
                    None => frame.terms[k],
                };
            }
            Point3::from(s / self.mass)
        })
    }
}

/// A configuration's link poses and centre-of-gravity terms, and which links a set of
/// joints carries (`KinematicModel::com_frame`): a swing leg's placements change only its
/// own links, so a stability test need not redo the whole body.
#[derive(Debug, Clone, Default)]
pub(crate) struct ComFrame {
    t: Vec<Isometry3<f64>>,
    terms: Vec<Vector3<f64>>,
    /// Per link, its place in `moved`'s order when the moving joints carry it.
    slot: Vec<Option<u32>>,
    /// The joints whose child links move, parents first.
    moved: Vec<usize>,
}

/// Mass, centre of mass and inertia of a link, checked (see [`KinematicModel`]).
fn inertial_of(l: &urdf_rs::Link) -> Result<(f64, Point3<f64>, Matrix3<f64>), RobotError> {
    let m = l.inertial.mass.value;
    if !(m.is_finite() && m >= 0.0) {
        return Err(RobotError::BadMass { link: l.name.clone(), mass: m });
    }
    let bad = |message: String| RobotError::BadInertia { link: l.name.clone(), message };
    let it = &l.inertial.inertia;
    let named = [("ixx", it.ixx), ("ixy", it.ixy), ("ixz", it.ixz), ("iyy", it.iyy), ("iyz", it.iyz), ("izz", it.izz)];
    if let Some((n, v)) = named.iter().find(|(_, v)| !v.is_finite()) {
        return Err(bad(format!("inertia {n}=\"{v}\" is not a finite number")));
    }
    let inertia = Matrix3::new(it.ixx, it.ixy, it.ixz, it.ixy, it.iyy, it.iyz, it.ixz, it.iyz, it.izz);
    let com = pose(&l.inertial.origin).ok_or_else(|| bad("inertial origin is not finite".into()))?;
    Ok((m, Point3::from(com.translation.vector), inertia))
}

/// Positive semi-definite with the triangle inequality, within round-off.
fn check_inertia(name: &str, inertia: &Matrix3<f64>) -> Result<(), RobotError> {
    let bad = |message: String| RobotError::BadInertia { link: name.to_string(), message };
    let e = inertia.symmetric_eigenvalues();
    let (lo, hi) = (e.min(), e.max());
    let tol = 1e-12 + 1e-9 * e.abs().max();
    if lo < -tol {
        return Err(bad(format!("inertia is not positive semi-definite (principal moment {lo:.3e} kg m²)")));
    }
    let sum = e.sum();
    if hi > sum - hi + tol {
        return Err(bad(format!(
            "principal moments [{:.3e}, {:.3e}, {:.3e}] break the triangle inequality (largest exceeds the sum of the others)",
            e[0], e[1], e[2]
        )));
    }
    Ok(())
}

/// URDF text parsed by urdf-rs, after the structure checks it needs and inside a panic guard.
pub(crate) fn parse_urdf(urdf: &str) -> Result<urdf_rs::Robot, RobotError> {
    // urdf-rs parses recursively: refuse deep nesting (and a second root) before it runs.
    check_xml_structure(urdf, MAX_XML_DEPTH)?;
    let urdf = patch_for_urdf_rs(urdf);
    // The XML stack below urdf-rs is third-party; contain any panic on hostile input.
    match std::panic::catch_unwind(|| urdf_rs::read_from_string(&urdf)) {
        Ok(Ok(r)) => Ok(r),
        Ok(Err(e)) => Err(RobotError::Xml { message: one_line(&e.to_string()) }),
        Err(_) => Err(RobotError::Xml { message: "XML parser failed on this input".into() }),
    }
}

/// Puts a massless root link above the model's only root, joined by the fixed turn that takes
/// `up` onto +z. A model with no single root is left as it is, for the model's own checks to
/// refuse.
fn stand_upright(robot: &mut urdf_rs::Robot, up: UpAxis) {
    let children: std::collections::HashSet<&str> = robot.joints.iter().map(|j| j.child.link.as_str()).collect();
    let roots: Vec<String> =
        robot.links.iter().filter(|l| !children.contains(l.name.as_str())).map(|l| l.name.clone()).collect();
    let [root] = roots.as_slice() else { return };
    let unique = |base: &str, taken: &dyn Fn(&str) -> bool| {
        (0..)
            .map(|k| if k == 0 { base.to_string() } else { format!("{base}_{k}") })
            .find(|n| !taken(n))
            .unwrap_or_default()
    };
    let link = unique("footplan_upright", &|n| robot.links.iter().any(|l| l.name == n));
    let joint = unique("footplan_upright", &|n| robot.joints.iter().any(|j| j.name == n));
    robot.links.push(urdf_rs::Link {
        name: link.clone(),
        inertial: Default::default(),
        visual: vec![],
        collision: vec![],
    });
    robot.joints.push(urdf_rs::Joint {
        name: joint,
        joint_type: urdf_rs::JointType::Fixed,
        origin: urdf_rs::Pose { xyz: urdf_rs::Vec3([0.0; 3]), rpy: urdf_rs::Vec3(up.rpy()) },
        parent: urdf_rs::LinkName { link },
        child: urdf_rs::LinkName { link: root.clone() },
        axis: Default::default(),
        limit: Default::default(),
        calibration: None,
        dynamics: None,
        mimic: None,
        safety_controller: None,
    });
}
