//! The analytic 2-DOF half-car model (heave + pitch), f64 throughout.
//!
//! - [`model`]: mass, damping, stiffness and input matrices;
//! - [`mod@modes`]: undamped modes (generalized symmetric eigenproblem), oscillation centres,
//!   bounce/pitch classification, damped modes from the state matrix;
//! - [`response`]: exact time response to wheel inputs (matrix exponential);
//! - [`frf`]: frequency response with the wheelbase delay.

pub mod frf;
pub mod model;
pub mod modes;
pub mod response;

pub use model::Matrices;
pub use modes::{modes, Mode, ModeKind};
