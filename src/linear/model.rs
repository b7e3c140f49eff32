//! The equations of motion in matrix form, in the project's axes (y up, θ nose up, front axle
//! at x_f = +l_f, rear at x_r = −l_r):
//!
//! M q̈ + C q̇ + K q = B_k u + B_c u̇,  u = (u_f, u_r) the road inputs.
//!
//! - **2-DOF** (the paper's car, a rigid wheel): q = (y, θ), u the wheel-centre heights. The
//!   suspension force of axle i is F_i = k_i (u_i − y − x_i θ) + c_i (u̇_i − ẏ − x_i θ̇), with
//!   M ÿ = F_f + F_r and J θ̈ = x_f F_f + x_r F_r.
//! - **4-DOF** (with tyres): q = (y, θ, y_f, y_r), y_i the wheel-centre (hub) heights and u the
//!   road under the tyres (the envelope of the tyre's radius). The suspension force is
//!   F_i = k_i (y_i − y − x_i θ) + c_i (ẏ_i − ẏ − x_i θ̇) on the body, and the unsprung mass
//!   carries m_i ÿ_i = −F_i + k_t,i (u_i − y_i) + c_t,i (u̇_i − ẏ_i).
//!
//! Every matrix is symmetric. (The paper's eq. 3 prints the upper off-diagonal terms with a
//! wrong sign; its eqs. 1 and 2 agree with these, with y and θ of opposite sign.)

use crate::vehicle::{AxleId, Vehicle};
use nalgebra::{Matrix4, SMatrix};

/// Mass, damping, stiffness and input matrices of a half car with `N` degrees of freedom
/// (2: heave and pitch; 4: with the two wheel-centre heights).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfCarMatrices<const N: usize> {
    /// Mass matrix diag(M, J0[, m_f, m_r]), kg and kg·m².
    pub mass: SMatrix<f64, N, N>,
    /// Damping matrix, N·s/m, N·s, N·m·s.
    pub damping: SMatrix<f64, N, N>,
    /// Stiffness matrix, N/m, N, N·m.
    pub stiffness: SMatrix<f64, N, N>,
    /// Input matrix of the road heights (u_f, u_r).
    pub input_stiffness: SMatrix<f64, N, 2>,
    /// Input matrix of the road height rates (u̇_f, u̇_r).
    pub input_damping: SMatrix<f64, N, 2>,
}

/// The paper's 2-DOF car (heave, pitch).
pub type Matrices = HalfCarMatrices<2>;
/// The 4-DOF car (heave, pitch, front and rear wheel-centre heights).
pub type Matrices4 = HalfCarMatrices<4>;

/// The body rows of a spring (or damper) set k_f, k_r at x_f, x_r: the body's 2×2 block and
/// its coupling to the two axles' points.
fn body_block(kf: f64, kr: f64, xf: f64, xr: f64) -> ([[f64; 2]; 2], [[f64; 2]; 2]) {
    let sym = [
        [kf + kr, kf * xf + kr * xr],
        [kf * xf + kr * xr, kf * xf * xf + kr * xr * xr],
    ];
    let input = [[kf, kr], [kf * xf, kr * xr]];
    (sym, input)
}

impl Matrices {
    /// The matrices of the paper's car: each axle's spring is its equivalent stiffness, the
    /// wheel rigid.
    pub fn new(v: &Vehicle) -> Matrices {
        let (xf, xr) = (v.axle_x_m(AxleId::Front), v.axle_x_m(AxleId::Rear));
        let two = |(sym, input): ([[f64; 2]; 2], [[f64; 2]; 2])| {
            let m = |a: [[f64; 2]; 2]| SMatrix::<f64, 2, 2>::from(a).transpose();
            (m(sym), m(input))
        };
        let k = |id| v.axle(id).equivalent_stiffness_n_per_m();
        let c = |id| v.axle(id).damping_ns_per_m;
        let (stiffness, input_stiffness) =
            two(body_block(k(AxleId::Front), k(AxleId::Rear), xf, xr));
        let (damping, input_damping) = two(body_block(c(AxleId::Front), c(AxleId::Rear), xf, xr));
        Matrices {
            mass: SMatrix::from([[v.mass_kg, 0.0], [0.0, v.pitch_inertia_kg_m2]]),
            damping,
            stiffness,
            input_stiffness,
            input_damping,
        }
    }
}

/// The 4×4 matrix of a suspension set s_f, s_r between body and wheels, with the tyre set
/// t_f, t_r between wheels and road; and its 4×2 input from the road.
fn four_dof_block(s: [f64; 2], t: [f64; 2], x: [f64; 2]) -> (Matrix4<f64>, SMatrix<f64, 4, 2>) {
    let (body, coupling) = body_block(s[0], s[1], x[0], x[1]);
    let mut m = Matrix4::zeros();
    for i in 0..2 {
        for j in 0..2 {
            m[(i, j)] = body[i][j];
            m[(i, 2 + j)] = -coupling[i][j];
            m[(2 + j, i)] = -coupling[i][j];
        }
        m[(2 + i, 2 + i)] = s[i] + t[i];
    }
    let mut input = SMatrix::<f64, 4, 2>::zeros();
    input[(2, 0)] = t[0];
    input[(3, 1)] = t[1];
    (m, input)
}

impl Matrices4 {
    /// The matrices of a car with tyres ([`Vehicle::has_tyres`]); `None` for the paper's
    /// rigid-wheel car.
    pub fn new(v: &Vehicle) -> Option<Matrices4> {
        let (tf, tr) = (v.front.tyre?, v.rear.tyre?);
        let x = [v.axle_x_m(AxleId::Front), v.axle_x_m(AxleId::Rear)];
        let (stiffness, input_stiffness) = four_dof_block(
            [v.front.stiffness_n_per_m, v.rear.stiffness_n_per_m],
            [tf.stiffness_n_per_m, tr.stiffness_n_per_m],
            x,
        );
        let (damping, input_damping) = four_dof_block(
            [v.front.damping_ns_per_m, v.rear.damping_ns_per_m],
            [tf.damping_ns_per_m, tr.damping_ns_per_m],
            x,
        );
        Some(Matrices4 {
            mass: Matrix4::from_diagonal(&nalgebra::Vector4::new(
                v.mass_kg,
                v.pitch_inertia_kg_m2,
                tf.unsprung_mass_kg,
                tr.unsprung_mass_kg,
            )),
            damping,
            stiffness,
            input_stiffness,
            input_damping,
        })
    }
}

impl<const N: usize> HalfCarMatrices<N> {
    /// The inverse of the (diagonal) mass matrix.
    pub fn mass_inverse(&self) -> SMatrix<f64, N, N> {
        SMatrix::from_fn(|i, j| if i == j { 1.0 / self.mass[(i, i)] } else { 0.0 })
    }

    /// State matrix A of ẋ = A x for x = (q, q̇), without input; `S` = 2N.
    pub fn state_matrix_of<const S: usize>(&self) -> SMatrix<f64, S, S> {
        assert_eq!(S, 2 * N, "the state of an N-DOF car has 2N entries");
        let minv = self.mass_inverse();
        let mk = -minv * self.stiffness;
        let mc = -minv * self.damping;
        let mut a = SMatrix::<f64, S, S>::zeros();
        for i in 0..N {
            a[(i, N + i)] = 1.0;
        }
        a.fixed_view_mut::<N, N>(N, 0).copy_from(&mk);
        a.fixed_view_mut::<N, N>(N, N).copy_from(&mc);
        a
    }
}

impl Matrices {
    /// State matrix A of ẋ = A x for x = (y, θ, ẏ, θ̇), without input.
    pub fn state_matrix(&self) -> Matrix4<f64> {
        self.state_matrix_of::<4>()
    }
}

impl Matrices4 {
    /// State matrix A of ẋ = A x for x = (q, q̇), q = (y, θ, y_f, y_r), without input.
    pub fn state_matrix(&self) -> SMatrix<f64, 8, 8> {
        self.state_matrix_of::<8>()
    }
}
