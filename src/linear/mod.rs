//! The analytic half-car model, f64 throughout: the paper's 2-DOF car (heave + pitch) and
//! the 4-DOF car with unsprung masses and tyres.
//!
//! - [`model`]: mass, damping, stiffness and input matrices;
//! - [`mod@modes`]: undamped modes (generalized symmetric eigenproblem), oscillation centres,
//!   bounce/pitch/wheel-hop classification, damped modes from the state matrix;
//! - [`discrete`]: the exact discretization (matrix exponential);
//! - [`stepper`]: its recurrence and the outputs, one sample at a time;
//! - [`response`]: the time response to road inputs ([`inputs`]) and its outputs;
//! - [`frf`]: frequency response with the wheelbase delay;
//! - [`summary`]: a response's peaks, settling and tyre extremes, kept as it is stepped;
//! - [`validity`]: where the model with tyres predicts its own invalidity.

mod dims;
pub mod discrete;
pub mod frf;
pub mod inputs;
pub mod model;
pub mod modes;
pub mod response;
pub mod stepper;
pub mod summary;
pub mod validity;

pub use discrete::{Discretization, Discretization4};

/// The linear model of a car could not be solved: its matrices are not those of a vehicle
/// (the scene's plausibility bounds keep every scene clear of this).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LinearError {
    /// An eigenvalue solver did not converge, or its matrix is not finite.
    #[error("the {what} did not converge: the car's masses and stiffnesses give no modes")]
    Eigen {
        /// Which problem: the undamped modes or the damped ones.
        what: &'static str,
    },
    /// The state matrix times the timestep is not finite or too large to exponentiate.
    #[error("the state matrix times the timestep {timestep_s} s cannot be exponentiated: a mode is far faster than the step")]
    Exponential {
        /// The timestep, s.
        timestep_s: f64,
    },
}
pub use model::{Matrices, Matrices4};
pub use modes::{modes, Mode, ModeKind};
