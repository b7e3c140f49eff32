//! Range checks of single values, each error naming the key, the value and what is allowed.

use crate::scene::SceneError;

/// A bound on a number.
#[derive(Clone, Copy)]
pub(super) enum Bound {
    Positive,
    NonNegative,
    Any,
    NonZero,
}

impl Bound {
    fn ok(self, v: f64) -> bool {
        match self {
            Bound::Positive => v > 0.0,
            Bound::NonNegative => v >= 0.0,
            Bound::Any => true,
            Bound::NonZero => v != 0.0,
        }
    }

    fn words(self) -> &'static str {
        match self {
            Bound::Positive => "> 0",
            Bound::NonNegative => ">= 0",
            Bound::Any => "any finite number",
            Bound::NonZero => "any finite number but 0",
        }
    }
}

/// `value` if it is finite and within `bound`; else the error naming `key`.
pub(super) fn check(key: &str, value: f64, bound: Bound) -> Result<f64, SceneError> {
    if !value.is_finite() {
        return Err(SceneError::NotFinite {
            key: key.to_string(),
            value,
        });
    }
    if !bound.ok(value) {
        return Err(SceneError::OutOfRange {
            key: key.to_string(),
            value,
            allowed: bound.words().to_string(),
        });
    }
    Ok(value)
}

/// [`check`] for an optional key, `default` when absent.
pub(super) fn check_opt(
    key: &str,
    value: Option<f64>,
    bound: Bound,
    default: f64,
) -> Result<f64, SceneError> {
    value.map_or(Ok(default), |v| check(key, v, bound))
}

/// An integer key within `lo..=hi`, `default` when absent.
pub(super) fn check_int(
    key: &str,
    value: Option<i64>,
    lo: i64,
    hi: i64,
    default: usize,
) -> Result<usize, SceneError> {
    match value {
        None => Ok(default),
        Some(n) if (lo..=hi).contains(&n) => Ok(n as usize),
        Some(n) => Err(SceneError::OutOfRange {
            key: key.to_string(),
            value: n as f64,
            allowed: format!("an integer from {lo} to {hi}"),
        }),
    }
}

/// The choice named `value` among `choices`, `default` when absent.
pub(super) fn choice<T: Copy>(
    key: &str,
    value: Option<&str>,
    choices: &[(&str, T)],
    default: T,
) -> Result<T, SceneError> {
    let Some(value) = value else {
        return Ok(default);
    };
    choices
        .iter()
        .find(|(name, _)| *name == value)
        .map(|(_, v)| *v)
        .ok_or_else(|| SceneError::BadChoice {
            key: key.to_string(),
            value: value.to_string(),
            allowed: choices
                .iter()
                .map(|(n, _)| format!("\"{n}\""))
                .collect::<Vec<_>>()
                .join(", "),
        })
}
