//! Robot model: URDF loading, kinematics, centre of gravity, static stability, stepping areas
//! (section 4 of Ayaz et al.). This file holds the [`Robot`] type and its queries (kinematics,
//! stability, IK, stepping); its constructors are in `load.rs`, leg and sole discovery in
//! `discover.rs`.
//!
//! Frames. Kinematic queries ([`Robot::forward_kinematics`], [`Robot::center_of_mass`],
//! [`Robot::zmp`]) use the URDF root (pelvis) frame. Stepping queries use the **support sole
//! frame**: origin at the support sole centre on the floor, x along the support foot, y to its
//! left, z up. In every posture the pelvis is upright and faces along the support foot: its
//! forward (found from the knees and feet, [`Robot::heading`]) along the foot's x, so the root
//! x-y plane is parallel to the floor.
//!
//! ```
//! use footplan_core::{geometry::{Foot, Pose2}, robot::{Posture, Robot}};
//! let robot = Robot::saika3().unwrap();
//! let w = robot.stance_width();
//! // A short forward step of the right foot while standing on the left.
//! assert!(robot.is_usable_step(Posture::Normal, Foot::Left, Pose2::new(0.1, -w, 0.0)));
//! ```

#![warn(missing_docs)]

mod area;
mod bounds;
mod discover;
mod error;
mod heading;
mod input;
mod legs;
mod load;
mod model;
mod params;
mod shapes;
mod sidecar;
mod stability;

use nalgebra::{Isometry3, Point2, Point3, Translation3};

pub use area::{SteppingArea, SteppingAreaOptions};
pub use error::RobotError;
pub use input::{
    DEFAULT_MAX_FILE_BYTES, MAX_FILE_BYTES_ENV, MAX_XML_DEPTH, check_xml_structure, max_file_bytes, patch_for_urdf_rs,
};
pub use load::LoadOptions;
pub use model::{JointInfo, JointKind, KinematicModel, LinkInfo};
pub use params::WalkingParams;
pub use shapes::{MeshSource, Shape, resolve_mesh};
pub use sidecar::{JointLimits, LegSpec, LegsSpec, PostureSpec, PosturesSpec, Sidecar, SoleSpec, SwingHeights, UpAxis};
pub use stability::{convex_hull, is_statically_stable, support_polygon};

use crate::geometry::{Foot, Pose2, convex_overlap, sole_corners};
use heading::Heading;
use legs::{Ik, Leg, iso};
use model::ComFrame;

/// Tolerance for "on the boundary counts as usable" (m, rad).
const USABLE_TOL: f64 = 1e-6;

/// Standing posture for a step (sections 4.1.2 and 4.3.1).
///
/// ```
/// use footplan_core::robot::Posture;
/// assert_ne!(Posture::Normal, Posture::Enhanced);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Posture {
    /// Knee bent, hip straight: the ordinary walking posture.
    Normal,
    /// Hip lowered by bending the supporting knee and hip: longer reach for stepping over.
    Enhanced,
}

impl Posture {
    fn index(self) -> usize {
        match self {
            Posture::Normal => 0,
            Posture::Enhanced => 1,
        }
    }

    /// Lower-case name.
    ///
    /// ```
    /// assert_eq!(footplan_core::robot::Posture::Enhanced.name(), "enhanced");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Posture::Normal => "normal",
            Posture::Enhanced => "enhanced",
        }
    }
}

/// Class of one swing-foot placement (Fig. 2 legend).
///
/// ```
/// use footplan_core::robot::CellClass;
/// assert_eq!(CellClass::Unstable as i8, 3);
/// ```
#[repr(i8)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum CellClass {
    /// Statically stable and reachable with leg twist equal to the foot turn.
    StableReachable = 0,
    /// Would be stable, but a leg joint limit prevents it (twist equal to the foot turn).
    JointLimited = 1,
    /// Stable and reachable, but the soles would overlap or the legs cross.
    OnOtherFoot = 2,
    /// The ZMP leaves the support sole, or the leg cannot reach at all.
    Unstable = 3,
}

fn foot_index(f: Foot) -> usize {
    match f {
        Foot::Left => 0,
        Foot::Right => 1,
    }
}

/// A balanced standing configuration: pelvis pose in the support sole frame and full q.
#[derive(Debug, Clone)]
struct Stance {
    pelvis: Isometry3<f64>,
    q: Vec<f64>,
    /// `q`'s centre-of-gravity terms, the swing leg's joints moving (`Robot::balance_postures`).
    com: ComFrame,
}

/// A humanoid robot model with its legs, soles, postures and derived walking parameters.
///
/// ```
/// let r = footplan_core::robot::Robot::saika3().unwrap();
/// assert_eq!(r.joint_names().len(), 12);
/// assert!(r.walking_params().unwrap().validate().is_ok());
/// ```
#[derive(Debug, Clone)]
pub struct Robot {
    model: KinematicModel,
    /// The walking frame (x = the robot's forward) relative to the root frame.
    walk: Heading,
    legs: [Leg; 2],
    /// Sole centre frame in each foot link's frame (walking-frame aligned at q = 0).
    soles: [Isometry3<f64>; 2],
    foot_length: f64,
    foot_width: f64,
    /// The support sole's polygon in its own frame, for the stepping area's stability test.
    sole_polygon: Vec<Point2<f64>>,
    stance_width: f64,
    ankle_height: f64,
    sidecar: Sidecar,
    arm_links: Vec<usize>,
    /// Where the URDF's meshes are found (for the arm band).
    src: MeshSource,
    /// Knee bends of the two postures in use.
    postures: PosturesSpec,
    /// [posture][support foot].
    stances: [[Stance; 2]; 2],
    params: Result<WalkingParams, RobotError>,
}

impl Robot {
    /// The knee bends of the two postures in use (from the sidecar or found at load).
    ///
    /// ```
    /// let p = footplan_core::robot::Robot::saika3().unwrap().postures();
    /// assert_eq!((p.normal.knee, p.enhanced.knee), (0.975, 1.58));
    /// ```
    pub fn postures(&self) -> PosturesSpec {
        self.postures
    }

    /// Pelvis height above the floor for a posture: the straight-leg height minus the
    /// shortening of the hip-ankle distance by the posture's knee bend.
    fn pelvis_height(&self, posture: Posture) -> f64 {
        let knee = match posture {
            Posture::Normal => self.postures.normal.knee,
            Posture::Enhanced => self.postures.enhanced.knee,
        };
        let leg = &self.legs[0];
        let t0 = self.model.fk_unchecked(&vec![0.0; self.model.dof()]);
        let z0 = -(t0[leg.foot_link] * self.soles[0]).translation.vector.z;
        let d = (leg.l1 * leg.l1 + leg.l2 * leg.l2 + 2.0 * leg.l1 * leg.l2 * knee.cos()).sqrt();
        z0 - leg.straight_length + d
    }

    /// Finds the pelvis position (upright, facing +x, posture height) that puts the ZMP at the
    /// origin of the frame the feet are given in, with the feet at the given sole poses.
    fn balance(&self, posture: Posture, feet: &[(Foot, Pose2)]) -> Result<Stance, RobotError> {
        let z = self.pelvis_height(posture);
        let t0 = self.model.fk_unchecked(&vec![0.0; self.model.dof()]);
        // Start with the pelvis where it stands above the first foot at q = 0.
        let s0 = self.walk.to_walk(
            (t0[self.legs[foot_index(feet[0].0)].foot_link] * self.soles[foot_index(feet[0].0)]).translation.vector,
        );
        let facing = self.walk.inverse().rotation();
        let (mut x, mut y) = (feet[0].1.x - s0.x, feet[0].1.y - s0.y);
        let mut q = vec![0.0; self.model.dof()];
        for leg in &self.legs {
            // Seed the knee bent the way its limits allow (some knees bend to negative angles).
            let j = &self.model.joints()[leg.joint_idx[3]];
            let bend: f64 = if j.upper >= -j.lower { 0.3 } else { -0.3 };
            q[leg.q_idx[3]] = bend.clamp(j.lower, j.upper);
        }
        // The first joint found out of its limits on the way (pelvis x, y, the joint): it refuses
        // the posture (a robot that would pass through it cannot shift its weight as modelled),
        // but the iteration goes on so the refusal can say where the weight would end up.
        let mut first_limited: Option<(f64, f64, usize)> = None;
        for _ in 0..200 {
            let pelvis = Isometry3::from_parts(Translation3::new(x, y, z), facing);
            let mut limited = None;
            for &(f, sole) in feet {
                let leg = &self.legs[foot_index(f)];
                let target = self.foot_target(&pelvis, f, &sole);
                let seed = leg.q_idx.map(|i| q[i]);
                match leg.solve(&self.model, &q, &target, &seed) {
                    Ik::Ok(v) => leg.q_idx.iter().zip(v).for_each(|(&i, a)| q[i] = a),
                    Ik::Limited(v, j) => {
                        leg.q_idx.iter().zip(v).for_each(|(&i, a)| q[i] = a);
                        limited = limited.or(Some(j));
                        first_limited = first_limited.or(Some((x, y, j)));
                    }
                    Ik::None => {
                        return Err(RobotError::Unreachable { reason: format!("{} foot out of reach", f.name()) });
                    }
                }
            }
            let c = pelvis * self.model.com_of(&self.model.fk_unchecked(&q));
            if c.x.abs() < 1e-13 && c.y.abs() < 1e-13 {
                return match (limited, first_limited) {
                    (None, None) => Ok(Stance { pelvis, q, com: ComFrame::default() }),
                    (Some(j), _) => {
                        let joint = &self.model.joints()[j];
                        let v = joint.q_index.map_or(f64::NAN, |i| q[i]);
                        Err(RobotError::Unreachable {
                            reason: format!(
                                "with the weight shifted, joint '{}' would need {v:.4} rad, outside [{:.4}, {:.4}]",
                                joint.name, joint.lower, joint.upper
                            ),
                        })
                    }
                    (None, Some((px, py, j))) => Err(RobotError::Unreachable {
                        reason: format!(
                            "joint '{}' leaves its limits while the weight shifts (pelvis at ({px:.4}, {py:.4}) m)",
                            self.model.joints()[j].name
                        ),
                    }),
                };
            }
            x -= c.x;
            y -= c.y;
        }
        Err(RobotError::Analysis("COG balancing did not converge".into()))
    }

    /// Foot-link pose in the root frame that puts foot `f`'s sole at `sole` (floor frame).
    fn foot_target(&self, pelvis: &Isometry3<f64>, f: Foot, sole: &Pose2) -> Isometry3<f64> {
        pelvis.inverse() * iso(sole.x, sole.y, 0.0, sole.theta) * self.soles[foot_index(f)].inverse()
    }

    /// Robot name from the URDF.
    ///
    /// ```
    /// assert_eq!(footplan_core::robot::Robot::saika3().unwrap().name(), "saika3");
    /// ```
    pub fn name(&self) -> &str {
        self.model.name()
    }

    /// Whether the URDF's joint limits bound this robot's postures and steps (the sidecar's
    /// `joint_limits`, or [`LoadOptions::joint_limits`]).
    ///
    /// ```
    /// let r = footplan_core::robot::Robot::saika3().unwrap();
    /// assert_eq!(r.joint_limits(), footplan_core::robot::JointLimits::Urdf);
    /// ```
    pub fn joint_limits(&self) -> JointLimits {
        self.model.joint_limits()
    }

    /// The robot's forward direction as a yaw in the URDF root frame (rad): 0 when the root's
    /// x is forward (REP-103), π for a root whose x points backward (iCub). Found from the
    /// legs (the side the knees flex to, the side the toes point to); the stepping analysis,
    /// the sole dimensions and which foot is the left one all use this frame.
    ///
    /// ```
    /// assert_eq!(footplan_core::robot::Robot::saika3().unwrap().heading(), 0.0);
    /// ```
    pub fn heading(&self) -> f64 {
        self.walk.yaw()
    }

    /// The underlying kinematic tree.
    ///
    /// ```
    /// assert!(footplan_core::robot::Robot::saika3().unwrap().model().dof() == 12);
    /// ```
    pub fn model(&self) -> &KinematicModel {
        &self.model
    }

    /// Movable joints in URDF order: the order of `q`.
    ///
    /// ```
    /// let r = footplan_core::robot::Robot::saika3().unwrap();
    /// assert_eq!(r.joint_names()[3], "l_knee");
    /// ```
    pub fn joint_names(&self) -> &[String] {
        self.model.joint_names()
    }

    /// Link names in URDF order.
    ///
    /// ```
    /// let r = footplan_core::robot::Robot::saika3().unwrap();
    /// assert_eq!(r.link_names()[0], "pelvis");
    /// ```
    pub fn link_names(&self) -> &[String] {
        self.model.link_names()
    }

    /// Total mass (kg).
    ///
    /// ```
    /// assert!(footplan_core::robot::Robot::saika3().unwrap().mass() > 1.0);
    /// ```
    pub fn mass(&self) -> f64 {
        self.model.mass()
    }

    /// Pose of every link in the URDF root frame, in [`Self::link_names`] order.
    ///
    /// ```
    /// let r = footplan_core::robot::Robot::saika3().unwrap();
    /// let t = r.forward_kinematics(&vec![0.0; 12]).unwrap();
    /// assert_eq!(t.len(), r.link_names().len());
    /// ```
    pub fn forward_kinematics(&self, q: &[f64]) -> Result<Vec<Isometry3<f64>>, RobotError> {
        self.model.forward_kinematics(q)
    }

    /// Pose of one link in the URDF root frame.
    ///
    /// ```
    /// let r = footplan_core::robot::Robot::saika3().unwrap();
    /// assert!(r.link_pose("l_foot", &vec![0.0; 12]).unwrap().translation.vector.y > 0.0);
    /// assert!(r.link_pose("nope", &vec![0.0; 12]).is_err());
    /// ```
    pub fn link_pose(&self, link: &str, q: &[f64]) -> Result<Isometry3<f64>, RobotError> {
        let i = self.model.link_index(link).ok_or_else(|| RobotError::UnknownLink(link.to_string()))?;
        Ok(self.model.forward_kinematics(q)?[i])
    }

    /// Centre of gravity in the root frame: `P_COG = Σ m_i T_i P_i / m` (section 4.1.1).
    ///
    /// ```
    /// let r = footplan_core::robot::Robot::saika3().unwrap();
    /// assert!(r.center_of_mass(&vec![0.0; 12]).unwrap().z < 0.5);
    /// ```
    pub fn center_of_mass(&self, q: &[f64]) -> Result<Point3<f64>, RobotError> {
        self.model.center_of_mass(q)
    }

    /// Static ZMP (eq. 1): the COG projected along the root's −z onto the root x-y plane,
    /// i.e. `(x_COG, y_COG)` in the root frame. The pelvis is upright in every posture used
    /// here, so this is the floor projection.
    ///
    /// ```
    /// let r = footplan_core::robot::Robot::saika3().unwrap();
    /// let q = vec![0.0; 12];
    /// let (z, c) = (r.zmp(&q).unwrap(), r.center_of_mass(&q).unwrap());
    /// assert_eq!((z.x, z.y), (c.x, c.y));
    /// ```
    pub fn zmp(&self, q: &[f64]) -> Result<Point2<f64>, RobotError> {
        let c = self.model.center_of_mass(q)?;
        Ok(Point2::new(c.x, c.y))
    }

    /// Sole-centre pose of a foot projected on the root x-y plane (yaw about root z).
    ///
    /// ```
    /// use footplan_core::geometry::Foot;
    /// let r = footplan_core::robot::Robot::saika3().unwrap();
    /// let s = r.sole_pose(Foot::Right, &vec![0.0; 12]).unwrap();
    /// assert!(s.y < 0.0);
    /// ```
    pub fn sole_pose(&self, foot: Foot, q: &[f64]) -> Result<Pose2, RobotError> {
        let t = self.forward_kinematics(q)?;
        let k = foot_index(foot);
        let s = t[self.legs[k].foot_link] * self.soles[k];
        let (_, _, yaw) = s.rotation.euler_angles();
        Ok(Pose2::new(s.translation.vector.x, s.translation.vector.y, yaw))
    }

    /// Support polygon (root x-y plane) of the given feet at `q`: one foot gives its sole,
    /// two the convex hull of both soles.
    ///
    /// ```
    /// use footplan_core::geometry::Foot;
    /// let r = footplan_core::robot::Robot::saika3().unwrap();
    /// let q = vec![0.0; 12];
    /// let poly = r.support_polygon(&q, &[Foot::Left, Foot::Right]).unwrap();
    /// assert!(footplan_core::robot::is_statically_stable(&r.zmp(&q).unwrap(), &poly));
    /// ```
    pub fn support_polygon(&self, q: &[f64], feet: &[Foot]) -> Result<Vec<Point2<f64>>, RobotError> {
        let soles = feet.iter().map(|&f| self.sole_pose(f, q)).collect::<Result<Vec<_>, _>>()?;
        Ok(support_polygon(&soles, self.foot_length, self.foot_width))
    }

    /// True when the ZMP at `q` lies in the support polygon of `feet`.
    ///
    /// ```
    /// use footplan_core::{geometry::Foot, robot::{Posture, Robot}};
    /// let r = Robot::saika3().unwrap();
    /// let q = r.posture_q(Posture::Normal, Foot::Left).unwrap();
    /// assert!(r.is_statically_stable(&q, &[Foot::Left]).unwrap());
    /// assert!(!r.is_statically_stable(&q, &[Foot::Right]).unwrap());
    /// ```
    pub fn is_statically_stable(&self, q: &[f64], feet: &[Foot]) -> Result<bool, RobotError> {
        Ok(is_statically_stable(&self.zmp(q)?, &self.support_polygon(q, feet)?))
    }

    /// Sole length (along the foot).
    ///
    /// ```
    /// assert!(footplan_core::robot::Robot::saika3().unwrap().foot_length() > 0.1);
    /// ```
    pub fn foot_length(&self) -> f64 {
        self.foot_length
    }

    /// Sole width (across the foot).
    ///
    /// ```
    /// assert!(footplan_core::robot::Robot::saika3().unwrap().foot_width() > 0.05);
    /// ```
    pub fn foot_width(&self) -> f64 {
        self.foot_width
    }

    /// Distance between the sole centres in the normal stance.
    ///
    /// ```
    /// let r = footplan_core::robot::Robot::saika3().unwrap();
    /// assert!(r.stance_width() > r.foot_width());
    /// ```
    pub fn stance_width(&self) -> f64 {
        self.stance_width
    }

    /// Height of the ankle (foot link origin) above the sole.
    ///
    /// ```
    /// assert!((footplan_core::robot::Robot::saika3().unwrap().ankle_height() - 0.106).abs() < 1e-9);
    /// ```
    pub fn ankle_height(&self) -> f64 {
        self.ankle_height
    }

    /// True when both legs use the closed-form IK (else damped least squares).
    ///
    /// ```
    /// assert!(footplan_core::robot::Robot::saika3().unwrap().has_closed_form_ik());
    /// ```
    pub fn has_closed_form_ik(&self) -> bool {
        self.legs.iter().all(Leg::is_analytic)
    }

    /// Where the swing foot sits in the normal stance, in the support sole frame:
    /// `(0, ∓stance_width, 0)`.
    ///
    /// ```
    /// use footplan_core::geometry::Foot;
    /// let r = footplan_core::robot::Robot::saika3().unwrap();
    /// assert!(r.swing_home(Foot::Left).y < 0.0 && r.swing_home(Foot::Right).y > 0.0);
    /// ```
    pub fn swing_home(&self, support: Foot) -> Pose2 {
        Pose2::new(0.0, -support.side() * self.stance_width, 0.0)
    }

    /// Pelvis pose in the support sole frame for a posture balanced on `support`.
    ///
    /// ```
    /// use footplan_core::{geometry::Foot, robot::{Posture, Robot}};
    /// let r = Robot::saika3().unwrap();
    /// let hn = r.pelvis_pose(Posture::Normal, Foot::Left).translation.vector.z;
    /// let he = r.pelvis_pose(Posture::Enhanced, Foot::Left).translation.vector.z;
    /// assert!(he < hn);
    /// ```
    pub fn pelvis_pose(&self, posture: Posture, support: Foot) -> Isometry3<f64> {
        self.stances[posture.index()][foot_index(support)].pelvis
    }

    /// Joint vector of a posture balanced on `support` (ZMP at the support sole centre),
    /// swing foot at its normal position [`Self::swing_home`].
    ///
    /// ```
    /// use footplan_core::{geometry::Foot, robot::{Posture, Robot}};
    /// let r = Robot::saika3().unwrap();
    /// let q = r.posture_q(Posture::Normal, Foot::Right).unwrap();
    /// assert_eq!(q.len(), 12);
    /// ```
    pub fn posture_q(&self, posture: Posture, support: Foot) -> Result<Vec<f64>, RobotError> {
        Ok(self.stances[posture.index()][foot_index(support)].q.clone())
    }

    /// Full joint vector placing the swing foot's sole centre at `swing` (support sole frame)
    /// with the leg twist (hip yaw) equal to the foot turn; the support leg and pelvis stay as
    /// the posture puts them. Kinematics only: joint limits are enforced, stability is not
    /// (see [`Self::classify_step`]). Never returns a wrong solution: every answer is checked
    /// by forward kinematics. Errors: [`RobotError::Unreachable`] (out of reach or a joint
    /// limit, naming the joint) and [`RobotError::InvalidArgument`] for a non-finite pose.
    ///
    /// ```
    /// use footplan_core::{geometry::{Foot, Pose2}, robot::{Posture, Robot, RobotError}};
    /// let r = Robot::saika3().unwrap();
    /// assert!(r.leg_ik(Posture::Normal, Foot::Left, Pose2::new(0.1, -0.16, 0.1)).is_ok());
    /// let far = r.leg_ik(Posture::Normal, Foot::Left, Pose2::new(2.0, -0.16, 0.0));
    /// assert!(matches!(far, Err(RobotError::Unreachable { .. })));
    /// ```
    pub fn leg_ik(&self, posture: Posture, support: Foot, swing: Pose2) -> Result<Vec<f64>, RobotError> {
        if !swing.is_finite() {
            return Err(RobotError::InvalidArgument(format!("swing pose {swing:?} is not finite")));
        }
        let ik = self.swing_ik(posture, support, &swing);
        let leg = &self.legs[foot_index(support.other())];
        match ik {
            Ik::Ok(v) => {
                let mut q = self.stances[posture.index()][foot_index(support)].q.clone();
                leg.q_idx.iter().zip(v).for_each(|(&i, a)| q[i] = a);
                Ok(q)
            }
            Ik::Limited(v, j) => {
                let joint = &self.model.joints()[j];
                let k = leg.joint_idx.iter().position(|&x| x == j).unwrap_or(0);
                Err(RobotError::Unreachable {
                    reason: format!(
                        "joint '{}' would need {:.4}, outside [{:.4}, {:.4}]",
                        joint.name, v[k], joint.lower, joint.upper
                    ),
                })
            }
            Ik::None => Err(RobotError::Unreachable {
                reason: format!(
                    "{} foot cannot reach ({:.4}, {:.4}, {:.4})",
                    support.other().name(),
                    swing.x,
                    swing.y,
                    swing.theta
                ),
            }),
        }
    }

    fn swing_ik(&self, posture: Posture, support: Foot, swing: &Pose2) -> Ik {
        let st = &self.stances[posture.index()][foot_index(support)];
        let leg = &self.legs[foot_index(support.other())];
        let target = self.foot_target(&st.pelvis, support.other(), swing);
        let seed = leg.q_idx.map(|i| st.q[i]);
        leg.solve(&self.model, &st.q, &target, &seed)
    }

    /// Classifies a swing-foot placement (support sole frame) for a posture, Fig. 2 legend.
    ///
    /// ```
    /// use footplan_core::{geometry::{Foot, Pose2}, robot::{CellClass, Posture, Robot}};
    /// let r = Robot::saika3().unwrap();
    /// assert_eq!(r.classify_step(Posture::Normal, Foot::Left, r.swing_home(Foot::Left)), CellClass::StableReachable);
    /// assert_eq!(r.classify_step(Posture::Normal, Foot::Left, Pose2::new(0.05, 0.0, 0.0)), CellClass::OnOtherFoot);
    /// ```
    pub fn classify_step(&self, posture: Posture, support: Foot, swing: Pose2) -> CellClass {
        if !swing.is_finite() {
            return CellClass::Unstable;
        }
        let ik = self.swing_ik(posture, support, &swing);
        let leg = &self.legs[foot_index(support.other())];
        let (v, limited) = match ik {
            Ik::Ok(v) => (v, false),
            Ik::Limited(v, _) => (v, true),
            Ik::None => return CellClass::Unstable,
        };
        let st = &self.stances[posture.index()][foot_index(support)];
        let value = |i: usize| {
            leg.q_idx.iter().position(|&k| k == i).map_or_else(|| st.q.get(i).copied().unwrap_or(0.0), |k| v[k])
        };
        let c = st.pelvis * self.model.com_moving(&st.com, value);
        if !is_statically_stable(&Point2::new(c.x, c.y), &self.sole_polygon) {
            return CellClass::Unstable;
        }
        if limited {
            return CellClass::JointLimited;
        }
        let a = sole_corners(&Pose2::new(0.0, 0.0, 0.0), self.foot_length, self.foot_width);
        let b = sole_corners(&swing, self.foot_length, self.foot_width);
        // Crossing: the swing sole centre on the far side of the support foot's centre line.
        let crossed = swing.y * (-support.side()) < 0.0;
        if crossed || convex_overlap(&a, &b, 0.0) {
            return CellClass::OnOtherFoot;
        }
        CellClass::StableReachable
    }

    /// A placement the planner may use: [`CellClass::StableReachable`], not backwards
    /// (x ≥ 0) and not inside the inner semicircle (lateral offset ≥ stance width), each with a
    /// 1e-6 tolerance so boundary placements like the side-by-side stance count. A placement
    /// the reach or stability test rejects is tried once more moved up to 1e-6 m toward the
    /// swing foot's home in each coordinate, so a step at the exact reach limit from a stance a
    /// hair off its line (1e-8 m, a fuzzer's find) is legal, as it is for any controller.
    ///
    /// ```
    /// use footplan_core::{geometry::{Foot, Pose2}, robot::{Posture, Robot}};
    /// let r = Robot::saika3().unwrap();
    /// assert!(r.is_usable_step(Posture::Normal, Foot::Left, r.swing_home(Foot::Left)));
    /// assert!(!r.is_usable_step(Posture::Normal, Foot::Left, Pose2::new(-0.05, -r.stance_width(), 0.0)));
    /// ```
    pub fn is_usable_step(&self, posture: Posture, support: Foot, swing: Pose2) -> bool {
        if !self.forward_and_outside(support, &swing) {
            return false;
        }
        if self.classify_step(posture, support, swing) == CellClass::StableReachable {
            return true;
        }
        // On the boundary counts as usable: a placement within USABLE_TOL of a usable one (a
        // step from a stance 1e-8 m off its walking line, say) is tested again moved by up to
        // that much toward the swing foot's home beside the support foot, in each coordinate.
        let home_y = -support.side() * self.stance_width;
        let toward = |d: f64| d - d.clamp(-USABLE_TOL, USABLE_TOL);
        let pulled = Pose2::new(toward(swing.x), home_y + toward(swing.y - home_y), swing.theta);
        pulled != swing && self.classify_step(posture, support, pulled) == CellClass::StableReachable
    }

    /// [`Self::is_usable_step`] without the second, pulled-in classification: what the walking
    /// parameters are derived from, so the reach limits they state are exact and a plan made at
    /// them keeps the whole tolerance when it is checked.
    pub(crate) fn is_usable_step_strict(&self, posture: Posture, support: Foot, swing: Pose2) -> bool {
        self.forward_and_outside(support, &swing)
            && self.classify_step(posture, support, swing) == CellClass::StableReachable
    }

    /// Not backwards and not in the inner semicircle (the cheap half of the usable test).
    fn forward_and_outside(&self, support: Foot, swing: &Pose2) -> bool {
        swing.is_finite() && swing.x >= -USABLE_TOL && -support.side() * swing.y >= self.stance_width - USABLE_TOL
    }

    /// [`Self::is_usable_step`] for a placement already classified as `class`.
    pub(crate) fn usable_given(&self, class: CellClass, support: Foot, swing: &Pose2) -> bool {
        class == CellClass::StableReachable && self.forward_and_outside(support, swing)
    }

    /// Rasterizes the stepping area (Figs. 2 and 4). See [`SteppingAreaOptions`].
    ///
    /// ```
    /// use footplan_core::robot::{Robot, SteppingAreaOptions};
    /// let r = Robot::saika3().unwrap();
    /// let a = r.stepping_area(&SteppingAreaOptions::default()).unwrap();
    /// assert_eq!(a.xs.len(), 41);
    /// assert!(a.usable_area > 0.0);
    /// ```
    pub fn stepping_area(&self, opts: &SteppingAreaOptions) -> Result<SteppingArea, RobotError> {
        area::stepping_area(self, opts)
    }

    /// Walking parameters derived from the analysis at load time (cached).
    ///
    /// ```
    /// let p = footplan_core::robot::Robot::saika3().unwrap().walking_params().unwrap();
    /// assert!(p.max_step_length > 0.1);
    /// ```
    pub fn walking_params(&self) -> Result<WalkingParams, RobotError> {
        self.params.clone()
    }

    /// Arm span and arm height (lowest arm point above the floor) in the normal double-support
    /// stance; from the arm links' collision boxes, else their centres of mass.
    pub(crate) fn arm_extent(&self) -> Result<(f64, f64, Option<usize>), RobotError> {
        let w = self.stance_width;
        let feet = [(Foot::Left, Pose2::new(0.0, w / 2.0, 0.0)), (Foot::Right, Pose2::new(0.0, -w / 2.0, 0.0))];
        let st = self.balance(Posture::Normal, &feet)?;
        if self.arm_links.is_empty() {
            return Ok((w + self.foot_width, st.pelvis.translation.vector.z, None));
        }
        let t = self.model.fk_unchecked(&st.q);
        let (mut lo_y, mut hi_y, mut lo_z) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY);
        let (mut widest, mut widest_y) = (None, 0.0);
        for &l in &self.arm_links {
            let link = &self.model.links()[l];
            let tw = st.pelvis * t[l];
            let mut pts = Vec::new();
            for (p, s) in &link.shapes {
                // A mesh that cannot be read leaves this link to its centre of mass.
                if let Ok(v) = s.points(&tw, p, &self.src) {
                    pts.extend(v);
                }
            }
            if pts.is_empty() {
                pts.push(tw * link.com);
            }
            for p in pts {
                if p.y.abs() > widest_y || p.y.is_nan() {
                    (widest, widest_y) = (Some(l), p.y.abs());
                }
                lo_y = lo_y.min(p.y);
                hi_y = hi_y.max(p.y);
                lo_z = lo_z.min(p.z);
            }
        }
        Ok((hi_y - lo_y, lo_z, widest))
    }

    /// Leg length: from the first leg joint (the hip) down to the sole, at q = 0.
    ///
    /// ```
    /// let r = footplan_core::robot::Robot::saika3().unwrap();
    /// assert!(r.leg_length() > r.ankle_height());
    /// ```
    pub fn leg_length(&self) -> f64 {
        let leg = &self.legs[0];
        let t0 = self.model.fk_unchecked(&vec![0.0; self.model.dof()]);
        let hip = t0[self.model.joints()[leg.joint_idx[0]].child].translation.vector.z;
        hip - (t0[leg.foot_link] * self.soles[0]).translation.vector.z
    }

    /// Name of a foot link (found from the tree or named by the sidecar).
    ///
    /// ```
    /// use footplan_core::geometry::Foot;
    /// assert_eq!(footplan_core::robot::Robot::saika3().unwrap().foot_link_name(Foot::Left), "l_foot");
    /// ```
    pub fn foot_link_name(&self, f: Foot) -> &str {
        &self.model.links()[self.legs[foot_index(f)].foot_link].name
    }

    /// Leg internals for the bounds checks.
    pub(crate) fn leg(&self, f: Foot) -> &Leg {
        &self.legs[foot_index(f)]
    }

    /// Link index of a foot.
    pub(crate) fn foot_link(&self, f: Foot) -> usize {
        self.legs[foot_index(f)].foot_link
    }

    pub(crate) fn swing_heights(&self) -> SwingHeights {
        self.sidecar.swing_height
    }
}

#[cfg(test)]
mod tests;
