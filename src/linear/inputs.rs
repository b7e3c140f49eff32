//! The linear model's road inputs: sampled heights and rates under each axle, from a scene's
//! road or from measured wheel paths.
//!
//! For the paper's rigid wheel the input is the wheel-centre height; for a car with tyres it
//! is the road under the tyre: in both cases the envelope of a rigid circle of the wheel's
//! radius rolling over the surface ([`Envelope`]), since the tyre's deflection is the model's
//! own state.

use super::error::ResponseError;
use super::stepper::InputSample;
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

    /// Sample `k`.
    pub fn sample(&self, k: usize) -> InputSample {
        InputSample {
            t_s: self.t_s[k],
            height_m: [self.front_m[k], self.rear_m[k]],
            rate_m_s: [self.front_rate_m_s[k], self.rear_rate_m_s[k]],
        }
    }

    /// Appends a sample.
    pub fn push(&mut self, u: &InputSample) {
        self.t_s.push(u.t_s);
        self.front_m.push(u.height_m[0]);
        self.rear_m.push(u.height_m[1]);
        self.front_rate_m_s.push(u.rate_m_s[0]);
        self.rear_rate_m_s.push(u.rate_m_s[1]);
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

/// The road inputs of a scene at its timestep, t_k = k·dt for k = 0..=steps
/// ([`RoadSampler`] at every sample).
pub fn road_inputs(scene: &Scene) -> Result<WheelInputs, ResponseError> {
    let sampler = RoadSampler::new(scene)?;
    let n = scene.run.steps() + 1;
    let mut inputs = WheelInputs {
        t_s: Vec::with_capacity(n),
        front_m: Vec::with_capacity(n),
        rear_m: Vec::with_capacity(n),
        front_rate_m_s: Vec::with_capacity(n),
        rear_rate_m_s: Vec::with_capacity(n),
    };
    for k in 0..n {
        inputs.push(&sampler.at(k));
    }
    Ok(inputs)
}

/// A scene's road inputs one sample at a time.
///
/// - Pulses are prescribed at the wheel centres (under the tyres of a car with tyres), the
///   rear `rear_lag_s` after the front.
/// - Geometric obstacles give the envelope of a rigid wheel of each axle's radius
///   ([`Envelope`]); the front centre is at s = V·t, the rear at s = V·t − wheelbase. The
///   rate is V times the envelope's slope.
/// - Several obstacles: the geometric road is one surface (see [`crate::road::Road`]), and
///   pulses add to its envelope.
#[derive(Debug, Clone)]
pub struct RoadSampler {
    timestep_s: f64,
    speed_m_s: f64,
    /// Each axle's envelope and its offset along the road, m (none without geometry).
    envelopes: Option<[(Envelope, f64); 2]>,
    /// (amplitude m, ω rad/s, start s, rear lag s) of each pulse.
    pulses: Vec<(f64, f64, f64, f64)>,
}

impl RoadSampler {
    /// The sampler of `scene`'s road at its timestep and speed.
    pub fn new(scene: &Scene) -> Result<RoadSampler, ResponseError> {
        let shapes = scene.geometric_shapes();
        let wheelbase = scene.vehicle.wheelbase_m();
        let envelope =
            |axle: AxleId| Envelope::new(&shapes, scene.vehicle.axle(axle).wheel_radius_m);
        let envelopes = if shapes.is_empty() {
            None
        } else {
            Some([
                (envelope(AxleId::Front)?, 0.0),
                (envelope(AxleId::Rear)?, -wheelbase),
            ])
        };
        let pulses = scene
            .obstacles
            .iter()
            .filter_map(|o| match *o {
                Obstacle::Pulse {
                    amplitude_m,
                    omega_rad_s,
                    start_s,
                    rear_lag_s,
                } => Some((amplitude_m, omega_rad_s, start_s, rear_lag_s)),
                _ => None,
            })
            .collect();
        Ok(RoadSampler {
            timestep_s: scene.run.timestep_s,
            speed_m_s: scene.run.speed_m_s(),
            envelopes,
            pulses,
        })
    }

    /// The inputs at sample `k` (t = k·dt).
    pub fn at(&self, k: usize) -> InputSample {
        let t = k as f64 * self.timestep_s;
        let v = self.speed_m_s;
        let mut u = InputSample {
            t_s: t,
            ..InputSample::default()
        };
        if let Some(envelopes) = &self.envelopes {
            for (w, (env, offset)) in envelopes.iter().enumerate() {
                let s = env.support(v * t + offset);
                u.height_m[w] = s.rise_m;
                u.rate_m_s[w] = v * s.slope;
            }
        }
        for &(amplitude_m, omega_rad_s, start_s, rear_lag_s) in &self.pulses {
            let (hf, rf) = pulse_at(amplitude_m, omega_rad_s, start_s, t);
            let (hr, rr) = pulse_at(amplitude_m, omega_rad_s, start_s + rear_lag_s, t);
            u.height_m[0] += hf;
            u.rate_m_s[0] += rf;
            u.height_m[1] += hr;
            u.rate_m_s[1] += rr;
        }
        u
    }
}
