//! Round trips of the CSV and HDF5 writers and readers, `compare`, and `write_atomically`.
//!
//! The sample table is eccentricity (3) x freq_ratio (2), with one failed point (NaN
//! values and a status containing a comma, which the CSV writer must quote), an infinite
//! `mcrit`, and values whose shortest decimal form is long (0.1 + 0.2) or tiny.

use std::path::{Path, PathBuf};

use tablegen::compare::{compare, Tol, Tolerances};
use tablegen::io::{
    read_csv, read_flat, read_hdf5, read_hdf5_table, write_atomically, write_csv, write_hdf5,
    IoError,
};
use tablegen::{Axis, FlatTable, Quantity, Table};

const FAILED: &str = "equilibrium: Newton did not converge, residual 1.2e-3 after 50 iterations";

fn axis(name: &str, description: &str, values: &[f64]) -> Axis {
    Axis {
        name: name.into(),
        unit: "1".into(),
        description: description.into(),
        values: values.to_vec(),
    }
}

fn quantity(name: &str, unit: &str, description: &str, values: &[f64]) -> Quantity {
    Quantity {
        name: name.into(),
        unit: unit.into(),
        description: description.into(),
        values: values.to_vec(),
    }
}

/// Point (eccentricity index i, freq_ratio index j) has flat index 2 i + j; point 5
/// (eccentricity 0.8, freq_ratio 1) failed.
fn sample_table() -> Table {
    let nan = f64::NAN;
    Table {
        name: "plain_sample".into(),
        axes: vec![
            axis("eccentricity", "e/C", &[0.2, 0.5, 0.8]),
            axis("freq_ratio", "excitation / running speed", &[0.5, 1.0]),
        ],
        quantities: vec![
            quantity(
                "attitude_deg",
                "deg",
                "angle from the load line to the line of centres",
                &[74.1, 74.1, 56.8, 56.8, 35.4, nan],
            ),
            quantity(
                "kxx",
                "1",
                "k C / W",
                &[1.234, 1.5, 0.1 + 0.2, 2.75, 1e-300, nan],
            ),
            quantity(
                "kxy",
                "1",
                "k C / W, force along x per displacement along y",
                &[-3.5, 4.0, -0.0, 12.25, 6.02e23, nan],
            ),
            quantity(
                "mcrit",
                "1",
                "critical mass",
                &[f64::INFINITY, 10.5, 3.25, 2.0, 1.0 / 3.0, nan],
            ),
        ],
        status: vec![
            "ok".into(),
            "ok".into(),
            "ok".into(),
            "ok".into(),
            "ok".into(),
            FAILED.into(),
        ],
        csv_columns: vec![
            "eccentricity".into(),
            "attitude_deg".into(),
            "freq_ratio".into(),
            "kxx".into(),
            "kxy".into(),
            "mcrit".into(),
        ],
        attributes: vec![
            (
                "config".into(),
                "[bearing]\ntype = \"plain\"\nlength-to-diameter = 0.5\n".into(),
            ),
            ("tool_version".into(), "bearing-tables 0.1.0".into()),
            (
                "frame".into(),
                "x along the static load (downward), y horizontal".into(),
            ),
        ],
    }
}

/// Equal values, NaN equal to NaN, and -0.0 distinct from 0.0.
fn same_f64(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len()
        && a.iter()
            .zip(b)
            .all(|(x, y)| (x.is_nan() && y.is_nan()) || x.to_bits() == y.to_bits())
}

fn assert_flat_eq(got: &FlatTable, want: &FlatTable, what: &str) {
    let names = |t: &FlatTable| t.columns.iter().map(|(n, _)| n.clone()).collect::<Vec<_>>();
    assert_eq!(names(got), names(want), "{what}: column names");
    for ((name, g), (_, w)) in got.columns.iter().zip(&want.columns) {
        assert!(
            same_f64(g, w),
            "{what}: column {name}: got {g:?}, want {w:?}"
        );
    }
    assert_eq!(got.status, want.status, "{what}: status");
}

fn assert_table_eq(got: &Table, want: &Table) {
    assert_eq!(got.name, want.name);
    assert_eq!(got.axes.len(), want.axes.len());
    for (g, w) in got.axes.iter().zip(&want.axes) {
        assert_eq!(
            (&g.name, &g.unit, &g.description),
            (&w.name, &w.unit, &w.description)
        );
        assert!(same_f64(&g.values, &w.values), "axis {}", w.name);
    }
    assert_eq!(got.quantities.len(), want.quantities.len());
    for (g, w) in got.quantities.iter().zip(&want.quantities) {
        assert_eq!(
            (&g.name, &g.unit, &g.description),
            (&w.name, &w.unit, &w.description)
        );
        assert!(same_f64(&g.values, &w.values), "quantity {}", w.name);
    }
    assert_eq!(got.status, want.status);
    assert_eq!(got.csv_columns, want.csv_columns);
    // The reader returns the root attributes sorted by name.
    let mut want_attrs = want.attributes.clone();
    want_attrs.sort();
    assert_eq!(got.attributes, want_attrs);
}

fn write_both(dir: &Path, table: &Table) -> (PathBuf, PathBuf) {
    let csv = dir.join(format!("{}.csv", table.name));
    let h5 = dir.join(format!("{}.h5", table.name));
    write_csv(table, &csv).expect("write csv");
    write_hdf5(table, &h5).expect("write hdf5");
    (csv, h5)
}

#[test]
fn csv_round_trip_equals_from_table() {
    let dir = tempfile::tempdir().unwrap();
    let table = sample_table();
    let (csv, _) = write_both(dir.path(), &table);
    let got = read_csv(&csv).unwrap();
    assert_flat_eq(&got, &FlatTable::from_table(&table), "CSV");
}

#[test]
fn csv_text_is_as_specified() {
    let dir = tempfile::tempdir().unwrap();
    let (csv, _) = write_both(dir.path(), &sample_table());
    let text = std::fs::read_to_string(&csv).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let id = tablegen::io::table_id(&sample_table());
    assert_eq!(
        lines[0],
        "eccentricity,attitude_deg,freq_ratio,kxx,kxy,mcrit,status,table_id"
    );
    assert_eq!(lines.len(), 7, "header + 6 points:\n{text}");
    assert_eq!(lines[1], format!("0.2,74.1,0.5,1.234,-3.5,inf,ok,{id}"));
    assert_eq!(lines[2], format!("0.2,74.1,1.0,1.5,4.0,10.5,ok,{id}"));
    assert_eq!(
        lines[3],
        format!("0.5,56.8,0.5,0.30000000000000004,-0.0,3.25,ok,{id}")
    );
    assert_eq!(
        lines[6],
        format!("0.8,NaN,1.0,NaN,NaN,NaN,\"{FAILED}\",{id}")
    );
    assert!(text.ends_with('\n') && !text.contains('\r'));
}

#[test]
fn csv_output_is_byte_deterministic() {
    let dir = tempfile::tempdir().unwrap();
    let table = sample_table();
    let (a, b) = (dir.path().join("a.csv"), dir.path().join("b.csv"));
    write_csv(&table, &a).unwrap();
    write_csv(&table, &b).unwrap();
    assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
}

#[test]
fn hdf5_output_is_byte_deterministic() {
    let dir = tempfile::tempdir().unwrap();
    let table = sample_table();
    let (a, b) = (dir.path().join("a.h5"), dir.path().join("b.h5"));
    write_hdf5(&table, &a).unwrap();
    write_hdf5(&table, &b).unwrap();
    assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
}

#[test]
fn hdf5_round_trip() {
    let dir = tempfile::tempdir().unwrap();
    let table = sample_table();
    let (_, h5) = write_both(dir.path(), &table);
    let flat = read_hdf5(&h5).unwrap();
    assert_flat_eq(&flat, &FlatTable::from_table(&table), "HDF5 flat");
    let back = read_hdf5_table(&h5).unwrap();
    assert_table_eq(&back, &table);
}

#[test]
fn csv_and_hdf5_read_back_equal() {
    let dir = tempfile::tempdir().unwrap();
    let (csv, h5) = write_both(dir.path(), &sample_table());
    let a = read_flat(&csv).unwrap();
    let b = read_flat(&h5).unwrap();
    assert_flat_eq(&a, &b, "CSV vs HDF5");
    let report = compare(&a, &b, &Tolerances::default());
    assert!(report.is_match(), "{report}");
}

#[test]
fn read_flat_rejects_unknown_extension_and_missing_file() {
    let err = read_flat(Path::new("/nonexistent/table.txt")).unwrap_err();
    assert!(matches!(err, IoError::UnknownFormat { .. }), "{err}");
    assert!(err.to_string().contains("/nonexistent/table.txt"), "{err}");
    for p in ["/nonexistent/table.csv", "/nonexistent/table.h5"] {
        let err = read_flat(Path::new(p)).unwrap_err();
        assert!(
            err.to_string()
                .starts_with(&format!("cannot open table {p}: ")),
            "{err}"
        );
    }
}

#[test]
fn inconsistent_table_is_not_written() {
    let dir = tempfile::tempdir().unwrap();
    let mut table = sample_table();
    table.status.pop();
    for path in [dir.path().join("t.csv"), dir.path().join("t.h5")] {
        let err = if path.extension().unwrap() == "csv" {
            write_csv(&table, &path)
        } else {
            write_hdf5(&table, &path)
        }
        .unwrap_err();
        assert!(matches!(err, IoError::InvalidTable { .. }), "{err}");
        assert!(err.to_string().contains("status has 5 entries"), "{err}");
        assert!(!path.exists());
    }
    let mut table = sample_table();
    table.csv_columns.push("wfr".into());
    let err = write_csv(&table, &dir.path().join("t.csv")).unwrap_err();
    assert!(err.to_string().contains("\"wfr\""), "{err}");
}

#[test]
fn io_error_is_send_sync_for_anyhow() {
    fn assert_send_sync<T: Send + Sync + 'static + std::error::Error>() {}
    assert_send_sync::<IoError>();
    assert_send_sync::<tablegen::compare::ToleranceError>();
}

#[test]
fn nul_in_text_is_rejected_before_creating_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let mut table = sample_table();
    table.quantities[1].description = "k C\0/ W".into();
    let path = dir.path().join("t.h5");
    let err = write_hdf5(&table, &path).unwrap_err();
    assert!(matches!(err, IoError::InvalidTable { .. }), "{err}");
    assert!(!path.exists());
}

#[test]
fn malformed_csv_names_line_and_column() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("bad.csv");
    std::fs::write(&p, "eccentricity,kxx,status\n0.1,1.5,ok\n0.2,oops,ok\n").unwrap();
    let err = read_csv(&p).unwrap_err().to_string();
    assert!(
        err.contains("line 3") && err.contains("\"kxx\"") && err.contains("oops"),
        "{err}"
    );
    std::fs::write(&p, "eccentricity,kxx\n0.1,1.5\n").unwrap();
    let err = read_csv(&p).unwrap_err().to_string();
    assert!(err.contains("no \"status\" column"), "{err}");
}

#[test]
fn identical_tables_match() {
    let flat = FlatTable::from_table(&sample_table());
    let report = compare(&flat, &flat.clone(), &Tolerances::default());
    assert!(report.is_match(), "{report}");
    assert_eq!(report.values_compared, 36);
    assert!(report.to_string().starts_with("tables match"), "{report}");
}

#[test]
fn perturbed_value_is_reported_with_column_and_point() {
    let reference = FlatTable::from_table(&sample_table());
    let mut candidate = reference.clone();
    // Row 3 is eccentricity 0.5, freq_ratio 1: kxy 12.25 -> 12.3.
    candidate.columns[4].1[3] = 12.3;
    let report = compare(&reference, &candidate, &Tolerances::default());
    assert!(!report.is_match());
    assert_eq!(report.value_mismatches.len(), 1);
    let m = &report.value_mismatches[0];
    assert_eq!((m.column.as_str(), m.row), ("kxy", 3));
    assert_eq!(
        m.point,
        vec![
            ("eccentricity".to_string(), 0.5),
            ("freq_ratio".to_string(), 1.0)
        ]
    );
    let text = report.to_string();
    assert!(text.starts_with("tables differ"), "{text}");
    assert!(
        text.contains(
            "kxy at row 3 (eccentricity=0.5, freq_ratio=1): reference 12.25 candidate 12.3 (rel 4.1e-3 > 1e-6)"
        ),
        "{text}"
    );

    // A per-quantity tolerance accepts it.
    let mut tol = Tolerances::default();
    tol.add_override("kxy=1e-2").unwrap();
    assert!(compare(&reference, &candidate, &tol).is_match());
    tol.add_override("kxy=1e-3:1e-6").unwrap();
    assert_eq!(
        tol.get("kxy"),
        Tol {
            rtol: 1e-3,
            atol: 1e-6
        }
    );
    assert!(!compare(&reference, &candidate, &tol).is_match());
    assert!(tol.add_override("kxy").is_err());
    assert!(tol.add_override("kxy=-1").is_err());
    assert!(tol.add_override("kxy=nan").is_err());
    assert!(tol.add_override("=1e-3").is_err());
}

#[test]
fn nan_and_infinity_rules() {
    let tol = Tol::default();
    assert!(tol.matches(f64::NAN, f64::NAN));
    assert!(!tol.matches(f64::NAN, 1.0));
    assert!(!tol.matches(1.0, f64::NAN));
    assert!(tol.matches(f64::INFINITY, f64::INFINITY));
    assert!(!tol.matches(f64::INFINITY, f64::NEG_INFINITY));
    assert!(!tol.matches(f64::INFINITY, 1e308));
    assert!(tol.matches(0.0, 5e-10));
    assert!(!tol.matches(0.0, 2e-9));

    let reference = FlatTable::from_table(&sample_table());
    let mut candidate = reference.clone();
    candidate.columns[3].1[5] = 1.0; // kxx of the failed point: NaN -> 1
    candidate.columns[3].1[0] = 1.2345; // a small relative change
    let report = compare(&reference, &candidate, &Tolerances::default());
    assert_eq!(report.value_mismatches.len(), 2);
    // The NaN mismatch is infinitely over tolerance, so it comes first.
    assert_eq!(report.value_mismatches[0].row, 5);
    assert!(
        report.to_string().contains("NaN matches only NaN"),
        "{report}"
    );
    assert!(
        report.to_string().contains("2 values differ in kxx"),
        "{report}"
    );
}

#[test]
fn status_change_is_reported() {
    let reference = FlatTable::from_table(&sample_table());
    let mut candidate = reference.clone();
    candidate.status[1] = "reynolds: cavitation solver failed".into();
    let report = compare(&reference, &candidate, &Tolerances::default());
    assert!(!report.is_match());
    assert_eq!(report.status_mismatches.len(), 1);
    assert_eq!(report.status_mismatches[0].row, 1);
    let text = report.to_string();
    assert!(
        text.contains(
            "status at row 1 (eccentricity=0.2, freq_ratio=1): reference \"ok\" candidate \"reynolds: cavitation solver failed\""
        ),
        "{text}"
    );
}

#[test]
fn missing_columns_and_row_counts_are_reported() {
    let reference = FlatTable::from_table(&sample_table());
    let mut candidate = reference.clone();
    candidate.columns.remove(5); // mcrit
    candidate.columns.push(("wfr".into(), vec![0.5; 6]));
    let report = compare(&reference, &candidate, &Tolerances::default());
    assert!(!report.is_match());
    assert_eq!(report.missing_in_candidate, vec!["mcrit".to_string()]);
    assert_eq!(report.missing_in_reference, vec!["wfr".to_string()]);
    let text = report.to_string();
    assert!(
        text.contains("columns missing in the candidate: mcrit"),
        "{text}"
    );

    let mut shorter = reference.clone();
    shorter.status.pop();
    for (_, v) in &mut shorter.columns {
        v.pop();
    }
    let report = compare(&reference, &shorter, &Tolerances::default());
    assert!(!report.is_match());
    assert!(
        report
            .to_string()
            .contains("row count: reference 6, candidate 5"),
        "{report}"
    );
}

#[test]
fn report_is_capped() {
    let n = 100;
    let reference = FlatTable {
        columns: (0..30).map(|c| (format!("q{c}"), vec![1.0; n])).collect(),
        status: vec!["ok".into(); n],
    };
    let mut candidate = reference.clone();
    for (_, v) in &mut candidate.columns {
        v.iter_mut().for_each(|x| *x = 2.0);
    }
    candidate
        .status
        .iter_mut()
        .for_each(|s| *s = "failed".into());
    let text = compare(&reference, &candidate, &Tolerances::default()).to_string();
    assert!(text.lines().count() <= 22, "{text}");
    assert!(text.contains("more lines"), "{text}");
}

#[test]
fn write_atomically_keeps_previous_file_on_failure() {
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("plain.csv");
    std::fs::write(&target, "previous content\n").unwrap();

    let err = write_atomically(&target, |tmp| {
        std::fs::write(tmp, "half a table").unwrap();
        Err(IoError::Malformed {
            path: tmp.to_path_buf(),
            reason: "simulated failure".into(),
        })
    })
    .unwrap_err();
    assert!(err.to_string().contains("simulated failure"));
    assert_eq!(
        std::fs::read_to_string(&target).unwrap(),
        "previous content\n"
    );
    let entries: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
    assert_eq!(entries.len(), 1, "temporary file left behind: {entries:?}");

    // Success replaces the file and leaves no temporary behind.
    let table = sample_table();
    write_atomically(&target, |tmp| {
        assert_eq!(tmp.parent(), target.parent());
        write_csv(&table, tmp)
    })
    .unwrap();
    assert_flat_eq(
        &read_csv(&target).unwrap(),
        &FlatTable::from_table(&table),
        "after atomic write",
    );
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);

    // HDF5 through the same path.
    let h5 = dir.path().join("plain.h5");
    write_atomically(&h5, |tmp| write_hdf5(&table, tmp)).unwrap();
    assert!(read_hdf5(&h5).is_ok());
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 2);
}

/// Writes the sample table as `plain_sample.h5` and `plain_sample.csv` into the directory
/// named by `TABLEGEN_SAMPLE_DIR`, for `.ci/h5py_check.py`:
///
/// ```text
/// TABLEGEN_SAMPLE_DIR=/tmp/sample cargo test -p tablegen --test io_roundtrip -- --ignored
/// python3 .ci/h5py_check.py /tmp/sample/plain_sample.h5 /tmp/sample/plain_sample.csv
/// ```
#[test]
#[ignore = "writes files for .ci/h5py_check.py into $TABLEGEN_SAMPLE_DIR"]
fn write_sample_for_h5py_check() {
    let dir = std::env::var_os("TABLEGEN_SAMPLE_DIR")
        .expect("set TABLEGEN_SAMPLE_DIR to the directory to write the sample table into");
    let dir = PathBuf::from(dir);
    std::fs::create_dir_all(&dir).unwrap();
    let table = sample_table();
    write_atomically(&dir.join("plain_sample.h5"), |p| write_hdf5(&table, p)).unwrap();
    write_atomically(&dir.join("plain_sample.csv"), |p| write_csv(&table, p)).unwrap();
}
