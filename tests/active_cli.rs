//! End-to-end tests of the `[active]` config section (active lubrication of tilting-pad
//! bearings) through the `bearing-tables` binary, in the style of tests/cli.rs:
//!
//! * bad variants of the bundled example `configs/active_tpjb_4pad_lbp.toml` (one change
//!   each) are refused with exit 2, a message naming the offending key (and the rule), and
//!   no output file;
//! * the example itself sweeps, every row is `ok` or `saturated`, `saturated` is exactly the
//!   rows whose requested complex gain leaves the valve's linear range (thesis eq. 4.1.1),
//!   the coefficients are affine in the proportional gain inside that range (region I) and
//!   saturated rows hold the gain at the limit;
//! * `info` lists the active axes of the HDF5 table and `interp` reads it at an interior
//!   point.
//!
//! Every test runs the real binary (`CARGO_BIN_EXE_bearing-tables`) in a temporary
//! directory. At the end: frequency ratio 0 is evaluated (the w -> 0 limit), and an orifice
//! whose edge reaches past its pad is refused.

mod support;

use std::collections::{BTreeMap, BTreeSet};
use std::ffi::OsStr;
use std::fs;
use std::path::{Path, PathBuf};
use support::*;

// The test groups, one file each in tests/active_cli/ (`#[path]`: a crate root's `mod x;` would
// look for tests/x.rs).
#[path = "active_cli/bad_cases.rs"]
mod bad_cases;
#[path = "active_cli/bad_input.rs"]
mod bad_input;
#[path = "active_cli/example_table.rs"]
mod example_table;
#[path = "active_cli/info_interp.rs"]
mod info_interp;
#[path = "active_cli/lobes_and_gain_sets.rs"]
mod lobes_and_gain_sets;

/// The bundled example with an `[active]` section.
const ACTIVE_EXAMPLE: &str = "configs/active_tpjb_4pad_lbp.toml";

/// The bundled passive tilting-pad config (same bearing, no `[active]`, no `[operating]`).
const TILTING_EXAMPLE: &str = "configs/tpjb_4pad_lbp.toml";

/// Thesis eq. (4.1.1): control-voltage limit U_max (V) and vibration amplitude as a fraction
/// of the clearance. The example config gives no `active.linear-range`, so these defaults
/// apply (checked in [`ExampleConfig::read`]). Written out here, not taken from the `servo`
/// crate, so that the test does not share the product's constants.
const MAX_VOLTAGE_V: f64 = 0.25;
const AMPLITUDE_FRACTION: f64 = 0.3;

/// Relative margin around the linear range's boundary within which a row may be either.
const BOUNDARY_RTOL: f64 = 1e-9;

/// Tolerance of the affine-in-gain checks, relative to the size of the values compared.
const AFFINE_RTOL: f64 = 1e-9;

/// Coefficients checked for affinity in the gains. The cross-coupled ones (kxy, kyx, cxy,
/// cyx) are zero up to some 1e-7 for this symmetric load-between-pads bearing, so their
/// rounding error relative to their own size is far larger and they are left out.
const DIAGONAL: [&str; 4] = ["kxx", "kyy", "cxx", "cyy"];

// ---------------------------------------------------------------------------------------
// Running the binary and reading what it wrote (as tests/cli.rs).
// ---------------------------------------------------------------------------------------

/// `bearing-tables sweep CONFIG -o OUT --no-progress`.
fn sweep(config: &Path, out: &Path) -> Run {
    run([
        OsStr::new("sweep"),
        config.as_os_str(),
        OsStr::new("-o"),
        out.as_os_str(),
        OsStr::new("--no-progress"),
    ])
}

/// Text of a bundled config, by path from the repository root.
fn bundled(path: &str) -> String {
    let p = repo_root().join(path);
    fs::read_to_string(&p).unwrap_or_else(|e| panic!("cannot read {}: {e}", p.display()))
}

/// The `.csv` and `.h5` files that a sweep wrote into the otherwise empty `dir`.
fn written_table(dir: &Path) -> (PathBuf, PathBuf) {
    let names = file_names(dir);
    let csv: Vec<&String> = names.iter().filter(|n| n.ends_with(".csv")).collect();
    assert_eq!(
        csv.len(),
        1,
        "expected one CSV in {}: {names:?}",
        dir.display()
    );
    let stem = csv[0].trim_end_matches(".csv");
    let want: BTreeSet<String> = [format!("{stem}.csv"), format!("{stem}.h5")].into();
    assert_eq!(names, want, "files written into {}", dir.display());
    (
        dir.join(format!("{stem}.csv")),
        dir.join(format!("{stem}.h5")),
    )
}

/// A CSV table: the header and the rows, every row as wide as the header.
struct Csv {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl Csv {
    fn read(path: &Path) -> Csv {
        let text = fs::read_to_string(path)
            .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
        let mut lines = text.lines();
        let header = split_csv_line(lines.next().expect("header line"));
        let rows: Vec<Vec<String>> = lines.map(split_csv_line).collect();
        for (i, r) in rows.iter().enumerate() {
            assert_eq!(r.len(), header.len(), "{}: row {i} width", path.display());
        }
        Csv { header, rows }
    }

    fn column(&self, name: &str) -> usize {
        self.header
            .iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("no column {name} in {:?}", self.header))
    }

    /// Numeric value of column `name` in row `i`.
    fn value(&self, i: usize, name: &str) -> f64 {
        number(&self.rows[i][self.column(name)], &format!("row {i} {name}"))
    }

    fn status(&self, i: usize) -> &str {
        &self.rows[i][self.column("status")]
    }
}

/// Bits of an f64, to key rows by their axis values (which the CSV prints exactly).
fn bits(xs: &[f64]) -> Vec<u64> {
    xs.iter().map(|x| x.to_bits()).collect()
}

// ---------------------------------------------------------------------------------------
// The numbers of the example config that the checks need, read from its text.
// ---------------------------------------------------------------------------------------

/// The right-hand side of the first line `key = ...` of a config text, comment removed.
fn config_rhs<'a>(text: &'a str, key: &str) -> &'a str {
    text.lines()
        .find_map(|l| {
            let (k, v) = l.split_once('=')?;
            (k.trim() == key).then(|| v.split('#').next().unwrap().trim())
        })
        .unwrap_or_else(|| panic!("no line `{key} = ...` in the config"))
}

/// A number `key = 1.5` of a config text.
fn config_number(text: &str, key: &str) -> f64 {
    number(config_rhs(text, key), key)
}

/// A one-line list `key = [1.0, 2.0]` of a config text.
fn config_list(text: &str, key: &str) -> Vec<f64> {
    let rhs = config_rhs(text, key);
    let inner = rhs
        .strip_prefix('[')
        .and_then(|r| r.strip_suffix(']'))
        .unwrap_or_else(|| panic!("{key}: {rhs:?} is not a one-line list"));
    inner.split(',').map(|x| number(x.trim(), key)).collect()
}

/// What the checks of the example's table need from its config.
struct ExampleConfig {
    /// Running speed, rad/s.
    speed_rad_s: f64,
    /// Largest |G(j w)| of the linear range, `U_max / (0.3 C)`, V/m.
    max_gain_v_per_m: f64,
    /// The table's axes in CSV column names, with the config's values.
    axes: Vec<(&'static str, Vec<f64>)>,
}

impl ExampleConfig {
    fn read(text: &str) -> ExampleConfig {
        // The defaults assumed below: the thesis's linear range, every valve at gain scale 1.
        assert!(
            !text.contains("linear-range") && !text.contains("gain-scale"),
            "the example now sets linear-range or gain-scale: update this test"
        );
        let speed_rad_s = config_number(text, "speed-rpm") * std::f64::consts::PI / 30.0;
        let clearance_m = config_number(text, "clearance-m");
        let axes = vec![
            ("sommerfeld", config_list(text, "sommerfeld")),
            ("supply_pressure", config_list(text, "supply-pressure-pa")),
            ("gain_p", config_list(text, "gain-p")),
            ("gain_d", config_list(text, "gain-d")),
            ("freq_ratio", config_list(text, "frequency-ratio")),
        ];
        ExampleConfig {
            speed_rad_s,
            max_gain_v_per_m: MAX_VOLTAGE_V / (AMPLITUDE_FRACTION * clearance_m),
            axes,
        }
    }

    /// |G(j w)| = sqrt(G_P^2 + (w G_D)^2) requested at frequency ratio `freq_ratio`, V/m.
    fn requested_gain(&self, gain_p: f64, gain_d: f64, freq_ratio: f64) -> f64 {
        gain_p.hypot(freq_ratio * self.speed_rad_s * gain_d)
    }
}

/// Sweep the example into `dir/out`: exit 0, no failed point; its config and CSV table.
fn sweep_example(dir: &Path) -> (ExampleConfig, Csv, PathBuf) {
    let text = bundled(ACTIVE_EXAMPLE);
    let out = dir.join("out");
    let r = sweep(&repo_root().join(ACTIVE_EXAMPLE), &out);
    r.expect_code(0);
    assert!(r.stdout.contains(", 0 failed"), "stdout:\n{}", r.stdout);
    let (csv, h5) = written_table(&out);
    (ExampleConfig::read(&text), Csv::read(&csv), h5)
}
