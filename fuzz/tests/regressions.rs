//! Replays every input in `fuzz/regressions/` through its target: each once broke a promise.
//! File names say the target: `scene-*.json` or `urdf-*.urdf`.

use std::path::Path;

#[test]
fn every_saved_finding_now_keeps_its_promise() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("regressions");
    let robot = footplan_core::robot::Robot::saika3().expect("bundled robot");
    let probe = footplan_fuzz::probe_scene();
    let mut entries: Vec<_> = std::fs::read_dir(&dir).expect("regressions dir").filter_map(|e| e.ok()).collect();
    entries.sort_by_key(|e| e.path());
    assert!(!entries.is_empty());
    let mut failures = Vec::new();
    for e in entries {
        let path = e.path();
        let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        let text = std::fs::read_to_string(&path).expect("readable");
        let result = if name.starts_with("scene-") {
            footplan_fuzz::scene_json(&text, &robot)
        } else if name.starts_with("urdf-") {
            footplan_fuzz::urdf(&text, None, &probe)
        } else {
            continue;
        };
        if let Err(problem) = result {
            failures.push(format!("{name}: {problem}"));
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}
