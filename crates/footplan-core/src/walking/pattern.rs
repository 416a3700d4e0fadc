//! The walking pattern: the timed plan, its swings and the CoM, sampled at the preview
//! controller's rate, with the checks a controller relies on.

use nalgebra::Point2;
use serde::{Deserialize, Serialize};

use super::preview::{PreviewController, PreviewOptions};
use super::swing::{SwingOptions, SwingPlan, sole_box_hit};
use super::timing::{PhaseKind, TimedPlan, TimingOptions};
use super::zmp::{phase_polygon, reference_heel_to_toe, signed_margin};
use super::{GRAVITY, Result, WalkingError, positive, smoothstep5};
use crate::geometry::Foot;
use crate::planner::Plan;
use crate::robot::{Posture, Robot};
use crate::scene::Scene;

/// Everything the pattern is made with. `Default` holds Saika-3's figures (CoM 0.45 m high in
/// the normal posture); [`WalkOptions::for_robot`] takes them from a URDF.
///
/// ```
/// let o = footplan_core::walking::WalkOptions::for_robot(&footplan_core::robot::Robot::saika3().unwrap()).unwrap();
/// assert!(o.enhanced_com_height < o.preview.com_height);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WalkOptions {
    /// Phase durations.
    pub timing: TimingOptions,
    /// Swing shapes and the sole and ankle dimensions.
    pub swing: SwingOptions,
    /// Sample period, normal CoM height, preview horizon and weights.
    pub preview: PreviewOptions,
    /// CoM height while stepping in the enhanced (lowered-hip) posture, metres.
    pub enhanced_com_height: f64,
    /// On one foot the ZMP reference rolls from this far behind the sole centre to this far
    /// ahead of it (heel to toe), metres; 0 keeps it at the centre.
    pub heel_to_toe: f64,
}

impl Default for WalkOptions {
    fn default() -> Self {
        Self {
            timing: TimingOptions::default(),
            swing: SwingOptions::default(),
            preview: PreviewOptions::default(),
            enhanced_com_height: 0.38,
            heel_to_toe: 0.03,
        }
    }
}

impl WalkOptions {
    /// Defaults with the robot's dimensions: sole, ankle height, and the CoM heights of its
    /// balanced normal and enhanced postures (pelvis height plus the CoM in the pelvis frame);
    /// for a robot whose CoM stands higher than 0.55 m, phases lengthened by the square root of
    /// the ratio, and for a sole shorter than 12 cm a heel-to-toe roll of a quarter of it.
    ///
    /// ```
    /// let o = footplan_core::walking::WalkOptions::for_robot(&footplan_core::robot::Robot::saika3().unwrap()).unwrap();
    /// assert!(o.preview.com_height > 0.3 && o.preview.com_height < 0.6);
    /// ```
    pub fn for_robot(robot: &Robot) -> Result<WalkOptions> {
        let height = |p: Posture| -> Result<f64> {
            let q = robot.posture_q(p, Foot::Left)?;
            Ok(robot.pelvis_pose(p, Foot::Left).translation.vector.z + robot.center_of_mass(&q)?.z)
        };
        let mut o = WalkOptions::default();
        o.preview.com_height = height(Posture::Normal)?;
        o.enhanced_com_height = height(Posture::Enhanced)?;
        o.swing.foot_length = robot.foot_length();
        o.swing.foot_width = robot.foot_width();
        o.swing.ankle_height = robot.ankle_height();
        // A taller robot is a slower pendulum: its phases last longer by the square root of its
        // CoM height over the one the default durations are made for (dynamic similarity), or
        // the preview controller must start it with a jolt (5 times Saika-3: the ZMP 1.9 m off
        // its reference at t = 0.01 s).
        let slower = (o.preview.com_height / DURATIONS_COM_HEIGHT).sqrt().max(1.0);
        let t = &mut o.timing;
        for d in
            [&mut t.single_support, &mut t.double_support, &mut t.initial_double_support, &mut t.final_double_support]
        {
            *d = (*d * slower).min(60.0);
        }
        // The roll stays well inside the sole: 3 cm, or a quarter of a shorter sole's length.
        o.heel_to_toe = o.heel_to_toe.min(0.25 * o.swing.foot_length);
        Ok(o)
    }

    /// Checks every part.
    ///
    /// ```
    /// let mut o = footplan_core::walking::WalkOptions::default();
    /// o.enhanced_com_height = 0.0;
    /// assert!(o.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<()> {
        self.timing.validate()?;
        self.swing.validate()?;
        self.preview.validate()?;
        let ht = self.heel_to_toe;
        if !(ht.is_finite() && ht >= 0.0 && ht < 0.5 * self.swing.foot_length) {
            return Err(WalkingError::Option(format!(
                "heel_to_toe must be within [0, foot_length / 2 = {}) m, got {ht}",
                0.5 * self.swing.foot_length
            )));
        }
        let h = self.enhanced_com_height;
        if !(positive(h) && h <= self.preview.com_height) {
            return Err(WalkingError::Option(format!(
                "enhanced_com_height must be within (0, com_height = {}] m, got {h}",
                self.preview.com_height
            )));
        }
        Ok(())
    }
}

/// What the checks found. Margins in metres; a negative ZMP margin is an excursion.
///
/// ```
/// let c = footplan_core::walking::PatternChecks::default();
/// assert_eq!(c.zmp_excursions, 0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct PatternChecks {
    /// Samples.
    pub samples: usize,
    /// Samples whose ZMP (cart-table, with the CoM's vertical motion) is outside the
    /// support polygon.
    pub zmp_excursions: usize,
    /// Smallest distance of the ZMP inside the support polygon over all samples.
    pub min_zmp_margin: f64,
    /// Largest distance between the ZMP and its reference.
    pub max_tracking_error: f64,
    /// Root-mean-square distance between the ZMP and its reference.
    pub rms_tracking_error: f64,
    /// (sample, foot) pairs whose leg prism below the ankle top meets an obstacle box.
    pub sole_intersections: usize,
    /// Smallest height of a sole above an obstacle it is over (`None`: never over one).
    pub min_sole_clearance: Option<f64>,
}

/// The CoM height, metres, that the default phase durations suit (Saika-3's is 0.53 m);
/// [`WalkOptions::for_robot`] lengthens them for taller robots.
const DURATIONS_COM_HEIGHT: f64 = 0.55;

/// Most samples a [`WalkPattern`] holds: 2.8 hours of walking at the default 10 ms, some
/// 300 MB of arrays. A longer walk is refused with [`WalkingError::TooManySamples`] before
/// anything is allocated, rather than exhausting memory.
///
/// ```
/// use footplan_core::walking::{MAX_SAMPLES, PreviewOptions};
/// let hours = MAX_SAMPLES as f64 * PreviewOptions::default().dt / 3600.0;
/// assert!(hours > 2.0);
/// ```
pub const MAX_SAMPLES: usize = 1_000_000;

/// The sampled walking pattern. Arrays are parallel, one entry per sample `t[k] = k · dt`.
///
/// ```
/// use footplan_core::walking::{WalkOptions, WalkPattern};
/// use footplan_core::scene::Scene;
/// let plan = footplan_core::walking::timing::example_plan();
/// let scene = Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":0.45,"y":0},"obstacles":[]}"#).unwrap();
/// let w = WalkPattern::generate(&plan, &scene, &WalkOptions::default()).unwrap();
/// assert_eq!(w.t.len(), w.com.len());
/// assert!(w.checks().min_zmp_margin > 0.0);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WalkPattern {
    /// Options used.
    pub options: WalkOptions,
    /// The timed plan.
    pub timed: TimedPlan,
    /// The swings.
    pub swings: SwingPlan,
    /// Sample times, seconds.
    pub t: Vec<f64>,
    /// Phase index (into `timed.phases`) of every sample.
    pub phase: Vec<usize>,
    /// CoM position.
    pub com: Vec<[f64; 3]>,
    /// CoM velocity.
    pub com_vel: Vec<[f64; 3]>,
    /// CoM acceleration.
    pub com_acc: Vec<[f64; 3]>,
    /// ZMP reference.
    pub zmp_ref: Vec<[f64; 2]>,
    /// ZMP of the CoM motion (cart-table model with the vertical motion).
    pub zmp: Vec<[f64; 2]>,
    /// Signed distance of the ZMP inside the support polygon.
    pub zmp_margin: Vec<f64>,
    /// Left sole `[x, y, z, yaw]`.
    pub left: Vec<[f64; 4]>,
    /// Right sole `[x, y, z, yaw]`.
    pub right: Vec<[f64; 4]>,
    checks: PatternChecks,
}

impl WalkPattern {
    /// Times the plan, shapes the swings over `scene`'s obstacles, runs the preview
    /// controller along the ZMP reference and checks the result.
    ///
    /// ```
    /// use footplan_core::walking::{WalkOptions, WalkPattern};
    /// let plan = footplan_core::walking::timing::example_plan();
    /// let scene = footplan_core::scene::Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":0.45,"y":0},"obstacles":[]}"#).unwrap();
    /// let mut o = WalkOptions::default();
    /// o.preview.dt = -1.0;
    /// assert!(WalkPattern::generate(&plan, &scene, &o).is_err());
    /// ```
    pub fn generate(plan: &Plan, scene: &Scene, opts: &WalkOptions) -> Result<WalkPattern> {
        opts.validate()?;
        let controller = PreviewController::new(&opts.preview)?;
        let timed = TimedPlan::from_plan(plan, &opts.timing)?;
        let samples = timed.duration / opts.preview.dt + 1.0;
        if !samples.is_finite() || samples > MAX_SAMPLES as f64 {
            return Err(WalkingError::TooManySamples {
                samples,
                duration_s: timed.duration,
                dt: opts.preview.dt,
                limit: MAX_SAMPLES,
            });
        }
        let swings = SwingPlan::new(&timed, &scene.obstacles, &opts.swing)?;
        let mut w = Self::sample(opts, &controller, timed, swings);
        w.checks = w.check(&scene.obstacles);
        Ok(w)
    }

    /// The checks' findings.
    ///
    /// ```
    /// # use footplan_core::walking::{WalkOptions, WalkPattern};
    /// # let plan = footplan_core::walking::timing::example_plan();
    /// # let scene = footplan_core::scene::Scene::from_json(r#"{"start":{"x":0,"y":0},"goal":{"x":0.45,"y":0},"obstacles":[]}"#).unwrap();
    /// let w = WalkPattern::generate(&plan, &scene, &WalkOptions::default()).unwrap();
    /// assert_eq!(w.checks().samples, w.t.len());
    /// ```
    pub fn checks(&self) -> &PatternChecks {
        &self.checks
    }

    fn sample(opts: &WalkOptions, ctl: &PreviewController, timed: TimedPlan, swings: SwingPlan) -> WalkPattern {
        let dt = opts.preview.dt;
        let n = (timed.duration / dt).round() as usize + 1;
        let t: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
        let mut phase = Vec::with_capacity(n);
        let mut k_ph = 0;
        for &tk in &t {
            // Samples are in time order: advance the phase cursor instead of searching.
            while k_ph + 1 < timed.phases.len() && timed.phases[k_ph + 1].t0 <= tk + 1e-9 {
                k_ph += 1;
            }
            phase.push(k_ph);
        }
        let refs: Vec<Point2<f64>> =
            t.iter().zip(&phase).map(|(&tk, &k)| reference_heel_to_toe(&timed, k, tk, opts.heel_to_toe)).collect();
        let rx: Vec<f64> = refs.iter().map(|p| p.x).collect();
        let ry: Vec<f64> = refs.iter().map(|p| p.y).collect();
        let [(sx, _), (sy, _)] = ctl.track_xy([&rx, &ry], [[rx[0], 0.0, 0.0], [ry[0], 0.0, 0.0]]);
        let heights = HeightProfile::new(&timed, opts.preview.com_height, opts.enhanced_com_height);
        let mut com = Vec::with_capacity(n);
        let mut com_vel = Vec::with_capacity(n);
        let mut com_acc = Vec::with_capacity(n);
        let mut zmp = Vec::with_capacity(n);
        for k in 0..n {
            let (z, zd, zdd) = heights.at(t[k]);
            com.push([sx[k][0], sy[k][0], z]);
            com_vel.push([sx[k][1], sy[k][1], zd]);
            com_acc.push([sx[k][2], sy[k][2], zdd]);
            // Cart-table ZMP with vertical motion: p = c − z c̈ / (g + z̈).
            let f = z / (GRAVITY + zdd);
            zmp.push([sx[k][0] - f * sx[k][2], sy[k][0] - f * sy[k][2]]);
        }
        let mut left = Vec::with_capacity(n);
        let mut right = Vec::with_capacity(n);
        for k in 0..n {
            let ph = &timed.phases[phase[k]];
            let mut soles = [ph.left, ph.right].map(|p| [p.x, p.y, 0.0, p.theta]);
            if ph.kind == PhaseKind::Single
                && let Some(s) = ph.step
            {
                let foot = timed.steps[s].foot;
                soles[super::timing::idx(foot)] = swings.swings[s].sole_at(t[k]);
            }
            left.push(soles[0]);
            right.push(soles[1]);
        }
        let zmp_ref = refs.iter().map(|p| [p.x, p.y]).collect();
        WalkPattern {
            options: *opts,
            timed,
            swings,
            t,
            phase,
            com,
            com_vel,
            com_acc,
            zmp_ref,
            zmp,
            zmp_margin: Vec::new(),
            left,
            right,
            checks: PatternChecks::default(),
        }
    }

    fn check(&mut self, obstacles: &[crate::scene::Obstacle]) -> PatternChecks {
        let (l, w) = (self.options.swing.foot_length, self.options.swing.foot_width);
        let ankle = self.options.swing.ankle_height;
        let polys: Vec<Vec<Point2<f64>>> = self.timed.phases.iter().map(|p| phase_polygon(p, l, w)).collect();
        let n = self.t.len();
        let mut c = PatternChecks { samples: n, min_zmp_margin: f64::INFINITY, ..Default::default() };
        let mut sq = 0.0;
        self.zmp_margin = Vec::with_capacity(n);
        for k in 0..n {
            let z = Point2::new(self.zmp[k][0], self.zmp[k][1]);
            let m = signed_margin(&z, &polys[self.phase[k]]);
            self.zmp_margin.push(m);
            c.min_zmp_margin = c.min_zmp_margin.min(m);
            if m < 0.0 {
                c.zmp_excursions += 1;
            }
            let e = ((z.x - self.zmp_ref[k][0]).powi(2) + (z.y - self.zmp_ref[k][1]).powi(2)).sqrt();
            c.max_tracking_error = c.max_tracking_error.max(e);
            sq += e * e;
        }
        // Soles: a standing sole once per phase, a swinging sole at every sample against the
        // obstacles whose boxes meet its swing's bounding box.
        for (i, ph) in self.timed.phases.iter().enumerate() {
            let swinging = (ph.kind == PhaseKind::Single).then(|| ph.step.map(|s| self.timed.steps[s].foot)).flatten();
            let ks = self.phase.partition_point(|&p| p < i)..self.phase.partition_point(|&p| p <= i);
            for foot in [Foot::Left, Foot::Right] {
                if Some(foot) == swinging {
                    continue;
                }
                let s = ph.sole(foot);
                if sole_box_hit([s.x, s.y, 0.0, s.theta], l, w, ankle, obstacles).is_some() {
                    c.sole_intersections += ks.len();
                }
            }
            let Some(foot) = swinging else { continue };
            let track = |k: usize| if foot == Foot::Left { self.left[k] } else { self.right[k] };
            let r = 0.5 * (l * l + w * w).sqrt();
            let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
            for k in ks.clone() {
                let s = track(k);
                lo = [lo[0].min(s[0] - r), lo[1].min(s[1] - r)];
                hi = [hi[0].max(s[0] + r), hi[1].max(s[1] + r)];
            }
            let near: Vec<crate::scene::Obstacle> = obstacles
                .iter()
                .filter(|o| {
                    let (a, b) = o.aabb();
                    b.x > lo[0] && a.x < hi[0] && b.y > lo[1] && a.y < hi[1]
                })
                .cloned()
                .collect();
            if near.is_empty() {
                continue;
            }
            for k in ks {
                let sole = track(k);
                if sole_box_hit(sole, l, w, ankle, &near).is_some() {
                    c.sole_intersections += 1;
                }
                let corners =
                    crate::geometry::sole_corners(&crate::geometry::Pose2::new(sole[0], sole[1], sole[3]), l, w);
                for o in near.iter().filter(|o| o.overlaps_polygon(&corners)) {
                    let gap = sole[2] - o.height;
                    c.min_sole_clearance = Some(c.min_sole_clearance.map_or(gap, |g: f64| g.min(gap)));
                }
            }
        }
        c.rms_tracking_error = (sq / n.max(1) as f64).sqrt();
        c
    }
}

/// The CoM height: the normal height, lowered for enhanced steps — halfway down at an enhanced
/// lift-off, fully down (the enhanced posture's height) at its touch-down — and back up between
/// the last enhanced touch-down and the middle of the next swing; between knots a quintic blend
/// (bounded vertical acceleration, counted in the ZMP).
struct HeightProfile {
    /// (time, height) knots; between two knots of different height, a quintic blend.
    knots: Vec<(f64, f64)>,
}

impl HeightProfile {
    fn new(timed: &TimedPlan, normal: f64, low: f64) -> Self {
        let ss: Vec<(f64, f64, bool)> =
            timed.phases.iter().filter(|p| p.kind == PhaseKind::Single).map(|p| (p.t0, p.t1, p.enhanced)).collect();
        // An enhanced swing lifts off halfway down and touches down at the enhanced height:
        // the far reach comes at touch-down, while lifting the foot 0.12 m from the lowest
        // posture folds the swing leg to its ankle limit.
        let half = 0.5 * (normal + low);
        let mut knots = vec![(0.0, normal)];
        for (i, &(t0, t1, enh)) in ss.iter().enumerate() {
            let prev_enh = i > 0 && ss[i - 1].2;
            if enh {
                knots.push((t0, half));
                knots.push((t1, low));
            } else {
                // Back up from the last enhanced touch-down to the middle of this swing.
                let start = if prev_enh { 0.5 * (t0 + t1) } else { t0 };
                knots.push((start, normal));
                knots.push((t1, normal));
            }
        }
        knots.push((timed.duration, normal));
        Self { knots }
    }

    /// Height, vertical velocity and acceleration at `t`.
    fn at(&self, t: f64) -> (f64, f64, f64) {
        let k = self.knots.partition_point(|&(tk, _)| tk <= t);
        if k == 0 {
            return (self.knots[0].1, 0.0, 0.0);
        }
        if k >= self.knots.len() {
            return (self.knots[self.knots.len() - 1].1, 0.0, 0.0);
        }
        let (t0, h0) = self.knots[k - 1];
        let (t1, h1) = self.knots[k];
        let d = t1 - t0;
        if d <= 0.0 || h0 == h1 {
            return (h0, 0.0, 0.0);
        }
        let s = (t - t0) / d;
        let dh = h1 - h0;
        let v = 30.0 * s * s * (1.0 - s) * (1.0 - s) / d;
        let a = (60.0 * s - 180.0 * s * s + 120.0 * s * s * s) / (d * d);
        (h0 + dh * smoothstep5(s), dh * v, dh * a)
    }
}
