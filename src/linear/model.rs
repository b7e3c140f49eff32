//! The 2-DOF equations of motion in matrix form, in the project's axes (y up, θ nose up,
//! front axle at +l_f):
//!
//! M q̈ + C q̇ + K q = B_k u + B_c u̇,  q = (y, θ), u = (y_f, y_r) the wheel-centre inputs.
//!
//! With the front suspension force F_f = k_f (y_f − y − l_f θ) + c_f (ẏ_f − ẏ − l_f θ̇) and the
//! rear F_r = k_r (y_r − y + l_r θ) + c_r (…), M ÿ = F_f + F_r and J θ̈ = l_f F_f − l_r F_r.
//! The matrices are symmetric. (The paper's eq. 3 prints the upper off-diagonal terms with a
//! wrong sign; its eqs. 1 and 2 agree with these, with y and θ of opposite sign.)

use crate::vehicle::Vehicle;
use nalgebra::{Matrix2, Matrix4, Vector2};

/// Mass, damping, stiffness and input matrices of the half car.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Matrices {
    /// Mass matrix diag(M, J0), kg and kg·m².
    pub mass: Matrix2<f64>,
    /// Damping matrix, N·s/m, N·s, N·m·s.
    pub damping: Matrix2<f64>,
    /// Stiffness matrix, N/m, N, N·m.
    pub stiffness: Matrix2<f64>,
    /// Input matrix of the wheel heights (y_f, y_r).
    pub input_stiffness: Matrix2<f64>,
    /// Input matrix of the wheel height rates (ẏ_f, ẏ_r).
    pub input_damping: Matrix2<f64>,
}

fn coupling(front_rate: f64, rear_rate: f64, lf: f64, lr: f64) -> (Matrix2<f64>, Matrix2<f64>) {
    let sym = Matrix2::new(
        front_rate + rear_rate,
        front_rate * lf - rear_rate * lr,
        front_rate * lf - rear_rate * lr,
        front_rate * lf * lf + rear_rate * lr * lr,
    );
    let input = Matrix2::new(front_rate, rear_rate, front_rate * lf, -rear_rate * lr);
    (sym, input)
}

impl Matrices {
    /// The matrices of a vehicle.
    pub fn new(v: &Vehicle) -> Matrices {
        let (lf, lr) = (v.front.cg_distance_m, v.rear.cg_distance_m);
        let (stiffness, input_stiffness) =
            coupling(v.front.stiffness_n_per_m, v.rear.stiffness_n_per_m, lf, lr);
        let (damping, input_damping) =
            coupling(v.front.damping_ns_per_m, v.rear.damping_ns_per_m, lf, lr);
        Matrices {
            mass: Matrix2::new(v.mass_kg, 0.0, 0.0, v.pitch_inertia_kg_m2),
            damping,
            stiffness,
            input_stiffness,
            input_damping,
        }
    }

    /// The inverse of the (diagonal) mass matrix.
    pub fn mass_inverse(&self) -> Matrix2<f64> {
        Matrix2::new(1.0 / self.mass[(0, 0)], 0.0, 0.0, 1.0 / self.mass[(1, 1)])
    }

    /// State matrix A of ẋ = A x for x = (y, θ, ẏ, θ̇), without input.
    pub fn state_matrix(&self) -> Matrix4<f64> {
        let minv = self.mass_inverse();
        let mk = -minv * self.stiffness;
        let mc = -minv * self.damping;
        let mut a = Matrix4::zeros();
        a[(0, 2)] = 1.0;
        a[(1, 3)] = 1.0;
        a.fixed_view_mut::<2, 2>(2, 0).copy_from(&mk);
        a.fixed_view_mut::<2, 2>(2, 2).copy_from(&mc);
        a
    }

    /// Generalized force on (y, θ) from body state and wheel inputs.
    pub fn force(
        &self,
        q: Vector2<f64>,
        qd: Vector2<f64>,
        u: Vector2<f64>,
        ud: Vector2<f64>,
    ) -> Vector2<f64> {
        self.input_stiffness * u + self.input_damping * ud - self.stiffness * q - self.damping * qd
    }
}
