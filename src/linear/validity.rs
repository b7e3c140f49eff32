//! Where the linear model of a car with tyres predicts its own invalidity: a tyre force
//! below zero (the tyre would have to pull on the road: in reality the wheel leaves it) and
//! a tyre deflection beyond the rim strike (the rim would hit the road).

use super::response::LinearResponse;
use crate::series::intervals_where;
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

fn intervals(
    r: &LinearResponse,
    axle: AxleId,
    values: &[f64],
    outside: impl Fn(f64) -> bool,
    pull: bool,
) -> Vec<TyreInterval> {
    let worse = if pull { f64::min } else { f64::max };
    intervals_where(&r.t_s, values.iter().map(|&v| outside(v)))
        .into_iter()
        .map(|(start_s, end_s)| {
            let worst = r
                .t_s
                .iter()
                .zip(values)
                .filter(|(t, _)| **t >= start_s && **t <= end_s)
                .map(|(_, v)| *v)
                .reduce(worse)
                .unwrap_or(f64::NAN);
            TyreInterval {
                wheel: axle.name(),
                start_s,
                end_s,
                min_force_n: pull.then_some(worst),
                max_deflection_m: (!pull).then_some(worst),
            }
        })
        .collect()
}

/// Intervals in which a tyre force of the linear model is below zero, front then rear
/// (none for the paper's rigid wheel); `worst` is the lowest force, N.
pub fn tyre_pulls(r: &LinearResponse) -> Vec<TyreInterval> {
    AxleId::BOTH
        .into_iter()
        .flat_map(|a| intervals(r, a, r.tyre_force_n(a), |f| f < 0.0, true))
        .collect()
}

/// Intervals in which a tyre deflection of the linear model is beyond the axle's rim-strike
/// deflection, front then rear; `worst` is the largest deflection, m.
pub fn rim_strikes(r: &LinearResponse, v: &Vehicle) -> Vec<TyreInterval> {
    AxleId::BOTH
        .into_iter()
        .flat_map(|a| {
            let max = v.axle(a).tyre.map_or(f64::INFINITY, |t| t.max_deflection_m);
            intervals(r, a, r.tyre_deflection_m(a), |d| d > max, false)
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

/// The smallest force of an axle's tyre on the road over the response, N: the tyre force of
/// a car with tyres; for the paper's rigid wheel, the static load plus the suspension's
/// dynamic force, which the massless wheel hands to the road.
pub fn min_tyre_force_n(r: &LinearResponse, v: &Vehicle, axle: AxleId) -> f64 {
    let min = |x: &[f64]| x.iter().fold(f64::INFINITY, |m, v| m.min(*v));
    if r.has_tyres() {
        min(r.tyre_force_n(axle))
    } else {
        let dynamic = match axle {
            AxleId::Front => &r.front_force_n,
            AxleId::Rear => &r.rear_force_n,
        };
        v.static_load_n(axle) + min(dynamic)
    }
}

/// The largest tyre deflection of an axle over the response, m; `None` for a rigid wheel.
pub fn max_tyre_deflection_m(r: &LinearResponse, axle: AxleId) -> Option<f64> {
    r.has_tyres().then(|| {
        r.tyre_deflection_m(axle)
            .iter()
            .fold(f64::NEG_INFINITY, |m, v| m.max(*v))
    })
}
