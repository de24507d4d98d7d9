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
/// to max(1, |node value|). The coefficients' slopes are O(10) per unit of ln S or of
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

// ---------------------------------------------------------------------------------------
// Library: nodes, continuity, range errors.
// ---------------------------------------------------------------------------------------

#[test]
fn interpolation_returns_every_node_value_of_every_golden_table_exactly() {
    for stem in golden_stems() {
        let path = golden(&format!("{stem}.h5"));
        // The file as stored (axes possibly unsorted) is the reference.
        let raw = raw_hdf5(&path);
        let grid = open(&path);
        let shape = raw.shape();
        let mut checked = 0;
        for idx in nodes(&shape) {
            let point: Vec<(&str, f64)> = raw
                .axes
                .iter()
                .zip(&idx)
                .map(|(a, &k)| (a.name.as_str(), a.values[k]))
                .collect();
            let f = flat(&shape, &idx);
            for q in &raw.quantities {
                for opts in [linear(), cubic()] {
                    let got = grid.interpolate(&q.name, &point, &opts).unwrap();
                    assert!(
                        same(got, q.values[f]),
                        "{stem}: {} at {point:?} ({:?}): got {got}, table {}",
                        q.name,
                        opts.method,
                        q.values[f]
                    );
                    checked += 1;
                }
            }
        }
        assert_eq!(checked, 2 * raw.len() * raw.quantities.len());
    }
}

#[test]
fn interpolation_is_continuous_at_the_nodes_and_stays_between_them() {
    for (name, grid) in golden_grids() {
        let shape: Vec<usize> = grid.axes().iter().map(|a| a.values.len()).collect();
        for idx in nodes(&shape) {
            let node: Vec<f64> = grid
                .axes()
                .iter()
                .zip(&idx)
                .map(|(a, &k)| a.values[k])
                .collect();
            for (d, axis) in grid.axes().iter().enumerate() {
                let n = axis.values.len();
                let k = idx[d];
                // Steps towards each neighbour, and the midpoint of that cell.
                for nb in [k.checked_sub(1), (k + 1 < n).then_some(k + 1)]
                    .into_iter()
                    .flatten()
                {
                    let (x, y) = (axis.values[k], axis.values[nb]);
                    let near = x + EPS * (y - x);
                    let mid = 0.5 * (x + y);
                    let at = |c: f64| -> Vec<(&str, f64)> {
                        grid.axes()
                            .iter()
                            .enumerate()
                            .map(|(e, a)| (a.name.as_str(), if e == d { c } else { node[e] }))
                            .collect()
                    };
                    for q in grid.quantities() {
                        for opts in [linear(), cubic()] {
                            let v0 = grid.interpolate(&q.name, &at(x), &opts).unwrap();
                            let v1 = grid.interpolate(&q.name, &at(y), &opts).unwrap();
                            if !(v0.is_finite() && v1.is_finite()) {
                                continue;
                            }
                            let ve = grid.interpolate(&q.name, &at(near), &opts).unwrap();
                            assert!(
                                (ve - v0).abs() <= CONTINUITY_TOL * v0.abs().max(1.0),
                                "{name}: {} ({:?}) jumps at {}={x}: {v0} there, {ve} at {near}",
                                q.name,
                                opts.method,
                                axis.name
                            );
                            // Linear and monotone cubic stay within the cell's end values.
                            let vm = grid.interpolate(&q.name, &at(mid), &opts).unwrap();
                            let (lo, hi) = (v0.min(v1), v0.max(v1));
                            let slack = 1e-12 * hi.abs().max(lo.abs()).max(1.0);
                            assert!(
                                vm >= lo - slack && vm <= hi + slack,
                                "{name}: {} ({:?}) overshoots at {}={mid}: {vm} outside [{lo}, {hi}]",
                                q.name,
                                opts.method,
                                axis.name
                            );
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn a_sommerfeld_axis_is_interpolated_linearly_in_ln_s() {
    // Lund & Thomsen: S = 0.917 and 1.656 are neighbouring nodes (stored descending).
    let grid = open(&golden("lund_thomsen_ld05.h5"));
    let s = (0.917f64 * 1.656f64).sqrt(); // halfway in ln S
    let at = |s: f64| {
        grid.interpolate("kxx", &[("sommerfeld", s)], &linear())
            .unwrap()
    };
    let want = 0.5 * (at(0.917) + at(1.656));
    assert!((at(s) - want).abs() <= 1e-12 * want, "{} vs {want}", at(s));
    assert_eq!(grid.axes()[0].values.first(), Some(&0.042));
    assert_eq!(grid.axes()[0].values.last(), Some(&6.43));
    assert!(grid.axis_was_reordered(0));
}

#[test]
fn interpolation_errors_outside_the_axes_name_the_axis_and_its_range() {
    let grid = open(&golden("three_lobe_ld05.h5"));
    let cases: [(f64, f64, &str); 4] = [
        (
            0.05,
            1.0,
            "sommerfeld = 0.05 is outside the table's range of sommerfeld, [0.1, 2]",
        ),
        (
            2.5,
            1.0,
            "sommerfeld = 2.5 is outside the table's range of sommerfeld, [0.1, 2]",
        ),
        (
            1.0,
            0.25,
            "freq_ratio = 0.25 is outside the table's range of freq_ratio, [0.5, 2]",
        ),
        (
            1.0,
            3.0,
            "freq_ratio = 3 is outside the table's range of freq_ratio, [0.5, 2]",
        ),
    ];
    for (s, r, message) in cases {
        let point = [("sommerfeld", s), ("freq_ratio", r)];
        for opts in [linear(), cubic()] {
            let e = grid.interpolate("kxx", &point, &opts).unwrap_err();
            assert!(matches!(e, InterpError::OutsideAxis { .. }), "{e:?}");
            assert!(e.to_string().contains(message), "{e}");
            let allowed = Options {
                allow_extrapolation: true,
                ..opts
            };
            assert!(grid
                .interpolate("kxx", &point, &allowed)
                .unwrap()
                .is_finite());
        }
    }
    // Linear extrapolation continues the end cell's line (in ln S).
    let allowed = Options {
        allow_extrapolation: true,
        ..linear()
    };
    let k = |s: f64| {
        grid.interpolate("kxx", &[("sommerfeld", s), ("freq_ratio", 1.0)], &allowed)
            .unwrap()
    };
    let (x0, x1, x) = (1f64.ln(), 2f64.ln(), 4f64.ln());
    let want = k(1.0) + (x - x0) / (x1 - x0) * (k(2.0) - k(1.0));
    assert!((k(4.0) - want).abs() <= 1e-12 * want.abs());

    // A missing coordinate, an unknown axis, a quantity that is not an axis.
    let e = grid
        .interpolate("kxx", &[("sommerfeld", 1.0)], &linear())
        .unwrap_err();
    assert!(
        e.to_string()
            .contains("no coordinate for axis \"freq_ratio\", which runs from 0.5 to 2"),
        "{e}"
    );
    let e = grid
        .interpolate(
            "kxx",
            &[("sommerfeld", 1.0), ("freq_ratio", 1.0), ("gain_p", 1.0)],
            &linear(),
        )
        .unwrap_err();
    assert!(e.to_string().contains("\"gain_p\" is not an axis"), "{e}");
    let e = grid
        .interpolate(
            "nope",
            &[("sommerfeld", 1.0), ("freq_ratio", 1.0)],
            &linear(),
        )
        .unwrap_err();
    assert!(e.to_string().contains("\"nope\" is not a quantity"), "{e}");

    // An axis of one value needs no coordinate, and one given must be its value.
    let lund = open(&golden("lund_thomsen_ld05.h5"));
    assert!(lund
        .interpolate("kxx", &[("sommerfeld", 1.0)], &linear())
        .is_ok());
    assert!(lund
        .interpolate(
            "kxx",
            &[("sommerfeld", 1.0), ("freq_ratio", 1.0)],
            &linear()
        )
        .is_ok());
    let e = lund
        .interpolate(
            "kxx",
            &[("sommerfeld", 1.0), ("freq_ratio", 2.0)],
            &linear(),
        )
        .unwrap_err();
    assert!(
        e.to_string().contains("the single value freq_ratio = 1"),
        "{e}"
    );
}

#[test]
fn an_eccentricity_table_reads_over_its_sommerfeld_numbers() {
    let h5 = open(&golden("plain_ld1.h5"));
    assert!(h5.axis("eccentricity").is_some());
    let over_s = h5.over_sommerfeld().unwrap();
    let s_nodes = over_s.axis("sommerfeld").unwrap().values.clone();
    // At each node: the eccentricity and coefficients of that table point.
    for (k, &eps) in h5.axis("eccentricity").unwrap().values.iter().enumerate() {
        let s = h5
            .interpolate("sommerfeld", &[("eccentricity", eps)], &linear())
            .unwrap();
        assert!(s_nodes.contains(&s));
        for q in ["eccentricity", "kxx", "cyy"] {
            let a = over_s
                .interpolate(q, &[("sommerfeld", s)], &linear())
                .unwrap();
            let b = if q == "eccentricity" {
                eps
            } else {
                h5.interpolate(q, &[("eccentricity", eps)], &linear())
                    .unwrap()
            };
            assert!(same(a, b), "node {k}: {q} {a} vs {b}");
        }
    }
    // The CSV of the same table does not say its axis: read over S (sommerfeld first), it
    // is the same grid as the HDF5 table read over S.
    let csv = open(&golden("plain_ld1.csv"));
    assert_eq!(csv.axis("sommerfeld").unwrap().values, s_nodes);
    for q in over_s.quantities() {
        let a = &csv.quantity(&q.name).unwrap().values;
        assert!(
            a.iter().zip(&q.values).all(|(x, y)| same(*x, *y)),
            "{}",
            q.name
        );
    }
}

// ---------------------------------------------------------------------------------------
// The Rust HDF5 reader against the CSV files.
// ---------------------------------------------------------------------------------------

#[test]
fn the_hdf5_reader_sees_the_csv_values_for_every_dataset_of_every_golden_table() {
    for stem in golden_stems() {
        let h5 = raw_hdf5(&golden(&format!("{stem}.h5")));
        let csv = read_csv(&golden(&format!("{stem}.csv"))).unwrap();
        assert_eq!(csv.len(), h5.len(), "{stem}: rows");
        let header: Vec<&str> = csv.columns.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(
            header, h5.csv_columns,
            "{stem}: CSV header vs csv_columns attribute"
        );
        // Every dataset that the CSV has (axes and the headline quantities; tilting-pad
        // tables keep their full matrices and pad motions in the HDF5 file only), and
        // every axis among them.
        for name in &h5.csv_columns {
            let col = csv.column(name).unwrap();
            for (row, &c) in col.iter().enumerate() {
                let v = h5
                    .value(name, row)
                    .unwrap_or_else(|| panic!("{stem}: CSV column {name} is no HDF5 dataset"));
                assert!(same(v, c), "{stem}: {name} row {row}: HDF5 {v} CSV {c}");
            }
        }
        for a in &h5.axes {
            assert!(
                h5.csv_columns.contains(&a.name),
                "{stem}: axis {} not in the CSV",
                a.name
            );
        }
        assert_eq!(h5.status, csv.status, "{stem}: status");
        // And the two files interpolate alike at every cell centre (same grid, same sort).
        let g5 = open(&golden(&format!("{stem}.h5")));
        let g5 = g5.over_sommerfeld().unwrap();
        let gc = open(&golden(&format!("{stem}.csv")));
        let shape: Vec<usize> = g5
            .axes()
            .iter()
            .map(|a| a.values.len().max(2) - 1)
            .collect();
        for idx in nodes(&shape) {
            let point: Vec<(&str, f64)> = g5
                .axes()
                .iter()
                .zip(&idx)
                .map(|(a, &k)| {
                    let v = &a.values;
                    let c = if v.len() == 1 {
                        v[0]
                    } else {
                        (v[k] * v[k + 1]).sqrt()
                    };
                    (a.name.as_str(), c)
                })
                .collect();
            for q in gc.quantities() {
                let a = g5.interpolate(&q.name, &point, &cubic()).unwrap();
                let b = gc.interpolate(&q.name, &point, &cubic()).unwrap();
                assert!(
                    same(a, b),
                    "{stem}: {} at {point:?}: HDF5 {a} CSV {b}",
                    q.name
                );
            }
        }
    }
}

// ---------------------------------------------------------------------------------------
// Command line.
// ---------------------------------------------------------------------------------------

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

#[test]
fn cli_interp_prints_the_node_values_at_a_node() {
    let path = golden("lund_thomsen_ld05.h5");
    let raw = raw_hdf5(&path);
    let row = raw.axes[0].values.iter().position(|&s| s == 0.917).unwrap();
    let p = path.to_str().unwrap();
    let text = run(&["interp", p, "--at", "sommerfeld=0.917"]);
    text.expect_code(0);
    assert!(text.stdout.contains("(a table point)"), "{}", text.stdout);
    let json = run(&["interp", p, "--at", "sommerfeld=0.917", "--format", "json"]);
    json.expect_code(0);
    for q in &raw.quantities {
        let want = q.values[row];
        // Text: 7 significant digits.
        let t = text_value(&text.stdout, &q.name);
        assert!(
            same(t, want) || (t - want).abs() <= 5e-7 * want.abs(),
            "{}: text {t} table {want}",
            q.name
        );
        // JSON: the exact number (NaN and inf as null).
        let j = json_value(&json.stdout, "dimensionless", &q.name);
        assert!(
            same(j, want) || (!want.is_finite() && j.is_nan()),
            "{}: json {j} table {want}",
            q.name
        );
    }
    // Chosen quantities only, from the CSV file, with monotone cubic interpolation.
    let csv = golden("lund_thomsen_ld05.csv");
    let r = run(&[
        "interp",
        csv.to_str().unwrap(),
        "--at",
        "sommerfeld=0.917",
        "-q",
        "kxx,cyy",
        "--cubic",
    ]);
    r.expect_code(0);
    assert_eq!(
        text_value(&r.stdout, "kxx"),
        text_value(&text.stdout, "kxx")
    );
    assert!(
        r.stdout.lines().all(|l| !l.starts_with("kyy")),
        "{}",
        r.stdout
    );
}

#[test]
fn cli_interp_converts_to_a_physical_bearing() {
    let p = golden("lund_thomsen_ld05.h5");
    let mut args: Vec<&str> = vec!["interp", p.to_str().unwrap(), "--format", "json"];
    for (k, v) in BEARING {
        args.extend([k, v]);
    }
    args.extend(["--speed-rpm", "3000"]);
    let r = run(&args);
    r.expect_code(0);
    // S = mu N L D (R/C)^2 / W = 0.03 * 50 * 0.05 * 0.1 * 500^2 / 2000 = 0.9375.
    let bearing = &r.stdout[r
        .stdout
        .find("\"bearing\": {")
        .expect("bearing in the JSON")..];
    let key = "\"sommerfeld\": ";
    let at = bearing.find(key).expect("sommerfeld of the bearing") + key.len();
    let s: f64 = bearing[at..]
        .split([',', '}'])
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!((s - 0.9375).abs() < 1e-12, "S = {s}");
    let grid = open(&p);
    let kxx = grid
        .interpolate("kxx", &[("sommerfeld", 0.9375)], &linear())
        .unwrap();
    assert_eq!(json_value(&r.stdout, "dimensionless", "kxx"), kxx);
    // k = K W / C; b = B W / (C Omega), Omega = 2 pi 3000 / 60.
    let k = json_value(&r.stdout, "physical", "kxx");
    assert!((k - kxx * W_OVER_C).abs() <= 1e-12 * k.abs(), "{k}");
    let cyy = json_value(&r.stdout, "dimensionless", "cyy");
    let b = json_value(&r.stdout, "physical", "cyy");
    let omega = 2.0 * std::f64::consts::PI * 50.0;
    assert!((b - cyy * W_OVER_C / omega).abs() <= 1e-12 * b.abs(), "{b}");

    // Outside the table: the speed, the Sommerfeld range and the speeds it means.
    let mut args: Vec<&str> = vec!["interp", p.to_str().unwrap()];
    for (k, v) in BEARING {
        args.extend([k, v]);
    }
    args.extend(["--speed-rpm", "30000"]);
    let r = run(&args);
    r.expect_code(2);
    assert!(
        r.stderr.contains("speed 30000 rpm gives S = 9.375")
            && r.stderr.contains("[0.042, 6.43]")
            && r.stderr.contains("--extrapolate"),
        "{}",
        r.stderr
    );
    // Half a bearing is an error that lists what is missing.
    let r = run(&["interp", p.to_str().unwrap(), "--diameter-m", "0.1"]);
    r.expect_code(2);
    assert!(r.stderr.contains("missing --length-m"), "{}", r.stderr);
    // Out of range without a bearing.
    let r = run(&["interp", p.to_str().unwrap(), "--at", "sommerfeld=0.01"]);
    r.expect_code(2);
    assert!(
        r.stderr.contains(
            "sommerfeld = 0.01 is outside the table's range of sommerfeld, [0.042, 6.43]"
        ),
        "{}",
        r.stderr
    );
}

/// A sweep with failed points: eccentricity 0 has no load ("no load" in its status).
fn failing_table(dir: &Path) -> PathBuf {
    let config = dir.join("f.toml");
    fs::write(
        &config,
        r#"[bearing]
type = "plain"
length-to-diameter = 0.5
[sweep]
eccentricity = [0.0, 0.3, 0.6]
frequency-ratio = [0.5, 1.0]
[solver]
grid = { circumferential = 36, axial = 11 }
[output]
name = "reading_failures"
"#,
    )
    .unwrap();
    let out = dir.join("out");
    run(&[
        OsStr::new("sweep"),
        config.as_os_str(),
        OsStr::new("-o"),
        out.as_os_str(),
        OsStr::new("--no-progress"),
    ])
    .expect_code(0);
    out.join("reading_failures.h5")
}

#[test]
fn cli_info_lists_axes_quantities_config_and_failed_points() {
    let p = golden("lund_thomsen_ld05.h5");
    let r = run(&["info", p.to_str().unwrap()]);
    r.expect_code(0);
    for want in [
        "sommerfeld     16 values from 0.042 to 6.43, unit 1 (stored unsorted; sorted here)",
        "freq_ratio     1 value: 1, unit 1",
        "kxy           1     stiffness kxy C / W",
        "attitude_deg  deg",
        "failed points: 0 of 16",
        "tool_version bearing-tables",
        "frame        x along the static load",
        "  | name = \"lund_thomsen_ld05\"",
        "length_to_diameter  0.5",
    ] {
        assert!(r.stdout.contains(want), "no {want:?} in\n{}", r.stdout);
    }
    let r = run(&["info", golden("three_lobe_ld05.csv").to_str().unwrap()]);
    r.expect_code(0);
    assert!(
        r.stdout.contains("metadata     none: a CSV file"),
        "{}",
        r.stdout
    );
    assert!(
        r.stdout.contains("freq_ratio     3 values from 0.5 to 2"),
        "{}",
        r.stdout
    );

    let tmp = tempfile::tempdir().unwrap();
    let failing = failing_table(tmp.path());
    let r = run(&["info", failing.to_str().unwrap()]);
    r.expect_code(0);
    assert!(r.stdout.contains("failed points: 2 of 6"), "{}", r.stdout);
    let reason = r
        .stdout
        .lines()
        .find(|l| l.trim_start().starts_with("2 x "))
        .unwrap_or_else(|| panic!("no reason line in\n{}", r.stdout));
    assert!(reason.contains("load"), "{reason}");
}

#[test]
fn a_failed_point_spoils_only_the_cells_that_touch_it() {
    let tmp = tempfile::tempdir().unwrap();
    let failing = failing_table(tmp.path());
    let grid = open(&failing);
    for opts in [linear(), cubic()] {
        for r in [0.5, 0.75, 1.0] {
            let bad = grid
                .interpolate("kxx", &[("eccentricity", 0.15), ("freq_ratio", r)], &opts)
                .unwrap();
            assert!(bad.is_nan(), "{bad}");
            let good = grid
                .interpolate("kxx", &[("eccentricity", 0.45), ("freq_ratio", r)], &opts)
                .unwrap();
            assert!(good.is_finite(), "{opts:?}: {good}");
        }
    }
    let r = run(&[
        "interp",
        failing.to_str().unwrap(),
        "--at",
        "eccentricity=0.15",
        "--at",
        "freq_ratio=1",
    ]);
    r.expect_code(0);
    assert!(
        r.stdout.contains("touches failed table points"),
        "{}",
        r.stdout
    );
}

// ---------------------------------------------------------------------------------------
// export ross
// ---------------------------------------------------------------------------------------

fn export(table: &Path, out: &Path, extra: &[&str]) -> Run {
    let mut args: Vec<&str> = vec!["export", "ross", table.to_str().unwrap()];
    for (k, v) in BEARING {
        args.extend([k, v]);
    }
    args.extend(extra);
    args.extend(["-o", out.to_str().unwrap()]);
    run(&args)
}

/// `interp` of `table` at `rpm` for [`BEARING`], as JSON.
fn interp_json(table: &Path, rpm: &str) -> String {
    let mut args: Vec<&str> = vec!["interp", table.to_str().unwrap(), "--format", "json"];
    for (k, v) in BEARING {
        args.extend([k, v]);
    }
    args.extend(["--speed-rpm", rpm]);
    let r = run(&args);
    r.expect_code(0);
    r.stdout
}

#[test]
fn export_ross_writes_the_toml_that_ross_reads_over_speed() {
    let tmp = tempfile::tempdir().unwrap();
    let table = golden("lund_thomsen_ld05.h5");
    let out = tmp.path().join("brg.toml");
    export(
        &table,
        &out,
        &["--speed-rpm", "6000,1000,3000", "--tag", "lt", "--n", "3"],
    )
    .expect_code(0);
    let text = fs::read_to_string(&out).unwrap();
    let sections: Vec<&str> = text.lines().filter(|l| l.starts_with('[')).collect();
    assert_eq!(sections, ["[BearingElement_lt]"]);
    let brg = RossBearing::from_toml(&text).unwrap();
    assert_eq!((brg.tag.as_str(), brg.node), ("lt", 3));
    let omega = |rpm: f64| 2.0 * std::f64::consts::PI * rpm / 60.0;
    assert_eq!(
        brg.speed_rad_s,
        vec![omega(1000.0), omega(3000.0), omega(6000.0)]
    );
    assert!(brg.frequency_rad_s.is_none());
    // The keys of ROSS 3.1's BearingElement.save(), each coefficient a list over speed.
    for key in [
        "kxx", "kxy", "kyx", "kyy", "kzz", "cxx", "cxy", "cyx", "cyy", "czz", "mxx", "mxy", "myx",
        "myy", "mzz",
    ] {
        let line = text
            .lines()
            .find(|l| l.starts_with(&format!("{key} = [")))
            .unwrap_or_else(|| panic!("no {key} in\n{text}"));
        assert_eq!(line.matches(',').count(), 2, "{line}");
        assert!(!line.contains("[["), "{line}");
    }
    for key in [
        "n = 3",
        "tag = \"lt\"",
        "speed = [",
        "interpolation = \"pchip\"",
    ] {
        assert!(
            text.lines().any(|l| l.starts_with(key)),
            "no {key} in\n{text}"
        );
    }
    assert!(!text.contains("frequency ="), "{text}");

    // Against `interp` at 3000 rpm (the table's frame, physical units): the frame map.
    let json = interp_json(&table, "3000");
    let t = |q: &str| json_value(&json, "physical", q);
    let kt = [[t("kxx"), t("kxy")], [t("kyx"), t("kyy")]];
    let ct = [[t("cxx"), t("cxy")], [t("cyx"), t("cyy")]];
    let (kr, cr) = (to_ross_frame(kt), to_ross_frame(ct));
    let names = [["xx", "xy"], ["yx", "yy"]];
    for i in 0..2 {
        for j in 0..2 {
            let k = brg.coefficient(&format!("k{}", names[i][j])).unwrap()[1][0];
            let c = brg.coefficient(&format!("c{}", names[i][j])).unwrap()[1][0];
            assert!(
                (k - kr[i][j]).abs() <= 1e-12 * k.abs(),
                "k{}: {k} vs {}",
                names[i][j],
                kr[i][j]
            );
            assert!(
                (c - cr[i][j]).abs() <= 1e-12 * c.abs(),
                "c{}: {c} vs {}",
                names[i][j],
                cr[i][j]
            );
        }
    }
    // By hand: ROSS's horizontal kxx is the table's horizontal kyy times W / C, its kyx
    // minus the table's kxy, and its cxx the table's cyy times W / (C Omega).
    let dimensionless = |q: &str| json_value(&json, "dimensionless", q);
    let kxx = brg.coefficient("kxx").unwrap()[1][0];
    assert!((kxx - dimensionless("kyy") * 2000.0 / 1e-4).abs() <= 1e-9 * kxx.abs());
    let kyx = brg.coefficient("kyx").unwrap()[1][0];
    assert!((kyx + dimensionless("kxy") * 2000.0 / 1e-4).abs() <= 1e-9 * kyx.abs());
    let cxx = brg.coefficient("cxx").unwrap()[1][0];
    assert!((cxx - dimensionless("cyy") * 2000.0 / (1e-4 * omega(3000.0))).abs() <= 1e-9 * cxx);
    // The Lund & Thomsen bearing turning from x to y: the cross-coupling pattern of
    // forward whirl in ROSS's frame (kxy > 0 > kyx), as ROSS's own solver gives it.
    assert!(brg.coefficient("kxy").unwrap()[1][0] > 0.0 && kyx < 0.0);
}

#[test]
fn export_ross_writes_speed_by_frequency_tables() {
    let tmp = tempfile::tempdir().unwrap();
    let table = golden("three_lobe_ld05.h5");
    // One speed: the default frequencies are the table's ratios times the speed.
    let out = tmp.path().join("one.toml");
    export(&table, &out, &["--speed-rpm", "3000"]).expect_code(0);
    let brg = RossBearing::from_toml(&fs::read_to_string(&out).unwrap()).unwrap();
    let w = 2.0 * std::f64::consts::PI * 50.0;
    assert_eq!(brg.frequency_rad_s, Some(vec![0.5 * w, w, 2.0 * w]));
    assert_eq!(brg.coefficient("kxx").unwrap().len(), 1);
    assert_eq!(brg.coefficient("kxx").unwrap()[0].len(), 3);

    // Several speeds and chosen frequencies: len(speed) x len(frequency) nested lists.
    let out = tmp.path().join("grid.toml");
    let r = export(
        &table,
        &out,
        &[
            "--speed-rpm-range",
            "3000:5000:3",
            "--frequency-rad-s",
            "300,400,500,600",
        ],
    );
    r.expect_code(0);
    let text = fs::read_to_string(&out).unwrap();
    assert!(text.lines().any(|l| l.starts_with("kxx = [[")), "{text}");
    let brg = RossBearing::from_toml(&text).unwrap();
    assert_eq!(brg.speed_rpm.len(), 3);
    assert_eq!(
        brg.frequency_rad_s.as_deref(),
        Some(&[300.0, 400.0, 500.0, 600.0][..])
    );
    for name in ["kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy"] {
        let m = brg.coefficient(name).unwrap();
        assert_eq!(m.len(), 3, "{name}");
        assert!(m.iter().all(|row| row.len() == 4), "{name}");
    }
    // Each pair is the table at freq_ratio = frequency / Omega, through the frame map.
    let grid = open(&table);
    let speed_rpm = 4000.0;
    let omega = 2.0 * std::f64::consts::PI * speed_rpm / 60.0;
    let s = 0.03 * (speed_rpm / 60.0) * 0.05 * 0.1 * 500.0f64.powi(2) / 2000.0;
    let kyy = grid
        .interpolate(
            "kyy",
            &[("sommerfeld", s), ("freq_ratio", 500.0 / omega)],
            &linear(),
        )
        .unwrap();
    let got = brg.coefficient("kxx").unwrap()[1][2];
    assert!(
        (got - kyy * W_OVER_C).abs() <= 1e-9 * got.abs(),
        "{got} vs {}",
        kyy * W_OVER_C
    );

    // A frequency outside the table's ratios at some speed, given explicitly: refused,
    // naming the frequencies that suit every speed.
    let r = export(
        &table,
        &out,
        &["--speed-rpm", "3000,4000", "--frequency-rad-s", "100,400"],
    );
    r.expect_code(2);
    assert!(
        r.stderr
            .contains("outside the table's freq_ratio values [0.5, 2]")
            && r.stderr.contains("rad/s suit every speed"),
        "{}",
        r.stderr
    );
}

#[test]
fn export_ross_over_a_speed_range_defaults_to_synchronous_whirl() {
    // Issue 9: every freq_ratio times every speed fell outside the table for any two
    // speeds, so the default export of a speed range failed. Now: synchronous whirl
    // (freq_ratio = 1) at each speed, over speed only.
    let tmp = tempfile::tempdir().unwrap();
    let table = golden("three_lobe_ld05.h5");
    let out = tmp.path().join("sync.toml");
    let r = export(&table, &out, &["--speed-rpm-range", "1000:6000:6"]);
    r.expect_code(0);
    assert!(r.stdout.contains("synchronous"), "{}", r.stdout);
    let text = fs::read_to_string(&out).unwrap();
    assert!(!text.contains("frequency ="), "{text}");
    assert!(
        text.contains("synchronous whirl (freq_ratio = 1)"),
        "{text}"
    );
    let brg = RossBearing::from_toml(&text).unwrap();
    assert!(brg.frequency_rad_s.is_none());
    assert_eq!(brg.speed_rpm.len(), 6);
    let grid = open(&table);
    for (i, rpm) in [1000.0, 2000.0, 3000.0, 4000.0, 5000.0, 6000.0]
        .iter()
        .enumerate()
    {
        let s = 0.03 * (rpm / 60.0) * 0.05 * 0.1 * 500.0f64.powi(2) / 2000.0;
        let kyy = grid
            .interpolate("kyy", &[("sommerfeld", s), ("freq_ratio", 1.0)], &linear())
            .unwrap();
        let got = brg.coefficient("kxx").unwrap()[i][0];
        assert!(
            (got - kyy * W_OVER_C).abs() <= 1e-9 * got.abs(),
            "{rpm} rpm: {got} vs {}",
            kyy * W_OVER_C
        );
    }
    // An explicit --at freq_ratio=1 (once "coordinate freq_ratio is given twice") gives the
    // same file, for one speed as for several.
    let explicit = tmp.path().join("explicit.toml");
    export(
        &table,
        &explicit,
        &["--speed-rpm-range", "1000:6000:6", "--at", "freq_ratio=1"],
    )
    .expect_code(0);
    assert_eq!(fs::read_to_string(&explicit).unwrap(), text);
    let one = tmp.path().join("one.toml");
    export(
        &table,
        &one,
        &["--speed-rpm", "3000", "--at", "freq_ratio=1"],
    )
    .expect_code(0);
    let brg = RossBearing::from_toml(&fs::read_to_string(&one).unwrap()).unwrap();
    assert!(brg.frequency_rad_s.is_none());
    // Another ratio at every speed; a ratio outside the table; both ways at once.
    export(
        &table,
        &one,
        &["--speed-rpm", "3000,4000", "--at", "freq_ratio=2"],
    )
    .expect_code(0);
    let r = export(
        &table,
        &one,
        &["--speed-rpm", "3000", "--at", "freq_ratio=3"],
    );
    r.expect_code(2);
    assert!(r.stderr.contains("freq_ratio 3 is outside"), "{}", r.stderr);
    let r = export(
        &table,
        &one,
        &[
            "--speed-rpm",
            "3000",
            "--at",
            "freq_ratio=1",
            "--frequency-rad-s",
            "300",
        ],
    );
    r.expect_code(2);
    assert!(r.stderr.contains("not both"), "{}", r.stderr);
}

/// `interp` of `table` for [`BEARING`] with load `load` at `rpm`, with `extra` options.
fn interp_physical(table: &Path, load: &str, rpm: &str, extra: &[&str]) -> Run {
    let mut args: Vec<&str> = vec!["interp", table.to_str().unwrap()];
    for (k, v) in BEARING {
        args.extend([k, if k == "--load-n" { load } else { v }]);
    }
    args.extend(["--speed-rpm", rpm]);
    args.extend(extra);
    run(&args)
}

#[test]
fn interp_of_a_physical_bearing_defaults_to_synchronous_whirl() {
    let table = golden("three_lobe_ld05.h5");
    // Once "no coordinate for axis freq_ratio": now freq_ratio = 1, said in one line.
    let r = interp_physical(&table, "2000", "3000", &[]);
    r.expect_code(0);
    let notes: Vec<&str> = r
        .stdout
        .lines()
        .filter(|l| l.contains("synchronous"))
        .collect();
    assert_eq!(notes.len(), 1, "{}", r.stdout);
    assert!(notes[0].starts_with("note"), "{}", r.stdout);
    assert!(r.stdout.contains("freq_ratio = 1"), "{}", r.stdout);
    let s = 0.03 * 50.0 * 0.05 * 0.1 * 500.0f64.powi(2) / 2000.0;
    let want = open(&table)
        .interpolate("kxx", &[("sommerfeld", s), ("freq_ratio", 1.0)], &linear())
        .unwrap();
    let got = text_value(&r.stdout, "kxx");
    assert!((got - want).abs() <= 1e-6 * want.abs(), "{got} vs {want}");
    // A given freq_ratio is kept, without the note.
    let r = interp_physical(&table, "2000", "3000", &["--at", "freq_ratio=2"]);
    r.expect_code(0);
    assert!(!r.stdout.contains("synchronous"), "{}", r.stdout);
    // JSON: the note is in "notes".
    let r = interp_physical(&table, "2000", "3000", &["--format", "json"]);
    r.expect_code(0);
    let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    assert_eq!(v["point"]["freq_ratio"].as_f64(), Some(1.0));
    assert!(
        v["notes"].to_string().contains("synchronous"),
        "{}",
        r.stdout
    );
}

/// The golden active chamber table holds for 2400 rpm (root attribute
/// operating_speed_rpm); with W = 1500 N, 2400 rpm is S = 1 and 3000 rpm S = 1.25, both
/// inside its Sommerfeld axis.
const CHAMBER_AT: [&str; 6] = [
    "--at",
    "gain_pressure=0",
    "--at",
    "gain_p=0",
    "--at",
    "gain_d=0",
];

#[test]
fn reading_an_active_table_at_another_speed_is_refused() {
    let table = golden("active_tpjb_4pad_chamber.h5");
    let r = interp_physical(&table, "1500", "2400", &CHAMBER_AT);
    r.expect_code(0);
    let r = interp_physical(&table, "1500", "3000", &CHAMBER_AT);
    r.expect_code(2);
    let want = "the table holds for 2400 rpm only (root attribute operating_speed_rpm); \
                --speed-rpm asks for 3000";
    assert!(r.stderr.contains(want), "{}", r.stderr);
    // export ross: the same check, the same message.
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("x.toml");
    let mut args: Vec<&str> = vec!["export", "ross", table.to_str().unwrap()];
    for (k, v) in BEARING {
        args.extend([k, if k == "--load-n" { "1500" } else { v }]);
    }
    args.extend(["--speed-rpm", "2400,3000", "-o", out.to_str().unwrap()]);
    args.extend(CHAMBER_AT);
    let r = run(&args);
    r.expect_code(2);
    assert!(r.stderr.contains(want), "{}", r.stderr);
    assert!(!out.exists());
}

#[test]
fn reading_a_table_for_another_physical_bearing_is_refused() {
    // A table that records the physical bearing it holds for (as the sweep writes them
    // when the config's [operating] gives it): the Lund & Thomsen golden table with the
    // attributes of BEARING added.
    let tmp = tempfile::tempdir().unwrap();
    let path = tmp.path().join("recorded.h5");
    {
        let _no_fork = FORK_GUARD.write().unwrap_or_else(|e| e.into_inner());
        let mut t = read_hdf5_table(&golden("lund_thomsen_ld05.h5")).unwrap();
        for (k, v) in [
            ("diameter_m", "0.1"),
            ("clearance_m", "0.0001"),
            ("viscosity_pa_s", "0.03"),
            ("length_m", "0.05"),
        ] {
            t.attributes.push((k.to_string(), v.to_string()));
        }
        tablegen::io::write_hdf5(&t, &path).unwrap();
    }
    // The recorded bearing: read as before (and within 1e-9 relative).
    interp_physical(&path, "2000", "3000", &[]).expect_code(0);
    let cases: [(&str, &str, &str); 3] = [
        (
            "--clearance-m",
            "1.2e-4",
            "C = 0.0001 m only (root attribute clearance_m); --clearance-m asks for 0.00012",
        ),
        (
            "--viscosity-pa-s",
            "0.02",
            "mu = 0.03 Pa s only (root attribute viscosity_pa_s); --viscosity-pa-s asks for 0.02",
        ),
        (
            "--diameter-m",
            "0.2",
            "D = 0.1 m only (root attribute diameter_m); --diameter-m asks for 0.2",
        ),
    ];
    for (option, value, message) in cases {
        let mut args: Vec<&str> = vec!["interp", path.to_str().unwrap()];
        for (k, v) in BEARING {
            let v = if k == option { value } else { v };
            // Keep L/D at the table's 0.5 when D changes.
            let v = if option == "--diameter-m" && k == "--length-m" {
                "0.1"
            } else {
                v
            };
            args.extend([k, v]);
        }
        args.extend(["--speed-rpm", "3000"]);
        let r = run(&args);
        r.expect_code(2);
        assert!(r.stderr.contains(message), "{option}: {}", r.stderr);
        // export ross refuses the same bearing with the same message.
        let out = tmp.path().join("x.toml");
        args[0] = "ross";
        let mut export_args = vec!["export"];
        export_args.extend(args.iter().copied());
        export_args.extend(["-o", out.to_str().unwrap()]);
        let r = run(&export_args);
        r.expect_code(2);
        assert!(r.stderr.contains(message), "export {option}: {}", r.stderr);
    }
}

#[test]
fn a_diameter_in_millimetres_gets_a_hint_on_the_units() {
    let table = golden("lund_thomsen_ld05.h5");
    let r = run(&[
        "interp",
        table.to_str().unwrap(),
        "--diameter-m",
        "100",
        "--length-m",
        "50",
        "--clearance-m",
        "1e-4",
        "--viscosity-pa-s",
        "0.03",
        "--load-n",
        "2000",
        "--speed-rpm",
        "3000",
    ]);
    r.expect_code(2);
    assert!(r.stderr.contains("0.0 to 0.0 rpm"), "{}", r.stderr);
    assert!(
        r.stderr.contains("D, L and C are in metres"),
        "{}",
        r.stderr
    );
    // A plausible bearing outside the table gets no such hint.
    let r = interp_physical(&table, "2000", "30000", &[]);
    r.expect_code(2);
    assert!(!r.stderr.contains("metres"), "{}", r.stderr);
}

#[test]
fn export_ross_refuses_speeds_outside_the_table_and_a_wrong_bearing() {
    let tmp = tempfile::tempdir().unwrap();
    let table = golden("lund_thomsen_ld05.h5");
    let out = tmp.path().join("x.toml");
    let r = export(&table, &out, &["--speed-rpm", "3000,30000"]);
    r.expect_code(2);
    assert!(
        r.stderr.contains("speed 30000 rpm gives S = 9.375")
            && r.stderr
                .contains("[0.042, 6.43], which is 134.4 to 20576.0 rpm"),
        "{}",
        r.stderr
    );
    assert!(!out.exists(), "a failed export wrote {}", out.display());
    export(
        &table,
        &out,
        &["--speed-rpm", "3000,30000", "--extrapolate"],
    )
    .expect_code(0);
    // L/D of the bearing must be the table's.
    let r = run(&[
        "export",
        "ross",
        table.to_str().unwrap(),
        "--diameter-m",
        "0.1",
        "--length-m",
        "0.1",
        "--clearance-m",
        "1e-4",
        "--viscosity-pa-s",
        "0.03",
        "--load-n",
        "2000",
        "--speed-rpm",
        "3000",
        "-o",
        out.to_str().unwrap(),
    ]);
    r.expect_code(2);
    assert!(
        r.stderr.contains("L/D = 1 but the table is for L/D = 0.5"),
        "{}",
        r.stderr
    );
    // A table of prescribed eccentricities is read over its Sommerfeld numbers.
    let plain = golden("plain_ld1.h5");
    let r = run(&[
        "export",
        "ross",
        plain.to_str().unwrap(),
        "--diameter-m",
        "0.1",
        "--length-m",
        "0.1",
        "--clearance-m",
        "1e-4",
        "--viscosity-pa-s",
        "0.03",
        "--load-n",
        "20000",
        "--speed-rpm-range",
        "1000:5000:5",
        "-o",
        out.to_str().unwrap(),
    ]);
    r.expect_code(0);
    let brg = RossBearing::from_toml(&fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(brg.speed_rpm.len(), 5);
}

/// h5py sees the same values as the Rust reader for every dataset of every golden table,
/// HDF5-only datasets (tilting-pad full matrices, pad tilts) included: `.ci/run` dumps every
/// dataset as h5py reads it (`.ci/h5py_check.py --dump`, floats as Python's shortest
/// round-trip repr) into `$H5PY_DUMP_DIR/<name>.json` and runs this test, which compares
/// them bit for bit with `read_hdf5_table` (NaN equal to NaN). Ignored by default: it needs
/// the dumps, which need h5py.
#[test]
#[ignore]
fn h5py_sees_the_rust_readers_values() {
    let dir = PathBuf::from(std::env::var("H5PY_DUMP_DIR").expect("H5PY_DUMP_DIR"));
    let mut compared = 0;
    for stem in golden_stems() {
        let text = fs::read_to_string(dir.join(format!("{stem}.json")))
            .unwrap_or_else(|e| panic!("{stem}.json: {e}"));
        let dump: std::collections::BTreeMap<String, Vec<String>> =
            serde_json::from_str(&text).unwrap();
        let table = read_hdf5_table(&golden(&format!("{stem}.h5"))).unwrap();
        let same = |name: &str, rust: &[f64]| {
            let py = dump
                .get(name)
                .unwrap_or_else(|| panic!("{stem}: h5py has no dataset {name}"));
            assert_eq!(py.len(), rust.len(), "{stem}/{name}: lengths");
            for (k, (p, r)) in py.iter().zip(rust).enumerate() {
                let p: f64 = match p.as_str() {
                    "nan" => f64::NAN,
                    "inf" => f64::INFINITY,
                    "-inf" => f64::NEG_INFINITY,
                    s => s
                        .parse()
                        .unwrap_or_else(|_| panic!("{stem}/{name}[{k}]: {s}")),
                };
                assert!(
                    (p.is_nan() && r.is_nan()) || p.to_bits() == r.to_bits(),
                    "{stem}/{name}[{k}]: h5py {p:?} Rust {r:?}"
                );
            }
        };
        for a in &table.axes {
            same(&a.name, &a.values);
            compared += 1;
        }
        for q in &table.quantities {
            same(&q.name, &q.values);
            compared += 1;
        }
        assert_eq!(dump.get("status"), Some(&table.status), "{stem}: status");
        assert_eq!(
            dump.len(),
            table.axes.len() + table.quantities.len() + 1,
            "{stem}: h5py sees datasets the Rust reader does not"
        );
    }
    assert!(compared > 0);
    eprintln!("compared {compared} datasets bit for bit");
}
