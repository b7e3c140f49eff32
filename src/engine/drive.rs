//! What keeps the car moving ([`crate::scene::Drive`]): the rig's carriage, snapped to its
//! f64 path, and the torque drive's governor on the rear wheel's rim speed.

use super::car::Car;
use crate::scene::Drive;
use crate::vehicle::AxleId;
use rapier3d::prelude::*;

/// Wheel-speed error that asks for the full drive torque, m/s (torque drive's proportional
/// gain is `max_drive_torque_nm` over this).
const DRIVE_FULL_TORQUE_ERROR_M_S: f64 = 0.5;

/// The torque drive's gain, N·m per m/s of rim-speed error: the full torque at
/// [`DRIVE_FULL_TORQUE_ERROR_M_S`], held to half the deadbeat gain I/(r·dt) of a slipping
/// wheel on its own inertia I = ½·m·r², above which the governor overshoots and then swings.
/// Rolling, the wheel carries the car's inertia and the governor settles quickly (figures in
/// `docs/models.md`).
pub(super) fn drive_gain(
    max_torque_nm: f64,
    spin_inertia_kg_m2: f64,
    wheel_radius_m: f64,
    dt_s: f64,
) -> f64 {
    let stable = 0.5 * spin_inertia_kg_m2 / (wheel_radius_m * dt_s);
    (max_torque_nm / DRIVE_FULL_TORQUE_ERROR_M_S).min(stable)
}

/// Steps between the rig's corrections of the chassis' x ([`Car::hold_rig`]): often enough
/// that f32 rounding cannot build up, rarely enough not to cost (setting a pose makes Rapier
/// rework the body; figures in `docs/models.md`).
const RIG_SNAP_STEPS: usize = 64;

impl Car {
    /// For the rig, every [`RIG_SNAP_STEPS`] steps: puts the chassis at the carriage's x at
    /// time `t_s`, computed in f64, so that the f32 position's rounding cannot accumulate:
    /// the car stays on the scene speed's path to within that many roundings of its x,
    /// however long the run.
    pub(super) fn hold_rig(&self, world: &mut PhysicsWorld, t_s: f64, step: usize) {
        if self.drive != Drive::Rig || step % RIG_SNAP_STEPS != 0 || step == 0 {
            return;
        }
        let x = self.chassis_x0_m + self.speed_m_s * t_s - self.origin_x_m;
        let b = &mut world.bodies[self.chassis];
        let mut p = b.translation();
        p.x = x as f32;
        b.set_translation(p, false);
    }

    /// Sets the torque drive's torque for the coming step from the last sample; returns it,
    /// N·m (0 for the rig). A rigid wheel takes it as a torque on its body; a tread ring's
    /// spin takes it in [`Car::apply_treads`].
    pub(super) fn apply_drive(&self, world: &mut PhysicsWorld) -> f64 {
        if self.drive != Drive::Torque {
            return 0.0;
        }
        // The drive governs the driven wheel's rim speed, as an engine governs its shaft
        // speed: a car that cannot climb spins its wheel at the scene speed instead of
        // spinning it up without end under the full torque (as it did governed on the
        // chassis' speed, until the solver gave way). Rolling without slip, rim speed and
        // car speed agree.
        let rear = &self.wheels[AxleId::Rear as usize];
        let spin_rate_rad_s = rear
            .tread
            .map_or(world.bodies[rear.body].angvel().z as f64, |t| {
                t.spin_rate_rad_s
            });
        let error = self.speed_m_s + spin_rate_rad_s * rear.radius_m;
        let tau =
            (self.drive_gain * error).clamp(-self.max_drive_torque_nm, self.max_drive_torque_nm);
        if rear.tread.is_none() {
            let wheel = &mut world.bodies[rear.body];
            wheel.reset_torques(false);
            wheel.add_torque(Vector::new(0.0, 0.0, -tau as f32), false);
        }
        let chassis = &mut world.bodies[self.chassis];
        chassis.reset_torques(false);
        chassis.add_torque(Vector::new(0.0, 0.0, tau as f32), false);
        tau
    }

    /// Before a step of `dt_s`: each tread ring's force, friction and spin
    /// ([`super::tread::Tread::apply`]), the rear one driven by `drive_torque_nm`.
    pub(super) fn apply_treads(
        &mut self,
        world: &mut PhysicsWorld,
        drive_torque_nm: f64,
        dt_s: f64,
    ) {
        for (i, w) in self.wheels.iter_mut().enumerate() {
            let Some(tread) = w.tread.as_mut() else {
                continue;
            };
            let tau = if i == AxleId::Rear as usize {
                drive_torque_nm
            } else {
                0.0
            };
            tread.apply(&mut world.bodies[w.body], tau, dt_s);
            w.spin_rad += tread.spin_rate_rad_s * dt_s;
        }
    }

    /// For `drive = "torque"`: whether both wheel centres are past the end of the last
    /// obstacle; `None` for the rig drive.
    pub(super) fn climbed(&self) -> Option<bool> {
        (self.drive == Drive::Torque)
            .then(|| self.sample.wheels.iter().all(|w| w.x_m > self.road_end_s_m))
    }
}
