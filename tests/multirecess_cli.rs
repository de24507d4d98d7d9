//! The multirecess family end to end (issue 12): bad input exits 2 naming the key and the
//! rule with no table written; the bundled tables at rest and at speed hold finite rows
//! (at rest `flow_in` is NaN, undefined) whose physical and dimensionless columns agree,
//! with the per-recess columns.

mod support;

use std::collections::HashMap;
use std::fs;
use std::path::Path;
use support::*;

fn config(name: &str) -> String {
    fs::read_to_string(repo_root().join("configs").join(name)).expect("bundled config")
}

/// The CSV at `path` as rows of name -> field.
fn rows(path: &Path) -> Vec<HashMap<String, String>> {
    let text = fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = split_csv_line(lines.next().unwrap());
    lines
        .map(|l| header.iter().cloned().zip(split_csv_line(l)).collect())
        .collect()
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

#[test]
fn bad_input_exits_2_naming_the_key_and_the_rule() {
    let base = config("multirecess_capillary_hybrid.toml");
    let cases = [
        (
            "arc-deg = 60.0",
            "arc-deg = 95.0",
            "bearing.recesses.arc-deg",
            "overlap or leave no land",
        ),
        (
            "design-pressure-ratio = 0.5",
            "design-pressure-ratio = 1.5",
            "bearing.restrictor.design-pressure-ratio",
            "must lie in (0, 1)",
        ),
        (
            r#"restrictor = { type = "capillary", design-pressure-ratio = 0.5 }"#,
            r#"restrictor = { type = "orifice", diameter-m = 1.0e-3, discharge-coefficient = 0.6 }"#,
            "operating.density-kg-m3",
            "needs the lubricant density",
        ),
    ];
    for (from, to, key, rule) in cases {
        assert!(base.contains(from), "{from}");
        let (r, tmp) = sweep_text(&base.replacen(from, to, 1), "bad");
        r.expect_code(2).expect_stderr(&[key, rule]);
        assert!(!tmp.path().join("out").exists() || file_names(&tmp.path().join("out")).is_empty());
    }
}

/// Relative agreement of two numbers that must be equal up to round-off.
fn same(a: f64, b: f64, what: &str) {
    close(a, b, 1e-12, what);
}

fn close(a: f64, b: f64, tol: f64, what: &str) {
    assert!(
        (a - b).abs() <= tol * a.abs().max(b.abs()),
        "{what}: {a} vs {b}"
    );
}

/// The equilibrium carries the axis load to the Newton tolerance (1e-8 relative): the
/// dimensional columns scale by the load the film carries, the axis is the target.
const NEWTON: f64 = 1e-8;

#[test]
fn at_rest_the_table_is_physical_and_finite() {
    let (r, tmp) = sweep_text(&config("multirecess_capillary_hydrostatic.toml"), "rest");
    r.expect_code(0);
    let rows = rows(&tmp.path().join("out/multirecess_capillary_hydrostatic.csv"));
    assert_eq!(rows.len(), 4);
    let c = 1.0e-4;
    for r in &rows {
        assert_eq!(r["status"], "ok");
        // Zero by their definitions at Omega = 0.
        for name in ["sommerfeld", "cxx", "cyy", "friction", "friction_power_w"] {
            assert_eq!(value(r, name), 0.0, "{name}");
        }
        let w = value(r, "load_n");
        assert!(w > 0.0);
        same(value(r, "kxx") * w / c, value(r, "kxx_n_per_m"), "kxx");
        same(
            value(r, "eccentricity") * c,
            value(r, "eccentricity_m"),
            "e",
        );
        assert!(value(r, "cxx_n_s_per_m") > 0.0, "squeeze damping at rest");
        // No cross-coupling at rest on the symmetric layout: no whirl threshold.
        assert_eq!(value(r, "wfr"), 0.0);
        assert_eq!(r["mcrit"], "inf");
        // flow_in = Q / (R C N L) is undefined at rest: NaN in a valid row (the finite-row
        // guard exempts it at rest); the supply flow is the physical column.
        assert!(value(r, "flow_in").is_nan(), "flow_in {}", r["flow_in"]);
        same(
            value(r, "flow_in_m3_per_s"),
            value(r, "supply_flow_m3_per_s"),
            "flow_in_m3_per_s",
        );
        let q: f64 = (1..=4)
            .map(|k| value(r, &format!("recess_flow_{k}_m3_per_s")))
            .sum();
        same(q, value(r, "supply_flow_m3_per_s"), "supply flow");
        same(2.0e6 * q, value(r, "pumping_power_w"), "pumping power");
    }
    // The journal moves towards recess 1 (along x): its pressure rises, the opposite falls.
    let r = &rows[2];
    assert!(value(r, "recess_pressure_1_pa") > 1.0e6 && value(r, "recess_pressure_3_pa") < 1.0e6);
}

#[test]
fn at_speed_physical_and_dimensionless_columns_agree() {
    let (r, tmp) = sweep_text(&config("multirecess_capillary_hybrid.toml"), "hybrid");
    r.expect_code(0);
    let rows = rows(&tmp.path().join("out/multirecess_capillary_hybrid.csv"));
    assert_eq!(rows.len(), 2 * 2 * 2 * 3);
    let (c, d, mu) = (1.0e-4, 0.1, 0.02);
    for r in &rows {
        assert_eq!(r["status"], "ok");
        let (w, rpm) = (value(r, "load_n"), value(r, "speed_rpm"));
        let omega = rpm * std::f64::consts::PI / 30.0;
        let s = mu * rpm / 60.0 * d * d * (0.5 * d / c).powi(2) / w;
        assert!((value(r, "sommerfeld") / s - 1.0).abs() < 1e-8, "S");
        close(
            value(r, "cxy") * w / (c * omega),
            value(r, "cxy_n_s_per_m"),
            NEWTON,
            "cxy",
        );
        close(
            value(r, "kxx") * w / c,
            value(r, "kxx_n_per_m"),
            NEWTON,
            "kxx",
        );
        let q = value(r, "supply_flow_m3_per_s");
        same(
            value(r, "supply_pressure") * q,
            value(r, "pumping_power_w"),
            "pumping power",
        );
        same(
            q,
            value(r, "flow_in_m3_per_s"),
            "flow_in is the supply flow",
        );
        assert!(value(r, "friction_power_w") > 0.0);
    }
}

/// `rotation = "y-to-x"`: the orifice bearing (recesses at 45 + 90 k deg, a layout that is
/// its own mirror image) turning the other way is the mirror image of the table turning
/// from x to y: attitude and cross terms change sign, the rest is equal, and recess k of
/// the config takes the values of the recess at its mirror angle (1 <-> 4, 2 <-> 3).
#[test]
fn turning_the_other_way_mirrors_the_table_and_the_recesses() {
    let text = config("multirecess_orifice.toml");
    let (r, a) = sweep_text(&text, "x");
    r.expect_code(0);
    let mirrored = text.replacen(
        "density-kg-m3 = 870.0",
        "density-kg-m3 = 870.0\nrotation = \"y-to-x\"",
        1,
    );
    let (r, b) = sweep_text(&mirrored, "y");
    r.expect_code(0);
    let xa = rows(&a.path().join("out/multirecess_orifice.csv"));
    let xb = rows(&b.path().join("out/multirecess_orifice.csv"));
    assert_eq!(xa.len(), xb.len());
    for (p, q) in xa.iter().zip(&xb) {
        for (name, sign) in [
            ("attitude_deg", -1.0),
            ("kxy", -1.0),
            ("cyx", -1.0),
            ("kxx", 1.0),
            ("cyy", 1.0),
            ("eccentricity", 1.0),
            ("mcrit", 1.0),
        ] {
            close(sign * value(p, name), value(q, name), 1e-7, name);
        }
        for (k, j) in [(1, 4), (2, 3), (3, 2), (4, 1)] {
            let name = |k: usize| format!("recess_pressure_{k}_pa");
            close(value(p, &name(j)), value(q, &name(k)), 1e-7, &name(k));
        }
    }
}

/// The bundled table over a speed axis through 0: exit 0, the rows at rest with physical
/// coefficients that change with the frequency (compressibility) and NaN where a group
/// divides by the speed; a speed axis through 0 of another family exits 2 naming the key.
#[test]
fn a_speed_axis_through_zero_is_hydrostatic_at_zero() {
    let text = config("multirecess_rest_and_running.toml");
    let (r, tmp) = sweep_text(&text, "multirecess_rest_and_running");
    r.expect_code(0);
    let rows = rows(&tmp.path().join("out/multirecess_rest_and_running.csv"));
    let rest: Vec<_> = rows
        .iter()
        .filter(|r| value(r, "speed_rpm") == 0.0)
        .collect();
    assert_eq!(rest.len(), 6);
    for r in &rest {
        assert_eq!(r["status"], "ok");
        assert!(value(r, "freq_ratio").is_nan() && value(r, "flow_in").is_nan());
        for c in [
            "kxx_n_per_m",
            "kyy_n_per_m",
            "cxx_n_s_per_m",
            "cyy_n_s_per_m",
        ] {
            assert!(value(r, c) > 0.0, "{c}");
        }
        // K = k C / W of the row's frequency (W the load the film carries: the axis load to
        // the Newton tolerance).
        let k = value(r, "kxx") * value(r, "load_n") / 1.0e-4;
        close(k, value(r, "kxx_n_per_m"), NEWTON, "kxx vs kxx_n_per_m");
    }
    // 500 Hz against 0 Hz of the first load: the trapped recess oil stiffens the bearing.
    assert!(value(rest[2], "kxx_n_per_m") > 1.5 * value(rest[0], "kxx_n_per_m"));
    for r in rows.iter().filter(|r| value(r, "speed_rpm") > 0.0) {
        assert!(value(r, "freq_ratio").is_finite() && value(r, "flow_in") > 0.0);
    }
    let other = config("grooved_ld05_speed_load.toml");
    let from = other
        .lines()
        .find(|l| l.starts_with("speed-rpm = ["))
        .expect("a speed axis")
        .to_string();
    let (r, tmp) = sweep_text(&other.replace(&from, "speed-rpm = [0.0, 1000.0]"), "bad");
    r.expect_code(2)
        .expect_stderr(&["sweep.speed-rpm", "only a multirecess bearing runs at rest"]);
    assert!(!tmp.path().join("out").exists() || file_names(&tmp.path().join("out")).is_empty());
}

/// The value of `key = [[...], ...]` in an exported ROSS TOML: the rows of the matrix.
fn ross_matrix(text: &str, key: &str) -> Vec<Vec<f64>> {
    let line = text
        .lines()
        .find(|l| l.starts_with(&format!("{key} = ")))
        .unwrap_or_else(|| panic!("no {key} in the export"));
    let body = line.split_once(" = ").unwrap().1.trim();
    body.trim_start_matches("[[")
        .trim_end_matches("]]")
        .split("], [")
        .map(|row| row.split(", ").map(|v| v.parse().unwrap()).collect())
        .collect()
}

/// The ROSS export of a table over a speed axis through 0 (issue 12): the speed 0 is kept
/// (the rows at rest carry physical coefficients at their excitation frequencies), and the
/// exported coefficients at rest are the table's, in ROSS's frame (kxx_ross = kyy_table,
/// cxx_ross = cyy_table). A table over freq_ratio refuses speed 0, naming why.
#[test]
fn a_table_through_rest_exports_to_ross_with_its_rows_at_rest() {
    let text = config("multirecess_rest_and_running.toml");
    let (r, tmp) = sweep_text(&text, "multirecess_rest_and_running");
    r.expect_code(0);
    let table = tmp.path().join("out/multirecess_rest_and_running.h5");
    let out = tmp.path().join("ross.toml");
    let args = |load: &str, out: &Path| {
        vec![
            "export".into(),
            "ross".into(),
            table.clone().into_os_string(),
            "--load-n".into(),
            load.into(),
            "-o".into(),
            out.as_os_str().to_owned(),
        ]
    };
    run(args("2000", &out)).expect_code(0);
    let ross = fs::read_to_string(&out).unwrap();
    assert!(ross.contains("speed = [0.0, "), "{ross}");
    let csv = rows(&tmp.path().join("out/multirecess_rest_and_running.csv"));
    let rest: Vec<_> = csv
        .iter()
        .filter(|r| value(r, "speed_rpm") == 0.0 && value(r, "load_n") == 2000.0)
        .collect();
    assert_eq!(rest.len(), 3);
    let kxx = ross_matrix(&ross, "kxx");
    let cxx = ross_matrix(&ross, "cxx");
    for (fi, r) in rest.iter().enumerate() {
        close(kxx[0][fi], value(r, "kyy_n_per_m"), 1e-12, "kxx at rest");
        close(cxx[0][fi], value(r, "cyy_n_s_per_m"), 1e-12, "cxx at rest");
    }
    let other = tmp.path().join("ross_ratio.toml");
    let grooved = config("grooved_ld05_speed_load.toml")
        .replace("frequency-hz = [50.0]", "frequency-ratio = [0.5, 1.0]");
    let (r, gtmp) = sweep_text(&grooved, "grooved_ld05_speed_load");
    r.expect_code(0);
    run([
        "export".as_ref(),
        "ross".as_ref(),
        gtmp.path()
            .join("out/grooved_ld05_speed_load.h5")
            .as_os_str(),
        "--speed-rpm".as_ref(),
        "0,1000".as_ref(),
        "--load-n".as_ref(),
        "2000".as_ref(),
        "-o".as_ref(),
        other.as_os_str(),
    ])
    .expect_code(2)
    .expect_stderr(&["speed 0 rpm", "freq_ratio"]);
}
