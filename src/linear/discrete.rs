//! The exact one-step map of the half car for a first-order-hold input ([`super::stepper`]
//! runs its recurrence).
//!
//! The equations of motion M q̈ + C q̇ + K q = B_k u + B_c u̇ ([`HalfCarMatrices`]) have the
//! input rate u̇ on the right. Sampling u̇ like an ordinary input is what makes
//! `scipy.signal.lsim` err by ~4 % in peak heave on the paper's 36 ms pulse at 1 ms: u̇ of a
//! pulse jumps, and a held or interpolated u̇ does not integrate back to u. Here the rate term
//! is taken out of the input by the state change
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
//! to rounding. The same holds for the tyre's damping c_t·u̇ of a car with tyres.

use super::dims::{Exponential, Size};
use super::model::{HalfCarMatrices, Matrices, Matrices4};
use super::LinearError;
use crate::vehicle::Vehicle;
use nalgebra::SMatrix;

/// The exact one-step map of an `N`-DOF half car (state size `S` = 2N) in the transformed
/// state z = (q, q̇ − M⁻¹B_c u): z_{k+1} = Φ z_k + G₀ u_k + G₁ u_{k+1}.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DiscreteModel<const N: usize, const S: usize> {
    /// Timestep h, s.
    pub timestep_s: f64,
    /// State transition Φ = exp(A h).
    pub phi: SMatrix<f64, S, S>,
    /// Weight of the step's first input sample, Γ₁ − Γ₂.
    pub g0: SMatrix<f64, S, 2>,
    /// Weight of the step's last input sample, Γ₂.
    pub g1: SMatrix<f64, S, 2>,
    /// M⁻¹B_c: q̇ = p + this·u.
    pub rate_feedthrough: SMatrix<f64, N, 2>,
}

/// The paper's 2-DOF car's discretization.
pub type Discretization = DiscreteModel<2, 4>;
/// The 4-DOF car's discretization.
pub type Discretization4 = DiscreteModel<4, 8>;

impl<const N: usize, const S: usize> DiscreteModel<N, S> {
    /// The exact discretization of matrices `m` at `timestep_s` (> 0), from the exponential
    /// of the augmented matrix [A·h B·h 0; 0 0 I; 0 0 0] of size `A` = S + 4.
    pub fn of<const A: usize>(m: &HalfCarMatrices<N>, timestep_s: f64) -> Result<Self, LinearError>
    where
        Size: Exponential<A>,
    {
        assert_eq!(
            A,
            S + 4,
            "the augmented matrix holds the state and two inputs twice"
        );
        let minv = m.mass_inverse();
        let a = m.state_matrix_of::<S>();
        let rate_feedthrough = minv * m.input_damping;
        let lower = minv * (m.input_stiffness - m.damping * rate_feedthrough);
        let mut b = SMatrix::<f64, S, 2>::zeros();
        b.fixed_view_mut::<N, 2>(0, 0).copy_from(&rate_feedthrough);
        b.fixed_view_mut::<N, 2>(N, 0).copy_from(&lower);
        let h = timestep_s;
        let mut aug = SMatrix::<f64, A, A>::zeros();
        aug.fixed_view_mut::<S, S>(0, 0).copy_from(&(a * h));
        aug.fixed_view_mut::<S, 2>(0, S).copy_from(&(b * h));
        aug[(S, S + 2)] = 1.0;
        aug[(S + 1, S + 3)] = 1.0;
        let e = Size::exp(aug).ok_or(LinearError::Exponential { timestep_s })?;
        let phi: SMatrix<f64, S, S> = e.fixed_view::<S, S>(0, 0).into();
        let gamma1: SMatrix<f64, S, 2> = e.fixed_view::<S, 2>(0, S).into();
        let gamma2: SMatrix<f64, S, 2> = e.fixed_view::<S, 2>(0, S + 2).into();
        Ok(DiscreteModel {
            timestep_s,
            phi,
            g0: gamma1 - gamma2,
            g1: gamma2,
            rate_feedthrough,
        })
    }

    /// The transformed initial state z₀ = (q₀, q̇₀ − M⁻¹B_c u₀).
    pub fn initial_state(&self, q: [f64; N], qd: [f64; N], u: [f64; 2]) -> [f64; S] {
        let f = &self.rate_feedthrough;
        std::array::from_fn(|i| {
            if i < N {
                q[i]
            } else {
                let j = i - N;
                qd[j] - (f[(j, 0)] * u[0] + f[(j, 1)] * u[1])
            }
        })
    }
}

impl Discretization {
    /// The exact discretization of the paper's car at `timestep_s` (> 0).
    pub fn new(vehicle: &Vehicle, timestep_s: f64) -> Result<Discretization, LinearError> {
        Self::of::<8>(&Matrices::new(vehicle), timestep_s)
    }
}

impl Discretization4 {
    /// The exact discretization of a car with tyres at `timestep_s` (> 0); `None` without
    /// tyres.
    pub fn new(vehicle: &Vehicle, timestep_s: f64) -> Option<Result<Discretization4, LinearError>> {
        Some(Self::of::<12>(&Matrices4::new(vehicle)?, timestep_s))
    }
}
