//! Stage two of loading: raw file values checked and turned into a typed [`Scene`].

use super::error::{nearest, SceneError};
use super::file::{AxleFile, EngineFile, ObstacleFile, SceneFile};
use super::{Drive, EngineSettings, InitialState, Obstacle, Run, Scene, WheelShape};
use crate::vehicle::{eq7_critical_damping, Axle, Vehicle};
use std::path::Path;

/// Most steps a run may take (`duration_s / timestep_s`).
pub const MAX_STEPS: u64 = 100_000_000;

/// Default wheel radius, m.
pub const DEFAULT_WHEEL_RADIUS_M: f64 = 0.29;
/// Default wheel mass, kg.
pub const DEFAULT_WHEEL_MASS_KG: f64 = 2.0;

/// The obstacle kinds, and the keys each takes besides `kind`.
const OBSTACLE_KEYS: &[(&str, &[&str])] = &[
    ("log", &["at_m", "diameter_m"]),
    ("bump", &["at_m", "height_m", "length_m"]),
    ("step", &["at_m", "height_m"]),
    ("pothole", &["at_m", "depth_m", "length_m"]),
    ("ramp", &["at_m", "height_m", "length_m"]),
    (
        "washboard",
        &["at_m", "amplitude_m", "wavelength_m", "count"],
    ),
    (
        "pulse",
        &["amplitude_m", "omega_rad_s", "start_s", "rear_lag_s"],
    ),
    ("random", &["at_m", "length_m", "class", "seed"]),
    ("profile", &["at_m", "file"]),
];

/// A bound on a number.
#[derive(Clone, Copy)]
enum Bound {
    Positive,
    NonNegative,
    Any,
    NonZero,
}

impl Bound {
    fn ok(self, v: f64) -> bool {
        match self {
            Bound::Positive => v > 0.0,
            Bound::NonNegative => v >= 0.0,
            Bound::Any => true,
            Bound::NonZero => v != 0.0,
        }
    }

    fn words(self) -> &'static str {
        match self {
            Bound::Positive => "> 0",
            Bound::NonNegative => ">= 0",
            Bound::Any => "any finite number",
            Bound::NonZero => "any finite number but 0",
        }
    }
}

fn check(key: &str, value: f64, bound: Bound) -> Result<f64, SceneError> {
    if !value.is_finite() {
        return Err(SceneError::NotFinite {
            key: key.to_string(),
            value,
        });
    }
    if !bound.ok(value) {
        return Err(SceneError::OutOfRange {
            key: key.to_string(),
            value,
            allowed: bound.words().to_string(),
        });
    }
    Ok(value)
}

fn check_opt(key: &str, value: Option<f64>, bound: Bound, default: f64) -> Result<f64, SceneError> {
    value.map_or(Ok(default), |v| check(key, v, bound))
}

/// Checks every value of a parsed scene file and builds the [`Scene`]; profile files are
/// looked up relative to the current directory (see [`validate_in`]).
pub fn validate(raw: &SceneFile) -> Result<Scene, SceneError> {
    validate_in(raw, Path::new(""))
}

/// [`validate`], with `profile` obstacles' files relative to `base_dir` (the scene file's
/// directory).
pub fn validate_in(raw: &SceneFile, base_dir: &Path) -> Result<Scene, SceneError> {
    let v = &raw.vehicle;
    let mass_kg = check("vehicle.mass_kg", v.mass_kg, Bound::Positive)?;
    let pitch_inertia_kg_m2 = check(
        "vehicle.pitch_inertia_kg_m2",
        v.pitch_inertia_kg_m2,
        Bound::Positive,
    )?;
    let front = axle("front", &v.front, mass_kg)?;
    let rear = axle("rear", &v.rear, mass_kg)?;
    let cg_height_m = check_opt(
        "vehicle.cg_height_m",
        v.cg_height_m,
        Bound::Positive,
        front.wheel_radius_m,
    )?;
    let seat_x_m = check_opt("vehicle.seat_x_m", v.seat_x_m, Bound::Any, 0.0)?;
    let vehicle = Vehicle {
        mass_kg,
        pitch_inertia_kg_m2,
        cg_height_m,
        seat_x_m,
        front,
        rear,
    };

    let run = Run {
        speed_kmh: check("run.speed_kmh", raw.run.speed_kmh, Bound::NonNegative)?,
        duration_s: check("run.duration_s", raw.run.duration_s, Bound::Positive)?,
        timestep_s: check("run.timestep_s", raw.run.timestep_s, Bound::Positive)?,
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

    let initial = match &raw.initial {
        None => InitialState::default(),
        Some(i) => InitialState {
            heave_m: check_opt("initial.heave_m", i.heave_m, Bound::Any, 0.0)?,
            pitch_rad: check_opt("initial.pitch_rad", i.pitch_rad, Bound::Any, 0.0)?,
            heave_velocity_m_s: check_opt(
                "initial.heave_velocity_m_s",
                i.heave_velocity_m_s,
                Bound::Any,
                0.0,
            )?,
            pitch_velocity_rad_s: check_opt(
                "initial.pitch_velocity_rad_s",
                i.pitch_velocity_rad_s,
                Bound::Any,
                0.0,
            )?,
        },
    };

    let obstacles = raw
        .obstacle
        .iter()
        .enumerate()
        .map(|(i, o)| obstacle(i, o, &vehicle, &run, base_dir))
        .collect::<Result<Vec<_>, _>>()?;

    let engine = engine(raw.engine.as_ref())?;

    Ok(Scene {
        name: raw.name.clone(),
        vehicle,
        run,
        initial,
        obstacles,
        engine,
    })
}

fn axle(name: &'static str, a: &AxleFile, mass_kg: f64) -> Result<Axle, SceneError> {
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
        bump_travel_m: a
            .bump_travel_m
            .map(|v| check(&key("bump_travel_m"), v, Bound::Positive))
            .transpose()?,
        rebound_travel_m: a
            .rebound_travel_m
            .map(|v| check(&key("rebound_travel_m"), v, Bound::Positive))
            .transpose()?,
    })
}

/// The keys of an obstacle entry that are set, by name.
fn present_keys(o: &ObstacleFile) -> Vec<&'static str> {
    let mut keys = Vec::new();
    let mut add = |name, set: bool| {
        if set {
            keys.push(name)
        }
    };
    add("at_m", o.at_m.is_some());
    add("diameter_m", o.diameter_m.is_some());
    add("height_m", o.height_m.is_some());
    add("length_m", o.length_m.is_some());
    add("depth_m", o.depth_m.is_some());
    add("amplitude_m", o.amplitude_m.is_some());
    add("wavelength_m", o.wavelength_m.is_some());
    add("count", o.count.is_some());
    add("omega_rad_s", o.omega_rad_s.is_some());
    add("start_s", o.start_s.is_some());
    add("rear_lag_s", o.rear_lag_s.is_some());
    add("class", o.class.is_some());
    add("seed", o.seed.is_some());
    add("file", o.file.is_some());
    keys
}

fn obstacle(
    index: usize,
    o: &ObstacleFile,
    vehicle: &Vehicle,
    run: &Run,
    base_dir: &Path,
) -> Result<Obstacle, SceneError> {
    let Some(&(kind, allowed)) = OBSTACLE_KEYS.iter().find(|(k, _)| *k == o.kind) else {
        let kinds: Vec<&str> = OBSTACLE_KEYS.iter().map(|(k, _)| *k).collect();
        return Err(SceneError::UnknownObstacleKind {
            index,
            kind: o.kind.clone(),
            suggestion: nearest(&o.kind, &kinds)
                .map(|s| format!(" (did you mean \"{s}\"?)"))
                .unwrap_or_default(),
            allowed: kinds.join(", "),
        });
    };
    let allowed_words = allowed.join(", ");
    if let Some(key) = present_keys(o).into_iter().find(|k| !allowed.contains(k)) {
        return Err(SceneError::ForeignObstacleKey {
            index,
            kind,
            key,
            allowed: allowed_words,
        });
    }
    let need = |key: &'static str, value: Option<f64>, bound: Bound| -> Result<f64, SceneError> {
        let value = value.ok_or_else(|| SceneError::MissingObstacleKey {
            index,
            kind,
            key,
            allowed: allowed_words.clone(),
        })?;
        check(&format!("obstacle.{index}.{key}"), value, bound)
    };
    let at = || need("at_m", o.at_m, Bound::NonNegative);
    Ok(match kind {
        "log" => Obstacle::Log {
            at_m: at()?,
            diameter_m: need("diameter_m", o.diameter_m, Bound::Positive)?,
        },
        "bump" => Obstacle::Bump {
            at_m: at()?,
            height_m: need("height_m", o.height_m, Bound::Positive)?,
            length_m: need("length_m", o.length_m, Bound::Positive)?,
        },
        "step" => Obstacle::Step {
            at_m: at()?,
            height_m: need("height_m", o.height_m, Bound::NonZero)?,
        },
        "pothole" => Obstacle::Pothole {
            at_m: at()?,
            depth_m: need("depth_m", o.depth_m, Bound::Positive)?,
            length_m: need("length_m", o.length_m, Bound::Positive)?,
        },
        "ramp" => Obstacle::Ramp {
            at_m: at()?,
            height_m: need("height_m", o.height_m, Bound::Positive)?,
            length_m: need("length_m", o.length_m, Bound::Positive)?,
        },
        "washboard" => {
            let count = o.count.ok_or_else(|| SceneError::MissingObstacleKey {
                index,
                kind,
                key: "count",
                allowed: allowed_words.clone(),
            })?;
            if !(1..=100_000).contains(&count) {
                return Err(SceneError::OutOfRange {
                    key: format!("obstacle.{index}.count"),
                    value: count as f64,
                    allowed: "an integer from 1 to 100000".into(),
                });
            }
            Obstacle::Washboard {
                at_m: at()?,
                amplitude_m: need("amplitude_m", o.amplitude_m, Bound::Positive)?,
                wavelength_m: need("wavelength_m", o.wavelength_m, Bound::Positive)?,
                count: count as u32,
            }
        }
        "pulse" => {
            let default_lag = if run.speed_kmh > 0.0 {
                vehicle.wheelbase_m() / run.speed_m_s()
            } else {
                f64::INFINITY
            };
            let rear_lag_s = match o.rear_lag_s {
                Some(v) => check(
                    &format!("obstacle.{index}.rear_lag_s"),
                    v,
                    Bound::NonNegative,
                )?,
                None if run.speed_kmh > 0.0 => default_lag,
                None => {
                    return Err(SceneError::OutOfRange {
                        key: "run.speed_kmh".into(),
                        value: run.speed_kmh,
                        allowed: format!(
                            "> 0 for obstacle.{index} (pulse) without `rear_lag_s`, whose default is wheelbase / speed"
                        ),
                    })
                }
            };
            Obstacle::Pulse {
                amplitude_m: need("amplitude_m", o.amplitude_m, Bound::Any)?,
                omega_rad_s: need("omega_rad_s", o.omega_rad_s, Bound::Positive)?,
                start_s: need("start_s", o.start_s, Bound::NonNegative)?,
                rear_lag_s,
            }
        }
        "random" => {
            use crate::road::random::{grid_intervals, CLASSES, MAX_DX_M, MAX_SAMPLES};
            let length_m = need("length_m", o.length_m, Bound::Positive)?;
            if grid_intervals(length_m) >= MAX_SAMPLES && length_m / MAX_SAMPLES as f64 > MAX_DX_M {
                return Err(SceneError::OutOfRange {
                    key: format!("obstacle.{index}.length_m"),
                    value: length_m,
                    allowed: format!("> 0 and <= {} m", MAX_SAMPLES as f64 * MAX_DX_M),
                });
            }
            let letters: Vec<String> = CLASSES.iter().map(|c| format!("\"{c}\"")).collect();
            let class = o
                .class
                .as_deref()
                .ok_or_else(|| SceneError::MissingObstacleKey {
                    index,
                    kind,
                    key: "class",
                    allowed: allowed_words.clone(),
                })?;
            let class_k = CLASSES
                .iter()
                .position(|c| class.len() == 1 && class.starts_with(*c))
                .ok_or_else(|| SceneError::BadChoice {
                    key: format!("obstacle.{index}.class"),
                    value: class.to_string(),
                    allowed: letters.join(", "),
                })? as u8
                + 1;
            let seed = match o.seed {
                None => 0,
                Some(s) if s >= 0 => s as u64,
                Some(s) => {
                    return Err(SceneError::OutOfRange {
                        key: format!("obstacle.{index}.seed"),
                        value: s as f64,
                        allowed: "an integer >= 0".into(),
                    })
                }
            };
            Obstacle::Random {
                at_m: at()?,
                length_m,
                class_k,
                seed,
            }
        }
        "profile" => {
            let name = o
                .file
                .as_deref()
                .ok_or_else(|| SceneError::MissingObstacleKey {
                    index,
                    kind,
                    key: "file",
                    allowed: allowed_words.clone(),
                })?;
            let file = base_dir.join(name);
            let profile =
                crate::road::profile::load(&file).map_err(|error| SceneError::Profile {
                    index,
                    file: name.to_string(),
                    error,
                })?;
            let at_m = match o.at_m {
                Some(v) => check(&format!("obstacle.{index}.at_m"), v, Bound::NonNegative)?,
                None => {
                    let x0 = profile.x_m[0];
                    let key = format!("obstacle.{index}.at_m (default: the first x_m of {name})");
                    check(&key, x0, Bound::NonNegative)?
                }
            };
            let (dx_m, heights) = profile.resample();
            Obstacle::Profile {
                at_m,
                file,
                dx_m,
                heights: heights.into(),
            }
        }
        _ => unreachable!("kind comes from OBSTACLE_KEYS"),
    })
}

fn choice<T: Copy>(
    key: &str,
    value: Option<&str>,
    choices: &[(&str, T)],
    default: T,
) -> Result<T, SceneError> {
    let Some(value) = value else {
        return Ok(default);
    };
    choices
        .iter()
        .find(|(name, _)| *name == value)
        .map(|(_, v)| *v)
        .ok_or_else(|| SceneError::BadChoice {
            key: key.to_string(),
            value: value.to_string(),
            allowed: choices
                .iter()
                .map(|(n, _)| format!("\"{n}\""))
                .collect::<Vec<_>>()
                .join(", "),
        })
}

fn engine(raw: Option<&EngineFile>) -> Result<EngineSettings, SceneError> {
    let d = EngineSettings::default();
    let Some(e) = raw else {
        return Ok(d);
    };
    let solver_iterations = match e.solver_iterations {
        None => d.solver_iterations,
        Some(n) if (1..=64).contains(&n) => n as usize,
        Some(n) => {
            return Err(SceneError::OutOfRange {
                key: "engine.solver_iterations".into(),
                value: n as f64,
                allowed: "an integer from 1 to 64".into(),
            })
        }
    };
    let stabilization_iterations = match e.stabilization_iterations {
        None => d.stabilization_iterations,
        Some(n) if (0..=64).contains(&n) => n as usize,
        Some(n) => {
            return Err(SceneError::OutOfRange {
                key: "engine.stabilization_iterations".into(),
                value: n as f64,
                allowed: "an integer from 0 to 64".into(),
            })
        }
    };
    Ok(EngineSettings {
        drive: choice(
            "engine.drive",
            e.drive.as_deref(),
            &[("rig", Drive::Rig), ("torque", Drive::Torque)],
            d.drive,
        )?,
        wheel_shape: choice(
            "engine.wheel_shape",
            e.wheel_shape.as_deref(),
            &[
                ("ball", WheelShape::Ball),
                ("cylinder", WheelShape::Cylinder),
            ],
            d.wheel_shape,
        )?,
        wheel_width_m: check_opt(
            "engine.wheel_width_m",
            e.wheel_width_m,
            Bound::Positive,
            d.wheel_width_m,
        )?,
        friction: check_opt(
            "engine.friction",
            e.friction,
            Bound::NonNegative,
            d.friction,
        )?,
        solver_iterations,
        stabilization_iterations,
        contact_natural_frequency_hz: check_opt(
            "engine.contact_natural_frequency_hz",
            e.contact_natural_frequency_hz,
            Bound::Positive,
            d.contact_natural_frequency_hz,
        )?,
        contact_damping_ratio: check_opt(
            "engine.contact_damping_ratio",
            e.contact_damping_ratio,
            Bound::NonNegative,
            d.contact_damping_ratio,
        )?,
        max_drive_torque_nm: check_opt(
            "engine.max_drive_torque_nm",
            e.max_drive_torque_nm,
            Bound::Positive,
            d.max_drive_torque_nm,
        )?,
    })
}
