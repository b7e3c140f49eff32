//! Records an engine run to MCAP for Foxglove, streaming: the 40 cm log at 20 km/h.
//!
//! `cargo run --release --example record_run [OUT.mcap]` (default: `log.mcap` in the
//! system's temporary directory)

use halfcar::engine;
use halfcar::record::{RecordFile, RecordOptions};
use halfcar::scene::SceneDocument;
use std::path::PathBuf;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| std::env::temp_dir().join("log.mcap"));
    let doc = SceneDocument::load("scenes/baja-log.toml")?;
    let options = RecordOptions {
        scene_text: Some(doc.text().to_string()),
        ..RecordOptions::default()
    };
    let mut rec = RecordFile::create(&out, doc.scene(), &options)?;
    // Dropped on an error, the recording leaves nothing at `out`.
    let run = engine::run_observed(doc.scene(), &mut |s| rec.observe(s, None))?;
    let stats = rec.commit()?;
    println!(
        "{}: {} samples, {} messages in {} chunks; peak heave {:.3} m",
        out.display(),
        stats.samples,
        stats.messages,
        stats.chunks,
        run.peak_heave_m()
    );
    Ok(())
}
