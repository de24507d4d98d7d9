//! Corrupted HDF5 files (issue 10): a changed byte in a dataset's data fails its Fletcher32
//! checksum, a changed byte in an attribute fails the `file_digest`, and of many random
//! single-bit flips every one either makes the readers fail or leaves the table read back
//! exactly as written.

use std::path::Path;

use tablegen::io::{read_flat, read_hdf5, read_hdf5_table, write_hdf5, IoError};
use tablegen::table::{Axis, Quantity, Table};

/// Random single-bit flips of the flip test. The file is about 20 KB; each flip costs
/// three reads of a copy.
const FLIPS: usize = 600;

/// A config text that appears once in the file (the value of the `config` attribute).
const CONFIG: &str = "[solver]\ncavitation = \"reynolds\"\n";

fn axis(name: &str, values: Vec<f64>) -> Axis {
    Axis {
        name: name.into(),
        unit: "1".into(),
        description: format!("the {name} axis"),
        values,
    }
}

fn quantity(name: &str, n: usize, scale: f64) -> Quantity {
    let mut values: Vec<f64> = (0..n).map(|i| scale * (1.0 + i as f64).sqrt()).collect();
    values[n - 1] = f64::NAN;
    Quantity {
        name: name.into(),
        unit: "1".into(),
        description: format!("quantity {name}"),
        values,
    }
}

/// A table of 3 x 40 points, three quantities and one failed point.
fn table() -> Table {
    let n = 120;
    let mut status = vec!["ok".to_string(); n];
    status[n - 1] = "Newton did not converge".into();
    Table {
        name: "corrupt_me".into(),
        axes: vec![
            axis("eccentricity", vec![0.2, 0.5, 0.8]),
            axis("freq_ratio", (0..40).map(|i| 0.1 * i as f64).collect()),
        ],
        quantities: vec![
            quantity("kxx", n, 1.5),
            quantity("kxy", n, -0.25),
            quantity("cxx", n, 3.0),
        ],
        status,
        csv_columns: vec![
            "eccentricity".into(),
            "freq_ratio".into(),
            "kxx".into(),
            "kxy".into(),
        ],
        attributes: vec![("config".into(), CONFIG.into())],
    }
}

/// The bytes of `table()` written as HDF5.
fn written(dir: &Path) -> Vec<u8> {
    let path = dir.join("original.h5");
    write_hdf5(&table(), &path).unwrap();
    std::fs::read(&path).unwrap()
}

/// Where the data of the single chunk of dataset `name` starts, and its size.
fn chunk_of(bytes: &[u8], dir: &Path, name: &str) -> (usize, usize) {
    let path = dir.join("probe.h5");
    std::fs::write(&path, bytes).unwrap();
    let file = hdf5::File::open(&path).unwrap();
    let ds = file.dataset(name).unwrap();
    assert_eq!(ds.num_chunks(), Some(1), "{name} is one chunk");
    let info = ds.chunk_info(0).expect("a chunked dataset");
    assert!(
        ds.filters().contains(&hdf5::filters::Filter::fletcher32()),
        "{name} has the Fletcher32 filter"
    );
    (info.addr as usize, info.size as usize)
}

#[test]
fn a_changed_byte_in_a_dataset_fails_its_checksum_on_every_reader() {
    let dir = tempfile::tempdir().unwrap();
    let bytes = written(dir.path());
    let (addr, size) = chunk_of(&bytes, dir.path(), "cxx");
    // A byte of value 7 of `cxx` (an HDF5-only quantity, outside the table_id).
    let mut bad = bytes.clone();
    bad[addr + 7 * 8 + 3] ^= 0x10;
    assert!(size >= 120 * 8);
    let path = dir.path().join("bad.h5");
    std::fs::write(&path, &bad).unwrap();
    let err = read_hdf5_table(&path).unwrap_err();
    assert!(matches!(err, IoError::Read { .. }), "{err}");
    assert!(err.to_string().contains("\"cxx\""), "{err}");
    assert!(read_hdf5(&path).is_err() && read_flat(&path).is_err());
}

#[test]
fn a_changed_byte_in_the_config_attribute_fails_the_file_digest() {
    let dir = tempfile::tempdir().unwrap();
    let mut bytes = written(dir.path());
    let at = bytes
        .windows(CONFIG.len())
        .position(|w| w == CONFIG.as_bytes())
        .expect("the config text is in the file");
    bytes[at + "[solver]\ncavitation = \"".len()] = b'R';
    let path = dir.path().join("edited.h5");
    std::fs::write(&path, &bytes).unwrap();
    let err = read_hdf5_table(&path).unwrap_err().to_string();
    assert!(
        err.contains("edited.h5") && err.contains("does not match its file_digest"),
        "{err}"
    );
}

/// xorshift64*: a deterministic sequence for the flip positions.
struct Rng(u64);

impl Rng {
    fn below(&mut self, n: usize) -> usize {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as usize % n
    }
}

/// What a reader gave for one corrupted file.
#[derive(PartialEq)]
enum Outcome {
    Refused,
    Same,
    Changed,
}

/// `Refused` on an error, `Same` when `got` prints like `want` (Debug text: NaN equal to
/// NaN, every other value to its exact bits), else `Changed`.
fn outcome<T: std::fmt::Debug, E>(got: Result<T, E>, want: &T) -> Outcome {
    match got {
        Err(_) => Outcome::Refused,
        Ok(t) if format!("{t:?}") == format!("{want:?}") => Outcome::Same,
        Ok(_) => Outcome::Changed,
    }
}

#[test]
fn every_random_bit_flip_is_refused_or_harmless() {
    let dir = tempfile::tempdir().unwrap();
    let bytes = written(dir.path());
    let original = dir.path().join("original.h5");
    let want_table = read_hdf5_table(&original).unwrap();
    let want_flat = read_hdf5(&original).unwrap();
    let path = dir.path().join("flipped.h5");
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let (mut refused, mut changed) = (0, Vec::new());
    for _ in 0..FLIPS {
        let bit = rng.below(bytes.len() * 8);
        let mut bad = bytes.clone();
        bad[bit / 8] ^= 1 << (bit % 8);
        std::fs::write(&path, &bad).unwrap();
        let outcomes = [
            outcome(read_hdf5_table(&path), &want_table),
            outcome(read_hdf5(&path), &want_flat),
            outcome(read_flat(&path), &want_flat),
        ];
        if outcomes.contains(&Outcome::Changed) {
            changed.push(bit);
        }
        refused += outcomes.iter().filter(|o| **o == Outcome::Refused).count();
    }
    assert!(
        changed.is_empty(),
        "{} of {FLIPS} flips changed the table silently (bits {changed:?})",
        changed.len()
    );
    assert!(refused > 0, "no flip was refused: the test flips nothing");
    eprintln!(
        "{FLIPS} flips of a {}-byte file: {refused} of {} reads refused, none changed",
        bytes.len(),
        3 * FLIPS
    );
}
