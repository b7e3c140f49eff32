//! `[engine]` checked into [`EngineSettings`].

use super::bounds::{check_int, check_opt, choice, limits};
use crate::scene::spec::EngineSpec;
use crate::scene::{Drive, EngineSettings, SceneError, WheelShape};

/// The engine settings of `raw`, defaults where a key (or the whole table) is absent; a car
/// with tyres (`has_tyres`) takes one solver iteration.
pub(super) fn engine(
    raw: Option<&EngineSpec>,
    has_tyres: bool,
) -> Result<EngineSettings, SceneError> {
    let d = EngineSettings::default();
    let Some(e) = raw else {
        return Ok(d);
    };
    let key = |k: &str| format!("engine.{k}");
    let solver_iterations = check_int(
        "engine.solver_iterations",
        e.solver_iterations,
        1,
        64,
        d.solver_iterations,
    )?;
    if has_tyres && solver_iterations != 1 {
        return Err(SceneError::OutOfRange {
            key: key("solver_iterations"),
            value: solver_iterations as f64,
            allowed: "1 for a car with tyres: the engine applies the tyres' force once a step, and over more substeps it would feed the wheel hop energy (docs/models.md)".into(),
        });
    }
    let stabilization_iterations = check_int(
        "engine.stabilization_iterations",
        e.stabilization_iterations,
        0,
        64,
        d.stabilization_iterations,
    )?;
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
            &key("wheel_width_m"),
            e.wheel_width_m,
            limits::WIDTH_M,
            d.wheel_width_m,
        )?,
        friction: check_opt(&key("friction"), e.friction, limits::FRICTION, d.friction)?,
        solver_iterations,
        stabilization_iterations,
        contact_natural_frequency_hz: check_opt(
            &key("contact_natural_frequency_hz"),
            e.contact_natural_frequency_hz,
            limits::FREQUENCY_HZ,
            d.contact_natural_frequency_hz,
        )?,
        contact_damping_ratio: check_opt(
            &key("contact_damping_ratio"),
            e.contact_damping_ratio,
            limits::DAMPING_RATIO,
            d.contact_damping_ratio,
        )?,
        max_drive_torque_nm: check_opt(
            &key("max_drive_torque_nm"),
            e.max_drive_torque_nm,
            limits::TORQUE_NM,
            d.max_drive_torque_nm,
        )?,
        spin_correction: e.spin_correction.unwrap_or(d.spin_correction),
    })
}
