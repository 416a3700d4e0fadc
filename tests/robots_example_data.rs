//! Every humanoid of `example-robot-data` (the PyPI package: URDFs and meshes) loads, gets
//! plausible walking parameters and plans a 3 m walk around a box; quadrupeds and arms are
//! refused as not bipeds. The package is found through `EXAMPLE_ROBOT_DATA_DIR` (its
//! `robots` folder) or in a virtual environment of this checkout; without it the test says
//! so and passes, unless `FOOTPLAN_REQUIRE_EXAMPLE_DATA` is set: `.ci/test` sets it and runs
//! this file again once the `test` extra has installed the package, so in CI it cannot skip.

use std::path::{Path, PathBuf};

use footplan::geometry::Pose2;
use footplan::planner::{PlanOptions, RobotStepModel, check_plan, plan};
use footplan::robot::{JointLimits, Robot, RobotError};
use footplan::scene::{Goal, Obstacle, Scene};

/// The humanoids: every biped of the package with 6-joint legs and feet with geometry.
pub const HUMANOIDS: &[&str] = &[
    "talos_data/robots/talos_reduced.urdf",
    "talos_data/robots/talos_full_v2_box.urdf",
    "talos_data/robots/talos_full_v2.urdf",
    "g1_description/urdf/g1_29dof_rev_1_0.urdf",
    "romeo_description/urdf/romeo.urdf",
    "icub_description/robots/icub_reduced.urdf",
];
const NOT_BIPEDS: &[&str] = &[
    "go2_description/urdf/go2.urdf",
    "solo_description/robots/solo.urdf",
    "anymal_b_simple_description/robots/anymal.urdf",
    "panda_description/urdf/panda.urdf",
    "ur_description/urdf/ur5_robot.urdf",
];

fn data_dir() -> Option<PathBuf> {
    if let Some(d) = std::env::var_os("EXAMPLE_ROBOT_DATA_DIR") {
        return Some(PathBuf::from(d));
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for venv in [".venv", "target/venv-ci"] {
        let lib = root.join(venv).join("lib");
        let Ok(entries) = std::fs::read_dir(&lib) else { continue };
        for e in entries.flatten() {
            let d = e.path().join("site-packages/cmeel.prefix/share/example-robot-data/robots");
            if d.is_dir() {
                return Some(d);
            }
        }
    }
    assert!(
        std::env::var_os("FOOTPLAN_REQUIRE_EXAMPLE_DATA").is_none(),
        "FOOTPLAN_REQUIRE_EXAMPLE_DATA is set but example-robot-data was not found"
    );
    None
}

fn around_a_box() -> Scene {
    let b = Obstacle::new(1, [[1.35, -0.15], [1.65, -0.15], [1.65, 0.15], [1.35, 0.15]], 1.5).expect("box");
    Scene::new(Some("box".into()), Pose2::new(0.0, 0.0, 0.0), Goal { x: 3.0, y: 0.0, theta: Some(0.0) }, vec![b])
        .expect("scene")
}

/// `r` plans a walk around the box that passes the plan check (`what` names it in failures).
fn walks_around_a_box(r: &Robot, what: &str) {
    let scene = around_a_box();
    let result = plan(&scene, r, &PlanOptions::default()).unwrap_or_else(|e| panic!("{what}: {e}"));
    assert!(result.found, "{what}: no plan ({:?})", result.status);
    let model = RobotStepModel::new(r).expect("model");
    check_plan(&result, &scene, &model, 0.02).unwrap_or_else(|e| panic!("{what}: {e}"));
}

#[test]
fn every_humanoid_loads_gets_plausible_parameters_and_plans() {
    let Some(dir) = data_dir() else {
        eprintln!(
            "skipped: example-robot-data not found (pip install example-robot-data, or set EXAMPLE_ROBOT_DATA_DIR)"
        );
        return;
    };
    for f in HUMANOIDS {
        let r = Robot::from_urdf_file(dir.join(f)).unwrap_or_else(|e| panic!("{f}: {e}"));
        let p = r.walking_params().unwrap_or_else(|e| panic!("{f}: {e}"));
        let leg = r.leg_length();
        let ratio = p.max_step_length / leg;
        eprintln!(
            "{f}: step {:.4} gap {:.4} twist {:.3} stance {:.4} leg {leg:.4} ratio {ratio:.3}",
            p.max_step_length, p.step_over_width, p.max_twist, p.stance_width
        );
        assert!((0.05..=0.6).contains(&ratio), "{f}: step {} for leg {leg}", p.max_step_length);
        walks_around_a_box(&r, f);
    }
}

/// In an empty room every humanoid reaches the goal facing any of eight headings with the
/// chapter's own tree, not a fallback: a robot whose hips twist far (G1's do two radians) turns
/// in place in more, smaller chunks so that its body stays on the goal.
#[test]
fn every_humanoid_turns_onto_any_goal_heading_in_an_empty_room() {
    let Some(dir) = data_dir() else {
        eprintln!("skipped: example-robot-data not found");
        return;
    };
    for f in HUMANOIDS {
        let r = Robot::from_urdf_file(dir.join(f)).unwrap_or_else(|e| panic!("{f}: {e}"));
        let model = RobotStepModel::new(&r).expect("model");
        for k in 0..8 {
            let theta = -3.0 + 0.75 * k as f64;
            let goal = Goal { x: -1.6, y: -1.2, theta: Some(theta) };
            let scene = Scene::new(None, Pose2::new(0.7, 0.6, 3.05), goal, vec![]).expect("scene");
            let result = plan(&scene, &r, &PlanOptions::default()).unwrap_or_else(|e| panic!("{f}: {e}"));
            assert!(result.found, "{f}: heading {theta}: {:?}", result.status);
            assert_eq!(result.stats.method, Some(footplan::planner::PlanMethod::Tree), "{f}: heading {theta}");
            check_plan(&result, &scene, &model, 0.02).unwrap_or_else(|e| panic!("{f}: {e}"));
        }
    }
}

/// iCub's root frame has x pointing backward and y to the robot's right: the knees (they flex
/// to negative angles) and the feet (the toes reach further than the heels) say so, and the
/// analysis runs in the robot's own frame: l_ankle_2 is its left foot and it can step over a
/// gap.
#[test]
fn icub_faces_its_own_forward() {
    use footplan::geometry::Foot;
    let Some(dir) = data_dir() else {
        eprintln!("skipped: example-robot-data not found");
        return;
    };
    let r = Robot::from_urdf_file(dir.join("icub_description/robots/icub_reduced.urdf")).expect("loads");
    assert!((r.heading() - std::f64::consts::PI).abs() < 1e-12, "heading {}", r.heading());
    assert_eq!((r.foot_link_name(Foot::Left), r.foot_link_name(Foot::Right)), ("l_ankle_2", "r_ankle_2"));
    let p = r.walking_params().expect("params");
    assert!(p.step_over_width > 0.02, "gap {}", p.step_over_width);
    // Left is the robot's left: the left sole lies at root -y (the root's y points right).
    let q = vec![0.0; r.joint_names().len()];
    assert!(r.sole_pose(Foot::Left, &q).expect("sole").y < r.sole_pose(Foot::Right, &q).expect("sole").y);
}

/// simple_humanoid's feet have no geometry at all: refused with the sidecar hint. With a
/// sidecar giving the sole (an HRP-2-sized foot under the ankle) it is refused again, on its
/// joint limits: every pitch axis is +y and its right knee and right ankle pitch both range over
/// [0, 2.618] rad, so over a flat foot a bent right knee would need a negative ankle pitch
/// (-0.185 rad at the default 0.6 rad bend). Those limits contradict the robot's own SRDF,
/// whose half-sitting pose holds ankle pitches of -0.419 rad: told so by name
/// (`joint_limits` "ignore"), it gets plausible parameters and plans the walk.
#[test]
fn simple_humanoid_plans_once_told_its_limits_are_wrong() {
    let Some(dir) = data_dir() else {
        eprintln!("skipped: example-robot-data not found");
        return;
    };
    let base = dir.join("simple_humanoid_description");
    let urdf = base.join("urdf/simple_humanoid.urdf");
    match Robot::from_urdf_file(&urdf) {
        Err(RobotError::Feet { message }) => assert!(message.contains("sidecar"), "{message}"),
        other => panic!("expected the sidecar hint, got {other:?}"),
    }
    let side = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/robots/simple_humanoid.footplan.json");
    let opts = footplan::robot::LoadOptions { sidecar: Some(side), ..Default::default() };
    match Robot::from_urdf_file_with(&urdf, &opts) {
        Err(RobotError::Analysis(m)) => {
            // Said where the weight ends up (not where the search starts), with the value.
            assert!(m.contains("cannot balance the normal posture (knee 0.60 rad)"), "{m}");
            assert!(m.contains("with the weight shifted, joint 'RLEG_ANKLE_P' would need -0.18"), "{m}");
            assert!(m.contains("outside [0.0000, 2.6180]"), "{m}");
            assert!(m.contains("no shallower bend balances either"), "{m}");
            assert!(m.contains("joint_limits \"ignore\""), "{m}");
        }
        other => panic!("expected an analysis error, got {other:?}"),
    }
    // The evidence: the SRDF's half-sitting ankle pitch lies outside the URDF's range.
    let srdf = std::fs::read_to_string(base.join("srdf/simple_humanoid.srdf")).expect("srdf");
    let half_sitting = &srdf[srdf.find("name=\"half_sitting\"").expect("half_sitting")..];
    let at = half_sitting.find("name=\"RLEG_ANKLE_P\"").expect("ankle in half_sitting");
    let value: f64 = half_sitting[at..].split('"').nth(3).and_then(|v| v.parse().ok()).expect("value");
    let strict =
        footplan::robot::KinematicModel::from_urdf_str(&std::fs::read_to_string(&urdf).expect("urdf")).expect("model");
    let ankle = strict.joints().iter().find(|j| j.name == "RLEG_ANKLE_P").expect("ankle joint");
    assert!(!ankle.within_limits(value, 0.0), "half-sitting {value} within [{}, {}]", ankle.lower, ankle.upper);

    let opts = footplan::robot::LoadOptions { joint_limits: Some(JointLimits::Ignore), ..opts };
    let r = Robot::from_urdf_file_with(&urdf, &opts).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(r.joint_limits(), JointLimits::Ignore);
    let p = r.walking_params().expect("params");
    let ratio = p.max_step_length / r.leg_length();
    eprintln!(
        "simple_humanoid (limits ignored): step {:.4} gap {:.4} twist {:.3} ratio {ratio:.3}",
        p.max_step_length, p.step_over_width, p.max_twist
    );
    assert!((0.05..=0.6).contains(&ratio), "step {} for leg {}", p.max_step_length, r.leg_length());
    walks_around_a_box(&r, "simple_humanoid");
}

/// The `human` model is drawn y-up (its legs hang along −y): refused with the axis named, it
/// loads, balances and plans a valid walk once a sidecar says `"up": "+y"`.
#[test]
fn the_y_up_human_model_loads_once_its_sidecar_says_so() {
    let Some(dir) = data_dir() else {
        eprintln!("skipped: example-robot-data not found");
        return;
    };
    let urdf = dir.join("human_description/robots/human.urdf");
    match Robot::from_urdf_file(&urdf) {
        Err(RobotError::NotUpright { up, .. }) => assert_eq!(up, "+y"),
        other => panic!("expected the up-axis hint, got {:?}", other.map(|r| r.name().to_string())),
    }
    let side = std::env::temp_dir().join(format!("footplan-human-up-{}.json", std::process::id()));
    std::fs::write(&side, r#"{"up": "+y"}"#).expect("sidecar");
    let opts = footplan::robot::LoadOptions { sidecar: Some(side.clone()), ..Default::default() };
    let r = Robot::from_urdf_file_with(&urdf, &opts).unwrap_or_else(|e| panic!("{e}"));
    let _ = std::fs::remove_file(&side);
    let p = r.walking_params().expect("params");
    // A person's proportions: a sole about a quarter metre long, feet a hand apart.
    assert!((0.2..0.35).contains(&p.foot_length) && (0.08..0.3).contains(&p.stance_width), "{p:?}");
    walks_around_a_box(&r, "human");
}

/// Bolt's feet are binary STL files whose header begins with "solid": they load (the robot
/// is then refused for its three-joint legs, not for its meshes).
#[test]
fn bolt_is_refused_for_its_legs_not_for_its_solid_headed_binary_meshes() {
    let Some(dir) = data_dir() else {
        eprintln!("skipped: example-robot-data not found");
        return;
    };
    let e = Robot::from_urdf_file(dir.join("bolt_description/robots/bolt.urdf")).expect_err("3-joint legs");
    let m = e.to_string();
    assert!(m.contains("movable joints") && !m.contains("mesh"), "{m}");
}

#[test]
fn quadrupeds_and_arms_are_refused_as_not_bipeds() {
    let Some(dir) = data_dir() else {
        eprintln!("skipped: example-robot-data not found");
        return;
    };
    for f in NOT_BIPEDS {
        match Robot::from_urdf_file(dir.join(f)) {
            Err(RobotError::NotBiped { count, chains }) => {
                assert_ne!(count, 2, "{f}");
                assert!(!chains.is_empty(), "{f}");
            }
            other => panic!("{f}: expected 'not a biped', got {other:?}"),
        }
    }
}

/// The table of docs/robot.md: `cargo test --test robots_example_data table -- --ignored --nocapture`.
#[test]
#[ignore]
fn table() {
    use footplan::geometry::Foot;
    use footplan::robot::Posture;
    let Some(dir) = data_dir() else { return };
    let simple = "simple_humanoid_description/urdf/simple_humanoid.urdf";
    for f in HUMANOIDS.iter().copied().chain([simple]) {
        let t = std::time::Instant::now();
        let opts = if f == simple {
            footplan::robot::LoadOptions {
                sidecar: Some(
                    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/robots/simple_humanoid.footplan.json"),
                ),
                joint_limits: Some(JointLimits::Ignore),
                ..Default::default()
            }
        } else {
            Default::default()
        };
        let r = Robot::from_urdf_file_with(dir.join(f), &opts).expect("loads");
        let dt = t.elapsed();
        let p = r.walking_params().expect("params");
        let q = r.posture_q(Posture::Normal, Foot::Left).expect("q");
        let com_z =
            r.pelvis_pose(Posture::Normal, Foot::Left).translation.vector.z + r.center_of_mass(&q).expect("com").z;
        let k = r.postures();
        println!(
            "| {f} | {:.4} | {:.4} | {:.3} | {:.4} | {com_z:.3} | {:.3} | {:.3} x {:.3} | {:.2}/{:.2} | {} / {} | {dt:.0?} |",
            p.max_step_length,
            p.step_over_width,
            p.max_twist,
            p.stance_width,
            r.leg_length(),
            p.foot_length,
            p.foot_width,
            k.normal.knee,
            k.enhanced.knee,
            r.foot_link_name(Foot::Left),
            r.foot_link_name(Foot::Right),
        );
    }
}
