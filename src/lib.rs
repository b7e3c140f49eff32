//! # halfcar
//!
//! Ride (vertical) dynamics of a vehicle modelled as a half car: one sprung body that heaves
//! and pitches on a front and a rear suspension. Two models of the same car:
//!
//! - [`linear`]: the analytic 2-DOF model of Matos et al. (CILAMCE 2020): modes, damping,
//!   exact time response and frequency response;
//! - [`engine`]: the car in the Rapier physics engine, wheels rolling over obstacle colliders.
//!
//! ## Conventions
//!
//! - SI units inside; km/h and degrees only at the edges. Every name says its unit
//!   (`heave_m`, `speed_kmh`).
//! - Axes: x forward (direction of travel), y up, z to the right; right-handed. Gravity −y.
//! - Heave `y`: CG displacement from static equilibrium, positive up.
//! - Pitch `θ`: rotation about +z from static equilibrium, positive nose up.
//! - The front axle is at x = +l_f, the rear at x = −l_r; a body point at x moves y + xθ.
//! - Road coordinate `s`: distance along the track from the front tyre's contact point at
//!   t = 0. An obstacle's `at_m` is its start in `s`.
//!
//! ## Modules
//!
//! - [`scene`]: the TOML scene format, loaded in two stages (file → validated [`scene::Scene`]);
//! - [`vehicle`]: parameters and derived values (axle loads, eq. 7 damping ratios);
//! - [`road`]: obstacles as geometry;
//! - [`linear`]: the analytic model;
//! - [`engine`]: the Rapier model;
//! - [`comfort`]: ISO 2631-1 W_k weighting, a_w, VDV and the Annex C comfort band;
//! - [`compare`]: engine vs linear model, metrics and the validity verdict;
//! - [`criteria`]: design checks with their sources;
//! - [`plot`]: PNG/SVG figures;
//! - [`output`]: atomic file output and CSV tables;
//! - [`record`]: MCAP recordings of engine runs for Foxglove;
//! - [`sweep`]: parameter sweeps over scene values, in parallel, and the validity map;
//! - [`report`]: the self-contained HTML design report.

pub mod comfort;
pub mod compare;
pub mod criteria;
pub mod engine;
pub mod linear;
pub mod output;
pub mod plot;
pub mod record;
pub mod report;
pub mod road;
pub mod scene;
pub mod series;
mod suggest;
pub mod sweep;
pub mod vehicle;

pub use scene::Scene;
pub use vehicle::{AxleId, Vehicle};
