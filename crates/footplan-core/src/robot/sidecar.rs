//! The `<stem>.footplan.json` sidecar: what a URDF does not say about walking.
//!
//! ```json
//! {
//!   "legs": {
//!     "left":  { "foot": "l_foot", "joints": ["l_hip_yaw", "l_hip_roll", "l_hip_pitch", "l_knee", "l_ankle_pitch", "l_ankle_roll"] },
//!     "right": { "foot": "r_foot", "joints": ["r_hip_yaw", "r_hip_roll", "r_hip_pitch", "r_knee", "r_ankle_pitch", "r_ankle_roll"] }
//!   },
//!   "sole": { "length": 0.18, "width": 0.10, "offset": [0.0, 0.0, -0.106] },
//!   "postures": { "normal": { "knee": 0.9 }, "enhanced": { "knee": 1.5 } },
//!   "swing_height": { "normal": 0.05, "enhanced": 0.12 },
//!   "arm_links": ["l_upper_arm", "l_forearm", "r_upper_arm", "r_forearm"]
//! }
//! ```
//! `sole` is optional when the foot links carry a `<collision><box>` (its bottom face is the
//! sole); `legs` when the tree shows them; `postures` when the robot can take the default
//! bends (see [`PosturesSpec::default`]); `swing_height` and `arm_links` are optional with the
//! defaults of [`Sidecar::default`]; `up` (see [`UpAxis`]) only for a model not drawn z-up.

use serde::{Deserialize, Serialize};

/// Parsed sidecar. See the module docs for the format.
///
/// ```
/// let s = footplan_core::robot::Sidecar::from_json(r#"{"swing_height": {"normal": 0.04, "enhanced": 0.1}}"#, "x.json").unwrap();
/// assert_eq!(s.swing_height.normal, 0.04);
/// ```
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sidecar {
    /// The two legs; inferred from link names when absent.
    #[serde(default)]
    pub legs: Option<LegsSpec>,
    /// The sole rectangle; read from the foot links' collision boxes when absent.
    #[serde(default)]
    pub sole: Option<SoleSpec>,
    /// Posture definitions; when absent, found from the robot (see [`PosturesSpec::default`]).
    #[serde(default)]
    pub postures: Option<PosturesSpec>,
    /// Foot lift per posture.
    #[serde(default)]
    pub swing_height: SwingHeights,
    /// Links whose collision boxes (or centres of mass) give arm span and arm height;
    /// inferred from names containing "arm" or "hand" when absent.
    #[serde(default)]
    pub arm_links: Option<Vec<String>>,
    /// Distance between sole centres in the normal stance; by default the distance at q = 0.
    #[serde(default)]
    pub stance_width: Option<f64>,
    /// Whether the URDF's joint limits bound the postures and steps (`"urdf"`, the default)
    /// or not (`"ignore"`, for a model whose limits are known to be wrong).
    #[serde(default)]
    pub joint_limits: JointLimits,
    /// Which axis of the root link points up (`"+z"`, URDF's convention and the default;
    /// `"+y"` for a model drawn y-up, and so on).
    #[serde(default)]
    pub up: UpAxis,
}

/// The axis of a URDF's root frame that points up. URDF is z-up; some models (biomechanics
/// exports, game-engine rigs) are drawn y-up, their legs hanging along −y, and are loaded
/// upright only when the sidecar says so.
///
/// ```
/// use footplan_core::robot::UpAxis;
/// let u: UpAxis = serde_json::from_str("\"+y\"").unwrap();
/// assert_eq!(u, UpAxis::PlusY);
/// assert_eq!(UpAxis::default(), UpAxis::PlusZ);
/// assert_eq!("-x".parse::<UpAxis>().unwrap(), UpAxis::MinusX);
/// assert!("up".parse::<UpAxis>().is_err());
/// // The root frame turned so that the axis named points along +z.
/// let r = UpAxis::PlusY.rpy();
/// assert!((r[0] - std::f64::consts::FRAC_PI_2).abs() < 1e-12 && r[1] == 0.0 && r[2] == 0.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum UpAxis {
    /// +z up (URDF's convention).
    #[default]
    #[serde(rename = "+z")]
    PlusZ,
    /// −z up.
    #[serde(rename = "-z")]
    MinusZ,
    /// +y up.
    #[serde(rename = "+y")]
    PlusY,
    /// −y up.
    #[serde(rename = "-y")]
    MinusY,
    /// +x up.
    #[serde(rename = "+x")]
    PlusX,
    /// −x up.
    #[serde(rename = "-x")]
    MinusX,
}

impl UpAxis {
    /// Every axis, URDF's first.
    pub const ALL: [UpAxis; 6] =
        [UpAxis::PlusZ, UpAxis::MinusZ, UpAxis::PlusY, UpAxis::MinusY, UpAxis::PlusX, UpAxis::MinusX];

    /// Roll, pitch and yaw of the fixed turn that takes this axis onto +z (what a new root
    /// above the model's root applies).
    pub fn rpy(self) -> [f64; 3] {
        use std::f64::consts::{FRAC_PI_2, PI};
        match self {
            UpAxis::PlusZ => [0.0, 0.0, 0.0],
            UpAxis::MinusZ => [PI, 0.0, 0.0],
            UpAxis::PlusY => [FRAC_PI_2, 0.0, 0.0],
            UpAxis::MinusY => [-FRAC_PI_2, 0.0, 0.0],
            UpAxis::PlusX => [0.0, -FRAC_PI_2, 0.0],
            UpAxis::MinusX => [0.0, FRAC_PI_2, 0.0],
        }
    }

    /// The sidecar's spelling: `"+z"`, `"-y"`, ….
    pub fn name(self) -> &'static str {
        match self {
            UpAxis::PlusZ => "+z",
            UpAxis::MinusZ => "-z",
            UpAxis::PlusY => "+y",
            UpAxis::MinusY => "-y",
            UpAxis::PlusX => "+x",
            UpAxis::MinusX => "-x",
        }
    }
}

impl std::str::FromStr for UpAxis {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        UpAxis::ALL
            .into_iter()
            .find(|u| u.name() == s)
            .ok_or_else(|| format!("the up axis must be one of +z, -z, +y, -y, +x, -x, not '{s}'"))
    }
}

/// Whether the URDF's joint limits bound what the robot may do.
///
/// Some published models carry limits that contradict the robot itself: `simple_humanoid`
/// of example-robot-data declares a right ankle pitch of [0, 2.618] rad while its own SRDF
/// half-sitting pose holds −0.419 rad. `Ignore` plans such a model as if its revolute and
/// prismatic joints were unlimited; the declared ranges still tell which way a knee flexes.
/// Plans made so are only as good as that assumption, so it must be asked for by name.
///
/// ```
/// use footplan_core::robot::JointLimits;
/// let l: JointLimits = serde_json::from_str("\"ignore\"").unwrap();
/// assert_eq!(l, JointLimits::Ignore);
/// assert_eq!(JointLimits::default(), JointLimits::Urdf);
/// assert_eq!("urdf".parse::<JointLimits>().unwrap(), JointLimits::Urdf);
/// assert!("loose".parse::<JointLimits>().is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum JointLimits {
    /// The URDF's limits bound every posture and step (the default).
    #[default]
    Urdf,
    /// No limit bounds a posture or step.
    Ignore,
}

impl JointLimits {
    /// The name used in JSON, Python and on the command line.
    ///
    /// ```
    /// assert_eq!(footplan_core::robot::JointLimits::Ignore.name(), "ignore");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            JointLimits::Urdf => "urdf",
            JointLimits::Ignore => "ignore",
        }
    }
}

impl std::str::FromStr for JointLimits {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "urdf" => Ok(JointLimits::Urdf),
            "ignore" => Ok(JointLimits::Ignore),
            other => Err(format!("joint limits must be 'urdf' or 'ignore', not '{other}'")),
        }
    }
}

/// Both legs.
///
/// ```
/// let l: footplan_core::robot::LegsSpec = serde_json::from_str(
///     r#"{"left": {"foot": "lf", "joints": []}, "right": {"foot": "rf", "joints": []}}"#).unwrap();
/// assert_eq!(l.right.foot, "rf");
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LegsSpec {
    /// Left leg.
    pub left: LegSpec,
    /// Right leg.
    pub right: LegSpec,
}

/// One leg: foot link and its six joints from hip yaw to ankle roll.
///
/// ```
/// let l: footplan_core::robot::LegSpec = serde_json::from_str(r#"{"foot": "lf", "joints": ["a"]}"#).unwrap();
/// assert_eq!(l.joints.len(), 1);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LegSpec {
    /// Foot link name.
    pub foot: String,
    /// Hip yaw, hip roll, hip pitch, knee pitch, ankle pitch, ankle roll (root to foot).
    pub joints: Vec<String>,
}

/// Sole rectangle in the foot link frame.
///
/// ```
/// let s: footplan_core::robot::SoleSpec = serde_json::from_str(r#"{"length": 0.2, "width": 0.1, "offset": [0, 0, -0.1]}"#).unwrap();
/// assert_eq!(s.offset[2], -0.1);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SoleSpec {
    /// Length along the foot (m).
    pub length: f64,
    /// Width across the foot (m).
    pub width: f64,
    /// Sole centre (on the floor) in the foot link frame (m).
    pub offset: [f64; 3],
}

/// The two postures. Without a sidecar the defaults (knee 0.6 and 1.2 rad) are used when the
/// robot can balance in them; otherwise the enhanced bend is the deepest of 1.2, 1.15, ...
/// rad down to 0.1 that it can balance in on either foot, and the normal bend half of it
/// (at most 0.6).
///
/// ```
/// let p = footplan_core::robot::PosturesSpec::default();
/// assert!(p.enhanced.knee > p.normal.knee);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PosturesSpec {
    /// Normal walking posture: knee bent, hip straight (upper body upright).
    pub normal: PostureSpec,
    /// Enhanced posture: the hip lowered by bending the supporting knee and hip further.
    pub enhanced: PostureSpec,
}

impl Default for PosturesSpec {
    fn default() -> Self {
        Self { normal: PostureSpec { knee: 0.6 }, enhanced: PostureSpec { knee: 1.2 } }
    }
}

/// A posture: the knee bend (rad) of a leg standing straight under its hip; it fixes the
/// pelvis height. The upper body stays upright; the hip pitch and ankle pitch compensate.
///
/// ```
/// let p: footplan_core::robot::PostureSpec = serde_json::from_str(r#"{"knee": 0.7}"#).unwrap();
/// assert_eq!(p.knee, 0.7);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PostureSpec {
    /// Knee angle in radians (0 = straight).
    pub knee: f64,
}

/// Swing-foot lift per posture (m).
///
/// ```
/// assert_eq!(footplan_core::robot::SwingHeights::default().enhanced, 0.12);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SwingHeights {
    /// Ordinary step.
    pub normal: f64,
    /// Stepping over.
    pub enhanced: f64,
}

impl Default for SwingHeights {
    fn default() -> Self {
        Self { normal: 0.05, enhanced: 0.12 }
    }
}

impl Sidecar {
    /// Parses sidecar JSON; `source` names it in errors.
    ///
    /// ```
    /// let e = footplan_core::robot::Sidecar::from_json("{", "s.json").unwrap_err();
    /// assert!(e.to_string().contains("s.json"));
    /// ```
    pub fn from_json(json: &str, source: &str) -> Result<Self, super::RobotError> {
        // serde would read a JSON array as the struct's fields in order: `[]` must not pass.
        let value: serde_json::Value = serde_json::from_str(json).map_err(|e| super::RobotError::Sidecar {
            source_name: source.to_string(),
            message: super::error::one_line(&e.to_string()),
        })?;
        if !value.is_object() {
            return Err(super::RobotError::Sidecar {
                source_name: source.to_string(),
                message: "the sidecar must be a JSON object".into(),
            });
        }
        let s: Sidecar = serde_json::from_value(value).map_err(|e| super::RobotError::Sidecar {
            source_name: source.to_string(),
            message: super::error::one_line(&e.to_string()),
        })?;
        let bad = |m: String| Err(super::RobotError::Sidecar { source_name: source.to_string(), message: m });
        let p = s.postures.unwrap_or_default();
        for (name, k) in [("normal", p.normal.knee), ("enhanced", p.enhanced.knee)] {
            if !(k.is_finite() && (0.0..std::f64::consts::PI).contains(&k)) {
                return bad(format!("posture {name}: knee {k} must be in [0, π)"));
            }
        }
        if p.enhanced.knee <= p.normal.knee {
            return bad("the enhanced posture must bend the knee more than the normal one".into());
        }
        let h = s.swing_height;
        if !(h.normal.is_finite() && h.normal > 0.0 && h.enhanced.is_finite() && h.enhanced > 0.0) {
            return bad("swing heights must be finite and > 0".into());
        }
        if let Some(sole) = s.sole
            && !(sole.length.is_finite()
                && sole.length > 0.0
                && sole.width.is_finite()
                && sole.width > 0.0
                && sole.offset.iter().all(|v| v.is_finite()))
        {
            return bad("sole length and width must be > 0 and the offset finite".into());
        }
        if let Some(w) = s.stance_width
            && !(w.is_finite() && w > 0.0)
        {
            return bad(format!("stance_width {w} must be > 0"));
        }
        Ok(s)
    }
}
