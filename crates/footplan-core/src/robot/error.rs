//! Typed errors of the robot module.

/// Errors from loading or analysing a robot model. Every message is one line and names the
/// file, link or joint concerned.
///
/// ```
/// let e = footplan_core::robot::RobotError::Io { path: "x.urdf".into(), message: "not found".into() };
/// assert!(e.to_string().contains("x.urdf"));
/// ```
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum RobotError {
    /// The file could not be read.
    #[error("cannot read robot file {path}: {message}")]
    Io {
        /// The path given.
        path: String,
        /// The operating system's message.
        message: String,
    },
    /// The URDF text is not well-formed XML or not a URDF `<robot>`.
    #[error("malformed URDF: {message}")]
    Xml {
        /// The parser's message (flattened to one line).
        message: String,
    },
    /// The URDF has no links.
    #[error("URDF robot '{robot}' has no links")]
    Empty {
        /// Robot name.
        robot: String,
    },
    /// Two links or two joints share a name.
    #[error("duplicate {kind} name '{name}' in URDF")]
    Duplicate {
        /// "link" or "joint".
        kind: &'static str,
        /// The repeated name.
        name: String,
    },
    /// A joint names a parent or child link that does not exist.
    #[error("joint '{joint}' references missing link '{link}'")]
    MissingLink {
        /// The joint.
        joint: String,
        /// The link it names.
        link: String,
    },
    /// The links do not form a tree: a loop, a link with several parents, or several roots.
    #[error("URDF is not a tree: {message}")]
    NotATree {
        /// What is wrong, naming the links involved.
        message: String,
    },
    /// A link's mass is negative or not finite, or the robot's total mass is not positive.
    #[error("link '{link}' has invalid mass {mass} (masses must be finite and >= 0, their sum > 0)")]
    BadMass {
        /// The link (or "(all N links of robot 'x')" for the total).
        link: String,
        /// The mass found.
        mass: f64,
    },
    /// A link's inertia tensor is not finite, not positive semi-definite, or its principal
    /// moments break the triangle inequality.
    #[error("link '{link}': {message}")]
    BadInertia {
        /// The link.
        link: String,
        /// What is wrong, naming the attribute when one is not a number.
        message: String,
    },
    /// The kinematic tree does not end in exactly two legs.
    #[error("not a biped: found {count} leg chains ({chains})")]
    NotBiped {
        /// Number of lowest chains found.
        count: usize,
        /// Their end links, comma-separated.
        chains: String,
    },
    /// Not a biped read z-up, but one read with another axis up: a model drawn that way.
    #[error(
        "not a biped read z-up: found {count} leg chains ({chains}); read {up} up it has two legs: if it is drawn so, say \"up\": \"{up}\" in its sidecar"
    )]
    NotUpright {
        /// The axis that shows two legs when taken as up (`"+y"`, …).
        up: &'static str,
        /// Number of lowest chains found read z-up.
        count: usize,
        /// Their end links, comma-separated.
        chains: String,
    },
    /// A mesh file named by the URDF cannot be found or read.
    #[error("mesh {file}: {message}")]
    Mesh {
        /// The file name as the URDF gives it, or the resolved path.
        file: String,
        /// What went wrong.
        message: String,
    },
    /// A walking parameter derived from the model is outside physical bounds.
    #[error("implausible robot: {message}")]
    Implausible {
        /// Which parameter, its value and bound, and the joint or link it comes from.
        message: String,
    },
    /// A joint is unsupported or malformed (floating/planar, zero axis, bad limits, NaN origin).
    #[error("joint '{joint}': {message}")]
    BadJoint {
        /// The joint.
        joint: String,
        /// What is wrong.
        message: String,
    },
    /// The feet could not be identified (none, one, or too many candidates).
    #[error("cannot identify the feet: {message}")]
    Feet {
        /// What was found.
        message: String,
    },
    /// A leg chain is not the expected 6-joint chain from the base link to the foot.
    #[error("{foot} leg: {message}")]
    Leg {
        /// "left" or "right".
        foot: &'static str,
        /// What is wrong, naming the joints involved.
        message: String,
    },
    /// The sidecar JSON is malformed or inconsistent with the URDF.
    #[error("sidecar {source_name}: {message}")]
    Sidecar {
        /// The sidecar's file name, or "(string)".
        source_name: String,
        /// What is wrong.
        message: String,
    },
    /// A name passed to a query does not exist in the model.
    #[error("unknown link '{0}'")]
    UnknownLink(String),
    /// A joint vector of the wrong length or with non-finite entries.
    #[error("joint vector: expected {expected} finite values, got {got}")]
    BadJointVector {
        /// Number of movable joints.
        expected: usize,
        /// Number supplied (or the index of the first non-finite one).
        got: usize,
    },
    /// A requested pose or option is not finite or out of range.
    #[error("invalid argument: {0}")]
    InvalidArgument(String),
    /// The swing foot cannot be placed there: no IK solution, a joint limit, or no
    /// balanced posture.
    #[error("unreachable: {reason}")]
    Unreachable {
        /// Why, naming the limiting joint when there is one.
        reason: String,
    },
    /// The stepping analysis of the model failed (e.g. the posture itself is unbalanced).
    #[error("robot analysis failed: {0}")]
    Analysis(String),
}

/// Flattens a multi-line message to a single line.
pub(crate) fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}
