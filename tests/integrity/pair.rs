//! The HDF5 and CSV files of a table are written as one unit.

use super::*;

/// Content of a previous file that a failed run must leave untouched.
const OLD: &str = "previous table, must survive a failed run\n";

/// `out/small.h5` is a directory: the write fails, and `out/small.csv` must keep `OLD`.
fn assert_pair_untouched(out: &Path, run: &Run) {
    run.expect_code(EXIT_BAD_INPUT)
        .expect_stderr(&["small.h5", "existing directory"]);
    assert_eq!(
        fs::read_to_string(out.join("small.csv")).unwrap(),
        OLD,
        "the CSV file was replaced although the HDF5 file could not be written"
    );
    assert!(out.join("small.h5").is_dir());
    assert_eq!(temporaries(out), Vec::<String>::new());
}

#[test]
fn sweep_that_cannot_write_the_hdf5_file_leaves_the_csv_file_untouched() {
    let dir = tempfile::tempdir().unwrap();
    let config = write_file(dir.path(), "small.toml", SMALL_CONFIG);
    let out = dir.path().join("out");
    fs::create_dir_all(out.join("small.h5")).unwrap();
    write_file(&out, "small.csv", OLD);
    assert_pair_untouched(&out, &sweep(&config, &out, &[]));
}

#[test]
fn merge_that_cannot_write_the_hdf5_file_leaves_the_csv_file_untouched() {
    let dir = tempfile::tempdir().unwrap();
    let config = write_file(dir.path(), "small.toml", SMALL_CONFIG);
    let shards = dir.path().join("shards");
    for k in ["0/2", "1/2"] {
        sweep(&config, &shards, &["--shard", k]).expect_code(0);
    }
    let out = dir.path().join("out");
    fs::create_dir_all(out.join("small.h5")).unwrap();
    write_file(&out, "small.csv", OLD);
    let run = run([
        "merge".as_ref(),
        shards.join("small.shard-0-of-2.h5").as_os_str(),
        shards.join("small.shard-1-of-2.h5").as_os_str(),
        "-o".as_ref(),
        out.as_os_str(),
    ]);
    assert_pair_untouched(&out, &run);
}
