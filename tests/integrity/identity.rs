//! `table_id`: a CSV file and an HDF5 file tell whether they hold the same table, and an
//! edited file is refused.

use super::*;

/// Sweep `config_text` into `dir/name` and return the output directory.
fn swept(dir: &Path, name: &str, config_text: &str) -> PathBuf {
    let config = write_file(dir, &format!("{name}.toml"), config_text);
    let out = dir.join(name);
    sweep(&config, &out, &[]).expect_code(0);
    out
}

fn info(table: &Path) -> Run {
    run(["info".as_ref(), table.as_os_str()])
}

#[test]
fn a_csv_file_with_an_edited_value_is_refused_as_corrupt_or_edited() {
    let dir = tempfile::tempdir().unwrap();
    let out = swept(dir.path(), "a", SMALL_CONFIG);
    let csv = out.join("small.csv");
    let text = fs::read_to_string(&csv).unwrap();
    let (header, rows) = text.split_once('\n').unwrap();
    // Change the first field of the first row (the Sommerfeld number) in its 5th digit.
    let (first, rest) = rows.split_once(',').unwrap();
    let changed = number(first, "the first field") * 1.0001;
    let edited = format!("{header}\n{changed},{rest}");
    fs::write(&csv, edited).unwrap();
    for run in [
        info(&csv),
        run([
            "compare".as_ref(),
            out.join("small.h5").as_os_str(),
            csv.as_os_str(),
        ]),
    ] {
        run.expect_code(EXIT_BAD_INPUT).expect_stderr(&[
            "small.csv",
            "content does not match its table_id: corrupt or edited",
        ]);
    }
}

#[test]
fn info_prints_the_table_id_and_says_whether_the_file_beside_it_is_the_same_table() {
    let dir = tempfile::tempdir().unwrap();
    let a = swept(dir.path(), "a", SMALL_CONFIG);
    let id = tablegen::io::stored_table_id(&a.join("small.h5"))
        .unwrap()
        .expect("a table_id");
    assert_eq!(id.len(), 64);
    let same = info(&a.join("small.h5"));
    same.expect_code(0);
    assert!(
        same.stdout.contains(&format!("table_id     {id}")),
        "{}",
        same.stdout
    );
    assert!(
        same.stdout.contains("small.csv has the same table_id"),
        "{}",
        same.stdout
    );

    // The CSV file of another sweep (one Sommerfeld number changed) put beside it.
    let b = swept(
        dir.path(),
        "b",
        &SMALL_CONFIG.replace("[1.0, 0.5]", "[1.0, 0.6]"),
    );
    fs::copy(b.join("small.csv"), a.join("small.csv")).unwrap();
    let other = tablegen::io::stored_table_id(&b.join("small.csv"))
        .unwrap()
        .unwrap();
    assert_ne!(other, id);
    for (file, beside) in [("small.h5", "small.csv"), ("small.csv", "small.h5")] {
        let differ = info(&a.join(file));
        differ.expect_code(0);
        assert!(
            differ
                .stdout
                .contains(&format!("{beside} has a DIFFERENT table_id"))
                && differ.stdout.contains("do not hold the same table"),
            "{}",
            differ.stdout
        );
    }
}

#[test]
fn a_csv_file_without_the_table_id_column_still_reads_and_compares() {
    let dir = tempfile::tempdir().unwrap();
    let out = swept(dir.path(), "a", SMALL_CONFIG);
    let csv = out.join("small.csv");
    let text = fs::read_to_string(&csv).unwrap();
    let stripped: String = text
        .lines()
        .map(|l| format!("{}\n", &l[..l.rfind(',').unwrap()]))
        .collect();
    assert!(stripped.starts_with("sommerfeld,") && !stripped.contains("table_id"));
    fs::write(&csv, stripped).unwrap();
    let run = info(&csv);
    run.expect_code(0);
    assert!(
        run.stdout.contains("table_id     (not recorded"),
        "{}",
        run.stdout
    );
    run_compare(&out.join("small.h5"), &csv).expect_code(0);
}

fn run_compare(a: &Path, b: &Path) -> Run {
    run(["compare".as_ref(), a.as_os_str(), b.as_os_str()])
}
