//! The walking pipeline on room20's plan at 100 Hz: timing + swings + preview-control CoM
//! pattern with its checks (`WalkPattern::generate`), the preview gains alone, and the
//! whole-body legs. Target (issue 11): the pattern in ≤ 5 ms.
//!
//! `cargo bench --bench walking`

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use footplan::planner::{PlanOptions, plan};
use footplan::robot::Robot;
use footplan::scene::Scene;
use footplan::walking::{PreviewController, WalkOptions, WalkPattern, WholeBody};

fn bench(c: &mut Criterion) {
    let robot = Robot::saika3().expect("bundled robot");
    let scene = Scene::load(concat!(env!("CARGO_MANIFEST_DIR"), "/assets/scenes/room20.json")).expect("room20");
    let p = plan(&scene, &robot, &PlanOptions::default()).expect("plans");
    let opts = WalkOptions::for_robot(&robot).expect("options");
    let mut g = c.benchmark_group("walking");
    g.bench_function("room20 pattern 100 Hz", |b| {
        b.iter(|| WalkPattern::generate(black_box(&p), &scene, &opts).expect("pattern"))
    });
    g.bench_function("preview gains", |b| b.iter(|| PreviewController::new(black_box(&opts.preview)).expect("gains")));
    let walk = WalkPattern::generate(&p, &scene, &opts).expect("pattern");
    let wb = WholeBody::new(&robot).expect("legs");
    g.sample_size(10);
    g.bench_function("room20 whole-body 100 Hz", |b| b.iter(|| wb.solve(black_box(&walk)).expect("legs")));
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
