//! Reading and writing tables: CSV (one row per point) and HDF5 (N-dimensional datasets
//! over the axes, with the axes attached as dimension scales).
//!
//! Writers take a [`Table`] and write one file; they do not protect the destination.
//! [`write_table_pair`] writes the HDF5 and the CSV file of a table as one unit through
//! [`write_files_atomically`]: both temporaries are written and synced before either is
//! renamed, so a failure leaves both previous files untouched and an interrupted run
//! never leaves a half-written table under the final name:
//!
//! ```no_run
//! # fn demo(table: &tablegen::Table) -> Result<(), tablegen::io::IoError> {
//! use std::path::Path;
//! use tablegen::io::write_table_pair;
//! write_table_pair(table, Path::new("tables/plain.h5"), Path::new("tables/plain.csv"))?;
//! # Ok(()) }
//! ```
//!
//! Every table carries a content identity, `table_id` ([`identity`]): the HDF5 file as a
//! root attribute, the CSV file as its last column. The readers recompute it and refuse a
//! file whose content does not match; files without it (older tables, hand-made CSV
//! files) are read as before. Temporaries left by a killed run are removed by the next
//! write into their directory, and on SIGINT/SIGTERM by [`install_signal_cleanup`].
//!
//! Readers return a [`FlatTable`] (columns in the file's CSV column order, axes expanded
//! to one value per point, row-major), so that a CSV file and an HDF5 file of the same
//! table read back equal and can be compared with [`crate::compare`].
//! [`read_hdf5_table`] gives the full structure back.

mod atomic;
mod cleanup;
mod csv;
mod hdf5;
mod hdf5_read;
pub mod identity;
mod temp;

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use crate::table::{FlatTable, Table};

pub use self::atomic::{write_atomically, write_files_atomically, PendingFile};
pub use self::cleanup::{install_signal_cleanup, remove_stale_temporaries};
pub use self::csv::{read_csv, write_csv};
pub use self::hdf5::write_hdf5;
pub use self::hdf5_read::{read_hdf5, read_hdf5_table};
pub use self::identity::{flat_table_id, table_id, FILE_DIGEST, TABLE_ID};
pub use self::temp::parse_temp_name;

/// Name of the per-point status column (CSV) and dataset (HDF5).
pub const STATUS: &str = "status";

/// Root attributes that the HDF5 writer adds to describe the layout. They are not part of
/// [`Table::attributes`] and a table may not define them itself.
pub const BOOKKEEPING_ATTRIBUTES: [&str; 6] = [
    "name",
    "axes",
    "quantities",
    "csv_columns",
    TABLE_ID,
    FILE_DIGEST,
];

/// Everything that can go wrong while reading or writing a table. Each variant names the
/// file and what failed; `detail` is the message of the underlying library (operating
/// system, `csv` or HDF5).
#[derive(Debug, thiserror::Error)]
pub enum IoError {
    /// The file could not be opened for reading.
    #[error("cannot open table {}: {detail}", path.display())]
    Open { path: PathBuf, detail: String },
    /// The file could not be created.
    #[error("cannot create table {}: {detail}", path.display())]
    Create { path: PathBuf, detail: String },
    /// Writing part of the file failed.
    #[error("cannot write {what} to table {}: {detail}", path.display())]
    Write {
        path: PathBuf,
        what: String,
        detail: String,
    },
    /// Reading part of the file failed at the library level.
    #[error("cannot read {what} from table {}: {detail}", path.display())]
    Read {
        path: PathBuf,
        what: String,
        detail: String,
    },
    /// The file was read but its content is not a valid table.
    #[error("malformed table {}: {reason}", path.display())]
    Malformed { path: PathBuf, reason: String },
    /// The in-memory table is inconsistent and was not written (nothing was created).
    #[error("cannot write table {}: {reason}", path.display())]
    InvalidTable { path: PathBuf, reason: String },
    /// The file name has no extension that names a table format.
    #[error(
        "cannot read table {}: unknown format (expected extension .h5, .hdf5 or .csv)",
        path.display()
    )]
    UnknownFormat { path: PathBuf },
    /// The file's table would need more memory than the limit in force
    /// ([`crate::limits`]); nothing was read.
    #[error("cannot read table {}: {limit}", path.display())]
    TooLarge {
        path: PathBuf,
        limit: crate::limits::TooLarge,
    },
    /// The temporary file of [`write_atomically`] could not be renamed onto the target.
    #[error("cannot move temporary file {} onto {}: {detail}", temp.display(), path.display())]
    Replace {
        path: PathBuf,
        temp: PathBuf,
        detail: String,
    },
}

/// Read a table file as flat columns, choosing the reader by extension: `.h5` or `.hdf5`
/// ([`read_hdf5`]) and `.csv` ([`read_csv`]), case-insensitively.
pub fn read_flat(path: &Path) -> Result<FlatTable, IoError> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase());
    match ext.as_deref() {
        Some("h5") | Some("hdf5") => read_hdf5(path),
        Some("csv") => read_csv(path),
        _ => Err(IoError::UnknownFormat {
            path: path.to_path_buf(),
        }),
    }
}

/// Write the HDF5 file `h5` and the CSV file `csv` of `table` as one unit
/// ([`write_files_atomically`]).
pub fn write_table_pair(table: &Table, h5: &Path, csv: &Path) -> Result<(), IoError> {
    write_files_atomically(vec![
        PendingFile::new(h5, |p| write_hdf5(table, p)),
        PendingFile::new(csv, |p| write_csv(table, p)),
    ])
}

/// The `table_id` a table file records, without reading its values (`None` when it
/// records none: an older table or a hand-made CSV file). Not verified: the readers do
/// that.
pub fn stored_table_id(path: &Path) -> Result<Option<String>, IoError> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase());
    match ext.as_deref() {
        Some("h5") | Some("hdf5") => hdf5_read::stored_table_id(path),
        Some("csv") => csv::stored_table_id(path),
        _ => Err(IoError::UnknownFormat {
            path: path.to_path_buf(),
        }),
    }
}

/// Check that a table is consistent enough to be written and read back unambiguously.
///
/// Rules: every quantity and the status have one entry per point; axis and quantity names
/// are non-empty, unique, not `status` or `table_id`, and contain no `,` (the HDF5 name lists are
/// comma-separated), no `/` (HDF5 path separator), no NUL and are not `.`; every CSV column
/// names an axis or a quantity, once; attribute names are unique, non-empty and not one of
/// [`BOOKKEEPING_ATTRIBUTES`]; no text (name, units, descriptions, status, attribute values)
/// contains NUL, which HDF5 strings cannot hold.
pub(crate) fn check_table(table: &Table, path: &Path) -> Result<(), IoError> {
    let invalid = |reason: String| IoError::InvalidTable {
        path: path.to_path_buf(),
        reason,
    };
    let n = table.len();
    let mut names = BTreeSet::new();
    let all_names = table
        .axes
        .iter()
        .map(|a| a.name.as_str())
        .chain(table.quantities.iter().map(|q| q.name.as_str()));
    for name in all_names {
        if name.is_empty() || name == "." || name.contains([',', '/', '\0']) {
            return Err(invalid(format!(
                "invalid axis or quantity name {name:?} (must be non-empty, not \".\", without ',', '/' or NUL)"
            )));
        }
        if name == STATUS || name == TABLE_ID {
            return Err(invalid(format!(
                "{name:?} is reserved for a column of its own and cannot name an axis or quantity"
            )));
        }
        if !names.insert(name) {
            return Err(invalid(format!(
                "name {name:?} is used by more than one axis or quantity"
            )));
        }
    }
    for q in &table.quantities {
        if q.values.len() != n {
            return Err(invalid(format!(
                "quantity {:?} has {} values but the table has {} points (shape {:?})",
                q.name,
                q.values.len(),
                n,
                table.shape()
            )));
        }
    }
    if table.status.len() != n {
        return Err(invalid(format!(
            "status has {} entries but the table has {} points (shape {:?})",
            table.status.len(),
            n,
            table.shape()
        )));
    }
    let mut seen = BTreeSet::new();
    for c in &table.csv_columns {
        if !names.contains(c.as_str()) {
            return Err(invalid(format!(
                "CSV column {c:?} is neither an axis nor a quantity"
            )));
        }
        if !seen.insert(c.as_str()) {
            return Err(invalid(format!("CSV column {c:?} is listed twice")));
        }
    }
    // HDF5 stores strings NUL-terminated; refuse them before any file is created.
    let texts = std::iter::once(("the table name", table.name.as_str()))
        .chain(table.axes.iter().flat_map(|a| {
            [
                ("an axis unit", a.unit.as_str()),
                ("an axis description", a.description.as_str()),
            ]
        }))
        .chain(table.quantities.iter().flat_map(|q| {
            [
                ("a quantity unit", q.unit.as_str()),
                ("a quantity description", q.description.as_str()),
            ]
        }))
        .chain(table.status.iter().map(|s| ("a status", s.as_str())))
        .chain(
            table
                .attributes
                .iter()
                .map(|(_, v)| ("an attribute value", v.as_str())),
        );
    for (what, text) in texts {
        if text.contains('\0') {
            return Err(invalid(format!(
                "{what} contains a NUL character: {text:?}"
            )));
        }
    }
    let mut attrs = BTreeSet::new();
    for (k, _) in &table.attributes {
        if k.is_empty() || k.contains('\0') {
            return Err(invalid(format!("invalid attribute name {k:?}")));
        }
        if BOOKKEEPING_ATTRIBUTES.contains(&k.as_str()) {
            return Err(invalid(format!(
                "attribute {k:?} is reserved (the writer stores the table layout under it)"
            )));
        }
        if !attrs.insert(k.as_str()) {
            return Err(invalid(format!("attribute {k:?} is given twice")));
        }
    }
    Ok(())
}

/// How a column of a table is looked up per point without searching by name each time.
#[derive(Clone, Copy)]
pub(crate) enum ColumnSource<'a> {
    /// Axis values and the stride of that axis in the row-major flat index.
    Axis { values: &'a [f64], stride: usize },
    /// One value per point.
    Quantity(&'a [f64]),
}

impl ColumnSource<'_> {
    /// Resolve `name` in `table` (`None` if it is neither an axis nor a quantity).
    pub(crate) fn resolve<'t>(table: &'t Table, name: &str) -> Option<ColumnSource<'t>> {
        if let Some(q) = table.quantities.iter().find(|q| q.name == name) {
            return Some(ColumnSource::Quantity(&q.values));
        }
        let d = table.axes.iter().position(|a| a.name == name)?;
        let stride = table.axes[d + 1..].iter().map(|a| a.values.len()).product();
        Some(ColumnSource::Axis {
            values: &table.axes[d].values,
            stride,
        })
    }

    /// Value at flat point index `flat` (NaN if out of range, which a checked table
    /// never produces).
    pub(crate) fn get(&self, flat: usize) -> f64 {
        match *self {
            ColumnSource::Axis { values, stride } => {
                if values.is_empty() || stride == 0 {
                    f64::NAN
                } else {
                    values[(flat / stride) % values.len()]
                }
            }
            ColumnSource::Quantity(values) => values.get(flat).copied().unwrap_or(f64::NAN),
        }
    }
}
