//! Step timing: the plan's footsteps as alternating double- and single-support phases, every
//! swing with its lift-off and touch-down times.

use serde::{Deserialize, Serialize};

use super::{Result, WalkingError, positive};
use crate::geometry::{Foot, Pose2};
use crate::planner::{Plan, StepKind};

/// Phase durations. `Default` suits a 0.17 m step of a robot with a CoM about 0.45 m high
/// (Saika-3): 0.7 s on one foot, 0.2 s on both; enhanced (step-over) steps take twice as long.
///
/// ```
/// let o = footplan_core::walking::TimingOptions::default();
/// assert!(o.validate().is_ok());
/// assert!(o.single_support_for(footplan_core::planner::StepKind::Enhanced) > o.single_support);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TimingOptions {
    /// Single-support (swing) duration of a normal step, seconds.
    pub single_support: f64,
    /// Double-support (weight transfer) duration before a normal step, seconds.
    pub double_support: f64,
    /// Both durations are multiplied by this for enhanced steps (lowered hip, high swing).
    pub enhanced_factor: f64,
    /// Standing on both feet before the first step, seconds (the ZMP holds still for the first
    /// half, then moves onto the first support foot).
    pub initial_double_support: f64,
    /// Standing on both feet after the last step while the CoM settles, seconds.
    pub final_double_support: f64,
}

impl Default for TimingOptions {
    fn default() -> Self {
        Self {
            single_support: 0.7,
            double_support: 0.2,
            enhanced_factor: 2.0,
            initial_double_support: 1.6,
            final_double_support: 1.2,
        }
    }
}

impl TimingOptions {
    /// Checks every duration is positive and finite (at most 60 s) and the factor ≥ 1.
    ///
    /// ```
    /// let mut o = footplan_core::walking::TimingOptions::default();
    /// o.double_support = -1.0;
    /// assert!(o.validate().unwrap_err().to_string().contains("double_support"));
    /// ```
    pub fn validate(&self) -> Result<()> {
        for (name, v) in [
            ("single_support", self.single_support),
            ("double_support", self.double_support),
            ("initial_double_support", self.initial_double_support),
            ("final_double_support", self.final_double_support),
        ] {
            if !(positive(v) && v <= 60.0) {
                return Err(WalkingError::Option(format!("{name} must be within (0, 60] s, got {v}")));
            }
        }
        if !(self.enhanced_factor.is_finite() && (1.0..=10.0).contains(&self.enhanced_factor)) {
            return Err(WalkingError::Option(format!(
                "enhanced_factor must be within [1, 10], got {}",
                self.enhanced_factor
            )));
        }
        Ok(())
    }

    /// Single-support duration of a step of `kind`.
    ///
    /// ```
    /// use footplan_core::{planner::StepKind, walking::TimingOptions};
    /// assert_eq!(TimingOptions::default().single_support_for(StepKind::Straight), 0.7);
    /// ```
    pub fn single_support_for(&self, kind: StepKind) -> f64 {
        self.single_support * if kind == StepKind::Enhanced { self.enhanced_factor } else { 1.0 }
    }

    /// Double-support duration before a step of `kind`.
    ///
    /// ```
    /// use footplan_core::{planner::StepKind, walking::TimingOptions};
    /// assert_eq!(TimingOptions::default().double_support_for(StepKind::Enhanced), 0.4);
    /// ```
    pub fn double_support_for(&self, kind: StepKind) -> f64 {
        self.double_support * if kind == StepKind::Enhanced { self.enhanced_factor } else { 1.0 }
    }
}

/// One swing of the plan, timed.
///
/// ```
/// # use footplan_core::walking::TimedPlan;
/// # let plan = footplan_core::walking::timing::example_plan();
/// let t = TimedPlan::from_plan(&plan, &Default::default()).unwrap();
/// assert!(t.steps.iter().all(|s| s.touch_down > s.lift_off));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TimedStep {
    /// Index of the footstep in the plan's `footsteps`.
    pub index: usize,
    /// The swinging foot.
    pub foot: Foot,
    /// Where the sole lifts off.
    pub from: Pose2,
    /// Where the sole touches down (the footstep's pose).
    pub to: Pose2,
    /// The footstep's kind.
    pub kind: StepKind,
    /// The plan's swing height for this footstep, metres.
    pub swing_height: f64,
    /// Lift-off time, seconds from the start.
    pub lift_off: f64,
    /// Touch-down time, seconds.
    pub touch_down: f64,
}

/// Double or single support.
///
/// ```
/// assert_ne!(footplan_core::walking::PhaseKind::Double, footplan_core::walking::PhaseKind::Single);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum PhaseKind {
    /// Both soles on the floor.
    Double,
    /// One sole on the floor, the other swinging.
    Single,
}

/// A support phase: its time span and where both soles are (the swinging one at lift-off).
///
/// ```
/// # let plan = footplan_core::walking::timing::example_plan();
/// let t = footplan_core::walking::TimedPlan::from_plan(&plan, &Default::default()).unwrap();
/// assert_eq!(t.phases.first().unwrap().kind, footplan_core::walking::PhaseKind::Double);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Phase {
    /// Double or single support.
    pub kind: PhaseKind,
    /// Start time, seconds.
    pub t0: f64,
    /// End time, seconds.
    pub t1: f64,
    /// Left sole pose during the phase (its lift-off pose if it swings).
    pub left: Pose2,
    /// Right sole pose during the phase.
    pub right: Pose2,
    /// The foot carrying the weight at the end of the phase (the support foot of a single
    /// support, the next support foot of a double support; `None` for the final one).
    pub support: Option<Foot>,
    /// Index into [`TimedPlan::steps`] of the step this phase belongs to (the swing of a
    /// single support, the step a double support prepares).
    pub step: Option<usize>,
    /// True for the phases of an enhanced step.
    pub enhanced: bool,
}

impl Phase {
    /// The sole pose of `foot` during the phase.
    ///
    /// ```
    /// # let plan = footplan_core::walking::timing::example_plan();
    /// let t = footplan_core::walking::TimedPlan::from_plan(&plan, &Default::default()).unwrap();
    /// let p = t.phases[0];
    /// assert_eq!(p.sole(footplan_core::geometry::Foot::Left), p.left);
    /// ```
    pub fn sole(&self, foot: Foot) -> Pose2 {
        match foot {
            Foot::Left => self.left,
            Foot::Right => self.right,
        }
    }
}

/// A plan with timing: phases covering `[0, duration]` without gaps, one swing per footstep.
///
/// ```
/// use footplan_core::walking::{TimedPlan, TimingOptions};
/// let plan = footplan_core::walking::timing::example_plan();
/// let t = TimedPlan::from_plan(&plan, &TimingOptions::default()).unwrap();
/// assert_eq!(t.steps.len(), plan.footsteps.len() - 2);
/// assert_eq!(t.phases.len(), 2 * t.steps.len() + 1);
/// assert!((t.duration - t.phases.last().unwrap().t1).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TimedPlan {
    /// The options the times were made with.
    pub options: TimingOptions,
    /// Initial left and right sole poses.
    pub initial: [Pose2; 2],
    /// Final left and right sole poses.
    pub last: [Pose2; 2],
    /// Every swing, in order.
    pub steps: Vec<TimedStep>,
    /// Support phases in time order.
    pub phases: Vec<Phase>,
    /// Total duration, seconds.
    pub duration: f64,
}

impl TimedPlan {
    /// Times `plan`: an initial double support, then per footstep a double support (weight onto
    /// the stance foot) and a single support (the swing), then a final double support.
    /// Errors: a plan with no initial stance (fewer than two footsteps, or not one left and one
    /// right first), non-finite poses, invalid options.
    ///
    /// ```
    /// use footplan_core::walking::{TimedPlan, TimingOptions};
    /// let plan = footplan_core::planner::Plan::empty("humanlike",
    ///     &footplan_core::robot::WalkingParams::example(), footplan_core::planner::PlanStatus::NoPath);
    /// assert!(TimedPlan::from_plan(&plan, &TimingOptions::default()).is_err());
    /// ```
    pub fn from_plan(plan: &Plan, opts: &TimingOptions) -> Result<TimedPlan> {
        opts.validate()?;
        let fs = &plan.footsteps;
        if fs.len() < 2 {
            return Err(WalkingError::Plan(format!(
                "it has {} footsteps, at least the two initial feet are needed",
                fs.len()
            )));
        }
        if fs[0].foot == fs[1].foot {
            return Err(WalkingError::Plan("the first two footsteps must be one left and one right foot".into()));
        }
        if let Some(i) = fs.iter().position(|f| !f.pose.is_finite() || !f.swing_height.is_finite()) {
            return Err(WalkingError::Plan(format!("footstep {i} has a non-finite pose or swing height")));
        }
        let mut feet = [Pose2::default(); 2];
        for f in &fs[..2] {
            feet[idx(f.foot)] = f.pose;
        }
        let initial = feet;
        let mut steps = Vec::with_capacity(fs.len() - 2);
        let mut phases = Vec::with_capacity(2 * fs.len());
        let mut t;
        let push = |phases: &mut Vec<Phase>, kind, dur: f64, feet: &[Pose2; 2], support, step, enhanced| {
            let t0: f64 = phases.last().map_or(0.0, |p: &Phase| p.t1);
            phases.push(Phase { kind, t0, t1: t0 + dur, left: feet[0], right: feet[1], support, step, enhanced });
            t0 + dur
        };
        let first_support = fs.get(2).map(|f| f.foot.other());
        let first_enh = fs.get(2).is_some_and(|f| f.kind == StepKind::Enhanced);
        t = push(&mut phases, PhaseKind::Double, opts.initial_double_support, &feet, first_support, Some(0), first_enh);
        for (i, f) in fs.iter().enumerate().skip(2) {
            let enhanced = f.kind == StepKind::Enhanced;
            let k = steps.len();
            let ds = if i == 2 { 0.0 } else { opts.double_support_for(f.kind) };
            if ds > 0.0 {
                t = push(&mut phases, PhaseKind::Double, ds, &feet, Some(f.foot.other()), Some(k), enhanced);
            }
            let lift_off = t;
            t = push(
                &mut phases,
                PhaseKind::Single,
                opts.single_support_for(f.kind),
                &feet,
                Some(f.foot.other()),
                Some(k),
                enhanced,
            );
            steps.push(TimedStep {
                index: i,
                foot: f.foot,
                from: feet[idx(f.foot)],
                to: f.pose,
                kind: f.kind,
                swing_height: f.swing_height,
                lift_off,
                touch_down: t,
            });
            feet[idx(f.foot)] = f.pose;
        }
        let last_enh = steps.last().is_some_and(|s| s.kind == StepKind::Enhanced);
        let final_ds = opts.final_double_support * if last_enh { opts.enhanced_factor } else { 1.0 };
        t = push(&mut phases, PhaseKind::Double, final_ds, &feet, None, None, false);
        Ok(TimedPlan { options: *opts, initial, last: feet, steps, phases, duration: t })
    }

    /// The index of the phase containing time `t` (clamped to `[0, duration]`; a boundary
    /// belongs to the later phase).
    ///
    /// ```
    /// # let plan = footplan_core::walking::timing::example_plan();
    /// let t = footplan_core::walking::TimedPlan::from_plan(&plan, &Default::default()).unwrap();
    /// assert_eq!(t.phase_at(-1.0), 0);
    /// assert_eq!(t.phase_at(1e9), t.phases.len() - 1);
    /// ```
    pub fn phase_at(&self, t: f64) -> usize {
        let n = self.phases.len();
        // Phases are sorted by time: binary search on the start times.
        let k = self.phases.partition_point(|p| p.t0 <= t);
        k.saturating_sub(1).min(n.saturating_sub(1))
    }
}

pub(crate) fn idx(f: Foot) -> usize {
    match f {
        Foot::Left => 0,
        Foot::Right => 1,
    }
}

/// A small hand-made plan (initial stance and four straight steps along +x) for examples.
///
/// ```
/// assert_eq!(footplan_core::walking::timing::example_plan().footsteps.len(), 6);
/// ```
pub fn example_plan() -> Plan {
    use crate::planner::{Footstep, PlanStatus};
    let params = crate::robot::WalkingParams::example();
    let w = params.stance_width / 2.0;
    let mut p = Plan::empty("humanlike", &params, PlanStatus::Found);
    p.found = true;
    p.footsteps = vec![
        Footstep::new(Foot::Left, Pose2::new(0.0, w, 0.0), StepKind::Initial, 0.0),
        Footstep::new(Foot::Right, Pose2::new(0.0, -w, 0.0), StepKind::Initial, 0.0),
        Footstep::new(Foot::Right, Pose2::new(0.15, -w, 0.0), StepKind::Straight, 0.05),
        Footstep::new(Foot::Left, Pose2::new(0.30, w, 0.0), StepKind::Straight, 0.05),
        Footstep::new(Foot::Right, Pose2::new(0.45, -w, 0.0), StepKind::Straight, 0.05),
        Footstep::new(Foot::Left, Pose2::new(0.45, w, 0.0), StepKind::Straight, 0.05),
    ];
    p.cost = 4;
    p
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phases_tile_time_and_alternate() {
        let plan = example_plan();
        let t = TimedPlan::from_plan(&plan, &TimingOptions::default()).expect("times");
        for w in t.phases.windows(2) {
            assert!((w[0].t1 - w[1].t0).abs() < 1e-12);
            assert_ne!(w[0].kind, w[1].kind);
        }
        // The swing of step k moves its foot from where the previous phases left it.
        for s in &t.steps {
            let ph = &t.phases[t.phase_at(0.5 * (s.lift_off + s.touch_down))];
            assert_eq!(ph.kind, PhaseKind::Single);
            assert_eq!(ph.support, Some(s.foot.other()));
            assert_eq!(ph.sole(s.foot), s.from);
        }
        assert_eq!(t.last[0], plan.footsteps[5].pose);
    }

    #[test]
    fn enhanced_steps_are_slower() {
        let mut plan = example_plan();
        plan.footsteps[3].kind = StepKind::Enhanced;
        let t = TimedPlan::from_plan(&plan, &TimingOptions::default()).expect("times");
        let d = |s: &TimedStep| s.touch_down - s.lift_off;
        assert!(d(&t.steps[1]) > d(&t.steps[0]) * 1.5);
    }

    #[test]
    fn bad_plans_and_options_are_errors() {
        let mut plan = example_plan();
        plan.footsteps[1].foot = Foot::Left;
        assert!(TimedPlan::from_plan(&plan, &TimingOptions::default()).is_err());
        let mut plan = example_plan();
        plan.footsteps[3].pose.x = f64::NAN;
        assert!(TimedPlan::from_plan(&plan, &TimingOptions::default()).is_err());
        let o = TimingOptions { enhanced_factor: 0.5, ..Default::default() };
        assert!(TimedPlan::from_plan(&example_plan(), &o).is_err());
    }
}
