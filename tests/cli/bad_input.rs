//! Bad input: exit 2, a message naming the key and the rule, no output written.

use super::*;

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
        what: "solver.accuracy beside solver.grid",
        edit: ("grid = {", "accuracy = 0.01\ngrid = {"),
        expect: &["solver.accuracy, solver.grid", "give one of them"],
    },
    BadCase {
        what: "solver.accuracy out of range",
        edit: ("grid = { circumferential = 36, axial = 11 }", "accuracy = 0.9"),
        expect: &["solver.accuracy", "got 0.9"],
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
        what: "mass-conserving cavitation of an ungrooved 360-degree film (no supply)",
        edit: ("cavitation = \"reynolds\"", "cavitation = \"jfo\""),
        expect: &["solver.cavitation", "jfo", "ungrooved 360-degree", "supply"],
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

    // A tolerance for a column that neither table has (a typo) is refused, not ignored.
    let r = run([
        OsStr::new("compare"),
        some_golden.as_os_str(),
        some_golden.as_os_str(),
        OsStr::new("--tol"),
        OsStr::new("kxxx=1e-3"),
    ]);
    r.expect_code(EXIT_BAD_INPUT);
    assert!(
        r.stderr.contains("--tol kxxx") && r.stderr.contains("no column \"kxxx\""),
        "stderr:\n{}",
        r.stderr
    );
    // A real column's tolerance is taken.
    let r = run([
        OsStr::new("compare"),
        some_golden.as_os_str(),
        some_golden.as_os_str(),
        OsStr::new("--tol"),
        OsStr::new("kxx=1e-3"),
    ]);
    r.expect_code(0);
}
