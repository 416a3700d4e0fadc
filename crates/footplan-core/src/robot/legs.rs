//! Leg chains and their inverse kinematics: closed form when the three hip axes meet in one
//! point and the ankle axes in another (a yaw-roll-pitch / pitch / pitch-roll leg), otherwise
//! damped least squares. Every solution is checked by forward kinematics before it is used.

use nalgebra::{Isometry3, Matrix6, Translation3, UnitQuaternion, Vector3, Vector6};

use super::error::RobotError;
use super::heading::Heading;
use super::model::{JointKind, KinematicModel};
use crate::geometry::Foot;

/// Residual (m, rad) below which an IK solution is accepted.
pub(crate) const IK_TOL: f64 = 1e-9;

/// Geometry of an analytic leg, measured at q = 0 in the walking frame (the root frame turned
/// to face the robot's forward, `heading.rs`).
#[derive(Debug, Clone)]
pub(crate) struct Analytic {
    walk: Heading,
    hip: Vector3<f64>,
    l1: f64,
    l2: f64,
    /// +1/−1 per joint: the sign of its axis along the expected walking-frame axis.
    signs: [f64; 6],
}

/// One 6-DOF leg: joints hip yaw, hip roll, hip pitch, knee pitch, ankle pitch, ankle roll.
#[derive(Debug, Clone)]
pub(crate) struct Leg {
    #[allow(dead_code)]
    pub foot: Foot,
    pub foot_link: usize,
    /// Joint indices (into `model.joints()`) of the whole chain, fixed joints included.
    chain: Vec<usize>,
    /// Indices into q of the six movable joints.
    pub q_idx: [usize; 6],
    /// Indices into `model.joints()` of the six movable joints.
    pub joint_idx: [usize; 6],
    /// Ankle-roll frame to foot-link frame (fixed joints after the ankle), constant.
    ankle_to_foot: Isometry3<f64>,
    pub(crate) analytic: Option<Analytic>,
    /// Hip-to-ankle distance with the leg straight (q = 0) and the segment lengths.
    pub straight_length: f64,
    pub l1: f64,
    pub l2: f64,
}

/// Outcome of an IK query that ignores joint limits, so callers can tell "out of limits"
/// from "out of reach".
#[derive(Debug, Clone)]
pub(crate) enum Ik {
    /// A solution within limits.
    Ok([f64; 6]),
    /// A geometric solution exists but this joint is out of its limits.
    Limited([f64; 6], usize),
    /// No solution at all.
    None,
}

impl Leg {
    pub(crate) fn new(
        model: &KinematicModel,
        foot: Foot,
        foot_link: usize,
        joint_names: Option<&[String]>,
        walk: Heading,
    ) -> Result<Self, RobotError> {
        let fname = foot.name();
        let chain = model.chain_to(foot_link);
        let movable: Vec<usize> = chain.iter().copied().filter(|&j| model.joints()[j].kind.is_movable()).collect();
        if let Some(names) = joint_names {
            let got: Vec<&str> = movable.iter().map(|&j| model.joints()[j].name.as_str()).collect();
            if names.len() != 6 || got != names.iter().map(String::as_str).collect::<Vec<_>>() {
                return Err(RobotError::Leg {
                    foot: fname,
                    message: format!(
                        "sidecar joints [{}] are not the movable joints from the root to the foot [{}]",
                        names.join(", "),
                        got.join(", ")
                    ),
                });
            }
        }
        if movable.len() != 6 {
            return Err(RobotError::Leg {
                foot: fname,
                message: format!("expected 6 movable joints from the root to the foot, found {}", movable.len()),
            });
        }
        for &j in &movable {
            let ji = &model.joints()[j];
            if ji.kind == JointKind::Prismatic {
                return Err(RobotError::Leg {
                    foot: fname,
                    message: format!("joint '{}' is prismatic; leg joints must rotate", ji.name),
                });
            }
        }
        let joint_idx = [movable[0], movable[1], movable[2], movable[3], movable[4], movable[5]];
        let mut q_idx = [0usize; 6];
        for (k, &j) in joint_idx.iter().enumerate() {
            q_idx[k] = model.joints()[j].q_index.unwrap_or(0);
        }
        let q0 = vec![0.0; model.dof()];
        let t0 = model.fk_unchecked(&q0);
        let frame = |j: usize| t0[model.joints()[j].child];
        let ankle = frame(joint_idx[5]);
        let ankle_to_foot = ankle.inverse() * t0[foot_link];
        let hip_p = frame(joint_idx[0]).translation.vector;
        let knee_p = frame(joint_idx[3]).translation.vector;
        let ankle_p = ankle.translation.vector;
        let l1 = (knee_p - hip_p).norm();
        let l2 = (ankle_p - knee_p).norm();
        let straight_length = (ankle_p - hip_p).norm();
        if !(l1 > 1e-6 && l2 > 1e-6) {
            return Err(RobotError::Leg { foot: fname, message: "thigh or shank has zero length".into() });
        }
        let analytic = Self::analytic_geometry(model, &t0, &joint_idx, foot_link, walk);
        Ok(Self { foot, foot_link, chain, q_idx, joint_idx, ankle_to_foot, analytic, straight_length, l1, l2 })
    }

    /// Recognizes the closed-form leg: all joint frames aligned with the walking frame at
    /// q = 0, axes along z, x, y, y, y, x (either sign), the hip axes through one point, the
    /// knee straight below it, the ankle axes through one point straight below the knee.
    fn analytic_geometry(
        model: &KinematicModel,
        t0: &[Isometry3<f64>],
        joint_idx: &[usize; 6],
        foot_link: usize,
        walk: Heading,
    ) -> Option<Analytic> {
        const E: f64 = 1e-9;
        let to_walk = walk.inverse().rotation();
        let expected = [Vector3::z(), Vector3::x(), Vector3::y(), Vector3::y(), Vector3::y(), Vector3::x()];
        let mut signs = [1.0; 6];
        for (k, &j) in joint_idx.iter().enumerate() {
            let ji = &model.joints()[j];
            if (to_walk * t0[ji.child].rotation).angle() > E {
                return None;
            }
            let d = ji.axis.dot(&expected[k]);
            if (d.abs() - 1.0).abs() > E {
                return None;
            }
            signs[k] = d.signum();
        }
        if (to_walk * t0[foot_link].rotation).angle() > E {
            return None;
        }
        let p = |k: usize| walk.to_walk(t0[model.joints()[joint_idx[k]].child].translation.vector);
        let (hip, roll, pitch, knee, ap, ar) = (p(0), p(1), p(2), p(3), p(4), p(5));
        let flat = |a: Vector3<f64>, b: Vector3<f64>| (a.x - b.x).abs() < E && (a.y - b.y).abs() < E;
        if (roll - hip).norm() > E
            || (pitch - hip).norm() > E
            || (ar - ap).norm() > E
            || !flat(knee, hip)
            || !flat(ap, knee)
        {
            return None;
        }
        let l1 = hip.z - knee.z;
        let l2 = knee.z - ap.z;
        if l1 <= 0.0 || l2 <= 0.0 {
            return None;
        }
        Some(Analytic { walk, hip, l1, l2, signs })
    }

    pub(crate) fn is_analytic(&self) -> bool {
        self.analytic.is_some()
    }

    /// Foot-link pose in the root frame for the leg's six joint values (others at `q`).
    pub(crate) fn foot_pose(&self, model: &KinematicModel, q: &[f64], v: &[f64; 6]) -> Isometry3<f64> {
        let mut t = Isometry3::identity();
        for &ji in &self.chain {
            let j = &model.joints()[ji];
            let val = match self.joint_idx.iter().position(|&x| x == ji) {
                Some(k) => v[k],
                None => j.q_index.map_or(0.0, |i| q[i]),
            };
            t *= j.transform(val);
        }
        t
    }

    /// IK for the foot-link pose `target` in the root frame. `seed` starts the numeric solver.
    pub(crate) fn solve(&self, model: &KinematicModel, q: &[f64], target: &Isometry3<f64>, seed: &[f64; 6]) -> Ik {
        let ok = |v: &[f64; 6]| residual(&self.foot_pose(model, q, v), target) < IK_TOL;
        let sol = match &self.analytic {
            // The closed form is complete for this leg shape: no solution means none exists.
            Some(a) => match self.closed_form(a, target) {
                Some(v) if ok(&v) => Some(v),
                // Round-off trouble near a singularity: polish numerically from there.
                Some(v) => self.dls(model, q, target, &v),
                None => None,
            },
            None => self.dls(model, q, target, seed),
        };
        let Some(v) = sol else { return Ik::None };
        if !ok(&v) {
            return Ik::None;
        }
        for k in 0..6 {
            let j = &model.joints()[self.joint_idx[k]];
            if !j.within_limits(v[k], 1e-12) {
                return Ik::Limited(v, self.joint_idx[k]);
            }
        }
        Ik::Ok(v)
    }

    pub(crate) fn closed_form(&self, a: &Analytic, target: &Isometry3<f64>) -> Option<[f64; 6]> {
        // In the walking frame, where the leg's axes are z, x, y, y, y, x.
        let ankle = a.walk.inverse().rotation() * (target * self.ankle_to_foot.inverse());
        // The foot must be flat: its rotation a pure yaw, which the hip yaw alone supplies.
        let (roll, pitch, yaw) = ankle.rotation.euler_angles();
        if roll.abs() > 1e-12 || pitch.abs() > 1e-12 {
            return None;
        }
        let r = UnitQuaternion::from_euler_angles(0.0, 0.0, -yaw) * (ankle.translation.vector - a.hip);
        let d2 = r.norm_squared();
        let c4 = (d2 - a.l1 * a.l1 - a.l2 * a.l2) / (2.0 * a.l1 * a.l2);
        if !(-1.0 - 1e-12..=1.0 + 1e-12).contains(&c4) {
            return None;
        }
        let q4 = c4.clamp(-1.0, 1.0).acos();
        let q2 = r.y.atan2(-r.z);
        let pz = -(r.y * r.y + r.z * r.z).sqrt();
        let psi_t = (-r.x).atan2(-pz);
        let psi_leg = (a.l2 * q4.sin()).atan2(a.l1 + a.l2 * q4.cos());
        let q3 = psi_t - psi_leg;
        let q5 = -(q3 + q4);
        let q6 = -q2;
        let raw = [yaw, q2, q3, q4, q5, q6];
        let mut v = [0.0; 6];
        for k in 0..6 {
            v[k] = raw[k] * a.signs[k];
        }
        Some(v)
    }

    /// Foot-link pose for the leg's joint values `v` (others at `q`), and its geometric
    /// Jacobian: column k is the foot's linear and angular velocity in the root frame per unit
    /// rate of leg joint k (`a × (p − o)` and `a` for a revolute joint on axis `a` through `o`,
    /// `a` and 0 for a prismatic one). One pass down the chain, where a finite-difference
    /// Jacobian would take seven.
    pub(crate) fn foot_pose_and_jacobian(
        &self,
        model: &KinematicModel,
        q: &[f64],
        v: &[f64; 6],
    ) -> (Isometry3<f64>, Matrix6<f64>) {
        let mut t = Isometry3::identity();
        let mut axes = [(Vector3::zeros(), Vector3::zeros(), JointKind::Fixed); 6];
        for &ji in &self.chain {
            let j = &model.joints()[ji];
            match self.joint_idx.iter().position(|&x| x == ji) {
                Some(k) => {
                    let frame = t * j.origin;
                    axes[k] = (frame.rotation * j.axis.into_inner(), frame.translation.vector, j.kind);
                    t *= j.transform(v[k]);
                }
                None => t *= j.transform(j.q_index.map_or(0.0, |i| q[i])),
            }
        }
        let p = t.translation.vector;
        let mut jac = Matrix6::zeros();
        for (k, (a, o, kind)) in axes.iter().enumerate() {
            let col = match kind {
                JointKind::Revolute | JointKind::Continuous => {
                    let lin = a.cross(&(p - o));
                    Vector6::new(lin.x, lin.y, lin.z, a.x, a.y, a.z)
                }
                JointKind::Prismatic => Vector6::new(a.x, a.y, a.z, 0.0, 0.0, 0.0),
                JointKind::Fixed => Vector6::zeros(),
            };
            jac.set_column(k, &col);
        }
        (t, jac)
    }

    /// Damped least squares on the 6-D pose error with the geometric Jacobian.
    pub(crate) fn dls(
        &self,
        model: &KinematicModel,
        q: &[f64],
        target: &Isometry3<f64>,
        seed: &[f64; 6],
    ) -> Option<[f64; 6]> {
        let mut v = *seed;
        let lambda2 = 1e-6;
        for _ in 0..200 {
            let (cur, jac) = self.foot_pose_and_jacobian(model, q, &v);
            let e = pose_error(&cur, target);
            if e.norm() < IK_TOL * 0.1 {
                return Some(v);
            }
            let jjt = jac * jac.transpose() + Matrix6::identity() * lambda2;
            let step = jac.transpose() * jjt.try_inverse()? * e;
            if !step.iter().all(|s| s.is_finite()) {
                return None;
            }
            for k in 0..6 {
                v[k] += step[k].clamp(-0.3, 0.3);
            }
        }
        let cur = self.foot_pose(model, q, &v);
        (residual(&cur, target) < IK_TOL).then_some(v)
    }
}

/// Position error and rotation-vector error from `cur` to `target`.
fn pose_error(cur: &Isometry3<f64>, target: &Isometry3<f64>) -> Vector6<f64> {
    let dp = target.translation.vector - cur.translation.vector;
    let dr = (target.rotation * cur.rotation.inverse()).scaled_axis();
    Vector6::new(dp.x, dp.y, dp.z, dr.x, dr.y, dr.z)
}

/// Largest of position error (m) and rotation error (rad).
pub(crate) fn residual(a: &Isometry3<f64>, b: &Isometry3<f64>) -> f64 {
    let dp = (a.translation.vector - b.translation.vector).norm();
    let dr = a.rotation.angle_to(&b.rotation);
    dp.max(dr)
}

/// A root-frame pose from position and yaw.
pub(crate) fn iso(x: f64, y: f64, z: f64, yaw: f64) -> Isometry3<f64> {
    Isometry3::from_parts(Translation3::new(x, y, z), UnitQuaternion::from_euler_angles(0.0, 0.0, yaw))
}
