//! Reading an input file whole: only what is a file (or, where allowed, a pipe), and never
//! more than a limit, so that a FIFO, `/dev/zero` or `/proc/…` cannot hang or flood a run.

use std::io::Read;
use std::path::Path;

/// Why an input was not read.
#[derive(Debug)]
pub(crate) enum ReadError {
    /// The system's error (missing, permission).
    Io(std::io::Error),
    /// A directory.
    Directory,
    /// Not a regular file (nor an allowed pipe): what it is.
    NotAFile(&'static str),
    /// Longer than the limit.
    TooLarge,
}

/// What a non-regular file is, in words.
fn kind_of(kind: std::fs::FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if kind.is_fifo() {
            return "named pipe (FIFO)";
        }
        if kind.is_char_device() {
            return "character device";
        }
        if kind.is_block_device() {
            return "block device";
        }
        if kind.is_socket() {
            return "socket";
        }
    }
    let _ = kind;
    "special file"
}

/// Reads `path` (symlinks followed) if it is a regular file, or a pipe when `pipes` is set,
/// of at most `limit` bytes. The type is checked before opening, since opening a FIFO waits
/// for a writer.
pub(crate) fn read_limited(path: &Path, limit: u64, pipes: bool) -> Result<Vec<u8>, ReadError> {
    let meta = std::fs::metadata(path).map_err(ReadError::Io)?;
    let kind = meta.file_type();
    if kind.is_dir() {
        return Err(ReadError::Directory);
    }
    let name = kind_of(kind);
    let pipe = name.starts_with("named pipe");
    if !(kind.is_file() || pipes && pipe) {
        return Err(ReadError::NotAFile(name));
    }
    // A regular file says its size (files in /proc say 0 and are caught by the read below).
    if meta.len() > limit {
        return Err(ReadError::TooLarge);
    }
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .and_then(|f| f.take(limit + 1).read_to_end(&mut bytes))
        .map_err(ReadError::Io)?;
    if bytes.len() as u64 > limit {
        return Err(ReadError::TooLarge);
    }
    Ok(bytes)
}

/// The byte offset of the first byte that is not text (a NUL, or invalid UTF-8), if any.
pub(crate) fn first_non_text(bytes: &[u8]) -> Option<usize> {
    let nul = bytes.iter().position(|&b| b == 0);
    let bad = std::str::from_utf8(bytes).err().map(|e| e.valid_up_to());
    match (nul, bad) {
        (Some(a), Some(b)) => Some(a.min(b)),
        (a, b) => a.or(b),
    }
}

/// At most `max` characters of `text`, escaped (`{:?}`), with `…` when cut: safe to quote
/// in an error whatever the file holds.
pub(crate) fn excerpt(text: &str, max: usize) -> String {
    let cut: String = text.chars().take(max).collect();
    let more = if text.chars().nth(max).is_some() {
        "…"
    } else {
        ""
    };
    format!("{cut:?}{more}")
}
