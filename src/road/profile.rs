//! Measured road profiles: a CSV of `x_m,height_m` rows, read once when the scene is loaded
//! and resampled onto a uniform grid for [`super::Shape::Samples`].
//!
//! ## The file
//!
//! - one `x_m,height_m` pair per line, in metres, x strictly increasing;
//! - an optional header line `x_m,height_m` first; blank lines and lines starting with `#`
//!   are skipped;
//! - at least two rows;
//! - CSV as spreadsheets write it (read with the `csv` crate): a UTF-8 byte-order mark, quoted
//!   fields (`"x_m","height_m"`), CRLF line ends;
//! - a regular file of at most [`MAX_PROFILE_BYTES`]: a FIFO or a device is refused before
//!   it is opened.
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

/// The most a profile file may hold, bytes (256 MiB: some 10 million rows).
pub const MAX_PROFILE_BYTES: u64 = 256 << 20;

/// Reads and checks a profile file.
pub fn load(path: &Path) -> Result<MeasuredProfile, ProfileError> {
    use crate::input::{read_limited, ReadError};
    let err = |message: String| ProfileError {
        file: path.to_path_buf(),
        line: None,
        message,
    };
    let bytes = read_limited(path, MAX_PROFILE_BYTES, false).map_err(|e| {
        err(match e {
            ReadError::Io(e) => format!("cannot read the profile: {e}"),
            ReadError::Directory => "is a directory; expected a CSV of x_m,height_m".into(),
            ReadError::NotAFile(kind) => {
                format!("is a {kind}, not a regular file; expected a CSV of x_m,height_m")
            }
            ReadError::TooLarge => format!(
                "is larger than the limit of {MAX_PROFILE_BYTES} bytes ({} MiB) for a profile",
                MAX_PROFILE_BYTES >> 20
            ),
        })
    })?;
    let text = String::from_utf8(bytes)
        .map_err(|_| err("not a text file (not UTF-8); expected a CSV of x_m,height_m".into()))?;
    parse(&text, path)
}

/// Parses profile text; `file` names it in errors. Quoted text is at most a short, escaped
/// excerpt, whatever the file holds.
pub fn parse(text: &str, file: &Path) -> Result<MeasuredProfile, ProfileError> {
    let at = |line: usize, message: String| ProfileError {
        file: file.to_path_buf(),
        line: Some(line),
        message,
    };
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .trim(csv::Trim::All)
        .comment(Some(b'#'))
        .from_reader(text.as_bytes());
    let mut x_m = Vec::new();
    let mut height_m = Vec::new();
    let mut first = true;
    for record in reader.records() {
        let record = record.map_err(|e| {
            let line = e.position().map_or(1, |p| line_of(text, p.byte()));
            at(line, format!("not CSV: {e}"))
        })?;
        // The line from the byte offset, only on an error: csv's own line count misses CRLF.
        let byte = record.position().map_or(0, |p| p.byte());
        let line = || line_of(text, byte);
        let fields: Vec<&str> = record.iter().collect();
        if fields.iter().all(|f| f.is_empty()) {
            continue;
        }
        if std::mem::take(&mut first) && fields == ["x_m", "height_m"] {
            continue;
        }
        let (x, h) = row(&fields, |m| at(line(), m))?;
        if let Some(&prev) = x_m.last() {
            if x <= prev {
                return Err(at(
                    line(),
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

/// The 1-based line of the record that starts at byte `offset` in `text` (after a CR, csv
/// starts the next record on the LF of a CRLF, so line ends are skipped first).
fn line_of(text: &str, offset: u64) -> usize {
    let bytes = text.as_bytes();
    let mut end = (offset as usize).min(bytes.len());
    while end < bytes.len() && matches!(bytes[end], b'\r' | b'\n') {
        end += 1;
    }
    bytes[..end].iter().filter(|&&b| b == b'\n').count() + 1
}

/// One row's two numbers; `err` makes the error of its line.
fn row(fields: &[&str], err: impl Fn(String) -> ProfileError) -> Result<(f64, f64), ProfileError> {
    use crate::input::excerpt;
    if fields.len() != 2 {
        return Err(err(format!(
            "expected two fields `x_m,height_m`, found {} in {}",
            fields.len(),
            excerpt(&fields.join(","), 40)
        )));
    }
    let number = |name: &str, s: &str| -> Result<f64, ProfileError> {
        let v: f64 = s
            .parse()
            .map_err(|_| err(format!("{name} {} is not a number", excerpt(s, 40))))?;
        if v.is_finite() {
            Ok(v)
        } else {
            Err(err(format!(
                "{name} {} is not a finite number",
                excerpt(s, 40)
            )))
        }
    };
    Ok((number("x_m", fields[0])?, number("height_m", fields[1])?))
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
