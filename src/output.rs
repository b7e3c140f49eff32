//! Writing outputs: atomically (temporary file beside the target, renamed on success), and
//! tables of named columns as CSV.

use std::io::Write;
use std::path::{Path, PathBuf};

/// An output file could not be written.
#[derive(Debug, thiserror::Error)]
#[error("cannot write {path}: {source}")]
pub struct WriteError {
    /// The target path.
    pub path: PathBuf,
    /// The I/O error.
    #[source]
    pub source: std::io::Error,
}

/// The temporary path used while `target` is written: `.NAME.tmp-PID` beside it.
pub fn temp_path(target: &Path) -> PathBuf {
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

/// Writes `target` atomically: `fill` writes into a temporary file beside it, which is
/// flushed, synced and renamed over `target` only if `fill` succeeds. On any error the
/// temporary file is removed and `target` is left untouched.
pub fn write_atomic<E>(
    target: &Path,
    fill: impl FnOnce(&mut std::io::BufWriter<std::fs::File>) -> Result<(), E>,
) -> Result<(), E>
where
    E: From<WriteError>,
{
    let tmp = temp_path(target);
    let werr = |source| WriteError {
        path: target.to_path_buf(),
        source,
    };
    let file = std::fs::File::create(&tmp).map_err(|e| E::from(werr(e)))?;
    let mut w = std::io::BufWriter::new(file);
    let result = fill(&mut w).and_then(|()| {
        let file = w.into_inner().map_err(|e| E::from(werr(e.into_error())))?;
        file.sync_all().map_err(|e| E::from(werr(e)))?;
        std::fs::rename(&tmp, target).map_err(|e| E::from(werr(e)))
    });
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// A table of equally long, named numeric columns. Names carry their unit (`heave_m`).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Table {
    /// (name, values) pairs, in output order.
    pub columns: Vec<(String, Vec<f64>)>,
}

impl Table {
    /// Appends a column.
    pub fn push(&mut self, name: impl Into<String>, values: Vec<f64>) {
        self.columns.push((name.into(), values));
    }

    /// Number of rows (the shortest column's length).
    pub fn rows(&self) -> usize {
        self.columns.iter().map(|(_, v)| v.len()).min().unwrap_or(0)
    }

    /// Writes the table as CSV with a header row. Numbers use Rust's shortest round-trip form.
    pub fn write_csv(&self, w: &mut impl Write) -> std::io::Result<()> {
        let names: Vec<&str> = self.columns.iter().map(|(n, _)| n.as_str()).collect();
        writeln!(w, "{}", names.join(","))?;
        for row in 0..self.rows() {
            for (i, (_, values)) in self.columns.iter().enumerate() {
                if i > 0 {
                    w.write_all(b",")?;
                }
                write!(w, "{}", values[row])?;
            }
            w.write_all(b"\n")?;
        }
        Ok(())
    }

    /// Writes the table to `path` as CSV, atomically.
    pub fn save_csv(&self, path: &Path) -> Result<(), WriteError> {
        write_atomic(path, |w| {
            self.write_csv(w).map_err(|source| WriteError {
                path: path.to_path_buf(),
                source,
            })
        })
    }
}
