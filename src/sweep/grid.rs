//! The grid: a base scene document and its axes, the values and the scene of each point, and
//! every point validated before any run.

use super::{Axis, SweepError, MAX_POINTS};
use crate::scene::{exclusive_sibling, EditedError, Scene, SceneDocument, SceneError};
use rayon::prelude::*;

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
        check_axes(&axes)?;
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
        self.base
            .edited(&pairs)
            .map_err(|e| self.point_error(&values, e))
    }

    /// A point's edit error as a sweep error: a key error names the swept key it is about,
    /// anything else the point's assignment.
    fn point_error(&self, values: &[f64], e: EditedError) -> SweepError {
        let point_err = |error: String| SweepError::Point {
            assignment: self.assignment(values),
            error,
        };
        match e {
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
            // A wrong type, found before any value is checked; the message names the key.
            EditedError::Scene(SceneError::Parse { message, .. }) => point_err(message),
            EditedError::Scene(e @ SceneError::WrongType { .. }) => point_err(e.to_string()),
            EditedError::Scene(other) => {
                point_err(format!("{}: {other}", self.base.path().display()))
            }
        }
    }
}

/// The axes on their own: each has values, no key twice, no two keys a scene cannot take
/// together (such as an axle's two damping keys).
fn check_axes(axes: &[Axis]) -> Result<(), SweepError> {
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
        if let Some(other) = exclusive_sibling(&a.key) {
            if axes[..i].iter().any(|b| b.key == other) {
                return Err(SweepError::Conflict {
                    a: other,
                    b: a.key.clone(),
                });
            }
        }
    }
    Ok(())
}
