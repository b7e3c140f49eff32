//! Scalar metrics of a time series, shared by the engine and anyone comparing models.
//!
//! Kept free of Rapier so the comparison code can call the same definitions.

/// Largest absolute value of a series (0 for an empty one).
pub fn peak_abs(x: &[f64]) -> f64 {
    x.iter().fold(0.0_f64, |m, v| m.max(v.abs()))
}

/// Settling time, s: the project's one definition, shared with the linear model
/// ([`crate::linear::response::settle_time_s`]): the time from `from_s` until heave and pitch
/// both stay within 2 % of their peak magnitudes; `None` if the series ends unsettled.
pub use crate::linear::response::settle_time_s;

/// Normalized RMS error: RMS(`x` − `reference`) / (max − min of `reference`), over the
/// common length. NaN when the reference is constant.
pub fn nrmse(x: &[f64], reference: &[f64]) -> f64 {
    let n = x.len().min(reference.len());
    if n == 0 {
        return f64::NAN;
    }
    let sq: f64 = (0..n).map(|i| (x[i] - reference[i]).powi(2)).sum();
    let (lo, hi) = reference[..n]
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        });
    (sq / n as f64).sqrt() / (hi - lo)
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
}
