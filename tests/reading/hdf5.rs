//! The Rust HDF5 reader against the CSV files and against h5py.

use super::*;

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
        // Over S where the table has it (eccentricity sweeps are re-read over S); a table
        // over speed and load is read over its own axes, and so is a table at rest (a
        // hydrostatic multirecess table: S = 0 on every row).
        let at_rest = csv
            .column("sommerfeld")
            .is_some_and(|s| s.iter().all(|&x| x == 0.0));
        let g5 = if g5.axes().iter().any(|a| a.name == "speed_rpm") || at_rest {
            g5
        } else {
            g5.over_sommerfeld().unwrap().into_owned()
        };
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
