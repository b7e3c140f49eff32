//! The divergence check: a body whose state is not finite, or that is far from where the
//! car should be, stops the run with [`EngineError::Diverged`].

use super::car::Car;
use super::EngineError;
use crate::scene::Drive;
use rapier3d::prelude::*;

/// Distance from its nominal position beyond which a body is taken to have diverged, m.
pub const DIVERGENCE_DISTANCE_M: f64 = 100.0;

impl Car {
    /// Checks every body for NaN or flying off.
    ///
    /// Where the car should be: for the rig, at the carriage's x and the CG's height; for the
    /// torque drive, which may stop or roll back, the chassis no further than the distance
    /// limit behind its start or ahead of the scene speed's path, and every body at the CG's
    /// height about the chassis' own x.
    pub(super) fn check(&self, world: &PhysicsWorld, t: f64) -> Result<(), EngineError> {
        let nominal_x = self.chassis_x0_m + self.speed_m_s * t;
        let chassis_x = world.bodies[self.chassis].translation().x as f64 + self.origin_x_m;
        let reference_x = match self.drive {
            Drive::Rig => nominal_x,
            Drive::Torque => chassis_x.clamp(
                self.chassis_x0_m - DIVERGENCE_DISTANCE_M,
                nominal_x + DIVERGENCE_DISTANCE_M,
            ),
        };
        let bodies = [
            ("chassis", self.chassis),
            ("front wheel", self.wheels[0].body),
            ("rear wheel", self.wheels[1].body),
        ];
        let hubs = [("front hub", 0), ("rear hub", 1)]
            .into_iter()
            .filter_map(|(name, i)| self.wheels[i].tyre.map(|t| (name, t.hub)));
        for (name, h) in bodies.into_iter().chain(hubs) {
            let b = &world.bodies[h];
            let p = b.translation();
            let vel = b.linvel();
            let finite = p.is_finite() && vel.is_finite() && b.angvel().is_finite();
            if !finite {
                return Err(EngineError::Diverged {
                    t_s: t,
                    body: name,
                    what: "state is not finite (NaN or infinite)".into(),
                });
            }
            let x = p.x as f64 + self.origin_x_m;
            let d = ((x - reference_x).powi(2) + (p.y as f64 - self.cg_height_m).powi(2)).sqrt();
            if d > DIVERGENCE_DISTANCE_M {
                return Err(EngineError::Diverged {
                    t_s: t,
                    body: name,
                    what: format!(
                        "is {d:.3e} m from where the car should be (limit {DIVERGENCE_DISTANCE_M} m)"
                    ),
                });
            }
        }
        Ok(())
    }
}
