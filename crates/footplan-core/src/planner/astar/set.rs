//! The A*'s action set: a fixed set of swing-foot placements and the default one drawn from
//! the robot's stepping area.

use crate::footstep::{EPS, StepModel};
use crate::geometry::{Foot, Pose2, convex_overlap, sole_corners};

/// Size of the default footstep set.
///
/// ```
/// assert_eq!(footplan_core::planner::astar::DEFAULT_SET_SIZE, 15);
/// ```
pub const DEFAULT_SET_SIZE: usize = 15;

/// A fixed set of swing-foot placements, each expressed in the frame of a **left** stance
/// foot (the right foot swings, so `y <= -stance_width`); the placements for a right stance
/// foot are the mirror images `(x, -y, -theta)`.
///
/// ```
/// use footplan_core::planner::astar::FootstepSet;
/// use footplan_core::geometry::{Foot, Pose2};
/// let set = FootstepSet::new(vec![Pose2::new(0.1, -0.16, 0.2)]);
/// assert_eq!(set.len(), 1);
/// let r = set.placement(Foot::Right, 0).unwrap();
/// assert!((r.y - 0.16).abs() < 1e-12 && (r.theta + 0.2).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct FootstepSet {
    pub(super) placements: Vec<Pose2>,
}

impl FootstepSet {
    /// A set from placements relative to a left stance foot. Placements the model does not
    /// accept are skipped when planning (see [`AStarOptions::set`](super::AStarOptions::set)
    /// and [`crate::baseline::plan_with_set`]).
    ///
    /// ```
    /// use footplan_core::planner::astar::FootstepSet;
    /// assert!(FootstepSet::new(vec![]).is_empty());
    /// ```
    pub fn new(placements: Vec<Pose2>) -> Self {
        Self { placements }
    }

    /// The placements relative to a left stance foot.
    ///
    /// ```
    /// use footplan_core::planner::astar::default_set;
    /// let p = footplan_core::robot::WalkingParams::example();
    /// assert!(default_set(&p).placements().iter().all(|q| q.y <= -p.stance_width + 1e-9));
    /// ```
    pub fn placements(&self) -> &[Pose2] {
        &self.placements
    }

    /// Number of placements.
    ///
    /// ```
    /// let p = footplan_core::robot::WalkingParams::example();
    /// assert_eq!(footplan_core::planner::astar::default_set(&p).len(), 15);
    /// ```
    pub fn len(&self) -> usize {
        self.placements.len()
    }

    /// True when the set has no placement.
    ///
    /// ```
    /// assert!(!footplan_core::planner::astar::default_set(&footplan_core::robot::WalkingParams::example()).is_empty());
    /// ```
    pub fn is_empty(&self) -> bool {
        self.placements.is_empty()
    }

    /// Placement `i` for the given stance (support) foot, in that foot's frame; `None` when
    /// `i` is out of range.
    ///
    /// ```
    /// use footplan_core::planner::astar::FootstepSet;
    /// use footplan_core::geometry::{Foot, Pose2};
    /// let set = FootstepSet::new(vec![Pose2::new(0.1, -0.2, -0.3)]);
    /// assert_eq!(set.placement(Foot::Left, 0), Some(Pose2::new(0.1, -0.2, -0.3)));
    /// assert_eq!(set.placement(Foot::Right, 0), Some(Pose2::new(0.1, 0.2, 0.3)));
    /// assert_eq!(set.placement(Foot::Right, 1), None);
    /// ```
    pub fn placement(&self, support: Foot, i: usize) -> Option<Pose2> {
        self.placements.get(i).map(|p| mirror(p, support))
    }

    /// Every placement for the given stance foot, in that foot's frame.
    ///
    /// ```
    /// use footplan_core::planner::astar::default_set;
    /// use footplan_core::geometry::Foot;
    /// let p = footplan_core::robot::WalkingParams::example();
    /// assert!(default_set(&p).placements_for(Foot::Right).all(|q| q.y >= p.stance_width - 1e-9));
    /// ```
    pub fn placements_for(&self, support: Foot) -> impl Iterator<Item = Pose2> + '_ {
        self.placements.iter().map(move |p| mirror(p, support))
    }
}

/// A left-support placement as seen from `support`.
pub(super) fn mirror(p: &Pose2, support: Foot) -> Pose2 {
    match support {
        Foot::Left => *p,
        Foot::Right => Pose2::new(p.x, -p.y, -p.theta),
    }
}

/// The default 15 placements, drawn from the robot's normal usable stepping area (left stance
/// foot, right foot swinging; `L = max_step_length`, `s = lateral_range`,
/// `m = max_twist`, `w = stance_width`; negative twist turns the right foot outward):
///
/// - 1: the high step `(R, -w, 0)`, `R = enhanced_reach`, usable only as an enhanced step over
///   a type-1 obstacle (the fixed high-stepping posture of section 2), when the enhanced area
///   accepts it — else the forward step `(L/4, -w, 0)`;
/// - 2–4: forward `L/2, 3L/4, L` beside the stance line `(x, -w, 0)`;
/// - 5: the short back step `(-L/4, -w, 0)` if the model accepts it, otherwise (the usable
///   area of the chapter excludes backward steps) the closing step beside the stance foot
///   `(0, -w, 0)`;
/// - 6–7: outward side steps `(0, -w - s/2, 0)`, `(0, -w - s, 0)`;
/// - 8: forward-outward diagonal `(L/2, -w - s/2, 0)`;
/// - 9–12: turns in place `(0, -w, ∓m/2)`, `(0, -w, ∓m)` (outward, then inward);
/// - 13–15: turns while stepping `(L/2, -w, -m/2)`, `(L/2, -w, +m/2)`, `(L/2, -w, -m)`.
///
/// A candidate rejected by `model.is_usable_step(false, ..)` for either stance foot (or whose
/// sole would overlap the stance sole) is shrunk towards the side-by-side placement (factors
/// 0.75, 0.5, 0.25 on the forward, outward and twist parts) until accepted; a candidate no
/// shrinking rescues, or that duplicates an earlier one, is left out, so the set may have
/// fewer than 15 placements for a very restricted robot.
///
/// Every other set step stays in the normal area, which cannot carry a sole over anything
/// when `max_step_length` is below the sole length (Saika-3): the high step is what lets the
/// baseline step over what the human-like planner steps over.
///
/// ```
/// use footplan_core::planner::astar::default_set;
/// use footplan_core::geometry::Foot;
/// use footplan_core::planner::StepModel;
/// let p = footplan_core::robot::WalkingParams::example();
/// let set = default_set(&p);
/// for f in [Foot::Left, Foot::Right] {
///     assert!(set.placements_for(f).all(|q| p.is_usable_step(false, f, &q) || p.is_usable_step(true, f, &q)));
/// }
/// ```
pub fn default_set(model: &dyn StepModel) -> FootstepSet {
    let p = model.params();
    let (l, s, m, w) = (p.max_step_length, p.lateral_range, p.max_twist, p.stance_width);
    let back = Pose2::new(-l / 4.0, -w, 0.0);
    let back_slot = if accepts(model, &back) { back } else { Pose2::new(0.0, -w, 0.0) };
    // The high step (the chapter's fixed high-stepping posture): the only way this set can
    // carry a foot over an obstacle, so it is usable only as an enhanced crossing step.
    let high = [1.0, 0.98, 0.95, 0.9]
        .iter()
        .map(|k| Pose2::new(p.enhanced_reach * k, -w, 0.0))
        .find(|q| accepts_high(model, q));
    let candidates = [
        Pose2::new(l / 4.0, -w, 0.0),
        Pose2::new(l / 2.0, -w, 0.0),
        Pose2::new(3.0 * l / 4.0, -w, 0.0),
        Pose2::new(l, -w, 0.0),
        back_slot,
        Pose2::new(0.0, -w - s / 2.0, 0.0),
        Pose2::new(0.0, -w - s, 0.0),
        Pose2::new(l / 2.0, -w - s / 2.0, 0.0),
        Pose2::new(0.0, -w, -m / 2.0),
        Pose2::new(0.0, -w, -m),
        Pose2::new(0.0, -w, m / 2.0),
        Pose2::new(0.0, -w, m),
        Pose2::new(l / 2.0, -w, -m / 2.0),
        Pose2::new(l / 2.0, -w, m / 2.0),
        Pose2::new(l / 2.0, -w, -m),
    ];
    let mut out: Vec<Pose2> = Vec::with_capacity(candidates.len());
    out.extend(high);
    // With the high step in, the shortest forward step makes way to keep the set at 15.
    let skip = usize::from(high.is_some());
    for c in candidates.into_iter().skip(skip) {
        for k in [1.0, 0.75, 0.5, 0.25] {
            let q = Pose2::new(c.x * k, -w + (c.y + w) * k, c.theta * k);
            if accepts(model, &q) {
                if !out
                    .iter()
                    .any(|o| (o.x - q.x).abs() < EPS && (o.y - q.y).abs() < EPS && (o.theta - q.theta).abs() < EPS)
                {
                    out.push(q);
                }
                break;
            }
        }
    }
    FootstepSet::new(out)
}

/// A left-support placement usable from both stance feet in the enhanced posture only.
fn accepts_high(model: &dyn StepModel, q: &Pose2) -> bool {
    q.is_finite()
        && [Foot::Left, Foot::Right].iter().all(|&f| {
            let m = mirror(q, f);
            model.is_usable_step(true, f, &m) && !model.is_usable_step(false, f, &m)
        })
}

/// A left-support placement usable from both stance feet (mirrored) and clear of the stance
/// sole.
fn accepts(model: &dyn StepModel, q: &Pose2) -> bool {
    let p = model.params();
    let origin = sole_corners(&Pose2::default(), p.foot_length, p.foot_width);
    q.is_finite()
        && !convex_overlap(&sole_corners(q, p.foot_length, p.foot_width), &origin, 0.0)
        && [Foot::Left, Foot::Right].iter().all(|&f| model.is_usable_step(false, f, &mirror(q, f)))
}
