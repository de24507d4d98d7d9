//! `solver.cavitation = "jfo"` end to end (issue 14): the bundled JFO table sweeps, `info`
//! reads it (the cavitation attribute with its coefficient convention, the lands' cavity
//! datasets), and the configs JFO does not support yet exit 2 naming the key and the reason,
//! with no table written.

mod support;

use std::fs;
use support::*;

fn config(name: &str) -> String {
    fs::read_to_string(repo_root().join("configs").join(name)).expect("bundled config")
}

/// `sweep` of `text` into a fresh directory: the run and the directory (`out` inside it).
fn sweep_text(text: &str) -> (Run, tempfile::TempDir) {
    let tmp = tempfile::tempdir().unwrap();
    let cfg = tmp.path().join("case.toml");
    fs::write(&cfg, text).unwrap();
    let out = tmp.path().join("out");
    let r = run([
        "sweep".as_ref(),
        cfg.as_os_str(),
        "-o".as_ref(),
        out.as_os_str(),
        "--no-progress".as_ref(),
    ]);
    (r, tmp)
}

/// A bundled config with its cavitation model set to JFO.
fn with_jfo(name: &str) -> String {
    let text = config(name);
    let from = "cavitation = \"reynolds\"";
    assert!(text.contains(from), "{name}: no {from}");
    text.replacen(from, "cavitation = \"jfo\"", 1)
}

#[test]
fn jfo_table_sweeps_and_info_reads_it() {
    let (r, tmp) = sweep_text(&config("lund_thomsen_ld05_jfo.toml"));
    r.expect_code(0);
    assert!(r.stdout.contains(", 0 failed"), "stdout:\n{}", r.stdout);
    let out = tmp.path().join("out");
    let csv = out.join("lund_thomsen_ld05_jfo.csv");
    let text = fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header = split_csv_line(lines.next().unwrap());
    let status = header.iter().position(|h| h == "status").unwrap();
    let rows: Vec<Vec<String>> = lines.map(split_csv_line).collect();
    assert_eq!(rows.len(), 15, "5 points x 3 frequencies");
    assert!(rows.iter().all(|r| r[status] == "ok"));
    let info = run([
        "info".as_ref(),
        out.join("lund_thomsen_ld05_jfo.h5").as_os_str(),
    ]);
    info.expect_code(0);
    for text in [
        "jfo (mass-conserving",
        "K = Re Z, B = Im Z / (w / Omega)",
        "cavity_start_deg_1",
        "cavity_end_deg_2",
        "film_fraction_out_1",
        "flow_out_2",
    ] {
        assert!(
            info.stdout.contains(text),
            "info lacks {text:?}:\n{}",
            info.stdout
        );
    }
}

#[test]
fn unsupported_jfo_configs_exit_2_naming_the_key_and_write_nothing() {
    let three_lobe_at_rest = config("three_lobe_ld05.toml")
        .replacen("cavitation = \"reynolds\"", "cavitation = \"jfo\"", 1)
        .replacen(
            "frequency-ratio = [0.5, 1.0, 2.0]",
            "frequency-ratio = [0.0, 1.0]",
            1,
        );
    let cases = [
        (
            with_jfo("plain_ld1.toml"),
            vec!["solver.cavitation", "ungrooved 360-degree", "supply"],
        ),
        (
            with_jfo("multirecess_active.toml"),
            vec!["solver.cavitation", "not yet with active pockets"],
        ),
        (
            with_jfo("active_tpjb_4pad_lbp.toml"),
            vec![
                "solver.cavitation",
                "not implemented yet for active lubrication ([active])",
            ],
        ),
        (
            three_lobe_at_rest,
            vec![
                "sweep.frequency-ratio",
                "0 with solver.cavitation = \"jfo\"",
                "positive",
            ],
        ),
    ];
    for (text, expect) in cases {
        let (r, tmp) = sweep_text(&text);
        r.expect_code(EXIT_BAD_INPUT);
        r.expect_stderr(&expect);
        let out = tmp.path().join("out");
        assert!(
            !out.exists() || file_names(&out).is_empty(),
            "files written: {:?}",
            file_names(&out)
        );
    }
}

#[test]
fn the_bundled_fixed_geometry_grooved_configs_run_with_jfo() {
    // Issue 14: the fixed-geometry examples with a supply run with jfo (coarse grids here).
    for name in ["three_lobe_ld05.toml", "grooved_ld05_speed_load.toml"] {
        let text = with_jfo(name);
        let text = coarse_grid(&text);
        let (r, _tmp) = sweep_text(&text);
        r.expect_code(0);
        assert!(
            r.stdout.contains(", 0 failed"),
            "{name}: stdout:\n{}",
            r.stdout
        );
    }
}

/// `text` with its `grid = { ... }` line replaced by a 40 x 10 grid.
fn coarse_grid(text: &str) -> String {
    text.lines()
        .map(|l| {
            if l.trim_start().starts_with("grid = {") {
                "grid = { circumferential = 40, axial = 10 }".to_string()
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
        + "\n"
}
