//! Scales and labels of the sweep figure: the colour (or y) scale of a metric, viridis, tick
//! labels, the cell edges around swept values, and the unit of a name from its suffix.

use plotters::prelude::*;

/// The unit of a scene key or a metric, from its name's suffix, for axis labels.
pub fn unit_of(name: &str) -> &'static str {
    let leaf = name.rsplit('.').next().unwrap_or(name);
    const SUFFIXES: &[(&str, &str)] = &[
        ("_kg_m2", "kg·m²"),
        ("_ns_per_m", "N·s/m"),
        ("_n_per_m", "N/m"),
        ("_kmh", "km/h"),
        ("_m_s", "m/s"),
        ("_rad_s", "rad/s"),
        ("_nm", "N·m"),
        ("_hz", "Hz"),
        ("_kg", "kg"),
        ("_us", "µs"),
        ("_deg", "°"),
        ("_rad", "rad"),
        ("_m", "m"),
        ("_s", "s"),
    ];
    if leaf.starts_with("nrmse") {
        return "%";
    }
    if leaf == "linear_valid" || leaf == "diverged" {
        return "1 yes, 0 no";
    }
    SUFFIXES
        .iter()
        .find(|(s, _)| leaf.ends_with(s))
        .map_or("dimensionless", |(_, u)| u)
}

/// What a metric's values are multiplied by for its labels: 100 for the NRMSEs, which are
/// fractions in the CSV and percent in figures (as in the README), 1 for the rest.
pub(super) fn display_factor(name: &str) -> f64 {
    if name.rsplit('.').next().unwrap_or(name).starts_with("nrmse") {
        100.0
    } else {
        1.0
    }
}

/// `name (unit)`.
pub fn label_of(name: &str) -> String {
    format!("{name} ({})", unit_of(name))
}

/// Viridis, by linear interpolation between five of its colours; `u` in [0, 1].
pub(super) fn viridis(u: f64) -> RGBColor {
    const STOPS: [(f64, f64, f64); 5] = [
        (68.0, 1.0, 84.0),
        (59.0, 82.0, 139.0),
        (33.0, 145.0, 140.0),
        (94.0, 201.0, 98.0),
        (253.0, 231.0, 37.0),
    ];
    let u = if u.is_finite() {
        u.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = u * 4.0;
    let i = (x.floor() as usize).min(3);
    let f = x - i as f64;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    let mix = |p: f64, q: f64| (p + (q - p) * f).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// How metric values map to the colour (or the y axis): linear or log10.
#[derive(Clone, Copy)]
pub(super) struct Scale {
    /// Log10 of the values, not the values.
    pub(super) log: bool,
    /// The lowest plotted coordinate.
    pub(super) lo: f64,
    /// The highest plotted coordinate.
    pub(super) hi: f64,
}

impl Scale {
    /// The scale of `values`: log when the finite ones are all positive and span 100 times.
    pub(super) fn of(values: &[f64]) -> Scale {
        let finite: Vec<f64> = values.iter().copied().filter(|v| v.is_finite()).collect();
        let (min, max) = finite
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                (a.min(v), b.max(v))
            });
        if finite.is_empty() {
            return Scale {
                log: false,
                lo: 0.0,
                hi: 1.0,
            };
        }
        let log = min > 0.0 && max / min >= 100.0;
        let (lo, hi) = if log {
            (min.log10(), max.log10())
        } else {
            (min, max)
        };
        if hi > lo {
            Scale { log, lo, hi }
        } else {
            let pad = if lo == 0.0 { 0.5 } else { 0.1 * lo.abs() };
            Scale {
                log,
                lo: lo - pad,
                hi: hi + pad,
            }
        }
    }

    /// The plotted coordinate of a value.
    pub(super) fn t(&self, v: f64) -> f64 {
        if self.log {
            v.log10()
        } else {
            v
        }
    }

    /// The value of a plotted coordinate.
    pub(super) fn value(&self, t: f64) -> f64 {
        if self.log {
            10f64.powf(t)
        } else {
            t
        }
    }

    /// Where a value lies on the scale, 0 at `lo` and 1 at `hi`.
    pub(super) fn unit(&self, v: f64) -> f64 {
        (self.t(v) - self.lo) / (self.hi - self.lo)
    }
}

/// Cell edges around sorted-or-not values: midpoints between neighbours, the ends extended
/// by half the neighbouring gap. Returns edges in the values' order (len + 1 of them).
pub(super) fn edges(values: &[f64]) -> Vec<f64> {
    let n = values.len();
    if n == 1 {
        let pad = if values[0] == 0.0 {
            0.5
        } else {
            0.1 * values[0].abs()
        };
        return vec![values[0] - pad, values[0] + pad];
    }
    let mut e = Vec::with_capacity(n + 1);
    e.push(values[0] - 0.5 * (values[1] - values[0]));
    for w in values.windows(2) {
        e.push(0.5 * (w[0] + w[1]));
    }
    e.push(values[n - 1] + 0.5 * (values[n - 1] - values[n - 2]));
    e
}

/// The coordinate range the edges `e` cover, low to high.
pub(super) fn span(e: &[f64]) -> std::ops::Range<f64> {
    let (a, b) = (e[0], e[e.len() - 1]);
    if a <= b {
        a..b
    } else {
        b..a
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_from_names() {
        assert_eq!(unit_of("run.speed_kmh"), "km/h");
        assert_eq!(unit_of("obstacle.0.diameter_m"), "m");
        assert_eq!(unit_of("vehicle.front.damping_ns_per_m"), "N·s/m");
        assert_eq!(unit_of("vehicle.front.damping_ratio"), "dimensionless");
        assert_eq!(unit_of("vehicle.pitch_inertia_kg_m2"), "kg·m²");
        assert_eq!(unit_of("lift_off_duration_s"), "s");
        assert_eq!(unit_of("nrmse_pitch"), "%");
        assert_eq!(display_factor("nrmse_pitch"), 100.0);
        assert_eq!(display_factor("max_lift_off_gap_m"), 1.0);
    }

    #[test]
    fn scales_and_edges() {
        let s = Scale::of(&[0.001, 0.5, f64::NAN]);
        assert!(s.log);
        assert!((s.value(s.lo) - 0.001).abs() < 1e-12);
        let s = Scale::of(&[1.0, 2.0]);
        assert!(!s.log && s.unit(1.5) == 0.5);
        assert_eq!(edges(&[1.0, 2.0, 4.0]), vec![0.5, 1.5, 3.0, 5.0]);
    }
}
