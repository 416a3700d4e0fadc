//! Plans one scene file for the bundled Saika-3-like robot and prints the plan JSON.
//! Usage: `cargo run --example plan_file -- SCENE.json [bnb|exhaustive] [MESH_LINES] [PLANNER]`;
//! `FOOTPLAN_ROBOT=URDF` plans for another robot, `FOOTPLAN_MAX_NODES=N` sets the node budget, `FOOTPLAN_CHAPTER=1` turns off pivot merging
//! and the shortcut pass (the chapter's own tree).
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let run = || -> footplan_core::Result<footplan_core::planner::Plan> {
        let scene = footplan_core::scene::Scene::load(args.get(1).map(String::as_str).unwrap_or(""))?;
        let mut opts = footplan_core::planner::PlanOptions::default();
        if let Some(s) = args.get(2) {
            opts.search = s.parse()?;
        }
        if let Some(k) = args.get(4) {
            opts.planner = k.parse()?;
        }
        if let Some(n) = args.get(3) {
            opts.mesh_lines = n.parse().unwrap_or(0);
        }
        if let Some(n) = std::env::var("FOOTPLAN_MAX_NODES").ok().and_then(|v| v.parse().ok()) {
            opts.max_nodes = Some(n);
        }
        if std::env::var_os("FOOTPLAN_CHAPTER").is_some() {
            // The chapter's own tree: no global pivot merging, no shortcut pass.
            opts.merge_pivots = false;
            opts.shortcut = false;
        }
        let robot = match std::env::var_os("FOOTPLAN_ROBOT") {
            Some(path) => footplan_core::robot::Robot::from_urdf_file(path)?,
            None => footplan_core::robot::Robot::saika3()?,
        };
        let plan = footplan_core::planner::plan(&scene, &robot, &opts)?;
        // Every plan is checked against the robot's own stepping areas before it is printed.
        let model = footplan_core::planner::RobotStepModel::new(&robot)?;
        if let Err(e) = footplan_core::planner::check_plan(&plan, &scene, &model, opts.goal_tolerance) {
            eprintln!("plan fails its invariants: {e}");
            std::process::exit(3);
        }
        Ok(plan)
    };
    match run() {
        Ok(p) => println!("{}", p.to_json()),
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    }
}
