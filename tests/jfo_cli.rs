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
            active_lobed_jfo(),
            vec![
                "solver.cavitation",
                "not validated yet for the lands of a grooved or lobed bearing with [active] (locked pads)",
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

/// The active four-lobe bearing of tests/active_cli (its lands as locked pads) with JFO.
fn active_lobed_jfo() -> String {
    let example = with_jfo("active_tpjb_4pad_lbp.toml");
    let tail = &example[example.find("[operating]").unwrap()..];
    format!(
        "[bearing]\ntype = \"lobed\"\nlength-to-diameter = 0.5\ngrooves = {{ count = 4, width-deg = 10.0, first-center-deg = 0.0 }}\nlobes = {{ preload = 0.25, offset = 0.5 }}\n\n{tail}"
    )
}

/// The CSV at `path`: header and rows.
fn read_csv(path: &std::path::Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = split_csv_line(lines.next().unwrap());
    (header, lines.map(split_csv_line).collect())
}

/// Every row of the JFO table `jfo` (status ok or saturated, every numeric value finite) whose
/// Sommerfeld number is in `equal_at` has the coefficients, eccentricity and attitude of the
/// Swift-Stieber golden's row with the same axis values, within 1e-8 of the row's largest
/// coefficient (eccentricity 1e-8, attitude 1e-6 deg): where no film re-forms inside a pad,
/// JFO and Swift-Stieber solve the same discrete problem (two Newton runs to 1e-7).
fn check_against_golden(jfo: &std::path::Path, golden: &str, equal_at: &[f64]) -> usize {
    let (h, rows) = read_csv(jfo);
    let (hg, grows) = read_csv(&repo_root().join("tables/golden").join(golden));
    let col = |h: &[String], n: &str| h.iter().position(|c| c == n).unwrap();
    let status = col(&h, "status");
    let coef = ["kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy"];
    let keys: Vec<String> = [
        "sommerfeld",
        "supply_pressure",
        "gain_pressure",
        "gain_p",
        "gain_d",
        "freq_ratio",
    ]
    .iter()
    .filter(|k| h.contains(&k.to_string()))
    .map(|k| k.to_string())
    .collect();
    let mut compared = 0;
    for r in &rows {
        assert!(r[status] == "ok" || r[status] == "saturated", "row {r:?}");
        for (c, v) in h.iter().zip(r) {
            if let Ok(x) = v.parse::<f64>() {
                assert!(
                    x.is_finite() || c == "mcrit" || c == "wfr",
                    "{c} = {x} in {r:?}"
                );
            }
        }
        let s: f64 = r[col(&h, "sommerfeld")].parse().unwrap();
        if !equal_at.contains(&s) {
            continue;
        }
        let g = grows
            .iter()
            .find(|g| {
                keys.iter().all(|k| {
                    let a: f64 = r[col(&h, k)].parse().unwrap();
                    let b: f64 = g[col(&hg, k)].parse().unwrap();
                    (a - b).abs() <= 1e-12 * a.abs()
                })
            })
            .expect("golden row with the same axes");
        let v =
            |row: &[String], hh: &[String], n: &str| -> f64 { row[col(hh, n)].parse().unwrap() };
        let scale = coef.iter().fold(0.0f64, |m, n| m.max(v(g, &hg, n).abs()));
        for n in coef {
            let d = (v(r, &h, n) - v(g, &hg, n)).abs();
            assert!(d < 1e-8 * scale, "{n}: {d:e} of {scale:e} at {r:?}");
        }
        assert!((v(r, &h, "eccentricity") - v(g, &hg, "eccentricity")).abs() < 1e-8);
        assert!((v(r, &h, "attitude_deg") - v(g, &hg, "attitude_deg")).abs() < 1e-6);
        compared += 1;
    }
    compared
}

/// Issue 14: the active tilting-pad examples run with jfo. `active_tpjb_4pad_lbp.toml` at
/// S 2 and 1 (the three supply pressures, every gain and frequency; S 0.5 at 5 and 10 MPa has
/// no JFO equilibrium found, docs/jfo-tilting-pad.md) and `active_tpjb_4pad_chamber.toml` as
/// bundled: exit 0, no failed point, finite rows, and where no film re-forms inside a pad the
/// coefficients of the Swift-Stieber goldens.
#[test]
fn the_active_tilting_pad_configs_run_with_jfo() {
    let lbp = with_jfo("active_tpjb_4pad_lbp.toml").replacen(
        "sommerfeld = [2.0, 1.0, 0.5]",
        "sommerfeld = [2.0, 1.0]",
        1,
    );
    let chamber = with_jfo("active_tpjb_4pad_chamber.toml");
    for (text, name, equal_at, rows) in [
        (lbp, "active_tpjb_4pad_lbp", vec![2.0, 1.0], 336),
        (chamber, "active_tpjb_4pad_chamber", vec![1.5, 0.8], 96),
    ] {
        let (r, tmp) = sweep_text(&text);
        r.expect_code(0);
        assert!(
            r.stdout.contains(", 0 failed"),
            "{name}: stdout:\n{}",
            r.stdout
        );
        let csv = tmp.path().join("out").join(format!("{name}.csv"));
        let n = check_against_golden(&csv, &format!("{name}.csv"), &equal_at);
        assert_eq!(n, rows, "{name}: rows compared");
    }
}

/// The bundled JFO active example (`configs/active_tpjb_4pad_lbp_jfo.toml`) sweeps with no
/// failure and equals its golden; at S 2 and 1 its rows are the Swift-Stieber golden's.
#[test]
fn the_active_jfo_example_equals_its_golden() {
    let (r, tmp) = sweep_text(&config("active_tpjb_4pad_lbp_jfo.toml"));
    r.expect_code(0);
    assert!(r.stdout.contains(", 0 failed"), "stdout:\n{}", r.stdout);
    let csv = tmp.path().join("out").join("active_tpjb_4pad_lbp_jfo.csv");
    let golden = repo_root().join("tables/golden/active_tpjb_4pad_lbp_jfo.csv");
    run(["compare".as_ref(), golden.as_os_str(), csv.as_os_str()]).expect_code(0);
    let n = check_against_golden(&csv, "active_tpjb_4pad_lbp.csv", &[2.0, 1.0]);
    assert_eq!(n, 48);
}
