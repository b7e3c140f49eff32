//! The steady spring offset of a rolling car on a flat road, against speed, solver
//! iterations and the spin correction (`docs/performance.md`, "The 1-iteration spring
//! offset: cause and fix").
//!
//! `cargo run --release --example spring_offset [ENGINE_LINE ...]`
//!
//! Each row runs a shipped car (`scenes/baja-paper.toml`, `scenes/baja-4dof.toml`) for 2 s
//! on a flat road with the rig drive, and prints the mean suspension deflection of the last
//! 0.5 s, front / rear, in mm, positive compressed (0 is the static equilibrium). Extra
//! arguments are added to `[engine]` (for example `stabilization_iterations=0`).

use halfcar::engine;
use halfcar::Scene;
use std::path::Path;

const SPEEDS_KMH: [f64; 4] = [0.0, 20.0, 50.0, 100.0];
const DURATION_S: f64 = 2.0;
const TAIL_S: f64 = 0.5;

/// The car of a shipped scene (everything before its `[run]` table).
fn car_text(path: &str) -> Result<String, Box<dyn std::error::Error>> {
    let text = std::fs::read_to_string(path)?;
    let cut = text.find("\n[run]").ok_or("the scene has no [run] table")?;
    Ok(text[..cut].to_string())
}

/// Mean front and rear deflection over the run's last `TAIL_S`, mm.
fn offsets_mm(scene: &Scene) -> Result<[f64; 2], engine::EngineError> {
    let run = engine::run(scene)?;
    let n = run.t_s.len();
    let tail = (TAIL_S / scene.run().timestep_s).round() as usize;
    Ok([0, 1].map(|i| {
        let d = &run.wheels[i].deflection_m[n - tail..];
        1e3 * d.iter().sum::<f64>() / tail as f64
    }))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let extra: Vec<String> = std::env::args().skip(1).collect();
    println!("Mean suspension deflection over the last {TAIL_S} s of {DURATION_S} s on a flat road, front / rear, mm");
    println!();
    print!("| car | solver_iterations | spin_correction |");
    for v in SPEEDS_KMH {
        print!(" {v} km/h |");
    }
    println!();
    println!("|---|---|---|{}", "---|".repeat(SPEEDS_KMH.len()));
    for (car, path) in [
        ("2-DOF", "scenes/baja-paper.toml"),
        ("4-DOF", "scenes/baja-4dof.toml"),
    ] {
        let vehicle = car_text(path)?;
        // A car with tyres takes one iteration only (`docs/models.md`).
        let counts: &[usize] = if car == "4-DOF" { &[1] } else { &[1, 4] };
        for &iterations in counts {
            for correction in [false, true] {
                let mut row = format!("| {car} | {iterations} | {correction} |");
                for v in SPEEDS_KMH {
                    let text = format!(
                        "{vehicle}\n[run]\nspeed_kmh = {v}\nduration_s = {DURATION_S}\n\
                         timestep_s = 0.001\n[engine]\nsolver_iterations = {iterations}\n\
                         spin_correction = {correction}\n{}\n",
                        extra.join("\n")
                    );
                    let scene = Scene::from_toml_str(&text, Path::new(path))?;
                    let [f, r] = offsets_mm(&scene)?;
                    row += &format!(" {f:+.3} / {r:+.3} |");
                }
                println!("{row}");
            }
        }
    }
    Ok(())
}
