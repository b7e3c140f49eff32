//! The linear model's errors: a car whose matrices cannot be solved, and a response that
//! cannot be made.

use crate::road::envelope::EnvelopeError;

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

/// An error of a time response ([`super::response::simulate`]).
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
    /// The model could not be discretized.
    #[error(transparent)]
    Linear(#[from] LinearError),
}
