//! Measured road profiles: a CSV of `x_m,height_m` rows, read once when the scene is loaded
//! and resampled onto a uniform grid for [`super::Shape::Samples`].
//!
//! ## The file
//!
//! - one `x_m,height_m` pair per line, in metres, x strictly increasing;
//! - an optional header line `x_m,height_m` first; blank lines and lines starting with `#`
//!   are skipped;
//! - at least two rows.
//!
//! Between rows the profile is linear. It is resampled at the smaller of the smallest row
//! spacing and [`super::random::MAX_DX_M`] (at most [`super::random::MAX_SAMPLES`] samples),
//! so every measured point of a profile with uniform spacing is kept exactly. Outside its
//! span the road is flat at 0: a profile should start and end at height 0 to avoid steps.

use super::random::{MAX_DX_M, MAX_SAMPLES};
use std::path::{Path, PathBuf};

/// What is wrong with a profile file.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}{}: {message}", file.display(), line.map(|l| format!(" line {l}")).unwrap_or_default())]
pub struct ProfileError {
    /// The CSV file.
    pub file: PathBuf,
    /// The line (1-based), when the problem is on one.
    pub line: Option<usize>,
    /// What is wrong.
    pub message: String,
}

/// A measured profile as read.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredProfile {
    /// Positions, m, strictly increasing.
    pub x_m: Vec<f64>,
    /// Heights, m.
    pub height_m: Vec<f64>,
}

/// Reads and checks a profile file.
pub fn load(path: &Path) -> Result<MeasuredProfile, ProfileError> {
    let err = |message: String| ProfileError {
        file: path.to_path_buf(),
        line: None,
        message,
    };
    if path.is_dir() {
        return Err(err("is a directory; expected a CSV of x_m,height_m".into()));
    }
    let bytes = std::fs::read(path).map_err(|e| err(format!("cannot read the profile: {e}")))?;
    let text = String::from_utf8(bytes)
        .map_err(|_| err("not a text file (not UTF-8); expected a CSV of x_m,height_m".into()))?;
    parse(&text, path)
}

/// Parses profile text; `file` names it in errors.
pub fn parse(text: &str, file: &Path) -> Result<MeasuredProfile, ProfileError> {
    let at = |line: usize, message: String| ProfileError {
        file: file.to_path_buf(),
        line: Some(line),
        message,
    };
    let mut x_m = Vec::new();
    let mut height_m = Vec::new();
    let mut first = true;
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let l = raw.trim();
        if l.is_empty() || l.starts_with('#') {
            continue;
        }
        let fields: Vec<&str> = l.split(',').map(str::trim).collect();
        if first && fields == ["x_m", "height_m"] {
            first = false;
            continue;
        }
        first = false;
        if fields.len() != 2 {
            return Err(at(
                line,
                format!(
                    "expected two fields `x_m,height_m`, found {} in {l:?}",
                    fields.len()
                ),
            ));
        }
        let number = |name: &str, s: &str| -> Result<f64, ProfileError> {
            let v: f64 = s
                .parse()
                .map_err(|_| at(line, format!("{name} {s:?} is not a number")))?;
            if v.is_finite() {
                Ok(v)
            } else {
                Err(at(line, format!("{name} {s:?} is not a finite number")))
            }
        };
        let x = number("x_m", fields[0])?;
        let h = number("height_m", fields[1])?;
        if let Some(&prev) = x_m.last() {
            if x <= prev {
                return Err(at(
                    line,
                    format!("x_m {x} does not increase (previous row has {prev}); rows must be in increasing x_m"),
                ));
            }
        }
        x_m.push(x);
        height_m.push(h);
    }
    if x_m.len() < 2 {
        return Err(ProfileError {
            file: file.to_path_buf(),
            line: None,
            message: format!(
                "needs at least two rows of x_m,height_m, found {}",
                x_m.len()
            ),
        });
    }
    Ok(MeasuredProfile { x_m, height_m })
}

impl MeasuredProfile {
    /// The span, m.
    pub fn span_m(&self) -> f64 {
        self.x_m[self.x_m.len() - 1] - self.x_m[0]
    }

    /// Height at `x` (the file's coordinate), linear between rows; clamped at the ends.
    pub fn height_at(&self, x: f64) -> f64 {
        let j = self.x_m.partition_point(|&v| v <= x);
        if j == 0 {
            return self.height_m[0];
        }
        if j >= self.x_m.len() {
            return self.height_m[self.height_m.len() - 1];
        }
        let (x0, x1) = (self.x_m[j - 1], self.x_m[j]);
        let f = (x - x0) / (x1 - x0);
        self.height_m[j - 1] + f * (self.height_m[j] - self.height_m[j - 1])
    }

    /// Resampled on a uniform grid from the first row: (dx m, heights m).
    pub fn resample(&self) -> (f64, Vec<f64>) {
        let span = self.span_m();
        let min_gap = self
            .x_m
            .windows(2)
            .map(|w| w[1] - w[0])
            .fold(f64::INFINITY, f64::min);
        let dx = min_gap.min(MAX_DX_M).max(span / (MAX_SAMPLES - 1) as f64);
        let intervals = ((span / dx - 1e-9).ceil() as usize).max(1);
        let dx = span / intervals as f64;
        let x0 = self.x_m[0];
        let heights = (0..=intervals)
            .map(|j| self.height_at(x0 + j as f64 * dx))
            .collect();
        (dx, heights)
    }
}
