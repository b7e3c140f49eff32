//! A scene's time response made a block at a time, keeping only its summary: memory does not
//! grow with the run.

use super::inputs::RoadSampler;
use super::response::{LinearResponse, ResponseError};
use super::stepper::LinearStepper;
use super::summary::ResponseSummary;
use crate::scene::Scene;

/// What [`respond_streamed`] keeps of a response: its summary and the cost of making it.
#[derive(Debug, Clone)]
pub struct StreamedResponse {
    /// Peaks, settling, tyre extremes and warnings.
    pub summary: ResponseSummary,
    /// Steps (samples − 1).
    pub steps: usize,
    /// Wall time of the road inputs, µs.
    pub inputs_us: f64,
    /// Wall time of the stepping and its summary, µs.
    pub solve_us: f64,
}

/// Samples per block of [`respond_streamed`].
pub const BLOCK_SAMPLES: usize = 4096;

/// The time response of a scene ([`super::response::respond`]) made a block of [`BLOCK_SAMPLES`] at a time and
/// handed to `on_block` (when `blocks`), keeping only its summary: memory does not grow with
/// the run. Without `blocks` no column is filled at all.
pub fn respond_streamed(
    scene: &Scene,
    blocks: bool,
    on_block: &mut impl FnMut(&LinearResponse),
) -> Result<StreamedResponse, ResponseError> {
    let t0 = std::time::Instant::now();
    let road = RoadSampler::new(scene)?;
    let mut inputs_s = t0.elapsed().as_secs_f64();
    let mut solve_s = 0.0;
    let mut stepper = LinearStepper::new(&scene.vehicle, scene.run.timestep_s, &scene.initial)?;
    let tyres = stepper.has_tyres();
    let mut summary = ResponseSummary::new(&scene.vehicle);
    let n = scene.run.steps() + 1;
    let mut u = Vec::with_capacity(BLOCK_SAMPLES.min(n));
    let mut block = LinearResponse::default();
    for start in (0..n).step_by(BLOCK_SAMPLES) {
        let t = std::time::Instant::now();
        u.clear();
        u.extend((start..n.min(start + BLOCK_SAMPLES)).map(|k| road.at(k)));
        let t_solve = std::time::Instant::now();
        inputs_s += (t_solve - t).as_secs_f64();
        block.clear();
        for u in &u {
            let s = stepper.step(u);
            summary.push(&s);
            if blocks {
                block.push(&s, tyres);
            }
        }
        solve_s += t_solve.elapsed().as_secs_f64();
        if blocks {
            on_block(&block);
        }
    }
    Ok(StreamedResponse {
        summary,
        steps: n - 1,
        inputs_us: inputs_s * 1e6,
        solve_us: solve_s * 1e6,
    })
}
