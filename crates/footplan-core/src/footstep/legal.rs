//! The one rule for a legal footstep, applied by the human-like planner, the A* and
//! [`crate::footstep::check_plan`] alike.
//!
//! The three callers differ only in what they already know, and say so in [`StepRules`]:
//! - the A* pads the landing sole with the clearance (it has no other way to keep a berth) and
//!   lets the sweep decide the posture (a swing over a low obstacle is an enhanced step);
//! - the human-like planner keeps its berth through pivots and the mesh, so its soles are
//!   tested unpadded, inside the sweep; its enhanced steps cross only the obstacle being
//!   stepped over, and its legs are built from usable placements (no area test);
//! - `check_plan` tests everything: unpadded sole, any low type-1 obstacle under an enhanced
//!   swing, and the stepping area.

use crate::collision::CollisionWorld;
use crate::footstep::{Stance, StepModel};
use crate::geometry::{Foot, Pose2, convex_overlap, sole_corners};
use crate::robot::WalkingParams;
use crate::scene::ObstacleType;

/// Which obstacles an enhanced swing may pass over (always only type-1 obstacles lower than
/// [`StepRules::lift`]).
///
/// ```
/// use footplan_core::footstep::PassOver;
/// assert_ne!(PassOver::Obstacle(3), PassOver::AnyLow);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PassOver {
    /// None: the sweep must be clear.
    Nothing,
    /// Only this obstacle (index into the world's obstacles): the one being stepped over.
    Obstacle(usize),
    /// Any low type-1 obstacle.
    AnyLow,
}

/// The posture of a swing.
///
/// ```
/// use footplan_core::footstep::SwingPosture;
/// assert_ne!(SwingPosture::Normal, SwingPosture::CrossingDecides);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SwingPosture {
    /// Normal posture: nothing may be passed over.
    Normal,
    /// Enhanced (lowered-hip) posture: may pass over what [`PassOver`] admits.
    Enhanced,
    /// Enhanced exactly when the sweep passes over an admitted obstacle, else normal (the A*'s
    /// fixed footstep set, whose steps do not know their posture in advance).
    CrossingDecides,
}

/// What a caller asks of [`check_footstep`] beyond the rule itself.
///
/// ```
/// use footplan_core::footstep::{PassOver, StepRules};
/// let r = StepRules { sole_margin: Some(0.03), pass_over: PassOver::AnyLow, check_area: true, lift: 0.1 };
/// assert_eq!(r.sole_margin, Some(0.03));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepRules {
    /// `Some(m)`: the landing sole, grown by `m` on every side, is tested first; `None`: the
    /// sole is covered by the sweep (which contains it) and tested on its own only where the
    /// swing passes over an obstacle.
    pub sole_margin: Option<f64>,
    /// What an enhanced swing may pass over.
    pub pass_over: PassOver,
    /// Test the placement against the model's usable stepping area of its posture (a step the
    /// sweep promotes to enhanced is always tested in the enhanced posture).
    pub check_area: bool,
    /// Foot lift of an enhanced swing: only obstacles lower than this are passed over.
    pub lift: f64,
}

/// Why a footstep is not legal; obstacle indices are the world's.
///
/// ```
/// use footplan_core::footstep::Violation;
/// assert_eq!(Violation::Sweep(2).obstacle(), Some(2));
/// assert_eq!(Violation::SolesOverlap.obstacle(), None);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Violation {
    /// The pose is not finite.
    NonFinite,
    /// The landing sole (with its margin) overlaps this obstacle.
    Sole(usize),
    /// The swing sweeps over this obstacle, which it may not pass over.
    Sweep(usize),
    /// The landing sole overlaps the stance sole.
    SolesOverlap,
    /// The placement lies outside the usable stepping area.
    Area,
    /// On the way to the new stance the arms hit this type-3 obstacle.
    Arms(usize),
}

impl Violation {
    /// The obstacle at fault, if any.
    ///
    /// ```
    /// assert_eq!(footplan_core::footstep::Violation::Arms(1).obstacle(), Some(1));
    /// ```
    pub fn obstacle(self) -> Option<usize> {
        match self {
            Violation::Sole(i) | Violation::Sweep(i) | Violation::Arms(i) => Some(i),
            Violation::NonFinite | Violation::SolesOverlap | Violation::Area => None,
        }
    }
}

/// Cheap separation test before the exact one: two soles whose lateral gap in one sole's frame
/// exceeds the other's rotated half-extent cannot overlap.
fn soles_may_touch(a: &Pose2, b: &Pose2, p: &WalkingParams) -> bool {
    let rel = a.relative(b);
    let (s, c) = crate::geometry::sin_cos(rel.theta);
    let reach = p.foot_width / 2.0 + (p.foot_length / 2.0) * s.abs() + (p.foot_width / 2.0) * c.abs();
    rel.y.abs() < reach
}

/// Checks one footstep: `foot` swings from its pose in `stance` to `pose`; `rel` is `pose` in
/// the stance (support) sole's frame as the caller computed it (`None`: computed here if the
/// area test needs it). Tests, in this order: a finite pose; the padded sole
/// (if [`StepRules::sole_margin`]); the swing sweep (the hull of the old and new sole), which
/// may pass only over admitted low type-1 obstacles and only in the enhanced posture; the
/// bare sole where the sweep passed over something; the two soles apart; the stepping area
/// (if asked, or for a step the sweep made enhanced); the arms clear of type-3 obstacles on
/// the way from the old stance to the new (the hull of the two arm footprints). The first failure is returned, reporting the lowest-index obstacle at
/// fault; on success, whether the step is enhanced.
///
/// ```
/// use footplan_core::collision::CollisionWorld;
/// use footplan_core::footstep::{check_footstep, PassOver, Stance, StepRules, SwingPosture, Violation};
/// use footplan_core::geometry::{Foot, Pose2};
/// use footplan_core::scene::Scene;
/// let scene = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":2,"y":0},
///   "obstacles":[{"id":1,"corners":[[0.3,-0.3],[0.32,-0.3],[0.32,0.3],[0.3,0.3]],"height":0.01}]}"#).unwrap();
/// let p = footplan_core::robot::WalkingParams::example();
/// let world = CollisionWorld::new(&scene, &p);
/// let st = Stance::from_body(&scene.start, p.stance_width);
/// let to = Pose2::new(0.5, st.left.y, 0.0);
/// let rel = st.right.relative(&to);
/// let rules = StepRules { sole_margin: Some(0.0), pass_over: PassOver::AnyLow, check_area: false, lift: p.enhanced_swing_height };
/// let normal = check_footstep(&world, &p, &st, Foot::Left, &to, Some(&rel), SwingPosture::Normal, &rules);
/// assert_eq!(normal, Err(Violation::Sweep(0)));
/// let either = check_footstep(&world, &p, &st, Foot::Left, &to, Some(&rel), SwingPosture::CrossingDecides, &rules);
/// assert_eq!(either, Err(Violation::Area)); // half a metre is beyond the enhanced reach
/// ```
#[allow(clippy::too_many_arguments)]
pub fn check_footstep(
    world: &CollisionWorld,
    model: &dyn StepModel,
    stance: &Stance,
    foot: Foot,
    pose: &Pose2,
    rel: Option<&Pose2>,
    posture: SwingPosture,
    rules: &StepRules,
) -> Result<bool, Violation> {
    let p = world.params();
    if !pose.is_finite() {
        return Err(Violation::NonFinite);
    }
    if let Some(m) = rules.sole_margin {
        let sole = sole_corners(pose, p.foot_length + 2.0 * m, p.foot_width + 2.0 * m);
        if let Some(i) = world.first_overlap(&sole, |_| true) {
            return Err(Violation::Sole(i));
        }
    }
    let admits = |i: usize| {
        let admitted = match rules.pass_over {
            PassOver::Nothing => false,
            PassOver::Obstacle(o) => i == o,
            PassOver::AnyLow => true,
        };
        admitted && world.obstacle_type(i) == ObstacleType::StepOver && world.obstacles()[i].height < rules.lift
    };
    let old = stance.foot(foot);
    // One pass over the sweep's obstacles: any not admitted blocks (the lowest index is
    // reported), any admitted makes a step whose posture the crossing decides an enhanced one.
    let (mut crosses, mut blocked) = (false, None::<usize>);
    let admitted = |i: usize| posture != SwingPosture::Normal && admits(i);
    world.for_each_sweep_overlap(&old, pose, |i| {
        if admitted(i) {
            crosses = true;
        } else if blocked.is_none_or(|b| i < b) {
            blocked = Some(i);
        }
    });
    if let Some(i) = blocked {
        return Err(Violation::Sweep(i));
    }
    let enhanced = match posture {
        SwingPosture::Normal => false,
        SwingPosture::Enhanced => true,
        SwingPosture::CrossingDecides => crosses,
    };
    // The sweep contains the landing sole, so a clear sweep clears the sole too; only a swing
    // allowed over an obstacle needs its sole checked on its own.
    if rules.sole_margin.is_none()
        && enhanced
        && rules.pass_over != PassOver::Nothing
        && let Some(i) = world.sole_overlap(pose)
    {
        return Err(Violation::Sole(i));
    }
    let support = stance.foot(foot.other());
    if soles_may_touch(pose, &support, p)
        && convex_overlap(
            &sole_corners(pose, p.foot_length, p.foot_width),
            &sole_corners(&support, p.foot_length, p.foot_width),
            0.0,
        )
    {
        return Err(Violation::SolesOverlap);
    }
    let promoted = posture == SwingPosture::CrossingDecides && enhanced;
    if rules.check_area || promoted {
        let rel = rel.copied().unwrap_or_else(|| support.relative(pose));
        if !model.is_usable_step(enhanced, foot.other(), &rel) {
            return Err(Violation::Area);
        }
    }
    if world.has_tall() {
        let mut st = *stance;
        st.set(foot, *pose);
        // The body moves from the old stance to the new one: the arms sweep what lies between.
        if let Some(i) = world.arms_sweep_overlap([&stance.left, &stance.right], [&st.left, &st.right]) {
            return Err(Violation::Arms(i));
        }
    }
    Ok(enhanced)
}
