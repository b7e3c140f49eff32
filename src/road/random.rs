//! ISO 8608 random roads: a profile with the displacement PSD of a road class, generated as a
//! sum of sinusoids with random phases (ISO 8608:2016 Annex F's method), deterministic for a
//! seed.
//!
//! The class PSD is G_d(n) = G_d(n₀)·(n/n₀)^−2 with n₀ = 0.1 cycles/m and
//! G_d(n₀) = 16·4^(k−1)·10⁻⁶ m³ for the k-th class (A = 1 … H = 8), the geometric mean of
//! the class's band.
//!
//! ## Construction
//!
//! The road of length L is periodic over L: its components are the harmonics n_i = i/L inside
//! [[`N_MIN_CYCLES_PER_M`], [`N_MAX_CYCLES_PER_M`]], each of amplitude
//! A_i = sqrt(2·G_d(n_i)·Δn) with Δn = 1/L and a phase drawn uniformly from [0, 2π) by a
//! splitmix64 generator seeded with `seed`. The heights are evaluated on a grid of N = 2^m
//! samples over L by one inverse FFT, so the sampled road's one-sided periodogram is exactly
//! G_d(n_i) at every harmonic and its variance is Σ A_i²/2 whatever the seed; only the
//! phases (the road's look) change with the seed.
//!
//! The profile as a road ([`random_road`]) is multiplied by a raised-cosine taper over
//! [`TAPER_M`] (or a tenth of the length, if shorter) at each end, so that it starts and ends
//! at the flat ground's level without a step.

use std::f64::consts::{PI, TAU};
use std::sync::Arc;

/// n₀, the reference spatial frequency of ISO 8608, cycles/m.
pub const N0_CYCLES_PER_M: f64 = 0.1;
/// Lowest spatial frequency generated, cycles/m (ISO 8608's range starts at 0.011; a road
/// shorter than 1/0.011 m starts at its own fundamental 1/L).
pub const N_MIN_CYCLES_PER_M: f64 = 0.011;
/// Highest spatial frequency generated, cycles/m (wavelength 0.1 m: shorter waves are
/// filtered out by any tyre; ISO 8608's range ends at 2.83).
pub const N_MAX_CYCLES_PER_M: f64 = 10.0;
/// Largest grid spacing of the sampled profile, m.
pub const MAX_DX_M: f64 = 0.01;
/// Length of the raised-cosine taper at each end of a random road, m.
pub const TAPER_M: f64 = 1.0;
/// Most samples of one random road (2^24, a 167 km road at the finest spacing).
pub const MAX_SAMPLES: usize = 1 << 24;

/// The class letters A…H.
pub const CLASSES: [char; 8] = ['A', 'B', 'C', 'D', 'E', 'F', 'G', 'H'];

/// G_d(n₀) of class `k` (1 = A … 8 = H), m³.
pub fn class_gd_n0_m3(class_k: u8) -> f64 {
    16.0 * 4f64.powi(class_k as i32 - 1) * 1e-6
}

/// The class PSD G_d(n) at `n_cycles_per_m`, m³.
pub fn class_psd_m3(class_k: u8, n_cycles_per_m: f64) -> f64 {
    class_gd_n0_m3(class_k) * (n_cycles_per_m / N0_CYCLES_PER_M).powi(-2)
}

/// The letter of class `k` (1 = 'A').
pub fn class_letter(class_k: u8) -> char {
    CLASSES[(class_k.clamp(1, 8) - 1) as usize]
}

/// A sampled random profile, before tapering.
#[derive(Debug, Clone, PartialEq)]
pub struct RandomProfile {
    /// Grid spacing, m.
    pub dx_m: f64,
    /// Heights at s = j·dx for j = 0..=N (the last equals the first: the road is periodic), m.
    pub heights_m: Vec<f64>,
    /// Lowest and highest harmonic generated, cycles/m.
    pub band_cycles_per_m: (f64, f64),
    /// The variance the class PSD gives over that band, Σ A_i²/2, m².
    pub variance_m2: f64,
}

/// The splitmix64 generator (Steele, Lea & Flood 2014): small, fast, and good enough for
/// phases.
#[derive(Debug, Clone)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// A generator seeded with `seed`.
    pub fn new(seed: u64) -> Self {
        SplitMix64(seed)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A uniform number in [0, 1).
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Number of grid intervals for a road of `length_m`: the power of two giving a spacing of
/// at most [`MAX_DX_M`], capped at [`MAX_SAMPLES`].
pub fn grid_intervals(length_m: f64) -> usize {
    let wanted = (length_m / MAX_DX_M).ceil().max(2.0);
    if wanted >= MAX_SAMPLES as f64 {
        MAX_SAMPLES
    } else {
        (wanted as usize).next_power_of_two()
    }
}

/// The untapered ISO 8608 profile of class `class_k` (1…8) over `length_m` (> 0) for `seed`.
pub fn generate(class_k: u8, length_m: f64, seed: u64) -> RandomProfile {
    let n = grid_intervals(length_m);
    let dx = length_m / n as f64;
    let dn = 1.0 / length_m;
    let nyquist_index = n / 2;
    let lo = ((N_MIN_CYCLES_PER_M / dn).ceil() as usize).max(1);
    let hi = ((N_MAX_CYCLES_PER_M / dn).floor() as usize).min(nyquist_index - 1);
    let mut rng = SplitMix64::new(seed);
    let mut re = vec![0.0; n];
    let mut im = vec![0.0; n];
    let mut variance = 0.0;
    for i in lo..=hi {
        let amplitude = (2.0 * class_psd_m3(class_k, i as f64 * dn) * dn).sqrt();
        let phase = TAU * rng.next_f64();
        re[i] = amplitude * phase.cos();
        im[i] = amplitude * phase.sin();
        variance += amplitude * amplitude / 2.0;
    }
    // h_j = Re Σ_i A_i e^{iφ_i} e^{+2πi·ij/N}: an inverse DFT without the 1/N.
    fft_in_place(&mut re, &mut im, true);
    let mut heights_m = re;
    heights_m.push(heights_m[0]);
    RandomProfile {
        dx_m: dx,
        heights_m,
        band_cycles_per_m: (lo as f64 * dn, hi as f64 * dn),
        variance_m2: variance,
    }
}

/// The raised-cosine taper weight at `s_m` from the start of a road of `length_m`.
pub fn taper(s_m: f64, length_m: f64) -> f64 {
    let t = TAPER_M.min(length_m / 10.0);
    let edge = s_m.min(length_m - s_m);
    if edge <= 0.0 {
        0.0
    } else if edge >= t {
        1.0
    } else {
        0.5 * (1.0 - (PI * edge / t).cos())
    }
}

/// The random road as sampled heights from `at_m`: the generated profile, tapered at both
/// ends. Returns (dx m, heights m).
pub fn random_road(class_k: u8, length_m: f64, seed: u64) -> (f64, Arc<[f64]>) {
    let p = generate(class_k, length_m, seed);
    let heights: Vec<f64> = p
        .heights_m
        .iter()
        .enumerate()
        .map(|(j, h)| h * taper(j as f64 * p.dx_m, length_m))
        .collect();
    (p.dx_m, heights.into())
}

/// In-place radix-2 FFT of (re, im), length a power of two. `inverse` uses e^{+2πi kj/N}
/// and does not divide by N.
pub fn fft_in_place(re: &mut [f64], im: &mut [f64], inverse: bool) {
    let n = re.len();
    assert!(
        n.is_power_of_two() && im.len() == n,
        "FFT length must be a power of two"
    );
    let mut j = 0;
    for i in 1..n {
        let mut bit = n >> 1;
        while j & bit != 0 {
            j ^= bit;
            bit >>= 1;
        }
        j |= bit;
        if i < j {
            re.swap(i, j);
            im.swap(i, j);
        }
    }
    let sign = if inverse { 1.0 } else { -1.0 };
    let mut len = 2;
    while len <= n {
        let angle = sign * TAU / len as f64;
        let half = len / 2;
        // Twiddles by direct evaluation: no error growth along the butterfly.
        let twiddles: Vec<(f64, f64)> = (0..half)
            .map(|k| {
                let (s, c) = (angle * k as f64).sin_cos();
                (c, s)
            })
            .collect();
        for start in (0..n).step_by(len) {
            for (k, &(wr, wi)) in twiddles.iter().enumerate() {
                let a = start + k;
                let b = a + half;
                let xr = re[b] * wr - im[b] * wi;
                let xi = re[b] * wi + im[b] * wr;
                re[b] = re[a] - xr;
                im[b] = im[a] - xi;
                re[a] += xr;
                im[a] += xi;
            }
        }
        len <<= 1;
    }
}
