//! Writing outputs: files replaced atomically ([`AtomicFile`]), and tables of named columns
//! as CSV ([`Table`]). Every file the tool writes, CSV, figure, recording or report, goes
//! through [`AtomicFile`]; `-` is standard output. An interrupted process calls
//! [`remove_temporary_files`] before it exits.

mod atomic;
mod cleanup;
mod table;

pub use atomic::{write_atomic, AtomicFile, WriteError};
pub use cleanup::remove_temporary_files;
pub use table::{CsvStream, Table};
