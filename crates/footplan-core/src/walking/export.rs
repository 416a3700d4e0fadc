//! The timed contact sequence as versioned JSON, `"format": "footplan.timed/1"` (documented in
//! `docs/walking.md`): steps with lift-off and touch-down, support phases, the sole contacts a
//! controller schedules, the checks, and optionally every sample of the pattern.

use serde_json::{Value, json};

use super::pattern::WalkPattern;
use super::swing::SwingProfile;
use super::timing::PhaseKind;
use crate::geometry::{Foot, Pose2};

/// The format tag; readers should refuse any other major version.
pub const FORMAT: &str = "footplan.timed/1";

fn pose(p: &Pose2) -> Value {
    json!({"x": p.x, "y": p.y, "theta": p.theta})
}

/// One sole contact: a foot flat on the floor at `pose` from `t_on` to `t_off`.
///
/// ```
/// # use footplan_core::walking::{WalkOptions, WalkPattern};
/// # let plan = footplan_core::walking::timing::example_plan();
/// # let scene = footplan_core::scene::Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":0.45,"y":0},"obstacles":[]}"#).unwrap();
/// let w = WalkPattern::generate(&plan, &scene, &WalkOptions::default()).unwrap();
/// let c = footplan_core::walking::export::contacts(&w);
/// assert_eq!(c.len(), plan.footsteps.len()); // every placement is one contact
/// assert_eq!(c[0].t_on, 0.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Contact {
    /// The foot.
    pub foot: Foot,
    /// Sole-centre pose.
    pub pose: Pose2,
    /// Touch-down time (0 for the initial feet), seconds.
    pub t_on: f64,
    /// Lift-off time (the end of the walk for the final feet), seconds.
    pub t_off: f64,
}

/// The sole contacts of a walk in order of touch-down.
///
/// ```
/// # use footplan_core::walking::{WalkOptions, WalkPattern};
/// # let plan = footplan_core::walking::timing::example_plan();
/// # let scene = footplan_core::scene::Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":0.45,"y":0},"obstacles":[]}"#).unwrap();
/// let w = WalkPattern::generate(&plan, &scene, &WalkOptions::default()).unwrap();
/// let c = footplan_core::walking::export::contacts(&w);
/// assert!(c.iter().all(|k| k.t_off > k.t_on));
/// ```
pub fn contacts(w: &WalkPattern) -> Vec<Contact> {
    let timed = &w.timed;
    let mut out: Vec<Contact> = Vec::with_capacity(timed.steps.len() + 2);
    let mut open: [Option<usize>; 2] = [None, None];
    for (k, foot) in [Foot::Left, Foot::Right].into_iter().enumerate() {
        open[k] = Some(out.len());
        out.push(Contact { foot, pose: timed.initial[k], t_on: 0.0, t_off: timed.duration });
    }
    for s in &timed.steps {
        let k = super::timing::idx(s.foot);
        if let Some(i) = open[k] {
            out[i].t_off = s.lift_off;
        }
        open[k] = Some(out.len());
        out.push(Contact { foot: s.foot, pose: s.to, t_on: s.touch_down, t_off: timed.duration });
    }
    out
}

/// The walk as `footplan.timed/1` JSON; with `samples`, every sample of the pattern too.
///
/// ```
/// use footplan_core::walking::{WalkOptions, WalkPattern, export::to_value};
/// # let plan = footplan_core::walking::timing::example_plan();
/// # let scene = footplan_core::scene::Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":0.45,"y":0},"obstacles":[]}"#).unwrap();
/// let w = WalkPattern::generate(&plan, &scene, &WalkOptions::default()).unwrap();
/// let v = to_value(&w, true);
/// assert_eq!(v["format"], "footplan.timed/1");
/// assert_eq!(v["samples"]["t"].as_array().unwrap().len(), w.t.len());
/// assert!(to_value(&w, false).get("samples").is_none());
/// ```
pub fn to_value(w: &WalkPattern, samples: bool) -> Value {
    let o = &w.options;
    let steps: Vec<Value> = w
        .timed
        .steps
        .iter()
        .zip(&w.swings.swings)
        .map(|(s, sw)| {
            let swing = match sw.profile {
                SwingProfile::Bell { apex } => json!({"type": "bell", "height": apex}),
                SwingProfile::StepOver { height, base, rise, fall, travel } => {
                    json!({"type": "step_over", "height": height, "base": base, "rise": rise, "fall": fall, "travel": travel})
                }
            };
            json!({
                "index": s.index, "foot": s.foot.name(), "kind": s.kind.name(),
                "from": pose(&s.from), "to": pose(&s.to),
                "lift_off": s.lift_off, "touch_down": s.touch_down,
                "swing": swing, "obstacles_under": sw.obstacles_under, "obstacle_height": sw.obstacle_height,
            })
        })
        .collect();
    let phases: Vec<Value> = w
        .timed
        .phases
        .iter()
        .map(|p| {
            json!({
                "kind": if p.kind == PhaseKind::Double { "double" } else { "single" },
                "t0": p.t0, "t1": p.t1,
                "support": p.support.map(|f| f.name()),
                "left": pose(&p.left), "right": pose(&p.right),
                "step": p.step,
            })
        })
        .collect();
    let contacts: Vec<Value> = contacts(w)
        .iter()
        .map(|c| json!({"foot": c.foot.name(), "pose": pose(&c.pose), "t_on": c.t_on, "t_off": c.t_off}))
        .collect();
    let mut v = json!({
        "format": FORMAT,
        "dt": o.preview.dt,
        "duration": w.timed.duration,
        "com_height": o.preview.com_height,
        "enhanced_com_height": o.enhanced_com_height,
        "foot": {"length": o.swing.foot_length, "width": o.swing.foot_width, "ankle_height": o.swing.ankle_height},
        "timing": o.timing,
        "steps": steps,
        "phases": phases,
        "contacts": contacts,
        "checks": w.checks(),
    });
    if samples {
        v["samples"] = json!({
            "t": w.t, "phase": w.phase, "com": w.com, "com_vel": w.com_vel, "com_acc": w.com_acc,
            "zmp_ref": w.zmp_ref, "zmp": w.zmp, "zmp_margin": w.zmp_margin, "left": w.left, "right": w.right,
        });
    }
    v
}
