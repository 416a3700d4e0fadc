//! What a planner needs of a robot: the [`StepModel`] trait, with the parametric stand-in
//! ([`WalkingParams`]) and the real robot ([`RobotStepModel`]).

use crate::geometry::{Foot, Pose2};
use crate::robot::WalkingParams;

/// What a planner needs of a robot: its walking parameters and a test of whether a swing-foot
/// placement lies in the usable stepping area. Implemented by [`crate::robot::Robot`] (the
/// real kinematic and stability analysis) and by [`WalkingParams`] (a parametric stand-in).
///
/// ```
/// use footplan_core::planner::StepModel;
/// use footplan_core::geometry::{Foot, Pose2};
/// let p = footplan_core::robot::WalkingParams::example();
/// assert!(p.is_usable_step(false, Foot::Left, &Pose2::new(0.1, -p.stance_width, 0.0)));
/// assert!(!p.is_usable_step(false, Foot::Left, &Pose2::new(-0.1, -p.stance_width, 0.0)));
/// ```
pub trait StepModel: Sync {
    /// Walking parameters derived from the model.
    fn params(&self) -> &WalkingParams;
    /// True when the swing sole may land at `swing` (its pose in the `support` sole's frame),
    /// in the enhanced posture if `enhanced`, else the normal one.
    fn is_usable_step(&self, enhanced: bool, support: Foot, swing: &Pose2) -> bool;
}

impl StepModel for WalkingParams {
    fn params(&self) -> &WalkingParams {
        self
    }

    /// Forward and outward of the normal placement, within the reach disc of the posture,
    /// twist at most `max_twist`.
    fn is_usable_step(&self, enhanced: bool, support: Foot, swing: &Pose2) -> bool {
        let tol = 1e-6;
        let outward = -support.side() * swing.y - self.stance_width;
        let reach = if enhanced { self.enhanced_reach } else { self.max_step_length };
        swing.x >= -tol
            && outward >= -tol
            && swing.theta.abs() <= self.max_twist + tol
            && (swing.x * swing.x + outward * outward).sqrt() <= reach + tol
    }
}

/// A robot as a [`StepModel`]: its derived walking parameters and its exact stepping-area
/// test (inverse kinematics, joint limits, static stability). What [`crate::planner::plan`] plans with, and
/// what to hand [`crate::planner::check_plan`] to verify a plan against the robot.
///
/// ```
/// use footplan_core::planner::{RobotStepModel, StepModel};
/// use footplan_core::geometry::{Foot, Pose2};
/// let robot = footplan_core::robot::Robot::saika3().unwrap();
/// let model = RobotStepModel::new(&robot).unwrap();
/// let w = model.params().stance_width;
/// assert!(model.is_usable_step(false, Foot::Left, &Pose2::new(0.1, -w, 0.0)));
/// ```
#[derive(Debug, Clone, Copy)]
pub struct RobotStepModel<'a> {
    robot: &'a crate::robot::Robot,
    params: WalkingParams,
}

impl<'a> RobotStepModel<'a> {
    /// Wraps `robot`; fails when its analysis did not yield walking parameters.
    ///
    /// ```
    /// let robot = footplan_core::robot::Robot::saika3().unwrap();
    /// assert!(footplan_core::planner::RobotStepModel::new(&robot).is_ok());
    /// ```
    pub fn new(robot: &'a crate::robot::Robot) -> crate::Result<Self> {
        Ok(Self { robot, params: robot.walking_params()? })
    }
}

impl StepModel for RobotStepModel<'_> {
    fn params(&self) -> &WalkingParams {
        &self.params
    }

    fn is_usable_step(&self, enhanced: bool, support: Foot, swing: &Pose2) -> bool {
        let posture = if enhanced { crate::robot::Posture::Enhanced } else { crate::robot::Posture::Normal };
        self.robot.is_usable_step(posture, support, *swing)
    }
}

/// A plan's memo of stepping-area answers: the same placement is asked again by the tree's
/// later passes, the guided legs and the final check, and the exact test (inverse kinematics,
/// the centre of gravity) costs thousands of times a lookup. Keys are the exact bits of the
/// query, so every answer is the wrapped model's own; the memo stops growing at `CAP` entries.
pub(crate) struct Memoized<'a> {
    inner: &'a dyn StepModel,
    memo: std::sync::Mutex<std::collections::HashMap<[u64; 4], bool, std::hash::BuildHasherDefault<BitsHasher>>>,
}

impl<'a> Memoized<'a> {
    const CAP: usize = 1 << 16;

    pub(crate) fn new(inner: &'a dyn StepModel) -> Self {
        Memoized { inner, memo: std::sync::Mutex::new(Default::default()) }
    }
}

impl StepModel for Memoized<'_> {
    fn params(&self) -> &WalkingParams {
        self.inner.params()
    }

    fn is_usable_step(&self, enhanced: bool, support: Foot, swing: &Pose2) -> bool {
        let flags = u64::from(enhanced) | (u64::from(support == Foot::Left) << 1);
        let key = [swing.x.to_bits(), swing.y.to_bits(), swing.theta.to_bits(), flags];
        if let Ok(memo) = self.memo.lock()
            && let Some(&v) = memo.get(&key)
        {
            return v;
        }
        let v = self.inner.is_usable_step(enhanced, support, swing);
        if let Ok(mut memo) = self.memo.lock()
            && memo.len() < Self::CAP
        {
            memo.insert(key, v);
        }
        v
    }
}

/// One multiply-xorshift round per word: the keys are float bits, already well spread.
#[derive(Default)]
pub(crate) struct BitsHasher(u64);

impl std::hash::Hasher for BitsHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    /// Word by word: an array of float bits hashes as one slice of its bytes.
    fn write(&mut self, bytes: &[u8]) {
        let mut words = bytes.chunks_exact(8);
        for w in &mut words {
            let mut b = [0u8; 8];
            b.copy_from_slice(w);
            self.write_u64(u64::from_le_bytes(b));
        }
        for b in words.remainder() {
            self.write_u64(u64::from(*b));
        }
    }
    fn write_u64(&mut self, v: u64) {
        let x = (self.0 ^ v).wrapping_mul(0x9e37_79b9_7f4a_7c15);
        self.0 = x ^ (x >> 29);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::{AtomicUsize, Ordering};

    /// The parametric model, counting the questions that reach it.
    struct Counting(WalkingParams, AtomicUsize);

    impl StepModel for Counting {
        fn params(&self) -> &WalkingParams {
            &self.0
        }
        fn is_usable_step(&self, enhanced: bool, support: Foot, swing: &Pose2) -> bool {
            self.1.fetch_add(1, Ordering::Relaxed);
            self.0.is_usable_step(enhanced, support, swing)
        }
    }

    #[test]
    fn the_memo_answers_as_the_model_and_asks_each_question_once() {
        let p = WalkingParams::example();
        let inner = Counting(p, AtomicUsize::new(0));
        let memo = Memoized::new(&inner);
        let mut asked = 0;
        let mut usable = 0;
        for round in 0..2 {
            for i in 0..40 {
                let swing = Pose2::new(0.01 * i as f64 - 0.05, -p.stance_width - 0.004 * i as f64, 0.02 * i as f64);
                for enhanced in [false, true] {
                    for support in [Foot::Left, Foot::Right] {
                        let want = p.is_usable_step(enhanced, support, &swing);
                        assert_eq!(memo.is_usable_step(enhanced, support, &swing), want);
                        usable += usize::from(want);
                        asked += usize::from(round == 0);
                    }
                }
            }
        }
        // The second round is answered from the memo; the flags keep the four questions apart.
        assert_eq!(inner.1.load(Ordering::Relaxed), asked);
        assert!(usable > 0 && usable < 2 * asked, "{usable} of {}", 2 * asked);
        // A non-finite pose is answered (and never usable) like any other.
        assert!(!memo.is_usable_step(false, Foot::Left, &Pose2::new(f64::NAN, 0.0, 0.0)));
    }
}
