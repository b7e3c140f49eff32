//! The linear model's road inputs: sampled heights and rates under each axle, from a scene's
//! road or from measured wheel paths.
//!
//! For the paper's rigid wheel the input is the wheel-centre height; for a car with tyres it
//! is the road under the tyre: in both cases the envelope of a rigid circle of the wheel's
//! radius rolling over the surface ([`Envelope`]), since the tyre's deflection is the model's
//! own state.

use super::response::ResponseError;
use crate::road::envelope::Envelope;
use crate::scene::{Obstacle, Scene};
use crate::vehicle::AxleId;

/// Road inputs under each axle (the wheel centres of a rigid wheel), sampled at t_k = k·dt,
/// k = 0..=steps.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct WheelInputs {
    /// Sample times, s.
    pub t_s: Vec<f64>,
    /// Front wheel-centre rise above its flat-ground height, m.
    pub front_m: Vec<f64>,
    /// Rear wheel-centre rise, m.
    pub rear_m: Vec<f64>,
    /// d/dt of `front_m`, m/s.
    pub front_rate_m_s: Vec<f64>,
    /// d/dt of `rear_m`, m/s.
    pub rear_rate_m_s: Vec<f64>,
}

impl WheelInputs {
    /// Number of samples (steps + 1).
    pub fn len(&self) -> usize {
        self.t_s.len()
    }

    /// True when there are no samples.
    pub fn is_empty(&self) -> bool {
        self.t_s.is_empty()
    }

    /// Inputs from sampled heights alone (for example measured wheel paths), with
    /// t_k = k·`timestep_s`. The rates are those of the first-order hold the solver applies:
    /// the mean of the slopes of the two neighbouring intervals (one-sided at the ends).
    pub fn from_heights(timestep_s: f64, front_m: Vec<f64>, rear_m: Vec<f64>) -> WheelInputs {
        let n = front_m.len().min(rear_m.len());
        let rate = |y: &[f64]| -> Vec<f64> {
            (0..n)
                .map(|k| match (k, n) {
                    (_, 1) => 0.0,
                    (0, _) => (y[1] - y[0]) / timestep_s,
                    (k, n) if k == n - 1 => (y[k] - y[k - 1]) / timestep_s,
                    (k, _) => (y[k + 1] - y[k - 1]) / (2.0 * timestep_s),
                })
                .collect()
        };
        WheelInputs {
            t_s: (0..n).map(|k| k as f64 * timestep_s).collect(),
            front_rate_m_s: rate(&front_m[..n]),
            rear_rate_m_s: rate(&rear_m[..n]),
            front_m: front_m[..n].to_vec(),
            rear_m: rear_m[..n].to_vec(),
        }
    }
}

/// The paper's pulse at time `t_s`: A·sin(ω(t − start)) for 0 ≤ t − start ≤ π/ω, else 0;
/// returns (height m, rate m/s).
pub fn pulse_at(amplitude_m: f64, omega_rad_s: f64, start_s: f64, t_s: f64) -> (f64, f64) {
    let tau = t_s - start_s;
    if (0.0..=std::f64::consts::PI / omega_rad_s).contains(&tau) {
        let (s, c) = (omega_rad_s * tau).sin_cos();
        (amplitude_m * s, amplitude_m * omega_rad_s * c)
    } else {
        (0.0, 0.0)
    }
}

/// The road inputs of a scene at its timestep, t_k = k·dt for k = 0..=steps.
///
/// - Pulses are prescribed at the wheel centres (under the tyres of a car with tyres), the
///   rear `rear_lag_s` after the front.
/// - Geometric obstacles give the envelope of a rigid wheel of each axle's radius
///   ([`Envelope`]); the front centre is at s = V·t, the rear at s = V·t − wheelbase. The
///   rate is V times the envelope's slope.
/// - Several obstacles: the geometric road is one surface (see [`crate::road::Road`]), and
///   pulses add to its envelope.
pub fn road_inputs(scene: &Scene) -> Result<WheelInputs, ResponseError> {
    let n = scene.run.steps() + 1;
    let dt = scene.run.timestep_s;
    let v = scene.run.speed_m_s();
    let wheelbase = scene.vehicle.wheelbase_m();
    let t_s: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
    let mut inputs = WheelInputs {
        front_m: vec![0.0; n],
        rear_m: vec![0.0; n],
        front_rate_m_s: vec![0.0; n],
        rear_rate_m_s: vec![0.0; n],
        t_s,
    };
    let shapes = scene.geometric_shapes();
    if !shapes.is_empty() {
        for (axle, offset) in [(AxleId::Front, 0.0), (AxleId::Rear, -wheelbase)] {
            let env = Envelope::new(&shapes, scene.vehicle.axle(axle).wheel_radius_m)?;
            let (h, r) = match axle {
                AxleId::Front => (&mut inputs.front_m, &mut inputs.front_rate_m_s),
                AxleId::Rear => (&mut inputs.rear_m, &mut inputs.rear_rate_m_s),
            };
            for k in 0..n {
                let s = env.support(v * inputs.t_s[k] + offset);
                h[k] = s.rise_m;
                r[k] = v * s.slope;
            }
        }
    }
    for o in &scene.obstacles {
        if let Obstacle::Pulse {
            amplitude_m,
            omega_rad_s,
            start_s,
            rear_lag_s,
        } = *o
        {
            for k in 0..n {
                let t = inputs.t_s[k];
                let (hf, rf) = pulse_at(amplitude_m, omega_rad_s, start_s, t);
                let (hr, rr) = pulse_at(amplitude_m, omega_rad_s, start_s + rear_lag_s, t);
                inputs.front_m[k] += hf;
                inputs.front_rate_m_s[k] += rf;
                inputs.rear_m[k] += hr;
                inputs.rear_rate_m_s[k] += rr;
            }
        }
    }
    Ok(inputs)
}
