//! A parameter sweep from a program: the gentle bump at four speeds, each point a full
//! comparison, run on all cores.
//!
//! `cargo run --release --example sweep_from_code`

use halfcar::compare::CompareOptions;
use halfcar::scene::SceneDocument;
use halfcar::sweep::{Axis, Sweep};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let doc = SceneDocument::load("scenes/gentle-bump.toml")?;
    let axes = vec![Axis::parse("run.speed_kmh=5,10,15,20")?];
    let sweep = Sweep::new(doc, axes)?;
    let results = sweep.run(0..sweep.len(), &CompareOptions::default(), &|| {});
    println!("speed_kmh  nrmse_pitch_%  max_lift_off_gap_mm  linear_valid");
    for row in &results.rows {
        let metric = |name| row.metric(name).unwrap_or(f64::NAN);
        println!(
            "{:>9}  {:>13.3}  {:>19.2}  {}",
            row.values[0],
            100.0 * metric("nrmse_pitch"),
            1000.0 * metric("max_lift_off_gap_m"),
            metric("linear_valid") == 1.0
        );
    }
    Ok(())
}
