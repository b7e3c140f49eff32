//! `[[obstacle]]` entries checked into [`Obstacle`]s: one function per kind.

use super::bounds::{check, limits, Bound};
use super::ProfileSource;
use crate::road::profile::MeasuredProfile;
use crate::road::random::{grid_intervals, CLASSES, MAX_DX_M, MAX_SAMPLES};
use crate::scene::obstacle::OBSTACLE_KEYS;
use crate::scene::spec::ObstacleSpec;
use crate::scene::{Obstacle, Run, SceneError};
use crate::suggest::nearest;
use crate::vehicle::Vehicle;

/// One entry being checked: its index, its kind and the keys that kind takes.
struct Entry<'a> {
    index: usize,
    o: &'a ObstacleSpec,
    kind: &'static str,
    allowed: String,
}

impl Entry<'_> {
    fn key(&self, key: &str) -> String {
        format!("obstacle.{}.{key}", self.index)
    }

    fn missing(&self, key: &'static str) -> SceneError {
        SceneError::MissingObstacleKey {
            index: self.index,
            kind: self.kind,
            key,
            allowed: self.allowed.clone(),
        }
    }

    /// A key the kind requires, checked against `bound`.
    fn need(&self, key: &'static str, value: Option<f64>, bound: Bound) -> Result<f64, SceneError> {
        let value = value.ok_or_else(|| self.missing(key))?;
        check(&self.key(key), value, bound)
    }

    fn at(&self) -> Result<f64, SceneError> {
        self.need("at_m", self.o.at_m, limits::ROAD_POSITION_M)
    }
}

/// The keys of an obstacle entry that are set, by name.
fn present_keys(o: &ObstacleSpec) -> Vec<&'static str> {
    [
        ("at_m", o.at_m.is_some()),
        ("diameter_m", o.diameter_m.is_some()),
        ("height_m", o.height_m.is_some()),
        ("length_m", o.length_m.is_some()),
        ("depth_m", o.depth_m.is_some()),
        ("amplitude_m", o.amplitude_m.is_some()),
        ("wavelength_m", o.wavelength_m.is_some()),
        ("count", o.count.is_some()),
        ("omega_rad_s", o.omega_rad_s.is_some()),
        ("start_s", o.start_s.is_some()),
        ("rear_lag_s", o.rear_lag_s.is_some()),
        ("class", o.class.is_some()),
        ("seed", o.seed.is_some()),
        ("file", o.file.is_some()),
    ]
    .into_iter()
    .filter_map(|(name, set)| set.then_some(name))
    .collect()
}

/// Checks entry `index` of the scene's obstacles.
pub(crate) fn obstacle(
    index: usize,
    o: &ObstacleSpec,
    vehicle: &Vehicle,
    run: &Run,
    profiles: &mut ProfileSource,
) -> Result<Obstacle, SceneError> {
    let Some(&(kind, allowed)) = OBSTACLE_KEYS.iter().find(|(k, _)| *k == o.kind) else {
        let kinds: Vec<&str> = OBSTACLE_KEYS.iter().map(|(k, _)| *k).collect();
        return Err(SceneError::UnknownObstacleKind {
            index,
            kind: o.kind.clone(),
            suggestion: nearest(&o.kind, kinds.iter().copied())
                .map(|s| format!(" (did you mean \"{s}\"?)"))
                .unwrap_or_default(),
            allowed: kinds.join(", "),
        });
    };
    let e = Entry {
        index,
        o,
        kind,
        allowed: allowed.join(", "),
    };
    if let Some(key) = present_keys(o).into_iter().find(|k| !allowed.contains(k)) {
        return Err(SceneError::ForeignObstacleKey {
            index,
            kind,
            key,
            allowed: e.allowed,
        });
    }
    match kind {
        "log" => log(&e),
        "bump" => bump(&e),
        "step" => step(&e),
        "pothole" => pothole(&e),
        "ramp" => ramp(&e),
        "washboard" => washboard(&e),
        "pulse" => pulse(&e, vehicle, run),
        "random" => random(&e),
        "profile" => profile(&e, profiles),
        _ => unreachable!("kind comes from OBSTACLE_KEYS"),
    }
}

fn log(e: &Entry) -> Result<Obstacle, SceneError> {
    Ok(Obstacle::Log {
        at_m: e.at()?,
        diameter_m: e.need("diameter_m", e.o.diameter_m, limits::ROAD_HEIGHT_M)?,
    })
}

fn bump(e: &Entry) -> Result<Obstacle, SceneError> {
    Ok(Obstacle::Bump {
        at_m: e.at()?,
        height_m: e.need("height_m", e.o.height_m, limits::ROAD_HEIGHT_M)?,
        length_m: e.need("length_m", e.o.length_m, limits::ROAD_LENGTH_M)?,
    })
}

fn step(e: &Entry) -> Result<Obstacle, SceneError> {
    Ok(Obstacle::Step {
        at_m: e.at()?,
        height_m: e.need("height_m", e.o.height_m, limits::ROAD_STEP_M)?,
    })
}

fn pothole(e: &Entry) -> Result<Obstacle, SceneError> {
    Ok(Obstacle::Pothole {
        at_m: e.at()?,
        depth_m: e.need("depth_m", e.o.depth_m, limits::ROAD_HEIGHT_M)?,
        length_m: e.need("length_m", e.o.length_m, limits::ROAD_LENGTH_M)?,
    })
}

fn ramp(e: &Entry) -> Result<Obstacle, SceneError> {
    Ok(Obstacle::Ramp {
        at_m: e.at()?,
        height_m: e.need("height_m", e.o.height_m, limits::ROAD_HEIGHT_M)?,
        length_m: e.need("length_m", e.o.length_m, limits::ROAD_LENGTH_M)?,
    })
}

fn washboard(e: &Entry) -> Result<Obstacle, SceneError> {
    let count = e.o.count.ok_or_else(|| e.missing("count"))?;
    if !(1..=100_000).contains(&count) {
        return Err(SceneError::OutOfRange {
            key: e.key("count"),
            value: count as f64,
            allowed: "an integer from 1 to 100000".into(),
        });
    }
    Ok(Obstacle::Washboard {
        at_m: e.at()?,
        amplitude_m: e.need("amplitude_m", e.o.amplitude_m, limits::ROAD_HEIGHT_M)?,
        wavelength_m: e.need("wavelength_m", e.o.wavelength_m, limits::ROAD_LENGTH_M)?,
        count: count as u32,
    })
}

/// A pulse's rear lag defaults to wheelbase / speed, which needs a speed.
fn pulse(e: &Entry, vehicle: &Vehicle, run: &Run) -> Result<Obstacle, SceneError> {
    let rear_lag_s = match e.o.rear_lag_s {
        Some(v) => check(&e.key("rear_lag_s"), v, limits::TIME_FROM_0_S)?,
        None if run.speed_kmh > 0.0 => vehicle.wheelbase_m() / run.speed_m_s(),
        None => {
            return Err(SceneError::OutOfRange {
                key: "run.speed_kmh".into(),
                value: run.speed_kmh,
                allowed: format!(
                    "> 0 for obstacle.{} (pulse) without `rear_lag_s`, whose default is wheelbase / speed",
                    e.index
                ),
            })
        }
    };
    Ok(Obstacle::Pulse {
        amplitude_m: e.need("amplitude_m", e.o.amplitude_m, limits::ROAD_AMPLITUDE_M)?,
        omega_rad_s: e.need("omega_rad_s", e.o.omega_rad_s, limits::OMEGA_RAD_S)?,
        start_s: e.need("start_s", e.o.start_s, limits::TIME_FROM_0_S)?,
        rear_lag_s,
    })
}

fn random(e: &Entry) -> Result<Obstacle, SceneError> {
    let length_m = e.need("length_m", e.o.length_m, limits::ROAD_LENGTH_M)?;
    if grid_intervals(length_m) >= MAX_SAMPLES && length_m / MAX_SAMPLES as f64 > MAX_DX_M {
        return Err(SceneError::OutOfRange {
            key: e.key("length_m"),
            value: length_m,
            allowed: format!("> 0 and <= {} m", MAX_SAMPLES as f64 * MAX_DX_M),
        });
    }
    let class = e.o.class.as_deref().ok_or_else(|| e.missing("class"))?;
    let class_k = CLASSES
        .iter()
        .position(|c| class.len() == 1 && class.starts_with(*c))
        .ok_or_else(|| SceneError::BadChoice {
            key: e.key("class"),
            value: class.to_string(),
            allowed: CLASSES
                .iter()
                .map(|c| format!("\"{c}\""))
                .collect::<Vec<_>>()
                .join(", "),
        })? as u8
        + 1;
    let seed = match e.o.seed {
        None => 0,
        Some(s) if s >= 0 => s as u64,
        Some(s) => {
            return Err(SceneError::OutOfRange {
                key: e.key("seed"),
                value: s as f64,
                allowed: "an integer >= 0".into(),
            })
        }
    };
    Ok(Obstacle::Random {
        at_m: e.at()?,
        length_m,
        class_k,
        seed,
    })
}

/// A measured profile's rows within the plausible road: its span and its heights.
fn plausible_profile(e: &Entry, name: &str, p: &MeasuredProfile) -> Result<(), SceneError> {
    let key = |what: &str| format!("obstacle.{}.file ({name}: {what})", e.index);
    check(&key("span of x_m"), p.span_m(), limits::ROAD_LENGTH_M)?;
    for &x in &p.x_m {
        check(&key("x_m"), x, limits::PROFILE_X_M)?;
    }
    for &h in &p.height_m {
        check(&key("height_m"), h, limits::ROAD_AMPLITUDE_M)?;
    }
    Ok(())
}

/// A measured profile: its file comes from `profiles` (read once per document).
fn profile(e: &Entry, profiles: &mut ProfileSource) -> Result<Obstacle, SceneError> {
    let name = e.o.file.as_deref().ok_or_else(|| e.missing("file"))?;
    let (file, profile) = profiles(name).map_err(|error| SceneError::Profile {
        index: e.index,
        file: name.to_string(),
        error,
    })?;
    let at_m = match e.o.at_m {
        Some(v) => check(&e.key("at_m"), v, limits::ROAD_POSITION_M)?,
        None => {
            let key = format!(
                "obstacle.{}.at_m (default: the first x_m of {name})",
                e.index
            );
            check(&key, profile.x_m[0], limits::ROAD_POSITION_M)?
        }
    };
    plausible_profile(e, name, &profile)?;
    let (dx_m, heights) = profile.resample();
    Ok(Obstacle::Profile {
        at_m,
        file,
        name: name.to_string(),
        dx_m,
        heights: heights.into(),
    })
}
