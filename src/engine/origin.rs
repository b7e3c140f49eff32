//! The floating origin: every [`REBASE_AT_M`] of travel a car and its road move back by as
//! much, so that f32 positions stay fine-grained on long runs.

use super::car::Car;
use rapier3d::prelude::*;

/// How far a car may get from the world's origin along x before it and its road are moved
/// back by as much, m. f32 positions far down the road round coarsely enough to push the car
/// off the scene speed's path (figures in `docs/models.md`). A power of two, so that moving
/// a body from [64, 128) m back by 64 m is exact.
pub const REBASE_AT_M: f64 = 64.0;

impl Car {
    /// Moves the car, its road and the origin back by [`REBASE_AT_M`] once the chassis is
    /// that far down the world's x. Bodies move exactly (x in [64, 128) m less 64 m); so do
    /// the road pieces ahead, and a piece far behind may round by half an ulp of its new
    /// position (a few µm). Contacts and joints are kept in the bodies' frames, so nothing
    /// else changes.
    pub(super) fn rebase(&mut self, world: &mut PhysicsWorld) {
        if (world.bodies[self.chassis].translation().x as f64) < REBASE_AT_M {
            return;
        }
        let shift = Vector::new(REBASE_AT_M as f32, 0.0, 0.0);
        for h in [self.chassis, self.wheels[0].body, self.wheels[1].body] {
            let b = &mut world.bodies[h];
            let t = b.translation() - shift;
            b.set_translation(t, false);
        }
        for &h in &self.road_colliders {
            let c = &mut world.colliders[h];
            let t = c.translation() - shift;
            c.set_translation(t);
        }
        self.origin_x_m += REBASE_AT_M;
    }
}
