//! Exact time response of the linear model to road inputs ([`super::discrete`] for the
//! method), with the outputs a designer reads: heave, pitch, their rates and accelerations,
//! suspension deflections and forces, seat acceleration, and for a car with tyres the
//! wheel-centre heights, tyre deflections and tyre forces.
//!
//! The rates in [`WheelInputs`] enter only the outputs at the sample instants (q̇ = p + M⁻¹B_c u,
//! accelerations, damper forces), never the state.

use crate::output::Table;
use crate::scene::{InitialState, Scene};
use crate::series::peak_signed;
use crate::vehicle::{AxleId, Vehicle};

pub use super::discrete::{DiscreteModel, Discretization, Discretization4};
pub use super::error::ResponseError;
pub use super::inputs::{pulse_at, road_inputs, WheelInputs};
pub use super::stepper::{InputSample, LinearSample, LinearStepper, LinearWheel};

/// The time response: one value per input sample in every column. The tyre columns are
/// empty for the paper's rigid-wheel car.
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
    /// Front road input, m (copied from the inputs): the wheel centre of a rigid wheel, the
    /// road under the tyre of a car with tyres.
    pub front_input_m: Vec<f64>,
    /// Rear road input, m.
    pub rear_input_m: Vec<f64>,
    /// Front suspension deflection (travel), m, positive in compression: y_f − (y + l_f θ),
    /// with y_f the input for a rigid wheel.
    pub front_deflection_m: Vec<f64>,
    /// Rear suspension deflection, m, positive in compression.
    pub rear_deflection_m: Vec<f64>,
    /// Front suspension force on the body k_f·δ_f + c_f·δ̇_f, N, positive up (dynamic part,
    /// the static load excluded).
    pub front_force_n: Vec<f64>,
    /// Rear suspension force on the body, N, positive up (dynamic part).
    pub rear_force_n: Vec<f64>,
    /// Vertical acceleration of the body point at `seat_x_m`, ÿ + x·θ̈, m/s².
    pub seat_acceleration_m_s2: Vec<f64>,
    /// Front wheel-centre (hub) height from static equilibrium, m (cars with tyres).
    pub front_hub_m: Vec<f64>,
    /// Rear wheel-centre height, m.
    pub rear_hub_m: Vec<f64>,
    /// Front tyre deflection, m, positive compressed: the static deflection plus
    /// u_f − y_f.
    pub front_tyre_deflection_m: Vec<f64>,
    /// Rear tyre deflection, m.
    pub rear_tyre_deflection_m: Vec<f64>,
    /// Front tyre force on the road, N, positive pushing: the static load plus
    /// k_t·(u − y_f) + c_t·(u̇ − ẏ_f). Below 0 the tyre would have to pull.
    pub front_tyre_force_n: Vec<f64>,
    /// Rear tyre force, N.
    pub rear_tyre_force_n: Vec<f64>,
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

    /// Whether the response has tyre columns (a car with tyres).
    pub fn has_tyres(&self) -> bool {
        !self.front_tyre_force_n.is_empty()
    }

    /// The tyre force of an axle, N (empty for a rigid wheel).
    pub fn tyre_force_n(&self, axle: AxleId) -> &[f64] {
        match axle {
            AxleId::Front => &self.front_tyre_force_n,
            AxleId::Rear => &self.rear_tyre_force_n,
        }
    }

    /// The tyre deflection of an axle, m (empty for a rigid wheel).
    pub fn tyre_deflection_m(&self, axle: AxleId) -> &[f64] {
        match axle {
            AxleId::Front => &self.front_tyre_deflection_m,
            AxleId::Rear => &self.rear_tyre_deflection_m,
        }
    }

    /// The names (with units) of the body's columns, in CSV order.
    pub const COLUMNS: [&'static str; 14] = [
        "t_s",
        "heave_m",
        "pitch_rad",
        "heave_velocity_m_s",
        "pitch_velocity_rad_s",
        "heave_acceleration_m_s2",
        "pitch_acceleration_rad_s2",
        "front_input_m",
        "rear_input_m",
        "front_deflection_m",
        "rear_deflection_m",
        "front_force_n",
        "rear_force_n",
        "seat_acceleration_m_s2",
    ];

    /// The names of the tyre columns, after [`LinearResponse::COLUMNS`].
    pub const TYRE_COLUMNS: [&'static str; 6] = [
        "front_hub_m",
        "rear_hub_m",
        "front_tyre_deflection_m",
        "rear_tyre_deflection_m",
        "front_tyre_force_n",
        "rear_tyre_force_n",
    ];

    /// The CSV's column names of a response with or without tyres.
    pub fn column_names(tyres: bool) -> Vec<&'static str> {
        let tyre: &[&str] = if tyres { &Self::TYRE_COLUMNS } else { &[] };
        Self::COLUMNS.iter().chain(tyre).copied().collect()
    }

    /// Every column by name (with its unit), in CSV order; the tyre columns only when present.
    pub fn columns(&self) -> Vec<(&'static str, &Vec<f64>)> {
        let body = [
            &self.t_s,
            &self.heave_m,
            &self.pitch_rad,
            &self.heave_velocity_m_s,
            &self.pitch_velocity_rad_s,
            &self.heave_acceleration_m_s2,
            &self.pitch_acceleration_rad_s2,
            &self.front_input_m,
            &self.rear_input_m,
            &self.front_deflection_m,
            &self.rear_deflection_m,
            &self.front_force_n,
            &self.rear_force_n,
            &self.seat_acceleration_m_s2,
        ];
        let tyre = [
            &self.front_hub_m,
            &self.rear_hub_m,
            &self.front_tyre_deflection_m,
            &self.rear_tyre_deflection_m,
            &self.front_tyre_force_n,
            &self.rear_tyre_force_n,
        ];
        let tyre: &[&Vec<f64>] = if self.has_tyres() { &tyre } else { &[] };
        Self::column_names(self.has_tyres())
            .into_iter()
            .zip(body.iter().chain(tyre).copied())
            .collect()
    }

    /// Empties every column, keeping its memory.
    pub fn clear(&mut self) {
        for c in self.columns_mut(true) {
            c.clear();
        }
    }

    /// The body's columns and, with `tyres`, the tyre columns.
    fn columns_mut(&mut self, tyres: bool) -> Vec<&mut Vec<f64>> {
        let mut c = vec![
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
        ];
        if tyres {
            c.extend([
                &mut self.front_hub_m,
                &mut self.rear_hub_m,
                &mut self.front_tyre_deflection_m,
                &mut self.rear_tyre_deflection_m,
                &mut self.front_tyre_force_n,
                &mut self.rear_tyre_force_n,
            ]);
        }
        c
    }

    /// Room for `n` more samples in every column it will fill.
    fn reserve(&mut self, n: usize, tyres: bool) {
        for c in self.columns_mut(tyres) {
            c.reserve(n);
        }
    }

    /// Sample `k` (the tyre outputs 0 for a rigid wheel).
    pub fn sample(&self, k: usize) -> LinearSample {
        let tyre = |c: &[f64]| c.get(k).copied().unwrap_or(0.0);
        let wheel = |w: usize| {
            let [d, f, h, td, tf] = if w == 0 {
                [
                    &self.front_deflection_m,
                    &self.front_force_n,
                    &self.front_hub_m,
                    &self.front_tyre_deflection_m,
                    &self.front_tyre_force_n,
                ]
            } else {
                [
                    &self.rear_deflection_m,
                    &self.rear_force_n,
                    &self.rear_hub_m,
                    &self.rear_tyre_deflection_m,
                    &self.rear_tyre_force_n,
                ]
            };
            LinearWheel {
                deflection_m: d[k],
                force_n: f[k],
                hub_m: tyre(h),
                tyre_deflection_m: tyre(td),
                tyre_force_n: tyre(tf),
            }
        };
        LinearSample {
            t_s: self.t_s[k],
            heave_m: self.heave_m[k],
            pitch_rad: self.pitch_rad[k],
            heave_velocity_m_s: self.heave_velocity_m_s[k],
            pitch_velocity_rad_s: self.pitch_velocity_rad_s[k],
            heave_acceleration_m_s2: self.heave_acceleration_m_s2[k],
            pitch_acceleration_rad_s2: self.pitch_acceleration_rad_s2[k],
            seat_acceleration_m_s2: self.seat_acceleration_m_s2[k],
            input: InputSample {
                t_s: self.t_s[k],
                height_m: [self.front_input_m[k], self.rear_input_m[k]],
                rate_m_s: [0.0; 2],
            },
            wheels: [wheel(0), wheel(1)],
        }
    }

    /// Appends a sample; the tyre columns with `tyres`.
    pub fn push(&mut self, s: &LinearSample, tyres: bool) {
        let [f, r] = &s.wheels;
        self.t_s.push(s.t_s);
        self.heave_m.push(s.heave_m);
        self.pitch_rad.push(s.pitch_rad);
        self.heave_velocity_m_s.push(s.heave_velocity_m_s);
        self.pitch_velocity_rad_s.push(s.pitch_velocity_rad_s);
        self.heave_acceleration_m_s2.push(s.heave_acceleration_m_s2);
        self.pitch_acceleration_rad_s2
            .push(s.pitch_acceleration_rad_s2);
        self.front_input_m.push(s.input.height_m[0]);
        self.rear_input_m.push(s.input.height_m[1]);
        self.front_deflection_m.push(f.deflection_m);
        self.rear_deflection_m.push(r.deflection_m);
        self.front_force_n.push(f.force_n);
        self.rear_force_n.push(r.force_n);
        self.seat_acceleration_m_s2.push(s.seat_acceleration_m_s2);
        if tyres {
            self.front_hub_m.push(f.hub_m);
            self.rear_hub_m.push(r.hub_m);
            self.front_tyre_deflection_m.push(f.tyre_deflection_m);
            self.rear_tyre_deflection_m.push(r.tyre_deflection_m);
            self.front_tyre_force_n.push(f.tyre_force_n);
            self.rear_tyre_force_n.push(r.tyre_force_n);
        }
    }

    /// Every column, named with its unit, in a fixed order (the CSV of `halfcar linear`).
    pub fn to_table(&self) -> Table {
        let mut t = Table::default();
        for (name, col) in self.columns() {
            t.push(name, col.clone());
        }
        t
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

/// The time response of `vehicle` to sampled road `inputs` (sample k at t_k =
/// k·`timestep_s`), starting from `initial` (the body's displacement and velocity at t = 0,
/// with the wheels at their first input sample, or for a car with tyres the hubs at rest in
/// equilibrium).
///
/// The heights are held first-order between samples and the step is exact for them
/// ([`super::discrete`]); the rates are used only for the velocity, acceleration and force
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
    out.clear();
    if !(timestep_s.is_finite() && timestep_s > 0.0) {
        return Err(ResponseError::BadTimestep(timestep_s));
    }
    let n = check_inputs(inputs)?;
    let mut stepper = LinearStepper::new(vehicle, timestep_s, initial)?;
    let tyres = stepper.has_tyres();
    out.reserve(n, tyres);
    for k in 0..n {
        out.push(&stepper.step(&inputs.sample(k)), tyres);
    }
    Ok(())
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
