//! Physical bounds on what the analysis derives from a URDF, checked before any planner sees
//! it, so an odd model is refused at load with the joint or link to blame instead of making
//! the planners loop or stall (a twist of 1e-8 rad, an arm a kilometre long).

use super::error::RobotError;
use super::{Robot, WalkingParams};
use crate::geometry::Foot;

/// Smallest usable leg twist: 1 degree. Below it a turn in place needs hundreds of steps.
pub const MIN_TWIST: f64 = std::f64::consts::PI / 180.0;
/// Largest arm span accepted (m): wider than any humanoid; a bound on the type-3 berth.
pub const MAX_ARM_SPAN: f64 = 5.0;
/// Sole dimensions accepted (m).
pub const MIN_SOLE: f64 = 0.01;
/// Largest sole length or width (m).
pub const MAX_SOLE: f64 = 1.0;
/// Left and right soles may differ by this fraction; the smaller is used for both.
const SOLE_MISMATCH: f64 = 0.25;

/// One sole size for both feet: the smaller length and width, refused when the two differ by
/// more than 25 % or either is implausible.
pub(crate) fn common_sole(dims: [(f64, f64); 2], feet: [&str; 2]) -> Result<(f64, f64), RobotError> {
    for (k, (l, w)) in dims.iter().enumerate() {
        for (what, v) in [("length", l), ("width", w)] {
            if !(v.is_finite() && (MIN_SOLE..=MAX_SOLE).contains(v)) {
                return Err(RobotError::Implausible {
                    message: format!(
                        "sole {what} {v:.4} m of foot link '{}' is outside [{MIN_SOLE}, {MAX_SOLE}] m",
                        feet[k]
                    ),
                });
            }
        }
    }
    let ((l0, w0), (l1, w1)) = (dims[0], dims[1]);
    if (l0 - l1).abs() > SOLE_MISMATCH * l0.max(l1) || (w0 - w1).abs() > SOLE_MISMATCH * w0.max(w1) {
        return Err(RobotError::Feet {
            message: format!(
                "left and right soles differ ({l0:.4} x {w0:.4} m on '{}', {l1:.4} x {w1:.4} m on '{}')",
                feet[0], feet[1]
            ),
        });
    }
    Ok((l0.min(l1), w0.min(w1)))
}

/// Checks the derived parameters against physical bounds, naming the joint or link.
pub(crate) fn check(robot: &Robot, p: &WalkingParams, widest_arm: Option<usize>) -> Result<(), RobotError> {
    let model = robot.model();
    let bad = |message: String| Err(RobotError::Implausible { message });
    let leg = robot.leg(Foot::Left);
    let joint = |k: usize| model.joints()[leg.joint_idx[k]].name.as_str();
    // The joint that yaws the foot: the leg joint whose axis is closest to vertical at q = 0.
    let t0 = model.fk_unchecked(&vec![0.0; model.dof()]);
    let yaw_k = (0..6)
        .max_by(|&a, &b| {
            let v = |k: usize| {
                let j = &model.joints()[leg.joint_idx[k]];
                (t0[j.child].rotation * j.axis.into_inner()).z.abs()
            };
            v(a).total_cmp(&v(b))
        })
        .unwrap_or(0);
    if !(p.max_twist.is_finite() && p.max_twist >= MIN_TWIST && p.max_twist <= std::f64::consts::PI) {
        return bad(format!(
            "max twist {:.3e} rad is outside [{MIN_TWIST:.4} (1 degree), π]: check the limits and axis of joint '{}'",
            p.max_twist,
            joint(yaw_k)
        ));
    }
    let foot = model.links()[robot.foot_link(Foot::Left)].name.as_str();
    let leg_length = robot.leg_length();
    if !(p.max_step_length.is_finite() && p.max_step_length > 0.0 && p.max_step_length < leg_length) {
        return bad(format!(
            "max step length {:.4} m must be > 0 and below the leg length {leg_length:.4} m (joint '{}' to foot '{foot}')",
            p.max_step_length,
            joint(0)
        ));
    }
    if !(p.arm_span.is_finite() && p.arm_span <= MAX_ARM_SPAN) {
        let link = widest_arm.map_or("(none)", |l| model.links()[l].name.as_str());
        return bad(format!("arm span {:.4e} m exceeds {MAX_ARM_SPAN} m (widest at link '{link}')", p.arm_span));
    }
    Ok(())
}
