//! Integrity of the written tables under bad input, huge input and interruption (issue
//! 10), through the real binary (`CARGO_BIN_EXE_bearing-tables`) in temporary directories:
//!
//! - a table's HDF5 and CSV files are written as one unit: when one of them cannot be
//!   written (its name is an existing directory) `sweep` and `merge` exit 2 and the other
//!   file is left as it was, with no temporary left;
//! - every table carries a `table_id`: an edited CSV or HDF5 file is refused, `info`
//!   prints the id and says whether the file beside it holds the same table, and a CSV
//!   file without the column still reads;
//! - a crafted HDF5 file that declares a huge table is refused by `info` and `compare`
//!   before anything is allocated, naming `--max-memory`;
//! - SIGINT and SIGTERM during the writing of a large table exit 130 and 143 and leave no
//!   temporary; a stale temporary of a dead process is removed by the next sweep, one of
//!   a live process is kept.

mod support;

use std::fs;
use std::path::{Path, PathBuf};
use support::*;

#[path = "integrity/crafted.rs"]
mod crafted;
#[path = "integrity/identity.rs"]
mod identity;
#[path = "integrity/pair.rs"]
mod pair;
#[path = "integrity/signals.rs"]
mod signals;

/// A small valid config: one Sommerfeld point, two frequencies, a coarse grid.
const SMALL_CONFIG: &str = r#"[bearing]
type = "plain"
length-to-diameter = 0.5

[sweep]
sommerfeld = [1.0, 0.5]
frequency-ratio = [0.5, 1.0]

[solver]
cavitation = "reynolds"
grid = { circumferential = 36, axial = 11 }

[output]
name = "small"
"#;

/// Write `text` as `dir/name` and return the path.
fn write_file(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    fs::write(&p, text).unwrap_or_else(|e| panic!("cannot write {}: {e}", p.display()));
    p
}

/// `bearing-tables sweep CONFIG -o OUT --no-progress EXTRA...`.
fn sweep(config: &Path, out: &Path, extra: &[&str]) -> Run {
    let mut args: Vec<&std::ffi::OsStr> = vec![
        "sweep".as_ref(),
        config.as_os_str(),
        "-o".as_ref(),
        out.as_os_str(),
        "--no-progress".as_ref(),
    ];
    args.extend(extra.iter().map(std::ffi::OsStr::new));
    run(args)
}

/// The temporaries (`.<name>.tmp-<pid>-<n>`) in `dir`.
fn temporaries(dir: &Path) -> Vec<String> {
    file_names(dir)
        .into_iter()
        .filter(|n| tablegen::io::parse_temp_name(n).is_some())
        .collect()
}
