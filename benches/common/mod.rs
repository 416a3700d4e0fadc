//! Helpers shared by the benches: where results go, which code and load they came from, and
//! how a section of `benches/RESULTS.md` is rewritten.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::time::Instant;

use footplan::planner::{Plan, PlanOptions, plan};
use footplan::robot::Robot;
use footplan::scene::Scene;

pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

pub fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| root().join("target"))
}

/// Which code was measured and how busy the machine was: the commit, any uncommitted library
/// files (other people edit concurrently), and the load average.
pub fn provenance() -> String {
    let git = |args: &[&str]| {
        std::process::Command::new("git")
            .arg("-C")
            .arg(root())
            .args(args)
            .output()
            .ok()
            .filter(|o| o.status.success())
            .map(|o| String::from_utf8_lossy(&o.stdout).trim_end().to_string())
    };
    let head = git(&["rev-parse", "--short", "HEAD"]).unwrap_or_else(|| "unknown".into());
    let dirty: Vec<String> = git(&["status", "--porcelain", "--", "crates/footplan-core/src", "src"])
        .unwrap_or_default()
        .lines()
        .filter_map(|l| l.get(3..).map(|p| format!("`{p}`")))
        .collect();
    let dirty =
        if dirty.is_empty() { String::new() } else { format!(" with uncommitted changes in {}", dirty.join(", ")) };
    let load = std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "unknown".into());
    format!(
        "Measured on commit `{head}`{dirty}; load average (1, 5, 15 min) when the table was written {load} (2 cores shared with other work, so times are noisy)."
    )
}

pub fn run_once(scene: &Scene, robot: &Robot, opts: &PlanOptions) -> (Plan, f64) {
    let t = Instant::now();
    let p = plan(scene, robot, opts).unwrap_or_else(|e| panic!("plan failed: {e}"));
    (p, t.elapsed().as_secs_f64() * 1e3)
}

pub fn fmt_ms(ms: f64) -> String {
    if ms < 1.0 {
        format!("{ms:.3}")
    } else if ms < 100.0 {
        format!("{ms:.2}")
    } else {
        format!("{ms:.0}")
    }
}

/// Replaces the text between `<!-- {key}:begin -->` and `<!-- {key}:end -->` in `path`
/// (appending the section when absent), leaving every other section alone.
pub fn write_section(path: &Path, key: &str, body: &str) {
    let begin = format!("<!-- {key}:begin -->");
    let end = format!("<!-- {key}:end -->");
    let old = std::fs::read_to_string(path).unwrap_or_else(|_| "# Benchmark results\n\n".to_string());
    let block = format!("{begin}\n{body}\n{end}");
    let new = match (old.find(&begin), old.find(&end)) {
        (Some(b), Some(e)) if e > b => format!("{}{}{}", &old[..b], block, &old[e + end.len()..]),
        _ => format!("{}\n\n{}\n", old.trim_end(), block),
    };
    std::fs::write(path, new).unwrap_or_else(|e| panic!("cannot write {}: {e}", path.display()));
}

/// Median wall time: runs under 50 ms are repeated `fast_runs` times, under 1 s five times,
/// slower ones once.
pub fn measure(scene: &Scene, robot: &Robot, opts: &PlanOptions, fast_runs: usize) -> (Plan, f64, usize) {
    let (first, first_ms) = run_once(scene, robot, opts);
    let runs = if first_ms < 50.0 {
        fast_runs
    } else if first_ms < 1_000.0 {
        5
    } else if first_ms < 3_000.0 {
        3
    } else {
        1
    };
    let mut times = vec![first_ms];
    let mut last = first;
    // The first run is a warm-up when there are several.
    if runs > 1 {
        times.clear();
        for _ in 0..runs {
            let (p, ms) = run_once(scene, robot, opts);
            times.push(ms);
            last = p;
        }
    }
    times.sort_by(f64::total_cmp);
    (last, times[times.len() / 2], times.len())
}
