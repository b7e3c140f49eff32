//! Design checks as the paper cites them, each with its value, allowed range, verdict and
//! source. The paper is Matos et al., "Vertical Dynamics of a Half-car Computational Model",
//! CILAMCE 2020 (`shared/paper/`).
//!
//! The paper's three ride-frequency bands (§3.1, after Merling) are classes, not requirements:
//! comfort 1–1.5 Hz, race 1.67–2.1 Hz and high-performance race 2.1–2.9 Hz do not overlap (but
//! at 2.1 Hz), so grading a mode against each fails any car at least twice. A mode is graded
//! against what every class shares — its frequency lies within 1–2.9 Hz, above the 0.83 Hz
//! overturn-risk limit — and its class ([`ride_class`]) is shown beside that grade.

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
    /// For a mode's frequency: the ride class it falls in ([`ride_class`]); absent otherwise.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub class: Option<&'static str>,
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
            class: None,
        }
    }
}

const MERLING: &str = "Merling (2007), paper ref. [14], quoted in §3.1";
const GILLESPIE: &str =
    "Gillespie (1992), Fundamentals of Vehicle Dynamics, paper ref. [10], quoted in §3.2";
const OLLEY_PAPER: &str = "Olley criterion as the paper words it, §3.2";
const OLLEY_FREQ: &str =
    "Olley's flat-ride rule in its ride-frequency form (Gillespie 1992, ch. 5)";

/// The ride classes the paper quotes (§3.1, after Merling): (class, min Hz, max Hz), in
/// rising frequency. Informative: a design falls in one, it cannot meet them all.
pub const RIDE_CLASSES_HZ: [(&str, f64, f64); 3] = [
    ("comfort", 1.0, 1.5),
    ("race", 1.67, 2.1),
    ("high-performance race", 2.1, 2.9),
];

/// The overturn-risk limit the paper quotes (§3.1): body modes must lie above it, Hz.
pub const OVERTURN_MIN_HZ: f64 = 0.83;

/// The ride class of a mode at `frequency_hz` ([`RIDE_CLASSES_HZ`], the first that holds it), or
/// where it lies between or beyond them.
pub fn ride_class(frequency_hz: f64) -> &'static str {
    let f = frequency_hz;
    if let Some((name, _, _)) = RIDE_CLASSES_HZ
        .iter()
        .find(|(_, lo, hi)| f >= *lo && f <= *hi)
    {
        return name;
    }
    let (lowest, highest) = (RIDE_CLASSES_HZ[0].1, RIDE_CLASSES_HZ[2].2);
    if !f.is_finite() {
        "none"
    } else if f < lowest {
        "below the comfort band"
    } else if f > highest {
        "above the high-performance band"
    } else {
        "between the comfort and race bands"
    }
}

/// One of the paper's ride classes and the body modes that fall in it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RideClass {
    /// The class: `comfort`, `race` or `high-performance race`.
    pub class: &'static str,
    /// Lower bound, Hz.
    pub min_hz: f64,
    /// Upper bound, Hz.
    pub max_hz: f64,
    /// The body modes whose frequency is in this class (`pitch`, `bounce`).
    pub modes: Vec<&'static str>,
    /// Where the class comes from.
    pub source: &'static str,
}

/// The ride classes ([`RIDE_CLASSES_HZ`]) with the body modes of `modes` in each.
pub fn ride_classes(modes: &[Mode]) -> Vec<RideClass> {
    RIDE_CLASSES_HZ
        .iter()
        .map(|&(class, min_hz, max_hz)| RideClass {
            class,
            min_hz,
            max_hz,
            modes: modes
                .iter()
                .filter(|m| m.kind.is_body() && ride_class(m.frequency_hz) == class)
                .map(|m| m.kind.name())
                .collect(),
            source: MERLING,
        })
        .collect()
}

/// Every design check for a vehicle and its modes (from [`crate::linear::modes()`]): the graded
/// ones only; each body mode's ride class rides on its frequency check.
pub fn evaluate(v: &Vehicle, modes: &[Mode]) -> Vec<Criterion> {
    let mut out = Vec::new();
    let (lowest, highest) = (RIDE_CLASSES_HZ[0].1, RIDE_CLASSES_HZ[2].2);
    for m in modes.iter().filter(|m| m.kind.is_body()) {
        let kind = m.kind.name();
        out.push(Criterion {
            class: Some(ride_class(m.frequency_hz)),
            ..Criterion::new(
                format!("{kind} frequency within the ride classes' span, 1–2.9 Hz"),
                m.frequency_hz,
                Some(lowest),
                Some(highest),
                "Hz",
                MERLING,
            )
        });
        out.push(Criterion::new(
            format!("{kind} frequency above the 0.83 Hz overturn-risk limit"),
            m.frequency_hz,
            Some(OVERTURN_MIN_HZ),
            None,
            "Hz",
            MERLING,
        ));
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ride_classes_and_their_gaps() {
        assert_eq!(ride_class(1.2), "comfort");
        assert_eq!(ride_class(1.6), "between the comfort and race bands");
        assert_eq!(ride_class(2.0234), "race");
        assert_eq!(ride_class(2.7646), "high-performance race");
        assert_eq!(ride_class(0.9), "below the comfort band");
        assert_eq!(ride_class(3.5), "above the high-performance band");
        assert_eq!(ride_class(f64::NAN), "none");
    }

    /// A car with both body modes in a class passes every frequency check, whichever class:
    /// the paper's car (pitch 2.023 Hz, bounce 2.765 Hz, DESIGN.md) is race in pitch and
    /// high-performance race in bounce.
    #[test]
    fn the_papers_car_passes_its_frequency_checks_in_two_classes() {
        let scene = crate::Scene::load(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/scenes/baja-paper.toml"
        ))
        .unwrap();
        let modes = crate::linear::modes(scene.vehicle()).unwrap();
        let c = evaluate(scene.vehicle(), &modes);
        let frequency: Vec<&Criterion> = c.iter().filter(|c| c.unit == "Hz").collect();
        assert_eq!(frequency.len(), 4);
        assert!(frequency.iter().all(|c| c.pass), "{frequency:?}");
        let classes: Vec<_> = frequency.iter().filter_map(|c| c.class).collect();
        assert_eq!(classes, ["race", "high-performance race"]);
    }
}
