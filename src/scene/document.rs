//! A scene file read once: its text, its parsed document and the profile files it refers to.
//! The scene as written is validated when the document is loaded; copies with other values
//! set ([`SceneDocument::edited`]) are validated again from memory, reading no file.
//!
//! The file is TOML, or JSON (the same keys, objects for tables, an array of objects for
//! `obstacle`) when its name ends in `.json` or its text starts with `{`. It may be a pipe
//! (`<(…)`), since it is read once; it must not be a device, nor larger than
//! [`MAX_SCENE_BYTES`].

use super::edit::{set_number, EditError};
use super::parse::{parse, spec_of_table, Format};
use super::validate::validate;
use super::{LoadError, Scene, SceneError};
use crate::road::profile::{self, MeasuredProfile};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// A scene file in memory.
#[derive(Debug, Clone)]
pub struct SceneDocument {
    path: PathBuf,
    text: String,
    /// Whether the text is JSON (else TOML).
    json: bool,
    table: toml::Table,
    /// Profile files as written in the scene, to their resolved path and contents.
    profiles: BTreeMap<String, (PathBuf, Arc<MeasuredProfile>)>,
    scene: Scene,
}

/// Why an edited copy of a document is not a scene.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EditedError {
    /// A key that cannot be set.
    #[error(transparent)]
    Key(#[from] EditError),
    /// The edited scene does not validate.
    #[error(transparent)]
    Scene(#[from] SceneError),
}

impl SceneDocument {
    /// Reads and validates a scene file. `path` names the file in every error.
    pub fn load(path: impl AsRef<Path>) -> Result<SceneDocument, LoadError> {
        let path = path.as_ref();
        let text = read_text(path).map_err(|error| LoadError::new(path, error))?;
        let format = Format::of(path, &text);
        Self::parsed(text, path, format)
    }

    /// Parses and validates TOML scene text as the file `path` (which names it in errors and
    /// locates its profile files).
    pub fn from_toml_str(text: String, path: &Path) -> Result<SceneDocument, LoadError> {
        Self::parsed(text, path, Format::Toml)
    }

    /// Parses and validates JSON scene text (the TOML format's keys and tables as objects)
    /// as the file `path`.
    pub fn from_json_str(text: String, path: &Path) -> Result<SceneDocument, LoadError> {
        Self::parsed(text, path, Format::Json)
    }

    fn parsed(text: String, path: &Path, format: Format) -> Result<SceneDocument, LoadError> {
        let wrap = |error| LoadError::new(path, error);
        let only_comments = text.lines().all(|l| {
            let l = l.trim();
            l.is_empty() || (format == Format::Toml && l.starts_with('#'))
        });
        if only_comments {
            return Err(wrap(SceneError::Empty));
        }
        let (spec, table) = parse(&text, format).map_err(wrap)?;
        let base = path.parent().unwrap_or(Path::new("")).to_path_buf();
        let mut profiles = BTreeMap::new();
        let scene = validate(&spec, &mut |name| {
            let file = base.join(name);
            let p = Arc::new(profile::load(&file)?);
            profiles.insert(name.to_string(), (file.clone(), p.clone()));
            Ok((file, p))
        })
        .map_err(wrap)?;
        Ok(SceneDocument {
            path: path.to_path_buf(),
            text,
            json: format == Format::Json,
            table,
            profiles,
            scene,
        })
    }

    /// The scene as written.
    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// The scene as written, keeping nothing else of the document.
    pub fn into_scene(self) -> Scene {
        self.scene
    }

    /// The scene file's path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The scene file's text, as read.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// The scene as TOML: the text as read for a TOML file, the document written as TOML
    /// for a JSON one (the same keys and values).
    pub fn toml_text(&self) -> String {
        if self.json {
            toml::to_string(&self.table).unwrap_or_else(|_| self.text.clone())
        } else {
            self.text.clone()
        }
    }

    /// Whether `key` names a number that can be set (an existing or optional number of the
    /// format; a key the format lacks is found only when the edited copy is validated).
    pub fn check_key(&self, key: &str) -> Result<(), EditError> {
        set_number(&mut self.table.clone(), key, 0.0)
    }

    /// The scene with each `(key, value)` set, validated as the file would be. Setting one of
    /// an axle's two damping keys removes the other.
    pub fn edited(&self, values: &[(&str, f64)]) -> Result<Scene, EditedError> {
        let mut table = self.table.clone();
        for &(key, value) in values {
            set_number(&mut table, key, value)?;
        }
        let spec = spec_of_table(table)?;
        Ok(validate(
            &spec,
            &mut |name| match self.profiles.get(name) {
                Some((file, p)) => Ok((file.clone(), p.clone())),
                None => {
                    let file = self.path.parent().unwrap_or(Path::new("")).join(name);
                    Ok((file.clone(), Arc::new(profile::load(&file)?)))
                }
            },
        )?)
    }
}

/// The most a scene file may hold, bytes (16 MiB: the largest ready scene is under 2 kB).
pub const MAX_SCENE_BYTES: u64 = 16 << 20;

fn read_text(path: &Path) -> Result<String, SceneError> {
    use crate::input::{first_non_text, read_limited, ReadError};
    let bytes = read_limited(path, MAX_SCENE_BYTES, true).map_err(|e| match e {
        ReadError::Io(e) => SceneError::Io(e.to_string()),
        ReadError::Directory => SceneError::IsDirectory,
        ReadError::NotAFile(kind) => SceneError::NotAFile { kind },
        ReadError::TooLarge => SceneError::TooLarge {
            limit: MAX_SCENE_BYTES,
        },
    })?;
    if let Some(offset) = first_non_text(&bytes) {
        let before = String::from_utf8_lossy(&bytes[..offset]);
        let (line, column) = super::parse::line_column(&before, before.len());
        return Err(SceneError::NotText { line, column });
    }
    String::from_utf8(bytes).map_err(|_| SceneError::NotText { line: 1, column: 1 })
}
