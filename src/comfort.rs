//! Ride comfort after ISO 2631-1:1997: the frequency weighting W_k for vertical whole-body
//! vibration, and the measures computed from the weighted seat acceleration.
//!
//! ## The weighting
//!
//! W_k is the product of four analogue stages in the Laplace variable s (ISO 2631-1 Annex A,
//! the same definition as ISO 8041-1), with ω_i = 2π f_i:
//!
//! - band limiting, high pass: s² / (s² + ω₁ s / Q₁ + ω₁²), f₁ = 0.4 Hz, Q₁ = 1/√2;
//! - band limiting, low pass: ω₂² / (s² + ω₂ s / Q₂ + ω₂²), f₂ = 100 Hz, Q₂ = 1/√2;
//! - acceleration–velocity transition: (1 + s/ω₃) / (1 + s/(Q₄ ω₄) + s²/ω₄²),
//!   f₃ = f₄ = 12.5 Hz, Q₄ = 0.63;
//! - upward step: (1 + s/(Q₅ ω₅) + s²/ω₅²) / (1 + s/(Q₆ ω₆) + s²/ω₆²) · (ω₅/ω₆)²,
//!   f₅ = 2.37 Hz, Q₅ = 0.91, f₆ = 3.35 Hz, Q₆ = 0.91.
//!
//! The upward step has gain (ω₅/ω₆)² ≈ 0.50 at low frequency and 1 at high frequency; written
//! without the factor (a common transcription) it is 1 → 2 and doubles the whole curve. The
//! tabulated factors (ISO 2631-1 Table 3; ISO 8041-1) fix which is meant: 0.482 at 1 Hz.
//!
//! ## The time-domain filter
//!
//! Each stage becomes a biquad by the bilinear transform, prewarped at the stage's own
//! frequency (the geometric mean of f₅ and f₆ for the step), so that the corner of each stage
//! is exact. The sample rate must exceed 4·f₂ = 400 Hz, or the 100 Hz band limit would sit too
//! near the Nyquist frequency to mean anything ([`ComfortError::SampleRate`]).

use nalgebra::Complex;
use std::f64::consts::TAU;

/// f₁, Hz: band-limiting high-pass corner.
pub const F1_HZ: f64 = 0.4;
/// f₂, Hz: band-limiting low-pass corner.
pub const F2_HZ: f64 = 100.0;
/// Q of both band-limiting stages (Butterworth).
pub const Q1: f64 = std::f64::consts::FRAC_1_SQRT_2;
/// f₃, Hz: acceleration–velocity transition, numerator.
pub const F3_HZ: f64 = 12.5;
/// f₄, Hz: acceleration–velocity transition, denominator.
pub const F4_HZ: f64 = 12.5;
/// Q₄ of the transition.
pub const Q4: f64 = 0.63;
/// f₅, Hz: upward step, numerator.
pub const F5_HZ: f64 = 2.37;
/// Q₅ of the upward step.
pub const Q5: f64 = 0.91;
/// f₆, Hz: upward step, denominator.
pub const F6_HZ: f64 = 3.35;
/// Q₆ of the upward step.
pub const Q6: f64 = 0.91;

/// Lowest sample rate the time-domain filter accepts, Hz (4·f₂).
pub const MIN_SAMPLE_RATE_HZ: f64 = 4.0 * F2_HZ;

/// An error computing comfort measures.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ComfortError {
    /// The signal is sampled too coarsely for the W_k filter.
    #[error(
        "timestep {timestep_s} s is too coarse for the ISO 2631-1 W_k filter: it needs at most {} s (a sample rate of at least {MIN_SAMPLE_RATE_HZ} Hz)",
        1.0 / MIN_SAMPLE_RATE_HZ
    )]
    SampleRate {
        /// The timestep given, s.
        timestep_s: f64,
    },
    /// Fewer than two samples, or a sample that is not finite.
    #[error("the acceleration signal needs at least two finite samples")]
    BadSignal,
}

/// A second-order analogue section (b₂ s² + b₁ s + b₀) / (a₂ s² + a₁ s + a₀), with the
/// frequency at which it is prewarped.
#[derive(Debug, Clone, Copy)]
struct Analog {
    b: [f64; 3],
    a: [f64; 3],
    warp_hz: f64,
}

impl Analog {
    fn eval(&self, s: Complex<f64>) -> Complex<f64> {
        let s2 = s * s;
        let poly = |c: &[f64; 3]| {
            Complex::new(
                c[2] * s2.re + c[1] * s.re + c[0],
                c[2] * s2.im + c[1] * s.im,
            )
        };
        poly(&self.b) / poly(&self.a)
    }
}

/// The four W_k stages, coefficients in ascending powers of s.
fn stages() -> [Analog; 4] {
    let w = |f: f64| TAU * f;
    let (w1, w2, w3, w4, w5, w6) = (w(F1_HZ), w(F2_HZ), w(F3_HZ), w(F4_HZ), w(F5_HZ), w(F6_HZ));
    let k56 = (w5 / w6).powi(2);
    [
        Analog {
            b: [0.0, 0.0, 1.0],
            a: [w1 * w1, w1 / Q1, 1.0],
            warp_hz: F1_HZ,
        },
        Analog {
            b: [w2 * w2, 0.0, 0.0],
            a: [w2 * w2, w2 / Q1, 1.0],
            warp_hz: F2_HZ,
        },
        Analog {
            b: [1.0, 1.0 / w3, 0.0],
            a: [1.0, 1.0 / (Q4 * w4), 1.0 / (w4 * w4)],
            warp_hz: F4_HZ,
        },
        Analog {
            b: [k56, k56 / (Q5 * w5), k56 / (w5 * w5)],
            a: [1.0, 1.0 / (Q6 * w6), 1.0 / (w6 * w6)],
            warp_hz: (F5_HZ * F6_HZ).sqrt(),
        },
    ]
}

/// |W_k(f)|, the analogue weighting factor at `frequency_hz` (dimensionless).
pub fn wk_gain(frequency_hz: f64) -> f64 {
    let s = Complex::new(0.0, TAU * frequency_hz);
    stages()
        .iter()
        .fold(Complex::new(1.0, 0.0), |acc, st| acc * st.eval(s))
        .norm()
}

/// One digital biquad, direct form II transposed.
#[derive(Debug, Clone, Copy)]
struct Biquad {
    b: [f64; 3],
    a: [f64; 2],
}

impl Biquad {
    /// Bilinear transform s = K (1 − z⁻¹)/(1 + z⁻¹), K = ω₀ / tan(ω₀ T / 2).
    fn from_analog(st: &Analog, timestep_s: f64) -> Biquad {
        let w0 = TAU * st.warp_hz;
        let k = w0 / (w0 * timestep_s / 2.0).tan();
        let k2 = k * k;
        let map = |c: &[f64; 3]| {
            [
                c[2] * k2 + c[1] * k + c[0],
                2.0 * (c[0] - c[2] * k2),
                c[2] * k2 - c[1] * k + c[0],
            ]
        };
        let b = map(&st.b);
        let a = map(&st.a);
        Biquad {
            b: [b[0] / a[0], b[1] / a[0], b[2] / a[0]],
            a: [a[1] / a[0], a[2] / a[0]],
        }
    }

    fn run(&self, x: &mut [f64]) {
        let (mut z1, mut z2) = (0.0, 0.0);
        for v in x.iter_mut() {
            let input = *v;
            let y = self.b[0] * input + z1;
            z1 = self.b[1] * input - self.a[0] * y + z2;
            z2 = self.b[2] * input - self.a[1] * y;
            *v = y;
        }
    }
}

/// The W_k-weighted signal of an acceleration sampled every `timestep_s` from rest (zero
/// initial filter state), m/s².
pub fn weight_wk(acceleration_m_s2: &[f64], timestep_s: f64) -> Result<Vec<f64>, ComfortError> {
    if !(timestep_s.is_finite() && timestep_s > 0.0 && 1.0 / timestep_s >= MIN_SAMPLE_RATE_HZ) {
        return Err(ComfortError::SampleRate { timestep_s });
    }
    if acceleration_m_s2.len() < 2 || acceleration_m_s2.iter().any(|v| !v.is_finite()) {
        return Err(ComfortError::BadSignal);
    }
    let mut y = acceleration_m_s2.to_vec();
    for st in stages() {
        Biquad::from_analog(&st, timestep_s).run(&mut y);
    }
    Ok(y)
}

/// The comfort measures of one weighted seat acceleration.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Comfort {
    /// Weighted RMS acceleration a_w, m/s² (ISO 2631-1 eq. 1).
    pub aw_m_s2: f64,
    /// Vibration dose value (∫ a_w(t)⁴ dt)^¼, m/s^1.75 (ISO 2631-1 eq. 3).
    pub vdv_m_s1_75: f64,
    /// Largest |a_w(t)|, m/s².
    pub peak_m_s2: f64,
    /// Crest factor: peak / a_w. Above 9 the standard asks for VDV besides a_w (§6.2.1).
    pub crest_factor: f64,
    /// Unweighted RMS acceleration, m/s², for reference.
    pub rms_unweighted_m_s2: f64,
    /// Duration measured, s.
    pub duration_s: f64,
    /// The ISO 2631-1 Annex C reactions a_w falls in (the bands overlap: one or two).
    pub reactions: Vec<&'static str>,
}

/// ISO 2631-1 Annex C (C.2.3): likely reactions to a_w in public transport, m/s², as
/// (reaction, lower bound, upper bound). The bands overlap on purpose.
pub const ANNEX_C_BANDS: [(&str, f64, f64); 6] = [
    ("not uncomfortable", 0.0, 0.315),
    ("a little uncomfortable", 0.315, 0.63),
    ("fairly uncomfortable", 0.5, 1.0),
    ("uncomfortable", 0.8, 1.6),
    ("very uncomfortable", 1.25, 2.5),
    ("extremely uncomfortable", 2.0, f64::INFINITY),
];

/// The Annex C reactions whose band holds `aw_m_s2` (lower bound inclusive, upper exclusive).
pub fn reactions(aw_m_s2: f64) -> Vec<&'static str> {
    ANNEX_C_BANDS
        .iter()
        .filter(|(_, lo, hi)| aw_m_s2 >= *lo && aw_m_s2 < *hi)
        .map(|(name, _, _)| *name)
        .collect()
}

/// The root mean square of `values` (NaN for none), in their unit.
pub fn rms(values: &[f64]) -> f64 {
    (values.iter().map(|v| v * v).sum::<f64>() / values.len() as f64).sqrt()
}

/// Comfort measures of an already weighted acceleration (and the same span unweighted),
/// sampled every `timestep_s`.
pub fn measures(
    weighted_m_s2: &[f64],
    unweighted_m_s2: &[f64],
    timestep_s: f64,
) -> Result<Comfort, ComfortError> {
    if weighted_m_s2.len() < 2 || weighted_m_s2.len() != unweighted_m_s2.len() {
        return Err(ComfortError::BadSignal);
    }
    let n = weighted_m_s2.len() as f64;
    let duration_s = n * timestep_s;
    let aw = rms(weighted_m_s2);
    let vdv = (weighted_m_s2.iter().map(|v| v.powi(4)).sum::<f64>() * timestep_s).powf(0.25);
    let peak = weighted_m_s2.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    Ok(Comfort {
        aw_m_s2: aw,
        vdv_m_s1_75: vdv,
        peak_m_s2: peak,
        crest_factor: if aw > 0.0 { peak / aw } else { 0.0 },
        rms_unweighted_m_s2: rms(unweighted_m_s2),
        duration_s,
        reactions: reactions(aw),
    })
}

/// Weights a seat acceleration with W_k and computes its comfort measures over the samples
/// from `from_s` on (the filter runs over the whole signal so its state is settled there).
pub fn evaluate(
    acceleration_m_s2: &[f64],
    timestep_s: f64,
    from_s: f64,
) -> Result<(Comfort, Vec<f64>), ComfortError> {
    let weighted = weight_wk(acceleration_m_s2, timestep_s)?;
    let skip = ((from_s / timestep_s).round().max(0.0) as usize).min(weighted.len() - 2);
    let c = measures(&weighted[skip..], &acceleration_m_s2[skip..], timestep_s)?;
    Ok((c, weighted))
}

/// The preferred one-third-octave band centres of ISO 2631-1 Table 3 between 0.5 and 80 Hz,
/// exact (10^(n/10) Hz) and nominal.
pub fn third_octave_hz() -> Vec<(f64, f64)> {
    const NOMINAL: [f64; 23] = [
        0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0, 10.0, 12.5, 16.0, 20.0,
        25.0, 31.5, 40.0, 50.0, 63.0, 80.0,
    ];
    NOMINAL
        .iter()
        .enumerate()
        .map(|(i, &nom)| (10f64.powf((i as f64 - 3.0) / 10.0), nom))
        .collect()
}
