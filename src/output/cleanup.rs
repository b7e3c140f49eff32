//! The temporary files alive in this process, so that an interrupt can remove them
//! ([`remove_temporary_files`]) and no commit can follow it.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Mutex, MutexGuard};

/// Live temporary files by id, and whether the process has given up on its outputs.
pub(super) struct Registry {
    live: BTreeMap<u64, PathBuf>,
    abandoned: bool,
}

static REGISTRY: Mutex<Registry> = Mutex::new(Registry {
    live: BTreeMap::new(),
    abandoned: false,
});
static NEXT_ID: AtomicU64 = AtomicU64::new(0);

/// The registry, even after a panic elsewhere (its data stays consistent: one insert or
/// remove at a time).
pub(super) fn lock() -> MutexGuard<'static, Registry> {
    REGISTRY.lock().unwrap_or_else(|e| e.into_inner())
}

impl Registry {
    /// Whether [`remove_temporary_files`] has run: no new file and no commit after it.
    pub(super) fn abandoned(&self) -> bool {
        self.abandoned
    }

    /// Records a temporary file; returns its id.
    pub(super) fn add(&mut self, path: &Path) -> u64 {
        let id = NEXT_ID.fetch_add(1, Ordering::Relaxed);
        self.live.insert(id, path.to_path_buf());
        id
    }

    /// Forgets a temporary file (committed or removed by its owner).
    pub(super) fn remove(&mut self, id: u64) {
        self.live.remove(&id);
    }
}

/// Removes every temporary file of an output in progress and refuses every later commit,
/// leaving each target as it was. Meant for a signal handler's last act before the process
/// exits; a commit already renaming finishes first (the two share a lock), so a target is
/// either untouched or whole. Returns how many files were removed.
pub fn remove_temporary_files() -> usize {
    let mut registry = lock();
    registry.abandoned = true;
    let removed = registry
        .live
        .values()
        .filter(|p| std::fs::remove_file(p).is_ok())
        .count();
    registry.live.clear();
    removed
}
