//! The spin correction: a contact-modification hook that takes a spinning wheel's rotation
//! out of the separation Rapier's contact solver tracks within a step.
//!
//! Rapier 0.36 freezes each contact point in each body's frame when it builds a step's
//! contacts, and re-derives the separation from the bodies' poses at every substep and in
//! the stabilization pass after each substep's positions are integrated. A point frozen on a
//! wheel spinning at ω rides the wheel round: after a time τ it has risen off the road by
//! r·(1 − cos ωτ) ≈ r·(ωτ)²/2, though the wheel's lowest point has not moved, and the solver
//! reads the rise as a gap: 1.3 mm a step at 1 ms and 100 km/h's 96 rad/s. With one solver
//! iteration the stabilization pass lets the wheel fall by that gap, and the suspension,
//! solved before the contact in the next step, pulls the body down after it: a steady spring
//! offset of about 13 mm·(v / 100 km/h)² (measured in `docs/performance.md`).
//!
//! The hook gives each wheel contact a surface velocity along its normal. Rapier moves the
//! first body's contact point by that velocity times the time solved so far in the step, so
//! the velocity that cancels the rise at the end of the step cancels it exactly at one
//! iteration, and to within r·(ωh)²/8 at the substeps of more. A normal surface velocity
//! leaves friction alone: friction reads only its tangential part. Rapier's simplified
//! friction model drops surface velocities from the separation, so the world uses the
//! Coulomb model ([`super::world`]).

use nalgebra::{UnitQuaternion, Vector3};
use rapier3d::prelude::*;

/// The hook: one per world, for the world's timestep.
#[derive(Debug, Clone, Copy)]
pub(super) struct SpinCorrection {
    /// The step, s: the rise is cancelled exactly after this time.
    timestep_s: f64,
}

impl SpinCorrection {
    /// The hook for a world stepping `timestep_s`.
    pub(super) fn new(timestep_s: f64) -> SpinCorrection {
        SpinCorrection { timestep_s }
    }
}

fn f64s(v: Vector) -> Vector3<f64> {
    Vector3::new(v.x as f64, v.y as f64, v.z as f64)
}

/// How far along `n` a point frozen on `body` at world `point` moves in `tau_s` through the
/// body's rotation, less the first-order part (the point's velocity, which the solver's
/// Jacobian already carries), m: n·((R(ωτ) − I − τ[ω×]) r), r from the centre of mass. The
/// angle is the one Rapier's linearized quaternion step turns, 2·atan(ωτ/2).
fn rise_m(body: &RigidBody, point: Vector3<f64>, n: Vector3<f64>, tau_s: f64) -> f64 {
    let w = f64s(body.angvel());
    let speed = w.norm();
    if !body.is_dynamic() || speed == 0.0 {
        return 0.0;
    }
    let r = point - f64s(body.center_of_mass());
    let turned = 2.0 * (0.5 * speed * tau_s).atan();
    let q = UnitQuaternion::from_scaled_axis(w * (turned / speed));
    (q * r - r - w.cross(&r) * tau_s).dot(&n)
}

impl PhysicsHooks for SpinCorrection {
    fn modify_solver_contacts(&self, context: &mut ContactModificationContext) {
        let bodies = context.bodies;
        let (b1, b2) = (context.rigid_body1, context.rigid_body2);
        let tau = self.timestep_s;
        let Some(manifold) = context.rigid_mut() else {
            return;
        };
        let n = f64s(*manifold.normal);
        for sc in manifold.solver_contacts.iter_mut() {
            // Inside the hook the anchors are world points; the solver tracks their middle.
            let point = f64s((sc.anchor1 + sc.anchor2) * 0.5);
            let rise = |h: Option<RigidBodyHandle>| {
                h.and_then(|h| bodies.get(h))
                    .map_or(0.0, |b| rise_m(b, point, n, tau))
            };
            // The separation grows as body 2's point moves along n and body 1's against it;
            // the surface velocity moves body 1's point.
            let gap = rise(b2) - rise(b1);
            sc.tangent_velocity += *manifold.normal * (gap / tau) as f32;
        }
    }
}
