//! The linear model one sample at a time: the exact recurrence ([`super::discrete`]) and
//! every output at each sample, for a response that is streamed (stepped alongside the
//! engine, written as it is made) instead of held whole. [`super::response::simulate`] is this
//! stepper run over sampled inputs.

use super::discrete::{DiscreteModel, Discretization, Discretization4};
use super::LinearError;
use crate::scene::InitialState;
use crate::vehicle::{AxleId, Tyre, Vehicle};

/// The road input at one sample, under each axle (front, rear).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct InputSample {
    /// Time, s.
    pub t_s: f64,
    /// Height: the wheel centre of a rigid wheel, the road under a tyre, m.
    pub height_m: [f64; 2],
    /// d/dt of the height, m/s; enters the rates, accelerations and forces, never the state.
    pub rate_m_s: [f64; 2],
}

/// One axle's outputs at a sample.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct LinearWheel {
    /// Suspension deflection, m, positive in compression.
    pub deflection_m: f64,
    /// Suspension force on the body (dynamic part), N, positive up.
    pub force_n: f64,
    /// Hub height from static equilibrium, m (a car with tyres; 0 otherwise).
    pub hub_m: f64,
    /// Tyre deflection, m, positive compressed, the static one included (a car with tyres).
    pub tyre_deflection_m: f64,
    /// Tyre force on the road, N, the static load included (a car with tyres).
    pub tyre_force_n: f64,
}

/// Every output of the linear model at one sample ([`super::response::LinearResponse`]
/// holds the same as columns).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct LinearSample {
    /// Time, s.
    pub t_s: f64,
    /// Heave of the CG from static equilibrium, m.
    pub heave_m: f64,
    /// Pitch from static equilibrium, rad.
    pub pitch_rad: f64,
    /// Heave rate, m/s.
    pub heave_velocity_m_s: f64,
    /// Pitch rate, rad/s.
    pub pitch_velocity_rad_s: f64,
    /// Heave acceleration, m/s².
    pub heave_acceleration_m_s2: f64,
    /// Pitch acceleration, rad/s².
    pub pitch_acceleration_rad_s2: f64,
    /// Vertical acceleration at the seat, m/s².
    pub seat_acceleration_m_s2: f64,
    /// The input, as given.
    pub input: InputSample,
    /// Front and rear axle outputs.
    pub wheels: [LinearWheel; 2],
}

/// The linear model of one car, stepped one sample at a time.
#[derive(Debug, Clone)]
pub struct LinearStepper {
    model: Model,
    /// The previous sample's input heights (the first-order hold's start), m.
    last_height_m: Option<[f64; 2]>,
}

// One stepper per run, so its size does not matter; a box would cost every step a load.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
enum Model {
    Rigid(Chain<2, 4>, RigidConsts),
    Tyred(Chain<4, 8>, TyredConsts),
}

impl LinearStepper {
    /// The stepper of `vehicle` at `timestep_s` (> 0), starting from `initial` at the first
    /// input it is given.
    pub fn new(
        vehicle: &Vehicle,
        timestep_s: f64,
        initial: &InitialState,
    ) -> Result<LinearStepper, LinearError> {
        let model = match Discretization4::new(vehicle, timestep_s) {
            Some(d) => Model::Tyred(
                Chain::new(d?, initial_q4(initial)),
                TyredConsts::of(vehicle),
            ),
            None => {
                let d = Discretization::new(vehicle, timestep_s)?;
                Model::Rigid(Chain::new(d, initial_q2(initial)), RigidConsts::of(vehicle))
            }
        };
        Ok(LinearStepper {
            model,
            last_height_m: None,
        })
    }

    /// Whether the car has tyres (and so tyre outputs).
    pub fn has_tyres(&self) -> bool {
        matches!(self.model, Model::Tyred(..))
    }

    /// The outputs at the next sample, whose input is `u`: the initial state at the first
    /// call, one exact step from the previous sample after it.
    pub fn step(&mut self, u: &InputSample) -> LinearSample {
        let last = self.last_height_m.replace(u.height_m);
        match &mut self.model {
            Model::Rigid(chain, consts) => {
                let z = chain.advance(last, u);
                consts.outputs(chain, z, u)
            }
            Model::Tyred(chain, consts) => {
                let z = chain.advance(last, u);
                consts.outputs(chain, z, u)
            }
        }
    }
}

fn initial_q2(i: &InitialState) -> ([f64; 2], [f64; 2]) {
    (
        [i.heave_m, i.pitch_rad],
        [i.heave_velocity_m_s, i.pitch_velocity_rad_s],
    )
}

fn initial_q4(i: &InitialState) -> ([f64; 4], [f64; 4]) {
    (
        [i.heave_m, i.pitch_rad, i.front_hub_m, i.rear_hub_m],
        [i.heave_velocity_m_s, i.pitch_velocity_rad_s, 0.0, 0.0],
    )
}

/// The recurrence's state and its step, the matrices as plain arrays.
#[derive(Debug, Clone)]
struct Chain<const N: usize, const S: usize> {
    d: DiscreteModel<N, S>,
    phi: [[f64; S]; S],
    g0: [[f64; 2]; S],
    g1: [[f64; 2]; S],
    /// The initial (q, q̇), turned into z at the first input.
    initial: ([f64; N], [f64; N]),
    z: [f64; S],
}

impl<const N: usize, const S: usize> Chain<N, S> {
    fn new(d: DiscreteModel<N, S>, initial: ([f64; N], [f64; N])) -> Self {
        Chain {
            phi: std::array::from_fn(|i| std::array::from_fn(|j| d.phi[(i, j)])),
            g0: std::array::from_fn(|i| [d.g0[(i, 0)], d.g0[(i, 1)]]),
            g1: std::array::from_fn(|i| [d.g1[(i, 0)], d.g1[(i, 1)]]),
            d,
            initial,
            z: [0.0; S],
        }
    }

    /// z at the sample of `u`: z₀ from the initial state at the first sample, else
    /// z_{k+1} = Φ z_k + G₀ u_k + G₁ u_{k+1}.
    fn advance(&mut self, last: Option<[f64; 2]>, u: &InputSample) -> [f64; S] {
        self.z = match last {
            None => self
                .d
                .initial_state(self.initial.0, self.initial.1, u.height_m),
            Some([a0, a1]) => {
                let [b0, b1] = u.height_m;
                let (g0, g1) = (&self.g0, &self.g1);
                let w: [f64; S] = std::array::from_fn(|i| {
                    g0[i][0] * a0 + g0[i][1] * a1 + g1[i][0] * b0 + g1[i][1] * b1
                });
                std::array::from_fn(|i| pairwise_dot(&self.phi[i], &self.z) + w[i])
            }
        };
        self.z
    }

    /// q̇ = p + M⁻¹B_c u of coordinate `j`.
    fn rate(&self, z: &[f64; S], j: usize, u: &InputSample) -> f64 {
        let f = &self.d.rate_feedthrough;
        z[N + j] + f[(j, 0)] * u.height_m[0] + f[(j, 1)] * u.height_m[1]
    }
}

/// Σ a_j·b_j, summed as a balanced tree ((a₀b₀ + a₁b₁) + (a₂b₂ + a₃b₃)) + …, which lets the
/// products run in parallel. `S` is a power of two (4 or 8): halving in place adds the same
/// pairs as splitting in halves, in a loop the compiler unrolls whole (a recursion over slices
/// is not inlined, and cost 90 instructions a row).
#[inline(always)]
fn pairwise_dot<const S: usize>(a: &[f64; S], b: &[f64; S]) -> f64 {
    const { assert!(S.is_power_of_two()) };
    let mut v: [f64; S] = std::array::from_fn(|j| a[j] * b[j]);
    let mut n = S;
    while n > 1 {
        n /= 2;
        for i in 0..n {
            v[i] = v[2 * i] + v[2 * i + 1];
        }
    }
    v[0]
}

/// The paper's car's constants for its outputs.
#[derive(Debug, Clone)]
struct RigidConsts {
    x_m: [f64; 2],
    k: [f64; 2],
    c: [f64; 2],
    mass_inverse: f64,
    inertia_inverse: f64,
    seat_x_m: f64,
}

impl RigidConsts {
    fn of(v: &Vehicle) -> RigidConsts {
        let both = |f: fn(&crate::vehicle::Axle) -> f64| [f(&v.front), f(&v.rear)];
        RigidConsts {
            x_m: [v.axle_x_m(AxleId::Front), v.axle_x_m(AxleId::Rear)],
            k: both(|a| a.stiffness_n_per_m),
            c: both(|a| a.damping_ns_per_m),
            mass_inverse: 1.0 / v.mass_kg,
            inertia_inverse: 1.0 / v.pitch_inertia_kg_m2,
            seat_x_m: v.seat_x_m,
        }
    }

    fn outputs(&self, chain: &Chain<2, 4>, z: [f64; 4], u: &InputSample) -> LinearSample {
        let (y, th) = (z[0], z[1]);
        let (v_y, v_th) = (chain.rate(&z, 0, u), chain.rate(&z, 1, u));
        let mut wheels = [LinearWheel::default(); 2];
        for (w, out) in wheels.iter_mut().enumerate() {
            let d = u.height_m[w] - (y + self.x_m[w] * th);
            out.deflection_m = d;
            out.force_n = self.k[w] * d + self.c[w] * (u.rate_m_s[w] - (v_y + self.x_m[w] * v_th));
        }
        let (f_f, f_r) = (wheels[0].force_n, wheels[1].force_n);
        let a_y = self.mass_inverse * (f_f + f_r);
        let a_th = self.inertia_inverse * (self.x_m[0] * f_f + self.x_m[1] * f_r);
        LinearSample {
            t_s: u.t_s,
            heave_m: y,
            pitch_rad: th,
            heave_velocity_m_s: v_y,
            pitch_velocity_rad_s: v_th,
            heave_acceleration_m_s2: a_y,
            pitch_acceleration_rad_s2: a_th,
            seat_acceleration_m_s2: a_y + self.seat_x_m * a_th,
            input: *u,
            wheels,
        }
    }
}

/// One axle's constants for the outputs of a car with tyres.
#[derive(Debug, Clone)]
struct TyredAxle {
    x_m: f64,
    k: f64,
    c: f64,
    tyre: Tyre,
    static_load_n: f64,
}

impl TyredAxle {
    fn both(v: &Vehicle) -> [TyredAxle; 2] {
        AxleId::BOTH.map(|id| {
            let a = v.axle(id);
            TyredAxle {
                x_m: v.axle_x_m(id),
                k: a.stiffness_n_per_m,
                c: a.damping_ns_per_m,
                tyre: a
                    .tyre
                    .expect("a 4-DOF discretization exists only with tyres"),
                static_load_n: v.static_tyre_load_n(id),
            }
        })
    }

    /// This axle's outputs at body (y, θ, ẏ, θ̇), hub (y_w, ẏ_w) and road (u, u̇).
    fn outputs(&self, body: [f64; 4], hub: [f64; 2], road: [f64; 2]) -> LinearWheel {
        let [y, th, v_y, v_th] = body;
        let d = hub[0] - (y + self.x_m * th);
        let f = self.k * d + self.c * (hub[1] - (v_y + self.x_m * v_th));
        let t = self.tyre.stiffness_n_per_m * (road[0] - hub[0])
            + self.tyre.damping_ns_per_m * (road[1] - hub[1]);
        LinearWheel {
            deflection_m: d,
            force_n: f,
            hub_m: hub[0],
            tyre_deflection_m: self.static_load_n / self.tyre.stiffness_n_per_m
                + (road[0] - hub[0]),
            tyre_force_n: self.static_load_n + t,
        }
    }
}

/// A car with tyres' constants for its outputs.
#[derive(Debug, Clone)]
struct TyredConsts {
    axles: [TyredAxle; 2],
    mass_kg: f64,
    pitch_inertia_kg_m2: f64,
    seat_x_m: f64,
}

impl TyredConsts {
    fn of(v: &Vehicle) -> TyredConsts {
        TyredConsts {
            axles: TyredAxle::both(v),
            mass_kg: v.mass_kg,
            pitch_inertia_kg_m2: v.pitch_inertia_kg_m2,
            seat_x_m: v.seat_x_m,
        }
    }

    fn outputs(&self, chain: &Chain<4, 8>, z: [f64; 8], u: &InputSample) -> LinearSample {
        let qd: [f64; 4] = std::array::from_fn(|j| chain.rate(&z, j, u));
        let body = [z[0], z[1], qd[0], qd[1]];
        let wheels: [LinearWheel; 2] = std::array::from_fn(|w| {
            self.axles[w].outputs(body, [z[2 + w], qd[2 + w]], [u.height_m[w], u.rate_m_s[w]])
        });
        let (f_f, f_r) = (wheels[0].force_n, wheels[1].force_n);
        let a_y = (f_f + f_r) / self.mass_kg;
        let a_th = (self.axles[0].x_m * f_f + self.axles[1].x_m * f_r) / self.pitch_inertia_kg_m2;
        LinearSample {
            t_s: u.t_s,
            heave_m: z[0],
            pitch_rad: z[1],
            heave_velocity_m_s: qd[0],
            pitch_velocity_rad_s: qd[1],
            heave_acceleration_m_s2: a_y,
            pitch_acceleration_rad_s2: a_th,
            seat_acceleration_m_s2: a_y + self.seat_x_m * a_th,
            input: *u,
            wheels,
        }
    }
}
