//! The 2D route (issue 9): one route search on the bundled 6 m rooms (room20, fig13), on seeded
//! random 6 m rooms of 20 and 40 obstacles, and corner to corner across a 50 × 50 m room of
//! 2,000 obstacles; and the 2 cm walkable test on a 6 m room. Targets: ≤ 2 ms for a 6 m room,
//! ≤ 10 ms for the 50 m room.
//!
//! `cargo bench --bench route`

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use footplan::robot::Robot;
use footplan::route::{Route, RouteOptions, walkable};
use footplan::scene::Scene;
use footplan::scene::generate::random_room;

fn scene_file(name: &str) -> Scene {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes").join(name);
    Scene::load(&path).expect("bundled scene")
}

fn bench(c: &mut Criterion) {
    let robot = Robot::saika3().expect("robot");
    let p = robot.walking_params().expect("params");
    let opts = RouteOptions::for_params(&p);
    let rooms = [
        ("room20", scene_file("room20.json")),
        ("fig13", scene_file("fig13_room.json")),
        ("random 6 m, 20 obstacles", random_room(20, 1, 20.0 / 36.0, &p).expect("room")),
        ("random 6 m, 40 obstacles", random_room(40, 1, 40.0 / 36.0, &p).expect("room")),
        ("50 m, 2,000 obstacles", random_room(2000, 1, 0.8, &p).expect("room")),
    ];
    let mut g = c.benchmark_group("route");
    g.sample_size(20).measurement_time(Duration::from_secs(2)).warm_up_time(Duration::from_millis(500));
    for (name, scene) in &rooms {
        g.bench_function(*name, |b| b.iter(|| black_box(Route::plan(black_box(scene), &p, &opts).ok())));
    }
    g.bench_function("walkable, random 6 m, 40 obstacles", |b| {
        b.iter(|| black_box(walkable(black_box(&rooms[3].1), &p).ok()))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
