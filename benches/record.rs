//! Recording overhead per step: the 40 cm log scene (scenes/baja-log.toml, 1 ms
//! step) stepped bare, and stepped with a [`Recorder`] observing every sample at 100 Hz (the
//! default) and at 1 kHz (every step). One criterion iteration is one step (plus the
//! observe call); the world and the recorder (into memory) are rebuilt, untimed, when a run
//! ends, and the recorder's `finish` (summary section) is timed with the run it ends.
//!
//! After criterion, the same three loops are timed interleaved over whole runs, and the
//! ratios recorded / bare are printed: the figure to quote, measured in one process.
//!
//! With `HALFCAR_RECORD_RSS_S=600` (seconds of simulation) the bench instead records the log
//! scene stretched to that duration, streaming through `Simulation` into a `RecordFile` in
//! the temp directory (no `EngineRun` kept), and prints the file size: run it under
//! `/usr/bin/time -v` to see the recorder's own peak RSS on a long run
//! (`HALFCAR_RECORD_RSS_KMH` sets the speed).

use criterion::Criterion;
use halfcar::engine::Simulation;
use halfcar::record::{RecordOptions, Recorder};
use halfcar::scene::{Scene, SceneDocument};
use std::io::Cursor;
use std::time::{Duration, Instant};

fn log_scene() -> Scene {
    Scene::load(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/baja-log.toml"))
        .expect("scenes/baja-log.toml loads")
}

/// Times `iters` steps of fresh simulations, recording at `rate_hz` (None: no recorder).
/// Returns the time and the bytes recorded.
fn time_steps(scene: &Scene, iters: u64, rate_hz: Option<f64>) -> (Duration, u64) {
    let mut total = Duration::ZERO;
    let mut bytes = 0;
    let mut left = iters;
    while left > 0 {
        let mut sim = Simulation::new(scene).expect("the scene builds");
        let mut rec = rate_hz.map(|rate_hz| {
            let options = RecordOptions {
                rate_hz,
                ..RecordOptions::default()
            };
            let mut r = Recorder::new(Cursor::new(Vec::with_capacity(1 << 20)), scene, &options)
                .expect("the recorder starts");
            r.observe(sim.sample(), None);
            r
        });
        let n = (sim.steps() as u64).min(left);
        let t0 = Instant::now();
        for _ in 0..n {
            let s = sim.step().expect("the log run does not diverge");
            if let Some(r) = rec.as_mut() {
                r.observe(s, None);
            }
            std::hint::black_box(s);
        }
        if let Some(r) = rec {
            let (cursor, _) = r.finish().expect("the recording finishes");
            bytes += cursor.into_inner().len() as u64;
        }
        total += t0.elapsed();
        left -= n;
    }
    (total, bytes)
}

fn recording(c: &mut Criterion, scene: &Scene) {
    let mut group = c.benchmark_group("record_step");
    for (name, rate) in [
        ("bare", None),
        ("recorded_100hz", Some(100.0)),
        ("recorded_1khz", Some(1000.0)),
    ] {
        group.bench_function(name, |b| {
            b.iter_custom(|iters| time_steps(scene, iters, rate).0)
        });
    }
    group.finish();
}

/// Interleaved whole runs of the three variants; prints µs/step, ratios and bytes/s.
fn ratio_report(scene: &Scene) {
    const ROUNDS: usize = 10;
    let steps = scene.run().steps() as u64;
    let variants = [None, Some(100.0), Some(1000.0)];
    let mut best = [Duration::MAX; 3];
    let mut bytes = [0u64; 3];
    for _ in 0..ROUNDS {
        for (i, rate) in variants.iter().enumerate() {
            let (t, b) = time_steps(scene, steps, *rate);
            best[i] = best[i].min(t);
            bytes[i] = b;
        }
    }
    let us = |d: Duration| d.as_secs_f64() * 1e6 / steps as f64;
    let bare = us(best[0]);
    println!(
        "record overhead ({} steps of 1 ms, best of {ROUNDS} interleaved runs):",
        steps
    );
    println!("  bare            {bare:8.3} µs/step");
    for (i, name) in [(1, "recorded 100 Hz"), (2, "recorded 1 kHz ")] {
        let r = us(best[i]);
        println!(
            "  {name} {r:8.3} µs/step  ratio {:.3}  (+{:.3} µs/step)  {:.0} bytes/s of simulation",
            r / bare,
            r - bare,
            bytes[i] as f64 / scene.run().duration_s
        );
    }
}

/// A long streaming recording (see the module docs); returns the file size, bytes.
fn long_recording(duration_s: f64) -> u64 {
    let mut values = vec![("run.duration_s", duration_s)];
    if let Some(kmh) = std::env::var_os("HALFCAR_RECORD_RSS_KMH") {
        values.push((
            "run.speed_kmh",
            kmh.to_string_lossy().parse().expect("km/h"),
        ));
    }
    let scene = SceneDocument::load(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/baja-log.toml"))
        .expect("scenes/baja-log.toml loads")
        .edited(&values)
        .expect("the long recording's scene is valid");
    let target = std::env::temp_dir().join(format!("halfcar-rss-{}.mcap", std::process::id()));
    let mut rec = halfcar::record::RecordFile::create(&target, &scene, &RecordOptions::default())
        .expect("the recording starts");
    let mut sim = Simulation::new(&scene).expect("the scene builds");
    rec.observe(sim.sample(), None);
    for _ in 0..sim.steps() {
        rec.observe(sim.step().expect("the log run does not diverge"), None);
    }
    let stats = rec.commit().expect("the recording finishes");
    let bytes = std::fs::metadata(&target).map_or(0, |m| m.len());
    println!(
        "{duration_s} s at {} s steps: {} samples, {} messages, {} chunks, {bytes} bytes ({:.0} bytes/s)",
        scene.run().timestep_s,
        stats.samples,
        stats.messages,
        stats.chunks,
        bytes as f64 / duration_s
    );
    let _ = std::fs::remove_file(&target);
    bytes
}

fn main() {
    if let Some(s) = std::env::var_os("HALFCAR_RECORD_RSS_S") {
        let duration_s: f64 = s.to_string_lossy().parse().expect("seconds");
        long_recording(duration_s);
        return;
    }
    let scene = log_scene();
    let mut c = Criterion::default().configure_from_args();
    recording(&mut c, &scene);
    c.final_summary();
    ratio_report(&scene);
}
