//! Stepping-area rasters (sections 4.1.2 and 4.3.1, Figs. 2 and 4) and the walking
//! parameters derived from them.

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::{CellClass, Posture, Robot, RobotError, WalkingParams};
use crate::geometry::{Foot, Pose2};

/// What to rasterize.
///
/// ```
/// let o = footplan_core::robot::SteppingAreaOptions::default();
/// assert_eq!((o.size, o.resolution, o.foot_turn), (0.4, 0.01, 0.0));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SteppingAreaOptions {
    /// Posture of the step.
    pub posture: Posture,
    /// The foot balanced on; the other one swings.
    pub support: Foot,
    /// Side of the square (m), centred on the swing foot's normal position.
    pub size: f64,
    /// Cell period (m).
    pub resolution: f64,
    /// Swing-foot yaw (= leg twist) for every cell (rad).
    pub foot_turn: f64,
}

impl Default for SteppingAreaOptions {
    fn default() -> Self {
        Self { posture: Posture::Normal, support: Foot::Left, size: 0.4, resolution: 0.01, foot_turn: 0.0 }
    }
}

/// A classified raster of swing-foot centre placements in the support sole frame.
///
/// ```
/// use footplan_core::robot::{CellClass, Robot, SteppingAreaOptions};
/// let r = Robot::saika3().unwrap();
/// let a = r.stepping_area(&SteppingAreaOptions::default()).unwrap();
/// let n = a.classes.iter().filter(|c| **c == CellClass::StableReachable).count();
/// assert!(n >= a.usable.iter().filter(|u| **u).count());
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SteppingArea {
    /// Posture analysed.
    pub posture: Posture,
    /// Support foot.
    pub support: Foot,
    /// Cell-centre x coordinates (support sole frame).
    pub xs: Vec<f64>,
    /// Cell-centre y coordinates (support sole frame).
    pub ys: Vec<f64>,
    /// Class per cell, row-major `[iy * xs.len() + ix]`.
    pub classes: Vec<CellClass>,
    /// Usable per cell ([`Robot::is_usable_step`]).
    pub usable: Vec<bool>,
    /// Largest forward offset x with `(x, ∓stance_width, turn)` usable (bisection, not raster).
    pub max_step_length: f64,
    /// `max_step_length − foot_length`: back edge of the farthest placement minus front edge
    /// of the side-by-side one (negative when they overlap).
    pub gap: f64,
    /// Usable cells × cell area (m²), within the square.
    pub usable_area: f64,
    /// Largest outward offset u with `(0, ∓(stance_width + u), turn)` usable (bisection).
    pub lateral_range: f64,
    /// Sole length.
    pub foot_length: f64,
    /// Sole width.
    pub foot_width: f64,
    /// Distance between sole centres in the normal stance.
    pub stance_width: f64,
}

impl SteppingArea {
    /// Class of the cell nearest to `(x, y)`, if inside the raster.
    ///
    /// ```
    /// use footplan_core::robot::{CellClass, Robot, SteppingAreaOptions};
    /// let r = Robot::saika3().unwrap();
    /// let a = r.stepping_area(&SteppingAreaOptions::default()).unwrap();
    /// assert_eq!(a.class_at(0.05, -r.stance_width()), Some(CellClass::StableReachable));
    /// assert_eq!(a.class_at(5.0, 0.0), None);
    /// ```
    pub fn class_at(&self, x: f64, y: f64) -> Option<CellClass> {
        let idx = |v: &[f64], t: f64| -> Option<usize> {
            let (first, last) = (*v.first()?, *v.last()?);
            let step = if v.len() > 1 { (last - first) / (v.len() - 1) as f64 } else { 1.0 };
            let i = ((t - first) / step).round();
            (i >= 0.0 && (i as usize) < v.len()).then_some(i as usize)
        };
        Some(self.classes[idx(&self.ys, y)? * self.xs.len() + idx(&self.xs, x)?])
    }
}

/// Largest `s ≥ 0` with `ok(s)`, assuming `ok` holds on `[0, s*]` and fails beyond: march in
/// `step`s, then bisect to ~1e-9. Returns 0 when `ok(0)` fails.
pub(crate) fn reach(ok: impl Fn(f64) -> bool, step: f64, limit: f64) -> f64 {
    if !ok(0.0) {
        return 0.0;
    }
    let mut good = 0.0;
    let mut bad = None;
    let mut s = step;
    while s <= limit {
        if ok(s) {
            good = s;
        } else {
            bad = Some(s);
            break;
        }
        s += step;
    }
    let Some(mut bad) = bad else { return good };
    for _ in 0..60 {
        let mid = 0.5 * (good + bad);
        if ok(mid) {
            good = mid;
        } else {
            bad = mid;
        }
        if bad - good < 1e-10 {
            break;
        }
    }
    good
}

pub(crate) fn stepping_area(robot: &Robot, o: &SteppingAreaOptions) -> Result<SteppingArea, RobotError> {
    if !(o.size.is_finite()
        && o.size > 0.0
        && o.resolution.is_finite()
        && o.resolution > 0.0
        && o.foot_turn.is_finite())
    {
        return Err(RobotError::InvalidArgument(format!(
            "stepping area size {} and resolution {} must be > 0 and the foot turn finite",
            o.size, o.resolution
        )));
    }
    let n_f = (o.size / o.resolution + 1e-9).floor() + 1.0;
    if n_f > 4001.0 {
        return Err(RobotError::InvalidArgument(format!("stepping area of {n_f} cells a side is too fine")));
    }
    let n = n_f as usize;
    let home = robot.swing_home(o.support);
    // Offsets symmetric about the centre, so mirrored rasters have exactly mirrored cells.
    let mid = (n - 1) as f64 / 2.0;
    let axis = |c: f64| (0..n).map(|i| c + (i as f64 - mid) * o.resolution).collect::<Vec<f64>>();
    let (xs, ys) = (axis(home.x), axis(home.y));
    let cells: Vec<(CellClass, bool)> = (0..n * n)
        .into_par_iter()
        .map(|k| {
            let p = Pose2::new(xs[k % n], ys[k / n], o.foot_turn);
            let c = robot.classify_step(o.posture, o.support, p);
            (c, robot.usable_given(c, o.support, &p))
        })
        .collect();
    let (classes, usable): (Vec<_>, Vec<_>) = cells.into_iter().unzip();
    let usable_area = usable.iter().filter(|u| **u).count() as f64 * o.resolution * o.resolution;
    let max_step_length = straight_reach(robot, o.posture, o.support, o.foot_turn);
    let lateral_range = lateral_reach(robot, o.posture, o.support, o.foot_turn);
    Ok(SteppingArea {
        posture: o.posture,
        support: o.support,
        xs,
        ys,
        classes,
        usable,
        max_step_length,
        gap: max_step_length - robot.foot_length(),
        usable_area,
        lateral_range,
        foot_length: robot.foot_length(),
        foot_width: robot.foot_width(),
        stance_width: robot.stance_width(),
    })
}

const MARCH: f64 = 0.0025;

fn straight_reach(robot: &Robot, posture: Posture, support: Foot, turn: f64) -> f64 {
    let y = robot.swing_home(support).y;
    reach(|x| robot.is_usable_step_strict(posture, support, Pose2::new(x, y, turn)), MARCH, 2.0)
}

fn lateral_reach(robot: &Robot, posture: Posture, support: Foot, turn: f64) -> f64 {
    let w = robot.stance_width();
    reach(
        |u| robot.is_usable_step_strict(posture, support, Pose2::new(0.0, -support.side() * (w + u), turn)),
        MARCH,
        2.0,
    )
}

/// Largest twist `t` such that the side-by-side placement `(0, ∓w, ±t)` is usable.
fn twist_reach(robot: &Robot, support: Foot, sign: f64) -> f64 {
    let home = robot.swing_home(support);
    reach(|t| robot.is_usable_step_strict(Posture::Normal, support, Pose2::new(home.x, home.y, sign * t)), 0.01, 3.0)
}

/// Number of twist samples checked by the extended-step search.
const EXTENDED_SAMPLES: usize = 16;

/// Largest s such that, for every sampled t in [0, max_twist · upto / 16], the swing foot
/// turned outward by t and moved s along its new heading, `(s cos t, ∓(w + s sin t), ∓t)`, is
/// usable.
fn extended_reach(robot: &Robot, support: Foot, max_twist: f64, upto: usize) -> f64 {
    let w = robot.stance_width();
    let side = -support.side();
    reach(
        |s| {
            (0..=upto).all(|k| {
                let t = max_twist * k as f64 / EXTENDED_SAMPLES as f64;
                robot.is_usable_step_strict(
                    Posture::Normal,
                    support,
                    Pose2::new(s * t.cos(), side * (w + s * t.sin()), side * t),
                )
            })
        },
        MARCH,
        2.0,
    )
}

/// Fills [`WalkingParams`] from the analysis; each figure is the smaller over the two
/// supports, so both feet can make every step the planner plans.
pub(crate) fn derive_params(robot: &Robot) -> Result<WalkingParams, RobotError> {
    let both = |f: &dyn Fn(Foot) -> f64| f(Foot::Left).min(f(Foot::Right));
    let max_step_length = both(&|s| straight_reach(robot, Posture::Normal, s, 0.0));
    let lateral_range = both(&|s| lateral_reach(robot, Posture::Normal, s, 0.0));
    let max_twist = both(&|s| twist_reach(robot, s, 1.0).min(twist_reach(robot, s, -1.0)));
    // At the full twist the foot may not move at all when the joint that bounds the twist is
    // the one the extension tightens (iCub's hip roll): then the largest sampled fraction of
    // the twist at which it can still move sets the figure (the planner checks each step).
    let extended_step_length = (1..=EXTENDED_SAMPLES)
        .rev()
        .map(|upto| both(&|s| extended_reach(robot, s, max_twist, upto)))
        .find(|&e| e > 0.0)
        .unwrap_or(0.0);
    let enhanced_reach = both(&|s| straight_reach(robot, Posture::Enhanced, s, 0.0));
    let (arm_span, arm_height, widest_arm) = robot.arm_extent()?;
    let h = robot.swing_heights();
    let p = WalkingParams {
        foot_length: robot.foot_length(),
        foot_width: robot.foot_width(),
        stance_width: robot.stance_width(),
        arm_span,
        arm_height,
        max_step_length,
        lateral_range,
        max_twist,
        extended_step_length,
        enhanced_reach,
        step_over_height: robot.ankle_height(),
        step_over_width: (enhanced_reach - robot.foot_length()).max(0.0),
        normal_swing_height: h.normal,
        enhanced_swing_height: h.enhanced,
    };
    super::bounds::check(robot, &p, widest_arm)?;
    p.validate().map_err(RobotError::Analysis)?;
    Ok(p)
}
