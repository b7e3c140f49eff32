//! The suspension: one joint per wheel, free along the chassis' local y (travel) and about
//! the axle, with a force-based spring-damper motor on the travel and optional bump and
//! rebound stops.

use crate::scene::Scene;
use crate::vehicle::AxleId;
use rapier3d::prelude::*;

/// Smallest share of k·h kept as numerical damping when c is (nearly) zero, so that the
/// motor's coefficients stay finite: much more drains an undamped car's energy, much less
/// and the f32 motor row rounds the velocity term away (figures in `docs/models.md`).
const MIN_NUMERICAL_DAMPING_SHARE: f64 = 1e-3;

/// The damping to give Rapier's force-based motor so that the *discrete* spring-damper is the
/// axle's k and c, N·s/m.
///
/// Rapier solves the motor implicitly at the substep h: its force is
/// F = −k (x + h v') − c v' with v' the end-of-substep velocity, i.e. backward Euler, which is
/// the spring plus an extra damping k·h that drains an undamped car's energy. Handing the
/// motor c − k·h instead gives F = −k x − c v': symplectic Euler, which keeps the energy.
/// When c is below 0.1 % of k·h the motor keeps that 0.1 % (its coefficients divide by
/// c' + k·h). Figures in `docs/models.md`.
pub fn motor_damping(stiffness_n_per_m: f64, damping_ns_per_m: f64, substep_s: f64) -> f64 {
    let kh = stiffness_n_per_m * substep_s;
    damping_ns_per_m.max(MIN_NUMERICAL_DAMPING_SHARE * kh) - kh
}

/// The solver's substep, s: the step over the solver iterations, at which the motor is solved.
pub(super) fn substep_s(scene: &Scene) -> f64 {
    scene.run.timestep_s / scene.engine.solver_iterations as f64
}

/// The suspension joint of an axle's wheel, `anchor` on the chassis (the wheel centre at
/// equilibrium, chassis frame, m) and the wheel's centre on the wheel.
///
/// The joint locks the chassis' local x (the travel's other planar axis) and z (the wheel's
/// track-wise position, left free on the wheel body). Roll and yaw are locked on both bodies
/// already (infinite inertia there), so locking them in the joint too would solve two rows
/// that can never move.
pub(super) fn joint(scene: &Scene, axle: AxleId, anchor: Vector) -> GenericJoint {
    let v = &scene.vehicle;
    let a = v.axle(axle);
    // The motor's target is below the equilibrium by the static sag, so the spring carries
    // the axle's static load there.
    let k = a.stiffness_n_per_m;
    let preload_target = -v.static_load_n(axle) / k;
    let damping = motor_damping(k, a.damping_ns_per_m, substep_s(scene));
    let mut joint = GenericJointBuilder::new(JointAxesMask::LIN_X | JointAxesMask::LIN_Z)
        .local_anchor1(anchor)
        .local_anchor2(Vector::ZERO)
        .motor_model(JointAxis::LinY, MotorModel::ForceBased)
        .motor_position(
            JointAxis::LinY,
            preload_target as f32,
            k as f32,
            damping as f32,
        )
        .contacts_enabled(false);
    if let Some(limits) = travel_limits(scene, axle) {
        joint = joint.limits(JointAxis::LinY, limits);
    }
    joint.build()
}

/// The travel's stops from `rebound_travel_m` and `bump_travel_m`, m along the chassis'
/// local y (extension negative); `None` when the axle has neither.
fn travel_limits(scene: &Scene, axle: AxleId) -> Option<[f32; 2]> {
    let a = scene.vehicle.axle(axle);
    if a.bump_travel_m.is_none() && a.rebound_travel_m.is_none() {
        return None;
    }
    let lo = a.rebound_travel_m.map_or(f32::MAX, |t| t as f32);
    let hi = a.bump_travel_m.map_or(f32::MAX, |t| t as f32);
    Some([-lo, hi])
}
