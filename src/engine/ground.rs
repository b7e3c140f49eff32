//! The road as Rapier colliders, and the wheel-to-road gap used for lift-off.
//!
//! The colliders are built at world x = road coordinate s (the front tyre's contact point at
//! t = 0 is at x = 0; the car moves toward +x); the engine later moves them back with their
//! car's floating origin ([`crate::engine::REBASE_AT_M`]). The road is built from three
//! kinds of pieces:
//!
//! - the *level* (flat ground, raised by steps and ramps, lowered inside potholes) as
//!   cuboids whose tops are the level, so steps and pothole walls are exact vertical faces;
//! - each smooth profile (bump, washboard, ramp, the pulse's half sine, a sampled profile) as
//!   a heightfield over its extent, standing on the level at its start, with
//!   `FIX_INTERNAL_EDGES` so a wheel feels no ghost bumps at triangle seams; under a sampled
//!   profile that dips below the level, the level cuboid is lowered out of its way;
//! - each log as a cylinder lying across the track (axis along z), resting on the level.
//!
//! A smooth profile that overlaps a step or a pothole stands on the level at its start; the
//! scenes do not combine them.

use crate::road::surface::Surface;
use crate::road::{Road, Shape};
use crate::scene::Scene;
use rapier3d::prelude::*;

/// Road beyond the car's path at each end, m.
const ROAD_MARGIN_M: f64 = 10.0;

/// Where the road's last shape ends along the track, m (0 for a flat road).
pub fn road_end_s_m(road: &Road) -> f64 {
    road.shapes
        .iter()
        .map(|s| s.extent_s_m().1)
        .fold(0.0_f64, f64::max)
}

/// The colliders of a scene's road ([`colliders`]) over the stretch its car can reach: from
/// behind the rear wheel at the start to past the front wheel at the end of the run or of
/// the last obstacle, whichever is further, with `ROAD_MARGIN_M` at each end. The engine
/// and the recording both draw exactly these.
pub fn scene_colliders(scene: &Scene, road: &Road) -> Vec<Collider> {
    let v = &scene.vehicle;
    let travel_m = scene.run.speed_m_s() * scene.run.duration_s;
    let x_min = -v.wheelbase_m() - v.rear.wheel_radius_m - ROAD_MARGIN_M;
    let x_max = travel_m.max(road_end_s_m(road)) + v.front.wheel_radius_m + ROAD_MARGIN_M;
    colliders(road, x_min, x_max, scene.engine.friction as f32)
}

/// Half width of the road across the track (z), m.
const ROAD_HALF_WIDTH_M: f32 = 1.0;
/// Thickness of the level cuboids below their top, m.
const LEVEL_THICKNESS_M: f64 = 1.0;
/// Largest heightfield cell along the track, m.
const MAX_CELL_M: f64 = 0.01;
/// Fewest heightfield cells per profile.
const MIN_CELLS: usize = 64;
/// Most heightfield cells per profile (memory bound on very long washboards).
const MAX_CELLS: usize = 2_000_000;

/// The level of the road at `s_m`, m: steps and finished ramps raise it, potholes lower it.
pub fn level_m(road: &Road, s_m: f64) -> f64 {
    road.shapes
        .iter()
        .map(|shape| match *shape {
            Shape::Step { .. } | Shape::Pothole { .. } => shape.height_m(s_m),
            Shape::Ramp {
                start_s_m,
                height_m,
                length_m,
            } if s_m >= start_s_m + length_m => height_m,
            _ => 0.0,
        })
        .sum()
}

/// How far below the level a sampled profile (random road, measured profile) covering
/// `s_m` reaches, m (≥ 0, with a 1 mm margin when it dips at all): the level cuboid under it
/// is lowered by this much, so that the profile's heightfield, not the cuboid, is the road.
fn sampled_depth_m(road: &Road, s_m: f64) -> f64 {
    road.shapes
        .iter()
        .filter_map(|shape| match shape {
            Shape::Samples { heights, .. } => {
                let (a, b) = shape.extent_s_m();
                let low = heights.iter().fold(0.0f64, |m, &h| m.min(h));
                (s_m > a && s_m < b && low < 0.0).then_some(1e-3 - low)
            }
            _ => None,
        })
        .sum()
}

/// Height of the road's profile (everything but logs: level plus smooth profiles) at `s_m`, m.
pub fn profile_m(road: &Road, s_m: f64) -> f64 {
    road.shapes
        .iter()
        .filter(|s| !matches!(s, Shape::Circle { .. }))
        .map(|s| s.height_m(s_m))
        .sum()
}

/// Builds the road colliders over world x in `[x_min, x_max]` with the given friction.
/// Returns the colliders in a fixed order (level pieces, profiles, logs).
pub fn colliders(road: &Road, x_min: f64, x_max: f64, friction: f32) -> Vec<Collider> {
    let mut out: Vec<Collider> = level_pieces(road, x_min, x_max)
        .into_iter()
        .map(|(a, b, level)| level_collider(a, b, level, friction))
        .collect();
    out.extend(
        road.shapes
            .iter()
            .filter_map(|shape| profile_collider(road, shape, friction)),
    );
    out.extend(
        road.shapes
            .iter()
            .filter_map(|shape| log_collider(road, shape, friction)),
    );
    out
}

/// Where the level may change over `[x_min, x_max]`, m: the ends, steps, pothole edges, the
/// ends of ramps and of sampled profiles; sorted, without duplicates.
fn level_cuts(road: &Road, x_min: f64, x_max: f64) -> Vec<f64> {
    let mut cuts = vec![x_min, x_max];
    for shape in &road.shapes {
        match *shape {
            Shape::Step { start_s_m, .. } => cuts.push(start_s_m),
            Shape::Pothole {
                start_s_m,
                length_m,
                ..
            } => {
                cuts.push(start_s_m);
                cuts.push(start_s_m + length_m);
            }
            Shape::Ramp {
                start_s_m,
                length_m,
                ..
            } => cuts.push(start_s_m + length_m),
            Shape::Samples { .. } => {
                let (a, b) = shape.extent_s_m();
                cuts.push(a);
                cuts.push(b);
            }
            _ => {}
        }
    }
    cuts.retain(|c| *c >= x_min && *c <= x_max);
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    cuts
}

/// The level over `[x_min, x_max]` as (start, end, level) pieces, m, neighbouring intervals
/// of equal level merged.
fn level_pieces(road: &Road, x_min: f64, x_max: f64) -> Vec<(f64, f64, f64)> {
    let mut pieces: Vec<(f64, f64, f64)> = Vec::new();
    for w in level_cuts(road, x_min, x_max).windows(2) {
        let (a, b) = (w[0], w[1]);
        if b - a <= 0.0 {
            continue;
        }
        let level = level_m(road, 0.5 * (a + b)) - sampled_depth_m(road, 0.5 * (a + b));
        match pieces.last_mut() {
            Some(last) if last.2 == level && last.1 == a => last.1 = b,
            _ => pieces.push((a, b, level)),
        }
    }
    pieces
}

/// A cuboid from `a` to `b` along the track whose top is at `level`, m.
fn level_collider(a: f64, b: f64, level: f64, friction: f32) -> Collider {
    ColliderBuilder::cuboid(
        (0.5 * (b - a)) as f32,
        (0.5 * LEVEL_THICKNESS_M) as f32,
        ROAD_HALF_WIDTH_M,
    )
    .translation(Vector::new(
        (0.5 * (a + b)) as f32,
        (level - 0.5 * LEVEL_THICKNESS_M) as f32,
        0.0,
    ))
    .friction(friction)
    .build()
}

/// A smooth profile's heightfield over its extent, standing on the level at its start;
/// `None` for other shapes and empty extents.
fn profile_collider(road: &Road, shape: &Shape, friction: f32) -> Option<Collider> {
    let (start, end) = shape.extent_s_m();
    let smooth = matches!(
        shape,
        Shape::Haversine { .. }
            | Shape::HalfSine { .. }
            | Shape::Washboard { .. }
            | Shape::Ramp { .. }
            | Shape::Samples { .. }
    );
    if !smooth || end <= start {
        return None;
    }
    let length = end - start;
    let cells = ((length / MAX_CELL_M).ceil() as usize).clamp(MIN_CELLS, MAX_CELLS);
    let base = level_m(road, start - 1e-9);
    let heights = Array2::from_fn(2, cells + 1, |_, j| {
        let s = start + length * j as f64 / cells as f64;
        shape.height_m(s) as f32
    });
    Some(
        ColliderBuilder::heightfield_with_flags(
            heights,
            Vector::new(length as f32, 1.0, 2.0 * ROAD_HALF_WIDTH_M),
            HeightFieldFlags::FIX_INTERNAL_EDGES,
        )
        .translation(Vector::new((start + 0.5 * length) as f32, base as f32, 0.0))
        .friction(friction)
        .build(),
    )
}

/// A log's cylinder lying across the track, resting on the level; `None` for other shapes.
fn log_collider(road: &Road, shape: &Shape, friction: f32) -> Option<Collider> {
    let Shape::Circle {
        centre_s_m,
        radius_m,
    } = *shape
    else {
        return None;
    };
    let base = level_m(road, centre_s_m);
    Some(
        ColliderBuilder::cylinder(ROAD_HALF_WIDTH_M, radius_m as f32)
            .rotation(Vector::new(std::f32::consts::FRAC_PI_2, 0.0, 0.0))
            .translation(Vector::new(
                centre_s_m as f32,
                (base + radius_m) as f32,
                0.0,
            ))
            .friction(friction)
            .build(),
    )
}

/// The road as the lift-off check measures a wheel's gap to it: the surface indexed along the
/// road, and each log's centre, radius and the height of its axis, sorted along the road.
pub(super) struct GapGauge {
    surface: Surface,
    /// (centre along the road m, radius m, axis height m).
    logs: Vec<(f64, f64, f64)>,
    max_log_radius_m: f64,
}

impl GapGauge {
    pub(super) fn new(road: &Road) -> GapGauge {
        let mut logs: Vec<(f64, f64, f64)> = road
            .shapes
            .iter()
            .filter_map(|shape| match *shape {
                Shape::Circle {
                    centre_s_m,
                    radius_m,
                } => Some((centre_s_m, radius_m, level_m(road, centre_s_m) + radius_m)),
                _ => None,
            })
            .collect();
        logs.sort_by(|a, b| a.0.total_cmp(&b.0));
        GapGauge {
            surface: Surface::new(road),
            max_log_radius_m: logs.iter().fold(0.0, |m, l| f64::max(m, l.1)),
            logs,
        }
    }

    /// Shortest distance, m, between a wheel (circle of `radius_m` centred at world (`x_m`,
    /// `y_m`)) and the road surface: the level and profiles sampled across the wheel's width,
    /// and each log as its circle. Negative when they overlap.
    pub(super) fn gap_m(&mut self, x_m: f64, y_m: f64, radius_m: f64) -> f64 {
        const SAMPLES: usize = 64;
        let mut gap = f64::INFINITY;
        let span = 1.5 * radius_m;
        for i in 0..=SAMPLES {
            let s = x_m - span + 2.0 * span * i as f64 / SAMPLES as f64;
            let h = self.surface.profile_m(s);
            let d = if h >= y_m {
                -(h - y_m) - radius_m
            } else {
                ((s - x_m).powi(2) + (y_m - h).powi(2)).sqrt() - radius_m
            };
            gap = gap.min(d);
        }
        // Only a log whose centre is within gap + r + R along the road can be nearer.
        let reach = gap + radius_m + self.max_log_radius_m;
        let first = self.logs.partition_point(|l| l.0 < x_m - reach);
        for &(centre_s_m, r_log, cy) in self.logs[first..].iter().take_while(|l| l.0 <= x_m + reach)
        {
            let d = ((x_m - centre_s_m).powi(2) + (y_m - cy).powi(2)).sqrt() - r_log - radius_m;
            gap = gap.min(d);
        }
        gap
    }
}
