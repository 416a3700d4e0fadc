//! Whole-body leg angles per sample: the pelvis upright, its yaw the mean of the soles' (less the
//! robot's heading, so its forward runs along them), its position chosen so the whole-body CoM
//! (from the URDF masses) is the pattern's CoM, and each leg's six joints from damped least
//! squares on the exact pose error (analytic Jacobian).
//!
//! Only the robot's public kinematics are used (its leg IK solves a floor-level swing foot for
//! a fixed posture pelvis, not an arbitrary pelvis and a lifted sole): the leg chains are found
//! from which joints move each sole, and every answer is checked by forward kinematics.

use nalgebra::{Isometry3, Matrix6, Translation3, UnitQuaternion, Vector3, Vector6};

use super::pattern::WalkPattern;
use super::{Result, WalkingError};
use crate::geometry::Foot;
use crate::robot::{JointKind, Posture, Robot};

/// Position (m) and rotation (rad) residual below which a leg pose counts as reached.
pub const LEG_TOL: f64 = 1e-9;

#[derive(Debug, Clone)]
struct LegChain {
    foot: Foot,
    foot_link: usize,
    /// Joint indices (into the model's joints) from the root to the foot link.
    chain: Vec<usize>,
    /// For each chain entry, its index among the six movable leg joints, if movable.
    slot: Vec<Option<usize>>,
    /// q indices of the six movable joints, root first.
    q_idx: [usize; 6],
    /// Joint indices of the six movable joints.
    joint_idx: [usize; 6],
    /// Sole-centre frame in the foot link's frame.
    sole_in_foot: Isometry3<f64>,
}

/// The solver: the robot and its two leg chains.
///
/// ```
/// let robot = footplan_core::robot::Robot::saika3().unwrap();
/// let wb = footplan_core::walking::WholeBody::new(&robot).unwrap();
/// assert_eq!(wb.leg_joints(footplan_core::geometry::Foot::Left).len(), 6);
/// ```
#[derive(Debug, Clone)]
pub struct WholeBody<'a> {
    robot: &'a Robot,
    legs: [LegChain; 2],
    rest: Vec<f64>,
}

/// Joint angles per sample, with the pelvis pose they were solved for.
///
/// ```
/// let m = footplan_core::walking::WholeBodyMotion::default();
/// assert!(m.q.is_empty());
/// ```
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct WholeBodyMotion {
    /// Sample times, seconds.
    pub t: Vec<f64>,
    /// Movable joint names, the order of each `q` row.
    pub joint_names: Vec<String>,
    /// Joint vector per sample.
    pub q: Vec<Vec<f64>>,
    /// Pelvis `[x, y, z, yaw]` in the floor frame per sample.
    pub pelvis: Vec<[f64; 4]>,
    /// Largest sole pose residual by forward kinematics (m or rad).
    pub max_sole_residual: f64,
    /// Largest distance between the whole-body CoM and the pattern's CoM, metres.
    pub max_com_residual: f64,
}

fn iso(x: f64, y: f64, z: f64, yaw: f64) -> Isometry3<f64> {
    Isometry3::from_parts(Translation3::new(x, y, z), UnitQuaternion::from_euler_angles(0.0, 0.0, yaw))
}

fn residual(a: &Isometry3<f64>, b: &Isometry3<f64>) -> f64 {
    (a.translation.vector - b.translation.vector).norm().max(a.rotation.angle_to(&b.rotation))
}

fn idx(f: Foot) -> usize {
    super::timing::idx(f)
}

impl<'a> WholeBody<'a> {
    /// Finds both legs: the movable joints whose motion moves each sole (there must be six,
    /// revolute), and the foot link they end in. Errors when a leg is not a 6-joint chain.
    ///
    /// ```
    /// let robot = footplan_core::robot::Robot::saika3().unwrap();
    /// assert!(footplan_core::walking::WholeBody::new(&robot).is_ok());
    /// ```
    pub fn new(robot: &'a Robot) -> Result<WholeBody<'a>> {
        let model = robot.model();
        let rest = robot.posture_q(Posture::Normal, Foot::Left)?;
        let zeros = vec![0.0; model.dof()];
        let t0 = robot.forward_kinematics(&zeros)?;
        let mut legs = Vec::with_capacity(2);
        for foot in [Foot::Left, Foot::Right] {
            let bad = |m: String| WalkingError::Robot(crate::robot::RobotError::Analysis(m));
            let base = robot.sole_pose(foot, &rest)?;
            let mut moving = Vec::new();
            for i in 0..model.dof() {
                let mut q = rest.clone();
                q[i] += 1e-3;
                let s = robot.sole_pose(foot, &q)?;
                if (s.x - base.x).abs() + (s.y - base.y).abs() + (s.theta - base.theta).abs() > 1e-9 {
                    moving.push(i);
                }
            }
            // The foot link: the shortest chain whose movable joints are exactly those.
            let foot_link = (0..model.links().len())
                .filter(|&l| {
                    let mut qs: Vec<usize> =
                        model.chain_to(l).iter().filter_map(|&j| model.joints()[j].q_index).collect();
                    qs.sort_unstable();
                    qs == moving
                })
                .min_by_key(|&l| model.chain_to(l).len())
                .ok_or_else(|| bad(format!("no link ends the {} leg's joint chain", foot.name())))?;
            let chain = model.chain_to(foot_link);
            let mov: Vec<usize> = chain.iter().copied().filter(|&j| model.joints()[j].q_index.is_some()).collect();
            if mov.len() != 6 || mov.iter().any(|&j| model.joints()[j].kind == JointKind::Prismatic) {
                return Err(bad(format!("the {} leg must have six revolute joints, found {}", foot.name(), mov.len())));
            }
            let joint_idx = [mov[0], mov[1], mov[2], mov[3], mov[4], mov[5]];
            let q_idx = joint_idx.map(|j| model.joints()[j].q_index.unwrap_or(0));
            let slot = chain.iter().map(|j| joint_idx.iter().position(|x| x == j)).collect();
            let s0 = robot.sole_pose(foot, &zeros)?;
            let fz = t0[foot_link].translation.vector.z;
            let sole_world = iso(s0.x, s0.y, fz - robot.ankle_height(), s0.theta);
            let sole_in_foot = t0[foot_link].inverse() * sole_world;
            legs.push(LegChain { foot, foot_link, chain, slot, q_idx, joint_idx, sole_in_foot });
        }
        let right = legs.pop().ok_or_else(|| WalkingError::Plan("internal: no right leg".into()))?;
        let left = legs.pop().ok_or_else(|| WalkingError::Plan("internal: no left leg".into()))?;
        Ok(WholeBody { robot, legs: [left, right], rest })
    }

    /// Names of the six joints of a leg, hip first.
    ///
    /// ```
    /// let robot = footplan_core::robot::Robot::saika3().unwrap();
    /// let wb = footplan_core::walking::WholeBody::new(&robot).unwrap();
    /// assert_eq!(wb.leg_joints(footplan_core::geometry::Foot::Right)[3], "r_knee");
    /// ```
    pub fn leg_joints(&self, foot: Foot) -> Vec<String> {
        let m = self.robot.model();
        self.legs[idx(foot)].joint_idx.iter().map(|&j| m.joints()[j].name.clone()).collect()
    }

    /// The sole pose of `foot` in the floor frame for the pelvis `[x, y, z, yaw]` and `q`,
    /// by the robot's forward kinematics.
    ///
    /// ```
    /// use footplan_core::{geometry::Foot, robot::{Posture, Robot}, walking::WholeBody};
    /// let robot = Robot::saika3().unwrap();
    /// let wb = WholeBody::new(&robot).unwrap();
    /// let q = robot.posture_q(Posture::Normal, Foot::Left).unwrap();
    /// let z = robot.pelvis_pose(Posture::Normal, Foot::Left).translation.vector.z;
    /// let s = wb.sole_world(Foot::Left, [0.0, 0.0, z, 0.0], &q).unwrap();
    /// assert!(s.translation.vector.z.abs() < 1e-9);
    /// ```
    pub fn sole_world(&self, foot: Foot, pelvis: [f64; 4], q: &[f64]) -> Result<Isometry3<f64>> {
        let leg = &self.legs[idx(foot)];
        let t = self.robot.forward_kinematics(q)?;
        Ok(iso(pelvis[0], pelvis[1], pelvis[2], pelvis[3]) * t[leg.foot_link] * leg.sole_in_foot)
    }

    /// Solves every sample of `walk`. Errors: [`WalkingError::Unreachable`] at the first
    /// sample where a sole is out of reach or a joint would leave its limits.
    ///
    /// ```
    /// use footplan_core::walking::{WalkOptions, WalkPattern, WholeBody};
    /// let robot = footplan_core::robot::Robot::saika3().unwrap();
    /// let plan = footplan_core::walking::timing::example_plan();
    /// let scene = footplan_core::scene::Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":0.45,"y":0},"obstacles":[]}"#).unwrap();
    /// let walk = WalkPattern::generate(&plan, &scene, &WalkOptions::for_robot(&robot).unwrap()).unwrap();
    /// let m = WholeBody::new(&robot).unwrap().solve(&walk).unwrap();
    /// assert_eq!(m.q.len(), walk.t.len());
    /// assert!(m.max_sole_residual < 1e-6);
    /// ```
    pub fn solve(&self, walk: &WalkPattern) -> Result<WholeBodyMotion> {
        let n = walk.t.len();
        let mut out = WholeBodyMotion {
            t: walk.t.clone(),
            joint_names: self.robot.joint_names().to_vec(),
            q: Vec::with_capacity(n),
            pelvis: Vec::with_capacity(n),
            ..Default::default()
        };
        let mut q = self.rest.clone();
        let mut c_rel = self.robot.center_of_mass(&q)?.coords;
        for k in 0..n {
            let soles = [walk.left[k], walk.right[k]];
            // The root faces the robot's forward (`Robot::heading`: π for iCub), the soles along it.
            let yaw = (soles[0][3].sin() + soles[1][3].sin()).atan2(soles[0][3].cos() + soles[1][3].cos())
                - self.robot.heading();
            let rot = UnitQuaternion::from_euler_angles(0.0, 0.0, yaw);
            let com = Vector3::from(walk.com[k]);
            let mut p = com - rot * c_rel;
            // Fixed point: the legs move the CoM relative to the pelvis; a few rounds settle it.
            for _ in 0..20 {
                let pelvis = Isometry3::from_parts(Translation3::from(p), rot);
                for (leg, s) in self.legs.iter().zip(soles) {
                    let target = pelvis.inverse() * iso(s[0], s[1], s[2], s[3]) * leg.sole_in_foot.inverse();
                    self.leg_ik(leg, &mut q, &target).map_err(|reason| WalkingError::Unreachable {
                        t: walk.t[k],
                        foot: leg.foot.name(),
                        reason,
                    })?;
                }
                c_rel = self.robot.center_of_mass(&q)?.coords;
                let next = com - rot * c_rel;
                let moved = (next - p).norm();
                p = next;
                if moved < 1e-10 {
                    break;
                }
            }
            let pelvis = [p.x, p.y, p.z, yaw];
            // Solve once more at the final pelvis, then verify by forward kinematics.
            let piso = iso(p.x, p.y, p.z, yaw);
            for (leg, s) in self.legs.iter().zip(soles) {
                let target = piso.inverse() * iso(s[0], s[1], s[2], s[3]) * leg.sole_in_foot.inverse();
                self.leg_ik(leg, &mut q, &target).map_err(|reason| WalkingError::Unreachable {
                    t: walk.t[k],
                    foot: leg.foot.name(),
                    reason,
                })?;
            }
            for (f, s) in [Foot::Left, Foot::Right].into_iter().zip(soles) {
                let got = self.sole_world(f, pelvis, &q)?;
                out.max_sole_residual = out.max_sole_residual.max(residual(&got, &iso(s[0], s[1], s[2], s[3])));
            }
            let c = piso * nalgebra::Point3::from(self.robot.center_of_mass(&q)?.coords);
            out.max_com_residual = out.max_com_residual.max((c.coords - com).norm());
            out.q.push(q.clone());
            out.pelvis.push(pelvis);
        }
        Ok(out)
    }

    /// Damped least squares from the current `q` to the foot-link pose `target` (root frame);
    /// then the joint limits. `Err` says why, naming the joint.
    fn leg_ik(&self, leg: &LegChain, q: &mut [f64], target: &Isometry3<f64>) -> std::result::Result<(), String> {
        let joints = self.robot.model().joints();
        let mut best = f64::INFINITY;
        for _ in 0..100 {
            // Chain frames: each movable joint's axis and origin in the root frame.
            let mut t = Isometry3::identity();
            let mut axes = [(Vector3::zeros(), Vector3::zeros()); 6];
            for (&ji, slot) in leg.chain.iter().zip(&leg.slot) {
                let j = &joints[ji];
                let v = j.q_index.map_or(0.0, |i| q[i]);
                t *= j.transform(v);
                if let Some(s) = slot {
                    axes[*s] = (t.rotation * j.axis.into_inner(), t.translation.vector);
                }
            }
            let dp = target.translation.vector - t.translation.vector;
            let dr = (target.rotation * t.rotation.inverse()).scaled_axis();
            let err = Vector6::new(dp.x, dp.y, dp.z, dr.x, dr.y, dr.z);
            best = dp.norm().max(dr.norm());
            if best < LEG_TOL {
                break;
            }
            let mut jac = Matrix6::zeros();
            for (c, (a, o)) in axes.iter().enumerate() {
                let lin = a.cross(&(t.translation.vector - o));
                jac.set_column(c, &Vector6::new(lin.x, lin.y, lin.z, a.x, a.y, a.z));
            }
            let jt = jac.transpose();
            let Some(step) = (jt * jac + Matrix6::identity() * 1e-10).lu().solve(&(jt * err)) else {
                return Err("singular leg Jacobian".into());
            };
            for (s, &i) in leg.q_idx.iter().enumerate() {
                q[i] += step[s].clamp(-0.2, 0.2);
            }
        }
        if best >= LEG_TOL {
            return Err(format!("sole out of reach (pose residual {best:.2e} after 100 iterations)"));
        }
        for (&ji, &qi) in leg.joint_idx.iter().zip(&leg.q_idx) {
            let j = &joints[ji];
            if !j.within_limits(q[qi], 1e-9) {
                return Err(format!(
                    "joint '{}' would need {:.4} rad, outside [{:.4}, {:.4}]",
                    j.name, q[qi], j.lower, j.upper
                ));
            }
        }
        Ok(())
    }
}
