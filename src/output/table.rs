//! Tables of named numeric columns, written as CSV.

use super::{write_atomic, WriteError};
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
        write_atomic(path, |w| self.write_csv(w).map_err(|e| w.error(e)))
    }
}
