//! Reading tables back (issue 5): `tablegen::interp` on the golden tables (values at the
//! nodes exactly, continuity and no overshoot between them, errors outside the axes, NaN
//! kept to the cells that touch a failed point), the Rust HDF5 reader against the CSV
//! files for every dataset of every golden table, and the `interp`, `info` and
//! `export ross` commands end to end (the ROSS file read back with a TOML parser and its
//! numbers checked against `interp` and by hand).
//!
//! The golden tables (`tables/golden/`) are read, never written.

use std::ffi::OsStr;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::RwLock;

use tablegen::interp::{GridTable, InterpError, Method, Options};
use tablegen::io::{read_csv, read_hdf5_table};
use tablegen::ross::{to_ross_frame, RossBearing};
use tablegen::Table;

const BIN: &str = env!("CARGO_BIN_EXE_bearing-tables");

/// Held for reading while a test spawns the binary and for writing while this process
/// has an HDF5 file open: HDF5 opens files without `O_CLOEXEC` and locks them, so a child
/// forked meanwhile would inherit the descriptor and keep the file locked (as in
/// `tests/cli.rs`).
static FORK_GUARD: RwLock<()> = RwLock::new(());

/// Continuity: the relative step from a node, as a fraction of the neighbouring cell.
const EPS: f64 = 1e-9;
/// Continuity: how far the value a step `EPS` away may be from the node value, relative
/// to max(1, |node value|, |neighbouring node value|). The coefficients' slopes are O(10) per unit of ln S or of
/// freq_ratio, so a step of 1e-9 of a cell moves them by far less.
const CONTINUITY_TOL: f64 = 1e-6;

/// The physical bearing of the export tests (DESIGN.md units): D, L, C, mu, W.
const BEARING: [(&str, &str); 5] = [
    ("--diameter-m", "0.1"),
    ("--length-m", "0.05"),
    ("--clearance-m", "1e-4"),
    ("--viscosity-pa-s", "0.03"),
    ("--load-n", "2000"),
];
/// W / C of [`BEARING`] (N/m per unit of dimensionless stiffness).
const W_OVER_C: f64 = 2000.0 / 1e-4;

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .expect("repository root")
}

fn golden(name: &str) -> PathBuf {
    repo_root().join("tables/golden").join(name)
}

/// The golden table stems (`tables/golden/*.h5`), sorted.
fn golden_stems() -> Vec<String> {
    let dir = repo_root().join("tables/golden");
    let mut v: Vec<String> = fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("cannot list {}: {e}", dir.display()))
        .map(|e| e.expect("directory entry").path())
        .filter(|p| p.extension() == Some(OsStr::new("h5")))
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    v.sort();
    assert!(
        v.len() >= 3,
        "expected the golden tables in {}",
        dir.display()
    );
    v
}

fn open(path: &Path) -> GridTable {
    let _no_fork = FORK_GUARD.write().unwrap_or_else(|e| e.into_inner());
    GridTable::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn raw_hdf5(path: &Path) -> Table {
    let _no_fork = FORK_GUARD.write().unwrap_or_else(|e| e.into_inner());
    read_hdf5_table(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Equal bits, or both NaN.
fn same(a: f64, b: f64) -> bool {
    a == b || (a.is_nan() && b.is_nan())
}

struct Run {
    code: i32,
    stdout: String,
    stderr: String,
    what: String,
}

impl Run {
    fn expect_code(&self, code: i32) -> &Self {
        assert_eq!(
            self.code, code,
            "`{}` exited with {} (expected {code})\n--- stdout\n{}\n--- stderr\n{}",
            self.what, self.code, self.stdout, self.stderr
        );
        self
    }
}

fn run<S: AsRef<OsStr>>(args: &[S]) -> Run {
    let what = format!(
        "bearing-tables {}",
        args.iter()
            .map(|a| a.as_ref().to_string_lossy().into_owned())
            .collect::<Vec<_>>()
            .join(" ")
    );
    let child = {
        let _no_open_hdf5_file = FORK_GUARD.read().unwrap_or_else(|e| e.into_inner());
        Command::new(BIN)
            .args(args)
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap_or_else(|e| panic!("cannot start {BIN}: {e}"))
    };
    let out = child.wait_with_output().expect("wait for bearing-tables");
    Run {
        code: out.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
        what,
    }
}

/// Every multi-index of `shape`, row-major.
fn nodes(shape: &[usize]) -> Vec<Vec<usize>> {
    let mut out = vec![vec![]];
    for &n in shape {
        out = out
            .into_iter()
            .flat_map(|idx| {
                (0..n).map(move |k| {
                    let mut v = idx.clone();
                    v.push(k);
                    v
                })
            })
            .collect();
    }
    out
}

fn flat(shape: &[usize], idx: &[usize]) -> usize {
    idx.iter().zip(shape).fold(0, |f, (&k, &n)| f * n + k)
}

fn linear() -> Options {
    Options::default()
}

fn cubic() -> Options {
    Options {
        method: Method::MonotoneCubic,
        ..Options::default()
    }
}

/// Both files of every golden table, as grids.
fn golden_grids() -> Vec<(String, GridTable)> {
    let mut v = Vec::new();
    for stem in golden_stems() {
        for ext in ["h5", "csv"] {
            let name = format!("{stem}.{ext}");
            v.push((name.clone(), open(&golden(&name))));
        }
    }
    v
}

/// The number after `"name": {"value": ` in the JSON section that starts at `section`.
fn json_value(json: &str, section: &str, name: &str) -> f64 {
    let start = json
        .find(&format!("\"{section}\": {{"))
        .unwrap_or_else(|| panic!("no {section} in {json}"));
    let body = &json[start..];
    let key = format!("\"{name}\": {{\"value\": ");
    let at = body
        .find(&key)
        .unwrap_or_else(|| panic!("no {name} in {section}: {json}"))
        + key.len();
    let text: String = body[at..]
        .chars()
        .take_while(|c| !matches!(c, ',' | '}'))
        .collect();
    if text == "null" {
        return f64::NAN;
    }
    text.parse()
        .unwrap_or_else(|_| panic!("{name}: {text:?} is not a number"))
}

/// The value column of `name` in `interp`'s text output.
fn text_value(stdout: &str, name: &str) -> f64 {
    let line = stdout
        .lines()
        .find(|l| l.split_whitespace().next() == Some(name))
        .unwrap_or_else(|| panic!("no line for {name}:\n{stdout}"));
    line.split_whitespace().nth(1).unwrap().parse().unwrap()
}

// The test groups (a crate root resolves `mod x;` beside itself, hence the paths).
#[path = "reading/cli.rs"]
mod cli;
#[path = "reading/export.rs"]
mod export;
#[path = "reading/hdf5.rs"]
mod hdf5;
#[path = "reading/library.rs"]
mod library;
#[path = "reading/speed_load.rs"]
mod speed_load;
