//! Where the linear model of a car with tyres predicts its own invalidity: a tyre force
//! below zero (the tyre would have to pull on the road: in reality the wheel leaves it) and
//! a tyre deflection beyond the rim strike (the rim would hit the road).

use super::stepper::LinearSample;
use crate::series::running::Intervals;
use crate::vehicle::{AxleId, Vehicle};
use serde::Serialize;

/// An interval in which one tyre of the linear model is outside what a tyre can do.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TyreInterval {
    /// `"front"` or `"rear"`.
    pub wheel: &'static str,
    /// Start, s (the last sample before).
    pub start_s: f64,
    /// End, s (the first sample after, or the end of the run).
    pub end_s: f64,
    /// The lowest tyre force in the interval, N (an interval of pulling).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub min_force_n: Option<f64>,
    /// The largest tyre deflection in the interval, m (an interval of rim strike).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_deflection_m: Option<f64>,
}

impl TyreInterval {
    /// The worst value: the lowest force, N, or the largest deflection, m.
    pub fn worst(&self) -> f64 {
        self.min_force_n
            .or(self.max_deflection_m)
            .unwrap_or(f64::NAN)
    }
}

/// The tyre warnings of a linear response, kept sample by sample: where a tyre force is below
/// zero and where a tyre deflection is beyond the rim strike (nothing for a rigid wheel).
#[derive(Debug, Clone, PartialEq)]
pub struct TyreWatch {
    /// Each axle's rim-strike deflection, m; `None` without tyres.
    rim_strike_m: Option<[f64; 2]>,
    pulls: [Intervals; 2],
    strikes: [Intervals; 2],
}

impl TyreWatch {
    /// The watch for `v`'s tyres.
    pub fn new(v: &Vehicle) -> TyreWatch {
        let strike = |a: AxleId| v.axle(a).tyre.map(|t| t.max_deflection_m);
        let rim_strike_m = match (strike(AxleId::Front), strike(AxleId::Rear)) {
            (Some(f), Some(r)) => Some([f, r]),
            _ => None,
        };
        TyreWatch {
            rim_strike_m,
            pulls: Default::default(),
            strikes: Default::default(),
        }
    }

    /// Takes a sample.
    pub fn push(&mut self, s: &LinearSample) {
        let Some(rim) = self.rim_strike_m else {
            return;
        };
        for (w, wheel) in s.wheels.iter().enumerate() {
            let (f, d) = (wheel.tyre_force_n, wheel.tyre_deflection_m);
            self.pulls[w].push(s.t_s, f, f < 0.0, f64::min);
            self.strikes[w].push(s.t_s, d, d > rim[w], f64::max);
        }
    }

    /// Intervals of a tyre force below zero, front then rear; `worst` is the lowest force, N.
    pub fn pulls(&self) -> Vec<TyreInterval> {
        intervals(&self.pulls, true)
    }

    /// Intervals of a tyre deflection beyond the rim strike, front then rear; `worst` is the
    /// largest deflection, m.
    pub fn rim_strikes(&self) -> Vec<TyreInterval> {
        intervals(&self.strikes, false)
    }
}

fn intervals(of: &[Intervals; 2], pull: bool) -> Vec<TyreInterval> {
    AxleId::BOTH
        .into_iter()
        .flat_map(|a| {
            of[a as usize]
                .finish()
                .into_iter()
                .map(move |(start_s, end_s, worst)| TyreInterval {
                    wheel: a.name(),
                    start_s,
                    end_s,
                    min_force_n: pull.then_some(worst),
                    max_deflection_m: (!pull).then_some(worst),
                })
        })
        .collect()
}

/// The reasons, in words, that these intervals give against the linear model.
pub fn reasons(pulls: &[TyreInterval], strikes: &[TyreInterval], v: &Vehicle) -> Vec<String> {
    let pull = pulls.iter().map(|p| {
        format!(
            "linear model: {} tyre force < 0 at {:.2}–{:.2} s (down to {:.0} N): the tyre would pull on the road",
            p.wheel, p.start_s, p.end_s, p.worst()
        )
    });
    let strike = strikes.iter().map(|s| {
        let axle = if s.wheel == "front" {
            AxleId::Front
        } else {
            AxleId::Rear
        };
        let max = v.axle(axle).tyre.map_or(f64::NAN, |t| t.max_deflection_m);
        format!(
            "linear model: {} tyre deflection {:.1} mm > {:.1} mm (rim strike) at {:.2}–{:.2} s",
            s.wheel,
            s.worst() * 1e3,
            max * 1e3,
            s.start_s,
            s.end_s
        )
    });
    pull.chain(strike).collect()
}
