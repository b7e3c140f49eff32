//! Tables of named numeric columns, written as CSV.

use super::{write_atomic, AtomicFile, WriteError};
use std::io::Write;
use std::path::Path;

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
        write_header(w, &names)?;
        self.write_rows(w)
    }

    /// Writes the rows alone.
    fn write_rows(&self, w: &mut impl Write) -> std::io::Result<()> {
        let mut row = Vec::with_capacity(self.columns.len());
        for k in 0..self.rows() {
            row.clear();
            row.extend(self.columns.iter().map(|(_, values)| values[k]));
            write_row(w, &row)?;
        }
        Ok(())
    }

    /// Writes the table to `path` as CSV, atomically.
    pub fn save_csv(&self, path: &Path) -> Result<(), WriteError> {
        write_atomic(path, |w| self.write_csv(w).map_err(|e| w.error(e)))
    }
}

fn write_header(w: &mut impl Write, names: &[&str]) -> std::io::Result<()> {
    writeln!(w, "{}", names.join(","))
}

fn write_row(w: &mut impl Write, values: &[f64]) -> std::io::Result<()> {
    for (i, v) in values.iter().enumerate() {
        if i > 0 {
            w.write_all(b",")?;
        }
        write!(w, "{v}")?;
    }
    w.write_all(b"\n")
}

/// A CSV written as its rows are made, atomically: nothing is kept in memory, and the target
/// appears, whole, only at [`CsvStream::commit`].
pub struct CsvStream {
    file: AtomicFile,
    columns: usize,
}

impl CsvStream {
    /// Opens `path` (`-` for standard output) and writes the header of columns `names`.
    pub fn create(path: &Path, names: &[&str]) -> Result<CsvStream, WriteError> {
        let mut file = AtomicFile::create(path)?;
        write_header(&mut file, names).map_err(|e| file.error(e))?;
        Ok(CsvStream {
            file,
            columns: names.len(),
        })
    }

    /// Appends one row, as many values as the header has names.
    pub fn row(&mut self, values: &[f64]) -> Result<(), WriteError> {
        debug_assert_eq!(values.len(), self.columns);
        write_row(&mut self.file, values).map_err(|e| self.file.error(e))
    }

    /// Appends every row of `table`, whose columns are the header's.
    pub fn rows(&mut self, table: &Table) -> Result<(), WriteError> {
        debug_assert_eq!(table.columns.len(), self.columns);
        table
            .write_rows(&mut self.file)
            .map_err(|e| self.file.error(e))
    }

    /// Puts the file in place.
    pub fn commit(self) -> Result<(), WriteError> {
        self.file.commit()
    }
}
