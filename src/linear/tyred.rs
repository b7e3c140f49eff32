//! The time response of a car with tyres (4-DOF): the recurrence over q = (y, θ, y_f, y_r),
//! then the outputs at every sample, tyre forces and deflections included.

use super::discrete::Discretization4;
use super::response::{LinearResponse, WheelInputs};
use crate::scene::InitialState;
use crate::vehicle::{AxleId, Tyre, Vehicle};

/// One axle's constants for the output pass.
struct AxleConsts {
    x_m: f64,
    k: f64,
    c: f64,
    tyre: Tyre,
    static_load_n: f64,
}

impl AxleConsts {
    fn of(v: &Vehicle, id: AxleId) -> AxleConsts {
        let a = v.axle(id);
        AxleConsts {
            x_m: v.axle_x_m(id),
            k: a.stiffness_n_per_m,
            c: a.damping_ns_per_m,
            tyre: a.tyre.expect("a 4-DOF car has tyres on both axles"),
            static_load_n: v.static_tyre_load_n(id),
        }
    }

    /// (suspension deflection, suspension force on the body, dynamic tyre force) of this
    /// axle at body (y, θ), hub y_w and road u, and their rates.
    fn forces(&self, body: [f64; 4], hub: [f64; 2], road: [f64; 2]) -> (f64, f64, f64) {
        let [y, th, v_y, v_th] = body;
        let d = hub[0] - (y + self.x_m * th);
        let f = self.k * d + self.c * (hub[1] - (v_y + self.x_m * v_th));
        let t = self.tyre.stiffness_n_per_m * (road[0] - hub[0])
            + self.tyre.damping_ns_per_m * (road[1] - hub[1]);
        (d, f, t)
    }
}

/// Fills `out` with the response of the car with tyres `v` (discretized as `d`) to `inputs`.
pub(super) fn simulate(
    v: &Vehicle,
    d: &Discretization4,
    inputs: &WheelInputs,
    initial: &InitialState,
    n: usize,
    out: &mut LinearResponse,
) {
    let (uf, ur) = (&inputs.front_m, &inputs.rear_m);
    let z0 = d.initial_state(
        [
            initial.heave_m,
            initial.pitch_rad,
            initial.front_hub_m,
            initial.rear_hub_m,
        ],
        [
            initial.heave_velocity_m_s,
            initial.pitch_velocity_rad_s,
            0.0,
            0.0,
        ],
        [uf[0], ur[0]],
    );
    let mut states = Vec::with_capacity(n);
    d.recur(z0, uf, ur, |z| states.push(*z));
    let axles = [
        AxleConsts::of(v, AxleId::Front),
        AxleConsts::of(v, AxleId::Rear),
    ];
    let f = d.rate_feedthrough;
    let rates = [&inputs.front_rate_m_s, &inputs.rear_rate_m_s];
    for (i, z) in states.iter().enumerate() {
        let u = [uf[i], ur[i]];
        // q̇ = p + M⁻¹B_c u
        let qd: [f64; 4] = std::array::from_fn(|j| z[4 + j] + f[(j, 0)] * u[0] + f[(j, 1)] * u[1]);
        let body = [z[0], z[1], qd[0], qd[1]];
        let mut force = [0.0; 2];
        for w in 0..2 {
            let (def, fs, ft) = axles[w].forces(body, [z[2 + w], qd[2 + w]], [u[w], rates[w][i]]);
            let tyre = axles[w].tyre;
            force[w] = fs;
            let cols = out.wheel_columns_mut(w);
            cols[0].push(def);
            cols[1].push(fs);
            cols[2].push(z[2 + w]);
            cols[3].push(axles[w].static_load_n / tyre.stiffness_n_per_m + (u[w] - z[2 + w]));
            cols[4].push(axles[w].static_load_n + ft);
        }
        let a_y = (force[0] + force[1]) / v.mass_kg;
        let a_th = (axles[0].x_m * force[0] + axles[1].x_m * force[1]) / v.pitch_inertia_kg_m2;
        out.heave_m.push(z[0]);
        out.pitch_rad.push(z[1]);
        out.heave_velocity_m_s.push(qd[0]);
        out.pitch_velocity_rad_s.push(qd[1]);
        out.heave_acceleration_m_s2.push(a_y);
        out.pitch_acceleration_rad_s2.push(a_th);
        out.seat_acceleration_m_s2.push(a_y + v.seat_x_m * a_th);
    }
}

impl LinearResponse {
    /// One axle's columns (deflection, force, hub, tyre deflection, tyre force), in that
    /// order, for the output pass of a car with tyres.
    fn wheel_columns_mut(&mut self, axle: usize) -> [&mut Vec<f64>; 5] {
        if axle == 0 {
            [
                &mut self.front_deflection_m,
                &mut self.front_force_n,
                &mut self.front_hub_m,
                &mut self.front_tyre_deflection_m,
                &mut self.front_tyre_force_n,
            ]
        } else {
            [
                &mut self.rear_deflection_m,
                &mut self.rear_force_n,
                &mut self.rear_hub_m,
                &mut self.rear_tyre_deflection_m,
                &mut self.rear_tyre_force_n,
            ]
        }
    }
}
