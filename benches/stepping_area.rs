//! Both 41×41 stepping-area rasters of the bundled model (normal and enhanced posture).

use criterion::{Criterion, criterion_group, criterion_main};
use footplan::robot::{Posture, Robot, SteppingAreaOptions};
use std::hint::black_box;

fn rasters(c: &mut Criterion) {
    let robot = match Robot::saika3() {
        Ok(r) => r,
        Err(e) => panic!("bundled model must load: {e}"),
    };
    let normal = SteppingAreaOptions::default();
    let enhanced = SteppingAreaOptions { posture: Posture::Enhanced, ..Default::default() };
    c.bench_function("stepping_area normal 41x41", |b| b.iter(|| robot.stepping_area(black_box(&normal))));
    c.bench_function("stepping_area enhanced 41x41", |b| b.iter(|| robot.stepping_area(black_box(&enhanced))));
    c.bench_function("stepping_area both 41x41", |b| {
        b.iter(|| (robot.stepping_area(black_box(&normal)), robot.stepping_area(black_box(&enhanced))))
    });
    c.bench_function("load saika3 (incl. walking params)", |b| b.iter(Robot::saika3));
}

criterion_group!(benches, rasters);
criterion_main!(benches);
