//! Seeded mutation fuzzing on the stable toolchain.
//!
//! `footplan-fuzz [--target scene|urdf|all] [--seconds S] [--seed N] [--corpus DIR]`
//!
//! Mutates the bundled scenes and robot (or the files of `--corpus`), runs each mutant through
//! its target, and reports every finding: a panic, a broken promise (see the library), or an
//! input that runs longer than 10 s (the process then stops at once). Findings are written to
//! `fuzz/artifacts/`; the exit status is 1 when there was any.

use std::panic::{self, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use footplan_fuzz::mutate::{Rng, mutate};
use footplan_fuzz::{probe_scene, scene_json, urdf};

struct Args {
    targets: Vec<String>,
    seconds: f64,
    seed: u64,
    corpus: Option<PathBuf>,
}

fn parse_args() -> Result<Args, String> {
    let mut args = Args { targets: vec!["scene".into(), "urdf".into()], seconds: 30.0, seed: 1, corpus: None };
    let mut it = std::env::args().skip(1);
    while let Some(a) = it.next() {
        let mut value = || it.next().ok_or_else(|| format!("{a} needs a value"));
        match a.as_str() {
            "--target" => {
                args.targets = match value()?.as_str() {
                    "all" => vec!["scene".into(), "urdf".into()],
                    t @ ("scene" | "urdf") => vec![t.to_string()],
                    t => return Err(format!("--target must be scene, urdf or all, got {t:?}")),
                }
            }
            "--seconds" => args.seconds = value()?.parse().map_err(|_| "--seconds needs a number".to_string())?,
            "--seed" => args.seed = value()?.parse().map_err(|_| "--seed needs an integer".to_string())?,
            "--corpus" => args.corpus = Some(PathBuf::from(value()?)),
            "-h" | "--help" => {
                println!("footplan-fuzz [--target scene|urdf|all] [--seconds S] [--seed N] [--corpus DIR]");
                std::process::exit(0);
            }
            other => return Err(format!("unknown argument {other:?}")),
        }
    }
    Ok(args)
}

fn read_dir(dir: &Path, ext: &str) -> Vec<String> {
    let mut paths: Vec<PathBuf> =
        std::fs::read_dir(dir).map(|d| d.filter_map(|e| e.ok().map(|e| e.path())).collect()).unwrap_or_default();
    paths.retain(|p| p.extension().is_some_and(|e| e == ext));
    paths.sort();
    paths.iter().filter_map(|p| std::fs::read_to_string(p).ok()).collect()
}

fn main() {
    let args = match parse_args() {
        Ok(a) => a,
        Err(e) => {
            eprintln!("footplan-fuzz: {e}");
            std::process::exit(2);
        }
    };
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let corpus = args.corpus.clone().unwrap_or_else(|| root.join("assets"));
    let mut scenes = read_dir(&corpus.join("scenes"), "json");
    scenes.extend(read_dir(&corpus, "json").into_iter().filter(|s| s.contains("\"obstacles\"")));
    let urdfs = read_dir(&corpus, "urdf");
    let sidecars: Vec<String> =
        read_dir(&corpus, "json").into_iter().filter(|s| !s.contains("\"obstacles\"")).collect();
    let robot = match footplan_core::robot::Robot::saika3() {
        Ok(r) => r,
        Err(e) => {
            eprintln!("footplan-fuzz: {e}");
            std::process::exit(2);
        }
    };
    let probe = probe_scene();
    let artifacts = root.join("fuzz").join("artifacts");

    // A watchdog: an input that runs for more than 10 s is a hang; save it and stop.
    let current = Arc::new(Mutex::new(String::new()));
    let tick = Arc::new(AtomicU64::new(0));
    {
        let (current, tick, artifacts) = (current.clone(), tick.clone(), artifacts.clone());
        std::thread::spawn(move || {
            let mut last = (u64::MAX, Instant::now());
            loop {
                std::thread::sleep(Duration::from_millis(500));
                let t = tick.load(Ordering::Relaxed);
                if t != last.0 {
                    last = (t, Instant::now());
                } else if last.1.elapsed() > Duration::from_secs(10) {
                    let input = current.lock().map(|s| s.clone()).unwrap_or_default();
                    let _ = std::fs::create_dir_all(&artifacts);
                    let path = artifacts.join(format!("hang-{t}.txt"));
                    let _ = std::fs::write(&path, input);
                    eprintln!("footplan-fuzz: an input ran for more than 10 s; saved to {}", path.display());
                    std::process::exit(1);
                }
            }
        });
    }

    panic::set_hook(Box::new(|_| {}));
    let mut findings = 0usize;
    let per_target = args.seconds / args.targets.len() as f64;
    for target in &args.targets {
        let mut rng = Rng::new(args.seed ^ if target == "scene" { 0x5ce2e } else { 0x0bdf });
        let (seeds, others): (&[String], &[String]) = match target.as_str() {
            "scene" => (&scenes, &urdfs),
            _ => (&urdfs, &sidecars),
        };
        if seeds.is_empty() {
            eprintln!("footplan-fuzz: no seed inputs for {target} in {}", corpus.display());
            std::process::exit(2);
        }
        let started = Instant::now();
        let (mut runs, mut slowest) = (0u64, 0.0f64);
        while started.elapsed().as_secs_f64() < per_target {
            let base = &seeds[rng.below(seeds.len())];
            let other = &others[rng.below(others.len().max(1)).min(others.len().saturating_sub(1))];
            let input = if rng.one_in(20) { base.clone() } else { mutate(base, other, &mut rng) };
            let sidecar = (target == "urdf" && !sidecars.is_empty() && !rng.one_in(3)).then(|| {
                let s = &sidecars[rng.below(sidecars.len())];
                if rng.one_in(2) { mutate(s, "", &mut rng) } else { s.clone() }
            });
            if let Ok(mut c) = current.lock() {
                *c = input.clone();
            }
            let t0 = Instant::now();
            let outcome = panic::catch_unwind(AssertUnwindSafe(|| match target.as_str() {
                "scene" => scene_json(&input, &robot),
                _ => urdf(&input, sidecar.as_deref(), &probe),
            }));
            slowest = slowest.max(t0.elapsed().as_secs_f64() * 1e3);
            runs += 1;
            tick.store(runs, Ordering::Relaxed);
            let problem = match outcome {
                Ok(Ok(())) => None,
                Ok(Err(e)) => Some(e),
                Err(p) => Some(format!(
                    "panic: {}",
                    p.downcast_ref::<String>()
                        .cloned()
                        .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                        .unwrap_or_default()
                )),
            };
            if let Some(problem) = problem {
                findings += 1;
                let _ = std::fs::create_dir_all(&artifacts);
                let path = artifacts.join(format!("{target}-seed{}-run{runs}.txt", args.seed));
                let _ = std::fs::write(&path, &input);
                if let Some(s) = &sidecar {
                    let _ = std::fs::write(path.with_extension("sidecar.json"), s);
                }
                eprintln!("finding in {target} (run {runs}): {problem}; input saved to {}", path.display());
            }
        }
        println!("{target}: {runs} inputs in {per_target:.0} s (seed {}), slowest {slowest:.0} ms", args.seed);
    }
    println!("findings: {findings}");
    std::process::exit(i32::from(findings > 0));
}
