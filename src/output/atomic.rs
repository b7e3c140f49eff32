//! Atomic file output: write into a temporary file beside the target, rename it over the
//! target only when complete, so a failed or interrupted run never leaves a file that looks
//! whole.

use std::fs::File;
use std::io::{BufWriter, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

/// An output file could not be written. The message includes the system's reason, so the
/// error has no separate source (an error chain prints it once).
#[derive(Debug, thiserror::Error)]
#[error("cannot write {}: {error}", path.display())]
pub struct WriteError {
    /// The target path.
    pub path: PathBuf,
    /// What the system said.
    pub error: std::io::Error,
}

/// The temporary path used while `target` is written: `.NAME.tmp-PID` beside it.
fn temp_path(target: &Path) -> PathBuf {
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "output".into());
    let tmp = format!(".{name}.tmp-{}", std::process::id());
    match target.parent() {
        Some(dir) if !dir.as_os_str().is_empty() => dir.join(tmp),
        _ => PathBuf::from(tmp),
    }
}

/// A file being written for `target`: a buffered, seekable temporary file beside it, renamed
/// over the target by [`AtomicFile::commit`]. Dropped without a commit (an error, a panic),
/// it removes the temporary file and leaves the target untouched.
pub struct AtomicFile {
    file: Option<BufWriter<File>>,
    tmp: PathBuf,
    target: PathBuf,
}

impl AtomicFile {
    /// Creates the temporary file for `target`.
    pub fn create(target: &Path) -> Result<AtomicFile, WriteError> {
        let tmp = temp_path(target);
        let file = File::create(&tmp).map_err(|error| WriteError {
            path: target.to_path_buf(),
            error,
        })?;
        Ok(AtomicFile {
            file: Some(BufWriter::new(file)),
            tmp,
            target: target.to_path_buf(),
        })
    }

    /// The target path.
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// The temporary path being written.
    pub fn temp_path(&self) -> &Path {
        &self.tmp
    }

    /// An I/O error of this file, naming the target.
    pub fn error(&self, error: std::io::Error) -> WriteError {
        WriteError {
            path: self.target.clone(),
            error,
        }
    }

    fn writer(&mut self) -> std::io::Result<&mut BufWriter<File>> {
        self.file
            .as_mut()
            .ok_or_else(|| std::io::Error::other("the file is already committed"))
    }

    /// Flushes and syncs the file and renames it over the target.
    pub fn commit(mut self) -> Result<(), WriteError> {
        let buffered = self
            .file
            .take()
            .ok_or_else(|| self.error(std::io::Error::other("the file is already committed")))?;
        let file = buffered
            .into_inner()
            .map_err(|e| self.error(e.into_error()))?;
        file.sync_all().map_err(|e| self.error(e))?;
        drop(file);
        std::fs::rename(&self.tmp, &self.target).map_err(|e| self.error(e))?;
        // Renamed: nothing left to remove.
        self.tmp = PathBuf::new();
        Ok(())
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.writer()?.write(buf)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.writer()?.flush()
    }
}

impl Seek for AtomicFile {
    fn seek(&mut self, pos: SeekFrom) -> std::io::Result<u64> {
        self.writer()?.seek(pos)
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        // Close the file first, then remove what it wrote.
        self.file = None;
        if !self.tmp.as_os_str().is_empty() {
            let _ = std::fs::remove_file(&self.tmp);
        }
    }
}

/// Writes `target` atomically: `fill` writes into an [`AtomicFile`], which is committed only
/// if `fill` succeeds; on any error the target is left untouched.
pub fn write_atomic<E>(
    target: &Path,
    fill: impl FnOnce(&mut AtomicFile) -> Result<(), E>,
) -> Result<(), E>
where
    E: From<WriteError>,
{
    let mut file = AtomicFile::create(target)?;
    fill(&mut file)?;
    Ok(file.commit()?)
}
