//! Sweep throughput: points per second of `Sweep::run` on rayon pools of 1 and 2 threads.
//! Parallel efficiency = (points/s on 2) / (2 × points/s on 1); the target is ≥ 90 % on a
//! 2-core machine, and `alu_ceiling` measures, in the same run, what the machine it runs on
//! gives a load that touches no memory at all (docs/performance.md has both).
//!
//! The sweep is the paper's car over the 40 cm log (scenes/baja-log.toml) shortened to 1 s at
//! a 1 ms step, 64 speeds from 5 to 20.75 km/h: each point a full `compare` (engine run plus
//! two linear solves), 8 cars to a world. Criterion reports throughput in points per second (elements = points).

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use halfcar::compare::CompareOptions;
use halfcar::scene::SceneDocument;
use halfcar::sweep::{Axis, Sweep};
use rayon::prelude::*;
use std::path::Path;
use std::time::Duration;

fn sweep() -> Sweep {
    let path = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/baja-log.toml"));
    let text = std::fs::read_to_string(path)
        .expect("scenes/baja-log.toml reads")
        .replace("duration_s = 3.0", "duration_s = 1.0")
        .replace("at_m = 2.0", "at_m = 0.5");
    let axes = vec![Axis::parse("run.speed_kmh=5:20.75:0.25").expect("a valid axis")];
    let doc = SceneDocument::from_toml_str(text, path).expect("the bench scene is valid");
    Sweep::new(doc, axes).expect("every point is valid")
}

/// A rayon pool of `threads` threads.
fn pool(threads: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("the pool starts")
}

fn throughput(c: &mut Criterion) {
    let sweep = sweep();
    let options = CompareOptions::default();
    let mut group = c.benchmark_group("sweep");
    group.sample_size(10);
    group.throughput(Throughput::Elements(sweep.len() as u64));
    for threads in [1usize, 2] {
        let pool = pool(threads);
        group.bench_with_input(BenchmarkId::new("threads", threads), &threads, |b, _| {
            b.iter(|| {
                let results = pool.install(|| sweep.run(0..sweep.len(), &options, &|| {}));
                assert_eq!(results.diverged(), 0);
                std::hint::black_box(results)
            })
        });
    }
    group.finish();
}

/// The machine's own ceiling, measured in the same run: units of pure register arithmetic
/// (no memory traffic) on rayon pools of 1 and 2 threads. On the 2-vCPU machine of
/// docs/performance.md two vCPUs give a register loop 81–88 % of twice one vCPU's speed (two
/// separate processes: 83–88 %), so this, not 100 %, is what the sweep's parallel efficiency
/// is set against.
fn alu_ceiling(c: &mut Criterion) {
    const UNITS: u64 = 64;
    fn unit() -> f64 {
        let mut y = std::hint::black_box(1.0f64);
        for _ in 0..2_000_000 {
            y = y * 1.000_000_1 + 1e-9;
        }
        std::hint::black_box(y)
    }
    let mut group = c.benchmark_group("alu_ceiling");
    group.sample_size(10);
    group.throughput(Throughput::Elements(UNITS));
    for threads in [1usize, 2] {
        let pool = pool(threads);
        group.bench_with_input(BenchmarkId::new("threads", threads), &threads, |b, _| {
            b.iter(|| pool.install(|| (0..UNITS).into_par_iter().map(|_| unit()).sum::<f64>()))
        });
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3));
    targets = throughput, alu_ceiling
}
criterion_main!(benches);
