//! Computing the report: the modes, criteria, comparison and frequency response of the
//! scene, and the ride-comfort run of the same car on an ISO 8608 road.

use super::tyre_load::{tyre_loads, TyreLoad};
use super::{time_criteria, Report, ReportError, ReportOptions};
use crate::comfort::{self, Comfort};
use crate::compare::compare;
use crate::criteria;
use crate::linear::frf::frf_scene;
use crate::linear::modes;
use crate::linear::response::respond;
use crate::road::random::class_letter;
use crate::scene::spec::{ObstacleSpec, RunSpec};
use crate::scene::{Scene, SceneError};

/// Timestep of the comfort run, s: W_k needs ≥ 400 Hz sampling ([`comfort::MIN_SAMPLE_RATE_HZ`]).
pub const COMFORT_TIMESTEP_S: f64 = 1e-3;
/// The start of the comfort run left out of a_w and VDV, s: the road's taper and the W_k
/// high pass's start-up (time constant ≈ 0.56 s).
pub const COMFORT_SKIP_S: f64 = 2.0;

/// The ride-comfort run on an ISO 8608 road.
#[derive(Debug, Clone)]
pub struct ComfortRun {
    /// The scene that was run (the report's car on the random road).
    pub scene: Scene,
    /// Time, s.
    pub t_s: Vec<f64>,
    /// Seat acceleration of the linear model, m/s².
    pub seat_m_s2: Vec<f64>,
    /// Its W_k-weighted version, m/s².
    pub weighted_m_s2: Vec<f64>,
    /// The measures.
    pub comfort: Comfort,
    /// Each tyre's dynamic load over the same samples as the measures, front then rear
    /// (a car with tyres; empty for the paper's rigid wheel).
    pub tyre_loads: Vec<TyreLoad>,
}

/// The comfort scene: the report's car at its speed over an ISO 8608 road that starts under
/// the front wheel and is long enough for the whole run and the rear wheel. `None` at zero
/// speed.
pub fn comfort_scene(scene: &Scene, options: &ReportOptions) -> Result<Option<Scene>, SceneError> {
    let v = scene.run.speed_m_s();
    if v <= 0.0 {
        return Ok(None);
    }
    let letter = class_letter(options.road_class_k);
    let road = ObstacleSpec {
        at_m: Some(0.0),
        length_m: Some(v * options.comfort_duration_s + scene.vehicle.wheelbase_m() + 5.0),
        class: Some(letter.to_string()),
        seed: Some(i64::try_from(options.road_seed).unwrap_or(-1)),
        ..ObstacleSpec::new("random")
    };
    let run = RunSpec {
        speed_kmh: scene.run.speed_kmh,
        duration_s: options.comfort_duration_s,
        timestep_s: COMFORT_TIMESTEP_S,
    };
    let name = format!("{} on an ISO 8608 class {letter} road", scene.name);
    scene.on_road(&name, run, vec![road]).map(Some)
}

/// Runs the comfort scene through the linear model and weights its seat acceleration.
pub fn comfort_run(
    scene: &Scene,
    options: &ReportOptions,
) -> Result<Option<ComfortRun>, ReportError> {
    let Some(s) = comfort_scene(scene, options)? else {
        return Ok(None);
    };
    let r = respond(&s)?;
    let (c, weighted) = comfort::evaluate(
        &r.seat_acceleration_m_s2,
        COMFORT_TIMESTEP_S,
        COMFORT_SKIP_S,
    )?;
    let skip = (COMFORT_SKIP_S / COMFORT_TIMESTEP_S).round() as usize;
    let tyre_loads = tyre_loads(&s.vehicle, &r, skip);
    Ok(Some(ComfortRun {
        scene: s,
        t_s: r.t_s,
        seat_m_s2: r.seat_acceleration_m_s2,
        weighted_m_s2: weighted,
        comfort: c,
        tyre_loads,
    }))
}

/// Computes everything the report shows.
pub fn build(scene: &Scene, options: &ReportOptions) -> Result<Report, ReportError> {
    let modes = modes(&scene.vehicle)?;
    let criteria = criteria::evaluate(&scene.vehicle, &modes);
    let comparison = compare(scene, &options.compare)?;
    let onset_s = comparison.engine.rear_input_start_s;
    let time_criteria = time_criteria::evaluate(scene, &comparison.linear, onset_s);
    let frf = frf_scene(scene, 0.2, 30.0, 800).ok();
    let comfort = comfort_run(scene, options)?;
    Ok(Report {
        scene: scene.clone(),
        modes,
        criteria,
        time_criteria,
        comparison,
        frf,
        comfort,
        options: *options,
    })
}
