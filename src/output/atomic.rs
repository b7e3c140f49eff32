//! Atomic file output: write into a temporary file beside the target, rename it over the
//! target only when complete, so a failed or interrupted run never leaves a file that looks
//! whole.
//!
//! Where the bytes go depends on the target ([`AtomicFile::create`]):
//!
//! - `-` is standard output, written as the output goes;
//! - a regular file, or a name that does not exist yet, is replaced atomically: a temporary
//!   file with an unpredictable name is created exclusively beside it (`tempfile`, which
//!   never follows a symlink planted at that name), synced, renamed over the target, and the
//!   directory synced, so that after a crash the target is either the old file or the new
//!   one. A replaced file keeps its permissions; a new one gets 0666 less the umask;
//! - a symlink is followed, and the file it points to is replaced: the link stays a link;
//! - anything else that exists (a FIFO, a character device such as `/dev/null`, a socket),
//!   and the process's own open files (`/dev/stdout`, `/dev/fd/N`, which lead into `/proc`),
//!   is written in place, never renamed over.

use super::cleanup;
use std::fs::{File, OpenOptions};
use std::io::{BufWriter, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};
use tempfile::NamedTempFile;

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

/// Symlinks followed before giving up, as the kernel does (`ELOOP` after 40).
const MAX_LINKS: usize = 40;

/// Where the bytes for a target go.
#[derive(Debug, PartialEq)]
enum Place {
    /// Standard output.
    Stdout,
    /// Opened and written as it is (a FIFO, a device, an open file in /proc).
    Stream,
    /// Replaced by renaming a temporary file over this path (the target with its symlinks
    /// followed).
    Replace(PathBuf),
}

/// Decides how `target` is written (see the module docs).
fn place_of(target: &Path) -> std::io::Result<Place> {
    if target == Path::new("-") {
        return Ok(Place::Stdout);
    }
    let mut path = target.to_path_buf();
    for _ in 0..MAX_LINKS {
        // Links into /proc name open files (`pipe:[…]`, a terminal): only opening them works.
        if path.starts_with("/proc") {
            return Ok(Place::Stream);
        }
        let meta = match std::fs::symlink_metadata(&path) {
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Place::Replace(path)),
            other => other?,
        };
        let kind = meta.file_type();
        if kind.is_symlink() {
            let link = std::fs::read_link(&path)?;
            path = match path.parent() {
                Some(dir) => dir.join(link),
                None => link,
            };
        } else if kind.is_file() {
            return Ok(Place::Replace(path));
        } else if kind.is_dir() {
            return Err(std::io::Error::new(
                std::io::ErrorKind::IsADirectory,
                "is a directory",
            ));
        } else {
            return Ok(Place::Stream);
        }
    }
    Err(std::io::Error::other("too many levels of symbolic links"))
}

/// The open output.
enum Sink {
    /// A temporary file to rename over `dest`; `id` in the cleanup registry.
    Temp {
        file: BufWriter<NamedTempFile>,
        dest: PathBuf,
        id: u64,
    },
    /// The target itself (FIFO, device).
    InPlace(BufWriter<File>),
    /// Standard output.
    Stdout(BufWriter<std::io::Stdout>),
    /// Committed.
    Done,
}

/// A file being written for `target` (see the module docs for where it goes): buffered,
/// seekable when it is a temporary file, and put in place by [`AtomicFile::commit`].
/// Dropped without a commit (an error, a panic), it removes the temporary file and leaves
/// the target untouched; so does an interrupt ([`super::remove_temporary_files`]).
pub struct AtomicFile {
    sink: Sink,
    target: PathBuf,
    /// Bytes written, for the position of a stream that cannot seek.
    written: u64,
}

impl AtomicFile {
    /// Opens the output for `target`: `-` for standard output, a path otherwise.
    pub fn create(target: &Path) -> Result<AtomicFile, WriteError> {
        let error = |error| WriteError {
            path: target.to_path_buf(),
            error,
        };
        let sink = match place_of(target).map_err(error)? {
            Place::Stdout => Sink::Stdout(BufWriter::new(std::io::stdout())),
            Place::Stream => {
                // Append: a regular file reached through /proc keeps what the shell's `>>`
                // put there; a FIFO or a device does not care.
                let file = OpenOptions::new()
                    .append(true)
                    .open(target)
                    .map_err(error)?;
                Sink::InPlace(BufWriter::new(file))
            }
            Place::Replace(dest) => temp_sink(dest).map_err(error)?,
        };
        Ok(AtomicFile {
            sink,
            target: target.to_path_buf(),
            written: 0,
        })
    }

    /// The target path.
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// The temporary path being written, when the target is replaced by a rename.
    pub fn temp_path(&self) -> Option<&Path> {
        match &self.sink {
            Sink::Temp { file, .. } => Some(file.get_ref().path()),
            _ => None,
        }
    }

    /// Whether the output can seek anywhere (a temporary file). A stream (standard output,
    /// a FIFO, a device) can only tell its position.
    pub fn is_seekable(&self) -> bool {
        matches!(self.sink, Sink::Temp { .. })
    }

    /// An I/O error of this file, naming the target.
    pub fn error(&self, error: std::io::Error) -> WriteError {
        WriteError {
            path: self.target.clone(),
            error,
        }
    }

    fn writer(&mut self) -> std::io::Result<&mut dyn Write> {
        match &mut self.sink {
            Sink::Temp { file, .. } => Ok(file),
            Sink::InPlace(file) => Ok(file),
            Sink::Stdout(out) => Ok(out),
            Sink::Done => Err(std::io::Error::other("the file is already committed")),
        }
    }

    /// Completes the output: flushes it; a temporary file is synced, renamed over the target
    /// and its directory synced.
    pub fn commit(mut self) -> Result<(), WriteError> {
        match std::mem::replace(&mut self.sink, Sink::Done) {
            Sink::Temp { file, dest, id } => persist(file, &dest, id).map_err(|e| self.error(e)),
            Sink::InPlace(mut file) => file.flush().map_err(|e| self.error(e)),
            Sink::Stdout(mut out) => out.flush().map_err(|e| self.error(e)),
            Sink::Done => Err(self.error(std::io::Error::other("the file is already committed"))),
        }
    }
}

/// Syncs the temporary file, renames it over `dest` (unless the process was interrupted)
/// and syncs the directory. The file leaves the cleanup registry on every path.
fn persist(file: BufWriter<NamedTempFile>, dest: &Path, id: u64) -> std::io::Result<()> {
    // Data on disk before the name points at it.
    let synced = file
        .into_inner()
        .map_err(|e| e.into_error())
        .and_then(|f| f.as_file().sync_all().map(|()| f));
    let mut registry = cleanup::lock();
    registry.remove(id);
    // On an error the temporary file drops here and removes itself.
    let file = synced?;
    if registry.abandoned() {
        return Err(interrupted());
    }
    file.persist(dest).map_err(|e| e.error)?;
    drop(registry);
    sync_dir(dest)
}

fn interrupted() -> std::io::Error {
    std::io::Error::new(std::io::ErrorKind::Interrupted, "interrupted")
}

/// A temporary file beside `dest`, registered for cleanup, with `dest`'s permissions if it
/// exists.
fn temp_sink(dest: PathBuf) -> std::io::Result<Sink> {
    let dir = match dest.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let name = dest
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "output".into());
    let prefix = format!(".{name}.");
    let mut builder = tempfile::Builder::new();
    builder.prefix(&prefix).suffix(".tmp");
    let existing = std::fs::metadata(&dest).ok().map(|m| m.permissions());
    #[cfg(unix)]
    if existing.is_none() {
        use std::os::unix::fs::PermissionsExt;
        // As File::create: 0666, less the umask (applied by open(2)).
        builder.permissions(std::fs::Permissions::from_mode(0o666));
    }
    let mut registry = cleanup::lock();
    if registry.abandoned() {
        return Err(interrupted());
    }
    let file = builder.tempfile_in(dir).map_err(without_temp_name)?;
    let id = registry.add(file.path());
    drop(registry);
    if let Some(p) = existing {
        file.as_file().set_permissions(p)?;
    }
    Ok(Sink::Temp {
        file: BufWriter::new(file),
        dest,
        id,
    })
}

/// tempfile's error with its ` at path ".x.Ab12Cd.tmp"` cut: the target names the error,
/// and a random name means nothing to the reader.
fn without_temp_name(e: std::io::Error) -> std::io::Error {
    let text = e.to_string();
    match text.rfind(" at path \"") {
        Some(i) => std::io::Error::new(e.kind(), &text[..i]),
        None => e,
    }
}

/// Syncs the directory holding `path`, so that the rename itself survives a crash.
fn sync_dir(path: &Path) -> std::io::Result<()> {
    #[cfg(unix)]
    {
        let dir = match path.parent() {
            Some(d) if !d.as_os_str().is_empty() => d,
            _ => Path::new("."),
        };
        File::open(dir)?.sync_all()
    }
    #[cfg(not(unix))]
    {
        let _ = path;
        Ok(())
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        let n = self.writer()?.write(buf)?;
        self.written += n as u64;
        Ok(n)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.writer()?.flush()
    }
}

/// A temporary file seeks anywhere; a stream answers only where it is (what an MCAP writer
/// with seeking disabled asks).
impl Seek for AtomicFile {
    fn seek(&mut self, pos: SeekFrom) -> std::io::Result<u64> {
        if let Sink::Temp { file, .. } = &mut self.sink {
            let at = file.seek(pos)?;
            self.written = self.written.max(at);
            return Ok(at);
        }
        match pos {
            SeekFrom::Current(0) | SeekFrom::End(0) => Ok(self.written),
            SeekFrom::Start(p) if p == self.written => Ok(p),
            _ => Err(std::io::Error::new(
                std::io::ErrorKind::Unsupported,
                "a stream (standard output, a FIFO, a device) cannot seek",
            )),
        }
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if let Sink::Temp { id, .. } = &self.sink {
            cleanup::lock().remove(*id);
        }
        // Dropping the NamedTempFile removes it; a stream is flushed by its BufWriter.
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn places() {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path();
        assert_eq!(place_of(Path::new("-")).unwrap(), Place::Stdout);
        let new = d.join("new.csv");
        assert_eq!(place_of(&new).unwrap(), Place::Replace(new.clone()));
        std::fs::write(d.join("real.csv"), "old").unwrap();
        #[cfg(unix)]
        {
            std::os::unix::fs::symlink("real.csv", d.join("link.csv")).unwrap();
            std::os::unix::fs::symlink("link.csv", d.join("link2.csv")).unwrap();
            assert_eq!(
                place_of(&d.join("link2.csv")).unwrap(),
                Place::Replace(d.join("real.csv"))
            );
            std::os::unix::fs::symlink("loop", d.join("loop")).unwrap();
            assert!(place_of(&d.join("loop")).is_err());
            assert_eq!(place_of(Path::new("/dev/null")).unwrap(), Place::Stream);
            assert_eq!(place_of(Path::new("/dev/stdout")).unwrap(), Place::Stream);
        }
        let e = place_of(d).unwrap_err();
        assert_eq!(e.kind(), std::io::ErrorKind::IsADirectory);
    }

    #[test]
    fn a_dropped_file_leaves_nothing_and_a_commit_replaces() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("out.csv");
        std::fs::write(&target, "old").unwrap();
        let mut f = AtomicFile::create(&target).unwrap();
        f.write_all(b"new").unwrap();
        let tmp = f.temp_path().unwrap().to_path_buf();
        assert!(tmp.exists());
        drop(f);
        assert!(!tmp.exists());
        assert_eq!(std::fs::read_to_string(&target).unwrap(), "old");
        let mut f = AtomicFile::create(&target).unwrap();
        f.write_all(b"new").unwrap();
        f.commit().unwrap();
        assert_eq!(std::fs::read_to_string(&target).unwrap(), "new");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    }

    #[cfg(unix)]
    #[test]
    fn a_replaced_file_keeps_its_mode() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("secret.csv");
        std::fs::write(&target, "old").unwrap();
        std::fs::set_permissions(&target, std::fs::Permissions::from_mode(0o600)).unwrap();
        write_atomic(&target, |w| w.write_all(b"new").map_err(|e| w.error(e))).unwrap();
        let mode = std::fs::metadata(&target).unwrap().permissions().mode();
        assert_eq!(mode & 0o777, 0o600);
    }
}
