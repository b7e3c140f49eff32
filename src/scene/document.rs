//! A scene file read once: its text, its parsed document and the profile files it refers to.
//! The scene as written is validated when the document is loaded; copies with other values
//! set ([`SceneDocument::edited`]) are validated again from memory, reading no file.

use super::edit::{set_number, EditError};
use super::spec::SceneSpec;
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
        Self::from_toml_str(text, path)
    }

    /// Parses and validates scene text as the file `path` (which names it in errors and
    /// locates its profile files).
    pub fn from_toml_str(text: String, path: &Path) -> Result<SceneDocument, LoadError> {
        let wrap = |error| LoadError::new(path, error);
        let only_comments = text
            .lines()
            .all(|l| l.trim().is_empty() || l.trim_start().starts_with('#'));
        if only_comments {
            return Err(wrap(SceneError::Empty));
        }
        let spec: SceneSpec =
            toml::from_str(&text).map_err(|e| wrap(SceneError::from_toml(&e, &text)))?;
        let table: toml::Table =
            toml::from_str(&text).map_err(|e| wrap(SceneError::from_toml(&e, &text)))?;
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
        let spec: SceneSpec = toml::Value::Table(table)
            .try_into()
            .map_err(|e: toml::de::Error| SceneError::from_toml(&e, ""))?;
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

fn read_text(path: &Path) -> Result<String, SceneError> {
    if path.is_dir() {
        return Err(SceneError::IsDirectory);
    }
    let bytes = std::fs::read(path).map_err(|e| SceneError::Io(e.to_string()))?;
    if bytes.contains(&0) {
        return Err(SceneError::NotText);
    }
    String::from_utf8(bytes).map_err(|_| SceneError::NotText)
}
