//! Regression tests for the robot-file findings of issue 12 (1: deep XML, 2: a vanishing hip
//! twist, 3: a kilometre-wide arm, 6: unbounded reads, 7: malformed files accepted) and a
//! property test over mutations of the bundled URDF.

use std::time::{Duration, Instant};

use footplan::robot::{Robot, RobotError};
use proptest::prelude::*;

const SAIKA_URDF: &str = include_str!("../assets/saika3.urdf");
const SAIKA_SIDECAR: &str = include_str!("../assets/saika3.footplan.json");

fn err(urdf: &str, sidecar: Option<&str>) -> RobotError {
    match Robot::from_urdf_str(urdf, sidecar) {
        Ok(_) => panic!("expected an error"),
        Err(e) => {
            assert!(!e.to_string().contains('\n'), "one line: {e}");
            e
        }
    }
}

#[test]
fn finding_1_deep_nesting_is_a_clean_error_not_a_stack_overflow() {
    for depth in [15_000, 200_000] {
        let urdf = format!("<robot name=\"x\">{}{}</robot>", "<a>".repeat(depth), "</a>".repeat(depth));
        match err(&urdf, None) {
            RobotError::Xml { message } => assert!(message.contains("nested deeper"), "{message}"),
            e => panic!("wrong error {e:?}"),
        }
    }
}

#[test]
fn finding_2_a_vanishing_hip_yaw_range_is_refused_at_load() {
    let tight = SAIKA_URDF.replace(r#"<limit lower="-0.5" upper="0.5""#, r#"<limit lower="-1e-8" upper="1e-8""#);
    assert_ne!(tight, SAIKA_URDF);
    match err(&tight, Some(SAIKA_SIDECAR)) {
        RobotError::Implausible { message } => {
            assert!(message.contains("max twist") && message.contains("hip_yaw"), "{message}")
        }
        e => panic!("wrong error {e:?}"),
    }
    // A hip-yaw axis removed: either refused, or the twist is at least the stated minimum.
    let at = SAIKA_URDF.find("name=\"l_hip_yaw\"").expect("joint");
    let axis = SAIKA_URDF[at..].find("<axis xyz=\"0 0 1\"/>").expect("axis") + at;
    let no_axis = format!("{}{}", &SAIKA_URDF[..axis], &SAIKA_URDF[axis + "<axis xyz=\"0 0 1\"/>".len()..]);
    if let Ok(r) = Robot::from_urdf_str(&no_axis, Some(SAIKA_SIDECAR))
        && let Ok(p) = r.walking_params()
    {
        assert!(p.max_twist >= std::f64::consts::PI / 180.0, "twist {}", p.max_twist);
    }
}

#[test]
fn finding_3_an_arm_box_a_kilometre_out_is_refused() {
    let at = SAIKA_URDF.find("<link name=\"l_forearm\">").expect("forearm");
    let b = SAIKA_URDF[at..].find("<collision>").expect("collision") + at;
    let o = SAIKA_URDF[b..].find("<origin xyz=\"").expect("origin") + b + "<origin xyz=\"".len();
    let end = SAIKA_URDF[o..].find('"').expect("quote") + o;
    let far = format!("{}0 1e6 0{}", &SAIKA_URDF[..o], &SAIKA_URDF[end..]);
    match err(&far, Some(SAIKA_SIDECAR)) {
        RobotError::Implausible { message } => {
            assert!(message.contains("arm span") && message.contains("l_forearm"), "{message}")
        }
        e => panic!("wrong error {e:?}"),
    }
}

#[test]
fn finding_6_endless_robot_files_fail_fast() {
    if !std::path::Path::new("/dev/zero").exists() {
        eprintln!("skipped: no /dev/zero on this system");
        return;
    }
    let t = Instant::now();
    match Robot::from_urdf_file("/dev/zero") {
        Err(RobotError::Io { message, .. }) => assert!(message.contains("input limit"), "{message}"),
        other => panic!("wrong result {other:?}"),
    }
    let opts = footplan::robot::LoadOptions { sidecar: Some("/dev/zero".into()), ..Default::default() };
    let urdf = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/saika3.urdf");
    match Robot::from_urdf_file_with(urdf, &opts) {
        Err(RobotError::Io { path, message }) => {
            assert_eq!(path, "/dev/zero");
            assert!(message.contains("input limit"), "{message}");
        }
        other => panic!("wrong result {other:?}"),
    }
    assert!(t.elapsed() < Duration::from_secs(5), "took {:?}", t.elapsed());
}

#[test]
fn finding_7_malformed_files_are_refused_and_named_right() {
    let second = format!("{SAIKA_URDF}\n<robot name=\"again\"></robot>\n");
    match err(&second, Some(SAIKA_SIDECAR)) {
        RobotError::Xml { message } => assert!(message.contains("second root element <robot>"), "{message}"),
        e => panic!("wrong error {e:?}"),
    }
    match err(SAIKA_URDF, Some("[]")) {
        RobotError::Sidecar { message, .. } => assert!(message.contains("object"), "{message}"),
        e => panic!("wrong error {e:?}"),
    }
    let first_inertia = SAIKA_URDF.find("ixx=\"").expect("inertia") + "ixx=\"".len();
    let end = SAIKA_URDF[first_inertia..].find('"').expect("quote") + first_inertia;
    let with = |v: &str| format!("{}{v}{}", &SAIKA_URDF[..first_inertia], &SAIKA_URDF[end..]);
    match err(&with("-0.5"), Some(SAIKA_SIDECAR)) {
        RobotError::BadInertia { link, message } => {
            assert_eq!(link, "pelvis");
            assert!(message.contains("positive semi-definite"), "{message}");
        }
        e => panic!("wrong error {e:?}"),
    }
    match err(&with("nan"), Some(SAIKA_SIDECAR)) {
        RobotError::BadInertia { link, message } => {
            assert_eq!(link, "pelvis");
            assert!(message.contains("ixx") && !message.contains("mass"), "{message}");
        }
        e => panic!("wrong error {e:?}"),
    }
    // Principal moments 1, 1, 5: positive definite but not a rigid body.
    let at = SAIKA_URDF.find("<inertia ").expect("inertia");
    let close = SAIKA_URDF[at..].find("/>").expect("end") + at;
    let bad = format!(
        "{}<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"5\"{}",
        &SAIKA_URDF[..at],
        &SAIKA_URDF[close..]
    );
    match err(&bad, Some(SAIKA_SIDECAR)) {
        RobotError::BadInertia { message, .. } => assert!(message.contains("triangle"), "{message}"),
        e => panic!("wrong error {e:?}"),
    }
}

/// Replaces the `k`-th occurrence (mod count) of `pat` in `s` with `with`.
fn replace_nth(s: &str, pat: &str, k: usize, with: &str) -> String {
    let hits: Vec<usize> = s.match_indices(pat).map(|(i, _)| i).collect();
    if hits.is_empty() {
        return s.to_string();
    }
    let i = hits[k % hits.len()];
    format!("{}{with}{}", &s[..i], &s[i + pat.len()..])
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]
    /// Random structural mutations (limits, box sizes, removed axes and joints) give a robot
    /// with parameters inside the physical bounds, or a clean one-line error; never a panic.
    #[test]
    fn mutated_robots_load_or_fail_cleanly(kind in 0usize..4, k in 0usize..64, v in -3.0f64..3.0, scale in prop::sample::select(vec![1e-9, 1e-3, 0.1, 1.0, 10.0, 1e6])) {
        let s = match kind {
            0 => replace_nth(SAIKA_URDF, "lower=\"", k, &format!("lower=\"{} ", v * scale)).replacen("  ", " ", 1),
            1 => replace_nth(SAIKA_URDF, "<box size=\"", k, &format!("<box size=\"{} {} {}\" old=\"", scale, scale * 0.5, v.abs() * scale)),
            2 => replace_nth(SAIKA_URDF, "<axis xyz=\"", k, "<axis xyz=\"0 0 0\" old=\""),
            _ => {
                let hits: Vec<usize> = SAIKA_URDF.match_indices("<joint ").map(|(i, _)| i).collect();
                let a = hits[k % hits.len()];
                let b = SAIKA_URDF[a..].find("</joint>").map_or(SAIKA_URDF.len(), |e| a + e + 8);
                format!("{}{}", &SAIKA_URDF[..a], &SAIKA_URDF[b..])
            }
        };
        match Robot::from_urdf_str(&s, Some(SAIKA_SIDECAR)) {
            Ok(r) => {
                if let Ok(p) = r.walking_params() {
                    prop_assert!(p.max_twist >= std::f64::consts::PI / 180.0 && p.max_twist <= std::f64::consts::PI);
                    prop_assert!(p.arm_span.is_finite() && p.arm_span <= 5.0);
                    prop_assert!(p.max_step_length > 0.0);
                }
            }
            Err(e) => prop_assert!(!e.to_string().contains('\n')),
        }
    }
}

/// The bundled sidecar with `field` set to the JSON `value`.
fn saika_sidecar_with(field: &str, value: &str) -> String {
    let mut doc: serde_json::Value = serde_json::from_str(SAIKA_SIDECAR).expect("sidecar JSON");
    doc[field] = serde_json::from_str(value).expect("value JSON");
    doc.to_string()
}

#[test]
fn an_arm_link_below_a_hip_is_refused() {
    // A foot named as an arm once put the arms at the floor (arm height -1.4e-17 m).
    for link in ["l_foot", "r_shank", "l_thigh"] {
        let sidecar = saika_sidecar_with("arm_links", &format!(r#"["l_forearm", "{link}"]"#));
        match err(SAIKA_URDF, Some(&sidecar)) {
            RobotError::Sidecar { message, .. } => {
                assert!(message.contains(link) && message.contains("leg"), "{message}")
            }
            e => panic!("wrong error {e:?}"),
        }
    }
    let arms = saika_sidecar_with("arm_links", r#"["l_forearm", "r_forearm"]"#);
    assert!(Robot::from_urdf_str(SAIKA_URDF, Some(&arms)).is_ok());
}

#[test]
fn a_short_sole_gets_walking_options_that_validate() {
    // The default heel-to-toe roll (3 cm) is more than half a 5 cm sole.
    let saika = Robot::saika3().expect("bundled");
    let sole = format!(r#"{{"length": 0.05, "width": 0.04, "offset": [0, 0, {}]}}"#, -saika.ankle_height());
    let r = Robot::from_urdf_str(SAIKA_URDF, Some(&saika_sidecar_with("sole", &sole))).expect("loads");
    assert!((r.foot_length() - 0.05).abs() < 1e-9);
    let o = footplan::walking::WalkOptions::for_robot(&r).expect("options");
    o.validate().expect("valid");
    assert!(o.heel_to_toe > 0.0 && o.heel_to_toe < 0.5 * r.foot_length());
    // The bundled robot's sole keeps the default.
    assert_eq!(footplan::walking::WalkOptions::for_robot(&saika).expect("options").heel_to_toe, 0.03);
}
