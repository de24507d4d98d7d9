//! Temporary files of the atomic writers: their names, and the process-wide registry of
//! the ones that exist right now (so that a signal handler can remove them).
//!
//! A temporary of the final file `dir/<name>` is `dir/.<name>.tmp-<pid>-<n>`: hidden, in
//! the same directory (the final rename stays on one file system), with the writing
//! process's id and a per-process counter. [`parse_temp_name`] recognizes exactly that
//! pattern and nothing else, so stale temporaries can be found without touching any
//! other file.

use std::collections::BTreeSet;
use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Mutex, MutexGuard};

/// Distinguishes temporary files of concurrent writes within one process.
static TEMP_COUNTER: AtomicUsize = AtomicUsize::new(0);

/// Temporaries that may exist now (registered before they are created, unregistered after
/// they are renamed or removed).
static LIVE: Mutex<BTreeSet<PathBuf>> = Mutex::new(BTreeSet::new());

/// The registry, also after a panic of another thread while it held the lock.
pub(crate) fn live() -> MutexGuard<'static, BTreeSet<PathBuf>> {
    LIVE.lock().unwrap_or_else(|e| e.into_inner())
}

/// A fresh temporary path beside `dir/file_name`.
fn temp_path(dir: &Path, file_name: &std::ffi::OsStr) -> PathBuf {
    let mut name = OsString::from(".");
    name.push(file_name);
    name.push(format!(
        ".tmp-{}-{}",
        std::process::id(),
        TEMP_COUNTER.fetch_add(1, Ordering::Relaxed)
    ));
    dir.join(name)
}

/// The process id in a temporary's file name `.<name>.tmp-<pid>-<n>` (`None` for any
/// other name: `<name>` must be non-empty, `<pid>` and `<n>` ASCII digits).
pub fn parse_temp_name(file_name: &str) -> Option<u32> {
    let rest = file_name.strip_prefix('.')?;
    let at = rest.rfind(".tmp-")?;
    if at == 0 {
        return None;
    }
    let (pid, n) = rest[at + ".tmp-".len()..].split_once('-')?;
    let digits = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit());
    if !digits(pid) || !digits(n) {
        return None;
    }
    pid.parse().ok()
}

/// A registered temporary: removed (and unregistered) on drop unless [`TempFile::keep`]
/// says it was renamed into place. Dropping also happens when a writer panics.
pub(crate) struct TempFile {
    pub(crate) path: PathBuf,
    armed: bool,
}

impl TempFile {
    /// Register a new temporary beside `dir/file_name` (the file itself is created by the
    /// writer).
    pub(crate) fn new(dir: &Path, file_name: &std::ffi::OsStr) -> TempFile {
        let path = temp_path(dir, file_name);
        live().insert(path.clone());
        TempFile { path, armed: true }
    }

    /// The temporary was renamed onto its final name: forget it without removing.
    pub(crate) fn keep(mut self) {
        self.armed = false;
        live().remove(&self.path);
    }
}

impl Drop for TempFile {
    fn drop(&mut self) {
        if self.armed {
            // Best effort: the file may not exist if the writer failed before creating it.
            let _ = std::fs::remove_file(&self.path);
            live().remove(&self.path);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_the_exact_temporary_pattern_is_recognized() {
        assert_eq!(parse_temp_name(".plain.h5.tmp-123-0"), Some(123));
        assert_eq!(parse_temp_name(".a.tmp-1.csv.tmp-77-12"), Some(77));
        for other in [
            "plain.h5.tmp-123-0",
            "..tmp-123-0",
            ".plain.h5.tmp-123",
            ".plain.h5.tmp-12a-0",
            ".plain.h5.tmp-123-0x",
            ".plain.h5.tmp--0",
            ".plain.h5.tmp-123-",
            ".plain.h5",
        ] {
            assert_eq!(parse_temp_name(other), None, "{other}");
        }
    }

    #[test]
    fn a_temporary_is_registered_until_kept_or_dropped() {
        let dir = tempfile::tempdir().unwrap();
        let t = TempFile::new(dir.path(), "x.csv".as_ref());
        let p = t.path.clone();
        assert!(live().contains(&p));
        std::fs::write(&p, "x").unwrap();
        drop(t);
        assert!(!p.exists() && !live().contains(&p));
        let t = TempFile::new(dir.path(), "y.csv".as_ref());
        let p = t.path.clone();
        t.keep();
        assert!(!live().contains(&p));
    }
}
