//! Unit tests of the robot module (integration tests live in `tests/robot.rs`).

use super::*;
use crate::geometry::{Foot, Pose2};

fn robot() -> Robot {
    match Robot::saika3() {
        Ok(r) => r,
        Err(e) => panic!("bundled model must load: {e}"),
    }
}

/// Diagnostic: prints the figures and ASCII rasters (`cargo test -p footplan-core figures_report -- --ignored --nocapture`).
#[test]
#[ignore]
fn figures_report() {
    let r = robot();
    let p = r.walking_params().expect("params");
    println!("{p:#?}");
    for posture in [Posture::Normal, Posture::Enhanced] {
        let t = std::time::Instant::now();
        let a = r.stepping_area(&SteppingAreaOptions { posture, ..Default::default() }).expect("area");
        println!(
            "{posture:?}: step {:.4} gap {:.4} area {:.4} lat {:.4} in {:?}",
            a.max_step_length,
            a.gap,
            a.usable_area,
            a.lateral_range,
            t.elapsed()
        );
        let n = a.xs.len();
        for iy in (0..n).rev() {
            let row: String = (0..n)
                .map(|ix| {
                    let k = iy * n + ix;
                    if a.usable[k] {
                        '#'
                    } else {
                        match a.classes[k] {
                            CellClass::StableReachable => 'o',
                            CellClass::JointLimited => '|',
                            CellClass::OnOtherFoot => '=',
                            CellClass::Unstable => '.',
                        }
                    }
                })
                .collect();
            println!("{:+.2} {row}", a.ys[iy]);
        }
    }
    let _ = Pose2::new(0.0, 0.0, 0.0);
    let _ = Foot::Left;
}

#[test]
#[ignore]
fn calibration_sweep() {
    let urdf = include_str!("../../assets/saika3.urdf");
    let base: serde_json::Value =
        serde_json::from_str(include_str!("../../assets/saika3.footplan.json")).expect("json");
    let kn: Vec<f64> =
        std::env::var("KN").unwrap_or("0.8,0.85,0.9,0.95".into()).split(',').map(|v| v.parse().expect("f")).collect();
    let ke: Vec<f64> =
        std::env::var("KE").unwrap_or("1.6,1.7,1.8".into()).split(',').map(|v| v.parse().expect("f")).collect();
    for &a in &kn {
        for &b in &ke {
            let mut j = base.clone();
            j["postures"]["normal"]["knee"] = a.into();
            j["postures"]["enhanced"]["knee"] = b.into();
            let r = match Robot::from_urdf_str(urdf, Some(&j.to_string())) {
                Ok(r) => r,
                Err(e) => {
                    println!("{a} {b}: {e}");
                    continue;
                }
            };
            let p = match r.walking_params() {
                Ok(p) => p,
                Err(e) => {
                    println!("{a} {b}: {e}");
                    continue;
                }
            };
            let an = r.stepping_area(&SteppingAreaOptions::default()).expect("a").usable_area;
            let ae = r
                .stepping_area(&SteppingAreaOptions { posture: Posture::Enhanced, ..Default::default() })
                .expect("a")
                .usable_area;
            println!(
                "kn {a:.3} ke {b:.3}: step {:.4} gap {:.4} ratio {:.3} (an {an:.4} ae {ae:.4}) twist {:.3} ext {:.3} lat {:.3} arm_h {:.3}",
                p.max_step_length,
                p.step_over_width,
                ae / an,
                p.max_twist,
                p.extended_step_length,
                p.lateral_range,
                p.arm_height
            );
        }
    }
}

/// The geometric Jacobian the numeric IK steps with is the derivative of the foot pose: its
/// columns match central differences of forward kinematics (position and rotation vector).
#[test]
fn leg_jacobian_matches_finite_differences() {
    let r = robot();
    let st = &r.stances[0][0];
    for (li, leg) in r.legs.iter().enumerate() {
        for v in [[0.0; 6], [0.1, -0.05, -0.4, 0.8, -0.4, 0.05], [-0.2, 0.1, -0.9, 1.3, -0.5, -0.1]] {
            let (pose, jac) = leg.foot_pose_and_jacobian(&r.model, &st.q, &v);
            assert!((pose.translation.vector - leg.foot_pose(&r.model, &st.q, &v).translation.vector).norm() < 1e-12);
            let h = 1e-6;
            for k in 0..6 {
                let (mut a, mut b) = (v, v);
                a[k] += h;
                b[k] -= h;
                let (pa, pb) = (leg.foot_pose(&r.model, &st.q, &a), leg.foot_pose(&r.model, &st.q, &b));
                let lin = (pa.translation.vector - pb.translation.vector) / (2.0 * h);
                let ang = (pa.rotation * pb.rotation.inverse()).scaled_axis() / (2.0 * h);
                for i in 0..3 {
                    assert!((jac[(i, k)] - lin[i]).abs() < 1e-6, "leg {li} joint {k} row {i}");
                    assert!((jac[(i + 3, k)] - ang[i]).abs() < 1e-6, "leg {li} joint {k} row {}", i + 3);
                }
            }
        }
    }
}

#[test]
fn dls_agrees_with_the_closed_form() {
    let r = robot();
    let leg = &r.legs[1];
    let st = &r.stances[0][0];
    let mut n = 0;
    for &(x, y, t) in &[(0.05, -0.16, 0.0), (0.12, -0.2, 0.3), (0.0, -0.22, -0.4), (0.15, -0.17, 0.1)] {
        let target = r.foot_target(&st.pelvis, Foot::Right, &Pose2::new(x, y, t));
        let Some(a) = &leg.analytic else { panic!("saika3 legs are closed-form") };
        let exact = leg.closed_form(a, &target).expect("reachable");
        let seed = exact.map(|v| v + 0.05);
        let num = leg.dls(&r.model, &st.q, &target, &seed).expect("dls converges");
        for k in 0..6 {
            assert!((num[k] - exact[k]).abs() < 1e-7, "joint {k}: {} vs {}", num[k], exact[k]);
        }
        n += 1;
    }
    assert_eq!(n, 4);
}

#[test]
fn non_intersecting_hip_axes_fall_back_to_damped_least_squares() {
    // Offset the knees 1 cm forward: the closed form no longer applies.
    let urdf = include_str!("../../assets/saika3.urdf").replace(
        "<origin xyz=\"0 0 -0.2\" rpy=\"0 0 0\"/>\n    <axis xyz=\"0 1 0\"/>\n    <limit lower=\"0\"",
        "<origin xyz=\"0.01 0 -0.2\" rpy=\"0 0 0\"/>\n    <axis xyz=\"0 1 0\"/>\n    <limit lower=\"0\"",
    );
    let r = Robot::from_urdf_str(&urdf, Some(include_str!("../../assets/saika3.footplan.json"))).expect("loads");
    assert!(!r.has_closed_form_ik());
    let w = r.stance_width();
    for target in [Pose2::new(0.1, -w, 0.0), Pose2::new(0.05, -w - 0.03, 0.2)] {
        let q = r.leg_ik(Posture::Normal, Foot::Left, target).expect("reachable");
        let s = r.sole_pose(Foot::Left, &q).expect("sole");
        let got = s.relative(&r.sole_pose(Foot::Right, &q).expect("sole"));
        assert!(
            (got.x - target.x).abs() < 1e-6
                && (got.y - target.y).abs() < 1e-6
                && (got.theta - target.theta).abs() < 1e-6
        );
    }
    assert!(r.leg_ik(Posture::Normal, Foot::Left, Pose2::new(0.8, -w, 0.0)).is_err());
    let p = r.walking_params().expect("params");
    assert!(p.max_step_length > 0.1);
}

#[test]
fn reach_finds_the_boundary() {
    let s = area::reach(|x| x <= 0.123456, 0.01, 1.0);
    assert!((s - 0.123456).abs() < 1e-8);
    assert_eq!(area::reach(|_| false, 0.01, 1.0), 0.0);
    assert_eq!(area::reach(|_| true, 0.25, 1.0), 1.0);
}

#[test]
fn hull_and_stability_edges() {
    use nalgebra::Point2;
    let h = convex_hull(vec![
        Point2::new(0.0, 0.0),
        Point2::new(1.0, 0.0),
        Point2::new(1.0, 1.0),
        Point2::new(0.0, 1.0),
        Point2::new(0.5, 0.5),
    ]);
    assert_eq!(h.len(), 4);
    assert!(is_statically_stable(&Point2::new(1.0, 0.5), &h));
    assert!(!is_statically_stable(&Point2::new(1.0 + 1e-6, 0.5), &h));
    assert!(!is_statically_stable(&Point2::new(f64::NAN, 0.5), &h));
    assert!(!is_statically_stable(&Point2::new(0.0, 0.0), &h[..2]));
}

#[test]
fn posture_balances_zmp_on_the_support_sole_centre() {
    let r = robot();
    for posture in [Posture::Normal, Posture::Enhanced] {
        for support in [Foot::Left, Foot::Right] {
            let st = &r.stances[posture.index()][foot_index(support)];
            let c = st.pelvis * r.model.com_of(&r.model.fk_unchecked(&st.q));
            assert!(c.x.abs() < 1e-12 && c.y.abs() < 1e-12);
            // Upper body upright: the pelvis has no rotation.
            assert!(st.pelvis.rotation.angle() < 1e-15);
        }
    }
    let hn = r.pelvis_pose(Posture::Normal, Foot::Left).translation.vector.z;
    let he = r.pelvis_pose(Posture::Enhanced, Foot::Left).translation.vector.z;
    assert!(he < hn - 0.03, "enhanced lowers the hip: {he} vs {hn}");
}

/// A limit that blocks every posture is named, with the way out; `joint_limits: "ignore"`
/// (in the sidecar or the load options) takes it, and relaxing limits only ever adds
/// placements to the stepping area.
#[test]
fn joint_limits_can_be_ignored_by_name() {
    use super::JointLimits;
    let urdf = include_str!("../../assets/saika3.urdf")
        .replace("<limit lower=\"0\" upper=\"2.4\" effort=\"60\"", "<limit lower=\"0\" upper=\"0.5\" effort=\"60\"");
    assert_ne!(urdf, include_str!("../../assets/saika3.urdf"));
    let side = include_str!("../../assets/saika3.footplan.json");
    match Robot::from_urdf_str(&urdf, Some(side)) {
        Err(RobotError::Analysis(m)) => {
            assert!(m.contains("knee") && m.contains("outside [0.0000, 0.5000]"), "{m}");
            assert!(m.ends_with("load it with joint_limits \"ignore\""), "{m}");
        }
        other => panic!("expected the knee limit to refuse the postures, got {other:?}"),
    }
    let relaxed = side.replacen('{', "{\n  \"joint_limits\": \"ignore\",", 1);
    let r = Robot::from_urdf_str(&urdf, Some(&relaxed)).expect("loads without limits");
    assert_eq!(r.joint_limits(), JointLimits::Ignore);
    assert!(r.walking_params().is_ok());

    // Same model, limits enforced or not: every placement usable under the limits stays usable.
    let strict = Robot::saika3().expect("bundled");
    let loose =
        Robot::from_urdf_str(include_str!("../../assets/saika3.urdf"), Some(&relaxed)).expect("bundled, relaxed");
    let w = strict.stance_width();
    let (mut both, mut only_loose) = (0, 0);
    for i in 0..=20 {
        for j in 0..=10 {
            for t in [-0.4, 0.0, 0.4] {
                let p = Pose2::new(-0.3 + 0.03 * f64::from(i), -w - 0.15 + 0.03 * f64::from(j), t);
                for posture in [Posture::Normal, Posture::Enhanced] {
                    let (a, b) =
                        (strict.is_usable_step(posture, Foot::Left, p), loose.is_usable_step(posture, Foot::Left, p));
                    assert!(!a || b, "{p:?} usable only under limits");
                    both += usize::from(a);
                    only_loose += usize::from(b && !a);
                }
            }
        }
    }
    assert!(both > 50, "the grid must reach into the stepping area ({both})");
    eprintln!("placements usable with limits {both}, only without {only_loose}");
}

/// The stepping-area test recomputes only the swing leg's links; its centre of gravity must be
/// the whole-body one bit for bit, or a placement on the support polygon's edge could flip.
#[test]
fn swing_leg_centre_of_gravity_equals_the_whole_body_one() {
    let r = robot();
    let mut seed = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    for posture in [Posture::Normal, Posture::Enhanced] {
        for support in [Foot::Left, Foot::Right] {
            let st = &r.stances[posture.index()][foot_index(support)];
            let leg = &r.legs[foot_index(support.other())];
            for _ in 0..50 {
                let v: [f64; 6] = std::array::from_fn(|_| next());
                let mut q = st.q.clone();
                leg.q_idx.iter().zip(v).for_each(|(&i, a)| q[i] = a);
                let whole = r.model.com_of(&r.model.fk_unchecked(&q));
                let part = r.model.com_moving(&st.com, |i| q[i]);
                assert_eq!(whole, part);
            }
            // Moving the other leg's joints is not what the frame was built for: it differs.
            let other = &r.legs[foot_index(support)];
            let mut q = st.q.clone();
            q[other.q_idx[2]] += 0.3;
            let whole = r.model.com_of(&r.model.fk_unchecked(&q));
            assert_ne!(whole, r.model.com_moving(&st.com, |i| q[i]));
        }
    }
}
