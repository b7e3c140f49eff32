//! Scalar metrics of a time series, shared by the engine and anyone comparing models.
//!
//! Kept free of Rapier so the linear model and the comparison code can call the same
//! definitions.

/// Fraction of the peak magnitude that counts as settled in [`settle_time_s`]: 2 %.
pub const SETTLE_BAND: f64 = 0.02;

/// Largest absolute value of a series (0 for an empty one).
pub fn peak_abs(x: &[f64]) -> f64 {
    x.iter().fold(0.0_f64, |m, v| m.max(v.abs()))
}

/// Settling time, s: the time from `from_s` until heave and pitch both stay within
/// [`SETTLE_BAND`] (2 %) of their peak magnitudes (the peaks over the whole series) for the rest
/// of the series.
///
/// `t_s`, `heave_m` and `pitch_rad` are equally long samples. `from_s` is when the input that
/// excites the body begins (the rear wheel's input for a road run, 0 for a free vibration).
/// Returns `None` when the series ends outside the band (it has not settled yet), and 0 when
/// it never leaves the band after `from_s`.
pub fn settle_time_s(t_s: &[f64], heave_m: &[f64], pitch_rad: &[f64], from_s: f64) -> Option<f64> {
    let n = t_s.len().min(heave_m.len()).min(pitch_rad.len());
    let band_h = SETTLE_BAND * peak_abs(&heave_m[..n]);
    let band_p = SETTLE_BAND * peak_abs(&pitch_rad[..n]);
    let outside = |i: usize| heave_m[i].abs() > band_h || pitch_rad[i].abs() > band_p;
    let last_out = (0..n).rev().find(|&i| t_s[i] >= from_s && outside(i));
    match last_out {
        None => Some(0.0),
        Some(i) if i + 1 >= n => None,
        Some(i) => Some((t_s[i + 1] - from_s).max(0.0)),
    }
}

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
    fn settle_time_of_a_decay() {
        let t: Vec<f64> = (0..1001).map(|i| i as f64 * 0.01).collect();
        let h: Vec<f64> = t.iter().map(|t| (-t).exp()).collect();
        let p = vec![0.0; t.len()];
        // exp(-t) = 0.02 at t = ln 50 = 3.912 s.
        let ts = settle_time_s(&t, &h, &p, 0.0).unwrap();
        assert!((ts - 50f64.ln()).abs() < 0.011, "{ts}");
        assert_eq!(settle_time_s(&t[..100], &h[..100], &p[..100], 0.0), None);
    }

    #[test]
    fn nrmse_of_offset() {
        let r = [0.0, 1.0, 0.0, -1.0];
        let x = [0.1, 1.1, 0.1, -0.9];
        assert!((nrmse(&x, &r) - 0.05).abs() < 1e-12);
    }
}
