//! Swing-sole trajectories. The sole stays parallel to the floor throughout (the chapter's
//! ankle rule, section 4.3.2), so everything of the leg below the ankle top lies in the prism
//! `sole rectangle × [z, z + ankle height]`; keeping that prism out of every obstacle box is
//! the clearance condition checked here.
//!
//! Two profiles, both with zero velocity and acceleration at lift-off and touch-down:
//! - a **bell** (no obstacle under the swept sole): horizontal progress by a quintic smooth
//!   step, height `apex · 64 τ³ (1 − τ)³`;
//! - the **step-over** of Fig. 5: straight up to the lift height, across at that height
//!   (turning on the way), straight down, each leg a quintic, the lift height the plan's
//!   (0.12 m for Saika-3) or the tallest obstacle under the swept sole plus the margin.
//!
//! (Over 400 lines with its unit tests: the profiles and the swept-sole test that picks them
//! belong together.)

use serde::{Deserialize, Serialize};

use super::timing::{TimedPlan, TimedStep};
use super::{Result, WalkingError, smoothstep5};
use crate::geometry::{Pose2, sole_corners, wrap_angle};
use crate::scene::Obstacle;

/// Swing options.
///
/// ```
/// let o = footplan_core::walking::SwingOptions::default();
/// assert!(o.validate().is_ok());
/// assert_eq!(o.clearance, 0.02);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SwingOptions {
    /// Vertical margin kept between the sole and any obstacle under it, metres.
    pub clearance: f64,
    /// Apex of a normal step when the plan gives none, metres (the chapter's 0.05 m).
    pub default_apex: f64,
    /// Height of the ankle top above the sole, metres: the part of the leg below it must not
    /// touch an obstacle, so no obstacle under the swept sole may be taller.
    pub ankle_height: f64,
    /// Sole length, metres.
    pub foot_length: f64,
    /// Sole width, metres.
    pub foot_width: f64,
    /// Fraction of a step-over's swing spent lifting (and again lowering), in (0, 0.5).
    pub lift_fraction: f64,
}

impl Default for SwingOptions {
    /// Saika-3's sole (0.18 × 0.10 m) and ankle height (0.106 m).
    fn default() -> Self {
        Self {
            clearance: 0.02,
            default_apex: 0.05,
            ankle_height: 0.106,
            foot_length: 0.18,
            foot_width: 0.10,
            lift_fraction: 0.3,
        }
    }
}

impl SwingOptions {
    /// Checks the ranges.
    ///
    /// ```
    /// let o = footplan_core::walking::SwingOptions { lift_fraction: 0.5, ..Default::default() };
    /// assert!(o.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<()> {
        let bad = |n: &str, v: f64| WalkingError::Option(format!("{n} out of range: {v}"));
        if !(self.clearance.is_finite() && (0.0..=0.5).contains(&self.clearance)) {
            return Err(bad("clearance (m, [0, 0.5])", self.clearance));
        }
        for (n, v) in [
            ("default_apex", self.default_apex),
            ("ankle_height", self.ankle_height),
            ("foot_length", self.foot_length),
            ("foot_width", self.foot_width),
        ] {
            if !(super::positive(v) && v <= 2.0) {
                return Err(bad(n, v));
            }
        }
        if !(self.lift_fraction > 0.0 && self.lift_fraction < 0.5) {
            return Err(bad("lift_fraction ((0, 0.5))", self.lift_fraction));
        }
        Ok(())
    }
}

/// The shape of one swing.
///
/// ```
/// let p = footplan_core::walking::SwingProfile::Bell { apex: 0.05 };
/// assert_eq!(p.height(), 0.05);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum SwingProfile {
    /// A smooth arc to `apex` (nothing under the swept sole).
    Bell {
        /// Peak sole height, metres.
        apex: f64,
    },
    /// Up to `height`, across, down (Fig. 5). In normalised swing time the sole rises over
    /// `rise`, comes down over `fall` and travels over `travel` (each `[from, to]`). Fig. 5
    /// itself is straight up over `[0, a]`, across over `[a, 1 − a]`, straight down over
    /// `[1 − a, 1]`; when the obstacle is far enough from both soles the travel spans the
    /// whole swing and the sole rises just before it is over the obstacle and comes down just
    /// after (kinder to the trailing leg, which would otherwise lift its foot far behind).
    StepOver {
        /// Sole height while over the obstacle, metres.
        height: f64,
        /// Apex of the bell the sole follows outside the rise-and-fall plateau, metres.
        base: f64,
        /// Rise window.
        rise: [f64; 2],
        /// Descent window.
        fall: [f64; 2],
        /// Horizontal travel window.
        travel: [f64; 2],
    },
}

impl SwingProfile {
    /// The highest sole height of the swing.
    ///
    /// ```
    /// let p = footplan_core::walking::SwingProfile::StepOver { height: 0.12, base: 0.05, rise: [0.0, 0.3], fall: [0.7, 1.0], travel: [0.3, 0.7] };
    /// assert_eq!(p.height(), 0.12);
    /// ```
    pub fn height(&self) -> f64 {
        match *self {
            SwingProfile::Bell { apex } => apex,
            SwingProfile::StepOver { height, .. } => height,
        }
    }
}

/// One timed sole trajectory from lift-off to touch-down.
///
/// ```
/// use footplan_core::walking::{SwingOptions, SwingPlan, TimedPlan};
/// let timed = TimedPlan::from_plan(&footplan_core::walking::timing::example_plan(), &Default::default()).unwrap();
/// let swings = SwingPlan::new(&timed, &[], &SwingOptions::default()).unwrap();
/// let s = &swings.swings[0];
/// let [x0, _, z0, _] = s.sole_at(s.t0);
/// let [_, _, zm, _] = s.sole_at(0.5 * (s.t0 + s.t1));
/// assert!(z0 == 0.0 && (zm - 0.05).abs() < 1e-12 && x0 == s.from.x);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SwingTrajectory {
    /// Lift-off time, seconds.
    pub t0: f64,
    /// Touch-down time, seconds.
    pub t1: f64,
    /// Lift-off sole pose.
    pub from: Pose2,
    /// Touch-down sole pose.
    pub to: Pose2,
    /// The profile.
    pub profile: SwingProfile,
    /// Ids of the obstacles under the swept sole (empty for a bell).
    pub obstacles_under: Vec<u32>,
    /// Height of the tallest of them (0 when none), metres.
    pub obstacle_height: f64,
}

impl SwingTrajectory {
    /// Sole `[x, y, z, yaw]` at time `t` (clamped to the swing's span).
    ///
    /// ```
    /// # use footplan_core::walking::{SwingOptions, SwingPlan, TimedPlan};
    /// # let timed = TimedPlan::from_plan(&footplan_core::walking::timing::example_plan(), &Default::default()).unwrap();
    /// # let s = &SwingPlan::new(&timed, &[], &SwingOptions::default()).unwrap().swings[0];
    /// assert_eq!(s.sole_at(s.t1 + 1.0)[0], s.to.x);
    /// ```
    pub fn sole_at(&self, t: f64) -> [f64; 4] {
        let dur = self.t1 - self.t0;
        let tau = if dur > 0.0 { ((t - self.t0) / dur).clamp(0.0, 1.0) } else { 1.0 };
        let (u, z) = match self.profile {
            SwingProfile::Bell { apex } => {
                let b = tau * (1.0 - tau);
                (smoothstep5(tau), apex * 64.0 * b * b * b)
            }
            SwingProfile::StepOver { height, base, rise, fall, travel } => {
                let up = smoothstep5((tau - rise[0]) / (rise[1] - rise[0]));
                let down = 1.0 - smoothstep5((tau - fall[0]) / (fall[1] - fall[0]));
                // The windows do not overlap, so min() switches where one of them is 1: smooth.
                let plateau = up.min(down);
                let b = tau * (1.0 - tau);
                let bell = base * 64.0 * b * b * b;
                // Blend towards the bell outside the plateau, so the sole is never on the floor
                // while it travels.
                (smoothstep5((tau - travel[0]) / (travel[1] - travel[0])), plateau * height + (1.0 - plateau) * bell)
            }
        };
        let p = lerp_pose(&self.from, &self.to, u);
        [p.x, p.y, z, p.theta]
    }
}

/// The normalised time at which [`smoothstep5`] reaches `u` (bisection; it is increasing).
fn inverse_smoothstep5(u: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if smoothstep5(mid) < u { lo = mid } else { hi = mid }
    }
    lo
}

/// The pose a fraction `u` of the way along the straight path from `a` to `b` (yaw by the
/// shorter way round).
pub(crate) fn lerp_pose(a: &Pose2, b: &Pose2, u: f64) -> Pose2 {
    // Endpoints exactly, so a sole lands where the plan put it.
    if u <= 0.0 {
        return *a;
    }
    if u >= 1.0 {
        return *b;
    }
    Pose2::new(a.x + (b.x - a.x) * u, a.y + (b.y - a.y) * u, a.theta + wrap_angle(b.theta - a.theta) * u)
}

/// Every swing of a timed plan.
///
/// ```
/// use footplan_core::walking::{SwingOptions, SwingPlan, SwingProfile, TimedPlan};
/// use footplan_core::scene::Obstacle;
/// let timed = TimedPlan::from_plan(&footplan_core::walking::timing::example_plan(), &Default::default()).unwrap();
/// // A 4 cm bar under the third swing (the right foot from x = 0.15 to 0.45).
/// let bar = Obstacle::new(7, [[0.29, -0.2], [0.30, -0.2], [0.30, 0.0], [0.29, 0.0]], 0.04).unwrap();
/// let s = SwingPlan::new(&timed, &[bar], &SwingOptions::default()).unwrap();
/// assert!(matches!(s.swings[0].profile, SwingProfile::Bell { .. }));
/// assert!(matches!(s.swings[2].profile, SwingProfile::StepOver { .. }));
/// assert_eq!(s.swings[2].obstacles_under, vec![7]);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SwingPlan {
    /// The options used.
    pub options: SwingOptions,
    /// One trajectory per [`TimedPlan::steps`] entry.
    pub swings: Vec<SwingTrajectory>,
}

impl SwingPlan {
    /// Chooses every swing's profile from the obstacles under its swept sole. Errors: a sole
    /// that lifts off or lands on an obstacle, or an obstacle under the swing taller than the
    /// ankle top (the lower leg would have to pass through it).
    ///
    /// ```
    /// use footplan_core::walking::{SwingOptions, SwingPlan, TimedPlan};
    /// use footplan_core::scene::Obstacle;
    /// let timed = TimedPlan::from_plan(&footplan_core::walking::timing::example_plan(), &Default::default()).unwrap();
    /// let on_goal = Obstacle::new(1, [[0.4, -0.2], [0.5, -0.2], [0.5, 0.0], [0.4, 0.0]], 0.04).unwrap();
    /// assert!(SwingPlan::new(&timed, &[on_goal], &SwingOptions::default()).is_err());
    /// ```
    pub fn new(timed: &TimedPlan, obstacles: &[Obstacle], opts: &SwingOptions) -> Result<SwingPlan> {
        opts.validate()?;
        let swings = timed.steps.iter().map(|s| swing_for(s, obstacles, opts)).collect::<Result<Vec<_>>>()?;
        Ok(SwingPlan { options: *opts, swings })
    }
}

fn swing_for(s: &TimedStep, obstacles: &[Obstacle], opts: &SwingOptions) -> Result<SwingTrajectory> {
    let (l, w) = (opts.foot_length, opts.foot_width);
    for pose in [s.from, s.to] {
        let c = sole_corners(&pose, l, w);
        if let Some(o) = obstacles.iter().find(|o| o.overlaps_polygon(&c)) {
            return Err(WalkingError::LandsOnObstacle { step: s.index, foot: s.foot.name(), obstacle: o.id });
        }
    }
    let (mut under, mut u_enter, mut u_exit) = obstacles_under(&s.from, &s.to, obstacles, l, w);
    // Taller than the ankle top, an obstacle could meet the shank beside the lifted foot: it
    // must not be under the swing. One too tall to step over that only the conservative growth touches (a sole
    // passing within 5 mm of it) is tested again at 1 mm spacing, exactly; if the sole misses
    // it, it is not under the swing (the per-sample 3-D check still covers it).
    if under.iter().any(|o| o.height >= opts.ankle_height) {
        let tall: Vec<Obstacle> = under.iter().filter(|o| o.height >= opts.ankle_height).map(|o| **o).collect();
        let (still, _, _) = sweep(&s.from, &s.to, &tall, l, w, 0.001, false);
        if let Some(o) = still.first() {
            return Err(WalkingError::Plan(format!(
                "footstep {} swings over obstacle {} ({:.3} m tall), not lower than the ankle top ({:.3} m)",
                s.index, o.id, o.height, opts.ankle_height
            )));
        }
        let low: Vec<Obstacle> = under.iter().filter(|o| o.height < opts.ankle_height).map(|o| **o).collect();
        let ids: Vec<u32> = low.iter().map(|o| o.id).collect();
        let (_, e, x) = obstacles_under(&s.from, &s.to, &low, l, w);
        under.retain(|o| o.height < opts.ankle_height && ids.contains(&o.id));
        (u_enter, u_exit) = (e, x);
    }
    let obstacle_height = under.iter().map(|o| o.height).fold(0.0, f64::max);
    let planned = if s.swing_height > 0.0 { s.swing_height } else { opts.default_apex };
    let profile = if under.is_empty() {
        SwingProfile::Bell { apex: planned }
    } else {
        let a = opts.lift_fraction;
        let height = planned.max(obstacle_height + opts.clearance);
        let base = opts.default_apex.min(height);
        // Travelling all swing long, the sole is over an obstacle only between the times its
        // path fractions u_enter and u_exit are reached: rise just before, descend just after,
        // if there is room for a rise of at least a third of `a`; else Fig. 5 proper.
        let (te, tx) = (inverse_smoothstep5(u_enter) - 1e-9, (inverse_smoothstep5(u_exit) + 1e-9).min(1.0));
        if te >= a / 3.0 && 1.0 - tx >= a / 3.0 && te < tx {
            SwingProfile::StepOver {
                height,
                base,
                rise: [(te - 0.5 * a).max(0.0), te],
                fall: [tx, (tx + 0.5 * a).min(1.0)],
                travel: [0.0, 1.0],
            }
        } else {
            SwingProfile::StepOver { height, base, rise: [0.0, a], fall: [1.0 - a, 1.0], travel: [a, 1.0 - a] }
        }
    };
    Ok(SwingTrajectory {
        t0: s.lift_off,
        t1: s.touch_down,
        from: s.from,
        to: s.to,
        profile,
        obstacles_under: under.iter().map(|o| o.id).collect(),
        obstacle_height,
    })
}

/// Obstacles overlapping the sole anywhere on its straight path from `a` to `b`, and the
/// path fractions `(u_enter, u_exit)` between which the sole may be over one (1 and 0 when
/// none). The path is sampled so that no sole corner moves more than 5 mm between samples,
/// each sampled sole grown by that much on every side, and the fractions widened by one
/// sample: a superset of the swept region, never an undercount.
fn obstacles_under<'a>(
    a: &Pose2,
    b: &Pose2,
    obstacles: &'a [Obstacle],
    l: f64,
    w: f64,
) -> (Vec<&'a Obstacle>, f64, f64) {
    sweep(a, b, obstacles, l, w, 0.005, true)
}

/// The sweep test with sample spacing `step`; `inflate` grows each sampled sole by the spacing
/// (conservative), otherwise the samples are tested exactly.
fn sweep<'a>(
    a: &Pose2,
    b: &Pose2,
    obstacles: &'a [Obstacle],
    l: f64,
    w: f64,
    step: f64,
    inflate: bool,
) -> (Vec<&'a Obstacle>, f64, f64) {
    let half_diag = 0.5 * (l * l + w * w).sqrt();
    let dist = ((b.x - a.x).powi(2) + (b.y - a.y).powi(2)).sqrt();
    let corner_travel = dist + half_diag * wrap_angle(b.theta - a.theta).abs();
    let n = ((corner_travel / step).ceil() as usize).clamp(1, 10_000);
    let grow = if inflate { 2.0 * corner_travel / n as f64 } else { 0.0 };
    // Broad phase: the obstacles meeting the box around the whole sweep.
    let r = half_diag + grow;
    let (lo_x, hi_x) = (a.x.min(b.x) - r, a.x.max(b.x) + r);
    let (lo_y, hi_y) = (a.y.min(b.y) - r, a.y.max(b.y) + r);
    let near: Vec<&Obstacle> = obstacles
        .iter()
        .filter(|o| {
            let (lo, hi) = o.aabb();
            hi.x > lo_x && lo.x < hi_x && hi.y > lo_y && lo.y < hi_y
        })
        .collect();
    let mut hit: Vec<&Obstacle> = Vec::new();
    let (mut first, mut last) = (None, 0);
    if near.is_empty() {
        return (hit, 1.0, 0.0);
    }
    for k in 0..=n {
        let p = lerp_pose(a, b, k as f64 / n as f64);
        let c = sole_corners(&p, l + grow, w + grow);
        for o in &near {
            if o.overlaps_polygon(&c) {
                first.get_or_insert(k);
                last = k;
                if !hit.iter().any(|h| std::ptr::eq(*h, *o)) {
                    hit.push(o);
                }
            }
        }
    }
    match first {
        Some(f) => (hit, f.saturating_sub(1) as f64 / n as f64, ((last + 1).min(n)) as f64 / n as f64),
        None => (hit, 1.0, 0.0),
    }
}

/// The obstacle (if any) that the leg prism `sole × [z, z + ankle]` at sole pose
/// `[x, y, z, yaw]` intersects, with a volume: its footprint overlaps the obstacle's and the
/// sole is below the obstacle's top.
///
/// ```
/// use footplan_core::scene::Obstacle;
/// use footplan_core::walking::swing::sole_box_hit;
/// let o = Obstacle::new(3, [[0.0, -0.1], [0.05, -0.1], [0.05, 0.1], [0.0, 0.1]], 0.08).unwrap();
/// assert_eq!(sole_box_hit([0.02, 0.0, 0.05, 0.0], 0.18, 0.1, 0.106, &[o.clone()]), Some(3));
/// assert_eq!(sole_box_hit([0.02, 0.0, 0.09, 0.0], 0.18, 0.1, 0.106, &[o]), None);
/// ```
pub fn sole_box_hit(sole: [f64; 4], l: f64, w: f64, ankle: f64, obstacles: &[Obstacle]) -> Option<u32> {
    let [x, y, z, yaw] = sole;
    let c = sole_corners(&Pose2::new(x, y, yaw), l, w);
    obstacles.iter().find(|o| z < o.height && z + ankle > 0.0 && o.overlaps_polygon(&c)).map(|o| o.id)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::walking::timing::example_plan;

    fn timed() -> TimedPlan {
        TimedPlan::from_plan(&example_plan(), &Default::default()).expect("times")
    }

    #[test]
    fn both_profiles_start_and_end_at_rest_on_the_floor() {
        let t = timed();
        let bar = Obstacle::new(1, [[0.29, -0.2], [0.30, -0.2], [0.30, 0.0], [0.29, 0.0]], 0.09).expect("bar");
        let plan = SwingPlan::new(&t, &[bar], &SwingOptions::default()).expect("swings");
        for s in &plan.swings {
            let h = 1e-4;
            for (t0, sgn) in [(s.t0, 1.0), (s.t1, -1.0)] {
                let p0 = s.sole_at(t0);
                let p1 = s.sole_at(t0 + sgn * h);
                assert_eq!(p0[2], 0.0);
                // Zero velocity: the displacement over h is O(h^3).
                for k in 0..4 {
                    assert!((p1[k] - p0[k]).abs() < 1e-6, "{k}: {} vs {}", p1[k], p0[k]);
                }
            }
        }
        let SwingProfile::StepOver { height, .. } = plan.swings[2].profile else { panic!("step-over expected") };
        assert!((height - 0.11).abs() < 1e-12, "0.09 m bar + 0.02 m clearance beats the plan's 0.05");
    }

    #[test]
    fn the_sole_is_off_the_floor_whenever_it_moves() {
        let t = timed();
        let bar = Obstacle::new(1, [[0.29, -0.2], [0.30, -0.2], [0.30, 0.0], [0.29, 0.0]], 0.08).expect("bar");
        let plan = SwingPlan::new(&t, &[bar], &SwingOptions::default()).expect("swings");
        for s in &plan.swings {
            for k in 1..1000 {
                let p = s.sole_at(s.t0 + (s.t1 - s.t0) * k as f64 / 1000.0);
                assert!(p[2] > 0.0, "{:?} on the floor at {k}/1000", s.profile);
            }
        }
    }

    #[test]
    fn a_step_over_never_enters_the_obstacle() {
        let t = timed();
        let bar = Obstacle::new(1, [[0.29, -0.2], [0.30, -0.2], [0.30, 0.0], [0.29, 0.0]], 0.08).expect("bar");
        let plan = SwingPlan::new(&t, std::slice::from_ref(&bar), &SwingOptions::default()).expect("swings");
        let s = &plan.swings[2];
        let o = &plan.options;
        for k in 0..=1000 {
            let tt = s.t0 + (s.t1 - s.t0) * k as f64 / 1000.0;
            let p = s.sole_at(tt);
            assert_eq!(sole_box_hit(p, o.foot_length, o.foot_width, o.ankle_height, std::slice::from_ref(&bar)), None);
        }
        // With the bell instead, the same bar is hit: the check can fail.
        let bell = SwingTrajectory { profile: SwingProfile::Bell { apex: 0.05 }, ..s.clone() };
        let hits = (0..=100).filter(|k| {
            let p = bell.sole_at(s.t0 + (s.t1 - s.t0) * *k as f64 / 100.0);
            sole_box_hit(p, o.foot_length, o.foot_width, o.ankle_height, std::slice::from_ref(&bar)).is_some()
        });
        assert!(hits.count() > 0);
    }

    #[test]
    fn too_tall_an_obstacle_is_an_error() {
        let bar = Obstacle::new(1, [[0.29, -0.2], [0.30, -0.2], [0.30, 0.0], [0.29, 0.0]], 0.11).expect("bar");
        let e = SwingPlan::new(&timed(), &[bar], &SwingOptions::default()).unwrap_err();
        assert!(e.to_string().contains("ankle top"), "{e}");
    }
}
