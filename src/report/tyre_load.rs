//! Road holding on the comfort road: each tyre's dynamic load, its RMS over the static load,
//! against the 1/3 of Mitschke & Wallentowitz (*Dynamik der Kraftfahrzeuge*): a Gaussian
//! tyre load whose σ is a third of the static load goes below zero, and the tyre lifts,
//! Φ(−3) = 0.13 % of the time.
//!
//! Read on the linear model's run over the ISO 8608 road the report uses for comfort: a
//! random road is what the criterion is for (a single obstacle has no steady RMS), and the
//! linear tyre force can go below zero, which shows as the share of time the tyre would
//! pull, beside the Gaussian estimate.

use crate::comfort::rms;
use crate::criteria::Criterion;
use crate::linear::response::LinearResponse;
use crate::vehicle::{AxleId, Vehicle};

/// The largest dynamic tyre load's RMS over the static load (Mitschke & Wallentowitz).
pub const MAX_DYNAMIC_LOAD_RATIO: f64 = 1.0 / 3.0;

/// Where [`MAX_DYNAMIC_LOAD_RATIO`] comes from.
pub const SOURCE: &str = "Mitschke & Wallentowitz, Dynamik der Kraftfahrzeuge (road holding: at 1/3 a Gaussian tyre load lifts the tyre about 0.1 % of the time)";

/// One tyre's dynamic load over a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TyreLoad {
    /// Which axle.
    pub axle: AxleId,
    /// The static tyre load (axle load and unsprung weight), N.
    pub static_load_n: f64,
    /// RMS of the tyre force less the static load, σ(F_dyn), N.
    pub rms_dynamic_n: f64,
    /// σ(F_dyn) / F_stat, 1.
    pub ratio: f64,
    /// Share of the samples in which the linear tyre force is below zero (would pull), 1.
    pub share_pulling: f64,
    /// The share a Gaussian load of that σ spends below zero, Φ(−F_stat / σ), 1.
    pub gaussian_share_pulling: f64,
}

impl TyreLoad {
    /// The criterion σ(F_dyn)/F_stat ≤ 1/3, `road` naming where it was measured.
    pub fn criterion(&self, road: &str) -> Criterion {
        Criterion::new(
            format!(
                "{} tyre: dynamic load RMS / static load, σ(F_dyn)/F_stat ≤ 1/3, on {road}",
                self.axle.name()
            ),
            self.ratio,
            None,
            Some(MAX_DYNAMIC_LOAD_RATIO),
            "1",
            SOURCE,
        )
    }
}

/// The tyre loads of a linear response of `vehicle` from sample `from` on, front then rear;
/// empty for the paper's rigid wheel (no tyre force).
pub fn tyre_loads(vehicle: &Vehicle, r: &LinearResponse, from: usize) -> Vec<TyreLoad> {
    if !r.has_tyres() {
        return Vec::new();
    }
    AxleId::BOTH
        .into_iter()
        .map(|axle| {
            let force = &r.tyre_force_n(axle)[from.min(r.len())..];
            let static_load_n = vehicle.static_tyre_load_n(axle);
            let dynamic: Vec<f64> = force.iter().map(|f| f - static_load_n).collect();
            let rms_dynamic_n = rms(&dynamic);
            let pulling = force.iter().filter(|f| **f < 0.0).count();
            TyreLoad {
                axle,
                static_load_n,
                rms_dynamic_n,
                ratio: rms_dynamic_n / static_load_n,
                share_pulling: pulling as f64 / force.len() as f64,
                gaussian_share_pulling: 0.5 * erfc(static_load_n / rms_dynamic_n / 2f64.sqrt()),
            }
        })
        .collect()
}

/// The complementary error function, to a relative error below 1.2e-7 everywhere
/// (the Chebyshev fit of Press et al., *Numerical Recipes*, 2nd ed., §6.2, `erfcc`).
pub fn erfc(x: f64) -> f64 {
    let z = x.abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    let poly = -z * z - 1.265_512_23
        + t * (1.000_023_68
            + t * (0.374_091_96
                + t * (0.096_784_18
                    + t * (-0.186_288_06
                        + t * (0.278_868_07
                            + t * (-1.135_203_98
                                + t * (1.488_515_87 + t * (-0.822_152_23 + t * 0.170_872_77))))))));
    let r = t * poly.exp();
    if x >= 0.0 {
        r
    } else {
        2.0 - r
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Φ(−x) = erfc(x/√2)/2 against the standard normal table (Abramowitz & Stegun, Table
    /// 26.1): Φ(−1) = 0.158655, Φ(−2) = 0.0227501, Φ(−3) = 0.00134990; erfc(0) = 1.
    #[test]
    fn erfc_gives_the_normal_tail() {
        let phi = |x: f64| 0.5 * erfc(x / 2f64.sqrt());
        for (x, want) in [
            (1.0, 0.158_655_25),
            (2.0, 0.022_750_13),
            (3.0, 0.001_349_90),
        ] {
            assert!((phi(x) - want).abs() / want < 2e-6, "Φ(−{x}) = {}", phi(x));
        }
        assert!((erfc(0.0) - 1.0).abs() < 1e-7);
        assert!((erfc(-1.0) - (2.0 - erfc(1.0))).abs() < 1e-15);
    }

    /// A tyre force that is a sine about the static load: its RMS is amplitude/√2, exactly.
    #[test]
    fn a_sine_load_has_its_rms_over_the_static_load() {
        let scene = crate::Scene::load(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/scenes/baja-4dof.toml"
        ))
        .unwrap();
        let v = scene.vehicle();
        let n = 10_000;
        let wave = |f_stat: f64, a: f64| -> Vec<f64> {
            (0..n)
                .map(|i| f_stat + a * (std::f64::consts::TAU * i as f64 / 100.0).sin())
                .collect()
        };
        let (ff, fr) = (
            v.static_tyre_load_n(AxleId::Front),
            v.static_tyre_load_n(AxleId::Rear),
        );
        let r = LinearResponse {
            t_s: vec![0.0; n],
            front_tyre_force_n: wave(ff, 0.3 * ff),
            rear_tyre_force_n: wave(fr, 2.0 * fr),
            ..LinearResponse::default()
        };
        let loads = tyre_loads(v, &r, 0);
        assert!((loads[0].ratio - 0.3 / 2f64.sqrt()).abs() < 1e-9);
        assert_eq!(loads[0].share_pulling, 0.0);
        assert!(loads[0].criterion("a road").pass);
        // 2 × F_stat: below zero while sin < −1/2, a third of the time.
        assert!((loads[1].share_pulling - 1.0 / 3.0).abs() < 0.01);
        assert!(!loads[1].criterion("a road").pass);
        assert!(tyre_loads(v, &LinearResponse::default(), 0).is_empty());
    }
}
