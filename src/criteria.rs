//! Design checks as the paper cites them, each with its value, allowed range, verdict and
//! source. The paper is Matos et al., "Vertical Dynamics of a Half-car Computational Model",
//! CILAMCE 2020 (`shared/paper/`).

use crate::linear::{Mode, ModeKind};
use crate::vehicle::{AxleId, Vehicle};
use serde::Serialize;

/// One design check.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Criterion {
    /// What is checked, with the quantity's unit.
    pub name: String,
    /// The measured value.
    pub value: f64,
    /// Lower bound, inclusive; `None` when unbounded below.
    pub min: Option<f64>,
    /// Upper bound, inclusive; `None` when unbounded above.
    pub max: Option<f64>,
    /// Whether `value` lies within [min, max].
    pub pass: bool,
    /// Where the criterion comes from.
    pub source: String,
    /// Unit of `value`, `min` and `max` (`Hz`, `1` for ratios).
    pub unit: &'static str,
}

impl Criterion {
    /// A check of `value` against [`min`, `max`]; a value that is not finite fails.
    pub(crate) fn new(
        name: impl Into<String>,
        value: f64,
        min: Option<f64>,
        max: Option<f64>,
        unit: &'static str,
        source: &str,
    ) -> Criterion {
        let pass =
            value.is_finite() && min.is_none_or(|m| value >= m) && max.is_none_or(|m| value <= m);
        Criterion {
            name: name.into(),
            value,
            min,
            max,
            pass,
            source: source.to_string(),
            unit,
        }
    }
}

const MERLING: &str = "Merling (2007), paper ref. [14], quoted in §3.1";
const GILLESPIE: &str =
    "Gillespie (1992), Fundamentals of Vehicle Dynamics, paper ref. [10], quoted in §3.2";
const OLLEY_PAPER: &str = "Olley criterion as the paper words it, §3.2";
const OLLEY_FREQ: &str =
    "Olley's flat-ride rule in its ride-frequency form (Gillespie 1992, ch. 5)";

/// Ride-frequency bands the paper quotes (§3.1): (label, min Hz, max Hz).
pub const RIDE_BANDS_HZ: [(&str, Option<f64>, Option<f64>); 4] = [
    ("in the comfort band 1–1.5 Hz", Some(1.0), Some(1.5)),
    ("in the race band 1.67–2.1 Hz", Some(1.67), Some(2.1)),
    (
        "in the high-performance race band 2.1–2.9 Hz",
        Some(2.1),
        Some(2.9),
    ),
    ("above the 0.83 Hz overturn-risk limit", Some(0.83), None),
];

/// Every design check for a vehicle and its modes (from [`crate::linear::modes()`]).
pub fn evaluate(v: &Vehicle, modes: &[Mode]) -> Vec<Criterion> {
    let mut out = Vec::new();
    for m in modes.iter().filter(|m| m.kind.is_body()) {
        let kind = m.kind.name();
        for (label, min, max) in RIDE_BANDS_HZ {
            out.push(Criterion::new(
                format!("{kind} frequency {label}"),
                m.frequency_hz,
                min,
                max,
                "Hz",
                MERLING,
            ));
        }
    }
    let freq = |k: ModeKind| modes.iter().find(|m| m.kind == k).map(|m| m.frequency_hz);
    if let (Some(fb), Some(fp)) = (freq(ModeKind::Bounce), freq(ModeKind::Pitch)) {
        out.push(Criterion::new(
            "bounce frequency / pitch frequency <= 1.2",
            fb / fp,
            None,
            Some(1.2),
            "1",
            MERLING,
        ));
    }
    out.push(Criterion::new(
        "rear stiffness / front stiffness >= 1.3 (paper's wording)",
        v.rear.equivalent_stiffness_n_per_m() / v.front.equivalent_stiffness_n_per_m(),
        Some(1.3),
        None,
        "1",
        OLLEY_PAPER,
    ));
    out.push(Criterion::new(
        "rear ride frequency / front ride frequency > 1 (ride-frequency form)",
        v.ride_frequency_hz(AxleId::Rear) / v.ride_frequency_hz(AxleId::Front),
        Some(1.0),
        None,
        "1",
        OLLEY_FREQ,
    ));
    for id in AxleId::BOTH {
        out.push(Criterion::new(
            format!("{} damping ratio (eq. 7) in 0.3–0.4", id.name()),
            v.damping_ratio(id),
            Some(0.3),
            Some(0.4),
            "1",
            GILLESPIE,
        ));
    }
    out
}
