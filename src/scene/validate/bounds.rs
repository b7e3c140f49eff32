//! Range checks of single values, each error naming the key, the value and what is allowed.
//!
//! Every physical value has a sign rule and a plausible range: generous limits a vehicle and
//! a road can have (`docs/scene-format.md`), far inside what the solvers handle, so that no
//! input can make them hang or overflow.

use crate::scene::error::short;
use crate::scene::SceneError;

/// Which signs a value may have.
#[derive(Clone, Copy, PartialEq)]
enum Sign {
    Positive,
    NonNegative,
    Any,
    NonZero,
}

/// A bound on a number: its sign, and the largest magnitude a vehicle or road can have (and,
/// for a few values, the smallest).
#[derive(Clone, Copy)]
pub(super) struct Bound {
    sign: Sign,
    /// Smallest magnitude allowed (above 0), when tiny values mean nothing physical.
    min: f64,
    /// Largest magnitude allowed.
    max: f64,
}

impl Bound {
    /// > 0 and at most `max`.
    pub(super) const fn positive(max: f64) -> Bound {
        Bound {
            sign: Sign::Positive,
            min: 0.0,
            max,
        }
    }

    /// At least `min` (> 0) and at most `max`.
    pub(super) const fn between(min: f64, max: f64) -> Bound {
        Bound {
            sign: Sign::Positive,
            min,
            max,
        }
    }

    /// >= 0 and at most `max`.
    pub(super) const fn non_negative(max: f64) -> Bound {
        Bound {
            sign: Sign::NonNegative,
            min: 0.0,
            max,
        }
    }

    /// Any sign, magnitude at most `max`.
    pub(super) const fn any(max: f64) -> Bound {
        Bound {
            sign: Sign::Any,
            min: 0.0,
            max,
        }
    }

    /// Not 0, magnitude at most `max`.
    pub(super) const fn non_zero(max: f64) -> Bound {
        Bound {
            sign: Sign::NonZero,
            min: 0.0,
            max,
        }
    }

    /// Whether `v` is within the bound.
    pub(super) fn ok(self, v: f64) -> bool {
        let sign = match self.sign {
            Sign::Positive => v > 0.0,
            Sign::NonNegative => v >= 0.0,
            Sign::Any => true,
            Sign::NonZero => v != 0.0,
        };
        sign && v.abs() <= self.max && (v == 0.0 || v.abs() >= self.min)
    }

    fn words(self) -> String {
        let max = short(self.max);
        match self.sign {
            Sign::Positive if self.min > 0.0 => format!("{} to {max}", short(self.min)),
            Sign::Positive => format!("> 0 and <= {max}"),
            Sign::NonNegative => format!(">= 0 and <= {max}"),
            Sign::Any => format!("-{max} to {max}"),
            Sign::NonZero => format!("-{max} to {max}, not 0"),
        }
    }
}

/// `value` if it is finite and within `bound`; else the error naming `key`.
pub(super) fn check(key: &str, value: f64, bound: Bound) -> Result<f64, SceneError> {
    if !value.is_finite() {
        return Err(SceneError::NotFinite {
            key: key.to_string(),
            value,
        });
    }
    if !bound.ok(value) {
        return Err(SceneError::OutOfRange {
            key: key.to_string(),
            value,
            allowed: bound.words(),
        });
    }
    Ok(value)
}

/// [`check`] for an optional key, `default` when absent.
pub(super) fn check_opt(
    key: &str,
    value: Option<f64>,
    bound: Bound,
    default: f64,
) -> Result<f64, SceneError> {
    value.map_or(Ok(default), |v| check(key, v, bound))
}

/// An integer key within `lo..=hi`, `default` when absent.
pub(super) fn check_int(
    key: &str,
    value: Option<i64>,
    lo: i64,
    hi: i64,
    default: usize,
) -> Result<usize, SceneError> {
    match value {
        None => Ok(default),
        Some(n) if (lo..=hi).contains(&n) => Ok(n as usize),
        Some(n) => Err(SceneError::OutOfRange {
            key: key.to_string(),
            value: n as f64,
            allowed: format!("an integer from {lo} to {hi}"),
        }),
    }
}

/// The choice named `value` among `choices`, `default` when absent.
pub(super) fn choice<T: Copy>(
    key: &str,
    value: Option<&str>,
    choices: &[(&str, T)],
    default: T,
) -> Result<T, SceneError> {
    let Some(value) = value else {
        return Ok(default);
    };
    choices
        .iter()
        .find(|(name, _)| *name == value)
        .map(|(_, v)| *v)
        .ok_or_else(|| SceneError::BadChoice {
            key: key.to_string(),
            value: value.to_string(),
            allowed: choices
                .iter()
                .map(|(n, _)| format!("\"{n}\""))
                .collect::<Vec<_>>()
                .join(", "),
        })
}

/// The plausible ranges, by quantity (`docs/scene-format.md` lists them by key).
pub(super) mod limits {
    use super::Bound;

    /// A mass, kg: from a model car's wheel to a truck's half; 1e-6 keeps the derived
    /// values (sag, damping ratio, ride frequency) finite, as for the inertia.
    pub const MASS_KG: Bound = Bound::between(1e-6, 1e5);
    /// A pitch inertia, kg·m²: 1e-6 keeps the eigenproblem clear of denormals.
    pub const INERTIA_KG_M2: Bound = Bound::between(1e-6, 1e7);
    /// A length of the car (distances from the CG, heights, radii), m: from 1 µm, which
    /// keeps an axle's share of the mass (M·l/L) a normal number.
    pub const CAR_LENGTH_M: Bound = Bound::between(1e-6, 50.0);
    /// A signed position on the car (the seat), m.
    pub const CAR_POSITION_M: Bound = Bound::any(50.0);
    /// A spring stiffness, N/m: a tyre is 1e4–1e6; from 1e-6, which keeps the static sag
    /// (M·g/k) and the eq. 7 damping ratio finite.
    pub const STIFFNESS_N_PER_M: Bound = Bound::between(1e-6, 1e9);
    /// A damping coefficient, N·s/m.
    pub const DAMPING_NS_PER_M: Bound = Bound::non_negative(1e7);
    /// A damping ratio.
    pub const DAMPING_RATIO: Bound = Bound::non_negative(100.0);
    /// A motion ratio (shock travel per wheel travel).
    pub const MOTION_RATIO: Bound = Bound::between(0.01, 100.0);
    /// A travel or deflection, m: from 1 µm, as the car's lengths.
    pub const TRAVEL_M: Bound = Bound::between(1e-6, 10.0);
    /// Speed, km/h.
    pub const SPEED_KMH: Bound = Bound::non_negative(1000.0);
    /// A duration or a time, s.
    pub const TIME_S: Bound = Bound::positive(1e7);
    /// A time that may be 0, s.
    pub const TIME_FROM_0_S: Bound = Bound::non_negative(1e7);
    /// A timestep, s: down to 1 µs.
    pub const TIMESTEP_S: Bound = Bound::between(1e-6, 1.0);
    /// A displacement of the body or a hub from equilibrium, m.
    pub const DISPLACEMENT_M: Bound = Bound::any(10.0);
    /// A pitch from equilibrium, rad (up to a quarter turn).
    pub const ANGLE_RAD: Bound = Bound::any(std::f64::consts::FRAC_PI_2);
    /// A velocity, m/s.
    pub const VELOCITY_M_S: Bound = Bound::any(1000.0);
    /// An angular velocity, rad/s.
    pub const RATE_RAD_S: Bound = Bound::any(1000.0);
    /// A position along the road, m: 10 000 km.
    pub const ROAD_POSITION_M: Bound = Bound::non_negative(1e7);
    /// A signed position along a measured profile, m.
    pub const PROFILE_X_M: Bound = Bound::any(1e7);
    /// A length along the road, m.
    pub const ROAD_LENGTH_M: Bound = Bound::positive(1e7);
    /// A height of the road, m.
    pub const ROAD_HEIGHT_M: Bound = Bound::positive(100.0);
    /// A signed height of the road (a step, a pulse), m.
    pub const ROAD_STEP_M: Bound = Bound::non_zero(100.0);
    /// A signed amplitude (the pulse), m.
    pub const ROAD_AMPLITUDE_M: Bound = Bound::any(100.0);
    /// A circular frequency, rad/s.
    pub const OMEGA_RAD_S: Bound = Bound::positive(1e6);
    /// A width across the track, m.
    pub const WIDTH_M: Bound = Bound::positive(10.0);
    /// A friction coefficient.
    pub const FRICTION: Bound = Bound::non_negative(100.0);
    /// A contact natural frequency, Hz.
    pub const FREQUENCY_HZ: Bound = Bound::positive(1e6);
    /// A torque, N·m.
    pub const TORQUE_NM: Bound = Bound::positive(1e7);
}
