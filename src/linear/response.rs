//! Exact time response of the linear model to wheel-centre inputs, and a scene's road as
//! those inputs.
//!
//! ## Method
//!
//! The equations of motion M q̈ + C q̇ + K q = B_k u + B_c u̇ ([`Matrices`]) have the input rate
//! u̇ on the right. Sampling u̇ like an ordinary input is what makes `scipy.signal.lsim` err by
//! ~4 % in peak heave on the paper's 36 ms pulse at 1 ms: u̇ of a pulse jumps, and a held or
//! interpolated u̇ does not integrate back to u. Here the rate term is taken out of the input
//! by the state change
//!
//! ```text
//! z = (q, p),  p = q̇ − M⁻¹B_c u   ⇒   ż = A z + B u,
//! A = [0 I; −M⁻¹K −M⁻¹C],   B = [M⁻¹B_c; M⁻¹(B_k − C M⁻¹B_c)],
//! ```
//!
//! so only the heights u drive the state. u is held first-order (linear between samples) and
//! the step is exact for that input: with E = exp([A·h B·h 0; 0 0 I; 0 0 0]) = [Φ Γ₁ Γ₂; …],
//! z_{k+1} = Φ z_k + (Γ₁ − Γ₂) u_k + Γ₂ u_{k+1}. There is no ODE integrator: the only error
//! is the input's deviation from its linear interpolant, O(h²·ü) (about 1e-3 relative for the
//! paper's pulse at 1 ms), and it vanishes for piecewise-linear inputs. Free vibration is exact
//! to rounding.
//!
//! The rates in [`WheelInputs`] enter only the outputs at the sample instants (q̇ = p + M⁻¹B_c u,
//! accelerations, damper forces), never the state.

use super::model::Matrices;
use crate::output::Table;
use crate::road::envelope::{Envelope, EnvelopeError};
use crate::scene::{InitialState, Obstacle, Scene};
use crate::series::peak_signed;
use crate::vehicle::{AxleId, Vehicle};
use nalgebra::{Matrix2, Matrix4, Matrix4x2, SMatrix};

/// Road inputs at the wheel centres, sampled at t_k = k·dt, k = 0..=steps.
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

/// An error of [`simulate`].
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ResponseError {
    /// The timestep is not positive and finite.
    #[error("timestep {0} s: it must be a positive finite number")]
    BadTimestep(f64),
    /// The input columns differ in length or are empty.
    #[error("wheel inputs need equally long, non-empty columns (t_s {t}, front_m {front}, rear_m {rear}, front_rate_m_s {front_rate}, rear_rate_m_s {rear_rate})")]
    InputLength {
        /// Length of `t_s`.
        t: usize,
        /// Length of `front_m`.
        front: usize,
        /// Length of `rear_m`.
        rear: usize,
        /// Length of `front_rate_m_s`.
        front_rate: usize,
        /// Length of `rear_rate_m_s`.
        rear_rate: usize,
    },
    /// An input sample is NaN or infinite.
    #[error("wheel input sample {index} is not finite")]
    NotFinite {
        /// Sample index.
        index: usize,
    },
    /// The road's envelope could not be built.
    #[error(transparent)]
    Road(#[from] EnvelopeError),
}

/// The time response: one value per input sample in every column.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct LinearResponse {
    /// Sample times, s.
    pub t_s: Vec<f64>,
    /// Heave y of the CG from static equilibrium, m, positive up.
    pub heave_m: Vec<f64>,
    /// Pitch θ from static equilibrium, rad, positive nose up.
    pub pitch_rad: Vec<f64>,
    /// ẏ, m/s.
    pub heave_velocity_m_s: Vec<f64>,
    /// θ̇, rad/s.
    pub pitch_velocity_rad_s: Vec<f64>,
    /// ÿ, m/s².
    pub heave_acceleration_m_s2: Vec<f64>,
    /// θ̈, rad/s².
    pub pitch_acceleration_rad_s2: Vec<f64>,
    /// Front wheel-centre input, m (copied from the inputs).
    pub front_input_m: Vec<f64>,
    /// Rear wheel-centre input, m.
    pub rear_input_m: Vec<f64>,
    /// Front suspension deflection u_f − (y + l_f θ), m, positive in compression.
    pub front_deflection_m: Vec<f64>,
    /// Rear suspension deflection u_r − (y − l_r θ), m, positive in compression.
    pub rear_deflection_m: Vec<f64>,
    /// Front suspension force on the body k_f·δ_f + c_f·δ̇_f, N, positive up (dynamic part,
    /// the static load excluded).
    pub front_force_n: Vec<f64>,
    /// Rear suspension force on the body, N, positive up (dynamic part).
    pub rear_force_n: Vec<f64>,
    /// Vertical acceleration of the body point at `seat_x_m`, ÿ + x·θ̈, m/s².
    pub seat_acceleration_m_s2: Vec<f64>,
}

impl LinearResponse {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.t_s.len()
    }

    /// True when there are no samples.
    pub fn is_empty(&self) -> bool {
        self.t_s.is_empty()
    }

    /// The heave of largest magnitude, signed, m.
    pub fn peak_heave_m(&self) -> f64 {
        peak_signed(&self.heave_m)
    }

    /// The pitch of largest magnitude, signed, rad.
    pub fn peak_pitch_rad(&self) -> f64 {
        peak_signed(&self.pitch_rad)
    }

    fn columns_mut(&mut self) -> [&mut Vec<f64>; 14] {
        [
            &mut self.t_s,
            &mut self.heave_m,
            &mut self.pitch_rad,
            &mut self.heave_velocity_m_s,
            &mut self.pitch_velocity_rad_s,
            &mut self.heave_acceleration_m_s2,
            &mut self.pitch_acceleration_rad_s2,
            &mut self.front_input_m,
            &mut self.rear_input_m,
            &mut self.front_deflection_m,
            &mut self.rear_deflection_m,
            &mut self.front_force_n,
            &mut self.rear_force_n,
            &mut self.seat_acceleration_m_s2,
        ]
    }

    /// Every column, named with its unit, in a fixed order (the CSV of `halfcar linear`).
    pub fn to_table(&self) -> Table {
        let mut t = Table::default();
        for (name, col) in [
            ("t_s", &self.t_s),
            ("heave_m", &self.heave_m),
            ("pitch_rad", &self.pitch_rad),
            ("heave_velocity_m_s", &self.heave_velocity_m_s),
            ("pitch_velocity_rad_s", &self.pitch_velocity_rad_s),
            ("heave_acceleration_m_s2", &self.heave_acceleration_m_s2),
            ("pitch_acceleration_rad_s2", &self.pitch_acceleration_rad_s2),
            ("front_input_m", &self.front_input_m),
            ("rear_input_m", &self.rear_input_m),
            ("front_deflection_m", &self.front_deflection_m),
            ("rear_deflection_m", &self.rear_deflection_m),
            ("front_force_n", &self.front_force_n),
            ("rear_force_n", &self.rear_force_n),
            ("seat_acceleration_m_s2", &self.seat_acceleration_m_s2),
        ] {
            t.push(name, col.clone());
        }
        t
    }
}

/// The exact one-step map of the half car for a first-order-hold input, in the transformed
/// state z = (q, q̇ − M⁻¹B_c u): z_{k+1} = Φ z_k + G₀ u_k + G₁ u_{k+1}.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Discretization {
    /// Timestep h, s.
    pub timestep_s: f64,
    /// State transition Φ = exp(A h).
    pub phi: Matrix4<f64>,
    /// Weight of the step's first input sample, Γ₁ − Γ₂.
    pub g0: Matrix4x2<f64>,
    /// Weight of the step's last input sample, Γ₂.
    pub g1: Matrix4x2<f64>,
    /// M⁻¹B_c: q̇ = p + this·u.
    pub rate_feedthrough: Matrix2<f64>,
}

impl Discretization {
    /// The exact discretization of `vehicle` at `timestep_s` (> 0), from the exponential of
    /// the 8×8 augmented matrix [A·h B·h 0; 0 0 I; 0 0 0].
    pub fn new(vehicle: &Vehicle, timestep_s: f64) -> Discretization {
        let m = Matrices::new(vehicle);
        let minv = m.mass_inverse();
        let a = m.state_matrix();
        let rate_feedthrough = minv * m.input_damping;
        let lower = minv * (m.input_stiffness - m.damping * rate_feedthrough);
        let mut b = Matrix4x2::zeros();
        b.fixed_view_mut::<2, 2>(0, 0).copy_from(&rate_feedthrough);
        b.fixed_view_mut::<2, 2>(2, 0).copy_from(&lower);
        let h = timestep_s;
        let mut aug = SMatrix::<f64, 8, 8>::zeros();
        aug.fixed_view_mut::<4, 4>(0, 0).copy_from(&(a * h));
        aug.fixed_view_mut::<4, 2>(0, 4).copy_from(&(b * h));
        aug[(4, 6)] = 1.0;
        aug[(5, 7)] = 1.0;
        let e = aug.exp();
        let phi: Matrix4<f64> = e.fixed_view::<4, 4>(0, 0).into();
        let gamma1: Matrix4x2<f64> = e.fixed_view::<4, 2>(0, 4).into();
        let gamma2: Matrix4x2<f64> = e.fixed_view::<4, 2>(0, 6).into();
        Discretization {
            timestep_s,
            phi,
            g0: gamma1 - gamma2,
            g1: gamma2,
            rate_feedthrough,
        }
    }
}

fn check_inputs(inputs: &WheelInputs) -> Result<usize, ResponseError> {
    let n = inputs.t_s.len();
    let lens = [
        inputs.front_m.len(),
        inputs.rear_m.len(),
        inputs.front_rate_m_s.len(),
        inputs.rear_rate_m_s.len(),
    ];
    if n == 0 || lens.iter().any(|&l| l != n) {
        return Err(ResponseError::InputLength {
            t: n,
            front: lens[0],
            rear: lens[1],
            front_rate: lens[2],
            rear_rate: lens[3],
        });
    }
    for k in 0..n {
        let row = [
            inputs.t_s[k],
            inputs.front_m[k],
            inputs.rear_m[k],
            inputs.front_rate_m_s[k],
            inputs.rear_rate_m_s[k],
        ];
        if row.iter().any(|v| !v.is_finite()) {
            return Err(ResponseError::NotFinite { index: k });
        }
    }
    Ok(n)
}

/// The time response of `vehicle` to sampled wheel-centre `inputs` (sample k at
/// t_k = k·`timestep_s`), starting from `initial` (the body's displacement and velocity at
/// t = 0, with the wheels already at their first input sample).
///
/// The heights are held first-order between samples and the step is exact for them (see
/// the module docs); the rates are used only for the velocity, acceleration and force
/// outputs at the samples.
pub fn simulate(
    vehicle: &Vehicle,
    inputs: &WheelInputs,
    initial: &InitialState,
    timestep_s: f64,
) -> Result<LinearResponse, ResponseError> {
    let mut out = LinearResponse::default();
    simulate_into(vehicle, inputs, initial, timestep_s, &mut out)?;
    Ok(out)
}

/// [`simulate`] into an existing response, reusing its columns' memory (for repeated solves,
/// such as sweeps). On error `out` is left cleared.
pub fn simulate_into(
    vehicle: &Vehicle,
    inputs: &WheelInputs,
    initial: &InitialState,
    timestep_s: f64,
    out: &mut LinearResponse,
) -> Result<(), ResponseError> {
    for c in out.columns_mut() {
        c.clear();
    }
    if !(timestep_s.is_finite() && timestep_s > 0.0) {
        return Err(ResponseError::BadTimestep(timestep_s));
    }
    let n = check_inputs(inputs)?;
    for c in out.columns_mut() {
        c.reserve(n);
    }
    let d = Discretization::new(vehicle, timestep_s);
    let (uf, ur) = (&inputs.front_m, &inputs.rear_m);
    let (rf, rr) = (&inputs.front_rate_m_s, &inputs.rear_rate_m_s);

    // Pass 1: the state recurrence z_{k+1} = Φ z_k + G₀u_k + G₁u_{k+1}, the only sequential
    // part; plain scalars, so the input terms (independent of z) overlap the Φ·z chain. The
    // velocity columns hold p = q̇ − M⁻¹B_c u until pass 2.
    let f = d.rate_feedthrough;
    let phi: [[f64; 4]; 4] = std::array::from_fn(|i| std::array::from_fn(|j| d.phi[(i, j)]));
    let g0: [[f64; 2]; 4] = std::array::from_fn(|i| [d.g0[(i, 0)], d.g0[(i, 1)]]);
    let g1: [[f64; 2]; 4] = std::array::from_fn(|i| [d.g1[(i, 0)], d.g1[(i, 1)]]);
    let mut z = [
        initial.heave_m,
        initial.pitch_rad,
        initial.heave_velocity_m_s - (f[(0, 0)] * uf[0] + f[(0, 1)] * ur[0]),
        initial.pitch_velocity_rad_s - (f[(1, 0)] * uf[0] + f[(1, 1)] * ur[0]),
    ];
    let push_z = |z: &[f64; 4], out: &mut LinearResponse| {
        out.heave_m.push(z[0]);
        out.pitch_rad.push(z[1]);
        out.heave_velocity_m_s.push(z[2]);
        out.pitch_velocity_rad_s.push(z[3]);
    };
    push_z(&z, out);
    for k in 1..n {
        let (a0, a1, b0, b1) = (uf[k - 1], ur[k - 1], uf[k], ur[k]);
        let w: [f64; 4] =
            std::array::from_fn(|i| g0[i][0] * a0 + g0[i][1] * a1 + g1[i][0] * b0 + g1[i][1] * b1);
        z = std::array::from_fn(|i| {
            (phi[i][0] * z[0] + phi[i][1] * z[1]) + (phi[i][2] * z[2] + phi[i][3] * z[3]) + w[i]
        });
        push_z(&z, out);
    }

    // Pass 2: outputs, independent per sample.
    let m = Matrices::new(vehicle);
    let minv = m.mass_inverse();
    let lf = vehicle.axle_x_m(AxleId::Front);
    let lr = vehicle.axle_x_m(AxleId::Rear);
    let (kf, cf) = (
        vehicle.front.stiffness_n_per_m,
        vehicle.front.damping_ns_per_m,
    );
    let (kr, cr) = (
        vehicle.rear.stiffness_n_per_m,
        vehicle.rear.damping_ns_per_m,
    );
    let seat = vehicle.seat_x_m;
    let (m_inv, j_inv) = (minv[(0, 0)], minv[(1, 1)]);
    for k in 0..n {
        let (uf_k, ur_k) = (uf[k], ur[k]);
        let (y, th) = (out.heave_m[k], out.pitch_rad[k]);
        let v_y = out.heave_velocity_m_s[k] + f[(0, 0)] * uf_k + f[(0, 1)] * ur_k;
        let v_th = out.pitch_velocity_rad_s[k] + f[(1, 0)] * uf_k + f[(1, 1)] * ur_k;
        let d_f = uf_k - (y + lf * th);
        let d_r = ur_k - (y + lr * th);
        let f_f = kf * d_f + cf * (rf[k] - (v_y + lf * v_th));
        let f_r = kr * d_r + cr * (rr[k] - (v_y + lr * v_th));
        let a_y = m_inv * (f_f + f_r);
        let a_th = j_inv * (lf * f_f + lr * f_r);
        out.heave_velocity_m_s[k] = v_y;
        out.pitch_velocity_rad_s[k] = v_th;
        out.heave_acceleration_m_s2.push(a_y);
        out.pitch_acceleration_rad_s2.push(a_th);
        out.front_deflection_m.push(d_f);
        out.rear_deflection_m.push(d_r);
        out.front_force_n.push(f_f);
        out.rear_force_n.push(f_r);
        out.seat_acceleration_m_s2.push(a_y + seat * a_th);
    }
    out.t_s.extend_from_slice(&inputs.t_s);
    out.front_input_m.extend_from_slice(uf);
    out.rear_input_m.extend_from_slice(ur);
    Ok(())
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

/// The wheel-centre inputs of a scene at its timestep, t_k = k·dt for k = 0..=steps.
///
/// - Pulses are prescribed at the wheel centres, the rear `rear_lag_s` after the front.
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

/// The time response of a scene: its road inputs ([`road_inputs`]) from its initial state.
///
/// ```
/// use halfcar::linear::response::respond;
///
/// // The paper's 0.4 m trunk pulse (Matos et al., Fig. 5): about 6.7 cm of heave.
/// let scene = halfcar::Scene::load("scenes/baja-paper.toml")?;
/// let r = respond(&scene)?;
/// assert!((r.peak_heave_m() - 0.0666).abs() < 1e-3);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn respond(scene: &Scene) -> Result<LinearResponse, ResponseError> {
    let inputs = road_inputs(scene)?;
    simulate(
        &scene.vehicle,
        &inputs,
        &scene.initial,
        scene.run.timestep_s,
    )
}
