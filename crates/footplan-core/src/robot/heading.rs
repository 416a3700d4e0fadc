//! The robot's own forward direction, found from its legs rather than from the root frame's
//! axes (iCub's root has x pointing backward): the way the knees flex (the ankle swings back
//! when a knee bends, so the knee moves forward) and the way the feet point (the sole reaches
//! further ahead of the ankle than behind it). The walking frame is the root frame turned by
//! a quarter-turn multiple about the root z so its x is that forward direction; left is then
//! its +y. URDF root axes are the body's axes in every convention met (REP-103 or turned), so
//! only which of them is forward is in question; a cue more than 30° off every root axis is
//! no cue.

use nalgebra::{Point3, Quaternion, UnitQuaternion, Vector3};

use super::error::RobotError;
use super::model::KinematicModel;

/// A knee counts when its range on the flexing side is at least this multiple of the other.
const KNEE_RATIO: f64 = 2.0;
/// ... and at least this large (rad).
const KNEE_MIN_FLEX: f64 = 0.3;
/// A foot counts when its sole centre lies this fraction of the sole length off the ankle.
const FOOT_OFFSET: f64 = 0.05;
/// A cue direction must lie within this angle (rad) of a root axis.
const AXIS_TOL: f64 = std::f64::consts::PI / 6.0;

/// The walking frame: `k` quarter-turns about the root z from the root frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub(crate) struct Heading {
    k: u8,
}

impl Heading {
    /// Rotation from the walking frame to the root frame, exact for every quarter-turn.
    pub(crate) fn rotation(self) -> UnitQuaternion<f64> {
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let (w, z) = match self.k {
            0 => (1.0, 0.0),
            1 => (h, h),
            2 => (0.0, 1.0),
            _ => (h, -h),
        };
        UnitQuaternion::new_unchecked(Quaternion::new(w, 0.0, 0.0, z))
    }

    /// The opposite turn: from the root frame to the walking frame (exact, no negative zeros).
    pub(crate) fn inverse(self) -> Heading {
        Heading { k: (4 - self.k) % 4 }
    }

    /// A root-frame vector in the walking frame, exactly (a permutation with signs).
    pub(crate) fn to_walk(self, v: Vector3<f64>) -> Vector3<f64> {
        match self.k {
            0 => v,
            1 => Vector3::new(v.y, -v.x, v.z),
            2 => Vector3::new(-v.x, -v.y, v.z),
            _ => Vector3::new(-v.y, v.x, v.z),
        }
    }

    /// Yaw of the walking frame in the root frame (rad): 0, π/2, π or −π/2.
    pub(crate) fn yaw(self) -> f64 {
        match self.k {
            0 => 0.0,
            1 => std::f64::consts::FRAC_PI_2,
            2 => std::f64::consts::PI,
            _ => -std::f64::consts::FRAC_PI_2,
        }
    }

    /// True when the walking frame turns length into root y (a quarter or three quarters).
    pub(crate) fn swaps_axes(self) -> bool {
        self.k % 2 == 1
    }

    /// "root +x", "root -x", ...: the root axis the robot faces along.
    pub(crate) fn describe(self) -> &'static str {
        ["root +x", "root +y", "root -x", "root -y"][usize::from(self.k)]
    }
}

/// The nearest root axis to a horizontal direction, when it is within [`AXIS_TOL`].
fn snap(x: f64, y: f64) -> Option<Heading> {
    let n = x.hypot(y);
    if n.is_nan() || n <= 1e-9 {
        return None;
    }
    let a = y.atan2(x);
    let q = (a / std::f64::consts::FRAC_PI_2).round();
    if (a - q * std::f64::consts::FRAC_PI_2).abs() > AXIS_TOL {
        return None;
    }
    // q is in -2..=2; -2 and 2 are both "backward".
    Some(Heading { k: q.rem_euclid(4.0) as u8 })
}

/// Where one leg says forward is: by its knee and by its foot.
struct Cues {
    knee: Option<Heading>,
    foot: Option<Heading>,
}

/// One sole as the heading needs it: centre in the root frame and extent along root x and y.
#[derive(Debug, Clone, Copy)]
pub(crate) struct SoleHint {
    pub centre: Point3<f64>,
    pub along_x: f64,
    pub along_y: f64,
}

fn leg_cues(model: &KinematicModel, t0: &[nalgebra::Isometry3<f64>], foot: usize, sole: &SoleHint) -> Cues {
    let movable: Vec<usize> =
        model.chain_to(foot).into_iter().filter(|&j| model.joints()[j].kind.is_movable()).collect();
    if movable.len() != 6 {
        return Cues { knee: None, foot: None };
    }
    let knee_j = &model.joints()[movable[3]];
    let knee_p = t0[knee_j.child].translation.vector;
    let ankle_p = t0[model.joints()[movable[4]].child].translation.vector;
    // The knee flexes toward the side of its range that is clearly the larger.
    let (up, down) = (knee_j.upper.max(0.0), (-knee_j.lower).max(0.0));
    let (big, small, s) = if up >= down { (up, down, 1.0) } else { (down, up, -1.0) };
    let knee = if big.is_finite() && big >= KNEE_MIN_FLEX && big >= KNEE_RATIO * small {
        // Flexing swings the ankle backward: forward is opposite to its velocity.
        let axis = t0[knee_j.child].rotation * knee_j.axis.into_inner();
        let v = axis.cross(&(ankle_p - knee_p)) * s;
        snap(-v.x, -v.y)
    } else {
        None
    };
    // The toes reach further ahead of the ankle than the heel behind it, along the sole's length.
    let o = sole.centre.coords - ankle_p;
    let (along, len, x_axis) =
        if sole.along_x >= sole.along_y { (o.x, sole.along_x, true) } else { (o.y, sole.along_y, false) };
    let foot =
        if along.abs() >= FOOT_OFFSET * len { if x_axis { snap(along, 0.0) } else { snap(0.0, along) } } else { None };
    Cues { knee, foot }
}

/// The walking frame of a biped from its two legs (feet `feet`, soles `soles`): the knees'
/// flexing side and the feet's toe side, checked against each other. Without either cue
/// (knees bending both ways, feet centred under the ankles) the root frame is kept.
pub(crate) fn find_heading(
    model: &KinematicModel,
    feet: [usize; 2],
    soles: [SoleHint; 2],
) -> Result<Heading, RobotError> {
    let t0 = model.fk_unchecked(&vec![0.0; model.dof()]);
    let cues = [leg_cues(model, &t0, feet[0], &soles[0]), leg_cues(model, &t0, feet[1], &soles[1])];
    // A cue counts only when both legs give it and agree.
    let both = |a: Option<Heading>, b: Option<Heading>| match (a, b) {
        (Some(a), Some(b)) if a == b => Some(a),
        _ => None,
    };
    let knee = both(cues[0].knee, cues[1].knee);
    let foot = both(cues[0].foot, cues[1].foot);
    match (knee, foot) {
        (Some(k), Some(f)) if k != f => Err(RobotError::Feet {
            message: format!(
                "cannot tell forward: the knees flex as if forward were {} but the toes point to {} (links '{}', '{}')",
                k.describe(),
                f.describe(),
                model.links()[feet[0]].name,
                model.links()[feet[1]].name
            ),
        }),
        (Some(h), _) | (None, Some(h)) => Ok(h),
        (None, None) => Ok(Heading::default()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quarter_turns_are_exact_and_consistent() {
        let v = Vector3::new(0.3, -0.7, 0.2);
        for k in 0..4 {
            let h = Heading { k };
            let r = h.rotation();
            assert!((r.inverse() * v - h.to_walk(v)).norm() < 1e-15, "k {k}");
            assert!((h.inverse().rotation() * v - h.to_walk(v)).norm() < 1e-15, "k {k}");
            assert!((r * Vector3::x() - Vector3::new(h.yaw().cos(), h.yaw().sin(), 0.0)).norm() < 1e-15);
        }
        assert_eq!(Heading { k: 2 }.to_walk(v), Vector3::new(-0.3, 0.7, 0.2));
    }

    #[test]
    fn snapping_picks_the_nearest_axis_within_30_degrees() {
        assert_eq!(snap(1.0, 0.1), Some(Heading { k: 0 }));
        assert_eq!(snap(-1.0, 0.0), Some(Heading { k: 2 }));
        assert_eq!(snap(-1.0, -1e-9), Some(Heading { k: 2 }));
        assert_eq!(snap(0.0, -2.0), Some(Heading { k: 3 }));
        assert_eq!(snap(1.0, 1.0), None);
        assert_eq!(snap(0.0, 0.0), None);
    }
}
