//! Prints a seeded random room as scene JSON.
//! Usage: `cargo run --example random_room -- OBSTACLES [SEED] [DENSITY] [TRIP_M]`;
//! with TRIP_M the start and goal are a straight walk of that length across the centre.
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(20);
    let seed: u64 = args.get(2).and_then(|a| a.parse().ok()).unwrap_or(2007);
    let density: f64 = args.get(3).and_then(|a| a.parse().ok()).unwrap_or(0.5);
    let trip: Option<f64> = args.get(4).and_then(|a| a.parse().ok());
    let params = match footplan_core::robot::Robot::saika3().and_then(|r| r.walking_params()) {
        Ok(p) => p,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    };
    let mut scene = match footplan_core::scene::generate::random_room(n, seed, density, &params) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    };
    if let Some(len) = trip {
        let c = footplan_core::scene::generate::room_side(n, density) / 2.0;
        for k in 0..200 {
            let dy = if k % 2 == 0 { 0.07 * k as f64 } else { -0.07 * k as f64 };
            let mut s = scene.clone();
            s.start = footplan_core::geometry::Pose2::new(c - len / 2.0, c + dy, 0.0);
            s.goal = footplan_core::scene::Goal::new(c + len / 2.0, c + dy, None);
            if s.validate_for(&params).is_ok() {
                scene = s;
                break;
            }
        }
    }
    println!("{}", scene.to_json());
}
