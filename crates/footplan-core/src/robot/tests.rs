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
        println!("{posture:?}: step {:.4} gap {:.4} area {:.4} lat {:.4} in {:?}", a.max_step_length, a.gap, a.usable_area, a.lateral_range, t.elapsed());
        let n = a.xs.len();
        for iy in (0..n).rev() {
            let row: String = (0..n)
                .map(|ix| {
                    let k = iy * n + ix;
                    if a.usable[k] { '#' } else { match a.classes[k] { CellClass::StableReachable => 'o', CellClass::JointLimited => '|', CellClass::OnOtherFoot => '=', CellClass::Unstable => '.' } }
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
    let urdf = include_str!("../../../../assets/saika3.urdf");
    let base: serde_json::Value = serde_json::from_str(include_str!("../../../../assets/saika3.footplan.json")).expect("json");
    let kn: Vec<f64> = std::env::var("KN").unwrap_or("0.8,0.85,0.9,0.95".into()).split(',').map(|v| v.parse().expect("f")).collect();
    let ke: Vec<f64> = std::env::var("KE").unwrap_or("1.6,1.7,1.8".into()).split(',').map(|v| v.parse().expect("f")).collect();
    for &a in &kn {
        for &b in &ke {
            let mut j = base.clone();
            j["postures"]["normal"]["knee"] = a.into();
            j["postures"]["enhanced"]["knee"] = b.into();
            let r = match Robot::from_urdf_str(urdf, Some(&j.to_string())) { Ok(r) => r, Err(e) => { println!("{a} {b}: {e}"); continue } };
            let p = match r.walking_params() { Ok(p) => p, Err(e) => { println!("{a} {b}: {e}"); continue } };
            let an = r.stepping_area(&SteppingAreaOptions::default()).expect("a").usable_area;
            let ae = r.stepping_area(&SteppingAreaOptions { posture: Posture::Enhanced, ..Default::default() }).expect("a").usable_area;
            println!("kn {a:.3} ke {b:.3}: step {:.4} gap {:.4} ratio {:.3} (an {an:.4} ae {ae:.4}) twist {:.3} ext {:.3} lat {:.3} arm_h {:.3}", p.max_step_length, p.step_over_width, ae / an, p.max_twist, p.extended_step_length, p.lateral_range, p.arm_height);
        }
    }
}
