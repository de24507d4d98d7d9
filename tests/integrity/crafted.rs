//! A crafted HDF5 file that declares a huge table (datasets chunked and never written, so
//! the file is small) is refused before any dataset is read.

use super::*;

/// Points the crafted file declares: 2^26, with 12 quantities about 16 GiB to read.
const CRAFTED_POINTS: usize = 1 << 26;

/// Quantities of the crafted file.
const CRAFTED_QUANTITIES: usize = 12;

/// Seconds within which the refusal must come (reading the declared datasets would take
/// far longer, and gigabytes of memory).
const REFUSAL_SECONDS: f64 = 5.0;

/// A string attribute on the root group.
fn attr(file: &hdf5::File, name: &str, value: &str) {
    let v: hdf5::types::VarLenUnicode = value.parse().unwrap();
    file.new_attr::<hdf5::types::VarLenUnicode>()
        .shape(())
        .create(name)
        .and_then(|a| a.write_scalar(&v))
        .unwrap();
}

/// A 1-D dataset of `n` values, chunked and never written.
fn declared<T: hdf5::H5Type>(file: &hdf5::File, name: &str, n: usize) {
    file.new_dataset::<T>()
        .chunk(vec![1 << 16])
        .shape(vec![n])
        .create(name)
        .unwrap();
}

/// Write the crafted table file `path`: axis `sommerfeld` and quantities `q0..` of
/// [`CRAFTED_POINTS`] values each, and a status dataset of as many strings.
fn craft(path: &Path) {
    let _no_fork = FORK_GUARD.write().unwrap_or_else(|e| e.into_inner());
    let file = hdf5::File::create(path).unwrap();
    let quantities: Vec<String> = (0..CRAFTED_QUANTITIES).map(|i| format!("q{i}")).collect();
    attr(&file, "name", "crafted");
    attr(&file, "axes", "sommerfeld");
    attr(&file, "quantities", &quantities.join(","));
    attr(
        &file,
        "csv_columns",
        &format!("sommerfeld,{}", quantities.join(",")),
    );
    declared::<f64>(&file, "sommerfeld", CRAFTED_POINTS);
    for q in &quantities {
        declared::<f64>(&file, q, CRAFTED_POINTS);
    }
    declared::<hdf5::types::VarLenUnicode>(&file, "status", CRAFTED_POINTS);
    file.close().unwrap();
}

#[test]
fn a_crafted_file_declaring_a_huge_table_is_refused_before_anything_is_read() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("crafted.h5");
    craft(&path);
    let size = fs::metadata(&path).unwrap().len();
    assert!(size < 100_000, "the crafted file is small: {size} bytes");
    let other = dir.path().join("other.h5");
    fs::copy(&path, &other).unwrap();
    for args in [
        vec!["info".as_ref(), path.as_os_str()],
        vec!["compare".as_ref(), path.as_os_str(), other.as_os_str()],
    ] {
        let start = std::time::Instant::now();
        let run = run(args);
        let seconds = start.elapsed().as_secs_f64();
        run.expect_code(EXIT_BAD_INPUT).expect_stderr(&[
            "crafted.h5",
            "67108864 points",
            "--max-memory",
        ]);
        assert!(
            seconds < REFUSAL_SECONDS,
            "{}: took {seconds:.1} s",
            run.what
        );
    }
}
