//! Plans one scene file with the parametric example robot and prints the plan JSON.
fn main() {
    let path = std::env::args().nth(1).unwrap_or_default();
    let search = std::env::args().nth(2).unwrap_or_else(|| "bnb".into());
    let scene = match footplan_core::scene::Scene::load(&path) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    };
    let opts = footplan_core::planner::PlanOptions { search: search.parse().unwrap_or_default(), ..Default::default() };
    match footplan_core::planner::plan(&scene, &footplan_core::robot::WalkingParams::example(), &opts) {
        Ok(p) => println!("{}", p.to_json()),
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    }
}
