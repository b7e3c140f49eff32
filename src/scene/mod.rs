//! Scenes: the TOML file format and its validated, typed form.
//!
//! Loading has two stages, as in ripgrep's argument handling:
//! 1. [`file::SceneFile`] mirrors the file (serde, unknown keys denied);
//! 2. [`validate`] checks every value and builds a [`Scene`] whose fields are known to be in range.
//!
//! Every error names the file and the key, and says what is allowed ([`SceneError`]).

mod error;
pub mod file;
mod road;
mod validate;

pub use error::{LoadError, SceneError};
pub use validate::{validate, validate_in, MAX_STEPS};

use crate::vehicle::Vehicle;
use std::path::{Path, PathBuf};

/// A validated scene: a vehicle, a run, an initial state and the road.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// Human-readable name (`name`).
    pub name: String,
    /// The half car.
    pub vehicle: Vehicle,
    /// Speed, duration and timestep.
    pub run: Run,
    /// Initial state relative to static equilibrium (free vibration), default all zero.
    pub initial: InitialState,
    /// The obstacles, in file order.
    pub obstacles: Vec<Obstacle>,
    /// Settings of the engine (Rapier) model.
    pub engine: EngineSettings,
}

/// `[run]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Run {
    /// Forward speed, km/h (>= 0).
    pub speed_kmh: f64,
    /// Simulated time, s (> 0).
    pub duration_s: f64,
    /// Step of both models, s (> 0).
    pub timestep_s: f64,
}

impl Run {
    /// Forward speed in m/s.
    pub fn speed_m_s(&self) -> f64 {
        self.speed_kmh / 3.6
    }

    /// Number of steps: `duration_s / timestep_s`, rounded to the nearest integer.
    pub fn steps(&self) -> usize {
        (self.duration_s / self.timestep_s).round() as usize
    }
}

/// `[initial]`: displacement and velocity from static equilibrium at t = 0.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct InitialState {
    /// Heave, m, positive up. Default 0.
    pub heave_m: f64,
    /// Pitch, rad, positive nose up. Default 0.
    pub pitch_rad: f64,
    /// Heave rate, m/s. Default 0.
    pub heave_velocity_m_s: f64,
    /// Pitch rate, rad/s. Default 0.
    pub pitch_velocity_rad_s: f64,
}

impl InitialState {
    /// True when every component is zero (the car starts at rest in equilibrium).
    pub fn is_rest(&self) -> bool {
        *self == Self::default()
    }
}

/// An obstacle on the road. `at_m` is the distance from the front tyre's contact point at
/// t = 0 to where the obstacle begins.
#[derive(Debug, Clone, PartialEq)]
pub enum Obstacle {
    /// A cylinder of `diameter_m` lying across the track, resting on the ground.
    Log { at_m: f64, diameter_m: f64 },
    /// A haversine bump: h/2·(1 − cos 2πs/L) for 0 ≤ s ≤ L.
    Bump {
        at_m: f64,
        height_m: f64,
        length_m: f64,
    },
    /// A sharp step of `height_m` (negative = down) that stays for the rest of the road.
    Step { at_m: f64, height_m: f64 },
    /// A rectangular hole of `depth_m` and `length_m` with vertical walls.
    Pothole {
        at_m: f64,
        depth_m: f64,
        length_m: f64,
    },
    /// A straight rise of `height_m` over `length_m`, level after it.
    Ramp {
        at_m: f64,
        height_m: f64,
        length_m: f64,
    },
    /// `count` full waves A·(1 − cos 2πs/λ): crests 2A high, never below the ground.
    Washboard {
        at_m: f64,
        amplitude_m: f64,
        wavelength_m: f64,
        count: u32,
    },
    /// The paper's input, prescribed at the wheel centres: A·sin(ω(t − start)) for
    /// 0 ≤ t − start ≤ π/ω at the front, the same `rear_lag_s` later at the rear.
    Pulse {
        amplitude_m: f64,
        omega_rad_s: f64,
        start_s: f64,
        rear_lag_s: f64,
    },
    /// An ISO 8608 random road of `length_m` from `at_m`, of class `class_k` (1 = A … 8 = H),
    /// generated for `seed` ([`crate::road::random`]).
    Random {
        at_m: f64,
        length_m: f64,
        class_k: u8,
        seed: u64,
    },
    /// A measured profile from a CSV of `x_m,height_m` ([`crate::road::profile`]), its first
    /// row at `at_m`, resampled to `heights` every `dx_m`. `file` is the path as resolved
    /// against the scene file's directory.
    Profile {
        at_m: f64,
        file: PathBuf,
        dx_m: f64,
        heights: std::sync::Arc<[f64]>,
    },
}

impl Obstacle {
    /// The `kind` key's value for this obstacle.
    pub fn kind(&self) -> &'static str {
        match self {
            Obstacle::Log { .. } => "log",
            Obstacle::Bump { .. } => "bump",
            Obstacle::Step { .. } => "step",
            Obstacle::Pothole { .. } => "pothole",
            Obstacle::Ramp { .. } => "ramp",
            Obstacle::Washboard { .. } => "washboard",
            Obstacle::Pulse { .. } => "pulse",
            Obstacle::Random { .. } => "random",
            Obstacle::Profile { .. } => "profile",
        }
    }
}

/// How the engine keeps the car moving.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Drive {
    /// A kinematic carriage moves at the scene speed and holds the chassis' x (the paper's
    /// constant-speed assumption). Default.
    Rig,
    /// The rear wheel is driven by a capped torque that governs its rim speed to the scene
    /// speed; the car may fail to climb.
    Torque,
}

/// The wheel collider of the engine model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WheelShape {
    /// A ball of the wheel radius: the same profile in the x–y plane, simpler contacts.
    Ball,
    /// A cylinder with its axis across the track, `wheel_width_m` wide.
    Cylinder,
}

/// `[engine]`: settings of the Rapier model. Each default is documented in the README.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EngineSettings {
    /// Driving mode. Default [`Drive::Rig`].
    pub drive: Drive,
    /// Wheel collider. Default [`WheelShape::Ball`].
    pub wheel_shape: WheelShape,
    /// Tyre width for the cylinder collider, m. Default 0.2.
    pub wheel_width_m: f64,
    /// Tyre–road friction coefficient. Default 1.0.
    pub friction: f64,
    /// Rapier solver iterations (substeps) per step. Default 4.
    pub solver_iterations: usize,
    /// Rapier's stabilization iterations per solver iteration (the bias-free pass that takes
    /// back the velocity used to correct penetration). Default 1, Rapier's own; 0 is cheaper.
    pub stabilization_iterations: usize,
    /// Contact natural frequency, Hz (Rapier's `contact_natural_frequency`). Default 300: at
    /// Rapier's own 30 Hz a 2 kg wheel sinks 1.75 mm into the road under the static load and
    /// free vibration departs from the linear model by 7.5 % NRMSE (measured, tests/engine.rs).
    pub contact_natural_frequency_hz: f64,
    /// Contact damping ratio (Rapier's `contact_damping_ratio`). Default 10.
    pub contact_damping_ratio: f64,
    /// Cap on the rear-wheel drive torque for `drive = "torque"`, N·m. Default 400.
    pub max_drive_torque_nm: f64,
}

impl Default for EngineSettings {
    fn default() -> Self {
        Self {
            drive: Drive::Rig,
            wheel_shape: WheelShape::Ball,
            wheel_width_m: 0.2,
            friction: 1.0,
            solver_iterations: 4,
            stabilization_iterations: 1,
            contact_natural_frequency_hz: 300.0,
            contact_damping_ratio: 10.0,
            max_drive_torque_nm: 400.0,
        }
    }
}

impl Scene {
    /// Reads, parses and validates a scene file. `path` names the file in every error.
    pub fn load(path: impl AsRef<Path>) -> Result<Scene, LoadError> {
        let path = path.as_ref();
        let text = read_text(path)?;
        Self::from_toml_str(&text, path)
    }

    /// Parses and validates scene text; `path` is used in error messages only.
    pub fn from_toml_str(text: &str, path: &Path) -> Result<Scene, LoadError> {
        let wrap = |error| LoadError {
            path: path.to_path_buf(),
            error,
        };
        let only_comments = text
            .lines()
            .all(|l| l.trim().is_empty() || l.trim_start().starts_with('#'));
        if only_comments {
            return Err(wrap(SceneError::Empty));
        }
        let raw: file::SceneFile =
            toml::from_str(text).map_err(|e| wrap(SceneError::from_toml(&e, text)))?;
        let base = path.parent().unwrap_or(Path::new(""));
        validate_in(&raw, base).map_err(wrap)
    }
}

fn read_text(path: &Path) -> Result<String, LoadError> {
    let wrap = |error| LoadError {
        path: PathBuf::from(path),
        error,
    };
    if path.is_dir() {
        return Err(wrap(SceneError::IsDirectory));
    }
    let bytes = std::fs::read(path).map_err(|e| wrap(SceneError::Io(e.to_string())))?;
    if bytes.contains(&0) {
        return Err(wrap(SceneError::NotText));
    }
    String::from_utf8(bytes).map_err(|_| wrap(SceneError::NotText))
}
