//! Stage two of loading: a [`SceneSpec`]'s values checked and turned into a typed [`Scene`].
//!
//! Validation reads no file: a profile obstacle's CSV comes from a [`ProfileSource`], which
//! the document fills once when it is loaded.

mod bounds;
mod engine;
mod obstacle;

pub(super) use obstacle::obstacle;

use super::spec::{AxleSpec, InitialSpec, RunSpec, SceneSpec};
use super::{InitialState, Run, Scene, SceneError};
use crate::road::profile::{MeasuredProfile, ProfileError};
use crate::vehicle::{eq7_critical_damping, Axle, Vehicle};
use bounds::{check, check_opt, Bound};
use std::path::PathBuf;
use std::sync::Arc;

/// Most steps a run may take (`duration_s / timestep_s`).
pub const MAX_STEPS: u64 = 100_000_000;

/// Default wheel radius, m.
pub const DEFAULT_WHEEL_RADIUS_M: f64 = 0.29;
/// Default wheel mass, kg.
pub const DEFAULT_WHEEL_MASS_KG: f64 = 2.0;

/// Where a profile obstacle's measured profile comes from: its `file` as written, to the
/// resolved path and the profile.
pub(crate) type ProfileSource<'a> =
    dyn FnMut(&str) -> Result<(PathBuf, Arc<MeasuredProfile>), ProfileError> + 'a;

/// Checks every value of `spec` and builds the [`Scene`].
pub(crate) fn validate(
    spec: &SceneSpec,
    profiles: &mut ProfileSource,
) -> Result<Scene, SceneError> {
    let vehicle = vehicle(spec)?;
    let run = run(&spec.run)?;
    let initial = initial(spec.initial.as_ref())?;
    let obstacles = spec
        .obstacle
        .iter()
        .enumerate()
        .map(|(i, o)| obstacle(i, o, &vehicle, &run, profiles))
        .collect::<Result<Vec<_>, _>>()?;
    let engine = engine::engine(spec.engine.as_ref())?;
    Ok(Scene {
        name: spec.name.clone(),
        vehicle,
        run,
        initial,
        obstacles,
        engine,
    })
}

fn vehicle(spec: &SceneSpec) -> Result<Vehicle, SceneError> {
    let v = &spec.vehicle;
    let mass_kg = check("vehicle.mass_kg", v.mass_kg, Bound::Positive)?;
    let pitch_inertia_kg_m2 = check(
        "vehicle.pitch_inertia_kg_m2",
        v.pitch_inertia_kg_m2,
        Bound::Positive,
    )?;
    let front = axle("front", &v.front, mass_kg)?;
    let rear = axle("rear", &v.rear, mass_kg)?;
    Ok(Vehicle {
        mass_kg,
        pitch_inertia_kg_m2,
        cg_height_m: check_opt(
            "vehicle.cg_height_m",
            v.cg_height_m,
            Bound::Positive,
            front.wheel_radius_m,
        )?,
        seat_x_m: check_opt("vehicle.seat_x_m", v.seat_x_m, Bound::Any, 0.0)?,
        front,
        rear,
    })
}

pub(super) fn run(r: &RunSpec) -> Result<Run, SceneError> {
    let run = Run {
        speed_kmh: check("run.speed_kmh", r.speed_kmh, Bound::NonNegative)?,
        duration_s: check("run.duration_s", r.duration_s, Bound::Positive)?,
        timestep_s: check("run.timestep_s", r.timestep_s, Bound::Positive)?,
    };
    let steps = run.duration_s / run.timestep_s;
    if steps > MAX_STEPS as f64 {
        return Err(SceneError::TooManySteps {
            steps,
            limit: MAX_STEPS,
        });
    }
    if run.timestep_s > run.duration_s {
        return Err(SceneError::OutOfRange {
            key: "run.timestep_s".into(),
            value: run.timestep_s,
            allowed: format!("> 0 and <= run.duration_s ({} s)", run.duration_s),
        });
    }
    Ok(run)
}

fn initial(raw: Option<&InitialSpec>) -> Result<InitialState, SceneError> {
    let Some(i) = raw else {
        return Ok(InitialState::default());
    };
    let any = |key: &str, v: Option<f64>| check_opt(key, v, Bound::Any, 0.0);
    Ok(InitialState {
        heave_m: any("initial.heave_m", i.heave_m)?,
        pitch_rad: any("initial.pitch_rad", i.pitch_rad)?,
        heave_velocity_m_s: any("initial.heave_velocity_m_s", i.heave_velocity_m_s)?,
        pitch_velocity_rad_s: any("initial.pitch_velocity_rad_s", i.pitch_velocity_rad_s)?,
    })
}

fn axle(name: &'static str, a: &AxleSpec, mass_kg: f64) -> Result<Axle, SceneError> {
    let key = |k: &str| format!("vehicle.{name}.{k}");
    let stiffness_n_per_m = check(
        &key("stiffness_n_per_m"),
        a.stiffness_n_per_m,
        Bound::Positive,
    )?;
    let damping_ns_per_m = match (a.damping_ns_per_m, a.damping_ratio) {
        (Some(c), None) => check(&key("damping_ns_per_m"), c, Bound::NonNegative)?,
        (None, Some(z)) => {
            check(&key("damping_ratio"), z, Bound::NonNegative)?
                * eq7_critical_damping(stiffness_n_per_m, mass_kg)
        }
        (Some(_), Some(_)) => {
            return Err(SceneError::Damping {
                axle: name,
                found: "both are given",
            })
        }
        (None, None) => {
            return Err(SceneError::Damping {
                axle: name,
                found: "neither is given",
            })
        }
    };
    let optional =
        |k: &str, v: Option<f64>| v.map(|v| check(&key(k), v, Bound::Positive)).transpose();
    Ok(Axle {
        cg_distance_m: check(&key("cg_distance_m"), a.cg_distance_m, Bound::Positive)?,
        stiffness_n_per_m,
        damping_ns_per_m,
        wheel_radius_m: check_opt(
            &key("wheel_radius_m"),
            a.wheel_radius_m,
            Bound::Positive,
            DEFAULT_WHEEL_RADIUS_M,
        )?,
        wheel_mass_kg: check_opt(
            &key("wheel_mass_kg"),
            a.wheel_mass_kg,
            Bound::Positive,
            DEFAULT_WHEEL_MASS_KG,
        )?,
        bump_travel_m: optional("bump_travel_m", a.bump_travel_m)?,
        rebound_travel_m: optional("rebound_travel_m", a.rebound_travel_m)?,
    })
}
