//! The one place where halfcar's axes become Foxglove's.
//!
//! halfcar (and Rapier) use x forward, y up, z across the track; Foxglove's 3D panel is z-up
//! with x forward and y to the left (REP-103). The map is the proper rotation `M` of +90°
//! about x: Foxglove (x, y, z) = (x, −z, y) of halfcar. It is applied to every pose as a
//! change of basis, `M ∘ T ∘ M⁻¹`: positions are rotated by `M`, and a rotation keeps its
//! angle while its axis is rotated by `M`. Body-local axes are remapped the same way, so a
//! box's halfcar half extents (x, y, z) become Foxglove sizes (x, z, y), and a Rapier cylinder
//! (axis along its local y) becomes a Foxglove cylinder (axis along its local z) with the same
//! pose, without any extra rotation. The pitch θ about halfcar's +z is therefore a rotation of
//! θ about Foxglove's −y: nose up stays nose up.

use serde::Serialize;

/// A Foxglove `Vector3` (also used for sizes).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Vec3 {
    /// Foxglove x (forward), m.
    pub x: f64,
    /// Foxglove y (left), m.
    pub y: f64,
    /// Foxglove z (up), m.
    pub z: f64,
}

/// A Foxglove `Quaternion`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Quat {
    /// Vector part, x.
    pub x: f64,
    /// Vector part, y.
    pub y: f64,
    /// Vector part, z.
    pub z: f64,
    /// Scalar part.
    pub w: f64,
}

impl Quat {
    /// No rotation.
    pub const IDENTITY: Quat = Quat {
        x: 0.0,
        y: 0.0,
        z: 0.0,
        w: 1.0,
    };
}

/// A Foxglove `Pose`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Pose {
    /// Position, m.
    pub position: Vec3,
    /// Orientation.
    pub orientation: Quat,
}

/// A halfcar point or displacement (x forward, y up, z across), m, in Foxglove's axes.
pub fn position(x_m: f64, y_m: f64, z_m: f64) -> Vec3 {
    Vec3 {
        x: x_m,
        y: -z_m,
        z: y_m,
    }
}

/// Body-local extents (halfcar x, y, z), m, as a Foxglove size (its local x, y, z).
pub fn size(x_m: f64, y_m: f64, z_m: f64) -> Vec3 {
    Vec3 {
        x: x_m,
        y: z_m,
        z: y_m,
    }
}

/// A halfcar rotation given as a unit quaternion (vector part x, y, z and scalar w), in
/// Foxglove's axes: the same angle about the rotated axis.
pub fn orientation(x: f64, y: f64, z: f64, w: f64) -> Quat {
    let v = position(x, y, z);
    Quat {
        x: v.x,
        y: v.y,
        z: v.z,
        w,
    }
}

/// A rotation of `angle_rad` about halfcar's +z (pitch, wheel spin), in Foxglove's axes.
pub fn about_z(angle_rad: f64) -> Quat {
    let (s, c) = (0.5 * angle_rad).sin_cos();
    orientation(0.0, 0.0, s, c)
}

/// A pose in the halfcar x–y plane (position and rotation about +z), in Foxglove's axes.
pub fn planar_pose(x_m: f64, y_m: f64, angle_rad: f64) -> Pose {
    Pose {
        position: position(x_m, y_m, 0.0),
        orientation: about_z(angle_rad),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rotates a Foxglove vector by a Foxglove quaternion.
    fn rotate(q: Quat, v: Vec3) -> Vec3 {
        // v' = v + 2w (u × v) + 2 u × (u × v)
        let u = [q.x, q.y, q.z];
        let v = [v.x, v.y, v.z];
        let cross = |a: [f64; 3], b: [f64; 3]| {
            [
                a[1] * b[2] - a[2] * b[1],
                a[2] * b[0] - a[0] * b[2],
                a[0] * b[1] - a[1] * b[0],
            ]
        };
        let t = cross(u, v);
        let t2 = cross(u, t);
        Vec3 {
            x: v[0] + 2.0 * q.w * t[0] + 2.0 * t2[0],
            y: v[1] + 2.0 * q.w * t[1] + 2.0 * t2[1],
            z: v[2] + 2.0 * q.w * t[2] + 2.0 * t2[2],
        }
    }

    #[test]
    fn up_is_foxglove_z_and_the_map_is_a_proper_rotation() {
        assert_eq!(
            position(0.0, 1.0, 0.0),
            Vec3 {
                x: 0.0,
                y: 0.0,
                z: 1.0
            }
        );
        assert_eq!(
            position(1.0, 0.0, 0.0),
            Vec3 {
                x: 1.0,
                y: 0.0,
                z: 0.0
            }
        );
        // x × y = z must hold after the map: M e_z = M e_x × M e_y.
        assert_eq!(
            position(0.0, 0.0, 1.0),
            Vec3 {
                x: 0.0,
                y: -1.0,
                z: 0.0
            }
        );
    }

    #[test]
    fn nose_up_pitch_lifts_the_front_in_foxglove() {
        // A point ahead of the CG rises for a positive (nose-up) pitch.
        let q = about_z(0.1);
        let p = rotate(q, position(1.0, 0.0, 0.0));
        assert!((p.z - 0.1_f64.sin()).abs() < 1e-12, "{p:?}");
        assert!((p.x - 0.1_f64.cos()).abs() < 1e-12, "{p:?}");
        assert!(p.y.abs() < 1e-12);
    }

    #[test]
    fn a_cylinder_across_the_track_points_along_foxglove_y() {
        // Rapier's log: axis along local y, rotated +90° about x (axis along halfcar z).
        let h = std::f64::consts::FRAC_PI_4;
        let q = orientation(h.sin(), 0.0, 0.0, h.cos());
        // Foxglove cylinders' axis is their local z.
        let axis = rotate(
            q,
            Vec3 {
                x: 0.0,
                y: 0.0,
                z: 1.0,
            },
        );
        assert!((axis.y.abs() - 1.0).abs() < 1e-12, "{axis:?}");
    }
}
