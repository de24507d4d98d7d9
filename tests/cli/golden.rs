//! Determinism over thread counts, the golden tables of the bundled configs and the
//! `compare` report of a perturbed table.

use super::*;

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
/// row's Sommerfeld number. The new file has no `table_id` column, as a hand-edited file
/// (one that keeps it is refused as edited: tests/integrity.rs).
fn perturb_csv(from: &Path, to: &Path, row: usize, factor: f64) -> f64 {
    let text = fs::read_to_string(from).unwrap();
    let mut lines: Vec<String> = text
        .lines()
        .map(|l| l.rsplit_once(',').map_or(l, |(rest, _)| rest).to_string())
        .collect();
    assert!(text.lines().next().unwrap().ends_with(",table_id"));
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

        // The golden check can fail: kxx of row 3 off by 1 % (thrust tables: kzz, in
        // tests/thrust_cli.rs).
        if is_thrust(&config) {
            continue;
        }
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
