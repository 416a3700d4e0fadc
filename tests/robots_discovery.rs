//! Reading what Pinocchio reads, one case per test: unknown elements, feet of every geometry
//! kind (box, cylinder, spheres, mesh), a sole frame fixed below the foot, more or fewer than
//! two legs, and names that say nothing.

use footplan::robot::{Robot, RobotError};

const SAIKA_URDF: &str = include_str!("../assets/saika3.urdf");
const FOOT_BOX: &str = r#"<origin xyz="0 0.015 -0.096" rpy="0 0 0"/>
      <geometry><box size="0.18 0.1 0.02"/></geometry>"#;

fn bare() -> Robot {
    Robot::from_urdf_str(SAIKA_URDF, None).expect("the bundled URDF loads without its sidecar")
}

/// The bundled URDF with both foot collision boxes replaced by `geometry`.
fn with_feet(geometry: &str) -> String {
    assert!(SAIKA_URDF.matches(FOOT_BOX).count() >= 1, "foot box in the bundled URDF");
    let mirrored = FOOT_BOX.replace("0.015", "-0.015");
    SAIKA_URDF.replace(FOOT_BOX, geometry).replace(&mirrored, &geometry.replace("0.015", "-0.015"))
}

#[test]
fn gazebo_transmission_and_sensor_elements_are_ignored() {
    let extra = r#"<gazebo reference="l_foot"><sensor name="ft" type="force_torque"><update_rate>100</update_rate></sensor></gazebo>
      <transmission name="t"><type>transmission_interface/SimpleTransmission</type><joint name="l_knee"><hardwareInterface>Effort</hardwareInterface></joint></transmission>
      <material name="unused"><color rgba="1 0 0 1"/></material></robot>"#;
    let urdf = SAIKA_URDF.replace("</robot>", extra);
    let r = Robot::from_urdf_str(&urdf, None).expect("loads");
    assert_eq!(r.walking_params().expect("p"), bare().walking_params().expect("p"));
}

#[test]
fn a_box_foot_gives_its_bottom_face() {
    let r = bare();
    assert!((r.foot_length() - 0.18).abs() < 1e-12 && (r.foot_width() - 0.1).abs() < 1e-12);
    assert!((r.ankle_height() - 0.106).abs() < 1e-9);
}

#[test]
fn a_vertical_cylinder_foot_gives_its_disc() {
    let urdf = with_feet(
        r#"<origin xyz="0 0.015 -0.096" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.02"/></geometry>"#,
    );
    let r = Robot::from_urdf_str(&urdf, None).expect("loads");
    // 64 rim points: the bounding rectangle of the disc, within the polygon's inscription.
    assert!((r.foot_length() - 0.12).abs() < 1e-9 && (r.foot_width() - 0.12).abs() < 1e-3);
    assert!((r.ankle_height() - 0.106).abs() < 1e-9);
}

#[test]
fn contact_spheres_give_the_rectangle_of_their_lowest_points() {
    let spheres = ["0.08 0.05", "0.08 -0.02", "-0.08 0.05", "-0.08 -0.02"]
        .map(|xy| {
            format!(
                r#"<origin xyz="{xy} -0.1" rpy="0 0 0"/><geometry><sphere radius="0.006"/></geometry></collision><collision>"#
            )
        })
        .concat();
    let spheres = spheres.trim_end_matches("</collision><collision>").to_string();
    // The y offsets are written for the left foot; the right foot mirrors them.
    let left = spheres.clone();
    let right = spheres.replace(" 0.05 ", " -0.05 ").replace(" -0.02 ", " 0.02 ");
    let at = SAIKA_URDF.find(FOOT_BOX).expect("left foot box");
    let mirrored = FOOT_BOX.replace("0.015", "-0.015");
    let urdf = format!("{}{left}{}", &SAIKA_URDF[..at], &SAIKA_URDF[at + FOOT_BOX.len()..]).replace(&mirrored, &right);
    let r = Robot::from_urdf_str(&urdf, None).expect("loads");
    assert!((r.foot_length() - 0.16).abs() < 1e-9, "{}", r.foot_length());
    assert!((r.foot_width() - 0.07).abs() < 1e-9, "{}", r.foot_width());
    assert!((r.ankle_height() - 0.106).abs() < 1e-9);
}

#[test]
fn an_obj_mesh_foot_is_read_relative_to_the_urdf() {
    let dir = std::env::temp_dir().join(format!("footplan-obj-foot-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("meshes")).expect("dir");
    // A 0.2 x 0.08 x 0.02 slab, centred on its frame.
    let mut obj = String::new();
    for k in 0..8 {
        let s = |bit: usize, v: f64| if k & bit == 0 { -v / 2.0 } else { v / 2.0 };
        obj.push_str(&format!("v {} {} {}\n", s(1, 0.2), s(2, 0.08), s(4, 0.02)));
    }
    obj.push_str("f 1 2 4\nf 1 4 3\nf 5 6 8\nf 5 8 7\n");
    std::fs::write(dir.join("meshes/foot.obj"), obj).expect("obj");
    let urdf = with_feet(
        r#"<origin xyz="0 0.015 -0.096" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/foot.obj"/></geometry>"#,
    );
    std::fs::write(dir.join("r.urdf"), urdf).expect("urdf");
    let r = Robot::from_urdf_file(dir.join("r.urdf")).expect("loads");
    assert!((r.foot_length() - 0.2).abs() < 1e-6 && (r.foot_width() - 0.08).abs() < 1e-6);
    // A mesh that is not there is a clean error naming it.
    std::fs::remove_file(dir.join("meshes/foot.obj")).expect("rm");
    match Robot::from_urdf_file(dir.join("r.urdf")) {
        Err(RobotError::Mesh { file, .. }) => assert!(file.contains("foot.obj"), "{file}"),
        other => panic!("expected a mesh error, got {other:?}"),
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn leg_count_other_than_two_is_not_a_biped() {
    // A third leg: a copy of the left leg, renamed, hung from the pelvis.
    let start =
        SAIKA_URDF.find("<link name=\"l_hip_yaw_link\"").or_else(|| SAIKA_URDF.find("<joint name=\"l_hip_yaw\""));
    let start = start.expect("left leg");
    let end =
        SAIKA_URDF.find("<link name=\"r_").or_else(|| SAIKA_URDF.find("<joint name=\"r_hip_yaw\"")).expect("right leg");
    let (a, b) = (start.min(end), start.max(end));
    let leg = SAIKA_URDF[a..b].replace("\"l_", "\"m_");
    let three = SAIKA_URDF.replace("</robot>", &format!("{leg}</robot>"));
    match Robot::from_urdf_str(&three, None) {
        Err(RobotError::NotBiped { count, chains }) => {
            assert_eq!(count, 3, "{chains}");
            assert!(chains.contains("m_foot") && chains.contains("l_foot") && chains.contains("r_foot"), "{chains}");
        }
        other => panic!("expected not a biped, got {other:?}"),
    }
    let e = Robot::from_urdf_str(&three, None).expect_err("refused").to_string();
    assert!(e.starts_with("not a biped: found 3 leg chains ("), "{e}");
}

const SAIKA_SIDECAR: &str = include_str!("../assets/saika3.footplan.json");

/// The bundled URDF hung, by a fixed joint turned `yaw` about z, under a new massless root
/// link: the same robot whose root frame no longer has x forward and y to its left.
fn turned(yaw: f64) -> String {
    let head = "<robot name=\"saika3\">";
    assert!(SAIKA_URDF.contains(head));
    SAIKA_URDF.replace(
        head,
        &format!(
            r#"{head}<link name="world_frame"/><joint name="turn" type="fixed"><parent link="world_frame"/><child link="pelvis"/><origin xyz="0.2 -0.1 0" rpy="0 0 {yaw}"/></joint>"#
        ),
    )
}

/// Every walking parameter of `a` equals `b`'s within `tol`.
fn assert_same_params(a: &Robot, b: &Robot, tol: f64, what: &str) {
    let pa = serde_json::to_value(a.walking_params().expect("params")).expect("json");
    let pb = serde_json::to_value(b.walking_params().expect("params")).expect("json");
    let (pa, pb) = (pa.as_object().expect("object"), pb.as_object().expect("object"));
    assert_eq!(pa.len(), pb.len());
    for (k, va) in pa {
        let (x, y) = (va.as_f64().expect("number"), pb[k].as_f64().expect("number"));
        assert!((x - y).abs() <= tol, "{what}: {k} {x} vs {y}");
    }
}

#[test]
fn a_turned_root_frame_gives_the_same_robot_walking_forward() {
    let original = Robot::saika3().expect("bundled");
    let bare_original = bare();
    for yaw in [std::f64::consts::PI, std::f64::consts::FRAC_PI_2, -std::f64::consts::FRAC_PI_2] {
        let urdf = turned(yaw);
        // With the bundled sidecar (legs named) and without any (legs found from the tree).
        for (sidecar, reference) in [(Some(SAIKA_SIDECAR), &original), (None, &bare_original)] {
            let what = format!("yaw {yaw}, sidecar {}", sidecar.is_some());
            let r = Robot::from_urdf_str(&urdf, sidecar).unwrap_or_else(|e| panic!("{what}: {e}"));
            assert!((r.heading() - yaw).abs() < 1e-12, "{what}: heading {}", r.heading());
            assert_eq!(r.foot_link_name(footplan::geometry::Foot::Left), "l_foot", "{what}");
            assert!(r.has_closed_form_ik(), "{what}: the legs are still the closed-form shape");
            assert_same_params(&r, reference, 1e-6, &what);
            assert!((r.postures().enhanced.knee - reference.postures().enhanced.knee).abs() < 1e-12);
        }
    }
    // Unturned, the new root (offset only) changes nothing but round-off.
    let r = Robot::from_urdf_str(&turned(0.0), Some(SAIKA_SIDECAR)).expect("loads");
    assert_eq!(r.heading(), 0.0);
    assert_same_params(&r, &original, 1e-12, "yaw 0");
}

/// The bundled URDF drawn with `up` pointing up: hung under a new massless root by the fixed
/// turn that takes +z onto `up` (the inverse of `UpAxis::rpy`, a turn about one axis).
fn drawn(up: footplan::robot::UpAxis) -> String {
    let head = "<robot name=\"saika3\">";
    let [r, p, y] = up.rpy().map(|a| -a);
    SAIKA_URDF.replace(
        head,
        &format!(
            r#"{head}<link name="drawing"/><joint name="drawn" type="fixed"><parent link="drawing"/><child link="pelvis"/><origin xyz="0 0 0" rpy="{r} {p} {y}"/></joint>"#
        ),
    )
}

#[test]
fn a_model_drawn_another_axis_up_loads_upright_when_its_sidecar_says_so() {
    use footplan::robot::UpAxis;
    let original = Robot::saika3().expect("bundled");
    let bare_original = bare();
    let named: serde_json::Value = serde_json::from_str(SAIKA_SIDECAR).expect("sidecar json");
    for up in UpAxis::ALL {
        let urdf = drawn(up);
        let what = format!("drawn {} up", up.name());
        // The bundled sidecar with `up` added, and `up` alone (legs found from the tree).
        let mut with_legs = named.clone();
        with_legs["up"] = serde_json::Value::from(up.name());
        let alone = format!(r#"{{"up": "{}"}}"#, up.name());
        for (sidecar, reference) in [(with_legs.to_string(), &original), (alone, &bare_original)] {
            let r = Robot::from_urdf_str(&urdf, Some(&sidecar)).unwrap_or_else(|e| panic!("{what}: {e}"));
            assert_eq!(r.foot_link_name(footplan::geometry::Foot::Left), "l_foot", "{what}");
            assert_same_params(&r, reference, 1e-6, &what);
        }
        // Unasked, a model drawn sideways or upside down is refused (upside down its arms
        // hang lowest, and no posture balances on them), not loaded lying down.
        if up != UpAxis::PlusZ {
            let e = Robot::from_urdf_str(&urdf, None).map(|r| r.name().to_string());
            assert!(e.is_err(), "{what}: loaded unasked");
        }
    }
    // A hint names an axis that does load: drawn +y up, it is the one.
    match Robot::from_urdf_str(&drawn(UpAxis::PlusY), None) {
        Err(e @ RobotError::NotUpright { up, .. }) => {
            assert!(e.to_string().contains(r#""up": "+y""#), "{e}");
            assert_eq!(up, "+y");
        }
        other => panic!("drawn +y up: expected the up-axis hint, got {:?}", other.map(|r| r.name().to_string())),
    }
    let bad = Robot::from_urdf_str(SAIKA_URDF, Some(r#"{"up": "y"}"#)).unwrap_err();
    assert!(matches!(bad, RobotError::Sidecar { .. }), "{bad}");
}

#[test]
fn a_sidecar_left_foot_on_the_robots_right_is_refused() {
    // Turned half a turn, the root's +y is the robot's right; a sidecar naming legs by the root
    // frame would call r_foot the left one.
    let swapped =
        SAIKA_SIDECAR.replace("\"left\"", "\"tmp\"").replace("\"right\"", "\"left\"").replace("\"tmp\"", "\"right\"");
    match Robot::from_urdf_str(&turned(std::f64::consts::PI), Some(&swapped)) {
        Err(RobotError::Feet { message }) => {
            assert!(message.contains("'r_foot' is on the robot's right") && message.contains("root -x"), "{message}");
        }
        other => panic!("expected a feet error, got {other:?}"),
    }
}

#[test]
fn knees_and_toes_that_disagree_about_forward_are_refused() {
    // The soles moved 6 cm behind the ankles: the toes point backward, the knees flex forward.
    let back = FOOT_BOX.replace("xyz=\"0 ", "xyz=\"-0.06 ");
    let urdf = with_feet(&back);
    match Robot::from_urdf_str(&urdf, None) {
        Err(RobotError::Feet { message }) => {
            assert!(message.contains("knees flex as if forward were root +x"), "{message}");
            assert!(message.contains("toes point to root -x"), "{message}");
        }
        other => panic!("expected a feet error, got {other:?}"),
    }
    // 2 cm ahead, both agree: the root frame stands.
    let urdf = with_feet(&FOOT_BOX.replace("xyz=\"0 ", "xyz=\"0.02 "));
    assert_eq!(Robot::from_urdf_str(&urdf, None).expect("loads").heading(), 0.0);
}

#[test]
fn a_turned_root_frame_walks_with_the_same_leg_angles() {
    use footplan::geometry::Pose2;
    use footplan::planner::{PlanOptions, plan};
    use footplan::scene::{Goal, Scene};
    use footplan::walking::{WalkOptions, WalkPattern, WholeBody};
    let scene =
        Scene::new(None, Pose2::new(0.0, 0.0, 0.0), Goal { x: 1.0, y: 0.3, theta: Some(0.5) }, vec![]).expect("scene");
    let angles = |r: &Robot| {
        let p = plan(&scene, r, &PlanOptions::default()).expect("plans");
        assert!(p.found);
        let w = WalkPattern::generate(&p, &scene, &WalkOptions::for_robot(r).expect("options")).expect("pattern");
        let m = WholeBody::new(r).expect("legs").solve(&w).expect("reachable");
        (m.q, m.pelvis)
    };
    let (q0, pelvis0) = angles(&Robot::saika3().expect("bundled"));
    let turned = Robot::from_urdf_str(&turned(std::f64::consts::PI), Some(SAIKA_SIDECAR)).expect("loads");
    let (q1, pelvis1) = angles(&turned);
    assert_eq!(q0.len(), q1.len());
    let worst = q0.iter().zip(&q1).flat_map(|(a, b)| a.iter().zip(b).map(|(x, y)| (x - y).abs())).fold(0.0, f64::max);
    assert!(worst < 1e-6, "leg angles differ by {worst}");
    // The root (the new frame) faces backward: its yaw is the pelvis's plus pi.
    for (a, b) in pelvis0.iter().zip(&pelvis1) {
        let d = (b[3] - a[3] - std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI);
        assert!(d.min(2.0 * std::f64::consts::PI - d) < 1e-6, "yaw {} vs {}", a[3], b[3]);
    }
}
