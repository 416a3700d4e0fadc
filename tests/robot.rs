//! Integration tests of the robot module: loading errors, COG, stability, IK round trips,
//! stepping-area figures of the bundled model, symmetry, and never panicking on bad input.

use footplan::geometry::{Foot, Pose2};
use footplan::robot::{
    CellClass, KinematicModel, Posture, Robot, RobotError, SteppingAreaOptions, is_statically_stable, support_polygon,
};
use nalgebra::Point2;
use proptest::prelude::*;

const SAIKA_URDF: &str = include_str!("../assets/saika3.urdf");
const SAIKA_SIDECAR: &str = include_str!("../assets/saika3.footplan.json");

static SAIKA: std::sync::LazyLock<Robot> = std::sync::LazyLock::new(|| Robot::saika3().expect("bundled model loads"));

fn saika() -> Robot {
    SAIKA.clone()
}

fn inertial(m: f64, com: &str) -> String {
    format!(
        r#"<inertial><origin xyz="{com}"/><mass value="{m}"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>"#
    )
}

#[test]
fn cog_of_small_hand_made_urdf_matches_hand_computation() {
    let urdf = format!(
        r#"<robot name="tiny">
          <link name="base">{}</link>
          <link name="arm">{}</link>
          <link name="tip">{}</link>
          <joint name="turn" type="revolute"><parent link="base"/><child link="arm"/>
            <origin xyz="0.5 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
          <joint name="weld" type="fixed"><parent link="arm"/><child link="tip"/><origin xyz="0 0 0.3"/></joint>
        </robot>"#,
        inertial(2.0, "0 0 0.1"),
        inertial(1.0, "0.2 0 0"),
        inertial(3.0, "0 0.1 0")
    );
    let m = KinematicModel::from_urdf_str(&urdf).expect("tiny loads");
    assert_eq!(m.mass(), 6.0);
    assert_eq!(m.joint_names(), ["turn".to_string()]);
    // q = π/2: arm com (0.2,0,0) → (0.5, 0.2, 0); tip com (0,0.1,0) at (0.5,0,0.3) → (0.4, 0, 0.3).
    let c = m.center_of_mass(&[std::f64::consts::FRAC_PI_2]).expect("com");
    let want = [(0.5 + 1.2) / 6.0, 0.2 / 6.0, (0.2 + 0.9) / 6.0];
    for (got, want) in [c.x, c.y, c.z].iter().zip(want) {
        assert!((got - want).abs() < 1e-12, "{c:?} vs {want:?}");
    }
    // q = 0: arm com (0.7,0,0); tip com (0.5,0.1,0.3).
    let c0 = m.center_of_mass(&[0.0]).expect("com");
    assert!((c0.x - (0.7 + 1.5) / 6.0).abs() < 1e-12 && (c0.y - 0.3 / 6.0).abs() < 1e-12);
    assert!(matches!(m.center_of_mass(&[]), Err(RobotError::BadJointVector { .. })));
    assert!(matches!(m.center_of_mass(&[f64::NAN]), Err(RobotError::BadJointVector { .. })));
}

#[test]
fn stability_of_chosen_zmps() {
    let single = support_polygon(&[Pose2::new(0.0, 0.0, 0.0)], 0.18, 0.10);
    assert!(is_statically_stable(&Point2::new(0.0, 0.0), &single));
    assert!(is_statically_stable(&Point2::new(0.09, 0.05), &single));
    assert!(!is_statically_stable(&Point2::new(0.0, 0.051), &single));
    let double = support_polygon(&[Pose2::new(0.0, 0.08, 0.0), Pose2::new(0.0, -0.08, 0.0)], 0.18, 0.10);
    assert!(is_statically_stable(&Point2::new(0.0, 0.0), &double));
    assert!(is_statically_stable(&Point2::new(0.08, -0.12), &double));
    assert!(!is_statically_stable(&Point2::new(0.1, 0.0), &double));
    // Staggered feet: the hull contains the diagonal between them but not the far corner.
    let stag = support_polygon(&[Pose2::new(0.0, 0.08, 0.0), Pose2::new(0.3, -0.08, 0.0)], 0.18, 0.10);
    assert!(is_statically_stable(&Point2::new(0.15, 0.0), &stag));
    assert!(!is_statically_stable(&Point2::new(0.35, 0.1), &stag));

    let r = saika();
    for support in [Foot::Left, Foot::Right] {
        let q = r.posture_q(Posture::Normal, support).expect("posture");
        // Balanced on the support foot: ZMP at its sole centre.
        let z = r.zmp(&q).expect("zmp");
        let s = r.sole_pose(support, &q).expect("sole");
        assert!((z.x - s.x).abs() < 1e-9 && (z.y - s.y).abs() < 1e-9);
        assert!(r.is_statically_stable(&q, &[support]).expect("stable"));
        assert!(!r.is_statically_stable(&q, &[support.other()]).expect("stable"));
        assert!(r.is_statically_stable(&q, &[Foot::Left, Foot::Right]).expect("stable"));
    }
}

/// Sole pose of the swing foot relative to the support sole from forward kinematics.
fn relative_sole(r: &Robot, q: &[f64], support: Foot) -> Pose2 {
    let s = r.sole_pose(support, q).expect("sole");
    let w = r.sole_pose(support.other(), q).expect("sole");
    s.relative(&w)
}

#[test]
fn ik_round_trip_over_usable_cells() {
    let r = saika();
    let mut checked = 0;
    for posture in [Posture::Normal, Posture::Enhanced] {
        for support in [Foot::Left, Foot::Right] {
            for foot_turn in [0.0, 0.3 * -support.side()] {
                let a = r
                    .stepping_area(&SteppingAreaOptions { posture, support, foot_turn, ..Default::default() })
                    .expect("area");
                let n = a.xs.len();
                for (k, _) in a.usable.iter().enumerate().filter(|(_, u)| **u).step_by(3) {
                    let target = Pose2::new(a.xs[k % n], a.ys[k / n], foot_turn);
                    let q = r.leg_ik(posture, support, target).expect("usable cells are reachable");
                    let got = relative_sole(&r, &q, support);
                    assert!(
                        (got.x - target.x).abs() < 1e-6
                            && (got.y - target.y).abs() < 1e-6
                            && (got.theta - target.theta).abs() < 1e-6,
                        "{posture:?} {support:?}: {got:?} vs {target:?}"
                    );
                    // The support foot stays flat on the floor under the posture's pelvis.
                    let q0 = r.posture_q(posture, support).expect("posture");
                    let sup =
                        r.model().link_index(if support == Foot::Left { "l_foot" } else { "r_foot" }).expect("foot");
                    let t = r.forward_kinematics(&q).expect("fk");
                    let t0 = r.forward_kinematics(&q0).expect("fk");
                    assert!((t[sup].translation.vector - t0[sup].translation.vector).norm() < 1e-12);
                    checked += 1;
                }
            }
        }
    }
    assert!(checked > 400, "only {checked} cells checked");
}

#[test]
fn unreachable_poses_are_errors() {
    let r = saika();
    let w = r.stance_width();
    for support in [Foot::Left, Foot::Right] {
        let far = Pose2::new(0.6, -support.side() * w, 0.0);
        assert!(matches!(r.leg_ik(Posture::Normal, support, far), Err(RobotError::Unreachable { .. })));
        assert_eq!(r.classify_step(Posture::Normal, support, far), CellClass::Unstable);
        // Twist beyond the hip-yaw limit: reachable position, but the leg cannot turn that far.
        let twisted = Pose2::new(0.05, -support.side() * w, 1.2);
        match r.leg_ik(Posture::Normal, support, twisted) {
            Err(RobotError::Unreachable { reason }) => {
                assert!(reason.contains("hip_yaw"), "{reason}")
            }
            other => panic!("expected a joint-limit error, got {other:?}"),
        }
        assert_eq!(r.classify_step(Posture::Normal, support, twisted), CellClass::JointLimited);
        assert!(matches!(
            r.leg_ik(Posture::Normal, support, Pose2::new(f64::NAN, 0.0, 0.0)),
            Err(RobotError::InvalidArgument(_))
        ));
        // The enhanced posture reaches farther than the normal one.
        let mid = Pose2::new(0.23, -support.side() * w, 0.0);
        assert!(r.leg_ik(Posture::Normal, support, mid).is_err());
        assert!(r.leg_ik(Posture::Enhanced, support, mid).is_ok());
    }
}

#[test]
fn bundled_model_figures() {
    let r = saika();
    let p = r.walking_params().expect("params");
    p.validate().expect("valid");
    assert!((p.max_step_length - 0.17).abs() <= 0.01, "step {}", p.max_step_length);
    assert!((p.step_over_width - 0.09).abs() <= 0.01, "gap {}", p.step_over_width);
    assert!((p.step_over_height - 0.106).abs() < 1e-9);
    assert!((p.arm_height - 0.6).abs() < 0.01, "arm height {}", p.arm_height);
    assert!(p.arm_span > p.stance_width + p.foot_width, "arms stick out wider than the feet");
    assert!(
        p.enhanced_reach > p.foot_length && p.max_step_length < p.foot_length,
        "only the enhanced posture clears the current placement"
    );
    assert!(p.max_twist > 0.2 && p.extended_step_length > 0.0 && p.extended_step_length < p.max_step_length);
    assert_eq!((p.normal_swing_height, p.enhanced_swing_height), (0.05, 0.12));
    let normal = r.stepping_area(&SteppingAreaOptions::default()).expect("area");
    let enhanced =
        r.stepping_area(&SteppingAreaOptions { posture: Posture::Enhanced, ..Default::default() }).expect("area");
    assert_eq!((normal.xs.len(), normal.ys.len(), normal.classes.len()), (41, 41, 41 * 41));
    let ratio = enhanced.usable_area / normal.usable_area;
    assert!((2.5..=3.5).contains(&ratio), "area ratio {ratio}");
    assert!(normal.gap < 0.0, "normal posture cannot clear its own placement (section 4.3.1)");
    assert!((enhanced.gap - p.step_over_width).abs() < 1e-9);
    // All four classes occur in the normal raster (Fig. 2) or at least three.
    let kinds = [CellClass::StableReachable, CellClass::JointLimited, CellClass::OnOtherFoot, CellClass::Unstable];
    let present = kinds.iter().filter(|k| normal.classes.contains(k)).count();
    assert!(present >= 3);
    // The normal side-by-side stance is usable; a backward step and an inner placement are not.
    let w = r.stance_width();
    assert!(r.is_usable_step(Posture::Normal, Foot::Left, Pose2::new(0.0, -w, 0.0)));
    assert!(!r.is_usable_step(Posture::Normal, Foot::Left, Pose2::new(-0.03, -w, 0.0)));
    assert!(!r.is_usable_step(Posture::Normal, Foot::Left, Pose2::new(0.05, -w + 0.02, 0.0)));
    assert!(!r.is_usable_step(Posture::Normal, Foot::Left, Pose2::new(p.max_step_length + 0.005, -w, 0.0)));
    assert!(r.is_usable_step(Posture::Normal, Foot::Left, Pose2::new(p.max_step_length - 0.005, -w, 0.0)));
}

#[test]
fn areas_are_left_right_symmetric() {
    let r = saika();
    for posture in [Posture::Normal, Posture::Enhanced] {
        for turn in [0.0, 0.25] {
            let l = r
                .stepping_area(&SteppingAreaOptions {
                    posture,
                    support: Foot::Left,
                    foot_turn: -turn,
                    ..Default::default()
                })
                .expect("a");
            let rt = r
                .stepping_area(&SteppingAreaOptions {
                    posture,
                    support: Foot::Right,
                    foot_turn: turn,
                    ..Default::default()
                })
                .expect("a");
            let n = l.xs.len();
            let mut differ = 0;
            for iy in 0..n {
                for ix in 0..n {
                    // Mirror y: row iy of the left-support raster is row n-1-iy of the right one.
                    if l.classes[iy * n + ix] != rt.classes[(n - 1 - iy) * n + ix] {
                        differ += 1;
                    }
                }
            }
            assert_eq!(differ, 0, "{posture:?} turn {turn}");
            assert!((l.usable_area - rt.usable_area).abs() < 1e-12);
            assert!((l.max_step_length - rt.max_step_length).abs() < 1e-6);
        }
    }
}

#[test]
fn figures_follow_the_model_dimensions() {
    // Longer shanks must lengthen the step: nothing is hard-coded.
    let longer = SAIKA_URDF.replace(
        r#"<origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2""#,
        r#"<origin xyz="0 0 -0.23" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2""#,
    );
    assert_ne!(longer, SAIKA_URDF, "test edit must apply");
    let a = saika().walking_params().expect("p");
    let b = Robot::from_urdf_str(&longer, Some(SAIKA_SIDECAR)).expect("loads").walking_params().expect("p");
    assert!(b.max_step_length > a.max_step_length + 0.01, "{} vs {}", b.max_step_length, a.max_step_length);
    // A tighter hip-yaw limit reduces the max twist.
    let tight = SAIKA_URDF.replace(r#"<limit lower="-0.5" upper="0.5""#, r#"<limit lower="-0.3" upper="0.3""#);
    let c = Robot::from_urdf_str(&tight, Some(SAIKA_SIDECAR)).expect("loads").walking_params().expect("p");
    assert!((c.max_twist - 0.3).abs() < 0.02, "twist {}", c.max_twist);
}

#[test]
fn file_loading_reads_the_sidecar_and_inference_works_without_it() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/saika3.urdf");
    let f = Robot::from_urdf_file(path).expect("file loads");
    assert_eq!(f.walking_params().expect("p"), saika().walking_params().expect("p"));
    // No sidecar: feet inferred from the foot links' collision boxes, default postures.
    let bare = Robot::from_urdf_str(SAIKA_URDF, None).expect("infers");
    assert_eq!(bare.stance_width(), f.stance_width());
    assert!(bare.walking_params().is_ok());
    assert_eq!(f.joint_names().len(), 12);
    assert_eq!(f.link_names().len(), f.forward_kinematics(&[0.0; 12]).expect("fk").len());
    assert!(f.has_closed_form_ik());
}

fn expect_err(urdf: &str, sidecar: Option<&str>) -> RobotError {
    match Robot::from_urdf_str(urdf, sidecar) {
        Ok(_) => panic!("expected an error"),
        Err(e) => {
            let msg = e.to_string();
            assert!(!msg.contains('\n'), "one-line message: {msg}");
            e
        }
    }
}

#[test]
fn bad_inputs_give_typed_errors() {
    let missing = Robot::from_urdf_file("/definitely/not/here.urdf");
    assert!(matches!(&missing, Err(RobotError::Io { path, .. }) if path.contains("here.urdf")));
    assert!(matches!(expect_err("<robot name='x'><link name='a'>", None), RobotError::Xml { .. }));
    assert!(matches!(expect_err("\u{0}\u{1}garbage", None), RobotError::Xml { .. }));

    // A sidecar naming a foot link that does not exist.
    let bad_foot = SAIKA_SIDECAR.replace("\"r_foot\"", "\"r_toe\"");
    match expect_err(SAIKA_URDF, Some(&bad_foot)) {
        RobotError::Feet { message } => assert!(message.contains("r_toe"), "{message}"),
        e => panic!("wrong error {e:?}"),
    }
    // No sidecar and no foot-like names: the legs are found from the tree all the same.
    let no_names = SAIKA_URDF.replace("_foot", "_paw");
    let paws = Robot::from_urdf_str(&no_names, None).expect("legs found from the tree");
    let bare = Robot::from_urdf_str(SAIKA_URDF, None).expect("loads");
    assert_eq!(paws.walking_params().expect("p"), bare.walking_params().expect("p"));

    // A negative mass is refused; a zero mass or a missing inertial is a massless link, as in
    // Pinocchio, as long as the total mass is positive.
    let neg = SAIKA_URDF.replacen(r#"<mass value="1.2"/>"#, r#"<mass value="-1.2"/>"#, 1);
    assert_ne!(neg, SAIKA_URDF);
    match expect_err(&neg, Some(SAIKA_SIDECAR)) {
        RobotError::BadMass { link, mass } => assert_eq!((link.as_str(), mass), ("l_thigh", -1.2)),
        e => panic!("wrong error {e:?}"),
    }
    let zero = SAIKA_URDF.replacen(r#"<mass value="1.2"/>"#, r#"<mass value="0"/>"#, 1);
    assert!(Robot::from_urdf_str(&zero, Some(SAIKA_SIDECAR)).is_ok());
    let no_inertial = r#"<robot name="r"><link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link><link name="b"/>
        <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>"#;
    let m = KinematicModel::from_urdf_str(no_inertial).expect("a massless link loads");
    assert_eq!((m.mass(), m.links()[1].mass), (1.0, 0.0));
    let massless = r#"<robot name="r"><link name="a"/><link name="b"/>
        <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>"#;
    assert!(matches!(KinematicModel::from_urdf_str(massless), Err(RobotError::BadMass { .. })));

    // A joint referencing a missing link.
    let dangling = SAIKA_URDF.replacen(r#"<child link="l_shank"/>"#, r#"<child link="l_shin"/>"#, 1);
    match expect_err(&dangling, Some(SAIKA_SIDECAR)) {
        RobotError::MissingLink { joint, link } => {
            assert_eq!((joint.as_str(), link.as_str()), ("l_knee", "l_shin"))
        }
        e => panic!("wrong error {e:?}"),
    }
    // A loop: the pelvis becomes the child of the head.
    let looped = SAIKA_URDF.replace(
        "</robot>",
        r#"<joint name="loop" type="fixed"><parent link="head"/><child link="pelvis"/></joint></robot>"#,
    );
    assert!(matches!(expect_err(&looped, Some(SAIKA_SIDECAR)), RobotError::NotATree { .. }));
    // Several parents.
    let two_parents = SAIKA_URDF.replace(
        "</robot>",
        r#"<joint name="extra" type="fixed"><parent link="torso"/><child link="l_foot"/></joint></robot>"#,
    );
    assert!(matches!(expect_err(&two_parents, Some(SAIKA_SIDECAR)), RobotError::NotATree { .. }));
    // Several roots.
    let two_roots =
        SAIKA_URDF.replace("</robot>", &format!(r#"<link name="stray">{}</link></robot>"#, inertial(1.0, "0 0 0")));
    assert!(matches!(expect_err(&two_roots, Some(SAIKA_SIDECAR)), RobotError::NotATree { .. }));
    // Sidecar errors.
    assert!(matches!(expect_err(SAIKA_URDF, Some("{")), RobotError::Sidecar { .. }));
    assert!(matches!(expect_err(SAIKA_URDF, Some(r#"{"unknown": 1}"#)), RobotError::Sidecar { .. }));
    let wrong_joints = SAIKA_SIDECAR.replace("\"l_knee\", \"l_ankle_pitch\"", "\"l_ankle_pitch\", \"l_knee\"");
    assert!(matches!(expect_err(SAIKA_URDF, Some(&wrong_joints)), RobotError::Leg { .. }));
    let bad_knee = SAIKA_SIDECAR.replace("\"knee\": 1.58", "\"knee\": 0.1");
    assert!(matches!(expect_err(SAIKA_URDF, Some(&bad_knee)), RobotError::Sidecar { .. }));
    // Bad raster options.
    let r = saika();
    assert!(matches!(
        r.stepping_area(&SteppingAreaOptions { resolution: 0.0, ..Default::default() }),
        Err(RobotError::InvalidArgument(_))
    ));
    assert!(matches!(r.link_pose("nope", &[0.0; 12]), Err(RobotError::UnknownLink(_))));
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        let text = String::from_utf8_lossy(&bytes);
        let _ = Robot::from_urdf_str(&text, None);
        let _ = Robot::from_urdf_str(SAIKA_URDF, Some(&text));
        let _ = KinematicModel::from_urdf_str(&text);
    }

}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]
    #[test]
    fn mutated_urdf_never_panics(start in 0usize..SAIKA_URDF.len(), len in 0usize..40, with in "[0-9a-z<>/\" .=-]{0,6}") {
        let mut s = SAIKA_URDF.to_string();
        let (a, b) = (start, (start + len).min(s.len()));
        if s.is_char_boundary(a) && s.is_char_boundary(b) {
            s.replace_range(a..b, &with);
        }
        if let Ok(r) = Robot::from_urdf_str(&s, Some(SAIKA_SIDECAR)) {
            let w = r.stance_width();
            let _ = r.classify_step(Posture::Normal, Foot::Left, Pose2::new(0.1, -w, 0.1));
            let _ = r.walking_params();
        }
    }

}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]
    #[test]
    fn ik_never_returns_a_wrong_answer(x in -0.5f64..0.5, y in -0.6f64..0.6, t in -1.5f64..1.5, enhanced in any::<bool>(), left in any::<bool>()) {
        let r = &*SAIKA;
        let posture = if enhanced { Posture::Enhanced } else { Posture::Normal };
        let support = if left { Foot::Left } else { Foot::Right };
        let target = Pose2::new(x, y, t);
        match r.leg_ik(posture, support, target) {
            Ok(q) => {
                let got = relative_sole(r, &q, support);
                prop_assert!((got.x - x).abs() < 1e-6 && (got.y - y).abs() < 1e-6 && (got.theta - t).abs() < 1e-6);
                for (i, v) in q.iter().enumerate() {
                    let j = r.model().joints().iter().find(|j| j.q_index == Some(i)).expect("joint");
                    prop_assert!(j.within_limits(*v, 1e-9), "{} = {v}", j.name);
                }
            }
            Err(e) => prop_assert!(matches!(e, RobotError::Unreachable { .. }), "unexpected error {e}"),
        }
    }
}

#[test]
fn heavy_feet_on_small_soles_make_reachable_steps_unstable() {
    // Tiny soles from the sidecar and 3 kg feet: the ZMP leaves the support sole before the
    // leg runs out of reach, so stability (not IK) bounds the area.
    let mut urdf = SAIKA_URDF.to_string();
    for foot in ["<link name=\"l_foot\">", "<link name=\"r_foot\">"] {
        let at = urdf.find(foot).expect("foot link");
        let (head, tail) = urdf.split_at(at);
        urdf = format!("{head}{}", tail.replacen(r#"<mass value="0.6"/>"#, r#"<mass value="3"/>"#, 1));
    }
    let mut side: serde_json::Value = serde_json::from_str(SAIKA_SIDECAR).expect("json");
    side["sole"] = serde_json::json!({"length": 0.04, "width": 0.04, "offset": [0.0, 0.015, -0.106]});
    let r = Robot::from_urdf_str(&urdf, Some(&side.to_string())).expect("loads");
    assert_eq!((r.foot_length(), r.foot_width()), (0.04, 0.04));
    let w = r.stance_width();
    let far = Pose2::new(0.15, -w, 0.0);
    assert!(r.leg_ik(Posture::Normal, Foot::Left, far).is_ok(), "kinematically reachable");
    assert_eq!(r.classify_step(Posture::Normal, Foot::Left, far), CellClass::Unstable);
    let q = r.leg_ik(Posture::Normal, Foot::Left, far).expect("ik");
    assert!(!r.is_statically_stable(&q, &[Foot::Left]).expect("stable"));
    // Double support over both soles would still hold it.
    assert!(r.is_statically_stable(&q, &[Foot::Left, Foot::Right]).expect("stable"));
    let p = r.walking_params().expect("params");
    assert!(p.max_step_length < 0.15, "stability-bounded step {}", p.max_step_length);
    // And the mirrored sole offset keeps the model symmetric.
    let lf = r.stepping_area(&SteppingAreaOptions::default()).expect("a");
    let rf = r.stepping_area(&SteppingAreaOptions { support: Foot::Right, ..Default::default() }).expect("a");
    assert!((lf.usable_area - rf.usable_area).abs() < 1e-12);
}

#[test]
fn bundled_parameters_are_pinned_to_the_bit() {
    // The planners' outputs for the bundled robot depend on these exact numbers: the figures
    // of commit 9a1d5fc, before the legs and soles were found from the tree.
    let p = saika().walking_params().expect("params");
    let pinned: [(f64, f64); 12] = [
        (p.foot_length, 0.18),
        (p.foot_width, 0.1),
        (p.stance_width, 0.16),
        (p.arm_span, 0.47000000000000003),
        (p.arm_height, 0.6000026659264859),
        (p.max_step_length, 0.16995261140167722),
        (p.lateral_range, 0.08698368109762673),
        (p.max_twist, 0.5000000000000002),
        (p.extended_step_length, 0.1184848684817553),
        (p.enhanced_reach, 0.2695239078253509),
        (p.step_over_height, 0.10600000000000004),
        (p.step_over_width, 0.08952390782535091),
    ];
    for (k, (got, want)) in pinned.iter().enumerate() {
        assert_eq!(got.to_bits(), want.to_bits(), "field {k}: {got} vs {want}");
    }
}
