//! Fixtures shared by the integration tests: the bundled robot (loaded once) and rotated
//! rectangular obstacles.
#![allow(dead_code)]

use std::sync::OnceLock;

use footplan::planner::RobotStepModel;
use footplan::robot::Robot;
use footplan::scene::Obstacle;

/// The bundled Saika-3-like robot, loaded once per test binary.
pub fn robot() -> &'static Robot {
    static R: OnceLock<Robot> = OnceLock::new();
    R.get_or_init(|| Robot::saika3().expect("bundled robot loads"))
}

/// The bundled robot as a step model: its own stepping areas decide every placement.
pub fn robot_model() -> &'static RobotStepModel<'static> {
    static M: OnceLock<RobotStepModel<'static>> = OnceLock::new();
    M.get_or_init(|| RobotStepModel::new(robot()).expect("walking parameters"))
}

/// A `len` × `wid` rectangle centred at (`cx`, `cy`), rotated by `rot`, `h` tall.
pub fn rect(id: u32, cx: f64, cy: f64, len: f64, wid: f64, rot: f64, h: f64) -> Obstacle {
    let (c, s) = (rot.cos(), rot.sin());
    let pts = [(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)]
        .map(|(a, b): (f64, f64)| [cx + c * a * len - s * b * wid, cy + s * a * len + c * b * wid]);
    Obstacle::new(id, pts, h).expect("valid rectangle")
}

/// Robots other than the bundled one, made from its URDF: shanks 3 cm longer (with the
/// sidecar), and the URDF alone (feet and stepping-over posture inferred, no enhanced posture
/// to speak of). Loaded once per test binary.
pub fn other_robots() -> &'static [(&'static str, Robot)] {
    static R: OnceLock<Vec<(&'static str, Robot)>> = OnceLock::new();
    R.get_or_init(|| {
        let urdf = include_str!("../../assets/saika3.urdf");
        let sidecar = include_str!("../../assets/saika3.footplan.json");
        let shank = "<origin xyz=\"0 0 -0.2\" rpy=\"0 0 0\"/>\n    <axis xyz=\"0 1 0\"/>\n    <limit lower=\"-1.2\"";
        assert!(urdf.contains(shank), "the shank joint must be in the bundled URDF");
        let longer = urdf.replace(shank, &shank.replace("-0.2\"", "-0.23\""));
        vec![
            ("longer shanks", Robot::from_urdf_str(&longer, Some(sidecar)).expect("longer robot loads")),
            ("URDF without sidecar", Robot::from_urdf_str(urdf, None).expect("bare robot loads")),
        ]
    })
}
