//! The metrics of [`super`] kept as a series is produced, sample by sample, so that a run of
//! any length needs no column: each accumulator gives what its slice function gives on the
//! whole series, to the bit (the slice functions are these accumulators run over a slice).

/// The value of largest magnitude so far, signed, and the index and time of its first
/// occurrence.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Peak {
    /// The value (0 before any sample).
    pub value: f64,
    /// Index of its first occurrence (0 before any sample).
    pub index: usize,
    /// Time of its first occurrence, s.
    pub t_s: f64,
    /// Samples seen.
    pub samples: usize,
}

impl Peak {
    /// Takes sample `v` at `t_s`.
    pub fn push(&mut self, t_s: f64, v: f64) {
        if self.samples == 0 {
            self.t_s = t_s;
        }
        if v.abs() > self.value.abs() {
            *self = Peak {
                value: v,
                index: self.samples,
                t_s,
                samples: self.samples,
            };
        }
        self.samples += 1;
    }
}

/// One sample kept by [`BandExit`]: a suffix maximum of |v| and the sample after it.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Kept {
    t_s: f64,
    abs: f64,
    next: Option<(f64, f64)>,
}

/// When a series last leaves the band |v| ≤ band·max|v| ([`super::band_exit_s`]), the peak
/// known only at the end. It keeps the suffix maxima of |v| (each sample greater than every
/// later one), since the last sample outside the band is one of them, and of those only the
/// ones outside the band of the peak so far, which the final band (no narrower) may hold: a
/// response that settles keeps its samples down to the band, a stationary one a few.
#[derive(Debug, Clone, PartialEq)]
pub struct BandExit {
    band: f64,
    kept: Vec<Kept>,
    first_t_s: Option<f64>,
    peak: Peak,
}

impl BandExit {
    /// An empty series, for the band |v| ≤ `band`·max|v| (`band` ≥ 0).
    pub fn new(band: f64) -> BandExit {
        BandExit {
            band,
            kept: Vec::new(),
            first_t_s: None,
            peak: Peak::default(),
        }
    }

    /// Takes sample `v` at `t_s`.
    pub fn push(&mut self, t_s: f64, v: f64) {
        let abs = v.abs();
        self.first_t_s.get_or_insert(t_s);
        self.peak.push(t_s, v);
        if let Some(last) = self.kept.last_mut() {
            if last.next.is_none() {
                last.next = Some((t_s, abs));
            }
        }
        let limit = self.band * self.peak.value.abs();
        while self
            .kept
            .last()
            .is_some_and(|k| k.abs <= abs || k.abs <= limit)
        {
            self.kept.pop();
        }
        if abs > limit {
            self.kept.push(Kept {
                t_s,
                abs,
                next: None,
            });
        }
    }

    /// The peak so far.
    pub fn peak(&self) -> Peak {
        self.peak
    }

    /// The exit time, interpolated between the last sample outside and the one after, s;
    /// the first time if the series never leaves the band, `None` if it is outside at the end
    /// (and for an empty series).
    pub fn exit_s(&self) -> Option<f64> {
        let limit = self.band * self.peak.value.abs();
        let first = self.first_t_s?;
        match self.kept.iter().rev().find(|k| k.abs > limit) {
            None => Some(first),
            Some(Kept { next: None, .. }) => None,
            Some(&Kept {
                t_s,
                abs,
                next: Some((t_next, abs_next)),
            }) => {
                let a = abs - limit;
                let b = abs_next - limit;
                Some(t_s + (t_next - t_s) * a / (a - b))
            }
        }
    }
}

/// Peaks and settling of a body's heave and pitch ([`super::SETTLE_BAND`]).
#[derive(Debug, Clone, PartialEq)]
pub struct BodyTrace {
    /// Heave, m.
    pub heave: BandExit,
    /// Pitch, rad.
    pub pitch: BandExit,
}

impl Default for BodyTrace {
    fn default() -> Self {
        BodyTrace {
            heave: BandExit::new(super::SETTLE_BAND),
            pitch: BandExit::new(super::SETTLE_BAND),
        }
    }
}

impl BodyTrace {
    /// Takes the sample at `t_s`.
    pub fn push(&mut self, t_s: f64, heave_m: f64, pitch_rad: f64) {
        self.heave.push(t_s, heave_m);
        self.pitch.push(t_s, pitch_rad);
    }

    /// Settling time from `from_s` ([`super::settle_time_s`]), s.
    pub fn settle_time_s(&self, from_s: f64) -> Option<f64> {
        let heave = self.heave.exit_s()?;
        let pitch = self.pitch.exit_s()?;
        Some((heave.max(pitch) - from_s).max(0.0))
    }
}

/// The sums of an NRMSE ([`super::nrmse_with_floor`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nrmse {
    squares: f64,
    samples: usize,
    lo: f64,
    hi: f64,
}

impl Default for Nrmse {
    fn default() -> Self {
        Nrmse {
            squares: 0.0,
            samples: 0,
            lo: f64::INFINITY,
            hi: f64::NEG_INFINITY,
        }
    }
}

impl Nrmse {
    /// Takes sample `x` against `reference`.
    pub fn push(&mut self, x: f64, reference: f64) {
        self.squares += (x - reference).powi(2);
        self.samples += 1;
        self.lo = self.lo.min(reference);
        self.hi = self.hi.max(reference);
    }

    /// RMS error over the larger of the reference's range and `min_range`; NaN when empty.
    pub fn value(&self, min_range: f64) -> f64 {
        if self.samples == 0 {
            return f64::NAN;
        }
        let range = self.hi - self.lo;
        let scale = if range >= min_range { range } else { min_range };
        (self.squares / self.samples as f64).sqrt() / scale
    }
}

/// Intervals in which a condition holds ([`super::intervals_where`]), with the worst value in
/// each.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Intervals {
    /// The closed intervals: (start s, end s, worst value).
    pub closed: Vec<(f64, f64, f64)>,
    open: Option<(f64, f64)>,
    last_t_s: Option<f64>,
}

impl Intervals {
    /// Takes the sample at `t_s` of value `v`, inside an interval when `on`; `worse` picks
    /// the worse of two values (`f64::min` for the lowest).
    pub fn push(&mut self, t_s: f64, v: f64, on: bool, worse: fn(f64, f64) -> f64) {
        let before = self.last_t_s.replace(t_s).unwrap_or(t_s);
        match (on, self.open) {
            (true, None) => self.open = Some((before, v)),
            (true, Some((start, worst))) => self.open = Some((start, worse(worst, v))),
            (false, Some((start, worst))) => {
                self.closed.push((start, t_s, worst));
                self.open = None;
            }
            (false, None) => {}
        }
    }

    /// Every interval, the one still open ending at the last sample.
    pub fn finish(&self) -> Vec<(f64, f64, f64)> {
        let mut out = self.closed.clone();
        if let (Some((start, worst)), Some(end)) = (self.open, self.last_t_s) {
            out.push((start, end, worst));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// The band exit by its definition: the last sample outside, found from the end.
    fn exit_by_definition(t: &[f64], v: &[f64], band: f64) -> Option<f64> {
        let limit = band * v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        match (0..v.len()).rev().find(|&k| v[k].abs() > limit) {
            None => t.first().copied(),
            Some(k) if k + 1 >= v.len() => None,
            Some(k) => {
                let (a, b) = (v[k].abs() - limit, v[k + 1].abs() - limit);
                Some(t[k] + (t[k + 1] - t[k]) * a / (a - b))
            }
        }
    }

    proptest! {
        #[test]
        fn band_exit_is_the_definitions(v in prop::collection::vec(-1.0f64..1.0, 0..200), band in 0.0f64..1.0) {
            let t: Vec<f64> = (0..v.len()).map(|k| k as f64 * 0.01).collect();
            let mut exit = BandExit::new(band);
            for (&t, &v) in t.iter().zip(&v) {
                exit.push(t, v);
            }
            prop_assert_eq!(exit.exit_s(), exit_by_definition(&t, &v, band));
        }

        #[test]
        fn intervals_hold_their_worst(v in prop::collection::vec(-1.0f64..1.0, 0..100)) {
            let t: Vec<f64> = (0..v.len()).map(|k| k as f64).collect();
            let mut i = Intervals::default();
            for (&t, &v) in t.iter().zip(&v) {
                i.push(t, v, v < 0.0, f64::min);
            }
            for (start, end, worst) in i.finish() {
                let inside: Vec<f64> = t.iter().zip(&v)
                    .filter(|(t, _)| **t >= start && **t <= end)
                    .map(|(_, v)| *v).collect();
                prop_assert_eq!(worst, inside.iter().copied().fold(f64::INFINITY, f64::min));
                prop_assert!(inside.iter().skip(1).take(inside.len().saturating_sub(2)).all(|v| *v < 0.0));
            }
        }
    }

    #[test]
    fn a_decaying_oscillation_keeps_its_samples_down_to_the_band() {
        // e^(−5t)·sin(12t) at 1 kHz for 10 s falls below 2 % of its peak after about 0.8 s:
        // at most the samples before that are kept, a few hundred of them suffix maxima.
        let mut exit = BandExit::new(0.02);
        for k in 0..10_000 {
            let t = k as f64 * 1e-3;
            exit.push(
                t,
                (-0.4 * 4.0 * std::f64::consts::PI * t).exp() * (12.0 * t).sin(),
            );
        }
        assert!(exit.kept.len() < 800, "{}", exit.kept.len());
    }
}
