//! Errors of loading a scene. Each names the key, the value and what is allowed.

use std::fmt;
use std::path::PathBuf;

/// A scene error together with the file it came from. Displayed as `FILE: message`.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadError {
    /// The scene file.
    pub path: PathBuf,
    /// What is wrong with it.
    pub error: SceneError,
}

impl fmt::Display for LoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.path.display(), self.error)
    }
}

/// The message already includes the inner error, so no `source` is reported: error chains
/// print it once.
impl std::error::Error for LoadError {}

/// What is wrong with a scene.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SceneError {
    /// The file could not be read.
    #[error("cannot read the scene file: {0}")]
    Io(String),
    /// The path is a directory.
    #[error("is a directory; expected a TOML scene file")]
    IsDirectory,
    /// The file holds nothing.
    #[error("the scene file is empty; it needs at least `name`, [vehicle] and [run]")]
    Empty,
    /// The file is not UTF-8 text.
    #[error("not a text file (binary or not UTF-8); expected a TOML scene file")]
    NotText,
    /// TOML syntax, a wrong type, a missing or an unknown key.
    #[error("line {line}, column {column}: {message}")]
    Parse {
        /// 1-based line of the offending text.
        line: usize,
        /// 1-based column.
        column: usize,
        /// The parser's message, with a suggestion for an unknown key.
        message: String,
    },
    /// A number is NaN or infinite.
    #[error("`{key}` is {value}; it must be a finite number")]
    NotFinite {
        /// Dotted key, such as `vehicle.front.stiffness_n_per_m`.
        key: String,
        /// The value as written.
        value: f64,
    },
    /// A number outside its allowed range.
    #[error("`{key}` = {value} is out of range; allowed: {allowed}")]
    OutOfRange {
        /// Dotted key.
        key: String,
        /// The value as written.
        value: f64,
        /// The allowed range, in words (`> 0`, `0 to 1`).
        allowed: String,
    },
    /// Both or neither of the two damping keys.
    #[error(
        "[vehicle.{axle}] give exactly one of `damping_ns_per_m` and `damping_ratio` ({found})"
    )]
    Damping {
        /// `front` or `rear`.
        axle: &'static str,
        /// `both are given` or `neither is given`.
        found: &'static str,
    },
    /// An obstacle kind that does not exist.
    #[error("`obstacle.{index}.kind` = \"{kind}\" is not an obstacle kind{suggestion}; allowed: {allowed}")]
    UnknownObstacleKind {
        /// Index of the obstacle in the file, from 0.
        index: usize,
        /// The kind as written.
        kind: String,
        /// ` (did you mean "x"?)` or empty.
        suggestion: String,
        /// The valid kinds.
        allowed: String,
    },
    /// An obstacle lacks a key its kind needs.
    #[error("`obstacle.{index}` ({kind}) is missing `{key}`; a {kind} takes: {allowed}")]
    MissingObstacleKey {
        /// Index of the obstacle, from 0.
        index: usize,
        /// Its kind.
        kind: &'static str,
        /// The missing key.
        key: &'static str,
        /// The keys the kind takes.
        allowed: String,
    },
    /// An obstacle has a key that belongs to another kind.
    #[error("`obstacle.{index}.{key}` does not apply to a {kind}; a {kind} takes: {allowed}")]
    ForeignObstacleKey {
        /// Index of the obstacle, from 0.
        index: usize,
        /// Its kind.
        kind: &'static str,
        /// The key that does not apply.
        key: &'static str,
        /// The keys the kind takes.
        allowed: String,
    },
    /// A string-valued key with a value that is not one of its choices.
    #[error("`{key}` = \"{value}\" is not allowed; allowed: {allowed}")]
    BadChoice {
        /// Dotted key.
        key: String,
        /// The value as written.
        value: String,
        /// The choices.
        allowed: String,
    },
    /// A `profile` obstacle's CSV file is missing or malformed.
    #[error(
        "`obstacle.{index}.file` = \"{file}\": {error}; a profile is a CSV of x_m,height_m rows"
    )]
    Profile {
        /// Index of the obstacle, from 0.
        index: usize,
        /// The file as written in the scene.
        file: String,
        /// What is wrong with it: the CSV's path, the line and the fault.
        error: crate::road::profile::ProfileError,
    },
    /// `duration_s / timestep_s` is more steps than the limit.
    #[error("`run.duration_s` / `run.timestep_s` = {steps} steps, over the limit of {limit}; lengthen the timestep or shorten the run")]
    TooManySteps {
        /// The steps asked for.
        steps: f64,
        /// [`super::MAX_STEPS`].
        limit: u64,
    },
}

impl SceneError {
    /// Converts a TOML/serde error, locating it in `text` and suggesting the nearest valid
    /// key for an unknown one.
    pub(crate) fn from_toml(error: &toml::de::Error, text: &str) -> SceneError {
        let (line, column) = match error.span() {
            Some(span) => line_column(text, span.start),
            None => (1, 1),
        };
        let mut message = error.message().trim().to_string();
        if let Some(suggestion) = suggest_key(&message) {
            message.push_str(&format!(" (did you mean `{suggestion}`?)"));
        }
        SceneError::Parse {
            line,
            column,
            message,
        }
    }
}

fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, column)
}

/// For serde's "unknown field `x`, expected one of `a`, `b`" (or "expected `a`"), the
/// valid key nearest to `x`, if one is near enough to be a likely typo.
fn suggest_key(message: &str) -> Option<String> {
    let rest = message.strip_prefix("unknown field `")?;
    let (unknown, rest) = rest.split_once('`')?;
    let candidates: Vec<&str> = rest.split('`').skip(1).step_by(2).collect();
    nearest(unknown, &candidates)
}

/// The candidate nearest to `word` by Jaro–Winkler similarity, when similar enough.
pub(crate) fn nearest(word: &str, candidates: &[&str]) -> Option<String> {
    candidates
        .iter()
        .map(|c| (strsim::jaro_winkler(word, c), *c))
        .filter(|(score, _)| *score > 0.7)
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, c)| c.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suggests_nearest_key() {
        let m = "unknown field `mas_kg`, expected one of `mass_kg`, `pitch_inertia_kg_m2`";
        assert_eq!(suggest_key(m).as_deref(), Some("mass_kg"));
        assert_eq!(suggest_key("missing field `x`"), None);
    }

    #[test]
    fn locates_offsets() {
        assert_eq!(line_column("ab\ncd", 4), (2, 2));
        assert_eq!(line_column("ab", 0), (1, 1));
    }
}
