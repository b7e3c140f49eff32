//! The road as geometry, in road coordinates: `s` is the distance along the track, m, from the
//! front tyre's contact point at t = 0; heights are m above the flat ground.
//!
//! Every obstacle but the log is a height profile h(s). The log is a solid cylinder resting on
//! the ground, which is not a height function where a small wheel meets its lower half, so it
//! keeps its own exact geometry ([`Shape::Circle`]). Nothing here knows of scenes; the
//! scene module turns obstacles into shapes.

pub mod envelope;
mod index;
pub mod profile;
pub mod random;
pub(crate) mod surface;

use std::sync::Arc;

/// One obstacle as geometry along the track.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// A solid circle (the log's cross-section) of `radius_m`, centre at (`centre_s_m`, radius).
    Circle {
        /// Centre along the track, m.
        centre_s_m: f64,
        /// Radius, m.
        radius_m: f64,
    },
    /// A haversine bump h/2·(1 − cos 2π(s − start)/L).
    Haversine {
        /// Where the shape begins along the track, m.
        start_s_m: f64,
        /// Height, m.
        height_m: f64,
        /// Length along the track, m.
        length_m: f64,
    },
    /// A half sine h·sin(π(s − start)/L) (the pulse's road equivalent).
    HalfSine {
        /// Where the shape begins along the track, m.
        start_s_m: f64,
        /// Height, m.
        height_m: f64,
        /// Length along the track, m.
        length_m: f64,
    },
    /// A vertical step of `height_m` (negative = down) at `start_s_m`, level after.
    Step {
        /// Where the shape begins along the track, m.
        start_s_m: f64,
        /// Height, m; negative for a step down.
        height_m: f64,
    },
    /// A rectangular hole `depth_m` deep from `start_s_m` for `length_m`.
    Pothole {
        /// Where the shape begins along the track, m.
        start_s_m: f64,
        /// Depth below the level, m.
        depth_m: f64,
        /// Length along the track, m.
        length_m: f64,
    },
    /// A linear rise of `height_m` over `length_m`, level after.
    Ramp {
        /// Where the shape begins along the track, m.
        start_s_m: f64,
        /// Height, m.
        height_m: f64,
        /// Length along the track, m.
        length_m: f64,
    },
    /// `count` waves A·(1 − cos 2π(s − start)/λ).
    Washboard {
        /// Where the shape begins along the track, m.
        start_s_m: f64,
        /// Amplitude A, m.
        amplitude_m: f64,
        /// Wavelength λ, m.
        wavelength_m: f64,
        /// Number of waves.
        count: u32,
    },
    /// A sampled profile: `heights[j]` at `start_s_m + j·dx_m`, linear between samples, 0
    /// outside (random roads and measured profiles).
    Samples {
        /// Where the shape begins along the track, m.
        start_s_m: f64,
        /// Sample spacing, m.
        dx_m: f64,
        /// Heights, m, one per sample.
        heights: Arc<[f64]>,
    },
}

impl Shape {
    /// Where the shape begins and ends along the track, m. A step and a ramp end where
    /// their change is complete.
    pub fn extent_s_m(&self) -> (f64, f64) {
        match *self {
            Shape::Circle {
                centre_s_m,
                radius_m,
            } => (centre_s_m - radius_m, centre_s_m + radius_m),
            Shape::Haversine {
                start_s_m,
                length_m,
                ..
            }
            | Shape::HalfSine {
                start_s_m,
                length_m,
                ..
            }
            | Shape::Pothole {
                start_s_m,
                length_m,
                ..
            }
            | Shape::Ramp {
                start_s_m,
                length_m,
                ..
            } => (start_s_m, start_s_m + length_m),
            Shape::Step { start_s_m, .. } => (start_s_m, start_s_m),
            Shape::Washboard {
                start_s_m,
                wavelength_m,
                count,
                ..
            } => (start_s_m, start_s_m + wavelength_m * count as f64),
            Shape::Samples {
                start_s_m,
                dx_m,
                ref heights,
            } => (
                start_s_m,
                start_s_m + dx_m * heights.len().saturating_sub(1) as f64,
            ),
        }
    }

    /// Height of the top surface at `s_m`, m (for the circle: its upper half, 0 outside).
    pub fn height_m(&self, s_m: f64) -> f64 {
        use std::f64::consts::{PI, TAU};
        let inside = |u: f64, l: f64| (0.0..=l).contains(&u);
        match *self {
            Shape::Circle {
                centre_s_m,
                radius_m: r,
            } => {
                let dx = s_m - centre_s_m;
                let top = || r + (r * r - dx * dx).sqrt();
                if dx.abs() <= r {
                    top()
                } else {
                    0.0
                }
            }
            Shape::Haversine {
                start_s_m,
                height_m: h,
                length_m: l,
            } => {
                let u = s_m - start_s_m;
                let wave = || h / 2.0 * (1.0 - (TAU * u / l).cos());
                if inside(u, l) {
                    wave()
                } else {
                    0.0
                }
            }
            Shape::HalfSine {
                start_s_m,
                height_m: h,
                length_m: l,
            } => {
                let u = s_m - start_s_m;
                if inside(u, l) {
                    h * (PI * u / l).sin()
                } else {
                    0.0
                }
            }
            Shape::Step {
                start_s_m,
                height_m,
            } => {
                if s_m >= start_s_m {
                    height_m
                } else {
                    0.0
                }
            }
            Shape::Pothole {
                start_s_m,
                depth_m,
                length_m,
            } => {
                let u = s_m - start_s_m;
                if u > 0.0 && u < length_m {
                    -depth_m
                } else {
                    0.0
                }
            }
            Shape::Ramp {
                start_s_m,
                height_m: h,
                length_m: l,
            } => {
                let u = s_m - start_s_m;
                if u <= 0.0 {
                    0.0
                } else if u >= l {
                    h
                } else {
                    h * u / l
                }
            }
            Shape::Washboard {
                start_s_m,
                amplitude_m: a,
                wavelength_m: l,
                count,
            } => {
                let u = s_m - start_s_m;
                let wave = || a * (1.0 - (TAU * u / l).cos());
                if inside(u, l * count as f64) {
                    wave()
                } else {
                    0.0
                }
            }
            Shape::Samples {
                start_s_m,
                dx_m,
                ref heights,
            } => sampled_height_m(heights, (s_m - start_s_m) / dx_m),
        }
    }
}

/// A sampled profile at `u` samples from its start: linear between samples, 0 outside.
fn sampled_height_m(heights: &[f64], u: f64) -> f64 {
    let last = heights.len().saturating_sub(1);
    if !(u >= 0.0 && u <= last as f64) || heights.is_empty() {
        return 0.0;
    }
    let j = (u.floor() as usize).min(last.saturating_sub(1));
    let f = u - j as f64;
    if last == 0 {
        heights[0]
    } else {
        heights[j] + f * (heights[j + 1] - heights[j])
    }
}

/// A whole road: flat ground plus its shapes.
#[derive(Debug, Clone, PartialEq)]
pub struct Road {
    /// The shapes, in order.
    pub shapes: Vec<Shape>,
}

impl Road {
    /// Surface height at `s_m`, m: the profile shapes add; a log stands on top of them as
    /// the higher of the two.
    pub fn height_m(&self, s_m: f64) -> f64 {
        let mut profile = 0.0;
        let mut solid = f64::NEG_INFINITY;
        for shape in &self.shapes {
            match shape {
                Shape::Circle { .. } => {
                    let (a, b) = shape.extent_s_m();
                    if s_m >= a && s_m <= b {
                        solid = solid.max(shape.height_m(s_m));
                    }
                }
                _ => profile += shape.height_m(s_m),
            }
        }
        if solid.is_finite() {
            profile.max(solid)
        } else {
            profile
        }
    }
}
