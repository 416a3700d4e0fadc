//! Behaviour lock: the plans of the bundled scenes, a few short scenes, the guided rooms of
//! `tests/data/guided` and 40 seeded random rooms (see
//! `crates/footplan-core/examples/plan_digest.rs`) must match the committed digest line for line. A change of behaviour fails here; when it is intended, regenerate with
//! `cargo run -p footplan-core --example plan_digest -- 40 > tests/data/plan_digest.txt` and
//! say why in the commit.

#[path = "../crates/footplan-core/examples/plan_digest.rs"]
mod plan_digest;

#[test]
fn plans_match_the_committed_digest() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let lines =
        plan_digest::digest(40, &root.join("assets/scenes"), &root.join("tests/data/guided")).expect("digest runs");
    let want = std::fs::read_to_string(root.join("tests/data/plan_digest.txt")).expect("committed digest");
    let want: Vec<&str> = want.lines().collect();
    assert_eq!(lines.len(), want.len(), "number of digest lines");
    for (got, want) in lines.iter().zip(&want) {
        assert_eq!(got, want, "plan changed");
    }
    // The digest is not vacuous: it holds found plans of every planner, all valid.
    for planner in ["humanlike", "astar", "greedy"] {
        assert!(lines.iter().any(|l| l.contains(planner) && l.contains("found=true")), "{planner}");
    }
    // And plans of the human-like chain's tree and of its guided walks.
    for method in ["method=tree", "method=guided"] {
        assert!(lines.iter().any(|l| l.contains(method) && l.contains("found=true")), "{method}");
    }
    assert!(lines.iter().all(|l| l.ends_with("valid=true")));
}
