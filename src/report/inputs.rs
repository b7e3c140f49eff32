//! The scene's input in words: what the linear model is fed and what the engine drives over.
//!
//! A pulse (the paper's input) is prescribed at the linear model's wheel centres, the rear
//! `rear_lag_s` after the front. The engine has no prescribed input: it drives over the pulse
//! as a road shape, a half sine of the pulse's height and V·π/ω long, which its rear wheel
//! meets wheelbase/V after the front. For the paper's scene that is a 0.4 m high, 0.2 m long
//! spike met 0.241 s apart, against a 0.280 s prescribed lag; the report says both where it
//! gives either number.

use crate::road::Shape;
use crate::scene::{Obstacle, Scene};

/// A pulse as each model meets it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct PulseRoad {
    /// Height of the pulse and of the engine's road shape, m.
    pub height_m: f64,
    /// Length of the engine's road shape, m.
    pub length_m: f64,
    /// Where the road shape begins along the track, m.
    pub at_m: f64,
    /// The rear input's lag prescribed to the linear model, s.
    pub prescribed_lag_s: f64,
    /// When the engine's rear wheel meets the shape after the front: wheelbase / V, s.
    pub road_lag_s: f64,
}

/// The scene's first pulse as each model meets it; `None` without a pulse or at rest (where
/// the engine has no road shape for it).
pub(super) fn pulse_road(s: &Scene) -> Option<PulseRoad> {
    let v = s.run.speed_m_s();
    s.obstacles.iter().find_map(|o| match (o, o.shape(v)) {
        (
            Obstacle::Pulse { rear_lag_s, .. },
            Some(Shape::HalfSine {
                start_s_m,
                height_m,
                length_m,
            }),
        ) => Some(PulseRoad {
            height_m,
            length_m,
            at_m: start_s_m,
            prescribed_lag_s: *rear_lag_s,
            road_lag_s: s.vehicle.wheelbase_m() / v,
        }),
        _ => None,
    })
}

impl PulseRoad {
    /// "a road spike 0.4 m high and 0.2 m long at 2.78 m".
    pub fn spike(&self) -> String {
        format!(
            "a road spike {:.3} m high and {:.3} m long at {:.2} m",
            self.height_m, self.length_m, self.at_m
        )
    }

    /// The two lags side by side, for the places that give one of them.
    pub fn lags(&self) -> String {
        format!(
            "the linear model gets the rear pulse {:.3} s after the front, as prescribed; the engine's rear wheel meets the road spike wheelbase/V = {:.3} s after the front",
            self.prescribed_lag_s, self.road_lag_s
        )
    }
}
