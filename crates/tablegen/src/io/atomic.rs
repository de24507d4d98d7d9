//! Atomic writes of one file or of several files as one unit.
//!
//! [`write_files_atomically`] writes every file to a temporary beside it, syncs all of
//! them, and only then renames them onto their final names (and syncs the directories):
//! when anything fails before the renames, every temporary is removed and every existing
//! file is left untouched. What can be checked before writing is checked first (a final
//! name that is an existing directory, a missing directory), so those failures cost
//! nothing and change nothing.
//!
//! The renames themselves come last and one after the other; `rename(2)` of a file onto a
//! file in the same directory fails only in exceptional ways (the disk removed, the
//! directory made read-only in between). A process killed between two renames leaves one
//! new file beside one old one: their different `table_id` (see [`super::identity`])
//! makes that visible, and `bearing-tables info` says so.

use std::path::{Path, PathBuf};

use super::cleanup::remove_stale_temporaries;
use super::temp::TempFile;
use super::IoError;

/// A writer of one file, called with the path of the temporary to create.
pub type FileWriter<'a> = Box<dyn FnOnce(&Path) -> Result<(), IoError> + 'a>;

/// One file of [`write_files_atomically`]: its final path and the writer, called with the
/// path of the temporary to create.
pub struct PendingFile<'a> {
    pub path: &'a Path,
    pub write: FileWriter<'a>,
}

impl<'a> PendingFile<'a> {
    pub fn new(path: &'a Path, write: impl FnOnce(&Path) -> Result<(), IoError> + 'a) -> Self {
        PendingFile {
            path,
            write: Box::new(write),
        }
    }
}

/// Write a file through a temporary and rename it onto `path` ([`write_files_atomically`]
/// of one file).
///
/// `write` is called with the path of a temporary file `.<name>.tmp-<pid>-<n>` in the
/// same directory as `path`. When `write` succeeds the temporary is synced to disk and
/// renamed onto `path`, replacing any previous file. When it fails (or panics) the
/// temporary is removed and an existing file at `path` is left untouched; the writer's
/// error is returned.
pub fn write_atomically(
    path: &Path,
    write: impl FnOnce(&Path) -> Result<(), IoError>,
) -> Result<(), IoError> {
    write_files_atomically(vec![PendingFile::new(path, write)])
}

/// Write several files as one unit: all temporaries written, all synced, then all renamed
/// (see the module documentation). The first error is returned.
pub fn write_files_atomically(files: Vec<PendingFile<'_>>) -> Result<(), IoError> {
    let mut places = Vec::with_capacity(files.len());
    for f in &files {
        places.push(check_destination(f.path)?);
    }
    for (dir, _) in &places {
        remove_stale_temporaries(dir);
    }
    let mut temps = Vec::with_capacity(files.len());
    for (f, (dir, name)) in files.into_iter().zip(&places) {
        let temp = TempFile::new(dir, name);
        (f.write)(&temp.path)?;
        temps.push((temp, f.path));
    }
    for (temp, path) in &temps {
        sync_file(&temp.path, path)?;
    }
    for (temp, path) in temps {
        std::fs::rename(&temp.path, path).map_err(|e| IoError::Replace {
            path: path.to_path_buf(),
            temp: temp.path.clone(),
            detail: e.to_string(),
        })?;
        temp.keep();
    }
    for (dir, _) in &places {
        sync_dir(dir);
    }
    Ok(())
}

/// The directory and file name of `path`, after checking that a file can be put there:
/// the path names a file, is not an existing directory, and its directory exists.
fn check_destination(path: &Path) -> Result<(PathBuf, std::ffi::OsString), IoError> {
    let refuse = |detail: &str| IoError::Create {
        path: path.to_path_buf(),
        detail: detail.to_string(),
    };
    let name = path
        .file_name()
        .ok_or_else(|| refuse("the path does not name a file"))?;
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    if path.is_dir() {
        return Err(refuse("it is an existing directory (nothing was written)"));
    }
    if !dir.is_dir() {
        return Err(refuse("its directory does not exist (nothing was written)"));
    }
    Ok((dir, name.to_os_string()))
}

/// Sync the temporary of `path` to disk.
fn sync_file(temp: &Path, path: &Path) -> Result<(), IoError> {
    std::fs::File::open(temp)
        .and_then(|f| f.sync_all())
        .map_err(|e| IoError::Write {
            path: path.to_path_buf(),
            what: "data to disk (sync of the temporary file)".to_string(),
            detail: e.to_string(),
        })
}

/// Sync a directory so that the renames in it are on disk (best effort: not every system
/// can open a directory for syncing, and the files themselves are already in place).
fn sync_dir(dir: &Path) {
    if let Ok(d) = std::fs::File::open(dir) {
        let _ = d.sync_all();
    }
}
