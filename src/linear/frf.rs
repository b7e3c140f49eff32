//! Frequency response of the linear model to the road, with the wheelbase delay.
//!
//! A road of height Y·e^{jωt} under the front wheel reaches the rear wheel τ = L/V later, so
//! u = Y·(1, e^{−jωτ}). The steady response is
//!
//! ```text
//! Q(ω) = (K − ω²M + jωC)⁻¹ (B_k + jωB_c) (1, e^{−jωτ})ᵀ · Y
//! ```
//!
//! in the project axes (y up, θ nose up). The seat (body point at x) accelerates
//! −ω²(Y_q + x·Θ). Where e^{−jωτ} = −1 (f = (2n+1)·V/(2L)) the two wheel inputs cancel in
//! heave as far as the axles are alike, and where e^{−jωτ} = 1 (f = n·V/L) they cancel in
//! pitch: the wheelbase-filtering notches. At ω = 0, Q = K⁻¹B_k(1, 1) = (1, 0): a constant
//! road height lifts the body by that height without pitch.

use super::model::Matrices;
use crate::output::Table;
use crate::scene::Scene;
use crate::vehicle::Vehicle;
use nalgebra::{Complex, Matrix2, Vector2};
use std::f64::consts::TAU;

/// Default lowest frequency of [`frf_scene`], Hz.
pub const DEFAULT_MIN_HZ: f64 = 0.1;
/// Default highest frequency, Hz.
pub const DEFAULT_MAX_HZ: f64 = 30.0;
/// Default number of log-spaced points.
pub const DEFAULT_POINTS: usize = 200;

/// An error of the frequency response.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FrfError {
    /// The range is not 0 < min < max, finite.
    #[error("frequency range {min_hz}–{max_hz} Hz: it needs 0 < min < max, both finite")]
    BadRange {
        /// Lowest frequency, Hz.
        min_hz: f64,
        /// Highest frequency, Hz.
        max_hz: f64,
    },
    /// Fewer than two points.
    #[error("{0} frequency points: at least 2 are needed")]
    TooFewPoints(usize),
    /// At zero speed the wheelbase delay is undefined.
    #[error("the scene speed is 0 km/h: the wheelbase delay L/V is undefined, give a speed > 0")]
    ZeroSpeed,
}

/// The complex transfer from road height (at the front wheel) to the body, at one frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transfer {
    /// Frequency, Hz.
    pub frequency_hz: f64,
    /// Heave per road height, m/m.
    pub heave: Complex<f64>,
    /// Pitch per road height, rad/m.
    pub pitch: Complex<f64>,
    /// Seat vertical acceleration per road height, (m/s²)/m.
    pub seat_acceleration: Complex<f64>,
}

/// The transfer of `vehicle` at `frequency_hz` (≥ 0) with the rear input `delay_s` behind the
/// front.
pub fn transfer(vehicle: &Vehicle, delay_s: f64, frequency_hz: f64) -> Transfer {
    let m = Matrices::new(vehicle);
    transfer_with(&m, vehicle.seat_x_m, delay_s, frequency_hz)
}

fn transfer_with(m: &Matrices, seat_x_m: f64, delay_s: f64, frequency_hz: f64) -> Transfer {
    let w = TAU * frequency_hz;
    let c = |re: Matrix2<f64>, im: Matrix2<f64>| {
        re.map(|v| Complex::new(v, 0.0)) + im.map(|v| Complex::new(0.0, v))
    };
    let dynamic = c(m.stiffness - m.mass * (w * w), m.damping * w);
    let input = c(m.input_stiffness, m.input_damping * w);
    let wheels = Vector2::new(
        Complex::new(1.0, 0.0),
        Complex::from_polar(1.0, -w * delay_s),
    );
    let q = dynamic
        .lu()
        .solve(&(input * wheels))
        .expect("K − ω²M + jωC is regular for a damped or stiff half car");
    Transfer {
        frequency_hz,
        heave: q[0],
        pitch: q[1],
        seat_acceleration: (q[0] + q[1] * seat_x_m) * (-w * w),
    }
}

/// The frequency response over a set of frequencies.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyResponse {
    /// The rear input's delay behind the front, s.
    pub delay_s: f64,
    /// One transfer per frequency, in the order given.
    pub points: Vec<Transfer>,
}

/// `points` frequencies log-spaced from `min_hz` to `max_hz`, both included, Hz.
pub fn log_space(min_hz: f64, max_hz: f64, points: usize) -> Result<Vec<f64>, FrfError> {
    if !(min_hz.is_finite() && max_hz.is_finite() && min_hz > 0.0 && max_hz > min_hz) {
        return Err(FrfError::BadRange { min_hz, max_hz });
    }
    if points < 2 {
        return Err(FrfError::TooFewPoints(points));
    }
    let ratio = (max_hz / min_hz).ln();
    Ok((0..points)
        .map(|i| {
            if i == points - 1 {
                max_hz
            } else {
                min_hz * (ratio * i as f64 / (points - 1) as f64).exp()
            }
        })
        .collect())
}

/// The frequency response of `vehicle` at `frequencies_hz` with the rear input `delay_s`
/// behind the front.
pub fn frf(vehicle: &Vehicle, delay_s: f64, frequencies_hz: &[f64]) -> FrequencyResponse {
    let m = Matrices::new(vehicle);
    FrequencyResponse {
        delay_s,
        points: frequencies_hz
            .iter()
            .map(|&f| transfer_with(&m, vehicle.seat_x_m, delay_s, f))
            .collect(),
    }
}

/// The frequency response of a scene's vehicle at the scene's speed (delay = wheelbase / V),
/// over `points` log-spaced frequencies from `min_hz` to `max_hz`.
pub fn frf_scene(
    scene: &Scene,
    min_hz: f64,
    max_hz: f64,
    points: usize,
) -> Result<FrequencyResponse, FrfError> {
    let v = scene.run.speed_m_s();
    if v <= 0.0 {
        return Err(FrfError::ZeroSpeed);
    }
    let f = log_space(min_hz, max_hz, points)?;
    Ok(frf(&scene.vehicle, scene.vehicle.wheelbase_m() / v, &f))
}

fn phase_deg(c: Complex<f64>) -> f64 {
    c.arg().to_degrees()
}

impl FrequencyResponse {
    /// The frequencies, Hz.
    pub fn frequencies_hz(&self) -> Vec<f64> {
        self.points.iter().map(|p| p.frequency_hz).collect()
    }

    /// |heave| per road height, m/m.
    pub fn heave_gain(&self) -> Vec<f64> {
        self.points.iter().map(|p| p.heave.norm()).collect()
    }

    /// |pitch| per road height, rad/m.
    pub fn pitch_gain_rad_per_m(&self) -> Vec<f64> {
        self.points.iter().map(|p| p.pitch.norm()).collect()
    }

    /// |seat acceleration| per road height, (m/s²)/m.
    pub fn seat_acceleration_gain_m_s2_per_m(&self) -> Vec<f64> {
        self.points
            .iter()
            .map(|p| p.seat_acceleration.norm())
            .collect()
    }

    /// Magnitudes and phases (degrees, in (−180, 180]) as a table with units in the names.
    pub fn to_table(&self) -> Table {
        let mut t = Table::default();
        t.push("frequency_hz", self.frequencies_hz());
        t.push("heave_gain_m_per_m", self.heave_gain());
        t.push(
            "heave_phase_deg",
            self.points.iter().map(|p| phase_deg(p.heave)).collect(),
        );
        t.push("pitch_gain_rad_per_m", self.pitch_gain_rad_per_m());
        t.push(
            "pitch_phase_deg",
            self.points.iter().map(|p| phase_deg(p.pitch)).collect(),
        );
        t.push(
            "seat_acceleration_gain_m_s2_per_m",
            self.seat_acceleration_gain_m_s2_per_m(),
        );
        t.push(
            "seat_acceleration_phase_deg",
            self.points
                .iter()
                .map(|p| phase_deg(p.seat_acceleration))
                .collect(),
        );
        t
    }
}

/// Frequencies of the interior local minima of `gain` over `frequencies_hz` (the notches),
/// Hz, each refined by a parabola through the three samples in log frequency.
pub fn notches_hz(frequencies_hz: &[f64], gain: &[f64]) -> Vec<f64> {
    let n = frequencies_hz.len().min(gain.len());
    (1..n.saturating_sub(1))
        .filter(|&i| gain[i] < gain[i - 1] && gain[i] <= gain[i + 1])
        .map(|i| {
            let (x0, x1, x2) = (
                frequencies_hz[i - 1].ln(),
                frequencies_hz[i].ln(),
                frequencies_hz[i + 1].ln(),
            );
            let (y0, y1, y2) = (gain[i - 1], gain[i], gain[i + 1]);
            let den = (x0 - x1) * (x0 - x2) * (x1 - x2);
            let a = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / den;
            let b = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / den;
            if a > 0.0 {
                (-b / (2.0 * a)).clamp(x0, x2).exp()
            } else {
                frequencies_hz[i]
            }
        })
        .collect()
}
