//! The probe: a car's [`Sample`] read from the world after a step.

use super::car::Car;
use super::{Sample, WheelSample};
use rapier3d::prelude::*;

/// Angle of a rotation about z, rad (the rotation is about z only: roll and yaw are locked).
fn angle_z(q: &Rotation) -> f64 {
    2.0 * (q.z as f64).atan2(q.w as f64)
}

/// An angle brought into (−π, π], rad.
pub(super) fn wrap_pi(a: f64) -> f64 {
    let mut a = a % std::f64::consts::TAU;
    if a > std::f64::consts::PI {
        a -= std::f64::consts::TAU;
    } else if a <= -std::f64::consts::PI {
        a += std::f64::consts::TAU;
    }
    a
}

impl Car {
    /// Reads the car's sample at time `t` from the world (`dt_s`: the step, for forces from
    /// impulses). `drive_torque_nm` is left at 0 for the caller.
    pub(super) fn probe(&mut self, world: &PhysicsWorld, t: f64, dt_s: f64) -> Sample {
        let cb = &world.bodies[self.chassis];
        let c_pos = cb.translation();
        let c_rot = *cb.rotation();
        let c_vel = cb.linvel();
        let c_ang = cb.angvel();
        let pitch = angle_z(&c_rot);
        let mut wheels = [WheelSample::default(); 2];
        for (i, w) in self.wheels.iter_mut().enumerate() {
            let wb = &world.bodies[w.body];
            let hub = wb.translation();
            let rel = c_rot.inverse() * (hub - c_pos) - w.anchor;
            let force_n = world.impulse_joints.get(w.joint).map_or(0.0, |j| {
                j.data.motors[JointAxis::LinY as usize].impulse as f64
            }) / self.substep_s;
            // The rigid wheel's contacts, or the rim stop's.
            let impulse: f64 = world
                .narrow_phase
                .contact_pairs_with(w.collider)
                .map(|pair| pair.total_impulse_magnitude() as f64)
                .sum();
            let mut wheel = WheelSample {
                x_m: hub.x as f64 + self.origin_x_m,
                y_m: hub.y as f64,
                rise_m: hub.y as f64 - w.radius_m,
                hub_rise_m: hub.y as f64 - w.radius_m,
                deflection_m: rel.y as f64,
                force_n,
                in_contact: impulse > 0.0,
                normal_force_n: impulse / dt_s,
                tyre_force_n: impulse / dt_s,
                ..WheelSample::default()
            };
            match w.tread.as_mut() {
                None => {
                    let raw = angle_z(wb.rotation());
                    w.spin_rad += wrap_pi(raw - w.last_raw_spin);
                    w.last_raw_spin = raw;
                }
                Some(tread) => {
                    // Before the first step the broad phase has not run: the touch is the
                    // one the tread was built with.
                    if t > 0.0 {
                        tread.settle(world, hub, w.radius_m, self.groups);
                    }
                    tread.fill(&mut wheel, hub.y as f64, dt_s);
                }
            }
            wheel.spin_rad = w.spin_rad;
            wheels[i] = wheel;
        }
        Sample {
            t_s: t,
            heave_m: c_pos.y as f64 - self.cg_height_m,
            pitch_rad: pitch,
            heave_velocity_m_s: c_vel.y as f64,
            pitch_velocity_rad_s: c_ang.z as f64,
            chassis_x_m: c_pos.x as f64 + self.origin_x_m,
            chassis_y_m: c_pos.y as f64,
            chassis_pitch_rad: pitch,
            wheels,
            forward_speed_m_s: c_vel.x as f64,
            drive_torque_nm: 0.0,
        }
    }
}
