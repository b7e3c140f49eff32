//! Stage one of loading: serde structs that mirror the TOML file exactly.
//!
//! Every table denies unknown keys. No value is checked here beyond its TOML type; the checks
//! live in [`super::validate`], which turns a [`SceneFile`] into a [`super::Scene`].

use serde::Deserialize;

/// The whole scene file, as written.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneFile {
    pub name: String,
    pub vehicle: VehicleFile,
    pub run: RunFile,
    pub initial: Option<InitialFile>,
    #[serde(default)]
    pub obstacle: Vec<ObstacleFile>,
    pub engine: Option<EngineFile>,
}

/// `[vehicle]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleFile {
    pub mass_kg: f64,
    pub pitch_inertia_kg_m2: f64,
    pub cg_height_m: Option<f64>,
    pub seat_x_m: Option<f64>,
    pub front: AxleFile,
    pub rear: AxleFile,
}

/// `[vehicle.front]` and `[vehicle.rear]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxleFile {
    pub cg_distance_m: f64,
    pub stiffness_n_per_m: f64,
    pub damping_ns_per_m: Option<f64>,
    pub damping_ratio: Option<f64>,
    pub wheel_radius_m: Option<f64>,
    pub wheel_mass_kg: Option<f64>,
    pub bump_travel_m: Option<f64>,
    pub rebound_travel_m: Option<f64>,
}

/// `[run]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunFile {
    pub speed_kmh: f64,
    pub duration_s: f64,
    pub timestep_s: f64,
}

/// `[initial]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InitialFile {
    pub heave_m: Option<f64>,
    pub pitch_rad: Option<f64>,
    pub heave_velocity_m_s: Option<f64>,
    pub pitch_velocity_rad_s: Option<f64>,
}

/// One `[[obstacle]]`: every key any kind may take; [`super::validate`] checks which apply.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObstacleFile {
    pub kind: String,
    pub at_m: Option<f64>,
    pub diameter_m: Option<f64>,
    pub height_m: Option<f64>,
    pub length_m: Option<f64>,
    pub depth_m: Option<f64>,
    pub amplitude_m: Option<f64>,
    pub wavelength_m: Option<f64>,
    pub count: Option<i64>,
    pub omega_rad_s: Option<f64>,
    pub start_s: Option<f64>,
    pub rear_lag_s: Option<f64>,
    pub class: Option<String>,
    pub seed: Option<i64>,
    pub file: Option<String>,
}

/// `[engine]`: settings of the Rapier model only.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EngineFile {
    pub drive: Option<String>,
    pub wheel_shape: Option<String>,
    pub wheel_width_m: Option<f64>,
    pub friction: Option<f64>,
    pub solver_iterations: Option<i64>,
    pub stabilization_iterations: Option<i64>,
    pub contact_natural_frequency_hz: Option<f64>,
    pub contact_damping_ratio: Option<f64>,
    pub max_drive_torque_nm: Option<f64>,
}
