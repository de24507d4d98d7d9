//! Temporaries left behind: removed on SIGINT/SIGTERM, and stale ones of dead processes
//! removed before the next write into their directory.
//!
//! A SIGKILL (or a power cut) cannot be caught, so [`remove_stale_temporaries`] runs at the
//! start of every atomic write: it removes the files of the exact temporary pattern
//! ([`super::temp::parse_temp_name`]) whose process is gone. A file of a live process
//! (another run writing into the same directory) is never touched, nor is any other file.

use std::path::Path;

use super::temp::{live, parse_temp_name};

/// Install handlers of SIGINT and SIGTERM (Unix) that remove the live temporaries of this
/// process and exit with status 128 + the signal number (130 and 143), as a shell reports
/// a process killed by the signal. Call it once, at the start of `main`.
///
/// The handler runs on a thread of its own (`signal-hook`), so it may lock and remove
/// files; it exits with `_exit`, without running `atexit` handlers (HDF5's library
/// shutdown must not run while another thread is inside an HDF5 call).
pub fn install_signal_cleanup() -> std::io::Result<()> {
    #[cfg(unix)]
    {
        use signal_hook::consts::{SIGINT, SIGTERM};
        let mut signals = signal_hook::iterator::Signals::new([SIGINT, SIGTERM])?;
        std::thread::Builder::new()
            .name("signal-cleanup".to_string())
            .spawn(move || {
                if let Some(signal) = signals.forever().next() {
                    remove_live_temporaries_and_exit(signal);
                }
            })?;
    }
    Ok(())
}

/// Remove every registered temporary and end the process with 128 + `signal`.
#[cfg(unix)]
fn remove_live_temporaries_and_exit(signal: i32) -> ! {
    // The lock is held until the process ends, so no writer registers a new temporary
    // after the removal.
    let registry = live();
    for path in registry.iter() {
        let _ = std::fs::remove_file(path);
    }
    // SAFETY: `_exit` ends the process at once; it is async-signal-safe and takes no
    // pointer. Not running atexit handlers is the point (see `install_signal_cleanup`).
    unsafe { libc::_exit(128 + signal) }
}

/// Whether process `pid` exists, or `None` where that cannot be told (no `/proc`).
fn process_exists(pid: u32) -> Option<bool> {
    if !Path::new("/proc/self").exists() {
        return None;
    }
    Some(Path::new("/proc").join(pid.to_string()).exists())
}

/// Remove the temporaries `.<name>.tmp-<pid>-<n>` in `dir` whose process `<pid>` no longer
/// exists (regular files only). Returns how many were removed. Does nothing where process
/// liveness cannot be told (no `/proc`), and never fails: a directory that cannot be
/// listed is the next write's error to report.
pub fn remove_stale_temporaries(dir: &Path) -> usize {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return 0;
    };
    let own = std::process::id();
    let mut removed = 0;
    for entry in entries.flatten() {
        let name = entry.file_name();
        let Some(pid) = name.to_str().and_then(parse_temp_name) else {
            continue;
        };
        if pid == own || process_exists(pid) != Some(false) {
            continue;
        }
        let is_file = entry.file_type().is_ok_and(|t| t.is_file());
        if is_file && std::fs::remove_file(entry.path()).is_ok() {
            removed += 1;
        }
    }
    removed
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stale_temporaries_of_dead_processes_go_and_everything_else_stays() {
        let dir = tempfile::tempdir().unwrap();
        let mut child = std::process::Command::new("true").spawn().unwrap();
        let dead = child.id();
        child.wait().unwrap();
        let own = std::process::id();
        let stale = format!(".plain.h5.tmp-{dead}-0");
        let keep = [
            format!(".plain.h5.tmp-{own}-3"),
            format!(".plain.h5.tmp-{dead}-0x"),
            format!("plain.h5.tmp-{dead}-0"),
            "plain.h5".to_string(),
        ];
        for name in keep.iter().chain([&stale]) {
            std::fs::write(dir.path().join(name), "x").unwrap();
        }
        std::fs::create_dir(dir.path().join(format!(".d.tmp-{dead}-1"))).unwrap();
        assert_eq!(remove_stale_temporaries(dir.path()), 1);
        assert!(!dir.path().join(&stale).exists());
        for name in &keep {
            assert!(dir.path().join(name).exists(), "{name} must stay");
        }
        assert!(dir.path().join(format!(".d.tmp-{dead}-1")).is_dir());
    }
}
