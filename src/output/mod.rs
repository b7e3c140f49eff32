//! Writing outputs: files replaced atomically ([`AtomicFile`]), and tables of named columns
//! as CSV ([`Table`]). Every file the tool writes, CSV, figure, recording or report, goes
//! through [`AtomicFile`].

mod atomic;
mod table;

pub use atomic::{write_atomic, AtomicFile, WriteError};
pub use table::Table;
