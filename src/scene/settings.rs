//! The settings of a scene besides the vehicle and the road: the run, the initial state and
//! the engine model's settings.

/// `[run]`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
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
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct InitialState {
    /// Heave, m, positive up. Default 0.
    pub heave_m: f64,
    /// Pitch, rad, positive nose up. Default 0.
    pub pitch_rad: f64,
    /// Heave rate, m/s. Default 0.
    pub heave_velocity_m_s: f64,
    /// Pitch rate, rad/s. Default 0.
    pub pitch_velocity_rad_s: f64,
    /// Front hub (wheel-centre) displacement from equilibrium, m, positive up; a car with
    /// tyres only. Default 0.
    pub front_hub_m: f64,
    /// Rear hub displacement from equilibrium, m, positive up. Default 0.
    pub rear_hub_m: f64,
}

impl InitialState {
    /// True when every component is zero (the car starts at rest in equilibrium).
    pub fn is_rest(&self) -> bool {
        *self == Self::default()
    }
}

/// How the engine keeps the car moving.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Drive {
    /// A kinematic carriage moves at the scene speed and holds the chassis' x (the paper's
    /// constant-speed assumption). Default.
    Rig,
    /// The rear wheel is driven by a capped torque that governs its rim speed to the scene
    /// speed; the car may fail to climb.
    Torque,
}

/// The wheel collider of the engine model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum WheelShape {
    /// A ball of the wheel radius: the same profile in the x–y plane, simpler contacts.
    Ball,
    /// A cylinder with its axis across the track, `wheel_width_m` wide.
    Cylinder,
}

/// `[engine]`: settings of the Rapier model. Each default is chosen by measurement
/// (`docs/models.md`).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct EngineSettings {
    /// Driving mode. Default [`Drive::Rig`].
    pub drive: Drive,
    /// Wheel collider. Default [`WheelShape::Ball`].
    pub wheel_shape: WheelShape,
    /// Tyre width for the cylinder collider, m. Default 0.2.
    pub wheel_width_m: f64,
    /// Tyre–road friction coefficient. Default 1.0.
    pub friction: f64,
    /// Rapier solver iterations (substeps) per step. Default 1, and 1 for a car with tyres
    /// (its tread force is applied once a step: `src/engine/tread.rs`).
    pub solver_iterations: usize,
    /// Rapier's stabilization iterations per solver iteration (the bias-free pass that takes
    /// back the velocity used to correct penetration). Default 1, Rapier's own; 0 is cheaper.
    pub stabilization_iterations: usize,
    /// Contact natural frequency, Hz (Rapier's `contact_natural_frequency`). Default 300:
    /// Rapier's own 30 Hz lets a wheel sink into the road (`docs/models.md`).
    pub contact_natural_frequency_hz: f64,
    /// Contact damping ratio (Rapier's `contact_damping_ratio`). Default 10.
    pub contact_damping_ratio: f64,
    /// Cap on the rear-wheel drive torque for `drive = "torque"`, N·m. Default 400.
    pub max_drive_torque_nm: f64,
    /// Whether each wheel's contacts take the wheel's spin out of the separation Rapier's
    /// solver tracks within a step (without it, a rolling wheel's spring settles compressed
    /// at one solver iteration: `docs/performance.md`). Default true.
    pub spin_correction: bool,
}

impl Default for EngineSettings {
    fn default() -> Self {
        Self {
            drive: Drive::Rig,
            wheel_shape: WheelShape::Ball,
            wheel_width_m: 0.2,
            friction: 1.0,
            solver_iterations: 1,
            stabilization_iterations: 1,
            contact_natural_frequency_hz: 300.0,
            contact_damping_ratio: 10.0,
            max_drive_torque_nm: 400.0,
            spin_correction: true,
        }
    }
}
