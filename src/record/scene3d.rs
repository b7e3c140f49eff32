//! The static 3D entities of a recording: the road drawn from the engine's own colliders, and
//! the car's body, wheels and (with tyres) hubs attached to their moving frames.

use super::axes::{self, Pose, Quat, Vec3};
use super::messages::{Color, Cube, Cylinder, KeyValue, SceneEntity, SceneUpdate, TriangleList};
use super::{FRAME_CHASSIS, FRAME_HUBS, FRAME_WHEELS, FRAME_WORLD};
use crate::engine::ground;
use crate::scene::Scene;
use crate::vehicle::AxleId;
use rapier3d::prelude::Pose as RapierPose;

/// Most segments drawn along one smooth profile (a long washboard is resampled).
const MAX_PROFILE_SEGMENTS: usize = 4_000;
/// Height of the body box drawn around the CG, m (a stand-in: the chassis has no collider).
const BODY_HEIGHT_M: f64 = 0.2;
/// Width of the body box across the track, m.
const BODY_WIDTH_M: f64 = 0.6;
/// Body box length beyond each axle, m.
const BODY_OVERHANG_M: f64 = 0.15;

const GROUND: Color = Color {
    r: 0.45,
    g: 0.45,
    b: 0.42,
    a: 1.0,
};
const PROFILE: Color = Color {
    r: 0.55,
    g: 0.42,
    b: 0.30,
    a: 1.0,
};
const LOG: Color = Color {
    r: 0.50,
    g: 0.30,
    b: 0.12,
    a: 1.0,
};
const BODY: Color = Color {
    r: 0.15,
    g: 0.35,
    b: 0.80,
    a: 0.55,
};
const TYRE: Color = Color {
    r: 0.10,
    g: 0.10,
    b: 0.10,
    a: 1.0,
};
const RIM: Color = Color {
    r: 0.75,
    g: 0.77,
    b: 0.80,
    a: 1.0,
};
/// How far the rim stands proud of each face of the tyre drawn around it, m: enough to be
/// seen from the side, less than the tread ring's spoke (10 mm), which stays visible.
const RIM_PROUD_M: f64 = 0.005;
const SPOKE: Color = Color {
    r: 0.95,
    g: 0.60,
    b: 0.10,
    a: 1.0,
};

/// A Rapier pose in Foxglove's axes.
fn pose_of(p: &RapierPose) -> Pose {
    let t = p.translation;
    let q = p.rotation;
    Pose {
        position: axes::position(t.x as f64, t.y as f64, t.z as f64),
        orientation: axes::orientation(q.x as f64, q.y as f64, q.z as f64, q.w as f64),
    }
}

/// The road of a scene as one entity in the world frame: exactly the colliders the engine
/// builds ([`ground::scene_colliders`]): level cuboids as boxes, smooth profiles
/// (heightfields) as triangle strips across the road, logs as cylinders.
pub fn road_entity(scene: &Scene) -> SceneEntity {
    let mut e = SceneEntity::new(FRAME_WORLD, "road", false);
    for c in ground::scene_colliders(scene, &scene.road()) {
        let pose = pose_of(c.position());
        let shape = c.shape();
        if let Some(b) = shape.as_cuboid() {
            let h = b.half_extents;
            e.cubes.push(Cube {
                pose,
                size: axes::size(2.0 * h.x as f64, 2.0 * h.y as f64, 2.0 * h.z as f64),
                color: GROUND,
            });
        } else if let Some(cyl) = shape.as_cylinder() {
            let (r, hh) = (cyl.radius as f64, cyl.half_height as f64);
            e.cylinders.push(Cylinder {
                pose,
                size: axes::size(2.0 * r, 2.0 * hh, 2.0 * r),
                bottom_scale: 1.0,
                top_scale: 1.0,
                color: LOG,
            });
        } else if let Some(hf) = shape.as_heightfield() {
            e.triangles.push(heightfield_strip(hf, pose));
        }
    }
    e.metadata.push(KeyValue {
        key: "source".into(),
        value: "engine::ground::colliders".into(),
    });
    e
}

/// A heightfield as a triangle strip across its width, in its own frame. Columns along the
/// track are taken with a stride so at most [`MAX_PROFILE_SEGMENTS`] segments are drawn.
fn heightfield_strip(hf: &rapier3d::parry::shape::HeightField, pose: Pose) -> TriangleList {
    let heights = hf.heights();
    let scale = hf.scale();
    let cols = heights.ncols();
    let rows = heights.nrows();
    let stride = (cols - 1).div_ceil(MAX_PROFILE_SEGMENTS).max(1);
    let mut js: Vec<usize> = (0..cols).step_by(stride).collect();
    if js.last() != Some(&(cols - 1)) {
        js.push(cols - 1);
    }
    // Local coordinates: x and z span [-0.5, 0.5] × scale, heights scaled by scale.y.
    let x_of = |j: usize| (-0.5 + j as f64 / (cols - 1) as f64) * scale.x as f64;
    let z_near = -0.5 * scale.z as f64;
    let z_far = 0.5 * scale.z as f64;
    let y_of = |j: usize| {
        // The highest row at this column (the rows are equal across the road here).
        (0..rows)
            .map(|i| heights[(i, j)] as f64)
            .fold(f64::NEG_INFINITY, f64::max)
            * scale.y as f64
    };
    let mut points = Vec::with_capacity(6 * js.len());
    for w in js.windows(2) {
        let (a, b) = (w[0], w[1]);
        let (xa, ya, xb, yb) = (x_of(a), y_of(a), x_of(b), y_of(b));
        let p = |x: f64, y: f64, z: f64| axes::position(x, y, z);
        points.extend([p(xa, ya, z_near), p(xb, yb, z_near), p(xb, yb, z_far)]);
        points.extend([p(xa, ya, z_near), p(xb, yb, z_far), p(xa, ya, z_far)]);
    }
    TriangleList {
        pose,
        points,
        color: PROFILE,
        colors: Vec::new(),
        indices: Vec::new(),
    }
}

/// A cylinder across the track (its axis along halfcar z) of `radius_m` and `width_m`, at
/// the frame's origin.
fn across_track(radius_m: f64, width_m: f64, color: Color) -> Cylinder {
    // A Rapier-style cylinder along local z (across the track): rotate its local y axis onto
    // z, i.e. +90° about x, then map the pose to Foxglove.
    let h = std::f64::consts::FRAC_PI_4;
    Cylinder {
        pose: Pose {
            position: Vec3 {
                x: 0.0,
                y: 0.0,
                z: 0.0,
            },
            orientation: axes::orientation(h.sin(), 0.0, 0.0, h.cos()),
        },
        size: axes::size(2.0 * radius_m, width_m, 2.0 * radius_m),
        bottom_scale: 1.0,
        top_scale: 1.0,
        color,
    }
}

/// The car: the body box in the chassis frame, and each wheel (a tyre cylinder and a spoke
/// that shows its spin) in its wheel frame; with tyres, each hub's rim in its hub frame.
/// Frame-locked, so they move with the transforms.
pub fn car_entities(scene: &Scene) -> Vec<SceneEntity> {
    let v = &scene.vehicle;
    let mut body = SceneEntity::new(FRAME_CHASSIS, "chassis", true);
    let length_m = v.wheelbase_m() + 2.0 * BODY_OVERHANG_M;
    // Centred between the overhangs: from -l_r - overhang to +l_f + overhang.
    let centre_x_m = 0.5 * (v.front.cg_distance_m - v.rear.cg_distance_m);
    body.cubes.push(Cube {
        pose: Pose {
            position: axes::position(centre_x_m, 0.0, 0.0),
            orientation: Quat::IDENTITY,
        },
        size: axes::size(length_m, BODY_HEIGHT_M, BODY_WIDTH_M),
        color: BODY,
    });
    body.metadata.push(KeyValue {
        key: "note".into(),
        value: "a box around the CG standing in for the sprung mass (no collider)".into(),
    });
    let mut out = vec![body];
    let width = scene.engine.wheel_width_m;
    for axle in AxleId::BOTH {
        let r = v.axle(axle).wheel_radius_m;
        let mut e = SceneEntity::new(FRAME_WHEELS[axle as usize], axle.name(), true);
        e.cylinders.push(across_track(r, width, TYRE));
        e.cubes.push(Cube {
            pose: Pose {
                position: Vec3 {
                    x: 0.0,
                    y: 0.0,
                    z: 0.0,
                },
                orientation: Quat::IDENTITY,
            },
            size: axes::size(1.8 * r, 0.04, width + 0.02),
            color: SPOKE,
        });
        if v.axle(axle).tyre.is_some() {
            e.metadata.push(KeyValue {
                key: "note".into(),
                value: "the tyre's tread ring: it rolls on the road and spins; its hub's rim \
                        sits the tyre deflection below its centre"
                    .into(),
            });
        }
        out.push(e);
    }
    for axle in AxleId::BOTH {
        let a = v.axle(axle);
        let Some(t) = a.tyre else { continue };
        let id = format!("{}_hub", axle.name());
        let mut e = SceneEntity::new(FRAME_HUBS[axle as usize], &id, true);
        // The rim: it meets the road when the tyre deflects to the rim strike.
        let rim_radius_m = a.wheel_radius_m - t.max_deflection_m;
        e.cylinders
            .push(across_track(rim_radius_m, width + 2.0 * RIM_PROUD_M, RIM));
        e.metadata.push(KeyValue {
            key: "note".into(),
            value: format!(
                "the hub on the suspension and its rim, radius {rim_radius_m:.4} m: the wheel \
                 radius less the rim-strike deflection, {:.4} m",
                t.max_deflection_m
            ),
        });
        out.push(e);
    }
    out
}

/// The road as one scene update.
pub fn road_update(scene: &Scene) -> SceneUpdate {
    SceneUpdate {
        deletions: [],
        entities: vec![road_entity(scene)],
    }
}

/// The car as one scene update.
pub fn car_update(scene: &Scene) -> SceneUpdate {
    SceneUpdate {
        deletions: [],
        entities: car_entities(scene),
    }
}
