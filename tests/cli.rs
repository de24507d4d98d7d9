//! End-to-end tests of the `bearing-tables` binary (DESIGN.md "Command line" and
//! "Reliability", STYLE.md point 10): the exit status and the message a user sees for each
//! kind of bad input, failed points in a sweep, determinism over thread counts, the golden
//! tables and the `compare` report, the CSV header, and `--help`.
//!
//! Every test runs the real binary (`CARGO_BIN_EXE_bearing-tables`) in a temporary
//! directory. The golden tables live in `tables/golden/` and are regenerated only by
//! `scripts/regenerate-goldens.sh`.

mod support;

use std::collections::BTreeSet;
use std::ffi::OsStr;
use std::fs;
use std::path::{Path, PathBuf};
use support::*;

// The test groups, one file each in tests/cli/ (`#[path]`: a crate root's `mod x;` would
// look for tests/x.rs).
#[path = "cli/bad_input.rs"]
mod bad_input;
#[path = "cli/csv_layout.rs"]
mod csv_layout;
#[path = "cli/failures.rs"]
mod failures;
#[path = "cli/golden.rs"]
mod golden;
#[path = "cli/help.rs"]
mod help;

/// The CSV columns of a fixed-geometry journal bearing table, in DESIGN.md order
/// ("Table contents"), then `status` and the table's identity `table_id`.
/// Axis columns that bearing types add to the documented list.
const EXTRA_AXES: [&str; 7] = [
    "chamber_pressure",
    "cavitation",
    "supply_pressure",
    "gain_pressure",
    "gain_p",
    "gain_d",
    "gain_cross",
];

/// The dimensional columns that follow the documented list in a table whose `[operating]`
/// gives the physical bearing and a running speed (README, "Physical tables").
const DIMENSIONAL_COLUMNS: [&str; 14] = [
    "load_n",
    "eccentricity_m",
    "hmin_m",
    "pmax_pa",
    "friction_power_w",
    "flow_in_m3_per_s",
    "kxx_n_per_m",
    "kxy_n_per_m",
    "kyx_n_per_m",
    "kyy_n_per_m",
    "cxx_n_s_per_m",
    "cxy_n_s_per_m",
    "cyx_n_s_per_m",
    "cyy_n_s_per_m",
];

const CSV_HEADER: [&str; 22] = [
    "sommerfeld",
    "eccentricity",
    "attitude_deg",
    "hmin",
    "pmax",
    "friction",
    "flow_in",
    "flow_side",
    "freq_ratio",
    "kxx",
    "kxy",
    "kyx",
    "kyy",
    "cxx",
    "cxy",
    "cyx",
    "cyy",
    "wfr",
    "mcrit",
    "err_max",
    "status",
    "table_id",
];

/// Exit status of `bearing-tables compare` when the tables differ.
const EXIT_DIFFER: i32 = 1;

/// A small valid config (plain bearing, one Sommerfeld point, a coarse grid) that the
/// bad-input cases below break one key at a time.
const BASE_CONFIG: &str = r#"[bearing]
type = "plain"
length-to-diameter = 0.5

[sweep]
sommerfeld = [1.0]

[solver]
cavitation = "reynolds"
grid = { circumferential = 36, axial = 11 }

[output]
name = "cli_case"
"#;

/// Output name of [`BASE_CONFIG`].
const BASE_NAME: &str = "cli_case";

/// Content of the pre-existing output files that a failed run must leave untouched.
const SENTINEL: &str = "previous table, must survive a failed run\n";

/// `bearing-tables sweep CONFIG -o OUT --no-progress EXTRA...`.
fn sweep(config: &Path, out: &Path, extra: &[&str]) -> Run {
    let mut args: Vec<&OsStr> = vec![
        OsStr::new("sweep"),
        config.as_os_str(),
        OsStr::new("-o"),
        out.as_os_str(),
        OsStr::new("--no-progress"),
    ];
    args.extend(extra.iter().map(OsStr::new));
    run(args)
}

fn compare(reference: &Path, candidate: &Path) -> Run {
    run([
        OsStr::new("compare"),
        reference.as_os_str(),
        candidate.as_os_str(),
    ])
}

/// The bundled configs, `configs/*.toml`, sorted.
fn bundled_configs() -> Vec<PathBuf> {
    let dir = repo_root().join("configs");
    let mut v: Vec<PathBuf> = fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("cannot list {}: {e}", dir.display()))
        .map(|e| e.expect("directory entry").path())
        .filter(|p| p.extension() == Some(OsStr::new("toml")))
        .collect();
    v.sort();
    assert!(!v.is_empty(), "no configs in {}", dir.display());
    v
}

/// Whether a bundled config is a thrust bearing's: its table has its own columns, no
/// journal ones (its layout is pinned in tests/thrust_cli.rs).
fn is_thrust(config: &Path) -> bool {
    fs::read_to_string(config)
        .unwrap_or_default()
        .contains("type = \"thrust-pad\"")
}

/// The `.csv` file that a sweep wrote into the otherwise empty `dir`, and its stem.
fn written_table(dir: &Path) -> (String, PathBuf) {
    let names = file_names(dir);
    let csv: Vec<&String> = names.iter().filter(|n| n.ends_with(".csv")).collect();
    assert_eq!(
        csv.len(),
        1,
        "expected one CSV table in {}: {names:?}",
        dir.display()
    );
    let stem = csv[0].trim_end_matches(".csv").to_string();
    let want: BTreeSet<String> = [format!("{stem}.csv"), format!("{stem}.h5")].into();
    assert_eq!(names, want, "files written into {}", dir.display());
    (stem, dir.join(csv[0]))
}

/// A CSV table as header and rows of fields, checking the layout that
/// `pandas.read_csv(path)` needs with no arguments: `\n` line ends, one header line, every
/// row as wide as the header, a final newline, no blank lines.
fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text =
        fs::read_to_string(path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    assert!(!text.contains('\r'), "{}: CR in the file", path.display());
    assert!(text.ends_with('\n'), "{}: no final newline", path.display());
    let mut lines = text.lines();
    let header = split_csv_line(lines.next().expect("header line"));
    let rows: Vec<Vec<String>> = lines.map(split_csv_line).collect();
    for (i, r) in rows.iter().enumerate() {
        assert_eq!(
            r.len(),
            header.len(),
            "{}: data row {i} has {} fields, the header {}",
            path.display(),
            r.len(),
            header.len()
        );
    }
    (header, rows)
}

fn column(header: &[String], name: &str) -> usize {
    header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name} in {header:?}"))
}
