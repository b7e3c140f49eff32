//! Metrics of sampled time series, the one definition of each that both models and the
//! comparison use: peaks, band exits, settling, NRMSE, active intervals.
//!
//! Every function takes plain slices (times in s, values in their own unit) and imports
//! nothing else of the crate; [`running`] keeps the same metrics sample by sample, and the
//! functions here are its accumulators run over a slice.

pub mod running;

use running::{BandExit, Intervals, Nrmse, Peak};

/// The value of largest magnitude, signed (0 for an empty slice).
pub fn peak_signed(values: &[f64]) -> f64 {
    peak(values).value
}

/// The [`Peak`] of a series, times counted in samples.
fn peak(values: &[f64]) -> Peak {
    let mut p = Peak::default();
    for &v in values {
        p.push(0.0, v);
    }
    p
}

/// Largest absolute value of a series (0 for an empty one).
pub fn peak_abs(values: &[f64]) -> f64 {
    values.iter().fold(0.0_f64, |m, v| m.max(v.abs()))
}

/// Index of the value of largest magnitude, the first of equal ones (0 for an empty slice).
pub fn argmax_abs(values: &[f64]) -> usize {
    peak(values).index
}

/// The time at which `values` last leave the band |v| ≤ `band`·max|v|, interpolated
/// linearly between the samples either side, s. `Some(t[0])` if they never leave it, `None`
/// if they are still outside it at the last sample.
pub fn band_exit_s(t_s: &[f64], values: &[f64], band: f64) -> Option<f64> {
    let mut exit = BandExit::new(band);
    for (&t, &v) in t_s.iter().zip(values) {
        exit.push(t, v);
    }
    exit.exit_s()
}

/// Share of the peak magnitude within which a settled series stays.
pub const SETTLE_BAND: f64 = 0.02;

/// Settling time, s: the time from `from_s` until heave and pitch both stay within
/// [`SETTLE_BAND`] of their peak magnitudes (peaks over the whole series); the last exit from
/// each band is interpolated between samples. 0 if both are already settled at `from_s`;
/// `None` if either is still outside its band at the end of the series.
pub fn settle_time_s(t_s: &[f64], heave_m: &[f64], pitch_rad: &[f64], from_s: f64) -> Option<f64> {
    let heave = band_exit_s(t_s, heave_m, SETTLE_BAND)?;
    let pitch = band_exit_s(t_s, pitch_rad, SETTLE_BAND)?;
    Some((heave.max(pitch) - from_s).max(0.0))
}

/// Normalized RMS error: RMS(`x` − `reference`) / (max − min of `reference`), over the
/// common length. NaN when the reference is constant or empty.
pub fn nrmse(x: &[f64], reference: &[f64]) -> f64 {
    nrmse_with_floor(x, reference, 0.0)
}

/// [`nrmse`] divided by the larger of the reference's range and `min_range` (in the series'
/// unit), so that a reference that barely moves (a flat road) gives the error against a
/// resolution, not a division by zero. NaN when empty, or when both are 0.
pub fn nrmse_with_floor(x: &[f64], reference: &[f64], min_range: f64) -> f64 {
    let mut e = Nrmse::default();
    for (&x, &r) in x.iter().zip(reference) {
        e.push(x, r);
    }
    e.value(min_range)
}

/// When a sampled input first departs from rest: the time of the last sample with
/// |y| ≤ `tolerance` before the first one above it, s. `None` if it never departs.
pub fn input_onset_s(t_s: &[f64], y: &[f64], tolerance: f64) -> Option<f64> {
    let first = y.iter().position(|v| v.abs() > tolerance)?;
    Some(t_s[first.saturating_sub(1)])
}

/// Time intervals in which `y` is non-zero (beyond `tolerance`), as (start, end) pairs, s.
/// An interval starts at the last sample at rest before it.
pub fn active_intervals(t_s: &[f64], y: &[f64], tolerance: f64) -> Vec<(f64, f64)> {
    intervals_where(t_s, y.iter().map(|v| v.abs() > tolerance))
}

/// Time intervals in which `flags` hold, as (start, end) pairs, s: from the last sample
/// before the flag rises to the first one after it falls (or the last sample).
pub fn intervals_where(t_s: &[f64], flags: impl IntoIterator<Item = bool>) -> Vec<(f64, f64)> {
    let mut intervals = Intervals::default();
    for (&t, on) in t_s.iter().zip(flags) {
        intervals.push(t, 0.0, on, f64::min);
    }
    intervals
        .finish()
        .into_iter()
        .map(|(a, b, _)| (a, b))
        .collect()
}

/// The first time `y` crosses below `level`, interpolated between the samples either side, s.
pub fn first_crossing_below_s(t_s: &[f64], y: &[f64], level: f64) -> Option<f64> {
    let k = (1..t_s.len().min(y.len())).find(|&k| y[k - 1] >= level && y[k] < level)?;
    let f = (y[k - 1] - level) / (y[k - 1] - y[k]);
    Some(t_s[k - 1] + f * (t_s[k] - t_s[k - 1]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nrmse_of_offset() {
        let r = [0.0, 1.0, 0.0, -1.0];
        let x = [0.1, 1.1, 0.1, -0.9];
        assert!((nrmse(&x, &r) - 0.05).abs() < 1e-12);
    }

    #[test]
    fn peaks_keep_their_sign_and_first_index() {
        assert_eq!(peak_signed(&[0.1, -0.3, 0.3]), -0.3);
        assert_eq!(peak_abs(&[0.1, -0.3, 0.2]), 0.3);
        assert_eq!(argmax_abs(&[0.1, -0.3, 0.3]), 1);
        assert_eq!(peak_signed(&[]), 0.0);
    }

    #[test]
    fn intervals_start_at_the_last_rest_sample() {
        let t = [0.0, 1.0, 2.0, 3.0, 4.0];
        let y = [0.0, 0.0, 1.0, 0.0, 2.0];
        assert_eq!(active_intervals(&t, &y, 1e-9), vec![(1.0, 3.0), (3.0, 4.0)]);
        assert_eq!(input_onset_s(&t, &y, 1e-9), Some(1.0));
    }
}
