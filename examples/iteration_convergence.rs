//! How far a scene's engine run is from the engine's own converged answer, by solver
//! iterations, with and without the spin correction (`docs/performance.md`, "The
//! 1-iteration spring offset: cause and fix").
//!
//! `cargo run --release --example iteration_convergence [SCENE ...]`
//!
//! The reference is the same scene at 32 solver iterations with the spin correction; each
//! row prints the NRMSE of heave / pitch against it (RMS difference over the reference's
//! range), in %. Scenes default to the gentle bump and the log at 5 km/h.

use halfcar::engine;
use halfcar::series::nrmse;
use halfcar::Scene;
use std::path::Path;

const ITERATIONS: [usize; 5] = [1, 2, 4, 8, 16];
const REFERENCE_ITERATIONS: usize = 32;

/// The scene at `path` with `engine` lines added to its `[engine]` table.
fn with_engine(path: &str, engine: &str) -> Result<Scene, Box<dyn std::error::Error>> {
    let text = std::fs::read_to_string(path)?;
    let text = match text.find("\n[engine]\n") {
        Some(at) => format!("{}\n[engine]\n{engine}\n{}", &text[..at], &text[at + 10..]),
        None => format!("{text}\n[engine]\n{engine}\n"),
    };
    Ok(Scene::from_toml_str(&text, Path::new(path))?)
}

/// Heave and pitch of the scene's engine run.
fn run(path: &str, engine: &str) -> Result<(Vec<f64>, Vec<f64>), Box<dyn std::error::Error>> {
    let r = engine::run(&with_engine(path, engine)?)?;
    Ok((r.heave_m, r.pitch_rad))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut scenes: Vec<String> = std::env::args().skip(1).collect();
    if scenes.is_empty() {
        scenes = vec![
            "scenes/gentle-bump.toml".into(),
            "scenes/log-5kmh.toml".into(),
        ];
    }
    print!("| scene | spin_correction |");
    for n in ITERATIONS {
        print!(" {n} |");
    }
    println!();
    println!("|---|---|{}", "---|".repeat(ITERATIONS.len()));
    for path in &scenes {
        let reference = run(path, &format!("solver_iterations = {REFERENCE_ITERATIONS}"))?;
        for correction in [false, true] {
            let mut row = format!("| {path} | {correction} |");
            for n in ITERATIONS {
                let engine = format!("solver_iterations = {n}\nspin_correction = {correction}");
                let (heave, pitch) = run(path, &engine)?;
                row += &format!(
                    " {:.3} / {:.3} |",
                    100.0 * nrmse(&heave, &reference.0),
                    100.0 * nrmse(&pitch, &reference.1)
                );
            }
            println!("{row}");
        }
    }
    Ok(())
}
