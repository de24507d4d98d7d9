//! Helpers shared by the command-line test binaries (tests/cli.rs, tests/shards.rs): run
//! the `bearing-tables` binary and read its outcome, and the fork guard around HDF5 files.
#![allow(dead_code)]

use std::collections::BTreeSet;
use std::ffi::OsStr;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::RwLock;

/// The binary under test.
pub const BIN: &str = env!("CARGO_BIN_EXE_bearing-tables");

/// Exit status of `bearing-tables` for bad input.
pub const EXIT_BAD_INPUT: i32 = 2;

/// Held for reading while a test spawns the binary, and for writing while a test has an
/// HDF5 file open in this process: the HDF5 library opens files without `O_CLOEXEC` and
/// locks them, so a child forked meanwhile would inherit the descriptor and keep the file
/// locked ("unable to lock file, errno = 11" in the child).
pub static FORK_GUARD: RwLock<()> = RwLock::new(());

/// The repository root.
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .expect("repository root")
}

/// Outcome of one run of the binary.
pub struct Run {
    pub code: i32,
    pub stdout: String,
    pub stderr: String,
    pub what: String,
}

impl Run {
    /// Panic with the full output unless the exit status is `code`.
    #[track_caller]
    pub fn expect_code(&self, code: i32) -> &Self {
        assert_eq!(
            self.code, code,
            "`{}` exited with {} (expected {code})\n--- stdout\n{}\n--- stderr\n{}",
            self.what, self.code, self.stdout, self.stderr
        );
        self
    }

    /// Panic unless stderr contains every one of `parts`.
    #[track_caller]
    pub fn expect_stderr(&self, parts: &[&str]) -> &Self {
        for p in parts {
            assert!(
                self.stderr.contains(p),
                "`{}`: stderr does not contain {p:?}\n--- stderr\n{}",
                self.what,
                self.stderr
            );
        }
        self
    }
}

/// Run the binary with `args` (no standard input), under the fork guard.
pub fn run<I, S>(args: I) -> Run
where
    I: IntoIterator<Item = S>,
    S: AsRef<OsStr>,
{
    let args: Vec<_> = args
        .into_iter()
        .map(|a| a.as_ref().to_os_string())
        .collect();
    let what = format!(
        "bearing-tables {}",
        args.iter()
            .map(|a| a.to_string_lossy().into_owned())
            .collect::<Vec<_>>()
            .join(" ")
    );
    let child = {
        let _no_open_hdf5_file = FORK_GUARD.read().unwrap_or_else(|e| e.into_inner());
        Command::new(BIN)
            .args(&args)
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap_or_else(|e| panic!("cannot start {BIN}: {e}"))
    };
    let out = child
        .wait_with_output()
        .unwrap_or_else(|e| panic!("{what}: {e}"));
    Run {
        code: out.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
        what,
    }
}

/// File names in `dir`, sorted.
pub fn file_names(dir: &Path) -> BTreeSet<String> {
    fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("cannot list {}: {e}", dir.display()))
        .map(|e| {
            e.expect("directory entry")
                .file_name()
                .to_string_lossy()
                .into_owned()
        })
        .collect()
}

/// Split one CSV line into fields (double-quoted fields may hold commas and `""`).
pub fn split_csv_line(line: &str) -> Vec<String> {
    let mut fields = vec![String::new()];
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                chars.next();
                fields.last_mut().unwrap().push('"');
            }
            ('"', _) => quoted = !quoted,
            (',', false) => fields.push(String::new()),
            (c, _) => fields.last_mut().unwrap().push(c),
        }
    }
    fields
}

/// A CSV field as a number (panics naming `what` otherwise).
pub fn number(field: &str, what: &str) -> f64 {
    field
        .parse()
        .unwrap_or_else(|_| panic!("{what}: {field:?} is not a number"))
}
