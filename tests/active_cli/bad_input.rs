//! Bad `[active]` input: exit 2, a message naming the key and the rule, no output
//! written; and the edge cases frequency ratio 0 (evaluated) and an orifice past its pad
//! (refused).

use super::bad_cases::{edited, Base, BAD_CASES, GAIN_D, GAIN_P};
use super::*;

/// Name of the bad config file; the error message must name it.
const BAD_FILE: &str = "bad.toml";

/// Content of a pre-existing table that a refused run must leave as it was.
const SENTINEL: &str = "previous table, must survive a refused run\n";

/// Run a sweep of `config_text` that must be refused: exit 2, stderr starting with
/// `error:` and containing the file name and every text of `expect`, nothing claimed
/// written; an empty output directory stays empty (no .h5, no .csv, no temporary file), and
/// a directory holding tables of the same name keeps them byte for byte.
fn assert_refused(config_text: &str, expect: &[&str], what: &str) {
    let tmp = tempfile::tempdir().unwrap();
    let config = tmp.path().join(BAD_FILE);
    fs::write(&config, config_text).unwrap();
    let name = config_rhs(config_text, "name")
        .trim_matches('"')
        .to_string();

    let empty = tmp.path().join("out-empty");
    let previous = tmp.path().join("out-previous");
    fs::create_dir_all(&empty).unwrap();
    fs::create_dir_all(&previous).unwrap();
    let old: BTreeSet<String> = [format!("{name}.csv"), format!("{name}.h5")].into();
    for f in &old {
        fs::write(previous.join(f), SENTINEL).unwrap();
    }

    for out in [&empty, &previous] {
        let r = sweep(&config, out);
        r.expect_code(EXIT_BAD_INPUT);
        assert!(
            r.stderr.starts_with("error:"),
            "{what}: stderr does not start with `error:`:\n{}",
            r.stderr
        );
        for text in expect.iter().chain(&[BAD_FILE]) {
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
    let written = file_names(&empty);
    assert!(
        written.is_empty(),
        "{what}: files written into an empty output directory: {written:?}"
    );
    assert_eq!(
        file_names(&previous),
        old,
        "{what}: output directory changed"
    );
    for f in &old {
        assert_eq!(
            fs::read_to_string(previous.join(f)).unwrap(),
            SENTINEL,
            "{what}: {f} was overwritten"
        );
    }
}

#[test]
fn base_configs_of_the_bad_cases_are_valid_and_every_edit_applies() {
    // Otherwise a bad case could be refused for another reason than its edit, or (after a
    // change of the bundled configs) not be the case it claims to be.
    for base in [Base::Active, Base::Tilting] {
        let tmp = tempfile::tempdir().unwrap();
        let config = tmp.path().join("base.toml");
        fs::write(&config, base.text()).unwrap();
        let out = tmp.path().join("out");
        let r = sweep(&config, &out);
        r.expect_code(0);
        assert!(r.stdout.contains(", 0 failed"), "{base:?}:\n{}", r.stdout);
        written_table(&out);
    }
    for case in BAD_CASES {
        edited(case.what, case.base, case.edits);
    }
}

#[test]
fn hybrid_mode_with_zero_gains_is_accepted() {
    // The control case of "non-zero gains with mode = hybrid": the refusal is about the
    // gains, not the mode. Hybrid injection (static, from the spool's leakage) with the
    // gain axes at zero sweeps, and no row can be saturated (no gain).
    let text = edited(
        "hybrid, zero gains",
        Base::Active,
        &[
            ("mode = \"active\"", "mode = \"hybrid\""),
            (GAIN_P, "gain-p = [0.0]"),
            (GAIN_D, "gain-d = [0.0]"),
        ],
    );
    let tmp = tempfile::tempdir().unwrap();
    let config = tmp.path().join("hybrid.toml");
    fs::write(&config, text).unwrap();
    let out = tmp.path().join("out");
    let r = sweep(&config, &out);
    r.expect_code(0);
    assert!(r.stdout.contains(", 0 failed"), "{}", r.stdout);
    let (csv, _) = written_table(&out);
    let csv = Csv::read(&csv);
    assert!(!csv.rows.is_empty());
    for i in 0..csv.rows.len() {
        assert_eq!(csv.status(i), "ok", "row {i}");
    }
}

#[test]
fn bad_active_config_values_exit_2_naming_key_and_rule_and_write_nothing() {
    for case in BAD_CASES {
        let text = edited(case.what, case.base, case.edits);
        assert_refused(&text, case.expect, case.what);
    }
}

// ---------------------------------------------------------------------------------------
// Accepted although they should be refused (product not changed; reported).
// ---------------------------------------------------------------------------------------

#[test]
fn zero_frequency_ratio_with_active_lubrication_is_evaluated() {
    // As for passive pads, frequency ratio 0 is the limit w -> 0 (damping Im Z / w at
    // w = 1e-6): the sweep succeeds and no row fails.
    let text = edited(
        "frequency ratio 0",
        Base::Active,
        &[(
            "frequency-ratio = [0.5, 1.0, 2.0, 4.0]",
            "frequency-ratio = [0.0, 1.0]",
        )],
    );
    let tmp = tempfile::tempdir().unwrap();
    let config = tmp.path().join("zero.toml");
    fs::write(&config, text).unwrap();
    let out = tmp.path().join("out");
    run([
        OsStr::new("sweep"),
        config.as_os_str(),
        OsStr::new("-o"),
        out.as_os_str(),
        OsStr::new("--no-progress"),
    ])
    .expect_code(0);
    let csv = fs::read_to_string(out.join("active_tpjb_4pad_lbp.csv")).unwrap();
    for line in csv.lines().skip(1) {
        // The last two columns are status and table_id.
        let status = line.rsplit(',').nth(1).unwrap();
        assert!(status == "ok" || status == "saturated", "{line}");
    }
}

#[test]
fn orifice_reaching_past_the_pad_is_refused() {
    // Half the orifice (radius 1 mm) lies beyond the bearing's end at z = 24.75 mm of
    // 25 mm, or beyond the pad's leading edge 0.35 mm from its centre.
    for (what, edit, key) in [
        (
            "orifice past the bearing end",
            ("zbar = 0.0", "zbar = 0.99"),
            "active.orifices[0].zbar",
        ),
        (
            "orifice past the leading edge",
            ("position = 0.5", "position = 0.005"),
            "active.orifices[0].position",
        ),
    ] {
        let text = edited(what, Base::Active, &[edit]);
        assert_refused(&text, &[key], what);
    }
}
