//! Thrust-pad tables end to end (issue 13, "Configs and tables"): the bundled configs sweep
//! and write both files with the thrust columns and none of the journal ones, `info` and
//! `interp` read them, and bad input exits 2 naming the key, with no table written.

mod support;

use std::collections::HashMap;
use std::fs;
use std::path::Path;
use support::*;

fn config(name: &str) -> String {
    fs::read_to_string(repo_root().join("configs").join(name)).expect("bundled config")
}

/// The CSV at `path` as its header and rows of name -> field.
fn rows(path: &Path) -> (Vec<String>, Vec<HashMap<String, String>>) {
    let text = fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = split_csv_line(lines.next().unwrap());
    let rows = lines
        .map(|l| header.iter().cloned().zip(split_csv_line(l)).collect())
        .collect();
    (header, rows)
}

fn value(r: &HashMap<String, String>, name: &str) -> f64 {
    let f = r.get(name).unwrap_or_else(|| panic!("no column {name}"));
    number(f, name)
}

/// Sweep `text` (written as `<name>.toml`) into a fresh directory: the run and the directory.
fn sweep_text(text: &str, name: &str) -> (Run, tempfile::TempDir) {
    let tmp = tempfile::tempdir().unwrap();
    let cfg = tmp.path().join(format!("{name}.toml"));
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

/// The columns every thrust CSV has (issue 13), and journal columns it must not have.
const THRUST_COLUMNS: &[&str] = &[
    "speed_rpm",
    "load_n",
    "freq_ratio",
    "load_number",
    "hmin_m",
    "hpivot_m",
    "pmax_pa",
    "friction_power_w",
    "flow_in_m3_per_s",
    "kzz_n_per_m",
    "czz_n_s_per_m",
    "k_phix_phix_n_m_per_rad",
    "k_phiy_phiy_n_m_per_rad",
    "c_phix_phix_n_m_s_per_rad",
    "c_phiy_phiy_n_m_s_per_rad",
    "status",
];
const JOURNAL_COLUMNS: &[&str] = &[
    "sommerfeld",
    "eccentricity",
    "attitude_deg",
    "kxx",
    "cxx",
    "wfr",
    "mcrit",
    "kxx_n_per_m",
    "eccentricity_m",
];

/// The Newton tolerance of the load equilibrium (relative, on ln W): the load number of a
/// tilting pad on a rigid pivot is the same at every speed and load to about this.
const NEWTON: f64 = 1e-7;

#[test]
fn tilting_table_sweeps_and_reads() {
    let (r, tmp) = sweep_text(&config("thrust_8pad_tilting.toml"), "thrust_8pad_tilting");
    r.expect_code(0);
    let out = tmp.path().join("out");
    assert_eq!(
        file_names(&out),
        ["thrust_8pad_tilting.csv", "thrust_8pad_tilting.h5"]
            .iter()
            .map(|s| s.to_string())
            .collect()
    );
    let (header, rows) = rows(&out.join("thrust_8pad_tilting.csv"));
    for c in THRUST_COLUMNS {
        assert!(header.iter().any(|h| h == c), "missing column {c}");
    }
    for c in JOURNAL_COLUMNS {
        assert!(!header.iter().any(|h| h == c), "journal column {c}");
    }
    // 3 speeds x 3 loads x 3 frequency ratios.
    assert_eq!(rows.len(), 27);
    let first_number = value(&rows[0], "load_number");
    for (i, r) in rows.iter().enumerate() {
        assert_eq!(r["status"], "ok", "row {i}");
        for c in [
            "hmin_m",
            "hpivot_m",
            "pmax_pa",
            "friction_power_w",
            "flow_in_m3_per_s",
        ] {
            assert!(value(r, c) > 0.0, "row {i}: {c}");
        }
        assert!(
            value(r, "hmin_m") < value(r, "hpivot_m"),
            "row {i}: tilted pad"
        );
        // A tilting pad on a rigid pivot (isoviscous) has one dimensionless solution: its
        // load number does not depend on speed or load.
        let n = value(r, "load_number");
        assert!(
            (n - first_number).abs() <= NEWTON * first_number,
            "row {i}: load number {n} vs {first_number}"
        );
        // The collar is isotropic in tilt (8 equal pads).
        let (kx, ky) = (
            value(r, "k_phix_phix_n_m_per_rad"),
            value(r, "k_phiy_phiy_n_m_per_rad"),
        );
        assert!((kx - ky).abs() <= 1e-9 * kx, "row {i}: {kx} vs {ky}");
        assert!(value(r, "kzz_n_per_m") > 0.0 && value(r, "czz_n_s_per_m") > 0.0);
    }
    // Rows 0..3 are one point at three frequencies: statics equal, the condensed pad tilts
    // make kzz depend on the frequency.
    assert_eq!(rows[0]["hmin_m"], rows[1]["hmin_m"]);
    assert_ne!(rows[0]["kzz_n_per_m"], rows[1]["kzz_n_per_m"]);
    // At a fixed speed a heavier load thins the film and stiffens it.
    let (light, heavy) = (&rows[0], &rows[6]);
    assert_eq!(value(light, "speed_rpm"), value(heavy, "speed_rpm"));
    assert!(value(heavy, "load_n") > value(light, "load_n"));
    assert!(value(heavy, "hmin_m") < value(light, "hmin_m"));
    assert!(value(heavy, "kzz_n_per_m") > value(light, "kzz_n_per_m"));

    for file in ["thrust_8pad_tilting.h5", "thrust_8pad_tilting.csv"] {
        let info = run(["info".as_ref(), out.join(file).as_os_str()]);
        info.expect_code(0);
        for q in ["kzz_n_per_m", "hpivot_m", "speed_rpm", "load_n"] {
            assert!(
                info.stdout.contains(q),
                "{file}: info lacks {q}\n{}",
                info.stdout
            );
        }
        assert!(info.stdout.contains("failed points: 0 of 27") || file.ends_with(".csv"));
    }
    let info = run([
        "info".as_ref(),
        out.join("thrust_8pad_tilting.h5").as_os_str(),
    ]);
    for q in ["k_z_z", "k_phix_phiy", "c_phiy_z", "flow_outer_m3_per_s"] {
        assert!(info.stdout.contains(q), "HDF5 full matrices: no {q}");
    }
    // Interpolation at a table point returns the row.
    let interp = run([
        "interp".as_ref(),
        out.join("thrust_8pad_tilting.h5").as_os_str(),
        "--at".as_ref(),
        "speed_rpm=1500".as_ref(),
        "--at".as_ref(),
        "load_n=5000".as_ref(),
        "--at".as_ref(),
        "freq_ratio=0.5".as_ref(),
        "-q".as_ref(),
        "kzz_n_per_m".as_ref(),
    ]);
    interp.expect_code(0);
    let kzz = value(&rows[0], "kzz_n_per_m");
    let line = interp
        .stdout
        .lines()
        .find(|l| l.starts_with("kzz_n_per_m"))
        .expect("kzz line");
    let got: f64 = line.split_whitespace().nth(1).unwrap().parse().unwrap();
    assert!((got - kzz).abs() <= 1e-6 * kzz, "interp {got} vs row {kzz}");
}

#[test]
fn taper_land_coefficients_do_not_depend_on_frequency() {
    let (r, tmp) = sweep_text(
        &config("thrust_6pad_taper_land.toml"),
        "thrust_6pad_taper_land",
    );
    r.expect_code(0);
    let (_, rows) = rows(&tmp.path().join("out/thrust_6pad_taper_land.csv"));
    assert_eq!(rows.len(), 8);
    for pair in rows.chunks(2) {
        assert_eq!(pair[0]["status"], "ok");
        // Fixed pads: nothing to condense, the film's K and C hold at every frequency.
        for c in ["kzz_n_per_m", "czz_n_s_per_m", "k_phix_phix_n_m_per_rad"] {
            let (a, b) = (value(&pair[0], c), value(&pair[1], c));
            assert!((a - b).abs() <= 1e-12 * a.abs(), "{c}: {a} vs {b}");
        }
        // The land film is the minimum film of a taper-land pad.
        assert_eq!(pair[0]["hmin_m"], pair[0]["hpivot_m"]);
    }
}

#[test]
fn bad_input_exits_2_naming_the_key() {
    let base = config("thrust_8pad_tilting.toml");
    let pocket = |p: &str| {
        base.replacen(
            "pivot = \"point\" }",
            &format!("pivot = \"point\" }}\npockets = [{p}]"),
            1,
        )
    };
    let cases = [
        (
            base.replacen("pivot-radial = 0.5", "pivot-radial = 1.2", 1),
            "bearing.support.pivot-radial",
        ),
        (
            base.replacen("pivot-circumferential = 0.6", "pivot-circumferential = 0.0", 1),
            "bearing.support.pivot-circumferential",
        ),
        (
            base.replacen("outer-radius-m = 0.12", "outer-radius-m = 0.05", 1),
            "bearing.pads.outer-radius-m",
        ),
        (
            pocket("{ radial = [0.2, 1.1], circumferential = [0.3, 0.5], depth-m = 2e-4 }"),
            "bearing.pockets[0].radial",
        ),
        (
            pocket("{ radial = [0.2, 0.5], circumferential = [0.1, 0.4], depth-m = 2e-4 }, { radial = [0.4, 0.8], circumferential = [0.2, 0.5], depth-m = 2e-4 }"),
            "bearing.pockets",
        ),
        (
            base.replacen("viscosity-pa-s = 0.03", "viscosity-pa-s = 0.03\ndiameter-m = 0.2", 1),
            "operating.diameter-m",
        ),
        (
            base.replacen("frequency-ratio = [0.5, 1.0, 2.0]", "frequency-ratio = [0.0, 1.0]", 1),
            "sweep.frequency-ratio",
        ),
        (
            base.replacen("load-n = [5000.0, 20000.0, 50000.0]", "sommerfeld = [0.1]", 1),
            "sweep.sommerfeld",
        ),
        (
            base.replacen("grid = {", "error-estimate = true\ngrid = {", 1),
            "solver.error-estimate",
        ),
    ];
    for (text, key) in cases {
        assert_ne!(text, base, "{key}: the edit did not apply");
        let (r, tmp) = sweep_text(&text, "bad");
        r.expect_code(2).expect_stderr(&[key]);
        let out = tmp.path().join("out");
        assert!(
            !out.exists() || file_names(&out).is_empty(),
            "{key}: a table was written"
        );
    }
}

/// The golden thrust tables are reproduced, and the check can fail: `compare` reports kzz of
/// one row off by 1 %.
#[test]
fn golden_thrust_tables_are_reproduced_and_a_perturbation_is_reported() {
    let golden = repo_root().join("tables/golden");
    for stem in [
        "thrust_8pad_tilting",
        "thrust_6pad_taper_land",
        "thrust_6pad_jacking_hybrid",
    ] {
        let (r, tmp) = sweep_text(&config(&format!("{stem}.toml")), stem);
        r.expect_code(0);
        let out = tmp.path().join("out");
        for ext in ["csv", "h5"] {
            let c = run([
                "compare".as_ref(),
                golden.join(format!("{stem}.{ext}")).as_os_str(),
                out.join(format!("{stem}.{ext}")).as_os_str(),
            ]);
            c.expect_code(0);
            assert!(c.stdout.starts_with("tables match"), "{}", c.stdout);
        }
        // kzz of row 1 times 1.01 (the table_id column dropped: it no longer matches).
        let text = fs::read_to_string(golden.join(format!("{stem}.csv"))).unwrap();
        let mut lines: Vec<Vec<String>> = text
            .lines()
            .map(|l| {
                let mut f = split_csv_line(l);
                f.pop();
                f
            })
            .collect();
        let k = lines[0].iter().position(|h| h == "kzz_n_per_m").unwrap();
        let kzz = number(&lines[2][k], "kzz");
        lines[2][k] = format!("{:?}", kzz * 1.01);
        let perturbed = tmp.path().join("perturbed.csv");
        let body: Vec<String> = lines.iter().map(|f| f.join(",")).collect();
        fs::write(&perturbed, body.join("\n") + "\n").unwrap();
        let c = run([
            "compare".as_ref(),
            golden.join(format!("{stem}.csv")).as_os_str(),
            perturbed.as_os_str(),
        ]);
        c.expect_code(1);
        assert!(
            c.stdout.contains("1 value differs in kzz_n_per_m")
                && c.stdout.contains("kzz_n_per_m at row 1"),
            "{stem}: {}",
            c.stdout
        );
    }
}

/// Centrally pivoted flat pads carry no load: every point fails with the solver's reason,
/// the sweep goes on, and the table keeps its columns (NaN values).
#[test]
fn central_pivot_fails_every_point_with_the_reason_and_keeps_the_columns() {
    let text = config("thrust_8pad_tilting.toml").replacen(
        "pivot-circumferential = 0.6",
        "pivot-circumferential = 0.5",
        1,
    );
    let (r, tmp) = sweep_text(&text, "central");
    r.expect_code(0);
    assert!(
        r.stdout.contains("27 failed") || r.stdout.contains("9 failed"),
        "{}",
        r.stdout
    );
    let (header, rows) = rows(&tmp.path().join("out/thrust_8pad_tilting.csv"));
    for c in THRUST_COLUMNS {
        assert!(header.iter().any(|h| h == c), "missing column {c}");
    }
    for r in &rows {
        assert!(r["status"].contains("carry no load"), "{}", r["status"]);
        assert!(value(r, "kzz_n_per_m").is_nan());
    }
}

/// The jacking/hybrid config: rows at rest (speed 0) are hydrostatic with the pads held
/// level (pitch 0, hmin = hpivot), no load number or frequency ratio (NaN), no friction
/// power, the pocket below its supply and fed by it; rows at speed have a load number and
/// tilted pads; a heavier load than the pockets lift at rest fails its row with the lift-off
/// supply pressure; fed-pocket rules exit 2 naming the key.
#[test]
fn jacking_table_has_rest_and_hybrid_rows() {
    let text = config("thrust_6pad_jacking_hybrid.toml");
    let (r, tmp) = sweep_text(&text, "jack");
    r.expect_code(0);
    let (header, table) = rows(&tmp.path().join("out/thrust_6pad_jacking_hybrid.csv"));
    for c in ["flow_supply_m3_per_s", "pocket_pressure_pa", "frequency_hz"] {
        assert!(header.iter().any(|h| h == c), "no column {c}");
    }
    for row in &table {
        assert_eq!(row["status"], "ok");
        let rest = value(row, "speed_rpm") == 0.0;
        if rest {
            assert!(value(row, "load_number").is_nan() && value(row, "freq_ratio").is_nan());
            assert_eq!(value(row, "pitch_rad"), 0.0);
            assert_eq!(row["hmin_m"], row["hpivot_m"]);
            assert_eq!(value(row, "friction_power_w"), 0.0);
            let p = value(row, "pocket_pressure_pa");
            assert!(p > 0.0 && p < 2.0e6 && value(row, "flow_supply_m3_per_s") > 0.0);
        } else {
            assert!(value(row, "load_number") > 0.0 && value(row, "pitch_rad") > 0.0);
        }
        assert!(value(row, "kzz_n_per_m") > 0.0 && value(row, "czz_n_s_per_m") > 0.0);
    }
    let heavy = text.replacen(
        "load-n = [4000.0, 10000.0]",
        "load-n = [4000.0, 20000.0]",
        1,
    );
    let (r, tmp) = sweep_text(&heavy, "heavy");
    r.expect_code(0);
    let (_, heavy_rows) = rows(&tmp.path().join("out/thrust_6pad_jacking_hybrid.csv"));
    let failed: Vec<_> = heavy_rows.iter().filter(|r| r["status"] != "ok").collect();
    assert_eq!(failed.len(), 2, "the 20 kN rows at rest (two frequencies)");
    for f in failed {
        assert_eq!(value(f, "speed_rpm"), 0.0);
        assert!(f["status"].contains("needs a supply of"), "{}", f["status"]);
    }
    let cases = [
        (
            text.replacen(", restrictor = { type = \"capillary\", diameter-m = 0.8e-3, length-m = 0.05 }", "", 1),
            "bearing.pockets[0].restrictor",
        ),
        (
            text.replacen("length-m = 0.05", "length-m = -0.05", 1),
            "bearing.pockets[0].restrictor.length-m",
        ),
        (
            text.replacen("frequency-hz = [25.0, 50.0]", "frequency-ratio = [1.0]", 1),
            "sweep.frequency-hz",
        ),
        (
            text.replacen("type = \"capillary\", diameter-m = 0.8e-3, length-m = 0.05", "type = \"orifice\", diameter-m = 0.5e-3, discharge-coefficient = 0.7", 1),
            "operating.density-kg-m3",
        ),
        (
            text.replacen(", supply-pressure-pa = 2.0e6, restrictor = { type = \"capillary\", diameter-m = 0.8e-3, length-m = 0.05 }", "", 1),
            "operating.speed-rpm",
        ),
    ];
    for (bad, key) in cases {
        assert_ne!(bad, text, "{key}: the edit did not apply");
        let (r, tmp) = sweep_text(&bad, "bad");
        r.expect_code(2).expect_stderr(&[key]);
        let out = tmp.path().join("out");
        assert!(
            !out.exists() || file_names(&out).is_empty(),
            "{key}: a table was written"
        );
    }
}
