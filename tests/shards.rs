//! Sharded sweeps, `merge` and `plot` (issue 5, items 4 and 5), through the real binary
//! (`CARGO_BIN_EXE_bearing-tables`) in temporary directories:
//!
//! - `sweep --shard K/N` for every K, then `merge`, writes HDF5 and CSV files byte-identical
//!   to the unsharded `sweep`, for N = 1, 2, 3 and every bundled config (plus a small config
//!   with a failed point and three frequencies, also cut into more shards than it has points);
//!   in memory, the merged table equals the unsharded one field by field;
//! - `merge` refuses (exit status 2, a message naming the problem, no table written) shards of
//!   different configs, a missing shard, a duplicated shard, a shard of another tool version
//!   and a whole table given as a shard;
//! - `plot` writes a well-formed SVG with the axis labels and legend, and a PNG of the
//!   requested size, for golden tables; NaN values break the line, and points are joined in
//!   increasing x whatever the order of the axis; unknown names exit 2 naming the valid ones;
//!   a point is failed by its status (a gap), never by its value (`mcrit = inf` of a valid row
//!   is not "failed"); saturated rows get hollow markers and a legend entry; more than ten
//!   curves keep distinct colours; numbers in titles carry SI prefixes and units; long
//!   titles wrap instead of being cut.

mod support;

use std::ffi::OsStr;
use std::fs;
use std::path::{Path, PathBuf};
use support::*;

use tablegen::io::{read_hdf5_table, write_hdf5};
use tablegen::sweep::{run as run_sweep, run_shard, Shard, SHARD_ATTRIBUTE};
use tablegen::table::{Axis, Quantity, Table};

// The test groups, one file each in tests/shards/ (`#[path]`: a crate root's `mod x;` would
// look for tests/x.rs).
#[path = "shards/merge.rs"]
mod merge;
#[path = "shards/plot.rs"]
mod plot;
#[path = "shards/sharding.rs"]
mod sharding;

/// A small config: prescribed eccentricity (eps = 0 fails with "no load", so the tables
/// hold a failed point), three frequencies, 7 equilibrium points, a coarse grid.
const SMALL_CONFIG: &str = r#"# small config of tests/shards.rs
[bearing]
type = "plain"
length-to-diameter = 0.5
grooves = { count = 2, width-deg = 20.0, first-center-deg = 90.0 }

[sweep]
eccentricity = [0.6, 0.0, 0.2, 0.8, 0.4, 0.1, 0.7]
frequency-ratio = [0.5, 1.0, 2.0]

[solver]
cavitation = "reynolds"
grid = { circumferential = 24, axial = 7 }

[output]
name = "small_shards"
"#;

fn golden(name: &str) -> PathBuf {
    repo_root().join("tables/golden").join(name)
}

fn temp_dir() -> tempfile::TempDir {
    tempfile::tempdir().expect("temporary directory")
}

/// `bearing-tables sweep CONFIG -o OUT --no-progress [--shard K/N]`, expected to succeed.
fn sweep(config: &Path, out: &Path, shard: Option<(usize, usize)>) {
    let mut args = vec![
        OsStr::new("sweep").to_os_string(),
        config.as_os_str().to_os_string(),
        "-o".into(),
        out.as_os_str().to_os_string(),
        "--no-progress".into(),
    ];
    if let Some((k, n)) = shard {
        args.push("--shard".into());
        args.push(format!("{k}/{n}").into());
    }
    run(args).expect_code(0);
}

/// `bearing-tables merge SHARDS... -o OUT`.
fn merge(shards: &[PathBuf], out: &Path) -> Run {
    let mut args = vec![OsStr::new("merge").to_os_string()];
    args.extend(shards.iter().map(|p| p.as_os_str().to_os_string()));
    args.push("-o".into());
    args.push(out.as_os_str().to_os_string());
    run(args)
}

fn shard_file(dir: &Path, name: &str, k: usize, n: usize) -> PathBuf {
    dir.join(format!("{name}.shard-{k}-of-{n}.h5"))
}

/// Output name of a config file (`[output] name`).
fn config_name(config: &Path) -> String {
    let text = fs::read_to_string(config).expect("config");
    tablegen::parse(&text)
        .unwrap_or_else(|e| panic!("{}: {e}", config.display()))
        .name
}

#[track_caller]
fn assert_same_bytes(a: &Path, b: &Path) {
    let (x, y) = (
        fs::read(a).unwrap_or_else(|e| panic!("{}: {e}", a.display())),
        fs::read(b).unwrap_or_else(|e| panic!("{}: {e}", b.display())),
    );
    if x != y {
        let first = x.iter().zip(&y).position(|(p, q)| p != q);
        panic!(
            "{} ({} bytes) and {} ({} bytes) differ (first differing byte: {first:?})",
            a.display(),
            x.len(),
            b.display(),
            y.len()
        );
    }
}
