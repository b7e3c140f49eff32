//! The obstacle kinds of a scene and the keys each takes.

use std::path::PathBuf;

/// The obstacle kinds, and the keys each takes besides `kind`.
pub(crate) const OBSTACLE_KEYS: &[(&str, &[&str])] = &[
    ("log", &["at_m", "diameter_m"]),
    ("bump", &["at_m", "height_m", "length_m"]),
    ("step", &["at_m", "height_m"]),
    ("pothole", &["at_m", "depth_m", "length_m"]),
    ("ramp", &["at_m", "height_m", "length_m"]),
    (
        "washboard",
        &["at_m", "amplitude_m", "wavelength_m", "count"],
    ),
    (
        "pulse",
        &["amplitude_m", "omega_rad_s", "start_s", "rear_lag_s"],
    ),
    ("random", &["at_m", "length_m", "class", "seed"]),
    ("profile", &["at_m", "file"]),
];

/// An obstacle on the road. `at_m` is the distance from the front tyre's contact point at
/// t = 0 to where the obstacle begins.
/// Serialized as the scene format writes it: `{"kind": "log", "at_m": …}`.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum Obstacle {
    /// A cylinder of `diameter_m` lying across the track, resting on the ground.
    Log {
        /// Where the obstacle begins along the track, m.
        at_m: f64,
        /// Diameter, m.
        diameter_m: f64,
    },
    /// A haversine bump: h/2·(1 − cos 2πs/L) for 0 ≤ s ≤ L.
    Bump {
        /// Where the obstacle begins along the track, m.
        at_m: f64,
        /// Height, m.
        height_m: f64,
        /// Length along the track, m.
        length_m: f64,
    },
    /// A sharp step of `height_m` (negative = down) that stays for the rest of the road.
    Step {
        /// Where the obstacle begins along the track, m.
        at_m: f64,
        /// Height, m; negative for a step down.
        height_m: f64,
    },
    /// A rectangular hole of `depth_m` and `length_m` with vertical walls.
    Pothole {
        /// Where the obstacle begins along the track, m.
        at_m: f64,
        /// Depth below the level, m.
        depth_m: f64,
        /// Length along the track, m.
        length_m: f64,
    },
    /// A straight rise of `height_m` over `length_m`, level after it.
    Ramp {
        /// Where the obstacle begins along the track, m.
        at_m: f64,
        /// Height, m.
        height_m: f64,
        /// Length along the track, m.
        length_m: f64,
    },
    /// `count` full waves A·(1 − cos 2πs/λ): crests 2A high, never below the ground.
    Washboard {
        /// Where the obstacle begins along the track, m.
        at_m: f64,
        /// Amplitude A, m.
        amplitude_m: f64,
        /// Wavelength λ, m.
        wavelength_m: f64,
        /// Number of waves.
        count: u32,
    },
    /// The paper's input, prescribed at the wheel centres: A·sin(ω(t − start)) for
    /// 0 ≤ t − start ≤ π/ω at the front, the same `rear_lag_s` later at the rear.
    Pulse {
        /// Amplitude A, m.
        amplitude_m: f64,
        /// Circular frequency ω, rad/s.
        omega_rad_s: f64,
        /// When the front pulse starts, s.
        start_s: f64,
        /// Lag of the rear pulse behind the front, s.
        rear_lag_s: f64,
    },
    /// An ISO 8608 random road of `length_m` from `at_m`, of class `class_k` (1 = A … 8 = H),
    /// generated for `seed` ([`crate::road::random`]).
    Random {
        /// Where the obstacle begins along the track, m.
        at_m: f64,
        /// Length along the track, m.
        length_m: f64,
        /// ISO 8608 class, 1 = A … 8 = H.
        class_k: u8,
        /// Seed of the random phases.
        seed: u64,
    },
    /// A measured profile from a CSV of `x_m,height_m` ([`crate::road::profile`]), its first
    /// row at `at_m`, resampled to `heights` every `dx_m`. `file` is the path as resolved
    /// against the scene file's directory.
    Profile {
        /// Where the obstacle begins along the track, m.
        at_m: f64,
        /// The CSV, resolved against the scene file's directory (not serialized: `name` says
        /// it without the machine's directories).
        #[serde(skip)]
        file: PathBuf,
        /// The CSV as the scene names it (relative to the scene file): what reports show.
        name: String,
        /// Sample spacing, m.
        dx_m: f64,
        /// Heights, m, one per sample.
        heights: std::sync::Arc<[f64]>,
    },
}

impl Obstacle {
    /// The `kind` key's value for this obstacle.
    pub fn kind(&self) -> &'static str {
        match self {
            Obstacle::Log { .. } => "log",
            Obstacle::Bump { .. } => "bump",
            Obstacle::Step { .. } => "step",
            Obstacle::Pothole { .. } => "pothole",
            Obstacle::Ramp { .. } => "ramp",
            Obstacle::Washboard { .. } => "washboard",
            Obstacle::Pulse { .. } => "pulse",
            Obstacle::Random { .. } => "random",
            Obstacle::Profile { .. } => "profile",
        }
    }
}
