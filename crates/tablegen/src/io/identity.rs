//! Content identities: `table_id`, which tells that a CSV file and an HDF5 file hold the
//! same table, and `file_digest`, which covers everything an HDF5 file holds.
//!
//! **`table_id`** is the SHA-256 (lowercase hex, 64 characters) of what the CSV file shows,
//! in this byte order:
//!
//! 1. the tag `bearing-tables table_id v1\n`;
//! 2. the number of columns, then each column name in CSV order, then `status`
//!    (every length and count is a `u64` little-endian, every text its UTF-8 bytes after
//!    its length);
//! 3. the number of rows, then row by row: each column value as its `f64` bits
//!    (`u64` little-endian; every NaN as the one quiet NaN `0x7ff8000000000000`, which is
//!    what the CSV text `NaN` reads back as), then the status text.
//!
//! A table, its CSV file and its HDF5 file therefore have the same `table_id`, and it
//! depends on nothing else (not the thread count, not the machine). The HDF5 writer stores
//! it as the root attribute `table_id`, the CSV writer as the last column `table_id` (the
//! same text on every row).
//!
//! **`file_digest`** is the SHA-256 of the whole [`Table`] as [`super::read_hdf5_table`]
//! returns it: name, attributes (sorted by name), every axis and quantity with its unit,
//! description and values, the status, the CSV column order and the `table_id`. HDF5's
//! Fletcher32 checksums cover the datasets' raw data only; this digest also catches a
//! changed attribute (the config, a unit) or a changed status text, which live outside the
//! datasets' chunks.

use sha2::{Digest, Sha256};

use super::{ColumnSource, STATUS};
use crate::table::{FlatTable, Table};

/// Name of the identity column (CSV, last) and root attribute (HDF5).
pub const TABLE_ID: &str = "table_id";

/// Name of the HDF5 root attribute that digests the whole file's table.
pub const FILE_DIGEST: &str = "file_digest";

/// Hasher with the length-prefixed encodings of the module documentation.
struct Hasher(Sha256);

impl Hasher {
    fn new(tag: &str) -> Hasher {
        let mut h = Hasher(Sha256::new());
        h.0.update(tag.as_bytes());
        h
    }

    fn count(&mut self, n: usize) {
        self.0.update((n as u64).to_le_bytes());
    }

    fn text(&mut self, s: &str) {
        self.count(s.len());
        self.0.update(s.as_bytes());
    }

    fn values(&mut self, values: &[f64]) {
        self.count(values.len());
        for &v in values {
            self.value(v);
        }
    }

    fn value(&mut self, v: f64) {
        let bits = if v.is_nan() {
            f64::NAN.to_bits()
        } else {
            v.to_bits()
        };
        self.0.update(bits.to_le_bytes());
    }

    fn hex(self) -> String {
        self.0
            .finalize()
            .iter()
            .map(|b| format!("{b:02x}"))
            .collect()
    }
}

/// The `table_id` of columns `names` whose value at row `r` and column `c` is
/// `value(r, c)`, with `status` per row.
fn csv_view_id(names: &[&str], status: &[String], value: impl Fn(usize, usize) -> f64) -> String {
    let mut h = Hasher::new("bearing-tables table_id v1\n");
    h.count(names.len() + 1);
    for name in names {
        h.text(name);
    }
    h.text(STATUS);
    h.count(status.len());
    for (r, s) in status.iter().enumerate() {
        for c in 0..names.len() {
            h.value(value(r, c));
        }
        h.text(s);
    }
    h.hex()
}

/// The `table_id` of an in-memory table (what its CSV file will show).
pub fn table_id(table: &Table) -> String {
    let names: Vec<&str> = table.csv_columns.iter().map(String::as_str).collect();
    let sources: Vec<Option<ColumnSource>> = names
        .iter()
        .map(|n| ColumnSource::resolve(table, n))
        .collect();
    csv_view_id(&names, &table.status, |r, c| {
        sources[c].map_or(f64::NAN, |s| s.get(r))
    })
}

/// The `table_id` of a table read back as flat columns (equal to [`table_id`] of the
/// table that was written).
pub fn flat_table_id(flat: &FlatTable) -> String {
    let names: Vec<&str> = flat.columns.iter().map(|(n, _)| n.as_str()).collect();
    csv_view_id(&names, &flat.status, |r, c| {
        flat.columns[c].1.get(r).copied().unwrap_or(f64::NAN)
    })
}

/// The `file_digest` of `table` whose `table_id` is `id` (see the module documentation).
pub fn file_digest(table: &Table, id: &str) -> String {
    let mut h = Hasher::new("bearing-tables file_digest v1\n");
    h.text(&table.name);
    let mut attributes: Vec<&(String, String)> = table.attributes.iter().collect();
    attributes.sort();
    h.count(attributes.len());
    for (k, v) in attributes {
        h.text(k);
        h.text(v);
    }
    h.count(table.axes.len());
    for a in &table.axes {
        for s in [&a.name, &a.unit, &a.description] {
            h.text(s);
        }
        h.values(&a.values);
    }
    h.count(table.quantities.len());
    for q in &table.quantities {
        for s in [&q.name, &q.unit, &q.description] {
            h.text(s);
        }
        h.values(&q.values);
    }
    h.count(table.status.len());
    for s in &table.status {
        h.text(s);
    }
    h.count(table.csv_columns.len());
    for c in &table.csv_columns {
        h.text(c);
    }
    h.text(id);
    h.hex()
}

/// The message of a content that does not match its stored identity `what`.
pub(crate) fn mismatch(what: &str) -> String {
    format!("content does not match its {what}: corrupt or edited")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::{Axis, Quantity};

    fn table() -> Table {
        Table {
            name: "t".into(),
            axes: vec![Axis {
                name: "s".into(),
                unit: "1".into(),
                description: String::new(),
                values: vec![0.1, 0.2],
            }],
            quantities: vec![Quantity {
                name: "k".into(),
                unit: "1".into(),
                description: String::new(),
                values: vec![1.5, f64::NAN],
            }],
            status: vec!["ok".into(), "failed".into()],
            csv_columns: vec!["s".into(), "k".into()],
            attributes: vec![("config".into(), "x = 1".into())],
        }
    }

    #[test]
    fn table_id_is_the_same_for_a_table_and_its_flat_view_and_changes_with_any_value() {
        let t = table();
        let id = table_id(&t);
        assert_eq!(id.len(), 64);
        assert_eq!(id, flat_table_id(&FlatTable::from_table(&t)));
        let mut other_nan = t.clone();
        other_nan.quantities[0].values[1] = -f64::NAN;
        assert_eq!(
            table_id(&other_nan),
            id,
            "every NaN hashes as the CSV's NaN"
        );
        let mut changed = t.clone();
        changed.quantities[0].values[0] = 1.5000000000000002;
        assert_ne!(table_id(&changed), id);
        let mut status = t.clone();
        status.status[0] = "ok ".into();
        assert_ne!(table_id(&status), id);
    }

    #[test]
    fn file_digest_covers_attributes_units_and_the_id() {
        let t = table();
        let id = table_id(&t);
        let d = file_digest(&t, &id);
        let mut attr = t.clone();
        attr.attributes[0].1 = "x = 2".into();
        assert_ne!(file_digest(&attr, &id), d);
        let mut unit = t.clone();
        unit.quantities[0].unit = "N/m".into();
        assert_ne!(file_digest(&unit, &id), d);
        assert_ne!(file_digest(&t, "other"), d);
    }
}
