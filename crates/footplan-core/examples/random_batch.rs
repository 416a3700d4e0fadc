//! Plans a batch of seeded random rooms and checks every plan against the robot: how many are
//! found, their total cost, tree size and time, and how many break an invariant (exit 3 if any).
//! Usage: `cargo run --release -p footplan-core --example random_batch -- [OBSTACLES] [ROOMS]
//! [DENSITY] [FIRST_SEED]`; `FOOTPLAN_ROBOT=URDF` plans for another robot.
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let arg = |i: usize, default: f64| args.get(i).and_then(|a| a.parse::<f64>().ok()).unwrap_or(default);
    let (n, rooms, density, first) = (arg(1, 20.0) as usize, arg(2, 40.0) as u64, arg(3, 0.5), arg(4, 1000.0) as u64);
    let run = || -> footplan_core::Result<usize> {
        let robot = match std::env::var_os("FOOTPLAN_ROBOT") {
            Some(path) => footplan_core::robot::Robot::from_urdf_file(path)?,
            None => footplan_core::robot::Robot::saika3()?,
        };
        let params = robot.walking_params()?;
        let model = footplan_core::planner::RobotStepModel::new(&robot)?;
        let opts = footplan_core::planner::PlanOptions::default();
        let (mut found, mut cost, mut nodes, mut ms, mut invalid) = (0, 0u64, 0usize, 0.0, 0);
        for seed in first..first + rooms {
            let scene = footplan_core::scene::generate::random_room(n, seed, density, &params)?;
            let p = footplan_core::planner::plan(&scene, &robot, &opts)?;
            if let Err(e) = footplan_core::planner::check_plan(&p, &scene, &model, opts.goal_tolerance) {
                eprintln!("seed {seed}: {e}");
                invalid += 1;
            }
            nodes += p.stats.nodes;
            ms += p.stats.planning_time_ms;
            if p.found {
                found += 1;
                cost += u64::from(p.cost);
            }
        }
        println!(
            "{rooms} rooms of {n} obstacles at {density}/m²: {found} found, total cost {cost}, {nodes} footsteps, {ms:.1} ms, {invalid} invalid"
        );
        Ok(invalid)
    };
    match run() {
        Ok(0) => {}
        Ok(_) => std::process::exit(3),
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    }
}
