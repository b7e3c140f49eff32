//! Cost of the exact linear time response on the paper's pulse scene
//! (scenes/baja-paper.toml: A = 0.4 m, ω = 87.26 rad/s, start 0.5 s, rear lag 0.28 s), 4 s at
//! 1 ms = 4000 steps. Compare with benches/peers/scipy_lsim.py (scipy.signal.lsim on the same
//! 4000-step problem) run in the same session.
//!
//! - `simulate`: the solve that `solve_us` reports: discretization (8×8 matrix exponential)
//!   plus the 4000-step recurrence plus every output column, from given wheel inputs (as lsim
//!   is given U);
//! - `simulate_into_reused`: the same into a response whose memory is reused (no
//!   allocation or page faults: the cost of repeated solves in a sweep);
//! - `discretize`: the matrix exponential alone;
//! - `recurrence_only`: the 4000 steps z_{k+1} = Φz_k + G₀u_k + G₁u_{k+1} with nalgebra
//!   types and no outputs (the arithmetic floor of the method);
//! - `road_inputs`: building the pulse inputs (not part of the solve);
//! - `respond`: both.
//! - `respond_streamed_summary`: what `halfcar linear --json` runs and its `solve_us` times
//!   (with the road inputs, which it reports apart as `inputs_us`): the stepper and the running
//!   summary, no column kept.

use criterion::{criterion_group, criterion_main, Criterion};
use halfcar::linear::response::{
    respond, road_inputs, simulate, simulate_into, Discretization, LinearResponse,
};
use halfcar::linear::stream::respond_streamed;
use halfcar::Scene;
use nalgebra::{Vector2, Vector4};
use std::hint::black_box;

fn paper() -> Scene {
    Scene::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenes/baja-paper.toml"
    ))
    .expect("scenes/baja-paper.toml loads")
}

fn bench(c: &mut Criterion) {
    let scene = paper();
    assert_eq!(scene.run().steps(), 4000);
    let inputs = road_inputs(&scene).expect("the paper scene has a road");
    let mut g = c.benchmark_group("linear_paper_pulse_4000_steps");
    g.bench_function("simulate", |b| {
        b.iter(|| {
            simulate(
                black_box(scene.vehicle()),
                black_box(&inputs),
                scene.initial(),
                scene.run().timestep_s,
            )
            .expect("valid inputs")
        })
    });
    g.bench_function("discretize", |b| {
        b.iter(|| Discretization::new(black_box(scene.vehicle()), black_box(0.001)))
    });
    let mut reused = LinearResponse::default();
    g.bench_function("simulate_into_reused", |b| {
        b.iter(|| {
            simulate_into(
                black_box(scene.vehicle()),
                black_box(&inputs),
                scene.initial(),
                scene.run().timestep_s,
                &mut reused,
            )
            .expect("valid inputs")
        })
    });
    let d = Discretization::new(scene.vehicle(), scene.run().timestep_s)
        .expect("the paper car discretizes");
    g.bench_function("recurrence_only", |b| {
        b.iter(|| {
            let (uf, ur) = (black_box(&inputs.front_m), black_box(&inputs.rear_m));
            let mut z = Vector4::zeros();
            let mut u = Vector2::new(uf[0], ur[0]);
            let mut acc = 0.0;
            for k in 1..uf.len() {
                let next = Vector2::new(uf[k], ur[k]);
                z = d.phi * z + d.g0 * u + d.g1 * next;
                u = next;
                acc += z[0];
            }
            acc
        })
    });
    g.bench_function("road_inputs", |b| b.iter(|| road_inputs(black_box(&scene))));
    g.bench_function("respond", |b| b.iter(|| respond(black_box(&scene))));
    g.bench_function("respond_streamed_summary", |b| {
        b.iter(|| respond_streamed(black_box(&scene), false, &mut |_| {}).expect("responds"))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
