//! Engine versus linear model on one scene: alignment, metrics, lift-off and the validity
//! verdict.
//!
//! Both models are measured from static equilibrium and sampled at the same times
//! t_k = k·dt. Two linear predictions are made:
//!
//! - **envelope**: the linear model driven by the geometric envelope of the road, the rise of
//!   a rigid wheel's centre rolling over it ([`crate::linear::response::road_inputs`]) — what a
//!   designer would do by hand;
//! - **measured**: the linear model driven by the wheel-centre paths the engine actually
//!   produced. It sees the same spring inputs as the engine's chassis, so what remains
//!   between it and the engine is chassis-dynamics error (large angles, the geometry of the
//!   suspension axes); the envelope prediction adds the contact effects on top (lift-off,
//!   contact softness, the tyre not following the road).
//!
//! ## The verdict
//!
//! `linear_valid` is true when no wheel leaves the ground, the NRMSE of heave and of pitch of
//! the envelope prediction are both at most [`CompareOptions::nrmse_threshold`] (default 5 %),
//! and the largest pitch stays within [`CompareOptions::max_pitch_rad`] (default 10°, where
//! sin θ ≈ θ errs by 0.5 % and cos θ ≈ 1 by 1.5 %). Each failed condition gives a reason in
//! words.

mod figure;
mod metrics;

pub use figure::{linear_input_name, CompareFigure};
pub use metrics::{
    CompareOptions, LiftOffJson, Metrics, ModelSummary, NRMSE_MIN_HEAVE_RANGE_M,
    NRMSE_MIN_PITCH_RANGE_RAD,
};

use crate::engine::{self, EngineError, EngineRun};
use crate::linear::response::{road_inputs, simulate, LinearResponse, ResponseError, WheelInputs};
use crate::output::Table;
use crate::scene::Scene;
use crate::series::active_intervals;
use crate::vehicle::AxleId;

/// A comparison could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CompareError {
    /// The engine run failed (it diverged).
    #[error(transparent)]
    Engine(#[from] EngineError),
    /// The linear model could not be solved.
    #[error(transparent)]
    Linear(#[from] ResponseError),
}

/// Both models on one scene, aligned sample by sample.
#[derive(Debug, Clone)]
pub struct Comparison {
    /// The engine run.
    pub engine: EngineRun,
    /// Wheel-centre inputs of the envelope prediction.
    pub envelope_inputs: WheelInputs,
    /// The linear model driven by the road's envelope.
    pub linear: LinearResponse,
    /// The linear model driven by the engine's measured wheel-centre paths.
    pub linear_measured: LinearResponse,
    /// Metrics and verdict.
    pub metrics: Metrics,
}

/// Runs both models on `scene` and compares them.
///
/// ```
/// use halfcar::compare::{compare, CompareOptions};
///
/// // The 40 cm log at 20 km/h throws the car: the linear model is far outside its validity.
/// let scene = halfcar::Scene::load("scenes/baja-log.toml")?;
/// let c = compare(&scene, &CompareOptions::default())?;
/// assert!(!c.metrics.linear_valid);
/// assert!(c.metrics.lift_off.iter().any(|l| l.wheel == "front"));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn compare(scene: &Scene, options: &CompareOptions) -> Result<Comparison, CompareError> {
    let engine = engine::run(scene)?;
    compare_run(scene, engine, options)
}

/// Compares a finished engine run of `scene` with the linear model (for callers that ran
/// the engine themselves, such as a recording observer).
pub fn compare_run(
    scene: &Scene,
    engine: EngineRun,
    options: &CompareOptions,
) -> Result<Comparison, CompareError> {
    let dt = scene.run.timestep_s;
    let envelope_inputs = road_inputs(scene)?;
    let linear = simulate(&scene.vehicle, &envelope_inputs, &scene.initial, dt)?;
    let measured = WheelInputs::from_heights(
        dt,
        engine.wheel(AxleId::Front).rise_m.clone(),
        engine.wheel(AxleId::Rear).rise_m.clone(),
    );
    let linear_measured = simulate(&scene.vehicle, &measured, &scene.initial, dt)?;
    let from_s = engine.rear_input_start_s;
    let metrics = metrics::metrics(
        from_s,
        &scene.vehicle,
        &engine,
        &linear,
        &linear_measured,
        options,
    );
    Ok(Comparison {
        engine,
        envelope_inputs,
        linear,
        linear_measured,
        metrics,
    })
}

impl Comparison {
    /// When each wheel is over an obstacle (its envelope input is non-zero), s.
    pub fn obstacle_contacts(&self) -> [Vec<(f64, f64)>; 2] {
        let i = &self.envelope_inputs;
        [
            active_intervals(&i.t_s, &i.front_m, 1e-9),
            active_intervals(&i.t_s, &i.rear_m, 1e-9),
        ]
    }

    /// The aligned series as a table (units in the names), for CSV.
    pub fn to_table(&self) -> Table {
        let e = &self.engine;
        let mut t = Table::default();
        t.push("t_s", e.t_s.clone());
        t.push("engine_heave_m", e.heave_m.clone());
        t.push("linear_heave_m", self.linear.heave_m.clone());
        t.push(
            "linear_measured_heave_m",
            self.linear_measured.heave_m.clone(),
        );
        t.push("engine_pitch_rad", e.pitch_rad.clone());
        t.push("linear_pitch_rad", self.linear.pitch_rad.clone());
        t.push(
            "linear_measured_pitch_rad",
            self.linear_measured.pitch_rad.clone(),
        );
        t.push("front_envelope_m", self.envelope_inputs.front_m.clone());
        t.push("rear_envelope_m", self.envelope_inputs.rear_m.clone());
        for axle in AxleId::BOTH {
            let w = e.wheel(axle);
            t.push(format!("{}_rise_m", axle.name()), w.rise_m.clone());
            t.push(format!("{}_contact", axle.name()), w.contact.clone());
        }
        t
    }
}
