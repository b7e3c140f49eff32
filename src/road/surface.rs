//! The road's surface height along a path that moves slowly, at the cost of the shapes near
//! it: [`Road::height_m`] sums every shape, which a step loop on a road of thousands of
//! obstacles cannot afford.

use super::index::ProfileIndex;
use super::{Road, Shape};

/// Half-width of the window whose shapes are kept at hand, m.
const WINDOW_M: f64 = 2.0;

/// A road's surface height, the shapes near the last query kept at hand.
#[derive(Debug, Clone)]
pub(crate) struct Surface {
    profile: ProfileIndex,
    solids: ProfileIndex,
    /// The window [lo, hi] the lists below hold the shapes of, m.
    window: (f64, f64),
    near_profile: Vec<usize>,
    near_solids: Vec<usize>,
}

impl Surface {
    /// The surface of `road`.
    pub(crate) fn new(road: &Road) -> Surface {
        let (solids, profile): (Vec<Shape>, Vec<Shape>) = road
            .shapes
            .iter()
            .cloned()
            .partition(|s| matches!(s, Shape::Circle { .. }));
        Surface {
            profile: ProfileIndex::new(profile),
            solids: ProfileIndex::new(solids),
            window: (f64::INFINITY, f64::NEG_INFINITY),
            near_profile: Vec::new(),
            near_solids: Vec::new(),
        }
    }

    /// Brings the window of shapes at hand to cover `s_m`.
    fn cover(&mut self, s_m: f64) {
        if !(self.window.0..=self.window.1).contains(&s_m) {
            let (lo, hi) = (s_m - WINDOW_M, s_m + WINDOW_M);
            self.near_profile = self.profile.contributing(lo, hi);
            self.near_solids = self.solids.overlapping(lo, hi);
            self.window = (lo, hi);
        }
    }

    /// Height of the profile alone (every shape but the logs) at `s_m`, m.
    pub(crate) fn profile_m(&mut self, s_m: f64) -> f64 {
        self.cover(s_m);
        let shapes = self.profile.shapes();
        let profile = self.near_profile.iter().map(|&i| shapes[i].height_m(s_m));
        profile.fold(0.0, |sum, h| sum + h)
    }

    /// Surface height at `s_m`, m: what [`Road::height_m`] gives, to the bit.
    pub(crate) fn height_m(&mut self, s_m: f64) -> f64 {
        let profile = self.profile_m(s_m);
        let solids = self.solids.shapes();
        let in_extent = |&&i: &&usize| {
            let (a, b) = solids[i].extent_s_m();
            s_m >= a && s_m <= b
        };
        let solid = self
            .near_solids
            .iter()
            .filter(in_extent)
            .map(|&i| solids[i].height_m(s_m))
            .fold(f64::NEG_INFINITY, f64::max);
        if solid.is_finite() {
            profile.max(solid)
        } else {
            profile
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_surface_is_the_roads_height() {
        let road = Road {
            shapes: vec![
                Shape::Haversine {
                    start_s_m: 1.0,
                    height_m: 0.05,
                    length_m: 2.0,
                },
                Shape::Circle {
                    centre_s_m: 2.0,
                    radius_m: 0.2,
                },
                Shape::Step {
                    start_s_m: 4.0,
                    height_m: -0.06,
                },
                Shape::Circle {
                    centre_s_m: 9.0,
                    radius_m: 0.1,
                },
            ],
        };
        let mut surface = Surface::new(&road);
        // Forward, then back: the window moves both ways.
        for k in (0..2400).chain((0..2400).rev()) {
            let s = -1.0 + k as f64 * 0.005;
            assert_eq!(
                surface.height_m(s).to_bits(),
                road.height_m(s).to_bits(),
                "{s}"
            );
        }
    }
}
