//! Parameter sweeps: a scene run through [`crate::compare`] at every point of a grid of
//! scene values, in parallel, with results in a fixed order.
//!
//! ## Axes and points
//!
//! An [`Axis`] is one scene key and its values, written `KEY=START:STOP:STEP` (STOP included
//! when the steps land on it) or `KEY=a,b,c`. `KEY` is the dotted path of a scene value:
//! `run.speed_kmh`, `vehicle.front.damping_ratio`, `obstacle.0.diameter_m` (a number indexes
//! the `[[obstacle]]` array from 0). Several axes span their cartesian product, the first
//! axis outermost: point `i` of axes with `n_0 … n_k` values has the mixed-radix digits of `i`
//! with the last axis varying fastest.
//!
//! ## Validation
//!
//! Each point is the scene file's TOML document with the point's values set in it, then
//! loaded like a file ([`crate::scene::SceneDocument::edited`]): the same serde stage (unknown
//! keys denied) and the same validation. [`Sweep::new`] does this for every point before any
//! run, so a bad value fails the sweep before work starts, with the key and the value named.
//!
//! Setting one of an axle's two damping keys (`damping_ratio`, `damping_ns_per_m`) removes the
//! other from that axle's table, since a scene takes exactly one of them.
//!
//! ## Results
//!
//! [`Sweep::run`] compares every point of a range on the current rayon pool and collects the
//! results by index, so they are the same whatever the number of threads. Consecutive points
//! that share the world's settings run as cars of one Rapier world, up to
//! [`CARS_PER_WORLD`] at a time ([`crate::engine::run_many`]): each car moves bit for bit
//! as it would alone, at less cost per car than a world each (`docs/performance.md`). A
//! point's `step_cost_us` is then its world's step time divided by the cars in it. A point
//! whose engine diverges is kept as a row with `diverged = 1` and NaN metrics. The result
//! columns are one table, [`COLUMNS`]. [`Shard`] splits the points into equal contiguous parts
//! for job arrays.
//!
//! ## Files
//!
//! - `spec.rs`: [`Axis`] and [`Shard`], parsed from their command-line text;
//! - `grid.rs`: [`Sweep`], the points, their values and scenes, validated up front;
//! - `batch.rs`: points dealt into worlds of cars and run on the rayon pool;
//! - `results.rs`: the result columns, a point's metrics and the results table;
//! - `figure/`: the heat map and the line plot.

mod batch;
pub mod figure;
mod grid;
mod results;
mod spec;

pub use batch::CARS_PER_WORLD;
pub use figure::SweepFigure;
pub use grid::Sweep;
pub use results::{
    check_metric, Column, PointMetrics, PointResult, SweepResults, COLUMNS, METRICS,
};
pub use spec::{Axis, Shard};

/// Most points a sweep may have.
pub const MAX_POINTS: usize = 1_000_000;

/// A sweep could not be set up. Every message names the key, value or part it is about.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SweepError {
    /// A `--set` argument that is not `KEY=START:STOP:STEP` or `KEY=a,b,c`.
    #[error("`{spec}`: {why}; expected KEY=START:STOP:STEP or KEY=a,b,c")]
    Syntax {
        /// The argument as given.
        spec: String,
        /// What is wrong.
        why: String,
    },
    /// A range whose step is zero, goes the wrong way, or gives too many points.
    #[error("{key}={range}: {why}")]
    Range {
        /// The key.
        key: String,
        /// The range as given.
        range: String,
        /// What is wrong.
        why: String,
    },
    /// The same key in two `--set` arguments.
    #[error("{key} is given twice; give each key once (a list `KEY=a,b,c` takes many values)")]
    DuplicateKey {
        /// The key.
        key: String,
    },
    /// Two keys that a scene cannot take together.
    #[error("{a} and {b} cannot both be swept: a scene takes only one of them")]
    Conflict {
        /// One key.
        a: String,
        /// The other.
        b: String,
    },
    /// A key that is not a numeric value of the scene format.
    #[error("{key}: {why}")]
    Key {
        /// The key.
        key: String,
        /// What is wrong.
        why: String,
    },
    /// A point whose scene is invalid (a value out of range, or a wrong type).
    #[error("{assignment}: {error}")]
    Point {
        /// `KEY=VALUE` for every axis at the point, comma separated.
        assignment: String,
        /// What validation said.
        error: String,
    },
    /// The grid has more points than [`MAX_POINTS`].
    #[error("the sweep has {points} points, over the limit of {limit}; use fewer values")]
    TooManyPoints {
        /// Points asked for (saturating).
        points: usize,
        /// [`MAX_POINTS`].
        limit: usize,
    },
    /// No axis.
    #[error("a sweep needs at least one axis: a key and its values")]
    NoAxis,
    /// A `--shard` argument that is not `I/N` with 1 ≤ I ≤ N.
    #[error("`{spec}`: {why}; expected I/N with 1 <= I <= N, such as 2/8")]
    Shard {
        /// The argument as given.
        spec: String,
        /// What is wrong.
        why: String,
    },
    /// A metric name that is not a result column.
    #[error("`{name}` is not a metric{suggestion}; allowed: {allowed}")]
    Metric {
        /// The name as given.
        name: String,
        /// ` (did you mean `x`?)` or empty.
        suggestion: String,
        /// The metric names.
        allowed: String,
    },
}
