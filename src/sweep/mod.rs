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
//! loaded like a file: the same serde stage (unknown keys denied) and the same
//! [`crate::scene::validate_in`]. [`Sweep::new`] does this for every point before any run, so a
//! bad value fails the sweep before work starts, with the key and the value named.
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
//! as it would alone, and a world of 8–16 cars costs 1.6–1.7 times less per car than a world
//! each (`cargo bench --bench scaling -- engine_cars`). A point's `step_cost_us` is then its
//! world's step time divided by the cars in it. A point whose
//! engine diverges is kept as a row with `diverged = 1` and NaN metrics. [`Shard`] splits the
//! points into equal contiguous parts for job arrays.

pub mod figure;

use crate::compare::{compare, compare_run, CompareError, CompareOptions, Comparison};
use crate::engine::{run_many, share_a_world};
use crate::output::Table;
use crate::scene::{EditedError, Scene, SceneDocument, SceneError, EXCLUSIVE_KEYS};
use crate::suggest::nearest;
use rayon::prelude::*;
use std::ops::Range;

pub use figure::SweepFigure;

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

/// One swept key and its values, in sweep order.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// Dotted scene key, such as `run.speed_kmh`.
    pub key: String,
    /// The values, in order.
    pub values: Vec<f64>,
}

/// Rounds to 12 significant digits, so `0.05 + 3 × 0.05` is 0.2, not 0.20000000000000004.
fn tidy(v: f64) -> f64 {
    if v == 0.0 || !v.is_finite() {
        return v;
    }
    format!("{v:.11e}").parse().unwrap_or(v)
}

fn parse_number(spec: &str, what: &str, text: &str) -> Result<f64, SweepError> {
    let t = text.trim();
    let v: f64 = t.parse().map_err(|_| SweepError::Syntax {
        spec: spec.to_string(),
        why: format!("{what} `{t}` is not a number"),
    })?;
    if !v.is_finite() {
        return Err(SweepError::Syntax {
            spec: spec.to_string(),
            why: format!("{what} `{t}` is not a finite number"),
        });
    }
    Ok(v)
}

impl Axis {
    /// Parses `KEY=START:STOP:STEP`, `KEY=a,b,c` or `KEY=a`.
    ///
    /// A range runs from START toward STOP by STEP and includes STOP when it lands on it
    /// (within 1e-9 of a step). The step must not be 0 and must point from START to STOP
    /// (negative for a falling range); START = STOP gives one value.
    pub fn parse(spec: &str) -> Result<Axis, SweepError> {
        let syntax = |why: &str| SweepError::Syntax {
            spec: spec.to_string(),
            why: why.to_string(),
        };
        let (key, values) = spec
            .split_once('=')
            .ok_or_else(|| syntax("no `=` between the key and its values"))?;
        let key = key.trim();
        if key.is_empty() {
            return Err(syntax("the key is empty"));
        }
        if key.split('.').any(|s| s.trim().is_empty()) {
            return Err(syntax("the key has an empty part between dots"));
        }
        if key.chars().any(char::is_whitespace) {
            return Err(syntax("the key contains a space"));
        }
        let values = values.trim();
        if values.is_empty() {
            return Err(syntax("no values after `=`"));
        }
        if values.contains(':') {
            if values.contains(',') {
                return Err(syntax("mixes a range `:` and a list `,`"));
            }
            let parts: Vec<&str> = values.split(':').collect();
            if parts.len() != 3 {
                return Err(syntax(&format!(
                    "a range has three parts START:STOP:STEP, this has {}",
                    parts.len()
                )));
            }
            let start = parse_number(spec, "START", parts[0])?;
            let stop = parse_number(spec, "STOP", parts[1])?;
            let step = parse_number(spec, "STEP", parts[2])?;
            let range_err = |why: String| SweepError::Range {
                key: key.to_string(),
                range: values.to_string(),
                why,
            };
            if step == 0.0 {
                return Err(range_err("the step is 0; it must not be".into()));
            }
            let span = stop - start;
            if span != 0.0 && span.signum() != step.signum() {
                return Err(range_err(format!(
                    "the step {step} goes away from STOP {stop} (START {start}); use a step of {}",
                    -step
                )));
            }
            let steps = span / step;
            if steps > (MAX_POINTS - 1) as f64 {
                return Err(range_err(format!(
                    "{steps:.0} steps, over the limit of {MAX_POINTS} points"
                )));
            }
            let n = (steps + 1e-9).floor() as usize + 1;
            let values = (0..n).map(|i| tidy(start + i as f64 * step)).collect();
            Ok(Axis {
                key: key.to_string(),
                values,
            })
        } else {
            let values = values
                .split(',')
                .enumerate()
                .map(|(i, t)| parse_number(spec, &format!("value {}", i + 1), t))
                .collect::<Result<Vec<f64>, _>>()?;
            Ok(Axis {
                key: key.to_string(),
                values,
            })
        }
    }
}

/// A part of the points for a job array: the `index`-th (from 1) of `count` equal contiguous
/// parts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// Which part, from 1.
    pub index: usize,
    /// How many parts.
    pub count: usize,
}

impl Shard {
    /// The whole sweep.
    pub const ALL: Shard = Shard { index: 1, count: 1 };

    /// Parses `I/N` with 1 ≤ I ≤ N.
    pub fn parse(spec: &str) -> Result<Shard, SweepError> {
        let err = |why: &str| SweepError::Shard {
            spec: spec.to_string(),
            why: why.to_string(),
        };
        let (i, n) = spec.split_once('/').ok_or_else(|| err("no `/`"))?;
        let index: usize = i
            .trim()
            .parse()
            .map_err(|_| err("I is not a whole number"))?;
        let count: usize = n
            .trim()
            .parse()
            .map_err(|_| err("N is not a whole number"))?;
        if count == 0 {
            return Err(err("N is 0"));
        }
        if index == 0 || index > count {
            return Err(err("I is out of 1..=N (shards count from 1)"));
        }
        Ok(Shard { index, count })
    }

    /// The point indices of this shard among `points`: `[(I−1)·P/N, I·P/N)`. The shards
    /// 1..=N tile `0..points` in order; their sizes differ by at most one.
    pub fn range(&self, points: usize) -> Range<usize> {
        let at = |i: usize| (i as u128 * points as u128 / self.count as u128) as usize;
        at(self.index - 1)..at(self.index)
    }
}

/// A grid of scene values over a base scene, validated at every point.
#[derive(Debug, Clone)]
pub struct Sweep {
    /// The base scene's `name`.
    pub name: String,
    /// The swept keys, outermost first.
    pub axes: Vec<Axis>,
    base: SceneDocument,
    points: usize,
}

impl Sweep {
    /// Sets up a sweep of `axes` over the scene document `base` and validates every point.
    pub fn new(base: SceneDocument, axes: Vec<Axis>) -> Result<Sweep, SweepError> {
        if axes.is_empty() {
            return Err(SweepError::NoAxis);
        }
        for (i, a) in axes.iter().enumerate() {
            if a.values.is_empty() {
                return Err(SweepError::Range {
                    key: a.key.clone(),
                    range: String::new(),
                    why: "no values".into(),
                });
            }
            if axes[..i].iter().any(|b| b.key == a.key) {
                return Err(SweepError::DuplicateKey { key: a.key.clone() });
            }
            for (x, y) in EXCLUSIVE_KEYS {
                let sibling = |own: &str, other: &str| {
                    a.key.strip_suffix(own).map(|stem| format!("{stem}{other}"))
                };
                let other = sibling(x, y).or_else(|| sibling(y, x));
                if let Some(other) = other {
                    if axes[..i].iter().any(|b| b.key == other) {
                        return Err(SweepError::Conflict {
                            a: other,
                            b: a.key.clone(),
                        });
                    }
                }
            }
        }
        let points = axes
            .iter()
            .try_fold(1usize, |n, a| n.checked_mul(a.values.len()))
            .unwrap_or(usize::MAX);
        if points > MAX_POINTS {
            return Err(SweepError::TooManyPoints {
                points,
                limit: MAX_POINTS,
            });
        }
        let sweep = Sweep {
            name: base.scene().name().to_string(),
            axes,
            base,
            points,
        };
        // Key errors first (they hold at every point), then each point in order.
        for a in &sweep.axes {
            sweep.base.check_key(&a.key).map_err(|e| SweepError::Key {
                key: e.key,
                why: e.why,
            })?;
        }
        (0..points)
            .into_par_iter()
            .map(|i| sweep.scene(i).map(drop))
            .find_first(Result::is_err)
            .unwrap_or(Ok(()))?;
        Ok(sweep)
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.points
    }

    /// True when the sweep has no point (an axis has no value; [`Axis::parse`] never gives
    /// one).
    pub fn is_empty(&self) -> bool {
        self.points == 0
    }

    /// The swept keys, outermost first.
    pub fn keys(&self) -> Vec<String> {
        self.axes.iter().map(|a| a.key.clone()).collect()
    }

    /// The values of point `index`, one per axis.
    pub fn values(&self, index: usize) -> Vec<f64> {
        let mut rest = index;
        let mut out = vec![0.0; self.axes.len()];
        for (k, a) in self.axes.iter().enumerate().rev() {
            out[k] = a.values[rest % a.values.len()];
            rest /= a.values.len();
        }
        out
    }

    fn assignment(&self, values: &[f64]) -> String {
        self.axes
            .iter()
            .zip(values)
            .map(|(a, v)| format!("{}={v}", a.key))
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// The scene of point `index`, validated as a file would be.
    pub fn scene(&self, index: usize) -> Result<Scene, SweepError> {
        let values = self.values(index);
        let pairs: Vec<(&str, f64)> = self
            .axes
            .iter()
            .zip(&values)
            .map(|(a, &v)| (a.key.as_str(), v))
            .collect();
        let point_err = |error: String| SweepError::Point {
            assignment: self.assignment(&values),
            error,
        };
        self.base.edited(&pairs).map_err(|e| match e {
            EditedError::Key(e) => SweepError::Key {
                key: e.key,
                why: e.why,
            },
            EditedError::Scene(SceneError::UnknownKey {
                key: field,
                expected,
                suggestion,
                ..
            }) => SweepError::Key {
                key: self
                    .axes
                    .iter()
                    .find(|a| a.key.split('.').any(|p| p == field))
                    .map_or(field.clone(), |a| a.key.clone()),
                why: format!(
                    "the scene format has no key `{field}` there{}; expected {expected}",
                    suggestion
                        .map(|c| format!(" (did you mean `{c}`?)"))
                        .unwrap_or_default()
                ),
            },
            // A wrong type, found before any value is checked.
            EditedError::Scene(SceneError::Parse { message, .. }) => point_err(message),
            EditedError::Scene(other) => {
                point_err(format!("{}: {other}", self.base.path().display()))
            }
        })
    }

    /// Compares every point of `range` on the current rayon pool. `on_point` is called once
    /// for each point (from any thread, after its world's run). Results are in index order,
    /// and the same for any number of threads and any batching.
    pub fn run(
        &self,
        range: Range<usize>,
        options: &CompareOptions,
        on_point: &(dyn Fn() + Sync),
    ) -> SweepResults {
        let scenes: Vec<(usize, Scene)> = range
            .map(|index| {
                let scene = self
                    .scene(index)
                    .expect("every point was validated by Sweep::new");
                (index, scene)
            })
            .collect();
        let worlds = batches(&scenes, batch_size(scenes.len()));
        let mut rows: Vec<PointResult> = worlds
            .into_par_iter()
            .flat_map_iter(|world| {
                let batch: Vec<&(usize, Scene)> = world.iter().map(|&k| &scenes[k]).collect();
                let outcomes = self.run_batch(&batch, options);
                for _ in &batch {
                    on_point();
                }
                outcomes
            })
            .collect();
        rows.sort_by_key(|r| r.index);
        SweepResults {
            keys: self.keys(),
            rows,
        }
    }

    /// The points of one batch as cars of one world; when a car diverges, each point again
    /// on its own (so the diverged point's error is its own, and the others' results are
    /// unchanged: a car moves the same alone as beside others).
    fn run_batch(&self, batch: &[&(usize, Scene)], options: &CompareOptions) -> Vec<PointResult> {
        let scenes: Vec<Scene> = batch.iter().map(|(_, s)| s.clone()).collect();
        let outcomes: Vec<Result<PointMetrics, CompareError>> = match run_many(&scenes) {
            Ok(runs) => runs
                .into_iter()
                .zip(&scenes)
                .map(|(run, scene)| compare_run(scene, run, options).map(|c| PointMetrics::new(&c)))
                .collect(),
            Err(_) => scenes
                .iter()
                .map(|scene| compare(scene, options).map(|c| PointMetrics::new(&c)))
                .collect(),
        };
        batch
            .iter()
            .zip(outcomes)
            .map(|(&&(index, _), outcome)| PointResult {
                index,
                values: self.values(index),
                outcome,
            })
            .collect()
    }
}

/// Most points run as cars of one world. 16 cars per world cost 1.7 times less per car than
/// a world each (8: 1.6; 32: 1.7 again, `cargo bench --bench scaling -- engine_cars`), and
/// fewer cars a world share out better among the threads.
pub const CARS_PER_WORLD: usize = 16;

/// Worlds a sweep is cut into at least, so that the threads can share them out evenly.
const MIN_WORLDS: usize = 8;

/// Cars per world for a sweep of `points`: [`CARS_PER_WORLD`], or fewer so that there are at
/// least [`MIN_WORLDS`] worlds to share among the threads. It depends on the points only,
/// not on the threads, so 1 and 2 threads do the same work.
fn batch_size(points: usize) -> usize {
    points.div_ceil(MIN_WORLDS).clamp(1, CARS_PER_WORLD)
}

/// Splits the points into worlds of at most `size` points that share the world's settings:
/// each run of consecutive points that can share one world is dealt out over
/// ceil(run / `size`) worlds like cards (point k of the run to world k mod the worlds), so
/// every world gets a like mix of the sweep (slow and fast points together) and the threads
/// finish together. Returns the points of each world, as indices into `scenes`.
fn batches(scenes: &[(usize, Scene)], size: usize) -> Vec<Vec<usize>> {
    let mut out = Vec::new();
    let mut start = 0;
    for i in 1..=scenes.len() {
        if i == scenes.len() || !share_a_world(&scenes[start].1, &scenes[i].1) {
            let worlds = (i - start).div_ceil(size);
            out.extend((0..worlds).map(|w| (start + w..i).step_by(worlds).collect::<Vec<_>>()));
            start = i;
        }
    }
    out
}

/// The metrics of one point, flat. Each field is a CSV column of the same name.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointMetrics {
    /// NRMSE of heave, engine vs the envelope prediction (fraction).
    pub nrmse_heave: f64,
    /// NRMSE of pitch, engine vs the envelope prediction (fraction).
    pub nrmse_pitch: f64,
    /// NRMSE of heave, engine vs the measured-path prediction (fraction).
    pub nrmse_heave_measured: f64,
    /// NRMSE of pitch, engine vs the measured-path prediction (fraction).
    pub nrmse_pitch_measured: f64,
    /// Engine heave peak, signed, m.
    pub engine_peak_heave_m: f64,
    /// Engine pitch peak, signed, rad.
    pub engine_peak_pitch_rad: f64,
    /// Envelope-prediction heave peak, signed, m.
    pub linear_peak_heave_m: f64,
    /// Envelope-prediction pitch peak, signed, rad.
    pub linear_peak_pitch_rad: f64,
    /// |engine peak heave| − |linear peak heave|, m.
    pub peak_heave_error_m: f64,
    /// |engine peak pitch| − |linear peak pitch|, rad.
    pub peak_pitch_error_rad: f64,
    /// Engine settling time, s; NaN when unsettled at the end.
    pub engine_settle_time_s: f64,
    /// Envelope-prediction settling time, s; NaN when unsettled.
    pub linear_settle_time_s: f64,
    /// Largest engine |pitch|, degrees.
    pub max_pitch_deg: f64,
    /// Number of lift-off intervals.
    pub lift_off_count: f64,
    /// Total airborne time of the wheels, s.
    pub lift_off_duration_s: f64,
    /// Largest wheel-to-road gap, m.
    pub max_lift_off_gap_m: f64,
    /// The verdict, 1 valid / 0 not.
    pub linear_valid: f64,
    /// Engine steps.
    pub steps: f64,
    /// Wall time per engine step, µs (varies run to run).
    pub step_cost_us: f64,
}

/// The result columns after the swept keys, in CSV order (`diverged` is 1 for a point whose
/// engine diverged, whose other metrics are then NaN and `linear_valid` 0).
pub const METRICS: &[&str] = &[
    "nrmse_heave",
    "nrmse_pitch",
    "nrmse_heave_measured",
    "nrmse_pitch_measured",
    "engine_peak_heave_m",
    "engine_peak_pitch_rad",
    "linear_peak_heave_m",
    "linear_peak_pitch_rad",
    "peak_heave_error_m",
    "peak_pitch_error_rad",
    "engine_settle_time_s",
    "linear_settle_time_s",
    "max_pitch_deg",
    "lift_off_count",
    "lift_off_duration_s",
    "max_lift_off_gap_m",
    "linear_valid",
    "diverged",
    "steps",
    "step_cost_us",
];

/// The metric name `name`, or an error listing the names.
pub fn check_metric(name: &str) -> Result<&'static str, SweepError> {
    METRICS
        .iter()
        .find(|m| **m == name)
        .copied()
        .ok_or_else(|| SweepError::Metric {
            name: name.to_string(),
            suggestion: nearest(name, METRICS.iter().copied())
                .map(|c| format!(" (did you mean `{c}`?)"))
                .unwrap_or_default(),
            allowed: METRICS.join(", "),
        })
}

impl PointMetrics {
    /// The flat metrics of a comparison.
    pub fn new(c: &Comparison) -> PointMetrics {
        let m = &c.metrics;
        PointMetrics {
            nrmse_heave: m.nrmse_heave,
            nrmse_pitch: m.nrmse_pitch,
            nrmse_heave_measured: m.nrmse_heave_measured,
            nrmse_pitch_measured: m.nrmse_pitch_measured,
            engine_peak_heave_m: m.engine.peak_heave_m,
            engine_peak_pitch_rad: m.engine.peak_pitch_rad,
            linear_peak_heave_m: m.linear.peak_heave_m,
            linear_peak_pitch_rad: m.linear.peak_pitch_rad,
            peak_heave_error_m: m.peak_heave_error_m,
            peak_pitch_error_rad: m.peak_pitch_error_rad,
            engine_settle_time_s: m.engine.settle_time_s.unwrap_or(f64::NAN),
            linear_settle_time_s: m.linear.settle_time_s.unwrap_or(f64::NAN),
            max_pitch_deg: m.max_pitch_deg,
            lift_off_count: m.lift_off.len() as f64,
            // `+ 0.0` turns the −0 of an empty sum into 0.
            lift_off_duration_s: m.lift_off_duration_s + 0.0,
            max_lift_off_gap_m: m.max_lift_off_gap_m + 0.0,
            linear_valid: if m.linear_valid { 1.0 } else { 0.0 },
            steps: c.engine.steps as f64,
            step_cost_us: c.engine.step_cost_us,
        }
    }
}

/// One point's outcome.
#[derive(Debug, Clone, PartialEq)]
pub struct PointResult {
    /// Index of the point in the whole sweep.
    pub index: usize,
    /// The swept values, one per axis.
    pub values: Vec<f64>,
    /// The metrics, or how the engine diverged.
    pub outcome: Result<PointMetrics, CompareError>,
}

impl PointResult {
    /// Metric `name` of [`METRICS`] at this point (NaN for a diverged point, except
    /// `diverged` = 1 and `linear_valid` = 0); `None` for an unknown name.
    pub fn metric(&self, name: &str) -> Option<f64> {
        let m = match &self.outcome {
            Ok(m) => m,
            Err(_) => {
                return METRICS.contains(&name).then_some(match name {
                    "diverged" => 1.0,
                    "linear_valid" => 0.0,
                    _ => f64::NAN,
                })
            }
        };
        Some(match name {
            "nrmse_heave" => m.nrmse_heave,
            "nrmse_pitch" => m.nrmse_pitch,
            "nrmse_heave_measured" => m.nrmse_heave_measured,
            "nrmse_pitch_measured" => m.nrmse_pitch_measured,
            "engine_peak_heave_m" => m.engine_peak_heave_m,
            "engine_peak_pitch_rad" => m.engine_peak_pitch_rad,
            "linear_peak_heave_m" => m.linear_peak_heave_m,
            "linear_peak_pitch_rad" => m.linear_peak_pitch_rad,
            "peak_heave_error_m" => m.peak_heave_error_m,
            "peak_pitch_error_rad" => m.peak_pitch_error_rad,
            "engine_settle_time_s" => m.engine_settle_time_s,
            "linear_settle_time_s" => m.linear_settle_time_s,
            "max_pitch_deg" => m.max_pitch_deg,
            "lift_off_count" => m.lift_off_count,
            "lift_off_duration_s" => m.lift_off_duration_s,
            "max_lift_off_gap_m" => m.max_lift_off_gap_m,
            "linear_valid" => m.linear_valid,
            "diverged" => 0.0,
            "steps" => m.steps,
            "step_cost_us" => m.step_cost_us,
            _ => return None,
        })
    }
}

/// The results of a sweep (or a shard of one), in point order.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepResults {
    /// The swept keys, outermost first.
    pub keys: Vec<String>,
    /// One row per point, in index order.
    pub rows: Vec<PointResult>,
}

impl SweepResults {
    /// Points whose engine diverged.
    pub fn diverged(&self) -> usize {
        self.rows.iter().filter(|r| r.outcome.is_err()).count()
    }

    /// Points where the linear model is valid.
    pub fn valid(&self) -> usize {
        self.rows
            .iter()
            .filter(|r| r.metric("linear_valid") == Some(1.0))
            .count()
    }

    /// Metric `name` at every row (see [`PointResult::metric`]).
    pub fn metric(&self, name: &str) -> Vec<f64> {
        self.rows
            .iter()
            .map(|r| r.metric(name).unwrap_or(f64::NAN))
            .collect()
    }

    /// The table: the swept keys, then [`METRICS`] (without `step_cost_us`, which is wall
    /// time, when `timing` is false).
    pub fn to_table(&self, timing: bool) -> Table {
        let mut t = Table::default();
        for (k, key) in self.keys.iter().enumerate() {
            t.push(key.clone(), self.rows.iter().map(|r| r.values[k]).collect());
        }
        for name in METRICS {
            if !timing && *name == "step_cost_us" {
                continue;
            }
            t.push(*name, self.metric(name));
        }
        t
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_and_lists() {
        let a = Axis::parse("obstacle.0.diameter_m=0.05:0.40:0.05").unwrap();
        assert_eq!(a.key, "obstacle.0.diameter_m");
        assert_eq!(a.values, vec![0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4]);
        assert_eq!(
            Axis::parse("k=10:5:-2.5").unwrap().values,
            vec![10.0, 7.5, 5.0]
        );
        assert_eq!(
            Axis::parse("k=1:2:0.3").unwrap().values,
            vec![1.0, 1.3, 1.6, 1.9]
        );
        assert_eq!(Axis::parse("k=3:3:1").unwrap().values, vec![3.0]);
        assert_eq!(
            Axis::parse("k = 1, 2.5 ,4").unwrap().values,
            vec![1.0, 2.5, 4.0]
        );
        for bad in [
            "k",
            "=1",
            "k=",
            "k=1:2",
            "k=a:2:1",
            "k=1,x",
            "k=1:2:1,3",
            "a..b=1",
            "k=inf",
        ] {
            assert!(
                matches!(Axis::parse(bad), Err(SweepError::Syntax { .. })),
                "{bad}"
            );
        }
        for bad in ["k=1:2:0", "k=5:1:1", "k=1:5:-1", "k=0:1e9:1e-9"] {
            assert!(
                matches!(Axis::parse(bad), Err(SweepError::Range { .. })),
                "{bad}"
            );
        }
    }

    #[test]
    fn shards_tile_the_points_in_order() {
        for points in [0, 1, 5, 20, 97] {
            for count in 1..=9 {
                let mut next = 0;
                for index in 1..=count {
                    let r = Shard { index, count }.range(points);
                    assert_eq!(r.start, next);
                    assert!(r.len() <= points / count + 1);
                    next = r.end;
                }
                assert_eq!(next, points);
            }
        }
        assert_eq!(Shard::parse("2/8").unwrap(), Shard { index: 2, count: 8 });
        for bad in ["0/3", "4/3", "1/0", "x/2", "1-2", "1/"] {
            assert!(Shard::parse(bad).is_err(), "{bad}");
        }
    }

    /// The worlds of a sweep: every point in exactly one, none over the size, each world's
    /// points sharing its settings, consecutive runs of compatible points dealt out like
    /// cards, and a point whose timestep differs never beside the others.
    #[test]
    fn worlds_deal_out_compatible_points() {
        let base = Scene::from_toml_str(
            "name = \"t\"\n[vehicle]\nmass_kg = 100\npitch_inertia_kg_m2 = 60\n\
             [vehicle.front]\ncg_distance_m = 0.7\nstiffness_n_per_m = 1e4\ndamping_ratio = 0.4\n\
             [vehicle.rear]\ncg_distance_m = 0.6\nstiffness_n_per_m = 1e4\ndamping_ratio = 0.4\n\
             [run]\nspeed_kmh = 10\nduration_s = 1\ntimestep_s = 0.001\n",
            std::path::Path::new("t.toml"),
        )
        .unwrap();
        let mut scenes: Vec<(usize, Scene)> = (0..21).map(|i| (i, base.clone())).collect();
        scenes[7].1.run.timestep_s = 0.0005;
        assert_eq!(batch_size(21), 3);
        let worlds = batches(&scenes, batch_size(21));
        let mut seen: Vec<usize> = worlds.iter().flatten().copied().collect();
        seen.sort();
        assert_eq!(seen, (0..21).collect::<Vec<_>>());
        for w in &worlds {
            assert!(!w.is_empty() && w.len() <= 3, "{w:?}");
            assert!(w
                .iter()
                .all(|&k| share_a_world(&scenes[w[0]].1, &scenes[k].1)));
        }
        // Points 0..7 over ceil(7/3) = 3 worlds, dealt: [0,3,6] [1,4] [2,5]; point 7 alone;
        // 8..21 (13 points) over 5 worlds: [8,13,18] [9,14,19] [10,15,20] [11,16] [12,17].
        assert_eq!(worlds[0], vec![0, 3, 6]);
        assert_eq!(worlds[2], vec![2, 5]);
        assert_eq!(worlds[3], vec![7]);
        assert_eq!(worlds[4], vec![8, 13, 18]);
        assert_eq!(worlds.len(), 9);
        assert_eq!(batch_size(0), 1);
        assert_eq!(batch_size(1000), CARS_PER_WORLD);
    }
}
