//! One scene through both models: the engine (Rapier) beside the linear model, the metrics
//! and the verdict on where the linear model holds.
//!
//! `cargo run --release --example compare_scene [SCENE]`

use halfcar::compare::{compare, CompareOptions};
use halfcar::Scene;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "scenes/gentle-bump.toml".into());
    let scene = Scene::load(&path)?;
    let c = compare(&scene, &CompareOptions::default())?;
    let m = &c.metrics;
    println!("{}", scene.name());
    println!(
        "peak heave: engine {:+.4} m, linear {:+.4} m",
        m.engine.peak_heave_m, m.linear.peak_heave_m
    );
    println!(
        "NRMSE heave {:.2} %, pitch {:.2} %",
        100.0 * m.nrmse_heave,
        100.0 * m.nrmse_pitch
    );
    println!("linear model valid: {}", m.linear_valid);
    for reason in &m.reasons {
        println!("  - {reason}");
    }
    Ok(())
}
