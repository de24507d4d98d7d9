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

/// The CSV columns of a fixed-geometry journal bearing table, in DESIGN.md order
/// ("Table contents"), `status` last.
/// Axis columns that bearing types add to the documented list.
const EXTRA_AXES: [&str; 5] = [
    "chamber_pressure",
    "supply_pressure",
    "gain_pressure",
    "gain_p",
    "gain_d",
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

const CSV_HEADER: [&str; 20] = [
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
    "status",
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

// ---------------------------------------------------------------------------------------
// Bad input: exit 2, a message naming the key and the rule, no output written.
// ---------------------------------------------------------------------------------------

/// One way to break [`BASE_CONFIG`].
struct BadCase {
    what: &'static str,
    /// (from, to): the first occurrence of `from` in the base config is replaced by `to`.
    edit: (&'static str, &'static str),
    /// Texts that stderr must contain: the key and the rule it breaks.
    expect: &'static [&'static str],
}

const BAD_CASES: &[BadCase] = &[
    BadCase {
        what: "unknown key in [bearing]",
        edit: ("type = \"plain\"\n", "type = \"plain\"\ncolour = 1\n"),
        expect: &["`colour`", "unknown field"],
    },
    BadCase {
        what: "misspelt key in [solver] (must not fall back to the default)",
        edit: ("cavitation = \"reynolds\"", "cavitaton = \"gumbel\""),
        expect: &["`cavitaton`", "unknown field"],
    },
    BadCase {
        what: "unknown key in an inline table",
        edit: ("axial = 11 }", "axial = 11, colour = 2 }"),
        expect: &["`colour`", "unknown field"],
    },
    BadCase {
        what: "unknown table",
        edit: ("[output]", "[colour]\nred = 1\n\n[output]"),
        expect: &["`colour`", "unknown field"],
    },
    BadCase {
        what: "L/D = 0",
        edit: ("length-to-diameter = 0.5", "length-to-diameter = 0.0"),
        expect: &["bearing.length-to-diameter", "must be positive"],
    },
    BadCase {
        what: "L/D < 0",
        edit: ("length-to-diameter = 0.5", "length-to-diameter = -0.5"),
        expect: &["bearing.length-to-diameter", "must be positive"],
    },
    BadCase {
        what: "L/D = NaN",
        edit: ("length-to-diameter = 0.5", "length-to-diameter = nan"),
        expect: &["bearing.length-to-diameter", "must be positive and finite"],
    },
    BadCase {
        what: "eccentricity = 1",
        edit: ("sommerfeld = [1.0]", "eccentricity = [0.2, 1.0]"),
        expect: &["sweep.eccentricity", "[0, 1)", "got 1"],
    },
    BadCase {
        what: "eccentricity < 0",
        edit: ("sommerfeld = [1.0]", "eccentricity = [-0.1, 0.5]"),
        expect: &["sweep.eccentricity", "[0, 1)", "got -0.1"],
    },
    BadCase {
        what: "circumferential grid below the minimum",
        edit: ("circumferential = 36", "circumferential = 7"),
        expect: &["solver.grid.circumferential", "at least 8", "got 7"],
    },
    BadCase {
        what: "axial grid below the minimum",
        edit: ("axial = 11", "axial = 4"),
        expect: &["solver.grid.axial", "at least 5", "got 4"],
    },
    BadCase {
        what: "negative groove width",
        edit: (
            "length-to-diameter = 0.5\n",
            "length-to-diameter = 0.5\ngrooves = { count = 2, width-deg = -20.0, first-center-deg = 90.0 }\n",
        ),
        expect: &["bearing.grooves.width-deg", "must be positive", "got -20"],
    },
    BadCase {
        what: "mass-conserving cavitation (not implemented)",
        edit: ("cavitation = \"reynolds\"", "cavitation = \"jfo\""),
        expect: &["solver.cavitation", "jfo", "not implemented"],
    },
    BadCase {
        what: "unknown cavitation model",
        edit: ("cavitation = \"reynolds\"", "cavitation = \"elrod\""),
        expect: &["`elrod`", "unknown variant"],
    },
];

/// Output directories for a run that must fail: one empty, one holding tables of the same
/// name from an earlier run.
struct Outputs {
    empty: PathBuf,
    previous: PathBuf,
}

impl Outputs {
    fn new(root: &Path) -> Outputs {
        let empty = root.join("out-empty");
        let previous = root.join("out-previous");
        fs::create_dir_all(&empty).unwrap();
        fs::create_dir_all(&previous).unwrap();
        for ext in ["csv", "h5"] {
            fs::write(previous.join(format!("{BASE_NAME}.{ext}")), SENTINEL).unwrap();
        }
        Outputs { empty, previous }
    }

    /// Nothing written into either directory (no table, no temporary file), and the
    /// earlier tables are byte for byte what they were.
    fn assert_untouched(&self, what: &str) {
        assert!(
            file_names(&self.empty).is_empty(),
            "{what}: files written into an empty output directory: {:?}",
            file_names(&self.empty)
        );
        let want: BTreeSet<String> = [format!("{BASE_NAME}.csv"), format!("{BASE_NAME}.h5")].into();
        assert_eq!(
            file_names(&self.previous),
            want,
            "{what}: output directory changed"
        );
        for ext in ["csv", "h5"] {
            let p = self.previous.join(format!("{BASE_NAME}.{ext}"));
            assert_eq!(
                fs::read_to_string(&p).unwrap(),
                SENTINEL,
                "{what}: {} was overwritten",
                p.display()
            );
        }
    }
}

/// Run a sweep that must be refused: exit 2, `error:` on stderr with every text of
/// `expect`, nothing on stdout about written files, no output written or overwritten.
fn assert_refused(config: &Path, extra: &[&str], expect: &[&str], what: &str, outs: &Outputs) {
    for out in [&outs.empty, &outs.previous] {
        let r = sweep(config, out, extra);
        r.expect_code(EXIT_BAD_INPUT);
        assert!(
            r.stderr.starts_with("error:"),
            "{what}: stderr does not start with `error:`:\n{}",
            r.stderr
        );
        for text in expect {
            assert!(
                r.stderr.contains(text),
                "{what}: stderr does not mention {text:?}:\n{}",
                r.stderr
            );
        }
        assert!(
            !r.stdout.contains("wrote"),
            "{what}: stdout claims files were written:\n{}",
            r.stdout
        );
    }
    outs.assert_untouched(what);
}

#[test]
fn base_config_of_the_bad_input_cases_is_valid() {
    // Otherwise the bad-input cases could be refused for another reason.
    let tmp = tempfile::tempdir().unwrap();
    let config = tmp.path().join("base.toml");
    fs::write(&config, BASE_CONFIG).unwrap();
    let out = tmp.path().join("out");
    let r = sweep(&config, &out, &[]);
    r.expect_code(0);
    assert!(r.stdout.contains(", 0 failed"), "stdout:\n{}", r.stdout);
    let (stem, _) = written_table(&out);
    assert_eq!(stem, BASE_NAME);
    for case in BAD_CASES {
        assert!(
            BASE_CONFIG.contains(case.edit.0),
            "{}: {:?} is not in the base config",
            case.what,
            case.edit.0
        );
    }
}

#[test]
fn bad_config_values_exit_2_naming_key_and_rule_and_write_nothing() {
    for case in BAD_CASES {
        let tmp = tempfile::tempdir().unwrap();
        let text = BASE_CONFIG.replacen(case.edit.0, case.edit.1, 1);
        assert_ne!(text, BASE_CONFIG, "{}: the edit changed nothing", case.what);
        let config = tmp.path().join("bad.toml");
        fs::write(&config, &text).unwrap();
        let outs = Outputs::new(tmp.path());
        let mut expect = case.expect.to_vec();
        // The message also names the file it refers to.
        expect.push("bad.toml");
        assert_refused(&config, &[], &expect, case.what, &outs);
    }
}

#[test]
fn missing_or_unreadable_config_exits_2_and_writes_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let outs = Outputs::new(tmp.path());

    let missing = tmp.path().join("no-such-config.toml");
    assert_refused(
        &missing,
        &[],
        &["cannot read config", "no-such-config.toml"],
        "missing config file",
        &outs,
    );

    // A directory cannot be read as a file (chmod 000 would not stop root).
    let dir = tmp.path().join("a-directory.toml");
    fs::create_dir(&dir).unwrap();
    assert_refused(
        &dir,
        &[],
        &["cannot read config", "a-directory.toml"],
        "config is a directory",
        &outs,
    );

    let binary = tmp.path().join("not-utf8.toml");
    fs::write(&binary, b"[bearing]\ntype = \"\xff\xfe\"\n").unwrap();
    assert_refused(
        &binary,
        &[],
        &["cannot read config", "not-utf8.toml"],
        "config is not UTF-8",
        &outs,
    );
}

#[test]
fn bad_command_line_exits_2_and_writes_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let config = tmp.path().join("base.toml");
    fs::write(&config, BASE_CONFIG).unwrap();
    let outs = Outputs::new(tmp.path());
    assert_refused(
        &config,
        &["--threads", "0"],
        &["--threads", "at least 1"],
        "--threads 0",
        &outs,
    );
    assert_refused(
        &config,
        &["--colour"],
        &["--colour"],
        "unknown option",
        &outs,
    );
    run(["sweep"]).expect_code(EXIT_BAD_INPUT);
    run(Vec::<&str>::new()).expect_code(EXIT_BAD_INPUT);
    run(["frobnicate"]).expect_code(EXIT_BAD_INPUT);
}

#[test]
fn compare_of_unreadable_tables_exits_2() {
    let tmp = tempfile::tempdir().unwrap();
    let golden = repo_root().join("tables/golden");
    let some_golden = golden.join(format!(
        "{}.csv",
        bundled_configs()[0].file_stem().unwrap().to_string_lossy()
    ));
    let missing = tmp.path().join("missing.csv");
    let r = compare(&some_golden, &missing);
    r.expect_code(EXIT_BAD_INPUT);
    assert!(r.stderr.contains("missing.csv"), "stderr:\n{}", r.stderr);

    let txt = tmp.path().join("table.txt");
    fs::write(&txt, "a,status\n1,ok\n").unwrap();
    let r = compare(&txt, &some_golden);
    r.expect_code(EXIT_BAD_INPUT);
    assert!(
        r.stderr.contains("table.txt") && r.stderr.contains("unknown format"),
        "stderr:\n{}",
        r.stderr
    );

    let r = run([
        OsStr::new("compare"),
        some_golden.as_os_str(),
        some_golden.as_os_str(),
        OsStr::new("--tol"),
        OsStr::new("kxx"),
    ]);
    r.expect_code(EXIT_BAD_INPUT);
    assert!(r.stderr.contains("--tol kxx"), "stderr:\n{}", r.stderr);
}

// ---------------------------------------------------------------------------------------
// Points that do not converge: status and NaN, the sweep goes on and counts them.
// ---------------------------------------------------------------------------------------

/// A plain-bearing Sommerfeld sweep over two frequencies with extra `[solver]` lines.
fn sommerfeld_config(sommerfeld: &str, solver: &str) -> String {
    format!(
        r#"[bearing]
type = "plain"
length-to-diameter = 0.5
[sweep]
sommerfeld = {sommerfeld}
frequency-ratio = [0.5, 1.0]
[solver]
{solver}grid = {{ circumferential = 36, axial = 11 }}
[output]
name = "failures"
"#
    )
}

/// Frequencies per point in [`sommerfeld_config`].
const FREQUENCIES: usize = 2;

/// One CSV row: the Sommerfeld number, the status and every other number except
/// `freq_ratio` (in file order, so `wfr` and `mcrit` are last).
struct Row {
    sommerfeld: f64,
    status: String,
    values: Vec<f64>,
}

/// Sweep `config_text` with `threads`; return the rows, stdout and the CSV bytes. Checks
/// that the sweep exits 0 and that the HDF5 file holds the same values and statuses.
fn sweep_rows(config_text: &str, threads: &str) -> (Vec<Row>, String, Vec<u8>) {
    let tmp = tempfile::tempdir().unwrap();
    let config = tmp.path().join("c.toml");
    fs::write(&config, config_text).unwrap();
    let out = tmp.path().join("out");
    let r = sweep(&config, &out, &["--threads", threads]);
    r.expect_code(0);
    let (_, csv) = written_table(&out);
    compare(&csv, &csv.with_extension("h5")).expect_code(0);
    let (header, rows) = read_csv(&csv);
    assert_eq!(header, CSV_HEADER);
    let s = column(&header, "sommerfeld");
    let st = column(&header, "status");
    let rows = rows
        .iter()
        .map(|r| Row {
            sommerfeld: number(&r[s], "sommerfeld"),
            status: r[st].clone(),
            values: r
                .iter()
                .enumerate()
                .filter(|&(i, _)| i != s && i != st && header[i] != "freq_ratio")
                .map(|(i, f)| number(f, &header[i]))
                .collect(),
        })
        .collect();
    (rows, r.stdout, fs::read(&csv).unwrap())
}

/// Check the rows of a sweep in which the points `failed` (Sommerfeld numbers) fail:
/// their rows carry a status that names the point and contains `status_text`, and NaN in
/// every computed column; every other row is `ok` and finite (except `wfr`, NaN when there
/// is no threshold, and `mcrit`, infinite for a bearing stable at any mass). Stdout's
/// summary counts the failed points and gives `summary_reason` for them.
fn check_failures(
    rows: &[Row],
    stdout: &str,
    failed: &[f64],
    status_text: &str,
    summary_reason: &str,
) {
    for row in rows {
        let s = row.sommerfeld;
        if failed.contains(&s) {
            assert!(
                row.status.contains(status_text) && row.status.contains(&format!("{s}")),
                "S = {s}: status {:?} should contain {status_text:?} and the point",
                row.status
            );
            assert!(
                row.values.iter().all(|v| v.is_nan()),
                "S = {s}: failed point has numbers {:?}",
                row.values
            );
        } else {
            assert_eq!(row.status, "ok", "S = {s}: this point should converge");
            let n = row.values.len() - 2;
            assert!(
                row.values[..n].iter().all(|v| v.is_finite()),
                "S = {s}: status ok but non-finite values {:?}",
                row.values
            );
        }
    }
    let failed_rows = rows.iter().filter(|r| r.status != "ok").count();
    assert_eq!(failed_rows, failed.len() * FREQUENCIES, "failed rows");
    let n = failed.len();
    assert!(
        stdout.contains(&format!(", {n} failed\n")),
        "summary does not count {n} failed points:\n{stdout}"
    );
    if n > 0 {
        assert!(
            stdout.contains(&format!("  {n} failed: {summary_reason}\n")),
            "summary does not say why {n} points failed ({summary_reason:?}):\n{stdout}"
        );
    }
}

#[test]
fn non_converged_points_get_status_and_nan_and_the_sweep_goes_on() {
    // One Newton iteration and a tolerance that no double-precision residual reaches:
    // every point fails, the sweep still exits 0, writes both tables and counts them.
    let config = sommerfeld_config(
        "[2.0, 0.5, 0.1, 0.02]",
        "max-iterations = 1\ntolerance = 1e-300\n",
    );
    let (rows, stdout, _) = sweep_rows(&config, "2");
    assert_eq!(rows.len(), 4 * FREQUENCIES);
    check_failures(
        &rows,
        &stdout,
        &[2.0, 0.5, 0.1, 0.02],
        "did not converge",
        "equilibrium did not converge",
    );
}

#[test]
fn max_iterations_limits_the_newton_iterations() {
    // At S = 0.02 the equilibrium (e/C about 0.93) lies far from the short-bearing start
    // (clamped to e/C = 0.8): one Newton iteration cannot bring the relative force residual
    // to the default 1e-9. The other points may or may not make it in one iteration; the
    // summary must count whatever failed.
    let config = sommerfeld_config("[2.0, 0.5, 0.1, 0.02]", "max-iterations = 1\n");
    let (rows, stdout, _) = sweep_rows(&config, "2");
    let mut failed: Vec<f64> = rows
        .iter()
        .filter(|r| r.status != "ok")
        .map(|r| r.sommerfeld)
        .collect();
    // The rows of one point are consecutive.
    failed.dedup();
    assert!(
        failed.contains(&0.02),
        "S = 0.02 converged within max-iterations = 1:\n{stdout}"
    );
    check_failures(
        &rows,
        &stdout,
        &failed,
        "did not converge",
        "equilibrium did not converge",
    );
    // Without the limit the same points converge.
    let (rows, stdout, _) = sweep_rows(&sommerfeld_config("[2.0, 0.5, 0.1, 0.02]", ""), "2");
    check_failures(&rows, &stdout, &[], "", "");
}

#[test]
fn a_point_without_equilibrium_fails_alone() {
    // S = 1e-6 would need e/C beyond the solver's limit (0.995): that point fails, its
    // neighbours are unaffected, and the table is still the same for any thread count.
    let config = sommerfeld_config("[2.0, 0.5, 1e-6]", "");
    let (rows, stdout, bytes_2) = sweep_rows(&config, "2");
    check_failures(
        &rows,
        &stdout,
        &[1e-6],
        "no equilibrium inside the clearance",
        "no equilibrium inside the clearance",
    );
    let (_, _, bytes_1) = sweep_rows(&config, "1");
    assert!(bytes_1 == bytes_2, "CSV differs between 1 and 2 threads");
}

// ---------------------------------------------------------------------------------------
// Determinism and golden tables.
// ---------------------------------------------------------------------------------------

#[test]
fn tables_are_byte_identical_for_any_thread_count() {
    for config in bundled_configs() {
        let tmp = tempfile::tempdir().unwrap();
        let mut files = Vec::new();
        for threads in ["1", "2", "3"] {
            let out = tmp.path().join(format!("threads-{threads}"));
            sweep(&config, &out, &["--threads", threads]).expect_code(0);
            let (stem, csv) = written_table(&out);
            files.push((
                threads,
                stem,
                fs::read(&csv).unwrap(),
                fs::read(csv.with_extension("h5")).unwrap(),
            ));
        }
        let (_, stem, csv1, h51) = &files[0];
        for (threads, s, csv, h5) in &files[1..] {
            assert_eq!(s, stem);
            assert!(
                csv == csv1,
                "{}: CSV differs between 1 and {threads} threads",
                config.display()
            );
            assert!(
                h5 == h51,
                "{}: HDF5 differs between 1 and {threads} threads",
                config.display()
            );
        }
    }
}

#[test]
fn golden_tables_exist_for_exactly_the_bundled_configs() {
    let golden = repo_root().join("tables/golden");
    let mut want = BTreeSet::new();
    for config in bundled_configs() {
        let stem = config.file_stem().unwrap().to_string_lossy().into_owned();
        let text = fs::read_to_string(&config).unwrap();
        // The convention that lets CI and reviewers find a config's golden table, and keeps
        // two configs from writing the same golden file.
        assert!(
            text.contains(&format!("name = \"{stem}\"")),
            "{}: [output] name should be the file name {stem:?}",
            config.display()
        );
        want.insert(format!("{stem}.csv"));
        want.insert(format!("{stem}.h5"));
    }
    let have: BTreeSet<String> = file_names(&golden)
        .into_iter()
        .filter(|n| !n.starts_with('.'))
        .collect();
    assert_eq!(
        have, want,
        "tables/golden/ does not match configs/*.toml: run scripts/regenerate-goldens.sh"
    );
}

/// Multiply the `kxx` value of data row `row` of the CSV at `from` by `factor`; return the
/// new file's path and the row's Sommerfeld number.
fn perturb_csv(from: &Path, to: &Path, row: usize, factor: f64) -> f64 {
    let text = fs::read_to_string(from).unwrap();
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let header = split_csv_line(&lines[0]);
    let k = column(&header, "kxx");
    let s = column(&header, "sommerfeld");
    let mut fields = split_csv_line(&lines[row + 1]);
    assert!(
        fields.iter().all(|f| !f.contains([',', '"'])),
        "row {row} needs quoting"
    );
    let kxx = number(&fields[k], "kxx");
    assert!(kxx.is_finite() && kxx != 0.0, "kxx in row {row} is {kxx}");
    fields[k] = format!("{:?}", kxx * factor);
    lines[row + 1] = fields.join(",");
    fs::write(to, lines.join("\n") + "\n").unwrap();
    number(&fields[s], "sommerfeld")
}

/// A perturbed table fails `compare` with exit 1, naming kxx, the row and its point.
fn assert_reports_kxx(golden: &Path, perturbed: &Path, row: usize, sommerfeld: f64) {
    let r = compare(golden, perturbed);
    r.expect_code(EXIT_DIFFER);
    let report = &r.stdout;
    assert!(report.starts_with("tables differ"), "report:\n{report}");
    // Shortest round-trip form, as the report prints it.
    let point = format!("kxx at row {row} (sommerfeld={sommerfeld}");
    assert!(
        report.contains(&point),
        "report does not contain {point:?}:\n{report}"
    );
    assert!(
        report.contains("1 value differs in kxx") && report.contains("in 1 column"),
        "report should blame exactly one kxx value:\n{report}"
    );
    assert!(report.contains("rel 1.0e-2"), "report:\n{report}");
}

#[test]
fn bundled_configs_reproduce_their_golden_tables() {
    let golden = repo_root().join("tables/golden");
    for config in bundled_configs() {
        let tmp = tempfile::tempdir().unwrap();
        let out = tmp.path().join("out");
        let r = sweep(&config, &out, &[]);
        r.expect_code(0);
        assert!(
            r.stdout.contains(", 0 failed"),
            "{}:\n{}",
            config.display(),
            r.stdout
        );
        let (stem, csv) = written_table(&out);
        let h5 = csv.with_extension("h5");
        let (gcsv, gh5) = (
            golden.join(format!("{stem}.csv")),
            golden.join(format!("{stem}.h5")),
        );
        assert!(
            gcsv.exists() && gh5.exists(),
            "no golden table for {stem}: run scripts/regenerate-goldens.sh"
        );
        for (g, new) in [(&gcsv, &csv), (&gh5, &h5), (&gcsv, &h5)] {
            let c = compare(g, new);
            c.expect_code(0);
            assert!(c.stdout.starts_with("tables match"), "{}", c.stdout);
        }

        // The golden check can fail: kxx of row 3 off by 1 %.
        let row = 3;
        let perturbed = tmp.path().join("perturbed.csv");
        let s = perturb_csv(&gcsv, &perturbed, row, 1.01);
        assert_reports_kxx(&gcsv, &perturbed, row, s);
    }
}

#[test]
fn compare_reports_a_perturbed_hdf5_table() {
    let config = &bundled_configs()[0];
    let stem = config.file_stem().unwrap().to_string_lossy().into_owned();
    let golden = repo_root().join(format!("tables/golden/{stem}.h5"));
    let tmp = tempfile::tempdir().unwrap();
    let perturbed = tmp.path().join("perturbed.h5");
    let no_fork = FORK_GUARD.write().unwrap_or_else(|e| e.into_inner());
    let mut table = tablegen::io::read_hdf5_table(&golden).expect("golden HDF5 table");
    let row = 3;
    let kxx = table
        .quantities
        .iter_mut()
        .find(|q| q.name == "kxx")
        .expect("kxx dataset");
    kxx.values[row] *= 1.01;
    let s = table.value("sommerfeld", row).expect("sommerfeld");
    tablegen::io::write_hdf5(&table, &perturbed).unwrap();
    drop(no_fork);
    assert_reports_kxx(&golden, &perturbed, row, s);
}

// ---------------------------------------------------------------------------------------
// CSV layout and help.
// ---------------------------------------------------------------------------------------

#[test]
fn csv_header_is_the_documented_column_list() {
    let mut seen_axes = BTreeSet::new();
    let golden = repo_root().join("tables/golden");
    for config in bundled_configs() {
        let tmp = tempfile::tempdir().unwrap();
        let out = tmp.path().join("out");
        sweep(&config, &out, &[]).expect_code(0);
        let (stem, csv) = written_table(&out);
        for path in [csv, golden.join(format!("{stem}.csv"))] {
            let (header, rows) = read_csv(&path);
            // DESIGN.md: the axes a bearing type adds (chamber pressure, supply pressure,
            // gains) stand between the static columns and `freq_ratio`; the rest is the
            // documented list.
            let physical = header.iter().any(|h| h == "kxx_n_per_m");
            let core: Vec<String> = header
                .iter()
                .filter(|h| !EXTRA_AXES.contains(&h.as_str()))
                .filter(|h| !DIMENSIONAL_COLUMNS.contains(&h.as_str()))
                .cloned()
                .collect();
            assert_eq!(core, CSV_HEADER, "{}", path.display());
            if physical {
                // The dimensional block stands just before `status`, in the documented
                // order ("load_n" first where the load is not an axis).
                let n = header.len();
                assert_eq!(
                    header[n - 15..n - 1],
                    DIMENSIONAL_COLUMNS,
                    "{}",
                    path.display()
                );
            }
            let fr = header.iter().position(|h| h == "freq_ratio").unwrap();
            for (k, h) in header.iter().enumerate() {
                if EXTRA_AXES.contains(&h.as_str()) {
                    assert!(
                        k < fr && k > 7,
                        "{}: axis {h} at column {k}",
                        path.display()
                    );
                }
            }
            assert!(!rows.is_empty(), "{}: no rows", path.display());
            for (i, r) in rows.iter().enumerate() {
                for (name, f) in header.iter().zip(r) {
                    if name != "status" {
                        number(f, &format!("{} row {i} {name}", path.display()));
                    }
                }
                // "saturated": a valid row whose valve reached its linear range's limit.
                let status = &r[header.len() - 1];
                assert!(
                    status == "ok" || status == "saturated",
                    "{} row {i}: {status}",
                    path.display()
                );
            }
        }
        let text = fs::read_to_string(&config).unwrap();
        seen_axes.insert(if text.contains("\neccentricity =") {
            "eccentricity"
        } else {
            "sommerfeld"
        });
    }
    // Both kinds of sweep (prescribed eccentricity, prescribed load) are covered.
    assert_eq!(
        seen_axes.len(),
        2,
        "bundled configs cover only {seen_axes:?}"
    );
}

/// The options that `--help` of each subcommand must mention (besides `--help`).
const SUBCOMMAND_OPTIONS: &[(&str, &[&str])] = &[
    (
        "sweep",
        &[
            "<CONFIG>",
            "-o",
            "--output-dir",
            "-j",
            "--threads",
            "--no-progress",
        ],
    ),
    (
        "compare",
        &["<REFERENCE>", "<CANDIDATE>", "--rtol", "--atol", "--tol"],
    ),
];

/// The subcommands listed under `Commands:` in the top-level help.
fn listed_subcommands(help: &str) -> Vec<String> {
    help.lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .filter_map(|l| l.split_whitespace().next())
        .filter(|c| *c != "help")
        .map(str::to_string)
        .collect()
}

#[test]
fn help_lists_every_command_and_option() {
    let top = run(["--help"]);
    top.expect_code(0);
    for w in ["Usage: bearing-tables", "--help", "--version"] {
        assert!(top.stdout.contains(w), "--help lacks {w}:\n{}", top.stdout);
    }
    let listed = listed_subcommands(&top.stdout);
    for (command, _) in SUBCOMMAND_OPTIONS {
        assert!(
            listed.iter().any(|c| c == command),
            "--help does not list {command}:\n{}",
            top.stdout
        );
    }
    run(["help"]).expect_code(0);
    // Every listed subcommand has a working help, through both spellings.
    for command in &listed {
        let options = SUBCOMMAND_OPTIONS
            .iter()
            .find(|(c, _)| c == command)
            .map_or(&[][..], |(_, o)| *o);
        for args in [[command.as_str(), "--help"], ["help", command.as_str()]] {
            let r = run(args);
            r.expect_code(0);
            let usage = format!("Usage: bearing-tables {command}");
            for w in options.iter().chain(&["--help", usage.as_str()]) {
                assert!(
                    r.stdout.contains(w),
                    "`bearing-tables {}` does not mention {w}:\n{}",
                    args.join(" "),
                    r.stdout
                );
            }
        }
    }
    let r = run(["--version"]);
    r.expect_code(0);
    assert_eq!(
        r.stdout.trim(),
        format!("bearing-tables {}", env!("CARGO_PKG_VERSION"))
    );
}

#[test]
fn bench_help_describes_every_bench() {
    let r = run(["bench", "--help"]);
    r.expect_code(0);
    for w in [
        "Lund & Thomsen",
        "5-pad tilting-pad",
        "configs/active_tpjb_4pad_lbp.toml",
        "40-point Sommerfeld sweep",
        "extra excitation frequency",
        "gain-frequency points",
    ] {
        assert!(
            r.stdout.contains(w),
            "bench --help lacks {w:?}:\n{}",
            r.stdout
        );
    }
}

#[test]
fn counts_in_messages_are_singular_for_one() {
    let tmp = tempfile::tempdir().unwrap();
    let config = tmp.path().join("one.toml");
    fs::write(
        &config,
        "[bearing]\ntype = \"plain\"\nlength-to-diameter = 0.5\n[sweep]\neccentricity = [0.5]\n\
         [solver]\ngrid = { circumferential = 24, axial = 7 }\n[output]\nname = \"one\"\n",
    )
    .unwrap();
    let out = tmp.path().join("out");
    let r = sweep(&config, &out, &["-j", "1"]);
    r.expect_code(0);
    for w in ["1 equilibrium point x", "x 1 frequency in", "1 thread)"] {
        assert!(r.stdout.contains(w), "no {w:?} in {}", r.stdout);
    }
    for w in ["1 frequencies", "1 threads", "1 equilibrium points"] {
        assert!(!r.stdout.contains(w), "{w:?} in {}", r.stdout);
    }
    // Plural from two.
    let r = sweep(&config, &out, &["-j", "2"]);
    r.expect_code(0);
    assert!(r.stdout.contains("2 threads)"), "{}", r.stdout);
}
